//! Minimal SVG line plots of envelopes (deterministic text, so snapshot-testable).

use super::mission::{Comparison, MissionReport};
use crate::loads::LoadKind;
use crate::mission::run::kind_index;
use crate::units::Dim;
use std::fmt::Write;

const W: f64 = 860.0;
const H: f64 = 440.0;
/// Margins: left (tick labels and axis title), right (legend), top (title), bottom.
const LEFT: f64 = 100.0;
const RIGHT: f64 = 190.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 55.0;
const COLOURS: [&str; 6] = [
    "steelblue",
    "firebrick",
    "forestgreen",
    "purple",
    "darkorange",
    "grey",
];

struct Series<'a> {
    name: String,
    x: &'a [f64],
    y: Vec<f64>,
}

/// XML-escapes a label.
fn esc(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn svg(title: &str, x_label: &str, y_label: &str, series: &[Series]) -> String {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64, 0.0f64);
    for s in series {
        for (&x, &y) in s.x.iter().zip(&s.y) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        x1 = x0 + 1.0;
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y1 = y0 + 1.0;
    }
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| TOP + ph - (y - y0) / (y1 - y0) * ph;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="24" text-anchor="middle" font-size="14">{}</text>"#,
        LEFT + pw / 2.0,
        esc(title)
    );
    let _ = writeln!(
        s,
        r#"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="grey"/>"#
    );
    let _ = writeln!(
        s,
        r#"<line x1="{LEFT}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="black"/>"#,
        py(0.0),
        LEFT + pw,
        py(0.0)
    );
    for i in 0..=4 {
        let f = i as f64 / 4.0;
        let (xv, yv) = (x0 + f * (x1 - x0), y0 + f * (y1 - y0));
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            px(xv),
            TOP + ph + 18.0,
            super::tables::fmt_sig(xv)
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            LEFT - 6.0,
            py(yv) + 4.0,
            super::tables::fmt_sig(yv)
        );
        let _ = writeln!(
            s,
            r#"<line x1="{LEFT}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="gainsboro"/>"#,
            py(yv),
            LEFT + pw,
            py(yv)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        H - 12.0,
        esc(x_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{:.1}" transform="rotate(-90 18 {:.1})" text-anchor="middle">{}</text>"#,
        TOP + ph / 2.0,
        TOP + ph / 2.0,
        esc(y_label)
    );
    for (k, ser) in series.iter().enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        let pts: Vec<String> = ser
            .x
            .iter()
            .zip(&ser.y)
            .map(|(&x, &y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline fill="none" stroke="{c}" stroke-width="1.8" points="{}"/>"#,
            pts.join(" ")
        );
        let ly = TOP + 14.0 + 18.0 * k as f64;
        let lx = LEFT + pw + 14.0;
        let _ = writeln!(
            s,
            r#"<line x1="{lx}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{c}" stroke-width="2.5"/>"#,
            ly - 4.0,
            lx + 22.0,
            ly - 4.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{ly:.1}" fill="black">{}</text>"#,
            lx + 28.0,
            esc(&ser.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// One mission's envelope of `kind` with each component visible.
pub fn envelope_svg(rep: &MissionReport, kind: LoadKind) -> String {
    let u = rep.units;
    let k = kind_index(kind);
    let lim = &rep.limits;
    let conv = |v: &[f64]| {
        v.iter()
            .map(|x| kind.dim().from_si(*x, u))
            .collect::<Vec<_>>()
    };
    let xs: Vec<f64> = rep
        .result
        .stations_x_m
        .iter()
        .map(|x| Dim::Length.from_si(*x, u))
        .collect();
    let e = &lim.envelopes[k];
    let series = vec![
        Series {
            name: "upper".into(),
            x: &xs,
            y: conv(&e.upper),
        },
        Series {
            name: "lower".into(),
            x: &xs,
            y: conv(&e.lower),
        },
        Series {
            name: "static".into(),
            x: &xs,
            y: conv(&lim.static_upper[k]),
        },
        Series {
            name: "quasi-static slam".into(),
            x: &xs,
            y: conv(&lim.quasi_static[k]),
        },
        Series {
            name: "dynamic slam".into(),
            x: &xs,
            y: conv(&lim.dynamic[k]),
        },
        Series {
            name: format!("seaway 1/{} h", super::num(rep.mission.return_period_h)),
            x: &xs,
            y: conv(rep.result.level(kind)),
        },
    ];
    svg(
        &format!(
            "{}: {} envelope (rule {})",
            rep.mission.name,
            kind.name(),
            rep.mission.combination.name()
        ),
        &format!("x from aft edge ({})", Dim::Length.label(u)),
        &format!("{} ({})", kind.name(), kind.dim().label(u)),
        &series,
    )
}

/// Two missions' envelopes of `kind` overlaid, on fractions of the length.
pub fn compare_svg(c: &Comparison, kind: LoadKind) -> String {
    let u = c.a.units;
    let mut series = Vec::new();
    let xa: Vec<f64> =
        c.a.result
            .stations_x_m
            .iter()
            .map(|x| x / c.a.mission.craft.length_m)
            .collect();
    let xb: Vec<f64> =
        c.b.result
            .stations_x_m
            .iter()
            .map(|x| x / c.b.mission.craft.length_m)
            .collect();
    for (rep, xs) in [(c.a, &xa), (c.b, &xb)] {
        let (up, lo) = rep.envelope(kind);
        let conv = |v: &[f64]| {
            v.iter()
                .map(|x| kind.dim().from_si(*x, u))
                .collect::<Vec<_>>()
        };
        series.push(Series {
            name: format!("{} upper", rep.mission.name),
            x: xs,
            y: conv(up),
        });
        series.push(Series {
            name: format!("{} lower", rep.mission.name),
            x: xs,
            y: conv(lo),
        });
    }
    svg(
        &format!(
            "{} envelopes: {} vs {}",
            kind.name(),
            c.a.mission.name,
            c.b.mission.name
        ),
        "x / L from aft edge",
        &format!("{} ({})", kind.name(), kind.dim().label(u)),
        &series,
    )
}
