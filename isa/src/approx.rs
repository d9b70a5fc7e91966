//! `--approx-rcp-rsqrt`: an error model of approximate FPINV units (docs/traxsim.md).
//!
//! traxsim's FPINV family (`FPINV`, `FPINVSQRT`, `FPSQRT`, `div_s`) is exact by default, as
//! simtrax's: each returns the f32 result of the C expression (`1.0f / x`, `1.0f / sqrtf(x)`,
//! `sqrtf(x)`, `a / b`). Hardware reciprocal and square-root units are often approximate (x86's
//! `rcpps`/`rsqrtps` guarantee a relative error of 1.5·2⁻¹², GPUs' special-function units a
//! few ulps), and kernels that normalise or divide should be measured against such a unit
//! before it is built. This is an **error model, not a circuit**: the exact f32 result is
//! rounded to [`APPROX_BITS`] significant bits (round half away from zero on the magnitude), so
//! the relative error is at most 2⁻¹² + 2⁻²⁴ and the model is deterministic, monotonic and easy
//! to reproduce on the host (`trax_accuracy::variants::Fp` uses these functions). Zeros,
//! infinities and NaN pass through unchanged, so `1/±0 = ±∞` (which slab tests rely on) still
//! holds; subnormal results are rounded the same way on their bit pattern (coarser relative
//! error, as a flushing unit would have).

/// Significant bits an approximate unit delivers (x86 `rcpps`/`rsqrtps`: about 12).
pub const APPROX_BITS: u32 = 12;

/// Low mantissa bits the model clears (23 fraction bits, `APPROX_BITS − 1` kept).
const DROPPED: u32 = 24 - APPROX_BITS;

/// `v` rounded to [`APPROX_BITS`] significant bits; 0, ±∞ and NaN unchanged. The largest
/// finite values may round up to ∞ (overflow, as in any rounding).
#[inline]
pub fn round(v: f32) -> f32 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let b = v.to_bits();
    // Adding half of the dropped part carries into the kept mantissa (and the exponent when the
    // mantissa overflows, which is the correct rounded value); the sign bit is untouched.
    let r = (b + (1 << (DROPPED - 1))) & !((1 << DROPPED) - 1);
    f32::from_bits(r)
}

/// The approximate `FPINV`: `1/x` to [`APPROX_BITS`] bits.
#[inline]
pub fn rcp(x: f32) -> f32 {
    round(1.0 / x)
}

/// The approximate `FPINVSQRT`: `1/sqrt(x)` (two f32 operations, as the exact unit) to
/// [`APPROX_BITS`] bits.
#[inline]
pub fn rsqrt(x: f32) -> f32 {
    round(1.0 / x.sqrt())
}

/// The approximate `FPSQRT`.
#[inline]
pub fn sqrt(x: f32) -> f32 {
    round(x.sqrt())
}

/// The approximate `div_s`.
#[inline]
pub fn div(a: f32, b: f32) -> f32 {
    round(a / b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_error_is_bounded_over_whole_binades() {
        // Every f32 in [1, 4) (two binades, so both parities of the exponent for rsqrt) and a
        // sample of others: |approx − exact| / |exact| ≤ 2⁻¹² (rounding the f32 result) and
        // the rounded value really has at most 12 significant bits.
        let bound = 2f64.powi(-12) * (1.0 + 1e-9);
        let mut worst = 0f64;
        let check = |x: f32, worst: &mut f64| {
            let y = x.abs();
            for (a, e) in [(rcp(x), 1.0 / x), (rsqrt(y), 1.0 / y.sqrt()), (sqrt(y), y.sqrt()), (div(3.0, x), 3.0 / x)] {
                let rel = ((a as f64 - e as f64) / e as f64).abs();
                assert!(rel <= bound, "x = {x:e}: {a:e} against {e:e}, relative error {rel:e}");
                assert_eq!(a.to_bits() & ((1 << DROPPED) - 1), 0, "x = {x:e}: {a:e} keeps more than 12 bits");
                *worst = worst.max(rel);
            }
        };
        let (lo, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        for b in lo..hi {
            check(f32::from_bits(b), &mut worst);
        }
        // (normal inputs whose reciprocal is normal too)
        for b in (0x0080_0000u32..0x7e80_0000).step_by(9973) {
            check(f32::from_bits(b), &mut worst);
            check(-f32::from_bits(b), &mut worst);
        }
        // The bound is attained: the model is as coarse as documented, not better.
        assert!(worst > 0.99 * 2f64.powi(-12), "{worst:e}");
    }

    #[test]
    fn special_values_pass_through() {
        assert_eq!(rcp(0.0), f32::INFINITY);
        assert_eq!(rcp(-0.0), f32::NEG_INFINITY);
        assert_eq!(rcp(f32::INFINITY).to_bits(), 0.0f32.to_bits());
        assert_eq!(rcp(f32::NEG_INFINITY).to_bits(), (-0.0f32).to_bits());
        assert!(rcp(f32::NAN).is_nan() && rsqrt(-1.0).is_nan() && sqrt(-1.0).is_nan());
        assert_eq!(rsqrt(0.0), f32::INFINITY);
        assert_eq!(sqrt(0.0), 0.0);
        assert_eq!(sqrt(f32::INFINITY), f32::INFINITY);
        // Exactly representable results stay exact (powers of two, small integers).
        assert_eq!((rcp(4.0), rsqrt(16.0), sqrt(9.0), div(6.0, 3.0)), (0.25, 0.25, 3.0, 2.0));
        // The largest finite value rounds up to infinity.
        assert_eq!(round(f32::MAX), f32::INFINITY);
        assert_eq!(round(-f32::MAX), f32::NEG_INFINITY);
    }
}
