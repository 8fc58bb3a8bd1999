//! `acv-loads mission` and `acv-loads compare`.

use super::output::{self, write_dir_atomic};
use super::provenance::Input;
use super::{force, Units};
use acv_loads::mission::Mission;
use acv_loads::report::mission as mreport;
use acv_loads::units::UnitSystem;
use anyhow::{Context, Result};
use clap::Args;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct MissionArgs {
    /// Mission file (YAML).
    pub mission: PathBuf,
    /// Output directory (default out/<mission name>/).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Unit system of the outputs (default: the craft file's).
    #[arg(long, value_enum)]
    pub units: Option<Units>,
}

#[derive(Args)]
pub struct CompareArgs {
    /// First mission file (YAML); its craft's units are the default of the comparison.
    pub first: PathBuf,
    /// Second mission file (YAML).
    pub second: PathBuf,
    /// Output directory (default out/compare/).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Unit system of the comparison (default: the first mission's craft).
    #[arg(long, value_enum)]
    pub units: Option<Units>,
}

/// Reads a mission file; files it names are resolved relative to it. Returns the mission
/// with every file read (the mission first), as the run's inputs.
pub fn load_mission(path: &Path) -> Result<(Mission, Vec<Input>)> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read mission file {}", path.display()))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut inputs = vec![Input::new(path.to_path_buf(), text.as_bytes())];
    let mut resolve = |rel: &str| {
        let p = dir.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| {
                inputs.push(Input::new(p.clone(), t.as_bytes()));
                (p.display().to_string(), t)
            })
            .map_err(|e| format!("{} ({e})", p.display()))
    };
    let m = Mission::from_yaml(&path.display().to_string(), &text, &mut resolve)?;
    Ok((m, inputs))
}

fn paths(inputs: &[Input]) -> Vec<PathBuf> {
    inputs.iter().map(|i| i.path.clone()).collect()
}

/// Says which user files were kept in a replaced output directory.
fn report_kept(out: &Path, kept: &[(String, String)]) {
    for (old, new) in kept {
        if old == new {
            eprintln!("kept your file {}", out.join(new).display());
        } else {
            eprintln!(
                "kept your file {} as {} (acv-loads writes a file of that name)",
                out.join(old).display(),
                out.join(new).display()
            );
        }
    }
}

/// A progress bar on stderr when it is a terminal and the run takes more than a moment.
fn progress_observer() -> impl Fn(usize, usize) + Sync {
    let bar = std::sync::Mutex::new(None::<indicatif::ProgressBar>);
    let start = std::time::Instant::now();
    let tty = std::io::stderr().is_terminal();
    move |done: usize, total: usize| {
        if !tty || start.elapsed().as_secs_f64() < 0.8 {
            return;
        }
        let mut b = bar.lock().unwrap_or_else(|e| e.into_inner());
        let pb = b.get_or_insert_with(|| {
            let pb = indicatif::ProgressBar::new(total as u64);
            pb.set_style(
                indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} conditions")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            pb.set_message("mission");
            pb
        });
        pb.set_position(done as u64);
        if done == total {
            pb.finish_and_clear();
        }
    }
}

/// The mission name as the default output directory `out/<name>`: one plain path
/// component (regression: `name: ""` or `"."` made the output directory `out/` itself).
fn plain_name(name: &str) -> Result<&str> {
    let mut parts = Path::new(name).components();
    match (parts.next(), parts.next()) {
        (Some(std::path::Component::Normal(_)), None) if !name.starts_with('.') => Ok(name),
        _ => anyhow::bail!(
            "the mission name `{name}` cannot name the output directory out/<name>; give a plain name (no `/`, not starting with `.`) or choose the directory with -o"
        ),
    }
}

pub fn mission(a: MissionArgs) -> Result<()> {
    let (m, inputs) = load_mission(&a.mission)?;
    let u = a.units.map(UnitSystem::from).unwrap_or(m.craft.units);
    let out = match &a.output {
        Some(o) => o.clone(),
        None => PathBuf::from("out").join(plain_name(&m.name)?),
    };
    output::check_dir(&out, &paths(&inputs), force())?;
    let result = m.run(&progress_observer())?;
    let report = mreport::MissionReport::new(&m, &result, u)?;
    let kept = write_dir_atomic(&out, &report.files(), force())?;
    report_kept(&out, &kept);
    say!("{}", report.summary_text());
    sayln!("wrote {}/", out.display());
    Ok(())
}

pub fn compare(a: CompareArgs) -> Result<()> {
    let (m1, mut inputs) = load_mission(&a.first)?;
    let (m2, inputs2) = load_mission(&a.second)?;
    inputs.extend(inputs2);
    let u = a.units.map(UnitSystem::from).unwrap_or(m1.craft.units);
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join("compare"));
    output::check_dir(&out, &paths(&inputs), force())?;
    let obs = progress_observer();
    let r1 = m1.run(&obs)?;
    let r2 = m2.run(&obs)?;
    let rep1 = mreport::MissionReport::new(&m1, &r1, u)?;
    let rep2 = mreport::MissionReport::new(&m2, &r2, u)?;
    let cmp = mreport::Comparison::new(&rep1, &rep2);
    let kept = write_dir_atomic(&out, &cmp.files(), force())?;
    report_kept(&out, &kept);
    say!("{}", cmp.table());
    sayln!("wrote {}/", out.display());
    Ok(())
}
