//! Kernel corrections (`i_kernelcorrection`, `kernel_correction_*_2D.f`, `ac_KC_2D.f`,
//! `ac_KGC_2D.f`, `pre_celij_KGC_2D.f`, `pre_self_KGC_2D.f`).
//!
//! * 0, none: `frxi = frxj = frx`.
//! * 1, kernel correction (KC): the kernel gradient is unchanged; each pair adds the Shepard
//!   sum `sum_wab += Wab*V` of its fluid partner, and after the sweep the XSPH correction of a
//!   fluid particle is divided by that sum (with its own `W(0)*V` added; not below 0.1).
//! * 2, kernel gradient correction (KGC): before `ac`, a sweep over the same pairs builds
//!   `M_i = -sum V_j grad W (x_i - x_j)^T`; its inverse `L_i` (identity when M is badly
//!   conditioned, and for boundaries and particles out of the domain) then multiplies each
//!   particle's kernel gradient in the pair interaction.
//!
//! One routine per piece, selected at run time by [`KernelCorrection`] in the pair constants;
//! the per-particle sums live in [`Corr`] (`sum_wab`, `kgc_l`).

use super::ac::{sweep_into, ArrayOp, Both, KernelAt, Pair, Periodic};
use super::cells::Grid;
use super::kernels::{Kernel, KernelConsts};
use super::particles::{pair_mut, Acc, Corr, Particle, Rates};
use super::real::Real;

/// `i_kernelcorrection`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KernelCorrection {
    #[default]
    None,
    Kc,
    Kgc,
}

/// `kernel_correction(i, j)`: the kernel gradients `(frxi, frzi, frxj, frzj)` the pair uses;
/// KC also adds to the Shepard sums.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn kernel_correction(
    mode: KernelCorrection,
    corr: &mut [Corr],
    i: usize,
    j: usize,
    nb: usize,
    wab: f32,
    frx: f32,
    frz: f32,
    pvol_i: f32,
    pvol_j: f32,
) -> (f32, f32, f32, f32) {
    match mode {
        KernelCorrection::None => (frx, frz, frx, frz),
        KernelCorrection::Kc => {
            let (ai, aj) = pair_mut(corr, i, j);
            if j >= nb {
                ai.sum_wab += wab * pvol_j;
            }
            if i >= nb {
                aj.sum_wab += wab * pvol_i;
            }
            (frx, frz, frx, frz)
        }
        KernelCorrection::Kgc => {
            let li = corr[i].kgc_l;
            let lj = corr[j].kgc_l;
            (
                li[0] * frx + li[1] * frz,
                li[2] * frx + li[3] * frz,
                lj[0] * frx + lj[1] * frz,
                lj[2] * frx + lj[3] * frz,
            )
        }
    }
}

/// The KC end of `ac`: a fluid particle's XSPH correction divided by its Shepard sum.
pub(crate) fn kc_xsph<K: Real>(
    p: &[Particle<K>],
    acc: &[Acc],
    corr: &mut [Corr],
    rates: &mut [Rates],
    nb: usize,
    adh: f32,
    eps: f32,
) {
    for i in nb..p.len() {
        let (a, k) = (&acc[i], &mut corr[i]);
        k.sum_wab += (adh * p[i].pm) / p[i].rho;
        let one_over_sum_wab = if k.sum_wab < 0.1 {
            1.0
        } else {
            1.0 / k.sum_wab
        };
        rates[i].xcor = (eps * a.ux) * one_over_sum_wab;
        rates[i].zcor = (eps * a.wx) * one_over_sum_wab;
    }
}

/// `pre_celij`/`pre_self` of KGC: accumulates `M` as `[a11, a12, a21, a22]`.
struct PreKgc;

impl<K: Real> ArrayOp<K> for PreKgc {
    type S = [f32; 4];
    #[inline(always)]
    fn pair(&self, (mi, mj): Both<'_, [f32; 4]>, p: &[Particle<K>], q: Pair<K>, w: KernelAt) {
        let (i, j, drx, drz, _) = q.parts();
        let (_, frx, frz) = w;
        let sub = |m: &mut [f32; 4], v: f32| {
            let frxh = K::from_f32(v * frx);
            let frzh = K::from_f32(v * frz);
            m[0] = (K::from_f32(m[0]) - frxh * drx).to_f32();
            m[1] = (K::from_f32(m[1]) - frxh * drz).to_f32();
            m[2] = (K::from_f32(m[2]) - frzh * drx).to_f32();
            m[3] = (K::from_f32(m[3]) - frzh * drz).to_f32();
        };
        sub(mi, p[j].pvol);
        sub(mj, p[i].pvol);
    }
}

/// The KGC start of `ac`: `M` over all pairs, then `L = M^-1` per particle from `nstart`.
/// (`L` of the particles before `nstart`, the repulsive boundary, is never set: it stays 0,
/// as in the Fortran.)
pub(crate) fn kgc_matrices<K: Real, Kern: Kernel>(
    g: &Grid,
    p: &[Particle<K>],
    per: &Periodic,
    kc: &KernelConsts,
    corr: &mut [Corr],
    nstart: usize,
    nb: usize,
) {
    let mut mm = vec![[0.0f32; 4]; p.len()];
    sweep_into::<K, Kern, _>(g, p, per, kc, false, &mut mm, &PreKgc);
    for i in nstart..p.len() {
        let m = &mut mm[i];
        let mut l = [1.0, 0.0, 0.0, 1.0];
        if i >= nb && p[i].iflag > 0 {
            m[1] = 0.5 * (m[1] + m[2]);
            m[2] = m[1];
            let det = m[0] * m[3] - m[1] * m[2];
            if det.abs() > 0.01 && m[0].abs() > 0.25 && m[3].abs() > 0.25 {
                let one_over_det = 1.0 / det;
                l = [
                    m[3] * one_over_det,
                    -m[1] * one_over_det,
                    -m[2] * one_over_det,
                    m[0] * one_over_det,
                ];
            }
        }
        corr[i].kgc_l = l;
    }
}
