//! Lift-system trade study (after Lavis, Bartholomew & Jones 1972's Fig. 10): how the fan's cut-off pressure ratio
//! and design flow change the rms c.g. acceleration and mid-section bending of the AALC at
//! 35 kn in head seas, Hs = 4 ft (Pierson–Moskowitz).
//!
//!     cargo run --release --example lift_system_trade

use acv_loads::dynamics::Model;
use acv_loads::environment::{Environment, GridSpec, SeaSpectrum};
use acv_loads::loads::{LoadKind, StationSpec, Stations};
use acv_loads::stats::{condition_moments, MotionChannel};
use acv_loads::units::{FT_M, G_STANDARD_MPS2, KNOT_MPS, LBF_N};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = std::fs::read_to_string("data/craft/aalc-150.yaml")?;
    let sea = Environment::Sea(SeaSpectrum::pierson_moskowitz(4.0 * FT_M)?);
    let comps = sea.components(35.0 * KNOT_MPS, std::f64::consts::PI, &GridSpec::default())?;
    println!("design flow ft3/s, cut-off ratio, rms cg accel g, rms mid bending lb ft");
    for flow in [3000.0, 4200.0, 6000.0] {
        for ratio in [1.5, 3.0, 5.12] {
            let fan = format!(
                "design_point: {{ design_flow: {flow}, cutoff_pressure_ratio: {ratio}, shape: linear }}"
            );
            let text = base.replace("coefficients: { f1: 5219.6, f2: -11.0, f3: 0.0 }", &fan);
            let craft = acv_loads::read_craft("trade.yaml", &text)?;
            let cfg = craft.configuration(0);
            let model = Model::new(&cfg);
            let st = Stations::new(&cfg, &StationSpec::default())?;
            let m = condition_moments(
                &model,
                &comps,
                &[MotionChannel::Acceleration { x_m: 0.0, y_m: 0.0 }],
                Some(&st),
            );
            let mid = st.mid_index(&cfg);
            println!(
                "{flow:>8}, {ratio:>5}, {:.3}, {:.0}",
                m.motions[0].rms() / G_STANDARD_MPS2,
                m.load(LoadKind::Bending)[mid].rms() / (LBF_N * FT_M)
            );
        }
    }
    Ok(())
}
