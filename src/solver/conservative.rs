//! The conservative Riemann formulation (`iRiemannSolver = 1`, Vila; SPEC §5.14): the state is
//! carried as volume-weighted conserved variables, and these routines replace their plain
//! twins: `ac_Conservative_2D.f` (the pair sweep of [`super::ac`] with the pair of
//! `self/celij_BC_Monaghan_RiemannConservative_2D.f` and `gradients_calc_Conservative_2D.f`),
//! `correct_Conservative_2D.f`, `variable_time_step_Conservative_2D.f`,
//! `step_symplectic_Conservative_2D.f`, and the PART column 7 of `poute_Conservative_2D.f`
//! (`Volrho`).

use super::ac::{sweep_with, AcCtx, PairOp};
use super::boundary::BoundaryTreatment;
use super::kernels::Kernel;
use super::particles::{pair_mut, Particle};
use super::real::Real;
use super::riemann::{solve_conservative, Jumps, RiemannConsts, RiemannProblem, Side};
use super::simulate::Sim;
use super::viscosity::{PairTerms, Viscosity};
use legacy_format::fortran::{list_record, Item};
use std::marker::PhantomData;

/// The conserved variables of one particle (`Volrho`, `Volrhou`, `Volrhow`, `TotalE`,
/// `VolTotalE`); `pVol` and `rhop` live in [`Particle`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ConsVars {
    pub vol_rho: f32,
    pub vol_rhou: f32,
    pub vol_rhow: f32,
    pub total_e: f32,
    pub vol_total_e: f32,
}

/// Their values at the start of the step (`Volo`, `Volrhoo`, `Volrhouo`, `Volrhowo`,
/// `VolTotalEo`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ConsOld {
    pub vol: f32,
    pub vol_rho: f32,
    pub vol_rhou: f32,
    pub vol_rhow: f32,
    pub vol_total_e: f32,
}

/// The extra accumulators of the conservative sweep: `aVol`, and the CSPH gradients of
/// ρu, ρw, ρ, E (`[drhoudx, drhoudz, drhowdx, drhowdz, drhodx, drhodz, dTotalEdx,
/// dTotalEdz]`) with their values of the previous sweep (`*_CSPHo`), which the MUSCL
/// reconstruction reads.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ConsAcc {
    pub avol: f32,
    pub grad: [f32; 8],
    pub grad_o: [f32; 8],
}

/// Everything the conservative formulation adds to the state of a run.
#[derive(Debug, Clone)]
pub struct ConsState {
    pub v: Vec<ConsVars>,
    pub o: Vec<ConsOld>,
    pub a: Vec<ConsAcc>,
    pub rc: RiemannConsts,
}

impl ConsState {
    /// getdata: `Volrho = pm`, `Volrhou = pVol*rhop*up`, `Volrhow`, `TotalE = rhop*(TEp +
    /// ½(u²+w²))`, `VolTotalE = pVol*TotalE`, for every particle.
    pub fn new<K: Real>(p: &[Particle<K>], rc: RiemannConsts) -> Self {
        let v = p
            .iter()
            .map(|q| {
                let total_e = q.rho * (q.te + 0.5 * (q.u * q.u + q.w * q.w));
                ConsVars {
                    vol_rho: q.pm,
                    vol_rhou: (q.pvol * q.rho) * q.u,
                    vol_rhow: (q.pvol * q.rho) * q.w,
                    total_e,
                    vol_total_e: q.pvol * total_e,
                }
            })
            .collect();
        ConsState {
            v,
            o: vec![ConsOld::default(); p.len()],
            a: vec![ConsAcc::default(); p.len()],
            rc,
        }
    }

    /// PART column 7 (`Volrho`).
    pub fn column7(&self) -> Vec<f32> {
        self.v.iter().map(|v| v.vol_rho).collect()
    }
}

/// The pair of `self/celij_BC_Monaghan_RiemannConservative_2D.f`.
struct ConsOp<'a, 'b, Kern, Visc, Bc> {
    ctx: &'b mut AcCtx<'a>,
    v: &'b [ConsVars],
    ca: &'b mut [ConsAcc],
    rc: &'b RiemannConsts,
    problem: Option<(usize, usize, RiemannProblem)>,
    _m: PhantomData<(Kern, Visc, Bc)>,
}

impl<K: Real, Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment> PairOp<K>
    for ConsOp<'_, '_, Kern, Visc, Bc>
{
    #[inline(always)]
    fn pair(&mut self, p: &[Particle<K>], i: usize, j: usize, drx: K, drz: K, rr2: f32) {
        let ctx = &mut *self.ctx;
        ctx.pairs += 1;
        let c = ctx.c;
        let (pi, pj) = (&p[i], &p[j]);
        let dux = pi.u - pj.u;
        let duz = pi.w - pj.w;
        let (wab, frx, frz) = Kern::eval(&c.kc, rr2, drx, drz);
        let (frxi, frzi, frxj, frzj) = (frx, frz, frx, frz);
        let robar = 0.5 * (pi.rho + pj.rho);
        let one_over_rhobar = 2.0 / (pi.rho + pj.rho);
        let cbar = 0.5 * (pi.cs + pj.cs);
        let dot = (drx * K::from_f32(dux) + drz * K::from_f32(duz)).to_f32();
        let vd = dot / (rr2 + c.eta2);
        if vd > ctx.visc_dt {
            ctx.visc_dt = vd;
        }
        let nb = c.nb;
        if i >= nb && j >= nb {
            let (vi, vj) = (&self.v[i], &self.v[j]);
            let rhou_i = vi.vol_rhou / pi.pvol;
            let rhow_i = vi.vol_rhow / pi.pvol;
            let jumps = Jumps {
                drho: pi.rho - pj.rho,
                drhou: rhou_i - vj.vol_rhou / pj.pvol,
                drhow: rhow_i - vj.vol_rhow / pj.pvol,
                dtotal_e: vi.total_e - vj.total_e,
            };
            let (gi, gj) = (self.ca[i].grad_o, self.ca[j].grad_o);
            let side = |q: &Particle<K>, v: &ConsVars, g| Side {
                x: q.x,
                z: q.z,
                u: q.u,
                w: q.w,
                rho: q.rho,
                e: v.total_e,
                grad: g,
            };
            let star = match solve_conservative(
                self.rc,
                &side(pi, vi, &gi),
                &side(pj, vj, &gj),
                drx,
                drz,
                rr2,
                &jumps,
            ) {
                Ok(s) => s,
                Err(e) => {
                    if self.problem.is_none() {
                        self.problem = Some((i, j, e));
                    }
                    return;
                }
            };
            let (u_a, w_a, rho_a, p_a) = (star.u_a, star.w_a, star.rho_a, star.p_a);
            let (u_0, w_0) = (star.u_0, star.w_0);
            let p_v_x1 = ((rho_a * u_a) * (u_a - u_0)) + p_a;
            let p_v_x3 = (rho_a * w_a) * (u_a - u_0);
            let p_v_z1 = (rho_a * u_a) * (w_a - w_0);
            let p_v_z3 = ((rho_a * w_a) * (w_a - w_0)) + p_a;
            let frx_tmpj = (pj.pvol * 2.0) * frxi;
            let frz_tmpj = (pj.pvol * 2.0) * frzi;
            let frx_tmpi = (pi.pvol * 2.0) * frxj;
            let frz_tmpi = (pi.pvol * 2.0) * frzj;
            let (ai, aj) = pair_mut(ctx.acc, i, j);
            ai.ax -= p_v_x1 * frx_tmpj + p_v_x3 * frz_tmpj;
            ai.az -= p_v_z1 * frx_tmpj + p_v_z3 * frz_tmpj;
            aj.ax += p_v_x1 * frx_tmpi + p_v_x3 * frz_tmpi;
            aj.az += p_v_z1 * frx_tmpi + p_v_z3 * frz_tmpi;
            // gradients_calc (conservative)
            {
                let (ci, cj) = pair_mut(self.ca, i, j);
                let fni = pj.pvol * frxi;
                let fzi = pj.pvol * frzi;
                let fnj = pi.pvol * frxj;
                let fzj = pi.pvol * frzj;
                let d = [jumps.drhou, jumps.drhow, jumps.drho, jumps.dtotal_e];
                for (k, dk) in d.iter().enumerate() {
                    ci.grad[2 * k] -= dk * fni;
                    ci.grad[2 * k + 1] -= dk * fzi;
                    cj.grad[2 * k] -= dk * fnj;
                    cj.grad[2 * k + 1] -= dk * fzj;
                }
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
                pmi: pi.pm,
                pmj: pj.pm,
            };
            let _ = Visc::pair(c, &t, ai, aj, &ctx.tau[i], &ctx.tau[j]);
            let dot2ai = (u_a - u_0) * frx_tmpi + (w_a - w_0) * frz_tmpi;
            let dot2aj = (u_a - u_0) * frx_tmpj + (w_a - w_0) * frz_tmpj;
            ai.ar -= rho_a * dot2aj;
            aj.ar += rho_a * dot2ai;
            let dot2i = dux * frxi + duz * frzi;
            let dot2j = dux * frxj + duz * frzj;
            {
                let (ci, cj) = pair_mut(self.ca, i, j);
                ci.avol -= dot2i * pj.pvol;
                cj.avol -= dot2j * pi.pvol;
            }
            let te_a = star.total_e_a;
            ai.ate -= te_a * dot2aj + p_a * (u_a * frx_tmpj + w_a * frz_tmpj);
            aj.ate += te_a * dot2ai + p_a * (u_a * frx_tmpi + w_a * frz_tmpi);
            let a = (pj.pm * wab) * one_over_rhobar;
            ai.ux -= dux * a;
            ai.wx -= duz * a;
            let b = (pi.pm * wab) * one_over_rhobar;
            aj.ux += dux * b;
            aj.wx += duz * b;
            if ctx.vort {
                let cc = pj.pm / pi.rho;
                ai.curl_a += (duz * frxi) * cc;
                ai.curl_b += (dux * frzi) * cc;
                let d = pi.pm / pj.rho;
                aj.curl_a += (duz * frxj) * d;
                aj.curl_b += (dux * frzj) * d;
            }
        } else {
            let (vi, vj) = (self.v[i].vol_rho, self.v[j].vol_rho);
            Bc::cons_boundary_pair(ctx, p, i, j, drx, drz, dux, duz, vi, vj);
        }
    }
}

impl<K: Real> Sim<K> {
    fn cons(&self) -> &ConsState {
        self.cons.as_ref().expect("conservative state")
    }

    /// `ac` (conservative) + `correct` (conservative).
    fn ac_correct_conservative<Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment>(
        &mut self,
    ) -> anyhow::Result<()> {
        let vort = self.ipoute && self.cfg.ind.i_vort == 1;
        let (nbfm, nb, ns) = (self.cfg.nbfm, self.cfg.nb, self.cfg.nstart);
        let cs = self.cons.as_mut().expect("conservative state");
        let st = &mut self.st;
        for i in nbfm..nb {
            let a = &mut st.acc[i];
            a.ax = 0.0;
            a.az = 0.0;
            a.ar = 0.0;
            a.ate = 0.0;
            cs.a[i].avol = 0.0;
        }
        for i in ns..st.p.len() {
            let a = &mut st.acc[i];
            a.ax = 0.0;
            a.az = 0.0;
            a.ar = 0.0;
            a.ate = 0.0;
            a.ux = 0.0;
            a.wx = 0.0;
            let c = &mut cs.a[i];
            c.avol = 0.0;
            c.grad_o = c.grad;
            c.grad = [0.0; 8];
            if vort {
                a.curl_a = 0.0;
                a.curl_b = 0.0;
            }
        }
        let mut ctx = AcCtx {
            acc: &mut st.acc,
            tau: &st.tau,
            c: &self.pc,
            normals: &self.normals,
            visc_dt: self.visc_dt,
            vort,
            pairs: 0,
            fric: &mut self.rigid.friction,
        };
        let mut op = ConsOp::<Kern, Visc, Bc> {
            ctx: &mut ctx,
            v: &cs.v,
            ca: &mut cs.a,
            rc: &cs.rc,
            problem: None,
            _m: PhantomData,
        };
        sweep_with(
            &self.grid,
            &st.p,
            &self.per,
            self.pc.kc.fourh2,
            false,
            Bc::BOUNDARY_PAIRS,
            &mut op,
        );
        let problem = op.problem;
        let (visc_dt, pairs) = (ctx.visc_dt, ctx.pairs);
        self.visc_dt = visc_dt;
        self.pairs += pairs;
        self.kernel_calls += 1;
        if let Some((i, j, e)) = problem {
            self.out.log.out("");
            self.out
                .log
                .out(&list_record(&[Item::S("Problem in Riemann Solver")]));
            return Err(self.failure(&format!(
                "Riemann solver: no HLLC region for the pair {} {} (u_L {}, u_R {}, rho_L {}, rho_R {}, p_L {}, p_R {}, p_star {}, S_L {}, S_star {}, S_R {})",
                i + 1,
                j + 1,
                e.u_l,
                e.u_r,
                e.rho_l,
                e.rho_r,
                e.p_l,
                e.p_r,
                e.p_star,
                e.s_l,
                e.s_star,
                e.s_r
            )));
        }
        let eps = self.cfg.ind.eps;
        let st = &mut self.st;
        for i in ns..st.p.len() {
            let r = &mut st.rates[i];
            r.xcor = eps * st.acc[i].ux;
            r.zcor = eps * st.acc[i].wx;
        }
        // correct (conservative): volume-weighted rates, gravity on Volrho
        let cs = self.cons.as_mut().expect("conservative state");
        let (grx, grz) = (self.grx, self.grz);
        for i in nb..st.p.len() {
            let q = &st.p[i];
            let a = &mut st.acc[i];
            let c = &mut cs.a[i];
            let fl = q.iflag as f32;
            c.avol *= q.pvol;
            a.ar *= q.pvol;
            a.ax = q.pvol * a.ax + (cs.v[i].vol_rho * grx) * fl;
            a.az = q.pvol * a.az + (cs.v[i].vol_rho * grz) * fl;
            a.ate *= q.pvol;
        }
        for i in nb..st.p.len() {
            let r = &mut st.rates[i];
            r.xdot = st.p[i].u + r.xcor;
            r.zdot = st.p[i].w + r.zcor;
        }
        Ok(())
    }

    /// `variable_time_step` (conservative): the force `ax - Volrho*grx`, scaled back by
    /// `sqrt(Volrho)`.
    fn vts_conservative(&mut self) -> f32 {
        let cs = self.cons();
        let (p, acc) = (&self.st.p, &self.st.acc);
        let (grx, grz) = (self.grx, self.grz);
        let mut fa_max: f32 = -1000.0;
        let mut cs_max: f32 = -1000.0;
        let mut i_fa: Option<usize> = None;
        let nstart = if self.cfg.ind.ibc == 1 {
            self.cfg.nstart
        } else {
            self.cfg.nb
        };
        for i in nstart..p.len() {
            let x = acc[i].ax - cs.v[i].vol_rho * grx;
            let z = acc[i].az - cs.v[i].vol_rho * grz;
            let fa = (x * x + z * z).sqrt();
            if fa >= fa_max {
                i_fa = Some(i);
                fa_max = fa;
            }
            if p[i].cs >= cs_max {
                cs_max = p[i].cs;
            }
        }
        if !self.rigid.file.bodies.is_empty() {
            for i in self.cfg.nbfm..self.cfg.nb {
                let fa = (acc[i].ax * acc[i].ax + acc[i].az * acc[i].az).sqrt();
                if fa >= fa_max {
                    i_fa = Some(i);
                    fa_max = fa;
                }
                if p[i].cs >= cs_max {
                    cs_max = p[i].cs;
                }
                let vel = (p[i].u * p[i].u + p[i].w * p[i].w).sqrt();
                if vel >= cs_max {
                    cs_max = vel;
                }
            }
            #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN counts as "not > 0"
            if !(fa_max.abs() > 0.0) {
                i_fa = None;
            }
        }
        let h = self.cfg.ind.h;
        let dt_1 = match i_fa {
            Some(i) => {
                let (ax, az) = (acc[i].ax, acc[i].az);
                let fs = (ax * ax + az * az).powf(0.25) / cs.v[i].vol_rho.sqrt();
                h.sqrt() / fs
            }
            None => h.sqrt() / (grx * grx + grz * grz).powf(0.25),
        };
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

    /// The thermal energy and the EoS from the conserved variables (`TotalE = VolTotalE/pVol`,
    /// `TEp = TotalE/rhop - ½(u²+w²)`).
    fn energy_eos(&mut self) {
        let eos = self.cfg.eos;
        let ns = self.cfg.nstart;
        let cs = self.cons.as_mut().expect("conservative state");
        for i in ns..self.st.p.len() {
            let q = &mut self.st.p[i];
            let v = &mut cs.v[i];
            v.total_e = v.vol_total_e / q.pvol;
            q.te = (v.total_e / q.rho) - 0.5 * (q.u * q.u + q.w * q.w);
            (q.p, q.cs) = eos.eval(q.rho, q.te);
        }
    }

    /// One step of `step_symplectic_Conservative_2D.f`.
    pub(crate) fn step_symplectic_conservative<
        Kern: Kernel,
        Visc: Viscosity,
        Bc: BoundaryTreatment,
    >(
        &mut self,
    ) -> anyhow::Result<()> {
        let dt = self.dt;
        let dt2 = 0.5 * dt;
        self.dt2 = dt2;
        let t1000 = (self.time * 1.0) / 1000.0;
        if t1000 == (t1000 as i32) as f32 {
            let l = list_record(&[
                Item::S("In step:   time = "),
                Item::R4(self.time),
                Item::S(" itime = "),
                Item::I(self.itime),
            ]);
            self.out.log.both(&l);
        }
        self.neighbour_lists()?;
        self.ac_correct_conservative::<Kern, Visc, Bc>()?;
        let mut ddt_p = 0.0;
        if self.cfg.ind.ivar_dt == 1 {
            ddt_p = self.vts_conservative();
        }
        let (nb, ns) = (self.cfg.nb, self.cfg.nstart);
        {
            let cs = self.cons.as_mut().expect("conservative state");
            let st = &mut self.st;
            for i in ns..st.p.len() {
                let q = &st.p[i];
                st.old[i] = super::particles::Old {
                    x: q.x,
                    z: q.z,
                    u: q.u,
                    w: q.w,
                    p: q.p,
                    rho: q.rho,
                    te: q.te,
                };
                let v = &cs.v[i];
                cs.o[i] = ConsOld {
                    vol: q.pvol,
                    vol_rho: v.vol_rho,
                    vol_rhou: v.vol_rhou,
                    vol_rhow: v.vol_rhow,
                    vol_total_e: v.vol_total_e,
                };
            }
            for i in ns..st.p.len() {
                let q = &mut st.p[i];
                let (o, v) = (&cs.o[i], &mut cs.v[i]);
                q.pvol = o.vol + dt2 * cs.a[i].avol;
                v.vol_rho = o.vol_rho + dt2 * st.acc[i].ar;
                q.rho = v.vol_rho / q.pvol;
            }
            for i in nb..st.p.len() {
                let (q, old, r, a) = (&mut st.p[i], &st.old[i], &st.rates[i], &st.acc[i]);
                let (o, v) = (&cs.o[i], &mut cs.v[i]);
                q.x = old.x + K::from_f32(dt2 * r.xdot);
                q.z = old.z + K::from_f32(dt2 * r.zdot);
                v.vol_rhou = o.vol_rhou + dt2 * a.ax;
                v.vol_rhow = o.vol_rhow + dt2 * a.az;
                q.u = v.vol_rhou / v.vol_rho;
                q.w = v.vol_rhow / v.vol_rho;
            }
            for i in ns..st.p.len() {
                cs.v[i].vol_total_e = cs.o[i].vol_total_e + dt2 * st.acc[i].ate;
            }
        }
        self.energy_eos();
        // movingObjects(0): the rigid bodies only
        self.rigid_motion_conservative(dt2)?;
        self.neighbour_lists()?;
        self.ac_correct_conservative::<Kern, Visc, Bc>()?;
        {
            let cs = self.cons.as_mut().expect("conservative state");
            let st = &mut self.st;
            for i in ns..st.p.len() {
                let q = &mut st.p[i];
                let (o, v) = (&cs.o[i], &mut cs.v[i]);
                let e = cs.a[i].avol / q.pvol;
                q.pvol = (o.vol * (2.0 + e * dt)) / (2.0 - e * dt);
                let ar = st.acc[i].ar;
                v.vol_rho = (o.vol_rho * (2.0 * v.vol_rho + ar * dt)) / (2.0 * v.vol_rho - ar * dt);
                q.rho = v.vol_rho / q.pvol;
            }
            for i in nb..st.p.len() {
                let (q, old, a) = (&mut st.p[i], &st.old[i], &st.acc[i]);
                let (o, v) = (&cs.o[i], &mut cs.v[i]);
                v.vol_rhou = o.vol_rhou + dt * a.ax;
                v.vol_rhow = o.vol_rhow + dt * a.az;
                q.u = v.vol_rhou / v.vol_rho;
                q.w = v.vol_rhow / v.vol_rho;
                q.x = old.x + K::from_f32(dt2 * (old.u + q.u));
                q.z = old.z + K::from_f32(dt2 * (old.w + q.w));
            }
            for i in ns..st.p.len() {
                cs.v[i].vol_total_e += dt2 * st.acc[i].ate;
            }
        }
        self.energy_eos();
        self.moving_objects_1();
        if self.cfg.ind.ivar_dt == 1 {
            let ddt_c = self.vts_conservative();
            self.dt = if ddt_c < ddt_p { ddt_c } else { ddt_p };
        }
        Ok(())
    }

    /// `rigid_body_motion_Conservative`: apart from its diagnostics (never reached), the same
    /// update as `rigid_body_motion`.
    fn rigid_motion_conservative(&mut self, dt2: f32) -> anyhow::Result<()> {
        self.rigid_motion(dt2);
        Ok(())
    }
}

/// The Riemann options of INDAT, checked; the conserved variables when `iRiemannSolver = 1`.
pub fn riemann_setup<K: Real>(
    cfg: &super::getdata::Config,
    p: &[Particle<K>],
    opts: &super::RunOptions,
) -> anyhow::Result<Option<ConsState>> {
    use anyhow::bail;
    let ind = &cfg.ind;
    match ind.i_riemann_solver {
        0 => return Ok(None),
        1 | 2 => {}
        n => bail!("INDAT line 39: iRiemannSolver must be 0, 1 or 2, found {n}"),
    }
    if ind.ibc != 1 {
        bail!(
            "INDAT line 5: a Riemann solver needs Monaghan's boundary (IBC = 1), found IBC = {} (SPHysics has no Dalrymple Riemann pair)",
            ind.ibc
        );
    }
    if ind.i_viscos == 1 {
        bail!("INDAT line 4: a Riemann solver cannot be combined with artificial viscosity (i_viscos = 1)");
    }
    if ind.i_riemann_solver == 2 {
        bail!("INDAT line 39: the non-conservative Riemann solver (iRiemannSolver = 2) is not ported yet");
    }
    if ind.i_viscos == 3 {
        bail!("INDAT line 4: the SPS model has no conservative formulation (i_viscos = 3 with iRiemannSolver = 1)");
    }
    if ind.i_algorithm != 3 {
        bail!(
            "INDAT line 2: the conservative formulation is ported with the symplectic step only (i_algorithm = 3), found {}",
            ind.i_algorithm
        );
    }
    if opts.resume {
        bail!("--resume: the checkpoint does not hold the conserved variables of the Riemann formulation yet; rerun the case");
    }
    let i_gamma = match cfg.eos {
        super::eos::Eos::Tait { i_gamma, .. } => i_gamma,
        _ => 0,
    };
    let rc = RiemannConsts {
        tvd: ind.i_tvd == 1,
        beta_lim: ind.beta_lim,
        eos: cfg.eos,
        i_eos: ind.i_eos,
        gamma: ind.gamma,
        b: ind.b,
        rho0: ind.rho0,
        cs0: cfg.cs0,
        i_gamma,
    };
    Ok(Some(ConsState::new(p, rc)))
}
