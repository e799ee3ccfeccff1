//! Drawing the truck, braces, beam and road with egui's painter, through one named transform
//! `screen_from_world` (world: metres, `x` ahead of the body's centre of mass, `y` up; screen:
//! points, `y` down). Vertical motions are multiplied by the exaggeration factors of a [`Look`]
//! (one for the rigid motion, one for the beam's bending), measured from the road or from the
//! truck bed ([`Viewpoint`]); the geometry is drawn to scale.

use egui::emath::RectTransform;
use egui::{Color32, Painter, Pos2, Rect, Shape, Stroke, pos2, vec2};

use crate::physics::{Contact, Model};

use super::bending::{RigidLine, SAMPLES_PER_ELEMENT};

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
    crate::physics::place_name(i, count)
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

/// Where the scene is seen from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Viewpoint {
    /// Standing by the road: every motion drawn as it is.
    #[default]
    Roadside,
    /// Riding on the truck: every motion drawn relative to the truck bed (the body's bounce
    /// and pitch taken out), so the road moves and the beam bends on a still truck.
    Truck,
}

impl Viewpoint {
    /// Its name in a link (`view=truck`).
    pub fn key(self) -> &'static str {
        match self {
            Self::Roadside => "roadside",
            Self::Truck => "truck",
        }
    }

    /// The viewpoint named `key` in a link.
    pub fn of_key(key: &str) -> Option<Self> {
        [Self::Roadside, Self::Truck]
            .into_iter()
            .find(|v| v.key() == key)
    }
}

/// How the motions are drawn: two exaggerations and a viewpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// Factor on the rigid motion: road, body, axles, braces, and the beam's rigid motion on
    /// its braces ([`RigidLine`]).
    pub rigid: f64,
    /// Factor on the beam's elastic deflection about its rigid line.
    pub bending: f64,
    /// Where the scene is seen from.
    pub viewpoint: Viewpoint,
}

impl Look {
    /// Every motion times `factor`, seen from the roadside.
    pub fn uniform(factor: f64) -> Self {
        Self {
            rigid: factor,
            bending: factor,
            viewpoint: Viewpoint::Roadside,
        }
    }
}

/// The motion every drawn motion is measured from: the truck bed's (bounce and pitch of the
/// body) when riding with the truck, else none.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    /// Bounce of the reference, m.
    pub bounce: f64,
    /// Pitch of the reference, rad (nose up).
    pub pitch: f64,
}

impl Reference {
    /// The reference of `viewpoint` for the displacement `z` of `model`.
    pub fn of(model: &Model, z: &[f64], viewpoint: Viewpoint) -> Self {
        match viewpoint {
            Viewpoint::Roadside => Self::default(),
            Viewpoint::Truck => {
                let s = &model.structure;
                let bed = s.dofs.body(s.bed_body(s.beam.length / 2.0));
                let at = |i: usize| z.get(i).copied().unwrap_or(0.0);
                Self {
                    bounce: at(bed.bounce),
                    pitch: at(bed.pitch),
                }
            }
        }
    }

    /// Its vertical motion `d` m ahead of the body's centre of mass, m.
    pub fn at(&self, d: f64) -> f64 {
        self.bounce + d * self.pitch
    }
}

/// The beam coloured by its bending moment: the moment at sample positions and the colour
/// scale.
#[derive(Clone, Copy, Debug)]
pub struct MomentColours<'a> {
    /// Sample positions along the beam, m from its left end, ascending.
    pub xs: &'a [f64],
    /// The bending moment at each of `xs`, N·m.
    pub values: &'a [f64],
    /// Half the span of the colour scale, N·m (±scale are its ends).
    pub scale: f64,
}

/// The colour of a bending moment `t` in units of the colour scale's half span (clamped to
/// ±1): hogging blue, none pale, sagging orange-red.
pub fn moment_colour(t: f64) -> Color32 {
    let t = if t.is_finite() {
        t.clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let zero = [236.0, 222.0, 196.0];
    let end = if t < 0.0 {
        [50.0, 80.0, 175.0]
    } else {
        [205.0, 65.0, 20.0]
    };
    let a = t.abs();
    let c = |k: usize| (zero[k] + a * (end[k] - zero[k])).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The colour of a brace carrying `load` N of compression (static + dynamic) against a static
/// load `statics`: red in tension, else from light (unloaded) to dark blue (twice the static
/// load or more).
pub fn brace_colour(load: f64, statics: f64) -> Color32 {
    if load < 0.0 {
        return TENSION;
    }
    let t = if statics > 0.0 {
        (load / (2.0 * statics)).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let (light, dark) = ([150.0, 190.0, 240.0], [15.0, 45.0, 140.0]);
    let c = |k: usize| (light[k] + t * (dark[k] - light[k])).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The colour of a taut tie-down strap (the orange of cargo webbing).
pub const STRAP: Color32 = Color32::from_rgb(225, 120, 20);

/// A landing's flash at `at`: a yellow ring that widens and fades as `strength` falls from 1.
fn impact_flash(painter: &Painter, at: Pos2, strength: f32, px_per_m: f32) {
    if strength <= 0.0 {
        return;
    }
    let s = strength.clamp(0.0, 1.0);
    let radius = (0.12 + 0.25 * (1.0 - s)) * px_per_m;
    let alpha = (255.0 * s).round() as u8;
    painter.circle_filled(
        at,
        radius,
        Color32::from_rgba_unmultiplied(255, 220, 60, alpha / 3),
    );
    painter.circle_stroke(
        at,
        radius,
        Stroke::new(3.0, Color32::from_rgba_unmultiplied(255, 190, 0, alpha)),
    );
}

/// The colour of a tyre off the road or a brace in tension.
pub const TENSION: Color32 = Color32::from_rgb(230, 40, 40);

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
    /// Each brace's compression, static + dynamic, with its static part, N, front first
    /// (empty: the braces are not coloured by their force).
    pub brace_load: Vec<(f64, f64)>,
    /// The beam coloured by its bending moment (none: plain).
    pub moment: Option<MomentColours<'a>>,
    /// A run whose contacts may open: each contact's gap (tyres front first, then braces), m;
    /// empty for the linear model. A wheel then sits on the road and lifts off by its gap, and
    /// an open brace stands short of the beam by it.
    pub gaps: Vec<f64>,
    /// Each strap's tension (static + dynamic, N) and whether it is slack, in the scenario's
    /// order (missing: at its pretension, taut).
    pub straps: Vec<(f64, bool)>,
    /// How brightly each contact (tyres front first, then braces, then straps) flashes for a
    /// landing just now, 0 to 1.
    pub flash: Vec<f32>,
}

impl Pose<'_> {
    /// `z` with the road flat under every tyre, everything in contact.
    pub fn at_rest(z: &[f64]) -> Pose<'_> {
        Pose {
            z,
            road_under: Vec::new(),
            tyre_off: Vec::new(),
            brace_slack: Vec::new(),
            brace_load: Vec::new(),
            moment: None,
            gaps: Vec::new(),
            straps: Vec::new(),
            flash: Vec::new(),
        }
    }
}

/// Where the beam was drawn, screen points (what a test can measure of the picture).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawn {
    /// The beam's underside, left end to right end.
    pub beam: Vec<Pos2>,
    /// Where each brace holds the beam, front first.
    pub braces: Vec<Pos2>,
    /// Where each brace's spring ends, front first: at the beam, or short of it by an open
    /// brace's gap.
    pub brace_tops: Vec<Pos2>,
    /// Each wheel, front first: its centre, its radius and the road point under it.
    pub wheels: Vec<(Pos2, f32, Pos2)>,
    /// Each strap: where it is anchored to the bed and where it crosses the beam's top.
    pub straps: Vec<(Pos2, Pos2)>,
    /// Each landing's flash: where, and how bright (0 to 1).
    pub flashes: Vec<(Pos2, f32)>,
}

/// A text to place in a drawing: where it may go, in order of preference (a point and the
/// text's corner or edge at it).
#[derive(Clone, Debug)]
pub struct Label {
    /// The text.
    pub text: String,
    /// Font size, points.
    pub size: f32,
    /// Colour.
    pub colour: Color32,
    /// The places it may go, best first.
    pub at: Vec<(Pos2, egui::Align2)>,
}

/// The texts of a drawing, placed so that none covers another: each goes to the first of its
/// places that is inside the bounds and clear of those placed before it, or is left out.
#[derive(Clone, Debug, Default)]
pub struct Labels(Vec<Label>);

impl Labels {
    /// Adds a label, after (below in priority) those already added.
    pub fn push(&mut self, label: Label) {
        self.0.push(label);
    }

    /// Paints the labels inside `bounds`, in the order they were added.
    pub fn paint(self, painter: &Painter, bounds: Rect) {
        let mut placed: Vec<Rect> = Vec::with_capacity(self.0.len());
        for label in self.0 {
            let font = egui::FontId::proportional(label.size);
            let galley = painter.layout_no_wrap(label.text, font, label.colour);
            let size = galley.size();
            let spot = label
                .at
                .iter()
                .map(|(p, a)| a.anchor_size(*p, size))
                .find(|r| {
                    bounds.contains_rect(*r) && placed.iter().all(|q| !q.expand(1.0).intersects(*r))
                });
            if let Some(r) = spot {
                // A pale plate: a point's colour may be the cab's or the road's.
                painter.rect_filled(r.expand(1.5), 3.0, Color32::from_white_alpha(150));
                painter.galley(r.min, galley, label.colour);
                placed.push(r);
            }
        }
    }
}

/// Draws the vehicle (every axle), braces and beam of `model` in `pose` as `look` says, with
/// the observation points in their colours; their names and the braces' loads go into
/// `labels`, for the caller to paint with its own (so that none covers another).
pub fn vehicle(
    painter: &Painter,
    screen_from_world: &RectTransform,
    model: &Model,
    pose: &Pose<'_>,
    look: &Look,
    labels: &mut Labels,
) -> Drawn {
    let to = |x: f64, y: f64| screen_from_world.transform_pos(world(x, y));
    let px_per_m = screen_from_world.scale().x.abs();
    let structure = &model.structure;
    let dofs = &structure.dofs;
    let z = |i: usize| pose.z.get(i).copied().unwrap_or(0.0);
    let reference = Reference::of(model, pose.z, look.viewpoint);
    let ex = look.rigid;
    let body = dofs.body(crate::physics::BodyId::TRUCK);
    let (yv, th) = (z(body.bounce), z(body.pitch));
    let body_at = |d: f64| ex * (yv + d * th - reference.at(d));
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
    let mut wheels = Vec::with_capacity(axles.len());
    for (w, &x) in axles.iter().enumerate() {
        let road_y = ex * (pose.road_under.get(w).copied().unwrap_or(0.0) - reference.at(x));
        // Unilateral contacts: the tyre rolls on the road and lifts off by its gap (its
        // deflection, a few cm, is not exaggerated into the road).
        let centre_y = match pose.gaps.get(w) {
            Some(&gap) => r + road_y + ex * gap,
            None => r + ex * (z(dofs.axle(w)) - reference.at(x)),
        };
        let centre = to(x, centre_y);
        wheels.push((centre, (r as f32) * px_per_m, to(x, road_y)));
        let tyre_colour = if pose.tyre_off.get(w).copied().unwrap_or(false) {
            TENSION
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

    // Beam: its rigid line on the braces times the rigid factor, plus the Hermite curve's
    // elastic deflection about that line times the bending factor.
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
    let line = RigidLine::of(structure);
    let (w_front, w_rear) = (w_at(line.front), w_at(line.rear));
    let beam_y = |x: f64| {
        let rigid = line.at(x, w_front, w_rear);
        let bed = reference.bounce + structure.bed_offset(x) * reference.pitch;
        BEAM_BOTTOM + ex * (rigid - bed) + look.bending * (w_at(x) - rigid)
    };
    let uniform: Vec<f64>;
    let xs: &[f64] = match &pose.moment {
        Some(m) if m.xs.len() >= 2 => m.xs,
        _ => {
            let samples = (SAMPLES_PER_ELEMENT * beam.elements).max(64);
            uniform = (0..=samples)
                .map(|i| beam.length * i as f64 / samples as f64)
                .collect();
            &uniform
        }
    };
    let mut top = Vec::with_capacity(xs.len());
    let mut bottom = Vec::with_capacity(xs.len());
    for &x in xs {
        let y = beam_y(x);
        bottom.push(to(x + offset, y));
        top.push(to(x + offset, y + BEAM_DEPTH));
    }
    // A filled band between the two curves, as a triangle strip, coloured by the moment.
    let mut mesh = egui::Mesh::default();
    let plain = Color32::from_rgb(222, 170, 100);
    for (i, (t, b)) in top.iter().zip(&bottom).enumerate() {
        let fill = match &pose.moment {
            Some(m) if m.xs.len() == xs.len() => {
                let v = m.values.get(i).copied().unwrap_or(0.0);
                moment_colour(v / m.scale.max(f64::MIN_POSITIVE))
            }
            _ => plain,
        };
        mesh.colored_vertex(*t, fill);
        mesh.colored_vertex(*b, fill);
    }
    for i in 0..xs.len().saturating_sub(1) as u32 {
        let k = 2 * i;
        mesh.add_triangle(k, k + 1, k + 2);
        mesh.add_triangle(k + 1, k + 3, k + 2);
    }
    painter.add(Shape::mesh(mesh));
    let edge = Stroke::new(1.5, Color32::from_rgb(120, 80, 30));
    let mut drawn = Drawn {
        beam: bottom.clone(),
        braces: Vec::with_capacity(structure.braces.len()),
        brace_tops: Vec::with_capacity(structure.braces.len()),
        wheels,
        straps: Vec::with_capacity(structure.straps.len()),
        flashes: Vec::new(),
    };
    painter.add(Shape::line(top, edge));
    painter.add(Shape::line(bottom, edge));

    // Braces: springs from the deck to the beam, coloured by their force.
    let mut brace_labels = Vec::with_capacity(structure.braces.len());
    for (i, b) in structure.braces.iter().enumerate() {
        let d = b.body_offset;
        let xb = b.brace.beam_position;
        let from = to(d, BODY_TOP + body_at(d));
        let onto = to(xb + offset, beam_y(xb));
        drawn.braces.push(onto);
        // An open brace stands short of the beam by its gap.
        let top = match pose.gaps.get(structure.contacts.index(Contact::Brace(i))) {
            Some(&gap) if gap > 0.0 => to(xb + offset, beam_y(xb) - ex * gap),
            _ => onto,
        };
        drawn.brace_tops.push(top);
        let load = pose.brace_load.get(i).copied();
        let slack = pose.brace_slack.get(i).copied().unwrap_or(false);
        let colour = match load {
            Some((total, statics)) => brace_colour(total, statics),
            None if slack => TENSION,
            None => Color32::from_rgb(30, 90, 200),
        };
        spring(
            painter,
            from,
            top,
            0.09 * px_per_m,
            5,
            Stroke::new(2.2, colour),
        );
        painter.circle_filled(from, 3.5, colour);
        painter.circle_filled(top, 3.5, colour);
        let (text, text_colour) = match load {
            Some((total, _)) => (
                format!("brace {}: {:.1} kN", i + 1, 1e-3 * total),
                if total < 0.0 { TENSION } else { ink },
            ),
            None => (format!("brace {}", i + 1), colour),
        };
        // Right of the brace, else left of it, else right of it lower down.
        let mid = 0.5 * (from.y + onto.y);
        let gap = 0.12 * px_per_m;
        brace_labels.push(Label {
            text,
            size: 11.0,
            colour: text_colour,
            at: vec![
                (
                    egui::pos2(from.x.max(onto.x) + gap, mid),
                    egui::Align2::LEFT_CENTER,
                ),
                (
                    egui::pos2(from.x.min(onto.x) - gap, mid),
                    egui::Align2::RIGHT_CENTER,
                ),
                (
                    egui::pos2(from.x.max(onto.x) + gap, from.y),
                    egui::Align2::LEFT_BOTTOM,
                ),
            ],
        });
    }

    // Straps: webbing from the bed up and over the beam's top, drawn over the beam; a slack
    // strap dashed and grey.
    for (j, s) in structure.straps.iter().enumerate() {
        let xs = s.strap.beam_position;
        // Down to the deck under its point (the drawn deck, not the model's bed line, which
        // need not lie under the beam), or to the deck's end if the point overhangs it.
        let d = (xs + offset).clamp(rear_end, deck_front);
        let foot = to(d, BODY_TOP + body_at(d));
        let over = to(xs + offset, beam_y(xs) + BEAM_DEPTH);
        let slack = pose.straps.get(j).is_some_and(|&(_, slack)| slack);
        let colour = if slack {
            Color32::from_gray(150)
        } else {
            STRAP
        };
        if slack {
            painter.extend(Shape::dashed_line(
                &[foot, over],
                Stroke::new(2.0, colour),
                5.0,
                4.0,
            ));
        } else {
            painter.line_segment([foot, over], Stroke::new(3.0, colour));
        }
        let cap = vec2(0.07 * px_per_m, 0.0);
        painter.line_segment([over - cap, over + cap], Stroke::new(3.0, colour));
        painter.circle_filled(foot, 3.0, colour);
        drawn.straps.push((foot, over));
    }

    // Landings flash where the contact met: under the wheel, at the brace's top, over a strap.
    for (i, &strength) in pose.flash.iter().enumerate() {
        let at = match structure.contacts.contact(i) {
            Some(Contact::Tyre(w)) => drawn.wheels.get(w).map(|w| w.2),
            Some(Contact::Brace(b)) => drawn.brace_tops.get(b).copied(),
            Some(Contact::Strap(s)) => drawn.straps.get(s).map(|s| s.1),
            None => None,
        };
        if let Some(at) = at
            && strength > 0.0
        {
            impact_flash(painter, at, strength, px_per_m);
            drawn.flashes.push((at, strength));
        }
    }

    // Observation points.
    for (k, point) in model.points.iter().enumerate() {
        let x = point.x;
        let colour = point_colour(k);
        let p = to(x + offset, beam_y(x) + BEAM_DEPTH * 0.5);
        painter.circle(p, 5.0, colour, Stroke::new(1.5, Color32::WHITE));
        // Above the beam, else higher, else below it.
        let above = p + vec2(0.0, -0.1 * px_per_m - 6.0);
        labels.push(Label {
            text: point.name.clone(),
            size: 13.0,
            colour,
            at: vec![
                (above, egui::Align2::CENTER_BOTTOM),
                (above - vec2(0.0, 14.0), egui::Align2::CENTER_BOTTOM),
                (
                    p + vec2(0.0, 0.1 * px_per_m + 8.0),
                    egui::Align2::CENTER_TOP,
                ),
            ],
        });
    }
    // The points' names first: they win a place over the braces'.
    for label in brace_labels {
        labels.push(label);
    }
    drawn
}
