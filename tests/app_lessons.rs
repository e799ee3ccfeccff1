//! Headless UI tests of the app as a teaching instrument: the lessons (every link reads; the
//! menu opens one, its scenario and its paragraph, until dismissed), the presentation (the F
//! key's full scene hides the panels and the top bar, Escape and the button bring them back, a
//! text field keeps its letters; the light theme and the UI scale reach egui; a link and a
//! saved session keep them) and the phone layout (at 390 × 844 the panels start hidden, the
//! scene fills the width, the top bar's switches open them).
#![allow(clippy::unwrap_used)]

use beamride::app::fragment::{from_fragment, to_fragment};
use beamride::app::lessons::LESSONS;
use beamride::app::motion_scale::GAP_LIMIT;
use beamride::app::state::{Presentation, Theme};
use beamride::app::{BeamrideApp, State};
use beamride::physics::Scenario;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use crate::common;
use common::{harness, harness_of_size, painted_texts};

/// Whether the last frame painted a text equal to `text`.
fn painted(h: &Harness<'static, BeamrideApp>, text: &str) -> bool {
    painted_texts(&h.output().shapes)
        .iter()
        .any(|t| t.text == text && t.shows())
}

/// Opens the menu `menu` of the top bar and clicks its entry `entry`.
fn choose(h: &mut Harness<'static, BeamrideApp>, menu: &str, entry: &str) {
    h.get_by_label(menu).click();
    h.run_steps(2);
    h.get_by_label(entry).click();
    h.run_steps(2);
}

#[test]
fn every_lesson_link_reads_and_opens_without_a_message() {
    assert_eq!(LESSONS.len(), 9);
    for (i, lesson) in LESSONS.iter().enumerate() {
        let state = from_fragment(lesson.link).unwrap_or_else(|e| panic!("{}: {e}", lesson.title));
        assert_ne!(state, State::default(), "{} changes nothing", lesson.title);
        assert!(!lesson.title.is_empty() && lesson.text.len() > 100);
        let mut app = BeamrideApp::new(State::default());
        app.open_lesson(i);
        assert!(app.message.is_none(), "{}: {:?}", lesson.title, app.message);
        assert_eq!(app.state.scenario, state.scenario, "{}", lesson.title);
        assert_eq!(app.state.tab, state.tab, "{}", lesson.title);
        assert_eq!(
            app.live.scenario(),
            &state.scenario,
            "{} applied",
            lesson.title
        );
        assert_eq!(app.lesson, Some(i));
    }
    // The ones the brief names, with the settings it gives.
    let slack = LESSONS.iter().find(|l| l.title.contains("slack")).unwrap();
    assert_eq!(slack.link, "speed=20&grade=D&k=3e7&contact=point");
    // The same road with separating contacts: the beam really lifts off.
    let lift = LESSONS
        .iter()
        .find(|l| l.title.contains("lifts off"))
        .unwrap();
    assert!(from_fragment(lift.link).unwrap().scenario.run.nonlinear);
    let braces = LESSONS
        .iter()
        .find(|l| l.link.contains("beam_position"))
        .unwrap();
    let s = from_fragment(braces.link).unwrap().scenario;
    let length = s.beam.length;
    assert!((s.braces.front.beam_position / length - 0.78).abs() < 0.01);
    assert!((s.braces.rear.beam_position / length - 0.22).abs() < 0.01);
    let bump = LESSONS
        .iter()
        .find(|l| l.link.contains("obstacle"))
        .unwrap();
    let o = from_fragment(bump.link)
        .unwrap()
        .scenario
        .road
        .obstacle
        .unwrap();
    assert_eq!((o.height, o.length, o.position), (0.05, 0.5, 60.0));
}

#[test]
fn the_lessons_menu_opens_a_lesson_and_shows_its_paragraph_until_closed() {
    let mut h = harness(BeamrideApp::new(State::default()));
    let lesson = LESSONS.iter().find(|l| l.title.contains("slack")).unwrap();
    let wanted = from_fragment(lesson.link).unwrap().scenario;
    assert_ne!(h.state().state.scenario, wanted);
    let heading = format!("Lesson: {}", lesson.title);
    assert!(!painted(&h, &heading));
    // The class is looking at the light theme: a lesson keeps it.
    h.state_mut().state.presentation.theme = Theme::Light;
    h.run_steps(2);
    choose(&mut h, "Lessons", lesson.title);
    assert_eq!(h.state().state.scenario, wanted);
    assert_eq!(h.state().live.scenario(), &wanted);
    assert_ne!(wanted, Scenario::default());
    assert_eq!(h.state().state.presentation.theme, Theme::Light);
    assert!(h.state().message.is_none(), "{:?}", h.state().message);
    assert!(painted(&h, &heading), "the lesson's heading shows");
    assert!(
        h.query_by_label(lesson.text).is_some(),
        "the lesson's paragraph shows"
    );
    // The link is the lesson's plus the theme (the page's address follows it in the browser).
    let link = to_fragment(&h.state().state);
    let Ok(linked) = from_fragment(&link) else {
        panic!("{link}");
    };
    assert_eq!(linked.scenario, wanted, "{link}");
    assert_eq!(linked.presentation.theme, Theme::Light, "{link}");
    h.get_by_label("close").click();
    h.run_steps(2);
    assert!(!painted(&h, &heading));
    assert!(h.query_by_label(lesson.text).is_none());
    assert_eq!(
        h.state().state.scenario,
        wanted,
        "closing keeps the scenario"
    );
}

#[test]
fn the_f_key_shows_the_scene_alone_and_escape_brings_the_panels_back() {
    let mut h = harness(BeamrideApp::new(State::default()));
    assert!(h.query_by_label("Reset to paper").is_some());
    assert!(painted(&h, "beamride"));
    let before = h.state().scene().world_rect().unwrap();
    h.key_press(egui::Key::F);
    h.run_steps(2);
    assert!(h.state().state.presentation.full_scene);
    assert!(
        h.query_by_label("Reset to paper").is_none(),
        "controls hidden"
    );
    assert!(h.query_by_label("Lessons").is_none(), "top bar hidden");
    assert!(!painted(&h, "beamride"), "top bar hidden");
    assert!(
        h.query_by_label("Static loads").is_none(),
        "readouts hidden"
    );
    // The scene takes the freed width.
    let full = h.state().scene().world_rect().unwrap();
    assert!(
        full.width() > before.width() + 500.0,
        "{before:?} → {full:?}"
    );
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(!h.state().state.presentation.full_scene);
    assert!(h.query_by_label("Reset to paper").is_some());
    // F again, then the on-screen button.
    h.key_press(egui::Key::F);
    h.run_steps(2);
    assert!(h.state().state.presentation.full_scene);
    h.get_by_label("× leave full scene").click();
    h.run_steps(2);
    assert!(!h.state().state.presentation.full_scene);
    assert!(h.query_by_label("Reset to paper").is_some());
    // And the menu's button.
    choose(&mut h, "Present", "Full scene (F)");
    assert!(h.state().state.presentation.full_scene);
}

#[test]
fn an_f_typed_into_a_text_field_is_a_letter() {
    let mut h = harness(BeamrideApp::new(State::default()));
    let fields: Vec<_> = h
        .query_all_by_role(Role::TextInput)
        .map(|n| n.rect().center())
        .collect();
    let mut focused = false;
    for at in fields {
        h.hover_at(at);
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed: true,
            modifiers: egui::Modifiers::NONE,
        });
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed: false,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(2);
        if h.ctx.text_edit_focused() {
            focused = true;
            break;
        }
    }
    assert!(focused, "no text field took the keyboard");
    h.key_press(egui::Key::F);
    h.run_steps(2);
    assert!(!h.state().state.presentation.full_scene);
    assert!(h.query_by_label("Reset to paper").is_some());
}

#[test]
fn the_light_theme_and_the_scale_reach_egui() {
    let mut h = harness(BeamrideApp::new(State::default()));
    assert!(h.ctx.global_style().visuals.dark_mode);
    choose(&mut h, "Present", "light");
    assert_eq!(h.state().state.presentation.theme, Theme::Light);
    h.run_steps(1);
    assert!(!h.ctx.global_style().visuals.dark_mode);
    assert_eq!(h.ctx.theme(), egui::Theme::Light);
    h.state_mut().state.presentation.theme = Theme::Dark;
    h.run_steps(2);
    assert!(h.ctx.global_style().visuals.dark_mode);

    assert_eq!(h.ctx.zoom_factor(), 1.0);
    h.state_mut().state.presentation.scale = 1.5;
    h.run_steps(3);
    assert_eq!(h.ctx.zoom_factor(), 1.5);
    assert_eq!(h.state().state.presentation.scale, 1.5, "the scale stays");
    // A scale out of range (an old saved session) is brought into it.
    h.state_mut().state.presentation.scale = 9.0;
    h.run_steps(3);
    assert_eq!(h.state().state.presentation.scale, 2.0);
    assert_eq!(h.ctx.zoom_factor(), 2.0);
}

#[test]
fn a_link_and_a_saved_session_keep_the_presentation() {
    let app = BeamrideApp::from_fragment("theme=light&scale=1.25&full=1&speed=15");
    assert!(app.message.is_none(), "{:?}", app.message);
    let shown = Presentation {
        theme: Theme::Light,
        scale: 1.25,
        full_scene: true,
    };
    assert_eq!(app.state.presentation, shown);
    let h = harness(app);
    assert!(!h.ctx.global_style().visuals.dark_mode);
    assert_eq!(h.ctx.zoom_factor(), 1.25);
    assert!(h.query_by_label("Reset to paper").is_none());

    let saved = serde_json::to_string(&h.state().state).unwrap();
    let back: State = serde_json::from_str(&saved).unwrap();
    assert_eq!(back.presentation, shown);
    // A session saved before the presentation existed reads with the defaults.
    let old: State = serde_json::from_str(r#"{"separate_braces": false}"#).unwrap();
    assert_eq!(old.presentation, Presentation::default());
    assert_eq!(old.presentation.theme, Theme::Dark);
    assert_eq!(old.presentation.scale, 1.0);
    assert!(!old.presentation.full_scene);
}

#[test]
fn on_a_phone_the_panels_start_hidden_and_open_from_the_top_bar() {
    let (width, height) = (390.0, 844.0);
    let mut h = harness_of_size(BeamrideApp::new(State::default()), width, height);
    h.run_steps(5);
    assert!(
        h.query_by_label("Reset to paper").is_none(),
        "controls hidden"
    );
    assert!(!h.state().show_controls && !h.state().show_readouts);
    // The scene fills the width and lies on the screen.
    let world = h.state().scene().world_rect().unwrap();
    assert!(world.width() > 0.9 * width, "{world:?}");
    assert!(world.left() >= 0.0 && world.right() <= width, "{world:?}");
    assert!(world.top() >= 0.0 && world.bottom() <= height, "{world:?}");
    let drawn = h.state().scene().drawn();
    assert!(!drawn.beam.is_empty());
    assert!(drawn.beam.iter().all(|p| world.expand(1.0).contains(*p)));
    // Its texts too: nothing is painted off the screen's width.
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width, height));
    for t in painted_texts(&h.output().shapes)
        .iter()
        .filter(|t| t.shows())
    {
        assert!(screen.expand(1.0).contains_rect(t.visible()), "{t:?}");
    }
    assert!(painted(&h, "Lessons") && painted(&h, "Controls") && painted(&h, "Readouts"));

    common::switch(&h, "Controls").click();
    h.run_steps(3);
    assert!(h.state().show_controls);
    let reset = h.get_by_label("Reset to paper").rect();
    assert!(screen.contains_rect(reset), "{reset:?}");
    // One window at a time: they would lie one over the other.
    common::switch(&h, "Readouts").click();
    h.run_steps(3);
    assert!(h.state().show_readouts);
    assert!(h.query_by_label("Static loads").is_some());
    assert!(!h.state().show_controls);
    assert!(h.query_by_label("Reset to paper").is_none());
    // The switch closes its window again.
    common::switch(&h, "Readouts").click();
    h.run_steps(3);
    assert!(!h.state().show_readouts);
    assert!(h.query_by_label("Static loads").is_none());
    // A wide window keeps its side panels.
    let wide = harness_of_size(BeamrideApp::new(State::default()), 1280.0, 720.0);
    assert!(wide.query_by_label("Reset to paper").is_some());
    assert!(wide.query_by_label("Controls").is_none());
}

/// Lessons 6 and 7 (grade D, 20 m/s): the automatic motion exaggeration keeps the truck upright
/// and in frame. At the fixed ×20 the truck was drawn pitching 20–50°, the beam standing up like
/// a pole and the wheels leaving the picture; now the beam's drawn chord stays within 15° of
/// level (the body's pitch is drawn with an RMS of at most 5°, its peaks about three RMS) and
/// every wheel inside the scene over hundreds of frames. Where the beam lifts off, its drawn gap
/// (at most `GAP_LIMIT`) may tilt the chord by as much again as that gap over the beam.
#[test]
fn the_rough_road_lessons_keep_the_truck_in_frame() {
    for title in ["slack", "lifts off"] {
        let i = LESSONS
            .iter()
            .position(|l| l.title.contains(title))
            .unwrap();
        let mut app = BeamrideApp::new(State::default());
        app.open_lesson(i);
        let mut h = harness_of_size(app, 1280.0, 720.0);
        let (mut steepest, mut frames) = (0.0f32, 0);
        for _ in 0..300 {
            h.run_steps(1);
            let scene = h.state().scene();
            let (Some(world), Some(first), Some(last)) = (
                scene.world_rect(),
                scene.drawn().beam.first(),
                scene.drawn().beam.last(),
            ) else {
                continue;
            };
            let chord = *last - *first;
            steepest = steepest.max((chord.y / chord.x).abs().atan().to_degrees());
            for (centre, radius, _) in &scene.drawn().wheels {
                assert!(
                    world.expand(*radius).contains(*centre),
                    "{title}: a wheel at {centre:?} outside the scene {world:?}"
                );
            }
            frames += 1;
        }
        assert!(frames > 250, "{title}: the scene was drawn");
        let scenario = h.state().live.scenario();
        let gap_tilt = if scenario.run.nonlinear {
            (GAP_LIMIT / scenario.beam.length).atan().to_degrees() as f32
        } else {
            0.0
        };
        assert!(
            steepest < 15.0 + gap_tilt,
            "{title}: the beam drawn at up to {steepest:.1}°"
        );
        let factor = h.state().live.motion_scale().auto();
        assert!(factor <= 5.0, "{title}: ×{factor} on grade D");
    }
}

/// A lesson starts clean: values pinned before it are not compared against (lesson 3 used to
/// open at "×0.50" against lesson 2's grade-C pin).
#[test]
fn a_lesson_starts_with_nothing_pinned() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_label("Pin exact values").click();
    h.run_steps(2);
    assert!(h.query_by_label("Unpin values").is_some(), "pinned");
    h.state_mut().open_lesson(1);
    h.run_steps(2);
    assert!(
        h.query_by_label("Unpin values").is_none(),
        "the lesson unpinned"
    );
    h.get_by_label("Pin exact values");
}

/// The bump lesson drives on a nearly smooth road, so the kick and the ringing are the bump's:
/// the road's own RMS is under 2 % of the bump's height (grade B's was a sixth of it).
#[test]
fn the_bump_lesson_drives_on_a_nearly_smooth_road() {
    let lesson = LESSONS.iter().find(|l| l.title.contains("bump")).unwrap();
    let s = from_fragment(lesson.link).unwrap().scenario;
    let bump = s.road.obstacle.as_ref().unwrap().height;
    let road = s
        .road
        .grade
        .band_variance(s.road.band_min, s.road.band_max)
        .sqrt();
    assert!(
        road < 0.02 * bump,
        "road RMS {road} m under a {bump} m bump"
    );
}

/// Lesson 8 compares its braces with the paper's: it keeps the bending exaggeration the paper's
/// defaults draw at, so the beam is seen to bend less. Left automatic, the factor jumped to fit
/// the smaller bending and the beam looked as bent as before.
#[test]
fn the_brace_position_lesson_keeps_the_papers_bending_scale() {
    let paper = BeamrideApp::new(State::default());
    let paper_factor = paper.live.beam_samples().auto_bending();
    let lesson = LESSONS
        .iter()
        .position(|l| l.title.contains("bends least"))
        .unwrap();
    let mut app = BeamrideApp::new(State::default());
    app.open_lesson(lesson);
    let set = app.state.playback.bending_exaggeration;
    assert_eq!(
        set,
        Some(paper_factor),
        "the lesson draws at the paper's ×{paper_factor}"
    );
    // At that scale the drawn bending is several times smaller than the paper's.
    let (paper_rms, lesson_rms) = (
        paper.live.beam_samples().elastic_rms,
        app.live.beam_samples().elastic_rms,
    );
    assert!(
        lesson_rms < paper_rms / 2.0,
        "{lesson_rms} against {paper_rms}"
    );
}

/// The Present menu stays open while its scale field is used, so 1.5 can be typed; the slider
/// steps by 0.25.
#[test]
fn the_ui_scale_can_be_typed_in_the_present_menu() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_label("Present").click();
    h.run_steps(2);
    h.get_by_role_and_label(Role::SpinButton, "UI scale [×]")
        .click();
    h.run_steps(2);
    assert!(
        h.query_by_label("Full scene (F)").is_some(),
        "the menu closed on a click in it"
    );
    h.get_by(|n| n.is_focused()).type_text("1.5");
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(h.state().state.presentation.scale, 1.5);
    // Dragged, the slider lands on a quarter step.
    h.get_by_role_and_label(Role::Slider, "UI scale [×]")
        .set_value_accesskit(1.41);
    h.run_steps(3);
    let scale = h.state().state.presentation.scale;
    assert!(
        ((scale / 0.25) - (scale / 0.25).round()).abs() < 1e-9,
        "{scale}"
    );
}

/// The girder lesson's numbers are the model's: its weight puts 4.5 MPa of tension at the bottom
/// of mid-span, where the paper's beam hogs over its rear brace, and its dynamic stress is some
/// 7 % of the static one against the paper's 30 %.
#[test]
fn the_girder_lesson_says_what_the_model_gives() {
    use beamride::physics::{Location, Model, Quantity, spectral_report};
    let lesson = LESSONS.iter().find(|l| l.title.contains("girder")).unwrap();
    let critical = |s: &beamride::physics::Scenario| {
        let r = spectral_report(&Model::new(s).unwrap()).unwrap();
        let c = r
            .channel(Quantity::BendingStress, Location::CriticalSection)
            .unwrap()
            .clone();
        (r.critical_section, c.static_value.unwrap(), c.rms)
    };
    let girder = from_fragment(lesson.link).unwrap().scenario;
    let (x, statics, rms) = critical(&girder);
    assert!((x - girder.beam.length / 2.0).abs() < 0.1, "{x}");
    assert!((statics / 4.5e6 - 1.0).abs() < 0.02, "{statics}");
    let ratio = rms / statics;
    assert!((0.06..0.08).contains(&ratio), "{ratio}");
    let (_, paper_static, paper_rms) = critical(&beamride::physics::Scenario::default());
    assert!(paper_static < 0.0);
    let paper_ratio = paper_rms / paper_static.abs();
    assert!((0.27..0.33).contains(&paper_ratio), "{paper_ratio}");
    assert!(lesson.text.contains("4.5 MPa") && lesson.text.contains("7 %"));
}
