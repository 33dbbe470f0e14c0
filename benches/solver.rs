//! Solver throughput on a golden case (default Case1 short: 5123 particles, 0.1 s of physical
//! time, 473 predictor–corrector steps). Prints particle-steps/s and neighbour interactions/s,
//! on one thread (the sequential sweep) and on every core of rayon's pool (`RAYON_NUM_THREADS`),
//! and the ratio of the two; the files of both runs are the same bytes.
//!
//! Environment:
//! - `SPHYSICS_GOLDEN`: the golden folder (default `../shared/golden`);
//! - `SPHYSICS_BENCH_CASE`: e.g. `Case2` (default `Case1`), the `short/` inputs are used;
//! - `SPHYSICS_BENCH_STEPS`: stop after this many steps (default: run the case to its tmax);
//! - `SPHYSICS_FORTRAN_BIN`: a Fortran SPHYSICS_2D built for that case; it is timed on the same
//!   files (to tmax, so leave SPHYSICS_BENCH_STEPS unset for a fair ratio) and the ratio printed.

use sphysics::solver::{run_with_stats, RunOptions};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[path = "../tests/common/mod.rs"]
mod common;

fn prepare(src: &Path, tag: &str, case: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-bench-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    common::copy_run_inputs(src, &d, case);
    d
}

fn main() {
    let golden = std::env::var_os("SPHYSICS_GOLDEN")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"));
    let case = std::env::var("SPHYSICS_BENCH_CASE").unwrap_or_else(|_| "Case1".into());
    let src = golden.join(&case).join("short");
    if !src.is_dir() {
        eprintln!("golden files not found at {}, bench skipped", src.display());
        return;
    }
    let steps = std::env::var("SPHYSICS_BENCH_STEPS")
        .ok()
        .and_then(|s| s.parse().ok());
    let opts = RunOptions {
        quiet: true,
        checkpoint: false,
        max_steps: steps,
        ..Default::default()
    };
    // the same run on one thread (the sequential sweep) and on every core
    let mut secs_by_threads = Vec::new();
    let all = rayon::current_num_threads();
    for threads in [1, all] {
        if threads == 1 && all == 1 && !secs_by_threads.is_empty() {
            break;
        }
        let dir = prepare(&src, &format!("rust{threads}"), &case);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let t = Instant::now();
        let st = pool
            .install(|| run_with_stats(&dir, &opts))
            .expect("the solver run failed");
        let secs = t.elapsed().as_secs_f64();
        let ps = st.steps as f64 * st.np as f64;
        println!(
            "{case} on {threads} thread(s): {} steps of {} particles in {:.3} s: {:.3e} particle-steps/s, {:.3e} neighbour interactions/s ({} interactions in {} ac sweeps)",
            st.steps,
            st.np,
            secs,
            ps / secs,
            st.pairs as f64 / secs,
            st.pairs,
            st.kernel_calls
        );
        let _ = std::fs::remove_dir_all(&dir);
        secs_by_threads.push((threads, secs));
    }
    let (_, seq) = secs_by_threads[0];
    let (all, secs) = *secs_by_threads.last().unwrap();
    if secs_by_threads.len() > 1 {
        println!("1-thread time / {all}-thread time = {:.2}", seq / secs);
    }
    if let Some(bin) = std::env::var_os("SPHYSICS_FORTRAN_BIN") {
        let fdir = prepare(&src, "fortran", &case);
        let t = Instant::now();
        let out = std::process::Command::new(&bin)
            .current_dir(&fdir)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("cannot start SPHYSICS_FORTRAN_BIN");
        let fsecs = t.elapsed().as_secs_f64();
        println!(
            "Fortran {}: {:.3} s ({}); Fortran time / Rust time = {:.2} on {all} thread(s), {:.2} on 1{}",
            Path::new(&bin).display(),
            fsecs,
            out,
            fsecs / secs,
            fsecs / seq,
            if steps.is_some() {
                " (not comparable: the Rust run was cut at SPHYSICS_BENCH_STEPS)"
            } else {
                ""
            }
        );
        let _ = std::fs::remove_dir_all(&fdir);
    }
}
