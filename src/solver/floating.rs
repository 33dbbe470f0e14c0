//! Floating bodies with Monaghan's repulsive boundary (IBC = 1) in the plain (non-Riemann)
//! build: the pair interaction of `celij/self_BC_Monaghan_FloatingBodies_2D.f`, whose `self`
//! and `celij` differ in two terms, with the repulsive force and friction of
//! `monaghanBC_FloatingBodies_2D.f` (`boundary::monaghan_bc_fb`).
//!
//! The rigid-body update is [`super::moving::RigidBodies::apply`]; the Dalrymple floating-body
//! pair is [`super::boundary::DalrympleFloating`], the conservative one
//! [`super::conservative::MonaghanFloatingConservative`].

use super::ac::{AcCtx, Pair};
use super::boundary::{
    full_pair, monaghan_bc_fb, prelude, Contact, FbBodies, FbSweep, FluidPair, MonaghanBc, Prelude,
};
use super::kernels::Kernel;
use super::moving::RigidBodies;
use super::pair::wall_visc;
use super::particles::{pair_mut, Particle};
use super::real::Real;
use super::riemann::nc_fluid_pair;
use super::viscosity::Viscosity;

/// The friction sums of a new sweep (zeroed, as `ac` does) over the bodies' state; empty
/// without bodies.
pub fn fb_sweep<K>(rb: &mut RigidBodies<K>, vnorm_mass: f32) -> FbSweep<'_> {
    rb.x_friction.iter_mut().for_each(|v| *v = 0.0);
    rb.z_friction.iter_mut().for_each(|v| *v = 0.0);
    rb.nb_in_friction.iter_mut().for_each(|v| *v = 0);
    FbSweep {
        x_friction: &mut rb.x_friction,
        z_friction: &mut rb.z_friction,
        nb_in_friction: &mut rb.nb_in_friction,
        bodies: FbBodies {
            x_nonfriction: &rb.x_nonfriction,
            z_nonfriction: &rb.z_nonfriction,
            friction_coeff: &rb.friction_coeff,
            body_of: &rb.body_of,
            one_over_u_parallel_max: rb.one_over_u_parallel_max,
            vnorm_mass,
        },
        log: None,
    }
}

/// A pair of a Monaghan floating-body build (`SELF`: from `self`): two fluid particles through
/// [`full_pair`] (the variant of its `celij` or `self`), or the non-conservative Riemann
/// solver ([`nc_fluid_pair`]) with `I_RIEMANN` 2; the others through [`floating_wall_pair`],
/// whose `NC_CELIJ` term is that of the Riemann build's `celij`.
#[inline(always)]
pub(crate) fn monaghan_floating_pair<
    K: Real,
    Kern: Kernel,
    V: Viscosity,
    const I_RIEMANN: i32,
    const SELF: bool,
>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
) {
    let pre = prelude::<K, Kern>(ctx, p, q);
    if q.i >= ctx.c.nb && q.j >= ctx.c.nb {
        if I_RIEMANN == 2 {
            nc_fluid_pair::<K, V>(ctx, p, q, &pre);
        } else {
            let variant = if SELF {
                FluidPair::FloatingSelf
            } else {
                FluidPair::FloatingCelij
            };
            full_pair::<K, V, false>(ctx, p, q.i, q.j, &pre, variant);
        }
    } else if I_RIEMANN == 2 && !SELF {
        floating_wall_pair::<K, false, true>(ctx, p, q, &pre);
    } else {
        floating_wall_pair::<K, SELF, false>(ctx, p, q, &pre);
    }
}

/// The pairs of a floating-body build with a boundary particle in them: a fluid particle
/// pushed off a wall or a body (and the body pushed back, times the fluid particle's mass),
/// or two boundary particles. `SELF` is the `self` routine, whose opposite wall viscosity on
/// a body `j` takes `pVol(j)` where `celij` takes `pVol(i)`; `NC_CELIJ` is the `celij` of the
/// non-conservative Riemann build, whose opposite wall viscosity on a body `i` takes `pVol(j)`
/// where the others take `pVol(i)`.
#[inline(always)]
fn floating_wall_pair<K: Real, const SELF: bool, const NC_CELIJ: bool>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
    pre: &Prelude<K>,
) {
    let (i, j, drx, drz, rr2) = q.parts();
    let (pi, pj) = (&p[i], &p[j]);
    let nb = ctx.c.nb;
    let nbfm = ctx.c.nbfm;
    let t = pre.t;
    let (dux, duz) = (t.dux, t.duz);
    let k = Contact::of(q, &t);
    if i >= nb || j >= nb {
        // `f` the fluid particle, `b` the wall or body particle; `s` the sign of the
        // velocity difference as `f` sees it (exact: a negation)
        let (f, b, k, s) = if i >= nb {
            (i, j, k, 1.0f32)
        } else {
            (j, i, k.reversed(), -1.0f32)
        };
        let (frx_f, frz_f, frx_b, frz_b) = if i >= nb {
            (t.frxi, t.frzi, t.frxj, t.frzj)
        } else {
            (t.frxj, t.frzj, t.frxi, t.frzi)
        };
        let pm_f = p[f].pm;
        let (fx, fz) = monaghan_bc_fb(ctx, p, k);
        let temp = wall_visc(ctx.c, p[f].pvol, drx, drz, frx_f, frz_f, rr2);
        let a = &mut ctx.acc[f];
        a.ax += fx;
        a.az += fz;
        a.ax += s * (temp * dux);
        a.az += s * (temp * duz);
        if b >= nbfm {
            // the opposite force on the body, times the fluid particle's mass
            let pj_vol = if i >= nb { SELF } else { NC_CELIJ };
            let pv = if pj_vol { pj.pvol } else { pi.pvol };
            let temp = wall_visc(ctx.c, pv, drx, drz, frx_b, frz_b, rr2);
            let a = &mut ctx.acc[b];
            a.ax -= fx * pm_f;
            a.az -= fz * pm_f;
            a.ax -= (s * (temp * dux)) * pm_f;
            a.az -= (s * (temp * duz)) * pm_f;
        }
    } else {
        boundary_boundary(ctx, p, k);
    }
}

/// Two boundary particles: a body particle is pushed off a fixed one, or off a particle of
/// another body (only with several bodies); forces times the other particle's mass. `k` is
/// `i` against `j`.
#[inline(always)]
pub(crate) fn boundary_boundary<K: Real>(ctx: &mut AcCtx, p: &[Particle<K>], k: Contact<K>) {
    let (i, j) = (k.on, k.wall);
    let nbfm = ctx.c.nbfm;
    let (pmi, pmj) = (p[i].pm, p[j].pm);
    if i >= nbfm {
        if j >= nbfm {
            let (bi, bj) = (ctx.fb.bodies.body_of[i], ctx.fb.bodies.body_of[j]);
            if ctx.fb.x_friction.len() > 1 && bi != bj {
                let (fx, fz) = monaghan_bc_fb(ctx, p, k);
                let (ai, aj) = pair_mut(ctx.acc, i, j);
                ai.ax += fx * pmj;
                ai.az += fz * pmj;
                aj.ax -= fx * pmj;
                aj.az -= fz * pmj;
            }
        } else {
            let (fx, fz) = monaghan_bc_fb(ctx, p, k);
            let a = &mut ctx.acc[i];
            a.ax += fx * pmj;
            a.az += fz * pmj;
        }
    } else if j >= nbfm {
        let (fx, fz) = monaghan_bc_fb(ctx, p, k.reversed());
        let a = &mut ctx.acc[j];
        a.ax += fx * pmi;
        a.az += fz * pmi;
    }
}

/// 1 with floating bodies (`celij/self_BC_Monaghan_FloatingBodies_2D.f` with
/// `monaghanBC_FloatingBodies_2D.f`): boundary–boundary pairs push bodies off walls and off
/// each other (with friction); a body particle collects forces, not accelerations.
pub type MonaghanFloating = MonaghanBc<0, true>;
