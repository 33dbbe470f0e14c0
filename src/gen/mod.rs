//! The case generator (SPHYSICSgen_2D).

use legacy_format::deck::Case;
use std::io::Write;
use std::path::Path;

/// Generates the particle files of `case` into `out_dir`. `deck_dir` is where side inputs
/// named by the deck (paddle motion files) are looked up. The log goes to `log`.
pub fn generate(
    _case: &Case,
    _deck_dir: &Path,
    _out_dir: &Path,
    _log: &mut dyn Write,
) -> anyhow::Result<()> {
    anyhow::bail!("the generator is not written yet")
}
