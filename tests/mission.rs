//! Mission-level integration tests: condition enumeration and probability bookkeeping, the
//! per-condition moments against an independent computation, the long-term level against the
//! one-condition closed form, Rice's crossing formula against a synthesised time history,
//! thread-count invariance, the speed-in-waves limit, the terrain regime, and the error
//! messages of bad mission files (DESIGN §6–§7, Lavis & Bartholomew 1975 Eqs. 14–16).

use crate::common;
use acv_loads::craft::Craft;
use acv_loads::dynamics::{Encounter, Model};
use acv_loads::environment::{Environment, GridSpec, SeaSpectrum};
use acv_loads::loads::{self, LoadKind, StationSpec, Stations};
use acv_loads::mission::run::MissionResult;
use acv_loads::mission::{Mission, Regime};
use acv_loads::stats::longterm::{exceedance_rate_per_hour, level_at_rate, RateTerm};
use acv_loads::stats::{condition_moments, Moments};
use common::SplitMix;
use std::f64::consts::TAU;
use std::path::PathBuf;
use std::sync::OnceLock;

const KN: f64 = 1852.0 / 3600.0;
const FT: f64 = 0.3048;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Resolves names relative to `missions/`, as the CLI does for a mission file there.
fn resolver() -> impl FnMut(&str) -> Result<(String, String), String> {
    let base = root().join("missions");
    move |rel: &str| {
        let p = base.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| (p.display().to_string(), t))
            .map_err(|e| e.to_string())
    }
}

fn parse(name: &str, text: &str) -> acv_loads::Result<Mission> {
    let mut r = resolver();
    Mission::from_yaml(name, text, &mut r)
}

fn shipped_text(file: &str) -> String {
    std::fs::read_to_string(root().join("missions").join(file)).unwrap()
}

use common::small_mission_text as small_text;

fn aalc_craft() -> Craft {
    let p = root().join("data/craft/aalc-150.yaml");
    acv_loads::read_craft("aalc-150.yaml", &std::fs::read_to_string(p).unwrap()).unwrap()
}

/// The small AALC mission, run once and shared.
fn aalc() -> &'static (Mission, MissionResult) {
    static R: OnceLock<(Mission, MissionResult)> = OnceLock::new();
    R.get_or_init(|| {
        let m = parse("aalc.yaml", &small_text("aalc.yaml")).unwrap();
        let r = m.run(&|_, _| {}).unwrap();
        (m, r)
    })
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// One on-cushion water cell (20–30 kn, Hs 2–4 ft), probability 1; one heading, one weight.
const ONE: &str = r#"name: one
craft: ../data/craft/aalc-150.yaml
units: us
headings_from_both_sides: false
fractions: { water: 1.0, terrain: 0.0, on_cushion: 1.0, off_cushion: 0.0 }
regimes:
  on_cushion_water:
    spectrum: { pierson_moskowitz: {} }
    envelope:
      speed_edges: ["20 kn", "30 kn"]
      wave_height_edges: [2, 4]
      probability: [[1.0]]
    headings: { 135: 1.0 }
    weights: { heavy: 1.0 }
stations: { along: 11, across: 5 }
"#;

/// Moments of every load at the given stations, by hand: σ² = Σ w|H|², m2 = Σ w ω_e²|H|².
fn hand_moments(
    model: &Model,
    comps: &[acv_loads::environment::Component],
    st: &Stations,
) -> [Vec<Moments>; 5] {
    let mut out: [Vec<Moments>; 5] = std::array::from_fn(|k| {
        let n = if LoadKind::ALL[k].is_transverse() {
            st.y_m.len()
        } else {
            st.x_m.len()
        };
        vec![Moments::default(); n]
    });
    for c in comps {
        let e = Encounter {
            kx_rad_per_m: c.kx_rad_per_m,
            ky_rad_per_m: c.ky_rad_per_m,
            omega_e_rad_s: c.omega_e_rad_s,
        };
        let s = loads::transfer_functions(model, &model.solve(e).unwrap(), st);
        for (k, kind) in LoadKind::ALL.iter().enumerate() {
            for (m, h) in out[k].iter_mut().zip(s.get(*kind)) {
                let p = c.weight_m2 * h.norm_sqr();
                m.m0 += p;
                m.m2 += p * c.omega_e_rad_s * c.omega_e_rad_s;
            }
        }
    }
    out
}

#[test]
fn one_condition_mission_matches_independent_moments_and_closed_form_level() {
    let m = parse("one.yaml", ONE).unwrap();
    let conds = m.conditions();
    assert_eq!(conds.len(), 1);
    let c = &conds[0];
    assert_eq!(c.regime, Regime::OnCushionWater);
    assert!(!c.speed_limited);
    assert!(rel(c.probability, 1.0) < 1e-15);
    // Upper-right corner of the cell: 30 kn, Hs 4 ft.
    assert!(rel(c.speed_mps, 30.0 * KN) < 1e-14, "{}", c.speed_mps);
    assert!(rel(c.hs_m, 4.0 * FT) < 1e-14, "{}", c.hs_m);
    assert!((c.heading_deg - 135.0).abs() < 1e-12);
    let r = m.run(&|_, _| {}).unwrap();
    assert_eq!(r.conditions.len(), 1);

    // Independent set-up: the craft file read by itself, heavy condition, PM at 4 ft, 30 kn.
    let craft = aalc_craft();
    let cfg = craft.configuration(craft.condition_index("heavy").unwrap());
    let model = Model::new(&cfg);
    let comps = Environment::Sea(SeaSpectrum::pierson_moskowitz(4.0 * FT).unwrap())
        .components(30.0 * KN, 135f64.to_radians(), &GridSpec::default())
        .unwrap();
    // (a) All of the mission's stations, every load kind.
    let all = Stations::new(
        &cfg,
        &StationSpec::List {
            x_from_aft_m: r.stations_x_m.clone(),
            y_m: r.stations_y_m.clone(),
        },
    )
    .unwrap();
    let cm = condition_moments(&model, &comps, &[], Some(&all));
    assert!(cm.failed_abs_freq.is_empty());
    let mine = &r.conditions[0].moments;
    for kind in LoadKind::ALL {
        for (i, (a, b)) in mine.load(kind).iter().zip(cm.load(kind)).enumerate() {
            // Same arithmetic on inputs that differ at most by the degree↔radian round trip
            // of the heading (1 ulp): 1e-12 leaves ~4 decades of margin.
            assert!(
                rel(a.rms(), b.rms()) < 1e-12,
                "{kind:?}[{i}] σ {} vs {}",
                a.rms(),
                b.rms()
            );
            let (fa, fb) = (a.mean_frequency_hz(), b.mean_frequency_hz());
            assert!(rel(fa, fb) < 1e-12, "{kind:?}[{i}] f_e {fa} vs {fb}");
        }
    }
    // (b) Mid-section bending from a one-station list at L/2, and by a hand sum.
    let l = craft.length_m;
    assert!((r.stations_x_m[r.mid_index] - l / 2.0).abs() < 1e-12 * l);
    let mid = Stations::new(
        &cfg,
        &StationSpec::List {
            x_from_aft_m: vec![l / 2.0],
            y_m: vec![0.0],
        },
    )
    .unwrap();
    let one = condition_moments(&model, &comps, &[], Some(&mid)).load(LoadKind::Bending)[0];
    let hand = hand_moments(&model, &comps, &mid)[1][0];
    let got = mine.load(LoadKind::Bending)[r.mid_index];
    for (what, x) in [("condition_moments", one), ("hand sum", hand)] {
        // The hand sum adds the same terms in the same order; allow summation round-off.
        assert!(
            rel(got.rms(), x.rms()) < 1e-12,
            "{what}: σ {} vs {}",
            got.rms(),
            x.rms()
        );
        assert!(
            rel(got.mean_frequency_hz(), x.mean_frequency_hz()) < 1e-12,
            "{what}: f_e {} vs {}",
            got.mean_frequency_hz(),
            x.mean_frequency_hz()
        );
    }
    let (sigma, fe) = (hand.rms(), hand.mean_frequency_hz());
    assert!(sigma > 0.0 && fe > 0.0);

    // One condition: f_e exp(−L²/2σ²) = 1/(50 h) ⇒ L = σ √(2 ln(f_e · 50 h · 3600 s/h)).
    assert!(
        rel(m.return_period_h, 50.0) < 1e-15,
        "default return period"
    );
    let exact = sigma * (2.0 * (fe * 50.0 * 3600.0).ln()).sqrt();
    let level = r.level(LoadKind::Bending)[r.mid_index];
    // Bisection to round-off; σ, f_e agree to ~1e-15: 1e-9 is generous.
    assert!(rel(level, exact) < 1e-9, "L {level} vs closed form {exact}");
    let rate = exceedance_rate_per_hour(&r.terms(LoadKind::Bending, r.mid_index), level);
    assert!(rel(rate, 1.0 / 50.0) < 1e-9, "rate at L {rate}");
    let (kf, ks) = r.k_sigma(LoadKind::Bending);
    let k = (2.0 * (fe * 50.0 * 3600.0).ln()).sqrt();
    assert!(
        rel(kf, k) < 1e-9 && rel(ks, k) < 1e-9,
        "Kσ {kf} {ks} vs {k}"
    );
    // The curve falls monotonically and crosses 1/50 per hour at L.
    let curve = r.exceedance_curve(LoadKind::Bending, r.mid_index, 61);
    assert!(
        rel(curve[0].1, 3600.0 * fe) < 1e-12,
        "rate at 0 is f_e per hour"
    );
    assert!(curve.windows(2).all(|w| w[1].0 > w[0].0 && w[1].1 < w[0].1));
    let cross = curve.windows(2).find(|w| w[1].1 <= 0.02).unwrap();
    assert!(cross[0].0 <= level && level <= cross[1].0);
}

#[test]
fn probabilities_sum_to_one_and_regimes_get_their_fractions() {
    // (mission, [(regime, fraction)], conditions) — fractions and counts from the YAML:
    // AALC 12 + 6 non-zero cells × 4 headings × 2 weights; ASEV 12 cells × 4 × 1 + 1 × 2 × 2,
    // each oblique heading (90°, 135°) counted from both sides.
    let cases = [
        (
            "aalc.yaml",
            vec![
                (Regime::OnCushionWater, 0.8),
                (Regime::OffCushionWater, 0.2),
            ],
            12 * 6 * 2 + 6 * 6 * 2,
        ),
        (
            "asev.yaml",
            vec![
                (Regime::OnCushionWater, 0.2),
                (Regime::OnCushionTerrain, 0.8),
            ],
            12 * 6 + 3 * 2,
        ),
    ];
    for (file, shares, n) in cases {
        let m = parse(file, &shipped_text(file)).unwrap();
        let conds = m.conditions();
        assert_eq!(conds.len(), n, "{file}");
        let total: f64 = conds.iter().map(|c| c.probability).sum();
        assert!((total - 1.0).abs() < 1e-9, "{file}: Σ P = {total}");
        for (regime, frac) in shares {
            let s: f64 = conds
                .iter()
                .filter(|c| c.regime == regime)
                .map(|c| c.probability)
                .sum();
            assert!((s - frac).abs() < 1e-9, "{file} {regime:?}: {s} vs {frac}");
            let spec = m.regimes.iter().find(|r| r.regime == regime).unwrap();
            assert!((spec.fraction - frac).abs() < 1e-15);
        }
    }
    // Marginals of the AALC on-cushion regime: heading 90 (±90, both sides) carries
    // 0.8 × 0.15, light 0.8 × 0.4.
    let m = parse("aalc.yaml", &shipped_text("aalc.yaml")).unwrap();
    let conds = m.conditions();
    let on = |c: &&acv_loads::mission::run::Condition| c.regime == Regime::OnCushionWater;
    let h90: f64 = conds
        .iter()
        .filter(on)
        .filter(|c| (c.heading_deg.abs() - 90.0).abs() < 1e-9)
        .map(|c| c.probability)
        .sum();
    assert!((h90 - 0.8 * 0.15).abs() < 1e-9, "{h90}");
    let light = m.craft.condition_index("light").unwrap();
    let pl: f64 = conds
        .iter()
        .filter(on)
        .filter(|c| c.weight == light)
        .map(|c| c.probability)
        .sum();
    assert!((pl - 0.8 * 0.4).abs() < 1e-9, "{pl}");
    // One condition by hand: cell Hs 4.10–8.20 ft × 10–20 kn (0.18848), head seas, heavy.
    let c = conds
        .iter()
        .find(|c| {
            on(c)
                && rel(c.hs_m, 8.2 * FT) < 1e-12
                && rel(c.speed_mps, 20.0 * KN) < 1e-12
                && (c.heading_deg - 180.0).abs() < 1e-9
                && c.weight == 0
        })
        .expect("the 10–20 kn cell of the top band");
    assert!(rel(c.probability, 0.8 * 0.18848 * 0.35 * 0.6) < 1e-12);
}

#[test]
fn moving_heading_probability_moves_the_level_the_right_way() {
    let (base_m, base) = aalc();
    let mid = base.mid_index;
    let sig =
        |r: &MissionResult, i: usize| r.conditions[i].moments.load(LoadKind::Bending)[mid].rms();
    // Precondition: every condition at 135° has a larger mid bending σ than its 90° twin
    // (same regime, cell, weight) — so 135° is unambiguously the "larger σ" heading.
    let conds = &base.conditions;
    let mut pairs = 0;
    for (i, a) in conds.iter().enumerate() {
        if (a.condition.heading_deg - 135.0).abs() > 1e-9 {
            continue;
        }
        let j = conds
            .iter()
            .position(|b| {
                (b.condition.heading_deg - 90.0).abs() < 1e-9
                    && b.condition.regime == a.condition.regime
                    && b.condition.cell == a.condition.cell
                    && b.condition.weight == a.condition.weight
            })
            .unwrap();
        assert!(sig(base, i) > 1.5 * sig(base, j), "{:?}", a.condition);
        pairs += 1;
    }
    assert_eq!(pairs, 18 * 2);
    let l0 = base.level(LoadKind::Bending)[mid];
    let headings = "headings: { 0: 0.35, 90: 0.15, 135: 0.15, 180: 0.35 }";
    // (new 90° prob, new 135° prob, level must rise?)
    for (p90, p135, rises) in [(0.0, 0.30, true), (0.30, 0.0, false)] {
        let text = small_text("aalc.yaml").replace(
            headings,
            &format!("headings: {{ 0: 0.35, 90: {p90}, 135: {p135}, 180: 0.35 }}"),
        );
        let m = parse("aalc.yaml", &text).unwrap();
        assert_eq!(m.regimes.len(), base_m.regimes.len());
        let r = m.run(&|_, _| {}).unwrap();
        let l1 = r.level(LoadKind::Bending)[mid];
        assert!(
            if rises { l1 > l0 } else { l1 < l0 },
            "p90 {p90} p135 {p135}: {l0} → {l1}"
        );
        let total: f64 = r.conditions.iter().map(|c| c.condition.probability).sum();
        assert!((total - 1.0).abs() < 1e-9);
        // Bookkeeping: only the probabilities changed, by the factors written in the file.
        let terms: Vec<RateTerm> = base
            .terms(LoadKind::Bending, mid)
            .into_iter()
            .zip(conds)
            .map(|(mut t, c)| {
                let h = c.condition.heading_deg;
                if (h - 90.0).abs() < 1e-9 {
                    t.probability *= p90 / 0.15;
                } else if (h - 135.0).abs() < 1e-9 {
                    t.probability *= p135 / 0.15;
                }
                t
            })
            .collect();
        let predicted = level_at_rate(&terms, 1.0 / 50.0);
        assert!(rel(l1, predicted) < 1e-9, "{l1} vs {predicted}");
    }
}

/// x(t) = Σ a_k cos(ω_k t + φ_k) sampled at n·dt; returns up-crossing counts of each level,
/// the sample mean and the sample variance. Each component keeps its own phase, so
/// components sharing an encounter frequency stay incoherent (their variances add).
fn synthesise(
    amp: &[f64],
    omega: &[f64],
    seed: u64,
    dt: f64,
    n: usize,
    levels: &[f64],
) -> (Vec<usize>, f64, f64) {
    let mut rng = SplitMix(seed);
    let phase: Vec<f64> = amp.iter().map(|_| TAU * rng.uniform()).collect();
    let (cr, ci): (Vec<f64>, Vec<f64>) = omega
        .iter()
        .map(|w| ((w * dt).cos(), (w * dt).sin()))
        .unzip();
    let m = amp.len();
    let (mut zr, mut zi) = (vec![0.0; m], vec![0.0; m]);
    let mut counts = vec![0usize; levels.len()];
    let (mut s1, mut s2, mut prev) = (0.0, 0.0, f64::NAN);
    // Rotate each phasor by e^{iω dt} per sample; restart it exactly every block.
    const BLOCK: usize = 2048;
    let mut i0 = 0;
    while i0 < n {
        let t0 = i0 as f64 * dt;
        for k in 0..m {
            let a = omega[k] * t0 + phase[k];
            zr[k] = amp[k] * a.cos();
            zi[k] = amp[k] * a.sin();
        }
        for _ in i0..(i0 + BLOCK).min(n) {
            let mut x = 0.0;
            for k in 0..m {
                x += zr[k];
                let r = zr[k] * cr[k] - zi[k] * ci[k];
                zi[k] = zr[k] * ci[k] + zi[k] * cr[k];
                zr[k] = r;
            }
            s1 += x;
            s2 += x * x;
            for (c, l) in counts.iter_mut().zip(levels) {
                if prev < *l && x >= *l {
                    *c += 1;
                }
            }
            prev = x;
        }
        i0 += BLOCK;
    }
    let mean = s1 / n as f64;
    (counts, mean, s2 / n as f64 - mean * mean)
}

#[test]
fn rice_crossing_rate_matches_a_synthesised_time_history() {
    let (m, r) = aalc();
    // One of the two most probable on-cushion head-sea conditions (P ≈ 0.032): Hs 8.2 ft,
    // 20 kn, heavy. Its bending spectrum is broad (half of m2 above ω_e ≈ 14 rad/s, the
    // cushion resonance), which is what makes f_e, not the peak frequency, the crossing rate.
    let (ci, cr) = r
        .conditions
        .iter()
        .enumerate()
        .find(|(_, c)| {
            let c = &c.condition;
            c.regime == Regime::OnCushionWater
                && (c.heading_deg - 180.0).abs() < 1e-9
                && rel(c.hs_m, 8.2 * FT) < 1e-12
                && rel(c.speed_mps, 20.0 * KN) < 1e-12
                && c.weight == 0
        })
        .unwrap();
    let c = &cr.condition;
    let mo = cr.moments.load(LoadKind::Bending)[r.mid_index];
    let (sigma, fe) = (mo.rms(), mo.mean_frequency_hz());
    assert!(sigma > 0.0 && fe > 0.0, "condition {ci}");

    // Spectral components of mid-section bending: amplitude √(2w)|H| at |ω_e|.
    let cfg = m.configuration(c);
    let model = Model::new(&cfg);
    let st = Stations::new(
        &cfg,
        &StationSpec::List {
            x_from_aft_m: vec![m.craft.length_m / 2.0],
            y_m: vec![0.0],
        },
    )
    .unwrap();
    let comps = Environment::Sea(SeaSpectrum::pierson_moskowitz(c.hs_m).unwrap())
        .components(
            c.speed_mps,
            c.heading_deg.to_radians(),
            &GridSpec::default(),
        )
        .unwrap();
    let (amp, omega): (Vec<f64>, Vec<f64>) = comps
        .iter()
        .map(|k| {
            let e = Encounter {
                kx_rad_per_m: k.kx_rad_per_m,
                ky_rad_per_m: k.ky_rad_per_m,
                omega_e_rad_s: k.omega_e_rad_s,
            };
            let h = loads::transfer_functions(&model, &model.solve(e).unwrap(), &st).bending_nm[0];
            ((2.0 * k.weight_m2).sqrt() * h.norm(), k.omega_e_rad_s.abs())
        })
        .unzip();
    let p: Vec<f64> = amp.iter().map(|a| a * a / 2.0).collect();
    let m0: f64 = p.iter().sum();
    assert!(
        rel(m0.sqrt(), sigma) < 1e-12,
        "component variance {} vs σ {sigma}",
        m0.sqrt()
    );

    // 20,000 mean periods. dt: the sampled record's zero up-crossing rate is
    // arccos ρ(dt)/(2π dt), ρ the autocorrelation; require it within 0.5 % of f_e so that
    // sampling bias stays far below the 4√N statistical tolerance.
    let t = 20_000.0 / fe;
    let dt = 0.01;
    let rho = p
        .iter()
        .zip(&omega)
        .map(|(p, w)| p * (w * dt).cos())
        .sum::<f64>()
        / m0;
    let sampled = rho.acos() / (TAU * dt);
    assert!(rel(sampled, fe) < 5e-3, "dt too coarse: {sampled} vs {fe}");
    let n = (t / dt) as usize;
    let levels = [0.0, sigma, 2.0 * sigma, 2.5 * sigma];
    let (counts, mean, var) = synthesise(&amp, &omega, 0x5EED_0003, dt, n, &levels);
    for (l, got) in levels.iter().zip(&counts) {
        let expected = fe * (-l * l / (2.0 * sigma * sigma)).exp() * t;
        let tol = 4.0 * expected.sqrt();
        assert!(
            (*got as f64 - expected).abs() < tol,
            "level {:.1}σ: {got} up-crossings, Rice predicts {expected:.0} ± {tol:.0}",
            l / sigma
        );
    }
    // A record of ~20,000 periods estimates the variance to ~1 %; allow 3 %.
    assert!(mean.abs() < 0.02 * sigma, "mean {mean}");
    assert!(
        (var / (sigma * sigma) - 1.0).abs() < 0.03,
        "sample variance / σ² = {}",
        var / (sigma * sigma)
    );
}

#[test]
fn result_does_not_depend_on_the_thread_count() {
    let m = parse("aalc.yaml", &small_text("aalc.yaml")).unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| m.run(&|_, _| {}).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.conditions.len(), b.conditions.len());
    for (x, y) in a.conditions.iter().zip(&b.conditions) {
        assert_eq!(
            x, y,
            "per-condition results must come back in enumeration order"
        );
    }
    for kind in LoadKind::ALL.iter() {
        let (la, lb) = (&a.limit_levels[*kind], &b.limit_levels[*kind]);
        assert_eq!(la.len(), lb.len());
        assert!(la.iter().all(|v| v.is_finite()));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(la),
            bits(lb),
            "{kind:?} levels differ between 1 and 2 threads"
        );
    }
    assert_eq!(a.dominant_condition, b.dominant_condition);
}

/// `file:line:col` of the first occurrence of `needle` (1-based, ASCII text).
fn at(file: &str, text: &str, needle: &str) -> String {
    let i = text
        .find(needle)
        .unwrap_or_else(|| panic!("fixture lacks `{needle}`"));
    let line = text[..i].matches('\n').count() + 1;
    let col = i - text[..i].rfind('\n').map_or(0, |j| j + 1) + 1;
    format!("{file}:{line}:{col}")
}

/// `file:line:` of the line holding `needle`.
fn line_of(file: &str, text: &str, needle: &str) -> String {
    let s = at(file, text, needle);
    s[..s.rfind(':').unwrap() + 1].to_string()
}

fn error_of(name: &str, text: &str) -> String {
    let r = std::panic::catch_unwind(|| parse(name, text).map(|_| ()));
    match r {
        Err(_) => panic!("from_yaml panicked on\n{text}"),
        Ok(Ok(())) => panic!("accepted a bad mission:\n{text}"),
        Ok(Err(e)) => e.to_string(),
    }
}

fn edit(from: &str, to: &str) -> String {
    assert!(ONE.contains(from), "fixture lacks `{from}`");
    ONE.replacen(from, to, 1)
}

#[test]
fn bad_missions_are_clear_errors() {
    let f = "one.yaml";
    // (text, where (exact file:line:col, or file:line: prefix), [substrings])
    let mut cases: Vec<(String, String, Vec<&str>)> = Vec::new();

    let t = edit("aalc-150.yaml", "missing.yaml");
    cases.push((
        t.clone(),
        at(f, &t, "../data/craft/missing.yaml"),
        vec!["`craft`", "cannot read the craft file", "missing.yaml"],
    ));

    let t = edit(r#"["20 kn", "30 kn"]"#, r#"["-5 kn", "30 kn"]"#);
    cases.push((
        t.clone(),
        at(f, &t, r#""-5 kn""#),
        vec![
            "regimes.on_cushion_water.envelope.speed_edges[0]",
            "must not be negative",
            "-5 kn",
        ],
    ));

    let t = edit(
        "wave_height_edges: [2, 4]",
        r#"wave_height_edges: ["abc", 4]"#,
    );
    cases.push((
        t.clone(),
        at(f, &t, r#""abc""#),
        vec![
            "regimes.on_cushion_water.envelope.wave_height_edges[0]",
            "`abc`",
            "not a number",
        ],
    ));

    let t = edit("{ 135: 1.0 }", "{ 200: 1.0 }");
    cases.push((
        t.clone(),
        line_of(f, &t, "200: 1.0"),
        vec!["regimes.on_cushion_water.headings", "200", "outside 0–180"],
    ));

    let t = edit("{ heavy: 1.0 }", "{ medium: 1.0 }");
    cases.push((
        t.clone(),
        line_of(f, &t, "medium"),
        vec![
            "regimes.on_cushion_water.weights",
            "`medium`",
            "not defined by the craft",
            "heavy, light",
        ],
    ));

    let t = edit("{ 135: 1.0 }", "{ 135: 0.6, 180: 0.3 }");
    cases.push((
        t.clone(),
        line_of(f, &t, "135: 0.6"),
        vec![
            "regimes.on_cushion_water.headings",
            "sum to 0.9000",
            "not 1",
        ],
    ));

    let t = edit("{ heavy: 1.0 }", "{ heavy: 0.5, light: 0.4 }");
    cases.push((
        t.clone(),
        line_of(f, &t, "heavy: 0.5"),
        vec!["regimes.on_cushion_water.weights", "sum to 0.9000", "not 1"],
    ));

    // Non-zero fraction, regime absent: the file does not hold it, so no line is given.
    let t = edit(
        "on_cushion: 1.0, off_cushion: 0.0",
        "on_cushion: 0.8, off_cushion: 0.2",
    );
    cases.push((
        t,
        format!("{f}: "),
        vec!["`regimes.off_cushion_water`", "0.2000", "not described"],
    ));
    let t = edit("water: 1.0, terrain: 0.0", "water: 0.5, terrain: 0.5");
    cases.push((
        t,
        format!("{f}: "),
        vec!["`regimes.on_cushion_terrain`", "0.5", "no terrain regime"],
    ));

    // Envelope cells summing to 0.9 (the exact line is checked in
    // `envelope_sum_error_points_into_the_file`).
    let t = edit("probability: [[1.0]]", "probability: [[0.9]]");
    cases.push((
        t,
        format!("{f}:"),
        vec![
            "regimes.on_cushion_water.envelope.probability",
            "sum to 0.9000",
            "not 1",
        ],
    ));

    // deny_unknown_fields, top level and nested.
    let t = edit("units: us\n", "units: us\ncolour: red\n");
    cases.push((
        t.clone(),
        at(f, &t, "colour"),
        vec!["unknown field `colour`", "expected one of", "fractions"],
    ));
    let t = edit("      probability:", "      probabilty:");
    cases.push((
        t.clone(),
        line_of(f, &t, "probabilty"),
        vec![
            "unknown field `probabilty`",
            "expected one of",
            "probability",
        ],
    ));
    // Regression (was: `stations.along: 0` quietly became 2, and 100000 ran for ever).
    for bad in ["0", "1", "1002"] {
        let t = edit("along: 11", &format!("along: {bad}"));
        cases.push((
            t.clone(),
            at(f, &t, &format!("{bad}, across")),
            vec![
                "`stations.along`",
                "from 2 (the two free ends) to 1001",
                bad,
            ],
        ));
    }

    for (text, place, needles) in &cases {
        let e = error_of(f, text);
        assert!(
            e.starts_with(place.as_str()),
            "`{e}` should start with `{place}`"
        );
        for n in needles {
            assert!(e.contains(n), "`{e}` should mention `{n}`");
        }
    }

    // Terrain at beam heading (ASEV mission).
    let from = "headings: { 135: 0.5, 180: 0.5 }";
    let text = shipped_text("asev.yaml");
    assert!(text.contains(from));
    let text = text.replace(from, "headings: { 90: 0.5, 180: 0.5 }");
    let e = error_of("asev.yaml", &text);
    let place = line_of("asev.yaml", &text, "{ 90: 0.5, 180: 0.5 }");
    assert!(e.starts_with(&place), "`{e}` should start with `{place}`");
    for n in [
        "regimes.on_cushion_terrain.headings",
        "terrain at heading 90",
        "90° < heading ≤ 180°",
    ] {
        assert!(e.contains(n), "`{e}` should mention `{n}`");
    }
}

/// Regression (robustness fuzz: `mean_spacing: 1e-300` ran and wrote NaN shear): ridges
/// closer than their own base width are refused at the field, and a condition whose
/// responses are not finite stops the run with an error naming it.
#[test]
fn overlapping_ridges_are_refused_not_nan() {
    let text = shipped_text("asev.yaml");
    let from = r#"mean_spacing: "200 m""#;
    assert!(text.contains(from));
    // Base width of a mean ridge: 2 × 1.3 m / tan 25° = 5.576 m = 18.29 ft.
    let text = text.replace(from, r#"mean_spacing: "3 m""#);
    let e = error_of("asev.yaml", &text);
    let place = at("asev.yaml", &text, r#""3 m""#);
    assert!(e.starts_with(&place), "`{e}` should start with `{place}`");
    for n in ["mean_spacing", "9.843 ft", "18.29 ft", "overlap"] {
        assert!(e.contains(n), "`{e}` should mention `{n}`");
    }
}

/// A surface that passes every field check but overflows the response integrals (a
/// terrain PSD of 1e300) stops the run with the condition named, instead of writing inf.
#[test]
fn non_finite_responses_stop_the_run() {
    let text = small_text("asev.yaml");
    let (i, j) = (
        text.find("      ridges:").unwrap(),
        text.find("    headings: { 135").unwrap(),
    );
    let text = format!(
        "{}      table: {{ cycles_per_length: [0.001, 0.1], density: [1e300, 1e300] }}\n{}",
        &text[..i],
        &text[j..]
    );
    let e = parse("asev.yaml", &text)
        .unwrap()
        .run(&|_, _| {})
        .unwrap_err()
        .to_string();
    for n in [
        "on_cushion_terrain at 25.0 kn",
        "heading 135°",
        "not finite",
    ] {
        assert!(e.contains(n), "`{e}` should mention `{n}`");
    }
}

#[test]
fn envelope_sum_error_points_into_the_file() {
    let t = edit("probability: [[1.0]]", "probability: [[0.9]]");
    let e = error_of("one.yaml", &t);
    let place = line_of("one.yaml", &t, "[[0.9]]");
    assert!(e.starts_with(&place), "`{e}` should start with `{place}`");
}

#[test]
fn cells_above_the_speed_limit_run_at_the_limit() {
    // Limit 50 kn at 0 ft, 40 kn at 4.1 ft, 25 kn at 8.2 ft, linear between. Cells
    // (Hs upper 2 ft | 6.15 ft) × (speed upper 20 kn | 45 kn): the limit at 2 ft is
    // 50 − 10·2/4.1 = 45.12 kn (45 kn not limited), at 6.15 ft 40 − 15·0.5 = 32.5 kn.
    let text = ONE
        .replace("units: us\n", "units: us\nspeed_limit: { wave_height: [0, 4.1, 8.2], max_speed: [\"50 kn\", \"40 kn\", \"25 kn\"] }\n")
        .replace(r#"["20 kn", "30 kn"]"#, r#"["0 kn", "20 kn", "45 kn"]"#)
        .replace("[2, 4]", "[0, 2, 6.15]")
        .replace("[[1.0]]", "[[0.25, 0.25], [0.25, 0.25]]")
        .replace("{ 135: 1.0 }", "{ 180: 1.0 }");
    let m = parse("limit.yaml", &text).unwrap();
    let conds = m.conditions();
    assert_eq!(conds.len(), 4);
    for c in &conds {
        let top_band = rel(c.hs_m, 6.15 * FT) < 1e-12;
        let fast = c.cell.unwrap() % 2 == 1;
        assert_eq!(c.speed_limited, top_band && fast, "{c:?}");
        let want = match (top_band, fast) {
            (true, true) => 32.5,
            (_, true) => 45.0,
            _ => 20.0,
        };
        assert!(rel(c.speed_mps, want * KN) < 1e-12, "{c:?}: want {want} kn");
    }
    // The limited condition is really evaluated at 32.5 kn.
    let r = m.run(&|_, _| {}).unwrap();
    let i = conds.iter().position(|c| c.speed_limited).unwrap();
    let got = r.conditions[i].moments.load(LoadKind::Bending)[r.mid_index];
    let craft = aalc_craft();
    let cfg = craft.configuration(0);
    let model = Model::new(&cfg);
    let st = Stations::new(
        &cfg,
        &StationSpec::List {
            x_from_aft_m: vec![craft.length_m / 2.0],
            y_m: vec![0.0],
        },
    )
    .unwrap();
    let at_speed = |kn: f64| {
        let comps = Environment::Sea(SeaSpectrum::pierson_moskowitz(6.15 * FT).unwrap())
            .components(kn * KN, std::f64::consts::PI, &GridSpec::default())
            .unwrap();
        condition_moments(&model, &comps, &[], Some(&st)).load(LoadKind::Bending)[0]
    };
    assert!(rel(got.rms(), at_speed(32.5).rms()) < 1e-12);
    assert!(
        rel(got.rms(), at_speed(45.0).rms()) > 1e-3,
        "σ must differ from the corner speed's"
    );

    // Shipped AALC: only the on-cushion 20–30 kn cell of the 4.10–8.20 ft band exceeds the
    // 25 kn limit at 8.2 ft (6 headings, the oblique from both sides, × 2 weights); its
    // neighbours sit at or below theirs.
    let (_, ar) = aalc();
    let limited: Vec<_> = ar
        .conditions
        .iter()
        .map(|c| &c.condition)
        .filter(|c| c.speed_limited)
        .collect();
    assert_eq!(limited.len(), 12);
    for c in limited {
        assert_eq!(c.regime, Regime::OnCushionWater);
        assert!(
            rel(c.hs_m, 8.2 * FT) < 1e-12 && rel(c.speed_mps, 25.0 * KN) < 1e-12,
            "{c:?}"
        );
    }
}

#[test]
fn asev_terrain_regime_runs() {
    let m = parse("asev.yaml", &small_text("asev.yaml")).unwrap();
    let r = m.run(&|_, _| {}).unwrap();
    let terrain: Vec<usize> = (0..r.conditions.len())
        .filter(|&i| r.conditions[i].condition.regime == Regime::OnCushionTerrain)
        .collect();
    assert_eq!(
        terrain.len(),
        6,
        "2 headings, 135° from both sides, × 2 weights"
    );
    for &i in &terrain {
        let c = &r.conditions[i];
        // 0.8 terrain × 0.5 heading (× ½ for each side of 135°) × 0.5 weight; 25 kn.
        let side = if c.condition.heading_deg.abs() == 180.0 {
            1.0
        } else {
            0.5
        };
        assert!(rel(c.condition.probability, 0.2 * side) < 1e-12);
        assert!(rel(c.condition.speed_mps, 25.0 * KN) < 1e-12);
        assert!(c.condition.heading_deg.abs() > 90.0);
        assert!(c.condition.hs_m > 0.0 && c.condition.hs_m.is_finite());
        assert!(c.moments.failed_abs_freq.is_empty());
        for kind in [LoadKind::Shear, LoadKind::Bending] {
            let mo = c.moments.load(kind)[r.mid_index];
            assert!(
                mo.rms() > 0.0 && mo.rms().is_finite(),
                "{kind:?} {:?}",
                c.condition
            );
            assert!(mo.mean_frequency_hz() > 0.0 && mo.mean_frequency_hz().is_finite());
        }
    }
    for kind in LoadKind::ALL {
        assert!(
            r.level(kind).iter().all(|v| v.is_finite() && *v >= 0.0),
            "{kind:?}"
        );
    }
    // Adding conditions can only add exceedances: the level is at least what the terrain
    // conditions give alone and what the water conditions give alone. (Here the water
    // conditions govern: terrain σ ≈ 8e4 lb·ft sits far below the ≈1.4e6 level.)
    let terms = r.terms(LoadKind::Bending, r.mid_index);
    let only = |keep: bool| -> Vec<RateTerm> {
        let p = |i: usize, t: &RateTerm| {
            if terrain.contains(&i) == keep {
                t.probability
            } else {
                0.0
            }
        };
        terms
            .iter()
            .enumerate()
            .map(|(i, t)| RateTerm {
                probability: p(i, t),
                ..*t
            })
            .collect()
    };
    let level = r.level(LoadKind::Bending)[r.mid_index];
    let lt = level_at_rate(&only(true), 1.0 / 50.0);
    let lw = level_at_rate(&only(false), 1.0 / 50.0);
    assert!(
        lt > 0.0 && level >= lt.max(lw) * (1.0 - 1e-12),
        "{level} vs terrain {lt}, water {lw}"
    );
    // Terrain is 80 % of the operating time: at zero level its conditions supply most of the
    // up-crossings (their f_e is of the same order as the water conditions').
    let f0 = exceedance_rate_per_hour(&terms, 0.0);
    let ft = exceedance_rate_per_hour(&only(true), 0.0);
    assert!(
        ft > 0.5 * f0,
        "terrain share of zero crossings {ft} of {f0}"
    );
}

/// The on-cushion envelope written as a CSV beside the mission (speeds in knots, heights in
/// feet by column suffix) gives exactly the conditions of the inline matrix.
#[test]
fn envelope_csv_equals_the_inline_matrix() {
    let inline = shipped_text("aalc.yaml");
    let from = "    envelope:\n      speed_edges: [\"0 kn\", \"10 kn\", \"20 kn\", \"30 kn\", \"40 kn\", \"50 kn\"]\n      wave_height_edges: [0, 1.64, 4.10, 8.20]   # ft\n";
    let start = inline.find(from).expect("inline on-cushion envelope");
    let end = start + inline[start..].find("    headings:").unwrap();
    let with_csv = format!(
        "{}    envelope: {{ csv: envelope.csv }}\n{}",
        &inline[..start],
        &inline[end..]
    );
    let rows = [
        [0.01271, 0.01271, 0.01271, 0.02542, 0.06355],
        [0.04017, 0.08034, 0.12051, 0.16068, 0.0],
        [0.09424, 0.18848, 0.18848, 0.0, 0.0],
    ];
    let (speeds, heights) = ([0.0, 10.0, 20.0, 30.0, 40.0, 50.0], [0.0, 1.64, 4.10, 8.20]);
    let mut csv = String::from(
        "# AALC on-cushion envelope\nspeed_lo_kn,speed_hi_kn,hs_lo_ft,hs_hi_ft,probability\n",
    );
    for (i, row) in rows.iter().enumerate() {
        for (j, p) in row.iter().enumerate() {
            csv.push_str(&format!(
                "{},{},{},{},{p}\n",
                speeds[j],
                speeds[j + 1],
                heights[i],
                heights[i + 1]
            ));
        }
    }
    let mut base = resolver();
    let mut resolve = |rel: &str| {
        if rel == "envelope.csv" {
            Ok(("envelope.csv".into(), csv.clone()))
        } else {
            base(rel)
        }
    };
    let a = parse("aalc.yaml", &inline).unwrap();
    let b = Mission::from_yaml("aalc.yaml", &with_csv, &mut resolve).unwrap();
    let (ca, cb) = (a.conditions(), b.conditions());
    assert_eq!(ca.len(), cb.len());
    for (x, y) in ca.iter().zip(&cb) {
        assert_eq!(x.regime, y.regime);
        assert!(rel(x.speed_mps, y.speed_mps) < 1e-12 && rel(x.hs_m, y.hs_m) < 1e-12);
        assert!(rel(x.probability, y.probability) < 1e-12);
    }
    // A CSV error names the CSV file and its line.
    let broken = csv.replacen("0.04017", "abc", 1);
    let mut resolve = |rel: &str| {
        if rel == "envelope.csv" {
            Ok(("envelope.csv".into(), broken.clone()))
        } else {
            resolver()(rel)
        }
    };
    let e = Mission::from_yaml("aalc.yaml", &with_csv, &mut resolve)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("envelope.csv:8:"), "{e}");
}

/// A grid that must converge tighter than four halvings can take it: the error says so
/// instead of handing back an unconverged figure. (It started on the default grid once,
/// where the change after four halvings is round-off, 1e-16, so a tolerance of 1e-17 held
/// or not by the last bit of one rms; from ln_step 0.4 the last halving still changes the
/// heave rms by about 1e-12.)
#[test]
fn an_unreachable_grid_tolerance_is_an_error() {
    let craft = aalc_craft();
    let cfg = craft.configuration(0);
    let model = Model::new(&cfg);
    let env = Environment::Sea(SeaSpectrum::pierson_moskowitz(1.2).unwrap());
    let ch = [acv_loads::stats::MotionChannel::Heave];
    let ok = acv_loads::stats::converged_condition_moments(
        &model,
        &env,
        18.0,
        3.0,
        &GridSpec::default(),
        &ch,
        None,
        1e-3,
    );
    assert!(ok.is_ok());
    let e = acv_loads::stats::converged_condition_moments(
        &model,
        &env,
        18.0,
        3.0,
        &GridSpec {
            ln_step: 0.4,
            ..GridSpec::default()
        },
        &ch,
        None,
        1e-17,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("do not converge"), "{e}");
}

/// Regression (was: `return_period: "50"` read as 50 seconds, a design level once per
/// 0.0139 h): a quoted number is a plain number, and a plain return period is hours.
#[test]
fn quoted_return_period_is_hours() {
    for (given, hours) in [
        ("50", 50.0),
        ("\"50\"", 50.0),
        ("\"50 h\"", 50.0),
        ("\"180000 s\"", 50.0),
        ("\"2 h\"", 2.0),
    ] {
        let t = ONE.replacen(
            "units: us\n",
            &format!("units: us\nreturn_period: {given}\n"),
            1,
        );
        let m = parse("one.yaml", &t).unwrap_or_else(|e| panic!("{given}: {e}"));
        assert!(
            rel(m.return_period_h, hours) < 1e-12,
            "{given}: {} h",
            m.return_period_h
        );
    }
}

/// Regression (was: headings 0–180° meant waves from port only, so the symmetric AALC's
/// bow port slam was 591k lb and bow stbd 575k lb): an oblique heading stands for waves
/// from either side, half its probability each, and a symmetric craft's loads come out
/// mirror-symmetric.
#[test]
fn oblique_headings_count_from_both_sides() {
    let both = ONE.replacen("headings_from_both_sides: false\n", "", 1);
    let m = parse("one.yaml", &both).unwrap();
    assert!(m.headings_from_both_sides, "the default");
    let r = m.run(&|_, _| {}).unwrap();
    let c: Vec<_> = r.conditions.iter().collect();
    assert_eq!(c.len(), 2);
    assert_eq!(
        (c[0].condition.heading_deg, c[1].condition.heading_deg),
        (135.0, -135.0)
    );
    for ci in &c {
        assert!(rel(ci.condition.probability, 0.5) < 1e-15);
    }
    // Along the hull the two sides give the same rms; torsion flips sign only.
    for kind in [LoadKind::Shear, LoadKind::Bending, LoadKind::Torsion] {
        let peak = c[0]
            .moments
            .load(kind)
            .iter()
            .map(|x| x.rms())
            .fold(0.0, f64::max);
        for (a, b) in c[0].moments.load(kind).iter().zip(c[1].moments.load(kind)) {
            assert!((a.rms() - b.rms()).abs() <= 1e-9 * peak, "{kind:?}");
        }
    }
    // Across it, station y from one side is station −y from the other (away from y = 0,
    // where a point load's one-sided shear V(0⁻) mirrors into V(0⁺)).
    let ys = &r.stations_y_m;
    for kind in [LoadKind::TransverseShear, LoadKind::TransverseBending] {
        let (a, b) = (c[0].moments.load(kind), c[1].moments.load(kind));
        let peak = a.iter().map(|x| x.rms()).fold(0.0, f64::max);
        for (i, y) in ys.iter().enumerate() {
            if y.abs() < 1e-9 {
                continue;
            }
            let j = ys.iter().position(|z| (z + y).abs() < 1e-9).unwrap();
            assert!(
                (a[i].rms() - b[j].rms()).abs() <= 1e-9 * peak,
                "{kind:?} at y = {y}"
            );
        }
    }
    // And the mirrored bow corners slam alike.
    let lim = acv_loads::mission::design::DesignLoads::compute(&m, &r).unwrap();
    let force = |n: &str| {
        lim.points
            .iter()
            .find(|p| p.name == n)
            .unwrap()
            .design_force_n
    };
    let (port, stbd) = (force("bow port"), force("bow stbd"));
    assert!(
        port > 0.0 && rel(port, stbd) < 1e-9,
        "port {port} vs stbd {stbd}"
    );
}

/// Two on-cushion cells (10–20 kn at Hs 4 ft, P 0.6; 20–30 kn at Hs 8 ft, P 0.4), beam,
/// bow and head seas, both weights: 12 conditions whose σ distributions differ in shape,
/// run under each `seaway_levels` choice (the per-condition moments are the same in all).
fn k_sigma_text(option: Option<&str>) -> String {
    let t = ONE
        .replace(r#"["20 kn", "30 kn"]"#, r#"["10 kn", "20 kn", "30 kn"]"#)
        .replace("[2, 4]", "[2, 4, 8]")
        .replace("[[1.0]]", "[[0.6, 0.0], [0.0, 0.4]]")
        .replace("{ 135: 1.0 }", "{ 90: 0.2, 135: 0.3, 180: 0.5 }")
        .replace("{ heavy: 1.0 }", "{ heavy: 0.6, light: 0.4 }");
    match option {
        None => t,
        Some(o) => t.replacen(
            "units: us\n",
            &format!("units: us\nseaway_levels: {o}\n"),
            1,
        ),
    }
}

/// (full, k_sigma_most_severe, k_sigma_most_frequent), each run once.
fn k_sigma_runs() -> &'static [MissionResult; 3] {
    static R: OnceLock<[MissionResult; 3]> = OnceLock::new();
    R.get_or_init(|| {
        [
            None,
            Some("k_sigma_most_severe"),
            Some("k_sigma_most_frequent"),
        ]
        .map(|o| {
            parse("ks.yaml", &k_sigma_text(o))
                .unwrap()
                .run(&|_, _| {})
                .unwrap()
        })
    })
}

/// `seaway_levels: k_sigma_most_severe | k_sigma_most_frequent` (the paper's shortcut):
/// the level at every station is Kσ × σ_c(x) of one condition c, Kσ = L/σ_c at mid-section
/// (centreline for the transverse loads) from the full long-term sum. Checked against the
/// same figures rebuilt here from the per-condition moments: the condition choice, the
/// long-term level at the reference station, Kσ and every station's level; the reference
/// station keeps the full level exactly, other stations differ from the full sum, and the
/// result records the choice and the scaling.
#[test]
fn k_sigma_shortcut_scales_one_condition_by_the_mid_section_k_sigma() {
    use acv_loads::mission::run::SeawayLevels;
    let [full, severe, frequent] = k_sigma_runs();
    assert_eq!(full.conditions.len(), 12);
    assert_eq!(full.seaway_levels, SeawayLevels::Full);
    assert_eq!(full.k_sigma_scaling.0, [None; 5]);
    let mut applied = 0;
    for (r, most_severe) in [(severe, true), (frequent, false)] {
        let option = r.seaway_levels;
        assert_eq!(
            option,
            if most_severe {
                SeawayLevels::KSigmaMostSevere
            } else {
                SeawayLevels::KSigmaMostFrequent
            }
        );
        assert_eq!(r.conditions, full.conditions, "same conditions and moments");
        assert_eq!(r.stations_x_m, full.stations_x_m);
        for kind in LoadKind::ALL {
            let at = if kind.is_transverse() {
                r.centreline_index
            } else {
                r.mid_index
            };
            let sigma = |c: usize| -> Vec<f64> {
                r.conditions[c]
                    .moments
                    .load(kind)
                    .iter()
                    .map(|m| m.rms())
                    .collect()
            };
            // The condition, by hand: largest σ at the reference station, or largest P.
            let mut c = 0;
            for i in 0..r.conditions.len() {
                let better = if most_severe {
                    sigma(i)[at] >= sigma(c)[at]
                } else {
                    r.conditions[i].condition.probability >= r.conditions[c].condition.probability
                };
                if better {
                    c = i;
                }
            }
            // The long-term level at the reference station from the raw moments.
            let terms: Vec<RateTerm> = r
                .conditions
                .iter()
                .map(|cr| {
                    let m = cr.moments.load(kind)[at];
                    RateTerm {
                        probability: cr.condition.probability,
                        mean_frequency_hz: m.mean_frequency_hz(),
                        sigma: m.rms(),
                    }
                })
                .collect();
            let level = level_at_rate(&terms, 1.0 / 50.0);
            assert!(level > 0.0, "{option:?} {kind:?}");
            let s = sigma(c);
            if s[at] <= 1e-9 * level {
                // Undefined here: the full sum (see the fallback test).
                assert_eq!(r.k_sigma_scaling[kind], None, "{option:?} {kind:?}");
                assert_eq!(r.level(kind), full.level(kind), "{option:?} {kind:?}");
                continue;
            }
            applied += 1;
            let k_sigma = level / s[at];
            let scaling = r.k_sigma_scaling[kind].unwrap_or_else(|| panic!("{option:?} {kind:?}"));
            assert_eq!(scaling.condition, c, "{option:?} {kind:?}");
            assert!(rel(scaling.k_sigma, k_sigma) < 1e-12, "{option:?} {kind:?}");
            let (kf, ks) = r.k_sigma(kind);
            assert!(rel(if most_severe { ks } else { kf }, k_sigma) < 1e-12);
            let got = r.level(kind);
            assert_eq!(got.len(), s.len());
            // Exactly the full level at the reference station.
            assert_eq!(
                got[at].to_bits(),
                full.level(kind)[at].to_bits(),
                "{kind:?}"
            );
            assert!(rel(got[at], level) < 1e-12);
            // Largest departure from the full sum, relative to the reference level.
            let mut differs: f64 = 0.0;
            for (i, (g, si)) in got.iter().zip(&s).enumerate() {
                let want = k_sigma * si;
                assert!(
                    (g - want).abs() <= 1e-12 * level,
                    "{option:?} {kind:?}[{i}]: {g} vs Kσ·σ {want}"
                );
                differs = differs.max((g - full.level(kind)[i]).abs() / level);
            }
            // Far above round-off for every load (the transverse shapes differ least,
            // ~3e-4 here), and by more than 1 % for bending.
            let floor = if kind == LoadKind::Bending {
                1e-2
            } else {
                1e-6
            };
            let differs = differs > floor;
            assert!(
                differs,
                "{option:?} {kind:?}: the shortcut equals the full sum"
            );
        }
    }
    assert!(applied >= 8, "the shortcut applied to only {applied} loads");
}

/// Under `k_sigma_most_frequent` the most probable condition here is in head seas, where
/// torsion vanishes by symmetry (σ is round-off): Kσ cannot scale it, so the torsion levels
/// are the full long-term sum and `k_sigma_scaling` says so with `None`.
#[test]
fn k_sigma_shortcut_falls_back_to_the_full_sum_where_sigma_is_round_off() {
    let [full, _, frequent] = k_sigma_runs();
    let t = LoadKind::Torsion;
    let c = frequent
        .conditions
        .iter()
        .max_by(|a, b| a.condition.probability.total_cmp(&b.condition.probability))
        .unwrap();
    assert_eq!(c.condition.heading_deg, 180.0);
    let level = full.level(LoadKind::Torsion)[full.mid_index];
    assert!(c.moments.load(LoadKind::Torsion)[full.mid_index].rms() <= 1e-9 * level);
    assert_eq!(frequent.k_sigma_scaling[t], None);
    assert_eq!(frequent.limit_levels[t], full.limit_levels[t]);
    assert!(
        frequent.k_sigma_scaling[LoadKind::Bending].is_some(),
        "bending is scaled"
    );
}

/// `stations: { at_x: […], at_y: […] }` (lengths in the file's units, unit strings allowed)
/// gives the stations and levels of `{ along: 11, across: 5 }` when the lists hold the same
/// positions: here only the interior ones, so the ends, mid-section and c.g.s are the added
/// ones. A list can be combined with a count in the other direction.
#[test]
fn station_lists_equal_counts_when_they_coincide() {
    let counts = parse("one.yaml", ONE).unwrap();
    let lists = parse(
        "one.yaml",
        &edit(
            "stations: { along: 11, across: 5 }",
            r#"stations: { at_x: [73.98, 8.22, 16.44, 24.66, 32.88, "41.1 ft", 49.32, 57.54, "20.043648 m"], at_y: ["-10.5 ft", 10.5] }"#,
        ),
    )
    .unwrap();
    let mixed = parse(
        "one.yaml",
        &edit(
            "stations: { along: 11, across: 5 }",
            "stations: { along: 11, at_y: [0, 10.5, -10.5] }",
        ),
    )
    .unwrap();
    let l = counts.craft.length_m;
    let (cx, cy) = counts.station_lists();
    for m in [&lists, &mixed] {
        let (x, y) = m.station_lists();
        assert_eq!(x.len(), cx.len(), "{x:?} vs {cx:?}");
        assert_eq!(y.len(), cy.len(), "{y:?} vs {cy:?}");
        for (a, b) in x.iter().zip(&cx).chain(y.iter().zip(&cy)) {
            assert!((a - b).abs() < 1e-12 * l, "{a} vs {b}");
        }
    }
    let (a, b) = (
        counts.run(&|_, _| {}).unwrap(),
        lists.run(&|_, _| {}).unwrap(),
    );
    assert_eq!(
        (a.mid_index, a.centreline_index),
        (b.mid_index, b.centreline_index)
    );
    for kind in LoadKind::ALL {
        let (la, lb) = (a.level(kind), b.level(kind));
        let top = la.iter().cloned().fold(0.0, f64::max);
        assert!(top > 0.0);
        for (i, (p, q)) in la.iter().zip(lb).enumerate() {
            assert!((p - q).abs() <= 1e-9 * top, "{kind:?}[{i}]: {p} vs {q}");
        }
    }
}

/// Station lists and `seaway_levels` give errors at the offending value: a station outside
/// the hull (naming the list index and the bounds in the file's units), a wrong unit, an
/// empty list, a count and a list in the same direction, an unknown `seaway_levels`.
#[test]
fn bad_station_lists_and_seaway_levels_are_clear_errors() {
    let f = "one.yaml";
    let stations = "stations: { along: 11, across: 5 }";
    let with = |s: &str| edit(stations, s);
    let cases: Vec<(String, &str, Vec<&str>)> = vec![
        (
            with("stations: { at_x: [10, 90], across: 5 }"),
            "90]",
            vec!["`stations.at_x[1]`", "x = 90.00 ft", "outside the hull", "0 to 82.20 ft from the aft edge"],
        ),
        (
            with(r#"stations: { along: 11, at_y: [0, "-7 m"] }"#),
            r#""-7 m""#,
            vec!["`stations.at_y[1]`", "y = -22.97 ft", "-21.00 to 21.00 ft from the centreline"],
        ),
        (
            with(r#"stations: { at_x: ["10 kn"] }"#),
            r#""10 kn""#,
            vec!["`stations.at_x[0]`", "not a unit of length"],
        ),
        (
            with("stations: { at_x: [], across: 5 }"),
            "[]",
            vec!["`stations.at_x`", "at least one station"],
        ),
        (
            with("stations: { along: 11, at_x: [10], across: 5 }"),
            "[10]",
            vec!["`stations.at_x`", "either `stations.along`", "not both"],
        ),
        (
            with("stations: { across: 5, at_y: [1] }"),
            "[1]",
            vec!["`stations.at_y`", "either `stations.across`", "not both"],
        ),
        (
            edit("units: us\n", "units: us\nseaway_levels: k_sigma\n"),
            "k_sigma\n",
            vec![
                "`seaway_levels`",
                "`k_sigma` is not one of full (default), k_sigma_most_severe, k_sigma_most_frequent",
            ],
        ),
    ];
    for (text, needle, needles) in &cases {
        let e = error_of(f, text);
        let place = at(f, text, needle);
        assert!(e.starts_with(&place), "`{e}` should start with `{place}`");
        for n in needles {
            assert!(e.contains(n), "`{e}` should mention `{n}`");
        }
    }
}

/// Regression (issue 9): two heading keys that are the same angle (`180` and `180.0`) were
/// both run, the heading counted twice. They are refused, naming the field and the line;
/// -180 is outside 0–180 and refused too.
#[test]
fn headings_that_are_the_same_angle_are_refused() {
    let f = "one.yaml";
    let t = edit("{ 135: 1.0 }", "{ 180: 0.5, 180.0: 0.5 }");
    let e = error_of(f, &t);
    for needle in [
        "regimes.on_cushion_water.headings",
        "`180`",
        "`180.0`",
        "same angle",
    ] {
        assert!(e.contains(needle), "`{needle}` not in: {e}");
    }
    assert!(e.contains(&line_of(f, &t, "180: 0.5")), "{e}");
    let t = edit("{ 135: 1.0 }", "{ 180: 0.5, -180: 0.5 }");
    let e = error_of(f, &t);
    assert!(
        e.contains("regimes.on_cushion_water.headings") && e.contains("outside 0–180"),
        "{e}"
    );
}

// Regression (issue 9): a `units: si` mission whose numbers are feet ran, reading Hs 8.2 ft
// as 8.2 m, and doubled the slam force without a word.
#[test]
fn mission_in_feet_declared_si_is_refused_at_its_wave_heights() {
    let text = shipped_text("aalc.yaml").replacen("units: us", "units: si", 1);
    let e = parse("aalc.yaml", &text).unwrap_err().to_string();
    assert!(
        e.contains("regimes.on_cushion_water.envelope.wave_height_edges"),
        "{e}"
    );
    assert!(
        e.contains("8.200 m") && e.contains("skirt depths (4.572 m)"),
        "{e}"
    );
    assert!(e.contains("are these feet or knots?"), "{e}");
    // It points at the edge as written: line and column of `8.20`.
    let line = text
        .lines()
        .position(|l| l.contains("wave_height_edges: [0, 1.64, 4.10, 8.20]   # ft"))
        .unwrap()
        + 1;
    assert!(e.starts_with(&format!("aalc.yaml:{line}:")), "{e}");
}

#[test]
fn significant_wave_height_above_any_measured_sea_is_refused() {
    // Hull-borne (no skirt-depth rule): 70 ft = 21.3 m is above the 20 m bound.
    let text = shipped_text("aalc.yaml").replacen(
        "      wave_height_edges: [0, 1.64, 4.10, 8.20]\n",
        "      wave_height_edges: [0, 1.64, 4.10, 70]\n",
        1,
    );
    let e = parse("aalc.yaml", &text).unwrap_err().to_string();
    assert!(
        e.contains("regimes.off_cushion_water.envelope.wave_height_edges"),
        "{e}"
    );
    assert!(e.contains("above any measured sea (65.62 ft)"), "{e}");
}

#[test]
fn speed_above_any_acv_is_refused() {
    let text = shipped_text("aalc.yaml").replacen("\"50 kn\"]", "\"200 kn\"]", 1);
    let e = parse("aalc.yaml", &text).unwrap_err().to_string();
    assert!(
        e.contains("regimes.on_cushion_water.envelope.speed_edges"),
        "{e}"
    );
    assert!(e.contains("(200 kn) is above any ACV's (150 kn)"), "{e}");
}

/// `frequency_grid` (issue 12): the grid is the mission's, its step sets the number of
/// frequencies, the results converge as it is refined, and a value out of range names the
/// key and its place.
#[test]
fn frequency_grid_is_read_from_the_mission_and_checked() {
    let m = parse("one.yaml", ONE).unwrap();
    assert_eq!(m.frequency_grid, GridSpec::default());
    let coarse = parse(
        "one.yaml",
        &format!("{ONE}frequency_grid: {{ ln_step: 0.1, points_per_panel: 3 }}\n"),
    )
    .unwrap();
    assert_eq!(coarse.frequency_grid.ln_step, 0.1);
    assert_eq!(coarse.frequency_grid.points_per_panel, 3);
    let (a, b) = (m.run(&|_, _| {}).unwrap(), coarse.run(&|_, _| {}).unwrap());
    let fine = parse(
        "one.yaml",
        &format!("{ONE}frequency_grid: {{ ln_step: 0.025 }}\n"),
    )
    .unwrap()
    .run(&|_, _| {})
    .unwrap();
    // Coarser grid, larger error against the fine grid (the default converges to < 1e-3).
    let mid = a.mid_index;
    let level = |r: &MissionResult| r.level(LoadKind::Bending)[mid];
    let (ea, eb) = (rel(level(&a), level(&fine)), rel(level(&b), level(&fine)));
    assert!(ea < 1e-3 && ea < eb, "default {ea} vs coarse {eb}");
    let t = format!("{ONE}frequency_grid: {{ ln_step: 2.0 }}\n");
    let e = error_of("one.yaml", &t);
    let place = at("one.yaml", &t, "2.0 }");
    assert!(
        e.contains(&place) && e.contains("frequency_grid.ln_step") && e.contains("[1e-6, 1]"),
        "{e}"
    );
    let t = format!("{ONE}frequency_grid: {{ points: 4 }}\n");
    assert!(error_of("one.yaml", &t).contains("points"));
}

/// Regression (bug: the level-0 rate of torsion and of transverse shear at the centreline
/// counted the "mean frequency" of conditions where the load vanishes by symmetry, the
/// ratio of two round-off moments, so it moved when the kernel's arithmetic was reordered):
/// such conditions have no peaks, and the rate at level 0 sums the others alone.
#[test]
fn loads_that_vanish_by_symmetry_add_no_crossings_at_level_zero() {
    let (_, r) = aalc();
    let at = r.mid_index;
    let rms: Vec<f64> = r
        .conditions
        .iter()
        .map(|c| c.moments.load(LoadKind::Torsion)[at].rms())
        .collect();
    let largest = rms.iter().copied().fold(0.0, f64::max);
    let vanishing: Vec<usize> = (0..rms.len())
        .filter(|&c| rms[c] <= 1e-9 * largest)
        .collect();
    // Head and following seas: torsion of the symmetric craft is round-off there, not zero.
    assert!(!vanishing.is_empty(), "no condition with round-off torsion");
    let terms = r.terms(LoadKind::Torsion, at);
    let mut by_hand = 0.0;
    let mut round_off_rate = 0.0;
    for (c, t) in terms.iter().enumerate() {
        let m = r.conditions[c].moments.load(LoadKind::Torsion)[at];
        let rate = 3600.0 * r.conditions[c].condition.probability * m.mean_frequency_hz();
        if vanishing.contains(&c) {
            assert_eq!(t.sigma, 0.0, "condition {c}");
            round_off_rate += rate;
        } else {
            assert_eq!(t.sigma, m.rms(), "condition {c}");
            by_hand += rate;
        }
    }
    assert!(
        round_off_rate > 0.01 * by_hand,
        "the round-off conditions matter at level 0"
    );
    let f0 = exceedance_rate_per_hour(&terms, 0.0);
    assert!(rel(f0, by_hand) < 1e-12, "{f0} against {by_hand} per hour");
    assert_eq!(r.exceedance_curve(LoadKind::Torsion, at, 5)[0].1, f0);
}
