//! Slam force laws F(v): the peak vertical slam force on a hard-structure point as a function
//! of the downward relative (impact) velocity v (Lavis & Bartholomew 1975 §E.1; DESIGN §6, "a slam force law
//! F(v) (user table, or a documented pressure-coefficient law F = ½ρ_w C A v²)").
//!
//! Sign convention: v ≥ 0 is the downward velocity of the hull point relative to the water
//! surface (the rate of increase of the relative submergence s = η + w); F ≥ 0 is the
//! magnitude of the **upward** slam force on the hull. Load cases that use F apply it as a
//! point force −F in the crate's z-down convention.
//!
//! - Pressure-coefficient law: F = ½ ρ_w C A v², inverse v = √(2F/(ρ_w C A)).
//! - Table (velocity, force), velocities strictly increasing, forces non-decreasing (the craft
//!   validation enforces both): linear interpolation between rows; beyond the last row the
//!   force is extrapolated quadratically, F = F_last (v/v_last)², i.e. as a pressure law
//!   through the last point; below the first row (if it is not at v = 0) likewise
//!   F = F_first (v/v_first)², so F(0) = 0 and F is continuous and non-decreasing for v ≥ 0.
//!   The inverse returns the **smallest** v with F(v) ≥ f, so that "force ≥ f" is exactly
//!   "velocity ≥ v(f)" even where the table has a flat stretch; a force the law never reaches
//!   (a table ending in zero force) gives v = +∞.

use crate::craft::SlamLaw;

impl SlamLaw {
    /// Peak upward slam force (N) at downward impact velocity `v_mps`; 0 for v ≤ 0 (or NaN).
    pub fn force_n(&self, v_mps: f64, water_density_kg_m3: f64) -> f64 {
        if v_mps.is_nan() || v_mps <= 0.0 {
            return 0.0;
        }
        match self {
            SlamLaw::PressureCoefficient {
                coefficient,
                area_m2,
            } => 0.5 * water_density_kg_m3 * coefficient * area_m2 * v_mps * v_mps,
            SlamLaw::Table {
                velocity_mps,
                force_n,
            } => table_force(velocity_mps, force_n, v_mps),
        }
    }

    /// The smallest downward impact velocity (m/s) whose slam force is at least `f_n`:
    /// 0 for f ≤ 0, +∞ when the law never reaches `f_n`.
    pub fn velocity_for_force_mps(&self, f_n: f64, water_density_kg_m3: f64) -> f64 {
        if f_n.is_nan() || f_n <= 0.0 {
            return 0.0;
        }
        match self {
            SlamLaw::PressureCoefficient {
                coefficient,
                area_m2,
            } => {
                let k = 0.5 * water_density_kg_m3 * coefficient * area_m2;
                if k > 0.0 {
                    (f_n / k).sqrt()
                } else {
                    f64::INFINITY
                }
            }
            SlamLaw::Table {
                velocity_mps,
                force_n,
            } => table_velocity(velocity_mps, force_n, f_n),
        }
    }
}

/// Table lookup for v > 0 (see the module notes). Degenerate tables (empty, mismatched) give 0.
fn table_force(vs: &[f64], fs: &[f64], v: f64) -> f64 {
    let n = vs.len().min(fs.len());
    if n == 0 {
        return 0.0;
    }
    let (v_first, f_first) = (vs[0], fs[0]);
    if v <= v_first {
        return if v_first > 0.0 {
            f_first * (v / v_first).powi(2)
        } else {
            f_first
        };
    }
    let (v_last, f_last) = (vs[n - 1], fs[n - 1]);
    if v >= v_last {
        return f_last * (v / v_last).powi(2);
    }
    // vs[i] < v < vs[i+1] for the first i with vs[i+1] > v.
    let i = vs[..n].partition_point(|&x| x <= v).saturating_sub(1);
    let (v0, v1, f0, f1) = (vs[i], vs[i + 1], fs[i], fs[i + 1]);
    f0 + (f1 - f0) * (v - v0) / (v1 - v0)
}

fn table_velocity(vs: &[f64], fs: &[f64], f: f64) -> f64 {
    let n = vs.len().min(fs.len());
    if n == 0 {
        return f64::INFINITY;
    }
    let (v_first, f_first) = (vs[0], fs[0]);
    if f <= f_first {
        return if v_first > 0.0 && f_first > 0.0 {
            v_first * (f / f_first).sqrt()
        } else {
            v_first
        };
    }
    let (v_last, f_last) = (vs[n - 1], fs[n - 1]);
    if f > f_last {
        return if f_last > 0.0 {
            v_last * (f / f_last).sqrt()
        } else {
            f64::INFINITY
        };
    }
    // First row whose force reaches f; f_first < f ≤ fs[j], so j ≥ 1 and fs[j-1] < f.
    let j = fs[..n].partition_point(|&x| x < f);
    let (v0, v1, f0, f1) = (vs[j - 1], vs[j], fs[j - 1], fs[j]);
    v0 + (v1 - v0) * (f - f0) / (f1 - f0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> SlamLaw {
        SlamLaw::Table {
            velocity_mps: vec![1.0, 2.0, 3.0, 4.0],
            force_n: vec![10.0, 40.0, 40.0, 100.0],
        }
    }

    #[test]
    fn pressure_law_and_inverse() {
        let law = SlamLaw::PressureCoefficient {
            coefficient: 4.0,
            area_m2: 12.0,
        };
        let f = law.force_n(3.0, 1025.0);
        assert!((f - 0.5 * 1025.0 * 4.0 * 12.0 * 9.0).abs() < 1e-9 * f);
        assert!((law.velocity_for_force_mps(f, 1025.0) - 3.0).abs() < 1e-12);
        assert_eq!(law.force_n(-1.0, 1025.0), 0.0);
        assert_eq!(law.velocity_for_force_mps(0.0, 1025.0), 0.0);
    }

    #[test]
    fn table_interpolates_extrapolates_and_inverts() {
        let law = table();
        assert!((law.force_n(1.5, 1.0) - 25.0).abs() < 1e-12);
        assert!((law.force_n(2.5, 1.0) - 40.0).abs() < 1e-12);
        assert!((law.force_n(8.0, 1.0) - 400.0).abs() < 1e-9);
        assert!((law.force_n(0.5, 1.0) - 2.5).abs() < 1e-12);
        for v in [0.3, 1.0, 1.7, 3.5, 4.0, 6.0] {
            let f = law.force_n(v, 1.0);
            assert!(
                (law.velocity_for_force_mps(f, 1.0) - v).abs() < 1e-12,
                "v={v}"
            );
        }
        // The flat stretch: force 40 is first reached at v = 2.
        assert!((law.velocity_for_force_mps(40.0, 1.0) - 2.0).abs() < 1e-12);
        let zero = SlamLaw::Table {
            velocity_mps: vec![0.0, 1.0],
            force_n: vec![0.0, 0.0],
        };
        assert_eq!(zero.velocity_for_force_mps(1.0, 1.0), f64::INFINITY);
    }
}
