//! INDAT: the 47 one-value lines the generator writes and the solver reads.

use crate::error::Result;
use crate::fortran::{es13_7, list_record, Item};
use crate::listread::ListReader;

/// When the run ends and writes its files (deck prompts "tmax, out", "trec_ini" and "dtrec_det,
/// t_sta_det, t_end_det"; INDAT lines 31 to 36): the generator passes them through unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OutputTimes {
    /// end time
    pub tmax: f32,
    /// output interval of the PART files
    pub out: f32,
    /// first output time
    pub trec_ini: f32,
    /// interval, start and end of the detailed (DETPART) output
    pub dtrec_det: f32,
    pub t_sta_det: f32,
    pub t_end_det: f32,
}

impl OutputTimes {
    /// The values in INDAT's order.
    pub fn values(&self) -> [f32; 6] {
        [
            self.tmax,
            self.out,
            self.trec_ini,
            self.dtrec_det,
            self.t_sta_det,
            self.t_end_det,
        ]
    }
}

/// Every INDAT value, in file order. Types are those of the Fortran variables.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Indat {
    pub i_kernel: i32,
    pub i_algorithm: i32,
    pub i_density_filter: i32,
    pub i_viscos: i32,
    pub ibc: i32,
    pub i_periodic_obs: [i32; 3],
    pub lattice: i32,
    pub i_eos: i32,
    pub h_swl: f32,
    pub b: f32,
    pub gamma: f32,
    pub coef: f32,
    pub eps: f32,
    pub rho0: f32,
    pub viscos_val: f32,
    pub visc_wall: f32,
    pub vlx: f32,
    pub vly: f32,
    pub vlz: f32,
    /// Written from the generator's f64 `dx`; read back by the solver as f32.
    pub dx: f64,
    pub dy: f64,
    pub dz: f64,
    pub h: f32,
    pub np: i32,
    pub nb: i32,
    pub nbf: i32,
    pub ivar_dt: i32,
    pub dt: f32,
    pub times: OutputTimes,
    pub i_restart_run: i32,
    pub cfl_number: f32,
    pub te0: f32,
    pub i_kernel_correction: i32,
    pub i_riemann_solver: i32,
    pub i_tvd: i32,
    pub beta_lim: f32,
    pub i_vort: i32,
    pub ndt_verlet_perform: i32,
    pub ndt_filter_perform: i32,
    pub ndt_dbc_perform: i32,
}

impl Indat {
    /// The file text, byte for byte as SPHYSICSgen_2D writes it.
    pub fn to_text(&self) -> String {
        let mut s = String::with_capacity(47 * 18);
        let mut i = |v: i32| {
            s.push_str(&list_record(&[Item::I(v)]));
            s.push('\n');
        };
        i(self.i_kernel);
        i(self.i_algorithm);
        i(self.i_density_filter);
        i(self.i_viscos);
        i(self.ibc);
        for p in self.i_periodic_obs {
            i(p);
        }
        i(self.lattice);
        i(self.i_eos);
        let r = |s: &mut String, v: f32| {
            s.push_str(&list_record(&[Item::R4(v)]));
            s.push('\n');
        };
        let n = |s: &mut String, v: i32| {
            s.push_str(&list_record(&[Item::I(v)]));
            s.push('\n');
        };
        for v in [
            self.h_swl,
            self.b,
            self.gamma,
            self.coef,
            self.eps,
            self.rho0,
            self.viscos_val,
            self.visc_wall,
            self.vlx,
            self.vly,
            self.vlz,
        ] {
            r(&mut s, v);
        }
        for v in [self.dx, self.dy, self.dz] {
            s.push_str(&es13_7(v));
            s.push('\n');
        }
        r(&mut s, self.h);
        n(&mut s, self.np);
        n(&mut s, self.nb);
        n(&mut s, self.nbf);
        n(&mut s, self.ivar_dt);
        for v in std::iter::once(self.dt).chain(self.times.values()) {
            r(&mut s, v);
        }
        n(&mut s, self.i_restart_run);
        r(&mut s, self.cfl_number);
        r(&mut s, self.te0);
        n(&mut s, self.i_kernel_correction);
        n(&mut s, self.i_riemann_solver);
        n(&mut s, self.i_tvd);
        r(&mut s, self.beta_lim);
        n(&mut s, self.i_vort);
        n(&mut s, self.ndt_verlet_perform);
        n(&mut s, self.ndt_filter_perform);
        n(&mut s, self.ndt_dbc_perform);
        s
    }

    /// Reads INDAT as the solver does (47 list-directed READs). `dx`, `dy`, `dz` are kept as the
    /// f64 nearest the text; the solver reads them as f32 (`dx as f32` of the f64 is the same
    /// correctly rounded value only if taken from the text: use [`Indat::dx0_f32`]).
    pub fn parse(file: &str, text: &str) -> Result<Indat> {
        let mut r = ListReader::new(file, text);
        let mut d = Indat {
            i_kernel: r.int("i_kernel (line 1) expects an integer")?,
            i_algorithm: r.int("i_algorithm expects an integer")?,
            i_density_filter: r.int("i_densityFilter expects an integer")?,
            i_viscos: r.int("i_viscos expects an integer")?,
            ibc: r.int("IBC expects an integer")?,
            ..Default::default()
        };
        for k in 0..3 {
            d.i_periodic_obs[k] = r.int("i_periodicOBs expects an integer")?;
        }
        d.lattice = r.int("lattice expects an integer")?;
        d.i_eos = r.int("i_EoS expects an integer")?;
        d.h_swl = r.real("h_SWL expects a real")?;
        d.b = r.real("B expects a real")?;
        d.gamma = r.real("gamma expects a real")?;
        d.coef = r.real("coef expects a real")?;
        d.eps = r.real("eps expects a real")?;
        d.rho0 = r.real("rho0 expects a real")?;
        d.viscos_val = r.real("viscos_val expects a real")?;
        d.visc_wall = r.real("visc_wall expects a real")?;
        d.vlx = r.real("vlx expects a real")?;
        d.vly = r.real("vly expects a real")?;
        d.vlz = r.real("vlz expects a real")?;
        d.dx = r.real("dx expects a real")?;
        d.dy = r.real("dy expects a real")?;
        d.dz = r.real("dz expects a real")?;
        d.h = r.real("h expects a real")?;
        d.np = r.int("np expects an integer")?;
        d.nb = r.int("nb expects an integer")?;
        d.nbf = r.int("nbf expects an integer")?;
        d.ivar_dt = r.int("ivar_dt expects an integer")?;
        d.dt = r.real("dt expects a real")?;
        d.times = OutputTimes {
            tmax: r.real("tmax expects a real")?,
            out: r.real("out expects a real")?,
            trec_ini: r.real("trec_ini expects a real")?,
            dtrec_det: r.real("dtrec_det expects a real")?,
            t_sta_det: r.real("t_sta_det expects a real")?,
            t_end_det: r.real("t_end_det expects a real")?,
        };
        d.i_restart_run = r.int("i_restartRun expects an integer")?;
        d.cfl_number = r.real("CFL_number expects a real")?;
        d.te0 = r.real("TE0 expects a real")?;
        d.i_kernel_correction = r.int("i_kernelcorrection expects an integer")?;
        d.i_riemann_solver = r.int("iRiemannSolver expects an integer")?;
        d.i_tvd = r.int("iTVD expects an integer")?;
        d.beta_lim = r.real("beta_lim expects a real")?;
        d.i_vort = r.int("i_vort expects an integer")?;
        d.ndt_verlet_perform = r.int("ndt_VerletPerform expects an integer")?;
        d.ndt_filter_perform = r.int("ndt_FilterPerform expects an integer")?;
        d.ndt_dbc_perform = r.int("ndt_DBCPerform expects an integer")?;
        Ok(d)
    }

    /// dx0 as the solver holds it: REAL(4) nearest the INDAT text.
    pub fn dx0_f32(&self) -> f32 {
        reparse_f32(self.dx)
    }
    /// dy0 as the solver holds it.
    pub fn dy0_f32(&self) -> f32 {
        reparse_f32(self.dy)
    }
    /// dz0 as the solver holds it.
    pub fn dz0_f32(&self) -> f32 {
        reparse_f32(self.dz)
    }
}

/// The f32 the solver gets when it reads the ES13.7 text of `x`.
fn reparse_f32(x: f64) -> f32 {
    es13_7(x).trim().parse::<f32>().unwrap_or(x as f32)
}
