//! Errors that say exactly what and where: file, line, what was expected, what was found.

use std::fmt;

/// An error in a legacy file: `file:line: what was expected, found "..."`.
#[derive(Debug, Clone, PartialEq)]
pub struct FormatError {
    /// The file name as the user knows it (e.g. `Case1.txt`, `INDAT`).
    pub file: String,
    /// 1-based line number; 0 when the error concerns the whole file.
    pub line: usize,
    /// What the reader expected there (e.g. `"Spacing dx,dz" expects 2 reals`).
    pub expected: String,
    /// What it found (the offending text, or `end of file`).
    pub found: String,
}

impl FormatError {
    pub fn new(
        file: impl Into<String>,
        line: usize,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        FormatError {
            file: file.into(),
            line,
            expected: expected.into(),
            found: found.into(),
        }
    }
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line > 0 {
            write!(
                f,
                "{}:{}: {}, found {}",
                self.file, self.line, self.expected, self.found
            )
        } else {
            write!(f, "{}: {}, found {}", self.file, self.expected, self.found)
        }
    }
}

impl std::error::Error for FormatError {}

pub type Result<T> = std::result::Result<T, FormatError>;
