//! The ParaView files, read back by a real VTK reader (meshio, from PyPI) through
//! `tests/vtu_check.py`: every `.vtu` has np points and vertex cells, every field equals the
//! particle file's values (and VORT's), `kind` follows INDAT and Floating_Bodies.txt, and the
//! `.pvd` times equal the run's output times (DT).
//!
//! - a small dam break with vorticity, run with `case --vtu` (files written as the run goes);
//!   `sphysics vtu` on a copy of the same run writes the same bytes;
//! - the Fortran's golden Case6 (floating bodies, a paddle), converted by `sphysics vtu`.
//!
//! Without python3 and meshio the tests fail (`.ci/run` installs meshio); `SPHYSICS_PYTHON`
//! names another interpreter.

mod common;
use common::{case_into, copy_files, names, ok, vorticity_deck};

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn scratch(name: &str) -> PathBuf {
    common::target_scratch("vtu", name)
}

fn sphysics(args: &[&str]) -> Output {
    common::sphysics(Path::new("."), args)
}

/// The Python with meshio; a panic when it is missing.
fn python() -> String {
    let py = std::env::var("SPHYSICS_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let found = Command::new(&py)
        .args(["-c", "import meshio, numpy"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if found {
        return py;
    }
    // A missing reader fails: a read-back test that skips would prove nothing (.ci/run installs it).
    panic!("{py} with meshio and numpy not found: python3 -m pip install meshio (or set SPHYSICS_PYTHON)");
}

/// Runs the meshio check on a run folder.
fn check(py: &str, run: &Path) {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vtu_check.py");
    let o = Command::new(py)
        .arg(&script)
        .arg(run)
        .stdin(Stdio::null())
        .output()
        .expect("start python");
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{}: {out}{}",
        run.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    eprintln!("{}", out.trim());
}

#[test]
fn run_vtu_is_read_back_by_meshio_and_equals_sphysics_vtu() {
    let root = scratch("tiny");
    let deck = vorticity_deck(&root);
    let a = root.join("a");
    case_into(&deck, &a, &["--vtu"]);
    assert!(a.join("VORT_0001").is_file(), "the deck writes VORT files");
    let vtu_files = names(&a.join("vtu"));
    assert!(
        vtu_files.contains(&"IPART.vtu".to_string())
            && vtu_files.contains(&"PART_0001.vtu".to_string())
            && vtu_files.contains(&"EPART.vtu".to_string())
            && vtu_files.contains(&"PART.pvd".to_string()),
        "vtu/ holds {vtu_files:?}"
    );
    assert!(
        !vtu_files.iter().any(|n| n.starts_with('.')),
        "a temporary file was left: {vtu_files:?}"
    );

    // the same run converted afterwards gives the same bytes
    let b = root.join("b");
    copy_files(&a, &b);
    ok(&sphysics(&["vtu", b.to_str().unwrap()]), "sphysics vtu");
    assert_eq!(vtu_files, names(&b.join("vtu")));
    for n in &vtu_files {
        let x = std::fs::read(a.join("vtu").join(n)).unwrap();
        let y = std::fs::read(b.join("vtu").join(n)).unwrap();
        assert!(x == y, "vtu/{n}: run --vtu and sphysics vtu differ");
    }

    // --vtu changes none of the run's own files (sph.out holds wall-clock seconds)
    let c = root.join("c");
    case_into(&deck, &c, &[]);
    let run_files: Vec<String> = names(&c)
        .into_iter()
        // sph.out holds wall-clock times; the generator's log names the folder it wrote into
        .filter(|n| n != "sph.out" && n != "dambreak_vort.out")
        .collect();
    assert!(run_files.contains(&"PART_0001".to_string()));
    for n in &run_files {
        let x = std::fs::read(a.join(n)).unwrap();
        let y = std::fs::read(c.join(n)).unwrap();
        assert!(x == y, "{n}: differs between runs with and without --vtu");
    }

    check(&python(), &a);
}

#[test]
fn golden_case6_floating_bodies_read_back_by_meshio() {
    let golden = common::golden();
    let d = scratch("case6");
    copy_files(&golden.join("Case6/short"), &d);
    let o = sphysics(&["vtu", d.to_str().unwrap()]);
    ok(&o, "sphysics vtu");
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(
        said.contains("6 files (IPART, PART_0001..PART_0004, EPART)"),
        "stdout: {said}"
    );
    check(&python(), &d);
}

#[test]
fn a_folder_that_is_no_run_is_one_line_and_exit_1() {
    let d = scratch("empty");
    let o = sphysics(&["vtu", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("sphysics: ") && err.contains("INDAT"),
        "{err}"
    );
    assert!(!d.join("vtu").exists(), "nothing is written");
}

/// A PART file holding gfortran's `NaN`, `Infinity` and `-Infinity` (a run that went unstable)
/// is converted with those values as they are (meshio reads them back equal, NaN for NaN), and
/// `sphysics vtu` warns once for that file with the count and the first such particle.
#[test]
fn non_finite_values_are_written_as_they_are_with_a_warning() {
    let root = scratch("non-finite");
    let d = root.join("run");
    case_into(&common::tiny_deck_path(), &d, &[]);
    let part = d.join("PART_0003");
    common::put_non_finite(
        &part,
        &[
            (300, 0, "Infinity"),
            (300, 1, "NaN"),
            (300, 5, "-Infinity"),
            (12, 4, "NaN"),
            (301, 2, "-Infinity"),
        ],
    );
    let o = sphysics(&["vtu", d.to_str().unwrap()]);
    ok(&o, "sphysics vtu");
    assert_eq!(
        common::warnings(&o),
        [format!(
            "sphysics: warning: {}: 3 particles with a non-finite field (the first: line 12, field 5 rho = NaN): written as they are (NaN, Inf or -Inf in the .vtu)",
            part.display()
        )]
    );
    let bytes = std::fs::read(d.join("vtu/PART_0003.vtu")).unwrap();
    let has = |v: &[u8]| bytes.windows(v.len()).any(|w| w == v);
    assert!(
        has(&f64::INFINITY.to_le_bytes()),
        "x = Infinity in the points"
    );
    assert!(
        has(&f32::NEG_INFINITY.to_le_bytes()),
        "-Infinity in a field"
    );
    check(&python(), &d);
}

/// A VORT file holding `NaN` or `Infinity`: the values go into the .vtu's vorticity as they
/// are, with one warning naming the VORT file, the count and the first.
#[test]
fn non_finite_vorticity_is_written_as_it_is_with_a_warning() {
    let root = scratch("non-finite-vort");
    let deck = vorticity_deck(&root);
    let d = root.join("run");
    case_into(&deck, &d, &[]);
    let vort = d.join("VORT_0001");
    common::put_non_finite(&vort, &[(5, 0, "-Infinity"), (40, 0, "NaN")]);
    let o = sphysics(&["vtu", d.to_str().unwrap()]);
    ok(&o, "sphysics vtu");
    assert_eq!(
        common::warnings(&o),
        [format!(
            "sphysics: warning: {}: 2 vorticity values not finite (the first: line 5 = -Infinity): written as they are (NaN, Inf or -Inf in the .vtu)",
            vort.display()
        )]
    );
    check(&python(), &d);
}
