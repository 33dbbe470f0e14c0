//! The fast engine against the parity engine (and the Fortran when `SPHYSICS_FORTRAN_BIN` is
//! set), from one run on the same files, on 1 thread and on all of rayon's pool.
//!
//! 1. Case1 (5123 particles) to 0.5 s: golden Case1 short's deck with its end time set to
//!    `SPHYSICS_BENCH_TMAX` (default 0.5 s), generated once; every run (and the Fortran) reads
//!    the same generated files. The engines: parity, fast, and fast-avx2 (the fast engine in
//!    AVX2 at most, [`Simd::Avx2`]: what a CPU without AVX-512 runs; the same code as `fast`
//!    where the CPU has no AVX-512). Seconds, ratios, particle-steps/s, nanoseconds per interaction
//!    (each pair counted once, as the parity engine counts it). The runs are repeated in
//!    rounds (`SPHYSICS_BENCH_REPEAT`, default 3), each round every engine once, the Fortran
//!    right after the fast engine's all-thread run; every ratio is taken within a round, and
//!    the rounds' median and range are printed at the end (the machine's speed drifts by tens
//!    of per cent within minutes, which one round alone cannot tell from a change);
//! 2. a generated tank (Case1's deck at finer spacings: about 10⁴, 10⁵ and 10⁶ particles, a few
//!    steps each): time per particle-step of the fast engine's time loop (all threads) across
//!    the sizes (start-up and file writing left out),
//!    and the bytes per particle of the run's per-particle arrays.
//!
//! The machine may be shared: only ratios measured in the same run mean anything. On Linux
//! every run line also gives the share of the machine's CPU time the host took from it during
//! the run (steal, from /proc/stat), and the summary lists the fast engine's 1 -> all-thread
//! ratio of the rounds in which both of its runs lost under `CALM_STEAL` per cent. Each round
//! also runs as many one-thread fast runs at once as the pool has threads: their gain over one
//! such run alone is what the machine gives independent work on all its cores that round
//! ("machine 1 -> all"), about the most a run on all threads could gain, and the fast engine's
//! own 1 -> all ratio is also printed as a share of it (above 1 where the machine sped up
//! between the one-thread run and the runs at once: the baseline drifts like the rest).
//!
//! Environment: `SPHYSICS_GOLDEN` (default `../shared/golden`), `SPHYSICS_FORTRAN_BIN` (a
//! Fortran SPHYSICS_2D built for Case1), `SPHYSICS_BENCH_TMAX` (the Case1 runs' end time, s),
//! `SPHYSICS_BENCH_STEPS` (cut the Case1 runs), `SPHYSICS_BENCH_REPEAT` (rounds of the Case1
//! runs), `SPHYSICS_BENCH_ENGINES` (the Case1 engines to run, comma-separated, of `parity`,
//! `fast-avx2` and `fast`; default all three),
//! `SPHYSICS_BENCH_TANK` (comma-separated particle counts, default `10000,100000,1000000`;
//! `0` to skip the tank).

use sphysics::solver::fast::{Engine, Simd};
use sphysics::solver::{run_with_stats, RunOptions, RunStats};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[path = "../tests/common/mod.rs"]
mod common;

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-bfast-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A fresh folder holding a copy of the generated run inputs in `src`.
fn prepare(src: &Path, tag: &str) -> PathBuf {
    let d = scratch(tag);
    common::copy_run_inputs(src, &d, "Case1");
    // the generator's record of the positions' precision, which the solver reads
    common::copy_present(src, &d, &["precision_kind.2D"]);
    d
}

/// `deck` with the answer of every line that holds `prompt` replaced by `answer`.
fn answered(deck: &str, prompt: &str, answer: &str) -> String {
    deck.lines()
        .map(|l| {
            if l.contains(prompt) {
                format!("{answer}   \t    \t{prompt}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// Generate `deck` into a scratch folder, as `sphysics gen` does.
fn generated(deck: &str, tag: &str) -> PathBuf {
    let case = legacy_format::deck::parse_deck(&format!("{tag}.txt"), deck).expect("bench deck");
    let d = scratch(tag);
    let mut log = Vec::new();
    sphysics::gen::generate(&case, &d, &d, &mut log).expect("bench generation");
    d
}

/// The CPU seconds the host has taken from this virtual machine since it booted ("steal",
/// the eighth number of /proc/stat's `cpu` line, summed over the machine's CPUs, in the
/// kernel's USER_HZ ticks: 100 per second, fixed by the Linux ABI); `None` where there is no
/// such file (not Linux) or it cannot be read.
fn steal_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let cpu = stat.lines().find(|l| l.starts_with("cpu "))?;
    let ticks: f64 = cpu.split_whitespace().nth(8)?.parse().ok()?;
    Some(ticks / 100.0)
}

/// The share of the machine's CPU time the host took during a run of `secs` seconds that
/// began when steal was `before`, in per cent (`None` without /proc/stat).
fn steal_share(before: Option<f64>, secs: f64) -> Option<f64> {
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    Some(100.0 * (steal_seconds()? - before?) / (secs * cpus))
}

/// ", steal x.x %" for a run line (nothing without /proc/stat).
fn steal_text(share: Option<f64>) -> String {
    share.map_or(String::new(), |s| format!(", steal {s:.1} %"))
}

fn timed(dir: &Path, threads: usize, opts: &RunOptions) -> (f64, RunStats) {
    let t = Instant::now();
    let st = if threads == rayon::current_num_threads() {
        run_with_stats(dir, opts)
    } else {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_with_stats(dir, opts))
    };
    (
        t.elapsed().as_secs_f64(),
        st.expect("the solver run failed"),
    )
}

/// The steal share (per cent of the machine's CPU time) under which a round counts as calm in
/// the summary: a few tenths of a second of a two-thread Case1 run of some 5 s, on 2 CPUs.
const CALM_STEAL: f64 = 2.0;

fn name(e: Engine, simd: Simd) -> &'static str {
    match (e, simd) {
        (Engine::Parity, _) => "parity",
        (Engine::Fast, Simd::Avx2) => "fast-avx2",
        (Engine::Fast, Simd::Scalar) => "fast-scalar",
        (Engine::Fast, Simd::Best) => "fast",
    }
}

/// The options of a Case1 run of the bench: quiet, no checkpoint, cut at `steps` if given.
fn case1_options(engine: Engine, fast_simd: Simd, steps: Option<u64>) -> RunOptions {
    RunOptions {
        quiet: true,
        checkpoint: false,
        max_steps: steps,
        engine,
        fast_simd,
        ..Default::default()
    }
}

/// Seconds (or a share) by (engine, threads).
type ByRun = std::collections::BTreeMap<(&'static str, usize), f64>;

/// One round of the Case1 runs: both engines on 1 thread and on all threads, then the
/// Fortran (when given) right after the fast engine's all-thread run, then as many one-thread
/// fast runs at once as the pool has threads ([`at_once`]). Seconds by (engine, threads), the
/// Fortran's under ("Fortran", 1), the runs at once under ("at once", all); and the share of
/// the machine's CPU time the host took during each run ([`steal_share`]; none without
/// /proc/stat).
///
/// On a virtual machine whose host is busy, the host takes CPU time from the machine at
/// random moments ("steal"). A one-thread run loses just that time; a run on all threads
/// loses more, since every thread waits at the next barrier for the one that was stopped.
/// Such a round's ratios between thread counts say more of the host than of the code: the
/// steal printed beside every run tells them apart.
fn case1_round(
    src: &Path,
    all: usize,
    steps: Option<u64>,
    fortran: Option<&std::ffi::OsStr>,
    cut: &str,
) -> (ByRun, ByRun) {
    let mut t = std::collections::BTreeMap::new();
    let mut steal = std::collections::BTreeMap::new();
    // a run's seconds and the host's share of the machine during it, under `key`
    let mut record = |key: (&'static str, usize), secs: f64, share: Option<f64>| {
        t.insert(key, secs);
        if let Some(sh) = share {
            steal.insert(key, sh);
        }
    };
    let engines = [
        (Engine::Parity, Simd::Best),
        (Engine::Fast, Simd::Avx2),
        (Engine::Fast, Simd::Best),
    ];
    let only = std::env::var("SPHYSICS_BENCH_ENGINES").ok();
    let chosen = |name: &str| {
        only.as_ref()
            .is_none_or(|o| o.split(',').any(|n| n == name))
    };
    let mut done = std::collections::BTreeSet::new();
    for threads in [1, all] {
        for (e, simd) in engines {
            let name = name(e, simd);
            if !chosen(name) || !done.insert((name, threads)) {
                continue;
            }
            let dir = prepare(src, &format!("{name}{threads}"));
            let opts = case1_options(e, simd, steps);
            let before = steal_seconds();
            let (secs, st) = timed(&dir, threads, &opts);
            let share = steal_share(before, secs);
            println!(
                "  {:9} {threads} thread(s): {:.3} s, {} steps of {} particles, {:.3e} particle-steps/s, {:.1} ns per interaction ({} interactions), {} bytes/particle{}",
                name,
                secs,
                st.steps,
                st.np,
                st.steps as f64 * st.np as f64 / secs,
                secs * 1e9 / st.pairs as f64,
                st.pairs,
                st.bytes / st.np.max(1),
                steal_text(share)
            );
            record((name, threads), secs, share);
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
    if let Some(bin) = fortran {
        let dir = prepare(src, "fortran");
        let before = steal_seconds();
        let t0 = Instant::now();
        let out = std::process::Command::new(bin)
            .current_dir(&dir)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("cannot start SPHYSICS_FORTRAN_BIN");
        let f = t0.elapsed().as_secs_f64();
        let share = steal_share(before, f);
        println!("  Fortran: {f:.3} s ({out}){}{cut}", steal_text(share));
        record(("Fortran", 1), f, share);
        let _ = std::fs::remove_dir_all(&dir);
    }
    if all > 1 && chosen("fast") {
        let before = steal_seconds();
        let (secs, steps_done) = at_once(src, all, steps);
        let share = steal_share(before, secs);
        println!(
            "  fast      {all} one-thread runs at once: {secs:.3} s the slowest, {:.3e} particle-steps/s in all{}",
            all as f64 * steps_done / secs,
            steal_text(share)
        );
        record(("at once", all), secs, share);
    }
    (t, steal)
}

/// `n` runs of the fast engine at once, each on a pool of one thread in its own folder: the
/// seconds of the slowest, and the particle-steps of one run. Against one such run alone, the
/// gain the machine gives independent work on `n` cores in this round: what a run on `n`
/// threads could gain at most, with no data shared between its threads. (On a virtual
/// machine the host may place two virtual CPUs on one physical core's two hardware threads,
/// or share their caches and memory bandwidth with other guests: then this falls below `n`.)
fn at_once(src: &Path, n: usize, steps: Option<u64>) -> (f64, f64) {
    let dirs: Vec<PathBuf> = (0..n).map(|k| prepare(src, &format!("once{k}"))).collect();
    let opts = case1_options(Engine::Fast, Simd::Best, steps);
    let runs: Vec<(f64, RunStats)> = std::thread::scope(|sc| {
        let handles: Vec<_> = dirs
            .iter()
            .map(|d| sc.spawn(|| timed(d, 1, &opts)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a run at once panicked"))
            .collect()
    });
    for d in &dirs {
        let _ = std::fs::remove_dir_all(d);
    }
    let slowest = runs.iter().map(|r| r.0).fold(0.0, f64::max);
    let st = &runs[0].1;
    (slowest, st.steps as f64 * st.np as f64)
}

fn main() {
    let golden = std::env::var_os("SPHYSICS_GOLDEN")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"));
    let short = golden.join("Case1").join("short").join("Case1.txt");
    let Ok(deck) = std::fs::read_to_string(&short) else {
        eprintln!(
            "golden deck not found at {}, bench skipped",
            short.display()
        );
        return;
    };
    let all = rayon::current_num_threads();
    let steps = std::env::var("SPHYSICS_BENCH_STEPS")
        .ok()
        .and_then(|s| s.parse().ok());
    let tmax: f64 = std::env::var("SPHYSICS_BENCH_TMAX")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.5);
    // the deck's own output interval
    let out = deck
        .lines()
        .find(|l| l.contains("Input the tmax and out"))
        .and_then(|l| {
            l.split_whitespace()
                .next()?
                .split(',')
                .nth(1)
                .map(String::from)
        })
        .expect("Case1's deck answers tmax and out");
    let src = generated(
        &answered(&deck, "Input the tmax and out", &format!("{tmax},{out}")),
        "case1",
    );
    println!(
        "Case1 to {tmax} s, {all} thread(s) in the pool; a shared machine: compare ratios only"
    );
    let reps: usize = std::env::var("SPHYSICS_BENCH_REPEAT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3)
        .max(1);
    let fortran = std::env::var_os("SPHYSICS_FORTRAN_BIN");
    let cut = if steps.is_some() && fortran.is_some() {
        " (not comparable: the Rust runs were cut at SPHYSICS_BENCH_STEPS)"
    } else {
        ""
    };
    // every ratio of a round is taken between runs of that round, minutes apart at most
    let mut ratios: std::collections::BTreeMap<String, Vec<f64>> = Default::default();
    let mut calm_scaling = Vec::new();
    for round in 1..=reps {
        println!("round {round} of {reps}:");
        let (t, steal) = case1_round(&src, all, steps, fortran.as_deref(), cut);
        let r = |a: &str, ta: usize, b: &str, tb: usize| Some(t.get(&(a, ta))? / t.get(&(b, tb))?);
        let all_t = format!("{all} threads");
        let named = [
            (
                "parity/fast, 1 thread".to_string(),
                r("parity", 1, "fast", 1),
            ),
            (
                format!("parity/fast, {all_t}"),
                r("parity", all, "fast", all),
            ),
            (format!("fast 1 -> {all_t}"), r("fast", 1, "fast", all)),
            (
                format!("machine 1 -> {all_t} (fast one-thread runs at once)"),
                r("fast", 1, "at once", all).map(|v| v * all as f64),
            ),
            (
                format!("fast 1 -> {all_t} / the machine's"),
                r("fast", 1, "fast", all)
                    .zip(r("fast", 1, "at once", all))
                    .map(|(f, m)| f / (m * all as f64)),
            ),
            (
                "fast-avx2/fast, 1 thread".to_string(),
                r("fast-avx2", 1, "fast", 1),
            ),
            (
                format!("fast-avx2/fast, {all_t}"),
                r("fast-avx2", all, "fast", all),
            ),
            (
                format!("parity 1 -> {all_t}"),
                r("parity", 1, "parity", all),
            ),
            (
                "Fortran/fast, 1 thread".to_string(),
                r("Fortran", 1, "fast", 1),
            ),
            (
                format!("Fortran/fast, {all_t}"),
                r("Fortran", 1, "fast", all),
            ),
            (
                format!("Fortran/parity, {all_t}"),
                r("Fortran", 1, "parity", all),
            ),
        ];
        let line: Vec<String> = named
            .iter()
            .filter_map(|(k, v)| Some(format!("{k} {:.2}", (*v)?)))
            .collect();
        println!("  ratios: {}{cut}", line.join("; "));
        // the fast engine's 1 -> all-thread ratio of a round in which the host took under
        // CALM_STEAL per cent of the machine during both runs
        let calm = [("fast", 1), ("fast", all)]
            .iter()
            .all(|k| steal.get(k).is_some_and(|&s| s < CALM_STEAL));
        if calm {
            if let Some(v) = r("fast", 1, "fast", all) {
                calm_scaling.push(v);
            }
        }
        for (k, v) in named {
            if let Some(v) = v {
                ratios.entry(k).or_default().push(v);
            }
        }
    }
    if reps > 1 {
        println!("median (smallest-largest) of the {reps} rounds' ratios{cut}:");
        for (k, mut v) in ratios {
            v.sort_by(f64::total_cmp);
            let m = if v.len() % 2 == 1 {
                v[v.len() / 2]
            } else {
                0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
            };
            println!("  {k}: {m:.2} ({:.2}-{:.2})", v[0], v[v.len() - 1]);
        }
    }
    if steal_seconds().is_some() {
        let v: Vec<String> = calm_scaling.iter().map(|v| format!("{v:.2}")).collect();
        println!(
            "fast 1 -> {all} threads in the rounds whose two fast runs lost under {CALM_STEAL} % of the machine to the host (steal): {} of {reps}{}{}",
            v.len(),
            if v.is_empty() { "" } else { ", " },
            v.join(", ")
        );
    }
    let _ = std::fs::remove_dir_all(&src);
    let sizes: Vec<f64> = std::env::var("SPHYSICS_BENCH_TANK")
        .unwrap_or_else(|_| "10000,100000,1000000".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .filter(|&n: &f64| n > 0.0)
        .collect();
    if sizes.is_empty() {
        return;
    }
    println!("generated tank (Case1's deck at a finer spacing), fast engine on {all} thread(s):");
    let mut per = Vec::new();
    for n in sizes {
        let dx = 0.03 * (5123.0 / n).sqrt();
        let dir = generated(
            &answered(&deck, "Spacing dx,dz", &format!("{dx},{dx}")),
            &format!("tank{n}"),
        );
        let steps = ((2.0e6 / n) as u64).clamp(3, 40);
        let opts = RunOptions {
            quiet: true,
            checkpoint: false,
            max_steps: Some(steps),
            engine: Engine::Fast,
            ..Default::default()
        };
        let (_, st) = timed(&dir, all, &opts);
        let secs = st.loop_secs;
        let ns = secs * 1e9 / (st.steps as f64 * st.np as f64);
        println!(
            "  {:8} particles (dx {dx:.5} m): {} steps in {secs:.3} s, {ns:.1} ns per particle-step, {:.1} ns per interaction, {} bytes/particle",
            st.np,
            st.steps,
            secs * 1e9 / st.pairs as f64,
            st.bytes / st.np.max(1)
        );
        per.push(ns);
        let _ = std::fs::remove_dir_all(&dir);
    }
    let (lo, hi) = per
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    println!("  largest/smallest time per particle-step: {:.2}", hi / lo);
}
