//! Unit tests of the Prasad (1978) terms: hand calculations from the thesis's equations (the OCR
//! text carries no worked example with numbers, so each check is the equation evaluated by
//! hand for the basic configuration, cited by number) and the limiting cases.

use super::geometry::{self, Pt, Section};
use super::terms::*;
use super::Params;
use crate::craft::plough_in::RollInertiaFrom;
use approx::assert_relative_eq;
use std::f64::consts::PI;

/// The basic configuration (Prasad 1978 §2.2) on an assumed 2 m × 4 m, 400 kg craft:
/// h_B/B = 0.1, h_S/B = 0.15, h_G/B = 0.2, θ = 21°.
fn basic() -> Params {
    Params {
        beam_m: 2.0,
        length_m: 4.0,
        skirt_depth_m: 0.3,
        hull_depth_m: 0.2,
        vcg_height_m: 0.4,
        hull_angle_rad: 21f64.to_radians(),
        mass_kg: 400.0,
        gravity_mps2: 9.80665,
        water_density_kg_m3: 1025.0,
        air_density_kg_m3: 1.225,
        cushion_pressure_pa: 400.0 * 9.80665 / 8.0,
        flow_m3_s: 1.5,
        fan_slope_m5_per_ns: -1.5 / 590.0,
        attached_flow_below_mps: 2.0,
        aero_drag_coefficient: 1.0,
        roll_inertia_g_kgm2: 100.0,
        roll_inertia_from: RollInertiaFrom::Craft,
        overturn_roll_rad: 30f64.to_radians(),
        duration_s: 10.0,
        time_step_s: 0.005,
    }
}

fn delta() -> f64 {
    1.0 - 0.1 / 21f64.to_radians().tan()
}

#[test]
fn geometry_eqs_12_to_14() {
    let p = basic();
    let s = p.section();
    // Eq. 12: δ = 1 − (h_B/B)/tanθ = 1 − 0.1/0.383864 = 0.739491…
    assert_relative_eq!(
        geometry::bottom_fraction(2.0, 0.2, p.hull_angle_rad),
        delta(),
        max_relative = 1e-12
    );
    assert_relative_eq!(delta(), 0.739_491, epsilon = 1e-6);
    // Eq. 13: φ_A = atan((h_S/B)/δ) = atan(0.15/0.739489) = 11.466°.
    assert_relative_eq!(
        geometry::roll_a_rad(&s),
        (0.15 / delta()).atan(),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        geometry::roll_a_rad(&s).to_degrees(),
        11.4664,
        epsilon = 1e-3
    );
    // Eq. 14: φ_B = atan(h_S/B + h_B/B) = atan(0.25) = 14.036°.
    assert_relative_eq!(
        geometry::roll_b_rad(&s).to_degrees(),
        14.0362,
        epsilon = 1e-3
    );
}

#[test]
fn vcg_moment_eq_6() {
    let p = basic();
    let w = p.weight_n();
    // Zero roll: the weight at half the beam.
    assert_relative_eq!(moment_vcg_nm(&p, 0.0), w * 1.0, max_relative = 1e-12);
    // Eq. 6 non-dimensional: ½cos 10° + 0.2 sin 10° = 0.492404 + 0.034730 = 0.527134.
    let m = moment_vcg_nm(&p, 10f64.to_radians()) / (w * p.beam_m);
    assert_relative_eq!(m, 0.527_134, epsilon = 1e-6);
}

#[test]
fn cushion_loss_eqs_7_to_11() {
    let p = basic();
    let s = p.section();
    let pc = p.cushion_pressure_pa;
    // Zero roll: the pressure acts uniformly on the remaining cushion B·δ, at its middle —
    // symmetric about the centre of what is left (the limiting case of §3.1.2).
    let b0 = cushion_beam_m(&s, 0.0);
    assert_relative_eq!(b0, 2.0 * delta(), max_relative = 1e-12);
    let m0 = moment_cushion_nm(&p, pc, b0);
    assert_relative_eq!(
        m0,
        -(pc * p.length_m * b0) * (b0 / 2.0),
        max_relative = 1e-12
    );
    // Non-dimensional (÷ W_T·B, W_T = p_c·L·B, Eq. 8): −δ²/2 = −0.273422.
    assert_relative_eq!(
        m0 / (pc * p.length_m * 4.0),
        -delta() * delta() / 2.0,
        max_relative = 1e-12
    );
    // Continuity at φ_A, and Eq. 10 beyond: OM = h_S/sin φ.
    let pa = geometry::roll_a_rad(&s);
    assert_relative_eq!(
        cushion_beam_m(&s, pa - 1e-12),
        cushion_beam_m(&s, pa + 1e-12),
        max_relative = 1e-9
    );
    let phi = 13f64.to_radians();
    assert_relative_eq!(
        cushion_beam_m(&s, phi),
        0.3 / phi.sin(),
        max_relative = 1e-12
    );
}

#[test]
fn cushion_volume_and_pressure_eqs_54_to_62() {
    let p = basic();
    let s = p.section();
    // Eq. 55 at zero roll: dV/dφ = −L(Bδ)²/2.
    let bd = 2.0 * delta();
    assert_relative_eq!(
        cushion_volume_slope_m3_per_rad(&p, &s, 0.0),
        -4.0 * bd * bd / 2.0,
        max_relative = 1e-12
    );
    // Eq. 55 and 57 agree at φ_A.
    let pa = geometry::roll_a_rad(&s);
    assert_relative_eq!(
        cushion_volume_slope_m3_per_rad(&p, &s, pa - 1e-12),
        cushion_volume_slope_m3_per_rad(&p, &s, pa + 1e-12),
        max_relative = 1e-9
    );
    // No volume change: the design pressure. Rolling in (dV/dt < 0): the fan delivers
    // less, the pressure rises by (dV/dt)/(dQ/dp) — −0.1 m³/s over −1.5/590 = +39.33 Pa.
    assert_relative_eq!(
        cushion_pressure_pa(&p, 0.0),
        p.cushion_pressure_pa,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        cushion_pressure_pa(&p, -0.1) - p.cushion_pressure_pa,
        0.1 * 590.0 / 1.5,
        max_relative = 1e-12
    );
    assert_eq!(cushion_pressure_pa(&p, 1e9), 0.0);
}

#[test]
fn no_buoyancy_before_phi_a_eq_17() {
    let p = basic();
    let s = p.section();
    let pa = geometry::roll_a_rad(&s);
    for phi in [-5.0f64, 0.0, 5.0, pa.to_degrees() - 0.01] {
        let i = immersion(&p, &s, phi.to_radians(), true);
        assert_eq!(i.force_n, 0.0, "φ = {phi}");
        assert_eq!(i.added_inertia_kgm2, 0.0);
    }
}

#[test]
fn buoyancy_triangles_eqs_91a_and_94() {
    // Between φ_A and φ_B: detached area PXN = ½d²/tan(θ − φ) (Eq. 91a, d = depth of P), the
    // attached one adds PXM = ½d²/tan φ (Eq. 94).
    let p = basic();
    let s = p.section();
    let phi = 13f64.to_radians();
    let d = -s.p.rolled(phi).h;
    assert!(d > 0.0);
    let det = d * d / 2.0 / (p.hull_angle_rad - phi).tan();
    let att = det + d * d / 2.0 / phi.tan();
    let area = |attached| {
        let wet = geometry::immersed(&s, phi, attached);
        geometry::area_centroid(&wet).0.abs()
    };
    assert_relative_eq!(area(false), det, max_relative = 1e-9);
    assert_relative_eq!(area(true), att, max_relative = 1e-9);
    // Buoyancy ρ_w g L A, restoring, acting at the centroid of PXN: the mean of its corners.
    let imm = immersion(&p, &s, phi, false);
    assert_relative_eq!(
        imm.force_n,
        1025.0 * 9.80665 * 4.0 * det,
        max_relative = 1e-9
    );
    let pw = s.p.rolled(phi);
    let n_y = pw.y + d / (p.hull_angle_rad - phi).tan();
    let cy = (pw.y + pw.y + n_y) / 3.0;
    assert_relative_eq!(imm.moment_nm, -imm.force_n * cy, max_relative = 1e-9);
    // Added inertia (Eq. 90, 93): m_v·r², r from O to the centroid.
    let ch = (pw.h + 0.0 + 0.0) / 3.0;
    assert_relative_eq!(
        imm.added_inertia_kgm2,
        1025.0 * 4.0 * det * (cy * cy + ch * ch),
        max_relative = 1e-9
    );
}

#[test]
fn deck_immersion_beyond_phi_b_is_continuous() {
    let p = basic();
    let s = p.section();
    let pb = geometry::roll_b_rad(&s);
    for attached in [false, true] {
        let a = immersion(&p, &s, pb - 1e-9, attached);
        let b = immersion(&p, &s, pb + 1e-9, attached);
        assert_relative_eq!(a.force_n, b.force_n, max_relative = 1e-6);
        let c = immersion(&p, &s, pb + 0.1, attached);
        assert!(c.force_n > b.force_n);
    }
}

#[test]
fn force_coefficients_section_3_1_4() {
    // Broadside: C_N → 2.0 (constraint a); at 90°: 2(1 − e^{−π²/4}) = 1.830390.
    assert_relative_eq!(
        normal_coefficient(PI / 2.0),
        2.0 * (1.0 - (-PI * PI / 4.0).exp()),
        max_relative = 1e-12
    );
    assert_relative_eq!(normal_coefficient(PI / 2.0), 1.830_390, epsilon = 1e-6);
    // Negative incidence: never below −0.14 (constraint b).
    assert!(normal_coefficient(-1.0) >= -CN_NEG && normal_coefficient(-1.0) < -0.139);
    // Continuous at zero, slope π on both sides (constraint c, Eq. 74).
    assert_eq!(normal_coefficient(0.0), 0.0);
    let h = 1e-7;
    assert_relative_eq!(normal_coefficient(h) / h, PI, max_relative = 1e-5);
    assert_relative_eq!(normal_coefficient(-h) / -h, PI, max_relative = 1e-5);
    assert_relative_eq!(
        normal_coefficient_slope(0.3),
        (normal_coefficient(0.3 + h) - normal_coefficient(0.3 - h)) / (2.0 * h),
        max_relative = 1e-6
    );
    // C_D = C_L tan α (Eq. 35).
    let (cl, cd) = lift_drag_coefficients(0.4);
    assert_relative_eq!(cd, cl * 0.4f64.tan(), max_relative = 1e-12);
}

#[test]
fn hull_face_eqs_40_to_47() {
    let p = basic();
    let s = p.section();
    let pb = geometry::roll_b_rad(&s);
    let u = 10.0;
    // Before φ_A: no face force (§3.1.6a).
    assert_eq!(
        hull_face(&p, &s, 5f64.to_radians(), u, 0.0),
        PlateForce::default()
    );
    // At φ_B the whole face is wet, length h_B/sin θ (Eq. 45) = 0.55810 m.
    let chord = 0.2 / p.hull_angle_rad.sin();
    let alpha = p.hull_angle_rad - pb;
    let f = hull_face(&p, &s, pb - 1e-12, u, 0.0);
    let q = 0.5 * 1025.0 * u * u * 4.0 * chord;
    let (cl, cd) = lift_drag_coefficients(alpha);
    assert_relative_eq!(f.lift_n, q * cl, max_relative = 1e-6);
    assert_relative_eq!(f.drag_n, q * cd, max_relative = 1e-6);
    // Centre of pressure at the quarter chord from the water line (§3.1.5): from C.
    let c = s.c.rolled(pb);
    let pp = s.p.rolled(pb);
    let cp = Pt::new(c.y + 0.25 * (pp.y - c.y), c.h + 0.25 * (pp.h - c.h));
    assert_relative_eq!(
        f.moment_nm,
        -cp.h * f.drag_n - cp.y * f.lift_n,
        max_relative = 1e-6
    );
    // Positive incidence: the face lifts the leading edge (restoring).
    assert!(f.moment_nm < 0.0);
    // Negative incidence (φ > θ): suction pulls it down.
    let g = hull_face(&p, &s, 24f64.to_radians(), u, 0.0);
    assert!(g.lift_n < 0.0 && g.moment_nm > 0.0 && g.drag_n > 0.0);
}

#[test]
fn hull_top_eqs_48_to_51() {
    let p = basic();
    let s = p.section();
    let u = 10.0;
    // Deck dry until the gunwale is under.
    assert_eq!(
        hull_top(&p, &s, 13f64.to_radians(), u, 0.0),
        PlateForce::default()
    );
    let phi = 18f64.to_radians();
    let f = hull_top(&p, &s, phi, u, 0.0);
    // Wetted from C inward to the water line: length B(1 − W), W = (h_S+h_B)/(B tan φ) (Def. 24).
    let w = 0.5 / (2.0 * phi.tan());
    let q = 0.5 * 1025.0 * u * u * 4.0 * 2.0 * (1.0 - w);
    assert_relative_eq!(
        f.lift_n,
        -q * normal_coefficient(phi) * phi.cos(),
        max_relative = 1e-9
    );
    assert!(f.moment_nm > 0.0, "the deck load overturns");
}

#[test]
fn zero_sideslip_zero_hydrodynamic_terms() {
    let p = basic();
    let s = p.section();
    let table = wave_table();
    for phi in [0.0f64, 12.0, 16.0, 25.0] {
        let phi = phi.to_radians();
        assert_eq!(hull_face(&p, &s, phi, 0.0, 0.3), PlateForce::default());
        assert_eq!(hull_top(&p, &s, phi, 0.0, 0.3), PlateForce::default());
    }
    assert_eq!(drag_wetting_n(&p, 0.0), 0.0);
    assert_eq!(drag_aero_n(&p, 0.0), 0.0);
    assert_eq!(drag_momentum_n(&p, 0.0), 0.0);
    assert_eq!(wave(&p, &table, 0.0), (0.0, 0.0));
    assert_eq!(moment_coupling_nm(&p, 0.2, 0.0), 0.0);
}

#[test]
fn hull_damping_eq_68() {
    let p = basic();
    let s = p.section();
    let phi = 13f64.to_radians();
    let f0 = hull_face(&p, &s, phi, 8.0, 0.0);
    let f1 = hull_face(&p, &s, phi, 8.0, 0.1);
    let f2 = hull_face(&p, &s, phi, 8.0, 0.2);
    assert_eq!(f0.damping_nm, 0.0);
    assert!(f1.damping_nm < 0.0, "opposes the roll rate");
    assert_relative_eq!(f2.damping_nm, 2.0 * f1.damping_nm, max_relative = 1e-12);
    // Linear in U (½ρU²·C'·ωx/U): halving U halves it.
    let f3 = hull_face(&p, &s, phi, 4.0, 0.1);
    assert_relative_eq!(f3.damping_nm, 0.5 * f1.damping_nm, max_relative = 1e-12);
}

#[test]
fn coupling_eq_52_53() {
    let p = basic();
    // Zero roll: M·a·h_G; at φ the arm is h_G cos φ − (B/2) sin φ.
    assert_relative_eq!(
        moment_coupling_nm(&p, 0.0, 2.0),
        400.0 * 2.0 * 0.4,
        max_relative = 1e-12
    );
    let phi = 10f64.to_radians();
    assert_relative_eq!(
        moment_coupling_nm(&p, phi, 2.0),
        800.0 * (0.4 * phi.cos() - phi.sin()),
        max_relative = 1e-12
    );
}

#[test]
fn inertia_eqs_84_to_87() {
    // K²/B² = 0.3·0.3² + 0.3(0.25 + 0.01)/12 + 0.4(1 + 0.01)/12 = 0.027 + 0.0065 + 0.033667.
    let i = roll_inertia_prasad_kgm2(400.0, 2.0, 0.2);
    assert_relative_eq!(
        i,
        400.0 * 4.0 * (0.027 + 0.0065 + 0.4 * 1.01 / 12.0),
        max_relative = 1e-12
    );
    let p = basic();
    assert_relative_eq!(
        roll_inertia_about_o_kgm2(&p),
        100.0 + 400.0 * (0.16 + 1.0),
        max_relative = 1e-12
    );
}

#[test]
fn drags_section_3_2() {
    let p = basic();
    // 3.2.1: ½·1.225·10²·1.0·4·(0.3+0.2) = 122.5 N.
    assert_relative_eq!(drag_aero_n(&p, 10.0), 122.5, max_relative = 1e-12);
    // 3.2.2: 1.225·1.5·10 = 18.375 N.
    assert_relative_eq!(drag_momentum_n(&p, 10.0), 18.375, max_relative = 1e-12);
    // 3.2.3: Re = 10·0.3/ν = 2.5246e6, C_f = 0.075/(6.40218 − 2)² = 0.0038695.
    let re: f64 = 10.0 * 0.3 / NU_SEA_WATER_M2_S;
    let cf = 0.075 / (re.log10() - 2.0).powi(2);
    assert_relative_eq!(cf, 0.003_87, epsilon = 2e-5);
    assert_relative_eq!(
        drag_wetting_n(&p, 10.0),
        0.5 * 1025.0 * 100.0 * cf * 4.0 * 0.3,
        max_relative = 1e-12
    );
}

#[test]
fn wave_drag_and_slope_3_2_4() {
    // The primary hump: 2(1 − cos π) = 4 at F = 1/√π.
    assert_relative_eq!(wave_function(1.0 / PI.sqrt()), 4.0, max_relative = 1e-12);
    assert_eq!(wave_function(0.0), 0.0);
    // The tabulated function (§5.2.1) follows the formula.
    let t = wave_table();
    for i in 0..400 {
        let f = 0.013 + i as f64 * 0.0097;
        assert!((t.at(f) - wave_function(f)).abs() < 2e-3, "F = {f}");
    }
    // R_w = W tan ψ, tan ψ = p_c/(ρ_w g B)·f: at the hump 490.33/(1025·9.80665·2)·4 = 0.09756.
    let p = basic();
    let (d, psi) = wave(&p, &t, (9.80665f64 * 2.0).sqrt() / PI.sqrt());
    let tan_psi = p.cushion_pressure_pa / (1025.0 * 9.80665 * 2.0) * t.at(1.0 / PI.sqrt());
    assert_relative_eq!(psi.tan(), tan_psi, max_relative = 1e-12);
    // By hand 0.02439·4 = 0.09756; the table's grid cuts the cusp of the hump by < 1 %.
    assert_relative_eq!(tan_psi, 0.097_56, max_relative = 0.01);
    assert_relative_eq!(d, p.weight_n() * tan_psi, max_relative = 1e-12);
}

#[test]
fn section_polygon_clip_keeps_dry_hull_whole() {
    let s = Section::new(2.0, 0.3, 0.2, 21f64.to_radians());
    let poly = s.polygon();
    let (a, _) = geometry::area_centroid(&poly);
    // Box B × h_B minus the face's triangle ½·h_B·h_B/tanθ.
    assert_relative_eq!(
        a,
        2.0 * 0.2 - 0.5 * 0.2 * 0.2 / 21f64.to_radians().tan(),
        max_relative = 1e-12
    );
}
