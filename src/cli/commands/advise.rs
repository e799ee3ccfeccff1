//! `beamride advise`: the design advisor — the braces' stiffness, damping or positions that make
//! a criterion least over the scenario's route (or trip) while keeping the limits given, with
//! every margin there, each variable's feasible range and how flat the optimum is; `--out DIR`
//! adds the grid as CSV and a curve or a map as SVG.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

use crate::cli::args::{RouteArgs, ScenarioArgs};
use crate::cli::output;
use crate::physics::{
    Advice, Criterion, DEFAULT_DRAWS, DesignAxis, DesignLimit, DesignPoint, DesignSpace, MAX_DRAWS,
    Scenario, Sensitivity, Uncertainty, advise, apply_design, sensitivity, three_digits,
    uncertainty,
};

/// `beamride advise`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct AdviseArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    route: RouteArgs,
    /// A design variable and its range, once or twice (a curve or a map):
    /// `VARIABLE=FROM..TO[:STEPS]`, VARIABLE one of brace-stiffness, front-stiffness,
    /// rear-stiffness (N/m, equal ratios), brace-damping (N·s/m), support-overhang (m from
    /// each end, symmetric), front-position, rear-position (m from the left end),
    /// strap-pretension (N) or strap-stiffness (N/m) of every strap (with --strap). 21 steps
    /// unless given.
    #[arg(long, value_name = "VAR=A..B[:N]", value_parser = DesignAxis::parse, required = true)]
    vary: Vec<DesignAxis>,
    /// The criterion to make least: stress (expected largest total stress over the route, Pa),
    /// damage (Dirlik, with --sn-curve), peak:CHANNEL (expected largest dynamic value),
    /// total:CHANNEL (static plus that), lift-off (chance of any brace slack or tyre lift-off),
    /// slack-per-hour, or at rest static-moment, static-deflection, end-slope, length-change.
    #[arg(long, value_name = "CRITERION", value_parser = Criterion::parse)]
    minimise: Criterion,
    /// A limit to keep, repeated: `CRITERION<=LIMIT` (`total:brace1.force<=2e5`,
    /// `slack-per-hour<=1`, `stress<=2.9e6`, `damage<=0.1`).
    #[arg(long, value_name = "CRITERION<=X", value_parser = DesignLimit::parse)]
    limit: Vec<DesignLimit>,
    /// Write DIR/advise.csv (every grid design), DIR/advise.svg (the curve with the feasible
    /// range shaded, or the map with the infeasible designs hatched, the optimum marked) and
    /// DIR/advised.toml (the scenario with the recommended design: `trip --scenario` it).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// How far the recommended design's answers move when the model's assumptions are wrong:
    /// each of suspension and tyre stiffness and damping ±20 %, the bodies' masses ±10 %, the
    /// beam's damping ratio 1 % and 5 %, the road band's upper edge half an octave either way,
    /// the speed ±10 % and the other two damping models, in turn (with --out: sensitivity.csv
    /// and tornado.svg).
    #[arg(long)]
    sensitivity: bool,
    /// Monte Carlo over what is not known: the recommended design judged on --draws scenarios
    /// whose suspension and tyre stiffness and damping (log-normal, σ 10 %), sprung mass (σ 5 %),
    /// beam damping ratio (log-uniform 1–5 %) and speed (σ 5 %) are drawn; the chance each limit
    /// holds with its 95 % interval, and the inputs the failures lean on.
    #[arg(long)]
    uncertain: bool,
    /// Draws of --uncertain (1 to 100000).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_DRAWS as u32,
          value_parser = clap::value_parser!(u32).range(1..=MAX_DRAWS as i64))]
    draws: u32,
    /// Seed of --uncertain's draws (the same draws everywhere).
    #[arg(long, value_name = "N", default_value_t = 1)]
    draws_seed: u64,
    /// Print the advice as one JSON object.
    #[arg(long)]
    json: bool,
}

/// A value in the unit of `criterion`, three digits.
fn criterion_text(c: &Criterion, v: f64) -> String {
    let unit = match c {
        Criterion::Stress => " Pa",
        Criterion::StaticMoment => " N·m",
        Criterion::StaticDeflection | Criterion::LengthChange => " m",
        Criterion::EndSlope => " rad",
        Criterion::SlackPerHour => " per hour",
        _ => "",
    };
    format!("{}{unit}", three_digits(v))
}

/// A design's values, `support-overhang = 1.79 m, brace-stiffness = 3.16e6 N/m`.
fn design_text(space: &DesignSpace, p: &DesignPoint, beam_length: f64) -> String {
    space
        .axes
        .iter()
        .zip(&p.values)
        .map(|(a, &v)| {
            let mut t = format!(
                "{} = {} {}",
                a.variable.name(),
                three_digits(v),
                a.variable.unit()
            );
            if a.variable.unit() == "m" {
                t += &format!(" ({:.4} L)", v / beam_length);
            }
            t
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The advice as Markdown.
pub fn advice_page(s: &Scenario, advice: &Advice) -> String {
    let space = &advice.space;
    let mut out = format!("# Design advice: least {}\n\n", space.objective.name());
    let over = if space.is_static() {
        "the beam at rest under its own weight".to_owned()
    } else if s.route.is_empty() {
        format!(
            "a trip of {:.2} h on {} at {} m/s",
            s.trip_duration() / 3600.0,
            s.road.label(),
            s.run.speed
        )
    } else {
        format!("a route of {} legs", s.route.len())
    };
    let grid: Vec<String> = space.axes.iter().map(|a| a.steps.to_string()).collect();
    out += &format!(
        "Judged on {over}. A grid of {} designs, then refined from its best cells and where a \
         limit cuts between better cells: {} designs evaluated.\n\n",
        grid.join(" × "),
        advice.evaluations
    );
    let limits = |p: &DesignPoint, out: &mut String| {
        for ((l, &v), &m) in space.limits.iter().zip(&p.limited).zip(&p.margins) {
            *out += &format!(
                "- limit {} ≤ {}: {} (margin {:+.1} %{})\n",
                l.criterion.name(),
                criterion_text(&l.criterion, l.limit),
                criterion_text(&l.criterion, v),
                100.0 * m,
                if m < 0.0 { ", broken" } else { "" }
            );
        }
    };
    match (&advice.best, &advice.nearest_miss) {
        (Some(best), _) => {
            out += &format!(
                "**Recommended:** {}\n\n- {} (the objective): {}\n",
                design_text(space, best, s.beam.length),
                space.objective.name(),
                criterion_text(&space.objective, best.objective)
            );
            limits(best, &mut out);
            // An optimum on the edge of the range searched may lie beyond it.
            for ((a, &v), _) in space
                .axes
                .iter()
                .zip(&best.values)
                .zip(&advice.indifferent)
                .filter(|(_, indifferent)| !**indifferent)
            {
                let bound = if v <= a.from {
                    Some("lower")
                } else if v >= a.to {
                    Some("upper")
                } else {
                    None
                };
                if let Some(bound) = bound {
                    out += &format!(
                        "- {} is at the {bound} end of the range searched: the best may lie \
                         beyond it\n",
                        a.variable.name()
                    );
                }
            }
            for (a, _) in space
                .axes
                .iter()
                .zip(&advice.indifferent)
                .filter(|(_, i)| **i)
            {
                out += &format!(
                    "- {} barely moves the objective (less than {} % over its feasible range): \
                     its value is the one that keeps the limits with most margin\n",
                    a.variable.name(),
                    100.0 * crate::physics::INDIFFERENT_FRACTION
                );
            }
            out += "\n| variable | feasible range (the others held) | within 5 % of the best |\n|---|---|---|\n";
            for (i, a) in space.axes.iter().enumerate() {
                let range = |r: Option<(f64, f64)>| {
                    r.map_or("-".to_owned(), |(lo, hi)| {
                        format!(
                            "{} – {} {}",
                            three_digits(lo),
                            three_digits(hi),
                            a.variable.unit()
                        )
                    })
                };
                out += &format!(
                    "| {} | {} | {} |\n",
                    a.variable.name(),
                    range(advice.feasible_range[i]),
                    range(advice.flat_range[i])
                );
            }
        }
        (None, Some(miss)) => {
            out += &format!(
                "**No feasible design.** The nearest miss: {}\n\n- {}: {}\n",
                design_text(space, miss, s.beam.length),
                space.objective.name(),
                criterion_text(&space.objective, miss.objective)
            );
            limits(miss, &mut out);
        }
        (None, None) => out += "**No design could be evaluated.**\n",
    }
    out
}

/// The sensitivity table as Markdown: the objective and each margin at both ends of each input.
pub fn sensitivity_page(space: &DesignSpace, sens: &Sensitivity) -> String {
    let r = &sens.reference;
    let mut out = format!(
        "\n## If the model's assumptions are wrong\n\nThe recommended design with one input \
         moved at a time, the largest change of {} first (as assumed: {}).\n\n| input | end | {} \
         | change |",
        space.objective.name(),
        criterion_text(&space.objective, r.objective),
        space.objective.name()
    );
    for l in &space.limits {
        out += &format!(" margin {} |", l.criterion.name());
    }
    out += "\n|---|---|---|---|";
    out += &"---|".repeat(space.limits.len());
    out += "\n";
    for row in &sens.rows {
        for (end, p) in row.ends.iter().zip(&row.at) {
            let (value, change) = match &p.error {
                Some(e) => (format!("cannot be evaluated: {e}"), "-".to_owned()),
                None => (
                    criterion_text(&space.objective, p.objective),
                    format!("{:+.1} %", 100.0 * (p.objective / r.objective - 1.0)),
                ),
            };
            out += &format!("| {} | {end} | {value} | {change} |", row.input);
            for &m in &p.margins {
                out += &format!(
                    " {:+.1} %{} |",
                    100.0 * m,
                    if m < 0.0 { " broken" } else { "" }
                );
            }
            out += "\n";
        }
    }
    out
}

/// The Monte Carlo's answer as Markdown.
pub fn uncertainty_page(space: &DesignSpace, u: &Uncertainty) -> String {
    let mut out = format!(
        "\n## Over what is not known\n\nThe recommended design on {} drawn scenarios (seed {}): \
         {} mean {}, standard deviation {}.\n\n| limit | holds in | probability | 95 % interval |\n\
         |---|---|---|---|\n",
        u.draws,
        u.seed,
        space.objective.name(),
        criterion_text(&space.objective, u.objective.0),
        criterion_text(&space.objective, u.objective.1),
    );
    for o in u.limits.iter().chain(std::iter::once(&u.all)) {
        out += &format!(
            "| {} | {} of {} | {:.3} | {:.3} – {:.3} |\n",
            o.limit, o.held, u.draws, o.probability, o.interval.0, o.interval.1
        );
    }
    if u.failed_to_evaluate > 0 {
        out += &format!(
            "\n{} draws could not be evaluated and count as failures.\n",
            u.failed_to_evaluate
        );
    }
    if u.all.held < u.draws {
        out += "\nWhat the failing draws lean on (their mean draw, in standard deviations from \
                the value assumed):\n\n";
        for d in &u.drivers {
            out += &format!("- {}: {:+.2} σ\n", d.input, d.mean_when_failing);
        }
    }
    out
}

/// Runs `beamride advise`.
pub fn run(a: &AdviseArgs) -> anyhow::Result<()> {
    let mut s = a.scenario.build()?;
    a.route.apply(&mut s)?;
    let space = DesignSpace {
        axes: a.vary.clone(),
        objective: a.minimise.clone(),
        limits: a.limit.clone(),
    };
    let advice = advise(&s, &space)?;
    let mut page = advice_page(&s, &advice);
    let sensitivity = if a.sensitivity {
        advice
            .best
            .as_ref()
            .map(|best| sensitivity(&s, &space, &best.values))
    } else {
        None
    };
    if let Some(sens) = &sensitivity {
        page += &sensitivity_page(&space, sens);
    }
    let odds = if a.uncertain {
        advice
            .best
            .as_ref()
            .map(|best| uncertainty(&s, &space, &best.values, a.draws as usize, a.draws_seed))
    } else {
        None
    };
    if let Some(u) = &odds {
        page += &uncertainty_page(&space, u);
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let mut written = output::advice_figures::write_advice(&advice, dir)?;
        if let Some(best) = &advice.best {
            // The recommended design as a scenario: `trip --scenario` judges it again.
            let path = dir.join("advised.toml");
            let design = apply_design(&s, &space.axes, &best.values);
            std::fs::write(&path, design.to_toml())
                .with_context(|| format!("cannot write {}", path.display()))?;
            written.push(path);
        }
        if let Some(sens) = &sensitivity {
            written.extend(output::advice_figures::write_sensitivity(
                &advice, sens, dir,
            )?);
        }
        for path in written {
            eprintln!("wrote {}", path.display());
        }
    }
    if a.json {
        output::print_json(&serde_json::json!({
            "scenario": s,
            "advice": advice,
            "sensitivity": sensitivity,
            "uncertainty": odds,
        }))?;
    } else {
        output::emit(&page);
    }
    if advice.best.is_none() {
        anyhow::bail!(
            "no feasible design in the space searched{}",
            advice
                .nearest_miss
                .as_ref()
                .map(|m| format!(" (nearest miss: {})", design_text(&space, m, s.beam.length)))
                .unwrap_or_default()
        );
    }
    Ok(())
}
