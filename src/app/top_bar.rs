//! The top bar: the title, the Lessons and Present menus, and either the frame-time toggle and
//! the tagline (beside the panels) or the switches of the panels' windows (a narrow window).

use super::{BeamrideApp, layout, lessons, presentation, widget_rects};

impl BeamrideApp {
    fn lessons_menu_ui(&mut self, ui: &mut egui::Ui) {
        let mut chosen = None;
        ui.menu_button("Lessons", |ui| {
            for (i, lesson) in lessons::LESSONS.iter().enumerate() {
                if ui.button(lesson.title).on_hover_text(lesson.text).clicked() {
                    chosen = Some(i);
                    ui.close();
                }
            }
        })
        .response
        .on_hover_text("Set the app up to show one effect, with a note on what to watch");
        if let Some(i) = chosen {
            self.open_lesson(i);
        }
    }

    pub(super) fn top_bar_ui(&mut self, ui: &mut egui::Ui, narrow: bool) {
        if narrow {
            // A phone: the menus and the panels' switches, wrapped; no subtitle or timings.
            ui.horizontal_wrapped(|ui| {
                ui.heading("beamride");
                self.lessons_menu_ui(ui);
                presentation::menu_button(ui, &mut self.state.presentation);
                // Where the two windows would lie one over the other, opening one closes the
                // other.
                let one_at_a_time =
                    !layout::narrow_windows_side_by_side(ui.ctx().content_rect().width());
                let (controls, readouts) = (&mut self.show_controls, &mut self.show_readouts);
                window_switch_ui(ui, "Controls", controls, readouts, one_at_a_time);
                window_switch_ui(ui, "Readouts", readouts, controls, one_at_a_time);
            });
        } else {
            let t = &self.timer;
            let timings = format!(
                "frame {:.2} ms median, {:.2} mean (worst {:.2} of the last {}; simulation \
                 {:.2} ms, {} steps)",
                1e3 * t.median(),
                1e3 * t.mean(),
                1e3 * t.worst(),
                t.frames(),
                1e3 * t.simulation(),
                self.live.last_steps()
            );
            // The timings first, so the subtitle is what is cut short when room runs out.
            let mut show_timings = self.show_timings;
            egui::containers::Sides::new()
                .shrink_left()
                .truncate()
                .show(
                    ui,
                    |ui| {
                        ui.heading("beamride");
                        self.lessons_menu_ui(ui);
                        presentation::menu_button(ui, &mut self.state.presentation);
                        ui.label(
                            "a beam-shaped package on two braces on a truck, over an ISO 8608 road",
                        );
                    },
                    |ui| {
                        ui.checkbox(&mut show_timings, "frame time").on_hover_text(
                            "Show the time of the app's own work per frame: simulation \
                                 steps, charts and building the UI (smoothed; worst of the last \
                                 second)",
                        );
                        if show_timings {
                            ui.label(timings);
                        }
                    },
                );
            self.show_timings = show_timings;
        }
    }
}

/// The top bar's switch `label` of a panel's window, `open`; with `one_at_a_time`, opening it
/// closes the `other`.
fn window_switch_ui(
    ui: &mut egui::Ui,
    label: &'static str,
    open: &mut bool,
    other: &mut bool,
    one_at_a_time: bool,
) {
    let response = ui.toggle_value(open, label);
    widget_rects::note(ui, label, &response);
    if response.clicked() && *open && one_at_a_time {
        *other = false;
    }
}
