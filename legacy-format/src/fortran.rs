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

/// Appends `E16.8` of a REAL(4) to `out` (the same text as [`e16_8_f32`]). Most values take
/// `e16_8_digits_f32`'s arithmetic path; zeros, non-finite values and the rare values whose
/// ninth digit lies within 1e-6 of a tie take Rust's exact `{:e}`.
pub fn push_e16_8_f32(out: &mut String, x: f32) {
    let Some((digits, e)) = e16_8_digits_f32(x) else {
        return push_e_w_d(out, x, 16, 8);
    };
    // `  0.ddddddddE+ee` or ` -0.ddddddddE-ee`, 16 characters: -44 <= e <= 39 for a REAL(4)
    let mut b = *b"  0.00000000E+00";
    let mut d = digits;
    for c in b[4..12].iter_mut().rev() {
        *c = b'0' + (d % 10) as u8;
        d /= 10;
    }
    if x < 0.0 {
        b[1] = b'-';
    }
    if e < 0 {
        b[13] = b'-';
    }
    let a = e.unsigned_abs();
    (b[14], b[15]) = (b'0' + (a / 10) as u8, b'0' + (a % 10) as u8);
    out.push_str(std::str::from_utf8(&b).unwrap_or_default());
}

/// `10^n` for `n` in -52..=52 (the exponents a REAL(4) needs), each the nearest f64.
const POW10: [f64; 105] = [
    1e-52, 1e-51, 1e-50, 1e-49, 1e-48, 1e-47, 1e-46, 1e-45, 1e-44, 1e-43, 1e-42, 1e-41, 1e-40,
    1e-39, 1e-38, 1e-37, 1e-36, 1e-35, 1e-34, 1e-33, 1e-32, 1e-31, 1e-30, 1e-29, 1e-28, 1e-27,
    1e-26, 1e-25, 1e-24, 1e-23, 1e-22, 1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14,
    1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1,
    1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18,
    1e19, 1e20, 1e21, 1e22, 1e23, 1e24, 1e25, 1e26, 1e27, 1e28, 1e29, 1e30, 1e31, 1e32, 1e33, 1e34,
    1e35, 1e36, 1e37, 1e38, 1e39, 1e40, 1e41, 1e42, 1e43, 1e44, 1e45, 1e46, 1e47, 1e48, 1e49, 1e50,
    1e51, 1e52,
];

/// The eight digits (10,000,000 to 99,999,999) and the exponent of `x`'s `0.dddddddd E e`
/// form, rounded to nearest with ties to even as `{:.7e}` does, for a finite non-zero REAL(4);
/// `None` where this arithmetic cannot tell: zero, NaN, infinities, and a ninth digit within
/// 1e-6 of a tie. The REAL(4) is exact in f64, and `x * 10^(7-k)` (below 1e8) is computed with
/// a relative error under 3e-16 (the power's rounding and the product's), an absolute one
/// under 3e-8: far inside the 1e-6 margin, so outside it the rounded integer is the exact one.
fn e16_8_digits_f32(x: f32) -> Option<(u32, i32)> {
    let v = f64::from(x).abs();
    if !(v.is_finite() && v > 0.0) {
        return None;
    }
    // floor(log10 v) is floor(e2 log10 2) or one more, e2 the binary exponent (78913 / 2^18
    // is log10 2 to 8e-7, exact enough for the |e2| <= 149 of a REAL(4); one step below
    // corrects either way)
    let e2 = ((v.to_bits() >> 52) as i32) - 1023;
    let mut k = (e2 * 78913) >> 18;
    let scaled = |k: i32| v * POW10[(7 - k + 52).clamp(0, 104) as usize];
    let mut s = scaled(k);
    if s >= 1e8 {
        k += 1;
        s = scaled(k);
    } else if s < 1e7 {
        k -= 1;
        s = scaled(k);
    }
    if !(1e7..1e8).contains(&s) {
        return None;
    }
    // the truncation is the floor (s is positive), without a call to libm's floor
    let f = s as u32;
    let frac = s - f64::from(f);
    if (frac - 0.5).abs() < 1e-6 {
        return None;
    }
    let mut r = f + (frac > 0.5) as u32;
    if r == 100_000_000 {
        r = 10_000_000;
        k += 1;
    }
    Some((r, k + 1))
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
    /// [`FortranReal::parse_field`], or a non-finite value in one of the spellings gfortran's
    /// formatted READ takes ([`non_finite_text`]). For the files a run writes, never for its
    /// inputs.
    fn parse_field_or_non_finite(s: &str) -> Option<Self> {
        Self::parse_field(s).or_else(|| non_finite_text(s).and_then(|t| t.parse::<Self>().ok()))
    }
}

/// A non-finite value as gfortran writes it into a numeric field, or as its formatted READ
/// takes it, normalised to the text Rust's `parse` takes (`NaN`, `inf`, `-inf`); `None` for
/// anything else. gfortran 12 writes `NaN` (never signed), `Infinity` and `-Infinity`, right
/// justified, in fields of 9 columns or more (`E16.8`, `E18.10`, `ES13.7`, list-directed
/// items); `Inf` / `-Inf` (and `+Inf` with a sign asked for) in narrower ones. Its READ also
/// takes either case, a sign on any of them, and `NaN(…)` with a payload of letters and
/// digits.
pub fn non_finite_text(s: &str) -> Option<&'static str> {
    let t = s.trim_matches(' ');
    let (neg, body) = match t.as_bytes().first()? {
        b'-' => (true, &t[1..]),
        b'+' => (false, &t[1..]),
        _ => (false, t),
    };
    let lower = body.to_ascii_lowercase();
    if lower == "inf" || lower == "infinity" {
        return Some(if neg { "-inf" } else { "inf" });
    }
    let payload = lower.strip_prefix("nan")?;
    let ok = payload.is_empty()
        || payload
            .strip_prefix('(')
            .and_then(|p| p.strip_suffix(')'))
            .is_some_and(|p| p.bytes().all(|c| c.is_ascii_alphanumeric()));
    ok.then_some("NaN")
}

impl FortranReal for f32 {
    const LIST_DIGITS: usize = 9;
    const LIST_EXP_DIGITS: usize = 2;
    fn push_e16_8(self, out: &mut String) {
        push_e16_8_f32(out, self)
    }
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

    #[test]
    fn non_finite_spellings_read_only_where_asked() {
        // the fields gfortran 12 wrote for 0/0, 1/0 and -1/0 in E16.8, E18.10, ES13.7, E5.1
        // and list-directed REAL(4) and REAL(8) items
        for (field, want) in [
            ("             NaN", "NaN"),
            ("        Infinity", "inf"),
            ("       -Infinity", "-inf"),
            ("               NaN", "NaN"),
            ("         -Infinity", "-inf"),
            ("     Infinity", "inf"),
            ("  Inf", "inf"),
            (" -Inf", "-inf"),
            ("                      NaN", "NaN"),
            // what its formatted READ also takes
            ("nan", "NaN"),
            ("-NaN", "NaN"),
            ("+inf", "inf"),
            ("INFINITY", "inf"),
            ("-iNf", "-inf"),
            ("   NaN(123)", "NaN"),
            ("NaN()", "NaN"),
        ] {
            assert_eq!(non_finite_text(field), Some(want), "{field:?}");
        }
        for field in [
            "",
            "  ",
            "infinite",
            "Infinityx",
            "in",
            "NaN(1",
            "NaN 1",
            "1.0",
        ] {
            assert_eq!(non_finite_text(field), None, "{field:?}");
        }
        assert!(f32::parse_field_or_non_finite("             NaN")
            .unwrap()
            .is_nan());
        assert_eq!(
            f64::parse_field_or_non_finite("       -Infinity"),
            Some(f64::NEG_INFINITY)
        );
        assert_eq!(
            f32::parse_field_or_non_finite("  0.15000000E+01"),
            Some(1.5)
        );
        assert_eq!(f32::parse_field_or_non_finite("  0.1500000xE+01"), None);
        // the readers of inputs keep refusing them
        for field in ["NaN", "Infinity", "-Infinity", "Inf", "nan"] {
            assert_eq!(f32::parse_field(field), None, "{field:?}");
            assert_eq!(f64::parse_field(field), None, "{field:?}");
        }
    }

    #[test]
    fn non_finite_values_are_written_as_gfortran_writes_them() {
        assert_eq!(e16_8_f32(f32::NAN), "             NaN");
        assert_eq!(e16_8_f32(f32::INFINITY), "        Infinity");
        assert_eq!(e16_8_f64(f64::NEG_INFINITY), "       -Infinity");
        assert_eq!(e18_10_f64(f64::NAN), "               NaN");
        assert_eq!(es13_7(f64::INFINITY), "     Infinity");
        assert_eq!(list_r4(f32::NEG_INFINITY), "       -Infinity");
        assert_eq!(list_r8(f64::NAN), "                      NaN");
    }

    #[test]
    fn the_arithmetic_path_takes_ordinary_values_and_leaves_ties() {
        assert_eq!(e16_8_digits_f32(1.5), Some((15_000_000, 1)));
        assert_eq!(e16_8_digits_f32(-0.012_345_678), Some((12_345_678, -1)));
        assert_eq!(e16_8_digits_f32(1e-45), Some((14_012_985, -44)));
        // 1.00390625: the ninth digit an exact tie, left to the exact path
        assert_eq!(e16_8_digits_f32(257.0 / 256.0), None);
        assert_eq!(e16_8_digits_f32(0.0), None);
        assert_eq!(e16_8_digits_f32(f32::NAN), None);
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
        // exact ninth-digit ties of the fractional kind (257/256 = 1.00390625 and the like),
        // every power of ten a REAL(4) reaches with its neighbours, and numbers that round up
        // to the next decade (9.99999995 and the like)
        f32s.extend((1..20_000).map(|n| (2 * n + 1) as f32 / 256.0));
        f32s.extend((1..20_000).map(|n| (2 * n + 1) as f32 / 2048.0));
        for k in -45..=38 {
            let p = 10f64.powi(k) as f32;
            let b = p.to_bits();
            f32s.extend((b.saturating_sub(3)..b + 4).map(f32::from_bits));
            let q = (10f64.powi(k) * 0.999_999_995) as f32;
            f32s.extend((q.to_bits().saturating_sub(3)..q.to_bits() + 4).map(f32::from_bits));
        }
        // a million more, every exponent alike
        f32s.extend((0..1_000_000).map(|_| f32::from_bits((next() >> 33) as u32)));
        f32s.extend((0..1_000_000).map(|_| -f32::from_bits((next() >> 33) as u32)));
        for x in f32s {
            let want = e_w_d_reference(x, 16, 8);
            assert_eq!(e16_8_f32(x), want, "{x:e}");
            let mut s = String::from("|");
            push_e16_8_f32(&mut s, x);
            assert_eq!(&s[1..], want, "{x:e}");
            let mut s = String::new();
            x.push_e16_8(&mut s);
            assert_eq!(s, want, "{x:e}");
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
