//! Equations of state (`EoS_*_2D.f`): `(rho, TE) -> (p, cs)`, all REAL(4).
//!
//! The EoS runs per particle (never per pair), so the choice is a plain enum matched inside an
//! inlined call.

use super::real::powi_f32;

/// `i_EoS` with the constants the EoS reads from common `/state/`.
#[derive(Debug, Clone, Copy)]
pub enum Eos {
    /// 1: Tait, `p = B((rho/rho0)^gamma - 1)`, `cs = cs0 (rho/rho0)^3`
    Tait {
        b: f32,
        rho0: f32,
        i_gamma: i32,
        cs0: f32,
    },
    /// 2: ideal gas
    IdealGas { gamma: f32 },
    /// 3: Morris, `cs = cs0` (0 unless i_EoS was 1: the source's quirk)
    Morris { cs0: f32, rho0: f32 },
}

impl Eos {
    /// `equation_of_state(rho, TE, p, cs)`; returns `(p, cs)`.
    #[inline(always)]
    pub fn eval(&self, rho: f32, te: f32) -> (f32, f32) {
        match *self {
            Eos::Tait {
                b,
                rho0,
                i_gamma,
                cs0,
            } => {
                let x = rho / rho0;
                let p = b * (powi_f32(x, i_gamma) - 1.0);
                let cs = cs0 * ((x * x) * x);
                (p, cs)
            }
            Eos::IdealGas { gamma } => {
                let p = (rho * (gamma - 1.0)) * te;
                let cs = ((gamma * p) / rho).sqrt();
                (p, cs)
            }
            Eos::Morris { cs0, rho0 } => {
                let cs = cs0;
                let cs0_2 = cs * cs;
                (0.0 + cs0_2 * (rho - rho0), cs)
            }
        }
    }
}
