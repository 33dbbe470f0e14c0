//! The `sphysics` command line: help texts, exit status, one-line errors naming file:line, no
//! output on a bad deck, stdin input, the folders `gen`, `run` and `case` work in.

use std::path::Path;
use std::process::Output;

mod common;
use common::{contents, golden, names, sphysics, sphysics_input, tiny_deck, TempDir, GENERATED};

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> TempDir {
    TempDir::new(&format!("cli-{name}"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Asserts a failure with exit status `code` and exactly one stderr line `sphysics: ...`
/// containing every one of `words`; returns that line.
fn assert_fails(o: &Output, code: i32, words: &[&str]) -> String {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(code), "exit status; stderr: {e}");
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 1, "one stderr line expected, found: {e:?}");
    assert!(lines[0].starts_with("sphysics: "), "{e:?}");
    for w in words {
        assert!(lines[0].contains(w), "{w:?} missing from {e:?}");
    }
    lines[0].to_string()
}

/// What `gen` writes for the tiny deck: the generator's files and precision_kind.2D.
fn gen_files() -> impl Iterator<Item = &'static str> {
    GENERATED.into_iter().chain(["precision_kind.2D"])
}

fn assert_generated(dir: &Path) {
    for f in gen_files() {
        assert!(dir.join(f).is_file(), "{} missing", dir.join(f).display());
    }
}

// ---- help --------------------------------------------------------------------------------

fn help(args: &[&str]) -> String {
    let o = sphysics(Path::new("."), args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

/// [`help`], asserting that it names every one of `words`.
fn help_naming(args: &[&str], words: &[&str]) -> String {
    let h = help(args);
    for w in words {
        assert!(h.contains(w), "{} lacks {w:?}", args.join(" "));
    }
    h
}

#[test]
fn top_help_maps_the_old_workflow() {
    let h = help_naming(
        &["--help"],
        &[
            "SPHYSICSgen_2D < CaseN.txt",
            "sphysics gen CaseN.txt",
            "SPHYSICS_2D",
            "sphysics run",
            "CaseN_unix_gfortran.bat",
            "sphysics case CaseN.txt",
            "Exit status",
            "SPHYSICS_NO_PROGRESS",
            "FILE:LINE",
        ],
    );
    let short = help(&["-h"]);
    assert!(short.len() < h.len() / 2, "-h should be short");
    for c in ["gen", "run", "case"] {
        assert!(short.contains(c));
    }
}

#[test]
fn gen_help_explains_files_and_the_prompt_tree() {
    // files read and written
    let h = help_naming(
        &["gen", "--help"],
        &[
            "stdin",
            "--dir",
            "INDAT",
            "IPART",
            "matlabin",
            "Floating_Bodies.txt",
            "precision_kind.2D",
            "NORMALS.init",
            "writes nothing",
        ],
    );
    // the prompt tree, in the deck's order
    let order = [
        "restart",
        "kernel",
        "Wendland",
        "time integration",
        "ndt_VerletPerform",
        "density filter",
        "ndt_FilterPerform",
        "kernel correction",
        "viscosity",
        "vorticity",
        "equation of state",
        "h_SWL",
        "coef",
        "TE0",
        "boundary",
        "ndt_DBCPerform",
        "geometry",
        "lattice",
        "tmax, out",
        "trec_ini",
        "dt, ivar_dt",
        "CFL",
        "coefficient",
        "Riemann solver",
        "iTVD, beta_lim",
        "compiler",
        "precision",
        "BOX (geometry 1)",
        "BEACH (geometry 2)",
        "Paddle",
        "Floating body",
    ];
    let mut at = 0;
    for w in order {
        match h[at..].find(w) {
            Some(i) => at += i + w.len(),
            None => panic!("gen --help: {w:?} missing or out of order"),
        }
    }
    let short = help(&["gen", "-h"]);
    assert!(!short.contains("ndt_VerletPerform"), "-h should be short");
}

#[test]
fn run_and_case_help_name_their_files() {
    help_naming(
        &["run", "--help"],
        &[
            "INDAT",
            "IPART",
            "PART_nnnn",
            "EPART",
            "DT",
            "ENERGY",
            "RESTART",
            "sph.out",
            "--resume",
        ],
    );
    help_naming(
        &["case", "--help"],
        &[
            "CaseN_unix_gfortran.bat",
            "deck's folder",
            "CaseN.out",
            "--dir",
            "paddle motion file",
        ],
    );
}

// ---- command-line and missing-file errors ------------------------------------------------

#[test]
fn bad_command_lines_exit_2_with_one_line() {
    let d = scratch("usage");
    let o = sphysics(&d, ["gen", "--bogus"]);
    assert_fails(&o, 2, &["--bogus", "usage: sphysics gen"]);
    let o = sphysics(&d, ["case"]);
    assert_fails(&o, 2, &["DECK"]);
    let o = sphysics(&d, ["frobnicate"]);
    assert_fails(&o, 2, &["frobnicate"]);
    let o = sphysics(&d, [] as [&str; 0]);
    assert_fails(&o, 2, &["no command"]);
    assert!(stdout(&o).contains("Usage"));
    assert!(names(&d).is_empty());
}

#[test]
fn run_names_the_missing_file() {
    let d = scratch("run_missing");
    let o = sphysics(&d, ["run"]);
    assert_fails(&o, 1, &["INDAT", "not found"]);
    let o = sphysics(&d, ["run", "nowhere"]);
    assert_fails(&o, 1, &["nowhere", "no such folder"]);
    assert!(names(&d).is_empty());
    // a folder named INDAT is said to be one, by run, vtu and plot alike
    std::fs::create_dir(d.join("INDAT")).unwrap();
    for args in [&["run"][..], &["vtu", "."], &["plot", ".", "--series"]] {
        let o = sphysics(&d, args);
        assert_fails(&o, 1, &["INDAT: a folder, expected the INDAT file"]);
    }
}

#[test]
fn case_and_gen_name_a_missing_deck() {
    let d = scratch("deck_missing");
    let o = sphysics(&d, ["case", "Case9.txt"]);
    assert_fails(&o, 1, &["Case9.txt", "deck not found"]);
    let o = sphysics(&d, ["gen", "sub/Case9.txt", "--dir", "out"]);
    assert_fails(&o, 1, &["sub/Case9.txt", "deck not found"]);
    assert!(names(&d).is_empty());
}

// ---- bad decks ----------------------------------------------------------------------------

/// The tiny dam-break deck with line `n` (1-based) replaced.
fn with_line(n: usize, new: &str) -> String {
    let mut l: Vec<String> = tiny_deck().lines().map(str::to_string).collect();
    l[n - 1] = new.to_string();
    l.join("\n") + "\n"
}

/// (name, deck text, the line the error must name, a word of the message)
fn bad_decks() -> Vec<(&'static str, String, usize, &'static str)> {
    let truncated: String = tiny_deck()
        .lines()
        .take(20)
        .map(|l| l.to_string() + "\n")
        .collect();
    vec![
        ("truncated", truncated, 21, "end of file"),
        (
            "non_numeric",
            with_line(11, "abc   sound speed"),
            11,
            "\"abc\"",
        ),
        (
            "too_few",
            with_line(16, "0.3   tank length only"),
            16,
            "2 reals",
        ),
        ("unknown_option", with_line(2, "4    kernel"), 2, "Wendland"),
    ]
}

#[test]
fn gen_on_a_bad_deck_writes_nothing() {
    for (name, text, line, word) in bad_decks() {
        let d = scratch(&format!("bad_gen_{name}"));
        std::fs::write(d.join("bad.txt"), &text).unwrap();
        // from a file, into a folder that does not exist yet
        let o = sphysics(&d, ["gen", "bad.txt", "--dir", "out"]);
        assert_fails(&o, 1, &[&format!("bad.txt:{line}:"), word]);
        assert!(!d.join("out").exists(), "{name}: gen created its folder");
        // into the current folder
        let o = sphysics(&d, ["gen", "bad.txt"]);
        assert_fails(&o, 1, &[&format!("bad.txt:{line}:")]);
        assert_eq!(names(&d), ["bad.txt"], "{name}: gen wrote files");
        // from stdin
        let o = sphysics_input(&d, &["gen", "--dir", "."], &text);
        assert_fails(&o, 1, &[&format!("<stdin>:{line}:"), word]);
        assert_eq!(names(&d), ["bad.txt"], "{name}: gen < deck wrote files");
        assert!(o.stdout.is_empty(), "{name}: a log for a bad deck");
    }
}

#[test]
fn case_on_a_bad_deck_writes_nothing() {
    for (name, text, line, _) in bad_decks() {
        let d = scratch(&format!("bad_case_{name}"));
        std::fs::write(d.join("bad.txt"), &text).unwrap();
        let o = sphysics(&d, ["case", "bad.txt"]);
        assert_fails(&o, 1, &[&format!("bad.txt:{line}:")]);
        let o = sphysics(&d, ["case", "bad.txt", "--dir", "run"]);
        assert_fails(&o, 1, &[&format!("bad.txt:{line}:")]);
        assert_eq!(names(&d), ["bad.txt"], "{name}: case wrote files");
    }
}

// ---- success paths ------------------------------------------------------------------------

#[test]
fn gen_reads_stdin_and_creates_its_folder() {
    let d = scratch("gen_stdin");
    let o = sphysics_input(&d, &["gen", "--dir", "a/b"], &tiny_deck());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stderr.is_empty(), "stderr: {}", stderr(&o));
    assert!(!o.stdout.is_empty(), "no generator log on stdout");
    assert_generated(&d.join("a/b"));
    assert_eq!(names(&d), ["a"]);
}

#[test]
fn gen_with_a_deck_writes_into_the_current_folder() {
    let d = scratch("gen_cwd");
    std::fs::write(d.join("tiny.txt"), tiny_deck()).unwrap();
    let o = sphysics(&d, ["gen", "tiny.txt"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_generated(&d);
    // the same bytes as through stdin
    let o2 = sphysics_input(&d, &["gen", "--dir", "again"], &tiny_deck());
    assert!(o2.status.success(), "{}", stderr(&o2));
    for f in gen_files() {
        assert_eq!(
            std::fs::read(d.join(f)).unwrap(),
            std::fs::read(d.join("again").join(f)).unwrap(),
            "{f} differs between gen DECK and gen < DECK"
        );
    }
}

/// `case` in the deck's folder, and with --dir leaving the deck's folder alone.
#[test]
fn case_generates_and_runs_in_the_decks_folder() {
    let d = scratch("case");
    std::fs::create_dir(d.join("decks")).unwrap();
    std::fs::write(d.join("decks/tiny.txt"), tiny_deck()).unwrap();

    // --dir: the deck's folder stays as it was
    let o = sphysics(&d, ["case", "decks/tiny.txt", "--dir", "run"]);
    assert_eq!(
        names(&d.join("decks")),
        ["tiny.txt"],
        "case --dir wrote next to the deck"
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let run = d.join("run");
    assert_generated(&run);
    assert!(run.join("tiny.out").is_file(), "no generator log tiny.out");
    assert!(run.join("tiny.txt").is_file(), "the deck was not copied");
    assert!(run.join("PART_0001").is_file(), "no PART_0001");
    assert!(run.join("EPART").is_file() && run.join("DT").is_file());

    // in the deck's folder, as the batch file did
    let o = sphysics(&d.join("decks"), ["case", "tiny.txt"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let decks = d.join("decks");
    assert_generated(&decks);
    assert!(decks.join("tiny.out").is_file());
    for f in ["INDAT", "IPART", "PART_0001", "EPART", "DT", "ENERGY"] {
        assert_eq!(
            std::fs::read(decks.join(f)).unwrap(),
            std::fs::read(run.join(f)).unwrap(),
            "{f}: case and case --dir differ"
        );
    }

    // run again on the generated folder
    let o = sphysics(&d, ["run", "run"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

// ---- data files named by the deck (golden Case7: a type-3 paddle) -------------------------

const PADDLE_FILE: &str = "FocusWavePaddle.dat";

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn gen_finds_the_paddle_file_next_to_the_deck() {
    let g = golden();
    let src = g.join("Case7/short");
    let d = scratch("paddle_found");
    std::fs::create_dir(d.join("decks")).unwrap();
    for f in ["Case7.txt", PADDLE_FILE] {
        std::fs::copy(src.join(f), d.join("decks").join(f)).unwrap();
    }
    // run from elsewhere: the motion file is looked up in the deck's folder
    let o = sphysics(&d, ["gen", "decks/Case7.txt", "--dir", "out"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_generated(&d.join("out"));
    for f in ["INDAT", "IPART", "wavemaker", "NORMALS.init"] {
        assert_eq!(
            std::fs::read(d.join("out").join(f)).unwrap(),
            std::fs::read(src.join(f)).unwrap(),
            "Case7 {f} differs from the Fortran's"
        );
    }
    assert_eq!(names(&d.join("decks")), ["Case7.txt", PADDLE_FILE]);
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn gen_without_the_paddle_file_writes_nothing() {
    let g = golden();
    let d = scratch("paddle_missing");
    std::fs::copy(g.join("Case7/short/Case7.txt"), d.join("Case7.txt")).unwrap();
    for args in [
        &["gen", "Case7.txt", "--dir", "out"][..],
        &["case", "Case7.txt", "--dir", "out"][..],
        &["case", "Case7.txt"][..],
    ] {
        let o = sphysics(&d, args);
        assert_fails(&o, 1, &[PADDLE_FILE]);
        assert_eq!(names(&d), ["Case7.txt"], "{args:?} wrote files");
    }
}

/// A paddle motion file that is there but not text is refused at its own path, naming the line
/// and the byte found (not as a missing file), and nothing is written.
#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn gen_names_a_paddle_file_that_is_not_text() {
    let g = golden();
    let d = scratch("paddle_binary");
    std::fs::copy(g.join("Case7/short/Case7.txt"), d.join("Case7.txt")).unwrap();
    std::fs::write(d.join(PADDLE_FILE), b"0.0 0.0 0.0\n\x8f\xff\x00\n").unwrap();
    let o = sphysics(&d, ["gen", "Case7.txt", "--dir", "out"]);
    assert_fails(
        &o,
        1,
        &[
            PADDLE_FILE,
            "line 2: expected text (UTF-8), found byte 0x8f",
        ],
    );
    assert!(!d.join("out").exists(), "gen wrote files");
}

/// Every file of the project a help text names (`inputs/...`, `docs/...`) exists, so that an
/// example can be run as printed.
#[test]
fn help_texts_name_only_files_that_exist() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut named = 0;
    for cmd in [
        "", "gen", "run", "case", "study", "surface", "front", "compare", "vtu", "plot",
    ] {
        let args: Vec<&str> = [cmd, "--help"]
            .into_iter()
            .filter(|a| !a.is_empty())
            .collect();
        let h = help(&args);
        for word in h.split(|c: char| c.is_whitespace() || "`'\"(),;".contains(c)) {
            for dir in ["inputs/", "docs/"] {
                if let Some(at) = word.find(dir) {
                    let path = word[at..].trim_end_matches(['.', ':']);
                    assert!(
                        root.join(path).exists(),
                        "`sphysics {cmd} --help` names {path}, which does not exist"
                    );
                    named += 1;
                }
            }
        }
    }
    assert!(named >= 2, "the help texts name {named} project files");
}

// ---- the fast engine on a double-precision deck -------------------------------------------

/// A double-precision deck (`kind_XZ = 8`) runs with `--engine fast` and says at its start that
/// pair distances are taken in f32; a single-precision one runs without that warning.
#[test]
fn fast_engine_warns_of_f32_distances_on_a_double_deck() {
    let d = scratch("fast-double");
    let warning = "sphysics: warning: double-precision positions (kind_XZ = 8)";
    for (name, answer, warned) in [("single", "1", false), ("double", "2", true)] {
        std::fs::write(
            d.join(format!("{name}.txt")),
            with_line(38, &format!("{answer}   precision of particle positions")),
        )
        .unwrap();
        let dir = format!("run-{name}");
        let deck = format!("{name}.txt");
        let o = sphysics(&d, ["case", &deck, "--dir", &dir, "--engine", "fast"]);
        let e = stderr(&o);
        assert!(o.status.success(), "{name}: {e}");
        assert_eq!(e.contains(warning), warned, "{name}: stderr {e:?}");
        assert!(d.join(&dir).join("EPART").is_file(), "{name}: no EPART");
    }
}

/// `case --engine fast` on a deck with an option the fast engine lacks (a kernel correction) is
/// refused in one line naming the option, before the generator's files are written: the
/// folder's INDAT and IPART from an earlier case stay as they were, and no new file appears.
#[test]
fn case_with_the_fast_engine_refuses_before_generating() {
    let d = scratch("fast-refused-case");
    std::fs::write(d.join("tiny.txt"), tiny_deck()).unwrap();
    let o = sphysics(&d, ["case", "tiny.txt", "--dir", "run"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let run = d.join("run");
    let before = contents(&run);
    std::fs::write(
        d.join("tiny.txt"),
        with_line(5, "1   kernel correction: 1 = kernel correction"),
    )
    .unwrap();
    let o = sphysics(&d, ["case", "tiny.txt", "--dir", "run", "--engine", "fast"]);
    assert_fails(
        &o,
        1,
        &[
            "INDAT line 40",
            "kernel correction",
            "use the default engine",
        ],
    );
    let after = contents(&run);
    assert!(
        before == after,
        "the refused case changed the folder's files"
    );
}
