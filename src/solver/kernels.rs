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

/// [`base`] with the normalisation of the spline kernels: `a1`, then `a2 = a1/h²` (of W) and
/// `aa = a1/h³` (of its gradient).
fn normalised(h: f32, support: f32, a1: f32) -> KernelConsts {
    let mut c = base(h, support);
    c.a1 = a1;
    c.a2 = c.a1 / c.h2;
    c.aa = c.a1 / (c.h2 * h);
    c
}

/// The radial kernels' common frame: `rad`, `q = rad/h`, then `shape(rad, q)` gives
/// `(Wab, fac)` and the gradient is `fac * (drx, drz)`.
#[inline(always)]
fn radial<K: Real>(
    c: &KernelConsts,
    rr2: f32,
    drx: K,
    drz: K,
    shape: impl FnOnce(f32, f32) -> (f32, f32),
) -> (f32, f32, f32) {
    let rad = rr2.sqrt();
    let qq = rad / c.h;
    let (wab, fac) = shape(rad, qq);
    let (frx, frz) = fr(fac, drx, drz);
    (wab, frx, frz)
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
        let mut c = normalised(h, Self::SUPPORT, 1.0 / pi);
        let gauss: f32 = 1.0;
        let gauss2 = gauss * gauss;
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
        radial(c, rr2, drx, drz, |rad, qq| {
            let e = (-qq * qq / 1.0f32).exp();
            (c.a2 * e, ((c.f1 * qq) * e) / rad)
        })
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
        let mut c = normalised(h, Self::SUPPORT, 10.0 / (pi * 7.0));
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
        radial(c, rr2, drx, drz, |rad, qq| {
            let wab = c.b1 * (((0.25 * qq) * qq - qq) + 1.0);
            (wab, (c.e1 * (0.5 * qq - 1.0)) / rad)
        })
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
        let mut c = normalised(h, Self::SUPPORT, 10.0 / (pi * 7.0));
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
        radial(c, rr2, drx, drz, |rad, qq| {
            if rr2 > c.h2 {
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
            }
        })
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
        radial(c, rr2, drx, drz, |rad, qq| {
            let wqq = 2.0 * qq + 1.0;
            let wqq1 = 1.0 - 0.5 * qq;
            let wqq2 = wqq1 * wqq1;
            let wqq3 = wqq2 * wqq1;
            let wqq4 = wqq3 * wqq1;
            ((c.awen * wqq) * wqq4, ((c.bwen * qq) * wqq3) / rad)
        })
    }
}

/// 6: quintic spline (M6), not in the Fortran. With q = r/h it is
/// α[(3−q)⁵ − 6(2−q)⁵ + 15(1−q)⁵] on [0, 1), α[(3−q)⁵ − 6(2−q)⁵] on [1, 2), α(3−q)⁵ on
/// [2, 3) and 0 beyond, α = 7/(478πh²) in 2-D; it reaches 3h. Like the cubic spline its
/// gradient vanishes at q = 0, so it takes the tensile correction, with the cubic's
/// spacing Δp = h/1.5.
#[derive(Debug, Clone, Copy)]
pub struct Quintic;
impl Quintic {
    /// The bracket of W on each piece, and of −dW/dq / 5 (the same sums of fourth powers).
    #[inline(always)]
    fn pieces(qq: f32) -> (f32, f32) {
        let t3 = 3.0 - qq;
        let (mut w, mut d) = (t3.powi(5), t3.powi(4));
        if qq < 2.0 {
            let t2 = 2.0 - qq;
            w -= 6.0 * t2.powi(5);
            d -= 6.0 * t2.powi(4);
        }
        if qq < 1.0 {
            let t1 = 1.0 - qq;
            w += 15.0 * t1.powi(5);
            d += 15.0 * t1.powi(4);
        }
        (w, d)
    }
}
impl Kernel for Quintic {
    const ID: i32 = 6;
    const TENSILE: bool = true;
    const SUPPORT: f32 = 3.0;
    fn consts(h: f32, pi: f32) -> (KernelConsts, Vec<String>) {
        let mut c = normalised(h, Self::SUPPORT, 7.0 / (pi * 478.0));
        c.c1 = -5.0 * c.aa;
        c.adh = 66.0 * c.a2;
        let deltap: f32 = 1.0 / 1.5;
        let wdeltap = c.a2 * Self::pieces(deltap).0;
        c.od_wdeltap = 1.0 / wdeltap;
        let lines = vec![
            list_record(&[Item::S("quintic spline"), Item::R4(c.aa), Item::R4(c.a2)]),
            list_record(&[Item::R4(c.c1), Item::R4(c.adh)]),
            list_record(&[Item::R4(c.od_wdeltap)]),
        ];
        (c, lines)
    }
    #[inline(always)]
    fn eval<K: Real>(c: &KernelConsts, rr2: f32, drx: K, drz: K) -> (f32, f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.h;
        if qq >= 3.0 {
            return (0.0, 0.0, 0.0);
        }
        let (w, d) = Self::pieces(qq);
        let wab = c.a2 * w;
        let fac = (c.c1 * d) / rad;
        let (frx, frz) = fr(fac, drx, drz);
        (wab, frx, frz)
    }
}

#[cfg(test)]
mod quintic_tests {
    //! The quintic spline against its formula, evaluated in f64.
    use super::*;

    const PI: f64 = std::f64::consts::PI;

    /// W·h² and dW/dq·h² as functions of q, in f64 from the formula.
    fn w(q: f64) -> f64 {
        let p = |a: f64| if q < a { (a - q).powi(5) } else { 0.0 };
        7.0 / (478.0 * PI) * (p(3.0) - 6.0 * p(2.0) + 15.0 * p(1.0))
    }
    /// The derivative of order `k` of W·h² at q, summing the pieces (a − q)⁵ whose knot a
    /// is in `active` (the pieces that hold on one side of a knot).
    fn dw_with(q: f64, k: i32, active: impl Fn(f64) -> bool) -> f64 {
        let p = |a: f64| {
            if active(a) {
                let n: f64 = (0..k).map(|i| 5.0 - i as f64).product();
                n * (a - q).powi(5 - k) * if k % 2 == 1 { -1.0 } else { 1.0 }
            } else {
                0.0
            }
        };
        7.0 / (478.0 * PI) * (p(3.0) - 6.0 * p(2.0) + 15.0 * p(1.0))
    }
    /// The derivative of order `k` of W·h², analytic, per piece.
    fn dw(q: f64, k: i32) -> f64 {
        dw_with(q, k, |a| q < a)
    }

    #[test]
    fn normalised() {
        // ∫W dA = 2π ∫₀³ W(q) q dq (h = 1): composite Simpson on each piece, where W is a
        // polynomial of degree 6 in q, so 200 intervals per piece are far below 1e-6.
        let n = 200;
        let mut sum = 0.0;
        for piece in 0..3 {
            let (a, b) = (piece as f64, piece as f64 + 1.0);
            let dx = (b - a) / n as f64;
            let f = |q: f64| w(q) * q;
            let mut s = f(a) + f(b - 1e-15);
            for i in 1..n {
                s += f(a + i as f64 * dx) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            sum += s * dx / 3.0;
        }
        let integral = 2.0 * PI * sum;
        assert!((integral - 1.0).abs() < 1e-6, "∫W dA = {integral}");
    }

    #[test]
    fn value_at_zero() {
        let (c, _) = Quintic::consts(1.0, PI as f32);
        let want = 66.0 * 7.0 / (478.0 * PI);
        assert!((w(0.0) - want).abs() < 1e-15);
        for h in [0.01f32, 0.2, 1.0, 3.0] {
            let (c, _) = Quintic::consts(h, PI as f32);
            let got = c.adh as f64 * (h as f64) * (h as f64);
            assert!((got / want - 1.0).abs() < 1e-6, "h={h}: W(0)h² = {got}");
        }
        // the kernel's value next to 0 tends to W(0)
        let (wab, _, _) = Quintic::eval::<f32>(&c, 1e-12, 1e-6, 0.0);
        assert!((wab as f64 / want - 1.0).abs() < 1e-5);
    }

    #[test]
    fn gradient_is_the_derivative() {
        // eval against the f64 derivative of the formula (to f32 rounding, 1e-5 of the largest
        // gradient), and against central differences of its own W: step 1e-2 h, where the
        // truncation (~1e-4) and the f32 cancellation in W (~1e-4 near q = 0) stay below 1e-3
        // of the largest gradient.
        let h = 0.05f32;
        let (c, _) = Quintic::consts(h, PI as f32);
        let scale = dw(2.0 / 3.0, 1).abs() / (h as f64).powi(3);
        for i in 1..300 {
            let q = i as f64 * 0.01;
            let r = q * h as f64;
            let (dx, dz) = (0.6 * r, 0.8 * r);
            let (_, frx, frz) = Quintic::eval::<f32>(&c, (r * r) as f32, dx as f32, dz as f32);
            // fr = (dW/dr)/r · dr
            let dwdr = dw(q, 1) / (h as f64).powi(3);
            assert!((frx as f64 - dwdr / r * dx).abs() < 1e-5 * scale, "q={q}");
            assert!((frz as f64 - dwdr / r * dz).abs() < 1e-5 * scale, "q={q}");
            let eps = 1e-2 * h as f64;
            let wv = |r: f64| Quintic::eval::<f32>(&c, (r * r) as f32, r as f32, 0.0).0 as f64;
            let fd = (wv(r + eps) - wv(r - eps)) / (2.0 * eps);
            assert!((fd - dwdr).abs() < 1e-3 * scale, "q={q}: fd {fd} vs {dwdr}");
            // and the f64 formula's own derivative by differences
            let e = 1e-6;
            let fd64 = (w(q + e) - w(q - e)) / (2.0 * e);
            assert!((fd64 - dw(q, 1)).abs() < 1e-8, "q={q}");
        }
    }

    #[test]
    fn smooth_at_the_knots() {
        // At each knot, the polynomial that holds just below it and the one just above it
        // (q = 3: above is 0), both evaluated at the knot, agree in W, W′, W″ (and on up to
        // the fourth derivative: M6 is C⁴) ...
        for knot in [1.0, 2.0, 3.0] {
            for k in 0..5 {
                let below = dw_with(knot, k, |a| a >= knot);
                let above = dw_with(knot, k, |a| a > knot);
                assert!(
                    (below - above).abs() < 1e-12,
                    "W^({k}) at q={knot}: {below} vs {above}"
                );
            }
            // ... and the fifth derivative jumps (so the test can tell)
            let below = dw_with(knot, 5, |a| a >= knot);
            let above = dw_with(knot, 5, |a| a > knot);
            assert!((below - above).abs() > 1e-3, "W⁽⁵⁾ at q={knot}");
        }
        // the f32 kernel is continuous across them too
        let h = 1.0f32;
        let (c, _) = Quintic::consts(h, PI as f32);
        for knot in [1.0f32, 2.0, 3.0] {
            let v = |q: f32| Quintic::eval::<f32>(&c, q * q, q, 0.0);
            let (lo, hi) = (v(knot * (1.0 - 1e-6)), v(knot * (1.0 + 1e-6)));
            assert!(
                (lo.0 - hi.0).abs() < 1e-5 && (lo.1 - hi.1).abs() < 1e-4,
                "q={knot}"
            );
        }
    }

    #[test]
    fn zero_at_and_beyond_the_reach() {
        let h = 0.1f32;
        let (c, _) = Quintic::consts(h, PI as f32);
        assert_eq!(Quintic::SUPPORT, 3.0);
        assert!((c.reach2 - 9.0 * h * h).abs() < 1e-7);
        for q in [3.0f32, 3.0001, 3.5, 10.0] {
            let r = q * h;
            let (wab, frx, frz) = Quintic::eval::<f32>(&c, r * r, r, 0.0);
            assert_eq!((wab, frx, frz), (0.0, 0.0, 0.0), "q={q}");
        }
        // and it goes to zero continuously from below
        let r = 2.9999 * h;
        let (wab, frx, _) = Quintic::eval::<f32>(&c, r * r, r, 0.0);
        assert!(wab.abs() < 1e-12 && frx.abs() < 1e-10);
    }
}
