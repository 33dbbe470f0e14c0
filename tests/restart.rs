//! A run restarted from the Fortran's RESTART file (INDAT `i_restartRun` = 1) writes
//! what the Fortran's restarted run writes: the golden Case2 short outputs, INDAT edited to
//! restart with tmax = 0.065 (two more PART files), compared by SHA-256 with the Fortran's run:
//! `tests/data/restart/case2_restart_from_fortran_restart.sha256`, every file the Fortran's
//! Case2 SPHYSICS_2D (gfortran 12.2, -O3) wrote or left after restarting in such a folder
//! (INDAT line 31 `6.49999976E-02`, line 37 `1`).

mod common;

use common::{
    assert_none, copy_present, golden_short, hash_table, sha256_mismatches, TempDir, GENERATED,
    SHORT_OUTPUTS,
};
use sphysics::solver::{run, RunOptions};

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn case2_restart_from_fortran_restart() {
    let g = golden_short("Case2");
    let dir = TempDir::new("restart-case2");
    // the deck, the generator's files and the run's outputs, which the restart reads or continues
    let copy: Vec<&str> = ["Case2.txt"]
        .into_iter()
        .chain(GENERATED)
        .chain(SHORT_OUTPUTS)
        .collect();
    for f in &copy {
        assert!(g.join(f).is_file(), "{} is missing", g.join(f).display());
    }
    copy_present(&g, &dir, &copy);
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

    let table = hash_table("restart/case2_restart_from_fortran_restart.sha256");
    let mut bad = sha256_mismatches("Case2 restarted", &dir, &table);
    if dir.join("PART_0007").exists() {
        bad.push("PART_0007: written, the Fortran stops at PART_0006".to_owned());
    }
    assert_none(
        &format!("{} against the Fortran's restart", dir.display()),
        &bad,
    );
}
