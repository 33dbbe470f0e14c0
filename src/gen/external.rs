//! Geometry 3: particles given in the file `INI_POS_VEL` (`external_geometry`).
//!
//! File: line 1 `np, nb, nbf`; line 2 `dx, dz`; line 3 `lattice`; then np records `x, z, u, w`
//! (list-directed). The Fortran gives every particle `pressure()` and the boundary particles
//! `correct_p_boundaries` with an exponent and gravity that are uninitialised locals; the
//! gfortran build has them 0, so every particle is at rest density rho0 with p = 0. That is the
//! behaviour defined here (mass: lattice·rho0·dx·dz for the fluid, rho0·dx·dz for boundary
//! particles, since nbfm stays 0). No obstacle, gate, wavemaker, floating-body or landslide
//! file is written, and vlx = vlz = 0.

use super::pressure::eos_pressure;
use super::state::{Consts, State};
use super::wavemaker::find_side_input;
use legacy_format::listread::ListReader;
use legacy_format::FortranReal;
use std::path::Path;

/// What INI_POS_VEL gives besides the particles.
pub(crate) struct External {
    pub dx: f64,
    pub dz: f64,
    pub lattice: i32,
}

/// Reads INI_POS_VEL (from `deck_dir`, then the current directory) into `st`.
pub(crate) fn read_ini_pos_vel(
    st: &mut State,
    deck_dir: &Path,
) -> anyhow::Result<(External, String)> {
    let name = "INI_POS_VEL";
    let mut found = None;
    for p in find_side_input(deck_dir, name) {
        match legacy_format::read_text(&p) {
            Ok(t) => {
                found = Some((p, t));
                break;
            }
            // there but not text: its own error, not a missing file's
            Err(e) if e.kind() == std::io::ErrorKind::InvalidData => {
                anyhow::bail!("{}: {e}", p.display())
            }
            Err(_) => {}
        }
    }
    let Some((path, text)) = found else {
        anyhow::bail!(
            "{}: cannot read {name}, the particle file of geometry 3 (looked next to the deck and in the current directory)",
            deck_dir.join(name).display()
        );
    };
    let shown = path.display().to_string();
    let mut r = ListReader::new(shown.clone(), &text);
    let c = r.ints(3, "np, nb, nbf (3 integers)")?;
    let (np, nb, nbf) = (c[0], c[1], c[2]);
    if !(np >= 0 && nb >= 0 && nbf >= 0 && nbf <= nb && nb <= np) {
        anyhow::bail!(
            "{shown}:1: np, nb, nbf must satisfy 0 <= nbf <= nb <= np, found {np}, {nb}, {nbf}"
        );
    }
    let s = r.reals::<f64>(2, "dx, dz (2 reals)")?;
    let lattice = r.int("lattice (1 SC, 2 BCC)")?;
    let what = "particle x, z, u, w (4 reals)";
    for _ in 0..np {
        let t = r.read(4, what)?;
        if t.len() < 4 {
            anyhow::bail!(
                "{shown}:{}: {what}, found {} values",
                r.next_line_no() - 1,
                t.len()
            );
        }
        let x = f64::parse_field(t[0].text).ok_or_else(|| r.bad(&t[0], what))?;
        let z = f64::parse_field(t[1].text).ok_or_else(|| r.bad(&t[1], what))?;
        let u = f32::parse_field(t[2].text).ok_or_else(|| r.bad(&t[2], what))?;
        let w = f32::parse_field(t[3].text).ok_or_else(|| r.bad(&t[3], what))?;
        st.push(x, z, u, w);
    }
    st.np = np;
    st.nb = nb;
    st.nbf = nbf;
    st.nbfm = 0;
    Ok((
        External {
            dx: s[0],
            dz: s[1],
            lattice,
        },
        shown,
    ))
}

impl State {
    /// Densities, pressures and masses of an external geometry (see the module notes).
    pub fn external_pressures(&mut self, c: &Consts) {
        let dr = (c.dx * c.dz) as f32;
        for i in 0..self.xp.len() {
            let rho = c.rho0;
            self.rhop[i] = rho;
            self.p[i] = eos_pressure(c, rho);
            self.pm[i] = if (i as i32) < self.nb {
                if c.ibc == 1 || c.ibc == 2 {
                    rho * dr
                } else {
                    0.0
                }
            } else {
                (((c.vnorm_mass * rho) as f64 * c.dx) * c.dz) as f32
            };
        }
    }
}
