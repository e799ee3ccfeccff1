//! What the design chart and the speed chart share: a [`Sweep`] of RMS at #1, #2, #3 drawn
//! against its parameter, with the quantity picker, the progress of the sweep, a line at the
//! current value and the current exact values as points.

use egui_plot::{Legend, Line, Plot, Points, VLine};

use super::draw::POINT_COLOURS;
use super::live::Live;
use super::quantity::{Quantity, power_of_ten};
use super::sweep::Sweep;

/// How a sweep chart names and places its parameter.
pub struct SweepAxis {
    /// egui id of the plot.
    pub id: &'static str,
    /// Text before the quantity picker.
    pub title: &'static str,
    /// x-axis label, with unit.
    pub label: &'static str,
    /// Legend name of the line at the current value.
    pub now: &'static str,
    /// Whether the parameter is drawn on a log scale (its x is `log10` of the value).
    pub log: bool,
}

impl SweepAxis {
    fn x(&self, value: f64) -> f64 {
        if self.log { value.log10() } else { value }
    }
}

/// Shows `sweep` against its parameter, whose current value is `now`.
pub fn sweep_chart_ui(
    ui: &mut egui::Ui,
    axis: &SweepAxis,
    sweep: &Sweep,
    quantity: &mut Quantity,
    live: &Live,
    now: f64,
    height: f32,
) {
    ui.horizontal(|ui| {
        ui.label(axis.title);
        quantity.ui(ui);
        if !sweep.done() {
            ui.label(format!("computing… {:.0} %", 100.0 * sweep.progress()));
        }
    });
    let q = *quantity;
    let mut plot = Plot::new(axis.id)
        .height((height - 30.0).max(80.0))
        .legend(Legend::default())
        .x_axis_label(axis.label)
        .y_axis_label(q.label())
        .include_y(0.0)
        .allow_scroll(false);
    if axis.log {
        plot = plot.x_axis_formatter(|m, _| power_of_ten(m.value));
    }
    plot.show(ui, |plot| {
        for i in 0..3 {
            let pts: Vec<[f64; 2]> = sweep
                .xs
                .iter()
                .zip(&sweep.rows)
                .filter_map(|(&x, r)| r.map(|r| [axis.x(x), q.scale() * r[i][q.index()]]))
                .collect();
            plot.line(Line::new(["#1", "#2", "#3"][i], pts).color(POINT_COLOURS[i]));
        }
        plot.vline(VLine::new(axis.now, axis.x(now)));
        let here: Vec<[f64; 2]> = live
            .report
            .points
            .iter()
            .take(3)
            .map(|p| [axis.x(now), q.scale() * [p.disp, p.vel, p.acc][q.index()]])
            .collect();
        plot.points(Points::new("now", here).radius(4.0));
    });
}
