//! The design advisor's question (`docs/model.md` §19): the design variables and their ranges,
//! the criterion to make least, and the limits the design must keep. `beamride advise` reads
//! them from flags (`--vary support-overhang=0.4..4`, `--minimise stress`,
//! `--limit total:brace1.force<=2e5`).

use serde::{Deserialize, Serialize};

use crate::physics::error::ScenarioError;

/// Most variables a design space may have (a curve or a map).
pub const MAX_DESIGN_VARIABLES: usize = 2;
/// Fewest and most grid values per variable.
pub const DESIGN_STEPS: (usize, usize) = (3, 201);
/// Grid values per variable when none are given.
pub const DEFAULT_DESIGN_STEPS: usize = 21;

/// A design variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DesignVariable {
    /// Both braces' stiffness, N/m (equal-ratio steps).
    BraceStiffness,
    /// The front brace's stiffness, N/m.
    FrontStiffness,
    /// The rear brace's stiffness, N/m.
    RearStiffness,
    /// Both braces' damping, N·s/m.
    BraceDamping,
    /// Both braces' distance from the beam's ends, m: symmetric supports, the rear brace that
    /// far from the left end and the front one that far from the right.
    SupportOverhang,
    /// Where the front brace holds the beam, from its left end, m.
    FrontPosition,
    /// Where the rear brace holds the beam, from its left end, m.
    RearPosition,
    /// Every tie-down strap's pretension, N.
    StrapPretension,
    /// Every tie-down strap's stiffness, N/m (equal-ratio steps).
    StrapStiffness,
}

impl DesignVariable {
    /// Every variable, in the order the help lists them.
    pub const ALL: [Self; 9] = [
        Self::BraceStiffness,
        Self::FrontStiffness,
        Self::RearStiffness,
        Self::BraceDamping,
        Self::SupportOverhang,
        Self::FrontPosition,
        Self::RearPosition,
        Self::StrapPretension,
        Self::StrapStiffness,
    ];

    /// The variable's name (`support-overhang`).
    pub fn name(self) -> &'static str {
        match self {
            Self::BraceStiffness => "brace-stiffness",
            Self::FrontStiffness => "front-stiffness",
            Self::RearStiffness => "rear-stiffness",
            Self::BraceDamping => "brace-damping",
            Self::SupportOverhang => "support-overhang",
            Self::FrontPosition => "front-position",
            Self::RearPosition => "rear-position",
            Self::StrapPretension => "strap-pretension",
            Self::StrapStiffness => "strap-stiffness",
        }
    }

    /// Its SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::BraceStiffness
            | Self::FrontStiffness
            | Self::RearStiffness
            | Self::StrapStiffness => "N/m",
            Self::BraceDamping => "N·s/m",
            Self::StrapPretension => "N",
            _ => "m",
        }
    }

    /// Whether its grid steps by equal ratios (a stiffness spans decades).
    pub fn geometric(self) -> bool {
        matches!(
            self,
            Self::BraceStiffness
                | Self::FrontStiffness
                | Self::RearStiffness
                | Self::StrapStiffness
        )
    }

    /// The variable named `name`.
    pub fn of_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// A variable and the range it is searched over.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignAxis {
    /// The variable.
    pub variable: DesignVariable,
    /// Its least and greatest value, in its unit.
    pub from: f64,
    pub to: f64,
    /// Grid values, the ends included.
    pub steps: usize,
}

impl DesignAxis {
    /// Reads `VARIABLE=FROM..TO` or `VARIABLE=FROM..TO:STEPS` (`support-overhang=0.4..4:41`).
    pub fn parse(text: &str) -> Result<Self, String> {
        let names = || DesignVariable::ALL.map(DesignVariable::name).join(", ");
        let (name, range) = text.split_once('=').ok_or_else(|| {
            format!("{text:?}: expected VARIABLE=FROM..TO, e.g. brace-stiffness=1e5..1e9")
        })?;
        let variable = DesignVariable::of_name(name.trim())
            .ok_or_else(|| format!("{name:?} is not a design variable (one of {})", names()))?;
        let (range, steps) = match range.split_once(':') {
            Some((r, s)) => (
                r,
                s.trim()
                    .parse::<usize>()
                    .map_err(|_| format!("{text:?}: the steps {s:?} are not a whole number"))?,
            ),
            None => (range, DEFAULT_DESIGN_STEPS),
        };
        let (from, to) = range
            .split_once("..")
            .ok_or_else(|| format!("{text:?}: expected a range FROM..TO"))?;
        let number = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| format!("{text:?}: {s:?} is not a number"))
        };
        Ok(Self {
            variable,
            from: number(from)?,
            to: number(to)?,
            steps,
        })
    }

    /// The grid's values, `from` first.
    pub fn values(&self) -> Vec<f64> {
        (0..self.steps)
            .map(|i| self.at(i as f64 / (self.steps - 1) as f64))
            .collect()
    }

    /// The value a fraction `t` (0 to 1) along the range: equal ratios for a geometric
    /// variable.
    pub fn at(&self, t: f64) -> f64 {
        if self.variable.geometric() {
            self.from * (self.to / self.from).powf(t)
        } else {
            self.from + t * (self.to - self.from)
        }
    }

    /// Where `value` lies along the range, 0 to 1.
    pub fn fraction(&self, value: f64) -> f64 {
        if self.variable.geometric() {
            (value / self.from).ln() / (self.to / self.from).ln()
        } else {
            (value - self.from) / (self.to - self.from)
        }
    }

    fn validate(&self, beam_length: f64) -> Result<(), ScenarioError> {
        let field = format!("advise.{}", self.variable.name());
        let bad = |message: String| ScenarioError::Inconsistent {
            field: field.clone(),
            message,
        };
        if !(self.from.is_finite() && self.to.is_finite()) {
            return Err(bad("the range must be finite numbers".into()));
        }
        if self.from >= self.to {
            return Err(bad(format!(
                "the range {}..{} is empty: FROM must be less than TO",
                self.from, self.to
            )));
        }
        if !(DESIGN_STEPS.0..=DESIGN_STEPS.1).contains(&self.steps) {
            return Err(bad(format!(
                "{} steps: from {} to {}",
                self.steps, DESIGN_STEPS.0, DESIGN_STEPS.1
            )));
        }
        let unit = self.variable.unit();
        let (lo, hi, allowed) = match self.variable {
            DesignVariable::BraceStiffness
            | DesignVariable::FrontStiffness
            | DesignVariable::RearStiffness => (
                f64::MIN_POSITIVE,
                f64::INFINITY,
                format!("more than 0 {unit}"),
            ),
            DesignVariable::BraceDamping => (0.0, f64::INFINITY, format!("0 {unit} or more")),
            DesignVariable::SupportOverhang => {
                let hi = 0.5 * beam_length;
                (0.0, hi, format!("0..{hi} {unit}, half the beam"))
            }
            DesignVariable::FrontPosition | DesignVariable::RearPosition => (
                0.0,
                beam_length,
                format!("0..{beam_length} {unit}, the beam"),
            ),
            // The straps' own bounds are checked where the scenario is known (`advise`).
            DesignVariable::StrapPretension => (0.0, f64::INFINITY, format!("0 {unit} or more")),
            DesignVariable::StrapStiffness => (
                f64::MIN_POSITIVE,
                f64::INFINITY,
                format!("more than 0 {unit}"),
            ),
        };
        let inside = |v: f64| v >= lo && v <= hi && !(self.variable.geometric() && v <= 0.0);
        if !inside(self.from) || !inside(self.to) {
            return Err(bad(format!(
                "{}..{} {unit} is outside what the variable allows ({allowed})",
                self.from, self.to,
            )));
        }
        if self.variable == DesignVariable::SupportOverhang && self.to >= 0.5 * beam_length {
            return Err(bad(format!(
                "the overhang must stay below half the beam, {} m",
                0.5 * beam_length
            )));
        }
        Ok(())
    }
}

/// What a design is judged by: made least as the objective, or kept below a limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Criterion {
    /// The expected largest total bending stress over the route, at the most stressed section
    /// (its static stress plus the expected largest dynamic one), Pa.
    Stress,
    /// The fatigue damage over the route at the most damaged section (Dirlik, Miner's sum).
    Damage,
    /// The expected largest dynamic value of a channel over the route (`peak:p2.acc`), in its
    /// unit.
    Peak(String),
    /// A channel's static value plus its expected largest dynamic one (`total:brace1.force`).
    Total(String),
    /// The chance that any brace goes slack or any tyre leaves the road over the route.
    LiftOff,
    /// Expected slack events of the braces per hour of the route.
    SlackPerHour,
    /// The beam at rest: its largest bending moment in magnitude, N·m.
    StaticMoment,
    /// The beam at rest: its largest deflection from the supports' chord, m.
    StaticDeflection,
    /// The beam at rest: the larger slope of its ends from the supports' chord, rad.
    EndSlope,
    /// The beam at rest: how much shorter its neutral axis is end to end, m.
    LengthChange,
}

impl Criterion {
    /// Reads `stress`, `damage`, `peak:ID`, `total:ID`, `lift-off`, `slack-per-hour`,
    /// `static-moment`, `static-deflection`, `end-slope` or `length-change`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.trim();
        if let Some(id) = text.strip_prefix("peak:") {
            return Ok(Self::Peak(id.trim().to_owned()));
        }
        if let Some(id) = text.strip_prefix("total:") {
            return Ok(Self::Total(id.trim().to_owned()));
        }
        Ok(match text {
            "stress" => Self::Stress,
            "damage" => Self::Damage,
            "lift-off" => Self::LiftOff,
            "slack-per-hour" => Self::SlackPerHour,
            "static-moment" => Self::StaticMoment,
            "static-deflection" => Self::StaticDeflection,
            "end-slope" => Self::EndSlope,
            "length-change" => Self::LengthChange,
            _ => {
                return Err(format!(
                    "{text:?} is not a criterion (stress, damage, peak:CHANNEL, total:CHANNEL, \
                     lift-off, slack-per-hour, static-moment, static-deflection, end-slope, \
                     length-change)"
                ));
            }
        })
    }

    /// The criterion as it is written.
    pub fn name(&self) -> String {
        match self {
            Self::Stress => "stress".into(),
            Self::Damage => "damage".into(),
            Self::Peak(id) => format!("peak:{id}"),
            Self::Total(id) => format!("total:{id}"),
            Self::LiftOff => "lift-off".into(),
            Self::SlackPerHour => "slack-per-hour".into(),
            Self::StaticMoment => "static-moment".into(),
            Self::StaticDeflection => "static-deflection".into(),
            Self::EndSlope => "end-slope".into(),
            Self::LengthChange => "length-change".into(),
        }
    }

    /// Whether the beam at rest answers it (no road, no spectral solution).
    pub fn is_static(&self) -> bool {
        matches!(
            self,
            Self::StaticMoment | Self::StaticDeflection | Self::EndSlope | Self::LengthChange
        )
    }
}

/// A limit a design must keep: `criterion ≤ limit`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignLimit {
    /// What is limited.
    pub criterion: Criterion,
    /// Its largest allowed value, in the criterion's unit.
    pub limit: f64,
}

impl DesignLimit {
    /// Reads `CRITERION<=LIMIT` (`total:brace1.force<=2e5`, `slack-per-hour<=1`).
    pub fn parse(text: &str) -> Result<Self, String> {
        let (criterion, limit) = text
            .split_once("<=")
            .ok_or_else(|| format!("{text:?}: expected CRITERION<=LIMIT, e.g. stress<=2.9e6"))?;
        let limit: f64 = limit
            .trim()
            .parse()
            .map_err(|_| format!("{text:?}: the limit {limit:?} is not a number"))?;
        Ok(Self {
            criterion: Criterion::parse(criterion)?,
            limit,
        })
    }
}

/// The question: the variables, the objective, the limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignSpace {
    /// One or two variables.
    pub axes: Vec<DesignAxis>,
    /// The criterion made least.
    pub objective: Criterion,
    /// The limits kept.
    pub limits: Vec<DesignLimit>,
}

impl DesignSpace {
    /// Checks the space against a beam of `beam_length` m: at least one and at most
    /// [`MAX_DESIGN_VARIABLES`] variables, each once, each range non-empty and allowed, and
    /// finite limits.
    pub fn validate(&self, beam_length: f64) -> Result<(), ScenarioError> {
        if self.axes.is_empty() {
            return Err(ScenarioError::Inconsistent {
                field: "advise.vary".into(),
                message: "the design space is empty: give a variable to vary (--vary \
                          support-overhang=0.4..4)"
                    .into(),
            });
        }
        if self.axes.len() > MAX_DESIGN_VARIABLES {
            return Err(ScenarioError::Inconsistent {
                field: "advise.vary".into(),
                message: format!(
                    "{} variables: at most {MAX_DESIGN_VARIABLES} (a curve or a map)",
                    self.axes.len()
                ),
            });
        }
        for (i, a) in self.axes.iter().enumerate() {
            a.validate(beam_length)?;
            if self.axes[..i].iter().any(|b| b.variable == a.variable) {
                return Err(ScenarioError::Inconsistent {
                    field: format!("advise.{}", a.variable.name()),
                    message: "varied twice".into(),
                });
            }
        }
        let positions = |v: DesignVariable| {
            matches!(
                v,
                DesignVariable::SupportOverhang
                    | DesignVariable::FrontPosition
                    | DesignVariable::RearPosition
            )
        };
        if self.axes.iter().filter(|a| positions(a.variable)).count() > 1
            && self
                .axes
                .iter()
                .any(|a| a.variable == DesignVariable::SupportOverhang)
        {
            return Err(ScenarioError::Inconsistent {
                field: "advise.support-overhang".into(),
                message: "the overhang sets both braces' positions: vary it alone, or the \
                          front and rear positions"
                    .into(),
            });
        }
        for l in &self.limits {
            if !l.limit.is_finite() {
                return Err(ScenarioError::Inconsistent {
                    field: format!("advise.limit.{}", l.criterion.name()),
                    message: "the limit must be a finite number".into(),
                });
            }
        }
        Ok(())
    }

    /// Whether every criterion is the beam's at rest.
    pub fn is_static(&self) -> bool {
        self.objective.is_static() && self.limits.iter().all(|l| l.criterion.is_static())
    }
}
