//! `simulate` and `nonlinear-rao`: the nonlinear peripheral-cell model of Carrier, Magnuson & Swift (1978)
//! (`acv_loads::nonlinear`) in regular waves. Parse, call the library, write its bytes.

use super::provenance::{Input, Provenance};
use super::{check_output, load_craft, parse_speed, write_files_atomic, Units};
use acv_loads::nonlinear::harmonic::{self, RunOptions};
use acv_loads::nonlinear::irregular::{self, IrregularOptions, IrregularSea};
use acv_loads::nonlinear::{NonlinearModel, Wave};
use acv_loads::units::UnitSystem;
use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::PathBuf;

/// Craft, speed, heading and weight condition shared by the nonlinear commands.
#[derive(Args)]
pub struct NonlinearCondition {
    /// Craft file (YAML) with a `cells:` section.
    pub craft: PathBuf,
    /// Craft speed with unit: 35kn, 50ft/s, 18m/s.
    #[arg(long, value_parser = parse_speed)]
    pub speed: f64,
    /// Direction the waves come from relative to the course, degrees: 180 head seas, 90 from
    /// starboard, 270 from port, 0 following.
    #[arg(long, default_value_t = 180.0)]
    pub heading: f64,
    /// Wave steepness 2a/λ of a regular wave, as a fraction (1/80) or a number (0.0125).
    #[arg(long, default_value = "1/80", value_parser = parse_steepness)]
    pub steepness: f64,
    /// Weight condition (default: the craft file's first).
    #[arg(long)]
    pub weight: Option<String>,
    /// Unit system of the output (default: the craft file's).
    #[arg(long, value_enum)]
    pub units: Option<Units>,
    /// Relative tolerance of the integrator.
    #[arg(long, default_value_t = 1e-5)]
    pub rtol: f64,
}

#[derive(Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub cond: NonlinearCondition,
    /// Regular wave: its length with unit (200ft, 60m). Give this or --hs.
    #[arg(long, value_parser = parse_length)]
    pub wave_length: Option<f64>,
    #[command(flatten)]
    pub irregular: IrregularArgs,
    /// Simulated time, s (or with unit: 90s, 2min).
    #[arg(long, default_value = "60", value_parser = parse_duration)]
    pub duration: f64,
    /// Output interval, s (default: 1/32 of the encounter period). The wave is ramped in
    /// over the first two encounter periods.
    #[arg(long)]
    pub dt: Option<f64>,
    /// Output CSV.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// The random-phase sea of `simulate --hs` and `linearity`.
#[derive(Args)]
pub struct IrregularArgs {
    /// Irregular sea: significant wave height with unit (6ft, 2m), instead of --wave-length.
    /// Also writes the statistics beside the time series (`<output>_stats.csv`).
    #[arg(long, value_parser = super::parse_hs)]
    pub hs: Option<f64>,
    /// Spectrum of the irregular sea: pm (Pierson–Moskowitz by Hs alone) or bretschneider
    /// (with --tp).
    #[arg(long, value_enum, default_value_t = super::Family::Pm)]
    pub spectrum: super::Family,
    /// Peak period of a Bretschneider or JONSWAP spectrum, s.
    #[arg(long)]
    pub tp: Option<f64>,
    /// Number of random-phase components (2 to 20000).
    #[arg(long, default_value_t = 200)]
    pub components: usize,
    /// Seed of the random phases (the same seed gives the same sea and the same run).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

impl IrregularArgs {
    /// The spectrum at significant height `hs_m`.
    fn spectrum(&self, hs_m: f64) -> Result<acv_loads::environment::SeaSpectrum> {
        super::SeaArgs {
            hs: Some(super::Swept(vec![hs_m])),
            spectrum_file: None,
            spectrum: self.spectrum,
            tp: self.tp,
            t1: None,
            tz: None,
            member: "most_probable".into(),
            gamma: 3.3,
        }
        .spectrum(Some(hs_m))
    }
}

#[derive(Args)]
pub struct LinearityArgs {
    #[command(flatten)]
    pub cond: NonlinearCondition,
    #[command(flatten)]
    pub irregular: IrregularArgs,
    /// Hs over the skirt depth, comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.2,0.4,0.6,0.8,1.0,1.2,1.4"
    )]
    pub hs_over_depth: Vec<f64>,
    /// Simulated time per sea state, s (or with unit: 600s, 10min).
    #[arg(long, default_value = "10min", value_parser = parse_duration)]
    pub duration: f64,
    /// Output CSV.
    #[arg(short, long)]
    pub output: PathBuf,
}

#[derive(Args)]
pub struct NonlinearRaoArgs {
    #[command(flatten)]
    pub cond: NonlinearCondition,
    /// Lowest wave frequency, rad/s.
    #[arg(long, default_value_t = 0.5)]
    pub omega_min: f64,
    /// Highest wave frequency, rad/s.
    #[arg(long, default_value_t = 2.0)]
    pub omega_max: f64,
    /// Number of wave frequencies, evenly spaced from --omega-min to --omega-max (2 to 10000).
    #[arg(long, default_value_t = 30)]
    pub count: usize,
    /// Output CSV.
    #[arg(short, long)]
    pub output: PathBuf,
}

fn parse_length(s: &str) -> std::result::Result<f64, String> {
    acv_loads::units::parse_length_m(s)
}

fn parse_steepness(s: &str) -> std::result::Result<f64, String> {
    let v = match s.split_once('/') {
        Some((a, b)) => {
            let a: f64 = a
                .trim()
                .parse()
                .map_err(|_| format!("`{s}` is not a fraction like 1/80"))?;
            let b: f64 = b
                .trim()
                .parse()
                .map_err(|_| format!("`{s}` is not a fraction like 1/80"))?;
            a / b
        }
        None => s
            .trim()
            .parse()
            .map_err(|_| format!("`{s}` is not a steepness (1/80 or 0.0125)"))?,
    };
    // Stokes' limiting steepness is 1/7.
    if !(v > 0.0 && v <= 1.0 / 7.0) {
        return Err(format!("steepness 2a/λ = {s} must lie in (0, 1/7]"));
    }
    Ok(v)
}

fn parse_duration(s: &str) -> std::result::Result<f64, String> {
    let t = s.trim();
    let (num, scale) = if let Some(n) = t.strip_suffix("min") {
        (n, 60.0)
    } else if let Some(n) = t.strip_suffix('s') {
        (n, 1.0)
    } else if let Some(n) = t.strip_suffix('h') {
        (n, 3600.0)
    } else {
        (t, 1.0)
    };
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a duration (90, 90s, 30min)"))?;
    if !(v.is_finite() && v > 0.0) {
        return Err(format!("duration `{s}` must be positive"));
    }
    Ok(v * scale)
}

/// The model of the condition, its craft, the output units, the craft file read and the
/// condition in words (for the output's provenance).
fn model(
    c: &NonlinearCondition,
) -> Result<(
    NonlinearModel,
    acv_loads::craft::Craft,
    UnitSystem,
    Input,
    String,
)> {
    let (craft, input) = load_craft(&c.craft)?;
    let idx = match &c.weight {
        Some(w) => craft.condition_index(w)?,
        None => 0,
    };
    if !(c.heading.is_finite() && (-360.0..=360.0).contains(&c.heading)) {
        bail!("heading {}° must lie within ±360°", c.heading);
    }
    if !(c.rtol > 0.0 && c.rtol <= 1e-2) {
        bail!("--rtol {} must lie in (0, 0.01]", c.rtol);
    }
    let m =
        NonlinearModel::new(&craft, idx).with_context(|| format!("craft {}", c.craft.display()))?;
    let units = c.units.map(UnitSystem::from).unwrap_or(craft.units);
    let condition = format!(
        "speed {:.2} kn, heading {} deg, weight condition `{}`, wave steepness {}",
        c.speed / acv_loads::units::KNOT_MPS,
        c.heading,
        craft.conditions[idx],
        c.steepness
    );
    Ok((m, craft, units, input, condition))
}

/// Writes `csv` to `output` with its provenance; `wrote …` unless `--quiet`.
fn write(
    output: &std::path::Path,
    csv: &[u8],
    input: Input,
    condition: String,
    what: String,
) -> Result<()> {
    let prov = Provenance::new(vec![input], Some(condition));
    write_files_atomic(&[(output.to_path_buf(), prov.csv(csv))])?;
    if !super::quiet() {
        eprintln!("wrote {} ({what})", output.display());
    }
    Ok(())
}

pub fn simulate(a: SimulateArgs) -> Result<()> {
    match (a.wave_length, a.irregular.hs) {
        (Some(l), None) => simulate_regular(&a, l),
        (None, Some(hs)) => simulate_irregular(&a, hs),
        (None, None) => bail!("give --wave-length (a regular wave) or --hs (an irregular sea)"),
        (Some(_), Some(_)) => {
            bail!("give --wave-length (a regular wave) or --hs (an irregular sea), not both")
        }
    }
}

fn simulate_regular(a: &SimulateArgs, wave_length: f64) -> Result<()> {
    let (m, craft, units, input, condition) = model(&a.cond)?;
    if !wave_length.is_finite() || wave_length <= 0.0 {
        bail!("--wave-length must be positive");
    }
    // Before the run: not an input, not an existing file unless --force, writable.
    check_output(&Some(a.output.clone()), false, std::slice::from_ref(&input))?;
    let mut wave = Wave::from_length(
        wave_length,
        a.cond.steepness,
        a.cond.speed,
        a.cond.heading.to_radians(),
    );
    let period = 2.0 * std::f64::consts::PI / wave.encounter.omega_e_rad_s.abs().max(1e-6);
    // The wave rises over two encounter periods from the calm equilibrium.
    wave.ramp_s = 2.0 * period;
    let dt = a.dt.unwrap_or(period / 32.0);
    if !dt.is_finite() || dt <= 0.0 {
        bail!("--dt must be positive");
    }
    let samples = harmonic::time_series(&m, wave, a.duration, dt, a.cond.rtol)?;
    let csv = harmonic::time_series_csv(&m, cells_of(&craft), &samples, units);
    let condition = format!("{condition}, wave length {wave_length} m");
    write(
        &a.output,
        &csv,
        input,
        condition,
        format!(
            "{} rows, ω_e = {:.4} rad/s, a = {:.4} m",
            samples.len(),
            wave.encounter.omega_e_rad_s,
            wave.amplitude_m
        ),
    )
}

fn cells_of(craft: &acv_loads::craft::Craft) -> &[acv_loads::craft::cells::Cell] {
    craft
        .cells
        .as_ref()
        .map(|c| c.cells.as_slice())
        .unwrap_or(&[])
}

fn irregular_options(i: &IrregularArgs, duration_s: f64, dt_s: f64, rtol: f64) -> IrregularOptions {
    // The sea ramps in over 20 s and the first minute is left out of the statistics, less
    // for a short run.
    IrregularOptions {
        duration_s,
        dt_s,
        components: i.components,
        seed: i.seed,
        rtol,
        ramp_s: (duration_s / 6.0).min(20.0),
        skip_s: (duration_s / 3.0).min(60.0),
    }
}

fn simulate_irregular(a: &SimulateArgs, hs_m: f64) -> Result<()> {
    let (m, craft, units, input, condition) = model(&a.cond)?;
    let stats_path = super::beside(&a.output, "_stats");
    super::output::check_files(
        &[a.output.clone(), stats_path.clone()],
        &super::input_paths(std::slice::from_ref(&input)),
        super::force(),
    )?;
    let spec = a.irregular.spectrum(hs_m)?;
    let dt = a.dt.unwrap_or(0.1);
    if !(dt.is_finite() && dt > 0.0) {
        bail!("--dt must be positive");
    }
    let opts = irregular_options(&a.irregular, a.duration, dt, a.cond.rtol);
    let (speed, heading) = (a.cond.speed, a.cond.heading.to_radians());
    let sea = IrregularSea::new(
        &m,
        &spec,
        speed,
        heading,
        opts.components,
        opts.seed,
        opts.ramp_s,
    )?;
    let run = irregular::run(&m, &sea, &spec, speed, heading, &opts)?;
    print_stats(&run, units)?;
    let ts = harmonic::time_series_csv(&m, cells_of(&craft), &run.samples, units);
    let st = irregular::stats_csv(&run, units);
    let condition = format!(
        "{condition} (steepness not used: irregular sea), {:?} spectrum Hs {hs_m} m, {} components, seed {}",
        a.irregular.spectrum, opts.components, opts.seed
    );
    let prov = Provenance::new(vec![input], Some(condition));
    write_files_atomic(&[
        (a.output.clone(), prov.csv(&ts)),
        (stats_path.clone(), prov.csv(&st)),
    ])?;
    if !super::quiet() {
        eprintln!(
            "wrote {} ({} rows) and {}",
            a.output.display(),
            run.samples.len(),
            stats_path.display()
        );
    }
    Ok(())
}

/// The printed table of an irregular-sea run.
fn print_stats(run: &irregular::IrregularRun, units: UnitSystem) -> Result<()> {
    let csv = String::from_utf8(irregular::stats_csv(run, units))?;
    sayln!(
        "{:<17} {:>7} {:>12} {:>12} {:>7} {:>7} {:>15} {:>15}",
        "channel",
        "unit",
        "rms nonlin",
        "rms linear",
        "ratio",
        "±1 s.e.",
        "up-x σ: sim",
        "Rice"
    );
    for line in csv.lines().skip(2) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |i: usize| f[i].parse::<f64>().unwrap_or(f64::NAN);
        sayln!(
            "{:<17} {:>7} {:>12.4e} {:>12.4e} {:>7.4} {:>7.4} {:>15} {:>15.1}",
            f[0],
            f[1],
            num(2),
            num(3),
            num(5),
            num(6),
            f[12],
            num(13)
        );
    }
    Ok(())
}

pub fn linearity(a: LinearityArgs) -> Result<()> {
    let (m, craft, units, input, condition) = model(&a.cond)?;
    check_output(&Some(a.output.clone()), false, std::slice::from_ref(&input))?;
    if a.hs_over_depth.is_empty() || a.hs_over_depth.iter().any(|r| !(*r > 0.0 && *r <= 3.0)) {
        bail!("--hs-over-depth values must lie in (0, 3] (on cushion above 3 skirt depths is refused)");
    }
    let opts = irregular_options(&a.irregular, a.duration, 0.1, a.cond.rtol);
    let pts = irregular::linearity(
        &m,
        craft.skirt_depth_m,
        &a.hs_over_depth,
        |hs| {
            a.irregular
                .spectrum(hs)
                .map_err(|e| acv_loads::error::Error::Argument {
                    argument: "--hs-over-depth",
                    message: e.to_string(),
                })
        },
        a.cond.speed,
        a.cond.heading.to_radians(),
        &opts,
    )?;
    sayln!("nonlinear rms / rms of the exact linearisation (±1 s.e. of the record)");
    sayln!(
        "{:>9} {:>9} {:>13} {:>13} {:>13} {:>13} {:>13}",
        "Hs/depth",
        format!("Hs {}", acv_loads::units::Dim::Length.label(units)),
        "heave",
        "pitch",
        "roll",
        "bow acc",
        "pressure"
    );
    for p in &pts {
        let c = |i: usize| format!("{:.3}±{:.3}", p.ratio[i], p.ratio[i] * p.std_error[i]);
        sayln!(
            "{:>9.2} {:>9.3} {:>13} {:>13} {:>13} {:>13} {:>13}",
            p.hs_over_depth,
            acv_loads::units::Dim::Length.from_si(p.hs_m, units),
            c(0),
            c(1),
            c(2),
            c(3),
            c(4)
        );
    }
    let csv = irregular::linearity_csv(&pts, units);
    let condition = format!(
        "{condition} (steepness not used: irregular seas), {:?} spectrum, {} components, seed {}, {} s per sea state",
        a.irregular.spectrum, opts.components, opts.seed, opts.duration_s
    );
    write(
        &a.output,
        &csv,
        input,
        condition,
        format!("{} sea states", pts.len()),
    )
}

pub fn nonlinear_rao(a: NonlinearRaoArgs) -> Result<()> {
    let (m, craft, units, input, condition) = model(&a.cond)?;
    check_output(&Some(a.output.clone()), false, std::slice::from_ref(&input))?;
    if !(a.omega_min > 0.0 && a.omega_max > a.omega_min && a.count >= 2 && a.count <= 10_000) {
        bail!(
            "frequency range must satisfy 0 < --omega-min < --omega-max with 2 ≤ --count ≤ 10000 (got {}, {}, {})",
            a.omega_min, a.omega_max, a.count
        );
    }
    let omegas: Vec<f64> = (0..a.count)
        .map(|i| a.omega_min + (a.omega_max - a.omega_min) * i as f64 / (a.count - 1) as f64)
        .collect();
    let opts = RunOptions {
        rtol: a.cond.rtol,
        ..RunOptions::default()
    };
    let runs = harmonic::sweep(
        &m,
        a.cond.speed,
        a.cond.heading.to_radians(),
        a.cond.steepness,
        &omegas,
        &opts,
    )?;
    let cells = craft
        .cells
        .as_ref()
        .map(|c| c.cells.as_slice())
        .unwrap_or(&[]);
    let csv = harmonic::sweep_csv(&m, cells, &runs, units);
    write(
        &a.output,
        &csv,
        input,
        condition,
        format!("{} frequencies", runs.len()),
    )
}
