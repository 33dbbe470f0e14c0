//! `K`, the kind of the positions (`kind_XZ`): f32 or f64.
//!
//! Only the operations a Fortran expression of mixed kind performs are offered: widening an f32
//! operand (`from_f32`), rounding a result stored into an f32 variable (`to_f32`), and the four
//! operations in K. There is deliberately no fused multiply-add.

use legacy_format::FortranReal;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The position kind: `f32` (`kind_XZ= 4`) or `f64` (`kind_XZ= 8`).
pub trait Real:
    FortranReal
    + From<f32>
    + Copy
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// 4 or 8, as in `precision_kind.2D`.
    const KIND: u8;
    /// Exact widening of an f32 operand.
    #[inline(always)]
    fn from_f32(x: f32) -> Self {
        Self::from(x)
    }
    /// Assignment to an f32 variable (round to nearest even).
    fn to_f32(self) -> f32;
    /// Conversion of a double precision value (`real(x, kind_XZ)`).
    fn from_f64(x: f64) -> Self;
    /// `dble(x)` (exact: [`FortranReal`] widens into f64).
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self.into()
    }
    fn abs(self) -> Self;
    fn is_finite(self) -> bool;
    /// Raw bits, for the binary checkpoint.
    fn to_bits64(self) -> u64;
    fn from_bits64(b: u64) -> Self;
}

/// The same one-line conversions for both kinds: `$t` the kind, `$kind` its `kind_XZ`, `$bits`
/// the unsigned integer of its width.
macro_rules! impl_real {
    ($t:ty, $kind:literal, $bits:ty) => {
        impl Real for $t {
            const KIND: u8 = $kind;
            #[inline(always)]
            fn to_f32(self) -> f32 {
                self as f32
            }
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            fn to_bits64(self) -> u64 {
                u64::from(self.to_bits())
            }
            fn from_bits64(b: u64) -> Self {
                <$t>::from_bits(b as $bits)
            }
        }
    };
}

impl_real!(f32, 4, u32);
impl_real!(f64, 8, u64);

/// `x**n` for a run-time INTEGER `n`, as libgcc's `__powisf2` computes it (square and multiply).
#[inline]
pub fn powi_f32(x: f32, n: i32) -> f32 {
    let recip = n < 0;
    let mut m = n.unsigned_abs();
    let mut a = x;
    let mut r = if m % 2 == 1 { a } else { 1.0 };
    loop {
        m /= 2;
        if m == 0 {
            break;
        }
        a *= a;
        if m % 2 == 1 {
            r *= a;
        }
    }
    if recip {
        1.0 / r
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn powi_seven() {
        for k in 0..10000 {
            let x = 0.9f32 + k as f32 * 2.0e-5;
            assert_eq!(powi_f32(x, 7), (x * (x * x)) * ((x * x) * (x * x)));
        }
    }
}
