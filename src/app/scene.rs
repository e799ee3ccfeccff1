//! The animated scene: the road scrolling under the truck, the truck bouncing and pitching, the
//! braces coloured by their force and the beam coloured by its bending moment, its rigid motion
//! on the braces and its bending each drawn with their own exaggeration, seen from the roadside
//! or riding with the truck.
//!
//! The scene is three bands, so that no text is drawn over another: a header with the status
//! line (cut short with "…" when narrow) and the warnings (wrapped to a few rows; the whole
//! warning on hover), the world (clipped to its band), and a footer of legends laid out left to right,
//! wrapping to further rows when narrow.

use std::sync::Arc;

use egui::emath::RectTransform;
use egui::{Color32, FontId, Galley, Painter, Rect, Sense, Shape, Stroke, pos2, vec2};

use super::bending::nice;
use super::draw::{self, Drawn, Look, MomentColours, Pose, Reference, Viewpoint, WORLD};
use super::draw_vehicle;
use super::live::Live;
use super::state::Playback;
use crate::physics::separation_summary;

/// Road samples across the window.
const ROAD_SAMPLES: usize = 400;
/// Spacing of the distance marks on the road, m.
const MARK_SPACING: f64 = 5.0;
/// Top of the warnings in the header, points.
const WARNING_TOP: f32 = 24.0;
/// Height of a row of warning text, points.
const WARNING_ROW: f32 = 17.0;
/// Most rows of warning text (the rest is on hover).
const MAX_WARNING_ROWS: usize = 3;
/// Height of the header band with one row of warnings (the status line above it), points.
const HEADER: f32 = WARNING_TOP + WARNING_ROW + 3.0;
/// Height of one row of the footer's legends, points.
const FOOTER_ROW: f32 = 26.0;
/// Rows of legends the scene's height is planned for ([`Scene::height_for`]).
const FOOTER_ROWS: usize = 2;
/// Most rows of legends (a narrower scene cuts the last row short).
const MAX_FOOTER_ROWS: usize = 4;
/// Space between two legends, points.
const LEGEND_GAP: f32 = 22.0;
/// Space between the parts of a legend, points.
const PART_GAP: f32 = 5.0;
/// Longest drawn vertical scale bar, points (it must fit a footer row).
const MAX_BAR: f32 = 20.0;
/// Width of a colour ramp in a legend, points.
const RAMP: f32 = 64.0;
/// Margin of the text from the scene's edges, points.
const MARGIN: f32 = 10.0;
/// Sky.
const SKY: Color32 = Color32::from_rgb(225, 236, 246);
/// The footer's background.
const FOOTER_FILL: Color32 = Color32::from_rgb(246, 246, 243);

/// The scene view.
#[derive(Debug, Default)]
pub struct Scene {
    /// The bending moment at the beam's sample points this frame, N·m.
    moments: Vec<f64>,
    /// Where the beam was drawn last.
    drawn: Drawn,
    /// The world band of the last frame.
    world: Option<Rect>,
    /// The rows of warnings the header holds, and the [`Live::revision`] they are for: they
    /// grow to the longest warning since the last change and stay, so the world's scale does
    /// not jump as warnings come and go.
    warning_rows: (u64, usize),
    /// Simulated seconds per wall-clock second of the last second or so (set by the app),
    /// so the status line says when slow frames hold the animation below the asked rate.
    pub achieved_rate: Option<f64>,
}

/// One part of a legend: a text or a small drawing.
enum Part {
    Text(Arc<Galley>),
    /// A horizontal scale bar this long, points.
    HBar(f32),
    /// A vertical scale bar this long, points.
    VBar(f32),
    /// A colour ramp of `colour(t)`, `t` from the second value to 1.
    Ramp(fn(f64) -> Color32, f64),
    /// A swatch of a colour.
    Swatch(Color32),
}

impl Part {
    fn width(&self) -> f32 {
        match self {
            Self::Text(g) => g.size().x,
            Self::HBar(w) => *w,
            Self::VBar(_) => 6.0,
            Self::Ramp(..) => RAMP,
            Self::Swatch(_) => 12.0,
        }
    }

    /// Draws the part with its left edge at `x`, centred on `y`.
    fn paint(&self, painter: &Painter, x: f32, y: f32, ink: Color32) {
        match self {
            Self::Text(g) => {
                painter.galley(pos2(x, y - 0.5 * g.size().y), g.clone(), ink);
            }
            Self::HBar(w) => {
                painter.line_segment([pos2(x, y), pos2(x + w, y)], Stroke::new(3.0, ink));
                for e in [x, x + w] {
                    painter
                        .line_segment([pos2(e, y - 5.0), pos2(e, y + 5.0)], Stroke::new(1.5, ink));
                }
            }
            Self::VBar(h) => {
                let cx = x + 3.0;
                let (top, bottom) = (y - 0.5 * h, y + 0.5 * h);
                painter.line_segment([pos2(cx, bottom), pos2(cx, top)], Stroke::new(3.0, ink));
                for e in [top, bottom] {
                    painter.line_segment(
                        [pos2(cx - 3.0, e), pos2(cx + 3.0, e)],
                        Stroke::new(1.0, ink),
                    );
                }
            }
            Self::Ramp(colour, from) => {
                let rect = Rect::from_min_size(pos2(x, y - 5.0), vec2(RAMP, 10.0));
                let mut mesh = egui::Mesh::default();
                let steps = 16;
                for i in 0..=steps {
                    let f = i as f32 / steps as f32;
                    let c = colour(from + (1.0 - from) * f64::from(f));
                    let px = rect.left() + f * rect.width();
                    mesh.colored_vertex(pos2(px, rect.top()), c);
                    mesh.colored_vertex(pos2(px, rect.bottom()), c);
                }
                for i in 0..steps as u32 {
                    let k = 2 * i;
                    mesh.add_triangle(k, k + 1, k + 2);
                    mesh.add_triangle(k + 1, k + 3, k + 2);
                }
                painter.add(Shape::mesh(mesh));
                painter.rect_stroke(
                    rect,
                    0.0,
                    Stroke::new(1.0, Color32::from_gray(120)),
                    egui::StrokeKind::Outside,
                );
            }
            Self::Swatch(c) => {
                let rect = Rect::from_min_size(pos2(x, y - 5.0), vec2(12.0, 10.0));
                painter.rect_filled(rect, 0.0, *c);
            }
        }
    }
}

/// A legend: parts side by side.
struct Legend(Vec<Part>);

impl Legend {
    fn width(&self) -> f32 {
        let parts: f32 = self.0.iter().map(Part::width).sum();
        parts + PART_GAP * self.0.len().saturating_sub(1) as f32
    }
}

/// Lays the legends out in rows of at most `width` points (at most [`MAX_FOOTER_ROWS`]).
fn flow(legends: Vec<Legend>, width: f32) -> Vec<Vec<Legend>> {
    let mut rows: Vec<Vec<Legend>> = vec![Vec::new()];
    let mut used = 0.0;
    for legend in legends {
        let w = legend.width();
        if used > 0.0 && used + LEGEND_GAP + w > width && rows.len() < MAX_FOOTER_ROWS {
            rows.push(Vec::new());
            used = 0.0;
        }
        if let Some(row) = rows.last_mut() {
            used += if row.is_empty() { w } else { LEGEND_GAP + w };
            row.push(legend);
        }
    }
    rows
}

/// A text laid out on one line of at most `width` points, cut short with "…".
fn one_line(
    painter: &Painter,
    text: String,
    font: FontId,
    colour: Color32,
    width: f32,
) -> Arc<Galley> {
    let mut job = egui::text::LayoutJob::simple(text, font, colour, width.max(10.0));
    job.wrap.max_rows = 1;
    job.wrap.break_anywhere = true;
    painter.layout_job(job)
}

/// A length of motion as text: `1 cm`, `0.1 mm`, `10 µm`.
fn length_text(m: f64) -> String {
    if m >= 0.01 {
        format!("{} cm", trim(m * 100.0))
    } else if m >= 1e-4 {
        format!("{} mm", trim(m * 1e3))
    } else {
        format!("{} µm", trim(m * 1e6))
    }
}

/// The longest nice length of motion (1, 2 or 5 × 10^k m) whose bar, drawn `factor` times at
/// `px_per_m`, is at most [`MAX_BAR`] long; with that drawn length, points.
fn bar_length(factor: f64, px_per_m: f32) -> (f64, f32) {
    let per_m = (factor * f64::from(px_per_m)).max(1e-12);
    let most = f64::from(MAX_BAR) / per_m;
    let mut m = nice(most);
    // `nice` rounds to the nearest: step down until the bar fits.
    while m > most * (1.0 + 1e-9) {
        let down = nice(0.45 * m);
        m = if down < m { down } else { 0.5 * m };
    }
    (m, (m * per_m) as f32)
}

/// A factor as text: `×20`, `×1500`, `×2.5`.
fn factor_text(f: f64) -> String {
    if f >= 10.0 {
        format!("×{f:.0}")
    } else {
        format!("×{}", trim(f))
    }
}

/// A number as text with at most three decimals, without trailing zeros.
fn trim(x: f64) -> String {
    let s = format!("{x:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// The motion exaggeration in use: the playback's, else the automatic one.
pub fn motion_factor(live: &Live, playback: &Playback) -> f64 {
    playback
        .exaggeration
        .unwrap_or_else(|| live.motion_scale().auto())
}

/// The bending exaggeration in use: the playback's, else the automatic one.
pub fn bending_factor(live: &Live, playback: &Playback) -> f64 {
    playback
        .bending_exaggeration
        .unwrap_or_else(|| live.beam_samples().auto_bending())
}

/// The status line. `achieved` is the rate the animation really runs at, when known.
fn status_text(live: &Live, playback: &Playback, achieved: Option<f64>) -> String {
    let sim = live.sim();
    let scenario = live.scenario();
    let seen = match playback.viewpoint {
        Viewpoint::Roadside => "",
        Viewpoint::Truck => "  ·  riding with the truck",
    };
    let playing = match achieved {
        // Frames slower than 1/15 s, or more steps than a frame may take, hold it back.
        Some(real) if playback.playing && real < 0.95 * playback.rate => {
            format!("playing ×{real:.2} of ×{:.2} (slow frames)", playback.rate)
        }
        _ if playback.playing => format!("playing ×{:.2}", playback.rate),
        _ => "paused".to_owned(),
    };
    format!(
        "t = {:.1} s  ·  rear wheel at {:.1} m  ·  {} m/s  ·  {}  ·  {playing}{seen}",
        sim.time(),
        sim.rear_position(),
        scenario.run.speed,
        scenario.road.label(),
    )
}

/// The legends of the footer, in order: 1 m, the motion and the bending scale bars with their
/// factors (for a world drawn at `px_per_m`), the moment's colours, the braces' colours.
fn legends(
    painter: &Painter,
    live: &Live,
    playback: &Playback,
    px_per_m: f32,
    ink: Color32,
) -> Vec<Legend> {
    let text = |t: String| Part::Text(painter.layout_no_wrap(t, FontId::proportional(12.0), ink));
    let bending = bending_factor(live, playback);
    let motion = motion_factor(live, playback);
    let auto = |set: Option<f64>| if set.is_none() { ", auto" } else { "" };
    let (rigid_m, rigid_px) = bar_length(motion, px_per_m);
    let (bending_m, bending_px) = bar_length(bending, px_per_m);
    let knm = trim(1e-3 * live.beam_samples().moment_scale());
    vec![
        Legend(vec![Part::HBar(px_per_m), text("1 m".to_owned())]),
        Legend(vec![
            Part::VBar(rigid_px),
            text(format!(
                "{} of motion ({}{})",
                length_text(rigid_m),
                factor_text(motion),
                auto(playback.exaggeration)
            )),
        ]),
        Legend(vec![
            Part::VBar(bending_px),
            text(format!(
                "{} of bending ({}{})",
                length_text(bending_m),
                factor_text(bending),
                auto(playback.bending_exaggeration)
            )),
        ]),
        Legend(vec![
            text(format!("moment −{knm}")),
            Part::Ramp(draw::moment_colour, -1.0),
            text(format!("+{knm} kN·m")),
        ]),
        Legend(vec![
            text("brace load 0".to_owned()),
            Part::Ramp(|t| draw::brace_colour(2.0 * t, 1.0), 0.0),
            text("2× static".to_owned()),
            Part::Swatch(draw::TENSION),
            text("tension".to_owned()),
        ]),
    ]
}

/// The warnings of this moment: a tyre off the road, a brace slack (the beam lifted off it, in
/// a run whose contacts separate), else what happened since the last change.
fn warnings(live: &Live, tyre_off: &[bool], brace_slack: &[bool]) -> Vec<String> {
    let separating = live.sim().is_unilateral();
    let mut warnings = Vec::new();
    for (i, _) in tyre_off.iter().enumerate().filter(|(_, off)| **off) {
        let place = draw::axle_name(i, tyre_off.len());
        warnings.push(format!("the {place} tyre is off the road"));
    }
    for (i, _) in brace_slack.iter().enumerate().filter(|(_, slack)| **slack) {
        let place = draw::axle_name(i, brace_slack.len());
        warnings.push(if separating {
            format!("the beam has lifted off the {place} brace")
        } else {
            format!("the {place} brace is slack: it would have to pull the beam down")
        });
    }
    if warnings.is_empty() {
        let sep = live.sim().separation();
        let summary = separation_summary(sep, live.running_seconds(), live.dt(), separating);
        if let Some(summary) = summary {
            warnings.push(summary);
        }
    }
    warnings
}

impl Scene {
    /// The height the scene wants at `width` points: the world window at that width, plus the
    /// header and the footer.
    pub fn height_for(width: f32) -> f32 {
        let [x0, x1, y0, y1] = WORLD;
        width * ((y1 - y0) / (x1 - x0)) as f32 + HEADER + FOOTER_ROW * FOOTER_ROWS as f32
    }

    /// Where the beam was drawn in the last frame.
    pub fn drawn(&self) -> &Drawn {
        &self.drawn
    }

    /// The bending moment at the beam's sample points
    /// ([`super::bending::BeamSamples::xs`]) in the last frame, N·m.
    pub fn moments(&self) -> &[f64] {
        &self.moments
    }

    /// The world band of the last frame, if drawn.
    pub fn world_rect(&self) -> Option<Rect> {
        self.world
    }

    /// Draws the scene into `ui`'s available width, `height` points tall.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &Live, playback: &Playback, height: f32) {
        let size = vec2(ui.available_width(), height);
        let (response, painter) = ui.allocate_painter(size, Sense::hover());
        let rect = response.rect;
        painter.rect_filled(rect, 0.0, SKY);
        let ink = Color32::from_gray(30);
        let width = rect.width() - 2.0 * MARGIN;

        // The header: the status line, then the warnings wrapped to at most
        // [`MAX_WARNING_ROWS`] rows (the whole text on hover).
        let warnings = warnings(live, &live.tyre_off_road(), &live.brace_slack());
        let warning = (!warnings.is_empty()).then(|| {
            let text = warnings.join("; ");
            let mut job = egui::text::LayoutJob::simple(
                format!("Warning: {text}"),
                FontId::proportional(13.0),
                draw::TENSION,
                width.max(10.0),
            );
            job.wrap.max_rows = MAX_WARNING_ROWS;
            (painter.layout_job(job), text)
        });
        let rows = warning.as_ref().map_or(1, |(g, _)| g.rows.len());
        if self.warning_rows.0 != live.revision() {
            self.warning_rows = (live.revision(), 1);
        }
        self.warning_rows.1 = self.warning_rows.1.max(rows).min(MAX_WARNING_ROWS);
        let header = HEADER + WARNING_ROW * (self.warning_rows.1 - 1) as f32;

        // The footer's rows decide the world's band, whose scale decides the scale bars: lay
        // out for one row, then again for as many as that needed.
        let world_band = |rows: usize| {
            let footer = FOOTER_ROW * rows as f32 + 4.0;
            let bottom = (rect.bottom() - footer).max(rect.top() + header + 1.0);
            Rect::from_min_max(
                pos2(rect.left(), rect.top() + header),
                pos2(rect.right(), bottom),
            )
        };
        let window = draw_vehicle::world_of(live.model());
        let mut rows = 1;
        let (world_rect, footer) = loop {
            let world_rect = world_band(rows);
            let px_per_m = draw::screen_from_world(world_rect, window).scale().x.abs();
            let footer = flow(legends(&painter, live, playback, px_per_m, ink), width);
            if footer.len() <= rows || rows >= MAX_FOOTER_ROWS {
                break (world_rect, footer);
            }
            rows = footer.len();
        };
        self.world = Some(world_rect);
        let world_painter = painter.with_clip_rect(world_rect.intersect(painter.clip_rect()));
        let screen_from_world = draw::screen_from_world(world_rect, window);
        self.world_ui(&world_painter, &screen_from_world, live, playback);

        // The footer: its legends row by row.
        let footer_rect = Rect::from_min_max(pos2(rect.left(), world_rect.bottom()), rect.max);
        painter.rect_filled(footer_rect, 0.0, FOOTER_FILL);
        painter.line_segment(
            [footer_rect.left_top(), footer_rect.right_top()],
            Stroke::new(1.0, Color32::from_gray(170)),
        );
        for (row, legends) in footer.iter().enumerate() {
            let y = footer_rect.top() + 2.0 + FOOTER_ROW * (row as f32 + 0.5);
            let mut x = footer_rect.left() + MARGIN;
            for legend in legends {
                for part in &legend.0 {
                    part.paint(&painter, x, y, ink);
                    x += part.width() + PART_GAP;
                }
                x += LEGEND_GAP - PART_GAP;
            }
        }

        let status = one_line(
            &painter,
            status_text(live, playback, self.achieved_rate),
            FontId::proportional(13.0),
            ink,
            width,
        );
        painter.galley(rect.left_top() + vec2(MARGIN, 5.0), status, ink);
        if let Some((galley, text)) = warning {
            painter.galley(
                rect.left_top() + vec2(MARGIN, WARNING_TOP),
                galley,
                draw::TENSION,
            );
            let follow = if live.sim().is_unilateral() {
                ""
            } else {
                ". The linear model holds the tyres and braces on; tick \"tyres and braces may \
                 separate\" to follow them"
            };
            response.on_hover_text(format!("Warning: {text}{follow}"));
        }
    }

    /// Draws the road, the vehicle and the beam into the world band (`painter` is clipped to
    /// it).
    fn world_ui(
        &mut self,
        painter: &Painter,
        screen_from_world: &RectTransform,
        live: &Live,
        playback: &Playback,
    ) {
        let rect = painter.clip_rect();
        let world_from_screen = screen_from_world.inverse();
        let ex = motion_factor(live, playback);
        let sim = live.sim();
        let model = live.model();
        let reference = Reference::of(model, sim.displacement(), playback.viewpoint);

        // The road: x in the window is measured from the body's centre of mass, which is at road
        // coordinate s_rear − p_rear (the rear axle's position ahead of it is negative).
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
        // The drawn road height at `x` in the window, road coordinate `s`.
        let height = |x: f64, s: f64| ex * (road.point(s).height - reference.at(x));
        let ground = WORLD[2] - 5.0;
        let mut mesh = egui::Mesh::default();
        let soil = Color32::from_rgb(150, 130, 105);
        let mut surface = Vec::with_capacity(ROAD_SAMPLES + 1);
        for i in 0..=ROAD_SAMPLES {
            let x = x_from + (x_to - x_from) * i as f64 / ROAD_SAMPLES as f64;
            let top = to(x, height(x, s_cm + x));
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
        // Distance marks every few metres, so the motion shows on a smooth road too. Their
        // labels, and the obstacle's, are placed after the vehicle's, where they fit.
        let mut road_labels = Vec::new();
        let first = ((s_cm + x_from) / MARK_SPACING).ceil() as i64;
        let last = ((s_cm + x_to) / MARK_SPACING).floor() as i64;
        for m in first..=last {
            let s = m as f64 * MARK_SPACING;
            let x = s - s_cm;
            let h = height(x, s);
            painter.line_segment(
                [to(x, h - 0.05), to(x, h - 0.25)],
                Stroke::new(1.5, Color32::from_gray(245)),
            );
            road_labels.push(draw::Label {
                text: format!("{s:.0} m"),
                size: 11.0,
                colour: Color32::from_gray(25),
                // Under the road, else (the road low in the band) over it.
                at: vec![
                    (to(x, h - 0.3), egui::Align2::CENTER_TOP),
                    (to(x, h + 0.1), egui::Align2::CENTER_BOTTOM),
                ],
            });
        }
        if let Some(o) = road.obstacle() {
            let s = o.position + 0.5 * o.length;
            let x = s - s_cm;
            road_labels.push(draw::Label {
                text: if o.height >= 0.0 { "bump" } else { "pothole" }.to_owned(),
                size: 12.0,
                colour: Color32::from_rgb(120, 40, 0),
                at: vec![(
                    to(x, height(x, s).max(0.0) + 0.15),
                    egui::Align2::CENTER_BOTTOM,
                )],
            });
        }

        // The beam's moment at its sample points, from the functionals built with the model.
        let samples = live.beam_samples();
        self.moments.clear();
        self.moments
            .extend(samples.moment.iter().map(|f| sim.observe(f)));
        let (statics, forces) = (sim.static_brace_loads(), sim.brace_forces());
        let pose = Pose {
            z: sim.displacement(),
            road_under: sim.road_under_tyres().iter().map(|r| r.height).collect(),
            tyre_off: live.tyre_off_road(),
            brace_slack: live.brace_slack(),
            brace_load: statics
                .iter()
                .zip(forces)
                .map(|(s, d)| (s + d, *s))
                .collect(),
            moment: Some(MomentColours {
                xs: &samples.xs,
                values: &self.moments,
                scale: samples.moment_scale(),
            }),
            gaps: live.contact_gaps(),
            straps: live.strap_states(),
            flash: live.landing_flash(),
        };
        let look = Look {
            rigid: ex,
            bending: bending_factor(live, playback),
            viewpoint: playback.viewpoint,
        };
        let mut labels = draw::Labels::default();
        let drawn =
            draw_vehicle::vehicle(painter, screen_from_world, model, &pose, &look, &mut labels);
        for label in road_labels {
            labels.push(label);
        }
        labels.paint(painter, rect);
        self.drawn = drawn;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bars_fit_a_footer_row_and_read_as_nice_lengths() {
        for (factor, px) in [
            (20.0, 48.0),
            (20.0, 120.0),
            (500.0, 75.0),
            (1.0, 50.0),
            (1e5, 60.0),
        ] {
            let (m, drawn) = bar_length(factor, px);
            assert!(
                drawn <= MAX_BAR + 1e-3 && drawn > 0.2 * MAX_BAR,
                "{factor} {px}: {drawn}"
            );
            assert!((nice(m) - m).abs() < 1e-9 * m, "{m}");
        }
        assert_eq!(length_text(0.01), "1 cm");
        assert_eq!(length_text(2e-4), "0.2 mm");
        assert_eq!(length_text(5e-6), "5 µm");
        assert_eq!(factor_text(20.0), "×20");
        assert_eq!(factor_text(2.5), "×2.5");
    }
}
