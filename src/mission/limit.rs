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

use super::run::{hard_point_channel_index, ConditionResult, MissionResult};
use super::{Mission, Regime};
use crate::combine::{combine, Envelope, Parts};
use crate::craft::Configuration;
use crate::craft::{SlamLaw, SlamModel, TorsionRoute};
use crate::dynamics::Model;
use crate::error::{Error, Result};
use crate::loads::PerKind;
use crate::loads::PointForce;
use crate::loads::{integrate, static_loads, LoadKind, StationSpec, Stations};
use crate::slam::cases::{
    generalized_force, landing, quasi_static_slam, rigid_acceleration, structural_dynamic_slam,
    Contact, SdPulse, SdResult,
};
use crate::slam::impact::{pulse_at, simulated_laws, ImpactCase, ImpactOptions, ImpactRows};
use crate::slam::rate::{force_at_rate, level_at_rate, level_rate_per_hour, LawTerm, SlamTerm};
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
    /// Where the design force acts, m from the cushion's aft edge: with the simulation the
    /// centroid of the simulated pressure at the peak, in the condition contributing most
    /// at the design force; with a force law (or not reached) the hard point's own x.
    pub design_force_x_from_aft_m: f64,
    /// Where the design force acts, m to starboard (as `design_force_x_from_aft_m`).
    pub design_force_y_m: f64,
    /// Per term: the condition's force against impact velocity (the force law, or the
    /// simulated table).
    #[serde(skip)]
    pub force_laws: Vec<SlamLaw>,
    /// Per term: the condition's roll acceleration law and its scale (force law: the roll
    /// acceleration per newton; simulation: the simulated table, scale 1).
    #[serde(skip)]
    pub roll_laws: Vec<(SlamLaw, f64)>,
    /// Per term: the simulated pulse duration and force position against velocity (empty
    /// with a force law).
    #[serde(skip)]
    pub impact_rows: Vec<ImpactRows>,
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

/// Per hard point: the force law, roll-acceleration law with its scale and the simulated
/// rows of every term (slam condition).
#[derive(Clone, Default)]
struct PointLaws {
    force: Vec<SlamLaw>,
    roll: Vec<(SlamLaw, f64)>,
    rows: Vec<ImpactRows>,
}

/// What every hard point's statistics share: the mission, its result, the geometry and the
/// indices of the slam conditions (the terms' order).
struct SlamContext<'a> {
    m: &'a Mission,
    r: &'a MissionResult,
    g: PointGeometry,
    slam_conditions: Vec<usize>,
}

impl SlamContext<'_> {
    /// The slam terms of hard point `hi` with the footprint scale `scale` (0 nominal).
    fn terms(&self, hi: usize, scale: usize) -> Vec<SlamTerm> {
        let (is, iv) = hard_point_channel_index(hi, scale);
        self.slam_conditions
            .iter()
            .map(|&ci| {
                let c = &self.r.conditions[ci];
                SlamTerm {
                    probability: c.condition.probability,
                    sigma_m: c.moments.motions[is].rms(),
                    sigma_dot_mps: c.moments.motions[iv].rms(),
                    clearance_m: self.g.clearances_m[hi][ci].max(0.0),
                }
            })
            .collect()
    }

    /// The laws of every hard point: simulated, or the craft's force law in every term.
    fn laws(&self) -> Result<Vec<PointLaws>> {
        let craft = &self.m.craft;
        let Some(spec) = &craft.slam else {
            return Ok(vec![PointLaws::default(); craft.hard_points.len()]);
        };
        if spec.model == SlamModel::Simulation {
            return simulated_point_laws(self);
        }
        // Refused when the craft is read (craft::slam); kept typed for a craft built in code.
        let law = spec.law.clone().ok_or_else(|| Error::MissingSection {
            craft: craft.name.clone(),
            section: "slam.force_law",
            need: ": the force-law slam model needs a force law",
        })?;
        Ok((0..craft.hard_points.len())
            .map(|hi| PointLaws {
                force: vec![law.clone(); self.slam_conditions.len()],
                roll: self
                    .slam_conditions
                    .iter()
                    .map(|&ci| (law.clone(), self.g.roll_per_n[hi][ci]))
                    .collect(),
                rows: Vec::new(),
            })
            .collect())
    }

    /// The level exceeded once per return period of s_k·F over the terms `ts`, F from the
    /// term's law in `laws`.
    fn level(
        &self,
        ts: &[SlamTerm],
        laws: &[SlamLaw],
        scale: &dyn Fn(usize) -> f64,
    ) -> Result<f64> {
        let lt: Vec<LawTerm> = ts
            .iter()
            .zip(laws)
            .enumerate()
            .map(|(k, (t, law))| LawTerm {
                term: *t,
                law,
                scale: scale(k),
            })
            .collect();
        level_at_rate(
            &lt,
            self.m.craft.water_density_kg_m3,
            self.r.target_rate_per_h,
        )
    }

    /// The force exceeded once per return period over the terms `ts`: with a force law its
    /// closed inverse (one law for all terms), with the simulation the level over the
    /// conditions' own laws.
    fn force_level(&self, ts: &[SlamTerm], laws: &[SlamLaw]) -> Result<f64> {
        let craft = &self.m.craft;
        match craft.slam.as_ref() {
            Some(spec) if spec.model == SlamModel::ForceLaw => match &spec.law {
                Some(law) => Ok(force_at_rate(
                    ts,
                    law,
                    craft.water_density_kg_m3,
                    self.r.target_rate_per_h,
                )),
                None => Ok(0.0),
            },
            _ => self.level(ts, laws, &|_| 1.0),
        }
    }

    /// Conditions (indices into the result) flagged as beyond the linear model at `hi`:
    /// (on cushion, hull-borne). On-cushion water conditions are judged by the mission's
    /// linearity map when it has one (`mission::linearity_table`), every other by the rms
    /// relative motion at the hard point.
    fn doubtful(&self, hi: usize) -> (Vec<usize>, Vec<usize>) {
        let (is, _) = hard_point_channel_index(hi, 0);
        let map = self.m.linearity.as_ref();
        let pick = |cushion: bool, depth: &dyn Fn(usize) -> f64| -> Vec<usize> {
            self.r
                .conditions
                .iter()
                .enumerate()
                .filter(|(_, c)| on_cushion(c) == cushion && c.condition.probability > 0.0)
                .filter(|(ci, c)| {
                    let hs = crate::mission::short_term::hs_over_depth(self.m, &c.condition);
                    match (map, hs) {
                        (Some(t), Some((ratio, _))) => t.exceeds(ratio),
                        _ => crate::stats::relative_motion_is_doubtful(
                            c.moments.motions[is].rms(),
                            depth(*ci),
                        ),
                    }
                })
                .map(|(ci, _)| ci)
                .collect()
        };
        let skirt = self.m.craft.skirt_depth_m;
        (
            pick(true, &|_| skirt),
            pick(false, &|ci| self.g.surface_depth_m[ci]),
        )
    }
}

/// The term contributing most to the rate at the force `design` and the impact velocity
/// there, or None when no term reaches it.
fn dominant_term(
    terms: &[SlamTerm],
    laws: &[SlamLaw],
    design: f64,
    rho: f64,
) -> Option<(usize, f64)> {
    terms
        .iter()
        .zip(laws)
        .enumerate()
        .filter_map(|(k, (t, law))| {
            let v = law.velocity_for_force_mps(design, rho);
            v.is_finite().then(|| (k, v, t.rate_per_s(v)))
        })
        .filter(|x| x.2 > 0.0)
        .fold(None, |best: Option<(usize, f64, f64)>, x| match best {
            Some(b) if b.2 >= x.2 => Some(b),
            _ => Some(x),
        })
        .map(|(k, v, _)| (k, v))
}

/// Long-term slam statistics of every hard point, craft order.
pub(crate) fn slam_points(m: &Mission, r: &MissionResult) -> Result<Vec<PointSlam>> {
    let cx = SlamContext {
        m,
        r,
        g: PointGeometry::new(m, r)?,
        slam_conditions: (0..r.conditions.len())
            .filter(|&ci| on_cushion(&r.conditions[ci]))
            .collect(),
    };
    let laws = cx.laws()?;
    let mut points = Vec::new();
    for (hi, pl) in laws.into_iter().enumerate() {
        points.push(point_slam(&cx, hi, pl)?);
    }
    Ok(points)
}

/// The statistics of hard point `hi` with its laws `pl`.
fn point_slam(cx: &SlamContext, hi: usize, pl: PointLaws) -> Result<PointSlam> {
    let (craft, g) = (&cx.m.craft, &cx.g);
    let h = &craft.hard_points[hi];
    let rho = craft.water_density_kg_m3;
    let terms = cx.terms(hi, 0);
    let roll_only: Vec<SlamLaw> = pl.roll.iter().map(|(l, _)| l.clone()).collect();
    let roll_scale = |k: usize| pl.roll.get(k).map_or(0.0, |r| r.1);
    let design = cx.force_level(&terms, &pl.force)?;
    let roll = cx.level(&terms, &roll_only, &roll_scale)?;
    let torsion = cx.level(&terms, &pl.force, &|k| g.arms_m[hi][cx.slam_conditions[k]])?;
    // The simulated pulse and centroid of the condition contributing most at the design force.
    let at_design = |rows: fn(&ImpactRows) -> &[(f64, f64)], otherwise: f64| match dominant_term(
        &terms, &pl.force, design, rho,
    ) {
        Some((k, v)) if pl.rows.get(k).is_some_and(|r| !rows(r).is_empty()) => {
            pulse_at(rows(&pl.rows[k]), v)
        }
        _ => otherwise,
    };
    let (doubtful, hull_borne_doubtful) = cx.doubtful(hi);
    Ok(PointSlam {
        name: h.name.clone(),
        x_from_aft_m: h.x_from_aft_m,
        y_m: h.y_m,
        design_force_n: design,
        design_force_half_footprint_n: cx.force_level(&cx.terms(hi, 1), &pl.force)?,
        design_force_double_footprint_n: cx.force_level(&cx.terms(hi, 2), &pl.force)?,
        design_roll_acceleration_rad_s2: roll,
        design_torsion_nm: torsion,
        design_torsion_from_roll_nm: craft.configuration(0).roll_inertia_kgm2() * roll,
        design_pulse_duration_s: at_design(|r| &r.pulse_s, 0.0),
        design_force_x_from_aft_m: at_design(|r| &r.force_x_from_aft_m, h.x_from_aft_m),
        design_force_y_m: at_design(|r| &r.force_y_m, h.y_m),
        force_laws: pl.force,
        roll_laws: pl.roll,
        impact_rows: pl.rows,
        terms,
        doubtful_conditions: doubtful,
        hull_borne_doubtful_conditions: hull_borne_doubtful,
    })
}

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

/// The terms of `terms` whose summed immersion rate stays below
/// [`NEGLIGIBLE_RATE_FRACTION`] of the design rate, rarest first: not simulated.
fn negligible_terms(terms: &[SlamTerm], target_per_h: f64) -> Vec<bool> {
    let mut order: Vec<usize> = (0..terms.len()).collect();
    let rate0 = |k: usize| 3600.0 * terms[k].rate_per_s(0.0);
    order.sort_by(|&a, &b| rate0(a).total_cmp(&rate0(b)).then(a.cmp(&b)));
    let mut dropped = vec![false; terms.len()];
    let mut sum = 0.0;
    for &k in &order {
        sum += rate0(k);
        if sum > NEGLIGIBLE_RATE_FRACTION * target_per_h {
            break;
        }
        dropped[k] = true;
    }
    dropped
}

/// The impact velocities simulated for a term ([`SIMULATED_RATE_MULTIPLES`]).
fn simulated_velocities(t: &SlamTerm, target_per_h: f64) -> Vec<f64> {
    let rate0 = 3600.0 * t.rate_per_s(0.0);
    let vs: Vec<f64> = SIMULATED_RATE_MULTIPLES
        .iter()
        .map(|k| k * target_per_h)
        .filter(|&rk| rk < rate0)
        .map(|rk| t.sigma_dot_mps * (2.0 * (rate0 / rk).ln()).sqrt())
        .collect();
    if vs.len() >= 2 {
        return vs;
    }
    FALLBACK_VELOCITIES_PER_SIGMA
        .iter()
        .map(|f| f * t.sigma_dot_mps)
        .collect()
}

/// The bow-impact simulation of every hard point in every on-cushion condition that can
/// matter, all (point, condition) pairs in parallel; identical inputs give identical
/// tables and the pairs are collected in order, so the result does not depend on the
/// thread count. Conditions whose immersions all together stay below
/// [`NEGLIGIBLE_RATE_FRACTION`] of the design rate get a law that never reaches any force.
fn simulated_point_laws(cx: &SlamContext) -> Result<Vec<PointLaws>> {
    use rayon::prelude::*;
    let (m, r) = (cx.m, cx.r);
    let craft = &m.craft;
    let (Some(bow), Some(spec)) = (&craft.bow, &craft.slam) else {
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
    let opts = ImpactOptions {
        water_entry: spec.water_entry,
        ..ImpactOptions::default()
    };
    let terms: Vec<Vec<SlamTerm>> = (0..craft.hard_points.len())
        .map(|hi| cx.terms(hi, 0))
        .collect();
    let dropped: Vec<Vec<bool>> = terms
        .iter()
        .map(|t| negligible_terms(t, r.target_rate_per_h))
        .collect();
    let pairs: Vec<(usize, usize)> = terms
        .iter()
        .enumerate()
        .flat_map(|(hi, t)| (0..t.len()).map(move |k| (hi, k)))
        .collect();
    let laws: Vec<Result<(SlamLaw, SlamLaw, ImpactRows)>> = pairs
        .par_iter()
        .map(|&(hi, k)| {
            let t = &terms[hi][k];
            if dropped[hi][k] || !(t.sigma_m > 0.0 && t.sigma_dot_mps > 0.0) {
                return Ok((never.clone(), never.clone(), ImpactRows::default()));
            }
            let h = &craft.hard_points[hi];
            let ci = cx.slam_conditions[k];
            let c = &r.conditions[ci].condition;
            let case = ImpactCase {
                speed_mps: c.speed_mps,
                heading_rad: c.heading_deg.to_radians(),
                omega_rad_s: t.sigma_dot_mps / t.sigma_m,
                clearance_m: cx.g.clearances_m[hi][ci].max(0.0),
                velocity_mps: t.sigma_dot_mps,
                point_x_from_aft_m: h.x_from_aft_m,
                point_y_m: h.y_m,
                footprint_m: (h.footprint_length_m, h.footprint_width_m),
            };
            let vs = simulated_velocities(t, r.target_rate_per_h);
            let s = simulated_laws(&m.configuration(c), bow, &case, &vs, &opts)?;
            Ok((s.force, s.roll_acceleration, s.rows))
        })
        .collect();
    let mut out = vec![PointLaws::default(); craft.hard_points.len()];
    for (&(hi, _), l) in pairs.iter().zip(laws) {
        let (lf, la, rows) = l?;
        out[hi].force.push(lf);
        out[hi].roll.push((la, 1.0));
        out[hi].rows.push(rows);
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

/// Quasi-static slam loads of an upward force `force_n` at (x from the aft edge, y) at the
/// stations.
fn quasi_static_of(
    design: &Configuration,
    st: &Stations,
    (x_from_aft_m, y_m): (f64, f64),
    force_n: f64,
) -> Result<PerKind<Vec<f64>>> {
    let (x, y) = design.to_cg_axes(x_from_aft_m, y_m);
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
    // Where the slam load cases act: the hard point. (The simulated centroid,
    // `design_force_x_from_aft_m`/`design_force_y_m`, is computed for every point; applying
    // it here moves the golden outputs and waits for their re-blessing.)
    let at = |p: &PointSlam| (p.x_from_aft_m, p.y_m);
    // The torsion case: (force, x, y) at `at`. The torque is force × the offset there on the
    // force-offset route; on the paper's route it is I_φ α whatever the arm (the force at the
    // hard point when `at` lies on the c.g.'s axis, e.g. a head-sea centroid).
    let torsion_case = |p: &PointSlam| -> (f64, f64, f64) {
        let (xc, yc) = at(p);
        match spec_slam.torsion {
            TorsionRoute::RollAcceleration => {
                let y = if yc != design.cg_y_m { yc } else { p.y_m };
                let arm = (y - design.cg_y_m).abs();
                let f = if arm > 0.0 {
                    p.design_torsion_from_roll_nm / arm
                } else {
                    p.design_force_n
                };
                (f, xc, y)
            }
            TorsionRoute::ForceOffset => (p.design_force_n, xc, yc),
        }
    };
    if let Some(p) = bend {
        let v = quasi_static_of(design, st, at(p), p.design_force_n)?;
        parts.quasi_static[LoadKind::Shear] = v[LoadKind::Shear].clone();
        parts.quasi_static[LoadKind::Bending] = v[LoadKind::Bending].clone();
    }
    if let Some(p) = tors {
        let (f, x, y) = torsion_case(p);
        parts.quasi_static[LoadKind::Torsion] =
            quasi_static_of(design, st, (x, y), f)?[LoadKind::Torsion].clone();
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
            .map(|p| (p.design_force_n, at(p).0))
            .unwrap_or((0.0, craft.length_m));
        // The torque acts where the off-centre slam's force acts (regression: it was applied
        // at the bending point's x).
        let (torque, xt) = tors
            .map(|p| {
                let (f, x, y) = torsion_case(p);
                (-f * (y - design.cg_y_m), x)
            })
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
    let envelope = |kind: LoadKind| -> Result<Envelope> {
        let parts = |static_load| Parts {
            static_load,
            quasi_static: &slam.quasi_static[kind],
            dynamic: &slam.dynamic[kind],
            seaway: r.level(kind),
        };
        let up = combine(m.combination, kind, &parts(&static_upper[kind]))?;
        let lo = combine(m.combination, kind, &parts(&static_lower[kind]))?;
        Ok(Envelope {
            upper: up.upper,
            lower: lo.lower,
            governing: up.governing,
            ..lo
        })
    };
    PerKind::try_from_fn(envelope)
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
