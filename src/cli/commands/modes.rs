//! `beamride modes`: natural frequencies of the whole undamped system, and the Rayleigh fit.

use clap::Args;

use crate::cli::args::StructureArgs;
use crate::cli::output;
use crate::physics::Structure;

/// `beamride modes`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct ModesArgs {
    #[command(flatten)]
    structure: StructureArgs,
    /// Print JSON: `{"frequencies_hz": […], …}`.
    #[arg(long)]
    json: bool,
}

/// Runs `beamride modes`.
pub fn run(a: &ModesArgs) -> anyhow::Result<()> {
    let s = a.structure.build()?;
    let structure = Structure::new(&s)?;
    let modes = structure.modes()?;
    let freqs = modes.frequencies_hz();
    let names = structure.dofs.names();
    let rayleigh = &structure.rayleigh;
    if a.json {
        let shapes: Vec<Vec<f64>> = (0..freqs.len())
            .map(|k| modes.shapes.column(k).iter().copied().collect())
            .collect();
        return output::print_json(&serde_json::json!({
            "frequencies_hz": freqs,
            "dofs": names,
            "mode_shapes": shapes,
            "rayleigh": {
                "alpha": rayleigh.alpha,
                "beta": rayleigh.beta,
                "fitted_frequencies_hz": rayleigh.frequencies_hz(),
            },
        }));
    }
    let mut out = String::from("natural frequencies of the undamped beam-vehicle system\n");
    for (k, f) in freqs.iter().enumerate() {
        // Name the DOF that dominates the mode's kinetic energy.
        let col = modes.shapes.column(k);
        let main = (0..col.len())
            .max_by(|&i, &j| {
                let ei = col[i] * col[i] * structure.mass[(i, i)];
                let ej = col[j] * col[j] * structure.mass[(j, j)];
                ei.total_cmp(&ej)
            })
            .unwrap_or(0);
        out.push_str(&format!(
            "{:>3}  {:>10.4} Hz   (mostly {})\n",
            k + 1,
            f,
            names[main]
        ));
    }
    let [f1, f2] = rayleigh.frequencies_hz();
    out.push_str(&format!(
        "Rayleigh: alpha = {:.4e} 1/s, beta = {:.4e} s (fitted at {f1:.3} and {f2:.3} Hz)\n",
        rayleigh.alpha, rayleigh.beta
    ));
    output::emit(&out);
    Ok(())
}
