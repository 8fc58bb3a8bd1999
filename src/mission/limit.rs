//! Limit loads of a mission: slam statistics, static, quasi-static slam, structural-dynamic
//! slam and seaway combined into upper/lower envelopes (Lavis & Bartholomew 1975 §§E–F, DESIGN §§6–7), with
//! the deterministic landing cases beside them.
//!
//! Choices (stated in the outputs): the slam statistics use the on-cushion conditions only
//! (hull-borne slamming is outside the cushion model); the clearance of a hard point is its
//! height above the skirt hem minus the cushion depression p̄_B/ρ_w g minus the static
//! trim/heel displacement there; the quasi-static, structural-dynamic and landing cases use
//! the first (design) weight condition; the static load enters each envelope side with the
//! weight condition that is worst for that side.
//!
//! Off-centre slams (Lavis & Bartholomew 1975 §E.2: "for asymmetric slamming the long term induced roll
//! acceleration was also computed … and weighted for mission profile, heading angle, and craft
//! weight in the same way"; DESIGN §6): every point's 1/50-hr roll acceleration and torsional
//! moment are long-term levels of their own, r = s_c·F with a per-condition factor s_c, solved
//! from 3600 Σ_c P_c ν_c(v(r/s_c)) = 1/return period ([`response_at_rate`]), so each weight
//! condition enters with its own c.g. and inertia. Torsion: s_c = |y − y_cg,c| (the slam's
//! moment about the c.g.'s longitudinal axis). Roll: s_c = |α_φ| per unit upward force at the
//! point, the roll component of the rigid-body acceleration M_c⁻¹Q ([`rigid_acceleration`],
//! the inertia balance of the quasi-static slam), which is |y − y_cg,c|/I_φ,c when the
//! condition's product of inertia I_xy vanishes (every shipped craft).

use super::per_kind::PerKind;
use super::run::{hard_point_channel_index, ConditionResult, MissionResult};
use super::{Mission, Regime};
use crate::combine::{combine, Envelope, Parts};
use crate::craft::Configuration;
use crate::craft::{SlamLaw, SlamModel, TorsionRoute};
use crate::dynamics::Model;
use crate::error::{Error, Result};
use crate::loads::PointForce;
use crate::loads::{integrate, static_loads, LoadKind, StationSpec, Stations};
use crate::slam::cases::{
    generalized_force, landing, quasi_static_slam, rigid_acceleration, structural_dynamic_slam,
    Contact, SdPulse, SdResult,
};
use crate::slam::impact::{pulse_at, simulated_laws, ImpactCase, ImpactOptions};
use crate::slam::rate::{
    force_at_rate, level_at_rate, level_rate_per_hour, response_at_rate, LawTerm, SlamTerm,
};
use num_complex::Complex64;

/// Long-term slam statistics of one hard-structure point.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct PointSlam {
    /// The hard point's name in the craft file.
    pub name: String,
    /// Its position, m from the cushion's aft edge.
    pub x_from_aft_m: f64,
    /// Its position, m from the centreline (starboard positive).
    pub y_m: f64,
    /// Its share of the long-term slam rate per on-cushion condition (nominal footprint).
    pub terms: Vec<SlamTerm>,
    /// Slam force exceeded once per return period (0: not reached).
    pub design_force_n: f64,
    /// Design force with the footprint halved and doubled (sensitivity; DESIGN §6).
    pub design_force_half_footprint_n: f64,
    /// Design force with the footprint doubled.
    pub design_force_double_footprint_n: f64,
    /// Conditions whose rms relative submergence exceeds a quarter of the skirt depth
    /// (significant relative motion above the skirt depth: the linear model is doubtful).
    pub doubtful_conditions: Vec<usize>,
    /// Hull-borne conditions whose rms relative motion here exceeds a quarter of the mean
    /// draft: the hull emerges there, which the linear floating-box model does not follow.
    pub hull_borne_doubtful_conditions: Vec<usize>,
    /// Roll acceleration (magnitude) exceeded once per return period, from slams at this point
    /// over all on-cushion conditions, each with its own weight condition's c.g. and inertia
    /// (module notes), rad/s². 0 when not reached or for a point on the c.g.'s line in every
    /// condition of a craft without product of inertia.
    pub design_roll_acceleration_rad_s2: f64,
    /// Torsional moment F·|y − y_cg| (magnitude, about the c.g.'s longitudinal axis) exceeded
    /// once per return period, likewise weighted over the conditions, N·m. 0 when not reached.
    pub design_torsion_nm: f64,
    /// The paper's torsion: I_φ of the design weight condition × the design roll
    /// acceleration, N·m (Lavis & Bartholomew 1975 §E.2, Fig. 9).
    pub design_torsion_from_roll_nm: f64,
    /// With the simulation: the equivalent half-sine duration of the simulated impact at the
    /// design force in the condition contributing most to it, s (0 with a force law or when
    /// not reached).
    pub design_pulse_duration_s: f64,
    /// Per term: the condition's force against impact velocity (the force law, or the
    /// simulated table).
    #[serde(skip)]
    pub force_laws: Vec<SlamLaw>,
    /// Per term: the condition's roll acceleration law and its scale (force law: the roll
    /// acceleration per newton; simulation: the simulated table, scale 1).
    #[serde(skip)]
    pub roll_laws: Vec<(SlamLaw, f64)>,
    /// Per term: simulated (velocity, pulse duration) rows (empty with a force law).
    #[serde(skip)]
    pub pulse_rows: Vec<Vec<(f64, f64)>>,
}

impl PointSlam {
    /// The terms with their force laws (scale 1).
    fn force_terms(&self) -> Vec<LawTerm<'_>> {
        self.terms
            .iter()
            .zip(&self.force_laws)
            .map(|(t, law)| LawTerm {
                term: *t,
                law,
                scale: 1.0,
            })
            .collect()
    }

    /// The terms with their roll-acceleration laws.
    fn roll_terms(&self) -> Vec<LawTerm<'_>> {
        self.terms
            .iter()
            .zip(&self.roll_laws)
            .map(|(t, (law, scale))| LawTerm {
                term: *t,
                law,
                scale: *scale,
            })
            .collect()
    }

    /// (level, occurrences per hour) on `points` levels up to twice `design` (at least the
    /// response at 1 m/s), one curve over the conditions' own laws.
    fn level_curve(terms: &[LawTerm], design: f64, rho: f64, points: usize) -> Vec<(f64, f64)> {
        if terms.is_empty() {
            return Vec::new();
        }
        let at_1 = terms
            .iter()
            .map(|t| t.scale * t.law.force_n(1.0, rho))
            .fold(0.0, f64::max);
        let top = (2.0 * design).max(at_1);
        (1..=points)
            .map(|i| {
                let f = top * i as f64 / points as f64;
                (f, level_rate_per_hour(terms, rho, f))
            })
            .collect()
    }

    /// (force, occurrences per hour) for a long-term slam force curve (Lavis & Bartholomew
    /// 1975 Fig. 8).
    pub fn curve(&self, m: &Mission, points: usize) -> Vec<(f64, f64)> {
        if m.craft.slam.is_none() {
            return Vec::new();
        }
        let rho = m.craft.water_density_kg_m3;
        Self::level_curve(&self.force_terms(), self.design_force_n, rho, points)
    }

    /// (roll acceleration rad/s², occurrences per hour) for the long-term roll-acceleration
    /// curve of slams at this point (Lavis & Bartholomew 1975 Fig. 9).
    pub fn roll_curve(&self, m: &Mission, points: usize) -> Vec<(f64, f64)> {
        if m.craft.slam.is_none() {
            return Vec::new();
        }
        let rho = m.craft.water_density_kg_m3;
        Self::level_curve(
            &self.roll_terms(),
            self.design_roll_acceleration_rad_s2,
            rho,
            points,
        )
    }
}

/// Whether the structural-dynamic slam was computed, and if not why (`DesignLoads::sd` is
/// `Some` exactly for [`SdStatus::Computed`]; otherwise the dynamic parts are zero).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SdStatus {
    /// Computed: `DesignLoads::sd` holds it.
    Computed,
    /// The craft has no `slam` section: no slam loads at all.
    NoSlamLaw,
    /// The craft has a slam law but no `hull_beam`: the dynamic slam part is zero **by
    /// omission**, not because the slam is weak (reports should say so).
    NoHullBeam,
    /// No hard point reaches the design slam level (or there are none): nothing to amplify.
    NotReached,
}

impl SdStatus {
    /// One sentence for reports.
    pub fn describe(self) -> &'static str {
        match self {
            SdStatus::Computed => "structural-dynamic slam computed",
            SdStatus::NoSlamLaw => "no slam law in the craft file: no slam loads",
            SdStatus::NoHullBeam => "structural-dynamic slam omitted: the craft file has a slam law but no `hull_beam` (EI, GJ), so the dynamic slam part is zero",
            SdStatus::NotReached => "no hard point reaches the design slam level: no structural-dynamic slam",
        }
    }
}

/// What governs one side of the design envelope at a station.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DesignCase {
    /// The seaway-and-slam envelope of the combination rule.
    SeawayAndSlam,
    /// A deterministic landing case.
    Landing(Contact),
}

impl serde::Serialize for DesignCase {
    /// As its output name (`seaway_and_slam`, `landing_bow_and_stern`, …).
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(&self.name())
    }
}

impl DesignCase {
    /// The name in the `*_case` columns and summary.json.
    pub fn name(self) -> String {
        match self {
            DesignCase::SeawayAndSlam => "seaway_and_slam".into(),
            DesignCase::Landing(c) => format!("landing_{}", c.name()),
        }
    }
}

/// The limit-load envelope of one load kind: at every station the larger of the
/// seaway-and-slam envelope and each deterministic landing case, on each side (landing is
/// a separate load case, not combined with the seaway: Lavis & Bartholomew (1975) Figs. 13–14).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct DesignEnvelope {
    /// Upper side (hog, positive) at every station, SI.
    pub upper: Vec<f64>,
    /// Lower side (sag, negative) at every station, SI.
    pub lower: Vec<f64>,
    /// Which case governs the upper side at every station.
    pub upper_case: Vec<DesignCase>,
    /// Which case governs the lower side at every station.
    pub lower_case: Vec<DesignCase>,
}

impl DesignEnvelope {
    fn new(
        e: &Envelope,
        landing: &[(Contact, PerKind<Vec<f64>>)],
        kind: LoadKind,
    ) -> DesignEnvelope {
        use crate::governing::{largest, smallest, Prefer};
        let n = e.upper.len();
        let mut d = DesignEnvelope {
            upper: e.upper.clone(),
            lower: e.lower.clone(),
            upper_case: vec![DesignCase::SeawayAndSlam; n],
            lower_case: vec![DesignCase::SeawayAndSlam; n],
        };
        let at = |l: &PerKind<Vec<f64>>, i: usize| l[kind].get(i).copied().unwrap_or(f64::NAN);
        // Round-off is judged against the column's largest magnitude over every case (the
        // free ends, where all cases vanish, stay seaway-and-slam); of cases equal to
        // round-off the first listed governs: seaway-and-slam, then landing in order.
        let floor = (0..n)
            .flat_map(|i| {
                let land = landing.iter().map(move |(_, l)| at(l, i));
                [e.upper[i], e.lower[i]].into_iter().chain(land)
            })
            .filter(|v| !v.is_nan())
            .fold(0.0, |m: f64, v| m.max(v.abs()));
        for i in 0..n {
            let column =
                |own: f64| std::iter::once(own).chain(landing.iter().map(|(_, l)| at(l, i)));
            if let Some(k) = largest(column(e.upper[i]), floor, Prefer::First).filter(|&k| k > 0) {
                d.upper[i] = at(&landing[k - 1].1, i);
                d.upper_case[i] = DesignCase::Landing(landing[k - 1].0);
            }
            if let Some(k) = smallest(column(e.lower[i]), floor, Prefer::First).filter(|&k| k > 0) {
                d.lower[i] = at(&landing[k - 1].1, i);
                d.lower_case[i] = DesignCase::Landing(landing[k - 1].0);
            }
        }
        d
    }
}

/// The static, quasi-static, dynamic and seaway values of every load kind at the stations.
fn kind_values(s: &crate::loads::Sectional) -> PerKind<Vec<f64>> {
    PerKind::from_fn(|k| s.get(k).iter().map(|c| c.re).collect())
}

/// The stations of a mission result as a station specification (the same stations for
/// every weight condition and load case).
pub(crate) fn station_spec(r: &MissionResult) -> StationSpec {
    StationSpec::List {
        x_from_aft_m: r.stations_x_m.clone(),
        y_m: r.stations_y_m.clone(),
    }
}

/// Per hard point and condition, what the slam statistics need besides the seaway moments.
struct PointGeometry {
    /// Clearance of each point per condition (independent of the footprint), m.
    clearances_m: Vec<Vec<f64>>,
    /// Lever arm |y − y_cg| per point and condition, m.
    arms_m: Vec<Vec<f64>>,
    /// Roll acceleration per newton of upward slam force at the point, rad/s² per N.
    roll_per_n: Vec<Vec<f64>>,
    /// Per condition: the depth of the surface under the hull (the floating box's mean
    /// draft W/(ρ_w g A) hull-borne), for the hull-borne validity warning.
    surface_depth_m: Vec<f64>,
}

impl PointGeometry {
    fn new(m: &Mission, r: &MissionResult) -> Result<PointGeometry> {
        let n = m.craft.hard_points.len();
        let mut g = PointGeometry {
            clearances_m: vec![Vec::new(); n],
            arms_m: vec![Vec::new(); n],
            roll_per_n: vec![Vec::new(); n],
            surface_depth_m: Vec::with_capacity(r.conditions.len()),
        };
        for c in &r.conditions {
            let cfg = m.configuration(&c.condition);
            g.surface_depth_m.push(cfg.surface_depth_m);
            let st = Model::new(&cfg).static_state()?;
            for (hi, h) in m.craft.hard_points.iter().enumerate() {
                let (x, y) = cfg.to_cg_axes(h.x_from_aft_m, h.y_m);
                g.clearances_m[hi].push(crate::slam::impact::static_clearance_m(
                    &cfg,
                    &st,
                    h.x_from_aft_m,
                    h.y_m,
                    h.height_m,
                ));
                g.arms_m[hi].push(y.abs());
                let unit_up = PointForce {
                    force_n: Complex64::from(-1.0),
                    x_m: x,
                    y_m: y,
                };
                let a = rigid_acceleration(&cfg, generalized_force(&[unit_up]))?;
                g.roll_per_n[hi].push(a[2].abs());
            }
        }
        Ok(g)
    }
}

/// Slam statistics are taken over the on-cushion conditions only (module notes).
fn on_cushion(c: &ConditionResult) -> bool {
    c.condition.regime != Regime::OffCushionWater
}

/// Long-term slam statistics of every hard point, craft order.
pub(crate) fn slam_points(m: &Mission, r: &MissionResult) -> Result<Vec<PointSlam>> {
    let craft = &m.craft;
    let target = r.target_rate_per_h;
    let g = PointGeometry::new(m, r)?;
    // Indices of the conditions the slam statistics use, in the order of the terms.
    let slam_conditions: Vec<usize> = r
        .conditions
        .iter()
        .enumerate()
        .filter(|(_, c)| on_cushion(c))
        .map(|(ci, _)| ci)
        .collect();
    let terms_for = |hi: usize, scale: usize| -> Vec<SlamTerm> {
        let (is, iv) = hard_point_channel_index(hi, scale);
        slam_conditions
            .iter()
            .map(|&ci| {
                let c = &r.conditions[ci];
                SlamTerm {
                    probability: c.condition.probability,
                    sigma_m: c.moments.motions[is].rms(),
                    sigma_dot_mps: c.moments.motions[iv].rms(),
                    clearance_m: g.clearances_m[hi][ci].max(0.0),
                }
            })
            .collect()
    };
    let force = |terms: &[SlamTerm]| match craft.slam.as_ref().and_then(|s| s.law.as_ref()) {
        Some(law) => force_at_rate(terms, law, craft.water_density_kg_m3, target),
        None => 0.0,
    };
    // The level of a response s_c·F, s_c per condition (the terms' order).
    let response = |terms: &[SlamTerm], per_condition: &[f64]| -> Result<f64> {
        match craft.slam.as_ref().and_then(|s| s.law.as_ref()) {
            Some(law) => {
                let scaled: Vec<(SlamTerm, f64)> = terms
                    .iter()
                    .zip(&slam_conditions)
                    .map(|(t, &ci)| (*t, per_condition[ci]))
                    .collect();
                response_at_rate(&scaled, law, craft.water_density_kg_m3, target)
            }
            None => Ok(0.0),
        }
    };
    let rho = craft.water_density_kg_m3;
    let simulated = craft
        .slam
        .as_ref()
        .is_some_and(|s| s.model == SlamModel::Simulation);
    let sim_laws = if simulated {
        simulated_point_laws(m, r, &g, &slam_conditions, &terms_for)?
    } else {
        Vec::new()
    };
    let design_roll_inertia = craft.configuration(0).roll_inertia_kgm2();
    let mut points = Vec::new();
    for (hi, h) in craft.hard_points.iter().enumerate() {
        let terms = terms_for(hi, 0);
        let (force_laws, roll_laws, pulse_rows) = match &craft.slam {
            None => (Vec::new(), Vec::new(), Vec::new()),
            Some(_) if simulated => sim_laws[hi].clone(),
            Some(s) => {
                let law = s.law.clone().ok_or_else(|| {
                    Error::Model("the slam force-law model has no force law".into())
                })?;
                (
                    vec![law.clone(); terms.len()],
                    slam_conditions
                        .iter()
                        .map(|&ci| (law.clone(), g.roll_per_n[hi][ci]))
                        .collect(),
                    Vec::new(),
                )
            }
        };
        let with = |ts: &[SlamTerm], laws: &[SlamLaw], scales: &dyn Fn(usize) -> f64| {
            let lt: Vec<LawTerm> = ts
                .iter()
                .zip(laws)
                .enumerate()
                .map(|(k, (t, law))| LawTerm {
                    term: *t,
                    law,
                    scale: scales(k),
                })
                .collect();
            level_at_rate(&lt, rho, target)
        };
        let one = |_: usize| 1.0;
        let (design, half, double, roll, torsion) = if simulated {
            let roll_only: Vec<SlamLaw> = roll_laws.iter().map(|(l, _)| l.clone()).collect();
            (
                with(&terms, &force_laws, &one)?,
                with(&terms_for(hi, 1), &force_laws, &one)?,
                with(&terms_for(hi, 2), &force_laws, &one)?,
                with(&terms, &roll_only, &one)?,
                with(&terms, &force_laws, &|k| g.arms_m[hi][slam_conditions[k]])?,
            )
        } else {
            (
                force(&terms),
                force(&terms_for(hi, 1)),
                force(&terms_for(hi, 2)),
                response(&terms, &g.roll_per_n[hi])?,
                response(&terms, &g.arms_m[hi])?,
            )
        };
        // The pulse of the condition contributing most at the design force.
        let pulse = if simulated && design > 0.0 {
            terms
                .iter()
                .zip(&force_laws)
                .zip(&pulse_rows)
                .map(|((t, law), rows)| {
                    let v = law.velocity_for_force_mps(design, rho);
                    let share = if v.is_finite() { t.rate_per_s(v) } else { 0.0 };
                    (share, pulse_at(rows, v))
                })
                .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best })
                .1
        } else {
            0.0
        };
        let (is, _) = hard_point_channel_index(hi, 0);
        let doubtful = r
            .conditions
            .iter()
            .enumerate()
            .filter(|(_, c)| on_cushion(c) && c.condition.probability > 0.0)
            .filter(|(_, c)| {
                crate::stats::relative_motion_is_doubtful(
                    c.moments.motions[is].rms(),
                    craft.skirt_depth_m,
                )
            })
            .map(|(ci, _)| ci)
            .collect();
        let hull_borne_doubtful = r
            .conditions
            .iter()
            .enumerate()
            .filter(|(_, c)| !on_cushion(c) && c.condition.probability > 0.0)
            .filter(|(ci, c)| {
                crate::stats::relative_motion_is_doubtful(
                    c.moments.motions[is].rms(),
                    g.surface_depth_m[*ci],
                )
            })
            .map(|(ci, _)| ci)
            .collect();
        points.push(PointSlam {
            name: h.name.clone(),
            hull_borne_doubtful_conditions: hull_borne_doubtful,
            x_from_aft_m: h.x_from_aft_m,
            y_m: h.y_m,
            design_force_n: design,
            design_force_half_footprint_n: half,
            design_force_double_footprint_n: double,
            design_roll_acceleration_rad_s2: roll,
            design_torsion_nm: torsion,
            design_torsion_from_roll_nm: design_roll_inertia * roll,
            design_pulse_duration_s: pulse,
            force_laws,
            roll_laws,
            pulse_rows,
            terms,
            doubtful_conditions: doubtful,
        });
    }
    Ok(points)
}

/// Per hard point: the simulated force laws, roll laws (scale 1) and pulse rows per term.
type PointLaws = (Vec<SlamLaw>, Vec<(SlamLaw, f64)>, Vec<Vec<(f64, f64)>>);

/// One condition's simulated force law, roll-acceleration law and pulse rows.
type ConditionLaws = (SlamLaw, SlamLaw, Vec<(f64, f64)>);

/// Impact velocities simulated per condition: those at which the condition alone would
/// slam this many times the design rate (3600 P ν_c(v) = k × target, Eq. 17 solved for v),
/// so the simulations sit where the condition can set the design level; a condition that
/// never slams at these rates is simulated at 0.5, 1.5 and 3 σ'. Below the first row the
/// table goes as v² (rates above ten times the design rate: the low end of slam.csv's
/// curve), beyond the last as v² too (rates below 3 % of it, negligible).
const SIMULATED_RATE_MULTIPLES: [f64; 5] = [10.0, 3.0, 1.0, 0.3, 0.03];

/// Fallback velocities, in units of σ'.
const FALLBACK_VELOCITIES_PER_SIGMA: [f64; 3] = [0.5, 1.5, 3.0];

/// A condition whose every slam together happens less often than this fraction of the
/// design rate cannot move the design level (by at most this fraction): not simulated.
const NEGLIGIBLE_RATE_FRACTION: f64 = 1e-2;

/// The bow-impact simulation of every hard point in every on-cushion condition that can
/// matter (in parallel; identical inputs give identical tables, so the result does not
/// depend on the thread count). Conditions whose immersions all together stay below
/// [`NEGLIGIBLE_RATE_FRACTION`] of the design rate get a law that never reaches any force.
fn simulated_point_laws(
    m: &Mission,
    r: &MissionResult,
    g: &PointGeometry,
    slam_conditions: &[usize],
    terms_for: &dyn Fn(usize, usize) -> Vec<SlamTerm>,
) -> Result<Vec<PointLaws>> {
    use rayon::prelude::*;
    let craft = &m.craft;
    let (Some(bow), Some(_)) = (&craft.bow, &craft.slam) else {
        return Err(Error::MissingSection {
            craft: craft.name.clone(),
            section: "bow:",
            need: " section; the simulated slam (`slam.model: simulation`) enters the water through the bow's slices — add one (see data/craft/aalc-150.yaml and docs/input-format.md §2.10) or choose `model: force_law`",
        });
    };
    let never = SlamLaw::Table {
        velocity_mps: vec![1.0, 2.0],
        force_n: vec![0.0, 0.0],
    };
    let opts = ImpactOptions::default();
    let mut out = Vec::new();
    for (hi, h) in craft.hard_points.iter().enumerate() {
        let terms = terms_for(hi, 0);
        // Drop the rarest conditions while their summed immersion rate stays negligible.
        let mut order: Vec<usize> = (0..terms.len()).collect();
        let rate0 = |k: usize| 3600.0 * terms[k].rate_per_s(0.0);
        order.sort_by(|&a, &b| rate0(a).total_cmp(&rate0(b)).then(a.cmp(&b)));
        let mut dropped = vec![false; terms.len()];
        let mut sum = 0.0;
        for &k in &order {
            sum += rate0(k);
            if sum > NEGLIGIBLE_RATE_FRACTION * r.target_rate_per_h {
                break;
            }
            dropped[k] = true;
        }
        let laws: Vec<Result<ConditionLaws>> = (0..terms.len())
            .into_par_iter()
            .map(|k| {
                let t = &terms[k];
                if dropped[k] || !(t.sigma_m > 0.0 && t.sigma_dot_mps > 0.0) {
                    return Ok((never.clone(), never.clone(), Vec::new()));
                }
                let c = &r.conditions[slam_conditions[k]].condition;
                let cfg = m.configuration(c);
                let case = ImpactCase {
                    speed_mps: c.speed_mps,
                    heading_rad: c.heading_deg.to_radians(),
                    omega_rad_s: t.sigma_dot_mps / t.sigma_m,
                    clearance_m: g.clearances_m[hi][slam_conditions[k]].max(0.0),
                    velocity_mps: t.sigma_dot_mps,
                    point_x_from_aft_m: h.x_from_aft_m,
                    point_y_m: h.y_m,
                    footprint_m: (h.footprint_length_m, h.footprint_width_m),
                };
                let rate0 = 3600.0 * t.rate_per_s(0.0);
                let mut vs: Vec<f64> = SIMULATED_RATE_MULTIPLES
                    .iter()
                    .map(|k| k * r.target_rate_per_h)
                    .filter(|&rk| rk < rate0)
                    .map(|rk| t.sigma_dot_mps * (2.0 * (rate0 / rk).ln()).sqrt())
                    .collect();
                if vs.len() < 2 {
                    vs = FALLBACK_VELOCITIES_PER_SIGMA
                        .iter()
                        .map(|f| f * t.sigma_dot_mps)
                        .collect();
                }
                let s = simulated_laws(&cfg, bow, &case, &vs, &opts)?;
                Ok((s.force, s.roll_acceleration, s.pulse_s))
            })
            .collect();
        let mut f = Vec::new();
        let mut a = Vec::new();
        let mut p = Vec::new();
        for l in laws {
            let (lf, la, lp) = l?;
            f.push(lf);
            a.push((la, 1.0));
            p.push(lp);
        }
        out.push((f, a, p));
    }
    Ok(out)
}

/// The point driving the bending slam (`centre`: the largest design force on the
/// centreline) or the torsion slam (the largest off the centreline).
pub(crate) fn pick_point(points: &[PointSlam], centre: bool) -> Option<usize> {
    // Of points equal to round-off (a symmetric pair), the first listed.
    let candidates = points
        .iter()
        .enumerate()
        .filter(|(_, p)| (p.y_m.abs() < 1e-9) == centre)
        .map(|(i, p)| (i, p.design_force_n))
        .collect::<Vec<_>>();
    let best = crate::governing::largest(
        candidates.iter().map(|c| c.1),
        0.0,
        crate::governing::Prefer::First,
    );
    best.map(|b| candidates[b].0)
}

/// The static loads of every weight condition (craft order) at the stations.
pub(crate) fn static_by_weight(m: &Mission, spec: &StationSpec) -> Result<Vec<PerKind<Vec<f64>>>> {
    let mut v = Vec::new();
    for cfg in m.craft.configurations() {
        let st = Stations::new(&cfg, spec)?;
        v.push(kind_values(&static_loads(&Model::new(&cfg), &st)?));
    }
    Ok(v)
}

/// Static: each envelope side takes, station by station, the weight condition worst for
/// it: (upper side, lower side).
pub(crate) fn static_sides(
    by_weight: &[PerKind<Vec<f64>>],
) -> (PerKind<Vec<f64>>, PerKind<Vec<f64>>) {
    let mut upper: PerKind<Vec<f64>> = PerKind::default();
    let mut lower: PerKind<Vec<f64>> = PerKind::default();
    for (i, v) in by_weight.iter().enumerate() {
        for k in LoadKind::ALL {
            if i == 0 {
                upper[k] = v[k].clone();
                lower[k] = v[k].clone();
            } else {
                for (j, x) in v[k].iter().enumerate() {
                    upper[k][j] = upper[k][j].max(*x);
                    lower[k][j] = lower[k][j].min(*x);
                }
            }
        }
    }
    (upper, lower)
}

/// The slam parts of the envelopes, on the design (first) weight condition.
pub(crate) struct SlamParts {
    pub quasi_static: PerKind<Vec<f64>>,
    pub dynamic: PerKind<Vec<f64>>,
    pub sd: Option<SdResult>,
    pub sd_status: SdStatus,
}

/// Quasi-static slam loads of an upward force `force_n` at `p` at the stations.
fn quasi_static_of(
    design: &Configuration,
    st: &Stations,
    p: &PointSlam,
    force_n: f64,
) -> Result<PerKind<Vec<f64>>> {
    let (x, y) = design.to_cg_axes(p.x_from_aft_m, p.y_m);
    Ok(kind_values(&integrate(
        &quasi_static_slam(design, force_n, x, y)?,
        &design.planform,
        st,
    )))
}

/// Quasi-static and structural-dynamic slam: bending and shear from the bending point,
/// torsion from the torsion point; zero where a point does not reach the design level.
pub(crate) fn slam_parts(
    m: &Mission,
    points: &[PointSlam],
    (bending_point, torsion_point): (Option<usize>, Option<usize>),
    design: &Configuration,
    st: &Stations,
    station_count: &PerKind<usize>,
) -> Result<SlamParts> {
    let craft = &m.craft;
    let zeros = |k: LoadKind| vec![0.0; station_count[k]];
    let mut parts = SlamParts {
        quasi_static: PerKind::from_fn(zeros),
        dynamic: PerKind::from_fn(zeros),
        sd: None,
        sd_status: SdStatus::NoSlamLaw,
    };
    let Some(spec_slam) = &craft.slam else {
        return Ok(parts);
    };
    let reached = |i: Option<usize>| i.map(|i| &points[i]).filter(|p| p.design_force_n > 0.0);
    let (bend, tors) = (reached(bending_point), reached(torsion_point));
    // The torsion case's force: the design force (force × offset), or the force at the
    // point whose torque about the c.g.'s axis is I_φ × the design roll acceleration (the
    // paper's route, Lavis & Bartholomew 1975 §E.2).
    let torsion_force = |p: &PointSlam| -> f64 {
        let arm = (p.y_m - design.cg_y_m).abs();
        match spec_slam.torsion {
            TorsionRoute::RollAcceleration if arm > 0.0 => p.design_torsion_from_roll_nm / arm,
            _ => p.design_force_n,
        }
    };
    if let Some(p) = bend {
        let v = quasi_static_of(design, st, p, p.design_force_n)?;
        parts.quasi_static[LoadKind::Shear] = v[LoadKind::Shear].clone();
        parts.quasi_static[LoadKind::Bending] = v[LoadKind::Bending].clone();
    }
    if let Some(p) = tors {
        parts.quasi_static[LoadKind::Torsion] =
            quasi_static_of(design, st, p, torsion_force(p))?[LoadKind::Torsion].clone();
    }
    parts.sd_status = if craft.hull_beam.is_none() {
        SdStatus::NoHullBeam
    } else if bend.is_none() && tors.is_none() {
        SdStatus::NotReached
    } else {
        SdStatus::Computed
    };
    if parts.sd_status == SdStatus::Computed {
        let (f, xf) = bend
            .map(|p| (p.design_force_n, p.x_from_aft_m))
            .unwrap_or((0.0, craft.length_m));
        // The torque acts at the off-centre point's own station (regression: it was
        // applied at the bending point's x).
        let (torque, xt) = tors
            .map(|p| (-torsion_force(p) * (p.y_m - design.cg_y_m), p.x_from_aft_m))
            .unwrap_or((0.0, craft.length_m));
        let xs_user: Vec<f64> = st.x_m.iter().map(|x| x + design.cg_from_aft_m).collect();
        let pulse = SdPulse {
            force_n: f,
            force_x_from_aft_m: xf,
            torque_nm: torque,
            torque_x_from_aft_m: xt,
            duration_s: match bend {
                Some(p)
                    if spec_slam.simulated_pulse_duration && p.design_pulse_duration_s > 0.0 =>
                {
                    p.design_pulse_duration_s
                }
                _ => spec_slam.pulse_duration_s,
            },
            modal_damping_ratio: spec_slam.modal_damping_ratio,
        };
        let res = structural_dynamic_slam(craft, design, &pulse, &xs_user, m.modal_combination)?;
        parts.dynamic[LoadKind::Shear] = m.combination.dynamic_part(&res.shear_n).to_vec();
        parts.dynamic[LoadKind::Bending] = m.combination.dynamic_part(&res.bending_nm).to_vec();
        parts.dynamic[LoadKind::Torsion] = m.combination.dynamic_part(&res.torsion_nm).to_vec();
        parts.sd = Some(res);
    }
    Ok(parts)
}

/// The seaway-and-slam envelope of every kind by the mission's combination rule: the
/// upper side on the upper-side static load, the lower on the lower-side one.
pub(crate) fn envelopes(
    m: &Mission,
    r: &MissionResult,
    (static_upper, static_lower): (&PerKind<Vec<f64>>, &PerKind<Vec<f64>>),
    slam: &SlamParts,
) -> Result<PerKind<Envelope>> {
    let mut out = Vec::with_capacity(5);
    for kind in LoadKind::ALL {
        let parts = |static_load| Parts {
            static_load,
            quasi_static: &slam.quasi_static[kind],
            dynamic: &slam.dynamic[kind],
            seaway: r.level(kind),
        };
        let up = combine(m.combination, kind, &parts(&static_upper[kind]))?;
        let lo = combine(m.combination, kind, &parts(&static_lower[kind]))?;
        out.push(Envelope {
            upper: up.upper,
            lower: lo.lower,
            governing: up.governing,
            ..lo
        });
    }
    let out: [Envelope; 5] = out
        .try_into()
        .map_err(|_| Error::Model("envelope count".into()))?;
    Ok(PerKind(out))
}

/// The deterministic landing cases on the design weight condition: (contact, loads).
pub(crate) fn landing_cases(
    m: &Mission,
    design: &Configuration,
    st: &Stations,
) -> Result<Vec<(Contact, PerKind<Vec<f64>>)>> {
    let mut cases = Vec::new();
    for contact in Contact::ALL {
        let f = landing(design, m.landing_deceleration_mps2, contact)?;
        cases.push((contact, kind_values(&integrate(&f, &design.planform, st))));
    }
    Ok(cases)
}

/// Per kind: the envelope to size to, seaway-and-slam envelope and landing together.
pub(crate) fn design_envelopes(
    envelopes: &PerKind<Envelope>,
    landing: &[(Contact, PerKind<Vec<f64>>)],
) -> PerKind<DesignEnvelope> {
    PerKind::from_fn(|k| DesignEnvelope::new(&envelopes[k], landing, k))
}
