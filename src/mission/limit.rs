//! Limit loads of a mission: slam statistics, static, quasi-static slam, structural-dynamic
//! slam and seaway combined into upper/lower envelopes (seed 003 §§E–F, DESIGN §§6–7), with
//! the deterministic landing cases beside them.
//!
//! Choices (stated in the outputs): the slam statistics use the on-cushion conditions only
//! (hull-borne slamming is outside the cushion model); the clearance of a hard point is its
//! height above the skirt hem minus the cushion depression p̄_B/ρ_w g minus the static
//! trim/heel displacement there; the quasi-static, structural-dynamic and landing cases use
//! the first (design) weight condition; the static load enters each envelope side with the
//! weight condition that is worst for that side.
//!
//! Off-centre slams (seed 003 §E.2: "for asymmetric slamming the long term induced roll
//! acceleration was also computed … and weighted for mission profile, heading angle, and craft
//! weight in the same way"; DESIGN §6): every point's 1/50-hr roll acceleration and torsional
//! moment are long-term levels of their own, r = s_c·F with a per-condition factor s_c, solved
//! from 3600 Σ_c P_c ν_c(v(r/s_c)) = 1/return period ([`response_at_rate`]), so each weight
//! condition enters with its own c.g. and inertia. Torsion: s_c = |y − y_cg,c| (the slam's
//! moment about the c.g.'s longitudinal axis). Roll: s_c = |α_φ| per unit upward force at the
//! point, the roll component of the rigid-body acceleration M_c⁻¹Q ([`rigid_acceleration`],
//! the inertia balance of the quasi-static slam), which is |y − y_cg,c|/I_φ,c when the
//! condition's product of inertia I_xy vanishes (every shipped craft).

use super::run::{hard_point_channel_index, MissionResult};
use super::{Mission, Regime};
use crate::combine::{combine, Envelope, Parts};
use crate::dynamics::Model;
use crate::error::{Error, Result};
use crate::loads::PointForce;
use crate::loads::{integrate, static_loads, LoadKind, StationSpec, Stations};
use crate::slam::cases::{
    generalized_force, landing, quasi_static_slam, rigid_acceleration, structural_dynamic_slam,
    Contact, SdPulse, SdResult,
};
use crate::slam::rate::{force_at_rate, response_at_rate, slam_rate_per_hour, SlamTerm};
use num_complex::Complex64;

/// Long-term slam statistics of one hard-structure point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSlam {
    pub name: String,
    pub x_from_aft_m: f64,
    pub y_m: f64,
    pub terms: Vec<SlamTerm>,
    /// Slam force exceeded once per return period (0: not reached).
    pub design_force_n: f64,
    /// Design force with the footprint halved and doubled (sensitivity; DESIGN §6).
    pub design_force_half_footprint_n: f64,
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
}

impl PointSlam {
    /// (force, occurrences per hour) for a long-term slam force curve.
    pub fn curve(&self, m: &Mission, points: usize) -> Vec<(f64, f64)> {
        let Some(spec) = &m.craft.slam else {
            return Vec::new();
        };
        let top =
            (2.0 * self.design_force_n).max(spec.law.force_n(1.0, m.craft.water_density_kg_m3));
        (1..=points)
            .map(|i| {
                let f = top * i as f64 / points as f64;
                (
                    f,
                    slam_rate_per_hour(&self.terms, &spec.law, m.craft.water_density_kg_m3, f),
                )
            })
            .collect()
    }
}

/// Whether the structural-dynamic slam was computed, and if not why ([`LimitLoads::sd`] is
/// `Some` exactly for [`SdStatus::Computed`]; otherwise the dynamic parts are zero).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SdStatus {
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

/// The five component distributions and the envelopes.
#[derive(Debug, Clone)]
pub struct LimitLoads {
    pub points: Vec<PointSlam>,
    /// Index of the point whose force drives the bending slam (the largest 1/50-hr force on
    /// or nearest the centreline), and of the off-centre point driving torsion.
    pub bending_point: Option<usize>,
    pub torsion_point: Option<usize>,
    /// Per kind (LoadKind::ALL order): static upper/lower side, QS, dynamic (rule's), seaway.
    pub static_upper: [Vec<f64>; 5],
    pub static_lower: [Vec<f64>; 5],
    pub quasi_static: [Vec<f64>; 5],
    pub dynamic: [Vec<f64>; 5],
    pub sd: Option<SdResult>,
    /// Why `sd` is `None` (notably [`SdStatus::NoHullBeam`]: slam law without `hull_beam`).
    pub sd_status: SdStatus,
    pub envelopes: Vec<Envelope>,
    /// Landing cases: (contact, loads per kind).
    pub landing: Vec<(Contact, [Vec<f64>; 5])>,
    /// Per kind: the envelope to size to, seaway-and-slam envelope and landing together.
    pub design: Vec<DesignEnvelope>,
}

/// What governs one side of the design envelope at a station.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DesignCase {
    /// The seaway-and-slam envelope of the combination rule.
    SeawayAndSlam,
    Landing(Contact),
}

impl DesignCase {
    pub fn name(self) -> String {
        match self {
            DesignCase::SeawayAndSlam => "seaway_and_slam".into(),
            DesignCase::Landing(c) => format!("landing_{}", c.name()),
        }
    }
}

/// The limit-load envelope of one load kind: at every station the larger of the
/// seaway-and-slam envelope and each deterministic landing case, on each side (landing is
/// a separate load case, not combined with the seaway: seed 003 Figs. 13–14).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignEnvelope {
    pub upper: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper_case: Vec<DesignCase>,
    pub lower_case: Vec<DesignCase>,
}

impl DesignEnvelope {
    fn new(e: &Envelope, landing: &[(Contact, [Vec<f64>; 5])], k: usize) -> DesignEnvelope {
        let n = e.upper.len();
        let mut d = DesignEnvelope {
            upper: e.upper.clone(),
            lower: e.lower.clone(),
            upper_case: vec![DesignCase::SeawayAndSlam; n],
            lower_case: vec![DesignCase::SeawayAndSlam; n],
        };
        for (contact, loads) in landing {
            for (i, &v) in loads[k].iter().enumerate().take(n) {
                if v > d.upper[i] {
                    d.upper[i] = v;
                    d.upper_case[i] = DesignCase::Landing(*contact);
                }
                if v < d.lower[i] {
                    d.lower[i] = v;
                    d.lower_case[i] = DesignCase::Landing(*contact);
                }
            }
        }
        d
    }
}

fn kind_values(s: &crate::loads::Sectional) -> [Vec<f64>; 5] {
    LoadKind::ALL.map(|k| s.get(k).iter().map(|c| c.re).collect())
}

impl LimitLoads {
    pub fn compute(m: &Mission, r: &MissionResult) -> Result<LimitLoads> {
        let craft = &m.craft;
        let target = r.target_rate_per_h;
        let spec = StationSpec::List {
            x_from_aft_m: r.stations_x_m.clone(),
            y_m: r.stations_y_m.clone(),
        };
        // Slam statistics per hard point over on-cushion conditions.
        let mut points = Vec::new();
        // Clearance of each point per condition (independent of the footprint).
        let mut clearances = vec![Vec::new(); craft.hard_points.len()];
        // Per point and condition: lever arm |y − y_cg| (m) and roll acceleration per newton
        // of upward slam force there (rad/s² per N), for the off-centre levels.
        let mut arms_m = vec![Vec::new(); craft.hard_points.len()];
        let mut roll_per_n = vec![Vec::new(); craft.hard_points.len()];
        // Per condition: the depth of the surface under the hull (the floating box's mean
        // draft W/(ρ_w g A) hull-borne), for the hull-borne validity warning.
        let mut surface_depth_m = Vec::with_capacity(r.conditions.len());
        for c in &r.conditions {
            let cfg = m.configuration(&c.condition);
            surface_depth_m.push(cfg.surface_depth_m);
            let st = Model::new(&cfg).static_state()?;
            for (hi, h) in craft.hard_points.iter().enumerate() {
                let (x, y) = cfg.to_cg_axes(h.x_from_aft_m, h.y_m);
                let trim_down = -x * st[1] + y * st[2];
                clearances[hi].push(h.height_m - cfg.cushion_depression_m() - trim_down);
                arms_m[hi].push(y.abs());
                let unit_up = PointForce {
                    force_n: Complex64::from(-1.0),
                    x_m: x,
                    y_m: y,
                };
                let a = rigid_acceleration(&cfg, generalized_force(&[unit_up]))?;
                roll_per_n[hi].push(a[2].abs());
            }
        }
        let on_cushion =
            |c: &super::run::ConditionResult| c.condition.regime != Regime::OffCushionWater;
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
                        clearance_m: clearances[hi][ci].max(0.0),
                    }
                })
                .collect()
        };
        let force = |terms: &[SlamTerm]| match &craft.slam {
            Some(s) => force_at_rate(terms, &s.law, craft.water_density_kg_m3, target),
            None => 0.0,
        };
        // The level of a response s_c·F, s_c per condition (the terms' order).
        let response = |terms: &[SlamTerm], per_condition: &[f64]| -> Result<f64> {
            match &craft.slam {
                Some(s) => {
                    let scaled: Vec<(SlamTerm, f64)> = terms
                        .iter()
                        .zip(&slam_conditions)
                        .map(|(t, &ci)| (*t, per_condition[ci]))
                        .collect();
                    response_at_rate(&scaled, &s.law, craft.water_density_kg_m3, target)
                }
                None => Ok(0.0),
            }
        };
        for (hi, h) in craft.hard_points.iter().enumerate() {
            let terms = terms_for(hi, 0);
            let (is, _) = hard_point_channel_index(hi, 0);
            let doubtful = r
                .conditions
                .iter()
                .enumerate()
                .filter(|(_, c)| on_cushion(c) && c.condition.probability > 0.0)
                .filter(|(_, c)| 4.0 * c.moments.motions[is].rms() > craft.skirt_depth_m)
                .map(|(ci, _)| ci)
                .collect();
            let hull_borne_doubtful = r
                .conditions
                .iter()
                .enumerate()
                .filter(|(_, c)| !on_cushion(c) && c.condition.probability > 0.0)
                .filter(|(ci, c)| 4.0 * c.moments.motions[is].rms() > surface_depth_m[*ci])
                .map(|(ci, _)| ci)
                .collect();
            points.push(PointSlam {
                name: h.name.clone(),
                hull_borne_doubtful_conditions: hull_borne_doubtful,
                x_from_aft_m: h.x_from_aft_m,
                y_m: h.y_m,
                design_force_n: force(&terms),
                design_force_half_footprint_n: force(&terms_for(hi, 1)),
                design_force_double_footprint_n: force(&terms_for(hi, 2)),
                design_roll_acceleration_rad_s2: response(&terms, &roll_per_n[hi])?,
                design_torsion_nm: response(&terms, &arms_m[hi])?,
                terms,
                doubtful_conditions: doubtful,
            });
        }
        let pick = |centre: bool| {
            points
                .iter()
                .enumerate()
                .filter(|(_, p)| (p.y_m.abs() < 1e-9) == centre)
                .max_by(|a, b| a.1.design_force_n.total_cmp(&b.1.design_force_n))
                .map(|(i, _)| i)
        };
        let bending_point = pick(true);
        let torsion_point = pick(false);

        // Static: each side takes the weight condition worst for it.
        let mut static_upper: [Vec<f64>; 5] = Default::default();
        let mut static_lower: [Vec<f64>; 5] = Default::default();
        for (i, cfg) in craft.configurations().iter().enumerate() {
            let model = Model::new(cfg);
            let st = Stations::new(cfg, &spec)?;
            let v = kind_values(&static_loads(&model, &st)?);
            for k in 0..5 {
                if i == 0 {
                    static_upper[k] = v[k].clone();
                    static_lower[k] = v[k].clone();
                } else {
                    for (j, x) in v[k].iter().enumerate() {
                        static_upper[k][j] = static_upper[k][j].max(*x);
                        static_lower[k][j] = static_lower[k][j].min(*x);
                    }
                }
            }
        }

        let design = craft.configuration(0);
        let st = Stations::new(&design, &spec)?;
        let zeros = |k: usize| vec![0.0; static_upper[k].len()];
        let mut quasi_static: [Vec<f64>; 5] = std::array::from_fn(zeros);
        let mut dynamic: [Vec<f64>; 5] = std::array::from_fn(zeros);
        let mut sd = None;
        let mut sd_status = SdStatus::NoSlamLaw;
        if let Some(spec_slam) = &craft.slam {
            let bend = bending_point
                .map(|i| &points[i])
                .filter(|p| p.design_force_n > 0.0);
            let tors = torsion_point
                .map(|i| &points[i])
                .filter(|p| p.design_force_n > 0.0);
            if let Some(p) = bend {
                let (x, y) = design.to_cg_axes(p.x_from_aft_m, p.y_m);
                let v = kind_values(&integrate(
                    &quasi_static_slam(&design, p.design_force_n, x, y)?,
                    &design.planform,
                    &st,
                ));
                quasi_static[0] = v[0].clone();
                quasi_static[1] = v[1].clone();
            }
            if let Some(p) = tors {
                let (x, y) = design.to_cg_axes(p.x_from_aft_m, p.y_m);
                let v = kind_values(&integrate(
                    &quasi_static_slam(&design, p.design_force_n, x, y)?,
                    &design.planform,
                    &st,
                ));
                quasi_static[2] = v[2].clone();
            }
            sd_status = if craft.hull_beam.is_none() {
                SdStatus::NoHullBeam
            } else if bend.is_none() && tors.is_none() {
                SdStatus::NotReached
            } else {
                SdStatus::Computed
            };
            if sd_status == SdStatus::Computed {
                let (f, xf) = bend
                    .map(|p| (p.design_force_n, p.x_from_aft_m))
                    .unwrap_or((0.0, craft.length_m));
                // The torque acts at the off-centre point's own station (regression: it was
                // applied at the bending point's x).
                let (torque, xt) = tors
                    .map(|p| (-p.design_force_n * (p.y_m - design.cg_y_m), p.x_from_aft_m))
                    .unwrap_or((0.0, craft.length_m));
                let xs_user: Vec<f64> = st.x_m.iter().map(|x| x + design.cg_from_aft_m).collect();
                let pulse = SdPulse {
                    force_n: f,
                    force_x_from_aft_m: xf,
                    torque_nm: torque,
                    torque_x_from_aft_m: xt,
                    duration_s: spec_slam.pulse_duration_s,
                    modal_damping_ratio: spec_slam.modal_damping_ratio,
                };
                let res =
                    structural_dynamic_slam(craft, &design, &pulse, &xs_user, m.modal_combination)?;
                dynamic[0] = m.combination.dynamic_part(&res.shear_n).to_vec();
                dynamic[1] = m.combination.dynamic_part(&res.bending_nm).to_vec();
                dynamic[2] = m.combination.dynamic_part(&res.torsion_nm).to_vec();
                sd = Some(res);
            }
        }

        let mut envelopes = Vec::new();
        for (k, kind) in LoadKind::ALL.iter().enumerate() {
            let w = r.level(*kind);
            let up = combine(
                m.combination,
                *kind,
                &Parts {
                    static_load: &static_upper[k],
                    quasi_static: &quasi_static[k],
                    dynamic: &dynamic[k],
                    seaway: w,
                },
            )?;
            let lo = combine(
                m.combination,
                *kind,
                &Parts {
                    static_load: &static_lower[k],
                    quasi_static: &quasi_static[k],
                    dynamic: &dynamic[k],
                    seaway: w,
                },
            )?;
            envelopes.push(Envelope {
                upper: up.upper,
                lower: lo.lower,
                governing: up.governing,
                ..lo
            });
        }

        let mut landing_cases = Vec::new();
        for contact in Contact::ALL {
            let f = landing(&design, m.landing_deceleration_mps2, contact)?;
            landing_cases.push((contact, kind_values(&integrate(&f, &design.planform, &st))));
        }
        if envelopes.len() != 5 {
            return Err(Error::Model("envelope count".into()));
        }
        let design = envelopes
            .iter()
            .enumerate()
            .map(|(k, e)| DesignEnvelope::new(e, &landing_cases, k))
            .collect();
        Ok(LimitLoads {
            points,
            bending_point,
            torsion_point,
            static_upper,
            static_lower,
            quasi_static,
            dynamic,
            sd,
            sd_status,
            envelopes,
            landing: landing_cases,
            design,
        })
    }
}
