//! Accuracy of the project's Martin & Moyce deck (`inputs/martin_moyce.txt`, a water column of
//! width a = 0.1 m and height 2a): generates and runs it, takes the front (largest x of any
//! fluid particle, non-dimensional Z = x/a at T = t·sqrt(2g/a)) and prints its RMS relative
//! error against Martin & Moyce (1952) Table 2 over the table's T = 0.41–3.33, without and after
//! the best time shift (the experiment's clock starts as its gate clears the water, the model's
//! at t = 0), with the cost of the run (wall time, steps, particles), for the parity engine and
//! the fast engine on the same generator files, and the fast engine's error less the parity
//! engine's. Target: at most 2 %.
//!
//! Environment: `SPHYSICS_VALIDATION` names the folder of the validation tables (default
//! `../shared/validation`); without the table the benchmark says so and stops.

use sphysics::analysis::compare::{compare_fronts, fronts_csv, CompareOptions};
use sphysics::analysis::front::{self, fronts, FrontOptions, Fronts};
use sphysics::analysis::table::Table;
use sphysics::solver::fast::Engine;
use sphysics::solver::{run_with_stats, RunOptions};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The column width of the deck (m).
const A: f64 = 0.1;

fn main() -> anyhow::Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let table = std::env::var_os("SPHYSICS_VALIDATION")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("../shared/validation"))
        .join("martin_moyce_1952_front_n2_2.csv");
    if !table.is_file() {
        eprintln!("{}: not found, benchmark skipped", table.display());
        return Ok(());
    }
    let deck = root.join("inputs/martin_moyce.txt");
    let text = std::fs::read_to_string(&deck)?;
    let case = sphysics::legacy_format::deck::parse_deck(&deck.display().to_string(), &text)?;
    let reference = front::from_table(&Table::read(&table)?)?;
    // both engines on the same generator files, each in its own copy of the folder
    let base = std::env::temp_dir().join(format!("sphysics-bench-mm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let gen = base.join("gen");
    std::fs::create_dir_all(&gen)?;
    sphysics::gen::generate(&case, &root.join("inputs"), &gen, &mut std::io::sink())?;
    let opts = FrontOptions {
        scale: Some(A),
        any_particle: true,
        link: None,
    };
    let shifted = CompareOptions {
        shift_time: true,
        ..Default::default()
    };
    let mut scores = Vec::new();
    for (name, engine) in [("parity", Engine::Parity), ("fast", Engine::Fast)] {
        let dir = base.join(name);
        std::fs::create_dir_all(&dir)?;
        for e in std::fs::read_dir(&gen)? {
            let e = e?;
            std::fs::copy(e.path(), dir.join(e.file_name()))?;
        }
        let t0 = Instant::now();
        let stats = run_with_stats(
            &dir,
            &RunOptions {
                quiet: true,
                engine,
                ..Default::default()
            },
        )?;
        let secs = t0.elapsed().as_secs_f64();
        let result = Fronts {
            scaled: true,
            rows: fronts(&dir, &opts)?,
        };
        let c = compare_fronts(&result, &reference, &shifted)?;
        if engine == Engine::Parity {
            print!("{}", fronts_csv(&c));
        }
        println!(
            "martin_moyce, {name} engine: {} particles, {} steps, {:.1} s on {} threads; front RMS error {:.4} % over {} times without a time shift, {:.4} % after the best shift of {:+.3} in T (target <= 2 %)",
            stats.np,
            stats.steps,
            secs,
            rayon::current_num_threads(),
            100.0 * c.rms,
            c.rows.len(),
            100.0 * c.rms_shifted.unwrap_or(f64::NAN),
            c.shift
        );
        scores.push((c.rms, c.rms_shifted.unwrap_or(f64::NAN)));
    }
    if let [(p, ps), (f, fs)] = scores[..] {
        println!(
            "martin_moyce: fast minus parity: {:+.1e} % without a shift, {:+.1e} % after it (percentage points)",
            100.0 * (f - p),
            100.0 * (fs - ps)
        );
    }
    let _ = std::fs::remove_dir_all(&base);
    Ok(())
}
