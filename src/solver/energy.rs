//! `energy_2D.f`: kinetic, potential and thermal energy of the boundary and the fluid, summed
//! sequentially in index order (f32; the potential term is K arithmetic, then rounded).

use super::particles::Particle;
use super::real::Real;

/// The ENERGY record `time, Ek_f, Ep_f, TE_f, Ek_b, Ep_b, TE_b`.
pub fn energy<K: Real>(p: &[Particle<K>], nstart: usize, nb: usize, g: f32, time: f32) -> [f32; 7] {
    let sums = |r: &[Particle<K>]| {
        let (mut ek, mut ep, mut te) = (0.0f32, 0.0f32, 0.0f32);
        for q in r {
            ek += (0.5 * q.pm) * (q.u * q.u + q.w * q.w);
            ep = (K::from_f32(ep) + K::from_f32(g * q.pm) * q.z).to_f32();
            te += q.te * q.pm;
        }
        (ek, ep, te)
    };
    let (ekb, epb, teb) = if nstart < nb {
        sums(&p[nstart..nb])
    } else {
        (0.0, 0.0, 0.0)
    };
    let (ekp, epp, tep) = sums(&p[nb..]);
    [time, ekp, epp, tep, ekb, epb, teb]
}
