//! What the design chart and the speed chart share: a [`StudySweep`] of the RMS at each
//! observation point drawn against the swept value, with the quantity picker, the progress of
//! the sweep, a line at the current value and the current exact values as points.

use egui_plot::{Legend, Line, Plot, Points, VLine};

use crate::physics::{Location, Scenario};

use super::draw::point_colour;
use super::live::Live;
use super::plot_size;
use super::quantity::{Quantity, point_quantities, power_of_ten, rms_label, select};
use super::sweep::{StudySweep, Work};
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
    /// Text before the quantity picker.
    pub title: &'static str,
    /// Legend name of the line at the current value.
    pub now: &'static str,
    /// The swept value of a scenario (where the line goes).
    pub value: fn(&Scenario) -> f64,
}

/// A chart of a sweep.
#[derive(Debug)]
pub struct SweepChart {
    spec: SweepChartSpec,
    sweep: StudySweep,
    quantity: Quantity,
}

impl SweepChart {
    /// The chart `spec` of `sweep`, showing displacements first.
    pub fn new(spec: SweepChartSpec, sweep: StudySweep) -> Self {
        Self {
            spec,
            sweep,
            quantity: Quantity::Displacement,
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

    fn sweep(&self) -> Option<&StudySweep> {
        Some(&self.sweep)
    }

    /// Whether the sweep has rows left to compute.
    fn animating(&self) -> bool {
        !self.sweep.done()
    }

    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, _frame: &ViewFrame) {
        let study = self.sweep.study();
        ui.horizontal_wrapped(|ui| {
            ui.label(self.spec.title);
            select(ui, &mut self.quantity, point_quantities());
            if !self.sweep.done() {
                ui.label(format!("computing… {:.0} %", 100.0 * self.sweep.progress()));
            }
        });
        let q = self.quantity;
        let scale = q.display().0;
        let now = self.x((self.spec.value)(live.scenario()));
        let points = &live.model().points;
        let mut plot = Plot::new(self.spec.id)
            .width(plot_size::width(ui))
            .height(plot_size::remaining_height(ui, 80.0))
            .legend(Legend::default())
            .x_axis_label(study.axis_label())
            .y_axis_label(rms_label(q))
            .y_grid_spacer(plot_size::one_two_five_grid())
            .include_y(0.0)
            .allow_scroll(false);
        if study.log_axis() {
            plot = plot.x_axis_formatter(|m, _| power_of_ten(m.value));
        }
        plot.show(ui, |plot| {
            for (i, p) in points.iter().enumerate() {
                let pts: Vec<[f64; 2]> = self
                    .sweep
                    .rows()
                    .filter_map(|(x, r)| {
                        let rms = r?.rms(q, Location::Point(i))?;
                        Some([self.x(x), scale * rms])
                    })
                    .collect();
                plot.line(Line::new(&p.name, pts).color(point_colour(i)));
            }
            plot.vline(VLine::new(self.spec.now, now));
            let here: Vec<[f64; 2]> = (0..points.len())
                .filter_map(|i| live.report().rms(q, Location::Point(i)))
                .map(|rms| [now, scale * rms])
                .collect();
            plot.points(Points::new("now", here).radius(4.0));
        });
    }
}
