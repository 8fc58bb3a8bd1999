//! Hard bounds on the physical craft inputs (docs/input-format.md §1.5): one regression test
//! per bound, each named after the case it refuses. Every case edits one value of the AALC
//! craft file and expects the refusal at that value's line, naming the field.

fn refusal(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/craft/aalc-150.yaml"
    ))
    .unwrap();
    assert!(text.contains(from), "the AALC file has no `{from}`");
    let edited = text.replacen(from, to, 1);
    match acv_loads::read_craft("bounds.yaml", &edited) {
        Ok(_) => panic!("`{to}` was accepted"),
        Err(e) => e.to_string(),
    }
}

macro_rules! refused {
    ($($case:ident: $from:expr => $to:expr, $field:expr;)*) => {
        $(
            #[test]
            fn $case() {
                let e = refusal($from, $to);
                let expected = format!("`{}`: ", $field);
                assert!(e.starts_with("bounds.yaml:"), "{e}");
                assert!(e.contains(&expected), "{e}");
                assert!(e.contains("lies outside the hard bound"), "{e}");
            }
        )*
    };
}

const FAN: &str = "coefficients: { f1: 5219.6, f2: -11.0, f3: 0.0 }";
const SLAM_LAW: &str = "pressure_coefficient: { coefficient: 4.0, area: 128 }";

refused! {
    cushion_length_of_1e308_ft: "length: 82.2 " => "length: 1e308 ", "cushion.length";
    cushion_beam_of_a_kilometre: "beam: 42 " => "beam: 3300 ", "cushion.beam";
    skirt_depth_of_400_ft: "depth: 5 " => "depth: 400 ", "cushion.depth";
    cushion_volume_of_1e12_ft3: "depth: 5 " => "depth: 5\n  volume: 1e12 ", "cushion.volume";
    uniform_weight_of_1e10_lb_per_ft:
        "uniform_weight_per_length: 1581.5" => "uniform_weight_per_length: 1e10",
        "mass.uniform_weight_per_length";
    item_weight_of_1e12_lb: "weight: 20000 }" => "weight: 1e12 }", "mass.items[0] (propulsion port).weight";
    per_condition_weight_of_1e12_lb:
        "weight: { heavy: 13000," => "weight: { heavy: 1e12,", "mass.items[4] (fuel port).weight.heavy";
    fan_free_flow_of_1e9_ft3_per_s: "f1: 5219.6" => "f1: 1e9", "lift.fan.coefficients.f1";
    fan_slope_of_1e9: "f2: -11.0" => "f2: -1e9", "lift.fan.coefficients.f2";
    fan_curvature_of_1e9: "f3: 0.0" => "f3: 1e9", "lift.fan.coefficients.f3";
    fan_design_flow_of_1e9_ft3_per_s:
        FAN => "design_point: { design_flow: 1e9, cutoff_pressure_ratio: 3, shape: linear }",
        "lift.fan.design_point.design_flow";
    fan_cutoff_at_1000_times_design_pressure:
        FAN => "design_point: { design_flow: 4200, cutoff_pressure_ratio: 1000, shape: linear }",
        "lift.fan.design_point.cutoff_pressure_ratio";
    leakage_discharge_coefficient_above_1:
        "discharge_coefficient: 0.6" => "discharge_coefficient: 1.5",
        "lift.leakage.discharge_coefficient";
    leakage_perimeter_of_1e6_ft: "perimeter: 40 " => "perimeter: 1e6 ", "lift.leakage.perimeter";
    atmosphere_pressure_of_1e9_psf: "pressure: 2116.2" => "pressure: 1e9", "lift.atmosphere.pressure";
    gamma_of_7: "gamma: 1.4" => "gamma: 7", "lift.atmosphere.gamma";
    pitch_natural_frequency_of_1000_rad_s:
        "pitch_natural_frequency: 1.5" => "pitch_natural_frequency: 1000",
        "skirt.pitch_natural_frequency";
    pitch_damping_ratio_of_50:
        "pitch_damping_ratio: 0.25" => "pitch_damping_ratio: 50", "skirt.pitch_damping_ratio";
    pitch_stiffness_of_1e20:
        "pitch_natural_frequency: 1.5" => "pitch_stiffness: 1e20", "skirt.pitch_stiffness";
    hard_point_1000_ft_above_the_hem:
        "height: 5, footprint_length: 8, footprint_width: 16" =>
        "height: 1000, footprint_length: 8, footprint_width: 16",
        "hard_structure[0] (bow centre).height";
    footprint_of_1e5_ft:
        "footprint_length: 8, footprint_width: 16" => "footprint_length: 1e5, footprint_width: 16",
        "hard_structure[0] (bow centre).footprint_length";
    hull_ei_of_1e30: "ei: 1.57e10" => "ei: 1e30", "hull_beam.ei";
    hull_gj_of_1e30: "gj: 2.2e10" => "gj: 1e30", "hull_beam.gj";
    hull_mass_per_length_of_1e9_slug_per_ft:
        "gj: 2.2e10 " => "gj: 2.2e10\n  mass_per_length: 1e9 ", "hull_beam.mass_per_length";
    hull_polar_inertia_per_length_of_1e12:
        "gj: 2.2e10 " => "gj: 2.2e10\n  polar_inertia_per_length: 1e12 ",
        "hull_beam.polar_inertia_per_length";
    slam_pulse_of_100_s: "pulse_duration: 0.09" => "pulse_duration: 100", "slam.pulse_duration";
    slam_pressure_coefficient_of_1e300:
        "coefficient: 4.0" => "coefficient: 1e300",
        "slam.force_law.pressure_coefficient.coefficient";
    slam_area_of_1e9_ft2: "area: 128 }" => "area: 1e9 }", "slam.force_law.pressure_coefficient.area";
    slam_impact_velocity_of_1000_ft_s:
        SLAM_LAW => "table: { velocity: [1, 1000], force: [1, 2] }", "slam.force_law.table.velocity";
    slam_force_of_1e12_lb:
        SLAM_LAW => "table: { velocity: [1, 2], force: [1, 1e12] }", "slam.force_law.table.force";
}

#[test]
fn a_bound_names_the_value_in_the_files_units() {
    assert_eq!(
        refusal("pitch_natural_frequency: 1.5", "pitch_natural_frequency: 1000"),
        "bounds.yaml:43:28: `skirt.pitch_natural_frequency`: 1000 rad/s lies outside the hard bound 0 to 50.00 rad/s (a pitch period under 0.13 s is no skirt's)"
    );
}

#[test]
fn the_shipped_craft_files_are_within_every_bound() {
    for f in ["aalc-150.yaml", "aalc-150-si.yaml", "asev-150.yaml"] {
        let p = format!("{}/data/craft/{f}", env!("CARGO_MANIFEST_DIR"));
        acv_loads::read_craft(f, &std::fs::read_to_string(p).unwrap()).unwrap();
    }
}
