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
//! Ridges may overlap; they then add, as shot noise does.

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
    pub fn density_m2_per_cycle_per_m(&self, mu_cycles_per_m: f64) -> f64 {
        if !(mu_cycles_per_m >= 0.0) {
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

    /// Profile variance about its mean, m²: ν E_h[(2/3) h² a] = (2ν/(3 tan α)) E[h³].
    pub fn variance_m2(&self) -> f64 {
        2.0 * self.params.rate_per_m * self.mean_h3_m3 / (3.0 * self.tan_slope)
    }

    /// Mean height of the traversed ridges E[h] on [h0, hmax], m.
    pub fn mean_ridge_height_m(&self) -> f64 {
        self.mean_h_m
    }

    /// Mean profile elevation ν E[h a] (ridge area per metre of track), m.
    pub fn mean_elevation_m(&self) -> f64 {
        self.params.rate_per_m * self.mean_h2_m2 / self.tan_slope
    }

    /// Spatial frequencies [0, μ_knee, μ_hi] for quadrature.
    ///
    /// Below μ_knee = 0.1/a_max the spectrum is flat (sinc⁴ ≥ 0.97) and carries energy
    /// ≈ S(0)·μ, so the grid must start at zero, with uniform panels. Above the main lobe
    /// S = 2ν tan²α E[sin⁴(πaμ)]/(π⁴μ⁴) and the height spread averages sin⁴ to 3/8, so the
    /// energy above M is ν tan²α/(4π⁴M³); setting it to half of `tail_fraction` of the
    /// variance gives M³ = 3 tan³α / (4π⁴ tail_fraction E[h³]).
    pub(crate) fn breakpoints_cycles_per_m(&self, tail_fraction: f64) -> [f64; 3] {
        let t = self.tan_slope;
        let knee = 0.1 / self.half_base_m(self.params.hmax_m);
        let m3 = 3.0 * t.powi(3)
            / (4.0 * std::f64::consts::PI.powi(4) * tail_fraction * self.mean_h3_m3);
        [0.0, knee, m3.cbrt().max(2.0 * knee)]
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
            if i > 0 && !(mu > rows[i - 1].0) {
                return fail(format!("row {i}: frequency {mu} does not increase"));
            }
        }
        Ok(Self { rows })
    }

    pub fn rows(&self) -> &[(f64, f64)] {
        &self.rows
    }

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
    Ridges(RidgeField),
    Tabulated(TabulatedPsd),
}

impl TerrainSpectrum {
    pub fn density_m2_per_cycle_per_m(&self, mu_cycles_per_m: f64) -> f64 {
        match self {
            Self::Ridges(r) => r.density_m2_per_cycle_per_m(mu_cycles_per_m),
            Self::Tabulated(t) => t.density_m2_per_cycle_per_m(mu_cycles_per_m),
        }
    }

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
            Self::Tabulated(t) => t.rows.iter().map(|r| r.0).collect(),
        }
    }
}
