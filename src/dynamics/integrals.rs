//! Closed-form integrals of e^{−iks} over a segment, accurate as k → 0.
//!
//! Everything the wave integrals (Lavis, Bartholomew & Jones 1972 Eqs. A4–A6) and the sectional-load integrator
//! (Lavis, Bartholomew & Jones 1972 Eqs. 18–28) need reduces to
//! F0(s) = ∫_{s0}^{s} e^{−ikσ} dσ and F1(s) = ∫_{s0}^{s} (s − σ) e^{−ikσ} dσ,
//! written with the exponential-integrator functions φ1(z) = (e^z − 1)/z and
//! φ2(z) = (e^z − 1 − z)/z², z = −ik(s − s0), whose Taylor series replace the cancelling
//! closed forms near z = 0. The seed's piecewise forms (separate k_x = 0, k_y = 0 cases)
//! are the limits of these; nothing here branches on k = 0 exactly.

use super::trig;
use num_complex::Complex64;

/// φ1(z) = (e^z − 1)/z.
pub fn phi1(z: Complex64) -> Complex64 {
    if z.norm() < 1.0 {
        series(z, 1)
    } else {
        (z.exp() - 1.0) / z
    }
}

/// φ2(z) = (e^z − 1 − z)/z².
pub fn phi2(z: Complex64) -> Complex64 {
    if z.norm() < 1.0 {
        series(z, 2)
    } else {
        (z.exp() - 1.0 - z) / (z * z)
    }
}

/// Σ_{n≥0} zⁿ/(n+p)!: φ_p for |z| < 1; 22 terms leave < 1e-21 of the sum.
fn series(z: Complex64, p: u32) -> Complex64 {
    let mut fact = 1.0;
    for i in 1..=p {
        fact *= i as f64;
    }
    let mut term = Complex64::new(1.0 / fact, 0.0);
    let mut sum = term;
    for n in 1..22 {
        term = term * z / (n + p) as f64;
        sum += term;
    }
    sum
}

/// (φ1(z), φ2(z)) for z = −it, together, in real arithmetic. With u = t²,
/// φ1 = A(u) − i t B(u) and φ2 = B(u) − i t C(u), where A = Σ (−u)ᵐ/(2m+1)! = sin t / t,
/// B = Σ (−u)ᵐ/(2m+2)! = (1 − cos t)/t² and C = Σ (−u)ᵐ/(2m+3)! = (t − sin t)/t³.
///
/// For |t| < 1 the three series run to a fixed 11 terms by Horner's rule: the first term
/// left out is below u¹¹/23! < 4e-23, against A ≥ 0.84, B ≥ 0.45, C ≥ 0.158 — under 3e-22 of
/// each sum, far below one ulp — and the alternating terms decrease, so Horner loses no
/// digits. From |t| = 1 on, the closed forms: one sin/cos pair, whose cancellation
/// (t − sin t at t = 1) costs at most a factor 1/C(1) ≈ 6.3 in relative accuracy.
pub fn phi12_imag(t: f64) -> (Complex64, Complex64) {
    if t.abs() < 1.0 {
        phi12_series(t)
    } else {
        let (sin, cos) = t.sin_cos();
        phi12_closed(t, sin, cos)
    }
}

/// [`phi12_imag`] for |t| < [`trig::REDUCTION_LIMIT`] without a branch, so that a loop over
/// t vectorises: both forms, then the one `phi12_imag` takes. The series' bits are
/// `phi12_imag`'s; the closed forms take sin t and cos t from [`trig::sin_cos`] (within
/// 2 ulp of the C library's), so they may differ from `phi12_imag`'s by a few ulp. Only
/// the station tables use it (`loads::StationWaves`): the motions keep the C library's
/// sine, since the slam simulations that start from them amplify an ulp of their input to
/// 1e-11 of their output (adaptive steps).
#[inline(always)]
pub fn phi12_imag_unbranched(t: f64) -> (Complex64, Complex64) {
    let series = phi12_series(t);
    let (sin, cos) = trig::sin_cos(t);
    let closed = phi12_closed(t, sin, cos);
    if t.abs() < 1.0 {
        series
    } else {
        closed
    }
}

/// [`phi12_imag`]'s series, for |t| < 1.
#[inline(always)]
fn phi12_series(t: f64) -> (Complex64, Complex64) {
    let u = t * t;
    // 1/(n)! for n = 1..=23, the coefficients of A (odd n), B and C.
    const INV_FACT: [f64; 24] = {
        let mut f = [1.0; 24];
        let mut n = 1;
        while n < 24 {
            f[n] = f[n - 1] / n as f64;
            n += 1;
        }
        f
    };
    let horner = |first: usize| {
        let mut acc = 0.0;
        let mut m = 11;
        while m > 0 {
            m -= 1;
            acc = INV_FACT[2 * m + first] - u * acc;
        }
        acc
    };
    let (a, b, c) = (horner(1), horner(2), horner(3));
    (Complex64::new(a, -t * b), Complex64::new(b, -t * c))
}

/// [`phi12_imag`]'s closed forms, for |t| ≥ 1, given sin t and cos t.
#[inline(always)]
fn phi12_closed(t: f64, sin: f64, cos: f64) -> (Complex64, Complex64) {
    let it = 1.0 / t;
    let p1 = Complex64::new(sin * it, (cos - 1.0) * it);
    let p2 = Complex64::new((1.0 - cos) * it * it, (sin - t) * it * it);
    (p1, p2)
}

/// (F0, F1) = (∫_{s0}^{s} e^{−ikσ} dσ, ∫_{s0}^{s} (s − σ) e^{−ikσ} dσ), given the phase
/// factor e^{−iks0} (computed once per segment start).
pub fn f01_from(phase0: Complex64, k: f64, d: f64) -> (Complex64, Complex64) {
    f01_of(phase0, d, phi12_imag(k * d))
}

/// [`f01_from`] given (φ1, φ2) of z = −ikd ([`phi12_imag`] or, in a loop that vectorises,
/// [`phi12_imag_unbranched`]).
#[inline(always)]
pub fn f01_of(
    phase0: Complex64,
    d: f64,
    (p1, p2): (Complex64, Complex64),
) -> (Complex64, Complex64) {
    (phase0 * d * p1, phase0 * d * d * p2)
}

/// ∫_{s0}^{s} e^{−ikσ} dσ.
pub fn f0(k: f64, s0: f64, s: f64) -> Complex64 {
    f01(k, s0, s).0
}

/// ∫_{s0}^{s} (s − σ) e^{−ikσ} dσ.
pub fn f1(k: f64, s0: f64, s: f64) -> Complex64 {
    f01(k, s0, s).1
}

/// (F0, F1) over [s0, s] together: one phase and one [`phi12_imag`].
pub fn f01(k: f64, s0: f64, s: f64) -> (Complex64, Complex64) {
    f01_from(Complex64::from_polar(1.0, -k * s0), k, s - s0)
}

/// ∫_{s0}^{s1} σ e^{−ikσ} dσ = s1·F0 − F1.
pub fn first_moment(k: f64, s0: f64, s1: f64) -> Complex64 {
    let (e0, e1) = f01(k, s0, s1);
    e0 * s1 - e1
}

/// The planform integrals of e^{−i(k_x x + k_y y)} over [x0, x1] × [y0, y1]:
/// I1 = ∫∫ e dA, I2 = ∫∫ x e dA, I3 = ∫∫ y e dA (Lavis, Bartholomew & Jones 1972 Eqs. A4–A6, there for a
/// planform centred in y; here for any rectangle in c.g. axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveIntegrals {
    /// I1 = ∫∫ e dA, m².
    pub i1: Complex64,
    /// I2 = ∫∫ x e dA, m³.
    pub i2: Complex64,
    /// I3 = ∫∫ y e dA, m³.
    pub i3: Complex64,
    /// The separated factors: X0 = ∫ e^{−ik_x x} dx, m.
    pub x0: Complex64,
    /// Y0 = ∫ e^{−ik_y y} dy, m.
    pub y0: Complex64,
    /// Y1 = ∫ y e^{−ik_y y} dy, m².
    pub y1: Complex64,
    /// e^{−kT}: the surface motion felt at depth T (1 on cushion).
    pub attenuation: f64,
}

impl WaveIntegrals {
    /// The integrals over the rectangle x ∈ [x.0, x.1], y ∈ [y.0, y.1] (m, c.g. axes) of a
    /// component of wavenumber (kx, ky) rad/m; attenuation 1.
    pub fn new(kx: f64, ky: f64, x: (f64, f64), y: (f64, f64)) -> Self {
        let (x0, fx1) = f01(kx, x.0, x.1);
        let x1 = x0 * x.1 - fx1;
        let (y0, fy1) = f01(ky, y.0, y.1);
        let y1 = y0 * y.1 - fy1;
        WaveIntegrals {
            i1: x0 * y0,
            i2: x1 * y0,
            i3: x0 * y1,
            x0,
            y0,
            y1,
            attenuation: 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn brute(kx: f64, ky: f64, x: (f64, f64), y: (f64, f64), px: i32, py: i32) -> Complex64 {
        // Gauss–Legendre-free check: composite Simpson with many panels on a smooth integrand.
        let n = 2000;
        let hx = (x.1 - x.0) / n as f64;
        let hy = (y.1 - y.0) / n as f64;
        let w = |i: usize| {
            if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            }
        };
        let mut s = Complex64::new(0.0, 0.0);
        for i in 0..=n {
            let xi = x.0 + i as f64 * hx;
            let mut row = Complex64::new(0.0, 0.0);
            for j in 0..=n {
                let yj = y.0 + j as f64 * hy;
                row +=
                    Complex64::from_polar(w(j) * xi.powi(px) * yj.powi(py), -(kx * xi + ky * yj));
            }
            s += row * w(i);
        }
        s * hx * hy / 9.0
    }

    #[test]
    fn limits_of_lavis_bartholomew_jones_1972_eqs_a4_to_a6() {
        // k → 0: I1 → A_B, I2 → B (m − ½) L², I3 → 0 for a planform centred in y.
        let (l, b, m) = (25.0, 12.8, 0.56);
        let x = (-(1.0 - m) * l, m * l);
        let y = (-b / 2.0, b / 2.0);
        for k in [0.0, 1e-12, 1e-8] {
            let w = WaveIntegrals::new(k, k, x, y);
            assert!((w.i1.re - b * l).abs() < 1e-9 * b * l);
            assert!((w.i2.re - b * (m - 0.5) * l * l).abs() < 1e-9 * b * l * l);
            // I3 vanishes linearly: Y1 = −i k_y B³/12 + O(k³) for a centred beam, X0 → L.
            let first_order = Complex64::new(0.0, -k * b.powi(3) * l / 12.0);
            assert!((w.i3 - first_order).norm() <= 1e-6 * first_order.norm() + 1e-12 * b * b * l);
        }
    }

    #[test]
    fn closed_form_beam_seas_matches_seed() {
        // k_x = 0: I1 = (2L/k_y) sin(k_y B/2) (Lavis, Bartholomew & Jones 1972 A4, second case).
        let (l, b, ky) = (25.0, 12.8, 0.37);
        let w = WaveIntegrals::new(0.0, ky, (-12.0, 13.0), (-b / 2.0, b / 2.0));
        let expect = 2.0 * l / ky * (ky * b / 2.0).sin();
        assert!((w.i1.re - expect).abs() < 1e-12 * expect.abs());
        assert!(w.i1.im.abs() < 1e-12 * expect.abs());
    }

    proptest! {
        #![proptest_config(crate::proptest_config::config(12))]
        #[test]
        fn match_brute_force_quadrature(kx in -1.5f64..1.5, ky in -1.5f64..1.5, xa in -15.0f64..-5.0, xf in 5.0f64..15.0, ya in -7.0f64..-3.0, ys in 3.0f64..7.0) {
            let w = WaveIntegrals::new(kx, ky, (xa, xf), (ya, ys));
            let scale = (xf - xa) * (ys - ya) * 15.0;
            for (got, px, py) in [(w.i1, 0, 0), (w.i2, 1, 0), (w.i3, 0, 1)] {
                let b = brute(kx, ky, (xa, xf), (ya, ys), px, py);
                prop_assert!((got - b).norm() < 1e-8 * scale, "{got} vs {b}");
            }
        }
    }

    #[test]
    fn paired_phi_functions_match_the_single_ones() {
        for t in [0.0, 1e-9, 0.3, 0.999, 1.0, 1.001, 7.5, -2.0, -0.4] {
            let z = Complex64::new(0.0, -t);
            let (p1, p2) = phi12_imag(t);
            assert!(
                (p1 - phi1(z)).norm() <= 4e-16 * phi1(z).norm().max(1.0),
                "φ1 at {t}"
            );
            assert!(
                (p2 - phi2(z)).norm() <= 4e-16 * phi2(z).norm().max(1.0),
                "φ2 at {t}"
            );
        }
    }

    #[test]
    fn series_and_closed_form_agree_at_the_switch() {
        for z in [
            Complex64::new(0.0, 0.999_999),
            Complex64::new(0.0, 1.000_001),
        ] {
            let a = series(z, 2);
            let b = (z.exp() - 1.0 - z) / (z * z);
            assert!((a - b).norm() < 1e-14);
        }
    }
}
