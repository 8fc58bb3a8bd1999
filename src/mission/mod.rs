//! Missions: the operating profile of Lavis & Bartholomew (1975) §II.D and the conditions it implies.
//!
//! Source: Lavis & Bartholomew 1975: water/terrain fractions P_w, P_t; on/off
//! cushion fractions P_on, P_off; joint speed–significant-height envelopes per regime with
//! each cell's probability placed at its upper-right corner (highest speed, highest wave
//! height) for conservatism; heading probabilities (Table 1) and weight-condition
//! probabilities (Table 2). A condition's probability is the product
//! P(regime) · P(cell) · P(heading) · P(weight) (DESIGN §6).
//!
//! The library reads no files: `Mission::from_yaml` takes a resolver that returns the text
//! of a file named relative to the mission (the craft file, envelope CSVs).
//!
//! Each section of the mission file has its own module with its raw serde form and its
//! validation (`fractions`, `speed_limit`, `regimes`, `terrain`, `envelope`, `stations`,
//! `options`); the stages after reading are `run` (seaway statistics), `design` (design
//! loads) and, outside this module, `report`.

pub mod condition_map;
pub mod design;
pub mod envelope;
pub mod fractions;
pub mod input;
pub mod limit;
pub mod linearity_table;
pub(crate) mod options;
pub mod regimes;
pub mod run;
pub mod short_term;
pub mod speed_limit;
pub mod stations;
pub mod terrain;
pub mod tftable;

use crate::craft::Craft;
use crate::error::{Result, Source};
pub use envelope::Cell;
use input::MissionFile;
pub use regimes::{HullBorneModel, Regime, RegimeSpec, SeaRule, Surface};
pub use speed_limit::SpeedLimitPoint;
pub use stations::StationChoice;

/// The validated mission.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// The mission's name (the default output directory `out/<name>`).
    pub name: String,
    /// The craft, read from the file the mission names.
    pub craft: Craft,
    /// The craft file as the resolver named it.
    pub craft_file: String,
    /// Operating hours per design exceedance (default 50).
    pub return_period_h: f64,
    /// The described regimes with their fractions of operating time.
    pub regimes: Vec<RegimeSpec>,
    /// The speed-in-waves limit, by increasing Hs (empty: none).
    pub speed_limit: Vec<SpeedLimitPoint>,
    /// Longitudinal stations asked for (x from the aft edge); both ends, the mid-section and
    /// the c.g. of every weight condition are added (`run::Mission::station_lists`).
    pub stations_along: StationChoice,
    /// Transverse stations asked for (y from the centreline); both sides and y = 0 are added.
    pub stations_across: StationChoice,
    /// How the seaway levels at the stations are found (`seaway_levels`, default full).
    pub seaway_levels: run::SeawayLevels,
    /// How static, slam and seaway combine into the envelopes (default consistent).
    pub combination: crate::combine::Rule,
    /// How the structural-dynamic modes superpose (default signed).
    pub modal_combination: crate::slam::modes::ModalCombination,
    /// Landing deceleration a, m/s² (default 2 g): contact load factor n = 1 + a/g.
    pub landing_deceleration_mps2: f64,
    /// Each oblique heading's probability is split between waves from port (χ) and from
    /// starboard (−χ): a symmetric craft then gets symmetric loads and bow-corner slams.
    pub headings_from_both_sides: bool,
    /// The frequency grid of the sea regimes (`frequency_grid`, default `GridSpec::default()`).
    pub frequency_grid: crate::environment::GridSpec,
    /// The nonlinear simulation's linearity map that judges the on-cushion water conditions
    /// (`linearity`; none: the relative-motion rule of thumb).
    pub linearity: Option<linearity_table::LinearityTable>,
    /// The craft file's and the mission file's values outside their plausible range (each
    /// inside its hard bound), craft first, in file order.
    pub warnings: Vec<crate::warning::Warning>,
}

pub use crate::validate::PROBABILITY_TOLERANCE;

/// Returns the text of a file named relative to the mission file, and the name to show for it.
pub type Resolver<'a> = dyn FnMut(&str) -> std::result::Result<(String, String), String> + 'a;

impl Mission {
    /// Reads and validates a mission file: `file` names it in messages, `resolve` returns
    /// the text of a file it names (the craft file, envelope CSVs, transfer tables). Every
    /// section validates itself (its own module); errors name the field, line and column.
    pub fn from_yaml(file: &str, text: &str, resolve: &mut Resolver<'_>) -> Result<Mission> {
        let src = Source::new(file);
        let raw: MissionFile = src.parse_yaml(text)?;
        let (craft_name, craft_text) = resolve(&raw.craft.value).map_err(|e| {
            src.invalid(
                &raw.craft,
                "craft",
                format!("cannot read the craft file `{}`: {e}", raw.craft.value),
            )
        })?;
        let (craft, mut warnings) = crate::read_craft_with_warnings(&craft_name, &craft_text)?;
        let units = raw.units.unwrap_or(craft.units);
        let v = crate::validate::Fields::new(&src, units);
        let return_period_h = options::return_period_h(&v, raw.return_period.as_ref())?;
        let f = fractions::Fractions::new(&v, &raw.fractions)?;
        let speed_limit = speed_limit::speed_limit(&v, raw.speed_limit.as_ref())?;
        let regimes = regimes::regimes(&v, &raw.regimes, &f, &craft, resolve)?;
        let (stations_along, stations_across) =
            stations::stations(&v, raw.stations.as_ref(), craft.length_m, craft.beam_m)?;
        let opts = options::Options::new(
            &v,
            options::OptionsIn {
                seaway_levels: raw.seaway_levels.as_ref(),
                combination: raw.combination.as_ref(),
                modal_combination: raw.modal_combination.as_ref(),
                landing_deceleration: raw.landing_deceleration.as_ref(),
            },
            craft.gravity_mps2,
        )?;
        let frequency_grid = options::frequency_grid(&v, raw.frequency_grid.as_ref())?;
        let linearity = linearity_table::linearity(&v, raw.linearity.as_ref(), resolve)?;
        warnings.extend(v.into_warnings());
        Ok(Mission {
            name: raw.name,
            craft,
            craft_file: craft_name,
            return_period_h,
            regimes,
            speed_limit,
            stations_along,
            stations_across,
            seaway_levels: opts.seaway_levels,
            combination: opts.combination,
            modal_combination: opts.modal_combination,
            landing_deceleration_mps2: opts.landing_deceleration_mps2,
            headings_from_both_sides: raw.headings_from_both_sides.unwrap_or(true),
            frequency_grid,
            linearity,
            warnings,
        })
    }

    /// The craft's highest speed in a significant height (linear between table rows, the
    /// last row's speed beyond it); None without a table.
    pub fn speed_limit_mps(&self, hs_m: f64) -> Option<f64> {
        let t = &self.speed_limit;
        if t.is_empty() {
            return None;
        }
        if hs_m <= t[0].hs_m {
            return Some(t[0].max_speed_mps);
        }
        for w in t.windows(2) {
            if hs_m <= w[1].hs_m {
                let f = (hs_m - w[0].hs_m) / (w[1].hs_m - w[0].hs_m);
                return Some(w[0].max_speed_mps + f * (w[1].max_speed_mps - w[0].max_speed_mps));
            }
        }
        t.last().map(|r| r.max_speed_mps)
    }
}
