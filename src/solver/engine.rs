//! The force-evaluation seam between the time steppers and the pair evaluation.
//!
//! Every time stepper ([`super::step`]: predictor–corrector and symplectic, [`super::verlet`],
//! [`super::beeman`], [`super::conservative`]) works on the particle state of [`Sim`]
//! (`sim.st`, array of structs, 0-based, boundary particles first) and asks a [`Forces`]
//! engine for everything that needs neighbours: the neighbour structure after the particles
//! moved, the rates of change (SPHysics' `ac` followed by `correct`), and the density filter.
//! The steppers, the outputs (`poute`, DT, ENERGY), the checkpoint and the CLI know nothing
//! else of the engine, so a second engine only replaces the particle layout and the pair
//! evaluation behind this trait.
//!
//! [`Parity`] is the engine that reproduces the Fortran byte for byte at any thread count: the
//! cell grid of `sim.grid`, the pair sweep in the Fortran's order ([`super::ac`]), scattering
//! into both particles of each pair.

use super::ac::{ac_main, ac_sweep, AcCtx, FluidPairs, GridPairs};
use super::boundary::BoundaryTreatment;
use super::correct::{correct, correct_sps};
use super::filter::{Filter, FilterCtx};
use super::kernels::Kernel;
use super::particles::Particle;
use super::real::Real;
use super::simulate::Sim;
use super::viscosity::Viscosity;
use legacy_format::fortran::{list_record, Item};
use std::marker::PhantomData;

/// A force evaluation: what the time steppers need of the neighbours.
///
/// The contract, for an engine that is to give the same physics as the Fortran:
/// - [`Forces::neighbour_lists`] is called after every position update and before the next
///   [`Forces::evaluate`]; it must run [`Sim::check_limits_step`] first (which flags the
///   particles that left the container and counts them), then rebuild its own neighbour
///   structure from `sim.st.p`.
/// - [`Forces::evaluate`] (the `ac` + `correct` of the plain and Dalrymple formulations) fills,
///   for the particles from `sim.cfg.nstart` on, `sim.st.rates` (`udot`, `wdot`, `rdot`,
///   `tedot`, `xcor`, `zcor`; `xdot`, `zdot` for the fluid) and `sim.st.acc` (the raw
///   accelerations read by the time-step control, the vorticity sums when
///   `sim.ipoute && i_vort == 1`, the SPS stresses in `sim.st.tau`), raises `sim.visc_dt` to
///   the largest viscous rate, and adds to `sim.pairs` and `sim.kernel_calls`.
/// - [`Forces::evaluate_conservative`] does the same for the conservative Riemann formulation
///   (`ac_Conservative` + `correct_Conservative`): `sim.st.acc` (`ax`, `az`, `ar`, `ate`) and
///   `sim.st.corr` (`avol`), times the volume, `sim.st.cgrad`, `xcor`/`zcor`/`xdot`/`zdot` of the rates; an
///   engine without it returns an error.
/// - [`Forces::density_filter`] applies `sim.filter` (Shepard or MLS) to the densities and
///   pressures of the fluid.
///
/// The floating bodies' friction sums live in `sim.rigid`, the wall normals in `sim.normals`,
/// the pair constants in `sim.pc`; an engine reads them there.
pub trait Forces<K: Real> {
    /// Flags the lost particles and rebuilds the neighbour structure (the parity engine's
    /// cell grid).
    #[inline]
    fn neighbour_lists(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.check_limits_step()?;
        sim.divide_grid()
    }
    /// `ac` + `correct` (plain, Dalrymple and non-conservative Riemann formulations).
    fn evaluate(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()>;
    /// `ac` + `correct` of the conservative Riemann formulation.
    fn evaluate_conservative(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()>;
    /// The density filter (`sim.filter`), after a step.
    fn density_filter(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()>;
}

/// The parity engine: the Fortran's cell grid and pair order, monomorphised for one kernel,
/// one viscosity and one boundary treatment.
pub struct Parity<Kern, Visc, Bc>(PhantomData<(Kern, Visc, Bc)>);

impl<Kern, Visc, Bc> Default for Parity<Kern, Visc, Bc> {
    fn default() -> Self {
        Parity(PhantomData)
    }
}

impl<K: Real, Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment> Forces<K>
    for Parity<Kern, Visc, Bc>
{
    #[inline]
    fn evaluate(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.ac_correct::<Kern, Visc, Bc>();
        Ok(())
    }
    #[inline]
    fn evaluate_conservative(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.ac_correct_cons::<Kern, Visc, Bc>()
    }
    #[inline]
    fn density_filter(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.density_filter::<Kern>()
    }
}

/// The fast engine (`--engine fast`, [`super::fast`]): its own cell-sorted layout, for the
/// gathered pair sums of `ac` and for the fluid pairs of the (parity engine's) density filter.
/// It evaluates the plain formulation with Dalrymple boundaries only ([`super::fast::check`] refuses the
/// rest before any file is written).
pub struct Fast<Kern, Visc>(PhantomData<(Kern, Visc)>);

impl<Kern, Visc> Default for Fast<Kern, Visc> {
    fn default() -> Self {
        Fast(PhantomData)
    }
}

impl<K: Real, Kern: Kernel, Visc: Viscosity> Forces<K> for Fast<Kern, Visc> {
    #[inline]
    fn evaluate(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.ac_correct_fast::<Kern, Visc>()
    }
    /// Flags the lost particles only: the fast engine sorts its own layout at every `ac` and
    /// before the density filter, and never uses the parity engine's cell lists.
    #[inline]
    fn neighbour_lists(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.check_limits_step()
    }
    fn evaluate_conservative(&mut self, _sim: &mut Sim<K>) -> anyhow::Result<()> {
        anyhow::bail!("the conservative Riemann formulation is not in the fast engine")
    }
    #[inline]
    fn density_filter(&mut self, sim: &mut Sim<K>) -> anyhow::Result<()> {
        sim.density_filter_fast::<Kern>()
    }
}

/// The engines' work, on the run's own grid.
impl<K: Real> Sim<K> {
    /// `ac` + `correct`; returns nothing, updates `visc_dt`.
    fn ac_correct<Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment>(&mut self) {
        let vort = self.ipoute && self.cfg.ind.i_vort == 1;
        let (visc_dt, pairs) = ac_main::<K, Kern, Visc, Bc>(
            &self.grid,
            &self.balance,
            &mut self.st.p,
            &mut self.st.acc,
            &mut self.st.corr,
            &mut self.st.rates,
            &self.st.tau,
            &self.pc,
            &self.normals,
            &self.per,
            self.cfg.nbfm,
            self.cfg.nstart,
            self.cfg.ind.eps,
            self.visc_dt,
            vort,
            super::floating::fb_sweep(&mut self.rigid, self.cfg.vnorm_mass),
        );
        self.after_ac::<Visc>(visc_dt, pairs);
    }

    /// `ac` of the fast engine (its own layout, gathered sums), then `correct`.
    fn ac_correct_fast<Kern: Kernel, Visc: Viscosity>(&mut self) -> anyhow::Result<()> {
        let vort = self.ipoute && self.cfg.ind.i_vort == 1;
        let Some(f) = self.fast.as_mut() else {
            anyhow::bail!("the fast engine's layout was not set up");
        };
        let (visc_dt, pairs) = f.ac::<K, Kern, Visc>(
            &mut self.st.p,
            &mut self.st.acc,
            &mut self.st.rates,
            &self.pc,
            self.cfg.nstart,
            self.cfg.ind.eps,
            self.visc_dt,
            vort,
            (self.grx, self.grz),
        );
        // `correct` ran in the fast engine's pass that put the sums back
        self.ac_counted(visc_dt, pairs);
        Ok(())
    }

    /// The new `visc_dt` and the statistics of an `ac`.
    fn ac_counted(&mut self, visc_dt: f32, pairs: u64) {
        self.visc_dt = visc_dt;
        self.pairs += pairs;
        self.kernel_calls += 1;
    }

    /// What follows every `ac` of the plain formulations: the new `visc_dt`, the statistics
    /// and `correct` (or `correct_SPS`): gravity, and the XSPH velocities.
    fn after_ac<Visc: Viscosity>(&mut self, visc_dt: f32, pairs: u64) {
        self.ac_counted(visc_dt, pairs);
        let nb = self.cfg.nb;
        if Visc::SPS {
            correct_sps(
                &self.st.p,
                &mut self.st.rates,
                &self.st.corr,
                &mut self.st.tau,
                nb,
                self.grx,
                self.grz,
                &self.cfg.sps,
            );
        } else {
            correct(&self.st.p, &mut self.st.rates, nb, self.grx, self.grz);
        }
    }

    /// `ac` (conservative) and `correct` (conservative). With a kernel correction, `ac_KGC_2D`
    /// builds the correction matrices before the conservative `ac_main` and `ac_KC_2D`
    /// divides the XSPH term by the Shepard sum after it, as in the plain formulation.
    fn ac_correct_cons<Kern: Kernel, Visc: Viscosity, Bc: BoundaryTreatment>(
        &mut self,
    ) -> anyhow::Result<()> {
        use super::kernel_correction::{kc_xsph, kgc_matrices, KernelCorrection};
        let vort = self.ipoute && self.cfg.ind.i_vort == 1;
        let nb = self.cfg.nb;
        let nbfm = self.cfg.nbfm;
        let ns = self.cfg.nstart;
        if self.pc.kcorr == KernelCorrection::Kgc {
            let (g, p, per, kc) = (&self.grid, &self.st.p, &self.per, &self.pc.kc);
            kgc_matrices::<K, Kern>(g, p, per, kc, &mut self.st.corr, ns, nb);
        }
        let st = &mut self.st;
        for (a, k) in st.acc[nbfm..nb].iter_mut().zip(&mut st.corr[nbfm..nb]) {
            a.clear_rates();
            k.avol = 0.0;
        }
        for i in ns..st.p.len() {
            let (a, k) = (&mut st.acc[i], &mut st.corr[i]);
            a.clear_sums();
            k.avol = 0.0;
            k.grad = [0.0; 8];
            k.sum_wab = 0.0;
            st.cgrad_o[i] = st.cgrad[i];
            st.cgrad[i] = [0.0; 8];
            if vort {
                a.curl_a = 0.0;
                a.curl_b = 0.0;
            }
        }
        let fb = super::floating::fb_sweep(&mut self.rigid, self.cfg.vnorm_mass);
        let mut ctx = AcCtx {
            acc: &mut st.acc,
            corr: &mut st.corr,
            tau: &st.tau,
            c: &self.pc,
            normals: &self.normals,
            visc_dt: self.visc_dt,
            vort,
            pairs: 0,
            cons: &st.cons,
            cgrad: &mut st.cgrad,
            cgrad_o: &st.cgrad_o,
            riemann_fail: None,
            fb,
            at: 0,
            primary: true,
            fail_at: 0,
        };
        ac_sweep::<K, Kern, Visc, Bc>(&self.grid, &self.balance, &st.p, &self.per, &mut ctx);
        self.visc_dt = ctx.visc_dt;
        self.pairs += ctx.pairs;
        if let Some((i, j)) = ctx.riemann_fail {
            return Err(self.failure(&format!(
                "Problem in Riemann Solver: no wave configuration fits the pair ({}, {})",
                i + 1,
                j + 1
            )));
        }
        let eps = self.cfg.ind.eps;
        let st = &mut self.st;
        for i in ns..st.p.len() {
            st.rates[i].xcor = eps * st.acc[i].ux;
            st.rates[i].zcor = eps * st.acc[i].wx;
        }
        if self.pc.kcorr == KernelCorrection::Kc {
            kc_xsph(
                &st.p,
                &st.acc,
                &mut st.corr,
                &mut st.rates,
                nb,
                self.pc.kc.adh,
                eps,
            );
        }
        // correct (conservative)
        let (grx, grz) = (self.grx, self.grz);
        for i in nb..st.p.len() {
            let (q, a, c) = (&st.p[i], &mut st.acc[i], &st.cons[i]);
            let fl = q.iflag as f32;
            st.corr[i].avol *= q.pvol;
            a.ar *= q.pvol;
            a.ax = q.pvol * a.ax + (c.vol_rho * grx) * fl;
            a.az = q.pvol * a.az + (c.vol_rho * grz) * fl;
            a.ate *= q.pvol;
        }
        for i in nb..st.p.len() {
            let r = &mut st.rates[i];
            r.xdot = st.p[i].u + r.xcor;
            r.zdot = st.p[i].w + r.zcor;
        }
        self.kernel_calls += 1;
        Ok(())
    }

    /// The density filter after a step.
    fn density_filter<Kern: Kernel>(&mut self) -> anyhow::Result<()> {
        let f = FilterCtx {
            pairs: &GridPairs {
                g: &self.grid,
                per: &self.per,
            },
            kc: &self.cfg.kc,
            eos: &self.cfg.eos,
            nb: self.cfg.nb,
        };
        let r = run_filter::<K, Kern, _>(self.filter, f, &mut self.st.p, &mut self.fwork);
        self.filter_outcome(r)
    }

    /// The density filter of the fast engine: on its own layout, sorted again at the
    /// positions it filters.
    fn density_filter_fast<Kern: Kernel>(&mut self) -> anyhow::Result<()> {
        if self.filter == Filter::None {
            return Ok(());
        }
        let Some(fe) = self.fast.as_mut() else {
            anyhow::bail!("the fast engine's layout was not set up");
        };
        fe.sort(&self.st.p, self.cfg.nb, self.pc.kc.reach2.sqrt());
        let f = FilterCtx {
            pairs: &**fe,
            kc: &self.cfg.kc,
            eos: &self.cfg.eos,
            nb: self.cfg.nb,
        };
        let r = run_filter::<K, Kern, _>(self.filter, f, &mut self.st.p, &mut self.fwork);
        self.filter_outcome(r)
    }

    /// The MLS filter's failure (a particle with `A_MLS_11 = 0`) as the run's error.
    fn filter_outcome(&mut self, r: Result<(), usize>) -> anyhow::Result<()> {
        let Err(i) = r else { return Ok(()) };
        self.out
            .log
            .sph(&list_record(&[Item::S("A_MLS_11.eq.0.0")]));
        Err(self.failure(&format!(
            "MLS filter: particle {} has A_MLS_11 = 0 (no neighbours and zero mass)",
            i + 1
        )))
    }
}

/// `sim.filter` on the particles, through the engine's fluid pairs.
fn run_filter<K: Real, Kern: Kernel, S: FluidPairs<K>>(
    filter: Filter,
    f: FilterCtx<S>,
    p: &mut [Particle<K>],
    w: &mut super::filter::FilterWork,
) -> Result<(), usize> {
    match filter {
        Filter::None => Ok(()),
        Filter::Shepard => {
            super::filter::shepard::<K, Kern, S>(f, p, w);
            Ok(())
        }
        Filter::Mls => super::filter::mls::<K, Kern, S>(f, p, w),
    }
}
