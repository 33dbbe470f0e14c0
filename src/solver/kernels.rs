//! Smoothing kernels (`kernel_*_2D.f`) and their constants (getdata).
//!
//! A kernel is a zero-sized choice made once at start-up; its constants live in
//! [`KernelConsts`]. `eval` returns `(Wab, frx, frz)` with `frx = fac*drx` rounded to f32.

use super::real::Real;

/// Constants of the chosen kernel, all REAL(4), computed left to right as getdata does.
#[derive(Debug, Clone, Copy, Default)]
pub struct KernelConsts {
    pub h: f32,
    pub h2: f32,
    /// the kernel's reach in units of h ([`Kernel::SUPPORT`])
    pub support: f32,
    /// the squared reach, `(support*h)²` (the Fortran's `fourh2` for its 2h kernels): pairs
    /// closer than this interact
    pub reach2: f32,
    pub a1: f32,
    pub a2: f32,
    pub aa: f32,
    pub a24: f32,
    pub c1: f32,
    pub c2: f32,
    pub d1: f32,
    pub f1: f32,
    pub b1: f32,
    pub e1: f32,
    pub awen: f32,
    pub bwen: f32,
    /// W(0), the self contribution of the density filters
    pub adh: f32,
    pub od_wdeltap: f32,
}

/// A smoothing kernel.
pub trait Kernel: Copy + Send + Sync + 'static {
    /// `i_kernel`
    const ID: i32;
    /// `index_tensile`: 1 if the tensile correction is applied with this kernel
    const TENSILE: bool;
    /// The support radius in units of h: the kernel and its gradient vanish beyond
    /// `SUPPORT * h`. It sets the cut-off of the pair sweeps and the size of the neighbour
    /// cells (2 for the Fortran's kernels).
    const SUPPORT: f32;
    /// The constants, and the lines getdata writes to sph.out for them.
    fn consts(h: f32, pi: f32) -> (KernelConsts, Vec<String>);
    /// `(Wab, frx, frz)` for a pair at squared distance `rr2` (< `reach2`, > 1e-18).
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32);
}

/// The constants every kernel shares: h, h² and the reach.
fn base(h: f32, support: f32) -> KernelConsts {
    let h2 = h * h;
    KernelConsts {
        h,
        h2,
        support,
        reach2: (support * support) * h2,
        ..Default::default()
    }
}

use legacy_format::fortran::{list_record, Item};

#[inline(always)]
fn fr<K: Real>(fac: f32, drx: K, drz: K) -> (f32, f32) {
    (
        (K::from_f32(fac) * drx).to_f32(),
        (K::from_f32(fac) * drz).to_f32(),
    )
}

/// 1: Gaussian.
#[derive(Debug, Clone, Copy)]
pub struct Gaussian;
impl Kernel for Gaussian {
    const ID: i32 = 1;
    const TENSILE: bool = true;
    const SUPPORT: f32 = 2.0;
    fn consts(h: f32, pi: f32) -> (KernelConsts, Vec<String>) {
        let mut c = base(h, Self::SUPPORT);
        let gauss: f32 = 1.0;
        let gauss2 = gauss * gauss;
        c.a1 = 1.0 / pi;
        c.a2 = c.a1 / (h * h);
        c.aa = c.a1 / ((h * h) * h);
        c.adh = c.a2;
        c.f1 = (-2.0 * c.aa) / gauss2;
        let deltap2: f32 = 0.5;
        let wdeltap = c.a2 * (-deltap2 / gauss2).exp();
        c.od_wdeltap = 1.0 / wdeltap;
        let lines = vec![
            list_record(&[Item::S("Gaussian kernel")]),
            list_record(&[Item::R4(c.a2), Item::R4(c.f1)]),
            list_record(&[Item::R4(c.od_wdeltap)]),
        ];
        (c, lines)
    }
    #[inline(always)]
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.h;
        let e = (-qq * qq / 1.0f32).exp();
        let wab = c.a2 * e;
        let fac = ((c.f1 * qq) * e) / rad;
        let (frx, frz) = fr(fac, drx, drz);
        (wab, frx, frz)
    }
}

/// 2: quadratic.
#[derive(Debug, Clone, Copy)]
pub struct Quadratic;
impl Kernel for Quadratic {
    const ID: i32 = 2;
    const TENSILE: bool = false;
    const SUPPORT: f32 = 2.0;
    fn consts(h: f32, pi: f32) -> (KernelConsts, Vec<String>) {
        let mut c = base(h, Self::SUPPORT);
        c.a1 = 10.0 / (pi * 7.0);
        c.a2 = c.a1 / c.h2;
        c.aa = c.a1 / (c.h2 * h);
        c.b1 = (21.0 * c.a2) / 20.0;
        c.e1 = (21.0 * c.aa) / 20.0;
        c.adh = c.b1;
        let lines = vec![
            list_record(&[Item::S("Quadratic Kernel"), Item::R4(c.aa)]),
            list_record(&[Item::S("b1,e1 "), Item::R4(c.b1), Item::R4(c.e1)]),
        ];
        (c, lines)
    }
    #[inline(always)]
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.h;
        let wab = c.b1 * (((0.25 * qq) * qq - qq) + 1.0);
        let fac = (c.e1 * (0.5 * qq - 1.0)) / rad;
        let (frx, frz) = fr(fac, drx, drz);
        (wab, frx, frz)
    }
}

/// 3: cubic spline.
#[derive(Debug, Clone, Copy)]
pub struct Cubic;
impl Kernel for Cubic {
    const ID: i32 = 3;
    const TENSILE: bool = true;
    const SUPPORT: f32 = 2.0;
    fn consts(h: f32, pi: f32) -> (KernelConsts, Vec<String>) {
        let mut c = base(h, Self::SUPPORT);
        c.a1 = 10.0 / (pi * 7.0);
        c.a2 = c.a1 / c.h2;
        c.aa = c.a1 / (c.h2 * h);
        c.adh = c.a2;
        c.a24 = 0.25 * c.a2;
        c.c1 = -3.0 * c.aa;
        c.d1 = (9.0 * c.aa) / 4.0;
        c.c2 = -((3.0 * c.aa) / 4.0);
        let deltap: f32 = 1.0 / 1.5;
        let wdeltap =
            c.a2 * ((1.0 - (1.5 * deltap) * deltap) + ((0.75 * deltap) * deltap) * deltap);
        c.od_wdeltap = 1.0 / wdeltap;
        let lines = vec![
            list_record(&[Item::S("cubic spline"), Item::R4(c.aa), Item::R4(c.a24)]),
            list_record(&[Item::R4(c.c1), Item::R4(c.a2), Item::R4(c.d1)]),
            list_record(&[Item::R4(c.od_wdeltap)]),
        ];
        (c, lines)
    }
    #[inline(always)]
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.h;
        let (wab, fac) = if rr2 > c.h2 {
            let tmq = 2.0 - qq;
            let tm2 = tmq * tmq;
            let tm3 = tm2 * tmq;
            (c.a24 * tm3, (c.c2 * tm2) / rad)
        } else {
            let q2 = qq * qq;
            let q3 = q2 * qq;
            (
                c.a2 * ((1.0 - 1.5 * q2) + 0.75 * q3),
                (c.c1 * qq + c.d1 * q2) / rad,
            )
        };
        let (frx, frz) = fr(fac, drx, drz);
        (wab, frx, frz)
    }
}

/// 5: Wendland quintic.
#[derive(Debug, Clone, Copy)]
pub struct Wendland;
impl Kernel for Wendland {
    const ID: i32 = 5;
    const TENSILE: bool = false;
    const SUPPORT: f32 = 2.0;
    fn consts(h: f32, _pi: f32) -> (KernelConsts, Vec<String>) {
        let mut c = base(h, Self::SUPPORT);
        c.awen = 0.557 / c.h2;
        c.bwen = -2.7852 / (c.h2 * h);
        c.adh = c.awen;
        let deltap: f32 = 0.5;
        let wdeltap = (c.awen * (1.0f32 - deltap * 0.5).powf(4.0)) * (2.0 * deltap + 1.0);
        c.od_wdeltap = 1.0 / wdeltap;
        let lines = vec![
            list_record(&[Item::S("Wendland kernel")]),
            list_record(&[Item::R4(c.awen), Item::R4(c.bwen)]),
            list_record(&[Item::R4(c.od_wdeltap)]),
        ];
        (c, lines)
    }
    #[inline(always)]
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.h;
        let wqq = 2.0 * qq + 1.0;
        let wqq1 = 1.0 - 0.5 * qq;
        let wqq2 = wqq1 * wqq1;
        let wqq3 = wqq2 * wqq1;
        let wqq4 = wqq3 * wqq1;
        let wab = (c.awen * wqq) * wqq4;
        let fac = ((c.bwen * qq) * wqq3) / rad;
        let (frx, frz) = fr(fac, drx, drz);
        (wab, frx, frz)
    }
}
