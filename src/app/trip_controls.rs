//! The side panel's trip controls: the trip's length, the tensile stress the beam must not
//! reach, and the S–N curve fatigue damage is computed for. Each edits the scenario (`trip`,
//! `beam.section.tensile_strength`, `fatigue`), so it goes into the link and the TOML file.

use egui::{DragValue, Slider, Ui};

use crate::physics::{HOUR, Scenario, SnCurve};

use super::typed_input::Typing;

/// Shortest and longest trip the slider offers, h.
const TRIP_HOURS: (f64, f64) = (0.1, 100.0);
/// Tensile strength offered when the check is switched on, Pa (EN 1992-1-1's `fctm` of C30/37).
const CONCRETE_CRACKING_STRESS: f64 = 2.9e6;

/// Shows the trip controls; edits `s`.
pub fn trip_ui(ui: &mut Ui, s: &mut Scenario, typing: &Typing) {
    let mut hours = s.trip_duration() / HOUR;
    let response = ui
        .add(typing.scenario(
            Slider::new(&mut hours, TRIP_HOURS.0..=TRIP_HOURS.1).logarithmic(true),
            "trip [h]",
        ))
        .on_hover_text(
            "The trip the expected peaks, event counts and damage are for (trip.duration); a \
             trip given as a distance in a link or file keeps its distance until moved here",
        );
    if response.changed() {
        s.trip.distance = None;
        // Not clamped: a trip the model cannot take is refused with its range.
        s.trip.duration = Some(hours * HOUR);
    }
    ui.label(format!(
        "{:.1} km at {} m/s",
        s.trip_distance() / 1e3,
        s.run.speed
    ));

    let section = &mut s.beam.section;
    let mut limited = section.tensile_strength.is_some();
    if ui
        .checkbox(&mut limited, "tensile stress limit")
        .on_hover_text(
            "The chance that the trip's peak tensile stress (static + dynamic) passes it; for \
             plain concrete its cracking stress (2.9 MPa for C30/37)",
        )
        .changed()
    {
        section.tensile_strength = limited.then_some(CONCRETE_CRACKING_STRESS);
    }
    if let Some(f) = &mut section.tensile_strength {
        let mut mpa = *f * 1e-6;
        if ui
            .add(
                typing
                    .clamped_field(
                        DragValue::new(&mut mpa),
                        "tensile stress limit",
                        0.1,
                        1000.0,
                    )
                    .speed(0.05)
                    .suffix(" MPa"),
            )
            .changed()
        {
            *f = mpa * 1e6;
        }
    }

    let mut fatigue = s.fatigue.is_some();
    if ui
        .checkbox(&mut fatigue, "fatigue (S–N curve)")
        .on_hover_text(
            "Palmgren–Miner damage of the trip from the stress spectrum (Dirlik; narrow band \
             beside it) on N = N_ref·(S_ref/S)^m; the default is EN 1993-1-9's detail 71",
        )
        .changed()
    {
        s.fatigue = fatigue.then(SnCurve::default);
    }
    if let Some(c) = &mut s.fatigue {
        ui.add(typing.scenario(Slider::new(&mut c.slope, 3.0..=8.0), "slope m"));
        let mut mpa = c.reference_range * 1e-6;
        ui.horizontal(|ui| {
            if ui
                .add(
                    typing
                        .clamped_field(
                            DragValue::new(&mut mpa),
                            "reference stress range",
                            0.1,
                            1000.0,
                        )
                        .speed(0.5)
                        .suffix(" MPa"),
                )
                .changed()
            {
                c.reference_range = mpa * 1e6;
            }
            ui.label("at");
            ui.add(
                typing
                    .clamped_field(
                        DragValue::new(&mut c.reference_cycles),
                        "reference cycles",
                        1e3,
                        1e9,
                    )
                    .speed(1e4),
            );
            ui.label("cycles");
        });
    }
}
