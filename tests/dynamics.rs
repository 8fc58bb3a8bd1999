//! Integration tests of the linear heave–pitch–roll–cushion model (DESIGN.md §2–§4,
//! Lavis, Bartholomew & Jones (1972) Eqs. 1–15, A1–A23): decoupling, the heave–cushion cubic, the m = ½ heave
//! transfer function of Eq. A22, the k → 0 and long-wave limits, the pitch-mode match,
//! unit invariance and heading symmetry.

use crate::common;

use acv_loads::craft::Configuration;
use acv_loads::dynamics::{Encounter, Model, Motion};
use common::*;
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;
use proptest::prelude::*;

fn model(spec: &Spec) -> Model {
    Model::new(&spec.configuration())
}

fn solve(m: &Model, e: Encounter) -> Motion {
    m.solve(e)
        .unwrap_or_else(|err| panic!("solve failed at {e:?}: {err}"))
}

/// Z(s) = s²A + sB + C for complex s.
fn z_of_s(m: &Model, s: Complex64) -> Matrix4<Complex64> {
    Matrix4::from_fn(|i, j| s * s * m.a[(i, j)] + s * m.b[(i, j)] + m.c[(i, j)])
}

/// Relative distance of s from a root of det Z(s): one Newton step |det/det'| / |s|, with
/// det' by a central difference. Independent of the crate's eigenvalue routines.
fn root_defect(m: &Model, s: Complex64) -> f64 {
    let h = 1e-5 * s.norm();
    let d0 = z_of_s(m, s).determinant();
    let dp = z_of_s(m, s + h).determinant();
    let dm = z_of_s(m, s - h).determinant();
    let deriv = (dp - dm) / (2.0 * h);
    (d0 / deriv).norm() / s.norm()
}

// ---------------------------------------------------------------------------------------
// Roll decouples from heave, pitch and cushion flow for a port/starboard-symmetric craft.
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(proptest_config(32))]

    #[test]
    fn roll_decouples_for_a_symmetric_craft(spec in symmetric_craft(false), k in 1e-3f64..1.5, u in 0.0f64..30.0) {
        let m = model(&spec);
        // Matrix blocks: row 2 and column 2 (roll) are zero outside the diagonal.
        for (name, mat) in [("A", &m.a), ("B", &m.b), ("C", &m.c)] {
            for j in [0usize, 1, 3] {
                let scale = (mat[(2, 2)].abs() * mat[(j, j)].abs()).sqrt();
                prop_assert!(mat[(2, j)].abs() <= 1e-12 * scale, "{name}[2][{j}] = {}", mat[(2, j)]);
                prop_assert!(mat[(j, 2)].abs() <= 1e-12 * scale, "{name}[{j}][2] = {}", mat[(j, 2)]);
            }
        }
        // A roll-only excitation (unit moment) moves only roll: the force each other
        // equation would feel, |Z_ii X_i|, is round-off of the unit excitation.
        for we in [-1.3, 0.0, 0.4, 2.2] {
            let z = m.impedance(we);
            let d = Vector4::new(
                Complex64::new(0.0, 0.0),
                Complex64::new(0.0, 0.0),
                Complex64::new(1.0, 0.0),
                Complex64::new(0.0, 0.0),
            );
            let x = z.lu().solve(&d).expect("impedance is regular");
            prop_assert!(x[2].norm() > 0.0);
            for i in [0usize, 1, 3] {
                prop_assert!((z[(i, i)] * x[i]).norm() <= 1e-12, "dof {i} responds to roll: {}", x[i]);
            }
        }
        // No roll in head or following seas (k_y = 0).
        let l = spec.length;
        for chi in [0.0, 180.0] {
            let mo = solve(&m, wave(k, deg(chi), u));
            let other = mo.heave.norm() + mo.pitch.norm() * l;
            prop_assert!(mo.roll.norm() * spec.beam <= 1e-12 * other.max(1.0), "roll {} at χ = {chi}", mo.roll);
        }
    }
}

// ---------------------------------------------------------------------------------------
// m = ½: heave and pitch decouple; the heave–cushion cubic (Lavis, Bartholomew & Jones 1972 A23) and the heave
// transfer function (A22).
// ---------------------------------------------------------------------------------------

/// The A22/A23 coefficients for an m = ½ craft: (a2, a1, a0, b1/I1, b0/I1).
fn a22_coefficients(cfg: &Configuration) -> (f64, f64, f64, f64, f64) {
    let pf = &cfg.planform;
    let (l, b) = (pf.length_m(), pf.beam_m());
    let ab = l * b;
    let mass = cfg.mass_kg;
    let k_thd = cfg.bedspring.stiffness_n_per_m3 * b; // K_θD = k_a B
    let d_z = cfg.bedspring.damping_ns_per_m3 * ab; // d_z = c_a A_B
    let cb = cfg.cb_pa_per_m3;
    let r1 = cfg.r1_m5_per_ns;
    let g = cfg.g_m2_s;
    let a2 = d_z / mass - cb * r1;
    let a1 = (k_thd * l + cb * (ab * ab - d_z * r1)) / mass;
    let a0 = cb * (ab * g - k_thd * l * r1) / mass;
    let b1 = -(k_thd / b + cb * ab) / mass;
    let b0 = cb * (r1 * k_thd / b - g) / mass;
    (a2, a1, a0, b1, b0)
}

proptest! {
    #![proptest_config(proptest_config(32))]

    #[test]
    fn half_length_cg_decouples_heave_and_pitch(spec in symmetric_craft(true)) {
        let m = model(&spec);
        let cfg = &m.cfg;
        prop_assert!((cfg.m_ratio() - 0.5).abs() < 1e-12, "m = {}", cfg.m_ratio());
        let l = cfg.length_m();
        let (c, b) = (&m.c, &m.b);
        prop_assert!(c[(0, 1)].abs() <= 1e-12 * (c[(0, 0)] * c[(1, 1)]).sqrt(), "C01 = {}", c[(0, 1)]);
        prop_assert!(c[(1, 0)].abs() <= 1e-12 * (c[(0, 0)] * c[(1, 1)]).sqrt(), "C10 = {}", c[(1, 0)]);
        prop_assert!(b[(0, 1)].abs() <= 1e-12 * (b[(0, 0)] * b[(1, 1)]).sqrt(), "B01 = {}", b[(0, 1)]);
        // The cushion couplings scale like their heave counterparts times a length.
        prop_assert!(c[(3, 1)].abs() <= 1e-12 * c[(3, 0)].abs() * l, "C31 = {}", c[(3, 1)]);
        prop_assert!(c[(1, 3)].abs() <= 1e-12 * c[(0, 3)].abs() * l, "C13 = {}", c[(1, 3)]);
        prop_assert!(m.a[(0, 1)].abs() <= 1e-12 * (m.a[(0, 0)] * m.a[(1, 1)]).sqrt());

        // Roots of s³ + a2 s² + a1 s + a0 (own solver) are eigenvalues of the model.
        let (a2, a1, a0, _, _) = a22_coefficients(cfg);
        let roots = monic_roots(&[a0, a1, a2]);
        let ev = m.eigenvalues();
        prop_assert_eq!(ev.len(), 7);
        let scale = ev.iter().fold(0.0f64, |s, v| s.max(v.norm()));
        let mut used = [false; 7];
        for r in &roots {
            // The cubic's own residual, so a failure cannot be blamed on the root finder.
            let p = r * r * r + r * r * a2 + r * a1 + a0;
            prop_assert!(p.norm() <= 1e-10 * (r.norm().powi(3) + a2.abs() * r.norm_sqr() + a1.abs() * r.norm() + a0.abs()));
            let (j, dist) = ev
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, e)| (j, (e - r).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            used[j] = true;
            prop_assert!(dist <= 1e-9 * scale, "cubic root {r} not an eigenvalue; nearest {} (eigenvalues {ev:?})", ev[j]);
        }
    }

    #[test]
    fn heave_transfer_function_is_lavis_bartholomew_jones_1972_eq_a22(mut spec in symmetric_craft(true), k in 1e-4f64..2.0, chi in 0.0f64..=180.0, u in 0.0f64..30.0) {
        // A22 is the papers' hull-velocity damping form.
        spec.relative_damping = false;
        prop_assume!(spec.is_stable());
        let m = model(&spec);
        let (a2, a1, a0, b1, b0) = a22_coefficients(&m.cfg);
        for e in [wave(k, deg(chi), u), terrain(k, deg(chi), u)] {
            let mo = solve(&m, e);
            let i1 = m.integrals(e.kx_rad_per_m, e.ky_rad_per_m).i1;
            let s = Complex64::new(0.0, e.omega_e_rad_s);
            let expect = i1 * (s * b1 + b0) / (s * s * s + s * s * a2 + s * a1 + a0);
            prop_assert!(cclose(mo.heave, expect, 1e-9, 0.0), "z/η = {} vs A22 {expect} at {e:?}", mo.heave);
        }
    }
}

// ---------------------------------------------------------------------------------------
// k = 0 and the long-wave limit.
// ---------------------------------------------------------------------------------------

/// 2-norm condition number of D C D, D = diag(|C_ii|^−½): the round-off amplification of a
/// solve with C once the unit mismatch between rows is scaled out.
fn equilibrated_condition(c: &Matrix4<f64>) -> f64 {
    let d = Matrix4::from_diagonal(&Vector4::from_fn(|i, _| 1.0 / c[(i, i)].abs().sqrt()));
    let sv = (d * c * d).singular_values();
    sv.max() / sv.min()
}

/// Dimensionless distance of a motion from pure contouring: |z + 1|, |θ| L, |φ| B,
/// |m_B| / (ρ_A A_B), |P_B| / (C_B A_B), and the relative submergence at the bow corners.
fn contouring_error(cfg: &Configuration, mo: &Motion) -> [f64; 6] {
    let pf = &cfg.planform;
    let ab = pf.area_m2();
    let mut s: f64 = 0.0;
    for y in [pf.y_port_m, 0.0, pf.y_stbd_m] {
        s = s.max(mo.relative_submergence(pf.x_fwd_m, y, (0.0, 0.0)).norm());
    }
    [
        (mo.heave + 1.0).norm(),
        mo.pitch.norm() * pf.length_m(),
        mo.roll.norm() * pf.beam_m(),
        mo.air_mass.norm() / (cfg.air_density_kg_m3 * ab),
        mo.pressure.norm() / (cfg.cb_pa_per_m3 * ab),
        s,
    ]
}

proptest! {
    #![proptest_config(proptest_config(48))]

    #[test]
    fn zero_wavenumber_is_exact_contouring(spec in any_craft()) {
        // Exact in exact arithmetic. In floating point the 4×4 solve loses up to
        // κ·ε, κ the condition number of the (diagonally equilibrated) stiffness matrix C,
        // which the cushion terms C_B A_B² beside the skirt terms make reach 1e3–1e5 for a
        // soft skirt on a stiff cushion: the tolerance is max(1e-12, 10 κ ε).
        let m = model(&spec);
        let mo = solve(&m, Encounter { kx_rad_per_m: 0.0, ky_rad_per_m: 0.0, omega_e_rad_s: 0.0 });
        let err = contouring_error(&m.cfg, &mo);
        let kappa = equilibrated_condition(&m.c);
        let tol = (10.0 * kappa * f64::EPSILON).max(1e-12);
        prop_assert!(tol <= 1e-9, "C is too ill-conditioned for the test: κ = {kappa}");
        for (i, e) in err.iter().enumerate() {
            prop_assert!(*e <= tol, "component {i}: {e} > {tol} (κ = {kappa}) ({mo:?})");
        }
    }

    #[test]
    fn long_waves_are_contoured_at_every_heading(spec in any_craft(), u in 0.0f64..30.0) {
        // The leading error terms are O(ω_e) (skirt damping on the hull velocity, iω_e B X)
        // or O(k) (everything else), and ω_e ≈ √(gk) here; so from k = 1e-6 to k = 1e-8
        // the error must fall at least like ω_e, a factor ≈ 10. 0.15 allows the
        // −kU cos χ part of ω_e and second-order terms.
        let m = model(&spec);
        for chi in [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0] {
            let (e1, e2) = (wave(1e-6, deg(chi), u), wave(1e-8, deg(chi), u));
            let r1 = contouring_error(&m.cfg, &solve(&m, e1));
            let r2 = contouring_error(&m.cfg, &solve(&m, e2));
            let rate = e2.omega_e_rad_s.abs() / e1.omega_e_rad_s.abs();
            for i in 0..6 {
                prop_assert!(r2[i] <= 1.5 * rate * r1[i] + 1e-10, "χ = {chi}: component {i} {} → {} (ω_e ratio {rate})", r1[i], r2[i]);
                prop_assert!(r2[i] < 1e-3, "χ = {chi}: component {i} = {} at k = 1e-8", r2[i]);
            }
        }
    }

    #[test]
    fn pitch_follows_the_wave_slope_for_half_length_cg(spec in symmetric_craft(true), chi in prop::sample::select(vec![0.0, 30.0, 45.0, 135.0, 150.0, 180.0])) {
        // θ/(−i k_x) − 1 for m = ½ is −(iω_e d_θ − ω_e² I_θ)/(K_θ + iω_e d_θ − ω_e² I_θ)
        // (hull-velocity damping; the relative form is O(ω_e²)) plus O((kL)²): from
        // k = 1e-4 to 1e-5 at U = 0 it must fall at least in proportion to ω_e (×1/√10),
        // 5% margin for the second-order terms; for hull-velocity damping not faster than
        // half that (it IS first order).
        let m = model(&spec);
        let err = |k: f64| {
            let e = wave(k, deg(chi), 0.0);
            let mo = solve(&m, e);
            ((mo.pitch / Complex64::new(0.0, -e.kx_rad_per_m)) - 1.0).norm()
        };
        let (r1, r2) = (err(1e-4), err(1e-5));
        let rate = (1e-5f64 / 1e-4).sqrt();
        prop_assert!(r2 <= 1.05 * rate * r1, "error {r1} → {r2}");
        prop_assert!(r2 < 0.05, "error {r2} at k = 1e-5");
        if !spec.relative_damping {
            prop_assert!(r2 >= 0.5 * rate * r1, "error {r1} → {r2} faster than first order");
        }
    }
}

// ---------------------------------------------------------------------------------------
// The skirt from the measured pitch natural frequency and damping ratio.
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(proptest_config(24))]

    #[test]
    fn pitch_mode_matches_the_given_frequency_and_damping(
        mut spec in symmetric_craft(false),
        fwd in 0.55f64..0.9,
        share in 0.1f64..0.5,
        omega in 0.8f64..2.5,
        zeta in 0.05f64..0.5,
    ) {
        // Move the c.g. off mid-length with a centreline weight, so m ≠ ½ and the pitch
        // mode is coupled to heave and the cushion.
        let total = spec.total_weight_n();
        spec.items.push(Item { x: fwd * spec.length, y: 0.0, weight_n: share * total });
        // Beyond m ≈ 0.4–0.6 heave and pitch share the modes about equally and the crate
        // may refuse the match ("the cushion coupling may not allow it").
        prop_assume!((0.4..=0.6).contains(&spec.m_ratio()));
        spec.skirt = Skirt::Frequency(omega);
        spec.zeta = zeta;
        prop_assume!((spec.m_ratio() - 0.5).abs() > 1e-3);
        prop_assume!(spec.is_stable());
        let m = model(&spec);
        prop_assert!(close(m.cfg.m_ratio(), spec.m_ratio(), 1e-12, 0.0));
        let mode = m.mode_of(1).expect("a pitch mode");
        prop_assert!(close(mode.natural_frequency_rad_s, omega, 1e-9, 0.0), "ω = {} vs {omega}", mode.natural_frequency_rad_s);
        prop_assert!(close(mode.damping_ratio, zeta, 1e-9, 0.0), "ζ = {} vs {zeta}", mode.damping_ratio);
        // And s = −ζω + iω√(1−ζ²) is a root of det(s²A + sB + C): checked without the
        // crate's eigen-solver.
        let s = Complex64::new(-zeta * omega, omega * (1.0 - zeta * zeta).sqrt());
        let defect = root_defect(&m, s);
        prop_assert!(defect <= 1e-9, "s = {s} is {defect} from a root");
    }

    #[test]
    fn half_length_pitch_stiffness_is_inertia_times_omega_squared(
        spec in symmetric_craft(true),
        omega in 0.8f64..2.5,
        zeta in 0.05f64..0.5,
    ) {
        let mut spec = spec;
        if spec.items.is_empty() {
            // Not all-uniform (see `uniform_craft_pitch_frequency_match`): two centreline
            // weights fore-aft symmetric keep m = ½.
            let w = 0.2 * spec.total_weight_n();
            spec.items.push(Item { x: 0.2 * spec.length, y: 0.0, weight_n: w });
            spec.items.push(Item { x: 0.8 * spec.length, y: 0.0, weight_n: w });
        }
        spec.skirt = Skirt::Frequency(omega);
        spec.zeta = zeta;
        prop_assume!(spec.is_stable());
        let cfg = spec.configuration();
        // I_θ and ∫∫x² dA by hand about mid-length (the c.g. for m = ½), Lavis, Bartholomew & Jones (1972) Eq. 33.
        let (l, b) = (spec.length, spec.beam);
        let mc = spec.uniform_weight_per_length / G;
        let i_theta = mc * l.powi(3) / 12.0
            + spec.items.iter().map(|it| it.weight_n / G * (it.x - l / 2.0).powi(2)).sum::<f64>();
        let ixx = b * l.powi(3) / 12.0;
        prop_assert!(close(cfg.pitch_inertia_kgm2(), i_theta, 1e-9, 0.0));
        let k_theta = cfg.bedspring.stiffness_n_per_m3 * ixx;
        prop_assert!(close(k_theta, i_theta * omega * omega, 1e-9, 0.0), "K_θ = {k_theta} vs I_θ ω² = {}", i_theta * omega * omega);
        let d_theta = cfg.bedspring.damping_ns_per_m3 * ixx;
        let expect = 2.0 * zeta * (i_theta * i_theta * omega * omega).sqrt();
        prop_assert!(close(d_theta, expect, 1e-9, 0.0), "d_θ = {d_theta} vs 2ζ√(I_θ K_θ) = {expect}");
        prop_assert!(close(cfg.pitch_stiffness_nm_per_rad(), k_theta, 1e-12, 0.0));
    }
}

/// Regression (was: `Model::modes` / `mode_of`, used by
/// `match_pitch_mode` l. 407): when all the weight is uniform, K_θ/I_θ = K_φ/I_φ = k_a/μ and
/// d_θ/K_θ = d_φ/K_φ, so pitch and roll share one eigenvalue. `modes` takes one SVD null
/// vector per copy of the double root; both come out as pure roll, no mode has a pitch
/// share, `mode_of(1)` returns the heave–cushion mode, and the craft file is rejected
/// ("could not find a skirt stiffness …") although k_a = I_θ ω²/∫∫x²dA is exact here. Now
/// each mode shape comes from inverse iteration started from each degree of freedom.
#[test]
fn uniform_craft_pitch_frequency_match() {
    let mut spec = Spec::plain(30.0, 12.0, 1.5e6);
    spec.skirt = Skirt::Frequency(1.4);
    spec.zeta = 0.2;
    let text = spec.yaml();
    let craft = with_timeout(30, move || {
        acv_loads::read_craft("uniform.yaml", &text).map_err(|e| e.to_string())
    })
    .expect("read_craft did not return within 30 s")
    .unwrap_or_else(|e| panic!("rejected: {e}"));
    let cfg = craft.configuration(0);
    let ixx = 12.0 * 30.0f64.powi(3) / 12.0;
    let i_theta = 1.5e6 / G * 30.0 * 30.0 / 12.0;
    assert!(close(
        cfg.bedspring.stiffness_n_per_m3 * ixx,
        i_theta * 1.4 * 1.4,
        1e-9,
        0.0
    ));
    let mode = Model::new(&cfg).mode_of(1).unwrap();
    assert!(close(mode.natural_frequency_rad_s, 1.4, 1e-9, 0.0));
    assert!(mode.energy_share[1] > 0.5);
}

/// Regression (was: `Model::modes`): `zmat.svd(false, true)` is nalgebra's
/// SVD with no iteration limit (max_niter = 0); for this all-uniform craft with the skirt
/// values `match_pitch_mode`'s Newton iteration reaches (after the mis-identified mode of
/// the test above), the complex SVD never converges and `mode_of` spins forever — so
/// `read_craft` hangs on such a craft file. Mode shapes now come from inverse
/// iteration (three LU solves per start), which always terminates.
#[test]
fn mode_identification_terminates() {
    let l = 34.59198031683198;
    let mut spec = Spec::plain(l, 19.660212185143624, 24101.55623437914 * l);
    spec.depth = 1.510916609942499;
    spec.zeta = 0.06419349851649277;
    spec.design_flow = 204.8421891533395;
    spec.cutoff_ratio = 2.908758397679458;
    spec.parabolic_fan = true;
    spec.perimeter = 60.22365343997219;
    let mut craft = spec.craft();
    craft.bedspring.stiffness_n_per_m3 = (-3.860695726723147f64).exp();
    craft.bedspring.damping_ns_per_m3 = 2.331594355349054f64.exp();
    let cfg = craft.configuration(0);
    let done = with_timeout(20, move || Model::new(&cfg).mode_of(1).is_some());
    assert!(
        done.is_some(),
        "Model::mode_of(1) did not return within 20 s"
    );
}

#[test]
fn pitch_stiffness_input_is_the_spring_rate_about_the_cg() {
    // K_θ given directly: k_a ∫∫x² dA about the c.g. reproduces it, d_θ = 2ζ√(I_θ K_θ).
    let mut spec = Spec::plain(24.0, 11.0, 0.9e6);
    spec.items.push(Item {
        x: 17.0,
        y: 2.0,
        weight_n: 3e5,
    });
    let k = 4.0e8;
    spec.skirt = Skirt::Stiffness(k);
    spec.zeta = 0.3;
    let cfg = spec.configuration();
    // c.g. by hand: uniform part at 12 m, the weight at 17 m.
    let xg: f64 = (0.9e6 * 12.0 + 3e5 * 17.0) / 1.2e6;
    let ixx = 11.0 * ((24.0 - xg).powi(3) + xg.powi(3)) / 3.0;
    assert!(close(cfg.bedspring.stiffness_n_per_m3 * ixx, k, 1e-12, 0.0));
    let i_theta =
        0.9e6 / G / 24.0 * ((24.0 - xg).powi(3) + xg.powi(3)) / 3.0 + 3e5 / G * (17.0 - xg).powi(2);
    assert!(close(cfg.pitch_inertia_kgm2(), i_theta, 1e-12, 0.0));
    let d = cfg.bedspring.damping_ns_per_m3 * ixx;
    assert!(close(d, 2.0 * 0.3 * (i_theta * k).sqrt(), 1e-12, 0.0));
}

// ---------------------------------------------------------------------------------------
// Unit invariance: the AALC in US customary units and the same craft converted to SI.
// ---------------------------------------------------------------------------------------

/// Relative tolerance for US ≡ SI: the SI file carries 15 significant digits (≤ 5e-16
/// relative each), the bedspring comes from a Newton match stopped at 1e-12; 1e-9 leaves
/// three orders of margin and still fails on any wrong conversion factor.
const UNIT_TOL: f64 = 1e-9;

fn assert_same(what: &str, a: f64, b: f64, floor: f64) {
    assert!(
        close(a, b, UNIT_TOL, floor),
        "{what}: US {a} vs SI {b} (diff {})",
        a - b
    );
}

#[test]
fn us_and_si_craft_files_agree() {
    let us = shipped("aalc-150.yaml");
    let si = shipped("aalc-150-si.yaml");
    assert_eq!(us.conditions, si.conditions);
    let l = us.length_m;
    assert_same("length", us.length_m, si.length_m, 0.0);
    assert_same("beam", us.beam_m, si.beam_m, 0.0);
    assert_same("depth", us.skirt_depth_m, si.skirt_depth_m, 0.0);
    assert_same("volume", us.cushion_volume_m3, si.cushion_volume_m3, 0.0);
    assert_same(
        "uniform mass",
        us.uniform_mass_per_length_kg_per_m,
        si.uniform_mass_per_length_kg_per_m,
        0.0,
    );
    assert_same("F1", us.fan.f1_m3_s, si.fan.f1_m3_s, 0.0);
    assert_same("F2", us.fan.f2_m5_per_ns, si.fan.f2_m5_per_ns, 0.0);
    assert_eq!(us.fan.f3_m7_per_n2s, si.fan.f3_m7_per_n2s);
    assert_same(
        "leakage perimeter",
        us.leakage_perimeter_m,
        si.leakage_perimeter_m,
        0.0,
    );
    assert_same(
        "atmosphere p",
        us.atmosphere.pressure_pa,
        si.atmosphere.pressure_pa,
        0.0,
    );
    assert_same(
        "air density",
        us.atmosphere.density_kg_m3,
        si.atmosphere.density_kg_m3,
        0.0,
    );
    assert_same(
        "water density",
        us.water_density_kg_m3,
        si.water_density_kg_m3,
        0.0,
    );
    assert_eq!(us.items.len(), si.items.len());
    for (a, b) in us.items.iter().zip(&si.items) {
        assert_same(&a.name, a.x_from_aft_m, b.x_from_aft_m, l);
        assert_same(&a.name, a.y_m, b.y_m, l);
        for (ma, mb) in a.mass_kg.iter().zip(&b.mass_kg) {
            assert_same(&a.name, *ma, *mb, 1.0);
        }
    }
    for (a, b) in us.hard_points.iter().zip(&si.hard_points) {
        assert_same(&a.name, a.x_from_aft_m, b.x_from_aft_m, l);
        assert_same(&a.name, a.y_m, b.y_m, l);
        assert_same(&a.name, a.height_m, b.height_m, 0.0);
        assert_same(&a.name, a.footprint_length_m, b.footprint_length_m, 0.0);
        assert_same(&a.name, a.footprint_width_m, b.footprint_width_m, 0.0);
    }
    let (hu, hs) = (us.hull_beam.unwrap(), si.hull_beam.unwrap());
    assert_same("EI", hu.ei_nm2, hs.ei_nm2, 0.0);
    assert_same("GJ", hu.gj_nm2_per_rad, hs.gj_nm2_per_rad, 0.0);
    assert_eq!(us.slam.is_some(), si.slam.is_some());

    for i in 0..us.conditions.len() {
        let (a, b) = (us.configuration(i), si.configuration(i));
        let pa = &a.planform;
        let pb = &b.planform;
        for (x, y) in [
            (pa.x_aft_m, pb.x_aft_m),
            (pa.x_fwd_m, pb.x_fwd_m),
            (pa.y_port_m, pb.y_port_m),
            (pa.y_stbd_m, pb.y_stbd_m),
            (a.cg_from_aft_m, b.cg_from_aft_m),
            (a.cg_y_m, b.cg_y_m),
        ] {
            assert_same("planform / c.g.", x, y, l);
        }
        let scalars = [
            ("mass", a.mass_kg, b.mass_kg),
            ("mass/area", a.mass_per_area_kg_m2, b.mass_per_area_kg_m2),
            ("p̄_B", a.pressure_pa, b.pressure_pa),
            ("Q̄", a.flow_m3_s, b.flow_m3_s),
            ("F_c", a.fan_slope_m5_per_ns, b.fan_slope_m5_per_ns),
            ("R1", a.r1_m5_per_ns, b.r1_m5_per_ns),
            ("C_B", a.cb_pa_per_m3, b.cb_pa_per_m3),
            ("G", a.g_m2_s, b.g_m2_s),
            (
                "k_a",
                a.bedspring.stiffness_n_per_m3,
                b.bedspring.stiffness_n_per_m3,
            ),
            (
                "c_a",
                a.bedspring.damping_ns_per_m3,
                b.bedspring.damping_ns_per_m3,
            ),
            ("ρ_A", a.air_density_kg_m3, b.air_density_kg_m3),
            ("ρ_w", a.water_density_kg_m3, b.water_density_kg_m3),
            ("g", a.gravity_mps2, b.gravity_mps2),
        ];
        for (what, x, y) in scalars {
            assert_same(what, x, y, 0.0);
        }
        let inertia_scale = a.mass_kg * l * l;
        for r in 0..3 {
            for c in 0..3 {
                let floor = if r == 0 && c == 0 { 0.0 } else { inertia_scale };
                assert_same(
                    "mass matrix",
                    a.mass_matrix[r][c],
                    b.mass_matrix[r][c],
                    floor,
                );
            }
        }
        assert_eq!(a.points.len(), b.points.len());
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_same(&p.name, p.mass_kg, q.mass_kg, 0.0);
            assert_same(&p.name, p.x_m, q.x_m, l);
            assert_same(&p.name, p.y_m, q.y_m, l);
        }

        // The motion at several encounters, every component (SI inside both).
        let (ma, mb) = (Model::new(&a), Model::new(&b));
        for e in [
            wave(0.02, deg(180.0), 15.0),
            wave(0.25, deg(135.0), 20.0),
            wave(0.6, deg(90.0), 10.0),
            wave(0.05, deg(30.0), 18.0),
            wave(1.2, deg(0.0), 25.0),
            terrain(0.3, deg(160.0), 12.0),
        ] {
            let (x, y) = (solve(&ma, e), solve(&mb, e));
            let pairs = [
                ("heave", x.heave, y.heave, 1.0),
                ("pitch", x.pitch, y.pitch, 1.0 / l),
                ("roll", x.roll, y.roll, 1.0 / l),
                (
                    "air mass",
                    x.air_mass,
                    y.air_mass,
                    a.air_density_kg_m3 * pa.area_m2(),
                ),
                (
                    "pressure",
                    x.pressure,
                    y.pressure,
                    a.cb_pa_per_m3 * pa.area_m2(),
                ),
            ];
            for (what, p, q, floor) in pairs {
                assert!(
                    cclose(p, q, UNIT_TOL, floor),
                    "{what} at {e:?}: US {p} vs SI {q}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Heading symmetry: χ and −χ are mirror images for a port/starboard-symmetric craft.
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(proptest_config(32))]

    #[test]
    fn mirrored_headings_give_mirrored_motion(spec in symmetric_craft(false), e in any_encounter()) {
        let m = model(&spec);
        let mirror = Encounter { ky_rad_per_m: -e.ky_rad_per_m, ..e };
        let (p, q) = (solve(&m, e), solve(&m, mirror));
        let l = spec.length;
        // Mirroring y → −y maps the solution onto itself with φ → −φ: heave, pitch, cushion
        // equal as complex numbers (so equal magnitudes), roll negated.
        let scale = p.heave.norm() + p.pitch.norm() * l + p.roll.norm() * l;
        prop_assert!((p.heave - q.heave).norm() <= 1e-9 * scale.max(1e-300));
        prop_assert!((p.pitch - q.pitch).norm() * l <= 1e-9 * scale.max(1e-300));
        prop_assert!((p.roll + q.roll).norm() * l <= 1e-9 * scale.max(1e-300), "roll {} vs {}", p.roll, q.roll);
        prop_assert!(close(p.heave.norm(), q.heave.norm(), 1e-9, scale));
        prop_assert!(close(p.pitch.norm(), q.pitch.norm(), 1e-9, scale / l));
        prop_assert!(cclose(p.pressure, q.pressure, 1e-9, m.cfg.cb_pa_per_m3 * m.cfg.planform.area_m2() * scale));
    }
}

/// Regression (CI, proptest `pitch_mode_matches_the_given_frequency_and_damping`): this
/// port/starboard-symmetric craft (m = 0.43, skirt damping on relative velocity) was
/// rejected with "could not find a skirt stiffness …". Its roll root lies at ≈ 1.19 × the
/// pitch frequency; inverse iteration from the heave start at the roll eigenvalue grew
/// within the factor 1e3 per step of the roll start, because the cushion-flow row of
/// s²A + sB + C is some 1e5 smaller than the force rows, so `mode_of(1)` called the roll
/// root "pitch" (share 0.93) once the Newton iteration lifted it near the target, and the
/// match never converged. The iteration now runs on the equilibrated matrix.
#[test]
fn pitch_match_ignores_a_decoupled_roll_root() {
    let text = "\
name: CI failure
units: si
cushion: { length: 59.54682013948773, beam: 36.626652195354204, depth: 2.8081955811427015 }
mass:
  conditions: [only]
  uniform_weight_per_length: 20676.53536978349
  items:
    - { name: w0, x: 42.38163969957487, y: 4.1099773026681925, weight: 582311.6076132284 }
    - { name: w1, x: 42.38163969957487, y: -4.1099773026681925, weight: 582311.6076132284 }
    - { name: w2, x: 31.96174663891456, y: 0, weight: 2094407.5918783695 }
    - { name: w3, x: 33.88245260394404, y: 0, weight: 1492829.8533064448 }
lift:
  fan:
    design_point: { design_flow: 420.7407142234492, cutoff_pressure_ratio: 2.3194549460992917, shape: parabolic }
  leakage: { discharge_coefficient: 0.6, perimeter: 44.626884815379796 }
skirt:
  pitch_natural_frequency: 0.8362382684358124
  pitch_damping_ratio: 0.3471175972609876
  damping_acts_on: relative_velocity
";
    let (omega, zeta) = (0.8362382684358124, 0.3471175972609876);
    let craft = acv_loads::read_craft("ci.yaml", text).unwrap_or_else(|e| panic!("rejected: {e}"));
    let m = Model::new(&craft.configuration(0));
    let pitch = m.mode_of(1).expect("a pitch mode");
    assert!(close(pitch.natural_frequency_rad_s, omega, 1e-9, 0.0));
    assert!(close(pitch.damping_ratio, zeta, 1e-9, 0.0));
    assert!(pitch.energy_share[1] > 0.5, "{:?}", pitch.energy_share);
    assert!(root_defect(&m, pitch.eigenvalue) <= 1e-9);
    // The roll root is pure roll and is not the pitch mode.
    let roll = m.mode_of(2).expect("a roll mode");
    assert!(
        roll.energy_share[2] > 1.0 - 1e-12,
        "{:?}",
        roll.energy_share
    );
    assert!((roll.eigenvalue - pitch.eigenvalue).norm() > 0.1 * omega);
    // Every listed mode that carries pitch is not the roll root: inverse iteration from
    // a heave or pitch start at the roll eigenvalue must not be taken for its shape.
    for mode in m.modes() {
        if (mode.eigenvalue - roll.eigenvalue).norm() < 1e-9 {
            assert!(mode.energy_share[2] > 1.0 - 1e-12, "{mode:?}");
        }
    }
}

/// Regression (proptest, seed 8): two centreline weights straddling mid-length within
/// 3 cm leave pitch and roll of an otherwise uniform craft 1e-6 apart. Inverse iteration
/// from the pitch start at the roll root grew within the old per-step factor 1e3 of the
/// roll start, so the roll root was taken for pitch and the skirt matched to it: K_θ off
/// I_θ ω² by 1.6e-6 at m = ½, where it is exact.
#[test]
fn nearly_equal_pitch_and_roll_roots_are_told_apart() {
    let (x1, x2, w) = (22.63471786497876, 22.69563586060859, 27848.057586874);
    let items = [x1, x1, x2, x2].map(|x| Item {
        x,
        y: 0.0,
        weight_n: w,
    });
    let spec = Spec {
        length: 45.33035372558735,
        beam: 13.599106117676206,
        depth: 0.5,
        uniform_weight_per_length: 8421.941829451418,
        items: items.to_vec(),
        skirt: Skirt::Frequency(0.8),
        zeta: 0.05,
        relative_damping: false,
        design_flow: 61.64522906660613,
        cutoff_ratio: 1.3,
        parabolic_fan: false,
        perimeter: 17.678837952979066,
    };
    let cfg = spec.configuration();
    let k_theta = cfg.pitch_stiffness_nm_per_rad();
    let expect = cfg.pitch_inertia_kgm2() * 0.8 * 0.8;
    assert!(
        close(k_theta, expect, 1e-9, 0.0),
        "K_θ = {k_theta} vs I_θ ω² = {expect}"
    );
    let m = Model::new(&cfg);
    let (pitch, roll) = (m.mode_of(1).unwrap(), m.mode_of(2).unwrap());
    assert!(pitch.energy_share[1] > 1.0 - 1e-9, "{pitch:?}");
    assert!(roll.energy_share[2] > 1.0 - 1e-9, "{roll:?}");
    assert!(pitch.eigenvalue != roll.eigenvalue);
}

/// Hull-borne, the water under the hull moves with its orbital velocity at the absolute
/// frequency ω = √(gk); in the hull's frame D/Dt = iω_e, so the wave's added-mass force is
/// a ω_e ω η and its damping force i c ω η (Gerritsma–Beukelman relative motion).
/// Regression: the model used ω_e for both, which in head seas at 10 kn overstated the
/// hull-borne wave force by up to (ω_e/ω)² and set the AALC's seaway bending 2.4× too high.
/// The forcing at speed U over the forcing at rest (same wave) isolates the factor.
#[test]
fn hull_borne_wave_force_uses_the_orbital_frequency() {
    let craft = shipped("aalc-150.yaml");
    let zeta = 0.2;
    let cfg = craft.floating_configuration(0, zeta);
    let m = Model::new(&cfg);
    let (rho_g, a, c) = (
        cfg.bedspring.stiffness_n_per_m3,
        cfg.added_mass_kg_per_m2,
        cfg.bedspring.damping_ns_per_m3,
    );
    for (omega, chi_deg, u) in [
        (0.8, 180.0, 5.0),
        (1.2, 180.0, 10.0),
        (1.5, 135.0, 8.0),
        (1.0, 0.0, 3.0),
    ] {
        let at_rest = Encounter::deep_water(omega, 0.0, deg(chi_deg));
        let moving = Encounter::deep_water(omega, u, deg(chi_deg));
        let w = m.integrals(moving.kx_rad_per_m, moving.ky_rad_per_m);
        let (f0, f1) = (m.forcing(&w, &at_rest), m.forcing(&w, &moving));
        let we = moving.omega_e_rad_s;
        let expect = Complex64::new(rho_g - a * we * omega, c * omega)
            / Complex64::new(rho_g - a * omega * omega, c * omega);
        for i in 0..3 {
            if f0[i].norm() > 1e-9 * f0[0].norm() {
                let got = f1[i] / f0[i];
                assert!(
                    (got - expect).norm() <= 1e-12 * expect.norm(),
                    "dof {i}: {got} vs {expect}"
                );
            }
        }
    }
    // On the cushion the skirt meets the surface geometrically: ω_e throughout, and with
    // hull-velocity damping and no added mass the surface force does not change with speed.
    let on = craft.configuration(0);
    let m = Model::new(&on);
    let e0 = Encounter::deep_water(1.2, 0.0, deg(180.0));
    let e1 = Encounter::deep_water(1.2, 10.0, deg(180.0));
    let w = m.integrals(e1.kx_rad_per_m, e1.ky_rad_per_m);
    let (f0, f1) = (m.forcing(&w, &e0), m.forcing(&w, &e1));
    for i in 0..3 {
        assert!((f1[i] - f0[i]).norm() <= 1e-12 * f0[0].norm());
    }
}

/// A component whose forcing is infinite or NaN is an error naming its frequency, not a
/// motion: `solve_with` tests the eight parts at once (v·0 is NaN exactly where v is
/// infinite or NaN), and a finite system still solves.
#[test]
fn non_finite_motions_are_an_error() {
    let model = Model::new(&shipped("aalc-150.yaml").configuration(0));
    let e = wave(0.2, 2.5, 10.0);
    let finite = model.integrals(e.kx_rad_per_m, e.ky_rad_per_m);
    assert!(model.solve_with(e, finite).is_ok());
    for bad in [f64::INFINITY, -f64::INFINITY, f64::NAN] {
        for part in 0..2 {
            let mut w = finite;
            if part == 0 {
                w.i1.re = bad;
            } else {
                w.i2.im = bad;
            }
            let err = model
                .solve_with(e, w)
                .expect_err("a non-finite forcing must not give a motion")
                .to_string();
            assert!(err.contains("not finite"), "{bad}, part {part}: {err}");
        }
    }
}
