//! The run's options, read from INDAT into the deck's own types (`legacy_format::deck`) and
//! checked as a whole before the run writes any file.
//!
//! This is the only place where the solver refuses an option or a combination of options;
//! [`super::dispatch`] then turns a valid [`Options`] into the monomorphised time loop without
//! a refusal of its own.

use anyhow::bail;
use legacy_format::deck::{
    Algorithm, BoundaryKind, DensityFilter, EquationOfState, Kernel, KernelCorrection,
    RiemannSolver, Viscosity,
};
use legacy_format::indat::Indat;

/// The INDAT line of each option (INDAT holds one value per line, in the order of [`Indat`]).
pub(crate) mod line {
    pub const I_KERNEL: usize = 1;
    pub const I_ALGORITHM: usize = 2;
    pub const I_DENSITY_FILTER: usize = 3;
    pub const I_VISCOS: usize = 4;
    pub const IBC: usize = 5;
    /// the first of the three `i_periodicOBs` lines (x, y, z)
    pub const I_PERIODIC_OBS: usize = 6;
    pub const I_EOS: usize = 10;
    pub const I_KERNEL_CORRECTION: usize = 40;
    pub const I_RIEMANN_SOLVER: usize = 41;
    pub const NDT_FILTER_PERFORM: usize = 46;
}

/// The options of a run, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    pub kernel: Kernel,
    pub algorithm: Algorithm,
    pub filter: DensityFilter,
    pub kernel_correction: KernelCorrection,
    pub viscosity: Viscosity,
    pub eos: EquationOfState,
    pub boundary: BoundaryKind,
    pub riemann: RiemannSolver,
    /// floating bodies (the first answer of Floating_Bodies.txt)
    pub floating_bodies: bool,
}

/// The kernels `i_kernel` may name.
const KERNELS: &str =
    "i_kernel 1 (Gaussian), 2 (quadratic), 3 (cubic spline), 5 (Wendland) or 6 (quintic spline)";
/// The equations of state `i_EoS` may name.
const EQUATIONS_OF_STATE: &str = "i_EoS 1 (Tait), 2 (ideal gas) or 3 (Morris)";

/// `INDAT:line: what was expected, what was found`.
fn refuse<T>(line: usize, expected: &str, found: impl std::fmt::Display) -> anyhow::Result<T> {
    bail!("INDAT:{line}: expected {expected}, found {found}")
}

impl Options {
    /// Reads and checks the options of `ind`; `floating_bodies` comes from the side file.
    pub fn from_indat(ind: &Indat, floating_bodies: bool) -> anyhow::Result<Self> {
        let kernel = match ind.i_kernel {
            1 => Kernel::Gaussian,
            2 => Kernel::Quadratic,
            3 => Kernel::CubicSpline,
            5 => Kernel::Wendland,
            6 => Kernel::QuinticSpline,
            n => return refuse(line::I_KERNEL, KERNELS, n),
        };
        let algorithm = match ind.i_algorithm {
            1 => Algorithm::PredictorCorrector,
            2 => Algorithm::Verlet {
                ndt_verlet_perform: ind.ndt_verlet_perform,
            },
            3 => Algorithm::Symplectic,
            4 => Algorithm::Beeman,
            n => return refuse(line::I_ALGORITHM, "i_algorithm 1, 2, 3 or 4", n),
        };
        let filter = match ind.i_density_filter {
            0 => DensityFilter::None,
            1 => DensityFilter::Shepard,
            2 => DensityFilter::Mls,
            n => return refuse(line::I_DENSITY_FILTER, "i_densityFilter 0, 1 or 2", n),
        };
        if filter != DensityFilter::None && ind.ndt_filter_perform < 1 {
            return refuse(
                line::NDT_FILTER_PERFORM,
                "ndt_FilterPerform >= 1 with a density filter",
                ind.ndt_filter_perform,
            );
        }
        let viscosity = match ind.i_viscos {
            1 => Viscosity::Artificial {
                alpha: ind.viscos_val,
            },
            2 => Viscosity::Laminar { nu: ind.viscos_val },
            3 => Viscosity::LaminarSps { nu: ind.viscos_val },
            n => return refuse(line::I_VISCOS, "i_viscos 1, 2 or 3", n),
        };
        let boundary = match ind.ibc {
            1 => BoundaryKind::Repulsive {
                visc_wall: ind.visc_wall,
            },
            2 => BoundaryKind::Dynamic {
                ndt_dbc_perform: ind.ndt_dbc_perform,
            },
            n => return refuse(line::IBC, "IBC 1 or 2", n),
        };
        let eos = match ind.i_eos {
            1 => EquationOfState::Tait { coef: ind.coef },
            2 => EquationOfState::IdealGas { te0: ind.te0 },
            3 => EquationOfState::Morris { coef: ind.coef },
            n => return refuse(line::I_EOS, EQUATIONS_OF_STATE, n),
        };
        let kernel_correction = match ind.i_kernel_correction {
            0 => KernelCorrection::None,
            1 => KernelCorrection::Kernel,
            2 => KernelCorrection::Gradient,
            n => return refuse(line::I_KERNEL_CORRECTION, "i_kernelcorrection 0, 1 or 2", n),
        };
        let (i_tvd, beta_lim) = (ind.i_tvd, ind.beta_lim);
        let riemann = match ind.i_riemann_solver {
            0 => RiemannSolver::None,
            1 => RiemannSolver::Conservative { i_tvd, beta_lim },
            2 => RiemannSolver::NonConservative { i_tvd, beta_lim },
            n => return refuse(line::I_RIEMANN_SOLVER, "iRiemannSolver 0, 1 or 2", n),
        };
        let o = Options {
            kernel,
            algorithm,
            filter,
            kernel_correction,
            viscosity,
            eos,
            boundary,
            riemann,
            floating_bodies,
        };
        o.check_combination()?;
        Ok(o)
    }

    /// The combinations SPHysics offers (or this port has ported).
    fn check_combination(&self) -> anyhow::Result<()> {
        let riemann = self.riemann != RiemannSolver::None;
        if riemann && matches!(self.algorithm, Algorithm::Verlet { .. } | Algorithm::Beeman) {
            bail!(
                "INDAT:{}: i_algorithm = {} with iRiemannSolver = {} is refused: SPHYSICSgen_2D stops on Verlet or Beeman with the conservative solver; with the non-conservative one and repulsive walls SPHYSICS_2D's Verlet run stops at its first step with NaN in the Riemann solver and its Beeman run never advances time (still t = 0 after 10,000 steps)",
                line::I_ALGORITHM,
                self.algorithm_number(),
                self.riemann_number()
            );
        }
        let dynamic = matches!(self.boundary, BoundaryKind::Dynamic { .. });
        if matches!(self.riemann, RiemannSolver::Conservative { .. }) && dynamic {
            bail!(
                "INDAT:{}: the conservative Riemann solver with IBC = 2 is refused: SPHysics links the plain Dalrymple pair routines into its conservative scheme, and that run diverges (Case1: pressures of 1e23 by its end)",
                line::IBC
            );
        }
        if matches!(self.riemann, RiemannSolver::NonConservative { .. }) && dynamic {
            return refuse(
                line::IBC,
                "IBC 1 with the non-conservative Riemann solver (SPHysics offers no other)",
                2,
            );
        }
        Ok(())
    }

    fn algorithm_number(&self) -> i32 {
        match self.algorithm {
            Algorithm::PredictorCorrector => 1,
            Algorithm::Verlet { .. } => 2,
            Algorithm::Symplectic => 3,
            Algorithm::Beeman => 4,
        }
    }

    fn riemann_number(&self) -> i32 {
        match self.riemann {
            RiemannSolver::None => 0,
            RiemannSolver::Conservative { .. } => 1,
            RiemannSolver::NonConservative { .. } => 2,
        }
    }
}
