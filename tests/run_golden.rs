//! `sphysics run` against the Fortran's own outputs (golden Case1/Case2), byte for byte, and the
//! bit-identical `--resume` from the project's checkpoint.

use sphysics::solver::{run, RunOptions};
use std::path::Path;

mod common;
use common::{
    assert_none, copy_present, golden, golden_short, hash_table, names, same_file, sha256_hex,
    sha256_mismatches, sph_out_without_times, sphysics_ok, TempDir, GENERATED, SHORT_OUTPUTS,
};

/// The data files some decks read, besides the generator's files.
const DATA: [&str; 4] = [
    "NORMALS.init",
    "Benchmark_4_run30.txt",
    "Benchmark_4_initialPositions.dat",
    "FocusWavePaddle.dat",
];

/// Copies the generator's files, the data files and the deck that `from` has into `to`.
fn copy_inputs(from: &Path, to: &Path, deck: &str) {
    copy_present(from, to, &GENERATED);
    copy_present(from, to, &DATA);
    copy_present(from, to, &[deck]);
}

fn quiet() -> RunOptions {
    RunOptions {
        quiet: true,
        ..Default::default()
    }
}

/// Runs golden `case`'s short deck in a fresh folder on a pool of `threads` threads (the parallel
/// sweep cuts the cells into that many column bands; one thread: the sequential sweep); every
/// output of the golden short folder must be the Fortran's, byte for byte.
fn short_case_on(case: &str, threads: usize) {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| {
            let g = golden_short(case);
            let dir = TempDir::new(&format!("run-{case}-{threads}-threads"));
            copy_inputs(&g, &dir, &format!("{case}.txt"));
            run(&dir, &quiet()).unwrap();
            let errs: Vec<String> = SHORT_OUTPUTS
                .iter()
                .filter(|f| g.join(f).exists())
                .filter_map(|f| same_file(&dir.join(f), &g.join(f)).err())
                .collect();
            assert_none(&format!("{case} on {threads} threads"), &errs);
        });
}

/// Every golden short case on 2 threads (`caseN_short`); Case1 on 1 thread, Case6 and Case8
/// on 3 as well.
macro_rules! short_case_test {
    ($(#[$m:meta])* $fn:ident, $case:expr, $threads:expr) => {
        $(#[$m])*
        #[test]
        #[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
        fn $fn() {
            short_case_on($case, $threads);
        }
    };
}

short_case_test!(case1_short_sequential, "Case1", 1);
short_case_test!(
    /// Floating bodies with friction (deferred, ordered sums) and the conservative Riemann
    /// solver, over three bands.
    case6_short_three_bands,
    "Case6",
    3
);
short_case_test!(
    /// X-periodic seams between the first and the last band.
    case8_short_three_bands,
    "Case8",
    3
);
short_case_test!(case1_short, "Case1", 2);
short_case_test!(case2_short, "Case2", 2);
short_case_test!(case3_short, "Case3", 2);
short_case_test!(case4_short, "Case4", 2);
short_case_test!(case6_short, "Case6", 2);
short_case_test!(case7_short, "Case7", 2);
short_case_test!(case8_short, "Case8", 2);

/// `sphysics case DECK` on a copy of the golden deck (and its paddle file): the generator's
/// files and every run output byte-identical to the Fortran's.
fn case_via_cli(case: &str) {
    let g = golden_short(case);
    let dir = TempDir::new(&format!("run-{case}-cli"));
    let deck = format!("{case}.txt");
    copy_present(
        &g,
        &dir,
        &[
            deck.as_str(),
            "FocusWavePaddle.dat",
            "Benchmark_4_run30.txt",
        ],
    );
    sphysics_ok(&dir, ["case", deck.as_str()]);
    let errs: Vec<String> = GENERATED
        .iter()
        .chain(&DATA)
        .chain(&SHORT_OUTPUTS)
        .filter(|f| g.join(f).exists())
        .filter_map(|f| same_file(&dir.join(f), &g.join(f)).err())
        .collect();
    assert_none(&format!("sphysics case {deck}"), &errs);
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case7_short_via_case_command() {
    case_via_cli("Case7");
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case8_short_via_case_command() {
    case_via_cli("Case8");
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case6_short_via_case_command() {
    case_via_cli("Case6");
}

/// Runs the prepared folder `a` to the end, and `b` (prepared the same) stopped after PART_0002
/// then resumed from the checkpoint: every file of `a` must be in `b`, identical (sph.out but
/// for its CPU-time lines).
fn resume_matches(a: &Path, b: &Path) {
    run(a, &quiet()).unwrap();
    let stop = RunOptions {
        stop_after_part: Some(2),
        ..quiet()
    };
    run(b, &stop).unwrap();
    assert!(!b.join("PART_0003").exists());
    assert!(!b.join("EPART").exists());
    let resume = RunOptions {
        resume: true,
        ..quiet()
    };
    run(b, &resume).unwrap();
    let names = names(a);
    assert!(names.iter().any(|n| n == "PART_0004"), "{names:?}");
    let mut errs = Vec::new();
    for n in &names {
        if n == "sph.out" {
            let text = |d: &Path| std::fs::read(d.join(n)).unwrap_or_default();
            if sph_out_without_times(&text(a)) != sph_out_without_times(&text(b)) {
                errs.push("sph.out differs (beyond the CPU-time lines)".to_string());
            }
        } else if let Err(e) = same_file(&b.join(n), &a.join(n)) {
            errs.push(e);
        }
    }
    assert_none("--resume", &errs);
}

/// A golden short case run to the end, and again stopped after PART_0002 and resumed.
fn resume_case(case: &str) {
    let g = golden_short(case);
    let a = TempDir::new(&format!("run-resume-a-{case}"));
    let b = TempDir::new(&format!("run-resume-b-{case}"));
    let deck = format!("{case}.txt");
    copy_inputs(&g, &a, &deck);
    copy_inputs(&g, &b, &deck);
    resume_matches(&a, &b);
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn resume_is_bit_identical() {
    resume_case("Case1");
}

/// The same through the conservative formulation, floating bodies with friction, a paddle
/// and Monaghan's boundary (the most state a checkpoint carries).
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn resume_is_bit_identical_case6() {
    resume_case("Case6");
}

/// A full demo run (the distributed tmax): the short folder's inputs with the full INDAT and
/// data files, every file against `MANIFEST.sha256`.
fn full_case(case: &str) {
    let s = golden_short(case);
    let f = golden().join(case).join("full");
    let dir = TempDir::new(&format!("run-{case}-full"));
    copy_inputs(&s, &dir, &format!("{case}.txt"));
    copy_present(&f, &dir, &names(&f));
    run(&dir, &quiet()).unwrap();
    let manifest = std::fs::read_to_string(f.join("MANIFEST.sha256")).unwrap();
    let table: Vec<(String, String)> = manifest
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (sum, name) = l.split_once("  ").expect("sha256sum line");
            (name.to_string(), sum.to_string())
        })
        .collect();
    assert!(table.len() > 10, "the manifest lists only {}", table.len());
    assert_none(case, &sha256_mismatches(case, &dir, &table));
}

/// The full Case1 run (3 s of physical time, about 17 600 steps).
#[test]
#[ignore]
fn full_case1() {
    full_case("Case1");
}

#[test]
#[ignore]
fn full_case2() {
    full_case("Case2");
}

#[test]
#[ignore]
fn full_case3() {
    full_case("Case3");
}

#[test]
#[ignore]
fn full_case4() {
    full_case("Case4");
}

/// The full Case6 run (three floating bodies, conservative Riemann solver), timed.
#[test]
#[ignore]
fn full_case6() {
    let t = std::time::Instant::now();
    full_case("Case6");
    eprintln!("full_case6: {:.1} s", t.elapsed().as_secs_f64());
}

#[test]
#[ignore]
fn full_case7() {
    full_case("Case7");
}

/// The full Case8 run (two floating bodies, periodic in x), timed.
#[test]
#[ignore]
fn full_case8() {
    let t = std::time::Instant::now();
    full_case("Case8");
    eprintln!("full_case8: {:.1} s", t.elapsed().as_secs_f64());
}

/// A deck derived from golden `case`'s: line `n` (1-based) gets the answer `a` (the text before
/// the first tab or double blank is replaced); lines in `drop` are removed.
fn derived_deck(case: &str, edits: &[(usize, &str)], drop: &[usize]) -> String {
    let p = golden_short(case).join(format!("{case}.txt"));
    let golden = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let mut out = Vec::new();
    for (k, l) in golden.split('\n').enumerate() {
        let n = k + 1;
        if drop.contains(&n) {
            continue;
        }
        match edits.iter().find(|e| e.0 == n) {
            Some((_, a)) => {
                let cut = [l.find('\t'), l.find("  ")]
                    .into_iter()
                    .flatten()
                    .min()
                    .unwrap_or(l.len());
                out.push(format!("{a}{}", &l[cut..]));
            }
            None => out.push(l.to_string()),
        }
    }
    out.join("\n")
}

/// `sphysics case` on a derived deck in folder `tag`; every run output's SHA-256 against
/// `tests/data/run_golden/<table>.sha256`, what the gfortran build of the same deck wrote
/// (SPHYSICSgen_2D + SPHYSICS_2D, -O3, the makefile the generator wrote).
fn derived_case(tag: &str, case: &str, deck: String, table: &str) {
    let dir = TempDir::new(&format!("run-{tag}"));
    let file = format!("{case}.txt");
    std::fs::write(dir.join(&file), deck).unwrap();
    sphysics_ok(&dir, ["case", file.as_str()]);
    let table = hash_table(&format!("run_golden/{table}.sha256"));
    assert_none(tag, &sha256_mismatches(tag, &dir, &table));
}

/// Case8 with Monaghan's boundary (IBC = 1, wall viscosity 1e-5), both bodies resting: body 1
/// on the floor, body 2 on body 1 (specific weight 2, friction 0.2 and 0.3), periodic in x.
fn resting_bodies_deck() -> String {
    derived_deck(
        "Case8",
        &[
            (13, "1"),
            (14, "1.0e-5"),
            (35, "2.0"),
            (36, "3.50, 0.03"),
            (44, "2.0"),
            (45, "3.52, 0.30"),
            (49, "0.30"),
        ],
        &[],
    )
}

/// The resting-bodies deck: monaghanBC_FloatingBodies with friction against the wall and
/// between the bodies.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case8_monaghan_friction() {
    let deck = resting_bodies_deck();
    derived_case("Case8_mfric", "Case8", deck, "case8_monaghan_friction");
}

/// The friction sums are added in the sequential order after a sweep over three bands (and
/// the test fails when they are not).
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case8_monaghan_friction_three_bands() {
    let deck = resting_bodies_deck();
    rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap()
        .install(|| derived_case("Case8_mfric3", "Case8", deck, "case8_monaghan_friction"));
}

/// The resting-bodies deck stopped after PART_0002 and resumed from the checkpoint (bodies,
/// offsets and the non-friction forces): every file as in one run.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn resume_with_floating_bodies() {
    let deck = resting_bodies_deck();
    let a = TempDir::new("run-resume-fb-a");
    let b = TempDir::new("run-resume-fb-b");
    for d in [&a, &b] {
        std::fs::write(d.join("Case8.txt"), &deck).unwrap();
        sphysics_ok(d, ["gen", "Case8.txt"]);
    }
    resume_matches(&a, &b);
    for f in SHORT_OUTPUTS {
        assert!(a.join(f).exists(), "the run wrote no {f}");
    }
}

/// Case8 with Monaghan's boundary (IBC = 1, wall viscosity 1e-5), bodies as in the demo.
#[test]
#[ignore]
fn case8_monaghan() {
    let deck = derived_deck("Case8", &[(13, "1"), (14, "1.0e-5")], &[]);
    derived_case("Case8_monaghan", "Case8", deck, "case8_monaghan");
}

/// Case6 without the Riemann solver (plain symplectic step): beach, flap paddle, three
/// floating bodies with Monaghan's boundary, quadratic kernel, laminar viscosity, K = f64.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case6_without_riemann() {
    let deck = derived_deck("Case6", &[(78, "0")], &[79]);
    derived_case("Case6_noriemann", "Case6", deck, "case6_without_riemann");
}

/// The `sha2` crate as the tests call it (FIPS 180-4 test vectors).
#[test]
fn sha256_known() {
    assert_eq!(
        sha256_hex(b""),
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
    );
    assert_eq!(
        sha256_hex(b"abc"),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    );
}
