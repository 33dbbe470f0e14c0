//! `correct_2D.f` (gravity and XSPH velocities, on all threads: element-wise) and `correct_SPS_2D.f` (the SPS stresses).

use super::par::PAR_MIN;
use super::particles::{Corr, Particle, Rates};
use super::real::Real;
use rayon::prelude::*;

/// Gravity on every fluid particle still inside (`grz*iflag`), then `xdot = up + xcor`.
pub fn correct<K: Real>(p: &[Particle<K>], rates: &mut [Rates], nb: usize, grx: f32, grz: f32) {
    let fluid = p[nb..].par_iter().zip(&mut rates[nb..]);
    fluid
        .with_min_len(PAR_MIN)
        .for_each(|(q, r)| correct_particle(q, r, grx, grz));
}

/// `correct` of one fluid particle: gravity if it is still inside, then its XSPH velocity.
#[inline(always)]
pub fn correct_particle<K: Real>(q: &Particle<K>, r: &mut Rates, grx: f32, grz: f32) {
    r.udot += grx * q.iflag as f32;
    r.wdot += grz * q.iflag as f32;
    r.xdot = q.u + r.xcor;
    r.zdot = q.w + r.zcor;
}

/// The SPS constants of getdata.
#[derive(Debug, Clone, Copy, Default)]
pub struct SpsConsts {
    pub smag: f32,
    pub two_thirds: f32,
    pub blin_const: f32,
}

#[allow(clippy::too_many_arguments)]
/// `correct_SPS`: gravity, XSPH, then τ/ρ from the latest CSPH gradients.
pub fn correct_sps<K: Real>(
    p: &[Particle<K>],
    rates: &mut [Rates],
    corr: &[Corr],
    tau: &mut [[f32; 3]],
    nb: usize,
    grx: f32,
    grz: f32,
    s: &SpsConsts,
) {
    correct(p, rates, nb, grx, grz);
    for i in nb..p.len() {
        let g = &corr[i].grad;
        let (dudx, dudz, dwdx, dwdz) = (g[0], g[1], g[2], g[3]);
        let prr = 2.0 * (dudx * dudx + dwdz * dwdz) + (dudz + dwdx) * (dudz + dwdx);
        let visc_sps = s.smag * prr.sqrt();
        let div_u = dudx + dwdz;
        let sps_k = (s.two_thirds * visc_sps) * div_u;
        let sps_blin = s.blin_const * prr;
        let txx = ((2.0 * visc_sps) * dudx - sps_k) - sps_blin;
        let txz = visc_sps * (dudz + dwdx);
        let tzz = ((2.0 * visc_sps) * dwdz - sps_k) - sps_blin;
        let one_over_rho = 1.0 / p[i].rho;
        tau[i] = [txx * one_over_rho, txz * one_over_rho, tzz * one_over_rho];
    }
}
