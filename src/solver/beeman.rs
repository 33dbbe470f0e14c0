//! The Beeman scheme (`step_beeman_2D.f`, `i_algorithm = 4`): a predictor and a corrector,
//! each after its own `ac` sweep, with the rates of the two steps before
//! (`udoto`/`udotm1`, `wdoto`/`wdotm1`, `rdoto`/`rdotm1`).
//!
//! **Deviation from the Fortran.** The step size of a Beeman step is
//! `min(ddt_p, ddt_c)`, the predictor's and the corrector's step sizes of the step before.
//! In the Fortran these two are locals of the step routine that are never set before their
//! first use (getdata sets its own locals of the same names), so in practice the step size
//! is 0 and time never advances. Here both start from INDAT's `dt`, as getdata meant, and
//! are kept from step to step. A Beeman run therefore has no Fortran reference to match.

use super::engine::Forces;
use super::particles::Old;
use super::real::Real;
use super::simulate::Sim;

/// The Beeman scheme's memory: the rates of the previous steps and the two step sizes.
#[derive(Debug, Clone, Default)]
pub struct BeemanHistory {
    pub udoto: Vec<f32>,
    pub wdoto: Vec<f32>,
    pub rdoto: Vec<f32>,
    pub udotm1: Vec<f32>,
    pub wdotm1: Vec<f32>,
    pub rdotm1: Vec<f32>,
    /// the predictor's step size (from the variable time step), INDAT's dt at first
    pub ddt_p: f32,
    /// the corrector's step size, INDAT's dt at first
    pub ddt_c: f32,
}

impl BeemanHistory {
    /// The start of a run: zero rates, both step sizes INDAT's `dt`.
    pub fn new(np: usize, dt: f32) -> Self {
        BeemanHistory {
            udoto: vec![0.0; np],
            wdoto: vec![0.0; np],
            rdoto: vec![0.0; np],
            udotm1: vec![0.0; np],
            wdotm1: vec![0.0; np],
            rdotm1: vec![0.0; np],
            ddt_p: dt,
            ddt_c: dt,
        }
    }

    /// The per-particle arrays, in checkpoint order.
    pub fn arrays_mut(&mut self) -> [&mut Vec<f32>; 6] {
        [
            &mut self.udoto,
            &mut self.wdoto,
            &mut self.rdoto,
            &mut self.udotm1,
            &mut self.wdotm1,
            &mut self.rdotm1,
        ]
    }

    /// The per-particle arrays, in checkpoint order.
    pub fn arrays(&self) -> [&Vec<f32>; 6] {
        [
            &self.udoto,
            &self.wdoto,
            &self.rdoto,
            &self.udotm1,
            &self.wdotm1,
            &self.rdotm1,
        ]
    }
}

impl<K: Real> Sim<K> {
    /// One Beeman step.
    pub(crate) fn step_beeman<F: Forces<K>>(&mut self, f: &mut F) -> anyhow::Result<()> {
        let bh = &self.beeman;
        let dt = if bh.ddt_c < bh.ddt_p {
            bh.ddt_c
        } else {
            bh.ddt_p
        };
        self.dt = dt;
        let dt2 = 0.5 * dt;
        self.dt2 = dt2;
        let dt_sq = dt * dt;
        self.step_banner();
        f.neighbour_lists(self)?;
        let (nb, ns, np) = (self.cfg.nb, self.cfg.nstart, self.cfg.np);
        {
            let (st, bh) = (&mut self.st, &mut self.beeman);
            for i in ns..np {
                bh.udotm1[i] = bh.udoto[i];
                bh.wdotm1[i] = bh.wdoto[i];
                bh.rdotm1[i] = bh.rdoto[i];
                let q = &st.p[i];
                st.old[i] = Old::of(q);
            }
        }
        f.evaluate(self)?;
        if self.cfg.ind.ivar_dt == 1 {
            self.beeman.ddt_p = self.vts();
        }
        let eos = self.cfg.eos;
        let rho0 = self.cfg.ind.rho0;
        let idbc = self.dbc_due();
        // predictor
        {
            let (st, bh) = (&mut self.st, &mut self.beeman);
            for i in nb..st.p.len() {
                let (q, o, r) = (&mut st.p[i], &st.old[i], &st.rates[i]);
                let (um1, wm1) = (bh.udotm1[i], bh.wdotm1[i]);
                q.x = o.x + K::from_f32(r.xdot * dt) + K::from_f32(((2.0 * r.udot) * dt_sq) / 3.0)
                    - K::from_f32((um1 * dt_sq) / 6.0);
                q.z = o.z + K::from_f32(r.zdot * dt) + K::from_f32(((2.0 * r.wdot) * dt_sq) / 3.0)
                    - K::from_f32((wm1 * dt_sq) / 6.0);
                q.u = (o.u + (1.5 * r.udot) * dt) - (0.5 * um1) * dt;
                q.w = (o.w + (1.5 * r.wdot) * dt) - (0.5 * wm1) * dt;
                bh.udoto[i] = r.udot;
                bh.wdoto[i] = r.wdot;
            }
            let mut pred = |i: usize, clamp: bool| {
                let (q, o, r) = (&mut st.p[i], &st.old[i], &st.rates[i]);
                q.rho = (o.rho + (1.5 * r.rdot) * dt) - (0.5 * bh.rdotm1[i]) * dt;
                if clamp && q.rho < rho0 {
                    q.rho = rho0;
                }
                q.pvol = q.pm / q.rho;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
                q.te = o.te + dt2 * r.tedot;
                bh.rdoto[i] = r.rdot;
            };
            for i in nb..np {
                pred(i, false);
            }
            if idbc {
                for i in 0..nb {
                    pred(i, true);
                }
            }
        }
        // corrector
        f.neighbour_lists(self)?;
        f.evaluate(self)?;
        if self.cfg.ind.ivar_dt == 1 {
            self.beeman.ddt_c = self.vts();
        }
        {
            let (st, bh) = (&mut self.st, &self.beeman);
            for i in nb..st.p.len() {
                let (q, o, r) = (&mut st.p[i], &st.old[i], &st.rates[i]);
                q.x = o.x
                    + K::from_f32(dt * r.xdot)
                    + K::from_f32((r.udot * dt_sq) / 6.0)
                    + K::from_f32((bh.udoto[i] * dt_sq) / 3.0);
                q.z = o.z
                    + K::from_f32(dt * r.zdot)
                    + K::from_f32((r.wdot * dt_sq) / 6.0)
                    + K::from_f32((bh.wdoto[i] * dt_sq) / 3.0);
                q.u = o.u + (((5.0 * r.udot + 8.0 * bh.udoto[i]) - bh.udotm1[i]) * dt) / 12.0;
                q.w = o.w + (((5.0 * r.wdot + 8.0 * bh.wdoto[i]) - bh.wdotm1[i]) * dt) / 12.0;
            }
            let np = st.p.len();
            let mut corr = |i: usize, clamp: bool| {
                let (q, o, r) = (&mut st.p[i], &st.old[i], &st.rates[i]);
                let (ro, rm1) = (bh.rdoto[i], bh.rdotm1[i]);
                q.rho = o.rho + (((5.0 * r.rdot + 8.0 * ro) - rm1) * dt) / 12.0;
                if clamp && q.rho < rho0 {
                    q.rho = rho0;
                }
                q.pvol = q.pm / q.rho;
                (q.p, q.cs) = eos.eval(q.rho, q.te);
                q.te = o.te + dt2 * r.tedot;
            };
            for i in nb..np {
                corr(i, false);
            }
            if idbc {
                for i in 0..nb {
                    corr(i, true);
                }
            }
        }
        self.moving_objects_1();
        Ok(())
    }
}
