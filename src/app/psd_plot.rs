//! The response PSD at each observation point with the damped natural frequencies marked.

use egui_plot::{Legend, Line, LineStyle, Plot, VLine};

use super::draw::point_colour;
use super::live::Live;
use super::plot_size;
use super::pointer_readout;
use super::quantity::{PSD_QUANTITIES, Quantity, derivative_order, power_of_ten, psd_unit, select};
use super::view::{View, ViewFrame};
use crate::physics::three_digits;

/// The PSD view.
#[derive(Debug)]
pub struct PsdPlot {
    quantity: Quantity,
}

impl Default for PsdPlot {
    fn default() -> Self {
        Self {
            quantity: Quantity::Displacement,
        }
    }
}

impl View for PsdPlot {
    fn key(&self) -> &'static str {
        "psd"
    }

    fn name(&self) -> &'static str {
        "Response PSD"
    }

    fn quantity(&self) -> Option<Quantity> {
        Some(self.quantity)
    }

    fn set_quantity(&mut self, quantity: Quantity) {
        if PSD_QUANTITIES.contains(&quantity) {
            self.quantity = quantity;
        }
    }

    /// Shows the plot.
    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, _frame: &ViewFrame) {
        ui.horizontal_wrapped(|ui| {
            ui.label("PSD of the beam's");
            select(ui, &mut self.quantity, PSD_QUANTITIES);
            ui.label("(log-log; dashed: damped natural frequencies)");
        });
        let q = self.quantity;
        let psd = live.psd();
        let points = &live.model().points;
        let (f0, f1) = (
            psd.frequencies.first().copied().unwrap_or(0.1),
            psd.frequencies.last().copied().unwrap_or(100.0),
        );
        let height = plot_size::remaining_height(ui, 80.0);
        let ink = ui.visuals().strong_text_color();
        let curves: Vec<Vec<[f64; 2]>> = psd
            .deflection
            .iter()
            .map(|curve| {
                psd.frequencies
                    .iter()
                    .zip(curve)
                    .filter(|(_, s)| **s > 0.0)
                    .map(|(f, s)| {
                        let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
                        let v = s * w2.powi(derivative_order(q));
                        [f.log10(), v.log10()]
                    })
                    .collect()
            })
            .collect();
        let unit = psd_unit(q);
        let modes = live.damped().iter().any(|(f, _)| (f0..=f1).contains(f));
        let plot = plot_size::decades_x(Plot::new("psd"))
            .width(plot_size::width(ui))
            .height(height);
        let all: Vec<&[[f64; 2]]> = curves.iter().map(Vec::as_slice).collect();
        let legend = Legend::default().position(pointer_readout::emptiest_corner(&all, None));
        plot_size::legend_if_it_fits(plot, legend, height, points.len() + usize::from(modes))
            .x_axis_label("frequency [Hz]")
            .y_axis_label(plot_size::y_label(
                format!("log10 PSD [{unit}]"),
                &format!("log10 [{unit}]"),
                height,
            ))
            .x_axis_formatter(|m, _| power_of_ten(m.value))
            // The curves' values are read at the pointer (below); egui_plot's label names only the
            // natural frequencies' lines.
            .show_x(false)
            .show_y(false)
            .label_formatter(plot_size::hover_label(
                |log_f| format!("f = {} Hz", three_digits(10f64.powf(log_f))),
                |_| String::new(),
            ))
            .allow_scroll(false)
            .show(ui, |plot| {
                for (i, (pts, p)) in curves.iter().zip(points).enumerate() {
                    plot.line(Line::new(&p.name, pts.clone()).color(point_colour(i)));
                }
                let readout: Vec<pointer_readout::Curve<'_>> = curves
                    .iter()
                    .zip(points)
                    .enumerate()
                    .map(|(i, (pts, p))| pointer_readout::Curve {
                        name: &p.name,
                        colour: point_colour(i),
                        points: pts,
                    })
                    .collect();
                pointer_readout::show(
                    plot,
                    &readout,
                    |log_f, log_s| {
                        format!(
                            "{} {} at {} Hz",
                            three_digits(10f64.powf(log_s)),
                            psd_unit(q),
                            three_digits(10f64.powf(log_f))
                        )
                    },
                    ink,
                );
                // One name for all, so the legend has one entry for them (with an entry a mode
                // its list ran off a short plot); hovering a line gives its frequency.
                for (f, _) in live.damped() {
                    if (f0..=f1).contains(f) {
                        plot.vline(
                            VLine::new("natural frequencies", f.log10())
                                .style(LineStyle::dashed_loose())
                                .color(egui::Color32::from_gray(140))
                                .allow_hover(true),
                        );
                    }
                }
            });
    }
}
