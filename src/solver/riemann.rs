//! The approximate Riemann solvers of the pair interaction (SPEC §5.14): HLLC after Toro, on the
//! axis joining the two particles, with optional MUSCL reconstruction limited by the beta-minmod
//! limiter (`limiter_betaMinMod_2D.f`).
//!
//! * conservative (Vila, `iRiemannSolver = 1`, `approx_RiemannSolver_Conservative_2D.f`): the
//!   reconstruction works on ρ, ρu, ρw and the total energy E, with the CSPH gradients of those;
//! * non-conservative (Parshikov, `iRiemannSolver = 2`,
//!   `approx_RiemannSolver_NonConservative_2D.f`): on ρ, u, w and the thermal energy TE.
//!
//! Both share [`hllc`] once the left and right states are known. All quantities are REAL(4);
//! only the particle positions and the half-distances of the reconstruction are of kind K.

use super::eos::Eos;
use super::real::{powi_f32, Real};

/// The constants the solvers read from the commons.
#[derive(Debug, Clone, Copy)]
pub struct RiemannConsts {
    /// `iTVD == 1`: second order (MUSCL + limiter)
    pub tvd: bool,
    pub beta_lim: f32,
    pub eos: Eos,
    pub i_eos: i32,
    pub gamma: f32,
    pub b: f32,
    pub rho0: f32,
    pub cs0: f32,
    pub i_gamma: i32,
}

/// `limiter(i, j, delphi_i, delphi_j, d_phi_ij, del_phi_lim_i, del_phi_lim_j)`, the beta-minmod
/// limiter. Returns `(del_phi_lim_i, del_phi_lim_j)`.
///
/// The three-argument MIN/MAX are evaluated as gfortran compiled them (SSE `minss`/`maxss`,
/// which return the second operand on ties and on NaN): `max(max(min(β·δi, δj), 0), min(β·δj, δi))`
/// and its mirror. This only matters for the sign of a zero.
#[inline]
pub fn limiter(beta_lim: f32, delphi_i: f32, delphi_j: f32, d_phi_ij: f32) -> (f32, f32) {
    #[inline(always)]
    fn minss(a: f32, b: f32) -> f32 {
        if a < b {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn maxss(a: f32, b: f32) -> f32 {
        if a > b {
            a
        } else {
            b
        }
    }
    let diff_factor: f32 = 0.5;
    let bi = beta_lim * delphi_i;
    let bj = beta_lim * delphi_j;
    if delphi_j > 0.0 {
        let lim = maxss(maxss(minss(bi, delphi_j), 0.0), minss(bj, delphi_i));
        if lim > d_phi_ij && lim.abs() > 0.0 {
            let (fi, fj) = if delphi_i > delphi_j {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_phi_ij * fi, d_phi_ij * fj)
        } else {
            (lim, lim)
        }
    } else {
        let lim = minss(minss(maxss(bi, delphi_j), 0.0), maxss(bj, delphi_i));
        if lim < d_phi_ij && lim.abs() > 0.0 {
            let (fi, fj) = if delphi_i < delphi_j {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_phi_ij * fi, d_phi_ij * fj)
        } else {
            (lim, lim)
        }
    }
}

/// One particle as the solver sees it. `e` is the total energy `TotalE` (conservative) or the
/// thermal energy `TEp` (non-conservative); `grad` the old CSPH gradients (`*_CSPHo`) in the
/// order `[a_x, a_z, b_x, b_z, ρ_x, ρ_z, e_x, e_z]` with a, b, e = ρu, ρw, E (conservative)
/// or u, w, TE (non-conservative), the layout of [`super::particles::Acc::grad`].
#[derive(Debug, Clone, Copy)]
pub struct Side<'a, K> {
    pub x: K,
    pub z: K,
    pub u: f32,
    pub w: f32,
    pub rho: f32,
    pub e: f32,
    pub grad: &'a [f32; 8],
}

/// The interface state (`u_a, w_a, rho_a, p_a`, the total and thermal energies) and the mean
/// velocity `(u_0, w_0)`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Star {
    pub u_a: f32,
    pub w_a: f32,
    pub rho_a: f32,
    pub p_a: f32,
    pub total_e_a: f32,
    pub te_a: f32,
    pub u_0: f32,
    pub w_0: f32,
}

/// The solver found no HLLC region (a NaN in the states): the Fortran prints the states and
/// stops. The values it prints.
#[derive(Debug, Clone, Copy, Default)]
pub struct RiemannProblem {
    pub u_l: f32,
    pub u_r: f32,
    pub rho_l: f32,
    pub rho_r: f32,
    pub p_l: f32,
    pub p_r: f32,
    pub p_star: f32,
    pub s_l: f32,
    pub s_star: f32,
    pub s_r: f32,
}

/// Which formulation reconstructs the states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formulation {
    Conservative,
    NonConservative,
}

/// The reconstructed (or first-order) states either side of the interface, before rotation.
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

#[inline(always)]
fn slope<K: Real>(g: &[f32; 8], k: usize, dx: K, dz: K) -> f32 {
    (K::from_f32(g[k]) * dx + K::from_f32(g[k + 1]) * dz).to_f32()
}

#[inline(always)]
fn first_order<K: Real>(si: &Side<K>, sj: &Side<K>) -> Faces {
    Faces {
        u_ij: si.u,
        w_ij: si.w,
        u_ji: sj.u,
        w_ji: sj.w,
        rho_ij: si.rho,
        rho_ji: sj.rho,
        e_ij: si.e,
        e_ji: sj.e,
    }
}

/// The MUSCL slopes `(a_i, b_i, rho_i, e_i, a_j, b_j, rho_j, e_j)` at the mid-point.
#[inline(always)]
fn slopes<K: Real>(si: &Side<K>, sj: &Side<K>) -> [f32; 8] {
    let half = K::from_f32(0.5);
    let x_av = half * (si.x + sj.x);
    let z_av = half * (si.z + sj.z);
    let dx_i = x_av - si.x;
    let dz_i = z_av - si.z;
    let dx_j = -(x_av - sj.x);
    let dz_j = -(z_av - sj.z);
    let (gi, gj) = (si.grad, sj.grad);
    [
        slope(gi, 0, dx_i, dz_i),
        slope(gi, 2, dx_i, dz_i),
        slope(gi, 4, dx_i, dz_i),
        slope(gi, 6, dx_i, dz_i),
        slope(gj, 0, dx_j, dz_j),
        slope(gj, 2, dx_j, dz_j),
        slope(gj, 4, dx_j, dz_j),
        slope(gj, 6, dx_j, dz_j),
    ]
}

#[inline(always)]
fn faces_nonconservative<K: Real>(c: &RiemannConsts, si: &Side<K>, sj: &Side<K>) -> Faces {
    if !c.tvd {
        return first_order(si, sj);
    }
    let [du_i, dw_i, drho_i, de_i, du_j, dw_j, drho_j, de_j] = slopes(si, sj);
    let b = c.beta_lim;
    let d_rho = sj.rho - si.rho;
    let d_u = sj.u - si.u;
    let d_w = sj.w - si.w;
    let d_te = sj.e - si.e;
    let (lu_i, lu_j) = limiter(b, du_i, du_j, d_u);
    let (lw_i, lw_j) = limiter(b, dw_i, dw_j, d_w);
    let (le_i, le_j) = limiter(b, de_i, de_j, d_te);
    let (lr_i, lr_j) = limiter(b, drho_i, drho_j, d_rho);
    Faces {
        rho_ij: si.rho + lr_i,
        rho_ji: sj.rho - lr_j,
        u_ij: si.u + lu_i,
        w_ij: si.w + lw_i,
        u_ji: sj.u - lu_j,
        w_ji: sj.w - lw_j,
        e_ij: si.e + le_i,
        e_ji: sj.e - le_j,
    }
}

/// The jumps `i - j` the conservative pair computed: `drho, drhou, drhow, dTotalE`.
#[derive(Debug, Clone, Copy)]
pub struct Jumps {
    pub drho: f32,
    pub drhou: f32,
    pub drhow: f32,
    pub dtotal_e: f32,
}

#[inline(always)]
fn faces_conservative<K: Real>(
    c: &RiemannConsts,
    si: &Side<K>,
    sj: &Side<K>,
    jumps: &Jumps,
) -> Faces {
    if !c.tvd {
        return first_order(si, sj);
    }
    let [delrhou_i, delrhow_i, delrho_i, dele_i, delrhou_j, delrhow_j, delrho_j, dele_j] =
        slopes(si, sj);
    let b = c.beta_lim;
    let (lu_i, lu_j) = limiter(b, delrhou_i, delrhou_j, -jumps.drhou);
    let (lw_i, lw_j) = limiter(b, delrhow_i, delrhow_j, -jumps.drhow);
    let (le_i, le_j) = limiter(b, dele_i, dele_j, -jumps.dtotal_e);
    let (lr_i, lr_j) = limiter(b, delrho_i, delrho_j, -jumps.drho);
    let rho_ij = si.rho + lr_i;
    let rho_ji = sj.rho - lr_j;
    Faces {
        rho_ij,
        rho_ji,
        u_ij: si.u + lu_i / rho_ij,
        w_ij: si.w + lw_i / rho_ij,
        u_ji: sj.u - lu_j / rho_ji,
        w_ji: sj.w - lw_j / rho_ji,
        e_ij: si.e + le_i,
        e_ji: sj.e - le_j,
    }
}

/// `approx_RiemannSolver` of the conservative formulation: `(u_a, w_a, rho_a, p_a, E_a, u_0,
/// w_0)` for the pair, `drx = x_i - x_j`.
#[inline]
pub fn solve_conservative<K: Real>(
    c: &RiemannConsts,
    si: &Side<K>,
    sj: &Side<K>,
    drx: K,
    drz: K,
    rr2: f32,
    jumps: &Jumps,
) -> Result<Star, RiemannProblem> {
    let fc = faces_conservative(c, si, sj, jumps);
    hllc(c, Formulation::Conservative, &fc, drx, drz, rr2)
}

/// `approx_RiemannSolver` of the non-conservative formulation: `(u_a, w_a, rho_a, p_a, TE_a)`.
#[inline]
pub fn solve_nonconservative<K: Real>(
    c: &RiemannConsts,
    si: &Side<K>,
    sj: &Side<K>,
    drx: K,
    drz: K,
    rr2: f32,
) -> Result<Star, RiemannProblem> {
    let fc = faces_nonconservative(c, si, sj);
    hllc(c, Formulation::NonConservative, &fc, drx, drz, rr2)
}

/// The wave speeds' shock factor `q` of one side (`q_L`/`q_R`).
#[inline(always)]
fn shock_q(c: &RiemannConsts, p_star: f32, p: f32, rho: f32, rho_star: f32, cs: f32) -> f32 {
    if p_star < p {
        1.0
    } else if p_star > 1.0 * p {
        if c.i_eos == 2 {
            let rho_s = rho * (p_star / p).powf(1.0 / c.gamma);
            (((p - p_star) / ((rho / rho_s) - 1.0)) / (c.gamma * p)).sqrt()
        } else {
            let d = rho - rho_star;
            if d > 0.0 {
                (((rho_star / rho) * (p_star - p)) / d).sqrt() / cs
            } else {
                1.0
            }
        }
    } else {
        1.0
    }
}

/// The HLLC flux state, common to both formulations, from the face states.
#[inline(always)]
fn hllc<K: Real>(
    c: &RiemannConsts,
    f: Formulation,
    fc: &Faces,
    drx: K,
    drz: K,
    rr2: f32,
) -> Result<Star, RiemannProblem> {
    let one_over_rad = 1.0 / rr2.sqrt();
    let sin_t = (-drz * K::from_f32(one_over_rad)).to_f32();
    let cos_t = (-drx * K::from_f32(one_over_rad)).to_f32();
    let u_l = fc.u_ij * cos_t + fc.w_ij * sin_t;
    let w_l = -fc.u_ij * sin_t + fc.w_ij * cos_t;
    let u_r = fc.u_ji * cos_t + fc.w_ji * sin_t;
    let w_r = -fc.u_ji * sin_t + fc.w_ji * cos_t;
    let rho_l = fc.rho_ij;
    let rho_r = fc.rho_ji;
    // the total energies, and what the EoS is given as TE
    let (e_l, e_r, te_l, te_r) = match f {
        Formulation::Conservative => {
            let (e_l, e_r) = (fc.e_ij, fc.e_ji);
            if c.i_eos == 2 {
                (
                    e_l,
                    e_r,
                    e_l / rho_l - 0.5 * (u_l * u_l + w_l * w_l),
                    e_r / rho_r - 0.5 * (u_r * u_r + w_r * w_r),
                )
            } else {
                (e_l, e_r, e_l, e_r)
            }
        }
        Formulation::NonConservative => {
            let (te_l, te_r) = (fc.e_ij, fc.e_ji);
            (
                rho_l * (te_l + 0.5 * (u_l * u_l + w_l * w_l)),
                rho_r * (te_r + 0.5 * (u_r * u_r + w_r * w_r)),
                te_l,
                te_r,
            )
        }
    };
    let u_0 = 0.5 * (fc.u_ij + fc.u_ji);
    let w_0 = 0.5 * (fc.w_ij + fc.w_ji);
    let u_0_r = u_0 * cos_t + w_0 * sin_t;
    let (p_l, cs_l) = c.eos.eval(rho_l, te_l);
    let (p_r, cs_r) = c.eos.eval(rho_r, te_r);
    // the pressure-velocity star formulas of Morris' EoS and of the ideal gas
    let acoustic = || {
        let den = rho_l * cs_l + rho_r * cs_r;
        let u_star = ((((u_r * rho_r) * cs_r + (u_l * rho_l) * cs_l) - p_r) + p_l) / den;
        let p_star = (((p_r * rho_l) * cs_l + (p_l * rho_r) * cs_r)
            - (((rho_l * cs_l) * rho_r) * cs_r) * (u_r - u_l))
            / den;
        (u_star, p_star)
    };
    let (u_star, p_star, rho_star) = match c.i_eos {
        1 => {
            let u_star = 0.5 * (u_l + u_r) + (cs_l - cs_r) / (c.gamma - 1.0);
            let cs_star = 0.5 * (cs_l + cs_r) + (0.25 * (c.gamma - 1.0)) * (u_l - u_r);
            let ratio = (cs_star / c.cs0).powf(1.0f32 / 3.0f32);
            let rho_star = ratio * c.rho0;
            let p_star = c.b * (powi_f32(ratio, c.i_gamma) - 1.0);
            (u_star, p_star, rho_star)
        }
        2 => {
            let (u_star, p_star) = acoustic();
            (u_star, p_star, 0.0)
        }
        _ => {
            let (u_star, p_star) = acoustic();
            let rho_star = ((p_star - 0.0) / (c.cs0 * c.cs0)) + c.rho0;
            (u_star, p_star, rho_star)
        }
    };
    let q_l = shock_q(c, p_star, p_l, rho_l, rho_star, cs_l);
    let s_l = u_l - cs_l * q_l;
    let q_r = shock_q(c, p_star, p_r, rho_r, rho_star, cs_r);
    let s_r = u_r + cs_r * q_r;
    let s_star = u_star;
    let x_over_t = u_0_r;
    let star_side = |rho: f32, u: f32, w: f32, e: f32, p: f32, s: f32| {
        let q = rho * ((s - u) / (s - s_star));
        let rho_h = q;
        let rho_u = s_star * q;
        let rho_w = w * q;
        let e_h = q * ((e / rho) + (s_star - u) * (s_star + p / (rho * (s - u))));
        (rho_h, rho_u / rho_h, rho_w / rho_h, e_h)
    };
    let (rho_h, u_h, w_h, e_h) = if s_l > x_over_t {
        (rho_l, u_l, w_l, e_l)
    } else if s_star >= x_over_t {
        star_side(rho_l, u_l, w_l, e_l, p_l, s_l)
    } else if s_r >= x_over_t {
        star_side(rho_r, u_r, w_r, e_r, p_r, s_r)
    } else if s_r < x_over_t {
        (rho_r, u_r, w_r, e_r)
    } else {
        return Err(RiemannProblem {
            u_l,
            u_r,
            rho_l,
            rho_r,
            p_l,
            p_r,
            p_star,
            s_l,
            s_star,
            s_r,
        });
    };
    let rho_a = rho_h;
    let u_a = u_h * cos_t - w_h * sin_t;
    let w_a = u_h * sin_t + w_h * cos_t;
    let total_e_a = e_h;
    let te_a = total_e_a / rho_a - 0.5 * (u_a * u_a + w_a * w_a);
    let (p_a, _) = c.eos.eval(rho_a, te_a);
    Ok(Star {
        u_a,
        w_a,
        rho_a,
        p_a,
        total_e_a,
        te_a,
        u_0,
        w_0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limiter_cases() {
        // smooth, same sign: the smaller slope
        assert_eq!(limiter(1.3, 1.0, 2.0, 10.0), (1.3, 1.3));
        assert_eq!(limiter(1.0, 1.0, 2.0, 10.0), (1.0, 1.0));
        // opposite signs: zero
        assert_eq!(limiter(1.3, -1.0, 2.0, 10.0), (0.0, 0.0));
        // the limited slope exceeds the jump: half the jump to the steeper side
        assert_eq!(limiter(1.3, 3.0, 2.0, 1.0), (0.5, 0.0));
        assert_eq!(limiter(1.3, 2.0, 3.0, 1.0), (0.0, 0.5));
        // negative slopes
        assert_eq!(limiter(1.3, -1.0, -2.0, -10.0), (-1.3, -1.3));
        assert_eq!(limiter(1.3, -3.0, -2.0, -1.0), (-0.5, -0.0));
        assert_eq!(limiter(1.3, -2.0, -3.0, -1.0), (-0.0, -0.5));
    }
}
