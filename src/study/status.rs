//! `sphysics.status`: the small machine-readable record a run leaves when `sphysics study` asks
//! for it (environment variable [`STATUS_ENV`] naming the file). It says whether the run
//! completed, how many steps and particles, the neighbour interactions and the simulated time
//! reached, or the one-line message it failed with. It is written through temp + rename.

use crate::solver::RunStats;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The environment variable that names the status file to write.
pub const STATUS_ENV: &str = "SPHYSICS_STATUS";

#[derive(Serialize, Deserialize, Debug, Clone, Default, PartialEq)]
pub struct Status {
    /// `completed` or `failed`
    pub outcome: String,
    pub steps: u64,
    pub particles: u64,
    /// neighbour interactions evaluated
    pub pairs: u64,
    /// simulated time reached (s)
    pub time: f64,
    /// the failure message (failed runs)
    #[serde(default)]
    pub message: String,
}

/// Writes the status of a finished `sphysics run` when [`STATUS_ENV`] asks for it. A status
/// that cannot be written is a warning: the run's own files are what counts.
pub fn write_if_asked(r: &anyhow::Result<RunStats>) {
    let Some(path) = std::env::var_os(STATUS_ENV) else {
        return;
    };
    let st = match r {
        Ok(s) => Status {
            outcome: "completed".into(),
            steps: s.steps,
            particles: s.np as u64,
            pairs: s.pairs,
            time: s.time,
            message: String::new(),
        },
        Err(e) => Status {
            outcome: "failed".into(),
            message: format!("{e:#}").lines().collect::<Vec<_>>().join(" "),
            ..Status::default()
        },
    };
    let path = Path::new(&path);
    let text = toml::to_string(&st).unwrap_or_default();
    if let Err(e) = legacy_format::atomic::write_atomic(path, text.as_bytes()) {
        eprintln!(
            "sphysics: warning: {}: cannot write the run status: {e}",
            path.display()
        );
    }
}

/// Reads a status file; `None` when it is missing or unreadable.
pub fn read(path: &Path) -> Option<Status> {
    toml::from_str(&std::fs::read_to_string(path).ok()?).ok()
}
