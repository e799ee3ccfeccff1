//! The animated scene: the road scrolling under the truck, the truck bouncing and pitching, the
//! braces and the beam's exaggerated Hermite deflection, with warnings for contact loss and
//! slack braces.

use egui::{Color32, Sense, Shape, Stroke, vec2};

use super::draw::{self, Pose, WORLD};
use super::live::Live;
use super::state::Playback;

/// Road samples across the window.
const ROAD_SAMPLES: usize = 400;
/// Spacing of the distance marks on the road, m.
const MARK_SPACING: f64 = 5.0;

/// The scene view.
#[derive(Debug, Default)]
pub struct Scene;

impl Scene {
    /// Draws the scene into `ui`'s available space, `height` points tall.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &Live, playback: &Playback, height: f32) {
        let size = vec2(ui.available_width(), height);
        let (response, painter) = ui.allocate_painter(size, Sense::hover());
        let rect = response.rect;
        let screen_from_world = draw::screen_from_world(rect);
        let world_from_screen = screen_from_world.inverse();
        let ex = playback.exaggeration;
        painter.rect_filled(rect, 0.0, Color32::from_rgb(225, 236, 246));

        // The road: x in the window is measured from the body's centre of mass, which is at road
        // coordinate s_rear − p_rear (the rear axle's position ahead of it is negative).
        let sim = live.sim();
        let model = live.model();
        let rear_axle = model
            .structure
            .vehicle
            .axles()
            .last()
            .map_or(0.0, |a| a.position);
        let s_cm = sim.rear_position() - rear_axle;
        let road = live.road();
        let x_from = f64::from(world_from_screen.transform_pos(rect.left_top()).x);
        let x_to = f64::from(world_from_screen.transform_pos(rect.right_top()).x);
        let to = |x: f64, y: f64| screen_from_world.transform_pos(draw::world(x, y));
        let ground = WORLD[2] - 5.0;
        let mut mesh = egui::Mesh::default();
        let soil = Color32::from_rgb(150, 130, 105);
        let mut surface = Vec::with_capacity(ROAD_SAMPLES + 1);
        for i in 0..=ROAD_SAMPLES {
            let x = x_from + (x_to - x_from) * i as f64 / ROAD_SAMPLES as f64;
            let h = ex * road.point(s_cm + x).height;
            let top = to(x, h);
            surface.push(top);
            mesh.colored_vertex(top, soil);
            mesh.colored_vertex(to(x, ground), soil);
        }
        for i in 0..ROAD_SAMPLES as u32 {
            let k = 2 * i;
            mesh.add_triangle(k, k + 1, k + 2);
            mesh.add_triangle(k + 1, k + 3, k + 2);
        }
        painter.add(Shape::mesh(mesh));
        painter.add(Shape::line(
            surface,
            Stroke::new(2.5, Color32::from_gray(60)),
        ));
        // Distance marks every few metres, so the motion shows on a smooth road too.
        let first = ((s_cm + x_from) / MARK_SPACING).ceil() as i64;
        let last = ((s_cm + x_to) / MARK_SPACING).floor() as i64;
        for m in first..=last {
            let s = m as f64 * MARK_SPACING;
            let x = s - s_cm;
            let h = ex * road.point(s).height;
            painter.line_segment(
                [to(x, h - 0.05), to(x, h - 0.25)],
                Stroke::new(1.5, Color32::from_gray(245)),
            );
            painter.text(
                to(x, h - 0.3),
                egui::Align2::CENTER_TOP,
                format!("{s:.0} m"),
                egui::FontId::proportional(11.0),
                Color32::from_gray(245),
            );
        }
        if let Some(o) = road.obstacle() {
            let x = o.position + 0.5 * o.length - s_cm;
            if (x_from..=x_to).contains(&x) {
                painter.text(
                    to(x, ex * o.height.max(0.0) + 0.15),
                    egui::Align2::CENTER_BOTTOM,
                    if o.height >= 0.0 { "bump" } else { "pothole" },
                    egui::FontId::proportional(12.0),
                    Color32::from_rgb(120, 40, 0),
                );
            }
        }

        let pose = Pose {
            z: sim.displacement(),
            road_under: sim.road_under_tyres().iter().map(|r| r.height).collect(),
            tyre_off: live.tyre_off_road(),
            brace_slack: live.brace_slack(),
        };
        draw::vehicle(&painter, &screen_from_world, model, &pose, ex);
        draw::scale_bars(&painter, &screen_from_world, rect, ex);

        // Status line and warnings.
        let scenario = live.scenario();
        painter.text(
            rect.left_top() + vec2(10.0, 8.0),
            egui::Align2::LEFT_TOP,
            format!(
                "t = {:.1} s   rear wheel at {:.1} m   {} m/s   grade {}   {}",
                sim.time(),
                sim.rear_position(),
                scenario.run.speed,
                scenario.road.grade,
                if playback.playing {
                    format!("playing ×{:.2}", playback.rate)
                } else {
                    "paused".to_owned()
                }
            ),
            egui::FontId::proportional(13.0),
            Color32::from_gray(30),
        );
        let mut warnings = Vec::new();
        let (axles, braces) = (pose.tyre_off.len(), pose.brace_slack.len());
        for (i, _) in pose.tyre_off.iter().enumerate().filter(|(_, off)| **off) {
            let name = draw::axle_name(i, axles);
            warnings.push(format!("WARNING: {name} tyre has left the road"));
        }
        for (i, _) in pose
            .brace_slack
            .iter()
            .enumerate()
            .filter(|(_, slack)| **slack)
        {
            let name = draw::axle_name(i, braces);
            warnings.push(format!("WARNING: {name} brace is slack (in tension)"));
        }
        let sep = sim.separation();
        if warnings.is_empty() && sep.any() {
            let steps = |counts: &[u64]| {
                counts
                    .iter()
                    .map(u64::to_string)
                    .collect::<Vec<_>>()
                    .join(" / ")
            };
            warnings.push(format!(
                "WARNING: since the last change: tyre off the road {} steps, brace slack {} \
                 steps (front to rear); the linear model assumes they hold",
                steps(&sep.tyre_loss_steps),
                steps(&sep.brace_tension_steps)
            ));
        }
        for (k, w) in warnings.iter().enumerate() {
            painter.text(
                rect.right_top() + vec2(-10.0, 8.0 + 18.0 * k as f32),
                egui::Align2::RIGHT_TOP,
                w,
                egui::FontId::proportional(14.0),
                Color32::from_rgb(200, 20, 20),
            );
        }
    }
}
