//! Spectral moments of every response, and the long-term exceedance statistics built on them.
//!
//! Source: Lavis & Bartholomew 1975 Eq. 14 (rms response from the transfer
//! function and the input spectrum), Eq. 15 (mean frequency of response f_e = √m2/(2πσ)),
//! Eq. 16 (long-term rate of loads at or above L: f_L(L) = Σ_c P(c) f_e(c) exp(−L²/2σ(c)²)),
//! the MIL-A-8866 criterion of one exceedance per 50 operating hours. docs/DESIGN.md §6.
//!
//! The response integrals run over the input's absolute frequency (ω for sea, μ for
//! terrain): σ² = Σ w |H|², m2 = Σ w ω_e² |H|², with w the spectral weight of each component.
//! This is the paper's Eq. 14 with the Jacobian absorbed, and it treats following seas (up
//! to three wave frequencies per encounter frequency) without any singularity.

pub mod extremes;
pub mod family;
pub mod linearity;
pub mod longterm;
pub mod relative;

use crate::dynamics::integrals::WaveIntegrals;
use crate::dynamics::{Encounter, Model, Motion};
use crate::environment::Component;
use crate::loads::{self, Integrator, LoadKind, PerKind, Stations};
use crate::units::Dim;
use num_complex::Complex64;

/// The linear model is taken as doubtful where this many rms of a relative motion exceed the
/// depth it has to stay within: the skirt depth on cushion (Ochi & Moran 1979 found the
/// response non-linear from Hs of about one skirt depth), the mean draft hull-borne. The
/// one criterion of the mission's warnings and of `acv-loads response`.
pub const DOUBTFUL_RELATIVE_MOTION_SIGMAS: f64 = 4.0;

/// Whether a relative motion of rms `rms_m` puts the linear model out of its range for a
/// depth `depth_m` (see [`DOUBTFUL_RELATIVE_MOTION_SIGMAS`]).
pub fn relative_motion_is_doubtful(rms_m: f64, depth_m: f64) -> bool {
    DOUBTFUL_RELATIVE_MOTION_SIGMAS * rms_m > depth_m
}

/// The linear model is taken as doubtful where this many rms of the cushion pressure
/// exceed the mean cushion pressure p̄: such excursions empty the cushion (down to
/// atmospheric), far beyond the small perturbations the model is linearised about. The one
/// criterion of `acv-loads response` and `rao`.
pub const DOUBTFUL_PRESSURE_SIGMAS: f64 = 3.0;

/// Whether a cushion pressure of rms `rms_pa` about the mean `mean_pa` puts the linear model
/// out of its range (see [`DOUBTFUL_PRESSURE_SIGMAS`]).
pub fn cushion_pressure_is_doubtful(rms_pa: f64, mean_pa: f64) -> bool {
    DOUBTFUL_PRESSURE_SIGMAS * rms_pa > mean_pa
}

/// Significant wave height per rms wave elevation: Hs = 4 σ_η.
pub const HS_PER_RMS_WAVE_ELEVATION: f64 = 4.0;

/// The amplitude of a regular wave at which a linear response of `rao_abs` per unit wave
/// amplitude reaches `bound` (a relative motion the skirt depth, a pressure amplitude the
/// mean pressure): bound / |H|. Infinite where the response vanishes.
pub fn wave_amplitude_reaching(bound: f64, rao_abs: f64) -> f64 {
    if rao_abs > 0.0 {
        bound / rao_abs
    } else {
        f64::INFINITY
    }
}

/// The significant wave height from which a sea whose energy lies near one frequency
/// (σ = |H| σ_η = |H| Hs/4) makes the response of `rao_abs` break the criterion
/// `sigmas` σ > `bound` ([`DOUBTFUL_RELATIVE_MOTION_SIGMAS`], [`DOUBTFUL_PRESSURE_SIGMAS`]):
/// Hs = 4 bound / (sigmas |H|), i.e. 4/sigmas times [`wave_amplitude_reaching`].
pub fn narrow_band_hs_breaking(bound: f64, rao_abs: f64, sigmas: f64) -> f64 {
    HS_PER_RMS_WAVE_ELEVATION / sigmas * wave_amplitude_reaching(bound, rao_abs)
}

/// Zeroth and second spectral moments of one response.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Moments {
    /// σ², response units squared.
    pub m0: f64,
    /// ∫ ω_e² |H|² S, response units squared per s².
    pub m2: f64,
}

impl Moments {
    #[inline(always)]
    fn add(&mut self, h: Complex64, weight: f64, omega_e: f64) {
        let p = h.norm_sqr() * weight;
        self.m0 += p;
        self.m2 += p * (omega_e * omega_e);
    }
    /// σ = √m0, response units.
    pub fn rms(&self) -> f64 {
        self.m0.sqrt()
    }
    /// Mean frequency of response f_e = √m2 / (2π σ), Hz (Lavis & Bartholomew 1975 Eq. 15); zero-upcrossing rate.
    pub fn mean_frequency_hz(&self) -> f64 {
        if self.m0 > 0.0 {
            (self.m2 / self.m0).sqrt() / (2.0 * std::f64::consts::PI)
        } else {
            0.0
        }
    }
}

/// A motion quantity evaluated from a solved [`Motion`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionChannel {
    /// Heave z at the c.g. (down positive), m per m of surface amplitude.
    Heave,
    /// Pitch θ (bow up), rad/m.
    Pitch,
    /// Roll φ (starboard down), rad/m.
    Roll,
    /// Cushion pressure perturbation, Pa/m.
    Pressure,
    /// Downward hull displacement w = z − xθ + yφ at a point (c.g. axes), m/m.
    Displacement {
        /// Forward of the c.g., m.
        x_m: f64,
        /// Starboard of the c.g., m.
        y_m: f64,
    },
    /// Its rate iω_e w, m/s per m.
    Velocity {
        /// Forward of the c.g., m.
        x_m: f64,
        /// Starboard of the c.g., m.
        y_m: f64,
    },
    /// Downward acceleration at a point (c.g. axes), m/s² per m.
    Acceleration {
        /// Forward of the c.g., m.
        x_m: f64,
        /// Starboard of the c.g., m.
        y_m: f64,
    },
    /// Relative submergence η + w averaged over a footprint (length, width), c.g. axes, m/m.
    RelativeSubmergence {
        /// Forward of the c.g., m.
        x_m: f64,
        /// Starboard of the c.g., m.
        y_m: f64,
        /// Footprint length along x and width along y, m ((0, 0): the point value).
        footprint_m: (f64, f64),
    },
    /// Its rate, iω_e (η + w), m/s per m.
    RelativeVelocity {
        /// Forward of the c.g., m.
        x_m: f64,
        /// Starboard of the c.g., m.
        y_m: f64,
        /// Footprint length along x and width along y, m.
        footprint_m: (f64, f64),
    },
}

impl MotionChannel {
    /// The channel to the bit (its kind and every coordinate's bits), so that two lists can
    /// be compared for exact equality without formatting them.
    pub fn bits(&self) -> (u8, [u64; 4]) {
        let b = |v: [f64; 4]| v.map(f64::to_bits);
        match *self {
            MotionChannel::Heave => (0, [0; 4]),
            MotionChannel::Pitch => (1, [0; 4]),
            MotionChannel::Roll => (2, [0; 4]),
            MotionChannel::Pressure => (3, [0; 4]),
            MotionChannel::Displacement { x_m, y_m } => (4, b([x_m, y_m, 0.0, 0.0])),
            MotionChannel::Velocity { x_m, y_m } => (5, b([x_m, y_m, 0.0, 0.0])),
            MotionChannel::Acceleration { x_m, y_m } => (6, b([x_m, y_m, 0.0, 0.0])),
            MotionChannel::RelativeSubmergence {
                x_m,
                y_m,
                footprint_m,
            } => (7, b([x_m, y_m, footprint_m.0, footprint_m.1])),
            MotionChannel::RelativeVelocity {
                x_m,
                y_m,
                footprint_m,
            } => (8, b([x_m, y_m, footprint_m.0, footprint_m.1])),
        }
    }

    /// The point and footprint whose surface elevation the channel reads, if any.
    pub fn surface_point(&self) -> Option<(f64, f64, (f64, f64))> {
        match *self {
            MotionChannel::RelativeSubmergence {
                x_m,
                y_m,
                footprint_m,
            }
            | MotionChannel::RelativeVelocity {
                x_m,
                y_m,
                footprint_m,
            } => Some((x_m, y_m, footprint_m)),
            _ => None,
        }
    }

    /// [`MotionChannel::eval`] with the channel's surface elevation given
    /// (`m.surface(x, y, footprint)` for the relative-motion channels; ignored by the others).
    pub fn eval_on(&self, m: &Motion, surface: Complex64) -> Complex64 {
        match *self {
            MotionChannel::RelativeSubmergence { x_m, y_m, .. } => {
                surface + m.displacement(x_m, y_m)
            }
            MotionChannel::RelativeVelocity { x_m, y_m, .. } => {
                (surface + m.displacement(x_m, y_m))
                    * Complex64::new(0.0, m.encounter.omega_e_rad_s)
            }
            _ => self.eval(m),
        }
    }

    /// The channel's complex amplitude in the solved motion `m` (per unit surface amplitude).
    pub fn eval(&self, m: &Motion) -> Complex64 {
        match *self {
            MotionChannel::Heave => m.heave,
            MotionChannel::Pitch => m.pitch,
            MotionChannel::Roll => m.roll,
            MotionChannel::Pressure => m.pressure,
            MotionChannel::Displacement { x_m, y_m } => m.displacement(x_m, y_m),
            MotionChannel::Velocity { x_m, y_m } => m.velocity(x_m, y_m),
            MotionChannel::Acceleration { x_m, y_m } => m.acceleration(x_m, y_m),
            MotionChannel::RelativeSubmergence {
                x_m,
                y_m,
                footprint_m,
            } => m.relative_submergence(x_m, y_m, footprint_m),
            MotionChannel::RelativeVelocity {
                x_m,
                y_m,
                footprint_m,
            } => m.relative_velocity(x_m, y_m, footprint_m),
        }
    }
}

/// The motion channels of one point (c.g. axes) in the order the motion-point outputs list
/// them: downward displacement, velocity and acceleration of the hull there, and the
/// relative submergence and relative velocity of the surface at the point (point values, no
/// footprint).
pub fn point_channels(x_m: f64, y_m: f64) -> [MotionChannel; 5] {
    let footprint_m = (0.0, 0.0);
    [
        MotionChannel::Displacement { x_m, y_m },
        MotionChannel::Velocity { x_m, y_m },
        MotionChannel::Acceleration { x_m, y_m },
        MotionChannel::RelativeSubmergence {
            x_m,
            y_m,
            footprint_m,
        },
        MotionChannel::RelativeVelocity {
            x_m,
            y_m,
            footprint_m,
        },
    ]
}

/// What one condition (one spectrum, speed, heading, weight) gives.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ConditionMoments {
    /// One per motion channel, in the order the channels were given.
    pub motions: Vec<Moments>,
    /// Per load kind, then by station.
    pub loads: PerKind<Vec<Moments>>,
    /// Absolute frequencies at which the model could not be solved (left out of the sums).
    pub failed_abs_freq: Vec<f64>,
    /// The input variance the quadrature covers (m0 of the input over the grid), m².
    pub variance_covered_m2: f64,
}

impl ConditionMoments {
    /// The moments of `kind` per station.
    pub fn load(&self, kind: LoadKind) -> &[Moments] {
        &self.loads[kind]
    }
}

/// The transfer functions of one input component, as a source gives them: the motion
/// channels and the five sectional loads at the stations (complex, per unit amplitude).
pub struct Response<'a> {
    /// One complex amplitude per motion channel.
    pub motions: &'a [Complex64],
    /// The sectional loads at the stations (None: motions only).
    pub loads: Option<LoadValues<'a>>,
}

/// The sectional loads of a [`Response`], as complex vectors or as structure of arrays, or
/// still to be integrated.
pub enum LoadValues<'a> {
    /// As complex vectors.
    Complex(&'a loads::Sectional),
    /// As real and imaginary parts apart (the integrator's own output).
    Split(&'a loads::SectionalSoa),
    /// The field and its wave factors, for the integrator to square each station's value
    /// into the sums as it computes it (`Integrator::try_add_squares`; any field it does
    /// not take is integrated into its `out` and squared from there).
    Field {
        /// The integrator at the condition's stations.
        integrator: &'a mut loads::Integrator,
        /// The component's load field.
        field: &'a loads::LoadField,
        /// The wave factors of the field's one wave term at those stations.
        factors: loads::WaveFactors<'a>,
    },
}

/// The one spectral integrator: for every input component asks `respond` for the transfer
/// functions (None: the component could not be solved — recorded, left out, not fatal) and
/// accumulates m0 and m2 of every motion channel and every load at every station.
pub fn accumulate_moments(
    components: &[Component],
    n_motions: usize,
    stations: (usize, usize),
    mut respond: impl FnMut(&Component, &mut dyn FnMut(Response<'_>)) -> bool,
) -> ConditionMoments {
    let (nx, ny) = stations;
    let mut out = ConditionMoments {
        motions: vec![Moments::default(); n_motions],
        loads: PerKind::default(),
        failed_abs_freq: Vec::new(),
        variance_covered_m2: 0.0,
    };
    // The loads' sums as structure of arrays (m0 and m2 apart), so the station loops
    // vectorise without shuffles; the same additions as Moments::add, term for term. As
    // long as the integrator's tables (whole blocks of stations: `loads::padded_len`); the
    // sums past the stations stay +0 and are dropped below.
    let stations_of = |kind: LoadKind| if kind.is_transverse() { ny } else { nx };
    let zeros = |kind: LoadKind| vec![0.0; loads::padded_len(stations_of(kind))];
    let mut m0: PerKind<Vec<f64>> = PerKind::from_fn(zeros);
    let mut m2: PerKind<Vec<f64>> = PerKind::from_fn(zeros);
    let wide = loads::wide_available();
    for c in components {
        let (w, we) = (c.weight_m2, c.omega_e_rad_s);
        let motions = &mut out.motions;
        let (m0, m2) = (&mut m0, &mut m2);
        let solved = respond(c, &mut |r: Response<'_>| {
            add_motion_squares(motions, r.motions, w, we, wide);
            let split = match r.loads {
                Some(LoadValues::Field {
                    integrator,
                    field,
                    factors,
                }) => {
                    if integrator.try_add_squares(field, &factors, (w, we), m0, m2) {
                        return;
                    }
                    integrator.integrate_into(field, Some(&[factors]));
                    &integrator.out
                }
                Some(LoadValues::Split(s)) => s,
                Some(LoadValues::Complex(s)) => {
                    for kind in LoadKind::ALL {
                        add_squares(&mut m0[kind], &mut m2[kind], s.get(kind), w, we);
                    }
                    return;
                }
                None => return,
            };
            for kind in LoadKind::ALL {
                let (s0, s2) = (&mut m0[kind][..], &mut m2[kind][..]);
                add_split_squares(s0, s2, &split.re[kind], &split.im[kind], w, we, wide);
            }
        });
        if solved {
            out.variance_covered_m2 += w;
        } else {
            out.failed_abs_freq.push(c.abs_freq);
        }
    }
    out.loads = PerKind::from_fn(|kind| {
        m0[kind]
            .iter()
            .zip(&m2[kind])
            .take(stations_of(kind))
            .map(|(&m0, &m2)| Moments { m0, m2 })
            .collect()
    });
    out
}

/// [`Moments::add`] of the motion channels' values `h` into their moments; `wide`: in the
/// loop's AVX2 build (the CPU has it: the same operations, so the same bits).
fn add_motion_squares(m: &mut [Moments], h: &[Complex64], w: f64, we: f64, wide: bool) {
    #[cfg(target_arch = "x86_64")]
    if wide {
        // SAFETY: `wide` is true only where the CPU reports AVX2 and FMA
        // (`loads::wide_available`).
        return unsafe { add_motion_squares_avx2(m, h, w, we) };
    }
    let _ = wide;
    add_motion_squares_body(m, h, w, we)
}

/// [`add_motion_squares`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_motion_squares_avx2(m: &mut [Moments], h: &[Complex64], w: f64, we: f64) {
    add_motion_squares_body(m, h, w, we)
}

#[inline(always)]
fn add_motion_squares_body(m: &mut [Moments], h: &[Complex64], w: f64, we: f64) {
    for (m, h) in m.iter_mut().zip(h) {
        m.add(*h, w, we);
    }
}

/// [`Moments::add`] of transfer functions given as real and imaginary parts into the sums
/// `m0`, `m2`; `wide`: in the loop's AVX2 build (the CPU has it: the same operations in the
/// same order four stations at a time, so the same bits).
fn add_split_squares(
    m0: &mut [f64],
    m2: &mut [f64],
    re: &[f64],
    im: &[f64],
    w: f64,
    we: f64,
    wide: bool,
) {
    #[cfg(target_arch = "x86_64")]
    if wide {
        // SAFETY: `wide` is true only where the CPU reports AVX2 and FMA
        // (`loads::wide_available`).
        return unsafe { add_split_squares_avx2(m0, m2, re, im, w, we) };
    }
    let _ = wide;
    add_split_squares_body(m0, m2, re, im, w, we)
}

/// [`add_split_squares`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_split_squares_avx2(m0: &mut [f64], m2: &mut [f64], re: &[f64], im: &[f64], w: f64, we: f64) {
    add_split_squares_body(m0, m2, re, im, w, we)
}

#[inline(always)]
fn add_split_squares_body(m0: &mut [f64], m2: &mut [f64], re: &[f64], im: &[f64], w: f64, we: f64) {
    for (((s0, s2), re), im) in m0.iter_mut().zip(m2).zip(re).zip(im) {
        let p = (re * re + im * im) * w;
        *s0 += p;
        *s2 += p * (we * we);
    }
}

/// [`Moments::add`] of the complex transfer functions `h` into the sums `m0`, `m2`.
fn add_squares(m0: &mut [f64], m2: &mut [f64], h: &[Complex64], w: f64, we: f64) {
    for ((s0, s2), h) in m0.iter_mut().zip(m2).zip(h) {
        let p = h.norm_sqr() * w;
        *s0 += p;
        *s2 += p * (we * we);
    }
}

/// [`accumulate_moments`] with the linear model as the source: the model is solved once per
/// component; with `loads_at` = None only the motions are integrated.
pub fn condition_moments(
    model: &Model,
    components: &[Component],
    motions: &[MotionChannel],
    loads_at: Option<&Stations>,
) -> ConditionMoments {
    let mut integrator = loads_at.map(|st| Integrator::new(&model.cfg.planform, st));
    let factors = integrator.as_ref().map(|i| WaveTables::new(components, i));
    let shared = GeometryTables::new(model, components, motions);
    model_moments(
        model,
        components,
        motions,
        &shared,
        integrator.as_mut().zip(factors.as_ref()),
    )
}

/// The station wave factors of every component of an input at an integrator's stations:
/// they depend on the wave numbers and the stations' distances from the edges only, so
/// every condition of one sea state and heading (all its speeds and weights) shares one
/// table ([`loads::StationWaves`]).
#[derive(Debug, Clone, PartialEq)]
pub struct WaveTables {
    /// One per component, in the input's order.
    pub stations: Vec<loads::StationWaves>,
}

impl WaveTables {
    /// The bytes of values the tables hold ([`loads::StationWaves::bytes`]).
    pub fn bytes(&self) -> usize {
        self.stations.iter().map(loads::StationWaves::bytes).sum()
    }

    /// The tables of `components` at the stations of `integrator`.
    pub fn new(components: &[Component], integrator: &Integrator) -> WaveTables {
        WaveTables {
            stations: components
                .iter()
                .map(|c| loads::StationWaves::new(integrator, c.kx_rad_per_m, c.ky_rad_per_m))
                .collect(),
        }
    }
}

impl WaveTables {
    /// [`WaveTables::new`], the along halves taken from `mirror`, the tables of an input
    /// whose wave numbers along are `mirror_kx_rad_per_m` (one per component), where a
    /// component's k_x is the mirror's to the bit or its negative
    /// ([`loads::StationWaves::with_along`]): a heading and its mirror image about the
    /// centreline (±β) have the same k_x, head and following seas opposite ones. Any other
    /// component's table is computed.
    pub fn with_mirror(
        components: &[Component],
        integrator: &Integrator,
        mirror_kx_rad_per_m: &[f64],
        mirror: &WaveTables,
    ) -> WaveTables {
        WaveTables {
            stations: components
                .iter()
                .enumerate()
                .map(|(j, c)| {
                    let (kx, ky) = (c.kx_rad_per_m, c.ky_rad_per_m);
                    let shared = mirror_kx_rad_per_m
                        .get(j)
                        .zip(mirror.stations.get(j))
                        .filter(|(m, _)| m.abs().to_bits() == kx.abs().to_bits());
                    match shared {
                        Some((m, t)) => {
                            let conjugate = m.to_bits() != kx.to_bits();
                            loads::StationWaves::with_along(integrator, t, conjugate, ky)
                        }
                        None => loads::StationWaves::new(integrator, kx, ky),
                    }
                })
                .collect(),
        }
    }
}

/// What one geometry (planform in c.g. axes, surface depth, motion channels) needs per
/// component whatever the speed: the planform integrals, the wave phases on the planform and
/// each channel's footprint-averaged surface elevation.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryTables {
    /// The planform integrals per component.
    pub integrals: Vec<WaveIntegrals>,
    /// The wave phases on the planform per component (for the sectional loads).
    pub phases: Vec<loads::WavePhases>,
    /// Per component, per motion channel (0 for channels without a surface).
    pub surfaces: Vec<Complex64>,
}

/// A channel's point, its phase there, its footprint and its surface elevation.
type SurfaceAt = ((f64, f64), Complex64, (f64, f64), Complex64);

impl GeometryTables {
    /// The tables of `components` for `model`'s geometry and the channels `motions`.
    pub fn new(model: &Model, components: &[Component], motions: &[MotionChannel]) -> Self {
        let mut surfaces = Vec::with_capacity(components.len() * motions.len());
        for c in components {
            let (kx, ky) = (c.kx_rad_per_m, c.ky_rad_per_m);
            // The phase at a point is shared by its footprints, a footprint's surface by the
            // submergence and the velocity channel.
            let mut last: Option<SurfaceAt> = None;
            for ch in motions {
                let Some((x, y, fp)) = ch.surface_point() else {
                    surfaces.push(Complex64::new(0.0, 0.0));
                    continue;
                };
                let phase = match last {
                    Some((at, ph, _, _)) if at == (x, y) => ph,
                    _ => Complex64::from_polar(1.0, -(kx * x + ky * y)),
                };
                let surface = match last {
                    Some((at, _, f, s)) if at == (x, y) && f == fp => s,
                    _ => crate::dynamics::footprint_surface(phase, kx, ky, fp),
                };
                last = Some(((x, y), phase, fp, surface));
                surfaces.push(surface);
            }
        }
        let pf = &model.cfg.planform;
        GeometryTables {
            integrals: components
                .iter()
                .map(|c| model.integrals(c.kx_rad_per_m, c.ky_rad_per_m))
                .collect(),
            phases: components
                .iter()
                .map(|c| loads::WavePhases::new(pf, c.kx_rad_per_m, c.ky_rad_per_m))
                .collect(),
            surfaces,
        }
    }
}

impl GeometryTables {
    /// These tables for `model`, whose planform and channels are the ones they were made for
    /// but whose surface depth may differ: only the attenuation e^{−kT} depends on the depth,
    /// so the rest is kept (the same values as [`GeometryTables::new`] for `model`, to the bit).
    pub fn at_depth(&self, model: &Model, components: &[Component]) -> GeometryTables {
        let mut t = self.clone();
        for (w, c) in t.integrals.iter_mut().zip(components) {
            w.attenuation = model.attenuation(c.kx_rad_per_m, c.ky_rad_per_m);
        }
        t
    }
}

/// The model as the source of [`accumulate_moments`], with the speed-independent tables
/// given: per component one solve, the motion channels, and (with `loads`) the seaway load
/// field integrated at the integrator's stations. No allocation per component.
pub fn model_moments(
    model: &Model,
    components: &[Component],
    motions: &[MotionChannel],
    shared: &GeometryTables,
    mut loads: Option<(&mut Integrator, &WaveTables)>,
) -> ConditionMoments {
    let (nx, ny) = loads.as_ref().map(|(i, _)| i.len()).unwrap_or((0, 0));
    let nm = motions.len();
    let mut values = vec![Complex64::new(0.0, 0.0); nm];
    let plan = plan_channels(motions);
    let mut displacements = vec![Complex64::new(0.0, 0.0); plan.points.len()];
    let mut field = loads::SeawayField::new(model);
    let mut index = 0;
    accumulate_moments(components, nm, (nx, ny), |c, sink| {
        let j = index;
        index += 1;
        let e = Encounter {
            kx_rad_per_m: c.kx_rad_per_m,
            ky_rad_per_m: c.ky_rad_per_m,
            omega_e_rad_s: c.omega_e_rad_s,
        };
        let Ok(motion) = model.solve_with(e, shared.integrals[j]) else {
            return false;
        };
        let surfaces = &shared.surfaces[j * nm..(j + 1) * nm];
        eval_channels(
            &plan,
            motions,
            &motion,
            surfaces,
            &mut values,
            &mut displacements,
        );
        let s = match loads.as_mut() {
            Some((integrator, tables)) => {
                let field = field.fill(&motion);
                let factors = loads::WaveFactors {
                    stations: &tables.stations[j],
                    phases: shared.phases[j],
                };
                Some(LoadValues::Field {
                    integrator,
                    field,
                    factors,
                })
            }
            None => None,
        };
        sink(Response {
            motions: &values,
            loads: s,
        });
        true
    })
}

/// How [`eval_channels`] evaluates one channel, decided once per channel list.
#[derive(Debug, Clone, Copy, PartialEq)]
enum ChannelStep {
    /// [`MotionChannel::eval`].
    Eval,
    /// A relative submergence s = η + w, or with `rate` its rate iω_e s: `point` indexes
    /// [`ChannelPlan::points`], where the hull displacement w is.
    Relative { point: usize, rate: bool },
}

/// The steps of a channel list, and the distinct hull points its relative channels stand
/// at (consecutive channels at one point share it: a hard point's footprints).
#[derive(Debug, Clone, PartialEq)]
struct ChannelPlan {
    steps: Vec<ChannelStep>,
    points: Vec<(f64, f64)>,
}

/// The [`ChannelPlan`] of `motions`: the displacement at a hard point is computed once for
/// all its channels.
fn plan_channels(motions: &[MotionChannel]) -> ChannelPlan {
    let mut points: Vec<(f64, f64)> = Vec::new();
    let steps = motions
        .iter()
        .map(|ch| {
            let Some((x, y, _)) = ch.surface_point() else {
                return ChannelStep::Eval;
            };
            if points.last() != Some(&(x, y)) {
                points.push((x, y));
            }
            ChannelStep::Relative {
                point: points.len() - 1,
                rate: matches!(ch, MotionChannel::RelativeVelocity { .. }),
            }
        })
        .collect();
    ChannelPlan { steps, points }
}

/// [`MotionChannel::eval_on`] of every channel into `values`, following the plan;
/// `displacements`: scratch, one per plan point. The same operations per channel as
/// `eval_on` (the rate iω_e s written out: 0·s.re − ω_e s.im is −ω_e s.im exactly), so
/// the same values wherever they are non-zero.
fn eval_channels(
    plan: &ChannelPlan,
    motions: &[MotionChannel],
    m: &Motion,
    surfaces: &[Complex64],
    values: &mut [Complex64],
    displacements: &mut [Complex64],
) {
    let we = m.encounter.omega_e_rad_s;
    for (w, &(x, y)) in displacements.iter_mut().zip(&plan.points) {
        *w = m.displacement(x, y);
    }
    for (((v, step), ch), surface) in values
        .iter_mut()
        .zip(&plan.steps)
        .zip(motions)
        .zip(surfaces)
    {
        *v = match *step {
            ChannelStep::Eval => ch.eval(m),
            ChannelStep::Relative { point, rate } => {
                let s = surface + displacements[point];
                if rate {
                    Complex64::new(-(we * s.im), we * s.re)
                } else {
                    s
                }
            }
        };
    }
}

/// The outcome of a frequency-grid convergence check.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Convergence {
    /// Largest relative change of any rms or rate rms, √m0 or √m2 (motions: of the
    /// channel; loads: of the distribution's largest) when the grid step was last halved
    /// ([`largest_change`]).
    pub relative_change: f64,
    /// The grid the returned moments were computed on.
    pub grid: crate::environment::GridSpec,
}

/// The largest relative change of any rms between two results of one condition (the
/// grid-convergence measure): of every response (√m0), and of the loads' rates (√m2, the
/// rms of the time derivative), since the mean frequency f_e = √m2 / 2π√m0 of a load is what
/// the long-term rates (Eq. 16) carry. The motions' rates enter no long-term level, and an
/// acceleration's rate (jerk) has no finite m2 on a spectrum with an ω⁻⁵ tail, so they are
/// not checked.
pub fn largest_change(a: &ConditionMoments, b: &ConditionMoments) -> f64 {
    let rms2 = |m: &Moments| m.m2.sqrt();
    largest_change_of(a, b, Moments::rms, true).max(largest_change_of(a, b, rms2, false))
}

/// [`largest_change`] of one root moment `of` (√m0 or √m2), of the loads and, if `motions`,
/// of the motion channels.
fn largest_change_of(
    a: &ConditionMoments,
    b: &ConditionMoments,
    of: fn(&Moments) -> f64,
    motions: bool,
) -> f64 {
    let rel = |x: f64, y: f64, scale: f64| {
        if scale > 0.0 {
            (x - y).abs() / scale
        } else {
            0.0
        }
    };
    let mut worst: f64 = 0.0;
    // A response that is zero by symmetry (roll in head seas) is round-off; 1e-10 in SI
    // (m, rad, Pa, m/s², and per second for the rates) is far below any real response.
    if motions {
        for (p, q) in a.motions.iter().zip(&b.motions) {
            worst = worst.max(rel(of(p), of(q), of(q).max(1e-10)));
        }
    }
    // Loads: relative to the distribution's largest value, but not below 1e-6 of the largest
    // load of the same kind (force or moment), for the same reason.
    let peak = |k: LoadKind| b.loads[k].iter().map(of).fold(0.0, f64::max);
    let largest = |dim: Dim| {
        LoadKind::ALL
            .into_iter()
            .filter(|k| k.dim() == dim)
            .map(peak)
            .fold(0.0, f64::max)
    };
    let (force, moment) = (largest(Dim::Force), largest(Dim::Moment));
    for k in LoadKind::ALL {
        let floor = 1e-6 * if k.dim() == Dim::Force { force } else { moment };
        let scale = peak(k).max(floor);
        for (p, q) in a.loads[k].iter().zip(&b.loads[k]) {
            worst = worst.max(rel(of(p), of(q), scale));
        }
    }
    worst
}

/// [`condition_moments`] on `grid`, then on grids of half the step, until halving changes
/// no rms by more than `tolerance` (relative); `env` is a long-crested environment or a
/// short-crested sea (`environment::ShortCrested`), whose directions share each grid; an error names the change reached when four
/// halvings do not get there, so no unconverged figure is reported as an answer.
#[allow(clippy::too_many_arguments)]
pub fn converged_condition_moments(
    model: &Model,
    env: &(impl crate::environment::ComponentSource + ?Sized),
    speed_mps: f64,
    heading_rad: f64,
    grid: &crate::environment::GridSpec,
    motions: &[MotionChannel],
    loads_at: Option<&Stations>,
    tolerance: f64,
) -> crate::Result<(ConditionMoments, Convergence)> {
    let comps = |g: &crate::environment::GridSpec| {
        env.components_at(speed_mps, heading_rad, g)
            .map_err(crate::Error::from)
    };
    let mut g = *grid;
    let mut prev = condition_moments(model, &comps(&g)?, motions, loads_at);
    let mut change = f64::INFINITY;
    for _ in 0..4 {
        let finer = g.refined();
        let next = condition_moments(model, &comps(&finer)?, motions, loads_at);
        change = largest_change(&prev, &next);
        g = finer;
        prev = next;
        if change <= tolerance {
            return Ok((
                prev,
                Convergence {
                    relative_change: change,
                    grid: g,
                },
            ));
        }
    }
    Err(crate::error::NotConverged {
        relative_change: change,
        tolerance,
    }
    .into())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A field handed over as `LoadValues::Field` that the one-pass route does not take (a
    /// point force in it) is integrated and squared: the moments of handing over the
    /// integrated loads (`LoadValues::Split`), and the one-pass route's for the field
    /// without it, both to the bit.
    #[test]
    fn a_handed_over_field_gets_the_moments_of_its_integrated_loads() {
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        let model = Model::new(&craft.configuration(0));
        let spec = loads::StationSpec::Count {
            along: 23,
            across: 5,
        };
        let st = loads::Stations::new(&model.cfg, &spec).unwrap();
        let comps: Vec<Component> = [(0.6, 0.04), (1.1, 0.02)]
            .map(|(omega, w)| {
                let e = crate::dynamics::Encounter::deep_water(omega, 10.0, 2.3);
                Component {
                    abs_freq: omega,
                    k_rad_per_m: omega * omega / 9.80665,
                    kx_rad_per_m: e.kx_rad_per_m,
                    ky_rad_per_m: e.ky_rad_per_m,
                    omega_e_rad_s: e.omega_e_rad_s,
                    weight_m2: w,
                }
            })
            .to_vec();
        let field = |c: &Component, point: bool| {
            let e = Encounter {
                kx_rad_per_m: c.kx_rad_per_m,
                ky_rad_per_m: c.ky_rad_per_m,
                omega_e_rad_s: c.omega_e_rad_s,
            };
            let mut f = loads::seaway_field(&model, &model.solve(e).unwrap());
            if point {
                f.points.push(loads::PointForce {
                    force_n: Complex64::new(3e4, -1e4),
                    x_m: 2.0,
                    y_m: 0.5,
                });
            }
            f
        };
        let planform = &model.cfg.planform;
        let run = |point: bool, handed_over: bool| {
            let mut integrator = Integrator::new(planform, &st);
            let n = integrator.len();
            accumulate_moments(&comps, 0, n, |c, sink| {
                let f = field(c, point);
                let (kx, ky) = (c.kx_rad_per_m, c.ky_rad_per_m);
                let stations = loads::StationWaves::new(&integrator, kx, ky);
                let factors = loads::WaveFactors {
                    stations: &stations,
                    phases: loads::WavePhases::new(planform, kx, ky),
                };
                let loads = if handed_over {
                    LoadValues::Field {
                        integrator: &mut integrator,
                        field: &f,
                        factors,
                    }
                } else {
                    integrator.integrate_into(&f, Some(&[factors]));
                    LoadValues::Split(&integrator.out)
                };
                sink(Response {
                    motions: &[],
                    loads: Some(loads),
                });
                true
            })
            .loads
        };
        for point in [true, false] {
            let (handed, integrated) = (run(point, true), run(point, false));
            assert!(handed[LoadKind::Bending].iter().any(|m| m.m0 > 0.0));
            assert_eq!(handed, integrated, "point force {point}");
        }
    }

    /// The AVX2 build of the moment sums gives the baseline build's bits (no FMA), for the
    /// loads' (real and imaginary parts apart) and the motion channels'.
    #[test]
    fn wide_and_baseline_moment_sums_agree_to_the_bit() {
        if !loads::wide_available() {
            return;
        }
        let n = 61;
        let re: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() * 1e6).collect();
        let im: Vec<f64> = (0..n).map(|i| (i as f64 * 1.3).cos() * 3e5).collect();
        let mut sums = [vec![0.5; n], vec![0.25; n], vec![0.5; n], vec![0.25; n]];
        let [a0, a2, b0, b2] = &mut sums;
        for k in 0..5 {
            let (w, we) = (0.01 * (k + 1) as f64, 0.3 + k as f64);
            add_split_squares(a0, a2, &re, &im, w, we, false);
            add_split_squares(b0, b2, &re, &im, w, we, true);
        }
        assert_eq!(a0, b0);
        assert_eq!(a2, b2);
        // The motion channels' sums likewise (pairs of m0, m2 per channel).
        let h: Vec<Complex64> = re
            .iter()
            .zip(&im)
            .map(|(&r, &i)| Complex64::new(r, i))
            .collect();
        let start = Moments { m0: 0.5, m2: 0.25 };
        let (mut a, mut b) = (vec![start; n], vec![start; n]);
        for k in 0..5 {
            let (w, we) = (0.01 * (k + 1) as f64, 0.3 + k as f64);
            add_motion_squares(&mut a, &h, w, we, false);
            add_motion_squares(&mut b, &h, w, we, true);
        }
        assert_eq!(a, b);
    }

    /// A mirrored heading's station tables taken from its mirror image (±β: the same k_x;
    /// 0° and 180°: opposite ones) are the tables computed for it; a heading whose k_x is
    /// neither has its tables computed, whatever mirror it is given.
    #[test]
    fn wave_tables_from_a_mirrored_heading_are_the_tables_computed_for_it() {
        use crate::environment::{Environment, GridSpec, SeaSpectrum};
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        let model = Model::new(&craft.configuration(0));
        let spec = loads::StationSpec::Count {
            along: 59,
            across: 5,
        };
        let st = Stations::new(&model.cfg, &spec).unwrap();
        let integ = Integrator::new(&model.cfg.planform, &st);
        let env = Environment::Sea(SeaSpectrum::pierson_moskowitz(1.5).unwrap());
        let comps = |deg: f64| {
            env.components(5.0, deg.to_radians(), &GridSpec::default())
                .unwrap()
        };
        for (from, to) in [(135.0, -135.0), (0.0, 180.0), (90.0, -90.0), (135.0, 90.0)] {
            let (a, b) = (comps(from), comps(to));
            let kx: Vec<f64> = a.iter().map(|c| c.kx_rad_per_m).collect();
            let mirror = WaveTables::new(&a, &integ);
            let shared = WaveTables::with_mirror(&b, &integ, &kx, &mirror);
            assert_eq!(shared, WaveTables::new(&b, &integ), "{from}° to {to}°");
            assert_ne!(shared, mirror, "{from}° to {to}°");
        }
    }

    /// The tables of one geometry moved to another surface depth (the same weight off
    /// cushion) are the tables built afresh for that depth, to the bit: only the attenuation
    /// differs, and it is not 1 off cushion.
    #[test]
    fn geometry_tables_at_another_depth_are_the_tables_built_there() {
        use crate::environment::{Environment, GridSpec, SeaSpectrum};
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        let env = Environment::Sea(SeaSpectrum::pierson_moskowitz(1.5).unwrap());
        let channels = vec![
            MotionChannel::Heave,
            MotionChannel::RelativeSubmergence {
                x_m: 20.0,
                y_m: 3.0,
                footprint_m: (2.4, 4.8),
            },
        ];
        for weight in [0, 1] {
            let on = Model::new(&craft.configuration(weight));
            let off = Model::new(&craft.floating_configuration(weight, 0.2));
            assert!(off.cfg.surface_depth_m > 0.0);
            for heading_deg in [180.0, 135.0, 90.0] {
                let comps = env
                    .components(5.0, f64::to_radians(heading_deg), &GridSpec::default())
                    .unwrap();
                let built = GeometryTables::new(&off, &comps, &channels);
                let moved = GeometryTables::new(&on, &comps, &channels).at_depth(&off, &comps);
                assert_eq!(moved, built, "weight {weight}, {heading_deg}°");
                assert!(built.integrals.iter().any(|w| w.attenuation < 0.99));
            }
        }
    }

    /// The shared evaluation gives `eval_on`'s values (to the bit where non-zero) for
    /// hard-point channels (three footprints per point) mixed with the other kinds.
    #[test]
    fn shared_channel_evaluation_is_eval_on() {
        let text = include_str!("../../data/craft/aalc-150.yaml");
        let craft = crate::dynamics::read_craft("aalc-150.yaml", text).unwrap();
        let model = Model::new(&craft.configuration(0));
        let mut channels = vec![MotionChannel::Heave, MotionChannel::Roll];
        for (x, y) in [(20.0, 0.0), (20.0, 5.0), (-10.0, -5.0)] {
            for scale in [1.0, 0.5, 2.0] {
                let footprint_m = (2.4 * scale, 4.8 * scale);
                channels.push(MotionChannel::RelativeSubmergence {
                    x_m: x,
                    y_m: y,
                    footprint_m,
                });
                channels.push(MotionChannel::RelativeVelocity {
                    x_m: x,
                    y_m: y,
                    footprint_m,
                });
            }
            channels.push(MotionChannel::Acceleration { x_m: x, y_m: y });
            channels.push(MotionChannel::RelativeVelocity {
                x_m: x,
                y_m: y,
                footprint_m: (0.0, 0.0),
            });
        }
        for (omega, heading_deg) in [(0.4, 180.0), (1.1, 135.0), (2.5, 90.0), (0.9, 0.0)] {
            let e = Encounter::deep_water(omega, 15.0, f64::to_radians(heading_deg));
            let motion = model.solve(e).unwrap();
            let surfaces: Vec<Complex64> = channels
                .iter()
                .map(|ch| match ch.surface_point() {
                    Some((x, y, fp)) => motion.surface(x, y, fp),
                    None => Complex64::new(0.0, 0.0),
                })
                .collect();
            let mut values = vec![Complex64::new(0.0, 0.0); channels.len()];
            let plan = plan_channels(&channels);
            let mut scratch = vec![Complex64::new(0.0, 0.0); plan.points.len()];
            eval_channels(
                &plan,
                &channels,
                &motion,
                &surfaces,
                &mut values,
                &mut scratch,
            );
            for ((ch, s), v) in channels.iter().zip(&surfaces).zip(&values) {
                let want = ch.eval_on(&motion, *s);
                let same = |a: f64, b: f64| a == b || (a == 0.0 && b == 0.0);
                assert!(
                    same(v.re, want.re) && same(v.im, want.im),
                    "{ch:?}: {v} against {want}"
                );
            }
        }
    }
}
