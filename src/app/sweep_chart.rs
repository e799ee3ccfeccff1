//! What the design chart and the speed chart share: a [`StudySweep`] of the RMS of a quantity
//! (at each observation point, or of each brace or tyre force) drawn against the swept value,
//! with the quantity picker, the progress of the sweep, a line at the value as set, the exact
//! values as set as dots on the curves, values on hover, and a pin that keeps the curves of
//! one scenario beside the next one's.

use egui::Color32;
use egui_plot::{Legend, Line, LineStyle, MarkerShape, Plot, Points, VLine};

use crate::physics::{Location, Quantity, Scenario, three_digits};

use super::draw::point_colour;
use super::live::Live;
use super::pin::scenario_summary;
use super::plot_size;
use super::pointer_readout;
use super::quantity::{display_unit, point_quantities, power_of_ten, rms_label, select_menu};
use super::sweep::{StudySweep, Work};
use super::sweep_worker::RowRms;
use super::view::{View, ViewFrame};

/// How a sweep chart is named and what its current value is.
#[derive(Clone, Copy, Debug)]
pub struct SweepChartSpec {
    /// Key in a link (`tab=<key>`).
    pub key: &'static str,
    /// Tab label.
    pub name: &'static str,
    /// egui id of the plot.
    pub id: &'static str,
    /// Text before the quantity picker, for the scenario shown.
    pub title: fn(&Scenario) -> String,
    /// The swept value's axis label, for the scenario shown.
    pub axis: fn(&Scenario) -> String,
    /// A swept value as text with its unit (the hover label, the legend of the line).
    pub value_text: fn(f64) -> String,
    /// The swept value of a scenario (where the line goes).
    pub value: fn(&Scenario) -> f64,
}

/// One curve of the chart: a quantity's RMS at one location.
struct Series {
    name: String,
    location: Location,
    colour: Color32,
}

/// Curves kept for comparison.
#[derive(Debug)]
struct Pinned {
    /// The scenario they were computed for, in a few words.
    what: String,
    rows: Vec<(f64, Option<RowRms>)>,
}

/// A chart of a sweep.
#[derive(Debug)]
pub struct SweepChart {
    spec: SweepChartSpec,
    sweep: StudySweep,
    quantity: Quantity,
    pinned: Option<Pinned>,
}

/// What a sweep chart can show: the points' quantities, then the brace and tyre forces.
fn chart_quantities() -> impl Iterator<Item = Quantity> {
    point_quantities().chain([Quantity::BraceForce, Quantity::TyreForce])
}

impl SweepChart {
    /// The chart `spec` of `sweep`, showing displacements first.
    pub fn new(spec: SweepChartSpec, sweep: StudySweep) -> Self {
        Self {
            spec,
            sweep,
            quantity: Quantity::Displacement,
            pinned: None,
        }
    }

    /// The sweep drawn.
    pub fn sweep(&self) -> &StudySweep {
        &self.sweep
    }

    /// x of a swept value on the chart (`log10` of it on a log axis).
    fn x(&self, value: f64) -> f64 {
        if self.sweep.study().log_axis() {
            value.log10()
        } else {
            value
        }
    }

    /// The swept value at chart position `x`.
    fn value_at(&self, x: f64) -> f64 {
        if self.sweep.study().log_axis() {
            10f64.powf(x)
        } else {
            x
        }
    }

    /// The curves of `q` for the scenario `live` shows: one per observation point, or one
    /// per brace or tyre.
    fn series(live: &Live, q: Quantity) -> Vec<Series> {
        if q.at_point() {
            live.model()
                .points
                .iter()
                .enumerate()
                .map(|(i, p)| Series {
                    name: p.name.clone(),
                    location: Location::Point(i),
                    colour: point_colour(i),
                })
                .collect()
        } else {
            live.report()
                .channels
                .iter()
                .filter(|c| c.quantity == q)
                .enumerate()
                .map(|(i, c)| Series {
                    name: c.label.clone(),
                    location: c.location,
                    colour: point_colour(i),
                })
                .collect()
        }
    }

    /// The points of one curve of `rows`, in the unit shown.
    fn curve<'r>(
        &self,
        rows: impl Iterator<Item = (f64, Option<&'r RowRms>)>,
        q: Quantity,
        at: Location,
    ) -> Vec<[f64; 2]> {
        let scale = q.display().0;
        rows.filter_map(|(x, r)| Some([self.x(x), scale * r?.rms(q, at)?]))
            .collect()
    }

    /// Pins the curves shown (all quantities of every row) for `scenario`.
    fn pin(&mut self, scenario: &Scenario) {
        self.pinned = Some(Pinned {
            what: scenario_summary(scenario),
            rows: self.sweep.rows().map(|(x, r)| (x, r.cloned())).collect(),
        });
    }
}

impl View for SweepChart {
    fn key(&self) -> &'static str {
        self.spec.key
    }

    fn name(&self) -> &'static str {
        self.spec.name
    }

    /// Takes or computes more of the sweep (every frame the chart is shown).
    fn advance(&mut self, live: &Live, work: Work<'_>) {
        self.sweep.advance(live, work);
    }

    fn unpin(&mut self) {
        self.pinned = None;
    }

    fn quantity(&self) -> Option<Quantity> {
        Some(self.quantity)
    }

    fn set_quantity(&mut self, quantity: Quantity) {
        if chart_quantities().any(|q| q == quantity) {
            self.quantity = quantity;
        }
    }

    fn sweep(&self) -> Option<&StudySweep> {
        Some(&self.sweep)
    }

    /// Whether the sweep has rows left to compute.
    fn animating(&self) -> bool {
        !self.sweep.done()
    }

    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, _frame: &ViewFrame) {
        let scenario = live.scenario();
        ui.horizontal_wrapped(|ui| {
            let title = ui.label((self.spec.title)(scenario));
            select_menu(ui, self.spec.id, &mut self.quantity, chart_quantities())
                .labelled_by(title.id);
            if self.pinned.is_some() {
                if ui
                    .button("Unpin curves")
                    .on_hover_text("Drop the pinned curves")
                    .clicked()
                {
                    self.pinned = None;
                }
            } else if ui
                .add_enabled(self.sweep.done(), egui::Button::new("Pin curves"))
                .on_hover_text(
                    "Keep these curves (dashed) while you change a setting, to compare the \
                     next scenario's with them",
                )
                .clicked()
            {
                self.pin(scenario);
            }
            if !self.sweep.done() {
                ui.label(format!("computing… {:.0} %", 100.0 * self.sweep.progress()));
            }
        });
        let q = self.quantity;
        let value = (self.spec.value)(scenario);
        let now = self.x(value);
        let series = Self::series(live, q);
        let unit = display_unit(q);
        let this = &*self;
        // The curves, then the pinned ones (dashed), in plot coordinates.
        let curves: Vec<Vec<[f64; 2]>> = series
            .iter()
            .map(|s| this.curve(this.sweep.rows(), q, s.location))
            .collect();
        let pinned_curves: Vec<Vec<[f64; 2]>> = this.pinned.as_ref().map_or_else(Vec::new, |p| {
            series
                .iter()
                .map(|s| {
                    let rows = p.rows.iter().map(|(x, r)| (*x, r.as_ref()));
                    this.curve(rows, q, s.location)
                })
                .collect()
        });
        let height = plot_size::remaining_height(ui, 80.0);
        let plot = plot_size::one_two_five_y(Plot::new(self.spec.id))
            .width(plot_size::width(ui))
            .height(height);
        // The curves, the pinned ones, the line and the dots as set.
        let entries = series.len() * (1 + usize::from(self.pinned.is_some())) + 2;
        // In the corner the curves leave emptiest, see-through where it must cover some.
        let all: Vec<&[[f64; 2]]> = curves
            .iter()
            .chain(&pinned_curves)
            .map(Vec::as_slice)
            .collect();
        let legend = Legend::default()
            .position(pointer_readout::emptiest_corner(&all, Some(0.0)))
            .background_alpha(0.55);
        let mut plot = plot_size::legend_if_it_fits(plot, legend, height, entries)
            .x_axis_label((self.spec.axis)(scenario))
            .y_axis_label(plot_size::y_label(
                rms_label(q),
                &format!("[{}]", display_unit(q)),
                height,
            ))
            .include_y(0.0)
            .allow_scroll(false)
            // The readout below names the value; egui_plot's own label would repeat it.
            .show_x(false)
            .show_y(false)
            .label_formatter(|_| None);
        if self.sweep.study().log_axis() {
            plot = plot_size::decades_x(plot).x_axis_formatter(|m, _| power_of_ten(m.value));
        }
        let ink = ui.visuals().strong_text_color();
        let shown = plot.show(ui, |plot| {
            for (s, pts) in series.iter().zip(&curves) {
                plot.line(Line::new(&s.name, pts.clone()).color(s.colour));
            }
            if let Some(pinned) = &this.pinned {
                for (s, pts) in series.iter().zip(&pinned_curves) {
                    plot.line(
                        Line::new(format!("{}, pinned: {}", s.name, pinned.what), pts.clone())
                            .color(s.colour.gamma_multiply(0.6))
                            .style(LineStyle::dashed_loose()),
                    );
                }
            }
            plot.vline(VLine::new(
                format!("as set: {}", (this.spec.value_text)(value)),
                now,
            ));
            let scale = q.display().0;
            let here: Vec<[f64; 2]> = series
                .iter()
                .filter_map(|s| live.report().rms(q, s.location))
                .map(|rms| [now, scale * rms])
                .collect();
            // Hollow diamonds in the text colour: no point's colour (the default blue was #2's).
            plot.points(
                Points::new("exact RMS as set", here)
                    .radius(5.0)
                    .shape(MarkerShape::Diamond)
                    .filled(false)
                    .color(ink),
            );
            let readout: Vec<pointer_readout::Curve<'_>> = series
                .iter()
                .zip(&curves)
                .map(|(s, pts)| pointer_readout::Curve {
                    name: &s.name,
                    colour: s.colour,
                    points: pts,
                })
                .collect();
            pointer_readout::show(
                plot,
                &readout,
                |x, y| {
                    format!(
                        "RMS {} {unit} at {}",
                        three_digits(y),
                        (this.spec.value_text)(this.value_at(x))
                    )
                },
                ink,
            );
        });
        // Where the browser test touches the chart.
        super::widget_rects::note(ui, "sweep chart", &shown.response);
    }
}
