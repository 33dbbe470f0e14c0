//! The run folder before and after a run: leftovers of earlier runs are removed at the start,
//! and the closing line says what the run wrote.
//!
//! - A fresh run (from time 0: neither `--resume` nor a restart from RESTART) removes the
//!   PART_nnnn files an earlier run left, so that the MATLAB routines never read two runs as
//!   one (a shorter `tmax` writes fewer PART files than the run before).
//! - Every file is written under `.NAME.tmpPID` and renamed (see `legacy_format::atomic`); a
//!   process killed between the two leaves that name behind. Such names whose process is gone
//!   are removed at the next start.

use std::collections::HashMap;
use std::path::Path;
use std::time::SystemTime;

/// `PART_nnnn` (four digits or more), the particle snapshots of a run.
fn is_part(name: &str) -> bool {
    name.strip_prefix("PART_")
        .is_some_and(|d| d.len() >= 4 && d.bytes().all(|b| b.is_ascii_digit()))
}

/// The process id of a temporary name `.NAME.tmpPID`.
fn temp_pid(name: &str) -> Option<u32> {
    if !name.starts_with('.') {
        return None;
    }
    let (_, pid) = name.rsplit_once(".tmp")?;
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

fn alive(pid: u32) -> bool {
    pid == std::process::id() || Path::new(&format!("/proc/{pid}")).exists()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter_map(|e| e.file_name().into_string().ok())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Removes the temporary files of dead processes and, for a fresh run, the earlier PART
/// files; says what it removed on one line of stderr each.
pub fn before_run(dir: &Path, fresh: bool) -> anyhow::Result<()> {
    let mut temps = 0;
    let mut parts = Vec::new();
    for n in names(dir) {
        if temp_pid(&n).is_some_and(|p| !alive(p)) {
            if std::fs::remove_file(dir.join(&n)).is_ok() {
                temps += 1;
            }
        } else if fresh && is_part(&n) {
            std::fs::remove_file(dir.join(&n)).map_err(|e| {
                anyhow::anyhow!(
                    "{}: cannot remove this PART file of an earlier run: {e}",
                    dir.join(&n).display()
                )
            })?;
            parts.push(n);
        }
    }
    if temps > 0 {
        eprintln!(
            "sphysics: removed {temps} temporary file(s) that an interrupted run left in {}",
            dir.display()
        );
    }
    if !parts.is_empty() {
        eprintln!(
            "sphysics: removed {} PART file(s) of an earlier run from {} ({})",
            parts.len(),
            dir.display(),
            span(&parts)
        );
    }
    Ok(())
}

/// `PART_0001…PART_0005` for a run of names, or the one name.
fn span(names: &[String]) -> String {
    match names {
        [] => String::new(),
        [one] => one.clone(),
        [first, .., last] => format!("{first}\u{2026}{last}"),
    }
}

/// The files of `dir` and when each was last written.
pub type Snapshot = HashMap<String, Option<SystemTime>>;

fn modified(dir: &Path, n: &str) -> Option<SystemTime> {
    std::fs::metadata(dir.join(n))
        .and_then(|m| m.modified())
        .ok()
}

/// What `dir` holds now (taken before a run, for [`written_since`]).
pub fn snapshot(dir: &Path) -> Snapshot {
    names(dir)
        .into_iter()
        .map(|n| {
            let t = modified(dir, &n);
            (n, t)
        })
        .collect()
}

/// The files of `dir` new or rewritten since `before`: the PART files as one span, then the
/// others.
pub fn written_since(dir: &Path, before: &Snapshot) -> Vec<String> {
    let mut parts = Vec::new();
    let mut others = Vec::new();
    for n in names(dir) {
        if temp_pid(&n).is_some() {
            continue;
        }
        if before.get(&n).is_some_and(|t| *t == modified(dir, &n)) {
            continue;
        }
        if is_part(&n) {
            parts.push(n);
        } else {
            others.push(n);
        }
    }
    let mut out = Vec::new();
    if !parts.is_empty() {
        out.push(span(&parts));
    }
    out.extend(others);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_of_runs() {
        assert!(is_part("PART_0001") && is_part("PART_12345"));
        assert!(!is_part("PART_01") && !is_part("EPART") && !is_part("PART_0001.bak"));
        assert_eq!(temp_pid(".sphysics.ckpt.tmp1234"), Some(1234));
        assert_eq!(temp_pid(".PART_0003.tmp77"), Some(77));
        assert_eq!(temp_pid("sphysics.ckpt.tmp1"), None);
        assert_eq!(temp_pid(".x.tmp"), None);
        let v: Vec<String> = ["PART_0001", "PART_0002", "PART_0005"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(span(&v), "PART_0001\u{2026}PART_0005");
    }
}
