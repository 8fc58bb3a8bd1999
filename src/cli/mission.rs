//! `acv-loads mission` and `acv-loads compare`.

use anyhow::{bail, Result};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct MissionArgs {
    /// Mission file (YAML).
    pub mission: PathBuf,
    /// Output directory (default out/<mission name>/).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

#[derive(Args)]
pub struct CompareArgs {
    pub first: PathBuf,
    pub second: PathBuf,
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

pub fn mission(_a: MissionArgs) -> Result<()> {
    bail!("not yet")
}

pub fn compare(_a: CompareArgs) -> Result<()> {
    bail!("not yet")
}
