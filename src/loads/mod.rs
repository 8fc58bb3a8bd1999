//! Sectional loads: one closed-form integrator for every load case.
//!
//! Source: Lavis, Bartholomew & Jones (1972) Eqs. 18–33 (distributed load equations, their boundary conditions 29–32),
//! Lavis & Bartholomew (1975) Eqs. 8–13 (static loads); docs/DESIGN.md §5. Every load case is a field of vertical
//! force per unit planform area — a polynomial c0 + c_x x + c_y y over the rectangle plus
//! plane-wave terms a·e^{−i(k_x x + k_y y)} — plus point forces; the D'Alembert inertia of the
//! distributed and discrete masses is part of the field. The integrator returns, at stations
//! in c.g. axes,
//!
//! - longitudinal shear V(x) = ∫_{−l_s}^{x} ∫_y q dy dξ, bending M(x) = ∫_{−l_s}^{x} V dξ,
//!   torsion T(x) = ∫_{−l_s}^{x} ∫_y y q dy dξ;
//! - transverse shear V(y) = ∫_{y_port}^{y} ∫_x q dx dη, bending M(y) = ∫_{y_port}^{y} V dη.
//!
//! Sign conventions (q is downward force per area, z down): V(x) is the net downward force
//! on the part of the hull aft of x; M(x) > 0 is **hogging** (a downward load amidships on a
//! hull supported at its ends sags, M < 0); T(x) is the moment about +x (forward) of the
//! forces aft of x, positive starboard-down; V(y), M(y) likewise for the part to port of y.
//! Point forces exactly at a station count as aft of (or to port of) it.
//!
//! Because the integrals are exact, the free-end values V(l_b), M(l_b), T(l_b), V(y_stbd),
//! M(y_stbd) are the residuals of the equations of motion: they vanish to round-off.

use crate::craft::{Configuration, Planform};
use crate::dynamics::integrals::{f0, f01, f01_from, f01_of, phi12_imag_unbranched};
use crate::dynamics::trig::REDUCTION_LIMIT;
use crate::dynamics::{
    hull_spring, roll_spring_hull, roll_spring_surface, surface_roll_moment, surface_spring, Model,
    Motion,
};
use crate::error::{Error, Result};
use num_complex::Complex64;
use std::mem::MaybeUninit;

mod per_kind;
pub use per_kind::PerKind;

/// A plane-wave term a·e^{−i(k_x x + k_y y)} of a load field, per unit area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveTerm {
    /// Complex amplitude a of the downward pressure, Pa.
    pub amplitude_pa: Complex64,
    /// Wavenumber along x (c.g. axes, forward), rad/m.
    pub kx_rad_per_m: f64,
    /// Wavenumber along y (starboard), rad/m.
    pub ky_rad_per_m: f64,
}

/// A vertical point force (downward positive) at (x, y) in c.g. axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointForce {
    /// The force (complex amplitude, downward positive), N.
    pub force_n: Complex64,
    /// Where it acts: forward of the c.g., m.
    pub x_m: f64,
    /// Where it acts: starboard of the c.g., m.
    pub y_m: f64,
}

/// A point mass that moves with the rigid body ([`MassInertia`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertiaMass {
    /// Its mass, kg.
    pub mass_kg: f64,
    /// Forward of the c.g., m.
    pub x_m: f64,
    /// Starboard of the c.g., m.
    pub y_m: f64,
}

/// Point masses under one rigid-body acceleration a(x, y) = a_z − x α_θ + y α_φ (downward):
/// each adds the D'Alembert point force −m_k a(x_k, y_k).
///
/// Kept apart from [`LoadField::points`] because these forces are linear in the three
/// accelerations: the integrator sums them from per-station moments of the masses (Σ m,
/// Σ m x, Σ m y over the masses aft of or to port of each station, and their levers), made
/// once per set of masses, so a frequency costs three complex factors per station whatever
/// the number of masses, instead of a prefix sum of the forces and a gather per station.
#[derive(Debug, Clone, Default)]
pub struct MassInertia {
    /// The masses, in c.g. axes.
    masses: Vec<InertiaMass>,
    /// Which set of masses `masses` holds: a new number each time they are set (0: none
    /// yet), so an integrator that made its station moments for them ([`MassMoments`])
    /// knows them again without comparing every mass at every frequency. A clone holds
    /// the same masses and keeps the number.
    stamp: u64,
    /// (a_z m/s², α_θ rad/s², α_φ rad/s²): a = a_z − x α_θ + y α_φ, downward positive.
    pub acc: [Complex64; 3],
}

/// Equal masses under equal accelerations, whichever set number they carry.
impl PartialEq for MassInertia {
    fn eq(&self, other: &Self) -> bool {
        self.masses == other.masses && self.acc == other.acc
    }
}

impl MassInertia {
    /// The masses, in c.g. axes.
    pub fn masses(&self) -> &[InertiaMass] {
        &self.masses
    }

    /// Sets the masses, under a new set number.
    fn set_masses(&mut self, masses: impl Iterator<Item = InertiaMass>) {
        static SETS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        self.masses.clear();
        self.masses.extend(masses);
        self.stamp = SETS.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
    }

    /// The point forces −m_k a(x_k, y_k) they stand for.
    pub fn forces(&self) -> impl Iterator<Item = PointForce> + '_ {
        self.masses
            .iter()
            .map(|m| inertia_force(self.acc, m.mass_kg, m.x_m, m.y_m))
    }
}

/// The D'Alembert force −m a(x, y) of a point mass under the rigid-body acceleration `acc`.
fn inertia_force(acc: [Complex64; 3], mass_kg: f64, x_m: f64, y_m: f64) -> PointForce {
    let a = acc[0] - acc[1] * x_m + acc[2] * y_m;
    PointForce {
        force_n: -a * mass_kg,
        x_m,
        y_m,
    }
}

/// Downward force per unit planform area plus point forces, in c.g. axes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LoadField {
    /// q = c0 + c_x x + c_y y (Pa, Pa/m, Pa/m) over the whole planform.
    pub poly: [Complex64; 3],
    /// Plane-wave pressure terms over the planform.
    pub waves: Vec<WaveTerm>,
    /// Point forces, integrated in this order.
    pub points: Vec<PointForce>,
    /// The D'Alembert inertia of the discrete masses under a rigid-body acceleration
    /// ([`add_rigid_inertia`]): more point forces, integrated after `points`.
    pub inertia: MassInertia,
    /// Magnitude of the physical terms merged into the field so far (weight and pressure that
    /// cancel in `poly`, say), N: the scale round-off in the free-end values follows.
    pub gross_n: f64,
}

impl LoadField {
    /// Empties the field for reuse, keeping its allocations and its masses (a field filled
    /// again for the same craft compares them in [`add_rigid_inertia`] and only sets their
    /// acceleration).
    pub fn clear(&mut self) {
        let zero = Complex64::new(0.0, 0.0);
        self.poly = [zero; 3];
        self.waves.clear();
        self.points.clear();
        self.inertia.acc = [zero; 3];
        self.gross_n = 0.0;
    }
}

/// The five distributions at the requested stations.
#[derive(Debug, Clone, PartialEq, Default)]
/// Complex amplitudes (static loads: real), sign conventions of the module documentation.
pub struct Sectional {
    /// Longitudinal shear V(x) at the x stations, N.
    pub shear_n: Vec<Complex64>,
    /// Longitudinal bending M(x) at the x stations (hogging positive), N·m.
    pub bending_nm: Vec<Complex64>,
    /// Torsion T(x) at the x stations (starboard-down positive), N·m.
    pub torsion_nm: Vec<Complex64>,
    /// Transverse shear V(y) at the y stations, N.
    pub transverse_shear_n: Vec<Complex64>,
    /// Transverse bending M(y) at the y stations, N·m.
    pub transverse_bending_nm: Vec<Complex64>,
}

/// Which distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadKind {
    /// Longitudinal shear force V(x), N.
    Shear,
    /// Longitudinal bending moment M(x), hogging positive, N·m.
    Bending,
    /// Torsion T(x) about the forward axis, N·m.
    Torsion,
    /// Transverse shear force V(y), N.
    TransverseShear,
    /// Transverse bending moment M(y), N·m.
    TransverseBending,
}

impl LoadKind {
    /// Every kind, in the order of the outputs' columns and of [`PerKind`].
    pub const ALL: [LoadKind; 5] = [
        LoadKind::Shear,
        LoadKind::Bending,
        LoadKind::Torsion,
        LoadKind::TransverseShear,
        LoadKind::TransverseBending,
    ];
    /// The name in summaries and summary.json keys (`transverse_shear`).
    pub fn name(self) -> &'static str {
        match self {
            LoadKind::Shear => "shear",
            LoadKind::Bending => "bending",
            LoadKind::Torsion => "torsion",
            LoadKind::TransverseShear => "transverse_shear",
            LoadKind::TransverseBending => "transverse_bending",
        }
    }
    /// The name in CSV column headers (`bending_moment_lbft`).
    pub fn column_name(self) -> &'static str {
        match self {
            LoadKind::Shear => "shear",
            LoadKind::Bending => "bending_moment",
            LoadKind::Torsion => "torsion",
            LoadKind::TransverseShear => "transverse_shear",
            LoadKind::TransverseBending => "transverse_bending_moment",
        }
    }
    /// Whether the load is given at the transverse (y) stations.
    pub fn is_transverse(self) -> bool {
        matches!(
            self,
            LoadKind::TransverseShear | LoadKind::TransverseBending
        )
    }
    /// Its dimension: force (shears) or moment (bending, torsion).
    pub fn dim(self) -> crate::units::Dim {
        match self {
            LoadKind::Shear | LoadKind::TransverseShear => crate::units::Dim::Force,
            _ => crate::units::Dim::Moment,
        }
    }
}

impl Sectional {
    /// The distribution of `kind`.
    pub fn get(&self, kind: LoadKind) -> &[Complex64] {
        match kind {
            LoadKind::Shear => &self.shear_n,
            LoadKind::Bending => &self.bending_nm,
            LoadKind::Torsion => &self.torsion_nm,
            LoadKind::TransverseShear => &self.transverse_shear_n,
            LoadKind::TransverseBending => &self.transverse_bending_nm,
        }
    }
}

/// Stations along (x) and across (y) the hull, in c.g. axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Stations {
    /// Longitudinal stations, forward of the c.g., m.
    pub x_m: Vec<f64>,
    /// Transverse stations, starboard of the c.g., m.
    pub y_m: Vec<f64>,
}

/// How the user asks for stations: counts of evenly spaced stations or explicit lists
/// (user axes: x from the aft edge, y from the centreline).
#[derive(Debug, Clone, PartialEq)]
pub enum StationSpec {
    /// Evenly spaced stations, both ends included.
    Count {
        /// Number of stations along the hull (2 to 1001).
        along: usize,
        /// Number of stations across the hull (2 to 1001).
        across: usize,
    },
    /// Explicit stations.
    List {
        /// Forward of the cushion's aft edge, m (0 to the cushion length).
        x_from_aft_m: Vec<f64>,
        /// Starboard of the centreline, m (within half the beam).
        y_m: Vec<f64>,
    },
}

impl Default for StationSpec {
    fn default() -> Self {
        StationSpec::Count {
            along: 41,
            across: 21,
        }
    }
}

/// The station counts accepted along and across: both free ends at least; at most 1001,
/// finer than any structural drawing needs (run time is linear in the count).
pub const STATION_COUNTS: std::ops::RangeInclusive<usize> = 2..=1001;

impl Stations {
    /// Builds stations for a configuration. Evenly spaced counts always include both ends,
    /// the c.g. and the mid-section (mid-length, centreline).
    pub fn new(cfg: &Configuration, spec: &StationSpec) -> Result<Stations> {
        let pf = &cfg.planform;
        let (l, b) = (pf.length_m(), pf.beam_m());
        let (mut xs, mut ys): (Vec<f64>, Vec<f64>) = match spec {
            StationSpec::Count { along, across } => {
                if !STATION_COUNTS.contains(along) || !STATION_COUNTS.contains(across) {
                    return Err(Error::Argument {
                        argument: "stations",
                        message: format!(
                            "station counts must be from 2 (both ends) to {}; got {along} along and {across} across",
                            STATION_COUNTS.end()
                        ),
                    });
                }
                let mut xs: Vec<f64> = (0..*along)
                    .map(|i| l * i as f64 / (*along - 1) as f64)
                    .collect();
                xs.push(cfg.cg_from_aft_m);
                xs.push(l / 2.0);
                let mut ys: Vec<f64> = (0..*across)
                    .map(|i| -b / 2.0 + b * i as f64 / (*across - 1) as f64)
                    .collect();
                ys.push(0.0);
                ys.push(cfg.cg_y_m);
                (xs, ys)
            }
            StationSpec::List { x_from_aft_m, y_m } => {
                if x_from_aft_m.is_empty() || y_m.is_empty() {
                    return Err(Error::Argument {
                        argument: "stations",
                        message: "the station list is empty: give at least one station along and one across the hull".into(),
                    });
                }
                for &x in x_from_aft_m {
                    if !(x.is_finite() && (-1e-9..=l + 1e-9).contains(&x)) {
                        return Err(Error::Argument {
                            argument: "stations",
                            message: format!(
                                "station x = {x:.4} m lies outside the hull (0 to {l:.4} m from the aft edge)"
                            ),
                        });
                    }
                }
                for &y in y_m {
                    if !(y.is_finite() && y.abs() <= b / 2.0 + 1e-9) {
                        return Err(Error::Argument {
                            argument: "stations",
                            message: format!(
                                "station y = {y:.4} m lies outside the hull (±{:.4} m from the centreline)",
                                b / 2.0
                            ),
                        });
                    }
                }
                (x_from_aft_m.clone(), y_m.clone())
            }
        };
        let tidy = |v: &mut Vec<f64>, span: f64| {
            v.sort_by(f64::total_cmp);
            v.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * span);
        };
        tidy(&mut xs, l);
        tidy(&mut ys, b);
        Ok(Stations {
            x_m: xs
                .iter()
                .map(|x| (x - cfg.cg_from_aft_m).clamp(pf.x_aft_m, pf.x_fwd_m))
                .collect(),
            y_m: ys
                .iter()
                .map(|y| (y - cfg.cg_y_m).clamp(pf.y_port_m, pf.y_stbd_m))
                .collect(),
        })
    }

    /// Stations at the free ends only, for closure checks.
    pub fn ends(pf: &Planform) -> Stations {
        Stations {
            x_m: vec![pf.x_aft_m, pf.x_fwd_m],
            y_m: vec![pf.y_port_m, pf.y_stbd_m],
        }
    }

    /// Index of the station nearest the mid-length (user axes x = L/2).
    pub fn mid_index(&self, cfg: &Configuration) -> usize {
        let mid = cfg.planform.length_m() / 2.0 - cfg.cg_from_aft_m;
        nearest(&self.x_m, mid)
    }

    /// Index of the transverse station nearest the centreline.
    pub fn centreline_index(&self, cfg: &Configuration) -> usize {
        nearest(&self.y_m, -cfg.cg_y_m)
    }
}

fn nearest(v: &[f64], t: f64) -> usize {
    v.iter()
        .enumerate()
        .min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs()))
        .map(|(i, _)| i)
        .unwrap_or(0)
}

/// The station factors of the polynomial part of a field along one direction (Eqs. 18–28
/// for q = c0 + c1 s): with d = s − s0 the distance from the edge, V = a d + b d (s + s0)/2
/// and M = a d²/2 + b d² (s + 2 s0)/6, so per station [d, d (s + s0)/2, d²/2, d² (s + 2s0)/6].
fn poly_factors(d: &[f64], s: &[f64], s0: f64) -> [Vec<f64>; 4] {
    let f = |g: &dyn Fn(f64, f64) -> f64| padded(d.iter().zip(s).map(|(&d, &s)| g(d, s)));
    [
        f(&|d, _| d),
        f(&|d, s| d * (s + s0) / 2.0),
        f(&|d, _| d * d / 2.0),
        f(&|d, s| d * d * (s + 2.0 * s0) / 6.0),
    ]
}

/// Stations per block of the station loops (four f64 to an AVX2 register).
pub const LANES: usize = 4;

/// `n` rounded up to whole blocks of [`LANES`]: the length of every per-station table of
/// the integrator (and of the spectral sums it adds into), the stations past `n` zero, so
/// the squaring loop runs whole blocks only and needs no mask for a last, overlapping one.
pub fn padded_len(n: usize) -> usize {
    n.div_ceil(LANES) * LANES
}

/// The values, then zeros up to [`padded_len`].
fn padded(values: impl ExactSizeIterator<Item = f64>) -> Vec<f64> {
    let n = values.len();
    let mut v = Vec::with_capacity(padded_len(n));
    v.extend(values);
    v.resize(padded_len(n), 0.0);
    v
}

/// The one integrator: a load field → V, M, T along and V, M across, at the stations.
pub fn integrate(field: &LoadField, pf: &Planform, st: &Stations) -> Sectional {
    let mut integrator = Integrator::new(pf, st);
    integrator.integrate_into(field, None);
    integrator.out.to_sectional()
}

/// The station factors of one plane-wave term e^{−ik_x x} (and e^{−ik_y y}) measured from
/// the planform's aft (port) edge: E0 = ∫_0^d e^{−ik_x ξ} dξ = d φ1(−ik_x d) and
/// E1 = ∫_0^d (d − ξ) e^{−ik_x ξ} dξ = d² φ2(−ik_x d) at each station's distance d from the
/// edge. F0 and F1 of the module's integrals are these times the phase e^{−ik_x x0} at the
/// edge ([`WavePhases`]). They depend on the wave numbers and the edge distances only — not
/// on speed, nor on the weight condition, which moves the c.g. axes but not the stations
/// along the hull — so every condition of one sea state and heading shares them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationWaves {
    /// Re E0, Im E0, Re E1, Im E1 along (`nx` values each, the stations' count padded to
    /// whole blocks with zeros: [`padded_len`]), then the same across: one allocation per
    /// wave term (a mission keeps one per frequency and group).
    data: Vec<f64>,
    nx: usize,
}

/// The factors of one plane-wave term that depend on where the planform lies in c.g. axes:
/// the phases e^{−ik_x x0}, e^{−ik_y y0} at the aft and port edges, and the integrals across
/// the other direction, Y0 = ∫ e^{−ik_y y} dy, Y1 = ∫ y e^{−ik_y y} dy (about the c.g.) and
/// X0 = ∫ e^{−ik_x x} dx.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WavePhases {
    x: Complex64,
    y: Complex64,
    yf0: Complex64,
    yf1: Complex64,
    xf0: Complex64,
}

impl WavePhases {
    /// The factors of wave numbers (k_x, k_y) on planform `pf` (c.g. axes).
    pub fn new(pf: &Planform, kx: f64, ky: f64) -> WavePhases {
        let (x0, x1, y0, y1) = (pf.x_aft_m, pf.x_fwd_m, pf.y_port_m, pf.y_stbd_m);
        let (yf0, yf1) = f01(ky, y0, y1);
        WavePhases {
            x: Complex64::from_polar(1.0, -kx * x0),
            y: Complex64::from_polar(1.0, -ky * y0),
            yf0,
            yf1: yf0 * y1 - yf1,
            xf0: f0(kx, x0, x1),
        }
    }
}

/// What the integrator needs of one wave term of a field: its station factors (shared) and
/// its phases on this planform.
#[derive(Debug, Clone, Copy)]
pub struct WaveFactors<'a> {
    /// The station factors, from the edges.
    pub stations: &'a StationWaves,
    /// The planform's phases.
    pub phases: WavePhases,
}

/// (E0, E1) per station, structure of arrays: a view of [`StationWaves`].
#[derive(Debug, Clone, Copy)]
struct Soa2<'a> {
    f0_re: &'a [f64],
    f0_im: &'a [f64],
    f1_re: &'a [f64],
    f1_im: &'a [f64],
}

impl<'a> Soa2<'a> {
    /// The view of `data`, four runs of `n` values.
    fn of(data: &'a [f64], n: usize) -> Soa2<'a> {
        let (f0_re, rest) = data.split_at(n);
        let (f0_im, rest) = rest.split_at(n);
        let (f1_re, f1_im) = rest.split_at(n);
        Soa2 {
            f0_re,
            f0_im,
            f1_re,
            f1_im: &f1_im[..n],
        }
    }
}

/// Appends (E0, E1) of wavenumber `k` at the edge distances `d` to `out` (four runs of
/// [`padded_len`]`(d.len())` values, zeros past the stations: Re E0, Im E0, Re E1, Im E1),
/// written once into the spare capacity: a zeroed buffer first was 1 % of the seaway
/// pass's instructions (callgrind counts the zeroing byte by byte), a buffer of pairs
/// copied over 0.4 %. The stations' (φ1, φ2) come from the unbranched form
/// ([`phi12_imag_unbranched`]: [`f01_from`]'s closed forms, its sine within 2 ulp of the C
/// library's) in a loop that vectorises (in the AVX2 build where the CPU has it): it was
/// most of the tables' cost, one call per station. A table with any |k d| past the
/// sine's reduction limit takes `f01_from` station by station.
fn push_soa2(out: &mut Vec<f64>, k: f64, d: &[f64], wide: bool) {
    let n = padded_len(d.len());
    out.reserve(4 * n);
    let spare = &mut out.spare_capacity_mut()[..4 * n];
    let (f0_re, rest) = spare.split_at_mut(n);
    let (f0_im, rest) = rest.split_at_mut(n);
    let (f1_re, f1_im) = rest.split_at_mut(n);
    let runs = [f0_re, f0_im, f1_re, f1_im];
    let reduced = d.iter().all(|&d| (k * d).abs() < REDUCTION_LIMIT);
    #[cfg(target_arch = "x86_64")]
    if wide && reduced {
        // SAFETY: `wide` is true only where the CPU reports AVX2 and FMA (`wide_available`).
        unsafe { station_waves_avx2(runs, k, d) };
    } else {
        station_waves(runs, k, d, reduced);
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = wide;
        station_waves(runs, k, d, reduced);
    }
    let len = out.len() + 4 * n;
    // SAFETY: `station_waves` wrote all 4n values past the old length (four runs of n, one
    // value per station or padding in each), within the capacity reserved above.
    unsafe { out.set_len(len) };
}

/// The four runs of [`push_soa2`]: (E0, E1) at the stations `d`, zeros after;
/// `unbranched`: every |k d| is within the sine's reduction limit.
#[inline(always)]
fn station_waves(runs: [&mut [MaybeUninit<f64>]; 4], k: f64, d: &[f64], unbranched: bool) {
    let [f0_re, f0_im, f1_re, f1_im] = runs;
    let one = Complex64::new(1.0, 0.0);
    let stations = d.len();
    let (s0r, p0r) = f0_re.split_at_mut(stations);
    let (s0i, p0i) = f0_im.split_at_mut(stations);
    let (s1r, p1r) = f1_re.split_at_mut(stations);
    let (s1i, p1i) = f1_im.split_at_mut(stations);
    for ((((o0r, o0i), o1r), o1i), &d) in s0r.iter_mut().zip(s0i).zip(s1r).zip(s1i).zip(d) {
        let (e0, e1) = if unbranched {
            f01_of(one, d, phi12_imag_unbranched(k * d))
        } else {
            f01_from(one, k, d)
        };
        o0r.write(e0.re);
        o0i.write(e0.im);
        o1r.write(e1.re);
        o1i.write(e1.im);
    }
    for pad in [p0r, p0i, p1r, p1i] {
        pad.iter_mut().for_each(|v| {
            v.write(0.0);
        });
    }
}

/// [`station_waves`] (unbranched) compiled for AVX2 and FMA (no contraction: the same bits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn station_waves_avx2(runs: [&mut [MaybeUninit<f64>]; 4], k: f64, d: &[f64]) {
    station_waves(runs, k, d, true)
}

impl StationWaves {
    /// The factors of wave numbers (k_x, k_y) at the integrator's edge distances.
    pub fn new(integrator: &Integrator, kx: f64, ky: f64) -> StationWaves {
        let (nx, ny) = (
            padded_len(integrator.dx.len()),
            padded_len(integrator.dy.len()),
        );
        let mut data = Vec::with_capacity(4 * (nx + ny));
        push_soa2(&mut data, kx, &integrator.dx, integrator.wide);
        push_soa2(&mut data, ky, &integrator.dy, integrator.wide);
        StationWaves { data, nx }
    }

    /// [`StationWaves::new`] with the along half taken from `mirror`, the table of
    /// (±k_x, any k_y) at the same edge distances: copied, or conjugated when its k_x is
    /// −k_x (`conjugate`). E(−k) = conj E(k) to the bit (φ1, φ2 of −t are the conjugates of
    /// those of t in both branches of [`phi12_imag`](crate::dynamics::integrals::phi12_imag)),
    /// so this is the table `new` makes, a zero's sign aside; only the across half is computed.
    pub fn with_along(
        integrator: &Integrator,
        mirror: &StationWaves,
        conjugate: bool,
        ky: f64,
    ) -> StationWaves {
        let (nx, ny) = (
            padded_len(integrator.dx.len()),
            padded_len(integrator.dy.len()),
        );
        assert_eq!(mirror.nx, nx, "the mirror's stations are these");
        // Built by copying, not zeroed first (callgrind counts a zeroing `rep stosb` byte
        // by byte; the copy is the work).
        let mut data = Vec::with_capacity(4 * (nx + ny));
        data.extend_from_slice(&mirror.data[..4 * nx]);
        if conjugate && nx > 0 {
            // Runs: Re E0, Im E0, Re E1, Im E1.
            for run in data.chunks_exact_mut(nx).skip(1).step_by(2) {
                run.iter_mut().for_each(|v| *v = -*v);
            }
        }
        push_soa2(&mut data, ky, &integrator.dy, integrator.wide);
        StationWaves { data, nx }
    }

    /// The bytes of values the table holds (its padding included): what a cache of tables
    /// counts against its budget.
    pub fn bytes(&self) -> usize {
        std::mem::size_of::<f64>() * self.data.len()
    }

    fn along(&self) -> Soa2<'_> {
        Soa2::of(&self.data[..4 * self.nx], self.nx)
    }

    fn across(&self) -> Soa2<'_> {
        let rest = &self.data[4 * self.nx..];
        Soa2::of(rest, rest.len() / 4)
    }
}

/// The five distributions as structure of arrays (real and imaginary parts apart), per
/// load kind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SectionalSoa {
    /// Real parts per kind per station (N or N·m).
    pub re: PerKind<Vec<f64>>,
    /// Imaginary parts per kind per station.
    pub im: PerKind<Vec<f64>>,
}

impl SectionalSoa {
    /// The same distributions as complex vectors.
    pub fn to_sectional(&self) -> Sectional {
        let c = |k: LoadKind| -> Vec<Complex64> {
            self.re[k]
                .iter()
                .zip(&self.im[k])
                .map(|(&r, &i)| Complex64::new(r, i))
                .collect()
        };
        Sectional {
            shear_n: c(LoadKind::Shear),
            bending_nm: c(LoadKind::Bending),
            torsion_nm: c(LoadKind::Torsion),
            transverse_shear_n: c(LoadKind::TransverseShear),
            transverse_bending_nm: c(LoadKind::TransverseBending),
        }
    }
}

/// The integrator prepared for one planform and one set of stations: the station distances
/// from the edges and the sums that do not depend on the field, with the output buffers.
/// [`integrate`] is this, built and run once; the spectral kernel keeps one per geometry and
/// runs it once per frequency without allocating.
///
/// The arithmetic per station is the closed form term by term in a fixed order (polynomial,
/// wave terms, point forces in field order, the rigidly accelerated masses), the same for
/// every caller; only station-independent factors are hoisted, and the loops run over
/// stations so they vectorise.
#[derive(Debug, Clone)]
pub struct Integrator {
    pf: Planform,
    x: Vec<f64>,
    dx: Vec<f64>,
    y: Vec<f64>,
    dy: Vec<f64>,
    /// The polynomial part's station factors along: d, d (x + x0)/2, d²/2, d² (x + 2x0)/6
    /// (d = x − x0); across likewise in y ([`poly_factors`]).
    xp: [Vec<f64>; 4],
    yp: [Vec<f64>; 4],
    /// The result of the last `integrate_into`.
    pub out: SectionalSoa,
    own_factors: Vec<StationWaves>,
    /// Where the last field's point forces stood, and which lie aft of / to port of each
    /// station (rebuilt only when the positions change: one craft's masses stay put).
    points: PointOrder,
    /// Prefix sums of the point forces, in the order of `points` (scratch, reused).
    sums: PointSums,
    /// The station moments of the last field's rigidly accelerated masses.
    masses: MassMoments,
    /// Whether the station loops run in their AVX2 + FMA build (the CPU has both).
    wide: bool,
}

/// Whether this CPU runs AVX2 and FMA code (checked once by the standard library, then
/// cached): the station loops' wide build needs both.
pub fn wide_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The point forces' positions sorted along x and across y, and per station the number of
/// them (in that order) that lie aft of it (to port of it): the forces acting on the part
/// of the hull aft of a station are a prefix of the sorted list, so the loads of every
/// point force at every station are prefix sums, O(points + stations) instead of
/// O(points × stations).
#[derive(Debug, Clone, Default)]
struct PointOrder {
    /// (x, y) of each point as last seen, bit for bit.
    at: Vec<(u64, u64)>,
    /// Point indices by increasing x (by y for `by_y`); ties in field order.
    by_x: Vec<usize>,
    by_y: Vec<usize>,
    /// Per longitudinal (transverse) station: how many of `by_x` (`by_y`) lie aft (port).
    count_x: Vec<usize>,
    count_y: Vec<usize>,
}

/// Prefix sums of the sorted point forces F, F·x_p and F·y_p (the first entry is 0).
#[derive(Debug, Clone, Default)]
struct PointSums {
    f: Vec<Complex64>,
    fx: Vec<Complex64>,
    fy: Vec<Complex64>,
}

impl PointSums {
    #[inline(always)]
    fn fill(&mut self, points: &[PointForce], order: &[usize]) {
        let zero = Complex64::new(0.0, 0.0);
        // Sized once per craft, then written in place (no push per point and frequency).
        let n = order.len() + 1;
        for v in [&mut self.f, &mut self.fx, &mut self.fy] {
            v.resize(n, zero);
        }
        let (sf, sfx, sfy) = (&mut self.f[..n], &mut self.fx[..n], &mut self.fy[..n]);
        let (mut f, mut fx, mut fy) = (zero, zero, zero);
        sf[0] = zero;
        sfx[0] = zero;
        sfy[0] = zero;
        for (j, &i) in order.iter().enumerate() {
            let p = &points[i];
            f += p.force_n;
            fx += p.force_n * p.x_m;
            fy += p.force_n * p.y_m;
            sf[j + 1] = f;
            sfx[j + 1] = fx;
            sfy[j + 1] = fy;
        }
    }
}

/// Per station, the moments of the rigidly accelerated masses ([`MassInertia`]) that act
/// on the part of the hull aft of it (to port of it), by the same rule as [`PointOrder`].
/// With w_k = (−m_k, m_k x_k, −m_k y_k), the force of mass k is Σ_i a_i w_ki, so along the
/// hull V = Σ_i a_i v_i, M = Σ_i a_i m_i, T = Σ_i a_i t_i with v_i = Σ_k w_ki,
/// m_i = Σ_k w_ki (x − x_k), t_i = Σ_k w_ki y_k, and across V = Σ_i a_i sv_i,
/// M = Σ_i a_i sm_i with sv_i = Σ_k w_ki, sm_i = Σ_k w_ki (y − y_k).
#[derive(Debug, Clone, Default)]
struct MassMoments {
    /// (m, x, y) of each mass they were made for, bit for bit, and the station counts.
    at: Vec<[u64; 3]>,
    stations: (usize, usize),
    /// The number of the last set of masses ([`MassInertia`]) found to be `at` (0: none):
    /// that set needs no comparison again.
    stamp: u64,
    v: [Vec<f64>; 3],
    m: [Vec<f64>; 3],
    t: [Vec<f64>; 3],
    sv: [Vec<f64>; 3],
    sm: [Vec<f64>; 3],
}

impl MassMoments {
    /// Brings the moments up to date with the masses of `inertia` at the integrator's
    /// stations.
    fn update(&mut self, inertia: &MassInertia, x: &[f64], x0: f64, y: &[f64], y0: f64) {
        let stations = (x.len(), y.len());
        if self.stamp == inertia.stamp && self.stations == stations {
            return;
        }
        // Another set (the next condition's field, say): the same masses keep the moments.
        let masses = &inertia.masses;
        self.stamp = inertia.stamp;
        let at = |m: &InertiaMass| [m.mass_kg.to_bits(), m.x_m.to_bits(), m.y_m.to_bits()];
        if self.stations == stations
            && self.at.len() == masses.len()
            && self.at.iter().zip(masses).all(|(a, m)| *a == at(m))
        {
            return;
        }
        self.at = masses.iter().map(at).collect();
        self.stations = stations;
        let w = |m: &InertiaMass| [-m.mass_kg, m.mass_kg * m.x_m, -(m.mass_kg * m.y_m)];
        // At the free end itself nothing lies aft, even a mass standing on the edge; a mass
        // exactly at a station counts as aft of it.
        let acting = |s: f64, s0: f64, sk: f64| s > s0 && sk <= s;
        // Per station s of `stations` (edge s0, mass position `key`): Σ over the acting
        // masses of w_ki g(s, m), for i = 0, 1, 2.
        let moments = |stations: &[f64],
                       s0: f64,
                       key: fn(&InertiaMass) -> f64,
                       g: &dyn Fn(f64, &InertiaMass) -> f64|
         -> [Vec<f64>; 3] {
            std::array::from_fn(|i| {
                let at_station = |s: f64| {
                    masses
                        .iter()
                        .filter(|m| acting(s, s0, key(m)))
                        .map(|m| w(m)[i] * g(s, m))
                        .sum::<f64>()
                };
                padded(stations.iter().map(|&s| at_station(s)))
            })
        };
        let along: fn(&InertiaMass) -> f64 = |m| m.x_m;
        let across: fn(&InertiaMass) -> f64 = |m| m.y_m;
        self.v = moments(x, x0, along, &|_, _| 1.0);
        self.m = moments(x, x0, along, &|s, m| s - m.x_m);
        self.t = moments(x, x0, along, &|_, m| m.y_m);
        self.sv = moments(y, y0, across, &|_, _| 1.0);
        self.sm = moments(y, y0, across, &|s, m| s - m.y_m);
    }
}

impl PointOrder {
    /// Brings the order up to date with `points` at the integrator's stations.
    fn update(&mut self, points: &[PointForce], x: &[f64], x0: f64, y: &[f64], y0: f64) {
        let same = self.at.len() == points.len()
            && self
                .at
                .iter()
                .zip(points)
                .all(|(a, p)| *a == (p.x_m.to_bits(), p.y_m.to_bits()));
        if same && self.count_x.len() == x.len() && self.count_y.len() == y.len() {
            return;
        }
        self.at = points
            .iter()
            .map(|p| (p.x_m.to_bits(), p.y_m.to_bits()))
            .collect();
        let sorted = |key: fn(&PointForce) -> f64| {
            let mut o: Vec<usize> = (0..points.len()).collect();
            o.sort_by(|&a, &b| key(&points[a]).total_cmp(&key(&points[b])));
            o
        };
        self.by_x = sorted(|p| p.x_m);
        self.by_y = sorted(|p| p.y_m);
        // At the free end itself nothing lies aft, even a force standing on the edge; a
        // force exactly at a station counts as aft of it.
        let count = |order: &[usize], s: f64, s0: f64, key: fn(&PointForce) -> f64| {
            if s > s0 {
                order.partition_point(|&i| key(&points[i]) <= s)
            } else {
                0
            }
        };
        self.count_x = x
            .iter()
            .map(|&s| count(&self.by_x, s, x0, |p| p.x_m))
            .collect();
        self.count_y = y
            .iter()
            .map(|&s| count(&self.by_y, s, y0, |p| p.y_m))
            .collect();
    }
}

impl Integrator {
    /// The integrator for planform `pf` at stations `st` (c.g. axes).
    pub fn new(pf: &Planform, st: &Stations) -> Integrator {
        let (x0, y0) = (pf.x_aft_m, pf.y_port_m);
        Integrator {
            pf: *pf,
            x: st.x_m.clone(),
            dx: st.x_m.iter().map(|x| x - x0).collect(),
            y: st.y_m.clone(),
            dy: st.y_m.iter().map(|y| y - y0).collect(),
            xp: Default::default(),
            yp: Default::default(),
            out: SectionalSoa::default(),
            own_factors: Vec::new(),
            points: PointOrder::default(),
            sums: PointSums::default(),
            masses: MassMoments::default(),
            wide: wide_available(),
        }
        .with_poly_factors()
    }

    fn with_poly_factors(mut self) -> Integrator {
        self.xp = poly_factors(&self.dx, &self.x, self.pf.x_aft_m);
        self.yp = poly_factors(&self.dy, &self.y, self.pf.y_port_m);
        self
    }

    /// [`Integrator::new`] with each station's distance from the aft and port edges given
    /// (`dx[i]` for `st.x_m[i]`, `dy[j]` for `st.y_m[j]`), as measured in the user's axes:
    /// then they are the same to the bit for every weight condition, whose c.g. axes differ,
    /// and one [`StationWaves`] table serves them all.
    ///
    /// # Panics
    /// If the distance lists do not match the stations in length.
    pub fn with_edge_distances(pf: &Planform, st: &Stations, dx: &[f64], dy: &[f64]) -> Integrator {
        assert!(
            dx.len() == st.x_m.len() && dy.len() == st.y_m.len(),
            "one distance per station"
        );
        let mut i = Integrator::new(pf, st);
        i.dx = dx.to_vec();
        i.dy = dy.to_vec();
        i.with_poly_factors()
    }

    /// Each station's distance from the aft edge (longitudinal) and the port edge
    /// (transverse), m: what its [`StationWaves`] depend on.
    pub fn edge_distances(&self) -> (&[f64], &[f64]) {
        (&self.dx, &self.dy)
    }

    /// Station counts (along, across).
    pub fn len(&self) -> (usize, usize) {
        (self.x.len(), self.y.len())
    }

    /// Integrates `field` into `self.out`. `factors`: the [`WaveFactors`] of each of the
    /// field's wave terms for this integrator, if the caller holds them; otherwise they are
    /// computed here.
    ///
    /// The station loops are compiled twice: for the baseline x86-64 (SSE2, two stations per
    /// instruction) and with AVX2 and FMA (four), chosen at run time (`self.wide`). Their
    /// fused multiply-adds are written out (`mul_add`, rounded once): one instruction in the
    /// wide build, the C library's `fma` (also rounded once) in the baseline one, so both
    /// builds give the same bits on every machine.
    pub fn integrate_into(&mut self, field: &LoadField, factors: Option<&[WaveFactors<'_>]>) {
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` is set only where the CPU reports AVX2 and FMA (`wide_available`).
            return unsafe { self.integrate_into_avx2(field, factors) };
        }
        self.integrate_into_body(field, factors)
    }

    /// [`Integrator::integrate_into`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn integrate_into_avx2(&mut self, field: &LoadField, factors: Option<&[WaveFactors<'_>]>) {
        self.integrate_into_body(field, factors)
    }

    /// Adds one component's terms of the spectral moments of the field's loads,
    /// m0 += w |H|² and m2 += w |H|² ω_e² at every station (`m0`, `m2` per kind, as many as
    /// the stations rounded up to whole blocks, [`padded_len`]: the sums past the stations
    /// get +0), squaring each value in the pass that computes it: nothing is stored
    /// and nothing read back. The operations and their order are those of `integrate_into`
    /// followed by `stats::Moments::add`, so the same bits. Only for the seaway field (one
    /// wave term, rigidly accelerated masses, no point forces); any other field returns
    /// false with nothing done, and the caller integrates it and squares `out`.
    pub fn try_add_squares(
        &mut self,
        field: &LoadField,
        factors: &WaveFactors<'_>,
        spectral: (f64, f64),
        m0: &mut PerKind<Vec<f64>>,
        m2: &mut PerKind<Vec<f64>>,
    ) -> bool {
        let one_pass =
            field.points.is_empty() && !field.inertia.masses.is_empty() && field.waves.len() == 1;
        if !one_pass {
            return false;
        }
        // The loop runs over the sums' length: a sum short of the stations would leave
        // stations out without a word, one longer than the tables would read past them.
        let (nx, ny) = self.len();
        for k in LoadKind::ALL {
            let n = padded_len(if k.is_transverse() { ny } else { nx });
            assert!(
                m0[k].len() == n && m2[k].len() == n,
                "one spectral sum per station, padded to whole blocks"
            );
        }
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` is set only where the CPU reports AVX2 and FMA (`wide_available`).
            unsafe { self.add_squares_avx2(field, factors, spectral, m0, m2) };
            return true;
        }
        self.add_squares_body(field, factors, spectral, m0, m2);
        true
    }

    /// [`Integrator::try_add_squares`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn add_squares_avx2(
        &mut self,
        field: &LoadField,
        factors: &WaveFactors<'_>,
        spectral: (f64, f64),
        m0: &mut PerKind<Vec<f64>>,
        m2: &mut PerKind<Vec<f64>>,
    ) {
        self.add_squares_body(field, factors, spectral, m0, m2)
    }

    #[inline(always)]
    fn add_squares_body(
        &mut self,
        field: &LoadField,
        factors: &WaveFactors<'_>,
        spectral: (f64, f64),
        m0: &mut PerKind<Vec<f64>>,
        m2: &mut PerKind<Vec<f64>>,
    ) {
        let (x0, y0) = (self.pf.x_aft_m, self.pf.y_port_m);
        self.masses.update(&field.inertia, &self.x, x0, &self.y, y0);
        // Per kind, the sums (m0, m2) stand where the one-pass route stores (re, im).
        let [v0, b0, t0, sv0, sb0] = m0.0.each_mut().map(|v| &mut v[..]);
        let [v2, b2, t2, sv2, sb2] = m2.0.each_mut().map(|v| &mut v[..]);
        let f = factors;
        self.along_fused::<true>(field, f, spectral, [(v0, v2), (b0, b2), (t0, t2)]);
        self.across_fused::<true>(field, f, spectral, [(sv0, sv2), (sb0, sb2)]);
    }

    #[inline(always)]
    fn integrate_into_body(&mut self, field: &LoadField, factors: Option<&[WaveFactors<'_>]>) {
        if factors.is_none() {
            let own: Vec<StationWaves> = field
                .waves
                .iter()
                .map(|w| StationWaves::new(self, w.kx_rad_per_m, w.ky_rad_per_m))
                .collect();
            self.own_factors = own;
        }
        // The result is written through a moved-out buffer so the stages below can borrow
        // the integrator's tables (and its own factors) while they fill it.
        let mut out = std::mem::take(&mut self.out);
        let own: Vec<WaveFactors<'_>>;
        let factors = match factors {
            Some(f) => f,
            None => {
                own = self
                    .own_factors
                    .iter()
                    .zip(&field.waves)
                    .map(|(s, w)| WaveFactors {
                        stations: s,
                        phases: WavePhases::new(&self.pf, w.kx_rad_per_m, w.ky_rad_per_m),
                    })
                    .collect();
                &own
            }
        };
        assert_eq!(
            factors.len(),
            field.waves.len(),
            "one factor table per wave"
        );
        let (nx, ny) = self.len();
        for k in LoadKind::ALL {
            let n = if k.is_transverse() { ny } else { nx };
            out.re[k].resize(n, 0.0);
            out.im[k].resize(n, 0.0);
        }
        let (x0, y0) = (self.pf.x_aft_m, self.pf.y_port_m);
        let points = !field.points.is_empty();
        if points {
            self.points.update(&field.points, &self.x, x0, &self.y, y0);
        }
        let masses = !field.inertia.masses.is_empty();
        if masses {
            self.masses.update(&field.inertia, &self.x, x0, &self.y, y0);
        }
        if masses && !points && field.waves.len() == 1 {
            // The seaway field's case: one pass per distribution.
            let [vr, mr, tr, svr, smr] = out.re.0.each_mut().map(|v| &mut v[..]);
            let [vi, mi, ti, svi, smi] = out.im.0.each_mut().map(|v| &mut v[..]);
            let (f, none) = (&factors[0], (0.0, 0.0));
            self.along_fused::<false>(field, f, none, [(vr, vi), (mr, mi), (tr, ti)]);
            self.across_fused::<false>(field, f, none, [(svr, svi), (smr, smi)]);
            self.out = out;
            return;
        }
        let mut sums = std::mem::take(&mut self.sums);
        self.along_distributed(field, factors, &mut out);
        if points {
            sums.fill(&field.points, &self.points.by_x);
            self.along_points(&sums, &mut out);
        }
        if masses {
            self.along_masses(field.inertia.acc, &mut out);
        }
        self.across(field, factors, &mut out);
        if points {
            sums.fill(&field.points, &self.points.by_y);
            self.across_points(&sums, &mut out);
        }
        if masses {
            self.across_masses(field.inertia.acc, &mut out);
        }
        self.sums = sums;
        self.out = out;
    }

    /// Shear, bending and torsion along the hull (rows 0–2 of `out`) of the field's
    /// distributed pressure: its linear polynomial and its wave terms, overwriting `out`.
    #[inline(always)]
    fn along_distributed(
        &self,
        field: &LoadField,
        factors: &[WaveFactors<'_>],
        out: &mut SectionalSoa,
    ) {
        let nx = self.x.len();
        // Every buffer sliced to the station count, so the loops below carry no bounds
        // checks and vectorise (the arithmetic per station is unchanged).
        let [vr, mr, tr, _, _] = &mut out.re.0;
        let [vi, mi, ti, _, _] = &mut out.im.0;
        let (vr, mr, tr) = (&mut vr[..nx], &mut mr[..nx], &mut tr[..nx]);
        let (vi, mi, ti) = (&mut vi[..nx], &mut mi[..nx], &mut ti[..nx]);

        // Along: V = a0 d + c_x B d (x + x0)/2, M = a0 d²/2 + c_x B d² (x + 2x0)/6,
        // T = (c0 S_y1 + c_y S_y2) d + c_x S_y1 d (x + x0)/2, a0 = c0 B + c_y S_y1.
        let [a0, cxb, t0, cxs] = self.along_poly(field);
        // In real arithmetic over the station factors, so the loop vectorises. The first
        // wave term (the seaway field's only one) is added in the same pass: the same
        // operations in the same order as a pass of its own, one store per output.
        let [p1, p2, q1, q2] = &self.xp;
        let (p1, p2, q1, q2) = (&p1[..nx], &p2[..nx], &q1[..nx], &q2[..nx]);
        let mut waves = field.waves.iter().zip(factors);
        if let Some((w, f)) = waves.next() {
            let (a, b) = along_wave(w, f);
            let e = f.stations.along();
            let (e0r, e0i) = (&e.f0_re[..nx], &e.f0_im[..nx]);
            let (e1r, e1i) = (&e.f1_re[..nx], &e.f1_im[..nx]);
            for s in 0..nx {
                let (p1, p2, q1, q2) = (p1[s], p2[s], q1[s], q2[s]);
                let (e0r, e0i, e1r, e1i) = (e0r[s], e0i[s], e1r[s], e1i[s]);
                (vr[s], vi[s]) = poly_and_wave((a0, p1), (cxb, p2), a, (e0r, e0i));
                (mr[s], mi[s]) = poly_and_wave((a0, q1), (cxb, q2), a, (e1r, e1i));
                (tr[s], ti[s]) = poly_and_wave((t0, p1), (cxs, p2), b, (e0r, e0i));
            }
        } else {
            for s in 0..nx {
                let (p1, p2, q1, q2) = (p1[s], p2[s], q1[s], q2[s]);
                (vr[s], vi[s]) = poly((a0, p1), (cxb, p2));
                (mr[s], mi[s]) = poly((a0, q1), (cxb, q2));
                (tr[s], ti[s]) = poly((t0, p1), (cxs, p2));
            }
        }
        for (w, f) in waves {
            let (a, b) = along_wave(w, f);
            let e = f.stations.along();
            let (e0r, e0i) = (&e.f0_re[..nx], &e.f0_im[..nx]);
            let (e1r, e1i) = (&e.f1_re[..nx], &e.f1_im[..nx]);
            for s in 0..nx {
                let (e0r, e0i, e1r, e1i) = (e0r[s], e0i[s], e1r[s], e1i[s]);
                vr[s] += a.re * e0r - a.im * e0i;
                vi[s] += a.re * e0i + a.im * e0r;
                mr[s] += a.re * e1r - a.im * e1i;
                mi[s] += a.re * e1i + a.im * e1r;
                tr[s] += b.re * e0r - b.im * e0i;
                ti[s] += b.re * e0i + b.im * e0r;
            }
        }
    }

    /// Adds the field's point forces to the loads along the hull (rows 0–2 of `out`), from
    /// their prefix sums in x order: the forces aft of station x give V = ΣF,
    /// M = Σ F (x − x_p) = x ΣF − Σ F x_p and T = Σ F y_p.
    #[inline(always)]
    fn along_points(&self, sums: &PointSums, out: &mut SectionalSoa) {
        let [vr, mr, tr, _, _] = &mut out.re.0;
        let [vi, mi, ti, _, _] = &mut out.im.0;
        let n = self.points.count_x.len();
        let (vr, mr, tr) = (&mut vr[..n], &mut mr[..n], &mut tr[..n]);
        let (vi, mi, ti) = (&mut vi[..n], &mut mi[..n], &mut ti[..n]);
        let xs = &self.x[..n];
        let p = sums.f.len();
        let (sf, sfx, sfy) = (&sums.f[..p], &sums.fx[..p], &sums.fy[..p]);
        // Station by station with the prefix sums gathered; looping over runs of equal
        // counts instead (contiguous, vectorised) measured 6 % more instructions in all:
        // the runs are short (~10 stations) and the loop set-up outweighs the gain.
        for (s, &k) in self.points.count_x.iter().enumerate() {
            let (f, fx, fy) = (sf[k], sfx[k], sfy[k]);
            let x = xs[s];
            vr[s] += f.re;
            vi[s] += f.im;
            mr[s] += f.re * x - fx.re;
            mi[s] += f.im * x - fx.im;
            tr[s] += fy.re;
            ti[s] += fy.im;
        }
    }

    /// Adds the inertia of the rigidly accelerated masses (acceleration `acc`) to the loads
    /// along the hull (rows 0–2 of `out`), from their station moments ([`MassMoments`]). A
    /// pass of its own: fused into the polynomial and wave pass, the loop's 17 input and 6
    /// output streams no longer vectorised (16 % more instructions in the integrator).
    #[inline(always)]
    fn along_masses(&self, acc: [Complex64; 3], out: &mut SectionalSoa) {
        let n = self.x.len();
        let [vr, mr, tr, _, _] = &mut out.re.0;
        let [vi, mi, ti, _, _] = &mut out.im.0;
        let mm = &self.masses;
        add_moments(acc, &mm.v, &mut vr[..n], &mut vi[..n]);
        add_moments(acc, &mm.m, &mut mr[..n], &mut mi[..n]);
        add_moments(acc, &mm.t, &mut tr[..n], &mut ti[..n]);
    }

    /// [`Integrator::along_masses`] for the transverse loads (rows 3–4 of `out`).
    #[inline(always)]
    fn across_masses(&self, acc: [Complex64; 3], out: &mut SectionalSoa) {
        let n = self.y.len();
        let [_, _, _, svr, smr] = &mut out.re.0;
        let [_, _, _, svi, smi] = &mut out.im.0;
        let mm = &self.masses;
        add_moments(acc, &mm.sv, &mut svr[..n], &mut svi[..n]);
        add_moments(acc, &mm.sm, &mut smr[..n], &mut smi[..n]);
    }

    /// Adds the field's point forces to the transverse loads (rows 3–4 of `out`), from
    /// their prefix sums in y order: V = ΣF, M = y ΣF − Σ F y_p.
    #[inline(always)]
    fn across_points(&self, sums: &PointSums, out: &mut SectionalSoa) {
        let [_, _, _, svr, smr] = &mut out.re.0;
        let [_, _, _, svi, smi] = &mut out.im.0;
        for (s, &k) in self.points.count_y.iter().enumerate() {
            let (f, fy) = (sums.f[k], sums.fy[k]);
            let y = self.y[s];
            svr[s] += f.re;
            svi[s] += f.im;
            smr[s] += f.re * y - fy.re;
            smi[s] += f.im * y - fy.im;
        }
    }

    /// Transverse shear and bending (rows 3–4 of `out`) of the field's distributed pressure
    /// and wave terms, overwriting `out`.
    #[inline(always)]
    fn across(&self, field: &LoadField, factors: &[WaveFactors<'_>], out: &mut SectionalSoa) {
        let ny = self.y.len();
        let [_, _, _, svr, smr] = &mut out.re.0;
        let [_, _, _, svi, smi] = &mut out.im.0;
        let (svr, smr, svi, smi) = (
            &mut svr[..ny],
            &mut smr[..ny],
            &mut svi[..ny],
            &mut smi[..ny],
        );

        let [a0, cyl] = self.across_poly(field);
        let [p1, p2, q1, q2] = &self.yp;
        let (p1, p2, q1, q2) = (&p1[..ny], &p2[..ny], &q1[..ny], &q2[..ny]);
        // The first wave term in the polynomial's pass, as along the hull (and as the
        // one-pass route nests it).
        let mut waves = field.waves.iter().zip(factors);
        if let Some((w, f)) = waves.next() {
            let a = across_wave(w, f);
            let e = f.stations.across();
            let (e0r, e0i) = (&e.f0_re[..ny], &e.f0_im[..ny]);
            let (e1r, e1i) = (&e.f1_re[..ny], &e.f1_im[..ny]);
            for s in 0..ny {
                let (p1, p2, q1, q2) = (p1[s], p2[s], q1[s], q2[s]);
                let (e0r, e0i, e1r, e1i) = (e0r[s], e0i[s], e1r[s], e1i[s]);
                (svr[s], svi[s]) = poly_and_wave((a0, p1), (cyl, p2), a, (e0r, e0i));
                (smr[s], smi[s]) = poly_and_wave((a0, q1), (cyl, q2), a, (e1r, e1i));
            }
        } else {
            for s in 0..ny {
                let (p1, p2, q1, q2) = (p1[s], p2[s], q1[s], q2[s]);
                (svr[s], svi[s]) = poly((a0, p1), (cyl, p2));
                (smr[s], smi[s]) = poly((a0, q1), (cyl, q2));
            }
        }
        for (w, f) in waves {
            let a = across_wave(w, f);
            let e = f.stations.across();
            let (e0r, e0i) = (&e.f0_re[..ny], &e.f0_im[..ny]);
            let (e1r, e1i) = (&e.f1_re[..ny], &e.f1_im[..ny]);
            for s in 0..ny {
                let (e0r, e0i, e1r, e1i) = (e0r[s], e0i[s], e1r[s], e1i[s]);
                svr[s] += a.re * e0r - a.im * e0i;
                svi[s] += a.re * e0i + a.im * e0r;
                smr[s] += a.re * e1r - a.im * e1i;
                smi[s] += a.re * e1i + a.im * e1r;
            }
        }
    }
}

impl Integrator {
    /// The polynomial's coefficients along the hull, [a0, c_x B, t0, c_x S_y1]:
    /// V = a0 d + c_x B d (x + x0)/2, M = a0 d²/2 + c_x B d² (x + 2x0)/6,
    /// T = t0 d + c_x S_y1 d (x + x0)/2, with a0 = c0 B + c_y S_y1, t0 = c0 S_y1 + c_y S_y2.
    #[inline(always)]
    fn along_poly(&self, field: &LoadField) -> [Complex64; 4] {
        let (y0, y1) = (self.pf.y_port_m, self.pf.y_stbd_m);
        let [c0, cx, cy] = field.poly;
        let bw = y1 - y0;
        let sy1 = (y1 * y1 - y0 * y0) / 2.0;
        let sy2 = (y1.powi(3) - y0.powi(3)) / 3.0;
        [c0 * bw + cy * sy1, cx * bw, c0 * sy1 + cy * sy2, cx * sy1]
    }

    /// The polynomial's coefficients across, [a0, c_y L]: V = a0 d + c_y L d (y + y0)/2,
    /// M = a0 d²/2 + c_y L d² (y + 2y0)/6, with a0 = c0 L + c_x S_x1.
    #[inline(always)]
    fn across_poly(&self, field: &LoadField) -> [Complex64; 2] {
        let (x0, x1) = (self.pf.x_aft_m, self.pf.x_fwd_m);
        let [c0, cx, cy] = field.poly;
        let lw = x1 - x0;
        let sx1 = (x1 * x1 - x0 * x0) / 2.0;
        [c0 * lw + cx * sx1, cy * lw]
    }

    /// [`Integrator::along_distributed`], then the masses (`along_masses`), for a field of
    /// one wave term, rigidly accelerated masses and no point forces (the seaway field):
    /// one pass per distribution, the same operations in the same order, so the same bits,
    /// with each output stored once into `out` (re, im) per kind, or with `SQUARES` its
    /// spectral terms added to `out` (m0, m2) with the component's (w, ω_e) `spectral`.
    #[inline(always)]
    fn along_fused<const SQUARES: bool>(
        &self,
        field: &LoadField,
        f: &WaveFactors<'_>,
        spectral: (f64, f64),
        out: [(&mut [f64], &mut [f64]); 3],
    ) {
        let [a0, cxb, t0, cxs] = self.along_poly(field);
        let (a, b) = along_wave(&field.waves[0], f);
        let acc = field.inertia.acc;
        let e = f.stations.along();
        let [p1, p2, q1, q2] = &self.xp;
        let mm = &self.masses;
        let [(vr, vi), (mr, mi), (tr, ti)] = out;
        fused_distribution::<SQUARES>(
            vr,
            vi,
            spectral,
            [(a0, p1), (cxb, p2)],
            (a, e.f0_re, e.f0_im),
            acc,
            &mm.v,
        );
        fused_distribution::<SQUARES>(
            mr,
            mi,
            spectral,
            [(a0, q1), (cxb, q2)],
            (a, e.f1_re, e.f1_im),
            acc,
            &mm.m,
        );
        fused_distribution::<SQUARES>(
            tr,
            ti,
            spectral,
            [(t0, p1), (cxs, p2)],
            (b, e.f0_re, e.f0_im),
            acc,
            &mm.t,
        );
    }

    /// [`Integrator::along_fused`] across: `across` then `across_masses`.
    #[inline(always)]
    fn across_fused<const SQUARES: bool>(
        &self,
        field: &LoadField,
        f: &WaveFactors<'_>,
        spectral: (f64, f64),
        out: [(&mut [f64], &mut [f64]); 2],
    ) {
        let [a0, cyl] = self.across_poly(field);
        let a = across_wave(&field.waves[0], f);
        let acc = field.inertia.acc;
        let e = f.stations.across();
        let [p1, p2, q1, q2] = &self.yp;
        let mm = &self.masses;
        let [(vr, vi), (mr, mi)] = out;
        fused_distribution::<SQUARES>(
            vr,
            vi,
            spectral,
            [(a0, p1), (cyl, p2)],
            (a, e.f0_re, e.f0_im),
            acc,
            &mm.sv,
        );
        fused_distribution::<SQUARES>(
            mr,
            mi,
            spectral,
            [(a0, q1), (cyl, q2)],
            (a, e.f1_re, e.f1_im),
            acc,
            &mm.sm,
        );
    }
}

/// The wave term's coefficients along the hull, (a, b): V gets a E0, M a E1, T b E0.
#[inline(always)]
fn along_wave(w: &WaveTerm, f: &WaveFactors<'_>) -> (Complex64, Complex64) {
    let ax = w.amplitude_pa * f.phases.x;
    (ax * f.phases.yf0, ax * f.phases.yf1)
}

/// The wave term's coefficient across: V gets a E0, M a E1.
#[inline(always)]
fn across_wave(w: &WaveTerm, f: &WaveFactors<'_>) -> Complex64 {
    w.amplitude_pa * f.phases.y * f.phases.xf0
}

/// One distribution at every station s in one pass:
/// c1 f1(s) + c2 f2(s) + a E(s) + Σ_i a_i g_i(s), in the multi-pass route's fused
/// multiply-adds ([`poly_and_wave`], then [`plus_masses`]), stored into (re, im) or, with
/// `SQUARES`, squared into the spectral sums (re, im) = (m0, m2). Every slice is an argument
/// of its own, so the compiler knows they do not overlap and vectorises the loop without
/// checks (the outputs carried in a struct of slices instead lost that: 136–269
/// instructions per cell against 128).
#[inline(always)]
fn fused_distribution<const SQUARES: bool>(
    re: &mut [f64],
    im: &mut [f64],
    spectral: (f64, f64),
    poly: [(Complex64, &Vec<f64>); 2],
    wave: (Complex64, &[f64], &[f64]),
    acc: [Complex64; 3],
    g: &[Vec<f64>; 3],
) {
    let n = re.len();
    let im = &mut im[..n];
    let [(c1, f1), (c2, f2)] = poly;
    let (f1, f2) = (&f1[..n], &f2[..n]);
    let (a, er, ei) = wave;
    let (er, ei) = (&er[..n], &ei[..n]);
    let (g0, g1, g2) = (&g[0][..n], &g[1][..n], &g[2][..n]);
    let (w, we) = spectral;
    // One station's (re, im) from its f1, f2, Re E, Im E, g0, g1, g2.
    let one = |f1: f64, f2: f64, er: f64, ei: f64, g0: f64, g1: f64, g2: f64| {
        let v = poly_and_wave((c1, f1), (c2, f2), a, (er, ei));
        plus_masses(v, acc, (g0, g1, g2))
    };
    // Stores the value, or adds its spectral terms m0 += w |H|², m2 += (w |H|²) ω_e²
    // (the operations of `stats::Moments::add`) into (re, im) standing for (m0, m2).
    let put = |re: &mut f64, im: &mut f64, (r, i): (f64, f64)| {
        if SQUARES {
            let p = (r * r + i * i) * w;
            *re += p;
            *im += p * (we * we);
        } else {
            (*re, *im) = (r, i);
        }
    };
    // Four stations at a time. Squared, the sums and the tables run to whole blocks (the
    // stations past the last zero everywhere, so their sums get +0), and every block is
    // a full one: no mask (a last block overlapping the one before it, its repeated
    // stations masked, cost 9 of every block's 50 instructions). Stored, the last four
    // end at the last station, and a station stored twice is the same value twice.
    assert!(
        !SQUARES || n.is_multiple_of(LANES),
        "sums padded to whole blocks"
    );
    if n < LANES {
        for s in 0..n {
            let v = one(f1[s], f2[s], er[s], ei[s], g0[s], g1[s], g2[s]);
            put(&mut re[s], &mut im[s], v);
        }
        return;
    }
    let quad = |v: &[f64], at: usize| -> [f64; LANES] { std::array::from_fn(|l| v[at + l]) };
    let mut next = 0;
    loop {
        let at = next.min(n - LANES);
        let (f1, f2, er, ei) = (quad(f1, at), quad(f2, at), quad(er, at), quad(ei, at));
        let (g0, g1, g2) = (quad(g0, at), quad(g1, at), quad(g2, at));
        let (re, im) = (&mut re[at..at + LANES], &mut im[at..at + LANES]);
        for l in 0..LANES {
            let v = one(f1[l], f2[l], er[l], ei[l], g0[l], g1[l], g2[l]);
            put(&mut re[l], &mut im[l], v);
        }
        if at == n - LANES {
            return;
        }
        next += LANES;
    }
}

/// Adds Σ_i a_i g_i(s) to (re, im) at every station s: one distribution of the rigidly
/// accelerated masses' loads from its three station moments g_i.
#[inline(always)]
fn add_moments(acc: [Complex64; 3], g: &[Vec<f64>; 3], re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let (g0, g1, g2) = (&g[0][..n], &g[1][..n], &g[2][..n]);
    let im = &mut im[..n];
    for s in 0..n {
        (re[s], im[s]) = plus_masses((re[s], im[s]), acc, (g0[s], g1[s], g2[s]));
    }
}

/// One station's value of a distribution's polynomial part c1 f1 + c2 f2 (complex c, real
/// station factors f), as (re, im).
#[inline(always)]
fn poly((c1, f1): (Complex64, f64), (c2, f2): (Complex64, f64)) -> (f64, f64) {
    (c1.re.mul_add(f1, c2.re * f2), c1.im.mul_add(f1, c2.im * f2))
}

/// [`poly`] plus a wave term a E (complex a, E = (Re E, Im E) at the station), nested into
/// fused multiply-adds, innermost the wave term: re = c1.re f1 + (c2.re f2 + (a.re Er −
/// a.im Ei)), each `mul_add` rounded once. The multi-pass route and the one-pass route
/// ([`fused_distribution`]) both call this, so they agree to the bit.
#[inline(always)]
fn poly_and_wave(
    (c1, f1): (Complex64, f64),
    (c2, f2): (Complex64, f64),
    a: Complex64,
    (er, ei): (f64, f64),
) -> (f64, f64) {
    let r = a.re.mul_add(er, -(a.im * ei));
    let i = a.re.mul_add(ei, a.im * er);
    (
        c1.re.mul_add(f1, c2.re.mul_add(f2, r)),
        c1.im.mul_add(f1, c2.im.mul_add(f2, i)),
    )
}

/// A station's (re, im) plus the rigidly accelerated masses' Σ_i a_i g_i, added moment by
/// moment onto the value in fused multiply-adds (g0 first): the operations of
/// [`add_moments`] and of the one-pass route alike.
#[inline(always)]
fn plus_masses(
    (re, im): (f64, f64),
    [a0, a1, a2]: [Complex64; 3],
    (g0, g1, g2): (f64, f64, f64),
) -> (f64, f64) {
    (
        a2.re.mul_add(g2, a1.re.mul_add(g1, a0.re.mul_add(g0, re))),
        a2.im.mul_add(g2, a1.im.mul_add(g1, a0.im.mul_add(g0, im))),
    )
}

/// Adds the D'Alembert inertia −(mass)·a of the craft's mass distribution for a rigid-body
/// acceleration a(x, y) = a_z − x α_θ + y α_φ (downward), complex amplitudes allowed.
pub fn add_rigid_inertia(field: &mut LoadField, cfg: &Configuration, acc: [Complex64; 3]) {
    let mu = cfg.mass_per_area_kg_m2;
    field.gross_n += mu * abs_linear_integral(&cfg.planform, acc.map(|a| a.norm()));
    rigid_inertia_terms(field, cfg, acc, false);
}

/// The terms of [`add_rigid_inertia`] without the gross-load bookkeeping; `known`: the
/// field's masses are `cfg`'s (a [`SeawayField`]'s), so they need no comparing.
fn rigid_inertia_terms(
    field: &mut LoadField,
    cfg: &Configuration,
    acc: [Complex64; 3],
    known: bool,
) {
    let mu = cfg.mass_per_area_kg_m2;
    field.poly[0] -= acc[0] * mu;
    field.poly[1] += acc[1] * mu;
    field.poly[2] -= acc[2] * mu;
    let inertia = &mut field.inertia;
    let same = known
        || inertia.masses.len() == cfg.points.len()
            && inertia
                .masses
                .iter()
                .zip(&cfg.points)
                .all(|(m, p)| (m.mass_kg, m.x_m, m.y_m) == (p.mass_kg, p.x_m, p.y_m));
    if same {
        for (a, b) in inertia.acc.iter_mut().zip(acc) {
            *a += b;
        }
    } else if inertia.acc == [Complex64::new(0.0, 0.0); 3] {
        // No masses accelerate yet (a fresh field, or one reused for another craft).
        inertia.set_masses(cfg.points.iter().map(|p| InertiaMass {
            mass_kg: p.mass_kg,
            x_m: p.x_m,
            y_m: p.y_m,
        }));
        inertia.acc = acc;
    } else {
        // Another set of masses already accelerates in this field: these become plain
        // point forces.
        let forces = cfg
            .points
            .iter()
            .map(|p| inertia_force(acc, p.mass_kg, p.x_m, p.y_m));
        field.points.extend(forces);
    }
}

/// Adds a uniform bedspring reaction −s·w over the planform for a rigid displacement
/// w = z − xθ + yφ with complex spring s (stiffness, damping, inertia per area).
fn add_planform_reaction(field: &mut LoadField, pf: &Planform, s: Complex64, x: [Complex64; 3]) {
    field.gross_n += s.norm() * abs_linear_integral(pf, x.map(|v| v.norm()));
    planform_reaction_terms(field, s, x);
}

/// The terms of [`add_planform_reaction`] without the gross-load bookkeeping.
fn planform_reaction_terms(field: &mut LoadField, s: Complex64, x: [Complex64; 3]) {
    field.poly[0] -= s * x[0];
    field.poly[1] += s * x[1];
    field.poly[2] -= s * x[2];
}

/// Adds the `roll:` spring's pressure −a (y − y_c) over the planform (craft::roll), `a` the
/// roll it reacts to times its rate, Pa/m.
fn add_roll_spring_reaction(field: &mut LoadField, cfg: &Configuration, a: Complex64, gross: bool) {
    let pf = &cfg.planform;
    let yc = 0.5 * (pf.y_port_m + pf.y_stbd_m);
    if gross {
        field.gross_n += a.norm() * pf.length_m() * pf.beam_m() * pf.beam_m() / 4.0;
    }
    field.poly[0] += a * yc;
    field.poly[2] -= a;
}

/// The seaway (or terrain) load field of a solved motion, per unit surface amplitude
/// (DESIGN §5): q = −P_B − k_a(w + η) − c_a iω_e w [− c_a iω_e η] + ω_e² μ w, plus the
/// discrete masses' inertia ω_e² m_k w(x_k, y_k). Hull-borne, the same with P_B = 0, the
/// added mass a_w on the relative motion and η attenuated to the draft.
pub fn seaway_field(model: &Model, motion: &Motion) -> LoadField {
    let mut field = LoadField::default();
    seaway_field_into(model, motion, true, &mut field);
    field
}

/// [`seaway_field`] written into `field` (its vectors reused: no allocation once sized);
/// `gross`: whether to keep the gross-load bookkeeping (`gross_n`), which only the closure
/// check reads (it is left 0 otherwise).
pub fn seaway_field_into(model: &Model, motion: &Motion, gross: bool, field: &mut LoadField) {
    seaway_terms(model, motion, gross, field, false)
}

/// A load field kept for the seaway responses of one model, frequency after frequency.
/// Its rigidly accelerated masses are the model's from the start, and the model stays
/// borrowed while the field is kept, so filling it again need not compare them with the
/// configuration's ([`seaway_field_into`] must: a field may be reused for another craft).
/// On the AALC (8 masses) that comparison was a third of filling the field.
#[derive(Debug)]
pub struct SeawayField<'m> {
    model: &'m Model,
    field: LoadField,
}

impl<'m> SeawayField<'m> {
    /// An empty field for `model`'s responses.
    pub fn new(model: &'m Model) -> Self {
        let mut field = LoadField::default();
        field
            .inertia
            .set_masses(model.cfg.points.iter().map(|p| InertiaMass {
                mass_kg: p.mass_kg,
                x_m: p.x_m,
                y_m: p.y_m,
            }));
        SeawayField { model, field }
    }

    /// [`seaway_field`] of `motion`, a response of this model, without the gross-load
    /// bookkeeping (`gross_n` 0), in the kept field.
    pub fn fill(&mut self, motion: &Motion) -> &LoadField {
        seaway_terms(self.model, motion, false, &mut self.field, true);
        &self.field
    }
}

/// [`seaway_field_into`]; `known`: the field's masses are the model's ([`SeawayField`]).
fn seaway_terms(model: &Model, motion: &Motion, gross: bool, field: &mut LoadField, known: bool) {
    let cfg = &model.cfg;
    let we = motion.encounter.omega_e_rad_s;
    field.clear();
    field.poly[0] = -motion.pressure;
    let x = [motion.heave, motion.pitch, motion.roll];
    field.gross_n = if gross {
        motion.pressure.norm() * cfg.planform.area_m2()
    } else {
        0.0
    };
    let s = hull_spring(cfg, we);
    // ẅ = −ω_e² w, so the inertia −μ ẅ is +ω_e² μ w.
    let acc = x.map(|v| -v * we * we);
    if gross {
        add_planform_reaction(field, &cfg.planform, s, x);
        add_rigid_inertia(field, cfg, acc);
    } else {
        planform_reaction_terms(field, s, x);
        rigid_inertia_terms(field, cfg, acc, known);
    }
    if cfg.roll_spring.is_some() {
        let ic = cfg.centreline_roll_moment_m4();
        let a = roll_spring_hull(cfg, we) * motion.roll
            + roll_spring_surface(cfg, &motion.encounter)
                * surface_roll_moment(cfg, &motion.integrals)
                / ic;
        add_roll_spring_reaction(field, cfg, a, gross);
    }
    field.waves.push(WaveTerm {
        amplitude_pa: -surface_spring(cfg, &motion.encounter) * motion.integrals.attenuation,
        kx_rad_per_m: motion.encounter.kx_rad_per_m,
        ky_rad_per_m: motion.encounter.ky_rad_per_m,
    });
}

/// The static load field (Lavis & Bartholomew 1975 Eqs. 8–13, DESIGN §5): weight μg and W_k down, the
/// nominal pressure p̄_B plus the static perturbation P_BS and the bedspring −k_a w_s up.
pub fn static_field(model: &Model, state: &[f64; 4]) -> LoadField {
    let cfg = &model.cfg;
    let g = cfg.gravity_mps2;
    let p_total = cfg.pressure_pa + model.static_pressure(state);
    let mut field = LoadField {
        poly: [
            Complex64::from(cfg.mass_per_area_kg_m2 * g - p_total),
            Complex64::from(0.0),
            Complex64::from(0.0),
        ],
        ..Default::default()
    };
    let x = [state[0], state[1], state[2]].map(Complex64::from);
    field.gross_n = cfg.mass_kg * g + p_total.abs() * cfg.planform.area_m2();
    add_planform_reaction(
        &mut field,
        &cfg.planform,
        Complex64::from(cfg.bedspring.stiffness_n_per_m3),
        x,
    );
    if cfg.roll_spring.is_some() {
        let a = Complex64::from(cfg.roll_spring_excess().0 * state[2]);
        add_roll_spring_reaction(&mut field, cfg, a, true);
    }
    for p in &cfg.points {
        field.points.push(PointForce {
            force_n: Complex64::from(p.mass_kg * g),
            x_m: p.x_m,
            y_m: p.y_m,
        });
    }
    field
}

/// Static loads of a configuration at the stations (real parts of the integrator output).
pub fn static_loads(model: &Model, st: &Stations) -> Result<Sectional> {
    let state = model.static_state()?;
    Ok(integrate(
        &static_field(model, &state),
        &model.cfg.planform,
        st,
    ))
}

/// Seaway load transfer functions at one encounter, per unit surface amplitude.
pub fn transfer_functions(model: &Model, motion: &Motion, st: &Stations) -> Sectional {
    integrate(&seaway_field(model, motion), &model.cfg.planform, st)
}

/// The closure check of Lavis, Bartholomew & Jones (1972) Eqs. 29–32: the largest free-end value (at either end) of
/// any distribution, relative to the gross load the integrals sum — the total magnitude of
/// the field's terms, ∫∫|q| dA + Σ|F| (times the lever, L or B, for the moments).
///
/// The free-end values are differences of those terms, so round-off scales with them, not
/// with the (possibly zero-by-symmetry, or cancellation-small) distribution itself: a
/// residual relative to each distribution's own peak is O(1) for torsion of a symmetric
/// craft in head seas, which says nothing about equilibrium.
pub fn closure_residual(field: &LoadField, pf: &Planform) -> f64 {
    let ends = integrate(field, pf, &Stations::ends(pf));
    let gross = gross_load_n(field, pf).max(f64::MIN_POSITIVE);
    let (l, b) = (pf.length_m(), pf.beam_m());
    let mut worst: f64 = 0.0;
    for kind in LoadKind::ALL {
        let arm = match kind {
            LoadKind::Shear | LoadKind::TransverseShear => 1.0,
            LoadKind::Bending => l,
            LoadKind::Torsion | LoadKind::TransverseBending => b,
        };
        for v in ends.get(kind) {
            worst = worst.max(v.norm() / (gross * arm));
        }
    }
    worst
}

/// Upper bound of ∫∫ |a0 + a1 x + a2 y| dA from the magnitudes a_i.
fn abs_linear_integral(pf: &Planform, a: [f64; 3]) -> f64 {
    let abs_int = |u: f64, v: f64| (u * u.abs() - v * v.abs()).abs() / 2.0;
    a[0] * pf.area_m2()
        + a[1] * abs_int(pf.x_fwd_m, pf.x_aft_m) * pf.beam_m()
        + a[2] * abs_int(pf.y_stbd_m, pf.y_port_m) * pf.length_m()
}

/// ∫∫|q| dA + Σ|F| bounded term by term: |c0| A + |c_x| ∫∫|x| + |c_y| ∫∫|y| + Σ|a| A + Σ|F|.
pub fn gross_load_n(field: &LoadField, pf: &Planform) -> f64 {
    let [c0, cx, cy] = field.poly;
    let terms = abs_linear_integral(pf, [c0.norm(), cx.norm(), cy.norm()])
        + field
            .waves
            .iter()
            .map(|w| w.amplitude_pa.norm() * pf.area_m2())
            .sum::<f64>()
        + field
            .points
            .iter()
            .copied()
            .chain(field.inertia.forces())
            .map(|p| p.force_n.norm())
            .sum::<f64>();
    terms.max(field.gross_n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped AALC craft.
    fn aalc_craft() -> crate::craft::Craft {
        let text = include_str!("../../data/craft/aalc-150.yaml");
        crate::dynamics::read_craft("aalc-150.yaml", text).unwrap()
    }

    /// `along` × `across` evenly spaced stations of `model`'s craft.
    fn stations(model: &Model, along: usize, across: usize) -> Stations {
        Stations::new(&model.cfg, &StationSpec::Count { along, across }).unwrap()
    }

    /// The AVX2 + FMA build of the along-hull loops gives the baseline build's bits (its
    /// `mul_add` is the C library's `fma`, rounded once as the instruction is), for
    /// the seaway field of the AALC (one wave term, the point masses) and a field with two
    /// wave terms (the second, general loop).
    #[test]
    fn wide_and_baseline_station_loops_agree_to_the_bit() {
        if !wide_available() {
            return;
        }
        let craft = aalc_craft();
        let model = Model::new(&craft.configuration(0));
        let st = stations(&model, 59, 5);
        for (omega, heading_deg) in [(0.5, 180.0), (1.2, 135.0), (2.0, 90.0)] {
            let e =
                crate::dynamics::Encounter::deep_water(omega, 12.0, f64::to_radians(heading_deg));
            let mut field = seaway_field(&model, &model.solve(e).unwrap());
            for waves in [1, 2] {
                if waves == 2 {
                    let mut w = field.waves[0];
                    w.kx_rad_per_m *= 0.6;
                    w.amplitude_pa *= Complex64::new(0.3, -0.8);
                    field.waves.push(w);
                }
                let run = |wide: bool| {
                    let mut i = Integrator::new(&model.cfg.planform, &st);
                    i.wide = wide;
                    i.integrate_into(&field, None);
                    i.out
                };
                assert_eq!(run(false), run(true), "ω {omega}, heading {heading_deg}°");
            }
        }
    }

    /// The AALC's seaway field and the same field with its rigidly accelerated masses
    /// written out as plain point forces give the same loads at every station to round-off
    /// of the gross load: the station moments ([`MassMoments`]) are the prefix sums of the
    /// point forces regrouped by acceleration. The stations include every mass's own x and
    /// y (a mass at a station counts as aft of / to port of it) and both free ends.
    #[test]
    fn rigid_masses_integrate_as_their_point_forces() {
        let craft = aalc_craft();
        for weight in [0, 1] {
            let model = Model::new(&craft.configuration(weight));
            let cfg = &model.cfg;
            let pf = &cfg.planform;
            let mut x: Vec<f64> = cfg.points.iter().map(|p| p.x_m).collect();
            x.extend([pf.x_aft_m, pf.x_fwd_m, 0.0, 0.37 * pf.x_fwd_m]);
            let mut y: Vec<f64> = cfg.points.iter().map(|p| p.y_m).collect();
            y.extend([pf.y_port_m, pf.y_stbd_m, 0.0]);
            let st = Stations { x_m: x, y_m: y };
            for (omega, heading_deg) in [(0.5, 180.0), (1.2, 135.0), (2.0, 90.0)] {
                let e = crate::dynamics::Encounter::deep_water(
                    omega,
                    12.0,
                    f64::to_radians(heading_deg),
                );
                let field = seaway_field(&model, &model.solve(e).unwrap());
                assert_eq!(field.inertia.masses.len(), cfg.points.len());
                assert!(
                    field.points.is_empty(),
                    "the seaway field's masses are inertia"
                );
                let mut plain = field.clone();
                plain.points = field.inertia.forces().collect();
                plain.inertia = MassInertia::default();
                let (a, b) = (integrate(&field, pf, &st), integrate(&plain, pf, &st));
                let gross = gross_load_n(&plain, pf);
                assert_eq!(gross_load_n(&field, pf), gross);
                let lever = pf.length_m().max(pf.beam_m());
                for kind in LoadKind::ALL {
                    for (u, v) in a.get(kind).iter().zip(b.get(kind)) {
                        assert!(
                            (u - v).norm() <= 1e-14 * gross * lever,
                            "{kind:?}: {u} against {v} (gross {gross} N), ω {omega}"
                        );
                    }
                }
                // And the moments are not trivially zero: the masses carry load.
                let plain_no_masses = LoadField {
                    inertia: MassInertia::default(),
                    ..field.clone()
                };
                let c = integrate(&plain_no_masses, pf, &st);
                assert!(a
                    .shear_n
                    .iter()
                    .zip(&c.shear_n)
                    .any(|(u, v)| (u - v).norm() > 1e-6 * gross));
            }
        }
    }

    /// Regression (found while writing the mass moments): a field filled again for the same
    /// craft sets its masses' acceleration, it does not add to the last frequency's.
    #[test]
    fn a_reused_seaway_field_does_not_accumulate_mass_inertia() {
        let craft = aalc_craft();
        let model = Model::new(&craft.configuration(0));
        let mut reused = LoadField::default();
        for omega in [0.5, 1.2, 2.0] {
            let e = crate::dynamics::Encounter::deep_water(omega, 12.0, 0.7);
            let motion = model.solve(e).unwrap();
            seaway_field_into(&model, &motion, true, &mut reused);
            assert_eq!(reused, seaway_field(&model, &motion), "ω {omega}");
        }
    }

    /// A [`SeawayField`] filled frequency after frequency, for a craft with point masses
    /// and for one without, is the field `seaway_field_into` makes afresh (no gross-load
    /// bookkeeping), and gives the same loads at the stations, to the bit.
    #[test]
    fn a_kept_seaway_field_is_the_fresh_one() {
        let craft = aalc_craft();
        let mut bare = craft.configuration(1);
        bare.points.clear();
        for cfg in [craft.configuration(0), bare] {
            let model = Model::new(&cfg);
            let st = stations(&model, 23, 5);
            let mut kept = SeawayField::new(&model);
            for (omega, heading) in [(0.5, 0.7), (1.2, 3.1), (2.0, 1.6), (0.9, 0.0)] {
                let e = crate::dynamics::Encounter::deep_water(omega, 12.0, heading);
                let motion = model.solve(e).unwrap();
                let mut fresh = LoadField::default();
                seaway_field_into(&model, &motion, false, &mut fresh);
                let field = kept.fill(&motion);
                assert_eq!(*field, fresh, "ω {omega}, {} masses", cfg.points.len());
                let loads = |f: &LoadField| {
                    let mut i = Integrator::new(&model.cfg.planform, &st);
                    i.integrate_into(f, None);
                    i.out
                };
                assert_eq!(loads(field), loads(&fresh), "ω {omega}");
            }
        }
    }

    /// Spectral sums sized for other stations are refused, not filled for fewer stations:
    /// here one short of the stations padded to whole blocks, so the loop would have left
    /// out the last station or read the tables' last block into sums that do not hold it.
    #[test]
    #[should_panic(expected = "one spectral sum per station, padded to whole blocks")]
    fn squares_into_sums_of_the_wrong_length_are_refused() {
        let craft = aalc_craft();
        let model = Model::new(&craft.configuration(0));
        let spec = StationSpec::Count {
            along: 23,
            across: 5,
        };
        let mut i = Integrator::new(
            &model.cfg.planform,
            &Stations::new(&model.cfg, &spec).unwrap(),
        );
        let e = crate::dynamics::Encounter::deep_water(0.9, 12.0, 0.7);
        let field = seaway_field(&model, &model.solve(e).unwrap());
        let (kx, ky) = (e.kx_rad_per_m, e.ky_rad_per_m);
        let stations = StationWaves::new(&i, kx, ky);
        let factors = WaveFactors {
            stations: &stations,
            phases: WavePhases::new(&i.pf, kx, ky),
        };
        let (nx, ny) = i.len();
        let along = padded_len(nx) - 1;
        let sums = || PerKind::from_fn(|k| vec![0.0; if k.is_transverse() { ny } else { along }]);
        let (mut m0, mut m2) = (sums(), sums());
        i.try_add_squares(&field, &factors, (1.0, 1.0), &mut m0, &mut m2);
    }

    /// One integrator fed fields whose masses change (another weight's), come back in a
    /// new field (a new set number, the same masses) and come back in the same field: each
    /// time the loads of a fresh integrator, so the station moments follow the masses and
    /// are kept only for the same ones.
    #[test]
    fn one_integrator_follows_the_masses_from_field_to_field() {
        let craft = aalc_craft();
        let (heavy, light) = (
            Model::new(&craft.configuration(0)),
            Model::new(&craft.configuration(1)),
        );
        let spec = StationSpec::Count {
            along: 23,
            across: 5,
        };
        let st = Stations::new(&heavy.cfg, &spec).unwrap();
        let e = crate::dynamics::Encounter::deep_water(0.9, 12.0, 0.7);
        let field = |m: &Model| seaway_field(m, &m.solve(e).unwrap());
        let (a, b, c) = (field(&heavy), field(&light), field(&heavy));
        assert_ne!(a.inertia.masses(), b.inertia.masses());
        assert_ne!(a.inertia.stamp, c.inertia.stamp);
        let mut reused = Integrator::new(&heavy.cfg.planform, &st);
        for (name, f) in [
            ("heavy", &a),
            ("light", &b),
            ("heavy anew", &c),
            ("heavy", &a),
        ] {
            let mut fresh = Integrator::new(&heavy.cfg.planform, &st);
            fresh.integrate_into(f, None);
            reused.integrate_into(f, None);
            assert_eq!(reused.out, fresh.out, "{name}");
        }
    }

    /// The station tables are [`f01_from`]'s (E0, E1) at each station within what sin and
    /// cos 2 ulp apart can change (`push_soa2`: the vectorised closed forms take
    /// `trig::sin_cos`, the C library's otherwise): |ΔE0| ≤ d (|Δsin| + |Δcos|)/|t| plus an
    /// ulp of E0, ≤ 4ε d, and |ΔE1| ≤ 4ε d² likewise (the series, |t| < 1, are the same
    /// operations: equal to the bit). Both builds give the same bits; a table with a |k d|
    /// past the sine's reduction limit is `f01_from`'s to the bit.
    #[test]
    fn station_tables_are_f01_within_the_sines_ulps() {
        let craft = aalc_craft();
        let model = Model::new(&craft.configuration(0));
        let st = stations(&model, 59, 5);
        let mut integ = Integrator::new(&model.cfg.planform, &st);
        let one = Complex64::new(1.0, 0.0);
        let eps = f64::EPSILON;
        let builds: &[bool] = if wide_available() {
            &[false, true]
        } else {
            &[false]
        };
        let mut k = 1e-4;
        let mut closed_forms = 0;
        while k < 3e7 {
            let tables: Vec<_> = builds
                .iter()
                .map(|&wide| {
                    integ.wide = wide;
                    StationWaves::new(&integ, k, -0.7 * k)
                })
                .collect();
            assert!(
                tables.iter().all(|t| *t == tables[0]),
                "k {k}: the builds differ"
            );
            let t = &tables[0];
            for (half, d, kd) in [(t.along(), &integ.dx, k), (t.across(), &integ.dy, -0.7 * k)] {
                let past_limit = d.iter().any(|&d| (kd * d).abs() >= REDUCTION_LIMIT);
                for (s, &d) in d.iter().enumerate() {
                    let (e0, e1) = f01_from(one, kd, d);
                    let got0 = Complex64::new(half.f0_re[s], half.f0_im[s]);
                    let got1 = Complex64::new(half.f1_re[s], half.f1_im[s]);
                    if past_limit || (kd * d).abs() < 1.0 {
                        assert_eq!((got0, got1), (e0, e1), "k {kd}, d {d}");
                    } else {
                        closed_forms += 1;
                        assert!((got0 - e0).norm() <= 4.0 * eps * d, "E0 at k {kd}, d {d}");
                        assert!(
                            (got1 - e1).norm() <= 4.0 * eps * d * d,
                            "E1 at k {kd}, d {d}"
                        );
                    }
                }
            }
            k *= 1.37;
        }
        assert!(
            closed_forms > 1000,
            "{closed_forms} stations in the closed forms"
        );
    }

    /// E(−k) = conj E(k) to the bit (a zero's sign aside): φ1, φ2 of −t are the conjugates
    /// of those of t in both branches (the series in t², and sin/cos, odd and even), so a
    /// mirrored heading's station table is its mirror image's, conjugated.
    #[test]
    fn station_waves_of_minus_k_are_the_conjugates_to_the_bit() {
        let craft = aalc_craft();
        let model = Model::new(&craft.configuration(0));
        let st = stations(&model, 59, 5);
        let integ = Integrator::new(&model.cfg.planform, &st);
        let mut k = 1e-4;
        while k < 20.0 {
            for (kx, ky) in [(k, 0.3 * k), (0.6 * k, -0.8 * k), (6.1e-17 * k, k)] {
                let (a, b) = (
                    StationWaves::new(&integ, kx, ky),
                    StationWaves::new(&integ, -kx, -ky),
                );
                for (p, q) in [(a.along(), b.along()), (a.across(), b.across())] {
                    assert_eq!(p.f0_re, q.f0_re, "k {kx} {ky}");
                    assert_eq!(p.f1_re, q.f1_re, "k {kx} {ky}");
                    let minus = |v: &[f64]| v.iter().map(|x| -x).collect::<Vec<_>>();
                    assert_eq!(p.f0_im, &minus(q.f0_im)[..], "k {kx} {ky}");
                    assert_eq!(p.f1_im, &minus(q.f1_im)[..], "k {kx} {ky}");
                }
            }
            k *= 1.013;
        }
    }

    /// The seaway field (one wave term, masses, no point forces) takes the one-pass route
    /// (`along_fused`, `across_fused`); a zero point force sends the same field down the
    /// multi-pass route. Adding +0 changes no value (at most the sign of a zero, which `==`
    /// does not see), so both routes must give the same numbers to the bit, in both builds.
    /// The one-pass route squared into spectral sums gives the bits of squaring its values.
    #[test]
    fn the_one_pass_route_gives_the_multi_pass_bits() {
        let craft = aalc_craft();
        // Station counts that are multiples of the four lanes (60, 4), are not (59, 5), and
        // are below four (2, 3).
        let specs = [(59, 5), (60, 2), (2, 3), (3, 4)]
            .map(|(along, across)| StationSpec::Count { along, across });
        for (weight, spec) in [0, 1]
            .into_iter()
            .flat_map(|w| specs.iter().map(move |s| (w, s)))
        {
            let model = Model::new(&craft.configuration(weight));
            let st = Stations::new(&model.cfg, spec).unwrap();
            for (omega, heading_deg) in [(0.5, 180.0), (1.2, 135.0), (2.0, 90.0)] {
                let e = crate::dynamics::Encounter::deep_water(
                    omega,
                    12.0,
                    f64::to_radians(heading_deg),
                );
                let field = seaway_field(&model, &model.solve(e).unwrap());
                assert!(field.points.is_empty() && field.waves.len() == 1);
                assert!(!field.inertia.masses.is_empty());
                let mut multi = field.clone();
                multi.points.push(PointForce {
                    force_n: Complex64::new(0.0, 0.0),
                    x_m: 0.0,
                    y_m: 0.0,
                });
                for wide in [false, true] {
                    if wide && !wide_available() {
                        continue;
                    }
                    let run = |f: &LoadField| {
                        let mut i = Integrator::new(&model.cfg.planform, &st);
                        i.wide = wide;
                        i.integrate_into(f, None);
                        i.out
                    };
                    let (one, many) = (run(&field), run(&multi));
                    assert!(one.re[LoadKind::Bending].iter().any(|&v| v != 0.0));
                    assert_eq!(
                        one, many,
                        "weight {weight}, ω {omega}, {heading_deg}°, wide {wide}"
                    );
                    // Squared in the pass (`try_add_squares`), twice over into sums that
                    // start non-zero, against squaring the stored values one by one as
                    // stats::Moments::add does: the same bits, and the sums past the last
                    // station (padding to whole blocks) unchanged to the bit.
                    let mut i = Integrator::new(&model.cfg.planform, &st);
                    i.wide = wide;
                    let wave = field.waves[0];
                    let (kx, ky) = (wave.kx_rad_per_m, wave.ky_rad_per_m);
                    let stations = StationWaves::new(&i, kx, ky);
                    let factors = WaveFactors {
                        stations: &stations,
                        phases: WavePhases::new(&i.pf, kx, ky),
                    };
                    let start = |k: LoadKind, by: f64| -> Vec<f64> {
                        let n = padded_len(one.re[k].len());
                        (0..n).map(|s| by * (1 + s) as f64).collect()
                    };
                    let (mut m0, mut m2) = (
                        PerKind::from_fn(|k| start(k, 0.01)),
                        PerKind::from_fn(|k| start(k, 0.02)),
                    );
                    let (mut e0, mut e2) = (m0.clone(), m2.clone());
                    for (w, we) in [(0.37, 1.9), (0.11, 0.7)] {
                        assert!(i.try_add_squares(&field, &factors, (w, we), &mut m0, &mut m2));
                        for k in LoadKind::ALL {
                            for (s, (re, im)) in one.re[k].iter().zip(&one.im[k]).enumerate() {
                                let p = (re * re + im * im) * w;
                                e0[k][s] += p;
                                e2[k][s] += p * (we * we);
                            }
                        }
                    }
                    assert_eq!(
                        (&m0, &m2),
                        (&e0, &e2),
                        "squares: weight {weight}, ω {omega}, {heading_deg}°, wide {wide}"
                    );
                    assert!(!i.try_add_squares(&multi, &factors, (1.0, 1.0), &mut m0, &mut m2));
                }
            }
        }
    }

    /// Masses of a second craft added to a field whose masses already accelerate become
    /// plain point forces: the loads are those of the two sets' forces.
    #[test]
    fn a_second_set_of_masses_becomes_point_forces() {
        let craft = aalc_craft();
        let (heavy, light) = (craft.configuration(0), craft.configuration(1));
        let acc = [
            Complex64::new(0.3, -0.1),
            Complex64::new(0.02, 0.01),
            Complex64::new(-0.01, 0.03),
        ];
        let mut field = LoadField::default();
        add_rigid_inertia(&mut field, &heavy, acc);
        add_rigid_inertia(&mut field, &light, acc);
        assert_eq!(field.inertia.masses.len(), heavy.points.len());
        assert_eq!(field.points.len(), light.points.len());
        let mut by_hand = LoadField::default();
        add_rigid_inertia(&mut by_hand, &light, acc);
        let light_forces: Vec<PointForce> = by_hand.inertia.forces().collect();
        assert_eq!(field.points, light_forces);
    }
}
