//! Drawing a vehicle of any number of bodies and axles, its braces, straps and beam, from the
//! model: each body is a deck between its ends (the first one with a cab ahead of its front
//! axle), each axle a wheel on its suspension under its own body's deck, each hitch a plate on
//! the towing deck. Positions are the vehicle frame's (m ahead of the first body's centre of
//! mass); heights are drawn to scale, motions times the [`Look`]'s factors.

use egui::emath::RectTransform;
use egui::{Color32, Painter, Pos2, Shape, Stroke, vec2};

use crate::physics::{BodyId, Contact, Model};

use super::bending::{RigidLine, SAMPLES_PER_ELEMENT};
use super::draw::{
    Drawn, Label, Labels, Look, Pose, Reference, STRAP, TENSION, WORLD, brace_colour, damper,
    impact_flash, moment_colour, point_colour, spring, world,
};

/// Underside of a body's deck (chassis) at rest, m above the road.
const BODY_BOTTOM: f64 = 1.2;
/// Top of a deck, where the braces start, m.
const BODY_TOP: f64 = 1.5;
/// Depth of a deck, m.
const DECK_DEPTH: f64 = BODY_TOP - BODY_BOTTOM;
/// How high a hitched trailer's deck rides over the deck it rests on (the fifth wheel's
/// plate), m.
const FIFTH_WHEEL: f64 = 0.1;
/// Length of a drawn brace at rest, m: the beam's underside is this far above the highest deck
/// a brace stands on.
const BRACE_LENGTH: f64 = 0.5;
/// Drawn depth of the beam, m.
const BEAM_DEPTH: f64 = 0.2;
/// Overhang of the first body's deck behind its rearmost axle, m.
const REAR_OVERHANG: f64 = 1.0;
/// The cab: where it starts ahead of the first body's front axle, its length and its height,
/// m (the paper's truck has its cab at 3.55 m, its front axle at 0.519 × 4.27 m).
const CAB: (f64, f64, f64) = (3.55 - 0.519 * 4.27, 1.4, 2.9);
/// Height of an axle group's walking beam at rest, m (between the wheels' tops and the deck).
const GROUP_BEAM: f64 = 0.85;
/// Depth of a drawn walking beam, m.
const GROUP_DEPTH: f64 = 0.08;
/// Room left around a long vehicle in its world window, m: behind and ahead.
const MARGINS: (f64, f64) = (1.2, 0.65);

/// Height of the axle centres at rest: the tyre radius, m.
fn axle_height(model: &Model) -> f64 {
    model.scenario.contact.tyre_radius
}

/// Where the beam's left end sits in the vehicle frame, m: the braces' beam points are placed
/// over their body points on average (the distances may differ; the braces lean).
pub fn beam_offset(model: &Model) -> f64 {
    let s = &model.structure;
    let sum: f64 = s
        .braces
        .iter()
        .map(|b| centre(model, b.body) + b.body_offset - b.brace.beam_position)
        .sum();
    sum / s.braces.len().max(1) as f64
}

/// Body `body`'s centre of mass in the vehicle frame, m.
fn centre(model: &Model, body: BodyId) -> f64 {
    model.structure.vehicle.params.body_inertia(body.0).2
}

/// One body as drawn: its deck between two places of the vehicle frame, at two heights, with
/// the cab's start when it carries the cab.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Deck {
    body: BodyId,
    rear: f64,
    front: f64,
    bottom: f64,
    cab: Option<f64>,
}

impl Deck {
    fn top(&self) -> f64 {
        self.bottom + DECK_DEPTH
    }
}

/// Every body's deck, first body first. The first carries the cab, ahead of its front axle,
/// and reaches back past its rearmost axle; a trailer spans its ends, a hitched one riding on
/// the deck of the body it is coupled to.
fn decks(model: &Model) -> Vec<Deck> {
    let v = &model.structure.vehicle.params;
    let on = |b: usize| {
        (0..v.axles.len())
            .filter(move |&i| v.axle_body(i) == b)
            .map(|i| v.axles[i].position)
    };
    let front_axle = on(0).next().unwrap_or(0.0);
    let rear_axle = on(0).next_back().unwrap_or(0.0);
    let cab = front_axle + CAB.0;
    let mut out = vec![Deck {
        body: BodyId(0),
        rear: rear_axle - REAR_OVERHANG,
        front: cab - 0.05,
        bottom: BODY_BOTTOM,
        cab: Some(cab),
    }];
    for (k, t) in v.trailers.iter().enumerate() {
        let bottom = match &t.hitch {
            Some(h) => {
                let towing = v.body_index(&h.to).unwrap_or(0);
                out[towing].top() + FIFTH_WHEEL
            }
            None => BODY_BOTTOM,
        };
        out.push(Deck {
            body: BodyId(k + 1),
            rear: t.rear,
            front: t.front,
            bottom,
            cab: None,
        });
    }
    out
}

/// Underside of the beam at rest, m: a brace's length above the highest deck a brace stands
/// on (2 m on the paper's truck).
fn beam_bottom(model: &Model, decks: &[Deck]) -> f64 {
    model
        .structure
        .braces
        .iter()
        .map(|b| decks[b.body.0].top())
        .fold(BODY_TOP, f64::max)
        + BRACE_LENGTH
}

/// The world window a scene of `model` shows, m (`x` from, `x` to, `y` from, `y` to): the
/// paper's for a vehicle of one body, else wide enough for every deck and the beam.
pub fn world_of(model: &Model) -> [f64; 4] {
    if model.structure.vehicle.params.trailers.is_empty() {
        return WORLD;
    }
    let decks = decks(model);
    let offset = beam_offset(model);
    let length = model.structure.beam.length;
    let rear = decks.iter().map(|d| d.rear).fold(offset, f64::min);
    let front = decks
        .iter()
        .map(|d| d.cab.map_or(d.front, |c| c + CAB.1))
        .fold(offset + length, f64::max);
    let top = WORLD[3] + (beam_bottom(model, &decks) - BODY_TOP - BRACE_LENGTH);
    [rear - MARGINS.0, front + MARGINS.1, WORLD[2], top]
}

/// Draws the vehicle (every body and axle), braces and beam of `model` in `pose` as `look`
/// says, with the observation points in their colours; their names and the braces' loads go
/// into `labels`, for the caller to paint with its own (so that none covers another).
pub fn vehicle(
    painter: &Painter,
    screen_from_world: &RectTransform,
    model: &Model,
    pose: &Pose<'_>,
    look: &Look,
    labels: &mut Labels,
) -> Drawn {
    let structure = &model.structure;
    let nb = structure.dofs.beam;
    let w_at = |x: f64| {
        if pose.z.len() >= nb {
            structure.beam.deflection(&pose.z[..nb], x)
        } else {
            0.0
        }
    };
    let line = RigidLine::of(structure);
    let decks = decks(model);
    let scene = Scene {
        painter,
        screen_from_world,
        model,
        pose,
        look,
        reference: Reference::of(model, pose.z, look.viewpoint),
        px_per_m: screen_from_world.scale().x.abs(),
        offset: beam_offset(model),
        beam_bottom: beam_bottom(model, &decks),
        ends: (w_at(line.front), w_at(line.rear)),
        line,
        decks,
    };
    scene.bodies();
    let wheels = scene.wheels();
    scene.groups();
    let mut drawn = scene.beam(wheels);
    let brace_labels = scene.braces(&mut drawn);
    scene.straps(&mut drawn);
    scene.flashes(&mut drawn);
    scene.points(labels);
    // The points' names first: they win a place over the braces'.
    for label in brace_labels {
        labels.push(label);
    }
    drawn
}

const INK: Color32 = Color32::from_gray(40);

/// What every part of the drawing needs.
struct Scene<'a> {
    painter: &'a Painter,
    screen_from_world: &'a RectTransform,
    model: &'a Model,
    pose: &'a Pose<'a>,
    look: &'a Look,
    reference: Reference,
    decks: Vec<Deck>,
    px_per_m: f32,
    /// [`beam_offset`].
    offset: f64,
    /// [`beam_bottom`].
    beam_bottom: f64,
    /// The beam's rigid line on its braces, and its deflection at the line's two ends.
    line: RigidLine,
    ends: (f64, f64),
}

impl Scene<'_> {
    fn to(&self, x: f64, y: f64) -> Pos2 {
        self.screen_from_world.transform_pos(world(x, y))
    }

    fn z(&self, i: usize) -> f64 {
        self.pose.z.get(i).copied().unwrap_or(0.0)
    }

    /// The drawn vertical motion of body `body`'s point at `x` (vehicle frame), m.
    fn body_at(&self, body: BodyId, x: f64) -> f64 {
        let d = self.model.structure.dofs.body(body);
        let c = centre(self.model, body);
        self.look.rigid * (self.z(d.bounce) + (x - c) * self.z(d.pitch) - self.reference.at(x))
    }

    /// Where the beam's underside is drawn at `x` (m from its left end), m, and its parts: the
    /// rigid line on the braces times the rigid factor, plus the Hermite curve's elastic
    /// deflection about that line times the bending factor.
    fn beam_y(&self, x: f64) -> f64 {
        let s = &self.model.structure;
        let nb = s.dofs.beam;
        let w = if self.pose.z.len() >= nb {
            s.beam.deflection(&self.pose.z[..nb], x)
        } else {
            0.0
        };
        let rigid = self.line.at(x, self.ends.0, self.ends.1);
        // The bed under the point: the braces' body line on one body, the beam's own place over
        // the road between two.
        let (front, rear) = (&s.braces[0], &s.braces[s.braces.len() - 1]);
        let bed = if front.body == rear.body {
            self.reference.bounce + s.bed_offset(x) * self.reference.pitch
        } else {
            self.reference.at(x + self.offset)
        };
        self.beam_bottom + self.look.rigid * (rigid - bed) + self.look.bending * (w - rigid)
    }

    /// The drawn vertical motion of axle group `g`'s walking beam at `x` (vehicle frame), m.
    fn group_at(&self, g: usize, x: f64) -> f64 {
        let d = self.model.structure.dofs.group(g);
        let c = self.model.structure.vehicle.params.groups[g].position;
        self.look.rigid * (self.z(d.bounce) + (x - c) * self.z(d.pitch) - self.reference.at(x))
    }

    /// Each axle group: its walking beam across its axles, and the spring from its pivot up to
    /// its body's deck.
    fn groups(&self) {
        let v = &self.model.structure.vehicle.params;
        for (g, group) in v.groups.iter().enumerate() {
            let xs: Vec<f64> = v.group_axles(g).map(|i| v.axles[i].position).collect();
            let (x0, x1) = (
                xs.iter().copied().fold(f64::INFINITY, f64::min) - 0.25,
                xs.iter().copied().fold(f64::NEG_INFINITY, f64::max) + 0.25,
            );
            let corner = |x: f64, y: f64| self.to(x, y + self.group_at(g, x));
            self.painter.add(Shape::convex_polygon(
                vec![
                    corner(x0, GROUP_BEAM),
                    corner(x1, GROUP_BEAM),
                    corner(x1, GROUP_BEAM + GROUP_DEPTH),
                    corner(x0, GROUP_BEAM + GROUP_DEPTH),
                ],
                Color32::from_gray(90),
                Stroke::new(1.0, INK),
            ));
            let body = BodyId(v.group_body(g));
            let x = group.position;
            let deck = self.decks[body.0].bottom + self.body_at(body, x);
            let pivot = self.to(x, GROUP_BEAM + GROUP_DEPTH + self.group_at(g, x));
            self.painter.circle_filled(pivot, 3.5, INK);
            spring(
                self.painter,
                pivot,
                self.to(x, deck),
                0.08 * self.px_per_m,
                4,
                Stroke::new(1.8, INK),
            );
        }
    }

    /// A polygon of a body, its corners as (vehicle frame, height at rest).
    fn body_polygon(&self, body: BodyId, corners: &[(f64, f64)], fill: Color32, stroke: Stroke) {
        let points: Vec<Pos2> = corners
            .iter()
            .map(|&(x, y)| self.to(x, y + self.body_at(body, x)))
            .collect();
        self.painter
            .add(Shape::convex_polygon(points, fill, stroke));
    }

    /// Each body's deck (and the first's cab), the first body first so that a hitched
    /// trailer's deck covers the tractor's, and each hitch's plate.
    fn bodies(&self) {
        let thin = Stroke::new(1.5, INK);
        for d in self.decks.iter() {
            self.body_polygon(
                d.body,
                &[
                    (d.rear, d.bottom),
                    (d.front, d.bottom),
                    (d.front, d.top()),
                    (d.rear, d.top()),
                ],
                Color32::from_rgb(120, 130, 145),
                thin,
            );
            if let Some(c0) = d.cab {
                let (c1, ch) = (c0 + CAB.1, CAB.2);
                self.body_polygon(
                    d.body,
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
                self.body_polygon(
                    d.body,
                    &[
                        (c1 - 0.45, ch - 0.1),
                        (c1 - 0.12, ch - 0.45),
                        (c1 - 0.12, ch - 0.8),
                        (c1 - 0.5, ch - 0.8),
                    ],
                    Color32::from_rgb(190, 220, 240),
                    Stroke::NONE,
                );
            }
        }
        // The hitches: a plate on the towing deck, under the towed one.
        let v = &self.model.structure.vehicle.params;
        for (_, towing, h) in v.hitches() {
            let d = self.decks[towing];
            let (x0, x1) = (h.position - 0.4, h.position + 0.4);
            self.body_polygon(
                d.body,
                &[
                    (x0, d.top()),
                    (x1, d.top()),
                    (x1, d.top() + FIFTH_WHEEL),
                    (x0, d.top() + FIFTH_WHEEL),
                ],
                Color32::from_gray(60),
                Stroke::NONE,
            );
        }
    }

    /// Wheels, tyre springs, footprints and suspensions, front first: each returned as its
    /// centre, radius and the road point under it.
    fn wheels(&self) -> Vec<(Pos2, f32, Pos2)> {
        let model = self.model;
        let dofs = &model.structure.dofs;
        let vehicle = &model.structure.vehicle;
        let (ex, px_per_m) = (self.look.rigid, self.px_per_m);
        let r = axle_height(model);
        let lc = model.contact_length();
        let mut wheels = Vec::with_capacity(vehicle.axles().len());
        for (w, axle) in vehicle.axles().iter().enumerate() {
            let x = axle.position;
            let road_y =
                ex * (self.pose.road_under.get(w).copied().unwrap_or(0.0) - self.reference.at(x));
            // Unilateral contacts: the tyre rolls on the road and lifts off by its gap (its
            // deflection, a few cm, is not exaggerated into the road).
            let centre_y = match self.pose.gaps.get(w) {
                Some(&gap) => r + road_y + ex * gap,
                None => r + ex * (self.z(dofs.axle(w)) - self.reference.at(x)),
            };
            let centre = self.to(x, centre_y);
            wheels.push((centre, (r as f32) * px_per_m, self.to(x, road_y)));
            let tyre_colour = if self.pose.tyre_off.get(w).copied().unwrap_or(false) {
                TENSION
            } else {
                INK
            };
            let p = self.painter;
            p.circle(
                centre,
                (r as f32) * px_per_m,
                Color32::from_gray(70),
                Stroke::new(2.0, tyre_colour),
            );
            p.circle_filled(
                centre,
                0.45 * (r as f32) * px_per_m,
                Color32::from_gray(150),
            );
            spring(
                p,
                self.to(x, road_y),
                centre,
                0.08 * px_per_m,
                4,
                Stroke::new(1.5, Color32::from_rgb(250, 220, 90)),
            );
            if lc > 0.0 {
                p.line_segment(
                    [self.to(x - 0.5 * lc, road_y), self.to(x + 0.5 * lc, road_y)],
                    Stroke::new(4.0, Color32::from_rgb(250, 200, 40)),
                );
            } else {
                p.circle_filled(self.to(x, road_y), 3.0, Color32::from_rgb(250, 200, 40));
            }
            // Up to the deck of its body, or to its group's walking beam.
            let top = match vehicle.params.axle_group(w) {
                Some(g) => GROUP_BEAM + self.group_at(g, x),
                None => {
                    let body = vehicle.axle_body(w);
                    self.decks[body.0].bottom + self.body_at(body, x)
                }
            };
            spring(
                p,
                self.to(x - 0.18, centre_y + 0.12),
                self.to(x - 0.18, top),
                0.07 * px_per_m,
                5,
                Stroke::new(1.8, INK),
            );
            damper(
                p,
                self.to(x + 0.18, centre_y + 0.12),
                self.to(x + 0.18, top),
                0.05 * px_per_m,
                Stroke::new(1.8, INK),
            );
            p.line_segment(
                [
                    self.to(x - 0.25, centre_y + 0.12),
                    self.to(x + 0.25, centre_y + 0.12),
                ],
                Stroke::new(2.5, INK),
            );
        }
        wheels
    }

    /// The beam as a band coloured by its bending moment; what was drawn, with `wheels`.
    fn beam(&self, wheels: Vec<(Pos2, f32, Pos2)>) -> Drawn {
        let structure = &self.model.structure;
        let beam = &structure.beam;
        let offset = self.offset;
        let uniform: Vec<f64>;
        let xs: &[f64] = match &self.pose.moment {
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
            let y = self.beam_y(x);
            bottom.push(self.to(x + offset, y));
            top.push(self.to(x + offset, y + BEAM_DEPTH));
        }
        // A filled band between the two curves, as a triangle strip, coloured by the moment.
        let mut mesh = egui::Mesh::default();
        let plain = Color32::from_rgb(222, 170, 100);
        for (i, (t, b)) in top.iter().zip(&bottom).enumerate() {
            let fill = match &self.pose.moment {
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
        self.painter.add(Shape::mesh(mesh));
        let edge = Stroke::new(1.5, Color32::from_rgb(120, 80, 30));
        let drawn = Drawn {
            beam: bottom.clone(),
            braces: Vec::with_capacity(structure.braces.len()),
            brace_tops: Vec::with_capacity(structure.braces.len()),
            wheels,
            straps: Vec::with_capacity(structure.straps.len()),
            flashes: Vec::new(),
        };
        self.painter.add(Shape::line(top, edge));
        self.painter.add(Shape::line(bottom, edge));
        drawn
    }

    /// Braces: springs from their body's deck to the beam, coloured by their force; their
    /// labels.
    fn braces(&self, drawn: &mut Drawn) -> Vec<Label> {
        let structure = &self.model.structure;
        let offset = self.offset;
        let (ex, px_per_m) = (self.look.rigid, self.px_per_m);
        let mut labels = Vec::with_capacity(structure.braces.len());
        for (i, b) in structure.braces.iter().enumerate() {
            let d = centre(self.model, b.body) + b.body_offset;
            let xb = b.brace.beam_position;
            let from = self.to(d, self.decks[b.body.0].top() + self.body_at(b.body, d));
            let onto = self.to(xb + offset, self.beam_y(xb));
            drawn.braces.push(onto);
            // An open brace stands short of the beam by its gap.
            let top = match self
                .pose
                .gaps
                .get(structure.contacts.index(Contact::Brace(i)))
            {
                Some(&gap) if gap > 0.0 => self.to(xb + offset, self.beam_y(xb) - ex * gap),
                _ => onto,
            };
            drawn.brace_tops.push(top);
            let load = self.pose.brace_load.get(i).copied();
            let slack = self.pose.brace_slack.get(i).copied().unwrap_or(false);
            let colour = match load {
                Some((total, statics)) => brace_colour(total, statics),
                None if slack => TENSION,
                None => Color32::from_rgb(30, 90, 200),
            };
            spring(
                self.painter,
                from,
                top,
                0.09 * px_per_m,
                5,
                Stroke::new(2.2, colour),
            );
            self.painter.circle_filled(from, 3.5, colour);
            self.painter.circle_filled(top, 3.5, colour);
            let (text, text_colour) = match load {
                Some((total, _)) => (
                    format!("brace {}: {:.1} kN", i + 1, 1e-3 * total),
                    if total < 0.0 { TENSION } else { INK },
                ),
                None => (format!("brace {}", i + 1), colour),
            };
            // Right of the brace, else left of it, else right of it lower down.
            let mid = 0.5 * (from.y + onto.y);
            let gap = 0.12 * px_per_m;
            labels.push(Label {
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
        labels
    }

    /// Straps: webbing from the bed up and over the beam's top, drawn over the beam; a slack
    /// strap dashed and grey.
    fn straps(&self, drawn: &mut Drawn) {
        let structure = &self.model.structure;
        let offset = self.offset;
        for (j, s) in structure.straps.iter().enumerate() {
            let xs = s.strap.beam_position;
            // Down to its body's deck under its point (the drawn deck, not the model's bed
            // line, which need not lie under the beam), or to the deck's end if the point
            // overhangs it.
            let deck = self.decks[s.body.0];
            let d = (xs + offset).clamp(deck.rear, deck.front);
            let foot = self.to(d, deck.top() + self.body_at(s.body, d));
            let over = self.to(xs + offset, self.beam_y(xs) + BEAM_DEPTH);
            let slack = self.pose.straps.get(j).is_some_and(|&(_, slack)| slack);
            let colour = if slack {
                Color32::from_gray(150)
            } else {
                STRAP
            };
            if slack {
                self.painter.extend(Shape::dashed_line(
                    &[foot, over],
                    Stroke::new(2.0, colour),
                    5.0,
                    4.0,
                ));
            } else {
                self.painter
                    .line_segment([foot, over], Stroke::new(3.0, colour));
            }
            let cap = vec2(0.07 * self.px_per_m, 0.0);
            self.painter
                .line_segment([over - cap, over + cap], Stroke::new(3.0, colour));
            self.painter.circle_filled(foot, 3.0, colour);
            drawn.straps.push((foot, over));
        }
    }

    /// Landings flash where the contact met: under the wheel, at the brace's top, over a strap.
    fn flashes(&self, drawn: &mut Drawn) {
        let structure = &self.model.structure;
        for (i, &strength) in self.pose.flash.iter().enumerate() {
            let at = match structure.contacts.contact(i) {
                Some(Contact::Tyre(w)) => drawn.wheels.get(w).map(|w| w.2),
                Some(Contact::Brace(b)) => drawn.brace_tops.get(b).copied(),
                Some(Contact::Strap(s)) => drawn.straps.get(s).map(|s| s.1),
                None => None,
            };
            if let Some(at) = at
                && strength > 0.0
            {
                impact_flash(self.painter, at, strength, self.px_per_m);
                drawn.flashes.push((at, strength));
            }
        }
    }

    /// The observation points in their colours, their names into `labels`.
    fn points(&self, labels: &mut Labels) {
        let offset = self.offset;
        for (k, point) in self.model.points.iter().enumerate() {
            let x = point.x;
            let colour = point_colour(k);
            let p = self.to(x + offset, self.beam_y(x) + BEAM_DEPTH * 0.5);
            self.painter
                .circle(p, 5.0, colour, Stroke::new(1.5, Color32::WHITE));
            // Above the beam, else higher, else below it.
            let above = p + vec2(0.0, -0.1 * self.px_per_m - 6.0);
            labels.push(Label {
                text: point.name.clone(),
                size: 13.0,
                colour,
                at: vec![
                    (above, egui::Align2::CENTER_BOTTOM),
                    (above - vec2(0.0, 14.0), egui::Align2::CENTER_BOTTOM),
                    (
                        p + vec2(0.0, 0.1 * self.px_per_m + 8.0),
                        egui::Align2::CENTER_TOP,
                    ),
                ],
            });
        }
    }
}
