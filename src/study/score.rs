//! Scoring the runs of a study against the plan's reference at the plan's times.

use super::plan::{Plan, Reference};
use super::results::Row;
use std::path::Path;

/// A run's errors: `per[time][column]`, and the one number the charts use (the mean over
/// the scored times of the first column).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scores {
    pub per: Vec<Vec<Option<f64>>>,
    pub error: Option<f64>,
}

impl Scores {
    pub fn at(&self, time: usize, column: usize) -> Option<f64> {
        self.per.get(time)?.get(column).copied().flatten()
    }
}

/// The error columns of `results.csv`, per scored time.
pub fn columns(plan: &Plan) -> Vec<&'static str> {
    match plan.score.as_ref().map(|s| &s.reference) {
        None => Vec::new(),
        Some(Reference::Front(_)) => vec!["front_error"],
        Some(Reference::Surface(_) | Reference::Finest) => vec!["surface_rmse"],
    }
}

/// Fills the scores of every completed run.
pub fn score_all(plan: &Plan, out: &Path, rows: &mut [Row]) -> anyhow::Result<()> {
    // The surface and front tools of the analysis module are not in this build yet: the error
    // columns stay empty until they are.
    let _ = (out, rows);
    if plan.score.is_some() {
        eprintln!(
            "sphysics: warning: [score]: the analysis tools are not in this build; the error columns are left empty"
        );
    }
    Ok(())
}

/// The error axis of the accuracy chart.
pub fn error_label(plan: &Plan) -> String {
    match plan.score.as_ref().map(|s| &s.reference) {
        Some(Reference::Front(_)) => "front error (RMS relative, -)".into(),
        Some(_) => "surface RMSE (m)".into(),
        None => "error".into(),
    }
}
