//! Derived constants of the program body and the INDAT record.

use super::state::State;
use legacy_format::deck::{
    Algorithm, BoundaryKind, Case, DensityFilter, EquationOfState, Geometry, RiemannSolver,
    Viscosity,
};
use legacy_format::indat::Indat;

/// The constants SPHYSICSgen_2D computes from the deck, with their Fortran types.
#[derive(Debug, Clone)]
pub struct Derived {
    pub g: f32,
    pub pi: f32,
    pub i_restart_run: i32,
    pub i_kernel: i32,
    pub i_algorithm: i32,
    pub ndt_verlet_perform: i32,
    pub i_density_filter: i32,
    pub i_viscos: i32,
    pub viscos_val: f32,
    pub i_eos: i32,
    pub coef: f32,
    pub rho0: f32,
    pub gamma: f32,
    pub expont: f32,
    pub te0: f32,
    /// Tait/Morris: `(((coef²·rho0)·g)·h_SWL)/7`; ideal gas: never assigned, 0
    pub b: f32,
    pub ibc: i32,
    pub visc_wall: f32,
    pub ndt_dbc_perform: i32,
    pub eps: f32,
    /// smoothing length `coefficient·sqrt(dx²+dz²)` (f64 sqrt, stored f32)
    pub h: f32,
    pub i_riemann_solver: i32,
    pub i_tvd: i32,
    pub beta_lim: f32,
}

impl Derived {
    pub fn new(case: &Case) -> anyhow::Result<Self> {
        let g = 9.81f32;
        let pi = std::f32::consts::PI;
        let (i_algorithm, ndt_verlet_perform) = match case.algorithm {
            Algorithm::PredictorCorrector => (1, 0),
            Algorithm::Verlet { ndt_verlet_perform } => (2, ndt_verlet_perform),
            Algorithm::Symplectic => (3, 0),
            Algorithm::Beeman => (4, 0),
        };
        let (i_viscos, viscos_val) = match case.viscosity {
            Viscosity::Artificial { alpha } => (1, alpha),
            Viscosity::Laminar { nu } => (2, nu),
            Viscosity::LaminarSps { nu } => (3, nu),
        };
        let (i_eos, coef, rho0, gamma, te0, b) = match case.eos {
            EquationOfState::Tait { coef } | EquationOfState::Morris { coef } => {
                let coef2 = coef * coef;
                let rho0 = 1000.0f32;
                let b = (((coef2 * rho0) * g) * case.h_swl) / 7.0;
                let i = if matches!(case.eos, EquationOfState::Tait { .. }) {
                    1
                } else {
                    3
                };
                (i, coef, rho0, 7.0f32, 0.0f32, b)
            }
            EquationOfState::IdealGas { te0 } => (2, 0.0, 1.0, 1.4f32, te0, 0.0),
        };
        let (ibc, visc_wall, ndt_dbc_perform) = match case.boundary {
            BoundaryKind::Repulsive { visc_wall } => (1, visc_wall, 0),
            BoundaryKind::Dynamic { ndt_dbc_perform } => (
                2,
                0.0,
                if ndt_dbc_perform == 0 {
                    1
                } else {
                    ndt_dbc_perform
                },
            ),
        };
        let (i_riemann_solver, i_tvd, beta_lim) = match case.riemann {
            RiemannSolver::None => (0, 0, 0.0),
            RiemannSolver::Conservative { i_tvd, beta_lim } => (1, i_tvd, beta_lim),
            RiemannSolver::NonConservative { i_tvd, beta_lim } => (2, i_tvd, beta_lim),
        };
        let i_density_filter = if i_riemann_solver > 0 {
            0
        } else {
            match case.density_filter {
                DensityFilter::None => 0,
                DensityFilter::Shepard => 1,
                DensityFilter::Mls => 2,
            }
        };
        let (dx, dz) = match &case.geometry {
            Geometry::Box(b) => (b.dx, b.dz),
            Geometry::Beach(b) => (b.dx, b.dz),
            Geometry::External => (0.0, 0.0),
        };
        let h = smoothing_length(case.coefficient, dx, dz);
        Ok(Derived {
            g,
            pi,
            i_restart_run: case.restart as i32,
            i_kernel: case.kernel as i32,
            i_algorithm,
            ndt_verlet_perform,
            i_density_filter,
            i_viscos,
            viscos_val,
            i_eos,
            coef,
            rho0,
            gamma,
            expont: 1.0 / gamma,
            te0,
            b,
            ibc,
            visc_wall,
            ndt_dbc_perform,
            eps: 0.5,
            h,
            i_riemann_solver,
            i_tvd,
            beta_lim,
        })
    }
}

/// `h = coefficient*sqrt(dx*dx+dz*dz)`: f64 sqrt, stored in REAL(4).
pub fn smoothing_length(coefficient: f32, dx: f64, dz: f64) -> f32 {
    (coefficient as f64 * (dx * dx + dz * dz).sqrt()) as f32
}

/// The INDAT record of a generated case.
#[allow(clippy::too_many_arguments)]
pub(crate) fn indat(
    case: &Case,
    d: &Derived,
    st: &State,
    vlx: f32,
    vlz: f32,
    periodic: [i32; 3],
    dx: f64,
    dz: f64,
) -> Indat {
    Indat {
        i_kernel: d.i_kernel,
        i_algorithm: d.i_algorithm,
        i_density_filter: d.i_density_filter,
        i_viscos: d.i_viscos,
        ibc: d.ibc,
        i_periodic_obs: periodic,
        lattice: case.lattice,
        i_eos: d.i_eos,
        h_swl: case.h_swl,
        b: d.b,
        gamma: d.gamma,
        coef: d.coef,
        eps: d.eps,
        rho0: d.rho0,
        viscos_val: d.viscos_val,
        visc_wall: d.visc_wall,
        vlx,
        vly: 0.0,
        vlz,
        dx,
        dy: 0.0,
        dz,
        h: d.h,
        np: st.np,
        nb: st.nb,
        nbf: st.nbf,
        ivar_dt: case.ivar_dt,
        dt: case.dt,
        times: case.times,
        i_restart_run: d.i_restart_run,
        cfl_number: case.cfl_number,
        te0: d.te0,
        i_kernel_correction: case.kernel_correction as i32,
        i_riemann_solver: d.i_riemann_solver,
        i_tvd: d.i_tvd,
        beta_lim: d.beta_lim,
        i_vort: case.i_vort,
        ndt_verlet_perform: d.ndt_verlet_perform,
        ndt_filter_perform: case.ndt_filter_perform,
        ndt_dbc_perform: d.ndt_dbc_perform,
    }
}
