//! `beamride study`: one of the paper's parameter studies as CSV and SVG. The physics of a sweep
//! is `physics::studies`; here the rows run in parallel (rayon), with a progress bar on a
//! terminal when a sweep is slow.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;
use rayon::prelude::*;

use crate::cli::args::{MethodArg, ScenarioArgs, parse_study};
use crate::cli::output::progress::Progress;
use crate::cli::output::{self, csv, figures, svg};
use crate::physics::studies::{Shared, Study, StudyRow, study_row};
use crate::physics::{Method, RoadClass, Scenario};

/// `beamride study`.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// What to sweep: contact-length (paper Fig. 2), speed (Fig. 3), grade (Table 2) or
    /// brace-stiffness (Fig. 4).
    #[arg(value_parser = parse_study, value_name = "STUDY")]
    study: Study,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// First value: m, m/s, a grade letter or N/m (default: the paper's range).
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    from: Option<String>,
    /// Last value (default: the paper's range).
    #[arg(long, value_name = "Y", allow_negative_numbers = true)]
    to: Option<String>,
    /// Number of values, ends included (default: the paper's range; grades take every class
    /// from --from to --to).
    #[arg(long, value_name = "N")]
    steps: Option<usize>,
    /// Spectral (exact stationary RMS) or Newmark (time runs; adds the peaks).
    #[arg(long, value_enum, default_value = "spectral")]
    method: MethodArg,
    /// Output folder for `<study>.csv` and `<study>.svg`.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// A value of `study` on the command line: a number, or a grade letter for the grade study.
fn parse_value(study: Study, text: &str) -> anyhow::Result<f64> {
    if study == Study::Grade
        && let Ok(c) = text.parse::<RoadClass>()
    {
        return Ok(c as usize as f64);
    }
    let v: f64 = text
        .trim()
        .parse()
        .with_context(|| format!("--from/--to: {text:?} is not a number"))?;
    Ok(v)
}

/// Runs the rows of a sweep in parallel, in order.
pub fn run_rows(
    study: Study,
    base: &Scenario,
    values: &[f64],
    method: Method,
    label: &str,
) -> anyhow::Result<Vec<StudyRow>> {
    let shared = Shared::new(base, method)?;
    let progress = Progress::new(values.len(), label, method == Method::Newmark);
    let rows: anyhow::Result<Vec<StudyRow>> = values
        .par_iter()
        .map(|&v| {
            let row = study_row(study, &shared, v, method);
            progress.inc();
            row.with_context(|| format!("{} = {}", study.column(), study.format_value(v)))
        })
        .collect();
    progress.finish();
    rows
}

/// Runs `beamride study`.
pub fn run(a: &StudyArgs) -> anyhow::Result<()> {
    let base = a.scenario.build()?;
    let mut method = Method::from(a.method);
    if a.study == Study::StrapPretension && method == Method::Spectral {
        // Straps that go slack are a nonlinear time run's question.
        eprintln!("note: the strap-pretension study runs nonlinear Newmark time runs");
        method = Method::Newmark;
    }
    output::warn_if_obstacle_ignored(&base, method);
    let default = a.study.default_sweep();
    let value = |text: &Option<String>, fallback: f64| -> anyhow::Result<f64> {
        text.as_deref()
            .map(|t| parse_value(a.study, t))
            .transpose()
            .map(|v| v.unwrap_or(fallback))
    };
    let sweep = a.study.sweep(
        value(&a.from, default.from)?,
        value(&a.to, default.to)?,
        a.steps.unwrap_or(default.steps),
    )?;
    let values = sweep.values();
    let rows = run_rows(a.study, &base, &values, method, a.study.name())?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let csv_path = a.out.join(format!("{}.csv", a.study.name()));
    csv::write_study(&csv_path, a.study, &[(Vec::new(), &rows)])?;
    let svg_path = a.out.join(format!("{}.svg", a.study.name()));
    svg::write_svg(
        &figures::study_figure(a.study, &base, method, &rows),
        &svg_path,
    )?;
    eprintln!(
        "wrote {} rows to {} and {}",
        rows.len(),
        csv_path.display(),
        svg_path.display()
    );
    Ok(())
}
