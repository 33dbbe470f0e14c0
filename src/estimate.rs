//! How many particles a deck asks for and how much memory that takes, computed from the
//! answers alone (no allocation), so that `gen` and `case` refuse a deck that cannot fit
//! before they allocate anything, and `run` refuses an INDAT that claims more particles than
//! its particle file holds.
//!
//! The count is an upper estimate: every lattice the generator fills (walls, obstacles,
//! paddles, gates, bodies, fluid regions) is counted whole, with two points a cell for the BCC
//! lattice and Dalrymple's double layers.

use legacy_format::deck::{BoxFluid, Case, FillRegion, FloatingShape, Geometry, Objects, Obstacle};

/// The factor on the counted lattices that keeps the estimate an upper one.
const MARGIN: f64 = 1.25;

/// Bytes the generator holds per particle (positions, fields, the position check's grid and
/// the IPART text), rounded up.
pub const GEN_BYTES_PER_PARTICLE: f64 = 320.0;
/// Bytes a run holds per particle (state, the step's copies, cells, the threads' sums).
pub const RUN_BYTES_PER_PARTICLE: f64 = 1024.0;

/// Points of a lattice over `len_x × len_z` with spacing `dx, dz` (`per_cell` a cell), at most:
/// the generator rounds its row and column counts (`nint`, `int` plus one), so each is taken
/// as the ceiling plus one.
fn lattice(len_x: f64, len_z: f64, dx: f64, dz: f64, per_cell: f64) -> f64 {
    let nx = (len_x.abs() / dx).ceil() + 1.0;
    let nz = (len_z.abs() / dz).ceil() + 1.0;
    nx * nz * per_cell
}

/// The particle count the deck asks for, at most (`f64`: it may be far beyond any integer).
/// `None` for geometry 3 (the particles come from `INI_POS_VEL`) or a spacing that is not > 0.
pub fn particles(case: &Case) -> Option<f64> {
    let (vlx, vlz, dx, dz, objects) = match &case.geometry {
        Geometry::Box(b) => (b.vlx as f64, b.vlz as f64, b.dx, b.dz, &b.objects),
        Geometry::Beach(b) => (b.vlx as f64, b.vlz as f64, b.dx, b.dz, &b.objects),
        Geometry::External => return None,
    };
    if !(dx > 0.0 && dz > 0.0) {
        return None;
    }
    let per_cell = if case.lattice == 1 { 1.0 } else { 2.0 };
    // left, right and bottom walls, two layers each (Dalrymple's are staggered)
    let mut n = 2.0 * (2.0 * lattice(0.0, vlz, dx, dz, 1.0) + lattice(vlx, 0.0, dx, dz, 1.0));
    n += objects_count(objects, dx, dz, per_cell);
    let fill = |r: &FillRegion| lattice(r.xx_max - r.xx_min, r.zz_max - r.zz_min, dx, dz, per_cell);
    match &case.geometry {
        Geometry::Box(b) => {
            for w in &b.walls {
                n += 2.0 * lattice(0.0, w.z_wall, dx, dz, 1.0);
            }
            n += match &b.fluid {
                BoxFluid::Set(ps) => ps.len() as f64,
                BoxFluid::Fill { regions, .. } => regions.iter().map(fill).sum(),
                BoxFluid::Drop { radius, .. } => {
                    lattice(2.0 * radius, 2.0 * radius, dx, dz, per_cell)
                }
            };
        }
        Geometry::Beach(b) => {
            for r in [&b.water_flat, &b.water_slope].into_iter().flatten() {
                n += fill(r);
            }
            if let Some(w) = &b.wave {
                let h = (w.depth + w.amplitude.abs()) as f64;
                n += lattice(w.xx_max - w.xx_min, h, dx, dz, per_cell);
            }
            if let Some(w) = &b.wedge {
                let (wx, wz) = w.dxw_dzw.unwrap_or((dx, dz));
                if wx > 0.0 && wz > 0.0 {
                    let (l, h) = (w.block_length as f64, w.block_height as f64);
                    n += lattice(l, h, wx, wz, 2.0);
                }
            }
        }
        Geometry::External => {}
    }
    // a margin for what the lattices above do not see (staggered rows, the generator's own
    // rounding), so that the estimate stays above the count `gen` writes
    let n = n * MARGIN + 64.0;
    Some(if n.is_finite() { n } else { f64::INFINITY })
}

fn objects_count(o: &Objects, dx: f64, dz: f64, per_cell: f64) -> f64 {
    let mut n = 0.0;
    for ob in &o.obstacles {
        n += match ob {
            Obstacle::Rectangle(r) => {
                let d = (r.ndens as f64).abs().max(1.0);
                2.0 * lattice(
                    r.xx_max - r.xx_min,
                    r.zz_max - r.zz_min,
                    dx / d,
                    dz / d,
                    1.0,
                )
            }
            Obstacle::Trapezoid { corners } => {
                let xs = corners.iter().map(|c| c.0 as f64);
                let zs = corners.iter().map(|c| c.1 as f64);
                let (x0, x1) = (
                    xs.clone().fold(f64::MAX, f64::min),
                    xs.fold(f64::MIN, f64::max),
                );
                let (z0, z1) = (
                    zs.clone().fold(f64::MAX, f64::min),
                    zs.fold(f64::MIN, f64::max),
                );
                2.0 * lattice(x1 - x0, z1 - z0, dx, dz, 1.0)
            }
        };
    }
    for w in &o.wavemakers {
        n += 2.0 * lattice(0.0, w.zz_max - w.zz_min, dx, dz, 1.0);
    }
    for g in &o.gates {
        n += 2.0 * lattice(0.0, g.zz_max - g.zz_min, dx, dz, 1.0);
    }
    for b in &o.floating_bodies {
        let (xd, zd) = match b.shape {
            FloatingShape::Square { x_dim, z_dim } => (x_dim, z_dim),
            FloatingShape::Antifer { x_dim, z_dim, .. } => (x_dim, z_dim),
        };
        n += lattice(xd as f64, zd as f64, dx, dz, per_cell.max(2.0));
    }
    n
}

/// `MemAvailable` of `/proc/meminfo`, in bytes (`None` where there is no such file).
pub fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

/// `1.5 GB`, `300 MB`, `12 kB`.
pub fn bytes_text(b: f64) -> String {
    if !b.is_finite() {
        return "more than any machine has".into();
    }
    let units = [("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)];
    for (u, s) in units {
        if b >= s {
            return format!("{:.1} {u}", b / s);
        }
    }
    format!("{b:.0} B")
}

/// Refuses when `count` particles at `bytes_per_particle` would not fit: above `max` when it
/// is given (`--max-particles`), else above the available memory.
pub fn check_fits(
    what: &str,
    count: f64,
    bytes_per_particle: f64,
    max: Option<u64>,
) -> Result<(), String> {
    let need = count * bytes_per_particle;
    let avail = available_memory();
    let avail_text = avail
        .map(|a| format!("{} available", bytes_text(a)))
        .unwrap_or_else(|| "available memory unknown".into());
    let count_text = if count.is_finite() && count < 1e18 {
        format!("{:.0}", count)
    } else {
        "an unbounded number of".into()
    };
    let refuse = match max {
        Some(m) => count.is_nan() || count > m as f64,
        None => !count.is_finite() || avail.is_some_and(|a| need > a),
    };
    if refuse {
        let limit = match max {
            Some(m) => format!("more than --max-particles {m}"),
            None => "more than fit in memory; --max-particles N sets another limit".into(),
        };
        return Err(format!(
            "{what} asks for about {count_text} particles, needing about {} ({avail_text}): {limit}",
            bytes_text(need)
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_counts() {
        assert_eq!(lattice(1.0, 1.0, 0.5, 0.5, 1.0), 9.0);
        assert_eq!(lattice(1.0, 0.0, 0.5, 0.5, 2.0), 6.0);
        // 1.05 / 0.5 is 2.1: a third column may be written, so the count is 4 columns
        assert_eq!(lattice(1.05, 0.0, 0.5, 0.5, 1.0), 4.0);
    }

    #[test]
    fn fits() {
        assert!(check_fits("x", 10.0, 1024.0, None).is_ok());
        assert!(check_fits("x", 10.0, 1024.0, Some(5)).is_err());
        assert!(check_fits("x", f64::INFINITY, 1024.0, None).is_err());
        let e = check_fits("deck.txt", 2e8, 1024.0, Some(1000)).unwrap_err();
        assert!(
            e.contains("about 200000000 particles") && e.contains("204.8 GB"),
            "{e}"
        );
    }
}
