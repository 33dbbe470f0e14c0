//! A finished (or running) case folder: INDAT, IPART and the PART_nnnn files.
//!
//! The output instants follow the solver's schedule: PART_k stands for the instant
//! `trec_ini + k·out` (the solver writes it one step after the first step that starts at or
//! after that time, so the state is at most two time steps later; the exact times are in DT).
//! IPART is the state at time 0.

use anyhow::{bail, Context, Result};
use legacy_format::indat::Indat;
use legacy_format::part::{NonFinite, PartRecord};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// A case folder and its INDAT.
#[derive(Debug, Clone)]
pub struct RunDir {
    pub dir: PathBuf,
    pub indat: Indat,
}

/// One particle file and the instant it stands for.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// 0 for IPART and EPART, k for PART_k
    pub index: usize,
    /// output instant (s)
    pub time: f64,
    pub path: PathBuf,
}

/// Particle positions at one instant, split into wall (the first `nb` records) and fluid.
#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    pub time: f64,
    pub boundary: Vec<[f64; 2]>,
    pub fluid: Vec<[f64; 2]>,
}

/// The decimal value an f32 was written from (0.01f32 becomes 0.01, not 0.00999999977).
pub fn decimal(v: f32) -> f64 {
    format!("{v}").parse().unwrap_or(v as f64)
}

/// The box the wall particles span: a fluid particle outside it is a lost particle. The
/// solver (`check_limits`) takes a particle that leaves the container out of the run and parks
/// it at x = 2·xmax, z = 0, where it stays in every later PART file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallBox {
    x0: f64,
    x1: f64,
    z0: f64,
}

impl WallBox {
    /// The box of these wall positions; `None` without any.
    pub fn of(walls: impl Iterator<Item = [f64; 2]>) -> Option<WallBox> {
        walls.fold(None, |b, [x, z]| {
            let b = b.unwrap_or(WallBox {
                x0: x,
                x1: x,
                z0: z,
            });
            Some(WallBox {
                x0: b.x0.min(x),
                x1: b.x1.max(x),
                z0: b.z0.min(z),
            })
        })
    }

    /// Whether a fluid particle at `[x, z]` is still in the tank: no further than one spacing
    /// `dx` beyond the walls' leftmost or rightmost x, nor below their lowest z.
    pub fn holds(&self, [x, z]: [f64; 2], dx: f64) -> bool {
        x >= self.x0 - dx && x <= self.x1 + dx && z >= self.z0 - dx
    }
}

/// The fluid particles that are still in the tank ([`WallBox::holds`]); without wall
/// particles, all of them.
pub fn inside_walls(
    boundary: &[[f64; 2]],
    fluid: impl Iterator<Item = [f64; 2]>,
    dx: f64,
) -> Vec<[f64; 2]> {
    match WallBox::of(boundary.iter().copied()) {
        Some(b) => fluid.filter(|&q| b.holds(q, dx)).collect(),
        None => fluid.collect(),
    }
}

impl RunDir {
    /// Reads `DIR/INDAT`.
    pub fn open(dir: &Path) -> Result<RunDir> {
        if dir.exists() && !dir.is_dir() {
            bail!("{}: not a folder (give the run's folder)", dir.display());
        }
        if !dir.is_dir() {
            bail!("{}: no such folder", dir.display());
        }
        let p = dir.join("INDAT");
        let text = legacy_format::read_text(&p)
            .with_context(|| format!("{}: cannot read (is this a case folder?)", p.display()))?;
        let indat = Indat::parse(&p.display().to_string(), &text)?;
        crate::validate::indat_counts(&p.display().to_string(), &indat)?;
        use crate::validate::indat_line as l;
        let at = |line: usize, expected: &str, found: String| {
            legacy_format::FormatError::new(p.display().to_string(), line, expected, found)
        };
        let out = indat.times.out;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // the negations also refuse NaN
        let bad = [!(indat.dx > 0.0), !(indat.dz > 0.0), !(out > 0.0)];
        if bad[0] {
            return Err(at(l::DX, "dx expects a positive spacing", indat.dx.to_string()).into());
        }
        if bad[1] {
            return Err(at(l::DZ, "dz expects a positive spacing", indat.dz.to_string()).into());
        }
        // PART_k is read as the instant t0 + k·out: with out = 0 (a PART file every step)
        // every one would be t0
        if bad[2] {
            let expected = "out expects an output interval > 0 to time the PART files by (a run with out <= 0 writes one every step; `sphysics vtu` reads their times from sph.out)";
            return Err(at(l::OUT, expected, out.to_string()).into());
        }
        Ok(RunDir {
            dir: dir.to_path_buf(),
            indat,
        })
    }

    /// The files of the folder `dir` that `surface` and `front` read: INDAT, DT, IPART, EPART and
    /// every `PART_nnnn` there (an `--out` must be none of them).
    pub fn input_files(dir: &Path) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = ["INDAT", "DT", "IPART", "EPART"]
            .iter()
            .map(|n| dir.join(n))
            .collect();
        if let Ok(entries) = std::fs::read_dir(dir) {
            v.extend(entries.filter_map(|e| e.ok()).filter_map(|e| {
                let name = e.file_name();
                crate::export::run_folder::part_number(name.to_str()?).map(|_| e.path())
            }));
        }
        v
    }

    /// Particle spacing in x (m).
    pub fn dx(&self) -> f64 {
        self.indat.dx
    }

    /// Particle spacing in z (m).
    pub fn dz(&self) -> f64 {
        self.indat.dz
    }

    /// The output interval `out` (s).
    pub fn out(&self) -> f64 {
        decimal(self.indat.times.out)
    }

    /// IPART at time 0, then PART_0001, PART_0002, ... as long as they exist (a folder of such a
    /// name is taken, and its reading fails), then EPART at
    /// `tmax` when the run has reached it (`RunDir::epart_frame`).
    pub fn frames(&self) -> Vec<Frame> {
        let mut v = Vec::new();
        let ipart = self.dir.join("IPART");
        // a folder of that name is read, and refused, rather than passed over
        if ipart.exists() {
            v.push(Frame {
                index: 0,
                time: 0.0,
                path: ipart,
            });
        }
        let (t0, out) = (decimal(self.indat.times.trec_ini), self.out());
        for k in 1..=9999 {
            let p = self.dir.join(format!("PART_{k:04}"));
            if !p.exists() {
                self.warn_gap(k);
                break;
            }
            v.push(Frame {
                index: k,
                time: t0 + k as f64 * out,
                path: p,
            });
        }
        let last = v.last().map(|f| f.time);
        if let Some(f) = self.epart_frame(last) {
            v.push(f);
        }
        v
    }

    /// One `sphysics: warning:` line when PART_`missing` is missing but later PART files are
    /// there (one was deleted or moved): the frames stop before the gap, so those are left out.
    fn warn_gap(&self, missing: usize) {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return;
        };
        let mut later: Vec<usize> = entries
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let n = crate::export::run_folder::part_number(e.file_name().to_str()?)? as usize;
                (n > missing).then_some(n)
            })
            .collect();
        later.sort_unstable();
        let which = match later.as_slice() {
            [] => return,
            [one] => format!("the particle file after it, PART_{one:04}, is"),
            [first, .., last] => format!(
                "the {} particle files after it, PART_{first:04} to PART_{last:04}, are",
                later.len()
            ),
        };
        eprintln!(
            "sphysics: warning: {}: not found, so {which} left out",
            self.dir.join(format!("PART_{missing:04}")).display()
        );
    }

    /// EPART as the frame of instant `tmax`, the end of the run. A run with `tmax = N·out`
    /// writes PART_0001 … PART_(N−1) and leaves the state at `tmax` in EPART only (the step that
    /// would write PART_N ends the loop). Taken when the run has reached `tmax` (the last DT
    /// record at or after it: a fresh run rewrites DT, so an EPART an earlier run left behind
    /// is not taken while the new one runs) and `tmax` lies more than half an output interval
    /// after the last frame `last` (else the two would stand for nearly one instant).
    fn epart_frame(&self, last: Option<f64>) -> Option<Frame> {
        let path = self.dir.join("EPART");
        if !path.is_file() {
            return None;
        }
        let tmax = decimal(self.indat.times.tmax);
        if let Some(t) = last {
            if tmax <= t + 0.5 * self.out() {
                return None;
            }
        }
        let dt = std::fs::read_to_string(self.dir.join("DT")).ok()?;
        let end = f64::from(legacy_format::runfiles::dt_rows(&dt).last()?[0]);
        // the last step ends at or after tmax; its time, written in single precision, may
        // round below it by a few ulps
        (end >= tmax * (1.0 - 1e-6)).then_some(Frame {
            index: 0,
            time: tmax,
            path,
        })
    }

    /// Reads one particle file.
    pub fn read(&self, f: &Frame) -> Result<Snapshot> {
        let name = f.path.display().to_string();
        let text =
            legacy_format::read_text(&f.path).with_context(|| format!("{name}: cannot read"))?;
        let np = self.indat.np as usize;
        let nb = self.indat.nb as usize;
        let recs = legacy_format::part::parse_output::<f64>(&name, &text, np)?;
        // a particle with a non-finite x or z (a run that went unstable) is left out
        if let Some(nf) = NonFinite::position(&recs) {
            eprintln!("sphysics: warning: {name}: {nf}: left out");
        }
        let pos = |r: &PartRecord<f64>| r.position_is_finite().then_some([r.x, r.z]);
        let boundary: Vec<[f64; 2]> = recs[..nb].iter().filter_map(pos).collect();
        let fluid = inside_walls(&boundary, recs[nb..].iter().filter_map(pos), self.dx());
        Ok(Snapshot {
            time: f.time,
            boundary,
            fluid,
        })
    }

    /// `f` applied to every frame (in parallel), in time order; the first error stops it.
    pub fn map_frames<T: Send>(
        &self,
        f: impl Fn(&Snapshot) -> Result<T> + Sync + Send,
    ) -> Result<Vec<T>> {
        self.map_frames_at(|s, _| f(s))
    }

    /// [`RunDir::map_frames`] with the particle file each snapshot was read from.
    pub fn map_frames_at<T: Send>(
        &self,
        f: impl Fn(&Snapshot, &Path) -> Result<T> + Sync + Send,
    ) -> Result<Vec<T>> {
        let frames = self.frames();
        if frames.is_empty() {
            bail!(
                "{}: no IPART or PART_0001: expected a generated case folder, found none",
                self.dir.display()
            );
        }
        frames
            .par_iter()
            .map(|fr| self.read(fr).and_then(|s| f(&s, &fr.path)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::inside_walls;

    #[test]
    fn a_parked_lost_particle_is_not_fluid() {
        // walls of a 1 m x 0.5 m tank; a lost particle parked at x = 2 xmax, z = 0
        let walls = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.5], [1.0, 0.5]];
        let fluid = [
            [0.5, 0.1],
            [1.005, 0.2],
            [2.0, 0.0],
            [0.3, -0.5],
            [-0.2, 0.1],
        ];
        let kept = inside_walls(&walls, fluid.into_iter(), 0.01);
        assert_eq!(kept, vec![[0.5, 0.1], [1.005, 0.2]]);
        assert_eq!(
            inside_walls(&[], fluid.into_iter(), 0.01).len(),
            fluid.len()
        );
    }
}
