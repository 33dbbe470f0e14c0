//! The approximate (HLLC) Riemann solver of the conservative formulation
//! (`approx_RiemannSolver_Conservative_2D.f`) with the beta-minmod limiter of the MUSCL
//! reconstruction (`limiter_betaMinMod_2D.f`).

use super::ac::{AcCtx, Pair};
use super::boundary::{MonaghanBc, Prelude};
use super::eos::Eos;
use super::pair::{csph_gradients, xsph_vorticity};
use super::particles::{pair_mut, Particle};
use super::real::Real;
use super::viscosity::Viscosity;

/// The constants the solver reads.
#[derive(Debug, Clone, Copy)]
pub struct RiemannConsts {
    pub eos: Eos,
    pub i_eos: i32,
    pub gamma: f32,
    pub b: f32,
    pub rho0: f32,
    pub cs0: f32,
    pub i_gamma: i32,
    /// `iTVD == 1`: second order (MUSCL with the limiter)
    pub tvd: bool,
    pub beta_lim: f32,
}

/// The interface state `(u_a, w_a, rho_a, p_a, E_a, u_0, w_0)`.
#[derive(Debug, Clone, Copy)]
pub struct Star {
    pub u_a: f32,
    pub w_a: f32,
    pub rho_a: f32,
    pub p_a: f32,
    pub e_a: f32,
    pub u_0: f32,
    pub w_0: f32,
}

#[inline(always)]
fn max3(a: f32, b: f32, c: f32) -> f32 {
    let mut r = a;
    if b > r {
        r = b;
    }
    if c > r {
        r = c;
    }
    r
}

#[inline(always)]
fn min3(a: f32, b: f32, c: f32) -> f32 {
    let mut r = a;
    if b < r {
        r = b;
    }
    if c < r {
        r = c;
    }
    r
}

#[inline(always)]
fn min2(a: f32, b: f32) -> f32 {
    if b < a {
        b
    } else {
        a
    }
}

#[inline(always)]
fn max2(a: f32, b: f32) -> f32 {
    if b > a {
        b
    } else {
        a
    }
}

/// `limiter(i, j, delphi_i, delphi_j, d_phi_ij)` → `(del_phi_lim_i, del_phi_lim_j)`.
#[inline(always)]
pub fn limiter(beta_lim: f32, di: f32, dj: f32, d_ij: f32) -> (f32, f32) {
    let diff_factor: f32 = 0.5;
    // the limited slope, whether it exceeds the jump, and whether i's side is the steeper
    let (lim, over, i_steeper) = if dj > 0.0 {
        let lim = max3(0.0, min2(beta_lim * di, dj), min2(di, beta_lim * dj));
        (lim, lim > d_ij, di > dj)
    } else {
        let lim = min3(0.0, max2(beta_lim * di, dj), max2(di, beta_lim * dj));
        (lim, lim < d_ij, di < dj)
    };
    if over && lim.abs() > 0.0 {
        let (fi, fj) = if i_steeper {
            (diff_factor, 0.0)
        } else {
            (0.0, diff_factor)
        };
        (d_ij * fi, d_ij * fj)
    } else {
        (lim, lim)
    }
}

/// One particle of the pair as the reconstruction reads it: its state, its gradients of the
/// previous sweep and its energy (total in the conservative formulation, thermal in the
/// non-conservative one).
#[derive(Clone, Copy)]
pub struct Side<'a, K> {
    p: &'a Particle<K>,
    grad_o: &'a [f32; 8],
    e: f32,
}

impl<'a, K> Side<'a, K> {
    #[inline(always)]
    pub fn new(p: &'a Particle<K>, grad_o: &'a [f32; 8], e: f32) -> Self {
        Side { p, grad_o, e }
    }

    /// The two sides of a pair in the non-conservative formulation: each particle with its
    /// gradients and its thermal energy `TE`.
    #[inline(always)]
    pub fn thermal(
        pi: &'a Particle<K>,
        grad_oi: &'a [f32; 8],
        pj: &'a Particle<K>,
        grad_oj: &'a [f32; 8],
    ) -> (Self, Self) {
        (Side::new(pi, grad_oi, pi.te), Side::new(pj, grad_oj, pj.te))
    }
}

/// The reconstructed (or first-order) states either side of the interface, before rotation:
/// velocities, densities and energies (total energies in the conservative formulation, thermal
/// ones in the non-conservative).
struct Faces {
    u_ij: f32,
    w_ij: f32,
    u_ji: f32,
    w_ji: f32,
    rho_ij: f32,
    rho_ji: f32,
    e_ij: f32,
    e_ji: f32,
}

impl Faces {
    /// The face states of either formulation: first order, or (`iTVD`) the MUSCL
    /// reconstruction of u, w, the energy and rho from their limited increments `(i side,
    /// j side)`: `k[v]` is the index of variable v's x gradient in the previous sweep's
    /// gradients, `jump[v]` its jump as the limiter is given it. The conservative formulation
    /// (`nonconservative` false) limits the momenta rho u, rho w: their increments are divided
    /// by the face densities.
    #[inline(always)]
    fn of<K: Real>(
        c: &RiemannConsts,
        nonconservative: bool,
        i: Side<K>,
        j: Side<K>,
        k: [usize; 4],
        jump: [f32; 4],
    ) -> Faces {
        let (pi, pj, e_i, e_j) = (i.p, j.p, i.e, j.e);
        if !c.tvd {
            return Faces::first_order(pi, pj, e_i, e_j);
        }
        let (dx_i, dz_i, dx_j, dz_j) = half_distances(pi, pj);
        let mut lim = [(0.0, 0.0); 4];
        for v in 0..4 {
            let di = slope(i.grad_o, k[v], dx_i, dz_i);
            let dj = slope(j.grad_o, k[v], dx_j, dz_j);
            lim[v] = limiter(c.beta_lim, di, dj, jump[v]);
        }
        let [(lu_i, lu_j), (lw_i, lw_j), (le_i, le_j), (lr_i, lr_j)] = lim;
        let rho_ij = pi.rho + lr_i;
        let rho_ji = pj.rho - lr_j;
        let (lu_i, lw_i, lu_j, lw_j) = if nonconservative {
            (lu_i, lw_i, lu_j, lw_j)
        } else {
            (lu_i / rho_ij, lw_i / rho_ij, lu_j / rho_ji, lw_j / rho_ji)
        };
        Faces {
            rho_ij,
            rho_ji,
            u_ij: pi.u + lu_i,
            w_ij: pi.w + lw_i,
            u_ji: pj.u - lu_j,
            w_ji: pj.w - lw_j,
            e_ij: e_i + le_i,
            e_ji: e_j - le_j,
        }
    }

    /// First order: the particles' own states, with energies `e_i`, `e_j`.
    #[inline(always)]
    fn first_order<K: Real>(pi: &Particle<K>, pj: &Particle<K>, e_i: f32, e_j: f32) -> Faces {
        Faces {
            u_ij: pi.u,
            w_ij: pi.w,
            u_ji: pj.u,
            w_ji: pj.w,
            rho_ij: pi.rho,
            rho_ji: pj.rho,
            e_ij: e_i,
            e_ji: e_j,
        }
    }
}

/// The MUSCL half-distances `(dx_i, dz_i, dx_j, dz_j)` to the pair's mid-point.
#[inline(always)]
fn half_distances<K: Real>(pi: &Particle<K>, pj: &Particle<K>) -> (K, K, K, K) {
    let half = K::from_f32(0.5);
    let x_av = half * (pi.x + pj.x);
    let z_av = half * (pi.z + pj.z);
    (x_av - pi.x, z_av - pi.z, -(x_av - pj.x), -(z_av - pj.z))
}

#[inline(always)]
fn slope<K: Real>(g: &[f32; 8], k: usize, dx: K, dz: K) -> f32 {
    (K::from_f32(g[k]) * dx + K::from_f32(g[k + 1]) * dz).to_f32()
}

/// `approx_RiemannSolver` of the conservative formulation. The sides hold the previous ac's
/// conservative gradients (drho/dx, drho/dz, d(rho u)/dx, d(rho u)/dz, d(rho w)/dx,
/// d(rho w)/dz, dE/dx, dE/dz) and the particles' total energies; the jumps are those i − j
/// of rho, rho u, rho w and the total energy. `None` when no HLLC branch applies (NaN state).
#[inline(always)]
pub fn solve<K: Real>(
    c: &RiemannConsts,
    (si, sj): (Side<K>, Side<K>),
    q: Pair<K>,
    [drho, drhou, drhow, dtotal_e]: [f32; 4],
) -> Option<Star> {
    let jumps = [-drhou, -drhow, -dtotal_e, -drho];
    let f = Faces::of(c, false, si, sj, [2, 4, 6, 0], jumps);
    hllc(c, false, &f, q.drx, q.drz, q.rr2)
}

/// `approx_RiemannSolver` of the non-conservative (Parshikov) formulation
/// (`approx_RiemannSolver_NonConservative_2D.f`): the reconstruction works on rho, u, w and the
/// thermal energy TE: the sides hold the previous sweep's CSPH gradients (the layout of
/// [`super::particles::Corr::grad`]) and the thermal energies. `None` when no HLLC branch
/// applies (NaN state).
#[inline(always)]
pub fn solve_nonconservative<K: Real>(
    c: &RiemannConsts,
    (si, sj): (Side<K>, Side<K>),
    q: Pair<K>,
) -> Option<Star> {
    let (pi, pj) = (si.p, sj.p);
    let jumps = [pj.u - pi.u, pj.w - pi.w, pj.te - pi.te, pj.rho - pi.rho];
    let f = Faces::of(c, true, si, sj, [0, 2, 6, 4], jumps);
    hllc(c, true, &f, q.drx, q.drz, q.rr2)
}

/// The HLLC state on the pair's axis from the face states, common to both formulations
/// (`nonconservative`: the faces carry thermal energies).
#[inline(always)]
fn hllc<K: Real>(
    c: &RiemannConsts,
    nonconservative: bool,
    f: &Faces,
    drx: K,
    drz: K,
    rr2: f32,
) -> Option<Star> {
    let one_over_rad = 1.0 / rr2.sqrt();
    let sin_theta = (-drz * K::from_f32(one_over_rad)).to_f32();
    let cos_theta = (-drx * K::from_f32(one_over_rad)).to_f32();
    let (u_ij, w_ij, u_ji, w_ji) = (f.u_ij, f.w_ij, f.u_ji, f.w_ji);
    let (rho_ij, rho_ji) = (f.rho_ij, f.rho_ji);
    let u_l = u_ij * cos_theta + w_ij * sin_theta;
    let w_l = -(u_ij * sin_theta) + w_ij * cos_theta;
    let u_r = u_ji * cos_theta + w_ji * sin_theta;
    let w_r = -(u_ji * sin_theta) + w_ji * cos_theta;
    let (rho_l, rho_r) = (rho_ij, rho_ji);
    // the total energies, and the thermal ones the EoS is given
    let (e_l, e_r, te_l, te_r) = if nonconservative {
        let (te_l, te_r) = (f.e_ij, f.e_ji);
        (
            rho_l * (te_l + 0.5 * (u_l * u_l + w_l * w_l)),
            rho_r * (te_r + 0.5 * (u_r * u_r + w_r * w_r)),
            te_l,
            te_r,
        )
    } else if c.i_eos == 2 {
        let (e_l, e_r) = (f.e_ij, f.e_ji);
        (
            e_l,
            e_r,
            e_l / rho_l - 0.5 * (u_l * u_l + w_l * w_l),
            e_r / rho_r - 0.5 * (u_r * u_r + w_r * w_r),
        )
    } else {
        // as the Fortran: the EoS is given the total energy
        (f.e_ij, f.e_ji, f.e_ij, f.e_ji)
    };
    let u_0 = 0.5 * (u_ij + u_ji);
    let w_0 = 0.5 * (w_ij + w_ji);
    let u_0_r = u_0 * cos_theta + w_0 * sin_theta;
    let (p_l, cs_l, p_r, cs_r, u_star, p_star);
    let mut rho_star: f32 = 0.0;
    if c.i_eos != 2 {
        (p_l, cs_l) = c.eos.eval(rho_l, te_l);
        (p_r, cs_r) = c.eos.eval(rho_r, te_r);
        if c.i_eos == 1 {
            u_star = 0.5 * (u_l + u_r) + (cs_l - cs_r) / (c.gamma - 1.0);
            let cs_star = 0.5 * (cs_l + cs_r) + (0.25 * (c.gamma - 1.0)) * (u_l - u_r);
            let r = (cs_star / c.cs0).powf(1.0f32 / 3.0f32);
            rho_star = r * c.rho0;
            p_star = c.b * (super::real::powi_f32(r, c.i_gamma) - 1.0);
        } else {
            u_star = ((((u_r * rho_r) * cs_r + (u_l * rho_l) * cs_l) - p_r) + p_l)
                / (rho_l * cs_l + rho_r * cs_r);
            p_star = (((p_r * rho_l) * cs_l + (p_l * rho_r) * cs_r)
                - (((rho_l * cs_l) * rho_r) * cs_r) * (u_r - u_l))
                / (rho_l * cs_l + rho_r * cs_r);
            rho_star = (p_star - 0.0) / (c.cs0 * c.cs0) + c.rho0;
        }
    } else {
        (p_l, cs_l) = c.eos.eval(rho_l, te_l);
        (p_r, cs_r) = c.eos.eval(rho_r, te_r);
        p_star = (((p_r * rho_l) * cs_l + (p_l * rho_r) * cs_r)
            - (((rho_l * cs_l) * rho_r) * cs_r) * (u_r - u_l))
            / (rho_l * cs_l + rho_r * cs_r);
        u_star = ((((u_r * rho_r) * cs_r + (u_l * rho_l) * cs_l) - p_r) + p_l)
            / (rho_l * cs_l + rho_r * cs_r);
    }
    let q = |p_side: f32, rho_side: f32, cs_side: f32| -> f32 {
        if p_star < p_side {
            1.0
        } else if p_star > 1.0 * p_side {
            if c.i_eos == 2 {
                let rho_s = rho_side * (p_star / p_side).powf(1.0 / c.gamma);
                (((p_side - p_star) / ((rho_side / rho_s) - 1.0)) / (c.gamma * p_side)).sqrt()
            } else {
                let d = rho_side - rho_star;
                if d > 0.0 {
                    (((rho_star / rho_side) * (p_star - p_side)) / d).sqrt() / cs_side
                } else {
                    1.0
                }
            }
        } else {
            1.0
        }
    };
    let q_l = q(p_l, rho_l, cs_l);
    let s_l = u_l - cs_l * q_l;
    let q_r = q(p_r, rho_r, cs_r);
    let s_r = u_r + cs_r * q_r;
    let s_star = u_star;
    let x_over_t = u_0_r;
    let (rho_h, u_h, w_h, e_h) = if s_l > x_over_t {
        (rho_l, u_l, w_l, e_l)
    } else if s_star >= x_over_t {
        star_side(rho_l, u_l, w_l, e_l, p_l, s_l, s_star)
    } else if s_r >= x_over_t {
        star_side(rho_r, u_r, w_r, e_r, p_r, s_r, s_star)
    } else if s_r < x_over_t {
        (rho_r, u_r, w_r, e_r)
    } else {
        return None;
    };
    let rho_a = rho_h;
    let u_a = u_h * cos_theta - w_h * sin_theta;
    let w_a = u_h * sin_theta + w_h * cos_theta;
    let e_a = e_h;
    let te_a = e_a / rho_a - 0.5 * (u_a * u_a + w_a * w_a);
    let (p_a, _) = c.eos.eval(rho_a, te_a);
    Some(Star {
        u_a,
        w_a,
        rho_a,
        p_a,
        e_a,
        u_0,
        w_0,
    })
}

/// The HLLC star state `(rho, u, w, E)` of one side of the contact, from that side's state
/// and wave speed `s` (`s_star`: the contact's).
#[inline(always)]
fn star_side(
    rho: f32,
    u: f32,
    w: f32,
    e: f32,
    p: f32,
    s: f32,
    s_star: f32,
) -> (f32, f32, f32, f32) {
    let qf = rho * ((s - u) / (s - s_star));
    let rho_u = s_star * qf;
    let rho_w = w * qf;
    let e_h = qf * ((e / rho) + (s_star - u) * (s_star + p / (rho * (s - u))));
    (qf, rho_u / qf, rho_w / qf, e_h)
}

/// `celij/self_BC_Monaghan_RiemannNonConservative_2D.f`: Monaghan's repulsive boundary with the
/// non-conservative (Parshikov) Riemann solver between fluid particles. The pairs with a
/// boundary particle are those of [`super::boundary::Monaghan`]; the MUSCL reconstruction
/// reads the CSPH gradients of the previous sweep (`Corr::grad_o`). `ac`, `correct`, the steps
/// and `poute` are the plain ones.
pub type MonaghanRiemannNc = MonaghanBc<2, false>;

/// `celij/self_BC_Monaghan_FloatingBodies_RiemannNonConservative_2D.f`: floating bodies with
/// Monaghan's repulsive boundary and the non-conservative Riemann solver between fluid
/// particles. The pairs with a boundary particle in them are those of the plain floating-body
/// build ([`super::floating::MonaghanFloating`]) but for one term: this `celij` weighs the
/// opposite wall viscosity on a body particle `i` with `pVol(j)`.
pub type MonaghanFloatingRiemannNc = MonaghanBc<2, true>;

/// Two fluid particles through the non-conservative solver: the pressure of the Riemann
/// problem between them in the momentum and energy equations, its velocity in continuity,
/// the CSPH gradients for the next sweep's reconstruction, the viscosity, XSPH and vorticity.
#[inline(always)]
pub(crate) fn nc_fluid_pair<K: Real, V: Viscosity>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
    pre: &Prelude<K>,
) {
    let (i, j) = (q.i, q.j);
    let (pi, pj) = (&p[i], &p[j]);
    let c = ctx.c;
    let t = &pre.t;
    let (dux, duz) = (t.dux, t.duz);
    let (frxi, frzi, frxj, frzj) = (t.frxi, t.frzi, t.frxj, t.frzj);
    let (gi, gj) = (ctx.corr[i].grad_o, ctx.corr[j].grad_o);
    let Some(star) = solve_nonconservative(&c.riemann, Side::thermal(pi, &gi, pj, &gj), q) else {
        // the Fortran stops in the solver; here the NaN it met spreads into the pair's
        // particles, and the step's stability check stops the run
        ctx.riemann_failed(i, j);
        let (ai, aj) = pair_mut(ctx.acc, i, j);
        ai.ax = f32::NAN;
        aj.ax = f32::NAN;
        return;
    };
    let (u_a, w_a, p_a) = (star.u_a, star.w_a, star.p_a);
    let frx_tmpj = (pj.pvol * 2.0) * frxi;
    let frz_tmpj = (pj.pvol * 2.0) * frzi;
    let frx_tmpi = (pi.pvol * 2.0) * frxj;
    let frz_tmpi = (pi.pvol * 2.0) * frzj;
    let (ai, aj) = pair_mut(ctx.acc, i, j);
    ai.ax -= (p_a * frx_tmpj) * pi.one_over_rho;
    ai.az -= (p_a * frz_tmpj) * pi.one_over_rho;
    aj.ax += (p_a * frx_tmpi) * pj.one_over_rho;
    aj.az += (p_a * frz_tmpi) * pj.one_over_rho;
    // gradients_calc (basic)
    let d = [dux, duz, pi.rho - pj.rho, pi.te - pj.te];
    let (ci, cj) = pair_mut(ctx.corr, i, j);
    csph_gradients(&mut ci.grad, &mut cj.grad, t, pi.pvol, pj.pvol, d);
    let _ = V::pair(c, t, ai, aj, &ctx.tau[i], &ctx.tau[j]);
    let dot2ai = (u_a - pj.u) * frx_tmpi + (w_a - pj.w) * frz_tmpi;
    let dot2aj = (u_a - pi.u) * frx_tmpj + (w_a - pi.w) * frz_tmpj;
    ai.ar -= pi.rho * dot2aj;
    aj.ar += pj.rho * dot2ai;
    ai.ate -= (p_a * dot2aj) * pi.one_over_rho;
    aj.ate += (p_a * dot2ai) * pj.one_over_rho;
    xsph_vorticity(ai, aj, t, pre.wab, pi.pm, pi.rho, pj.rho, ctx.vort);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Case7's water: B = 630642.9, gamma 7, rho0 1000.
    fn water(tvd: bool) -> RiemannConsts {
        let (b, rho0, gamma) = (630642.9f32, 1000.0f32, 7.0f32);
        let cs0 = ((gamma * b) / rho0).sqrt();
        RiemannConsts {
            tvd,
            beta_lim: 1.3,
            eos: Eos::Tait {
                b,
                rho0,
                i_gamma: 7,
                cs0,
            },
            i_eos: 1,
            gamma,
            b,
            rho0,
            cs0,
            i_gamma: 7,
        }
    }

    const G0: [f32; 8] = [0.0; 8];

    fn particle(x: f64, u: f32, rho: f32) -> Particle<f64> {
        Particle {
            x,
            z: 0.5,
            u,
            rho,
            ..Default::default()
        }
    }

    /// Two particles 0.01 apart on x, `i` left, approaching (`v > 0`) or receding.
    fn head_on(c: &RiemannConsts, v: f32, swap: bool) -> Star {
        let (a, b) = (particle(0.0, v, 1000.0), particle(0.01, -v, 1000.0));
        let (pi, pj) = if swap { (b, a) } else { (a, b) };
        let drx = pi.x - pj.x;
        let q = Pair {
            i: 0,
            j: 1,
            drx,
            drz: 0.0,
            rr2: (drx * drx) as f32,
        };
        solve_nonconservative(c, Side::thermal(&pi, &G0, &pj, &G0), q).unwrap()
    }

    #[test]
    fn nonconservative_pair_at_rest() {
        for tvd in [false, true] {
            let s = head_on(&water(tvd), 0.0, false);
            assert_eq!((s.u_a, s.w_a, s.rho_a, s.p_a), (0.0, 0.0, 1000.0, 0.0));
        }
    }

    /// A head-on pair: the interface state is the left star state of the HLLC fan with
    /// `S_L = u_L - cs0` (the Tait shock factor is 1 when the star density exceeds the
    /// side's), so `rho_a = rho_L (S_L - u_L)/(S_L - S*)` with `S* = 0` and `p_a` the Tait
    /// pressure of it; the pair's mirror image gives the same state.
    #[test]
    fn nonconservative_pressure_head_on() {
        let c = water(false);
        for v in [0.5f32, -0.5, 0.05] {
            let s = head_on(&c, v, false);
            let cs0 = c.cs0 as f64;
            let s_l = v as f64 - cs0;
            let rho_a = 1000.0 * ((s_l - v as f64) / s_l);
            let p_a = c.b as f64 * ((rho_a / 1000.0).powi(7) - 1.0);
            assert!(((s.rho_a as f64) - rho_a).abs() < 1.0e-3, "{v}: {s:?}");
            assert!(
                ((s.p_a as f64) - p_a).abs() < 1.0e-3 * p_a.abs() + 1.0,
                "{v}: {s:?} {p_a}"
            );
            assert_eq!(s.u_a, 0.0);
            assert_eq!(s.p_a > 0.0, v > 0.0, "compression pushes apart");
            let m = head_on(&c, v, true);
            assert_eq!((m.rho_a, m.p_a), (s.rho_a, s.p_a));
        }
    }

    #[test]
    fn limiter_cases() {
        // smooth, same sign: the smaller slope
        assert_eq!(limiter(1.3, 1.0, 2.0, 10.0), (1.3, 1.3));
        // opposite signs: zero
        assert_eq!(limiter(1.3, -1.0, 2.0, 10.0).0, 0.0);
        // the limited slope exceeds the jump: half the jump to the steeper side
        assert_eq!(limiter(1.3, 2.0, 3.0, 1.0), (0.0, 0.5));
        assert_eq!(limiter(1.3, 3.0, 2.0, 1.0), (0.5, 0.0));
        // negative slopes
        assert_eq!(limiter(1.3, -1.0, -2.0, -10.0), (-1.3, -1.3));
    }
}
