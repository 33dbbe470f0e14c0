//! The cell grid and its linked lists: `ini_divide`, `divide`, `keep_list`, `recover_list`,
//! `check_limits_2D` and the grid set-up of getdata.
//!
//! Each cell holds, per kind (0 = boundary, 1 = fluid), the particle indices in the order
//! `divide` appended them (ascending index). There is no per-cell capacity limit.

use super::par::PAR_MIN;
use super::particles::{Old, Particle};
use super::poute::Log;
use super::real::Real;
use legacy_format::fortran::{list_record, Item};
use rayon::prelude::*;

/// The container limits check_limits tests against.
#[derive(Debug, Clone, Copy, Default)]
pub struct Container {
    pub xmax: f32,
    pub xmin: f32,
    pub zmin: f32,
    pub xmax_d: f64,
    pub xmin_d: f64,
    pub xtrash: f32,
    pub ztrash: f32,
}

/// Common `/fast/` and the cell lists.
#[derive(Debug, Clone, Default)]
pub struct Grid {
    pub xmin: f32,
    pub xmax: f32,
    pub zmin: f32,
    pub zmax: f32,
    pub ncx: usize,
    pub ncz: usize,
    pub nct: usize,
    pub ncz_ini: usize,
    pub nct_ini: usize,
    pub zcontrol: f32,
    pub zmax_ini: f32,
    /// `1/cell` (the Fortran's `one_over_2h`)
    pub one_over_cell: f32,
    /// the side of a cell: the kernel's reach, `support * h` (2h for the Fortran's kernels)
    pub cell: f32,
    pub periodic_x: bool,
    /// `lists[kind][cell]`
    pub lists: [Vec<Vec<u32>>; 2],
    pub keep_nc: Vec<usize>,
}

/// Why the run must stop.
#[derive(Debug)]
pub struct GridError(pub String);

impl Grid {
    fn ensure(&mut self, n: usize) {
        for k in 0..2 {
            if self.lists[k].len() < n {
                self.lists[k].resize_with(n, Vec::new);
            }
        }
    }

    /// `ini_divide(kind)`: empties cells 1..nct of that kind.
    pub fn ini_divide(&mut self, kind: usize) {
        self.ensure(self.nct);
        for c in &mut self.lists[kind][..self.nct] {
            c.clear();
        }
    }

    /// `divide(n1, n2, kind)` over 0-based `range`.
    pub fn divide<K: Real>(
        &mut self,
        p: &[Particle<K>],
        range: std::ops::Range<usize>,
        kind: usize,
        itime: i32,
    ) -> Result<(), GridError> {
        self.ensure(self.nct);
        let xmin = K::from_f32(self.xmin);
        let zmin = K::from_f32(self.zmin);
        for k in range {
            let q = &p[k];
            if q.iflag == 0 {
                continue;
            }
            let dx = (q.x - xmin).to_f32();
            let dz = (q.z - zmin).to_f32();
            let mut icell = (dx * self.one_over_cell) as i32 + 1;
            let kcell = (dz * self.one_over_cell) as i32 + 1;
            if self.periodic_x && icell > self.ncx as i32 {
                icell = self.ncx as i32;
            }
            let ii = icell as i64 + (kcell as i64 - 1) * self.ncx as i64;
            if ii < 1 || ii > self.nct as i64 {
                return Err(GridError(format!(
                    "divide: particle {} at x={:?}, z={:?} falls in cell {} (icell {}, kcell {}) outside 1..{} at itime {}",
                    k + 1,
                    q.x,
                    q.z,
                    ii,
                    icell,
                    kcell,
                    self.nct,
                    itime
                )));
            }
            self.lists[kind][(ii - 1) as usize].push(k as u32);
        }
        Ok(())
    }

    /// `keep_list`: remembers the boundary counts of the fixed particles.
    pub fn keep_list(&mut self) {
        self.keep_nc = self.lists[0][..self.nct].iter().map(|c| c.len()).collect();
    }

    /// `recover_list`: restores those counts (the moving boundary particles follow).
    pub fn recover_list(&mut self) {
        self.ensure(self.nct);
        for (c, cell) in self.lists[0][..self.nct].iter_mut().enumerate() {
            let keep = self.keep_nc.get(c).copied().unwrap_or(0);
            cell.truncate(keep);
            // A count larger than the list can only come from a cell emptied by check_limits
            // and never refilled; the Fortran would then see stale entries. Not reachable
            // with fixed boundary particles, which never leave their start-up cell.
        }
    }

    /// `nc(cell, kind)`.
    #[inline(always)]
    pub fn nc(&self, cell: usize, kind: usize) -> usize {
        self.lists[kind][cell].len()
    }
}

/// Grid set-up of getdata. Returns the grid, the container and the sph.out
/// lines (container, zcontrol, grid) in order, and the stdout lines.
pub struct GridSetup {
    pub grid: Grid,
    pub container: Container,
}

#[allow(clippy::too_many_arguments)]
pub fn setup_grid<K: Real>(
    p: &[Particle<K>],
    nb: usize,
    h: f32,
    support: f32,
    periodic_x: bool,
    vnorm_mass: f32,
    dx0: f32,
    paddle_xmin: Option<f32>,
    log: &mut Log,
) -> Result<GridSetup, GridError> {
    let mut xmin = p[0].x.to_f32();
    let mut xmax = xmin;
    let mut zmin = p[0].z.to_f32();
    let mut zmax = zmin;
    let ext = |q: &Particle<K>, xmin: &mut f32, xmax: &mut f32, zmin: &mut f32, zmax: &mut f32| {
        if q.x > K::from_f32(*xmax) {
            *xmax = q.x.to_f32();
        }
        if q.x < K::from_f32(*xmin) {
            *xmin = q.x.to_f32();
        }
        if q.z > K::from_f32(*zmax) {
            *zmax = q.z.to_f32();
        }
        if q.z < K::from_f32(*zmin) {
            *zmin = q.z.to_f32();
        }
    };
    // as the Fortran: seeded from particle 1, extended over 2..nb (none when nb <= 1)
    for q in p.get(1..nb).unwrap_or(&[]) {
        ext(q, &mut xmin, &mut xmax, &mut zmin, &mut zmax);
    }
    let mut c = Container {
        xmax,
        xmin,
        zmin,
        ..Default::default()
    };
    if periodic_x {
        c.xmax = xmax + vnorm_mass * dx0;
    }
    c.xmax_d = c.xmax as f64;
    c.xmin_d = c.xmin as f64;
    log.blank_both();
    let l1 = list_record(&[
        Item::S("xmin_container, xmax_container = "),
        Item::R4(c.xmin),
        Item::R4(c.xmax),
    ]);
    let l2 = list_record(&[Item::S("zmin_container = "), Item::R4(zmin)]);
    log.both(&l1);
    log.both(&l2);
    log.blank_both();
    for q in &p[nb..] {
        ext(q, &mut xmin, &mut xmax, &mut zmin, &mut zmax);
    }
    if !periodic_x {
        xmax += 0.1 * h;
    }
    xmin -= 0.1 * h;
    zmax += 0.1 * h;
    zmin -= 0.1 * h;
    if let Some(xc) = paddle_xmin {
        if xc < xmin {
            xmin = xc;
        }
    }
    let zmax_ini = zmax;
    c.xtrash = 2.0 * xmax;
    c.ztrash = 0.0;
    let cell = support * h;
    let one_over_cell = 1.0 / cell;
    let mut ncx = ((xmax - xmin) * one_over_cell) as i32 + 1;
    let ncz = ((zmax - zmin) * one_over_cell) as i32 + 1;
    let zcontrol = zmin + (ncz as f32 * support) * h;
    log.sph(&list_record(&[
        Item::S("zcontrol "),
        Item::R4(zcontrol),
        Item::R4(zmax_ini),
    ]));
    if periodic_x {
        let ncx_min = ((c.xmax - xmin) * one_over_cell) as i32;
        if ncx > ncx_min {
            ncx = ncx_min;
        }
        log.both(&list_record(&[Item::S("Corrected ncx for X-Periodicity")]));
        for rec in [
            [Item::S("ncx, ncx_min"), Item::I(ncx), Item::I(ncx_min)],
            [
                Item::S("xmin, xmax_container"),
                Item::R4(xmin),
                Item::R4(c.xmax),
            ],
            [
                Item::S("xmin_container_double, xmax_container_double "),
                Item::R8(c.xmin_d),
                Item::R8(c.xmax_d),
            ],
        ] {
            log.out(&list_record(&rec));
        }
    }
    let nct = ncx * ncz;
    if ncx < 1 || ncz < 1 {
        return Err(GridError(format!(
            "getdata: the cell grid is empty (ncx {ncx}, ncz {ncz})"
        )));
    }
    for rec in [
        [Item::S("xmin, xmax = "), Item::R4(xmin), Item::R4(xmax)],
        [Item::S("zmin, zmax = "), Item::R4(zmin), Item::R4(zmax)],
        [Item::S("ncx/z    = "), Item::I(ncx), Item::I(ncz)],
    ] {
        log.sph(&list_record(&rec));
    }
    log.sph(&list_record(&[Item::S("nct= "), Item::I(nct)]));
    let mut g = Grid {
        xmin,
        xmax,
        zmin,
        zmax,
        ncx: ncx as usize,
        ncz: ncz as usize,
        nct: nct as usize,
        ncz_ini: ncz as usize,
        nct_ini: nct as usize,
        zcontrol,
        zmax_ini,
        one_over_cell,
        cell,
        periodic_x,
        ..Default::default()
    };
    g.ensure(g.nct);
    Ok(GridSetup {
        grid: g,
        container: c,
    })
}

/// A particle check_limits found outside the container.
#[derive(Debug, Clone, Copy)]
pub struct Lost {
    pub index: usize,
}

/// `check_limits_2D`: loses (or, periodic in x, wraps) fluid particles outside the container and
/// resizes the grid in z. Returns the number of particles lost in this call.
#[allow(clippy::too_many_arguments)]
pub fn check_limits<K: Real>(
    g: &mut Grid,
    c: &Container,
    p: &mut [Particle<K>],
    old: &mut [Old<K>],
    nb: usize,
    nbf: usize,
    time: f32,
    itime: i32,
    log: &mut Log,
) -> Result<usize, GridError> {
    let mut zmax: f32 = 0.0;
    let mut ncases = 0usize;
    let xmax_c = K::from_f32(c.xmax);
    let xmin_c = K::from_f32(c.xmin);
    let zmin_c = K::from_f32(c.zmin);
    let np = p.len();
    let outside = |q: &Particle<K>| q.iflag == 1 && (q.x > xmax_c || q.x < xmin_c || q.z < zmin_c);
    // The usual step loses no particle: then the serial pass below only takes the highest
    // fluid z, and a parallel maximum gives the same value (the highest z, rounded to
    // single precision, 0 at least; NaN never counts).
    let (top, any_out) = p[nb..]
        .par_iter()
        .with_min_len(PAR_MIN)
        .fold(
            || (0.0f32, false),
            |(z, o), q| {
                let z = if q.z > K::from_f32(z) {
                    q.z.to_f32()
                } else {
                    z
                };
                (z, o || outside(q))
            },
        )
        .reduce(|| (0.0, false), |a, b| (a.0.max(b.0), a.1 || b.1));
    let first = if any_out { nb } else { np };
    if !any_out {
        zmax = top;
    }
    for i in first..np {
        let q = &mut p[i];
        if q.z > K::from_f32(zmax) {
            zmax = q.z.to_f32();
        }
        if outside(q) {
            if g.periodic_x && q.z > zmin_c {
                wrap_x(q, c, xmax_c, xmin_c);
            } else {
                let l = list_record(&[
                    Item::S("Particle out of limits: "),
                    Item::I(i as i32 + 1),
                    Item::S("  last X position: "),
                    q.x.item(),
                    Item::S("  last Z-position: "),
                    q.z.item(),
                ]);
                log.both(&l);
                q.iflag = 0;
                ncases += 1;
                q.x = K::from_f32(c.xtrash);
                q.z = K::from_f32(c.ztrash);
                q.u = 0.0;
                q.w = 0.0;
                old[i].u = 0.0;
                old[i].w = 0.0;
            }
        }
    }
    if g.periodic_x {
        for q in &mut p[nbf..nb] {
            if q.z > K::from_f32(zmax) {
                zmax = q.z.to_f32();
            }
            if q.x > xmax_c || q.x < xmin_c {
                wrap_x(q, c, xmax_c, xmin_c);
            }
        }
    }
    let differ = zmax - g.zcontrol;
    if differ > 0.0 {
        let nn = (differ * g.one_over_cell) as i32 + 1;
        g.zmax = g.zcontrol + g.cell * nn as f32;
        let ncz = ((g.zmax - g.zmin) * g.one_over_cell) as i32 + 1;
        if ncz < 1 {
            // the highest particle is so far up (or non-finite) that the cell count overflows
            let top = (nb..np)
                .find(|&i| !p[i].z.to_f32().is_finite())
                .or_else(|| (nb..np).max_by(|&a, &b| p[a].z.to_f32().total_cmp(&p[b].z.to_f32())));
            let (who, x, z) = top
                .map(|i| (i + 1, p[i].x.to_f32(), p[i].z.to_f32()))
                .unwrap_or((0, f32::NAN, zmax));
            let what = if z.is_finite() {
                "a runaway"
            } else {
                "a non-finite"
            };
            return Err(GridError(format!(
                "particle {who} has {what} position (x {x:?}, z {z:?}): check_limits cannot grow the cell grid to it (ncz = {ncz} at itime {itime}); the run went unstable"
            )));
        }
        g.ncz = ncz as usize;
        g.nct = g.ncx * g.ncz;
        g.ensure(g.nct);
        for i in g.nct_ini..g.nct {
            g.lists[0][i].clear();
        }
    } else {
        g.zmax = g.zcontrol;
        g.nct = g.nct_ini;
        g.ncz = g.ncz_ini;
    }
    if ncases != 0 {
        log.both(&list_record(&[
            Item::S("Number "),
            Item::I(ncases as i32),
            Item::S(" time"),
            Item::R4(time),
        ]));
    }
    if ncases >= 100 {
        return Err(GridError(format!(
            "{ncases} particles left the container in one step (100 or more stop the run)"
        )));
    }
    Ok(ncases)
}

fn wrap_x<K: Real>(q: &mut Particle<K>, c: &Container, xmax_c: K, xmin_c: K) {
    if q.x > xmax_c {
        let d = q.x.to_f64() - c.xmax_d;
        q.x = K::from_f32((d + c.xmin_d) as f32);
    } else if q.x < xmin_c {
        let d = c.xmin_d - q.x.to_f64();
        q.x = K::from_f32((c.xmax_d - d) as f32);
    }
}
