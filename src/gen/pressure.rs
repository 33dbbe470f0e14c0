//! Initial density, pressure and mass: `pressure`, `correct_p_boundaries`,
//! `p_boundaries`.

use super::state::{Consts, Region, State};

/// Hydrostatic density at depth `zref - z` (inverse Tait law), evaluated as the Fortran does:
/// `rho0*(1.0+rho0*g*(zref-z)/B)**expont` with an f64 base and exponent, stored in f32.
pub(crate) fn hydrostatic_rho(c: &Consts, zref: f64, z: f64) -> f32 {
    let base = 1.0f64 + ((c.rho0 * c.g) as f64 * (zref - z)) / c.b as f64;
    (c.rho0 as f64 * base.powf(c.expont as f64)) as f32
}

/// `p = B*((rho/rho0)**gamma - 1)` (real exponent: powf).
pub(crate) fn eos_pressure(c: &Consts, rho: f32) -> f32 {
    c.b * ((rho / c.rho0).powf(c.gamma) - 1.0)
}

impl State {
    /// `pressure(n, ZZmax)`: density, pressure and mass of particle `n` for reference level `zref`.
    pub fn pressure(&mut self, c: &Consts, n: i32, zref: f64) {
        let i = (n - 1) as usize;
        let rho = hydrostatic_rho(c, zref, self.zp[i]);
        self.rhop[i] = rho;
        self.p[i] = eos_pressure(c, rho);
        self.pm[i] = (((c.vnorm_mass * rho) as f64 * c.dx) * c.dz) as f32;
    }

    fn boundary_mass(&mut self, c: &Consts, n: i32, dr: f32) {
        let i = (n - 1) as usize;
        if c.ibc == 1 {
            self.pm[i] = self.rhop[i] * dr;
        } else if c.ibc == 2 {
            self.pm[i] = if n > self.nbfm {
                self.rhop[i] * dr
            } else {
                0.5 * self.rhop[i] * dr
            };
        }
    }

    /// `correct_p_boundaries`: hydrostatic boundary particles inside the last fill region.
    pub fn correct_p_boundaries(&mut self, c: &Consts, r: &Region) {
        let dr = (c.dx * c.dz) as f32;
        for n in 1..=self.nb {
            let i = (n - 1) as usize;
            let (x, z) = (self.xp[i], self.zp[i]);
            self.rhop[i] = if x <= r.xx_max && x >= r.xx_min && z <= r.zz_max && z >= r.zz_min {
                hydrostatic_rho(c, r.zz_max, z)
            } else {
                c.rho0
            };
            self.p[i] = eos_pressure(c, self.rhop[i]);
            self.boundary_mass(c, n, dr);
        }
    }

    /// `p_boundaries`: every boundary particle at rest density.
    pub fn p_boundaries(&mut self, c: &Consts) {
        let dr = (c.dx * c.dz) as f32;
        for n in 1..=self.nb {
            let i = (n - 1) as usize;
            self.rhop[i] = c.rho0;
            self.p[i] = 0.0;
            self.boundary_mass(c, n, dr);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case1() -> Consts {
        let (g, rho0) = (9.81f32, 1000.0f32);
        Consts {
            g,
            pi: std::f32::consts::PI,
            rho0,
            gamma: 7.0,
            expont: 1.0 / 7.0,
            b: (((10.0f32 * 10.0 * rho0) * g) * 2.0) / 7.0,
            ibc: 2,
            dx: 0.03,
            dz: 0.03,
            lattice: 2,
            vnorm_mass: 0.5,
            h_swl: 2.0,
            periodic: [0; 3],
            geometry: 1,
            vlx1: 0.0,
        }
    }

    #[test]
    fn case1_particle_802() {
        // Case1 particle 802 at (0.045, 0.015); reference level h_SWL = 2 (67·dz = 2.01
        // is capped at h_SWL)
        let c = case1();
        assert_eq!(c.b as f64, 280285.71875f64);
        let mut st = State::default();
        let n = st.put(0.045, 0.015);
        st.pressure(&c, n, 2.0f32 as f64);
        let f = legacy_format::fortran::e16_8_f32;
        assert_eq!(f(st.rhop[0]), "  0.10096416E+04");
        assert_eq!(f(st.p[0]), "  0.19472967E+05");
        assert_eq!(f(st.pm[0]), "  0.45433873E+00");
    }

    #[test]
    fn boundary_masses() {
        let c = case1();
        let mut st = State::default();
        st.put(0.0, 0.0);
        st.put(1.0, 0.0);
        st.nb = 2;
        st.nbfm = 1;
        st.p_boundaries(&c);
        // dr = f32(0.03*0.03); fixed boundaries carry half of it, floating bodies all of it
        let dr = (0.03f64 * 0.03) as f32;
        assert_eq!(st.pm, vec![0.5 * 1000.0 * dr, 1000.0 * dr]);
        assert_eq!(st.p, vec![0.0, 0.0]);
    }
}
