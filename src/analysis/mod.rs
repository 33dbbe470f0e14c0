//! Turning a run folder into what experiments report: free-surface profiles, surge fronts, and
//! their errors against a reference.
//!
//! These tools read only the files a run leaves behind (INDAT for the particle counts, the
//! spacing and the output schedule; IPART and PART_nnnn for the particles, through the
//! `legacy-format` readers) and know nothing of the solver.
//!
//! - [`run`]: a run folder, its output instants and its particle files;
//! - [`neighbours`]: fluid neighbour counts and connected fluid, on a uniform grid;
//! - [`surface`]: the free-surface profile h(x) at every output time (`sphysics surface`);
//! - [`front`]: the surge front and the water height at the left wall (`sphysics front`);
//! - [`compare`]: a result against a reference, for profiles and fronts (`sphysics compare`);
//! - [`table`]: the CSV files these tools read and write.
//!
//! The methods are described in `docs/analysis.md`.

pub mod compare;
pub mod front;
pub mod neighbours;
pub mod run;
pub mod surface;
pub mod table;
