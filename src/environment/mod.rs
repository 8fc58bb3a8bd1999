//! The random input a craft meets: a long-crested seaway or a terrain profile (short-crested
//! seas spread a seaway over direction, [`spreading`]).
//!
//! Source: Lavis & Bartholomew (1975), "Rational dynamic loads analysis for ACV in random
//! seaway or terrain", Eqs 14–15: a response variance is ∫ |H(ω_e)|² S dω over the input's
//! absolute frequency, with the transfer function evaluated at the encounter frequency. Sea
//! spectral families follow Ochi & Moran (1979); terrain ridges follow Hibler, Weeks & Mock.
//!
//! Conventions: SI, one-sided spectra. Heading χ is the angle between the craft's course and
//! the direction the waves travel towards: χ = π head seas, 0 following, π/2 beam. The input
//! is discretised into [`Component`]s whose `weight_m2` sums to the input variance, so that
//! σ² = Σ weight·|H(ω_e, k)|² for any linear response.

pub mod grid;
pub mod measured;
pub mod ochi_hubble;
pub mod sea;
pub mod spreading;
pub mod terrain;

pub use grid::{FrequencyGrid, GridSpec, Node};
pub use measured::MeasuredSpectrum;
pub use sea::{bretschneider_t1_over_tp, bretschneider_tz_over_tp, SeaFamily, SeaSpectrum, G_MPS2};
pub use spreading::{ComponentSource, ShortCrested, Spreading};
pub use terrain::{
    hwm_lambda_for_mean, RidgeField, RidgeParams, TabulatedPsd, TabulatedRows, TerrainSpectrum,
};

use serde::{Deserialize, Serialize};

/// Why a spectrum, grid or encounter could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectrumError {
    /// A significant wave height that is not a positive length.
    #[error("significant wave height must be finite and > 0 m, got {hs_m}")]
    InvalidHs {
        /// The value given, m.
        hs_m: f64,
    },
    /// A spectral period that is not a positive time.
    #[error("period {name} must be finite and > 0 s, got {period_s}")]
    InvalidPeriod {
        /// Which period (`Tp`, `T1`…).
        name: &'static str,
        /// The value given, s.
        period_s: f64,
    },
    /// A JONSWAP γ outside [1, 100].
    #[error("JONSWAP peak enhancement gamma must be finite and in [1, 100], got {gamma}")]
    InvalidGamma {
        /// The value given.
        gamma: f64,
    },
    /// A ridge-terrain parameter outside its range.
    #[error("ridge parameter {name} = {value}: {reason}")]
    InvalidRidge {
        /// The parameter.
        name: &'static str,
        /// The value given (SI).
        value: f64,
        /// What is expected.
        reason: &'static str,
    },
    /// A tabulated terrain PSD that cannot be used.
    #[error("terrain PSD table: {reason}")]
    InvalidTable {
        /// What is wrong with it.
        reason: String,
    },
    /// A measured sea-spectrum table that cannot be used.
    #[error("sea spectrum table: {reason}")]
    InvalidSeaTable {
        /// What is wrong with it.
        reason: String,
    },
    /// A frequency-grid parameter outside its range.
    #[error("grid parameter {name} = {value}: {reason}")]
    InvalidGrid {
        /// The parameter.
        name: &'static str,
        /// The value given (SI).
        value: f64,
        /// What is expected.
        reason: &'static str,
    },
    /// A speed that is negative or not finite.
    #[error("speed must be finite and >= 0 m/s, got {speed_mps}")]
    InvalidSpeed {
        /// The value given, m/s.
        speed_mps: f64,
    },
    /// A heading that is not finite.
    #[error("heading must be finite, got {heading_rad} rad")]
    InvalidHeading {
        /// The value given, rad.
        heading_rad: f64,
    },
    /// A directional-spreading parameter outside its range.
    #[error("directional spreading {name} = {value}: {reason}")]
    InvalidSpreading {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is expected.
        reason: &'static str,
    },
    /// A terrain met at zero speed or from a heading that never crosses it.
    #[error(
        "terrain needs speed > 0 and a heading with pi/2 < |heading| <= pi (no encounter otherwise), \
         got {speed_mps} m/s at {heading_rad} rad"
    )]
    NoTerrainEncounter {
        /// The speed, m/s.
        speed_mps: f64,
        /// The heading, rad.
        heading_rad: f64,
    },
}

impl From<SpectrumError> for crate::error::Error {
    fn from(e: SpectrumError) -> Self {
        crate::error::Error::Spectrum(Box::new(e))
    }
}

/// One discrete component of the input as the moving craft meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Absolute frequency: ω in rad/s for sea, μ in cycles/m for terrain.
    pub abs_freq: f64,
    /// Wavenumber magnitude |k|, rad/m.
    pub k_rad_per_m: f64,
    /// Wavenumber along the craft's course (positive when the input travels the same way).
    pub kx_rad_per_m: f64,
    /// Wavenumber across the course (toward starboard), rad/m.
    pub ky_rad_per_m: f64,
    /// Signed encounter frequency, rad/s; negative in following seas faster than the waves.
    pub omega_e_rad_s: f64,
    /// Spectral density times quadrature weight, m².
    pub weight_m2: f64,
}

/// A seaway or a terrain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "environment", content = "spectrum", rename_all = "snake_case")]
pub enum Environment {
    /// Waves, by their sea spectrum.
    Sea(SeaSpectrum),
    /// A fixed terrain profile, by its roughness spectrum.
    Terrain(TerrainSpectrum),
}

impl Environment {
    /// Input variance, m²: m0 for sea, the profile variance for terrain.
    pub fn variance_m2(&self) -> f64 {
        match self {
            Self::Sea(s) => s.m0_m2(),
            Self::Terrain(t) => t.variance_m2(),
        }
    }

    /// The input discretised by `grid` for a craft at `speed_mps` on `heading_rad`.
    ///
    /// Sea (deep water): k = ω²/g, ω_e = ω − kU cos χ, any heading. Terrain: k = 2πμ,
    /// ω_e = −kU cos χ; it needs U > 0 and π/2 < χ ≤ π, because terrain does not travel, so a
    /// following heading only duplicates a head one and beam gives no encounter at all.
    pub fn components(
        &self,
        speed_mps: f64,
        heading_rad: f64,
        grid: &GridSpec,
    ) -> Result<Vec<Component>, SpectrumError> {
        grid.validate()?;
        check_motion(speed_mps, heading_rad)?;
        let (cos_chi, sin_chi) = (heading_rad.cos(), heading_rad.sin());
        match self {
            Self::Sea(s) => sea_components(&FrequencyGrid::new(s, grid)?, speed_mps, heading_rad),
            Self::Terrain(t) => {
                // Terrain is met head-on or obliquely from either side: π/2 < |χ| ≤ π.
                let ok = speed_mps > 0.0
                    && heading_rad.abs() > std::f64::consts::FRAC_PI_2
                    && heading_rad.abs() <= std::f64::consts::PI;
                if !ok {
                    return Err(SpectrumError::NoTerrainEncounter {
                        speed_mps,
                        heading_rad,
                    });
                }
                let nodes = grid::panel_nodes(
                    &t.breakpoints_cycles_per_m(grid.tail_fraction),
                    grid.ln_step,
                    grid.points_per_panel,
                );
                Ok(nodes
                    .into_iter()
                    .map(|(mu, w)| {
                        let k = std::f64::consts::TAU * mu;
                        Component {
                            abs_freq: mu,
                            k_rad_per_m: k,
                            kx_rad_per_m: k * cos_chi,
                            ky_rad_per_m: k * sin_chi,
                            omega_e_rad_s: -k * speed_mps * cos_chi,
                            weight_m2: w * t.density_m2_per_cycle_per_m(mu),
                        }
                    })
                    .collect())
            }
        }
    }
}

/// A speed and heading a craft can be met at: finite, the speed not negative.
fn check_motion(speed_mps: f64, heading_rad: f64) -> Result<(), SpectrumError> {
    if !(speed_mps.is_finite() && speed_mps >= 0.0) {
        return Err(SpectrumError::InvalidSpeed { speed_mps });
    }
    if !heading_rad.is_finite() {
        return Err(SpectrumError::InvalidHeading { heading_rad });
    }
    Ok(())
}

/// A sea's components ([`Environment::components`]) on its frequency grid, built once:
/// a mission's conditions of one sea state (every speed, heading and weight) share it.
/// Deep water: k = ω²/g, ω_e = ω − kU cos χ.
pub fn sea_components(
    grid: &FrequencyGrid,
    speed_mps: f64,
    heading_rad: f64,
) -> Result<Vec<Component>, SpectrumError> {
    check_motion(speed_mps, heading_rad)?;
    Ok(grid
        .nodes()
        .iter()
        .map(|n| {
            let e = crate::dynamics::Encounter::deep_water(n.omega_rad_s, speed_mps, heading_rad);
            Component {
                abs_freq: n.omega_rad_s,
                k_rad_per_m: n.omega_rad_s * n.omega_rad_s / G_MPS2,
                kx_rad_per_m: e.kx_rad_per_m,
                ky_rad_per_m: e.ky_rad_per_m,
                omega_e_rad_s: e.omega_e_rad_s,
                weight_m2: n.weight_m2,
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn seas() -> Vec<SeaSpectrum> {
        vec![
            SeaSpectrum::pierson_moskowitz(2.0).unwrap(),
            SeaSpectrum::bretschneider(1.0, 5.0).unwrap(),
            SeaSpectrum::jonswap(3.0, 9.0, 3.3).unwrap(),
            SeaSpectrum::jonswap(1.5, 6.0, 7.0).unwrap(),
            SeaSpectrum::ochi_hubble(4.0, ochi_hubble::OchiHubbleMember::MostProbable).unwrap(),
            SeaSpectrum::ochi_hubble(2.0, ochi_hubble::OchiHubbleMember::Bounding(10)).unwrap(),
            SeaSpectrum::ochi_hubble(6.0, ochi_hubble::OchiHubbleMember::Bounding(6)).unwrap(),
        ]
    }

    fn terrains() -> Vec<TerrainSpectrum> {
        vec![
            TerrainSpectrum::Ridges(RidgeField::asev_default()),
            TerrainSpectrum::Ridges(
                RidgeField::new(RidgeParams {
                    h0_m: 0.5,
                    hmax_m: 3.0,
                    lambda_per_m2: 0.3,
                    slope_rad: 30f64.to_radians(),
                    rate_per_m: 0.02,
                })
                .unwrap(),
            ),
            TerrainSpectrum::Tabulated(
                TabulatedPsd::new(vec![(0.0, 0.1), (0.05, 0.08), (0.2, 0.01), (1.0, 0.0)]).unwrap(),
            ),
        ]
    }

    /// |H|² of a unit-gain damped oscillator driven at encounter frequency.
    fn oscillator(omega_n: f64, zeta: f64) -> impl Fn(f64) -> f64 {
        move |w: f64| {
            let r = w / omega_n;
            1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2))
        }
    }

    fn variance(c: &[Component], h2: impl Fn(f64) -> f64) -> f64 {
        c.iter().map(|c| c.weight_m2 * h2(c.omega_e_rad_s)).sum()
    }

    #[test]
    fn default_sea_grid_reproduces_m0() {
        for s in seas() {
            let g = FrequencyGrid::new(&s, &GridSpec::default()).unwrap();
            let m0 = g.integrate(|_| 1.0);
            assert_relative_eq!(m0, s.m0_m2(), max_relative = 1e-6);
            // The truncation is the designed 1e-7, not quadrature noise.
            assert!((s.m0_m2() - m0) / s.m0_m2() < 1.2e-7);
            assert!((s.m0_m2() - m0) / s.m0_m2() > 0.8e-7);
        }
    }

    #[test]
    fn sea_tail_bounds_leave_the_stated_energy() {
        for s in seas() {
            for tail in [1e-3, 1e-7, 1e-12] {
                let b = s.breakpoints_rad_s(tail);
                let (lo, wp, hi) = (b[0], s.peak_omega_rad_s(), b[b.len() - 1]);
                // Fine quadrature of the tails themselves; beyond 1e4·hi lies < 1e-16 of m0.
                let tail_energy = |a: f64, b: f64| -> f64 {
                    grid::panel_nodes(&[a, b], 1e-3, 8)
                        .iter()
                        .map(|&(w, q)| q * s.density(w))
                        .sum()
                };
                let m0 = s.m0_m2();
                let below = tail_energy(0.05 * wp, lo) / m0;
                let above = tail_energy(hi, 1e4 * hi) / m0;
                // The peak factor γ^r is not quite 1 at the 1e-3 lower bound; elsewhere exact.
                assert_relative_eq!(below, 0.5 * tail, max_relative = 1e-3);
                assert_relative_eq!(above, 0.5 * tail, max_relative = 1e-6);
            }
        }
    }

    #[test]
    fn sea_resonant_response_converges_on_refinement() {
        for s in seas() {
            let wp = s.peak_omega_rad_s();
            for (speed, heading) in [(0.0, PI), (20.0, PI), (10.0, 0.0), (15.0, FRAC_PI_2)] {
                for omega_n in [wp, 2.0 * wp] {
                    let h2 = oscillator(omega_n, 0.1);
                    let env = Environment::Sea(s.clone());
                    let spec = GridSpec::default();
                    let v0 = variance(&env.components(speed, heading, &spec).unwrap(), &h2);
                    let v1 = variance(
                        &env.components(speed, heading, &spec.refined()).unwrap(),
                        &h2,
                    );
                    assert!(
                        ((v1 - v0) / v1).abs() < 1e-3,
                        "{s:?} U={speed} chi={heading} wn={omega_n}: {v0} vs {v1}"
                    );
                }
            }
        }
    }

    #[test]
    fn frequency_grid_refine_halves_the_step() {
        let s = SeaSpectrum::jonswap(3.0, 9.0, 3.3).unwrap();
        let g = FrequencyGrid::new(&s, &GridSpec::default()).unwrap();
        let r = g.refine();
        assert_eq!(r.spec().ln_step, 0.5 * g.spec().ln_step);
        assert!(r.nodes().len() >= 2 * g.nodes().len() - 2 * g.spec().points_per_panel);
        assert_relative_eq!(
            r.integrate(|_| 1.0),
            g.integrate(|_| 1.0),
            max_relative = 1e-8
        );
        let h2 = oscillator(s.peak_omega_rad_s(), 0.1);
        let (a, b) = (g.integrate(&h2), r.integrate(&h2));
        assert!(((a - b) / b).abs() < 1e-3);
    }

    #[test]
    fn sea_components_follow_deep_water_encounter() {
        let s = SeaSpectrum::bretschneider(2.0, 8.0).unwrap();
        let env = Environment::Sea(s);
        let u = 15.0;
        for chi in [0.0, 0.7, FRAC_PI_2, 2.5, PI] {
            let c = env.components(u, chi, &GridSpec::default()).unwrap();
            for c in &c {
                let w = c.abs_freq;
                let k = w * w / G_MPS2;
                assert_relative_eq!(c.k_rad_per_m, k, max_relative = 1e-14);
                assert_relative_eq!(c.kx_rad_per_m, k * chi.cos(), epsilon = 1e-14 * k);
                assert_relative_eq!(c.ky_rad_per_m, k * chi.sin(), epsilon = 1e-14 * k);
                assert_relative_eq!(
                    c.omega_e_rad_s,
                    w - k * u * chi.cos(),
                    epsilon = 1e-12 * (1.0 + w)
                );
            }
        }
        // Following sea overtaken by the craft: the sign is kept.
        let c = env.components(u, 0.0, &GridSpec::default()).unwrap();
        assert!(c.iter().any(|c| c.omega_e_rad_s < 0.0));
        assert!(c.iter().any(|c| c.omega_e_rad_s > 0.0));
    }

    #[test]
    fn terrain_components_sum_to_variance_and_converge() {
        for t in terrains() {
            let env = Environment::Terrain(t.clone());
            let c = env.components(10.0, PI, &GridSpec::default()).unwrap();
            let total: f64 = c.iter().map(|c| c.weight_m2).sum();
            assert_relative_eq!(total, t.variance_m2(), max_relative = 1e-6);
            // Resonance at the encounter frequency of the main ridge lobe and twice it.
            for omega_n in [1.0, 2.5] {
                for zeta in [0.1, 0.05] {
                    let h2 = oscillator(omega_n, zeta);
                    let spec = GridSpec::default();
                    let v0 = variance(&c, &h2);
                    let v1 = variance(&env.components(10.0, PI, &spec.refined()).unwrap(), &h2);
                    assert!(((v1 - v0) / v1).abs() < 1e-3, "{t:?}: {v0} vs {v1}");
                }
            }
        }
    }

    #[test]
    fn terrain_components_follow_encounter() {
        let env = Environment::Terrain(terrains().remove(0));
        let (u, chi) = (12.0, 2.0);
        for c in env.components(u, chi, &GridSpec::default()).unwrap() {
            let k = std::f64::consts::TAU * c.abs_freq;
            assert_relative_eq!(c.k_rad_per_m, k, max_relative = 1e-14);
            assert_relative_eq!(c.omega_e_rad_s, -c.kx_rad_per_m * u, max_relative = 1e-14);
            assert!(c.omega_e_rad_s >= 0.0);
        }
    }

    #[test]
    fn terrain_rejects_headings_without_encounter() {
        let env = Environment::Terrain(terrains().remove(0));
        let g = GridSpec::default();
        for chi in [
            0.0,
            1.0,
            FRAC_PI_2,
            -FRAC_PI_2,
            -1.0,
            PI + 1e-9,
            -PI - 1e-9,
            4.0,
        ] {
            assert!(matches!(
                env.components(10.0, chi, &g),
                Err(SpectrumError::NoTerrainEncounter { .. })
            ));
        }
        assert!(env.components(0.0, PI, &g).is_err());
        assert!(env.components(10.0, PI, &g).is_ok());
        assert!(env.components(10.0, FRAC_PI_2 + 1e-6, &g).is_ok());
        // From the other side (starboard): −χ.
        assert!(env.components(10.0, -0.75 * PI, &g).is_ok());
        assert!(env.components(10.0, -PI, &g).is_ok());
    }

    #[test]
    fn components_reject_bad_speed_heading_and_grid() {
        let env = Environment::Sea(SeaSpectrum::pierson_moskowitz(1.0).unwrap());
        let g = GridSpec::default();
        assert!(matches!(
            env.components(-1.0, PI, &g),
            Err(SpectrumError::InvalidSpeed { .. })
        ));
        assert!(env.components(f64::NAN, PI, &g).is_err());
        assert!(matches!(
            env.components(1.0, f64::INFINITY, &g),
            Err(SpectrumError::InvalidHeading { .. })
        ));
        let bad = GridSpec {
            points_per_panel: 0,
            ..g
        };
        assert!(matches!(
            env.components(1.0, PI, &bad),
            Err(SpectrumError::InvalidGrid { .. })
        ));
    }

    #[test]
    fn environment_serde_round_trip() {
        for env in seas()
            .into_iter()
            .map(Environment::Sea)
            .chain(terrains().into_iter().map(Environment::Terrain))
        {
            let json = serde_json::to_string(&env).unwrap();
            let back: Environment = serde_json::from_str(&json).unwrap();
            assert_eq!(back, env, "{json}");
        }
    }

    proptest::proptest! {
        #![proptest_config(crate::proptest_config::config(64))]
        #[test]
        fn any_sea_grid_holds_m0(hs in 0.1f64..15.0, tp in 2.0f64..25.0, gamma in 1.0f64..10.0) {
            let s = SeaSpectrum::jonswap(hs, tp, gamma).unwrap();
            let g = FrequencyGrid::new(&s, &GridSpec::default()).unwrap();
            let rel = (g.integrate(|_| 1.0) - s.m0_m2()) / s.m0_m2();
            proptest::prop_assert!(rel.abs() < 1e-6, "rel {}", rel);
        }
    }
}
