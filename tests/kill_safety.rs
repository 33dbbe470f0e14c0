//! A `sphysics run` killed with SIGKILL while it runs leaves only complete files, and `--resume`
//! from what it left ends with the uninterrupted run's files.
//!
//! The generator files of the golden Case1 short run are copied into fresh folders. One run goes
//! to the end (the reference); one is stopped after each PART file and resumed, and what its
//! RESTART, Floating_Bodies.RESTART and checkpoint hold at each of those instants is kept. Other
//! runs are SIGKILLed at once or a few milliseconds after their first PART file or their first
//! checkpoint appears; each must still have been running then (killed by the signal, not
//! finished). In what a killed run left:
//! - PART_nnnn, DETPART_nnnn, VORT_nnnn and EPART are the uninterrupted run's files;
//! - DT, ENERGY, sph.out and MovingBodyHistory.out, which grow during a run, are the start of
//!   the uninterrupted run's file, cut at the end of a line;
//! - RESTART, Floating_Bodies.RESTART and the checkpoint `sphysics.ckpt` are what the run held
//!   after one of its PART files (absent only before the first);
//! - no other file but the temporary names of the atomic writes.
//!
//! Then `sphysics run --resume` in that folder (a plain `sphysics run` where no checkpoint was
//! written yet, after checking that `--resume` refuses) must leave every file of the
//! uninterrupted run, identical (sph.out but for its CPU-time lines).

use sphysics::solver::{run, RunOptions};
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

mod common;
use common::{
    assert_none, copy_present, golden_short, names, sph_out_without_times, sphysics,
    sphysics_command, TempDir, GENERATED,
};

/// The deck, besides the generator's files.
const DECK: &str = "Case1.txt";
/// The checkpoint `--resume` reads.
const CKPT: &str = "sphysics.ckpt";
/// Files that grow during a run (rewritten whole, one more line each time).
const GROWING: [&str; 4] = ["DT", "ENERGY", "sph.out", "MovingBodyHistory.out"];
/// Files rewritten with the state of the last output instant.
const STATES: [&str; 3] = ["RESTART", "Floating_Bodies.RESTART", CKPT];
const RUN_TIMEOUT: Duration = Duration::from_secs(900);

/// When a run is killed: this long after the first file of this name appears.
const KILLS: [(&str, u64); 4] = [("PART_0001", 0), (CKPT, 0), (CKPT, 3), (CKPT, 40)];

fn setup(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let case = golden_short("Case1");
    for f in GENERATED.iter().chain([&DECK]) {
        assert!(
            case.join(f).is_file(),
            "{} is missing",
            case.join(f).display()
        );
    }
    copy_present(&case, dir, &GENERATED);
    copy_present(&case, dir, &[DECK]);
}

fn is_input(name: &str) -> bool {
    name == DECK || GENERATED.contains(&name)
}

/// A file the atomic writes use for a moment (`.NAME.tmpPID`).
fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.contains(".tmp")
}

/// Runs `sphysics run dir` and SIGKILLs it `delay` after `trigger` appears in `dir`; panics
/// unless the signal is what ended it.
fn run_and_kill(dir: &Path, trigger: &str, delay: Duration) -> Duration {
    let mut child = sphysics_command(dir, ["run", "."])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("cannot start sphysics");
    let start = Instant::now();
    let mut seen: Option<Instant> = None;
    loop {
        if let Some(st) = child.try_wait().unwrap() {
            let err = std::io::read_to_string(child.stderr.take().unwrap()).unwrap_or_default();
            panic!(
                "sphysics run {} ended ({st}) before it could be killed {delay:?} after {trigger} \
                 appeared: the kill test needs a longer run\n{err}",
                dir.display()
            );
        }
        if seen.is_none() && dir.join(trigger).exists() {
            seen = Some(Instant::now());
        }
        if let Some(t) = seen.filter(|t| t.elapsed() >= delay) {
            child.kill().unwrap(); // SIGKILL on Unix
            let st = child.wait().unwrap();
            assert_eq!(
                st.signal(),
                Some(9),
                "sphysics run {} was no longer running when killed ({st})",
                dir.display()
            );
            return t.elapsed();
        }
        if start.elapsed() > RUN_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "sphysics run {}: no {trigger} in {RUN_TIMEOUT:?}",
                dir.display()
            );
        }
        std::thread::sleep(Duration::from_micros(200));
    }
}

/// The states (RESTART, Floating_Bodies.RESTART, checkpoint) of a run after each of its PART
/// files: the run stopped after PART_k and resumed, for k = 1, 2, ...; returns them with the
/// folder it ends in.
fn states_after_each_part(dir: &Path) -> Vec<Vec<(String, Vec<u8>)>> {
    let mut states = Vec::new();
    for k in 1.. {
        let opts = RunOptions {
            quiet: true,
            resume: k > 1,
            stop_after_part: Some(k),
            ..Default::default()
        };
        run(dir, &opts).unwrap_or_else(|e| panic!("run stopped after PART {k}: {e:#}"));
        if dir.join("EPART").exists() {
            break;
        }
        let state = STATES
            .iter()
            .map(|f| {
                let data = std::fs::read(dir.join(f))
                    .unwrap_or_else(|e| panic!("{f} after PART {k}: {e}"));
                (f.to_string(), data)
            })
            .collect();
        states.push(state);
    }
    states
}

/// What a killed run left in `dir`, against the uninterrupted run in `full` and the states.
fn check_left(dir: &Path, full: &Path, states: &[Vec<(String, Vec<u8>)>]) -> Vec<String> {
    let mut errs = Vec::new();
    let tag = dir.display();
    for name in names(dir) {
        if is_input(&name) || is_temporary(&name) {
            continue;
        }
        let got = std::fs::read(dir.join(&name)).unwrap();
        if STATES.contains(&name.as_str()) {
            if !states
                .iter()
                .flatten()
                .any(|(n, d)| *n == name && *d == got)
            {
                errs.push(format!(
                    "{tag}/{name} ({} bytes) is not what the run holds after any PART file",
                    got.len()
                ));
            }
            continue;
        }
        let Ok(want) = std::fs::read(full.join(&name)) else {
            errs.push(format!("{tag}/{name}: the uninterrupted run has no {name}"));
            continue;
        };
        let complete = if GROWING.contains(&name.as_str()) {
            want.starts_with(&got) && (got.is_empty() || got.ends_with(b"\n"))
        } else {
            got == want
        };
        if !complete {
            let at = got.iter().zip(&want).position(|(a, b)| a != b);
            errs.push(format!(
                "{tag}/{name}: {} bytes, the uninterrupted run's {} (first difference at byte \
                 {}): left cut or different by SIGKILL",
                got.len(),
                want.len(),
                at.unwrap_or(got.len().min(want.len()))
            ));
        }
    }
    errs
}

/// Finishes the killed run in `dir` as a user would: `--resume` from its checkpoint, or a fresh
/// run where it wrote none (after checking that `--resume` refuses, naming the checkpoint).
fn finish(dir: &Path) {
    let has_ckpt = dir.join(CKPT).exists();
    let o = sphysics(dir, ["run", "--resume", "."]);
    if !has_ckpt {
        assert!(!o.status.success(), "--resume without {CKPT} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(CKPT), "--resume without {CKPT}: {err}");
        let o = sphysics(dir, ["run", "."]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        return;
    }
    assert!(
        o.status.success(),
        "sphysics run --resume {}: {}",
        dir.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Every file of the uninterrupted run in `full` must be in `dir`, identical.
fn same_as_uninterrupted(dir: &Path, full: &Path) -> Vec<String> {
    let mut errs = Vec::new();
    for name in names(full) {
        let want = std::fs::read(full.join(&name)).unwrap();
        match std::fs::read(dir.join(&name)) {
            Ok(got)
                if name == "sph.out"
                    && sph_out_without_times(&got) == sph_out_without_times(&want) => {}
            Ok(got) if got == want => {}
            Ok(_) => errs.push(format!("{}/{name} differs after the resume", dir.display())),
            Err(e) => errs.push(format!("{}/{name}: {e}", dir.display())),
        }
    }
    errs
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn killed_run_leaves_only_complete_part_files() {
    let tmp = TempDir::new("kill-safety");
    let full = tmp.join("uninterrupted");
    setup(&full);
    let o = sphysics(&full, ["run", "."]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(full.join("PART_0004").is_file() && full.join("EPART").is_file());

    let stepped = tmp.join("stepped");
    setup(&stepped);
    let states = states_after_each_part(&stepped);
    assert!(states.len() >= 3, "only {} PART files", states.len());
    assert_none(
        "stopped and resumed",
        &same_as_uninterrupted(&stepped, &full),
    );

    let mut errs = Vec::new();
    for (i, (trigger, ms)) in KILLS.iter().enumerate() {
        let dir: PathBuf = tmp.join(format!("killed{i}"));
        setup(&dir);
        let after = run_and_kill(&dir, trigger, Duration::from_millis(*ms));
        let left: Vec<String> = names(&dir).into_iter().filter(|n| !is_input(n)).collect();
        eprintln!(
            "run {i}: SIGKILL {:.1} ms after {trigger} appeared; left {left:?}",
            after.as_secs_f64() * 1e3
        );
        errs.extend(check_left(&dir, &full, &states));
        finish(&dir);
        errs.extend(same_as_uninterrupted(&dir, &full));
    }
    assert_none("killed runs", &errs);
}
