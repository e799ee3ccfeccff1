//! Time histories: the road under each axle's tyre and the deflection at each observation point.

use egui_plot::{Legend, Line, Plot};

use super::draw::{axle_name, point_colour};
use super::live::Live;
use super::plot_size;
use super::view::{View, ViewFrame};

/// The time-history view.
#[derive(Debug, Default)]
pub struct TimePlot;

/// A history series in mm for the plot.
fn mm(series: impl Iterator<Item = (f64, f64)>) -> Vec<[f64; 2]> {
    series.map(|(t, v)| [t, 1e3 * v]).collect()
}

impl View for TimePlot {
    fn key(&self) -> &'static str {
        "time"
    }

    fn name(&self) -> &'static str {
        "Time histories"
    }

    /// Shows the plots, the frame's height tall in all.
    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, frame: &ViewFrame) {
        let h = live.history();
        let points = &live.model().points;
        let link = egui::Id::unique("time_axes");
        let each = (0.5 * frame.height - 6.0).max(60.0);
        let road = plot_size::one_two_five_x(plot_size::one_two_five_y(Plot::new("road_history")))
            .width(plot_size::width(ui))
            .height(each);
        plot_size::legend_if_it_fits(road, Legend::default(), each, h.axles())
            .link_axis(link, [true, false])
            .y_axis_label(plot_size::y_label("road [mm]".into(), "[mm]", each))
            .label_formatter(plot_size::hover_label(
                |t| format!("t = {t:.2} s"),
                |mm| format!("{mm:.2} mm"),
            ))
            .allow_scroll(false)
            .show(ui, |plot| {
                for i in 0..h.axles() {
                    let name = format!("road under {} tyre", axle_name(i, h.axles()));
                    plot.line(Line::new(name, mm(h.road(i))));
                }
            });
        let beam = plot_size::one_two_five_x(plot_size::one_two_five_y(Plot::new("beam_history")))
            .width(plot_size::width(ui))
            .height(each);
        plot_size::legend_if_it_fits(beam, Legend::default(), each, h.points())
            .link_axis(link, [true, false])
            .x_axis_label("t [s]")
            .y_axis_label(plot_size::y_label(
                "beam deflection [mm]".into(),
                "[mm]",
                each,
            ))
            .label_formatter(plot_size::hover_label(
                |t| format!("t = {t:.2} s"),
                |mm| format!("{mm:.3} mm"),
            ))
            .allow_scroll(false)
            .show(ui, |plot| {
                for (i, p) in points.iter().enumerate().take(h.points()) {
                    plot.line(Line::new(&p.name, mm(h.deflection(i))).color(point_colour(i)));
                }
            });
    }
}
