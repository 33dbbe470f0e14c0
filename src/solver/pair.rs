//! The blocks every pair interaction repeats, written once: the CSPH gradient sums of
//! `gradients_calc`, the XSPH velocity correction and the vorticity sums that close each
//! `celij`/`self` routine, and the viscous wall term of Monaghan's boundary. Each keeps the
//! Fortran's order of operations within a term; the terms go into distinct sums, so their
//! order between one another does not change any result.

use super::particles::Acc;
use super::real::Real;
use super::viscosity::PairTerms;

/// `gradients_calc`: the CSPH gradients of the four differences `d` (the x and z components
/// of difference `k` go to `gi[2k]`, `gi[2k+1]`), weighted with the other particle's volume:
/// `pvol_j` for i's gradient, `pvol_i` for j's.
#[inline(always)]
pub(crate) fn csph_gradients<K: Real>(
    gi: &mut [f32; 8],
    gj: &mut [f32; 8],
    t: &PairTerms<K>,
    pvol_i: f32,
    pvol_j: f32,
    d: [f32; 4],
) {
    let fni = pvol_j * t.frxi;
    let fzi = pvol_j * t.frzi;
    let fnj = pvol_i * t.frxj;
    let fzj = pvol_i * t.frzj;
    for (k, dk) in d.iter().enumerate() {
        gi[2 * k] -= dk * fni;
        gi[2 * k + 1] -= dk * fzi;
        gj[2 * k] -= dk * fnj;
        gj[2 * k + 1] -= dk * fzj;
    }
}

/// The XSPH sums (`ux`, `wx`) and, when `vort`, the vorticity sums (`curl_a`, `curl_b`) of a
/// pair. `pm_xsph_j` is the mass j's XSPH term is weighted with (`pm(i)`, except in the
/// `celij` of the Monaghan floating-body build, which takes `pm(j)`); `rho_i`, `rho_j` the
/// densities the vorticity divides by.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn xsph_vorticity<K: Real>(
    ai: &mut Acc,
    aj: &mut Acc,
    t: &PairTerms<K>,
    wab: f32,
    pm_xsph_j: f32,
    rho_i: f32,
    rho_j: f32,
    vort: bool,
) {
    let (dux, duz) = (t.dux, t.duz);
    let a = (t.pmj * wab) * t.one_over_rhobar;
    ai.ux -= dux * a;
    ai.wx -= duz * a;
    let b = (pm_xsph_j * wab) * t.one_over_rhobar;
    aj.ux += dux * b;
    aj.wx += duz * b;
    if vort {
        let cc = t.pmj / rho_i;
        ai.curl_a += (duz * t.frxi) * cc;
        ai.curl_b += (dux * t.frzi) * cc;
        let d = t.pmi / rho_j;
        aj.curl_a += (duz * t.frxj) * d;
        aj.curl_b += (dux * t.frzj) * d;
    }
}

/// `temp = pVol*visc_wall*((drx*frx + drz*frz)/(rr2 + eta2))`, the viscous wall term of
/// Monaghan's boundary (in the kind of the positions, rounded to REAL at the end).
#[inline(always)]
pub(crate) fn wall_visc<K: Real>(
    c: &super::ac::PairConsts,
    pvol: f32,
    drx: K,
    drz: K,
    frx: f32,
    frz: f32,
    rr2: f32,
) -> f32 {
    (K::from_f32(pvol * c.visc_wall)
        * ((drx * K::from_f32(frx) + drz * K::from_f32(frz)) / K::from_f32(rr2 + c.eta2)))
    .to_f32()
}
