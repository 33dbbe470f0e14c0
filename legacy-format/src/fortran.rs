//! gfortran 12 numeric output, bit for bit: `Ew.d` (E16.8, E18.10), `ES13.7`, list-directed
//! INTEGER / REAL(4) / REAL(8) items and records, and the small integer edit descriptors.
//!
//! The digit generation is the exact binary value rounded to the required number of significant
//! digits, ties to even (what glibc's printf gives gfortran, and what Rust's `{:e}` gives us).
//! The rules are those of gfortran 12's run-time library (libgfortran, `write_float`), checked
//! against strings it wrote (the tests below).

use std::fmt::LowerExp;
use std::str::FromStr;

fn rjust(s: &str, w: usize) -> String {
    if s.len() >= w {
        s.to_string()
    } else {
        format!("{}{}", " ".repeat(w - s.len()), s)
    }
}

/// `n` significant digits (ties-to-even on the exact value) and the decimal exponent of the
/// d.ddd form of |x|, in `x`'s own precision; `x` finite and nonzero.
fn sig(x: impl LowerExp, n: usize) -> (String, i32) {
    let s = format!("{:.*e}", n - 1, x);
    let (m, e) = s.trim_start_matches('-').split_once('e').unwrap();
    (m.replace('.', ""), e.parse().unwrap())
}

/// The digits and exponent of [`sig`], or no digits and 0 for a zero.
fn sig_or_zero<T: Into<f64> + LowerExp + Copy>(x: T, n: usize) -> (String, i32) {
    if x.into() == 0.0 {
        (String::new(), 0)
    } else {
        sig(x, n)
    }
}

fn exp_str(e: i32, digits: usize, force_e: bool) -> String {
    let sg = if e < 0 { '-' } else { '+' };
    if force_e || e.abs() <= 99 {
        format!("E{}{:0w$}", sg, e.abs(), w = digits)
    } else {
        format!("{}{:03}", sg, e.abs())
    }
}

/// One number's `{:e}` text, on the stack.
struct Digits {
    buf: [u8; 48],
    len: usize,
}

impl std::fmt::Write for Digits {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let end = self.len + s.len();
        let dst = self.buf.get_mut(self.len..end).ok_or(std::fmt::Error)?;
        dst.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

fn non_finite(x: f64, w: usize) -> String {
    let s = if x.is_nan() {
        "NaN"
    } else if x > 0.0 {
        "Infinity"
    } else {
        "-Infinity"
    };
    rjust(s, w)
}

/// Appends `Ew.d` of a REAL(4) or a DOUBLE PRECISION to `out`: `0.` and the `d` significant
/// digits (the exact value rounded, ties to even), then `E+nn` (or `+nnn` past 99), right
/// justified in `w` columns, `*` filled where it does not fit; a zero is `0.000…E+00`.
/// Written without a heap allocation: the particle files hold millions of such fields.
fn push_e_w_d<T: Into<f64> + LowerExp + Copy>(out: &mut String, x: T, w: usize, d: usize) {
    use std::fmt::Write;
    let xf: f64 = x.into();
    if !xf.is_finite() {
        out.push_str(&non_finite(xf, w));
        return;
    }
    let neg = xf.is_sign_negative();
    let mut t = Digits {
        buf: [0; 48],
        len: 0,
    };
    // `d.ddde±x` (d digits in all): the digits and the exponent of the d.ddd form
    let e10 = if xf == 0.0 || d == 0 || d > 40 || write!(t, "{:.*e}", d - 1, x).is_err() {
        None
    } else {
        let txt = &t.buf[..t.len];
        let at = txt.iter().position(|&c| c == b'e').unwrap_or(txt.len());
        std::str::from_utf8(&txt[at + 1..])
            .ok()
            .and_then(|e| e.parse::<i32>().ok())
            .map(|e| (at, e))
    };
    let e = e10.map_or(0, |(_, e)| e + 1);
    let len = neg as usize + 2 + d + 4;
    if len > w {
        out.extend(std::iter::repeat_n('*', w));
        return;
    }
    out.extend(std::iter::repeat_n(' ', w - len));
    out.push_str(if neg { "-0." } else { "0." });
    match e10 {
        Some((at, _)) => {
            let digits = t.buf[..at].iter().filter(|c| c.is_ascii_digit());
            out.extend(digits.map(|&c| c as char));
        }
        None => out.extend(std::iter::repeat_n('0', d)),
    }
    let a = e.unsigned_abs();
    out.push_str(match (e < 0, a <= 99) {
        (true, true) => "E-",
        (false, true) => "E+",
        (true, false) => "-",
        (false, false) => "+",
    });
    if a > 99 {
        out.push(char::from(b'0' + (a / 100 % 10) as u8));
    }
    out.push(char::from(b'0' + (a / 10 % 10) as u8));
    out.push(char::from(b'0' + (a % 10) as u8));
}

/// `Ew.d` of a REAL(4) or a DOUBLE PRECISION.
fn e_w_d<T: Into<f64> + LowerExp + Copy>(x: T, w: usize, d: usize) -> String {
    let mut s = String::with_capacity(w);
    push_e_w_d(&mut s, x, w, d);
    s
}

/// Appends `E16.8` of a REAL(4) to `out` (the same text as [`e16_8_f32`]).
pub fn push_e16_8_f32(out: &mut String, x: f32) {
    push_e_w_d(out, x, 16, 8)
}

/// `E16.8` of a REAL(4).
pub fn e16_8_f32(x: f32) -> String {
    e_w_d(x, 16, 8)
}

/// `E16.8` of a DOUBLE PRECISION.
pub fn e16_8_f64(x: f64) -> String {
    e_w_d(x, 16, 8)
}

/// `E18.10` of a DOUBLE PRECISION.
pub fn e18_10_f64(x: f64) -> String {
    e_w_d(x, 18, 10)
}

/// `ES13.7` (INDAT's dx, dy, dz). Pass `f64::from(f32)` for a REAL(4): the exact value is the same.
pub fn es13_7(x: f64) -> String {
    if !x.is_finite() {
        return non_finite(x, 13);
    }
    let (m, e) = if x == 0.0 {
        ("0".repeat(8), 0)
    } else {
        sig(x, 8)
    };
    let body = format!(
        "{}{}.{}{}",
        if x.is_sign_negative() { "-" } else { "" },
        &m[..1],
        &m[1..],
        exp_str(e, 2, false)
    );
    if body.len() > 13 {
        "*".repeat(13)
    } else {
        rjust(&body, 13)
    }
}

fn list_g(neg: bool, zero: bool, m: String, e: i32, d: usize, ew: usize) -> String {
    let w = d + 5 + ew;
    let sign = if neg { "-" } else { "" };
    let (m, e) = if zero { ("0".repeat(d), 0) } else { (m, e) };
    if e >= -1 && e < d as i32 {
        let body = if e == -1 {
            format!("{}0.{}", sign, m)
        } else {
            let k = (e + 1) as usize;
            format!("{}{}.{}", sign, &m[..k], &m[k..])
        };
        format!("{}{}", rjust(&body, w - (ew + 2)), " ".repeat(ew + 2))
    } else {
        rjust(
            &format!("{}{}.{}{}", sign, &m[..1], &m[1..], exp_str(e, ew, true)),
            w,
        )
    }
}

/// A list-directed REAL item field of `d` significant digits and an `ew`-digit exponent
/// (`d + 5 + ew` characters, without the separator blank).
fn list_real<T: Into<f64> + LowerExp + Copy>(x: T, d: usize, ew: usize) -> String {
    let xf: f64 = x.into();
    if !xf.is_finite() {
        return non_finite(xf, d + 5 + ew);
    }
    let (m, e) = sig_or_zero(x, d);
    list_g(xf.is_sign_negative(), xf == 0.0, m, e, d, ew)
}

/// List-directed REAL(4) item field (16 characters, without the separator blank).
pub fn list_r4(x: f32) -> String {
    x.list_item()
}

/// List-directed REAL(8) item field (25 characters, without the separator blank).
pub fn list_r8(x: f64) -> String {
    x.list_item()
}

/// List-directed INTEGER(4) item field (11 characters, without the separator blank).
pub fn list_i4(n: i32) -> String {
    rjust(&n.to_string(), 11)
}

/// `Iw` edit descriptor: right-justified, `*` filled on overflow.
pub fn i_w(n: i64, w: usize) -> String {
    let s = n.to_string();
    if s.len() > w {
        "*".repeat(w)
    } else {
        rjust(&s, w)
    }
}

/// `Iw.m` with w == m (as `I4.4` in PART file names): zero padded, `*` filled on overflow.
pub fn i_w_zero(n: i64, w: usize) -> String {
    if n < 0 {
        let s = format!("-{:0w$}", -n, w = w);
        return if s.len() > w { "*".repeat(w) } else { s };
    }
    let s = format!("{:0w$}", n, w = w);
    if s.len() > w {
        "*".repeat(w)
    } else {
        s
    }
}

/// `Fw.d` for a REAL(4) (as `F5.2`): exact value rounded to `d` decimals, ties to even.
pub fn f_w_d(x: f32, w: usize, d: usize) -> String {
    let s = format!("{:.*}", d, x);
    let s = if let Some(rest) = s.strip_prefix("0.") {
        if w > d + 1 {
            format!("0.{rest}")
        } else {
            format!(".{rest}")
        }
    } else {
        s
    };
    if s.len() > w {
        "*".repeat(w)
    } else {
        rjust(&s, w)
    }
}

/// One item of a list-directed WRITE.
#[derive(Debug, Clone, Copy)]
pub enum Item<'a> {
    /// INTEGER(4)
    I(i32),
    /// REAL(4)
    R4(f32),
    /// REAL(8)
    R8(f64),
    /// CHARACTER, written verbatim at its declared length
    S(&'a str),
}

/// A list-directed record (one `WRITE(u,*)`), without the trailing newline.
///
/// The first item is preceded by one blank; every later item too, except a character item that
/// directly follows another character item.
pub fn list_record(items: &[Item]) -> String {
    let mut out = String::with_capacity(items.len() * 17 + 1);
    let mut prev_str = false;
    for (k, it) in items.iter().enumerate() {
        let is_str = matches!(it, Item::S(_));
        if k == 0 || !(is_str && prev_str) {
            out.push(' ');
        }
        match *it {
            Item::I(n) => out.push_str(&list_i4(n)),
            Item::R4(x) => out.push_str(&list_r4(x)),
            Item::R8(x) => out.push_str(&list_r8(x)),
            Item::S(s) => out.push_str(s),
        }
        prev_str = is_str;
    }
    out
}

/// A list-directed record followed by `\n`, appended to `buf`.
pub fn push_list_line(buf: &mut String, items: &[Item]) {
    buf.push_str(&list_record(items));
    buf.push('\n');
}

/// A CHARACTER*n value: `s` padded with blanks (or cut) to `n` characters.
pub fn char_n(s: &str, n: usize) -> String {
    let mut t: String = s.chars().take(n).collect();
    while t.len() < n {
        t.push(' ');
    }
    t
}

/// A REAL kind as the legacy files see it: REAL(4) or REAL(8).
pub trait FortranReal:
    Copy + Send + Sync + 'static + std::fmt::Debug + PartialEq + Into<f64> + LowerExp + FromStr
{
    /// Significant digits of a list-directed item field.
    const LIST_DIGITS: usize;
    /// Exponent digits of a list-directed item field.
    const LIST_EXP_DIGITS: usize;
    /// `E16.8` field.
    fn e16_8(self) -> String {
        e_w_d(self, 16, 8)
    }
    /// `E16.8` field, appended to `out`.
    fn push_e16_8(self, out: &mut String) {
        push_e_w_d(out, self, 16, 8)
    }
    /// List-directed item field.
    fn list_item(self) -> String {
        list_real(self, Self::LIST_DIGITS, Self::LIST_EXP_DIGITS)
    }
    /// As a list-directed [`Item`].
    fn item<'a>(self) -> Item<'a>;
    /// Correctly rounded conversion of a decimal text field.
    fn parse_field(s: &str) -> Option<Self> {
        crate::listread::parse_real_f64_text(s).and_then(|t| t.parse::<Self>().ok())
    }
}

impl FortranReal for f32 {
    const LIST_DIGITS: usize = 9;
    const LIST_EXP_DIGITS: usize = 2;
    fn item<'a>(self) -> Item<'a> {
        Item::R4(self)
    }
}

impl FortranReal for f64 {
    const LIST_DIGITS: usize = 17;
    const LIST_EXP_DIGITS: usize = 3;
    fn item<'a>(self) -> Item<'a> {
        Item::R8(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observed_strings() {
        // strings gfortran 12 wrote for these values
        assert_eq!(list_record(&[Item::R4(0.0)]), "   0.00000000    ");
        assert_eq!(list_record(&[Item::R4(280_285.72)]), "   280285.719    ");
        assert_eq!(e16_8_f32(-0.0), " -0.00000000E+00");
        assert_eq!(e16_8_f64(1e100), "  0.10000000+101");
        assert_eq!(es13_7(-1.0), "*************");
        assert_eq!(
            list_record(&[Item::I(1), Item::I(2)]),
            "           1           2"
        );
    }

    /// `Ew.d` as the rule says it, with `format!` at every step: the reference for the
    /// allocation-free writer.
    fn e_w_d_reference<T: Into<f64> + LowerExp + Copy>(v: T, w: usize, d: usize) -> String {
        let x: f64 = v.into();
        if !x.is_finite() {
            return non_finite(x, w);
        }
        let (m, e) = if x == 0.0 {
            ("0".repeat(d), 0)
        } else {
            let (m, e) = sig(v, d);
            (m, e + 1)
        };
        let sg = if e < 0 { '-' } else { '+' };
        let exp = if e.abs() <= 99 {
            format!("E{sg}{:02}", e.abs())
        } else {
            format!("{sg}{:03}", e.abs())
        };
        let neg = if x.is_sign_negative() { "-" } else { "" };
        let body = format!("{neg}0.{m}{exp}");
        if body.len() > w {
            "*".repeat(w)
        } else {
            format!("{body:>w$}")
        }
    }

    #[test]
    fn e_w_d_matches_the_rule_on_every_kind_of_value() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            state
        };
        let mut f32s: Vec<f32> = vec![0.0, -0.0, 1.0, -1.0, 0.5, 0.999_999_9, 1e-45];
        // ties at the ninth digit (1234567.25 and the like), which round to the even digit
        f32s.extend((4_938_000..4_938_400).map(|n| n as f32 / 4.0));
        f32s.extend([
            f32::MAX,
            f32::MIN_POSITIVE,
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
        ]);
        f32s.extend((0..200_000).map(|_| f32::from_bits((next() >> 32) as u32)));
        for x in f32s {
            let want = e_w_d_reference(x, 16, 8);
            assert_eq!(e16_8_f32(x), want, "{x:e}");
            let mut s = String::from("|");
            push_e16_8_f32(&mut s, x);
            assert_eq!(&s[1..], want);
        }
        let mut f64s: Vec<f64> = vec![1e100, -1e-100, 1e300, 5e-324, f64::MAX];
        f64s.extend((0..100_000).map(|_| f64::from_bits(next())));
        for x in f64s {
            assert_eq!(e16_8_f64(x), e_w_d_reference(x, 16, 8), "{x:e}");
            let want = e_w_d_reference(x, 18, 10);
            assert_eq!(e18_10_f64(x), want, "{x:e}");
        }
    }
}
