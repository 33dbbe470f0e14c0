//! The free-surface profile h(x) of a run (`sphysics surface`).
//!
//! Method: the tank is cut into bins of width `bin` (one particle spacing dx by default)
//! centred on the multiples of `bin` (the decks' fluid lattice), from the left-most to the
//! right-most wall particle; a particle belongs to the bin whose centre is nearest. A fluid particle counts as water when at least
//! `min_neighbours` other fluid particles lie within `link` (1.5 dx by default: the side and
//! diagonal neighbours of a lattice); lone droplets and pairs of them do not count. h of a bin
//! is the elevation z of the highest water particle in it (the particle's centre, in the deck's
//! coordinates: in a rectangular tank the floor's wall particles are at z = 0, so h is the depth
//! there and a still water filled to z = H gives h = H); a bin without water has h = 0.

use super::run::{RunDir, Snapshot};
use super::table::{line, short, Table};
use anyhow::Result;
use legacy_format::FormatError;
use std::path::Path;

/// How profiles are taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceOptions {
    /// bin width (m); `None`: the particle spacing dx
    pub bin: Option<f64>,
    /// neighbour radius (m); `None`: 1.5 dx
    pub link: Option<f64>,
    /// fewest fluid neighbours within `link` for a particle to count as water
    pub min_neighbours: usize,
}

impl Default for SurfaceOptions {
    fn default() -> Self {
        SurfaceOptions {
            bin: None,
            link: None,
            min_neighbours: 2,
        }
    }
}

/// h(x) at one instant, at the bin centres.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profile {
    pub time: f64,
    pub x: Vec<f64>,
    pub h: Vec<f64>,
}

impl Profile {
    /// h at `x` by linear interpolation between bin centres; `None` outside them.
    pub fn at(&self, x: f64) -> Option<f64> {
        interpolate(&self.x, &self.h, x)
    }
}

/// Linear interpolation of the table (xs ascending, ys) at `x`; `None` outside `xs`.
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> Option<f64> {
    let n = xs.len();
    if n == 0 || x < xs[0] || x > xs[n - 1] {
        return None;
    }
    let k = xs.partition_point(|&v| v <= x);
    if k == 0 {
        return Some(ys[0]);
    }
    if k == n {
        return Some(ys[n - 1]);
    }
    let (x0, x1) = (xs[k - 1], xs[k]);
    let s = if x1 > x0 { (x - x0) / (x1 - x0) } else { 0.0 };
    Some(ys[k - 1] + s * (ys[k] - ys[k - 1]))
}

/// Which fluid particles count as water (not droplets).
pub fn water(fluid: &[[f64; 2]], link: f64, min_neighbours: usize) -> Vec<bool> {
    super::neighbours::neighbour_counts(fluid, link)
        .into_iter()
        .map(|n| n >= min_neighbours)
        .collect()
}

/// The most bins one profile may have. A tank 1000 spacings long has a thousand; a bin width
/// of 1e-12 m across a 0.3 m tank would ask for 3e11 (terabytes, and as many CSV lines).
pub const MAX_BINS: usize = 1_000_000;

/// The x range the bins of a snapshot span: the wall particles' (the fluid's when there are no
/// wall particles); `None` without finite positions.
fn bin_span(s: &Snapshot) -> Option<(f64, f64)> {
    let src = if s.boundary.is_empty() {
        &s.fluid
    } else {
        &s.boundary
    };
    let lo = src.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let hi = src.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// How many bins of width `w` the span `lo..hi` takes, counted in f64 (no integer overflow for
/// any width or position).
fn bin_count(lo: f64, hi: f64, w: f64) -> f64 {
    (hi / w).round() - (lo / w).round() + 1.0
}

/// The bins of a snapshot: index of the first centre and count. Centres are the multiples of
/// `w` (the fluid lattice of the decks), from the left-most wall particle to the right-most
/// one (the fluid's extent when there are no wall particles). More than [`MAX_BINS`] give none
/// ([`profiles`] refuses them first, with the numbers).
fn bins(s: &Snapshot, w: f64) -> (i64, usize) {
    match bin_span(s) {
        Some((lo, hi)) if bin_count(lo, hi, w) <= MAX_BINS as f64 => {
            let a = (lo / w).round() as i64;
            (a, bin_count(lo, hi, w) as usize)
        }
        _ => (0, 0),
    }
}

/// The profile of one snapshot, `dx` being the run's particle spacing.
pub fn profile(s: &Snapshot, dx: f64, opts: &SurfaceOptions) -> Profile {
    let w = opts.bin.unwrap_or(dx);
    let (i0, n) = bins(s, w);
    let mut h = vec![f64::NEG_INFINITY; n];
    let ok = water(&s.fluid, opts.link.unwrap_or(1.5 * dx), opts.min_neighbours);
    for (p, _) in s.fluid.iter().zip(&ok).filter(|(_, &ok)| ok) {
        // in f64: a particle far out (a run blowing up) is no bin, not an overflow
        let i = (p[0] / w).round() - i0 as f64;
        if i >= 0.0 && i < n as f64 {
            let i = i as usize;
            h[i] = h[i].max(p[1]);
        }
    }
    Profile {
        time: s.time,
        x: (0..n).map(|i| (i0 + i as i64) as f64 * w).collect(),
        h: h.into_iter()
            .map(|v| if v.is_finite() { v } else { 0.0 })
            .collect(),
    }
}

/// Refuses a bin width that cuts the snapshot of `frame` into more than [`MAX_BINS`] bins:
/// `--bin`'s value, or INDAT's dx (`indat`, its line 22) when no `--bin` was given.
fn check_bins(s: &Snapshot, frame: &Path, indat: &Path, dx: f64, bin: Option<f64>) -> Result<()> {
    let w = bin.unwrap_or(dx);
    let Some((lo, hi)) = bin_span(s) else {
        return Ok(());
    };
    let n = bin_count(lo, hi, w);
    if n <= MAX_BINS as f64 {
        return Ok(());
    }
    let width = match bin {
        Some(b) => format!("--bin {}", short(b)),
        None => format!(
            "{}:{}: dx = {} as the bin width (no --bin given)",
            indat.display(),
            crate::validate::indat_line::DX,
            short(dx)
        ),
    };
    anyhow::bail!(
        "{width}: at most {MAX_BINS} bins across the tank, found {n:.3e} bins from x = {lo} to {hi} m in {} (give a wider --bin)",
        frame.display()
    )
}

/// The profile at every output instant of the run in `dir` (IPART first, at time 0).
pub fn profiles(dir: &Path, opts: &SurfaceOptions) -> Result<Vec<Profile>> {
    let run = RunDir::open(dir)?;
    let dx = run.dx();
    let indat = dir.join("INDAT");
    run.map_frames_at(|s, frame| {
        check_bins(s, frame, &indat, dx, opts.bin)?;
        Ok(profile(s, dx, opts))
    })
}

/// The CSV text: header `time,x,h`, one line per bin and instant.
pub fn to_csv(profiles: &[Profile]) -> String {
    let mut s = String::from("time,x,h\n");
    for p in profiles {
        for (x, h) in p.x.iter().zip(&p.h) {
            s.push_str(&line(&[p.time, *x, *h]));
        }
    }
    s
}

/// Profiles from a `time,x,h` table: consecutive rows of one time form one profile, whose x
/// must ascend.
pub fn from_table(t: &Table) -> std::result::Result<Vec<Profile>, FormatError> {
    let (it, ix, ih) = (
        t.need(&["time", "t"], "time")?,
        t.need(&["x"], "position")?,
        t.need(&["h"], "surface elevation")?,
    );
    t.need_rows("profile points")?;
    let mut out: Vec<Profile> = Vec::new();
    for r in &t.rows {
        let (time, x, h) = (r.values[it], r.values[ix], r.values[ih]);
        // a new profile starts at a later time than the last one
        if let Some(p) = out.last().filter(|p| time < p.time) {
            return Err(FormatError::new(
                &t.file,
                r.line,
                "ascending times (the rows of one time together)",
                format!("{time} after {}", p.time),
            ));
        }
        match out.last_mut() {
            Some(p) if p.time == time => {
                if x <= *p.x.last().unwrap_or(&f64::NEG_INFINITY) {
                    return Err(FormatError::new(
                        &t.file,
                        r.line,
                        format!("x ascending within time {time}"),
                        format!("x = {x} after x = {}", p.x.last().copied().unwrap_or(0.0)),
                    ));
                }
                p.x.push(x);
                p.h.push(h);
            }
            _ => out.push(Profile {
                time,
                x: vec![x],
                h: vec![h],
            }),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rectangular tank of wall particles (floor z = 0, walls x = 0 and x = len) on spacing dx.
    fn tank(len: f64, height: f64, dx: f64) -> Vec<[f64; 2]> {
        let (nx, nz) = ((len / dx).round() as usize, (height / dx).round() as usize);
        let mut b: Vec<[f64; 2]> = (0..=nx).map(|i| [i as f64 * dx, 0.0]).collect();
        for k in 1..=nz {
            b.push([0.0, k as f64 * dx]);
            b.push([len, k as f64 * dx]);
        }
        b
    }

    fn block(x: (f64, f64), z: (f64, f64), dx: f64) -> Vec<[f64; 2]> {
        let mut f = Vec::new();
        let (nx, nz) = (
            ((x.1 - x.0) / dx).round() as usize,
            ((z.1 - z.0) / dx).round() as usize,
        );
        for i in 0..=nx {
            for k in 0..=nz {
                f.push([x.0 + i as f64 * dx, z.0 + k as f64 * dx]);
            }
        }
        f
    }

    #[test]
    fn a_lone_droplet_is_not_the_surface() {
        let dx = 0.01;
        let mut fluid = block((dx, 0.5), (dx, 0.1), dx);
        fluid.push([0.25, 0.3]); // a droplet above the middle
        fluid.push([0.255, 0.31]); // and a pair of them
        fluid.push([0.3, 0.4]);
        let s = Snapshot {
            time: 0.0,
            boundary: tank(0.51, 0.5, dx),
            fluid,
        };
        let p = profile(&s, dx, &SurfaceOptions::default());
        let i = p.x.iter().position(|&x| (x - 0.25).abs() < 1e-9).unwrap();
        assert!((p.h[i] - 0.1).abs() < 1e-9, "{}", p.h[i]);
        assert!(p.h.iter().all(|&h| h < 0.1 + 1e-9));
    }

    #[test]
    fn interpolation() {
        let (xs, ys) = ([0.0, 1.0, 3.0], [0.0, 2.0, 0.0]);
        assert_eq!(interpolate(&xs, &ys, 0.5), Some(1.0));
        assert_eq!(interpolate(&xs, &ys, 2.0), Some(1.0));
        assert_eq!(interpolate(&xs, &ys, 3.0), Some(0.0));
        assert_eq!(interpolate(&xs, &ys, 3.1), None);
    }

    #[test]
    fn table_round_trip() {
        let p = vec![
            Profile {
                time: 0.0,
                x: vec![0.0, 0.01],
                h: vec![0.0, 0.2],
            },
            Profile {
                time: 0.01,
                x: vec![0.0, 0.01],
                h: vec![0.0, 0.19],
            },
        ];
        let t = Table::parse("s.csv", &to_csv(&p)).unwrap();
        assert_eq!(from_table(&t).unwrap(), p);
    }
}
