//! `beamride trip --route`: the route's one-page report — the legs, then every channel's
//! answers over the whole route with each leg's share — and its figure of the peak and the
//! damage by leg.

use std::fmt::Write as _;
use std::path::Path;

use super::svg::{Figure, Panel, Series, point_color, write_svg};
use crate::physics::{Quantity, RouteChannel, RouteReport, RouteRun, three_digits};

/// The quantity of a channel, from the legs' trip reports.
fn quantity_of(r: &RouteReport, id: &str) -> Option<Quantity> {
    r.legs[0].trip.by_id(id).map(|c| c.quantity)
}

/// The stress channel of the largest expected total over the route, if any.
fn most_stressed(r: &RouteReport) -> Option<&RouteChannel> {
    r.channels
        .iter()
        .filter(|c| quantity_of(r, &c.id) == Some(Quantity::BendingStress))
        .max_by(|a, b| {
            a.expected_peak_total
                .unwrap_or(0.0)
                .total_cmp(&b.expected_peak_total.unwrap_or(0.0))
        })
}

/// The route as Markdown.
pub fn route_page(r: &RouteReport) -> String {
    let mut out = String::new();
    macro_rules! line {
        ($($t:tt)*) => {{ let _ = writeln!(out, $($t)*); }};
    }
    line!(
        "# Route: {} legs, {:.1} km, {:.2} h\n",
        r.legs.len(),
        r.distance / 1e3,
        r.duration / 3600.0
    );
    line!(
        "Each leg is the stationary Gaussian response on its road at its speed (spectral \
         moments); over the route the expected crossings and the fatigue damage add leg by \
         leg, the chance of at least one crossing is 1 − Π(1 − Pᵢ), and the largest value has \
         the product of the legs' distributions.\n"
    );
    let stress = most_stressed(r);
    line!("## Legs\n");
    let key = stress.map(|c| c.id.clone());
    let head = key
        .as_deref()
        .map(|id| {
            let unit = quantity_of(r, id).map_or("", |q| q.display().1);
            format!(" {id} expected peak [{unit}] |")
        })
        .unwrap_or_default();
    let damage_head = if stress.is_some_and(|c| c.damage.is_some()) {
        " damage (Dirlik) | share of damage |"
    } else {
        ""
    };
    line!("| leg | road | speed [m/s] | distance [km] | time [h] |{head}{damage_head}");
    let columns = 5 + usize::from(key.is_some()) + if damage_head.is_empty() { 0 } else { 2 };
    line!("|{}", "---|".repeat(columns));
    for (i, leg) in r.legs.iter().enumerate() {
        let mut row = format!(
            "| {} | {} | {} | {:.2} | {:.3} |",
            leg.name,
            leg.road,
            leg.speed,
            leg.trip.distance / 1e3,
            leg.trip.duration / 3600.0
        );
        if let Some(id) = &key
            && let Some(c) = leg.trip.by_id(id)
        {
            row += &format!(
                " {} |",
                c.expected_peak
                    .map_or("-".to_owned(), |p| c.quantity.format(p))
            );
            if let (Some(d), Some(total)) = (&c.damage, stress.and_then(|s| s.damage.as_ref())) {
                row += &format!(
                    " {} | {:.1} % |",
                    three_digits(d.dirlik_trip),
                    100.0 * total.shares[i]
                );
            }
        }
        line!("{row}");
    }
    line!("\n## Over the route\n");
    line!(
        "| channel | unit | expected peak ± spread | most likely on | event | expected in route \
         | P in route | by leg |"
    );
    line!("|---|---|---|---|---|---|---|---|");
    for c in &r.channels {
        let Some(q) = quantity_of(r, &c.id) else {
            continue;
        };
        let peak = match (c.expected_peak, c.peak_spread) {
            (Some(m), Some(s)) => format!("{} ± {}", q.format(m), q.format(s)),
            _ => "-".to_owned(),
        };
        let on = c
            .peak_leg
            .and_then(|i| r.legs.get(i))
            .map_or("-".to_owned(), |l| l.name.clone());
        let (event, expected, p, shares) = match (&c.critical_event, &c.critical) {
            (Some(e), Some(x)) => (
                (*e).to_owned(),
                three_digits(x.expected),
                format!("{:.3}", x.probability),
                shares_text(&x.shares),
            ),
            _ => ("".into(), "".into(), "".into(), "".into()),
        };
        line!(
            "| {} | {} | {peak} | {on} | {event} | {expected} | {p} | {shares} |",
            c.id,
            q.display().1
        );
        for t in &c.thresholds {
            line!(
                "| {} | {} | | | passes {} | {} | {:.3} | {} |",
                c.id,
                q.display().1,
                q.format(t.level),
                three_digits(t.expected),
                t.probability,
                shares_text(&t.shares)
            );
        }
        if let Some(d) = &c.damage {
            line!(
                "| {} | | | | fatigue damage (Dirlik; narrow band {}) | {} | | {} |",
                c.id,
                three_digits(d.narrow_band),
                three_digits(d.dirlik),
                shares_text(&d.shares)
            );
        }
    }
    out
}

/// Shares as whole per cents, `61 / 30 / 9 %`.
fn shares_text(shares: &[f64]) -> String {
    let parts: Vec<String> = shares.iter().map(|s| format!("{:.0}", 100.0 * s)).collect();
    format!("{} %", parts.join(" / "))
}

/// Writes `route.svg`: the expected largest value of the most stressed channel on each leg and
/// over the route, and each leg's share of the damage (or of the critical crossings).
pub fn write_route_figure(r: &RouteReport, dir: &Path) -> anyhow::Result<std::path::PathBuf> {
    let names: Vec<String> = r.legs.iter().map(|l| l.name.clone()).collect();
    let stress = most_stressed(r).or(r.channels.first());
    let mut panels = Vec::new();
    if let Some(c) = stress
        && let Some(q) = quantity_of(r, &c.id)
    {
        let scale = q.display().0;
        let legs: Vec<(f64, f64)> = r
            .legs
            .iter()
            .enumerate()
            .filter_map(|(i, l)| {
                l.trip
                    .by_id(&c.id)
                    .and_then(|t| t.expected_peak)
                    .map(|p| (i as f64, p * scale))
            })
            .collect();
        let mut series = vec![Series {
            label: "on the leg alone".into(),
            color: point_color(0),
            dashed: false,
            markers: true,
            points: legs,
        }];
        if let Some(p) = c.expected_peak {
            series.push(Series {
                label: "over the whole route".into(),
                color: point_color(1),
                dashed: true,
                markers: false,
                points: vec![(-0.3, p * scale), (names.len() as f64 - 0.7, p * scale)],
            });
        }
        panels.push(Panel {
            title: format!("Expected largest {} by leg", c.id),
            y_label: format!("{} [{}]", c.id, q.display().1),
            log_y: false,
            series,
        });
        let (title, shares) = match (&c.damage, &c.critical) {
            (Some(d), _) => ("Share of the fatigue damage", d.shares.clone()),
            (None, Some(x)) => ("Share of the critical crossings", x.shares.clone()),
            _ => ("", Vec::new()),
        };
        if !shares.is_empty() {
            panels.push(Panel {
                title: title.into(),
                y_label: "share [%]".into(),
                log_y: false,
                series: vec![Series {
                    label: String::new(),
                    color: point_color(2),
                    dashed: false,
                    markers: true,
                    points: shares
                        .iter()
                        .enumerate()
                        .map(|(i, s)| (i as f64, 100.0 * s))
                        .collect(),
                }],
            });
        }
    }
    let path = dir.join("route.svg");
    let columns = panels.len().max(1);
    write_svg(
        &Figure {
            title: format!(
                "Route of {} legs, {:.1} km: the peak and the damage by leg",
                r.legs.len(),
                r.distance / 1e3
            ),
            x_label: "leg".into(),
            log_x: false,
            categories: Some(names),
            panels,
            columns,
        },
        &path,
    )?;
    Ok(path)
}

/// `trip --route --time-run`: the time run over the route beside the route's exact answers.
pub fn time_run_section(run: &RouteRun, r: &RouteReport) -> String {
    let mut out = String::new();
    macro_rules! line {
        ($($t:tt)*) => {{ let _ = writeln!(out, $($t)*); }};
    }
    line!("\n## Time run over the route\n");
    line!(
        "The legs driven in order on one road by Newmark-β (step {:.3} ms, after {:.1} s on \
         the first leg's road). At each boundary the road cross-fades from one leg's to the \
         next over the longest wavelength either has, with power-complementary weights, so \
         the roughness changes without a dip. The truck drives that blend at the lower of the \
         two speeds, slowing down before it or speeding up after it at a constant \
         acceleration. \
         A step counts to the leg or zone the last axle is on. A leg's time run is one \
         realisation of its road: its RMS differs from the exact one by the realisation's \
         scatter, and just after a zone by the response it carries out of it. A zone has no \
         exact value: it is not stationary.\n",
        1e3 * run.time_step,
        run.warm_up
    );
    if !run.transitions.is_empty() {
        line!(
            "| boundary at [km] | road's blend [m] | speed [m/s] | speed change over [m] | \
             acceleration [m/s²] |"
        );
        line!("|---|---|---|---|---|");
        for t in &run.transitions {
            line!(
                "| {:.3} | {:.0} | {} → {} | {:.0} | {:+.2} |",
                t.at / 1e3,
                t.length,
                t.speeds.0,
                t.speeds.1,
                t.speed_change.1,
                t.acceleration()
            );
        }
        line!();
    }
    // The headline channels: the most stressed section, and the beam point shaken hardest.
    let stress = most_stressed(r).map(|c| c.id.clone());
    let shaken = r
        .channels
        .iter()
        .filter(|c| quantity_of(r, &c.id) == Some(Quantity::Acceleration))
        .filter(|c| c.id.starts_with('p'))
        .max_by(|a, b| {
            let rms = |c: &RouteChannel| r.legs[0].trip.by_id(&c.id).map_or(0.0, |t| t.rms);
            rms(a).total_cmp(&rms(b))
        })
        .map(|c| c.id.clone());
    let ids: Vec<String> = stress.iter().chain(&shaken).cloned().collect();
    let mut head = "| leg | time [s] |".to_owned();
    for id in &ids {
        let unit = quantity_of(r, id).map_or("", |q| q.display().1);
        head += &format!(" {id} RMS run / exact [{unit}] | {id} peak [{unit}] |");
    }
    let damage = stress
        .as_deref()
        .and_then(|id| run.channel(id))
        .filter(|&k| run.rainflow_damage[k].is_some());
    if damage.is_some() {
        head += " rainflow damage | Dirlik damage |";
    }
    let lift_offs = !run.contacts.is_empty();
    if lift_offs {
        head += " lift-offs |";
    }
    line!("{head}");
    line!("|{}", "---|".repeat(head.matches('|').count() - 1));
    for part in &run.parts {
        let exact = |id: &str| part.leg.and_then(|i| r.legs[i].trip.by_id(id));
        let mut row = format!("| {} | {:.1} |", part.name, part.time);
        for id in &ids {
            let (Some(k), Some(q)) = (run.channel(id), quantity_of(r, id)) else {
                continue;
            };
            row += &format!(
                " {} / {} | {} |",
                q.format(part.rms[k]),
                exact(id).map_or("-".to_owned(), |c| q.format(c.rms)),
                q.format(part.peak[k])
            );
        }
        if let Some(k) = damage {
            let dirlik = stress
                .as_deref()
                .and_then(exact)
                .and_then(|c| c.damage.as_ref())
                .map(|d| d.dirlik_per_hour * part.time / 3600.0);
            row += &format!(
                " {} | {} |",
                part.rainflow_damage[k].map_or("-".to_owned(), three_digits),
                dirlik.map_or("-".to_owned(), three_digits)
            );
        }
        if lift_offs {
            row += &format!(" {} |", part.lift_offs.iter().sum::<u64>());
        }
        line!("{row}");
    }
    if let Some(k) = damage {
        let whole = run.rainflow_damage[k].unwrap_or(0.0);
        let legs: f64 = run.parts.iter().filter_map(|l| l.rainflow_damage[k]).sum();
        line!(
            "\nRainflow damage at {} over the route counted as one record: {}; the parts' own \
             counts add to {} ({:+.2} %: the cycles that span the parts' boundaries, which a \
             part's own count leaves as half cycles).",
            run.channels[k],
            three_digits(whole),
            three_digits(legs),
            100.0 * (whole / legs - 1.0)
        );
    }
    out
}
