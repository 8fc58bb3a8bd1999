//! Terrain elevation spectra S(μ) in m²/(cycle/m) over spatial frequency μ in cycles/m.
//!
//! Sources: Lavis & Bartholomew (1975), "Rational dynamic loads analysis for ACV in random
//! seaway or terrain", Eqs 14–15: terrain enters exactly like a seaway, through a one-sided
//! elevation spectrum, with encounter frequency ω_e = 2πUμ|cos χ|. Ridge heights follow
//! Hibler, Weeks & Mock (1972): p(h) ∝ exp(−λh²) above a cut-off h0, here also truncated at
//! h_max. (Ochi & Moran 1979 supply the sea families in the sibling module.)
//!
//! Conventions: one-sided in μ > 0, so the profile variance about its mean is ∫₀^∞ S dμ. An
//! arctic ridge field is modelled as filtered Poisson (shot) noise: triangular ridges of
//! height h and side slope α (half-base a = h/tan α) whose centres form a Poisson process of
//! rate ν per metre. Campbell's theorem gives the one-sided PSD S(μ) = 2ν E_h|F(μ;h)|² with
//! F = h a sinc²(aμ), sinc u = sin(πu)/(πu), and variance ν E_h[∫f² dx] = ν E_h[(2/3) h² a].
//! Ridges may overlap; they then add, as shot noise does. (Missions refuse a mean spacing
//! below a mean ridge's base width, where overlap would be the rule rather than the
//! exception and the field no longer isolated ridges on level ice.)

use serde::{Deserialize, Serialize};

use super::grid::gauss_legendre_16;
use super::SpectrumError;

/// Ridge-field parameters as a user states them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RidgeParams {
    /// Smallest ridge counted (HWM cut-off), m.
    pub h0_m: f64,
    /// Largest ridge traversed (higher ones are routed around), m.
    pub hmax_m: f64,
    /// HWM shape parameter λ in p(h) ∝ exp(−λh²), 1/m²; 0 gives uniform heights.
    pub lambda_per_m2: f64,
    /// Side slope of the triangular cross-section, rad, in (0, π/2).
    pub slope_rad: f64,
    /// Mean number of ridge centres per metre of track (1/mean spacing), 1/m.
    pub rate_per_m: f64,
}

/// A validated ridge field with the height moments it needs precomputed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RidgeParams", into = "RidgeParams")]
pub struct RidgeField {
    params: RidgeParams,
    tan_slope: f64,
    /// ∫_{h0}^{hmax} exp(−λ(h² − h0²)) dh: the height pdf's normaliser, scaled by
    /// exp(λh0²) so that large λh0² does not underflow.
    norm_m: f64,
    mean_h_m: f64,
    mean_h2_m2: f64,
    mean_h3_m3: f64,
    mean_h4_m4: f64,
}

impl TryFrom<RidgeParams> for RidgeField {
    type Error = SpectrumError;
    fn try_from(p: RidgeParams) -> Result<Self, SpectrumError> {
        Self::new(p)
    }
}

impl From<RidgeField> for RidgeParams {
    fn from(r: RidgeField) -> Self {
        r.params
    }
}

fn bad(name: &'static str, value: f64, reason: &'static str) -> SpectrumError {
    SpectrumError::InvalidRidge {
        name,
        value,
        reason,
    }
}

/// sinc u = sin(πu)/(πu).
fn sinc(u: f64) -> f64 {
    let x = std::f64::consts::PI * u;
    // Below 1e-4 the series 1 − x²/6 is exact to double precision and avoids 0/0.
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl RidgeField {
    /// Validates the ridge parameters and precomputes the field's spectrum.
    pub fn new(params: RidgeParams) -> Result<Self, SpectrumError> {
        let RidgeParams {
            h0_m,
            hmax_m,
            lambda_per_m2,
            slope_rad,
            rate_per_m,
        } = params;
        if !(h0_m.is_finite() && h0_m >= 0.0) {
            return Err(bad("h0_m", h0_m, "must be finite and >= 0"));
        }
        if !(hmax_m.is_finite() && hmax_m > h0_m) {
            return Err(bad("hmax_m", hmax_m, "must be finite and > h0_m"));
        }
        if !(lambda_per_m2.is_finite() && lambda_per_m2 >= 0.0) {
            return Err(bad(
                "lambda_per_m2",
                lambda_per_m2,
                "must be finite and >= 0",
            ));
        }
        // Past e^−700 the pdf at h_max underflows and the truncation means nothing.
        if lambda_per_m2 * (hmax_m * hmax_m - h0_m * h0_m) > 700.0 {
            return Err(bad(
                "lambda_per_m2",
                lambda_per_m2,
                "makes p(h_max)/p(h0) < e^-700; lower h_max",
            ));
        }
        if !(slope_rad.is_finite() && slope_rad > 0.0 && slope_rad < std::f64::consts::FRAC_PI_2) {
            return Err(bad("slope_rad", slope_rad, "must lie in (0, pi/2)"));
        }
        if !(rate_per_m.is_finite() && rate_per_m > 0.0) {
            return Err(bad("rate_per_m", rate_per_m, "must be finite and > 0"));
        }
        let mut field = Self {
            params,
            tan_slope: slope_rad.tan(),
            norm_m: 1.0,
            mean_h_m: 0.0,
            mean_h2_m2: 0.0,
            mean_h3_m3: 0.0,
            mean_h4_m4: 0.0,
        };
        field.norm_m = field.integrate_over_h(0, |_| 1.0);
        field.mean_h_m = field.expect(0, |h| h);
        field.mean_h2_m2 = field.expect(0, |h| h * h);
        field.mean_h3_m3 = field.expect(0, |h| h * h * h);
        field.mean_h4_m4 = field.expect(0, |h| h.powi(4));
        Ok(field)
    }

    /// A default ASEV-like arctic ridge field. These are assumptions, not measurements:
    ///
    /// * h0 = 0.9144 m (3 ft): the usual ridge-sail cut-off of arctic ridge surveys
    ///   (Hibler, Weeks & Mock 1972 and later laser-profilometer studies).
    /// * Mean sail height of the surveyed population ≈ 1.2–1.5 m above that cut-off; λ is set
    ///   so the *untruncated* HWM distribution above h0 has mean 1.3 m, i.e. solving
    ///   E[h | h > h0] = exp(−λh0²)/(√(πλ) erfc(√λ h0)) = 1.3 m.
    /// * h_max = 1.524 m (5 ft): the craft is assumed to route around taller obstacles, so
    ///   the traversed population is truncated there (its mean is ≈ 1.17 m).
    /// * Sail slope 25°, within the 20–35° reported for first-year and multi-year sails.
    /// * 5 ridges per km of track, within the "a few per km" reported for the Beaufort Sea.
    pub fn asev_default() -> Self {
        let h0_m = 0.9144;
        let lambda_per_m2 = hwm_lambda_for_mean(h0_m, 1.3);
        Self::new(RidgeParams {
            h0_m,
            hmax_m: 1.524,
            lambda_per_m2,
            slope_rad: 25f64.to_radians(),
            rate_per_m: 5e-3,
        })
        .expect("default ridge parameters are valid")
    }

    /// The parameters the field was built from.
    pub fn params(&self) -> &RidgeParams {
        &self.params
    }

    /// Half-base a = h/tan α of a ridge of height `h_m`, m.
    pub fn half_base_m(&self, h_m: f64) -> f64 {
        h_m / self.tan_slope
    }

    /// ∫ w(h) f(h) dh over [h0, hmax], w the unnormalised pdf; panels are added so each
    /// holds at most about two e-folds of the pdf, plus `extra` for oscillatory f.
    fn integrate_over_h(&self, extra: usize, f: impl Fn(f64) -> f64) -> f64 {
        let RidgeParams {
            h0_m,
            hmax_m,
            lambda_per_m2,
            ..
        } = self.params;
        let decay = lambda_per_m2 * (hmax_m * hmax_m - h0_m * h0_m);
        let panels = 1 + (0.5 * decay).ceil() as usize + extra;
        let width = (hmax_m - h0_m) / panels as f64;
        let gl = gauss_legendre_16();
        let mut sum = 0.0;
        for p in 0..panels {
            let mid = h0_m + (p as f64 + 0.5) * width;
            for &(t, w) in gl {
                let h = mid + 0.5 * width * t;
                let pdf = (-lambda_per_m2 * (h * h - h0_m * h0_m)).exp();
                sum += 0.5 * width * w * pdf * f(h);
            }
        }
        sum
    }

    fn expect(&self, extra: usize, f: impl Fn(f64) -> f64) -> f64 {
        self.integrate_over_h(extra, f) / self.norm_m
    }

    /// One-sided elevation PSD S(μ) = 2ν E_h[h² a² sinc⁴(aμ)], m²/(cycle/m); zero for μ < 0.
    /// Elevation spectral density at spatial frequency μ (cycles/m), m²/(cycle/m).
    pub fn density_m2_per_cycle_per_m(&self, mu_cycles_per_m: f64) -> f64 {
        if mu_cycles_per_m.is_nan() || mu_cycles_per_m < 0.0 {
            return 0.0;
        }
        let t = self.tan_slope;
        let p = &self.params;
        // sinc⁴(hμ/t) has period t/μ in h; two panels of 16 points per period keep the
        // expectation accurate far into the tail where it oscillates across [h0, hmax].
        let periods = (p.hmax_m - p.h0_m) * mu_cycles_per_m / t;
        let extra = (2.0 * periods).ceil().min(1e6) as usize;
        let e = self.expect(extra, |h| {
            let a = h / t;
            (h * a).powi(2) * sinc(a * mu_cycles_per_m).powi(4)
        });
        2.0 * p.rate_per_m * e
    }

    /// Profile variance about its mean, m²: ν E_h\[(2/3) h² a\] = (2ν/(3 tan α)) E\[h³\].
    pub fn variance_m2(&self) -> f64 {
        2.0 * self.params.rate_per_m * self.mean_h3_m3 / (3.0 * self.tan_slope)
    }

    /// Mean height of the traversed ridges, E\[h\] over h0 ≤ h ≤ hmax, m.
    pub fn mean_ridge_height_m(&self) -> f64 {
        self.mean_h_m
    }

    /// Mean profile elevation ν E[h a] (ridge area per metre of track), m.
    pub fn mean_elevation_m(&self) -> f64 {
        self.params.rate_per_m * self.mean_h2_m2 / self.tan_slope
    }

    /// Spatial frequencies [0, μ_f, μ_hi] for quadrature.
    ///
    /// The spectrum is flat at μ → 0 with its maximum S(0) = 2ν E[h⁴]/tan²α there (|F| ≤ F(0)
    /// for a non-negative pulse), so [0, μ_f] holds at most S(0)·μ_f; μ_f is set to make that
    /// half of `tail_fraction` of the variance. Above the main lobe
    /// S = 2ν tan²α E[sin⁴(πaμ)]/(π⁴μ⁴) and the height spread averages sin⁴ to 3/8, so the
    /// energy above M is ν tan²α/(4π⁴M³); setting it to the other half gives
    /// M³ = 3 tan³α / (4π⁴ tail_fraction E[h³]).
    pub(crate) fn breakpoints_cycles_per_m(&self, tail_fraction: f64) -> [f64; 3] {
        let t = self.tan_slope;
        let s0 = 2.0 * self.params.rate_per_m * self.mean_h4_m4 / (t * t);
        let mu_f = 0.5 * tail_fraction * self.variance_m2() / s0;
        let m3 = 3.0 * t.powi(3)
            / (4.0 * std::f64::consts::PI.powi(4) * tail_fraction * self.mean_h3_m3);
        [0.0, mu_f, m3.cbrt().max(2.0 * mu_f)]
    }

    /// A sampled random profile z(x_i), x_i = i·dx, i < ⌊length/dx⌋, in m.
    ///
    /// Deterministic given `uniform`, which must return independent draws in [0, 1).
    /// Ridge centres start one half-base before x = 0 so the record is stationary from its
    /// first sample; heights are drawn by rejection from the uniform proposal on [h0, hmax],
    /// exact because exp(−λ(h² − h0²)) ≤ 1 there.
    ///
    /// # Panics
    /// If `length_m` or `dx_m` is not finite and positive.
    pub fn simulate_profile_m(
        &self,
        length_m: f64,
        dx_m: f64,
        uniform: &mut dyn FnMut() -> f64,
    ) -> Vec<f64> {
        assert!(
            length_m.is_finite() && length_m > 0.0,
            "length_m must be > 0"
        );
        assert!(dx_m.is_finite() && dx_m > 0.0, "dx_m must be > 0");
        let p = self.params;
        let n = (length_m / dx_m).floor() as usize;
        let mut z = vec![0.0; n];
        let a_max = self.half_base_m(p.hmax_m);
        let mut centre = -a_max;
        loop {
            centre += -(1.0 - uniform()).ln() / p.rate_per_m;
            if centre > length_m + a_max {
                break;
            }
            let h = loop {
                let h = p.h0_m + uniform() * (p.hmax_m - p.h0_m);
                if uniform() < (-p.lambda_per_m2 * (h * h - p.h0_m * p.h0_m)).exp() {
                    break h;
                }
            };
            let a = self.half_base_m(h);
            let first = ((centre - a) / dx_m).ceil().max(0.0) as usize;
            let last = (((centre + a) / dx_m).floor().max(-1.0) + 1.0) as usize;
            for (i, zi) in z.iter_mut().enumerate().take(last.min(n)).skip(first) {
                let x = i as f64 * dx_m;
                *zi += h * (1.0 - (x - centre).abs() / a).max(0.0);
            }
        }
        z
    }
}

/// λ for which the untruncated HWM distribution above `h0_m` has mean `mean_m`.
///
/// The mean falls monotonically from ∞ (λ → 0) to h0 (λ → ∞), so bisection in ln λ is safe.
pub fn hwm_lambda_for_mean(h0_m: f64, mean_m: f64) -> f64 {
    let mean_of = |lambda: f64| {
        let s = lambda.sqrt();
        (-lambda * h0_m * h0_m).exp()
            / ((std::f64::consts::PI * lambda).sqrt() * statrs::function::erf::erfc(s * h0_m))
    };
    let (mut lo, mut hi) = (1e-8f64.ln(), 1e4f64.ln());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mean_of(mid.exp()) > mean_m {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// A user-tabulated one-sided elevation PSD, linearly interpolated, zero outside the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TabulatedRows", into = "TabulatedRows")]
pub struct TabulatedPsd {
    rows: Vec<(f64, f64)>,
}

/// Serialised form of [`TabulatedPsd`]: rows of [μ cycles/m, S m²/(cycle/m)].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabulatedRows {
    /// (μ cycles/m, S m²/(cycle/m)) pairs.
    pub rows: Vec<(f64, f64)>,
}

impl TryFrom<TabulatedRows> for TabulatedPsd {
    type Error = SpectrumError;
    fn try_from(t: TabulatedRows) -> Result<Self, SpectrumError> {
        Self::new(t.rows)
    }
}

impl From<TabulatedPsd> for TabulatedRows {
    fn from(t: TabulatedPsd) -> Self {
        Self { rows: t.rows }
    }
}

impl TabulatedPsd {
    /// Rows of (μ cycles/m, S m²/(cycle/m)): at least two, μ finite, ≥ 0 and strictly
    /// increasing, S finite and ≥ 0.
    pub fn new(rows: Vec<(f64, f64)>) -> Result<Self, SpectrumError> {
        let fail = |reason: String| Err(SpectrumError::InvalidTable { reason });
        if rows.len() < 2 {
            return fail(format!("needs at least 2 rows, got {}", rows.len()));
        }
        for (i, &(mu, s)) in rows.iter().enumerate() {
            if !(mu.is_finite() && mu >= 0.0) {
                return fail(format!("row {i}: frequency {mu} must be finite and >= 0"));
            }
            if !(s.is_finite() && s >= 0.0) {
                return fail(format!("row {i}: density {s} must be finite and >= 0"));
            }
            if i > 0 && mu <= rows[i - 1].0 {
                return fail(format!("row {i}: frequency {mu} does not increase"));
            }
        }
        Ok(Self { rows })
    }

    /// The validated rows.
    pub fn rows(&self) -> &[(f64, f64)] {
        &self.rows
    }

    /// Elevation spectral density at spatial frequency μ (cycles/m), m²/(cycle/m).
    pub fn density_m2_per_cycle_per_m(&self, mu_cycles_per_m: f64) -> f64 {
        let first = self.rows[0];
        let last = self.rows[self.rows.len() - 1];
        if !(mu_cycles_per_m >= first.0 && mu_cycles_per_m <= last.0) {
            return 0.0;
        }
        let j = self.rows.partition_point(|r| r.0 <= mu_cycles_per_m);
        if j >= self.rows.len() {
            return last.1;
        }
        let (m0, s0) = self.rows[j - 1];
        let (m1, s1) = self.rows[j];
        s0 + (s1 - s0) * (mu_cycles_per_m - m0) / (m1 - m0)
    }

    /// Exact integral of the interpolant (trapezoidal rule over the rows), m².
    pub fn variance_m2(&self) -> f64 {
        self.rows
            .windows(2)
            .map(|w| 0.5 * (w[1].0 - w[0].0) * (w[0].1 + w[1].1))
            .sum()
    }
}

/// Any terrain elevation spectrum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TerrainSpectrum {
    /// Random ridges of the Arctic pack-ice model.
    Ridges(RidgeField),
    /// A measured or tabulated PSD.
    Tabulated(TabulatedPsd),
}

impl TerrainSpectrum {
    /// Elevation spectral density at spatial frequency μ (cycles/m), m²/(cycle/m).
    pub fn density_m2_per_cycle_per_m(&self, mu_cycles_per_m: f64) -> f64 {
        match self {
            Self::Ridges(r) => r.density_m2_per_cycle_per_m(mu_cycles_per_m),
            Self::Tabulated(t) => t.density_m2_per_cycle_per_m(mu_cycles_per_m),
        }
    }

    /// Elevation variance, m².
    pub fn variance_m2(&self) -> f64 {
        match self {
            Self::Ridges(r) => r.variance_m2(),
            Self::Tabulated(t) => t.variance_m2(),
        }
    }

    /// Panel breakpoints in cycles/m; a table's own rows keep its kinks on panel edges, so
    /// Gauss–Legendre integrates the interpolant exactly.
    pub(crate) fn breakpoints_cycles_per_m(&self, tail_fraction: f64) -> Vec<f64> {
        match self {
            Self::Ridges(r) => r.breakpoints_cycles_per_m(tail_fraction).to_vec(),
            Self::Tabulated(t) => {
                let mut b: Vec<f64> = t.rows.iter().map(|r| r.0).collect();
                if b[0] == 0.0 {
                    // Same sliver as for ridges: on [0, μ1] S ≤ max(S0, S1), so [0, μ_f]
                    // holds at most half of tail_fraction of the variance.
                    let s_max = t.rows[0].1.max(t.rows[1].1);
                    let mu_f = if s_max > 0.0 {
                        (0.5 * tail_fraction * t.variance_m2() / s_max).min(0.5 * b[1])
                    } else {
                        0.5 * b[1]
                    };
                    b.insert(1, mu_f);
                }
                b
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::grid::panel_nodes;
    use approx::assert_relative_eq;
    use num_complex::Complex64;

    use crate::test_rng::SplitMix;

    fn wide_field() -> RidgeField {
        RidgeField::new(RidgeParams {
            h0_m: 0.5,
            hmax_m: 3.0,
            lambda_per_m2: 0.3,
            slope_rad: 30f64.to_radians(),
            rate_per_m: 0.02,
        })
        .unwrap()
    }

    /// Brute-force midpoint rule over h with its own normalisation: shares no code with
    /// the Gauss–Legendre expectation.
    fn density_brute(r: &RidgeField, mu: f64) -> f64 {
        let p = r.params();
        let n = 200_000;
        let dh = (p.hmax_m - p.h0_m) / n as f64;
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..n {
            let h = p.h0_m + (i as f64 + 0.5) * dh;
            let w = (-p.lambda_per_m2 * h * h).exp();
            let a = h / p.slope_rad.tan();
            let u = std::f64::consts::PI * a * mu;
            let s = if u == 0.0 { 1.0 } else { u.sin() / u };
            num += w * (h * a * s * s).powi(2);
            den += w;
        }
        2.0 * p.rate_per_m * num / den
    }

    #[test]
    fn ridge_density_matches_brute_force_expectation() {
        for r in [RidgeField::asev_default(), wide_field()] {
            for mu in [0.0, 1e-3, 0.05, 0.15, 0.3, 0.77, 2.0, 9.0] {
                assert_relative_eq!(
                    r.density_m2_per_cycle_per_m(mu),
                    density_brute(&r, mu),
                    max_relative = 1e-8
                );
            }
            assert_eq!(r.density_m2_per_cycle_per_m(-0.1), 0.0);
        }
    }

    #[test]
    fn ridge_variance_closed_form() {
        // λ = 0: uniform heights, E[h³] = (hmax⁴ − h0⁴)/(4(hmax − h0)).
        let (h0, h1, nu, alpha) = (0.8f64, 2.0f64, 0.01, 0.4f64);
        let r = RidgeField::new(RidgeParams {
            h0_m: h0,
            hmax_m: h1,
            lambda_per_m2: 0.0,
            slope_rad: alpha,
            rate_per_m: nu,
        })
        .unwrap();
        let eh3 = (h1.powi(4) - h0.powi(4)) / (4.0 * (h1 - h0));
        assert_relative_eq!(
            r.variance_m2(),
            2.0 * nu * eh3 / (3.0 * alpha.tan()),
            max_relative = 1e-13
        );
        assert_relative_eq!(
            r.mean_ridge_height_m(),
            0.5 * (h0 + h1),
            max_relative = 1e-13
        );
        let eh2 = (h1.powi(3) - h0.powi(3)) / (3.0 * (h1 - h0));
        assert_relative_eq!(
            r.mean_elevation_m(),
            nu * eh2 / alpha.tan(),
            max_relative = 1e-13
        );
        // Parseval: ∫₀^∞ S dμ by fine quadrature (plus the 3/8-averaged μ⁻⁴ tail past 200).
        for r in [r, wide_field(), RidgeField::asev_default()] {
            let nodes = panel_nodes(&[0.0, 1e-9, 200.0], 0.01, 8);
            let body: f64 = nodes
                .iter()
                .map(|&(mu, w)| w * r.density_m2_per_cycle_per_m(mu))
                .sum();
            let t = r.params().slope_rad.tan();
            let tail = r.params().rate_per_m * t * t
                / (4.0 * std::f64::consts::PI.powi(4) * 200f64.powi(3));
            assert_relative_eq!(body + tail, r.variance_m2(), max_relative = 1e-8);
        }
    }

    #[test]
    fn hwm_lambda_reproduces_untruncated_mean() {
        let lambda = hwm_lambda_for_mean(0.9144, 1.3);
        // hmax far out: truncation is negligible, so the mean is the untruncated one.
        let r = RidgeField::new(RidgeParams {
            h0_m: 0.9144,
            hmax_m: 12.0,
            lambda_per_m2: lambda,
            slope_rad: 0.4,
            rate_per_m: 0.005,
        })
        .unwrap();
        assert_relative_eq!(r.mean_ridge_height_m(), 1.3, max_relative = 1e-10);
    }

    #[test]
    fn asev_default_matches_its_documentation() {
        let r = RidgeField::asev_default();
        let p = r.params();
        assert_eq!(p.h0_m, 0.9144);
        assert_eq!(p.hmax_m, 1.524);
        assert_relative_eq!(p.slope_rad, 25f64.to_radians());
        assert_eq!(p.rate_per_m, 5e-3);
        let mean = r.mean_ridge_height_m();
        assert!(mean > 1.15 && mean < 1.2, "{mean}");
        // Half-bases 1.96–3.27 m, so the main lobe sits near 1/(2a) ≈ 0.15–0.25 cycles/m.
        assert_relative_eq!(r.half_base_m(1.524), 3.268, epsilon = 1e-3);
    }

    #[test]
    fn ridge_parameters_are_validated() {
        let ok = *RidgeField::asev_default().params();
        let cases = [
            RidgeParams { h0_m: -0.1, ..ok },
            RidgeParams {
                hmax_m: ok.h0_m,
                ..ok
            },
            RidgeParams {
                hmax_m: f64::NAN,
                ..ok
            },
            RidgeParams {
                lambda_per_m2: -1.0,
                ..ok
            },
            RidgeParams {
                lambda_per_m2: 1e4,
                ..ok
            },
            RidgeParams {
                slope_rad: 0.0,
                ..ok
            },
            RidgeParams {
                slope_rad: std::f64::consts::FRAC_PI_2,
                ..ok
            },
            RidgeParams {
                rate_per_m: 0.0,
                ..ok
            },
            RidgeParams {
                rate_per_m: f64::INFINITY,
                ..ok
            },
        ];
        for c in cases {
            assert!(
                matches!(RidgeField::new(c), Err(SpectrumError::InvalidRidge { .. })),
                "{c:?}"
            );
        }
        assert!(serde_json::from_str::<RidgeField>(
            r#"{"h0_m":1,"hmax_m":2,"lambda_per_m2":1,"slope_rad":0.4,"rate_per_m":0.01,"x":1}"#
        )
        .is_err());
    }

    #[test]
    fn tabulated_psd_validates_and_interpolates() {
        assert!(TabulatedPsd::new(vec![(0.1, 1.0)]).is_err());
        assert!(TabulatedPsd::new(vec![(0.1, 1.0), (0.1, 2.0)]).is_err());
        assert!(TabulatedPsd::new(vec![(0.2, 1.0), (0.1, 2.0)]).is_err());
        assert!(TabulatedPsd::new(vec![(0.1, 1.0), (0.2, -2.0)]).is_err());
        assert!(TabulatedPsd::new(vec![(-0.1, 1.0), (0.2, 2.0)]).is_err());
        assert!(TabulatedPsd::new(vec![(0.1, f64::NAN), (0.2, 2.0)]).is_err());
        assert!(matches!(
            TabulatedPsd::new(vec![(0.1, 1.0), (f64::INFINITY, 2.0)]),
            Err(SpectrumError::InvalidTable { .. })
        ));
        let t = TabulatedPsd::new(vec![(0.1, 1.0), (0.2, 3.0), (0.4, 1.0)]).unwrap();
        assert_eq!(t.density_m2_per_cycle_per_m(0.05), 0.0);
        assert_eq!(t.density_m2_per_cycle_per_m(0.5), 0.0);
        assert_eq!(t.density_m2_per_cycle_per_m(f64::NAN), 0.0);
        assert_relative_eq!(t.density_m2_per_cycle_per_m(0.1), 1.0);
        assert_relative_eq!(
            t.density_m2_per_cycle_per_m(0.15),
            2.0,
            max_relative = 1e-14
        );
        assert_relative_eq!(t.density_m2_per_cycle_per_m(0.2), 3.0);
        assert_relative_eq!(t.density_m2_per_cycle_per_m(0.3), 2.0, max_relative = 1e-14);
        assert_relative_eq!(t.density_m2_per_cycle_per_m(0.4), 1.0);
        assert_relative_eq!(t.variance_m2(), 0.2 + 0.4, max_relative = 1e-14);
    }

    /// In-place radix-2 FFT (forward, unnormalised).
    fn fft(x: &mut [Complex64]) {
        let n = x.len();
        assert!(n.is_power_of_two());
        let mut j = 0;
        for i in 1..n {
            let mut bit = n >> 1;
            while j & bit != 0 {
                j ^= bit;
                bit >>= 1;
            }
            j |= bit;
            if i < j {
                x.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let w = Complex64::from_polar(1.0, -std::f64::consts::TAU / len as f64);
            for start in (0..n).step_by(len) {
                let mut wk = Complex64::new(1.0, 0.0);
                for k in 0..len / 2 {
                    let (a, b) = (x[start + k], x[start + k + len / 2] * wk);
                    x[start + k] = a + b;
                    x[start + k + len / 2] = a - b;
                    wk *= w;
                }
            }
            len <<= 1;
        }
    }

    fn mean_and_standard_error(v: &[f64]) -> (f64, f64) {
        let n = v.len() as f64;
        let m = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
        (m, (var / n).sqrt())
    }

    /// 200 km of the default field sampled every 0.25 m.
    fn long_profile() -> (RidgeField, Vec<f64>, f64) {
        let r = RidgeField::asev_default();
        let mut rng = SplitMix(0x5EED_0F1C_E5EE_D000);
        let dx = 0.25;
        let z = r.simulate_profile_m(200_000.0, dx, &mut || rng.uniform());
        assert_eq!(z.len(), 800_000);
        (r, z, dx)
    }

    #[test]
    fn simulated_profile_has_the_predicted_mean_and_variance() {
        let (r, z, _) = long_profile();
        // 20 batches of 10 km: about 50 ridges each, independent because a ridge is < 7 m
        // wide, so the spread of batch values gives an honest standard error.
        let batches: Vec<(f64, f64)> = z
            .chunks(z.len() / 20)
            .map(|b| {
                let n = b.len() as f64;
                let m = b.iter().sum::<f64>() / n;
                (
                    m,
                    b.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0),
                )
            })
            .collect();
        let (var, var_se) =
            mean_and_standard_error(&batches.iter().map(|b| b.1).collect::<Vec<_>>());
        let (mean, mean_se) =
            mean_and_standard_error(&batches.iter().map(|b| b.0).collect::<Vec<_>>());
        assert!(
            (var - r.variance_m2()).abs() < 4.0 * var_se,
            "variance {var} ± {var_se} vs {}",
            r.variance_m2()
        );
        assert!(
            (mean - r.mean_elevation_m()).abs() < 4.0 * mean_se,
            "mean {mean} ± {mean_se} vs {}",
            r.mean_elevation_m()
        );
        // The tolerance must be a real constraint, not a few tens of percent.
        assert!(var_se < 0.05 * r.variance_m2());
    }

    #[test]
    fn simulated_profile_periodogram_matches_the_psd_in_bands() {
        let (r, z, dx) = long_profile();
        let n = 4096; // 1024 m segments: 195 non-overlapping, hence independent, averages
        let window: Vec<f64> = (0..n)
            .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
            .collect();
        let w2: f64 = window.iter().map(|w| w * w).sum();
        let dmu = 1.0 / (n as f64 * dx);
        let bands = [
            (0.02, 0.08),
            (0.08, 0.2),
            (0.2, 0.4),
            (0.4, 0.6),
            (0.6, 1.2),
        ];
        let mut per_segment: Vec<Vec<f64>> = vec![Vec::new(); bands.len()];
        for seg in z.chunks_exact(n) {
            let m = seg.iter().sum::<f64>() / n as f64;
            let mut x: Vec<Complex64> = seg
                .iter()
                .zip(&window)
                .map(|(v, w)| Complex64::new((v - m) * w, 0.0))
                .collect();
            fft(&mut x);
            for (b, &(lo, hi)) in bands.iter().enumerate() {
                let power: f64 = (1..n / 2)
                    .filter(|&k| (k as f64 * dmu) >= lo && (k as f64 * dmu) < hi)
                    .map(|k| 2.0 * dx * x[k].norm_sqr() / w2 * dmu)
                    .sum();
                per_segment[b].push(power);
            }
        }
        let fs = 1.0 / dx;
        for (b, &(lo, hi)) in bands.iter().enumerate() {
            // Point sampling folds S(m·fs ± μ) onto μ; include it (≤ 1% in the top band).
            let theory: f64 = panel_nodes(&[lo, hi], 0.01, 8)
                .iter()
                .map(|&(mu, w)| {
                    let folded: f64 = (1..=20)
                        .map(|m| {
                            let c = m as f64 * fs;
                            r.density_m2_per_cycle_per_m(c - mu)
                                + r.density_m2_per_cycle_per_m(c + mu)
                        })
                        .sum();
                    w * (r.density_m2_per_cycle_per_m(mu) + folded)
                })
                .sum();
            let (est, se) = mean_and_standard_error(&per_segment[b]);
            // Each segment holds ~5 ridges, so single-segment band powers scatter by ~70%;
            // 195 averages bring the standard error to ≈5% of the band power (seed used:
            // deviations +1…+4%, all bands sharing this record's 4% surplus of ridges).
            // Both 4 SE and a flat 15% must hold.
            assert!(
                (est - theory).abs() < 4.0 * se && (est - theory).abs() < 0.15 * theory,
                "band {lo}-{hi}: {est} ± {se} vs {theory}"
            );
        }
    }
}
