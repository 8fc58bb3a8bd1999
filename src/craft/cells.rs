//! The `cells:` section of a craft file: the peripheral cells (jupes) of a single-cushion,
//! peripheral-cell skirt, as Carrier, Magnuson & Swift 1978 Table 1 lists them.
//! Optional: the linear model and the missions never read it; the nonlinear simulation
//! (`crate::nonlinear`) needs it and refuses a craft without it.
//!
//! The cells are written as groups along the four edges of the rectangular cushion (the
//! AALC: 19 cells of 4.33 ft along each side, 8 of 5.25 ft across bow and stern). Each group
//! spreads `count` cells of seal length ΔS_i evenly along its edge; the cell centres sit on the
//! planform edge. The group's outward-normal angle β_i follows from the edge (0 bow, +90°
//! starboard, −90° port, 180° stern, Table 1) and is stored with each cell.

use crate::error::{Result, Source};
use crate::units::{Dim, UnitSystem};
use crate::validate::Q;
use serde::Deserialize;

/// The raw `cells:` section.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub(crate) struct CellsIn {
    /// Loop-plenum pressure over cushion pressure at equilibrium, P_L/P (> 1): Carrier, Magnuson & Swift (1978)
    /// takes P_L proportional to P with this ratio.
    pub loop_pressure_ratio: Q,
    /// Orifice coefficient C_n of the loop–cell orifices, the cell escape and the cushion
    /// leakage (Carrier, Magnuson & Swift 1978 uses one C_n); default the craft's `lift.leakage.discharge_coefficient`.
    #[serde(default)]
    pub discharge_coefficient: Option<Q>,
    /// Effective width l of the jupes: cell volume lost per unit seal length per unit
    /// immersion of the hem (Carrier, Magnuson & Swift 1978 Eq. 14).
    pub jupe_width: Q,
    /// Depth h_i of the fully extended hem below the c.g. (Table 1: 10 ft).
    pub hem_depth: Q,
    /// Depth z_c of the cushion roof below the c.g. (Table 1: 5 ft).
    pub roof_depth: Q,
    pub groups: Vec<CellGroupIn>,
}

/// The planform edge a group of cells runs along.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    /// Across the bow (x = L), port to starboard.
    Bow,
    /// Along the starboard side (y = +B/2), from aft.
    Starboard,
    /// Along the port side (y = −B/2), from aft.
    Port,
    /// Across the stern (x = 0), port to starboard.
    Stern,
}

impl Edge {
    /// Every edge, in the order of [`Edge::index`].
    const ALL: [Edge; 4] = [Edge::Bow, Edge::Starboard, Edge::Port, Edge::Stern];

    /// Position in [`Edge::ALL`].
    fn index(self) -> usize {
        match self {
            Edge::Bow => 0,
            Edge::Starboard => 1,
            Edge::Port => 2,
            Edge::Stern => 3,
        }
    }

    /// Length of the edge on a `length_m` × `beam_m` planform, m.
    fn length_m(self, length_m: f64, beam_m: f64) -> f64 {
        match self {
            Edge::Bow | Edge::Stern => beam_m,
            Edge::Starboard | Edge::Port => length_m,
        }
    }

    /// Outward normal angle β from the x axis (Table 1), rad.
    pub fn beta_rad(self) -> f64 {
        use std::f64::consts::{FRAC_PI_2, PI};
        match self {
            Edge::Bow => 0.0,
            Edge::Starboard => FRAC_PI_2,
            Edge::Port => -FRAC_PI_2,
            Edge::Stern => PI,
        }
    }
    /// The outward unit normal (cos β, sin β), exact: an edge's normal has no round-off
    /// component along the other axis (cos π/2 and sin π are not 0 in floating point), so a
    /// symmetric craft's wall forces stay symmetric.
    pub fn normal(self) -> (f64, f64) {
        match self {
            Edge::Bow => (1.0, 0.0),
            Edge::Starboard => (0.0, 1.0),
            Edge::Port => (0.0, -1.0),
            Edge::Stern => (-1.0, 0.0),
        }
    }
    /// The edge as the craft file spells it.
    pub fn name(self) -> &'static str {
        match self {
            Edge::Bow => "bow",
            Edge::Starboard => "starboard",
            Edge::Port => "port",
            Edge::Stern => "stern",
        }
    }
}

#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub(crate) struct CellGroupIn {
    pub edge: Edge,
    pub count: usize,
    /// Seal length ΔS_i of each cell along the periphery.
    pub seal_length: Q,
    /// Area (A_L)_i of the orifice feeding the cell from the loop plenum.
    pub orifice_area: Q,
    /// Area (A_j)_i of the cell's open bottom inside the planform (0: closed jupe).
    pub bottom_area: Q,
    /// Increase in cell width inside (k_1) and outside (k_2) the planform per unit
    /// compression of the hem (Carrier, Magnuson & Swift 1978 Eq. 16).
    pub k1: Q,
    pub k2: Q,
    /// A closed jupe (the stern cells): no escape flow under the hem (Carrier, Magnuson & Swift 1978 after Eq. 15).
    #[serde(default)]
    pub closed: bool,
}

/// One validated cell, SI, user axes (x forward of the cushion's aft edge, y to starboard
/// of the centreline).
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// The edge the cell sits on.
    pub edge: Edge,
    /// Cell centre forward of the cushion's aft edge, m.
    pub x_from_aft_m: f64,
    /// Cell centre to starboard of the centreline, m.
    pub y_m: f64,
    /// Outward normal angle β_i from the x axis, rad.
    pub beta_rad: f64,
    /// Seal length ΔS_i, m.
    pub seal_length_m: f64,
    /// Loop-to-cell orifice area (A_L)_i, m².
    pub orifice_area_m2: f64,
    /// Open bottom area (A_j)_i inside the planform, m².
    pub bottom_area_m2: f64,
    /// Widening inside the planform per unit hem compression.
    pub k1: f64,
    /// Widening outside the planform per unit hem compression.
    pub k2: f64,
    /// A closed jupe (no escape under the hem).
    pub closed: bool,
}

/// The validated `cells:` section, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Cells {
    /// Loop-plenum over cushion pressure at equilibrium, P_L/P.
    pub loop_pressure_ratio: f64,
    /// Orifice coefficient C_n.
    pub discharge_coefficient: f64,
    /// Effective jupe width l, m.
    pub jupe_width_m: f64,
    /// Hem depth h_i below the c.g., m.
    pub hem_depth_m: f64,
    /// Cushion roof depth z_c below the c.g., m.
    pub roof_depth_m: f64,
    /// Every cell, grouped by edge in file order.
    pub cells: Vec<Cell>,
}

impl Cells {
    /// Total seal length Σ ΔS_i, m.
    pub fn periphery_m(&self) -> f64 {
        self.cells.iter().map(|c| c.seal_length_m).sum()
    }
}

/// Validates the `cells:` section against the cushion planform (length × beam, m);
/// `default_cn` is the craft's leakage discharge coefficient.
pub(crate) fn validate(
    src: &Source,
    units: UnitSystem,
    raw: &CellsIn,
    length_m: f64,
    beam_m: f64,
    default_cn: f64,
) -> Result<Cells> {
    let v = crate::validate::Fields::new(src, units);
    let ratio = v.positive(
        &raw.loop_pressure_ratio,
        Dim::Dimensionless,
        "cells.loop_pressure_ratio",
    )?;
    if ratio <= 1.0 {
        return Err(src.invalid(
            &raw.loop_pressure_ratio,
            "cells.loop_pressure_ratio",
            "the loop plenum must be above cushion pressure to feed the cells (ratio > 1)",
        ));
    }
    let cn = v.opt(
        &raw.discharge_coefficient,
        Dim::Dimensionless,
        "cells.discharge_coefficient",
        default_cn,
    )?;
    let jupe_width_m = v.positive(&raw.jupe_width, Dim::Length, "cells.jupe_width")?;
    let hem_depth_m = v.positive(&raw.hem_depth, Dim::Length, "cells.hem_depth")?;
    let roof_depth_m = v.non_negative(&raw.roof_depth, Dim::Length, "cells.roof_depth")?;
    if roof_depth_m >= hem_depth_m {
        return Err(src.invalid(
            &raw.roof_depth,
            "cells.roof_depth",
            "the cushion roof must lie above the skirt hem (roof_depth < hem_depth)",
        ));
    }
    if raw.groups.is_empty() {
        return Err(src.invalid_file("cells.groups", "list at least one group of cells"));
    }
    let mut cells = Vec::new();
    let mut edge_length_m = [0.0f64; 4];
    for (g, grp) in raw.groups.iter().enumerate() {
        validate_group(&v, g, grp, length_m, beam_m, &mut edge_length_m, &mut cells)?;
    }
    place_along_edges(&mut cells, &edge_length_m, length_m, beam_m);
    Ok(Cells {
        loop_pressure_ratio: ratio,
        discharge_coefficient: cn,
        jupe_width_m,
        hem_depth_m,
        roof_depth_m,
        cells,
    })
}

/// Validates one group of cells (the `g`-th) and appends its cells, each on its edge's
/// fixed coordinate (placed along the edge by [`place_along_edges`]); `edge_length_m`
/// accumulates the seal length given on each edge (by [`Edge::index`]).
fn validate_group(
    v: &crate::validate::Fields,
    g: usize,
    grp: &CellGroupIn,
    length_m: f64,
    beam_m: f64,
    edge_length_m: &mut [f64; 4],
    cells: &mut Vec<Cell>,
) -> Result<()> {
    let f = |s: &str| format!("cells.groups[{g}] ({}).{s}", grp.edge.name());
    if grp.count == 0 {
        return Err(v.src.invalid(
            &grp.seal_length,
            &f("count"),
            "a group needs at least one cell",
        ));
    }
    let ds = v.positive(&grp.seal_length, Dim::Length, &f("seal_length"))?;
    let al = v.non_negative(&grp.orifice_area, Dim::Area, &f("orifice_area"))?;
    let aj = v.non_negative(&grp.bottom_area, Dim::Area, &f("bottom_area"))?;
    let k1 = v.non_negative(&grp.k1, Dim::Dimensionless, &f("k1"))?;
    let k2 = v.non_negative(&grp.k2, Dim::Dimensionless, &f("k2"))?;
    if al <= 0.0 {
        return Err(v.src.invalid(
            &grp.orifice_area,
            &f("orifice_area"),
            "a cell needs an orifice from the loop plenum (orifice_area > 0)",
        ));
    }
    let idx = grp.edge.index();
    let edge_len = grp.edge.length_m(length_m, beam_m);
    edge_length_m[idx] += ds * grp.count as f64;
    // Table 1's seal lengths are rounded (19 × 4.33 ft = 82.27 ft on an 82.2 ft side):
    // accept 1 % over; the cells are placed scaled onto the edge below.
    if edge_length_m[idx] > edge_len * 1.01 {
        return Err(v.src.invalid(
            &grp.seal_length,
            &f("seal_length"),
            format!(
                "the {} edge's cells are {:.4} m long in all, more than the edge's {:.4} m",
                grp.edge.name(),
                edge_length_m[idx],
                edge_len
            ),
        ));
    }
    for _ in 0..grp.count {
        // The edge fixes one coordinate; the other is placed below, once every group
        // of the edge is known.
        let (x, y) = match grp.edge {
            Edge::Bow => (length_m, 0.0),
            Edge::Stern => (0.0, 0.0),
            Edge::Starboard => (0.0, beam_m / 2.0),
            Edge::Port => (0.0, -beam_m / 2.0),
        };
        cells.push(Cell {
            edge: grp.edge,
            x_from_aft_m: x,
            y_m: y,
            beta_rad: grp.edge.beta_rad(),
            seal_length_m: ds,
            orifice_area_m2: al,
            bottom_area_m2: aj,
            k1,
            k2,
            closed: grp.closed,
        });
    }
    Ok(())
}

/// Places the cells along each edge in file order (bow and stern from port to starboard,
/// the sides from aft), spread evenly when the seal lengths overrun the edge by rounding.
fn place_along_edges(cells: &mut [Cell], edge_length_m: &[f64; 4], length_m: f64, beam_m: f64) {
    for edge in Edge::ALL {
        let edge_len = edge.length_m(length_m, beam_m);
        let total = edge_length_m[edge.index()];
        if total <= 0.0 {
            continue;
        }
        let scale = (edge_len / total).min(1.0);
        let mut s0 = 0.0;
        for c in cells.iter_mut().filter(|c| c.edge == edge) {
            let s = (s0 + 0.5 * c.seal_length_m) * scale;
            s0 += c.seal_length_m;
            match edge {
                Edge::Bow | Edge::Stern => c.y_m = -beam_m / 2.0 + s,
                Edge::Starboard | Edge::Port => c.x_from_aft_m = s,
            }
        }
    }
}
