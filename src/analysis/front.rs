//! The surge front of a dam break and the water height at the left wall (`sphysics front`).
//!
//! Method: the body of water is the largest connected set of fluid particles, two particles
//! being linked when closer than `link` (1.5 dx by default); droplets and jets that have broken
//! away do not belong to it. The front is the largest x of that body, the height at the left
//! wall the largest z of its particles less than one spacing dx from its left-most particle
//! (particle centres, in the deck's coordinates). With `any_particle` every fluid particle counts instead (the front is
//! then the largest x of any fluid particle, as in the classic SPHysics comparisons).
//!
//! With `scale = a` (the initial column width) the rows are non-dimensional as in Martin &
//! Moyce (1952) and Koshizuka & Oka (1996): T = t·sqrt(2g/a), Z = front/a, H = height/a,
//! g = 9.81 m/s², and the CSV header is `T,Z,H` instead of `time,front,height`.

use super::run::{RunDir, Snapshot};
use super::table::{line, short, Table};
use anyhow::Result;
use legacy_format::FormatError;
use std::path::Path;

/// Gravity used for the non-dimensional time (the solver's g).
pub const G: f64 = 9.81;

/// How fronts are taken.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrontOptions {
    /// non-dimensional output with this length a (m)
    pub scale: Option<f64>,
    /// every fluid particle counts, not only the connected body of water
    pub any_particle: bool,
    /// link radius of the connected fluid (m); `None`: 1.5 dx
    pub link: Option<f64>,
}

/// One instant: time, front position and height at the left wall (dimensional in s and m, or
/// T, Z, H when scaled).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontRow {
    pub time: f64,
    pub front: f64,
    pub height: f64,
}

/// A front series and whether it is non-dimensional.
#[derive(Debug, Clone, PartialEq)]
pub struct Fronts {
    pub scaled: bool,
    pub rows: Vec<FrontRow>,
}

/// The dimensional front of one snapshot, `dx` being the run's particle spacing.
pub fn front_of(s: &Snapshot, dx: f64, opts: &FrontOptions) -> FrontRow {
    let link = opts.link.unwrap_or(1.5 * dx);
    let body: Vec<bool> = if opts.any_particle {
        vec![true; s.fluid.len()]
    } else {
        super::neighbours::largest_component(&s.fluid, link)
    };
    let inside = || {
        s.fluid
            .iter()
            .zip(&body)
            .filter(|(_, &b)| b)
            .map(|(p, _)| p)
    };
    let left = inside().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let (mut front, mut height) = (f64::NEG_INFINITY, 0.0f64);
    for p in inside() {
        front = front.max(p[0]);
        if p[0] < left + dx {
            height = height.max(p[1]);
        }
    }
    FrontRow {
        time: s.time,
        front: if front.is_finite() { front } else { 0.0 },
        height,
    }
}

/// Scales a dimensional row by the length `a`.
pub fn scaled(r: FrontRow, a: f64) -> FrontRow {
    FrontRow {
        time: r.time * (2.0 * G / a).sqrt(),
        front: r.front / a,
        height: r.height / a,
    }
}

/// The front at every output instant of the run in `dir` (IPART first, at time 0).
pub fn fronts(dir: &Path, opts: &FrontOptions) -> Result<Vec<FrontRow>> {
    if let Some(a) = opts.scale {
        anyhow::ensure!(a > 0.0, "--scale expects a positive length, found {a}");
    }
    let run = RunDir::open(dir)?;
    let dx = run.dx();
    run.map_frames(|s| {
        let r = front_of(s, dx, opts);
        match opts.scale {
            None => Ok(r),
            Some(a) => {
                let t = scaled(r, a);
                // a length so small that T, Z or H overflow (1e-310 m) scales nothing
                anyhow::ensure!(
                    t.time.is_finite() && t.front.is_finite() && t.height.is_finite(),
                    "--scale expects a length that leaves T, Z and H finite, found {} (t = {} s, front = {} m make T = {}, Z = {})",
                    short(a),
                    r.time,
                    r.front,
                    t.time,
                    t.front
                );
                Ok(t)
            }
        }
    })
}

/// The CSV text: `time,front,height` (s, m, m), or `T,Z,H` when `scaled`. A series without
/// heights (read from a `T,Z` table) is written without the height column, never as `NaN`.
pub fn to_csv(rows: &[FrontRow], scaled: bool) -> String {
    let heights = rows.iter().all(|r| r.height.is_finite());
    let mut s = String::from(match (scaled, heights) {
        (true, true) => "T,Z,H\n",
        (true, false) => "T,Z\n",
        (false, true) => "time,front,height\n",
        (false, false) => "time,front\n",
    });
    for r in rows {
        if heights {
            s.push_str(&line(&[r.time, r.front, r.height]));
        } else {
            s.push_str(&line(&[r.time, r.front]));
        }
    }
    s
}

/// A front series from a table: `time,front[,height]` (dimensional) or `T,Z[,H]` (scaled, as
/// the validation tables). Times must ascend.
pub fn from_table(t: &Table) -> std::result::Result<Fronts, FormatError> {
    let scaled = t.column(&["front"]).is_none() && t.column(&["Z"]).is_some();
    let (it, iz) = if scaled {
        (
            t.need(&["T"], "non-dimensional time")?,
            t.need(&["Z"], "front/a")?,
        )
    } else {
        (
            t.need(&["time", "t"], "time")?,
            t.need(&["front"], "front")?,
        )
    };
    let ih = t.column(if scaled { &["H"] } else { &["height"] });
    t.need_rows("fronts")?;
    let mut rows: Vec<FrontRow> = Vec::with_capacity(t.rows.len());
    for r in &t.rows {
        let time = r.values[it];
        if let Some(prev) = rows.last() {
            if time <= prev.time {
                return Err(FormatError::new(
                    &t.file,
                    r.line,
                    "ascending times",
                    format!("{time} after {}", prev.time),
                ));
            }
        }
        rows.push(FrontRow {
            time,
            front: r.values[iz],
            height: ih.map_or(f64::NAN, |k| r.values[k]),
        });
    }
    Ok(Fronts { scaled, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_ignores_a_broken_off_jet_unless_asked() {
        let dx = 0.01;
        let mut fluid: Vec<[f64; 2]> = Vec::new();
        for i in 1..=10 {
            for k in 1..=20 {
                fluid.push([i as f64 * dx, k as f64 * dx]);
            }
        }
        fluid.push([0.5, 0.02]);
        fluid.push([0.51, 0.02]);
        let s = Snapshot {
            time: 0.1,
            boundary: vec![[0.0, 0.0], [1.0, 0.0]],
            fluid,
        };
        let r = front_of(&s, dx, &FrontOptions::default());
        assert!((r.front - 0.1).abs() < 1e-12 && (r.height - 0.2).abs() < 1e-12);
        let any = FrontOptions {
            any_particle: true,
            ..Default::default()
        };
        assert_eq!(front_of(&s, dx, &any).front, 0.51);
        let z = scaled(r, 0.1);
        assert!((z.front - 1.0).abs() < 1e-12 && (z.height - 2.0).abs() < 1e-12);
        assert!((z.time - 0.1 * (2.0f64 * G / 0.1).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn reads_the_validation_header() {
        let t = Table::parse("mm.csv", "# c\nT,Z\n0.41,1.11\n0.84,1.22\n").unwrap();
        let f = from_table(&t).unwrap();
        assert!(f.scaled);
        assert_eq!(f.rows[1].front, 1.22);
        let t = Table::parse("f.csv", &to_csv(&f.rows, false)).unwrap();
        assert!(!from_table(&t).unwrap().scaled);
    }
}
