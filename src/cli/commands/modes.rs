//! `beamride modes`: natural frequencies of the whole undamped system, and the beam's damping (the
//! Rayleigh fit, or the modal model's ratio per free-beam mode).

use clap::Args;

use crate::cli::args::StructureArgs;
use crate::cli::output;
use crate::physics::{DampingModel, Structure};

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
        let mut json = serde_json::json!({
            "frequencies_hz": freqs,
            "dofs": names,
            "mode_shapes": shapes,
            "rayleigh": {
                "alpha": rayleigh.alpha,
                "beta": rayleigh.beta,
                "fitted_frequencies_hz": rayleigh.frequencies_hz(),
            },
        });
        // The paper's model needs no word (and keeps the paper's output as it was).
        if !s.beam.damping_model.is_paper() {
            json["beam_damping"] = beam_damping_json(&structure, s.beam.damping_model);
        }
        return output::print_json(&json);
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
    match s.beam.damping_model {
        DampingModel::Rayleigh => out.push_str(&format!(
            "Rayleigh: alpha = {:.4e} 1/s, beta = {:.4e} s (fitted at {f1:.3} and {f2:.3} Hz)\n",
            rayleigh.alpha, rayleigh.beta
        )),
        DampingModel::RelativeRayleigh => out.push_str(&format!(
            "Rayleigh on the velocity relative to the truck bed: alpha = {:.4e} 1/s, beta = \
             {:.4e} s (fitted at {f1:.3} and {f2:.3} Hz)\n",
            rayleigh.alpha, rayleigh.beta
        )),
        DampingModel::Modal => {
            out.push_str("modal damping of the free beam's elastic modes:\n");
            for (k, (omega, zeta)) in structure.beam_damping.modal_ratios.iter().enumerate() {
                out.push_str(&format!(
                    "{:>3}  {:>10.4} Hz   ζ = {:.2} %\n",
                    k + 1,
                    omega / (2.0 * std::f64::consts::PI),
                    100.0 * zeta
                ));
            }
        }
    }
    output::emit(&out);
    Ok(())
}

/// The beam's damping model and, for the modal one, each free-beam mode's ratio.
fn beam_damping_json(structure: &Structure, model: DampingModel) -> serde_json::Value {
    let modes: Vec<serde_json::Value> = structure
        .beam_damping
        .modal_ratios
        .iter()
        .map(|(omega, zeta)| {
            serde_json::json!({
                "frequency_hz": omega / (2.0 * std::f64::consts::PI),
                "damping_ratio": zeta,
            })
        })
        .collect();
    serde_json::json!({ "model": model.key(), "modes": modes })
}
