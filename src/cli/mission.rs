//! `acv-loads mission` and `acv-loads compare`.

use super::Units;
use acv_loads::mission::design::DesignLoads;
use acv_loads::mission::Mission;
use acv_loads::report::compare::Comparison;
use acv_loads::report::mission::MissionReport;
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
    pub first: PathBuf,
    pub second: PathBuf,
    /// Output directory (default out/compare/).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Unit system of the comparison (default: the first mission's craft).
    #[arg(long, value_enum)]
    pub units: Option<Units>,
}

/// Reads a mission file; files it names are resolved relative to it.
pub fn load_mission(path: &Path) -> Result<Mission> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read mission file {}", path.display()))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut resolve = |rel: &str| {
        let p = dir.join(rel);
        std::fs::read_to_string(&p)
            .map(|t| (p.display().to_string(), t))
            .map_err(|e| format!("{} ({e})", p.display()))
    };
    Ok(Mission::from_yaml(
        &path.display().to_string(),
        &text,
        &mut resolve,
    )?)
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

/// Marks a directory as acv-loads output, which a later run may replace as a whole.
const MARKER: &str = ".acv-loads-output";

/// Writes all files into `dir` atomically: a temporary sibling directory, then a rename.
/// An existing `dir` is replaced only if it is empty or an earlier acv-loads output (it
/// holds the marker file): `-o docs` must not throw a user's directory away.
pub fn write_dir_atomic(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    if dir.exists() {
        let ours = dir.join(MARKER).is_file();
        let empty = std::fs::read_dir(dir)
            .map(|mut d| d.next().is_none())
            .unwrap_or(false);
        if !(dir.is_dir() && (ours || empty)) {
            anyhow::bail!(
                "output directory {} exists and was not written by acv-loads (no {MARKER} in it); give another with -o, or remove it",
                dir.display()
            );
        }
    }
    let parent = dir
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent)
        .with_context(|| format!("cannot create output directory {}", parent.display()))?;
    let name = dir
        .file_name()
        .context("output directory has no name")?
        .to_string_lossy()
        .into_owned();
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let write_all = || -> Result<()> {
        std::fs::create_dir(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
        std::fs::write(
            tmp.join(MARKER),
            "written by acv-loads; the next run into this directory replaces it as a whole\n",
        )
        .with_context(|| format!("cannot write {}", tmp.join(MARKER).display()))?;
        for (f, bytes) in files {
            std::fs::write(tmp.join(f), bytes)
                .with_context(|| format!("cannot write {}", tmp.join(f).display()))?;
        }
        Ok(())
    };
    if let Err(e) = write_all() {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    let old = parent.join(format!(".{name}.old-{}", std::process::id()));
    if dir.exists() {
        std::fs::rename(dir, &old)
            .with_context(|| format!("cannot move the previous {} aside", dir.display()))?;
    }
    if let Err(e) = std::fs::rename(&tmp, dir) {
        let _ = std::fs::rename(&old, dir);
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e).with_context(|| format!("cannot move results into {}", dir.display()));
    }
    let _ = std::fs::remove_dir_all(&old);
    Ok(())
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
    let m = load_mission(&a.mission)?;
    let u = a.units.map(UnitSystem::from).unwrap_or(m.craft.units);
    let out = match &a.output {
        Some(o) => o.clone(),
        None => PathBuf::from("out").join(plain_name(&m.name)?),
    };
    let result = m.run(&progress_observer())?;
    let design = DesignLoads::compute(&m, &result)?;
    let report = MissionReport::new(&m, &result, &design, u);
    write_dir_atomic(&out, &report.files())?;
    say!("{}", report.summary_text());
    sayln!("wrote {}/", out.display());
    Ok(())
}

pub fn compare(a: CompareArgs) -> Result<()> {
    let m1 = load_mission(&a.first)?;
    let m2 = load_mission(&a.second)?;
    let u = a.units.map(UnitSystem::from).unwrap_or(m1.craft.units);
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join("compare"));
    let obs = progress_observer();
    let r1 = m1.run(&obs)?;
    let r2 = m2.run(&obs)?;
    let d1 = DesignLoads::compute(&m1, &r1)?;
    let d2 = DesignLoads::compute(&m2, &r2)?;
    let rep1 = MissionReport::new(&m1, &r1, &d1, u);
    let rep2 = MissionReport::new(&m2, &r2, &d2, u);
    let cmp = Comparison::new(&rep1, &rep2);
    write_dir_atomic(&out, &cmp.files())?;
    say!("{}", cmp.table());
    sayln!("wrote {}/", out.display());
    Ok(())
}
