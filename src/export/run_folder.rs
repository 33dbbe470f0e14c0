//! A run folder as the exporters read it: INDAT's particle counts, the kind of every particle,
//! the particle files with the simulation time each holds, and the vorticity files.
//!
//! Particle kinds come from the counts SPHYSICS_2D reads in `getdata_2D.f`: particles 1..nbf
//! are the fixed boundary, nbf+1..nb the moving boundary (paddle, gate, wedge, floating
//! bodies), nb+1..np the fluid; `Floating_Bodies.txt` (when its first answer is 1) gives each
//! body's last particle (`nb_FB`), the first body starting after `nbfm`.
//!
//! Times: SPHYSICS_2D's `poute_2D.f` writes a DT line (and, in sph.out, a `time, dt` line) for
//! every particle file, in the order it writes them; in sph.out the main program names each
//! PART file on the line before. The time of `PART_nnnn` is taken from sph.out where that log
//! names it, otherwise from the n-th data line of DT, as `SPHYSICS2D_Plot.m` does (DT's lines
//! then match PART_0001, PART_0002, ... and the last one EPART). DETPART files also write DT
//! lines, so with DETPART files present only sph.out can tell the times. IPART is time 0.

use anyhow::{bail, Context};
use legacy_format::indat::Indat;
use legacy_format::part::{NonFinite, PartRecord};
pub use legacy_format::runfiles::{dt_rows, dt_rows_checked};
use legacy_format::sidefiles::FloatingBodiesFile;
use legacy_format::FortranReal;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// `kind` of a fluid particle (nb+1..np).
pub const KIND_FLUID: u8 = 0;
/// `kind` of a fixed boundary particle (1..nbf).
pub const KIND_FIXED: u8 = 1;
/// `kind` of a moving boundary particle that belongs to no floating body (paddle, gate, wedge).
pub const KIND_MOVING: u8 = 2;
/// `kind` of a floating-body particle.
pub const KIND_FLOATING: u8 = 3;

/// One particle file of the run and the simulation time it holds.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// `IPART`, `PART_nnnn` or `EPART`
    pub name: String,
    pub time: f32,
}

impl Frame {
    /// The number n of `PART_nnnn` (0 for IPART, None for EPART).
    pub fn number(&self) -> Option<u32> {
        if self.name == "IPART" {
            return Some(0);
        }
        part_number(&self.name)
    }
}

/// The number of `PART_nnnn` (four or more digits, as `I4.4` writes them).
pub fn part_number(name: &str) -> Option<u32> {
    let d = name.strip_prefix("PART_")?;
    if d.len() >= 4 && d.bytes().all(|b| b.is_ascii_digit()) {
        d.parse().ok()
    } else {
        None
    }
}

/// The records of a particle file: positions as f64 (exact for both position kinds), the rest
/// REAL(4) as the solver writes them.
pub type Particles = Vec<PartRecord<f64>>;

/// What the exporters know of a run folder.
#[derive(Debug, Clone)]
pub struct RunFolder {
    pub dir: PathBuf,
    pub indat: Indat,
    pub np: usize,
    /// per particle: [`KIND_FLUID`], [`KIND_FIXED`], [`KIND_MOVING`] or [`KIND_FLOATING`]
    pub kinds: Vec<u8>,
    /// per particle: its floating body (1, 2, ...) or 0; empty when the run has no bodies
    pub bodies: Vec<i32>,
}

/// The path of the INDAT in the run folder `dir`, or an error that names it, gives `advice`
/// and the `sphysics` subcommand `command` that writes one.
pub fn indat_in(dir: &Path, advice: &str, command: &str) -> anyhow::Result<PathBuf> {
    let ip = dir.join("INDAT");
    // a folder of that name is not the file a run reads, and "not found" would mislead
    if ip.is_dir() {
        bail!(
            "{}: a folder, expected the INDAT file; {advice} (sphysics {command} DECK --dir {})",
            ip.display(),
            dir.display()
        );
    }
    if !ip.is_file() {
        bail!(
            "{}: not found; {advice} (sphysics {command} DECK --dir {})",
            ip.display(),
            dir.display()
        );
    }
    Ok(ip)
}

fn read_text(p: &Path) -> anyhow::Result<String> {
    let b =
        legacy_format::read_bytes(p).with_context(|| format!("{}: cannot read", p.display()))?;
    Ok(String::from_utf8_lossy(&b).into_owned())
}

impl RunFolder {
    /// Reads INDAT and `Floating_Bodies.txt` of the run in `dir`.
    pub fn open(dir: &Path) -> anyhow::Result<Self> {
        if dir.exists() && !dir.is_dir() {
            bail!("{}: not a folder (give the run's folder)", dir.display());
        }
        if !dir.is_dir() {
            bail!("{}: no such folder", dir.display());
        }
        let ip = indat_in(dir, "give the folder of a run", "case")?;
        let indat = Indat::parse(&ip.display().to_string(), &read_text(&ip)?)?;
        crate::validate::indat_counts(&ip.display().to_string(), &indat)?;
        let (np, nb, nbf) = (indat.np as usize, indat.nb as usize, indat.nbf as usize);
        let mut kinds = vec![KIND_FLUID; np];
        kinds[..nbf].fill(KIND_FIXED);
        kinds[nbf..nb].fill(KIND_MOVING);
        let bodies = body_numbers(dir, nb)?;
        for (k, &b) in kinds.iter_mut().zip(&bodies) {
            if b > 0 {
                *k = KIND_FLOATING;
            }
        }
        Ok(RunFolder {
            dir: dir.to_path_buf(),
            indat,
            np,
            kinds,
            bodies: if bodies.iter().any(|&b| b > 0) {
                let mut v = bodies;
                v.resize(np, 0);
                v
            } else {
                Vec::new()
            },
        })
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// The particle files present (IPART, PART_nnnn by number, EPART) with their times.
    pub fn frames(&self) -> anyhow::Result<Vec<Frame>> {
        let mut parts: Vec<(u32, String)> = Vec::new();
        let mut detpart = false;
        let mut epart = false;
        let mut ipart = false;
        let entries = std::fs::read_dir(&self.dir)
            .with_context(|| format!("{}: cannot list the folder", self.dir.display()))?;
        for e in entries.filter_map(|e| e.ok()) {
            let name = e.file_name().to_string_lossy().into_owned();
            if !e.path().is_file() {
                // a folder named as a particle file would leave its instant out unsaid
                let particle = part_number(&name).is_some() || name == "IPART" || name == "EPART";
                if particle && e.path().is_dir() {
                    bail!(
                        "{}: expected a particle file, found a folder",
                        e.path().display()
                    );
                }
                continue;
            }
            if let Some(n) = part_number(&name) {
                parts.push((n, name));
            } else if name == "EPART" {
                epart = true;
            } else if name == "IPART" {
                ipart = true;
            } else if name.starts_with("DETPART_") {
                detpart = true;
            }
        }
        parts.sort();
        let times = output_times(&self.dir, !detpart)?;
        let mut frames = Vec::with_capacity(parts.len() + 2);
        if ipart {
            frames.push(Frame {
                name: "IPART".into(),
                time: 0.0,
            });
        }
        let names = parts
            .into_iter()
            .map(|(_, n)| n)
            .chain(epart.then(|| "EPART".to_string()));
        for name in names {
            let Some(&time) = times.get(&name) else {
                bail!(
                    "{}: no output time for it: sph.out does not name it{}",
                    self.path(&name).display(),
                    if detpart {
                        " (and DT's lines cannot be matched to the PART files while DETPART files interleave them)"
                    } else {
                        " and DT has no line for it"
                    }
                );
            };
            frames.push(Frame { name, time });
        }
        Ok(frames)
    }

    /// Reads the np records of the particle file `name`. A field may hold a non-finite value
    /// (`NaN`, `Infinity`, `-Infinity`, as gfortran writes them when a run goes unstable):
    /// [`NonFinite::any_field`] tells which records do, [`warn_non_finite`] says so.
    pub fn particles(&self, name: &str) -> anyhow::Result<Particles> {
        let p = self.path(name);
        let text = read_text(&p)?;
        Ok(legacy_format::part::parse_output::<f64>(
            &p.display().to_string(),
            &text,
            self.np,
        )?)
    }

    /// The vorticity file of a particle file, when the run writes vorticity (INDAT's
    /// `i_vort = 1`): `VORT_nnnn` for `PART_nnnn`, and `fort.34` for EPART (gfortran's name for
    /// the unit SPHYSICS_2D writes EPART's vorticity to).
    pub fn vorticity_file(&self, name: &str) -> Option<PathBuf> {
        if self.indat.i_vort != 1 {
            return None;
        }
        let f = if name == "EPART" {
            "fort.34".to_string()
        } else {
            format!("VORT_{}", name.strip_prefix("PART_")?)
        };
        Some(self.path(&f)).filter(|p| p.is_file())
    }

    /// The vorticity of particle file `name` (np `E16.8` lines), if the run wrote it.
    pub fn vorticity(&self, name: &str) -> anyhow::Result<Option<Vec<f32>>> {
        let Some(p) = self.vorticity_file(name) else {
            return Ok(None);
        };
        let text = read_text(&p)?;
        let mut lines = text.lines();
        let mut v = Vec::with_capacity(self.np);
        for n in 1..=self.np {
            let Some(l) = lines.next() else {
                bail!(
                    "{}:{n}: {} vorticity values (one E16.8 per line), found end of file",
                    p.display(),
                    self.np
                );
            };
            match f32::parse_field_or_non_finite(l.trim()) {
                Some(x) => v.push(x),
                None => bail!(
                    "{}:{n}: a vorticity value (E16.8), found {:?}",
                    p.display(),
                    l
                ),
            }
        }
        Ok(Some(v))
    }
}

/// One `sphysics: warning:` line on stderr for a particle file with non-finite values:
/// `PATH: N particles with a non-finite field (the first: line L, field K NAME = NaN): DONE`,
/// `done` saying what the command does with them. Nothing when `nf` is `None`.
pub fn warn_non_finite(path: &Path, nf: Option<NonFinite>, done: &str) {
    if let Some(nf) = nf {
        eprintln!("sphysics: warning: {}: {nf}: {done}", path.display());
    }
}

/// One `sphysics: warning:` line on stderr for the non-finite values among `values` (line in
/// the file `path`, value) of a file of one value per particle, such as a VORT file:
/// `PATH: N vorticity values not finite (the first: line L = NaN): DONE`. Nothing when all are
/// finite.
pub fn warn_non_finite_values(
    path: &Path,
    what: &str,
    values: impl Iterator<Item = (usize, f64)>,
    done: &str,
) {
    let mut bad = values.filter(|(_, v)| !v.is_finite());
    if let Some((line, v)) = bad.next() {
        let n = 1 + bad.count();
        let v = legacy_format::fortran::e16_8_f64(v);
        eprintln!(
            "sphysics: warning: {}: {n} {what} value{} not finite (the first: line {line} = {}): {done}",
            path.display(),
            if n == 1 { "" } else { "s" },
            v.trim()
        );
    }
}

/// Per particle 0..nb: its floating body (1-based) or 0, from `Floating_Bodies.txt`.
fn body_numbers(dir: &Path, nb: usize) -> anyhow::Result<Vec<i32>> {
    let p = dir.join("Floating_Bodies.txt");
    let mut v = vec![0; nb];
    if !p.is_file() {
        return Ok(v);
    }
    let f = FloatingBodiesFile::<f64>::parse(&p.display().to_string(), &read_text(&p)?)?;
    if f.first_answer != 1 {
        return Ok(v);
    }
    let mut start = f.nbfm.max(0) as usize;
    for b in &f.bodies {
        let end = b.nb_fb.max(0) as usize;
        if end > nb || end < start {
            bail!(
                "{}: body {} ends at particle {}, expected {start}..={nb}",
                p.display(),
                b.num_fb,
                b.nb_fb
            );
        }
        v[start..end].fill(b.num_fb);
        start = end;
    }
    Ok(v)
}

/// The time of every PART_nnnn (and EPART) the logs tell: sph.out first, then DT's lines in
/// order when `dt_in_order` (no DETPART output interleaves them). A DT with a line that is not
/// four reals (garbage, a last line cut short) is not used, with a warning naming the line:
/// skipping the line would give every later PART file the time of the next.
pub fn output_times(dir: &Path, dt_in_order: bool) -> anyhow::Result<HashMap<String, f32>> {
    let mut times = HashMap::new();
    if dt_in_order {
        let p = dir.join("DT");
        if p.is_file() {
            match dt_rows_checked(&p.display().to_string(), &read_text(&p)?) {
                Ok(rows) => {
                    for (k, (_, r)) in rows.iter().enumerate() {
                        times.insert(format!("PART_{:04}", k + 1), r[0]);
                    }
                    if let Some((_, last)) = rows.last() {
                        times.insert("EPART".to_string(), last[0]);
                    }
                }
                Err(e) => eprintln!(
                    "sphysics: warning: {e}: DT's lines are not matched to the PART files, whose times come from sph.out alone"
                ),
            }
        }
    }
    let p = dir.join("sph.out");
    if p.is_file() {
        times.extend(sph_out_times(&read_text(&p)?));
    }
    Ok(times)
}

/// The times sph.out gives: the `time, dt` line after a line naming `PART_nnnn` is that file's
/// time; the last unnamed one before `End` is EPART's.
pub fn sph_out_times(text: &str) -> HashMap<String, f32> {
    let mut out = HashMap::new();
    let mut named: Option<String> = None;
    let mut last_unnamed: Option<f32> = None;
    for l in text.lines().map(str::trim) {
        if part_number(l).is_some() {
            named = Some(l.to_string());
        } else if let Some(rest) = l.strip_prefix("time, dt") {
            let Some(t) = rest.split_whitespace().next().and_then(f32::parse_field) else {
                continue;
            };
            match named.take() {
                Some(n) => {
                    out.insert(n, t);
                    last_unnamed = None;
                }
                None => last_unnamed = Some(t),
            }
        } else if l == "End" {
            if let Some(t) = last_unnamed.take() {
                out.insert("EPART".to_string(), t);
            }
        }
    }
    out
}

// the literals are the values as the Fortran prints them (9 significant digits)
#[cfg(test)]
#[allow(clippy::excessive_precision)]
mod tests {
    use super::*;

    #[test]
    fn part_numbers() {
        assert_eq!(part_number("PART_0001"), Some(1));
        assert_eq!(part_number("PART_12345"), Some(12345));
        assert_eq!(part_number("PART_01"), None);
        assert_eq!(part_number("PART_0001.vtu"), None);
        assert_eq!(part_number("DETPART_0001"), None);
    }

    /// sph.out names PART files; DETPART's poute lines come unnamed; EPART's is the last
    /// unnamed one before `End`.
    #[test]
    fn times_from_sph_out() {
        let log = " PART_0001                               \n\
                   \x20In poute_2D, itime =           10\n\
                   \x20time, dt    1.00000005E-03   1.00000005E-04   ok\n\
                   \x20In poute_2D, itime =           11\n\
                   \x20time, dt    1.10000002E-03   1.00000005E-04   ok\n\
                   \x20PART_0002\n\
                   \x20time, dt    2.00000009E-03   1.00000005E-04   ok\n\
                   \x20time, dt    2.50000009E-03   1.00000005E-04   ok\n\
                   \x20End \n";
        let t = sph_out_times(log);
        assert_eq!(t.len(), 3);
        assert_eq!(t["PART_0001"], 1.00000005E-03);
        assert_eq!(t["PART_0002"], 2.00000009E-03);
        assert_eq!(t["EPART"], 2.50000009E-03);
    }

    #[test]
    fn dt_lines() {
        let dt = " time dt1 dt2 dt_new\n   2.03292146E-02   2.04347335E-02   8.49752745E-04   1.69950552E-04\n";
        let r = dt_rows(dt);
        assert_eq!(r.len(), 1);
        assert_eq!(r[0][0], 2.03292146E-02);
        assert_eq!(r[0][3], 1.69950552E-04);
    }

    /// DT's n-th data line is PART_n's time, its last EPART's; a DT with a line that is not
    /// four reals gives no time at all (skipping the line would shift every later one).
    #[test]
    fn times_from_dt_and_not_from_a_dt_with_a_bad_line() {
        let dir = std::env::temp_dir().join(format!("sphysics-dt-times-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let line = |t: &str| format!("   {t}   2.04347335E-02   8.49752745E-04   1.69950552E-04\n");
        let good = format!(
            " time dt1 dt2 dt_new\n{}{}",
            line("1.0E-02"),
            line("2.0E-02")
        );
        std::fs::write(dir.join("DT"), &good).unwrap();
        let t = output_times(&dir, true).unwrap();
        assert_eq!((t["PART_0001"], t["PART_0002"]), (1.0E-02, 2.0E-02));
        assert_eq!(t["EPART"], 2.0E-02);
        let bad = format!(
            " time dt1 dt2 dt_new\n{}garbage\n{}",
            line("1.0E-02"),
            line("2.0E-02")
        );
        std::fs::write(dir.join("DT"), bad).unwrap();
        assert!(output_times(&dir, true).unwrap().is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
