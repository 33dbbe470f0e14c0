//! The non-conservative Riemann solver (Parshikov, `iRiemannSolver = 2`), which no demo deck
//! uses: the golden Case7 deck with that answer instead of 1 (so: cubic kernel, symplectic
//! step, laminar viscosity, Monaghan's boundary, TVD with beta = 1.3, tabulated paddle, K=f64)
//! runs through `sphysics case`, stays finite, and writes files byte-identical to what the
//! Fortran (SPHYSICS_2D built by its own SPHYSICS.mak for this deck, gfortran 12 -O3) wrote,
//! compared through FNV-1a 64 fingerprints (`tests/data/riemann/<test>.fnv1a64`).
//!
//! The one file of the Fortran's not reproduced is `fort.146`, a debug line the Fortran's
//! `self_BC_Monaghan_RiemannNonConservative_2D.f` writes whenever particles 8496 and 8504 meet
//! in one cell after step 29.

mod common;
use common::{assert_none, copy_present, fnv1a64, golden_short, hash_table, sphysics_ok, TempDir};
use std::path::Path;

/// Golden Case7's short deck with the answer of line `line` (1-based; it must mention `what`
/// and start with `from`) set to `to`, run through `sphysics case` in a fresh folder; every
/// file of `tests/data/riemann/<tag>.fnv1a64` must have its fingerprint.
fn case7_variant(tag: &str, line: usize, what: &str, from: char, to: &str) -> TempDir {
    let g = golden_short("Case7");
    let dir = TempDir::new(&format!("riemann-{tag}"));
    let deck = std::fs::read_to_string(g.join("Case7.txt")).unwrap();
    let mut lines: Vec<String> = deck.lines().map(str::to_string).collect();
    let l = &mut lines[line - 1];
    assert!(
        l.contains(what) && l.starts_with(from),
        "line {line} of the Case7 deck: {l:?}"
    );
    l.replace_range(0..1, to);
    std::fs::write(dir.join("Case7v.txt"), lines.join("\n") + "\n").unwrap();
    copy_present(&g, &dir, &["FocusWavePaddle.dat"]);
    sphysics_ok(&dir, ["case", "Case7v.txt"]);
    let mut errs = Vec::new();
    for (name, want) in hash_table(&format!("riemann/{tag}.fnv1a64")) {
        let got = format!("{:016x}", fnv1a64(&std::fs::read(dir.join(&name)).unwrap()));
        if got != want {
            errs.push(format!("{name}: fingerprint {got}, the Fortran's {want}"));
        }
    }
    assert_none(tag, &errs);
    dir
}

/// Line 57: "Use of Riemann Solver: 0=None, 1=Conservative (Vila), 2=NonConservative"; the
/// short run writes 4 PART files (tmax 0.2 s).
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn nonconservative_case7_derived() {
    let dir = case7_variant(
        "nonconservative_case7_derived",
        57,
        "Riemann Solver",
        '1',
        "2",
    );
    let indat = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let indat = legacy_format::indat::Indat::parse("INDAT", &indat).unwrap();
    assert_eq!((indat.i_riemann_solver, indat.i_tvd), (2, 1));
    // stable: every PART value finite, the densities near rho0
    for n in ["PART_0001", "PART_0002", "PART_0003", "PART_0004", "EPART"] {
        finite_with_densities_near_rho0(&dir.join(n));
    }
}

fn finite_with_densities_near_rho0(p: &Path) {
    let t = std::fs::read_to_string(p).unwrap();
    for (k, l) in t.lines().enumerate() {
        let v: Vec<f64> = (0..7)
            .map(|c| l[c * 16..c * 16 + 16].trim().parse::<f64>().unwrap())
            .collect();
        let at = format!("{}:{}", p.display(), k + 1);
        assert!(v.iter().all(|x| x.is_finite()), "{at}: {l}");
        assert!((900.0..1100.0).contains(&v[4]), "{at}: density {}", v[4]);
    }
}

/// The golden Case7 short deck with the predictor–corrector step (line 3: `1` instead of
/// `3`), that is `step_predictor_corrector_Conservative_2D.f`, against the Fortran's own
/// SPHYSICS.mak build (gfortran 12 -O3).
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn conservative_predictor_corrector_case7_derived() {
    case7_variant(
        "conservative_predictor_corrector_case7_derived",
        3,
        "Time-stepping algorithm",
        '3',
        "1",
    );
}
