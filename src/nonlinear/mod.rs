//! Nonlinear time-domain simulation of a single-cushion, peripheral-cell ACV in regular
//! waves: Carrier, Magnuson & Swift 1978 §II, Eqs. 1–17, rebuilt from first
//! principles (the OCR garbles the equations; docs/nonlinear.md says where and how each was
//! reconstructed).
//!
//! Conventions (docs/conventions.md): c.g. axes x forward, y starboard, z **down**; θ bow up,
//! φ starboard down; hull displacement w = z − xθ + yφ, heave z measured from the calm-water
//! equilibrium. Surface elevation η up, η = a cos(ω_e t − k_x x − k_y y) (the linear model's
//! Re{a e^{i(ω_e t − k·x)}}), k = (k cos χ, k sin χ), χ = 180° head seas, ω_e signed. The hem of
//! every cell rests on the calm water at equilibrium, so its **immersion** is δ_i = w_i + η_i
//! (positive: the water pushes into the hem) and its gap is −δ_i.
//!
//! The model, SI throughout:
//! - rigid body (Eq. 2): M [z̈, θ̈, φ̈] = Σ (generalised forces ψ = (1, −x, y)) of weight,
//!   cushion pressure (Eq. 11: −P over the planform) and cell forces (Eqs. 16–17);
//! - main cushion (Eqs. 3–10): ṁ_c = ρ_c (Q_in − Q_out), fan Q_in = F1 + F2 P + F3 P² (Eq. 5),
//!   orifice leakage Q_out = C_n A_L √(2P/ρ_a) (Eq. 6) with A_L the sum over the periphery of
//!   max(0, A_0 ΔS_i/S − f ΔS_i δ_i) (Eq. 7, f fixed at its equilibrium value, the cushion
//!   share of the total air supply), volume V = V_0 − ∫∫w dA − ∫∫η dA (Eq. 9 incl. pumping),
//!   adiabatic P + P_a = P_a (ρ_c/ρ_a)^γ (Eq. 10 integrated);
//! - every cell a mini-cushion (Eqs. 14–15), incompressible as in the paper: loop feed
//!   C_n (A_L)_i √(2(P_L − P_j)/ρ_a) = escape C_n max(0, (A_0)_i − (1−f) ΔS_i δ_i) √(2P_j/ρ_a)
//!   − l ΔS_i δ̇_i H_ε(δ_i) (volume lost to the water); P_L = (P_L/P)_0 P; closed stern jupes
//!   have no escape term; the cell pressure is solved from this balance at every evaluation;
//! - cell force (Eq. 16): Z_i = −(P_j − P)(A_j)_i − [(P_j − P) k_1 + P_j k_2] ΔS_i w_ε(δ_i);
//! - the paper's step H(δ) and ramp H(δ)δ of the hem's contact are replaced by H_ε and w_ε,
//!   a contact spread over ±ε about the calm water (`NonlinearModel::contact`; ε = 0 is the
//!   paper's knife edge, which makes the model piecewise linear at its own equilibrium).

// Index loops over matrix rows and state components read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod harmonic;
pub mod irregular;
pub mod linearise;
/// The time integrator, shared with the bow-impact simulation (`crate::ode`).
pub use crate::ode as integrate;

use crate::craft::{Configuration, Craft};
use crate::dynamics::{Encounter, Model};
use crate::error::{At, Error, Result};
use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use num_complex::Complex64;

/// One cell of the craft file's `cells:` section, placed in c.g. axes, with its equilibrium
/// flows.
#[derive(Debug, Clone, PartialEq)]
pub struct CellModel {
    /// The cell as the craft file gives it (user axes, SI).
    pub cell: crate::craft::cells::Cell,
    /// Cell centre forward of the c.g., m.
    pub x_m: f64,
    /// Cell centre starboard of the c.g., m.
    pub y_m: f64,
    /// Equilibrium escape area (A_0)_i (Eq. 15), m²; 0 for a closed jupe.
    pub escape_area0_m2: f64,
    /// Equilibrium flow (Q_i)_0 through the cell, m³/s.
    pub flow0_m3_s: f64,
}

/// A long-crested regular wave: η = a cos(ω_e t − k_x x − k_y y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wave {
    /// Amplitude a (half the height), m.
    pub amplitude_m: f64,
    /// Wavenumber and encounter frequency as the craft meets the wave.
    pub encounter: Encounter,
    /// The amplitude rises as ½(1 − cos πt/T_r) over the first T_r seconds (0: at once), so
    /// a run from the calm equilibrium does not start with the hull inside a crest.
    pub ramp_s: f64,
}

impl Wave {
    /// No wave (amplitude 0): the calm-water run.
    pub const CALM: Wave = Wave {
        amplitude_m: 0.0,
        encounter: Encounter {
            kx_rad_per_m: 0.0,
            ky_rad_per_m: 0.0,
            omega_e_rad_s: 1.0,
        },
        ramp_s: 0.0,
    };
    /// A deep-water wave of length λ and steepness 2a/λ met at speed U and heading χ.
    pub fn from_length(length_m: f64, steepness: f64, speed_mps: f64, heading_rad: f64) -> Wave {
        let k = 2.0 * std::f64::consts::PI / length_m;
        let omega = (crate::units::G_STANDARD_MPS2 * k).sqrt();
        Wave {
            amplitude_m: steepness * length_m / 2.0,
            encounter: Encounter::deep_water(omega, speed_mps, heading_rad),
            ramp_s: 0.0,
        }
    }
    /// The amplitude factor of the ramp and its rate at time t.
    pub fn ramp(&self, t: f64) -> (f64, f64) {
        if t >= self.ramp_s || self.ramp_s <= 0.0 {
            (1.0, 0.0)
        } else {
            let w = std::f64::consts::PI / self.ramp_s;
            (0.5 * (1.0 - (w * t).cos()), 0.5 * w * (w * t).sin())
        }
    }
    /// Elevation and its rate at (x, y), time t.
    pub fn at(&self, x: f64, y: f64, t: f64) -> (f64, f64) {
        let e = &self.encounter;
        let ph = e.omega_e_rad_s * t - e.kx_rad_per_m * x - e.ky_rad_per_m * y;
        let (r, rd) = self.ramp(t);
        let a = self.amplitude_m;
        (
            r * a * ph.cos(),
            rd * a * ph.cos() - r * a * e.omega_e_rad_s * ph.sin(),
        )
    }
}

/// The water surface the craft meets: elevation and its rate under every cell, and the
/// pumping integral ∫∫η dA over the cushion planform (Eq. 9).
pub trait Sea: Sync {
    /// Fills `cells` with (η, η̇) (m, m/s) under each of `model`'s cells at time t (in the
    /// model's cell order) and returns ∫∫η dA over the planform, m³.
    fn surface(&self, model: &NonlinearModel, t: f64, cells: &mut Vec<(f64, f64)>) -> f64;
    /// Elevation at the c.g., m (the time series' reference).
    fn at_cg(&self, t: f64) -> f64;
}

impl Sea for Wave {
    fn surface(&self, model: &NonlinearModel, t: f64, cells: &mut Vec<(f64, f64)>) -> f64 {
        cells.clear();
        cells.extend(model.cells.iter().map(|c| self.at(c.x_m, c.y_m, t)));
        // ∫∫ η dA over the planform: Re{a e^{iω_e t} I1}.
        let e = &self.encounter;
        let i1 = model.integrals(e).i1;
        (Complex64::from_polar(self.amplitude_m * self.ramp(t).0, e.omega_e_rad_s * t) * i1).re
    }
    fn at_cg(&self, t: f64) -> f64 {
        self.at(0.0, 0.0, t).0
    }
}

/// Number of state components: z, θ, φ, ż, θ̇, φ̇, m_c, and the accumulated fan inflow and
/// leakage masses (kg) for the mass-balance check.
pub const STATE: usize = 9;
/// Components that feed back (the accumulators do not).
pub const ACTIVE: usize = 7;

/// Everything evaluated at one instant (the time-series row).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Snapshot {
    /// Cushion gauge pressure P, Pa.
    pub pressure_pa: f64,
    /// Loop-plenum gauge pressure P_L, Pa.
    pub loop_pressure_pa: f64,
    /// Cushion volume, m³.
    pub cushion_volume_m3: f64,
    /// Fan flow at the cushion pressure, m³/s.
    pub fan_flow_m3_s: f64,
    /// Leakage flow out of the cushion under the hems, m³/s.
    pub leakage_flow_m3_s: f64,
    /// Leakage area under the hems, m².
    pub leakage_area_m2: f64,
    /// Gauge pressure of each cell, Pa (order of the craft file's cells).
    pub cell_pressure_pa: Vec<f64>,
    /// Gap under each hem (−δ_i), m.
    pub cell_gap_m: Vec<f64>,
    /// Loop-to-cell flow of each cell, m³/s.
    pub cell_inflow_m3_s: Vec<f64>,
    /// Largest relative residual of a cell's flow balance (Eq. 14).
    pub cell_balance_residual: f64,
    /// Generalised forces (heave N, pitch N·m, roll N·m) and the air-mass rate, kg/s.
    pub force: [f64; 3],
    /// Rate of change of the cushion air mass, kg/s.
    pub mass_rate_kg_s: f64,
    /// Air mass flow in from the fan, kg/s.
    pub fan_mass_rate_kg_s: f64,
    /// Air mass flow out by leakage, kg/s.
    pub leakage_mass_rate_kg_s: f64,
}

/// The nonlinear model of one weight condition.
#[derive(Debug, Clone)]
pub struct NonlinearModel {
    /// The weight condition's configuration.
    pub cfg: Configuration,
    /// Every peripheral cell, in the craft file's order.
    pub cells: Vec<CellModel>,
    mass_inv: Matrix3<f64>,
    shape: [f64; 3],
    /// Orifice discharge coefficient C_n.
    pub cn: f64,
    /// Ambient air density ρ_a, kg/m³.
    pub rho_a: f64,
    /// Atmospheric pressure, Pa (absolute).
    pub p_atm_pa: f64,
    /// Ratio of specific heats γ of the cushion air's adiabatic compression.
    pub gamma: f64,
    /// Equilibrium cushion volume, m³.
    pub volume0_m3: f64,
    /// Nominal (equilibrium) cushion pressure W/A_c.
    pub p0_pa: f64,
    /// Cushion share of the total air supply at equilibrium (Eq. 7's f).
    pub f: f64,
    /// Equilibrium cushion leakage area A_0 (Eq. 7a).
    pub leakage_area0_m2: f64,
    /// Total seal length Σ ΔS_i of the cells, m.
    pub periphery_m: f64,
    /// Loop-plenum over cushion pressure at equilibrium, P_L/P.
    pub loop_ratio: f64,
    /// Effective jupe width l (Carrier, Magnuson & Swift 1978 Eq. 14), m.
    pub jupe_width_m: f64,
    /// Depth of the cushion roof below the c.g. (Table 1 z_c), m.
    pub roof_depth_m: f64,
    /// Depth of the hems below the c.g. at equilibrium (Table 1 h_i), m: the cushion's walls
    /// reach from the roof to the water, h − z_c at equilibrium.
    pub hem_depth_m: f64,
    /// The fan characteristic.
    pub fan: crate::craft::FanCurve,
    /// Half-width ε of the hem's contact with the water, m: the wetted fraction of every hem
    /// rises linearly from 0 at immersion −ε to 1 at +ε (`NonlinearModel::contact`). 0 is
    /// the paper's knife-edge hem (a step H(δ) at the equilibrium).
    pub contact_width_m: f64,
    /// Equilibrium cushion air mass, kg.
    pub mass0_kg: f64,
}

/// Signed orifice velocity √(2|Δp|/ρ) sgn Δp.
fn ssqrt(dp: f64, rho: f64) -> f64 {
    (2.0 * dp.abs() / rho).sqrt().copysign(dp)
}

impl NonlinearModel {
    /// Builds the model of a weight condition; refuses a craft without `cells:`.
    pub fn new(craft: &Craft, condition: usize) -> Result<NonlinearModel> {
        let cells_in = craft.cells.as_ref().ok_or_else(|| Error::MissingSection {
            craft: craft.name.clone(),
            section: "cells:",
            need: " section; the nonlinear simulation models every peripheral cell (Carrier, Magnuson & Swift 1978 Table 1) — add one (see data/craft/aalc-150.yaml and docs/nonlinear.md)",
        })?;
        if condition >= craft.conditions.len() {
            return Err(Error::NoSuchWeight { index: condition });
        }
        let cfg = craft.configuration(condition);
        let m = &cfg.mass_matrix;
        let mass_inv = Matrix3::from_fn(|i, j| m[i][j])
            .try_inverse()
            .ok_or_else(|| Error::Singular {
                task: "nonlinear model",
                system: "rigid-body mass matrix",
                at: At::Condition(cfg.condition.clone()),
            })?;
        let rho_a = craft.atmosphere.density_kg_m3;
        let cn = cells_in.discharge_coefficient;
        let p0 = cfg.pressure_pa;
        let q_c0 = cfg.flow_m3_s;
        let v0 = ssqrt(p0, rho_a);
        let dp_loop = (cells_in.loop_pressure_ratio - 1.0) * p0;
        let mut cells = Vec::new();
        let mut q_cells = 0.0;
        for c in &cells_in.cells {
            let (x, y) = cfg.to_cg_axes(c.x_from_aft_m, c.y_m);
            // An open cell at equilibrium passes the orifice flow at P_L − P and lets it out
            // at P (Eq. 15); a closed jupe passes nothing and sits at loop pressure.
            let q0 = if c.closed {
                0.0
            } else {
                cn * c.orifice_area_m2 * ssqrt(dp_loop, rho_a)
            };
            q_cells += q0;
            cells.push(CellModel {
                cell: c.clone(),
                x_m: x,
                y_m: y,
                escape_area0_m2: if c.closed { 0.0 } else { q0 / (cn * v0) },
                flow0_m3_s: q0,
            });
        }
        let f = q_c0 / (q_c0 + q_cells);
        let gamma = craft.atmosphere.gamma;
        let p_atm = craft.atmosphere.pressure_pa;
        let leakage_area0_m2 = q_c0 / (cn * v0);
        let escape_total_m2 =
            leakage_area0_m2 + cells.iter().map(|c| c.escape_area0_m2).sum::<f64>();
        let rho_c0 = rho_a * ((p0 + p_atm) / p_atm).powf(1.0 / gamma);
        Ok(NonlinearModel {
            mass_inv,
            shape: cfg.planform.shape_vector(),
            cn,
            rho_a,
            p_atm_pa: p_atm,
            gamma,
            volume0_m3: craft.cushion_volume_m3,
            p0_pa: p0,
            f,
            leakage_area0_m2,
            periphery_m: cells_in.periphery_m(),
            contact_width_m: 4.0 * escape_total_m2 / cells_in.periphery_m(),
            loop_ratio: cells_in.loop_pressure_ratio,
            jupe_width_m: cells_in.jupe_width_m,
            roof_depth_m: cells_in.roof_depth_m,
            hem_depth_m: cells_in.hem_depth_m,
            fan: craft.fan,
            mass0_kg: rho_c0 * craft.cushion_volume_m3,
            cells,
            cfg,
        })
    }

    /// The hem's contact with the water at immersion δ (m): the wetted fraction H_ε(δ) and
    /// the widening measure w_ε(δ) (m) that replace H(δ) and H(δ)·δ of Eqs. 14 and 16.
    ///
    /// The paper's hem is a knife edge resting on the calm water, so H(δ) switches at the
    /// equilibrium and the model is piecewise linear there: no amplitude is small enough to
    /// make it linear. A real hem meets the water over a spread of local clearances (the
    /// equilibrium escape area A_0 + Σ(A_0)_i passes under a hem whose mean clearance is
    /// zero). Taking the local clearance uniform on ±ε about −δ, the wetted fraction is
    /// H_ε = clamp((δ + ε)/2ε, 0, 1) and the wetted (widened) depth per unit length
    /// r_ε = ∫ H_ε dδ = (δ + ε)²/4ε; the open area per unit length at δ = 0 is ε/4, so
    /// ε = 4 (A_0 + Σ(A_0)_i)/S from the equilibrium flows alone (AALC: 0.30 m). The
    /// widening is measured from the equilibrium, w_ε = r_ε(δ) − ε/4, because the craft
    /// file's planform and cell areas are those at the calm-water equilibrium. Outside
    /// |δ| < ε this is the paper's H(δ) and H(δ)δ (the latter less the constant ε/4);
    /// inside it is smooth, with slopes H_ε(0) = ∂w_ε/∂δ(0) = ½, the linear model's gains.
    pub fn contact(&self, delta_m: f64) -> (f64, f64) {
        let e = self.contact_width_m;
        if e <= 0.0 {
            return if delta_m > 0.0 {
                (1.0, delta_m)
            } else {
                (0.0, 0.0)
            };
        }
        let r0 = 0.25 * e;
        if delta_m <= -e {
            (0.0, -r0)
        } else if delta_m >= e {
            (1.0, delta_m - r0)
        } else {
            let s = delta_m + e;
            (s / (2.0 * e), s * s / (4.0 * e) - r0)
        }
    }

    /// Pitch and roll moments (N·m, bow up and starboard down positive) of the cushion
    /// pressure `p_pa` on the wall of `cell` at immersion `delta_m` (Carrier, Magnuson & Swift
    /// 1978 Eqs. 12–13, the in-plane part): the wall reaches from the roof to the water,
    /// height H = h − z_c − δ (at least 0), and carries P H ΔS outward along (cos β, sin β)
    /// at depth z_c + H/2 below the c.g.; a forward force below the c.g. lifts the bow, one
    /// to starboard below it rolls to port. Around a closed periphery the equilibrium forces
    /// cancel; a perturbation δ moves each wall's force by −P ΔS δ at the arm h (the paper's
    /// −z_0 − η lever).
    pub fn wall_moments(&self, p_pa: f64, cell: &CellModel, delta_m: f64) -> [f64; 2] {
        let height = (self.hem_depth_m - self.roof_depth_m - delta_m).max(0.0);
        let arm = self.roof_depth_m + 0.5 * height;
        let f = p_pa * height * cell.cell.seal_length_m * arm;
        let (cos_b, sin_b) = cell.cell.edge.normal();
        [f * cos_b, -f * sin_b]
    }

    /// The calm-water state at the nominal equilibrium (z = θ = φ = 0, P = W/A_c): exact for
    /// a craft whose c.g. lies over the planform centroid; `equilibrium` refines it otherwise.
    pub fn nominal_state(&self) -> [f64; STATE] {
        let mut y = [0.0; STATE];
        y[6] = self.mass0_kg;
        y
    }

    /// Cushion gauge pressure from the air mass and volume (adiabatic from the atmosphere).
    pub fn pressure_from(&self, mass_kg: f64, volume_m3: f64) -> f64 {
        let rho = mass_kg / volume_m3.max(1e-9 * self.volume0_m3);
        self.p_atm_pa * ((rho / self.rho_a).max(0.0).powf(self.gamma) - 1.0)
    }

    /// Solves a cell's flow balance (Eq. 14) for its pressure. With the scaled orifice
    /// velocities U = sgn·√|P_L − P_j|, V = sgn·√|P_j| the balance is linear,
    /// A_L U − A_e V = c (c = volume rate·√(ρ/2)/C_n), and the pressures add up,
    /// U|U| + V|V| = P_L; in each sign region that is a quadratic, and since the balance is
    /// monotone in P_j exactly one region holds the root — found in closed form, no iteration.
    fn cell_pressure(&self, pl: f64, escape_m2: f64, orifice_m2: f64, volume_rate: f64) -> f64 {
        let c = volume_rate * (0.5 * self.rho_a).sqrt() / self.cn;
        if escape_m2 <= 0.0 {
            // Closed (or sealed) cell: all inflow goes into the volume change.
            let u = c / orifice_m2;
            return pl - u * u.abs();
        }
        let (al, ae) = (orifice_m2, escape_m2);
        let mut best = (f64::INFINITY, pl * al * al / (al * al + ae * ae));
        for su in [1.0f64, -1.0] {
            for sv in [1.0f64, -1.0] {
                // su (c + ae V)² / al² + sv V² = pl
                let a2 = su * ae * ae / (al * al) + sv;
                let a1 = 2.0 * su * c * ae / (al * al);
                let a0 = su * c * c / (al * al) - pl;
                let roots: [f64; 2] = if a2.abs() < 1e-14 * (1.0 + ae * ae / (al * al)) {
                    [-a0 / a1, f64::NAN]
                } else {
                    let disc = a1 * a1 - 4.0 * a2 * a0;
                    if disc < 0.0 {
                        continue;
                    }
                    let q = -0.5 * (a1 + disc.sqrt().copysign(a1));
                    [q / a2, if q != 0.0 { a0 / q } else { 0.0 }]
                };
                for v in roots {
                    if !v.is_finite() {
                        continue;
                    }
                    let u = (c + ae * v) / al;
                    // Sign consistency (a zero counts for both signs).
                    let bad_v = v * sv < 0.0;
                    let bad_u = u * su < 0.0;
                    if bad_u || bad_v {
                        continue;
                    }
                    let resid = (u * u.abs() + v * v.abs() - pl).abs();
                    if resid < best.0 {
                        best = (resid, v * v.abs());
                    }
                }
            }
        }
        // Two Newton steps on U|U| + V|V| = P_L polish the quadratic's rounding, so the
        // flow balance holds to round-off (the mass-balance test asks 1e-9).
        let mut v = best.1.abs().sqrt().copysign(best.1);
        for _ in 0..2 {
            let u = (c + ae * v) / al;
            let g = u * u.abs() + v * v.abs() - pl;
            let dg = 2.0 * u.abs() * ae / al + 2.0 * v.abs();
            if dg > 0.0 && g.is_finite() {
                v -= g / dg;
            }
        }
        v * v.abs()
    }

    /// Evaluates forces and flows at time t for state y in the sea `sea` (a regular
    /// [`Wave`] or an [`irregular::IrregularSea`]).
    pub fn snapshot<S: Sea + ?Sized>(&self, t: f64, y: &[f64], sea: &S) -> Snapshot {
        let (z, th, ph) = (y[0], y[1], y[2]);
        let (zd, thd, phd) = (y[3], y[4], y[5]);
        let mut surface = Vec::with_capacity(self.cells.len());
        let pump = sea.surface(self, t, &mut surface);
        let vol_w = z * self.shape[0] + th * self.shape[1] + ph * self.shape[2];
        let volume = self.volume0_m3 - vol_w - pump;
        let p = self.pressure_from(y[6], volume);
        let rho_c = y[6] / volume.max(1e-9 * self.volume0_m3);
        let pl = self.loop_ratio * p;
        let v = ssqrt(p, self.rho_a);
        let mut force = [
            self.cfg.mass_kg * self.cfg.gravity_mps2 - p * self.shape[0],
            -p * self.shape[1],
            -p * self.shape[2],
        ];
        let a0_per_len = self.leakage_area0_m2 / self.periphery_m;
        let mut leak_area = 0.0;
        let n = self.cells.len();
        let mut snap = Snapshot {
            pressure_pa: p,
            loop_pressure_pa: pl,
            cushion_volume_m3: volume,
            fan_flow_m3_s: self.fan.flow_m3_s(p),
            leakage_flow_m3_s: 0.0,
            leakage_area_m2: 0.0,
            cell_pressure_pa: Vec::with_capacity(n),
            cell_gap_m: Vec::with_capacity(n),
            cell_inflow_m3_s: Vec::with_capacity(n),
            cell_balance_residual: 0.0,
            force: [0.0; 3],
            mass_rate_kg_s: 0.0,
            fan_mass_rate_kg_s: 0.0,
            leakage_mass_rate_kg_s: 0.0,
        };
        for (c, &(eta, eta_dot)) in self.cells.iter().zip(&surface) {
            let delta = z - c.x_m * th + c.y_m * ph + eta;
            let delta_dot = zd - c.x_m * thd + c.y_m * phd + eta_dot;
            let ds = c.cell.seal_length_m;
            leak_area += (a0_per_len * ds - self.f * ds * delta).max(0.0);
            let (wetted, widening) = self.contact(delta);
            let volume_rate = -self.jupe_width_m * ds * wetted * delta_dot;
            let escape = if c.cell.closed {
                0.0
            } else {
                (c.escape_area0_m2 - (1.0 - self.f) * ds * delta).max(0.0)
            };
            let pj = self.cell_pressure(pl, escape, c.cell.orifice_area_m2, volume_rate);
            let inflow = self.cn * c.cell.orifice_area_m2 * ssqrt(pl - pj, self.rho_a);
            let outflow = self.cn * escape * ssqrt(pj, self.rho_a);
            // Relative to the cell's flow scale, the loop orifice at full loop pressure (near
            // loop pressure P_L − P_j loses digits to cancellation, not mass).
            let flow_scale =
                self.cn * c.cell.orifice_area_m2 * ssqrt(pl, self.rho_a).abs() + volume_rate.abs();
            let res = (inflow - outflow - volume_rate).abs() / flow_scale.max(1e-300);
            snap.cell_balance_residual = snap.cell_balance_residual.max(res);
            let zi = -(pj - p) * c.cell.bottom_area_m2
                - ((pj - p) * c.cell.k1 + pj * c.cell.k2) * ds * widening;
            force[0] += zi;
            force[1] += -c.x_m * zi;
            force[2] += c.y_m * zi;
            // Eqs. 12–13: the cushion pressure on the wall between roof and water pushes
            // outward along the normal (cos β, sin β) at the wall's centre of pressure.
            let [pitch, roll] = self.wall_moments(p, c, delta);
            force[1] += pitch;
            force[2] += roll;
            snap.cell_pressure_pa.push(pj);
            snap.cell_gap_m.push(-delta);
            snap.cell_inflow_m3_s.push(inflow);
        }
        let q_out = self.cn * leak_area * v;
        snap.leakage_area_m2 = leak_area;
        snap.leakage_flow_m3_s = q_out;
        snap.force = force;
        snap.fan_mass_rate_kg_s = rho_c * snap.fan_flow_m3_s;
        snap.leakage_mass_rate_kg_s = rho_c * q_out;
        snap.mass_rate_kg_s = snap.fan_mass_rate_kg_s - snap.leakage_mass_rate_kg_s;
        snap
    }

    /// The right-hand side y' = f(t, y).
    pub fn rhs<S: Sea + ?Sized>(&self, t: f64, y: &[f64], sea: &S, out: &mut [f64]) {
        let s = self.snapshot(t, y, sea);
        let acc = self.mass_inv * Vector3::new(s.force[0], s.force[1], s.force[2]);
        out[0] = y[3];
        out[1] = y[4];
        out[2] = y[5];
        out[3] = acc[0];
        out[4] = acc[1];
        out[5] = acc[2];
        out[6] = s.mass_rate_kg_s;
        out[7] = s.fan_mass_rate_kg_s;
        out[8] = s.leakage_mass_rate_kg_s;
    }

    /// The calm-water equilibrium (velocities zero): Newton on (z, θ, φ, m_c) with a
    /// finite-difference Jacobian; the nominal state is exact when the c.g. is over the
    /// planform centroid.
    pub fn equilibrium(&self) -> Result<[f64; STATE]> {
        let mut y = self.nominal_state();
        let idx = [0usize, 1, 2, 6];
        let resid = |y: &[f64; STATE]| {
            let mut out = [0.0; STATE];
            self.rhs(0.0, y, &Wave::CALM, &mut out);
            Vector4::new(
                out[3],
                out[4],
                out[5],
                out[6] / (self.rho_a * self.cfg.flow_m3_s),
            )
        };
        let scale = [1e-3, 1e-4, 1e-4, 1e-6 * self.mass0_kg];
        for _ in 0..60 {
            let r = resid(&y);
            if r.amax() < 1e-12 {
                return Ok(y);
            }
            let mut jac = Matrix4::zeros();
            for (c, &i) in idx.iter().enumerate() {
                let mut yp = y;
                yp[i] += scale[c];
                let rp = resid(&yp);
                for row in 0..4 {
                    jac[(row, c)] = (rp[row] - r[row]) / scale[c];
                }
            }
            let Some(dx) = jac.lu().solve(&r) else { break };
            for (c, &i) in idx.iter().enumerate() {
                y[i] -= dx[c];
            }
        }
        let r = resid(&y);
        if r.amax() < 1e-9 {
            Ok(y)
        } else {
            Err(Error::NoEquilibrium {
                condition: self.cfg.condition.clone(),
                residual: r.amax(),
            })
        }
    }

    /// Wave integrals over the cushion planform (the linear model's, unattenuated).
    pub fn integrals(&self, e: &Encounter) -> crate::dynamics::integrals::WaveIntegrals {
        let pf = &self.cfg.planform;
        crate::dynamics::integrals::WaveIntegrals::new(
            e.kx_rad_per_m,
            e.ky_rad_per_m,
            (pf.x_aft_m, pf.x_fwd_m),
            (pf.y_port_m, pf.y_stbd_m),
        )
    }

    /// The linearised stiffness and damping (N/m, N·s/m) each cell adds at equilibrium, and
    /// the leakage conductance ∂Q_out/∂δ_i (m²/s) of its hem. The hem's widening and the
    /// volume the water takes enter with the slopes of the contact at equilibrium,
    /// ∂w_ε/∂δ(0) = H_ε(0) = ½ (`contact`): the exact linearisation of the model with ε > 0.
    /// (For the paper's knife edge, ε = 0, ½ is only the describing-function gain of a
    /// zero-mean sinusoidal δ, which the rectified mean lift of H(δ)δ does not leave.)
    pub fn cell_springs(&self) -> Vec<(f64, f64, f64)> {
        let p0 = self.p0_pa;
        let v0 = ssqrt(p0, self.rho_a);
        let dp_loop = (self.loop_ratio - 1.0) * p0;
        self.cells
            .iter()
            .map(|c| {
                let ds = c.cell.seal_length_m;
                let leak = self.cn * self.f * ds * v0;
                if c.cell.closed {
                    // At loop pressure: only the widening outside and inside acts.
                    let k = 0.5 * (dp_loop * c.cell.k1 + self.loop_ratio * p0 * c.cell.k2) * ds;
                    return (k, 0.0, leak);
                }
                // ∂(balance)/∂P_j, ∂/∂δ and ∂/∂δ̇ of Eq. 14 at equilibrium.
                let d = c.flow0_m3_s / (2.0 * dp_loop) + c.flow0_m3_s / (2.0 * p0);
                let e_delta = (1.0 - self.f) * ds * self.cn * v0;
                let e_rate = 0.5 * self.jupe_width_m * ds;
                let k = c.cell.bottom_area_m2 * e_delta / d + 0.5 * p0 * c.cell.k2 * ds;
                let damp = c.cell.bottom_area_m2 * e_rate / d;
                (k, damp, leak)
            })
            .collect()
    }

    /// The linear model of the same craft: `dynamics::Model` of this weight condition with
    /// its bedspring replaced by the cells' linearised stiffness and damping (acting on the
    /// relative motion δ = w + η at each cell, as the cells do) and its leakage term by the
    /// hems' conductance, summed at the cell positions instead of spread over the planform.
    pub fn linear_model(&self) -> (Model, Vec<(f64, f64, f64)>) {
        let mut cfg = self.cfg.clone();
        cfg.bedspring.stiffness_n_per_m3 = 0.0;
        cfg.bedspring.damping_ns_per_m3 = 0.0;
        cfg.g_m2_s = 0.0;
        let mut model = Model::new(&cfg);
        let springs = self.cell_springs();
        let rho = cfg.air_density_kg_m3;
        for (c, &(k, d, g)) in self.cells.iter().zip(&springs) {
            let psi = [1.0, -c.x_m, c.y_m];
            for i in 0..3 {
                for j in 0..3 {
                    model.c[(i, j)] += k * psi[i] * psi[j];
                    model.b[(i, j)] += d * psi[i] * psi[j];
                }
                model.c[(3, i)] -= rho * g * psi[i];
            }
        }
        // The walls (Eqs. 12–13): their moments move by −∂/∂δ per unit immersion δ = ψ·q + η
        // of each cell and by their equilibrium lever per unit cushion pressure.
        let cb = cfg.cb_pa_per_m3;
        let shape = cfg.planform.shape_vector();
        for (c, [dp, dr]) in self.cells.iter().zip(self.wall_slopes()) {
            let psi = [1.0, -c.x_m, c.y_m];
            for j in 0..3 {
                model.c[(1, j)] -= dp[0] * psi[j];
                model.c[(2, j)] -= dr[0] * psi[j];
            }
            for (row, per_p) in [(1, dp[1]), (2, dr[1])] {
                for j in 0..3 {
                    model.c[(row, j)] -= per_p * cb * shape[j];
                }
                model.c[(row, 3)] -= per_p * cb / rho;
            }
        }
        (model, springs)
    }

    /// Per cell, ∂/∂δ and ∂/∂P of its wall's pitch and roll moments at the nominal state
    /// (δ = 0, P = P_0): [[∂M/∂δ, ∂M/∂P] pitch, [∂K/∂δ, ∂K/∂P] roll].
    pub fn wall_slopes(&self) -> Vec<[[f64; 2]; 2]> {
        let (h, zc, p0) = (self.hem_depth_m, self.roof_depth_m, self.p0_pa);
        let height = (h - zc).max(0.0);
        self.cells
            .iter()
            .map(|c| {
                let ds = c.cell.seal_length_m;
                let per_delta = -p0 * ds * (zc + height);
                let per_p = height * ds * (zc + 0.5 * height);
                let (cb, sb) = c.cell.edge.normal();
                [[per_delta * cb, per_p * cb], [-per_delta * sb, -per_p * sb]]
            })
            .collect()
    }

    /// The linear response of the same craft per unit wave amplitude (complex amplitudes
    /// relative to the elevation at the c.g.): [heave m/m, pitch rad/m, roll rad/m, P Pa/m].
    pub fn linear_rao(&self, e: &Encounter) -> Result<[Complex64; 4]> {
        let (model, springs) = self.linear_model();
        let w = self.integrals(e);
        let mut d = model.forcing(&w, e);
        let rho = self.cfg.air_density_kg_m3;
        for (c, &(k, damp, g)) in self.cells.iter().zip(&springs) {
            let psi = [1.0, -c.x_m, c.y_m];
            let eta =
                Complex64::from_polar(1.0, -(e.kx_rad_per_m * c.x_m + e.ky_rad_per_m * c.y_m));
            let spring = Complex64::new(k, e.omega_e_rad_s * damp);
            for i in 0..3 {
                d[i] -= spring * eta * psi[i];
            }
            d[3] += rho * g * eta;
        }
        let cb = self.cfg.cb_pa_per_m3;
        for (c, [dp, dr]) in self.cells.iter().zip(self.wall_slopes()) {
            let eta =
                Complex64::from_polar(1.0, -(e.kx_rad_per_m * c.x_m + e.ky_rad_per_m * c.y_m));
            d[1] += dp[0] * eta + dp[1] * cb * w.i1;
            d[2] += dr[0] * eta + dr[1] * cb * w.i1;
        }
        let z = model.impedance(e.omega_e_rad_s);
        let x = z.lu().solve(&d).ok_or_else(|| Error::Singular {
            task: "nonlinear model's linear reference",
            system: "equations of motion",
            at: At::Frequency {
                omega_e_rad_s: e.omega_e_rad_s,
            },
        })?;
        let xs = [x[0], x[1], x[2], x[3]];
        Ok([x[0], x[1], x[2], model.pressure(&xs, w.i1)])
    }
}

#[cfg(test)]
mod tests {
    use super::integrate::{Ros2, Stats, Tolerance};

    #[test]
    fn cell_balance_is_solved_to_round_off() {
        let craft =
            crate::dynamics::read_craft("aalc", include_str!("../../data/craft/aalc-150.yaml"))
                .unwrap();
        let m = super::NonlinearModel::new(&craft, 0).unwrap();
        let mut rng = crate::test_rng::SplitMix(13);
        for _ in 0..2000 {
            let pl = 1000.0 * (rng.uniform() * 2.0 - 0.2);
            let ae = if rng.uniform() < 0.2 {
                0.0
            } else {
                0.5 * rng.uniform()
            };
            let al = 0.01 + 0.5 * rng.uniform();
            let vr = 5.0 * (rng.uniform() - 0.5);
            let pj = m.cell_pressure(pl, ae, al, vr);
            let inflow = m.cn * al * super::ssqrt(pl - pj, m.rho_a);
            let outflow = m.cn * ae * super::ssqrt(pj, m.rho_a);
            // Relative to the cell's flow scale (the loop orifice at full loop pressure):
            // near loop pressure P_L − P_j loses digits to cancellation, not mass.
            let scale = m.cn * al * super::ssqrt(pl, m.rho_a).abs() + vr.abs();
            assert!(
                (inflow - outflow - vr).abs() <= 1e-12 * scale,
                "{pl} {ae} {al} {vr}"
            );
        }
    }

    #[test]
    fn ros2_is_second_order_and_stable_on_a_stiff_pair() {
        // y1' = −y1 + cos t (slow), y2' = −1e5 (y2 − sin t) (stiff).
        let run = |rtol: f64| {
            let mut r = Ros2 {
                f: |t: f64, y: &[f64], out: &mut [f64]| {
                    out[0] = -y[0] + t.cos();
                    out[1] = -1e5 * (y[1] - t.sin());
                },
                tol: Tolerance {
                    rtol,
                    atol: vec![rtol, rtol],
                },
                active: 2,
                h: 1e-3,
                h_max: 0.1,
                stats: Stats::default(),
            };
            let (mut t, mut y) = (0.0, [0.5, 0.0]);
            assert!(r.advance(&mut t, &mut y, 5.0));
            // Exact: y1 = (cos t + sin t)/2 with y1(0) = 1/2.
            (
                (y[0] - (5f64.cos() + 5f64.sin()) / 2.0).abs(),
                r.stats.steps,
            )
        };
        let (e1, n1) = run(1e-5);
        let (e2, n2) = run(1e-7);
        assert!(e1 < 1e-3 && e2 < e1 / 10.0, "{e1} {e2}");
        assert!(n1 < 2000 && n2 < 20000, "{n1} {n2}");
    }
}
