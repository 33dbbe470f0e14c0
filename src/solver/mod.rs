//! The solver (SPHYSICS_2D): the generator's files in, PART_nnnn / DT / ENERGY / EPART /
//! RESTART / Floating_Bodies.RESTART / sph.out out, byte for byte as the Fortran writes them.
//!
//! One module per physical piece, with SPHysics' names: [`getdata`], [`particles`], [`cells`],
//! [`kernels`], [`kernel_correction`], [`eos`], [`viscosity`], [`boundary`], [`ac`] (the pair
//! sweep, written once), [`correct`], [`step`] (predictor–corrector, symplectic), [`verlet`],
//! [`beeman`], [`timestep`], [`filter`], [`moving`], [`energy`], [`poute`], [`checkpoint`].
//! [`config`] reads INDAT's options into typed values and refuses what cannot run before any
//! file is written; [`dispatch`] turns them into the monomorphised [`simulate::Sim::run_loop`]
//! (kernel, viscosity, boundary treatment and the position kind K as type parameters); the
//! steppers reach the neighbours only through [`engine::Forces`]. The integrator, the kernel
//! correction and the density filter are matched at run time.
//!
//! Beyond the Fortran (no effect on any output it could write):
//! - no fixed capacities: a cell holds any number of particles (the Fortran stopped above 120)
//!   and the grid any number of cells (it stopped above 30000);
//! - DT, ENERGY and sph.out are kept in memory and rewritten whole, atomically, when they grow
//!   (see [`poute`]); every other file is written through a temporary name and a rename;
//! - the closing `time_begin`/`time_end` lines of sph.out hold wall-clock seconds (CPU_TIME
//!   cannot be reproduced);
//! - the CSPH velocity gradients are accumulated only when the SPS viscosity reads them;
//! - a run that goes unstable (a non-finite particle, a step that no longer advances time,
//!   100 particles lost in one step) stops with an error naming time, step, particle and cause;
//! - [`checkpoint`]: `sphysics run --resume` continues bit-identically.

pub mod ac;
pub mod beeman;
pub mod boundary;
pub mod cells;
pub mod checkpoint;
pub mod config;
pub mod conservative;
pub mod correct;
pub mod dispatch;
pub mod energy;
pub mod engine;
pub mod eos;
pub mod fast;
pub mod filter;
pub mod floating;
pub mod getdata;
pub mod kernel_correction;
pub mod kernels;
pub mod moving;
pub mod pair;
pub mod par;
pub mod particles;
pub mod poute;
pub mod real;
pub mod riemann;
pub mod simulate;
pub mod step;
pub mod tidy;
pub mod timestep;
pub mod verlet;
pub mod viscosity;

use anyhow::{bail, Context};
use real::Real;
use simulate::Sim;
use std::path::Path;

/// Options of `sphysics run`.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// continue bit-identically from the project's full-precision checkpoint
    pub resume: bool,
    /// kind of the positions (4 or 8); otherwise from `precision_kind.2D` or the deck in DIR
    pub precision: Option<u8>,
    /// stop (successfully) after the iteration that wrote PART_n, its checkpoint written
    pub stop_after_part: Option<i32>,
    /// stop after this many time steps without writing EPART (benchmarks)
    pub max_steps: Option<u64>,
    /// write `sphysics.ckpt` at every PART output
    pub checkpoint: bool,
    /// no progress lines on stdout
    pub quiet: bool,
    /// called after each PART_nnnn (with its VORT_nnnn) and EPART is on disk (`--vtu`)
    pub on_output: Option<OutputHook>,
    /// the parity engine (default) or the fast one
    pub engine: fast::Engine,
    /// the widest vector code the fast engine may use (`Best` but in tests, which compare
    /// the AVX2 and scalar code a CPU without AVX-512 or AVX2 runs with the default)
    pub fast_simd: fast::Simd,
    /// INDAT's warnings (`validate::indat`) were given already, at the lines of the deck it was
    /// just generated from (`sphysics case`): not repeated for INDAT
    pub indat_warned: bool,
}

/// A callback told the name and simulation time of each particle file once it is written.
/// It reads what the run wrote and writes elsewhere; an error it returns stops the run.
#[derive(Clone)]
pub struct OutputHook(pub std::sync::Arc<OutputFn>);

/// What an [`OutputHook`] calls: the file's name and its simulation time.
pub type OutputFn = dyn Fn(&str, f32) -> anyhow::Result<()> + Send + Sync;

impl std::fmt::Debug for OutputHook {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("OutputHook")
    }
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            resume: false,
            precision: None,
            stop_after_part: None,
            max_steps: None,
            checkpoint: true,
            quiet: false,
            on_output: None,
            engine: fast::Engine::Parity,
            fast_simd: fast::Simd::Best,
            indat_warned: false,
        }
    }
}

/// What a run did (for benchmarks).
#[derive(Debug, Clone, Copy, Default)]
pub struct RunStats {
    pub steps: u64,
    pub np: usize,
    /// number of `ac` sweeps (two per predictor–corrector step)
    pub kernel_calls: u64,
    /// neighbour interactions evaluated by `ac` (each pair once per sweep)
    pub pairs: u64,
    /// simulated time reached (s)
    pub time: f64,
    /// seconds spent in the time loop (no start-up, no final files)
    pub loop_secs: f64,
    /// bytes held by the run's per-particle arrays and cell lists at the end
    pub bytes: usize,
}

/// The position kind: `--precision`-like option, `precision_kind.2D`, or the single deck.
pub fn resolve_precision(dir: &Path, opts: &RunOptions) -> anyhow::Result<u8> {
    if let Some(k) = opts.precision {
        if k == 4 || k == 8 {
            return Ok(k);
        }
        bail!("precision kind must be 4 or 8, found {k}");
    }
    let pk = dir.join("precision_kind.2D");
    if let Ok(t) = std::fs::read_to_string(&pk) {
        let l = t.lines().next().unwrap_or("");
        let v = l
            .split_once('=')
            .map(|(_, r)| r.trim_end().trim_end_matches(')').trim());
        return match v {
            Some("4") => Ok(4),
            Some("8") => Ok(8),
            _ => bail!(
                "{}:1: expected `      parameter(kind_XZ= 4)` or `= 8)`, found {:?}",
                pk.display(),
                l
            ),
        };
    }
    let mut decks: Vec<_> = std::fs::read_dir(dir)
        .with_context(|| format!("{}: cannot list the run folder", dir.display()))?
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .filter_map(|p| {
            let text = std::fs::read_to_string(&p).ok()?;
            deck_precision(&p, &text).map(|k| (p, k))
        })
        .collect();
    decks.sort();
    match decks.len() {
        1 => Ok(decks[0].1),
        0 => bail!(
            "{}: cannot tell the precision of the positions: no precision_kind.2D and no deck (*.txt); \
             run `sphysics gen` there or write `      parameter(kind_XZ= 4)` (single) or `= 8)` (double) into precision_kind.2D",
            dir.display()
        ),
        _ => bail!(
            "{}: several decks ({}); keep one, or write precision_kind.2D",
            dir.display(),
            decks
                .iter()
                .map(|d| d.0.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The precision answer of a deck: through the deck parser, or (while a deck the parser
/// refuses is all there is) the first value of the deck's last non-blank line, which is
/// always the precision prompt (1 single, 2 double).
fn deck_precision(p: &Path, text: &str) -> Option<u8> {
    use legacy_format::deck::Precision;
    if let Ok(c) = legacy_format::deck::parse_deck(&p.display().to_string(), text) {
        return Some(match c.precision {
            Precision::Single => 4,
            Precision::Double => 8,
        });
    }
    let last = text.lines().rev().find(|l| !l.trim().is_empty())?;
    let first = last.split_whitespace().next()?;
    // the deck must look like one: its earlier answers include the restart option
    if !text.contains("Precision") && !text.contains("precision") {
        return None;
    }
    match first {
        "1" => Some(4),
        "2" => Some(8),
        _ => None,
    }
}

/// Runs the case whose generator files are in `dir`, writing the outputs there.
pub fn run(dir: &Path, opts: &RunOptions) -> anyhow::Result<()> {
    run_with_stats(dir, opts).map(|_| ())
}

/// [`run`], returning what was done. The run goes on a thread of rayon's pool, the other
/// threads kept awake for its parallel loops ([`par::awake`]): a loop started there begins on
/// the thread that starts it while the other threads join, where one started from outside the
/// pool is handed to a worker and waited for (measured on a 2-core VM: about 70 µs per loop,
/// 20 % of the fast engine's time on Case1), and a sleeping thread takes some 30 µs to wake.
/// The files are the same either way.
pub fn run_with_stats(dir: &Path, opts: &RunOptions) -> anyhow::Result<RunStats> {
    par::awake(|| match resolve_precision(dir, opts)? {
        4 => run_kind::<f32>(dir, opts),
        _ => run_kind::<f64>(dir, opts),
    })
}

fn run_kind<K: Real>(dir: &Path, opts: &RunOptions) -> anyhow::Result<RunStats> {
    let mut sim = Sim::<K>::start(dir, opts)?;
    if opts.engine == fast::Engine::Fast {
        fast::check(&sim.cfg.ind, sim.rigid.file.first_answer == 1)?;
        if K::KIND == 8 {
            eprintln!("sphysics: warning: {}", fast::DOUBLE_POSITIONS);
        }
        sim.fast = Some(Box::new(fast::FastEngine::new(opts.fast_simd)));
        sim.st.drop_parity_only();
        // the parity engine's cell lists: the fast engine sorts its own layout
        sim.grid.lists = Default::default();
    }
    if opts.resume {
        let p = dir.join(checkpoint::CKPT_NAME);
        let data = std::fs::read(&p).with_context(|| {
            format!(
                "{}: --resume needs the checkpoint an earlier run of this case wrote",
                p.display()
            )
        })?;
        sim.restore_checkpoint(&data)?;
    } else {
        tidy::before_run(dir, sim.itime == 0)?;
        sim.write_initial_files()?;
    }
    let options = sim.cfg.options;
    dispatch::run_loop(&mut sim, &options, opts)
}
