//! The advisor tab (issue 21, item 3): its grid fills in frame by frame, its best design is the
//! least objective among the feasible designs `advise` finds on the same grid, "Apply it" and a
//! click on the chart set the scenario to a grid design, and applying one does not restart the
//! grid.
#![allow(clippy::unwrap_used)]

use beamride::app::advisor_view::no_worse_than_now;
use beamride::app::{BeamrideApp, State};
use beamride::physics::{
    Criterion, DesignAxis, DesignLimit, DesignSpace, DesignVariable, Scenario, advise,
    evaluate_design,
};

use egui_kittest::kittest::Queryable;

use crate::common;

fn advisor() -> egui_kittest::Harness<'static, BeamrideApp> {
    let mut state = State::default();
    state.tab = beamride::app::state::PlotTab::of_key("advisor").unwrap();
    common::harness_of_size(BeamrideApp::new(state), 1280.0, 800.0)
}

/// Runs frames until the grid is judged (its progress gone), returning the frames it took.
fn until_judged(h: &mut egui_kittest::Harness<'static, BeamrideApp>) -> usize {
    for frame in 0..2000 {
        if !common::texts(h)
            .iter()
            .any(|t| t.starts_with("judging designs…"))
        {
            return frame;
        }
    }
    panic!("the grid never finished");
}

/// The tab's default question, as `beamride advise` asks it: the limit is slack no more often
/// than with the braces as set.
fn default_space() -> DesignSpace {
    let s = Scenario::default();
    let slack = DesignSpace {
        axes: vec![DesignAxis::parse("brace-stiffness=1e5..1e9:41").unwrap()],
        objective: Criterion::SlackPerHour,
        limits: Vec::new(),
    };
    let as_set = evaluate_design(&s, &slack, &[s.braces.front.stiffness]).objective;
    DesignSpace {
        axes: vec![DesignAxis {
            variable: DesignVariable::BraceStiffness,
            from: 1e5,
            to: 1e9,
            steps: 41,
        }],
        objective: Criterion::Stress,
        limits: vec![DesignLimit {
            criterion: Criterion::SlackPerHour,
            limit: no_worse_than_now(as_set),
        }],
    }
}

#[test]
fn apply_it_sets_the_best_grid_design_of_advise() {
    let mut h = advisor();
    let frames = until_judged(&mut h);
    assert!(
        frames > 1,
        "the grid fills in over several frames, not in one"
    );
    let advice = advise(&Scenario::default(), &default_space()).unwrap();
    let best = advice
        .grid
        .iter()
        .filter(|p| p.feasible)
        .min_by(|a, b| a.objective.total_cmp(&b.objective))
        .unwrap();
    h.get_by_label("Apply it").click();
    h.run_steps(3);
    let set = &h.state().live.scenario().braces;
    assert_eq!(set.front.stiffness, best.values[0]);
    assert_eq!(set.rear.stiffness, best.values[0]);
    // The grid is of the other inputs: applying one of its designs keeps it judged.
    assert!(
        !common::texts(&mut h)
            .iter()
            .any(|t| t.starts_with("judging designs…"))
    );
}

#[test]
fn a_click_on_the_curve_applies_the_design_under_it() {
    let mut h = advisor();
    until_judged(&mut h);
    let rects: serde_json::Value =
        serde_json::from_str(&beamride::app::widget_rects::exported()).unwrap();
    let chart = rects["advisor chart"].as_array().unwrap();
    let edge = |i: usize| chart[i].as_f64().unwrap() as f32;
    let at = egui::pos2(0.5 * (edge(0) + edge(2)), 0.5 * (edge(1) + edge(3)));
    h.event(egui::Event::PointerMoved(at));
    h.run_steps(2);
    let readout = common::texts(&mut h)
        .into_iter()
        .find(|t| t.ends_with("click to apply"))
        .expect("hovering reads the design under the pointer");
    assert!(readout.contains("margin"), "{readout}");
    // Off the chart, no design is read (egui_plot maps the pointer wherever it is).
    h.event(egui::Event::PointerMoved(egui::pos2(5.0, 5.0)));
    h.run_steps(2);
    assert!(
        !common::texts(&mut h)
            .iter()
            .any(|t| t.ends_with("click to apply"))
    );
    h.event(egui::Event::PointerMoved(at));
    h.run_steps(2);
    common::click_at(&mut h, at);
    h.run_steps(2);
    let k = h.state().live.scenario().braces.front.stiffness;
    let grid = default_space().axes[0].values();
    assert!(
        grid.contains(&k),
        "the scenario's brace stiffness {k:e} is a grid design"
    );
    assert_ne!(k, Scenario::default().braces.front.stiffness);
}
