//! Every legacy SPHysics 2D byte lives here: the deck grammar, gfortran's edit descriptors and
//! list-directed output, and the readers and writers of INDAT, IPART, PART, DT, ENERGY, RESTART
//! and the generator's side files.

pub mod atomic;
pub mod deck;
pub mod error;
pub mod fortran;
pub mod indat;
pub mod listread;
pub mod part;
pub mod runfiles;
pub mod sidefiles;

pub use error::{FormatError, Result};
pub use fortran::{FortranReal, Item};
