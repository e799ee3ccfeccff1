//! `beamride advise --out DIR`: every grid design as `advise.csv`, and `advise.svg` — for one
//! variable the objective's curve with the feasible designs shaded, for two a map of the
//! objective with the infeasible designs hatched; the recommended design marked on either.
//! A stiffness axis is drawn by its logarithm, labelled in N/m.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, anyhow};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::svg::{number_label, tick_label};
use crate::physics::{Advice, DesignAxis, DesignPoint, Sensitivity};

/// Writes the CSV and the SVG; returns their paths.
pub fn write_advice(advice: &Advice, dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let csv_path = dir.join("advise.csv");
    write_csv(advice, &csv_path)?;
    let svg_path = dir.join("advise.svg");
    let drawn = if advice.space.axes.len() == 1 {
        draw_curve(advice, &svg_path)
    } else {
        draw_map(advice, &svg_path)
    };
    drawn.map_err(|e| anyhow!("cannot write {}: {e}", svg_path.display()))?;
    Ok(vec![csv_path, svg_path])
}

fn write_csv(advice: &Advice, path: &Path) -> anyhow::Result<()> {
    let mut w = csv::Writer::from_path(path)
        .with_context(|| format!("cannot create {}", path.display()))?;
    let space = &advice.space;
    let mut header: Vec<String> = space
        .axes
        .iter()
        .map(|a| format!("{}_{}", a.variable.name().replace('-', "_"), unit_key(a)))
        .collect();
    header.push(format!("objective_{}", space.objective.name()));
    for l in &space.limits {
        header.push(l.criterion.name());
        header.push(format!("margin_{}", l.criterion.name()));
    }
    header.push("feasible".into());
    w.write_record(&header)?;
    for p in &advice.grid {
        let mut row: Vec<String> = p.values.iter().map(|v| format!("{v:e}")).collect();
        row.push(format!("{:e}", p.objective));
        for (v, m) in p.limited.iter().zip(&p.margins) {
            row.push(format!("{v:e}"));
            row.push(format!("{m:e}"));
        }
        row.push(p.feasible.to_string());
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// `n_per_m` for N/m.
fn unit_key(a: &DesignAxis) -> &'static str {
    match a.variable.unit() {
        "N/m" => "n_per_m",
        "N·s/m" => "n_s_per_m",
        "N" => "n",
        _ => "m",
    }
}

/// The plotted coordinate of a variable's value: its logarithm on a stiffness axis.
fn coordinate(a: &DesignAxis, v: f64) -> f64 {
    if a.variable.geometric() { v.log10() } else { v }
}

/// The tick label of a plotted coordinate.
fn tick(a: &DesignAxis, u: f64) -> String {
    if a.variable.geometric() {
        number_label(10f64.powf(u))
    } else {
        number_label(u)
    }
}

/// Half a grid step each side of grid value `i` of `a`, in plotted coordinates.
fn cell(a: &DesignAxis, values: &[f64], i: usize) -> (f64, f64) {
    let u = |k: usize| coordinate(a, values[k]);
    let lo = if i == 0 {
        u(0)
    } else {
        0.5 * (u(i - 1) + u(i))
    };
    let hi = if i + 1 == values.len() {
        u(i)
    } else {
        0.5 * (u(i) + u(i + 1))
    };
    (lo, hi)
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// The chart the advice's figures share: `root` filled white, a caption of the given size,
/// label areas `(below, left)` px and the axes' ranges.
fn chart_on<'a, 'b>(
    root: &'b DrawingArea<SVGBackend<'a>, plotters::coord::Shift>,
    (caption, size): (String, u32),
    (below, left): (u32, u32),
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
) -> Result<
    ChartContext<'b, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    Box<dyn std::error::Error>,
> {
    root.fill(&WHITE)?;
    Ok(ChartBuilder::on(root)
        .caption(caption, ("sans-serif", size))
        .margin(14)
        .x_label_area_size(below)
        .y_label_area_size(left)
        .build_cartesian_2d(x, y)?)
}

fn title(advice: &Advice) -> String {
    format!(
        "least {}: the recommended design marked",
        advice.space.objective.name()
    )
}

fn draw_curve(advice: &Advice, path: &Path) -> DrawResult {
    let a = &advice.space.axes[0];
    let values = a.values();
    let points: Vec<(f64, f64)> = advice
        .grid
        .iter()
        .filter(|p| p.objective.is_finite())
        .map(|p| (coordinate(a, p.values[0]), p.objective))
        .collect();
    let (y0, y1) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    // The axis spans at least 2 % of the objective: a flatter curve is drawn flat, not
    // magnified until the integral's last figures look like a landscape.
    let least_span = 0.02 * y0.abs().max(y1.abs());
    let (y0, y1) = if y0.is_finite() && y1 - y0 >= least_span && y1 > y0 {
        (y0 - 0.05 * (y1 - y0), y1 + 0.05 * (y1 - y0))
    } else if y0.is_finite() && least_span > 0.0 {
        let mid = 0.5 * (y0 + y1);
        (mid - 0.5 * least_span, mid + 0.5 * least_span)
    } else {
        (0.0, 1.0)
    };
    let (x0, x1) = (coordinate(a, a.from), coordinate(a, a.to));
    let root = SVGBackend::new(path, (900, 520)).into_drawing_area();
    let mut chart = chart_on(&root, (title(advice), 18), (46, 76), (x0..x1, y0..y1))?;
    chart
        .configure_mesh()
        .x_desc(format!("{} [{}]", a.variable.name(), a.variable.unit()))
        .y_desc(advice.space.objective.name())
        .x_label_formatter(&|u: &f64| tick(a, *u))
        .y_label_formatter(&|v: &f64| tick_label(*v, y1 - y0))
        .label_style(("sans-serif", 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    // The feasible designs, shaded.
    let green = RGBColor(200, 235, 200);
    chart
        .draw_series(
            advice
                .grid
                .iter()
                .enumerate()
                .filter(|(_, p)| p.feasible)
                .map(|(i, _)| {
                    let (lo, hi) = cell(a, &values, i);
                    Rectangle::new([(lo, y0), (hi, y1)], green.filled())
                }),
        )?
        .label("feasible")
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], green.filled()));
    chart
        .draw_series(LineSeries::new(points, BLUE.stroke_width(2)))?
        .label(advice.space.objective.name())
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLUE.stroke_width(2)));
    if let Some(best) = &advice.best {
        let at = (coordinate(a, best.values[0]), best.objective);
        chart
            .draw_series(std::iter::once(Circle::new(at, 6, RED.filled())))?
            .label("recommended")
            .legend(|(x, y)| Circle::new((x + 8, y), 5, RED.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", 12))
        .draw()?;
    root.present()?;
    Ok(())
}

/// A colour from dark blue (least) to yellow (most) for `t` in 0..1.
fn ramp(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t) as u8;
    RGBColor(lerp(40.0, 250.0), lerp(50.0, 220.0), lerp(140.0, 60.0))
}

fn draw_map(advice: &Advice, path: &Path) -> DrawResult {
    let (ax, ay) = (&advice.space.axes[0], &advice.space.axes[1]);
    let (vx, vy) = (ax.values(), ay.values());
    let finite = advice
        .grid
        .iter()
        .map(|p| p.objective)
        .filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    let root = SVGBackend::new(path, (900, 720)).into_drawing_area();
    let (x0, x1) = (coordinate(ax, ax.from), coordinate(ax, ax.to));
    let (y0, y1) = (coordinate(ay, ay.from), coordinate(ay, ay.to));
    let caption = format!("{} (dark: least; hatched: a limit broken)", title(advice));
    let mut chart = chart_on(&root, (caption, 17), (46, 76), (x0..x1, y0..y1))?;
    chart
        .configure_mesh()
        .x_desc(format!("{} [{}]", ax.variable.name(), ax.variable.unit()))
        .y_desc(format!("{} [{}]", ay.variable.name(), ay.variable.unit()))
        .x_label_formatter(&|u: &f64| tick(ax, *u))
        .y_label_formatter(&|u: &f64| tick(ay, *u))
        .label_style(("sans-serif", 13))
        .disable_mesh()
        .draw()?;
    let nx = vx.len();
    for (k, p) in advice.grid.iter().enumerate() {
        let (i, j) = (k % nx, k / nx);
        let ((xl, xh), (yl, yh)) = (cell(ax, &vx, i), cell(ay, &vy, j));
        let colour = if p.objective.is_finite() && hi > lo {
            ramp((p.objective - lo) / (hi - lo))
        } else {
            RGBColor(200, 200, 200)
        };
        chart.draw_series(std::iter::once(Rectangle::new(
            [(xl, yl), (xh, yh)],
            colour.filled(),
        )))?;
        if !p.feasible {
            // Two diagonals: hatched.
            let style = BLACK.mix(0.45).stroke_width(1);
            chart.draw_series([
                PathElement::new(vec![(xl, yl), (xh, yh)], style),
                PathElement::new(vec![(xl, yh), (xh, yl)], style),
            ])?;
        }
    }
    if let Some(best) = &advice.best {
        let at = (
            coordinate(ax, best.values[0]),
            coordinate(ay, best.values[1]),
        );
        chart.draw_series([
            Circle::new(at, 8, WHITE.stroke_width(3)),
            Circle::new(at, 5, RED.filled()),
        ])?;
    }
    root.present()?;
    Ok(())
}

/// `advise --sensitivity --out DIR`: `sensitivity.csv` (each input's ends, the objective and
/// every margin there) and `tornado.svg` (the objective's change at each end, in per cent of
/// the design's own, largest swing on top). Returns their paths.
pub fn write_sensitivity(
    advice: &Advice,
    sensitivity: &Sensitivity,
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    let csv_path = dir.join("sensitivity.csv");
    let mut w = csv::Writer::from_path(&csv_path)
        .with_context(|| format!("cannot create {}", csv_path.display()))?;
    let mut header = vec![
        "input".to_owned(),
        "end".to_owned(),
        format!("objective_{}", advice.space.objective.name()),
    ];
    for l in &advice.space.limits {
        header.push(format!("margin_{}", l.criterion.name()));
    }
    w.write_record(&header)?;
    let mut record = |input: &str, end: &str, p: &DesignPoint| -> anyhow::Result<()> {
        let mut row = vec![
            input.to_owned(),
            end.to_owned(),
            format!("{:e}", p.objective),
        ];
        row.extend(p.margins.iter().map(|m| format!("{m:e}")));
        w.write_record(&row)?;
        Ok(())
    };
    record("as assumed", "", &sensitivity.reference)?;
    for r in &sensitivity.rows {
        for (end, p) in r.ends.iter().zip(&r.at) {
            record(&r.input, end, p)?;
        }
    }
    w.flush()?;
    let svg_path = dir.join("tornado.svg");
    draw_tornado(advice, sensitivity, &svg_path)
        .map_err(|e| anyhow!("cannot write {}: {e}", svg_path.display()))?;
    Ok(vec![csv_path, svg_path])
}

fn draw_tornado(advice: &Advice, sensitivity: &Sensitivity, path: &Path) -> DrawResult {
    let reference = sensitivity.reference.objective;
    let change = |p: &DesignPoint| 100.0 * (p.objective / reference - 1.0);
    let rows = &sensitivity.rows;
    let extent = rows
        .iter()
        .flat_map(|r| r.at.iter().map(change))
        .filter(|c| c.is_finite())
        .fold(1.0f64, |m, c| m.max(c.abs()))
        * 1.15;
    let n = rows.len();
    let root = SVGBackend::new(path, (900, 90 + 44 * n as u32)).into_drawing_area();
    let caption = format!(
        "{}: change at each end of each input (as assumed: {})",
        advice.space.objective.name(),
        crate::physics::three_digits(reference)
    );
    let ranges = (-extent..extent, 0.0..n as f64);
    let mut chart = chart_on(&root, (caption, 16), (40, 190), ranges)?;
    chart
        .configure_mesh()
        .x_desc("change of the objective [%]")
        .y_labels(0)
        .x_label_formatter(&|x: &f64| format!("{x:+.0}"))
        .label_style(("sans-serif", 13))
        .disable_y_mesh()
        .draw()?;
    let colours = [RGBColor(70, 110, 200), RGBColor(220, 120, 50)];
    for (k, r) in rows.iter().enumerate() {
        // Largest swing on top.
        let y = (n - 1 - k) as f64;
        for (end, p) in r.at.iter().enumerate() {
            let c = change(p);
            if !c.is_finite() {
                continue;
            }
            let (band_lo, band_hi) = if end == 0 {
                (y + 0.52, y + 0.85)
            } else {
                (y + 0.15, y + 0.48)
            };
            chart.draw_series(std::iter::once(Rectangle::new(
                [(0.0, band_lo), (c, band_hi)],
                colours[end].filled(),
            )))?;
            chart.draw_series(std::iter::once(Text::new(
                r.ends[end].clone(),
                (if c >= 0.0 { c } else { 0.0 } + 0.01 * extent, band_hi),
                ("sans-serif", 11),
            )))?;
        }
    }
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), (0.0, n as f64)],
        BLACK.stroke_width(1),
    )))?;
    // Each input's name left of its pair of bars (the axis' own labels fall between rows).
    let style = TextStyle::from(("sans-serif", 13).into_font()).pos(
        plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Right,
            plotters::style::text_anchor::VPos::Center,
        ),
    );
    for (k, r) in rows.iter().enumerate() {
        let (x, y) = chart.backend_coord(&(-extent, (n - 1 - k) as f64 + 0.5));
        root.draw(&Text::new(r.input.clone(), (x - 8, y), style.clone()))?;
    }
    root.present()?;
    Ok(())
}
