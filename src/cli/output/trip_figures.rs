//! The figures of `beamride trip --out DIR`, for the stress at the section of largest static
//! moment (`crit.stress`): its PSD, the distribution of the trip's largest tensile stress, and
//! which frequencies do the fatigue damage.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use plotters::style::RGBColor;

use super::svg::{Figure, Panel, Series, point_color, write_svg};
use crate::physics::{
    Location, Model, Quantity, Report, SnCurve, SpectralMoments, SpectralSolver, TripChannel,
    dirlik_damage_rate,
};

/// Frequencies of the figures: log-spaced over the road's temporal band `v·[nmin, nmax]`.
fn frequencies(model: &Model, n: usize) -> Vec<f64> {
    let s = &model.scenario;
    let (lo, hi) = (s.run.speed * s.road.band_min, s.run.speed * s.road.band_max);
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The spectral moments of a PSD given at `f` (Hz), `(unit)²/Hz`, up to index `k` inclusive,
/// by trapezoids.
fn moments_up_to(f: &[f64], psd: &[f64], k: usize) -> SpectralMoments {
    let mut m = SpectralMoments::default();
    for i in 1..=k.min(f.len() - 1) {
        let h = f[i] - f[i - 1];
        let term = |j: usize, p: i32| (2.0 * std::f64::consts::PI * f[j]).powi(p) * psd[j];
        m.m0 += 0.5 * h * (term(i - 1, 0) + term(i, 0));
        m.m1 += 0.5 * h * (term(i - 1, 1) + term(i, 1));
        m.m2 += 0.5 * h * (term(i - 1, 2) + term(i, 2));
        m.m4 += 0.5 * h * (term(i - 1, 4) + term(i, 4));
    }
    m
}

/// The PSD of every stress channel, MPa²/Hz.
fn psd_figure(model: &Model, solver: &SpectralSolver, f: &[f64]) -> Figure {
    let series = model
        .channels()
        .iter()
        .filter(|c| c.quantity == Quantity::BendingStress)
        .map(|c| {
            let psd = solver.response_psd(&model.input, &c.functional, f);
            let (color, dashed) = match c.location {
                Location::Point(i) => (point_color(i), false),
                _ => (RGBColor(20, 20, 20), true),
            };
            Series {
                label: c.label.clone(),
                color,
                dashed,
                markers: false,
                points: f
                    .iter()
                    .zip(psd)
                    .filter(|(_, p)| *p > 0.0)
                    .map(|(&f, p)| (f, p * 1e-12))
                    .collect(),
            }
        })
        .collect();
    Figure {
        title: "Bending stress PSD (one-sided)".into(),
        x_label: "frequency [Hz]".into(),
        log_x: true,
        categories: None,
        panels: vec![Panel {
            title: String::new(),
            y_label: "PSD [MPa²/Hz]".into(),
            log_y: true,
            series,
        }],
        columns: 1,
    }
}

/// The density of the trip's largest total tensile stress at `crit`, from the Poisson model of
/// up-crossings behind Davenport's peak factor: `P(max ≤ s + x) = exp(−ν0·T·exp(−x²/2σ²))`.
fn peak_figure(c: &TripChannel, duration: f64, limit: Option<f64>) -> Figure {
    let sigma = c.rms;
    let n = c.zero_upcrossing_rate * duration;
    let s0 = c.static_value.unwrap_or(0.0).abs();
    let cdf = |x: f64| (-n * (-x * x / (2.0 * sigma * sigma)).exp()).exp();
    let (lo, hi) = (0.0, 8.0 * sigma);
    let k = 400;
    let h = (hi - lo) / k as f64;
    let density: Vec<(f64, f64)> = (1..k)
        .map(|i| {
            let x = lo + i as f64 * h;
            (
                (s0 + x) * 1e-6,
                (cdf(x + 0.5 * h) - cdf(x - 0.5 * h)) / (h * 1e-6),
            )
        })
        .collect();
    let top = density.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut series = vec![Series {
        label: format!("largest tensile stress over the trip ({})", c.id),
        color: RGBColor(30, 90, 180),
        dashed: false,
        markers: false,
        points: density,
    }];
    if let Some(total) = c.expected_peak_total {
        series.push(Series {
            label: "expected (Davenport)".into(),
            color: RGBColor(20, 20, 20),
            dashed: true,
            markers: false,
            points: vec![(total * 1e-6, 0.0), (total * 1e-6, top)],
        });
    }
    if let Some(f) = limit {
        series.push(Series {
            label: "tensile strength".into(),
            color: RGBColor(200, 30, 30),
            dashed: false,
            markers: false,
            points: vec![(f * 1e-6, 0.0), (f * 1e-6, top)],
        });
    }
    Figure {
        title: "Distribution of the trip's largest tensile stress (static + dynamic)".into(),
        x_label: "stress [MPa]".into(),
        log_x: false,
        categories: None,
        panels: vec![Panel {
            title: String::new(),
            y_label: "probability density [1/MPa]".into(),
            log_y: false,
            series,
        }],
        columns: 1,
    }
}

/// The share of Dirlik's damage done by frequencies up to `f`, for the S–N slopes 3, 4, 5 and
/// the scenario's: the damage of the stress PSD cut off at `f` over that of the whole.
fn damage_figure(f: &[f64], psd: &[f64], curve: Option<&SnCurve>) -> Figure {
    let mut slopes = vec![3.0, 4.0, 5.0];
    if let Some(c) = curve
        && !slopes.contains(&c.slope)
    {
        slopes.push(c.slope);
    }
    let last = f.len() - 1;
    let series = slopes
        .iter()
        .enumerate()
        .map(|(i, &slope)| {
            let curve = SnCurve {
                slope,
                ..SnCurve::default()
            };
            let total = dirlik_damage_rate(&moments_up_to(f, psd, last), &curve);
            Series {
                label: format!("S–N slope m = {slope}"),
                color: point_color(i),
                dashed: false,
                markers: false,
                points: (1..=last)
                    .map(|k| {
                        let d = dirlik_damage_rate(&moments_up_to(f, psd, k), &curve);
                        (f[k], if total > 0.0 { d / total } else { 0.0 })
                    })
                    .collect(),
            }
        })
        .collect();
    Figure {
        title: "Which frequencies do the fatigue damage: Dirlik's damage of the stress PSD cut \
                off at f, over the whole"
            .into(),
        x_label: "frequency f [Hz]".into(),
        log_x: true,
        categories: None,
        panels: vec![Panel {
            title: String::new(),
            y_label: "share of the damage".into(),
            log_y: false,
            series,
        }],
        columns: 1,
    }
}

/// Writes the trip's figures into `dir` and returns their paths.
pub fn write_trip_figures(
    model: &Model,
    report: &Report,
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    let Some(trip) = &report.trip else {
        return Ok(Vec::new());
    };
    let Some(crit) = trip.by_id("crit.stress") else {
        return Ok(Vec::new());
    };
    let solver = SpectralSolver::new(&model.structure).context("the spectral solver failed")?;
    let f = frequencies(model, 400);
    let channel = model
        .channels()
        .into_iter()
        .find(|c| c.id == crit.id)
        .context("no crit.stress channel")?;
    let psd = solver.response_psd(&model.input, &channel.functional, &f);
    let figures = [
        ("stress_psd.svg", psd_figure(model, &solver, &f)),
        (
            "peak_distribution.svg",
            peak_figure(
                crit,
                trip.duration,
                model.scenario.beam.section.tensile_strength,
            ),
        ),
        (
            "damage_by_frequency.svg",
            damage_figure(&f, &psd, model.scenario.fatigue.as_ref()),
        ),
    ];
    let mut out = Vec::new();
    for (name, fig) in figures {
        let path = dir.join(name);
        write_svg(&fig, &path)?;
        out.push(path);
    }
    Ok(out)
}
