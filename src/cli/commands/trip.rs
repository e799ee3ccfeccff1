//! `beamride trip`: the one-page trip report of a scenario — its length, the expected largest
//! dynamic values over it, how often each brace goes slack and each tyre leaves the road, the
//! chance of passing the user's thresholds, and the warnings — on stdout, or as Markdown in
//! `--out DIR`.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

use crate::cli::args::ScenarioArgs;
use crate::cli::output;
use crate::physics::{Model, spectral_report};

/// `beamride trip`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TripArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Also write the report as DIR/trip.md.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print one JSON object (`scenario`, `trip`, `warnings`) instead of the page.
    #[arg(long)]
    json: bool,
}

/// Runs `beamride trip`.
pub fn run(a: &TripArgs) -> anyhow::Result<()> {
    let scenario = a.scenario.build()?;
    let model = Model::new(&scenario)?;
    output::warn_if_obstacle_ignored(&scenario, crate::physics::Method::Spectral);
    let report = spectral_report(&model)?;
    output::print_warnings(&report);
    let page = output::trip::trip_page(&scenario, &report);
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let path = dir.join("trip.md");
        std::fs::write(&path, &page).with_context(|| format!("cannot write {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    if a.json {
        return output::print_json(&serde_json::json!({
            "scenario": scenario,
            "trip": report.trip,
            "warnings": report.warnings,
        }));
    }
    output::emit(&page);
    Ok(())
}
