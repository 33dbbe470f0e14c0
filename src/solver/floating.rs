//! Floating bodies with Monaghan's repulsive boundary (IBC = 1): the pair interaction of
//! `celij/self_BC_Monaghan_FloatingBodies_2D.f`, the repulsive force with friction between
//! bodies of `monaghanBC_FloatingBodies_2D.f`, and the friction sums `rigid_body_motion` reads.
//!
//! The rigid-body update itself is [`super::moving::RigidBodies::apply`]; the Dalrymple
//! floating-body pair is [`super::boundary::DalrympleFloating`].

use super::ac::AcCtx;
use super::boundary::{prelude, BoundaryTreatment, Prelude};
use super::kernels::Kernel;
use super::particles::{pair_mut, Acc, Particle};
use super::real::Real;
use super::viscosity::Viscosity;
use legacy_format::sidefiles::FloatingBodiesFile;

/// No body (`i_FB_Pointer_Info = 0`).
const NO_BODY: u32 = u32::MAX;

/// Friction between bodies (common `/rigidbody/`): the per-body constants, the non-friction
/// force per contact particle of the last `rigid_body_motion`, and the sums of the current
/// `ac` sweep (`X_Friction`, `Z_Friction`, `nb_inFriction`).
#[derive(Debug, Clone, Default)]
pub struct Friction {
    /// `i_FB_Pointer_Info`: the 0-based body of each boundary particle, [`NO_BODY`] if none
    pub body_of: Vec<u32>,
    /// `friction_coeff`
    pub coeff: Vec<f32>,
    /// `X_nonFriction`, `Z_nonFriction`
    pub x_non: Vec<f32>,
    pub z_non: Vec<f32>,
    /// `X_Friction`, `Z_Friction`, `nb_inFriction`
    pub x_fr: Vec<f32>,
    pub z_fr: Vec<f32>,
    pub n_in: Vec<i32>,
    /// `one_over_u_parallel_max = 1/(cs0*1.0e-4)`
    pub one_over_u_parallel_max: f32,
    pub vnorm_mass: f32,
}

impl Friction {
    /// getdata's set-up from the bodies' records: pointers, coefficients, zero forces.
    pub fn new<K>(file: &FloatingBodiesFile<K>, nb: usize, cs0: f32, vnorm_mass: f32) -> Self {
        let n = file.bodies.len();
        let mut body_of = vec![NO_BODY; nb];
        let mut start = file.nbfm.max(0) as usize;
        for (k, b) in file.bodies.iter().enumerate() {
            let end = (b.nb_fb.max(0) as usize).min(nb);
            for v in body_of.iter_mut().take(end).skip(start) {
                *v = k as u32;
            }
            start = end.max(start);
        }
        let u_parallel_max = cs0 * 1.0e-4;
        Friction {
            body_of,
            coeff: file.bodies.iter().map(|b| b.friction_coeff).collect(),
            x_non: vec![0.0; n],
            z_non: vec![0.0; n],
            x_fr: vec![0.0; n],
            z_fr: vec![0.0; n],
            n_in: vec![0; n],
            one_over_u_parallel_max: 1.0 / u_parallel_max,
            vnorm_mass,
        }
    }

    /// The zeroing at the start of `ac`.
    pub fn clear_sums(&mut self) {
        self.x_fr.iter_mut().for_each(|v| *v = 0.0);
        self.z_fr.iter_mut().for_each(|v| *v = 0.0);
        self.n_in.iter_mut().for_each(|v| *v = 0);
    }

    /// `X_nonFriction`, `Z_nonFriction` of body `k` from the summed force (gravity included,
    /// not yet divided by the mass).
    pub fn update_non_friction(
        &mut self,
        k: usize,
        udot: f32,
        wdot: f32,
        mass: f32,
        grx: f32,
        grz: f32,
    ) {
        if k >= self.x_non.len() {
            return;
        }
        if self.n_in[k] > 0 {
            let n = self.n_in[k] as f32;
            self.x_non[k] = (udot - self.x_fr[k]) / n;
            self.z_non[k] = (wdot - self.z_fr[k]) / n;
        } else {
            self.x_non[k] = (udot + mass * grx) - self.x_fr[k];
            self.z_non[k] = (wdot + mass * grz) - self.z_fr[k];
        }
    }

    #[inline(always)]
    fn body(&self, i: usize) -> usize {
        self.body_of.get(i).copied().unwrap_or(NO_BODY) as usize
    }
}

/// `sign(x)` as the friction code writes it: 1, -1 or 0.
#[inline(always)]
fn sign3(x: f32) -> f32 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[inline(always)]
fn fmin(a: f32, b: f32) -> f32 {
    if b < a {
        b
    } else {
        a
    }
}

/// `monaghanBC(iip, jjp, ...)` of the floating-body build: the repulsive force of boundary
/// particle `jjp` on `iip` (a fluid particle, or a body particle against another boundary
/// particle, then with the friction between the two); `drx = x_iip - x_jjp`,
/// `dux = u_iip - u_jjp`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn monaghan_bc_fb<K: Real>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    iip: usize,
    jjp: usize,
    drx: K,
    drz: K,
    duxp: f32,
    duzp: f32,
) -> (f32, f32) {
    let c = ctx.c;
    let n = ctx.normals;
    let nb = c.nb;
    let (xnb, znb) = (n.xnb[jjp], n.znb[jjp]);
    let pdot3 = (drx * K::from_f32(xnb) + drz * K::from_f32(znb)).to_f32();
    let drx_proj = (drx - K::from_f32(pdot3 * xnb)).to_f32();
    let drz_proj = (drz - K::from_f32(pdot3 * znb)).to_f32();
    let xpp = drx_proj * n.xtb[jjp] + drz_proj * n.ztb[jjp];
    let deltappt = if xpp > 0.0 {
        n.delta[jjp][1]
    } else {
        n.delta[jjp][0]
    };
    let prx = xpp.abs() / deltappt;
    let mut q = if pdot3 > 0.0 {
        pdot3 * c.one_over_2h
    } else if pdot3 < 0.0 {
        (0.2 * pdot3.abs()) * c.one_over_2h
    } else {
        (c.h * 1.0e-3) * c.one_over_2h
    };
    let fluid = iip >= nb;
    // written as the Fortran tests it (a NaN fails every comparison)
    let acts = q < 1.0 && xpp.abs() < deltappt && (!fluid || pdot3 > 0.0);
    if !acts {
        return (0.0, 0.0);
    }
    let u_normal = duxp * xnb + duzp * znb;
    let app = if fluid {
        let cs = p[iip].cs;
        if u_normal > 0.0 {
            (((0.01 * cs) * cs) * c.obc2 - (cs * u_normal) * c.obc) * c.one_over_h
        } else {
            (0.01 * ((cs * cs) * c.obc2)) * c.one_over_h
        }
    } else {
        let cs_i = c.cs0;
        let app = if u_normal > 0.0 {
            let cs2_diff = 0.5 * (cs_i * cs_i).abs();
            ((0.01 * cs2_diff) * c.obc2 - (cs_i * u_normal) * c.obc) * c.one_over_h
        } else {
            let cs2_diff: f32 = 0.0;
            let repulsion_factor: f32 = 10.0;
            ((0.01 * cs2_diff) * c.obc2 - ((repulsion_factor * cs_i) * u_normal) * c.obc)
                * c.one_over_h
        };
        // the test reads jjp's own neighbour pointers (true unless jjp ends its chain)
        if q < 0.2 && jjp != n.minus[jjp] && jjp != n.plus[jjp] {
            q = (c.h * 1.0e-3) * c.one_over_2h;
            q *= q;
        }
        app
    };
    let eps_min: f32 = 0.02;
    let mut eps_z = (K::from_f32(1.0) - p[jjp].z / K::from_f32(c.h_swl))
        .abs()
        .to_f32();
    let (ub, wb) = (p[jjp].u, p[jjp].w);
    let dyn_head = (ub * ub + wb * wb) / ((2.0 * c.grz.abs()) * c.h_swl);
    if fluid {
        if eps_z > 1.0 - eps_min {
            eps_z = 1.0;
        } else if p[iip].z > K::from_f32(c.h_swl) {
            eps_z = eps_min + dyn_head;
        } else {
            eps_z = (eps_min + eps_z) + dyn_head;
        }
    } else {
        eps_z = 1.0 + dyn_head;
    }
    let mut eps_dyn = if u_normal > 0.0 {
        0.0
    } else {
        (40.0 * u_normal.abs()) / c.cs0
    };
    if eps_dyn > 1.0 {
        eps_dyn = 1.0;
    }
    let appc = app * (eps_z + eps_dyn);
    let q_fn = (1.0 - q) / q.sqrt();
    let fr = &mut *ctx.fric;
    let vnorm_mass = fr.vnorm_mass;
    let facp = ((0.5 * (1.0 + ((c.pi * xpp.abs()) / deltappt).cos())) * (appc * q_fn)) * vnorm_mass;
    let mut fx = xnb * facp;
    let mut fz = znb * facp;
    if !fluid {
        let fmax = (appc * q_fn) * vnorm_mass;
        let chi_x = 1.0 - prx;
        let (xtb_r, ztb_r) = (n.xtb[jjp], n.ztb[jjp]);
        let abs_t_dot_t = (n.xtb[iip] * xtb_r + n.ztb[iip] * ztb_r).abs();
        let id_i = fr.body(iip);
        let mut pmu = fr.coeff.get(id_i).copied().unwrap_or(0.0);
        let facp_f = if abs_t_dot_t < 0.6 {
            pmu = 0.0;
            fx = 0.0;
            fz = 0.0;
            0.0
        } else {
            fmax
        };
        let u_parallel = duxp * xtb_r + duzp * ztb_r;
        let sign_u = sign3(u_parallel);
        if iip >= c.nbfm && id_i < fr.x_non.len() {
            let f_static = fr.x_non[id_i] * xtb_r + fr.z_non[id_i] * ztb_r;
            let f_static_abs = f_static.abs();
            let f_dynamic = (pmu * facp_f) * p[iip].pm;
            let ratio = u_parallel.abs() * fr.one_over_u_parallel_max;
            let f_temp = if ratio < 1.0 {
                -((sign_u * chi_x) * fmin(f_dynamic, f_static_abs))
            } else if ratio < 2.0 {
                let f_sd = f_static_abs + (f_dynamic - f_static_abs) * (ratio - 1.0);
                -((sign_u * chi_x) * fmin(f_dynamic, f_sd))
            } else {
                -((sign_u * chi_x) * f_dynamic)
            };
            let f_fb_x = f_temp * xtb_r;
            let f_fb_z = f_temp * ztb_r;
            fr.x_fr[id_i] += f_fb_x;
            fr.z_fr[id_i] += f_fb_z;
            fx += f_fb_x / p[iip].pm;
            fz += f_fb_z / p[iip].pm;
            let contact = chi_x > 0.5 && abs_t_dot_t > 0.6;
            if contact {
                fr.n_in[id_i] += 1;
            }
            if jjp >= c.nbfm {
                let id_j = fr.body(jjp);
                if id_j < fr.x_fr.len() {
                    fr.x_fr[id_j] -= f_fb_x;
                    fr.z_fr[id_j] -= f_fb_z;
                    if contact {
                        fr.n_in[id_j] += 1;
                    }
                }
            }
        }
    }
    (fx, fz)
}

/// The fluid–fluid interaction of the Monaghan floating-body build. Its `celij` scatters
/// the XSPH term of `j` with `pm(j)`, its `self` the energy of `i` with `term2j`
/// (`SELF` selects which).
#[inline(always)]
fn fluid_pair<K: Real, V: Viscosity, const SELF: bool>(
    ctx: &mut AcCtx,
    pi: &Particle<K>,
    pj: &Particle<K>,
    i: usize,
    j: usize,
    pre: &Prelude<K>,
) {
    let c = ctx.c;
    let t = &pre.t;
    let p_v = pre.p_v;
    let (pmi, pmj) = (t.pmi, t.pmj);
    let (frxi, frzi, frxj, frzj) = (t.frxi, t.frzi, t.frxj, t.frzj);
    let (dux, duz) = (t.dux, t.duz);
    let (ai, aj): (&mut Acc, &mut Acc) = pair_mut(ctx.acc, i, j);
    ai.ax -= (pmj * p_v) * frxi;
    ai.az -= (pmj * p_v) * frzi;
    aj.ax += (pmi * p_v) * frxj;
    aj.az += (pmi * p_v) * frzj;
    if V::SPS {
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
    let (term2i, term2j) = V::pair(c, t, ai, aj, &ctx.tau[i], &ctx.tau[j]);
    ai.ar += pmj * (dux * frxi + duz * frzi);
    aj.ar += pmi * (dux * frxj + duz * frzj);
    let term1i = (0.5 * p_v) * (frxi * dux + frzi * duz);
    let term1j = (0.5 * p_v) * (frxj * dux + frzj * duz);
    ai.ate += pmj * (term1i + if SELF { term2j } else { term2i });
    aj.ate += pmi * (term1j + term2j);
    let a = (pmj * pre.wab) * t.one_over_rhobar;
    ai.ux -= dux * a;
    ai.wx -= duz * a;
    let b = (if SELF { pmi } else { pmj } * pre.wab) * t.one_over_rhobar;
    aj.ux += dux * b;
    aj.wx += duz * b;
    if ctx.vort {
        let cc = pmj / pi.rho;
        ai.curl_a += (duz * frxi) * cc;
        ai.curl_b += (dux * frzi) * cc;
        let d = pmi / pj.rho;
        aj.curl_a += (duz * frxj) * d;
        aj.curl_b += (dux * frzj) * d;
    }
}

/// `temp = pVol*visc_wall*((drx*frx + drz*frz)/(rr2 + eta2))`, the viscous wall term.
#[inline(always)]
fn wall_visc<K: Real>(ctx: &AcCtx, pvol: f32, drx: K, drz: K, frx: f32, frz: f32, rr2: f32) -> f32 {
    let c = ctx.c;
    (K::from_f32(pvol * c.visc_wall)
        * ((drx * K::from_f32(frx) + drz * K::from_f32(frz)) / K::from_f32(rr2 + c.eta2)))
    .to_f32()
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn monaghan_floating_pair<K: Real, Kern: Kernel, V: Viscosity, const SELF: bool>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    i: usize,
    j: usize,
    drx: K,
    drz: K,
    rr2: f32,
) {
    let (pi, pj) = (&p[i], &p[j]);
    let pre = prelude::<K, Kern>(ctx, pi, pj, drx, drz, rr2);
    let nb = ctx.c.nb;
    let nbfm = ctx.c.nbfm;
    let t = pre.t;
    let (dux, duz) = (t.dux, t.duz);
    if i >= nb && j >= nb {
        fluid_pair::<K, V, SELF>(ctx, pi, pj, i, j, &pre);
    } else if i >= nb {
        let (fx, fz) = monaghan_bc_fb(ctx, p, i, j, drx, drz, dux, duz);
        let temp = wall_visc(ctx, pi.pvol, drx, drz, t.frxi, t.frzi, rr2);
        {
            let a = &mut ctx.acc[i];
            a.ax += fx;
            a.az += fz;
            a.ax += temp * dux;
            a.az += temp * duz;
        }
        if j >= nbfm {
            // the opposite force on the body, times the fluid particle's mass
            let pv = if SELF { pj.pvol } else { pi.pvol };
            let temp = wall_visc(ctx, pv, drx, drz, t.frxj, t.frzj, rr2);
            let a = &mut ctx.acc[j];
            a.ax -= fx * pi.pm;
            a.az -= fz * pi.pm;
            a.ax -= (temp * dux) * pi.pm;
            a.az -= (temp * duz) * pi.pm;
        }
    } else if j >= nb {
        let (fx, fz) = monaghan_bc_fb(ctx, p, j, i, -drx, -drz, -dux, -duz);
        let temp = wall_visc(ctx, pj.pvol, drx, drz, t.frxj, t.frzj, rr2);
        {
            let a = &mut ctx.acc[j];
            a.ax += fx;
            a.az += fz;
            a.ax -= temp * dux;
            a.az -= temp * duz;
        }
        if i >= nbfm {
            let temp = wall_visc(ctx, pi.pvol, drx, drz, t.frxi, t.frzi, rr2);
            let a = &mut ctx.acc[i];
            a.ax -= fx * pj.pm;
            a.az -= fz * pj.pm;
            a.ax += (temp * dux) * pj.pm;
            a.az += (temp * duz) * pj.pm;
        }
    } else {
        boundary_boundary(ctx, p, i, j, drx, drz, dux, duz);
    }
}

/// Two boundary particles: a body particle is pushed off a fixed one, or off a particle of
/// another body (only with several bodies); forces times the other particle's mass.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn boundary_boundary<K: Real>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    i: usize,
    j: usize,
    drx: K,
    drz: K,
    dux: f32,
    duz: f32,
) {
    let nbfm = ctx.c.nbfm;
    let (pmi, pmj) = (p[i].pm, p[j].pm);
    if i >= nbfm {
        if j >= nbfm {
            let nfb = ctx.fric.x_non.len();
            if nfb > 1 && ctx.fric.body(i) != ctx.fric.body(j) {
                let (fx, fz) = monaghan_bc_fb(ctx, p, i, j, drx, drz, dux, duz);
                let (ai, aj) = pair_mut(ctx.acc, i, j);
                ai.ax += fx * pmj;
                ai.az += fz * pmj;
                aj.ax -= fx * pmj;
                aj.az -= fz * pmj;
            }
        } else {
            let (fx, fz) = monaghan_bc_fb(ctx, p, i, j, drx, drz, dux, duz);
            let a = &mut ctx.acc[i];
            a.ax += fx * pmj;
            a.az += fz * pmj;
        }
    } else if j >= nbfm {
        let (fx, fz) = monaghan_bc_fb(ctx, p, j, i, -drx, -drz, -dux, -duz);
        let a = &mut ctx.acc[j];
        a.ax += fx * pmi;
        a.az += fz * pmi;
    }
}

/// 1 with floating bodies (`celij/self_BC_Monaghan_FloatingBodies_2D.f` with
/// `monaghanBC_FloatingBodies_2D.f`): boundary–boundary pairs push bodies off walls and off
/// each other (with friction); a body particle collects forces, not accelerations.
#[derive(Debug, Clone, Copy)]
pub struct MonaghanFloating;

impl BoundaryTreatment for MonaghanFloating {
    const IBC: i32 = 1;
    const BOUNDARY_PAIRS: bool = true;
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
        monaghan_floating_pair::<K, Kern, V, false>(ctx, p, i, j, drx, drz, rr2);
    }
    #[inline(always)]
    fn pair_self<K: Real, Kern: Kernel, V: Viscosity>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        i: usize,
        j: usize,
        drx: K,
        drz: K,
        rr2: f32,
    ) {
        monaghan_floating_pair::<K, Kern, V, true>(ctx, p, i, j, drx, drz, rr2);
    }
    /// `celij/self_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f` (identical in these
    /// branches): the fluid particle gets the repulsive force times its density, the body the
    /// reaction times the fluid particle's `Volrho` (no wall viscosity), and the
    /// boundary–boundary pairs as in the plain build.
    #[inline(always)]
    fn cons_boundary_pair<K: Real>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        i: usize,
        j: usize,
        drx: K,
        drz: K,
        dux: f32,
        duz: f32,
        vol_rho_i: f32,
        vol_rho_j: f32,
    ) {
        let nb = ctx.c.nb;
        let nbfm = ctx.c.nbfm;
        if i >= nb {
            let (fx, fz) = monaghan_bc_fb(ctx, p, i, j, drx, drz, dux, duz);
            let a = &mut ctx.acc[i];
            a.ax += fx * p[i].rho;
            a.az += fz * p[i].rho;
            if j >= nbfm {
                let a = &mut ctx.acc[j];
                a.ax -= fx * vol_rho_i;
                a.az -= fz * vol_rho_i;
            }
        } else if j >= nb {
            let (fx, fz) = monaghan_bc_fb(ctx, p, j, i, -drx, -drz, -dux, -duz);
            let a = &mut ctx.acc[j];
            a.ax += fx * p[j].rho;
            a.az += fz * p[j].rho;
            if i >= nbfm {
                let a = &mut ctx.acc[i];
                a.ax -= fx * vol_rho_j;
                a.az -= fz * vol_rho_j;
            }
        } else {
            boundary_boundary(ctx, p, i, j, drx, drz, dux, duz);
        }
    }
}
