//! Mission outputs: every file of the output directory as (name, bytes).

use super::{col, num, out, sign_convention_lines, transverse_sign_convention_lines, Csv};
use crate::craft::SlamLaw;
use crate::loads::LoadKind;
use crate::mission::run::{kind_index, MissionResult};
use crate::mission::Mission;
use crate::units::{Dim, UnitSystem};
use serde_json::json;

/// A file of the output directory.
pub type OutFile = (String, Vec<u8>);

fn header(m: &Mission, c: &mut Csv) {
    c.comment(format!(
        "acv-loads {}: mission `{}`, craft `{}` ({})",
        env!("CARGO_PKG_VERSION"),
        m.name,
        m.craft.name,
        m.craft_file
    ));
    c.comment(format!(
        "design level: exceeded once per {} operating hours (seed 003 Eq. 16); seaway levels: {}",
        num(m.return_period_h),
        match m.seaway_levels {
            crate::mission::run::SeawayLevels::Full => "full long-term sum at every station".to_string(),
            other => format!("{} (the paper's shortcut: K sigma at mid-section times one condition's sigma along the hull)", other.name()),
        }
    ));
}

/// The long-term seaway files (the mission issue's outputs).
pub fn seaway_files(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<OutFile> {
    let mut files = Vec::new();
    // Exceedance curves at mid-section (longitudinal) and centreline (transverse): one
    // level column (with its unit) and one rate column per load, 61 rows.
    const LEVELS: usize = 61;
    let mut head = Vec::new();
    for kind in LoadKind::ALL {
        head.push(col(&format!("{}_level", kind.column_name()), kind.dim(), u));
        head.push(format!("{}_occurrences_per_hour", kind.column_name()));
    }
    let mut ex = Csv::new(head);
    header(m, &mut ex);
    ex.comment("long-term exceedance: rate of peaks at or above each level, per operating hour, summed over all conditions");
    ex.comment(format!(
        "shear, bending_moment, torsion at the mid-section station x = {} {l}; transverse_shear, transverse_bending_moment at the centreline station y = {} {l}",
        num(out(r.stations_x_m[r.mid_index], Dim::Length, u)),
        num(out(r.stations_y_m[r.centreline_index], Dim::Length, u)),
        l = Dim::Length.label(u)
    ));
    ex.comment("each load has its own levels, evenly from 0 to 1.5 x max(design level, largest single-condition rms)");
    let curves: Vec<Vec<(f64, f64)>> = LoadKind::ALL
        .iter()
        .map(|&kind| {
            let i = if kind.is_transverse() {
                r.centreline_index
            } else {
                r.mid_index
            };
            r.exceedance_curve(kind, i, LEVELS)
        })
        .collect();
    for row in 0..LEVELS {
        let mut cells = Vec::new();
        for (kind, c) in LoadKind::ALL.iter().zip(&curves) {
            let (l, rate) = c[row];
            cells.push(out(l, kind.dim(), u));
            cells.push(rate);
        }
        ex.push_numbers(&cells);
    }
    files.push(("exceedance_midsection.csv".to_string(), ex.to_bytes()));

    let mut lon = Csv::new(vec![
        col("x", Dim::Length, u),
        col("shear", Dim::Force, u),
        col("bending_moment", Dim::Moment, u),
        col("torsion", Dim::Moment, u),
    ]);
    header(m, &mut lon);
    lon.comment("seaway load amplitude exceeded once per return period at each station (a peak level, not an rms)");
    for l in sign_convention_lines() {
        lon.comment(l);
    }
    for (i, x) in r.stations_x_m.iter().enumerate() {
        lon.push_numbers(&[
            out(*x, Dim::Length, u),
            out(r.level(LoadKind::Shear)[i], Dim::Force, u),
            out(r.level(LoadKind::Bending)[i], Dim::Moment, u),
            out(r.level(LoadKind::Torsion)[i], Dim::Moment, u),
        ]);
    }
    files.push(("seaway_limit_longitudinal.csv".to_string(), lon.to_bytes()));
    let mut tra = Csv::new(vec![
        col("y", Dim::Length, u),
        col("transverse_shear", Dim::Force, u),
        col("transverse_bending_moment", Dim::Moment, u),
    ]);
    header(m, &mut tra);
    tra.comment("seaway load amplitude exceeded once per return period at each transverse station");
    for l in transverse_sign_convention_lines() {
        tra.comment(l);
    }
    for (i, y) in r.stations_y_m.iter().enumerate() {
        tra.push_numbers(&[
            out(*y, Dim::Length, u),
            out(r.level(LoadKind::TransverseShear)[i], Dim::Force, u),
            out(r.level(LoadKind::TransverseBending)[i], Dim::Moment, u),
        ]);
    }
    files.push(("seaway_limit_transverse.csv".to_string(), tra.to_bytes()));

    let mut cond = Csv::new(vec![
        "index".into(),
        "regime".into(),
        col("speed", Dim::Speed, u),
        "speed_kn".into(),
        col("hs", Dim::Length, u),
        "heading_deg".into(),
        "weight".into(),
        "probability".into(),
        "speed_limited".into(),
        col("rms_mid_bending_moment", Dim::Moment, u),
        "mean_frequency_mid_bending_hz".into(),
        "failed_frequencies".into(),
    ]);
    header(m, &mut cond);
    cond.comment("every condition of the mission: regime x envelope cell (upper-right corner) x heading x weight; hs is 4 x rms height for terrain");
    for (i, c) in r.conditions.iter().enumerate() {
        let mb = c.moments.load(LoadKind::Bending)[r.mid_index];
        let k = &c.condition;
        cond.push(vec![
            i.to_string(),
            k.regime.name().into(),
            num(out(k.speed_mps, Dim::Speed, u)),
            num(k.speed_mps / crate::units::KNOT_MPS),
            num(out(k.hs_m, Dim::Length, u)),
            num(k.heading_deg),
            m.craft.conditions[k.weight].clone(),
            num(k.probability),
            k.speed_limited.to_string(),
            num(out(mb.rms(), Dim::Moment, u)),
            num(mb.mean_frequency_hz()),
            c.moments.failed_abs_freq.len().to_string(),
        ]);
    }
    files.push(("conditions.csv".to_string(), cond.to_bytes()));
    files
}

/// One line naming the slam force law and its parameters in the report's unit system
/// (the law's own `describe` is SI), with the water density the pressure law uses.
pub fn describe_slam_law(law: &SlamLaw, water_density_kg_m3: f64, u: UnitSystem) -> String {
    let q = |v: f64, d: Dim| format!("{} {}", num(out(v, d, u)), d.label(u));
    match law {
        SlamLaw::PressureCoefficient {
            coefficient,
            area_m2,
        } => format!(
            "pressure-coefficient law F = ½ ρ_w C A v², C = {}, A = {}, ρ_w = {}",
            num(*coefficient),
            q(*area_m2, Dim::Area),
            q(water_density_kg_m3, Dim::Density)
        ),
        SlamLaw::Table {
            velocity_mps,
            force_n,
        } => {
            let rows: Vec<String> = velocity_mps
                .iter()
                .zip(force_n)
                .map(|(v, f)| format!("({}, {})", q(*v, Dim::Speed), q(*f, Dim::Force)))
                .collect();
            format!(
                "tabulated law F(v), {} rows {}, linear between rows, F ∝ v² beyond the last and below the first",
                rows.len(),
                rows.join(", ")
            )
        }
    }
}

/// Index and value of the largest (`sign` = 1) or smallest (`sign` = −1) entry, the first
/// one on ties (so the station reported is deterministic).
fn extreme(v: &[f64], sign: f64) -> (usize, f64) {
    let mut best = (0, f64::NAN);
    for (i, x) in v.iter().enumerate() {
        if best.1.is_nan() || sign * x > sign * best.1 {
            best = (i, *x);
        }
    }
    if best.1.is_nan() {
        best.1 = 0.0;
    }
    best
}

/// Key of a station along (x) or across (y) the hull, with its unit suffix.
fn station_key(prefix: &str, kind: LoadKind, u: UnitSystem) -> String {
    col(
        &format!(
            "{prefix}_at_{}",
            if kind.is_transverse() { "y" } else { "x" }
        ),
        Dim::Length,
        u,
    )
}

/// Station `i` of `kind` in the report's length unit.
fn station_value(r: &MissionResult, kind: LoadKind, i: usize, u: UnitSystem) -> f64 {
    let s = if kind.is_transverse() {
        &r.stations_y_m
    } else {
        &r.stations_x_m
    };
    out(s[i], Dim::Length, u)
}

/// The description of condition `d` that summary.json gives next to a statistic.
fn condition_json(m: &Mission, r: &MissionResult, d: usize, u: UnitSystem) -> serde_json::Value {
    let c = &r.conditions[d].condition;
    let mut o = serde_json::Map::new();
    o.insert("index".into(), json!(d));
    o.insert("regime".into(), json!(c.regime.name()));
    o.insert(
        "speed_kn".into(),
        json!(c.speed_mps / crate::units::KNOT_MPS),
    );
    o.insert(
        col("hs", Dim::Length, u),
        json!(out(c.hs_m, Dim::Length, u)),
    );
    o.insert("heading_deg".into(), json!(c.heading_deg));
    o.insert("weight".into(), json!(m.craft.conditions[c.weight]));
    o.insert("probability".into(), json!(c.probability));
    serde_json::Value::Object(o)
}

/// Kσ = design level / σ of one condition, with the condition it belongs to.
struct KSigma {
    condition: usize,
    sigma: f64,
    /// `None` when σ is zero or round-off against the level.
    k: Option<f64>,
    /// Why `k` is `None`.
    note: Option<String>,
}

/// σ below this fraction of the design level is round-off (a load that vanishes in that
/// condition, e.g. torsion by symmetry in head seas): Kσ would be a meaningless 1e17.
const SIGMA_ROUND_OFF: f64 = 1e-9;

/// Kσ at mid-section (centreline) for the most frequent and the most severe condition, the
/// conditions chosen as [`MissionResult::k_sigma`] chooses them.
fn k_sigma(r: &MissionResult, kind: LoadKind) -> Vec<(&'static str, KSigma)> {
    let i = if kind.is_transverse() {
        r.centreline_index
    } else {
        r.mid_index
    };
    let level = r.level(kind)[i];
    let sig = |c: usize| r.conditions[c].moments.load(kind)[i].rms();
    let n = r.conditions.len();
    let frequent = (0..n).max_by(|a, b| {
        let p = |c: usize| r.conditions[c].condition.probability;
        p(*a).total_cmp(&p(*b))
    });
    let severe = (0..n).max_by(|a, b| sig(*a).total_cmp(&sig(*b)));
    let mut v = Vec::new();
    for (which, c) in [("most_frequent", frequent), ("most_severe", severe)] {
        let Some(c) = c else { continue };
        let sigma = sig(c);
        let (k, note) = if sigma > SIGMA_ROUND_OFF * level && sigma > 0.0 {
            (Some(level / sigma), None)
        } else {
            (
                None,
                Some(if level > 0.0 {
                    format!(
                        "undefined: sigma of {} in this condition is {:.1e} x the design level, below {SIGMA_ROUND_OFF:e} (round-off: the load vanishes there, as torsion does by symmetry in head seas)",
                        kind.name(),
                        sigma / level
                    )
                } else {
                    format!(
                        "undefined: the design level and sigma of {} in this condition are both 0",
                        kind.name()
                    )
                }),
            )
        };
        v.push((
            which,
            KSigma {
                condition: c,
                sigma,
                k,
                note,
            },
        ));
    }
    v
}

/// The seaway part of summary.json.
pub fn seaway_summary(m: &Mission, r: &MissionResult, u: UnitSystem) -> serde_json::Value {
    let mut loads = serde_json::Map::new();
    for kind in LoadKind::ALL {
        let i = if kind.is_transverse() {
            r.centreline_index
        } else {
            r.mid_index
        };
        let d = kind.dim();
        let level = r.level(kind)[i];
        let dom = r.dominant_condition[kind_index(kind)].map(|c| condition_json(m, r, c, u));
        let (ip, peak) = extreme(r.level(kind), 1.0);
        let mut o = serde_json::Map::new();
        o.insert(col("limit_level_at_mid", d, u), json!(out(level, d, u)));
        o.insert(
            col("limit_level_peak_along_hull", d, u),
            json!(out(peak.max(0.0), d, u)),
        );
        o.insert(
            station_key("limit_level_peak", kind, u),
            json!(station_value(r, kind, ip, u)),
        );
        for (which, ks) in k_sigma(r, kind) {
            let mut c = condition_json(m, r, ks.condition, u);
            c[col("rms", d, u)] = json!(out(ks.sigma, d, u));
            o.insert(format!("k_sigma_{which}_condition"), json!(ks.k));
            o.insert(format!("k_sigma_{which}_condition_note"), json!(ks.note));
            o.insert(format!("{which}_condition"), c);
        }
        o.insert("dominant_condition_at_design_level".into(), json!(dom));
        loads.insert(kind.name().to_string(), serde_json::Value::Object(o));
    }
    let limited = r
        .conditions
        .iter()
        .filter(|c| c.condition.speed_limited)
        .count();
    let failed: usize = r
        .conditions
        .iter()
        .map(|c| c.moments.failed_abs_freq.len())
        .sum();
    json!({
        "mission": m.name,
        "craft": m.craft.name,
        "units": match u { UnitSystem::Us => "us", UnitSystem::Si => "si" },
        "return_period_h": m.return_period_h,
        "target_rate_per_h": r.target_rate_per_h,
        "conditions": r.conditions.len(),
        "conditions_evaluated_at_speed_limit": limited,
        "failed_frequencies": failed,
        "grid_check_on_dominant_condition": r.grid_check.as_ref().map(|(d, c)| match c {
            Ok(change) => json!({"condition": d, "relative_rms_change_on_halving": change}),
            Err(e) => json!({"condition": d, "not_converged": e}),
        }),
        "seaway_limit_loads": loads,
    })
}

/// Everything `acv-loads mission` writes, built once.
pub struct MissionReport<'a> {
    pub mission: &'a Mission,
    pub result: &'a MissionResult,
    pub limits: crate::mission::limit::LimitLoads,
    pub units: UnitSystem,
    /// Static load per weight condition (craft order), per kind, per station (SI): which
    /// condition gives each envelope side its static load.
    static_by_weight: Vec<[Vec<f64>; 5]>,
}

const LON: [LoadKind; 3] = [LoadKind::Shear, LoadKind::Bending, LoadKind::Torsion];
const TRA: [LoadKind; 2] = [LoadKind::TransverseShear, LoadKind::TransverseBending];

fn side_names(kind: LoadKind) -> (&'static str, &'static str) {
    if matches!(kind, LoadKind::Bending | LoadKind::TransverseBending) {
        ("hog", "sag")
    } else {
        ("positive", "negative")
    }
}

impl<'a> MissionReport<'a> {
    pub fn new(
        mission: &'a Mission,
        result: &'a MissionResult,
        units: UnitSystem,
    ) -> crate::Result<Self> {
        let limits = crate::mission::limit::LimitLoads::compute(mission, result)?;
        let spec = crate::loads::StationSpec::List {
            x_from_aft_m: result.stations_x_m.clone(),
            y_m: result.stations_y_m.clone(),
        };
        let mut static_by_weight = Vec::new();
        for cfg in mission.craft.configurations() {
            let st = crate::loads::Stations::new(&cfg, &spec)?;
            let s = crate::loads::static_loads(&crate::dynamics::Model::new(&cfg), &st)?;
            static_by_weight.push(LoadKind::ALL.map(|k| s.get(k).iter().map(|c| c.re).collect()));
        }
        Ok(MissionReport {
            mission,
            result,
            limits,
            units,
            static_by_weight,
        })
    }

    /// The largest |static load| of `kind` over stations and weight conditions: static
    /// values below 1e-9 of it are round-off (a zero by symmetry).
    fn static_scale(&self, kind: LoadKind) -> f64 {
        let k = kind_index(kind);
        self.static_by_weight
            .iter()
            .flat_map(|s| s[k].iter())
            .fold(0.0f64, |a, x| a.max(x.abs()))
    }

    /// The weight condition whose static load of `kind` at station `i` is the largest
    /// (`sign` = 1, the upper side) or smallest (−1), or "all weights" when they agree to
    /// round-off.
    fn static_side_weight(&self, kind: LoadKind, i: usize, sign: f64) -> String {
        let k = kind_index(kind);
        let v: Vec<f64> = self.static_by_weight.iter().map(|s| s[k][i]).collect();
        let (hi, lo) = (extreme(&v, 1.0).1, extreme(&v, -1.0).1);
        if v.len() > 1 && hi - lo <= 1e-9 * self.static_scale(kind) {
            return "all weights".into();
        }
        let (w, _) = extreme(&v, sign);
        self.mission.craft.conditions[w].clone()
    }

    /// Upper and lower envelope of one load kind at the stations (SI).
    pub fn envelope(&self, kind: LoadKind) -> (&[f64], &[f64]) {
        let e = &self.limits.envelopes[kind_index(kind)];
        (&e.upper, &e.lower)
    }

    pub fn files(&self) -> Vec<OutFile> {
        let (m, r, u, lim) = (self.mission, self.result, self.units, &self.limits);
        let mut files = seaway_files(m, r, u);
        let rule = m.combination;
        let mut header_l = vec![col("x", Dim::Length, u)];
        for kind in LON {
            let (a, b) = side_names(kind);
            let n = kind.column_name();
            for part in [
                "static_upper_side",
                "static_lower_side",
                "quasi_static_slam",
                "dynamic_slam",
                "dynamic_slam_total",
                "dynamic_slam_increment",
                "seaway",
            ] {
                header_l.push(col(&format!("{n}_{part}"), kind.dim(), u));
            }
            header_l.push(col(&format!("{n}_{a}"), kind.dim(), u));
            header_l.push(col(&format!("{n}_{b}"), kind.dim(), u));
            header_l.push(col(&format!("{n}_landing_max"), kind.dim(), u));
            header_l.push(col(&format!("{n}_landing_min"), kind.dim(), u));
            header_l.push(format!("{n}_governing"));
            header_l.push(col(&format!("{n}_design_{a}"), kind.dim(), u));
            header_l.push(col(&format!("{n}_design_{b}"), kind.dim(), u));
            header_l.push(format!("{n}_design_{a}_case"));
            header_l.push(format!("{n}_design_{b}_case"));
        }
        let mut lon = Csv::new(header_l);
        header(m, &mut lon);
        lon.comment(format!("combination rule: {}", rule.describe()));
        lon.comment("seaway = 1/return-period peak level; root-sum-square of two peak values is the paper's engineering rule, not a variance identity");
        lon.comment("dynamic_slam: the structural-dynamic slam part the rule combines (dynamic_slam_total, the modal shock-spectrum peaks, for `paper`; dynamic_slam_increment = sum (A_n - 1) static_n, which leaves out the quasi-static part the modes already contain, for `consistent`)");
        lon.comment("static_upper_side / static_lower_side: static load of the weight condition that is worst for that side; landing: deterministic cases (bow+stern, mid-section, either diagonal pair of corners)");
        lon.comment("design_*: the limit-load envelope to size to: per side the larger of the seaway-and-slam envelope and every landing case, *_case naming which governs (landing is a separate load case, never added to the seaway)");
        for l in sign_convention_lines() {
            lon.comment(l);
        }
        for (i, x) in r.stations_x_m.iter().enumerate() {
            let mut row = vec![num(out(*x, Dim::Length, u))];
            for kind in LON {
                let k = kind_index(kind);
                let d = kind.dim();
                let e = &lim.envelopes[k];
                let land: Vec<f64> = lim.landing.iter().map(|(_, v)| v[k][i]).collect();
                let (sd_total, sd_increment) = match &lim.sd {
                    Some(sd) => {
                        let loads = match kind {
                            LoadKind::Shear => &sd.shear_n,
                            LoadKind::Bending => &sd.bending_nm,
                            _ => &sd.torsion_nm,
                        };
                        (loads.total[i], loads.increment[i])
                    }
                    None => (0.0, 0.0),
                };
                for v in [
                    lim.static_upper[k][i],
                    lim.static_lower[k][i],
                    lim.quasi_static[k][i],
                    lim.dynamic[k][i],
                    sd_total,
                    sd_increment,
                    r.level(kind)[i],
                    e.upper[i],
                    e.lower[i],
                ] {
                    row.push(num(out(v, d, u)));
                }
                row.push(num(out(
                    land.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                    d,
                    u,
                )));
                row.push(num(out(
                    land.iter().cloned().fold(f64::INFINITY, f64::min),
                    d,
                    u,
                )));
                row.push(
                    e.governing
                        .get(i)
                        .map(|g| g.component.name().to_string())
                        .unwrap_or_default(),
                );
                let de = &lim.design[k];
                row.push(num(out(de.upper[i], d, u)));
                row.push(num(out(de.lower[i], d, u)));
                row.push(de.upper_case[i].name());
                row.push(de.lower_case[i].name());
            }
            lon.push(row);
        }
        files.push(("envelopes_longitudinal.csv".into(), lon.to_bytes()));

        let mut header_t = vec![col("y", Dim::Length, u)];
        for kind in TRA {
            let (a, b) = side_names(kind);
            let n = kind.column_name();
            for part in ["static_upper_side", "static_lower_side", "seaway", a, b] {
                header_t.push(col(&format!("{n}_{part}"), kind.dim(), u));
            }
            header_t.push(col(&format!("{n}_design_{a}"), kind.dim(), u));
            header_t.push(col(&format!("{n}_design_{b}"), kind.dim(), u));
            header_t.push(format!("{n}_design_{a}_case"));
            header_t.push(format!("{n}_design_{b}_case"));
        }
        let mut tra = Csv::new(header_t);
        header(m, &mut tra);
        tra.comment("transverse loads: static +/- seaway (no slam)");
        tra.comment("static_upper_side / static_lower_side: static load of the weight condition that is worst for that side");
        tra.comment("design_*: per side the larger of the static-and-seaway envelope and every landing case, *_case naming which governs");
        for l in transverse_sign_convention_lines() {
            tra.comment(l);
        }
        for (j, y) in r.stations_y_m.iter().enumerate() {
            let mut row = vec![num(out(*y, Dim::Length, u))];
            for kind in TRA {
                let k = kind_index(kind);
                let (e, de) = (&lim.envelopes[k], &lim.design[k]);
                for v in [
                    lim.static_upper[k][j],
                    lim.static_lower[k][j],
                    r.level(kind)[j],
                    e.upper[j],
                    e.lower[j],
                    de.upper[j],
                    de.lower[j],
                ] {
                    row.push(num(out(v, kind.dim(), u)));
                }
                row.push(de.upper_case[j].name());
                row.push(de.lower_case[j].name());
            }
            tra.push(row);
        }
        files.push(("envelopes_transverse.csv".into(), tra.to_bytes()));

        let mut slam = Csv::new(vec![
            "point".into(),
            col("slam_force", Dim::Force, u),
            "occurrences_per_hour".into(),
        ]);
        header(m, &mut slam);
        match &m.craft.slam {
            Some(s) => {
                slam.comment(format!(
                    "slam force law: {}",
                    describe_slam_law(&s.law, m.craft.water_density_kg_m3, u)
                ));
            }
            None => {
                slam.comment("the craft file gives no slam force law: no slam loads");
            }
        }
        slam.comment("long-term rate of slams with peak force at or above each level (on-cushion conditions; clearance above the depressed water surface at the running attitude)");
        for p in &lim.points {
            for (f, rate) in p.curve(m, 40) {
                slam.push(vec![p.name.clone(), num(out(f, Dim::Force, u)), num(rate)]);
            }
        }
        files.push(("slam.csv".into(), slam.to_bytes()));
        files.push((
            "envelope_bending.svg".into(),
            super::plot::envelope_svg(self, LoadKind::Bending).into_bytes(),
        ));
        files.push((
            "envelope_torsion.svg".into(),
            super::plot::envelope_svg(self, LoadKind::Torsion).into_bytes(),
        ));
        let mut summary = serde_json::to_vec_pretty(&self.summary_json()).unwrap_or_default();
        summary.push(b'\n');
        files.push(("summary.json".into(), summary));
        files.sort_by(|a, b| a.0.cmp(&b.0));
        files
    }

    pub fn summary_json(&self) -> serde_json::Value {
        let (m, r, u, lim) = (self.mission, self.result, self.units, &self.limits);
        let mut v = seaway_summary(m, r, u);
        let (f, mo) = (Dim::Force, Dim::Moment);
        let points: Vec<serde_json::Value> = lim
            .points
            .iter()
            .map(|p| {
                let mut o = serde_json::Map::new();
                o.insert("point".into(), json!(p.name));
                o.insert(
                    col("design_slam_force", f, u),
                    json!(out(p.design_force_n, f, u)),
                );
                o.insert("reached".into(), json!(p.design_force_n > 0.0));
                // Long-term levels over the weight conditions (each its own c.g. and I_φ).
                o.insert(
                    col("design_torsion_from_slam", mo, u),
                    json!(out(p.design_torsion_nm, mo, u)),
                );
                o.insert(
                    "design_roll_acceleration_from_slam_rad_s2".into(),
                    json!(p.design_roll_acceleration_rad_s2),
                );
                let mut fp = serde_json::Map::new();
                fp.insert(
                    col("design_slam_force_half_footprint", f, u),
                    json!(out(p.design_force_half_footprint_n, f, u)),
                );
                fp.insert(
                    col("design_slam_force_double_footprint", f, u),
                    json!(out(p.design_force_double_footprint_n, f, u)),
                );
                o.insert(
                    "footprint_sensitivity".into(),
                    serde_json::Value::Object(fp),
                );
                o.insert(
                    "conditions_with_rms_relative_motion_above_quarter_skirt_depth".into(),
                    json!(p.doubtful_conditions.len()),
                );
                o.insert(
                    "hull_borne_conditions_with_rms_relative_motion_above_quarter_draft".into(),
                    json!(p.hull_borne_doubtful_conditions.len()),
                );
                serde_json::Value::Object(o)
            })
            .collect();
        let sd = lim.sd.as_ref().map(|s| {
            json!({
                "pulse_duration_s": s.pulse_s,
                "modal_damping_ratio": s.modal_damping_ratio,
                "bending_modes": s.bending_modes.iter().map(|m| json!({"mode": m.index, "period_s": m.period_s, "tau_over_period": m.tau_over_period, "amplification": m.amplification})).collect::<Vec<_>>(),
                "torsion_modes": s.torsion_modes.iter().map(|m| json!({"mode": m.index, "period_s": m.period_s, "tau_over_period": m.tau_over_period, "amplification": m.amplification})).collect::<Vec<_>>(),
            })
        });
        let mid = r.mid_index;
        let mut env = serde_json::Map::new();
        for kind in LoadKind::ALL {
            let k = kind_index(kind);
            let e = &lim.envelopes[k];
            let i = if kind.is_transverse() {
                r.centreline_index
            } else {
                mid
            };
            let d = kind.dim();
            let mut o = serde_json::Map::new();
            o.insert(col("upper_at_mid", d, u), json!(out(e.upper[i], d, u)));
            o.insert(col("lower_at_mid", d, u), json!(out(e.lower[i], d, u)));
            // A peak of one side (sign +1 upper, −1 lower), its value and its station.
            let mut peak = |name: &str, values: &[f64], sign: f64| -> usize {
                let (at, v) = extreme(values, sign);
                o.insert(col(name, d, u), json!(out(v, d, u)));
                o.insert(
                    station_key(name, kind, u),
                    json!(station_value(r, kind, at, u)),
                );
                at
            };
            peak("upper_peak", &e.upper, 1.0);
            peak("lower_peak", &e.lower, -1.0);
            // The envelope to size to, landing included, and the case governing its peaks.
            let de = &lim.design[k];
            let du = peak("design_upper_peak", &de.upper, 1.0);
            let dl = peak("design_lower_peak", &de.lower, -1.0);
            o.insert(
                "design_upper_peak_case".into(),
                json!(de.upper_case[du].name()),
            );
            o.insert(
                "design_lower_peak_case".into(),
                json!(de.lower_case[dl].name()),
            );
            o.insert(
                "governing_at_mid".into(),
                json!(e.governing.get(i).map(|g| g.component.name())),
            );
            env.insert(kind.name().into(), serde_json::Value::Object(o));
        }
        let landing: Vec<serde_json::Value> = lim
            .landing
            .iter()
            .map(|(c, v)| {
                let abs: Vec<f64> = v[2].iter().map(|x| x.abs()).collect();
                let (it, tp) = extreme(&abs, 1.0);
                let mut o = serde_json::Map::new();
                o.insert("contact".into(), json!(c.name()));
                o.insert(col("bending_at_mid", mo, u), json!(out(v[1][mid], mo, u)));
                o.insert(col("torsion_peak_abs", mo, u), json!(out(tp, mo, u)));
                o.insert(
                    station_key("torsion_peak_abs", LoadKind::Torsion, u),
                    json!(station_value(r, LoadKind::Torsion, it, u)),
                );
                serde_json::Value::Object(o)
            })
            .collect();
        v["combination_rule"] = json!(m.combination.name());
        v["seaway_levels"] = json!(r.seaway_levels.name());
        v["k_sigma_scaling"] = json!(LoadKind::ALL
            .iter()
            .map(|k| (
                k.name().to_string(),
                json!(r.k_sigma_scaling[kind_index(*k)].map(|s| json!({
                    "condition": s.condition,
                    "k_sigma": s.k_sigma,
                })))
            ))
            .collect::<serde_json::Map<_, _>>());
        v["slam_force_law"] = json!(m.craft.slam.as_ref().map(|s| describe_slam_law(
            &s.law,
            m.craft.water_density_kg_m3,
            u
        )));
        v["slam"] = json!(points);
        v["structural_dynamic"] = json!(sd);
        v["envelopes"] = serde_json::Value::Object(env);
        v["landing_load_factor"] = json!(1.0 + m.landing_deceleration_mps2 / m.craft.gravity_mps2);
        v["landing"] = json!(landing);
        v
    }

    pub fn summary_text(&self) -> String {
        use std::fmt::Write;
        let (m, r, u, lim) = (self.mission, self.result, self.units, &self.limits);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "mission `{}`: craft `{}`, {} conditions, design level once per {} h, rule `{}`",
            m.name,
            m.craft.name,
            r.conditions.len(),
            num(m.return_period_h),
            m.combination.name()
        );
        let limited = r
            .conditions
            .iter()
            .filter(|c| c.condition.speed_limited)
            .count();
        if r.seaway_levels != crate::mission::run::SeawayLevels::Full {
            let _ = writeln!(
                s,
                "  note: seaway levels by the Kσ shortcut `{}` (Kσ at mid-section × that condition's σ along the hull); loads where Kσ is undefined keep the full sum",
                r.seaway_levels.name()
            );
        }
        if limited > 0 {
            let _ = writeln!(s, "  note: {limited} conditions had their cell speed above the craft's speed-in-waves limit and were evaluated at the limit");
        }
        match &r.grid_check {
            Some((d, Ok(change))) => {
                let _ = writeln!(s, "  frequency-grid check on condition {d} (dominant at mid-section bending): the rms changes by {change:.1e} when the step is halved");
            }
            Some((d, Err(e))) => {
                let _ = writeln!(s, "  warning: the frequency-grid check on condition {d} (dominant at mid-section bending) did not converge: {e}; the spectral sums may be under-resolved");
            }
            None => {
                let _ = writeln!(s, "  note: no frequency-grid check (no condition reaches the design level of mid-section bending)");
            }
        }
        let failed: Vec<usize> = r
            .conditions
            .iter()
            .map(|c| c.moments.failed_abs_freq.len())
            .filter(|n| *n > 0)
            .collect();
        if !failed.is_empty() {
            let n: usize = failed.iter().sum();
            let _ = writeln!(
                s,
                "  warning: the model could not be solved at {n} frequenc{} in {} condition{}; they are left out of the spectral sums, so those conditions' loads are underestimated (conditions.csv `failed_frequencies`)",
                if n == 1 { "y" } else { "ies" },
                failed.len(),
                if failed.len() == 1 { "" } else { "s" }
            );
        }
        if lim.sd_status == crate::mission::limit::SdStatus::NoHullBeam {
            let _ = writeln!(s, "  note: the craft has a slam force law but no `hull_beam`: the structural-dynamic slam part is omitted (its modes need EI and GJ), so the envelopes hold static, quasi-static slam and seaway only and the dynamic_slam columns are 0");
        }
        for p in &lim.points {
            if p.design_force_n > 0.0 {
                let _ = writeln!(
                    s,
                    "  1/{}-hr slam force at {}: {} {} (footprint halved: {}, doubled: {})",
                    num(m.return_period_h),
                    p.name,
                    super::tables::fmt_sig(out(p.design_force_n, Dim::Force, u)),
                    Dim::Force.label(u),
                    super::tables::fmt_sig(out(p.design_force_half_footprint_n, Dim::Force, u)),
                    super::tables::fmt_sig(out(p.design_force_double_footprint_n, Dim::Force, u)),
                );
            } else {
                let _ = writeln!(
                    s,
                    "  slam at {}: does not reach the 1/{}-hr level (no slam loads from it)",
                    p.name,
                    num(m.return_period_h)
                );
            }
            if !p.hull_borne_doubtful_conditions.is_empty() {
                let hull_borne = r
                    .conditions
                    .iter()
                    .filter(|c| c.condition.regime == crate::mission::Regime::OffCushionWater)
                    .count();
                let _ = writeln!(s, "  warning: hull-borne, at {} the rms relative motion exceeds a quarter of the mean draft in {} of {hull_borne} off-cushion conditions: the hull emerges there and the linear floating-box model is doubtful; it matters where an off-cushion condition dominates a seaway level (listed below)", p.name, p.hull_borne_doubtful_conditions.len());
            }
            if !p.doubtful_conditions.is_empty() {
                let _ = writeln!(s, "  warning: at {} the rms relative motion exceeds a quarter of the skirt depth in {} conditions: the linear model is doubtful there (seed 002)", p.name, p.doubtful_conditions.len());
            }
        }
        let mid = r.mid_index;
        let sig = super::tables::fmt_sig;
        for kind in LoadKind::ALL {
            let k = kind_index(kind);
            let e = &lim.envelopes[k];
            let (i, at, axis, along) = if kind.is_transverse() {
                (r.centreline_index, "centreline", "y", "across")
            } else {
                (mid, "mid-section", "x", "along")
            };
            let (a, b) = side_names(kind);
            let d = kind.dim();
            let q = |v: f64| format!("{} {}", sig(out(v, d, u)), d.label(u));
            let round_off = 1e-9 * self.static_scale(kind);
            let q_static = |v: f64| q(if v.abs() <= round_off { 0.0 } else { v });
            let station = |j: usize| {
                format!(
                    "{axis} = {} {}",
                    sig(station_value(r, kind, j, u)),
                    Dim::Length.label(u)
                )
            };
            let _ = writeln!(
                s,
                "  {} at {at} {}: seaway 1/{}-hr {}; static {} ({}) on the {a} side, {} ({}) on the {b} side; {a} {} / {b} {}",
                kind.name(),
                station(i),
                num(m.return_period_h),
                q(r.level(kind)[i]),
                q_static(lim.static_upper[k][i]),
                self.static_side_weight(kind, i, 1.0),
                q_static(lim.static_lower[k][i]),
                self.static_side_weight(kind, i, -1.0),
                q(e.upper[i]),
                q(e.lower[i]),
            );
            let (iu, pu) = extreme(&e.upper, 1.0);
            let (il, pl) = extreme(&e.lower, -1.0);
            let _ = writeln!(
                s,
                "      peaks {along} the hull: {a} {} at {}, {b} {} at {}",
                q(pu),
                station(iu),
                q(pl),
                station(il),
            );
            if let Some(d) = r.dominant_condition[k] {
                let c = &r.conditions[d].condition;
                let _ = writeln!(
                    s,
                    "      seaway level at {at} dominated by condition {d}: {} at {} kn, Hs {} {}, heading {}°, weight `{}`",
                    c.regime.name(),
                    super::tables::fmt_sig(c.speed_mps / crate::units::KNOT_MPS),
                    super::tables::fmt_sig(out(c.hs_m, Dim::Length, u)),
                    Dim::Length.label(u),
                    c.heading_deg,
                    m.craft.conditions[c.weight],
                );
            }
            // Landing is a separate load case; say where it exceeds the envelope.
            let de = &lim.design[k];
            let landing = |cases: &[crate::mission::limit::DesignCase]| {
                cases
                    .iter()
                    .filter(|c| **c != crate::mission::limit::DesignCase::SeawayAndSlam)
                    .count()
            };
            let (nu, nl) = (landing(&de.upper_case), landing(&de.lower_case));
            if nu + nl > 0 {
                let (du, dpu) = extreme(&de.upper, 1.0);
                let (dl, dpl) = extreme(&de.lower, -1.0);
                let _ = writeln!(
                    s,
                    "      landing exceeds the envelope at {nu} stations ({a}) and {nl} ({b}); design envelope (design_* columns): {a} {} at {} ({}), {b} {} at {} ({})",
                    q(dpu),
                    station(du),
                    de.upper_case[du].name(),
                    q(dpl),
                    station(dl),
                    de.lower_case[dl].name(),
                );
            }
        }
        s
    }
}

/// `acv-loads compare`: two missions on common stations.
pub struct Comparison<'a> {
    pub a: &'a MissionReport<'a>,
    pub b: &'a MissionReport<'a>,
}

impl<'a> Comparison<'a> {
    pub fn new(a: &'a MissionReport<'a>, b: &'a MissionReport<'a>) -> Self {
        Comparison { a, b }
    }

    /// Linear interpolation of a distribution onto fractions of the hull length.
    fn at_fraction(rep: &MissionReport, v: &[f64], frac: f64) -> f64 {
        let xs = &rep.result.stations_x_m;
        let l = rep.mission.craft.length_m;
        let x = frac * l;
        for w in 0..xs.len().saturating_sub(1) {
            if x <= xs[w + 1] {
                let t = if xs[w + 1] > xs[w] {
                    (x - xs[w]) / (xs[w + 1] - xs[w])
                } else {
                    0.0
                };
                return v[w] + t * (v[w + 1] - v[w]);
            }
        }
        v.last().copied().unwrap_or(0.0)
    }

    pub fn files(&self) -> Vec<OutFile> {
        let u = self.a.units;
        let (na, nb) = (&self.a.mission.name, &self.b.mission.name);
        let mut header_v = vec!["x_over_length".to_string()];
        for kind in LON {
            let (s1, s2) = side_names(kind);
            for n in [na, nb] {
                header_v.push(col(
                    &format!("{n}_{}_{s1}", kind.column_name()),
                    kind.dim(),
                    u,
                ));
                header_v.push(col(
                    &format!("{n}_{}_{s2}", kind.column_name()),
                    kind.dim(),
                    u,
                ));
            }
        }
        let mut c = Csv::new(header_v);
        c.comment(format!("envelopes of missions `{na}` and `{nb}` on common stations (fractions of the cushion length from the aft edge)"));
        for l in sign_convention_lines() {
            c.comment(l);
        }
        for i in 0..=40 {
            let f = i as f64 / 40.0;
            let mut row = vec![f];
            for kind in LON {
                for rep in [self.a, self.b] {
                    let (up, lo) = rep.envelope(kind);
                    row.push(out(Self::at_fraction(rep, up, f), kind.dim(), u));
                    row.push(out(Self::at_fraction(rep, lo, f), kind.dim(), u));
                }
            }
            c.push_numbers(&row);
        }
        let mut files = vec![("envelopes_compare.csv".to_string(), c.to_bytes())];
        files.push((
            "compare_bending.svg".into(),
            super::plot::compare_svg(self, LoadKind::Bending).into_bytes(),
        ));
        files.push((
            "compare_torsion.svg".into(),
            super::plot::compare_svg(self, LoadKind::Torsion).into_bytes(),
        ));
        files.push(("compare.txt".into(), self.table().into_bytes()));
        files.push(("compare.csv".into(), self.table_csv()));
        files
    }

    /// The compared quantities: (CSV key, label, first, second, dimension), SI.
    fn rows(&self) -> Vec<(String, String, f64, f64, Dim)> {
        let mut rows = Vec::new();
        let mid = |rep: &MissionReport, v: &[f64]| Self::at_fraction(rep, v, 0.5);
        let (ua, la) = self.a.envelope(LoadKind::Bending);
        let (ub, lb) = self.b.envelope(LoadKind::Bending);
        let mo = Dim::Moment;
        rows.push((
            "mid_section_hogging".into(),
            "mid-section hogging".into(),
            mid(self.a, ua),
            mid(self.b, ub),
            mo,
        ));
        rows.push((
            "mid_section_sagging".into(),
            "mid-section sagging".into(),
            mid(self.a, la),
            mid(self.b, lb),
            mo,
        ));
        let peak = |rep: &MissionReport| {
            let (up, lo) = rep.envelope(LoadKind::Torsion);
            up.iter().chain(lo).map(|x| x.abs()).fold(0.0, f64::max)
        };
        rows.push((
            "peak_abs_torsion".into(),
            "peak torsion".into(),
            peak(self.a),
            peak(self.b),
            mo,
        ));
        for (x, y) in Self::components(self.a)
            .iter()
            .zip(Self::components(self.b))
        {
            rows.push((
                format!("mid_bending_{}", x.0.replace([' ', '-'], "_")),
                format!("  mid bending: {}", x.0),
                x.1,
                y.1,
                mo,
            ));
        }
        rows
    }

    /// The mid-section bending components (sag side), as magnitudes.
    fn components(rep: &MissionReport) -> [(&'static str, f64); 4] {
        let k = kind_index(LoadKind::Bending);
        let i = rep.result.mid_index;
        let l = &rep.limits;
        [
            ("static", l.static_lower[k][i].abs()),
            ("quasi-static slam", l.quasi_static[k][i].abs()),
            ("dynamic slam", l.dynamic[k][i].abs()),
            ("seaway", rep.result.level(LoadKind::Bending)[i]),
        ]
    }

    /// first/second, `None` when the second is 0 (no ratio to give).
    fn ratio(va: f64, vb: f64) -> Option<f64> {
        (vb != 0.0).then(|| va / vb)
    }

    /// The ratio as printed: two decimals, "∞" (or "−∞") for x/0 with x ≠ 0, "—" for 0/0.
    pub fn ratio_text(va: f64, vb: f64) -> String {
        match Self::ratio(va, vb) {
            Some(r) => format!("{r:.2}"),
            None if va > 0.0 => "∞".into(),
            None if va < 0.0 => "−∞".into(),
            None => "—".into(),
        }
    }

    /// compare.csv: the table of `compare.txt`, the ratio cell empty where the second
    /// mission's value is 0.
    pub fn table_csv(&self) -> Vec<u8> {
        let u = self.a.units;
        let (na, nb) = (&self.a.mission.name, &self.b.mission.name);
        let rows = self.rows();
        // One unit per column: every compared quantity is a moment.
        debug_assert!(rows.iter().all(|r| r.4 == Dim::Moment));
        let mut c = Csv::new(vec![
            "quantity".into(),
            col(&format!("first_{na}"), Dim::Moment, u),
            col(&format!("second_{nb}"), Dim::Moment, u),
            "ratio_first_over_second".into(),
        ]);
        c.comment(format!("missions `{na}` (first) and `{nb}` (second): mid-section bending envelopes, peak |torsion| envelope and the mid-section bending components as magnitudes (static: lower side)"));
        c.comment("ratio_first_over_second is empty where the second mission's value is 0");
        for (key, _, va, vb, dim) in rows {
            c.push(vec![
                key,
                num(out(va, dim, u)),
                num(out(vb, dim, u)),
                Self::ratio(va, vb).map(num).unwrap_or_default(),
            ]);
        }
        c.to_bytes()
    }

    pub fn table(&self) -> String {
        use std::fmt::Write;
        let u = self.a.units;
        let mut s = String::new();
        let (na, nb) = (&self.a.mission.name, &self.b.mission.name);
        let _ = writeln!(s, "{:<44} {:>14} {:>14} {:>8}", "", na, nb, "ratio");
        for (_, label, va, vb, dim) in self.rows() {
            let _ = writeln!(
                s,
                "{:<44} {:>14} {:>14} {:>8}",
                format!("{label} ({})", dim.label(u)),
                super::tables::fmt_sig(out(va, dim, u)),
                super::tables::fmt_sig(out(vb, dim, u)),
                Self::ratio_text(va, vb)
            );
        }
        // Which component makes the difference at mid-section bending (sag side).
        let (name, diff) = Self::components(self.a)
            .iter()
            .zip(&Self::components(self.b))
            .map(|(x, y)| (x.0, x.1 - y.1))
            .max_by(|p, q| p.1.abs().total_cmp(&q.1.abs()))
            .unwrap_or(("none", 0.0));
        let _ = writeln!(
            s,
            "the component that differs most at mid-section bending: {name} ({} {})",
            super::tables::fmt_sig(out(diff, Dim::Moment, u)),
            Dim::Moment.label(u)
        );
        s
    }
}
