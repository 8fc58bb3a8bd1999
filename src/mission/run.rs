//! The mission run: one condition loop for every long-term quantity.
//!
//! Every condition (regime × cell × heading × weight) is solved once by
//! `stats::condition_moments`, which yields the rms and mean frequency of every sectional load
//! at every station and of the relative motion at every hard-structure point. The long-term
//! rate (seed 003 Eq. 16) and the 1/50-hr level then come from those moments alone.
//! Conditions run in parallel (rayon) and are collected in enumeration order, so the result
//! does not depend on the thread count.

use super::{Mission, Regime, Surface};
use crate::craft::Configuration;
use crate::dynamics::Model;
use crate::environment::{Environment, GridSpec};
use crate::error::{Error, Result};
use crate::loads::{LoadKind, StationSpec, Stations};
use crate::stats::longterm::{dominant_term, exceedance_rate_per_hour, level_at_rate, RateTerm};
use crate::stats::{condition_moments, ConditionMoments, Moments, MotionChannel};
use crate::units::{Dim, KNOT_MPS};
use rayon::prelude::*;

/// One operating condition of the mission.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Condition {
    pub regime: Regime,
    pub regime_index: usize,
    /// Envelope cell (None for terrain).
    pub cell: Option<usize>,
    pub speed_mps: f64,
    /// Significant wave height (sea) or the terrain's rms height × 4 (terrain), m.
    pub hs_m: f64,
    pub heading_deg: f64,
    pub weight: usize,
    pub probability: f64,
    /// The cell's corner speed exceeded the craft's speed-in-waves limit; evaluated at the limit.
    pub speed_limited: bool,
}

/// Per-condition statistics kept for the long-term sums.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionResult {
    pub condition: Condition,
    pub moments: ConditionMoments,
}

/// Everything the mission yields before slam and combination.
#[derive(Debug, Clone)]
pub struct MissionResult {
    pub conditions: Vec<ConditionResult>,
    /// Longitudinal stations, x from the aft edge (user axes), m.
    pub stations_x_m: Vec<f64>,
    /// Transverse stations, y from the centreline, m.
    pub stations_y_m: Vec<f64>,
    pub mid_index: usize,
    pub centreline_index: usize,
    /// The 1/return-period seaway level per load kind (index as LoadKind::ALL) per station.
    pub limit_levels: [Vec<f64>; 5],
    /// Which condition dominates the exceedance at the design level, per kind, at mid-section.
    pub dominant_condition: [Option<usize>; 5],
    /// Target rate, exceedances per hour.
    pub target_rate_per_h: f64,
    /// Hard-structure point names, in motion-channel order (submergence, velocity pairs).
    pub hard_points: Vec<String>,
    /// Frequency-grid check on the condition dominating mid-section bending: the largest
    /// relative rms change when the step is halved (Err: it did not converge, and why).
    pub grid_check: Option<(usize, std::result::Result<f64, String>)>,
}

impl MissionResult {
    pub fn level(&self, kind: LoadKind) -> &[f64] {
        &self.limit_levels[kind_index(kind)]
    }

    /// Long-term rate terms of one load at one station.
    pub fn terms(&self, kind: LoadKind, station: usize) -> Vec<RateTerm> {
        self.conditions
            .iter()
            .map(|c| {
                let m = c.moments.load(kind)[station];
                RateTerm {
                    probability: c.condition.probability,
                    mean_frequency_hz: m.mean_frequency_hz(),
                    sigma: m.rms(),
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

    /// Kσ = L_1/50 / σ at mid-section for the most frequent and the most severe condition.
    pub fn k_sigma(&self, kind: LoadKind) -> (f64, f64) {
        let i = if kind.is_transverse() {
            self.centreline_index
        } else {
            self.mid_index
        };
        let level = self.level(kind)[i];
        let sig = |c: &ConditionResult| c.moments.load(kind)[i].rms();
        let frequent = self
            .conditions
            .iter()
            .max_by(|a, b| a.condition.probability.total_cmp(&b.condition.probability))
            .map(sig)
            .unwrap_or(0.0);
        let severe = self.conditions.iter().map(sig).fold(0.0, f64::max);
        let k = |s: f64| if s > 0.0 { level / s } else { 0.0 };
        (k(frequent), k(severe))
    }
}

pub(crate) fn kind_index(kind: LoadKind) -> usize {
    LoadKind::ALL
        .iter()
        .position(|k| *k == kind)
        .expect("kind in ALL")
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
                .headings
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

    /// The stations every condition shares (user axes): evenly spaced, plus the mid-section
    /// and the c.g. of every weight condition.
    pub fn station_lists(&self) -> (Vec<f64>, Vec<f64>) {
        let l = self.craft.length_m;
        let b = self.craft.beam_m;
        let n = self.stations_along.max(2);
        let mut xs: Vec<f64> = (0..n).map(|i| l * i as f64 / (n - 1) as f64).collect();
        xs.push(l / 2.0);
        let m = self.stations_across.max(2);
        let mut ys: Vec<f64> = (0..m)
            .map(|i| -b / 2.0 + b * i as f64 / (m - 1) as f64)
            .collect();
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

    /// Runs every condition. `progress(done, total)` is called as conditions finish (from
    /// worker threads); the library itself never prints.
    pub fn run(&self, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<MissionResult> {
        let conditions = self.conditions();
        let (xs, ys) = self.station_lists();
        let spec = StationSpec::List {
            x_from_aft_m: xs.clone(),
            y_m: ys.clone(),
        };
        let total = conditions.len();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let results: Vec<Result<ConditionResult>> = conditions
            .par_iter()
            .map(|c| {
                let r = self.run_condition(c, &spec);
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(n, total);
                r
            })
            .collect();
        let conditions: Vec<ConditionResult> = results.into_iter().collect::<Result<_>>()?;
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
            dominant_condition: [None; 5],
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
            let n = if kind.is_transverse() {
                result.stations_y_m.len()
            } else {
                result.stations_x_m.len()
            };
            let levels: Vec<f64> = (0..n)
                .map(|i| level_at_rate(&result.terms(kind, i), target))
                .collect();
            let at = if kind.is_transverse() {
                centreline_index
            } else {
                mid_index
            };
            result.dominant_condition[kind_index(kind)] =
                dominant_term(&result.terms(kind, at), levels[at]);
            result.limit_levels[kind_index(kind)] = levels;
        }
        if let Some(d) = result.dominant_condition[kind_index(LoadKind::Bending)] {
            let c = &result.conditions[d].condition;
            let check = self.grid_check(c, &spec).map_err(|e| e.to_string());
            result.grid_check = Some((d, check));
        }
        Ok(result)
    }

    /// The environment of a condition and the grid the mission integrates it on.
    fn environment(&self, c: &Condition) -> Result<(Environment, GridSpec)> {
        Ok(match &self.regimes[c.regime_index].surface {
            Surface::Sea { rule, .. } => (
                Environment::Sea(rule.spectrum(c.hs_m)?),
                GridSpec::default(),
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
        let cfg = self.configuration(c);
        let model = Model::new(&cfg);
        let st = Stations::new(&cfg, spec)?;
        let (env, grid) = self.environment(c)?;
        let channels = hard_point_channels(self, &cfg);
        crate::stats::converged_condition_moments(
            &model,
            &env,
            c.speed_mps,
            c.heading_deg.to_radians(),
            &grid,
            &channels,
            Some(&st),
            1e-3,
        )
        .map(|(_, conv)| conv.relative_change)
    }

    fn run_condition(&self, c: &Condition, spec: &StationSpec) -> Result<ConditionResult> {
        let cfg = self.configuration(c);
        let model = Model::new(&cfg);
        let st = Stations::new(&cfg, spec)?;
        let (env, grid) = self.environment(c)?;
        let comps = env
            .components(c.speed_mps, c.heading_deg.to_radians(), &grid)
            .map_err(|e| Error::Request(format!("condition {c:?}: {e}")))?;
        let channels = hard_point_channels(self, &cfg);
        let moments = match &self.regimes[c.regime_index].table {
            None => condition_moments(&model, &comps, &channels, Some(&st)),
            Some(t) => table_moments(t, c, &cfg, &st, &comps, channels.len()),
        };
        // Capytaine records a failed frequency and goes on; a non-finite sum is no such
        // frequency but an input outside the model's range (a ridge spacing of 1e-300 ft, a
        // spectrum overflowing), and a NaN must not reach an envelope.
        let finite = |v: &[Moments]| v.iter().all(|m| m.m0.is_finite() && m.m2.is_finite());
        if !(finite(&moments.motions) && moments.loads.iter().all(|l| finite(l))) {
            let u = self.craft.units;
            return Err(Error::Model(format!(
                "{} at {:.1} kn, Hs {} {}, heading {}°, weight `{}`: the responses are not finite; check the surface inputs of this regime (spectrum, terrain heights and spacing) for values outside their physical range",
                c.regime.name(),
                c.speed_mps / KNOT_MPS,
                crate::report::tables::fmt_sig(Dim::Length.from_si(c.hs_m, u)),
                Dim::Length.label(u),
                c.heading_deg,
                self.craft.conditions[c.weight],
            )));
        }
        Ok(ConditionResult {
            condition: c.clone(),
            moments,
        })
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
            loads: Some(&s),
        });
        true
    })
}
