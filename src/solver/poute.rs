//! Outputs (`poute_2D.f` and the main loop's writes): PART/DETPART/EPART, VORT, DT, ENERGY,
//! RESTART, Floating_Bodies.RESTART, sph.out and the progress lines on stdout.
//!
//! Every file is written whole through `write_atomic` (temporary name + rename). DT, ENERGY and
//! sph.out grow during a run: their full text is kept in memory and the whole file is rewritten
//! atomically each time a line is added (DT, ENERGY) or at each output instant and at the end
//! (sph.out), so no reader ever sees a torn line. They are small (one line per output).

use super::par::PAR_MIN;
use super::real::Real;
use anyhow::Context;
use legacy_format::atomic::write_atomic;
use legacy_format::fortran::{list_record, Item};
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};

/// sph.out (kept in memory, flushed atomically) and stdout.
#[derive(Debug, Default, Clone)]
pub struct Log {
    pub sph: String,
    /// false in tests and benches that want a quiet stdout
    pub echo: bool,
}

impl Log {
    /// A line for sph.out only.
    pub fn sph(&mut self, line: &str) {
        self.sph.push_str(line);
        self.sph.push('\n');
    }
    /// A line for stdout only.
    pub fn out(&self, line: &str) {
        if self.echo {
            let so = std::io::stdout();
            let mut l = so.lock();
            let _ = writeln!(l, "{line}");
        }
    }
    /// The same line to both.
    pub fn both(&mut self, line: &str) {
        self.sph(line);
        self.out(line);
    }
    /// `write(80,*) ' '` and `write(*,*) ' '`.
    pub fn blank_both(&mut self) {
        self.both("  ");
    }
    /// `write(80,*) ' '` and `print*`.
    pub fn blank_print(&mut self) {
        self.sph("  ");
        self.out("");
    }
}

/// The run's output folder and the growing texts.
#[derive(Debug, Clone)]
pub struct Outputs {
    pub dir: PathBuf,
    pub log: Log,
    pub dt_text: String,
    pub energy_text: String,
}

impl Outputs {
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }
    pub fn write(&self, name: &str, bytes: &[u8]) -> anyhow::Result<()> {
        let p = self.path(name);
        write_atomic(&p, bytes).with_context(|| format!("{}: cannot write", p.display()))
    }
    pub fn flush_sph(&self) -> anyhow::Result<()> {
        self.write("sph.out", self.log.sph.as_bytes())
    }
    pub fn add_dt_line(
        &mut self,
        time: f32,
        dt_1: f32,
        dt_2: f32,
        dt_new: f32,
    ) -> anyhow::Result<()> {
        self.dt_text
            .push_str(&legacy_format::runfiles::dt_line(time, dt_1, dt_2, dt_new));
        self.write("DT", self.dt_text.as_bytes())
    }
    pub fn add_energy(&mut self, v: &[f32; 7]) -> anyhow::Result<()> {
        self.energy_text
            .push_str(&legacy_format::runfiles::energy_record(v));
        self.write("ENERGY", self.energy_text.as_bytes())
    }
}

/// What poute writes besides the particle records.
pub struct PouteInfo {
    pub time: f32,
    pub dt: f32,
    pub itime: i32,
    pub dt_1: f32,
    pub dt_2: f32,
    pub dt_new: f32,
    /// the Floating_Bodies.RESTART text
    pub bodies_text: String,
}

/// `poute(nf)`: the particle file `name`, a DT line, Floating_Bodies.RESTART and the two log
/// lines. The caller writes the VORT records (their unit depends on `nf`). `col7` replaces the
/// mass column (the conservative formulation writes `Volrho`).
pub fn poute<K: Real>(
    out: &mut Outputs,
    name: &str,
    p: &[super::particles::Particle<K>],
    col7: Option<&[f32]>,
    info: PouteInfo,
) -> anyhow::Result<()> {
    // formatted in blocks on all threads, joined in particle order: the same bytes
    let block = |(b, ps): (usize, &[super::particles::Particle<K>])| {
        let mut s = String::with_capacity(ps.len() * 113);
        for (k, q) in (b * PAR_MIN..).zip(ps) {
            legacy_format::part::push_record(
                &mut s,
                &legacy_format::part::PartRecord {
                    x: q.x,
                    z: q.z,
                    u: q.u,
                    w: q.w,
                    rho: q.rho,
                    p: q.p,
                    m: col7.map_or(q.pm, |c| c[k]),
                },
            );
        }
        s
    };
    let blocks: Vec<String> = p.par_chunks(PAR_MIN).enumerate().map(block).collect();
    let s = blocks.concat();
    out.write(name, s.as_bytes())?;
    out.add_dt_line(info.time, info.dt_1, info.dt_2, info.dt_new)?;
    out.write("Floating_Bodies.RESTART", info.bodies_text.as_bytes())?;
    let l1 = list_record(&[Item::S("In poute_2D, itime = "), Item::I(info.itime)]);
    let l2 = list_record(&[
        Item::S("time, dt  "),
        Item::R4(info.time),
        Item::R4(info.dt),
        Item::S("  ok"),
    ]);
    out.log.both(&l1);
    out.log.both(&l2);
    Ok(())
}

/// True if `p` exists.
pub fn exists(p: &Path) -> bool {
    p.exists()
}

/// The `(1E16.8)` VORT records.
pub fn vort_text(v: &[f32]) -> String {
    let mut t = String::with_capacity(v.len() * 17);
    for x in v {
        t.push_str(&legacy_format::fortran::e16_8_f32(*x));
        t.push('\n');
    }
    t
}
