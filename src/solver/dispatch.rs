//! Turns a run's [`Options`] into the monomorphised time loop: the
//! position kind, the kernel, the viscosity and the boundary treatment are type parameters of
//! the engine ([`super::engine::Parity`], or [`super::engine::Fast`] with `--engine fast`);
//! the integrator, the kernel correction and the
//! density filter are matched at run time. The options were checked whole by
//! [`super::config`] before any file was written, so nothing is refused here.

use super::boundary::{Dalrymple, DalrympleFloating, Monaghan};
use super::config::Options;
use super::engine::{Fast, Parity};
use super::fast::Engine;
use super::kernels::{Cubic, Gaussian, Quadratic, Quintic, Wendland};
use super::real::Real;
use super::simulate::Sim;
use super::viscosity::{Artificial, Laminar, LaminarSps};
use super::{RunOptions, RunStats};
use legacy_format::deck::{BoundaryKind, Kernel, RiemannSolver, Viscosity};

/// Runs the time loop of `sim` with the engine its options select.
pub fn run_loop<K: Real>(
    sim: &mut Sim<K>,
    o: &Options,
    opts: &RunOptions,
) -> anyhow::Result<RunStats> {
    macro_rules! go {
        ($kern:ty, $visc:ty, $bc:ty) => {
            sim.run_loop(&mut Parity::<$kern, $visc, $bc>::default(), opts)
        };
    }
    macro_rules! visc {
        ($kern:ty, $bc:ty) => {
            match o.viscosity {
                Viscosity::Artificial { .. } => go!($kern, Artificial, $bc),
                Viscosity::Laminar { .. } => go!($kern, Laminar, $bc),
                Viscosity::LaminarSps { .. } => go!($kern, LaminarSps, $bc),
            }
        };
    }
    macro_rules! kern {
        ($bc:ty) => {
            match o.kernel {
                Kernel::Gaussian => visc!(Gaussian, $bc),
                Kernel::Quadratic => visc!(Quadratic, $bc),
                Kernel::CubicSpline => visc!(Cubic, $bc),
                Kernel::Wendland => visc!(Wendland, $bc),
                Kernel::QuinticSpline => visc!(Quintic, $bc),
            }
        };
    }
    let repulsive = matches!(o.boundary, BoundaryKind::Repulsive { .. });
    match (o.riemann, repulsive, o.floating_bodies) {
        (RiemannSolver::Conservative { .. }, _, true) => {
            kern!(super::conservative::MonaghanFloatingConservative)
        }
        (RiemannSolver::Conservative { .. }, _, false) => {
            kern!(super::conservative::MonaghanConservative)
        }
        (RiemannSolver::NonConservative { .. }, _, true) => {
            kern!(super::riemann::MonaghanFloatingRiemannNc)
        }
        (RiemannSolver::NonConservative { .. }, _, false) => {
            kern!(super::riemann::MonaghanRiemannNc)
        }
        (RiemannSolver::None, true, true) => kern!(super::floating::MonaghanFloating),
        (RiemannSolver::None, true, false) => kern!(Monaghan),
        (RiemannSolver::None, false, true) => kern!(DalrympleFloating),
        (RiemannSolver::None, false, false) if opts.engine == Engine::Fast => {
            // the fast engine's options (fast::check refused every other one)
            macro_rules! fast {
                ($kern:ty) => {
                    match o.viscosity {
                        Viscosity::Artificial { .. } => {
                            sim.run_loop(&mut Fast::<$kern, Artificial>::default(), opts)
                        }
                        _ => sim.run_loop(&mut Fast::<$kern, Laminar>::default(), opts),
                    }
                };
            }
            match o.kernel {
                Kernel::Gaussian => fast!(Gaussian),
                Kernel::Quadratic => fast!(Quadratic),
                Kernel::CubicSpline => fast!(Cubic),
                Kernel::Wendland => fast!(Wendland),
                Kernel::QuinticSpline => fast!(Quintic),
            }
        }
        (RiemannSolver::None, false, false) => kern!(Dalrymple),
    }
}
