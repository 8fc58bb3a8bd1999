//! Station lists on the command line: `--stations-at x1,x2,…` and
//! `--transverse-stations-at y1,…` for `response`, `static` and `tf --all-stations`
//! (values with units, or plain numbers in the craft file's units; both ends, the
//! mid-section and the c.g. are added as for counts), and their errors.

use std::process::{Command, Output};

const CRAFT: &str = "data/craft/aalc-150.yaml";
/// AALC-150: L = 82.2 ft, B = 42 ft; heavy c.g. (`acv-loads craft`) 41.2469 ft from the aft edge.
const L_FT: f64 = 82.2;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_acv-loads"))
        .args(args)
        .output()
        .unwrap()
}

fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

fn err(args: &[&str]) -> String {
    let o = run(args);
    assert!(!o.status.success(), "{args:?} was accepted");
    String::from_utf8(o.stderr).unwrap()
}

/// The CSV tables of a text (blank-line separated; `#` lines skipped): header, numeric rows.
fn tables(text: &str) -> Vec<(Vec<String>, Vec<Vec<f64>>)> {
    text.split("\n\n")
        .map(|t| {
            let mut lines = t.lines().filter(|l| !l.starts_with('#') && !l.is_empty());
            let header = lines.next().unwrap().split(',').map(String::from).collect();
            let rows = lines
                .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
                .collect();
            (header, rows)
        })
        .collect()
}

/// Same headers, same row count, every value within 1e-9 of its column's largest magnitude.
fn assert_tables_match(a: &str, b: &str) {
    let (ta, tb) = (tables(a), tables(b));
    assert_eq!(ta.len(), tb.len());
    for ((ha, ra), (hb, rb)) in ta.iter().zip(&tb) {
        assert_eq!(ha, hb);
        assert_eq!(ra.len(), rb.len(), "{ha:?}: {ra:?} vs {rb:?}");
        for j in 0..ha.len() {
            let top = ra.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
            for (x, y) in ra.iter().zip(rb) {
                assert!(
                    (x[j] - y[j]).abs() <= 1e-9 * top + 1e-12,
                    "{}: {} vs {}",
                    ha[j],
                    x[j],
                    y[j]
                );
            }
        }
    }
}

/// The distinct stations of a `tf --all-stations` table for one load.
fn tf_stations(text: &str, load: &str) -> Vec<f64> {
    let h: Vec<&str> = text
        .lines()
        .find(|l| !l.starts_with('#'))
        .unwrap()
        .split(',')
        .collect();
    let (li, si) = (
        h.iter().position(|c| *c == "load").unwrap(),
        h.iter().position(|c| *c == "station_ft").unwrap(),
    );
    let mut v: Vec<f64> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|c| c[li] == load)
        .map(|c| c[si].parse().unwrap())
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// `static --stations-at` listing the interior stations of `--stations 11` (in ft, plain
/// and in m) and `--transverse-stations-at` those of `--transverse-stations 5` give the
/// same tables: the ends, mid-section, centreline and c.g. are added to a list.
#[test]
fn static_station_lists_equal_the_counts_where_they_coincide() {
    let counts = ok(&[
        "static",
        CRAFT,
        "--stations",
        "11",
        "--transverse-stations",
        "5",
    ]);
    let lists = ok(&[
        "static",
        CRAFT,
        "--stations-at",
        "8.22ft,16.44,24.66 ft,32.88,41.1,49.32,57.54,65.76,22.549104m",
        "--transverse-stations-at",
        "-10.5ft,3.2004m",
    ]);
    assert_tables_match(&counts, &lists);
    assert_eq!(
        tables(&lists)[0].1.len(),
        11 + 1,
        "11 stations and the c.g."
    );
}

/// A plain number is in the craft file's units (ft for this craft), whatever `--units`
/// says about the output.
#[test]
fn plain_station_numbers_are_in_the_craft_files_units() {
    let si = ok(&["static", CRAFT, "--units", "si", "--stations-at", "10"]);
    let (h, rows) = &tables(&si)[0];
    assert_eq!(h[0], "x_m");
    let xs: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(
        xs.iter().any(|x| (x - 3.048).abs() < 1e-9),
        "10 ft = 3.048 m expected among {xs:?}"
    );
    let a = ok(&["static", CRAFT, "--stations-at", "10"]);
    let b = ok(&["static", CRAFT, "--stations-at", "3.048m"]);
    assert_tables_match(&a, &b);
}

/// `response -o` and `tf --all-stations` write the listed stations plus both ends, the
/// mid-section and the c.g. (across: both sides and the centreline).
#[test]
fn response_and_tf_all_stations_take_station_lists() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rms.csv");
    ok(&[
        "response",
        CRAFT,
        "--speed",
        "35kn",
        "--hs",
        "4ft",
        "--stations-at",
        "10ft,60",
        "--transverse-stations-at",
        "-5ft",
        "-o",
        out.to_str().unwrap(),
    ]);
    let lon = std::fs::read_to_string(&out).unwrap();
    let tra = std::fs::read_to_string(dir.path().join("rms_transverse.csv")).unwrap();
    let first = |t: &str| -> Vec<f64> { tables(t)[0].1.iter().map(|r| r[0]).collect() };
    let want_x = [0.0, 10.0, L_FT / 2.0, 41.2469, 60.0, L_FT];
    let got_x = first(&lon);
    assert_eq!(got_x.len(), want_x.len(), "{got_x:?}");
    for (g, w) in got_x.iter().zip(&want_x) {
        assert!((g - w).abs() < 1e-4, "{got_x:?}");
    }
    assert_eq!(first(&tra), vec![-21.0, -5.0, 0.0, 21.0]);

    let tf = ok(&[
        "tf",
        CRAFT,
        "--speed",
        "35kn",
        "--all-stations",
        "--count",
        "2",
        "--stations-at",
        "10ft,60",
        "--transverse-stations-at",
        "-5ft",
    ]);
    let sx = tf_stations(&tf, "bending");
    assert_eq!(sx.len(), want_x.len(), "{sx:?}");
    for (g, w) in sx.iter().zip(&want_x) {
        assert!((g - w).abs() < 1e-4, "{sx:?}");
    }
    assert_eq!(
        tf_stations(&tf, "transverse_bending"),
        vec![-21.0, -5.0, 0.0, 21.0]
    );
}

/// Stations outside the hull name the option, the value and the bounds; a wrong unit, a
/// count beside a list of the same direction, and station options on `tf` without
/// `--all-stations` are refused.
#[test]
fn bad_station_lists_are_clear_errors() {
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["static", CRAFT, "--stations-at", "10ft,90ft"],
            vec![
                "--stations-at `90ft`",
                "x = 90",
                "outside the hull",
                "0 to 82.2 ft from the aft edge",
            ],
        ),
        (
            vec!["static", CRAFT, "--transverse-stations-at", "-22ft"],
            vec![
                "--transverse-stations-at `-22ft`",
                "y = -22",
                "-21 to 21 ft from the centreline",
            ],
        ),
        (
            vec!["static", CRAFT, "--stations-at", "10kn"],
            vec!["--stations-at `10kn`", "not a unit of length"],
        ),
        (
            vec!["static", CRAFT, "--stations-at", "10ft", "--stations", "5"],
            vec!["--stations-at", "cannot be used with", "--stations"],
        ),
        (
            vec![
                "static",
                CRAFT,
                "--stations",
                "1",
                "--transverse-stations-at",
                "0",
            ],
            vec!["--stations 1", "from 2 (both ends) to 1001"],
        ),
        (
            vec!["tf", CRAFT, "--speed", "35kn", "--stations-at", "10ft"],
            vec!["--all-stations", "--station"],
        ),
    ];
    for (args, needles) in cases {
        let e = err(&args);
        for n in needles {
            assert!(e.contains(n), "{args:?}: `{e}` should mention `{n}`");
        }
    }
}
