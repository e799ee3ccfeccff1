//! Global adaptive Gauss–Kronrod (7/15 points) of several integrands at once, refined in
//! stages.
//!
//! The components share every evaluation (one evaluation fills all of them). Refinement splits
//! the panel contributing most to the worst relative error of the current stage's components;
//! when they all are below the tolerance their values are frozen and the next stage refines
//! further. So adding a later stage never changes the values of an earlier one.

/// Largest number of panels before giving up refining.
pub const MAX_PANELS: usize = 4000;

/// Kronrod 15-point nodes on [−1, 1] (non-negative half, descending; odd indices are the Gauss
/// 7-point nodes).
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];

/// Kronrod 15-point weights matching [`KRONROD_NODES`].
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];

/// Gauss 7-point weights at the odd Kronrod nodes.
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

#[derive(Clone, Debug)]
struct Panel {
    lo: f64,
    hi: f64,
    value: Vec<f64>,
    error: Vec<f64>,
}

/// The integrals of one stage.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StageResult {
    /// Integral of each of the stage's components, clamped at 0 (they are variances).
    pub values: Vec<f64>,
    /// Largest estimated relative error of the stage's components when they were frozen.
    pub relative_error: f64,
}

/// The result of [`integrate`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Integrals {
    /// Per stage, in order.
    pub stages: Vec<StageResult>,
    /// Integrand evaluations used.
    pub evaluations: usize,
}

/// Integrates `components` integrands over `[cuts[0], cuts[last]]`, starting with the panels
/// between consecutive `cuts`. `f(x, out)` fills `out[c]` with component `c` at `x`;
/// `stage_sizes` splits the components, in order, into stages refined one after the other, each
/// until its relative error is below `tolerance` (or [`MAX_PANELS`] is reached).
pub fn integrate(
    cuts: &[f64],
    stage_sizes: &[usize],
    tolerance: f64,
    mut f: impl FnMut(f64, &mut [f64]),
) -> Integrals {
    let components: usize = stage_sizes.iter().sum();
    let mut scratch = vec![0.0; components];
    let mut evaluations = 0;
    let mut panel = |lo: f64, hi: f64, evaluations: &mut usize| -> Panel {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        let mut kronrod = vec![0.0; components];
        let mut gauss = vec![0.0; components];
        for (i, &x) in KRONROD_NODES.iter().enumerate() {
            let points: &[f64] = if x == 0.0 { &[0.0] } else { &[-x, x] };
            for &t in points {
                f(mid + half * t, &mut scratch);
                *evaluations += 1;
                for c in 0..components {
                    kronrod[c] += KRONROD_WEIGHTS[i] * scratch[c];
                    if i % 2 == 1 {
                        gauss[c] += GAUSS_WEIGHTS[i / 2] * scratch[c];
                    }
                }
            }
        }
        let error = kronrod
            .iter()
            .zip(&gauss)
            .map(|(k, g)| (k - g).abs() * half)
            .collect();
        Panel {
            lo,
            hi,
            value: kronrod.iter().map(|k| k * half).collect(),
            error,
        }
    };

    let mut panels: Vec<Panel> = cuts
        .windows(2)
        .map(|w| panel(w[0], w[1], &mut evaluations))
        .collect();
    let mut stages = Vec::with_capacity(stage_sizes.len());
    let mut first = 0;
    for &size in stage_sizes {
        let range = first..first + size;
        first += size;
        let relative_error;
        loop {
            let mut total = vec![0.0; components];
            let mut error = vec![0.0; components];
            for p in &panels {
                for c in range.clone() {
                    total[c] += p.value[c];
                    error[c] += p.error[c];
                }
            }
            let scale: Vec<f64> = total
                .iter()
                .map(|t| t.abs().max(f64::MIN_POSITIVE))
                .collect();
            let worst_error = range
                .clone()
                .map(|c| error[c] / scale[c])
                .fold(0.0, f64::max);
            if worst_error <= tolerance || panels.len() >= MAX_PANELS {
                relative_error = worst_error;
                break;
            }
            // Split the panel contributing most to the worst relative error.
            let panel_error = |p: &Panel| {
                range
                    .clone()
                    .map(|c| p.error[c] / scale[c])
                    .fold(0.0, f64::max)
            };
            let worst = (0..panels.len())
                .max_by(|&i, &j| panel_error(&panels[i]).total_cmp(&panel_error(&panels[j])))
                .unwrap_or(0);
            let old = panels.swap_remove(worst);
            let mid = 0.5 * (old.lo + old.hi);
            panels.push(panel(old.lo, mid, &mut evaluations));
            panels.push(panel(mid, old.hi, &mut evaluations));
        }
        stages.push(StageResult {
            values: range
                .map(|c| panels.iter().map(|p| p.value[c]).sum::<f64>().max(0.0))
                .collect(),
            relative_error,
        });
    }
    Integrals {
        stages,
        evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Polynomials up to degree 22 are exact on one panel; a peaked integrand converges to its
    /// closed form; a later stage leaves an earlier one's values untouched.
    #[test]
    fn integrates_to_the_closed_forms_stage_by_stage() {
        let r = integrate(&[0.0, 1.0], &[1], 1e-12, |x, out| out[0] = x.powi(22));
        assert!((r.stages[0].values[0] - 1.0 / 23.0).abs() < 1e-15);
        // ∫ 1/(1 + (x/ε)²) dx over [−1, 1] = 2ε·atan(1/ε).
        let eps = 1e-3;
        let peak = |x: f64| 1.0 / (1.0 + (x / eps) * (x / eps));
        let exact = 2.0 * eps * (1.0 / eps).atan();
        let alone = integrate(&[-1.0, 0.3, 1.0], &[1], 1e-10, |x, out| {
            out[0] = 1.0 + x * x
        });
        let staged = integrate(&[-1.0, 0.3, 1.0], &[1, 1], 1e-10, |x, out| {
            out[0] = 1.0 + x * x;
            out[1] = peak(x);
        });
        assert_eq!(alone.stages[0], staged.stages[0]);
        assert!((staged.stages[1].values[0] - exact).abs() < 1e-9 * exact);
        assert!(staged.evaluations > alone.evaluations);
    }
}
