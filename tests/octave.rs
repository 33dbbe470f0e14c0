//! MATLAB/Octave post-processing works on our output.
//!
//! Runs the Octave scripts of `matlab-compat/tests/` headless (a real `octave`, with
//! `matlab-compat` on the path) on a folder of output:
//! * the golden Case1 short output of the Fortran;
//! * the output of `sphysics case inputs/dambreak_tiny.txt`.
//!
//! On each folder: `test_readers` (load of matlabin, textread of DT with its header line, load of
//! the PART files, all equal to the files' text), `test_shims` (moviein, getframe, colorbar
//! 'horiz', print), `test_plot_frames` (one PNG per frame), `test_shell` (the opt-in `!` escape).
//! Then the distribution's ORIGINAL MATLAB routines (its `Post-Processing/matlabRoutines`,
//! unchanged, in `sphysics-matlab/` beside the golden folder: `../shared/sphysics-matlab`) run
//! on copies of the folder, each followed by a `check_orig_*.m` script.
//!
//! Without octave, or without the golden folder or the routines, the tests fail; built with
//! `SPHYSICS_SKIP_OCTAVE=1` (or `SPHYSICS_SKIP_GOLDEN=1`) they are reported as ignored.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{copy_files, golden_short, matlab_routines, sphysics_ok, tiny_deck_path, TempDir};

/// The original routines the checks run (all must be in `sphysics-matlab/`).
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

/// `octave`; a panic naming the opt-out when it does not run.
fn octave() -> &'static str {
    let ok = Command::new("octave")
        .args(["--no-gui", "--norc", "--quiet", "--version"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    assert!(
        ok,
        "octave does not run: apt-get install -y octave (what .ci/run does), or build the tests \
         with SPHYSICS_SKIP_OCTAVE=1 to report the Octave tests as ignored"
    );
    "octave"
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

/// The original routines' folder, checked to hold every routine the checks run.
fn originals() -> PathBuf {
    let dir = matlab_routines();
    for f in ROUTINES {
        assert!(
            dir.join(f).is_file(),
            "{} is missing",
            dir.join(f).display()
        );
    }
    dir
}

/// Runs the original routines unchanged on copies of `case_dir`; returns the failures.
fn original_routines(bin: &str, case_dir: &Path, work: &Path) -> Vec<String> {
    let orig = originals();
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
#[cfg_attr(
    any(skip_golden, skip_octave),
    ignore = "SPHYSICS_SKIP_GOLDEN/OCTAVE=1"
)]
fn golden_case1_short_project_scripts() {
    let bin = octave();
    let tmp = TempDir::new("octave-golden");
    let dir = tmp.join("Case1");
    copy_files(&golden_short("Case1"), &dir);
    report(project_scripts(bin, &dir));
}

#[test]
#[cfg_attr(
    any(skip_golden, skip_octave),
    ignore = "SPHYSICS_SKIP_GOLDEN/OCTAVE=1"
)]
fn golden_case1_short_original_routines_unchanged() {
    let bin = octave();
    let tmp = TempDir::new("octave-golden-orig");
    report(original_routines(bin, &golden_short("Case1"), &tmp));
}

#[test]
#[cfg_attr(
    any(skip_golden, skip_octave),
    ignore = "SPHYSICS_SKIP_GOLDEN/OCTAVE=1"
)]
fn sphysics_case_dambreak_tiny_then_octave() {
    let bin = octave();
    let tmp = TempDir::new("octave-case");
    let dir = tmp.join("dambreak_tiny");
    std::fs::create_dir_all(&dir).unwrap();
    let local = dir.join("dambreak_tiny.txt");
    std::fs::copy(tiny_deck_path(), &local).unwrap();
    sphysics_ok(&dir, ["case", local.to_str().unwrap()]);
    for f in ["matlabin", "IPART", "DT", "PART_0001", "EPART"] {
        assert!(
            dir.join(f).is_file(),
            "`sphysics case` wrote no {f} in {}",
            dir.display()
        );
    }
    let mut failures = project_scripts(bin, &dir);
    failures.extend(original_routines(bin, &dir, &tmp));
    report(failures);
}
