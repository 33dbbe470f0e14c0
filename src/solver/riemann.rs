//! The approximate (HLLC) Riemann solver of the conservative formulation
//! (`approx_RiemannSolver_Conservative_2D.f`) with the beta-minmod limiter of the MUSCL
//! reconstruction (`limiter_betaMinMod_2D.f`).

use super::eos::Eos;
use super::particles::Particle;
use super::real::Real;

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
    if dj > 0.0 {
        let lim = max3(0.0, min2(beta_lim * di, dj), min2(di, beta_lim * dj));
        if lim > d_ij && lim.abs() > 0.0 {
            let (fi, fj) = if di > dj {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_ij * fi, d_ij * fj)
        } else {
            (lim, lim)
        }
    } else {
        let lim = min3(0.0, max2(beta_lim * di, dj), max2(di, beta_lim * dj));
        if lim < d_ij && lim.abs() > 0.0 {
            let (fi, fj) = if di < dj {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_ij * fi, d_ij * fj)
        } else {
            (lim, lim)
        }
    }
}

/// `approx_RiemannSolver`. `grad_o` are the previous ac's conservative gradients
/// (drho/dx, drho/dz, d(rho u)/dx, d(rho u)/dz, d(rho w)/dx, d(rho w)/dz, dE/dx, dE/dz);
/// `total_e` the particles' total energies. `None` when no HLLC branch applies (NaN state).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn solve<K: Real>(
    c: &RiemannConsts,
    pi: &Particle<K>,
    pj: &Particle<K>,
    grad_oi: &[f32; 8],
    grad_oj: &[f32; 8],
    e_i: f32,
    e_j: f32,
    drx: K,
    drz: K,
    rr2: f32,
    drho: f32,
    drhou: f32,
    drhow: f32,
    dtotal_e: f32,
) -> Option<Star> {
    let one_over_rad = 1.0 / rr2.sqrt();
    let sin_theta = (-drz * K::from_f32(one_over_rad)).to_f32();
    let cos_theta = (-drx * K::from_f32(one_over_rad)).to_f32();
    let (u_ij, w_ij, u_ji, w_ji, rho_ij, rho_ji, e_ij, e_ji);
    if !c.tvd {
        u_ij = pi.u;
        w_ij = pi.w;
        u_ji = pj.u;
        w_ji = pj.w;
        rho_ij = pi.rho;
        rho_ji = pj.rho;
        e_ij = e_i;
        e_ji = e_j;
    } else {
        let half = K::from_f32(0.5);
        let x_av = half * (pi.x + pj.x);
        let z_av = half * (pi.z + pj.z);
        let dx_i = x_av - pi.x;
        let dz_i = z_av - pi.z;
        let dx_j = -(x_av - pj.x);
        let dz_j = -(z_av - pj.z);
        let dot = |g: &[f32; 8], k: usize, dx: K, dz: K| {
            (K::from_f32(g[k]) * dx + K::from_f32(g[k + 1]) * dz).to_f32()
        };
        let delrhou_i = dot(grad_oi, 2, dx_i, dz_i);
        let delrhow_i = dot(grad_oi, 4, dx_i, dz_i);
        let delrho_i = dot(grad_oi, 0, dx_i, dz_i);
        let delrhou_j = dot(grad_oj, 2, dx_j, dz_j);
        let delrhow_j = dot(grad_oj, 4, dx_j, dz_j);
        let delrho_j = dot(grad_oj, 0, dx_j, dz_j);
        let dele_i = dot(grad_oi, 6, dx_i, dz_i);
        let dele_j = dot(grad_oj, 6, dx_j, dz_j);
        let (lu_i, lu_j) = limiter(c.beta_lim, delrhou_i, delrhou_j, -drhou);
        let (lw_i, lw_j) = limiter(c.beta_lim, delrhow_i, delrhow_j, -drhow);
        let (le_i, le_j) = limiter(c.beta_lim, dele_i, dele_j, -dtotal_e);
        let (lr_i, lr_j) = limiter(c.beta_lim, delrho_i, delrho_j, -drho);
        rho_ij = pi.rho + lr_i;
        rho_ji = pj.rho - lr_j;
        u_ij = pi.u + lu_i / rho_ij;
        w_ij = pi.w + lw_i / rho_ij;
        u_ji = pj.u - lu_j / rho_ji;
        w_ji = pj.w - lw_j / rho_ji;
        e_ij = e_i + le_i;
        e_ji = e_j - le_j;
    }
    let u_l = u_ij * cos_theta + w_ij * sin_theta;
    let w_l = -(u_ij * sin_theta) + w_ij * cos_theta;
    let u_r = u_ji * cos_theta + w_ji * sin_theta;
    let w_r = -(u_ji * sin_theta) + w_ji * cos_theta;
    let (rho_l, rho_r, e_l, e_r) = (rho_ij, rho_ji, e_ij, e_ji);
    let u_0 = 0.5 * (u_ij + u_ji);
    let w_0 = 0.5 * (w_ij + w_ji);
    let u_0_r = u_0 * cos_theta + w_0 * sin_theta;
    let (p_l, cs_l, p_r, cs_r, u_star, p_star);
    let mut rho_star: f32 = 0.0;
    if c.i_eos != 2 {
        (p_l, cs_l) = c.eos.eval(rho_l, e_l);
        (p_r, cs_r) = c.eos.eval(rho_r, e_r);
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
        let te_l = e_l / rho_l - 0.5 * (u_l * u_l + w_l * w_l);
        let te_r = e_r / rho_r - 0.5 * (u_r * u_r + w_r * w_r);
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
    let (rho_h, u_h, w_h, e_h);
    if s_l > x_over_t {
        rho_h = rho_l;
        u_h = u_l;
        w_h = w_l;
        e_h = e_l;
    } else if s_star >= x_over_t {
        let qf = rho_l * ((s_l - u_l) / (s_l - s_star));
        rho_h = qf;
        let rho_u = s_star * qf;
        let rho_w = w_l * qf;
        e_h = qf * ((e_l / rho_l) + (s_star - u_l) * (s_star + p_l / (rho_l * (s_l - u_l))));
        u_h = rho_u / rho_h;
        w_h = rho_w / rho_h;
    } else if s_r >= x_over_t {
        let qf = rho_r * ((s_r - u_r) / (s_r - s_star));
        rho_h = qf;
        let rho_u = s_star * qf;
        let rho_w = w_r * qf;
        e_h = qf * ((e_r / rho_r) + (s_star - u_r) * (s_star + p_r / (rho_r * (s_r - u_r))));
        u_h = rho_u / rho_h;
        w_h = rho_w / rho_h;
    } else if s_r < x_over_t {
        rho_h = rho_r;
        u_h = u_r;
        w_h = w_r;
        e_h = e_r;
    } else {
        return None;
    }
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
