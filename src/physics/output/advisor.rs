//! The design advisor (`docs/model.md` §19): searches a design space of one or two variables
//! (brace stiffness, damping, positions) for the design that makes a criterion least while
//! keeping every limit — on a coarse grid, in parallel natively, then refined around the best
//! cell by halving steps — and reports its margins, the feasible range of each variable and how
//! flat the optimum is.
//!
//! A design is judged by the route's spectral answers ([`route_report`]; a scenario without a
//! route is one leg of its road, speed and trip) or, for the static criteria, by the beam's
//! exact shape at rest ([`StaticShape`]).

use serde::{Deserialize, Deserializer, Serialize};

use crate::physics::bound::FieldPath;
use crate::physics::error::ScenarioError;
use crate::physics::model::Structure;
use crate::physics::model::static_shape::StaticShape;
use crate::physics::model::statics::Statics;
use crate::physics::output::channels::{Channel, Quantity};
use crate::physics::output::model::Model;
use crate::physics::output::route::{RouteReport, route_report_of};
use crate::physics::output::trip::{HOUR, critical_event};
use crate::physics::scenario::design::{Criterion, DesignAxis, DesignSpace, DesignVariable};
use crate::physics::scenario::{Leg, Scenario, Strap};

/// Rounds of refinement around the best cell, each halving the step: the optimum is then
/// resolved to a 1/1024 of a grid step.
pub const REFINE_ROUNDS: usize = 10;
/// The optimum is "flat" over the range within this fraction of the best objective.
pub const FLAT_FRACTION: f64 = 0.05;
/// A variable whose feasible values move the objective by less than this fraction of it is one
/// the objective does not care about (a hundredth: far inside what the model's assumptions move
/// it by, `docs/model.md` §19).
pub const INDIFFERENT_FRACTION: f64 = 0.01;
/// Bisections of each edge of a range: to a 1/4096 of a grid step.
pub const EDGE_BISECTIONS: usize = 12;
/// Grid cells refined at most: the best local optima and limit crossings (see
/// `refinement_starts`).
pub const MAX_STARTS: usize = 4;

/// One design and how it fares. Read back from JSON too (the app's worker sends it): a NaN,
/// which JSON writes as `null`, reads back as NaN.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignPoint {
    /// Each variable's value, in the space's order.
    pub values: Vec<f64>,
    /// The objective there (NaN when the design could not be evaluated).
    #[serde(deserialize_with = "nan_if_null")]
    pub objective: f64,
    /// Each limited criterion's value there.
    #[serde(deserialize_with = "nans_if_null")]
    pub limited: Vec<f64>,
    /// Each limit's margin, `(limit − value)/|limit|` (negative: broken).
    #[serde(deserialize_with = "nans_if_null")]
    pub margins: Vec<f64>,
    /// Whether every limit holds (and the design could be evaluated).
    pub feasible: bool,
    /// Why the design could not be evaluated, if it could not (e.g. braces in the wrong order).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// A number JSON wrote as `null` (it was not finite) read as NaN.
fn nan_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Numbers JSON wrote as `null` read as NaN.
fn nans_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let values = Vec::<Option<f64>>::deserialize(d)?;
    Ok(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
}

/// What the advisor found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Advice {
    /// The question.
    pub space: DesignSpace,
    /// The coarse grid, the first variable varying fastest.
    pub grid: Vec<DesignPoint>,
    /// The recommended design (refined), if any design is feasible.
    pub best: Option<DesignPoint>,
    /// Without a feasible design: the grid point that breaks its limits least.
    pub nearest_miss: Option<DesignPoint>,
    /// Each variable's feasible range through the recommended design, the others held there
    /// (its edges bisected to [`EDGE_BISECTIONS`]).
    pub feasible_range: Vec<Option<(f64, f64)>>,
    /// Each variable's range through the recommended design within [`FLAT_FRACTION`] of its
    /// objective (and feasible), the others held.
    pub flat_range: Vec<Option<(f64, f64)>>,
    /// Each variable the objective does not care about: it changes by less than
    /// [`INDIFFERENT_FRACTION`] over the variable's feasible range through the recommended
    /// design, whose value of it is then the one that keeps the limits with most margin.
    pub indifferent: Vec<bool>,
    /// Designs evaluated in all.
    pub evaluations: usize,
}

/// `base` with the design `values` of `axes` set.
pub fn apply_design(base: &Scenario, axes: &[DesignAxis], values: &[f64]) -> Scenario {
    let mut s = base.clone();
    for (a, &v) in axes.iter().zip(values) {
        let b = &mut s.braces;
        match a.variable {
            DesignVariable::BraceStiffness => {
                b.front.stiffness = v;
                b.rear.stiffness = v;
            }
            DesignVariable::FrontStiffness => b.front.stiffness = v,
            DesignVariable::RearStiffness => b.rear.stiffness = v,
            DesignVariable::BraceDamping => {
                b.front.damping = v;
                b.rear.damping = v;
            }
            DesignVariable::SupportOverhang => {
                b.rear.beam_position = v;
                b.front.beam_position = s.beam.length - v;
            }
            DesignVariable::FrontPosition => b.front.beam_position = v,
            DesignVariable::RearPosition => b.rear.beam_position = v,
            DesignVariable::StrapPretension => {
                for strap in &mut s.straps {
                    strap.pretension = v;
                }
            }
            DesignVariable::StrapStiffness => {
                for strap in &mut s.straps {
                    strap.stiffness = v;
                }
            }
        }
    }
    s
}

/// The route a design is judged on: the scenario's, or one leg of its road, speed and trip.
fn judged_route(s: &Scenario) -> Scenario {
    let mut s = s.clone();
    if s.route.is_empty() {
        s.route.push(Leg {
            speed: Some(s.run.speed),
            duration: Some(s.trip_duration()),
            ..Leg::default()
        });
    }
    s
}

/// What a design is measured on: the route's answers, or the beam's shape at rest.
struct Answers {
    route: Option<RouteReport>,
    shape: Option<StaticShape>,
    /// The scenario the route was judged on (its whole channel list names a missing one).
    judged: Scenario,
}

/// Whether criterion `c` reads channel `ch` of a scenario whose tensile strength is
/// `tensile_strength` (the static criteria read none): the route is integrated for those alone.
fn reads(c: &Criterion, ch: &Channel, tensile_strength: Option<f64>) -> bool {
    match c {
        Criterion::Stress | Criterion::Damage => ch.quantity == Quantity::BendingStress,
        Criterion::Peak(id) | Criterion::Total(id) => ch.id == *id,
        Criterion::LiftOff => critical_event(ch.quantity, tensile_strength).is_some(),
        Criterion::SlackPerHour => critical_event(ch.quantity, tensile_strength) == Some("slack"),
        Criterion::StaticMoment
        | Criterion::StaticDeflection
        | Criterion::EndSlope
        | Criterion::LengthChange => false,
    }
}

impl Answers {
    fn of(
        s: &Scenario,
        criteria: &[&Criterion],
        needs_route: bool,
        needs_shape: bool,
        needs_sections: bool,
    ) -> Result<Self, ScenarioError> {
        let mut judged = judged_route(s);
        if needs_sections {
            // The stress over the beam, not at the points alone: the sections of locally
            // largest static moment join the points (a design moves them).
            let structure = Structure::new(s)?;
            let statics = Statics::solve(&structure)?;
            judged.add_points(&StaticShape::of(&structure, &statics).moment_peaks());
        }
        let tensile_strength = s.beam.section.tensile_strength;
        let keep = |ch: &Channel| criteria.iter().any(|c| reads(c, ch, tensile_strength));
        let route = needs_route
            .then(|| route_report_of(&judged, &keep))
            .transpose()?;
        let shape = if needs_shape {
            let structure = Structure::new(s)?;
            let statics = Statics::solve(&structure)?;
            Some(StaticShape::of(&structure, &statics))
        } else {
            None
        };
        Ok(Self {
            route,
            shape,
            judged,
        })
    }

    /// The value of `c`.
    fn value(&self, c: &Criterion) -> Result<f64, ScenarioError> {
        if let Some(shape) = &self.shape {
            match c {
                Criterion::StaticMoment => return Ok(shape.largest_moment()),
                Criterion::StaticDeflection => return Ok(shape.largest_deflection()),
                Criterion::EndSlope => return Ok(shape.end_slope()),
                Criterion::LengthChange => return Ok(shape.length_change()),
                _ => {}
            }
        }
        let Some(r) = &self.route else {
            return Err(ScenarioError::Numerical(format!(
                "{} needs the route's answers",
                c.name()
            )));
        };
        let quantity = |id: &str| r.legs[0].trip.by_id(id).map(|c| c.quantity);
        let stresses = || {
            r.channels
                .iter()
                .filter(move |c| quantity(&c.id) == Some(Quantity::BendingStress))
        };
        let channel = |id: &str| {
            r.by_id(id).ok_or_else(|| ScenarioError::Inconsistent {
                field: format!("advise.{}", c.name()),
                message: format!(
                    "no channel {id:?}: the channels are {}",
                    Model::new(&self.judged)
                        .map(|m| m
                            .channels()
                            .iter()
                            .map(|c| c.id.clone())
                            .collect::<Vec<_>>()
                            .join(", "))
                        .unwrap_or_default()
                ),
            })
        };
        let hours = r.duration / HOUR;
        Ok(match c {
            Criterion::Stress => stresses()
                .filter_map(|c| c.expected_peak_total)
                .fold(0.0, f64::max),
            Criterion::Damage => {
                let damage = stresses()
                    .filter_map(|c| c.damage.as_ref())
                    .map(|d| d.dirlik);
                let mut any = false;
                let largest = damage.fold(0.0, |m: f64, d| {
                    any = true;
                    m.max(d)
                });
                if !any {
                    return Err(ScenarioError::Inconsistent {
                        field: "advise.damage".into(),
                        message: "fatigue damage needs an S–N curve (--sn-curve)".into(),
                    });
                }
                largest
            }
            Criterion::Peak(id) => channel(id)?.expected_peak.unwrap_or(f64::NAN),
            Criterion::Total(id) => channel(id)?.expected_peak_total.unwrap_or(f64::NAN),
            Criterion::LiftOff => {
                let none: f64 = r
                    .channels
                    .iter()
                    .filter_map(|c| c.critical.as_ref().filter(|_| c.critical_event.is_some()))
                    .map(|x| 1.0 - x.probability)
                    .product();
                1.0 - none
            }
            Criterion::SlackPerHour => {
                r.channels
                    .iter()
                    .filter(|c| c.critical_event == Some("slack"))
                    .filter_map(|c| c.critical.as_ref())
                    .map(|x| x.expected)
                    .sum::<f64>()
                    / hours
            }
            Criterion::StaticMoment
            | Criterion::StaticDeflection
            | Criterion::EndSlope
            | Criterion::LengthChange => unreachable_static(c)?,
        })
    }
}

/// A static criterion asked of answers without the shape (cannot happen: `Answers::of` is
/// told what the space needs).
fn unreachable_static(c: &Criterion) -> Result<f64, ScenarioError> {
    Err(ScenarioError::Numerical(format!(
        "{} needs the beam's static shape",
        c.name()
    )))
}

/// Evaluates one design: `base` with `values` of the space's variables set, judged by its
/// objective and limits (what each grid point of [`advise`] is).
pub fn evaluate_design(base: &Scenario, space: &DesignSpace, values: &[f64]) -> DesignPoint {
    let s = apply_design(base, &space.axes, values);
    let criteria: Vec<&Criterion> = std::iter::once(&space.objective)
        .chain(space.limits.iter().map(|l| &l.criterion))
        .collect();
    let needs_sections = criteria
        .iter()
        .any(|c| matches!(c, Criterion::Stress | Criterion::Damage));
    let needs_shape = criteria.iter().any(|c| c.is_static());
    let needs_route = criteria.iter().any(|c| !c.is_static());
    let result = s
        .validate()
        .and_then(|_| Answers::of(&s, &criteria, needs_route, needs_shape, needs_sections))
        .and_then(|a| {
            criteria
                .iter()
                .map(|c| a.value(c))
                .collect::<Result<Vec<f64>, _>>()
        });
    match result {
        Ok(v) => {
            let limited = v[1..].to_vec();
            let margins: Vec<f64> = space
                .limits
                .iter()
                .zip(&limited)
                .map(|(l, &x)| (l.limit - x) / l.limit.abs().max(f64::MIN_POSITIVE))
                .collect();
            let feasible = v[0].is_finite() && margins.iter().all(|&m| m >= 0.0);
            DesignPoint {
                values: values.to_vec(),
                objective: v[0],
                limited,
                margins,
                feasible,
                error: None,
            }
        }
        Err(e) => DesignPoint {
            values: values.to_vec(),
            objective: f64::NAN,
            limited: vec![f64::NAN; space.limits.len()],
            margins: vec![f64::NAN; space.limits.len()],
            feasible: false,
            error: Some(e.to_string()),
        },
    }
}

/// Evaluates `designs`, side by side natively.
pub(crate) fn evaluate_all(
    base: &Scenario,
    space: &DesignSpace,
    designs: &[Vec<f64>],
) -> Vec<DesignPoint> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        designs
            .par_iter()
            .map(|v| evaluate_design(base, space, v))
            .collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        designs
            .iter()
            .map(|v| evaluate_design(base, space, v))
            .collect()
    }
}

/// Whether `a` is a better feasible design than `b`.
fn better(a: &DesignPoint, b: Option<&DesignPoint>) -> bool {
    a.feasible && b.is_none_or(|b| a.objective < b.objective)
}

/// A design's least margin (the limit nearest to breaking); −∞ when it has none to read.
fn least_margin(p: &DesignPoint) -> f64 {
    p.margins.iter().fold(f64::INFINITY, |m, &x| {
        if x.is_nan() {
            f64::NEG_INFINITY
        } else {
            m.min(x)
        }
    })
}

/// Of `feasible` designs, when there are two or more and their objectives and `reference`
/// all lie within [`INDIFFERENT_FRACTION`] of `reference` (the objective does not care), the
/// one with the largest least margin.
fn most_margin_if_indifferent<'a>(
    feasible: &[&'a DesignPoint],
    reference: f64,
) -> Option<&'a DesignPoint> {
    if feasible.len() < 2 {
        return None;
    }
    let (lo, hi) = feasible.iter().fold((reference, reference), |(lo, hi), p| {
        (lo.min(p.objective), hi.max(p.objective))
    });
    (hi - lo <= INDIFFERENT_FRACTION * reference.abs())
        .then(|| {
            feasible
                .iter()
                .copied()
                .max_by(|a, b| least_margin(a).total_cmp(&least_margin(b)))
        })
        .flatten()
}

/// The best of designs already judged (the app's grid): the least objective among the feasible
/// ones or, when they all lie within [`INDIFFERENT_FRACTION`] of it (the objective does not
/// care), the one with the largest least margin, as [`advise`] chooses along a line.
pub fn best_judged<'a>(designs: impl Iterator<Item = &'a DesignPoint>) -> Option<&'a DesignPoint> {
    let feasible: Vec<&DesignPoint> = designs
        .filter(|p| p.feasible && p.objective.is_finite())
        .collect();
    let least = feasible
        .iter()
        .copied()
        .min_by(|a, b| a.objective.total_cmp(&b.objective))?;
    if least.margins.is_empty() {
        return Some(least);
    }
    most_margin_if_indifferent(&feasible, least.objective).or(Some(least))
}

/// On `line` (one variable's grid values through `best`, the others held), when the objective
/// changes by less than [`INDIFFERENT_FRACTION`] of `best`'s over the feasible designs, the
/// feasible design with the largest least margin; `None` when the objective cares.
fn indifferent_choice(line: &[DesignPoint], best: &DesignPoint) -> Option<DesignPoint> {
    let feasible: Vec<&DesignPoint> = line.iter().filter(|p| p.feasible).collect();
    most_margin_if_indifferent(&feasible, best.objective).cloned()
}

/// The coarse grid's designs, the first variable varying fastest.
fn grid_designs(axes: &[DesignAxis]) -> Vec<Vec<f64>> {
    let values: Vec<Vec<f64>> = axes.iter().map(DesignAxis::values).collect();
    let total: usize = axes.iter().map(|a| a.steps).product();
    (0..total)
        .map(|mut k| {
            values
                .iter()
                .map(|v| {
                    let i = k % v.len();
                    k /= v.len();
                    v[i]
                })
                .collect()
        })
        .collect()
}

/// The grid cells to refine from, best first, at most [`MAX_STARTS`]: the feasible cells no
/// feasible neighbour beats (local optima), and the feasible cells beside an infeasible one that
/// is better (the optimum may lie on that limit, between the two). Refining only the best cell
/// misses a constrained optimum whose grid cells are all just infeasible.
fn refinement_starts(axes: &[DesignAxis], grid: &[DesignPoint]) -> Vec<usize> {
    let steps: Vec<usize> = axes.iter().map(|a| a.steps).collect();
    let neighbours = |k: usize| {
        let mut out = Vec::new();
        let mut stride = 1;
        for &n in &steps {
            let i = (k / stride) % n;
            if i > 0 {
                out.push(k - stride);
            }
            if i + 1 < n {
                out.push(k + stride);
            }
            stride *= n;
        }
        out
    };
    let mut starts: Vec<usize> = (0..grid.len())
        .filter(|&k| grid[k].feasible)
        .filter(|&k| {
            let p = &grid[k];
            let ns = neighbours(k);
            let local_best = ns
                .iter()
                .all(|&j| !grid[j].feasible || grid[j].objective >= p.objective);
            let better_beyond_limit = ns.iter().any(|&j| {
                !grid[j].feasible && grid[j].error.is_none() && grid[j].objective < p.objective
            });
            local_best || better_beyond_limit
        })
        .collect();
    starts.sort_by(|&a, &b| grid[a].objective.total_cmp(&grid[b].objective));
    starts.truncate(MAX_STARTS);
    starts
}

/// Pattern search from a feasible `start`: ±h, ±h/2 along each variable (in the fraction of its
/// range), h from one grid step halving each round; a candidate replaces the best only when it
/// is feasible and better. Returns the refined design and the evaluations it took.
fn refine(base: &Scenario, space: &DesignSpace, start: DesignPoint) -> (DesignPoint, usize) {
    let mut best = start;
    let mut evaluations = 0;
    let mut at: Vec<f64> = space
        .axes
        .iter()
        .zip(&best.values)
        .map(|(a, &v)| a.fraction(v))
        .collect();
    let mut step: Vec<f64> = space
        .axes
        .iter()
        .map(|a| 1.0 / (a.steps - 1) as f64)
        .collect();
    for _ in 0..REFINE_ROUNDS {
        let offsets = [-1.0, -0.5, 0.5, 1.0];
        let mut candidates: Vec<Vec<f64>> = vec![at.clone()];
        for (d, h) in step.iter().enumerate() {
            let mut more = Vec::new();
            for c in &candidates {
                for o in offsets {
                    let mut c = c.clone();
                    c[d] = (c[d] + o * h).clamp(0.0, 1.0);
                    more.push(c);
                }
            }
            candidates.extend(more);
        }
        candidates.remove(0);
        let designs: Vec<Vec<f64>> = candidates
            .iter()
            .map(|t| space.axes.iter().zip(t).map(|(a, &t)| a.at(t)).collect())
            .collect();
        evaluations += designs.len();
        for (p, t) in evaluate_all(base, space, &designs)
            .into_iter()
            .zip(candidates)
        {
            if better(&p, Some(&best)) {
                best = p;
                at = t;
            }
        }
        for h in &mut step {
            *h *= 0.5;
        }
    }
    (best, evaluations)
}

/// Searches `space` for `base`'s best design.
pub fn advise(base: &Scenario, space: &DesignSpace) -> Result<Advice, ScenarioError> {
    base.validate()?;
    space.validate(base.beam.length)?;
    if let Some(a) = space.axes.iter().find(|a| {
        matches!(
            a.variable,
            DesignVariable::StrapPretension | DesignVariable::StrapStiffness
        )
    }) && base.straps.is_empty()
    {
        return Err(ScenarioError::Inconsistent {
            field: format!("advise.{}", a.variable.name()),
            message: "the scenario has no tie-down straps (add them with --strap X,K,P or \
                      [[straps]])"
                .into(),
        });
    }
    for a in &space.axes {
        let bound = match a.variable {
            DesignVariable::StrapPretension => Strap::PRETENSION,
            DesignVariable::StrapStiffness => Strap::STIFFNESS,
            _ => continue,
        };
        let field = FieldPath::new("advise").key(a.variable.name());
        bound.check(&field, a.from)?;
        bound.check(&field, a.to)?;
    }
    let designs = grid_designs(&space.axes);
    let grid = evaluate_all(base, space, &designs);
    let mut evaluations = grid.len();
    // A criterion the model cannot give (a channel that does not exist, damage without an S–N
    // curve) fails every design alike: that is the user's error, named.
    if let Some(e) = grid
        .iter()
        .filter_map(|p| p.error.as_deref())
        .find(|e| e.contains("advise."))
        && grid.iter().all(|p| p.error.is_some())
    {
        return Err(ScenarioError::Inconsistent {
            field: "advise".into(),
            message: e.to_owned(),
        });
    }
    let starts = refinement_starts(&space.axes, &grid);
    if starts.is_empty() {
        // The design that breaks its limits least: the smallest worst margin's shortfall.
        let shortfall = |p: &DesignPoint| {
            p.margins.iter().fold(
                0.0,
                |m: f64, &x| if x.is_nan() { f64::INFINITY } else { m.max(-x) },
            )
        };
        let nearest = grid
            .iter()
            .filter(|p| p.error.is_none())
            .min_by(|a, b| shortfall(a).total_cmp(&shortfall(b)))
            .cloned();
        return Ok(Advice {
            space: space.clone(),
            feasible_range: vec![None; space.axes.len()],
            flat_range: vec![None; space.axes.len()],
            indifferent: vec![false; space.axes.len()],
            grid,
            best: None,
            nearest_miss: nearest,
            evaluations,
        });
    }
    let mut best = grid[starts[0]].clone();
    for cell in starts {
        let (refined, n) = refine(base, space, grid[cell].clone());
        evaluations += n;
        if better(&refined, Some(&best)) {
            best = refined;
        }
    }

    // A variable the objective does not care about (it changes by less than
    // [`INDIFFERENT_FRACTION`] over the variable's feasible grid values, the others held) is
    // chosen for the limits instead: the value with the largest least margin. Otherwise the
    // "optimum" is wherever the objective's last figures happen to dip.
    let line_of = |best: &DesignPoint, d: usize| -> Vec<Vec<f64>> {
        let axis = &space.axes[d];
        (0..axis.steps)
            .map(|i| {
                let mut v = best.values.clone();
                v[d] = axis.at(i as f64 / (axis.steps - 1) as f64);
                v
            })
            .collect()
    };
    let mut lines: Vec<Vec<DesignPoint>> = Vec::new();
    let mut indifferent = vec![false; space.axes.len()];
    for (d, indifferent) in indifferent.iter_mut().enumerate() {
        let line = evaluate_all(base, space, &line_of(&best, d));
        evaluations += line.len();
        if !space.limits.is_empty()
            && let Some(choice) = indifferent_choice(&line, &best)
        {
            *indifferent = true;
            if least_margin(&choice) > least_margin(&best) {
                best = choice;
            }
        }
        lines.push(line);
    }
    // The lines of the variables before one whose choice moved the design are re-drawn.
    for (d, line) in lines.iter_mut().enumerate() {
        let held = |p: &DesignPoint| {
            (0..best.values.len()).all(|j| j == d || p.values[j] == best.values[j])
        };
        if !line.first().is_some_and(held) {
            *line = evaluate_all(base, space, &line_of(&best, d));
            evaluations += line.len();
        }
    }

    // Along each variable through the recommended design, the others held there: the run of
    // grid values around it that keeps the limits (and stays near the best), its edges found
    // by bisection.
    let mut feasible_range = Vec::new();
    let mut flat_range = Vec::new();
    let flat_limit = best.objective + FLAT_FRACTION * best.objective.abs();
    for (d, line) in lines.iter().enumerate() {
        let axis = &space.axes[d];
        let on_line = |t: f64| -> Vec<f64> {
            let mut v = best.values.clone();
            v[d] = axis.at(t);
            v
        };
        let ts: Vec<f64> = (0..axis.steps)
            .map(|i| i as f64 / (axis.steps - 1) as f64)
            .collect();
        let t_best = axis.fraction(best.values[d]);
        for (keep, out) in [
            (
                &(|p: &DesignPoint| p.feasible) as &dyn Fn(&DesignPoint) -> bool,
                &mut feasible_range,
            ),
            (
                &(|p: &DesignPoint| p.feasible && p.objective <= flat_limit),
                &mut flat_range,
            ),
        ] {
            // From the best outwards over the grid values that still keep; the first that
            // does not brackets the edge.
            let below = ts.iter().rposition(|&t| t <= t_best).unwrap_or(0);
            let above = ts.iter().position(|&t| t >= t_best).unwrap_or(ts.len() - 1);
            let (inner_lo, outside_lo) = if keep(&line[below]) {
                let mut j = below;
                while j > 0 && keep(&line[j - 1]) {
                    j -= 1;
                }
                (ts[j], j.checked_sub(1).map(|i| ts[i]))
            } else {
                (t_best, Some(ts[below]))
            };
            let (inner_hi, outside_hi) = if keep(&line[above]) {
                let mut j = above;
                while j + 1 < ts.len() && keep(&line[j + 1]) {
                    j += 1;
                }
                (ts[j], ts.get(j + 1).copied())
            } else {
                (t_best, Some(ts[above]))
            };
            let mut edge = |inside: f64, outside: Option<f64>| -> f64 {
                let Some(mut outside) = outside else {
                    return inside;
                };
                let mut inside = inside;
                for _ in 0..EDGE_BISECTIONS {
                    let mid = 0.5 * (inside + outside);
                    evaluations += 1;
                    if keep(&evaluate_design(base, space, &on_line(mid))) {
                        inside = mid;
                    } else {
                        outside = mid;
                    }
                }
                inside
            };
            let (a, b) = (edge(inner_lo, outside_lo), edge(inner_hi, outside_hi));
            out.push(Some((axis.at(a), axis.at(b))));
        }
    }
    Ok(Advice {
        space: space.clone(),
        grid,
        best: Some(best),
        nearest_miss: None,
        feasible_range,
        flat_range,
        indifferent,
        evaluations,
    })
}
