//! Full AALC and ASEV mission runs (every condition × frequency × station), and one
//! condition's spectral integration. `cargo bench` prints conditions/s; the issue note
//! reports conditions × frequencies × stations per second from these.

mod common;

use common::load;
use criterion::{criterion_group, criterion_main, Criterion};

fn missions(c: &mut Criterion) {
    let mut g = c.benchmark_group("mission");
    g.sample_size(10);
    for name in ["missions/aalc.yaml", "missions/asev.yaml"] {
        let m = load(name);
        g.bench_function(name, |b| b.iter(|| m.run(&|_, _| {}).expect("runs")));
    }
    g.finish();
}

fn one_thread(c: &mut Criterion) {
    // The target: the full AALC mission well under one second on one core.
    let m = load("missions/aalc.yaml");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let mut g = c.benchmark_group("mission_one_core");
    g.sample_size(10);
    g.bench_function("missions/aalc.yaml", |b| {
        b.iter(|| pool.install(|| m.run(&|_, _| {}).expect("runs")))
    });
    g.finish();
}

fn equal_work(c: &mut Criterion) {
    // Issue 12: the equal-work mission (360 conditions x 396 frequencies x 61 stations), its
    // seaway part and the full run, one thread; `benches/compare-main.sh` puts the same
    // numbers side by side with main, `benches/callgrind.sh` counts instructions.
    let m = load(common::EQUAL_WORK);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let mut g = c.benchmark_group("equal_work_one_core");
    g.sample_size(10);
    g.bench_function("seaway", |b| {
        b.iter(|| pool.install(|| common::seaway_part(&m)))
    });
    g.bench_function("full", |b| {
        b.iter(|| pool.install(|| m.run(&|_, _| {}).expect("runs")))
    });
    g.finish();
}

criterion_group!(benches, missions, one_thread, equal_work);
criterion_main!(benches);
