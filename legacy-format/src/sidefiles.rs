//! The generator's small side files (all list-directed, one WRITE per line):
//! matlabin, gate, obstacle, wavemaker, Floating_Bodies.txt (and the solver's
//! Floating_Bodies.RESTART), Tsunami_Landslide.txt, NORMALS.init, Benchmark_4_initialPositions.dat,
//! and the RESTART record. Each has `to_text` (byte-exact) and `parse` (accepts the Fortran's files).

use crate::error::{FormatError, Result};
use crate::fortran::{char_n, e16_8_f32, e18_10_f64, i_w, list_record, FortranReal, Item};
use crate::listread::ListReader;

fn line(buf: &mut String, items: &[Item]) {
    buf.push_str(&list_record(items));
    buf.push('\n');
}

/// One record of the side files that hold the generator's first "add ...?" answer and then
/// one group of lines per object (`gate`, `obstacle`, `wavemaker`).
trait SideRecord: Sized {
    /// Appends the record's lines.
    fn write(&self, s: &mut String);
    /// Reads one record.
    fn read(r: &mut ListReader) -> Result<Self>;
}

/// The text of such a file: the first answer, then the records.
fn answer_and_records_text<R: SideRecord>(first_answer: i32, recs: &[R]) -> String {
    let mut s = String::new();
    line(&mut s, &[Item::I(first_answer)]);
    for rec in recs {
        rec.write(&mut s);
    }
    s
}

/// Reads such a file as the solver does: the first answer (`answer` names it in the error),
/// then records while lines remain; with `only_if_one`, only when the answer is 1.
fn parse_answer_and_records<R: SideRecord>(
    file: &str,
    text: &str,
    answer: &str,
    only_if_one: bool,
) -> Result<(i32, Vec<R>)> {
    let mut r = ListReader::new(file, text);
    let first_answer = r.int(answer)?;
    let mut recs = Vec::new();
    if first_answer == 1 || !only_if_one {
        while !r.rest_is_blank() {
            recs.push(R::read(&mut r)?);
        }
    }
    Ok((first_answer, recs))
}

/// A file of the first answer and then its records (`R: SideRecord`), as a struct of
/// `first_answer` and the records' vector, with its `to_text` (byte-exact) and `parse` (as
/// the solver reads it: [`parse_answer_and_records`] with the answer's error and whether the
/// records depend on it).
macro_rules! answer_file {
    (
        $(#[$doc:meta])* $file:ident { $recs:ident: Vec<$rec:ty> },
        answer: $answer:literal, only_if_one: $only_if_one:literal
    ) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Default)]
        pub struct $file {
            pub first_answer: i32,
            pub $recs: Vec<$rec>,
        }

        impl $file {
            pub fn to_text(&self) -> String {
                answer_and_records_text(self.first_answer, &self.$recs)
            }

            pub fn parse(file: &str, text: &str) -> Result<Self> {
                let (first_answer, $recs) =
                    parse_answer_and_records(file, text, $answer, $only_if_one)?;
                Ok($file {
                    first_answer,
                    $recs,
                })
            }
        }
    };
}

/// `matlabin`: np, vlx, vly, vlz, out, nb, nbf.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Matlabin {
    pub np: i32,
    pub vlx: f32,
    pub vly: f32,
    pub vlz: f32,
    pub out: f32,
    pub nb: i32,
    pub nbf: i32,
}

impl Matlabin {
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        line(&mut s, &[Item::I(self.np)]);
        line(&mut s, &[Item::R4(self.vlx)]);
        line(&mut s, &[Item::R4(self.vly)]);
        line(&mut s, &[Item::R4(self.vlz)]);
        line(&mut s, &[Item::R4(self.out)]);
        line(&mut s, &[Item::I(self.nb)]);
        line(&mut s, &[Item::I(self.nbf)]);
        s
    }

    pub fn parse(file: &str, text: &str) -> Result<Self> {
        let mut r = ListReader::new(file, text);
        Ok(Matlabin {
            np: r.int("np expects an integer")?,
            vlx: r.real("vlx expects a real")?,
            vly: r.real("vly expects a real")?,
            vlz: r.real("vlz expects a real")?,
            out: r.real("out expects a real")?,
            nb: r.int("nb expects an integer")?,
            nbf: r.int("nbf expects an integer")?,
        })
    }
}

/// One gate record of `gate`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GateRecord {
    pub ngate_ini: i32,
    pub ngate_end: i32,
    pub vx_gate: f32,
    pub vz_gate: f32,
    pub t_gate: f32,
}

answer_file! {
    /// `gate`: the first "add gate?" answer, then per gate `ngate_ini`, `ngate_end`,
    /// `VXgate VZgate`, `tgate`. The solver reads the gate records, while lines remain, only
    /// when the answer is 1.
    GateFile { gates: Vec<GateRecord> },
    answer: "iopt_gate expects an integer", only_if_one: true
}

impl SideRecord for GateRecord {
    fn write(&self, s: &mut String) {
        line(s, &[Item::I(self.ngate_ini)]);
        line(s, &[Item::I(self.ngate_end)]);
        line(s, &[Item::R4(self.vx_gate), Item::R4(self.vz_gate)]);
        line(s, &[Item::R4(self.t_gate)]);
    }

    fn read(r: &mut ListReader) -> Result<Self> {
        let ngate_ini = r.int("ngate_ini expects an integer")?;
        let ngate_end = r.int("ngate_end expects an integer")?;
        let v = r.reals::<f32>(2, "VXgate, VZgate expects 2 reals")?;
        Ok(GateRecord {
            ngate_ini,
            ngate_end,
            vx_gate: v[0],
            vz_gate: v[1],
            t_gate: r.real("tgate expects a real")?,
        })
    }
}

/// One rectangular obstacle of `obstacle` (trapezoids write nothing).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObstacleRecord {
    pub iopt_obst: i32,
    pub xx_min: f64,
    pub xx_max: f64,
    pub yy_min: f32,
    pub yy_max: f32,
    pub zz_inf: f32,
    pub zz_max: f64,
    /// radians
    pub slope: f32,
}

answer_file! {
    /// `obstacle`: the first "add obstacle?" answer, then 8 lines per rectangular obstacle
    /// (read while lines remain, whatever the answer).
    ObstacleFile { obstacles: Vec<ObstacleRecord> },
    answer: "iopt_obst expects an integer", only_if_one: false
}

impl SideRecord for ObstacleRecord {
    fn write(&self, s: &mut String) {
        line(s, &[Item::I(self.iopt_obst)]);
        line(s, &[Item::R8(self.xx_min)]);
        line(s, &[Item::R8(self.xx_max)]);
        line(s, &[Item::R4(self.yy_min)]);
        line(s, &[Item::R4(self.yy_max)]);
        line(s, &[Item::R4(self.zz_inf)]);
        line(s, &[Item::R8(self.zz_max)]);
        line(s, &[Item::R4(self.slope)]);
    }

    fn read(r: &mut ListReader) -> Result<Self> {
        Ok(ObstacleRecord {
            iopt_obst: r.int("iopt_obst expects an integer")?,
            xx_min: r.real("XXmin expects a real")?,
            xx_max: r.real("XXmax expects a real")?,
            yy_min: r.real("YYmin expects a real")?,
            yy_max: r.real("YYmax expects a real")?,
            zz_inf: r.real("ZZinf expects a real")?,
            zz_max: r.real("ZZmax expects a real")?,
            slope: r.real("slope expects a real")?,
        })
    }
}

/// One frequency of a wavemaker record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PaddleFreq {
    pub a: f32,
    pub period: f32,
    pub phase: f32,
    pub tw_initial: f32,
}

/// One wavemaker record of `wavemaker`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WavemakerRecord {
    pub i_paddle_type: i32,
    pub nwavemaker_ini: i32,
    pub nwavemaker_end: i32,
    pub x_paddle_centre: f32,
    pub x_paddle_start: f32,
    pub paddle_swl: f32,
    pub flap_length: f32,
    pub stroke: f32,
    pub t_wavemaker: f32,
    /// CHARACTER*40 (written padded; stored trimmed)
    pub file_name: String,
    pub freqs: Vec<PaddleFreq>,
}

answer_file! {
    /// `wavemaker`: the first answer, then the wavemaker records (read, while lines remain,
    /// only when the answer is 1).
    WavemakerFile { paddles: Vec<WavemakerRecord> },
    answer: "iopt_wavemaker expects an integer", only_if_one: true
}

/// The text of one wavemaker record (also what a second wavemaker spills into `fort.66`).
pub fn wavemaker_record_text(w: &WavemakerRecord) -> String {
    let mut s = String::new();
    w.write(&mut s);
    s
}

impl SideRecord for WavemakerRecord {
    fn write(&self, s: &mut String) {
        line(s, &[Item::I(self.i_paddle_type)]);
        line(s, &[Item::I(self.nwavemaker_ini)]);
        line(s, &[Item::I(self.nwavemaker_end)]);
        for v in [
            self.x_paddle_centre,
            self.x_paddle_start,
            self.paddle_swl,
            self.flap_length,
            self.stroke,
            self.t_wavemaker,
        ] {
            line(s, &[Item::R4(v)]);
        }
        let name = char_n(&self.file_name, 40);
        line(s, &[Item::S(&name)]);
        line(s, &[Item::I(self.freqs.len() as i32)]);
        for f in &self.freqs {
            line(s, &[Item::R4(f.a)]);
            line(s, &[Item::R4(f.period)]);
            line(s, &[Item::R4(f.phase)]);
            line(s, &[Item::R4(f.tw_initial)]);
        }
    }

    fn read(r: &mut ListReader) -> Result<Self> {
        let mut w = WavemakerRecord {
            i_paddle_type: r.int("i_paddleType expects an integer")?,
            nwavemaker_ini: r.int("nwavemaker_ini expects an integer")?,
            nwavemaker_end: r.int("nwavemaker_end expects an integer")?,
            x_paddle_centre: r.real("X_PaddleCentre expects a real")?,
            x_paddle_start: r.real("X_PaddleStart expects a real")?,
            paddle_swl: r.real("paddle_SWL expects a real")?,
            flap_length: r.real("flap_length expects a real")?,
            stroke: r.real("stroke expects a real")?,
            t_wavemaker: r.real("twavemaker expects a real")?,
            file_name: r.word("paddle_fileName expects a file name")?,
            freqs: Vec::new(),
        };
        let n = r.int("Nfreq expects an integer")?;
        if n < 0 {
            return Err(FormatError::new(
                r.file(),
                r.next_line_no() - 1,
                "Nfreq expects a count >= 0",
                n.to_string(),
            ));
        }
        for _ in 0..n {
            w.freqs.push(PaddleFreq {
                a: r.real("A_wavemaker expects a real")?,
                period: r.real("Period expects a real")?,
                phase: r.real("Phase expects a real")?,
                tw_initial: r.real("twinitial expects a real")?,
            });
        }
        Ok(w)
    }
}

/// `Tsunami_Landslide.txt`: `iopt_RaichlenWedge`, then `bslope` when it is 1.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TsunamiFile {
    pub iopt_wedge: i32,
    pub bslope: Option<f32>,
}

impl TsunamiFile {
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        line(&mut s, &[Item::I(self.iopt_wedge)]);
        if let Some(b) = self.bslope {
            line(&mut s, &[Item::R4(b)]);
        }
        s
    }

    pub fn parse(file: &str, text: &str) -> Result<Self> {
        let mut r = ListReader::new(file, text);
        let iopt_wedge = r.int("iopt_RaichlenWedge expects an integer")?;
        let bslope = if iopt_wedge == 1 {
            Some(r.real("bslope expects a real")?)
        } else {
            None
        };
        Ok(TsunamiFile { iopt_wedge, bslope })
    }
}

/// One body of `Floating_Bodies.txt` / `Floating_Bodies.RESTART`. The generator writes the
/// centre as REAL(4) (`K = f32`); the solver writes it in the position kind.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyRecord<K> {
    pub num_fb: i32,
    pub big_mass: f32,
    pub big_inertia_yy: f32,
    pub x_dim: f32,
    pub z_dim: f32,
    pub cylinder_density: f32,
    pub specific_weight: f32,
    pub friction_coeff: f32,
    pub box_xc: K,
    pub box_zc: K,
    pub big_u: f32,
    pub big_w: f32,
    pub big_omega: f32,
    pub nb_fb: i32,
}

/// `Floating_Bodies.txt` / `Floating_Bodies.RESTART`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FloatingBodiesFile<K> {
    pub first_answer: i32,
    pub nbfm: i32,
    pub bodies: Vec<BodyRecord<K>>,
}

impl<K: FortranReal> FloatingBodiesFile<K> {
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        line(&mut s, &[Item::I(self.first_answer)]);
        line(&mut s, &[Item::I(self.nbfm)]);
        for b in &self.bodies {
            line(&mut s, &[Item::I(b.num_fb)]);
            line(&mut s, &[Item::R4(b.big_mass)]);
            line(&mut s, &[Item::R4(b.big_inertia_yy)]);
            line(&mut s, &[Item::R4(b.x_dim), Item::R4(b.z_dim)]);
            line(&mut s, &[Item::R4(b.cylinder_density)]);
            line(&mut s, &[Item::R4(b.specific_weight)]);
            line(&mut s, &[Item::R4(b.friction_coeff)]);
            line(&mut s, &[b.box_xc.item(), b.box_zc.item()]);
            line(
                &mut s,
                &[Item::R4(b.big_u), Item::R4(b.big_w), Item::R4(b.big_omega)],
            );
            line(&mut s, &[Item::I(b.nb_fb)]);
        }
        s
    }

    /// Reads the file as the solver does: the flag; if 1, nbfm and 10-line groups until the end.
    pub fn parse(file: &str, text: &str) -> Result<Self> {
        let mut r = ListReader::new(file, text);
        let first_answer = r.int("iopt_FloatingBodies expects an integer")?;
        let nbfm = if r.at_end() {
            0
        } else {
            r.int("nbfm expects an integer")?
        };
        let mut bodies = Vec::new();
        if first_answer == 1 {
            while !r.rest_is_blank() {
                let num_fb = r.int("num_FB expects an integer")?;
                let big_mass = r.real("bigMass expects a real")?;
                let big_inertia_yy = r.real("bigInertiaYY expects a real")?;
                let d = r.reals::<f32>(2, "Xdim, Zdim expects 2 reals")?;
                let cylinder_density = r.real("cylinderDensity expects a real")?;
                let specific_weight = r.real("FB_SpecificWeight expects a real")?;
                let friction_coeff = r.real("friction_coeff expects a real")?;
                let c = r.reals::<K>(2, "Box_XC, Box_ZC expects 2 reals")?;
                let v = r.reals::<f32>(3, "bigU, bigW, bigOmega expects 3 reals")?;
                let nb_fb = r.int("nb_FB expects an integer")?;
                bodies.push(BodyRecord {
                    num_fb,
                    big_mass,
                    big_inertia_yy,
                    x_dim: d[0],
                    z_dim: d[1],
                    cylinder_density,
                    specific_weight,
                    friction_coeff,
                    box_xc: c[0],
                    box_zc: c[1],
                    big_u: v[0],
                    big_w: v[1],
                    big_omega: v[2],
                    nb_fb,
                });
            }
        }
        Ok(FloatingBodiesFile {
            first_answer,
            nbfm,
            bodies,
        })
    }
}

/// One line of `NORMALS.init`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalsRecord {
    pub xnb: f32,
    pub znb: f32,
    pub i: i32,
    pub zero: i32,
    pub minus: i32,
    pub plus: i32,
    pub bx: f32,
    pub bz: f32,
}

/// `NORMALS.init`: `E16.8,' ',E16.8,' ',4(I6,' '),E16.8,' ',E16.8,' '` per boundary particle.
pub fn normals_to_text(recs: &[NormalsRecord]) -> String {
    let mut s = String::with_capacity(recs.len() * 97);
    for r in recs {
        s.push_str(&e16_8_f32(r.xnb));
        s.push(' ');
        s.push_str(&e16_8_f32(r.znb));
        s.push(' ');
        for n in [r.i, r.zero, r.minus, r.plus] {
            s.push_str(&i_w(n as i64, 6));
            s.push(' ');
        }
        s.push_str(&e16_8_f32(r.bx));
        s.push(' ');
        s.push_str(&e16_8_f32(r.bz));
        s.push(' ');
        s.push('\n');
    }
    s
}

/// Reads `n` records of `NORMALS.init` (list-directed, as the solver does).
pub fn parse_normals(file: &str, text: &str, n: usize) -> Result<Vec<NormalsRecord>> {
    let mut r = ListReader::new(file, text);
    // a count that the text cannot hold must not allocate
    let mut out = Vec::with_capacity(n.min(text.len() / 2 + 1));
    for _ in 0..n {
        let t = r.read(
            8,
            "a normals record expects xnb, znb, i, 0, minus, plus, x, z",
        )?;
        if t.len() < 8 {
            return Err(FormatError::new(
                file,
                r.next_line_no() - 1,
                "a normals record expects 8 values",
                format!("{} values", t.len()),
            ));
        }
        let re = |k: usize| -> Result<f32> {
            f32::parse_field(t[k].text).ok_or_else(|| r.bad(&t[k], "a real"))
        };
        let ie = |k: usize| -> Result<i32> {
            crate::listread::parse_int(t[k].text).ok_or_else(|| r.bad(&t[k], "an integer"))
        };
        out.push(NormalsRecord {
            xnb: re(0)?,
            znb: re(1)?,
            i: ie(2)?,
            zero: ie(3)?,
            minus: ie(4)?,
            plus: ie(5)?,
            bx: re(6)?,
            bz: re(7)?,
        });
    }
    Ok(out)
}

/// `Benchmark_4_initialPositions.dat`: one `(3E18.10)` record per wedge particle holding xp, zp.
pub fn benchmark_positions_text(pos: &[(f64, f64)]) -> String {
    let mut s = String::with_capacity(pos.len() * 37);
    for &(x, z) in pos {
        s.push_str(&e18_10_f64(x));
        s.push_str(&e18_10_f64(z));
        s.push('\n');
    }
    s
}

/// The RESTART record `(I8,E16.8,I8,E16.8)`: itime, time, ngrab, dt.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RestartRecord {
    pub itime: i32,
    pub time: f32,
    pub ngrab: i32,
    pub dt: f32,
}

impl RestartRecord {
    pub fn to_text(&self) -> String {
        format!(
            "{}{}{}{}\n",
            i_w(self.itime as i64, 8),
            e16_8_f32(self.time),
            i_w(self.ngrab as i64, 8),
            e16_8_f32(self.dt)
        )
    }

    /// Formatted read by columns (8, 16, 8, 16).
    pub fn parse(file: &str, text: &str) -> Result<Self> {
        let l = text.lines().next().ok_or_else(|| {
            FormatError::new(file, 1, "a record (I8,E16.8,I8,E16.8)", "end of file")
        })?;
        let col = |a: usize, b: usize| l.get(a..b.min(l.len())).unwrap_or("").trim();
        let bad = |what: &str, s: &str| FormatError::new(file, 1, what, format!("{s:?}"));
        let int = |a, b, what: &str| -> Result<i32> {
            let s = col(a, b);
            if s.is_empty() {
                return Ok(0);
            }
            crate::listread::parse_int(s).ok_or_else(|| bad(what, s))
        };
        let real = |a, b, what: &str| -> Result<f32> {
            let s = col(a, b);
            if s.is_empty() {
                return Ok(0.0);
            }
            f32::parse_field(s).ok_or_else(|| bad(what, s))
        };
        Ok(RestartRecord {
            itime: int(0, 8, "itime (columns 1-8) expects an integer")?,
            time: real(8, 24, "time (columns 9-24) expects a real")?,
            ngrab: int(24, 32, "ngrab (columns 25-32) expects an integer")?,
            dt: real(32, 48, "dt (columns 33-48) expects a real")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gate_round_trip() {
        let t = "           1\n         932\n         996\n   0.00000000       1.50000000    \n   0.00000000    \n";
        let g = GateFile::parse("gate", t).unwrap();
        assert_eq!(g.gates.len(), 1);
        assert_eq!(g.gates[0].ngate_end, 996);
        assert_eq!(g.to_text(), t);
        let t0 = "           0\n";
        let g0 = GateFile::parse("gate", t0).unwrap();
        assert!(g0.gates.is_empty());
        assert_eq!(g0.to_text(), t0);
    }

    #[test]
    fn restart_round_trip() {
        let t = "     473  0.80293909E-01       4  0.16924995E-03\n";
        let r = RestartRecord::parse("RESTART", t).unwrap();
        assert_eq!(r.itime, 473);
        assert_eq!(r.ngrab, 4);
        assert_eq!(r.to_text(), t);
    }

    #[test]
    fn normals_line() {
        let r = NormalsRecord {
            xnb: -1.0,
            znb: 0.0,
            i: 2,
            zero: 0,
            minus: 1,
            plus: 3,
            bx: 3.75,
            bz: 0.21,
        };
        assert_eq!(
            normals_to_text(&[r]),
            " -0.10000000E+01   0.00000000E+00      2      0      1      3   0.37500000E+01   0.20999999E+00 \n"
        );
        assert_eq!(parse_normals("N", &normals_to_text(&[r]), 1).unwrap()[0], r);
    }

    #[test]
    fn benchmark_line() {
        assert_eq!(
            benchmark_positions_text(&[(8.0, 2.88)]),
            "  0.8000000000E+01  0.2880000000E+01\n"
        );
    }
}
