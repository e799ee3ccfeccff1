//! `beamride paper`: every table and figure of the paper's results section (Table 2, Figs.
//! 2–4) into one folder, each study by both methods.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context as _;
use clap::Args;

use super::study::run_rows;
use crate::cli::args::ScenarioArgs;
use crate::cli::output::figures::{Response, point_series, scenario_caption, style_key};
use crate::cli::output::svg::{Figure, Panel};
use crate::cli::output::{csv, svg};
use crate::physics::{ContactModel, Method, Quantity, Scenario, Study};

/// `beamride paper`.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Flags that change the base scenario of every study (e.g. --duration for longer time
    /// runs, --seed for another road); each study then sweeps its own value.
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output folder for table2.csv, fig2/3/4.csv and .svg.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// Runs `beamride paper`.
pub fn run(a: &PaperArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let base = a.scenario.build()?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    // Spectral at every value; the time runs (circles in the figures) at every `every`-th one,
    // which keeps the whole command to a few seconds.
    let both = |study: Study, s: &Scenario, values: &[f64], every: usize, what: &str| {
        let timed: Vec<f64> = values.iter().copied().step_by(every.max(1)).collect();
        let spectral = run_rows(study, s, values, Method::Spectral, what)?;
        let newmark = run_rows(study, s, &timed, Method::Newmark, what)?;
        anyhow::Ok((spectral, newmark))
    };

    // Table 2: grades A–D at 10 m/s, patch contact.
    let t2 = Study::Grade.default_sweep().values();
    let (t2s, t2n) = both(Study::Grade, &base, &t2, 1, "Table 2")?;
    csv::write_table2(&a.out.join("table2.csv"), &t2s, &t2n)?;

    // Fig. 2: acceleration RMS against the contact length.
    let f2 = Study::ContactLength.default_sweep().values();
    let (f2s, f2n) = both(Study::ContactLength, &base, &f2, 5, "Fig. 2")?;
    csv::write_study(
        &a.out.join("fig2.csv"),
        Study::ContactLength,
        &[
            (vec![("method", "spectral".into())], &f2s),
            (vec![("method", "newmark".into())], &f2n),
        ],
    )?;
    svg::write_svg(
        &Figure {
            title: format!(
                "Fig. 2: RMS acceleration vs contact length ({})",
                scenario_caption(&base, Study::ContactLength)
            ),
            x_label: Study::ContactLength.axis_label().into(),
            log_x: false,
            categories: None,
            panels: vec![Panel {
                title: "lines: stationary (spectral); circles: Newmark time run".into(),
                y_label: Response::Rms(Quantity::Acceleration).unit(),
                log_y: true,
                series: [
                    point_series(
                        &f2s,
                        Response::Rms(Quantity::Acceleration),
                        Some(""),
                        false,
                        false,
                    ),
                    point_series(
                        &f2n,
                        Response::Rms(Quantity::Acceleration),
                        None,
                        false,
                        true,
                    ),
                    vec![
                        style_key("stationary (spectral)", false, false),
                        style_key("Newmark time run", false, true),
                    ],
                ]
                .concat(),
            }],
            columns: 1,
        },
        &a.out.join("fig2.svg"),
    )?;

    // Fig. 3: RMS against speed, patch and point contact.
    let f3 = Study::Speed.default_sweep().values();
    let mut point = base.clone();
    point.contact.model = ContactModel::Point;
    let (f3s, f3n) = both(Study::Speed, &base, &f3, 4, "Fig. 3 patch")?;
    let (f3ps, f3pn) = both(Study::Speed, &point, &f3, 4, "Fig. 3 point")?;
    csv::write_study(
        &a.out.join("fig3.csv"),
        Study::Speed,
        &[
            (
                vec![("contact", "patch".into()), ("method", "spectral".into())],
                &f3s,
            ),
            (
                vec![("contact", "patch".into()), ("method", "newmark".into())],
                &f3n,
            ),
            (
                vec![("contact", "point".into()), ("method", "spectral".into())],
                &f3ps,
            ),
            (
                vec![("contact", "point".into()), ("method", "newmark".into())],
                &f3pn,
            ),
        ],
    )?;
    let f3_panel = |r: Response| Panel {
        title: r.title(),
        y_label: r.unit(),
        log_y: true,
        series: [
            point_series(&f3s, r, Some(""), false, false),
            point_series(&f3ps, r, None, true, false),
            point_series(&f3n, r, None, false, true),
            point_series(&f3pn, r, None, false, true),
            vec![
                style_key(
                    &format!("patch lc = {} m", base.contact.length),
                    false,
                    false,
                ),
                style_key("point contact", true, false),
                style_key("Newmark", false, true),
            ],
        ]
        .concat(),
    };
    svg::write_svg(
        &Figure {
            title: format!(
                "Fig. 3: RMS response vs speed, grade {}, patch lc = {} m and point contact",
                base.road.grade, base.contact.length
            ),
            x_label: Study::Speed.axis_label().into(),
            log_x: false,
            categories: None,
            panels: vec![
                f3_panel(Response::Rms(Quantity::Displacement)),
                f3_panel(Response::Rms(Quantity::Velocity)),
                f3_panel(Response::Rms(Quantity::Acceleration)),
            ],
            columns: 3,
        },
        &a.out.join("fig3.svg"),
    )?;

    // Fig. 4: maximum displacement and acceleration RMS against the brace stiffness.
    let f4 = Study::BraceStiffness.default_sweep().values();
    let (f4s, f4n) = both(Study::BraceStiffness, &base, &f4, 1, "Fig. 4")?;
    csv::write_study(
        &a.out.join("fig4.csv"),
        Study::BraceStiffness,
        &[
            (vec![("method", "spectral".into())], &f4s),
            (vec![("method", "newmark".into())], &f4n),
        ],
    )?;
    let b = Study::BraceStiffness;
    svg::write_svg(
        &Figure {
            title: format!(
                "Fig. 4: vs brace stiffness ({}); Newmark {} s, seed {}",
                scenario_caption(&base, b),
                base.run.duration,
                base.road.seed
            ),
            x_label: b.axis_label().into(),
            log_x: true,
            categories: None,
            panels: vec![
                Panel {
                    title: "maximum absolute displacement (Newmark)".into(),
                    y_label: Response::Peak(Quantity::Displacement).unit(),
                    log_y: false,
                    series: point_series(
                        &f4n,
                        Response::Peak(Quantity::Displacement),
                        Some(""),
                        false,
                        false,
                    ),
                },
                Panel {
                    title: "RMS acceleration (lines: spectral, circles: Newmark)".into(),
                    y_label: Response::Rms(Quantity::Acceleration).unit(),
                    log_y: false,
                    series: [
                        point_series(
                            &f4s,
                            Response::Rms(Quantity::Acceleration),
                            Some(""),
                            false,
                            false,
                        ),
                        point_series(
                            &f4n,
                            Response::Rms(Quantity::Acceleration),
                            None,
                            false,
                            true,
                        ),
                        vec![
                            style_key("spectral", false, false),
                            style_key("Newmark", false, true),
                        ],
                    ]
                    .concat(),
                },
            ],
            columns: 2,
        },
        &a.out.join("fig4.svg"),
    )?;

    eprintln!(
        "wrote table2.csv, fig2.csv/.svg, fig3.csv/.svg, fig4.csv/.svg to {} in {:.1} s",
        a.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
