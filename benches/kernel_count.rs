//! One pass of the equal-work mission for instruction counting (valgrind/callgrind) and
//! repeated wall-clock timing, without criterion's own work in the count:
//!
//! `kernel_count seaway|full [repeats] [threads]` prints the best wall time of `repeats` runs
//! and ns per (condition × frequency × station). `benches/callgrind.sh` runs it under
//! callgrind and divides the instruction count by the cells.

mod common;

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let what = args
        .first()
        .map(String::as_str)
        .unwrap_or("seaway")
        .to_string();
    let repeats: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let threads: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let path = std::env::var("EQUAL_WORK").unwrap_or_else(|_| common::EQUAL_WORK.into());
    let m = common::load(&path);
    let (nc, nf, ns) = common::cells(&m);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    let mut best = f64::INFINITY;
    let mut best_cpu = f64::INFINITY;
    for _ in 0..repeats {
        let t = std::time::Instant::now();
        let c = cpu_seconds();
        pool.install(|| match what.as_str() {
            "seaway" => {
                std::hint::black_box(common::seaway_part(&m));
            }
            "full" => {
                std::hint::black_box(m.run(&|_, _| {}).expect("runs"));
            }
            other => panic!("unknown mode {other}: seaway or full"),
        });
        best = best.min(t.elapsed().as_secs_f64());
        best_cpu = best_cpu.min(cpu_seconds() - c);
    }
    let cells = (nc * nf * ns) as f64;
    println!(
        "{what} {path}: {nc} conditions x {nf} frequencies x {ns} stations, {threads} thread(s), best of {repeats}: cpu {:.3} s = {:.2} ns per cell (wall {:.3} s = {:.2} ns per cell)",
        best_cpu,
        best_cpu * 1e9 / cells,
        best,
        best * 1e9 / cells
    );
}

/// CPU time of the whole process (all threads), s, from /proc/self/stat (10 ms ticks): on a
/// shared machine the wall time counts the other tenants' work too.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| {
        f.get(i)
            .and_then(|s| s.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    (ticks(11) + ticks(12)) / 100.0
}
