//! `sphysics gen` against the Fortran generator's files for the seven demo decks (short/ and
//! full/), byte for byte; plus the CLI binary once with a deck path and once on stdin.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

mod common;
use common::{copy_present, golden, same_file, sphysics_input, sphysics_ok, TempDir, GENERATED};

const CASES: [u32; 7] = [1, 2, 3, 4, 6, 7, 8];
/// Generator files compared when the golden folder has them, besides [`GENERATED`].
const SOMETIMES: [&str; 2] = ["NORMALS.init", "Benchmark_4_initialPositions.dat"];
/// Data files a deck needs, copied next to it.
const DATA: [&str; 2] = ["FocusWavePaddle.dat", "Benchmark_4_run30.txt"];

/// Copies the deck and its data files into a fresh folder; returns (folder, deck path).
fn stage(src: &Path, n: u32, tag: &str) -> (TempDir, PathBuf) {
    let dir = TempDir::new(&format!("gen-golden-{tag}"));
    let deck = dir.join(format!("Case{n}.txt"));
    std::fs::copy(src.join(format!("Case{n}.txt")), &deck).unwrap();
    copy_present(src, &dir, &DATA);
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
    for f in GENERATED.into_iter().chain(SOMETIMES) {
        let want = want_dir.join(f);
        let want = if want.exists() || f == "INDAT" {
            want
        } else {
            fallback_dir.join(f)
        };
        let got = got_dir.join(f);
        match (want.exists(), got.exists()) {
            (true, true) => {
                if let Err(d) = same_file(&got, &want) {
                    errs.push(format!("Case{n}/{which}: {d}"));
                }
            }
            (true, false) => errs.push(format!("Case{n}/{which}: {f} was not written")),
            (false, true) => errs.push(format!(
                "Case{n}/{which}: {f} written but the golden has none"
            )),
            (false, false) => {}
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
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn demo_decks_byte_identical() {
    let g = golden();
    let mut errs = Vec::new();
    for n in CASES {
        for which in ["short", "full"] {
            let src = g.join(format!("Case{n}/{which}"));
            let (dir, deck) = stage(&src, n, &format!("{n}-{which}"));
            run_lib(&deck, &dir);
            let short = g.join(format!("Case{n}/short"));
            errs.extend(compare(n, which, &dir, &src, &short));
        }
    }
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn cli_with_deck_and_with_stdin() {
    let g = golden();
    // deck path; the output goes to --dir
    let src = g.join("Case7/short");
    let (_deck_dir, deck) = stage(&src, 7, "cli-deck");
    let out = TempDir::new("gen-golden-cli-out");
    let args = [
        OsStr::new("gen"),
        deck.as_os_str(),
        OsStr::new("--dir"),
        out.as_os_str(),
    ];
    // from another folder: the paddle file is looked up next to the deck
    let o = sphysics_ok(&std::env::temp_dir(), args);
    let errs = compare(7, "cli", &out, &src, &src);
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
    assert!(String::from_utf8_lossy(&o.stdout).contains("np"));

    // stdin; run in the folder that holds the deck's data
    let src = g.join("Case1/short");
    let (dir, deck) = stage(&src, 1, "cli-stdin");
    let text = std::fs::read_to_string(&deck).unwrap();
    let o = sphysics_input(&dir, &["gen"], &text);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let errs = compare(1, "stdin", &dir, &src, &src);
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
}
