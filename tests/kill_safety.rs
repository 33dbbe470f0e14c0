//! A `sphysics run` killed mid-write leaves only complete PART files.
//!
//! The generator files of the golden Case1 short run (INDAT, IPART and the side files, plus the
//! deck) are copied into fresh folders. Several runs are killed with SIGKILL soon after their
//! first PART file appears (at once, and a few milliseconds later); one run goes to the end.
//! Every PART_nnnn, DETPART_nnnn and EPART a killed run left behind must be byte-identical to
//! the uninterrupted run's file of that name: no truncated or half-written output.
//!
//! Until the solver exists, `sphysics run` fails with "... not written yet" and the test
//! prints a skip message.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// What the generator wrote for Case1 (the solver's inputs), and the deck.
const INPUTS: [&str; 9] = [
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
    "Case1.txt",
];
/// Delays after the first PART file is seen before SIGKILL.
const KILL_DELAYS_MS: [u64; 3] = [0, 3, 40];
const RUN_TIMEOUT: Duration = Duration::from_secs(900);

fn golden_dir() -> Option<PathBuf> {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(g) => {
            let g = PathBuf::from(g);
            assert!(
                g.is_dir(),
                "SPHYSICS_GOLDEN={} is not a folder",
                g.display()
            );
            Some(g)
        }
        None => {
            let g = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/golden");
            if g.is_dir() {
                Some(g)
            } else {
                eprintln!("golden files not found at {}, skipped", g.display());
                None
            }
        }
    }
}

/// A fresh folder under the system temp dir, removed on drop unless SPHYSICS_KEEP_TMP is set.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let p = std::env::temp_dir().join(format!("sphysics-{tag}-{}-{nanos}", std::process::id()));
        std::fs::create_dir_all(&p).unwrap();
        TempDir(p)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if std::env::var_os("SPHYSICS_KEEP_TMP").is_some() {
            eprintln!("kept {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn setup(case: &Path, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    for f in INPUTS {
        let to = dir.join(f);
        std::fs::copy(case.join(f), &to)
            .unwrap_or_else(|e| panic!("{}: {e}", case.join(f).display()));
        let mut perm = std::fs::metadata(&to).unwrap().permissions();
        #[allow(clippy::permissions_set_readonly_false)]
        perm.set_readonly(false);
        std::fs::set_permissions(&to, perm).unwrap();
    }
}

/// The output files whose completeness matters: PART_nnnn, DETPART_nnnn, EPART.
fn outputs(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| {
            let numbered = |prefix: &str| {
                n.strip_prefix(prefix)
                    .is_some_and(|s| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()))
            };
            n == "EPART" || numbered("PART_") || numbered("DETPART_")
        })
        .collect();
    v.sort();
    v
}

fn spawn_run(dir: &Path, log: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("run")
        .arg(dir)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(log.with_extension("out")).unwrap())
        .stderr(std::fs::File::create(log.with_extension("err")).unwrap())
        .spawn()
        .expect("cannot start sphysics")
}

fn stderr_of(log: &Path) -> String {
    std::fs::read_to_string(log.with_extension("err")).unwrap_or_default()
}

enum Killed {
    /// SIGKILL sent this long after the first PART file was seen
    After(Duration),
    /// the run ended by itself first
    Exited(ExitStatus),
}

/// Runs `sphysics run dir`, SIGKILLs it `delay` after the first PART file appears.
fn run_and_kill(dir: &Path, log: &Path, delay: Duration) -> Killed {
    let mut child = spawn_run(dir, log);
    let start = Instant::now();
    let mut seen: Option<Instant> = None;
    loop {
        if let Some(st) = child.try_wait().unwrap() {
            return Killed::Exited(st);
        }
        if seen.is_none() && !outputs(dir).is_empty() {
            seen = Some(Instant::now());
        }
        if let Some(t) = seen {
            if t.elapsed() >= delay {
                child.kill().unwrap(); // SIGKILL on Unix
                child.wait().unwrap();
                return Killed::After(t.elapsed());
            }
        }
        if start.elapsed() > RUN_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "sphysics run {} wrote no PART file in {RUN_TIMEOUT:?}",
                dir.display()
            );
        }
        std::thread::sleep(Duration::from_micros(200));
    }
}

#[test]
fn killed_run_leaves_only_complete_part_files() {
    let Some(golden) = golden_dir() else { return };
    let case = golden.join("Case1/short");
    let tmp = TempDir::new("kill-safety");

    let mut killed_dirs = Vec::new();
    for (i, ms) in KILL_DELAYS_MS.iter().enumerate() {
        let dir = tmp.0.join(format!("killed{i}"));
        setup(&case, &dir);
        let log = tmp.0.join(format!("killed{i}.log"));
        match run_and_kill(&dir, &log, Duration::from_millis(*ms)) {
            Killed::After(d) => {
                eprintln!(
                    "run {i}: SIGKILL {:.1} ms after the first PART file; left {:?}",
                    d.as_secs_f64() * 1e3,
                    outputs(&dir)
                );
                killed_dirs.push(dir);
            }
            Killed::Exited(st) if !st.success() => {
                let err = stderr_of(&log);
                if err.contains("not written yet") {
                    eprintln!(
                        "NOT RUN YET: `sphysics run` failed: {}; the kill-safety test is \
                         skipped until the solver lands",
                        err.trim()
                    );
                    return;
                }
                panic!(
                    "sphysics run {} failed ({st}) before writing a PART file:\n{err}",
                    dir.display()
                );
            }
            Killed::Exited(_) => {
                eprintln!(
                    "run {i}: finished before a PART file was seen; its files are compared too"
                );
                killed_dirs.push(dir);
            }
        }
    }

    let full = tmp.0.join("uninterrupted");
    setup(&case, &full);
    let log = tmp.0.join("uninterrupted.log");
    let st = spawn_run(&full, &log).wait().unwrap();
    assert!(
        st.success(),
        "uninterrupted sphysics run {} failed ({st}):\n{}",
        full.display(),
        stderr_of(&log)
    );
    let reference = outputs(&full);
    assert!(
        reference.iter().any(|n| n.starts_with("PART_")),
        "the uninterrupted run wrote no PART file in {}",
        full.display()
    );

    let mut checked = 0;
    for dir in &killed_dirs {
        let left = outputs(dir);
        assert!(
            !left.is_empty(),
            "{}: no PART file left, yet one was seen",
            dir.display()
        );
        for name in left {
            let got = std::fs::read(dir.join(&name)).unwrap();
            let want = std::fs::read(full.join(&name)).unwrap_or_else(|_| {
                panic!(
                    "{}: {name} was left by the killed run, but the uninterrupted run has no {name}",
                    dir.display()
                )
            });
            if got != want {
                let at = got
                    .iter()
                    .zip(&want)
                    .position(|(a, b)| a != b)
                    .unwrap_or(got.len().min(want.len()));
                let line = want[..at].iter().filter(|&&b| b == b'\n').count() + 1;
                panic!(
                    "{}/{name}: {} bytes, the uninterrupted run's has {}; first difference at \
                     byte {at} (line {line}): the file was left incomplete or different by SIGKILL",
                    dir.display(),
                    got.len(),
                    want.len()
                );
            }
            checked += 1;
        }
    }
    eprintln!(
        "{checked} output files of {} killed runs are byte-identical to the uninterrupted run's",
        killed_dirs.len()
    );
}
