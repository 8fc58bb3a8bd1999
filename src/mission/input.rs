//! The mission file as written (raw serde): the top level, each section's raw form in the
//! section's own module (`fractions`, `speed_limit`, `regimes`, `terrain`, `envelope`,
//! `stations`, `options`). Validated in `super::Mission::from_yaml`.

use super::fractions::FractionsIn;
use super::regimes::RegimesIn;
use super::speed_limit::SpeedLimitIn;
use super::stations::StationsIn;
use crate::error::Spanned;
use crate::units::UnitSystem;
use crate::validate::Q;
use serde::Deserialize;

/// The whole mission file as written.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub(crate) struct MissionFile {
    /// The mission's name (the default output directory `out/<name>`).
    pub name: String,
    /// Craft file, relative to the mission file.
    pub craft: Spanned<String>,
    /// Plain numbers in this file are in these units (default: the craft file's).
    #[serde(default)]
    pub units: Option<UnitSystem>,
    /// Operating hours per design exceedance (default 50 h, MIL-A-8866).
    #[serde(default)]
    pub return_period: Option<Q>,
    /// Shares of operating time (`fractions` section).
    pub fractions: FractionsIn,
    #[serde(default)]
    /// The speed-in-waves limit (`speed_limit` section).
    pub speed_limit: Option<SpeedLimitIn>,
    /// The operating regimes (`regimes` section).
    pub regimes: RegimesIn,
    #[serde(default)]
    /// Where loads are computed (`stations` section; default 41 along, 21 across).
    pub stations: Option<StationsIn>,
    /// How the seaway level is spread along the hull: full (default, the long-term sum at
    /// every station), k_sigma_most_severe or k_sigma_most_frequent (the paper's shortcut).
    #[serde(default)]
    pub seaway_levels: Option<Spanned<String>>,
    /// Combination rule for the envelopes: consistent (default) or paper.
    #[serde(default)]
    pub combination: Option<Spanned<String>>,
    /// Structural-dynamic modal superposition: signed (paper, default), absolute_sum, srss.
    #[serde(default)]
    pub modal_combination: Option<Spanned<String>>,
    /// Landing deceleration a (default 2 g): contact load factor n = 1 + a/g.
    #[serde(default)]
    pub landing_deceleration: Option<Q>,
    /// Whether an oblique heading χ (0° < χ < 180°) stands for waves from either side, its
    /// probability split between χ and −χ (default true).
    #[serde(default)]
    pub headings_from_both_sides: Option<bool>,
    /// The frequency grid of the sea regimes' spectral sums (default ln_step 0.05, 4 points
    /// per panel, tail fraction 1e-7); terrain regimes keep their own (ln_step 0.1).
    #[serde(default)]
    pub frequency_grid: Option<FrequencyGridIn>,
    /// The nonlinear simulation's linearity map (`acv-loads linearity`) and the tolerance
    /// that judge the on-cushion water conditions (default: the relative-motion rule of thumb).
    #[serde(default)]
    pub linearity: Option<super::linearity_table::LinearityIn>,
}

/// The JSON Schema of the mission file (see `docs/input-format.md`), as `acv-loads schema
/// mission` prints it.
pub fn schema() -> String {
    crate::validate::json_schema_of::<MissionFile>(
        "acv-loads mission file",
        "A mission for acv-loads: the craft file, the operating fractions, regimes and options. A number is plain (in the file's `units`, else the craft's) or a string with its unit (\"35 kn\"). See docs/input-format.md.",
    )
}

/// `frequency_grid:` the quadrature of the sea regimes' spectral sums (Lavis & Bartholomew
/// 1975 Eq. 14 as a sum over absolute wave frequency), each key optional with its default.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequencyGridIn {
    /// Panel width as a step in ln(frequency), Δω/ω (default 0.05; 1e-6 to 1).
    #[serde(default)]
    pub ln_step: Option<Spanned<f64>>,
    /// Gauss–Legendre points per panel (default 4; 1 to 64).
    #[serde(default)]
    pub points_per_panel: Option<Spanned<usize>>,
    /// Fraction of the spectrum's variance left outside the grid, both tails together
    /// (default 1e-7; 1e-15 to 1e-3).
    #[serde(default)]
    pub tail_fraction: Option<Spanned<f64>>,
}
