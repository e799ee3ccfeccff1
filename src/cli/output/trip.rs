//! The trip section of a report as text: the per-channel table `rms` appends, the key lines
//! `simulate` prints, and the one-page Markdown report of `beamride trip`.

use std::fmt::Write as _;

use crate::physics::{
    Crossing, Quantity, Report, Scenario, TripChannel, TripReport, largest_expected_moment,
    three_digits,
};

/// `si` in the display unit of `quantity`, with its decimals.
fn shown(quantity: Quantity, si: f64) -> String {
    quantity.format(si)
}

/// `x ± s` in the display unit, or `-` when Davenport's form does not apply.
fn peak_text(c: &TripChannel) -> String {
    match (c.expected_peak, c.peak_spread) {
        (Some(m), Some(s)) => format!("{} ± {}", shown(c.quantity, m), shown(c.quantity, s)),
        _ => "-".to_owned(),
    }
}

/// A rate per hour with the chance of at least one in the trip.
fn crossing_text(event: &str, x: &Crossing) -> String {
    format!(
        "{event} {}/h (P in trip {:.3})",
        three_digits(x.per_hour()),
        x.probability_in_trip
    )
}

/// The trip's length in words: `3600 s (1.00 h), 36.0 km at 10 m/s`.
pub fn trip_length(s: &Scenario, t: &TripReport) -> String {
    format!(
        "{:.0} s ({:.2} h), {:.3} km at {} m/s",
        t.duration,
        t.duration / 3600.0,
        t.distance / 1e3,
        s.run.speed
    )
}

/// The per-channel trip table `beamride rms` appends to its RMS table.
pub fn trip_table(s: &Scenario, r: &Report) -> String {
    let mut out = String::new();
    let Some(t) = &r.trip else {
        return out;
    };
    // Writing to a String cannot fail.
    macro_rules! line {
        ($($t:tt)*) => {{ let _ = writeln!(out, $($t)*); }};
    }
    line!();
    line!(
        "trip {}: the stationary Gaussian response (spectral moments; Rice rates, Davenport \
         peaks)",
        trip_length(s, t)
    );
    line!(
        "{:<16} {:>6} {:>12} {:>9} {:>6} {:>6}  {:<24} critical crossing / thresholds",
        "channel",
        "unit",
        "RMS",
        "ν0 [Hz]",
        "α1",
        "α2",
        "expected peak ± spread"
    );
    for c in &t.channels {
        let mut notes: Vec<String> = Vec::new();
        if let (Some(event), Some(x)) = (c.critical_event, &c.critical) {
            notes.push(crossing_text(event, x));
        }
        for x in &c.thresholds {
            notes.push(format!(
                "> {} {}: {}/h, P(trip peak exceeds) {:.3}",
                shown(c.quantity, x.level),
                c.quantity.display().1,
                three_digits(x.per_hour()),
                x.probability_in_trip
            ));
        }
        line!(
            "{:<16} {:>6} {:>12} {:>9.3} {:>6.3} {:>6.3}  {:<24} {}",
            c.id,
            c.quantity.display().1,
            shown(c.quantity, c.rms),
            c.zero_upcrossing_rate,
            c.alpha1,
            c.alpha2,
            peak_text(c),
            notes.join("; ")
        );
    }
    line!(
        "spectral moments: estimated relative error {:.1e}",
        t.moments_relative_error
    );
    out
}

/// The trip's key lines, printed by `beamride simulate` on stderr: its length, the largest
/// expected moment, each point's expected peak displacement, and each brace's and tyre's
/// sign-change rate.
pub fn trip_key_lines(s: &Scenario, r: &Report) -> Vec<String> {
    let Some(t) = &r.trip else {
        return Vec::new();
    };
    let mut lines = vec![format!(
        "trip {} (stationary prediction, spectral): expected largest dynamic values ± spread",
        trip_length(s, t)
    )];
    if let Some(m) = largest_expected_moment(t) {
        lines.push(format!(
            "  largest moment: {} {} at {} (ν0 {:.3} Hz)",
            peak_text(m),
            m.quantity.display().1,
            m.id,
            m.zero_upcrossing_rate
        ));
    }
    for c in t
        .channels
        .iter()
        .filter(|c| c.quantity == Quantity::Displacement)
    {
        lines.push(format!(
            "  {}: {} {}",
            c.id,
            peak_text(c),
            c.quantity.display().1
        ));
    }
    let events: Vec<String> = t
        .channels
        .iter()
        .filter_map(|c| {
            let (event, x) = (c.critical_event?, c.critical.as_ref()?);
            Some(format!("{} {event} {}/h", c.id, three_digits(x.per_hour())))
        })
        .collect();
    if !events.is_empty() {
        lines.push(format!("  slack / lift-off events: {}", events.join(", ")));
    }
    lines
}

/// A Markdown cell: `|` escaped.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The one-page trip report of `beamride trip`, in Markdown (readable as plain text).
pub fn trip_page(s: &Scenario, r: &Report) -> String {
    let mut out = String::new();
    macro_rules! line {
        ($($t:tt)*) => {{ let _ = writeln!(out, $($t)*); }};
    }
    line!("# beamride trip report");
    line!();
    let Some(t) = &r.trip else {
        line!("No trip statistics: the spectral solution failed.");
        return out;
    };
    line!(
        "- **Trip**: {} ({}); road ISO 8608 grade {}, band {}–{} cycles/m",
        trip_length(s, t),
        if s.trip.distance.is_some() {
            "given as a distance"
        } else if s.trip.duration.is_some() {
            "given as a duration"
        } else {
            "the default hour"
        },
        s.road.grade,
        s.road.band_min,
        s.road.band_max
    );
    line!(
        "- **Set-up**: {} m beam of {} elements, braces {:.3e} / {:.3e} N/m, {} axles, {} \
         contact (footprint {:.3} m)",
        s.beam.length,
        s.beam.elements,
        s.braces.front.stiffness,
        s.braces.rear.stiffness,
        s.vehicle.axles.len(),
        s.contact.model,
        r.contact_length
    );
    line!(
        "- **Method**: stationary Gaussian response of the linear model from its spectral \
         moments; Rice's crossing rates, Davenport's expected largest value over the trip \
         (`docs/model.md`, trip statistics). Moments to an estimated relative error of {:.1e}.",
        t.moments_relative_error
    );
    line!();
    if let Some(m) = largest_expected_moment(t) {
        line!(
            "**Largest expected dynamic moment**: {} {} at {} ({}).",
            peak_text(m),
            m.quantity.display().1,
            m.id,
            r.by_id(&m.id).map_or("", |c| c.label.as_str())
        );
        line!();
    }

    line!("## Braces and tyres");
    line!();
    line!(
        "An event is the total (static + dynamic) force passing zero: a brace going slack, a tyre \
         lifting off (Rice's rate of the dynamic force crossing −static)."
    );
    line!();
    line!(
        "| | static [N] | RMS [N] | RMS / static | ν0 [Hz] | events per hour | P(any in the \
         trip) | expected peak [N] |"
    );
    line!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for c in t.channels.iter().filter(|c| c.critical.is_some()) {
        let Some(x) = &c.critical else { continue };
        let label = r.by_id(&c.id).map_or(c.id.clone(), |v| v.label.clone());
        let st = -x.level;
        line!(
            "| {} ({}) | {st:.0} | {:.0} | {:.3} | {:.3} | {} | {:.3} | {} |",
            cell(&label),
            c.critical_event.unwrap_or(""),
            c.rms,
            c.rms / st.abs().max(f64::MIN_POSITIVE),
            c.zero_upcrossing_rate,
            three_digits(x.per_hour()),
            x.probability_in_trip,
            peak_text(c)
        );
    }
    line!();

    line!("## Every channel");
    line!();
    line!("| channel | unit | RMS | ν0 [Hz] | α1 | α2 | expected peak ± spread |");
    line!("|---|---|---:|---:|---:|---:|---:|");
    for c in &t.channels {
        line!(
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {} |",
            c.id,
            c.quantity.display().1,
            shown(c.quantity, c.rms),
            c.zero_upcrossing_rate,
            c.alpha1,
            c.alpha2,
            peak_text(c)
        );
    }
    line!();

    let thresholds: Vec<(&TripChannel, &Crossing)> = t
        .channels
        .iter()
        .flat_map(|c| c.thresholds.iter().map(move |x| (c, x)))
        .collect();
    if !thresholds.is_empty() {
        line!("## Thresholds");
        line!();
        line!(
            "| channel | level | crossings per hour | expected in the trip | P(the trip's peak \
             exceeds it) |"
        );
        line!("|---|---:|---:|---:|---:|");
        for (c, x) in thresholds {
            line!(
                "| {} | {} {} | {} | {} | {:.4} |",
                c.id,
                shown(c.quantity, x.level),
                c.quantity.display().1,
                three_digits(x.per_hour()),
                three_digits(x.expected_in_trip),
                x.probability_in_trip
            );
        }
        line!();
    }

    line!("## Warnings");
    line!();
    if r.warnings.is_empty() {
        line!(
            "None: every brace and tyre holds (fewer than one sign change an hour, dynamic RMS \
             under a third of the static load)."
        );
    } else {
        for w in &r.warnings {
            line!("- {}", w.message);
        }
    }
    out
}
