//! The solver on option combinations the demo decks do not use, against the Fortran.
//!
//! Each deck is derived AT TEST TIME from a golden short deck (`$SPHYSICS_GOLDEN/CaseN/short/
//! CaseN.txt`) by line edits (the answer before the comment is replaced, or a line deleted or
//! inserted), generated with `sphysics::gen` and run with the solver in a temporary folder.
//! Every output file is compared by SHA-256 with what the original Fortran (SPHYSICSgen_2D +
//! SPHYSICS_2D built with gfortran -O3 from that same deck) wrote: `tests/data/run_derived/
//! <test>.sha256`, one `sha256sum` file per deck (`sha256sum -c` checks a run folder with it). Also: the Beeman scheme (no Fortran reference, see
//! `src/solver/beeman.rs`) and a run whose time stops advancing.

use sphysics::solver::{run, RunOptions};
use std::path::Path;

mod common;
use common::{assert_none, golden, hash_table, sha256_mismatches, sphysics, TempDir};

/// A line edit of a golden deck; line numbers are those of the golden deck (1-based).
#[derive(Clone, Copy)]
enum Edit {
    /// replace the answer (the first blank-delimited token) of the line
    Set(usize, &'static str),
    Delete(usize),
    InsertAfter(usize, &'static str),
}
use Edit::*;

fn derive_deck(golden: &str, edits: &[Edit]) -> String {
    let lines: Vec<&str> = golden.split('\n').collect();
    let mut out = Vec::new();
    for (k, l) in lines.iter().enumerate() {
        let n = k + 1;
        let mut line = l.to_string();
        let mut keep = true;
        for e in edits {
            match *e {
                Set(m, v) if m == n => {
                    let t = l.trim_start();
                    assert_eq!(t.len(), l.len(), "deck line {n} starts with blanks");
                    let end = t.find(char::is_whitespace).unwrap_or(t.len());
                    line = format!("{v}{}", &t[end..]);
                }
                Delete(m) if m == n => keep = false,
                _ => {}
            }
        }
        if keep {
            out.push(line);
        }
        for e in edits {
            if let InsertAfter(m, v) = *e {
                if m == n {
                    out.push(v.to_string());
                }
            }
        }
    }
    out.join("\n")
}

fn quiet() -> RunOptions {
    RunOptions {
        quiet: true,
        ..Default::default()
    }
}

/// Writes the derived deck of golden `CaseN` into a fresh folder and generates it there.
fn generate(root: &Path, tag: &str, case: u32, edits: &[Edit]) -> TempDir {
    let g = root.join(format!("Case{case}/short/Case{case}.txt"));
    let text = std::fs::read_to_string(&g).unwrap_or_else(|e| panic!("{}: {e}", g.display()));
    let deck = derive_deck(&text, edits);
    let dir = TempDir::new(&format!("derived-{tag}"));
    let name = format!("Case{case}.txt");
    std::fs::write(dir.join(&name), &deck).unwrap();
    let parsed = legacy_format::deck::parse_deck(&name, &deck)
        .unwrap_or_else(|e| panic!("{tag}: the derived deck does not parse: {e}"));
    // the side data the solver reads (Case4's measured paddle motion, Case7's focused wave)
    for f in ["Benchmark_4_run30.txt", "FocusWavePaddle.dat"] {
        let src = root.join(format!("Case{case}/short/{f}"));
        if src.exists() {
            std::fs::copy(&src, dir.join(f)).unwrap();
        }
    }
    let mut log = Vec::new();
    sphysics::gen::generate(&parsed, &dir, &dir, &mut log)
        .unwrap_or_else(|e| panic!("{tag}: the generator failed: {e:#}"));
    dir
}

/// Every file of `tests/data/run_derived/<table>.sha256` must have its SHA-256; no PART, VORT,
/// DETPART, EPART or fort.* file may be extra.
fn compare(tag: &str, dir: &Path, table: &str) {
    let table = hash_table(&format!("run_derived/{table}.sha256"));
    let mut errs = sha256_mismatches(tag, dir, &table);
    for e in std::fs::read_dir(dir).unwrap() {
        let n = e.unwrap().file_name().into_string().unwrap();
        let output = ["PART_", "VORT_", "DETPART_", "fort."]
            .iter()
            .any(|p| n.starts_with(p))
            || n == "EPART";
        if output && !table.iter().any(|(t, _)| *t == n) {
            errs.push(format!(
                "{tag}: {n} was written, the Fortran did not write it"
            ));
        }
    }
    assert_none(tag, &errs);
}

/// Derives, generates and runs deck `tag`; compares with its table.
fn derived(tag: &str, case: u32, edits: &[Edit]) {
    let dir = generate(&golden(), tag, case, edits);
    run(&dir, &quiet()).unwrap_or_else(|e| panic!("{tag}: the run failed: {e:#}"));
    compare(tag, &dir, tag);
}

const VERLET_LINE: &str = "40                      ndt_VerletPerform ?";

/// A test that runs the derived deck `$fn` and compares with `run_derived/$fn.sha256`.
macro_rules! derived_test {
    ($(#[$m:meta])* $fn:ident, $case:expr, [$($e:expr),* $(,)?]) => {
        $(#[$m])*
        #[test]
        #[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
        fn $fn() {
            derived(stringify!($fn), $case, &[$($e),*]);
        }
    };
}

derived_test!(case1_gaussian, 1, [Set(2, "1")]);
derived_test!(case1_quadratic, 1, [Set(2, "2")]);
derived_test!(case1_cubic, 1, [Set(2, "3")]);
derived_test!(case1_shepard, 1, [Set(4, "1")]);
derived_test!(case1_nofilter, 1, [Set(4, "0"), Delete(5)]);
derived_test!(case1_laminar, 1, [Set(7, "2"), Set(8, "1.0e-6")]);
derived_test!(case1_sps, 1, [Set(7, "3"), Set(8, "1.0e-6")]);
derived_test!(case1_symplectic, 1, [Set(3, "3")]);
derived_test!(
    case1_verlet,
    1,
    [Set(3, "2"), InsertAfter(3, VERLET_LINE), Set(14, "1")]
);
derived_test!(case1_kc, 1, [Set(6, "1")]);
derived_test!(case1_kgc, 1, [Set(6, "2")]);
derived_test!(case1_double, 1, [Set(39, "2")]);
derived_test!(case1_monaghan, 1, [Set(13, "1"), Set(14, "1.0e-5")]);
derived_test!(case2_wendland, 2, [Set(2, "5")]);
derived_test!(case1_morris, 1, [Set(10, "3")]);
derived_test!(case1_vort, 1, [Set(9, "1")]);
derived_test!(case1_detpart, 1, [Set(33, "0.005,0.02,0.06")]);
derived_test!(
    case1_vort_detpart,
    1,
    [Set(9, "1"), Set(33, "0.005,0.02,0.06")]
);
derived_test!(
    case3_piston,
    3,
    [Set(24, "1"), Delete(26), Delete(27), Set(31, "0.05")]
);
derived_test!(
    /// repulsive boundary + symplectic + SPS + Shepard + double, with KC
    case3_kc,
    3,
    [Set(6, "1")]
);
derived_test!(
    /// KGC with the repulsive boundary (its boundary particles keep L = 0)
    case3_kgc,
    3,
    [Set(6, "2")]
);
derived_test!(case2_kc, 2, [Set(5, "1")]);

/// A Riemann solver with a kernel correction on Monaghan's repulsive boundary (laminar viscosity):
/// the edits of Case1, then kernel correction `$kc` and `iRiemannSolver = $rs`.
macro_rules! riemann_kc_test {
    ($(#[$m:meta])* $fn:ident, $kc:expr, $rs:expr) => {
        derived_test!(
            $(#[$m])*
            $fn,
            1,
            [
                Set(6, $kc),
                Set(7, "2"),
                Set(8, "1.0e-6"),
                Set(13, "1"),
                Set(14, "1.0e-5"),
                Set(37, $rs),
                InsertAfter(37, TVD_LINE),
            ]
        );
    };
}
const TVD_LINE: &str = "0,1.3   TVD, beta_lim";
riemann_kc_test!(
    /// non-conservative solver with KC (ac_KC_2D around the plain ac_main)
    case1_riemann_nc_kc,
    "1",
    "2"
);
riemann_kc_test!(
    /// non-conservative solver with KGC
    case1_riemann_nc_kgc,
    "2",
    "2"
);
riemann_kc_test!(
    /// conservative solver with KC (ac_KC_2D around the conservative ac_main)
    case1_riemann_c_kc,
    "1",
    "1"
);
derived_test!(
    /// non-conservative solver with floating bodies on Monaghan's boundary
    /// (celij/self_BC_Monaghan_FloatingBodies_RiemannNonConservative_2D), laminar viscosity
    case8_riemann_nc_monaghan_floating,
    8,
    [
        Set(7, "2"),
        Set(8, "1.0e-6"),
        Set(13, "1"),
        Set(14, "1.0e-5"),
        Set(56, "0.02,0.005"),
        Set(62, "2"),
        InsertAfter(62, TVD_LINE),
    ]
);
riemann_kc_test!(
    /// conservative solver with KGC (the correction matrices before the conservative ac_main)
    case1_riemann_c_kgc,
    "2",
    "1"
);
derived_test!(
    case2_verlet_vort,
    2,
    [
        Set(3, "2"),
        InsertAfter(3, "25                      ndt_VerletPerform ?"),
        Set(8, "1")
    ]
);
derived_test!(
    case1_kgc_double_detpart,
    1,
    [Set(6, "2"), Set(39, "2"), Set(33, "0.01,0.03,0.07")]
);
derived_test!(
    /// repulsive boundary + predictor-corrector + SPS + Shepard + double + quadratic (Case4,
    /// with its measured paddle motion), with KC and vorticity
    case4_kc_vort,
    4,
    [Set(6, "1"), Set(9, "1")]
);
derived_test!(
    /// floating bodies with Dalrymple's boundary, with KGC
    case8_kgc,
    8,
    [Set(6, "2")]
);
derived_test!(
    case1_verlet_monaghan,
    1,
    [
        Set(3, "2"),
        InsertAfter(3, VERLET_LINE),
        Set(13, "1"),
        Set(14, "1.0e-5")
    ]
);
derived_test!(
    /// vorticity with the repulsive boundary, laminar viscosity and Shepard's filter
    case1_vort_monaghan_laminar,
    1,
    [
        Set(9, "1"),
        Set(13, "1"),
        Set(14, "1.0e-5"),
        Set(7, "2"),
        Set(8, "1.0e-6"),
        Set(4, "1")
    ]
);
derived_test!(
    /// Verlet with floating bodies (their half step dt2 stays 0 under Verlet)
    case8_verlet,
    8,
    [Set(3, "2"), InsertAfter(3, VERLET_LINE), Set(14, "1")]
);
derived_test!(
    case1_gaussian_verlet_double,
    1,
    [
        Set(2, "1"),
        Set(3, "2"),
        Set(14, "1"),
        InsertAfter(3, "17                      ndt_VerletPerform ?"),
        Set(39, "2")
    ]
);
derived_test!(
    /// Verlet with the repulsive boundary, SPS, Shepard, double, flap paddle
    case3_verlet,
    3,
    [Set(3, "2"), InsertAfter(3, VERLET_LINE)]
);
derived_test!(
    /// KGC with the Gaussian kernel and SPS
    case1_kgc_gaussian_sps,
    1,
    [Set(6, "2"), Set(2, "1"), Set(7, "3"), Set(8, "1.0e-6")]
);
derived_test!(
    /// the Gaussian kernel (tensile correction) with the repulsive boundary, symplectic
    case1_gaussian_monaghan_symplectic,
    1,
    [Set(2, "1"), Set(3, "3"), Set(13, "1"), Set(14, "1.0e-5")]
);
derived_test!(
    /// Shepard's filter added to Case2 (a new ndt_FilterPerform line), quadratic, laminar, double
    case2_quadratic_shepard_laminar_double,
    2,
    [
        Set(2, "2"),
        Set(4, "1"),
        InsertAfter(4, "30                      ndt_FilterPerform ?"),
        Set(6, "2"),
        Set(7, "1.0e-6"),
        Set(46, "2")
    ]
);
derived_test!(
    /// the non-conservative Riemann solver
    case3_riemann_nc,
    3,
    [
        Set(52, "2"),
        InsertAfter(52, "1,1.3   \t\tUse TVD, slope limiter (beta_lim)?'")
    ]
);

/// Ideal gas (i_EoS = 2): the generator's hydrostatic densities divide by B = 0, so IPART
/// holds Infinity (the Fortran solver then crashes reading it). The generator must agree
/// with the Fortran's, and the solver must refuse IPART with a message naming it.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case1_ideal_gas_is_refused() {
    let root = golden();
    let tag = "case1_ideal_gas";
    let dir = generate(
        &root,
        tag,
        1,
        &[Set(10, "2"), Set(12, "1000.0"), Set(34, "0.0001,0")],
    );
    compare(tag, &dir, "case1_ideal_gas");
    let e = run(&dir, &quiet()).expect_err("IPART holds Infinity densities");
    let msg = format!("{e:#}");
    assert!(msg.contains("IPART") && msg.contains("Infinity"), "{msg}");
}

/// Beeman (i_algorithm = 4) has no Fortran reference (its step sizes start at 0 there); here
/// they start from INDAT's dt: the short run writes its frames, time advancing, all finite.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case1_beeman_advances() {
    let root = golden();
    let dir = generate(&root, "case1_beeman", 1, &[Set(3, "4")]);
    run(&dir, &quiet()).unwrap_or_else(|e| panic!("Beeman run failed: {e:#}"));
    // DT: one line per PART frame and one for EPART (time dt1 dt2 dt_new), times increasing
    let dt = std::fs::read_to_string(dir.join("DT")).unwrap();
    let times: Vec<f32> = dt
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 5, "DT (4 frames and EPART):\n{dt}");
    assert!(
        times.windows(2).all(|w| w[1] > w[0]) && times[0] > 0.0,
        "DT:\n{dt}"
    );
    assert!(times[3] >= 0.08, "the 4th frame is at {}", times[3]);
    for k in 1..=4 {
        let t = std::fs::read_to_string(dir.join(format!("PART_000{k}"))).unwrap();
        assert!(
            !t.contains("NaN") && !t.contains("Infinity"),
            "PART_000{k} holds a non-finite value"
        );
    }
    assert!(dir.join("EPART").exists());
}

/// Run to the end; run again, stop after PART_0002 and `--resume`: every output identical
/// (the multistep schemes' memory is in the checkpoint).
fn resume_identical(tag: &str, edits: &[Edit]) {
    let root = golden();
    let a = generate(&root, &format!("{tag}-a"), 1, edits);
    let b = generate(&root, &format!("{tag}-b"), 1, edits);
    run(&a, &quiet()).unwrap();
    let stop = RunOptions {
        stop_after_part: Some(2),
        ..quiet()
    };
    run(&b, &stop).unwrap();
    assert!(!b.join("PART_0003").exists());
    let resume = RunOptions {
        resume: true,
        ..quiet()
    };
    run(&b, &resume).unwrap();
    let mut errs = Vec::new();
    for f in [
        "PART_0003",
        "PART_0004",
        "EPART",
        "DT",
        "ENERGY",
        "RESTART",
        "Floating_Bodies.RESTART",
    ] {
        let x = std::fs::read(a.join(f)).unwrap();
        let y = std::fs::read(b.join(f)).unwrap_or_default();
        if x != y {
            errs.push(format!("{tag}: {f} differs after --resume"));
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn verlet_resume_is_bit_identical() {
    resume_identical(
        "verlet-resume",
        &[Set(3, "2"), InsertAfter(3, VERLET_LINE), Set(14, "1")],
    );
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn beeman_resume_is_bit_identical() {
    resume_identical("beeman-resume", &[Set(3, "4")]);
}

/// A fixed time step of 0 would never advance time. No file reaches the solver's own check
/// any more: `run` refuses INDAT's dt = 0 (line 30) before it writes anything, and `gen`
/// refuses the deck's (line 34). A dt small enough that time + dt == time cannot be reached
/// either: time starts at 0, and a positive dt advances it for 2^24 steps or more.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn non_advancing_time_is_an_error() {
    let root = golden();
    let dir = generate(&root, "stuck", 1, &[Set(3, "4"), Set(34, "0.0,0")]);
    let e = run(&dir, &quiet()).expect_err("dt = 0 cannot advance time");
    let msg = format!("{e:#}");
    assert!(
        msg.contains("INDAT:30:") && msg.contains("time step"),
        "{msg}"
    );
    let out = sphysics(&dir, ["run", "."]);
    assert!(!out.status.success(), "exit status {:?}", out.status);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("INDAT:30:"), "stderr: {err}");
    let written: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.starts_with("PART_") || n == "EPART" || n == "DT")
        .collect();
    assert!(written.is_empty(), "the refused run wrote {written:?}");
    let out = sphysics(&dir, ["gen", "Case1.txt", "--dir", "again"]);
    assert!(!out.status.success(), "gen accepted dt = 0");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("Case1.txt:34:"), "stderr: {err}");
    assert!(!dir.join("again").exists(), "gen wrote files");
}
