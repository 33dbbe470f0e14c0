//! `sphysics run` against the Fortran's own outputs (golden Case1/Case2), byte for byte, and the
//! bit-identical `--resume` from the project's checkpoint.

use sphysics::solver::{run, RunOptions};
use std::path::{Path, PathBuf};

mod common;
use common::{golden_root, sha256_hex};

/// The generator's files a run needs.
const INPUTS: &[&str] = &[
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
    "NORMALS.init",
    "Benchmark_4_run30.txt",
    "Benchmark_4_initialPositions.dat",
    "FocusWavePaddle.dat",
];

/// Every run output a golden short folder may hold.
const OUTPUTS: &[&str] = &[
    "PART_0001",
    "PART_0002",
    "PART_0003",
    "PART_0004",
    "DT",
    "ENERGY",
    "EPART",
    "RESTART",
    "Floating_Bodies.RESTART",
    "MovingBodyHistory.out",
];

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-run-{}-{}", name, std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn copy_inputs(from: &Path, to: &Path, deck: &str) {
    for f in INPUTS.iter().copied().chain([deck]) {
        let s = from.join(f);
        if s.exists() {
            std::fs::copy(&s, to.join(f)).unwrap();
        }
    }
}

fn quiet() -> RunOptions {
    RunOptions {
        quiet: true,
        ..Default::default()
    }
}

/// Byte comparison; on a mismatch, the first differing line of each side.
fn same_file(ours: &Path, theirs: &Path) -> Result<(), String> {
    let a = std::fs::read(ours).map_err(|e| format!("{}: {e}", ours.display()))?;
    let b = std::fs::read(theirs).map_err(|e| format!("{}: {e}", theirs.display()))?;
    if a == b {
        return Ok(());
    }
    let (ta, tb) = (String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
    let (la, lb): (Vec<_>, Vec<_>) = (ta.lines().collect(), tb.lines().collect());
    for k in 0..la.len().max(lb.len()) {
        let (x, y) = (la.get(k), lb.get(k));
        if x != y {
            return Err(format!(
                "{} differs from {} at line {}:\n  ours:   {:?}\n  golden: {:?}",
                ours.display(),
                theirs.display(),
                k + 1,
                x,
                y
            ));
        }
    }
    Err(format!(
        "{} differs from {} (line endings)",
        ours.display(),
        theirs.display()
    ))
}

fn short_case(case: &str) {
    let Some(root) = golden_root() else { return };
    let g = root.join(case).join("short");
    let dir = scratch(case);
    copy_inputs(&g, &dir, &format!("{case}.txt"));
    run(&dir, &quiet()).unwrap();
    let mut errs = Vec::new();
    for f in OUTPUTS {
        if g.join(f).exists() {
            if let Err(e) = same_file(&dir.join(f), &g.join(f)) {
                errs.push(e);
            }
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn case2_short() {
    short_case("Case2");
}

#[test]
fn case1_short() {
    short_case("Case1");
}

#[test]
fn case3_short() {
    short_case("Case3");
}

#[test]
fn case4_short() {
    short_case("Case4");
}

#[test]
fn case6_short() {
    short_case("Case6");
}

#[test]
fn case7_short() {
    short_case("Case7");
}

#[test]
fn case8_short() {
    short_case("Case8");
}

/// Run a short case to the end; run it again, stop after PART_0002, resume from the
/// checkpoint; every file of the first run must be identical in the second.
fn resume_case(case: &str) {
    let Some(root) = golden_root() else { return };
    let g = root.join(case).join("short");
    let a = scratch(&format!("resume-a-{case}"));
    let b = scratch(&format!("resume-b-{case}"));
    let deck = format!("{case}.txt");
    copy_inputs(&g, &a, &deck);
    copy_inputs(&g, &b, &deck);
    run(&a, &quiet()).unwrap();
    run(
        &b,
        &RunOptions {
            stop_after_part: Some(2),
            ..quiet()
        },
    )
    .unwrap();
    assert!(!b.join("PART_0003").exists());
    assert!(!b.join("EPART").exists());
    run(
        &b,
        &RunOptions {
            resume: true,
            ..quiet()
        },
    )
    .unwrap();
    let mut errs = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(&a)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    for n in &names {
        if n == "sph.out" {
            // the closing CPU-time lines cannot agree
            let strip = |p: &Path| -> String {
                std::fs::read_to_string(p)
                    .unwrap()
                    .lines()
                    .filter(|l| {
                        !(l.starts_with(" time_begin")
                            || l.starts_with(" time_end")
                            || l.starts_with(" Time of operation"))
                    })
                    .collect::<Vec<_>>()
                    .join("\n")
            };
            if strip(&a.join(n)) != strip(&b.join(n)) {
                errs.push("sph.out differs (beyond the CPU-time lines)".to_string());
            }
            continue;
        }
        if let Err(e) = same_file(&b.join(n), &a.join(n)) {
            errs.push(e);
        }
    }
    assert!(names.iter().any(|n| n == "PART_0004"));
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn resume_is_bit_identical() {
    resume_case("Case1");
}

/// The same through the conservative formulation, floating bodies with friction, a paddle
/// and Monaghan's boundary (the most state a checkpoint carries).
#[test]
fn resume_is_bit_identical_case6() {
    resume_case("Case6");
}

/// A full demo run (the distributed tmax): the short folder's inputs with the full INDAT and
/// data files, every file against `MANIFEST.sha256`.
fn full_case(case: &str) {
    let Some(root) = golden_root() else { return };
    let s = root.join(case).join("short");
    let f = root.join(case).join("full");
    let dir = scratch(&format!("{case}-full"));
    copy_inputs(&s, &dir, &format!("{case}.txt"));
    for e in std::fs::read_dir(&f).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), dir.join(e.file_name())).unwrap();
    }
    run(&dir, &quiet()).unwrap();
    let manifest = std::fs::read_to_string(f.join("MANIFEST.sha256")).unwrap();
    let mut errs = Vec::new();
    let mut n = 0;
    for line in manifest.lines().filter(|l| !l.trim().is_empty()) {
        let (sum, name) = line.split_once("  ").expect("sha256sum line");
        n += 1;
        match std::fs::read(dir.join(name)) {
            Ok(data) => {
                let ours = sha256_hex(&data);
                if ours != sum {
                    errs.push(format!("{name}: sha256 {ours}, manifest {sum}"));
                }
            }
            Err(e) => errs.push(format!("{name}: {e}")),
        }
    }
    assert!(n > 10, "the manifest lists only {n} files");
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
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

#[test]
#[ignore]
fn full_case6() {
    full_case("Case6");
}

#[test]
#[ignore]
fn full_case7() {
    full_case("Case7");
}

#[test]
#[ignore]
fn full_case8() {
    full_case("Case8");
}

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
