//! Gathering the runs of a study: their records, the flags that need the whole study (a run
//! that crawls against its baseline), the scores, `results.csv` and `summary.txt`.

use super::plan::{Plan, Target};
use super::runner::{self, Record};
use super::score::Scores;
use anyhow::{bail, Context};
use std::fmt::Write as _;
use std::path::Path;

/// One row of `results.csv`: a run's record, its flag and its scores.
#[derive(Debug, Clone)]
pub struct Row {
    pub rec: Record,
    /// `crawling (...)`, `cut`, or empty
    pub flag: String,
    pub scores: Scores,
}

impl Row {
    /// particles × steps, the cost that does not depend on the machine
    pub fn particle_steps(&self) -> f64 {
        self.rec.particles as f64 * self.rec.steps as f64
    }

    pub fn interactions_per_s(&self) -> f64 {
        if self.rec.wall_s > 0.0 {
            self.rec.pairs as f64 / self.rec.wall_s
        } else {
            0.0
        }
    }
}

/// Reads every run's record (warning about the runs that have none yet, and those whose record
/// is of other values or another engine) and sets the flags. When no run of the plan has a
/// record, nothing is gathered: an error (the files of an earlier collect stay as they were).
pub fn gather(plan: &Plan, out: &Path) -> anyhow::Result<Vec<Row>> {
    let mut rows = Vec::new();
    let mut missing = Vec::new();
    let mut other = Vec::new();
    for spec in &plan.runs {
        match runner::finished(out, spec) {
            Some(rec) => rows.push(Row {
                rec,
                flag: String::new(),
                scores: Scores::default(),
            }),
            None if runner::recorded(out, spec.index).is_some() => {
                other.push(spec.index.to_string())
            }
            None => missing.push(spec.index.to_string()),
        }
    }
    let other_text = format!(
        "run(s) {} hold results of other values than the plan's",
        other.join(", ")
    );
    if rows.is_empty() {
        let why = if other.is_empty() {
            "no run has finished yet".to_string()
        } else {
            format!("{other_text}: a folder of another plan?")
        };
        bail!(
            "{}: a result of a run of {} to collect, found none ({why}); nothing written",
            out.display(),
            plan.path.display()
        );
    }
    if !missing.is_empty() {
        eprintln!(
            "sphysics: warning: {}: run(s) {} have no result yet (left out)",
            out.display(),
            missing.join(", ")
        );
    }
    if !other.is_empty() {
        eprintln!(
            "sphysics: warning: {}: {other_text} (the plan changed since they ran?): left out",
            out.display()
        );
    }
    flag_crawlers(plan, &mut rows);
    Ok(rows)
}

/// Steps per simulated second.
fn pace(r: &Record) -> Option<f64> {
    (r.time_reached > 0.0 && r.steps > 0).then(|| r.steps as f64 / r.time_reached)
}

/// A run crawls when it needs more than `crawl` times the steps per simulated second of its
/// baseline (the plan's `baseline` run, or the first run with the same particle count).
fn flag_crawlers(plan: &Plan, rows: &mut [Row]) {
    let crawl = plan.limits.crawl;
    let recs: Vec<Record> = rows.iter().map(|r| r.rec.clone()).collect();
    for row in rows.iter_mut() {
        if row.rec.failure == "cut_max_wall" {
            row.flag = "cut".into();
            continue;
        }
        let base = match plan.limits.baseline {
            Some(b) => recs.iter().find(|r| r.run == b),
            None => recs
                .iter()
                .find(|r| r.particles == row.rec.particles && pace(r).is_some()),
        };
        let (Some(base), Some(p)) = (base, pace(&row.rec)) else {
            continue;
        };
        if base.run == row.rec.run {
            continue;
        }
        if let Some(pb) = pace(base) {
            if p > crawl * pb {
                row.flag = format!(
                    "crawling: {:.1} times the steps per simulated second of run {}",
                    p / pb,
                    base.run
                );
            }
        }
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// The header and rows of `results.csv`.
pub fn table(plan: &Plan, rows: &[Row]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut head: Vec<String> = vec!["run".into()];
    head.extend(plan.vary.iter().map(|v| v.key.clone()));
    // a varied engine has its column among the varied values: not a second one of that name
    let engine_varied = plan.vary.iter().any(|v| v.target == Target::Engine);
    if !engine_varied {
        head.push("engine".into());
    }
    for h in [
        "particles",
        "steps",
        "time_reached_s",
        "tmax_s",
        "wall_s",
        "cpu_s",
        "particle_steps",
        "interactions_per_s",
        "peak_mem_mb",
        "threads",
        "outcome",
        "failure",
        "fail_time_s",
        "fail_step",
        "fail_particle",
        "cause",
        "flag",
    ] {
        head.push(h.into());
    }
    let times = plan
        .score
        .as_ref()
        .map(|s| s.times.clone())
        .unwrap_or_default();
    let kinds = super::score::columns(plan);
    for t in &times {
        for k in &kinds {
            head.push(format!("{k}_t{t}"));
        }
    }
    if !times.is_empty() {
        head.push("error".into());
    }
    let mut out = Vec::new();
    for r in rows {
        let c = &r.rec;
        let mut v: Vec<String> = vec![c.run.to_string()];
        v.extend(c.values.iter().cloned());
        if !engine_varied {
            v.push(c.engine.clone());
        }
        v.extend([
            c.particles.to_string(),
            c.steps.to_string(),
            // the solver's times are single precision: print them as such
            format!("{}", c.time_reached as f32),
            format!("{}", c.tmax as f32),
            format!("{:.3}", c.wall_s),
            format!("{:.3}", c.cpu_s),
            format!("{}", r.particle_steps()),
            format!("{:.4e}", r.interactions_per_s()),
            format!("{:.1}", c.peak_mem_mb),
            c.threads.to_string(),
            c.outcome.clone(),
            c.failure.clone(),
            opt(c.at.time.map(|t| t as f32)),
            opt(c.at.step),
            opt(c.at.particle),
            c.cause.clone(),
            r.flag.clone(),
        ]);
        for (i, _) in times.iter().enumerate() {
            for (j, _) in kinds.iter().enumerate() {
                v.push(opt(r.scores.at(i, j)));
            }
        }
        if !times.is_empty() {
            v.push(opt(r.scores.error));
        }
        out.push(v);
    }
    (head, out)
}

/// Writes `results.csv` (temp + rename).
pub fn write_csv(plan: &Plan, rows: &[Row], path: &Path) -> anyhow::Result<()> {
    let (head, body) = table(plan, rows);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&head)?;
    for r in &body {
        w.write_record(r)?;
    }
    let bytes = w.into_inner().context("cannot encode results.csv")?;
    legacy_format::atomic::write_atomic(path, &bytes)
        .with_context(|| format!("{}: cannot write the results", path.display()))
}

/// Cost of a run for choosing the cheapest: wall seconds, then particle-steps.
fn cheaper(a: &Row, b: &Row) -> std::cmp::Ordering {
    a.rec
        .wall_s
        .total_cmp(&b.rec.wall_s)
        .then(a.particle_steps().total_cmp(&b.particle_steps()))
}

/// `summary.txt`: the cheapest run meeting `target` (an error bound), with its settings.
pub fn summary(plan: &Plan, rows: &[Row], target: Option<f64>) -> String {
    let mut s = String::new();
    let completed: Vec<&Row> = rows.iter().filter(|r| !r.rec.failed()).collect();
    let failed = rows.len() - completed.len();
    let _ = writeln!(
        s,
        "study {}: {} runs, {} completed, {} failed, {} flagged",
        plan.path.display(),
        rows.len(),
        completed.len(),
        failed,
        rows.iter().filter(|r| !r.flag.is_empty()).count()
    );
    let settings = |r: &Row| {
        let mut t = String::new();
        for (v, x) in plan.vary.iter().zip(&r.rec.values) {
            let _ = writeln!(t, "  {} = {}", v.key, x);
        }
        let _ = writeln!(
            t,
            "  ({} particles, {} steps, {:.1} s wall, {:.3e} particle-steps{})",
            r.rec.particles,
            r.rec.steps,
            r.rec.wall_s,
            r.particle_steps(),
            r.scores
                .error
                .map(|e| format!(", error {e:.4}"))
                .unwrap_or_default()
        );
        t
    };
    let scored: Vec<&Row> = completed
        .iter()
        .copied()
        .filter(|r| r.scores.error.is_some() && r.flag.is_empty())
        .collect();
    match target {
        Some(tgt) => {
            let mut ok: Vec<&Row> = scored
                .iter()
                .copied()
                .filter(|r| r.scores.error.is_some_and(|e| e <= tgt))
                .collect();
            ok.sort_by(|a, b| cheaper(a, b));
            match ok.first() {
                Some(r) => {
                    let _ = writeln!(
                        s,
                        "cheapest run with error <= {tgt}: run {} (the coarsest spacing and simplest options this scene needs)",
                        r.rec.run
                    );
                    s.push_str(&settings(r));
                }
                None => {
                    let _ = writeln!(
                        s,
                        "no completed, unflagged run has error <= {tgt} ({} scored)",
                        scored.len()
                    );
                }
            }
        }
        None => {
            let _ = writeln!(
                s,
                "no --target given: the cheapest run cannot be chosen by error"
            );
        }
    }
    if let Some(best) = scored.iter().min_by(|a, b| {
        a.scores
            .error
            .unwrap_or(f64::INFINITY)
            .total_cmp(&b.scores.error.unwrap_or(f64::INFINITY))
    }) {
        let _ = writeln!(s, "most accurate run: run {}", best.rec.run);
        s.push_str(&settings(best));
    }
    if let Some(c) = completed.iter().min_by(|a, b| cheaper(a, b)) {
        let _ = writeln!(s, "cheapest completed run: run {}", c.rec.run);
        s.push_str(&settings(c));
    }
    for r in rows.iter().filter(|r| r.rec.failed()) {
        let _ = writeln!(
            s,
            "run {} ({}) failed: {} {}: {}",
            r.rec.run,
            plan.describe(&r.rec.values),
            r.rec.failure,
            r.rec.failure_place(),
            r.rec.cause
        );
    }
    for r in rows
        .iter()
        .filter(|r| !r.flag.is_empty() && !r.rec.failed())
    {
        let _ = writeln!(
            s,
            "run {} ({}) flagged: {}",
            r.rec.run,
            plan.describe(&r.rec.values),
            r.flag
        );
    }
    s
}
