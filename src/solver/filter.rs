//! Density filters: Shepard (`densityFilter_Shepard_2D.f`) and moving least
//! squares (`densityFilter_MLS_2D.f` with `LU_decomposition_2D.f`). Both visit only fluid–fluid
//! pairs, through the engine's [`FluidPairs`]: the parity engine's are the cell lists the
//! corrector left, in the order of the `ac` pair sweep.

#![allow(clippy::needless_range_loop)] // the Fortran's index loops over several arrays

use super::ac::{ArrayOp, Both, FluidPairs, KernelAt, Pair};
use super::eos::Eos;
use super::kernels::{Kernel, KernelConsts};
use super::par::PAR_MIN;
use super::particles::Particle;
use super::real::Real;
use rayon::prelude::*;

/// `i_densityFilter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filter {
    None,
    Shepard,
    Mls,
}

/// Scratch arrays of the filters (kept between calls to avoid reallocation).
#[derive(Debug, Clone, Default)]
pub struct FilterWork {
    /// Shepard: `[Σ V W, Σ m W]`
    shepard: Vec<[f32; 2]>,
    rhop_sum: Vec<f32>,
    /// A_MLS 11, 12, 13, 22, 23, 33
    a: Vec<[f32; 6]>,
    beta: Vec<[f32; 3]>,
}

/// Shepard's sums per particle: `[Σ V W, Σ m W]`.
struct ShepardOp;

impl<K: Real> ArrayOp<K> for ShepardOp {
    type S = [f32; 2];
    #[inline(always)]
    fn pair(&self, (si, sj): Both<'_, [f32; 2]>, p: &[Particle<K>], q: Pair<K>, w: KernelAt) {
        let (i, j, wab) = (q.i, q.j, w.0);
        si[0] += wab * p[j].pvol;
        si[1] += p[j].pm * wab;
        sj[0] += wab * p[i].pvol;
        sj[1] += p[i].pm * wab;
    }
}

/// What both density filters read besides the particles: the engine's fluid pairs, the
/// kernel's constants, the equation of state and the number of boundary particles.
pub struct FilterCtx<'a, S> {
    pub pairs: &'a S,
    pub kc: &'a KernelConsts,
    pub eos: &'a Eos,
    pub nb: usize,
}

/// Shepard filter: `rho = Σ m W / Σ V W` with the self contribution, then pVol and the EoS.
pub fn shepard<K: Real, Kern: Kernel, S: FluidPairs<K>>(
    f: FilterCtx<S>,
    p: &mut [Particle<K>],
    w: &mut FilterWork,
) {
    let FilterCtx { pairs, kc, eos, nb } = f;
    let np = p.len();
    w.shepard.clear();
    w.shepard.resize(np, [0.0; 2]);
    pairs.sweep_into::<Kern, _>(p, kc, &mut w.shepard, &ShepardOp);
    let fluid = p[nb..].par_iter_mut().zip(&w.shepard[nb..]);
    fluid.with_min_len(PAR_MIN).for_each(|(q, sh)| {
        let s = sh[0] + (kc.adh * q.pm) / q.rho;
        let r = sh[1] + kc.adh * q.pm;
        q.rho = r / s;
        q.pvol = q.pm / q.rho;
        let (pp, cs) = eos.eval(q.rho, q.te);
        q.p = pp;
        q.cs = cs;
    });
}

/// The MLS matrix sums per particle (`A_MLS` 11, 12, 13, 22, 23, 33).
struct MlsOp1;

impl<K: Real> ArrayOp<K> for MlsOp1 {
    type S = [f32; 6];
    #[inline(always)]
    fn pair(&self, (ai, aj): Both<'_, [f32; 6]>, p: &[Particle<K>], q: Pair<K>, w: KernelAt) {
        let (i, j, drx, drz, _) = q.parts();
        // i sees j at +dr, j sees i at -dr: the first moments of j change sign
        mls_sums(ai, w.0, p[j].pvol, drx, drz, plus);
        mls_sums(aj, w.0, p[i].pvol, drx, drz, minus);
    }
}

/// `a + t` in the pair's precision, rounded back to REAL.
#[inline(always)]
fn plus<K: Real>(a: f32, t: K) -> f32 {
    (K::from_f32(a) + t).to_f32()
}

/// `a - t` in the pair's precision, rounded back to REAL.
#[inline(always)]
fn minus<K: Real>(a: f32, t: K) -> f32 {
    (K::from_f32(a) - t).to_f32()
}

/// One particle's `A_MLS` sums from a neighbour of volume `v`: `first` adds (or subtracts)
/// the first moments, the zeroth and second are added.
#[inline(always)]
fn mls_sums<K: Real>(
    e: &mut [f32; 6],
    wab: f32,
    v: f32,
    drx: K,
    drz: K,
    first: impl Fn(f32, K) -> f32,
) {
    let w = K::from_f32(wab);
    let kv = K::from_f32(v);
    e[0] += wab * v;
    e[1] = first(e[1], (drx * w) * kv);
    e[2] = first(e[2], (drz * w) * kv);
    e[3] = plus(e[3], ((drx * drx) * w) * kv);
    e[4] = plus(e[4], ((drx * drz) * w) * kv);
    e[5] = plus(e[5], ((drz * drz) * w) * kv);
}

/// The MLS-corrected density sums, with each particle's `beta`.
struct MlsOp2<'a> {
    beta: &'a [[f32; 3]],
}

impl<K: Real> ArrayOp<K> for MlsOp2<'_> {
    type S = f32;
    #[inline(always)]
    fn pair(&self, (ri, rj): Both<'_, f32>, p: &[Particle<K>], q: Pair<K>, w: KernelAt) {
        let (i, j, drx, drz, _) = q.parts();
        let w = K::from_f32(w.0);
        let bi = self.beta[i];
        let bj = self.beta[j];
        let wi = ((K::from_f32(bi[0]) + K::from_f32(bi[1]) * drx + K::from_f32(bi[2]) * drz) * w)
            .to_f32();
        let wj = ((K::from_f32(bj[0]) - K::from_f32(bj[1]) * drx - K::from_f32(bj[2]) * drz) * w)
            .to_f32();
        *ri += p[j].pm * wi;
        *rj += p[i].pm * wj;
    }
}

/// The LU factors of `LU_decomposition` step 1 (L with U's strict upper part), or `None` when
/// the matrix is judged singular.
pub fn lu_decompose(a: &[[f32; 3]; 3]) -> Option<[[f32; 3]; 3]> {
    const N: usize = 3;
    let mut amax: f32 = 0.0;
    let mut row_min: f32 = 10.0e8;
    for row in a {
        let mut s: f32 = 0.0;
        for &v in row {
            let av = v.abs();
            s += av;
            if av > amax {
                amax = av;
            }
        }
        if s < row_min {
            row_min = s;
        }
    }
    if amax < 1.0e-8 || row_min < 1.0e-16 {
        return None;
    }
    let mut l = [[0.0f32; N]; N];
    let mut u = [[0.0f32; N]; N];
    for i in 0..N {
        l[i][0] = a[i][0];
    }
    for j in 0..N {
        u[0][j] = a[0][j] / l[0][0];
    }
    for j in 1..N {
        for i in j..N {
            let mut s: f32 = 0.0;
            for k in 0..j {
                s += l[i][k] * u[k][j];
            }
            l[i][j] = a[i][j] - s;
        }
        u[j][j] = 1.0;
        for i in (j + 1)..N {
            let mut s: f32 = 0.0;
            for k in 0..j {
                s += l[j][k] * u[k][i];
            }
            u[j][i] = (a[j][i] - s) / l[j][j];
        }
    }
    let mut al_min: f32 = 1.0e8;
    let mut al_max: f32 = -1.0e8;
    for i in 0..N {
        if l[i][i] > al_max {
            al_max = l[i][i];
        }
        if l[i][i] < al_min {
            al_min = l[i][i];
        }
    }
    if al_min.abs() < 1e-14 * al_max.abs() {
        return None;
    }
    let mut lu = [[0.0f32; N]; N];
    for i in 0..N {
        for j in (i + 1)..N {
            lu[i][j] = u[i][j];
        }
        for j in 0..=i {
            lu[i][j] = l[i][j];
        }
    }
    Some(lu)
}

/// `LU_decomposition` step 2: solves `LU x = b`.
pub fn lu_solve(lu: &[[f32; 3]; 3], b: &[f32; 3]) -> [f32; 3] {
    const N: usize = 3;
    let mut y = [0.0f32; N];
    let mut x = [0.0f32; N];
    y[0] = b[0] / lu[0][0];
    for i in 1..N {
        let mut s: f32 = 0.0;
        for j in 0..i {
            s += lu[i][j] * y[j];
        }
        y[i] = (b[i] - s) / lu[i][i];
    }
    x[N - 1] = y[N - 1];
    for i in (0..N - 1).rev() {
        let mut s: f32 = 0.0;
        for j in (i + 1)..N {
            s += lu[i][j] * x[j];
        }
        x[i] = y[i] - s;
    }
    x
}

/// The MLS filter. Errors if a particle's A11 is exactly 0 (the Fortran stops there).
pub fn mls<K: Real, Kern: Kernel, S: FluidPairs<K>>(
    f: FilterCtx<S>,
    p: &mut [Particle<K>],
    w: &mut FilterWork,
) -> Result<(), usize> {
    let FilterCtx { pairs, kc, eos, nb } = f;
    let np = p.len();
    w.a.clear();
    w.a.resize(np, [0.0; 6]);
    w.beta.clear();
    w.beta.resize(np, [0.0; 3]);
    w.rhop_sum.clear();
    w.rhop_sum.resize(np, 0.0);
    p[nb..]
        .par_iter_mut()
        .with_min_len(PAR_MIN)
        .for_each(|q| q.pvol = q.pm / q.rho);
    pairs.sweep_into::<Kern, _>(p, kc, &mut w.a, &MlsOp1);
    // every particle's correction on all threads; the first one without (A_MLS_11 = 0 and a
    // singular matrix) stops the filter, as the Fortran's loop stops there
    let fluid = p[nb..]
        .par_iter()
        .zip(&mut w.a[nb..])
        .zip(&mut w.beta[nb..]);
    let singular = fluid
        .with_min_len(PAR_MIN)
        .position_first(|((q, e), beta)| {
            e[0] += (kc.adh * q.pm) / q.rho;
            let a11 = e[0];
            let m = [[e[0], e[1], e[2]], [e[1], e[3], e[4]], [e[2], e[4], e[5]]];
            match lu_decompose(&m) {
                None if a11 == 0.0 => return true,
                None => *beta = [1.0 / a11, 0.0, 0.0],
                Some(lu) => *beta = lu_solve(&lu, &[1.0, 0.0, 0.0]),
            }
            false
        });
    if let Some(k) = singular {
        return Err(nb + k);
    }
    let op = MlsOp2 { beta: &w.beta };
    pairs.sweep_into::<Kern, _>(p, kc, &mut w.rhop_sum, &op);
    let fluid = p[nb..]
        .par_iter_mut()
        .zip(&w.rhop_sum[nb..])
        .zip(&w.beta[nb..]);
    fluid.with_min_len(PAR_MIN).for_each(|((q, rs), beta)| {
        q.rho = rs + (beta[0] * kc.adh) * q.pm;
        let (pp, cs) = eos.eval(q.rho, q.te);
        q.p = pp;
        q.cs = cs;
    });
    Ok(())
}
