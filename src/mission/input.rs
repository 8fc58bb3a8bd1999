//! The mission file as written (raw serde). Validated in `super::Mission::from_yaml`.

use crate::units::{RawQuantity, UnitSystem};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::BTreeMap;

pub type Q = Spanned<RawQuantity>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MissionFile {
    pub name: String,
    /// Craft file, relative to the mission file.
    pub craft: Spanned<String>,
    /// Plain numbers in this file are in these units (default: the craft file's).
    #[serde(default)]
    pub units: Option<UnitSystem>,
    /// Operating hours per design exceedance (default 50 h, MIL-A-8866).
    #[serde(default)]
    pub return_period: Option<Q>,
    pub fractions: FractionsIn,
    #[serde(default)]
    pub speed_limit: Option<SpeedLimitIn>,
    pub regimes: RegimesIn,
    #[serde(default)]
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
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FractionsIn {
    pub water: Q,
    pub terrain: Q,
    /// Of the water time.
    pub on_cushion: Q,
    pub off_cushion: Q,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLimitIn {
    /// Significant wave heights, increasing.
    pub wave_height: Vec<Q>,
    /// The craft's highest speed in each.
    pub max_speed: Vec<Q>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StationsIn {
    /// Count of evenly spaced stations from x = 0 to L.
    #[serde(default)]
    pub along: Option<Spanned<usize>>,
    /// Count of evenly spaced stations from y = −B/2 to B/2.
    #[serde(default)]
    pub across: Option<Spanned<usize>>,
    /// Or a list of x (from the aft edge), lengths; excludes `along`.
    #[serde(default)]
    pub at_x: Option<Spanned<Vec<Q>>>,
    /// Or a list of y (from the centreline), lengths; excludes `across`.
    #[serde(default)]
    pub at_y: Option<Spanned<Vec<Q>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegimesIn {
    #[serde(default)]
    pub on_cushion_water: Option<WaterRegimeIn>,
    #[serde(default)]
    pub off_cushion_water: Option<WaterRegimeIn>,
    #[serde(default)]
    pub on_cushion_terrain: Option<TerrainRegimeIn>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterRegimeIn {
    /// pierson_moskowitz (default) or bretschneider / jonswap with a peak-period rule.
    #[serde(default)]
    pub spectrum: Option<SpectrumIn>,
    pub envelope: EnvelopeIn,
    pub headings: BTreeMap<String, Q>,
    pub weights: BTreeMap<String, Q>,
    /// Hull-borne heave damping ratio (off-cushion only; default 0.2).
    #[serde(default)]
    pub heave_damping_ratio: Option<Q>,
    /// Off-cushion only: sectional-load transfer functions as a CSV beside the mission,
    /// used instead of the built-in floating-hull model (see `mission::tftable`).
    #[serde(default)]
    pub transfer_functions: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum SpectrumIn {
    PiersonMoskowitz {},
    /// Tp = coefficient × √Hs (Hs in m, Tp in s), e.g. 4.9 for developing seas.
    Bretschneider {
        tp_per_sqrt_hs: Q,
    },
    Jonswap {
        tp_per_sqrt_hs: Q,
        gamma: Q,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeIn {
    /// Cell edges in speed, increasing.
    #[serde(default)]
    pub speed_edges: Vec<Q>,
    /// Cell edges in significant wave height, increasing.
    #[serde(default)]
    pub wave_height_edges: Vec<Q>,
    /// Joint probabilities: one row per wave-height band (lowest first), one column per speed band.
    #[serde(default)]
    pub probability: Vec<Vec<Q>>,
    /// Or a CSV beside the mission: columns speed_lo, speed_hi, hs_lo, hs_hi, probability
    /// (in the mission's units, or with unit suffixes in the header, e.g. speed_lo_kn, hs_lo_ft).
    #[serde(default)]
    pub csv: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerrainRegimeIn {
    pub speed: Q,
    pub terrain: TerrainIn,
    pub headings: BTreeMap<String, Q>,
    pub weights: BTreeMap<String, Q>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
#[allow(clippy::large_enum_variant)] // parsed once per file; boxing would only obscure the schema
pub enum TerrainIn {
    /// Arctic ridge field (truncated-Gaussian heights, Poisson spacings, triangular ridges).
    Ridges {
        min_height: Q,
        max_height: Q,
        mean_height: Q,
        /// Sail side slope; a plain number is degrees.
        side_slope: Q,
        /// Mean distance between ridge centres (exponential spacings).
        mean_spacing: Q,
    },
    /// Tabulated PSD: spatial frequency (cycles per length unit) and density (length² per
    /// cycle per length unit).
    Table {
        cycles_per_length: Vec<Q>,
        density: Vec<Q>,
    },
}
