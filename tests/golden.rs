//! Golden outputs: the AALC and ASEV missions and their comparison, run through the binary on
//! the shipped files, against stored copies in `tests/golden/`.
//!
//! A physics change must show up here as a deliberate update of the stored copies:
//! `ACV_LOADS_BLESS=1 cargo test --test integration golden::` rewrites them, and the diff of
//! `tests/golden/` in the commit is the record of what moved.
//!
//! Text must match to the letter; numbers match within one unit of their last printed digit,
//! or 1e-12 relative, or 1e-11 of the largest magnitude of their column (CSV) or of their
//! unit group (JSON: a quantity's `value` by its sibling `unit`, a bare number by its key;
//! other text by line), so that reordered floating-point arithmetic passes and a changed
//! model does not. Round-off values (the
//! torsion of a symmetric craft in head seas, a free-end residual) are judged against their
//! column, not against themselves; a relative change (`relative_*` keys) against 1.
//!
//! Provenance lines that record the command line and input hashes (`# command:`, `# input`,
//! the JSON `provenance` object, report.html's `<tr data-provenance>` rows) and the
//! output-directory marker are not compared: they depend on where the test runs.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_acv-loads"))
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn bless() -> bool {
    std::env::var_os("ACV_LOADS_BLESS").is_some()
}

/// Runs `acv-loads ARGS -o OUT` and returns stdout with OUT replaced by `OUT`.
fn run(args: &[&str], out: &Path) -> String {
    let o = bin().args(args).arg("-o").arg(out).output().unwrap();
    assert!(
        o.status.success(),
        "acv-loads {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout)
        .unwrap()
        .replace(&out.display().to_string(), "OUT")
}

fn is_provenance_line(line: &str) -> bool {
    // report.html marks its version, command and input rows so.
    if line.starts_with("<tr data-provenance>") {
        return true;
    }
    let l = line.trim_start_matches('#').trim_start();
    // `acv-loads version:` too: it repeats the version of each file's first line, and
    // would make every release a golden update.
    line.starts_with('#')
        && (l.starts_with("command:")
            || l.starts_with("input")
            || l.starts_with("acv-loads version:"))
}

/// A token of a file: a number (with its printed resolution) or a run of other text.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    Text(String),
    Number { value: f64, resolution: f64 },
}

/// One unit in the last printed digit, for numbers printed with few significant digits
/// (`fmt_sig`'s four, the CSV's ten); zero for full-precision (JSON) numbers, which are
/// judged by the relative and group tolerances only.
fn printed_resolution(s: &str) -> f64 {
    let (mantissa, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (s, 0),
    };
    let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
    let significant = digits.trim_start_matches('0').len();
    if significant >= 15 {
        return 0.0;
    }
    // Small integers are counts and indices (216 conditions, condition 211): exact.
    if exp == 0 && !mantissa.contains('.') && significant < 4 {
        return 0.0;
    }
    let decimals = mantissa.split('.').nth(1).map_or(0, |d| d.len()) as i32;
    10f64.powi(exp - decimals)
}

fn tokens(line: &str) -> Vec<Token> {
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut text = String::new();
    let mut i = 0;
    while i < b.len() {
        let starts_number =
            b[i].is_ascii_digit() || (b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_digit());
        // A digit inside a word (`aalc-150`, `x2`, `v0.1`) is text.
        let word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
        let after_word = i > 0
            && (word(b[i - 1]) || (matches!(b[i - 1], b'-' | b'.') && i > 1 && word(b[i - 2])));
        if starts_number && !after_word {
            let mut j = i + 1;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            if j + 1 < b.len() && b[j] == b'.' && b[j + 1].is_ascii_digit() {
                j += 1;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
            }
            if j + 1 < b.len()
                && (b[j] == b'e' || b[j] == b'E')
                && (b[j + 1].is_ascii_digit()
                    || ((b[j + 1] == b'-' || b[j + 1] == b'+')
                        && j + 2 < b.len()
                        && b[j + 2].is_ascii_digit()))
            {
                j += 2;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
            }
            let s = &line[i..j];
            if !text.is_empty() {
                out.push(Token::Text(std::mem::take(&mut text)));
            }
            out.push(Token::Number {
                value: s.parse().unwrap(),
                resolution: printed_resolution(s),
            });
            i = j;
        } else {
            let ch = line[i..].chars().next().unwrap();
            text.push(ch);
            i += ch.len_utf8();
        }
    }
    if !text.is_empty() {
        out.push(Token::Text(text));
    }
    out
}

/// The group whose largest magnitude sets a number's round-off floor: for line
/// `line_index` of `lines`.
fn group_of(kind: FileKind, lines: &[String], line_index: usize, token_index: usize) -> String {
    match kind {
        // The CSV column: the token index on a data line (text and numbers alternate
        // with the commas, so the count of commas before it is the column).
        FileKind::Csv => format!("col{token_index}"),
        // A quantity's `value` by its unit (the sibling `"unit"` of the same object), a
        // bare number (count, index, probability, ratio) by its key.
        FileKind::Json => {
            let key = |l: &str| l.trim().split('"').nth(1).unwrap_or("").to_string();
            if key(&lines[line_index]) != "value" {
                return format!("json_key_{}", key(&lines[line_index]));
            }
            let is_unit = |l: &&String| key(l) == "unit";
            let object_start = lines[..line_index]
                .iter()
                .rposition(|l| l.trim_end().ends_with('{'))
                .unwrap_or(0);
            let object_end = line_index
                + lines[line_index..]
                    .iter()
                    .position(|l| l.trim_start().starts_with('}'))
                    .unwrap_or(lines.len() - line_index);
            let unit = lines[object_start..object_end]
                .iter()
                .find(is_unit)
                .map(|l| l.trim().split('"').nth(3).unwrap_or("").to_string())
                .unwrap_or_default();
            format!("json_unit_{unit}")
        }
        FileKind::Text => format!("line{line_index}"),
    }
}

#[derive(Clone, Copy, PartialEq)]
enum FileKind {
    Csv,
    Json,
    Text,
}

/// The lines of a file without its provenance (see the module documentation).
fn without_provenance(kind: FileKind, text: &str) -> Vec<String> {
    // Open braces and brackets of a `"provenance"` value still being skipped (it
    // nests: `inputs` is a list of objects).
    let mut depth = 0i64;
    let opens = |l: &str| {
        l.chars()
            .map(|c| match c {
                '{' | '[' => 1,
                '}' | ']' => -1,
                _ => 0,
            })
            .sum::<i64>()
    };
    text.lines()
        .filter(|l| {
            if kind == FileKind::Json {
                // Skip a `"provenance": { … }` object (or scalar) whole.
                if depth == 0 && l.trim_start().starts_with("\"provenance\"") {
                    depth = opens(l).max(0);
                    return false;
                }
                if depth > 0 {
                    depth += opens(l);
                    return false;
                }
            }
            !is_provenance_line(l)
        })
        .map(str::to_string)
        .collect()
}

fn file_kind(name: &str) -> FileKind {
    if name.ends_with(".csv") {
        FileKind::Csv
    } else if name.ends_with(".json") {
        FileKind::Json
    } else {
        FileKind::Text
    }
}

fn compare_text(name: &str, want: &str, got: &str) -> Vec<String> {
    let kind = file_kind(name);
    let keep = |text: &str| without_provenance(kind, text);
    let (want, got) = (keep(want), keep(got));
    if want.len() != got.len() {
        return vec![format!(
            "{name}: {} lines stored, {} now",
            want.len(),
            got.len()
        )];
    }
    // Round-off floors from the stored copy: the largest magnitude per group.
    let mut scale: BTreeMap<String, f64> = BTreeMap::new();
    let columns = |line: &str, t: &[Token], k: usize| -> usize {
        if kind == FileKind::Csv {
            // Commas in the text tokens before token k.
            t[..k]
                .iter()
                .map(|x| match x {
                    Token::Text(s) => s.matches(',').count(),
                    _ => 0,
                })
                .sum::<usize>()
                + usize::from(line.is_empty())
        } else {
            k
        }
    };
    let parsed: Vec<(Vec<Token>, Vec<Token>)> = want
        .iter()
        .zip(&got)
        .map(|(w, g)| (tokens(w), tokens(g)))
        .collect();
    for (li, (line, (tw, _))) in want.iter().zip(&parsed).enumerate() {
        for (k, t) in tw.iter().enumerate() {
            if let Token::Number { value, .. } = t {
                let g = group_of(kind, &want, li, columns(line, tw, k));
                // A relative change (`relative_*`: the rms change on halving the grid) is a
                // difference of two nearly equal quantities over one of them: its round-off
                // is relative to 1, not to itself.
                let unit = if g.starts_with("json_key_relative_") {
                    1.0
                } else {
                    0.0
                };
                let e = scale.entry(g).or_insert(unit);
                *e = e.max(value.abs());
            }
        }
    }
    let mut errors = Vec::new();
    for (li, (line, (tw, tg))) in want.iter().zip(&parsed).enumerate() {
        let mismatch = |why: String| {
            format!(
                "{name} line {}: {why}\n  stored: {line}\n  now:    {}",
                li + 1,
                got[li]
            )
        };
        if tw.len() != tg.len() {
            errors.push(mismatch("different shape".into()));
            continue;
        }
        for (k, (a, b)) in tw.iter().zip(tg).enumerate() {
            match (a, b) {
                (Token::Text(x), Token::Text(y)) if x == y => {}
                (
                    Token::Number {
                        value: x,
                        resolution: rx,
                    },
                    Token::Number {
                        value: y,
                        resolution: ry,
                    },
                ) => {
                    let floor = 1e-11 * scale[&group_of(kind, &want, li, columns(line, tw, k))];
                    // JSON numbers are shortest round-trip forms: a short one is exact.
                    let printed = if kind == FileKind::Json {
                        0.0
                    } else {
                        rx.max(*ry)
                    };
                    let tol = printed.max(1e-12 * x.abs().max(y.abs())).max(floor);
                    if (x - y).abs() > tol {
                        errors.push(mismatch(format!("{x} became {y} (tolerance {tol:e})")));
                    }
                }
                _ => errors.push(mismatch("text differs".into())),
            }
        }
    }
    errors
}

/// Compares (or, blessing, stores) every file of `out` and the console text.
fn check(case: &str, out: &Path, stdout: &str) {
    let stored = golden_dir().join(case);
    let mut files: Vec<(String, String)> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    files.push(("stdout.txt".into(), stdout.to_string()));
    files.sort();
    if bless() {
        let _ = std::fs::remove_dir_all(&stored);
        std::fs::create_dir_all(&stored).unwrap();
        // Stored without provenance: it names a temporary directory and input hashes.
        for (name, text) in &files {
            let mut lines = without_provenance(file_kind(name), text).join("\n");
            lines.push('\n');
            std::fs::write(stored.join(name), lines).unwrap();
        }
        return;
    }
    let mut stored_names: Vec<String> = std::fs::read_dir(&stored)
        .unwrap_or_else(|e| panic!("{}: {e}; bless with ACV_LOADS_BLESS=1", stored.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    stored_names.sort();
    let names: Vec<String> = files.iter().map(|(n, _)| n.clone()).collect();
    assert_eq!(
        names, stored_names,
        "{case}: the set of output files changed"
    );
    let mut errors = Vec::new();
    for (name, text) in &files {
        let want = std::fs::read_to_string(stored.join(name)).unwrap();
        errors.extend(compare_text(&format!("{case}/{name}"), &want, text));
    }
    assert!(
        errors.is_empty(),
        "{} differences from tests/golden/{case} (if the change is deliberate, bless with \
         ACV_LOADS_BLESS=1 cargo test --test integration golden:: and commit the diff):\n{}",
        errors.len(),
        errors
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn aalc_mission_matches_its_golden_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("aalc");
    let stdout = run(&["mission", "missions/aalc.yaml"], &out);
    check("aalc", &out, &stdout);
}

#[test]
fn asev_mission_matches_its_golden_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("asev");
    let stdout = run(&["mission", "missions/asev.yaml"], &out);
    check("asev", &out, &stdout);
}

#[test]
fn compare_matches_its_golden_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("compare");
    let stdout = run(
        &["compare", "missions/aalc.yaml", "missions/asev.yaml"],
        &out,
    );
    check("compare", &out, &stdout);
}

/// The comparator itself: it must pass round-off and refuse a real change, or the golden
/// tests above assert nothing.
#[test]
fn comparator_passes_round_off_and_catches_a_changed_value() {
    let stored = "x_ft,bending_lbft,torsion_lbft\n0,1234567.891,1.5e-9\n41.1,-2345678.901,2.0e6\n";
    // Last-digit flips and round-off-sized torsion change: equal.
    let same = "x_ft,bending_lbft,torsion_lbft\n0,1234567.892,-3.1e-9\n41.1,-2345678.901,2.0e6\n";
    assert!(compare_text("a.csv", stored, same).is_empty());
    // A change in the sixth digit: caught.
    let moved = "x_ft,bending_lbft,torsion_lbft\n0,1234577.891,1.5e-9\n41.1,-2345678.901,2.0e6\n";
    assert_eq!(compare_text("a.csv", stored, moved).len(), 1);
    // A renamed column: caught.
    let renamed = stored.replace("torsion_lbft", "torsion_nm");
    assert_eq!(compare_text("a.csv", stored, &renamed).len(), 1);
    // JSON: full-precision numbers within 1e-12 relative pass, 1e-9 does not.
    let j = "{\n  \"peak_lbft\": 15215263.960648496,\n  \"t_s\": 0.5\n}\n";
    let j_round = "{\n  \"peak_lbft\": 15215263.960648500,\n  \"t_s\": 0.5\n}\n";
    let j_moved = "{\n  \"peak_lbft\": 15215263.98,\n  \"t_s\": 0.5\n}\n";
    assert!(compare_text("s.json", j, j_round).is_empty());
    assert_eq!(compare_text("s.json", j, j_moved).len(), 1);
    // Provenance is skipped.
    let p = "# acv-loads 0.1.0\n# command: acv-loads mission a.yaml\nx\n";
    let q = "# acv-loads 0.1.0\n# command: acv-loads mission /tmp/b.yaml\nx\n";
    assert!(compare_text("p.csv", p, q).is_empty());
    // Words with digits are text: `aalc-150` vs `aalc-151` is a change; so is a count.
    assert_eq!(
        compare_text("t.txt", "craft aalc-150\n", "craft aalc-151\n").len(),
        1
    );
    assert_eq!(
        compare_text("t.txt", "216 conditions\n", "217 conditions\n").len(),
        1
    );
    // A four-digit table value may flip in its last printed digit.
    assert!(compare_text("t.txt", "slam 574682 lb\n", "slam 574683 lb\n").is_empty());
}
