//! The advisor tab: `beamride advise` for the live scenario (or its route). The user picks one
//! or two design variables, the criterion to make least and a limit to keep; the tab judges the
//! grid a few designs per frame ([`DesignGrid`]) and draws the objective's curve with the
//! feasible designs shaded, or a map with the infeasible designs hatched, the design as set and
//! the best one marked. Hovering a design reads its objective and margin, a click applies it,
//! and the sensitivity of the best design to the model's uncertain inputs is a tornado chart.

use egui::{Color32, Stroke};
use egui_plot::{
    Bar, BarChart, Line, MarkerShape, Plot, PlotPoint, Points, Polygon, Span, Text, VLine,
};

use crate::physics::{
    Criterion, DesignAxis, DesignLimit, DesignPoint, DesignSpace, DesignVariable, Location,
    Quantity, Scenario, Sensitivity, apply_design, evaluate_design, sensitivity, three_digits,
};

use super::design_grid::DesignGrid;
use super::live::Live;
use super::plot_size;
use super::sweep::Work;
use super::view::{View, ViewFrame};

/// Grid values of the one variable of a curve.
const CURVE_STEPS: usize = 41;
/// Grid values of each variable of a map.
const MAP_STEPS: usize = 11;
/// Height of a tornado row, points: a small text line and a gap.
const TORNADO_ROW_HEIGHT: f32 = 15.0;
/// Height of the tornado's axis and its label, points.
const TORNADO_AXIS_HEIGHT: f32 = 40.0;
/// The least height of the curve or map beside a tornado, points.
const MIN_CHART_HEIGHT: f32 = 120.0;

/// A limit the tab offers, with its default value.
#[derive(Clone, Copy, Debug, PartialEq)]
enum LimitKind {
    None,
    SlackPerHour,
    LiftOff,
    RearBraceForce,
    Stress,
}

impl LimitKind {
    const ALL: [Self; 5] = [
        Self::None,
        Self::SlackPerHour,
        Self::LiftOff,
        Self::RearBraceForce,
        Self::Stress,
    ];

    fn label(self) -> &'static str {
        match self {
            Self::None => "no limit",
            Self::SlackPerHour => "brace slack per hour ≤",
            Self::LiftOff => "chance of lift-off ≤",
            Self::RearBraceForce => "rear brace's largest force [N] ≤",
            Self::Stress => "largest stress [Pa] ≤",
        }
    }

    fn criterion(self) -> Option<Criterion> {
        Some(match self {
            Self::None => return None,
            Self::SlackPerHour => Criterion::SlackPerHour,
            Self::LiftOff => Criterion::LiftOff,
            Self::RearBraceForce => Criterion::Total("brace2.force".into()),
            Self::Stress => Criterion::Stress,
        })
    }
}

/// A limit's first value: the criterion's value at the design as set, rounded up to three
/// significant figures, so that the question starts as "the best design no worse than now"
/// (the paper's braces go slack some 590 times an hour at any stiffness: a fixed limit of
/// once an hour would leave nothing feasible).
pub fn no_worse_than_now(value: f64) -> f64 {
    if !(value.is_finite() && value > 0.0) {
        return value.max(0.0);
    }
    let unit = 10f64.powf(value.log10().floor() - 2.0);
    (value / unit).ceil() * unit
}

/// The advisor tab.
#[derive(Debug)]
pub struct AdvisorView {
    x: DesignVariable,
    y: Option<DesignVariable>,
    objective: Criterion,
    /// The limit and its value (`None` until it is taken from the design as set).
    limit: (LimitKind, Option<f64>),
    grid: Option<DesignGrid>,
    /// Why the space asked cannot be searched, if it cannot.
    problem: Option<String>,
    /// The grid design under the pointer.
    hovered: Option<usize>,
    /// A design clicked, for the app to apply.
    request: Option<Scenario>,
    /// The sensitivity of the best design, once asked (for that design's values).
    tornado: Option<(Vec<f64>, Sensitivity)>,
}

impl Default for AdvisorView {
    /// Brace stiffness against the largest stress, keeping slack to once an hour.
    fn default() -> Self {
        Self {
            x: DesignVariable::BraceStiffness,
            y: None,
            objective: Criterion::Stress,
            limit: (LimitKind::SlackPerHour, None),
            grid: None,
            problem: None,
            hovered: None,
            request: None,
            tornado: None,
        }
    }
}

/// The range a variable is searched over for `s`, and its grid steps.
fn default_axis(variable: DesignVariable, s: &Scenario, steps: usize) -> DesignAxis {
    let length = s.beam.length;
    let (from, to) = match variable {
        DesignVariable::BraceStiffness
        | DesignVariable::FrontStiffness
        | DesignVariable::RearStiffness => (1e5, 1e9),
        DesignVariable::BraceDamping => (0.0, 2e4),
        DesignVariable::SupportOverhang => (0.02 * length, 0.45 * length),
        DesignVariable::FrontPosition => (0.55 * length, length),
        DesignVariable::RearPosition => (0.0, 0.45 * length),
        DesignVariable::StrapPretension => (0.0, 2e4),
        DesignVariable::StrapStiffness => (1e4, 1e7),
    };
    DesignAxis {
        variable,
        from,
        to,
        steps,
    }
}

/// The variable's value in `s` (the front brace's where both braces are set together, the
/// first strap's for the straps).
fn value_in(variable: DesignVariable, s: &Scenario) -> Option<f64> {
    let b = &s.braces;
    Some(match variable {
        DesignVariable::BraceStiffness | DesignVariable::FrontStiffness => b.front.stiffness,
        DesignVariable::RearStiffness => b.rear.stiffness,
        DesignVariable::BraceDamping => b.front.damping,
        DesignVariable::SupportOverhang => b.rear.beam_position,
        DesignVariable::FrontPosition => b.front.beam_position,
        DesignVariable::RearPosition => b.rear.beam_position,
        DesignVariable::StrapPretension => s.straps.first()?.pretension,
        DesignVariable::StrapStiffness => s.straps.first()?.stiffness,
    })
}

/// The variables `s` can vary (the straps' only with straps).
fn offered_variables(s: &Scenario) -> impl Iterator<Item = DesignVariable> + '_ {
    DesignVariable::ALL.into_iter().filter(|v| {
        !matches!(
            v,
            DesignVariable::StrapPretension | DesignVariable::StrapStiffness
        ) || !s.straps.is_empty()
    })
}

/// A variable in words, with its unit.
fn variable_label(v: DesignVariable) -> String {
    format!("{} [{}]", v.name().replace('-', " "), v.unit())
}

/// The objectives offered for `live`: the largest stress, the peak acceleration at each point,
/// the chance of lift-off, slack per hour, and the beam's largest moment and deflection at rest.
fn offered_objectives(live: &Live) -> Vec<Criterion> {
    let mut out = vec![Criterion::Stress];
    out.extend(
        live.report()
            .channels
            .iter()
            .filter(|c| {
                c.quantity == Quantity::Acceleration && matches!(c.location, Location::Point(_))
            })
            .map(|c| Criterion::Peak(c.id.clone())),
    );
    out.extend([
        Criterion::LiftOff,
        Criterion::SlackPerHour,
        Criterion::StaticMoment,
        Criterion::StaticDeflection,
    ]);
    out
}

/// A criterion in words, with its unit.
fn criterion_label(c: &Criterion, live: &Live) -> String {
    match c {
        Criterion::Stress => "largest bending stress [Pa]".into(),
        Criterion::Damage => "fatigue damage [–]".into(),
        Criterion::Peak(id) | Criterion::Total(id) => {
            let channel = live.report().channels.iter().find(|ch| &ch.id == id);
            let what = if matches!(c, Criterion::Peak(_)) {
                "largest dynamic"
            } else {
                "largest total"
            };
            match channel {
                Some(ch) => format!("{what} {} [{}]", ch.label, ch.unit),
                None => format!("{what} {id}"),
            }
        }
        Criterion::LiftOff => "chance of any lift-off [–]".into(),
        Criterion::SlackPerHour => "brace slack events per hour [1/h]".into(),
        Criterion::StaticMoment => "largest moment at rest [N·m]".into(),
        Criterion::StaticDeflection => "largest deflection at rest [m]".into(),
        Criterion::EndSlope => "end slope at rest [rad]".into(),
        Criterion::LengthChange => "length change at rest [m]".into(),
    }
}

/// A criterion's name and unit, for a short axis.
fn short_label(c: &Criterion, live: &Live) -> String {
    let unit = match c {
        Criterion::Stress => "Pa",
        Criterion::SlackPerHour => "1/h",
        Criterion::StaticMoment => "N·m",
        Criterion::StaticDeflection | Criterion::LengthChange => "m",
        Criterion::EndSlope => "rad",
        Criterion::Peak(id) | Criterion::Total(id) => live
            .report()
            .channels
            .iter()
            .find(|ch| &ch.id == id)
            .map_or("SI", |ch| ch.unit),
        Criterion::Damage | Criterion::LiftOff => "–",
    };
    format!("{} [{unit}]", c.name())
}

/// An axis number in three figures: `9.10e6` beyond the range plain digits read well.
fn compact(v: f64) -> String {
    if v == 0.0 || (1e-2..1e4).contains(&v.abs()) {
        format!("{}", (v * 1e3).round() / 1e3)
    } else {
        format!("{v:.2e}")
    }
}

/// Plot coordinate of a variable's value: its logarithm for a stiffness.
fn coordinate(v: DesignVariable, value: f64) -> f64 {
    if v.geometric() { value.log10() } else { value }
}

/// A design's values as text.
fn design_text(axes: &[DesignAxis], values: &[f64]) -> String {
    axes.iter()
        .zip(values)
        .map(|(a, &v)| {
            format!(
                "{} = {} {}",
                a.variable.name(),
                three_digits(v),
                a.variable.unit()
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// A design's verdict as text: its objective, each limit's value and margin.
fn verdict_text(space: &DesignSpace, p: &DesignPoint) -> String {
    if let Some(e) = &p.error {
        return format!("cannot be judged: {e}");
    }
    let mut text = format!("{} {}", space.objective.name(), three_digits(p.objective));
    for ((l, value), margin) in space.limits.iter().zip(&p.limited).zip(&p.margins) {
        text.push_str(&format!(
            "; {} {} against ≤ {} (margin {:+.0} %{})",
            l.criterion.name(),
            three_digits(*value),
            three_digits(l.limit),
            100.0 * margin,
            if *margin < 0.0 { ", broken" } else { "" }
        ));
    }
    text
}

/// The grid's chart, `height` points tall: a fixed view (no scroll or drag) and no label of
/// egui_plot's own (the readout below it names the design under the pointer).
fn grid_plot(ui: &egui::Ui, id: &str, height: f32) -> Plot<'static> {
    Plot::new(id)
        .width(plot_size::width(ui))
        .height(height)
        .allow_scroll(false)
        .allow_drag(false)
        .show_x(false)
        .show_y(false)
        .label_formatter(|_| None)
}

/// The pointer's position on the chart, only while it is over the chart (egui_plot maps the
/// pointer wherever it is).
fn pointer_over(plot: &egui_plot::PlotUi<'_>) -> Option<PlotPoint> {
    plot.response()
        .hovered()
        .then(|| plot.pointer_coordinate())
        .flatten()
}

/// Light to dark with the objective's fraction of its range (dark: least).
fn ramp(t: f64) -> Color32 {
    let t = t.clamp(0.0, 1.0) as f32;
    let lerp = |a: f32, b: f32| (a + (b - a) * t) as u8;
    Color32::from_rgb(lerp(24.0, 236.0), lerp(70.0, 240.0), lerp(120.0, 200.0))
}

impl AdvisorView {
    /// The space the choices ask for `s`.
    fn space_for(&self, s: &Scenario) -> DesignSpace {
        let steps = if self.y.is_some() {
            MAP_STEPS
        } else {
            CURVE_STEPS
        };
        let axes = std::iter::once(self.x)
            .chain(self.y)
            .map(|v| default_axis(v, s, steps))
            .collect();
        DesignSpace {
            axes,
            objective: self.objective.clone(),
            limits: self
                .limit
                .0
                .criterion()
                .map(|criterion| DesignLimit {
                    criterion,
                    limit: self.limit.1.unwrap_or(f64::NAN),
                })
                .into_iter()
                .collect(),
        }
    }

    /// `criterion`'s limit value for the design as set ([`no_worse_than_now`]).
    fn value_as_set(&self, s: &Scenario, criterion: Criterion) -> f64 {
        let space = DesignSpace {
            axes: vec![default_axis(self.x, s, CURVE_STEPS)],
            objective: criterion,
            limits: Vec::new(),
        };
        let values = [value_in(self.x, s).unwrap_or(space.axes[0].from)];
        no_worse_than_now(evaluate_design(s, &space, &values).objective)
    }

    /// The pickers: the variables, the objective, the limit.
    fn pickers(&mut self, ui: &mut egui::Ui, live: &Live) {
        let s = live.scenario();
        ui.horizontal_wrapped(|ui| {
            ui.label("Vary");
            egui::ComboBox::from_id_salt("advisor_x")
                .selected_text(variable_label(self.x))
                .show_ui(ui, |ui| {
                    for v in offered_variables(s) {
                        ui.selectable_value(&mut self.x, v, variable_label(v));
                    }
                });
            ui.label("and");
            let y_text = self.y.map_or("nothing else".into(), variable_label);
            egui::ComboBox::from_id_salt("advisor_y")
                .selected_text(y_text)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut self.y, None, "nothing else (a curve)");
                    for v in offered_variables(s).filter(|&v| v != self.x) {
                        ui.selectable_value(&mut self.y, Some(v), variable_label(v));
                    }
                });
            ui.label("to make least the");
            egui::ComboBox::from_id_salt("advisor_objective")
                .selected_text(criterion_label(&self.objective, live))
                .show_ui(ui, |ui| {
                    for c in offered_objectives(live) {
                        let label = criterion_label(&c, live);
                        ui.selectable_value(&mut self.objective, c, label);
                    }
                });
            ui.label("keeping");
            let before = self.limit.0;
            egui::ComboBox::from_id_salt("advisor_limit")
                .selected_text(self.limit.0.label())
                .show_ui(ui, |ui| {
                    for k in LimitKind::ALL {
                        ui.selectable_value(&mut self.limit.0, k, k.label());
                    }
                });
            if self.limit.0 != before {
                self.limit.1 = None;
            }
            if let (true, Some(value)) = (self.limit.0 != LimitKind::None, &mut self.limit.1) {
                let speed = 0.01 * value.abs().max(1e-6);
                ui.add(
                    egui::DragValue::new(value)
                        .speed(speed)
                        .range(0.0..=f64::MAX),
                )
                .on_hover_text(
                    "The limit starts at its value for the design as set: the best design \
                         no worse than now. Drag or type to change it.",
                );
            }
            if self.y == Some(self.x) {
                self.y = None;
            }
        });
    }

    /// The curve of a one-variable grid.
    fn curve(&mut self, ui: &mut egui::Ui, live: &Live, grid: &DesignGrid, height: f32) {
        let space = grid.space();
        let axis = space.axes[0];
        let v = axis.variable;
        let points: Vec<[f64; 2]> = grid
            .points()
            .filter_map(|(x, p)| {
                let p = p?;
                p.objective
                    .is_finite()
                    .then(|| [coordinate(v, x[0]), p.objective])
            })
            .collect();
        // Half a grid step either side of each feasible design: runs of them join into bands.
        let xs: Vec<f64> = axis.values().iter().map(|&x| coordinate(v, x)).collect();
        let half = 0.5 * (xs.get(1).copied().unwrap_or(1.0) - xs[0]);
        // Each run of feasible designs one band (bands side by side would show their seams).
        let mut feasible: Vec<(f64, f64)> = Vec::new();
        let mut last_feasible = false;
        for ((_, p), &x) in grid.points().zip(&xs) {
            let ok = p.is_some_and(|p| p.feasible);
            match (ok, last_feasible, feasible.last_mut()) {
                (true, true, Some(band)) => band.1 = x + half,
                (true, _, _) => feasible.push((x - half, x + half)),
                _ => {}
            }
            last_feasible = ok;
        }
        let now = value_in(v, live.scenario()).map(|x| coordinate(v, x));
        let best = grid
            .best()
            .map(|b| [coordinate(v, b.values[0]), b.objective]);
        let mut plot = grid_plot(ui, "advisor_curve", height)
            .x_axis_label(variable_label(v))
            .y_axis_label(plot_size::y_label(
                criterion_label(&space.objective, live),
                &short_label(&space.objective, live),
                height,
            ))
            .y_axis_formatter(|m, _| compact(m.value));
        if v.geometric() {
            plot = plot_size::decades_x(plot)
                .x_axis_formatter(|m, _| super::quantity::power_of_ten(m.value));
        }
        let ink = ui.visuals().strong_text_color();
        let mut pointer = None;
        let shown = plot.show(ui, |plot| {
            for (lo, hi) in &feasible {
                plot.span(
                    Span::new("feasible", *lo..=*hi)
                        .fill(Color32::from_rgba_unmultiplied(80, 170, 90, 40)),
                );
            }
            plot.line(Line::new(space.objective.name(), points.clone()).color(ink));
            if let Some(x) = now {
                plot.vline(VLine::new("as set", x));
            }
            if let Some(b) = best {
                plot.points(
                    Points::new("best on the grid", vec![b])
                        .shape(MarkerShape::Asterisk)
                        .radius(8.0)
                        .color(Color32::from_rgb(200, 60, 40)),
                );
            }
            pointer = pointer_over(plot);
        });
        self.hovered = pointer.and_then(|p| {
            xs.iter()
                .enumerate()
                .min_by(|a, b| (a.1 - p.x).abs().total_cmp(&(b.1 - p.x).abs()))
                .map(|(i, _)| i)
        });
        self.click(&shown.response, grid, live);
        super::widget_rects::note(ui, "advisor chart", &shown.response);
        ui.weak("shaded: feasible (every limit kept) · star: best on the grid · red line: as set");
    }

    /// The map of a two-variable grid.
    fn map(&mut self, ui: &mut egui::Ui, live: &Live, grid: &DesignGrid, height: f32) {
        let space = grid.space();
        let (ax, ay) = (space.axes[0], space.axes[1]);
        let (cx, cy) = (
            |x: f64| coordinate(ax.variable, x),
            |y: f64| coordinate(ay.variable, y),
        );
        let (xs, ys): (Vec<f64>, Vec<f64>) = (
            ax.values().iter().map(|&x| cx(x)).collect(),
            ay.values().iter().map(|&y| cy(y)).collect(),
        );
        let step = |v: &[f64]| v.get(1).copied().unwrap_or(1.0) - v[0];
        let (hx, hy) = (0.5 * step(&xs), 0.5 * step(&ys));
        let finite = grid
            .points()
            .filter_map(|(_, p)| p.map(|p| p.objective))
            .filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        let now = value_in(ax.variable, live.scenario())
            .zip(value_in(ay.variable, live.scenario()))
            .map(|(x, y)| [cx(x), cy(y)]);
        let best = grid.best().map(|b| [cx(b.values[0]), cy(b.values[1])]);
        let mut plot = grid_plot(ui, "advisor_map", height)
            .x_axis_label(variable_label(ax.variable))
            .y_axis_label(variable_label(ay.variable));
        if ax.variable.geometric() {
            plot = plot.x_axis_formatter(|m, _| super::quantity::power_of_ten(m.value));
        }
        if ay.variable.geometric() {
            plot = plot.y_axis_formatter(|m, _| super::quantity::power_of_ten(m.value));
        }
        let (columns, _) = grid.shape();
        let cells: Vec<(usize, [f64; 2], Option<&DesignPoint>)> = grid
            .points()
            .enumerate()
            .map(|(i, (_, p))| (i, [xs[i % columns], ys[i / columns]], p))
            .collect();
        let mut pointer = None;
        let shown = plot.show(ui, |plot| {
            for &(_, [x, y], p) in &cells {
                let Some(p) = p else { continue };
                let corners = vec![
                    [x - hx, y - hy],
                    [x + hx, y - hy],
                    [x + hx, y + hy],
                    [x - hx, y + hy],
                ];
                let fill = if p.objective.is_finite() && hi > lo {
                    ramp((p.objective - lo) / (hi - lo))
                } else {
                    Color32::GRAY
                };
                plot.polygon(
                    Polygon::new("design", corners)
                        .fill_color(fill)
                        .stroke(Stroke::NONE)
                        .allow_hover(false),
                );
                if !p.feasible {
                    // Hatched: two strokes across the cell.
                    for k in [-0.5, 0.5] {
                        let line = vec![
                            [x - hx, y + k * hy - hy * 0.5],
                            [x + hx, y + k * hy + hy * 0.5],
                        ];
                        plot.line(
                            Line::new("a limit broken", line)
                                .color(Color32::from_rgb(150, 30, 30))
                                .width(1.0)
                                .allow_hover(false),
                        );
                    }
                }
            }
            if let Some(n) = now {
                plot.points(
                    Points::new("as set", vec![n])
                        .shape(MarkerShape::Circle)
                        .filled(false)
                        .radius(7.0)
                        .color(Color32::WHITE),
                );
            }
            if let Some(b) = best {
                plot.points(
                    Points::new("best on the grid", vec![b])
                        .shape(MarkerShape::Asterisk)
                        .radius(9.0)
                        .color(Color32::from_rgb(230, 70, 40)),
                );
            }
            pointer = pointer_over(plot);
        });
        self.hovered = pointer.and_then(|p: PlotPoint| {
            cells
                .iter()
                .find(|(_, [x, y], _)| (p.x - x).abs() <= hx && (p.y - y).abs() <= hy)
                .map(|c| c.0)
        });
        self.click(&shown.response, grid, live);
        super::widget_rects::note(ui, "advisor chart", &shown.response);
        ui.weak("dark: least objective · hatched: a limit broken · star: best on the grid · circle: as set");
    }

    /// A click on the chart applies the design under the pointer.
    fn click(&mut self, response: &egui::Response, grid: &DesignGrid, live: &Live) {
        if response.clicked()
            && let Some(i) = self.hovered
            && let Some((values, _)) = grid.points().nth(i)
        {
            self.request = Some(apply_design(live.scenario(), &grid.space().axes, values));
        }
    }

    /// The tornado chart of the best design's sensitivity.
    fn tornado(ui: &mut egui::Ui, sensitivity: &Sensitivity, height: f32) {
        let reference = sensitivity.reference.objective;
        let change = |p: &DesignPoint| {
            let c = 100.0 * (p.objective / reference - 1.0);
            if c.is_finite() { c } else { 0.0 }
        };
        // The inputs that swing it most (the rows come sorted so), as many as have a text line
        // each in `height`: names drawn closer would overlap.
        let fit = |h: f32| {
            ((h - TORNADO_AXIS_HEIGHT) / TORNADO_ROW_HEIGHT)
                .floor()
                .max(1.0) as usize
        };
        // Rows left out leave a line below the chart to say so.
        let height = if fit(height) < sensitivity.rows.len() {
            height - TORNADO_ROW_HEIGHT
        } else {
            height
        };
        let rows = &sensitivity.rows[..sensitivity.rows.len().min(fit(height))];
        let n = rows.len();
        let extent = rows
            .iter()
            .flat_map(|r| r.at.iter().map(change))
            .fold(1.0f64, |m, c| m.max(c.abs()));
        // Up: the objective grows (red); down: it falls (blue).
        let colour = |c: f64| {
            if c > 0.0 {
                Color32::from_rgb(200, 90, 70)
            } else {
                Color32::from_rgb(70, 120, 190)
            }
        };
        let bars: Vec<Bar> = rows
            .iter()
            .enumerate()
            .flat_map(|(i, r)| {
                let y = (n - 1 - i) as f64;
                r.at.iter().zip(&r.ends).map(move |(p, end)| {
                    let c = change(p);
                    Bar::new(y, c)
                        .name(format!("{}: {end}, {c:+.1} %", r.input))
                        .width(0.6)
                        .fill(colour(c))
                        .stroke(Stroke::NONE)
                        .horizontal()
                })
            })
            .collect();
        // Each input named at the chart's left, clear of the bars.
        let left = -1.1 * extent;
        let labels: Vec<(PlotPoint, String)> = rows
            .iter()
            .enumerate()
            .map(|(i, r)| (PlotPoint::new(left, (n - 1 - i) as f64), r.input.clone()))
            .collect();
        let ink = ui.visuals().text_color();
        Plot::new("advisor_tornado")
            .width(plot_size::width(ui))
            .height(height)
            .x_axis_label("change of the objective [%] at each end of each input")
            // No numbers under the inputs' names, left of the bars.
            .x_axis_formatter(move |m, _| {
                if m.value < -1.05 * extent {
                    String::new()
                } else {
                    format!("{:+}", m.value)
                }
            })
            .show_axes([true, false])
            .include_x(-2.6 * extent)
            .include_x(1.1 * extent)
            .allow_scroll(false)
            .allow_drag(false)
            .show(ui, |plot| {
                plot.bar_chart(BarChart::new("sensitivity", bars));
                for (at, label) in labels {
                    plot.text(
                        Text::new("input", at, egui::RichText::new(label).small().color(ink))
                            .anchor(egui::Align2::RIGHT_CENTER),
                    );
                }
            });
        if n < sensitivity.rows.len() {
            ui.weak(format!(
                "the {n} inputs that move it most of {}; a taller window shows them all",
                sensitivity.rows.len()
            ));
        }
    }
}

impl View for AdvisorView {
    fn key(&self) -> &'static str {
        "advisor"
    }

    fn name(&self) -> &'static str {
        "Design advisor"
    }

    /// Restarts the grid for the choices and the scenario, then judges designs within the
    /// frame's budget.
    fn advance(&mut self, live: &Live, work: Work<'_>) {
        let s = live.scenario();
        if let (Some(criterion), None) = (self.limit.0.criterion(), self.limit.1) {
            self.limit.1 = Some(self.value_as_set(s, criterion));
        }
        let space = self.space_for(s);
        if self.grid.as_ref().map(DesignGrid::space) != Some(&space) {
            self.problem = space.validate(s.beam.length).err().map(|e| e.to_string());
            self.grid = self.problem.is_none().then(|| DesignGrid::new(space));
            self.tornado = None;
        }
        if let Some(grid) = &mut self.grid {
            grid.advance(s, work);
        }
    }

    fn animating(&self) -> bool {
        self.grid.as_ref().is_some_and(|g| !g.done())
    }

    fn take_request(&mut self) -> Option<Scenario> {
        self.request.take()
    }

    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, _frame: &ViewFrame) {
        self.pickers(ui, live);
        if let Some(p) = &self.problem {
            ui.colored_label(ui.visuals().error_fg_color, p);
            return;
        }
        let Some(grid) = self.grid.take() else {
            ui.label("computing…");
            return;
        };
        let space = grid.space().clone();
        ui.horizontal_wrapped(|ui| {
            if !grid.done() {
                ui.label(format!("judging designs… {:.0} %", 100.0 * grid.progress()));
            }
            match grid.best() {
                Some(best) => {
                    ui.label(format!(
                        "Best on the grid: {} ({})",
                        design_text(&space.axes, &best.values),
                        verdict_text(&space, best)
                    ));
                    if ui
                        .button("Apply it")
                        .on_hover_text("Set the scenario to this design")
                        .clicked()
                    {
                        self.request =
                            Some(apply_design(live.scenario(), &space.axes, &best.values));
                    }
                    if grid.done()
                        && ui
                            .button("How sure?")
                            .on_hover_text(
                                "How the objective moves when the suspension, tyres, mass, beam \
                                 damping, road band, speed and damping model move (a tornado)",
                            )
                            .clicked()
                    {
                        let result = sensitivity(live.scenario(), &space, &best.values);
                        self.tornado = Some((best.values.clone(), result));
                    }
                }
                None if grid.done() => {
                    ui.label("No design on the grid keeps the limit.");
                }
                None => {}
            }
        });
        // The tornado is of the best design; a new best drops it.
        if self
            .tornado
            .as_ref()
            .is_some_and(|(v, _)| grid.best().is_none_or(|b| &b.values != v))
        {
            self.tornado = None;
        }
        let full = plot_size::remaining_height(ui, 80.0) - 44.0;
        // The tornado at least a text line a row (its inputs' names must not overlap), taken
        // from the chart down to the chart's own least height.
        let (chart_height, tornado_height) = match &self.tornado {
            Some((_, t)) => {
                let rows = TORNADO_ROW_HEIGHT * t.rows.len() as f32 + TORNADO_AXIS_HEIGHT;
                let tornado = (0.4 * full).max(rows).min(full - MIN_CHART_HEIGHT);
                (full - tornado, tornado)
            }
            None => (full, 0.0),
        };
        if space.axes.len() == 1 {
            self.curve(ui, live, &grid, chart_height);
        } else {
            self.map(ui, live, &grid, chart_height);
        }
        let hovered = self.hovered.and_then(|i| grid.points().nth(i));
        match hovered {
            Some((values, Some(p))) => {
                ui.label(format!(
                    "{}: {} — click to apply",
                    design_text(&space.axes, values),
                    verdict_text(&space, p)
                ));
            }
            _ => {
                ui.weak("Hover a design to read its objective and margins; click to apply it.");
            }
        }
        if let Some((_, t)) = &self.tornado {
            Self::tornado(ui, t, tornado_height.max(60.0));
        }
        self.grid = Some(grid);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rounded up to three significant figures, so the design as set keeps the limit.
    #[test]
    fn the_first_limit_is_the_value_as_set_rounded_up() {
        for (value, limit) in [(593.2, 594.0), (0.012_345, 0.0124), (1000.0, 1000.0)] {
            let got = no_worse_than_now(value);
            assert!((got / limit - 1.0).abs() < 1e-12, "{value} -> {got}");
            assert!(got >= value);
        }
        assert_eq!(no_worse_than_now(0.0), 0.0);
    }
}
