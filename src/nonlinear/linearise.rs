//! The exact linearisation of the simulation (Carrier, Magnuson & Swift 1978 §II as
//! `crate::nonlinear` builds it) about its own calm-water equilibrium, by central differences
//! of the right-hand side: y' = f(t, y) becomes δy' = J δy + Re{F̂ a e^{iω_e t}}, and the
//! response per unit wave amplitude is X = (iω_e I − J)⁻¹ F̂.
//!
//! Why: the small-amplitude limit of the simulation is this response, not the hand-built
//! linear model of the same craft (`NonlinearModel::linear_rao`). Comparing the two
//! separates a mismatch of the two models (this module against `linear_rao`, no time
//! integration involved) from the amplitude effects and integration error of a finite run
//! (the time-domain first harmonic against this module). Same axes, signs and phase
//! reference as `crate::nonlinear` (complex amplitudes relative to the elevation at the c.g.).

use super::{NonlinearModel, Sea, Wave, ACTIVE, STATE};
use crate::dynamics::Encounter;
use crate::error::{At, Error, Result};
use nalgebra::{SMatrix, SVector};
use num_complex::Complex64;

type Jacobian = SMatrix<Complex64, ACTIVE, ACTIVE>;
type Column = SVector<Complex64, ACTIVE>;

/// The linearisation of one model at one calm-water state.
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// The state it linearises about (the calm-water equilibrium).
    pub state: [f64; STATE],
    /// ∂f/∂y over the active states (z, θ, φ, their rates, m_c).
    jacobian: [[f64; ACTIVE]; ACTIVE],
    /// ∂P/∂y over the active states, Pa per unit state.
    pressure_gradient: [f64; ACTIVE],
}

/// Finite-difference steps per state: small against the natural scales (m, rad, m/s, rad/s,
/// kg) so the central difference's truncation stays near 1e-8 of the slope, large enough for
/// round-off (the contact is smooth, C¹ with a kink in its slope only at ±ε).
fn steps(model: &NonlinearModel) -> [f64; ACTIVE] {
    [1e-6, 1e-7, 1e-7, 1e-6, 1e-7, 1e-7, 1e-9 * model.mass0_kg]
}

impl Linearisation {
    /// The linearisation of `model` about its calm-water equilibrium.
    pub fn at_equilibrium(model: &NonlinearModel) -> Result<Linearisation> {
        let state = model.equilibrium()?;
        let h = steps(model);
        let mut jacobian = [[0.0; ACTIVE]; ACTIVE];
        let mut pressure_gradient = [0.0; ACTIVE];
        for j in 0..ACTIVE {
            let (mut yp, mut ym) = (state, state);
            yp[j] += h[j];
            ym[j] -= h[j];
            let (fp, fm) = (
                rhs(model, &yp, &Wave::CALM, 0.0),
                rhs(model, &ym, &Wave::CALM, 0.0),
            );
            for i in 0..ACTIVE {
                jacobian[i][j] = (fp[i] - fm[i]) / (2.0 * h[j]);
            }
            let pp = model.snapshot(0.0, &yp, &Wave::CALM).pressure_pa;
            let pm = model.snapshot(0.0, &ym, &Wave::CALM).pressure_pa;
            pressure_gradient[j] = (pp - pm) / (2.0 * h[j]);
        }
        Ok(Linearisation {
            state,
            jacobian,
            pressure_gradient,
        })
    }

    /// The roots (1/s) of the linearised calm-water dynamics, the eigenvalues of ∂f/∂y over
    /// the active states, ordered by modulus as `dynamics::Model::eigenvalues` orders its
    /// own: a pair σ ± iω_d per oscillatory mode (damping ratio −σ/|root|), real roots for
    /// the cushion air. Empty if the bounded Schur iteration does not converge.
    pub fn roots(&self) -> Vec<Complex64> {
        let j = SMatrix::<f64, ACTIVE, ACTIVE>::from_fn(|r, c| self.jacobian[r][c]);
        let Some(schur) = nalgebra::linalg::Schur::try_new(j, 1e-15, 10_000) else {
            return Vec::new();
        };
        let mut ev: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
        ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(a.im.total_cmp(&b.im)));
        ev
    }

    /// Response per unit wave amplitude at the c.g. to the regular wave met as `e`:
    /// [heave m/m, pitch rad/m, roll rad/m, cushion pressure Pa/m] (the order of
    /// `NonlinearModel::linear_rao`).
    pub fn rao(&self, model: &NonlinearModel, e: &Encounter) -> Result<[Complex64; 4]> {
        // The wave's forcing is linear in its amplitude: F(t) = Re{F̂ e^{iω_e t}}, so
        // F̂ = F(0) − i F(T/4), each by a central difference in the amplitude.
        let a = 1e-6;
        let quarter = 0.25 * std::f64::consts::TAU / e.omega_e_rad_s;
        let wave = |amp: f64| Wave {
            amplitude_m: amp,
            encounter: *e,
            ramp_s: 0.0,
        };
        let diff = |t: f64| {
            let (fp, fm) = (
                rhs(model, &self.state, &wave(a), t),
                rhs(model, &self.state, &wave(-a), t),
            );
            let pp = model.snapshot(t, &self.state, &wave(a)).pressure_pa;
            let pm = model.snapshot(t, &self.state, &wave(-a)).pressure_pa;
            let mut d = [0.0; ACTIVE + 1];
            for i in 0..ACTIVE {
                d[i] = (fp[i] - fm[i]) / (2.0 * a);
            }
            d[ACTIVE] = (pp - pm) / (2.0 * a);
            d
        };
        let (d0, d1) = (diff(0.0), diff(quarter));
        let force = Column::from_fn(|i, _| Complex64::new(d0[i], -d1[i]));
        let iw = Complex64::new(0.0, e.omega_e_rad_s);
        let z = Jacobian::from_fn(|i, j| {
            let diag = if i == j { iw } else { Complex64::new(0.0, 0.0) };
            diag - self.jacobian[i][j]
        });
        let x = z.lu().solve(&force).ok_or_else(|| Error::Singular {
            task: "linearised simulation",
            system: "equations of motion",
            at: At::Frequency {
                omega_e_rad_s: e.omega_e_rad_s,
            },
        })?;
        let p_wave = Complex64::new(d0[ACTIVE], -d1[ACTIVE]);
        let p = (0..ACTIVE).fold(p_wave, |s, j| s + x[j] * self.pressure_gradient[j]);
        Ok([x[0], x[1], x[2], p])
    }
}

fn rhs<S: Sea>(model: &NonlinearModel, y: &[f64; STATE], sea: &S, t: f64) -> [f64; STATE] {
    let mut out = [0.0; STATE];
    model.rhs(t, y, sea, &mut out);
    out
}
