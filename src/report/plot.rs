//! Minimal SVG line plots of envelopes (deterministic text, so snapshot-testable).

use super::side_names as sides;
use crate::loads::LoadKind;
use crate::mission::design::DesignLoads;
use crate::mission::run::MissionResult;
use crate::mission::Mission;
use crate::units::{Dim, UnitSystem};
use std::fmt::Write;

const W: f64 = 860.0;
const H: f64 = 460.0;
/// Margins: left (tick labels and axis title), right (legend), top (title), bottom.
const LEFT: f64 = 100.0;
const RIGHT: f64 = 190.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 75.0;
/// About this many tick intervals per axis.
const TICK_TARGET: usize = 6;
const COLOURS: [&str; 8] = [
    "steelblue",
    "firebrick",
    "forestgreen",
    "purple",
    "darkorange",
    "grey",
    "black",
    "dimgrey",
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

/// A "nice" tick step for about `target` intervals over `span`: the smallest of
/// 1, 2, 2.5, 5 × 10^k that is at least span/target (1 for an empty or non-finite span).
pub fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span.abs() / target.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let mut p = 10f64.powi(raw.log10().floor() as i32);
    loop {
        for m in [1.0, 2.0, 2.5, 5.0] {
            if m * p >= raw * (1.0 - 1e-12) {
                return m * p;
            }
        }
        p *= 10.0;
    }
}

/// Ticks at the multiples of the nice step (see [`nice_step`]) that lie in [lo, hi]; 0 is
/// one of them whenever the range spans it. Each tick is an integer times the step, so the
/// values (and their labels) are exact and deterministic.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    let step = nice_step(hi - lo, target);
    let (a, b) = ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor());
    if !(a.is_finite() && b.is_finite()) {
        return Vec::new();
    }
    (a as i64..=b as i64).map(|i| tick_value(i, step)).collect()
}

/// i × step, with 0 as +0.
fn tick_value(i: i64, step: f64) -> f64 {
    if i == 0 {
        0.0
    } else {
        i as f64 * step
    }
}

/// A tick label: plain decimals for moderate values ("20", "0.25"), otherwise a short
/// mantissa and exponent ("5e6", "-1.5e7"); "0" for zero.
pub fn tick_label(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let trim = |t: String| {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    };
    if step >= 1e-3 && v.abs() < 1e5 {
        let decimals = (-(step.log10().floor()) as i32 + 1).max(0) as usize;
        trim(format!("{v:.decimals$}"))
    } else {
        let e = v.abs().log10().floor() as i32;
        let m = v / 10f64.powi(e);
        format!("{}e{e}", trim(format!("{m:.3}")))
    }
}

/// The plot area: data ranges, tick steps and the mapping from data to SVG coordinates.
struct Frame {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    x_step: f64,
    y_step: f64,
    /// Width and height of the plot area.
    pw: f64,
    ph: f64,
}

impl Frame {
    /// The frame enclosing every series: the load axis runs between nice ticks enclosing
    /// the data (and 0); the x axis spans the data.
    fn new(series: &[Series]) -> Frame {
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
        // The load axis runs between nice ticks enclosing the data; the x axis spans the hull.
        let y_step = nice_step(y1 - y0, TICK_TARGET);
        (y0, y1) = (
            (y0 / y_step - 1e-9).floor() * y_step,
            (y1 / y_step + 1e-9).ceil() * y_step,
        );
        let x_step = nice_step(x1 - x0, TICK_TARGET);
        Frame {
            x0,
            x1,
            y0,
            y1,
            x_step,
            y_step,
            pw: W - LEFT - RIGHT,
            ph: H - TOP - BOTTOM,
        }
    }
    fn px(&self, x: f64) -> f64 {
        LEFT + (x - self.x0) / (self.x1 - self.x0) * self.pw
    }
    fn py(&self, y: f64) -> f64 {
        TOP + self.ph - (y - self.y0) / (self.y1 - self.y0) * self.ph
    }
}

/// A line plot of `series` with title, caption and axis labels, as SVG text.
fn svg(title: &str, caption: &str, x_label: &str, y_label: &str, series: &[Series]) -> String {
    let f = Frame::new(series);
    let mut s = String::new();
    frame_svg(&mut s, &f, title);
    ticks_svg(&mut s, &f);
    labels_svg(&mut s, &f, caption, x_label, y_label);
    series_svg(&mut s, &f, series);
    s.push_str("</svg>\n");
    s
}

/// The document, background, title, plot border and zero line.
fn frame_svg(s: &mut String, f: &Frame, title: &str) {
    let (pw, ph) = (f.pw, f.ph);
    let py = |y: f64| f.py(y);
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
}

/// Tick labels and marks of both axes (grid lines across for the load axis).
fn ticks_svg(s: &mut String, f: &Frame) {
    let (ph, pw) = (f.ph, f.pw);
    let (x_step, y_step) = (f.x_step, f.y_step);
    let px = |x: f64| f.px(x);
    let py = |y: f64| f.py(y);
    for xv in nice_ticks(f.x0, f.x1, TICK_TARGET) {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            px(xv),
            TOP + ph + 18.0,
            tick_label(xv, x_step)
        );
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="grey"/>"#,
            px(xv),
            TOP + ph,
            px(xv),
            TOP + ph + 5.0
        );
    }
    for yv in nice_ticks(f.y0, f.y1, TICK_TARGET) {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            LEFT - 6.0,
            py(yv) + 4.0,
            tick_label(yv, y_step)
        );
        let _ = writeln!(
            s,
            r#"<line x1="{LEFT}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="gainsboro"/>"#,
            py(yv),
            LEFT + pw,
            py(yv)
        );
    }
}

/// Axis titles and the caption.
fn labels_svg(s: &mut String, f: &Frame, caption: &str, x_label: &str, y_label: &str) {
    let (pw, ph) = (f.pw, f.ph);
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        H - 34.0,
        esc(x_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="{:.1}" font-size="11" fill="dimgrey">{}</text>"#,
        H - 12.0,
        esc(caption)
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{:.1}" transform="rotate(-90 18 {:.1})" text-anchor="middle">{}</text>"#,
        TOP + ph / 2.0,
        TOP + ph / 2.0,
        esc(y_label)
    );
}

/// Every series as a polyline, with its legend entry.
fn series_svg(s: &mut String, f: &Frame, series: &[Series]) {
    let pw = f.pw;
    let px = |x: f64| f.px(x);
    let py = |y: f64| f.py(y);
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
}

/// The sign convention of `kind`, one caption line.
fn caption(kind: LoadKind) -> String {
    match kind {
        LoadKind::Shear => "sign convention: shear = net downward force on the hull aft of the station; positive up the axis",
        LoadKind::Bending => "sign convention: bending positive = hogging (upper fibres in tension), negative = sagging",
        LoadKind::Torsion => "sign convention: torsion = moment about +x of the forces aft of the station, starboard-down positive",
        LoadKind::TransverseShear => "sign convention: transverse shear = net downward force on the hull to port of the station",
        LoadKind::TransverseBending => "sign convention: transverse bending positive = hogging across the beam (upper fibres in tension)",
    }
    .into()
}

/// One mission's envelope of `kind` with each component visible.
pub fn envelope_svg(
    m: &Mission,
    r: &MissionResult,
    lim: &DesignLoads,
    u: UnitSystem,
    kind: LoadKind,
) -> String {
    let conv = |v: &[f64]| {
        v.iter()
            .map(|x| kind.dim().from_si(*x, u))
            .collect::<Vec<_>>()
    };
    let xs: Vec<f64> = r
        .stations_x_m
        .iter()
        .map(|x| Dim::Length.from_si(*x, u))
        .collect();
    let e = &lim.envelopes[kind];
    let (a, b) = sides(kind);
    let series = vec![
        Series {
            name: format!("{a} envelope"),
            x: &xs,
            y: conv(&e.upper),
        },
        Series {
            name: format!("{b} envelope"),
            x: &xs,
            y: conv(&e.lower),
        },
        Series {
            name: format!("static, {a} side"),
            x: &xs,
            y: conv(&lim.static_upper[kind]),
        },
        Series {
            name: "quasi-static slam".into(),
            x: &xs,
            y: conv(&lim.quasi_static[kind]),
        },
        Series {
            name: "dynamic slam".into(),
            x: &xs,
            y: conv(&lim.dynamic[kind]),
        },
        Series {
            name: format!("seaway 1/{} h", super::num(m.return_period_h)),
            x: &xs,
            y: conv(r.level(kind)),
        },
        // The envelope to size to: where a landing case exceeds the one above.
        Series {
            name: format!("design {a}"),
            x: &xs,
            y: conv(&lim.design[kind].upper),
        },
        Series {
            name: format!("design {b}"),
            x: &xs,
            y: conv(&lim.design[kind].lower),
        },
    ];
    svg(
        &format!(
            "{}: {} envelope (rule {})",
            m.name,
            kind.name(),
            m.combination.name()
        ),
        &caption(kind),
        &format!("x from aft edge ({})", Dim::Length.label(u)),
        &format!("{} ({})", kind.name(), kind.dim().label(u)),
        &series,
    )
}

/// Two missions' envelopes of `kind` overlaid, on fractions of the length.
pub fn compare_svg(
    missions: [(&Mission, &MissionResult, &DesignLoads); 2],
    u: UnitSystem,
    kind: LoadKind,
) -> String {
    let mut series = Vec::new();
    let xs = missions.map(|(m, r, _)| {
        r.stations_x_m
            .iter()
            .map(|x| x / m.craft.length_m)
            .collect::<Vec<f64>>()
    });
    for ((m, _, d), xs) in missions.iter().zip(&xs) {
        let (up, lo) = d.envelope(kind);
        let conv = |v: &[f64]| {
            v.iter()
                .map(|x| kind.dim().from_si(*x, u))
                .collect::<Vec<_>>()
        };
        let (a, b) = sides(kind);
        series.push(Series {
            name: format!("{} {a}", m.name),
            x: xs,
            y: conv(up),
        });
        series.push(Series {
            name: format!("{} {b}", m.name),
            x: xs,
            y: conv(lo),
        });
    }
    svg(
        &format!(
            "{} envelopes: {} vs {}",
            kind.name(),
            missions[0].0.name,
            missions[1].0.name
        ),
        &caption(kind),
        "x / L from aft edge",
        &format!("{} ({})", kind.name(), kind.dim().label(u)),
        &series,
    )
}
