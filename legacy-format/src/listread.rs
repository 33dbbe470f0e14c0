//! Fortran list-directed READ: one READ starts on a new record and takes as many values as its
//! list needs, separated by blanks, tabs and/or commas; what is left of the last line it touched
//! is skipped (so text after the numbers is a comment).

use crate::error::{FormatError, Result};
use nom::{
    branch::alt,
    bytes::complete::{take_till1, take_while},
    character::complete::char,
    combinator::{opt, recognize},
    sequence::{delimited, pair},
    IResult,
};

/// One value token of a list-directed record, with the line it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Token<'a> {
    pub text: &'a str,
    pub line: usize,
}

fn sep(i: &str) -> IResult<&str, &str> {
    take_while(|c: char| c == ' ' || c == '\t' || c == '\r')(i)
}

fn value(i: &str) -> IResult<&str, &str> {
    alt((
        recognize(delimited(char('\''), take_while(|c| c != '\''), char('\''))),
        recognize(delimited(char('"'), take_while(|c| c != '"'), char('"'))),
        take_till1(|c: char| c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '/'),
    ))(i)
}

/// Split one line into list-directed value tokens (up to a `/`, which ends the READ).
/// Returns the tokens and whether a slash terminated the list. A null value (a comma that
/// opens the line or follows another value separator: `1,,2`, `,2`) is an empty token: Fortran
/// leaves its variable as it was, which no reader here can stand for, so it is refused as a
/// value (see [`found_value`]).
pub fn split_values(line: &str) -> (Vec<&str>, bool) {
    let (vals, slash, _) = split_values_after(line, false);
    (vals, slash)
}

/// [`split_values`] of a line a READ continues onto. With `after_value`, the line before ended
/// right after a value (no comma after it): the end of a record counts as a blank, and blanks
/// around one comma are one separator, so a comma opening this line is that value's separator,
/// not a null value (gfortran reads `1.0` then `,2.0,3.0` as 1, 2, 3, and `1.0,` then `,2.0` as
/// 1, null, 2). Also returns whether this line ends right after a value (a blank line keeps
/// `after_value`).
fn split_values_after(line: &str, after_value: bool) -> (Vec<&str>, bool, bool) {
    let mut out = Vec::new();
    let mut rest = line;
    let mut pending = after_value;
    loop {
        let (r, _) = sep(rest).unwrap_or((rest, ""));
        rest = r;
        if rest.is_empty() {
            return (out, false, pending);
        }
        if let Some(r) = rest.strip_prefix('/') {
            let _ = r;
            return (out, true, false);
        }
        if let Some(r) = rest.strip_prefix(',') {
            // the separator of the value before; otherwise (a value's own comma was taken with
            // it) a comma here stands for a null value
            if !pending {
                out.push(&rest[..0]);
            }
            pending = false;
            rest = r;
            continue;
        }
        match value(rest) {
            Ok((r, v)) => {
                out.push(v);
                let (r2, _) = sep(r).unwrap_or((r, ""));
                let r3: IResult<&str, Option<char>> = opt(char(','))(r2);
                pending = matches!(r3, Ok((_, None)));
                rest = r3.map(|(r, _)| r).unwrap_or(r2);
            }
            Err(_) => return (out, false, false),
        }
    }
}

/// Normalise a Fortran real literal (`1`, `1.`, `.5`, `1.0e-6`, `1.0d-3`, `1+5`) into text Rust's
/// correctly rounded `parse` accepts. `None` if it is not a number.
pub fn parse_real_f64_text(s: &str) -> Option<String> {
    let s = s.trim();
    if s.is_empty() {
        return None;
    }
    let t: String = s
        .chars()
        .map(|c| match c {
            'd' | 'D' | 'q' | 'Q' => 'e',
            c => c,
        })
        .collect();
    fn num(x: &str) -> IResult<&str, &str> {
        recognize(pair(
            opt(alt((char('+'), char('-')))),
            alt((
                recognize(pair(
                    take_while(|c: char| c.is_ascii_digit()),
                    pair(char('.'), take_while(|c: char| c.is_ascii_digit())),
                )),
                take_while(|c: char| c.is_ascii_digit()),
            )),
        ))(x)
    }
    let (rest, mant) = num(&t).ok()?;
    if mant
        .trim_start_matches(['+', '-'])
        .trim_start_matches('.')
        .is_empty()
        || mant.trim_start_matches(['+', '-']) == "."
    {
        return None;
    }
    let exp = if rest.is_empty() {
        String::new()
    } else {
        let r = rest.strip_prefix(['e', 'E']).unwrap_or(rest);
        let ok = {
            let d = r.strip_prefix(['+', '-']).unwrap_or(r);
            !d.is_empty() && d.chars().all(|c| c.is_ascii_digit())
        };
        if !ok || (r.len() == rest.len() && !rest.starts_with(['+', '-'])) {
            return None;
        }
        format!("e{r}")
    };
    let mut m = mant.to_string();
    if m.ends_with('.') {
        m.push('0');
    }
    if let Some(p) = m.find('.') {
        if p == 0 || !m.as_bytes()[p - 1].is_ascii_digit() {
            m.insert(p, '0');
        }
    }
    Some(format!("{m}{exp}"))
}

/// How an error shows a value token `tok` that is not what was expected: quoted, or, for a
/// null value (an empty item between commas), in words.
pub fn found_value(tok: &str) -> String {
    if tok.is_empty() {
        "a null value (an empty item between commas)".to_string()
    } else {
        format!("{tok:?}")
    }
}

/// Reads a text file record by record, the way list-directed READs do.
pub struct ListReader<'a> {
    file: String,
    lines: Vec<&'a str>,
    /// index of the next unread line
    pos: usize,
}

impl<'a> ListReader<'a> {
    /// A reader of `text`, named `file` in its errors. A byte-order mark at the start (an
    /// editor on Windows writes one) is not part of the first value.
    pub fn new(file: impl Into<String>, text: &'a str) -> Self {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        ListReader {
            file: file.into(),
            lines: text.lines().collect(),
            pos: 0,
        }
    }

    /// The file name given at construction.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// 1-based number of the next line a READ would start on.
    pub fn next_line_no(&self) -> usize {
        self.pos + 1
    }

    /// True when no line is left.
    pub fn at_end(&self) -> bool {
        self.pos >= self.lines.len()
    }

    /// True when only blank lines (or none) are left.
    pub fn rest_is_blank(&self) -> bool {
        self.lines[self.pos.min(self.lines.len())..]
            .iter()
            .all(|l| l.trim().is_empty())
    }

    /// The raw text of 1-based line `n` (empty past the end).
    pub fn line_text(&self, n: usize) -> &'a str {
        self.lines.get(n.wrapping_sub(1)).copied().unwrap_or("")
    }

    /// One READ of `n` values. Fewer values on the line continue onto the next line(s), as
    /// Fortran does; a `/` ends the list early (the missing values are absent from the result).
    /// A repeat `r*c` stands for `r` values `c`.
    pub fn read(&mut self, n: usize, what: &str) -> Result<Vec<Token<'a>>> {
        let mut out = Vec::with_capacity(n.min(64));
        let start = self.pos + 1;
        // the last line read ended right after a value (see `split_values_after`)
        let mut after_value = false;
        while out.len() < n {
            let Some(line) = self.lines.get(self.pos) else {
                return Err(FormatError::new(
                    &self.file,
                    if out.is_empty() { start } else { self.pos },
                    what.to_string(),
                    "end of file",
                ));
            };
            let lineno = self.pos + 1;
            self.pos += 1;
            let (vals, slash, ends_after_value) = split_values_after(line, after_value);
            after_value = ends_after_value;
            for v in vals {
                let (r, text) = split_repeat(v).unwrap_or((1, v));
                let r = r.min(n - out.len());
                out.extend(std::iter::repeat_n(Token { text, line: lineno }, r));
            }
            if slash {
                break;
            }
        }
        Ok(out)
    }

    /// One READ of `n` values that must be satisfied by a single record: returns the line number
    /// and the value tokens of the next line, `r*c` repeats expanded, at most `n` of them (the
    /// rest of the record is skipped, as the READ skips it). Unlike [`ListReader::read`] it never
    /// carries on into the following line, so a short line can be reported as such by the caller.
    /// `what` names the prompt in the end-of-file error.
    pub fn record(&mut self, n: usize, what: &str) -> Result<(usize, Vec<&'a str>)> {
        let Some(line) = self.lines.get(self.pos) else {
            return Err(FormatError::new(
                &self.file,
                self.pos + 1,
                what.to_string(),
                "end of file",
            ));
        };
        self.pos += 1;
        let (vals, _slash) = split_values(line);
        let mut out = Vec::with_capacity(vals.len().min(n));
        for v in vals {
            // a repeat count is the file's text: only as many values as the READ takes
            let (r, c) = split_repeat(v).unwrap_or((1, v));
            out.extend(std::iter::repeat_n(c, r.min(n - out.len())));
        }
        Ok((self.pos, out))
    }

    /// The error for a token that is not what `what` expects.
    pub fn bad(&self, tok: &Token, what: &str) -> FormatError {
        FormatError::new(
            &self.file,
            tok.line,
            what.to_string(),
            found_value(tok.text),
        )
    }

    /// Reads one record of `n` integers.
    pub fn ints(&mut self, n: usize, what: &str) -> Result<Vec<i32>> {
        let toks = self.read(n, what)?;
        let mut v = Vec::with_capacity(n);
        for t in &toks {
            v.push(parse_int(t.text).ok_or_else(|| self.bad(t, what))?);
        }
        if v.len() < n {
            return Err(FormatError::new(&self.file, self.pos, what, "fewer values"));
        }
        Ok(v)
    }

    /// Reads one record of `n` reals, each rounded correctly to `T`.
    pub fn reals<T: crate::fortran::FortranReal>(
        &mut self,
        n: usize,
        what: &str,
    ) -> Result<Vec<T>> {
        let toks = self.read(n, what)?;
        let mut v = Vec::with_capacity(n);
        for t in &toks {
            v.push(T::parse_field(t.text).ok_or_else(|| self.bad(t, what))?);
        }
        if v.len() < n {
            return Err(FormatError::new(&self.file, self.pos, what, "fewer values"));
        }
        Ok(v)
    }

    pub fn int(&mut self, what: &str) -> Result<i32> {
        Ok(self.ints(1, what)?[0])
    }

    pub fn real<T: crate::fortran::FortranReal>(&mut self, what: &str) -> Result<T> {
        Ok(self.reals::<T>(1, what)?[0])
    }

    /// A character item read list-directed: up to the first blank, comma or slash (quotes removed).
    pub fn word(&mut self, what: &str) -> Result<String> {
        let t = self.read(1, what)?;
        // a record ended by `/` before any value leaves nothing to read
        let Some(tok) = t.first() else {
            return Err(FormatError::new(
                &self.file,
                self.pos,
                what,
                "\"/\" before any value",
            ));
        };
        if tok.text.is_empty() {
            return Err(self.bad(tok, what));
        }
        let s = tok.text;
        Ok(s.trim_matches(|c| c == '\'' || c == '"').to_string())
    }
}

/// A list-directed repeat `r*c` (r a positive integer, c a non-empty value): `Some((r, c))`.
/// A null repeat `r*` and anything else give `None` (the token is then taken as it stands).
pub fn split_repeat(tok: &str) -> Option<(usize, &str)> {
    if tok.starts_with(['\'', '"']) {
        return None;
    }
    let (r, c) = tok.split_once('*')?;
    if r.is_empty() || c.is_empty() || !r.chars().all(|ch| ch.is_ascii_digit()) {
        return None;
    }
    let r: usize = r.parse().ok()?;
    (r > 0).then_some((r, c))
}

/// How many values the value tokens `toks` of a record give: a repeat `r*c` counts `r`.
pub fn count_values(toks: &[&str]) -> usize {
    toks.iter()
        .map(|t| split_repeat(t).map_or(1, |(r, _)| r))
        .fold(0, usize::saturating_add)
}

/// A Fortran integer literal (optional sign, digits).
pub fn parse_int(s: &str) -> Option<i32> {
    let d = s.strip_prefix(['+', '-']).unwrap_or(s);
    if d.is_empty() || !d.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    s.strip_prefix('+').unwrap_or(s).parse().ok()
}

#[cfg(test)]
mod tests {

    use super::*;

    #[test]
    fn a_word_ended_by_a_slash_is_an_error() {
        let mut r = ListReader::new("wavemaker", " /\n");
        let e = r.word("paddle_fileName expects a file name").unwrap_err();
        assert_eq!(
            e.to_string(),
            "wavemaker:1: paddle_fileName expects a file name, found \"/\" before any value"
        );
    }

    #[test]
    fn literals() {
        assert_eq!(parse_real_f64_text("1").as_deref(), Some("1"));
        assert_eq!(parse_real_f64_text("1.").as_deref(), Some("1.0"));
        assert_eq!(parse_real_f64_text(".5").as_deref(), Some("0.5"));
        assert_eq!(parse_real_f64_text("-.5").as_deref(), Some("-0.5"));
        assert_eq!(parse_real_f64_text("1.0d-3").as_deref(), Some("1.0e-3"));
        assert_eq!(parse_real_f64_text("1.0e-6").as_deref(), Some("1.0e-6"));
        assert_eq!(parse_real_f64_text("abc"), None);
        assert_eq!(parse_real_f64_text("."), None);
        assert_eq!(parse_int("12"), Some(12));
        assert_eq!(parse_int("1.0"), None);
    }

    #[test]
    fn one_record_per_read() {
        let text = "1,2 3\tcomment, more\n\n4\n  2*0.5 , 7 / 8\n'a b.dat' x\nlast";
        let mut r = ListReader::new("t", text);
        assert_eq!(
            r.record(9, "a").unwrap(),
            (1, vec!["1", "2", "3", "comment", "more"])
        );
        assert_eq!(r.record(1, "b").unwrap(), (2, vec![]));
        assert_eq!(r.record(1, "c").unwrap(), (3, vec!["4"]));
        assert_eq!(r.record(3, "d").unwrap(), (4, vec!["0.5", "0.5", "7"]));
        assert_eq!(r.record(2, "e").unwrap(), (5, vec!["'a b.dat'", "x"]));
        assert_eq!(r.record(1, "f").unwrap(), (6, vec!["last"]));
        let e = r.record(1, "\"g\" expects an integer").unwrap_err();
        assert_eq!(
            e.to_string(),
            "t:7: \"g\" expects an integer, found end of file"
        );
    }

    #[test]
    fn null_values_are_empty_tokens() {
        assert_eq!(split_values("1,,2").0, vec!["1", "", "2"]);
        assert_eq!(split_values(" , 2").0, vec!["", "2"]);
        assert_eq!(split_values("1 , , 2 ,").0, vec!["1", "", "2"]);
        assert_eq!(split_values("1, 2,").0, vec!["1", "2"]);
        assert_eq!(
            split_values("1 2 comment, more").0,
            vec!["1", "2", "comment", "more"]
        );
        let mut r = ListReader::new("INDAT", "0.5,,1\n");
        let e = r.reals::<f32>(3, "vlx, vlz expects 3 reals").unwrap_err();
        assert_eq!(
            e.to_string(),
            "INDAT:1: vlx, vlz expects 3 reals, found a null value (an empty item between commas)"
        );
        let mut r = ListReader::new("wavemaker", ",x.dat\n");
        assert!(r.word("a file name").is_err());
    }

    /// A READ that continues onto the next line: a comma opening it after a value is that
    /// value's separator; after a value's own comma, a null value (as gfortran reads them).
    #[test]
    fn a_comma_opening_a_continued_line_separates_the_value_before() {
        let mut r = ListReader::new("t", "1.0\n,2.0,3.0\n");
        assert_eq!(r.reals::<f32>(3, "a, b, c").unwrap(), vec![1.0, 2.0, 3.0]);
        let mut r = ListReader::new("t", "1.0\n\n  , 2.0\n3.0\n");
        assert_eq!(r.reals::<f32>(3, "a, b, c").unwrap(), vec![1.0, 2.0, 3.0]);
        let mut r = ListReader::new("t", "1.0 ,\n,2.0,3.0\n");
        let e = r.reals::<f32>(3, "a, b, c expects 3 reals").unwrap_err();
        assert_eq!(
            e.to_string(),
            "t:2: a, b, c expects 3 reals, found a null value (an empty item between commas)"
        );
        // the first line of a READ: a comma opening it is a null value
        let mut r = ListReader::new("t", ",1.0,2.0\n");
        assert!(r.reals::<f32>(2, "a, b").is_err());
    }

    #[test]
    fn a_repeat_gives_only_the_values_the_read_takes() {
        // a count far beyond the line's needs (it once allocated them all and aborted)
        let mut r = ListReader::new("t", "99999999999*0.03 comment\n2*1 2*2\n");
        assert_eq!(r.record(2, "dx,dz").unwrap(), (1, vec!["0.03", "0.03"]));
        assert_eq!(r.reals::<f32>(3, "a, b, c").unwrap(), vec![1.0, 1.0, 2.0]);
        let mut r = ListReader::new("paddle", "0.0 2*0\n3*1.5 comment\n");
        assert_eq!(r.reals::<f32>(3, "t, x, u").unwrap(), vec![0.0, 0.0, 0.0]);
        assert_eq!(r.reals::<f32>(2, "t, x").unwrap(), vec![1.5, 1.5]);
        assert!(r.at_end());
    }

    #[test]
    fn repeats() {
        assert_eq!(split_repeat("3*0"), Some((3, "0")));
        assert_eq!(split_repeat("2*1.5e-3"), Some((2, "1.5e-3")));
        assert_eq!(split_repeat("3*"), None);
        assert_eq!(split_repeat("0*1"), None);
        assert_eq!(split_repeat("a*1"), None);
        assert_eq!(split_repeat("'2*x'"), None);
        assert_eq!(count_values(&["2*0.01", "x"]), 3);
        assert_eq!(count_values(&["99999999999999999999*1"]), 1);
        assert_eq!(
            count_values(&[&format!("{}*1", usize::MAX), "2*0"]),
            usize::MAX
        );
    }

    #[test]
    fn reals_round_once_to_their_kind() {
        use crate::fortran::FortranReal;
        // just above the midpoint of 1 and the next f32: f32 rounds up directly, but the
        // nearest f64 is the midpoint itself, which would then tie to even (down)
        let t = "1.00000005960464477550";
        assert_eq!(f32::parse_field(t), Some(1.000_000_1));
        assert_eq!(t.parse::<f64>().unwrap() as f32, 1.0);
        assert_eq!(f64::parse_field("1.0d-3"), Some(1.0e-3));
        assert_eq!(f64::parse_field("1.0D-3"), Some(1.0e-3));
        assert_eq!(f32::parse_field("1."), Some(1.0));
        assert_eq!(f32::parse_field(".5"), Some(0.5));
        assert_eq!(f32::parse_field("-1.5E+2"), Some(-150.0));
        assert_eq!(f32::parse_field("0.0e-3"), Some(0.0));
        assert_eq!(f32::parse_field("1+5"), Some(1.0e5));
        assert_eq!(f32::parse_field("1e"), None);
        assert_eq!(f32::parse_field("e5"), None);
        assert_eq!(f32::parse_field("1.0.0"), None);
        assert_eq!(parse_int("+3"), Some(3));
        assert_eq!(parse_int("-0"), Some(0));
        assert_eq!(parse_int("3e0"), None);
        assert_eq!(parse_int("99999999999"), None);
    }

    #[test]
    fn records() {
        let mut r = ListReader::new("t", "4.0,4.0   vlx,vlz\n0.03\n0.03 more\n7 comment");
        assert_eq!(r.reals::<f32>(2, "vlx,vlz").unwrap(), vec![4.0, 4.0]);
        assert_eq!(r.reals::<f64>(2, "dx,dz").unwrap(), vec![0.03, 0.03]);
        assert_eq!(r.int("n").unwrap(), 7);
        assert!(r.int("n").is_err());
    }
}
