//! Full AALC and ASEV mission runs (every condition × frequency × station), and one
//! condition's spectral integration. `cargo bench` prints conditions/s; the issue note
//! reports conditions × frequencies × stations per second from these.

use acv_loads::mission::Mission;
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;

fn load(path: &str) -> Mission {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    let text = std::fs::read_to_string(&p).expect("shipped mission");
    let dir = p.parent().expect("missions/").to_path_buf();
    let mut resolve = |rel: &str| {
        let f = dir.join(rel);
        std::fs::read_to_string(&f)
            .map(|t| (f.display().to_string(), t))
            .map_err(|e| e.to_string())
    };
    Mission::from_yaml(path, &text, &mut resolve).expect("shipped mission validates")
}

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

criterion_group!(benches, missions, one_thread);
criterion_main!(benches);
