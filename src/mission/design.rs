//! Design loads of a mission: the stage between the seaway statistics and the report.
//!
//! The data path of a mission is `Mission` → [`MissionResult`] (`Mission::run`: seaway
//! statistics per condition and station) → [`DesignLoads`] ([`DesignLoads::compute`]: slam,
//! static per weight condition, quasi-static and structural-dynamic slam, landing, the
//! combined and design envelopes with their governing cases; Lavis & Bartholomew 1975,
//! Lavis & Bartholomew (1975) §§E–F, DESIGN §§6–7) → `report` (text, CSV, JSON, SVG as bytes, formatting
//! only). A library user gets the design envelopes from here without building a report, and
//! `DesignLoads` serialises (serde) for a notebook or another program.
//!
//! Conventions: every value is SI (N, N·m, m); stations are those of the mission result
//! (x from the cushion's aft edge, y from the centreline); signs as in `loads` (shear: net
//! downward force aft of the station; bending positive hogging; torsion about +x,
//! starboard-down positive). Per-kind values are indexed by [`LoadKind`] ([`PerKind`]) and
//! serialise as maps keyed by the kind's name.

use super::limit::{self, DesignCase, DesignEnvelope, PointSlam, SdStatus};
use super::run::{KSigmaCondition, MissionResult, K_SIGMA_ROUND_OFF};
use super::Mission;
use crate::combine::Envelope;
use crate::error::Result;
pub use crate::loads::PerKind;
use crate::loads::{LoadKind, Stations};
use crate::slam::cases::{Contact, SdResult};

/// Index and value of the largest (`sign` = 1) or smallest (`sign` = −1) entry, the first
/// of those equal to round-off of the slice's largest magnitude ([`crate::governing`]: so
/// the station reported is deterministic and a round-off change cannot move it); (0, 0) for
/// an empty or all-NaN slice.
pub fn extreme(v: &[f64], sign: f64) -> (usize, f64) {
    let floor = v
        .iter()
        .filter(|x| !x.is_nan())
        .fold(0.0, |m: f64, x| m.max(x.abs()));
    match crate::governing::largest(
        v.iter().map(|x| sign * x),
        floor,
        crate::governing::Prefer::First,
    ) {
        Some(i) => (i, v[i]),
        None => (0, 0.0),
    }
}

/// Kσ = design level / σ of one condition, with the condition it belongs to.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct KSigma {
    /// Index of the condition in [`MissionResult::conditions`].
    pub condition: usize,
    /// rms of the load in that condition at mid-section (centreline), SI.
    pub sigma: f64,
    /// `None` when σ is zero or round-off against the level.
    pub k: Option<f64>,
    /// Why `k` is `None`.
    pub note: Option<String>,
}

/// Kσ at mid-section (centreline) for the most frequent and the most severe condition
/// (`None` without conditions).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct KSigmaCases {
    /// The condition of the largest probability.
    pub most_frequent: Option<KSigma>,
    /// The condition of the largest σ.
    pub most_severe: Option<KSigma>,
}

impl KSigmaCases {
    /// Kσ of `kind` at mid-section (centreline), the conditions chosen as
    /// [`MissionResult::k_sigma`] chooses them.
    pub fn new(r: &MissionResult, kind: LoadKind) -> KSigmaCases {
        let i = r.reference_index(kind);
        let level = r.level(kind)[i];
        let sig = |c: usize| r.conditions[c].moments.load(kind)[i].rms();
        let frequent = r.k_sigma_condition(kind, KSigmaCondition::MostFrequent);
        let severe = r.k_sigma_condition(kind, KSigmaCondition::MostSevere);
        let case = |c: usize| {
            let sigma = sig(c);
            let (k, note) = if sigma > K_SIGMA_ROUND_OFF * level && sigma > 0.0 {
                (Some(level / sigma), None)
            } else if level > 0.0 {
                (None, Some(format!(
                    "undefined: sigma of {} in this condition is below {K_SIGMA_ROUND_OFF:e} x the design level (round-off: the load vanishes there, as torsion does by symmetry in head seas)",
                    kind.name(),
                )))
            } else {
                (
                    None,
                    Some(format!(
                        "undefined: the design level and sigma of {} in this condition are both 0",
                        kind.name()
                    )),
                )
            };
            KSigma {
                condition: c,
                sigma,
                k,
                note,
            }
        };
        KSigmaCases {
            most_frequent: frequent.map(case),
            most_severe: severe.map(case),
        }
    }
}

/// Everything a mission's loads are sized to, derived from its seaway statistics: the
/// stage after [`MissionResult`] and before the report (module notes). SI values at the
/// stations of the mission result.
#[derive(Debug, Clone, serde::Serialize)]
#[non_exhaustive]
pub struct DesignLoads {
    /// Long-term slam statistics of every hard point (craft order).
    pub points: Vec<PointSlam>,
    /// Index into `points` of the point driving the bending slam (the largest design force
    /// on the centreline) and of the off-centre point driving torsion.
    pub bending_point: Option<usize>,
    /// Index into `points` of the off-centre point driving the torsion slam.
    pub torsion_point: Option<usize>,
    /// Static load of every weight condition (craft order) per kind and station.
    pub static_by_weight: Vec<PerKind<Vec<f64>>>,
    /// Static load on each envelope side: per station the weight condition worst for the
    /// upper (largest) and the lower (smallest) side.
    pub static_upper: PerKind<Vec<f64>>,
    /// Static load on the lower side: per station the smallest over the weight conditions.
    pub static_lower: PerKind<Vec<f64>>,
    /// Which weight condition gives each side its static load, per kind and station;
    /// `None` when every weight condition gives the same load to round-off (1e-9 of
    /// [`DesignLoads::static_scale`]) and there is more than one.
    pub static_upper_weight: PerKind<Vec<Option<usize>>>,
    /// Which weight condition gives the lower side its static load (as `static_upper_weight`).
    pub static_lower_weight: PerKind<Vec<Option<usize>>>,
    /// Quasi-static slam (design weight condition): shear and bending from the bending
    /// point, torsion from the torsion point; 0 for the transverse kinds.
    pub quasi_static: PerKind<Vec<f64>>,
    /// The structural-dynamic slam part the combination rule uses (total for `paper`,
    /// increment for `consistent`); 0 unless `sd_status` is computed.
    pub dynamic: PerKind<Vec<f64>>,
    /// The structural-dynamic slam in full (modes, total, increment).
    pub sd: Option<SdResult>,
    /// Why `sd` is `None` (notably [`SdStatus::NoHullBeam`]: slam law without `hull_beam`).
    pub sd_status: SdStatus,
    /// Seaway-and-slam envelopes by the mission's combination rule, with the governing
    /// component per station.
    pub envelopes: PerKind<Envelope>,
    /// Landing cases on the design weight condition: (contact, loads per kind).
    pub landing: Vec<(Contact, PerKind<Vec<f64>>)>,
    /// The envelope to size to: per side the larger of the seaway-and-slam envelope and
    /// every landing case, naming the case that governs at each station.
    pub design: PerKind<DesignEnvelope>,
    /// Kσ of the seaway level at mid-section (centreline) for the most frequent and the
    /// most severe condition.
    pub k_sigma: PerKind<KSigmaCases>,
}

impl DesignLoads {
    /// The design loads of mission `m` from its seaway statistics `r` (`m.run(..)`).
    pub fn compute(m: &Mission, r: &MissionResult) -> Result<DesignLoads> {
        let spec = limit::station_spec(r);
        let points = limit::slam_points(m, r)?;
        let bending_point = limit::pick_point(&points, true);
        let torsion_point = limit::pick_point(&points, false);
        let static_by_weight = limit::static_by_weight(m, &spec)?;
        let (static_upper, static_lower) = limit::static_sides(&static_by_weight);
        let design_cfg = m.craft.configuration(0);
        let st = Stations::new(&design_cfg, &spec)?;
        let station_count = PerKind::from_fn(|k| static_upper[k].len());
        let slam = limit::slam_parts(
            m,
            &points,
            (bending_point, torsion_point),
            &design_cfg,
            &st,
            &station_count,
        )?;
        let envelopes = limit::envelopes(m, r, (&static_upper, &static_lower), &slam)?;
        let landing = limit::landing_cases(m, &design_cfg, &st)?;
        let design = limit::design_envelopes(&envelopes, &landing);
        let mut d = DesignLoads {
            points,
            bending_point,
            torsion_point,
            static_upper_weight: PerKind::default(),
            static_lower_weight: PerKind::default(),
            static_by_weight,
            static_upper,
            static_lower,
            quasi_static: slam.quasi_static,
            dynamic: slam.dynamic,
            sd: slam.sd,
            sd_status: slam.sd_status,
            envelopes,
            landing,
            design,
            k_sigma: PerKind::from_fn(|k| KSigmaCases::new(r, k)),
        };
        d.static_upper_weight = PerKind::from_fn(|k| d.static_side_weights(k, 1.0));
        d.static_lower_weight = PerKind::from_fn(|k| d.static_side_weights(k, -1.0));
        Ok(d)
    }

    /// The largest |static load| of `kind` over stations and weight conditions: static
    /// values below 1e-9 of it are round-off (a zero by symmetry).
    pub fn static_scale(&self, kind: LoadKind) -> f64 {
        self.static_by_weight
            .iter()
            .flat_map(|s| s[kind].iter())
            .fold(0.0f64, |a, x| a.max(x.abs()))
    }

    /// Per station, the weight condition whose static load of `kind` is the largest
    /// (`sign` = 1, the upper side) or smallest (−1); `None` when they agree to round-off.
    fn static_side_weights(&self, kind: LoadKind, sign: f64) -> Vec<Option<usize>> {
        let scale = self.static_scale(kind);
        let n = self.static_upper[kind].len();
        (0..n)
            .map(|i| {
                let v: Vec<f64> = self.static_by_weight.iter().map(|s| s[kind][i]).collect();
                let (hi, lo) = (extreme(&v, 1.0).1, extreme(&v, -1.0).1);
                if v.len() > 1 && hi - lo <= 1e-9 * scale {
                    return None;
                }
                Some(extreme(&v, sign).0)
            })
            .collect()
    }

    /// Upper and lower seaway-and-slam envelope of one load kind at the stations.
    pub fn envelope(&self, kind: LoadKind) -> (&[f64], &[f64]) {
        let e = &self.envelopes[kind];
        (&e.upper, &e.lower)
    }

    /// Whether any landing case governs a side of the design envelope of `kind`
    /// somewhere: (stations where it governs the upper side, the lower side).
    pub fn landing_governs(&self, kind: LoadKind) -> (usize, usize) {
        let d = &self.design[kind];
        let count = |cases: &[DesignCase]| {
            cases
                .iter()
                .filter(|c| **c != DesignCase::SeawayAndSlam)
                .count()
        };
        (count(&d.upper_case), count(&d.lower_case))
    }
}
