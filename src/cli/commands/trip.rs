//! `beamride trip`: the one-page trip report of a scenario — its length, the expected largest
//! dynamic values over it, how often each brace goes slack and each tyre leaves the road, the
//! chance of passing the user's thresholds, the stress and fatigue damage, and the warnings — on
//! stdout, or as Markdown with SVG figures in `--out DIR`.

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
    /// Also write the report as DIR/trip.md with SVG figures of the stress at the section of
    /// largest static moment: its PSD, the distribution of the trip's largest tensile stress,
    /// and the share of the fatigue damage by frequency.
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
        let figures = output::trip_figures::write_trip_figures(&model, &report, dir)?;
        let mut file_page = page.clone();
        if !figures.is_empty() {
            file_page.push_str("\n## Figures\n\n");
            for f in &figures {
                if let Some(name) = f.file_name().and_then(|n| n.to_str()) {
                    file_page.push_str(&format!("![{name}]({name})\n\n"));
                }
            }
        }
        let path = dir.join("trip.md");
        std::fs::write(&path, &file_page)
            .with_context(|| format!("cannot write {}", path.display()))?;
        eprintln!("wrote {}", path.display());
        for f in &figures {
            eprintln!("wrote {}", f.display());
        }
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
