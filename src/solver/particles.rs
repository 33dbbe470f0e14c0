//! Particle state, array of structs, generic over the position kind `K`.
//!
//! Indices are 0-based: Fortran particle `i` is `i-1` here, so boundary particles are
//! `0..nb` (fixed `0..nbf`, moving `nbf..nb`) and fluid particles `nb..np`.

use super::real::Real;

/// What every routine reads of a particle (common `/ccloc/`, `/ccloc2/`, `pr`, `pVol`, `iflag`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Particle<K> {
    pub x: K,
    pub z: K,
    pub u: f32,
    pub w: f32,
    pub rho: f32,
    pub p: f32,
    pub pm: f32,
    pub cs: f32,
    /// thermal energy `TEp`
    pub te: f32,
    /// `p/(rho*rho)`, refreshed at the start of every `ac`
    pub pr: f32,
    /// `pm/rhop`
    pub pvol: f32,
    pub one_over_rho: f32,
    /// 1 inside the container, 0 once lost (check_limits)
    pub iflag: i32,
}

/// The state at the start of a step (`xo zo uo wo po rhoo TEo`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Old<K> {
    pub x: K,
    pub z: K,
    pub u: f32,
    pub w: f32,
    pub p: f32,
    pub rho: f32,
    pub te: f32,
}

impl<K: Real> Old<K> {
    /// The state of particle `q` now (`xo = xp`, ...).
    #[inline(always)]
    pub fn of(q: &Particle<K>) -> Self {
        Old {
            x: q.x,
            z: q.z,
            u: q.u,
            w: q.w,
            p: q.p,
            rho: q.rho,
            te: q.te,
        }
    }
}

/// Time derivatives produced by `ac` and `correct`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Rates {
    pub udot: f32,
    pub wdot: f32,
    pub rdot: f32,
    pub tedot: f32,
    pub xcor: f32,
    pub zcor: f32,
    pub xdot: f32,
    pub zdot: f32,
}

/// The accumulators every pair sweep scatters into (32 bytes: the eight sums of the plain
/// formulation, which the fast engine's lanes also carry).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Acc {
    pub ax: f32,
    pub az: f32,
    pub ar: f32,
    pub ux: f32,
    pub wx: f32,
    pub ate: f32,
    pub curl_a: f32,
    pub curl_b: f32,
}

/// The sums and matrices of the corrections and formulations beyond the plain one: CSPH
/// gradients (SPS, Riemann), the conservative volume rate, the kernel corrections. Held by
/// the parity engine only ([`State::corr`]); the fast engine refuses every option that
/// reads them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Corr {
    /// CSPH gradients (`gradients_calc`): du/dx, du/dz, dw/dx, dw/dz, drho/dx, drho/dz,
    /// dTE/dx, dTE/dz
    pub grad: [f32; 8],
    /// the gradients of the previous sweep (`*_CSPHo`), read by the non-conservative Riemann
    /// reconstruction
    pub grad_o: [f32; 8],
    /// rate of the volume (conservative formulation)
    pub avol: f32,
    /// KC: the Shepard sum of the kernel (`sum_wab`)
    pub sum_wab: f32,
    /// KGC: the corrected-gradient matrix `L` (`aL_a11, aL_a12, aL_a21, aL_a22`)
    pub kgc_l: [f32; 4],
}

impl Corr {
    /// What every `ac` of the plain formulation starts from: the previous gradients kept as
    /// `grad_o`, this sweep's gradients and Shepard sum zeroed.
    #[inline(always)]
    pub fn begin_sweep(&mut self) {
        self.grad_o = self.grad;
        self.grad = [0.0; 8];
        self.sum_wab = 0.0;
    }
}

impl Acc {
    /// Zeroes the sums every `ac` starts from: accelerations, density rate, XSPH, energy rate.
    #[inline(always)]
    pub fn clear_sums(&mut self) {
        self.clear_rates();
        self.ux = 0.0;
        self.wx = 0.0;
    }

    /// Zeroes the accelerations, the density rate and the energy rate (what the conservative
    /// `ac` zeroes of a body particle's sums, with its volume rate: not the XSPH sums).
    #[inline(always)]
    pub fn clear_rates(&mut self) {
        self.ax = 0.0;
        self.az = 0.0;
        self.ar = 0.0;
        self.ate = 0.0;
    }
}

/// The conserved variables of the conservative (Riemann) formulation, and their values at the
/// start of the step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Cons {
    pub vol_rho: f32,
    pub vol_rhou: f32,
    pub vol_rhow: f32,
    pub vol_total_e: f32,
    pub total_e: f32,
    pub vol_o: f32,
    pub vol_rho_o: f32,
    pub vol_rhou_o: f32,
    pub vol_rhow_o: f32,
    pub vol_total_e_o: f32,
}

/// Every per-particle array of the run.
#[derive(Debug, Clone, Default)]
pub struct State<K> {
    pub p: Vec<Particle<K>>,
    pub old: Vec<Old<K>>,
    pub rates: Vec<Rates>,
    pub acc: Vec<Acc>,
    /// the corrections' sums, one per particle (empty in the fast engine: see [`Corr`])
    pub corr: Vec<Corr>,
    /// `tau_xx/xz/zz_uno_rho2` (SPS); zero unless the SPS viscosity fills them (empty in the
    /// fast engine, which refuses SPS)
    pub tau: Vec<[f32; 3]>,
    /// conservative formulation only (empty otherwise): conserved variables, and the
    /// gradients of rho, rho u, rho w, E of the latest and the previous ac
    pub cons: Vec<Cons>,
    pub cgrad: Vec<[f32; 8]>,
    pub cgrad_o: Vec<[f32; 8]>,
}

impl<K: Real> State<K> {
    pub fn new(p: Vec<Particle<K>>) -> Self {
        let n = p.len();
        State {
            p,
            old: vec![Old::default(); n],
            rates: vec![Rates::default(); n],
            acc: vec![Acc::default(); n],
            corr: vec![Corr::default(); n],
            tau: vec![[0.0; 3]; n],
            cons: Vec::new(),
            cgrad: Vec::new(),
            cgrad_o: Vec::new(),
        }
    }

    /// Drops the arrays only the parity engine's options read (the corrections' sums and the
    /// SPS stresses): the fast engine holds no more than its options need.
    pub fn drop_parity_only(&mut self) {
        self.corr = Vec::new();
        self.tau = Vec::new();
    }
}

/// Two distinct elements of one slice, mutably (the scatter of a pair `i != j`).
#[inline(always)]
pub fn pair_mut<T>(v: &mut [T], i: usize, j: usize) -> (&mut T, &mut T) {
    assert!(i != j && i < v.len() && j < v.len());
    let ptr = v.as_mut_ptr();
    // SAFETY: i != j and both are in bounds, so the two references do not alias.
    unsafe { (&mut *ptr.add(i), &mut *ptr.add(j)) }
}
