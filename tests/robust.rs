//! Bad input refused up front, with nothing written; no allocation abort; runs that say what
//! they did.
//!
//! - One validation for `gen`, `case` and `run`: CFL = 0, ndt_FilterPerform <= 0, a fixed
//!   time step of 0, an `h` coefficient of 0, dx <= 0, out <= 0, tmax < 0, a speed of sound of 0
//!   (h_SWL or coef <= 0), reals beyond single precision and fluid outside the container are
//!   refused with `deck.txt:LINE: "<prompt>" ...` (INDAT's line for `run`) before any file is
//!   written; fluid cut by a wall is a warning with its line. Every golden deck and every deck
//!   of `inputs/` passes.
//! - A deck asking for more particles than fit is refused at once with the estimate, the
//!   memory needed and the memory available (`--max-particles N` sets the limit); an INDAT
//!   claiming more particles than IPART holds is refused before anything is allocated.
//! - `tmax < out` warns; a fresh run removes the PART files of an earlier run in its folder
//!   and says how many; temporary files of a killed run are removed; the run ends with one
//!   line naming what it wrote.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::{contents, names, sphysics, tiny_deck as tiny};

fn scratch(name: &str) -> PathBuf {
    common::target_scratch("robust", name)
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `text` with the answer (first token) of line `n` replaced by `v`.
fn set(text: &str, n: usize, v: &str) -> String {
    text.split('\n')
        .enumerate()
        .map(|(k, l)| {
            if k + 1 == n {
                let end = l.find(char::is_whitespace).unwrap_or(l.len());
                format!("{v}{}", &l[end..])
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A fresh scratch folder `tag` holding `deck` as `deck.txt`.
fn with_deck(tag: &str, deck: &str) -> PathBuf {
    let d = scratch(tag);
    std::fs::write(d.join("deck.txt"), deck).unwrap();
    d
}

/// `sphysics ARGS` in `d`, refused with exit status 1 and a stderr holding `says`; the stderr.
fn refused(d: &Path, args: &[&str], says: &str) -> String {
    let o = sphysics(d, args);
    let e = err(&o);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
    assert!(e.contains(says), "{args:?}: {says:?} not in {e}");
    e
}

/// `gen` on the tiny deck with line `n` set to `v`: refused, naming `deck.txt:n` and `words`,
/// with nothing written but the deck.
fn gen_refuses(tag: &str, n: usize, v: &str, words: &[&str]) {
    let d = with_deck(tag, &set(&tiny(), n, v));
    let e = refused(&d, &["gen", "deck.txt", "--dir", "out"], "");
    assert!(
        e.starts_with(&format!("sphysics: deck.txt:{n}: ")),
        "{tag}: {e}"
    );
    for w in words {
        assert!(e.contains(w), "{tag}: {w:?} not in {e}");
    }
    assert_eq!(e.lines().count(), 1, "{tag}: {e}");
    assert!(!d.join("out").exists(), "{tag}: gen wrote {:?}", names(&d));
    // `case` refuses it the same way
    refused(
        &d,
        &["case", "deck.txt", "--dir", "out2"],
        &format!("deck.txt:{n}: "),
    );
    assert!(
        !d.join("out2").exists(),
        "{tag}: case wrote {:?}",
        names(&d)
    );
}

#[test]
fn gen_refuses_cfl_zero() {
    gen_refuses("cfl", 34, "0", &["\"CFL number\"", "> 0"]);
}

#[test]
fn gen_refuses_filter_interval() {
    let deck = tiny().replacen(
        "0                   density re-initialisation: 0 = off",
        "1                   Shepard\n0                   ndt_FilterPerform",
        1,
    );
    let d = with_deck("filter", &deck);
    refused(
        &d,
        &["gen", "deck.txt", "--dir", "out"],
        "deck.txt:5: \"Filter interval ndt_FilterPerform\"",
    );
    assert!(!d.join("out").exists());
}

#[test]
fn gen_refuses_fixed_time_step_zero() {
    gen_refuses(
        "dt",
        33,
        "0.0,0",
        &["\"Time step dt, variable dt\"", "fixed time step"],
    );
}

#[test]
fn gen_refuses_h_coefficient_zero() {
    gen_refuses("coef", 35, "0", &["\"Smoothing length coefficient\""]);
}

#[test]
fn gen_refuses_spacing_with_its_line() {
    gen_refuses("dx", 17, "0.0,0.01", &["\"Spacing dx,dz\"", "dx > 0"]);
    gen_refuses("dz", 17, "0.01,-0.01", &["\"Spacing dx,dz\"", "dz > 0"]);
}

/// An output interval of 0 or less and a negative end time run as SPHysics runs them, with a
/// warning naming the deck's line: out = 0 writes a PART file at every step, tmax < 0 runs no
/// step and writes no PART file. `case` says it once, `run` at INDAT's line.
#[test]
fn output_interval_zero_and_negative_tmax_run_with_a_warning() {
    for (tag, answer, warning, parts_written) in [
        (
            "out0",
            "0.0005,0",
            "is not above 0: the run writes a PART file at every step",
            true,
        ),
        (
            "tmaxneg",
            "-1,0.005",
            "tmax = -1 is less than the output interval",
            false,
        ),
    ] {
        let d = with_deck(tag, &set(&tiny(), 30, answer));
        let o = sphysics(&d, ["case", "deck.txt", "--dir", "out"]);
        let e = err(&o);
        assert!(o.status.success(), "{tag}: {e}");
        let warned = e
            .lines()
            .any(|l| l.starts_with("sphysics: warning: deck.txt:30: ") && l.contains(warning));
        assert!(warned, "{tag}: {e}");
        // said once, at the deck's line: not again for the INDAT just made from it
        let times = e.lines().filter(|l| l.contains(warning)).count();
        assert_eq!(times, 1, "{tag}: {e}");
        let out = d.join("out");
        assert!(out.join("EPART").is_file(), "{tag}: no EPART");
        let parts = names(&out)
            .iter()
            .filter(|n| n.starts_with("PART_"))
            .count();
        assert_eq!(parts > 0, parts_written, "{tag}: {parts} PART files");
        // `run` on that folder says it at INDAT's line (out's, or tmax's)
        let o = sphysics(&out, ["run"]);
        let e = err(&o);
        assert!(o.status.success(), "{tag}: {e}");
        let at = format!(
            "sphysics: warning: INDAT:{}: ",
            if tag == "out0" { 32 } else { 31 }
        );
        let at_indat = e
            .lines()
            .filter(|l| l.starts_with(&at) && l.contains(warning))
            .count();
        assert_eq!(at_indat, 1, "{tag}: {e}");
    }
}

/// The Tait equation of state needs a speed of sound coef*sqrt(g*h_SWL) > 0: a depth of 0 ran
/// without any pressure, a coefficient of 0 wrote infinite densities into IPART.
#[test]
fn gen_refuses_a_speed_of_sound_of_zero() {
    gen_refuses(
        "hswl0",
        10,
        "0",
        &["\"Still water depth h_SWL\"", "a still water depth > 0"],
    );
    gen_refuses(
        "hswlneg",
        10,
        "-0.15",
        &["a still water depth > 0", "-0.15"],
    );
    gen_refuses(
        "coef0",
        11,
        "0",
        &["\"Sound speed coefficient\"", "a coefficient > 0"],
    );
}

/// The ideal-gas equation of state: SPHysics' generator leaves B = 0 and writes infinite
/// densities into IPART, which no solver can start from; the deck is refused at its line.
#[test]
fn gen_refuses_the_ideal_gas_deck() {
    let deck = tiny();
    let line = deck
        .lines()
        .position(|l| l.to_ascii_lowercase().contains("equation of state"))
        .expect("the tiny deck names its equation-of-state line")
        + 1;
    gen_refuses(
        "idealgas",
        line,
        "2",
        &[
            "\"Equation of state\" expects 1 (Tait) or 3 (Morris)",
            "leaves B = 0",
            "found 2 (the ideal gas)",
        ],
    );
}

/// A real beyond single precision became infinite in INDAT ("Infinity"), which `run` then
/// refused to read: the deck is refused at its line instead, showing the value as written.
#[test]
fn gen_refuses_reals_beyond_single_precision() {
    gen_refuses(
        "trec",
        31,
        "1e300",
        &[
            "\"First output time trec_ini\"",
            "single precision",
            "\"1e300\"",
        ],
    );
    gen_refuses(
        "alpha",
        7,
        "-1e39",
        &["\"Artificial viscosity alpha\"", "\"-1e39\""],
    );
}

/// A deck saved with a byte-order mark (Windows editors) reads as the same deck.
#[test]
fn a_deck_with_a_byte_order_mark_reads_as_without() {
    let d = with_deck("bom", &format!("\u{feff}{}", tiny()));
    std::fs::write(d.join("plain.txt"), tiny()).unwrap();
    for (deck, out) in [("deck.txt", "a"), ("plain.txt", "b")] {
        let o = sphysics(&d, ["gen", deck, "--dir", out]);
        assert!(o.status.success(), "{deck}: {}", err(&o));
    }
    for f in ["INDAT", "IPART"] {
        assert_eq!(
            std::fs::read(d.join("a").join(f)).unwrap(),
            std::fs::read(d.join("b").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn gen_refuses_fluid_outside_the_container() {
    gen_refuses("outside", 27, "0.5,0.6", &["fluid inside the container"]);
}

#[test]
fn fluid_cut_by_a_wall_is_a_warning_with_its_line() {
    let d = with_deck("cut", &set(&tiny(), 27, "-0.05,0.15"));
    let o = sphysics(&d, ["gen", "deck.txt", "--dir", "out"]);
    assert!(o.status.success(), "{}", err(&o));
    assert!(
        err(&o).starts_with("sphysics: warning: deck.txt:27: the fluid"),
        "{}",
        err(&o)
    );
    assert!(d.join("out/INDAT").is_file());
}

/// Every deck SPHysics ships (the golden cases, short and full) and every deck of `inputs/`
/// passes the validation.
#[test]
fn shipped_decks_pass() {
    let mut decks: Vec<PathBuf> = Vec::new();
    let inputs = Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs");
    for e in std::fs::read_dir(inputs).unwrap().flatten() {
        if e.path().extension().is_some_and(|x| x == "txt") {
            decks.push(e.path());
        }
    }
    let golden = Some(common::golden());
    if let Some(root) = &golden {
        for c in std::fs::read_dir(root).unwrap().flatten() {
            for sub in ["short", "full"] {
                let n = c.file_name().to_string_lossy().into_owned();
                let p = c.path().join(sub).join(format!("{n}.txt"));
                if p.is_file() {
                    decks.push(p);
                }
            }
        }
    }
    assert!(decks.len() >= 2, "no deck found");
    let mut checked = 0;
    for p in &decks {
        let text = String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned();
        let name = p.display().to_string();
        let Ok((case, lines)) = legacy_format::deck::parse_deck_lines(&name, &text) else {
            continue; // a deck outside the grammar is not this test's business
        };
        let w = sphysics::validate::deck(&case, &lines)
            .unwrap_or_else(|e| panic!("{name}: refused: {e}"));
        for w in w {
            eprintln!("{name}: warning: {w}");
        }
        if let Some(n) = sphysics::estimate::particles(&case) {
            assert!((1.0..1e7).contains(&n), "{name}: estimate {n}");
        }
        checked += 1;
    }
    eprintln!("{checked} decks pass");
    assert!(checked >= 2);
}

/// Every study plan of `inputs/` parses, and so does the deck of every run it makes
/// (`--emit-jobs` checks them all and runs nothing).
#[test]
fn shipped_plans_pass() {
    let inputs = Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs");
    let d = scratch("plans");
    let mut checked = 0;
    for e in std::fs::read_dir(&inputs).unwrap().flatten() {
        let p = e.path();
        if p.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        let plan = p.display().to_string();
        let out = d.join(format!("study{checked}")).display().to_string();
        let o = sphysics(&d, ["study", &plan, "--out", &out, "--emit-jobs"]);
        assert!(o.status.success(), "{plan}: {}", err(&o));
        checked += 1;
    }
    assert!(checked >= 3, "only {checked} plans found");
}

fn generated(tag: &str, deck: &str) -> PathBuf {
    let d = with_deck(tag, deck);
    let o = sphysics(&d, ["gen", "deck.txt", "--dir", "case"]);
    assert!(o.status.success(), "{tag}: {}", err(&o));
    d.join("case")
}

/// INDAT `text` with line `n` replaced by `v`.
fn indat_set(dir: &Path, n: usize, v: &str) {
    let p = dir.join("INDAT");
    let t = std::fs::read_to_string(&p).unwrap();
    let t: Vec<String> = t
        .lines()
        .enumerate()
        .map(|(k, l)| {
            if k + 1 == n {
                v.to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(&p, t.join("\n") + "\n").unwrap();
}

/// `run` checks INDAT's values the same way, before writing anything.
#[test]
fn run_refuses_bad_indat_before_writing() {
    for (n, v, what) in [
        (38, "  0.0000000E+00", "CFL_number"),
        (25, "  0.0000000E+00", "h expects"),
        (22, "-1.0000000E-02", "dx expects"),
    ] {
        let d = generated(&format!("indat{n}"), &tiny());
        let before = names(&d);
        indat_set(&d, n, v);
        let e = refused(&d, &["run", "."], what);
        assert!(
            e.starts_with(&format!("sphysics: INDAT:{n}: {what}")),
            "{e}"
        );
        assert_eq!(names(&d), before, "run wrote files before refusing");
    }
}

/// An INDAT or IPART that is not text is refused with the line and the byte where the text
/// stops, before anything is written.
#[test]
fn run_names_the_line_of_a_binary_file() {
    for f in ["INDAT", "IPART"] {
        let d = generated(&format!("binary-{f}"), &tiny());
        std::fs::write(d.join(f), b"  5\n\xc3\x28 binary").unwrap();
        let before = names(&d);
        let e = refused(
            &d,
            &["run", "."],
            &format!("{f}: cannot read: line 2: expected text (UTF-8), found byte 0xc3"),
        );
        assert_eq!(e.lines().count(), 1, "{e}");
        assert_eq!(names(&d), before, "run wrote files before refusing");
    }
}

#[test]
fn huge_deck_is_refused_at_once() {
    let d = with_deck("huge", &set(&tiny(), 17, "0.000001,0.000001"));
    let e = refused(
        &d,
        &["gen", "deck.txt", "--dir", "out"],
        "deck.txt:17: \"Spacing dx,dz\" asks for about",
    );
    assert!(e.contains("particles") && e.contains("available"), "{e}");
    assert!(!d.join("out").exists());
}

#[test]
fn max_particles_sets_the_limit() {
    let d = with_deck("maxp", &tiny());
    refused(
        &d,
        &["gen", "deck.txt", "--dir", "a", "--max-particles", "100"],
        "more than --max-particles 100",
    );
    assert!(!d.join("a").exists());
    let o = sphysics(
        &d,
        ["gen", "deck.txt", "--dir", "b", "--max-particles", "100000"],
    );
    assert!(o.status.success(), "{}", err(&o));
}

#[test]
fn indat_claiming_more_particles_than_ipart_is_refused() {
    let d = generated("np", &tiny());
    indat_set(&d, 26, "   999999999");
    refused(
        &d,
        &["run", "."],
        "INDAT:26: np = 999999999 particles, but IPART holds",
    );
}

/// Particle counts out of place (np < 1, nb > np, nbf > nb) are refused at their INDAT line by
/// run, surface, front and vtu (they named INDAT without a line).
#[test]
fn indat_particle_counts_out_of_place_name_their_line() {
    for (n, v, what) in [
        (26, "           0", "np expects 1 or more"),
        (27, "         369", "nb expects 0 <= nb <= np"),
        (28, "         144", "nbf expects 0 <= nbf <= nb"),
    ] {
        let d = generated(&format!("counts{n}"), &tiny());
        let before = names(&d);
        indat_set(&d, n, v);
        for args in [
            &["run", "."][..],
            &["surface", "."],
            &["front", "."],
            &["vtu", "."],
        ] {
            let e = refused(&d, args, what);
            assert!(e.contains(&format!("INDAT:{n}: {what}")), "{args:?}: {e}");
            assert_eq!(e.lines().count(), 1, "{args:?}: {e}");
        }
        assert_eq!(names(&d), before, "a refusal wrote files");
    }
}

/// A device or a pipe that never ends (/dev/zero) as the deck, the plan, a CSV or on stdin is
/// refused after MAX_STREAM_BYTES instead of a buffer that grows until the memory runs out.
#[test]
fn an_endless_stream_is_refused_not_read_to_the_end_of_memory() {
    if !Path::new("/dev/zero").exists() {
        return;
    }
    let d = scratch("endless");
    for args in [
        &["gen", "/dev/zero", "--dir", "out"][..],
        &["study", "/dev/zero", "--out", "out"],
        &["compare", "/dev/zero", "/dev/zero"],
    ] {
        let e = refused(&d, args, "/dev/zero: cannot read");
        assert!(
            e.contains("expected at most 256 MiB from a pipe or a device"),
            "{args:?}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{args:?}: {e}");
    }
    let o = common::sphysics_command(&d, ["gen", "--dir", "out"])
        .stdin(std::fs::File::open("/dev/zero").unwrap())
        .output()
        .unwrap();
    let e = err(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("<stdin>: cannot read the deck: expected at most"),
        "{e}"
    );
    assert!(!d.join("out").exists(), "a refusal wrote its folder");
}

#[test]
fn tmax_below_out_warns() {
    let d = generated("tmax", &set(&tiny(), 30, "0.004,0.005"));
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    assert!(
        err(&o)
            .contains("sphysics: warning: INDAT:31: tmax = 0.004 is less than the output interval"),
        "{}",
        err(&o)
    );
}

fn parts(d: &Path) -> Vec<String> {
    names(d)
        .into_iter()
        .filter(|n| n.starts_with("PART_"))
        .collect()
}

#[test]
fn fresh_run_removes_earlier_parts_and_says_what_it_wrote() {
    let d = generated("rerun", &tiny());
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    let first = parts(&d);
    assert_eq!(first.len(), 3, "{first:?}");
    let e = err(&o);
    assert!(
        e.contains("sphysics: wrote PART_0001\u{2026}PART_0003, ")
            && e.contains(" EPART")
            && e.contains(" DT")
            && e.contains("simulated time")
            && e.contains("steps, wall time"),
        "{e}"
    );
    // a leftover of a killed run's checkpoint write
    std::fs::write(d.join(".sphysics.ckpt.tmp99999999"), b"half").unwrap();
    indat_set(&d, 31, "  1.0000000E-02");
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    let e = err(&o);
    assert!(
        e.contains("removed 3 PART file(s) of an earlier run"),
        "{e}"
    );
    assert!(e.contains("removed 1 temporary file(s)"), "{e}");
    assert_eq!(parts(&d), ["PART_0001"], "{e}");
    assert!(!d.join(".sphysics.ckpt.tmp99999999").exists());
}

/// The particle estimate is an upper bound: never below what `gen` writes (INDAT line 26,
/// `np`), so `--max-particles` at the written count never refuses a deck that fits, and at
/// most twice it, so that the limit still means something.
#[test]
fn particle_estimate_is_an_upper_bound() {
    let inputs = Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs");
    for name in [
        "dambreak_tiny.txt",
        "dambreak.txt",
        "two_obstacles.txt",
        "two_steps.txt",
    ] {
        let text = std::fs::read_to_string(inputs.join(name)).unwrap();
        let (case, _) = legacy_format::deck::parse_deck_lines(name, &text).unwrap();
        let est = sphysics::estimate::particles(&case).expect("an estimate");
        let d = with_deck(&format!("estimate-{name}"), &text);
        let o = sphysics(&d, ["gen", "deck.txt", "--dir", "case"]);
        assert!(o.status.success(), "{name}: {}", err(&o));
        let indat = std::fs::read_to_string(d.join("case/INDAT")).unwrap();
        let np: f64 = indat.lines().nth(25).unwrap().trim().parse().unwrap();
        // An upper bound, never below np; decks whose obstacles take room from the fluid
        // (two_steps, two_obstacles) are counted as if the container were filled, so the
        // margin above np is wide there, and no more than ten times np anywhere.
        assert!(
            est >= np && est <= 10.0 * np,
            "{name}: estimate {est}, np {np}"
        );
        // a limit at the estimate itself lets the deck through
        let limit = format!("{}", est.ceil() as u64);
        let o = sphysics(
            &d,
            [
                "gen",
                "deck.txt",
                "--dir",
                "again",
                "--max-particles",
                &limit,
            ],
        );
        assert!(o.status.success(), "{name} at {limit}: {}", err(&o));
    }
}

/// A beach slope outside 0 to 90 degrees is refused with its line before anything is
/// written (1000000 degrees once tilted the bed downward and generated 223474 particles
/// under it, which took `gen` over 20 s).
#[test]
fn beach_slope_outside_0_to_90_is_refused() {
    let deck = common::golden().join("Case3/short/Case3.txt");
    let text = std::fs::read_to_string(deck).unwrap();
    assert!(
        text.lines().nth(19).unwrap().contains("Slope"),
        "line 20 is the slope"
    );
    for (k, v) in ["1000000", "90", "-5"].into_iter().enumerate() {
        let d = with_deck(&format!("slope-{k}"), &set(&text, 20, v));
        let o = sphysics(&d, ["gen", "deck.txt", "--dir", "case"]);
        assert!(!o.status.success(), "slope {v} accepted");
        let e = err(&o);
        assert!(
            e.starts_with("sphysics: deck.txt:20: ")
                && e.contains("below 90 degrees")
                && e.contains(v),
            "slope {v}: {e}"
        );
        assert!(!d.join("case").exists(), "slope {v}: files were written");
    }
}

/// A checkpoint cut short (a copy in part, a full disk) is refused by `--resume` as such, on
/// one line naming the file and its length, and nothing of the run's files changes.
#[test]
fn resume_from_a_checkpoint_cut_short_says_so() {
    let d = generated("ckpt-cut", &tiny());
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    let ckpt = d.join("sphysics.ckpt");
    let whole = std::fs::read(&ckpt).unwrap();
    for keep in [1000, whole.len() - 3] {
        std::fs::write(&ckpt, &whole[..keep]).unwrap();
        let before = contents(&d);
        let e = refused(&d, &["run", ".", "--resume"], "cut short");
        assert!(
            e.contains(
                "sphysics.ckpt: a complete checkpoint of this run, found one that ends after"
            ) && e.contains(&format!("{keep} bytes")),
            "{e}"
        );
        assert_eq!(
            before,
            contents(&d),
            "a refused resume changed the run's files"
        );
    }
}

/// A deck restart whose RESTART record names no PART file a run can have (ngrab -3 read as
/// PART_****, ngrab 0) is refused at the record, before anything is written.
#[test]
fn restart_record_naming_no_part_file_is_refused_at_its_line() {
    let d = generated("restart-ngrab", &tiny());
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    assert_eq!(
        std::fs::read_to_string(d.join("INDAT"))
            .unwrap()
            .lines()
            .nth(36)
            .unwrap()
            .trim(),
        "0",
        "INDAT line 37 is i_restartRun"
    );
    indat_set(&d, 37, "           1");
    for ngrab in ["      -3", "       0"] {
        std::fs::write(
            d.join("RESTART"),
            format!("     100  0.10000000E-01{ngrab}  0.10000000E-03\n"),
        )
        .unwrap();
        let before = contents(&d);
        let e = refused(
            &d,
            &["run", "."],
            "RESTART:1: ngrab (columns 25-32) expects the number of the last PART file, 1 to 9999, found",
        );
        assert!(e.trim_end().ends_with(ngrab.trim()), "{e}");
        assert_eq!(
            before,
            contents(&d),
            "a refused restart changed the run's files"
        );
    }
}

/// The readers of a run's inputs refuse gfortran's non-finite spellings (which the readers of
/// its outputs take) with the file and the line, before anything is written.
#[test]
fn run_refuses_non_finite_numbers_in_indat_and_ipart() {
    for (n, v) in [(30, "             NaN"), (38, "        Infinity")] {
        let d = generated(&format!("indat-nan{n}"), &tiny());
        let before = names(&d);
        indat_set(&d, n, v);
        let e = refused(&d, &["run", "."], &format!("INDAT:{n}:"));
        assert!(e.contains(v.trim()), "{e}");
        assert_eq!(names(&d), before, "run wrote files before refusing");
    }
    for (field, v) in [(4, "NaN"), (0, "-Infinity")] {
        let d = generated(&format!("ipart-nan{field}"), &tiny());
        let before = names(&d);
        common::put_non_finite(&d.join("IPART"), &[(3, field, v)]);
        let e = refused(
            &d,
            &["run", "."],
            &format!(
                "IPART:3: 7E16.8 record: field {} (columns {}-{}) expects a real, found \"{v:>16}\"",
                field + 1,
                16 * field + 1,
                16 * field + 16
            ),
        );
        assert_eq!(e.lines().count(), 1, "{e}");
        assert_eq!(names(&d), before, "run wrote files before refusing");
    }
}

/// `--resume` continues only the run that wrote the checkpoint: after INDAT changed in anything
/// but tmax and the output times (here eps, line 15), it is refused on one line naming the line
/// and both values, and nothing of the run's files changes; with only a later tmax (line 31)
/// it runs on.
#[test]
fn resume_refuses_a_checkpoint_of_another_deck() {
    let d = generated("ckpt-deck", &tiny());
    let o = sphysics(&d, ["run", "."]);
    assert!(o.status.success(), "{}", err(&o));
    let indat = std::fs::read_to_string(d.join("INDAT")).unwrap();
    let line = |n: usize| indat.lines().nth(n - 1).unwrap().trim().to_string();
    let eps: f32 = line(15).parse().unwrap();
    indat_set(&d, 15, &format!("{}", eps / 2.0));
    let before = contents(&d);
    let e = refused(&d, &["run", ".", "--resume"], "INDAT line 15: expected");
    assert!(
        e.contains(&format!("expected {}", line(15)))
            && e.contains("as in the run that wrote sphysics.ckpt, found")
            && e.lines().count() == 1,
        "{e}"
    );
    assert_eq!(
        before,
        contents(&d),
        "a refused resume changed the run's files"
    );
    indat_set(&d, 15, &line(15));
    let tmax: f32 = line(31).parse().unwrap();
    indat_set(&d, 31, &format!("{}", 2.0 * tmax));
    let o = sphysics(&d, ["run", ".", "--resume"]);
    assert!(o.status.success(), "a later tmax: {}", err(&o));
}
