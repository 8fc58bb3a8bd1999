//! Unit systems and quantities read from input files.
//!
//! Inside the library every quantity is SI (m, kg, N, Pa, s, rad). Input files declare a
//! unit system, `us` (US customary: ft, lb force, slug, s) or `si` (m, N, kg, s); a plain
//! number in a file is read in that system's unit for the field's dimension, and a string
//! such as `"82.2 ft"` or `"35 kn"` names its own unit and is converted. Output files carry
//! the unit of every column in its name, in the craft's (or the user's) system.
//!
//! Conversion factors are exact by definition (NIST SP 811): 1 ft = 0.3048 m,
//! 1 lbf = 4.448 221 615 260 5 N, g_n = 9.806 65 m/s², 1 slug = 1 lbf·s²/ft, 1 kn = 1852/3600 m/s.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Standard gravity, m/s² (exact by definition).
pub const G_STANDARD_MPS2: f64 = 9.806_65;
/// One foot in metres (exact).
pub const FT_M: f64 = 0.3048;
/// One pound-force in newtons (exact).
pub const LBF_N: f64 = 4.448_221_615_260_5;
/// One slug in kilograms (1 lbf·s²/ft).
pub const SLUG_KG: f64 = LBF_N / FT_M;
/// One knot in m/s (exact).
pub const KNOT_MPS: f64 = 1852.0 / 3600.0;

/// The unit system a file is written in, or a report is written out in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// US customary: ft, lbf, slug, s.
    #[default]
    Us,
    /// SI: m, N, kg, s.
    Si,
}

/// Physical dimensions the input files and reports use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Dim {
    Dimensionless,
    Length,
    Area,
    Volume,
    Mass,
    Force,
    ForcePerLength,
    Pressure,
    Density,
    Speed,
    Acceleration,
    Time,
    Frequency,
    Angle,
    VolumeFlow,
    MassMomentOfInertia,
    Moment,
    /// Pitch/roll spring rate, moment per radian.
    RotationalStiffness,
    /// Bedspring stiffness per unit planform area: pressure per unit deflection.
    StiffnessPerArea,
    /// Bedspring damping per unit planform area: pressure per unit velocity.
    DampingPerArea,
    /// Flexural rigidity EI, force × length².
    FlexuralRigidity,
    /// Mass per unit length.
    MassPerLength,
    /// Polar mass moment of inertia per unit length (mass × length).
    InertiaPerLength,
    /// Fan curve slope dQ/dp: volume flow per pressure.
    FlowPerPressure,
    /// Fan curve curvature d²Q/dp².
    FlowPerPressureSquared,
    /// Spectral density of wave elevation per rad/s: length² × time.
    SeaSpectralDensity,
    /// Adiabatic cushion stiffness C_B: pressure per unit volume change.
    PressurePerVolume,
    /// Linear (heave) damping: force per unit velocity.
    LinearDamping,
    /// Pitch/roll damping: moment per unit angular velocity.
    RotationalDamping,
    /// Area per time (the heave leakage parameter G).
    AreaRate,
}

impl Dim {
    /// SI value of one unit of this dimension in the given system.
    pub fn factor(self, system: UnitSystem) -> f64 {
        match system {
            UnitSystem::Si => 1.0,
            UnitSystem::Us => self.us_factor(),
        }
    }

    fn us_factor(self) -> f64 {
        let (l, f) = (FT_M, LBF_N);
        match self {
            Dim::Dimensionless | Dim::Time | Dim::Frequency | Dim::Angle => 1.0,
            Dim::Length => l,
            Dim::Area => l * l,
            Dim::Volume => l * l * l,
            Dim::Mass => SLUG_KG,
            Dim::Force => f,
            Dim::ForcePerLength => f / l,
            Dim::Pressure => f / (l * l),
            Dim::Density => SLUG_KG / (l * l * l),
            Dim::Speed => l,
            Dim::Acceleration => l,
            Dim::VolumeFlow => l * l * l,
            Dim::MassMomentOfInertia => SLUG_KG * l * l,
            Dim::Moment | Dim::RotationalStiffness => f * l,
            Dim::StiffnessPerArea => f / (l * l * l),
            Dim::DampingPerArea => f / (l * l * l),
            Dim::FlexuralRigidity => f * l * l,
            Dim::MassPerLength => SLUG_KG / l,
            Dim::InertiaPerLength => SLUG_KG * l,
            Dim::FlowPerPressure => l * l * l / (f / (l * l)),
            Dim::FlowPerPressureSquared => l * l * l / (f / (l * l)).powi(2),
            Dim::SeaSpectralDensity => l * l,
            Dim::PressurePerVolume => f / (l * l * l * l * l),
            Dim::LinearDamping => f / l,
            Dim::RotationalDamping => f * l,
            Dim::AreaRate => l * l,
        }
    }

    /// The unit symbol used in CSV column names (`bending_moment_lbft`) and tables.
    pub fn suffix(self, system: UnitSystem) -> &'static str {
        use Dim::*;
        match (self, system) {
            (Dimensionless, _) => "",
            (Time, _) => "s",
            (Frequency, _) => "rad_s",
            (Angle, _) => "rad",
            (Length, UnitSystem::Us) => "ft",
            (Length, UnitSystem::Si) => "m",
            (Area, UnitSystem::Us) => "ft2",
            (Area, UnitSystem::Si) => "m2",
            (Volume, UnitSystem::Us) => "ft3",
            (Volume, UnitSystem::Si) => "m3",
            (Mass, UnitSystem::Us) => "slug",
            (Mass, UnitSystem::Si) => "kg",
            (Force, UnitSystem::Us) => "lb",
            (Force, UnitSystem::Si) => "n",
            (ForcePerLength, UnitSystem::Us) => "lb_ft",
            (ForcePerLength, UnitSystem::Si) => "n_m",
            (Pressure, UnitSystem::Us) => "psf",
            (Pressure, UnitSystem::Si) => "pa",
            (Density, UnitSystem::Us) => "slug_ft3",
            (Density, UnitSystem::Si) => "kg_m3",
            (Speed, UnitSystem::Us) => "ft_s",
            (Speed, UnitSystem::Si) => "m_s",
            (Acceleration, UnitSystem::Us) => "ft_s2",
            (Acceleration, UnitSystem::Si) => "m_s2",
            (VolumeFlow, UnitSystem::Us) => "ft3_s",
            (VolumeFlow, UnitSystem::Si) => "m3_s",
            (MassMomentOfInertia, UnitSystem::Us) => "slugft2",
            (MassMomentOfInertia, UnitSystem::Si) => "kgm2",
            (Moment, UnitSystem::Us) => "lbft",
            (Moment, UnitSystem::Si) => "nm",
            (RotationalStiffness, UnitSystem::Us) => "lbft_rad",
            (RotationalStiffness, UnitSystem::Si) => "nm_rad",
            (StiffnessPerArea, UnitSystem::Us) => "lb_ft3",
            (StiffnessPerArea, UnitSystem::Si) => "n_m3",
            (DampingPerArea, UnitSystem::Us) => "lbs_ft3",
            (DampingPerArea, UnitSystem::Si) => "ns_m3",
            (FlexuralRigidity, UnitSystem::Us) => "lbft2",
            (FlexuralRigidity, UnitSystem::Si) => "nm2",
            (MassPerLength, UnitSystem::Us) => "slug_ft",
            (MassPerLength, UnitSystem::Si) => "kg_m",
            (InertiaPerLength, UnitSystem::Us) => "slugft",
            (InertiaPerLength, UnitSystem::Si) => "kgm",
            (FlowPerPressure, UnitSystem::Us) => "ft5_lbs",
            (FlowPerPressure, UnitSystem::Si) => "m5_ns",
            (FlowPerPressureSquared, UnitSystem::Us) => "ft7_lb2s",
            (FlowPerPressureSquared, UnitSystem::Si) => "m7_n2s",
            (SeaSpectralDensity, UnitSystem::Us) => "ft2s",
            (SeaSpectralDensity, UnitSystem::Si) => "m2s",
            (PressurePerVolume, UnitSystem::Us) => "lb_ft5",
            (PressurePerVolume, UnitSystem::Si) => "n_m5",
            (LinearDamping, UnitSystem::Us) => "lbs_ft",
            (LinearDamping, UnitSystem::Si) => "ns_m",
            (RotationalDamping, UnitSystem::Us) => "lbfts_rad",
            (RotationalDamping, UnitSystem::Si) => "nms_rad",
            (AreaRate, UnitSystem::Us) => "ft2_s",
            (AreaRate, UnitSystem::Si) => "m2_s",
        }
    }

    /// Human-readable unit for printed tables.
    pub fn label(self, system: UnitSystem) -> &'static str {
        use Dim::*;
        match (self, system) {
            (Dimensionless, _) => "-",
            (Time, _) => "s",
            (Frequency, _) => "rad/s",
            (Angle, _) => "rad",
            (Length, UnitSystem::Us) => "ft",
            (Length, UnitSystem::Si) => "m",
            (Area, UnitSystem::Us) => "ft²",
            (Area, UnitSystem::Si) => "m²",
            (Volume, UnitSystem::Us) => "ft³",
            (Volume, UnitSystem::Si) => "m³",
            (Mass, UnitSystem::Us) => "slug",
            (Mass, UnitSystem::Si) => "kg",
            (Force, UnitSystem::Us) => "lb",
            (Force, UnitSystem::Si) => "N",
            (ForcePerLength, UnitSystem::Us) => "lb/ft",
            (ForcePerLength, UnitSystem::Si) => "N/m",
            (Pressure, UnitSystem::Us) => "lb/ft²",
            (Pressure, UnitSystem::Si) => "Pa",
            (Density, UnitSystem::Us) => "slug/ft³",
            (Density, UnitSystem::Si) => "kg/m³",
            (Speed, UnitSystem::Us) => "ft/s",
            (Speed, UnitSystem::Si) => "m/s",
            (Acceleration, UnitSystem::Us) => "ft/s²",
            (Acceleration, UnitSystem::Si) => "m/s²",
            (VolumeFlow, UnitSystem::Us) => "ft³/s",
            (VolumeFlow, UnitSystem::Si) => "m³/s",
            (MassMomentOfInertia, UnitSystem::Us) => "slug·ft²",
            (MassMomentOfInertia, UnitSystem::Si) => "kg·m²",
            (Moment, UnitSystem::Us) => "lb·ft",
            (Moment, UnitSystem::Si) => "N·m",
            (RotationalStiffness, UnitSystem::Us) => "lb·ft/rad",
            (RotationalStiffness, UnitSystem::Si) => "N·m/rad",
            (StiffnessPerArea, UnitSystem::Us) => "lb/ft³",
            (StiffnessPerArea, UnitSystem::Si) => "N/m³",
            (DampingPerArea, UnitSystem::Us) => "lb·s/ft³",
            (DampingPerArea, UnitSystem::Si) => "N·s/m³",
            (FlexuralRigidity, UnitSystem::Us) => "lb·ft²",
            (FlexuralRigidity, UnitSystem::Si) => "N·m²",
            (MassPerLength, UnitSystem::Us) => "slug/ft",
            (MassPerLength, UnitSystem::Si) => "kg/m",
            (InertiaPerLength, UnitSystem::Us) => "slug·ft",
            (InertiaPerLength, UnitSystem::Si) => "kg·m",
            (FlowPerPressure, UnitSystem::Us) => "ft⁵/(lb·s)",
            (FlowPerPressure, UnitSystem::Si) => "m⁵/(N·s)",
            (FlowPerPressureSquared, UnitSystem::Us) => "ft⁷/(lb²·s)",
            (FlowPerPressureSquared, UnitSystem::Si) => "m⁷/(N²·s)",
            (SeaSpectralDensity, UnitSystem::Us) => "ft²·s",
            (SeaSpectralDensity, UnitSystem::Si) => "m²·s",
            (PressurePerVolume, UnitSystem::Us) => "lb/ft⁵",
            (PressurePerVolume, UnitSystem::Si) => "N/m⁵",
            (LinearDamping, UnitSystem::Us) => "lb·s/ft",
            (LinearDamping, UnitSystem::Si) => "N·s/m",
            (RotationalDamping, UnitSystem::Us) => "lb·ft·s/rad",
            (RotationalDamping, UnitSystem::Si) => "N·m·s/rad",
            (AreaRate, UnitSystem::Us) => "ft²/s",
            (AreaRate, UnitSystem::Si) => "m²/s",
        }
    }

    /// Converts an SI value into this dimension's unit of `system`.
    pub fn from_si(self, value_si: f64, system: UnitSystem) -> f64 {
        value_si / self.factor(system)
    }

    /// Named units a string quantity may carry, with their SI value.
    fn named_units(self) -> &'static [(&'static str, f64)] {
        use Dim::*;
        match self {
            Length => &[("ft", FT_M), ("in", FT_M / 12.0), ("m", 1.0), ("mm", 1e-3)],
            Area => &[
                ("ft2", FT_M * FT_M),
                ("ft^2", FT_M * FT_M),
                ("m2", 1.0),
                ("m^2", 1.0),
            ],
            Volume => &[
                ("ft3", FT_M * FT_M * FT_M),
                ("ft^3", FT_M * FT_M * FT_M),
                ("m3", 1.0),
                ("m^3", 1.0),
            ],
            Mass => &[
                ("slug", SLUG_KG),
                ("kg", 1.0),
                ("t", 1000.0),
                ("tonne", 1000.0),
            ],
            Force => &[
                ("lb", LBF_N),
                ("lbf", LBF_N),
                ("kip", 1000.0 * LBF_N),
                ("ton", 2000.0 * LBF_N),
                ("N", 1.0),
                ("kN", 1e3),
                ("MN", 1e6),
            ],
            ForcePerLength => &[("lb/ft", LBF_N / FT_M), ("N/m", 1.0), ("kN/m", 1e3)],
            Pressure => &[
                ("psf", LBF_N / (FT_M * FT_M)),
                ("lb/ft2", LBF_N / (FT_M * FT_M)),
                ("psi", LBF_N / (FT_M * FT_M) * 144.0),
                ("Pa", 1.0),
                ("kPa", 1e3),
            ],
            Density => &[("slug/ft3", SLUG_KG / (FT_M * FT_M * FT_M)), ("kg/m3", 1.0)],
            Speed => &[
                ("kn", KNOT_MPS),
                ("ft/s", FT_M),
                ("m/s", 1.0),
                ("km/h", 1.0 / 3.6),
            ],
            Acceleration => &[("ft/s2", FT_M), ("m/s2", 1.0), ("g", G_STANDARD_MPS2)],
            Time => &[("s", 1.0), ("ms", 1e-3), ("h", 3600.0), ("min", 60.0)],
            Frequency => &[("rad/s", 1.0), ("Hz", 2.0 * std::f64::consts::PI)],
            Angle => &[("deg", std::f64::consts::PI / 180.0), ("rad", 1.0)],
            VolumeFlow => &[("ft3/s", FT_M * FT_M * FT_M), ("m3/s", 1.0)],
            MassMomentOfInertia => &[("slug ft2", SLUG_KG * FT_M * FT_M), ("kg m2", 1.0)],
            Moment => &[("lb ft", LBF_N * FT_M), ("N m", 1.0), ("kN m", 1e3)],
            RotationalStiffness => &[("lb ft/rad", LBF_N * FT_M), ("N m/rad", 1.0)],
            // Also torsional rigidity GJ, per radian.
            FlexuralRigidity => &[
                ("lb ft2", LBF_N * FT_M * FT_M),
                ("lb ft^2", LBF_N * FT_M * FT_M),
                ("lb ft2/rad", LBF_N * FT_M * FT_M),
                ("lb ft^2/rad", LBF_N * FT_M * FT_M),
                ("N m2", 1.0),
                ("N m^2", 1.0),
                ("N m2/rad", 1.0),
                ("N m^2/rad", 1.0),
            ],
            MassPerLength => &[("slug/ft", SLUG_KG / FT_M), ("kg/m", 1.0)],
            _ => &[],
        }
    }

    /// Parses a quantity written with its unit, e.g. `"82.2 ft"`, into SI.
    pub fn parse_si(self, text: &str) -> Result<f64, String> {
        let text = text.trim();
        let split = text
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
            .unwrap_or(text.len());
        // A dangling exponent marker ("5e ft") stays with the number, which then fails to parse.
        let (num, unit) = text.split_at(split);
        let value: f64 = num
            .trim()
            .parse()
            .map_err(|_| format!("`{text}` is not a number followed by a unit"))?;
        let unit = unit.trim();
        if unit.is_empty() {
            return Ok(value);
        }
        let units = self.named_units();
        units
            .iter()
            .find(|(name, _)| *name == unit)
            .map(|(_, f)| value * f)
            .ok_or_else(|| {
                if units.is_empty() {
                    format!("unit `{unit}` given, but this field takes a plain number in the file's unit system")
                } else {
                    let names: Vec<&str> = units.iter().map(|(n, _)| *n).collect();
                    format!(
                        "unit `{unit}` is not a unit of {} (expected one of: {})",
                        self.name(),
                        names.join(", ")
                    )
                }
            })
    }

    /// What this dimension is called in error messages.
    pub fn name(self) -> &'static str {
        use Dim::*;
        match self {
            Dimensionless => "a pure number",
            Length => "length",
            Area => "area",
            Volume => "volume",
            Mass => "mass",
            Force => "force",
            ForcePerLength => "force per length",
            Pressure => "pressure",
            Density => "density",
            Speed => "speed",
            Acceleration => "acceleration",
            Time => "time",
            Frequency => "frequency",
            Angle => "angle",
            VolumeFlow => "volume flow",
            MassMomentOfInertia => "mass moment of inertia",
            Moment => "moment",
            RotationalStiffness => "rotational stiffness",
            StiffnessPerArea => "stiffness per area",
            DampingPerArea => "damping per area",
            FlexuralRigidity => "flexural rigidity",
            MassPerLength => "mass per length",
            InertiaPerLength => "inertia per length",
            FlowPerPressure => "fan slope",
            FlowPerPressureSquared => "fan curvature",
            SeaSpectralDensity => "spectral density",
            PressurePerVolume => "pressure per volume",
            LinearDamping => "damping",
            RotationalDamping => "rotational damping",
            AreaRate => "area per time",
        }
    }
}

/// A number as written in an input file: plain (in the file's unit system) or with a unit.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum RawQuantity {
    Plain(f64),
    WithUnit(String),
}

impl RawQuantity {
    /// The number when none carries a unit: a plain number, or a quoted one ("50").
    pub fn unitless(&self) -> Option<f64> {
        match self {
            RawQuantity::Plain(v) => Some(*v),
            RawQuantity::WithUnit(s) => s.trim().parse::<f64>().ok(),
        }
    }

    /// The SI value of this quantity of dimension `dim`, a plain number being in `system`.
    pub fn to_si(&self, dim: Dim, system: UnitSystem) -> Result<f64, String> {
        let v = match self {
            RawQuantity::Plain(v) => v * dim.factor(system),
            // A quoted number without a unit is still a plain number of the file's system.
            RawQuantity::WithUnit(s) => match s.trim().parse::<f64>() {
                Ok(v) => v * dim.factor(system),
                Err(_) => dim.parse_si(s)?,
            },
        };
        if v.is_finite() {
            Ok(v)
        } else {
            Err("must be a finite number (NaN and infinity are not loads data)".into())
        }
    }
}

impl fmt::Display for RawQuantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RawQuantity::Plain(v) => write!(f, "{v}"),
            RawQuantity::WithUnit(s) => write!(f, "{s}"),
        }
    }
}

/// Parses a command-line speed such as `35kn`, `50ft/s`, `18 m/s` into m/s.
pub fn parse_speed_mps(text: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.parse::<f64>().is_ok() {
        return Err(format!(
            "speed `{t}` has no unit: write e.g. `{t}kn`, `{t}ft/s` or `{t}m/s`"
        ));
    }
    Dim::Speed.parse_si(t)
}

/// Parses a command-line length such as `4ft` or `1.2m` into metres.
pub fn parse_length_m(text: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.parse::<f64>().is_ok() {
        return Err(format!(
            "length `{t}` has no unit: write e.g. `{t}ft` or `{t}m`"
        ));
    }
    Dim::Length.parse_si(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_units_and_rejects_wrong_ones() {
        assert!((Dim::Length.parse_si("82.2 ft").unwrap() - 82.2 * 0.3048).abs() < 1e-12);
        assert!((Dim::Speed.parse_si("35kn").unwrap() - 35.0 * 1852.0 / 3600.0).abs() < 1e-12);
        assert!((Dim::Force.parse_si("2 kN").unwrap() - 2000.0).abs() < 1e-12);
        let e = Dim::Length.parse_si("3 kn").unwrap_err();
        assert!(e.contains("not a unit of length"), "{e}");
        assert!(Dim::Length.parse_si("ft").is_err());
    }

    #[test]
    fn plain_numbers_follow_the_file_system() {
        let q = RawQuantity::Plain(10.0);
        assert!((q.to_si(Dim::Pressure, UnitSystem::Us).unwrap() - 478.802_589_8).abs() < 1e-6);
        assert_eq!(q.to_si(Dim::Pressure, UnitSystem::Si).unwrap(), 10.0);
        assert!(RawQuantity::Plain(f64::NAN)
            .to_si(Dim::Length, UnitSystem::Si)
            .is_err());
    }

    #[test]
    fn quoted_number_without_unit_follows_the_file_system() {
        // Regression: `beam: "42"` in a `us` file was read as 42 m.
        let quoted = RawQuantity::WithUnit("42".into());
        assert_eq!(
            quoted.to_si(Dim::Length, UnitSystem::Us).unwrap(),
            42.0 * FT_M
        );
    }

    #[test]
    fn slug_is_lbf_s2_per_ft() {
        // 1 slug = 14.593 902 937 206 kg (NIST SP 811, B.9)
        assert!((SLUG_KG - 14.593_902_937_206).abs() < 1e-9);
    }

    #[test]
    fn cli_speeds_need_units() {
        assert!(parse_speed_mps("35").is_err());
        assert!((parse_speed_mps("50ft/s").unwrap() - 15.24).abs() < 1e-12);
        assert!((parse_length_m("4ft").unwrap() - 1.2192).abs() < 1e-12);
    }
}
