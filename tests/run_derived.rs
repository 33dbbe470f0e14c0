//! The solver on option combinations the demo decks do not use, against the Fortran.
//!
//! Each deck is derived AT TEST TIME from a golden short deck (`$SPHYSICS_GOLDEN/CaseN/short/
//! CaseN.txt`) by line edits (the answer before the comment is replaced, or a line deleted or
//! inserted), generated with `sphysics::gen` and run with the solver in a temporary folder.
//! Every output file is compared by SHA-256 with what the original Fortran (SPHYSICSgen_2D +
//! SPHYSICS_2D built with gfortran -O3 from that same deck) wrote; the fingerprints are the
//! tables at the end of this file. Also: the Beeman scheme (no Fortran reference, see
//! `src/solver/beeman.rs`) and a run whose time stops advancing.

use sphysics::solver::{run, RunOptions};
use std::path::{Path, PathBuf};

mod common;
use common::{golden_root, sha256_hex};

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

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-derived-{}-{}", name, std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn quiet() -> RunOptions {
    RunOptions {
        quiet: true,
        ..Default::default()
    }
}

/// Writes the derived deck of golden `CaseN` into a fresh folder and generates it there.
fn generate(root: &Path, tag: &str, case: u32, edits: &[Edit]) -> PathBuf {
    let g = root.join(format!("Case{case}/short/Case{case}.txt"));
    let text = std::fs::read_to_string(&g).unwrap_or_else(|e| panic!("{}: {e}", g.display()));
    let deck = derive_deck(&text, edits);
    let dir = scratch(tag);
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

/// Every file of `table` must have its fingerprint; no PART/VORT/DETPART file may be extra.
fn compare(tag: &str, dir: &Path, table: &[(&str, &str)]) {
    let mut errs = Vec::new();
    for (name, sum) in table {
        match std::fs::read(dir.join(name)) {
            Ok(data) => {
                let ours = sha256_hex(&data);
                if ours != *sum {
                    errs.push(format!(
                        "{tag}: {name} differs from the Fortran's (sha256 {ours}, Fortran {sum})"
                    ));
                }
            }
            Err(e) => errs.push(format!("{tag}: {name}: {e} (the Fortran wrote it)")),
        }
    }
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
    assert!(errs.is_empty(), "{}", errs.join("\n"));
}

fn derived(tag: &str, case: u32, edits: &[Edit], table: &[(&str, &str)]) {
    let Some(root) = golden_root() else { return };
    let dir = generate(&root, tag, case, edits);
    run(&dir, &quiet()).unwrap_or_else(|e| panic!("{tag}: the run failed: {e:#}"));
    compare(tag, &dir, table);
    let _ = std::fs::remove_dir_all(&dir);
}

const VERLET_LINE: &str = "40                      ndt_VerletPerform ?";

macro_rules! derived_test {
    ($(#[$m:meta])* $fn:ident, $case:expr, [$($e:expr),* $(,)?], $table:expr) => {
        $(#[$m])*
        #[test]
        fn $fn() {
            derived(stringify!($fn), $case, &[$($e),*], $table);
        }
    };
}

derived_test!(case1_gaussian, 1, [Set(2, "1")], CASE1_GAUSSIAN);
derived_test!(case1_quadratic, 1, [Set(2, "2")], CASE1_QUADRATIC);
derived_test!(case1_cubic, 1, [Set(2, "3")], CASE1_CUBIC);
derived_test!(case1_shepard, 1, [Set(4, "1")], CASE1_SHEPARD);
derived_test!(case1_nofilter, 1, [Set(4, "0"), Delete(5)], CASE1_NOFILTER);
derived_test!(
    case1_laminar,
    1,
    [Set(7, "2"), Set(8, "1.0e-6")],
    CASE1_LAMINAR
);
derived_test!(case1_sps, 1, [Set(7, "3"), Set(8, "1.0e-6")], CASE1_SPS);
derived_test!(case1_symplectic, 1, [Set(3, "3")], CASE1_SYMPLECTIC);
derived_test!(
    case1_verlet,
    1,
    [Set(3, "2"), InsertAfter(3, VERLET_LINE), Set(14, "1")],
    CASE1_VERLET
);
derived_test!(case1_kc, 1, [Set(6, "1")], CASE1_KC);
derived_test!(case1_kgc, 1, [Set(6, "2")], CASE1_KGC);
derived_test!(case1_double, 1, [Set(39, "2")], CASE1_DOUBLE);
derived_test!(
    case1_monaghan,
    1,
    [Set(13, "1"), Set(14, "1.0e-5")],
    CASE1_MONAGHAN
);
derived_test!(case2_wendland, 2, [Set(2, "5")], CASE2_WENDLAND);
derived_test!(case1_morris, 1, [Set(10, "3")], CASE1_MORRIS);
derived_test!(case1_vort, 1, [Set(9, "1")], CASE1_VORT);
derived_test!(
    case1_detpart,
    1,
    [Set(33, "0.005,0.02,0.06")],
    CASE1_DETPART
);
derived_test!(
    case1_vort_detpart,
    1,
    [Set(9, "1"), Set(33, "0.005,0.02,0.06")],
    CASE1_VORTDET
);
derived_test!(
    case3_piston,
    3,
    [Set(24, "1"), Delete(26), Delete(27), Set(31, "0.05")],
    CASE3_PISTON
);
derived_test!(
    /// repulsive boundary + symplectic + SPS + Shepard + double, with KC
    case3_kc,
    3,
    [Set(6, "1")],
    CASE3_KC
);
derived_test!(
    /// KGC with the repulsive boundary (its boundary particles keep L = 0)
    case3_kgc,
    3,
    [Set(6, "2")],
    CASE3_KGC
);
derived_test!(case2_kc, 2, [Set(5, "1")], CASE2_KC);
derived_test!(
    case2_verlet_vort,
    2,
    [
        Set(3, "2"),
        InsertAfter(3, "25                      ndt_VerletPerform ?"),
        Set(8, "1")
    ],
    CASE2_VERLET_VORT
);
derived_test!(
    case1_kgc_double_detpart,
    1,
    [Set(6, "2"), Set(39, "2"), Set(33, "0.01,0.03,0.07")],
    CASE1_KGC_DOUBLE_DET
);
derived_test!(
    /// the non-conservative Riemann solver (another branch ports it)
    #[ignore]
    case3_riemann_nc,
    3,
    [
        Set(52, "2"),
        InsertAfter(52, "1,1.3   \t\tUse TVD, slope limiter (beta_lim)?'")
    ],
    CASE3_RIEMANNNC
);

/// Ideal gas (i_EoS = 2): the generator's hydrostatic densities divide by B = 0, so IPART
/// holds Infinity (the Fortran solver then crashes reading it). The generator must agree
/// with the Fortran's, and the solver must refuse IPART with a message naming it.
#[test]
fn case1_ideal_gas_is_refused() {
    let Some(root) = golden_root() else { return };
    let tag = "case1_ideal_gas";
    let dir = generate(
        &root,
        tag,
        1,
        &[Set(10, "2"), Set(12, "1000.0"), Set(34, "0.0001,0")],
    );
    compare(tag, &dir, CASE1_IDEALGAS);
    let e = run(&dir, &quiet()).expect_err("IPART holds Infinity densities");
    let msg = format!("{e:#}");
    assert!(msg.contains("IPART") && msg.contains("Infinity"), "{msg}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Beeman (i_algorithm = 4) has no Fortran reference (its step sizes start at 0 there); here
/// they start from INDAT's dt: the short run writes its frames, time advancing, all finite.
#[test]
fn case1_beeman_advances() {
    let Some(root) = golden_root() else { return };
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
    let _ = std::fs::remove_dir_all(&dir);
}

/// Run to the end; run again, stop after PART_0002 and `--resume`: every output identical
/// (the multistep schemes' memory is in the checkpoint).
fn resume_identical(tag: &str, edits: &[Edit]) {
    let Some(root) = golden_root() else { return };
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
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn verlet_resume_is_bit_identical() {
    resume_identical(
        "verlet-resume",
        &[Set(3, "2"), InsertAfter(3, VERLET_LINE), Set(14, "1")],
    );
}

#[test]
fn beeman_resume_is_bit_identical() {
    resume_identical("beeman-resume", &[Set(3, "4")]);
}

/// A run whose time no longer advances (INDAT dt = 0, fixed step) stops with an error naming
/// time, step and cause, and `sphysics run` exits non-zero.
#[test]
fn non_advancing_time_is_an_error() {
    let Some(root) = golden_root() else { return };
    let dir = generate(&root, "stuck", 1, &[Set(3, "4"), Set(34, "0.0,0")]);
    let e = run(&dir, &quiet()).expect_err("dt = 0 cannot advance time");
    let msg = format!("{e:#}");
    assert!(
        msg.contains("no longer advances time") && msg.contains("time") && msg.contains("itime"),
        "{msg}"
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("run")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(!out.status.success(), "exit status {:?}", out.status);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no longer advances time"), "stderr: {err}");
    let _ = std::fs::remove_dir_all(&dir);
}

// The Fortran's outputs (SHA-256), from runs of the same derived decks.

const CASE1_GAUSSIAN: &[(&str, &str)] = &[
    (
        "DT",
        "44808a512a13203f214faab811b6b08b7f95840b1d2ee9cfbac8090354fc4831",
    ),
    (
        "ENERGY",
        "26c7f53f37d7119d83e36b5662865c6a314e2e380f7cd37e5e81fc5d054c453f",
    ),
    (
        "EPART",
        "ed56aef6fe2070d96b550d7275b0bb4b354c55214573dda2b13ee0da0a5c84ff",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "3b5fee5820086f501c09555e6b27029ece3d16171ef3c2322ec1bbc8eb52523c",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "bb1a778516af47f3b62dd9b30233b2e8c2992412c252f59b779bcba4d89ee888",
    ),
    (
        "PART_0002",
        "17add6d1c18a2c41b89f2f0eacc3cf567e15da77ac43c41441c2479a6cdd3637",
    ),
    (
        "PART_0003",
        "253ca529724cfe52318215603da313550656aafc03c0c468c3bdd311d387cde0",
    ),
    (
        "PART_0004",
        "5a6b354378d8c67889e4c0445cab5e3e92a0ea90875b825daef0b72522775d9d",
    ),
    (
        "RESTART",
        "ac2d6a5a62079f5999dce326ce6062583e8483c017b16f4e70bba2cfbcf5571d",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_QUADRATIC: &[(&str, &str)] = &[
    (
        "DT",
        "a146315f618257d6f32b44b69c208ad8852975904c2ee30dd35f82bc3650eaed",
    ),
    (
        "ENERGY",
        "06ad17918e2dbc712c7c09484dd37bee59deedda9c9924253987bb381b30e06e",
    ),
    (
        "EPART",
        "b2903cb084af33631121688694422bf318cc293cf49aed10f564046a83b2fc61",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "79e3497ac488c33357735f3b8c0ecabaff37bbfdba82afe36136b7c528feb50e",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "f3983e601f1ceef74f0a789a14817372f913a1da3e365e1621aa0dee196adea1",
    ),
    (
        "PART_0002",
        "e3e30cdd647482047ac408927d89578b99c55e7fc6d2d1227b51a5df64e10994",
    ),
    (
        "PART_0003",
        "522bd504b3502762eff910287341f1da7745f254b62f293df869964581e5d577",
    ),
    (
        "PART_0004",
        "93d6ce9eedfcd96877c810bf4ff89179b6e9da3685d94a680f4077417d2ae9a0",
    ),
    (
        "RESTART",
        "9207886c9b8517d8476013a9ce89d022aad07d951892b8546504d8f41614f8d6",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_CUBIC: &[(&str, &str)] = &[
    (
        "DT",
        "f64a252d7d78e8dc8fa3712e84e1a56020e94a20b97a8813a80aa3a381db3039",
    ),
    (
        "ENERGY",
        "9ce90f96bbcfd7594d1147bc6197ee2b10f61deb6fe1dd731300739349431fab",
    ),
    (
        "EPART",
        "2edc8b2e4660bee19540620940fd0e9f966bdbd7aeb6c6d93fdb52ae1746ce27",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "07f7de5addc2dce0b04ee90f58e71c2b382acb44af13d744bab17080ec2905fb",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "c317e1d8bb0de1f5bf2a19a199bef61c278ddb92809bfe1fcefb97a347423ca0",
    ),
    (
        "PART_0002",
        "7f67930810c8bb12d83b293a0cbbdd759df7c9bc93d2637caf2c83e17a226762",
    ),
    (
        "PART_0003",
        "75f8f6ee67ac7ba782f109fe286cc3e6a6175beff161a4102a81703bc741de82",
    ),
    (
        "PART_0004",
        "cece73031c9ba6f2d4ecebcdf7d06df66292b327c01e62b1595668b6643c4028",
    ),
    (
        "RESTART",
        "0ae30b160010e757daafac284d8d864a02741e6568ec387d36b5e743cac8733c",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_SHEPARD: &[(&str, &str)] = &[
    (
        "DT",
        "289c52cd949ce7a4383ee6481cc311155acc1ba862a9b0606dbdf6af47eb2b78",
    ),
    (
        "ENERGY",
        "9e9cf68310d342c546ea46a32eaba36a4d0dcae74c422b0f6d351397867ec612",
    ),
    (
        "EPART",
        "33b2ba0ae5750f8f4dad3597ef514678c0376cf95edcc499e18fe3bd848e8840",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "809a8b879e72ee7b0fae230a0e9e14d8b474b0b7c803188d66da4031427635ec",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "941cf62e4001609cc50ce613b90b41356ee6db335c3f4696e036381cebb6256c",
    ),
    (
        "PART_0002",
        "a5f43bb92594f91afe2ab4bd5bd3c0308a8ed984129b91156c368e6723f781a1",
    ),
    (
        "PART_0003",
        "d12cd63217f7c88007f9fb52cd2250a6cdb4ef6a3e9a845d679bd625d663d99e",
    ),
    (
        "PART_0004",
        "0f53c801c30fcd0402ff844f98ae98a82b6709840ef37d9df0c4ac8bd319a0ec",
    ),
    (
        "RESTART",
        "2bf07282bd60ac167823c1e40fc6cfa0ec4b0e4f7c9443224512e4e26f4ba3f4",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_NOFILTER: &[(&str, &str)] = &[
    (
        "DT",
        "0492133d96e8c420248f012f62e2dfc055e10e211138a92df86b1745f78fbb82",
    ),
    (
        "ENERGY",
        "c8159154748f6bedb8055bb58fee4b17435dbf38ba1d840a01b4b297fd141f31",
    ),
    (
        "EPART",
        "0766f4b3262fb2e136af6e5786f80802b4c3ed801bbb00517aca964f1625e757",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "06d6e557436bf8623019d90326f0053d55ff6bdced7228cc62c9215ddf16fa69",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "691a968fd05a8234360171abc93deaaae0a754e939654caf86313b68727c8d0e",
    ),
    (
        "PART_0002",
        "b8377f1a9ad0deffe820304576d6a18bf157dca676ca1b5c000de49dbeaccc7d",
    ),
    (
        "PART_0003",
        "9b8a0f3c75e95cf0e36fbc1782541ae1f6facf1932a9c20fe2c7ee47e1b49e7f",
    ),
    (
        "PART_0004",
        "c9dc968517a7a63641d30ec555856b27ceac2222603025c6cc402538fbe7cf16",
    ),
    (
        "RESTART",
        "2c3fa79754e8a1285507a48b3b8fdbb5187549f01ac0beb57808a7d08f5ca7c8",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_LAMINAR: &[(&str, &str)] = &[
    (
        "DT",
        "2ae9d9f46a6f5a6849bfd85c51bbeb9e44069f360f7274ea75a2f2a5601eb474",
    ),
    (
        "ENERGY",
        "f80d33effdb04fdd1032242536d467d16302909a5976b53a6e50ce90f4180381",
    ),
    (
        "EPART",
        "0aedf6e5e8b69ac22bc2454e946d89cc611de9edb299cb90f8645870ba912ab0",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "64a0684df0addaef597675d6eb8312da01fa74a0cbd24f0498e1bdc945d6cc87",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "458821f8df562cecd6f326e21daefe5614b51d3b457caec99534191d5e76ce18",
    ),
    (
        "PART_0002",
        "31864f25109327094d049bbbd12d6e409f6cdf8af9e8f4b11a44667627f965b1",
    ),
    (
        "PART_0003",
        "0658d4bdc28a42fccbd131604163b0be014610cca7a361f18c153f1fed9ac6e8",
    ),
    (
        "PART_0004",
        "d5dca2f00e407c08e92e337d20f2484da2b37200d7edcb5e0db8f8d51b92e156",
    ),
    (
        "RESTART",
        "5835645e4cb1e5e0da74c668cdf7e66de408b236555e095b5ead066bfed88790",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_SPS: &[(&str, &str)] = &[
    (
        "DT",
        "53796be94edf46b54512168d181bb2c08a14cfbaa4e640b53f00e81c58153fd0",
    ),
    (
        "ENERGY",
        "f460e5138ca51006cf7d455229a243050c70911cd535e4ca54abcbf2ba98a722",
    ),
    (
        "EPART",
        "d969f8257a5ef3dbdd72eddeaf207083672f89216ad57f470e8696ce018cd8fb",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "c33b76e2bf3fb26ee7a99aa4892cc82c31b4c1b65f1174be4e4c636254c91cad",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "7ae6897bc7ccff2d24cb50e65a39b538a2c278269bf4eee13bb8b6200de1d822",
    ),
    (
        "PART_0002",
        "47cf6416c19e38a03eefd34870f134f2fbb58cc4fef1b517c8868a8ca7086750",
    ),
    (
        "PART_0003",
        "3a07f2da8c9e51470263d47bbeb4111ace08ab4eee302435fc2c4e70211039f1",
    ),
    (
        "PART_0004",
        "84fcff8004cc145a664b1190cd6df33b4431f0a59dbcf1aeda23bd3298f3e8f7",
    ),
    (
        "RESTART",
        "b1eb1347dfcf5a534631c34edc530d61a3b75a827b162415c3330432b0b1608d",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_SYMPLECTIC: &[(&str, &str)] = &[
    (
        "DT",
        "1cca3c12611282542ae84a0d11e4477821b6d0f53164e5c445eb6fba09fa6bbd",
    ),
    (
        "ENERGY",
        "3d212c9dc17a1b89c7438a9feaad80047eded4cd148b383bf3abd76c6ce595e7",
    ),
    (
        "EPART",
        "172d7c25539cb01fe3f0b6ed13736be7d49e3c41b9798abb0e175be550594631",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "a8e04ce44dbc90a9e494b4822cc4d683c1fc63076cc6abc5b16958b6457fd549",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "7cc1f9ea49c9a325e882ea7ff8f0e481b8cb0728a458362b37ce7c5d02d4d6e0",
    ),
    (
        "PART_0002",
        "6758e1eaa522549bbab6913e79e851ebac064d14054fea8a3d5c5c4e72bb9a33",
    ),
    (
        "PART_0003",
        "81829754648507e4c52c616ab20fc9e048c69771f1270acc2bc9ad37b043edc4",
    ),
    (
        "PART_0004",
        "47b7d319513e5626b953a4dc88b21bbc7c0bb7b2c7c339c1aff1032a0079cab7",
    ),
    (
        "RESTART",
        "f9862aaa7c4ee0ef52ea91a33863240e42974a665f1ab8f0c80a45e05fa17b1e",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_VERLET: &[(&str, &str)] = &[
    (
        "DT",
        "f56c6af62c1936e1d36f989569985c1df946a4f0bd97cb9127176b52fc387ea1",
    ),
    (
        "ENERGY",
        "f374c59123604cacb041a60125978d642983101516166fd414547d09f0630d38",
    ),
    (
        "EPART",
        "492a31e133164f2a39cf95d260add497a71758f3cf22cc2a9890f16af12fe9cd",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "79dd621ccbad664b699121bb2286723dea48701a0e1ea248e31439701f1cc520",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "7b2f7cde1275b9aa3bcb29ee21185220a8ecb6cbf10aa0e96fd1d740a84a4619",
    ),
    (
        "PART_0002",
        "ea161d75464c69e99c180fdac16cbb63df1425a8998626cf92ef24c606326f18",
    ),
    (
        "PART_0003",
        "05c5e0c45573526febf1dfa34bec8a95160247664b71771db69535faa957a735",
    ),
    (
        "PART_0004",
        "f02a2469d61ecf4afc00eca1d30fddbb98cfb149226c721c593d8e51443fcbb7",
    ),
    (
        "RESTART",
        "94fe1f8aa9f6b4deb604e845ac90d4cec0b639b993c3587c786d83dd73f27ffc",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_KC: &[(&str, &str)] = &[
    (
        "DT",
        "7ba67c9aea1732a80e9b6e98c52b081b150aec49af77449311fe6640a3663405",
    ),
    (
        "ENERGY",
        "0be6124d081fbc3eac24007c651960a84fdfd94f56d2cfc860a243a65046f750",
    ),
    (
        "EPART",
        "647323950614a7539ff00e968342093501931bc5f9fd9a3fc4c5ccd7cbae5998",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "4e64f7b92146c5cf438016db6eb599fca3bdb58c447bd9d1808c92e022c3c44e",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "114877a083f09d325f15e3e0b29aa72a1c9c70ee3a45fb80819a7dfa48a7b4f9",
    ),
    (
        "PART_0002",
        "59da458b36b3bc71d83fba0206b5704d3042089b263799778aef55026f023303",
    ),
    (
        "PART_0003",
        "a8131b86b927b3353581fcbb6de5bc11f81765f03fed571d9525efad2896c7b8",
    ),
    (
        "PART_0004",
        "880a3eefd4bade6b56c6e61d043d7fdd048305406c59e7616c7e147e73197d8a",
    ),
    (
        "RESTART",
        "458904143b09e2765be9b6442bd8f0b54fbfa15e407a5c4060de378c3bcaeb64",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_KGC: &[(&str, &str)] = &[
    (
        "DT",
        "8f4f7051880e3f50b3cd7839b27ed66d45072531189c0d5c106a53e878e28adc",
    ),
    (
        "ENERGY",
        "6cc0fea2844267caa8ef8b049bc0c98bfa8f1394f1b4309b026ae152606863e2",
    ),
    (
        "EPART",
        "64a98087e681470cbd4ff98201fe502f94861e8ea375b153f6e347ec04628983",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "a2f1ffe8a8986092dc31ae0d8eb07696b924c4889525fc364304e932808febca",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "baa75fe02e5f1d50c3980261e5c474e61d30df7ee62d85cfaa4fc0de37f8eb22",
    ),
    (
        "PART_0002",
        "62b3632eed1bc2659111243487ab36d7f3a79bb812329c19a7f67c77f12e2f27",
    ),
    (
        "PART_0003",
        "c0cce4ddc225d54ef8e22fb58d6367cb18d35b9fded9adc7711444742467d8f8",
    ),
    (
        "PART_0004",
        "7ba82417354d98e9215491b59331d40445e49e6a1aaca7919f3cec2b0ed50062",
    ),
    (
        "RESTART",
        "159603b9a7f4f0f943911f2e304a38e5c87fbb2f817a5bf7f7cc58b72a4e8bfe",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_DOUBLE: &[(&str, &str)] = &[
    (
        "DT",
        "6f76302e1def643eadfca9d4343eab2133a87adad1b1a83bb840979ff0c1a9d4",
    ),
    (
        "ENERGY",
        "9b03e67f8112650f0d5a1eb865b219ccd04501f4ad3cea03aef902d1c4990655",
    ),
    (
        "EPART",
        "ff9f903d5e7c7335f4216ef67a0667a0cbbf318446289b20cb00d1ad0fcf566e",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "c39a15e981a58c5fef5991a64146072a57adecbc1c0c872057ed8db4271c3ba4",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "f8d8a237bbbafb20aed63327043e10dfa00c93a4e33983060fec5f56e79529ce",
    ),
    (
        "PART_0002",
        "cb494d62c6e8f5286fa69443dc72c081724f4bda19712ae28341bba26850b45a",
    ),
    (
        "PART_0003",
        "0664e603467bc6638d4bacee62f5dc1111acd385416554b81ded781ce60e4b6d",
    ),
    (
        "PART_0004",
        "2e663ff9684b68c14050bac3a1efbd6f5376c63ff626c16c57353ee22cf60902",
    ),
    (
        "RESTART",
        "8754ced371bb758f89a90100fccd33ccb42ec7056026ca4bffaaf251a363a55d",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_MONAGHAN: &[(&str, &str)] = &[
    (
        "DT",
        "442b3fe7fffefa535c1d2d7bf7bc5dfa42897534432a779ec8069da66ee9131a",
    ),
    (
        "ENERGY",
        "fb9d2fe76f93148025c782437ff079e72537088a15a484c019ca356599ce6815",
    ),
    (
        "EPART",
        "9cd40fa9e7523cfd9d07624c4b028560ffe9e822523f085c36e4b737eaa8a7cc",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "9ae94183c023039ad6d387267092158bf43fc6a1e7029deb7bedb02937b8c737",
    ),
    (
        "INDAT",
        "c2e0e325d89530e5796b839de5325531737d39ca72c06a5210339168d8bd6cc9",
    ),
    (
        "IPART",
        "5f83ae44542c7b7b55c5add9023129e2eec74574943c93cc14f55072031d6a04",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "NORMALS.init",
        "8245715122a71c2d32a66acb0cff3cf87043d7fa426798833800eaf1191944f0",
    ),
    (
        "PART_0001",
        "8410e83394a2f2bcfe236adde4e985a4ad8740bdb031fe07aac1eb29af7fb92c",
    ),
    (
        "PART_0002",
        "b5f91cbd828cdbe4fa01ce9a5df4a3082c44cc9480873a80d6064b4cf016029e",
    ),
    (
        "PART_0003",
        "cb85fbbdb433b09b16589d6ed4ba74006ab5064a968bdd5007100001645948a6",
    ),
    (
        "PART_0004",
        "e2f8c7f68162d7e3c7d28ff66c8fe7b0a7c941a00842a9e63240c47e7ee6df7a",
    ),
    (
        "RESTART",
        "130b7a473d6304c13e6116b0bdbe41708ad2539308bdcdddc7022e1f8cc90591",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "3e3008402202a3dc28a59f392d7a68a11f3b5e2ffdee3fdcede8e7e905a6ff76",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE2_WENDLAND: &[(&str, &str)] = &[
    (
        "DT",
        "0124b4433512d9f5c5136d4514a3b1fc6f22bc1548270e76bda8630c4150fcc9",
    ),
    (
        "ENERGY",
        "5494585e2931e062a349ad6ef5adb89e45d03ce5131e997b64d8a97b33f40cc9",
    ),
    (
        "EPART",
        "20e42f5fcb0d36c5b530d963a4b84e0edeaf0e4c4cef0f447d966df219a2d2eb",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "cfd0f69f1af1fa8c3d82f536f375bc636645044d8924eed57c4450730e43397f",
    ),
    (
        "INDAT",
        "13aac29591e91ef66b89a600842dac4e86f863563007aabd1a57ae09dce65466",
    ),
    (
        "IPART",
        "fddd07a3bc80415a24750444f2f6b8bc198e3e0951a3f6ed36f3c17c4045ee7a",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "97c53e870a749552d4bc5f23c8508c08c5957b7167e9a97453278e944b49c1ec",
    ),
    (
        "PART_0002",
        "07c88f2974dfbadc363c2e31005b8c54660bbb0cb2555851f760096169da99d8",
    ),
    (
        "PART_0003",
        "694a53bc6aa177f34b30c9e2f6c6c99375c8be571ed3c578cd00d46cc4506861",
    ),
    (
        "PART_0004",
        "fd26ee9e8bc1de2fcce6b72f1d99af9c5449893d41d22ab1cb7ae80aa29282f2",
    ),
    (
        "RESTART",
        "c6a445d5b754e96d82c3c383c2854e943312ca2308549fb2151af0d531d6235f",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "0a02538ab2745f6122bea510b88d58eb422577b4ded70ea6a7f8c9adaddd966a",
    ),
    (
        "matlabin",
        "8cae81643fd8e0f96ea49cc56871510b126ca62a6d45facf894dbe0255d05fd0",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_MORRIS: &[(&str, &str)] = &[
    (
        "DT",
        "7def87f1ec4bd1f16b97812304c83633a2aab176b7c8ea23989e29ae192c0f1c",
    ),
    (
        "ENERGY",
        "2cdb2b16f8b5fc14e01145d021ef9578ca6a799abc5613c5bf27441a5915dc37",
    ),
    (
        "EPART",
        "53256d4b1c1907d4e1262e3a513ca68a44caca229d7257463f4fee5e7bd0d1aa",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "300c637e638d0d8b48d26f89e35d3d1c5eaf2bed69f8f643ecf6609496f4cc3e",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "43beb849100bc999ab3296a55271a89cd04c3e58c6832217596759d7c2917cef",
    ),
    (
        "PART_0002",
        "3d4485b4defbff9878fbcc596270ae96ac360fd51234c36425f4f992b02e9a00",
    ),
    (
        "PART_0003",
        "bf2efe9cbceb48a900f5c4ffbf6be380e4670fc46cde08ef56cea62ffff88053",
    ),
    (
        "PART_0004",
        "53256d4b1c1907d4e1262e3a513ca68a44caca229d7257463f4fee5e7bd0d1aa",
    ),
    (
        "RESTART",
        "b95bb6cf4558cb314a7076992b58c272b4c50e4430848c87c401249bb40d8f0c",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_VORT: &[(&str, &str)] = &[
    (
        "DT",
        "8337b2f317d97b26aba37494b71844e542a8c7d3d43781f3a6d413c6e77bcbfc",
    ),
    (
        "ENERGY",
        "7b1faec2e596cd05f53300dad6cf8d7ab9892949505ce2b8ad3d59a737114ed0",
    ),
    (
        "EPART",
        "458661230d5b779cdb8a2d27cd2ff95c7270bb7a969d74de91a18637d115bc3a",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "e77a70ba798fe5e2523759bd99e1e6cd58ac6a0a4804335a2ac72b83a4b4c205",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "1f9aa96b6e38ab81fcd5c24a3d9ea8d43ca69f216c64d8adf802366dddd995eb",
    ),
    (
        "PART_0002",
        "4bc191f4be44dbc5dfde2115327a0810e22dc7ead412e59c26889d722b58985a",
    ),
    (
        "PART_0003",
        "4bad7b27a25587729cf3c6b94615b399fd5fba6fca835da17fa1b065119f5a20",
    ),
    (
        "PART_0004",
        "2317a2f3eb4692a793f5b72a030af777bdbe58d96231ac9fb3802b8dca434d7b",
    ),
    (
        "RESTART",
        "96ac38aae29f77fa7c8f82d1374908c2bfb2aac0210d04b1799c12daee95579a",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "VORT_0001",
        "0c2451597d3f646c4767fe5de92b9f448d854f4e77abd3f52dcdc3a9fdd985a4",
    ),
    (
        "VORT_0002",
        "dfcfae6bbc18b9640fb08db438ac57a49ae89e39aeeea2f2caf01722e286beda",
    ),
    (
        "VORT_0003",
        "e8c85e165d7b00dead04e0c2221dd257f8b4d34d17f910aa65aa61aea32669e4",
    ),
    (
        "VORT_0004",
        "a89fb53efbd0cf1fd0d2918b3c7a2b27660a46bbbd251da681cbad2a8afd7873",
    ),
    (
        "fort.34",
        "a89fb53efbd0cf1fd0d2918b3c7a2b27660a46bbbd251da681cbad2a8afd7873",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_DETPART: &[(&str, &str)] = &[
    (
        "DETPART_0001",
        "66b284fbfe0498c865e83cdaf9b5b44e223d2867b818dff7d40c9ade84653451",
    ),
    (
        "DETPART_0002",
        "d34f76eca3a65a54a3aefcf0dccd4b46420f1893263ad5422db9a06e971ac8e5",
    ),
    (
        "DETPART_0003",
        "4fa32c646dfbf9df96763a0dcb8a055683a48636c31a2821f9b78cf6e287af3c",
    ),
    (
        "DETPART_0004",
        "d3184d9d4b66b29df5209f1227d8804bc887448d3a01ea151018325392a60aa5",
    ),
    (
        "DETPART_0005",
        "ea24f18f52cce48a5b1048ffb3e0a4fb6ae0588f7b3c90452de6f8f4a2bf95b9",
    ),
    (
        "DETPART_0006",
        "cca944e0952eb7f5344d8ee7dad478ce53de1d9713fde8c307e53cfb03c76d75",
    ),
    (
        "DETPART_0007",
        "cc19dfcb169cc4bba31172a6da919ee7eda49532abc737b0523bd9fdf038f9ff",
    ),
    (
        "DETPART_0008",
        "0946fa45ce1179e758f9dfcba2b8657f5f847dbfc3605329c30b13b2222350a1",
    ),
    (
        "DT",
        "7c38b735f69728f6e8e339cb7ef578a4e5b39a8c846e6708bd771af42c09d7d7",
    ),
    (
        "ENERGY",
        "7b1faec2e596cd05f53300dad6cf8d7ab9892949505ce2b8ad3d59a737114ed0",
    ),
    (
        "EPART",
        "458661230d5b779cdb8a2d27cd2ff95c7270bb7a969d74de91a18637d115bc3a",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "5a011a4be40cff2d95d39805a24ca88097ad16aaea070714b0c345cd28db67ad",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "1f9aa96b6e38ab81fcd5c24a3d9ea8d43ca69f216c64d8adf802366dddd995eb",
    ),
    (
        "PART_0002",
        "4bc191f4be44dbc5dfde2115327a0810e22dc7ead412e59c26889d722b58985a",
    ),
    (
        "PART_0003",
        "4bad7b27a25587729cf3c6b94615b399fd5fba6fca835da17fa1b065119f5a20",
    ),
    (
        "PART_0004",
        "2317a2f3eb4692a793f5b72a030af777bdbe58d96231ac9fb3802b8dca434d7b",
    ),
    (
        "RESTART",
        "96ac38aae29f77fa7c8f82d1374908c2bfb2aac0210d04b1799c12daee95579a",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_VORTDET: &[(&str, &str)] = &[
    (
        "DETPART_0001",
        "66b284fbfe0498c865e83cdaf9b5b44e223d2867b818dff7d40c9ade84653451",
    ),
    (
        "DETPART_0002",
        "d34f76eca3a65a54a3aefcf0dccd4b46420f1893263ad5422db9a06e971ac8e5",
    ),
    (
        "DETPART_0003",
        "4fa32c646dfbf9df96763a0dcb8a055683a48636c31a2821f9b78cf6e287af3c",
    ),
    (
        "DETPART_0004",
        "d3184d9d4b66b29df5209f1227d8804bc887448d3a01ea151018325392a60aa5",
    ),
    (
        "DETPART_0005",
        "ea24f18f52cce48a5b1048ffb3e0a4fb6ae0588f7b3c90452de6f8f4a2bf95b9",
    ),
    (
        "DETPART_0006",
        "cca944e0952eb7f5344d8ee7dad478ce53de1d9713fde8c307e53cfb03c76d75",
    ),
    (
        "DETPART_0007",
        "cc19dfcb169cc4bba31172a6da919ee7eda49532abc737b0523bd9fdf038f9ff",
    ),
    (
        "DETPART_0008",
        "0946fa45ce1179e758f9dfcba2b8657f5f847dbfc3605329c30b13b2222350a1",
    ),
    (
        "DT",
        "7c38b735f69728f6e8e339cb7ef578a4e5b39a8c846e6708bd771af42c09d7d7",
    ),
    (
        "ENERGY",
        "7b1faec2e596cd05f53300dad6cf8d7ab9892949505ce2b8ad3d59a737114ed0",
    ),
    (
        "EPART",
        "458661230d5b779cdb8a2d27cd2ff95c7270bb7a969d74de91a18637d115bc3a",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "3d994ede264d49b45ca8db8900eee352115da77ecc1f73934b74a30323270b72",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "8ee2aeac868e2003a04553c905756479c17e2e008e8eeeeec76ed27a1b0652c3",
    ),
    (
        "PART_0001",
        "1f9aa96b6e38ab81fcd5c24a3d9ea8d43ca69f216c64d8adf802366dddd995eb",
    ),
    (
        "PART_0002",
        "4bc191f4be44dbc5dfde2115327a0810e22dc7ead412e59c26889d722b58985a",
    ),
    (
        "PART_0003",
        "4bad7b27a25587729cf3c6b94615b399fd5fba6fca835da17fa1b065119f5a20",
    ),
    (
        "PART_0004",
        "2317a2f3eb4692a793f5b72a030af777bdbe58d96231ac9fb3802b8dca434d7b",
    ),
    (
        "RESTART",
        "96ac38aae29f77fa7c8f82d1374908c2bfb2aac0210d04b1799c12daee95579a",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "VORT_0001",
        "0c2451597d3f646c4767fe5de92b9f448d854f4e77abd3f52dcdc3a9fdd985a4",
    ),
    (
        "VORT_0002",
        "dfcfae6bbc18b9640fb08db438ac57a49ae89e39aeeea2f2caf01722e286beda",
    ),
    (
        "VORT_0003",
        "e8c85e165d7b00dead04e0c2221dd257f8b4d34d17f910aa65aa61aea32669e4",
    ),
    (
        "VORT_0004",
        "a89fb53efbd0cf1fd0d2918b3c7a2b27660a46bbbd251da681cbad2a8afd7873",
    ),
    (
        "fort.34",
        "a89fb53efbd0cf1fd0d2918b3c7a2b27660a46bbbd251da681cbad2a8afd7873",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE3_PISTON: &[(&str, &str)] = &[
    (
        "DT",
        "9c106e2d30ff4dac8fc95d3276e62674428ae1334b1e5c8e3e06c965653bccf5",
    ),
    (
        "ENERGY",
        "a628eb4c4b980579bdbcbbbbd50622549c67fb64ccd46871a1a016c746c535f3",
    ),
    (
        "EPART",
        "b310e777157d31730f1c1acdb01cebf935d6cfaae454a8619dd7ebbf77bebf08",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "ca21eafc17f332ca2f42128ae470c1934e3edbaa1555c2242dd6ac510bd8335f",
    ),
    (
        "INDAT",
        "00d4018a1da6e43a4bd8a23718795c22d552c3890c827cb82d37bb3eaa9617c4",
    ),
    (
        "IPART",
        "a909e561414b494ad7228de5bd6f1198d84261f3797f081a429caddddbcf7ced",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "NORMALS.init",
        "7743d6d0b0c68de504025352f5cab9472e6ac34aadf034c4735d922dd021e7e3",
    ),
    (
        "PART_0001",
        "fb290f69cef7a899b5a1d9dbf029f734f326a3d6d2e9dffd4db59baa45e4a38e",
    ),
    (
        "PART_0002",
        "45e2c84acdda1cfc22d640d14816407a7f930895bc05d7980d31402eee7e2f8b",
    ),
    (
        "PART_0003",
        "04d9de07bf2bc4c33a2149c38dfd9805867e1a1c22ee4ae46191760879946701",
    ),
    (
        "PART_0004",
        "8a10a4d6a9c23551d637160ef03fa1943ee58869946518b35aade50e6f94375d",
    ),
    (
        "RESTART",
        "0cdad72210813c8466b45c9b5136139df791ee2c9f2511ea56f3c4a0a93473d0",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "71612651db3338168c240468e7b8ec568d1cf81ab1546ad9dd9cc8cd4a3fe746",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b5c2356728ba75228b01a8cc1bb8856af240094a15c402b5fb763a6b4f81c904",
    ),
];
const CASE3_KC: &[(&str, &str)] = &[
    (
        "DT",
        "9cefc74db1ad431b70d07bca65924b1203c6b841bd05549a948067a167a4a4c4",
    ),
    (
        "ENERGY",
        "9fa3f909e207853fda28aec8317d1e8a247fd891bcf4ebb91fe93583627436d4",
    ),
    (
        "EPART",
        "a23017170b2848807efdb46ca21e0417ea7c9de52d42899095f420ef4b0e6d75",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "ca21eafc17f332ca2f42128ae470c1934e3edbaa1555c2242dd6ac510bd8335f",
    ),
    (
        "INDAT",
        "5a663ee9b8090a2dcc0d5aadaaa29d0f015f82441f1c10d60292a1b0cc50281d",
    ),
    (
        "IPART",
        "ff85f93ac5a67c75766091b7ea0ff0db931a91d14d62740f98bde060f2bec3a3",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "NORMALS.init",
        "593fc9f67a704ff466bef245c2c637ccc9bba397e49728d96647cf3b2fe00a02",
    ),
    (
        "PART_0001",
        "742cfb75b745d1ee18c93e01dfde329270a2bb7b4061922c248627d555fa3dae",
    ),
    (
        "PART_0002",
        "dea4d223ff4bb4032e011f4a8e840e4199a6161df3d64157dc8d07c4be3fd61f",
    ),
    (
        "PART_0003",
        "f0f6414bad97e884b9a4939619c48fb3d10c5b4016421122f88deab2956de8db",
    ),
    (
        "PART_0004",
        "ec7f84281e456b53e77d1a4a350d9cf9ef0bb2996c5a8ed7b2c65c70fae4130a",
    ),
    (
        "RESTART",
        "a991dfcb3c4393de0ff6696633a00fb53b74eaf59d6cb53bf248228b29ca8be5",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "4678c04555885c80a1c2c865d4593a66dd142958cd959e133417392dbf6c3c96",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "2fd73868e4f19fda42275936c11e57cd3f46b0be68675ff93edc17050e26c368",
    ),
];
const CASE3_KGC: &[(&str, &str)] = &[
    (
        "DT",
        "826c037880f7f8f314a889fb854e5c98331f234c39e2d7449e381e1f71e91f9e",
    ),
    (
        "ENERGY",
        "c997fcb1a70c7b6aa43a745f2194d847df731830bc95ceafcc9745385a2e462d",
    ),
    (
        "EPART",
        "7fdbc72e2a104e4a104e809b647cb2fcbd43d8aef4c0bc336f78368f8ea8cc5d",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "ca21eafc17f332ca2f42128ae470c1934e3edbaa1555c2242dd6ac510bd8335f",
    ),
    (
        "INDAT",
        "4e0c590f0587e09a999f7a7a04b000ced73f6d7b4a172b092b25574d1b0d2b30",
    ),
    (
        "IPART",
        "ff85f93ac5a67c75766091b7ea0ff0db931a91d14d62740f98bde060f2bec3a3",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "NORMALS.init",
        "593fc9f67a704ff466bef245c2c637ccc9bba397e49728d96647cf3b2fe00a02",
    ),
    (
        "PART_0001",
        "ea510e68707e859902c7014b7faeec16f7376520332dcd5d54741196fd07b5d5",
    ),
    (
        "PART_0002",
        "a1447bef97e5b8a45039f145205b27c20ec35ac77ed09fba912b3194b9173616",
    ),
    (
        "PART_0003",
        "110713060ff60ce3dbdba2eb0f0d905ff0a38513d0fc1212124f4dee0cfa12e2",
    ),
    (
        "PART_0004",
        "31b808345b675c12762e379d1757cb2e8e17b64453f208caf2606939132d8446",
    ),
    (
        "RESTART",
        "b053c048b5c90e1e5c6e13b47427c0dbe62bcdbf5384be5d4bb98a7612d6f4a8",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "4678c04555885c80a1c2c865d4593a66dd142958cd959e133417392dbf6c3c96",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "2fd73868e4f19fda42275936c11e57cd3f46b0be68675ff93edc17050e26c368",
    ),
];
const CASE2_KC: &[(&str, &str)] = &[
    (
        "DT",
        "1b0a1c096931da61b2e3511f5e14f27854ff60626a9ab4b95f28854ee566bcd2",
    ),
    (
        "ENERGY",
        "108f8fbe06780767e163656a5ff17712ad77bf44d1ee9e520a8faba02c43c3c6",
    ),
    (
        "EPART",
        "aab13ebda936f52b0be71a3973f534c89317450a1a970798fb20d03a6b015c8b",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "cfd0f69f1af1fa8c3d82f536f375bc636645044d8924eed57c4450730e43397f",
    ),
    (
        "INDAT",
        "ca1fa19ece70ca9000deae0a67af23e140d98551f468c0597fcac12026bf3f22",
    ),
    (
        "IPART",
        "fddd07a3bc80415a24750444f2f6b8bc198e3e0951a3f6ed36f3c17c4045ee7a",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "bc852cd8643939d3635412b16ba0f56f9a96e7e5012abb5dd15050ad4e40e5ea",
    ),
    (
        "PART_0002",
        "afe580b37cc9e2c99ba97d9e352429765e5e5994b764a19aed990a0e51abe08b",
    ),
    (
        "PART_0003",
        "6dc2958f1175ecce50232d6e49f85669c1cae2234200f311308039d1574659c3",
    ),
    (
        "PART_0004",
        "2a8961ac0aadf00be84aec546b786f8da41f6bfb9fc295c91274406732446b04",
    ),
    (
        "RESTART",
        "4baa62e326f42720d837d2365b31215ba8a4d152fe815174f347ed6fc1984c40",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "0a02538ab2745f6122bea510b88d58eb422577b4ded70ea6a7f8c9adaddd966a",
    ),
    (
        "matlabin",
        "8cae81643fd8e0f96ea49cc56871510b126ca62a6d45facf894dbe0255d05fd0",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE2_VERLET_VORT: &[(&str, &str)] = &[
    (
        "DT",
        "86fb75c97cce440b244e3a303822f96b64d54f507bda6b97ce391c8ca91fd7b3",
    ),
    (
        "ENERGY",
        "755e30a450330c8e09971fa644f1394ddef47aba1b483158c55be571c2dec3a6",
    ),
    (
        "EPART",
        "313eec9472f4d52be98b385c64ac9beb49f6590d68d746d8ff5e14f064869035",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "cfd0f69f1af1fa8c3d82f536f375bc636645044d8924eed57c4450730e43397f",
    ),
    (
        "INDAT",
        "8a0520ecf60e428276b1eb103241cd25424bd3147f59ff2f8b8f6fef91d56b56",
    ),
    (
        "IPART",
        "fddd07a3bc80415a24750444f2f6b8bc198e3e0951a3f6ed36f3c17c4045ee7a",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "e743351cbe7fa22c2b1ff28c0ed37e65b25ff16ea3e806c08ca516b1bab2f141",
    ),
    (
        "PART_0002",
        "0b8dbd1241b88b26d6f506e9ad99487e0ed936e50f89fc0158d2b9e94f3f9b4a",
    ),
    (
        "PART_0003",
        "564576288f59f5e2289f29d5107595cd19d96aa2f84ffb7c57c20e19c6846473",
    ),
    (
        "PART_0004",
        "af6e30b1edb892d7035e4346427d11b3cc295a2a89e0d6ad027fd9bc763258f2",
    ),
    (
        "RESTART",
        "b9396430344223ca520a48120becee733f538ade9ed4c0c34d666cead68dc2d5",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "VORT_0001",
        "db3602880d400ddec05c53cb0631173bffc0377eaeecf9c6c6e51256b8fd4fb5",
    ),
    (
        "VORT_0002",
        "f4f91006dba3ec7634a207c5b4ab4a78f7e784fc3f6c4d5c38271c83859a31dd",
    ),
    (
        "VORT_0003",
        "3223da9efe94882c0b12cf6332cb58e3ab8e4eedd2e4d5951e39e9abe301873c",
    ),
    (
        "VORT_0004",
        "7ff8011f8a9c0dafee8cf39ee6d3838bb183693a797803677827d880f3c396f1",
    ),
    (
        "fort.34",
        "7ff8011f8a9c0dafee8cf39ee6d3838bb183693a797803677827d880f3c396f1",
    ),
    (
        "gate",
        "0a02538ab2745f6122bea510b88d58eb422577b4ded70ea6a7f8c9adaddd966a",
    ),
    (
        "matlabin",
        "8cae81643fd8e0f96ea49cc56871510b126ca62a6d45facf894dbe0255d05fd0",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE1_KGC_DOUBLE_DET: &[(&str, &str)] = &[
    (
        "DETPART_0001",
        "258d98c79f358e8a3fad4b68328db9e1462f0a11d9bd2d49918911696f5ab9cf",
    ),
    (
        "DETPART_0002",
        "6ed6b75c27e186c3ff0ee43ece26856d7e7a073eca0732df34dc9c1bc895f2ab",
    ),
    (
        "DETPART_0003",
        "e75011d3bcdd2426ea67ac6279c0a95f3d485840021e62e9f6188632ba787576",
    ),
    (
        "DETPART_0004",
        "680645217ff6d0400b44d3e8ebc232a4aec5e0a182d12f1cc6717323459aac80",
    ),
    (
        "DT",
        "5b311e62b53e7ff534f2b71663846e4d1766c2631c6f8f71ed92e62fefe80585",
    ),
    (
        "ENERGY",
        "a77ee853bec0e8ccf4821b3eaf2493c5b2f2cd4182aada0184de64602e03d304",
    ),
    (
        "EPART",
        "772cd2a185897e703737fedee26b7df721f745e20826166c7b0b29bbcd8cf4b3",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "d19ae22a1c664e005c18893a9ba14b7759861aac3820785cae5d9036780ba0cb",
    ),
    (
        "INDAT",
        "157eab3744936bd2907e4099c08dfd5af956387b6eaef9b7f69155cf5ed9d8d6",
    ),
    (
        "IPART",
        "93764caacd68e83bc1a091693bb4752a65b14d27356b7abc36a60eaae33da7f1",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "PART_0001",
        "ed3e0fbf70be16423ded473a5cc82456f246ce76bd1f615b9bd58635770237e1",
    ),
    (
        "PART_0002",
        "bd168cb438155ab62664af1c752ce24e20e688dfb135036b8e2f3d9968fbf618",
    ),
    (
        "PART_0003",
        "b3d0b6c8f3177f4c030061a32be707134e8ef96e3370d4fd7914c9614e3554bb",
    ),
    (
        "PART_0004",
        "3c1f00ed82f8252cdab0179c884fa44b586523075adf83e9909f6e90155ea73c",
    ),
    (
        "RESTART",
        "cbc24556dc110e2f2a4b1fcd1d2008cc7005c54071f847f30cb1f32fd204ed3e",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "02dab3105e313b7c2729f85e3cb332590d9a28a25582c33740228c07c8ee68a8",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
];
const CASE3_RIEMANNNC: &[(&str, &str)] = &[
    (
        "DT",
        "22c08259373a93187e3cb683f4cd26c534a11892785bcad0f93a5d3d41c9e45c",
    ),
    (
        "ENERGY",
        "9e7beb4bb33ac3e0429cf29e947ab0fc23e1e3e211837028ec3354faf61777e1",
    ),
    (
        "EPART",
        "10c708f6e20d1c771a25d254970116d5690611f5693e4c69456c906fe24c9ec4",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "Floating_Bodies.txt",
        "ca21eafc17f332ca2f42128ae470c1934e3edbaa1555c2242dd6ac510bd8335f",
    ),
    (
        "INDAT",
        "91446aed876aa72d44077aa8ed6a5bc855a3e7ef1c796e24e6b3ecace5fae565",
    ),
    (
        "IPART",
        "ff85f93ac5a67c75766091b7ea0ff0db931a91d14d62740f98bde060f2bec3a3",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
    (
        "NORMALS.init",
        "593fc9f67a704ff466bef245c2c637ccc9bba397e49728d96647cf3b2fe00a02",
    ),
    (
        "PART_0001",
        "73d89e294be58db4fe4990bd7b8f3c0d6c98a81ce12489b5ebfe81a539f07e48",
    ),
    (
        "PART_0002",
        "56547af06de0e208edb07b7f848555be2f2864a64bb62e695a367c108d427bb2",
    ),
    (
        "PART_0003",
        "531790ab355c25c2ae117f9545a5abfca1f4aeb4a21a3c145e99d30f0d66d87a",
    ),
    (
        "PART_0004",
        "5055a24c67b80c5a2bd872c87242e0477bce964f559aa00b64f033327a465ea4",
    ),
    (
        "RESTART",
        "d541abd36a79c269466de31f8b44e67b872f006a71a7772b2bc0d5a3f7bf2a00",
    ),
    (
        "Tsunami_Landslide.txt",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "gate",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "matlabin",
        "4678c04555885c80a1c2c865d4593a66dd142958cd959e133417392dbf6c3c96",
    ),
    (
        "obstacle",
        "b8a96985aa2b584a1e4cf3f68f5d143373d058b3e49f6e451c54974c844149da",
    ),
    (
        "wavemaker",
        "2fd73868e4f19fda42275936c11e57cd3f46b0be68675ff93edc17050e26c368",
    ),
];
const CASE1_IDEALGAS: &[(&str, &str)] = &[
    (
        "INDAT",
        "25d8186aa8955ccf13222bbd61e1dd749c0206e21e7392a596129d6c237fff81",
    ),
    (
        "IPART",
        "150b28ae170d89eb56e3c457c220a8133fa6112e555bb219008da81ab2cc1c20",
    ),
];
