//! `sphysics gen` against the Fortran generator's files for the seven demo decks (short/ and
//! full/), byte for byte; plus the CLI binary once with a deck path and once on stdin.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const CASES: [u32; 7] = [1, 2, 3, 4, 6, 7, 8];
/// Generator files compared when the golden folder has them.
const FILES: [&str; 10] = [
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
    "NORMALS.init",
    "Benchmark_4_initialPositions.dat",
];
/// Data files a deck needs, copied next to it.
const DATA: [&str; 2] = ["FocusWavePaddle.dat", "Benchmark_4_run30.txt"];

fn golden() -> Option<PathBuf> {
    let (dir, from_env) = match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(d) => (PathBuf::from(d), true),
        None => (
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
            false,
        ),
    };
    if dir.is_dir() {
        Some(dir)
    } else if from_env {
        panic!("SPHYSICS_GOLDEN={} is not a folder", dir.display());
    } else {
        eprintln!("golden files not found at {}, skipped", dir.display());
        None
    }
}

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "sphysics-gen-golden-{}-{}",
        std::process::id(),
        tag
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The first differing line of two files, or None if they are equal.
fn first_diff(name: &str, want: &[u8], got: &[u8]) -> Option<String> {
    if want == got {
        return None;
    }
    let w = String::from_utf8_lossy(want);
    let g = String::from_utf8_lossy(got);
    let (wl, gl): (Vec<&str>, Vec<&str>) = (w.split('\n').collect(), g.split('\n').collect());
    for k in 0..wl.len().max(gl.len()) {
        let a = wl.get(k).copied().unwrap_or("<end of file>");
        let b = gl.get(k).copied().unwrap_or("<end of file>");
        if a != b {
            return Some(format!(
                "{name}: line {} differs ({} vs {} lines)\n  golden: {a:?}\n  ours:   {b:?}",
                k + 1,
                wl.len(),
                gl.len()
            ));
        }
    }
    Some(format!("{name}: differs (line endings or bytes)"))
}

/// Copies the deck and its data files into a fresh folder; returns (folder, deck path).
fn stage(src: &Path, n: u32, tag: &str) -> (PathBuf, PathBuf) {
    let dir = fresh_dir(tag);
    let deck = dir.join(format!("Case{n}.txt"));
    std::fs::copy(src.join(format!("Case{n}.txt")), &deck).unwrap();
    for d in DATA {
        if src.join(d).exists() {
            std::fs::copy(src.join(d), dir.join(d)).unwrap();
        }
    }
    (dir, deck)
}

fn run_lib(deck: &Path, dir: &Path) {
    let text = std::fs::read_to_string(deck).unwrap();
    let case = legacy_format::deck::parse_deck(&deck.display().to_string(), &text)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut log = Vec::new();
    sphysics::gen::generate(&case, dir, dir, &mut log).unwrap_or_else(|e| panic!("{e:#}"));
    assert!(!log.is_empty());
}

/// Compares every generator file `want_dir` holds (files absent there must be absent here
/// too, except for the names in `fallback`, taken from `fallback_dir`).
fn compare(
    n: u32,
    which: &str,
    got_dir: &Path,
    want_dir: &Path,
    fallback_dir: &Path,
) -> Vec<String> {
    let mut errs = Vec::new();
    for f in FILES {
        let want = want_dir.join(f);
        let want = if want.exists() || f == "INDAT" {
            want
        } else {
            fallback_dir.join(f)
        };
        let got = got_dir.join(f);
        match (std::fs::read(&want), std::fs::read(&got)) {
            (Ok(w), Ok(g)) => {
                if let Some(d) = first_diff(f, &w, &g) {
                    errs.push(format!("Case{n}/{which}: {d}"));
                }
            }
            (Ok(_), Err(_)) => errs.push(format!("Case{n}/{which}: {f} was not written")),
            (Err(_), Ok(_)) => errs.push(format!(
                "Case{n}/{which}: {f} written but the golden has none"
            )),
            (Err(_), Err(_)) => {}
        }
    }
    // the precision answer is the deck's last non-blank line: 1 single (kind 4), 2 double (8)
    let deck = std::fs::read_to_string(want_dir.join(format!("Case{n}.txt"))).unwrap();
    let answer = deck.lines().rev().find(|l| !l.trim().is_empty()).unwrap();
    let kind = if answer.split_whitespace().next() == Some("1") {
        4
    } else {
        8
    };
    let want = format!("      parameter(kind_XZ= {kind})\n");
    let pk = std::fs::read_to_string(got_dir.join("precision_kind.2D")).unwrap_or_default();
    if pk != want {
        errs.push(format!(
            "Case{n}/{which}: precision_kind.2D is {pk:?}, want {want:?}"
        ));
    }
    errs
}

#[test]
fn demo_decks_byte_identical() {
    let Some(g) = golden() else { return };
    let mut errs = Vec::new();
    for n in CASES {
        for which in ["short", "full"] {
            let src = g.join(format!("Case{n}/{which}"));
            let (dir, deck) = stage(&src, n, &format!("{n}-{which}"));
            run_lib(&deck, &dir);
            let short = g.join(format!("Case{n}/short"));
            errs.extend(compare(n, which, &dir, &src, &short));
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
}

#[test]
fn cli_with_deck_and_with_stdin() {
    let Some(g) = golden() else { return };
    let exe = env!("CARGO_BIN_EXE_sphysics");
    let src = g.join("Case7/short");
    // deck path; the paddle file is found next to the deck, the output goes to --dir
    let (deck_dir, deck) = stage(&src, 7, "cli-deck");
    let out = fresh_dir("cli-out");
    let st = Command::new(exe)
        .arg("gen")
        .arg(&deck)
        .arg("--dir")
        .arg(&out)
        .stdout(Stdio::piped())
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let errs = compare(7, "cli", &out, &src, &src);
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
    assert!(String::from_utf8_lossy(&st.stdout).contains("np"));

    // stdin; run in the folder that holds the deck's data
    let src = g.join("Case1/short");
    let (dir, deck) = stage(&src, 1, "cli-stdin");
    let st = Command::new(exe)
        .arg("gen")
        .current_dir(&dir)
        .stdin(std::fs::File::open(&deck).unwrap())
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let errs = compare(1, "stdin", &dir, &src, &src);
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
    for d in [deck_dir, out, dir] {
        let _ = std::fs::remove_dir_all(d);
    }
}
