//! The main program (`SPHYSICS_2D.f`): start-up, the time loop and its output schedule
//!, generic over the position kind and the per-pair options.

use super::ac::{PairConsts, Periodic};
use super::cells::{Container, Grid};
use super::energy::energy;
use super::engine::Forces;
use super::filter::{Filter, FilterWork};
use super::getdata::{getdata, Config};
use super::kernel_correction::KernelCorrection;
use super::particles::State;
use super::poute::{poute, vort_text, Log, Outputs, PouteInfo};
use super::real::Real;
use super::step::Integrator;
use super::{RunOptions, RunStats};
use anyhow::anyhow;
use legacy_format::deck::{Algorithm, DensityFilter, RiemannSolver};
use legacy_format::fortran::{char_n, i_w_zero, list_record, Item};
use legacy_format::sidefiles::{FloatingBodiesFile, RestartRecord};
use std::path::Path;

/// The whole state of a run.
pub struct Sim<K> {
    pub cfg: Config,
    pub st: State<K>,
    pub grid: Grid,
    /// where the parallel pair sweep cuts its bands: its measured cost per cell column
    pub balance: super::ac::SweepBalance,
    pub container: Container,
    pub per: Periodic,
    pub pc: PairConsts,
    pub out: Outputs,
    /// floating bodies (their records are Floating_Bodies.RESTART)
    pub rigid: super::moving::RigidBodies<K>,
    pub integrator: Integrator,
    pub normals: super::boundary::Normals,
    pub movers: super::getdata::Movers,
    pub filter: Filter,
    pub fwork: FilterWork,
    // common /cctime/, /restartruns/, /time_step/, /DBC/ and the main program's locals
    pub time: f32,
    pub dt: f32,
    /// `dt2 = 0.5*dt` at the start of the step
    pub dt2: f32,
    pub itime: i32,
    pub ngrab: i32,
    pub grab_p: f32,
    pub grab_e: f32,
    pub tdetail: f32,
    pub ngrabdet: i32,
    pub visc_dt: f32,
    pub dt_1: f32,
    pub dt_2: f32,
    pub dt_new: f32,
    pub nstep_dbc: i32,
    /// Verlet's step counter (`nstep_verlet`)
    pub nstep_verlet: i32,
    /// Beeman's rates of the previous steps and step sizes (empty for the other schemes)
    pub beeman: super::beeman::BeemanHistory,
    pub ipoute: bool,
    pub grx: f32,
    pub grz: f32,
    pub g: f32,
    /// MovingBodyHistory.out (unit 54): only the DETPART vorticity spill writes here
    pub mbh_text: String,
    pub lost_total: usize,
    pub kernel_calls: u64,
    /// start of this process's run (for the closing CPU-time lines)
    pub started: std::time::Instant,
    /// neighbour interactions evaluated by `ac` so far
    pub pairs: u64,
    /// `--engine fast`: the fast engine's layout, which then evaluates every `ac`
    pub fast: Option<Box<super::fast::FastEngine>>,
}

impl<K: Real> Sim<K> {
    /// An error naming time, step and cause; sph.out is written first.
    pub(crate) fn failure(&self, cause: &str) -> anyhow::Error {
        let _ = self.out.flush_sph();
        anyhow!(
            "run stopped at time {:e} (itime {}): {}",
            self.time,
            self.itime,
            cause
        )
    }

    /// Start-up: banner, getdata, the first lists. Writes nothing yet.
    pub fn start(dir: &Path, opts: &RunOptions) -> anyhow::Result<Self> {
        let mut log = Log {
            sph: String::new(),
            echo: !opts.quiet,
        };
        let banner = legacy_format::runfiles::banner_lines();
        for l in &banner {
            log.sph(l);
        }
        log.out("");
        for l in &banner[1..banner.len() - 1] {
            log.out(l);
        }
        log.out("  ");
        let ld = getdata::<K>(dir, &mut log, !opts.indat_warned)?;
        let cfg = ld.cfg;
        let o = cfg.options;
        let conservative = matches!(o.riemann, RiemannSolver::Conservative { .. });
        let integrator = match o.algorithm {
            Algorithm::PredictorCorrector if conservative => {
                Integrator::PredictorCorrectorConservative
            }
            Algorithm::PredictorCorrector => Integrator::PredictorCorrector,
            Algorithm::Verlet { .. } => Integrator::Verlet,
            Algorithm::Symplectic if conservative => Integrator::SymplecticConservative,
            Algorithm::Symplectic => Integrator::Symplectic,
            Algorithm::Beeman => Integrator::Beeman,
        };
        let filter = match o.filter {
            DensityFilter::None => Filter::None,
            DensityFilter::Shepard => Filter::Shepard,
            DensityFilter::Mls => Filter::Mls,
        };
        let per = Periodic {
            on: cfg.periodic_x,
            seam: (2.0 * cfg.kc.support) * cfg.ind.h,
            xmin_d: ld.container.xmin_d,
            xmax_d: ld.container.xmax_d,
        };
        let pc = pair_consts(&cfg);
        let iopt_fb = ld.bodies.first_answer == 1;
        let mut rigid = super::moving::RigidBodies {
            file: FloatingBodiesFile {
                first_answer: ld.bodies.first_answer,
                nbfm: if iopt_fb { ld.bodies.nbfm } else { 0 },
                bodies: if iopt_fb {
                    ld.bodies.bodies.clone()
                } else {
                    Vec::new()
                },
            },
            nbfm: cfg.nbfm,
            ..Default::default()
        };
        rigid.init_offsets(&ld.particles, cfg.nb, cfg.cs0);
        let s = ld.start;
        let mut sim = Sim {
            st: State::new(ld.particles),
            grid: ld.grid,
            balance: Default::default(),
            container: ld.container,
            per,
            pc,
            out: Outputs {
                dir: dir.to_path_buf(),
                log,
                dt_text: String::new(),
                energy_text: String::new(),
            },
            rigid,
            integrator,
            normals: ld.normals,
            movers: ld.movers,
            filter,
            fwork: FilterWork::default(),
            time: s.time,
            dt: s.dt,
            dt2: 0.5 * s.dt,
            itime: s.itime,
            ngrab: s.ngrab,
            grab_p: 0.0,
            grab_e: 0.0,
            tdetail: 0.0,
            ngrabdet: 0,
            visc_dt: 0.0,
            dt_1: 0.0,
            dt_2: 0.0,
            dt_new: 0.0,
            nstep_dbc: if cfg.ind.ibc == 2 { 0 } else { -1 },
            nstep_verlet: 0,
            beeman: if integrator == Integrator::Beeman {
                super::beeman::BeemanHistory::new(cfg.np, s.dt)
            } else {
                Default::default()
            },
            ipoute: false,
            grx: 0.0,
            grz: 0.0,
            g: 9.81,
            mbh_text: String::new(),
            lost_total: 0,
            kernel_calls: 0,
            started: std::time::Instant::now(),
            pairs: 0,
            fast: None,
            cfg,
        };
        if sim.cfg.ind.i_riemann_solver == 1 {
            let n = sim.cfg.np;
            sim.st.cons = super::conservative::init_cons(&sim.st.p);
            sim.st.cgrad = vec![[0.0; 8]; n];
            sim.st.cgrad_o = vec![[0.0; 8]; n];
        }
        if sim.integrator == Integrator::Verlet {
            sim.verlet_init();
        }
        sim.grid.ini_divide(0);
        let nbf = sim.cfg.nbf;
        sim.grid
            .divide(&sim.st.p, 0..nbf, 0, sim.itime)
            .map_err(|e| anyhow!("{}", e.0))?;
        sim.grid.keep_list();
        Ok(sim)
    }

    fn energy_record(&self) -> [f32; 7] {
        energy(&self.st.p, self.cfg.nstart, self.cfg.nb, self.g, self.time)
    }

    /// The files a new run (or a Fortran restart) writes before the loop.
    pub fn write_initial_files(&mut self) -> anyhow::Result<()> {
        self.out.flush_sph()?;
        self.out.write("MovingBodyHistory.out", b"")?;
        let e = self.energy_record();
        self.out.add_energy(&e)?;
        let restart = self.cfg.ind.i_restart_run == 1 || self.cfg.ind.i_restart_run == 3;
        if restart {
            let p = self.out.path("DT");
            self.out.dt_text = std::fs::read_to_string(&p).unwrap_or_default();
        } else {
            self.out.dt_text = legacy_format::runfiles::dt_header();
        }
        self.out.write("DT", self.out.dt_text.as_bytes())?;
        Ok(())
    }

    fn vort_values(&self) -> Vec<f32> {
        let nb = self.cfg.nb;
        (0..self.cfg.np)
            .map(|i| {
                if i < nb {
                    0.0
                } else {
                    self.st.acc[i].curl_a - self.st.acc[i].curl_b
                }
            })
            .collect()
    }

    fn do_poute(&mut self, name: &str) -> anyhow::Result<()> {
        let info = PouteInfo {
            time: self.time,
            dt: self.dt,
            itime: self.itime,
            dt_1: self.dt_1,
            dt_2: self.dt_2,
            dt_new: self.dt_new,
            bodies_text: self.rigid.file.to_text(),
        };
        let col7: Option<Vec<f32>> = if self.st.cons.is_empty() {
            None
        } else {
            Some(self.st.cons.iter().map(|c| c.vol_rho).collect())
        };
        poute(&mut self.out, name, &self.st.p, col7.as_deref(), info)
    }

    /// A NaN/Inf in a particle, or a time step that no longer advances time.
    fn check_stability(&self, t_before: f32) -> anyhow::Result<()> {
        // the first such particle, on all threads
        let bad = super::par::position_first(&self.st.p, |q| {
            !(q.x.is_finite() & q.z.is_finite() & q.rho.is_finite())
                | !(q.u.is_finite() & q.w.is_finite())
        });
        if let Some(i) = bad {
            let q = &self.st.p[i];
            return Err(self.failure(&format!(
                "particle {} became non-finite (x {:?}, z {:?}, u {}, w {}, rho {}): the run went unstable",
                i + 1,
                q.x,
                q.z,
                q.u,
                q.w,
                q.rho
            )));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) || self.time <= t_before {
            return Err(self.failure(&format!(
                "the time step dt = {:e} no longer advances time ({:e} -> {:e})",
                self.dt, t_before, self.time
            )));
        }
        Ok(())
    }

    /// The time loop and the final EPART.
    pub fn run_loop<F: Forces<K>>(
        &mut self,
        f: &mut F,
        opts: &RunOptions,
    ) -> anyhow::Result<RunStats> {
        let ind = self.cfg.ind.clone();
        self.grx = 0.0;
        self.grz = -self.g;
        let mut steps: u64 = 0;
        let t_loop = std::time::Instant::now();
        // stderr only: the progress line never touches an output file or stdout's log
        let mut progress = if opts.quiet {
            crate::progress::Progress::silent()
        } else {
            crate::progress::Progress::new(self.time as f64, ind.times.tmax as f64)
        };
        while self.time < ind.times.tmax {
            if let Some(m) = opts.max_steps {
                if steps >= m {
                    break;
                }
            }
            self.visc_dt = 0.0;
            self.ipoute = (self.time - ind.times.trec_ini) - ind.times.out * self.ngrab as f32
                >= ind.times.out;
            let t_before = self.time;
            match self.integrator {
                Integrator::PredictorCorrector => self.step_pc(f)?,
                Integrator::Verlet => self.step_verlet(f)?,
                Integrator::Beeman => self.step_beeman(f)?,
                Integrator::Symplectic => self.step_symplectic(f)?,
                Integrator::SymplecticConservative => self.step_symplectic_cons(f)?,
                Integrator::PredictorCorrectorConservative => self.step_pc_cons(f)?,
            }
            self.itime += 1;
            self.time += self.dt;
            steps += 1;
            progress.update(self.itime as u64, self.time as f64);
            self.check_stability(t_before)?;
            if self.ipoute {
                self.ngrab += 1;
                let supp = i_w_zero(self.ngrab as i64, 4);
                let name = format!("PART_{supp}");
                self.out
                    .log
                    .both(&list_record(&[Item::S(&char_n(&name, 40))]));
                self.do_poute(&name)?;
                if ind.i_vort == 1 {
                    let t = vort_text(&self.vort_values());
                    self.out.write(&format!("VORT_{supp}"), t.as_bytes())?;
                }
                let r = RestartRecord {
                    itime: self.itime,
                    time: self.time,
                    ngrab: self.ngrab,
                    dt: self.dt,
                };
                self.out.write("RESTART", r.to_text().as_bytes())?;
                self.out.flush_sph()?;
                if let Some(hook) = &opts.on_output {
                    (hook.0)(&name, self.time)?;
                }
                self.grab_p = 0.0;
            } else {
                self.grab_p += self.dt;
            }
            if self.filter != Filter::None && self.itime % ind.ndt_filter_perform == 0 {
                f.density_filter(self)?;
            }
            if self.grab_e > ind.times.out || self.time == ind.times.trec_ini {
                let e = self.energy_record();
                self.out.add_energy(&e)?;
                self.grab_e = 0.0;
            } else {
                self.grab_e += self.dt;
            }
            self.tdetail += self.dt;
            if self.time >= ind.times.t_sta_det
                && self.time <= ind.times.t_end_det
                && self.tdetail >= ind.times.dtrec_det
            {
                self.tdetail = 0.0;
                self.ngrabdet += 1;
                let name = format!("DETPART_{}", i_w_zero(self.ngrabdet as i64, 4));
                self.out
                    .log
                    .out(&list_record(&[Item::S(&char_n(&name, 40))]));
                self.do_poute(&name)?;
                if ind.i_vort == 1 {
                    // unit 53+1 is MovingBodyHistory.out (the Fortran's quirk)
                    self.mbh_text.push_str(&vort_text(&self.vort_values()));
                    self.out
                        .write("MovingBodyHistory.out", self.mbh_text.as_bytes())?;
                }
            }
            if self.ipoute && opts.checkpoint {
                self.write_checkpoint()?;
                if opts.stop_after_part == Some(self.ngrab) {
                    return Ok(self.stats(steps, t_loop));
                }
            }
        }
        progress.finish(self.itime as u64, self.time as f64);
        let stats = self.stats(steps, t_loop);
        if opts.max_steps.is_none() || self.time >= ind.times.tmax {
            self.do_poute("EPART")?;
            if ind.i_vort == 1 {
                // unit 33+1 is not open: gfortran writes fort.34
                let t = vort_text(&self.vort_values());
                self.out.write("fort.34", t.as_bytes())?;
            }
            if let Some(hook) = &opts.on_output {
                (hook.0)("EPART", self.time)?;
            }
            self.out.log.both(&list_record(&[Item::S("End ")]));
            // CPU_TIME cannot be reproduced: the wall-clock seconds of this run stand in
            let t_begin = 0.0f32;
            let t_end = self.started.elapsed().as_secs_f32();
            for (what, v) in [
                ("time_begin", t_begin),
                ("time_end", t_end),
                ("Time of operation was", t_end - t_begin),
            ] {
                self.out.log.both(&list_record(&[
                    Item::S(what),
                    Item::R4(v),
                    Item::S("seconds"),
                ]));
            }
            self.out.flush_sph()?;
        }
        Ok(stats)
    }

    fn stats(&self, steps: u64, t_loop: std::time::Instant) -> RunStats {
        RunStats {
            steps,
            np: self.cfg.np,
            kernel_calls: self.kernel_calls,
            pairs: self.pairs,
            time: self.time as f64,
            loop_secs: t_loop.elapsed().as_secs_f64(),
            bytes: self.bytes(),
        }
    }

    /// Bytes held by the per-particle arrays, the cell lists and the fast engine's layout.
    fn bytes(&self) -> usize {
        let st = &self.st;
        let cap = |n: usize, one: usize| n * one;
        let lists: usize = self
            .grid
            .lists
            .iter()
            .flat_map(|l| l.iter())
            .map(|c| c.capacity() * 4 + 24)
            .sum();
        cap(
            st.p.capacity(),
            std::mem::size_of::<super::particles::Particle<K>>(),
        ) + cap(
            st.old.capacity(),
            std::mem::size_of::<super::particles::Old<K>>(),
        ) + cap(
            st.rates.capacity(),
            std::mem::size_of::<super::particles::Rates>(),
        ) + cap(
            st.acc.capacity(),
            std::mem::size_of::<super::particles::Acc>(),
        ) + cap(
            st.corr.capacity(),
            std::mem::size_of::<super::particles::Corr>(),
        ) + cap(st.tau.capacity(), 12)
            + cap(
                st.cons.capacity(),
                std::mem::size_of::<super::particles::Cons>(),
            )
            + cap(st.cgrad.capacity() + st.cgrad_o.capacity(), 32)
            + lists
            + self.fast.as_ref().map_or(0, |f| f.bytes())
    }
}

/// The constants of the pair interaction, from the validated configuration.
fn pair_consts(cfg: &Config) -> PairConsts {
    let o = cfg.options;
    let kcorr = match o.kernel_correction {
        legacy_format::deck::KernelCorrection::None => KernelCorrection::None,
        legacy_format::deck::KernelCorrection::Kernel => KernelCorrection::Kc,
        legacy_format::deck::KernelCorrection::Gradient => KernelCorrection::Kgc,
    };
    PairConsts {
        kc: cfg.kc,
        h: cfg.ind.h,
        eta2: cfg.eta2,
        viscos_val: cfg.ind.viscos_val,
        visc_wall: cfg.ind.visc_wall,
        nb: cfg.nb,
        nbfm: cfg.nbfm,
        one_over_2h: 1.0 / (2.0 * cfg.ind.h),
        one_over_h: 1.0 / cfg.ind.h,
        obc2: cfg.one_over_beta_coef2,
        obc: cfg.one_over_beta_coef,
        h_swl: cfg.ind.h_swl,
        grz: -9.81,
        cs0: cfg.cs0,
        pi: cfg.pi,
        kcorr,
        riemann: super::riemann::RiemannConsts {
            eos: cfg.eos,
            i_eos: cfg.ind.i_eos,
            gamma: cfg.ind.gamma,
            b: cfg.ind.b,
            rho0: cfg.ind.rho0,
            cs0: cfg.cs0,
            i_gamma: (cfg.ind.gamma as f64).round() as i32,
            tvd: cfg.ind.i_tvd == 1,
            beta_lim: cfg.ind.beta_lim,
        },
    }
}
