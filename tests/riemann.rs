//! The non-conservative Riemann solver (Parshikov, `iRiemannSolver = 2`), which no demo deck
//! uses: the golden Case7 deck with that answer instead of 1 (so: cubic kernel, symplectic
//! step, laminar viscosity, Monaghan's boundary, TVD with beta = 1.3, tabulated paddle, K=f64)
//! runs through `sphysics case`, stays finite, and writes files byte-identical to what the
//! Fortran (SPHYSICS_2D built by its own SPHYSICS.mak for this deck, gfortran 12 -O3) wrote,
//! compared through FNV-1a 64 fingerprints.
//!
//! The one file of the Fortran's not reproduced is `fort.146`, a debug line the Fortran's
//! `self_BC_Monaghan_RiemannNonConservative_2D.f` writes whenever particles 8496 and 8504 meet
//! in one cell after step 29.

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

fn fnv1a64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in data {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

/// What the Fortran wrote for the derived deck (short run: 4 PART files, tmax 0.2 s).
const FORTRAN_NC7: &[(&str, u64)] = &[
    ("PART_0001", 0xf53a9e73543bae2d),
    ("PART_0002", 0xa2659316158096d3),
    ("PART_0003", 0x227d72424f3324fc),
    ("PART_0004", 0xb400f541790ebbaf),
    ("EPART", 0x7c5f351e064b9168),
    ("DT", 0xb5b4ab6b0984b0ff),
    ("ENERGY", 0xca733cdcef103070),
    ("RESTART", 0xac0b2535aad56865),
    ("Floating_Bodies.RESTART", 0x5701325d4a0242d5),
    ("MovingBodyHistory.out", 0xcbf29ce484222325),
];

#[test]
fn nonconservative_case7_derived() {
    let Some(root) = golden_root() else { return };
    let g = root.join("Case7").join("short");
    let dir = std::env::temp_dir().join(format!("sphysics-riemann-nc7-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let deck = std::fs::read_to_string(g.join("Case7.txt")).unwrap();
    let mut lines: Vec<String> = deck.lines().map(str::to_string).collect();
    // line 57: "Use of Riemann Solver: 0=None, 1=Conservative (Vila), 2=NonConservative"
    assert!(
        lines[56].contains("Riemann Solver") && lines[56].starts_with('1'),
        "line 57 of the Case7 deck: {:?}",
        lines[56]
    );
    lines[56].replace_range(0..1, "2");
    std::fs::write(dir.join("Case7nc.txt"), lines.join("\n") + "\n").unwrap();
    std::fs::copy(
        g.join("FocusWavePaddle.dat"),
        dir.join("FocusWavePaddle.dat"),
    )
    .unwrap();
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("case")
        .arg(dir.join("Case7nc.txt"))
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(st.success(), "sphysics case Case7nc.txt: {st}");
    let indat = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let indat = legacy_format::indat::Indat::parse("INDAT", &indat).unwrap();
    assert_eq!((indat.i_riemann_solver, indat.i_tvd), (2, 1));
    // stable: every PART value finite, the densities near rho0
    for n in ["PART_0001", "PART_0002", "PART_0003", "PART_0004", "EPART"] {
        let t = std::fs::read_to_string(dir.join(n)).unwrap();
        for (k, l) in t.lines().enumerate() {
            let v: Vec<f64> = (0..7)
                .map(|c| l[c * 16..c * 16 + 16].trim().parse::<f64>().unwrap())
                .collect();
            assert!(v.iter().all(|x| x.is_finite()), "{n}:{}: {l}", k + 1);
            assert!(
                (900.0..1100.0).contains(&v[4]),
                "{n}:{}: density {}",
                k + 1,
                v[4]
            );
        }
    }
    let mut errs = Vec::new();
    for (name, want) in FORTRAN_NC7 {
        let got = fnv1a64(&std::fs::read(dir.join(name)).unwrap());
        if got != *want {
            errs.push(format!(
                "{name}: fingerprint {got:016x}, the Fortran's {want:016x}"
            ));
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// What the Fortran (its own SPHYSICS.mak build, gfortran 12 -O3) wrote for the golden Case7
/// short deck with the predictor–corrector step (line 3: `1` instead of `3`), that is
/// `step_predictor_corrector_Conservative_2D.f`.
const FORTRAN_PC7: &[(&str, u64)] = &[
    ("PART_0001", 0xb306427bac27ff65),
    ("PART_0002", 0x4550d70b3d88b706),
    ("PART_0003", 0x69767f7a3f52f990),
    ("PART_0004", 0x1120352ed01c5cf0),
    ("EPART", 0x0f0c7717f7db8e2d),
    ("DT", 0x98154633c3406d00),
    ("ENERGY", 0x63f0b0966bb7a278),
    ("RESTART", 0x113dd3b245fa91d6),
    ("Floating_Bodies.RESTART", 0x5701325d4a0242d5),
    ("MovingBodyHistory.out", 0xcbf29ce484222325),
];

#[test]
fn conservative_predictor_corrector_case7_derived() {
    let Some(root) = golden_root() else { return };
    let g = root.join("Case7").join("short");
    let dir = std::env::temp_dir().join(format!("sphysics-riemann-pc7-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let deck = std::fs::read_to_string(g.join("Case7.txt")).unwrap();
    let mut lines: Vec<String> = deck.lines().map(str::to_string).collect();
    assert!(
        lines[2].contains("Time-stepping algorithm") && lines[2].starts_with('3'),
        "line 3 of the Case7 deck: {:?}",
        lines[2]
    );
    lines[2].replace_range(0..1, "1");
    std::fs::write(dir.join("Case7pc.txt"), lines.join("\n") + "\n").unwrap();
    std::fs::copy(
        g.join("FocusWavePaddle.dat"),
        dir.join("FocusWavePaddle.dat"),
    )
    .unwrap();
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("case")
        .arg(dir.join("Case7pc.txt"))
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(st.success(), "sphysics case Case7pc.txt: {st}");
    let mut errs = Vec::new();
    for (name, want) in FORTRAN_PC7 {
        let got = fnv1a64(&std::fs::read(dir.join(name)).unwrap());
        if got != *want {
            errs.push(format!(
                "{name}: fingerprint {got:016x}, the Fortran's {want:016x}"
            ));
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}
