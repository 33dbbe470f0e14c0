//! Scoring the runs of a study against the plan's reference at the plan's times, with the
//! analysis tools: [`surface::profiles`] and [`compare_surfaces`] for free-surface profiles,
//! [`front::fronts`] and [`compare_fronts`] for surge fronts.
//!
//! - `surface = "FILE"`: at each scored time, the RMSE (m) of the run's profile against the
//!   file's profile at that time (both must hold the time: an output instant of the run);
//! - `front = "FILE"`: at each scored time t (s), |relative error| of the run's front against
//!   the file's front interpolated linearly at t; a non-dimensional file (T,Z) is read at
//!   T = t·sqrt(2g/a) and the run's fronts are made non-dimensional with `scale = a`;
//! - `"finest"`: the reference is the completed run with the finest spacing dx among the runs
//!   whose other varied values are the same (that run itself is not scored).
//!
//! A run that cannot be scored (no output at a scored time, unreadable files) keeps empty
//! columns and a warning; the study goes on.

use super::plan::{Plan, Reference, Target};
use super::results::Row;
use super::runner;
use crate::analysis::compare::{compare_fronts, compare_surfaces, CompareOptions};
use crate::analysis::front::{self, FrontOptions, FrontRow, Fronts};
use crate::analysis::run::RunDir;
use crate::analysis::surface::{self, interpolate, Profile, SurfaceOptions};
use crate::analysis::table::Table;
use anyhow::{bail, Context};
use std::collections::HashMap;
use std::path::Path;

/// A run's errors: `per[time][column]`, and the one number the charts use (the mean over
/// the scored times of the first column).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scores {
    pub per: Vec<Vec<Option<f64>>>,
    pub error: Option<f64>,
}

impl Scores {
    pub fn at(&self, time: usize, column: usize) -> Option<f64> {
        self.per.get(time)?.get(column).copied().flatten()
    }

    /// One error per scored time; `error` is the mean of those there are.
    fn from_errors(errors: Vec<Option<f64>>) -> Scores {
        let xs: Vec<f64> = errors.iter().flatten().copied().collect();
        let error = (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64);
        Scores {
            per: errors.into_iter().map(|e| vec![e]).collect(),
            error,
        }
    }
}

/// The error columns of `results.csv`, per scored time.
pub fn columns(plan: &Plan) -> Vec<&'static str> {
    match plan.score.as_ref().map(|s| &s.reference) {
        None => Vec::new(),
        Some(Reference::Front(_) | Reference::Finest { front: true }) => vec!["front_error"],
        Some(Reference::Surface(_) | Reference::Finest { front: false }) => vec!["surface_rmse"],
    }
}

/// The error axis of the accuracy chart.
pub fn error_label(plan: &Plan) -> String {
    match plan.score.as_ref().map(|s| &s.reference) {
        Some(Reference::Front(_) | Reference::Finest { front: true }) => {
            "front error (|relative|, -)".into()
        }
        Some(_) => "surface RMSE (m)".into(),
        None => "error".into(),
    }
}

/// What a reference file holds.
enum Loaded {
    Surface(Vec<Profile>),
    Front(Fronts),
    Finest,
}

/// Reads the plan's reference file (before any run starts, so that a bad file stops the study
/// early).
fn load(plan: &Plan) -> anyhow::Result<Option<Loaded>> {
    let Some(score) = &plan.score else {
        return Ok(None);
    };
    // the plan's line first, then the file's (its reading and its columns alike)
    let ctx = || format!("{}: the [score] reference", score.at);
    let read = |p: &Path| Table::read(p).with_context(ctx);
    Ok(Some(match &score.reference {
        Reference::Finest { .. } => Loaded::Finest,
        Reference::Surface(p) => Loaded::Surface(surface::from_table(&read(p)?).with_context(ctx)?),
        Reference::Front(p) => {
            let f = front::from_table(&read(p)?).with_context(ctx)?;
            match (f.scaled, score.scale) {
                (true, None) => bail!(
                    "{}: [score] front = {} is non-dimensional (T,Z) and expects scale = a, the column width (m), found none",
                    score.at,
                    p.display()
                ),
                (false, Some(_)) => bail!(
                    "{}: [score] scale is for a non-dimensional front file (T,Z), found a dimensional one (time,front): {}",
                    score.at,
                    p.display()
                ),
                _ => Loaded::Front(f),
            }
        }
    }))
}

/// Checks the plan's reference file.
pub fn check(plan: &Plan) -> anyhow::Result<()> {
    load(plan).map(|_| ())
}

/// Fills the scores of every completed run.
pub fn score_all(plan: &Plan, out: &Path, rows: &mut [Row]) -> anyhow::Result<()> {
    let (Some(score), Some(loaded)) = (&plan.score, load(plan)?) else {
        return Ok(());
    };
    let times = &score.times;
    let sopts = SurfaceOptions::default();
    let fopts = FrontOptions {
        scale: score.scale,
        ..FrontOptions::default()
    };
    let dir = |run: usize| runner::run_dir(out, run);
    let warn = |run: usize, e: anyhow::Error| {
        eprintln!("sphysics: warning: run {run} not scored: {e:#}");
    };
    let finest = match loaded {
        Loaded::Surface(reference) => {
            for row in rows.iter_mut().filter(|r| !r.rec.failed()) {
                match surface::profiles(&dir(row.rec.run), &sopts) {
                    Ok(p) => row.scores = surface_scores(&p, &reference, times),
                    Err(e) => warn(row.rec.run, e),
                }
            }
            return Ok(());
        }
        Loaded::Front(reference) => {
            for row in rows.iter_mut().filter(|r| !r.rec.failed()) {
                match front::fronts(&dir(row.rec.run), &fopts) {
                    Ok(f) => row.scores = front_scores(f, &reference, times, score.scale),
                    Err(e) => warn(row.rec.run, e),
                }
            }
            return Ok(());
        }
        Loaded::Finest => finest_runs(plan, out, rows),
    };
    let front = matches!(score.reference, Reference::Finest { front: true });
    let mut surfaces: HashMap<usize, Vec<Profile>> = HashMap::new();
    let mut fronts: HashMap<usize, Fronts> = HashMap::new();
    for row in rows.iter_mut() {
        let run = row.rec.run;
        let Some(&best) = finest.get(&run) else {
            continue;
        };
        let scored = if front {
            let read = |k: usize| {
                front::fronts(&dir(k), &FrontOptions::default()).map(|rows| Fronts {
                    scaled: false,
                    rows,
                })
            };
            if let std::collections::hash_map::Entry::Vacant(e) = fronts.entry(best) {
                match read(best) {
                    Ok(f) => {
                        e.insert(f);
                    }
                    Err(e) => {
                        warn(run, e.context(format!("the reference run {best}")));
                        continue;
                    }
                }
            }
            read(run).map(|f| front_scores(f.rows, &fronts[&best], times, None))
        } else {
            if let std::collections::hash_map::Entry::Vacant(e) = surfaces.entry(best) {
                match surface::profiles(&dir(best), &sopts) {
                    Ok(p) => {
                        e.insert(p);
                    }
                    Err(e) => {
                        warn(run, e.context(format!("the reference run {best}")));
                        continue;
                    }
                }
            }
            surface::profiles(&dir(run), &sopts)
                .map(|p| surface_scores(&p, &surfaces[&best], times))
        };
        match scored {
            Ok(s) => row.scores = s,
            Err(e) => warn(run, e),
        }
    }
    Ok(())
}

/// For every completed run, the completed run with the finest spacing dx (then the most
/// particles, then the first) among those whose varied values other than the spacing are the
/// same; the reference runs themselves are left out.
fn finest_runs(plan: &Plan, out: &Path, rows: &[Row]) -> HashMap<usize, usize> {
    let spacing: Vec<bool> = plan
        .vary
        .iter()
        .map(|v| match &v.target {
            Target::Answer(a) => a.label == "Spacing dx,dz",
            Target::Answers(all) => all.iter().any(|a| a.label == "Spacing dx,dz"),
            Target::Engine => false,
        })
        .collect();
    let others = |r: &Row| -> Vec<String> {
        r.rec
            .values
            .iter()
            .zip(&spacing)
            .filter(|(_, s)| !**s)
            .map(|(v, _)| v.clone())
            .collect()
    };
    let done: Vec<(usize, Vec<String>, f64, u64)> = rows
        .iter()
        .filter(|r| !r.rec.failed())
        .filter_map(|r| {
            let dx = RunDir::open(&runner::run_dir(out, r.rec.run)).ok()?.dx();
            Some((r.rec.run, others(r), dx, r.rec.particles))
        })
        .collect();
    let mut map = HashMap::new();
    for (run, key, _, _) in &done {
        let best = done
            .iter()
            .filter(|d| d.1 == *key)
            .min_by(|a, b| a.2.total_cmp(&b.2).then(b.3.cmp(&a.3)).then(a.0.cmp(&b.0)));
        if let Some(b) = best.filter(|b| b.0 != *run) {
            map.insert(*run, b.0);
        }
    }
    if map.is_empty() && !done.is_empty() {
        let at = plan.score.as_ref().map_or("", |s| s.at.as_str());
        eprintln!(
            "sphysics: warning: {at}: [score] \"finest\": no run has a finer spacing than another with the same other settings (vary \"dx, dz\"): nothing scored"
        );
    }
    map
}

/// Surface RMSE at each scored time: the reference's profile at that time against the run's
/// profile at the same time.
fn surface_scores(result: &[Profile], reference: &[Profile], times: &[f64]) -> Scores {
    let copts = CompareOptions::default();
    let tol = |t: f64| 1e-6 * (1.0 + t.abs());
    Scores::from_errors(
        times
            .iter()
            .map(|&t| {
                let r = reference.iter().find(|p| (p.time - t).abs() <= tol(t))?;
                let c = compare_surfaces(result, std::slice::from_ref(r), &copts).ok()?;
                c.rows.first().map(|e| e.rmse)
            })
            .collect(),
    )
}

/// |relative front error| at each scored time t (s): the reference interpolated at t (or at
/// T = t·sqrt(2g/a) when non-dimensional, `scale` = a) against the run's fronts.
fn front_scores(
    result: Vec<FrontRow>,
    reference: &Fronts,
    times: &[f64],
    scale: Option<f64>,
) -> Scores {
    let result = Fronts {
        scaled: reference.scaled,
        rows: result,
    };
    let ts: Vec<f64> = reference.rows.iter().map(|r| r.time).collect();
    let fs: Vec<f64> = reference.rows.iter().map(|r| r.front).collect();
    Scores::from_errors(
        times
            .iter()
            .map(|&t| {
                let time = match scale {
                    Some(a) if reference.scaled => t * (2.0 * front::G / a).sqrt(),
                    _ => t,
                };
                let at = Fronts {
                    scaled: reference.scaled,
                    rows: vec![FrontRow {
                        time,
                        front: interpolate(&ts, &fs, time)?,
                        height: f64::NAN,
                    }],
                };
                let c = compare_fronts(&result, &at, &CompareOptions::default()).ok()?;
                c.rows.first().map(|e| e.rel_error.abs())
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fronts_are_read_at_the_non_dimensional_time() {
        let a = 0.1;
        let k = (2.0 * front::G / a).sqrt();
        // the run's front, non-dimensional: Z = 1 + T
        let result: Vec<FrontRow> = (0..=10)
            .map(|i| {
                let t = i as f64 * 0.1 * k;
                FrontRow {
                    time: t,
                    front: 1.0 + t,
                    height: 0.0,
                }
            })
            .collect();
        // the reference: 10% short of it
        let reference = Fronts {
            scaled: true,
            rows: (0..=10)
                .map(|i| {
                    let t = i as f64 * 0.1 * k;
                    FrontRow {
                        time: t,
                        front: (1.0 + t) / 1.1,
                        height: f64::NAN,
                    }
                })
                .collect(),
        };
        let s = front_scores(result, &reference, &[0.25, 0.5, 5.0], Some(a));
        assert!((s.at(0, 0).unwrap() - 0.1).abs() < 1e-9, "{s:?}");
        assert!((s.at(1, 0).unwrap() - 0.1).abs() < 1e-9);
        assert_eq!(s.at(2, 0), None, "5 s is outside both series");
        assert!((s.error.unwrap() - 0.1).abs() < 1e-9);
    }

    #[test]
    fn surfaces_are_compared_at_the_scored_times_only() {
        let p = |time: f64, h: f64| Profile {
            time,
            x: vec![0.0, 1.0],
            h: vec![h, h],
        };
        let result = [p(0.1, 1.0), p(0.2, 1.0)];
        let reference = [p(0.1, 0.5), p(0.2, 0.75)];
        let s = surface_scores(&result, &reference, &[0.2, 0.15]);
        assert_eq!(s.at(0, 0), Some(0.25));
        assert_eq!(s.at(1, 0), None, "0.15 s is no output instant");
        assert_eq!(s.error, Some(0.25));
    }
}
