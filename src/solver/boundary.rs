//! Boundary treatments: the pair interaction of `celij_BC_*`/`self_BC_*` (the two are
//! identical per pair). Dalrymple's dynamic boundary (IBC = 2) for now; Monaghan's repulsive
//! boundary (IBC = 1) implements the same trait.

use super::ac::AcCtx;
use super::kernels::Kernel;
use super::particles::{pair_mut, Particle};
use super::real::Real;
use super::viscosity::{PairTerms, Viscosity};

/// A boundary treatment: how a pair that passed the neighbour test interacts.
pub trait BoundaryTreatment: Copy + Send + Sync + 'static {
    /// `iBC`
    const IBC: i32;
    #[allow(clippy::too_many_arguments)]
    fn pair<K: Real, Kern: Kernel, V: Viscosity>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        i: usize,
        j: usize,
        drx: K,
        drz: K,
        rr2: f32,
    );
}

/// 2: Dalrymple (dynamic boundary particles), non-floating version.
#[derive(Debug, Clone, Copy)]
pub struct Dalrymple;

impl BoundaryTreatment for Dalrymple {
    const IBC: i32 = 2;
    #[inline(always)]
    fn pair<K: Real, Kern: Kernel, V: Viscosity>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        i: usize,
        j: usize,
        drx: K,
        drz: K,
        rr2: f32,
    ) {
        let c = ctx.c;
        let pi = &p[i];
        let pj = &p[j];
        let dux = pi.u - pj.u;
        let duz = pi.w - pj.w;
        let (wab, frx, frz) = Kern::eval(&c.kc, rr2, drx, drz);
        // kernel_correction_NC
        let (frxi, frzi, frxj, frzj) = (frx, frz, frx, frz);
        let robar = 0.5 * (pi.rho + pj.rho);
        let one_over_rhobar = 2.0 / (pi.rho + pj.rho);
        let cbar = 0.5 * (pi.cs + pj.cs);
        let dot = (drx * K::from_f32(dux) + drz * K::from_f32(duz)).to_f32();
        let vd = dot / (rr2 + c.eta2);
        if vd > ctx.visc_dt {
            ctx.visc_dt = vd;
        }
        let mut p_v = pi.pr + pj.pr;
        if Kern::TENSILE {
            let mut fab = wab * c.kc.od_wdeltap;
            fab = fab * fab;
            fab = fab * fab;
            let ra = if pi.p > 0.0 {
                0.01 * pi.pr
            } else {
                0.2 * pi.pr.abs()
            };
            let rb = if pj.p > 0.0 {
                0.01 * pj.pr
            } else {
                0.2 * pj.pr.abs()
            };
            p_v += (ra + rb) * fab;
        }
        let (pmi, pmj) = (pi.pm, pj.pm);
        let (ai, aj) = pair_mut(ctx.acc, i, j);
        ai.ax -= (pmj * p_v) * frxi;
        ai.az -= (pmj * p_v) * frzi;
        aj.ax += (pmi * p_v) * frxj;
        aj.az += (pmi * p_v) * frzj;
        if V::SPS {
            // gradients_calc (basic): the CSPH velocity gradients feed correct_SPS; the
            // density and energy gradients are only read by the Riemann variants.
            let fni = pj.pvol * frxi;
            let fzi = pj.pvol * frzi;
            let fnj = pi.pvol * frxj;
            let fzj = pi.pvol * frzj;
            ai.grad[0] -= dux * fni;
            ai.grad[1] -= dux * fzi;
            ai.grad[2] -= duz * fni;
            ai.grad[3] -= duz * fzi;
            aj.grad[0] -= dux * fnj;
            aj.grad[1] -= dux * fzj;
            aj.grad[2] -= duz * fnj;
            aj.grad[3] -= duz * fzj;
            let drho = pi.rho - pj.rho;
            ai.grad[4] -= drho * fni;
            ai.grad[5] -= drho * fzi;
            aj.grad[4] -= drho * fnj;
            aj.grad[5] -= drho * fzj;
            let dte = pi.te - pj.te;
            ai.grad[6] -= dte * fni;
            ai.grad[7] -= dte * fzi;
            aj.grad[6] -= dte * fnj;
            aj.grad[7] -= dte * fzj;
        }
        let t = PairTerms {
            dot,
            drx,
            drz,
            dux,
            duz,
            rr2,
            cbar,
            robar,
            one_over_rhobar,
            frxi,
            frzi,
            frxj,
            frzj,
            pmi,
            pmj,
        };
        let (term2i, term2j) = V::pair(c, &t, ai, aj, &ctx.tau[i], &ctx.tau[j]);
        let term1i = (0.5 * p_v) * (frxi * dux + frzi * duz);
        let term1j = (0.5 * p_v) * (frxj * dux + frzj * duz);
        ai.ate += pmj * (term1i + term2i);
        aj.ate += pmi * (term1j + term2j);
        ai.ar += pmj * (dux * frxi + duz * frzi);
        aj.ar += pmi * (dux * frxj + duz * frzj);
        let a = (pmj * wab) * one_over_rhobar;
        ai.ux -= dux * a;
        ai.wx -= duz * a;
        let b = (pmi * wab) * one_over_rhobar;
        aj.ux += dux * b;
        aj.wx += duz * b;
        if ctx.vort && i >= c.nb && j >= c.nb {
            let cc = pmj / pi.rho;
            ai.curl_a += (duz * frxi) * cc;
            ai.curl_b += (dux * frzi) * cc;
            let d = pmi / pj.rho;
            aj.curl_a += (duz * frxj) * d;
            aj.curl_b += (dux * frzj) * d;
        }
    }
}
