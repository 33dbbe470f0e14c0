//! A run restarted from the Fortran's RESTART file (INDAT `i_restartRun` = 1, SPEC §3.4) writes
//! what the Fortran's restarted run writes: the golden Case2 short outputs, INDAT edited to
//! restart with tmax = 0.065 (two more PART files), compared by SHA-256 with the Fortran's run.

mod common;

use common::{golden_root, sha256_hex};
use sphysics::solver::{run, RunOptions};

/// Inputs and the solver outputs a restarted run reads or continues.
const COPY: &[&str] = &[
    "Case2.txt",
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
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

/// SHA-256 of every file the Fortran's Case2 SPHYSICS_2D (gfortran 12.2, -O3) wrote or left
/// after restarting in such a folder (INDAT line 31 `6.49999976E-02`, line 37 `1`).
const FORTRAN: &[(&str, &str)] = &[
    (
        "PART_0005",
        "2c2297c300afda8d6eeac0610e5c7a623bdba232a290d0caaecfda8342a5f0b5",
    ),
    (
        "PART_0006",
        "7a047d029db88491967d17cf51d199222fb272a8aa1286795aa4d0eb068be4d3",
    ),
    (
        "DT",
        "39b8ecee40c0b5e9f8a454dff5ec71bdff684d4b92579f655f06bd41b22a453b",
    ),
    (
        "ENERGY",
        "2dad01e982d8d3b316cb34b7bf4a0c92d6c649bb77baf8c508d3a1edf1defd6b",
    ),
    (
        "EPART",
        "acb35407c5960ba3e68f0d041173464a059620910da31350159cc0d6085ec0b6",
    ),
    (
        "RESTART",
        "1c7786114748402573736fff0def955be69e5112e3eaa158b9c49dfc54e86f21",
    ),
    (
        "Floating_Bodies.RESTART",
        "126ede54c242609db79e998d1fc70ac53b84309536c7c694f67f1394908a1777",
    ),
    (
        "MovingBodyHistory.out",
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855",
    ),
];

#[test]
fn case2_restart_from_fortran_restart() {
    let Some(root) = golden_root() else { return };
    let g = root.join("Case2/short");
    let dir = std::env::temp_dir().join(format!("sphysics-restart-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in COPY {
        std::fs::copy(g.join(f), dir.join(f))
            .unwrap_or_else(|e| panic!("{}: {e}", g.join(f).display()));
    }
    // INDAT: line 31 tmax, line 37 i_restartRun (1-based)
    let indat = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let mut lines: Vec<String> = indat.lines().map(str::to_owned).collect();
    assert_eq!(lines[36].trim(), "0", "INDAT:37 i_restartRun");
    lines[30] = "   6.49999976E-02".to_owned();
    lines[36] = "           1".to_owned();
    let mut text = lines.join("\n");
    text.push('\n');
    std::fs::write(dir.join("INDAT"), text).unwrap();

    run(
        &dir,
        &RunOptions {
            quiet: true,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("restarted run failed: {e:#}"));

    let mut bad = Vec::new();
    for (f, want) in FORTRAN {
        match std::fs::read(dir.join(f)) {
            Ok(data) => {
                let got = sha256_hex(&data);
                if got != *want {
                    bad.push(format!("{f}: sha256 {got}, Fortran {want}"));
                }
            }
            Err(e) => bad.push(format!("{f}: {e}")),
        }
    }
    if dir.join("PART_0007").exists() {
        bad.push("PART_0007: written, the Fortran stops at PART_0006".to_owned());
    }
    assert!(
        bad.is_empty(),
        "{} differs from the Fortran's restart:\n{}",
        dir.display(),
        bad.join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);
}
