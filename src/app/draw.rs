//! Drawing the truck, braces, beam and road with egui's painter, through one named transform
//! `screen_from_world` (world: metres, `x` ahead of the body's centre of mass, `y` up; screen:
//! points, `y` down). Vertical motions are multiplied by the exaggeration factor; the geometry is
//! drawn to scale.

use egui::emath::RectTransform;
use egui::{Color32, Painter, Pos2, Rect, Shape, Stroke, pos2, vec2};

use crate::physics::Model;

/// Height of the axle centres at rest: the tyre radius, m.
fn axle_height(model: &Model) -> f64 {
    model.scenario.contact.tyre_radius
}
/// Underside of the body (chassis) at rest, m above the road.
const BODY_BOTTOM: f64 = 1.2;
/// Top of the deck, where the braces start, m.
const BODY_TOP: f64 = 1.5;
/// Underside of the beam at rest, m (the braces drawn 0.5 m long).
const BEAM_BOTTOM: f64 = 2.0;
/// Drawn depth of the beam, m.
const BEAM_DEPTH: f64 = 0.2;
/// Overhang of the deck behind the rear axle, m.
const REAR_OVERHANG: f64 = 1.0;
/// The cab: start ahead of the centre of mass, length and height, m.
const CAB: (f64, f64, f64) = (3.55, 1.4, 2.9);
/// Beam samples per element for the Hermite curve.
const SAMPLES_PER_ELEMENT: usize = 16;

/// The world window the scene shows, m: `x` from, `x` to, `y` from, `y` to.
pub const WORLD: [f64; 4] = [-6.4, 5.6, -0.7, 3.2];

/// The colour of observation point `i` (0-based) in the scene and the plots: the shared
/// [`crate::palette`], so the CLI's figures show a point in the same colour.
pub fn point_colour(i: usize) -> Color32 {
    let (r, g, b) = crate::palette::point_colour(i);
    Color32::from_rgb(r, g, b)
}

/// How the text names axle (or brace) `i` of `count`, front first: `front`, `rear`, and
/// `axle 2` … between them.
pub fn axle_name(i: usize, count: usize) -> String {
    if i == 0 {
        "front".to_owned()
    } else if i + 1 == count {
        "rear".to_owned()
    } else {
        format!("axle {}", i + 1)
    }
}

/// Where the beam's left end sits ahead of the body's centre of mass, m: the braces' beam points
/// are placed over their body points on average (the distances may differ; the braces lean).
pub fn beam_offset(model: &Model) -> f64 {
    let b = &model.structure.braces;
    let sum: f64 = b
        .iter()
        .map(|b| b.body_offset - b.brace.beam_position)
        .sum();
    sum / b.len().max(1) as f64
}

/// `screen_from_world` for a screen rectangle: equal scale on both axes, the world window
/// centred and fitted.
pub fn screen_from_world(screen: Rect) -> RectTransform {
    let [x0, x1, y0, y1] = WORLD;
    let (w, h) = (x1 - x0, y1 - y0);
    let scale = (f64::from(screen.width()) / w).min(f64::from(screen.height()) / h);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let half_w = 0.5 * f64::from(screen.width()) / scale;
    let half_h = 0.5 * f64::from(screen.height()) / scale;
    // The world rectangle has its min at the top-left of the screen: y runs downwards there.
    let world = Rect::from_min_max(
        pos2((cx - half_w) as f32, (cy + half_h) as f32),
        pos2((cx + half_w) as f32, (cy - half_h) as f32),
    );
    RectTransform::from_to(world, screen)
}

/// A world point.
pub fn world(x: f64, y: f64) -> Pos2 {
    pos2(x as f32, y as f32)
}

/// A zigzag spring from `a` to `b` (screen points).
pub fn spring(painter: &Painter, a: Pos2, b: Pos2, half_width: f32, coils: usize, stroke: Stroke) {
    let d = b - a;
    let len = d.length();
    if len < 1.0 {
        painter.line_segment([a, b], stroke);
        return;
    }
    let t = d / len;
    let n = vec2(-t.y, t.x) * half_width;
    let lead = 0.15 * len;
    let mut pts = Vec::with_capacity(2 * coils + 4);
    pts.push(a);
    pts.push(a + t * lead);
    let body = len - 2.0 * lead;
    for i in 0..2 * coils {
        let s = lead + body * (i as f32 + 0.5) / (2 * coils) as f32;
        let side = if i % 2 == 0 { 1.0 } else { -1.0 };
        pts.push(a + t * s + n * side);
    }
    pts.push(b - t * lead);
    pts.push(b);
    painter.add(Shape::line(pts, stroke));
}

/// A dashpot from `a` (cylinder end) to `b` (rod end).
pub fn damper(painter: &Painter, a: Pos2, b: Pos2, half_width: f32, stroke: Stroke) {
    let d = b - a;
    let len = d.length();
    if len < 1.0 {
        return;
    }
    let t = d / len;
    let n = vec2(-t.y, t.x) * half_width;
    let mid = a + t * (0.55 * len);
    let cyl_end = a + t * (0.3 * len);
    painter.line_segment([a, cyl_end], stroke);
    // Open cylinder: two walls and a bottom.
    let wall = 0.45 * len;
    painter.line_segment([cyl_end + n, cyl_end - n], stroke);
    painter.line_segment([cyl_end + n, cyl_end + n + t * wall], stroke);
    painter.line_segment([cyl_end - n, cyl_end - n + t * wall], stroke);
    // Piston and rod.
    painter.line_segment([mid + n * 0.8, mid - n * 0.8], stroke);
    painter.line_segment([mid, b], stroke);
}

/// What moves: the dynamic displacement `Z` (m, rad), the road height under each tyre (m), and
/// whether each tyre is off the road and each brace slack. Missing entries count as 0 (or
/// false).
pub struct Pose<'a> {
    /// `Z` about static equilibrium.
    pub z: &'a [f64],
    /// Road (footprint average) under each axle's tyre, front first, m.
    pub road_under: Vec<f64>,
    /// Each axle's tyre off the road, front first.
    pub tyre_off: Vec<bool>,
    /// Each brace in tension, front first.
    pub brace_slack: Vec<bool>,
}

impl Pose<'_> {
    /// `z` with the road flat under every tyre, everything in contact.
    pub fn at_rest(z: &[f64]) -> Pose<'_> {
        Pose {
            z,
            road_under: Vec::new(),
            tyre_off: Vec::new(),
            brace_slack: Vec::new(),
        }
    }
}

/// Draws the vehicle (every axle), braces and beam of `model` in `pose`, vertical motions times
/// `ex`, with the observation points in their colours.
pub fn vehicle(
    painter: &Painter,
    screen_from_world: &RectTransform,
    model: &Model,
    pose: &Pose<'_>,
    ex: f64,
) {
    let to = |x: f64, y: f64| screen_from_world.transform_pos(world(x, y));
    let px_per_m = screen_from_world.scale().x.abs();
    let structure = &model.structure;
    let dofs = &structure.dofs;
    let z = |i: usize| pose.z.get(i).copied().unwrap_or(0.0);
    let (yv, th) = (z(dofs.body_bounce), z(dofs.body_pitch));
    let body_at = |d: f64| ex * (yv + d * th);
    let r = axle_height(model);
    // Each axle's position ahead of the centre of mass, front first.
    let axles: Vec<f64> = structure
        .vehicle
        .axles()
        .iter()
        .map(|a| a.position)
        .collect();
    let ink = Color32::from_gray(40);
    let thin = Stroke::new(1.5, ink);

    // Body: deck and cab, following bounce and pitch.
    let rearmost = axles.last().copied().unwrap_or(0.0);
    let rear_end = rearmost - REAR_OVERHANG;
    let deck_front = CAB.0 - 0.05;
    // A polygon of the body, its corners as (distance ahead of the centre of mass, height).
    let body_polygon = |corners: &[(f64, f64)], fill: Color32, stroke: Stroke| {
        let points: Vec<Pos2> = corners
            .iter()
            .map(|&(d, y)| to(d, y + body_at(d)))
            .collect();
        painter.add(Shape::convex_polygon(points, fill, stroke));
    };
    body_polygon(
        &[
            (rear_end, BODY_BOTTOM),
            (deck_front, BODY_BOTTOM),
            (deck_front, BODY_TOP),
            (rear_end, BODY_TOP),
        ],
        Color32::from_rgb(120, 130, 145),
        thin,
    );
    let (c0, c1, ch) = (CAB.0, CAB.0 + CAB.1, CAB.2);
    body_polygon(
        &[
            (c0, BODY_BOTTOM),
            (c1, BODY_BOTTOM),
            (c1, ch - 0.5),
            (c1 - 0.35, ch),
            (c0, ch),
        ],
        Color32::from_rgb(200, 90, 60),
        thin,
    );
    body_polygon(
        &[
            (c1 - 0.45, ch - 0.1),
            (c1 - 0.12, ch - 0.45),
            (c1 - 0.12, ch - 0.8),
            (c1 - 0.5, ch - 0.8),
        ],
        Color32::from_rgb(190, 220, 240),
        Stroke::NONE,
    );

    // Wheels, tyre springs, footprints, suspension.
    let lc = model.contact_length();
    for (w, &x) in axles.iter().enumerate() {
        let centre_y = r + ex * z(dofs.axle(w));
        let road_y = ex * pose.road_under.get(w).copied().unwrap_or(0.0);
        let centre = to(x, centre_y);
        let tyre_colour = if pose.tyre_off.get(w).copied().unwrap_or(false) {
            Color32::from_rgb(230, 40, 40)
        } else {
            ink
        };
        painter.circle(
            centre,
            (r as f32) * px_per_m,
            Color32::from_gray(70),
            Stroke::new(2.0, tyre_colour),
        );
        painter.circle_filled(
            centre,
            0.45 * (r as f32) * px_per_m,
            Color32::from_gray(150),
        );
        spring(
            painter,
            to(x, road_y),
            centre,
            0.08 * px_per_m,
            4,
            Stroke::new(1.5, Color32::from_rgb(250, 220, 90)),
        );
        if lc > 0.0 {
            painter.line_segment(
                [to(x - 0.5 * lc, road_y), to(x + 0.5 * lc, road_y)],
                Stroke::new(4.0, Color32::from_rgb(250, 200, 40)),
            );
        } else {
            painter.circle_filled(to(x, road_y), 3.0, Color32::from_rgb(250, 200, 40));
        }
        let top = BODY_BOTTOM + body_at(x);
        spring(
            painter,
            to(x - 0.18, centre_y + 0.12),
            to(x - 0.18, top),
            0.07 * px_per_m,
            5,
            Stroke::new(1.8, ink),
        );
        damper(
            painter,
            to(x + 0.18, centre_y + 0.12),
            to(x + 0.18, top),
            0.05 * px_per_m,
            Stroke::new(1.8, ink),
        );
        painter.line_segment(
            [to(x - 0.25, centre_y + 0.12), to(x + 0.25, centre_y + 0.12)],
            Stroke::new(2.5, ink),
        );
    }

    // Beam: the Hermite deflection curve.
    let beam = &structure.beam;
    let offset = beam_offset(model);
    let nb = dofs.beam;
    let zb = &pose.z[..nb.min(pose.z.len())];
    let w_at = |x: f64| {
        if zb.len() == nb {
            beam.deflection(zb, x)
        } else {
            0.0
        }
    };
    let samples = (SAMPLES_PER_ELEMENT * beam.elements).max(64);
    let mut top = Vec::with_capacity(samples + 1);
    let mut bottom = Vec::with_capacity(samples + 1);
    for i in 0..=samples {
        let x = beam.length * i as f64 / samples as f64;
        let y = BEAM_BOTTOM + ex * w_at(x);
        bottom.push(to(x + offset, y));
        top.push(to(x + offset, y + BEAM_DEPTH));
    }
    // A filled band between the two curves, as a triangle strip.
    let mut mesh = egui::Mesh::default();
    let fill = Color32::from_rgb(222, 170, 100);
    for (t, b) in top.iter().zip(&bottom) {
        mesh.colored_vertex(*t, fill);
        mesh.colored_vertex(*b, fill);
    }
    for i in 0..samples as u32 {
        let k = 2 * i;
        mesh.add_triangle(k, k + 1, k + 2);
        mesh.add_triangle(k + 1, k + 3, k + 2);
    }
    painter.add(Shape::mesh(mesh));
    let edge = Stroke::new(1.5, Color32::from_rgb(120, 80, 30));
    painter.add(Shape::line(top, edge));
    painter.add(Shape::line(bottom, edge));

    // Braces: springs from the deck to the beam.
    for (i, b) in structure.braces.iter().enumerate() {
        let d = b.body_offset;
        let xb = b.brace.beam_position;
        let from = to(d, BODY_TOP + body_at(d));
        let onto = to(xb + offset, BEAM_BOTTOM + ex * w_at(xb));
        let colour = if pose.brace_slack.get(i).copied().unwrap_or(false) {
            Color32::from_rgb(230, 40, 40)
        } else {
            Color32::from_rgb(30, 90, 200)
        };
        spring(
            painter,
            from,
            onto,
            0.09 * px_per_m,
            5,
            Stroke::new(2.2, colour),
        );
        painter.circle_filled(from, 3.5, colour);
        painter.circle_filled(onto, 3.5, colour);
        painter.text(
            egui::pos2(from.x.max(onto.x), 0.5 * (from.y + onto.y)) + vec2(0.12 * px_per_m, 0.0),
            egui::Align2::LEFT_CENTER,
            format!("brace {}", i + 1),
            egui::FontId::proportional(11.0),
            colour,
        );
    }

    // Observation points.
    for (k, point) in model.points.iter().enumerate() {
        let x = point.x;
        let colour = point_colour(k);
        let p = to(x + offset, BEAM_BOTTOM + BEAM_DEPTH * 0.5 + ex * w_at(x));
        painter.circle(p, 5.0, colour, Stroke::new(1.5, Color32::WHITE));
        painter.text(
            p + vec2(0.0, -0.1 * px_per_m - 6.0),
            egui::Align2::CENTER_BOTTOM,
            &point.name,
            egui::FontId::proportional(13.0),
            colour,
        );
    }
}

/// Draws a horizontal 1 m scale bar and a vertical bar for 1 cm of exaggerated motion at the
/// bottom left of `rect`.
pub fn scale_bars(painter: &Painter, screen_from_world: &RectTransform, rect: Rect, ex: f64) {
    let px_per_m = screen_from_world.scale().x.abs();
    let ink = Color32::from_gray(30);
    let base = rect.left_bottom() + vec2(16.0, -14.0);
    let one_m = px_per_m;
    painter.line_segment([base, base + vec2(one_m, 0.0)], Stroke::new(3.0, ink));
    for x in [0.0, one_m] {
        painter.line_segment(
            [base + vec2(x, -5.0), base + vec2(x, 5.0)],
            Stroke::new(1.5, ink),
        );
    }
    painter.text(
        base + vec2(0.5 * one_m, -6.0),
        egui::Align2::CENTER_BOTTOM,
        "1 m",
        egui::FontId::proportional(12.0),
        ink,
    );
    let cm = (0.01 * ex) as f32 * px_per_m;
    let vx = base + vec2(one_m + 30.0, 0.0);
    painter.line_segment([vx, vx - vec2(0.0, cm)], Stroke::new(3.0, ink));
    painter.text(
        vx + vec2(8.0, -0.5 * cm),
        egui::Align2::LEFT_CENTER,
        format!("1 cm of motion (vertical motions ×{ex:.0}; sizes to scale)"),
        egui::FontId::proportional(12.0),
        ink,
    );
}
