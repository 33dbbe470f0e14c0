//! A mutation fuzzer of every reader of a legacy file: the deck grammar (and the validation and
//! particle estimate behind it), INDAT (and its validation), IPART/PART, RESTART and the side
//! files (matlabin, gate, obstacle, wavemaker, Tsunami_Landslide.txt, Floating_Bodies.txt,
//! NORMALS.init).
//!
//! Each case takes a real file (the golden cases' files, or the project's decks in `inputs/`),
//! applies one to four random edits (a value replaced by an extreme or malformed one, a line
//! deleted, doubled or swapped, the text cut short, stray characters inserted) and reads it.
//! A reader must either accept the text or refuse it with a one-line error; a panic fails the
//! test and prints the seed and the text. Decks the validation accepts and whose estimate is
//! small are also generated in memory.
//!
//! `SPHYSICS_FUZZ_CASES=N` sets the cases per reader (default 400, a few seconds in all);
//! `SPHYSICS_FUZZ_SEED=S` another start. A long campaign:
//! `SPHYSICS_FUZZ_CASES=100000 cargo test --release --test fuzz_readers`.

use legacy_format::sidefiles::{
    FloatingBodiesFile, GateFile, Matlabin, ObstacleFile, RestartRecord, TsunamiFile, WavemakerFile,
};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

mod common;

/// xorshift64*: small, fast, reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

const NASTY: &[&str] = &[
    "0",
    "-1",
    "1",
    "2",
    "3",
    "4",
    "5",
    "1e38",
    "3.5e38",
    "1e39",
    "-1e39",
    "1e308",
    "1d400",
    "NaN",
    "Inf",
    "-Infinity",
    "2147483647",
    "-2147483648",
    "2147483648",
    "99999999999",
    "0.0",
    "-0",
    "1.0e-30",
    "1e-45",
    "",
    "x",
    "1,2",
    "'",
    "\"",
    "/",
    "3*",
    "*",
    "2*1",
    "0*",
    ".",
    "-",
    "+",
    "1.e",
    "e5",
    "1+5",
    "0x10",
    "1_000",
    "٣",
    "\t",
    ",,",
    "1.5",
    "-0.5",
    "1000000",
    "40",
    "41",
    "100",
    "101",
];

/// One random edit of `text`.
fn mutate_once(text: &str, rng: &mut Rng) -> String {
    let mut lines: Vec<String> = text.split('\n').map(str::to_string).collect();
    let n = lines.len();
    match rng.below(8) {
        0..=2 => {
            // replace a value token of a line
            let k = rng.below(n);
            let toks: Vec<(usize, usize)> = token_spans(&lines[k]);
            let v = NASTY[rng.below(NASTY.len())];
            if toks.is_empty() {
                lines[k] = v.to_string();
            } else {
                // mostly the first tokens: those are the answers
                let reach = if rng.below(4) == 0 { 99 } else { 3 };
                let t = toks[rng.below(toks.len().min(reach))];
                lines[k].replace_range(t.0..t.1, v);
            }
        }
        3 => {
            let k = rng.below(n);
            lines.remove(k);
        }
        4 => {
            let k = rng.below(n);
            let l = lines[k].clone();
            lines.insert(k, l);
        }
        5 => {
            let (a, b) = (rng.below(n), rng.below(n));
            lines.swap(a, b);
        }
        6 => {
            let s = lines.join("\n");
            let mut cut = rng.below(s.len() + 1);
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            return s[..cut].to_string();
        }
        _ => {
            let k = rng.below(n);
            let l = &mut lines[k];
            let mut at = rng.below(l.len() + 1);
            while !l.is_char_boundary(at) {
                at -= 1;
            }
            let stray = ["\r", ",", " ", "/", "'", "-", "e", "9", "\u{fffd}", "\0"];
            l.insert_str(at, stray[rng.below(stray.len())]);
        }
    }
    lines.join("\n")
}

/// Byte spans of the blank- or comma-separated tokens of a line.
fn token_spans(l: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in l.char_indices() {
        let sep = c == ' ' || c == '\t' || c == ',';
        match (sep, start) {
            (true, Some(s)) => {
                out.push((s, i));
                start = None;
            }
            (false, None) => start = Some(i),
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, l.len()));
    }
    out
}

fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut t = text.to_string();
    for _ in 0..=rng.below(4) {
        t = mutate_once(&t, rng);
    }
    t
}

fn cases() -> u64 {
    std::env::var("SPHYSICS_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(400)
}

fn seed() -> u64 {
    std::env::var("SPHYSICS_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x5eed_5eed_1234_5678)
}

/// An error must be one line, and say something.
fn one_line(what: &str, e: &dyn std::fmt::Display) -> Result<(), String> {
    let m = e.to_string();
    if m.trim().is_empty() || m.contains('\n') {
        return Err(format!("{what}: the error is not one line: {m:?}"));
    }
    Ok(())
}

/// Runs `cases()` mutations of each of `seeds` through `read`; returns the failures.
fn campaign(
    name: &str,
    seeds: &[String],
    read: &dyn Fn(&str, &mut Rng) -> Result<(), String>,
) -> Vec<String> {
    assert!(!seeds.is_empty(), "{name}: no file to start from");
    let n = cases();
    let mut rng = Rng(seed() ^ name.bytes().fold(0u64, |h, b| h.rotate_left(7) ^ b as u64));
    let mut fails = Vec::new();
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for k in 0..n {
        let base = &seeds[rng.below(seeds.len())];
        let text = mutate(base, &mut rng);
        let mut sub = Rng(rng.next() | 1);
        match catch_unwind(AssertUnwindSafe(|| read(&text, &mut sub))) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => fails.push(format!("{name} case {k}: {e}\n--- text ---\n{text}")),
            Err(p) => {
                let what = p
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| p.downcast_ref::<String>().cloned())
                    .unwrap_or_default();
                fails.push(format!(
                    "{name} case {k}: panic: {what}\n--- text ---\n{text}"
                ));
            }
        }
        if fails.len() >= 5 {
            break;
        }
    }
    std::panic::set_hook(prev);
    eprintln!("{name}: {n} cases, {} failures", fails.len());
    fails
}

fn golden_files(name: &str) -> Vec<PathBuf> {
    let Some(root) = Some(common::golden()) else {
        return Vec::new();
    };
    let mut v: Vec<PathBuf> = std::fs::read_dir(&root)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.path().join("short").join(name))
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn texts(paths: &[PathBuf], max_lines: usize) -> Vec<String> {
    paths
        .iter()
        .filter_map(|p| std::fs::read(p).ok())
        .map(|b| {
            let t = String::from_utf8_lossy(&b).into_owned();
            t.split('\n').take(max_lines).collect::<Vec<_>>().join("\n")
        })
        .collect()
}

fn decks() -> Vec<String> {
    let mut paths: Vec<PathBuf> = Vec::new();
    if let Some(root) = Some(common::golden()) {
        for e in std::fs::read_dir(&root).into_iter().flatten().flatten() {
            let n = e.file_name().to_string_lossy().into_owned();
            let p = e.path().join("short").join(format!("{n}.txt"));
            if p.is_file() {
                paths.push(p);
            }
        }
    }
    let inputs = Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs");
    for e in std::fs::read_dir(inputs).into_iter().flatten().flatten() {
        if e.path().extension().is_some_and(|x| x == "txt") {
            paths.push(e.path());
        }
    }
    paths.sort();
    texts(&paths, usize::MAX)
}

fn report(fails: Vec<String>) {
    assert!(fails.is_empty(), "{}", fails.join("\n\n"));
}

#[test]
fn fuzz_deck() {
    let seeds = decks();
    report(campaign("deck", &seeds, &|text, rng| {
        let (case, lines) = match legacy_format::deck::parse_deck_lines("deck.txt", text) {
            Ok(x) => x,
            Err(e) => return one_line("deck", &e),
        };
        if let Err(e) = sphysics::validate::deck(&case, &lines) {
            return one_line("deck validation", &e);
        }
        let Some(n) = sphysics::estimate::particles(&case) else {
            return Ok(());
        };
        if let Err(e) = sphysics::estimate::check_fits("deck.txt", n, 320.0, Some(20_000)) {
            return one_line("estimate", &e);
        }
        // generate a few of the small ones
        if rng.below(8) == 0 {
            let mut log = String::new();
            let dir = std::env::temp_dir();
            if let Err(e) = sphysics::gen::generate_in_memory(&case, &dir, &mut log) {
                return one_line("gen", &format!("{e:#}"));
            }
        }
        Ok(())
    }));
}

#[test]
fn fuzz_indat() {
    let seeds = texts(&golden_files("INDAT"), usize::MAX);
    report(campaign(
        "INDAT",
        &seeds,
        &|text, _| match legacy_format::indat::Indat::parse("INDAT", text) {
            Ok(ind) => match sphysics::validate::indat("INDAT", &ind) {
                Ok(_) => Ok(()),
                Err(e) => one_line("INDAT validation", &e),
            },
            Err(e) => one_line("INDAT", &e),
        },
    ));
}

#[test]
fn fuzz_part() {
    let mut paths = golden_files("IPART");
    paths.extend(golden_files("PART_0001"));
    let seeds = texts(&paths, 12);
    report(campaign("IPART/PART", &seeds, &|text, rng| {
        let np = rng.below(16);
        let r = if rng.below(2) == 0 {
            legacy_format::part::parse::<f32>("IPART", text, np).map(|_| ())
        } else {
            legacy_format::part::parse::<f64>("IPART", text, np).map(|_| ())
        };
        match r {
            Ok(()) => Ok(()),
            Err(e) => one_line("IPART", &e),
        }
    }));
}

#[test]
fn fuzz_restart() {
    let seeds = texts(&golden_files("RESTART"), usize::MAX);
    report(campaign(
        "RESTART",
        &seeds,
        &|text, _| match RestartRecord::parse("RESTART", text) {
            Ok(_) => Ok(()),
            Err(e) => one_line("RESTART", &e),
        },
    ));
}

#[test]
fn fuzz_side_files() {
    let mut all = Vec::new();
    macro_rules! side {
        ($file:expr, $lines:expr, $parse:expr) => {{
            let seeds = texts(&golden_files($file), $lines);
            all.extend(campaign($file, &seeds, &|text, _| match $parse(text) {
                Ok(_) => Ok(()),
                Err(e) => one_line($file, &e),
            }));
        }};
    }
    side!("matlabin", usize::MAX, |t| Matlabin::parse("matlabin", t));
    side!("gate", usize::MAX, |t| GateFile::parse("gate", t));
    side!("obstacle", usize::MAX, |t| ObstacleFile::parse(
        "obstacle", t
    ));
    side!("wavemaker", usize::MAX, |t| WavemakerFile::parse(
        "wavemaker",
        t
    ));
    side!("Tsunami_Landslide.txt", usize::MAX, |t| TsunamiFile::parse(
        "Tsunami_Landslide.txt",
        t
    ));
    side!("Floating_Bodies.txt", usize::MAX, |t| {
        FloatingBodiesFile::<f64>::parse("Floating_Bodies.txt", t)
    });
    side!("Floating_Bodies.RESTART", usize::MAX, |t| {
        FloatingBodiesFile::<f32>::parse("Floating_Bodies.RESTART", t)
    });
    side!("NORMALS.init", 40, |t| {
        legacy_format::sidefiles::parse_normals("NORMALS.init", t, 12)
    });
    report(all);
}
