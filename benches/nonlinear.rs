//! The nonlinear peripheral-cell model (Carrier, Magnuson & Swift 1978): one run to steady state and a 30-point
//! first-harmonic sweep (AALC, 35 kn head seas, steepness 1/80, default tolerances).
//! `cargo bench --bench nonlinear`; a sweep takes tens of seconds, so 10 samples.

use acv_loads::nonlinear::harmonic::{steady_state, sweep, RunOptions};
use acv_loads::nonlinear::{NonlinearModel, Wave};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn aalc() -> NonlinearModel {
    let path = format!("{}/data/craft/aalc-150.yaml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("shipped craft");
    let craft = acv_loads::dynamics::read_craft(&path, &text).expect("shipped craft validates");
    NonlinearModel::new(&craft, 0).expect("the AALC has cells")
}

fn nonlinear(c: &mut Criterion) {
    let m = aalc();
    let speed = 35.0 * 1852.0 / 3600.0;
    let opts = RunOptions::default();
    let mut g = c.benchmark_group("nonlinear");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(30));
    let wave = Wave::from_length(200.0 * 0.3048, 1.0 / 80.0, speed, std::f64::consts::PI);
    g.bench_function("steady state, 200 ft head wave", |b| {
        b.iter(|| steady_state(&m, wave, &opts).expect("runs"))
    });
    let omegas: Vec<f64> = (0..30).map(|i| 0.5 + 1.5 * i as f64 / 29.0).collect();
    g.bench_function("30-point sweep", |b| {
        b.iter(|| sweep(&m, speed, std::f64::consts::PI, 1.0 / 80.0, &omegas, &opts).expect("runs"))
    });
    g.finish();
}

criterion_group!(benches, nonlinear);
criterion_main!(benches);
