//! Shared helpers for the integration tests: craft built from YAML text (SI), proptest
//! strategies for random craft and encounters, and small numerical tools that do not use
//! the crate's own machinery (a polynomial root finder, relative comparisons).
#![allow(dead_code)]

#[path = "../../src/proptest_config.rs"]
mod proptest_config;
#[allow(unused_imports)] // not every test file has property tests
pub use proptest_config::config as proptest_config;

use acv_loads::craft::{Configuration, Craft};
use acv_loads::dynamics::Encounter;
use num_complex::Complex64;
use proptest::prelude::*;
use std::f64::consts::PI;

/// Standard gravity (the crate uses g_n for every craft).
pub const G: f64 = 9.806_65;

/// A discrete weight in user axes: x forward of the aft edge, y to starboard (m), weight N.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    pub x: f64,
    pub y: f64,
    pub weight_n: f64,
}

/// How the skirt is specified.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Skirt {
    /// `pitch_natural_frequency` (rad/s).
    Frequency(f64),
    /// `pitch_stiffness` (N·m/rad).
    Stiffness(f64),
}

/// Everything a test craft needs, in SI. `yaml()` writes it as a craft file.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub length: f64,
    pub beam: f64,
    pub depth: f64,
    pub uniform_weight_per_length: f64,
    pub items: Vec<Item>,
    pub skirt: Skirt,
    pub zeta: f64,
    pub relative_damping: bool,
    pub design_flow: f64,
    pub cutoff_ratio: f64,
    pub parabolic_fan: bool,
    pub perimeter: f64,
}

impl Spec {
    /// A plain craft: L × B, uniform weight only, ζ = 0.25 and the pitch stiffness
    /// K_θ = I_θ ω² for ω = 1.5 rad/s (I_θ = M L²/12; exact for uniform mass, m = ½).
    pub fn plain(length: f64, beam: f64, total_weight_n: f64) -> Spec {
        let i_theta = total_weight_n / G * length * length / 12.0;
        Spec {
            length,
            beam,
            depth: 1.5,
            uniform_weight_per_length: total_weight_n / length,
            items: vec![],
            skirt: Skirt::Stiffness(i_theta * 1.5 * 1.5),
            zeta: 0.25,
            relative_damping: false,
            design_flow: 0.3 * length * beam,
            cutoff_ratio: 2.0,
            parabolic_fan: false,
            perimeter: length,
        }
    }

    pub fn total_weight_n(&self) -> f64 {
        self.uniform_weight_per_length * self.length
            + self.items.iter().map(|i| i.weight_n).sum::<f64>()
    }

    /// m = l_b / L from the weights, by hand (c.g. of uniform part at L/2).
    pub fn m_ratio(&self) -> f64 {
        let wu = self.uniform_weight_per_length * self.length;
        let xg = (wu * self.length / 2.0
            + self.items.iter().map(|i| i.weight_n * i.x).sum::<f64>())
            / self.total_weight_n();
        1.0 - xg / self.length
    }

    pub fn yaml(&self) -> String {
        let mut s = String::new();
        s += "name: test craft\nunits: si\n";
        s += &format!(
            "cushion: {{ length: {}, beam: {}, depth: {} }}\n",
            self.length, self.beam, self.depth
        );
        s += "mass:\n  conditions: [only]\n";
        s += &format!(
            "  uniform_weight_per_length: {}\n",
            self.uniform_weight_per_length
        );
        if self.items.is_empty() {
            s += "  items: []\n";
        } else {
            s += "  items:\n";
            for (i, it) in self.items.iter().enumerate() {
                s += &format!(
                    "    - {{ name: w{i}, x: {}, y: {}, weight: {} }}\n",
                    it.x, it.y, it.weight_n
                );
            }
        }
        s += &format!(
            "lift:\n  fan:\n    design_point: {{ design_flow: {}, cutoff_pressure_ratio: {}, shape: {} }}\n",
            self.design_flow,
            self.cutoff_ratio,
            if self.parabolic_fan { "parabolic" } else { "linear" }
        );
        s += &format!(
            "  leakage: {{ discharge_coefficient: 0.6, perimeter: {} }}\n",
            self.perimeter
        );
        s += "skirt:\n";
        match self.skirt {
            Skirt::Frequency(w) => s += &format!("  pitch_natural_frequency: {w}\n"),
            Skirt::Stiffness(k) => s += &format!("  pitch_stiffness: {k}\n"),
        }
        s += &format!("  pitch_damping_ratio: {}\n", self.zeta);
        s += &format!(
            "  damping_acts_on: {}\n",
            if self.relative_damping {
                "relative_velocity"
            } else {
                "hull_velocity"
            }
        );
        s
    }

    /// False when the crate refuses the craft because its free motion grows (a low-flow,
    /// deep, leaky cushion can make heave unstable: ~5 % of the random craft below). Property
    /// tests draw stable craft only; every other refusal still fails the test.
    pub fn is_stable(&self) -> bool {
        !matches!(acv_loads::read_craft("test.yaml", &self.yaml()),
            Err(e) if e.to_string().contains("is unstable on its cushion"))
    }

    pub fn craft(&self) -> Craft {
        let text = self.yaml();
        acv_loads::read_craft("test.yaml", &text)
            .unwrap_or_else(|e| panic!("test craft rejected: {e}\n{text}"))
    }

    pub fn configuration(&self) -> Configuration {
        self.craft().configuration(0)
    }
}

/// Runs `f` on its own thread and gives up after `secs` seconds (for calls that may never
/// return). The abandoned thread is left to die with the test process.
pub fn with_timeout<T: Send + 'static>(
    secs: u64,
    f: impl FnOnce() -> T + Send + 'static,
) -> Option<T> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs)).ok()
}

/// A shipped craft file under data/craft/.
pub fn shipped(file: &str) -> Craft {
    let path = format!("{}/data/craft/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    acv_loads::read_craft(file, &text).unwrap_or_else(|e| panic!("{e}"))
}

/// Deep-water wave of wavenumber k met at heading χ (rad, 180° head seas) and speed U:
/// k_x = k cos χ, k_y = k sin χ, ω_e = √(gk) − kU cos χ (signed).
pub fn wave(k: f64, chi: f64, u: f64) -> Encounter {
    Encounter {
        kx_rad_per_m: k * chi.cos(),
        ky_rad_per_m: k * chi.sin(),
        omega_e_rad_s: (G * k).sqrt() - k * u * chi.cos(),
    }
}

/// Stationary (terrain-like) surface: ω_e = −kU cos χ.
pub fn terrain(k: f64, chi: f64, u: f64) -> Encounter {
    Encounter {
        kx_rad_per_m: k * chi.cos(),
        ky_rad_per_m: k * chi.sin(),
        omega_e_rad_s: -k * u * chi.cos(),
    }
}

pub fn deg(d: f64) -> f64 {
    d * PI / 180.0
}

/// |a − b| ≤ tol·max(|a|, |b|, floor).
pub fn close(a: f64, b: f64, tol: f64, floor: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(floor)
}

pub fn cclose(a: Complex64, b: Complex64, tol: f64, floor: f64) -> bool {
    (a - b).norm() <= tol * a.norm().max(b.norm()).max(floor)
}

/// Roots of a monic polynomial zⁿ + c[n−1] zⁿ⁻¹ + … + c[0] by Durand–Kerner iteration,
/// polished by Newton steps. Written here so the test does not lean on the eigenvalue
/// solver the crate uses.
pub fn monic_roots(c: &[f64]) -> Vec<Complex64> {
    let n = c.len();
    let eval = |z: Complex64| {
        let mut p = Complex64::new(1.0, 0.0);
        for k in (0..n).rev() {
            p = p * z + c[k];
        }
        p
    };
    let deriv = |z: Complex64| {
        let mut p = Complex64::new(n as f64, 0.0);
        for k in (1..n).rev() {
            p = p * z + c[k] * k as f64;
        }
        p
    };
    // Cauchy bound on the root moduli sets the starting circle.
    let radius = 1.0 + c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut z: Vec<Complex64> = (0..n)
        .map(|k| Complex64::from_polar(radius, 0.4 + 2.0 * PI * k as f64 / n as f64))
        .collect();
    for _ in 0..2000 {
        let mut moved: f64 = 0.0;
        for i in 0..n {
            let mut den = Complex64::new(1.0, 0.0);
            for j in 0..n {
                if i != j {
                    den *= z[i] - z[j];
                }
            }
            let dz = eval(z[i]) / den;
            z[i] -= dz;
            moved = moved.max(dz.norm() / z[i].norm().max(1e-300));
        }
        if moved < 1e-15 {
            break;
        }
    }
    for zi in z.iter_mut() {
        for _ in 0..3 {
            let d = deriv(*zi);
            if d.norm() > 0.0 {
                *zi -= eval(*zi) / d;
            }
        }
    }
    z
}

// ---------------------------------------------------------------------------------------
// proptest strategies
// ---------------------------------------------------------------------------------------

fn fan_and_skirt() -> impl Strategy<Value = (f64, f64, bool, f64, f64, bool, f64)> {
    (
        0.1f64..0.6,   // design flow per unit area, m/s
        1.3f64..3.0,   // cut-off pressure ratio
        any::<bool>(), // parabolic fan
        0.3f64..1.5,   // leakage perimeter / (L + B)
        0.05f64..0.6,  // pitch damping ratio
        any::<bool>(), // relative-velocity damping
        0.8f64..2.5,   // pitch natural frequency, rad/s
    )
}

/// Builds a spec from the pieces a strategy drew.
#[allow(clippy::too_many_arguments)]
fn assemble(
    l: f64,
    b: f64,
    pressure: f64,
    uniform_share: f64,
    raw_items: Vec<(f64, f64, f64)>,
    depth: f64,
    fs: (f64, f64, bool, f64, f64, bool, f64),
    use_stiffness: bool,
) -> Spec {
    let total = pressure * l * b;
    let share = if raw_items.is_empty() {
        1.0
    } else {
        uniform_share
    };
    let wsum: f64 = raw_items.iter().map(|r| r.2).sum();
    let items: Vec<Item> = raw_items
        .iter()
        .map(|&(x, y, w)| Item {
            x,
            y,
            weight_n: (1.0 - share) * total * w / wsum,
        })
        .collect();
    let (q, r, parabolic, per, zeta, rel, omega) = fs;
    // A craft whose weight is all uniform has equal pitch and roll natural frequencies
    // (both k_a/μ), and the crate cannot then match a pitch frequency (see the ignored
    // `uniform_craft_pitch_frequency_match` test in tests/dynamics.rs); with the c.g. far
    // from mid-length (m outside 0.4–0.6) heave and pitch share the modes about equally and
    // the match is sometimes refused ("the cushion coupling may not allow it"; a few % of
    // random craft at m = 0.3–0.35). Port/starboard asymmetric weights (a product of
    // inertia) can mix pitch and roll half and half, which makes "the pitch mode" just as
    // ambiguous. Such craft get their skirt as a stiffness.
    let wu = share * total;
    let xg = (wu * l / 2.0 + items.iter().map(|i| i.weight_n * i.x).sum::<f64>()) / total;
    let m = 1.0 - xg / l;
    let lateral = items.iter().map(|i| i.weight_n * i.y.abs()).sum::<f64>();
    let moment_y = items.iter().map(|i| i.weight_n * i.y).sum::<f64>();
    let product = items
        .iter()
        .map(|i| i.weight_n * i.y * (i.x - xg))
        .sum::<f64>();
    let asymmetric =
        moment_y.abs() > 1e-9 * lateral.max(1.0) || product.abs() > 1e-9 * lateral.max(1.0) * l;
    let skirt = if use_stiffness || asymmetric || items.is_empty() || !(0.4..=0.6).contains(&m) {
        // A pitch spring rate of the order I_θ ω² (I_θ estimated as M L²/12: any positive
        // value is a valid craft, this just keeps the frequency in a realistic range).
        Skirt::Stiffness(total / G * l * l / 12.0 * omega * omega)
    } else {
        Skirt::Frequency(omega)
    };
    Spec {
        length: l,
        beam: b,
        depth,
        uniform_weight_per_length: share * total / l,
        items,
        skirt,
        zeta,
        relative_damping: rel,
        design_flow: q * l * b,
        cutoff_ratio: r,
        parabolic_fan: parabolic,
        perimeter: per * (l + b),
    }
}

/// Random craft: 0–4 point weights anywhere on the planform (port/starboard asymmetric
/// allowed), either skirt specification, either damping form.
pub fn any_craft() -> impl Strategy<Value = Spec> {
    (
        (8.0f64..60.0, 0.3f64..0.8, 800.0f64..4500.0, 0.2f64..0.9),
        prop::collection::vec((0.0f64..=1.0, -1.0f64..=1.0, 0.05f64..1.0), 0..=4),
        0.5f64..3.0,
        fan_and_skirt(),
        any::<bool>(),
    )
        .prop_map(|((l, bl, p, share), raw, depth, fs, stiff)| {
            let b = bl * l;
            let items = raw
                .into_iter()
                .map(|(fx, fy, w)| (fx * l, fy * b / 2.0, w))
                .collect();
            assemble(l, b, p, share, items, depth, fs, stiff)
        })
        .prop_filter("stable on its cushion", Spec::is_stable)
}

/// Random port/starboard-symmetric craft: weights in mirrored pairs (or on the centreline).
/// `mid` puts every group fore-aft symmetric about mid-length too, so m = ½.
pub fn symmetric_craft(mid: bool) -> impl Strategy<Value = Spec> {
    (
        (8.0f64..60.0, 0.3f64..0.8, 800.0f64..4500.0, 0.2f64..0.9),
        prop::collection::vec(
            (0.0f64..=1.0, 0.0f64..=1.0, 0.05f64..1.0, any::<bool>()),
            0..=2,
        ),
        0.5f64..3.0,
        fan_and_skirt(),
        any::<bool>(),
    )
        .prop_map(move |((l, bl, p, share), raw, depth, fs, stiff)| {
            let b = bl * l;
            let mut items = Vec::new();
            for (fx, fy, w, on_centre) in raw {
                let xs: Vec<f64> = if mid {
                    vec![fx * l / 2.0, l - fx * l / 2.0]
                } else {
                    vec![fx * l]
                };
                for x in xs {
                    if on_centre {
                        items.push((x, 0.0, w));
                    } else {
                        // Mirrored pair, adjacent so the c.g. sum cancels exactly.
                        items.push((x, fy * b / 2.0, w / 2.0));
                        items.push((x, -fy * b / 2.0, w / 2.0));
                    }
                }
            }
            assemble(l, b, p, share, items, depth, fs, stiff)
        })
        .prop_filter("stable on its cushion", Spec::is_stable)
}

/// Random encounter: heading 0–180°, speed 0–30 m/s, k log-uniform 1e-6–2 rad/m, either a
/// deep-water wave (ω_e = √(gk) − kU cos χ, negative allowed) or a terrain-like surface.
pub fn any_encounter() -> impl Strategy<Value = Encounter> {
    (
        0.0f64..=180.0,
        0.0f64..=30.0,
        -6.0f64..=2f64.log10(),
        any::<bool>(),
    )
        .prop_map(|(chi, u, lk, is_terrain)| {
            let k = 10f64.powf(lk);
            if is_terrain {
                terrain(k, deg(chi), u)
            } else {
                wave(k, deg(chi), u)
            }
        })
}

#[path = "../../src/test_rng.rs"]
mod test_rng;
#[allow(unused_imports)] // not every test file simulates histories
pub use test_rng::SplitMix;

/// A mission of one on-cushion cell (20–30 kn, Hs 2–4 ft, US units), head seas, 11 × 5
/// stations: the cheapest full mission, on `craft` (a path as the mission would name it)
/// with the regime's `weights` line (e.g. `{ heavy: 1.0 }`).
pub fn one_cell_mission_text(name: &str, craft: &str, weights: &str) -> String {
    format!(
        r#"name: {name}
craft: {craft}
units: us
fractions: {{ water: 1.0, terrain: 0.0, on_cushion: 1.0, off_cushion: 0.0 }}
regimes:
  on_cushion_water:
    spectrum: {{ pierson_moskowitz: {{}} }}
    envelope:
      speed_edges: ["20 kn", "30 kn"]
      wave_height_edges: [2, 4]
      probability: [[1.0]]
    headings: {{ 180: 1.0 }}
    weights: {weights}
stations: {{ along: 11, across: 5 }}
"#
    )
}

/// A shipped mission's text with 11 × 5 stations instead of 41 × 21 (same conditions,
/// cheaper to run).
pub fn small_mission_text(file: &str) -> String {
    let p = format!("{}/missions/{file}", env!("CARGO_MANIFEST_DIR"));
    let t = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"));
    let from = "stations: { along: 41, across: 21 }";
    assert!(t.contains(from), "{file} no longer holds `{from}`");
    t.replace(from, "stations: { along: 11, across: 5 }")
}
