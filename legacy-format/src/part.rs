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

fn field<T: FortranReal>(file: &str, lineno: usize, line: &str, k: usize) -> Result<T> {
    let a = k * 16;
    let txt = line.get(a..(a + 16).min(line.len())).unwrap_or("");
    T::parse_field(txt).ok_or_else(|| {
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
/// value of its kind).
pub fn parse<K: FortranReal>(file: &str, text: &str, np: usize) -> Result<Vec<PartRecord<K>>> {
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
            x: field(file, l, line, 0)?,
            z: field(file, l, line, 1)?,
            u: field(file, l, line, 2)?,
            w: field(file, l, line, 3)?,
            rho: field(file, l, line, 4)?,
            p: field(file, l, line, 5)?,
            m: field(file, l, line, 6)?,
        });
    }
    Ok(out)
}
