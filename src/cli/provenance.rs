//! What every written file records about how it was made: the program version, the full
//! command line, the input files with their SHA-256, and (for the frequency commands) the
//! condition. Deterministic: no timestamps, so the same inputs give byte-identical files.
//!
//! CSV files get comment lines after their first line (which stays as it was):
//! `# acv-loads version: …`, `# command: …`, `# input: PATH sha256 HEX`, `# condition: …`.
//! JSON files get a `provenance` object as their first key. A comparison of outputs across
//! runs skips the lines starting `# command:`/`# input:` and the `provenance` key.

use super::output::sha256_hex;
use std::path::PathBuf;

/// An input file as it was read: its path as given, and the SHA-256 of the bytes read.
#[derive(Debug, Clone)]
pub struct Input {
    pub path: PathBuf,
    pub sha256: String,
}

impl Input {
    pub fn new(path: PathBuf, bytes: &[u8]) -> Input {
        Input {
            path,
            sha256: sha256_hex(bytes),
        }
    }
}

#[derive(Debug, Clone)]
pub struct Provenance {
    pub version: String,
    pub command: String,
    pub inputs: Vec<Input>,
    /// Speed, heading, weight condition and sea state, where one applies.
    pub condition: Option<String>,
}

/// One argument as a shell would need it typed.
fn shell_quote(a: &str) -> String {
    let plain = !a.is_empty()
        && a.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_./=:,+@%".contains(&b));
    if plain {
        a.to_string()
    } else {
        format!("'{}'", a.replace('\'', "'\\''"))
    }
}

/// The command line of this run, with the program named `acv-loads` (however it was
/// started: the path to the binary says nothing about the result).
pub fn command_line() -> String {
    let mut parts = vec!["acv-loads".to_string()];
    parts.extend(
        std::env::args_os()
            .skip(1)
            .map(|a| shell_quote(&a.to_string_lossy())),
    );
    parts.join(" ")
}

impl Provenance {
    pub fn new(inputs: Vec<Input>, condition: Option<String>) -> Provenance {
        Provenance {
            version: env!("CARGO_PKG_VERSION").to_string(),
            command: command_line(),
            inputs,
            condition,
        }
    }

    /// The comment lines (without `# `).
    pub fn lines(&self) -> Vec<String> {
        let mut out = vec![
            format!("acv-loads version: {}", self.version),
            format!("command: {}", self.command),
        ];
        for i in &self.inputs {
            out.push(format!("input: {} sha256 {}", i.path.display(), i.sha256));
        }
        if let Some(c) = &self.condition {
            out.push(format!("condition: {c}"));
        }
        out
    }

    /// CSV bytes with the provenance comments after the first line (when it is a comment;
    /// before the column header otherwise).
    pub fn csv(&self, bytes: &[u8]) -> Vec<u8> {
        let at = if bytes.first() == Some(&b'#') {
            bytes
                .iter()
                .position(|&b| b == b'\n')
                .map_or(bytes.len(), |i| i + 1)
        } else {
            0
        };
        let mut out = bytes[..at].to_vec();
        if at == bytes.len() && at > 0 && bytes[at - 1] != b'\n' {
            out.push(b'\n');
        }
        for l in self.lines() {
            out.extend_from_slice(format!("# {l}\n").as_bytes());
        }
        out.extend_from_slice(&bytes[at..]);
        out
    }

    pub fn json_value(&self) -> serde_json::Value {
        let mut v = serde_json::json!({
            "version": self.version,
            "command": self.command,
            "inputs": self.inputs.iter().map(|i| serde_json::json!({
                "path": i.path.display().to_string(),
                "sha256": i.sha256,
            })).collect::<Vec<_>>(),
        });
        if let Some(c) = &self.condition {
            v["condition"] = serde_json::Value::String(c.clone());
        }
        v
    }

    /// A pretty-printed JSON object with `"provenance"` added as its first key; every
    /// other byte as it was. Anything but an object is returned unchanged.
    pub fn json(&self, bytes: &[u8]) -> Vec<u8> {
        if !bytes.starts_with(b"{\n") {
            return bytes.to_vec();
        }
        let body = serde_json::to_string_pretty(&self.json_value()).unwrap_or_default();
        let indented = body.replace('\n', "\n  ");
        let empty = bytes[2..]
            .iter()
            .all(|b| b.is_ascii_whitespace() || *b == b'}');
        let mut out = b"{\n".to_vec();
        out.extend_from_slice(format!("  \"provenance\": {indented}").as_bytes());
        out.extend_from_slice(if empty { b"\n" } else { b",\n" });
        out.extend_from_slice(&bytes[2..]);
        out
    }

    /// A file's bytes with its provenance, by the file's kind (CSV and JSON; others as
    /// they are).
    pub fn apply(&self, name: &str, bytes: Vec<u8>) -> Vec<u8> {
        if name.ends_with(".csv") {
            self.csv(&bytes)
        } else if name.ends_with(".json") {
            self.json(&bytes)
        } else {
            bytes
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> Provenance {
        Provenance {
            version: "9.9".into(),
            command: "acv-loads x".into(),
            inputs: vec![Input::new("a.yaml".into(), b"abc")],
            condition: Some("speed 1 kn".into()),
        }
    }

    #[test]
    fn csv_keeps_the_first_line_first() {
        let out = String::from_utf8(p().csv(b"# title\na,b\n1,2\n")).unwrap();
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines[0], "# title");
        assert_eq!(lines[1], "# acv-loads version: 9.9");
        assert_eq!(lines[2], "# command: acv-loads x");
        assert!(lines[3].starts_with("# input: a.yaml sha256 ba7816bf"));
        assert_eq!(lines[4], "# condition: speed 1 kn");
        assert_eq!(&lines[5..], ["a,b", "1,2"]);
    }

    #[test]
    fn json_stays_valid_and_keeps_its_keys() {
        let orig = b"{\n  \"a\": 1,\n  \"b\": [\n    2\n  ]\n}\n";
        let out = p().json(orig);
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["a"], 1);
        assert_eq!(v["provenance"]["version"], "9.9");
        assert_eq!(v["provenance"]["inputs"][0]["path"], "a.yaml");
        assert!(String::from_utf8(out)
            .unwrap()
            .ends_with("  \"a\": 1,\n  \"b\": [\n    2\n  ]\n}\n"));
    }

    #[test]
    fn arguments_are_quoted_for_a_shell() {
        assert_eq!(shell_quote("35kn"), "35kn");
        assert_eq!(shell_quote("one cell.yaml"), "'one cell.yaml'");
        assert_eq!(shell_quote("it's"), "'it'\\''s'");
    }
}
