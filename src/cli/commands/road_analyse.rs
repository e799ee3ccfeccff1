//! `beamride road analyse [FILE]`: what describes a road — its displacement PSD against the
//! ISO 8608 classes, the fitted `Gd(n0)`, waviness and class, and the IRI per 100 m and over
//! the whole — for a measured profile (CSV) or, without a file, the scenario's synthetic road.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

use crate::cli::args::ScenarioArgs;
use crate::cli::output;
use crate::physics::{
    MeasuredProfile, RoadAnalysis, RoadProfile, analyse_measured, analyse_synthetic,
};

/// `beamride road analyse`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct AnalyseArgs {
    /// A measured profile: CSV whose first row names a distance and an elevation column with
    /// their units, metres or millimetres (`distance_m,elevation_mm`). Without it, the
    /// scenario's synthetic road.
    #[arg(value_name = "FILE.csv")]
    file: Option<PathBuf>,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Length of the synthetic road analysed, m (default: speed × duration, the road the time
    /// runs drive on). Not with a file.
    #[arg(long, value_name = "M", conflicts_with = "file")]
    length: Option<f64>,
    /// Write DIR/road_psd.csv, road_bands.csv, road_iri.csv and the figures road_psd.svg and
    /// road_iri.svg.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

/// Runs `beamride road analyse`.
pub fn run(a: &AnalyseArgs) -> anyhow::Result<()> {
    let s = a.scenario.build()?;
    let analysis = match &a.file {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            let profile = MeasuredProfile::parse(&path.display().to_string(), &text)?;
            analyse_measured(&profile, (s.road.band_min, s.road.band_max))
        }
        None if s.road.profile.is_some() => {
            let profile = s.road.profile.as_ref().and_then(|p| p.profile());
            // A validated scenario's profile has been read.
            let profile = profile.context("the scenario's road.profile has not been read")?;
            analyse_measured(profile, (s.road.band_min, s.road.band_max))
        }
        None => {
            let length = match a.length {
                None => s.run_road_length(),
                Some(l) if l.is_finite() && (0.0..=1e7).contains(&l) => l,
                Some(l) => anyhow::bail!("--length = {l} is out of range: 0 to 1e7 m"),
            };
            analyse_synthetic(&RoadProfile::generate(&s.road, length))
        }
    };
    if let Some(dir) = &a.out {
        output::road_figures::write(&analysis, dir)?;
    }
    if a.json {
        return output::print_json(&analysis);
    }
    output::emit(&table(&analysis));
    Ok(())
}

/// The analysis as a few lines of text.
pub fn table(r: &RoadAnalysis) -> String {
    let mut out = format!(
        "road        {}: {:.1} m at {:.4} m spacing ({} points)\n",
        r.source, r.length_m, r.spacing_m, r.points
    );
    for note in &r.notes {
        out += &format!("            {note}\n");
    }
    out += &format!("RMS height  {:.3} mm\n", 1e3 * r.rms_height_m);
    out += &format!(
        "PSD         Welch: Hann window, 50 % overlap, {} segments of {} points ({:.1} m); \
         resolves {:.4}..{:.3} cycles/m\n",
        r.segments,
        r.segment_points,
        r.segment_points as f64 * r.spacing_m,
        r.resolved_band.0,
        r.resolved_band.1
    );
    match &r.fit {
        Some(f) => {
            let (lo, hi) = f.class.roughness_limits();
            let range = match (lo > 0.0, hi.is_finite()) {
                (false, _) => format!("below {:.0}e-6", hi * 1e6),
                (true, true) => format!("{:.0}e-6 to {:.0}e-6", lo * 1e6, hi * 1e6),
                (true, false) => format!("from {:.0}e-6", lo * 1e6),
            };
            out += &format!(
                "ISO 8608    Gd(n0) = {:.3e} m³, w = {:.2} (fit over {} third-octave bands, \
                 {:.4}..{:.3} cycles/m)\n            with w = 2: Gd(n0) = {:.3e} m³: class {} \
                 ({}: {range} m³)\n",
                f.roughness,
                f.waviness,
                f.bands,
                f.band.0,
                f.band.1,
                f.roughness_at_waviness_2,
                f.class,
                f.class.quality(),
            );
        }
        None => {
            out += "ISO 8608    no fit: fewer than two third-octave bands of the scenario's band \
                    are resolved (a longer or finer profile, or a wider --band-min/--band-max)\n"
        }
    }
    let sections: Vec<f64> = r.iri.sections.iter().map(|s| s.iri).collect();
    let (lo, hi) = sections
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    out += &format!("IRI         {:.2} m/km over the whole", r.iri.overall);
    if sections.len() > 1 {
        out += &format!(
            "; per 100 m from {lo:.2} to {hi:.2} m/km ({} sections)",
            sections.len()
        );
    }
    out += &format!(
        "\n            golden quarter car at 80 km/h, {}-point moving average (250 mm)\n",
        r.iri.average_points
    );
    out
}
