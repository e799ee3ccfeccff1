//! The strip under the scene while a route plays: the legs side by side (widths by length, a
//! short leg still wide enough to click), coloured by the road's grade, the current one
//! outlined with how far it has played. A click plays a leg.

use egui::{Color32, Rect, Sense, Stroke, Ui, pos2, vec2};

use crate::physics::{Leg, RoadClass, Scenario};

use super::route_player::RoutePlayer;

/// Height of the strip, points.
pub const STRIP_HEIGHT: f32 = 22.0;
/// Narrowest a leg is drawn, points.
const MIN_LEG_WIDTH: f32 = 36.0;

/// A leg's length, m: its distance, or its time at its speed.
fn leg_length(s: &Scenario, leg: &Leg) -> f64 {
    leg.distance
        .or_else(|| Some(leg.duration? * leg.speed.unwrap_or(s.run.speed)))
        .unwrap_or(0.0)
}

/// A grade's colour: green for A through amber to red for H.
fn grade_colour(grade: Option<RoadClass>) -> Color32 {
    let Some(g) = grade else {
        // A measured profile.
        return Color32::from_rgb(90, 110, 150);
    };
    let i = RoadClass::ALL.iter().position(|&c| c == g).unwrap_or(0) as f32 / 7.0;
    let lerp = |a: f32, b: f32| (a + (b - a) * i) as u8;
    Color32::from_rgb(lerp(70.0, 200.0), lerp(150.0, 70.0), lerp(90.0, 60.0))
}

/// The legs' horizontal extents in `rect`, left to right.
pub fn leg_rects(s: &Scenario, rect: Rect) -> Vec<Rect> {
    let lengths: Vec<f64> = s.route.iter().map(|l| leg_length(s, l)).collect();
    let total: f64 = lengths.iter().sum();
    let n = lengths.len() as f32;
    let min = MIN_LEG_WIDTH.min(rect.width() / n.max(1.0));
    let spare = (rect.width() - n * min).max(0.0);
    let mut x = rect.left();
    lengths
        .iter()
        .map(|&d| {
            let share = if total > 0.0 {
                (d / total) as f32
            } else {
                1.0 / n
            };
            let w = min + spare * share;
            let r = Rect::from_min_max(pos2(x, rect.top()), pos2(x + w, rect.bottom()));
            x += w;
            r
        })
        .collect()
}

/// Draws the strip; returns the leg clicked, if any. `now` is the simulated time, s.
pub fn strip_ui(ui: &mut Ui, s: &Scenario, player: &RoutePlayer, now: f64) -> Option<usize> {
    let (rect, response) =
        ui.allocate_exact_size(vec2(ui.available_width(), STRIP_HEIGHT), Sense::click());
    super::widget_rects::note_rect(ui, "route strip", rect);
    let painter = ui.painter_at(rect);
    let current = player.current(s);
    let rects = leg_rects(s, rect);
    let text = ui.visuals().strong_text_color();
    for (i, (leg, r)) in s.route.iter().zip(&rects).enumerate() {
        let grade = if leg.profile.is_some() && leg.grade.is_none() {
            None
        } else {
            Some(leg.grade.unwrap_or(s.road.grade))
        };
        let fill = grade_colour(grade).gamma_multiply(if i == current { 1.0 } else { 0.55 });
        let inner = r.shrink2(vec2(1.0, 1.0));
        painter.rect_filled(inner, 3.0, fill);
        if i == current {
            let played = player.progress(s, now) as f32;
            let x = inner.left() + played * inner.width();
            painter.line_segment(
                [pos2(x, inner.top()), pos2(x, inner.bottom())],
                Stroke::new(2.0, Color32::WHITE),
            );
            painter.rect_stroke(inner, 3.0, Stroke::new(2.0, text), egui::StrokeKind::Inside);
        }
        let road = grade.map_or_else(|| "profile".to_owned(), |g| g.to_string());
        let speed = leg.speed.unwrap_or(s.run.speed);
        let label = format!("{} · {road} · {speed:.0} m/s", leg.label(i));
        let galley =
            painter.layout_no_wrap(label, egui::FontId::proportional(11.0), Color32::WHITE);
        // Only what fits: a narrow leg shows its grade alone.
        let galley = if galley.size().x + 6.0 > inner.width() {
            painter.layout_no_wrap(road, egui::FontId::proportional(11.0), Color32::WHITE)
        } else {
            galley
        };
        if galley.size().x + 4.0 <= inner.width() {
            let at = inner.center() - 0.5 * galley.size();
            painter.galley(at, galley, Color32::WHITE);
        }
    }
    let hovered = response
        .hover_pos()
        .and_then(|p| rects.iter().position(|r| r.contains(p)));
    let clicked = response
        .interact_pointer_pos()
        .filter(|_| response.clicked())
        .and_then(|p| rects.iter().position(|r| r.contains(p)));
    if let Some(i) = hovered {
        let leg = &s.route[i];
        let speed = leg.speed.unwrap_or(s.run.speed);
        let length = leg_length(s, leg);
        response.on_hover_text(format!(
            "{}: {} at {speed} m/s, {:.1} km, {:.0} min. Click to play it.",
            leg.label(i),
            s.leg_scenario(i)
                .map_or_else(String::new, |l| l.road.label()),
            length / 1e3,
            length / speed / 60.0
        ));
    }
    clicked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legs_are_as_wide_as_they_are_long_but_never_too_narrow_to_click() {
        let s = Scenario {
            route: super::super::route_table::example_route(),
            ..Scenario::default()
        };
        let rect = Rect::from_min_size(pos2(10.0, 0.0), vec2(600.0, STRIP_HEIGHT));
        let rects = leg_rects(&s, rect);
        assert_eq!(rects.len(), 3);
        // They tile the strip.
        assert!((rects[0].left() - 10.0).abs() < 1e-3);
        assert!((rects[2].right() - 610.0).abs() < 1e-3);
        for pair in rects.windows(2) {
            assert!((pair[0].right() - pair[1].left()).abs() < 1e-3);
        }
        // 5 km of 345 km still gets its minimum; the motorway is 7.5 times the city's share.
        assert!(rects[2].width() >= MIN_LEG_WIDTH);
        let spare = 600.0 - 3.0 * MIN_LEG_WIDTH;
        let ratio = (rects[1].width() - MIN_LEG_WIDTH) / (rects[0].width() - MIN_LEG_WIDTH);
        assert!((ratio - 7.5).abs() < 1e-3, "{ratio}");
        assert!((rects[1].width() - MIN_LEG_WIDTH - spare * 300.0 / 345.0).abs() < 1e-2);
    }
}
