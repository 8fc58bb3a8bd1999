//! The nonlinear model of Carrier, Magnuson & Swift (1978) in a long-crested irregular sea:
//! random-phase superposition of regular components (seeded, so a run is reproducible),
//! and the statistics of the simulated motions against the simulation's exact linearisation.
//!
//! Sea: η(x, y, t) = Σ_c a_c cos(ω_e,c t − k_x,c x − k_y,c y + ε_c), with N components at
//! frequencies jittered uniformly inside N equal bins of [0.6, 5] ω_p (ω_p the spectrum's
//! peak; the band leaves out < 0.3 % of a Pierson–Moskowitz variance), a_c = √(2 S(ω_c) Δω),
//! ε_c uniform on [0, 2π) from SplitMix64 seeded by `seed`. The jitter keeps the record from
//! repeating with period 2π/Δω. Same axes and signs as `crate::nonlinear` (η up, z down).
//!
//! Statistics, per channel x (heave, pitch, roll, bow vertical acceleration, cushion
//! pressure), over the record after `skip_s`:
//! - rms of x − x̄ against the linear rms σ_L = √Σ_c |H_c|² a_c²/2 of the same sea, with H the
//!   simulation's exact linearisation (`nonlinear::linearise`), and against the same
//!   craft's rms over the continuous spectrum (the project's frequency grid);
//! - two sampling errors of an rms over a record of length T. Against σ_L of the same
//!   components (amplitudes fixed, phases random) only the beats between components
//!   fluctuate: σ̂² − σ_L² = Σ_{c<d} Re{A_c A_d* D_cd} with D_cd = (1/T)∫e^{i(ω_e,c − ω_e,d)t} dt,
//!   so Var(σ̂²) = Σ_{c<d} 2 v_c v_d sinc²((ω_e,c − ω_e,d)T/2) (sum-frequency and mean-removal
//!   terms, O(1/ω_e T), left out) and the relative standard error of σ̂ is ½ √Var / σ_L²,
//!   v_c = |H_c|² a_c²/2. As an estimate of the rms of the sea itself (a Gaussian process,
//!   against `rms_linear_spectrum`), Var(σ̂²) = (2/T) ∫R(τ)² dτ = (2π/T) ∫ S_x(ω_e)² dω_e
//!   (one-sided S_x, Parseval): relative error ½ √((2π/T) Σ_c v_c²/Δω_e,c) / σ_L², with
//!   Δω_e,c = |dω_e/dω| Δω the component's bin in encounter frequency — several times larger
//!   (the components' amplitudes do not scatter as a real sea's do);
//! - up-crossings of the levels 0, σ_L and 2σ_L counted in the record against Rice's
//!   expected count T ν⁺(u) = T/(2π) √(m2/m0) exp(−u²/2m0) (m_n = Σ ω_e,c^n v_c); the count is
//!   compared within a Poisson standard error √(T ν⁺) (conservative at the zero level, where
//!   crossings are more regular than Poisson; fair at high levels, Cramér's limit).

use super::harmonic::{time_series_in, Sample};
use super::linearise::Linearisation;
use super::{NonlinearModel, Sea, STATE};
use crate::dynamics::Encounter;
use crate::environment::{Environment, GridSpec, SeaSpectrum};
use crate::error::{Error, Result};
use num_complex::Complex64;
use std::f64::consts::PI;

/// One regular component of an irregular sea.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaComponent {
    /// Absolute (wave) frequency ω, rad/s.
    pub omega_rad_s: f64,
    /// Amplitude a_c = √(2 S(ω_c) Δω), m.
    pub amplitude_m: f64,
    /// Phase ε_c, rad.
    pub phase_rad: f64,
    /// Its wavenumber and encounter frequency.
    pub encounter: Encounter,
    /// Width of its bin in encounter frequency |dω_e/dω| Δω, rad/s.
    pub bin_encounter_rad_s: f64,
}

/// A long-crested random-phase sea laid out for one model's cells.
#[derive(Debug, Clone)]
pub struct IrregularSea {
    /// The components.
    pub components: Vec<SeaComponent>,
    /// The sea rises as ½(1 − cos πt/T_r) over the first T_r seconds.
    pub ramp_s: f64,
    /// e^{−i(k_x x_i + k_y y_i)} per component (outer) and cell (inner).
    cell_phasors: Vec<Complex64>,
    /// Planform integral ∫∫ e^{−ik·x} dA per component, m².
    pumping: Vec<Complex64>,
    ncell: usize,
}

impl IrregularSea {
    /// `count` components of `spectrum` met at `speed_mps` and `heading_rad` (χ = π head
    /// seas), phases from `seed`, ramped in over `ramp_s`.
    pub fn new(
        model: &NonlinearModel,
        spectrum: &SeaSpectrum,
        speed_mps: f64,
        heading_rad: f64,
        count: usize,
        seed: u64,
        ramp_s: f64,
    ) -> Result<IrregularSea> {
        if !(2..=20_000).contains(&count) {
            return Err(Error::Argument {
                argument: "components",
                message: format!("an irregular sea needs 2 to 20000 components (got {count})"),
            });
        }
        let wp = spectrum.peak_omega_rad_s();
        let (lo, hi) = (0.6 * wp, 5.0 * wp);
        let dw = (hi - lo) / count as f64;
        let mut rng = crate::test_rng::SplitMix(seed);
        let u_over_g = speed_mps * heading_rad.cos() / crate::units::G_STANDARD_MPS2;
        let components: Vec<SeaComponent> = (0..count)
            .map(|c| {
                let w = lo + (c as f64 + rng.uniform()) * dw;
                let phase = 2.0 * PI * rng.uniform();
                SeaComponent {
                    omega_rad_s: w,
                    amplitude_m: (2.0 * spectrum.density(w) * dw).sqrt(),
                    phase_rad: phase,
                    encounter: Encounter::deep_water(w, speed_mps, heading_rad),
                    // ω_e = ω − ω² U cos χ / g; near its turning point keep a tenth of Δω.
                    bin_encounter_rad_s: ((1.0 - 2.0 * w * u_over_g).abs() * dw).max(0.1 * dw),
                }
            })
            .collect();
        let ncell = model.cells.len();
        let mut cell_phasors = Vec::with_capacity(count * ncell);
        let mut pumping = Vec::with_capacity(count);
        for c in &components {
            let e = &c.encounter;
            cell_phasors.extend(model.cells.iter().map(|cell| {
                Complex64::from_polar(
                    1.0,
                    -(e.kx_rad_per_m * cell.x_m + e.ky_rad_per_m * cell.y_m),
                )
            }));
            pumping.push(model.integrals(e).i1);
        }
        Ok(IrregularSea {
            components,
            ramp_s,
            cell_phasors,
            pumping,
            ncell,
        })
    }

    /// Significant height of the components, 4 √(Σ a²/2), m.
    pub fn hs_m(&self) -> f64 {
        4.0 * self.variance_m2().sqrt()
    }

    fn variance_m2(&self) -> f64 {
        self.components
            .iter()
            .map(|c| 0.5 * c.amplitude_m * c.amplitude_m)
            .sum()
    }

    fn ramp(&self, t: f64) -> (f64, f64) {
        super::Wave {
            ramp_s: self.ramp_s,
            ..super::Wave::CALM
        }
        .ramp(t)
    }
}

impl Sea for IrregularSea {
    fn surface(&self, model: &NonlinearModel, t: f64, cells: &mut Vec<(f64, f64)>) -> f64 {
        let _ = model;
        let (r, rd) = self.ramp(t);
        cells.clear();
        cells.resize(self.ncell, (0.0, 0.0));
        let mut pump = 0.0;
        for (ci, c) in self.components.iter().enumerate() {
            let we = c.encounter.omega_e_rad_s;
            let e = Complex64::from_polar(c.amplitude_m, we * t + c.phase_rad);
            // η = Re{r e Φ}, η̇ = Re{(ṙ + iω_e r) e Φ}.
            let (eta, rate) = (e * r, e * Complex64::new(rd, we * r));
            let ph = &self.cell_phasors[ci * self.ncell..(ci + 1) * self.ncell];
            for (out, p) in cells.iter_mut().zip(ph) {
                out.0 += (eta * p).re;
                out.1 += (rate * p).re;
            }
            pump += (eta * self.pumping[ci]).re;
        }
        pump
    }

    fn at_cg(&self, t: f64) -> f64 {
        let r = self.ramp(t).0;
        self.components
            .iter()
            .map(|c| r * c.amplitude_m * (c.encounter.omega_e_rad_s * t + c.phase_rad).cos())
            .sum()
    }
}

/// The channels compared, in order, with their SI unit.
pub const CHANNELS: [(&str, &str); 5] = [
    ("heave", "m"),
    ("pitch", "rad"),
    ("roll", "rad"),
    ("bow_acceleration", "m/s2"),
    ("cushion_pressure", "Pa"),
];

/// Statistics of one channel of an irregular-sea run.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ChannelStats {
    /// Channel name (see [`CHANNELS`]).
    pub name: &'static str,
    /// rms of the simulated record about its mean, SI.
    pub rms_nonlinear: f64,
    /// Linear rms (the exact linearisation) in the simulated components, SI.
    pub rms_linear: f64,
    /// Linear rms (the exact linearisation) over the continuous spectrum (frequency grid), SI.
    pub rms_linear_spectrum: f64,
    /// Relative standard error of the record's rms against `rms_linear` (the same
    /// components, random phases: module docs).
    pub rms_relative_std_error: f64,
    /// Relative standard error of the record's rms as an estimate of a Gaussian sea's
    /// (against `rms_linear_spectrum`: module docs).
    pub rms_relative_std_error_sea: f64,
    /// Mean of the simulated record (offset from the calm equilibrium), SI.
    pub mean_nonlinear: f64,
    /// Levels above the mean (0, σ_L, 2σ_L), SI.
    pub levels: [f64; 3],
    /// Up-crossings of each level counted in the record.
    pub upcrossings: [usize; 3],
    /// Rice's expected count for the linear process at each level.
    pub upcrossings_rice: [f64; 3],
}

/// An irregular-sea run and its statistics.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct IrregularRun {
    /// The time series.
    pub samples: Vec<Sample>,
    /// Start of the analysed record, s.
    pub skip_s: f64,
    /// Per channel, in the order of [`CHANNELS`].
    pub stats: Vec<ChannelStats>,
    /// Significant height of the simulated components, m.
    pub hs_m: f64,
}

/// How an irregular-sea run is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IrregularOptions {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Output (and analysis) interval, s.
    pub dt_s: f64,
    /// Number of components.
    pub components: usize,
    /// Seed of the random phases and jitter.
    pub seed: u64,
    /// Ramp-in time, s.
    pub ramp_s: f64,
    /// Record left out of the statistics (ramp and transient), s.
    pub skip_s: f64,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
}

impl Default for IrregularOptions {
    fn default() -> Self {
        IrregularOptions {
            duration_s: 1800.0,
            dt_s: 0.1,
            components: 200,
            seed: 1,
            ramp_s: 20.0,
            skip_s: 60.0,
            rtol: 1e-5,
        }
    }
}

/// The linear transfer functions for one encounter, per unit amplitude at the c.g.: heave
/// m, pitch rad, roll rad, bow vertical acceleration m/s², pressure Pa. They are those of the
/// simulation's exact linearisation (`super::linearise`), the limit it reaches as the sea
/// vanishes, so that a ratio to them measures the simulation's nonlinearity alone (the linear
/// model of the same craft differs from it by the trim of a craft whose c.g. is off the
/// centroid: docs/nonlinear.md).
fn linear_channels(
    model: &NonlinearModel,
    lin: &Linearisation,
    e: &Encounter,
) -> Result<[Complex64; 5]> {
    let h = lin.rao(model, e)?;
    let x_bow = model.cfg.planform.x_fwd_m;
    let w2 = e.omega_e_rad_s * e.omega_e_rad_s;
    Ok([h[0], h[1], h[2], -w2 * (h[0] - x_bow * h[1]), h[3]])
}

/// The simulated channels at one sample (SI), in the order of [`CHANNELS`].
fn simulated_channels(model: &NonlinearModel, s: &Sample) -> [f64; 5] {
    let f = &s.snapshot.force;
    let acc = model.mass_inv * nalgebra::Vector3::new(f[0], f[1], f[2]);
    let x_bow = model.cfg.planform.x_fwd_m;
    [
        s.state[0],
        s.state[1],
        s.state[2],
        acc[0] - x_bow * acc[1],
        s.snapshot.pressure_pa - model.p0_pa,
    ]
}

/// Runs `model` in `sea` and compares the record with the simulation's exact linearisation
/// (`spectrum` gives the continuous-spectrum reference).
pub fn run(
    model: &NonlinearModel,
    sea: &IrregularSea,
    spectrum: &SeaSpectrum,
    speed_mps: f64,
    heading_rad: f64,
    opts: &IrregularOptions,
) -> Result<IrregularRun> {
    if !(opts.skip_s >= 0.0 && opts.duration_s > opts.skip_s + 10.0 * opts.dt_s) {
        return Err(Error::Argument {
            argument: "duration",
            message: format!(
                "the duration ({} s) must exceed the transient left out ({} s) by ten output steps",
                opts.duration_s, opts.skip_s
            ),
        });
    }
    let sigma = sea.variance_m2().sqrt();
    let wp = spectrum.peak_omega_rad_s();
    let kp = wp * wp / crate::units::G_STANDARD_MPS2;
    let air = model.rho_a * model.cfg.planform.area_m2() * sigma;
    let scale: [f64; STATE] = [
        sigma,
        kp * sigma,
        kp * sigma,
        sigma * wp,
        kp * sigma * wp,
        kp * sigma * wp,
        air,
        0.0,
        0.0,
    ];
    let h0 = (0.01 * 2.0 * PI / wp).min(opts.dt_s);
    let samples = time_series_in(
        model,
        sea,
        &scale,
        h0,
        opts.duration_s,
        opts.dt_s,
        opts.rtol,
    )?;
    let stats = statistics(model, sea, spectrum, speed_mps, heading_rad, &samples, opts)?;
    Ok(IrregularRun {
        samples,
        skip_s: opts.skip_s,
        stats,
        hs_m: sea.hs_m(),
    })
}

/// What the statistics of one channel need from the linear model in the simulated
/// components (module docs).
#[derive(Debug, Clone, Copy, Default)]
struct LinearMoments {
    /// m0 = Σ v_c.
    m0: f64,
    /// m2 = Σ ω_e,c² v_c.
    m2: f64,
    /// Σ v_c²/Δω_e,c (Gaussian sampling error).
    gaussian_s2: f64,
    /// Var(σ̂²) of a record of `t_rec_s` with these amplitudes and random phases.
    phase_var: f64,
}

/// The channel's linear moments from its variance `v` in each of `components` (their
/// encounter frequencies and bins), for a record of `t_rec_s`.
fn moments(components: &[SeaComponent], v: &[f64], t_rec_s: f64) -> LinearMoments {
    let mut m = LinearMoments::default();
    let we = |c: &SeaComponent| c.encounter.omega_e_rad_s;
    for (c, (&vc, cc)) in v.iter().zip(components).enumerate() {
        let wc = we(cc);
        m.m0 += vc;
        m.m2 += wc * wc * vc;
        m.gaussian_s2 += vc * vc / cc.bin_encounter_rad_s;
        for (&vd, wd) in v[c + 1..].iter().zip(components[c + 1..].iter().map(we)) {
            let x = 0.5 * (wc - wd) * t_rec_s;
            let sinc = if x.abs() < 1e-8 { 1.0 } else { x.sin() / x };
            m.phase_var += 2.0 * vc * vd * sinc * sinc;
        }
    }
    m
}

/// Linear moments (the exact linearisation) per channel in the simulated components.
fn linear_moments(
    model: &NonlinearModel,
    lin: &Linearisation,
    sea: &IrregularSea,
    t_rec_s: f64,
) -> Result<Vec<LinearMoments>> {
    let n = sea.components.len();
    let mut v: Vec<Vec<f64>> = (0..5).map(|_| Vec::with_capacity(n)).collect();
    for c in &sea.components {
        let h = linear_channels(model, lin, &c.encounter)?;
        for (ch, hc) in h.iter().enumerate() {
            v[ch].push(0.5 * (hc.norm() * c.amplitude_m).powi(2));
        }
    }
    Ok(v.iter()
        .map(|vc| moments(&sea.components, vc, t_rec_s))
        .collect())
}

/// The exact linearisation's variance per channel over the continuous spectrum.
fn spectrum_variance(
    model: &NonlinearModel,
    lin: &Linearisation,
    spectrum: &SeaSpectrum,
    speed_mps: f64,
    heading_rad: f64,
) -> Result<[f64; 5]> {
    let comps = Environment::Sea(spectrum.clone()).components(
        speed_mps,
        heading_rad,
        &GridSpec::default(),
    )?;
    let mut v = [0.0; 5];
    for c in comps {
        let e = Encounter {
            kx_rad_per_m: c.kx_rad_per_m,
            ky_rad_per_m: c.ky_rad_per_m,
            omega_e_rad_s: c.omega_e_rad_s,
        };
        let h = linear_channels(model, lin, &e)?;
        for (ch, hc) in h.iter().enumerate() {
            v[ch] += hc.norm_sqr() * c.weight_m2;
        }
    }
    Ok(v)
}

/// Up-crossings of `level` by `x` (a crossing from below to at-or-above).
fn upcrossings(x: &[f64], level: f64) -> usize {
    x.windows(2)
        .filter(|w| w[0] < level && w[1] >= level)
        .count()
}

impl LinearMoments {
    /// Relative standard error of the record's rms against σ_L (random phases).
    fn rms_error(&self) -> f64 {
        if self.m0 > 0.0 {
            0.5 * self.phase_var.sqrt() / self.m0
        } else {
            0.0
        }
    }
    /// Relative standard error of the record's rms as an estimate of a Gaussian sea's.
    fn rms_error_sea(&self, t_rec_s: f64) -> f64 {
        if self.m0 > 0.0 && t_rec_s > 0.0 {
            0.5 * (2.0 * PI / t_rec_s * self.gaussian_s2).sqrt() / self.m0
        } else {
            0.0
        }
    }
}

/// Rice's expected up-crossings of mean + k σ in `t_rec_s` for spectral moments m0, m2.
fn rice_upcrossings(m0: f64, m2: f64, t_rec_s: f64, k: f64) -> f64 {
    if m0 > 0.0 {
        t_rec_s * (m2 / m0).sqrt() / (2.0 * PI) * (-0.5 * k * k).exp()
    } else {
        0.0
    }
}

fn statistics(
    model: &NonlinearModel,
    sea: &IrregularSea,
    spectrum: &SeaSpectrum,
    speed_mps: f64,
    heading_rad: f64,
    samples: &[Sample],
    opts: &IrregularOptions,
) -> Result<Vec<ChannelStats>> {
    let record: Vec<[f64; 5]> = samples
        .iter()
        .filter(|s| s.t_s >= opts.skip_s)
        .map(|s| simulated_channels(model, s))
        .collect();
    let t_rec = (record.len().saturating_sub(1)) as f64 * opts.dt_s;
    let exact = Linearisation::at_equilibrium(model)?;
    let lin = linear_moments(model, &exact, sea, t_rec)?;
    let cont = spectrum_variance(model, &exact, spectrum, speed_mps, heading_rad)?;
    let mut out = Vec::new();
    for (ch, (name, _)) in CHANNELS.iter().enumerate() {
        let x: Vec<f64> = record.iter().map(|r| r[ch]).collect();
        let n = x.len().max(1) as f64;
        let mean = x.iter().sum::<f64>() / n;
        let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        let lm = lin[ch];
        let sigma_l = lm.m0.sqrt();
        let levels = [0.0, sigma_l, 2.0 * sigma_l];
        let centred: Vec<f64> = x.iter().map(|v| v - mean).collect();
        out.push(ChannelStats {
            name,
            rms_nonlinear: rms,
            rms_linear: sigma_l,
            rms_linear_spectrum: cont[ch].sqrt(),
            rms_relative_std_error: lm.rms_error(),
            rms_relative_std_error_sea: lm.rms_error_sea(t_rec),
            mean_nonlinear: mean,
            levels,
            upcrossings: levels.map(|u| upcrossings(&centred, u)),
            upcrossings_rice: [0.0, 1.0, 2.0].map(|k| rice_upcrossings(lm.m0, lm.m2, t_rec, k)),
        });
    }
    Ok(out)
}

/// The dimension of each channel of [`CHANNELS`] (angles are written in degrees).
fn channel_value(ch: usize, v_si: f64, units: crate::units::UnitSystem) -> (f64, &'static str) {
    use crate::units::Dim;
    match ch {
        0 => (Dim::Length.from_si(v_si, units), Dim::Length.label(units)),
        1 | 2 => (v_si.to_degrees(), "deg"),
        3 => (
            Dim::Acceleration.from_si(v_si, units),
            Dim::Acceleration.label(units),
        ),
        _ => (
            Dim::Pressure.from_si(v_si, units),
            Dim::Pressure.label(units),
        ),
    }
}

/// The statistics of a run as CSV, one row per channel, values in the row's `unit`.
pub fn stats_csv(run: &IrregularRun, units: crate::units::UnitSystem) -> Vec<u8> {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# irregular-sea statistics of the nonlinear model (Carrier, Magnuson & Swift 1978) against the simulation's exact linearisation (docs/nonlinear.md: the limit it reaches as the sea vanishes); record after {} s; Hs of the simulated components {} m; rms about the record's mean; rms_linear: the same components, rms_linear_spectrum: the continuous spectrum; rms_relative_std_error: the sampling error of the record's rms against rms_linear (same amplitudes, random phases), rms_relative_std_error_sea: against rms_linear_spectrum (a Gaussian sea); upcrossings of mean + level against Rice's expected count",
        run.skip_s, run.hs_m
    );
    s.push_str("channel,unit,rms_nonlinear,rms_linear,rms_linear_spectrum,rms_ratio,rms_relative_std_error,rms_relative_std_error_sea,mean_nonlinear,level_1_sigma,level_2_sigma,upcrossings_0,rice_0,upcrossings_1_sigma,rice_1_sigma,upcrossings_2_sigma,rice_2_sigma\n");
    for (ch, st) in run.stats.iter().enumerate() {
        let (rms, unit) = channel_value(ch, st.rms_nonlinear, units);
        let v = |x: f64| channel_value(ch, x, units).0;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            st.name,
            unit,
            rms,
            v(st.rms_linear),
            v(st.rms_linear_spectrum),
            st.rms_nonlinear / st.rms_linear,
            st.rms_relative_std_error,
            st.rms_relative_std_error_sea,
            v(st.mean_nonlinear),
            v(st.levels[1]),
            v(st.levels[2]),
            st.upcrossings[0],
            st.upcrossings_rice[0],
            st.upcrossings[1],
            st.upcrossings_rice[1],
            st.upcrossings[2],
            st.upcrossings_rice[2],
        );
    }
    s.into_bytes()
}

/// One point of a linearity map: the ratio nonlinear rms / linear rms per channel at one
/// Hs/skirt depth.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct LinearityPoint {
    /// Hs over the skirt depth.
    pub hs_over_depth: f64,
    /// Significant wave height, m.
    pub hs_m: f64,
    /// nonlinear rms / linear rms (exact linearisation, same components), per [`CHANNELS`];
    /// NaN for roll the sea does not excite.
    pub ratio: [f64; 5],
    /// Relative standard error of each ratio from the record length.
    pub std_error: [f64; 5],
}

/// The linearity map: an irregular-sea run per Hs/skirt depth (in parallel, each from the
/// same seed, so the table is that of a serial run), `spectrum(hs_m)` giving the sea.
pub fn linearity<F>(
    model: &NonlinearModel,
    skirt_depth_m: f64,
    hs_over_depth: &[f64],
    spectrum: F,
    speed_mps: f64,
    heading_rad: f64,
    opts: &IrregularOptions,
) -> Result<Vec<LinearityPoint>>
where
    F: Fn(f64) -> Result<SeaSpectrum> + Sync,
{
    use rayon::prelude::*;
    hs_over_depth
        .par_iter()
        .map(|&r| {
            let hs = r * skirt_depth_m;
            let spec = spectrum(hs)?;
            let sea = IrregularSea::new(
                model,
                &spec,
                speed_mps,
                heading_rad,
                opts.components,
                opts.seed,
                opts.ramp_s,
            )?;
            let run = run(model, &sea, &spec, speed_mps, heading_rad, opts)?;
            Ok(LinearityPoint {
                hs_over_depth: r,
                hs_m: hs,
                ratio: std::array::from_fn(|c| {
                    let st = &run.stats[c];
                    // Roll the sea does not excite (head or following seas on a symmetric
                    // craft) has a linear rms of round-off: its ratio says nothing.
                    if c == 2 && st.rms_linear <= 1e-6 * run.stats[1].rms_linear {
                        f64::NAN
                    } else {
                        st.rms_nonlinear / st.rms_linear
                    }
                }),
                std_error: std::array::from_fn(|c| run.stats[c].rms_relative_std_error),
            })
        })
        .collect()
}

/// The linearity map as CSV.
pub fn linearity_csv(points: &[LinearityPoint], units: crate::units::UnitSystem) -> Vec<u8> {
    use crate::units::Dim;
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# linearity map of the nonlinear model (Carrier, Magnuson & Swift 1978): ratio of the simulated rms to the rms of its exact linearisation in the same random-phase sea (roll NaN where the sea does not excite it), per Hs/skirt depth (docs/nonlinear.md); *_std_error: the relative sampling error of that ratio from the record length"
    );
    let mut head = vec![
        "hs_over_skirt_depth".to_string(),
        format!("hs_{}", Dim::Length.label(units)),
    ];
    for (n, _) in CHANNELS {
        head.push(format!("{n}_rms_ratio"));
        head.push(format!("{n}_std_error"));
    }
    s.push_str(&head.join(","));
    s.push('\n');
    for p in points {
        let mut row = vec![p.hs_over_depth, Dim::Length.from_si(p.hs_m, units)];
        for c in 0..5 {
            row.push(p.ratio[c]);
            row.push(p.std_error[c]);
        }
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s.into_bytes()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The statistics the irregular-sea run reports, checked on records of the sea itself
    /// (the elevation at the c.g. as met at 35 kn in head seas, 100 components of a
    /// Bretschneider spectrum, 15 min sampled at 0.01 s, which resolves the highest encounter
    /// frequency, 56 rad/s, by 11 samples a period), one per seed. Over 16 seeds the rms error
    /// in units of its predicted standard error (random phases, fixed amplitudes) scatters
    /// with a spread of about one (0.55–1.5: the range a sample standard deviation of 16
    /// Gaussian values falls in with > 99 % probability); the Gaussian-sea error is the larger
    /// (a real sea's amplitudes scatter too); and the pooled up-crossings of the mean,
    /// mean + σ and mean + 2σ are Rice's count within three Poisson standard errors.
    #[test]
    fn the_sampling_error_and_rice_counts_describe_records_of_the_sea() {
        let craft =
            crate::dynamics::read_craft("aalc", include_str!("../../data/craft/aalc-150.yaml"))
                .unwrap();
        let model = NonlinearModel::new(&craft, 0).unwrap();
        let spec = SeaSpectrum::bretschneider(1.0, 6.0).unwrap();
        let (speed, dt, t_rec) = (35.0 * 1852.0 / 3600.0, 0.01, 900.0);
        let (mut z, mut counts, mut rice) = (Vec::new(), [0usize; 3], [0.0; 3]);
        for seed in 1..=16 {
            let sea = IrregularSea::new(&model, &spec, speed, PI, 100, seed, 0.0).unwrap();
            let v: Vec<f64> = sea
                .components
                .iter()
                .map(|c| 0.5 * c.amplitude_m * c.amplitude_m)
                .collect();
            let m = moments(&sea.components, &v, t_rec);
            assert!(m.rms_error_sea(t_rec) > 2.0 * m.rms_error(), "{m:?}");
            let x: Vec<f64> = (0..=(t_rec / dt) as usize)
                .map(|i| sea.at_cg(i as f64 * dt))
                .collect();
            let n = x.len() as f64;
            let mean = x.iter().sum::<f64>() / n;
            let x: Vec<f64> = x.iter().map(|v| v - mean).collect();
            let rms = (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
            z.push((rms / m.m0.sqrt() - 1.0) / m.rms_error());
            for (k, level) in [0.0, 1.0, 2.0].into_iter().enumerate() {
                counts[k] += upcrossings(&x, level * m.m0.sqrt());
                rice[k] += rice_upcrossings(m.m0, m.m2, t_rec, level);
            }
        }
        let mean_z = z.iter().sum::<f64>() / z.len() as f64;
        let spread =
            (z.iter().map(|v| (v - mean_z).powi(2)).sum::<f64>() / (z.len() - 1) as f64).sqrt();
        println!("z spread {spread:.3}, mean {mean_z:.3}; up-crossings {counts:?} Rice {rice:?}");
        assert!((0.55..1.5).contains(&spread), "spread {spread} (z {z:?})");
        assert!(
            mean_z.abs() < 3.0 / (z.len() as f64).sqrt(),
            "mean z {mean_z}"
        );
        for k in 0..3 {
            let d = (counts[k] as f64 - rice[k]).abs();
            assert!(
                d < 3.0 * rice[k].sqrt(),
                "level {k}: {} vs Rice {}",
                counts[k],
                rice[k]
            );
        }
    }
}
