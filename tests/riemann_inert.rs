//! The non-conservative Riemann solver (`iRiemannSolver = 2`) with Dalrymple's boundaries
//! (`IBC = 2`): SPHYSICSgen_2D's makefile links celij_BC_Dalrymple_2D / self_BC_Dalrymple_2D
//! (or their floating-body versions), which never call the Riemann solver, so SPHYSICS_2D runs
//! the plain Dalrymple scheme. `sphysics` runs it too, byte for byte, with one warning that
//! the option has no effect.
//!
//! Each deck is derived at test time from a golden short deck by line edits; every output is
//! compared by SHA-256 with what the Fortran wrote for the same deck (`riemann_inert.sha256`).

use std::path::{Path, PathBuf};

mod common;
use common::sha256_hex;

const TVD_LINE: &str = "0,1.3   \t\tUse TVD, slope limiter (beta_lim)?";
const VERLET_LINE: &str = "40                      ndt_VerletPerform ?";

/// A line edit of a golden deck (1-based lines of the golden deck).
enum Edit {
    /// the answer (first token) of the line
    Set(usize, &'static str),
    InsertAfter(usize, &'static str),
}
use Edit::*;

fn derive(golden: &str, edits: &[Edit]) -> String {
    let mut out = Vec::new();
    for (k, l) in golden.split('\n').enumerate() {
        let mut line = l.to_string();
        for e in edits {
            if let Set(m, v) = e {
                if *m == k + 1 {
                    let end = l.find(char::is_whitespace).unwrap_or(l.len());
                    line = format!("{v}{}", &l[end..]);
                }
            }
        }
        out.push(line);
        for e in edits {
            if let InsertAfter(m, v) = e {
                if *m == k + 1 {
                    out.push(v.to_string());
                }
            }
        }
    }
    out.join("\n")
}

fn table(tag: &str) -> Vec<(String, String)> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/riemann_inert.sha256");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let t: Vec<(String, String)> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            (v.len() == 3 && v[0] == tag).then(|| (v[1].to_string(), v[2].to_string()))
        })
        .collect();
    assert!(t.len() >= 8, "{tag}: no fingerprints in {}", p.display());
    t
}

fn scratch(tag: &str) -> PathBuf {
    common::target_scratch("riemann_inert", tag)
}

/// Generates and runs the derived deck with the `sphysics` command; compares every file.
fn inert(tag: &str, case: u32, edits: &[Edit]) {
    let root = common::golden();
    let g = root.join(format!("Case{case}/short/Case{case}.txt"));
    let deck = derive(&std::fs::read_to_string(&g).unwrap(), edits);
    let d = scratch(tag);
    std::fs::write(d.join("deck.txt"), &deck).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["case", "deck.txt"])
        .current_dir(&d)
        .env("SPHYSICS_NO_PROGRESS", "1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{tag}: {err}");
    // one warning from the deck, one from INDAT; nothing else is a warning
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 2, "{tag}: {err}");
    assert!(
        warnings[0].starts_with("sphysics: warning: deck.txt:"),
        "{err}"
    );
    assert!(
        warnings[1].starts_with("sphysics: warning: INDAT:41: "),
        "{err}"
    );
    assert!(
        warnings.iter().all(|w| w.contains("has no effect")),
        "{err}"
    );
    let mut bad = Vec::new();
    for (name, sum) in table(tag) {
        match std::fs::read(d.join(&name)) {
            Ok(b) if sha256_hex(&b) == sum => {}
            Ok(_) => bad.push(format!("{name} differs from the Fortran's")),
            Err(e) => bad.push(format!("{name}: {e}")),
        }
    }
    assert!(bad.is_empty(), "{tag}: {}", bad.join("; "));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn case1_laminar_riemann_nc_dalrymple() {
    inert(
        "c1_nc_dal",
        1,
        &[
            Set(7, "2"),
            Set(8, "1.0e-6"),
            Set(37, "2"),
            InsertAfter(37, TVD_LINE),
        ],
    );
}

#[test]
fn case1_kc_riemann_nc_dalrymple() {
    inert(
        "c1_nc_dal_kc",
        1,
        &[
            Set(6, "1"),
            Set(7, "2"),
            Set(8, "1.0e-6"),
            Set(37, "2"),
            InsertAfter(37, TVD_LINE),
        ],
    );
}

#[test]
fn case1_verlet_riemann_nc_dalrymple() {
    inert(
        "c1_nc_dal_verlet",
        1,
        &[
            Set(3, "2"),
            InsertAfter(3, VERLET_LINE),
            Set(14, "1"),
            Set(7, "2"),
            Set(8, "1.0e-6"),
            Set(37, "2"),
            InsertAfter(37, TVD_LINE),
        ],
    );
}

/// floating bodies: celij/self_BC_Dalrymple_FloatingBodies_2D
#[test]
fn case8_riemann_nc_dalrymple_floating() {
    inert(
        "c8_nc_dal",
        8,
        &[
            Set(7, "2"),
            Set(8, "1.0e-6"),
            Set(62, "2"),
            InsertAfter(62, TVD_LINE),
        ],
    );
}
