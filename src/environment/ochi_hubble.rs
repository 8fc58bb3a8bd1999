//! The Ochi–Hubble six-parameter sea spectrum and its family of eleven members.
//!
//! Source: Ochi & Hubble (1976), "On six-parameter wave spectra", Proc. 15th Coastal
//! Engineering Conference, vol. 1, pp. 301–328, the spectral family that Ochi & Moran (1979)
//! recommend for the design of advanced marine vehicles: a sum of two generalised
//! Bretschneider components, swell (j = 1) and wind sea (j = 2),
//!
//! S(ω) = ¼ Σⱼ [((4λⱼ+1)/4) ωmⱼ⁴]^λⱼ / Γ(λⱼ) · Hsⱼ² / ω^(4λⱼ+1) · exp(−((4λⱼ+1)/4)(ωmⱼ/ω)⁴),
//!
//! each component with m0ⱼ = Hsⱼ²/16 and modal frequency ωmⱼ; λⱼ sets its peakedness
//! (λ = 1 is Bretschneider's shape). For a given significant wave height Hs (in metres: the
//! relations are dimensional), Ochi & Hubble derived from 800 North-Atlantic spectra the
//! most probable member and ten others that bound, with confidence 0.95, the spectra
//! measured at that Hs: Hsⱼ = hⱼ·Hs, ωmⱼ = aⱼ·exp(−bⱼ·Hs), λ₂ = c·exp(−d·Hs).
//!
//! The ten bounding members are listed in the order of WAFO's `mkochihubble` (def = 2…11),
//! which reproduces the 1976 table; the parameter relations are the published ones. Their
//! height ratios are rounded to two digits, so h₁² + h₂² is 0.995–1.004 rather than 1:
//! m0 of a member is (Hs₁² + Hs₂²)/16, within 0.5 % of Hs²/16. That is the published model
//! and is kept as it is (a design bound taken over the family includes that rounding).
//!
//! Conventions: SI, ω in rad/s, one-sided density in m²·s/rad, as `sea.rs`.

use serde::{Deserialize, Serialize};
use statrs::function::gamma::{gamma, ln_gamma};

/// One generalised Bretschneider component of an Ochi–Hubble spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OchiHubbleComponent {
    /// Significant height of the component, m (its m0 is hs_m²/16).
    pub hs_m: f64,
    /// Modal (peak) frequency, rad/s.
    pub omega_m_rad_s: f64,
    /// Shape parameter λ > 0 (1 = Bretschneider; larger is more peaked).
    pub lambda: f64,
}

impl OchiHubbleComponent {
    /// Spectral density at ω, m²·s/rad.
    pub fn density(&self, omega_rad_s: f64) -> f64 {
        let l = self.lambda;
        let q = (4.0 * l + 1.0) / 4.0;
        let x = self.omega_m_rad_s / omega_rad_s;
        let x4 = x * x * x * x;
        // Below x⁻¹ ≈ 0.05 the exponential underflows to 0 long before ω^-(4λ+1) overflows;
        // evaluate in logs so large λ (up to 6.4 in the table) cannot overflow either.
        if omega_rad_s.is_nan() || omega_rad_s <= 0.0 || q * x4 > 700.0 {
            return 0.0;
        }
        let ln_s = (0.25 * self.hs_m * self.hs_m).ln() + l * (q * self.omega_m_rad_s.powi(4)).ln()
            - ln_gamma(l)
            - (4.0 * l + 1.0) * omega_rad_s.ln()
            - q * x4;
        ln_s.exp()
    }

    /// Spectral moment m_n = ∫ ωⁿ S dω in closed form, m²·(rad/s)ⁿ:
    /// m_n = Hs²/16 · ωmⁿ · q^(n/4) · Γ(λ − n/4)/Γ(λ), q = (4λ+1)/4, for n < 4λ
    /// (substitute t = q ωm⁴/ω⁴ in the integral).
    pub fn moment(&self, n: i32) -> Option<f64> {
        let l = self.lambda;
        let nf = f64::from(n);
        if nf >= 4.0 * l {
            return None;
        }
        let q = (4.0 * l + 1.0) / 4.0;
        Some(
            self.hs_m * self.hs_m / 16.0
                * self.omega_m_rad_s.powi(n)
                * q.powf(nf / 4.0)
                * gamma(l - nf / 4.0)
                / gamma(l),
        )
    }
}

/// Which member of the Ochi–Hubble family for a given Hs; written `most_probable` or
/// `bounding_1` … `bounding_10` in input and output files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum OchiHubbleMember {
    /// The most probable spectrum at that Hs.
    MostProbable,
    /// One of the ten members that bound the measured spectra with confidence 0.95,
    /// numbered 1–10 in the order of the module documentation.
    Bounding(u8),
}

impl OchiHubbleMember {
    /// All eleven members: the most probable first.
    pub fn all() -> impl Iterator<Item = OchiHubbleMember> {
        std::iter::once(OchiHubbleMember::MostProbable)
            .chain((1..=10).map(OchiHubbleMember::Bounding))
    }

    /// The member's name in outputs: `most_probable`, `bounding_1` … `bounding_10`.
    pub fn name(self) -> String {
        match self {
            OchiHubbleMember::MostProbable => "most_probable".into(),
            OchiHubbleMember::Bounding(k) => format!("bounding_{k}"),
        }
    }
}

impl TryFrom<String> for OchiHubbleMember {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        OchiHubbleMember::all()
            .find(|m| m.name() == s)
            .ok_or_else(|| format!("`{s}` is not an Ochi–Hubble member: expected most_probable or bounding_1 … bounding_10"))
    }
}

impl From<OchiHubbleMember> for String {
    fn from(m: OchiHubbleMember) -> String {
        m.name()
    }
}

/// A row of the Ochi–Hubble table: Hsⱼ/Hs = h, ωmⱼ = a·exp(−b·Hs), λ₁, λ₂ = c·exp(−d·Hs)
/// (Hs in m, ω in rad/s).
struct TableRow {
    h: [f64; 2],
    a: [f64; 2],
    b: [f64; 2],
    lambda_1: f64,
    c: f64,
    d: f64,
}

// Ochi & Hubble (1976) Table; order: most probable, then WAFO mkochihubble def = 2…11.
const TABLE: [TableRow; 11] = [
    row(
        [0.84, 0.54],
        [0.70, 1.15],
        [0.046, 0.039],
        3.00,
        1.54,
        0.062,
    ),
    row(
        [0.84, 0.54],
        [0.93, 1.50],
        [0.056, 0.046],
        3.00,
        2.77,
        0.112,
    ),
    row(
        [0.84, 0.54],
        [0.41, 0.88],
        [0.016, 0.026],
        2.55,
        1.82,
        0.089,
    ),
    row(
        [0.84, 0.54],
        [0.74, 1.30],
        [0.052, 0.039],
        2.65,
        3.90,
        0.085,
    ),
    row(
        [0.84, 0.54],
        [0.62, 1.03],
        [0.039, 0.030],
        2.60,
        0.53,
        0.069,
    ),
    row(
        [0.95, 0.31],
        [0.70, 1.50],
        [0.046, 0.046],
        1.35,
        2.48,
        0.102,
    ),
    row(
        [0.65, 0.76],
        [0.61, 0.94],
        [0.039, 0.036],
        4.95,
        2.48,
        0.102,
    ),
    row(
        [0.90, 0.44],
        [0.81, 1.60],
        [0.052, 0.033],
        1.80,
        2.95,
        0.105,
    ),
    row(
        [0.77, 0.64],
        [0.54, 0.61],
        [0.039, 0.000],
        4.50,
        1.95,
        0.082,
    ),
    row(
        [0.73, 0.68],
        [0.70, 0.99],
        [0.046, 0.039],
        6.40,
        1.78,
        0.069,
    ),
    row(
        [0.92, 0.39],
        [0.70, 1.37],
        [0.046, 0.039],
        0.70,
        1.78,
        0.069,
    ),
];

const fn row(h: [f64; 2], a: [f64; 2], b: [f64; 2], lambda_1: f64, c: f64, d: f64) -> TableRow {
    TableRow {
        h,
        a,
        b,
        lambda_1,
        c,
        d,
    }
}

/// An Ochi–Hubble spectrum: the sum of its two components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OchiHubble {
    /// Swell (lower-frequency) and wind-sea components.
    pub components: [OchiHubbleComponent; 2],
}

impl OchiHubble {
    /// The given member of the family at significant wave height `hs_m` (m).
    ///
    /// Returns `None` for a member number outside 1–10 or an Hs that is not finite and > 0.
    pub fn member(member: OchiHubbleMember, hs_m: f64) -> Option<OchiHubble> {
        if !(hs_m.is_finite() && hs_m > 0.0) {
            return None;
        }
        let i = match member {
            OchiHubbleMember::MostProbable => 0,
            OchiHubbleMember::Bounding(k @ 1..=10) => usize::from(k),
            OchiHubbleMember::Bounding(_) => return None,
        };
        let r = &TABLE[i];
        let lambda = [r.lambda_1, r.c * (-r.d * hs_m).exp()];
        let c = |j: usize| OchiHubbleComponent {
            hs_m: r.h[j] * hs_m,
            omega_m_rad_s: r.a[j] * (-r.b[j] * hs_m).exp(),
            lambda: lambda[j],
        };
        Some(OchiHubble {
            components: [c(0), c(1)],
        })
    }

    /// Spectral density at ω, m²·s/rad.
    pub fn density(&self, omega_rad_s: f64) -> f64 {
        self.components.iter().map(|c| c.density(omega_rad_s)).sum()
    }

    /// Spectral moment m_n of the sum (None where a component's moment diverges, n ≥ 4λ).
    pub fn moment(&self, n: i32) -> Option<f64> {
        Some(self.components[0].moment(n)? + self.components[1].moment(n)?)
    }

    /// The significant wave height of the sum, 4√m0, m.
    pub fn hs_m(&self) -> f64 {
        4.0 * self.moment(0).unwrap_or(0.0).sqrt()
    }
}

/// The lower and upper bounds of a response over the eleven members of the family, with
/// the member that gives each: Ochi & Moran (1979) take the largest as the design value
/// ("for design the non-conservative upper bound is what matters").
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyBounds {
    /// The response of each member, in [`OchiHubbleMember::all`] order.
    pub values: Vec<(OchiHubbleMember, f64)>,
    /// Smallest response and its member.
    pub lower: (OchiHubbleMember, f64),
    /// Largest response and its member.
    pub upper: (OchiHubbleMember, f64),
}

/// Evaluates `response` (e.g. an rms load) for every member at `hs_m` and returns the
/// bounds. The first member wins a tie, so the result does not depend on float noise order.
pub fn family_bounds(
    hs_m: f64,
    mut response: impl FnMut(&OchiHubble) -> f64,
) -> Option<FamilyBounds> {
    let values: Vec<(OchiHubbleMember, f64)> = OchiHubbleMember::all()
        .map(|m| Some((m, response(&OchiHubble::member(m, hs_m)?))))
        .collect::<Option<_>>()?;
    let mut lower = values[0];
    let mut upper = values[0];
    for &(m, v) in &values[1..] {
        if v < lower.1 {
            lower = (m, v);
        }
        if v > upper.1 {
            upper = (m, v);
        }
    }
    Some(FamilyBounds {
        values,
        lower,
        upper,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson on log-spaced panels over (0.02, 2.7e3) rad/s, plus the power-law
    /// tail A ωᵖ beyond (its exponent and coefficient fitted from the last two panel edges):
    /// an integration independent of the closed-form moments it checks.
    fn integrate(f: impl Fn(f64) -> f64) -> f64 {
        let edges: Vec<f64> = (0..=400).map(|i| 0.02 * 1.03f64.powi(i)).collect();
        let mut total = 0.0;
        for w in edges.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = 16;
            let h = (b - a) / f64::from(n);
            let mut s = f(a) + f(b);
            for k in 1..n {
                let x = a + h * f64::from(k);
                s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(x);
            }
            total += s * h / 3.0;
        }
        let (w1, w2) = (edges[399], edges[400]);
        let p = (f(w2) / f(w1)).ln() / (w2 / w1).ln();
        total + f(w2) * w2 / -(p + 1.0)
    }

    #[test]
    fn every_member_has_the_m0_of_its_two_component_heights() {
        for hs in [0.5, 2.0, 4.0, 8.0] {
            for m in OchiHubbleMember::all() {
                let s = OchiHubble::member(m, hs).unwrap();
                let want = (s.components[0].hs_m.powi(2) + s.components[1].hs_m.powi(2)) / 16.0;
                let by_quadrature = integrate(|w| s.density(w));
                assert!(
                    (by_quadrature / want - 1.0).abs() < 1e-7,
                    "{} at Hs {hs}: ∫S = {by_quadrature}, (Hs₁²+Hs₂²)/16 = {want}",
                    m.name()
                );
                assert!((s.moment(0).unwrap() / want - 1.0).abs() < 1e-12);
                // The tabulated ratios are two-digit: within 0.5 % of Hs²/16.
                assert!((want / (hs * hs / 16.0) - 1.0).abs() < 5e-3, "{}", m.name());
            }
        }
    }

    #[test]
    fn each_component_peaks_at_its_modal_frequency() {
        let s = OchiHubble::member(OchiHubbleMember::MostProbable, 3.0).unwrap();
        for c in s.components {
            let wm = c.omega_m_rad_s;
            let d = |w: f64| c.density(w);
            assert!(d(wm) > d(wm * 0.999) && d(wm) > d(wm * 1.001));
        }
        // The relations at Hs = 3 m: ωm₁ = 0.70 e^(−0.138), ωm₂ = 1.15 e^(−0.117), λ₂ = 1.54 e^(−0.186).
        assert!((s.components[0].omega_m_rad_s - 0.70 * (-0.046f64 * 3.0).exp()).abs() < 1e-15);
        assert!((s.components[1].lambda - 1.54 * (-0.062f64 * 3.0).exp()).abs() < 1e-15);
        assert_eq!(s.components[0].lambda, 3.0);
    }

    #[test]
    fn lambda_one_is_bretschneider() {
        // λ = 1: ¼ (5/4 ωm⁴) Hs²/ω⁵ exp(−1.25 (ωm/ω)⁴) = (5/16) Hs² ωm⁴/ω⁵ exp(…).
        let c = OchiHubbleComponent {
            hs_m: 2.5,
            omega_m_rad_s: 0.8,
            lambda: 1.0,
        };
        for w in [0.5f64, 0.8, 1.3, 2.0] {
            let b = 5.0 / 16.0 * 2.5f64.powi(2) * 0.8f64.powi(4) / w.powi(5)
                * (-1.25 * (0.8f64 / w).powi(4)).exp();
            assert!((c.density(w) / b - 1.0).abs() < 1e-13, "{w}");
        }
    }

    #[test]
    fn closed_form_moments_match_quadrature() {
        let s = OchiHubble::member(OchiHubbleMember::MostProbable, 3.0).unwrap();
        for n in [1, 2, 4] {
            let q = integrate(|w| w.powi(n) * s.density(w));
            assert!((s.moment(n).unwrap() / q - 1.0).abs() < 1e-6, "m{n}");
        }
        // m4 diverges for a component with λ ≤ 1 (member 10 has λ₁ = 0.70).
        let wide = OchiHubble::member(OchiHubbleMember::Bounding(10), 5.0).unwrap();
        assert!(wide.moment(4).is_none());
    }

    #[test]
    fn family_bounds_take_the_extreme_members() {
        // A response that is the spectrum at one frequency picks out the most peaked member there.
        let b = family_bounds(4.0, |s| s.density(0.6)).unwrap();
        assert_eq!(b.values.len(), 11);
        let max = b.values.iter().map(|v| v.1).fold(f64::MIN, f64::max);
        let min = b.values.iter().map(|v| v.1).fold(f64::MAX, f64::min);
        assert_eq!(b.upper.1, max);
        assert_eq!(b.lower.1, min);
        assert!(b.lower.1 < b.values[0].1 && b.values[0].1 < b.upper.1);
        assert!(OchiHubble::member(OchiHubbleMember::Bounding(11), 4.0).is_none());
        assert!(OchiHubble::member(OchiHubbleMember::MostProbable, f64::NAN).is_none());
    }

    #[test]
    fn members_are_named_both_ways_and_enter_the_sea_spectrum() {
        for m in OchiHubbleMember::all() {
            assert_eq!(OchiHubbleMember::try_from(m.name()), Ok(m));
        }
        let e = OchiHubbleMember::try_from("bounding_11".to_string()).unwrap_err();
        assert!(e.contains("most_probable or bounding_1"), "{e}");
        let s = crate::environment::SeaSpectrum::ochi_hubble(5.0, OchiHubbleMember::Bounding(3))
            .unwrap();
        let oh = OchiHubble::member(OchiHubbleMember::Bounding(3), 5.0).unwrap();
        for w in [0.2, 0.5, 0.9, 1.7] {
            assert_eq!(s.density(w), oh.density(w));
        }
        assert_eq!(s.m0_m2(), oh.moment(0).unwrap());
        assert!(
            crate::environment::SeaSpectrum::ochi_hubble(-1.0, OchiHubbleMember::MostProbable)
                .is_err()
        );
    }

    #[test]
    fn matches_the_independent_reference_script() {
        // python3 data/reference/environment/make_ochi_hubble.py (scipy.special.gamma, quad)
        let csv = include_str!("../../data/reference/environment/ochi_hubble.csv");
        let mut rows = 0;
        for line in csv.lines().filter(|l| !l.starts_with('#')).skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            let member = match f[1] {
                "most_probable" => OchiHubbleMember::MostProbable,
                b => OchiHubbleMember::Bounding(b.trim_start_matches("bounding_").parse().unwrap()),
            };
            let hs: f64 = f[2].parse().unwrap();
            let s = OchiHubble::member(member, hs).unwrap();
            let (x, want): (f64, f64) = (f[3].parse().unwrap(), f[4].parse().unwrap());
            let got = match f[0] {
                "density" => s.density(x),
                "m0" => s.moment(0).unwrap(),
                "m2" => s.moment(2).unwrap(),
                "peak_omega" => s.components[x as usize].omega_m_rad_s,
                k => panic!("unknown kind {k}"),
            };
            let tol = if f[0] == "density" {
                1e-12 * want.abs().max(1e-300)
            } else {
                1e-9 * want.abs()
            };
            assert!((got - want).abs() <= tol, "{line}: got {got}");
            rows += 1;
        }
        assert!(rows > 100, "{rows} reference rows");
    }
}
