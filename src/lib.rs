//! sphysics: a Rust port of SPHysics 2D v2.2.
//!
//! - [`gen`]: what SPHYSICSgen_2D did: a deck in, INDAT / IPART / matlabin and the side files out.
//! - [`solver`]: what SPHYSICS_2D did: the generator's files in, PART_nnnn / DT / ENERGY / ... out.
//! - [`export`]: ParaView files and pictures of a run (what the MATLAB post-processing showed).
//!
//! - [`analysis`]: a run's output turned into free-surface profiles, fronts and their errors.
//!
//! Every legacy byte is written through the `legacy-format` crate.

pub mod analysis;
pub mod chart;
pub mod estimate;
pub mod export;
pub mod gen;
pub mod progress;
pub mod solver;
pub mod study;
pub mod validate;

pub use legacy_format;
