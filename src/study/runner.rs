//! Running a plan's cases: each in its own folder `DIR/run_K/`, as a child process of this same
//! binary (`sphysics case`), so that a crash or a runaway run cannot take the study down. Wall
//! and CPU seconds and peak memory come from the child's resource usage (`wait4`). Runs share
//! the cores: several single-threaded runs at once when there are more runs than cores, one
//! run on all of them otherwise. A run's record `run_K/study_run.toml` is written (temp +
//! rename) when the run has finished; a run with a record is not redone.

use super::failure::{self, Failure, Kind, Place};
use super::plan::{Plan, RunSpec};
use super::status::{self, STATUS_ENV};
use anyhow::Context;
use legacy_format::deck::Geometry;
use serde::{Deserialize, Serialize};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The record of a finished run.
pub const RECORD: &str = "study_run.toml";
/// The run's status file (see [`status`]).
pub const STATUS: &str = "sphysics.status";

/// What one run did, as kept in `run_K/study_run.toml`.
#[derive(Serialize, Deserialize, Debug, Clone, Default, PartialEq)]
pub struct Record {
    pub run: usize,
    pub values: Vec<String>,
    pub engine: String,
    pub particles: u64,
    pub fluid_particles: u64,
    pub steps: u64,
    /// simulated time reached and asked for (s)
    pub time_reached: f64,
    pub tmax: f64,
    pub wall_s: f64,
    pub cpu_s: f64,
    /// neighbour interactions evaluated
    pub pairs: u64,
    pub peak_mem_mb: f64,
    /// `completed` or `failed`
    pub outcome: String,
    /// the failure class (see [`Kind::name`]), empty when completed
    pub failure: String,
    /// where it failed (the keys `fail_time`, `fail_step`, `fail_particle`)
    #[serde(flatten)]
    pub at: Place,
    pub cause: String,
    pub threads: usize,
}

impl Record {
    pub fn failed(&self) -> bool {
        self.outcome != "completed"
    }

    /// Where a failed run failed, as far as it is known: `at t = T s, step N, particle P`
    /// (see [`Place::describe`]).
    pub fn failure_place(&self) -> String {
        self.at.describe()
    }
}

/// The folder of run `k`.
pub fn run_dir(out: &Path, k: usize) -> PathBuf {
    out.join(format!("run_{k}"))
}

/// Reads run `k`'s record if it has finished and is the same run as the plan's (same values
/// and engine).
pub fn finished(out: &Path, spec: &RunSpec) -> Option<Record> {
    recorded(out, spec.index).filter(|r| r.values == spec.values && r.engine == spec.engine)
}

/// Run `k`'s record, whatever values it was run with.
pub fn recorded(out: &Path, k: usize) -> Option<Record> {
    let text = std::fs::read_to_string(run_dir(out, k).join(RECORD)).ok()?;
    toml::from_str(&text).ok()
}

/// Options of a local run of the plan.
#[derive(Debug, Clone, Default)]
pub struct RunOpts {
    /// wall seconds a run may take (default: the plan's `max_wall`, else no limit)
    pub max_wall: Option<f64>,
    /// runs at once (default: as many as cores, at most the runs left)
    pub jobs: Option<usize>,
}

/// A run under way.
struct Running {
    spec_i: usize,
    child: Child,
    start: Instant,
    threads: usize,
    cut: bool,
}

/// Writes the run's deck (and the data files it names) into its fresh folder.
fn prepare(plan: &Plan, out: &Path, spec: &RunSpec) -> anyhow::Result<PathBuf> {
    let dir = run_dir(out, spec.index);
    if dir.exists() {
        // an unfinished earlier attempt: start it again from nothing
        std::fs::remove_dir_all(&dir)
            .with_context(|| format!("{}: cannot clear the unfinished run", dir.display()))?;
    }
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("{}: cannot create the run folder", dir.display()))?;
    let deck = dir.join(&plan.deck_name);
    legacy_format::atomic::write_atomic(&deck, spec.deck_text.as_bytes())
        .with_context(|| format!("{}: cannot write the deck", deck.display()))?;
    let base = plan.deck_path.parent().unwrap_or(Path::new("."));
    for f in data_files(spec) {
        let from = base.join(&f);
        if from.is_file() {
            std::fs::copy(&from, dir.join(&f)).with_context(|| {
                format!("{}: cannot copy it into {}", from.display(), dir.display())
            })?;
        }
    }
    Ok(deck)
}

/// Files beside the deck that the run reads: the solver's data files (paddle motion files, the
/// wedge's data) and, for an external geometry, the generator's `INI_POS_VEL`.
fn data_files(spec: &RunSpec) -> Vec<String> {
    match spec.case.geometry {
        Geometry::External => vec!["INI_POS_VEL".to_string()],
        _ => spec.case.data_files(),
    }
}

/// The binary every run of the study starts: this process's own image. On Linux that is
/// `/proc/self/exe`, which still runs the binary the study started with when the file was
/// rebuilt or removed meanwhile (its path would name a file that no longer exists, or a newer
/// build), so all the runs of a study use the same code.
fn own_binary() -> anyhow::Result<PathBuf> {
    let proc_exe = Path::new("/proc/self/exe");
    if proc_exe.exists() {
        return Ok(proc_exe.to_path_buf());
    }
    std::env::current_exe().context("cannot find the sphysics binary to run a case")
}

fn spawn(plan: &Plan, out: &Path, spec: &RunSpec, threads: usize) -> anyhow::Result<Child> {
    let deck = prepare(plan, out, spec)?;
    let dir = run_dir(out, spec.index);
    let mut cmd = Command::new(own_binary()?);
    cmd.arg("case").arg(&deck).arg("--dir").arg(&dir);
    if spec.engine != "parity" {
        cmd.arg("--engine").arg(&spec.engine);
    }
    let log = std::fs::File::create(dir.join("sphysics.log"))?;
    let err = std::fs::File::create(dir.join("stderr.log"))?;
    cmd.env(STATUS_ENV, dir.join(STATUS))
        .env("RAYON_NUM_THREADS", threads.to_string())
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(err);
    cmd.spawn()
        .with_context(|| format!("run {}: cannot start the case", spec.index))
}

/// The resources a child used, from `wait4`; `None` while it runs.
struct Exit {
    code: Option<i32>,
    signal: Option<i32>,
    cpu_s: f64,
    peak_mem_mb: f64,
}

fn try_reap(child: &Child) -> Option<Exit> {
    let mut st: libc::c_int = 0;
    // SAFETY: an all-zero rusage is a valid value of the plain C struct
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: wait4 on our own child's pid, with valid pointers to locals
    let r = unsafe { libc::wait4(child.id() as libc::pid_t, &mut st, libc::WNOHANG, &mut ru) };
    if r <= 0 {
        return None;
    }
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    Some(Exit {
        code: libc::WIFEXITED(st).then(|| libc::WEXITSTATUS(st)),
        signal: libc::WIFSIGNALED(st).then(|| libc::WTERMSIG(st)),
        cpu_s: secs(ru.ru_utime) + secs(ru.ru_stime),
        // ru_maxrss is in kilobytes on Linux
        peak_mem_mb: ru.ru_maxrss as f64 / 1024.0,
    })
}

/// The run's last progress line (`sphysics:  40.0%  t = 0.1200 / 0.3000 s  step 812 ...`):
/// fraction done, time and step.
fn last_progress(dir: &Path) -> Option<(f64, f64, u64)> {
    let text = std::fs::read_to_string(dir.join("stderr.log")).ok()?;
    let l = text
        .lines()
        .rev()
        .find(|l| l.contains("% ") && l.contains("t = "))?;
    let pct: f64 = l
        .trim_start_matches("sphysics:")
        .split('%')
        .next()?
        .trim()
        .parse()
        .ok()?;
    let t: f64 = l
        .split("t = ")
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse()
        .ok()?;
    let step: u64 = l
        .split(" step ")
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse()
        .ok()?;
    Some((pct / 100.0, t, step))
}

/// The last `sphysics: ...` line of the run's stderr that is not a progress line.
fn last_message(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("stderr.log")).unwrap_or_default();
    text.lines()
        .rev()
        .find(|l| l.starts_with("sphysics:") && !(l.contains("% ") && l.contains("t = ")))
        .unwrap_or("")
        .to_string()
}

/// Builds a finished run's record from its status, stderr and files.
fn record(
    plan: &Plan,
    out: &Path,
    spec: &RunSpec,
    r: &Running,
    exit: &Exit,
    max_wall: Option<f64>,
) -> Record {
    let dir = run_dir(out, spec.index);
    let wall_s = r.start.elapsed().as_secs_f64();
    let st = status::read(&dir.join(STATUS));
    let indat = std::fs::read_to_string(dir.join("INDAT"))
        .ok()
        .and_then(|t| legacy_format::indat::Indat::parse("INDAT", &t).ok());
    let (np, nb) = indat
        .as_ref()
        .map(|i| (i.np.max(0) as u64, i.nb.max(0) as u64))
        .unwrap_or((0, 0));
    let mut rec = Record {
        run: spec.index,
        values: spec.values.clone(),
        engine: spec.engine.clone(),
        particles: np,
        fluid_particles: np.saturating_sub(nb),
        tmax: spec.case.times.tmax as f64,
        wall_s,
        cpu_s: exit.cpu_s,
        peak_mem_mb: exit.peak_mem_mb,
        outcome: "completed".into(),
        threads: r.threads,
        ..Record::default()
    };
    let progress = last_progress(&dir);
    let mut fail: Option<Failure> = None;
    if r.cut {
        let (_, t, step) = progress.unwrap_or((0.0, 0.0, 0));
        fail = Some(Failure {
            kind: Kind::CutMaxWall,
            at: Place {
                time: Some(t),
                step: Some(step),
                particle: None,
            },
            cause: format!(
                "cut by --max-wall after {wall_s:.0} s of wall time (limit {:.0} s)",
                max_wall.unwrap_or(f64::INFINITY)
            ),
        });
    } else if let Some(s) = st.as_ref().filter(|s| s.outcome == "completed") {
        rec.steps = s.steps;
        rec.pairs = s.pairs;
        rec.time_reached = s.time;
    } else {
        let msg = st
            .as_ref()
            .map(|s| s.message.clone())
            .filter(|m| !m.is_empty())
            .unwrap_or_else(|| last_message(&dir));
        let mut f = failure::classify(&msg);
        if let Some(sig) = exit.signal {
            f.cause = format!("killed by signal {sig}; {}", f.cause);
        } else if msg.is_empty() {
            f.cause = format!("exited with status {:?} and no message", exit.code);
        }
        fail = Some(f);
    }
    if fail.is_none() {
        // the run's own files: time step, lost particles, density band
        let l = &plan.limits;
        fail = failure::dt_collapse(&dir, spec.case.dt as f64, l.dt_fraction)
            .or_else(|| failure::lost_particles(&dir, rec.fluid_particles, l.max_lost))
            .or_else(|| {
                failure::density_out_of_band(
                    &dir,
                    np as usize,
                    l,
                    spec.case.times.out as f64,
                    spec.case.times.trec_ini as f64,
                )
            });
    }
    if let Some(f) = fail {
        rec.outcome = "failed".into();
        rec.failure = f.kind.name().into();
        rec.at = f.at;
        rec.cause = f.cause;
        if rec.steps == 0 {
            rec.steps = f.at.step.or(progress.map(|p| p.2)).unwrap_or(0);
        }
        if rec.time_reached == 0.0 {
            rec.time_reached = f.at.time.or(progress.map(|p| p.1)).unwrap_or(0.0);
        }
    }
    rec
}

/// Writes a run's record into its folder.
pub fn save(out: &Path, rec: &Record) -> anyhow::Result<()> {
    let p = run_dir(out, rec.run).join(RECORD);
    let text = toml::to_string(rec).context("cannot encode a run record")?;
    legacy_format::atomic::write_atomic(&p, text.as_bytes())
        .with_context(|| format!("{}: cannot write the run record", p.display()))
}

/// One line per finished run on stdout.
fn report(plan: &Plan, rec: &Record, total: usize) {
    let what = plan.describe(&rec.values);
    let line = if rec.failed() {
        format!(
            "run {}/{total} ({what}): failed ({}) {}: {}",
            rec.run,
            rec.failure,
            rec.failure_place(),
            rec.cause
        )
    } else {
        format!(
            "run {}/{total} ({what}): completed, {} particles, {} steps, {:.1} s wall",
            rec.run, rec.particles, rec.steps, rec.wall_s
        )
    };
    let mut o = std::io::stdout().lock();
    let _ = writeln!(o, "{line}");
}

/// Runs the plan's runs `which` (indices into `plan.runs`) that have no record yet.
pub fn run_all(plan: &Plan, out: &Path, which: &[usize], opts: &RunOpts) -> anyhow::Result<()> {
    std::fs::create_dir_all(out)
        .with_context(|| format!("{}: cannot create the study folder", out.display()))?;
    let total = plan.runs.len();
    let mut todo: Vec<usize> = Vec::new();
    let mut kept = 0;
    for &i in which {
        if finished(out, &plan.runs[i]).is_some() {
            kept += 1;
        } else {
            todo.push(i);
        }
    }
    if kept > 0 {
        println!("study: {kept} run(s) finished earlier, kept");
    }
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let jobs = opts.jobs.unwrap_or(cores).clamp(1, todo.len().max(1));
    let threads = (cores / jobs).max(1);
    let max_wall = opts.max_wall.or(plan.limits.max_wall);
    let mut progress = StudyProgress::new(todo.len());
    let mut queue = todo.into_iter();
    let mut running: Vec<Running> = Vec::new();
    loop {
        while running.len() < jobs {
            let Some(i) = queue.next() else { break };
            let spec = &plan.runs[i];
            match spawn(plan, out, spec, threads) {
                Ok(child) => running.push(Running {
                    spec_i: i,
                    child,
                    start: Instant::now(),
                    threads,
                    cut: false,
                }),
                Err(e) => {
                    kill_all(&mut running);
                    return Err(e);
                }
            }
        }
        if running.is_empty() {
            break;
        }
        let mut k = 0;
        while k < running.len() {
            let r = &mut running[k];
            if let Some(exit) = try_reap(&r.child) {
                let r = running.swap_remove(k);
                let spec = &plan.runs[r.spec_i];
                let rec = record(plan, out, spec, &r, &exit, max_wall);
                save(out, &rec)?;
                progress.finished(rec.failed());
                progress.clear();
                report(plan, &rec, total);
                continue;
            }
            if let Some(m) = max_wall {
                if !r.cut && r.start.elapsed().as_secs_f64() > m {
                    r.cut = true;
                    let _ = r.child.kill();
                }
            }
            k += 1;
        }
        let fr: Vec<f64> = running
            .iter()
            .map(|r| {
                last_progress(&run_dir(out, plan.runs[r.spec_i].index))
                    .map(|p| p.0)
                    .unwrap_or(0.0)
            })
            .collect();
        progress.show(&fr);
        std::thread::sleep(Duration::from_millis(50));
    }
    progress.done();
    Ok(())
}

fn kill_all(running: &mut [Running]) {
    for r in running {
        let _ = r.child.kill();
        let _ = r.child.wait();
    }
}

/// The study's own progress line on stderr: runs done / total, failed, running, ETA.
struct StudyProgress {
    total: usize,
    done: usize,
    failed: usize,
    start: Instant,
    last: Option<Instant>,
    tty: bool,
    enabled: bool,
}

impl StudyProgress {
    fn new(total: usize) -> Self {
        StudyProgress {
            total,
            done: 0,
            failed: 0,
            start: Instant::now(),
            last: None,
            tty: std::io::stderr().is_terminal(),
            enabled: std::env::var_os("SPHYSICS_NO_PROGRESS").is_none(),
        }
    }

    fn finished(&mut self, failed: bool) {
        self.done += 1;
        self.failed += failed as usize;
    }

    fn clear(&self) {
        if self.enabled && self.tty {
            let _ = write!(std::io::stderr(), "\r\x1b[K");
        }
    }

    fn line(&self, running: &[f64]) -> String {
        let el = self.start.elapsed().as_secs_f64();
        let work = self.done as f64 + running.iter().sum::<f64>();
        let eta = if work > 0.0 {
            crate::progress::format_secs(el * (self.total as f64 - work).max(0.0) / work)
        } else {
            "--".to_string()
        };
        format!(
            "study: {}/{} runs done ({} failed), {} running, {} elapsed, ETA {eta}",
            self.done,
            self.total,
            self.failed,
            running.len(),
            crate::progress::format_secs(el)
        )
    }

    fn show(&mut self, running: &[f64]) {
        if !self.enabled {
            return;
        }
        let every = if self.tty {
            Duration::from_millis(500)
        } else {
            Duration::from_secs(10)
        };
        if self.last.is_some_and(|t| t.elapsed() < every) {
            return;
        }
        self.last = Some(Instant::now());
        crate::progress::show_line(self.tty, &self.line(running));
    }

    fn done(&self) {
        if self.enabled && self.total > 0 {
            self.clear();
            eprintln!("{}", self.line(&[]));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A failed run's record, as `study_run.toml` holds it (the keys and their order are the
    /// file's format; unknown places are left out).
    #[test]
    fn record_toml() {
        let rec = Record {
            run: 3,
            values: vec!["0.5".into()],
            engine: "fast".into(),
            particles: 100,
            outcome: "failed".into(),
            failure: "non_finite".into(),
            at: Place {
                time: Some(0.25),
                step: None,
                particle: Some(7),
            },
            cause: "x".into(),
            threads: 2,
            ..Record::default()
        };
        let text = toml::to_string(&rec).unwrap();
        let want = "run = 3\nvalues = [\"0.5\"]\nengine = \"fast\"\nparticles = 100\n\
                    fluid_particles = 0\nsteps = 0\ntime_reached = 0.0\ntmax = 0.0\n\
                    wall_s = 0.0\ncpu_s = 0.0\npairs = 0\npeak_mem_mb = 0.0\n\
                    outcome = \"failed\"\nfailure = \"non_finite\"\nfail_time = 0.25\n\
                    fail_particle = 7\ncause = \"x\"\nthreads = 2\n";
        assert_eq!(text, want);
        let back: Record = toml::from_str(&text).unwrap();
        assert_eq!(back, rec);
        assert_eq!(rec.failure_place(), "at t = 0.25 s, particle 7");
    }
}
