//! What the headless UI tests and the CLI tests share.
// Each test file uses a part of this.
#![allow(dead_code, clippy::unwrap_used)]

use std::process::Command;

use beamride::app::BeamrideApp;
use beamride::physics::{ContactModel, RoadClass, Scenario};
use egui::epaint::{ClippedShape, Shape};
use egui::{Rect, vec2};
use egui_kittest::Harness;
use serde_json::Value;

/// The whole app in a 1600 × 1200 headless window, two frames in (the first builds the layout,
/// the second shows it settled).
pub fn harness(app: BeamrideApp) -> Harness<'static, BeamrideApp> {
    harness_of_size(app, 1600.0, 1200.0)
}

/// The whole app in a `width` × `height` headless window, two frames in.
pub fn harness_of_size(app: BeamrideApp, width: f32, height: f32) -> Harness<'static, BeamrideApp> {
    let mut h = Harness::builder()
        .with_size(vec2(width, height))
        .build_ui_state(|ui, app: &mut BeamrideApp| app.frame(ui, 1.0 / 60.0), app);
    h.run_steps(2);
    h
}

/// A text the frame painted.
#[derive(Clone, Debug)]
pub struct PaintedText {
    /// Its characters.
    pub text: String,
    /// Its glyphs' bounding box on the screen, points.
    pub rect: Rect,
    /// The glyphs' bounding box of each of its rows on the screen (one box for a rotated text),
    /// points: a text wrapped after others on a line starts right of them, so its rows, not its
    /// whole box, are what may not overlap.
    pub pieces: Vec<Rect>,
    /// The rectangle it is clipped to.
    pub clip: Rect,
    /// Rows it was laid out in.
    pub rows: usize,
    /// Whether it was cut short ("…").
    pub elided: bool,
}

impl PaintedText {
    /// The part of it that shows: its box cut to its clip rectangle.
    pub fn visible(&self) -> Rect {
        self.rect.intersect(self.clip)
    }

    /// Whether any of it shows.
    pub fn shows(&self) -> bool {
        let v = self.visible();
        v.width() > 0.0 && v.height() > 0.0
    }

    /// The parts of its rows that show.
    pub fn visible_pieces(&self) -> impl Iterator<Item = Rect> + '_ {
        self.pieces
            .iter()
            .map(|p| p.intersect(self.clip))
            .filter(|p| p.width() > 0.0 && p.height() > 0.0)
    }
}

fn collect(shape: &Shape, clip: Rect, out: &mut Vec<PaintedText>) {
    match shape {
        Shape::Vec(shapes) => {
            for s in shapes {
                collect(s, clip, out);
            }
        }
        Shape::Text(t) => {
            let text = t.galley.text().to_owned();
            if text.trim().is_empty() {
                return;
            }
            let rect = t.visual_bounding_rect();
            let pieces = if t.angle == 0.0 {
                t.galley
                    .rows
                    .iter()
                    .map(|r| {
                        r.row
                            .visuals
                            .mesh_bounds
                            .translate(r.pos.to_vec2() + t.pos.to_vec2())
                    })
                    .filter(|r| r.is_positive())
                    .collect()
            } else {
                vec![rect]
            };
            out.push(PaintedText {
                text,
                rect,
                pieces,
                clip,
                rows: t.galley.rows.len(),
                elided: t.galley.elided,
            });
        }
        _ => {}
    }
}

/// Every non-blank text the last frame painted, in paint order.
pub fn painted_texts(shapes: &[ClippedShape]) -> Vec<PaintedText> {
    let mut out = Vec::new();
    for s in shapes {
        collect(&s.shape, s.clip_rect, &mut out);
    }
    out
}

/// Runs the `beamride` binary with `args`.
pub fn beamride(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_beamride"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs the binary and parses its stdout as JSON, failing with its stderr if it failed.
pub fn json(args: &[&str]) -> Value {
    let out = beamride(args);
    assert!(
        out.status.success(),
        "beamride {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Grade D at 20 m/s on soft (3e7 N/m) braces with point contact: braces that go slack.
pub fn rough() -> Scenario {
    let mut s = Scenario::default();
    s.road.grade = RoadClass::D;
    s.run.speed = 20.0;
    s.set_brace_stiffness(3e7);
    s.contact.model = ContactModel::Point;
    s
}

/// The top bar's switch of the narrow layout's window `name` (the window's title reads the
/// same, as a label).
pub fn switch<'a>(h: &'a Harness<'static, BeamrideApp>, name: &'a str) -> egui_kittest::Node<'a> {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable;
    h.get_by(|n| n.label().as_deref() == Some(name) && n.role() == Role::Button)
}

/// The texts the next frame paints.
pub fn texts(h: &mut Harness<'static, BeamrideApp>) -> Vec<String> {
    h.run_steps(1);
    painted_texts(&h.output().shapes)
        .into_iter()
        .map(|t| t.text)
        .collect()
}

/// A primary-button press and release at `at` (where the pointer already is), a frame each.
pub fn click_at(h: &mut Harness<'static, BeamrideApp>, at: egui::Pos2) {
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
}
