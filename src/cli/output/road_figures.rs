//! `beamride road analyse --out DIR`: the PSD, its band averages and the IRI as CSV, and two
//! figures — the PSD against the fitted class's ISO 8608 limits (log–log) and the IRI per
//! 100 m.

use std::path::Path;

use anyhow::Context as _;

use super::svg::{Figure, Panel, Series, write_svg};
use crate::physics::{REFERENCE_FREQUENCY, RoadAnalysis};

/// Lines of the Welch PSD are drawn averaged over this fraction of an octave (the CSV has all).
const DRAWN_BANDS_PER_OCTAVE: f64 = 24.0;

/// Writes the CSV files and figures of `r` into `dir`.
pub fn write(r: &RoadAnalysis, dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut w = csv::Writer::from_path(dir.join("road_psd.csv"))?;
    w.write_record(["frequency_cycles_per_m", "psd_m3"])?;
    for (f, d) in r.psd.frequencies.iter().zip(&r.psd.density) {
        w.write_record([format!("{f}"), format!("{d:e}")])?;
    }
    w.flush()?;
    let mut w = csv::Writer::from_path(dir.join("road_bands.csv"))?;
    w.write_record([
        "centre_cycles_per_m",
        "low_cycles_per_m",
        "high_cycles_per_m",
        "psd_m3",
        "lines",
        "fit_psd_m3",
    ])?;
    for b in &r.bands {
        let fit = r.fit.map_or(String::new(), |f| {
            format!(
                "{:e}",
                f.roughness * (b.centre / REFERENCE_FREQUENCY).powf(-f.waviness)
            )
        });
        w.write_record([
            format!("{}", b.centre),
            format!("{}", b.low),
            format!("{}", b.high),
            format!("{:e}", b.density),
            format!("{}", b.lines),
            fit,
        ])?;
    }
    w.flush()?;
    let mut w = csv::Writer::from_path(dir.join("road_iri.csv"))?;
    w.write_record(["start_m", "end_m", "iri_m_per_km"])?;
    for s in &r.iri.sections {
        w.write_record([
            format!("{}", s.start),
            format!("{}", s.end),
            format!("{}", s.iri),
        ])?;
    }
    w.flush()?;
    write_svg(&psd_figure(r), &dir.join("road_psd.svg"))?;
    write_svg(&iri_figure(r), &dir.join("road_iri.svg"))?;
    Ok(())
}

fn psd_figure(r: &RoadAnalysis) -> Figure {
    let (lo, hi) = r.resolved_band;
    // Beyond a band-limited road's edge the lines fall to round-off: drawn down to a
    // hundredth of the lowest band average, so the axis stays on the road.
    let floor = r
        .bands
        .iter()
        .map(|b| b.density)
        .fold(f64::INFINITY, f64::min)
        / 100.0;
    // The lines averaged over narrow log bands: a readable curve of a few hundred points.
    let mut drawn = Vec::new();
    let (mut sum, mut count, mut band) = (0.0, 0usize, None);
    for (f, d) in r.psd.frequencies.iter().zip(&r.psd.density) {
        if !(lo..=hi).contains(f) || *d <= 0.0 || *d < floor {
            continue;
        }
        let k = (DRAWN_BANDS_PER_OCTAVE * f.log2()).floor() as i64;
        if band.is_some_and(|b| b != k) && count > 0 {
            drawn.push((band_centre(band), sum / count as f64));
            (sum, count) = (0.0, 0);
        }
        band = Some(k);
        sum += d;
        count += 1;
    }
    if count > 0 {
        drawn.push((band_centre(band), sum / count as f64));
    }
    let mut series = vec![Series {
        label: "Welch PSD".into(),
        color: plotters::style::RGBColor(150, 150, 150),
        dashed: false,
        markers: false,
        points: drawn,
    }];
    series.push(Series {
        label: "third-octave bands".into(),
        color: plotters::style::RGBColor(31, 119, 180),
        dashed: false,
        markers: true,
        points: r.bands.iter().map(|b| (b.centre, b.density)).collect(),
    });
    let line = |gd: f64, w: f64, (a, b): (f64, f64)| {
        (0..=20)
            .map(|i| {
                let n = a * (b / a).powf(i as f64 / 20.0);
                (n, gd * (n / REFERENCE_FREQUENCY).powf(-w))
            })
            .collect::<Vec<_>>()
    };
    let mut title = format!("Displacement PSD of {}", r.source);
    if let Some(f) = r.fit {
        title = format!(
            "{title}: Gd(n0) = {:.2e} m³, w = {:.2}, class {}",
            f.roughness, f.waviness, f.class
        );
        series.push(Series {
            label: "ISO 8608 fit".into(),
            color: plotters::style::RGBColor(214, 39, 40),
            dashed: false,
            markers: false,
            points: line(f.roughness, f.waviness, f.band),
        });
        let (low, high) = f.class.roughness_limits();
        for (limit, name) in [(low, "lower"), (high, "upper")] {
            if limit > 0.0 && limit.is_finite() {
                series.push(Series {
                    label: format!("class {} {name} limit", f.class),
                    color: plotters::style::RGBColor(60, 60, 60),
                    dashed: true,
                    markers: false,
                    points: line(limit, 2.0, (lo, hi)),
                });
            }
        }
    }
    Figure {
        title,
        x_label: "spatial frequency n (cycles/m)".into(),
        log_x: true,
        categories: None,
        panels: vec![Panel {
            title: String::new(),
            y_label: "Gd(n) (m³)".into(),
            log_y: true,
            series,
        }],
        columns: 1,
    }
}

/// The geometric centre of drawn band `k`.
fn band_centre(band: Option<i64>) -> f64 {
    let k = band.unwrap_or(0) as f64 + 0.5;
    (k / DRAWN_BANDS_PER_OCTAVE).exp2()
}

fn iri_figure(r: &RoadAnalysis) -> Figure {
    let steps: Vec<(f64, f64)> = r
        .iri
        .sections
        .iter()
        .flat_map(|s| [(s.start, s.iri), (s.end, s.iri)])
        .collect();
    let (start, end) = (0.0, r.length_m);
    Figure {
        title: format!(
            "IRI of {} per {} m: {:.2} m/km over the whole",
            r.source,
            crate::physics::IRI_SECTION_LENGTH,
            r.iri.overall
        ),
        x_label: "distance (m)".into(),
        log_x: false,
        categories: None,
        panels: vec![Panel {
            title: String::new(),
            y_label: "IRI (m/km)".into(),
            log_y: false,
            series: vec![
                Series {
                    label: "per section".into(),
                    color: plotters::style::RGBColor(31, 119, 180),
                    dashed: false,
                    markers: false,
                    points: steps,
                },
                Series {
                    label: "whole road".into(),
                    color: plotters::style::RGBColor(214, 39, 40),
                    dashed: true,
                    markers: false,
                    points: vec![(start, r.iri.overall), (end, r.iri.overall)],
                },
            ],
        }],
        columns: 1,
    }
}
