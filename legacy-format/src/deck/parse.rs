//! The prompt-tree parser (to be written).

use super::Case;
use crate::error::{FormatError, Result};

/// Parses a deck's text. `file` names it in errors.
pub fn parse_deck(file: &str, _text: &str) -> Result<Case> {
    Err(FormatError::new(
        file,
        0,
        "a deck",
        "an unimplemented parser",
    ))
}

/// Reads and parses a deck file.
pub fn parse_deck_file(path: &std::path::Path) -> Result<Case> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| FormatError::new(&name, 0, "a readable deck", e.to_string()))?;
    parse_deck(&name, &text)
}
