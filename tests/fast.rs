//! The fast engine (`--engine fast`) against the parity engine on golden Case1 (short: the dam
//! break to 0.1 s, four PART outputs and EPART, all before the surge reaches the far wall).
//!
//! f32 sums in another order diverge chaotically after impacts, so the comparison is of what a
//! user reads, with these tolerances:
//! - the surge front (the largest fluid x) within one particle spacing `dx` of the parity
//!   run's at every output: the front is made of particles, so one spacing is the resolution
//!   of the quantity itself;
//! - the RMSE of the free surface (highest fluid z in columns `dx` wide) below `dx/2`: half
//!   the resolution of the surface, so a systematic lag of a whole particle layer fails;
//! - the total fluid mass exactly equal (masses are copied, never computed);
//! - the fluid kinetic energy of every ENERGY record within 2 % of the parity run's (the
//!   engines differ by rounding only, which leaves the energy well inside 2 % before impact),
//!   the record times within 1e-4 relative (the variable time step follows the forces).
//!
//! And: the same bytes on 1 and 2 threads, and from the scalar code as from the vector code;
//! `--resume` bit-identical to an uninterrupted fast run; options the engine lacks refused
//! before any file is written.

use sphysics::solver::fast::Engine;
use sphysics::solver::{run, RunOptions};
use std::path::{Path, PathBuf};

mod common;

/// Every output of the two runs `a` and `b` is the same bytes (`what` names the difference).
fn assert_same_outputs(a: &Path, b: &Path, what: &str) {
    for f in common::SHORT_OUTPUTS {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(x == y, "{f}: {what}");
    }
}

/// A scratch folder holding the short inputs of `case`.
fn prepared(case: &str, tag: &str) -> Option<PathBuf> {
    let g = common::golden().join(case).join("short");
    let d = std::env::temp_dir().join(format!("sphysics-fast-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    common::copy_run_inputs(&g, &d, case);
    Some(d)
}

fn opts(engine: Engine) -> RunOptions {
    RunOptions {
        quiet: true,
        engine,
        ..Default::default()
    }
}

fn on_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

/// The numbers of a PART-like file, one row per particle.
fn rows(p: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// nb and the spacing dx from INDAT (lines 27 and 22 of the file the generator wrote).
fn nb_dx(dir: &Path) -> (usize, f64) {
    let t = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let l: Vec<&str> = t.lines().map(str::trim).collect();
    (l[26].parse().unwrap(), l[21].parse().unwrap())
}

/// The highest fluid particle in every column `dx` wide (by column number).
fn surface(fluid: &[&Vec<f64>], dx: f64) -> std::collections::BTreeMap<i64, f64> {
    let mut s = std::collections::BTreeMap::new();
    for r in fluid {
        let k = (r[0] / dx).floor() as i64;
        let e = s.entry(k).or_insert(f64::MIN);
        if r[1] > *e {
            *e = r[1];
        }
    }
    s
}

#[test]
fn case1_fast_matches_parity_before_impact() {
    let (Some(a), Some(b)) = (prepared("Case1", "parity"), prepared("Case1", "fast")) else {
        return;
    };
    run(&a, &opts(Engine::Parity)).unwrap();
    run(&b, &opts(Engine::Fast)).unwrap();
    let (nb, dx) = nb_dx(&a);
    for f in ["PART_0001", "PART_0002", "PART_0003", "PART_0004", "EPART"] {
        let (ra, rb) = (rows(&a.join(f)), rows(&b.join(f)));
        assert_eq!(ra.len(), rb.len(), "{f}: particle count");
        let fa: Vec<_> = ra[nb..].iter().collect();
        let fb: Vec<_> = rb[nb..].iter().collect();
        let front = |v: &[&Vec<f64>]| v.iter().map(|r| r[0]).fold(f64::MIN, f64::max);
        let (xa, xb) = (front(&fa), front(&fb));
        assert!(
            (xa - xb).abs() <= dx,
            "{f}: fronts {xa} (parity) and {xb} (fast) more than dx = {dx} apart"
        );
        let ma: f64 = fa.iter().map(|r| r[6]).sum();
        let mb: f64 = fb.iter().map(|r| r[6]).sum();
        assert_eq!(ma, mb, "{f}: fluid mass");
        let (sa, sb) = (surface(&fa, dx), surface(&fb, dx));
        let d: Vec<f64> = sa
            .iter()
            .filter_map(|(k, za)| sb.get(k).map(|zb| (za - zb).powi(2)))
            .collect();
        let rmse = (d.iter().sum::<f64>() / d.len() as f64).sqrt();
        assert!(
            rmse < 0.5 * dx,
            "{f}: surface RMSE {rmse} not below dx/2 = {}",
            0.5 * dx
        );
        eprintln!("{f}: front parity {xa:.5} fast {xb:.5}, surface RMSE {rmse:.2e} m (dx {dx})");
    }
    let (ea, eb) = (rows(&a.join("ENERGY")), rows(&b.join("ENERGY")));
    assert_eq!(ea.len(), eb.len(), "ENERGY records");
    for (x, y) in ea.iter().zip(&eb) {
        // the variable time step follows the forces, so the record instants move by rounding
        assert!(
            (x[0] - y[0]).abs() <= 1e-4 * x[0].abs().max(1e-3),
            "ENERGY times {} and {}",
            x[0],
            y[0]
        );
        if x[1] > 0.0 {
            let rel = (x[1] - y[1]).abs() / x[1];
            assert!(
                rel < 0.02,
                "t = {}: kinetic energy {} (parity) and {} (fast) differ by {:.2} %",
                x[0],
                x[1],
                y[1],
                100.0 * rel
            );
        }
    }
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

/// Case1 short run twice, `first` in one scratch folder and `second` in another (tags
/// `tags`); every output must be the same bytes (`what` names the difference).
fn same_bytes(tags: [&str; 2], first: impl FnOnce(&Path), second: impl FnOnce(&Path), what: &str) {
    let (Some(a), Some(b)) = (prepared("Case1", tags[0]), prepared("Case1", tags[1])) else {
        return;
    };
    first(&a);
    second(&b);
    assert_same_outputs(&a, &b, what);
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn fast_is_the_same_bytes_on_one_and_two_threads() {
    same_bytes(
        ["t1", "t2"],
        |a| on_threads(1, || run(a, &opts(Engine::Fast))).unwrap(),
        |b| on_threads(2, || run(b, &opts(Engine::Fast))).unwrap(),
        "differs between 1 and 2 threads",
    );
}

#[test]
fn fast_scalar_code_is_the_same_bytes_as_the_vector_code() {
    // the scalar path is what a CPU without AVX2 runs; where the CPU has AVX2 the default run
    // takes the vector path, and both evaluate the same f32 operations in the same order
    let scalar = RunOptions {
        fast_scalar: true,
        ..opts(Engine::Fast)
    };
    same_bytes(
        ["vector", "scalar"],
        |a| run(a, &opts(Engine::Fast)).unwrap(),
        |b| run(b, &scalar).unwrap(),
        "the scalar fast engine differs from the vector one",
    );
}

#[test]
fn fast_resume_continues_bit_identically() {
    let stop = RunOptions {
        stop_after_part: Some(2),
        ..opts(Engine::Fast)
    };
    let resume = RunOptions {
        resume: true,
        ..opts(Engine::Fast)
    };
    same_bytes(
        ["whole", "resumed"],
        |a| run(a, &opts(Engine::Fast)).unwrap(),
        |b| {
            run(b, &stop).unwrap();
            assert!(!b.join("PART_0003").exists());
            run(b, &resume).unwrap();
        },
        "the resumed fast run differs from the whole one",
    );
}

/// Case7 uses Monaghan's repulsive boundary (IBC = 1): refused by name, nothing written.
#[test]
fn fast_refuses_what_it_lacks_before_writing() {
    let Some(d) = prepared("Case7", "refuse") else {
        return;
    };
    let e = run(&d, &opts(Engine::Fast)).unwrap_err().to_string();
    assert!(
        e.contains("IBC = 1") && e.contains("use the default engine"),
        "{e}"
    );
    for f in [
        "DT",
        "ENERGY",
        "PART_0001",
        "sph.out",
        "MovingBodyHistory.out",
    ] {
        assert!(!d.join(f).exists(), "{f} written by a refused run");
    }
    let _ = std::fs::remove_dir_all(&d);
}
