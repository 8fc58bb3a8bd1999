//! Hull-borne strip theory with forward speed: heave, pitch and roll of the floating hull from
//! 2-D section coefficients, and the sectional loads from the same strip forces.
//!
//! Source: Salvesen, Tuck & Faltinsen (1970), the sectional ("strip") form of their Eqs.
//! 17–22 and 31–36 (radiation with the U/ω_e terms, the transom terms of their §5) and of
//! their wave-load section (the sectional force as the operator −(iω_e − U ∂/∂x) acting on the
//! section's momentum); docs/hull-borne.md; conventions docs/conventions.md.
//!
//! Conventions: c.g. axes (x forward, y starboard, z down); θ bow up, φ starboard down;
//! time factor e^{iω_e t} with ω_e signed (the 2-D coefficients are evaluated at |ω_e|, the
//! formulas use the signed value, as the cushion model does); complex amplitudes per unit
//! wave amplitude, phase relative to the surface elevation at the c.g.
//!
//! The radiation force per unit length on a section whose centreline point moves down by
//! w(x) = z − xθ + y_cl φ is f₃ = −c₃₃ w − (iω_e − U ∂/∂x)[m̃₃₃ (iω_e − U ∂/∂x) w], with the
//! complex added mass m̃ = a − i b/ω_e and c₃₃ = ρ g B (D/Dt = iω_e − U ∂/∂x in the hull's
//! frame, the water passing aft at U). Roll likewise with m̃₄₄ about the axis through the
//! c.g. (a₄₄ + 2 z_G a₂₄ + z_G² a₂₂, z_G the c.g. depth below the waterline: roll about G
//! with G held in sway) and c₄₄ = ρ g (B³/12 + S (KB − KG)). The hull is cut into strips
//! of constant section; within a strip the force is linear in x (integrated exactly); where
//! m̃ steps between strips ∂(m̃ V)/∂x leaves a point force U Δm̃ V. The step to zero at the
//! bow is kept and the step up from zero at the stern is not: that is the integral of the
//! operator from the transom to the bow, whose end value −U m̃_A V_A is Salvesen, Tuck &
//! Faltinsen's transom term (flow leaving the transom clean; at a fine bow m̃ → 0).
//!
//! The wave acts through the sectional Froude–Krylov + diffraction force of the 2-D solution
//! (distributed), and at the steps of m̃ through the water's vertical velocity iω η e^{−kT}
//! in the relative velocity (the relative-motion form of the diffraction's U ∂/∂x term:
//! with it the step forces vanish when the hull follows the wave, the quasi-steady limit of
//! a following sea at ω_e → 0).
//!
//! Subset, on purpose: sway and yaw are not degrees of freedom (roll is about the c.g. axis
//! with the c.g. held in sway; their coupling into roll, the a₂₄ transfer above, is kept as a
//! section property); the distributed forward-speed correction of the diffraction force is
//! not applied beyond the steps (the sectional exciting force is the zero-speed form at the
//! encounter frequency); the roll steps carry the hull's roll velocity only; viscous roll
//! damping is not added. At zero speed every U term vanishes.
//!
//! Every strip's distributed force (resultant F, first moment about the strip centre, roll
//! moment R) is carried to the one load integrator (`loads`) as point forces placed to have
//! exactly that resultant and those moments (two stations at the strip's Gauss points, each
//! split across the beam at y_cl ± B/4). The equations of motion are the sums of those same
//! point forces and the rigid-body inertia, so the free-end values of the sectional loads
//! vanish to round-off, as for the cushion model; at the strip ends (the mission's
//! stations) the longitudinal shear, bending and torsion are those of the continuous strip
//! forces. Strip theory gives no transverse distribution: the transverse shear and bending
//! across the hull are those of the two-point split (a bottom pressure uniform across each
//! half-beam), an approximation.

pub mod database;
mod moments;
mod sections;

pub use moments::{converged_strip_moments, strip_moments};

pub use sections::{
    BoxSections, HullSections, SectionHydrodynamics, SectionResponse, PANELS_PER_HALF,
    TABLE_POINTS, TABLE_RANGE_RPS,
};

use crate::craft::hull::HullSection;
use crate::craft::{Configuration, Craft};
use crate::dynamics::integrals::{f0, first_moment, WaveIntegrals};
use crate::dynamics::{Encounter, Motion};
use crate::error::{At, Error, Result};
use crate::loads::{add_rigid_inertia, LoadField, PointForce};
use nalgebra::{Matrix3, Vector3};
use num_complex::Complex64;

/// The section coefficients of a model's hull sections: the 2-D close-fit solutions of
/// `hydro` (see [`HullSections`]).
pub fn hull_sections(model: &StripModel) -> Result<Box<dyn SectionHydrodynamics>> {
    Ok(Box::new(HullSections::new(model)?))
}

/// Strips along the hull: the mission's default 41 stations over a hull spanning the cushion
/// fall on strip ends.
pub const DEFAULT_STRIPS: usize = 40;

/// One strip of constant section, c.g. axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strip {
    /// Longitudinal position of the strip's aft end, m, forward of the c.g. (x forward).
    pub x_aft_m: f64,
    /// Longitudinal position of the strip's forward end, m, forward of the c.g. (x forward).
    pub x_fwd_m: f64,
    /// The section at the strip's centre, at the weight condition's draft.
    pub section: HullSection,
    /// Depth of the c.g. below the waterline at this section, T − KG (negative above it).
    pub cg_depth_m: f64,
}

impl Strip {
    /// The strip's length along x, m.
    pub fn length_m(&self) -> f64 {
        self.x_fwd_m - self.x_aft_m
    }
    /// The x of the strip's centre, m forward of the c.g.
    pub fn centre_m(&self) -> f64 {
        0.5 * (self.x_aft_m + self.x_fwd_m)
    }
}

/// The strip-theory model of one weight condition at one speed.
#[derive(Debug, Clone)]
pub struct StripModel {
    /// The hull-borne configuration (mass distribution, c.g. axes; no cushion).
    pub cfg: Configuration,
    /// The strips from aft to forward, covering the hull's length.
    pub strips: Vec<Strip>,
    /// The hull centreline in c.g. axes.
    pub centreline_y_m: f64,
    /// Forward speed U, m/s (the water passes aft at U in the hull's frame).
    pub speed_mps: f64,
    /// Height of the c.g. above the keel, KG, m.
    pub kg_m: f64,
}

/// A solved frequency: the motion and the strip forces (downward point forces, c.g. axes)
/// that, with the rigid-body inertia, are the hull-borne load field.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct StripSolution {
    /// The hull's heave, pitch and roll response at this frequency, per unit wave amplitude.
    pub motion: Motion,
    /// The strips' hydrodynamic forces as downward point forces in c.g. axes, per unit wave
    /// amplitude.
    pub forces: Vec<PointForce>,
}

/// Emits a vertical force F and roll moment R (about the c.g. axis, of the centreline point)
/// at x as two point forces at y_cl ± B/4, per basis column.
fn emit(out: &mut Basis, yc: f64, x: f64, half: f64, f: [Complex64; 4], r: [Complex64; 4]) {
    for side in [-1.0, 1.0] {
        out.at.push((x, yc + side * half));
        out.forces.push(std::array::from_fn(|j| {
            0.5 * f[j] + side * r[j] / (2.0 * half)
        }));
    }
}

/// The resultants (ψ = 1, −x, y) of a basis' columns: motion columns K, wave column q.
fn resultants(b: &Basis) -> (Matrix3<Complex64>, Vector3<Complex64>) {
    let mut k = Matrix3::<Complex64>::zeros();
    let mut q = Vector3::<Complex64>::zeros();
    for (f, &(x, y)) in b.forces.iter().zip(&b.at) {
        let p = [1.0, -x, y];
        for i in 0..3 {
            for j in 0..3 {
                k[(i, j)] += f[j] * p[i];
            }
            q[i] += f[3] * p[i];
        }
    }
    (k, q)
}

/// Forces on the hull from the strips: for each strip and each motion basis, point forces.
struct Basis {
    /// [z, θ, φ, wave] per point.
    forces: Vec<[Complex64; 4]>,
    at: Vec<(f64, f64)>,
}

impl StripModel {
    /// The model of weight condition `condition` at `speed_mps`, `n_strips` strips over the
    /// hull's length. Needs the craft's `hull:` section.
    pub fn new(craft: &Craft, condition: usize, speed_mps: f64, n_strips: usize) -> Result<Self> {
        let hull = craft.hull.as_ref().ok_or_else(|| Error::MissingSection {
            craft: craft.name.clone(),
            section: "hull:",
            need: " section; strip theory needs the hull sections (docs/input-format.md \"hull\")",
        })?;
        if n_strips == 0 {
            return Err(Error::Argument {
                argument: "n_strips",
                message: "strip theory needs at least one strip".into(),
            });
        }
        let cfg = craft.floating_configuration(condition, 0.0);
        let (x0, x1) = hull.extent_m();
        let mass = craft.total_mass_kg(condition);
        let reference = craft.total_mass_kg(hull.reference_condition);
        let rho = craft.water_density_kg_m3;
        let strips = (0..n_strips)
            .map(|i| {
                // The ends exactly: a bow step at the planform's edge must count there.
                let at = |j: usize| match j {
                    0 => x0,
                    j if j == n_strips => x1,
                    j => x0 + (x1 - x0) * j as f64 / n_strips as f64,
                };
                let (a, b) = (at(i), at(i + 1));
                let section = hull.section_at(0.5 * (a + b), mass, reference, rho);
                Strip {
                    x_aft_m: a - cfg.cg_from_aft_m,
                    x_fwd_m: b - cfg.cg_from_aft_m,
                    cg_depth_m: section.draft_m - hull.kg_m,
                    section,
                }
            })
            .collect();
        Ok(StripModel {
            centreline_y_m: -cfg.cg_y_m,
            cfg,
            strips,
            speed_mps,
            kg_m: hull.kg_m,
        })
    }

    /// Hydrostatic roll restoring per unit length about the c.g. axis (of the centreline
    /// point), ρ g (B³/12 + S (KB − KG)), N·m/m per rad.
    pub fn roll_restoring_nm_per_m(&self, s: &Strip) -> f64 {
        let rg = self.cfg.water_density_kg_m3 * self.cfg.gravity_mps2;
        let sec = &s.section;
        rg * (sec.beam_m.powi(3) / 12.0 + sec.area_m2() * (sec.kb_m() - self.kg_m))
    }

    /// The strip forces of every motion basis (unit heave, pitch, roll) and of the wave.
    fn basis(&self, e: &Encounter, hydro: &dyn SectionHydrodynamics) -> Result<Basis> {
        let we = e.omega_e_rad_s;
        let u = self.speed_mps;
        let g = self.cfg.gravity_mps2;
        let rg = self.cfg.water_density_kg_m3 * g;
        let k = e.kx_rad_per_m.hypot(e.ky_rad_per_m);
        let omega = (g * k).sqrt();
        let yc = self.centreline_y_m;
        let iwe = Complex64::new(0.0, we);
        let n = self.strips.len();
        let mut out = Basis {
            forces: Vec::with_capacity(6 * n),
            at: Vec::with_capacity(6 * n),
        };
        let mut emit = |x: f64, half: f64, f: [Complex64; 4], r: [Complex64; 4]| {
            emit(&mut out, yc, x, half, f, r)
        };
        let zero = Complex64::new(0.0, 0.0);
        // Complex added mass m̃ of the previous strip (heave, roll) for the steps.
        let mut prev: Option<(Complex64, Complex64)> = None;
        for (i, s) in self.strips.iter().enumerate() {
            let r = hydro.solve(i, s, e, omega)?;
            let rad = r.radiation;
            let zg = s.cg_depth_m;
            let m33 = Complex64::new(rad.a33_kg_per_m, -rad.b33_kg_per_m_s / we);
            let a44 = rad.a44_kg_m + 2.0 * zg * rad.a24_kg + zg * zg * rad.a22_kg_per_m;
            let b44 =
                rad.b44_kg_m_per_s + 2.0 * zg * rad.b24_kg_per_s + zg * zg * rad.b22_kg_per_m_s;
            let m44 = Complex64::new(a44, -b44 / we);
            let c33 = rg * s.section.beam_m;
            let c44 = self.roll_restoring_nm_per_m(s);
            let (xa, xf, c, h) = (s.x_aft_m, s.x_fwd_m, s.centre_m(), s.length_m());
            let half = 0.25 * s.section.beam_m;
            // Heave force per length f₃(x) = α + β (x − c) for each basis:
            // w = z − xθ + y_c φ, V = iω_e w + Uθ, f₃ = −c₃₃ w − iω_e m̃ V − U m̃ iω_e θ.
            let w_at_c = [
                Complex64::from(1.0),
                Complex64::from(-c),
                Complex64::from(yc),
            ];
            let v_at_c =
                |j: usize| iwe * w_at_c[j] + if j == 1 { Complex64::from(u) } else { zero };
            let alpha: [Complex64; 3] = std::array::from_fn(|j| {
                let pitch_term = if j == 1 { -u * m33 * iwe } else { zero };
                -c33 * w_at_c[j] - iwe * m33 * v_at_c(j) + pitch_term
            });
            // ∂f₃/∂x = (c₃₃ − ω_e² m̃) θ.
            let beta = [zero, c33 - we * we * m33, zero];
            // Roll moment per length: −c₄₄ φ − iω_e m̃₄₄ iω_e φ.
            let roll = [zero, zero, -c44 + we * we * m44];
            // The wave: sectional force relative to the wave at (x, y_c), integrated over
            // the strip with the phase e^{−i(k_x x + k_y y_c)}.
            let [e2, e3, e4] = r.excitation;
            let e4g = e4 + zg * e2;
            let py = Complex64::from_polar(1.0, -e.ky_rad_per_m * yc);
            let x0 = f0(e.kx_rad_per_m, xa, xf);
            let x1 = first_moment(e.kx_rad_per_m, xa, xf) - x0 * c;
            // Resultant, first moment about the centre, roll moment.
            let mut fr = [zero; 4];
            let mut mo = [zero; 4];
            let mut ro = [zero; 4];
            for j in 0..3 {
                fr[j] = alpha[j] * h;
                mo[j] = beta[j] * h * h * h / 12.0;
                ro[j] = roll[j] * h;
            }
            fr[3] = e3 * py * x0;
            mo[3] = e3 * py * x1;
            ro[3] = e4g * py * x0;
            // Gauss points: two stations carrying F/2 ± M_c/(2d).
            let d = h / (2.0 * 3f64.sqrt());
            for side in [-1.0, 1.0] {
                let f: [Complex64; 4] =
                    std::array::from_fn(|j| 0.5 * fr[j] + side * mo[j] / (2.0 * d));
                let rr: [Complex64; 4] = ro.map(|v| 0.5 * v);
                emit(c + side * d, half, f, rr);
            }
            // The step of m̃ at the strip's aft end (none at the transom, i = 0).
            // The water's vertical velocity at the step, in the relative-motion sense of the
            // exciting force: iω η e^{−kT} (T this strip's draft).
            let water = |x: f64| {
                Complex64::new(0.0, omega)
                    * (-k * s.section.draft_m).exp()
                    * Complex64::from_polar(1.0, -(e.kx_rad_per_m * x + e.ky_rad_per_m * yc))
            };
            if u != 0.0 {
                if let Some((p33, p44)) = prev {
                    let d = (m33 - p33, m44 - p44);
                    self.step(xa, half, d, iwe, water(xa), &mut emit);
                }
                if i + 1 == n {
                    self.step(xf, half, (-m33, -m44), iwe, water(xf), &mut emit);
                }
            }
            prev = Some((m33, m44));
        }
        Ok(out)
    }

    /// The point force U Δm̃₃₃ V_r and moment U Δm̃₄₄ iω_e φ at a step of m̃ at x, V_r the
    /// relative vertical velocity of hull and water, (iω_e − U ∂/∂x) w + iω η e^{−kT}: with
    /// the water term the step force vanishes when the hull follows the wave (a following
    /// sea at ω_e → 0), as the distributed force does.
    fn step(
        &self,
        x: f64,
        half: f64,
        (d33, d44): (Complex64, Complex64),
        iwe: Complex64,
        water: Complex64,
        emit: &mut impl FnMut(f64, f64, [Complex64; 4], [Complex64; 4]),
    ) {
        let u = self.speed_mps;
        let yc = self.centreline_y_m;
        let zero = Complex64::new(0.0, 0.0);
        let v = [iwe, -iwe * x + u, iwe * yc, water];
        let f: [Complex64; 4] = std::array::from_fn(|j| u * d33 * v[j]);
        let r = [zero, zero, u * d44 * iwe, zero];
        emit(x, half, f, r);
    }

    /// Refuses ω_e ≈ 0 (and NaN), where the 2-D coefficients have no solution.
    fn check_frequency(&self, we: f64) -> Result<()> {
        let scale = (self.cfg.gravity_mps2 / self.cfg.length_m()).sqrt();
        // NaN refused too.
        if we.abs().is_nan() || we.abs() <= 1e-6 * scale {
            return Err(Error::Argument {
                argument: "omega_e_rad_s",
                message: format!(
                    "strip theory has no solution at ω_e = {we:.3e} rad/s (the 2-D coefficients at zero frequency)"
                ),
            });
        }
        Ok(())
    }

    /// The strip forces' resultants (heave force, pitch and roll moment about the c.g.,
    /// ψ = 1, −x, y) per unit motion, K, and of the wave, q: the strip equations of motion
    /// are (K + ω_e² M) x = −q.
    pub fn strip_matrices(
        &self,
        e: &Encounter,
        hydro: &dyn SectionHydrodynamics,
    ) -> Result<(Matrix3<Complex64>, Vector3<Complex64>)> {
        self.check_frequency(e.omega_e_rad_s)?;
        let b = self.basis(e, hydro)?;
        Ok(resultants(&b))
    }

    /// Solves one wave component: the motion and the strip forces.
    pub fn solve(&self, e: Encounter, hydro: &dyn SectionHydrodynamics) -> Result<StripSolution> {
        let we = e.omega_e_rad_s;
        self.check_frequency(we)?;
        let b = self.basis(&e, hydro)?;
        let (k, q) = resultants(&b);
        let m = &self.cfg.mass_matrix;
        let z = Matrix3::from_fn(|i, j| k[(i, j)] + we * we * m[i][j]);
        let x = z.lu().solve(&(-q)).ok_or_else(|| Error::Singular {
            task: "strip theory",
            system: "equations of motion",
            at: At::Frequency { omega_e_rad_s: we },
        })?;
        if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(Error::NonFinite {
                task: "strip theory",
                quantity: "motion",
                at: At::Frequency { omega_e_rad_s: we },
                hint: "",
            });
        }
        Ok(self.solution(e, &b, [x[0], x[1], x[2]]))
    }

    /// The strip forces of a motion `x` (heave, pitch, roll per unit wave amplitude) that
    /// comes from elsewhere — a panel code's database (`database`) — at the encounter `e`:
    /// strip theory's distributed forces driven by `x`, plus a correction that restores the
    /// equations of motion. Those forces and the rigid-body inertia of `x` miss balance by
    /// the difference between the database's hydrodynamic force and moments and the strips'
    /// (3-D and sway–yaw effects); that difference r is laid on the hull as a waterplane
    /// pressure p = B(x)(c₀ + c₁ x) per unit length plus a roll moment c₂ B³/12 per unit
    /// length (the shape of the hydrostatic restoring of a rigid motion), with c solved so its
    /// resultants are −r: the sectional loads then close at the free ends to round-off. For a
    /// motion that satisfies the strip equations, r = 0 and the forces are [`Self::solve`]'s.
    pub fn solve_with_motion(
        &self,
        e: Encounter,
        hydro: &dyn SectionHydrodynamics,
        x: [Complex64; 3],
    ) -> Result<StripSolution> {
        let we = e.omega_e_rad_s;
        self.check_frequency(we)?;
        let b = self.basis(&e, hydro)?;
        let mut s = self.solution(e, &b, x);
        let m = &self.cfg.mass_matrix;
        let mut r = Vector3::<Complex64>::zeros();
        for p in &s.forces {
            let psi = [1.0, -p.x_m, p.y_m];
            for i in 0..3 {
                r[i] += p.force_n * psi[i];
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                r[i] += we * we * m[i][j] * x[j];
            }
        }
        let wp = self.waterplane_basis();
        let (k, _) = resultants(&wp);
        let c = k.lu().solve(&(-r)).ok_or(Error::Singular {
            task: "database route",
            system: "waterplane correction",
            at: At::Frequency { omega_e_rad_s: we },
        })?;
        s.forces.extend(
            wp.forces
                .iter()
                .zip(&wp.at)
                .map(|(f, &(x_m, y_m))| PointForce {
                    force_n: f[0] * c[0] + f[1] * c[1] + f[2] * c[2],
                    x_m,
                    y_m,
                }),
        );
        Ok(s)
    }

    /// Unit waterplane loads per strip as point forces (columns: pressure B(x), pressure
    /// B(x)·x, roll moment B³/12 per unit length), placed as the strip forces are.
    fn waterplane_basis(&self) -> Basis {
        let yc = self.centreline_y_m;
        let zero = Complex64::new(0.0, 0.0);
        let mut out = Basis {
            forces: Vec::with_capacity(4 * self.strips.len()),
            at: Vec::with_capacity(4 * self.strips.len()),
        };
        for s in &self.strips {
            let (c, h, bm) = (s.centre_m(), s.length_m(), s.section.beam_m);
            let half = 0.25 * bm;
            let fr = [bm * h, bm * h * c, 0.0].map(Complex64::from);
            let mo = [0.0, bm * h * h * h / 12.0, 0.0].map(Complex64::from);
            let ro = Complex64::from(bm.powi(3) / 12.0 * h);
            let d = h / (2.0 * 3f64.sqrt());
            for side in [-1.0, 1.0] {
                let f = [0, 1, 2, 3].map(|j| {
                    if j < 3 {
                        0.5 * fr[j] + side * mo[j] / (2.0 * d)
                    } else {
                        zero
                    }
                });
                let r = [zero, zero, 0.5 * ro, zero];
                emit(&mut out, yc, c + side * d, half, f, r);
            }
        }
        out
    }

    /// The solution of motion `x`: the point forces of every basis times the motion, plus
    /// the wave's.
    fn solution(&self, e: Encounter, b: &Basis, x: [Complex64; 3]) -> StripSolution {
        let forces = b
            .forces
            .iter()
            .zip(&b.at)
            .map(|(f, &(x_m, y_m))| PointForce {
                force_n: f[0] * x[0] + f[1] * x[1] + f[2] * x[2] + f[3],
                x_m,
                y_m,
            })
            .collect();
        let pf = &self.cfg.planform;
        let mut integrals = WaveIntegrals::new(
            e.kx_rad_per_m,
            e.ky_rad_per_m,
            (pf.x_aft_m, pf.x_fwd_m),
            (pf.y_port_m, pf.y_stbd_m),
        );
        integrals.attenuation = 1.0;
        let zero = Complex64::new(0.0, 0.0);
        StripSolution {
            motion: Motion {
                encounter: e,
                heave: x[0],
                pitch: x[1],
                roll: x[2],
                air_mass: zero,
                pressure: zero,
                integrals,
            },
            forces,
        }
    }

    /// The hull-borne load field of a solution: the strip forces and the rigid-body inertia
    /// of the mass distribution.
    pub fn load_field(&self, s: &StripSolution) -> LoadField {
        let mut field = LoadField::default();
        self.load_field_into(s, &mut field);
        field
    }

    /// [`StripModel::load_field`] into `field` (its vectors reused).
    pub fn load_field_into(&self, s: &StripSolution, field: &mut LoadField) {
        field.clear();
        field.points.extend_from_slice(&s.forces);
        field.gross_n = s.forces.iter().map(|p| p.force_n.norm()).sum();
        let we = s.motion.encounter.omega_e_rad_s;
        let x = [s.motion.heave, s.motion.pitch, s.motion.roll];
        add_rigid_inertia(field, &self.cfg, x.map(|v| -v * we * we));
    }
}
