//! Viscosity terms (`viscosity_*_2D.f`), applied inside the pair interaction after the pressure
//! force. Each returns `(term2i, term2j)`, the viscous work for the energy equation.

use super::ac::PairConsts;
use super::particles::Acc;
use super::real::Real;

/// The pair quantities a viscosity term reads.
#[derive(Debug, Clone, Copy)]
pub struct PairTerms<K> {
    pub dot: f32,
    pub drx: K,
    pub drz: K,
    pub dux: f32,
    pub duz: f32,
    pub rr2: f32,
    pub cbar: f32,
    pub robar: f32,
    pub one_over_rhobar: f32,
    pub frxi: f32,
    pub frzi: f32,
    pub frxj: f32,
    pub frzj: f32,
    pub pmi: f32,
    pub pmj: f32,
}

/// A viscosity model: `pair` is the artificial viscosity for `ID` 1, the laminar one
/// otherwise (with the SPS stresses when `SPS`).
pub trait Viscosity: Copy + Send + Sync + 'static {
    /// `i_viscos`
    const ID: i32;
    /// true if `correct` must compute the SPS stresses from the CSPH gradients
    const SPS: bool;
    /// The pair's viscous accelerations (into `ai`, `aj`) and energy terms `(term2i, term2j)`.
    #[inline(always)]
    fn pair<K: Real>(
        c: &PairConsts,
        t: &PairTerms<K>,
        ai: &mut Acc,
        aj: &mut Acc,
        tau_i: &[f32; 3],
        tau_j: &[f32; 3],
    ) -> (f32, f32) {
        if Self::ID == 1 {
            return artificial(c, t, ai, aj);
        }
        let sps = if Self::SPS {
            Some(sps(t, ai, aj, [tau_i, tau_j]))
        } else {
            None
        };
        let (tempi, tempj) = laminar(c, t, ai, aj);
        let s = t.dux * t.dux + t.duz * t.duz;
        let ti = -((0.5 * tempi) * s);
        let tj = -((0.5 * tempj) * s);
        match sps {
            None => (ti, tj),
            Some((si, sj)) => (ti - 0.5 * si, tj - 0.5 * sj),
        }
    }
}

/// A viscosity model by its `i_viscos`.
#[derive(Debug, Clone, Copy)]
pub struct Visc<const I_VISCOS: i32>;

/// 1: artificial (Monaghan), alpha = viscos_val.
pub type Artificial = Visc<1>;
/// 2: laminar (Lo & Shao), nu = viscos_val.
pub type Laminar = Visc<2>;
/// 3: laminar + SPS turbulence (the τ of the previous `ac`).
pub type LaminarSps = Visc<3>;

impl<const I_VISCOS: i32> Viscosity for Visc<I_VISCOS> {
    const ID: i32 = I_VISCOS;
    const SPS: bool = I_VISCOS == 3;
}

/// The SPS stresses' accelerations (the τ of the previous `ac`), added before the laminar
/// ones; returns their velocity products for the energy terms.
#[inline(always)]
fn sps<K: Real>(t: &PairTerms<K>, ai: &mut Acc, aj: &mut Acc, tau: [&[f32; 3]; 2]) -> (f32, f32) {
    let [tau_i, tau_j] = tau;
    let txx = tau_i[0] + tau_j[0];
    let txz = tau_i[1] + tau_j[1];
    let tzz = tau_i[2] + tau_j[2];
    ai.ax += t.pmj * (txx * t.frxi + txz * t.frzi);
    ai.az += t.pmj * (txz * t.frxi + tzz * t.frzi);
    aj.ax -= t.pmi * (txx * t.frxj + txz * t.frzj);
    aj.az -= t.pmi * (txz * t.frxj + tzz * t.frzj);
    let si = t.dux * (txx * t.frxi + txz * t.frzi) + t.duz * (txz * t.frxi + tzz * t.frzi);
    let sj = t.dux * (txx * t.frxj + txz * t.frzj) + t.duz * (txz * t.frxj + tzz * t.frzj);
    (si, sj)
}

/// Monaghan's artificial viscosity, alpha = viscos_val.
#[inline(always)]
fn artificial<K: Real>(c: &PairConsts, t: &PairTerms<K>, ai: &mut Acc, aj: &mut Acc) -> (f32, f32) {
    let pi_visc = if t.dot <= 0.0 {
        let amubar = (c.h * t.dot) / (t.rr2 + c.eta2);
        -(((c.viscos_val * t.cbar) * amubar) / t.robar)
    } else {
        0.0
    };
    ai.ax -= (t.pmj * pi_visc) * t.frxi;
    ai.az -= (t.pmj * pi_visc) * t.frzi;
    aj.ax += (t.pmi * pi_visc) * t.frxj;
    aj.az += (t.pmi * pi_visc) * t.frzj;
    let term2i = (0.5 * pi_visc) * (t.frxi * t.dux + t.frzi * t.duz);
    let term2j = (0.5 * pi_visc) * (t.frxj * t.dux + t.frzj * t.duz);
    (term2i, term2j)
}

/// The laminar (Lo & Shao) accelerations, nu = viscos_val; returns `(tempi, tempj)`.
#[inline(always)]
fn laminar<K: Real>(c: &PairConsts, t: &PairTerms<K>, ai: &mut Acc, aj: &mut Acc) -> (f32, f32) {
    let k = (2.0 * c.viscos_val) * t.one_over_rhobar;
    let den = K::from_f32(t.rr2 + c.eta2);
    let tempi = (K::from_f32(k)
        * ((t.drx * K::from_f32(t.frxi) + t.drz * K::from_f32(t.frzi)) / den))
        .to_f32();
    let tempj = (K::from_f32(k)
        * ((t.drx * K::from_f32(t.frxj) + t.drz * K::from_f32(t.frzj)) / den))
        .to_f32();
    ai.ax += (t.pmj * tempi) * t.dux;
    ai.az += (t.pmj * tempi) * t.duz;
    aj.ax -= (t.pmi * tempj) * t.dux;
    aj.az -= (t.pmi * tempj) * t.duz;
    (tempi, tempj)
}
