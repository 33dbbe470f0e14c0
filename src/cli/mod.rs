//! What the subcommands do, and how failures are reported: one line `sphysics: <reason>` on
//! stderr, exit status 1 (2 for a bad command line).

pub mod analysis;
pub mod export;
pub mod help;
mod prepare;
pub mod study;

use anyhow::{bail, Context};
pub use sphysics::solver::fast::Engine;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Prints `sphysics: <msg>` on one line of stderr and returns `code`.
pub fn fail(msg: &str, code: u8) -> ExitCode {
    eprintln!("sphysics: {}", one_line(msg));
    ExitCode::from(code)
}

/// Joins the lines of a message into one.
fn one_line(msg: &str) -> String {
    msg.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// A command-line error from clap, as one line with the usage; help and version print as usual.
pub fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        _ => {
            let text = e.render().to_string();
            let mut reason = Vec::new();
            let mut usage = None;
            for l in text.lines().map(str::trim) {
                if let Some(u) = l.strip_prefix("Usage:") {
                    usage = Some(u.trim().to_string());
                } else if l.is_empty() || l.starts_with("tip:") || l.starts_with("For more") {
                    if !reason.is_empty() && usage.is_none() {
                        continue;
                    }
                } else if usage.is_none() {
                    reason.push(l.strip_prefix("error:").unwrap_or(l).trim().to_string());
                }
            }
            let mut msg = reason.join(" ");
            if let Some(u) = usage {
                msg.push_str(&format!("; usage: {u} (see --help)"));
            }
            fail(&msg, 2)
        }
    }
}

/// A panic becomes one line too (exit status 101).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "panic".to_string());
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!(
            "sphysics: internal error: {}{at} (please report it with the deck)",
            one_line(&what)
        );
    }));
}

/// A deck read from a file: its name for messages, its text and its folder.
struct Deck {
    name: String,
    text: String,
    dir: PathBuf,
}

/// The folder a path lives in (`.` for a bare file name).
fn folder_of(p: &Path) -> PathBuf {
    p.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn read_deck(p: &Path) -> anyhow::Result<Deck> {
    if p.is_dir() {
        bail!("{}: is a folder, not a deck", p.display());
    }
    let bytes = match legacy_format::read_bytes(p) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            bail!("{}: deck not found", p.display())
        }
        Err(e) => bail!("{}: cannot read the deck: {e}", p.display()),
    };
    Ok(Deck {
        name: p.display().to_string(),
        // comments may hold any bytes (old decks were written on Windows); only numbers matter
        text: String::from_utf8_lossy(&bytes).into_owned(),
        dir: folder_of(p),
    })
}

fn read_stdin_deck() -> anyhow::Result<Deck> {
    let stdin = std::io::stdin();
    if stdin.is_terminal() {
        eprintln!("sphysics: reading the deck from stdin, end it with Ctrl-D (or: sphysics gen CaseN.txt)");
    }
    let bytes =
        legacy_format::read_stream(stdin.lock()).context("<stdin>: cannot read the deck")?;
    Ok(Deck {
        name: "<stdin>".to_string(),
        text: String::from_utf8_lossy(&bytes).into_owned(),
        dir: PathBuf::from("."),
    })
}

/// Creates `dir` (and missing parents); returns the folders it created, deepest first, so that
/// a failed command can take them away again.
fn make_dir(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut created = Vec::new();
    let mut d = Some(dir);
    while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
        created.push(p.to_path_buf());
        d = p.parent();
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    Ok(created)
}

/// Removes the folders `make_dir` created, as long as they are empty.
fn unmake_dir(created: &[PathBuf]) {
    for d in created {
        if std::fs::remove_dir(d).is_err() {
            break;
        }
    }
}

/// The generator log on stdout. A reader that goes away (`sphysics gen DECK | head`) does not
/// stop the generator: the rest of the log is dropped, the files are still written.
struct Log<W: Write>(W);

impl<W: Write> Write for Log<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.0.write(buf) {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(buf.len()),
            r => r,
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match self.0.flush() {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            r => r,
        }
    }
}

/// `sphysics gen [DECK] [--dir DIR]`.
pub fn gen(
    deck: Option<&Path>,
    dir: Option<&Path>,
    max_particles: Option<u64>,
) -> anyhow::Result<()> {
    let deck = match deck {
        Some(p) => read_deck(p)?,
        None => read_stdin_deck()?,
    };
    let case = prepare::checked_deck(
        &deck.name,
        &deck.text,
        sphysics::estimate::GEN_BYTES_PER_PARTICLE,
        max_particles,
    )?;
    let out = dir.unwrap_or(Path::new("."));
    let created = make_dir(out)?;
    let mut log = Log(std::io::stdout().lock());
    let r = sphysics::gen::generate(&case, &deck.dir, out, &mut log);
    if r.is_err() {
        unmake_dir(&created);
    }
    r
}

/// The `--engine` value (clap has checked it).
pub fn engine(name: &str) -> Engine {
    match name {
        "fast" => Engine::Fast,
        _ => Engine::Parity,
    }
}

/// `sphysics run [DIR] [--resume] [--vtu] [--engine E]`.
pub fn run(dir: Option<&Path>, resume: bool, vtu: bool, engine: Engine) -> anyhow::Result<()> {
    run_in(dir, resume, vtu, engine, false)
}

/// [`run`]; `indat_warned`: INDAT was just generated from a deck whose warnings were given at
/// the deck's lines (`case`), so its own are not repeated.
fn run_in(
    dir: Option<&Path>,
    resume: bool,
    vtu: bool,
    engine: Engine,
    indat_warned: bool,
) -> anyhow::Result<()> {
    let dir = dir.unwrap_or(Path::new("."));
    check_run_dir(dir)?;
    let on_output = if vtu {
        Some(export::vtu_hook(dir, resume)?)
    } else {
        None
    };
    let opts = sphysics::solver::RunOptions {
        resume,
        on_output,
        engine,
        indat_warned,
        ..Default::default()
    };
    let before = sphysics::solver::tidy::snapshot(dir);
    let t0 = std::time::Instant::now();
    let r = sphysics::solver::run_with_stats(dir, &opts);
    sphysics::study::status::write_if_asked(&r);
    let stats = r?;
    eprintln!(
        "sphysics: wrote {} in {}: simulated time {} s in {} steps, wall time {:.1} s",
        sphysics::solver::tidy::written_since(dir, &before).join(", "),
        dir.display(),
        stats.time,
        stats.steps,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

fn check_run_dir(dir: &Path) -> anyhow::Result<()> {
    if !dir.exists() {
        bail!("{}: no such folder", dir.display());
    }
    if !dir.is_dir() {
        bail!(
            "{}: not a folder (give the case folder; `sphysics case` takes a deck)",
            dir.display()
        );
    }
    sphysics::export::run_folder::indat_in(dir, "generate the case first", "gen")?;
    Ok(())
}

/// The generator log's name for `case`: the deck's name with `.out`, as the batch file wrote.
fn log_name(deck: &Path) -> String {
    let file = deck
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = deck
        .file_stem()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| "sphysics".to_string());
    let name = format!("{stem}.out");
    if name == file {
        format!("{stem}.gen.out")
    } else {
        name
    }
}

fn same_folder(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// The fast engine's check of options ([`sphysics::solver::fast::check`]) on a case
/// generated in memory: its INDAT, and whether its Floating_Bodies.txt asks for floating bodies.
fn check_fast(g: &sphysics::gen::Generated) -> anyhow::Result<()> {
    let file = |name: &str| {
        g.files
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, b)| String::from_utf8_lossy(b).into_owned())
    };
    let indat = file("INDAT").context("the generator wrote no INDAT")?;
    let ind = legacy_format::indat::Indat::parse("INDAT", &indat)?;
    let bodies = match file("Floating_Bodies.txt") {
        Some(t) => {
            legacy_format::sidefiles::FloatingBodiesFile::<f64>::parse("Floating_Bodies.txt", &t)?
                .first_answer
                == 1
        }
        None => false,
    };
    sphysics::solver::fast::check(&ind, bodies)
}

/// `sphysics case DECK [--dir DIR] [--vtu] [--max-particles N] [--engine E]`: gen, then run, in
/// the deck's folder (or DIR).
pub fn case(
    deck_path: &Path,
    dir: Option<&Path>,
    vtu: bool,
    max_particles: Option<u64>,
    engine: Engine,
) -> anyhow::Result<()> {
    let deck = read_deck(deck_path)?;
    let case = prepare::checked_deck(
        &deck.name,
        &deck.text,
        sphysics::estimate::GEN_BYTES_PER_PARTICLE + sphysics::estimate::RUN_BYTES_PER_PARTICLE,
        max_particles,
    )?;
    let run_dir = dir
        .map(Path::to_path_buf)
        .unwrap_or_else(|| deck.dir.clone());
    let created = make_dir(&run_dir)?;
    let mut log = Vec::new();
    // generated in memory and, for the fast engine, its options checked before a file is
    // written: a refused deck leaves the folder's INDAT and IPART as they were
    let mut text = String::new();
    let written = sphysics::gen::generate_in_memory(&case, &deck.dir, &mut text).and_then(|g| {
        log.extend_from_slice(text.as_bytes());
        if engine == Engine::Fast {
            check_fast(&g)?;
        }
        sphysics::gen::write_generated(&g, &run_dir, &mut log)
    });
    if let Err(e) = written {
        unmake_dir(&created);
        return Err(e);
    }
    let log_path = run_dir.join(log_name(deck_path));
    legacy_format::atomic::write_atomic(&log_path, &log)
        .with_context(|| format!("{}: cannot write the generator log", log_path.display()))?;
    if !same_folder(&run_dir, &deck.dir) {
        let name = deck_path.file_name().unwrap_or_default();
        let mut copies = vec![(deck_path.to_path_buf(), run_dir.join(name))];
        for f in case.data_files() {
            let from = deck.dir.join(&f);
            if from.is_file() {
                copies.push((from, run_dir.join(&f)));
            }
        }
        for (from, to) in copies {
            std::fs::copy(&from, &to).with_context(|| {
                format!("{}: cannot copy it to {}", from.display(), to.display())
            })?;
        }
    }
    {
        let mut out = std::io::stdout().lock();
        let last = String::from_utf8_lossy(&log)
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .map(str::to_string)
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "sphysics gen: {} (log in {})",
            last.trim(),
            log_path.display()
        );
    }
    run_in(Some(&run_dir), false, vtu, engine, true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_names() {
        assert_eq!(log_name(Path::new("a/Case1.txt")), "Case1.out");
        assert_eq!(log_name(Path::new("deck")), "deck.out");
        assert_eq!(log_name(Path::new("x.out")), "x.gen.out");
    }

    #[test]
    fn messages_are_one_line() {
        assert_eq!(one_line("a\n  b\n\nc\r\n"), "a b c");
    }

    #[test]
    fn folders() {
        assert_eq!(folder_of(Path::new("Case1.txt")), PathBuf::from("."));
        assert_eq!(folder_of(Path::new("x/Case1.txt")), PathBuf::from("x"));
    }
}
