//! Maximax shock response spectrum of a half-sine force pulse on a single-degree-of-freedom
//! oscillator, as used by Lavis & Bartholomew 1975 (J. Hydronautics, "Rational dynamic loads
//! analysis for ACV…", §E) to amplify each hull mode's static response to a slam pulse of
//! τ = 0.09 s. The undamped closed form (primary and residual maxima) is the one tabulated in
//! Harris' *Shock and Vibration Handbook* (chapter on the response of linear systems to pulses).
//!
//! The oscillator is `x'' + 2ζω x' + ω² x = ω² x_static · sin(π t / τ)` for `0 ≤ t ≤ τ`, free
//! afterwards, from rest. The amplification is `max_t |x(t)| / x_static` over all time; being a
//! ratio of like quantities it carries no sign convention of its own — it multiplies the static
//! modal loads of [`crate::slam::modes`] whatever their sign.

use super::SlamError;
use std::f64::consts::PI;

/// Maximax amplification `max |x| / x_static` of an undamped oscillator of natural period `T`
/// under a half-sine force pulse of duration `τ`, as a function of `tau_over_period = τ / T`.
///
/// The larger of the primary (during the pulse) and residual (free vibration after it) maxima.
/// About 1.768 at τ/T ≈ 0.81; → 4 τ/T for short pulses (impulsive regime, where only the
/// impulse `2 F₀ τ / π` matters); → 1 + T/(2τ) for long pulses (quasi-static); never above 2.
///
/// # Errors
/// [`SlamError::InvalidPulseRatio`] unless `tau_over_period` is positive and finite.
pub fn half_sine_amplification(tau_over_period: f64) -> Result<f64, SlamError> {
    check_ratio(tau_over_period)?;
    let r = tau_over_period;
    Ok(primary_undamped(r).max(residual_undamped(r)))
}

/// Maximax amplification of a damped oscillator (damping ratio `zeta`, `0 ≤ ζ < 1`) under the
/// same half-sine pulse; equals [`half_sine_amplification`] at `ζ = 0`.
///
/// Uses the exact piecewise solution (forced during the pulse, free afterwards), locates the
/// extrema during the pulse by bracketing sign changes of the velocity on a grid of 1/512 of the
/// shorter of the natural and forcing periods and bisecting, and takes the first extremum after
/// the pulse (later ones only decay). Cost grows in proportion to τ/T.
///
/// # Errors
/// [`SlamError::InvalidPulseRatio`] for a non-positive or non-finite ratio,
/// [`SlamError::InvalidDamping`] unless `0 ≤ ζ < 1`.
pub fn half_sine_amplification_damped(tau_over_period: f64, zeta: f64) -> Result<f64, SlamError> {
    check_ratio(tau_over_period)?;
    if !(zeta.is_finite() && (0.0..1.0).contains(&zeta)) {
        return Err(SlamError::InvalidDamping { value: zeta });
    }
    let pulse = ForcedPhase::new(tau_over_period, zeta);
    let tau = tau_over_period;
    // Time unit is the natural period, so ω = 2π.
    let shortest_period = (2.0 * tau).min(1.0);
    let n = ((tau / (shortest_period / 512.0)).ceil() as usize).max(64);
    let h = tau / n as f64;

    let mut peak = 0.0_f64;
    let (mut t_prev, mut v_prev) = (0.0_f64, 0.0_f64);
    for i in 1..=n {
        let t = if i == n { tau } else { i as f64 * h };
        let (x, v) = pulse.state(t);
        peak = peak.max(x.abs());
        if v_prev != 0.0 && v.signum() != v_prev.signum() {
            let t_ext = bisect_velocity_zero(&pulse, t_prev, t, v_prev);
            peak = peak.max(pulse.state(t_ext).0.abs());
        }
        if v != 0.0 {
            v_prev = v;
            t_prev = t;
        }
    }

    let (x_end, v_end) = pulse.state(tau);
    Ok(peak.max(free_phase_peak(x_end, v_end, zeta)))
}

fn check_ratio(r: f64) -> Result<(), SlamError> {
    if r.is_finite() && r > 0.0 {
        Ok(())
    } else {
        Err(SlamError::InvalidPulseRatio { value: r })
    }
}

/// sin(x)/x, exact at 0; lets the closed forms pass through τ/T = 1/2 without 0/0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        // Series to x⁴: the x⁶ term is below 1e-24 here.
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        x.sin() / x
    }
}

/// Residual (after-pulse) amplitude, Harris: |4r cos(πr) / (1 − 4r²)|, r = τ/T. Rewritten with
/// ε = 1/2 − r as (2r/(1+2r))·π·sinc(πε) since numerator and denominator both vanish at r = 1/2.
fn residual_undamped(r: f64) -> f64 {
    let eps = 0.5 - r;
    (2.0 * r / (1.0 + 2.0 * r) * PI * sinc(PI * eps)).abs()
}

/// Primary (during-pulse) maximum. With ρ = Ω/ω = T/(2τ), the velocity vanishes inside the pulse
/// at ωt = 2πn/(1+ρ), where x = sin(2πnρ/(1+ρ))/(1−ρ), for n = 1 … ⌊r + 1/2⌋ (only when r > 1/2;
/// for shorter pulses |x| rises monotonically to the end of the pulse, which the residual
/// amplitude bounds). With δ = 1 − ρ, sin(2πnρ/(1+ρ)) = ±sin(nπδ/(1+ρ)), so the value is
/// (nπ/(1+ρ))·|sinc(nπδ/(1+ρ))|, smooth through r = 1/2 (δ = 0, value π/2).
fn primary_undamped(r: f64) -> f64 {
    if r < 0.5 {
        return 0.0;
    }
    let rho = 0.5 / r;
    let delta = 1.0 - rho;
    let n_max = (r + 0.5).floor().max(1.0);
    let value = |n: f64| n * PI / (1.0 + rho) * sinc(n * PI * delta / (1.0 + rho)).abs();
    // The largest sine is at the argument nearest π/2: n ≈ (2r + 1)/4.
    let n_star = (2.0 * r + 1.0) / 4.0;
    [n_star.floor(), n_star.ceil()]
        .into_iter()
        .map(|n| n.clamp(1.0, n_max))
        .map(value)
        .fold(0.0, f64::max)
}

/// Exact solution from rest during the pulse, time in natural periods (ω = 2π), x in x_static.
struct ForcedPhase {
    omega: f64,
    big_omega: f64,
    rho: f64,
    kind: PhaseKind,
}

enum PhaseKind {
    /// Written so that the resonant case ρ = 1 is not a 0/0.
    Undamped,
    /// Steady-state part Im(H e^{iΩt}) plus the transient that starts the motion from rest.
    Damped {
        zeta: f64,
        omega_d: f64,
        h_re: f64,
        h_im: f64,
        a: f64,
        b: f64,
    },
}

impl ForcedPhase {
    fn new(tau: f64, zeta: f64) -> Self {
        let omega = 2.0 * PI;
        let big_omega = PI / tau;
        let rho = big_omega / omega;
        // Below 1e-12 the damping changes nothing measurable over a pulse, but H = 1/(2iζ) at
        // resonance would cost digits (and overflow for subnormal ζ).
        let kind = if zeta < 1e-12 {
            PhaseKind::Undamped
        } else {
            let re = 1.0 - rho * rho;
            let im = 2.0 * zeta * rho;
            let d = re * re + im * im;
            let (h_re, h_im) = (re / d, -im / d);
            let omega_d = omega * (1.0 - zeta * zeta).sqrt();
            let a = -h_im;
            let b = (-big_omega * h_re + zeta * omega * a) / omega_d;
            PhaseKind::Damped {
                zeta,
                omega_d,
                h_re,
                h_im,
                a,
                b,
            }
        };
        Self {
            omega,
            big_omega,
            rho,
            kind,
        }
    }

    fn state(&self, t: f64) -> (f64, f64) {
        let (w, wf, rho) = (self.omega, self.big_omega, self.rho);
        match self.kind {
            PhaseKind::Undamped => {
                // x = (sin Ωt − ρ sin ωt)/(1 − ρ²) regrouped via sum-to-product identities.
                let s = sinc(w * (rho - 1.0) * t / 2.0);
                let half_sum = (wf + w) * t / 2.0;
                let x = (-w * t * half_sum.cos() * s + (w * t).sin()) / (1.0 + rho);
                let v = w * w * rho * t * half_sum.sin() * s / (1.0 + rho);
                (x, v)
            }
            PhaseKind::Damped {
                zeta,
                omega_d,
                h_re,
                h_im,
                a,
                b,
            } => {
                let (sf, cf) = (wf * t).sin_cos();
                let (sd, cd) = (omega_d * t).sin_cos();
                let e = (-zeta * w * t).exp();
                let x = h_re * sf + h_im * cf + e * (a * cd + b * sd);
                let v = wf * (h_re * cf - h_im * sf)
                    + e * ((omega_d * b - zeta * w * a) * cd - (zeta * w * b + omega_d * a) * sd);
                (x, v)
            }
        }
    }
}

fn bisect_velocity_zero(pulse: &ForcedPhase, mut lo: f64, mut hi: f64, v_lo: f64) -> f64 {
    let sign_lo = v_lo.signum();
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if pulse.state(mid).1.signum() == sign_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Largest |x| of the free (damped) vibration starting from (x0, v0): successive extrema decay,
/// so only the start and the first extremum can be the largest.
fn free_phase_peak(x0: f64, v0: f64, zeta: f64) -> f64 {
    let w = 2.0 * PI;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let a = x0;
    let b = (v0 + zeta * w * x0) / wd;
    // x'(θ) ∝ c1 cos θ − c2 sin θ = R cos(θ + ψ), θ = ω_d t.
    let c1 = v0;
    let c2 = zeta * w * b + wd * a;
    let psi = c2.atan2(c1);
    let theta = (0.5 * PI - psi).rem_euclid(PI);
    let t = theta / wd;
    let x1 = (-zeta * w * t).exp() * (a * theta.cos() + b * theta.sin());
    x0.abs().max(x1.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Independent check: RK4 on the ODE itself with a fixed step, the pulse end on a step
    /// boundary, peaks refined by a parabola through the three samples around each maximum.
    fn rk4_maximax(tau: f64, zeta: f64) -> f64 {
        let w = 2.0 * PI;
        let accel = |t: f64, x: f64, v: f64| {
            let p = if t <= tau { (PI * t / tau).sin() } else { 0.0 };
            w * w * (p - x) - 2.0 * zeta * w * v
        };
        let h0 = tau.min(1.0) / 4000.0;
        let n_pulse = (tau / h0).ceil() as usize;
        let h = tau / n_pulse as f64;
        let n_total = n_pulse + (3.0 / h).ceil() as usize;
        let (mut x, mut v) = (0.0_f64, 0.0_f64);
        let mut hist = [0.0_f64; 3];
        let mut peak = 0.0_f64;
        for i in 0..n_total {
            // τ is a step boundary, so no step straddles the kink of the forcing.
            let t = i as f64 * h;
            let f = accel;
            let k1x = v;
            let k1v = f(t, x, v);
            let k2x = v + 0.5 * h * k1v;
            let k2v = f(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
            let k3x = v + 0.5 * h * k2v;
            let k3v = f(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
            let k4x = v + h * k3v;
            let k4v = f(t + h, x + h * k3x, v + h * k3v);
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            hist = [hist[1], hist[2], x.abs()];
            peak = peak.max(x.abs());
            if i >= 2 && hist[1] >= hist[0] && hist[1] >= hist[2] {
                let denom = hist[0] - 2.0 * hist[1] + hist[2];
                if denom < 0.0 {
                    let d = 0.5 * (hist[0] - hist[2]) / denom;
                    peak = peak.max(hist[1] - 0.25 * (hist[0] - hist[2]) * d);
                }
            }
        }
        peak
    }

    const RATIOS: [f64; 12] = [0.05, 0.1, 0.2, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0];

    #[test]
    fn closed_form_matches_independent_rk4() {
        for r in RATIOS {
            let closed = half_sine_amplification(r).unwrap();
            let rk4 = rk4_maximax(r, 0.0);
            assert!(
                ((closed - rk4) / closed).abs() < 1e-7,
                "r={r}: closed {closed} rk4 {rk4}"
            );
        }
    }

    #[test]
    fn damped_solver_matches_closed_form_at_zero_damping() {
        let mut r = 0.01;
        while r < 8.0 {
            let a = half_sine_amplification(r).unwrap();
            let d = half_sine_amplification_damped(r, 0.0).unwrap();
            assert!(((a - d) / a).abs() < 1e-11, "r={r}: {a} vs {d}");
            r *= 1.037;
        }
        for r in [0.5, 0.5 + 1e-9, 0.5 - 1e-9, 1.5, 2.5] {
            let a = half_sine_amplification(r).unwrap();
            let d = half_sine_amplification_damped(r, 0.0).unwrap();
            assert!(((a - d) / a).abs() < 1e-11, "r={r}: {a} vs {d}");
        }
    }

    #[test]
    fn damped_solver_matches_rk4() {
        for zeta in [0.02, 0.1, 0.3] {
            for r in RATIOS {
                let d = half_sine_amplification_damped(r, zeta).unwrap();
                let rk4 = rk4_maximax(r, zeta);
                assert!(((d - rk4) / d).abs() < 1e-7, "r={r} ζ={zeta}: {d} vs {rk4}");
            }
        }
    }

    #[test]
    fn damping_reduces_amplification() {
        for r in RATIOS {
            let a0 = half_sine_amplification(r).unwrap();
            let a1 = half_sine_amplification_damped(r, 0.05).unwrap();
            let a2 = half_sine_amplification_damped(r, 0.2).unwrap();
            assert!(a2 < a1 && a1 < a0, "r={r}: {a0} {a1} {a2}");
        }
    }

    #[test]
    fn exact_values_at_special_ratios() {
        // τ/T = 1/2: resonance for the whole pulse, x(τ) = π/2 = residual amplitude.
        assert!((half_sine_amplification(0.5).unwrap() - PI / 2.0).abs() < 1e-15);
        // τ/T = 1: sin(2π/3)/(1/2) = √3.
        assert!((half_sine_amplification(1.0).unwrap() - 3f64.sqrt()).abs() < 1e-14);
        // τ/T = 1.5: ρ = 1/3, the n = 1 extremum has sin(π/2) = 1, so 1/(1 − ρ) = 1.5.
        assert!((half_sine_amplification(1.5).unwrap() - 1.5).abs() < 1e-14);
        // Continuity through τ/T = 1/2 (the 0/0 point of both textbook formulas).
        let a = half_sine_amplification(0.5 - 1e-10).unwrap();
        let b = half_sine_amplification(0.5 + 1e-10).unwrap();
        assert!((a - b).abs() < 1e-9 && (a - PI / 2.0).abs() < 1e-9);
    }

    #[test]
    fn peak_of_spectrum_near_0_8() {
        let (mut best_r, mut best) = (0.0, 0.0);
        let mut r = 0.3;
        while r < 3.0 {
            let a = half_sine_amplification(r).unwrap();
            if a > best {
                best = a;
                best_r = r;
            }
            r += 1e-4;
        }
        assert!(best > 1.76 && best < 1.78, "peak {best}");
        assert!((0.75..0.85).contains(&best_r), "at {best_r}");
    }

    #[test]
    fn impulsive_limit_is_four_tau_over_period() {
        // A/(4r) = cos(πr)/(1−4r²) = 1 + (4 − π²/2) r² + O(r⁴).
        for r in [1e-1, 1e-2, 1e-3, 1e-5] {
            let a = half_sine_amplification(r).unwrap();
            let expected_rel = (4.0 - PI * PI / 2.0) * r * r;
            let rel = a / (4.0 * r) - 1.0;
            assert!(
                (rel - expected_rel).abs() < 2.0 * r.powi(4) + 1e-15,
                "r={r}: {rel}"
            );
        }
    }

    #[test]
    fn long_pulse_tends_to_quasi_static_and_never_exceeds_two() {
        for r in [0.5, 0.75, 1.0, 2.0, 3.7, 10.0, 31.4, 100.0, 1e3, 1e5] {
            let a = half_sine_amplification(r).unwrap();
            // Primary maximum is at most 1/(1 − ρ) = 2r/(2r − 1) and at least 1.
            assert!(
                a >= 1.0 && a <= 2.0 * r / (2.0 * r - 1.0) + 1e-12,
                "r={r}: {a}"
            );
        }
        assert!((half_sine_amplification(1e5).unwrap() - 1.0).abs() < 1e-5);
        let mut r = 1e-3;
        while r < 1e3 {
            assert!(half_sine_amplification(r).unwrap() < 1.77);
            r *= 1.01;
        }
    }

    #[test]
    fn rejects_bad_inputs() {
        for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                half_sine_amplification(r),
                Err(SlamError::InvalidPulseRatio { .. })
            ));
            assert!(matches!(
                half_sine_amplification_damped(r, 0.05),
                Err(SlamError::InvalidPulseRatio { .. })
            ));
        }
        for z in [-0.1, 1.0, 2.0, f64::NAN] {
            assert!(matches!(
                half_sine_amplification_damped(0.8, z),
                Err(SlamError::InvalidDamping { .. })
            ));
        }
    }

    #[test]
    fn matches_scipy_reference() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/data/reference/slam/reference.csv"
        );
        let text = std::fs::read_to_string(path).unwrap();
        let mut checked = 0;
        for line in text.lines().filter(|l| l.starts_with("half_sine_maximax,")) {
            let cols: Vec<&str> = line.split(',').collect();
            let r: f64 = cols[1].parse().unwrap();
            let zeta: f64 = cols[2].parse().unwrap();
            let reference: f64 = cols[3].parse().unwrap();
            // python3 data/reference/slam/make_reference.py
            let ours = if zeta == 0.0 {
                half_sine_amplification(r).unwrap()
            } else {
                half_sine_amplification_damped(r, zeta).unwrap()
            };
            assert!(
                ((ours - reference) / reference).abs() < 1e-6,
                "r={r} ζ={zeta}: {ours} vs scipy {reference}"
            );
            checked += 1;
        }
        assert_eq!(checked, 24);
    }

    proptest! {
        #[test]
        fn amplification_positive_and_bounded(r in 1e-6f64..50.0) {
            let a = half_sine_amplification(r).unwrap();
            prop_assert!(a > 0.0 && a < 1.77);
        }

        #[test]
        fn damped_below_undamped(r in 0.01f64..5.0, zeta in 0.001f64..0.9) {
            let a = half_sine_amplification(r).unwrap();
            let d = half_sine_amplification_damped(r, zeta).unwrap();
            prop_assert!(d > 0.0 && d <= a * (1.0 + 1e-12));
        }
    }
}
