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
            found: shorten(found.into()),
        }
    }
}

/// The most characters of the found text an error shows: a line of a file can be megabytes
/// long, and the message is one line on a terminal.
const FOUND_MAX: usize = 200;

/// `found` as the message shows it: whole up to [`FOUND_MAX`] characters, else its start, an
/// ellipsis and its length.
fn shorten(found: String) -> String {
    let n = found.chars().count();
    if n <= FOUND_MAX {
        return found;
    }
    let head: String = found.chars().take(FOUND_MAX - 40).collect();
    format!("{head}… ({n} characters)")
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_found_text_is_cut() {
        let long = format!("{:?}", format!("0.03{}", "x".repeat(100_000)));
        let e = FormatError::new("Case1.txt", 18, "\"Spacing dx,dz\" expects 2 reals", long);
        let s = e.to_string();
        assert!(s.len() < 300, "{s}");
        assert!(
            s.starts_with("Case1.txt:18: \"Spacing dx,dz\" expects 2 reals, found \"0.03xxx"),
            "{s}"
        );
        assert!(s.ends_with("xxx… (100006 characters)"), "{s}");
        let short = FormatError::new("INDAT", 3, "an integer", "\"abc\"");
        assert_eq!(short.to_string(), "INDAT:3: an integer, found \"abc\"");
    }
}
