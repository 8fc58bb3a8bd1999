//! Mission outputs: every file of the output directory as (name, bytes).
//!
//! Formatting only: the numbers come from the three library stages `Mission` →
//! [`MissionResult`] → [`DesignLoads`] (see `mission::design`); this module converts them
//! to the report's unit system and writes them as CSV, SVG and JSON. Each file has its own
//! function; the summaries (`summary.json`, the printed text) are in `report::summary`.

use super::{
    col, num, out, side_names, sign_convention_lines, transverse_sign_convention_lines, Csv,
};
use crate::craft::SlamLaw;
use crate::loads::LoadKind;
use crate::mission::design::DesignLoads;
use crate::mission::limit::DesignCase;
use crate::mission::run::{MissionResult, SeawayLevels};
use crate::mission::Mission;
use crate::units::{Dim, UnitSystem};

/// A file of the output directory.
pub type OutFile = (String, Vec<u8>);

/// The comment lines every mission CSV opens with: program, mission, craft, design level.
pub(crate) fn header(m: &Mission, c: &mut Csv) {
    c.comment(format!(
        "acv-loads {}: mission `{}`, craft `{}` ({})",
        env!("CARGO_PKG_VERSION"),
        m.name,
        m.craft.name,
        m.craft_file
    ));
    c.comment(format!(
        "design level: exceeded once per {} operating hours (Lavis & Bartholomew 1975 Eq. 16); seaway levels: {}",
        num(m.return_period_h),
        match m.seaway_levels {
            SeawayLevels::Full => "full long-term sum at every station".to_string(),
            other => format!("{} (the paper's shortcut: K sigma at mid-section times one condition's sigma along the hull)", other.name()),
        }
    ));
    let spectra: Vec<String> = crate::mission::short_term::regime_spectra(m)
        .into_iter()
        .map(|(g, d)| format!("{}: {d}", g.name()))
        .collect();
    if !spectra.is_empty() {
        c.comment(format!("sea spectra: {}", spectra.join("; ")));
    }
}

/// The long-term seaway files (the mission issue's outputs).
pub fn seaway_files(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<OutFile> {
    vec![
        (
            "exceedance_midsection.csv".to_string(),
            exceedance_csv(m, r, u),
        ),
        (
            "seaway_limit_longitudinal.csv".to_string(),
            seaway_longitudinal_csv(m, r, u),
        ),
        (
            "seaway_limit_transverse.csv".to_string(),
            seaway_transverse_csv(m, r, u),
        ),
        ("conditions.csv".to_string(), conditions_csv(m, r, u)),
    ]
}

/// exceedance_midsection.csv: exceedance curves at mid-section (longitudinal) and
/// centreline (transverse), one level column (with its unit) and one rate column per load.
fn exceedance_csv(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<u8> {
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
        .map(|&kind| r.exceedance_curve(kind, r.reference_index(kind), LEVELS))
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
    ex.to_bytes()
}

/// seaway_limit_longitudinal.csv: the seaway level at every station along the hull.
fn seaway_longitudinal_csv(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<u8> {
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
    lon.to_bytes()
}

/// seaway_limit_transverse.csv: the seaway level at every transverse station.
fn seaway_transverse_csv(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<u8> {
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
    tra.to_bytes()
}

/// conditions.csv: every condition of the mission with its mid-section bending rms.
fn conditions_csv(m: &Mission, r: &MissionResult, u: UnitSystem) -> Vec<u8> {
    let map = m.linearity.as_ref();
    let mut columns: Vec<String> = vec![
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
        "hs_over_skirt_depth".into(),
    ];
    if map.is_some() {
        columns.push("simulated_rms_departure".into());
    }
    let mut cond = Csv::new(columns);
    header(m, &mut cond);
    if let Some(t) = map {
        cond.comment(format!("simulated_rms_departure (on-cushion water): the largest |nonlinear rms / linear rms - 1| of the nonlinear simulation's linearity map {} at the condition's hs_over_skirt_depth (empty beyond its last row, {}); above the tolerance {} the linear model is doubtful (docs/nonlinear.md)", t.file, num(t.largest_ratio()), num(t.tolerance)));
    }
    cond.comment("every condition of the mission: regime x envelope cell (upper-right corner) x heading x weight; hs is 4 x rms height for terrain; hs_over_skirt_depth (on-cushion water only) against Ochi & Moran (1979): linear up to 0.5 (all craft tested), 0.83 (rigid sidewall model B), nonlinear pitch and roll above 1 (skirted model A)");
    for (i, c) in r.conditions.iter().enumerate() {
        let mb = c.moments.load(LoadKind::Bending)[r.mid_index];
        let k = &c.condition;
        let mut row = vec![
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
            crate::mission::short_term::hs_over_depth(m, k)
                .map_or(String::new(), |(ratio, _)| num(ratio)),
        ];
        if let Some(t) = map {
            let d = crate::mission::short_term::hs_over_depth(m, k)
                .and_then(|(ratio, _)| t.departure(ratio));
            row.push(d.map_or(String::new(), num));
        }
        cond.push(row);
    }
    cond.to_bytes()
}

/// One line naming the slam model (force law or bow-impact simulation) and the torsion route.
pub fn describe_slam(
    s: &crate::craft::SlamSpec,
    water_density_kg_m3: f64,
    u: UnitSystem,
) -> String {
    use crate::craft::{SlamModel, TorsionRoute};
    let model = match (s.model, &s.law) {
        (SlamModel::Simulation, law) => format!(
            "slam model: bow-impact simulation ({} water entry with splash-up per bow slice, 2-D+t over the bow, heave-pitch-roll on the linear cushion model; src/slam/impact.rs){}",
            match s.water_entry {
                crate::craft::WaterEntry::Wagner => "Wagner",
                crate::craft::WaterEntry::ModifiedLogvinovich =>
                    "modified-Logvinovich (Korobkin 2004)",
            },
            law.as_ref().map_or(String::new(), |l| format!(
                " (slam force law in the file, not used: {})",
                describe_slam_law(l, water_density_kg_m3, u)
            ))
        ),
        (SlamModel::ForceLaw, Some(law)) => format!(
            "slam force law: {}",
            describe_slam_law(law, water_density_kg_m3, u)
        ),
        (SlamModel::ForceLaw, None) => "slam force law: none".to_string(),
    };
    let torsion = match s.torsion {
        TorsionRoute::RollAcceleration => "torsion pulse = I_phi x design roll acceleration",
        TorsionRoute::ForceOffset => "torsion pulse = design force x offset",
    };
    let pulse = if s.simulated_pulse_duration {
        "pulse duration: simulated".to_string()
    } else {
        format!("pulse duration {} s", num(s.pulse_duration_s))
    };
    format!("{model}; {torsion}; {pulse}")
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

/// The name of the case governing one side of the design envelope of `kind`, as the CSVs
/// write it: the envelope is `seaway_and_slam` along the hull but `static_and_seaway` across
/// it (no slam in the transverse loads); a landing case is `landing_<contact>`.
pub fn design_case_name(case: DesignCase, kind: LoadKind) -> String {
    match case {
        DesignCase::SeawayAndSlam if kind.is_transverse() => "static_and_seaway".into(),
        c => c.name(),
    }
}

/// Station `i` of `kind` in the report's length unit.
pub(crate) fn station_value(r: &MissionResult, kind: LoadKind, i: usize, u: UnitSystem) -> f64 {
    let s = if kind.is_transverse() {
        &r.stations_y_m
    } else {
        &r.stations_x_m
    };
    out(s[i], Dim::Length, u)
}

/// Everything `acv-loads mission` writes, formatted from the three library stages.
pub struct MissionReport<'a> {
    /// The mission as read.
    pub mission: &'a Mission,
    /// Its seaway statistics (`Mission::run`).
    pub result: &'a MissionResult,
    /// Its design loads ([`DesignLoads::compute`]).
    pub limits: &'a DesignLoads,
    /// The unit system of every output.
    pub units: UnitSystem,
}

const LON: [LoadKind; 3] = [LoadKind::Shear, LoadKind::Bending, LoadKind::Torsion];
const TRA: [LoadKind; 2] = [LoadKind::TransverseShear, LoadKind::TransverseBending];

/// The columns of envelopes_longitudinal.csv per longitudinal kind, after `x`.
const LON_PARTS: [&str; 7] = [
    "static_upper_side",
    "static_lower_side",
    "quasi_static_slam",
    "dynamic_slam",
    "dynamic_slam_total",
    "dynamic_slam_increment",
    "seaway",
];

impl<'a> MissionReport<'a> {
    /// The report of mission `mission` from its seaway statistics and design loads, in
    /// unit system `units`. Computes nothing: every number comes from `result` and `limits`.
    pub fn new(
        mission: &'a Mission,
        result: &'a MissionResult,
        limits: &'a DesignLoads,
        units: UnitSystem,
    ) -> Self {
        MissionReport {
            mission,
            result,
            limits,
            units,
        }
    }

    /// The weight condition giving the static load of `kind` at station `i` on the upper
    /// (`sign` = 1) or lower (−1) side, or "all weights" when they agree to round-off.
    pub(crate) fn static_side_weight(&self, kind: LoadKind, i: usize, sign: f64) -> String {
        let w = if sign > 0.0 {
            &self.limits.static_upper_weight[kind]
        } else {
            &self.limits.static_lower_weight[kind]
        };
        match w[i] {
            None => "all weights".into(),
            Some(w) => self.mission.craft.conditions[w].clone(),
        }
    }

    /// Upper and lower envelope of one load kind at the stations (SI).
    pub fn envelope(&self, kind: LoadKind) -> (&[f64], &[f64]) {
        self.limits.envelope(kind)
    }

    /// Every file of the output directory, sorted by name.
    pub fn files(&self) -> Vec<OutFile> {
        let (m, r, u) = (self.mission, self.result, self.units);
        let mut files = seaway_files(m, r, u);
        files.push(("envelopes_longitudinal.csv".into(), self.longitudinal_csv()));
        files.push(("envelopes_transverse.csv".into(), self.transverse_csv()));
        files.push(("slam.csv".into(), self.slam_csv()));
        for (name, svg) in self.figures() {
            files.push((name, svg.into_bytes()));
        }
        let mut summary = serde_json::to_vec_pretty(&self.summary_json()).unwrap_or_default();
        summary.push(b'\n');
        files.push(("summary.json".into(), summary));
        files.sort_by(|a, b| a.0.cmp(&b.0));
        files
    }

    /// The header of envelopes_longitudinal.csv.
    fn longitudinal_header(&self) -> Vec<String> {
        let u = self.units;
        let mut h = vec![col("x", Dim::Length, u)];
        for kind in LON {
            let (a, b) = side_names(kind);
            let n = kind.column_name();
            for part in LON_PARTS {
                h.push(col(&format!("{n}_{part}"), kind.dim(), u));
            }
            h.push(col(&format!("{n}_{a}"), kind.dim(), u));
            h.push(col(&format!("{n}_{b}"), kind.dim(), u));
            h.push(col(&format!("{n}_landing_max"), kind.dim(), u));
            h.push(col(&format!("{n}_landing_min"), kind.dim(), u));
            h.push(format!("{n}_envelope_governing_component"));
            h.push(col(&format!("{n}_design_{a}"), kind.dim(), u));
            h.push(col(&format!("{n}_design_{b}"), kind.dim(), u));
            h.push(format!("{n}_design_{a}_governing_case"));
            h.push(format!("{n}_design_{b}_governing_case"));
        }
        h
    }

    /// The cells of one longitudinal kind at station `i` of envelopes_longitudinal.csv.
    fn longitudinal_cells(&self, kind: LoadKind, i: usize, row: &mut Vec<String>) {
        let (r, u, lim) = (self.result, self.units, self.limits);
        let d = kind.dim();
        let e = &lim.envelopes[kind];
        let land: Vec<f64> = lim.landing.iter().map(|(_, v)| v[kind][i]).collect();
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
            lim.static_upper[kind][i],
            lim.static_lower[kind][i],
            lim.quasi_static[kind][i],
            lim.dynamic[kind][i],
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
        let de = &lim.design[kind];
        row.push(num(out(de.upper[i], d, u)));
        row.push(num(out(de.lower[i], d, u)));
        row.push(design_case_name(de.upper_case[i], kind));
        row.push(design_case_name(de.lower_case[i], kind));
    }

    /// envelopes_longitudinal.csv: every component, the envelopes and the design envelope
    /// of shear, bending and torsion along the hull.
    fn longitudinal_csv(&self) -> Vec<u8> {
        let (m, r, u) = (self.mission, self.result, self.units);
        let mut lon = Csv::new(self.longitudinal_header());
        header(m, &mut lon);
        lon.comment(format!("combination rule: {}", m.combination.describe()));
        lon.comment("seaway = 1/return-period peak level; root-sum-square of two peak values is the paper's engineering rule, not a variance identity");
        lon.comment("dynamic_slam: the structural-dynamic slam part the rule combines (dynamic_slam_total, the modal shock-spectrum peaks, for `paper`; dynamic_slam_increment = sum (A_n - 1) static_n, which leaves out the quasi-static part the modes already contain, for `consistent`)");
        lon.comment("static_upper_side / static_lower_side: static load of the weight condition that is worst for that side; landing: deterministic cases (bow+stern, mid-section, either diagonal pair of corners)");
        lon.comment("*_envelope_governing_component: the component (static, quasi_static_slam, dynamic_slam, seaway) contributing most to the seaway-and-slam envelope; it says nothing of landing");
        lon.comment("design_*: the limit-load envelope to size to: per side the larger of the seaway-and-slam envelope and every landing case, *_governing_case naming which governs (seaway_and_slam or landing_<contact>; landing is a separate load case, never added to the seaway)");
        for l in sign_convention_lines() {
            lon.comment(l);
        }
        for (i, x) in r.stations_x_m.iter().enumerate() {
            let mut row = vec![num(out(*x, Dim::Length, u))];
            for kind in LON {
                self.longitudinal_cells(kind, i, &mut row);
            }
            lon.push(row);
        }
        lon.to_bytes()
    }

    /// envelopes_transverse.csv: static, seaway, envelopes and design envelope across the
    /// hull (no slam).
    fn transverse_csv(&self) -> Vec<u8> {
        let (m, r, u, lim) = (self.mission, self.result, self.units, self.limits);
        let mut header_t = vec![col("y", Dim::Length, u)];
        for kind in TRA {
            let (a, b) = side_names(kind);
            let n = kind.column_name();
            for part in ["static_upper_side", "static_lower_side", "seaway", a, b] {
                header_t.push(col(&format!("{n}_{part}"), kind.dim(), u));
            }
            header_t.push(col(&format!("{n}_design_{a}"), kind.dim(), u));
            header_t.push(col(&format!("{n}_design_{b}"), kind.dim(), u));
            header_t.push(format!("{n}_design_{a}_governing_case"));
            header_t.push(format!("{n}_design_{b}_governing_case"));
        }
        let mut tra = Csv::new(header_t);
        header(m, &mut tra);
        tra.comment("transverse loads: static +/- seaway (no slam)");
        tra.comment("static_upper_side / static_lower_side: static load of the weight condition that is worst for that side");
        tra.comment("design_*: per side the larger of the static-and-seaway envelope and every landing case, *_governing_case naming which governs (static_and_seaway or landing_<contact>)");
        for l in transverse_sign_convention_lines() {
            tra.comment(l);
        }
        for (j, y) in r.stations_y_m.iter().enumerate() {
            let mut row = vec![num(out(*y, Dim::Length, u))];
            for kind in TRA {
                let (e, de) = (&lim.envelopes[kind], &lim.design[kind]);
                for v in [
                    lim.static_upper[kind][j],
                    lim.static_lower[kind][j],
                    r.level(kind)[j],
                    e.upper[j],
                    e.lower[j],
                    de.upper[j],
                    de.lower[j],
                ] {
                    row.push(num(out(v, kind.dim(), u)));
                }
                row.push(design_case_name(de.upper_case[j], kind));
                row.push(design_case_name(de.lower_case[j], kind));
            }
            tra.push(row);
        }
        tra.to_bytes()
    }

    /// slam.csv: the long-term slam force curve of every hard point.
    fn slam_csv(&self) -> Vec<u8> {
        let (m, u, lim) = (self.mission, self.units, self.limits);
        let mut slam = Csv::new(vec![
            "point".into(),
            col("slam_force", Dim::Force, u),
            "occurrences_per_hour".into(),
            "roll_acceleration_rad_s2".into(),
            "roll_occurrences_per_hour".into(),
        ]);
        header(m, &mut slam);
        match &m.craft.slam {
            Some(s) => {
                slam.comment(describe_slam(s, m.craft.water_density_kg_m3, u));
            }
            None => {
                slam.comment("the craft file gives no slam force law: no slam loads");
            }
        }
        slam.comment("long-term rate of slams with peak force at or above each level (on-cushion conditions; clearance above the depressed water surface at the running attitude); roll_*: the same for the roll acceleration of slams at the point (Lavis & Bartholomew 1975 Figs. 8-9)");
        for p in &lim.points {
            for ((f, rate), (a, a_rate)) in p.curve(m, 40).into_iter().zip(p.roll_curve(m, 40)) {
                slam.push(vec![
                    p.name.clone(),
                    num(out(f, Dim::Force, u)),
                    num(rate),
                    num(a),
                    num(a_rate),
                ]);
            }
        }
        slam.to_bytes()
    }
}
