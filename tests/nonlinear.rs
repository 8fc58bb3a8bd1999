//! The nonlinear simulation (Carrier, Magnuson & Swift 1978; src/nonlinear, docs/nonlinear.md): calm-water
//! equilibrium, mass balance, symmetry, convergence of the first harmonic and the
//! small-amplitude limit against the linear model of the same craft. Runs are kept short
//! (long waves settle in a dozen encounter periods) so the file stays well under a minute.

use acv_loads::craft::Craft;
use acv_loads::nonlinear::harmonic::{steady_state, time_series, RunOptions};
use acv_loads::nonlinear::linearise::Linearisation;
use acv_loads::nonlinear::{NonlinearModel, Wave};
use acv_loads::units::UnitSystem;
use num_complex::Complex64;
use std::f64::consts::PI;

const FT: f64 = 0.3048;
const KN: f64 = 1852.0 / 3600.0;

fn aalc_text() -> String {
    let path = format!("{}/data/craft/aalc-150.yaml", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).unwrap()
}

fn aalc() -> Craft {
    acv_loads::dynamics::read_craft("aalc-150.yaml", &aalc_text()).unwrap()
}

/// The AALC with its weight spread uniformly (320,000 lb): c.g. over the planform centroid,
/// so the nominal state (hems on the water, P = W/A_c) is the equilibrium exactly.
fn centred() -> Craft {
    let text = aalc_text();
    let a = text.find("  items:").unwrap();
    let b = text.find("lift:").unwrap();
    let text = format!("{}{}", &text[..a], &text[b..]).replace(
        "uniform_weight_per_length: 1581.5",
        "uniform_weight_per_length: 3893",
    );
    acv_loads::dynamics::read_craft("centred.yaml", &text).unwrap()
}

fn head_wave(length_ft: f64, steepness: f64) -> Wave {
    Wave::from_length(length_ft * FT, steepness, 35.0 * KN, PI)
}

#[test]
fn a_craft_without_cells_is_refused_naming_the_section() {
    let path = format!("{}/data/craft/asev-150.yaml", env!("CARGO_MANIFEST_DIR"));
    let asev =
        acv_loads::dynamics::read_craft(&path, &std::fs::read_to_string(&path).unwrap()).unwrap();
    let e = NonlinearModel::new(&asev, 0).unwrap_err().to_string();
    assert!(e.contains("`cells:`"), "{e}");
}

#[test]
fn bad_cells_input_names_the_field() {
    let text = aalc_text().replace("loop_pressure_ratio: 1.1", "loop_pressure_ratio: 0.9");
    let e = acv_loads::dynamics::read_craft("x.yaml", &text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("cells.loop_pressure_ratio"), "{e}");
    let text = aalc_text().replace("count: 19, seal_length: 4.33", "count: 19, seal_length: 5");
    let e = acv_loads::dynamics::read_craft("x.yaml", &text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("seal_length"), "{e}");
}

#[test]
fn cell_layout_is_table_1() {
    let c = aalc().cells.unwrap();
    assert_eq!(c.cells.len(), 54);
    assert!((c.periphery_m() - (38.0 * 4.33 + 16.0 * 5.25) * FT).abs() < 1e-9);
    let closed = c.cells.iter().filter(|c| c.closed).count();
    assert_eq!(closed, 8);
    // Starboard cells at y = +B/2 with β = +90°.
    let s: Vec<_> = c
        .cells
        .iter()
        .filter(|c| c.beta_rad > 1.0 && c.beta_rad < 2.0)
        .collect();
    assert_eq!(s.len(), 19);
    assert!(s.iter().all(|c| (c.y_m - 21.0 * FT).abs() < 1e-12));
}

#[test]
fn calm_water_equilibrium_holds_the_static_state() {
    // Centred craft: the nominal state is the equilibrium, P = W/A_c, open cells at P,
    // closed stern jupes at loop pressure, fan flow = leakage.
    let m = NonlinearModel::new(&centred(), 0).unwrap();
    let y0 = m.equilibrium().unwrap();
    assert!(
        y0[0].abs() < 1e-12 && y0[1].abs() < 1e-12 && y0[2].abs() < 1e-12,
        "{y0:?}"
    );
    let ts = time_series(&m, Wave::CALM, 30.0, 1.0, 1e-6).unwrap();
    let p0 = m.p0_pa;
    for s in &ts {
        assert!(s.state[0].abs() < 1e-9 && s.state[1].abs() < 1e-10 && s.state[2].abs() < 1e-10);
        assert!((s.snapshot.pressure_pa - p0).abs() < 1e-9 * p0);
        for (c, pj) in m.cells.iter().zip(&s.snapshot.cell_pressure_pa) {
            let want = if c.cell.closed { m.loop_ratio * p0 } else { p0 };
            assert!((pj - want).abs() < 1e-9 * p0, "{pj} vs {want}");
        }
        assert!(
            (s.snapshot.fan_flow_m3_s - s.snapshot.leakage_flow_m3_s).abs()
                < 1e-9 * s.snapshot.fan_flow_m3_s
        );
    }
    // The shipped AALC (c.g. 0.15 ft aft of the centroid) trims and holds it.
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let y0 = m.equilibrium().unwrap();
    let ts = time_series(&m, Wave::CALM, 30.0, 5.0, 1e-6).unwrap();
    let last = ts.last().unwrap();
    for i in [0, 1, 2, 6] {
        assert!(
            (last.state[i] - y0[i]).abs() <= 1e-9 * y0[i].abs().max(1e-3),
            "{i}"
        );
    }
}

#[test]
fn mass_is_conserved_in_the_cushion_and_every_cell() {
    // A steep wave (1/80): hems open and close, stern jupes fill and empty.
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let h = steady_state(&m, head_wave(400.0, 1.0 / 80.0), &opts).unwrap();
    assert!(
        h.mass_balance_error < 1e-9,
        "cushion {:e}",
        h.mass_balance_error
    );
    assert!(
        h.cell_balance_residual < 1e-9,
        "cells {:e}",
        h.cell_balance_residual
    );
}

#[test]
fn head_seas_do_not_roll_and_mirrored_headings_mirror_roll() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let head = time_series(&m, head_wave(200.0, 1.0 / 80.0), 12.0, 0.25, 1e-5).unwrap();
    assert!(
        head.iter().all(|s| s.state[2].abs() < 1e-12),
        "roll in head seas"
    );
    let bow = |deg: f64| Wave::from_length(200.0 * FT, 1.0 / 80.0, 35.0 * KN, deg.to_radians());
    let a = time_series(&m, bow(150.0), 12.0, 0.25, 1e-5).unwrap();
    let b = time_series(&m, bow(210.0), 12.0, 0.25, 1e-5).unwrap();
    let roll_max = a.iter().map(|s| s.state[2].abs()).fold(0.0, f64::max);
    assert!(
        roll_max > 1e-3,
        "an oblique sea rolls the craft ({roll_max})"
    );
    // The mirrored runs take the same steps only up to round-off in the step-size control,
    // so they agree to the integration tolerance (rtol 1e-5), not to round-off.
    let mut worst = [0.0f64; 3];
    for (sa, sb) in a.iter().zip(&b) {
        worst[0] = worst[0].max((sa.state[2] + sb.state[2]).abs() / roll_max);
        worst[1] = worst[1].max((sa.state[0] - sb.state[0]).abs());
        worst[2] = worst[2].max((sa.state[1] - sb.state[1]).abs());
    }
    println!(
        "mirror: roll {:e} of its max, heave {:e} m, pitch {:e} rad",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-4 && worst[1] < 1e-5 && worst[2] < 1e-6,
        "{worst:?}"
    );
}

#[test]
fn halving_the_tolerance_changes_the_first_harmonic_by_less_than_0_1_percent() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let wave = head_wave(400.0, 1.0 / 80.0);
    let opts = RunOptions::default();
    let a = steady_state(&m, wave, &opts).unwrap();
    let b = steady_state(
        &m,
        wave,
        &RunOptions {
            rtol: opts.rtol / 2.0,
            ..opts
        },
    )
    .unwrap();
    assert!(a.steady && b.steady);
    for (x, y, name) in [
        (a.heave_m, b.heave_m, "heave"),
        (a.pitch_rad, b.pitch_rad, "pitch"),
        (a.pressure_pa, b.pressure_pa, "pressure"),
    ] {
        let rel = (x - y).norm() / y.norm();
        assert!(rel < 1e-3, "{name}: {rel:e}");
    }
}

/// Amplitude ratio and phase difference (deg) of the nonlinear first harmonic per unit wave
/// amplitude against the linear model of the same craft.
fn agreement(x: num_complex::Complex64, a: f64, lin: num_complex::Complex64) -> (f64, f64) {
    let r = x / a / lin;
    (r.norm() - 1.0, r.arg().to_degrees())
}

/// The paper's knife-edge hem (contact width 0) is the cause of the old disagreement: its
/// H(δ) switches exactly at the equilibrium, so the model is positively homogeneous there —
/// halving the wave halves everything, including the mean lift that H(δ)δ rectifies — and no
/// amplitude is small enough to make it linear (λ = 100 ft, 35 kn: pitch ≈ 30 % below the
/// linear model at steepness 1/1000 and at 1/2000). With the hem's contact spread over ±ε the
/// error at 1/1000 is a fraction of that.
#[test]
fn the_knife_edge_hem_is_piecewise_linear_and_the_spread_contact_is_not() {
    let mut knife = NonlinearModel::new(&aalc(), 0).unwrap();
    assert!(
        (knife.contact_width_m - 0.9887 * FT).abs() < 1e-3 * FT,
        "{}",
        knife.contact_width_m
    );
    knife.contact_width_m = 0.0;
    let spread = NonlinearModel::new(&aalc(), 0).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let run = |m: &NonlinearModel, steep: f64| {
        let wave = head_wave(100.0, steep);
        let h = steady_state(m, wave, &opts).unwrap();
        (h.pitch_rad / wave.amplitude_m / h.linear[1]).norm() - 1.0
    };
    let (k1, k2) = (run(&knife, 1.0 / 1000.0), run(&knife, 1.0 / 2000.0));
    let s1 = run(&spread, 1.0 / 1000.0);
    println!("λ 100 ft pitch / linear − 1: knife edge {k1:+.4} (1/1000), {k2:+.4} (1/2000); spread {s1:+.4} (1/1000)");
    // The knife edge: the same large pitch error at both amplitudes (homogeneous, within the
    // few per cent its other, smooth nonlinear terms add); the spread contact: a fraction.
    assert!(k1.abs() > 0.2 && (k1 - k2).abs() < 0.05, "{k1} {k2}");
    assert!(s1.abs() < k1.abs() / 3.0, "{s1} vs {k1}");
}

#[test]
fn small_amplitude_heave_agrees_with_the_linear_model_of_the_same_craft() {
    // Steepness 1/1000, long head waves at 35 kn (Fr 1.15): heave within 2 % and 3° (the
    // whole range and every channel: `small_amplitude_limit_agrees_…` below).
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    for lambda_ft in [400.0, 800.0] {
        let wave = head_wave(lambda_ft, 1.0 / 1000.0);
        let h = steady_state(&m, wave, &opts).unwrap();
        let (da, dp) = agreement(h.heave_m, wave.amplitude_m, h.linear[0]);
        assert!(
            da.abs() < 0.02 && dp.abs() < 3.0,
            "λ = {lambda_ft} ft: heave {da:+.4}, {dp:+.2}°"
        );
    }
}

/// The small-amplitude criterion of issue 13 at its steepness, 1/1000: the first harmonics of
/// heave, pitch and cushion pressure agree with the simulation's exact linearisation within
/// 2 % and 3° from long waves down to λ = 300 ft (ω_e√(L/g) up to 3.6 at 35 kn). Nearer the
/// pitch resonance (λ 150–200 ft) the hems' relative motion at 1/1000 is no longer small
/// against the contact width; there the criterion holds at 1/20000
/// (`small_amplitude_limit_is_the_exact_linearisation_over_the_whole_range`) and the next test
/// shows the error vanishing with the amplitude. The linear model of the same craft is the
/// exact linearisation for a centred craft (`the_linear_model_of_a_centred_craft_is_…`); for
/// this one, trimmed by its c.g. offset, it departs by the amounts docs/nonlinear.md tabulates.
#[test]
fn small_amplitude_limit_agrees_with_the_exact_linearisation_at_1_1000() {
    use acv_loads::nonlinear::harmonic::{sweep, sweep_csv};
    let craft = aalc();
    let m = NonlinearModel::new(&craft, 0).unwrap();
    let exact = Linearisation::at_equilibrium(&m).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let g = acv_loads::units::G_STANDARD_MPS2;
    let lambdas_ft = [800.0, 400.0, 300.0];
    let omegas: Vec<f64> = lambdas_ft
        .iter()
        .map(|l| (g * 2.0 * PI / (l * FT)).sqrt())
        .collect();
    let runs = sweep(&m, 35.0 * KN, PI, 1.0 / 1000.0, &omegas, &opts).unwrap();
    // The CSV `nonlinear-rao` writes carries both references beside the simulation.
    let cells = &craft.cells.as_ref().unwrap().cells;
    let csv = String::from_utf8(sweep_csv(&m, cells, &runs, UnitSystem::Us)).unwrap();
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let column = |row: &[f64], name: &str| row[head.iter().position(|h| *h == name).unwrap()];
    for ((h, row), lambda_ft) in runs.iter().zip(&rows).zip(lambdas_ft) {
        assert!(h.steady);
        let wave = h.wave;
        let x_exact = exact.rao(&m, &wave.encounter).unwrap();
        assert_eq!(h.linearised, x_exact);
        let ka = 2.0 * PI / (lambda_ft * FT) * wave.amplitude_m;
        for (c, (x, name, nd)) in [
            (h.heave_m, "heave", wave.amplitude_m),
            (h.pitch_rad, "pitch", ka),
        ]
        .into_iter()
        .enumerate()
        {
            let written = column(row, &format!("linearised_{name}_nondim"));
            let expected = x_exact[c].norm() * wave.amplitude_m / nd;
            assert!(
                (written / expected - 1.0).abs() < 1e-6,
                "{name}: {written} vs {expected}"
            );
            let written = column(row, &format!("{name}_nondim"));
            assert!(
                (written / (x.norm() / nd) - 1.0).abs() < 1e-12,
                "{name}: {written}"
            );
        }
        for (c, x) in [h.heave_m, h.pitch_rad, h.pressure_pa]
            .into_iter()
            .enumerate()
        {
            let lin = x_exact[[0, 1, 3][c]];
            let (da, dp) = agreement(x, wave.amplitude_m, lin);
            println!("λ {lambda_ft} ft ch {c}: {da:+.4} {dp:+.2}°");
            assert!(
                da.abs() < 0.02 && dp.abs() < 3.0,
                "λ {lambda_ft} ft ch {c}: {da:+.4} {dp:+.2}°"
            );
        }
    }
}

/// Near the pitch resonance the first harmonic still tends to the linear model's: halving
/// the steepness (1/1000 → 1/2000) cuts the pitch error at least in proportion (the
/// contact's quadratic term alone would cut it by 4), as a smooth model must; the knife edge,
/// being homogeneous, keeps it.
#[test]
fn near_pitch_resonance_the_error_vanishes_with_the_amplitude() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let err = |steep: f64| {
        let wave = head_wave(200.0, steep);
        let h = steady_state(&m, wave, &opts).unwrap();
        (h.pitch_rad / wave.amplitude_m / h.linear[1] - 1.0).norm()
    };
    let (e1, e2) = (err(1.0 / 1000.0), err(1.0 / 2000.0));
    println!(
        "λ 200 ft pitch error: {e1:.4} at 1/1000, {e2:.4} at 1/2000, ratio {:.2}",
        e1 / e2
    );
    assert!(e2 < 0.6 * e1, "{e1} {e2}");
}

/// The linear model of the same craft (`NonlinearModel::linear_model`: the project's
/// `dynamics::Model` with the cells' linearised springs, dampers and hem conductance in place
/// of its bedspring and leakage) is the exact linearisation of the simulation about its
/// calm-water equilibrium (`nonlinear::linearise`, central differences of the right-hand
/// side, no time integration) when that equilibrium is the nominal state the linear model
/// assumes: c.g. over the planform centroid. Head, oblique and beam seas, λ = 40–800 ft.
#[test]
fn the_linear_model_of_a_centred_craft_is_the_exact_linearisation_of_the_simulation() {
    let m = NonlinearModel::new(&centred(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    for heading_deg in [180.0f64, 135.0, 90.0] {
        for lambda_ft in [800.0, 300.0, 150.0, 100.0, 40.0] {
            let w = Wave::from_length(lambda_ft * FT, 0.01, 35.0 * KN, heading_deg.to_radians());
            let exact = lin.rao(&m, &w.encounter).unwrap();
            let hand = m.linear_rao(&w.encounter).unwrap();
            // Per channel against its own size; channels the heading does not excite
            // (roll in head seas, pitch in beam seas of this fore-aft symmetric box)
            // against the largest motion's.
            let size = |i: usize| exact[i].norm().max(hand[i].norm());
            let motions = size(0).max(size(1) * 10.0).max(size(2) * 10.0);
            for (i, name) in ["heave", "pitch", "roll", "pressure"].iter().enumerate() {
                let floor = if i == 3 { 0.0 } else { 1e-3 * motions };
                let err = (exact[i] - hand[i]).norm() / size(i).max(floor);
                assert!(
                    err < 1e-5,
                    "χ {heading_deg}°, λ {lambda_ft} ft: {name} {} vs {} ({err:.2e})",
                    exact[i],
                    hand[i]
                );
            }
        }
    }
    // The free dynamics too: the roots of the exact linearisation are the linear model's.
    let exact = lin.roots();
    let hand = m.linear_model().0.eigenvalues();
    assert_eq!(exact.len(), 7, "{exact:?}");
    assert_eq!(hand.len(), 7, "{hand:?}");
    for (e, h) in exact.iter().zip(&hand) {
        assert!((e - h).norm() < 1e-5 * e.norm(), "{exact:?} vs {hand:?}");
    }
}

/// The shipped AALC's calm-water equilibrium is stable (every root of its exact
/// linearisation decays), and its slowest oscillatory root is the lightly damped pitch mode
/// that sets the λ = 150–200 ft resonance of the small-amplitude tests.
#[test]
fn the_calm_water_equilibrium_is_stable() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let roots = Linearisation::at_equilibrium(&m).unwrap().roots();
    assert_eq!(roots.len(), 7, "{roots:?}");
    assert!(roots.iter().all(|r| r.re < 0.0), "{roots:?}");
    let pitch = roots.iter().find(|r| r.im > 0.0).unwrap();
    let zeta = -pitch.re / pitch.norm();
    assert!(
        pitch.norm() > 2.0 && pitch.norm() < 5.0 && zeta < 0.1,
        "{roots:?}"
    );
}

/// The small-amplitude limit over the whole frequency range, pitch resonance included: at
/// steepness 1/20000 the simulation's first harmonics of heave, pitch and cushion pressure
/// agree with the exact linearisation of the shipped AALC (c.g. 0.15 ft aft of the
/// centroid, so it trims) within 2 % and 3°, from λ = 800 ft to 40 ft. At 1/1000 they do so
/// only away from the pitch resonance (λ 150–200 ft), where the bow's relative motion reaches
/// the contact width; docs/nonlinear.md gives the convergence with amplitude.
#[test]
fn small_amplitude_limit_is_the_exact_linearisation_over_the_whole_range() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    for lambda_ft in [800.0, 300.0, 200.0, 170.0, 150.0, 100.0, 40.0] {
        let wave = head_wave(lambda_ft, 1.0 / 20000.0);
        let h = steady_state(&m, wave, &opts).unwrap();
        assert!(h.steady, "λ {lambda_ft} ft");
        let x = lin.rao(&m, &wave.encounter).unwrap();
        for (name, sim, exact) in [
            ("heave", h.heave_m, x[0]),
            ("pitch", h.pitch_rad, x[1]),
            ("pressure", h.pressure_pa, x[3]),
        ] {
            let (da, dp) = agreement(sim, wave.amplitude_m, exact);
            println!("λ {lambda_ft} ft {name}: {da:+.4} {dp:+.2}°");
            assert!(
                da.abs() < 0.02 && dp.abs() < 3.0,
                "λ {lambda_ft} ft {name}: {da:+.4} {dp:+.2}°"
            );
        }
    }
}

/// An irregular sea small enough for the model to be linear (Bretschneider Hs 0.0125 ft,
/// Tp 5 s, 35 kn head seas: its energy sits at the pitch resonance): sample by sample, the
/// simulated heave, pitch and cushion pressure are the exact linearisation's response to
/// the same components (residual rms under 2 % of the linear record's, each record about its
/// own mean), so their rms agree to 1 % and their up-crossings of the mean and mean + σ to
/// within two. (The statistics against the ensemble, Rice's counts and the sampling error,
/// are checked on a long linear record in `nonlinear::irregular`'s unit tests.)
#[test]
fn a_small_irregular_sea_gives_the_linearised_record_sample_by_sample() {
    use acv_loads::environment::SeaSpectrum;
    use acv_loads::nonlinear::irregular::{run, IrregularOptions, IrregularSea};
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    let spec = SeaSpectrum::bretschneider(0.0125 * FT, 5.0).unwrap();
    let speed = 35.0 * KN;
    let opts = IrregularOptions {
        duration_s: 80.0,
        components: 40,
        seed: 7,
        // The slowest root (pitch, −0.17 ± 3.46i 1/s) has decayed by e^−7 after the ramp.
        skip_s: 50.0,
        ramp_s: 10.0,
        dt_s: 0.05,
        rtol: 1e-4,
    };
    let sea = IrregularSea::new(
        &m,
        &spec,
        speed,
        PI,
        opts.components,
        opts.seed,
        opts.ramp_s,
    )
    .unwrap();
    let r = run(&m, &sea, &spec, speed, PI, &opts).unwrap();
    let raos: Vec<[Complex64; 4]> = sea
        .components
        .iter()
        .map(|c| lin.rao(&m, &c.encounter).unwrap())
        .collect();
    let record: Vec<_> = r.samples.iter().filter(|s| s.t_s >= opts.skip_s).collect();
    for (ch, name) in [(0usize, "heave"), (1, "pitch"), (3, "pressure")] {
        let sim: Vec<f64> = record
            .iter()
            .map(|s| {
                if ch == 3 {
                    s.snapshot.pressure_pa
                } else {
                    s.state[ch]
                }
            })
            .collect();
        let linear: Vec<f64> = record
            .iter()
            .map(|s| {
                sea.components
                    .iter()
                    .zip(&raos)
                    .map(|(c, x)| {
                        let phase = c.encounter.omega_e_rad_s * s.t_s + c.phase_rad;
                        (x[ch] * Complex64::from_polar(c.amplitude_m, phase)).re
                    })
                    .sum()
            })
            .collect();
        let centre = |x: &[f64]| {
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            x.iter().map(|v| v - mean).collect::<Vec<f64>>()
        };
        let (sim, linear) = (centre(&sim), centre(&linear));
        let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
        let diff: Vec<f64> = sim.iter().zip(&linear).map(|(a, b)| a - b).collect();
        let (rs, rl, rd) = (rms(&sim), rms(&linear), rms(&diff));
        let up = |x: &[f64], u: f64| x.windows(2).filter(|w| w[0] < u && w[1] >= u).count();
        let counts = [
            (up(&sim, 0.0), up(&linear, 0.0)),
            (up(&sim, rl), up(&linear, rl)),
        ];
        println!(
            "{name}: rms {rs:.4e} linear {rl:.4e}, residual {:.4}; up-crossings {counts:?}",
            rd / rl
        );
        assert!(
            rd < 0.02 * rl,
            "{name}: residual {} of the linear rms",
            rd / rl
        );
        assert!(
            (rs / rl - 1.0).abs() < 0.01,
            "{name}: rms ratio {}",
            rs / rl
        );
        for (a, b) in counts {
            assert!(a.abs_diff(b) <= 2, "{name}: {a} up-crossings against {b}");
        }
    }
    // Head seas on a symmetric craft: no roll beyond the integrator's absolute tolerance on
    // roll, rtol × k_p σ (round-off in the finite-difference Jacobian, e.g. of the port and
    // starboard walls' cancelling moments, reaches roll through the W-method's solves).
    let roll = r
        .samples
        .iter()
        .map(|s| s.state[2].abs())
        .fold(0.0, f64::max);
    let (wp, sigma) = (2.0 * PI / 5.0, 0.0125 * FT / 4.0);
    let atol_roll = opts.rtol * wp * wp / 9.80665 * sigma;
    assert!(roll < atol_roll, "roll {roll} against {atol_roll}");
}

/// Carrier, Magnuson & Swift (1978) Figs. 3–6: the first-harmonic sweep at steepness 1/80 in
/// head seas at Fr 1.15 (35 kn) and 1.65 (50 kn), printed for the closing note (nothing is
/// tuned to the figures, which the OCR does not hold). Minutes in a debug build:
/// `cargo test --release --test integration -- --ignored --nocapture seed_001`.
#[test]
#[ignore]
fn seed_001_findings_at_fr_1_15_and_1_65() {
    use acv_loads::nonlinear::harmonic::{frequencies_for_encounter, sweep};
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let root = (m.cfg.planform.length_m() / 9.80665).sqrt();
    for kn in [35.0, 50.0] {
        let omegas = frequencies_for_encounter(kn * KN, PI, 1.0 / root, 8.0 / root, 8);
        let runs = sweep(&m, kn * KN, PI, 1.0 / 80.0, &omegas, &opts).unwrap();
        for h in &runs {
            let e = &h.wave.encounter;
            let a = h.wave.amplitude_m;
            let ka = e.kx_rad_per_m.hypot(e.ky_rad_per_m) * a;
            println!(
                "{kn} kn: we*sqrt(L/g) {:.2}: heave {:.3} ({:.3}) {:.0}°, pitch {:.3} ({:.3}) {:.0}°, steady {}",
                e.omega_e_rad_s * root,
                h.heave_m.norm() / a,
                h.linear[0].norm(),
                h.heave_m.arg().to_degrees(),
                h.pitch_rad.norm() / ka,
                h.linear[1].norm() * a / ka,
                h.pitch_rad.arg().to_degrees(),
                h.steady
            );
        }
    }
}

/// A mission given the nonlinear simulation's linearity map judges its on-cushion water
/// conditions by it (`mission::linearity_table`): `conditions.csv` gains the interpolated
/// departure |nonlinear rms / linear rms − 1| per on-cushion water condition (empty beyond the
/// map, and for every other regime), the summary counts the conditions beyond the tolerance,
/// and the hard points' warnings name the map. The map a `linearity` run writes is one the
/// mission reads.
#[test]
fn a_mission_with_a_linearity_map_judges_its_water_conditions_by_it() {
    use std::process::Command;
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = tempfile::tempdir().unwrap();
    // Departures 0.05 at Hs/depth 0.5 and 0.3 at 1.2 (pitch), nothing simulated beyond.
    let table = "# hand-made map\nhs_over_skirt_depth,hs_ft,heave_rms_ratio,heave_std_error,pitch_rms_ratio,pitch_std_error,roll_rms_ratio,roll_std_error\n0.5,2.5,1.05,0,0.98,0,NaN,0\n1.2,6,1.1,0,0.7,0,NaN,0\n";
    std::fs::write(dir.path().join("map.csv"), table).unwrap();
    let mission = std::fs::read_to_string(format!("{root}/missions/aalc.yaml"))
        .unwrap()
        .replace(
            "craft: ../data/craft/aalc-150.yaml",
            &format!("craft: {root}/data/craft/aalc-150.yaml"),
        )
        + "linearity: { table: map.csv, tolerance: 0.1 }\n";
    std::fs::write(dir.path().join("m.yaml"), mission).unwrap();
    let out = dir.path().join("out");
    let run = Command::new(env!("CARGO_BIN_EXE_acv-loads"))
        .args(["mission"])
        .arg(dir.path().join("m.yaml"))
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let csv = std::fs::read_to_string(out.join("conditions.csv")).unwrap();
    let mut rows = csv.lines().filter(|l| !l.starts_with('#'));
    let head: Vec<&str> = rows.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (ir, id, ip) = (
        col("hs_over_skirt_depth"),
        col("simulated_rms_departure"),
        col("probability"),
    );
    let (regime, mut beyond, mut checked) = (col("regime"), 0, 0);
    for row in rows {
        let cells: Vec<&str> = row.split(',').collect();
        if cells[regime] != "on_cushion_water" {
            assert_eq!(cells[id], "", "{row}");
            continue;
        }
        let r: f64 = cells[ir].parse().unwrap();
        let want = if r <= 0.5 {
            0.05 * r / 0.5
        } else if r <= 1.2 {
            0.05 + (r - 0.5) / 0.7 * 0.25
        } else {
            f64::NAN
        };
        if want.is_nan() {
            assert_eq!(cells[id], "", "{row}");
        } else {
            let got: f64 = cells[id].parse().unwrap();
            assert!(
                (got - want).abs() < 1e-5 * want.max(1e-3),
                "{row}: {got} vs {want}"
            );
            checked += 1;
        }
        let p: f64 = cells[ip].parse().unwrap();
        if p > 0.0 && (want.is_nan() || want > 0.1) {
            beyond += 1;
        }
    }
    assert!(checked > 10, "{checked}");
    let summary = format!(
        "{}{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let line = summary
        .lines()
        .find(|l| l.contains("simulated linearity (map.csv, tolerance 10 %"))
        .unwrap_or_else(|| panic!("{summary}"));
    assert!(
        line.contains(&format!(": {beyond} on-cushion water conditions")),
        "{line} (want {beyond})"
    );
    assert!(
        summary.contains("nonlinear simulation's rms departs from the linear by more than 10 %"),
        "{summary}"
    );
    // summary.json names the criterion its count is by (its key once said "relative motion
    // above a quarter of the skirt depth" whatever judged the conditions).
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for point in json["slam"].as_array().unwrap() {
        let by = point["linear_model_doubtful_by"].as_str().unwrap();
        assert!(
            by.contains("the linearity map map.csv") && by.contains("10 %"),
            "{by}"
        );
        let n = point["conditions_where_the_linear_model_is_doubtful"]
            .as_u64()
            .unwrap();
        assert!(n >= beyond as u64, "{n} < {beyond}");
    }

    // The map `acv-loads linearity` writes (a tiny sea, a short record) is one a mission reads.
    let lin = dir.path().join("lin.csv");
    let run = Command::new(env!("CARGO_BIN_EXE_acv-loads"))
        .args([
            "-q",
            "linearity",
            &format!("{root}/data/craft/aalc-150.yaml"),
        ])
        .args([
            "--speed",
            "35kn",
            "--heading",
            "180",
            "--hs-over-depth",
            "0.002,0.004",
        ])
        .args(["--spectrum", "bretschneider", "--tp", "5", "--rtol", "1e-4"])
        .args(["--duration", "30s", "--components", "10", "-o"])
        .arg(&lin)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&lin).unwrap();
    let t = acv_loads::mission::linearity_table::LinearityTable::parse(
        "lin.csv", "lin.csv", &text, 0.1,
    )
    .unwrap();
    assert_eq!(t.largest_ratio(), 0.004);
    // Head seas: roll is not excited, and its ratio is NaN rather than round-off over zero.
    let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    let roll = rows[0]
        .split(',')
        .position(|h| h == "roll_rms_ratio")
        .unwrap();
    assert!(
        rows[1..]
            .iter()
            .all(|r| r.split(',').nth(roll) == Some("NaN")),
        "{text}"
    );
    assert!(t.departure(0.003).is_some_and(|d| d.is_finite()));
}

/// Prints the tables of docs/nonlinear.md's small-amplitude section: the linear model of the
/// same craft against the exact linearisation (shipped AALC, 35 kn head seas), and the
/// simulation's first harmonic against the exact linearisation at several steepnesses
/// (nothing asserted here: the asserting tests are above). Minutes:
/// `cargo test --test integration -- --ignored --nocapture nonlinear::small_amplitude_tables`.
#[test]
#[ignore]
fn small_amplitude_tables() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    let ratio = |a: Complex64, b: Complex64| {
        let q = a / b;
        format!("{:+.4}/{:+.2}°", q.norm() - 1.0, q.arg().to_degrees())
    };
    for lambda_ft in [800.0, 400.0, 300.0, 200.0, 150.0, 100.0, 60.0] {
        let w = head_wave(lambda_ft, 1e-3);
        let (x, h) = (
            lin.rao(&m, &w.encounter).unwrap(),
            m.linear_rao(&w.encounter).unwrap(),
        );
        println!(
            "exact/linear λ {lambda_ft} ft: heave {} pitch {} pressure {}",
            ratio(x[0], h[0]),
            ratio(x[1], h[1]),
            ratio(x[3], h[3])
        );
    }
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    for (lambda_ft, steeps) in [
        (300.0, &[1000.0, 4000.0][..]),
        (200.0, &[1000.0, 4000.0][..]),
        (150.0, &[1000.0, 4000.0, 16000.0, 64000.0][..]),
        (100.0, &[1000.0, 4000.0][..]),
    ] {
        for s in steeps {
            let w = head_wave(lambda_ft, 1.0 / s);
            let h = steady_state(&m, w, &opts).unwrap();
            let x = lin.rao(&m, &w.encounter).unwrap();
            let a = w.amplitude_m;
            println!(
                "simulation/exact λ {lambda_ft} ft 1/{s}: heave {} pitch {} pressure {} (steady {})",
                ratio(h.heave_m / a, x[0]),
                ratio(h.pitch_rad / a, x[1]),
                ratio(h.pressure_pa / a, x[3]),
                h.steady
            );
        }
    }
}

/// Prints docs/nonlinear.md's irregular-sea figure at Hs 0.5 ft (Bretschneider, Tp 5 s,
/// 35 kn head seas, 50 components, 60 s with the first 30 s left out): the simulated rms of
/// heave and pitch against the exact linearisation's record of the same components (nothing
/// asserted: at this Hs the model is not linear). Seconds to minutes:
/// `cargo test --test integration -- --ignored --nocapture nonlinear::irregular_tables`.
#[test]
#[ignore]
fn irregular_tables() {
    use acv_loads::environment::SeaSpectrum;
    use acv_loads::nonlinear::irregular::{run, IrregularOptions, IrregularSea};
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let spec = SeaSpectrum::bretschneider(0.5 * FT, 5.0).unwrap();
    let opts = IrregularOptions {
        duration_s: 60.0,
        components: 50,
        seed: 7,
        skip_s: 30.0,
        ramp_s: 10.0,
        dt_s: 0.05,
        rtol: 1e-4,
    };
    let sea = IrregularSea::new(
        &m,
        &spec,
        35.0 * KN,
        PI,
        opts.components,
        opts.seed,
        opts.ramp_s,
    )
    .unwrap();
    let r = run(&m, &sea, &spec, 35.0 * KN, PI, &opts).unwrap();
    for st in &r.stats {
        println!(
            "Hs 0.5 ft {}: rms {:.4e} linear {:.4e}, ratio {:.3} (s.e. {:.3}), up-crossings {:?} Rice {:?}",
            st.name,
            st.rms_nonlinear,
            st.rms_linear,
            st.rms_nonlinear / st.rms_linear,
            st.rms_relative_std_error,
            st.upcrossings,
            st.upcrossings_rice
        );
    }
}

/// Prints the first harmonic at λ = 200 ft against the exact linearisation over steepness
/// from rest (the amplitude jump near 1/1000; its hysteresis is
/// `the_jump_at_200_ft_is_a_hysteresis_between_two_branches`, docs/nonlinear.md).
/// `cargo test --test integration -- --ignored --nocapture nonlinear::jump_at_200_ft`.
#[test]
#[ignore]
fn jump_at_200_ft() {
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    for s in [2000.0, 1600.0, 1300.0, 1150.0, 1000.0, 800.0] {
        let w = head_wave(200.0, 1.0 / s);
        let h = steady_state(&m, w, &opts).unwrap();
        let x = lin.rao(&m, &w.encounter).unwrap();
        let a = w.amplitude_m;
        let q = h.pitch_rad / a / x[1];
        println!(
            "λ 200 ft 1/{s}: pitch/exact {:.3} {:+.1}°, heave/exact {:.3}, mean heave {:.4} m, periods {}, steady {}",
            q.norm(),
            q.arg().to_degrees(),
            (h.heave_m / a / x[0]).norm(),
            h.mean_heave_m,
            h.periods_run,
            h.steady
        );
    }
}

/// A wave whose amplitude is scaled by s(t) (value, rate): a slow sweep in steepness from
/// one state of the craft, for the hysteresis check of the λ = 200 ft jump.
struct SweptWave {
    wave: Wave,
    scale: fn(f64) -> (f64, f64),
}

impl acv_loads::nonlinear::Sea for SweptWave {
    fn surface(&self, model: &NonlinearModel, t: f64, cells: &mut Vec<(f64, f64)>) -> f64 {
        let volume = self.wave.surface(model, t, cells);
        let (s, ds) = (self.scale)(t);
        for c in cells.iter_mut() {
            *c = (s * c.0, s * c.1 + ds * c.0);
        }
        s * volume
    }
    fn at_cg(&self, t: f64) -> f64 {
        (self.scale)(t).0 * self.wave.at_cg(t)
    }
}

/// The steepness schedule of the hysteresis check, (encounter periods, steepness × 1000):
/// 1/1000 from rest, then slowly down to 1/1300 and held, then down to 1/1600 and held.
const SWEEP_DOWN: [(f64, f64); 6] = [
    (0.0, 1.0),
    (60.0, 1.0),
    (80.0, 1000.0 / 1300.0),
    (110.0, 1000.0 / 1300.0),
    (130.0, 1000.0 / 1600.0),
    (150.0, 1000.0 / 1600.0),
];
/// The encounter period of the 200 ft head wave at 35 kn, s (printed by the test, which
/// checks it: the schedule needs it as a constant because `SweptWave` takes a `fn`).
const PERIOD_200FT_S: f64 = 2.195_982_575_467_111_6;

fn sweep_down(t_s: f64) -> (f64, f64) {
    let p = t_s / PERIOD_200FT_S;
    for k in SWEEP_DOWN.windows(2) {
        if p <= k[1].0 {
            let rate = (k[1].1 - k[0].1) / ((k[1].0 - k[0].0) * PERIOD_200FT_S);
            return (k[0].1 + rate * (t_s - k[0].0 * PERIOD_200FT_S), rate);
        }
    }
    (SWEEP_DOWN[SWEEP_DOWN.len() - 1].1, 0.0)
}

/// The jump at λ = 200 ft (docs/nonlinear.md) is a hysteresis between two branches of the
/// steady response. Started from rest at steepness 1/1300 the pitch first harmonic is near
/// the exact linearisation's (measured 1.11 ×); reached from 1/1000 (2.8 ×, on the resonant
/// branch) by slowly lowering the wave it stays there (3.2 ×); lowered on to 1/1600 it falls
/// back to the lower branch (1.06 ×, what a run from rest gives at 1/1600).
#[test]
fn the_jump_at_200_ft_is_a_hysteresis_between_two_branches() {
    use acv_loads::nonlinear::harmonic::{scales, time_series_in};
    let m = NonlinearModel::new(&aalc(), 0).unwrap();
    let lin = Linearisation::at_equilibrium(&m).unwrap();
    let w = head_wave(200.0, 1.0 / 1000.0);
    let period = 2.0 * PI / w.encounter.omega_e_rad_s.abs();
    assert!((period - PERIOD_200FT_S).abs() < 1e-9 * period, "{period}");
    let exact = lin.rao(&m, &w.encounter).unwrap()[1];
    let opts = RunOptions {
        rtol: 1e-4,
        steady_tol: 1e-3,
        ..RunOptions::default()
    };
    let from_rest = |steepness: f64| {
        let h = steady_state(&m, head_wave(200.0, steepness), &opts).unwrap();
        assert!(h.steady);
        (h.pitch_rad / h.wave.amplitude_m / exact).norm()
    };
    let rest_1300 = from_rest(1.0 / 1300.0);
    let sea = SweptWave {
        wave: Wave {
            ramp_s: 2.0 * period,
            ..w
        },
        scale: sweep_down,
    };
    let n = 64;
    let dt = period / n as f64;
    let end = SWEEP_DOWN[SWEEP_DOWN.len() - 1].0;
    let ts = time_series_in(
        &m,
        &sea,
        &scales(&m, &w),
        period / 200.0,
        end * period,
        dt,
        1e-4,
    )
    .unwrap();
    // The first harmonic of pitch over the four periods before `p`, over the linearisation's.
    let swept = |p: f64| {
        let i1 = (p * n as f64).round() as usize;
        let we = w.encounter.omega_e_rad_s;
        let acc: Complex64 = ts[i1 - 4 * n..i1]
            .iter()
            .map(|s| Complex64::from_polar(2.0 / (4 * n) as f64, -we * s.t_s) * s.state[1])
            .sum();
        (acc / (w.amplitude_m * sweep_down(p * period - 1e-9).0) / exact).norm()
    };
    let (at_1000, at_1300, at_1600) = (swept(60.0), swept(110.0), swept(150.0));
    let msg = format!(
        "from rest: 1/1300 {rest_1300:.3}; swept down: 1/1000 {at_1000:.3}, 1/1300 \
         {at_1300:.3}, 1/1600 {at_1600:.3}"
    );
    println!("{msg}");
    assert!(rest_1300 < 1.25 && at_1600 < 1.25, "{msg}");
    assert!(at_1000 > 2.0 && at_1300 > 2.0, "{msg}");
}
