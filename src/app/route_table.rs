//! The route's editable table in the side panel: one row a leg (its number, which plays it on a
//! click, its name, road, speed and length), buttons to add a leg and remove the one playing,
//! an example route, and the way back to the single road. The edits go into the state's scenario like any other.

use egui::Ui;

use crate::physics::{Leg, RoadClass, Scenario};

use super::route_player::{LEG_PLAY_SECONDS, RoutePlayer};

/// The example route: a delivery of 40 km of city streets, 300 km of motorway and 5 km of
/// site road.
pub fn example_route() -> Vec<Leg> {
    let leg = |name: &str, grade, speed: f64, distance: f64| Leg {
        name: Some(name.to_owned()),
        grade: Some(grade),
        speed: Some(speed),
        distance: Some(distance),
        ..Leg::default()
    };
    vec![
        leg("city", RoadClass::C, 12.0, 40e3),
        leg("motorway", RoadClass::A, 25.0, 300e3),
        leg("site", RoadClass::E, 5.0, 5e3),
    ]
}

/// Speeds a leg's field offers, m/s.
const LEG_SPEED: (f64, f64) = (1.0, 40.0);
/// Lengths a leg's field offers, km.
const LEG_KM: (f64, f64) = (0.001, 10_000.0);

/// Shows the table; edits `s.route`. Returns the leg to play now, if one was asked for.
pub fn route_ui(ui: &mut Ui, s: &mut Scenario, player: &RoutePlayer) -> Option<usize> {
    let mut play = None;
    if s.route.is_empty() {
        ui.label("One road at one speed. A route drives legs of other roads and speeds in turn.");
        ui.horizontal(|ui| {
            if ui
                .button("Example route")
                .on_hover_text("40 km of city streets (C, 12 m/s), 300 km of motorway (A, 25 m/s), 5 km of site road (E, 5 m/s)")
                .clicked()
            {
                s.route = example_route();
            }
            if ui
                .button("Add leg")
                .on_hover_text("A route of one leg: this road at this speed over 10 km")
                .clicked()
            {
                s.route.push(first_leg(s));
            }
        });
        return None;
    }
    let current = player.current(s);
    let mut remove = None;
    egui::Grid::new("route table")
        .num_columns(5)
        .spacing([4.0, 4.0])
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            ui.label("leg");
            ui.label("road");
            ui.label("m/s");
            ui.label("km");
            ui.end_row();
            for (i, leg) in s.route.iter_mut().enumerate() {
                if ui
                    .selectable_label(i == current, format!("{}.", i + 1))
                    .on_hover_text(if i == current {
                        "This leg plays now"
                    } else {
                        "Play this leg now"
                    })
                    .clicked()
                {
                    play = Some(i);
                }
                let mut name = leg.label(i);
                if ui
                    .add(egui::TextEdit::singleline(&mut name).desired_width(44.0))
                    .changed()
                {
                    leg.name = Some(name).filter(|n| !n.trim().is_empty());
                }
                leg_road_ui(ui, leg, i);
                let mut speed = leg.speed.unwrap_or(10.0);
                if ui
                    .add(
                        egui::DragValue::new(&mut speed)
                            .range(LEG_SPEED.0..=LEG_SPEED.1)
                            .speed(0.1)
                            .fixed_decimals(1),
                    )
                    .on_hover_text("Speed on the leg, m/s")
                    .changed()
                {
                    leg.speed = Some(speed);
                }
                length_ui(ui, leg);
                ui.end_row();
            }
        });
    ui.horizontal(|ui| {
        if ui
            .button("Add leg")
            .on_hover_text("Another leg like the last")
            .clicked()
            && let Some(last) = s.route.last().cloned()
        {
            s.route.push(Leg { name: None, ..last });
        }
        // The leg playing is the one chosen: its number, clicked, plays it.
        if s.route.len() > 1
            && ui
                .button(format!("Remove {}.", current + 1))
                .on_hover_text("Remove the leg playing (click a leg's number to choose it)")
                .clicked()
        {
            remove = Some(current);
        }
        if ui
            .button("One road")
            .on_hover_text("Back to one road at one speed: the route is cleared")
            .clicked()
        {
            s.route.clear();
        }
    });
    if let Some(i) = remove {
        s.route.remove(i);
    }
    ui.weak(format!(
        "The scene plays each leg for {LEG_PLAY_SECONDS:.0} s (or all of a shorter one), then the \
         next; the readouts are the leg's exact values and the route's totals. `beamride trip \
         --route` gives the same, and `--time-run` drives the legs on one road."
    ));
    play
}

/// A first leg: the scenario's road and speed over 10 km.
fn first_leg(s: &Scenario) -> Leg {
    Leg {
        grade: s.road.profile.is_none().then_some(s.road.grade),
        speed: Some(s.run.speed),
        distance: Some(10e3),
        ..Leg::default()
    }
}

/// The road cell: a grade to choose, or a measured profile's name.
fn leg_road_ui(ui: &mut Ui, leg: &mut Leg, i: usize) {
    if let Some(p) = leg.profile.as_ref().filter(|_| leg.grade.is_none()) {
        ui.label(p.name()).on_hover_text("A measured profile");
        return;
    }
    let mut grade = leg.grade.unwrap_or(RoadClass::B);
    egui::ComboBox::from_id_salt(("leg grade", i))
        .width(28.0)
        .selected_text(grade.to_string())
        .show_ui(ui, |ui| {
            for g in RoadClass::ALL {
                ui.selectable_value(&mut grade, g, format!("{g}: {}", g.quality()));
            }
        });
    if leg.grade != Some(grade) {
        leg.grade = Some(grade);
    }
}

/// The length cell: km, or a leg given by its time, min.
fn length_ui(ui: &mut Ui, leg: &mut Leg) {
    if let Some(t) = leg.duration.filter(|_| leg.distance.is_none()) {
        let mut minutes = t / 60.0;
        if ui
            .add(
                egui::DragValue::new(&mut minutes)
                    .range(1.0 / 60.0..=5e5)
                    .suffix(" min"),
            )
            .on_hover_text("Time on the leg")
            .changed()
        {
            leg.duration = Some(60.0 * minutes);
        }
        return;
    }
    let mut km = leg.distance.unwrap_or(10e3) / 1e3;
    if ui
        .add(
            egui::DragValue::new(&mut km)
                .range(LEG_KM.0..=LEG_KM.1)
                .speed(0.1),
        )
        .on_hover_text("Length of the leg, km")
        .changed()
    {
        leg.distance = Some(1e3 * km);
    }
}
