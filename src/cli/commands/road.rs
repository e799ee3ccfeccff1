//! `beamride road`: the road realisation of a scenario, its summary and optionally its profile.
//!
//! By default the road the scenario's time runs drive on (`simulate`, `rms --method newmark`:
//! period speed × duration), so an exported profile is the one those commands used; `--length`
//! asks for another, and `--length 0` for the shortest, the one the web app drives on.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

use crate::cli::args::ScenarioArgs;
use crate::cli::output;
use crate::physics::RoadProfile;

/// `beamride road`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true, args_conflicts_with_subcommands = true)]
pub struct RoadArgs {
    #[command(subcommand)]
    action: Option<Box<RoadAction>>,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Shortest period of the realisation, m. Default: speed × duration, the road `simulate`
    /// and `rms --method newmark` drive on with the same flags; 0 gives the shortest allowed,
    /// 10/nmin, the road the web app drives on.
    #[arg(long, value_name = "M")]
    length: Option<f64>,
    /// Write the profile at the grid points as CSV: position, height, slope.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// What `beamride road` does besides describing the realisation.
#[derive(Debug, clap::Subcommand)]
enum RoadAction {
    /// The displacement PSD (Welch) against the ISO 8608 classes, the fitted Gd(n0), waviness
    /// and class, and the International Roughness Index per 100 m and over the whole, of a
    /// measured profile (CSV) or, without a file, of the scenario's synthetic road.
    Analyse(super::road_analyse::AnalyseArgs),
}

/// Runs `beamride road`.
pub fn run(a: &RoadArgs) -> anyhow::Result<()> {
    if let Some(action) = &a.action {
        let RoadAction::Analyse(analyse) = action.as_ref();
        return super::road_analyse::run(analyse);
    }
    let s = a.scenario.build()?;
    let road = match a.length {
        // One road per scenario: the time runs' (period speed × duration).
        None => RoadProfile::for_run(&s),
        Some(length) => {
            if !(length.is_finite() && (0.0..=1e7).contains(&length)) {
                anyhow::bail!("--length = {length} is out of range: 0 to 1e7 m");
            }
            RoadProfile::generate(&s.road, length)
        }
    };
    if let Some(out) = &a.out {
        let file = std::fs::File::create(out)
            .with_context(|| format!("cannot create {}", out.display()))?;
        let mut w = csv::Writer::from_writer(std::io::BufWriter::new(file));
        w.write_record(["x_m", "height_m", "slope"])?;
        for (x, _) in road.grid_heights() {
            let r = road.point(x);
            w.write_record([
                format!("{x}"),
                format!("{:e}", r.height),
                format!("{:e}", r.slope),
            ])?;
        }
        w.flush()?;
    }
    let r = road.summary();
    if a.json {
        return output::print_json(&r);
    }
    output::emit(&format!(
        "road grade {} seed {}, band {}..{} cycles/m\nperiod {:.3} m on {} grid points ({:.4} m \
         apart)\nRMS height {:.6e} m (band integral: {:.6e} m)\ndigest {}\n",
        r.grade,
        r.seed,
        r.band_min,
        r.band_max,
        r.period_m,
        r.grid_points,
        r.grid_spacing_m,
        r.rms_height_m,
        r.band_rms_m,
        r.digest
    ));
    Ok(())
}
