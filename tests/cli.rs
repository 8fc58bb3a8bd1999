//! End-to-end runs of the binary on the shipped files.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_acv-loads"))
}

/// A file without its provenance command line (CSV comment or JSON key).
fn without_command(text: &str) -> String {
    text.lines()
        .filter(|l| !l.starts_with("# command:") && !l.trim_start().starts_with("\"command\":"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn mission_runs_and_reruns_byte_identical() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    for out in [&a, &b] {
        let o = bin()
            .args(["mission", "missions/aalc.yaml", "-o"])
            .arg(out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    for f in [
        "envelopes_longitudinal.csv",
        "summary.json",
        "exceedance_midsection.csv",
        "slam.csv",
        "seaway_limit_longitudinal.csv",
    ] {
        // The two runs differ only in their command lines (`-o a`, `-o b`).
        let x = without_command(&std::fs::read_to_string(a.join(f)).unwrap());
        let y = without_command(&std::fs::read_to_string(b.join(f)).unwrap());
        assert!(x.len() > 100, "{f}");
        assert_eq!(x, y, "{f} differs between runs");
    }
    let env = std::fs::read_to_string(a.join("envelopes_longitudinal.csv")).unwrap();
    let header = env.lines().find(|l| !l.starts_with('#')).unwrap();
    assert!(
        header.starts_with("x_ft,shear_static_upper_side_lb"),
        "{header}"
    );
    assert!(
        header.contains("bending_moment_hog_lbft") && header.contains("bending_moment_sag_lbft")
    );
    // The hogging envelope lies above the sagging one at every station.
    let cols: Vec<&str> = header.split(',').collect();
    let hog = cols
        .iter()
        .position(|c| *c == "bending_moment_hog_lbft")
        .unwrap();
    let sag = cols
        .iter()
        .position(|c| *c == "bending_moment_sag_lbft")
        .unwrap();
    for line in env.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        let (h, s): (f64, f64) = (v[hog].parse().unwrap(), v[sag].parse().unwrap());
        assert!(h >= s, "{line}");
    }
    // No temporary directory is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn rao_long_waves_are_contoured() {
    let o = bin()
        .args([
            "rao",
            "data/craft/aalc-150.yaml",
            "--speed",
            "35kn",
            "--omega-min",
            "0.01",
            "--count",
            "2",
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    let heave = header.iter().position(|c| *c == "heave_amp_ft_ft").unwrap();
    let rel = header
        .iter()
        .position(|c| *c == "bow_rel_sub_amp_ft_ft")
        .unwrap();
    // ω = 0.01 rad/s: a 2 km wave; heave follows it (|z/η0| → 1), bow submergence → 0.
    assert!((first[heave] - 1.0).abs() < 1e-3, "{}", first[heave]);
    assert!(first[rel] < 1e-3, "{}", first[rel]);
}

#[test]
fn bad_inputs_get_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let craft = std::fs::read_to_string("data/craft/aalc-150.yaml").unwrap();
    let cases = [
        (
            craft.replace("  beam: 42 ", "  beam: 42\n  bogus: 1 "),
            "bogus",
        ),
        (
            craft.replace("length: 82.2 ", "length: \"82.2 kn\" "),
            "not a unit of length",
        ),
        (
            craft.replace(
                "uniform_weight_per_length: 1581.5",
                "uniform_weight_per_length: -1581.5",
            ),
            "must not be negative",
        ),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let p = dir.path().join(format!("c{i}.yaml"));
        std::fs::write(&p, text).unwrap();
        let o = bin().arg("craft").arg(&p).output().unwrap();
        assert!(!o.status.success());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "case {i}: {err}");
        assert!(
            err.contains(&format!("c{i}.yaml:")),
            "names the file with line: {err}"
        );
        assert!(!err.contains("panicked"));
    }
    let o = bin()
        .args(["static", "data/craft/aalc-150.yaml", "--weight", "nope"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("heavy, light"));
}

/// The shipped arctic mission runs end to end through the binary: terrain and water,
/// summary naming both regimes, envelopes closing at both free ends.
#[test]
fn asev_mission_runs_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("asev");
    let o = bin()
        .args(["mission", "missions/asev.yaml", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["mission"], "asev");
    let conds = std::fs::read_to_string(out.join("conditions.csv")).unwrap();
    assert!(conds.contains("on_cushion_terrain") && conds.contains("on_cushion_water"));
    let env = std::fs::read_to_string(out.join("envelopes_longitudinal.csv")).unwrap();
    let rows: Vec<Vec<f64>> = env
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').filter_map(|v| v.parse().ok()).collect())
        .collect();
    let peak = rows
        .iter()
        .flatten()
        .skip(1)
        .fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(peak > 1e5, "lb·ft-sized loads, {peak}");
    for end in [&rows[0], &rows[rows.len() - 1]] {
        for v in &end[1..] {
            assert!(v.abs() <= 1e-9 * peak, "free-end value {v} (peak {peak})");
        }
    }
}

#[test]
fn unwritable_output_directory_is_an_error_and_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("a-file");
    std::fs::write(&blocker, b"not a directory").unwrap();
    let target = blocker.join("out");
    let o = bin()
        .args(["mission", "missions/aalc.yaml", "-o"])
        .arg(&target)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("cannot create output directory"), "{err}");
    assert!(!err.contains("panicked"));
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "only the blocking file remains");
}

#[test]
fn compare_converts_missions_in_different_unit_systems() {
    let dir = tempfile::tempdir().unwrap();
    // The AALC mission on the SI craft file, with the mission itself in SI.
    let m = std::fs::read_to_string("missions/aalc.yaml").unwrap();
    let si = m
        .replace(
            "craft: ../data/craft/aalc-150.yaml",
            "craft: aalc-150-si.yaml",
        )
        .replace("units: us", "units: si")
        .replace("name: aalc", "name: aalc_si")
        .replace(
            "wave_height: [0, 1.64, 4.10, 8.20]      # ft",
            "wave_height: [0, 0.499872, 1.24968, 2.49936]",
        )
        .replace(
            "wave_height_edges: [0, 1.64, 4.10, 8.20]   # ft",
            "wave_height_edges: [0, 0.499872, 1.24968, 2.49936]",
        )
        .replace(
            "wave_height_edges: [0, 1.64, 4.10, 8.20]",
            "wave_height_edges: [0, 0.499872, 1.24968, 2.49936]",
        );
    assert!(
        si.lines()
            .filter(|l| !l.trim_start().starts_with('#'))
            .all(|l| !l.contains("8.20")),
        "every ft height converted"
    );
    std::fs::write(dir.path().join("aalc-si.yaml"), si).unwrap();
    std::fs::copy(
        "data/craft/aalc-150-si.yaml",
        dir.path().join("aalc-150-si.yaml"),
    )
    .unwrap();
    let out = dir.path().join("cmp");
    let o = bin()
        .args(["compare", "missions/aalc.yaml"])
        .arg(dir.path().join("aalc-si.yaml"))
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The same mission in the two unit systems: both envelopes, written in the first
    // mission's units, agree column by column.
    let csv = std::fs::read_to_string(out.join("envelopes_compare.csv")).unwrap();
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut checked = 0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        for (i, name) in header.iter().enumerate() {
            if let Some(rest) = name.strip_prefix("aalc_si_") {
                let j = header
                    .iter()
                    .position(|h| *h == format!("aalc_{rest}"))
                    .unwrap();
                let scale = v[j].abs().max(1.0);
                assert!(
                    (v[i] - v[j]).abs() <= 1e-6 * scale,
                    "{name}: {} vs {}",
                    v[i],
                    v[j]
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked} values compared");
}
