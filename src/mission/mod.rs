//! Missions: the operating profile of seed 003 §II.D and the conditions it implies.
//!
//! Source: Lavis & Bartholomew 1975 (seed 003): water/terrain fractions P_w, P_t; on/off
//! cushion fractions P_on, P_off; joint speed–significant-height envelopes per regime with
//! each cell's probability placed at its upper-right corner (highest speed, highest wave
//! height) for conservatism; heading probabilities (Table 1) and weight-condition
//! probabilities (Table 2). A condition's probability is the product
//! P(regime) · P(cell) · P(heading) · P(weight) (DESIGN §6).
//!
//! The library reads no files: `Mission::from_yaml` takes a resolver that returns the text
//! of a file named relative to the mission (the craft file, envelope CSVs).

pub mod input;
pub mod limit;
pub mod run;
pub mod tftable;

use crate::craft::Craft;
use crate::environment::{RidgeField, RidgeParams, SeaSpectrum, TabulatedPsd, TerrainSpectrum};
use crate::error::{Error, Result, Source};
use crate::units::{Dim, UnitSystem};
use input::{EnvelopeIn, MissionFile, SpectrumIn, TerrainIn, Q};
use serde_saphyr::Spanned;
use std::collections::BTreeMap;

/// The three operating regimes of seed 003.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    OffCushionWater,
    OnCushionWater,
    OnCushionTerrain,
}

impl Regime {
    pub fn name(self) -> &'static str {
        match self {
            Regime::OffCushionWater => "off_cushion_water",
            Regime::OnCushionWater => "on_cushion_water",
            Regime::OnCushionTerrain => "on_cushion_terrain",
        }
    }
}

/// How a water regime's spectrum follows the cell's significant height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SeaRule {
    PiersonMoskowitz,
    Bretschneider { tp_per_sqrt_hs: f64 },
    Jonswap { tp_per_sqrt_hs: f64, gamma: f64 },
}

impl SeaRule {
    pub fn spectrum(&self, hs_m: f64) -> Result<SeaSpectrum> {
        let r = match *self {
            SeaRule::PiersonMoskowitz => SeaSpectrum::pierson_moskowitz(hs_m),
            SeaRule::Bretschneider { tp_per_sqrt_hs } => {
                SeaSpectrum::bretschneider(hs_m, tp_per_sqrt_hs * hs_m.sqrt())
            }
            SeaRule::Jonswap {
                tp_per_sqrt_hs,
                gamma,
            } => SeaSpectrum::jonswap(hs_m, tp_per_sqrt_hs * hs_m.sqrt(), gamma),
        };
        r.map_err(|e| Error::Request(e.to_string()))
    }
    pub fn describe(&self) -> String {
        match self {
            SeaRule::PiersonMoskowitz => "Pierson-Moskowitz (Hs only)".into(),
            SeaRule::Bretschneider { tp_per_sqrt_hs } => {
                format!("Bretschneider, Tp = {tp_per_sqrt_hs} sqrt(Hs[m]) s")
            }
            SeaRule::Jonswap {
                tp_per_sqrt_hs,
                gamma,
            } => format!("JONSWAP gamma {gamma}, Tp = {tp_per_sqrt_hs} sqrt(Hs[m]) s"),
        }
    }
}

/// One envelope cell, evaluated at its upper-right corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub probability: f64,
    pub speed_lo_mps: f64,
    pub speed_hi_mps: f64,
    pub hs_lo_m: f64,
    pub hs_hi_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Surface {
    Sea {
        rule: SeaRule,
        cells: Vec<Cell>,
    },
    Terrain {
        spectrum: TerrainSpectrum,
        speed_mps: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct RegimeSpec {
    pub regime: Regime,
    /// P_w·P_on, P_w·P_off or P_t.
    pub fraction: f64,
    pub surface: Surface,
    /// (heading rad, probability).
    pub headings_rad: Vec<(f64, f64)>,
    /// (weight condition index, probability).
    pub weights: Vec<(usize, f64)>,
    pub heave_damping_ratio: f64,
    /// User transfer functions replacing the model (hull-borne regime only).
    pub table: Option<tftable::TransferTable>,
}

/// One point of the speed-in-waves limit: the highest speed at a significant wave height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedLimitPoint {
    pub hs_m: f64,
    pub max_speed_mps: f64,
}

/// The validated mission.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    pub name: String,
    pub craft: Craft,
    pub craft_file: String,
    pub return_period_h: f64,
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
    pub combination: crate::combine::Rule,
    pub modal_combination: crate::slam::modes::ModalCombination,
    pub landing_deceleration_mps2: f64,
    /// Each oblique heading's probability is split between waves from port (χ) and from
    /// starboard (−χ): a symmetric craft then gets symmetric loads and bow-corner slams.
    pub headings_from_both_sides: bool,
}

/// The stations of one direction as the mission file gives them.
#[derive(Debug, Clone, PartialEq)]
pub enum StationChoice {
    /// Evenly spaced, both ends included (`stations.along` / `stations.across`).
    Count(usize),
    /// At these positions, m, user axes (`stations.at_x` / `stations.at_y`), as written.
    At(Vec<f64>),
}

pub use crate::validate::PROBABILITY_TOLERANCE;

/// Returns the text of a file named relative to the mission file, and the name to show for it.
pub type Resolver<'a> = dyn FnMut(&str) -> std::result::Result<(String, String), String> + 'a;

impl Mission {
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
        let craft = crate::read_craft(&craft_name, &craft_text)?;
        let units = raw.units.unwrap_or(craft.units);
        let v = crate::validate::Fields { src: &src, units };

        let return_period_h = match &raw.return_period {
            // Operating hours: a plain number is hours, whatever the unit system.
            // A quoted "50" too (regression `quoted_return_period_is_hours`: was 50 s).
            Some(q) => match q.value.unitless() {
                Some(h) if h > 0.0 && h.is_finite() => h,
                _ => v.positive(q, Dim::Time, "return_period")? / 3600.0,
            },
            None => 50.0,
        };
        let f = &raw.fractions;
        let p_w = v.probability(&f.water, "fractions.water")?;
        let p_t = v.probability(&f.terrain, "fractions.terrain")?;
        v.sums_to_one(&f.water, "fractions.water + fractions.terrain", p_w + p_t)?;
        let p_on = v.probability(&f.on_cushion, "fractions.on_cushion")?;
        let p_off = v.probability(&f.off_cushion, "fractions.off_cushion")?;
        v.sums_to_one(
            &f.on_cushion,
            "fractions.on_cushion + fractions.off_cushion",
            p_on + p_off,
        )?;

        let mut speed_limit = Vec::new();
        if let Some(sl) = &raw.speed_limit {
            if sl.wave_height.len() != sl.max_speed.len() || sl.wave_height.is_empty() {
                return Err(src.invalid_file(
                    "speed_limit",
                    "needs as many max_speed values as wave_height values, at least one",
                ));
            }
            for (i, (h, s)) in sl.wave_height.iter().zip(&sl.max_speed).enumerate() {
                let hv =
                    v.non_negative(h, Dim::Length, &format!("speed_limit.wave_height[{i}]"))?;
                let sv = v.non_negative(s, Dim::Speed, &format!("speed_limit.max_speed[{i}]"))?;
                if let Some(&SpeedLimitPoint { hs_m: hp, .. }) = speed_limit.last() {
                    if hv <= hp {
                        return Err(src.invalid(
                            h,
                            "speed_limit.wave_height",
                            "wave heights must increase",
                        ));
                    }
                }
                speed_limit.push(SpeedLimitPoint {
                    hs_m: hv,
                    max_speed_mps: sv,
                });
            }
        }

        let mut regimes = Vec::new();
        let r = &raw.regimes;
        let water_regimes = [
            (Regime::OnCushionWater, &r.on_cushion_water, p_w * p_on),
            (Regime::OffCushionWater, &r.off_cushion_water, p_w * p_off),
        ];
        for (regime, spec, fraction) in water_regimes {
            let name = regime.name();
            match spec {
                None if fraction > 0.0 => {
                    return Err(src.invalid_file(
                        &format!("regimes.{name}"),
                        format!("the fractions give this regime {fraction:.4} of the operating time, but it is not described"),
                    ))
                }
                None => {}
                Some(w) => {
                    let rule = match &w.spectrum {
                        None | Some(SpectrumIn::PiersonMoskowitz {}) => SeaRule::PiersonMoskowitz,
                        Some(SpectrumIn::Bretschneider { tp_per_sqrt_hs }) => SeaRule::Bretschneider {
                            tp_per_sqrt_hs: v.positive(tp_per_sqrt_hs, Dim::Dimensionless, &format!("regimes.{name}.spectrum.tp_per_sqrt_hs"))?,
                        },
                        Some(SpectrumIn::Jonswap { tp_per_sqrt_hs, gamma }) => SeaRule::Jonswap {
                            tp_per_sqrt_hs: v.positive(tp_per_sqrt_hs, Dim::Dimensionless, &format!("regimes.{name}.spectrum.tp_per_sqrt_hs"))?,
                            gamma: {
                                let g = v.positive(gamma, Dim::Dimensionless, &format!("regimes.{name}.spectrum.gamma"))?;
                                if !(1.0..=100.0).contains(&g) {
                                    return Err(src.invalid(gamma, &format!("regimes.{name}.spectrum.gamma"), format!("JONSWAP peak enhancement must lie in [1, 100], got {g}")));
                                }
                                g
                            },
                        },
                    };
                    let cells = envelope(&v, &w.envelope, name, resolve)?;
                    let heave_damping_ratio = match &w.heave_damping_ratio {
                        Some(q) => v.positive(q, Dim::Dimensionless, &format!("regimes.{name}.heave_damping_ratio"))?,
                        None => 0.2,
                    };
                    let headings = headings(&v, &w.headings, name, false)?;
                    let table = match &w.transfer_functions {
                        None => None,
                        Some(p) if regime != Regime::OffCushionWater => {
                            return Err(src.invalid(p, &format!("regimes.{name}.transfer_functions"), "a transfer-function table replaces the hull-borne model only: give it under off_cushion_water"));
                        }
                        Some(p) => {
                            let (tname, text) = resolve(&p.value).map_err(|e| src.invalid(p, &format!("regimes.{name}.transfer_functions"), format!("cannot read `{}`: {e}", p.value)))?;
                            let t = tftable::TransferTable::parse(&tname, &text, units)?;
                            let degs: Vec<f64> = headings.iter().map(|h| h.0.to_degrees()).collect();
                            t.check_headings(&degs).map_err(|m| src.invalid(p, &format!("regimes.{name}.transfer_functions"), m))?;
                            Some(t)
                        }
                    };
                    regimes.push(RegimeSpec {
                        regime,
                        fraction,
                        surface: Surface::Sea { rule, cells },
                        headings_rad: headings,
                        weights: weights(&v, &craft, &w.weights, name)?,
                        heave_damping_ratio,
                        table,
                    });
                }
            }
        }
        match &r.on_cushion_terrain {
            None if p_t > 0.0 => {
                return Err(src.invalid_file(
                    "regimes.on_cushion_terrain",
                    format!("fractions.terrain is {p_t} but no terrain regime is described"),
                ))
            }
            None => {}
            Some(t) => {
                let name = "on_cushion_terrain";
                let spectrum = match &t.terrain {
                    TerrainIn::Ridges {
                        min_height,
                        max_height,
                        mean_height,
                        side_slope,
                        mean_spacing,
                    } => {
                        let h0 = v.positive(
                            min_height,
                            Dim::Length,
                            "regimes.on_cushion_terrain.terrain.ridges.min_height",
                        )?;
                        let hmax = v.positive(
                            max_height,
                            Dim::Length,
                            "regimes.on_cushion_terrain.terrain.ridges.max_height",
                        )?;
                        let mean = v.positive(
                            mean_height,
                            Dim::Length,
                            "regimes.on_cushion_terrain.terrain.ridges.mean_height",
                        )?;
                        if mean <= h0 {
                            return Err(src.invalid(mean_height, "regimes.on_cushion_terrain.terrain.ridges.mean_height", "the mean ridge height of the surveyed population must exceed the cut-off min_height"));
                        }
                        let slope = side_slope
                            .value
                            .to_si(Dim::Angle, UnitSystem::Si)
                            .map_err(|m| src.invalid(side_slope, "side_slope", m))?;
                        // A plain number is degrees: engineers quote sail angles in degrees.
                        let slope = if side_slope.value.unitless().is_some() {
                            slope.to_radians()
                        } else {
                            slope
                        };
                        let spacing = v.positive(
                            mean_spacing,
                            Dim::Length,
                            "regimes.on_cushion_terrain.terrain.ridges.mean_spacing",
                        )?;
                        // The shot-noise field superposes ridges; it describes isolated
                        // ridges on level ice only while a mean ridge fits in a mean gap.
                        let base_m = 2.0 * mean / slope.tan();
                        if slope > 0.0 && slope < std::f64::consts::FRAC_PI_2 && spacing < base_m {
                            let u = v.units;
                            return Err(src.invalid(
                                mean_spacing,
                                "regimes.on_cushion_terrain.terrain.ridges.mean_spacing",
                                format!(
                                    "a mean spacing of {} {l} is less than the base width of a mean-height ridge, 2 h̄ / tan(side_slope) = {} {l}: the ridges would overlap, which the isolated-ridge model does not describe",
                                    crate::fmt::fmt_sig(Dim::Length.from_si(spacing, u)),
                                    crate::fmt::fmt_sig(Dim::Length.from_si(base_m, u)),
                                    l = Dim::Length.label(u),
                                ),
                            ));
                        }
                        let per_m = 1.0 / spacing;
                        let params = RidgeParams {
                            h0_m: h0,
                            hmax_m: hmax,
                            lambda_per_m2: crate::environment::hwm_lambda_for_mean(h0, mean),
                            slope_rad: slope,
                            rate_per_m: per_m,
                        };
                        TerrainSpectrum::Ridges(RidgeField::new(params).map_err(|e| {
                            src.invalid(
                                min_height,
                                "regimes.on_cushion_terrain.terrain.ridges",
                                e.to_string(),
                            )
                        })?)
                    }
                    TerrainIn::Table {
                        cycles_per_length,
                        density,
                    } => {
                        if cycles_per_length.len() != density.len() {
                            return Err(src.invalid_file(
                                "regimes.on_cushion_terrain.terrain.table",
                                "needs as many densities as frequencies",
                            ));
                        }
                        let lf = Dim::Length.factor(units);
                        let mut rows = Vec::new();
                        for (m, d) in cycles_per_length.iter().zip(density) {
                            let mu = v.non_negative(
                                m,
                                Dim::Dimensionless,
                                "terrain.table.cycles_per_length",
                            )? / lf;
                            let s =
                                v.non_negative(d, Dim::Dimensionless, "terrain.table.density")?
                                    * lf
                                    * lf
                                    * lf;
                            rows.push((mu, s));
                        }
                        TerrainSpectrum::Tabulated(TabulatedPsd::new(rows).map_err(|e| {
                            src.invalid_file(
                                "regimes.on_cushion_terrain.terrain.table",
                                e.to_string(),
                            )
                        })?)
                    }
                };
                let speed = v.positive(&t.speed, Dim::Speed, "regimes.on_cushion_terrain.speed")?;
                regimes.push(RegimeSpec {
                    regime: Regime::OnCushionTerrain,
                    fraction: p_t,
                    surface: Surface::Terrain {
                        spectrum,
                        speed_mps: speed,
                    },
                    headings_rad: headings(&v, &t.headings, name, true)?,
                    weights: weights(&v, &craft, &t.weights, name)?,
                    heave_damping_ratio: 0.2,
                    table: None,
                });
            }
        }

        // Mid-length and each c.g. are added to the list anyway.
        let count = |given: &Option<Spanned<usize>>, default: usize, field: &str| match given {
            None => Ok(default),
            Some(n) if crate::loads::STATION_COUNTS.contains(&n.value) => Ok(n.value),
            Some(n) => Err(src.invalid(
                n,
                field,
                format!(
                    "expected a whole number of stations from 2 (the two free ends) to {}; got {}",
                    crate::loads::STATION_COUNTS.end(),
                    n.value
                ),
            )),
        };
        // A list in the file's lengths, each inside the hull (the bounds in the file's units).
        let list = |given: &Spanned<Vec<Q>>, field: &str, axis: &str, lo: f64, hi: f64| {
            if given.value.is_empty() {
                return Err(src.invalid(
                    given,
                    field,
                    "give at least one station (both ends, the mid-section and each c.g. are added anyway)",
                ));
            }
            let u = v.units;
            let show = |x: f64| crate::fmt::fmt_sig(Dim::Length.from_si(x, u));
            let l = Dim::Length.label(u);
            let tol = 1e-9 * (hi - lo);
            let mut out = Vec::with_capacity(given.value.len());
            for (i, q) in given.value.iter().enumerate() {
                let f = format!("{field}[{i}]");
                let x = v.q(q, Dim::Length, &f)?;
                if !(lo - tol..=hi + tol).contains(&x) {
                    let bounds = if axis == "x" {
                        format!("0 to {} {l} from the aft edge", show(hi))
                    } else {
                        format!("{} to {} {l} from the centreline", show(lo), show(hi))
                    };
                    return Err(src.invalid(
                        q,
                        &f,
                        format!(
                            "station {axis} = {} {l} lies outside the hull ({bounds})",
                            show(x)
                        ),
                    ));
                }
                out.push(x.clamp(lo, hi));
            }
            Ok(out)
        };
        // Per direction a count or a list, not both.
        let choose = |n: &Option<Spanned<usize>>,
                      at: &Option<Spanned<Vec<Q>>>,
                      (count_field, list_field): (&str, &str),
                      default: usize,
                      (axis, lo, hi): (&str, f64, f64)| {
            match (n, at) {
            (Some(_), Some(a)) => Err(src.invalid(
                a,
                list_field,
                format!("give either `{count_field}` (a count of evenly spaced stations) or `{list_field}` (a list of positions), not both"),
            )),
            (_, Some(a)) => Ok(StationChoice::At(list(a, list_field, axis, lo, hi)?)),
            (n, None) => Ok(StationChoice::Count(count(n, default, count_field)?)),
        }
        };
        let (l, half_b) = (craft.length_m, craft.beam_m / 2.0);
        let (stations_along, stations_across) = match &raw.stations {
            Some(s) => (
                choose(
                    &s.along,
                    &s.at_x,
                    ("stations.along", "stations.at_x"),
                    41,
                    ("x", 0.0, l),
                )?,
                choose(
                    &s.across,
                    &s.at_y,
                    ("stations.across", "stations.at_y"),
                    21,
                    ("y", -half_b, half_b),
                )?,
            ),
            None => (StationChoice::Count(41), StationChoice::Count(21)),
        };
        let seaway_levels = match &raw.seaway_levels {
            None => run::SeawayLevels::Full,
            Some(s) => match s.value.as_str() {
                "full" => run::SeawayLevels::Full,
                "k_sigma_most_severe" => run::SeawayLevels::KSigmaMostSevere,
                "k_sigma_most_frequent" => run::SeawayLevels::KSigmaMostFrequent,
                other => {
                    return Err(src.invalid(
                        s,
                        "seaway_levels",
                        format!("`{other}` is not one of full (default), k_sigma_most_severe, k_sigma_most_frequent"),
                    ))
                }
            },
        };
        let combination = match &raw.combination {
            None => crate::combine::Rule::Consistent,
            Some(s) => match s.value.as_str() {
                "consistent" => crate::combine::Rule::Consistent,
                "paper" => crate::combine::Rule::Paper,
                other => {
                    return Err(src.invalid(
                        s,
                        "combination",
                        format!("`{other}` is not a rule; use `consistent` (default) or `paper`"),
                    ))
                }
            },
        };
        let modal_combination = match &raw.modal_combination {
            None => crate::slam::modes::ModalCombination::Signed,
            Some(s) => match s.value.as_str() {
                "signed" => crate::slam::modes::ModalCombination::Signed,
                "absolute_sum" => crate::slam::modes::ModalCombination::AbsoluteSum,
                "srss" => crate::slam::modes::ModalCombination::Srss,
                other => {
                    return Err(src.invalid(
                        s,
                        "modal_combination",
                        format!("`{other}` is not one of signed, absolute_sum, srss"),
                    ))
                }
            },
        };
        let landing_deceleration_mps2 = match &raw.landing_deceleration {
            Some(q) => v.non_negative(q, Dim::Acceleration, "landing_deceleration")?,
            None => 2.0 * craft.gravity_mps2,
        };
        Ok(Mission {
            name: raw.name,
            craft,
            craft_file: craft_name,
            return_period_h,
            regimes,
            speed_limit,
            stations_along,
            stations_across,
            seaway_levels,
            combination,
            modal_combination,
            landing_deceleration_mps2,
            headings_from_both_sides: raw.headings_from_both_sides.unwrap_or(true),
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

fn headings(
    v: &crate::validate::Fields,
    map: &BTreeMap<String, Q>,
    regime: &str,
    terrain: bool,
) -> Result<Vec<(f64, f64)>> {
    let field = format!("regimes.{regime}.headings");
    let mut out = Vec::new();
    let mut sum = 0.0;
    let mut first: Option<&Q> = None;
    for (k, q) in map {
        first.get_or_insert(q);
        let deg: f64 = k.trim().parse().map_err(|_| {
            v.src.invalid(
                q,
                &field,
                format!("heading `{k}` is not a number of degrees"),
            )
        })?;
        if !(0.0..=180.0).contains(&deg) {
            return Err(v.src.invalid(
                q,
                &field,
                format!("heading {deg}° is outside 0–180° (180 head, 90 beam, 0 following)"),
            ));
        }
        let p = v.probability(q, &format!("{field}.{k}"))?;
        if terrain && p > 0.0 && deg <= 90.0 {
            return Err(v.src.invalid(
                q,
                &field,
                format!("terrain at heading {deg}°: a stationary surface gives no encounter at beam heading, and a following heading only repeats a head one — use 90° < heading ≤ 180°"),
            ));
        }
        sum += p;
        if p > 0.0 {
            out.push((deg.to_radians(), p));
        }
    }
    match first {
        None => Err(v.src.invalid_file(&field, "no headings given")),
        Some(q) => {
            v.sums_to_one(q, &field, sum)?;
            Ok(out)
        }
    }
}

fn weights(
    v: &crate::validate::Fields,
    craft: &Craft,
    map: &BTreeMap<String, Q>,
    regime: &str,
) -> Result<Vec<(usize, f64)>> {
    let field = format!("regimes.{regime}.weights");
    let mut out = Vec::new();
    let mut sum = 0.0;
    let mut first: Option<&Q> = None;
    // In the craft's order, so conditions enumerate the same way every run.
    for (k, q) in map {
        first.get_or_insert(q);
        let idx = craft
            .conditions
            .iter()
            .position(|c| c == k)
            .ok_or_else(|| {
                v.src.invalid(
                    q,
                    &field,
                    format!(
                        "weight condition `{k}` is not defined by the craft; it defines {}",
                        craft.conditions.join(", ")
                    ),
                )
            })?;
        let p = v.probability(q, &format!("{field}.{k}"))?;
        sum += p;
        if p > 0.0 {
            out.push((idx, p));
        }
    }
    out.sort_by_key(|w| w.0);
    match first {
        None => Err(v.src.invalid_file(&field, "no weight conditions given")),
        Some(q) => {
            v.sums_to_one(q, &field, sum)?;
            Ok(out)
        }
    }
}

fn envelope(
    v: &crate::validate::Fields,
    e: &EnvelopeIn,
    regime: &str,
    resolve: &mut Resolver<'_>,
) -> Result<Vec<Cell>> {
    let field = format!("regimes.{regime}.envelope");
    let cells = match &e.csv {
        Some(path) => envelope_csv(v, path, &field, resolve)?,
        None => {
            let edges = |qs: &[Q], dim: Dim, what: &str| -> Result<Vec<f64>> {
                let mut out: Vec<f64> = Vec::new();
                for (i, q) in qs.iter().enumerate() {
                    let x = v.non_negative(q, dim, &format!("{field}.{what}[{i}]"))?;
                    if let Some(&p) = out.last() {
                        if x <= p {
                            return Err(v.src.invalid(
                                q,
                                &format!("{field}.{what}"),
                                "cell edges must increase",
                            ));
                        }
                    }
                    out.push(x);
                }
                if out.len() < 2 {
                    return Err(v.src.invalid_file(
                        &format!("{field}.{what}"),
                        "give at least two edges (one band)",
                    ));
                }
                Ok(out)
            };
            let se = edges(&e.speed_edges, Dim::Speed, "speed_edges")?;
            let he = edges(&e.wave_height_edges, Dim::Length, "wave_height_edges")?;
            if e.probability.len() != he.len() - 1 {
                return Err(v.src.invalid_file(
                    &format!("{field}.probability"),
                    format!(
                        "needs one row per wave-height band ({}), got {}",
                        he.len() - 1,
                        e.probability.len()
                    ),
                ));
            }
            let mut cells = Vec::new();
            for (i, row) in e.probability.iter().enumerate() {
                if row.len() != se.len() - 1 {
                    return Err(v.src.invalid_file(
                        &format!("{field}.probability[{i}]"),
                        format!(
                            "needs one value per speed band ({}), got {}",
                            se.len() - 1,
                            row.len()
                        ),
                    ));
                }
                for (j, q) in row.iter().enumerate() {
                    let p = v.probability(q, &format!("{field}.probability[{i}][{j}]"))?;
                    if p > 0.0 {
                        cells.push(Cell {
                            probability: p,
                            speed_lo_mps: se[j],
                            speed_hi_mps: se[j + 1],
                            hs_lo_m: he[i],
                            hs_hi_m: he[i + 1],
                        });
                    }
                }
            }
            cells
        }
    };
    let sum: f64 = cells.iter().map(|c| c.probability).sum();
    if (sum - 1.0).abs() > PROBABILITY_TOLERANCE {
        let message = format!("the cell probabilities sum to {sum:.9}, not 1");
        return Err(match e.probability.first().and_then(|row| row.first()) {
            // Point at the matrix where the file holds it; a CSV envelope names its file.
            Some(first) => v
                .src
                .invalid(first, &format!("{field}.probability"), message),
            None => match &e.csv {
                Some(path) => v.src.invalid(path, &format!("{field}.csv"), message),
                None => v.src.invalid_file(&format!("{field}.probability"), message),
            },
        });
    }
    for c in &cells {
        if c.hs_hi_m <= 0.0 {
            return Err(v.src.invalid_file(&field, "a cell with non-zero probability has zero significant wave height at its upper edge"));
        }
    }
    Ok(cells)
}

fn envelope_csv(
    v: &crate::validate::Fields,
    path: &Spanned<String>,
    field: &str,
    resolve: &mut Resolver<'_>,
) -> Result<Vec<Cell>> {
    let (name, text) = resolve(&path.value).map_err(|e| {
        v.src
            .invalid(path, field, format!("cannot read `{}`: {e}", path.value))
    })?;
    let bad = |line: usize, msg: String| {
        crate::validate::csv_error(&name, "envelope csv", line as u64, msg)
    };
    let mut rdr = crate::validate::csv_reader(&text);
    let headers = rdr.headers().map_err(|e| bad(1, e.to_string()))?.clone();
    let col = |prefix: &str| -> Result<(usize, Dim, Option<&'static str>)> {
        let (i, h) = headers
            .iter()
            .enumerate()
            .find(|(_, h)| h.starts_with(prefix))
            .ok_or_else(|| bad(1, format!("no `{prefix}…` column; expected speed_lo, speed_hi, hs_lo, hs_hi, probability")))?;
        let unit = h.strip_prefix(prefix).unwrap_or("").trim_start_matches('_');
        let dim = if prefix.starts_with("speed") {
            Dim::Speed
        } else if prefix.starts_with("hs") {
            Dim::Length
        } else {
            Dim::Dimensionless
        };
        let unit: Option<&'static str> = match unit {
            "" => None,
            "kn" => Some("kn"),
            "ft_s" => Some("ft/s"),
            "m_s" => Some("m/s"),
            "ft" => Some("ft"),
            "m" => Some("m"),
            other => {
                return Err(bad(
                    1,
                    format!(
                        "column `{h}`: unit suffix `{other}` not understood (kn, ft_s, m_s, ft, m)"
                    ),
                ))
            }
        };
        Ok((i, dim, unit))
    };
    let cols = [
        col("speed_lo")?,
        col("speed_hi")?,
        col("hs_lo")?,
        col("hs_hi")?,
        col("probability")?,
    ];
    let mut cells = Vec::new();
    for (n, rec) in rdr.records().enumerate() {
        let line = rec
            .as_ref()
            .ok()
            .and_then(|r| r.position())
            .map(|p| p.line() as usize)
            .unwrap_or(n + 2);
        let rec = rec.map_err(|e| bad(line, e.to_string()))?;
        let mut vals = [0.0; 5];
        for (k, (i, dim, unit)) in cols.iter().enumerate() {
            let cell = rec.get(*i).unwrap_or("");
            let x: f64 = cell.parse().map_err(|_| {
                bad(
                    line,
                    format!(
                        "`{cell}` in column {} is not a number",
                        headers.get(*i).unwrap_or("?")
                    ),
                )
            })?;
            let si = match unit {
                Some(u) => dim
                    .parse_si(&format!("{x} {u}"))
                    .map_err(|m| bad(line, m))?,
                None => x * dim.factor(v.units),
            };
            if !(si.is_finite() && si >= 0.0) {
                return Err(bad(
                    line,
                    format!(
                        "`{cell}` in column {} must be a non-negative number",
                        headers.get(*i).unwrap_or("?")
                    ),
                ));
            }
            vals[k] = si;
        }
        if vals[1] < vals[0] || vals[3] < vals[2] {
            return Err(bad(
                line,
                "a cell's upper edge is below its lower edge".into(),
            ));
        }
        if vals[4] > 0.0 {
            cells.push(Cell {
                probability: vals[4],
                speed_lo_mps: vals[0],
                speed_hi_mps: vals[1],
                hs_lo_m: vals[2],
                hs_hi_m: vals[3],
            });
        }
    }
    Ok(cells)
}
