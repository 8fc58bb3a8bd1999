//! The linear heave–pitch–roll–cushion-flow model of an ACV in waves or over terrain.
//!
//! Source: Lavis, Bartholomew & Jones 1972 (seed 000) Eqs. 1–15 and A1–A23, restated in
//! DESIGN.md §4: `[−ω_e² A + iω_e B + C] X = D`, X = [z, θ, φ, m_B] per unit surface
//! amplitude η0, with the pressure perturbation of Eq. A18. The rigid-body blocks are built
//! in general form from the shape functions ψ = (1, −x, y) of w = z − xθ + yφ, so an
//! asymmetric craft (c.g. off the centreline, product of inertia) is handled; for a
//! symmetric craft they reduce to the seed's Eqs. 2–4 and 10 term by term.
//!
//! Conventions: c.g. axes x forward, y starboard, z down; θ bow up, φ starboard down;
//! surface elevation η up, η = Re{η0 e^{i(ω_e t − k_x x − k_y y)}}; ω_e is signed. Spring
//! compression under the hull is w + η. Complex amplitudes are per unit η0 with the
//! phase relative to the surface elevation at the c.g.

pub mod integrals;

use crate::craft::{Bedspring, Configuration, Craft, SkirtDamping};
use crate::error::{Error, Result};
use integrals::WaveIntegrals;
use nalgebra::{Matrix4, SMatrix, Vector4};
use num_complex::Complex64;

/// One surface component as the moving craft meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Encounter {
    pub kx_rad_per_m: f64,
    pub ky_rad_per_m: f64,
    /// Signed encounter frequency.
    pub omega_e_rad_s: f64,
}

/// The solved motion per unit surface amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    pub encounter: Encounter,
    /// Heave z (m/m, down positive).
    pub heave: Complex64,
    /// Pitch θ (rad/m, bow up).
    pub pitch: Complex64,
    /// Roll φ (rad/m, starboard down).
    pub roll: Complex64,
    /// Cushion air mass perturbation m_B (kg/m).
    pub air_mass: Complex64,
    /// Cushion pressure perturbation P_B (Pa/m), seed 000 Eq. A18.
    pub pressure: Complex64,
    pub integrals: WaveIntegrals,
}

impl Motion {
    /// Downward hull displacement at (x, y) in c.g. axes, w = z − xθ + yφ.
    pub fn displacement(&self, x_m: f64, y_m: f64) -> Complex64 {
        self.heave - self.pitch * x_m + self.roll * y_m
    }
    /// Downward acceleration at (x, y): −ω_e² w.
    pub fn acceleration(&self, x_m: f64, y_m: f64) -> Complex64 {
        let we = self.encounter.omega_e_rad_s;
        -self.displacement(x_m, y_m) * we * we
    }
    /// Surface elevation at (x, y) per unit η0, averaged over a footprint l × b centred there.
    pub fn surface(&self, x_m: f64, y_m: f64, footprint: (f64, f64)) -> Complex64 {
        let e = &self.encounter;
        Complex64::from_polar(1.0, -(e.kx_rad_per_m * x_m + e.ky_rad_per_m * y_m))
            * sinc(e.kx_rad_per_m * footprint.0 / 2.0)
            * sinc(e.ky_rad_per_m * footprint.1 / 2.0)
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

fn sinc(t: f64) -> f64 {
    if t.abs() < 1e-4 {
        1.0 - t * t / 6.0
    } else {
        t.sin() / t
    }
}

/// A free mode of the model: eigenvalue s = −ζω_n ± iω_n√(1−ζ²) and its make-up.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    pub eigenvalue: Complex64,
    pub natural_frequency_rad_s: f64,
    pub damping_ratio: f64,
    /// Share of heave, pitch, roll in the mode's rigid-body kinetic energy (sums to 1).
    pub energy_share: [f64; 3],
}

impl Mode {
    pub fn dominant(&self) -> &'static str {
        let s = &self.energy_share;
        if s[0] >= s[1] && s[0] >= s[2] {
            "heave"
        } else if s[1] >= s[2] {
            "pitch"
        } else {
            "roll"
        }
    }
}

/// The model of one weight condition: real matrices A, B, C and what the forcing needs.
#[derive(Debug, Clone)]
pub struct Model {
    pub cfg: Configuration,
    pub a: Matrix4<f64>,
    pub b: Matrix4<f64>,
    pub c: Matrix4<f64>,
    /// ∫∫ ψ dA = (A_B, −∫x dA, ∫y dA).
    shape: [f64; 3],
}

impl Model {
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

    pub fn integrals(&self, kx: f64, ky: f64) -> WaveIntegrals {
        let pf = &self.cfg.planform;
        let mut w =
            WaveIntegrals::new(kx, ky, (pf.x_aft_m, pf.x_fwd_m), (pf.y_port_m, pf.y_stbd_m));
        w.attenuation = (-(kx * kx + ky * ky).sqrt() * self.cfg.surface_depth_m).exp();
        w
    }

    /// The forcing D per unit η0 (DESIGN §4; the relative-velocity damping option adds
    /// −iω_e c_a ∫∫ η ψ dA).
    pub fn forcing(&self, w: &WaveIntegrals, omega_e: f64) -> Vector4<Complex64> {
        let cfg = &self.cfg;
        let cb = cfg.cb_pa_per_m3;
        let j = [w.i1, -w.i2, w.i3];
        let spring = surface_spring(cfg, omega_e) * w.attenuation;
        let mut d = Vector4::zeros();
        for i in 0..3 {
            d[i] = -spring * j[i] - w.i1 * cb * self.shape[i];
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
        let w = self.integrals(e.kx_rad_per_m, e.ky_rad_per_m);
        let d = self.forcing(&w, e.omega_e_rad_s);
        let z = self.impedance(e.omega_e_rad_s);
        let x = z.lu().solve(&d).ok_or_else(|| {
            Error::Model(format!(
                "the equations of motion are singular at ω_e = {:.6} rad/s (k_x = {:.6}, k_y = {:.6} rad/m)",
                e.omega_e_rad_s, e.kx_rad_per_m, e.ky_rad_per_m
            ))
        })?;
        if x.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
            return Err(Error::Model(format!(
                "non-finite response at ω_e = {:.6} rad/s",
                e.omega_e_rad_s
            )));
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

    /// P_B = (C_B/ρ_A) m_B + C_B ∫∫ w dA + C_B I1 η0 (seed 000 Eq. A18 in general form).
    pub fn pressure(&self, x: &[Complex64; 4], i1: Complex64) -> Complex64 {
        let cb = self.cfg.cb_pa_per_m3;
        let vol = x[0] * self.shape[0] + x[1] * self.shape[1] + x[2] * self.shape[2];
        x[3] * (cb / self.cfg.air_density_kg_m3) + vol * cb + i1 * cb
    }

    /// First-order state matrix of the free system, state [z, θ, φ, ż, θ̇, φ̇, m_B].
    pub fn state_matrix(&self) -> SMatrix<f64, 7, 7> {
        let m3 = self.a.fixed_view::<3, 3>(0, 0).into_owned();
        let minv = m3
            .try_inverse()
            .expect("mass matrix of a validated craft is positive definite");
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
        s
    }

    /// All eigenvalues of the free system (7: three rigid-body pairs and the cushion root,
    /// which may pair with heave), ordered by natural frequency.
    pub fn eigenvalues(&self) -> Vec<Complex64> {
        let mut ev: Vec<Complex64> = self
            .state_matrix()
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(a.im.total_cmp(&b.im)));
        ev
    }

    /// The oscillatory modes (one per complex pair, Im s > 0) and real roots, with their
    /// make-up from the null vector of Z(s) = s²A + sB + C.
    pub fn modes(&self) -> Vec<Mode> {
        let mut out = Vec::new();
        for s in self.eigenvalues() {
            if s.im < -1e-12 * s.norm() {
                continue;
            }
            let zmat = Matrix4::from_fn(|i, j| {
                s * s * self.a[(i, j)] + s * self.b[(i, j)] + self.c[(i, j)]
            });
            let svd = zmat.svd(false, true);
            let vt = match svd.v_t {
                Some(v) => v,
                None => continue,
            };
            // The right singular vector of the smallest singular value spans the null space.
            let (imin, _) = svd
                .singular_values
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(b.1))
                .expect("4 singular values");
            let v: Vec<Complex64> = (0..4).map(|j| vt[(imin, j)].conj()).collect();
            let mut e = [0.0; 3];
            for (i, ei) in e.iter_mut().enumerate() {
                *ei = self.a[(i, i)] * v[i].norm_sqr();
            }
            let tot: f64 = e.iter().sum();
            let share = if tot > 0.0 {
                [e[0] / tot, e[1] / tot, e[2] / tot]
            } else {
                [0.0; 3]
            };
            let wn = s.norm();
            out.push(Mode {
                eigenvalue: s,
                natural_frequency_rad_s: wn,
                damping_ratio: if wn > 0.0 { -s.re / wn } else { 1.0 },
                energy_share: share,
            });
        }
        out
    }

    /// The oscillatory mode with the largest share of `dof` (0 heave, 1 pitch, 2 roll).
    pub fn mode_of(&self, dof: usize) -> Option<Mode> {
        self.modes()
            .into_iter()
            .filter(|m| m.eigenvalue.im > 0.0)
            .max_by(|a, b| a.energy_share[dof].total_cmp(&b.energy_share[dof]))
    }

    /// Static perturbation [z_s, θ_s, φ_s, m_Bs] that balances the moment the nominal
    /// pressure p̄_B exerts about the c.g. (seed 003 Eqs. 8–13; DESIGN §5): C X = f with
    /// f = −p̄_B ∫∫ ψ dA + (M g, 0, 0), whose heave part is zero by p̄_B = M g / A_B.
    pub fn static_state(&self) -> Result<[f64; 4]> {
        let p = self.cfg.pressure_pa;
        let mut f = Vector4::zeros();
        f[0] = self.cfg.mass_kg * self.cfg.gravity_mps2 - p * self.shape[0];
        f[1] = -p * self.shape[1];
        f[2] = -p * self.shape[2];
        let x = self
            .c
            .lu()
            .solve(&f)
            .ok_or_else(|| Error::Model("the static stiffness matrix is singular".into()))?;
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

/// The complex spring per unit area through which the surface acts on the hull:
/// k_a, plus iω_e c_a when the damping acts on the relative velocity, minus ω_e² times the
/// added mass per area (hull-borne only).
pub fn surface_spring(cfg: &Configuration, omega_e: f64) -> Complex64 {
    let damping = match cfg.bedspring.damping_acts_on {
        SkirtDamping::HullVelocity => 0.0,
        SkirtDamping::RelativeVelocity => cfg.bedspring.damping_ns_per_m3 * omega_e,
    };
    Complex64::new(
        cfg.bedspring.stiffness_n_per_m3 - omega_e * omega_e * cfg.added_mass_kg_per_m2,
        damping,
    )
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
        return Err(Error::Request(format!(
            "a pitch damping ratio of {zeta} leaves no oscillation to match; give ζ < 1 or the pitch stiffness instead"
        )));
    }
    let form = craft.bedspring.damping_acts_on;
    let base = craft.configuration_with(condition, craft.bedspring);
    let ixx = base.planform.moment(2, 0);
    let i_theta = base.pitch_inertia_kgm2();
    let k0 = i_theta * omega * omega / ixx;
    let c0 = 2.0 * zeta * (i_theta * k0 * ixx).sqrt() / ixx;
    let eval = |lk: f64, lc: f64| -> Option<(f64, f64)> {
        let bs = Bedspring {
            stiffness_n_per_m3: lk.exp(),
            damping_ns_per_m3: lc.exp(),
            damping_acts_on: form,
        };
        let m = Model::new(&craft.configuration_with(condition, bs)).mode_of(1)?;
        Some((
            m.natural_frequency_rad_s.ln() - omega.ln(),
            m.damping_ratio - zeta,
        ))
    };
    let (mut lk, mut lc) = (k0.ln(), c0.ln());
    let bedspring = |lk: f64, lc: f64| Bedspring {
        stiffness_n_per_m3: lk.exp(),
        damping_ns_per_m3: lc.exp(),
        damping_acts_on: form,
    };
    // The eigenvalues themselves are good to ~1e-12 relative, so that is the floor of the match.
    let mut best = (f64::INFINITY, lk, lc);
    for _ in 0..60 {
        let (r0, r1) = eval(lk, lc).ok_or_else(|| {
            Error::Model(
                "no oscillatory pitch mode while matching the pitch natural frequency".into(),
            )
        })?;
        let res = r0.abs().max(r1.abs());
        if res < best.0 {
            best = (res, lk, lc);
        }
        if res < 1e-11 {
            return Ok(bedspring(lk, lc));
        }
        let h = 1e-6;
        let (a0, a1) = eval(lk + h, lc)
            .ok_or_else(|| Error::Model("pitch mode lost while matching".into()))?;
        let (b0, b1) = eval(lk, lc + h)
            .ok_or_else(|| Error::Model("pitch mode lost while matching".into()))?;
        let j = [
            [(a0 - r0) / h, (b0 - r0) / h],
            [(a1 - r1) / h, (b1 - r1) / h],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det.abs() < 1e-300 {
            break;
        }
        let dk = (r0 * j[1][1] - r1 * j[0][1]) / det;
        let dc = (j[0][0] * r1 - j[1][0] * r0) / det;
        // Damped steps: the pitch mode must stay the one being followed.
        let step = 1.0f64.min(0.5 / dk.abs().max(dc.abs()).max(1e-300));
        lk -= step * dk;
        lc -= step * dc;
    }
    if best.0 < 1e-9 {
        return Ok(bedspring(best.1, best.2));
    }
    Err(Error::Model(format!(
        "could not find a skirt stiffness giving a pitch natural frequency of {omega:.4} rad/s with damping ratio {zeta}; the cushion coupling may not allow it — give the pitch stiffness instead"
    )))
}
