//! The 4×4 complex solve of the equations of motion Z(ω_e) X = D (docs/DESIGN.md §4), once
//! per component in the seaway kernel.
//!
//! Gaussian elimination with partial pivoting on a stack array, unrolled by the compiler
//! (every loop bound is the constant 4). It performs the operations of nalgebra's
//! `Matrix4::lu().solve()` in the same order — the pivot is the first largest |re| + |im|
//! of the column, the multipliers are the column times 1/pivot, the updates are
//! z_rk + (−z_ik) m_r, the forward and back substitutions go column by column — so the
//! results are the same to the bit wherever they are non-zero (nalgebra's generic `axpy`
//! also multiplies by one, which can only change the sign of a zero). What it saves is the
//! generic code: views, strides and permutation bookkeeping, ~1 400 instructions per solve.
//!
//! Conventions: row-major, `z[row][column]`; `None` when a pivot is exactly zero (a
//! singular matrix), as nalgebra's solve returns `None`.

use num_complex::Complex64;

/// |re| + |im|, nalgebra's pivot measure for complex entries.
fn norm1(c: Complex64) -> f64 {
    c.re.abs() + c.im.abs()
}

/// One elimination step on column `I` (a constant, so every loop below unrolls).
#[inline(always)]
fn eliminate<const I: usize>(z: &mut [[Complex64; 4]; 4], d: &mut [Complex64; 4]) {
    // The first entry of largest |re| + |im| on or below the diagonal.
    let mut piv = I;
    let mut best = norm1(z[I][I]);
    for (r, row) in z.iter().enumerate().skip(I + 1) {
        let v = norm1(row[I]);
        if v > best {
            best = v;
            piv = r;
        }
    }
    let diag = z[piv][I];
    if diag.re == 0.0 && diag.im == 0.0 {
        // A zero column below the diagonal: nothing to eliminate; the back substitution
        // then meets the zero pivot and reports the matrix singular.
        return;
    }
    if piv != I {
        z.swap(I, piv);
        // The right-hand side takes the same transpositions in the same order.
        d.swap(I, piv);
    }
    let inv = Complex64::new(1.0, 0.0) / diag;
    let pivot_row = z[I];
    for row in &mut z[I + 1..] {
        let m = row[I] * inv;
        row[I] = m;
        for (x, p) in row[I + 1..].iter_mut().zip(&pivot_row[I + 1..]) {
            *x += -p * m;
        }
    }
}

/// Solves z x = d by Gaussian elimination with partial pivoting; `None` if singular.
pub fn solve4(mut z: [[Complex64; 4]; 4], mut d: [Complex64; 4]) -> Option<[Complex64; 4]> {
    eliminate::<0>(&mut z, &mut d);
    eliminate::<1>(&mut z, &mut d);
    eliminate::<2>(&mut z, &mut d);
    // The last column has no entry below the diagonal: only its zero test remains, below.
    // Forward substitution with the unit lower triangle (the multipliers).
    for i in 0..3 {
        let c = d[i];
        for (x, row) in d[i + 1..].iter_mut().zip(&z[i + 1..]) {
            *x += -c * row[i];
        }
    }
    // Back substitution with the upper triangle.
    for i in (0..4).rev() {
        let diag = z[i][i];
        if diag.re == 0.0 && diag.im == 0.0 {
            return None;
        }
        let c = d[i] / diag;
        d[i] = c;
        for (x, row) in d[..i].iter_mut().zip(&z[..i]) {
            *x += -c * row[i];
        }
    }
    Some(d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    /// A small deterministic generator (SplitMix64), so the test needs no crate.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }
        fn complex(&mut self) -> Complex64 {
            Complex64::new(self.next(), self.next())
        }
    }

    fn nalgebra_solve(z: &[[Complex64; 4]; 4], d: &[Complex64; 4]) -> Option<[Complex64; 4]> {
        let m = Matrix4::from_fn(|i, j| z[i][j]);
        let x = m.lu().solve(&Vector4::from_column_slice(d))?;
        Some([x[0], x[1], x[2], x[3]])
    }

    /// |z x − d| / (|z| |x|), max norms: the backward error, O(ε) for a stable solve.
    fn relative_residual(z: &[[Complex64; 4]; 4], x: &[Complex64; 4], d: &[Complex64; 4]) -> f64 {
        let mut r: f64 = 0.0;
        let mut zn: f64 = 0.0;
        for i in 0..4 {
            let mut s = -d[i];
            for j in 0..4 {
                s += z[i][j] * x[j];
                zn = zn.max(z[i][j].norm());
            }
            r = r.max(s.norm());
        }
        let xn = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
        r / (zn * xn)
    }

    /// Random matrices, well conditioned and graded over up to 16 decades (rows and columns
    /// scaled as the equations of motion mix N, N·m and kg/s rows): the same bits as
    /// nalgebra's LU wherever non-zero, and a backward error of a few ε.
    #[test]
    fn random_systems_match_nalgebra_lu_to_the_bit() {
        let mut rng = Rng(12);
        let mut worst: f64 = 0.0;
        for case in 0..2000 {
            let decades = (case % 5) as f64 * 4.0;
            let row: [f64; 4] = std::array::from_fn(|_| 10f64.powf(decades * rng.next()));
            let col: [f64; 4] = std::array::from_fn(|_| 10f64.powf(decades * rng.next()));
            let z: [[Complex64; 4]; 4] =
                std::array::from_fn(|i| std::array::from_fn(|j| rng.complex() * row[i] * col[j]));
            let d: [Complex64; 4] = std::array::from_fn(|_| rng.complex());
            let ours = solve4(z, d).expect("regular");
            let theirs = nalgebra_solve(&z, &d).expect("regular");
            for (a, b) in ours.iter().zip(&theirs) {
                assert!(
                    (a.re == b.re || a.re == 0.0) && (a.im == b.im || a.im == 0.0),
                    "case {case}: {ours:?} against {theirs:?}"
                );
            }
            worst = worst.max(relative_residual(&z, &ours, &d));
        }
        assert!(worst < 1e-14, "backward error {worst:e}");
    }

    /// Nearly singular matrices (a row the sum of two others plus 1e-12): still nalgebra's
    /// bits, and a small backward error although the solution is large.
    #[test]
    fn ill_conditioned_systems_match_nalgebra_lu() {
        let mut rng = Rng(7);
        for case in 0..500 {
            let mut z: [[Complex64; 4]; 4] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.complex()));
            let eps = 1e-12 * rng.complex();
            let [r0, r1, _, _] = z;
            z[3] = std::array::from_fn(|j| {
                r0[j] + r1[j] + if j == case % 4 { eps } else { 0.0.into() }
            });
            let d: [Complex64; 4] = std::array::from_fn(|_| rng.complex());
            let ours = solve4(z, d).expect("regular");
            let theirs = nalgebra_solve(&z, &d).expect("regular");
            for (a, b) in ours.iter().zip(&theirs) {
                assert!(
                    (a.re == b.re || a.re == 0.0) && (a.im == b.im || a.im == 0.0),
                    "case {case}: {ours:?} against {theirs:?}"
                );
            }
            assert!(relative_residual(&z, &ours, &d) < 1e-14);
        }
    }

    /// A singular matrix (a zero column) is refused, as nalgebra refuses it.
    #[test]
    fn a_singular_matrix_gives_none() {
        let c = |r: f64| Complex64::new(r, 0.0);
        let mut z = [[c(0.0); 4]; 4];
        for (i, row) in z.iter_mut().enumerate() {
            row[0] = c(1.0 + i as f64);
            row[1] = c(2.0 - 3.0 * i as f64);
            row[3] = c(1.0 + (i * i) as f64);
        }
        let d = [c(1.0); 4];
        assert!(nalgebra_solve(&z, &d).is_none());
        assert!(solve4(z, d).is_none());
        assert!(solve4([[c(0.0); 4]; 4], d).is_none());
    }
    /// The AALC's own equations of motion, both weights, on and off cushion, encounter
    /// frequencies from following to head seas: nalgebra's bits and a backward error of
    /// a few tens of ε at most (GEPP on 4×4: growth factor ≤ 8).
    #[test]
    fn the_models_own_matrices_match_nalgebra_lu() {
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        for weight in 0..craft.conditions.len() {
            for on_cushion in [true, false] {
                let mut cfg = craft.configuration(weight);
                cfg.on_cushion = on_cushion;
                let model = crate::dynamics::Model::new(&cfg);
                for k in 0..400 {
                    let we = -4.0 + 12.0 * k as f64 / 399.0;
                    let zm = model.impedance(we);
                    let z = std::array::from_fn(|i| std::array::from_fn(|j| zm[(i, j)]));
                    let d: [Complex64; 4] =
                        std::array::from_fn(|i| Complex64::new(1.0 + i as f64, we));
                    let ours = solve4(z, d).expect("regular");
                    let theirs = nalgebra_solve(&z, &d).expect("regular");
                    for (a, b) in ours.iter().zip(&theirs) {
                        assert!(
                            (a.re == b.re || a.re == 0.0) && (a.im == b.im || a.im == 0.0),
                            "ω_e {we}: {ours:?} against {theirs:?}"
                        );
                    }
                    assert!(relative_residual(&z, &ours, &d) < 1e-14);
                }
            }
        }
    }
}
