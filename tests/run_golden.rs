//! `sphysics run` against the Fortran's own outputs (golden Case1/Case2), byte for byte, and the
//! bit-identical `--resume` from the project's checkpoint.

use sphysics::solver::{run, RunOptions};
use std::path::{Path, PathBuf};

fn golden_root() -> Option<PathBuf> {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => {
            let p = PathBuf::from(p);
            assert!(
                p.is_dir(),
                "SPHYSICS_GOLDEN={} is not a folder",
                p.display()
            );
            Some(p)
        }
        None => {
            let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden");
            if p.is_dir() {
                Some(p)
            } else {
                eprintln!("golden files not found at {}, skipped", p.display());
                None
            }
        }
    }
}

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

/// Run Case1 short to the end; run it again, stop after PART_0002, resume from the checkpoint;
/// every file of the first run must be identical in the second.
#[test]
fn resume_is_bit_identical() {
    let Some(root) = golden_root() else { return };
    let g = root.join("Case1").join("short");
    let a = scratch("resume-a");
    let b = scratch("resume-b");
    copy_inputs(&g, &a, "Case1.txt");
    copy_inputs(&g, &b, "Case1.txt");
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

/// SHA-256 (FIPS 180-4), enough for checking a manifest.
fn sha256_hex(data: &[u8]) -> String {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];
    let mut h: [u32; 8] = [
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
        0x5be0cd19,
    ];
    let mut msg = data.to_vec();
    let bits = (data.len() as u64).wrapping_mul(8);
    msg.push(0x80);
    while msg.len() % 64 != 56 {
        msg.push(0);
    }
    msg.extend_from_slice(&bits.to_be_bytes());
    for block in msg.chunks(64) {
        let mut w = [0u32; 64];
        for t in 0..16 {
            w[t] = u32::from_be_bytes([
                block[4 * t],
                block[4 * t + 1],
                block[4 * t + 2],
                block[4 * t + 3],
            ]);
        }
        for t in 16..64 {
            let s0 = w[t - 15].rotate_right(7) ^ w[t - 15].rotate_right(18) ^ (w[t - 15] >> 3);
            let s1 = w[t - 2].rotate_right(17) ^ w[t - 2].rotate_right(19) ^ (w[t - 2] >> 10);
            w[t] = w[t - 16]
                .wrapping_add(s0)
                .wrapping_add(w[t - 7])
                .wrapping_add(s1);
        }
        let mut v = h;
        for t in 0..64 {
            let s1 = v[4].rotate_right(6) ^ v[4].rotate_right(11) ^ v[4].rotate_right(25);
            let ch = (v[4] & v[5]) ^ (!v[4] & v[6]);
            let t1 = v[7]
                .wrapping_add(s1)
                .wrapping_add(ch)
                .wrapping_add(K[t])
                .wrapping_add(w[t]);
            let s0 = v[0].rotate_right(2) ^ v[0].rotate_right(13) ^ v[0].rotate_right(22);
            let maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
            let t2 = s0.wrapping_add(maj);
            v = [
                t1.wrapping_add(t2),
                v[0],
                v[1],
                v[2],
                v[3].wrapping_add(t1),
                v[4],
                v[5],
                v[6],
            ];
        }
        for k in 0..8 {
            h[k] = h[k].wrapping_add(v[k]);
        }
    }
    h.iter().map(|x| format!("{x:08x}")).collect()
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
