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
        /// Refuse a deck asking for more particles than N [default: as many as fit in memory]
        #[arg(long, value_name = "N")]
        max_particles: Option<u64>,
    },
    #[command(about = help::RUN_ABOUT, long_about = help::RUN_LONG, after_long_help = help::RUN_AFTER)]
    Run {
        /// Folder holding INDAT, IPART and the other generated files [default: the current folder]
        dir: Option<PathBuf>,
        /// Continue an interrupted run from its checkpoint sphysics.ckpt, bit for bit
        #[arg(long)]
        resume: bool,
        /// Also write the ParaView files (DIR/vtu/*.vtu, PART.pvd) as the run goes
        #[arg(long)]
        vtu: bool,
        /// parity: byte-identical to SPHysics; fast: cell-sorted f32 layout, each pair once on all threads, not byte-identical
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
        /// Also write the ParaView files (DIR/vtu/*.vtu, PART.pvd) as the run goes
        #[arg(long)]
        vtu: bool,
        /// Refuse a deck asking for more particles than N [default: as many as fit in memory]
        #[arg(long, value_name = "N")]
        max_particles: Option<u64>,
        /// parity: byte-identical to SPHysics; fast: cell-sorted f32 layout, each pair once on all threads, not byte-identical
        #[arg(long, value_name = "ENGINE", default_value = "parity", value_parser = ["parity", "fast"])]
        engine: String,
    },
    #[command(about = cli::study::ABOUT, long_about = cli::study::LONG, after_long_help = cli::study::AFTER)]
    Study(cli::study::StudyArgs),
    #[command(about = cli::analysis::SURFACE_ABOUT, long_about = cli::analysis::SURFACE_LONG)]
    Surface(cli::analysis::SurfaceArgs),
    #[command(about = cli::analysis::FRONT_ABOUT, long_about = cli::analysis::FRONT_LONG)]
    Front(cli::analysis::FrontArgs),
    #[command(about = cli::analysis::COMPARE_ABOUT, long_about = cli::analysis::COMPARE_LONG)]
    Compare(cli::analysis::CompareArgs),
    /// ParaView files of a run: DIR/vtu/*.vtu (one per IPART, PART_nnnn, EPART) and PART.pvd
    Vtu(cli::export::VtuArgs),
    /// PNG pictures of a run: a frame coloured by a field, the ENERGY and DT series
    Plot(cli::export::PlotArgs),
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
        Some(Cmd::Gen {
            deck,
            dir,
            max_particles,
        }) => cli::gen(deck.as_deref(), dir.as_deref(), max_particles),
        Some(Cmd::Study(a)) => cli::study::study(&a),
        Some(Cmd::Surface(a)) => cli::analysis::surface(&a),
        Some(Cmd::Front(a)) => cli::analysis::front(&a),
        Some(Cmd::Compare(a)) => cli::analysis::compare(&a),
        Some(Cmd::Run {
            dir,
            resume,
            vtu,
            engine,
        }) => cli::run(dir.as_deref(), resume, vtu, cli::engine(&engine)),
        Some(Cmd::Case {
            deck,
            dir,
            vtu,
            max_particles,
            engine,
        }) => cli::case(
            &deck,
            dir.as_deref(),
            vtu,
            max_particles,
            cli::engine(&engine),
        ),
        Some(Cmd::Vtu(a)) => cli::export::vtu(&a),
        Some(Cmd::Plot(a)) => cli::export::plot(&a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&format!("{e:#}"), 1),
    }
}
