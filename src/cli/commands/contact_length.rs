//! `beamride contact-length`: the tyre footprint from tyre data and the static axle loads (the
//! paper's Eqs. 11–15), every intermediate shown.

use clap::Args;

use crate::cli::args::ScenarioArgs;
use crate::cli::output;
use crate::physics::{ContactModel, GRAVITY, Statics, Structure, TyreData, structure_footprint};

/// `beamride contact-length`.
#[derive(Debug, Args)]
pub struct ContactLengthArgs {
    /// Vehicle, beam and tyre data (tyre width, pressure and count: --tyre-width, --pressure,
    /// --tyres).
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `beamride contact-length`.
pub fn run(a: &ContactLengthArgs) -> anyhow::Result<()> {
    let mut s = a.scenario.build()?;
    let tyre = s.contact.tyre.clone().unwrap_or_else(|| {
        eprintln!(
            "note: no tyre data given (--tyre-width, --pressure, --tyres); using the defaults"
        );
        TyreData::default()
    });
    s.contact.tyre = None;
    s.contact.model = ContactModel::Patch;
    let structure = Structure::new(&s)?;
    let f = structure_footprint(&structure, &s.contact, &tyre)?;
    let total = structure.total_weight(GRAVITY);
    let used = f.lengths.iter().sum::<f64>() / f.lengths.len() as f64;
    if a.json {
        return output::print_json(&serde_json::json!({
            "tyre": tyre,
            "tyre_radius_m": s.contact.tyre_radius,
            "area_ratio": s.contact.area_ratio,
            "total_weight_n": total,
            "footprint": f,
            "contact_length_m": used,
        }));
    }
    let mut out = format!(
        "tyre footprint from the paper's Eqs. 11–15: {} tyres of width {} m, radius {} m, \
         standard pressure {} Pa, γ = {}\n",
        tyre.count, tyre.width, s.contact.tyre_radius, tyre.pressure, s.contact.area_ratio
    );
    out.push_str(&format!(
        "total weight G = {:.1} kN; Eq. 11 argument 12.5·G[kN]/(n·lb·R·P) = {:.4}; mean \
         deflection Δ = {:.3} mm\n",
        total / 1e3,
        f.eq11_argument,
        1e3 * f.mean_deflection
    ));
    out.push_str(&format!(
        "{:<8} {:>14} {:>14} {:>16} {:>9} {:>9} {:>12} {:>14}\n",
        "axle",
        "axle load [N]",
        "per tyre [N]",
        "P_w (Eq.12) [Pa]",
        "alpha",
        "beta",
        "Δ_i [mm]",
        "l_tx [m]"
    ));
    let axle_loads = Statics::solve(&structure)?.tyre_loads;
    for (i, load) in axle_loads.iter().enumerate() {
        out.push_str(&format!(
            "{:<8} {:>14.1} {:>14.1} {:>16.4e} {:>9.5} {:>9.4} {:>12.4} {:>14.4}\n",
            i + 1,
            load,
            f.tyre_loads[i],
            f.practical_pressures[i],
            f.alpha[i],
            f.beta[i],
            1e3 * f.deflections[i],
            f.lengths[i]
        ));
    }
    out.push_str(&format!(
        "contact length used for every tyre: {used:.4} m (the paper uses 0.16 m; G is read in \
         kN, see docs/paper-comparison.md)\n"
    ));
    output::emit(&out);
    Ok(())
}
