//! What SPHYSICS_2D writes while it runs (and, for DT, how its lines read back): the DT header
//! and lines, ENERGY records, the `Floating_Bodies.RESTART` text, sph.out's fixed lines, and the
//! project's own full-precision binary checkpoint (`sphysics.ckpt`), which is not a legacy file.

use crate::fortran::{e16_8_f32, list_record, FortranReal, Item};
use byteorder::{LittleEndian, ReadBytesExt, WriteBytesExt};
use std::io::{self, Read, Write};

/// The first line of a new run's DT (`write(19,*) 'time dt1 dt2 dt_new'`).
pub fn dt_header() -> String {
    format!("{}\n", list_record(&[Item::S("time dt1 dt2 dt_new")]))
}

/// One DT line (`write(19,*) time, dt_1, dt_2, dt_new`).
pub fn dt_line(time: f32, dt_1: f32, dt_2: f32, dt_new: f32) -> String {
    format!(
        "{}\n",
        list_record(&[
            Item::R4(time),
            Item::R4(dt_1),
            Item::R4(dt_2),
            Item::R4(dt_new)
        ])
    )
}

/// The data lines of DT (`time dt_1 dt_2 dt_new`, list-directed), the header left out.
pub fn dt_rows(text: &str) -> Vec<[f32; 4]> {
    text.lines()
        .filter_map(|l| {
            let v: Vec<f32> = l
                .split_whitespace()
                .map(f32::parse_field)
                .collect::<Option<_>>()?;
            (v.len() == 4).then(|| [v[0], v[1], v[2], v[3]])
        })
        .collect()
}

/// DT's data lines with their 1-based line numbers, for a reader that shows every line (a plot
/// of DT): unlike [`dt_rows`], a line that is neither blank, the header nor four reals (a line
/// of garbage, a last line cut short) is an error at its line. Non-finite values (`NaN`, as a run
/// that went unstable writes them) are read as such.
pub fn dt_rows_checked(
    file: &str,
    text: &str,
) -> Result<Vec<(usize, [f32; 4])>, crate::error::FormatError> {
    let mut rows = Vec::new();
    for (n, l) in text.lines().enumerate() {
        let t = l.trim();
        if t.is_empty() || t == "time dt1 dt2 dt_new" {
            continue;
        }
        let v: Vec<f32> = l
            .split_whitespace()
            .map_while(f32::parse_field_or_non_finite)
            .collect();
        if v.len() != 4 || l.split_whitespace().count() != 4 {
            return Err(crate::error::FormatError::new(
                file,
                n + 1,
                "a DT line `time dt_1 dt_2 dt_new` (4 reals)",
                format!("{t:?}"),
            ));
        }
        rows.push((n + 1, [v[0], v[1], v[2], v[3]]));
    }
    Ok(rows)
}

/// One ENERGY record, `(7e16.8)`: time, Ek, Ep, TE of the fluid, then of the boundary.
pub fn energy_record(v: &[f32; 7]) -> String {
    let mut s = String::with_capacity(113);
    for x in v {
        s.push_str(&e16_8_f32(*x));
    }
    s.push('\n');
    s
}

/// The banner SPHYSICS_2D writes to sph.out (and, with blank lines for `print*`, to stdout).
pub fn banner_lines() -> Vec<String> {
    let mut v = vec![list_record(&[Item::S(" ")])];
    for s in [
        "<SPHYSICS>  Copyright (C) <2009>",
        "<Prof. Robert Dalrymple, Prof. M. Gomez Gesteira, ",
        "Dr Benedict Rogers, Dr Alejandro Crespo, ",
        "Dr Muthukumar Narayanaswamy, Dr Shan Zou, & Dr Andrea Panizzo >",
        "This program comes with ABSOLUTELY NO WARRANTY;    ",
        "This is free software, and you are welcome to      ",
        "redistribute it under conditions stated in         ",
        "the GPL License;                                   ",
        " ",
        " ---     SPHYSICS_2D.F       ---",
        " ---   Distributed under     ---",
        " ---    the GPL License      ---",
    ] {
        v.push(list_record(&[Item::S(s)]));
    }
    v.push(String::new());
    v
}

/// Magic of the binary checkpoint.
pub const CKPT_MAGIC: &[u8; 8] = b"SPHCKPT1";

/// A little-endian writer of checkpoint fields.
pub struct CkptWriter {
    pub buf: Vec<u8>,
}

impl Default for CkptWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CkptWriter {
    pub fn new() -> Self {
        let mut buf = Vec::new();
        buf.extend_from_slice(CKPT_MAGIC);
        CkptWriter { buf }
    }
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn i32(&mut self, v: i32) {
        self.buf.write_i32::<LittleEndian>(v).unwrap();
    }
    pub fn u64(&mut self, v: u64) {
        self.buf.write_u64::<LittleEndian>(v).unwrap();
    }
    /// An f32, bit for bit.
    pub fn f32(&mut self, v: f32) {
        self.buf.write_u32::<LittleEndian>(v.to_bits()).unwrap();
    }
    /// Several f32 in order, bit for bit.
    pub fn f32s(&mut self, v: &[f32]) {
        for &x in v {
            self.f32(x);
        }
    }
    pub fn f64(&mut self, v: f64) {
        self.buf.write_u64::<LittleEndian>(v.to_bits()).unwrap();
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.write_all(b).unwrap();
    }
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
}

/// The matching reader; every read fails cleanly on a truncated file.
pub struct CkptReader<'a> {
    r: &'a [u8],
}

impl<'a> CkptReader<'a> {
    /// Checks the magic.
    pub fn new(data: &'a [u8]) -> io::Result<Self> {
        if data.len() < 8 || &data[..8] != CKPT_MAGIC {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                "not a sphysics checkpoint (bad magic)",
            ));
        }
        Ok(CkptReader { r: &data[8..] })
    }
    pub fn u8(&mut self) -> io::Result<u8> {
        self.r.read_u8()
    }
    pub fn i32(&mut self) -> io::Result<i32> {
        self.r.read_i32::<LittleEndian>()
    }
    pub fn u64(&mut self) -> io::Result<u64> {
        self.r.read_u64::<LittleEndian>()
    }
    pub fn f32(&mut self) -> io::Result<f32> {
        Ok(f32::from_bits(self.r.read_u32::<LittleEndian>()?))
    }
    /// `N` f32 in order (what [`CkptWriter::f32s`] wrote).
    pub fn f32_array<const N: usize>(&mut self) -> io::Result<[f32; N]> {
        let mut v = [0f32; N];
        self.fill_f32(&mut v)?;
        Ok(v)
    }
    /// Overwrites the fields `dst` with f32 read in order.
    pub fn f32s_into<const N: usize>(&mut self, dst: [&mut f32; N]) -> io::Result<()> {
        for e in dst {
            *e = self.f32()?;
        }
        Ok(())
    }
    /// Overwrites `v` with as many f32 read in order.
    pub fn fill_f32(&mut self, v: &mut [f32]) -> io::Result<()> {
        for e in v {
            *e = self.f32()?;
        }
        Ok(())
    }
    pub fn f64(&mut self) -> io::Result<f64> {
        Ok(f64::from_bits(self.r.read_u64::<LittleEndian>()?))
    }
    pub fn bytes(&mut self) -> io::Result<Vec<u8>> {
        let n = self.u64()? as usize;
        if n > self.r.len() {
            return Err(io::Error::new(
                io::ErrorKind::UnexpectedEof,
                "checkpoint truncated",
            ));
        }
        let mut v = vec![0; n];
        self.r.read_exact(&mut v)?;
        Ok(v)
    }
    pub fn string(&mut self) -> io::Result<String> {
        String::from_utf8(self.bytes()?).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
    }
    /// True when everything was consumed.
    pub fn at_end(&self) -> bool {
        self.r.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::excessive_precision)] // the values as the files print them
    fn golden_lines() {
        assert_eq!(dt_header(), " time dt1 dt2 dt_new\n");
        assert_eq!(
            dt_line(
                2.03292146E-02,
                2.04347335E-02,
                8.49752745E-04,
                1.69950552E-04
            ),
            "   2.03292146E-02   2.04347335E-02   8.49752745E-04   1.69950552E-04\n"
        );
        assert_eq!(
            energy_record(&[0.0, 0.0, 0.19237682E+05, 0.0, 0.0, 0.46939346E+04, 0.0]),
            "  0.00000000E+00  0.00000000E+00  0.19237682E+05  0.00000000E+00  0.00000000E+00  0.46939346E+04  0.00000000E+00\n"
        );
    }

    #[test]
    fn dt_lines_checked() {
        let dt = " time dt1 dt2 dt_new\n   2.0E-02   2.0E-02   8.4E-04   1.6E-04\n\n   4.0E-02   NaN   NaN   NaN\n";
        let r = dt_rows_checked("DT", dt).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0], (2, [2.0E-02, 2.0E-02, 8.4E-04, 1.6E-04]));
        assert_eq!(r[1].0, 4);
        assert!(r[1].1[1].is_nan());
        // a line of garbage in the middle, and a last line cut in a number, were left out
        let bad = " time dt1 dt2 dt_new\n   2.0E-02   2.0E-02   8.4E-04   1.6E-04\ngarbage\n";
        assert_eq!(
            dt_rows_checked("run/DT", bad).unwrap_err().to_string(),
            "run/DT:3: a DT line `time dt_1 dt_2 dt_new` (4 reals), found \"garbage\""
        );
        let cut = " time dt1 dt2 dt_new\n   2.0E-02   2.0E-02   8.4E-04   1.6E-04\n   4.0E-02   2.0E-02   8.4E-0";
        assert_eq!(
            dt_rows_checked("DT", cut).unwrap_err().to_string(),
            "DT:3: a DT line `time dt_1 dt_2 dt_new` (4 reals), found \"4.0E-02   2.0E-02   8.4E-0\""
        );
        let five = " 1 2 3 4 5\n";
        assert!(dt_rows_checked("DT", five).is_err());
    }

    #[test]
    fn ckpt_round_trip() {
        let mut w = CkptWriter::new();
        w.i32(-5);
        w.f32(f32::from_bits(0x7fc0_0001));
        w.f64(0.1);
        w.str("DT text");
        let mut r = CkptReader::new(&w.buf).unwrap();
        assert_eq!(r.i32().unwrap(), -5);
        assert_eq!(r.f32().unwrap().to_bits(), 0x7fc0_0001);
        assert_eq!(r.f64().unwrap(), 0.1);
        assert_eq!(r.string().unwrap(), "DT text");
        assert!(r.at_end());
        assert!(r.i32().is_err());
    }
}
