//! The craft file as written (raw serde structs). `super::Craft::from_yaml` validates these
//! into the SI domain type in one place; nothing else reads them.
//!
//! Every number is a [`RawQuantity`]: plain, in the file's `units`, or a string with its own
//! unit (`"82.2 ft"`). Each is wrapped in [`Spanned`] so validation errors name line and column.

use crate::units::{RawQuantity, UnitSystem};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::BTreeMap;

pub type Q = Spanned<RawQuantity>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CraftFile {
    pub name: String,
    pub units: UnitSystem,
    pub cushion: CushionIn,
    pub mass: MassIn,
    pub lift: LiftIn,
    pub skirt: SkirtIn,
    #[serde(default)]
    pub water: Option<WaterIn>,
    #[serde(default)]
    pub hard_structure: Vec<HardPointIn>,
    #[serde(default)]
    pub hull_beam: Option<HullBeamIn>,
    #[serde(default)]
    pub slam: Option<SlamIn>,
    /// Peripheral cells for the nonlinear simulation (seed 001); optional.
    #[serde(default)]
    pub cells: Option<super::cells::CellsIn>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CushionIn {
    /// Cushion length L (the planform is a rectangle L × B).
    pub length: Q,
    /// Cushion beam B.
    pub beam: Q,
    /// Skirt (cushion) depth: sets the default cushion volume and the linearity warning
    /// (slam clearances use each hard point's own `height`).
    pub depth: Q,
    /// Cushion air volume; defaults to L·B·depth.
    #[serde(default)]
    pub volume: Option<Q>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassIn {
    /// Names of the weight conditions, in the order reports use.
    pub conditions: Vec<Spanned<String>>,
    /// Uniform part: weight per unit cushion length, spread evenly across the beam.
    pub uniform_weight_per_length: Q,
    #[serde(default)]
    pub items: Vec<MassItemIn>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassItemIn {
    pub name: String,
    /// Forward of the cushion's aft edge.
    pub x: Q,
    /// To starboard of the cushion centreline.
    #[serde(default)]
    pub y: Option<Q>,
    /// One weight for every condition, or one per condition name.
    pub weight: WeightIn,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum WeightIn {
    Same(Q),
    PerCondition(BTreeMap<String, Q>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftIn {
    pub fan: FanIn,
    pub leakage: LeakageIn,
    #[serde(default)]
    pub atmosphere: Option<AtmosphereIn>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum FanIn {
    /// Q_F = F1 + F2·p + F3·p² (seed 000 Eq. A10).
    Coefficients {
        f1: Q,
        f2: Q,
        #[serde(default)]
        f3: Option<Q>,
    },
    /// Design flow at the design condition's cushion pressure and the cut-off (zero-flow)
    /// pressure as a ratio to that pressure; `shape` fixes the slope (see docs/input-format.md).
    DesignPoint {
        design_flow: Q,
        cutoff_pressure_ratio: Q,
        shape: FanShape,
        #[serde(default)]
        design_condition: Option<Spanned<String>>,
    },
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum FanShape {
    /// Q = Q_max (1 − p/p_c): F_c = −Q̄/(p_c − p̄).
    Linear,
    /// Q = Q_max (1 − (p/p_c)²): flat at free delivery, F_c = −2 Q_max p̄ / p_c².
    Parabolic,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LeakageIn {
    pub discharge_coefficient: Q,
    /// Effective perimeter C whose hover gap varies with heave (seed 000 Eq. A12).
    pub perimeter: Q,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereIn {
    #[serde(default)]
    pub pressure: Option<Q>,
    #[serde(default)]
    pub density: Option<Q>,
    #[serde(default)]
    pub gamma: Option<Q>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterIn {
    pub density: Q,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkirtIn {
    /// Either the pitch natural frequency (matched to the model's pitch eigenvalue)…
    #[serde(default)]
    pub pitch_natural_frequency: Option<Q>,
    /// …or the pitch spring rate K_θ about the c.g. of the `measured_at` condition.
    #[serde(default)]
    pub pitch_stiffness: Option<Q>,
    pub pitch_damping_ratio: Q,
    /// Weight condition the pitch data were measured at; default the first.
    #[serde(default)]
    pub measured_at: Option<Spanned<String>>,
    #[serde(default)]
    pub damping_acts_on: DampingForm,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum DampingForm {
    /// The papers' form: skirt damping on the hull velocity ẇ only.
    #[default]
    HullVelocity,
    /// Damping on the relative velocity ẇ + η̇ of hull and surface.
    RelativeVelocity,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HardPointIn {
    pub name: String,
    pub x: Q,
    #[serde(default)]
    pub y: Option<Q>,
    /// Height of the hard structure above the skirt hem at zero trim.
    pub height: Q,
    /// Footprint over which the relative motion is averaged (DESIGN §6).
    pub footprint_length: Q,
    pub footprint_width: Q,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullBeamIn {
    pub ei: Q,
    pub gj: Q,
    #[serde(default)]
    pub mass_per_length: Option<Q>,
    #[serde(default)]
    pub polar_inertia_per_length: Option<Q>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlamIn {
    #[serde(default)]
    pub pulse_duration: Option<Q>,
    /// Viscous damping ratio ζ of every hull mode in the structural-dynamic slam; default 0
    /// (the paper's undamped shock spectrum).
    #[serde(default)]
    pub modal_damping_ratio: Option<Q>,
    pub force_law: SlamLawIn,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum SlamLawIn {
    /// F = ½ ρ_w C_s A v².
    PressureCoefficient { coefficient: Q, area: Q },
    /// Peak vertical force against impact velocity, rows (velocity, force).
    Table { velocity: Vec<Q>, force: Vec<Q> },
}
