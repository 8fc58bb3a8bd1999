//! Slam statistics at a hard point: footprint averaging makes the relative velocity converge
//! in the frequency cut-off (DESIGN §6, trap 1), and slam-related bad input is refused.

use acv_loads::craft::Craft;
use acv_loads::dynamics::Model;
use acv_loads::environment::{Environment, GridSpec, SeaSpectrum};
use acv_loads::stats::{condition_moments, MotionChannel};

fn aalc() -> Craft {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/craft/aalc-150.yaml"
    ))
    .unwrap();
    acv_loads::read_craft("aalc-150.yaml", &text).unwrap()
}

/// rms relative velocity at the bow centre with the spectrum cut off at `cutoff` × ω_p.
fn sigma_dot(craft: &Craft, footprint: (f64, f64), cutoff: f64) -> f64 {
    let cfg = craft.configuration(0);
    let model = Model::new(&cfg);
    let sea = SeaSpectrum::pierson_moskowitz(1.2192).unwrap(); // Hs 4 ft
    let wp = sea.peak_omega_rad_s();
    let comps: Vec<_> = Environment::Sea(sea)
        .components(18.0, std::f64::consts::PI, &GridSpec::default())
        .unwrap()
        .into_iter()
        .filter(|c| c.abs_freq <= cutoff * wp)
        .collect();
    let h = &craft.hard_points[0];
    let (x, y) = cfg.to_cg_axes(h.x_from_aft_m, h.y_m);
    let ch = [MotionChannel::RelativeVelocity {
        x_m: x,
        y_m: y,
        footprint_m: footprint,
    }];
    condition_moments(&model, &comps, &ch, None).motions[0].rms()
}

#[test]
fn footprint_averaged_relative_velocity_converges_in_the_cut_off() {
    let craft = aalc();
    let h = &craft.hard_points[0];
    let fp = (h.footprint_length_m, h.footprint_width_m);
    let (a, b, c) = (
        sigma_dot(&craft, fp, 10.0),
        sigma_dot(&craft, fp, 20.0),
        sigma_dot(&craft, fp, 40.0),
    );
    // Averaged over the footprint the short waves cancel (sinc), so doubling the cut-off
    // from 20 to 40 ω_p moves σ' by well under 0.1 %.
    assert!((c - b).abs() < 1e-3 * c, "footprint σ' {a} {b} {c}");
    // At a point |H| → 1 and ω_e grows like ω²U/g: σ' keeps growing with the cut-off.
    let (pa, pb, pc) = (
        sigma_dot(&craft, (0.0, 0.0), 10.0),
        sigma_dot(&craft, (0.0, 0.0), 20.0),
        sigma_dot(&craft, (0.0, 0.0), 40.0),
    );
    assert!(
        pb > 1.05 * pa && pc > 1.05 * pb,
        "point σ' {pa} {pb} {pc} should not converge"
    );
}

#[test]
fn slam_inputs_that_make_no_sense_are_refused() {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/craft/aalc-150.yaml"
    ))
    .unwrap();
    let table = base.replace(
        "pressure_coefficient: { coefficient: 4.0, area: 128 }",
        "table: { velocity: [0, 5, 10], force: [0, 80000, 60000] }",
    );
    let e = acv_loads::read_craft("t.yaml", &table)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("not monotone") && e.starts_with("t.yaml:"),
        "{e}"
    );
    let negative = base.replace("pulse_duration: 0.09", "pulse_duration: -0.09");
    let e = acv_loads::read_craft("n.yaml", &negative)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("slam.pulse_duration") && e.contains("must be positive"),
        "{e}"
    );
    let ei = base.replace("ei: 1.57e10", "ei: -1.57e10");
    let e = acv_loads::read_craft("e.yaml", &ei)
        .unwrap_err()
        .to_string();
    assert!(e.contains("hull_beam.ei"), "{e}");
    let off = base.replace("{ name: bow centre, x: 82.2,", "{ name: bow centre, x: 90,");
    let e = acv_loads::read_craft("o.yaml", &off)
        .unwrap_err()
        .to_string();
    assert!(e.contains("off the hull"), "{e}");
}

#[test]
fn modal_damping_ratio_outside_zero_to_one_is_refused_at_its_line() {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/craft/aalc-150.yaml"
    ))
    .unwrap();
    let with = |zeta: &str| {
        base.replace(
            "  pulse_duration: 0.09",
            &format!("  pulse_duration: 0.09\n  modal_damping_ratio: {zeta}"),
        )
    };
    let line = base
        .lines()
        .position(|l| l.starts_with("  pulse_duration: 0.09"))
        .unwrap()
        + 2;
    for (zeta, message) in [
        ("-0.01", "must not be negative"),
        ("1", "must be below 1"),
        ("1.5", "must be below 1"),
        ("\"2 kn\"", ""),
    ] {
        let e = acv_loads::read_craft("z.yaml", &with(zeta))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with(&format!("z.yaml:{line}:"))
                && e.contains("slam.modal_damping_ratio")
                && e.contains(message),
            "ζ = {zeta}: {e}"
        );
    }
    // Non-finite numbers are refused by the YAML reader itself, still at the line.
    for zeta in [".nan", ".inf"] {
        let e = acv_loads::read_craft("z.yaml", &with(zeta))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(&format!("z.yaml:{line}:")), "ζ = {zeta}: {e}");
    }
    for zeta in ["0", "0.02", "0.999"] {
        let c = acv_loads::read_craft("z.yaml", &with(zeta)).unwrap();
        let expected: f64 = zeta.parse().unwrap();
        assert_eq!(c.slam.unwrap().modal_damping_ratio, expected);
    }
}
