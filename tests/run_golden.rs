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
    short_case_in(case, case)
}

/// [`short_case`] in the scratch folder `tag`.
fn short_case_in(case: &str, tag: &str) {
    let Some(root) = golden_root() else { return };
    let g = root.join(case).join("short");
    let dir = scratch(tag);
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

/// [`short_case`] on a pool of `threads` threads: the parallel sweep cuts the cells into that
/// many column bands (one thread: the sequential sweep), and the files stay the Fortran's.
fn short_case_on(case: &str, threads: usize) {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| short_case_in(case, &format!("{case}-{threads}-threads")));
}

#[test]
fn case1_short_sequential() {
    short_case_on("Case1", 1);
}

/// Floating bodies with friction (deferred, ordered sums) and the conservative Riemann
/// solver, over three bands.
#[test]
fn case6_short_three_bands() {
    short_case_on("Case6", 3);
}

/// X-periodic seams between the first and the last band.
#[test]
fn case8_short_three_bands() {
    short_case_on("Case8", 3);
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

/// `sphysics case DECK` on a copy of the golden deck (and its paddle file): the generator's
/// files and every run output byte-identical to the Fortran's.
fn case_via_cli(case: &str) {
    let Some(root) = golden_root() else { return };
    let g = root.join(case).join("short");
    let dir = scratch(&format!("{case}-cli"));
    let deck = format!("{case}.txt");
    std::fs::copy(g.join(&deck), dir.join(&deck)).unwrap();
    for f in ["FocusWavePaddle.dat", "Benchmark_4_run30.txt"] {
        if g.join(f).exists() {
            std::fs::copy(g.join(f), dir.join(f)).unwrap();
        }
    }
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("case")
        .arg(dir.join(&deck))
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(st.success(), "sphysics case {deck}: {st}");
    let mut errs = Vec::new();
    for f in INPUTS.iter().chain(OUTPUTS) {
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
fn case7_short_via_case_command() {
    case_via_cli("Case7");
}

#[test]
fn case8_short_via_case_command() {
    case_via_cli("Case8");
}

#[test]
fn case6_short_via_case_command() {
    case_via_cli("Case6");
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

/// A deck derived from a golden one: line `n` (1-based) gets the answer `a` (the text before the
/// first tab or double blank is replaced); lines in `drop` are removed.
fn derived_deck(golden: &str, edits: &[(usize, &str)], drop: &[usize]) -> String {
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

/// `sphysics case` on a derived deck; every run output's SHA-256 against the gfortran build of
/// the same deck (SPHYSICSgen_2D + SPHYSICS_2D, -O3, the makefile the generator wrote).
fn derived_case(name: &str, case: &str, deck: String, expected: &[(&str, &str)]) {
    let Some(_) = golden_root() else { return };
    let dir = scratch(name);
    let file = format!("{case}.txt");
    std::fs::write(dir.join(&file), deck).unwrap();
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("case")
        .arg(dir.join(&file))
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(st.success(), "sphysics case {name}: {st}");
    let mut errs = Vec::new();
    for (f, sum) in expected {
        match std::fs::read(dir.join(f)) {
            Ok(data) => {
                let ours = sha256_hex(&data);
                if ours != *sum {
                    errs.push(format!("{name}/{f}: sha256 {ours}, gfortran {sum}"));
                }
            }
            Err(e) => errs.push(format!("{name}/{f}: {e}")),
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

fn golden_deck(case: &str) -> Option<String> {
    let root = golden_root()?;
    Some(
        std::fs::read_to_string(root.join(case).join("short").join(format!("{case}.txt"))).unwrap(),
    )
}

/// Case8 with Monaghan's boundary (IBC = 1, wall viscosity 1e-5), both bodies resting: body 1
/// on the floor, body 2 on body 1 (specific weight 2, friction 0.2 and 0.3), periodic in x:
/// monaghanBC_FloatingBodies with friction against the wall and between the bodies.
#[test]
fn case8_monaghan_friction() {
    monaghan_friction("Case8_mfric");
}

/// The friction sums are added in the sequential order after a sweep over three bands (and
/// the test fails when they are not).
#[test]
fn case8_monaghan_friction_three_bands() {
    rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap()
        .install(|| monaghan_friction("Case8_mfric3"));
}

fn monaghan_friction(tag: &str) {
    let Some(g) = golden_deck("Case8") else {
        return;
    };
    let deck = derived_deck(
        &g,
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
    );
    derived_case(
        tag,
        "Case8",
        deck,
        &[
            (
                "PART_0001",
                "54a14a57185db8d33fba4cb18cf951154ccd8290ebd0d6fcb1668c8a853c9ae4",
            ),
            (
                "PART_0002",
                "41d253354cdbf199cad3e3d1f35afbbf3a0f0a2ea597c49483c1eabb2076fe51",
            ),
            (
                "PART_0003",
                "4e74e8e548602f9b03ae30f369d1174ee72a4c514b390163ddfd555d2dd02a57",
            ),
            (
                "PART_0004",
                "075287d8a5cd5eca3b8fbf8b865011a864a082f23d0dcdbb528b9202cc0fec4b",
            ),
            (
                "EPART",
                "f052ddcf68e3d5910429e5e8cc7b89b5d3530cb36801b44380a14505f08d2be4",
            ),
            (
                "DT",
                "611c812a797c163b3d51ddb840e6b123f1be05594d62f169618142ef0eb28b69",
            ),
            (
                "ENERGY",
                "5b1776ce4c2479cbcb95be22e0892e8706678ee467917197e6491f3921a9b9af",
            ),
            (
                "RESTART",
                "b91956c52c71c3b5d84b1df0f0bffdd8bcce85dc15fb114dd04587596e19f870",
            ),
            (
                "Floating_Bodies.RESTART",
                "6f9f1978c082810ab74576e1e6179345320eb9b0aa77bb725d16c7e0fc197b9d",
            ),
        ],
    );
}

/// The resting-bodies deck of [`case8_monaghan_friction`], stopped after PART_0002 and resumed
/// from the checkpoint (bodies, offsets and the non-friction forces): every file as in one run.
#[test]
fn resume_with_floating_bodies() {
    let Some(g) = golden_deck("Case8") else {
        return;
    };
    let deck = derived_deck(
        &g,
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
    );
    let a = scratch("resume-fb-a");
    let b = scratch("resume-fb-b");
    for d in [&a, &b] {
        std::fs::write(d.join("Case8.txt"), &deck).unwrap();
        let st = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
            .args(["gen", "Case8.txt"])
            .current_dir(d)
            .stdout(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(st.success(), "sphysics gen: {st}");
    }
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
    let mut n = 0;
    for f in OUTPUTS {
        if a.join(f).exists() {
            n += 1;
            if let Err(e) = same_file(&b.join(f), &a.join(f)) {
                errs.push(e);
            }
        }
    }
    assert_eq!(n, OUTPUTS.len(), "the run wrote only {n} of the outputs");
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

/// Case8 with Monaghan's boundary (IBC = 1, wall viscosity 1e-5), bodies as in the demo.
#[test]
#[ignore]
fn case8_monaghan() {
    let Some(g) = golden_deck("Case8") else {
        return;
    };
    let deck = derived_deck(&g, &[(13, "1"), (14, "1.0e-5")], &[]);
    derived_case(
        "Case8_monaghan",
        "Case8",
        deck,
        &[
            (
                "PART_0001",
                "5e8ce52601d88b498074f6e86546f2c6e6534388a257ff987dc8a021b1dc8479",
            ),
            (
                "PART_0002",
                "0b441dcce05387ea96d2f5202a4e84286b8bec5e4b73839b60642564b6872696",
            ),
            (
                "PART_0003",
                "04bd0e9d746d54a99b347e35aa2cc35e40f2c6f3eee7bf4ce42343abcdb2d171",
            ),
            (
                "PART_0004",
                "ef9d8c69c2b8010d30af63c75aad6db812deb1aba1855381e2f98eebb5856dd9",
            ),
            (
                "EPART",
                "c549c797448c20d06f60f068c96f539e8faab73e597b138e639d4b83fbe7e0d8",
            ),
            (
                "DT",
                "00057ee32abc964c4dce975f2ee6074dd89ee1ba51c962fa33fd52bbfdd42616",
            ),
            (
                "ENERGY",
                "ea9c4fb300a332e2c4077ebf7265ae5e36d4b3eb44e39293893021000f566450",
            ),
            (
                "RESTART",
                "fef621cc8faef5257280a11f1ceb87c3372b6a0b0683bd1abb1eb2f092e8fde7",
            ),
            (
                "Floating_Bodies.RESTART",
                "3c0f3b5e3cd119ff79f93580c98d8b0ce7942218cc4b863565e61fa048134d69",
            ),
        ],
    );
}

/// Case6 without the Riemann solver (plain symplectic step): beach, flap paddle, three
/// floating bodies with Monaghan's boundary, quadratic kernel, laminar viscosity, K = f64.
#[test]
fn case6_without_riemann() {
    let Some(g) = golden_deck("Case6") else {
        return;
    };
    let deck = derived_deck(&g, &[(78, "0")], &[79]);
    derived_case(
        "Case6_noriemann",
        "Case6",
        deck,
        &[
            (
                "PART_0001",
                "7db00ee67b716461f4431ed6d008321fcd5c1d130fe85032d627f84c69c2aec8",
            ),
            (
                "PART_0002",
                "96d6b5f105bb374278a6802d521fa1eb3fccdded1dcba3b18ab66729f533a5cb",
            ),
            (
                "PART_0003",
                "8d36051b5e39756406d30983b6fd641821893b972733deb3b9f4c16903b964af",
            ),
            (
                "PART_0004",
                "fada612892f277c03ac3fde6af5c030e3bfdd3d8520ffaa365e7ec60229efcde",
            ),
            (
                "EPART",
                "bba91f1ead60b5307fcb116d7d5777a61c19ba5d6bbaf57c52b4b0558f221aa4",
            ),
            (
                "DT",
                "e62f1f6e3f9cd35f03398cad2460b5ce563e8922e221ce9fa6a7e6875f026cea",
            ),
            (
                "ENERGY",
                "816b8ea037d28792633734c7c49867aa6582da308beadc83f90f5091549123e6",
            ),
            (
                "RESTART",
                "bb0ddf1a2740ebd66fa0d8366ca6c1b8a46f2cf2fccac2c6dbe6d18998238634",
            ),
            (
                "Floating_Bodies.RESTART",
                "250390b3e91922a9da899d90c4ac64e145a12557ad0c51006331b0b431c5cf42",
            ),
        ],
    );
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
