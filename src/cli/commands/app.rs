//! `beamride app`: the interactive visualiser in a window.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

/// `beamride app`.
#[derive(Debug, Args)]
pub struct AppArgs {
    /// Scenario file (TOML) to start with.
    #[arg(long, value_name = "FILE.toml")]
    scenario: Option<PathBuf>,
    /// A link or URL fragment to start with, e.g. `#speed=20&grade=D&k=3e7`.
    #[arg(long, value_name = "LINK")]
    link: Option<String>,
}

/// Runs `beamride app`.
pub fn run(a: AppArgs) -> anyhow::Result<()> {
    let toml = match &a.scenario {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario file {}", p.display()))?,
        ),
        None => None,
    };
    let fragment = a
        .link
        .map(|l| l.split_once('#').map_or(l.clone(), |(_, f)| f.to_owned()));
    crate::app::run_native(fragment, toml).map_err(|e| anyhow::anyhow!("the app failed: {e}"))
}
