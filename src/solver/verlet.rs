//! The Verlet scheme (`step_verlet_2D.f`, `i_algorithm = 2`).
//!
//! One `ac` sweep per step. Every `ndt_VerletPerform`-th step is an Euler step
//! (`u = u_o + dt*udot`, `rho = rho_o + dt*rdot`); the others are the leapfrog
//! `u = u_{-1} + 2 dt udot`, `rho = rho_{-1} + 2 dt rdot`. Positions always move by
//! `x = x_o + dt*xdot + udot*dt²/2`. The density of every particle from `nstart` on (all of
//! them with Dalrymple boundaries) is integrated each step, without the DBC counter and
//! without the `rho0` floor of the other schemes.
//!
//! The values at `t - dt` (`um1`, `wm1`, `rhom1`, `TEm1`) are always the old values of the
//! step before, so they live only inside the step here; the counter `nstep_verlet` is
//! [`Sim::nstep_verlet`].

use super::engine::Forces;
use super::particles::Old;
use super::real::Real;
use super::simulate::Sim;
use legacy_format::fortran::{list_record, Item};

impl<K: Real> Sim<K> {
    /// getdata's start values for the Verlet scheme: the old state is the initial one.
    pub(crate) fn verlet_init(&mut self) {
        let st = &mut self.st;
        for (q, o) in st.p.iter_mut().zip(st.old.iter_mut()) {
            o.x = q.x;
            o.z = q.z;
            o.rho = q.rho;
            o.u = q.u;
            o.w = q.w;
            q.pr = q.p / (q.rho * q.rho);
            o.te = q.te;
        }
        self.nstep_verlet = 0;
        // common dt2 (the floating bodies' half step) is never set by this scheme: it stays 0
        self.dt2 = 0.0;
    }

    /// One Verlet step.
    pub(crate) fn step_verlet<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        // this scheme's banner goes to the screen only, without itime
        let t1000 = (self.time * 1.0) / 1000.0;
        if t1000 == (t1000 as i32) as f32 {
            let l = list_record(&[Item::S("In step:   time = "), Item::R4(self.time)]);
            self.out.log.out(&l);
        }
        f.neighbour_lists(self)?;
        f.evaluate(self)?;
        if self.cfg.ind.ivar_dt == 1 {
            self.dt = self.vts();
        }
        let dt = self.dt;
        let dtsq_05 = 0.5 * dt * dt;
        let two_dt = 2.0 * dt;
        self.nstep_verlet += 1;
        let euler = self.nstep_verlet % self.cfg.ind.ndt_verlet_perform.max(1) == 0;
        if euler {
            self.nstep_verlet = 0;
        }
        let (nb, ns) = (self.cfg.nb, self.cfg.nstart);
        let eos = self.cfg.eos;
        let st = &mut self.st;
        for i in ns..st.p.len() {
            let (q, o, r) = (&mut st.p[i], &mut st.old[i], &st.rates[i]);
            // the values at t - dt, then the old values become those at t
            let m1 = *o;
            *o = Old {
                p: o.p,
                ..Old::of(q)
            };
            if i >= nb {
                q.x = o.x + K::from_f32(r.xdot * dt) + K::from_f32(r.udot * dtsq_05);
                q.z = o.z + K::from_f32(r.zdot * dt) + K::from_f32(r.wdot * dtsq_05);
                if euler {
                    q.u = o.u + r.udot * dt;
                    q.w = o.w + r.wdot * dt;
                } else {
                    q.u = m1.u + two_dt * r.udot;
                    q.w = m1.w + two_dt * r.wdot;
                }
            }
            if euler {
                q.rho = o.rho + dt * r.rdot;
                q.pvol = q.pm / q.rho;
                q.te = o.te + dt * r.tedot;
            } else {
                q.rho = m1.rho + two_dt * r.rdot;
                q.pvol = q.pm / q.rho;
                q.te = m1.te + two_dt * r.tedot;
            }
            (q.p, q.cs) = eos.eval(q.rho, q.te);
        }
        self.moving_objects_1();
        Ok(())
    }
}
