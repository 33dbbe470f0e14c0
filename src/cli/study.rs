//! `sphysics study PLAN [--out DIR] ...`: the command line of [`sphysics::study`].

use std::path::PathBuf;

pub const ABOUT: &str =
    "Run a study: one deck with answers varied, then results.csv, charts and a summary";

pub const LONG: &str = "\
Run a study: every combination of the answers a plan varies, each generated and run in its own
folder DIR/run_K/ (K from 1, the last [vary] key changing fastest) as a separate `sphysics case`
process, so that a run that crashes or runs away is a result, not the end of the study. Then:

  DIR/results.csv        one row per run: run, the varied values, engine (when not varied),
                         particles, steps, time_reached_s, tmax_s, wall_s, cpu_s, particle_steps,
                         interactions_per_s, peak_mem_mb, threads, outcome (completed or failed),
                         failure, fail_time_s, fail_step, fail_particle, cause, flag, and with a
                         [score] table one error column per scored time and `error` (their mean)
  DIR/accuracy_cost.png  error against wall seconds and against particle-steps (log axes), one
      and .svg           labelled marker per scored run, the Pareto front drawn
  DIR/stability.png      the first two varied answers as a grid: completed runs, and failed ones
      and .svg           coloured by the fraction of tmax they reached, with the failure class
  DIR/summary.txt        the cheapest run whose error meets --target, with its settings; the
                         most accurate and the cheapest runs; every failure and flag

Runs share the machine's cores: as many runs at once as cores (single-threaded each) when there
are more runs than cores, fewer runs on more threads otherwise (--jobs sets how many at once). An
interrupted study resumes where it stopped: a run with a record (run_K/study_run.toml) for the same
values is not redone; an unfinished run folder is cleared and run again. On a cluster,
`--emit-jobs` prints one command per run (`sphysics study PLAN --out DIR --only K`) for GNU
parallel, a shell or a Slurm job array, and `--collect` then gathers the folders.

The study prints one line per finished run on stdout and its progress line (runs done / total,
failed, running, ETA) on stderr; each run's own output is in run_K/sphysics.log and
run_K/stderr.log.";

pub const AFTER: &str = "\
THE PLAN (TOML)
  deck = \"cruchaga_dx0.01.txt\"      # the base deck, relative to the plan file
  engine = \"parity\"                 # optional: parity (default) or fast (`--engine` of the run)
  [vary]                            # deck answers by name, values as written on the deck line
  kernel = [3, 6]
  \"dx, dz\" = [\"0.01,0.01\", \"0.0025,0.0025\"]
  \"CFL number\" = [0.2, 0.4]
  engine = [\"parity\", \"fast\"]       # engine may be varied too
  \"dx, dz + Fill region x range\" = [[\"0.01,0.01\", \"0.01,0.104\"], [\"0.0025,0.0025\", \"0.0025,0.1115\"]]
                                    # answers joined by + vary together: a list per value
  [score]                           # optional: what to score against, and when
  front = \"martin_moyce.csv\"        # a front CSV (T,Z or time,front, as `sphysics front`
                                    # writes), or surface = \"FILE\" (a `sphysics surface` CSV),
                                    # or front/surface = \"finest\": the completed run with the
                                    # finest spacing among those with the same other values
  times = [0.1, 0.2, 0.3]           # s: the scored times, one error column each in results.csv;
                                    # their mean is the error of the chart and of --target;
                                    # output instants of the runs (0, trec_ini + k*out, tmax),
                                    # else a warning (naming the runs when some write it)
  scale = 0.057                     # m, only for a T,Z front file: the column width a, the run
                                    # read at T = t*sqrt(2g/a) with Z = front/a
  [limits]                          # optional, defaults shown
  max_wall = 3600                   # s of wall time per run (no limit by default; --max-wall)
  dt_fraction = 0.01                # dt below this fraction of its first value: dt_collapsed
  density_band = [0.5, 1.5]         # density outside this band x rho0 (1000): density_band
  max_lost = 0.01                   # more than this fraction of the fluid left the tank:
                                    # left_domain
  crawl = 4                         # more than this many times the steps per simulated second
                                    # of the baseline run: flagged crawling
  baseline = 1                      # the baseline run; default: the first run with the same
                                    # particle count

NAMING AN ANSWER
A [vary] key names one line of the base deck. Names are compared ignoring case, blanks and
punctuation, and may be:
  - the answer's name in `sphysics gen --help`: kernel, \"dx, dz\", \"vlx, vlz\", \"CFL number\",
    coefficient, \"tmax, out\", \"dt, ivar_dt\", h_SWL, coef, alpha, viscosity, boundary,
    \"XXmin, XXmax\", \"ZZmin, ZZmax\", ...;
  - the prompt's name in deck error messages: \"Spacing dx,dz\", \"Fill region x range\",
    \"Artificial viscosity alpha\", \"Smoothing length coefficient\", ...;
  - the end of such a name (\"alpha\", \"h_SWL\"), when only one prompt ends that way;
  - \"line N\": deck line N, whatever it answers.
An answer asked several times (repeated blocks: water rectangles, obstacles, walls, paddles)
takes its occurrence in deck order in brackets, from 1: the second water rectangle is
  \"Fill region x range[2]\" = [\"0.6,0.8\", \"0.5,0.8\"]
  \"XXmin, XXmax[2]\"   (the same, when no obstacle or solitary wave has an x range)
A name that fits several different prompts, or a repeated one without [N], is an error that
lists the candidates with their deck lines. A value must hold as many values as the line takes
(\"0.01,0.01\" for dx, dz); the rest of the deck line (its comment) is kept. Varying an answer
that opens or closes other prompts (a filter switched on, another rectangle) is not supported:
vary the lines that exist in the base deck. A key's values must differ, each on one deck line,
and no two keys may vary one deck line. Every combination's deck is parsed and checked as
`sphysics case` checks it (a CFL number of 0, a spacing too fine for the memory, ...) before any
run starts; a bad value is reported with the plan's line and the deck's line. A run on the fast
engine whose deck has an option that engine lacks (those `sphysics case --engine fast` refuses)
refuses the plan too, with the fast engine's message, at the line of the varied answer or of the
engine. A plan makes at most 100000 runs.

SCORES
With surface = ..., the column surface_rmse_tT is the RMSE (m) of the run's free surface
against the reference's at time T, which must be an output instant of both; with front = ...,
front_error_tT is |front - reference| / reference at T, the reference interpolated linearly in
time. `error` is their mean over the times that could be scored; a failed run, a run without
output at a time, and the \"finest\" reference run itself leave theirs empty.

FAILURES
A failed run is a row, not the end of the study: failure is non_finite (a position, velocity or
density became NaN or infinite, with the particle), dt_collapsed, left_domain (how many, the
first particle and where), density_band, cut_max_wall (cut by --max-wall), refused (the binary
has no such engine) or error; with fail_time_s, fail_step and fail_particle where known. Every
PART file a failed run wrote stays in its folder. A completed run that needed more than `crawl`
times the steps of its baseline is flagged `crawling`.

Examples:
  sphysics study inputs/study_kernels_cruchaga.toml --out study_kernels --target 0.005
  sphysics study inputs/study_stability_dambreak.toml --out study_stability --max-wall 1800
  sphysics study plan.toml --out s --emit-jobs | parallel     # then:
  sphysics study plan.toml --out s --collect";

/// Options of `sphysics study`.
#[derive(clap::Args)]
pub struct StudyArgs {
    /// The study plan (TOML; see --help for its format)
    plan: PathBuf,
    /// Folder of the study [default: the plan's name without .toml]
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Error bound for summary.txt's cheapest run
    #[arg(long, value_name = "ERROR", allow_hyphen_values = true)]
    target: Option<f64>,
    /// Cut a run after this many wall seconds (recorded as cut_max_wall)
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    max_wall: Option<f64>,
    /// Runs at once [default: the number of cores]
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// Print one command line per run (`... --only K`) instead of running
    #[arg(long)]
    emit_jobs: bool,
    /// Run only run K (1-based), keep its record for --collect
    #[arg(long, value_name = "K")]
    only: Option<usize>,
    /// Gather the run folders into results.csv, the charts and summary.txt
    #[arg(long)]
    collect: bool,
}

/// `sphysics study`.
pub fn study(a: &StudyArgs) -> anyhow::Result<()> {
    let plan = a.plan.as_path();
    let out = a.out.clone().unwrap_or_else(|| {
        PathBuf::from(
            plan.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "study".into()),
        )
    });
    if [a.emit_jobs, a.only.is_some(), a.collect]
        .iter()
        .filter(|b| **b)
        .count()
        > 1
    {
        anyhow::bail!("--emit-jobs, --only and --collect exclude each other: give one");
    }
    if let Some(t) = a.target.filter(|t| !(*t >= 0.0 && t.is_finite())) {
        anyhow::bail!("--target expects an error >= 0, found {t}");
    }
    if a.jobs == Some(0) {
        anyhow::bail!("--jobs expects 1 or more runs at once, found 0");
    }
    if let Some(w) = a.max_wall.filter(|w| !(*w > 0.0 && w.is_finite())) {
        anyhow::bail!("--max-wall expects a positive number of seconds, found {w}");
    }
    let opts = sphysics::study::StudyOptions {
        out,
        target: a.target,
        run: sphysics::study::runner::RunOpts {
            max_wall: a.max_wall,
            jobs: a.jobs,
        },
        emit_jobs: a.emit_jobs,
        only: a.only,
        collect: a.collect,
    };
    sphysics::study::study(plan, &opts)
}
