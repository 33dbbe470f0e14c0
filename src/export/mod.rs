//! Looking at a run without MATLAB: ParaView files and pictures made from the files a run leaves
//! in its folder.
//!
//! - [`run_folder`]: what the exporters read: INDAT's counts, the particle kinds, the particle
//!   files (IPART, PART_nnnn, EPART) with their simulation times, the VORT files.
//! - [`vtu`]: one VTK `.vtu` per particle file and a `.pvd` collection (`sphysics vtu`,
//!   `run --vtu`); the layout is described in `docs/vtu.md`.
//! - [`plot`]: PNG pictures of a frame and of the ENERGY and DT series (`sphysics plot`).
//!
//! Nothing here writes a legacy file: every output goes into a folder of its own (`vtu/`,
//! `plots/`) beside the run, through a temporary name and a rename.

pub mod plot;
pub mod run_folder;
pub mod vtu;
