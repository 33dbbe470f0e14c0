//! IPART / PART_nnnn / EPART / DETPART: np records of `7E16.8`.

use crate::error::{FormatError, Result};
use crate::fortran::FortranReal;

/// One particle record: positions in the file's kind `K`, the rest REAL(4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartRecord<K> {
    pub x: K,
    pub z: K,
    pub u: f32,
    pub w: f32,
    pub rho: f32,
    pub p: f32,
    /// mass (or `Volrho` in a conservative Riemann run)
    pub m: f32,
}

/// Appends one `7E16.8` record and its newline.
pub fn push_record<K: FortranReal>(buf: &mut String, r: &PartRecord<K>) {
    r.x.push_e16_8(buf);
    r.z.push_e16_8(buf);
    for v in [r.u, r.w, r.rho, r.p, r.m] {
        crate::fortran::push_e16_8_f32(buf, v);
    }
    buf.push('\n');
}

/// The text of a whole particle file.
pub fn to_text<K: FortranReal>(recs: &[PartRecord<K>]) -> String {
    let mut s = String::with_capacity(recs.len() * 113);
    for r in recs {
        push_record(&mut s, r);
    }
    s
}

/// The names of a record's seven fields, in their order.
pub const FIELDS: [&str; 7] = ["x", "z", "u", "w", "rho", "p", "m"];

impl<K: FortranReal> PartRecord<K> {
    /// The seven fields in file order, as f64.
    pub fn values(&self) -> [f64; 7] {
        [
            self.x.into(),
            self.z.into(),
            self.u.into(),
            self.w.into(),
            self.rho.into(),
            self.p.into(),
            self.m.into(),
        ]
    }

    /// Whether both coordinates are finite.
    pub fn position_is_finite(&self) -> bool {
        self.x.into().is_finite() && self.z.into().is_finite()
    }

    /// The first field (0-based, [`FIELDS`] order) that is not finite.
    pub fn first_non_finite(&self) -> Option<usize> {
        self.values().iter().position(|v| !v.is_finite())
    }
}

/// The particles of a file that hold a non-finite value: how many, and the first of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonFinite {
    /// records with at least one non-finite field
    pub count: usize,
    /// the first such record's line (its particle number)
    pub line: usize,
    /// its first non-finite field (0-based, [`FIELDS`] order)
    pub field: usize,
    /// that field's value
    pub value: f64,
    /// whether the records counted are those with a non-finite x or z ([`NonFinite::position`])
    /// rather than those with any non-finite field
    pub position: bool,
}

impl NonFinite {
    /// The records of `recs` with a non-finite position (`position`) or any non-finite field.
    fn find<K: FortranReal>(recs: &[PartRecord<K>], position: bool) -> Option<NonFinite> {
        let bad = |r: &PartRecord<K>| {
            if position {
                !r.position_is_finite()
            } else {
                r.first_non_finite().is_some()
            }
        };
        let mut hit = recs.iter().enumerate().filter(|(_, r)| bad(r));
        let (i, r) = hit.next()?;
        let field = r.first_non_finite().unwrap_or(0);
        Some(NonFinite {
            count: 1 + hit.count(),
            line: i + 1,
            field,
            value: r.values()[field],
            position,
        })
    }

    /// The records with any non-finite field.
    pub fn any_field<K: FortranReal>(recs: &[PartRecord<K>]) -> Option<NonFinite> {
        Self::find(recs, false)
    }

    /// The records with a non-finite x or z.
    pub fn position<K: FortranReal>(recs: &[PartRecord<K>]) -> Option<NonFinite> {
        Self::find(recs, true)
    }
}

impl std::fmt::Display for NonFinite {
    /// `3 particles with a non-finite field (the first: line 12, field 5 rho = NaN)`, or
    /// `... with a non-finite position (...)`
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = crate::fortran::e16_8_f64(self.value);
        write!(
            f,
            "{} particle{} with a non-finite {} (the first: line {}, field {} {} = {})",
            self.count,
            if self.count == 1 { "" } else { "s" },
            if self.position { "position" } else { "field" },
            self.line,
            self.field + 1,
            FIELDS[self.field],
            v.trim()
        )
    }
}

fn field<T: FortranReal>(
    file: &str,
    lineno: usize,
    line: &str,
    k: usize,
    non_finite: bool,
) -> Result<T> {
    let a = k * 16;
    let txt = line.get(a..(a + 16).min(line.len())).unwrap_or("");
    let v = if non_finite {
        T::parse_field_or_non_finite(txt)
    } else {
        T::parse_field(txt)
    };
    v.ok_or_else(|| {
        FormatError::new(
            file,
            lineno,
            format!(
                "7E16.8 record: field {} (columns {}-{}) expects a real",
                k + 1,
                a + 1,
                a + 16
            ),
            format!("{:?}", txt),
        )
    })
}

/// Reads `np` records (formatted `7E16.8` input: each 16-column field converts to the nearest
/// value of its kind). Every field must be a finite number: this is the reader of a run's
/// input (IPART, or the PART file a restart starts from).
pub fn parse<K: FortranReal>(file: &str, text: &str, np: usize) -> Result<Vec<PartRecord<K>>> {
    parse_fields(file, text, np, false)
}

/// Reads `np` records of a file a run wrote (PART_nnnn, EPART, DETPART, or IPART looked at
/// afterwards) as [`parse`] does, but a field may also hold a non-finite value as gfortran
/// writes it (`NaN`, `Infinity`, `-Infinity`; [`crate::fortran::non_finite_text`]): a run
/// that went unstable goes on writing them. [`NonFinite`] tells which records hold one.
pub fn parse_output<K: FortranReal>(
    file: &str,
    text: &str,
    np: usize,
) -> Result<Vec<PartRecord<K>>> {
    parse_fields(file, text, np, true)
}

fn parse_fields<K: FortranReal>(
    file: &str,
    text: &str,
    np: usize,
    non_finite: bool,
) -> Result<Vec<PartRecord<K>>> {
    // a count that the text cannot hold must not allocate: at most one record a line
    let mut out = Vec::with_capacity(np.min(text.len() / 2 + 1));
    let mut lines = text.lines();
    for n in 0..np {
        let line = lines.next().ok_or_else(|| {
            FormatError::new(
                file,
                n + 1,
                format!("{np} particle records"),
                format!("end of file after {n}"),
            )
        })?;
        let l = n + 1;
        out.push(PartRecord {
            x: field(file, l, line, 0, non_finite)?,
            z: field(file, l, line, 1, non_finite)?,
            u: field(file, l, line, 2, non_finite)?,
            w: field(file, l, line, 3, non_finite)?,
            rho: field(file, l, line, 4, non_finite)?,
            p: field(file, l, line, 5, non_finite)?,
            m: field(file, l, line, 6, non_finite)?,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two records as gfortran writes them, the second with the non-finite spellings of a run
    /// that went unstable.
    const TEXT: &str = concat!(
        "  0.10000000E+00  0.20000000E+00  0.00000000E+00  0.00000000E+00  0.10000000E+04  0.00000000E+00  0.45000000E+00\n",
        "        Infinity             NaN  0.18978119E-07 -0.81580156E-05       -Infinity             NaN  0.45200911E+00\n",
    );

    #[test]
    fn the_output_reader_takes_non_finite_fields_and_the_input_reader_refuses_them() {
        let r = parse_output::<f32>("PART_0001", TEXT, 2).unwrap();
        assert_eq!(r[0].x, 0.1);
        assert_eq!(r[1].x, f32::INFINITY);
        assert!(r[1].z.is_nan() && r[1].p.is_nan());
        assert_eq!(r[1].rho, f32::NEG_INFINITY);
        assert_eq!(r[1].m, 0.452_009_1);
        assert_eq!(r[1].first_non_finite(), Some(0));
        assert!(!r[1].position_is_finite() && r[0].position_is_finite());
        let nf = NonFinite::any_field(&r).unwrap();
        assert_eq!((nf.count, nf.line, nf.field), (1, 2, 0));
        assert_eq!(
            nf.to_string(),
            "1 particle with a non-finite field (the first: line 2, field 1 x = Infinity)"
        );
        assert_eq!(NonFinite::any_field(&r[..1]), None);
        let e = parse::<f64>("IPART", TEXT, 2).unwrap_err();
        assert_eq!(
            e.to_string(),
            "IPART:2: 7E16.8 record: field 1 (columns 1-16) expects a real, found \"        Infinity\""
        );
        // a field that is neither a number nor a non-finite spelling is still refused
        let e = parse_output::<f32>("PART_0001", "  0.1000000xE+01", 1).unwrap_err();
        assert_eq!(e.line, 1);
    }

    #[test]
    fn a_non_finite_field_is_found_past_finite_ones() {
        let mut text = TEXT.lines().next().unwrap().to_string();
        text.replace_range(64..80, "             NaN");
        let r = parse_output::<f64>(
            "PART_0002",
            &format!("{}\n{text}\n", TEXT.lines().next().unwrap()),
            2,
        )
        .unwrap();
        assert!(r[1].position_is_finite());
        let nf = NonFinite::any_field(&r).unwrap();
        assert_eq!((nf.count, nf.line, nf.field), (1, 2, 4));
        assert!(nf.to_string().ends_with("field 5 rho = NaN)"), "{nf}");
        assert_eq!(NonFinite::position(&r), None);
        let both = parse_output::<f64>(
            "PART_0002",
            &format!("{text}\n{}", TEXT.lines().nth(1).unwrap()),
            2,
        )
        .unwrap();
        assert_eq!(
            NonFinite::position(&both).unwrap().to_string(),
            "1 particle with a non-finite position (the first: line 2, field 1 x = Infinity)"
        );
        assert_eq!(NonFinite::any_field(&both).unwrap().count, 2);
    }
}
