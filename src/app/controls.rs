//! The side panel of controls: every edit goes into the state's scenario; the app then applies
//! it to the live physics (and undoes it with a message if the scenario is not valid).

use egui::{Slider, Ui};

use crate::physics::{
    ContactModel, MAX_ELEMENTS, Obstacle, RoadClass, Scenario, VehiclePreset, studies,
};

use super::bending::{BENDING_RANGE, BENDING_TARGET};
use super::live::Live;
use super::route_player::RoutePlayer;
use super::route_table::route_ui;
use super::state::{MOTION_LIMITS, Playback, RATE_LIMITS, State, Viewpoint};
use super::sweep::{SPEED_RANGE, STIFFNESS_RANGE};
use super::typed_input::Typing;

/// The playback rates the slider offers (simulated seconds per second).
pub const RATE_RANGE: (f64, f64) = (0.1, 2.0);
/// The motion exaggerations the slider offers.
pub const MOTION_RANGE: (f64, f64) = (1.0, 500.0);

/// Largest contact length a slider offers, m (further capped by the tyre's `2·γ·R`).
pub const MAX_CONTACT_LENGTH: f64 = 0.5;
/// Most elements the slider offers (the scenario allows up to [`MAX_ELEMENTS`]).
pub const SLIDER_ELEMENTS: usize = 32;

/// Pretension of the straps the "tie-down straps" switch puts on, N.
pub const STRAP_PRETENSION: f64 = 5e3;
/// Largest strap pretension the slider offers, N.
pub const MAX_STRAP_PRETENSION: f64 = 20e3;

/// What the controls ask of the app besides scenario edits.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Requests {
    /// Put the truck back at the start of the road, at rest.
    pub restart: bool,
    /// A value typed into a slider that was not taken as typed, and why.
    pub message: Option<String>,
    /// Play this leg of the route now.
    pub play_leg: Option<usize>,
}

/// The control panel.
#[derive(Debug, Default)]
pub struct Controls {
    /// The measured-profile controls and the road's IRI.
    road_files: super::road_file::RoadFiles,
}

/// A new seed from the old one (a fixed mixing step, so "new road" is reproducible).
pub fn next_seed(seed: u64) -> u64 {
    let mut x = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    // Kept below 2^31 so it survives TOML (signed 64-bit) and JavaScript numbers.
    (x ^ (x >> 31)) % (1 << 31)
}

/// Where to put an obstacle so the truck meets it soon: 3 s (at least 15 m) ahead of the front
/// wheel.
pub fn obstacle_ahead(live: &Live, speed: f64) -> f64 {
    let front = live.sim().axle_position(0);
    (front + (3.0 * speed).max(15.0)).round()
}

impl Controls {
    /// Shows the controls; edits `state`.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        state: &mut State,
        live: &Live,
        route: &RoutePlayer,
    ) -> Requests {
        let mut requests = Requests::default();
        let typing = Typing::default();
        ui.horizontal(|ui| {
            if ui
                .button("Reset to paper")
                .on_hover_text(
                    "Every parameter back to the paper's Table 1 (errata applied): 10 m/s, \
                     grade B, patch contact 0.16 m, braces 1e8 N/m, 4 elements; the playback \
                     rate, exaggerations and view back to their defaults",
                )
                .clicked()
            {
                state.scenario = Scenario::default();
                state.separate_braces = false;
                // The playback too (rate, exaggerations, viewpoint): a class told "the paper's
                // case" should not watch it in slow motion. Playing or paused stays.
                state.playback = Playback {
                    playing: state.playback.playing,
                    ..Playback::default()
                };
            }
        });
        ui.separator();
        playback_ui(ui, state, live, &mut requests, &typing);
        egui::CollapsingHeader::new("Vehicle and road")
            .default_open(true)
            .show(ui, |ui| drive_ui(ui, &mut state.scenario, &typing));
        egui::CollapsingHeader::new("Route")
            .default_open(!state.scenario.route.is_empty())
            .show(ui, |ui| {
                requests.play_leg = route_ui(ui, &mut state.scenario, route);
            });
        egui::CollapsingHeader::new("Braces")
            .default_open(true)
            .show(ui, |ui| {
                braces_ui(ui, state, &typing);
                straps_ui(ui, &mut state.scenario, &typing);
            });
        egui::CollapsingHeader::new("Beam")
            .default_open(true)
            .show(ui, |ui| beam_ui(ui, &mut state.scenario, &typing));
        egui::CollapsingHeader::new("Road realisation and obstacle")
            .default_open(true)
            .show(ui, |ui| {
                if let Some(m) = self.road_files.ui(ui, &mut state.scenario, live) {
                    requests.message = Some(m);
                }
                road_ui(ui, &mut state.scenario, live, &typing);
            });
        egui::CollapsingHeader::new("Trip, stress and fatigue")
            .default_open(false)
            .show(ui, |ui| {
                super::trip_controls::trip_ui(ui, &mut state.scenario, &typing)
            });
        if let Some(m) = typing.take() {
            requests.message = Some(m);
        }
        requests
    }
}

fn playback_ui(
    ui: &mut Ui,
    state: &mut State,
    live: &Live,
    requests: &mut Requests,
    typing: &Typing,
) {
    let p = &mut state.playback;
    ui.horizontal(|ui| {
        let label = if p.playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("Start or stop the animation (space)")
            .clicked()
        {
            p.playing = !p.playing;
        }
        if ui
            .button("Restart")
            .on_hover_text("Put the truck back at the start of the road, at rest")
            .clicked()
        {
            requests.restart = true;
        }
    });
    ui.add(typing.clamped(
        Slider::new(&mut p.rate, RATE_RANGE.0..=RATE_RANGE.1).logarithmic(true),
        "playback rate [×]",
        RATE_LIMITS.0,
        RATE_LIMITS.1,
    ))
    .on_hover_text("Simulated seconds per second: below 1 is slow motion");
    let auto_motion = live.motion_scale().auto();
    let mut motion = p.exaggeration.unwrap_or(auto_motion);
    if ui
        .add(typing.clamped(
            Slider::new(&mut motion, MOTION_RANGE.0..=MOTION_RANGE.1).logarithmic(true),
            "motion exaggeration [×]",
            MOTION_LIMITS.0,
            MOTION_LIMITS.1,
        ))
        .on_hover_text(
            "Factor on the drawn rigid motion: the road, the body and axles, the braces and the \
             beam's motion as a rigid bar on its braces. Sizes are to scale; a bar under the \
             scene shows what a length of motion looks like",
        )
        .changed()
    {
        p.exaggeration = Some(motion);
    }
    let mut automatic_motion = p.exaggeration.is_none();
    if ui
        .checkbox(&mut automatic_motion, "automatic motion exaggeration")
        .on_hover_text(format!(
            "Keep the drawn truck's pitch within {:.0}° RMS and its motion within {:.1} m RMS \
             (from the exact stationary response): ×20 on the paper's road, less on rough ones \
             (now ×{auto_motion:.0})",
            super::motion_scale::PITCH_LIMIT.to_degrees(),
            super::motion_scale::VERTICAL_LIMIT
        ))
        .changed()
    {
        p.exaggeration = (!automatic_motion).then_some(auto_motion);
    }
    let auto = live.beam_samples().auto_bending();
    let mut bending = p.bending_exaggeration.unwrap_or(auto);
    if ui
        .add(typing.clamped(
            Slider::new(&mut bending, BENDING_RANGE.0..=BENDING_RANGE.1).logarithmic(true),
            "bending exaggeration [×]",
            BENDING_RANGE.0,
            BENDING_RANGE.1,
        ))
        .on_hover_text(
            "Factor on the drawn bending of the beam: its deflection about the straight line \
             through its points on the braces. The bending is a fraction of a millimetre, the \
             truck's motion centimetres, so it needs a far larger factor to be seen",
        )
        .changed()
    {
        p.bending_exaggeration = Some(bending);
    }
    let mut automatic = p.bending_exaggeration.is_none();
    if ui
        .checkbox(&mut automatic, "automatic bending exaggeration")
        .on_hover_text(format!(
            "Draw the largest bending's RMS (from the spectral solver) at {:.1} % of the beam's \
             length: its peaks at a few per cent (now ×{auto:.0})",
            100.0 * BENDING_TARGET
        ))
        .changed()
    {
        p.bending_exaggeration = (!automatic).then_some(auto);
    }
    ui.horizontal_wrapped(|ui| {
        ui.label("view")
            .on_hover_text("Where the scene is seen from");
        ui.radio_value(&mut p.viewpoint, Viewpoint::Roadside, "from the roadside")
            .on_hover_text("Every motion as it is: the truck bounces over the road");
        ui.radio_value(&mut p.viewpoint, Viewpoint::Truck, "ride with the truck")
            .on_hover_text(
                "Every motion relative to the truck bed: the truck stands still, the road moves \
                 under it and the beam bends on its braces",
            );
    });
}

/// The vehicle picker: a preset sets the vehicle, its braces and (for the girder) the beam.
fn vehicle_ui(ui: &mut Ui, s: &mut Scenario) {
    ui.horizontal(|ui| {
        let label = ui.label("vehicle").on_hover_text(
            "The vehicle and how the load rides on it: the paper's truck, a rigid truck with a \
             tandem rear axle, a five-axle tractor-semitrailer with the beam on its deck, or a \
             30 m girder on a tractor and a rear dolly, the girder their only link",
        );
        let current = VehiclePreset::of_vehicle(&s.vehicle);
        let mut chosen = current;
        egui::ComboBox::from_id_salt("vehicle")
            .selected_text(current.map_or("edited vehicle", VehiclePreset::label))
            .show_ui(ui, |ui| {
                for p in VehiclePreset::ALL {
                    ui.selectable_value(&mut chosen, Some(p), p.label());
                }
            })
            .response
            .labelled_by(label.id);
        if let Some(p) = chosen.filter(|_| chosen != current) {
            s.set_vehicle(p);
        }
    });
}

fn drive_ui(ui: &mut Ui, s: &mut Scenario, typing: &Typing) {
    vehicle_ui(ui, s);
    // A route sets the speed and the road leg by leg.
    let route = !s.route.is_empty();
    let speed = ui
        .add_enabled(
            !route,
            typing
                .scenario(
                    Slider::new(&mut s.run.speed, SPEED_RANGE.0..=SPEED_RANGE.1),
                    "speed [m/s]",
                )
                .fixed_decimals(1),
        )
        .on_hover_text("Vehicle speed v. The road's frequencies in time are v·n")
        .on_disabled_hover_text("The route sets the speed of each leg (Route, below)");
    // For the browser test's drag: the rail, the slider's left `slider_width`, which a narrow
    // panel shortens.
    let rail = egui::Rect::from_min_size(
        speed.rect.min,
        egui::vec2(ui.spacing().slider_width, speed.rect.height()),
    );
    super::widget_rects::note_rect(ui, "speed slider rail", rail);
    ui.checkbox(&mut s.run.nonlinear, "tyres and braces may separate")
        .on_hover_text(
            "The animation's time run lets a tyre leave the road and the beam lift off its \
             braces (they push but never pull) instead of the linear model's contacts, which \
             also pull; the exact (spectral) values stay those of the linear model",
        );
    ui.horizontal(|ui| {
        // A measured profile has its own roughness: the grade applies to the synthetic road.
        // A route sets the road leg by leg.
        if s.road.profile.is_some() || route {
            ui.disable();
        }
        let label = ui.label("road grade").on_hover_text(
            "ISO 8608 class: A (very good) to H (very poor); each class has 4× the roughness \
             Gd(n0), so twice the RMS",
        );
        egui::ComboBox::from_id_salt("grade")
            .selected_text(format!("{}: {}", s.road.grade, s.road.grade.quality()))
            .show_ui(ui, |ui| {
                for g in RoadClass::ALL {
                    ui.selectable_value(&mut s.road.grade, g, format!("{g}: {}", g.quality()))
                        .on_hover_text(format!(
                            "Roughness Gd(n0) = {:.1e} m³: the road height's spectral density \
                             at 0.1 cycles/m",
                            g.roughness()
                        ));
                }
            })
            .response
            .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        ui.label("contact")
            .on_hover_text("Point contact, or the road averaged over a tyre footprint (patch)");
        ui.radio_value(&mut s.contact.model, ContactModel::Point, "point");
        ui.radio_value(&mut s.contact.model, ContactModel::Patch, "patch");
    });
    let max_lc = s.contact.max_length().min(MAX_CONTACT_LENGTH);
    ui.add_enabled(
        s.contact.model == ContactModel::Patch && s.contact.tyre.is_none(),
        typing
            .scenario(
                Slider::new(&mut s.contact.length, 0.0..=max_lc),
                "contact length [m]",
            )
            .fixed_decimals(3),
    )
    .on_hover_text(format!(
        "Footprint length lc of both tyres (0 is point contact). At most 2·γ·R = {:.3} m for \
         this tyre",
        s.contact.max_length()
    ));
}

/// A stiffness as `1.00e8`: its digits would widen the panel.
fn stiffness_text(k: f64, _decimals: std::ops::RangeInclusive<usize>) -> String {
    format!("{k:.2e}")
}

fn braces_ui(ui: &mut Ui, state: &mut State, typing: &Typing) {
    let s = &mut state.scenario;
    let range = STIFFNESS_RANGE.0..=STIFFNESS_RANGE.1;
    let tip = "Brace stiffness k, log scale. Stiff braces tie the beam to the body; soft ones \
               isolate it";
    if ui
        .checkbox(&mut state.separate_braces, "set the braces apart")
        .on_hover_text("Give the front and rear brace their own stiffness")
        .changed()
        && !state.separate_braces
    {
        s.braces.rear.stiffness = s.braces.front.stiffness;
    }
    if state.separate_braces {
        ui.add(
            typing
                .scenario(
                    Slider::new(&mut s.braces.front.stiffness, range.clone()).logarithmic(true),
                    "front brace k1 [N/m]",
                )
                .custom_formatter(stiffness_text),
        )
        .on_hover_text(tip);
        ui.add(
            typing
                .scenario(
                    Slider::new(&mut s.braces.rear.stiffness, range).logarithmic(true),
                    "rear brace k2 [N/m]",
                )
                .custom_formatter(stiffness_text),
        )
        .on_hover_text(tip);
    } else {
        let mut k = s.braces.front.stiffness;
        if ui
            .add(
                typing
                    .scenario(
                        Slider::new(&mut k, range).logarithmic(true),
                        "brace stiffness [N/m]",
                    )
                    .custom_formatter(stiffness_text),
            )
            .on_hover_text(tip)
            .changed()
        {
            s.set_brace_stiffness(k);
        }
    }
}

/// Tie-down straps: two over the beam (the strap-pretension study's), and one pretension for
/// every strap the scenario has.
fn straps_ui(ui: &mut Ui, s: &mut Scenario, typing: &Typing) {
    let mut strapped = !s.straps.is_empty();
    if ui
        .checkbox(&mut strapped, "tie-down straps")
        .on_hover_text(
            "Two straps over the beam, one 1 m in from each end, tying it down to the bed \
             (5e5 N/m webbing). A strap pulls but never pushes: with separating contacts it \
             goes slack when the beam presses down, and holds the beam on its braces when it \
             would lift off",
        )
        .changed()
    {
        s.straps = if strapped {
            let mut straps = studies::default_straps(s);
            for strap in &mut straps {
                strap.pretension = STRAP_PRETENSION;
            }
            straps
        } else {
            Vec::new()
        };
    }
    if let Some(first) = s.straps.first() {
        let mut kn = 1e-3 * first.pretension;
        if ui
            .add(
                typing
                    .scenario(
                        Slider::new(&mut kn, 0.0..=1e-3 * MAX_STRAP_PRETENSION),
                        "strap pretension [kN]",
                    )
                    .fixed_decimals(1),
            )
            .on_hover_text(
                "Each strap's tension at rest; the braces carry it on top of the beam's weight",
            )
            .changed()
        {
            for strap in &mut s.straps {
                strap.pretension = 1e3 * kn;
            }
        }
    }
}

fn beam_ui(ui: &mut Ui, s: &mut Scenario, typing: &Typing) {
    ui.add(typing.scenario(
        Slider::new(&mut s.beam.elements, 1..=SLIDER_ELEMENTS.min(MAX_ELEMENTS)),
        "elements",
    ))
    .on_hover_text(
        "Hermite-cubic beam elements (paper: 4). More elements resolve higher beam modes; a \
             change restarts the motion, settled on the road where the truck is",
    );
    ui.label(format!(
        "L = {} m, EI = {:.2e} N·m², ρA = {} kg/m",
        s.beam.length, s.beam.flexural_rigidity, s.beam.mass_per_length
    ));
}

fn road_ui(ui: &mut Ui, s: &mut Scenario, live: &Live, typing: &Typing) {
    ui.horizontal(|ui| {
        // A measured profile has no random phases.
        if s.road.profile.is_some() {
            ui.disable();
        }
        let label = ui
            .label("seed")
            .on_hover_text("Seed of the road's random phases: the same seed, the same road");
        ui.add(egui::DragValue::new(&mut s.road.seed).range(0..=(1u64 << 31)))
            .labelled_by(label.id);
        if ui
            .button("New road")
            .on_hover_text("Another realisation of the same roughness")
            .clicked()
        {
            s.road.seed = next_seed(s.road.seed);
        }
    });
    let road = live.road().summary();
    ui.weak(format!(
        "{:.0} m of road, repeating; RMS height {:.1} mm; digest {}",
        road.period_m,
        1e3 * road.rms_height_m,
        &road.digest[..8]
    ))
    .on_hover_text(format!(
        "`beamride road --scenario FILE.toml` prints digest {} for this scenario: the page and \
         the command line drive on the same road, bit for bit",
        road.digest
    ));
    let mut on = s.road.obstacle.is_some();
    if ui
        .checkbox(&mut on, "obstacle")
        .on_hover_text("A smooth (1 − cos) bump or pothole the truck drives over")
        .changed()
    {
        s.road.obstacle = on.then(|| Obstacle {
            position: obstacle_ahead(live, s.run.speed),
            ..Obstacle::default()
        });
    }
    let speed = s.run.speed;
    if let Some(o) = &mut s.road.obstacle {
        let mut pothole = o.height < 0.0;
        ui.horizontal(|ui| {
            if ui.radio_value(&mut pothole, false, "bump").changed()
                || ui.radio_value(&mut pothole, true, "pothole").changed()
            {
                o.height = if pothole {
                    -o.height.abs()
                } else {
                    o.height.abs()
                };
            }
        });
        let mut depth = o.height.abs();
        if ui
            .add(
                typing
                    .scenario(Slider::new(&mut depth, 0.0..=0.2), "height [m]")
                    .fixed_decimals(3),
            )
            .on_hover_text("Peak height of the bump or depth of the pothole")
            .changed()
        {
            o.height = if pothole { -depth } else { depth };
        }
        ui.add(typing.scenario(Slider::new(&mut o.length, 0.05..=5.0), "length [m]"))
            .on_hover_text("Length along the road");
        ui.horizontal(|ui| {
            ui.label(format!("at {:.0} m", o.position));
            if ui
                .button("Place it ahead")
                .on_hover_text("Move it a few seconds ahead of the truck")
                .clicked()
            {
                o.position = obstacle_ahead(live, speed);
            }
        });
    }
}
