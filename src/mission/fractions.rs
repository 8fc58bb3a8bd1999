//! The `fractions` section of a mission file: the share of operating time on water and on
//! terrain, and of the water time on and off cushion (Lavis & Bartholomew 1975, seed 003
//! §II.D: P_w, P_t, P_on, P_off). Each pair sums to one.

use crate::error::Result;
use crate::validate::Fields;
use serde::Deserialize;

use crate::validate::Q;

/// `fractions` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FractionsIn {
    /// Of the operating time, on water.
    pub water: Q,
    /// Of the operating time, on terrain.
    pub terrain: Q,
    /// Of the water time.
    pub on_cushion: Q,
    /// Of the water time, hull-borne.
    pub off_cushion: Q,
}

/// The validated fractions of operating time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fractions {
    /// P_w: on water.
    pub water: f64,
    /// P_t: on terrain (P_w + P_t = 1).
    pub terrain: f64,
    /// P_on: on cushion, of the water time.
    pub on_cushion: f64,
    /// P_off: off cushion (hull-borne), of the water time (P_on + P_off = 1).
    pub off_cushion: f64,
}

impl Fractions {
    /// Each fraction a probability, each pair summing to one.
    pub(crate) fn new(v: &Fields, f: &FractionsIn) -> Result<Fractions> {
        let water = v.probability(&f.water, "fractions.water")?;
        let terrain = v.probability(&f.terrain, "fractions.terrain")?;
        v.sums_to_one(
            &f.water,
            "fractions.water + fractions.terrain",
            water + terrain,
        )?;
        let on_cushion = v.probability(&f.on_cushion, "fractions.on_cushion")?;
        let off_cushion = v.probability(&f.off_cushion, "fractions.off_cushion")?;
        v.sums_to_one(
            &f.on_cushion,
            "fractions.on_cushion + fractions.off_cushion",
            on_cushion + off_cushion,
        )?;
        Ok(Fractions {
            water,
            terrain,
            on_cushion,
            off_cushion,
        })
    }
}
