//! A user transfer-function table for the hull-borne regime: fed the built-in floating-hull
//! model's own |H|, tabulated, the mission must give the same rms loads as the model itself
//! (up to the table's interpolation error).

use acv_loads::dynamics::{Encounter, Model};
use acv_loads::loads::{self, LoadKind, StationSpec, Stations};
use acv_loads::mission::{Mission, Regime};
use std::fmt::Write;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn mission_text(table: bool) -> String {
    let m = std::fs::read_to_string(format!("{ROOT}/missions/aalc.yaml")).unwrap();
    let mut m = m
        .replace(
            "stations: { along: 41, across: 21 }",
            "stations: { along: 11, across: 5 }",
        )
        .replace(
            "    heave_damping_ratio: 0.2\n",
            "    heave_damping_ratio: 0.2\n    TABLE\n",
        )
        // A table regime runs its headings as tabulated; the plain twin must do the same
        // for the conditions to pair up.
        .replace(
            "return_period: 50 h\n",
            "return_period: 50 h\nheadings_from_both_sides: false\n",
        );
    // One weight condition off cushion: a user table describes one loading.
    let off = m.find("  off_cushion_water:").unwrap();
    let w = m[off..]
        .find("weights: { heavy: 0.6, light: 0.4 }")
        .unwrap()
        + off;
    m.replace_range(
        w..w + "weights: { heavy: 0.6, light: 0.4 }".len(),
        "weights: { heavy: 1.0 }",
    );
    m.replace(
        "    TABLE\n",
        if table {
            "    transfer_functions: tf.csv\n"
        } else {
            ""
        },
    )
}

fn load(text: &str, table_csv: &str) -> Mission {
    let mut resolve = |rel: &str| -> Result<(String, String), String> {
        if rel == "tf.csv" {
            return Ok(("tf.csv".into(), table_csv.to_string()));
        }
        let p = format!("{ROOT}/missions/{rel}");
        std::fs::read_to_string(&p)
            .map(|t| (p, t))
            .map_err(|e| e.to_string())
    };
    Mission::from_yaml("m.yaml", text, &mut resolve).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn table_of_the_floating_model_reproduces_the_floating_model() {
    let plain = load(&mission_text(false), "");
    // Tabulate the floating model (SI units in the table) at the mission's stations.
    let conds: Vec<_> = plain
        .conditions()
        .into_iter()
        .filter(|c| c.regime == Regime::OffCushionWater)
        .collect();
    let cfg = plain.configuration(&conds[0]);
    let model = Model::new(&cfg);
    let (xs, ys) = plain.station_lists();
    let st = Stations::new(
        &cfg,
        &StationSpec::List {
            x_from_aft_m: xs.clone(),
            y_m: ys.clone(),
        },
    )
    .unwrap();
    let mut csv =
        String::from("heading_deg,speed_m_s,omega_rad_s,load,station_m,amplitude,amplitude_unit\n");
    let mut seen = Vec::new();
    for c in &conds {
        let key = (
            c.heading_deg.round() as i64,
            (c.speed_mps * 1e6).round() as i64,
        );
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let chi = c.heading_deg.to_radians();
        for i in 0..2000 {
            let omega = 0.05 * (3000.0f64).powf(i as f64 / 1999.0);
            let k = omega * omega / 9.80665;
            let e = Encounter {
                kx_rad_per_m: k * chi.cos(),
                ky_rad_per_m: k * chi.sin(),
                omega_e_rad_s: omega - k * c.speed_mps * chi.cos(),
            };
            let tf = loads::transfer_functions(&model, &model.solve(e).unwrap(), &st);
            for kind in LoadKind::ALL {
                let (unit, coords) = if kind.is_transverse() {
                    ("", &ys)
                } else {
                    ("", &xs)
                };
                let _ = unit;
                let u = if matches!(kind, LoadKind::Shear | LoadKind::TransverseShear) {
                    "n_m"
                } else {
                    "nm_m"
                };
                for (h, x) in tf.get(kind).iter().zip(coords) {
                    let _ = writeln!(
                        csv,
                        "{},{},{omega},{},{x},{},{u}",
                        c.heading_deg,
                        c.speed_mps,
                        kind.name(),
                        h.norm()
                    );
                }
            }
        }
    }
    let tabled = load(&mission_text(true), &csv);
    let a = plain.run(&|_, _| {}).unwrap();
    let b = tabled.run(&|_, _| {}).unwrap();
    let mut compared = 0;
    for (ca, cb) in a.conditions.iter().zip(&b.conditions) {
        assert_eq!(ca.condition, cb.condition);
        if ca.condition.regime != Regime::OffCushionWater {
            assert_eq!(
                ca.moments, cb.moments,
                "on-cushion conditions do not use the table"
            );
            continue;
        }
        let peak_of = |k: LoadKind| {
            ca.moments
                .load(k)
                .iter()
                .map(|m| m.rms())
                .fold(0.0, f64::max)
        };
        for kind in LoadKind::ALL {
            // Loads zero by symmetry (torsion in head seas) are round-off on both sides:
            // measure them against the largest load of the same kind of quantity.
            let same = LoadKind::ALL
                .iter()
                .filter(|k| k.dim() == kind.dim())
                .map(|k| peak_of(*k))
                .fold(0.0, f64::max);
            let peak = peak_of(kind).max(1e-6 * same);
            for (ma, mb) in ca.moments.load(kind).iter().zip(cb.moments.load(kind)) {
                // Linear interpolation of |H| on a 0.4 % log grid over the whole spectrum (to
                // 150 rad/s): the rms agrees to < 0.5 % of the peak. The mean frequency
                // weights the short waves by ω_e², where |H| oscillates with k·L faster than
                // a practical table resolves (k·L moves ~2 rad per step at 10 rad/s): up to
                // 1.2 % seen, held to 2 %. The design level depends on it only through
                // √(2 ln(f_e T)), ~0.04 × its relative error, checked below.
                assert!(
                    (ma.rms() - mb.rms()).abs() <= 5e-3 * peak,
                    "{kind:?} {} vs {}",
                    ma.rms(),
                    mb.rms()
                );
                if ma.rms() > 1e-3 * peak {
                    let (fa, fb) = (ma.mean_frequency_hz(), mb.mean_frequency_hz());
                    assert!((fa - fb).abs() <= 2e-2 * fa, "{kind:?} f_e {fa} vs {fb}");
                }
                compared += 1;
            }
        }
    }
    assert!(compared > 100);
    for kind in LoadKind::ALL {
        let same = LoadKind::ALL
            .iter()
            .filter(|k| k.dim() == kind.dim())
            .flat_map(|k| a.level(*k).iter().copied())
            .fold(0.0, f64::max);
        for (la, lb) in a.level(kind).iter().zip(b.level(kind)) {
            let scale = la.abs().max(1e-6 * same);
            assert!(
                (la - lb).abs() <= 2e-3 * scale,
                "{kind:?} level {la} vs {lb}"
            );
        }
    }
}

#[test]
fn a_table_on_cushion_or_missing_a_heading_is_refused() {
    let on = mission_text(false).replacen(
        "  on_cushion_water:\n",
        "  on_cushion_water:\n    transfer_functions: tf.csv\n",
        1,
    );
    let mut resolve = |rel: &str| -> Result<(String, String), String> {
        if rel == "tf.csv" {
            return Ok(("tf.csv".into(), "heading_deg,speed_kn,omega_rad_s,load,station_ft,amplitude,amplitude_unit\n180,5,1,bending,40,1,lbft_ft\n".into()));
        }
        let p = format!("{ROOT}/missions/{rel}");
        std::fs::read_to_string(&p)
            .map(|t| (p, t))
            .map_err(|e| e.to_string())
    };
    let e = Mission::from_yaml("m.yaml", &on, &mut resolve)
        .unwrap_err()
        .to_string();
    assert!(e.contains("off_cushion_water"), "{e}");
    let e = Mission::from_yaml("m.yaml", &mission_text(true), &mut resolve)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no `shear` rows at heading"), "{e}");
}

/// Regression (was: the nearest tabulated speed stood in silently, a 5 kn table for a 10 kn
/// condition): a condition whose speed the table does not hold (within 0.5 kn) stops the run
/// with the condition and the nearest tabulated speed named.
#[test]
fn a_table_without_the_condition_speed_is_refused() {
    let mut csv =
        String::from("heading_deg,speed_kn,omega_rad_s,load,station_ft,amplitude,amplitude_unit\n");
    for h in [0, 90, 135, 180] {
        for load in [
            "shear",
            "bending",
            "torsion",
            "transverse_shear",
            "transverse_bending",
        ] {
            let unit = if load.ends_with("shear") {
                "lb_ft"
            } else {
                "lbft_ft"
            };
            let stations: [f64; 2] = if load.starts_with("transverse") {
                [-21.0, 21.0]
            } else {
                [0.0, 82.2]
            };
            for omega in [1.0, 2.0] {
                for s in stations {
                    csv.push_str(&format!("{h},5,{omega},{load},{s},0,{unit}\n"));
                }
            }
        }
    }
    let m = load(&mission_text(true), &csv);
    let e = m.run(&|_, _| {}).unwrap_err().to_string();
    for n in [
        "off_cushion_water at 10.00 kn",
        "has no speed within 0.5 kn",
        "nearest: 5.000 kn",
    ] {
        assert!(e.contains(n), "`{e}` should mention `{n}`");
    }
}
