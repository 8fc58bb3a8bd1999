//! `summary.json`: the headline numbers of every stage of a mission, as a serde
//! serialisation of the structs below.
//!
//! Formatting only: the values come from the mission, its seaway statistics
//! ([`MissionResult`]) and its design loads ([`DesignLoads`]), converted to the report's
//! unit system. Keys do not depend on the unit system: every dimensional number is a
//! [`Quantity`], written `{"unit": "lb·ft", "value": …}`, and a number written bare is a
//! count, an index, a probability or a ratio (docs/input-format.md §4.8). Keys are written
//! in alphabetical order (the file is written through [`serde_json::Value`]).

use super::mission::MissionReport;
use super::num;
use crate::loads::LoadKind;
use crate::loads::PerKind;
use crate::mission::design::{extreme, DesignLoads, KSigma};
use crate::mission::limit::PointSlam;
use crate::mission::run::MissionResult;
use crate::mission::Mission;
use crate::slam::cases::ModeSummary;
use crate::units::{Dim, UnitSystem, KNOT_MPS};
use serde::Serialize;
use serde_json::Value;

/// A number in the report's units, with its unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quantity {
    /// The value, in `unit`.
    pub value: f64,
    /// The unit symbol as the printed tables write it (`lb·ft`, `N·m`, `ft`, `kn`, `deg`…).
    pub unit: &'static str,
}

impl Quantity {
    /// An SI value of dimension `dim` converted to `units`.
    fn of(v_si: f64, dim: Dim, units: UnitSystem) -> Quantity {
        Quantity {
            value: dim.from_si(v_si, units),
            unit: dim.label(units),
        }
    }

    /// A value whose unit does not change with the unit system (kn, deg, s, h).
    fn fixed(value: f64, unit: &'static str) -> Quantity {
        Quantity { value, unit }
    }
}

/// A station along (`x`, from the cushion's aft edge) or across (`y`, from the
/// centreline) the hull.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Station {
    /// `x` for the longitudinal loads, `y` for the transverse ones.
    pub axis: &'static str,
    /// The station's coordinate, in `unit`.
    pub value: f64,
    /// The length unit.
    pub unit: &'static str,
}

impl Station {
    /// Station `i` of the stations `kind` is given at.
    fn of(r: &MissionResult, kind: LoadKind, i: usize, u: UnitSystem) -> Station {
        let (axis, s) = if kind.is_transverse() {
            ("y", &r.stations_y_m)
        } else {
            ("x", &r.stations_x_m)
        };
        let q = Quantity::of(s[i], Dim::Length, u);
        Station {
            axis,
            value: q.value,
            unit: q.unit,
        }
    }
}

/// The whole `summary.json` (without `provenance`, which the CLI adds).
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct Summary {
    /// Mission name.
    pub mission: String,
    /// Craft name.
    pub craft: String,
    /// Output unit system: `us` or `si`.
    pub units: &'static str,
    /// Return period of the design level, h.
    pub return_period: Quantity,
    /// Its inverse, the target exceedance rate, 1/h.
    pub target_rate: Quantity,
    /// Number of operating conditions.
    pub conditions: usize,
    /// Conditions evaluated at the regime's speed limit instead of their cell's speed.
    pub conditions_evaluated_at_speed_limit: usize,
    /// Wave frequencies the model could not be solved at, summed over the conditions.
    pub failed_frequencies: usize,
    /// The frequency-grid check of the condition dominating mid-section bending.
    pub grid_check_on_dominant_condition: Option<GridCheck>,
    /// Each water regime's sea spectrum.
    pub sea_spectra: Vec<RegimeSpectrum>,
    /// The on-cushion water conditions per range of Hs / skirt depth (every range).
    pub linearity: Vec<LinearityEntry>,
    /// The seaway statistics per load.
    pub seaway_limit_loads: PerKind<SeawayLoad>,
    /// The combination rule's name.
    pub combination_rule: &'static str,
    /// How the seaway levels were found (`full` or a Kσ shortcut).
    pub seaway_levels: &'static str,
    /// The Kσ scaling behind each load's levels under a shortcut (`null` under `full`).
    pub k_sigma_scaling: PerKind<Option<KSigmaScalingSummary>>,
    /// The slam force law and its parameters in the output units (`null` without slam).
    pub slam_force_law: Option<String>,
    /// Per hard point, its design slam.
    pub slam: Vec<SlamPointSummary>,
    /// The structural-dynamic slam (`null` without slam or `hull_beam`).
    pub structural_dynamic: Option<StructuralDynamicSummary>,
    /// The envelopes per load.
    pub envelopes: PerKind<EnvelopeSummary>,
    /// Landing load factor n = 1 + a/g.
    pub landing_load_factor: f64,
    /// Per landing contact, its headline loads.
    pub landing: Vec<LandingSummary>,
    /// The craft and mission values outside their plausible range (docs §1.5); left out
    /// of the file when there are none, so a mission without any keeps its summary.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub input_warnings: Vec<InputWarning>,
}

/// One input warning: where, which field, the value and its plausible range in the input
/// file's units, why, and the message as printed on standard error.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct InputWarning {
    /// The input file.
    pub file: String,
    /// 1-based line (0: the whole file).
    pub line: u32,
    /// 1-based column (0 with line 0).
    pub column: u32,
    /// The field, as a path in the file.
    pub field: String,
    /// The value, in the input file's units.
    pub value: f64,
    /// Lower end of the plausible range, in the input file's units.
    pub plausible_min: f64,
    /// Upper end of the plausible range, in the input file's units.
    pub plausible_max: f64,
    /// The unit of `value` and the range.
    pub unit: String,
    /// Why the range is what it is.
    pub why: String,
    /// The warning as printed.
    pub message: String,
}

impl From<&crate::warning::Warning> for InputWarning {
    fn from(w: &crate::warning::Warning) -> Self {
        InputWarning {
            file: w.place.file.clone(),
            line: w.place.line,
            column: w.place.column,
            field: w.field.clone(),
            value: w.value,
            plausible_min: w.plausible.0,
            plausible_max: w.plausible.1,
            unit: w.unit.clone(),
            why: w.why.clone(),
            message: w.to_string(),
        }
    }
}

/// The frequency-grid check: the relative rms change when the step is halved, or why it
/// did not converge.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct GridCheck {
    /// Index of the condition checked (in conditions.csv).
    pub condition: usize,
    /// Largest relative change of an rms or rate rms (√m0, √m2) when the frequency step is
    /// halved.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub relative_rms_change_on_halving: Option<f64>,
    /// Why the grid did not converge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub not_converged: Option<String>,
}

/// One operating condition, described next to a statistic.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct ConditionSummary {
    /// Index in conditions.csv.
    pub index: usize,
    /// Regime name.
    pub regime: &'static str,
    /// Speed, kn.
    pub speed: Quantity,
    /// Significant wave height (or terrain roughness height), length unit.
    pub hs: Quantity,
    /// Heading, deg (180 head seas).
    pub heading: Quantity,
    /// Weight condition name.
    pub weight: String,
    /// Probability of the condition.
    pub probability: f64,
    /// rms of the load in this condition at mid-section (centreline), where the summary
    /// gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rms: Option<Quantity>,
}

/// One load's entry of `seaway_limit_loads`.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct SeawayLoad {
    /// The seaway level at mid-section (centreline for transverse loads).
    pub limit_level_at_mid: Quantity,
    /// The largest seaway level over the stations.
    pub limit_level_peak_along_hull: Quantity,
    /// Where it is (the first station where it occurs).
    pub limit_level_peak_at: Station,
    /// Design level / σ of the most probable condition (`null` when σ is round-off).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_sigma_most_frequent_condition: Option<Option<f64>>,
    /// Why `k_sigma_most_frequent_condition` is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_sigma_most_frequent_condition_note: Option<Option<String>>,
    /// The most probable condition, with its σ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub most_frequent_condition: Option<ConditionSummary>,
    /// Design level / the largest σ over the conditions (`null` when σ is round-off).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_sigma_most_severe_condition: Option<Option<f64>>,
    /// Why `k_sigma_most_severe_condition` is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_sigma_most_severe_condition_note: Option<Option<String>>,
    /// The condition with the largest σ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub most_severe_condition: Option<ConditionSummary>,
    /// The condition contributing most to the exceedance rate at the design level.
    pub dominant_condition_at_design_level: Option<ConditionSummary>,
    /// Short-term extremes (Ochi 1973) of that condition at mid-section (centreline).
    pub dominant_condition_short_term: Option<ShortTermSummary>,
}

/// The short-term extremes of one condition at one station.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct ShortTermSummary {
    /// Exposure, h.
    pub exposure: Quantity,
    /// Zero up-crossings in the exposure.
    pub cycles: f64,
    /// rms of the load in the condition.
    pub rms: Quantity,
    /// The probable extreme value (the mode of the largest peak).
    pub probable_extreme: Quantity,
    /// The risk α of `extreme_with_risk`.
    pub risk: f64,
    /// The value the largest peak exceeds with probability α.
    pub extreme_with_risk: Quantity,
}

/// A water regime's sea spectrum.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct RegimeSpectrum {
    /// Regime name.
    pub regime: &'static str,
    /// The spectrum rule, described.
    pub spectrum: String,
}

/// On-cushion water conditions in one range of Hs / skirt depth (Ochi & Moran 1979).
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct LinearityEntry {
    /// The range of Hs / skirt depth.
    pub hs_over_skirt_depth: &'static str,
    /// What seed 002 found there.
    pub meaning: &'static str,
    /// Conditions in it.
    pub conditions: usize,
    /// Their summed probability.
    pub probability: f64,
}

/// The Kσ a shortcut applied to one load.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct KSigmaScalingSummary {
    /// Index of the condition whose σ was scaled.
    pub condition: usize,
    /// Level / σ at the reference station.
    pub k_sigma: f64,
}

/// One hard point's entry of `slam`.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct SlamPointSummary {
    /// Hard-point name.
    pub point: String,
    /// The 1/return-period slam force, force unit.
    pub design_slam_force: Quantity,
    /// Whether the design force is above zero.
    pub reached: bool,
    /// The 1/return-period level of F·|y − y_cg| over the weight conditions, moment unit.
    pub design_torsion_from_slam: Quantity,
    /// The 1/return-period roll acceleration the slam drives, rad/s².
    pub design_roll_acceleration_from_slam: Quantity,
    /// The paper's torsion: I_φ of the design weight condition × the design roll
    /// acceleration, moment unit (Lavis & Bartholomew 1975 §E.2).
    pub design_torsion_from_roll_acceleration: Quantity,
    /// With the simulated slam, the equivalent half-sine duration of the impact at the
    /// design force, s (0 with a force law or when not reached).
    pub design_simulated_pulse_duration: Quantity,
    /// The design force with the footprint halved and doubled.
    pub footprint_sensitivity: FootprintSensitivity,
    /// On-cushion conditions where the linear model is doubtful, by the criterion
    /// `linear_model_doubtful_by` names.
    pub conditions_where_the_linear_model_is_doubtful: usize,
    /// The criterion of that count: the rms relative motion above a quarter of the skirt
    /// depth, or, with the mission's `linearity:` map, the simulated rms departure on water.
    pub linear_model_doubtful_by: String,
    /// Off-cushion conditions with 4σ relative motion above the mean draft.
    pub hull_borne_conditions_with_rms_relative_motion_above_quarter_draft: usize,
}

/// The design slam force with the footprint halved and doubled, force unit.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct FootprintSensitivity {
    /// Footprint halved.
    pub design_slam_force_half_footprint: Quantity,
    /// Footprint doubled.
    pub design_slam_force_double_footprint: Quantity,
}

/// `structural_dynamic`: the pulse, its damping and the modes.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct StructuralDynamicSummary {
    /// Half-sine pulse duration τ, s.
    pub pulse_duration: Quantity,
    /// Modal damping ratio ζ.
    pub modal_damping_ratio: f64,
    /// The bending modes.
    pub bending_modes: Vec<ModeEntry>,
    /// The torsion modes.
    pub torsion_modes: Vec<ModeEntry>,
}

/// One structural mode.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct ModeEntry {
    /// Mode number (1 first).
    pub mode: usize,
    /// Natural period, s.
    pub period: Quantity,
    /// Pulse duration over the period, τ/T.
    pub tau_over_period: f64,
    /// Dynamic amplification of the half-sine pulse.
    pub amplification: f64,
}

/// One load's entry of `envelopes`.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct EnvelopeSummary {
    /// Upper envelope at mid-section (centreline).
    pub upper_at_mid: Quantity,
    /// Lower envelope at mid-section (centreline).
    pub lower_at_mid: Quantity,
    /// Largest value of the upper envelope.
    pub upper_peak: Quantity,
    /// Its station.
    pub upper_peak_at: Station,
    /// Smallest value of the lower envelope.
    pub lower_peak: Quantity,
    /// Its station.
    pub lower_peak_at: Station,
    /// Largest value of the design envelope's upper side (landing included).
    pub design_upper_peak: Quantity,
    /// Its station.
    pub design_upper_peak_at: Station,
    /// The case governing it.
    pub design_upper_peak_case: String,
    /// Smallest value of the design envelope's lower side.
    pub design_lower_peak: Quantity,
    /// Its station.
    pub design_lower_peak_at: Station,
    /// The case governing it.
    pub design_lower_peak_case: String,
    /// The component governing the envelope at mid-section (centreline).
    pub governing_at_mid: Option<&'static str>,
}

/// One landing contact's entry of `landing`.
#[derive(Debug, Clone, Serialize)]
#[non_exhaustive]
pub struct LandingSummary {
    /// Contact name.
    pub contact: &'static str,
    /// Bending moment at mid-section.
    pub bending_at_mid: Quantity,
    /// Largest |torsion| along the hull.
    pub torsion_peak_abs: Quantity,
    /// Its station.
    pub torsion_peak_abs_at: Station,
}

/// Condition `d` as the summary describes it.
fn condition(m: &Mission, r: &MissionResult, d: usize, u: UnitSystem) -> ConditionSummary {
    let c = &r.conditions[d].condition;
    ConditionSummary {
        index: d,
        regime: c.regime.name(),
        speed: Quantity::fixed(c.speed_mps / KNOT_MPS, "kn"),
        hs: Quantity::of(c.hs_m, Dim::Length, u),
        heading: Quantity::fixed(c.heading_deg, "deg"),
        weight: m.craft.conditions[c.weight].clone(),
        probability: c.probability,
        rms: None,
    }
}

/// One load's seaway statistics.
fn seaway_load(
    m: &Mission,
    r: &MissionResult,
    lim: &DesignLoads,
    kind: LoadKind,
    u: UnitSystem,
) -> SeawayLoad {
    let d = kind.dim();
    let (ip, peak) = extreme(r.level(kind), 1.0);
    let ks = &lim.k_sigma[kind];
    let with_sigma = |ks: &KSigma| {
        let mut c = condition(m, r, ks.condition, u);
        c.rms = Some(Quantity::of(ks.sigma, d, u));
        c
    };
    let (mf, ms) = (ks.most_frequent.as_ref(), ks.most_severe.as_ref());
    SeawayLoad {
        limit_level_at_mid: Quantity::of(r.level(kind)[r.reference_index(kind)], d, u),
        limit_level_peak_along_hull: Quantity::of(peak.max(0.0), d, u),
        limit_level_peak_at: Station::of(r, kind, ip, u),
        k_sigma_most_frequent_condition: mf.map(|k| k.k),
        k_sigma_most_frequent_condition_note: mf.map(|k| k.note.clone()),
        most_frequent_condition: mf.map(with_sigma),
        k_sigma_most_severe_condition: ms.map(|k| k.k),
        k_sigma_most_severe_condition_note: ms.map(|k| k.note.clone()),
        most_severe_condition: ms.map(with_sigma),
        dominant_condition_at_design_level: r.dominant_condition[kind]
            .map(|c| condition(m, r, c, u)),
        dominant_condition_short_term: crate::mission::short_term::dominant_short_term(r, kind)
            .map(|x| ShortTermSummary {
                exposure: Quantity::fixed(crate::mission::short_term::SHORT_TERM_EXPOSURE_H, "h"),
                cycles: x.cycles,
                rms: Quantity::of(x.rms, d, u),
                probable_extreme: Quantity::of(x.probable, d, u),
                risk: crate::mission::short_term::SHORT_TERM_RISK,
                extreme_with_risk: Quantity::of(x.with_risk, d, u),
            }),
    }
}

/// One hard point's design slam.
/// The criterion by which the mission judges its on-cushion conditions' linearity.
fn doubtful_by(m: &Mission) -> String {
    const RULE: &str = "rms relative motion above a quarter of the skirt depth (Ochi & Moran 1979)";
    match &m.linearity {
        None => RULE.to_string(),
        Some(t) => format!(
            "on water: the linearity map {} (simulated rms departing from the linear by more than {} %, or Hs / skirt depth beyond its {}); on terrain: {RULE}",
            t.file,
            num(100.0 * t.tolerance),
            num(t.largest_ratio())
        ),
    }
}

fn slam_point(p: &PointSlam, doubtful_by: &str, u: UnitSystem) -> SlamPointSummary {
    let f = |v: f64| Quantity::of(v, Dim::Force, u);
    SlamPointSummary {
        point: p.name.clone(),
        design_slam_force: f(p.design_force_n),
        reached: p.design_force_n > 0.0,
        design_torsion_from_slam: Quantity::of(p.design_torsion_nm, Dim::Moment, u),
        design_roll_acceleration_from_slam: Quantity::fixed(
            p.design_roll_acceleration_rad_s2,
            "rad/s²",
        ),
        design_torsion_from_roll_acceleration: Quantity::of(
            p.design_torsion_from_roll_nm,
            Dim::Moment,
            u,
        ),
        design_simulated_pulse_duration: Quantity::fixed(p.design_pulse_duration_s, "s"),
        footprint_sensitivity: FootprintSensitivity {
            design_slam_force_half_footprint: f(p.design_force_half_footprint_n),
            design_slam_force_double_footprint: f(p.design_force_double_footprint_n),
        },
        conditions_where_the_linear_model_is_doubtful: p.doubtful_conditions.len(),
        linear_model_doubtful_by: doubtful_by.to_string(),
        hull_borne_conditions_with_rms_relative_motion_above_quarter_draft: p
            .hull_borne_doubtful_conditions
            .len(),
    }
}

/// The structural-dynamic slam's pulse and modes.
fn structural_dynamic(lim: &DesignLoads) -> Option<StructuralDynamicSummary> {
    let modes = |v: &[ModeSummary]| -> Vec<ModeEntry> {
        v.iter()
            .map(|m| ModeEntry {
                mode: m.index,
                period: Quantity::fixed(m.period_s, "s"),
                tau_over_period: m.tau_over_period,
                amplification: m.amplification,
            })
            .collect()
    };
    lim.sd.as_ref().map(|s| StructuralDynamicSummary {
        pulse_duration: Quantity::fixed(s.pulse_s, "s"),
        modal_damping_ratio: s.modal_damping_ratio,
        bending_modes: modes(&s.bending_modes),
        torsion_modes: modes(&s.torsion_modes),
    })
}

/// One load's envelopes: both sides at mid-section and their peaks, the design envelope's
/// peaks with the case governing them, the governing component at mid-section.
fn envelope(
    r: &MissionResult,
    lim: &DesignLoads,
    kind: LoadKind,
    u: UnitSystem,
) -> EnvelopeSummary {
    let e = &lim.envelopes[kind];
    let de = &lim.design[kind];
    let i = r.reference_index(kind);
    let q = |v: f64| Quantity::of(v, kind.dim(), u);
    // A peak of one side (sign +1 upper, −1 lower): its station index, value and station.
    let peak = |values: &[f64], sign: f64| {
        let (at, v) = extreme(values, sign);
        (at, q(v), Station::of(r, kind, at, u))
    };
    let (_, upper_peak, upper_peak_at) = peak(&e.upper, 1.0);
    let (_, lower_peak, lower_peak_at) = peak(&e.lower, -1.0);
    let (du, design_upper_peak, design_upper_peak_at) = peak(&de.upper, 1.0);
    let (dl, design_lower_peak, design_lower_peak_at) = peak(&de.lower, -1.0);
    EnvelopeSummary {
        upper_at_mid: q(e.upper[i]),
        lower_at_mid: q(e.lower[i]),
        upper_peak,
        upper_peak_at,
        lower_peak,
        lower_peak_at,
        design_upper_peak,
        design_upper_peak_at,
        design_upper_peak_case: super::mission::design_case_name(de.upper_case[du], kind),
        design_lower_peak,
        design_lower_peak_at,
        design_lower_peak_case: super::mission::design_case_name(de.lower_case[dl], kind),
        governing_at_mid: e.governing.get(i).map(|g| g.component.name()),
    }
}

/// Per landing contact, mid-section bending and the peak |torsion| with its station.
fn landing(r: &MissionResult, lim: &DesignLoads, u: UnitSystem) -> Vec<LandingSummary> {
    let mo = |v: f64| Quantity::of(v, Dim::Moment, u);
    lim.landing
        .iter()
        .map(|(c, v)| {
            let abs: Vec<f64> = v[LoadKind::Torsion].iter().map(|x| x.abs()).collect();
            let (it, tp) = extreme(&abs, 1.0);
            LandingSummary {
                contact: c.name(),
                bending_at_mid: mo(v[LoadKind::Bending][r.mid_index]),
                torsion_peak_abs: mo(tp),
                torsion_peak_abs_at: Station::of(r, LoadKind::Torsion, it, u),
            }
        })
        .collect()
}

impl MissionReport<'_> {
    /// The headline numbers of every stage, in the report's units.
    pub fn summary(&self) -> Summary {
        let (m, r, u, lim) = (self.mission, self.result, self.units, self.limits);
        let count = |f: &dyn Fn(&crate::mission::run::ConditionResult) -> usize| {
            r.conditions.iter().map(f).sum::<usize>()
        };
        Summary {
            mission: m.name.clone(),
            craft: m.craft.name.clone(),
            units: match u {
                UnitSystem::Us => "us",
                UnitSystem::Si => "si",
            },
            return_period: Quantity::fixed(m.return_period_h, "h"),
            target_rate: Quantity::fixed(r.target_rate_per_h, "1/h"),
            conditions: r.conditions.len(),
            conditions_evaluated_at_speed_limit: count(&|c| usize::from(c.condition.speed_limited)),
            failed_frequencies: count(&|c| c.moments.failed_abs_freq.len()),
            grid_check_on_dominant_condition: r.grid_check.as_ref().map(|(d, c)| GridCheck {
                condition: *d,
                relative_rms_change_on_halving: c.as_ref().ok().copied(),
                not_converged: c.as_ref().err().map(|e| e.to_string()),
            }),
            sea_spectra: crate::mission::short_term::regime_spectra(m)
                .into_iter()
                .map(|(g, spectrum)| RegimeSpectrum {
                    regime: g.name(),
                    spectrum,
                })
                .collect(),
            linearity: crate::mission::short_term::linearity_counts(m, r)
                .0
                .into_iter()
                .map(|c| LinearityEntry {
                    hs_over_skirt_depth: c.range.bounds(),
                    meaning: c.range.meaning(),
                    conditions: c.conditions,
                    probability: c.probability,
                })
                .collect(),
            seaway_limit_loads: PerKind::from_fn(|k| seaway_load(m, r, lim, k, u)),
            combination_rule: m.combination.name(),
            seaway_levels: r.seaway_levels.name(),
            k_sigma_scaling: PerKind::from_fn(|k| {
                r.k_sigma_scaling[k].map(|s| KSigmaScalingSummary {
                    condition: s.condition,
                    k_sigma: s.k_sigma,
                })
            }),
            slam_force_law: m
                .craft
                .slam
                .as_ref()
                .map(|s| super::mission::describe_slam(s, m.craft.water_density_kg_m3, u)),
            slam: {
                let by = doubtful_by(m);
                lim.points.iter().map(|p| slam_point(p, &by, u)).collect()
            },
            structural_dynamic: structural_dynamic(lim),
            envelopes: PerKind::from_fn(|k| envelope(r, lim, k, u)),
            landing_load_factor: 1.0 + m.landing_deceleration_mps2 / m.craft.gravity_mps2,
            landing: landing(r, lim, u),
            input_warnings: m.warnings.iter().map(InputWarning::from).collect(),
        }
    }

    /// summary.json as a JSON value (keys in alphabetical order).
    pub fn summary_json(&self) -> Value {
        // Serialising these structs cannot fail: every map key is a string.
        serde_json::to_value(self.summary()).unwrap_or(Value::Null)
    }
}
