//! The trip readout: the trip's length, the expected largest dynamic bending moment over it,
//! the expected peak tensile stress (red past the user's limit) and the fatigue damage,
//! how often each brace goes slack and each tyre leaves the road per hour, the user's
//! thresholds, and the report's warnings in red. Everything comes from the live spectral
//! report's trip statistics ([`crate::physics::TripReport`]); the trip's length from the
//! scenario (`trip.duration` or `trip.distance` in a link or a TOML file, one hour by default).

use egui::{Color32, RichText, Ui};

use crate::physics::{
    HOUR, Location, SIGN_CHANGES_PER_HOUR, TripChannel, largest_expected_moment,
    largest_expected_stress,
};

use super::live::Live;

/// The colour of a value past its limit, and of the warnings.
pub const WARNING_RED: Color32 = Color32::from_rgb(200, 30, 30);

/// The trip readout panel.
#[derive(Debug, Default)]
pub struct TripReadout;

/// `x ± s` in the display unit of the channel, or `-`.
fn peak_text(c: &TripChannel) -> String {
    match (c.expected_peak, c.peak_spread) {
        (Some(m), Some(s)) => format!(
            "{} ± {} {}",
            c.quantity.format(m),
            c.quantity.format(s),
            c.quantity.display().1
        ),
        _ => "-".to_owned(),
    }
}

/// A rate per hour to three significant digits.
fn per_hour_text(rate_per_hour: f64) -> String {
    crate::physics::three_digits(rate_per_hour)
}

/// Where a channel's section lies, for people: `3.58 m, the section of largest static moment`,
/// or the beam point `#1 (8.66 m)`.
fn where_text(live: &Live, id: &str) -> String {
    let report = live.report();
    let Some(channel) = report.by_id(id) else {
        return id.to_owned();
    };
    match channel.location {
        Location::CriticalSection => format!(
            "{:.2} m, the section of largest static moment",
            report.critical_section
        ),
        Location::Point(i) => report
            .points
            .get(i)
            .map_or_else(|| id.to_owned(), |p| format!("{} ({:.2} m)", p.name, p.x)),
        _ => channel.label.clone(),
    }
}

impl TripReadout {
    /// Shows the trip readout of `live`.
    pub fn ui(&mut self, ui: &mut Ui, live: &Live) {
        let report = live.report();
        ui.add_space(6.0);
        ui.heading("Trip");
        let Some(trip) = &report.trip else {
            ui.label(
                RichText::new("no trip statistics: the spectral solution failed")
                    .color(WARNING_RED),
            );
            return;
        };
        ui.label(format!(
            "length {:.2} h ({:.1} km at {} m/s)",
            trip.duration / HOUR,
            trip.distance / 1e3,
            live.scenario().run.speed
        ))
        .on_hover_text(
            "Set by trip.duration (s) or trip.distance (m) in the link or the scenario TOML; \
             one hour by default",
        );
        ui.small(
            "stationary Gaussian response: Rice's crossing rates, Davenport's expected largest \
             value over the trip",
        );
        if let Some(m) = largest_expected_moment(trip) {
            let label = report
                .by_id(&m.id)
                .map_or(m.id.as_str(), |c| c.label.as_str());
            ui.label(format!("expected peak moment: {} ({label})", peak_text(m)))
                .on_hover_text(
                    "The largest dynamic bending moment expected over the trip, ± its standard \
                 deviation, at the point where it is largest",
                );
        }
        if let Some(c) = largest_expected_stress(trip)
            && let Some(total) = c.expected_peak_total
        {
            let limit = live.scenario().beam.section.tensile_strength;
            let text = RichText::new(format!(
                "expected peak tensile stress: {:.3} MPa at {}{}",
                total * 1e-6,
                where_text(live, &c.id),
                limit.map_or(String::new(), |f| format!(" (limit {:.2} MPa)", f * 1e-6))
            ));
            ui.label(if limit.is_some_and(|f| total > f) {
                text.color(WARNING_RED).strong()
            } else {
                text
            })
            .on_hover_text(format!(
                "Static stress of the beam's weight on its braces plus the expected largest \
                 dynamic stress, σ = M/W at the extreme fibre; the section is {}",
                if report.section.assumed {
                    "the assumed concrete rectangle fitted to EI and ρA"
                } else {
                    "the scenario's"
                }
            ));
            if let Some(x) = &c.critical {
                let text = RichText::new(format!(
                    "P(passes the limit in the trip) {:.3}",
                    x.probability_in_trip
                ));
                ui.label(if x.probability_in_trip > 0.5 {
                    text.color(WARNING_RED)
                } else {
                    text
                });
            }
            if let Some(d) = c.damage {
                let text = RichText::new(format!(
                    "fatigue damage of the trip: {:.2e} (Dirlik; narrow band {:.2e})",
                    d.dirlik_trip, d.narrow_band_trip
                ));
                ui.label(if d.dirlik_trip >= 1.0 {
                    text.color(WARNING_RED).strong()
                } else {
                    text
                })
                .on_hover_text(
                    "Palmgren–Miner: 1 uses up the fatigue life the S–N curve allows; the \
                     narrow-band value is an upper bound",
                );
            }
        }
        for (event, title) in [
            ("slack", "slack events per hour"),
            ("lift-off", "tyre lift-offs per hour"),
        ] {
            let rows: Vec<(String, f64)> = trip
                .channels
                .iter()
                .filter(|c| c.critical_event == Some(event))
                .filter_map(|c| {
                    let name = report.by_id(&c.id).map_or(c.id.clone(), |v| {
                        v.label.trim_end_matches(" force").to_owned()
                    });
                    Some((name, c.critical.as_ref()?.per_hour()))
                })
                .collect();
            if rows.is_empty() {
                continue;
            }
            ui.horizontal_wrapped(|ui| {
                ui.label(format!("{title}:"));
                for (name, per_hour) in rows {
                    let text = RichText::new(format!("{name} {}", per_hour_text(per_hour)));
                    ui.label(if per_hour > SIGN_CHANGES_PER_HOUR {
                        text.color(WARNING_RED).strong()
                    } else {
                        text
                    });
                }
            });
        }
        for c in &trip.channels {
            for x in &c.thresholds {
                let passed = c.expected_peak.is_some_and(|p| p > x.level);
                let text = RichText::new(format!(
                    "{} > {} {}: P(trip peak exceeds) {:.3}",
                    c.id,
                    c.quantity.format(x.level),
                    c.quantity.display().1,
                    x.probability_in_trip
                ));
                ui.label(if passed {
                    text.color(WARNING_RED)
                } else {
                    text
                });
            }
        }
        for w in &report.warnings {
            ui.label(RichText::new(format!("warning: {}", w.message)).color(WARNING_RED));
        }
    }
}
