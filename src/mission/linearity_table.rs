//! `linearity:` a cached linearity map of the nonlinear simulation (Carrier, Magnuson & Swift
//! 1978 as `crate::nonlinear` builds it; `acv-loads linearity` writes the table,
//! docs/nonlinear.md) that decides which on-cushion water conditions the linear model
//! describes, in place of the relative-motion rule of thumb
//! (`stats::relative_motion_is_doubtful`).
//!
//! ```yaml
//! linearity:
//!   table: linearity/aalc-35kn-head.csv   # written by `acv-loads linearity`
//!   tolerance: 0.1                         # largest |nonlinear rms / linear rms − 1| accepted
//! ```
//!
//! The table has one row per Hs / skirt depth (column `hs_over_skirt_depth`, increasing) and
//! the ratio of the simulated rms to the linear rms of the same craft per channel
//! (`*_rms_ratio`: heave, pitch, roll, bow acceleration, cushion pressure; a channel the run
//! did not excite, e.g. roll in head seas, is `NaN` and left out). A condition departs by
//! the largest |ratio − 1| over the channels, interpolated linearly in Hs / skirt depth, from
//! ratio 1 at Hs = 0 (the simulation's small-amplitude limit is its linearisation) up to
//! the first row. Above the last row nothing was simulated, so such a condition counts as
//! beyond the tolerance. The map is of one speed and heading (the table's); the mission
//! applies it to every on-cushion water condition — say in the table's comment which.

use super::Resolver;
use crate::error::{Result, Spanned};
use crate::validate::Fields;
use serde::Deserialize;

/// The `linearity:` section as written.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LinearityIn {
    /// The linearity map (`acv-loads linearity -o FILE`), relative to the mission file.
    pub table: Spanned<String>,
    /// Largest accepted |nonlinear rms / linear rms − 1| over the channels (default 0.1;
    /// above 0 and at most 1).
    #[serde(default)]
    pub tolerance: Option<Spanned<f64>>,
}

/// Default tolerance on |nonlinear rms / linear rms − 1|.
pub const DEFAULT_TOLERANCE: f64 = 0.1;

/// The validated linearity map.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearityTable {
    /// The table's file as the mission names it.
    pub file: String,
    /// Largest accepted departure |ratio − 1|.
    pub tolerance: f64,
    /// (Hs / skirt depth, largest |ratio − 1| over the channels), increasing Hs.
    rows: Vec<(f64, f64)>,
}

impl LinearityTable {
    /// Parses the CSV `text` of the file shown as `source`.
    pub fn parse(file: &str, source: &str, text: &str, tolerance: f64) -> Result<LinearityTable> {
        const WHAT: &str = "linearity table";
        let bad = |line: u64, msg: String| crate::validate::csv_error(source, WHAT, line, msg);
        let mut rdr = crate::validate::csv_reader(text);
        let headers = rdr
            .headers()
            .map_err(|e| crate::validate::csv_read_error(source, WHAT, 1, e))?
            .clone();
        let ix = headers
            .iter()
            .position(|h| h == "hs_over_skirt_depth")
            .ok_or_else(|| bad(1, "no `hs_over_skirt_depth` column; expected the table `acv-loads linearity` writes".into()))?;
        let ratios: Vec<usize> = (0..headers.len())
            .filter(|&i| headers[i].ends_with("_rms_ratio"))
            .collect();
        if ratios.is_empty() {
            return Err(bad(
                1,
                "no `*_rms_ratio` column; expected the table `acv-loads linearity` writes".into(),
            ));
        }
        let mut rows: Vec<(f64, f64)> = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| {
                let line = e.position().map(|p| p.line()).unwrap_or(0);
                crate::validate::csv_read_error(source, WHAT, line, e)
            })?;
            let line = rec.position().map(|p| p.line()).unwrap_or(0);
            let cell = |i: usize| rec.get(i).unwrap_or("").parse::<f64>().ok();
            let r = match cell(ix) {
                Some(r) if r > 0.0 && r.is_finite() => r,
                _ => {
                    return Err(bad(
                        line,
                        format!(
                            "`{}` in hs_over_skirt_depth is not a positive number",
                            rec.get(ix).unwrap_or("")
                        ),
                    ))
                }
            };
            if rows.last().is_some_and(|&(last, _)| r <= last) {
                return Err(bad(
                    line,
                    format!("hs_over_skirt_depth {r} does not increase"),
                ));
            }
            let mut departure: Option<f64> = None;
            for &i in &ratios {
                match cell(i) {
                    Some(q) if q.is_finite() && q >= 0.0 => {
                        departure = Some(departure.unwrap_or(0.0).max((q - 1.0).abs()));
                    }
                    Some(q) if q.is_nan() => {}
                    _ => {
                        return Err(bad(
                            line,
                            format!(
                                "`{}` in {} is neither a ratio ≥ 0 nor NaN",
                                rec.get(i).unwrap_or(""),
                                &headers[i]
                            ),
                        ))
                    }
                }
            }
            let Some(d) = departure else {
                return Err(bad(
                    line,
                    "every *_rms_ratio is NaN: the row says nothing".into(),
                ));
            };
            rows.push((r, d));
        }
        if rows.is_empty() {
            return Err(bad(2, "the table has no rows".into()));
        }
        Ok(LinearityTable {
            file: file.to_string(),
            tolerance,
            rows,
        })
    }

    /// Largest |nonlinear rms / linear rms − 1| at Hs / skirt depth `r` (module docs);
    /// `None` above the table's last row.
    pub fn departure(&self, r: f64) -> Option<f64> {
        let mut prev = (0.0, 0.0);
        for &(x, d) in &self.rows {
            if r <= x {
                let t = (r - prev.0) / (x - prev.0);
                return Some(prev.1 + t.clamp(0.0, 1.0) * (d - prev.1));
            }
            prev = (x, d);
        }
        None
    }

    /// Whether a condition at Hs / skirt depth `r` is beyond the tolerance (or the table).
    pub fn exceeds(&self, r: f64) -> bool {
        self.departure(r).is_none_or(|d| d > self.tolerance)
    }

    /// The table's largest Hs / skirt depth.
    pub fn largest_ratio(&self) -> f64 {
        self.rows.last().map_or(0.0, |r| r.0)
    }
}

/// The `linearity:` section: the table read through `resolve`, the tolerance checked.
pub(crate) fn linearity(
    v: &Fields,
    raw: Option<&LinearityIn>,
    resolve: &mut Resolver<'_>,
) -> Result<Option<LinearityTable>> {
    let Some(raw) = raw else { return Ok(None) };
    let tolerance = match &raw.tolerance {
        None => DEFAULT_TOLERANCE,
        Some(t) if t.value > 0.0 && t.value <= 1.0 => t.value,
        Some(t) => {
            return Err(v.src.invalid(
                t,
                "linearity.tolerance",
                format!("{} is no tolerance on |nonlinear rms / linear rms − 1|; expected above 0 and at most 1 (0.1 is 10 %)", t.value),
            ))
        }
    };
    let (name, text) = resolve(&raw.table.value).map_err(|e| {
        v.src.invalid(
            &raw.table,
            "linearity.table",
            format!("cannot read `{}`: {e}", raw.table.value),
        )
    })?;
    LinearityTable::parse(&raw.table.value, &name, &text, tolerance).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = "# linearity map\nhs_over_skirt_depth,hs_ft,heave_rms_ratio,heave_std_error,pitch_rms_ratio,pitch_std_error,roll_rms_ratio,roll_std_error\n0.1,0.5,1.05,0.01,0.80,0.02,NaN,0\n0.4,2,1.5,0.01,0.6,0.02,NaN,0\n";

    #[test]
    fn departure_is_the_worst_channel_interpolated_from_one_at_calm_water() {
        let t = LinearityTable::parse("t.csv", "t.csv", TABLE, 0.1).unwrap();
        // Row 1: max(|1.05 − 1|, |0.8 − 1|) = 0.2; row 2: 0.5; halfway to row 1: 0.1.
        assert!((t.departure(0.1).unwrap() - 0.2).abs() < 1e-12);
        assert!((t.departure(0.05).unwrap() - 0.1).abs() < 1e-12);
        assert!((t.departure(0.25).unwrap() - 0.35).abs() < 1e-12);
        assert_eq!(t.departure(0.41), None);
        assert!(!t.exceeds(0.04) && t.exceeds(0.06) && t.exceeds(0.5));
    }

    #[test]
    fn bad_tables_name_their_line() {
        let e = LinearityTable::parse("t", "t.csv", &TABLE.replace("0.4,2", "0.1,2"), 0.1)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("t.csv:4:1:") && e.contains("does not increase"),
            "{e}"
        );
        let e = LinearityTable::parse("t", "t.csv", &TABLE.replace("1.5,", "x,"), 0.1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("heave_rms_ratio"), "{e}");
        let e = LinearityTable::parse("t", "t.csv", "a,b\n1,2\n", 0.1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("hs_over_skirt_depth"), "{e}");
    }
}
