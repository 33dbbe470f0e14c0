//! The conservative (Riemann) formulation (`iRiemannSolver = 1`): `ac_Conservative_2D.f`,
//! the pair interaction of `celij/self_BC_Monaghan_RiemannConservative_2D.f`,
//! `gradients_calc_Conservative_2D.f`, `correct_Conservative_2D.f`,
//! `variable_time_step_Conservative_2D.f` and `step_symplectic_Conservative_2D.f`.
//! The state is carried as volume-weighted conserved variables ([`Cons`]); PART files then
//! hold `Volrho` in column 7.

use super::ac::{AcCtx, Pair};
use super::boundary::{monaghan_bc, monaghan_bc_fb, prelude, Contact, MonaghanBc};
use super::engine::Forces;
use super::floating::boundary_boundary;
use super::kernels::Kernel;
use super::pair::{csph_gradients, xsph_vorticity};
use super::particles::{pair_mut, Cons, Particle};
use super::real::Real;
use super::riemann::{solve, Side};
use super::simulate::Sim;
use super::viscosity::Viscosity;

/// Monaghan's repulsive boundary with the conservative Riemann fluid–fluid interaction
/// (`celij/self_BC_Monaghan_RiemannConservative_2D.f`).
pub type MonaghanConservative = MonaghanBc<1, false>;

/// One pair of the conservative formulation with Monaghan's boundary: two fluid particles
/// through the Riemann solver, a fluid particle pushed off a boundary one; `FLOATING` is the
/// floating-body build (`monaghanBC_FloatingBodies_2D.f`), where a body is pushed back and
/// two boundary particles interact.
#[inline(always)]
pub(crate) fn monaghan_conservative_pair<
    K: Real,
    Kern: Kernel,
    V: Viscosity,
    const FLOATING: bool,
>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
) {
    let pre = prelude::<K, Kern>(ctx, p, q);
    let (i, j) = (q.i, q.j);
    let nb = ctx.c.nb;
    let k = Contact::of(q, &pre.t);
    if i >= nb && j >= nb {
        riemann_pair::<K, V>(ctx, p, q, &pre);
    } else if i >= nb {
        wall_pair::<K, FLOATING>(ctx, p, k);
    } else if j >= nb {
        wall_pair::<K, FLOATING>(ctx, p, k.reversed());
    } else if FLOATING {
        boundary_boundary(ctx, p, k);
    }
}

/// Fluid particle `k.on` pushed off boundary particle `k.wall` (`monaghanBC`, force times the
/// fluid density); with `FLOATING`, a body particle `k.wall` is pushed back, times `Volrho` of
/// `k.on`.
#[inline(always)]
fn wall_pair<K: Real, const FLOATING: bool>(ctx: &mut AcCtx, p: &[Particle<K>], k: Contact<K>) {
    let (fp, bp) = (k.on, k.wall);
    let (fx, fz) = if FLOATING {
        monaghan_bc_fb(ctx, p, k)
    } else {
        monaghan_bc(ctx, p, k)
    };
    let rho = p[fp].rho;
    let a = &mut ctx.acc[fp];
    a.ax += fx * rho;
    a.az += fz * rho;
    if FLOATING && bp >= ctx.c.nbfm {
        let vr = ctx.cons[fp].vol_rho;
        let b = &mut ctx.acc[bp];
        b.ax -= fx * vr;
        b.az -= fz * vr;
    }
}

/// The fluid–fluid interaction through the Riemann solver.
#[inline(always)]
pub(crate) fn riemann_pair<K: Real, V: Viscosity>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
    pre: &super::boundary::Prelude<K>,
) {
    let (i, j) = (q.i, q.j);
    let (pi, pj) = (&p[i], &p[j]);
    let c = ctx.c;
    let t = &pre.t;
    let (ci, cj) = (&ctx.cons[i], &ctx.cons[j]);
    let drho = pi.rho - pj.rho;
    let drhou = ci.vol_rhou / pi.pvol - cj.vol_rhou / pj.pvol;
    let drhow = ci.vol_rhow / pi.pvol - cj.vol_rhow / pj.pvol;
    let dtotal_e = ci.total_e - cj.total_e;
    let sides = (
        Side::new(pi, &ctx.cgrad_o[i], ci.total_e),
        Side::new(pj, &ctx.cgrad_o[j], cj.total_e),
    );
    let Some(s) = solve(&c.riemann, sides, q, [drho, drhou, drhow, dtotal_e]) else {
        ctx.riemann_failed(i, j);
        return;
    };
    let p_v_x1 = ((s.rho_a * s.u_a) * (s.u_a - s.u_0)) + s.p_a;
    let p_v_x2 = (s.rho_a * s.w_a) * (s.u_a - s.u_0);
    let p_v_z1 = (s.rho_a * s.u_a) * (s.w_a - s.w_0);
    let p_v_z2 = ((s.rho_a * s.w_a) * (s.w_a - s.w_0)) + s.p_a;
    let (frxi, frzi, frxj, frzj) = (t.frxi, t.frzi, t.frxj, t.frzj);
    let frx_tmpj = (pj.pvol * 2.0) * frxi;
    let frz_tmpj = (pj.pvol * 2.0) * frzi;
    let frx_tmpi = (pi.pvol * 2.0) * frxj;
    let frz_tmpi = (pi.pvol * 2.0) * frzj;
    let (ai, aj) = pair_mut(ctx.acc, i, j);
    ai.ax -= p_v_x1 * frx_tmpj + p_v_x2 * frz_tmpj;
    ai.az -= p_v_z1 * frx_tmpj + p_v_z2 * frz_tmpj;
    aj.ax += p_v_x1 * frx_tmpi + p_v_x2 * frz_tmpi;
    aj.az += p_v_z1 * frx_tmpi + p_v_z2 * frz_tmpi;
    // gradients_calc (conservative)
    let (gi, gj) = pair_mut(ctx.cgrad, i, j);
    csph_gradients(gi, gj, t, pi.pvol, pj.pvol, [drho, drhou, drhow, dtotal_e]);
    let _ = V::pair(c, t, ai, aj, &ctx.tau[i], &ctx.tau[j]);
    let dot2ai = (s.u_a - s.u_0) * frx_tmpi + (s.w_a - s.w_0) * frz_tmpi;
    let dot2aj = (s.u_a - s.u_0) * frx_tmpj + (s.w_a - s.w_0) * frz_tmpj;
    ai.ar -= s.rho_a * dot2aj;
    aj.ar += s.rho_a * dot2ai;
    let (dux, duz) = (t.dux, t.duz);
    let dot2i = dux * frxi + duz * frzi;
    let dot2j = dux * frxj + duz * frzj;
    let (ki, kj) = pair_mut(ctx.corr, i, j);
    ki.avol -= dot2i * pj.pvol;
    kj.avol -= dot2j * pi.pvol;
    ai.ate -= s.e_a * dot2aj + s.p_a * (s.u_a * frx_tmpj + s.w_a * frz_tmpj);
    aj.ate += s.e_a * dot2ai + s.p_a * (s.u_a * frx_tmpi + s.w_a * frz_tmpi);
    let vort = ctx.vort && i >= c.nb && j >= c.nb;
    xsph_vorticity(ai, aj, t, pre.wab, t.pmi, pi.rho, pj.rho, vort);
}

/// The initial conserved variables (getdata, `iRiemannSolver == 1`).
pub fn init_cons<K: Real>(p: &[Particle<K>]) -> Vec<Cons> {
    p.iter()
        .map(|q| {
            let total_e = q.rho * (q.te + 0.5 * (q.u * q.u + q.w * q.w));
            Cons {
                vol_rho: q.pm,
                vol_rhou: (q.pvol * q.rho) * q.u,
                vol_rhow: (q.pvol * q.rho) * q.w,
                total_e,
                vol_total_e: q.pvol * total_e,
                ..Default::default()
            }
        })
        .collect()
}

impl<K: Real> Sim<K> {
    /// `variable_time_step` (conservative).
    fn vts_cons(&mut self) -> f32 {
        let st = &self.st;
        let (grx, grz) = (self.grx, self.grz);
        let mut fa_max: f32 = -1000.0;
        let mut cs_max: f32 = -1000.0;
        let mut i_fa: i64 = -1000;
        for i in self.cfg.nb..st.p.len() {
            let (a, c) = (&st.acc[i], &st.cons[i]);
            let x = a.ax - c.vol_rho * grx;
            let z = a.az - c.vol_rho * grz;
            let fa = (x * x + z * z).sqrt();
            if fa >= fa_max {
                i_fa = i as i64;
                fa_max = fa;
            }
            if st.p[i].cs >= cs_max {
                cs_max = st.p[i].cs;
            }
        }
        if !self.rigid.file.bodies.is_empty() {
            for i in self.cfg.nbfm..self.cfg.nb {
                let a = &st.acc[i];
                let fa = (a.ax * a.ax + a.az * a.az).sqrt();
                if fa >= fa_max {
                    i_fa = i as i64;
                    fa_max = fa;
                }
                let q = &st.p[i];
                if q.cs >= cs_max {
                    cs_max = q.cs;
                }
                let vel = (q.u * q.u + q.w * q.w).sqrt();
                if vel >= cs_max {
                    cs_max = vel;
                }
            }
            #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN counts as "not > 0"
            if !(fa_max.abs() > 0.0) {
                i_fa = -1;
            }
        }
        let h = self.cfg.ind.h;
        let fs = if i_fa >= 0 {
            let a = &st.acc[i_fa as usize];
            (a.ax * a.ax + a.az * a.az).powf(0.25) / st.cons[i_fa as usize].vol_rho.sqrt()
        } else {
            (grx * grx + grz * grz).powf(0.25)
        };
        let dt_1 = h.sqrt() / fs;
        let dt_2 = if cs_max > 0.0 {
            h / (cs_max + h * self.visc_dt)
        } else {
            dt_1
        };
        let m = if dt_2 < dt_1 { dt_2 } else { dt_1 };
        self.dt_1 = dt_1;
        self.dt_2 = dt_2;
        self.dt_new = self.cfg.ind.cfl_number * m;
        self.dt_new
    }

    /// TEp from the total energy, then the EoS, for particles `range`.
    fn energy_eos(&mut self, range: std::ops::Range<usize>, dt2: f32, from_old: bool) {
        let eos = self.cfg.eos;
        let st = &mut self.st;
        for i in range {
            let (q, c, a) = (&mut st.p[i], &mut st.cons[i], &st.acc[i]);
            c.vol_total_e = if from_old {
                c.vol_total_e_o + dt2 * a.ate
            } else {
                c.vol_total_e + dt2 * a.ate
            };
            c.total_e = c.vol_total_e / q.pvol;
            q.te = (c.total_e / q.rho) - 0.5 * (q.u * q.u + q.w * q.w);
            (q.p, q.cs) = eos.eval(q.rho, q.te);
        }
    }

    /// The half-step update from the saved state shared by the predictor and the corrector:
    /// volumes and `Volrho` of particles `nstart..np`, positions and momenta of the fluid.
    fn half_step_cons(&mut self, dt2: f32) {
        let (nb, ns, np) = (self.cfg.nb, self.cfg.nstart, self.cfg.np);
        let st = &mut self.st;
        for i in ns..np {
            let (q, c, a) = (&mut st.p[i], &mut st.cons[i], &st.acc[i]);
            q.pvol = c.vol_o + dt2 * st.corr[i].avol;
            c.vol_rho = c.vol_rho_o + dt2 * a.ar;
        }
        for i in nb..np {
            let (q, c, a, o, r) = (
                &mut st.p[i],
                &mut st.cons[i],
                &st.acc[i],
                &st.old[i],
                &st.rates[i],
            );
            q.x = o.x + K::from_f32(dt2 * r.xdot);
            q.z = o.z + K::from_f32(dt2 * r.zdot);
            c.vol_rhou = c.vol_rhou_o + dt2 * a.ax;
            c.vol_rhow = c.vol_rhow_o + dt2 * a.az;
        }
    }

    /// The first half of both conservative steps (`step_symplectic_Conservative_2D.f`,
    /// `step_predictor_corrector_Conservative_2D.f`): lists, ac, correct, the predictor's dt,
    /// the saved state, the half-step update of the conserved variables, the rigid bodies, and
    /// lists, ac, correct again. Returns `ddt_p`.
    fn first_half_cons<F: Forces<K>>(&mut self, f: &mut F, dt2: f32) -> anyhow::Result<f32> {
        let ddt_p = self.open_first_half(f, dt2, F::evaluate_conservative, Self::vts_cons)?;
        let nb = self.cfg.nb;
        let ns = self.cfg.nstart;
        let np = self.cfg.np;
        {
            let st = &mut self.st;
            for i in ns..np {
                let q = &st.p[i];
                st.old[i] = super::particles::Old::of(q);
                let c = &mut st.cons[i];
                c.vol_o = q.pvol;
                c.vol_rho_o = c.vol_rho;
                c.vol_rhou_o = c.vol_rhou;
                c.vol_rhow_o = c.vol_rhow;
                c.vol_total_e_o = c.vol_total_e;
            }
        }
        self.half_step_cons(dt2);
        {
            let st = &mut self.st;
            for i in ns..np {
                let (q, c) = (&mut st.p[i], &st.cons[i]);
                q.rho = c.vol_rho / q.pvol;
            }
            for i in nb..np {
                let (q, c) = (&mut st.p[i], &st.cons[i]);
                q.u = c.vol_rhou / c.vol_rho;
                q.w = c.vol_rhow / c.vol_rho;
            }
        }
        self.energy_eos(ns..np, dt2, true);
        // movingObjects(0): only the rigid bodies
        self.rigid_motion(dt2);
        f.neighbour_lists(self)?;
        f.evaluate_conservative(self)?;
        Ok(ddt_p)
    }

    /// One step of `step_symplectic_Conservative_2D.f`.
    pub(crate) fn step_symplectic_cons<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        let dt = self.dt;
        let dt2 = 0.5 * dt;
        let ddt_p = self.first_half_cons(f, dt2)?;
        let nb = self.cfg.nb;
        let ns = self.cfg.nstart;
        let np = self.cfg.np;
        {
            let st = &mut self.st;
            for i in ns..np {
                let (q, c, a) = (&mut st.p[i], &mut st.cons[i], &st.acc[i]);
                let e = st.corr[i].avol / q.pvol;
                q.pvol = (c.vol_o * (2.0 + e * dt)) / (2.0 - e * dt);
                c.vol_rho =
                    (c.vol_rho_o * (2.0 * c.vol_rho + a.ar * dt)) / (2.0 * c.vol_rho - a.ar * dt);
                q.rho = c.vol_rho / q.pvol;
            }
            for i in nb..np {
                let (q, c, a, o) = (&mut st.p[i], &mut st.cons[i], &st.acc[i], &st.old[i]);
                c.vol_rhou = c.vol_rhou_o + dt * a.ax;
                c.vol_rhow = c.vol_rhow_o + dt * a.az;
                q.u = c.vol_rhou / c.vol_rho;
                q.w = c.vol_rhow / c.vol_rho;
                q.x = o.x + K::from_f32(dt2 * (o.u + q.u));
                q.z = o.z + K::from_f32(dt2 * (o.w + q.w));
            }
        }
        self.energy_eos(ns..np, dt2, false);
        self.moving_objects_1();
        self.next_dt(ddt_p, Self::vts_cons);
        Ok(())
    }

    /// One step of `step_predictor_corrector_Conservative_2D.f`: after the common first half,
    /// the corrector's dt, the half-step update repeated with the new rates, then the
    /// extrapolation `2 * half - old` of the conserved variables and the positions.
    pub(crate) fn step_pc_cons<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        let dt2 = 0.5 * self.dt;
        let ddt_p = self.first_half_cons(f, dt2)?;
        self.next_dt(ddt_p, Self::vts_cons);
        let nb = self.cfg.nb;
        let ns = self.cfg.nstart;
        let np = self.cfg.np;
        let eos = self.cfg.eos;
        self.half_step_cons(dt2);
        let st = &mut self.st;
        for i in ns..np {
            let (c, a) = (&mut st.cons[i], &st.acc[i]);
            c.vol_total_e = c.vol_total_e_o + dt2 * a.ate;
        }
        for i in ns..np {
            let (q, c) = (&mut st.p[i], &mut st.cons[i]);
            q.pvol = 2.0 * q.pvol - c.vol_o;
            c.vol_rho = 2.0 * c.vol_rho - c.vol_rho_o;
            q.rho = c.vol_rho / q.pvol;
        }
        let two = K::from_f32(2.0);
        for i in nb..np {
            let (q, c, o) = (&mut st.p[i], &mut st.cons[i], &st.old[i]);
            q.x = two * q.x - o.x;
            q.z = two * q.z - o.z;
            c.vol_rhou = 2.0 * c.vol_rhou - c.vol_rhou_o;
            c.vol_rhow = 2.0 * c.vol_rhow - c.vol_rhow_o;
            q.u = c.vol_rhou / c.vol_rho;
            q.w = c.vol_rhow / c.vol_rho;
        }
        for i in ns..np {
            let (q, c) = (&mut st.p[i], &mut st.cons[i]);
            c.vol_total_e = 2.0 * c.vol_total_e - c.vol_total_e_o;
            c.total_e = c.vol_total_e / q.pvol;
            q.te = c.total_e / q.rho - 0.5 * (q.u * q.u + q.w * q.w);
            (q.p, q.cs) = eos.eval(q.rho, q.te);
        }
        self.moving_objects_1();
        Ok(())
    }
}

/// Monaghan's boundary with floating bodies, conservative formulation
/// (`celij/self_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f` with
/// `monaghanBC_FloatingBodies_2D.f`): body particles also repel each other and the fixed
/// boundary, with friction between sliding faces.
pub type MonaghanFloatingConservative = MonaghanBc<1, true>;
