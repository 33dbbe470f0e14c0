//! Element-wise loops over the particles on all of rayon's threads.
//!
//! The time steppers' updates (`step_predictor_corrector_2D.f`, `step_symplectic_2D.f`), the
//! start and end of `ac` and `correct` change each particle from its own values only, so
//! splitting them into blocks changes nothing in any particle's arithmetic: both engines'
//! files are the same bytes on any number of threads. Reductions run on all threads only
//! where blocks joined in particle order give the serial loop's value (the time step's
//! maxima, `check_limits`' highest particle, the first non-finite particle); sums whose
//! rounding depends on their order (the energies) and loops that write messages in particle
//! order stay serial.

use super::particles::{Old, Particle, Rates};
use super::real::Real;
use rayon::prelude::*;

/// The fewest particles a thread takes of a loop: below it, handing a block to another
/// thread costs more than the block.
pub const PAR_MIN: usize = 1024;

/// `f(i, particle, its saved state, its rates)` for every particle, on all threads.
#[inline]
pub fn each_particle<K, F>(p: &mut [Particle<K>], old: &mut [Old<K>], rates: &[Rates], f: F)
where
    K: Real,
    F: Fn(usize, &mut Particle<K>, &mut Old<K>, &Rates) + Sync + Send,
{
    p.par_iter_mut()
        .zip(old.par_iter_mut())
        .zip(rates.par_iter())
        .enumerate()
        .with_min_len(PAR_MIN)
        .for_each(|(i, ((q, o), r))| f(i, q, o, r));
}
