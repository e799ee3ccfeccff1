//! The modes view: each undamped natural mode of the whole system, animated.

use egui::{Color32, Sense, vec2};

use super::draw::{self, Pose};
use super::live::Live;
use super::view::{View, ViewFrame};

/// Drawn size of a mode's largest vertical motion, m.
const MODE_AMPLITUDE: f64 = 0.25;
/// Animation frequency of every mode, Hz (the real ones are far too fast to watch).
const SHOWN_FREQUENCY: f64 = 0.7;

/// The modes view.
#[derive(Debug, Default)]
pub struct ModesView {
    mode: usize,
    shape: Vec<f64>,
}

impl View for ModesView {
    fn key(&self) -> &'static str {
        "modes"
    }

    fn name(&self) -> &'static str {
        "Mode shapes"
    }

    /// Whether it moves: always (the mode is animated).
    fn animating(&self) -> bool {
        true
    }

    /// Shows the selected mode at the frame's animation time.
    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, frame: &ViewFrame) {
        let time = frame.animation_time;
        let modes = live.modes();
        let freqs = modes.frequencies_hz();
        let n = freqs.len();
        if n == 0 {
            ui.label("no modes");
            return;
        }
        self.mode = self.mode.min(n - 1);
        // The unknown that moves most, named in the label (a mode picked in this frame is named
        // from the next one on; the view animates anyway).
        let dofs = &live.model().structure.dofs;
        let largest = largest_translation(modes.shapes.column(self.mode).as_slice(), dofs)
            .0
            .and_then(|i| dofs.names().into_iter().nth(i))
            .unwrap_or_default();
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("mode");
            egui::ComboBox::from_id_salt("mode_select")
                .selected_text(format!("{}: {:.2} Hz", self.mode + 1, freqs[self.mode]))
                .show_ui(ui, |ui| {
                    for (k, f) in freqs.iter().enumerate() {
                        ui.selectable_value(&mut self.mode, k, format!("{}: {f:.3} Hz", k + 1));
                    }
                })
                .response
                .labelled_by(label.id);
            if ui.button("previous").clicked() {
                self.mode = self.mode.saturating_sub(1);
            }
            if ui.button("next").clicked() {
                self.mode = (self.mode + 1).min(n - 1);
            }
            ui.label(format!(
                "undamped, animated at {SHOWN_FREQUENCY} Hz instead of {:.2} Hz; largest motion \
                 ({largest}) drawn {:.0} cm",
                freqs[self.mode],
                100.0 * MODE_AMPLITUDE
            ))
            .on_hover_text(
                "In brackets the unknown that moves most: w (beam deflection at a node), yv \
                 (body bounce), y1, y2, … (the axles, front first)",
            );
        });
        let col = modes.shapes.column(self.mode);
        // Scale by the largest translation (beam deflections, bounce, axles; not rotations).
        let biggest = largest_translation(col.as_slice(), dofs).1.max(1e-300);
        let phase = (2.0 * std::f64::consts::PI * SHOWN_FREQUENCY * time).sin();
        let factor = MODE_AMPLITUDE * phase / biggest;
        self.shape.clear();
        self.shape.extend(col.iter().map(|v| v * factor));

        let size = vec2(
            ui.available_width(),
            super::plot_size::remaining_height(ui, 80.0),
        );
        let (response, painter) = ui.allocate_painter(size, Sense::hover());
        let rect = response.rect;
        painter.rect_filled(rect, 0.0, Color32::from_rgb(240, 242, 246));
        let window = super::draw_vehicle::world_of(live.model());
        let screen_from_world = draw::screen_from_world(rect, window);
        let to = |x: f64, y: f64| screen_from_world.transform_pos(draw::world(x, y));
        // The ground across the whole window (wider than the vehicle's, as it is fitted).
        let margin = window[1] - window[0];
        painter.line_segment(
            [to(window[0] - margin, 0.0), to(window[1] + margin, 0.0)],
            egui::Stroke::new(2.0, Color32::from_gray(90)),
        );
        let pose = Pose::at_rest(&self.shape);
        let mut labels = draw::Labels::default();
        super::draw_vehicle::vehicle(
            &painter,
            &screen_from_world,
            live.model(),
            &pose,
            &draw::Look::uniform(1.0),
            &mut labels,
        );
        labels.paint(&painter, rect);
    }
}

/// The translation (beam deflection, body bounce, axle; not a rotation) of `shape` largest in
/// size, and that size.
fn largest_translation(shape: &[f64], dofs: &crate::physics::Dofs) -> (Option<usize>, f64) {
    let translation = |i: usize| {
        (i < dofs.beam && i.is_multiple_of(2))
            || dofs.body_ids().any(|b| dofs.body(b).bounce == i)
            || dofs.axle_dofs().any(|a| a == i)
    };
    (0..shape.len())
        .filter(|&i| translation(i))
        .map(|i| (i, shape[i].abs()))
        .fold(
            (None, 0.0),
            |(k, m), (i, v)| {
                if v > m { (Some(i), v) } else { (k, m) }
            },
        )
}
