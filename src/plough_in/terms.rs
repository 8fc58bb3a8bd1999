//! The terms of the roll and sideslip equations of Prasad (1978) Ch. 3, one function each.
//!
//! Moments are about the trailing edge O, positive in the direction of positive roll
//! (leading edge down, overturning); drags are positive against the sideslip. Forces are in
//! N and moments in N·m for the whole craft length L (the thesis divides by W_T·B; the
//! tests compare those non-dimensional forms where the thesis gives them).

use super::geometry::{self, Pt, Section};
use super::table::Table;
use super::Params;

/// Force coefficient limit of a flat plate broadside to the stream, C_N → 2.0 (Prasad 1978
/// §3.1.4, constraint (a); Appendix II).
pub const CN_MAX: f64 = 2.0;
/// Normal-force limit at negative incidence, C_N → −0.14 (Prasad 1978 Eq. 37, the 0.14
/// factor; constraint (b)).
pub const CN_NEG: f64 = 0.14;
/// Lift slope at small incidence, dC_L/dα = π: the planing (half-plane) value of the 2-D
/// plate's 2π (Prasad 1978 §3.1.4, constraint (c)).
pub const LIFT_SLOPE: f64 = std::f64::consts::PI;
/// Centre of pressure at the quarter chord from the plate's leading edge (Prasad 1978 §3.1.5).
pub const CP_FRACTION: f64 = 0.25;
/// Kinematic viscosity of sea water at 15 °C (ITTC), m²/s, for the wetting drag.
pub const NU_SEA_WATER_M2_S: f64 = 1.188_31e-6;

/// Normal-force coefficient of a flat plate at high incidence α (rad), Prasad (1978) §3.1.4 /
/// Appendix II. Reconstructed from the OCR's C_L = 2.0(1 − e^{−(π/2)α})cos α (Eq. 34),
/// C_D = C_L tan α (Eq. 35) and the derivative π e^{−(π/2)α} (Eq. 74): so C_N = C_L/cos α
/// = 2(1 − e^{−(π/2)α}), slope π at zero, 2.0 broadside. Negative incidence (Eq. 37,
/// garbled): C_N = −0.14(1 − e^{πα/0.14}), the same slope π at zero and the −0.14 limit.
pub fn normal_coefficient(alpha_rad: f64) -> f64 {
    if alpha_rad >= 0.0 {
        CN_MAX * (1.0 - (-LIFT_SLOPE / CN_MAX * alpha_rad).exp())
    } else {
        -CN_NEG * (1.0 - (LIFT_SLOPE / CN_NEG * alpha_rad).exp())
    }
}

/// dC_N/dα, Prasad (1978) Eq. 74 (C'_NH = π e^{−(π/2)(θ−φ)}) and its negative-incidence twin
/// (Eq. 77).
pub fn normal_coefficient_slope(alpha_rad: f64) -> f64 {
    if alpha_rad >= 0.0 {
        LIFT_SLOPE * (-LIFT_SLOPE / CN_MAX * alpha_rad).exp()
    } else {
        LIFT_SLOPE * (LIFT_SLOPE / CN_NEG * alpha_rad).exp()
    }
}

/// Lift and drag coefficients (perpendicular and parallel to the stream): C_L = C_N cos α,
/// C_D = C_N sin α = C_L tan α (Prasad 1978 Eqs. 34–35, 37–38).
pub fn lift_drag_coefficients(alpha_rad: f64) -> (f64, f64) {
    let cn = normal_coefficient(alpha_rad);
    (cn * alpha_rad.cos(), cn * alpha_rad.sin())
}

/// 3.1.1, Eqs. 5–6: the moment of the weight about O as the c.g. moves outboard with roll,
/// W[(B/2)cos φ + h_G sin φ]. Non-dimensional: ½cos φ + (h_G/B) sin φ.
pub fn moment_vcg_nm(p: &Params, roll_rad: f64) -> f64 {
    p.weight_n() * (0.5 * p.beam_m * roll_rad.cos() + p.vcg_height_m * roll_rad.sin())
}

/// 3.1.2, Eqs. 7–11: the beam of cushion still sealed once the leading skirt has collapsed,
/// measured along the water line from O. Below φ_A it reaches the face's lower edge P
/// (horizontal distance B·δ·cos φ + h_S sin φ, the "reduced beam OP'"); beyond φ_A the hull
/// bottom itself meets the water at M, OM = h_S/sin φ (Eq. 10, recovered from the OCR's
/// "B·(h_S/B)/sin φ"). The two agree at φ_A. Reconstruction: the OCR garbles Eq. 8–9; we
/// take P' as the point of the water line below P.
pub fn cushion_beam_m(s: &Section, roll_rad: f64) -> f64 {
    let phi_a = geometry::roll_a_rad(s);
    if roll_rad < phi_a {
        s.p.y * roll_rad.cos() + s.p.h * roll_rad.sin()
    } else {
        s.p.h / roll_rad.sin()
    }
}

/// 3.1.2: the cushion's moment about O, −p_c·L·b²/2 (pressure over the sealed beam b acting
/// at b/2, Eq. 7 and 10). At zero roll it is the uniform pressure over the remaining cushion
/// B·δ centred at its middle: the loss of the face's strip of cushion is what leaves the
/// weight's W·B/2 unbalanced.
pub fn moment_cushion_nm(p: &Params, pressure_pa: f64, cushion_beam_m: f64) -> f64 {
    -pressure_pa * p.length_m * cushion_beam_m * cushion_beam_m / 2.0
}

/// 3.1.9a(i)–(ii), Eqs. 54–57: dV/dφ of the cushion volume as the craft rolls:
/// −L(Bδ)²/2·sec²φ below φ_A (triangle POQ shrinking), −L·h_S²/2·cosec²φ beyond (OLM).
pub fn cushion_volume_slope_m3_per_rad(p: &Params, s: &Section, roll_rad: f64) -> f64 {
    let phi_a = geometry::roll_a_rad(s);
    if roll_rad < phi_a {
        -p.length_m * s.p.y * s.p.y / 2.0 / roll_rad.cos().powi(2)
    } else {
        -p.length_m * s.p.h * s.p.h / 2.0 / roll_rad.sin().powi(2)
    }
}

/// 3.1.9a(iii), Eqs. 58–62: the cushion pressure while the volume changes. The fan supplies
/// Q = Q₀ + dV/dt (Eq. 61, no extra leakage), and its characteristic, linearised at the
/// operating point, gives p_c = p_c0 + (dV/dt)/(dQ/dp). The thesis builds dQ/dp from a 45°
/// fan line and a duct loss ½ρU_d² (Eqs. 58–60); we take the slope of the craft's own fan
/// curve at its cushion pressure, which is the same linearisation. Never below zero.
pub fn cushion_pressure_pa(p: &Params, volume_rate_m3_s: f64) -> f64 {
    if p.fan_slope_m5_per_ns < 0.0 {
        (p.cushion_pressure_pa + volume_rate_m3_s / p.fan_slope_m5_per_ns).max(0.0)
    } else {
        p.cushion_pressure_pa
    }
}

/// Buoyancy of the immersed hull and its added inertia, from one immersed polygon.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Immersion {
    /// Upward buoyancy force, N.
    pub force_n: f64,
    /// Its moment about O (negative: restoring), N·m.
    pub moment_nm: f64,
    /// Added roll inertia m_v·r² of the displaced water (§3.1.10b), kg·m².
    pub added_inertia_kgm2: f64,
}

/// 3.1.3, Eqs. 12–33 and 3.1.10b, Eqs. 88–103: buoyancy of the immersed hull (area PXN /
/// PMN below φ_B, PXNQ / PMNQ / PNQ beyond, by the flow assumption) and the added inertia
/// of that water, ρ_w·L·A·r² with r the distance of its centroid from O (Eq. 90, 93, 97,
/// 102–103). No immersion below φ_A (Eq. 17).
pub fn immersion(p: &Params, s: &Section, roll_rad: f64, attached: bool) -> Immersion {
    let wet = geometry::immersed(s, roll_rad, attached);
    if wet.len() < 3 {
        return Immersion::default();
    }
    let (area, centroid) = geometry::area_centroid(&wet);
    let area = area.abs();
    let mass = p.water_density_kg_m3 * p.length_m * area;
    let force_n = mass * p.gravity_mps2;
    Immersion {
        force_n,
        moment_nm: -force_n * centroid.y,
        added_inertia_kgm2: mass * (centroid.y * centroid.y + centroid.h * centroid.h),
    }
}

/// Forces of the water stream on one flat face of the hull.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PlateForce {
    /// Vertical force on the craft, up positive (the thesis's lift), N.
    pub lift_n: f64,
    /// Horizontal force against the sideslip (the thesis's drag), N.
    pub drag_n: f64,
    /// Moment about O, N·m.
    pub moment_nm: f64,
    /// Roll-damping moment from the induced incidence of the roll rate (§3.1.9b), N·m.
    pub damping_nm: f64,
}

/// A flat plate from `lead` (where the stream meets it first) to `trail`, water frame,
/// wetted where h < 0, in a stream U toward −y; `lift_sign` +1 where the water strikes the
/// plate from below (the face), −1 from above (the deck). Normal force ½ρU²·L·ℓ·C_N(α) at
/// the quarter chord of the wetted length ℓ (§3.1.4–3.1.5); roll-damping by the induced
/// incidence ε = ω·x/U at that point (§3.1.9b, Eqs. 65–68): ΔM = −½ρU²·L·ℓ·C_N'(α)·(ωx/U)·x,
/// x the moment arm of the normal force.
fn plate(
    p: &Params,
    lead: Pt,
    trail: Pt,
    alpha_rad: f64,
    speed_mps: f64,
    roll_rate_rad_s: f64,
    lift_sign: f64,
) -> PlateForce {
    if speed_mps <= 0.0 {
        return PlateForce::default();
    }
    // Wetted part: the plate below h = 0.
    let (a, b) = match (lead.h < 0.0, trail.h < 0.0) {
        (false, false) => return PlateForce::default(),
        (true, true) => (lead, trail),
        (false, true) => {
            let t = lead.h / (lead.h - trail.h);
            (Pt::new(lead.y + (trail.y - lead.y) * t, 0.0), trail)
        }
        (true, false) => {
            let t = lead.h / (lead.h - trail.h);
            (lead, Pt::new(lead.y + (trail.y - lead.y) * t, 0.0))
        }
    };
    let chord = a.dist(b);
    if chord <= 0.0 {
        return PlateForce::default();
    }
    let q = 0.5 * p.water_density_kg_m3 * speed_mps * speed_mps * p.length_m * chord;
    let cp = Pt::new(
        a.y + (b.y - a.y) * CP_FRACTION,
        a.h + (b.h - a.h) * CP_FRACTION,
    );
    let (cl, cd) = lift_drag_coefficients(alpha_rad);
    let lift_n = lift_sign * q * cl;
    let drag_n = q * cd;
    // Moment of (F_y, F_h) at (y, h), positive clockwise: h·F_y − y·F_h, with F_y = −drag.
    let moment_nm = cp.h * (-drag_n) - cp.y * lift_n;
    // Arm of the normal force about O: the component of O→cp along the plate.
    let (ty, th) = ((b.y - a.y) / chord, (b.h - a.h) / chord);
    let arm = cp.y * ty + cp.h * th;
    let damping_nm =
        -q * normal_coefficient_slope(alpha_rad) * roll_rate_rad_s * arm * arm / speed_mps;
    PlateForce {
        lift_n,
        drag_n,
        moment_nm,
        damping_nm,
    }
}

/// 3.1.6, Eqs. 40–47 (moments) and 3.2.5 (drag): water impinging on the hull face PC at
/// incidence θ − φ. Zero until P reaches the water (φ < φ_A, §3.1.6a); the wetted length
/// grows to the whole face h_B/sin θ at φ_B (Eq. 45). Negative incidence (φ > θ) turns the
/// lift into a suction that pulls the leading edge down.
pub fn hull_face(
    p: &Params,
    s: &Section,
    roll_rad: f64,
    speed_mps: f64,
    roll_rate_rad_s: f64,
) -> PlateForce {
    let alpha = p.hull_angle_rad - roll_rad;
    plate(
        p,
        s.c.rolled(roll_rad),
        s.p.rolled(roll_rad),
        alpha,
        speed_mps,
        roll_rate_rad_s,
        1.0,
    )
}

/// 3.1.7, Eqs. 48–51 (moments) and 3.2.6 (drag): water over the deck once the gunwale is
/// under (φ > φ_B), incidence φ, wetted from the gunwale C inward to the water line
/// (B(1 − W), Definition 24). The force presses the deck down: it adds to the overturn.
pub fn hull_top(
    p: &Params,
    s: &Section,
    roll_rad: f64,
    speed_mps: f64,
    roll_rate_rad_s: f64,
) -> PlateForce {
    plate(
        p,
        s.c.rolled(roll_rad),
        s.deck_trailing.rolled(roll_rad),
        roll_rad,
        speed_mps,
        roll_rate_rad_s,
        -1.0,
    )
}

/// 3.1.8, Eqs. 52–53: the inertial coupling of deceleration. Decelerating at a (m/s², > 0
/// while slowing), the craft's inertia M·a acts at G parallel to the water line, arm the
/// height of G above O in the water frame, OG·sin(γ − φ) = h_G cos φ − (B/2) sin φ.
pub fn moment_coupling_nm(p: &Params, roll_rad: f64, deceleration_mps2: f64) -> f64 {
    let g = Pt::new(0.5 * p.beam_m, p.vcg_height_m).rolled(roll_rad);
    p.mass_kg * deceleration_mps2 * g.h
}

/// 3.1.10a, Eqs. 84–87: roll inertia about the c.g. of the thesis's light craft: engine
/// 30 % of the mass as a block 0.5B × h_B (reconstructed from the OCR's "[0.25 +
/// (h_B/B)²]/12"), a crew of two (30 %) lumped at ±0.3B, hard structure 40 % as a block
/// B × h_B. Vertical offsets of the items from G are neglected, as in the thesis.
pub fn roll_inertia_prasad_kgm2(mass_kg: f64, beam_m: f64, hull_depth_m: f64) -> f64 {
    let r = hull_depth_m / beam_m;
    let k2 = 0.3 * 0.3 * 0.3 + 0.3 * (0.25 + r * r) / 12.0 + 0.4 * (1.0 + r * r) / 12.0;
    mass_kg * beam_m * beam_m * k2
}

/// 3.1.10, Eq. 84: parallel axes to the trailing edge O, I_O = I_G + M(h_G² + B²/4).
pub fn roll_inertia_about_o_kgm2(p: &Params) -> f64 {
    p.roll_inertia_g_kgm2
        + p.mass_kg * (p.vcg_height_m * p.vcg_height_m + 0.25 * p.beam_m * p.beam_m)
}

/// 3.2.1: aerodynamic drag of the beam-on craft, ½ρ_a U²·C_D·L(h_S + h_B). Reconstruction:
/// §3.2.1 is not in the OCR text; the side area is that of the hull and skirt.
pub fn drag_aero_n(p: &Params, speed_mps: f64) -> f64 {
    0.5 * p.air_density_kg_m3
        * speed_mps
        * speed_mps.abs()
        * p.aero_drag_coefficient
        * p.length_m
        * (p.skirt_depth_m + p.hull_depth_m)
}

/// 3.2.2: cushion-air momentum drag, ρ_a·Q·U: the fan's intake air is brought to the craft's
/// speed (Stanton Jones's "air momentum drag", Prasad 1978 §2.1.2).
pub fn drag_momentum_n(p: &Params, speed_mps: f64) -> f64 {
    p.air_density_kg_m3 * p.flow_m3_s * speed_mps
}

/// 3.2.3: wetting drag of the collapsed leading skirt, ½ρ_w U²·C_f·L·h_S with the ITTC-1957
/// line C_f = 0.075/(log₁₀Re − 2)², Re = U·h_S/ν (Re held ≥ 10⁵ where the line ends).
/// Reconstruction: §3.2.3 is not in the OCR; we take the collapsed skirt as a plate of chord
/// h_S lying in the stream.
pub fn drag_wetting_n(p: &Params, speed_mps: f64) -> f64 {
    if speed_mps <= 0.0 {
        return 0.0;
    }
    let re = (speed_mps * p.skirt_depth_m / NU_SEA_WATER_M2_S).max(1e5);
    let cf = 0.075 / (re.log10() - 2.0).powi(2);
    0.5 * p.water_density_kg_m3 * speed_mps * speed_mps * cf * p.length_m * p.skirt_depth_m
}

/// The non-dimensional 2-D wave resistance of a uniform pressure patch of chord l moving at
/// U (Newman & Poole 1962, two-dimensional limit): R·ρ_w·g/(p²·span) = 2(1 − cos x),
/// x = g·l/U² = 1/F², primary hump 4 at x = π (F = 0.564). Below the hump speed (x > π)
/// the secondary humps are suppressed, as in decelerating motion (Doctors & Sharma, Prasad 1978
/// Fig. 8), by the decay 4(π/x)², which keeps value and slope-sign continuous at the hump.
/// Reconstruction: Prasad (1978) uses Barratt's and Doctors & Sharma's curves (Figs. 7–8), whose
/// values the OCR does not carry.
pub fn wave_function(froude: f64) -> f64 {
    if froude <= 0.0 {
        return 0.0;
    }
    let x = 1.0 / (froude * froude);
    if x <= std::f64::consts::PI {
        2.0 * (1.0 - x.cos())
    } else {
        4.0 * (std::f64::consts::PI / x).powi(2)
    }
}

/// The tabulated [`wave_function`] over the beam Froude number (Prasad 1978 §5.2.1, "function
/// generation": non-linear functions stored on a grid and interpolated during the run).
pub fn wave_table() -> Table {
    Table::generate(0.0, 4.0, 801, wave_function)
}

/// 3.2.4: induced wave drag and the wave slope under the cushion. The wave drag of a
/// pressure patch is its pressure times the water's slope under it, R_w = p·L·B·tan ψ =
/// W·tan ψ, so tan ψ = (p_c/(ρ_w g B))·f(F) with f the [`wave_function`] at the beam
/// Froude number of the *wave system's* speed (lagging the craft's; see the simulation).
/// The slope raises the water toward the leading edge: the hull meets the water at φ + ψ.
/// Returns (drag N, slope rad).
pub fn wave(p: &Params, table: &Table, wave_speed_mps: f64) -> (f64, f64) {
    let froude = wave_speed_mps.max(0.0) / (p.gravity_mps2 * p.beam_m).sqrt();
    let tan_psi = p.cushion_pressure_pa / (p.water_density_kg_m3 * p.gravity_mps2 * p.beam_m)
        * table.at(froude);
    (p.weight_n() * tan_psi, tan_psi.atan())
}
