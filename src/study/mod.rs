//! `sphysics study PLAN`: many runs of one deck with some answers varied, each run in its own
//! folder, then one table (`results.csv`), two charts (`accuracy_cost`, `stability`) and a
//! `summary.txt`.
//!
//! - [`plan`]: the TOML plan, the answers it varies and every combination's deck, checked first;
//! - [`runner`]: the runs as child processes sharing the cores, their records, resume;
//! - [`status`]: the small status file a run leaves for the study;
//! - [`failure`]: a failed or unhealthy run classified (non-finite state, time step collapse,
//!   particles leaving the tank, density out of band, cut by the wall-time limit);
//! - [`score`]: errors against the plan's reference (the analysis tools);
//! - [`results`]: the records gathered into `results.csv` and `summary.txt`;
//! - [`charts`]: the PNG and SVG charts.

pub mod charts;
pub mod failure;
pub mod plan;
pub mod results;
pub mod runner;
pub mod score;
pub mod status;

use anyhow::{bail, Context};
use std::io::Write;
use std::path::{Path, PathBuf};

/// What `sphysics study` was asked to do.
#[derive(Debug, Clone, Default)]
pub struct StudyOptions {
    pub out: PathBuf,
    /// the error bound of `summary.txt`
    pub target: Option<f64>,
    /// the wall-time limit of a run and how many run at once
    pub run: runner::RunOpts,
    /// print one command line per run instead of running
    pub emit_jobs: bool,
    /// run only run K (1-based)
    pub only: Option<usize>,
    /// gather the run folders into the CSV and charts without running
    pub collect: bool,
}

/// `'a b'` for a shell; plain words stay as they are.
fn shell_word(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._-+=:,@".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

fn absolute(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// Runs, emits or collects a study.
pub fn study(plan_path: &Path, opts: &StudyOptions) -> anyhow::Result<()> {
    let plan = plan::Plan::load(plan_path)?;
    score::check(&plan)?;
    let n = plan.runs.len();
    if opts.emit_jobs {
        let exe = std::env::current_exe().context("cannot find the sphysics binary")?;
        let mut o = std::io::stdout().lock();
        let wall = opts
            .run
            .max_wall
            .map(|w| format!(" --max-wall {w}"))
            .unwrap_or_default();
        for k in 1..=n {
            let _ = writeln!(
                o,
                "{} study {} --out {} --only {k}{wall}",
                shell_word(&exe.to_string_lossy()),
                shell_word(&absolute(plan_path).to_string_lossy()),
                shell_word(&absolute(&opts.out).to_string_lossy()),
            );
        }
        return Ok(());
    }
    if let Some(k) = opts.only {
        if k < 1 || k > n {
            bail!(
                "--only expects a run number from 1 to {n} ({} has {n} runs), found {k}",
                plan_path.display()
            );
        }
        return runner::run_all(&plan, &opts.out, &[k - 1], &opts.run);
    }
    if !opts.collect {
        let all: Vec<usize> = (0..n).collect();
        runner::run_all(&plan, &opts.out, &all, &opts.run)?;
    } else if !opts.out.is_dir() {
        bail!("{}: no such study folder to collect", opts.out.display());
    }
    collect(&plan, &opts.out, opts.target)
}

/// The CSV, charts and summary from the run folders.
fn collect(plan: &plan::Plan, out: &Path, target: Option<f64>) -> anyhow::Result<()> {
    let mut rows = results::gather(plan, out)?;
    score::score_all(plan, out, &mut rows)?;
    results::write_csv(plan, &rows, &out.join("results.csv"))?;
    let label = score::error_label(plan);
    charts::accuracy_cost(plan, &rows, out, &label)?;
    charts::stability(plan, &rows, out)?;
    let s = results::summary(plan, &rows, target);
    let p = out.join("summary.txt");
    legacy_format::atomic::write_atomic(&p, s.as_bytes())
        .with_context(|| format!("{}: cannot write the summary", p.display()))?;
    let mut o = std::io::stdout().lock();
    let _ = write!(o, "{s}");
    let _ = writeln!(
        o,
        "study: wrote {}, accuracy_cost.png/.svg, stability.png/.svg, summary.txt",
        out.join("results.csv").display()
    );
    Ok(())
}
