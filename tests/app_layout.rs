//! No text is drawn over another, at the window sizes a class and an engineer use: the app is
//! run at 390 × 844, 853 × 480, 1024 × 576, 1280 × 720, 1600 × 1000 and 1920 × 1080, on every tab, with the default scenario and
//! with the brace-slack warning showing; every text shape the frame paints is collected (egui's
//! output, walked down to the `Shape::Text` galleys and their clip rectangles) and
//!
//! - no two visible texts intersect (by more than 1 point either way);
//! - no text is cut at the left or right edge of its clip rectangle (a caption running off the
//!   panel, a legend clipped by its plot); a text cut at the top or bottom is in a scrolled area;
//! - each tab label is one line (at 1280 × 720 the last one read "Mode s").
#![allow(clippy::unwrap_used)]

use beamride::app::views::plot_views;
use beamride::app::{BeamrideApp, PlotTab, State};
use egui::Rect;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use crate::common;
use common::{PaintedText, harness_of_size, painted_texts};

/// The window sizes, points: a phone, a 1280-pixel screen at 150 % zoom (both with the panels
/// as windows, closed), a class's projector or that screen at 125 % zoom, a laptop, an
/// engineer's screens.
const SIZES: [(f32, f32); 6] = [
    (390.0, 844.0),
    (853.0, 480.0),
    (1024.0, 576.0),
    (1280.0, 720.0),
    (1600.0, 1000.0),
    (1920.0, 1080.0),
];
/// How far two texts may overlap, or a text cross its clip edge, points.
const TOLERANCE: f32 = 1.0;
/// Frames checked on each tab.
const FRAMES: usize = 3;
/// The scenario with the brace-slack warning.
const SLACK: &str = "speed=20&grade=D&k=3e7&contact=point";

/// Where the text fields are: a field scrolls its text, so its text may be cut at its edges.
fn text_fields(h: &Harness<'static, BeamrideApp>) -> Vec<Rect> {
    let single = h.query_all_by_role(Role::TextInput);
    let multi = h.query_all_by_role(Role::MultilineTextInput);
    single.chain(multi).map(|n| n.rect().expand(2.0)).collect()
}

/// What is wrong with the texts of one frame, whose text fields are at `fields`.
fn problems(texts: &[PaintedText], fields: &[Rect]) -> Vec<String> {
    let shown: Vec<&PaintedText> = texts.iter().filter(|t| t.shows()).collect();
    let mut out = Vec::new();
    for (i, a) in shown.iter().enumerate() {
        for b in &shown[i + 1..] {
            let overlap = a.visible_pieces().find_map(|pa| {
                b.visible_pieces().find_map(|pb| {
                    let both = pa.intersect(pb);
                    (both.width() > TOLERANCE && both.height() > TOLERANCE).then_some(both)
                })
            });
            if let Some(both) = overlap {
                out.push(format!(
                    "{:?} at {:?} overlaps {:?} at {:?} by {:.1} × {:.1}",
                    a.text,
                    a.visible(),
                    b.text,
                    b.visible(),
                    both.width(),
                    both.height()
                ));
            }
        }
        let cut_left = a.clip.left() - a.rect.left();
        let cut_right = a.rect.right() - a.clip.right();
        let in_field = fields.iter().any(|f| f.contains(a.visible().center()));
        if (cut_left > TOLERANCE || cut_right > TOLERANCE) && !in_field {
            out.push(format!(
                "{:?} at {:?} is cut by its clip rectangle {:?}",
                a.text, a.rect, a.clip
            ));
        }
    }
    out
}

/// What is wrong with the last frame of `harness`, whose tabs are named `tabs`.
fn frame_problems(harness: &Harness<'static, BeamrideApp>, tabs: &[&str]) -> Vec<String> {
    let texts = painted_texts(&harness.output().shapes);
    // The scene and a plot alone paint a few dozen (the panels of a narrow window are closed).
    assert!(texts.len() > 20, "only {} texts", texts.len());
    for t in &texts {
        // The rows' boxes make up the text's box.
        let rows = t.pieces.iter().fold(Rect::NOTHING, |a, p| a.union(*p));
        assert!(
            t.pieces.is_empty() || (rows.min - t.rect.min).length() < 1.5,
            "{t:?}"
        );
    }
    let mut out = problems(&texts, &text_fields(harness));
    for tab in tabs {
        let label: Vec<_> = texts.iter().filter(|t| t.text == *tab).collect();
        if label.len() != 1 || label[0].rows != 1 || !label[0].shows() {
            out.push(format!("the tab label {tab:?} is not one whole line"));
        }
    }
    out
}

/// Runs `fragment` at each size on each tab and lists what is wrong, as `size tab: problem`.
fn check(fragment: &str, settle: impl Fn(&mut Harness<'static, BeamrideApp>)) -> Vec<String> {
    let names: Vec<(&str, &str)> = plot_views().iter().map(|v| (v.key(), v.name())).collect();
    let tabs: Vec<&str> = names.iter().map(|(_, name)| *name).collect();
    let mut out = Vec::new();
    for (w, h) in SIZES {
        let app = BeamrideApp::from_fragment(fragment);
        assert!(app.message.is_none(), "{:?}", app.message);
        let mut harness = harness_of_size(app, w, h);
        settle(&mut harness);
        for (key, _) in &names {
            harness.state_mut().state.tab = PlotTab::of_key(key).unwrap();
            harness.run_steps(2);
            // A few frames of each tab: the scene moves, and its texts with it.
            for frame in 0..FRAMES {
                harness.run_steps(1);
                let at = format!("{w}×{h} {fragment:?} tab {key} frame {frame}");
                out.extend(
                    frame_problems(&harness, &tabs)
                        .into_iter()
                        .map(|p| format!("{at}: {p}")),
                );
            }
        }
        // Later in the run: the road and the truck have moved on.
        for frame in 0..FRAMES {
            harness.run_steps(20);
            let at = format!("{w}×{h} {fragment:?} later, frame {frame}");
            out.extend(
                frame_problems(&harness, &tabs)
                    .into_iter()
                    .map(|p| format!("{at}: {p}")),
            );
        }
    }
    out
}

fn assert_none(problems: &[String]) {
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn no_text_overlaps_on_any_tab_at_any_size() {
    assert_none(&check("", |h| h.run_steps(10)));
}

#[test]
fn no_text_overlaps_with_the_brace_slack_warning() {
    let warned = |h: &mut Harness<'static, BeamrideApp>| {
        // Play until a brace has gone slack: then a warning line shows for the rest of the run.
        for _ in 0..900 {
            h.run_steps(1);
            if h.state().live.sim().separation().any() {
                break;
            }
        }
        assert!(
            h.state().live.sim().separation().any(),
            "no brace went slack"
        );
        h.run_steps(1);
        let texts = painted_texts(&h.output().shapes);
        assert!(
            texts.iter().any(|t| t.text.starts_with("Warning")),
            "no warning shows"
        );
    };
    assert_none(&check(SLACK, warned));
}

#[test]
fn no_text_overlaps_riding_with_the_truck() {
    assert_none(&check("view=truck&bend=3000&ex=100", |h| h.run_steps(30)));
}

/// Numbers painted right of the y-axis label `axis`, within a plot `half` points high on either
/// side of that label's centre (its value-axis tick labels), with their heights on the screen,
/// by value. The outer 15 points of that span are left out: the time axis's labels sit there.
fn tick_labels(texts: &[PaintedText], axis: &PaintedText, half: f32) -> Vec<(f64, f32)> {
    let centre = axis.rect.center().y;
    let mut labels: Vec<(f64, f32)> = texts
        .iter()
        .filter(|t| {
            t.shows()
                && t.rect.min.x > axis.rect.max.x
                && t.rect.min.x < axis.rect.max.x + 60.0
                && (t.rect.center().y - centre).abs() < half - 15.0
        })
        .filter_map(|t| Some((t.text.replace('−', "-").parse().ok()?, t.rect.center().y)))
        .collect();
    labels.sort_by(|a, b| a.0.total_cmp(&b.0));
    labels
}

/// Both time-history plots label several values on their y axes at 1280 × 720 once the beam
/// swings ±50 mm: egui_plot's default grid steps by tens, and the deflection plot showed only
/// "0" (its 10 mm labels too close to draw, its 100 mm ones outside the range). So they do at
/// 853 × 480 points (a 1280-pixel screen at 150 %), where the scene took the height and left the
/// plots 40 points: the column now scrolls instead.
#[test]
fn the_time_histories_label_several_values() {
    for (w, h) in [(1280.0, 720.0), (853.0, 480.0)] {
        the_time_histories_label_several_values_at(w, h);
    }
}

fn the_time_histories_label_several_values_at(width: f32, height: f32) {
    let mut h = harness_of_size(BeamrideApp::from_fragment(""), width, height);
    h.run_steps(240);
    // Scrolls the column (where it scrolls) by `dy` points, the pointer over the scene.
    let scroll = |h: &mut egui_kittest::Harness<'static, BeamrideApp>, dy: f32| {
        h.hover_at(egui::pos2(0.5 * width, 0.3 * height));
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, dy),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(3);
    };
    // The road plot at the column's top, the deflection plot at its foot (the same frame where
    // the column does not scroll).
    let at_top = painted_texts(&h.output().shapes);
    scroll(&mut h, -1000.0);
    let at_foot = painted_texts(&h.output().shapes);
    let find = |texts: &[PaintedText], names: &[&str]| -> PaintedText {
        texts
            .iter()
            .find(|t| names.contains(&t.text.as_str()))
            .cloned()
            .unwrap_or_else(|| panic!("no {names:?}"))
    };
    // A short plot's axis reads "[mm]" alone.
    let deflection = ["beam deflection [mm]", "[mm]"];
    // The two plots are equally high, one above the other, each centred on its axis label.
    let half = 0.5
        * (find(&at_foot, &deflection).rect.center().y
            - find(&at_foot, &["road [mm]"]).rect.center().y);
    for (texts, names) in [(&at_top, &["road [mm]"][..]), (&at_foot, &deflection[..])] {
        let axis = find(texts, names);
        let labels = tick_labels(texts, &axis, half);
        let sorted: Vec<f64> = labels.iter().map(|l| l.0).collect();
        assert!(
            sorted.len() >= 3,
            "{width}: {:?} labels only {sorted:?}",
            axis.text
        );
        // Evenly stepped: 1, 2 or 5 times a power of ten, 30 to 80 points apart.
        let step = sorted[1] - sorted[0];
        let mantissa = step / 10f64.powf(step.log10().floor());
        assert!(
            [1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9),
            "{:?} steps {step}: {sorted:?}",
            axis.text
        );
        for w in labels.windows(2) {
            let apart = (w[1].1 - w[0].1).abs();
            assert!(
                (30.0..=81.0).contains(&apart),
                "{:?}: {labels:?}",
                axis.text
            );
        }
        for w in sorted.windows(2) {
            assert!((w[1] - w[0] - step).abs() < 1e-9 * step, "{sorted:?}");
        }
    }
}

/// At 125 % and 150 % browser zoom on a 1280 × 720 screen (1024 × 576 and 853 × 480 points) the
/// side panels leave the scene at least 40 % of the window's width (it was 13 % at 150 %); from
/// 1000 points down they float over it.
#[test]
fn the_scene_keeps_its_room_when_zoomed() {
    // The scene's height, points, at least: at the narrowest width with the panels beside it
    // its legend takes three rows.
    for (w, h, high) in [
        (1001.0, 600.0, 70.0),
        (1024.0, 576.0, 100.0),
        (853.0, 480.0, 100.0),
        (1280.0, 720.0, 100.0),
    ] {
        let harness = harness_of_size(BeamrideApp::new(State::default()), w, h);
        let world = harness.state().scene().world_rect().unwrap();
        assert!(
            world.width() >= 0.4 * w && world.height() >= high,
            "{w}×{h}: the scene is {:.0} × {:.0}",
            world.width(),
            world.height()
        );
    }
}

/// Every row of the side panels shows whole, from the narrowest window that has them beside
/// the scene up, in windows tall enough to show all of both (with the brace-slack warnings,
/// the readouts' longest texts): at 125 % zoom the readouts' table ran under the scene, its
/// names and the time-run column hidden, and the controls' labels were cut.
#[test]
fn the_side_panels_show_every_row_whole() {
    let mut out = Vec::new();
    for w in [1001.0, 1024.0, 1280.0] {
        let mut h = harness_of_size(BeamrideApp::from_fragment(SLACK), w, 2400.0);
        h.run_steps(10);
        let texts = painted_texts(&h.output().shapes);
        assert!(
            texts.iter().any(|t| t.text == "P(sign change)"),
            "the static loads show"
        );
        out.extend(
            problems(&texts, &text_fields(&h))
                .into_iter()
                .map(|p| format!("{w}: {p}")),
        );
    }
    assert_none(&out);
}

/// Below 1000 points the panels are windows over the scene, opened from the top bar; each
/// shows its rows whole (150 % zoom on a 1280 × 720 screen, a phone).
#[test]
fn the_narrow_windows_show_every_row_whole() {
    let mut out = Vec::new();
    for (w, height) in [(853.0, 480.0), (390.0, 844.0)] {
        for controls in [true, false] {
            let mut h = harness_of_size(BeamrideApp::from_fragment(SLACK), w, height);
            h.state_mut().show_controls = controls;
            h.state_mut().show_readouts = !controls;
            h.run_steps(10);
            let texts = painted_texts(&h.output().shapes);
            let shown = if controls { "speed [m/s]" } else { "time run" };
            assert!(
                texts.iter().any(|t| t.text == shown && t.shows()),
                "{w}: the window shows {shown:?}"
            );
            // Over the scene, a window's texts cover the scene's: only cut texts count.
            out.extend(
                problems(&texts, &text_fields(&h))
                    .into_iter()
                    .filter(|p| p.contains("is cut"))
                    .map(|p| format!("{w}×{height}: {p}")),
            );
        }
    }
    assert_none(&out);
}

/// At 150 % zoom on a 1280 × 720 screen both windows fit side by side: the controls open at
/// the left, the readouts at the right (they opened one over the other). A window is at most
/// 360 points wide, its title centred on it.
#[test]
fn the_narrow_windows_open_side_by_side_where_they_fit() {
    let mut h = harness_of_size(BeamrideApp::from_fragment(""), 853.0, 480.0);
    h.state_mut().show_controls = true;
    h.state_mut().show_readouts = true;
    h.run_steps(3);
    let texts = painted_texts(&h.output().shapes);
    let title = |name: &str| {
        texts
            .iter()
            // The window's title, not the top bar's switch of the same name.
            .find(|t| t.text == name && t.shows() && t.rect.top() > 40.0)
            .unwrap_or_else(|| panic!("no window {name:?}"))
            .rect
            .center()
            .x
    };
    let (controls, readouts) = (title("Controls"), title("Readouts"));
    assert!(
        readouts - controls >= 360.0,
        "centred at {controls} and {readouts}"
    );
    assert!(readouts + 180.0 <= 853.0, "centred at {readouts}");
}

/// On a phone the two windows would lie one over the other: opening one from the top bar
/// closes the other. At 150 % zoom, where they sit side by side, both stay open.
#[test]
fn on_a_phone_the_top_bar_opens_one_window_at_a_time() {
    for (w, h, both) in [(390.0, 844.0, false), (853.0, 480.0, true)] {
        let mut harness = harness_of_size(BeamrideApp::from_fragment(""), w, h);
        common::switch(&harness, "Controls").click();
        harness.run_steps(2);
        assert!(harness.state().show_controls, "{w}: the controls open");
        common::switch(&harness, "Readouts").click();
        harness.run_steps(2);
        let app = harness.state();
        assert!(app.show_readouts, "{w}: the readouts open");
        assert_eq!(app.show_controls, both, "{w}: the controls stay open");
    }
}

/// The scene's warning after braces went slack, at the projector's 1024 × 576, in plain words:
/// how many times and for what share of the time, not steps, with no zero counts, wrapped
/// rather than cut; in a run whose contacts separate it says the beam lifted off instead of
/// that a brace went slack.
#[test]
fn the_slack_warning_counts_times_in_plain_words() {
    for (fragment, says, never) in [
        (SLACK, "went slack", "lifted off"),
        (
            "speed=20&grade=D&k=3e7&contact=point&run.nonlinear=true",
            "lifted off",
            "went slack",
        ),
    ] {
        let mut h = harness_of_size(BeamrideApp::from_fragment(fragment), 1024.0, 576.0);
        let mut summary = None;
        for _ in 0..900 {
            h.run_steps(1);
            let texts = painted_texts(&h.output().shapes);
            if let Some(t) = texts.iter().find(|t| t.text.contains("in the last")) {
                summary = Some(t.clone());
                break;
            }
        }
        let Some(t) = summary else {
            panic!("{fragment}: no summary of the separations showed");
        };
        let text = &t.text;
        assert!(text.starts_with("Warning: in the last"), "{text}");
        assert!(text.contains(says) && !text.contains(never), "{text}");
        assert!(text.contains("of the time)"), "{text}");
        for word in ["steps", " 0 times", "(0 %", "/"] {
            assert!(!text.contains(word), "{fragment}: {word:?} in {text}");
        }
        assert!(!t.elided, "{fragment}: cut short: {text}");
        let counts = h
            .state()
            .live
            .sim()
            .separation()
            .brace_slack_episodes
            .clone();
        assert!(counts.iter().any(|&n| n > 0), "{counts:?}");
    }
}

/// A note (here a link's bad entry) covers neither the scene's status line nor its warnings, at
/// the projector's size and on a phone.
#[test]
fn a_note_leaves_the_status_line_in_view() {
    for (w, h) in [(1024.0, 576.0), (1280.0, 720.0), (390.0, 844.0)] {
        let mut harness = harness_of_size(BeamrideApp::from_fragment("speed=fast"), w, h);
        harness.run_steps(3);
        let texts = painted_texts(&harness.output().shapes);
        let note = texts.iter().find(|t| t.text.starts_with("Note:")).unwrap();
        let status = texts.iter().find(|t| t.text.starts_with("t = ")).unwrap();
        assert!(
            !note.rect.expand(4.0).intersects(status.rect),
            "{w}×{h}: the note {:?} covers the status line {:?}",
            note.rect,
            status.rect
        );
    }
}
