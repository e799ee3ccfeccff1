//! Drawing the truck, braces, beam and road with egui's painter, through one named transform
//! `screen_from_world` (world: metres, `x` ahead of the body's centre of mass, `y` up; screen:
//! points, `y` down). Vertical motions are multiplied by the exaggeration factors of a [`Look`]
//! (one for the rigid motion, one for the beam's bending), measured from the road or from the
//! truck bed ([`Viewpoint`]); the geometry is drawn to scale.

use egui::emath::RectTransform;
use egui::{Color32, Painter, Pos2, Rect, Shape, Stroke, pos2, vec2};

use crate::physics::Model;

/// The world window the scene shows for the paper's truck, m: `x` from, `x` to, `y` from, `y`
/// to (a longer vehicle widens it: [`super::draw_vehicle::world_of`]).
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

/// `screen_from_world` for a screen rectangle and a world window (`x` from, `x` to, `y` from,
/// `y` to, m): equal scale on both axes, the window centred and fitted.
pub fn screen_from_world(screen: Rect, window: [f64; 4]) -> RectTransform {
    let [x0, x1, y0, y1] = window;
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
/// body the beam rides on) when riding with the truck, else none.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    /// Bounce of the reference, m.
    pub bounce: f64,
    /// Pitch of the reference, rad (nose up).
    pub pitch: f64,
    /// Where the reference body's centre of mass is in the vehicle frame, m.
    pub centre: f64,
}

impl Reference {
    /// The reference of `viewpoint` for the displacement `z` of `model`.
    pub fn of(model: &Model, z: &[f64], viewpoint: Viewpoint) -> Self {
        match viewpoint {
            Viewpoint::Roadside => Self::default(),
            Viewpoint::Truck => {
                let s = &model.structure;
                let body = s.bed_body(s.beam.length / 2.0);
                let bed = s.dofs.body(body);
                let at = |i: usize| z.get(i).copied().unwrap_or(0.0);
                Self {
                    bounce: at(bed.bounce),
                    pitch: at(bed.pitch),
                    centre: s.vehicle.params.body_inertia(body.0).2,
                }
            }
        }
    }

    /// Its vertical motion at `x` in the vehicle frame (m ahead of the first body's centre of
    /// mass), m.
    pub fn at(&self, x: f64) -> f64 {
        self.bounce + (x - self.centre) * self.pitch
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
pub fn impact_flash(painter: &Painter, at: Pos2, strength: f32, px_per_m: f32) {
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
