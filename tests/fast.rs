//! The fast engine (`--engine fast`) against the parity engine on golden Case1 (short: the dam
//! break to 0.1 s, four PART outputs and EPART, all before the surge reaches the far wall) and
//! on the Cruchaga dam break at 0.0025 m to 0.05 s (see its test for why not later).
//!
//! f32 sums in another order diverge chaotically after impacts, so the comparison is of what a
//! user reads, with these tolerances:
//! - the surge front (the largest fluid x) within one particle spacing `dx` of the parity
//!   run's at every output: the front is made of particles, so one spacing is the resolution
//!   of the quantity itself;
//! - the RMSE of the free surface (`sphysics surface`: the highest fluid particle with two
//!   fluid neighbours in bins `dx` wide, so that lone droplets do not count) below `dx/2`:
//!   half the resolution of the surface, so a systematic lag of a whole particle layer fails;
//! - the total fluid mass exactly equal (masses are copied, never computed);
//! - the fluid kinetic energy of every ENERGY record within 2 % of the parity run's (the
//!   engines differ by rounding only, which leaves the energy well inside 2 % before impact),
//!   the record times within one time step (a record is written at the first step past its
//!   instant, and the variable time step follows the forces).
//!
//! And: the same bytes on 1 and 2 threads, and from the scalar code as from the vector code;
//! `--resume` bit-identical to an uninterrupted fast run; options the engine lacks refused
//! before any file is written.

use sphysics::analysis::run::{Frame, RunDir};
use sphysics::analysis::surface::{self, SurfaceOptions};
use sphysics::solver::fast::{Engine, Simd};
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

#[test]
fn case1_fast_matches_parity_before_impact() {
    let (Some(a), Some(b)) = (prepared("Case1", "parity"), prepared("Case1", "fast")) else {
        return;
    };
    run(&a, &opts(Engine::Parity)).unwrap();
    run(&b, &opts(Engine::Fast)).unwrap();
    assert_matches_before_impact(&a, &b, f64::INFINITY);
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

/// The Cruchaga dam break at 0.0025 m (`inputs/cruchaga_dx0.0025.txt`, 5,379 particles, the
/// cubic spline, laminar viscosity, a gate lifted at 0.86 m/s) to t = 0.05 s. Here the first
/// impact is the water jetting out under the rising gate, from about 0.03 s: from then on
/// rounding differences grow tenfold every 0.01 s, and the parity engine itself, run with
/// double instead of single positions (both precisions of SPHysics), has its front 2.6 mm
/// (one spacing) away at 0.06 s and a surface RMSE of 1.4 mm (over dx/2) at 0.07 s. So the
/// comparison stops at 0.05 s, the last output the tolerances can tell a fault from rounding.
#[test]
fn cruchaga_fast_matches_parity_before_impact() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let deck = root.join("inputs/cruchaga_dx0.0025.txt");
    let text = std::fs::read_to_string(&deck).unwrap();
    let text = text.replacen("\n0.5,0.01 ", "\n0.05,0.01 ", 1);
    assert!(text.contains("\n0.05,0.01 "), "the deck's time line moved");
    let case = sphysics::legacy_format::deck::parse_deck("cruchaga", &text).unwrap();
    let dirs = ["parity", "fast"].map(|tag| {
        let d =
            std::env::temp_dir().join(format!("sphysics-fast-cru-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        sphysics::gen::generate(&case, &root.join("inputs"), &d, &mut std::io::sink()).unwrap();
        d
    });
    run(&dirs[0], &opts(Engine::Parity)).unwrap();
    run(&dirs[1], &opts(Engine::Fast)).unwrap();
    assert_matches_before_impact(&dirs[0], &dirs[1], 0.42 - 0.05);
    for d in dirs {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// The tolerances of this file's header, between the parity run `a` and the fast run `b`, at
/// every PART file and EPART and every ENERGY record; every parity front must stay below
/// `x_wall` (the comparison is of the flow before impact).
fn assert_matches_before_impact(a: &Path, b: &Path, x_wall: f64) {
    let (nb, dx) = nb_dx(a);
    let mut frames: Vec<String> = (1..)
        .map(|k| format!("PART_{k:04}"))
        .take_while(|f| a.join(f).is_file())
        .collect();
    frames.push("EPART".into());
    assert!(frames.len() >= 2, "{}: no PART file", a.display());
    let profile = |d: &Path, f: &str| {
        let run = RunDir::open(d).unwrap();
        let frame = Frame {
            index: 0,
            time: 0.0,
            path: d.join(f),
        };
        let s = run.read(&frame).unwrap();
        surface::profile(&s, run.dx(), &SurfaceOptions::default())
    };
    for f in &frames {
        let (ra, rb) = (rows(&a.join(f)), rows(&b.join(f)));
        assert_eq!(ra.len(), rb.len(), "{f}: particle count");
        let fa: Vec<_> = ra[nb..].iter().collect();
        let fb: Vec<_> = rb[nb..].iter().collect();
        let front = |v: &[&Vec<f64>]| v.iter().map(|r| r[0]).fold(f64::MIN, f64::max);
        let (xa, xb) = (front(&fa), front(&fb));
        assert!(xa < x_wall, "{f}: the parity front {xa} reached {x_wall}");
        assert!(
            (xa - xb).abs() <= dx,
            "{f}: fronts {xa} (parity) and {xb} (fast) more than dx = {dx} apart"
        );
        let ma: f64 = fa.iter().map(|r| r[6]).sum();
        let mb: f64 = fb.iter().map(|r| r[6]).sum();
        assert_eq!(ma, mb, "{f}: fluid mass");
        let (sa, sb) = (profile(a, f), profile(b, f));
        let d: Vec<f64> =
            sa.x.iter()
                .zip(&sa.h)
                .filter_map(|(&x, ha)| sb.at(x).map(|hb| (ha - hb).powi(2)))
                .collect();
        let rmse = (d.iter().sum::<f64>() / d.len() as f64).sqrt();
        assert!(
            rmse < 0.5 * dx,
            "{f}: surface RMSE {rmse} not below dx/2 = {}",
            0.5 * dx
        );
        eprintln!("{f}: front parity {xa:.5} fast {xb:.5}, surface RMSE {rmse:.2e} m (dx {dx})");
    }
    // an ENERGY record is written at the first step past its output instant, and the variable
    // time step follows the forces, so rounding may move a record by up to one step: the
    // largest step of the parity run (DT's dt_new column, one row per output)
    let dt_max = std::fs::read_to_string(a.join("DT"))
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().nth(3)?.parse::<f64>().ok())
        .fold(0.0, f64::max);
    assert!(dt_max > 0.0, "{}: no time step in DT", a.display());
    let (ea, eb) = (rows(&a.join("ENERGY")), rows(&b.join("ENERGY")));
    assert_eq!(ea.len(), eb.len(), "ENERGY records");
    for (x, y) in ea.iter().zip(&eb) {
        assert!(
            (x[0] - y[0]).abs() <= 1.01 * dt_max,
            "ENERGY times {} and {}: more than one step ({dt_max} s) apart",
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
    // the scalar path is what a CPU without AVX2 runs; where the CPU has AVX2 (or AVX-512) the
    // default run takes the vector path, and both evaluate the same f32 operations in the
    // same order
    let scalar = RunOptions {
        fast_simd: Simd::Scalar,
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
fn fast_avx2_code_is_the_same_bytes_as_the_widest_code() {
    // a CPU with AVX2 but not AVX-512 runs the eight-lane chunks only; where the CPU has
    // AVX-512 the default run evaluates sixteen lanes at a time and must add the same sums in
    // the same order (on a CPU without AVX-512 both runs take the same path)
    let avx2 = RunOptions {
        fast_simd: Simd::Avx2,
        ..opts(Engine::Fast)
    };
    same_bytes(
        ["widest", "avx2"],
        |a| run(a, &opts(Engine::Fast)).unwrap(),
        |b| run(b, &avx2).unwrap(),
        "the AVX2 fast engine differs from the widest vector code",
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

/// Deck answers by line: `(deck line, answer)`.
type Answers = &'static [(usize, &'static str)];

/// `inputs/dambreak_tiny.txt` with answers replaced (`(deck line, new answer)`) and lines
/// inserted after others (`(deck line, answer)`), generated into a scratch folder `tag`.
fn tiny_variant(tag: &str, set: &[(usize, &str)], insert: &[(usize, &str)]) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("inputs/dambreak_tiny.txt")).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for &(n, v) in set {
        let note = lines[n - 1].split_once(' ').map_or("", |(_, r)| r);
        lines[n - 1] = format!("{v} {note}");
    }
    for &(n, v) in insert.iter().rev() {
        lines.insert(n, v.to_string());
    }
    let case = sphysics::legacy_format::deck::parse_deck(tag, &lines.join("\n")).unwrap();
    let d = std::env::temp_dir().join(format!("sphysics-fast-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    sphysics::gen::generate(&case, &root.join("inputs"), &d, &mut std::io::sink()).unwrap();
    d
}

/// Every option the fast engine lacks, one deck answer changed at a time: refused before any
/// file is written, the message naming the option and its INDAT line (the line numbers of
/// `sphysics::legacy_format::indat`: the kernel correction is on line 40).
#[test]
fn fast_refuses_each_option_it_lacks_by_name_and_line() {
    let cases: [(&str, Answers, Answers, &str); 7] = [
        (
            "verlet",
            &[(3, "2")],
            &[(3, "40")],
            "INDAT line 2: time stepping i_algorithm = 2",
        ),
        (
            "beeman",
            &[(3, "4")],
            &[],
            "INDAT line 2: time stepping i_algorithm = 4",
        ),
        (
            "sps",
            &[(6, "3"), (7, "1.0e-6")],
            &[],
            "INDAT line 4: viscosity i_viscos = 3",
        ),
        (
            "repulsive",
            &[(12, "1"), (13, "0")],
            &[],
            "INDAT line 5: boundary IBC = 1",
        ),
        (
            "periodic",
            &[(19, "1,0,0")],
            &[],
            "INDAT line 6: x-periodic",
        ),
        (
            "kc1",
            &[(5, "1")],
            &[],
            "INDAT line 40: kernel correction i_kernelcorrection = 1",
        ),
        (
            "kc2",
            &[(5, "2")],
            &[],
            "INDAT line 40: kernel correction i_kernelcorrection = 2",
        ),
    ];
    for (tag, set, insert, want) in cases {
        let d = tiny_variant(&format!("refuse-{tag}"), set, insert);
        let e = run(&d, &opts(Engine::Fast)).unwrap_err().to_string();
        assert!(
            e.contains(want) && e.contains("use the default engine"),
            "{tag}: {e}"
        );
        for f in ["DT", "ENERGY", "PART_0001", "sph.out"] {
            assert!(!d.join(f).exists(), "{tag}: {f} written by a refused run");
        }
        let _ = std::fs::remove_dir_all(&d);
    }
}
