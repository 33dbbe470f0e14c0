//! The solver (SPHYSICS_2D).

use std::path::Path;

/// Options of `sphysics run`.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// continue bit-identically from the project's full-precision checkpoint
    pub resume: bool,
}

/// Runs the case whose generator files are in `dir`, writing the outputs there.
pub fn run(_dir: &Path, _opts: &RunOptions) -> anyhow::Result<()> {
    anyhow::bail!("the solver is not written yet")
}
