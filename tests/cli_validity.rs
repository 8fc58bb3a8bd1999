//! Issue 9: the linear-model validity warnings of a mission also come from `response`
//! (42.7 psf rms cushion pressure on a mean of 92.7 psf at 35 kn, Hs 4 ft passed without a
//! word).

use std::process::Command;

fn response(hs: &str) -> (String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_acv-loads"))
        .args([
            "response",
            "data/craft/aalc-150.yaml",
            "--speed",
            "35kn",
            "--hs",
            hs,
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn response_warns_where_the_linear_model_is_doubtful() {
    let (out, err) = response("4ft");
    assert!(
        err.contains("warning: the rms cushion pressure") && err.contains("mean cushion pressure"),
        "{err}"
    );
    assert!(
        !out.contains("warning"),
        "warnings on stderr, results on stdout"
    );
    // A higher sea also breaks the relative-motion criterion the mission uses.
    let (_, err) = response("12ft");
    assert!(
        err.contains("a quarter of the skirt depth (5.000 ft / 4 = 1.250 ft)"),
        "{err}"
    );
    // A low sea passes silently.
    let (_, err) = response("0.5ft");
    assert!(err.is_empty(), "{err}");
}
