//! The fast engine (`--engine fast`): the same physics as the parity engine, evaluated in
//! another layout and order, so its files are no longer byte-identical to the Fortran's.
//!
//! Only the particle layout and the pair evaluation differ; everything else (time steppers,
//! EoS, density filters, moving boundaries, outputs, checkpoint) is the parity engine's code.
//! At every force evaluation (`ac`):
//! - the active particles are sorted by cell (a counting sort over a grid of cells as wide as
//!   the kernel's support, stable, so the order depends only on the positions) into a
//!   structure of f32 arrays;
//! - each particle gathers the sum over its own neighbours, in the rows of three cells below,
//!   at and above it (each row is one contiguous run of the sorted arrays): no write
//!   conflicts, and every particle sums its terms in a fixed order, so the result is the same
//!   bytes on any number of threads;
//! - a pair term is the parity engine's own formula ([`super::boundary::prelude_of`],
//!   [`super::boundary::pair_sums`], the kernel's `eval`, the viscosity's `pair`): the
//!   neighbours that pass the distance test are first copied side by side, then every
//!   neighbour's terms are computed independently (a loop without a running sum, which the
//!   compiler vectorises; 8-wide with AVX2), then added in neighbour order;
//! - rayon shares out blocks of consecutive sorted particles (blocks of cells).
//!
//! Options: Dalrymple's boundary (IBC = 2) without floating bodies, kernels 1, 2, 3 and 5,
//! artificial and laminar viscosity, predictor–corrector and symplectic steps, any EoS, the
//! Shepard and MLS filters, the gate, paddles and wedge. Anything else is refused by
//! [`check`] before a file is written.

use super::ac::{ac_begin, ac_end, PairConsts, Periodic};
use super::boundary::{pair_sums, prelude_of};
use super::cells::Grid;
use super::getdata::Config;
use super::kernels::Kernel;
use super::particles::{Acc, Particle, Rates};
use super::real::Real;
use super::viscosity::Viscosity;
use anyhow::bail;
use rayon::prelude::*;

/// The engine `run`, `case` and `study` use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Engine {
    /// byte-identical to SPHysics at any thread count
    #[default]
    Parity,
    /// cell-sorted f32 arrays, gathered pair sums (see [`super::fast`])
    Fast,
}

/// Padding particles after the sorted ones.
const LANES: usize = 8;
/// Sorted particles per rayon task.
const BLOCK: usize = 256;
/// More cells than this (a run blowing up) and the outermost particles share edge cells.
const MAX_CELLS: usize = 1 << 22;

/// Refuses, before any file is written, the options the fast engine does not evaluate.
pub fn check(cfg: &Config, floating_bodies: bool) -> anyhow::Result<()> {
    let ind = &cfg.ind;
    let refuse = |what: String| -> anyhow::Result<()> {
        bail!("{what} is not in the fast engine; use the default engine (leave out --engine fast)")
    };
    if !matches!(ind.i_kernel, 1 | 2 | 3 | 5 | 6) {
        return refuse(format!("INDAT line 1: kernel i_kernel = {}", ind.i_kernel));
    }
    if !matches!(ind.i_algorithm, 1 | 3) {
        let name = match ind.i_algorithm {
            2 => "Verlet",
            4 => "Beeman",
            _ => "unknown",
        };
        return refuse(format!(
            "INDAT line 2: time stepping i_algorithm = {} ({name})",
            ind.i_algorithm
        ));
    }
    if !matches!(ind.i_viscos, 1 | 2) {
        return refuse(format!(
            "INDAT line 4: viscosity i_viscos = {} (laminar + SPS)",
            ind.i_viscos
        ));
    }
    if ind.ibc != 2 {
        return refuse(format!(
            "INDAT line 5: boundary IBC = {} (Monaghan's repulsive boundary)",
            ind.ibc
        ));
    }
    if cfg.periodic_x {
        return refuse("INDAT line 6: x-periodic boundaries (i_periodicOBs(1) = 1)".into());
    }
    if ind.i_kernel_correction != 0 {
        return refuse(format!(
            "INDAT line 38: kernel correction i_kernelcorrection = {}",
            ind.i_kernel_correction
        ));
    }
    if ind.i_riemann_solver != 0 {
        return refuse(format!(
            "INDAT line 39: Riemann solver iRiemannSolver = {}",
            ind.i_riemann_solver
        ));
    }
    if floating_bodies {
        return refuse("Floating_Bodies.txt: floating bodies".into());
    }
    Ok(())
}

/// The cell-sorted particles (f32 structure of arrays) and the per-particle sums.
#[derive(Debug, Default)]
pub struct FastEngine {
    x: Vec<f32>,
    z: Vec<f32>,
    u: Vec<f32>,
    w: Vec<f32>,
    rho: Vec<f32>,
    p: Vec<f32>,
    pm: Vec<f32>,
    cs: Vec<f32>,
    pr: Vec<f32>,
    pvol: Vec<f32>,
    /// 1 for a boundary particle
    bnd: Vec<u32>,
    /// the particle's index in the run's arrays
    idx: Vec<u32>,
    /// cell of every run particle (scratch of the sort)
    cell: Vec<u32>,
    /// first sorted particle of every cell, and one past the last
    start: Vec<u32>,
    ncx: usize,
    ncz: usize,
    /// the sums of every sorted particle: ax, az, ar, ux, wx, ate, curl_a, curl_b
    out: Vec<[f32; 8]>,
}

/// What one particle's gather reads of the grid.
struct View<'a> {
    e: &'a FastEngine,
    c: &'a PairConsts,
    vort: bool,
}

impl FastEngine {
    /// Bytes held per particle (capacities of the arrays).
    pub fn bytes(&self) -> usize {
        let f = |v: &Vec<f32>| v.capacity() * 4;
        f(&self.x)
            + f(&self.z)
            + f(&self.u)
            + f(&self.w)
            + f(&self.rho)
            + f(&self.p)
            + f(&self.pm)
            + f(&self.cs)
            + f(&self.pr)
            + f(&self.pvol)
            + self.bnd.capacity() * 4
            + self.idx.capacity() * 4
            + self.cell.capacity() * 4
            + self.start.capacity() * 4
            + self.out.capacity() * 32
    }

    /// Counting sort of the active particles by cell, into the arrays (padded by `LANES`
    /// far-away particles so that a lane group never reads past the end).
    fn sort<K: Real>(&mut self, p: &[Particle<K>], nb: usize, cell_w: f32) {
        let (mut x0, mut z0, mut x1, mut z1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
        for q in p.iter().filter(|q| q.iflag != 0) {
            let (x, z) = (q.x.to_f32(), q.z.to_f32());
            if x.is_finite() && z.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                z0 = z0.min(z);
                z1 = z1.max(z);
            }
        }
        if x0 > x1 {
            (x0, x1, z0, z1) = (0.0, 0.0, 0.0, 0.0);
        }
        let inv = 1.0 / cell_w as f64;
        let span = |a: f32, b: f32| ((b as f64 - a as f64) * inv).floor().max(0.0) + 1.0;
        let (mut sx, mut sz) = (span(x0, x1), span(z0, z1));
        if sx * sz > MAX_CELLS as f64 {
            let f = (sx * sz / MAX_CELLS as f64).sqrt();
            sx = (sx / f).max(1.0);
            sz = (sz / f).max(1.0);
        }
        let (ncx, ncz) = (sx as usize, sz as usize);
        let (x0, z0) = (x0 as f64, z0 as f64);
        self.ncx = ncx;
        self.ncz = ncz;
        let ncell = ncx * ncz;
        self.cell.clear();
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        for q in p {
            if q.iflag == 0 {
                self.cell.push(u32::MAX);
                continue;
            }
            let cx = (((q.x.to_f64() - x0) * inv) as usize).min(ncx - 1);
            let cz = (((q.z.to_f64() - z0) * inv) as usize).min(ncz - 1);
            let k = cz * ncx + cx;
            self.cell.push(k as u32);
            self.start[k + 1] += 1;
        }
        for k in 0..ncell {
            self.start[k + 1] += self.start[k];
        }
        let n = self.start[ncell] as usize;
        let m = n + LANES;
        for v in [
            &mut self.x,
            &mut self.z,
            &mut self.u,
            &mut self.w,
            &mut self.rho,
            &mut self.p,
            &mut self.pm,
            &mut self.cs,
            &mut self.pr,
            &mut self.pvol,
        ] {
            v.clear();
            v.resize(m, 0.0);
        }
        // far away from everything, so that padding lanes never pass the distance test
        self.x[n..].fill(f32::MAX);
        self.z[n..].fill(f32::MAX);
        self.rho[n..].fill(1.0);
        self.bnd.clear();
        self.bnd.resize(m, 0);
        self.idx.clear();
        self.idx.resize(n, 0);
        let mut next: Vec<u32> = self.start[..ncell].to_vec();
        for (i, (q, &k)) in p.iter().zip(&self.cell).enumerate() {
            if k == u32::MAX {
                continue;
            }
            let s = next[k as usize] as usize;
            next[k as usize] += 1;
            self.x[s] = q.x.to_f32();
            self.z[s] = q.z.to_f32();
            self.u[s] = q.u;
            self.w[s] = q.w;
            self.rho[s] = q.rho;
            self.p[s] = q.p;
            self.pm[s] = q.pm;
            self.cs[s] = q.cs;
            self.pr[s] = q.pr;
            self.pvol[s] = q.pvol;
            self.bnd[s] = (i < nb) as u32;
            self.idx[s] = i as u32;
        }
    }

    /// `ac_main` in the fast layout: the same start and end, the pair sums gathered. Returns
    /// the new `visc_dt` and the number of interacting pairs (each counted once).
    #[allow(clippy::too_many_arguments)]
    pub fn ac<K: Real, Kern: Kernel, Visc: Viscosity>(
        &mut self,
        g: &Grid,
        p: &mut [Particle<K>],
        acc: &mut [Acc],
        rates: &mut [Rates],
        c: &PairConsts,
        per: &Periodic,
        nstart: usize,
        eps: f32,
        visc_dt: f32,
        vort: bool,
    ) -> (f32, u64) {
        ac_begin::<K, Kern>(g, p, acc, c, per, 0, nstart, vort);
        self.sort(p, c.nb, c.kc.reach2.sqrt());
        let n = self.idx.len();
        let mut out = std::mem::take(&mut self.out);
        out.clear();
        out.resize(n, [0.0; 8]);
        let view = View { e: self, c, vort };
        #[cfg(target_arch = "x86_64")]
        let avx2 = std::is_x86_feature_detected!("avx2");
        #[cfg(not(target_arch = "x86_64"))]
        let avx2 = false;
        let (vd, evals) = out
            .par_chunks_mut(BLOCK)
            .enumerate()
            .map_init(Nbrs::default, |nb, (b, chunk)| {
                let mut vd = f32::MIN;
                let mut evals = 0u64;
                for (k, o) in chunk.iter_mut().enumerate() {
                    let (v, e) = view.gather::<Kern, Visc>(b * BLOCK + k, o, nb, avx2);
                    vd = vd.max(v);
                    evals += e;
                }
                (vd, evals)
            })
            .reduce(|| (f32::MIN, 0), |a, b| (a.0.max(b.0), a.1 + b.1));
        for (s, o) in out.iter().enumerate() {
            let a = &mut acc[self.idx[s] as usize];
            a.ax = o[0];
            a.az = o[1];
            a.ar = o[2];
            a.ux = o[3];
            a.wx = o[4];
            a.ate = o[5];
            if vort {
                a.curl_a = o[6];
                a.curl_b = o[7];
            }
        }
        self.out = out;
        ac_end(p, acc, rates, c, nstart, eps);
        (if vd > visc_dt { vd } else { visc_dt }, evals / 2)
    }
}

/// One thread's scratch: the sorted indices of the current particle's neighbours (phase 1),
/// padded to a whole number of lane groups.
#[derive(Default)]
struct Nbrs {
    idx: Vec<u32>,
}

/// One lane group of neighbours, copied side by side: every field as an array of `LANES`.
#[derive(Clone, Copy)]
struct Lanes {
    x: [f32; LANES],
    z: [f32; LANES],
    u: [f32; LANES],
    w: [f32; LANES],
    rho: [f32; LANES],
    p: [f32; LANES],
    pm: [f32; LANES],
    cs: [f32; LANES],
    pr: [f32; LANES],
    pvol: [f32; LANES],
    bnd: [u32; LANES],
    /// a neighbour (false: a padding lane)
    live: [bool; LANES],
}

impl View<'_> {
    /// The sums of sorted particle `s` over its neighbours; returns its largest `visc_dt`
    /// candidate and the number of neighbours. On x86-64 with AVX2 the same code is compiled
    /// for 8-wide vectors (the same operations in the same order: the same bytes).
    #[inline(always)]
    fn gather<Kern: Kernel, Visc: Viscosity>(
        &self,
        s: usize,
        o: &mut [f32; 8],
        nb: &mut Nbrs,
        avx2: bool,
    ) -> (f32, u64) {
        #[cfg(target_arch = "x86_64")]
        if avx2 {
            // SAFETY: the CPU has AVX2 (checked by the caller)
            return unsafe { self.gather_avx2::<Kern, Visc>(s, o, nb) };
        }
        let _ = avx2;
        self.gather_body::<Kern, Visc>(s, o, nb)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn gather_avx2<Kern: Kernel, Visc: Viscosity>(
        &self,
        s: usize,
        o: &mut [f32; 8],
        nb: &mut Nbrs,
    ) -> (f32, u64) {
        self.gather_body::<Kern, Visc>(s, o, nb)
    }

    /// Phase 1: the indices of the neighbours (the distance test; fluid–fluid and
    /// fluid–boundary pairs), compacted without branches; phase 2: lane groups of `LANES`
    /// neighbours, copied side by side, every lane's terms computed independently by the
    /// parity engine's pair formulas (a fixed-width loop the compiler can vectorise) and added
    /// into one running sum per lane; phase 3: the lanes added in lane order. The order of
    /// every addition depends only on the sorted order, never on the threads.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn gather_body<Kern: Kernel, Visc: Viscosity>(
        &self,
        s: usize,
        o: &mut [f32; 8],
        nb: &mut Nbrs,
    ) -> (f32, u64) {
        let e = self.e;
        let c = self.c;
        let reach2 = c.kc.reach2;
        let (ncx, ncz) = (e.ncx, e.ncz);
        let k = e.cell_of(s);
        let (cx, cz) = (k % ncx, k / ncx);
        let pi = e.particle(s);
        let bi = e.bnd[s];
        let (xa, xb) = (cx.saturating_sub(1), (cx + 1).min(ncx - 1));
        let rows = cz.saturating_sub(1)..=(cz + 1).min(ncz - 1);
        let span = |rz: usize| {
            (
                e.start[rz * ncx + xa] as usize,
                e.start[rz * ncx + xb + 1] as usize,
            )
        };
        let candidates: usize = rows
            .clone()
            .map(|rz| {
                let (a, b) = span(rz);
                b - a
            })
            .sum();
        if nb.idx.len() < candidates + LANES {
            nb.idx.resize(candidates + LANES, 0);
        }
        let buf = &mut nb.idx[..];
        let mut m = 0usize;
        for rz in rows {
            let (a, b) = span(rz);
            let (xs, zs, bs) = (&e.x[a..b], &e.z[a..b], &e.bnd[a..b]);
            for (l, ((&xj, &zj), &bj)) in xs.iter().zip(zs).zip(bs).enumerate() {
                let drx = pi.x - xj;
                let drz = pi.z - zj;
                let rr2 = drx * drx + drz * drz;
                let keep = rr2 < reach2 && rr2 > 1.0e-18 && (bi & bj) == 0;
                buf[m] = (a + l) as u32;
                m += keep as usize;
            }
        }
        // the lanes past the last neighbour read a valid particle and are masked out
        let mut sum = [[0.0f32; LANES]; 8];
        let mut vmax = [f32::MIN; LANES];
        let zero_tau = [0.0f32; 3];
        // the vorticity test of pair_sums reads only whether each index is below nb
        let side = |b: u32| if b != 0 { 0 } else { c.nb };
        let side_i = side(bi);
        let mut g = 0;
        while g < m {
            let mut ln = Lanes {
                x: [0.0; LANES],
                z: [0.0; LANES],
                u: [0.0; LANES],
                w: [0.0; LANES],
                rho: [1.0; LANES],
                p: [0.0; LANES],
                pm: [0.0; LANES],
                cs: [0.0; LANES],
                pr: [0.0; LANES],
                pvol: [0.0; LANES],
                bnd: [0; LANES],
                live: [false; LANES],
            };
            for l in 0..LANES {
                let j = buf[g + l] as usize;
                ln.x[l] = e.x[j];
                ln.z[l] = e.z[j];
                ln.u[l] = e.u[j];
                ln.w[l] = e.w[j];
                ln.rho[l] = e.rho[j];
                ln.p[l] = e.p[j];
                ln.pm[l] = e.pm[j];
                ln.cs[l] = e.cs[j];
                ln.pr[l] = e.pr[j];
                ln.pvol[l] = e.pvol[j];
                ln.bnd[l] = e.bnd[j];
                ln.live[l] = g + l < m;
            }
            let mut t = [[0.0f32; LANES]; 8];
            let mut vd = [f32::MIN; LANES];
            for l in 0..LANES {
                let pj = Particle {
                    x: ln.x[l],
                    z: ln.z[l],
                    u: ln.u[l],
                    w: ln.w[l],
                    rho: ln.rho[l],
                    p: ln.p[l],
                    pm: ln.pm[l],
                    cs: ln.cs[l],
                    te: 0.0,
                    pr: ln.pr[l],
                    pvol: ln.pvol[l],
                    one_over_rho: 0.0,
                    iflag: 1,
                };
                let drx = pi.x - pj.x;
                let drz = pi.z - pj.z;
                let rr2 = drx * drx + drz * drz;
                let (pre, v) = prelude_of::<f32, Kern>(c, &pi, &pj, drx, drz, rr2, |_, fx, fz| {
                    (fx, fz, fx, fz)
                });
                let mut ai = Acc::default();
                let mut aj = Acc::default();
                pair_sums::<f32, Visc, false>(
                    c,
                    self.vort,
                    &pi,
                    &pj,
                    side_i,
                    side(ln.bnd[l]),
                    &pre,
                    &mut ai,
                    &mut aj,
                    &zero_tau,
                    &zero_tau,
                );
                let live = ln.live[l];
                let pick = |x: f32| if live { x } else { 0.0 };
                t[0][l] = pick(ai.ax);
                t[1][l] = pick(ai.az);
                t[2][l] = pick(ai.ar);
                t[3][l] = pick(ai.ux);
                t[4][l] = pick(ai.wx);
                t[5][l] = pick(ai.ate);
                t[6][l] = pick(ai.curl_a);
                t[7][l] = pick(ai.curl_b);
                vd[l] = if live { v } else { f32::MIN };
            }
            for f in 0..8 {
                for l in 0..LANES {
                    sum[f][l] += t[f][l];
                }
            }
            for l in 0..LANES {
                vmax[l] = vmax[l].max(vd[l]);
            }
            g += LANES;
        }
        for (f, lanes) in o.iter_mut().zip(&sum) {
            *f = lanes.iter().fold(0.0, |a, &b| a + b);
        }
        let v = vmax.iter().fold(f32::MIN, |a, &b| a.max(b));
        (v, m as u64)
    }
}

impl FastEngine {
    /// The cell of sorted particle `s`.
    #[inline(always)]
    fn cell_of(&self, s: usize) -> usize {
        self.cell[self.idx[s] as usize] as usize
    }

    /// Sorted particle `s` as the pair formulas read it.
    #[inline(always)]
    fn particle(&self, s: usize) -> Particle<f32> {
        Particle {
            x: self.x[s],
            z: self.z[s],
            u: self.u[s],
            w: self.w[s],
            rho: self.rho[s],
            p: self.p[s],
            pm: self.pm[s],
            cs: self.cs[s],
            te: 0.0,
            pr: self.pr[s],
            pvol: self.pvol[s],
            one_over_rho: 0.0,
            iflag: 1,
        }
    }
}
