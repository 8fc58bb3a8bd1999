//! Report outputs of `acv-loads mission` and `compare` as a structural engineer reads them:
//! units in every key and column, sign conventions stated, no meaningless numbers. One
//! regression test per defect found in a review of the AALC and ASEV outputs.

use acv_loads::loads::LoadKind;
use acv_loads::mission::design::DesignLoads;
use acv_loads::mission::run::MissionResult;
use acv_loads::mission::Mission;
use acv_loads::report::compare::Comparison;
use acv_loads::report::mission::{design_case_name, MissionReport};
use acv_loads::units::UnitSystem;
use serde_json::Value;
use std::path::PathBuf;
use std::sync::OnceLock;

const FT: f64 = 0.3048;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A shipped mission with 11 × 5 stations instead of 41 × 21 (same conditions, cheaper).
fn small(file: &str) -> Mission {
    let base = root().join("missions");
    let t = std::fs::read_to_string(base.join(file)).unwrap();
    let from = "stations: { along: 41, across: 21 }";
    assert!(t.contains(from), "{file} no longer holds `{from}`");
    let t = t.replace(from, "stations: { along: 11, across: 5 }");
    let mut resolve = move |rel: &str| {
        let p = base.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| (p.display().to_string(), t))
            .map_err(|e| e.to_string())
    };
    Mission::from_yaml(file, &t, &mut resolve).unwrap()
}

/// The small AALC mission, run once and shared.
fn aalc() -> &'static (Mission, MissionResult) {
    static R: OnceLock<(Mission, MissionResult)> = OnceLock::new();
    R.get_or_init(|| {
        let m = small("aalc.yaml");
        let r = m.run(&|_, _| {}).unwrap();
        (m, r)
    })
}

/// The report of `m` as `acv-loads mission` builds it: design loads, then formatting. The
/// design loads live as long as the test (leaked: each test builds a handful).
fn report<'a>(m: &'a Mission, r: &'a MissionResult, u: UnitSystem) -> MissionReport<'a> {
    let d: &'a DesignLoads = Box::leak(Box::new(DesignLoads::compute(m, r).unwrap()));
    MissionReport::new(m, r, d, u)
}

fn file(rep: &MissionReport, name: &str) -> String {
    let files = rep.files();
    let (_, bytes) = files
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no {name}"));
    String::from_utf8(bytes.clone()).unwrap()
}

/// Header and rows of a CSV text (comment lines skipped).
fn table(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn comments(csv: &str) -> Vec<&str> {
    csv.lines().filter(|l| l.starts_with('#')).collect()
}

/// Every numeric leaf of a JSON value, with the key it sits under and its path.
fn numeric_leaves(v: &Value, key: &str, path: &str, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                numeric_leaves(x, k, &format!("{path}.{k}"), out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                numeric_leaves(x, key, &format!("{path}[{i}]"), out);
            }
        }
        Value::Number(_) => out.push((key.to_string(), path.to_string())),
        _ => {}
    }
}

/// Every key path of a JSON value (array elements as `[]`), for comparing shapes.
fn key_paths(v: &Value, path: &str, out: &mut std::collections::BTreeSet<String>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let p = format!("{path}.{k}");
                out.insert(p.clone());
                key_paths(x, &p, out);
            }
        }
        Value::Array(a) => {
            for x in a {
                key_paths(x, &format!("{path}[]"), out);
            }
        }
        _ => {}
    }
}

/// A quantity's value (`{"unit": …, "value": …}`), checking its unit.
fn value_in(q: &Value, unit: &str) -> f64 {
    assert_eq!(q["unit"], unit, "{q}");
    q["value"].as_f64().unwrap_or_else(|| panic!("{q}"))
}

/// summary.json gave numbers whose unit was only in a sibling `"unit"` key, or nowhere:
/// `torsion_from_design_slam` (lb·ft) sat beside `"unit": "lb"`, the footprint forces,
/// landing moments and the dominant condition's `hs` had no unit at all, and no peak said
/// where along the hull it was. Every dimensional number is now a quantity
/// `{"unit": …, "value": …}` of its own (keys that do not change with the unit system,
/// issue 8), and each peak has its station.
#[test]
fn summary_json_numbers_carry_units_and_peak_stations() {
    let (m, r) = aalc();
    let dimensionless = [
        "index",
        "condition",
        "conditions",
        "conditions_evaluated_at_speed_limit",
        "failed_frequencies",
        "probability",
        "cycles",
        "risk",
        "relative_rms_change_on_halving",
        "k_sigma_most_frequent_condition",
        "k_sigma_most_severe_condition",
        "conditions_where_the_linear_model_is_doubtful",
        "hull_borne_conditions_with_rms_relative_motion_above_quarter_draft",
        "landing_load_factor",
        "mode",
        "tau_over_period",
        "amplification",
        "modal_damping_ratio",
    ];
    for (u, units) in [
        (
            UnitSystem::Us,
            ["lb", "lb·ft", "ft", "kn", "deg", "s", "h", "1/h", "rad/s²"],
        ),
        (
            UnitSystem::Si,
            ["N", "N·m", "m", "kn", "deg", "s", "h", "1/h", "rad/s²"],
        ),
    ] {
        let v = report(m, r, u).summary_json();
        let mut leaves = Vec::new();
        numeric_leaves(&v, "", "", &mut leaves);
        assert!(leaves.len() > 100);
        for (k, path) in &leaves {
            if k == "value" {
                // The quantity object holding it.
                let mut q = &v;
                for part in path.trim_start_matches('.').split('.') {
                    let (name, index) = match part.split_once('[') {
                        Some((n, i)) => (n, i.trim_end_matches(']').parse::<usize>().ok()),
                        None => (part, None),
                    };
                    if name == "value" {
                        break;
                    }
                    q = &q[name];
                    if let Some(i) = index {
                        q = &q[i];
                    }
                }
                let unit = q["unit"].as_str().unwrap_or("");
                assert!(units.contains(&unit), "{u:?}: {path} has unit `{unit}`");
            } else {
                assert!(
                    dimensionless.contains(&k.as_str()),
                    "{u:?}: {path} has no unit"
                );
            }
        }
    }
    let rep = report(m, r, UnitSystem::Us);
    let v = rep.summary_json();
    // The design torsion of slams at the starboard bow point is F × 17 ft: the c.g. is on
    // the centreline in every weight condition, so the arm is the same in every term.
    let stbd = v["slam"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["point"] == "bow stbd")
        .unwrap();
    let f = value_in(&stbd["design_slam_force"], "lb");
    let t = value_in(&stbd["design_torsion_from_slam"], "lb·ft");
    assert!(
        f > 0.0 && (t - 17.0 * f).abs() < 1e-6 * t,
        "{t} vs 17 ft × {f}"
    );
    value_in(
        &stbd["footprint_sensitivity"]["design_slam_force_half_footprint"],
        "lb",
    );
    value_in(&v["landing"][0]["bending_at_mid"], "lb·ft");
    assert!(value_in(&v["landing"][2]["torsion_peak_abs"], "lb·ft") > 0.0);
    let dom = &v["seaway_limit_loads"]["bending"]["dominant_condition_at_design_level"];
    assert!(value_in(&dom["hs"], "ft") > 0.0);
    // Peaks and their stations agree with the envelope at that station.
    let (hog, sag) = rep.envelope(LoadKind::Bending);
    let b = &v["envelopes"]["bending"];
    let at = |key: &str| {
        assert_eq!(b[key]["axis"], "x");
        let x = value_in(&b[key], "ft") * FT;
        r.stations_x_m
            .iter()
            .position(|s| (s - x).abs() < 1e-9)
            .unwrap()
    };
    let to_lbft = 1.0 / (4.4482216152605 * FT);
    let peak = hog.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert!((value_in(&b["upper_peak"], "lb·ft") - peak * to_lbft).abs() < 1e-6 * peak.abs());
    assert_eq!(hog[at("upper_peak_at")], peak);
    let low = sag.iter().cloned().fold(f64::INFINITY, f64::min);
    assert_eq!(sag[at("lower_peak_at")], low);
    let s = &v["seaway_limit_loads"]["bending"];
    let lv = r.level(LoadKind::Bending);
    let x = value_in(&s["limit_level_peak_at"], "ft") * FT;
    let i = r
        .stations_x_m
        .iter()
        .position(|s| (s - x).abs() < 1e-9)
        .unwrap();
    assert_eq!(lv[i], lv.iter().cloned().fold(0.0, f64::max));
    let ts = &v["seaway_limit_loads"]["transverse_shear"]["limit_level_peak_at"];
    assert_eq!(ts["axis"], "y");
    value_in(ts, "ft");
    assert_eq!(
        v["envelopes"]["transverse_bending"]["upper_peak_at"]["axis"],
        "y"
    );
    // SI units.
    let si = report(m, r, UnitSystem::Si).summary_json();
    value_in(&si["slam"][0]["design_slam_force"], "N");
    value_in(&si["envelopes"]["bending"]["upper_at_mid"], "N·m");
    value_in(&si["envelopes"]["bending"]["upper_peak_at"], "m");
}

/// summary.json's keys do not change with `--units` (issue 8): the same key paths in US
/// and SI, only the `unit` strings and the values differ, the values by the unit factor.
#[test]
fn summary_json_keys_are_the_same_in_us_and_si() {
    let (m, r) = aalc();
    let us = report(m, r, UnitSystem::Us).summary_json();
    let si = report(m, r, UnitSystem::Si).summary_json();
    let (mut ku, mut ks) = (Default::default(), Default::default());
    key_paths(&us, "", &mut ku);
    key_paths(&si, "", &mut ks);
    assert!(ku.len() > 100, "{}", ku.len());
    assert_eq!(ku, ks);
    // The same numbers in other units: not two copies of one unit system.
    let (bu, bs) = (
        &us["envelopes"]["bending"]["upper_peak"],
        &si["envelopes"]["bending"]["upper_peak"],
    );
    let lbft_nm = 4.4482216152605 * FT;
    let (a, b) = (value_in(bu, "lb·ft"), value_in(bs, "N·m"));
    assert!(
        (a * lbft_nm - b).abs() <= 1e-12 * b.abs(),
        "{a} lb·ft vs {b} N·m"
    );
    assert_eq!(us["units"], "us");
    assert_eq!(si["units"], "si");
}

/// `k_sigma_most_frequent_condition` for torsion was 4.4e17: torsion vanishes by symmetry in
/// the most frequent (head-sea) condition, so σ was round-off and level/σ meaningless. It is
/// now `null` with the reason in `…_note`, and each Kσ names its condition.
#[test]
fn k_sigma_is_null_when_sigma_is_round_off() {
    let (m, r) = aalc();
    let v = report(m, r, UnitSystem::Us).summary_json();
    let t = &v["seaway_limit_loads"]["torsion"];
    assert!(
        t["k_sigma_most_frequent_condition"].is_null(),
        "{}",
        t["k_sigma_most_frequent_condition"]
    );
    let note = t["k_sigma_most_frequent_condition_note"].as_str().unwrap();
    assert!(note.contains("round-off"), "{note}");
    let c = &t["most_frequent_condition"];
    assert_eq!(
        c["heading"]["value"].as_f64(),
        Some(180.0),
        "head seas: {c}"
    );
    for key in ["index", "regime", "speed", "hs", "weight", "rms"] {
        assert!(!c[key].is_null(), "most_frequent_condition.{key}");
    }
    let pmax = r
        .conditions
        .iter()
        .map(|c| c.condition.probability)
        .fold(0.0, f64::max);
    let i = c["index"].as_u64().unwrap() as usize;
    assert_eq!(r.conditions[i].condition.probability, pmax);
    // Where σ is not round-off, Kσ is the library's, a plausible 2–100, and its note null.
    for kind in LoadKind::ALL {
        let s = &v["seaway_limit_loads"][kind.name()];
        let (kf, ks) = r.k_sigma(kind);
        for (which, lib) in [("most_frequent", kf), ("most_severe", ks)] {
            let k = &s[format!("k_sigma_{which}_condition")];
            let note = &s[format!("k_sigma_{which}_condition_note")];
            assert!(s[format!("{which}_condition")]["index"].is_u64());
            if let Some(k) = k.as_f64() {
                assert!(note.is_null());
                assert!(
                    (k - lib).abs() <= 1e-12 * lib,
                    "{kind:?} {which}: {k} vs {lib}"
                );
                assert!((2.0..100.0).contains(&k), "{kind:?} {which}: {k}");
            } else {
                assert!(note.is_string(), "{kind:?} {which}");
            }
        }
    }
    assert!(v["seaway_limit_loads"]["torsion"]["k_sigma_most_severe_condition"].is_number());
}

/// The slam law description (slam.csv comment, summary.json `slam_force_law`) printed
/// `A = 11.89158912 m²` in US outputs and left ρ_w out. It is now in the output unit system
/// (`A = 128 ft²`) and states ρ_w with its unit.
#[test]
fn slam_law_is_described_in_the_output_units() {
    let (m, r) = aalc();
    let us = report(m, r, UnitSystem::Us);
    let law = us.summary_json()["slam_force_law"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        law.contains("A = 128 ft²") && law.contains("ρ_w = 1.9905 slug/ft³"),
        "{law}"
    );
    assert!(!law.contains("m²"), "{law}");
    let csv = file(&us, "slam.csv");
    assert!(
        comments(&csv)
            .iter()
            .any(|l| l.contains("slam force law") && l.contains(&law)),
        "{csv}"
    );
    let si = report(m, r, UnitSystem::Si).summary_json()["slam_force_law"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        si.contains("A = 11.89158912 m²") && si.contains("kg/m³") && !si.contains("ft"),
        "{si}"
    );
    // A tabulated law: velocities and forces in the output units.
    let mut t = m.clone();
    t.craft.slam.as_mut().unwrap().law = Some(acv_loads::craft::SlamLaw::Table {
        velocity_mps: vec![0.0, 10.0 * FT],
        force_n: vec![0.0, 1000.0 * 4.4482216152605],
    });
    let law = report(&t, r, UnitSystem::Us).summary_json()["slam_force_law"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(law.contains("(10 ft/s, 1000 lb)"), "{law}");
}

/// exceedance_midsection.csv had one `level` column holding lb and lb·ft mixed (the unit in a
/// separate `level_unit` column). It is now wide: a unit-suffixed level column and a rate
/// column per load.
#[test]
fn exceedance_levels_have_one_unit_per_column() {
    let (m, r) = aalc();
    for (u, f, mo) in [(UnitSystem::Us, "lb", "lbft"), (UnitSystem::Si, "n", "nm")] {
        let csv = file(&report(m, r, u), "exceedance_midsection.csv");
        let (header, rows) = table(&csv);
        let want: Vec<String> = [
            ("shear", f),
            ("bending_moment", mo),
            ("torsion", mo),
            ("transverse_shear", f),
            ("transverse_bending_moment", mo),
        ]
        .iter()
        .flat_map(|(n, s)| {
            [
                format!("{n}_level_{s}"),
                format!("{n}_occurrences_per_hour"),
            ]
        })
        .collect();
        assert_eq!(header, want);
        assert_eq!(rows.len(), 61);
        assert!(comments(&csv)
            .iter()
            .any(|l| l.contains("mid-section station x =")));
        // The bending columns are the library's curve at the mid-section, in lb·ft / N·m.
        let curve = r.exceedance_curve(LoadKind::Bending, r.mid_index, 61);
        let scale = match u {
            UnitSystem::Us => 1.0 / (4.4482216152605 * FT),
            UnitSystem::Si => 1.0,
        };
        for (row, (l, rate)) in rows.iter().zip(&curve) {
            let lv: f64 = row[2].parse().unwrap();
            let rv: f64 = row[3].parse().unwrap();
            assert!((lv - l * scale).abs() <= 1e-9 * (l * scale).abs().max(1.0));
            assert!((rv - rate).abs() <= 1e-9 * rate.abs().max(1e-300));
        }
    }
}

/// envelopes_transverse.csv and seaway_limit_transverse.csv lacked the axes and sign-convention
/// comment lines the longitudinal files have and the docs promise, and nothing defined hog and
/// sag for transverse bending. Both now state them.
#[test]
fn transverse_files_state_axes_and_signs() {
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    for name in ["envelopes_transverse.csv", "seaway_limit_transverse.csv"] {
        let csv = file(&rep, name);
        let c = comments(&csv);
        let has = |needle: &str| c.iter().any(|l| l.contains(needle));
        assert!(has("axes: x forward, y starboard, z down"), "{name}");
        assert!(has("transverse shear: net downward force"), "{name}");
        assert!(
            has("transverse bending") && has("positive = hogging across the beam"),
            "{name}"
        );
        assert!(has("sags, negative"), "{name}");
    }
    for name in [
        "envelopes_longitudinal.csv",
        "seaway_limit_longitudinal.csv",
    ] {
        let csv = file(&rep, name);
        assert!(comments(&csv)
            .iter()
            .any(|l| l.contains("bending: positive = hogging")));
    }
}

/// The console summary printed "static 237455" for bending: the hog-side static of one
/// weight condition, while the sag envelope used the other's. It now prints both static
/// sides, each with the weight condition it comes from, and the peak of each envelope with
/// its station, not only the mid-section value.
#[test]
fn console_summary_names_both_static_sides_and_envelope_peaks() {
    use acv_loads::dynamics::Model;
    use acv_loads::loads::{static_loads, StationSpec, Stations};
    use acv_loads::report::tables::fmt_sig;
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let text = rep.summary_text();
    let line = |start: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(start))
            .unwrap_or_else(|| panic!("no `{start}` line in\n{text}"))
            .to_string()
    };
    // Static bending at mid-section per weight condition, computed here.
    let spec = StationSpec::List {
        x_from_aft_m: r.stations_x_m.clone(),
        y_m: r.stations_y_m.clone(),
    };
    let statics: Vec<(String, f64)> = m
        .craft
        .configurations()
        .iter()
        .zip(&m.craft.conditions)
        .map(|(cfg, name)| {
            let st = Stations::new(cfg, &spec).unwrap();
            let s = static_loads(&Model::new(cfg), &st).unwrap();
            (name.clone(), s.bending_nm[r.mid_index].re)
        })
        .collect();
    let hog = statics.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let sag = statics.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert_ne!(
        hog.0, sag.0,
        "the AALC's two sides come from different weights"
    );
    let lbft = 1.0 / (4.4482216152605 * FT);
    let b = line("bending at mid-section");
    for (side, (w, v)) in [("hog", hog), ("sag", sag)] {
        let want = format!("{} lb·ft ({w}) on the {side} side", fmt_sig(v * lbft));
        assert!(b.contains(&want), "`{want}` not in {b}");
    }
    // The peak lines follow each load's line.
    let lines: Vec<&str> = text.lines().collect();
    let k = lines
        .iter()
        .position(|l| l.contains("bending at mid-section"))
        .unwrap();
    let (up, lo) = rep.envelope(LoadKind::Bending);
    let iu = (0..up.len()).fold(0, |a, i| if up[i] > up[a] { i } else { a });
    let want = format!(
        "peaks along the hull: hog {} lb·ft at x = {} ft, sag ",
        fmt_sig(up[iu] * lbft),
        fmt_sig(r.stations_x_m[iu] / FT)
    );
    assert!(
        lines[k + 1].contains(&want),
        "`{want}` not in {}",
        lines[k + 1]
    );
    let il = (0..lo.len()).fold(0, |a, i| if lo[i] < lo[a] { i } else { a });
    assert!(lines[k + 1].ends_with(&format!(
        "sag {} lb·ft at x = {} ft",
        fmt_sig(lo[il] * lbft),
        fmt_sig(r.stations_x_m[il] / FT)
    )));
    // Torsion of the symmetric craft: static zero by symmetry, the same in every weight.
    let t = line("torsion at mid-section");
    assert!(
        t.contains("static 0 lb·ft (all weights) on the positive side"),
        "{t}"
    );
    assert!(line("transverse_bending at centreline y = 0 ft").contains("on the sag side"));
    assert!(text.contains("peaks across the hull: hog"));
    assert!(!text.contains("e-1"), "round-off printed:\n{text}");
}

/// The console summary never printed the frequency-grid check, so a check on the dominant
/// condition that failed to converge (`grid_check` Err) went unseen. It now prints the
/// result, and a warning when it failed.
#[test]
fn console_summary_warns_when_the_grid_check_fails() {
    let (m, r) = aalc();
    let text = report(m, r, UnitSystem::Us).summary_text();
    let (d, ok) = r.grid_check.as_ref().unwrap();
    assert!(ok.is_ok());
    assert!(
        text.contains(&format!("frequency-grid check on condition {d} ")),
        "{text}"
    );
    let warns = |rep: &MissionReport| rep.warnings().join("\n");
    assert!(!warns(&report(m, r, UnitSystem::Us)).contains("the frequency-grid check"));
    let mut bad = r.clone();
    let failure = acv_loads::Error::NotConverged(acv_loads::error::NotConverged {
        relative_change: 0.0123,
        tolerance: 0.001,
    });
    let cause = failure.to_string();
    bad.grid_check = Some((*d, Err(std::sync::Arc::new(failure))));
    // The warning is apart from the results (printed on standard error).
    let rep = report(m, &bad, UnitSystem::Us);
    assert!(!rep.summary_text().contains("did not converge"));
    let text = warns(&rep);
    let w = text
        .lines()
        .find(|l| l.starts_with("the frequency-grid check"))
        .unwrap_or_else(|| panic!("no warning in\n{text}"));
    assert!(w.contains("did not converge") && w.contains(&cause), "{w}");
}

/// The console summary said nothing when the model could not be solved at some frequencies
/// (`failed_abs_freq`, left out of the sums). It now warns, with the counts.
#[test]
fn console_summary_warns_about_failed_frequencies() {
    let (m, r) = aalc();
    let text = report(m, r, UnitSystem::Us).summary_text();
    assert!(!text.contains("could not be solved"), "{text}");
    let mut bad = r.clone();
    bad.conditions[3].moments.failed_abs_freq.extend([0.5, 0.7]);
    bad.conditions[9].moments.failed_abs_freq.push(1.1);
    let text = report(m, &bad, UnitSystem::Us).warnings().join("\n");
    assert!(
        text.contains("the model could not be solved at 3 frequencies in 2 conditions"),
        "{text}"
    );
}

/// A craft with a slam law but no `hull_beam` silently had no structural-dynamic slam. The
/// summary now notes that the dynamic slam part is omitted and why.
#[test]
fn console_summary_notes_omitted_dynamic_slam() {
    let (m, r) = aalc();
    let needle = "no `hull_beam`: the structural-dynamic slam part is omitted";
    assert!(!report(m, r, UnitSystem::Us).summary_text().contains(needle));
    let mut bare = m.clone();
    bare.craft.hull_beam = None;
    let rep = report(&bare, r, UnitSystem::Us);
    let text = rep.summary_text();
    assert!(text.contains(needle), "{text}");
    assert!(rep.limits.sd.is_none());
    // No slam law: nothing to omit, no note.
    let mut none = bare.clone();
    none.craft.slam = None;
    assert!(!report(&none, r, UnitSystem::Us)
        .summary_text()
        .contains(needle));
}

/// compare printed "NaN" as the ratio when the second mission's value was 0 (a mission
/// without slam). The text now prints "∞" for x/0 (x ≠ 0) and "—" for 0/0, and compare.csv
/// leaves the ratio cell empty.
#[test]
fn compare_ratio_against_zero_is_not_nan() {
    let (m, r) = aalc();
    let mut calm = m.clone();
    calm.name = "noslam".into();
    calm.craft.slam = None;
    let with = report(m, r, UnitSystem::Us);
    let without = report(&calm, r, UnitSystem::Us);
    let row = |text: &str, label: &str| {
        text.lines()
            .find(|l| l.contains(label))
            .unwrap_or_else(|| panic!("no {label} in\n{text}"))
            .to_string()
    };
    let text = Comparison::new(&with, &without).table();
    assert!(!text.contains("NaN"), "{text}");
    for label in [
        "mid bending: quasi-static slam",
        "mid bending: dynamic slam",
    ] {
        assert!(
            row(&text, label).trim_end().ends_with(" ∞"),
            "{}",
            row(&text, label)
        );
    }
    assert!(row(&text, "mid bending: seaway")
        .trim_end()
        .ends_with(" 1.00"));
    let same = Comparison::new(&without, &without).table();
    assert!(!same.contains("NaN"), "{same}");
    assert!(row(&same, "mid bending: quasi-static slam")
        .trim_end()
        .ends_with(" —"));
    assert_eq!(Comparison::ratio_text(-2.0, 0.0), "−∞");
    assert_eq!(Comparison::ratio_text(3.0, 2.0), "1.50");
    // compare.csv: the ratio cell is empty, the others parse.
    let files = Comparison::new(&with, &without).files();
    let csv = String::from_utf8(
        files
            .iter()
            .find(|f| f.0 == "compare.csv")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    let (header, rows) = table(&csv);
    assert_eq!(
        header,
        [
            "quantity",
            "first_aalc_lbft",
            "second_noslam_lbft",
            "ratio_first_over_second"
        ]
    );
    let cell = |key: &str| rows.iter().find(|r| r[0] == key).unwrap()[3].clone();
    assert_eq!(cell("mid_bending_quasi_static_slam"), "");
    assert_eq!(cell("mid_bending_dynamic_slam"), "");
    assert_eq!(cell("mid_bending_seaway"), "1");
    assert!(rows.iter().all(|r| r[1].parse::<f64>().is_ok()));
}

/// SVG axis ticks fell at non-round values (9.958e6, −4.505e6: the data range in quarters)
/// and 0 was not labelled; the legend said upper/lower and no line gave the sign
/// convention. Ticks are now nice (1, 2, 2.5, 5 × 10^k steps) and include 0, the legend says
/// hog/sag or positive/negative as the CSVs do, and a caption states the convention.
#[test]
fn svg_ticks_are_nice_and_include_zero() {
    use acv_loads::report::plot::{nice_step, nice_ticks, tick_label};
    for target in [5, 6] {
        assert_eq!(
            nice_ticks(-1.174e7, 9.958e6, target),
            vec![-1.0e7, -5.0e6, 0.0, 5.0e6]
        );
    }
    assert_eq!(nice_ticks(0.0, 82.2, 6), vec![0.0, 20.0, 40.0, 60.0, 80.0]);
    assert_eq!(nice_step(1.0, 6), 0.2);
    assert_eq!(nice_step(14.0, 6), 2.5);
    assert_eq!(nice_step(-3.0e-3, 3), 1.0e-3);
    let labels: Vec<String> = nice_ticks(0.0, 1.0, 6)
        .iter()
        .map(|v| tick_label(*v, 0.2))
        .collect();
    assert_eq!(labels, ["0", "0.2", "0.4", "0.6", "0.8", "1"]);
    assert_eq!(tick_label(-1.5e7, 2.5e6), "-1.5e7");
    assert_eq!(tick_label(7.5e6, 2.5e6), "7.5e6");
    assert_eq!(tick_label(0.25, 0.25), "0.25");
    assert_eq!(nice_step(f64::NAN, 6), 1.0);
    assert!(nice_ticks(0.0, f64::NAN, 6).is_empty());

    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    for (name, a, b) in [
        ("envelope_bending.svg", "hog", "sag"),
        ("envelope_torsion.svg", "positive", "negative"),
    ] {
        let svg = file(&rep, name);
        assert_eq!(svg, file(&rep, name), "deterministic");
        // Load-axis labels: every one a whole multiple of one nice step, 0 among them.
        let ys: Vec<f64> = svg
            .lines()
            .filter(|l| l.contains(r#"class="tick y""#))
            .map(|l| {
                let t = &l[l.find('>').unwrap() + 1..l.rfind("</text>").unwrap()];
                t.parse::<f64>().unwrap_or_else(|_| panic!("{t}"))
            })
            .collect();
        assert!(ys.len() >= 3 && ys.contains(&0.0), "{name}: {ys:?}");
        let step = ys[1] - ys[0];
        let mant = step / 10f64.powi(step.log10().floor() as i32);
        assert!(
            [1.0, 2.0, 2.5, 5.0].iter().any(|m| (m - mant).abs() < 1e-9),
            "{name}: step {step}"
        );
        for y in &ys {
            assert!(
                ((y / step) - (y / step).round()).abs() < 1e-9,
                "{name}: {y}"
            );
        }
        assert!(svg.contains(&format!(">{a} envelope<")), "{name}");
        assert!(svg.contains(&format!(">{b} envelope<")), "{name}");
        assert!(svg.contains(&format!(">static, {a} side<")), "{name}");
        assert!(!svg.contains(">upper<") && !svg.contains(">lower<"));
        assert!(svg.contains("sign convention: "), "{name}");
    }
    assert!(file(&rep, "envelope_bending.svg").contains("bending positive = hogging"));
    let other = report(m, r, UnitSystem::Us);
    let cmp = Comparison::new(&rep, &other).files();
    let svg = String::from_utf8(
        cmp.iter()
            .find(|f| f.0 == "compare_bending.svg")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    assert!(svg.contains(">aalc hog<") && svg.contains(">aalc sag<") && svg.contains(">0.6<"));
}

/// The `seaway_levels` choice is named wherever its levels appear: summary.json (with the
/// condition and Kσ behind each load), the CSV headers and the console summary.
#[test]
fn the_seaway_level_option_is_named_in_the_outputs() {
    let (m, r) = aalc();
    let full = report(m, r, UnitSystem::Us);
    assert_eq!(full.summary_json()["seaway_levels"], "full");
    assert!(full.summary_json()["k_sigma_scaling"]["bending"].is_null());
    assert!(file(&full, "envelopes_longitudinal.csv").contains("seaway levels: full long-term sum"));
    assert!(!full.summary_text().contains("Kσ shortcut"));

    let mut ms = m.clone();
    ms.seaway_levels = acv_loads::mission::run::SeawayLevels::KSigmaMostSevere;
    let rs = ms.run(&|_, _| {}).unwrap();
    let short = report(&ms, &rs, UnitSystem::Us);
    let v = short.summary_json();
    assert_eq!(v["seaway_levels"], "k_sigma_most_severe");
    let s = &v["k_sigma_scaling"]["bending"];
    let (c, k) = (
        s["condition"].as_u64().unwrap() as usize,
        s["k_sigma"].as_f64().unwrap(),
    );
    // Kσ × σ of the named condition at mid-section is the mid-section level.
    let sigma = rs.conditions[c].moments.load(LoadKind::Bending)[rs.mid_index].rms();
    let level = rs.level(LoadKind::Bending)[rs.mid_index];
    assert!(
        (k * sigma - level).abs() <= 1e-12 * level,
        "{k} × {sigma} vs {level}"
    );
    assert!(
        file(&short, "envelopes_longitudinal.csv").contains("seaway levels: k_sigma_most_severe")
    );
    assert!(short
        .summary_text()
        .contains("Kσ shortcut `k_sigma_most_severe`"));
}

/// The hull-borne linear-validity warning counts the off-cushion conditions whose rms
/// relative motion at the point exceeds a quarter of the mean draft W/(ρ_w g A), the draft
/// worked out here from the craft's particulars.
#[test]
fn hull_borne_conditions_beyond_the_draft_are_counted_and_warned() {
    use acv_loads::mission::run::hard_point_channel_index;
    use acv_loads::mission::Regime;
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let (is, _) = hard_point_channel_index(0, 0);
    let area = m.craft.length_m * m.craft.beam_m;
    let expect: Vec<usize> = (0..r.conditions.len())
        .filter(|&i| {
            let c = &r.conditions[i];
            let draft =
                m.craft.total_mass_kg(c.condition.weight) / (m.craft.water_density_kg_m3 * area);
            c.condition.regime == Regime::OffCushionWater
                && c.condition.probability > 0.0
                && 4.0 * c.moments.motions[is].rms() > draft
        })
        .collect();
    assert!(!expect.is_empty());
    assert_eq!(rep.limits.points[0].hull_borne_doubtful_conditions, expect);
    let off = r
        .conditions
        .iter()
        .filter(|c| c.condition.regime == Regime::OffCushionWater)
        .count();
    let line = format!(
        "hull-borne, at {} the rms relative motion exceeds a quarter of the mean draft in {} of {off} off-cushion conditions",
        m.craft.hard_points[0].name,
        expect.len()
    );
    assert!(
        rep.warnings().iter().any(|w| w.starts_with(&line)),
        "{:?}",
        rep.warnings()
    );
    assert!(
        !rep.summary_text().contains(&line),
        "warnings are apart from the results"
    );
}

/// The design envelope is, per side and station, the larger of the seaway-and-slam envelope
/// and every landing case (recomputed here), names the case that governs, and is what the
/// `design_*` columns hold. Landing torsion has both signs (either diagonal). Cases equal to
/// round-off (1e-9 of the column's largest magnitude, `governing`) leave the seaway-and-slam
/// value in place: the exact maximum may then be a landing case larger by an ulp.
#[test]
fn design_envelope_is_the_larger_of_envelope_and_landing() {
    use acv_loads::mission::limit::DesignCase;
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Si);
    let lim = &rep.limits;
    let mut landing_governs = 0;
    for kind in LoadKind::ALL.iter() {
        let k = *kind;
        let (e, d) = (&lim.envelopes[k], &lim.design[k]);
        let column_peak = (0..e.upper.len())
            .flat_map(|i| {
                let land = lim.landing.iter().map(move |(_, v)| v[k][i]);
                [e.upper[i], e.lower[i]].into_iter().chain(land)
            })
            .fold(0.0, |m: f64, v| m.max(v.abs()));
        let tie = 1e-9 * column_peak;
        for i in 0..e.upper.len() {
            let land = lim.landing.iter().map(|(_, v)| v[k][i]);
            let hi = land.clone().fold(e.upper[i], f64::max);
            let lo = land.fold(e.lower[i], f64::min);
            let at = format!("{kind:?} station {i}");
            assert!(
                (d.upper[i] - hi).abs() <= tie,
                "{at}: {} vs {hi}",
                d.upper[i]
            );
            assert!(
                (d.lower[i] - lo).abs() <= tie,
                "{at}: {} vs {lo}",
                d.lower[i]
            );
            // The seaway-and-slam envelope governs exactly when it is the maximum to
            // round-off, and then its value is kept as it stands.
            let seaway_hi = e.upper[i] >= hi - tie;
            let seaway_lo = e.lower[i] <= lo + tie;
            assert_eq!(
                d.upper_case[i] == DesignCase::SeawayAndSlam,
                seaway_hi,
                "{at}"
            );
            assert_eq!(
                d.lower_case[i] == DesignCase::SeawayAndSlam,
                seaway_lo,
                "{at}"
            );
            if seaway_hi {
                assert_eq!(d.upper[i], e.upper[i], "{at}");
            }
            if seaway_lo {
                assert_eq!(d.lower[i], e.lower[i], "{at}");
            }
            landing_governs += (d.upper_case[i] != DesignCase::SeawayAndSlam) as usize;
        }
    }
    assert!(
        landing_governs > 0,
        "the AALC's landing governs somewhere (aft sag, torsion)"
    );
    let t = LoadKind::Torsion;
    let peak = |sign: f64| {
        lim.landing
            .iter()
            .flat_map(|(_, v)| v[t].iter().map(move |x| sign * x))
            .fold(0.0, f64::max)
    };
    assert!(peak(1.0) > 0.0 && (peak(1.0) - peak(-1.0)).abs() <= 1e-9 * peak(1.0));
    let (h, rows) = table(&file(&rep, "envelopes_longitudinal.csv"));
    let c = h
        .iter()
        .position(|c| c == "bending_moment_design_sag_nm")
        .unwrap();
    let b = LoadKind::Bending;
    for (i, row) in rows.iter().enumerate() {
        let v: f64 = row[c].parse().unwrap();
        assert!((v - lim.design[b].lower[i]).abs() <= 1e-8 * lim.design[b].lower[i].abs().max(1.0));
    }
}

/// The design envelopes are reachable from the library without `report` (issue 8): the
/// `DesignLoads` stage alone gives them, serialises them as SI data keyed by load, and they
/// are the numbers (and governing cases) the envelope CSVs write.
#[test]
fn design_loads_from_the_library_are_what_the_report_writes() {
    let (m, r) = aalc();
    let d = DesignLoads::compute(m, r).unwrap();
    let v = serde_json::to_value(&d).unwrap();
    let bending_sag = v["design"]["bending"]["lower"].as_array().unwrap();
    assert_eq!(bending_sag.len(), r.stations_x_m.len());
    assert_eq!(
        bending_sag[r.mid_index].as_f64().unwrap(),
        d.design[LoadKind::Bending].lower[r.mid_index]
    );
    let rep = MissionReport::new(m, r, &d, UnitSystem::Si);
    let close = |cell: &str, want: f64| {
        let got: f64 = cell.parse().unwrap();
        assert!(
            (got - want).abs() <= 1e-8 * want.abs().max(1.0),
            "{got} vs {want}"
        );
    };
    for (name, kinds) in [
        (
            "envelopes_longitudinal.csv",
            &[LoadKind::Shear, LoadKind::Bending, LoadKind::Torsion][..],
        ),
        (
            "envelopes_transverse.csv",
            &[LoadKind::TransverseShear, LoadKind::TransverseBending][..],
        ),
    ] {
        let (h, rows) = table(&file(&rep, name));
        let n = if kinds[0].is_transverse() {
            r.stations_y_m.len()
        } else {
            r.stations_x_m.len()
        };
        assert_eq!(rows.len(), n, "{name}");
        for &kind in kinds {
            let (a, b) = acv_loads::report::side_names(kind);
            let column = |what: &str, dim: bool| {
                let c = format!("{}_{what}", kind.column_name());
                let c = if dim {
                    acv_loads::report::col(&c, kind.dim(), UnitSystem::Si)
                } else {
                    c
                };
                h.iter()
                    .position(|x| *x == c)
                    .unwrap_or_else(|| panic!("no {c} in {name}"))
            };
            let (e, de) = (&d.envelopes[kind], &d.design[kind]);
            let cols = (
                column(a, true),
                column(b, true),
                column(&format!("design_{a}"), true),
                column(&format!("design_{b}"), true),
                column(&format!("design_{a}_governing_case"), false),
                column(&format!("design_{b}_governing_case"), false),
            );
            for (i, row) in rows.iter().enumerate() {
                close(&row[cols.0], e.upper[i]);
                close(&row[cols.1], e.lower[i]);
                close(&row[cols.2], de.upper[i]);
                close(&row[cols.3], de.lower[i]);
                assert_eq!(row[cols.4], design_case_name(de.upper_case[i], kind));
                assert_eq!(row[cols.5], design_case_name(de.lower_case[i], kind));
            }
        }
    }
}

// Regression (issue 9): `return_period: 1e-9 h` gave seaway levels of 0 with no word.
#[test]
fn return_period_shorter_than_the_response_period_is_reported() {
    let base = root().join("missions");
    let t = std::fs::read_to_string(base.join("asev.yaml")).unwrap();
    let t = t
        .replace(
            "stations: { along: 41, across: 21 }",
            "stations: { along: 11, across: 5 }",
        )
        .replacen("return_period: 50 h", "return_period: 1e-6 h", 1);
    assert!(
        t.contains("1e-6 h"),
        "asev.yaml no longer holds `return_period: 50 h`"
    );
    let mut resolve = move |rel: &str| {
        let p = base.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| (p.display().to_string(), t))
            .map_err(|e| e.to_string())
    };
    let m = Mission::from_yaml("asev.yaml", &t, &mut resolve).unwrap();
    let r = m.run(&|_, _| {}).unwrap();
    let zero = r.stations_below_return_rate(LoadKind::Bending, m.return_period_h);
    assert!(!zero.is_empty());
    for &i in &zero {
        assert_eq!(r.level(LoadKind::Bending)[i], 0.0);
    }
    let text = report(&m, &r, UnitSystem::Us).warnings().join("\n");
    assert!(
        text.contains("is 0 at") && text.contains("return period is shorter than the mean period"),
        "{text}"
    );
    // The shipped 50 h has no such station.
    let (m50, r50) = aalc();
    for kind in LoadKind::ALL {
        assert!(r50
            .stations_below_return_rate(kind, m50.return_period_h)
            .is_empty());
    }
}

// ---------------------------------------------------------------------------------------
// Plots and the HTML report (issue 17).

/// The `data-series` names of an SVG's series and of its legend entries, in order.
fn svg_series(svg: &str) -> (Vec<String>, Vec<String>) {
    let grab = |marker: &str| -> Vec<String> {
        svg.lines()
            .filter_map(|l| {
                let at = l.find(marker)? + marker.len();
                let rest = &l[at..];
                Some(rest[..rest.find('"')?].replace("&amp;", "&"))
            })
            .collect()
    };
    (
        grab(r#"<g class="series" data-series=""#),
        grab(r#"<g class="legend-entry" data-series=""#),
    )
}

/// The text of an SVG's axis title (`x` or `y`).
fn axis_label(svg: &str, axis: &str) -> String {
    let marker = format!(r#"class="axis-label {axis}""#);
    let l = svg.lines().find(|l| l.contains(&marker)).unwrap();
    l[l.find('>').unwrap() + 1..l.rfind("</text>").unwrap()].to_string()
}

/// The (x, y) pixel points of every polyline of series `name`.
fn polylines(svg: &str, name: &str) -> Vec<Vec<(f64, f64)>> {
    let start = svg
        .find(&format!(r#"<g class="series" data-series="{name}">"#))
        .unwrap_or_else(|| panic!("no series {name}"));
    let body = &svg[start..start + svg[start..].find("</g>").unwrap()];
    body.lines()
        .filter_map(|l| {
            let at = l.find(r#"points=""#)? + 8;
            let pts = &l[at..at + l[at..].find('"')?];
            Some(
                pts.split(' ')
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect(),
            )
        })
        .collect()
}

/// Every load has its plot, and each component, each landing case, both envelope sides and
/// the design envelope are series of their own with a legend entry; the axis titles carry
/// units; transverse plots say there is no slam instead of drawing zero slam lines.
#[test]
fn every_load_is_plotted_with_each_component_and_landing_case() {
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let names: Vec<String> = rep.files().into_iter().map(|f| f.0).collect();
    for kind in LoadKind::ALL {
        let name = format!("envelope_{}.svg", kind.name());
        assert!(names.contains(&name), "no {name}");
        let svg = file(&rep, &name);
        let (series, legend) = svg_series(&svg);
        let (a, b) = acv_loads::report::side_names(kind);
        let mut want = vec![
            "design envelope (size to)".to_string(),
            format!("static, {a} side"),
            format!("static, {b} side"),
            "seaway 1/50 h".into(),
            "landing bow and stern".into(),
            "landing mid section".into(),
            "landing diagonal corners".into(),
            "landing other diagonal corners".into(),
            format!("{a} envelope"),
            format!("{b} envelope"),
        ];
        if !kind.is_transverse() {
            want.push("quasi-static slam".into());
            want.push("dynamic slam (consistent)".into());
        } else {
            assert!(svg.contains("no slam across the beam"), "{name}");
            assert!(!series.iter().any(|s| s.contains("slam")), "{name}");
        }
        for w in &want {
            assert!(series.contains(w), "{name}: no series {w} in {series:?}");
            assert_eq!(
                legend.iter().filter(|l| *l == w).count(),
                1,
                "{name}: legend entry {w}"
            );
        }
        // The design envelope's two sides are two series, one legend entry.
        assert_eq!(series.len(), want.len() + 1, "{name}: {series:?}");
        let x = axis_label(&svg, "x");
        assert!(x.ends_with("(ft)"), "{name}: {x}");
        assert!(x.starts_with(if kind.is_transverse() { "y " } else { "x " }));
        let y = axis_label(&svg, "y");
        assert!(
            y.ends_with(&format!("({})", kind.dim().label(UnitSystem::Us))),
            "{name}: {y}"
        );
        // Each peak of the design envelope is annotated with what governs it.
        let notes = svg.matches(r#"<g class="note">"#).count();
        assert_eq!(notes, 2, "{name}");
        assert!(
            svg.contains(": seaway and slam<")
                || svg.contains(": landing ")
                || svg.contains(": static and seaway<")
        );
        // The legend sits right of the plot area, never over the data.
        let area = svg
            .lines()
            .find(|l| l.contains(r#"class="plot-area""#))
            .unwrap();
        let num_attr = |l: &str, k: &str| -> f64 {
            let at = l.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
            l[at..at + l[at..].find('"').unwrap()].parse().unwrap()
        };
        let right = num_attr(area, "x") + num_attr(area, "width");
        for l in svg
            .lines()
            .filter(|l| l.contains(r#"class="legend-entry""#))
        {
            assert!(num_attr(l, "x1") > right, "{name}: legend at {l}");
        }
        assert_eq!(svg, file(&rep, &name), "{name}: deterministic");
    }
    // Styles: no two legend entries of one plot look alike (colour and dash pattern).
    let svg = file(&rep, "envelope_bending.svg");
    let styles: Vec<String> = svg
        .lines()
        .filter(|l| l.contains(r#"class="legend-entry""#))
        .map(|l| {
            let s = &l[l.find("stroke=").unwrap()..l.find("/><text").unwrap()];
            s.replace(' ', "")
        })
        .collect();
    let mut unique = styles.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), styles.len(), "{styles:?}");
}

/// A point load makes shear and torsion jump: drawn as a vertical segment, not a ramp to
/// the next station. The bow slam at x = L: the shear envelope steps to 0 at the bow.
#[test]
fn a_jump_at_a_point_load_is_a_vertical_segment() {
    use acv_loads::report::figures::with_jumps;
    // Geometry alone: a load of slope 1 with a step of +10 at the station x = 2 and of −4
    // between stations (x = 4.5); point loads at both free ends (0 and 8).
    let xs: Vec<f64> = (0..=8).map(f64::from).collect();
    let vertical = |ys: &[f64]| -> Vec<(f64, f64, f64)> {
        with_jumps(&xs, ys, &[0.0, 2.0, 4.5, 8.0])
            .windows(2)
            .filter(|w| w[0].0 == w[1].0)
            .map(|w| (w[0].0, w[0].1, w[1].1))
            .collect()
    };
    // At the aft end from 0 to the station value, at x = 2 from the limit extrapolated from
    // stations 0 and 1 (3) to the station value, at 4.5 both limits extrapolated from their
    // own side (15.5 and 11.5), at the bow from the inside value to 0.
    let want = vec![
        (0.0, 0.0, 1.0),
        (2.0, 3.0, 13.0),
        (4.5, 15.5, 11.5),
        (8.0, 15.0, 0.0),
    ];
    assert_eq!(
        vertical(&[1.0, 2.0, 13.0, 14.0, 15.0, 12.0, 13.0, 14.0, 15.0]),
        want
    );
    // The bow force counted at the bow station (closure: 0 there): the inside limit is
    // extrapolated from the two stations before.
    assert_eq!(
        vertical(&[1.0, 2.0, 13.0, 14.0, 15.0, 12.0, 13.0, 14.0, 0.0]),
        want
    );

    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let svg = file(&rep, "envelope_shear.svg");
    let lines = polylines(&svg, "positive envelope");
    let pts = &lines[0];
    let (x_end, _) = *pts.last().unwrap();
    let jumps: Vec<_> = pts
        .windows(2)
        .filter(|w| w[0].0 == x_end && w[1].0 == x_end && (w[0].1 - w[1].1).abs() > 20.0)
        .collect();
    assert_eq!(
        jumps.len(),
        1,
        "no vertical segment at the bow: {:?}",
        &pts[pts.len() - 4..]
    );
    // It ends on the zero line (the free end).
    let zero = svg.lines().find(|l| l.contains(r#"class="zero""#)).unwrap();
    let y0: f64 = {
        let at = zero.find(" y1=\"").unwrap() + 5;
        zero[at..at + zero[at..].find('"').unwrap()]
            .parse()
            .unwrap()
    };
    assert!((pts.last().unwrap().1 - y0).abs() < 0.11);
    // Bending moment does not jump: no vertical segments.
    let svg = file(&rep, "envelope_bending.svg");
    for l in polylines(&svg, "hog envelope") {
        assert!(l.windows(2).all(|w| w[0].0 != w[1].0));
    }
}

/// The long-term figures (Lavis & Bartholomew (1975) Figs. 7–10): every load at mid-section,
/// every hard point, every mode; rates on a log axis with the design rate marked.
#[test]
fn long_term_figures_show_every_load_point_and_mode() {
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let ex = file(&rep, "exceedance_moments.svg");
    let (series, _) = svg_series(&ex);
    assert_eq!(series.len(), 3, "{series:?}");
    assert!(series[0].starts_with("bending at mid-section: "));
    assert!(series[2].starts_with("transverse bending at centreline: "));
    assert!(axis_label(&ex, "y").ends_with("(lb·ft)"));
    assert!(axis_label(&ex, "x").contains("(log)"));
    // Decade ticks, and the 1/50-h rate marked.
    for t in [">0.001<", ">0.01<", ">0.1<", ">1<", ">10<"] {
        assert!(ex.contains(t), "{t}");
    }
    assert!(ex.contains(">1/50 h<"));
    let (f, _) = svg_series(&file(&rep, "exceedance_forces.svg"));
    assert_eq!(f.len(), 2);

    let d = rep.limits;
    let (slam, _) = svg_series(&file(&rep, "slam_force.svg"));
    assert_eq!(slam.len(), d.points.len());
    for (s, p) in slam.iter().zip(&d.points) {
        assert!(
            s.starts_with(&format!("{}: ", p.name)) && s.ends_with(" lb"),
            "{s}"
        );
    }
    // Roll acceleration: every point whose slams roll the craft (with the simulated slam an
    // oblique wave rolls it at the centre too; with a force law only off-centre points do).
    let (roll, _) = svg_series(&file(&rep, "roll_acceleration.svg"));
    let off: Vec<_> = d
        .points
        .iter()
        .filter(|p| p.design_roll_acceleration_rad_s2 > 0.0)
        .collect();
    assert_eq!(roll.len(), off.len(), "{roll:?}");
    // The curve passes through the design roll acceleration at the design rate.
    for p in off {
        let scaled: Vec<_> = p
            .terms
            .iter()
            .zip(&p.roll_laws)
            .map(|(t, (law, scale))| acv_loads::slam::rate::LawTerm {
                term: *t,
                law,
                scale: *scale,
            })
            .collect();
        let rate = acv_loads::slam::rate::level_rate_per_hour(
            &scaled,
            m.craft.water_density_kg_m3,
            p.design_roll_acceleration_rad_s2,
        );
        assert!((rate * 50.0 - 1.0).abs() < 1e-6, "{}: {rate}", p.name);
        let c = p.roll_curve(m, 20);
        assert!(c.windows(2).all(|w| w[1].1 <= w[0].1), "decreasing");
    }

    let shock = file(&rep, "shock_spectrum.svg");
    let sd = d.sd.as_ref().unwrap();
    let modes = sd.bending_modes.len() + sd.torsion_modes.len();
    assert_eq!(shock.matches(r#"<g class="ref">"#).count(), modes);
    assert_eq!(shock.matches(r#"<g class="note">"#).count(), modes);
    assert!(shock.contains(">B1<") && shock.contains(">T1<"));
    // The spectrum itself: A(0.81) ≈ 1.768 is its peak, A never above 2.
    let (s, _) = svg_series(&shock);
    assert_eq!(s[0], "half-sine, undamped");
}

/// The condition map: per regime and cell its share of operating time and of the rate at
/// the design level; the shares add to 1 over all regimes, each cell's probability is the
/// sum over its conditions, and the map's cells are those of conditions.csv.
#[test]
fn condition_map_shares_add_up_and_are_plotted_per_regime() {
    use acv_loads::mission::condition_map::condition_map;
    let (m, r) = aalc();
    for kind in [
        LoadKind::Bending,
        LoadKind::Torsion,
        LoadKind::TransverseBending,
    ] {
        let map = condition_map(m, r, kind);
        let cells = map.regimes.iter().flat_map(|g| &g.cells);
        let (p, share): (f64, f64) =
            cells.fold((0.0, 0.0), |a, c| (a.0 + c.probability, a.1 + c.rate_share));
        let p_all: f64 = r.conditions.iter().map(|c| c.condition.probability).sum();
        assert!((p - p_all).abs() < 1e-12, "{kind:?}: {p} vs {p_all}");
        assert!((share - 1.0).abs() < 1e-9, "{kind:?}: {share}");
        // Independent sum: the rate of the cell's conditions at the level over the total.
        let terms = r.terms(kind, map.station);
        let total: f64 = terms.iter().map(|t| t.rate_per_s(map.level)).sum();
        let first: f64 = r
            .conditions
            .iter()
            .zip(&terms)
            .filter(|(c, _)| c.condition.regime_index == 0 && c.condition.cell == Some(0))
            .map(|(_, t)| t.rate_per_s(map.level))
            .sum();
        assert!((map.regimes[0].cells[0].rate_share - first / total).abs() < 1e-12);
    }
    let rep = report(m, r, UnitSystem::Us);
    for reg in &m.regimes {
        let svg = file(&rep, &format!("condition_map_{}.svg", reg.regime.name()));
        assert_eq!(svg.matches(r#"<g class="panel""#).count(), 3);
        assert!(svg.contains("share of operating time"));
        assert!(svg.contains("share of the 1/50 h mid-section bending"));
        assert!(axis_label(&svg, "x").contains("(kn)") && axis_label(&svg, "y").contains("(ft)"));
    }
}

/// report.html: one self-contained file — every figure inline, no script, no resource from
/// the network, the summary, warnings, design values with units and the inputs with hashes.
#[test]
fn html_report_is_self_contained_and_complete() {
    use acv_loads::report::html::{InputRecord, RunRecord};
    let (m, r) = aalc();
    let rep = report(m, r, UnitSystem::Us);
    let run = RunRecord {
        version: "9.9".into(),
        command: "acv-loads mission missions/aalc.yaml".into(),
        inputs: vec![InputRecord {
            path: "missions/aalc.yaml".into(),
            sha256: "ab".repeat(32),
        }],
    };
    let html = String::from_utf8(rep.html(&run)).unwrap();
    assert_eq!(
        html,
        String::from_utf8(rep.html(&run)).unwrap(),
        "byte-stable"
    );
    assert!(html.starts_with("<!DOCTYPE html>"));
    let figures: Vec<String> = rep
        .files()
        .into_iter()
        .filter(|f| f.0.ends_with(".svg"))
        .map(|f| String::from_utf8(f.1).unwrap())
        .collect();
    assert!(figures.len() >= 12);
    assert_eq!(html.matches("<svg ").count(), figures.len());
    for svg in &figures {
        assert!(html.contains(svg.as_str()), "a figure is missing");
    }
    assert!(!html.contains("<script"));
    assert!(!html.contains("<img") && !html.contains("<link"));
    let without_ns = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(!without_ns.contains("http://") && !without_ns.contains("https://"));
    assert!(html.contains(&format!(
        "<pre>{}",
        rep.summary_text().lines().next().unwrap()
    )));
    assert!(
        html.contains("<tr data-provenance><td><code>missions/aalc.yaml</code></td><td><code>abab")
    );
    assert!(html.contains("<tr data-provenance><th>command</th>"));
    assert!(html.contains("id=\"warnings\""));
    // Design values with units, one row per load.
    for kind in LoadKind::ALL {
        assert!(html.contains(&format!("<tr><td>{} (", kind.name().replace('_', " "))));
    }
    assert!(html.contains("<td>lb·ft</td>") && html.contains("design slam force (lb)"));
}

/// `compare`: every load with design and landing lines, and the ratio along the hull.
#[test]
fn compare_plots_every_load_with_design_and_landing_lines() {
    let (m, r) = aalc();
    let a = report(m, r, UnitSystem::Us);
    let b = report(m, r, UnitSystem::Us);
    let files = Comparison::new(&a, &b).files();
    let get = |n: &str| {
        String::from_utf8(
            files
                .iter()
                .find(|f| f.0 == n)
                .unwrap_or_else(|| panic!("no {n}"))
                .1
                .clone(),
        )
        .unwrap()
    };
    for kind in LoadKind::ALL {
        let svg = get(&format!("compare_{}.svg", kind.name()));
        let (_, legend) = svg_series(&svg);
        for w in ["aalc design (size to)", "aalc landing, largest case"] {
            assert!(legend.iter().any(|l| l == w), "{kind:?}: {legend:?}");
        }
        assert!(axis_label(&svg, "x").starts_with(if kind.is_transverse() {
            "y / B"
        } else {
            "x / L"
        }));
    }
    // A mission against itself: the ratio is 1 wherever it is drawn.
    let ratio = get("compare_ratio.svg");
    let (series, _) = svg_series(&ratio);
    assert_eq!(series, ["shear design", "bending design", "torsion design"]);
    let one = ratio
        .lines()
        .find(|l| l.contains(r#"<g class="ref">"#))
        .unwrap();
    let at = one.find(" y1=\"").unwrap() + 5;
    let y1: f64 = one[at..at + one[at..].find('"').unwrap()].parse().unwrap();
    for s in &series {
        for l in polylines(&ratio, s) {
            assert!(l.iter().all(|p| (p.1 - y1).abs() < 0.11), "{s}");
        }
    }
}
