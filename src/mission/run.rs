//! The mission run: one condition loop for every long-term quantity.
//!
//! Every condition (regime × cell × heading × weight) is solved once by
//! `stats::condition_moments`, which yields the rms and mean frequency of every sectional load
//! at every station and of the relative motion at every hard-structure point. The long-term
//! rate (Lavis & Bartholomew 1975 Eq. 16) and the 1/50-hr level then come from those moments alone.
//! Conditions run in parallel (rayon) and are collected in enumeration order, so the result
//! does not depend on the thread count.

use super::{Mission, Regime, Surface};
use crate::craft::Configuration;
use crate::dynamics::Model;
use crate::environment::{
    sea_components, ComponentSource, Environment, FrequencyGrid, GridSpec, SeaSpectrum,
    ShortCrested, SpectrumError,
};
use crate::error::{At, Error, Result};
use crate::loads::PerKind;
use crate::loads::{Integrator, LoadKind, StationSpec, Stations};
use crate::stats::longterm::{dominant_term, exceedance_rate_per_hour, level_at_rate, RateTerm};
use crate::stats::{
    model_moments, ConditionMoments, GeometryTables, Moments, MotionChannel, WaveTables,
};
use crate::strip_theory::{self, HullSections, StripModel, DEFAULT_STRIPS};
use crate::units::{Dim, KNOT_MPS};
use rayon::prelude::*;

/// One operating condition of the mission.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Condition {
    /// The regime (on/off cushion, water/terrain).
    pub regime: Regime,
    /// Index of the regime in the mission's `regimes`.
    pub regime_index: usize,
    /// Envelope cell (None for terrain).
    pub cell: Option<usize>,
    /// Speed the condition is evaluated at, m/s.
    pub speed_mps: f64,
    /// Significant wave height (sea) or the terrain's rms height × 4 (terrain), m.
    pub hs_m: f64,
    /// Heading, deg (180 head seas, 0 following).
    pub heading_deg: f64,
    /// Index of the weight condition in the craft's conditions.
    pub weight: usize,
    /// P(regime) · P(cell) · P(heading) · P(weight).
    pub probability: f64,
    /// The cell's corner speed exceeded the craft's speed-in-waves limit; evaluated at the limit.
    pub speed_limited: bool,
}

/// Per-condition statistics kept for the long-term sums.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ConditionResult {
    /// The condition.
    pub condition: Condition,
    /// Its spectral moments of motions and loads.
    pub moments: ConditionMoments,
}

/// How the 1/return-period seaway level is found at each station (`seaway_levels`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeawayLevels {
    /// The long-term sum over every condition at every station (Lavis & Bartholomew 1975 Eq. 16).
    #[default]
    Full,
    /// The paper's shortcut: Kσ = L / σ at mid-section (centreline for the transverse
    /// loads) of the condition with the largest σ there, times that condition's σ at
    /// every station.
    KSigmaMostSevere,
    /// The same with the most probable condition.
    KSigmaMostFrequent,
}

impl SeawayLevels {
    /// The mission-file spelling.
    pub fn name(self) -> &'static str {
        match self {
            SeawayLevels::Full => "full",
            SeawayLevels::KSigmaMostSevere => "k_sigma_most_severe",
            SeawayLevels::KSigmaMostFrequent => "k_sigma_most_frequent",
        }
    }
}

/// Which condition a Kσ belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KSigmaCondition {
    /// The most probable condition (the last of equals to round-off, in enumeration order).
    MostFrequent,
    /// The condition with the largest σ at the reference station (the last of equals to
    /// round-off).
    MostSevere,
}

/// A σ below this fraction of the design level is round-off (the load vanishes in that
/// condition, as torsion does by symmetry in head seas): no Kσ scales it into a level. The
/// long-term rate terms use it against the largest condition's σ ([`MissionResult::terms`]).
pub const K_SIGMA_ROUND_OFF: f64 = 1e-9;

/// The shortcut as applied to one load: level(x) = `k_sigma` × σ of `condition` at x.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct KSigmaScaling {
    /// Index into `MissionResult::conditions`.
    pub condition: usize,
    /// L / σ at the reference station (mid-section, or centreline for transverse loads).
    pub k_sigma: f64,
}

/// Everything the mission yields before slam and combination.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct MissionResult {
    /// Every condition with its statistics, in enumeration order (conditions.csv).
    pub conditions: Vec<ConditionResult>,
    /// Longitudinal stations, x from the aft edge (user axes), m.
    pub stations_x_m: Vec<f64>,
    /// Transverse stations, y from the centreline, m.
    pub stations_y_m: Vec<f64>,
    /// Index of the longitudinal station nearest mid-section.
    pub mid_index: usize,
    /// Index of the transverse station nearest the centreline.
    pub centreline_index: usize,
    /// The 1/return-period seaway level per load kind (indexed by `LoadKind`) per station.
    pub limit_levels: PerKind<Vec<f64>>,
    /// How `limit_levels` were found (the mission's `seaway_levels`).
    pub seaway_levels: SeawayLevels,
    /// Per load kind: the Kσ scaling behind its levels under a
    /// shortcut; `None` under `full`, and under a shortcut where it is undefined for that
    /// load (the condition's σ at the reference station is 0 or below K_SIGMA_ROUND_OFF ×
    /// the level), whose levels are then the full long-term sum.
    pub k_sigma_scaling: PerKind<Option<KSigmaScaling>>,
    /// Which condition dominates the exceedance at the design level, per kind, at mid-section.
    pub dominant_condition: PerKind<Option<usize>>,
    /// Target rate, exceedances per hour.
    pub target_rate_per_h: f64,
    /// Hard-structure point names, in motion-channel order (submergence, velocity pairs).
    pub hard_points: Vec<String>,
    /// Frequency-grid check on the condition dominating mid-section bending: the largest
    /// relative change of an rms or rate rms (√m0, √m2) when the step is halved (Err: it did
    /// not converge, and why).
    pub grid_check: Option<(usize, std::result::Result<f64, std::sync::Arc<Error>>)>,
}

impl MissionResult {
    /// The 1/return-period seaway level of `kind` per station (N or N·m, ≥ 0).
    pub fn level(&self, kind: LoadKind) -> &[f64] {
        &self.limit_levels[kind]
    }

    /// Stations where the seaway level of `kind` is zero only because the return period is
    /// shorter than the response's mean period: the load crosses zero (f_L(0) > 0), but
    /// less often than once per return period, so no level is exceeded that often.
    pub fn stations_below_return_rate(&self, kind: LoadKind, return_period_h: f64) -> Vec<usize> {
        (0..self.level(kind).len())
            .filter(|&i| {
                let f0 =
                    crate::stats::longterm::exceedance_rate_per_hour(&self.terms(kind, i), 0.0);
                f0 > 0.0 && f0 <= 1.0 / return_period_h
            })
            .collect()
    }

    /// Long-term rate terms of one load at one station.
    ///
    /// A condition whose σ is round-off of the largest condition's (below
    /// [`K_SIGMA_ROUND_OFF`] of it: torsion by symmetry in head seas) contributes no peaks: its
    /// σ is set to 0. Its "mean frequency" would be that of the round-off, which changes
    /// with the order of the arithmetic, and it would enter the rate at level 0.
    pub fn terms(&self, kind: LoadKind, station: usize) -> Vec<RateTerm> {
        let rms = |c: &ConditionResult| c.moments.load(kind)[station].rms();
        let largest = self.conditions.iter().map(rms).fold(0.0, f64::max);
        self.conditions
            .iter()
            .map(|c| {
                let m = c.moments.load(kind)[station];
                let sigma = m.rms();
                RateTerm {
                    probability: c.condition.probability,
                    mean_frequency_hz: m.mean_frequency_hz(),
                    sigma: if sigma > K_SIGMA_ROUND_OFF * largest {
                        sigma
                    } else {
                        0.0
                    },
                }
            })
            .collect()
    }

    /// The exceedance curve (level, occurrences per hour) of one load at one station.
    pub fn exceedance_curve(
        &self,
        kind: LoadKind,
        station: usize,
        points: usize,
    ) -> Vec<(f64, f64)> {
        let terms = self.terms(kind, station);
        let top =
            1.5 * self.level(kind)[station].max(terms.iter().map(|t| t.sigma).fold(0.0, f64::max));
        (0..points)
            .map(|i| {
                let l = top * i as f64 / (points - 1).max(1) as f64;
                (l, exceedance_rate_per_hour(&terms, l))
            })
            .collect()
    }

    /// The reference station of a load: mid-section, or the centreline for transverse loads.
    pub fn reference_index(&self, kind: LoadKind) -> usize {
        if kind.is_transverse() {
            self.centreline_index
        } else {
            self.mid_index
        }
    }

    /// The condition a Kσ of `kind` belongs to (None without conditions).
    pub fn k_sigma_condition(&self, kind: LoadKind, which: KSigmaCondition) -> Option<usize> {
        let i = self.reference_index(kind);
        let n = self.conditions.len();
        let key = |c: usize| match which {
            KSigmaCondition::MostFrequent => self.conditions[c].condition.probability,
            KSigmaCondition::MostSevere => self.conditions[c].moments.load(kind)[i].rms(),
        };
        // The last of equals (to round-off: crate::governing), as documented on the variants.
        crate::governing::largest((0..n).map(key), 0.0, crate::governing::Prefer::Last)
    }

    /// Kσ = L_1/50 / σ at mid-section for the most frequent and the most severe condition
    /// (0 where that σ is 0). The level at mid-section is the full long-term one under
    /// every `seaway_levels` choice, so Kσ does not depend on it.
    pub fn k_sigma(&self, kind: LoadKind) -> (f64, f64) {
        let i = self.reference_index(kind);
        let level = self.level(kind)[i];
        let k = |which| {
            let s = self
                .k_sigma_condition(kind, which)
                .map(|c| self.conditions[c].moments.load(kind)[i].rms())
                .unwrap_or(0.0);
            if s > 0.0 {
                level / s
            } else {
                0.0
            }
        };
        (
            k(KSigmaCondition::MostFrequent),
            k(KSigmaCondition::MostSevere),
        )
    }

    /// The 1/return-period level of one load at every station, as `how` asks, and the Kσ
    /// scaling used (None: the full long-term sum at every station).
    fn levels_at_stations(
        &self,
        kind: LoadKind,
        target: f64,
        how: SeawayLevels,
    ) -> (Vec<f64>, Option<KSigmaScaling>) {
        let n = if kind.is_transverse() {
            self.stations_y_m.len()
        } else {
            self.stations_x_m.len()
        };
        let full = || {
            (0..n)
                .map(|i| level_at_rate(&self.terms(kind, i), target))
                .collect()
        };
        let which = match how {
            SeawayLevels::Full => return (full(), None),
            SeawayLevels::KSigmaMostSevere => KSigmaCondition::MostSevere,
            SeawayLevels::KSigmaMostFrequent => KSigmaCondition::MostFrequent,
        };
        let at = self.reference_index(kind);
        let level = level_at_rate(&self.terms(kind, at), target);
        let Some(c) = self.k_sigma_condition(kind, which) else {
            return (full(), None);
        };
        let sigma = self.conditions[c].moments.load(kind);
        let s_at = sigma[at].rms();
        if !(s_at > 0.0 && s_at > K_SIGMA_ROUND_OFF * level) {
            return (full(), None);
        }
        let k_sigma = level / s_at;
        let mut levels: Vec<f64> = sigma.iter().map(|m| k_sigma * m.rms()).collect();
        // Exactly the long-term level at the reference station, not (L/σ)·σ.
        levels[at] = level;
        (
            levels,
            Some(KSigmaScaling {
                condition: c,
                k_sigma,
            }),
        )
    }
}

impl Mission {
    /// Enumerates the conditions with their probabilities.
    pub fn conditions(&self) -> Vec<Condition> {
        let mut out = Vec::new();
        for (ri, r) in self.regimes.iter().enumerate() {
            let corners: Vec<(Option<usize>, f64, f64, f64, bool)> = match &r.surface {
                Surface::Sea { cells, .. } => cells
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        let (speed, limited) = match self.speed_limit_mps(c.hs_hi_m) {
                            Some(lim) if c.speed_hi_mps > lim => (lim, true),
                            _ => (c.speed_hi_mps, false),
                        };
                        (Some(i), c.probability, speed, c.hs_hi_m, limited)
                    })
                    .collect(),
                Surface::Terrain {
                    spectrum,
                    speed_mps,
                } => {
                    vec![(
                        None,
                        1.0,
                        *speed_mps,
                        4.0 * spectrum.variance_m2().sqrt(),
                        false,
                    )]
                }
            };
            // χ and −χ (from port and from starboard) share an oblique heading's probability.
            // A user transfer-function table describes the headings it lists, as tabulated:
            // its one-sided transverse shear at a point load does not mirror (V(0⁻) ↔ V(0⁺)).
            let both_sides = self.headings_from_both_sides && r.table.is_none();
            let headings: Vec<(f64, f64)> = r
                .headings_rad
                .iter()
                .flat_map(|&(chi, p)| {
                    let oblique = chi > 0.0 && chi < std::f64::consts::PI;
                    if both_sides && oblique {
                        vec![(chi, 0.5 * p), (-chi, 0.5 * p)]
                    } else {
                        vec![(chi, p)]
                    }
                })
                .collect();
            for &(cell, pc, speed, hs, limited) in &corners {
                for &(heading, ph) in &headings {
                    for &(weight, pw) in &r.weights {
                        out.push(Condition {
                            regime: r.regime,
                            regime_index: ri,
                            cell,
                            speed_mps: speed,
                            hs_m: hs,
                            heading_deg: heading.to_degrees(),
                            weight,
                            probability: r.fraction * pc * ph * pw,
                            speed_limited: limited,
                        });
                    }
                }
            }
        }
        out
    }

    /// The configuration a condition runs in (on cushion or hull-borne).
    pub fn configuration(&self, c: &Condition) -> Configuration {
        match c.regime {
            Regime::OffCushionWater => self
                .craft
                .floating_configuration(c.weight, self.regimes[c.regime_index].heave_damping_ratio),
            _ => self.craft.configuration(c.weight),
        }
    }

    /// The stations every condition shares (user axes): evenly spaced or as listed, plus
    /// both ends, the mid-section and the c.g. of every weight condition along, and both
    /// sides and the centreline across.
    pub fn station_lists(&self) -> (Vec<f64>, Vec<f64>) {
        let l = self.craft.length_m;
        let b = self.craft.beam_m;
        let spread = |c: &super::StationChoice, lo: f64, span: f64| -> Vec<f64> {
            match c {
                super::StationChoice::Count(n) => {
                    let n = (*n).max(2);
                    (0..n)
                        .map(|i| lo + span * i as f64 / (n - 1) as f64)
                        .collect()
                }
                super::StationChoice::At(v) => {
                    let mut v = v.clone();
                    v.extend([lo, lo + span]);
                    v
                }
            }
        };
        let mut xs = spread(&self.stations_along, 0.0, l);
        xs.push(l / 2.0);
        let mut ys = spread(&self.stations_across, -b / 2.0, b);
        ys.push(0.0);
        for cfg in self.craft.configurations() {
            xs.push(cfg.cg_from_aft_m);
        }
        xs.sort_by(f64::total_cmp);
        xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * l);
        ys.sort_by(f64::total_cmp);
        ys.dedup_by(|p, q| (*p - *q).abs() < 1e-9 * b);
        (xs, ys)
    }

    /// Each station's distance from the cushion's aft edge (along) and port edge (across),
    /// m, in the order of [`Mission::station_lists`]: the same for every weight condition.
    pub fn edge_distances(&self) -> (Vec<f64>, Vec<f64>) {
        let (l, b) = (self.craft.length_m, self.craft.beam_m);
        let (xs, ys) = self.station_lists();
        (
            xs.iter().map(|x| x.clamp(0.0, l)).collect(),
            ys.iter().map(|y| (y + b / 2.0).clamp(0.0, b)).collect(),
        )
    }

    /// Runs every condition. `progress(done, total)` is called as conditions finish (from
    /// worker threads); the library itself never prints.
    pub fn run(&self, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<MissionResult> {
        let conditions = self.condition_results(progress)?;
        let (xs, ys) = self.station_lists();
        let spec = StationSpec::List {
            x_from_aft_m: xs.clone(),
            y_m: ys.clone(),
        };
        let target = 1.0 / self.return_period_h;
        let base = self.craft.configuration(0);
        let st = Stations::new(&base, &spec)?;
        let mid_index = st.mid_index(&base);
        let centreline_index = st.centreline_index(&base);
        let mut result = MissionResult {
            conditions,
            stations_x_m: xs,
            stations_y_m: ys,
            mid_index,
            centreline_index,
            limit_levels: Default::default(),
            seaway_levels: self.seaway_levels,
            k_sigma_scaling: PerKind::default(),
            dominant_condition: PerKind::default(),
            target_rate_per_h: target,
            hard_points: self
                .craft
                .hard_points
                .iter()
                .map(|h| h.name.clone())
                .collect(),
            grid_check: None,
        };
        for kind in LoadKind::ALL {
            let (levels, scaling) = result.levels_at_stations(kind, target, self.seaway_levels);
            let at = result.reference_index(kind);
            result.dominant_condition[kind] = dominant_term(&result.terms(kind, at), levels[at]);
            result.limit_levels[kind] = levels;
            result.k_sigma_scaling[kind] = scaling;
        }
        if let Some(d) = result.dominant_condition[LoadKind::Bending] {
            let c = &result.conditions[d].condition;
            let check = self.grid_check(c, &spec).map_err(std::sync::Arc::new);
            result.grid_check = Some((d, check));
        }
        Ok(result)
    }

    /// The seaway part of [`Mission::run`]: every condition's spectral moments, in
    /// enumeration order. `progress(done, total)` as in `run`.
    ///
    /// Conditions whose input has the same wave numbers (one sea state and heading: every
    /// speed, weight and regime of it) form a group that shares the station wave factors;
    /// within a group, conditions of one weight share the planform integrals and the hard
    /// points' surface elevations (the other regime's surface depth changes only the
    /// attenuation), and a group whose heading mirrors an earlier one's takes its along-hull
    /// station factors (`MirrorTables`). Groups run in parallel;
    /// each condition's arithmetic is the same whatever the grouping and thread count, and
    /// results are returned in enumeration order.
    pub fn condition_results(
        &self,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Vec<ConditionResult>> {
        let conditions = self.conditions();
        let (xs, ys) = self.station_lists();
        let spec = StationSpec::List {
            x_from_aft_m: xs,
            y_m: ys,
        };
        let total = conditions.len();
        let mut slots: Vec<Option<Result<ConditionResult>>> = (0..total).map(|_| None).collect();
        let grids = SeaGrids::default();
        let prepared: Vec<Option<Prepared>> = conditions
            .par_iter()
            .map(|c| self.prepare(c, &spec, &grids))
            .collect::<Vec<_>>()
            .into_iter()
            .zip(&mut slots)
            .map(|(p, slot)| p.map_err(|e| *slot = Some(Err(e))).ok())
            .collect();
        // Groups in order of first appearance; a table regime stands alone.
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut by_key: std::collections::BTreeMap<Vec<u64>, usize> = Default::default();
        for (i, p) in prepared.iter().enumerate() {
            let Some(p) = p else { continue };
            if self.regimes[conditions[i].regime_index].table.is_some() {
                groups.push(vec![i]);
                continue;
            }
            let key: Vec<u64> = p
                .comps
                .iter()
                .flat_map(|c| [c.kx_rad_per_m.to_bits(), c.ky_rad_per_m.to_bits()])
                .collect();
            match by_key.get(&key) {
                Some(&g) => groups[g].push(i),
                None => {
                    by_key.insert(key, groups.len());
                    groups.push(vec![i]);
                }
            }
        }
        let done = std::sync::atomic::AtomicUsize::new(0);
        let tick = || {
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n, total);
        };
        let sections = section_tables(self)?;
        let mirrors = MirrorTables::default();
        let ran: Vec<Vec<(usize, Result<ConditionResult>)>> = groups
            .par_iter()
            .map(|g| self.run_group(g, &conditions, &prepared, &sections, &mirrors, &tick))
            .collect();
        for (i, r) in ran.into_iter().flatten() {
            slots[i] = Some(r);
        }
        slots
            .into_iter()
            .map(|r| r.expect("every condition ran"))
            .collect()
    }

    /// A condition's configuration, stations and input components.
    /// A long-crested sea's components come from `grids`, where each sea state's grid is
    /// built once.
    fn prepare(&self, c: &Condition, spec: &StationSpec, grids: &SeaGrids) -> Result<Prepared> {
        let cfg = self.configuration(c);
        let st = Stations::new(&cfg, spec)?;
        let (envs, grid) = self.environments(c)?;
        let (speed_mps, heading_rad) = (c.speed_mps, c.heading_deg.to_radians());
        let mut inputs = envs.iter().map(|env| {
            let sea = self.seaway(c, env);
            match (env, sea.spreading) {
                (Environment::Sea(s), None) => grids
                    .grid(s, &grid)
                    .and_then(|g| sea_components(&g, speed_mps, heading_rad)),
                _ => sea.components_at(speed_mps, heading_rad, &grid),
            }
            .map_err(|e| Error::Condition {
                condition: format!("{c:?}"),
                source: Box::new(e),
            })
        });
        let comps = inputs.next().expect("one spectrum at least")?;
        let family = inputs.collect::<Result<_>>()?;
        Ok(Prepared {
            cfg,
            st,
            comps,
            family,
        })
    }

    /// The conditions of one group (see [`Mission::condition_results`]).
    fn run_group(
        &self,
        members: &[usize],
        conditions: &[Condition],
        prepared: &[Option<Prepared>],
        sections: &[Option<crate::strip_theory::HullSections>],
        mirrors: &MirrorTables,
        tick: &(dyn Fn() + Sync),
    ) -> Vec<(usize, Result<ConditionResult>)> {
        // Per family member (0: the condition's own spectrum), the geometries and station
        // wave tables met so far in the group.
        let mut caches: Vec<MemberCache> = Vec::new();
        let distances = self.edge_distances();
        let mut out = Vec::with_capacity(members.len());
        for &i in members {
            let c = &conditions[i];
            let r = match &prepared[i] {
                None => continue,
                Some(p) => {
                    let bound = match &self.regimes[c.regime_index].surface {
                        Surface::Sea { rule, .. } => rule.family_bound(),
                        Surface::Terrain { .. } => None,
                    };
                    caches.resize_with(caches.len().max(1 + p.family.len()), Default::default);
                    let mut moments =
                        self.spectrum_moments(c, p, sections, &mut caches[0], &distances, mirrors);
                    if let (Some(bound), Ok(first)) = (bound, &moments) {
                        // The bound over the family (stats::family), response by response.
                        let mut all = vec![first.clone()];
                        for (k, comps) in p.family.iter().enumerate() {
                            let q = p.with_comps(comps.clone());
                            let cache = &mut caches[k + 1];
                            match self.spectrum_moments(c, &q, sections, cache, &distances, mirrors)
                            {
                                Ok(m) => all.push(m),
                                Err(e) => {
                                    moments = Err(e);
                                    break;
                                }
                            }
                        }
                        if moments.is_ok() {
                            moments = Ok(crate::stats::family::bound_over_family(&all, bound));
                        }
                    }
                    moments.and_then(|m| self.checked(c, m))
                }
            };
            tick();
            out.push((i, r));
        }
        out
    }

    /// One condition's moments on the input `p.comps`, by the regime's route (transfer
    /// table, strip theory, or the linear model with its geometry and station wave tables
    /// shared through `cache`, one per family member).
    fn spectrum_moments(
        &self,
        c: &Condition,
        p: &Prepared,
        sections: &[Option<crate::strip_theory::HullSections>],
        cache: &mut MemberCache,
        distances: &(Vec<f64>, Vec<f64>),
        mirrors: &MirrorTables,
    ) -> Result<ConditionMoments> {
        let model = Model::new(&p.cfg);
        let channels = hard_point_channels(self, &p.cfg);
        let strip = sections[c.weight]
            .as_ref()
            .filter(|_| self.is_strip_theory(c));
        match (&self.regimes[c.regime_index].table, strip) {
            (Some(t), _) => self.table_condition(t, c, p, channels.len()),
            (None, Some(h)) => strip_condition(self, c, p, &channels, h),
            (None, None) => {
                let geometries = &mut cache.geometries;
                let g = match geometries.iter().position(|g| g.fits(p, &channels)) {
                    Some(g) => g,
                    None => {
                        // Another regime of the same weight (on and off cushion) differs in
                        // the surface depth alone: its tables but for the attenuation.
                        let g = match geometries.iter().find(|g| g.fits_but_depth(p, &channels)) {
                            Some(g) => g.at_depth(&model, p),
                            None => Geometry::new(&model, p, channels, distances),
                        };
                        geometries.push(g);
                        geometries.len() - 1
                    }
                };
                let g = &mut geometries[g];
                let key = edge_bits(&g.integrator);
                let waves = &mut cache.waves;
                let w = match waves.iter().position(|(k, _)| *k == key) {
                    Some(w) => w,
                    None => {
                        waves.push((key, mirrors.tables(&p.comps, &g.integrator)));
                        waves.len() - 1
                    }
                };
                Ok(model_moments(
                    &model,
                    &p.comps,
                    &g.channels,
                    &g.tables,
                    Some((&mut g.integrator, &waves[w].1)),
                ))
            }
        }
    }

    /// Whether a condition's loads come from strip theory's strip forces
    /// (`hull_borne_model: strip_theory` or `database:FILE`).
    pub fn is_strip_theory(&self, c: &Condition) -> bool {
        c.regime == Regime::OffCushionWater && self.regimes[c.regime_index].hull_borne.uses_strips()
    }

    /// The panel-code database whose motions a condition uses (`database:FILE`), if any.
    pub fn database(&self, c: &Condition) -> Option<&crate::hydro::HydroDatabase> {
        match &self.regimes[c.regime_index].hull_borne {
            super::HullBorneModel::Database { database, .. }
                if c.regime == Regime::OffCushionWater =>
            {
                Some(database)
            }
            _ => None,
        }
    }

    /// A condition's environment as its regime spreads it over direction (or not).
    fn seaway<'a>(&'a self, c: &Condition, env: &'a Environment) -> ShortCrested<'a> {
        ShortCrested {
            env,
            spreading: self.regimes[c.regime_index].spreading.as_ref(),
        }
    }

    /// The environment of a condition and the grid the mission integrates it on (for a
    /// family bound, the most probable member).
    fn environment(&self, c: &Condition) -> Result<(Environment, GridSpec)> {
        let (mut envs, grid) = self.environments(c)?;
        Ok((envs.swap_remove(0), grid))
    }

    /// Every environment a condition runs on (the eleven members for a family bound, most
    /// probable first) and the grid the mission integrates them on.
    fn environments(&self, c: &Condition) -> Result<(Vec<Environment>, GridSpec)> {
        if let Surface::Sea { rule, .. } = &self.regimes[c.regime_index].surface {
            let envs = rule.spectra(c.hs_m)?.into_iter().map(Environment::Sea);
            return Ok((envs.collect(), self.frequency_grid));
        }
        let (env, grid) = self.single_environment(c)?;
        Ok((vec![env], grid))
    }

    fn single_environment(&self, c: &Condition) -> Result<(Environment, GridSpec)> {
        Ok(match &self.regimes[c.regime_index].surface {
            Surface::Sea { rule, .. } => (
                Environment::Sea(rule.spectrum(c.hs_m)?),
                self.frequency_grid,
            ),
            // The ridge spectrum spans many decades of μ; a coarser log step still converges
            // (environment tests: 6e-4 at ln_step 0.1).
            Surface::Terrain { spectrum, .. } => (
                Environment::Terrain(spectrum.clone()),
                GridSpec {
                    ln_step: 0.1,
                    ..GridSpec::default()
                },
            ),
        })
    }

    /// Re-runs one condition on finer grids until the rms settles (0.1 %).
    pub fn grid_check(&self, c: &Condition, spec: &StationSpec) -> Result<f64> {
        if self.is_strip_theory(c) {
            let p = self.prepare(c, spec, &SeaGrids::default())?;
            let (env, grid) = self.environment(c)?;
            return strip_grid_check(self, c, &p, &env, &grid);
        }
        let cfg = self.configuration(c);
        let model = Model::new(&cfg);
        let st = Stations::new(&cfg, spec)?;
        let (env, grid) = self.environment(c)?;
        let channels = hard_point_channels(self, &cfg);
        crate::stats::converged_condition_moments(
            &model,
            &self.seaway(c, &env),
            c.speed_mps,
            c.heading_deg.to_radians(),
            &grid,
            &channels,
            Some(&st),
            1e-3,
        )
        .map(|(_, conv)| conv.relative_change)
    }

    /// A hull-borne condition from a user transfer-function table.
    fn table_condition(
        &self,
        t: &super::tftable::TransferTable,
        c: &Condition,
        p: &Prepared,
        n_motions: usize,
    ) -> Result<ConditionMoments> {
        // The table is not interpolated in speed: a condition needs its own speed
        // tabulated (regression `a_table_without_the_condition_speed_is_refused`).
        let near = t.nearest_speed_mps(c.heading_deg, c.speed_mps);
        if near.is_none_or(|s| (s - c.speed_mps).abs() > 0.5 * KNOT_MPS) {
            return Err(Error::Argument { argument: "transfer_functions", message: format!(
                "{} at {} kn, heading {}°: the transfer-function table {} has no speed within 0.5 kn of it (nearest: {}); tabulate this speed",
                c.regime.name(),
                crate::fmt::fmt_sig(c.speed_mps / KNOT_MPS),
                c.heading_deg,
                t.source,
                near.map_or("none".into(), |s| format!("{} kn", crate::fmt::fmt_sig(s / KNOT_MPS))),
            )});
        }
        Ok(table_moments(t, c, &p.cfg, &p.st, &p.comps, n_motions))
    }

    /// The condition's moments, refused if not finite.
    fn checked(&self, c: &Condition, moments: ConditionMoments) -> Result<ConditionResult> {
        // Capytaine records a failed frequency and goes on; a non-finite sum is no such
        // frequency but an input outside the model's range (a ridge spacing of 1e-300 ft, a
        // spectrum overflowing), and a NaN must not reach an envelope.
        let finite = |v: &[Moments]| v.iter().all(|m| m.m0.is_finite() && m.m2.is_finite());
        if !(finite(&moments.motions) && moments.loads.iter().all(|l| finite(l))) {
            let u = self.craft.units;
            return Err(Error::Condition {
                condition: format!(
                    "{} at {:.1} kn, Hs {} {}, heading {}°, weight `{}`",
                    c.regime.name(),
                    c.speed_mps / KNOT_MPS,
                    crate::fmt::fmt_sig(Dim::Length.from_si(c.hs_m, u)),
                    Dim::Length.label(u),
                    c.heading_deg,
                    self.craft.conditions[c.weight],
                ),
                source: Box::new(Error::NonFinite {
                    task: "seaway statistics",
                    quantity: "spectral sum of the responses",
                    at: At::Anywhere,
                    hint: "; check the surface inputs of this regime (spectrum, terrain heights and spacing) for values outside their physical range",
                }),
            });
        }
        Ok(ConditionResult {
            condition: c.clone(),
            moments,
        })
    }
}

/// A condition ready to run.
pub(crate) struct Prepared {
    pub(crate) cfg: Configuration,
    pub(crate) st: Stations,
    pub(crate) comps: Vec<crate::environment::Component>,
    /// The other ten Ochi–Hubble members' inputs, for a family bound (else empty).
    pub(crate) family: Vec<Vec<crate::environment::Component>>,
}

impl Prepared {
    /// The same condition on another input.
    fn with_comps(&self, comps: Vec<crate::environment::Component>) -> Prepared {
        Prepared {
            cfg: self.cfg.clone(),
            st: self.st.clone(),
            comps,
            family: Vec::new(),
        }
    }
}

/// The frequency grids of the sea states met so far: the conditions of one sea state (all
/// its speeds, headings and weights) discretise the same spectrum on the same grid, so it is
/// built once (`FrequencyGrid::new` had been a few per cent of the pass, once per
/// condition). The grid does not depend on which condition builds it first.
#[derive(Default)]
struct SeaGrids(std::sync::Mutex<Vec<std::sync::Arc<FrequencyGrid>>>);

impl SeaGrids {
    /// The grid of `spectrum` on `spec`.
    fn grid(
        &self,
        spectrum: &SeaSpectrum,
        spec: &GridSpec,
    ) -> std::result::Result<std::sync::Arc<FrequencyGrid>, SpectrumError> {
        // A panic elsewhere cannot leave the list half-written: a push is the only change.
        let mut grids = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(g) = grids
            .iter()
            .find(|g| g.spec() == spec && g.spectrum() == spectrum)
        {
            return Ok(g.clone());
        }
        let g = std::sync::Arc::new(FrequencyGrid::new(spectrum, spec)?);
        grids.push(g.clone());
        Ok(g)
    }
}

/// What one family member's conditions in a group share: the geometries (planform,
/// stations, channels) met so far and the station wave tables by the stations' edge
/// distances (one table for every weight and regime: the distances are in user axes).
#[derive(Default)]
struct MemberCache {
    geometries: Vec<Geometry>,
    waves: Vec<(EdgeBits, WaveTables)>,
}

/// What the conditions of one group and one geometry (planform in c.g. axes, surface depth,
/// stations, hard points) share.
struct Geometry {
    planform: crate::craft::Planform,
    surface_depth_m: f64,
    st: Stations,
    channels: Vec<MotionChannel>,
    tables: GeometryTables,
    integrator: Integrator,
}

/// The station wave tables met so far in a run, by their components' |k_x| and the
/// stations' distances from the aft edge, so that a group whose heading mirrors another's
/// (±β about the centreline: the same k_x; 0° and 180°: opposite ones) takes the other's
/// along-hull tables instead of computing them ([`WaveTables::with_mirror`]: the same bits).
/// Groups run in parallel; whichever computes a table first stores it, and the values do
/// not depend on which. Held up to [`MirrorTables::BUDGET_BYTES`], then cleared (a
/// short-crested input's tables are large): the cache saves work, never changes a result.
struct MirrorTables {
    held: std::sync::Mutex<(usize, MirrorMap)>,
    /// [`MirrorTables::BUDGET_BYTES`] but in tests.
    budget_bytes: usize,
}

impl Default for MirrorTables {
    fn default() -> Self {
        MirrorTables {
            held: Default::default(),
            budget_bytes: Self::BUDGET_BYTES,
        }
    }
}

type MirrorMap = std::collections::BTreeMap<Vec<u64>, std::sync::Arc<(Vec<f64>, WaveTables)>>;

impl MirrorTables {
    const BUDGET_BYTES: usize = 64 << 20;

    /// The station wave tables of `comps` at `integrator`'s stations.
    fn tables(
        &self,
        comps: &[crate::environment::Component],
        integrator: &Integrator,
    ) -> WaveTables {
        let (dx, _) = integrator.edge_distances();
        let key: Vec<u64> = comps
            .iter()
            .map(|c| c.kx_rad_per_m.abs().to_bits())
            .chain(dx.iter().map(|d| d.to_bits()))
            .collect();
        // A poisoned lock only means another group panicked; the map is still consistent.
        let lock = || self.held.lock().unwrap_or_else(|e| e.into_inner());
        let found = lock().1.get(&key).cloned();
        if let Some(m) = found {
            return WaveTables::with_mirror(comps, integrator, &m.0, &m.1);
        }
        let t = WaveTables::new(comps, integrator);
        let bytes = t.bytes();
        let kx = comps.iter().map(|c| c.kx_rad_per_m).collect();
        let mut held = lock();
        if held.0 + bytes > self.budget_bytes {
            *held = Default::default();
        }
        held.0 += bytes;
        held.1.insert(key, std::sync::Arc::new((kx, t.clone())));
        t
    }
}

/// The bits of an integrator's edge distances: the key of its station wave factors.
type EdgeBits = (Vec<u64>, Vec<u64>);

fn edge_bits(i: &Integrator) -> EdgeBits {
    let (dx, dy) = i.edge_distances();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect();
    (bits(dx), bits(dy))
}

impl Geometry {
    /// `distances`: the stations' distances from the aft and port edges (user axes), used
    /// when they match the condition's stations one to one.
    fn new(
        model: &Model,
        p: &Prepared,
        channels: Vec<MotionChannel>,
        distances: &(Vec<f64>, Vec<f64>),
    ) -> Self {
        let pf = p.cfg.planform;
        let (dx, dy) = distances;
        let integrator = if dx.len() == p.st.x_m.len() && dy.len() == p.st.y_m.len() {
            Integrator::with_edge_distances(&pf, &p.st, dx, dy)
        } else {
            Integrator::new(&pf, &p.st)
        };
        Geometry {
            planform: pf,
            surface_depth_m: p.cfg.surface_depth_m,
            st: p.st.clone(),
            tables: GeometryTables::new(model, &p.comps, &channels),
            channels,
            integrator,
        }
    }

    /// Whether a condition's geometry is this one, to the bit.
    fn fits(&self, p: &Prepared, channels: &[MotionChannel]) -> bool {
        self.surface_depth_m.to_bits() == p.cfg.surface_depth_m.to_bits()
            && self.fits_but_depth(p, channels)
    }

    /// Whether a condition's geometry is this one to the bit but for the surface depth.
    fn fits_but_depth(&self, p: &Prepared, channels: &[MotionChannel]) -> bool {
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        let pf = |q: &crate::craft::Planform| {
            [q.x_aft_m, q.x_fwd_m, q.y_port_m, q.y_stbd_m].map(f64::to_bits)
        };
        pf(&self.planform) == pf(&p.cfg.planform)
            && same(&self.st.x_m, &p.st.x_m)
            && same(&self.st.y_m, &p.st.y_m)
            && self.channels.len() == channels.len()
            && self
                .channels
                .iter()
                .zip(channels)
                .all(|(a, b)| a.bits() == b.bits())
    }

    /// This geometry at a condition's surface depth ([`GeometryTables::at_depth`]); the
    /// condition fits it but for the depth.
    fn at_depth(&self, model: &Model, p: &Prepared) -> Geometry {
        Geometry {
            planform: self.planform,
            surface_depth_m: p.cfg.surface_depth_m,
            st: self.st.clone(),
            channels: self.channels.clone(),
            tables: self.tables.at_depth(model, &p.comps),
            integrator: self.integrator.clone(),
        }
    }
}

/// For each hard-structure point and footprint scale: footprint-averaged relative
/// submergence and its velocity.
pub fn hard_point_channels(m: &Mission, cfg: &Configuration) -> Vec<MotionChannel> {
    let mut ch = Vec::new();
    for h in &m.craft.hard_points {
        let (x, y) = cfg.to_cg_axes(h.x_from_aft_m, h.y_m);
        for scale in FOOTPRINT_SCALES {
            let fp = (scale * h.footprint_length_m, scale * h.footprint_width_m);
            ch.push(MotionChannel::RelativeSubmergence {
                x_m: x,
                y_m: y,
                footprint_m: fp,
            });
            ch.push(MotionChannel::RelativeVelocity {
                x_m: x,
                y_m: y,
                footprint_m: fp,
            });
        }
    }
    ch
}

/// Footprint scales integrated for every hard point: the given footprint first, then half
/// and double it, so the sensitivity of the slam statistics to the footprint is reported.
pub const FOOTPRINT_SCALES: [f64; 3] = [1.0, 0.5, 2.0];

/// Index of (submergence, velocity) of hard point `point` at footprint scale index `scale`
/// in the motion channels of [`hard_point_channels`].
pub fn hard_point_channel_index(point: usize, scale: usize) -> (usize, usize) {
    let base = 2 * (FOOTPRINT_SCALES.len() * point + scale);
    (base, base + 1)
}

/// The same spectral integrator fed by a user transfer-function table (hull-borne regime):
/// |H| per load and station, no motion channels (they stay zero; hull-borne slamming is not
/// part of the slam statistics).
fn table_moments(
    t: &super::tftable::TransferTable,
    c: &Condition,
    cfg: &Configuration,
    st: &Stations,
    comps: &[crate::environment::Component],
    n_motions: usize,
) -> ConditionMoments {
    let xs: Vec<f64> = st.x_m.iter().map(|x| x + cfg.cg_from_aft_m).collect();
    let ys: Vec<f64> = st.y_m.iter().map(|y| y + cfg.cg_y_m).collect();
    let zeros = vec![num_complex::Complex64::new(0.0, 0.0); n_motions];
    let mut s = crate::loads::Sectional {
        shear_n: Vec::new(),
        bending_nm: Vec::new(),
        torsion_nm: Vec::new(),
        transverse_shear_n: Vec::new(),
        transverse_bending_nm: Vec::new(),
    };
    crate::stats::accumulate_moments(comps, n_motions, (xs.len(), ys.len()), |comp, sink| {
        let w = comp.abs_freq;
        let (h, u) = (c.heading_deg, c.speed_mps);
        t.amplitudes(LoadKind::Shear, h, u, w, &xs, &mut s.shear_n);
        t.amplitudes(LoadKind::Bending, h, u, w, &xs, &mut s.bending_nm);
        t.amplitudes(LoadKind::Torsion, h, u, w, &xs, &mut s.torsion_nm);
        t.amplitudes(
            LoadKind::TransverseShear,
            h,
            u,
            w,
            &ys,
            &mut s.transverse_shear_n,
        );
        t.amplitudes(
            LoadKind::TransverseBending,
            h,
            u,
            w,
            &ys,
            &mut s.transverse_bending_nm,
        );
        sink(crate::stats::Response {
            motions: &zeros,
            loads: Some(crate::stats::LoadValues::Complex(&s)),
        });
        true
    })
}

// The hull-borne regime run by strip theory (`hull_borne_model: strip_theory`, and
// `database:FILE` with the database's motions; docs/hull-borne.md): per condition one
// [`StripModel`] at the condition's speed and weight, its moments from
// `strip_theory::strip_moments` (the same spectral accumulator as every other condition).

fn model(m: &Mission, c: &Condition) -> Result<StripModel> {
    StripModel::new(&m.craft, c.weight, c.speed_mps, DEFAULT_STRIPS)
}

/// The section tables of every weight condition a strip-theory regime runs (None for the
/// others): solved once per mission, shared by all its conditions (they depend on the
/// weight's drafts only, not on speed, sea or heading).
pub(crate) fn section_tables(m: &Mission) -> Result<Vec<Option<HullSections>>> {
    let mut out: Vec<Option<HullSections>> = vec![None; m.craft.conditions.len()];
    for r in &m.regimes {
        if r.regime != super::Regime::OffCushionWater || !r.hull_borne.uses_strips() {
            continue;
        }
        for &(w, _) in &r.weights {
            if out[w].is_none() {
                let model = StripModel::new(&m.craft, w, 0.0, DEFAULT_STRIPS)?;
                out[w] = Some(HullSections::new(&model)?);
            }
        }
    }
    Ok(out)
}

/// The moments of one hull-borne condition by strip theory, on the section table of its
/// weight condition.
pub(crate) fn strip_condition(
    m: &Mission,
    c: &Condition,
    p: &Prepared,
    channels: &[MotionChannel],
    sections: &HullSections,
) -> Result<ConditionMoments> {
    let model = model(m, c)?;
    let mut integrator = Integrator::new(&p.cfg.planform, &p.st);
    let database = m
        .database(c)
        .map(|db| strip_theory::database::DatabaseMotions::new(db, &model.cfg));
    Ok(strip_theory::strip_moments(
        &model,
        sections,
        database.as_ref(),
        &p.comps,
        channels,
        Some(&mut integrator),
    ))
}

/// The frequency-grid check of a strip-theory condition (0.1 %), as
/// `stats::converged_condition_moments` does for the box and cushion models.
pub(crate) fn strip_grid_check(
    m: &Mission,
    c: &Condition,
    p: &Prepared,
    env: &Environment,
    grid: &GridSpec,
) -> Result<f64> {
    let model = model(m, c)?;
    let hydro = strip_theory::hull_sections(&model)?;
    let database = m
        .database(c)
        .map(|db| strip_theory::database::DatabaseMotions::new(db, &model.cfg));
    let (_, change) = strip_theory::converged_strip_moments(
        &model,
        hydro.as_ref(),
        database.as_ref(),
        &m.seaway(c, env),
        c.heading_deg.to_radians(),
        grid,
        &[],
        Some(&p.st),
        1e-3,
    )?;
    Ok(change)
}

/// Strip theory assumes the encounter frequency high against the time the hull takes to pass
/// its own length, ω_e ≫ U/L (Salvesen, Tuck & Faltinsen 1970 §2); below ω_e L/U = 4 its
/// forward-speed terms are not to be trusted (following seas, where ω_e passes through 0).
pub const STRIP_THEORY_MIN_FREQUENCY_PARAMETER: f64 = 4.0;

/// Warnings for the longitudinal mid-section seaway levels governed by a strip-theory
/// condition at speed whose response's mean encounter frequency gives ω_e L/U below
/// [`STRIP_THEORY_MIN_FREQUENCY_PARAMETER`].
pub fn strip_theory_validity_warnings(m: &Mission, r: &MissionResult) -> Vec<String> {
    let mut out = Vec::new();
    for kind in [
        crate::loads::LoadKind::Shear,
        crate::loads::LoadKind::Bending,
        crate::loads::LoadKind::Torsion,
    ] {
        let Some(d) = r.dominant_condition[kind] else {
            continue;
        };
        let c = &r.conditions[d].condition;
        if !m.is_strip_theory(c) || c.speed_mps <= 0.0 {
            continue;
        }
        let at = r.reference_index(kind);
        let Some(mo) = r.conditions[d].moments.load(kind).get(at) else {
            continue;
        };
        let omega_e = 2.0 * std::f64::consts::PI * mo.mean_frequency_hz();
        let p = omega_e * m.craft.length_m / c.speed_mps;
        if p < STRIP_THEORY_MIN_FREQUENCY_PARAMETER {
            out.push(format!(
                "the mid-section seaway {} is governed by condition {d} (hull-borne, {:.1} kn, heading {}°), whose mean encounter frequency gives ω_e L/U = {p:.2} < {STRIP_THEORY_MIN_FREQUENCY_PARAMETER}: strip theory's forward-speed terms are not valid there (docs/hull-borne.md)",
                kind.name(),
                c.speed_mps / crate::units::KNOT_MPS,
                c.heading_deg
            ));
        }
    }
    out
}

/// A share of the wave variance outside a database's frequencies above which the mission
/// warns (there the motions are strip theory's).
pub const DATABASE_OUTSIDE_SHARE_WARNED: f64 = 0.01;

/// Warnings for the database route (`hull_borne_model: database:FILE`): one for a database
/// used at forward speed (the encounter-frequency shift only, `strip_theory::database`), one
/// per regime whose database serves more than one weight condition, and
/// one per longitudinal mid-section seaway level governed by a database condition whose
/// wave variance lies more than [`DATABASE_OUTSIDE_SHARE_WARNED`] outside the database's
/// frequencies (|ω_e| or ω₀), where strip theory's motions stand in.
pub fn database_warnings(m: &Mission, r: &MissionResult) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(c) = r
        .conditions
        .iter()
        .map(|c| &c.condition)
        .find(|c| m.database(c).is_some() && c.speed_mps > 0.0)
    {
        out.push(format!(
            "{}: the panel-code database is zero-speed; at {:.1} kn (and every other speed > 0) it is used with the encounter-frequency shift only, without the forward-speed terms (docs/hull-borne.md)",
            c.regime.name(),
            c.speed_mps / crate::units::KNOT_MPS
        ));
    }
    for g in &m.regimes {
        if matches!(g.hull_borne, super::HullBorneModel::Database { .. }) && g.weights.len() > 1 {
            out.push(format!(
                "{}: one panel-code database serves {} weight conditions; a database belongs to the draft and mass it was computed for, so the others' motions carry that mismatch (docs/hull-borne.md)",
                g.regime.name(),
                g.weights.len()
            ));
        }
    }
    for kind in [
        crate::loads::LoadKind::Shear,
        crate::loads::LoadKind::Bending,
        crate::loads::LoadKind::Torsion,
    ] {
        let Some(d) = r.dominant_condition[kind] else {
            continue;
        };
        let c = &r.conditions[d].condition;
        let Some(db) = m.database(c) else {
            continue;
        };
        let Ok((env, grid)) = m.environment(c) else {
            continue;
        };
        let Ok(comps) = env.components(c.speed_mps, c.heading_deg.to_radians(), &grid) else {
            continue;
        };
        let (lo, hi) = (db.omegas_rps[0], db.omegas_rps[db.omegas_rps.len() - 1]);
        let inside = |w: f64| w >= lo && w <= hi;
        let total: f64 = comps.iter().map(|q| q.weight_m2).sum();
        let outside: f64 = comps
            .iter()
            .filter(|q| !(inside(q.abs_freq) && inside(q.omega_e_rad_s.abs())))
            .map(|q| q.weight_m2)
            .sum();
        let share = if total > 0.0 { outside / total } else { 0.0 };
        if share > DATABASE_OUTSIDE_SHARE_WARNED {
            out.push(format!(
                "the mid-section seaway {} is governed by condition {d} (hull-borne, {:.1} kn, heading {}°), {:.1} % of whose wave variance lies outside the database's {} to {} rad/s: strip theory's motions stand in there (docs/hull-borne.md)",
                kind.name(),
                c.speed_mps / crate::units::KNOT_MPS,
                c.heading_deg,
                100.0 * share,
                crate::fmt::fmt_sig(lo),
                crate::fmt::fmt_sig(hi),
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sea states asked for in any order get each its own grid, the grid built for them
    /// alone, and a sea state asked for again gets the grid already built.
    #[test]
    fn each_sea_state_gets_its_own_grid_once() {
        let grids = SeaGrids::default();
        let coarse = GridSpec::default();
        let fine = coarse.refined();
        let seas = [
            SeaSpectrum::pierson_moskowitz(1.0).unwrap(),
            SeaSpectrum::pierson_moskowitz(2.5).unwrap(),
            SeaSpectrum::jonswap(2.5, 8.0, 3.3).unwrap(),
        ];
        let mut first = Vec::new();
        for round in 0..2 {
            for spec in [coarse, fine] {
                for sea in &seas {
                    let g = grids.grid(sea, &spec).unwrap();
                    assert_eq!(*g, FrequencyGrid::new(sea, &spec).unwrap());
                    if round == 0 {
                        first.push(g);
                    } else {
                        assert!(first.iter().any(|f| std::sync::Arc::ptr_eq(f, &g)));
                    }
                }
            }
        }
        assert_eq!(grids.0.lock().unwrap().len(), 6);
    }

    /// The mirror cache over its budget is cleared and filled again, and whether a table is
    /// found, mirrored or recomputed, it is the table computed for its own components.
    #[test]
    fn mirror_tables_over_their_budget_start_again_and_change_no_table() {
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        let cfg = craft.configuration(0);
        let spec = StationSpec::Count {
            along: 23,
            across: 3,
        };
        let integrator = Integrator::new(&cfg.planform, &Stations::new(&cfg, &spec).unwrap());
        let sea = SeaSpectrum::pierson_moskowitz(2.0).unwrap();
        let grid = FrequencyGrid::new(&sea, &GridSpec::default()).unwrap();
        let comps =
            |heading_deg: f64| sea_components(&grid, 10.0, heading_deg.to_radians()).unwrap();
        // What the cache counts is what a table holds: four runs of f64 per component,
        // along and across, each padded to whole blocks of stations.
        let table_bytes = WaveTables::new(&comps(0.0), &integrator).bytes();
        let (nx, ny) = integrator.len();
        let padded = crate::loads::padded_len;
        assert_eq!(
            table_bytes,
            8 * 4 * (padded(nx) + padded(ny)) * comps(0.0).len()
        );
        // Room for two tables. −135° and 180° find the tables of 135° (copied) and of 0°
        // (conjugated); 90° is the third, and clears the cache; 135° finds −135°'s.
        let mirrors = MirrorTables {
            budget_bytes: 2 * table_bytes,
            ..Default::default()
        };
        let held = || mirrors.held.lock().unwrap().1.len();
        let steps = [
            (135.0, 1),
            (-135.0, 1),
            (0.0, 2),
            (180.0, 2),
            (90.0, 1),
            (-135.0, 2),
            (135.0, 2),
        ];
        for (heading_deg, after) in steps {
            let c = comps(heading_deg);
            assert_eq!(
                mirrors.tables(&c, &integrator),
                WaveTables::new(&c, &integrator),
                "{heading_deg}°"
            );
            assert_eq!(held(), after, "after {heading_deg}°");
        }
        assert_eq!(mirrors.held.lock().unwrap().0, 2 * table_bytes);
    }
}
