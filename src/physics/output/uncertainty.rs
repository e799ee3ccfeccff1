//! Monte Carlo over what is not known (`docs/model.md` §22): one design judged on many
//! scenarios whose uncertain inputs are drawn from stated distributions (seeded, so the same
//! draws every time and everywhere), the probability that each limit holds with its 95 %
//! confidence interval, and the inputs whose draws the failures lean on.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::physics::output::advisor::DesignPoint;
use crate::physics::output::sensitivity::{
    Spring, evaluate_scenarios, scale_speed, scale_springs, scale_sprung_mass,
    set_beam_damping_ratio,
};
use crate::physics::scenario::Scenario;
use crate::physics::scenario::design::DesignSpace;

/// Draws unless asked otherwise.
pub const DEFAULT_DRAWS: usize = 1000;
/// Most draws accepted.
pub const MAX_DRAWS: usize = 100_000;
/// Log-standard deviation of the suspensions' and tyres' stiffness and damping factors (the
/// sensitivity's ±20 % is then ±2σ).
pub const SPRING_SIGMA: f64 = 0.1;
/// Log-standard deviation of the bodies' mass factor (±10 % is ±2σ).
pub const MASS_SIGMA: f64 = 0.05;
/// Log-standard deviation of the speed factor (±10 % is ±2σ).
pub const SPEED_SIGMA: f64 = 0.05;
/// The beam's damping ratio is log-uniform between these.
pub const BEAM_DAMPING_RANGE: (f64, f64) = (0.01, 0.05);
/// The two-sided 95 % normal quantile, for the Wilson interval.
const Z95: f64 = 1.959_963_984_540_054;

/// The uncertain inputs drawn, in the order of a draw's `z`.
pub const UNCERTAIN_INPUTS: [&str; 7] = [
    "suspension stiffness",
    "suspension damping",
    "tyre stiffness",
    "tyre damping",
    "vehicle mass",
    "beam damping ratio",
    "speed",
];

/// How often one limit held over the draws.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LimitOdds {
    /// The limit, `peak:p1.rel_disp<=0.1`.
    pub limit: String,
    /// Draws in which it held.
    pub held: usize,
    /// `held / draws`.
    pub probability: f64,
    /// Wilson's 95 % interval of that probability.
    pub interval: (f64, f64),
}

/// An input and how the failing draws lean on it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Driver {
    /// The input.
    pub input: String,
    /// The mean of its standardised draw over the draws that broke a limit (0 when none did):
    /// `+1` means failures come with the input a standard deviation above its assumed value.
    pub mean_when_failing: f64,
}

/// What the draws found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Uncertainty {
    /// Draws made.
    pub draws: usize,
    /// The seed.
    pub seed: u64,
    /// Each limit's odds, in the space's order.
    pub limits: Vec<LimitOdds>,
    /// The odds that every limit held at once.
    pub all: LimitOdds,
    /// Draws that could not be evaluated (counted as failures).
    pub failed_to_evaluate: usize,
    /// The objective's mean and standard deviation over the draws evaluated.
    pub objective: (f64, f64),
    /// The inputs, the one the failures lean on most first.
    pub drivers: Vec<Driver>,
}

/// Wilson's score interval of `k` successes in `n` trials at 95 %.
pub fn wilson_interval(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = Z95 / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// A standard normal draw (Box–Muller; `1 − u` keeps the logarithm finite).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let (u, v): (f64, f64) = (rng.random(), rng.random());
    (-2.0 * (1.0 - u).ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

/// `draws` draws of the uncertain inputs from `seed`, each a standard normal per input.
pub fn standard_draws(draws: usize, seed: u64) -> Vec<[f64; 7]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..draws)
        .map(|_| std::array::from_fn(|_| normal(&mut rng)))
        .collect()
}

/// `base` with one draw `z` (standard normals, one per [`UNCERTAIN_INPUTS`]) applied.
pub fn drawn_scenario(base: &Scenario, z: &[f64; 7]) -> Scenario {
    let mut s = base.clone();
    let f = |k: usize, sigma: f64| (sigma * z[k]).exp();
    let springs = [
        Spring::SuspensionStiffness,
        Spring::SuspensionDamping,
        Spring::TyreStiffness,
        Spring::TyreDamping,
    ];
    for (k, spring) in springs.into_iter().enumerate() {
        scale_springs(&mut s, spring, f(k, SPRING_SIGMA));
    }
    scale_sprung_mass(&mut s, f(4, MASS_SIGMA));
    // Log-uniform: the normal draw through its distribution function.
    let (lo, hi) = BEAM_DAMPING_RANGE;
    let u = 0.5 * (1.0 + libm::erf(z[5] / std::f64::consts::SQRT_2));
    set_beam_damping_ratio(&mut s, lo * (hi / lo).powf(u));
    scale_speed(&mut s, f(6, SPEED_SIGMA));
    s
}

/// The design `values` of `space` on `draws` scenarios drawn around `base` from `seed`.
pub fn uncertainty(
    base: &Scenario,
    space: &DesignSpace,
    values: &[f64],
    draws: usize,
    seed: u64,
) -> Uncertainty {
    let zs = standard_draws(draws, seed);
    let scenarios: Vec<Scenario> = zs.iter().map(|z| drawn_scenario(base, z)).collect();
    let points: Vec<DesignPoint> = evaluate_scenarios(&scenarios, space, values);
    let odds = |limit: String, held: usize| LimitOdds {
        limit,
        held,
        probability: if draws > 0 {
            held as f64 / draws as f64
        } else {
            0.0
        },
        interval: wilson_interval(held, draws),
    };
    let limits = space
        .limits
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let held = points
                .iter()
                .filter(|p| p.error.is_none() && p.margins[i] >= 0.0)
                .count();
            odds(format!("{}<={}", l.criterion.name(), l.limit), held)
        })
        .collect();
    let failing: Vec<usize> = (0..draws).filter(|&k| !points[k].feasible).collect();
    let all = odds("every limit".into(), draws - failing.len());
    let evaluated: Vec<f64> = points
        .iter()
        .filter(|p| p.error.is_none())
        .map(|p| p.objective)
        .collect();
    let n = evaluated.len().max(1) as f64;
    let mean = evaluated.iter().sum::<f64>() / n;
    let spread = (evaluated.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    let mut drivers: Vec<Driver> = UNCERTAIN_INPUTS
        .iter()
        .enumerate()
        .map(|(k, name)| Driver {
            input: (*name).to_owned(),
            mean_when_failing: if failing.is_empty() {
                0.0
            } else {
                failing.iter().map(|&d| zs[d][k]).sum::<f64>() / failing.len() as f64
            },
        })
        .collect();
    drivers.sort_by(|a, b| {
        b.mean_when_failing
            .abs()
            .total_cmp(&a.mean_when_failing.abs())
    });
    Uncertainty {
        draws,
        seed,
        limits,
        all,
        failed_to_evaluate: points.iter().filter(|p| p.error.is_some()).count(),
        objective: (mean, spread),
        drivers,
    }
}
