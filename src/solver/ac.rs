//! The pair sweep (`ac_2D.f`, and the identical traversals of `ac_Shepard`/`ac_MLS`), written
//! once: cells row by row (x fastest), for each home cell East, North, North-West, North-East,
//! then every cell with itself, then the x-periodic seams; boundary-home cells first.
//! A [`PairOp`] receives each pair that passes the neighbour test, in the Fortran's visiting
//! order, and scatters into both particles.

use super::boundary::{BoundaryTreatment, FbBodies, FbSweep, FrictionTerm, Normals};
use super::cells::Grid;
use super::kernels::{Kernel, KernelConsts};
use super::par::{cut_mut, on_threads, shares, PAR_MIN};
use super::particles::{pair_mut, Acc, Cons, Corr, Particle, Rates};
use super::real::Real;
use super::riemann::RiemannConsts;
use super::viscosity::Viscosity;
use rayon::prelude::*;
use std::marker::PhantomData;
use std::time::Instant;

/// What the x-periodicity correction needs (`periodicityCorrection_2D.f`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Periodic {
    /// `i_periodicOBs(1) == 1`: the seam cells are swept too
    pub on: bool,
    /// a pair further apart in x than this (twice the kernel's reach; the Fortran's `four_h`
    /// with its 2h kernels) lies across the seam
    pub seam: f32,
    pub xmin_d: f64,
    pub xmax_d: f64,
}

/// A pair that passed the neighbour test: `i` in the home cell, `drx = x_i - x_j` (after the
/// periodic correction), `rr2` the squared distance rounded to f32.
#[derive(Debug, Clone, Copy)]
pub struct Pair<K> {
    pub i: usize,
    pub j: usize,
    pub drx: K,
    pub drz: K,
    pub rr2: f32,
}

impl<K: Copy> Pair<K> {
    #[inline(always)]
    pub fn new(i: usize, j: usize, drx: K, drz: K, rr2: f32) -> Self {
        Pair {
            i,
            j,
            drx,
            drz,
            rr2,
        }
    }

    /// `(i, j, drx, drz, rr2)`
    #[inline(always)]
    pub fn parts(self) -> (usize, usize, K, K, f32) {
        (self.i, self.j, self.drx, self.drz, self.rr2)
    }
}

/// One operation on a pair `(i, j)`, `i` in the home cell; `drx = x_i - x_j` (after the
/// periodic correction), `rr2` rounded to f32.
pub trait PairOp<K: Real> {
    /// The next cell pair (`celij`/`self` call) is number `at` of the sweep; `primary`: this
    /// thread owns its home cell (always so in a sequential sweep).
    #[inline(always)]
    fn at(&mut self, _at: u32, _primary: bool) {}
    fn pair(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32);
    /// A pair found within one cell (`self_*`); the same as [`PairOp::pair`] unless a variant's
    /// `self` routine differs from its `celij` (the Monaghan floating-body pair).
    #[inline(always)]
    fn pair_self(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32) {
        self.pair(p, i, j, drx, drz, rr2)
    }
}

/// `periodicityCorrection(i, j, drx, drz, lx2)`; called for every celij pair, as the Fortran does.
#[inline(always)]
fn periodicity_correction<K: Real>(
    per: &Periodic,
    ncx: usize,
    lx2: usize,
    xi: K,
    xj: K,
    drx: K,
) -> K {
    if lx2 > ncx {
        if drx > K::from_f32(per.seam) {
            let d1 = per.xmax_d - xi.to_f64();
            let d2 = xj.to_f64() - per.xmin_d;
            return K::from_f32(-((d1 + d2) as f32));
        }
    } else if lx2 < 3 && drx < K::from_f32(-per.seam) {
        let d1 = xi.to_f64() - per.xmin_d;
        let d2 = per.xmax_d - xj.to_f64();
        return K::from_f32((d1 + d2) as f32);
    }
    drx
}

struct Sweep<'a, K, O> {
    g: &'a Grid,
    p: &'a [Particle<K>],
    per: &'a Periodic,
    reach2: f32,
    op: &'a mut O,
    /// a parallel sweep: the band of every cell column, and this thread's band
    own: Option<(&'a [u8], u8)>,
    /// the number of the current cell pair in the sequential order
    seq: u32,
}

impl<K: Real, O: PairOp<K>> Sweep<'_, K, O> {
    #[inline(always)]
    fn test(&mut self, i: usize, j: usize, drx: K, drz: K) {
        let rr2 = (drx * drx + drz * drz).to_f32();
        if rr2 < self.reach2 && rr2 > 1.0e-18 {
            self.op.pair(self.p, i, j, drx, drz, rr2);
        }
    }

    #[inline(always)]
    fn test_self(&mut self, i: usize, j: usize, drx: K, drz: K) {
        let rr2 = (drx * drx + drz * drz).to_f32();
        if rr2 < self.reach2 && rr2 > 1.0e-18 {
            self.op.pair_self(self.p, i, j, drx, drz, rr2);
        }
    }

    /// Counts the cell pair `j1`, `j2` in the sweep and tells the op where it stands; false when
    /// a parallel sweep leaves it to another thread (neither cell is in this band). A pair is
    /// the thread's own (`home`) when `j1` is in its band.
    #[inline(always)]
    fn enter(&mut self, j1: usize, j2: usize) -> bool {
        let ncx = self.g.ncx;
        self.seq += 1;
        match self.own {
            None => self.op.at(self.seq, true),
            Some((band, me)) => {
                let home = band[j1 % ncx] == me;
                if !home && band[j2 % ncx] != me {
                    return false;
                }
                self.op.at(self.seq, home);
            }
        }
        true
    }

    /// `celij(j1, j2, kind_p1, ini_kind_p2, lx2)`, cells 0-based.
    fn celij(&mut self, j1: usize, j2: usize, k1: usize, ini2: usize, lx2: usize) {
        if !self.enter(j1, j2) {
            return;
        }
        let g = self.g;
        let p = self.p;
        for k2 in ini2..2 {
            let l2 = &g.lists[k2][j2];
            if l2.is_empty() {
                continue;
            }
            for &i in &g.lists[k1][j1] {
                let i = i as usize;
                let (xi, zi) = (p[i].x, p[i].z);
                for &j in l2 {
                    let j = j as usize;
                    let drx = xi - p[j].x;
                    let drz = zi - p[j].z;
                    let drx = periodicity_correction(self.per, g.ncx, lx2, xi, p[j].x, drx);
                    self.test(i, j, drx, drz);
                }
            }
        }
    }

    /// `self(j1, kind_p1, ini_kind_p2)`: pairs within one cell.
    fn self_cell(&mut self, j1: usize, k1: usize, ini2: usize) {
        if !self.enter(j1, j1) {
            return;
        }
        let g = self.g;
        let p = self.p;
        for k2 in ini2..2 {
            if k1 > k2 {
                continue;
            }
            let l1 = &g.lists[k1][j1];
            let l2 = &g.lists[k2][j1];
            for (ii, &i) in l1.iter().enumerate() {
                let i = i as usize;
                let (xi, zi) = (p[i].x, p[i].z);
                let start = if k1 == k2 { ii + 1 } else { 0 };
                for &j in &l2[start.min(l2.len())..] {
                    let j = j as usize;
                    self.test_self(i, j, xi - p[j].x, zi - p[j].z);
                }
            }
        }
    }

    fn run(&mut self, fluid_only: bool, boundary_pairs: bool) {
        let g = self.g;
        let (ncx, ncz, nct) = (g.ncx, g.ncz, g.nct);
        for k1 in 0..2 {
            if fluid_only && k1 == 0 {
                continue;
            }
            // Fortran: ini_kind_p2 = mod(kind_p1,2)+1; a filter only sees fluid-fluid pairs
            // the floating-body variants also pair boundary with boundary
            let ini2 = if fluid_only || (k1 == 0 && !boundary_pairs) {
                1
            } else {
                0
            };
            for lz in 1..=ncz {
                for lx in 1..=ncx {
                    let j1 = lx + (lz - 1) * ncx - 1;
                    if g.lists[k1][j1].is_empty() {
                        continue;
                    }
                    let lx2 = lx + 1;
                    if lx2 <= ncx {
                        self.celij(j1, j1 + 1, k1, ini2, lx2);
                    }
                    if lz < ncz {
                        self.celij(j1, j1 + ncx, k1, ini2, lx2);
                        if lx2 > 2 {
                            self.celij(j1, j1 + ncx - 1, k1, ini2, lx2);
                        }
                        if lx2 <= ncx {
                            self.celij(j1, j1 + ncx + 1, k1, ini2, lx2);
                        }
                    }
                }
            }
            for j1 in 0..nct {
                if !g.lists[k1][j1].is_empty() {
                    self.self_cell(j1, k1, ini2);
                }
            }
            if self.per.on {
                // right column: East and North-East across the seam
                let lx = ncx;
                let lx2 = lx + 1;
                for lz in 1..ncz {
                    let j1 = lx + (lz - 1) * ncx - 1;
                    self.celij(j1, j1 + 1 - ncx, k1, ini2, lx2);
                    self.celij(j1, j1 + 1, k1, ini2, lx2);
                }
                let j1 = lx + (ncz - 1) * ncx - 1;
                self.celij(j1, j1 + 1 - ncx, k1, ini2, lx2);
                // left column: North-West across the seam
                let lx = 1;
                let lx2 = lx + 1;
                for lz in 1..ncz {
                    let j1 = lx + (lz - 1) * ncx - 1;
                    self.celij(j1, j1 + 2 * ncx - 1, k1, ini2, lx2);
                }
            }
        }
    }
}

/// Visits every neighbour pair in the Fortran order. `fluid_only` restricts to fluid–fluid
/// pairs (the density filters' `i, j >= nb+1` test).
pub fn sweep<K: Real, O: PairOp<K>>(
    g: &Grid,
    p: &[Particle<K>],
    per: &Periodic,
    reach2: f32,
    fluid_only: bool,
    op: &mut O,
) {
    sweep_with(g, p, per, reach2, fluid_only, false, op)
}

/// The entries of a pair's two particles `(i, j)` in a per-particle array.
pub type Both<'a, S> = (&'a mut S, &'a mut S);

/// The kernel at a pair: `(Wab, frx, frz)`.
pub type KernelAt = (f32, f32, f32);

/// A pair operation whose only writes are sums into one per-particle array (of `S`): it is
/// given the two particles' entries (of `q.i`, then `q.j`) and the pair's kernel `w`, so that
/// an engine may keep the array in its own order.
pub trait ArrayOp<K: Real>: Sync {
    type S: Copy + Send + Sync;
    fn pair(&self, s: Both<'_, Self::S>, p: &[Particle<K>], q: Pair<K>, w: KernelAt);
}

/// Every fluid–fluid pair within the kernel's reach, once each, given to an [`ArrayOp`] (what
/// the density filters sweep): the parity engine's cell lists ([`GridPairs`]) or the fast
/// engine's sorted layout.
pub trait FluidPairs<K: Real> {
    fn sweep_into<Kern, O>(&self, p: &[Particle<K>], kc: &KernelConsts, data: &mut [O::S], op: &O)
    where
        Kern: Kernel,
        O: ArrayOp<K>;
}

/// The parity engine's fluid pairs: its cell lists and periodic seam, in the Fortran's order
/// ([`sweep_into`]).
#[derive(Clone, Copy)]
pub struct GridPairs<'a> {
    pub g: &'a Grid,
    pub per: &'a Periodic,
}

impl<K: Real> FluidPairs<K> for GridPairs<'_> {
    fn sweep_into<Kern, O>(&self, p: &[Particle<K>], kc: &KernelConsts, data: &mut [O::S], op: &O)
    where
        Kern: Kernel,
        O: ArrayOp<K>,
    {
        sweep_into::<K, Kern, O>(self.g, p, self.per, kc, true, data, op)
    }
}

/// An [`ArrayOp`] over its array with kernel `Kern`, as a [`PairOp`].
pub(crate) struct OnArray<'a, O: ArrayOp<K>, K: Real, Kern> {
    op: &'a O,
    kc: &'a KernelConsts,
    data: &'a mut [O::S],
    _k: PhantomData<Kern>,
}

impl<'a, O: ArrayOp<K>, K: Real, Kern> OnArray<'a, O, K, Kern> {
    pub(crate) fn new(op: &'a O, kc: &'a KernelConsts, data: &'a mut [O::S]) -> Self {
        OnArray {
            op,
            kc,
            data,
            _k: PhantomData,
        }
    }
}

impl<K: Real, Kern: Kernel, O: ArrayOp<K>> PairOp<K> for OnArray<'_, O, K, Kern> {
    #[inline(always)]
    fn pair(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32) {
        let w = Kern::eval(self.kc, rr2, drx, drz);
        let both = pair_mut(self.data, i, j);
        self.op.pair(both, p, Pair::new(i, j, drx, drz, rr2), w)
    }
}

/// [`sweep`] with an [`ArrayOp`] into `data`, on every thread as [`ac_sweep`] does: each
/// band's thread works on its own copy of `data` and keeps its own particles' entries, so the
/// sums are bit-identical to the sequential sweep's.
pub fn sweep_into<K: Real, Kern: Kernel, O: ArrayOp<K>>(
    g: &Grid,
    p: &[Particle<K>],
    per: &Periodic,
    kc: &KernelConsts,
    fluid_only: bool,
    data: &mut [O::S],
    op: &O,
) {
    let reach2 = kc.reach2;
    let Some((band, t, _)) = column_bands(g, p.len(), None) else {
        let mut on = OnArray::<O, K, Kern>::new(op, kc, data);
        sweep(g, p, per, reach2, fluid_only, &mut on);
        return;
    };
    let band = &band[..];
    let run = |data: &mut [O::S], me: u8| {
        Sweep {
            g,
            p,
            per,
            reach2,
            op: &mut OnArray::<O, K, Kern>::new(op, kc, data),
            own: Some((band, me)),
            seq: 0,
        }
        .run(fluid_only, false);
    };
    let mut others: Vec<Vec<O::S>> = (1..t).map(|_| data.to_vec()).collect();
    {
        let run = &run;
        let data = &mut *data;
        rayon::scope(|s| {
            for (k, o) in others.iter_mut().enumerate() {
                s.spawn(move |_| run(o, (k + 1) as u8));
            }
            run(data, 0);
        });
    }
    for (k, o) in others.iter().enumerate() {
        for i in owned(g, band, (k + 1) as u8) {
            data[i] = o[i];
        }
    }
}

/// The particles in the cells of band `me`.
fn owned<'a>(g: &'a Grid, band: &'a [u8], me: u8) -> impl Iterator<Item = usize> + 'a {
    g.lists.iter().flat_map(move |lists| {
        lists[..g.nct.min(lists.len())]
            .iter()
            .enumerate()
            .filter(move |(j, _)| band[j % g.ncx] == me)
            .flat_map(|(_, l)| l.iter().map(|&i| i as usize))
    })
}

/// [`sweep`], optionally with boundary–boundary pairs (boundary-home cells start their
/// neighbour kinds at the boundary, as in the floating-body celij/self).
pub fn sweep_with<K: Real, O: PairOp<K>>(
    g: &Grid,
    p: &[Particle<K>],
    per: &Periodic,
    reach2: f32,
    fluid_only: bool,
    boundary_pairs: bool,
    op: &mut O,
) {
    Sweep {
        g,
        p,
        per,
        reach2,
        op,
        own: None,
        seq: 0,
    }
    .run(fluid_only, boundary_pairs);
}

/// Constants the pair interaction reads.
#[derive(Debug, Clone, Copy)]
pub struct PairConsts {
    pub kc: KernelConsts,
    pub h: f32,
    pub eta2: f32,
    /// `viscos_val`: alpha (artificial) or nu (laminar)
    pub viscos_val: f32,
    pub visc_wall: f32,
    pub nb: usize,
    /// first floating-body particle (0-based; 0 without bodies)
    pub nbfm: usize,
    /// the Riemann solver's constants (conservative formulation)
    pub riemann: RiemannConsts,
    // Monaghan's repulsive boundary
    pub one_over_2h: f32,
    pub one_over_h: f32,
    /// `one_over_beta_coef2`, `one_over_beta_coef`
    pub obc2: f32,
    pub obc: f32,
    pub h_swl: f32,
    pub grz: f32,
    pub cs0: f32,
    pub pi: f32,
    /// `i_kernelcorrection`
    pub kcorr: super::kernel_correction::KernelCorrection,
}

/// The mutable side of `ac`: accumulators and the running `visc_dt`.
pub struct AcCtx<'a> {
    pub acc: &'a mut [Acc],
    /// the corrections' sums (gradients, volume rate, Shepard sum, KGC matrices)
    pub corr: &'a mut [Corr],
    pub tau: &'a [[f32; 3]],
    pub c: &'a PairConsts,
    pub normals: &'a Normals,
    pub visc_dt: f32,
    /// `ipoute == 1 && i_vort == 1`
    pub vort: bool,
    /// neighbour interactions evaluated (statistics)
    pub pairs: u64,
    /// conservative formulation: the conserved variables, this sweep's gradients and the
    /// previous sweep's (empty otherwise)
    pub cons: &'a [Cons],
    pub cgrad: &'a mut [[f32; 8]],
    pub cgrad_o: &'a [[f32; 8]],
    /// the first pair the Riemann solver could not resolve
    pub riemann_fail: Option<(usize, usize)>,
    /// floating bodies with Monaghan's boundary: the friction sums (empty otherwise)
    pub fb: super::boundary::FbSweep<'a>,
    /// the sweep position of the current cell pair, and whether this thread owns its home
    /// cell (see [`ac_sweep`])
    pub at: u32,
    pub primary: bool,
    /// the sweep position of `riemann_fail`
    pub fail_at: u32,
}

impl AcCtx<'_> {
    /// Records the first pair the Riemann solver could not resolve.
    #[inline]
    pub fn riemann_failed(&mut self, i: usize, j: usize) {
        if self.primary && self.riemann_fail.is_none() {
            self.riemann_fail = Some((i, j));
            self.fail_at = self.at;
        }
    }
}

/// Fewer particles than this are swept on one thread.
const PARALLEL_MIN_PARTICLES: usize = 1000;

/// How many bands a parallel sweep of this grid takes (below 2: a sequential sweep).
fn band_count(g: &Grid, np: usize) -> usize {
    if np < PARALLEL_MIN_PARTICLES {
        return 1;
    }
    rayon::current_num_threads().min(g.ncx / 4).min(64)
}

/// The work of each cell column: the candidate pairs of its home cells, with themselves and
/// the four neighbours each sweeps (E, N, NW, NE).
fn column_weights(g: &Grid) -> Vec<f64> {
    let (ncx, ncz) = (g.ncx, g.nct / g.ncx);
    let n = |j: usize| -> usize {
        g.lists
            .iter()
            .map(|l| l.get(j).map_or(0, |c| c.len()))
            .sum()
    };
    let cnt: Vec<usize> = (0..ncx * ncz).map(n).collect();
    let mut w = vec![0.0f64; ncx];
    for lz in 0..ncz {
        for (lx, wx) in w.iter_mut().enumerate() {
            let j = lx + lz * ncx;
            let mut m = cnt[j] / 2;
            if lx + 1 < ncx {
                m += cnt[j + 1];
            }
            if lz + 1 < ncz {
                m += cnt[j + ncx];
                if lx > 0 {
                    m += cnt[j + ncx - 1];
                }
                if lx + 1 < ncx {
                    m += cnt[j + ncx + 1];
                }
            }
            *wx += (cnt[j] * m) as f64;
        }
    }
    w
}

/// Cuts the columns into `t` contiguous bands of equal weight: the band of every column.
fn bands_of(w: &[f64], t: usize) -> Option<Vec<u8>> {
    let total = w.iter().sum::<f64>();
    if t < 2 || total <= 0.0 {
        return None;
    }
    let mut cum = 0.0;
    Some(
        w.iter()
            .map(|n| {
                let b = ((cum * t as f64 / total) as usize).min(t - 1) as u8;
                cum += n;
                b
            })
            .collect(),
    )
}

/// The column bands of a parallel sweep (and their count), cut by the candidate pairs per
/// column times `factors` where given, and those weights; `None` when the sweep should stay on
/// one thread.
fn column_bands(
    g: &Grid,
    np: usize,
    factors: Option<&[f64]>,
) -> Option<(Vec<u8>, usize, Vec<f64>)> {
    let t = band_count(g, np);
    if t < 2 {
        return None;
    }
    let mut w = column_weights(g);
    if let Some(f) = factors.filter(|f| f.len() == w.len()) {
        w.iter_mut().zip(f).for_each(|(a, b)| *a *= b);
    }
    bands_of(&w, t).map(|b| (b, t, w))
}

/// What the last parallel sweeps measured: a cost factor per cell column, by which the
/// candidate-pair weights are scaled so that the bands take equal times. It only moves the
/// band edges; the sums do not depend on them.
#[derive(Debug, Default)]
pub struct SweepBalance(std::sync::Mutex<Vec<f64>>);

impl Clone for SweepBalance {
    fn clone(&self) -> Self {
        SweepBalance(std::sync::Mutex::new(
            self.0.lock().map(|v| v.clone()).unwrap_or_default(),
        ))
    }
}

impl SweepBalance {
    /// The bands of the next sweep and their weights: candidate pairs times the factors.
    fn bands(&self, g: &Grid, np: usize) -> Option<(Vec<u8>, usize, Vec<f64>)> {
        let f = self.0.lock().ok();
        column_bands(g, np, f.as_deref().map(|v| &v[..]))
    }

    /// Band `b` took `secs[b]` for the weights `w`: each column's factor moves by the square
    /// root of its band's time per unit of weight against the mean (damped, so that the edges
    /// settle instead of swinging).
    fn update(&self, band: &[u8], w: &[f64], secs: &[f64]) {
        let Ok(mut f) = self.0.lock() else { return };
        if f.len() != w.len() {
            *f = vec![1.0; w.len()];
        }
        let mut est = vec![0.0f64; secs.len()];
        for (&b, &x) in band.iter().zip(w) {
            est[b as usize] += x;
        }
        let (ts, es) = (secs.iter().sum::<f64>(), est.iter().sum::<f64>());
        if ts <= 0.0 || es <= 0.0 {
            return;
        }
        for (fx, &b) in f.iter_mut().zip(band) {
            let (tb, eb) = (secs[b as usize], est[b as usize]);
            if tb > 0.0 && eb > 0.0 {
                *fx *= ((tb / eb) / (ts / es)).sqrt().clamp(0.5, 2.0);
            }
        }
        let mean = f.iter().sum::<f64>() / f.len() as f64;
        if mean > 0.0 {
            f.iter_mut().for_each(|x| *x /= mean);
        }
    }
}

/// Sweeps all pairs with the interaction of `Bc` into `ctx`.
///
/// On several threads the cell columns are cut into bands, one per thread. Every thread walks
/// the whole sequential order but only the cell pairs that touch its band, computes each such
/// pair in full on private copies of the accumulators, and keeps the results of the particles
/// in its band. A particle therefore receives the same terms in the same order as in the
/// sequential sweep, and its sums are bit-identical whatever the thread count. Pairs across a
/// band edge are computed by both threads. What is summed over many particles (the floating
/// bodies' friction) is logged with its sweep position and added in that order afterwards;
/// `visc_dt` is a maximum.
pub fn ac_sweep<K: Real, Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment>(
    g: &Grid,
    balance: &SweepBalance,
    p: &[Particle<K>],
    per: &Periodic,
    ctx: &mut AcCtx,
) {
    let reach2 = ctx.c.kc.reach2;
    let Some((band, t, weights)) = balance.bands(g, p.len()) else {
        let mut op = AcOp::<Kern, Visc, Bc> {
            ctx,
            _m: PhantomData,
        };
        sweep_with(g, p, per, reach2, false, Bc::BOUNDARY_PAIRS, &mut op);
        return;
    };
    let band = &band[..];
    let run = |ctx: &mut AcCtx, me: u8| {
        let mut op = AcOp::<Kern, Visc, Bc> {
            ctx,
            _m: PhantomData,
        };
        Sweep {
            g,
            p,
            per,
            reach2,
            op: &mut op,
            own: Some((band, me)),
            seq: 0,
        }
        .run(false, Bc::BOUNDARY_PAIRS);
    };
    let deferred = !ctx.fb.x_friction.is_empty();
    let mut others: Vec<Private> = (1..t).map(|_| Private::of(ctx)).collect();
    if deferred {
        ctx.fb.log = Some(Vec::new());
    }
    let shared = Shared::of(ctx);
    let mut secs0 = 0.0;
    {
        let (run, shared) = (&run, &shared);
        let ctx = &mut *ctx;
        rayon::scope(|s| {
            for (k, o) in others.iter_mut().enumerate() {
                s.spawn(move |_| {
                    let mut tc = shared.ctx(o, deferred);
                    let t0 = Instant::now();
                    run(&mut tc, (k + 1) as u8);
                    let secs = t0.elapsed().as_secs_f64();
                    o.out = Some(ThreadOut {
                        secs,
                        visc_dt: tc.visc_dt,
                        pairs: tc.pairs,
                        fail: tc.riemann_fail,
                        fail_at: tc.fail_at,
                        log: tc.fb.log.take().unwrap_or_default(),
                    });
                });
            }
            // thread 0's band, in place (the copies were taken before)
            let t0 = Instant::now();
            run(ctx, 0);
            secs0 = t0.elapsed().as_secs_f64();
        });
    }
    ctx.primary = true;
    let mut terms = ctx.fb.log.take().unwrap_or_default();
    let mut secs = vec![secs0];
    for (k, o) in others.iter_mut().enumerate() {
        let me = (k + 1) as u8;
        let ThreadOut {
            secs: band_secs,
            visc_dt,
            pairs,
            fail,
            fail_at,
            log,
        } = o.out.take().expect("a sweep thread ended");
        secs.push(band_secs);
        for i in owned(g, band, me) {
            ctx.acc[i] = o.acc[i];
            if !o.corr.is_empty() {
                ctx.corr[i] = o.corr[i];
            }
            if !o.cgrad.is_empty() {
                ctx.cgrad[i] = o.cgrad[i];
            }
        }
        if visc_dt > ctx.visc_dt {
            ctx.visc_dt = visc_dt;
        }
        ctx.pairs += pairs;
        if let Some(f) = fail {
            if ctx.riemann_fail.is_none() || fail_at < ctx.fail_at {
                ctx.riemann_fail = Some(f);
                ctx.fail_at = fail_at;
            }
        }
        terms.extend(log);
    }
    if deferred {
        ctx.fb.apply_logs(terms);
    }
    balance.update(band, &weights, &secs);
}

/// A parallel sweep's private copies of what its threads write.
struct Private {
    acc: Vec<Acc>,
    corr: Vec<Corr>,
    cgrad: Vec<[f32; 8]>,
    xf: Vec<f32>,
    zf: Vec<f32>,
    nf: Vec<i32>,
    out: Option<ThreadOut>,
}

impl Private {
    fn of(ctx: &AcCtx) -> Self {
        Private {
            acc: ctx.acc.to_vec(),
            corr: ctx.corr.to_vec(),
            cgrad: ctx.cgrad.to_vec(),
            xf: ctx.fb.x_friction.to_vec(),
            zf: ctx.fb.z_friction.to_vec(),
            nf: ctx.fb.nb_in_friction.to_vec(),
            out: None,
        }
    }
}

/// What a band's thread hands back besides its accumulators.
struct ThreadOut {
    /// how long the band's sweep took
    secs: f64,
    visc_dt: f32,
    pairs: u64,
    fail: Option<(usize, usize)>,
    fail_at: u32,
    log: Vec<FrictionTerm>,
}

/// The read-only side of an [`AcCtx`], shared by the threads of a parallel sweep.
struct Shared<'a> {
    tau: &'a [[f32; 3]],
    c: &'a PairConsts,
    normals: &'a Normals,
    vort: bool,
    cons: &'a [Cons],
    cgrad_o: &'a [[f32; 8]],
    visc_dt: f32,
    bodies: FbBodies<'a>,
}

impl<'a> Shared<'a> {
    fn of(x: &AcCtx<'a>) -> Self {
        Shared {
            tau: x.tau,
            c: x.c,
            normals: x.normals,
            vort: x.vort,
            cons: x.cons,
            cgrad_o: x.cgrad_o,
            visc_dt: x.visc_dt,
            bodies: x.fb.bodies,
        }
    }

    /// A thread's context over its private copies.
    fn ctx<'b>(&self, o: &'b mut Private, deferred: bool) -> AcCtx<'b>
    where
        'a: 'b,
    {
        AcCtx {
            acc: &mut o.acc,
            corr: &mut o.corr,
            tau: self.tau,
            c: self.c,
            normals: self.normals,
            visc_dt: self.visc_dt,
            vort: self.vort,
            pairs: 0,
            cons: self.cons,
            cgrad: &mut o.cgrad,
            cgrad_o: self.cgrad_o,
            riemann_fail: None,
            fb: FbSweep {
                x_friction: &mut o.xf,
                z_friction: &mut o.zf,
                nb_in_friction: &mut o.nf,
                bodies: self.bodies,
                log: deferred.then(Vec::new),
            },
            at: 0,
            primary: true,
            fail_at: 0,
        }
    }
}

struct AcOp<'a, 'b, Kern, Visc, Bc> {
    ctx: &'b mut AcCtx<'a>,
    _m: PhantomData<(Kern, Visc, Bc)>,
}

impl<K: Real, Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment> PairOp<K>
    for AcOp<'_, '_, Kern, Visc, Bc>
{
    #[inline(always)]
    fn at(&mut self, at: u32, primary: bool) {
        self.ctx.at = at;
        self.ctx.primary = primary;
    }
    #[inline(always)]
    fn pair(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32) {
        self.ctx.pairs += self.ctx.primary as u64;
        Bc::pair::<K, Kern, Visc>(self.ctx, p, Pair::new(i, j, drx, drz, rr2));
    }
    #[inline(always)]
    fn pair_self(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32) {
        self.ctx.pairs += self.ctx.primary as u64;
        Bc::pair_self::<K, Kern, Visc>(self.ctx, p, Pair::new(i, j, drx, drz, rr2));
    }
}

/// `ac_main`: zero the accumulators, sweep, copy into the rates. Returns the new `visc_dt` and
/// the number of interacting pairs.
#[allow(clippy::too_many_arguments)]
pub fn ac_main<K: Real, Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment>(
    g: &Grid,
    balance: &SweepBalance,
    p: &mut [Particle<K>],
    acc: &mut [Acc],
    corr: &mut [Corr],
    rates: &mut [Rates],
    tau: &[[f32; 3]],
    c: &PairConsts,
    normals: &Normals,
    per: &Periodic,
    nbfm: usize,
    nstart: usize,
    eps: f32,
    visc_dt: f32,
    vort: bool,
    fb: super::boundary::FbSweep<'_>,
) -> (f32, u64) {
    use super::kernel_correction::{kgc_matrices, KernelCorrection};
    if c.kcorr == KernelCorrection::Kgc {
        kgc_matrices::<K, Kern>(g, p, per, &c.kc, corr, nstart, c.nb);
    }
    ac_begin(p, acc, corr, c.nb, nbfm, nstart, vort);
    let mut ctx = AcCtx {
        acc,
        corr,
        tau,
        c,
        normals,
        visc_dt,
        vort,
        pairs: 0,
        cons: &[],
        cgrad: &mut [],
        cgrad_o: &[],
        riemann_fail: None,
        fb,
        at: 0,
        primary: true,
        fail_at: 0,
    };
    ac_sweep::<K, Kern, Visc, Bc>(g, balance, p, per, &mut ctx);
    let visc_dt = ctx.visc_dt;
    ac_end(p, ctx.acc, ctx.corr, rates, c, nstart, eps);
    (visc_dt, ctx.pairs)
}

/// The start of `ac_main` after the KGC matrices: `pr` and `1/rho` refreshed, the
/// accumulators zeroed (the previous gradients kept as `grad_o`).
pub fn ac_begin<K: Real>(
    p: &mut [Particle<K>],
    acc: &mut [Acc],
    corr: &mut [Corr],
    nb: usize,
    nbfm: usize,
    nstart: usize,
    vort: bool,
) {
    // one pass on all threads, each on its own share of the walls and of the fluid
    // (`shares`, `on_threads`): element-wise, the same bytes as the Fortran's two loops
    let sh = shares(p.len(), nb);
    let blocks = cut_mut(p, &sh).into_iter().zip(cut_mut(acc, &sh)).zip(&sh);
    on_threads(blocks, |_, ((p, acc), sh)| {
        for ((p, acc), range) in p.into_iter().zip(acc).zip(sh) {
            for (i, (q, a)) in range.clone().zip(p.iter_mut().zip(acc)) {
                let fluid = i >= nstart;
                if fluid || (nbfm..nb).contains(&i) {
                    q.pr = q.p / (q.rho * q.rho);
                    q.one_over_rho = 1.0 / q.rho;
                    a.clear_sums();
                }
                if fluid && vort {
                    a.curl_a = 0.0;
                    a.curl_b = 0.0;
                }
            }
        }
    });
    // empty in the fast engine
    for k in corr.iter_mut().skip(nstart) {
        k.begin_sweep();
    }
}

/// The end of `ac_main`: the sums into the rates (XSPH scaled by `eps`), then the kernel
/// correction's XSPH.
pub fn ac_end<K: Real>(
    p: &[Particle<K>],
    acc: &[Acc],
    corr: &mut [Corr],
    rates: &mut [Rates],
    c: &PairConsts,
    nstart: usize,
    eps: f32,
) {
    let sums = rates[nstart..].par_iter_mut().zip(&acc[nstart..]);
    sums.with_min_len(PAR_MIN)
        .for_each(|(r, a)| rates_of_sums(r, a, eps));
    ac_end_correction(p, acc, corr, rates, c, eps);
}

/// One particle's rates from its pair sums, as `ac_end` sets them (XSPH scaled by `eps`).
#[inline(always)]
pub fn rates_of_sums(r: &mut Rates, a: &Acc, eps: f32) {
    r.udot = a.ax;
    r.wdot = a.az;
    r.rdot = a.ar;
    r.xcor = eps * a.ux;
    r.zcor = eps * a.wx;
    r.tedot = a.ate;
}

/// The last part of `ac_end`, after every particle's [`rates_of_sums`]: the kernel
/// correction's XSPH (nothing without it).
pub fn ac_end_correction<K: Real>(
    p: &[Particle<K>],
    acc: &[Acc],
    corr: &mut [Corr],
    rates: &mut [Rates],
    c: &PairConsts,
    eps: f32,
) {
    use super::kernel_correction::{kc_xsph, KernelCorrection};
    if c.kcorr == KernelCorrection::Kc {
        kc_xsph(p, acc, corr, rates, c.nb, c.kc.adh, eps);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_split_the_weight_evenly() {
        assert_eq!(bands_of(&[1.0, 1.0, 1.0, 1.0], 2), Some(vec![0, 0, 1, 1]));
        assert_eq!(bands_of(&[3.0, 1.0, 1.0, 1.0], 2), Some(vec![0, 1, 1, 1]));
        assert_eq!(
            bands_of(&[0.0, 5.0, 0.0, 5.0, 0.0], 2),
            Some(vec![0, 0, 1, 1, 1])
        );
        assert_eq!(bands_of(&[1.0; 6], 3), Some(vec![0, 0, 1, 1, 2, 2]));
        assert_eq!(bands_of(&[0.0; 4], 2), None);
        assert_eq!(bands_of(&[1.0; 4], 1), None);
    }

    #[test]
    fn a_slow_band_gives_up_columns() {
        let b = SweepBalance::default();
        let w = vec![1.0; 8];
        // the left half costs three times as much per estimated pair as the right
        let cost = [3.0, 3.0, 3.0, 3.0, 1.0, 1.0, 1.0, 1.0];
        let mut band = bands_of(&w, 2).unwrap();
        for _ in 0..6 {
            let f = b.0.lock().unwrap().clone();
            let wf: Vec<f64> = if f.is_empty() {
                w.clone()
            } else {
                w.iter().zip(&f).map(|(a, b)| a * b).collect()
            };
            band = bands_of(&wf, 2).unwrap();
            let mut secs = [0.0; 2];
            for (&x, c) in band.iter().zip(cost) {
                secs[x as usize] += c;
            }
            b.update(&band, &wf, &secs);
        }
        // the best cut: 9 against 7
        assert_eq!(band, vec![0, 0, 0, 1, 1, 1, 1, 1]);
        let band = bands_of(&w, 2).unwrap();
        // balanced times leave the factors alone
        let b = SweepBalance::default();
        b.update(&band, &w, &[1.0, 1.0]);
        assert!(b.0.lock().unwrap().iter().all(|&x| (x - 1.0).abs() < 1e-12));
    }
}
