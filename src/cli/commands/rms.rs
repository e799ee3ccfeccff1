//! `beamride rms`: the RMS of every channel, by the spectral method or a Newmark run, with the
//! trip section (crossing rates, expected peaks, thresholds) and the warnings.

use clap::Args;

use crate::cli::args::{MethodArg, ScenarioArgs};
use crate::cli::output;
use crate::physics::{Method, Model, report};

/// `beamride rms`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct RmsArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Spectral (exact stationary) or Newmark (time run).
    #[arg(long, value_enum, default_value = "spectral")]
    method: MethodArg,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs `beamride rms`.
pub fn run(a: &RmsArgs) -> anyhow::Result<()> {
    let scenario = a.scenario.build()?;
    let model = Model::new(&scenario)?;
    let method = Method::from(a.method);
    output::warn_if_obstacle_ignored(&scenario, method);
    let report = report(&model, method)?;
    if let Some(sep) = &report.separation {
        output::warn_if_separated(sep);
    }
    output::print_warnings(&report);
    if a.json {
        output::print_json(&report.to_json(&scenario))
    } else {
        let mut text = output::report_table(&scenario, &report);
        text.push_str(&output::trip::trip_table(&scenario, &report));
        output::emit(&text);
        Ok(())
    }
}
