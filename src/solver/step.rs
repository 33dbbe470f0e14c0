//! Time integrators. `step_predictor_corrector_2D.f` now; symplectic, Verlet and
//! Beeman plug in beside it through [`Integrator`], matched once per step.

use super::boundary::update_normals;
use super::cells::check_limits;
use super::engine::Forces;
use super::moving::moving_gate;
use super::par::each_particle;
use super::particles::{Old, Particle, Rates};
use super::real::Real;
use super::simulate::Sim;
use super::timestep::{variable_time_step, VtsParams};
use legacy_format::fortran::{list_record, Item};

/// `i_algorithm`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    PredictorCorrector,
    /// `i_algorithm = 2`, [`super::verlet`]
    Verlet,
    /// `i_algorithm = 4`, [`super::beeman`]
    Beeman,
    Symplectic,
    /// symplectic, conservative formulation (`iRiemannSolver = 1`)
    SymplecticConservative,
    /// predictor–corrector, conservative formulation (`iRiemannSolver = 1`)
    PredictorCorrectorConservative,
}

impl<K: Real> Sim<K> {
    /// `check_limits`: flags the particles that left the container (and moves them out of
    /// the way), counts them, and stops the run when too many are lost in one step. Every
    /// engine runs it before rebuilding its neighbours.
    pub fn check_limits_step(&mut self) -> anyhow::Result<()> {
        let nb = self.cfg.nb;
        let nbf = self.cfg.nbf;
        let lost = check_limits(
            &mut self.grid,
            &self.container,
            &mut self.st.p,
            &mut self.st.old,
            nb,
            nbf,
            self.time,
            self.itime,
            &mut self.out.log,
        )
        .map_err(|e| self.failure(&e.0))?;
        self.lost_total += lost;
        Ok(())
    }

    /// `ini_divide(2)`, divide the fluid, re-divide the moving boundary particles: the cell
    /// lists of the parity engine.
    pub(crate) fn divide_grid(&mut self) -> anyhow::Result<()> {
        let nb = self.cfg.nb;
        let nbf = self.cfg.nbf;
        self.grid.ini_divide(1);
        let np = self.cfg.np;
        let itime = self.itime;
        self.grid
            .divide(&self.st.p, nb..np, 1, itime)
            .map_err(|e| self.failure(&e.0))?;
        if self.cfg.iopt_moving_object {
            self.grid.recover_list();
            self.grid
                .divide(&self.st.p, nbf..nb, 0, itime)
                .map_err(|e| self.failure(&e.0))?;
        }
        Ok(())
    }

    pub(crate) fn vts(&mut self) -> f32 {
        let v = VtsParams {
            nb: self.cfg.nb,
            nstart_vts: self.cfg.nb,
            nbfm_bodies: if self.rigid.file.bodies.is_empty() {
                None
            } else {
                Some(self.cfg.nbfm)
            },
            grx: self.grx,
            grz: self.grz,
            h: self.cfg.ind.h,
            cfl: self.cfg.ind.cfl_number,
            visc_dt: self.visc_dt,
        };
        let s = variable_time_step(&self.st.p, &self.st.acc, &v);
        self.dt_1 = s.dt_1;
        self.dt_2 = s.dt_2;
        self.dt_new = s.dt_new;
        s.dt_new
    }

    /// One predictor–corrector step.
    pub(crate) fn step_pc<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        let dt2 = 0.5 * self.dt;
        let (ddt_p, idbc) = self.first_half(f, dt2)?;
        let nb = self.cfg.nb;
        let eos = self.cfg.eos;
        let rho0 = self.cfg.ind.rho0;
        self.next_dt(ddt_p, Self::vts);
        // per particle, in the Fortran's order of its loops: the density and energy at the
        // half step, the half-step positions and velocities, then both extrapolated to the
        // full step (the wall particles' density only every ndt_DBCPerform steps)
        let st = &mut self.st;
        let two = K::from_f32(2.0);
        each_particle(&mut st.p, &mut st.old, &st.rates, nb, |i, q, o, r| {
            if i >= nb {
                q.rho = o.rho + dt2 * r.rdot;
                q.te = o.te + dt2 * r.tedot;
                half_update(q, o, r, dt2);
                q.rho = 2.0 * q.rho - o.rho;
                q.pvol = q.pm / q.rho;
                q.te = 2.0 * q.te - o.te;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
                q.x = two * q.x - o.x;
                q.z = two * q.z - o.z;
                q.u = 2.0 * q.u - o.u;
                q.w = 2.0 * q.w - o.w;
            } else if idbc {
                q.rho = o.rho + dt2 * r.rdot;
                if q.rho < rho0 {
                    q.rho = rho0;
                }
                q.te = o.te + dt2 * r.tedot;
                q.rho = 2.0 * q.rho - o.rho;
                if q.rho < rho0 {
                    q.rho = rho0;
                }
                q.pvol = q.pm / q.rho;
                q.te = 2.0 * q.te - o.te;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
            }
        });
        self.moving_objects_1();
        Ok(())
    }

    /// The start of the first half of the predictor–corrector and symplectic steps, in both
    /// formulations: the step's banner, the lists, `ac` + `correct` (`evaluate`), then with
    /// the variable time step (`ivar_dt = 1`) the predictor's dt from those rates (`vts`),
    /// else 0.
    pub(crate) fn open_first_half<F: Forces<K>>(
        &mut self,
        f: &mut F,
        dt2: f32,
        evaluate: impl FnOnce(&mut F, &mut Self) -> anyhow::Result<()>,
        vts: impl FnOnce(&mut Self) -> f32,
    ) -> anyhow::Result<f32> {
        self.dt2 = dt2;
        self.step_banner();
        f.neighbour_lists(self)?;
        evaluate(f, self)?;
        let mut ddt_p = 0.0;
        if self.cfg.ind.ivar_dt == 1 {
            ddt_p = vts(self);
        }
        Ok(ddt_p)
    }

    /// The next step's dt with the variable time step (`ivar_dt = 1`): the smaller of the
    /// predictor's `ddt_p` and the corrector's, from the rates now (`vts`).
    pub(crate) fn next_dt(&mut self, ddt_p: f32, vts: impl FnOnce(&mut Self) -> f32) {
        if self.cfg.ind.ivar_dt == 1 {
            let ddt_c = vts(self);
            self.dt = if ddt_c < ddt_p { ddt_c } else { ddt_p };
        }
    }

    /// The "In step" line, written when `time/1000` is a whole number (in practice at 0).
    pub(crate) fn step_banner(&mut self) {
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
    }

    /// The steps' DBC counter (`nstep_DBC`, `iDBC`): with the dynamic boundary condition
    /// (IBC=2) the wall particles' densities are updated (Hughes & Graham correction) only
    /// every `ndt_DBCPerform` steps; true on those steps.
    pub(crate) fn dbc_due(&mut self) -> bool {
        if self.cfg.ind.ibc != 2 {
            return false;
        }
        self.nstep_dbc += 1;
        if self.nstep_dbc % self.cfg.ind.ndt_dbc_perform.max(1) == 0 {
            self.nstep_dbc = 0;
            return true;
        }
        false
    }

    /// `movingObjects(1)`: gate, paddle (then the normals with IBC=1), wedge, bodies.
    pub(crate) fn moving_objects_1(&mut self) {
        if let Some(g) = &self.cfg.gate {
            moving_gate(&mut self.st.p, g, self.time, self.dt, self.grid.zmax_ini);
        }
        let (nbf, nb) = (self.cfg.nbf, self.cfg.nb);
        if let Some(pd) = &mut self.movers.paddle {
            pd.apply(&mut self.st.p, self.time, self.cfg.pi);
            if self.cfg.ind.ibc == 1 {
                update_normals(
                    &mut self.normals,
                    &self.st.p,
                    nbf..nb,
                    &self.per,
                    self.cfg.nbfm,
                    self.cfg.ind.h,
                );
            }
        }
        if let Some(w) = &self.movers.wedge {
            w.apply(&mut self.st.p, nbf, nb, self.time, self.dt);
        }
        // the bodies use common dt2, the half of the step's entry dt
        self.rigid_motion(self.dt2);
    }

    /// `rigid_body_motion` when there are bodies and `itime > 0`; then the normals (IBC=1).
    pub(crate) fn rigid_motion(&mut self, dt2: f32) {
        if self.rigid.file.first_answer != 1 || self.itime <= 0 {
            return;
        }
        let rp = super::moving::RigidParams {
            dt2,
            grx: self.grx,
            grz: self.grz,
            periodic_x: self.cfg.periodic_x,
            xmax_c: self.container.xmax,
            xmin_c: self.container.xmin,
            xmax_d: self.container.xmax_d,
            xmin_d: self.container.xmin_d,
            vlx: self.cfg.ind.vlx,
        };
        self.rigid.apply(&mut self.st.p, &self.st.acc, &rp);
        if self.cfg.ind.ibc == 1 {
            let nb = self.cfg.nb;
            update_normals(
                &mut self.normals,
                &self.st.p,
                self.cfg.nbfm..nb,
                &self.per,
                self.cfg.nbfm,
                self.cfg.ind.h,
            );
        }
    }

    /// The first half of a step, common to the predictor–corrector and the symplectic scheme:
    /// lists, ac, correct, the predictor's dt, the saved state, the half-step update, and
    /// then the lists, ac and correct again at the half step. Returns `(ddt_p, iDBC)`.
    fn first_half<F: Forces<K>>(&mut self, f: &mut F, dt2: f32) -> anyhow::Result<(f32, bool)> {
        let ddt_p = self.open_first_half(f, dt2, F::evaluate, Self::vts)?;
        let nb = self.cfg.nb;
        let ns = self.cfg.nstart;
        let eos = self.cfg.eos;
        let rho0 = self.cfg.ind.rho0;
        let idbc = self.dbc_due();
        // per particle, in the Fortran's order of its loops: the state saved, the density,
        // volume, energy and pressure at the half step (the wall particles' only every
        // ndt_DBCPerform steps), then the fluid's half-step positions and velocities
        let st = &mut self.st;
        each_particle(&mut st.p, &mut st.old, &st.rates, nb, |i, q, o, r| {
            if i >= ns {
                *o = Old::of(q);
            }
            if i >= nb {
                q.rho = o.rho + dt2 * r.rdot;
                q.pvol = q.pm / q.rho;
                q.te = o.te + dt2 * r.tedot;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
                half_update(q, o, r, dt2);
            } else if idbc {
                q.rho = o.rho + dt2 * r.rdot;
                if q.rho < rho0 {
                    q.rho = rho0;
                }
                q.pvol = q.pm / q.rho;
                q.te = o.te + dt2 * r.tedot;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
            }
        });
        // movingObjects(0): only the rigid bodies
        self.rigid_motion(dt2);
        f.neighbour_lists(self)?;
        f.evaluate(self)?;
        Ok((ddt_p, idbc))
    }

    /// One symplectic step (`step_symplectic_2D.f`).
    pub(crate) fn step_symplectic<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        let dt = self.dt;
        let dt2 = 0.5 * dt;
        let (ddt_p, idbc) = self.first_half(f, dt2)?;
        let nb = self.cfg.nb;
        let eos = self.cfg.eos;
        let rho0 = self.cfg.ind.rho0;
        // per particle, in the Fortran's order of its loops: the density, volume, energy and
        // pressure of the full step (the wall particles' only every ndt_DBCPerform steps),
        // then the fluid's velocities and positions
        let st = &mut self.st;
        each_particle(&mut st.p, &mut st.old, &st.rates, nb, |i, q, o, r| {
            let fluid = i >= nb;
            if fluid || idbc {
                let e = -(r.rdot / q.rho);
                q.rho = (o.rho * (2.0 - e * dt)) / (2.0 + e * dt);
                if !fluid && q.rho < rho0 {
                    q.rho = rho0;
                }
                q.pvol = q.pm / q.rho;
                q.te += dt2 * r.tedot;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
            }
            if fluid {
                q.u = o.u + dt * r.udot;
                q.w = o.w + dt * r.wdot;
                q.x = o.x + K::from_f32(dt2 * (o.u + q.u));
                q.z = o.z + K::from_f32(dt2 * (o.w + q.w));
            }
        });
        self.moving_objects_1();
        self.next_dt(ddt_p, Self::vts);
        Ok(())
    }
}

/// A fluid particle's half step: `xp = xo + dt2*xdot`, `zp`, `up = uo + dt2*udot`, `wp`.
#[inline(always)]
fn half_update<K: Real>(q: &mut Particle<K>, o: &Old<K>, r: &Rates, dt2: f32) {
    q.x = o.x + K::from_f32(dt2 * r.xdot);
    q.z = o.z + K::from_f32(dt2 * r.zdot);
    q.u = o.u + dt2 * r.udot;
    q.w = o.w + dt2 * r.wdot;
}
