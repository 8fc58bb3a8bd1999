//! sin t and cos t together in plain arithmetic, so that a loop over many t vectorises.
//!
//! The station wave factors (E0, E1 at every station, per component: `loads::StationWaves`)
//! need one sine and cosine per station wherever |k d| ≥ 1; through the C library's `sincos`,
//! a call per station that no loop can vectorise, they were the largest part of building the
//! tables. This is the Cephes `sin`/`cos` (S. L. Moshier, *Methods and Programs for
//! Mathematical Functions*, 1989; `sin.c`), with its reduction constants and polynomials:
//!
//! - t = j π/2 + r, j the nearest integer to t·2/π, |r| ≤ π/4, with π/2 = P1 + P2 + P3 split
//!   so that j·P1 and j·P2 are exact for |j| < 2³⁰ (their significands have 23 and 21
//!   bits), hence r loses no digits to the reduction for |t| < [`REDUCTION_LIMIT`]
//!   (Cephes's own limit is 1.07e9);
//! - sin r = r + r³ S(r²), cos r = 1 − r²/2 + r⁴ C(r²), S and C of degree 5 (Cephes's
//!   `sincof`, `coscof`), documented there at a peak relative error of 2.2e-16 over
//!   ±1.07e9 (about one ulp);
//! - the quadrant j mod 4 picks the pair and the signs; the sign of t is applied last, so
//!   sin(−t) = −sin t and cos(−t) = cos t to the bit (E(−k) = conj E(k) relies on it).
//!
//! No fused multiply-add and no branch: the baseline and the AVX2 + FMA builds of a loop
//! compute the same bits (Rust never contracts a·b + c), and a lane's result does not
//! depend on its neighbours. The tests compare it with the C library for |t| from 0.01 to
//! 10⁶: at most 2 ulp apart (glibc's own error is under one ulp). Near the zeros of sin
//! or cos the reduction's absolute error, about |j|·2⁻⁵³·P3 < 1e-22 here, shows as a
//! relative one, so there the bound is absolute: within 2⁻⁵² (one ulp of 1) of the C
//! library, which is what the phasor e^{−it}, of modulus one, carries into E0 and E1.

/// The |t| up to which [`sin_cos`] is used: well below 2³⁰·π/2 ≈ 1.7e9, where j·P1 stops
/// being exact; beyond it callers use the C library.
pub const REDUCTION_LIMIT: f64 = 1.0e8;

// Cephes sin.c's DP1..DP3 doubled: π/2 = P1 + P2 + P3 to about 100 bits, as bits (P1 and
// P2 end in zeros: 23 and 21 significant bits).
const P1: f64 = f64::from_bits(0x3FF9_21FB_4000_0000); // 1.5707962512969970703125
const P2: f64 = f64::from_bits(0x3E74_442D_0000_0000); // 7.5497894158615963534e-8
const P3: f64 = f64::from_bits(0x3CF8_4698_98CC_5170); // 5.3903028581581190529e-15

// 1.5 · 2⁵²: adding it rounds a value below 2⁵¹ to an integer, held in the low mantissa bits.
const ROUND: f64 = 6_755_399_441_055_744.0;
// Cephes's digits as printed in sin.c (sincof, coscof), so they can be checked against it.
#[allow(clippy::excessive_precision)]
const SIN: [f64; 6] = [
    1.589_623_015_765_465_680_60e-10,
    -2.505_074_776_285_780_728_66e-8,
    2.755_731_362_138_572_452_13e-6,
    -1.984_126_982_958_953_859_96e-4,
    8.333_333_333_322_118_588_78e-3,
    -1.666_666_666_666_663_072_95e-1,
];
#[allow(clippy::excessive_precision)]
const COS: [f64; 6] = [
    -1.135_853_652_138_768_173_00e-11,
    2.087_570_084_197_473_167_78e-9,
    -2.755_731_417_929_673_881_12e-7,
    2.480_158_728_885_170_453_48e-5,
    -1.388_888_888_887_305_641_16e-3,
    4.166_666_666_666_659_292_18e-2,
];

/// (sin t, cos t) for |t| < [`REDUCTION_LIMIT`] (beyond it, a value in [−1, 1] of no
/// accuracy: the caller checks); `#[inline(always)]` so that the loops calling it vectorise.
#[inline(always)]
pub fn sin_cos(t: f64) -> (f64, f64) {
    let a = t.abs();
    let shifted = a * std::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = shifted.to_bits();
    let j = shifted - ROUND;
    let r = ((a - j * P1) - j * P2) - j * P3;
    let rr = r * r;
    let poly = |c: &[f64; 6]| {
        let mut acc = c[0];
        for &ci in &c[1..] {
            acc = acc * rr + ci;
        }
        acc
    };
    let s = r + r * rr * poly(&SIN);
    let c = (1.0 - 0.5 * rr) + rr * rr * poly(&COS);
    let (sv, cv) = if quadrant & 1 == 0 { (s, c) } else { (c, s) };
    // sin: negative in quadrants 2 and 3, then odd in t; cos: negative in quadrants 1 and 2.
    let sin_sign = (((quadrant >> 1) & 1) << 63) ^ (t.to_bits() & (1 << 63));
    let cos_sign = ((quadrant.wrapping_add(1) >> 1) & 1) << 63;
    (
        f64::from_bits(sv.to_bits() ^ sin_sign),
        f64::from_bits(cv.to_bits() ^ cos_sign),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How many doubles lie between a and b (same sign; 0 when equal).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// The largest distance from the C library over `ts`, in ulp where the value is at
    /// least 2⁻¹⁰ and in units of 2⁻⁵² (one ulp of 1) where it is smaller, and its t.
    fn worst_against_libm(ts: impl Iterator<Item = f64>) -> (u64, f64) {
        let distance = |a: f64, b: f64| {
            if b.abs() >= 2f64.powi(-10) {
                ulps(a, b)
            } else {
                ((a - b).abs() / f64::EPSILON).ceil() as u64
            }
        };
        let mut worst = (0, 0.0);
        for t in ts {
            let (s, c) = sin_cos(t);
            let (ls, lc) = t.sin_cos();
            let d = distance(s, ls).max(distance(c, lc));
            if d > worst.0 {
                worst = (d, t);
            }
        }
        worst
    }

    #[test]
    fn agrees_with_the_c_library_within_two_ulp_from_1e_minus_2_to_1e6() {
        let mut rng = crate::test_rng::SplitMix(0x51c0);
        for decade in -2..7 {
            let scale = 10f64.powi(decade);
            let ts = (0..20_000).map(|_| (2.0 * rng.uniform() - 1.0) * scale);
            let (d, t) = worst_against_libm(ts);
            assert!(d <= 2, "{d} ulp at t = {t:e}");
        }
    }

    #[test]
    fn agrees_near_the_quadrant_boundaries_and_the_zeros() {
        // Multiples of π/4, where the quadrant and the polynomial change, and where sin or
        // cos is small (the reduction's accuracy shows there: within one ulp of 1).
        let ts = (-4000..4000).flat_map(|n| {
            let x = n as f64 * std::f64::consts::FRAC_PI_4;
            [x, x.next_up(), x.next_down(), x + 1e-9, x - 1e-9]
        });
        let (d, t) = worst_against_libm(ts);
        assert!(d <= 2, "{d} ulp (or units of 2⁻⁵²) at t = {t:e}");
    }

    #[test]
    fn the_reduction_constants_sum_to_half_pi() {
        assert_eq!(P1, 1.570_796_251_296_997);
        assert_eq!((P1 + P2) + P3, std::f64::consts::FRAC_PI_2);
        // j·P1 exact up to the limit: P1's significand ends in 30 zero bits.
        assert!(P1.to_bits().trailing_zeros() >= 30);
        assert!(REDUCTION_LIMIT * std::f64::consts::FRAC_2_PI < 2f64.powi(30));
    }

    #[test]
    fn is_odd_and_even_to_the_bit() {
        let mut rng = crate::test_rng::SplitMix(7);
        for _ in 0..10_000 {
            let t = (rng.uniform() - 0.5) * 2e3;
            let (s, c) = sin_cos(t);
            let (ms, mc) = sin_cos(-t);
            assert_eq!(ms.to_bits(), (-s).to_bits());
            assert_eq!(mc.to_bits(), c.to_bits());
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
    }
}
