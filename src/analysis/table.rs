//! The CSV files of the analysis tools: a header line of column names, then rows of numbers.
//! Lines starting with `#` are comments (the validation tables open with their source; the
//! `compare` output ends with its summary).

use anyhow::{bail, Context, Result};
use legacy_format::FormatError;
use std::io::Write;
use std::path::Path;

/// Refuses an `--out` file that is one of `inputs`, the files the command reads (or a link to
/// one, symbolic or hard): writing the result there would replace what it is computed from. An
/// `out` that does not exist yet is none of them.
pub fn ensure_not_input<'a>(out: &Path, inputs: impl IntoIterator<Item = &'a Path>) -> Result<()> {
    if !out.exists() {
        return Ok(());
    }
    for i in inputs {
        if same_file(out, i) {
            bail!(
                "{}: --out names {}, which this command reads; give another file for the result",
                out.display(),
                i.display()
            );
        }
    }
    Ok(())
}

/// Whether the existing files `a` and `b` are one file, through any links: on Unix the same
/// device and inode (a hard link has no path of its own to compare), elsewhere the same
/// canonical path.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
    }
}

/// A numeric table read from a CSV file.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// the file name, for messages
    pub file: String,
    /// the header's column names, trimmed
    pub columns: Vec<String>,
    /// the line of the header
    pub header_line: usize,
    pub rows: Vec<Row>,
}

/// One row of numbers and the line it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub line: usize,
    pub values: Vec<f64>,
}

impl Table {
    /// Reads a CSV file.
    pub fn read(path: &Path) -> Result<Table> {
        let name = path.display().to_string();
        let text =
            legacy_format::read_text(path).with_context(|| format!("{name}: cannot read"))?;
        Ok(Table::parse(&name, &text)?)
    }

    /// Parses CSV text: the first non-comment line is the header, every other one holds as
    /// many numbers as there are columns.
    pub fn parse(file: &str, text: &str) -> std::result::Result<Table, FormatError> {
        // The files are plain comma-separated numbers, never quoted, so each line is split
        // here: the csv crate's reader skips comment and empty lines without counting them,
        // which would put every message on the wrong line.
        // a byte-order mark (spreadsheets write one) is not part of the first column's name
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut table: Option<Table> = None;
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            let rec: Vec<&str> = trimmed.split(',').map(str::trim).collect();
            match &mut table {
                None => {
                    let columns: Vec<String> = rec.iter().map(|c| c.to_string()).collect();
                    if columns
                        .iter()
                        .any(|c| c.is_empty() || c.parse::<f64>().is_ok())
                    {
                        return Err(FormatError::new(
                            file,
                            line,
                            "a header line of column names",
                            format!("{:?}", rec.join(",")),
                        ));
                    }
                    // a column named twice: the tools would read the first and ignore the other
                    let twice = columns
                        .iter()
                        .enumerate()
                        .find(|(k, c)| columns[..*k].iter().any(|d| d.eq_ignore_ascii_case(c)));
                    if let Some((_, c)) = twice {
                        return Err(FormatError::new(
                            file,
                            line,
                            "a header line of different column names",
                            format!("{c:?} twice in {:?}", rec.join(",")),
                        ));
                    }
                    table = Some(Table {
                        file: file.to_string(),
                        columns,
                        header_line: line,
                        rows: Vec::new(),
                    })
                }
                Some(t) => {
                    if rec.len() != t.columns.len() {
                        return Err(FormatError::new(
                            file,
                            line,
                            format!("{} values ({})", t.columns.len(), t.columns.join(",")),
                            format!("{} values", rec.len()),
                        ));
                    }
                    let mut values = Vec::with_capacity(rec.len());
                    for (k, v) in rec.iter().enumerate() {
                        match v.parse::<f64>() {
                            Ok(x) if x.is_finite() => values.push(x),
                            _ => {
                                return Err(FormatError::new(
                                    file,
                                    line,
                                    format!("a finite number in column {}", t.columns[k]),
                                    format!("{v:?}"),
                                ))
                            }
                        }
                    }
                    t.rows.push(Row { line, values });
                }
            }
        }
        // no header: an empty file, or one of blank and `#` lines only (named after its last)
        table.ok_or_else(|| {
            let lines = text.lines().count();
            let found = if lines == 0 {
                "an empty file"
            } else {
                "end of file (only blank and # lines)"
            };
            FormatError::new(file, lines.max(1), "a header line of column names", found)
        })
    }

    /// Refuses a table without data rows (a header alone): `what` names the rows expected.
    pub fn need_rows(&self, what: &str) -> std::result::Result<(), FormatError> {
        if self.rows.is_empty() {
            return Err(FormatError::new(
                &self.file,
                self.header_line,
                format!("rows of {what} after the header"),
                "the header alone",
            ));
        }
        Ok(())
    }

    /// The index of the first column named like one of `names` (case-insensitive).
    pub fn column(&self, names: &[&str]) -> Option<usize> {
        names
            .iter()
            .find_map(|n| self.columns.iter().position(|c| c.eq_ignore_ascii_case(n)))
    }

    /// Like [`Table::column`], an error naming the file and its header when missing.
    pub fn need(&self, names: &[&str], what: &str) -> std::result::Result<usize, FormatError> {
        self.column(names).ok_or_else(|| {
            FormatError::new(
                &self.file,
                self.header_line,
                format!("a column {} ({what})", names.join(" or ")),
                format!("header {:?}", self.columns.join(",")),
            )
        })
    }
}

/// A number as the CSV files write it: nine significant digits, shortest form.
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() {
            "0".into()
        } else {
            format!("{v}")
        };
    }
    let r: f64 = format!("{v:.8e}").parse().unwrap_or(v);
    format!("{r}")
}

/// A number for a message, as a person would write it: `1e-12`, not `0.000000000001`.
pub fn short(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// One CSV line of numbers.
pub fn line(values: &[f64]) -> String {
    let mut s = values.iter().map(|&v| num(v)).collect::<Vec<_>>().join(",");
    s.push('\n');
    s
}

/// Writes `text` to `out` (via a temporary file and a rename) or, without `out`, to stdout.
pub fn emit(out: Option<&Path>, text: &str) -> Result<()> {
    match out {
        Some(p) => legacy_format::atomic::write_atomic(p, text.as_bytes())
            .with_context(|| format!("{}: cannot write", p.display())),
        None => {
            let mut so = std::io::stdout().lock();
            match so.write_all(text.as_bytes()).and_then(|_| so.flush()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    bail!("<stdout>: cannot write: {e}")
                }
                _ => Ok(()),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_comments_header_and_rows() {
        let t = Table::parse("t.csv", "# source\n# more\nT,Z\n0.41,1.11\n 0.84 , 1.22\n").unwrap();
        assert_eq!(t.columns, ["T", "Z"]);
        assert_eq!(t.header_line, 3);
        assert_eq!(t.rows[1].values, [0.84, 1.22]);
        assert_eq!(t.rows[1].line, 5);
        assert_eq!(t.column(&["time", "t"]), Some(0));
    }

    #[test]
    fn errors_name_file_line_expected_found() {
        let e = Table::parse("r.csv", "time,x,h\n0,0.1,0.2\n0,0.1,abc\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv:3: a finite number in column h, found \"abc\""
        );
        let e = Table::parse("r.csv", "time,x,h\n0,0.1\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv:2: 3 values (time,x,h), found 2 values"
        );
        let e = Table::parse("r.csv", "1,2\n").unwrap_err();
        assert!(e.to_string().starts_with("r.csv:1: a header line"), "{e}");
        let e = Table::parse("r.csv", "").unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv:1: a header line of column names, found an empty file"
        );
        let e = Table::parse("r.csv", "# a note\n\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv:2: a header line of column names, found end of file (only blank and # lines)"
        );
    }

    #[test]
    fn message_numbers() {
        assert_eq!(short(1e-12), "1e-12");
        assert_eq!(short(1e-310), "1e-310");
        assert_eq!(short(0.01), "0.01");
        assert_eq!(short(-3.0), "-3");
        assert_eq!(short(2e20), "2e20");
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(0.1 + 0.2), "0.3");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-1.5e-7), "-0.00000015");
        assert_eq!(num(123456.789), "123456.789");
    }
}
