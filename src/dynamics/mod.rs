//! The linear heave–pitch–roll–cushion-flow model of an ACV in waves or over terrain.
//!
//! Source: Lavis, Bartholomew & Jones 1972 Eqs. 1–15 and A1–A23, restated in
//! docs/DESIGN.md §4: `[−ω_e² A + iω_e B + C] X = D`, X = [z, θ, φ, m_B] per unit surface
//! amplitude η0, with the pressure perturbation of Eq. A18. The rigid-body blocks are built
//! in general form from the shape functions ψ = (1, −x, y) of w = z − xθ + yφ, so an
//! asymmetric craft (c.g. off the centreline, product of inertia) is handled; for a
//! symmetric craft they reduce to the seed's Eqs. 2–4 and 10 term by term.
//!
//! Conventions: c.g. axes x forward, y starboard, z down; θ bow up, φ starboard down;
//! surface elevation η up, η = Re{η0 e^{i(ω_e t − k_x x − k_y y)}}; ω_e is signed. Spring
//! compression under the hull is w + η. Complex amplitudes are per unit η0 with the
//! phase relative to the surface elevation at the c.g.

mod calibrate;
pub mod coefficients;
pub mod integrals;
mod solve4;
pub mod step;
pub mod trig;
pub mod vary;

use crate::craft::{Bedspring, Configuration, Craft, SkirtDamping};
use crate::error::{At, Error, Result};
pub use calibrate::{calibrate, match_roll_mode, read_craft, read_craft_with_warnings};
use integrals::WaveIntegrals;
use nalgebra::{Matrix4, SMatrix, Vector4};
use num_complex::Complex64;

/// One surface component as the moving craft meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Encounter {
    /// Wavenumber component along the craft's x axis (forward), rad/m.
    pub kx_rad_per_m: f64,
    /// Wavenumber component along the craft's y axis (starboard), rad/m.
    pub ky_rad_per_m: f64,
    /// Signed encounter frequency, rad/s.
    pub omega_e_rad_s: f64,
}

impl Encounter {
    /// A deep-water wave of absolute frequency ω met at speed U and heading χ (180° head
    /// seas): k = ω²/g, (k_x, k_y) = k (cos χ, sin χ), ω_e = ω − k U cos χ (signed; negative
    /// when a following sea overtakes the craft from ahead of its crest).
    pub fn deep_water(omega_rad_s: f64, speed_mps: f64, heading_rad: f64) -> Encounter {
        let k = omega_rad_s * omega_rad_s / crate::units::G_STANDARD_MPS2;
        Encounter {
            kx_rad_per_m: k * heading_rad.cos(),
            ky_rad_per_m: k * heading_rad.sin(),
            omega_e_rad_s: omega_rad_s - k * speed_mps * heading_rad.cos(),
        }
    }
}

/// The solved motion per unit surface amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// The surface component the motion answers.
    pub encounter: Encounter,
    /// Heave z (m/m, down positive).
    pub heave: Complex64,
    /// Pitch θ (rad/m, bow up).
    pub pitch: Complex64,
    /// Roll φ (rad/m, starboard down).
    pub roll: Complex64,
    /// Cushion air mass perturbation m_B (kg/m).
    pub air_mass: Complex64,
    /// Cushion pressure perturbation P_B (Pa/m), Lavis, Bartholomew & Jones (1972) Eq. A18.
    pub pressure: Complex64,
    /// The planform integrals of the component's surface elevation (for the loads).
    pub integrals: WaveIntegrals,
}

impl Motion {
    /// Downward hull displacement at (x, y) in c.g. axes, w = z − xθ + yφ.
    pub fn displacement(&self, x_m: f64, y_m: f64) -> Complex64 {
        self.heave - self.pitch * x_m + self.roll * y_m
    }
    /// Downward velocity at (x, y): iω_e w.
    pub fn velocity(&self, x_m: f64, y_m: f64) -> Complex64 {
        self.displacement(x_m, y_m) * Complex64::new(0.0, self.encounter.omega_e_rad_s)
    }
    /// Downward acceleration at (x, y): −ω_e² w.
    pub fn acceleration(&self, x_m: f64, y_m: f64) -> Complex64 {
        let we = self.encounter.omega_e_rad_s;
        -self.displacement(x_m, y_m) * we * we
    }
    /// Surface elevation at (x, y) per unit η0, averaged over a footprint l × b centred there.
    pub fn surface(&self, x_m: f64, y_m: f64, footprint: (f64, f64)) -> Complex64 {
        let e = &self.encounter;
        let (kx, ky) = (e.kx_rad_per_m, e.ky_rad_per_m);
        footprint_surface(
            Complex64::from_polar(1.0, -(kx * x_m + ky * y_m)),
            kx,
            ky,
            footprint,
        )
    }
    /// Relative submergence s = η + w at (x, y) (positive: surface closing on the hull),
    /// averaged over a footprint (l, b); (0, 0) is the point value.
    pub fn relative_submergence(&self, x_m: f64, y_m: f64, footprint: (f64, f64)) -> Complex64 {
        self.surface(x_m, y_m, footprint) + self.displacement(x_m, y_m)
    }
    /// Relative velocity ṡ = iω_e s.
    pub fn relative_velocity(&self, x_m: f64, y_m: f64, footprint: (f64, f64)) -> Complex64 {
        self.relative_submergence(x_m, y_m, footprint)
            * Complex64::new(0.0, self.encounter.omega_e_rad_s)
    }
}

/// The surface elevation averaged over a footprint l × b, given its phase at the centre.
pub fn footprint_surface(phase: Complex64, kx: f64, ky: f64, footprint: (f64, f64)) -> Complex64 {
    phase * sinc(kx * footprint.0 / 2.0) * sinc(ky * footprint.1 / 2.0)
}

fn sinc(t: f64) -> f64 {
    if t.abs() < 1e-4 {
        1.0 - t * t / 6.0
    } else {
        t.sin() / t
    }
}

/// A free mode of the model: eigenvalue s = −ζω_n ± iω_n√(1−ζ²) and its make-up.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Mode {
    /// The eigenvalue s, 1/s (of an oscillatory pair, the one with Im s ≥ 0).
    pub eigenvalue: Complex64,
    /// Undamped natural frequency ω_n = |s|, rad/s.
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ζ = −Re s / |s|.
    pub damping_ratio: f64,
    /// Share of heave, pitch, roll in the mode's rigid-body kinetic energy (sums to 1).
    pub energy_share: [f64; 3],
}

impl Mode {
    /// 0 heave, 1 pitch, 2 roll: the degree of freedom with the largest energy share.
    pub fn dominant_index(&self) -> usize {
        let s = &self.energy_share;
        if s[0] >= s[1] && s[0] >= s[2] {
            0
        } else if s[1] >= s[2] {
            1
        } else {
            2
        }
    }
    /// `heave`, `pitch` or `roll`: the name of [`Mode::dominant_index`].
    pub fn dominant(&self) -> &'static str {
        ["heave", "pitch", "roll"][self.dominant_index()]
    }
}

/// The model of one weight condition: real matrices A, B, C and what the forcing needs.
#[derive(Debug, Clone)]
pub struct Model {
    /// The weight condition's configuration the matrices are built from.
    pub cfg: Configuration,
    /// Inertia matrix A (rigid-body mass and added mass; DESIGN §4), rows/columns z, θ, φ, m_B.
    pub a: Matrix4<f64>,
    /// Damping matrix B (bedspring damping; the cushion-flow row's 1 on cushion).
    pub b: Matrix4<f64>,
    /// Stiffness matrix C (bedspring, cushion stiffness and the flow equation's terms).
    pub c: Matrix4<f64>,
    /// ∫∫ ψ dA = (A_B, −∫x dA, ∫y dA).
    shape: [f64; 3],
}

impl Model {
    /// The model of one weight condition's configuration.
    pub fn new(cfg: &Configuration) -> Model {
        let p = cfg.planform.shape_matrix();
        let a_vec = cfg.planform.shape_vector();
        let ka = cfg.bedspring.stiffness_n_per_m3;
        let ca = cfg.bedspring.damping_ns_per_m3;
        let cb = cfg.cb_pa_per_m3;
        let rho = cfg.air_density_kg_m3;
        let r1 = cfg.r1_m5_per_ns;
        let area = cfg.planform.area_m2();
        let mut a = Matrix4::zeros();
        let mut b = Matrix4::zeros();
        let mut c = Matrix4::zeros();
        for i in 0..3 {
            for j in 0..3 {
                a[(i, j)] = cfg.mass_matrix[i][j] + cfg.added_mass_kg_per_m2 * p[i][j];
                b[(i, j)] = ca * p[i][j];
                c[(i, j)] = ka * p[i][j] + cb * a_vec[i] * a_vec[j];
            }
            c[(i, 3)] = cb * a_vec[i] / rho;
            c[(3, i)] = -rho * (cb * r1 + cfg.g_m2_s / area) * a_vec[i];
        }
        // The `roll:` section's transverse spring: roll terms only (craft::roll).
        if cfg.roll_spring.is_some() {
            let (dk, dc) = cfg.roll_spring_excess();
            let ic = cfg.centreline_roll_moment_m4();
            c[(2, 2)] += dk * ic;
            b[(2, 2)] += dc * ic;
        }
        if cfg.on_cushion {
            b[(3, 3)] = 1.0;
            c[(3, 3)] = -cb * r1;
        } else {
            // Hull-borne: no cushion; m_B = 0 identically keeps the system 4×4.
            for i in 0..3 {
                c[(3, i)] = 0.0;
                c[(i, 3)] = 0.0;
            }
            c[(3, 3)] = 1.0;
        }
        Model {
            cfg: cfg.clone(),
            a,
            b,
            c,
            shape: a_vec,
        }
    }

    /// The planform integrals of a surface component of wavenumber (k_x, k_y) rad/m, with
    /// the attenuation e^{−kT} at the surface depth T of the configuration.
    pub fn integrals(&self, kx: f64, ky: f64) -> WaveIntegrals {
        let pf = &self.cfg.planform;
        let mut w =
            WaveIntegrals::new(kx, ky, (pf.x_aft_m, pf.x_fwd_m), (pf.y_port_m, pf.y_stbd_m));
        w.attenuation = self.attenuation(kx, ky);
        w
    }

    /// e^{−kT}: how much of the surface motion of wave numbers (k_x, k_y) rad/m reaches the
    /// configuration's surface depth T (1 on cushion, T = 0).
    pub fn attenuation(&self, kx: f64, ky: f64) -> f64 {
        (-(kx * kx + ky * ky).sqrt() * self.cfg.surface_depth_m).exp()
    }

    /// The forcing D per unit η0 (DESIGN §4; the relative-velocity damping option adds
    /// −iω_e c_a ∫∫ η ψ dA).
    pub fn forcing(&self, w: &WaveIntegrals, e: &Encounter) -> Vector4<Complex64> {
        let cfg = &self.cfg;
        let cb = cfg.cb_pa_per_m3;
        let j = [w.i1, -w.i2, w.i3];
        let spring = surface_spring(cfg, e) * w.attenuation;
        let mut d = Vector4::zeros();
        for i in 0..3 {
            d[i] = -spring * j[i] - w.i1 * cb * self.shape[i];
        }
        if cfg.roll_spring.is_some() {
            d[2] -= roll_spring_surface(cfg, e) * surface_roll_moment(cfg, w);
        }
        if cfg.on_cushion {
            d[3] = w.i1
                * cfg.air_density_kg_m3
                * (cb * cfg.r1_m5_per_ns + cfg.g_m2_s / cfg.planform.area_m2());
        }
        d
    }

    /// The dynamic matrix Z(ω_e) = −ω_e² A + iω_e B + C.
    pub fn impedance(&self, omega_e: f64) -> Matrix4<Complex64> {
        Matrix4::from_fn(|i, j| {
            Complex64::new(
                -omega_e * omega_e * self.a[(i, j)] + self.c[(i, j)],
                omega_e * self.b[(i, j)],
            )
        })
    }

    /// Solves for the motion in one surface component.
    pub fn solve(&self, e: Encounter) -> Result<Motion> {
        self.solve_with(e, self.integrals(e.kx_rad_per_m, e.ky_rad_per_m))
    }

    /// [`Model::solve`] with the planform integrals of the encounter's wave numbers given
    /// (`self.integrals(k_x, k_y)`: they do not depend on speed, so the conditions of one sea
    /// state and heading share them).
    pub fn solve_with(&self, e: Encounter, w: WaveIntegrals) -> Result<Motion> {
        let d = self.forcing(&w, &e);
        let we = e.omega_e_rad_s;
        // The entries of `impedance`, on a stack array for the unrolled solve (nalgebra's
        // LU to the bit, without its generic bookkeeping: solve4).
        let z = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                Complex64::new(
                    -we * we * self.a[(i, j)] + self.c[(i, j)],
                    we * self.b[(i, j)],
                )
            })
        });
        let x = solve4::solve4(z, [d[0], d[1], d[2], d[3]]).ok_or_else(|| Error::Singular {
            task: "seaway response",
            system: "equations of motion",
            at: At::Encounter {
                omega_e_rad_s: e.omega_e_rad_s,
                kx_rad_per_m: e.kx_rad_per_m,
                ky_rad_per_m: e.ky_rad_per_m,
            },
        })?;
        // v·0 is NaN exactly where v is infinite or NaN, ±0 elsewhere: one test for all
        // eight parts, instead of eight branches per component.
        let probe: f64 = x.iter().map(|v| v.re * 0.0 + v.im * 0.0).sum();
        if probe != 0.0 {
            return Err(Error::NonFinite {
                task: "seaway response",
                quantity: "motion",
                at: At::Frequency {
                    omega_e_rad_s: e.omega_e_rad_s,
                },
                hint: "",
            });
        }
        Ok(Motion {
            encounter: e,
            heave: x[0],
            pitch: x[1],
            roll: x[2],
            air_mass: x[3],
            pressure: self.pressure(&[x[0], x[1], x[2], x[3]], w.i1),
            integrals: w,
        })
    }

    /// P_B = (C_B/ρ_A) m_B + C_B ∫∫ w dA + C_B I1 η0 (Lavis, Bartholomew & Jones 1972 Eq. A18 in general form).
    pub fn pressure(&self, x: &[Complex64; 4], i1: Complex64) -> Complex64 {
        let cb = self.cfg.cb_pa_per_m3;
        let vol = x[0] * self.shape[0] + x[1] * self.shape[1] + x[2] * self.shape[2];
        x[3] * (cb / self.cfg.air_density_kg_m3) + vol * cb + i1 * cb
    }

    /// First-order state matrix of the free system, state [z, θ, φ, ż, θ̇, φ̇, m_B]; `None`
    /// when the rigid-body mass matrix is singular (a craft file refuses that, see
    /// `CraftSpec::from_yaml`, but a `Configuration` built by hand may have it).
    pub fn state_matrix(&self) -> Option<SMatrix<f64, 7, 7>> {
        let m3 = self.a.fixed_view::<3, 3>(0, 0).into_owned();
        let minv = m3.try_inverse()?;
        let mut s = SMatrix::<f64, 7, 7>::zeros();
        for i in 0..3 {
            s[(i, i + 3)] = 1.0;
        }
        let b3 = self.b.fixed_view::<3, 3>(0, 0).into_owned();
        let c3 = self.c.fixed_view::<3, 3>(0, 0).into_owned();
        let c34 = self.c.fixed_view::<3, 1>(0, 3).into_owned();
        let kq = -minv * c3;
        let kv = -minv * b3;
        let km = -minv * c34;
        for i in 0..3 {
            for j in 0..3 {
                s[(i + 3, j)] = kq[(i, j)];
                s[(i + 3, j + 3)] = kv[(i, j)];
            }
            s[(i + 3, 6)] = km[i];
            s[(6, i)] = -self.c[(3, i)];
        }
        s[(6, 6)] = -self.c[(3, 3)];
        Some(s)
    }

    /// All eigenvalues of the free system (7: three rigid-body pairs and the cushion root,
    /// which may pair with heave), ordered by natural frequency.
    pub fn eigenvalues(&self) -> Vec<Complex64> {
        // A bounded Schur iteration: a pathological matrix gives no eigenvalues, not a hang.
        let Some(schur) = self
            .state_matrix()
            .and_then(|m| nalgebra::linalg::Schur::try_new(m, 1e-15, 10_000))
        else {
            return Vec::new();
        };
        let mut ev: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
        ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(a.im.total_cmp(&b.im)));
        ev
    }

    /// A vector of the null space of Z(s) = s²A + sB + C by inverse iteration from `start`:
    /// for a repeated eigenvalue (pitch and roll of an all-uniform craft can coincide) it is
    /// the part of the eigenspace nearest `start`, so each degree of freedom finds its own
    /// mode. Three LU solves, so it always terminates.
    fn null_vector(&self, s: Complex64, start: [Complex64; 4]) -> Option<([Complex64; 4], f64)> {
        // Shift off the eigenvalue so the solve is regular; the iteration still converges at
        // a rate of the shift over the gap to the next eigenvalue.
        let shift = s + Complex64::new(1e-9, 1e-9) * s.norm().max(1e-6);
        let z = Matrix4::from_fn(|i, j| {
            shift * shift * self.a[(i, j)] + shift * self.b[(i, j)] + self.c[(i, j)]
        });
        // Equilibrate rows then columns: the cushion row (a flow balance) and the rigid-body
        // rows (forces, moments) differ by orders of magnitude, and unscaled the growth of a
        // start that does not excite the mode can come within a factor 1e3 of one that does
        // (regression `pitch_match_ignores_a_decoupled_roll_root`). The scales come from the
        // size of each term, |s|²|A| + |s||B| + |C|, not from Z itself: near the eigenvalue a
        // decoupled row of Z is small, and scaling it back up would hide the singularity.
        let r = s.norm();
        let size = |i: usize, j: usize| {
            r * r * self.a[(i, j)].abs() + r * self.b[(i, j)].abs() + self.c[(i, j)].abs()
        };
        let inverse = |m: f64| if m > 0.0 { 1.0 / m } else { 1.0 };
        let row: [f64; 4] =
            std::array::from_fn(|i| inverse((0..4).map(|j| size(i, j)).fold(0.0, f64::max)));
        let col: [f64; 4] = std::array::from_fn(|j| {
            inverse((0..4).map(|i| row[i] * size(i, j)).fold(0.0, f64::max))
        });
        let lu = Matrix4::from_fn(|i, j| z[(i, j)] * (row[i] * col[j])).lu();
        // Iterate on u = C⁻¹ v (C = diag(col)); a unit start stays a unit start.
        let mut u = Vector4::from_row_slice(&start);
        let mut ln_growth = 0.0;
        for _ in 0..3 {
            u = lu.solve(&u)?;
            let n = u.norm();
            if !(n.is_finite() && n > 0.0) {
                return None;
            }
            ln_growth += n.ln();
            u /= Complex64::from(n);
        }
        Some((std::array::from_fn(|i| u[i] * col[i]), ln_growth))
    }

    /// The energy share of the mode of eigenvalue `s`. Inverse iteration is started from each
    /// rigid-body degree of freedom; only starts that excite the mode grow (by ~1/shift per
    /// step — a start in a decoupled subspace does not), and among those the one preferring
    /// `prefer` and avoiding `exclude` (dofs already listed for an equal eigenvalue) is kept.
    fn shape_share(
        &self,
        s: Complex64,
        prefer: Option<usize>,
        exclude: &[usize],
    ) -> Option<[f64; 3]> {
        let runs: Vec<(usize, [f64; 3], f64)> = (0..3)
            .filter_map(|d| {
                self.null_vector(s, Self::unit(d))
                    .map(|(v, g)| (d, self.energy_share(&v), g))
            })
            .collect();
        let top = runs.iter().map(|r| r.2).fold(f64::NEG_INFINITY, f64::max);
        // Within a factor 1e3 of the largest growth over the three steps: the start excites
        // the mode. Every exciting start grows by 1/shift per step and differs only by its
        // initial component; a start in a decoupled subspace grows by 1/gap per step, so a
        // root 1e-6 away (pitch and roll of a nearly uniform craft) already falls short by
        // 1e9 (regression `nearly_equal_pitch_and_roll_roots_are_told_apart`).
        runs.into_iter()
            .filter(|r| r.2 >= top - 1e3f64.ln() && !exclude.contains(&r.0))
            .max_by(|a, b| {
                let key = |r: &(usize, [f64; 3], f64)| r.1[prefer.unwrap_or(r.0)];
                key(a).total_cmp(&key(b))
            })
            .map(|r| r.1)
    }

    /// Share of heave, pitch, roll in the rigid-body kinetic energy of a mode shape.
    fn energy_share(&self, v: &[Complex64; 4]) -> [f64; 3] {
        let e: [f64; 3] = std::array::from_fn(|i| self.a[(i, i)] * v[i].norm_sqr());
        let tot: f64 = e.iter().sum();
        if tot > 0.0 {
            e.map(|x| x / tot)
        } else {
            [0.0; 3]
        }
    }

    fn mode(&self, s: Complex64, share: [f64; 3]) -> Mode {
        let wn = s.norm();
        Mode {
            eigenvalue: s,
            natural_frequency_rad_s: wn,
            damping_ratio: if wn > 0.0 { -s.re / wn } else { 1.0 },
            energy_share: share,
        }
    }

    fn unit(dof: usize) -> [Complex64; 4] {
        std::array::from_fn(|i| Complex64::from(if i == dof { 1.0 } else { 0.0 }))
    }

    /// The oscillatory modes (one per complex pair, Im s > 0) and real roots, with their
    /// make-up. A repeated eigenvalue is listed once per degree of freedom it carries.
    pub fn modes(&self) -> Vec<Mode> {
        let ev: Vec<Complex64> = self
            .eigenvalues()
            .into_iter()
            .filter(|s| s.im >= -1e-12 * s.norm())
            .collect();
        let mut out: Vec<Mode> = Vec::new();
        for s in ev {
            // Degrees of freedom already claimed by an equal eigenvalue listed before.
            let taken: Vec<usize> = out
                .iter()
                .filter(|m| (m.eigenvalue - s).norm() <= 1e-8 * s.norm().max(1e-12))
                .map(|m| m.dominant_index())
                .collect();
            if let Some(share) = self.shape_share(s, None, &taken) {
                out.push(self.mode(s, share));
            }
        }
        out
    }

    /// The oscillatory mode with the largest share of `dof` (0 heave, 1 pitch, 2 roll),
    /// each mode shape found by inverse iteration started from that degree of freedom.
    pub fn mode_of(&self, dof: usize) -> Option<Mode> {
        self.eigenvalues()
            .into_iter()
            .filter(|s| s.im > 0.0)
            .filter_map(|s| {
                self.shape_share(s, Some(dof), &[])
                    .map(|sh| self.mode(s, sh))
            })
            .max_by(|a, b| a.energy_share[dof].total_cmp(&b.energy_share[dof]))
    }

    /// The oscillatory mode with a real pitch share (≥ 0.2) whose eigenvalue is nearest `s0`.
    pub fn pitch_mode_near(&self, s0: Complex64) -> Option<Mode> {
        self.eigenvalues()
            .into_iter()
            .filter(|s| s.im > 0.0)
            .filter_map(|s| self.shape_share(s, Some(1), &[]).map(|sh| self.mode(s, sh)))
            .filter(|m| m.energy_share[1] >= 0.2)
            .min_by(|a, b| {
                (a.eigenvalue - s0)
                    .norm()
                    .total_cmp(&(b.eigenvalue - s0).norm())
            })
    }

    /// Static perturbation [z_s, θ_s, φ_s, m_Bs] that balances the moment the nominal
    /// pressure p̄_B exerts about the c.g. (Lavis & Bartholomew 1975 Eqs. 8–13; DESIGN §5): C X = f with
    /// f = −p̄_B ∫∫ ψ dA + (M g, 0, 0), whose heave part is zero by p̄_B = M g / A_B.
    pub fn static_state(&self) -> Result<[f64; 4]> {
        let p = self.cfg.pressure_pa;
        let mut f = Vector4::zeros();
        f[0] = self.cfg.mass_kg * self.cfg.gravity_mps2 - p * self.shape[0];
        f[1] = -p * self.shape[1];
        f[2] = -p * self.shape[2];
        let x = self.c.lu().solve(&f).ok_or_else(|| Error::Singular {
            task: "static state",
            system: "stiffness matrix",
            at: At::Condition(self.cfg.condition.clone()),
        })?;
        Ok([x[0], x[1], x[2], x[3]])
    }

    /// The static pressure perturbation P_BS of a static state.
    pub fn static_pressure(&self, x: &[f64; 4]) -> f64 {
        let c = [
            Complex64::from(x[0]),
            Complex64::from(x[1]),
            Complex64::from(x[2]),
            Complex64::from(x[3]),
        ];
        self.pressure(&c, Complex64::new(0.0, 0.0)).re
    }
}

/// Newton iteration on two unknowns with a forward-difference Jacobian and damped steps;
/// converged when both residuals are below 1e-11 (the eigenvalues' own accuracy is ~1e-12),
/// or, after 60 steps, at the best point if that is below 1e-9.
fn newton_2d(
    mut eval: impl FnMut(f64, f64) -> Option<(f64, f64)>,
    start: (f64, f64),
) -> Option<(f64, f64)> {
    let (mut x, mut y) = start;
    let mut best = (f64::INFINITY, x, y);
    for _ in 0..60 {
        let (r0, r1) = eval(x, y)?;
        let res = r0.abs().max(r1.abs());
        if res < best.0 {
            best = (res, x, y);
        }
        if res < 1e-11 {
            return Some((x, y));
        }
        let h = 1e-6;
        let (a0, a1) = eval(x + h, y)?;
        let (b0, b1) = eval(x, y + h)?;
        let j = [
            [(a0 - r0) / h, (b0 - r0) / h],
            [(a1 - r1) / h, (b1 - r1) / h],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det.abs() < 1e-300 {
            break;
        }
        let dx = (r0 * j[1][1] - r1 * j[0][1]) / det;
        let dy = (j[0][0] * r1 - j[1][0] * r0) / det;
        // Damped steps keep the followed mode the same one.
        let step = 1.0f64.min(0.5 / dx.abs().max(dy.abs()).max(1e-300));
        x -= step * dx;
        y -= step * dy;
    }
    (best.0 < 1e-9).then_some((best.1, best.2))
}

/// The complex spring per unit area through which the surface acts on the hull:
/// k_a, plus iω_s c_a when the damping acts on the relative velocity, minus ω_e ω_s times
/// the added mass per area (hull-borne only), ω_s the frequency of the surface's own
/// vertical velocity.
///
/// On the cushion the skirt hem meets the surface geometrically, so its relative velocity is
/// at the encounter frequency: ω_s = ω_e. Under a floating hull the water moves with its
/// orbital velocity, at the absolute frequency ω = √(g k) (deep water); with D/Dt = iω_e in
/// the hull's frame the added-mass force of that motion is a ω_e ω η and its damping
/// i c ω η (Gerritsma–Beukelman relative motion). At zero speed the two coincide.
pub fn surface_spring(cfg: &Configuration, e: &Encounter) -> Complex64 {
    let omega_e = e.omega_e_rad_s;
    let omega_s = if cfg.on_cushion {
        omega_e
    } else {
        (cfg.gravity_mps2 * e.kx_rad_per_m.hypot(e.ky_rad_per_m)).sqrt()
    };
    let damping = match cfg.bedspring.damping_acts_on {
        SkirtDamping::HullVelocity => 0.0,
        SkirtDamping::RelativeVelocity => cfg.bedspring.damping_ns_per_m3 * omega_s,
    };
    Complex64::new(
        cfg.bedspring.stiffness_n_per_m3 - omega_e * omega_s * cfg.added_mass_kg_per_m2,
        damping,
    )
}

/// ∫∫ (y − y_c) η dA per unit η0 (attenuated), y_c the planform's centreline in c.g. axes:
/// the surface's roll moment the `roll:` spring reacts to (craft::roll).
pub fn surface_roll_moment(cfg: &Configuration, w: &WaveIntegrals) -> Complex64 {
    let yc = 0.5 * (cfg.planform.y_port_m + cfg.planform.y_stbd_m);
    (w.i3 - w.i1 * yc) * w.attenuation
}

/// The `roll:` spring's complex rate per unit area on the surface's roll: δk, plus iω_e δc
/// when the skirt damping acts on the relative velocity (0 without a `roll:` section).
pub fn roll_spring_surface(cfg: &Configuration, e: &Encounter) -> Complex64 {
    let (dk, dc) = cfg.roll_spring_excess();
    match cfg.bedspring.damping_acts_on {
        SkirtDamping::HullVelocity => Complex64::new(dk, 0.0),
        SkirtDamping::RelativeVelocity => Complex64::new(dk, e.omega_e_rad_s * dc),
    }
}

/// The `roll:` spring's complex rate per unit area on the hull's roll: δk + iω_e δc.
pub fn roll_spring_hull(cfg: &Configuration, omega_e: f64) -> Complex64 {
    let (dk, dc) = cfg.roll_spring_excess();
    Complex64::new(dk, omega_e * dc)
}

/// The complex spring per unit area resisting the hull's own displacement w:
/// k_a + iω_e c_a − ω_e² a_w.
pub fn hull_spring(cfg: &Configuration, omega_e: f64) -> Complex64 {
    Complex64::new(
        cfg.bedspring.stiffness_n_per_m3 - omega_e * omega_e * cfg.added_mass_kg_per_m2,
        omega_e * cfg.bedspring.damping_ns_per_m3,
    )
}

/// Finds the bedspring (k_a, c_a) whose model pitch eigenvalue has natural frequency ω and
/// damping ratio ζ at the given weight condition. For m = ½ and a symmetric craft pitch
/// decouples and K_θ = I_θ ω², d_θ = 2ζ√(I_θ K_θ) exactly (the seed's definitions); otherwise
/// a Newton iteration on (ln k_a, ln c_a) matches the coupled eigenvalue.
pub fn match_pitch_mode(
    craft: &Craft,
    condition: usize,
    omega: f64,
    zeta: f64,
) -> Result<Bedspring> {
    if zeta >= 1.0 {
        return Err(Error::Argument {
            argument: "zeta",
            message: format!(
                "a pitch damping ratio of {zeta} leaves no oscillation to match; give ζ < 1 or the pitch stiffness instead"
            ),
        });
    }
    let form = craft.bedspring.damping_acts_on;
    let base = craft.configuration_with(condition, craft.bedspring);
    let ixx = base.planform.moment(2, 0);
    let i_theta = base.pitch_inertia_kgm2();
    let k0 = i_theta * omega * omega / ixx;
    let c0 = 2.0 * zeta * (i_theta * k0 * ixx).sqrt() / ixx;
    let bedspring = |lk: f64, lc: f64| Bedspring {
        stiffness_n_per_m3: lk.exp(),
        damping_ns_per_m3: lc.exp(),
        damping_acts_on: form,
    };
    let model_at =
        |lk: f64, lc: f64| Model::new(&craft.configuration_with(condition, bedspring(lk, lc)));
    let residual = |m: &Mode| {
        (
            m.natural_frequency_rad_s.ln() - omega.ln(),
            m.damping_ratio - zeta,
        )
    };
    // Two ways to pick the mode each Newton step: follow the eigenvalue continuously from the
    // decoupled first guess (re-selecting can jump to a mixed or cushion mode), or take the
    // most pitch-like mode each time. A result counts only if, at the end, the most
    // pitch-like mode of the craft — what `acv-loads craft` reports — has ω and ζ.
    for follow in [true, false] {
        let followed = std::cell::Cell::new(None::<Complex64>);
        let eval = |lk: f64, lc: f64| -> Option<(f64, f64)> {
            let model = model_at(lk, lc);
            let m = match followed.get() {
                Some(prev) if follow => model.pitch_mode_near(prev)?,
                _ => model.mode_of(1)?,
            };
            followed.set(Some(m.eigenvalue));
            Some(residual(&m))
        };
        let Some((lk, lc)) = newton_2d(eval, (k0.ln(), c0.ln())) else {
            continue;
        };
        if let Some(m) = model_at(lk, lc).mode_of(1) {
            let (r0, r1) = residual(&m);
            if r0.abs().max(r1.abs()) < 1e-9 {
                return Ok(bedspring(lk, lc));
            }
        }
    }
    Err(Error::PitchMatch {
        omega_rad_s: omega,
        damping_ratio: zeta,
    })
}
