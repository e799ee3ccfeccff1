//! The route's readout at the top of the readouts panel while a route plays: the leg playing,
//! and the route's totals (its length and time, the expected largest stress over it with the leg
//! most likely to hold it, the fatigue damage and each leg's share) from the route report. The
//! tables below it are the current leg's.

use egui::{RichText, Ui};

use crate::physics::{Quantity, RouteChannel, RouteReport, Scenario, three_digits};

use super::route_player::RoutePlayer;

/// The stress channel of the largest expected total over the route, if any.
fn most_stressed(r: &RouteReport) -> Option<&RouteChannel> {
    let stress = |c: &&RouteChannel| {
        r.legs[0]
            .trip
            .by_id(&c.id)
            .is_some_and(|t| t.quantity == Quantity::BendingStress)
    };
    r.channels.iter().filter(stress).max_by(|a, b| {
        let total = |c: &RouteChannel| c.expected_peak_total.unwrap_or(0.0);
        total(a).total_cmp(&total(b))
    })
}

/// Shows the readout (nothing without a route).
pub fn route_readout_ui(ui: &mut Ui, s: &Scenario, player: &mut RoutePlayer) {
    if s.route.is_empty() {
        return;
    }
    let current = player.current(s);
    let name = s.route[current].label(current);
    ui.heading("Route");
    let report = match player.report(s) {
        Some(Ok(r)) => r,
        Some(Err(e)) => {
            ui.colored_label(
                super::trip_readout::WARNING_RED,
                format!("No route totals: {e}"),
            );
            return;
        }
        None => return,
    };
    ui.label(format!(
        "{} legs, {:.1} km, {:.2} h. Playing leg {} of {}, {name}: the values below are its own.",
        report.legs.len(),
        report.distance / 1e3,
        report.duration / 3600.0,
        current + 1,
        report.legs.len()
    ));
    let Some(stress) = most_stressed(report) else {
        return;
    };
    let q = Quantity::BendingStress;
    let unit = q.display().1;
    if let (Some(m), Some(sd)) = (stress.expected_peak, stress.peak_spread) {
        let on = stress
            .peak_leg
            .and_then(|i| report.legs.get(i))
            .map_or(String::new(), |l| format!(", most likely on {}", l.name));
        ui.label(format!(
            "Expected largest dynamic stress over the route: {} ± {} {unit}{on}",
            q.format(m),
            q.format(sd)
        ))
        .on_hover_text(
            "From the product of the legs' peak distributions, not the worst leg's peak",
        );
    }
    if let Some(c) = &stress.critical
        && let Some(event) = stress.critical_event
    {
        ui.label(format!(
            "{event}: {} expected over the route, chance {:.3} (1 − Π(1 − Pᵢ))",
            three_digits(c.expected),
            c.probability
        ));
    }
    let damage = stress.damage.as_ref();
    egui::Grid::new("route legs readout")
        .num_columns(if damage.is_some() { 4 } else { 3 })
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            ui.label(RichText::new("time [h]").italics());
            ui.label(RichText::new(format!("peak [{unit}]")).italics());
            if damage.is_some() {
                ui.label(RichText::new("damage share").italics());
            }
            ui.end_row();
            for (i, leg) in report.legs.iter().enumerate() {
                let text = RichText::new(&leg.name);
                ui.label(if i == current { text.strong() } else { text });
                ui.label(format!("{:.2}", leg.trip.duration / 3600.0));
                let peak = leg
                    .trip
                    .by_id(&stress.id)
                    .and_then(|c| c.expected_peak)
                    .map_or("-".to_owned(), |p| q.format(p));
                ui.label(peak);
                if let Some(d) = damage {
                    ui.label(format!("{:.1} %", 100.0 * d.shares[i]));
                }
                ui.end_row();
            }
        });
    if let Some(d) = damage {
        ui.label(format!(
            "Fatigue damage over the route (Dirlik, Miner's sum): {}",
            three_digits(d.dirlik)
        ));
    }
    ui.separator();
}
