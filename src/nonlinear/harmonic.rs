//! Runs of the nonlinear model: regular-wave time series, runs to a detected steady state
//! with the first harmonic of every channel (Carrier, Magnuson & Swift 1978 §III: "as the craft approached
//! steady-state motion, the time response was Fourier analyzed"), sweeps over frequency in
//! parallel, and their CSV forms (bytes; the CLI writes them).
//!
//! First harmonic of a channel x(t) over whole encounter periods T = 2π/|ω_e|:
//! X = (2/(nN)) Σ x(t_s) e^{−iω_e t_s} over N uniform samples per period, so that
//! x ≈ Re{X e^{iω_e t}} — the linear model's complex amplitude convention, with the phase
//! relative to the wave elevation at the c.g. (η_cg = a cos ω_e t).

use super::integrate::{Ros2, Stats, Tolerance};
use super::{NonlinearModel, Sea, Snapshot, Wave, ACTIVE, STATE};
use crate::craft::cells::Edge;
use crate::dynamics::Encounter;
use crate::error::{At, Error, Result};
use crate::units::{Dim, UnitSystem};
use num_complex::Complex64;
use rayon::prelude::*;
use std::fmt::Write as _;

/// How a run is integrated and when it counts as steady.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Relative tolerance of the integrator; absolute tolerances are this times the natural
    /// scale of each state (wave amplitude, wave slope, their rates, displaced air mass).
    pub rtol: f64,
    /// Output samples per encounter period (the harmonic analysis uses them).
    pub samples_per_period: usize,
    /// Steady when the first harmonic of heave, pitch, roll and cushion pressure changes from
    /// one period to the next by less than this fraction of its scale, three periods running.
    pub steady_tol: f64,
    /// Encounter periods run at most before the run is reported as not steady.
    pub max_periods: usize,
    /// Whole periods analysed once steady.
    pub analysis_periods: usize,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            rtol: 1e-5,
            samples_per_period: 64,
            steady_tol: 1e-4,
            max_periods: 200,
            analysis_periods: 4,
        }
    }
}

/// First harmonics of one steady-state run.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Harmonics {
    /// The wave of the run.
    pub wave: Wave,
    /// The wave's absolute frequency ω, rad/s.
    pub wave_frequency_rad_s: f64,
    /// Complex amplitudes (m, rad, rad, Pa), not per unit wave amplitude, phase relative to
    /// the wave elevation at the c.g.: heave (down positive), m.
    pub heave_m: Complex64,
    /// Pitch (bow up), rad.
    pub pitch_rad: Complex64,
    /// Roll (starboard down), rad.
    pub roll_rad: Complex64,
    /// Cushion pressure, Pa.
    pub pressure_pa: Complex64,
    /// Pressure of each cell, Pa.
    pub cell_pressure_pa: Vec<Complex64>,
    /// Mean over the analysed periods (steady offset from the calm equilibrium).
    pub mean_heave_m: f64,
    /// Encounter periods integrated in all.
    pub periods_run: usize,
    /// The integrator's step counts.
    pub stats: Stats,
    /// Largest |m_c − m_c(0) − ∫ṁ_in + ∫ṁ_out| / m_c(0) over the run.
    pub mass_balance_error: f64,
    /// Largest relative residual of a cell flow balance at the samples.
    pub cell_balance_residual: f64,
    /// The linear response of the same craft (`NonlinearModel::linear_rao`) per unit amplitude.
    pub linear: [Complex64; 4],
    /// The simulation's exact linearisation about its own equilibrium
    /// (`nonlinear::linearise`) per unit amplitude: the limit the first harmonics reach as the
    /// wave vanishes. It differs from `linear` when the c.g. is off the planform centroid.
    pub linearised: [Complex64; 4],
    /// Whether the steady-state test passed; when false (`max_periods` reached, e.g. a
    /// response that is not periodic at the encounter period) the harmonics are those of the
    /// last periods and `last_change` says how far from steady they were.
    pub steady: bool,
    /// Largest period-to-period change of the first harmonic (heave, pitch, roll, pressure),
    /// as a fraction of each channel's scale, at the end of the run.
    pub last_change: f64,
}

/// The natural scale of each state component in `wave` (a, ka, their rates, ρ_a A_c a): the
/// absolute tolerances are `rtol` times these.
pub fn scales(model: &NonlinearModel, wave: &Wave) -> Vec<f64> {
    let e = &wave.encounter;
    let a = wave.amplitude_m.max(1e-6);
    let k = e.kx_rad_per_m.hypot(e.ky_rad_per_m).max(1e-6);
    let w = e.omega_e_rad_s.abs().max(1e-3);
    let ka = (k * a).max(1e-9);
    let air = model.rho_a * model.cfg.planform.area_m2() * a;
    vec![a, ka, ka, a * w, ka * w, ka * w, air, 0.0, 0.0]
}

/// The ROS2 stepper of `model` in `sea`, with absolute tolerances `rtol` × `scale` per state.
pub(crate) fn stepper<'a, S: Sea>(
    model: &'a NonlinearModel,
    sea: &'a S,
    scale: &[f64],
    rtol: f64,
    h0: f64,
) -> Ros2<impl Fn(f64, &[f64], &mut [f64]) + 'a> {
    let atol = scale.iter().map(|s| s * rtol).collect();
    Ros2 {
        f: move |t: f64, y: &[f64], out: &mut [f64]| model.rhs(t, y, sea, out),
        tol: Tolerance { rtol, atol },
        active: ACTIVE,
        h: h0,
        h_max: h0 * 10.0,
        stats: Stats::default(),
    }
}

fn mass_error(model: &NonlinearModel, y: &[f64], m0: f64) -> f64 {
    let _ = model;
    (y[6] - m0 - y[7] + y[8]).abs() / m0
}

/// Runs a regular wave to steady state and takes the first harmonics.
pub fn steady_state(model: &NonlinearModel, wave: Wave, opts: &RunOptions) -> Result<Harmonics> {
    let we = wave.encounter.omega_e_rad_s;
    if !(we.abs() > 1e-6 && wave.amplitude_m.is_finite() && wave.amplitude_m >= 0.0) {
        return Err(Error::Argument {
            argument: "wave",
            message: format!(
                "a steady-state run needs a nonzero encounter frequency (got ω_e = {we} rad/s)"
            ),
        });
    }
    let period = 2.0 * std::f64::consts::PI / we.abs();
    // Ramp the wave in over two periods unless the caller chose a ramp.
    let wave = Wave {
        ramp_s: if wave.ramp_s > 0.0 {
            wave.ramp_s
        } else {
            2.0 * period
        },
        ..wave
    };
    let n = opts.samples_per_period.max(8);
    let mut y = model.equilibrium()?;
    let m0 = y[6];
    let mut t = 0.0;
    let sc = scales(model, &wave);
    let mut ros = stepper(model, &wave, &sc, opts.rtol, period / 200.0);
    let p_scale = model.cfg.water_density_kg_m3 * model.cfg.gravity_mps2 * sc[0];
    let ch_scale = [sc[0], sc[1], sc[2], p_scale];
    let ncell = model.cells.len();
    // Per analysed period: first harmonics [heave, pitch, roll, P, cells...] and mean heave.
    let mut history: Vec<(Vec<Complex64>, f64)> = Vec::new();
    let mut quiet = 0usize;
    let mut last_change = [0.0f64; 4];
    let mut mass_err: f64 = 0.0;
    let mut cell_res: f64 = 0.0;
    for p in 0..opts.max_periods {
        let mut acc = vec![Complex64::new(0.0, 0.0); 4 + ncell];
        let mut mean = 0.0;
        for s in 1..=n {
            let t_s = (p * n + s) as f64 * period / n as f64;
            if !ros.advance(&mut t, &mut y, t_s) {
                return Err(Error::StepCollapsed {
                    task: "nonlinear regular wave",
                    at: At::WaveTime {
                        t_s: t,
                        omega_e_rad_s: we,
                        amplitude_m: wave.amplitude_m,
                    },
                });
            }
            let snap = model.snapshot(t, &y, &wave);
            let rot = Complex64::from_polar(2.0 / n as f64, -we * t_s);
            acc[0] += rot * y[0];
            acc[1] += rot * y[1];
            acc[2] += rot * y[2];
            acc[3] += rot * snap.pressure_pa;
            for (i, pj) in snap.cell_pressure_pa.iter().enumerate() {
                acc[4 + i] += rot * *pj;
            }
            mean += y[0] / n as f64;
            mass_err = mass_err.max(mass_error(model, &y, m0));
            cell_res = cell_res.max(snap.cell_balance_residual);
        }
        if let Some((prev, _)) = history.last() {
            for c in 0..4 {
                last_change[c] = (acc[c] - prev[c]).norm() / ch_scale[c];
            }
            let settled = last_change.iter().all(|&d| d <= opts.steady_tol);
            quiet = if settled { quiet + 1 } else { 0 };
        }
        history.push((acc, mean));
        if history.len() > opts.analysis_periods.max(1) + 1 {
            history.remove(0);
        }
        let steady = quiet >= 3 && p + 1 >= opts.analysis_periods.max(1);
        if steady || p + 1 == opts.max_periods {
            let na = opts.analysis_periods.max(1).min(history.len());
            let last = &history[history.len() - na..];
            let avg = |c: usize| last.iter().map(|h| h.0[c]).sum::<Complex64>() / na as f64;
            let linear = model.linear_rao(&wave.encounter)?;
            let linearised = super::linearise::Linearisation::at_equilibrium(model)?
                .rao(model, &wave.encounter)?;
            return Ok(Harmonics {
                wave,
                wave_frequency_rad_s: wave_frequency(&wave),
                heave_m: avg(0),
                pitch_rad: avg(1),
                roll_rad: avg(2),
                pressure_pa: avg(3),
                cell_pressure_pa: (0..ncell).map(|i| avg(4 + i)).collect(),
                mean_heave_m: last.iter().map(|h| h.1).sum::<f64>() / na as f64,
                periods_run: p + 1,
                stats: ros.stats,
                mass_balance_error: mass_err,
                cell_balance_residual: cell_res,
                linear,
                linearised,
                steady,
                last_change: last_change.iter().copied().fold(0.0, f64::max),
            });
        }
    }
    Err(Error::Argument {
        argument: "max_periods",
        message: format!(
            "a steady-state run needs at least one period (max_periods = {})",
            opts.max_periods
        ),
    })
}

fn wave_frequency(w: &Wave) -> f64 {
    let k = w.encounter.kx_rad_per_m.hypot(w.encounter.ky_rad_per_m);
    (crate::units::G_STANDARD_MPS2 * k).sqrt()
}

/// A sweep over wave frequencies (rad/s) at one speed, heading and steepness 2a/λ, run in
/// parallel; the order (and every number) is that of a serial run.
pub fn sweep(
    model: &NonlinearModel,
    speed_mps: f64,
    heading_rad: f64,
    steepness: f64,
    wave_frequencies_rad_s: &[f64],
    opts: &RunOptions,
) -> Result<Vec<Harmonics>> {
    wave_frequencies_rad_s
        .par_iter()
        .map(|&w| {
            let k = w * w / crate::units::G_STANDARD_MPS2;
            let length = 2.0 * std::f64::consts::PI / k;
            let wave = Wave::from_length(length, steepness, speed_mps, heading_rad);
            steady_state(model, wave, opts)
        })
        .collect()
}

/// One row of a time series: time, state and everything evaluated there.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Sample {
    /// Time from the start, s.
    pub t_s: f64,
    /// The state (z m, θ rad, φ rad, their rates, cushion air mass kg, accumulated fan
    /// and leakage masses kg).
    pub state: [f64; STATE],
    /// Wave elevation at the c.g. (up positive), m.
    pub wave_at_cg_m: f64,
    /// Everything evaluated at that state.
    pub snapshot: Snapshot,
}

/// Integrates from the calm equilibrium for `duration_s`, sampling every `dt_s`.
pub fn time_series(
    model: &NonlinearModel,
    wave: Wave,
    duration_s: f64,
    dt_s: f64,
    rtol: f64,
) -> Result<Vec<Sample>> {
    let we = wave.encounter.omega_e_rad_s.abs().max(1e-3);
    let h0 = (2.0 * std::f64::consts::PI / we / 200.0).min(dt_s);
    let sc = scales(model, &wave);
    time_series_in(model, &wave, &sc, h0, duration_s, dt_s, rtol)
}

/// Integrates from the calm equilibrium in any sea for `duration_s`, sampling every
/// `dt_s`, with absolute tolerances `rtol` × `scale` (one per state component) and first
/// step `h0_s` (the largest step is ten times it).
pub fn time_series_in<S: Sea>(
    model: &NonlinearModel,
    sea: &S,
    scale: &[f64],
    h0_s: f64,
    duration_s: f64,
    dt_s: f64,
    rtol: f64,
) -> Result<Vec<Sample>> {
    if !(duration_s > 0.0 && dt_s > 0.0 && duration_s / dt_s <= 1e7) {
        return Err(Error::Argument {
            argument: "duration_s",
            message: format!(
                "a time series needs a positive duration and output step with at most 1e7 rows (got {duration_s} s every {dt_s} s)"
            ),
        });
    }
    let mut y = model.equilibrium()?;
    let mut t = 0.0;
    let mut ros = stepper(model, sea, scale, rtol, h0_s);
    let rows = (duration_s / dt_s).round() as usize;
    let mut out = Vec::with_capacity(rows + 1);
    let push = |t: f64, y: &[f64; STATE], out: &mut Vec<Sample>| {
        out.push(Sample {
            t_s: t,
            state: *y,
            wave_at_cg_m: sea.at_cg(t),
            snapshot: model.snapshot(t, y, sea),
        })
    };
    push(t, &y, &mut out);
    for r in 1..=rows {
        let t_r = r as f64 * dt_s;
        if !ros.advance(&mut t, &mut y, t_r) {
            return Err(Error::StepCollapsed {
                task: "nonlinear time series",
                at: At::Time { t_s: t },
            });
        }
        push(t, &y, &mut out);
    }
    Ok(out)
}

fn col(name: &str, dim: Dim, u: UnitSystem) -> String {
    format!("{name}_{}", unit_tag(dim.label(u)))
}

/// A unit label usable in a CSV column name: `lb/ft²` → `lb_per_ft2`.
fn unit_tag(label: &str) -> String {
    label
        .replace('²', "2")
        .replace('³', "3")
        .replace('⁵', "5")
        .replace('/', "_per_")
        .replace('·', "_")
        .replace(['(', ')', ' '], "")
}

fn cell_name(
    model: &NonlinearModel,
    craft_cells: &[crate::craft::cells::Cell],
    i: usize,
) -> String {
    let _ = model;
    let edge = craft_cells.get(i).map(|c| c.edge).unwrap_or(Edge::Bow);
    let n = craft_cells[..i].iter().filter(|c| c.edge == edge).count() + 1;
    format!("cell_{}{n}", edge.name())
}

/// The time series as CSV: motions, wave, pressures, flows, leakage area, per-cell gap
/// and pressure, in `units` with the unit in every column name.
pub fn time_series_csv(
    model: &NonlinearModel,
    cells: &[crate::craft::cells::Cell],
    samples: &[Sample],
    units: UnitSystem,
) -> Vec<u8> {
    let l = |v: f64| Dim::Length.from_si(v, units);
    let pr = |v: f64| Dim::Pressure.from_si(v, units);
    let fl = |v: f64| Dim::VolumeFlow.from_si(v, units);
    let mut head = vec![
        "time_s".to_string(),
        col("wave_at_cg", Dim::Length, units),
        col("heave_down", Dim::Length, units),
        "pitch_bow_up_deg".into(),
        "roll_stbd_down_deg".into(),
        col("heave_velocity", Dim::Speed, units),
        col("cushion_pressure", Dim::Pressure, units),
        col("loop_pressure", Dim::Pressure, units),
        col("cushion_volume", Dim::Volume, units),
        col("fan_flow", Dim::VolumeFlow, units),
        col("leakage_flow", Dim::VolumeFlow, units),
        col("leakage_area", Dim::Area, units),
        col("loop_flow", Dim::VolumeFlow, units),
        "cushion_air_mass_kg".into(),
    ];
    for i in 0..model.cells.len() {
        head.push(col(
            &format!("{}_gap", cell_name(model, cells, i)),
            Dim::Length,
            units,
        ));
    }
    for i in 0..model.cells.len() {
        head.push(col(
            &format!("{}_pressure", cell_name(model, cells, i)),
            Dim::Pressure,
            units,
        ));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# nonlinear regular-wave time series (Carrier, Magnuson & Swift 1978 model, docs/nonlinear.md); x forward, y starboard, z down; heave from the calm equilibrium; gap = hem clearance above the water (negative: immersed)"
    );
    s.push_str(&head.join(","));
    s.push('\n');
    for smp in samples {
        let sn = &smp.snapshot;
        let y = &smp.state;
        let mut row = vec![
            smp.t_s,
            l(smp.wave_at_cg_m),
            l(y[0]),
            y[1].to_degrees(),
            y[2].to_degrees(),
            Dim::Speed.from_si(y[3], units),
            pr(sn.pressure_pa),
            pr(sn.loop_pressure_pa),
            Dim::Volume.from_si(sn.cushion_volume_m3, units),
            fl(sn.fan_flow_m3_s),
            fl(sn.leakage_flow_m3_s),
            Dim::Area.from_si(sn.leakage_area_m2, units),
            fl(sn.cell_inflow_m3_s.iter().sum()),
            y[6],
        ];
        row.extend(sn.cell_gap_m.iter().map(|&g| l(g)));
        row.extend(sn.cell_pressure_pa.iter().map(|&p| pr(p)));
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s.into_bytes()
}

fn deg(z: Complex64) -> f64 {
    z.arg().to_degrees()
}

/// The sweep as CSV: per wave frequency the nondimensional first harmonics (Carrier, Magnuson & Swift 1978
/// Figs. 3–9: ω_e√(L/g), |z|/a, |θ|/(ka), |φ|/(ka), |P|/(ρ_w g a)), their phases, the
/// dimensional amplitudes, the linear model of the same craft and the exact linearisation
/// beside them, and every cell's
/// pressure amplitude and phase.
pub fn sweep_csv(
    model: &NonlinearModel,
    cells: &[crate::craft::cells::Cell],
    runs: &[Harmonics],
    units: UnitSystem,
) -> Vec<u8> {
    let g = model.cfg.gravity_mps2;
    let len = model.cfg.planform.length_m();
    let rho_w_g = model.cfg.water_density_kg_m3 * g;
    let mut head: Vec<String> = vec![
        "wave_frequency_rad_s".into(),
        "encounter_frequency_rad_s".into(),
        "omega_e_sqrt_L_over_g".into(),
        col("wave_length", Dim::Length, units),
        col("wave_amplitude", Dim::Length, units),
    ];
    for (name, _) in CHANNELS {
        head.push(format!("{name}_nondim"));
        head.push(format!("{name}_phase_deg"));
    }
    for (name, _) in CHANNELS {
        head.push(format!("linear_{name}_nondim"));
        head.push(format!("linear_{name}_phase_deg"));
    }
    for (name, _) in CHANNELS {
        head.push(format!("linearised_{name}_nondim"));
        head.push(format!("linearised_{name}_phase_deg"));
    }
    head.push(col("heave_amplitude", Dim::Length, units));
    head.push("pitch_amplitude_deg".into());
    head.push("roll_amplitude_deg".into());
    head.push(col("pressure_amplitude", Dim::Pressure, units));
    head.push(col("mean_heave_down", Dim::Length, units));
    head.push("periods_run".into());
    head.push("steady".into());
    head.push("last_period_change".into());
    for i in 0..model.cells.len() {
        let n = cell_name(model, cells, i);
        head.push(col(
            &format!("{n}_pressure_amplitude"),
            Dim::Pressure,
            units,
        ));
        head.push(format!("{n}_pressure_phase_deg"));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# first-harmonic response of the nonlinear model (Carrier, Magnuson & Swift 1978) beside the linear model of the same craft (linear_*) and the simulation's exact linearisation about its own equilibrium (linearised_*: the small-amplitude limit; the two differ when the c.g. is off the planform centroid) (docs/nonlinear.md); phases relative to the wave elevation at the c.g.; nondim: heave |z|/a, pitch and roll |angle|/(k a), pressure |P|/(rho_w g a); steady = 0 marks a run that did not settle within the period limit (its harmonics are those of the last periods, last_period_change their change per period)"
    );
    s.push_str(&head.join(","));
    s.push('\n');
    for r in runs {
        let e = &r.wave.encounter;
        let a = r.wave.amplitude_m;
        let k = e.kx_rad_per_m.hypot(e.ky_rad_per_m);
        let lambda = 2.0 * std::f64::consts::PI / k;
        let nd = [a, k * a, k * a, rho_w_g * a];
        let nl = [r.heave_m, r.pitch_rad, r.roll_rad, r.pressure_pa];
        let mut row = vec![
            r.wave_frequency_rad_s,
            e.omega_e_rad_s,
            e.omega_e_rad_s * (len / g).sqrt(),
            Dim::Length.from_si(lambda, units),
            Dim::Length.from_si(a, units),
        ];
        for c in 0..4 {
            row.push(nl[c].norm() / nd[c]);
            row.push(deg(nl[c]));
        }
        for reference in [&r.linear, &r.linearised] {
            for c in 0..4 {
                row.push(reference[c].norm() * a / nd[c]);
                row.push(deg(reference[c]));
            }
        }
        row.push(Dim::Length.from_si(r.heave_m.norm(), units));
        row.push(r.pitch_rad.norm().to_degrees());
        row.push(r.roll_rad.norm().to_degrees());
        row.push(Dim::Pressure.from_si(r.pressure_pa.norm(), units));
        row.push(Dim::Length.from_si(r.mean_heave_m, units));
        row.push(r.periods_run as f64);
        row.push(if r.steady { 1.0 } else { 0.0 });
        row.push(r.last_change);
        for p in &r.cell_pressure_pa {
            row.push(Dim::Pressure.from_si(p.norm(), units));
            row.push(deg(*p));
        }
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s.into_bytes()
}

const CHANNELS: [(&str, ()); 4] = [("heave", ()), ("pitch", ()), ("roll", ()), ("pressure", ())];

/// Wave frequencies whose encounter frequencies span [lo, hi] evenly (head-sea side:
/// ω_e increases with ω), for a sweep laid out like Carrier, Magnuson & Swift (1978)'s figures.
pub fn frequencies_for_encounter(
    speed_mps: f64,
    heading_rad: f64,
    omega_e_lo: f64,
    omega_e_hi: f64,
    count: usize,
) -> Vec<f64> {
    let c = heading_rad.cos() * speed_mps / crate::units::G_STANDARD_MPS2;
    // ω_e = ω − c ω²: the root on the branch through ω_e = ω at ω → 0.
    let inv = |we: f64| {
        if c.abs() < 1e-12 {
            we
        } else {
            let disc = 1.0 - 4.0 * c * we;
            if disc <= 0.0 {
                1.0 / (2.0 * c)
            } else {
                (1.0 - disc.sqrt()) / (2.0 * c)
            }
        }
    };
    (0..count)
        .map(|i| {
            let f = if count > 1 {
                i as f64 / (count - 1) as f64
            } else {
                0.0
            };
            inv(omega_e_lo + f * (omega_e_hi - omega_e_lo))
        })
        .collect()
}

/// The encounter of a wave of frequency ω (deep water) for reuse by callers.
pub fn encounter(omega_rad_s: f64, speed_mps: f64, heading_rad: f64) -> Encounter {
    Encounter::deep_water(omega_rad_s, speed_mps, heading_rad)
}
