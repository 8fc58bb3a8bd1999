//! Issue 9, traceability: `summary.json` and every CSV record the program version, the full
//! command line, the input files with their SHA-256, and for `response`/`rao`/`tf` the
//! speed, heading, weight condition and sea state. Nothing else in the files changes.

use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_acv-loads"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn sha(p: &Path) -> String {
    Sha256::digest(std::fs::read(p).unwrap())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn run_in(dir: &Path, args: &[&str]) {
    let o = bin().current_dir(dir).args(args).output().unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The provenance comment lines of a CSV (those right after its first line).
fn provenance_lines(csv: &str) -> Vec<&str> {
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("# "), "first line kept: {}", lines[0]);
    assert!(
        !lines[0].starts_with("# acv-loads version:"),
        "the first line is the file's own"
    );
    lines[1..]
        .iter()
        .take_while(|l| {
            [
                "# acv-loads version:",
                "# command:",
                "# input:",
                "# condition:",
            ]
            .iter()
            .any(|p| l.starts_with(p))
        })
        .copied()
        .collect()
}

fn check_csv(file: &Path, command: &str, inputs: &[(&str, &Path)], condition: &[&str]) {
    let text = std::fs::read_to_string(file).unwrap();
    let p = provenance_lines(&text);
    let name = file.display();
    assert_eq!(
        p[0],
        format!("# acv-loads version: {}", env!("CARGO_PKG_VERSION")),
        "{name}"
    );
    assert_eq!(p[1], format!("# command: {command}"), "{name}");
    for (shown, path) in inputs {
        let want = format!("# input: {shown} sha256 {}", sha(path));
        assert!(p.contains(&want.as_str()), "{name}: {want} not in {p:#?}");
    }
    let cond = p.iter().find(|l| l.starts_with("# condition:"));
    if condition.is_empty() {
        assert!(cond.is_none(), "{name}: {cond:?}");
    } else {
        let cond = cond.unwrap_or_else(|| panic!("{name}: no condition line"));
        for c in condition {
            assert!(cond.contains(c), "{name}: `{c}` not in {cond}");
        }
    }
}

#[test]
fn every_csv_and_summary_records_version_command_inputs_and_condition() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let craft_src = root().join("data/craft/aalc-150.yaml");
    std::fs::copy(&craft_src, d.join("c.yaml")).unwrap();
    let c = d.join("c.yaml");
    let cases: &[(&[&str], &[&str], &[&str])] = &[
        (
            &[
                "rao",
                "c.yaml",
                "--speed",
                "35kn",
                "--heading",
                "135",
                "-o",
                "rao.csv",
            ],
            &["rao.csv"],
            &["35.00 kn", "heading 135 deg", "weight condition `heavy`"],
        ),
        (
            &[
                "response",
                "c.yaml",
                "--speed",
                "35kn",
                "--hs",
                "4ft",
                "--weight",
                "light",
                "--spectrum",
                "jonswap",
                "--tp",
                "7",
                "-o",
                "resp.csv",
            ],
            &["resp.csv", "resp_transverse.csv"],
            &[
                "35.00 kn",
                "heading 180 deg",
                "weight condition `light`",
                "JONSWAP Hs 4 ft Tp 7 s gamma 3.3",
            ],
        ),
        (
            &["static", "c.yaml", "--weight", "heavy", "-o", "static.csv"],
            &["static.csv", "static_transverse.csv"],
            &["weight condition `heavy`"],
        ),
        (
            &[
                "tf",
                "c.yaml",
                "--speed",
                "20kn",
                "--heading",
                "90",
                "-o",
                "tf.csv",
            ],
            &["tf.csv"],
            &["20.00 kn", "heading 90 deg", "weight condition `heavy`"],
        ),
        (
            &[
                "tf",
                "c.yaml",
                "--speed",
                "20kn",
                "--all-stations",
                "--stations",
                "3",
                "--transverse-stations",
                "3",
                "-o",
                "tfall.csv",
            ],
            &["tfall.csv"],
            &["20.00 kn", "heading 180 deg"],
        ),
    ];
    for (args, files, cond) in cases {
        run_in(d, args);
        let command = format!("acv-loads {}", args.join(" "));
        for f in *files {
            check_csv(&d.join(f), &command, &[("c.yaml", &c)], cond);
        }
    }

    // A mission: every CSV, and summary.json under `provenance`.
    let m = root().join("missions/aalc.yaml");
    let out = d.join("out");
    let o = bin()
        .arg("mission")
        .arg(&m)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let command = format!("acv-loads mission {} -o {}", m.display(), out.display());
    let craft_shown = root().join("missions/../data/craft/aalc-150.yaml");
    let inputs = [
        (m.display().to_string(), m.clone()),
        (craft_shown.display().to_string(), craft_src.clone()),
    ];
    let inputs: Vec<(&str, &Path)> = inputs
        .iter()
        .map(|(s, p)| (s.as_str(), p.as_path()))
        .collect();
    let mut csvs = 0;
    for e in std::fs::read_dir(&out).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "csv") {
            check_csv(&p, &command, &inputs, &[]);
            csvs += 1;
        }
    }
    assert!(csvs >= 6, "{csvs} CSVs");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let p = &v["provenance"];
    assert_eq!(p["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(p["command"], command.as_str());
    assert_eq!(p["inputs"][0]["path"], m.display().to_string());
    assert_eq!(p["inputs"][0]["sha256"], sha(&m).as_str());
    assert_eq!(p["inputs"][1]["sha256"], sha(&craft_src).as_str());
    assert_eq!(v["mission"], "aalc", "the summary itself is unchanged");
}

/// Same inputs, same command: byte-identical files (no timestamps).
#[test]
fn provenance_is_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "rao",
        "data/craft/aalc-150.yaml",
        "--speed",
        "35kn",
        "--count",
        "3",
    ];
    let a = bin().args(args).output().unwrap();
    let b = bin().args(args).output().unwrap();
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
    // Standard output carries it too.
    let text = String::from_utf8(a.stdout).unwrap();
    assert!(text
        .contains("\n# command: acv-loads rao data/craft/aalc-150.yaml --speed 35kn --count 3\n"));
    drop(dir);
}
