//! Hull-borne strip theory (`strip_theory`, Salvesen, Tuck & Faltinsen 1970; docs/hull-borne.md):
//! closure of the strip load field at the free ends, the floating box reproduced exactly by
//! strip theory with the box's constants as section coefficients, the long-wave limit,
//! heading symmetry, US = SI, the `hull:` section's errors.

use crate::common;

use acv_loads::craft::hull::{Hull, HullSection};
use acv_loads::craft::Craft;
use acv_loads::dynamics::{Encounter, Model};
use acv_loads::loads::{self, LoadKind, Stations};
use acv_loads::strip_theory::{BoxSections, StripModel, DEFAULT_STRIPS};
use common::*;
use num_complex::Complex64;
use proptest::prelude::*;

/// A box hull over the whole cushion, its draft the weight of `condition` over ρ g A (so
/// the box model's draft), KG at half that draft (no KB − KG term: the box model has none).
fn box_hull(craft: &Craft, condition: usize, stations: usize) -> Hull {
    let (l, b) = (craft.length_m, craft.beam_m);
    let t = craft.total_mass_kg(condition) / (craft.water_density_kg_m3 * l * b);
    Hull {
        sections: (0..stations)
            .map(|i| HullSection {
                x_from_aft_m: l * i as f64 / (stations - 1) as f64,
                beam_m: b,
                draft_m: t,
                area_coefficient: 1.0,
            })
            .collect(),
        reference_condition: condition,
        kg_m: t / 2.0,
    }
}

fn with_box_hull(mut craft: Craft, condition: usize) -> Craft {
    craft.hull = Some(box_hull(&craft, condition, 3));
    craft
}

/// Strip ends: the stations at which strip theory's longitudinal loads are the continuous
/// strip forces'.
fn strip_ends(m: &StripModel) -> Stations {
    let mut x: Vec<f64> = m.strips.iter().map(|s| s.x_aft_m).collect();
    x.push(m.strips.last().unwrap().x_fwd_m);
    let pf = &m.cfg.planform;
    Stations {
        x_m: x,
        y_m: vec![pf.y_port_m, pf.y_stbd_m],
    }
}

fn peak(v: &[Complex64]) -> f64 {
    v.iter().map(|z| z.norm()).fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(proptest_config(48))]

    /// Closure of the strip-theory load field (strip forces + rigid-body inertia) at the free
    /// ends, at speed, every heading incl. following seas, for random craft: the equations of
    /// motion are the sums of the same point forces the integrator sees.
    #[test]
    fn strip_theory_fields_close_at_the_free_ends(
        spec in any_craft(),
        zeta in 0.05f64..0.5,
        k in 1e-3f64..1.5,
        chi in 0.0f64..=180.0,
        u in 0.0f64..10.0,
        n in 1usize..50,
    ) {
        let craft = with_box_hull(spec.craft(), 0);
        let model = StripModel::new(&craft, 0, u, n).unwrap();
        let hydro = BoxSections { cfg: craft.floating_configuration(0, zeta) };
        let e = wave(k, deg(chi), u);
        prop_assume!(e.omega_e_rad_s.abs() > 1e-3);
        let s = model.solve(e, &hydro).unwrap();
        let field = model.load_field(&s);
        let r = loads::closure_residual(&field, &model.cfg.planform);
        prop_assert!(r <= 1e-9, "strip-theory closure residual {r}");
    }

    /// With the box model's constants as section coefficients, at zero speed, strip theory
    /// is the floating box: the same motions and, at the strip ends, the same longitudinal
    /// shear, bending and torsion (to round-off), for random craft, headings, frequencies
    /// and strip counts.
    #[test]
    fn strip_theory_with_box_coefficients_is_the_floating_box(
        spec in any_craft(),
        zeta in 0.05f64..0.5,
        k in 1e-3f64..1.5,
        chi in 0.0f64..=180.0,
        n in 1usize..50,
    ) {
        let craft = with_box_hull(spec.craft(), 0);
        let cfg = craft.floating_configuration(0, zeta);
        let model = StripModel::new(&craft, 0, 0.0, n).unwrap();
        let hydro = BoxSections { cfg: cfg.clone() };
        let e = wave(k, deg(chi), 0.0);
        let s = model.solve(e, &hydro).unwrap();
        let boxm = Model::new(&cfg);
        let b = boxm.solve(e).unwrap();
        let scale = b.heave.norm() + (b.pitch.norm() + b.roll.norm()) * cfg.length_m();
        for (p, q) in [(s.motion.heave, b.heave), (s.motion.pitch * cfg.length_m(), b.pitch * cfg.length_m()), (s.motion.roll * cfg.length_m(), b.roll * cfg.length_m())] {
            prop_assert!((p - q).norm() <= 1e-9 * scale, "strip {p} vs box {q}");
        }
        let st = strip_ends(&model);
        let ls = loads::integrate(&model.load_field(&s), &cfg.planform, &st);
        let lb = loads::transfer_functions(&boxm, &b, &st);
        for kind in [LoadKind::Shear, LoadKind::Bending, LoadKind::Torsion] {
            let (a, c) = (ls.get(kind), lb.get(kind));
            let gross = loads::gross_load_n(&loads::seaway_field(&boxm, &b), &cfg.planform)
                * if kind == LoadKind::Shear { 1.0 } else { cfg.length_m() };
            for (p, q) in a.iter().zip(c) {
                prop_assert!((p - q).norm() <= 1e-9 * gross, "{kind:?}: strip {p} vs box {q} (gross {gross})");
            }
        }
    }
}

/// The shipped AALC with its hull: strip theory with the box's constants, at 10 kn, from
/// each side of the bow: heave and pitch are the same, roll and torsion change sign
/// (a port/starboard symmetric craft and hull).
#[test]
fn plus_and_minus_heading_mirror() {
    let craft = shipped("aalc-150.yaml");
    let model = StripModel::new(&craft, 0, 10.0 * 0.514444, DEFAULT_STRIPS).unwrap();
    let hydro = BoxSections {
        cfg: craft.floating_configuration(0, 0.2),
    };
    for chi in [30.0, 60.0, 135.0] {
        for w in [0.3, 0.7, 1.2] {
            let p = model
                .solve(Encounter::deep_water(w, 5.144, deg(chi)), &hydro)
                .unwrap();
            let m = model
                .solve(Encounter::deep_water(w, 5.144, deg(-chi)), &hydro)
                .unwrap();
            let (a, b) = (p.motion, m.motion);
            assert!((a.heave - b.heave).norm() <= 1e-9 * a.heave.norm().max(1e-6));
            assert!((a.pitch - b.pitch).norm() <= 1e-9 * a.pitch.norm().max(1e-9));
            assert!((a.roll + b.roll).norm() <= 1e-9 * a.roll.norm().max(1e-9));
            let st = strip_ends(&model);
            let la = loads::integrate(&model.load_field(&p), &model.cfg.planform, &st);
            let lb = loads::integrate(&model.load_field(&m), &model.cfg.planform, &st);
            let tp = peak(&la.torsion_nm).max(1e-6);
            for (x, y) in la.torsion_nm.iter().zip(&lb.torsion_nm) {
                assert!((x + y).norm() <= 1e-8 * tp, "torsion {x} vs {y}");
            }
            let bp = peak(&la.bending_nm);
            for (x, y) in la.bending_nm.iter().zip(&lb.bending_nm) {
                assert!((x - y).norm() <= 1e-8 * bp, "bending {x} vs {y}");
            }
        }
    }
}

/// Long waves, every heading, at rest and at speed: the hull follows the surface (heave → −1,
/// the craft rising with the wave, z down) and the sectional loads vanish as O(ω²) relative
/// to the weight — at speed too, because the steps of m̃ carry the water's velocity in the
/// relative velocity (without it the bow step U² m̃ θ would leave loads O(ω)).
#[test]
fn long_waves_are_followed() {
    let craft = shipped("aalc-150.yaml");
    let mg = craft.total_mass_kg(0) * craft.gravity_mps2;
    let lscale = mg * craft.length_m;
    // At speed undamped: the box's damping is frequency-independent, so its U b/ω_e step
    // term would not vanish as ω → 0 (a real section's b₃₃ ∝ ω does).
    for (u, zeta) in [(0.0, 0.2), (5.0, 0.0)] {
        let hydro = BoxSections {
            cfg: craft.floating_configuration(0, zeta),
        };
        let model = StripModel::new(&craft, 0, u, DEFAULT_STRIPS).unwrap();
        for chi in [0.0, 45.0, 90.0, 150.0, 180.0] {
            let at = |w: f64| {
                let s = model
                    .solve(Encounter::deep_water(w, u, deg(chi)), &hydro)
                    .unwrap();
                let st = strip_ends(&model);
                let l = loads::integrate(&model.load_field(&s), &model.cfg.planform, &st);
                (s.motion, peak(&l.bending_nm), peak(&l.shear_n))
            };
            let (m1, b1, v1) = at(0.004);
            let (_, b2, _) = at(0.002);
            assert!(
                (m1.heave + 1.0).norm() < 1e-3,
                "heave {} at χ {chi}, U {u}",
                m1.heave
            );
            assert!(m1.roll.norm() < 1e-3, "roll {}", m1.roll);
            assert!(
                b1 < 1e-6 * lscale && v1 < 1e-6 * mg,
                "bending {b1}, shear {v1} at χ {chi}, U {u}"
            );
            if u > 0.0 && chi != 90.0 {
                assert!(
                    (b1 / b2 - 4.0).abs() < 0.2,
                    "bending {b1} at ω, {b2} at ω/2: not O(ω²)"
                );
            }
        }
    }
}

/// The same craft in US and SI files gives the same strip-theory motions and loads.
#[test]
fn us_and_si_craft_files_agree() {
    let us = shipped("aalc-150.yaml");
    let si = shipped("aalc-150-si.yaml");
    for (a, b) in [(&us, &si)] {
        let ma = StripModel::new(a, 1, 3.0, DEFAULT_STRIPS).unwrap();
        let mb = StripModel::new(b, 1, 3.0, DEFAULT_STRIPS).unwrap();
        let ha = BoxSections {
            cfg: a.floating_configuration(1, 0.2),
        };
        let hb = BoxSections {
            cfg: b.floating_configuration(1, 0.2),
        };
        let e = Encounter::deep_water(0.8, 3.0, deg(135.0));
        let sa = ma.solve(e, &ha).unwrap();
        let sb = mb.solve(e, &hb).unwrap();
        for (p, q) in [
            (sa.motion.heave, sb.motion.heave),
            (sa.motion.pitch, sb.motion.pitch),
            (sa.motion.roll, sb.motion.roll),
        ] {
            assert!((p - q).norm() <= 1e-9 * p.norm(), "{p} vs {q}");
        }
    }
}

/// The hull section's errors name the field and say what was expected.
#[test]
fn bad_hull_sections_are_refused_with_the_field_named() {
    let base = include_str!("../data/craft/aalc-150.yaml");
    let cut = &base[..base.find("\nhull:").unwrap()];
    let cases = [
        ("kg: 6\n  sections:\n    - { x: 0, beam: 42, draft: 1.447 }\n", "hull.sections"),
        ("kg: 6\n  sections:\n    - { x: 0, beam: 42, draft: 1.447 }\n    - { x: 90, beam: 42, draft: 1.447 }\n", "hull.sections[1].x"),
        ("kg: 6\n  sections:\n    - { x: 0, beam: 50, draft: 1.447 }\n    - { x: 82.2, beam: 42, draft: 1.447 }\n", "hull.sections[0].beam"),
        ("kg: 6\n  sections:\n    - { x: 0, beam: 42, draft: 3 }\n    - { x: 82.2, beam: 42, draft: 3 }\n", "hull.sections"),
        ("kg: 6\n  sections:\n    - { x: 10, beam: 42, draft: 1.447 }\n    - { x: 5, beam: 42, draft: 1.447 }\n", "hull.sections[1].x"),
        ("kg: -1\n  sections:\n    - { x: 0, beam: 42, draft: 1.447 }\n    - { x: 82.2, beam: 42, draft: 1.447 }\n", "hull.kg"),
        ("kg: 6\n  draft_at: medium\n  sections:\n    - { x: 0, beam: 42, draft: 1.447 }\n    - { x: 82.2, beam: 42, draft: 1.447 }\n", "hull.draft_at"),
        ("kg: 6\n  sections:\n    - { x: 0, beam: 42, draft: 1.447, area_coefficient: 1.2 }\n    - { x: 82.2, beam: 42, draft: 1.447 }\n", "hull.sections[0].area_coefficient"),
    ];
    for (hull, field) in cases {
        let text = format!("{cut}\nhull:\n  {hull}");
        let err = acv_loads::read_craft("bad.yaml", &text)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(field) && err.contains("bad.yaml"),
            "{field}: {err}"
        );
    }
    // The shipped hull displaces the heavy weight (within the 5 % the reader allows).
    let c = shipped("aalc-150.yaml");
    let h = c.hull.as_ref().unwrap();
    let disp = h.volume_m3() * c.water_density_kg_m3;
    assert!((disp / c.total_mass_kg(0) - 1.0).abs() < 1e-3);
}

// ---------------------------------------------------------------------------------------
// Strip theory on the 2-D close-fit sections of `hydro` (the shipped AALC hull).
// ---------------------------------------------------------------------------------------

use acv_loads::strip_theory::HullSections;

/// Closure of the strip load field with the real section coefficients, both weights (the
/// light one at its parallel-sinkage draft), at rest and at speed, every heading incl.
/// following seas with ω_e < 0.
#[test]
fn hull_sections_fields_close_at_the_free_ends() {
    let craft = shipped("aalc-150.yaml");
    for w in [0, 1] {
        let base = StripModel::new(&craft, w, 0.0, DEFAULT_STRIPS).unwrap();
        let hydro = HullSections::new(&base).unwrap();
        for u in [0.0, 5.144, 12.0] {
            let model = StripModel::new(&craft, w, u, DEFAULT_STRIPS).unwrap();
            for chi in [0.0, 30.0, 90.0, 135.0, 180.0] {
                for omega in [0.1, 0.5, 0.9, 1.3, 2.0, 4.0, 15.0] {
                    let e = Encounter::deep_water(omega, u, deg(chi));
                    if e.omega_e_rad_s.abs() < 1e-3 {
                        continue;
                    }
                    let s = model.solve(e, &hydro).unwrap();
                    let r = loads::closure_residual(&model.load_field(&s), &model.cfg.planform);
                    assert!(
                        r <= 1e-9,
                        "closure {r} at weight {w}, U {u}, χ {chi}, ω {omega}"
                    );
                }
            }
        }
    }
}

/// ±χ mirror and US = SI with the real sections.
#[test]
fn hull_sections_mirror_and_unit_invariance() {
    let us = shipped("aalc-150.yaml");
    let si = shipped("aalc-150-si.yaml");
    let mu = StripModel::new(&us, 0, 5.0, DEFAULT_STRIPS).unwrap();
    let ms = StripModel::new(&si, 0, 5.0, DEFAULT_STRIPS).unwrap();
    let (hu, hs) = (
        HullSections::new(&mu).unwrap(),
        HullSections::new(&ms).unwrap(),
    );
    for chi in [45.0, 90.0, 150.0] {
        for omega in [0.4, 0.8, 1.5] {
            let p = mu
                .solve(Encounter::deep_water(omega, 5.0, deg(chi)), &hu)
                .unwrap()
                .motion;
            let m = mu
                .solve(Encounter::deep_water(omega, 5.0, deg(-chi)), &hu)
                .unwrap()
                .motion;
            let s = ms
                .solve(Encounter::deep_water(omega, 5.0, deg(chi)), &hs)
                .unwrap()
                .motion;
            let scale = p.heave.norm() + (p.pitch.norm() + p.roll.norm()) * us.length_m;
            for (a, b, c) in [(p.heave, m.heave, s.heave), (p.pitch, m.pitch, s.pitch)] {
                assert!((a - b).norm() <= 1e-9 * scale, "mirror {a} vs {b}");
                assert!((a - c).norm() <= 1e-7 * scale, "US {a} vs SI {c}");
            }
            assert!(
                (p.roll + m.roll).norm() <= 1e-9 * scale,
                "roll {} vs {}",
                p.roll,
                m.roll
            );
            assert!(
                (p.roll - s.roll).norm() <= 1e-7 * scale,
                "roll US {} vs SI {}",
                p.roll,
                s.roll
            );
        }
    }
}

/// Long waves with the real sections at rest: the hull follows the surface.
#[test]
fn hull_sections_long_waves_are_followed() {
    let craft = shipped("aalc-150.yaml");
    let model = StripModel::new(&craft, 0, 0.0, DEFAULT_STRIPS).unwrap();
    let hydro = HullSections::new(&model).unwrap();
    for chi in [0.0, 60.0, 90.0, 180.0] {
        let s = model
            .solve(Encounter::deep_water(0.05, 0.0, deg(chi)), &hydro)
            .unwrap();
        assert!(
            (s.motion.heave + 1.0).norm() < 2e-3,
            "heave {} at χ {chi}",
            s.motion.heave
        );
        let k = 0.05f64.powi(2) / craft.gravity_mps2;
        // Pitch follows the wave slope k cos χ (bow up on the rising slope), roll the
        // transverse slope (starboard down where the surface falls to starboard).
        let slope = k * deg(chi).cos();
        assert!(
            (s.motion.pitch.norm() - slope.abs()).abs() < 0.02 * k,
            "pitch {} vs slope {slope}",
            s.motion.pitch
        );
    }
}

// ---------------------------------------------------------------------------------------
// The mission's `hull_borne_model`.
// ---------------------------------------------------------------------------------------

use acv_loads::mission::Mission;

/// One hull-borne cell (5–10 kn, Hs 4.1–8.2 ft), head and beam seas, heavy, 11 × 5
/// stations, on the shipped AALC, with `model` as the `hull_borne_model` line (or none).
fn off_cushion_mission(model: Option<&str>) -> String {
    let line = model
        .map(|m| format!("    hull_borne_model: {m}\n"))
        .unwrap_or_default();
    format!(
        r#"name: hb
craft: ../data/craft/aalc-150.yaml
units: us
fractions: {{ water: 1.0, terrain: 0.0, on_cushion: 0.0, off_cushion: 1.0 }}
regimes:
  off_cushion_water:
    spectrum: {{ pierson_moskowitz: {{}} }}
{line}    envelope:
      speed_edges: ["5 kn", "10 kn"]
      wave_height_edges: [4.1, 8.2]
      probability: [[1.0]]
    headings: {{ 90: 0.5, 180: 0.5 }}
    weights: {{ heavy: 1.0 }}
stations: {{ along: 11, across: 5 }}
"#
    )
}

fn parse_mission(text: &str) -> acv_loads::Result<Mission> {
    let base = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("missions");
    let mut r = move |rel: &str| {
        let p = base.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| (p.display().to_string(), t))
            .map_err(|e| e.to_string())
    };
    Mission::from_yaml("hb.yaml", text, &mut r)
}

/// A mission without the key runs the box (old files keep their results, to the bit);
/// `strip_theory` runs strip theory, whose mid-section levels differ from the box's and
/// whose every condition was solved at every frequency.
#[test]
fn the_mission_chooses_the_hull_borne_model() {
    let run = |t: &str| {
        parse_mission(t)
            .unwrap()
            .run(&|_, _| {})
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let default = run(&off_cushion_mission(None));
    let boxed = run(&off_cushion_mission(Some("box")));
    let strip = run(&off_cushion_mission(Some("strip_theory")));
    let levels =
        |r: &acv_loads::mission::run::MissionResult, k: LoadKind| r.limit_levels[k].clone();
    for k in LoadKind::ALL {
        assert_eq!(levels(&default, k), levels(&boxed, k), "{k:?}");
    }
    let mid = strip.mid_index;
    let (b, s) = (
        levels(&boxed, LoadKind::Bending)[mid],
        levels(&strip, LoadKind::Bending)[mid],
    );
    assert!(s > 0.0 && (s - b).abs() > 1e-3 * b, "strip {s} vs box {b}");
    for c in &strip.conditions {
        assert!(
            c.moments.failed_abs_freq.is_empty(),
            "{:?}",
            c.moments.failed_abs_freq
        );
    }
}

/// `hull_borne_model` errors name the field and what was expected.
#[test]
fn bad_hull_borne_models_are_refused() {
    let err = |t: &str| parse_mission(t).unwrap_err().to_string();
    let e = err(&off_cushion_mission(Some("panel_code")));
    assert!(
        e.contains("regimes.off_cushion_water.hull_borne_model") && e.contains("strip_theory"),
        "{e}"
    );
    let e = err(&off_cushion_mission(Some("\"database:\"")));
    assert!(e.contains("hull_borne_model"), "{e}");
    // Not under the on-cushion regime.
    let on = off_cushion_mission(None)
        .replace(
            "fractions: { water: 1.0, terrain: 0.0, on_cushion: 0.0, off_cushion: 1.0 }",
            "fractions: { water: 1.0, terrain: 0.0, on_cushion: 1.0, off_cushion: 0.0 }",
        )
        .replace(
            "  off_cushion_water:\n",
            "  on_cushion_water:\n    hull_borne_model: strip_theory\n",
        );
    let e = err(&on);
    assert!(
        e.contains("regimes.on_cushion_water.hull_borne_model") && e.contains("off_cushion_water"),
        "{e}"
    );
    // A craft without a `hull:` section: strip theory is refused, naming the section.
    let craft = include_str!("../data/craft/aalc-150.yaml");
    let cut = craft[..craft.find("\nhull:").unwrap()].to_string();
    let mut r = move |rel: &str| Ok((rel.to_string(), cut.clone()));
    let e = Mission::from_yaml(
        "hb.yaml",
        &off_cushion_mission(Some("strip_theory")),
        &mut r,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("hull_borne_model") && e.contains("`hull:` section"),
        "{e}"
    );
}

/// Strip theory at speed in following seas: the level it governs is flagged, because there
/// ω_e L/U is below the range where its forward-speed terms hold; in head seas it is not.
#[test]
fn following_sea_levels_from_strip_theory_are_flagged() {
    let run = |headings: &str| {
        let text = off_cushion_mission(Some("strip_theory"))
            .replace("headings: { 90: 0.5, 180: 0.5 }", headings);
        let m = parse_mission(&text).unwrap();
        let r = m.run(&|_, _| {}).unwrap();
        acv_loads::mission::run::strip_theory_validity_warnings(&m, &r)
    };
    let following = run("headings: { 0: 1.0 }");
    assert!(
        following
            .iter()
            .any(|w| w.contains("bending") && w.contains("ω_e L/U")),
        "{following:?}"
    );
    assert!(run("headings: { 180: 1.0 }").is_empty());
}

/// Regression (found with the masses' inertia, `loads::MassInertia`): a strip load field
/// filled again for the next frequency sets the masses' acceleration; it does not add it to
/// the last frequency's.
#[test]
fn a_reused_strip_load_field_equals_a_fresh_one() {
    let craft = shipped("aalc-150.yaml");
    let base = StripModel::new(&craft, 0, 0.0, DEFAULT_STRIPS).unwrap();
    let hydro = HullSections::new(&base).unwrap();
    let u = 5.144;
    let model = StripModel::new(&craft, 0, u, DEFAULT_STRIPS).unwrap();
    let mut reused = loads::LoadField::default();
    for omega in [0.5, 0.9, 1.3] {
        let s = model
            .solve(Encounter::deep_water(omega, u, deg(135.0)), &hydro)
            .unwrap();
        model.load_field_into(&s, &mut reused);
        assert!(!reused.inertia.masses().is_empty());
        assert_eq!(reused, model.load_field(&s), "ω {omega}");
    }
}
