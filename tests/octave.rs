//! MATLAB/Octave post-processing works on our output.
//!
//! Runs the Octave scripts of `matlab-compat/tests/` headless (a real `octave`, with
//! `matlab-compat` on the path) on a folder of output:
//! * the golden Case1 short output of the Fortran (must pass now);
//! * the output of `sphysics case inputs/dambreak_tiny.txt` (reports clearly and skips while
//!   the generator or the solver is not written yet).
//!
//! On each folder: `test_readers` (load of matlabin, textread of DT with its header line, load of
//! the PART files, all equal to the files' text), `test_shims` (moviein, getframe, colorbar
//! 'horiz', print), `test_plot_frames` (one PNG per frame), `test_shell` (the opt-in `!` escape).
//! Then, only if the SPHysics 2D distribution is mirrored here (env `SPHYSICS2D_MIRROR`, a git
//! directory, else `/work/.mirror/slitvinov+sphysics2d/repo/.git`), its ORIGINAL MATLAB routines
//! are extracted into the temporary folder at test time (never into the project) and run
//! unchanged, each followed by a `check_orig_*.m` script.
//!
//! Without octave: a skip message, but a failure ("octave not installed") when env `CI` is set.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DEFAULT_MIRROR: &str = "/work/.mirror/slitvinov+sphysics2d/repo/.git";
const ROUTINES: [&str; 7] = [
    "SPHYSICS2D_Plot.m",
    "NoMovingObjects2D.m",
    "MovingObjects2D.m",
    "SPHYSICSgen2D_Plot.m",
    "PART2VTU_2D.m",
    "PVDinput.m",
    "SPHYSICS2D_Plot_Magnitude.m",
];
const OCTAVE_TIMEOUT: Duration = Duration::from_secs(600);

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn compat_dir() -> PathBuf {
    manifest_dir().join("matlab-compat")
}

/// The golden folder (env SPHYSICS_GOLDEN, else ../shared/golden); None (skip) if absent,
/// a failure if SPHYSICS_GOLDEN names a missing folder.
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
            let g = manifest_dir().join("../shared/golden");
            if g.is_dir() {
                Some(g)
            } else {
                eprintln!("golden files not found at {}, skipped", g.display());
                None
            }
        }
    }
}

/// `octave` if it runs; else None after a skip message, or a panic when CI is set.
fn octave() -> Option<&'static str> {
    let ok = Command::new("octave")
        .args(["--no-gui", "--norc", "--quiet", "--version"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if ok {
        return Some("octave");
    }
    if std::env::var_os("CI").is_some() {
        panic!("octave not installed (CI is set): apt-get install -y octave");
    }
    eprintln!("octave not installed: the Octave post-processing tests are skipped");
    None
}

/// A fresh folder under the system temp dir, removed on drop unless SPHYSICS_KEEP_TMP is set.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let p = std::env::temp_dir().join(format!(
            "sphysics-octave-{tag}-{}-{nanos}",
            std::process::id()
        ));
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

/// Copies the files (not sub-folders) of `src` into `dst`, made writable.
fn copy_files(src: &Path, dst: &Path) {
    std::fs::create_dir_all(dst).unwrap();
    for e in std::fs::read_dir(src).unwrap_or_else(|e| panic!("{}: {e}", src.display())) {
        let e = e.unwrap();
        if e.file_type().unwrap().is_file() {
            let to = dst.join(e.file_name());
            std::fs::copy(e.path(), &to).unwrap();
            let mut perm = std::fs::metadata(&to).unwrap().permissions();
            #[allow(clippy::permissions_set_readonly_false)]
            perm.set_readonly(false);
            std::fs::set_permissions(&to, perm).unwrap();
        }
    }
}

/// An Octave single-quoted string literal.
fn quote(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', "''"))
}

struct Run {
    ok: bool,
    stdout: String,
    stderr: String,
}

/// Runs `octave --eval` headless in `dir`: matlab-compat and its tests on the path, `extra`
/// folders after them, then `code`; `answers` is fed to stdin (the routines' input() prompts).
fn run_octave(bin: &str, dir: &Path, extra: &[&Path], code: &str, answers: &str) -> Run {
    let mut setup = format!(
        "warning('off','Octave:shadowed-function'); addpath({}); addpath({});",
        quote(&compat_dir()),
        quote(&compat_dir().join("tests"))
    );
    for p in extra {
        setup.push_str(&format!(" addpath({}, '-end');", quote(p)));
    }
    let eval = format!("{setup} cd({}); {code}", quote(dir));
    let mut child = Command::new(bin)
        .args(["--no-gui", "--norc", "--quiet", "--eval", &eval])
        .current_dir(dir)
        .env("SPH_HEADLESS", "1")
        .env("QT_QPA_PLATFORM", "offscreen")
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {bin}: {e}"));
    let mut stdin = child.stdin.take().unwrap();
    let answers = answers.to_string();
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(answers.as_bytes());
    });
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let out_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > OCTAVE_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let _ = feeder.join();
    let stdout = out_t.join().unwrap();
    let mut stderr = err_t.join().unwrap();
    if status.is_none() {
        stderr.push_str(&format!("\n(killed after {OCTAVE_TIMEOUT:?})"));
    }
    Run {
        ok: status.map(|s| s.success()).unwrap_or(false),
        stdout,
        stderr,
    }
}

/// Runs `code` and checks the exit status and the "PASS <name>" line; returns a failure text.
fn expect_pass(
    bin: &str,
    dir: &Path,
    extra: &[&Path],
    code: &str,
    answers: &str,
    name: &str,
) -> Option<String> {
    let t = Instant::now();
    let r = run_octave(bin, dir, extra, code, answers);
    let passed = r.ok && r.stdout.lines().any(|l| l.trim() == format!("PASS {name}"));
    if passed {
        eprintln!(
            "{name}: passed in {:.1} s ({})",
            t.elapsed().as_secs_f64(),
            dir.display()
        );
        None
    } else {
        Some(format!(
            "{name} failed in {} (octave --eval \"{code}\"):\n--- stdout (tail)\n{}\n--- stderr (tail)\n{}",
            dir.display(),
            tail(&r.stdout, 40),
            tail(&r.stderr, 40)
        ))
    }
}

fn tail(s: &str, n: usize) -> String {
    let v: Vec<&str> = s.lines().collect();
    v[v.len().saturating_sub(n)..].join("\n")
}

/// The project's own Octave tests on a folder of output; returns the failures.
fn project_scripts(bin: &str, dir: &Path) -> Vec<String> {
    [
        "test_readers",
        "test_shims",
        "test_plot_frames",
        "test_shell",
    ]
    .iter()
    .filter_map(|name| expect_pass(bin, dir, &[], name, "", name))
    .collect()
}

/// Extracts the original SPHysics 2D MATLAB routines from the mirror into `dst` (test time
/// only); None, with a message, if the mirror or git is not there.
fn extract_originals(dst: &Path) -> Option<PathBuf> {
    let mirror = std::env::var_os("SPHYSICS2D_MIRROR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(DEFAULT_MIRROR));
    if !mirror.is_dir() {
        eprintln!(
            "SPHysics 2D mirror not found at {} (set SPHYSICS2D_MIRROR): the original MATLAB \
             routines are not run, skipped",
            mirror.display()
        );
        return None;
    }
    let dir = dst.join("originals");
    std::fs::create_dir_all(&dir).unwrap();
    for f in ROUTINES {
        let out = Command::new("git")
            .arg(format!("--git-dir={}", mirror.display()))
            .args(["show", &format!("HEAD:Post-Processing/matlabRoutines/{f}")])
            .output();
        match out {
            Ok(o) if o.status.success() => std::fs::write(dir.join(f), o.stdout).unwrap(),
            Ok(o) => {
                eprintln!(
                    "cannot read {f} from the mirror {}: {}; the original routines are skipped",
                    mirror.display(),
                    String::from_utf8_lossy(&o.stderr).trim()
                );
                return None;
            }
            Err(e) => {
                eprintln!("cannot run git ({e}); the original routines are skipped");
                return None;
            }
        }
    }
    Some(dir)
}

/// Runs the original routines unchanged on copies of `case_dir`; returns the failures.
fn original_routines(bin: &str, case_dir: &Path, work: &Path) -> Vec<String> {
    let Some(orig) = extract_originals(work) else {
        return Vec::new();
    };
    let shell = compat_dir().join("shell");
    let fresh = |tag: &str| {
        let d = work.join(tag);
        copy_files(case_dir, &d);
        d
    };
    let mut failures = Vec::new();
    let mut check = |dir: &Path, extra: &[&Path], code: &str, answers: &str, name: &str| {
        if let Some(f) = expect_pass(bin, dir, extra, code, answers, name) {
            failures.push(f);
        }
    };

    // SPHYSICS2D_Plot -> NoMovingObjects2D: run complete, save jpg, no zoom
    let d = fresh("plot");
    check(
        &d,
        &[&orig],
        "SPHYSICS2D_Plot; check_orig_plot",
        "1\n1\n0\n",
        "check_orig_plot",
    );

    // SPHYSICS2D_Plot -> MovingObjects2D: the same frames with nbf < nb in matlabin
    let d = fresh("plot-moving");
    let m = std::fs::read_to_string(d.join("matlabin")).unwrap();
    let mut lines: Vec<String> = m.lines().map(str::to_string).collect();
    let nb: i64 = lines[5].trim().parse().unwrap();
    lines[6] = format!("{:>12}", nb / 2);
    std::fs::write(d.join("matlabin"), lines.join("\n") + "\n").unwrap();
    check(
        &d,
        &[&orig],
        "SPHYSICS2D_Plot; check_orig_plot",
        "1\n0\n0\n",
        "check_orig_plot",
    );

    // SPHYSICSgen2D_Plot: no questions
    let d = fresh("gen-plot");
    check(
        &d,
        &[&orig],
        "SPHYSICSgen2D_Plot; check_orig_gen",
        "",
        "check_orig_gen",
    );

    // PART2VTU_2D (calls PVDinput): run complete
    let d = fresh("vtu");
    check(
        &d,
        &[&orig],
        "PART2VTU_2D; check_orig_vtu",
        "1\n",
        "check_orig_vtu",
    );

    // SPHYSICS2D_Plot_Magnitude, with the opt-in shell folder for its !copy
    let d = fresh("magnitude");
    check(
        &d,
        &[&orig, &shell],
        "SPHYSICS2D_Plot_Magnitude; check_orig_magnitude",
        "1\n1\n6\n2\n1000\nnp-40\n1\n",
        "check_orig_magnitude",
    );
    failures
}

fn report(failures: Vec<String>) {
    assert!(
        failures.is_empty(),
        "{} Octave check(s) failed:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn golden_case1_short_project_scripts() {
    let Some(bin) = octave() else { return };
    let Some(golden) = golden_dir() else { return };
    let tmp = TempDir::new("golden");
    let dir = tmp.0.join("Case1");
    copy_files(&golden.join("Case1/short"), &dir);
    report(project_scripts(bin, &dir));
}

#[test]
fn golden_case1_short_original_routines_unchanged() {
    let Some(bin) = octave() else { return };
    let Some(golden) = golden_dir() else { return };
    let tmp = TempDir::new("golden-orig");
    report(original_routines(bin, &golden.join("Case1/short"), &tmp.0));
}

#[test]
fn sphysics_case_dambreak_tiny_then_octave() {
    let Some(bin) = octave() else { return };
    let deck = manifest_dir().join("inputs/dambreak_tiny.txt");
    if !deck.is_file() {
        eprintln!(
            "NOT RUN YET: {} does not exist; `sphysics case` on it cannot be post-processed, skipped",
            deck.display()
        );
        return;
    }
    let tmp = TempDir::new("case");
    let dir = tmp.0.join("dambreak_tiny");
    std::fs::create_dir_all(&dir).unwrap();
    let local = dir.join("dambreak_tiny.txt");
    std::fs::copy(&deck, &local).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("case")
        .arg(&local)
        .current_dir(&dir)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        if stderr.contains("not written yet") {
            eprintln!(
                "NOT RUN YET: `sphysics case {}` failed: {}; the Octave checks of our own output \
                 are skipped until the generator and the solver land",
                deck.display(),
                stderr.trim()
            );
            return;
        }
        panic!(
            "`sphysics case {}` failed ({}):\n{}",
            deck.display(),
            out.status,
            stderr
        );
    }
    for f in ["matlabin", "IPART", "DT", "PART_0001", "EPART"] {
        assert!(
            dir.join(f).is_file(),
            "`sphysics case` wrote no {f} in {}",
            dir.display()
        );
    }
    let mut failures = project_scripts(bin, &dir);
    failures.extend(original_routines(bin, &dir, &tmp.0));
    report(failures);
}
