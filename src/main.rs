//! `sphysics`: gen (SPHYSICSgen_2D), run (SPHYSICS_2D), case (both, in the deck's folder).

use clap::{Parser, Subcommand};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "sphysics",
    version,
    about = "SPHysics 2D v2.2, in Rust: same decks in, same files out"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Generate the initial particles from a deck (what SPHYSICSgen_2D did): writes INDAT, IPART,
    /// matlabin, gate, obstacle, wavemaker, Floating_Bodies.txt, Tsunami_Landslide.txt (and
    /// NORMALS.init for repulsive boundaries). Reads the deck from stdin when DECK is omitted.
    Gen {
        /// the deck (CaseN.txt); stdin if omitted
        deck: Option<PathBuf>,
        /// folder to write into (default: the current directory)
        #[arg(long)]
        dir: Option<PathBuf>,
    },
    /// Run the solver on the generator's files in DIR (what SPHYSICS_2D did).
    Run {
        /// folder holding INDAT, IPART and the side files (default: the current directory)
        dir: Option<PathBuf>,
        /// continue bit-identically from the full-precision checkpoint of an interrupted run
        #[arg(long)]
        resume: bool,
    },
    /// Generate and run a deck in the deck's folder (what CaseN_unix_gfortran.bat did).
    Case {
        /// the deck (CaseN.txt)
        deck: PathBuf,
    },
}

fn gen(deck: Option<&Path>, dir: &Path) -> anyhow::Result<()> {
    let (name, text, deck_dir) = match deck {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| anyhow::anyhow!("{}: cannot read the deck: {e}", p.display()))?;
            let dd = p.parent().map(Path::to_path_buf).unwrap_or_default();
            (p.display().to_string(), text, dd)
        }
        None => {
            let mut s = String::new();
            std::io::stdin().read_to_string(&mut s)?;
            ("<stdin>".to_string(), s, PathBuf::from("."))
        }
    };
    let case = legacy_format::deck::parse_deck(&name, &text)?;
    std::fs::create_dir_all(dir)?;
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    sphysics::gen::generate(&case, &deck_dir, dir, &mut lock)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let r = match cli.cmd {
        Cmd::Gen { deck, dir } => gen(deck.as_deref(), dir.as_deref().unwrap_or(Path::new("."))),
        Cmd::Run { dir, resume } => sphysics::solver::run(
            dir.as_deref().unwrap_or(Path::new(".")),
            &sphysics::solver::RunOptions {
                resume,
                ..Default::default()
            },
        ),
        Cmd::Case { deck } => {
            let folder = deck
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .map(Path::to_path_buf)
                .unwrap_or_else(|| PathBuf::from("."));
            gen(Some(&deck), &folder).and_then(|_| {
                sphysics::solver::run(&folder, &sphysics::solver::RunOptions::default())
            })
        }
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysics: {e:#}");
            ExitCode::FAILURE
        }
    }
}
