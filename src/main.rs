//! `sphysics`: gen (SPHYSICSgen_2D), run (SPHYSICS_2D), case (both, in the deck's folder).
//!
//! Exit status: 0 done, 1 failed (one line `sphysics: <reason>` on stderr), 2 bad command line.

mod cli;

use clap::{CommandFactory, Parser, Subcommand};
use cli::help;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "sphysics",
    version,
    about = help::TOP_ABOUT,
    long_about = help::TOP_LONG,
    after_long_help = help::TOP_AFTER,
    after_help = "`sphysics --help` for the old-workflow mapping, `sphysics gen --help` for the deck.",
)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand)]
enum Cmd {
    #[command(about = help::GEN_ABOUT, long_about = help::GEN_LONG, after_long_help = help::GEN_AFTER)]
    Gen {
        /// The deck (CaseN.txt); read from stdin when left out
        deck: Option<PathBuf>,
        /// Folder to write into, created if needed [default: the current folder]
        #[arg(long, value_name = "DIR")]
        dir: Option<PathBuf>,
    },
    #[command(about = help::RUN_ABOUT, long_about = help::RUN_LONG, after_long_help = help::RUN_AFTER)]
    Run {
        /// Folder holding INDAT, IPART and the other generated files [default: the current folder]
        dir: Option<PathBuf>,
        /// Continue an interrupted run from its checkpoint sphysics.ckpt, bit for bit
        #[arg(long)]
        resume: bool,
        /// parity: byte-identical to SPHysics; fast: cell-sorted f32 gather, not byte-identical
        #[arg(long, value_name = "ENGINE", default_value = "parity", value_parser = ["parity", "fast"])]
        engine: String,
    },
    #[command(about = help::CASE_ABOUT, long_about = help::CASE_LONG)]
    Case {
        /// The deck (CaseN.txt)
        deck: PathBuf,
        /// Generate and run in DIR (created if needed) instead of the deck's folder
        #[arg(long, value_name = "DIR")]
        dir: Option<PathBuf>,
        /// parity: byte-identical to SPHysics; fast: cell-sorted f32 gather, not byte-identical
        #[arg(long, value_name = "ENGINE", default_value = "parity", value_parser = ["parity", "fast"])]
        engine: String,
    },
}

fn main() -> ExitCode {
    cli::install_panic_hook();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => return cli::usage_error(e),
    };
    let r = match cli.cmd {
        None => {
            // `sphysics` alone: the short help on stdout, the reason on stderr.
            let _ = Cli::command().print_help();
            println!();
            return cli::fail(
                "no command given: use gen, run or case (see `sphysics --help`)",
                2,
            );
        }
        Some(Cmd::Gen { deck, dir }) => cli::gen(deck.as_deref(), dir.as_deref()),
        Some(Cmd::Run {
            dir,
            resume,
            engine,
        }) => cli::run_on(dir.as_deref(), resume, cli::engine(&engine)),
        Some(Cmd::Case { deck, dir, engine }) => {
            cli::case_on(&deck, dir.as_deref(), cli::engine(&engine))
        }
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&format!("{e:#}"), 1),
    }
}
