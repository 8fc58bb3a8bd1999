//! The craft: cushion planform, mass distribution, lift system, skirt bedspring, hard
//! structure and hull beam, validated from the craft file into SI, and the quantities derived
//! from them per weight condition.
//!
//! Source: Lavis, Bartholomew & Jones 1972 (seed 000) — mass properties Eq. 33, lift system
//! Eqs. A10–A20 (fan curve A10, fan conductance R1 and adiabatic stiffness C_B A19, leakage
//! parameter G), the bedspring analogy with K_θD/B = K_φD/L (A15); docs/DESIGN.md §3.
//!
//! Conventions: the user writes x forward from the cushion's aft edge and y to starboard of
//! the cushion centreline. Derived quantities live in c.g. axes (x forward, y starboard, z
//! down, origin at the c.g. of the weight condition), so the planform is
//! x ∈ [−l_s, l_b], y ∈ [y_port, y_stbd]; l_b, l_s and m = l_b/L are derived from the mass
//! distribution, never typed in.

pub mod cells;
pub mod input;

use crate::error::{Error, Result, Source};
use crate::units::{Dim, UnitSystem, G_STANDARD_MPS2};
use input::{CraftFile, DampingForm, FanIn, FanShape};
use serde_saphyr::Spanned;

pub use input::DampingForm as SkirtDamping;

/// A rectangle in c.g. axes, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planform {
    pub x_aft_m: f64,
    pub x_fwd_m: f64,
    pub y_port_m: f64,
    pub y_stbd_m: f64,
}

impl Planform {
    pub fn length_m(&self) -> f64 {
        self.x_fwd_m - self.x_aft_m
    }
    pub fn beam_m(&self) -> f64 {
        self.y_stbd_m - self.y_port_m
    }
    pub fn area_m2(&self) -> f64 {
        self.length_m() * self.beam_m()
    }
    /// ∫∫ xᵖ yᵠ dA over the rectangle.
    pub fn moment(&self, p: i32, q: i32) -> f64 {
        let ix = (self.x_fwd_m.powi(p + 1) - self.x_aft_m.powi(p + 1)) / (p + 1) as f64;
        let iy = (self.y_stbd_m.powi(q + 1) - self.y_port_m.powi(q + 1)) / (q + 1) as f64;
        ix * iy
    }
    /// The rigid-body shape-function matrix P_ij = ∫∫ ψ_i ψ_j dA, ψ = (1, −x, y).
    pub fn shape_matrix(&self) -> [[f64; 3]; 3] {
        let a = self.moment(0, 0);
        let sx = self.moment(1, 0);
        let sy = self.moment(0, 1);
        let ixx = self.moment(2, 0);
        let iyy = self.moment(0, 2);
        let ixy = self.moment(1, 1);
        [[a, -sx, sy], [-sx, ixx, -ixy], [sy, -ixy, iyy]]
    }
    /// ∫∫ ψ dA, ψ = (1, −x, y).
    pub fn shape_vector(&self) -> [f64; 3] {
        [self.moment(0, 0), -self.moment(1, 0), self.moment(0, 1)]
    }
    pub fn contains(&self, x_m: f64, y_m: f64) -> bool {
        let tol = 1e-9 * self.length_m().max(self.beam_m());
        x_m >= self.x_aft_m - tol
            && x_m <= self.x_fwd_m + tol
            && y_m >= self.y_port_m - tol
            && y_m <= self.y_stbd_m + tol
    }
}

/// A discrete mass in c.g. axes.
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    pub name: String,
    pub mass_kg: f64,
    pub x_m: f64,
    pub y_m: f64,
}

/// Fan curve Q_F = F1 + F2 p + F3 p² (SI: m³/s, p in Pa).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FanCurve {
    pub f1_m3_s: f64,
    pub f2_m5_per_ns: f64,
    pub f3_m7_per_n2s: f64,
}

impl FanCurve {
    pub fn flow_m3_s(&self, p_pa: f64) -> f64 {
        self.f1_m3_s + self.f2_m5_per_ns * p_pa + self.f3_m7_per_n2s * p_pa * p_pa
    }
    pub fn slope_m5_per_ns(&self, p_pa: f64) -> f64 {
        self.f2_m5_per_ns + 2.0 * self.f3_m7_per_n2s * p_pa
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    pub pressure_pa: f64,
    pub density_kg_m3: f64,
    pub gamma: f64,
}

/// Skirt bedspring: stiffness and damping per unit planform area (seed 000 "bedspring").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bedspring {
    pub stiffness_n_per_m3: f64,
    pub damping_ns_per_m3: f64,
    pub damping_acts_on: DampingForm,
}

/// A hard-structure point (bow centre, bow corners), user axes.
#[derive(Debug, Clone, PartialEq)]
pub struct HardPoint {
    pub name: String,
    pub x_from_aft_m: f64,
    pub y_m: f64,
    pub height_m: f64,
    pub footprint_length_m: f64,
    pub footprint_width_m: f64,
}

/// Uniform hull girder for the structural-dynamic slam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullBeam {
    pub ei_nm2: f64,
    pub gj_nm2_per_rad: f64,
    /// None: the craft's mass per length of the design condition.
    pub mass_per_length_kg_per_m: Option<f64>,
    pub polar_inertia_per_length_kgm: Option<f64>,
}

/// How the slam force follows the impact velocity.
#[derive(Debug, Clone, PartialEq)]
pub enum SlamLaw {
    /// F = ½ ρ_w C_s A v².
    PressureCoefficient { coefficient: f64, area_m2: f64 },
    /// Monotone table (velocity m/s, force N), linear between rows, F ∝ v² below the first
    /// and beyond the last row.
    Table {
        velocity_mps: Vec<f64>,
        force_n: Vec<f64>,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct SlamSpec {
    pub pulse_duration_s: f64,
    /// Viscous damping ratio ζ of every bending and torsion mode of the structural-dynamic
    /// slam, 0 ≤ ζ < 1; 0 (the default) is the paper's undamped half-sine shock spectrum.
    pub modal_damping_ratio: f64,
    pub law: SlamLaw,
}

/// The validated craft, SI throughout.
#[derive(Debug, Clone, PartialEq)]
pub struct Craft {
    pub name: String,
    /// The system the file was written in; reports use it unless told otherwise.
    pub units: UnitSystem,
    pub length_m: f64,
    pub beam_m: f64,
    pub skirt_depth_m: f64,
    pub cushion_volume_m3: f64,
    pub uniform_mass_per_length_kg_per_m: f64,
    pub conditions: Vec<String>,
    /// Discrete weights per condition (user axes: x from the aft edge, y from the centreline).
    pub items: Vec<MassItem>,
    pub fan: FanCurve,
    pub leakage_discharge_coefficient: f64,
    pub leakage_perimeter_m: f64,
    pub atmosphere: Atmosphere,
    pub water_density_kg_m3: f64,
    pub gravity_mps2: f64,
    pub bedspring: Bedspring,
    pub hard_points: Vec<HardPoint>,
    pub hull_beam: Option<HullBeam>,
    pub slam: Option<SlamSpec>,
    /// Peripheral cells (seed 001), needed only by the nonlinear simulation.
    pub cells: Option<cells::Cells>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MassItem {
    pub name: String,
    pub x_from_aft_m: f64,
    pub y_m: f64,
    /// One entry per condition, in `Craft::conditions` order.
    pub mass_kg: Vec<f64>,
}

/// Everything derived for one weight condition, in c.g. axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration {
    pub condition: String,
    pub planform: Planform,
    pub mass_kg: f64,
    /// Uniform part, per unit planform area.
    pub mass_per_area_kg_m2: f64,
    pub points: Vec<PointMass>,
    /// c.g. in user axes.
    pub cg_from_aft_m: f64,
    pub cg_y_m: f64,
    /// Rigid-body mass matrix M_ij = Σ m ψ_i ψ_j, ψ = (1, −x, y): [[M,0,0],[0,Iθ,−Ixy],[0,−Ixy,Iφ]].
    pub mass_matrix: [[f64; 3]; 3],
    pub pressure_pa: f64,
    pub flow_m3_s: f64,
    pub fan_slope_m5_per_ns: f64,
    /// Fan conductance R1 = F_c − Q̄/(2p̄), negative for a stable lift system.
    pub r1_m5_per_ns: f64,
    /// Adiabatic stiffness C_B = γ(p̄ + P_A)/V_B.
    pub cb_pa_per_m3: f64,
    /// Heave-dependent leakage G = C_D C (2 p̄/ρ_A)^½.
    pub g_m2_s: f64,
    pub bedspring: Bedspring,
    /// Added mass per unit planform area acting on the relative motion (floating hull only).
    pub added_mass_kg_per_m2: f64,
    /// Depth at which the surface motion acts, e^{−kT} attenuation (floating hull: draft).
    pub surface_depth_m: f64,
    /// On cushion (cushion and fan active) or hull-borne.
    pub on_cushion: bool,
    pub air_density_kg_m3: f64,
    pub water_density_kg_m3: f64,
    pub gravity_mps2: f64,
}

impl Configuration {
    pub fn length_m(&self) -> f64 {
        self.planform.length_m()
    }
    /// m = l_b / L (c.g. position as a fraction of the length from the aft edge).
    pub fn m_ratio(&self) -> f64 {
        self.planform.x_fwd_m / self.planform.length_m()
    }
    pub fn pitch_inertia_kgm2(&self) -> f64 {
        self.mass_matrix[1][1]
    }
    pub fn roll_inertia_kgm2(&self) -> f64 {
        self.mass_matrix[2][2]
    }
    pub fn product_of_inertia_kgm2(&self) -> f64 {
        -self.mass_matrix[1][2]
    }
    /// K_θ = k_a ∫∫ x² dA.
    pub fn pitch_stiffness_nm_per_rad(&self) -> f64 {
        self.bedspring.stiffness_n_per_m3 * self.planform.moment(2, 0)
    }
    pub fn roll_stiffness_nm_per_rad(&self) -> f64 {
        self.bedspring.stiffness_n_per_m3 * self.planform.moment(0, 2)
    }
    /// Whether weights break port/starboard symmetry (product of inertia, pitch–roll coupling).
    pub fn is_asymmetric(&self) -> bool {
        let scale = self.mass_kg * self.length_m() * self.planform.beam_m();
        self.product_of_inertia_kgm2().abs() > 1e-12 * scale
            || self.cg_y_m.abs() > 1e-12 * self.planform.beam_m()
    }
    /// Transforms a user-axes point (x from the aft edge, y from the centreline) to c.g. axes.
    pub fn to_cg_axes(&self, x_from_aft_m: f64, y_m: f64) -> (f64, f64) {
        (x_from_aft_m - self.cg_from_aft_m, y_m - self.cg_y_m)
    }
    /// Depression of the water surface under the cushion, p̄_B/(ρ_w g).
    pub fn cushion_depression_m(&self) -> f64 {
        self.pressure_pa / (self.water_density_kg_m3 * self.gravity_mps2)
    }
}

impl Craft {
    /// Parses and validates a craft file. `file` names it in error messages.
    pub fn from_yaml(file: &str, text: &str) -> Result<Craft> {
        let src = Source::new(file);
        let raw: CraftFile = src.parse_yaml(text)?;
        Craft::from_input(&src, raw)
    }

    fn from_input(src: &Source, raw: CraftFile) -> Result<Craft> {
        let v = crate::validate::Fields {
            src,
            units: raw.units,
        };
        let length_m = v.positive(&raw.cushion.length, Dim::Length, "cushion.length")?;
        let beam_m = v.positive(&raw.cushion.beam, Dim::Length, "cushion.beam")?;
        let skirt_depth_m = v.positive(&raw.cushion.depth, Dim::Length, "cushion.depth")?;
        let cushion_volume_m3 = v.opt(
            &raw.cushion.volume,
            Dim::Volume,
            "cushion.volume",
            length_m * beam_m * skirt_depth_m,
        )?;
        let gravity_mps2 = G_STANDARD_MPS2;

        // Weight conditions.
        let mut conditions: Vec<String> = Vec::new();
        for c in &raw.mass.conditions {
            if conditions.contains(&c.value) {
                return Err(src.invalid(
                    c,
                    "mass.conditions",
                    format!("`{}` is listed twice", c.value),
                ));
            }
            conditions.push(c.value.clone());
        }
        if conditions.is_empty() {
            return Err(src.invalid_file(
                "mass.conditions",
                "name at least one weight condition, e.g. [heavy, light]",
            ));
        }
        let per_length_weight = v.non_negative(
            &raw.mass.uniform_weight_per_length,
            Dim::ForcePerLength,
            "mass.uniform_weight_per_length",
        )?;
        let uniform_mass_per_length_kg_per_m = per_length_weight / gravity_mps2;
        let mut items = Vec::new();
        for (i, it) in raw.mass.items.iter().enumerate() {
            let f = |s: &str| format!("mass.items[{i}] ({}).{s}", it.name);
            let x = v.q(&it.x, Dim::Length, &f("x"))?;
            let y = match &it.y {
                Some(q) => v.q(q, Dim::Length, &f("y"))?,
                None => 0.0,
            };
            if !(0.0..=length_m).contains(&x) || y.abs() > beam_m / 2.0 {
                return Err(src.invalid(
                    &it.x,
                    &f("x"),
                    format!(
                        "the weight at x = {}, y = {} lies outside the {} × {} cushion planform (x from the aft edge, y from the centreline)",
                        it.x.value,
                        it.y.as_ref().map(|q| q.value.to_string()).unwrap_or("0".into()),
                        raw.cushion.length.value,
                        raw.cushion.beam.value
                    ),
                ));
            }
            let weights_n: Vec<f64> = match &it.weight {
                input::WeightIn::Same(q) => {
                    let w = v.non_negative(q, Dim::Force, &f("weight"))?;
                    vec![w; conditions.len()]
                }
                input::WeightIn::PerCondition(map) => {
                    for (name, q) in map {
                        if !conditions.contains(name) {
                            return Err(src.invalid(
                                q,
                                &f("weight"),
                                format!(
                                    "`{name}` is not a weight condition; the craft defines {}",
                                    conditions.join(", ")
                                ),
                            ));
                        }
                    }
                    let mut out = Vec::new();
                    for c in &conditions {
                        match map.get(c) {
                            Some(q) => out.push(v.non_negative(
                                q,
                                Dim::Force,
                                &f(&format!("weight.{c}")),
                            )?),
                            None => {
                                return Err(src.invalid(
                                    &it.x,
                                    &f("weight"),
                                    format!("no weight given for condition `{c}`"),
                                ))
                            }
                        }
                    }
                    out
                }
            };
            items.push(MassItem {
                name: it.name.clone(),
                x_from_aft_m: x,
                y_m: y,
                mass_kg: weights_n.iter().map(|w| w / gravity_mps2).collect(),
            });
        }

        // Atmosphere and water.
        let atm = raw.lift.atmosphere.as_ref();
        let atmosphere = Atmosphere {
            pressure_pa: v.opt(
                &atm.and_then(|a| a.pressure.clone()),
                Dim::Pressure,
                "lift.atmosphere.pressure",
                101_325.0,
            )?,
            density_kg_m3: v.opt(
                &atm.and_then(|a| a.density.clone()),
                Dim::Density,
                "lift.atmosphere.density",
                1.225,
            )?,
            gamma: v.opt(
                &atm.and_then(|a| a.gamma.clone()),
                Dim::Dimensionless,
                "lift.atmosphere.gamma",
                1.4,
            )?,
        };
        // Plausible ranges, so that a density in the other unit system (1025 in a US file,
        // 500× sea water) is caught rather than scaling every hydrostatic term.
        let in_range = |value: f64,
                        q: &Spanned<crate::units::RawQuantity>,
                        field: &str,
                        lo: f64,
                        hi: f64,
                        what: &str| {
            if (lo..=hi).contains(&value) {
                Ok(value)
            } else {
                let u = raw.units;
                let show = |x: f64| crate::fmt::fmt_sig(Dim::Density.from_si(x, u));
                Err(src.invalid(
                    q,
                    field,
                    format!(
                        "{} {l} is not the density of {what} ({} to {} {l}); is the value in the other unit system?",
                        show(value),
                        show(lo),
                        show(hi),
                        l = Dim::Density.label(u)
                    ),
                ))
            }
        };
        if let Some(q) = atm.and_then(|a| a.density.as_ref()) {
            in_range(
                atmosphere.density_kg_m3,
                q,
                "lift.atmosphere.density",
                0.3,
                2.0,
                "air",
            )?;
        }
        let water_density_kg_m3 = match &raw.water {
            Some(w) => {
                let rho = v.positive(&w.density, Dim::Density, "water.density")?;
                in_range(
                    rho,
                    &w.density,
                    "water.density",
                    900.0,
                    1100.0,
                    "fresh or sea water",
                )?
            }
            None => 1025.0,
        };
        let leakage_discharge_coefficient = v.positive(
            &raw.lift.leakage.discharge_coefficient,
            Dim::Dimensionless,
            "lift.leakage.discharge_coefficient",
        )?;
        let leakage_perimeter_m = v.non_negative(
            &raw.lift.leakage.perimeter,
            Dim::Length,
            "lift.leakage.perimeter",
        )?;

        let hard_points = raw
            .hard_structure
            .iter()
            .enumerate()
            .map(|(i, h)| {
                let f = |s: &str| format!("hard_structure[{i}] ({}).{s}", h.name);
                let x = v.q(&h.x, Dim::Length, &f("x"))?;
                let y = match &h.y {
                    Some(q) => v.q(q, Dim::Length, &f("y"))?,
                    None => 0.0,
                };
                let u = raw.units;
                let show = |x: f64| {
                    format!(
                        "{} {}",
                        crate::fmt::fmt_sig(Dim::Length.from_si(x, u)),
                        Dim::Length.label(u)
                    )
                };
                if !(0.0..=length_m).contains(&x) {
                    return Err(src.invalid(
                        &h.x,
                        &f("x"),
                        format!(
                            "x = {} lies off the hull planform (0 to {} from the aft edge)",
                            show(x),
                            show(length_m)
                        ),
                    ));
                }
                if y.abs() > beam_m / 2.0 {
                    let q = h.y.as_ref().unwrap_or(&h.x);
                    return Err(src.invalid(
                        q,
                        &f("y"),
                        format!(
                            "y = {} lies off the hull planform (within ±{} of the centreline)",
                            show(y),
                            show(beam_m / 2.0)
                        ),
                    ));
                }
                Ok(HardPoint {
                    name: h.name.clone(),
                    x_from_aft_m: x,
                    y_m: y,
                    height_m: v.positive(&h.height, Dim::Length, &f("height"))?,
                    footprint_length_m: v.positive(
                        &h.footprint_length,
                        Dim::Length,
                        &f("footprint_length"),
                    )?,
                    footprint_width_m: v.positive(
                        &h.footprint_width,
                        Dim::Length,
                        &f("footprint_width"),
                    )?,
                })
            })
            .collect::<Result<Vec<_>>>()?;

        let hull_beam = match &raw.hull_beam {
            Some(b) => Some(HullBeam {
                ei_nm2: v.positive(&b.ei, Dim::FlexuralRigidity, "hull_beam.ei")?,
                gj_nm2_per_rad: v.positive(&b.gj, Dim::FlexuralRigidity, "hull_beam.gj")?,
                mass_per_length_kg_per_m: b
                    .mass_per_length
                    .as_ref()
                    .map(|q| v.positive(q, Dim::MassPerLength, "hull_beam.mass_per_length"))
                    .transpose()?,
                polar_inertia_per_length_kgm: b
                    .polar_inertia_per_length
                    .as_ref()
                    .map(|q| {
                        v.positive(
                            q,
                            Dim::InertiaPerLength,
                            "hull_beam.polar_inertia_per_length",
                        )
                    })
                    .transpose()?,
            }),
            None => None,
        };

        let slam = match &raw.slam {
            Some(s) => Some(SlamSpec {
                pulse_duration_s: v.opt(
                    &s.pulse_duration,
                    Dim::Time,
                    "slam.pulse_duration",
                    0.09,
                )?,
                modal_damping_ratio: match &s.modal_damping_ratio {
                    None => 0.0,
                    Some(q) => {
                        let field = "slam.modal_damping_ratio";
                        let zeta = v.non_negative(q, Dim::Dimensionless, field)?;
                        if zeta >= 1.0 {
                            return Err(src.invalid(
                                q,
                                field,
                                format!("must be below 1 (an underdamped mode), got {}", q.value),
                            ));
                        }
                        zeta
                    }
                },
                law: match &s.force_law {
                    input::SlamLawIn::PressureCoefficient { coefficient, area } => {
                        SlamLaw::PressureCoefficient {
                            coefficient: v.positive(
                                coefficient,
                                Dim::Dimensionless,
                                "slam.force_law.pressure_coefficient.coefficient",
                            )?,
                            area_m2: v.positive(
                                area,
                                Dim::Area,
                                "slam.force_law.pressure_coefficient.area",
                            )?,
                        }
                    }
                    input::SlamLawIn::Table { velocity, force } => {
                        if velocity.len() != force.len() || velocity.len() < 2 {
                            return Err(src.invalid_file(
                                "slam.force_law.table",
                                format!("needs as many forces as velocities, at least two rows (got {} velocities, {} forces)", velocity.len(), force.len()),
                            ));
                        }
                        let vel = velocity
                            .iter()
                            .map(|q| v.non_negative(q, Dim::Speed, "slam.force_law.table.velocity"))
                            .collect::<Result<Vec<_>>>()?;
                        let frc = force
                            .iter()
                            .map(|q| v.non_negative(q, Dim::Force, "slam.force_law.table.force"))
                            .collect::<Result<Vec<_>>>()?;
                        for i in 1..vel.len() {
                            if vel[i] <= vel[i - 1] {
                                return Err(src.invalid(
                                    &velocity[i],
                                    "slam.force_law.table.velocity",
                                    "velocities must increase strictly down the table",
                                ));
                            }
                            if frc[i] < frc[i - 1] {
                                return Err(src.invalid(&force[i], "slam.force_law.table.force", "the slam force must not decrease as the impact velocity rises (table not monotone)"));
                            }
                        }
                        SlamLaw::Table {
                            velocity_mps: vel,
                            force_n: frc,
                        }
                    }
                },
            }),
            None => None,
        };

        // The fan: coefficients directly, or from a design point.
        let mut craft = Craft {
            name: raw.name.clone(),
            units: raw.units,
            length_m,
            beam_m,
            skirt_depth_m,
            cushion_volume_m3,
            uniform_mass_per_length_kg_per_m,
            conditions,
            items,
            fan: FanCurve {
                f1_m3_s: 0.0,
                f2_m5_per_ns: 0.0,
                f3_m7_per_n2s: 0.0,
            },
            leakage_discharge_coefficient,
            leakage_perimeter_m,
            atmosphere,
            water_density_kg_m3,
            gravity_mps2,
            bedspring: Bedspring {
                stiffness_n_per_m3: 0.0,
                damping_ns_per_m3: 0.0,
                damping_acts_on: raw.skirt.damping_acts_on,
            },
            hard_points,
            hull_beam,
            slam,
            cells: match &raw.cells {
                Some(c) => Some(cells::validate(
                    src,
                    raw.units,
                    c,
                    length_m,
                    beam_m,
                    leakage_discharge_coefficient,
                )?),
                None => None,
            },
        };
        for (i, c) in craft.conditions.iter().enumerate() {
            if craft.total_mass_kg(i) <= 0.0 {
                return Err(src.invalid_file(
                    "mass",
                    format!("weight condition `{c}` has no weight at all"),
                ));
            }
        }
        craft.fan = match &raw.lift.fan {
            FanIn::Coefficients { f1, f2, f3 } => FanCurve {
                f1_m3_s: v.q(f1, Dim::VolumeFlow, "lift.fan.coefficients.f1")?,
                f2_m5_per_ns: v.q(f2, Dim::FlowPerPressure, "lift.fan.coefficients.f2")?,
                f3_m7_per_n2s: match f3 {
                    Some(q) => v.q(q, Dim::FlowPerPressureSquared, "lift.fan.coefficients.f3")?,
                    None => 0.0,
                },
            },
            FanIn::DesignPoint {
                design_flow,
                cutoff_pressure_ratio,
                shape,
                design_condition,
            } => {
                let q_design = v.positive(
                    design_flow,
                    Dim::VolumeFlow,
                    "lift.fan.design_point.design_flow",
                )?;
                let ratio = v.positive(
                    cutoff_pressure_ratio,
                    Dim::Dimensionless,
                    "lift.fan.design_point.cutoff_pressure_ratio",
                )?;
                if ratio <= 1.0 {
                    return Err(src.invalid(
                        cutoff_pressure_ratio,
                        "lift.fan.design_point.cutoff_pressure_ratio",
                        "the cut-off pressure must exceed the design cushion pressure (ratio > 1)",
                    ));
                }
                let idx = craft.condition_index_spanned(
                    src,
                    design_condition.as_ref(),
                    "lift.fan.design_point.design_condition",
                )?;
                let p_design = craft.total_mass_kg(idx) * gravity_mps2 / (length_m * beam_m);
                let p_cut = ratio * p_design;
                match shape {
                    FanShape::Linear => {
                        let q_max = q_design * p_cut / (p_cut - p_design);
                        FanCurve {
                            f1_m3_s: q_max,
                            f2_m5_per_ns: -q_max / p_cut,
                            f3_m7_per_n2s: 0.0,
                        }
                    }
                    FanShape::Parabolic => {
                        let q_max = q_design / (1.0 - (p_design / p_cut).powi(2));
                        FanCurve {
                            f1_m3_s: q_max,
                            f2_m5_per_ns: 0.0,
                            f3_m7_per_n2s: -q_max / (p_cut * p_cut),
                        }
                    }
                }
            }
        };
        // Every condition must be within the fan's delivery.
        for (i, c) in craft.conditions.iter().enumerate() {
            let p = craft.total_mass_kg(i) * gravity_mps2 / (length_m * beam_m);
            let q = craft.fan.flow_m3_s(p);
            if q <= 0.0 {
                return Err(src.invalid_file(
                    "lift.fan",
                    format!(
                        "weight condition `{c}` needs cushion pressure {:.1} {} but the fan delivers no flow there (cushion pressure above the fan's cut-off)",
                        Dim::Pressure.from_si(p, craft.units),
                        Dim::Pressure.label(craft.units)
                    ),
                ));
            }
        }

        // All weight on one line leaves no inertia about it: the motions are then undefined
        // (a singular mass matrix), not merely large. Measured against a uniform slab of the
        // same mass, below 1e-6 of it the matrix is singular to working accuracy.
        for (i, c) in craft.conditions.iter().enumerate() {
            let cfg = craft.configuration_with(i, craft.bedspring);
            let (it, ip, ixy) = (
                cfg.pitch_inertia_kgm2(),
                cfg.roll_inertia_kgm2(),
                cfg.product_of_inertia_kgm2(),
            );
            let pitch_ref = cfg.mass_kg * length_m * length_m / 12.0;
            let roll_ref = cfg.mass_kg * beam_m * beam_m / 12.0;
            let singular = !(it > 1e-6 * pitch_ref
                && ip > 1e-6 * roll_ref
                && it * ip - ixy * ixy > 1e-6 * pitch_ref * roll_ref);
            if singular {
                let u = craft.units;
                return Err(src.invalid(
                    &raw.mass.uniform_weight_per_length,
                    "mass",
                    format!(
                        "weight condition `{c}` has (almost) no rotational inertia: I_θ = {} {l}, I_φ = {} {l}, I_xy = {} {l} (every weight on one line?); give the hull's uniform weight or spread the items",
                        crate::fmt::fmt_sig(Dim::MassMomentOfInertia.from_si(it, u)),
                        crate::fmt::fmt_sig(Dim::MassMomentOfInertia.from_si(ip, u)),
                        crate::fmt::fmt_sig(Dim::MassMomentOfInertia.from_si(ixy, u)),
                        l = Dim::MassMomentOfInertia.label(u),
                    ),
                ));
            }
        }

        // The skirt bedspring, from the measured pitch data.
        let measured_idx = craft.condition_index_spanned(
            src,
            raw.skirt.measured_at.as_ref(),
            "skirt.measured_at",
        )?;
        let zeta = v.positive(
            &raw.skirt.pitch_damping_ratio,
            Dim::Dimensionless,
            "skirt.pitch_damping_ratio",
        )?;
        craft.bedspring = match (
            &raw.skirt.pitch_natural_frequency,
            &raw.skirt.pitch_stiffness,
        ) {
            (Some(wq), None) => {
                let omega = v.positive(wq, Dim::Frequency, "skirt.pitch_natural_frequency")?;
                crate::dynamics::match_pitch_mode(&craft, measured_idx, omega, zeta)
                    .map_err(|e| src.invalid(wq, "skirt.pitch_natural_frequency", e.to_string()))?
            }
            (None, Some(kq)) => {
                let k_theta = v.positive(kq, Dim::RotationalStiffness, "skirt.pitch_stiffness")?;
                let base = craft.configuration_with(measured_idx, craft.bedspring);
                let ixx = base.planform.moment(2, 0);
                let d_theta = 2.0 * zeta * (base.pitch_inertia_kgm2() * k_theta).sqrt();
                Bedspring {
                    stiffness_n_per_m3: k_theta / ixx,
                    damping_ns_per_m3: d_theta / ixx,
                    damping_acts_on: raw.skirt.damping_acts_on,
                }
            }
            _ => {
                return Err(src.invalid(
                    &raw.skirt.pitch_damping_ratio,
                    "skirt",
                    "give exactly one of `pitch_natural_frequency` and `pitch_stiffness`",
                ))
            }
        };
        // A linear response exists only about a stable equilibrium: a free motion that grows
        // (most often a fan whose flow rises with pressure, R1 > 0) would make every rms a
        // steady-state answer to a question that has none.
        for (i, c) in craft.conditions.iter().enumerate() {
            let cfg = craft.configuration(i);
            let ev = crate::dynamics::Model::new(&cfg).eigenvalues();
            let worst = ev.iter().copied().max_by(|a, b| a.re.total_cmp(&b.re));
            let u = craft.units;
            let r1 = format!(
                "R1 = {} {}",
                crate::fmt::fmt_sig(Dim::FlowPerPressure.from_si(cfg.r1_m5_per_ns, u)),
                Dim::FlowPerPressure.label(u)
            );
            match worst {
                Some(s) if s.re < 0.0 => {}
                Some(s) => {
                    return Err(src.invalid_file(
                        "lift.fan",
                        format!(
                            "weight condition `{c}` is unstable on its cushion: the free motion with s = {:.4} ± {:.4}i 1/s grows ({r1}); a fan curve whose flow rises with pressure feeds the heave motion — check the fan coefficients",
                            s.re, s.im.abs()
                        ),
                    ))
                }
                None => {
                    return Err(src.invalid_file(
                        "mass",
                        format!("weight condition `{c}`: the free motions of the craft could not be found ({r1})"),
                    ))
                }
            }
        }
        Ok(craft)
    }

    fn condition_index_spanned(
        &self,
        src: &Source,
        name: Option<&Spanned<String>>,
        field: &str,
    ) -> Result<usize> {
        match name {
            None => Ok(0),
            Some(n) => self
                .conditions
                .iter()
                .position(|c| *c == n.value)
                .ok_or_else(|| {
                    src.invalid(
                        n,
                        field,
                        format!(
                            "`{}` is not a weight condition; the craft defines {}",
                            n.value,
                            self.conditions.join(", ")
                        ),
                    )
                }),
        }
    }

    /// Index of a named weight condition; the error lists the ones that exist.
    pub fn condition_index(&self, name: &str) -> Result<usize> {
        self.conditions
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| {
                Error::Request(format!(
                    "weight condition `{name}` is not defined by craft `{}`; it defines: {}",
                    self.name,
                    self.conditions.join(", ")
                ))
            })
    }

    pub fn total_mass_kg(&self, condition: usize) -> f64 {
        self.uniform_mass_per_length_kg_per_m * self.length_m
            + self.items.iter().map(|i| i.mass_kg[condition]).sum::<f64>()
    }

    /// The derived particulars of one weight condition.
    pub fn configuration(&self, condition: usize) -> Configuration {
        self.configuration_with(condition, self.bedspring)
    }

    pub(crate) fn configuration_with(
        &self,
        condition: usize,
        bedspring: Bedspring,
    ) -> Configuration {
        let g = self.gravity_mps2;
        let m_uniform = self.uniform_mass_per_length_kg_per_m * self.length_m;
        let mass_kg = self.total_mass_kg(condition);
        // c.g. in user axes: the uniform part sits at the planform centroid.
        let mut mx = m_uniform * self.length_m / 2.0;
        let mut my = 0.0;
        for it in &self.items {
            mx += it.mass_kg[condition] * it.x_from_aft_m;
            my += it.mass_kg[condition] * it.y_m;
        }
        let cg_from_aft_m = mx / mass_kg;
        let cg_y_m = my / mass_kg;
        let planform = Planform {
            x_aft_m: -cg_from_aft_m,
            x_fwd_m: self.length_m - cg_from_aft_m,
            y_port_m: -self.beam_m / 2.0 - cg_y_m,
            y_stbd_m: self.beam_m / 2.0 - cg_y_m,
        };
        let mass_per_area_kg_m2 = self.uniform_mass_per_length_kg_per_m / self.beam_m;
        let points: Vec<PointMass> = self
            .items
            .iter()
            .filter(|it| it.mass_kg[condition] > 0.0)
            .map(|it| PointMass {
                name: it.name.clone(),
                mass_kg: it.mass_kg[condition],
                x_m: it.x_from_aft_m - cg_from_aft_m,
                y_m: it.y_m - cg_y_m,
            })
            .collect();
        let mut mass_matrix = planform.shape_matrix();
        for row in mass_matrix.iter_mut() {
            for v in row.iter_mut() {
                *v *= mass_per_area_kg_m2;
            }
        }
        for p in &points {
            let psi = [1.0, -p.x_m, p.y_m];
            for i in 0..3 {
                for j in 0..3 {
                    mass_matrix[i][j] += p.mass_kg * psi[i] * psi[j];
                }
            }
        }
        let area = planform.area_m2();
        let pressure_pa = mass_kg * g / area;
        let flow_m3_s = self.fan.flow_m3_s(pressure_pa);
        let fan_slope = self.fan.slope_m5_per_ns(pressure_pa);
        let r1 = fan_slope - flow_m3_s / (2.0 * pressure_pa);
        let rho_a = self.atmosphere.density_kg_m3;
        Configuration {
            condition: self.conditions[condition].clone(),
            planform,
            mass_kg,
            mass_per_area_kg_m2,
            points,
            cg_from_aft_m,
            cg_y_m,
            mass_matrix,
            pressure_pa,
            flow_m3_s,
            fan_slope_m5_per_ns: fan_slope,
            r1_m5_per_ns: r1,
            cb_pa_per_m3: self.atmosphere.gamma * (pressure_pa + self.atmosphere.pressure_pa)
                / self.cushion_volume_m3,
            g_m2_s: self.leakage_discharge_coefficient
                * self.leakage_perimeter_m
                * (2.0 * pressure_pa / rho_a).sqrt(),
            bedspring,
            added_mass_kg_per_m2: 0.0,
            surface_depth_m: 0.0,
            on_cushion: true,
            air_density_kg_m3: rho_a,
            water_density_kg_m3: self.water_density_kg_m3,
            gravity_mps2: g,
        }
    }

    /// The hull-borne (off-cushion) configuration of a weight condition: the floating box hull
    /// of DESIGN §5 as a bedspring of ρ_w g per unit waterplane area, with heave added mass
    /// ρ_w π B/8 per unit area (2-D flat strip of beam B at the free surface, the
    /// high-frequency limit of Lewis forms for B/T ≫ 1) and a damping that gives the
    /// uncoupled heave mode the damping ratio `heave_damping_ratio`; all three act on the
    /// relative motion of hull and water, the water motion attenuated as e^{−kT} at the draft
    /// T = M/(ρ_w A). Relative-motion strip theory (Korvin-Kroukovsky family; the water's
    /// orbital motion at the absolute frequency, see `dynamics::surface_spring`); roll and
    /// pitch restoring omit the c.g.-height term −Mg·(KG − KB), small for B/T ≫ 1.
    pub fn floating_configuration(
        &self,
        condition: usize,
        heave_damping_ratio: f64,
    ) -> Configuration {
        let mut cfg = self.configuration(condition);
        let rho = self.water_density_kg_m3;
        let area = cfg.planform.area_m2();
        let k = rho * self.gravity_mps2;
        let added = rho * std::f64::consts::PI * cfg.planform.beam_m() / 8.0;
        let mass_per_area = cfg.mass_kg / area;
        cfg.bedspring = Bedspring {
            stiffness_n_per_m3: k,
            damping_ns_per_m3: 2.0 * heave_damping_ratio * ((mass_per_area + added) * k).sqrt(),
            damping_acts_on: DampingForm::RelativeVelocity,
        };
        cfg.added_mass_kg_per_m2 = added;
        cfg.surface_depth_m = cfg.mass_kg / (rho * area);
        cfg.on_cushion = false;
        cfg.cb_pa_per_m3 = 0.0;
        cfg.g_m2_s = 0.0;
        cfg.pressure_pa = 0.0;
        cfg
    }

    /// All weight conditions' configurations, in file order.
    pub fn configurations(&self) -> Vec<Configuration> {
        (0..self.conditions.len())
            .map(|i| self.configuration(i))
            .collect()
    }
}
