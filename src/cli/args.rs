//! The arguments commands share: the scenario flags (over `--scenario FILE.toml`), the obstacle
//! and tyre-data groups, the method, and their parsers. Every command builds its scenario here
//! and validates it once.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::{Args, ValueEnum};

use crate::physics::{
    ContactModel, DampingModel, Leg, Method, ProfileSource, RoadClass, Scenario, SnCurve, Strap,
    Study, Threshold, VehiclePreset,
};

/// Contact model on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ContactArg {
    /// Point contact.
    Point,
    /// Patch (footprint-averaged) contact.
    Patch,
}

impl From<ContactArg> for ContactModel {
    fn from(c: ContactArg) -> Self {
        match c {
            ContactArg::Point => Self::Point,
            ContactArg::Patch => Self::Patch,
        }
    }
}

/// Method on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum MethodArg {
    /// Exact stationary RMS from the frequency domain.
    Spectral,
    /// Newmark-β time run (after --warm-up, over --duration).
    Newmark,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::Spectral => Self::Spectral,
            MethodArg::Newmark => Self::Newmark,
        }
    }
}

/// Flags that set scenario fields; each overrides `--scenario`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Scenario file (TOML, the format `beamride` and the web app save); flags override it.
    #[arg(long, value_name = "FILE.toml")]
    pub scenario: Option<PathBuf>,
    /// The vehicle and its load arrangement, by name: `paper` (the paper's truck, default),
    /// `rigid-tandem`, `tractor-semitrailer`, `tractor-dolly` (a 30 m girder on a tractor and a
    /// dolly). Replaces the file's vehicle, braces and beam; the other flags apply after it.
    /// TOML: `[vehicle] preset = …`.
    #[arg(long, value_name = "NAME", value_parser = VehiclePreset::from_name)]
    vehicle: Option<VehiclePreset>,
    /// Vehicle speed, m/s (default 10).
    #[arg(long, value_name = "M_S")]
    speed: Option<f64>,
    /// ISO 8608 road grade, A (best) to H (default B).
    #[arg(long, value_name = "A..H", value_parser = parse_grade)]
    grade: Option<RoadClass>,
    /// Tyre contact model (default patch).
    #[arg(long, value_enum)]
    contact: Option<ContactArg>,
    /// Footprint length for patch contact, m (default 0.16).
    #[arg(long, value_name = "M")]
    contact_length: Option<f64>,
    /// Stiffness of both braces, N/m (default 1e8).
    #[arg(long, value_name = "N_M")]
    brace_stiffness: Option<f64>,
    /// Number of beam elements (default 4).
    #[arg(long, value_name = "N")]
    elements: Option<usize>,
    /// The beam's damping model (default rayleigh, the paper's): rayleigh (α·M + β·K on
    /// absolute velocities, fitted at the beam's first two modes on grounded braces),
    /// relative-rayleigh (the same with α·M on the velocity relative to the truck bed) or modal
    /// (each elastic mode of the free beam at the damping ratio, rigid motion undamped). TOML:
    /// `[beam] damping_model`, `modal_damping_ratios = [..]`.
    #[arg(long, value_name = "MODEL", value_parser = parse_damping_model)]
    damping_model: Option<DampingModel>,
    /// Lowest road spatial frequency, cycles/m (default 0.011).
    #[arg(long, value_name = "C_M")]
    band_min: Option<f64>,
    /// Highest road spatial frequency, cycles/m (default 2.83).
    #[arg(long, value_name = "C_M")]
    band_max: Option<f64>,
    /// Measured duration of a time run, s (default 200).
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Warm-up before a time run is measured, s (default 20).
    #[arg(long, value_name = "S")]
    warm_up: Option<f64>,
    /// Newmark time step, s (default: 1/200, finer when v·nmax needs it).
    #[arg(long, value_name = "S")]
    dt: Option<f64>,
    /// Road seed (default 1).
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// Drive on a measured road profile instead of the synthetic road: CSV whose first row
    /// names a distance and an elevation column with their units, metres or millimetres
    /// (`distance_m,elevation_mm`). Time runs drive on it (repeated if the run is longer); the
    /// spectral answers use its Welch PSD. TOML: `[road] profile = "FILE.csv"`.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    /// Length of the trip the peak and crossing statistics are for, s (default 3600: one hour).
    /// TOML: `[trip] duration = …`.
    #[arg(long, value_name = "S", conflicts_with = "trip_distance")]
    trip_duration: Option<f64>,
    /// Length of the trip on the road, m (its duration is distance / speed). TOML: `[trip]
    /// distance = …`.
    #[arg(long, value_name = "M")]
    trip_distance: Option<f64>,
    /// A level whose exceedance by the trip's largest dynamic value is reported, as
    /// CHANNEL=LEVEL in the channel's SI unit (e.g. `p2.moment=5000` N·m); repeatable, added
    /// after the scenario's `[[trip.thresholds]]`.
    #[arg(long = "threshold", value_name = "ID=LEVEL", value_parser = parse_threshold)]
    thresholds: Vec<Threshold>,
    /// The tensile stress the trip must not reach, Pa (for plain concrete its cracking stress,
    /// e.g. 2.9e6 for C30/37): the report gives the chance it does. TOML: `[beam.section]
    /// tensile_strength = …`.
    #[arg(long, value_name = "PA")]
    tensile_strength: Option<f64>,
    /// The S–N curve for fatigue damage as SLOPE,RANGE,CYCLES: `N = CYCLES·(RANGE/S)^SLOPE`,
    /// RANGE in Pa (e.g. `3,71e6,2e6`, EN 1993-1-9's detail 71). TOML: `[fatigue] slope,
    /// reference_range, reference_cycles`.
    #[arg(long, value_name = "M,PA,N", value_parser = parse_sn_curve)]
    sn_curve: Option<SnCurve>,
    /// Time runs let the tyres leave the road and the beam lift off its braces (contacts that
    /// push but never pull); the report adds lift-offs, air time, gaps and landing impacts, and
    /// the linear run's RMS beside. TOML: `[run] nonlinear = true`.
    #[arg(long)]
    nonlinear: bool,
    /// A tie-down strap as X,STIFFNESS,PRETENSION: it holds the beam at X m from its left end
    /// down to the truck bed, with STIFFNESS N/m, tightened to PRETENSION N; repeatable, added
    /// after the scenario's `[[straps]]`. It pulls but never pushes in a `--nonlinear` run.
    #[arg(long = "strap", value_name = "X,K,P", value_parser = parse_strap)]
    straps: Vec<Strap>,
    /// Observation point, m from the beam's left end, added after the scenario's (the paper's
    /// #1, #2, #3 when it lists none); repeatable. TOML: `[[points]] x = …`.
    #[arg(long = "point", value_name = "X")]
    points: Vec<f64>,
    #[command(flatten)]
    obstacle: ObstacleArgs,
    #[command(flatten)]
    tyre: TyreArgs,
}

/// A bump or pothole on the road (time runs only).
#[derive(Debug, Args)]
pub struct ObstacleArgs {
    /// Add a (1 − cos) bump of this height to the road, m; negative for a pothole. Newmark runs
    /// only (`simulate`, `rms --method newmark`, studies with `--method newmark`).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    bump_height: Option<f64>,
    /// Length of the bump along the road, m (default 0.5).
    #[arg(long, value_name = "M")]
    bump_length: Option<f64>,
    /// Road coordinate of the start of the bump, m (default 50; the rear wheel is at 0 when the
    /// measurement starts, the front wheel at the wheelbase S).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    bump_position: Option<f64>,
}

impl ObstacleArgs {
    /// Sets the scenario's obstacle from the flags (any flag adds one).
    fn apply(&self, s: &mut Scenario) {
        if self.bump_height.is_none() && self.bump_length.is_none() && self.bump_position.is_none()
        {
            return;
        }
        let mut o = s.road.obstacle.clone().unwrap_or_default();
        if let Some(h) = self.bump_height {
            o.height = h;
        }
        if let Some(l) = self.bump_length {
            o.length = l;
        }
        if let Some(p) = self.bump_position {
            o.position = p;
        }
        s.road.obstacle = Some(o);
    }
}

/// Tyre data for a footprint derived from the paper's Eqs. 11–15.
#[derive(Debug, Args)]
pub struct TyreArgs {
    /// Derive the footprint length from tyre data (paper Eqs. 11–15): tyre width lb, m
    /// (default 0.3 once any tyre flag is given).
    #[arg(long, value_name = "M")]
    tyre_width: Option<f64>,
    /// Standard inflation pressure P for Eqs. 11–15, Pa (default 2.8e5).
    #[arg(long = "tyre-pressure", visible_alias = "pressure", value_name = "PA")]
    tyre_pressure: Option<f64>,
    /// Total number of tyres n on the vehicle for Eqs. 11–15 (default 6).
    #[arg(long, value_name = "N")]
    tyres: Option<usize>,
}

impl TyreArgs {
    /// Sets the scenario's tyre data from the flags (any flag switches the derivation on).
    fn apply(&self, s: &mut Scenario) {
        if self.tyre_width.is_none() && self.tyre_pressure.is_none() && self.tyres.is_none() {
            return;
        }
        let mut t = s.contact.tyre.clone().unwrap_or_default();
        if let Some(w) = self.tyre_width {
            t.width = w;
        }
        if let Some(p) = self.tyre_pressure {
            t.pressure = p;
        }
        if let Some(n) = self.tyres {
            t.count = n;
        }
        s.contact.tyre = Some(t);
    }
}

/// The flags of `beamride modes`: the structure only.
#[derive(Debug, Args)]
pub struct StructureArgs {
    /// Scenario file (TOML); flags override it.
    #[arg(long, value_name = "FILE.toml")]
    scenario: Option<PathBuf>,
    /// The vehicle and its load arrangement, by name: `paper` (the paper's truck, default),
    /// `rigid-tandem`, `tractor-semitrailer`, `tractor-dolly` (a 30 m girder on a tractor and a
    /// dolly). Replaces the file's vehicle, braces and beam; the other flags apply after it.
    /// TOML: `[vehicle] preset = …`.
    #[arg(long, value_name = "NAME", value_parser = VehiclePreset::from_name)]
    vehicle: Option<VehiclePreset>,
    /// Number of beam elements (default 4).
    #[arg(long, value_name = "N")]
    elements: Option<usize>,
    /// The beam's damping model (default rayleigh, the paper's): rayleigh (α·M + β·K on
    /// absolute velocities, fitted at the beam's first two modes on grounded braces),
    /// relative-rayleigh (the same with α·M on the velocity relative to the truck bed) or modal
    /// (each elastic mode of the free beam at the damping ratio, rigid motion undamped). TOML:
    /// `[beam] damping_model`, `modal_damping_ratios = [..]`.
    #[arg(long, value_name = "MODEL", value_parser = parse_damping_model)]
    damping_model: Option<DampingModel>,
    /// Stiffness of both braces, N/m (default 1e8).
    #[arg(long, value_name = "N_M")]
    brace_stiffness: Option<f64>,
}

impl StructureArgs {
    /// The scenario: defaults, then the file, then the flags; validated.
    pub fn build(&self) -> anyhow::Result<Scenario> {
        let mut s = read_scenario(self.scenario.as_deref())?;
        if let Some(p) = self.vehicle {
            s.set_vehicle(p);
        }
        if let Some(n) = self.elements {
            s.beam.elements = n;
        }
        if let Some(m) = self.damping_model {
            s.beam.damping_model = m;
        }
        if let Some(k) = self.brace_stiffness {
            s.set_brace_stiffness(k);
        }
        s.validate()?;
        Ok(s)
    }
}

/// Parses a damping model's name.
pub fn parse_damping_model(s: &str) -> Result<DampingModel, String> {
    DampingModel::ALL
        .into_iter()
        .find(|m| m.key() == s)
        .ok_or_else(|| {
            let names: Vec<&str> = DampingModel::ALL.iter().map(|m| m.key()).collect();
            format!("{s:?} is not a damping model: {}", names.join(", "))
        })
}

/// Parses a road grade letter.
pub fn parse_grade(s: &str) -> Result<RoadClass, String> {
    s.parse()
}

/// Parses a threshold `CHANNEL=LEVEL` (`p2.moment=5000`).
pub fn parse_threshold(s: &str) -> Result<Threshold, String> {
    let (channel, level) = s
        .split_once('=')
        .ok_or_else(|| format!("{s:?}: expected CHANNEL=LEVEL, e.g. p2.moment=5000"))?;
    let level: f64 = level
        .trim()
        .parse()
        .map_err(|_| format!("{s:?}: the level {level:?} is not a number"))?;
    Ok(Threshold {
        channel: channel.trim().to_owned(),
        level,
    })
}

/// Three comma-separated numbers named `names`, or an error naming the form `expected`.
fn three_numbers(s: &str, names: [&str; 3], expected: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("{s:?}: expected {expected}"));
    }
    let mut out = [0.0; 3];
    for ((x, t), name) in out.iter_mut().zip(&parts).zip(names) {
        *x = t
            .parse()
            .map_err(|_| format!("{s:?}: the {name} {t:?} is not a number"))?;
    }
    Ok(out)
}

/// Parses an S–N curve `SLOPE,RANGE,CYCLES` (`3,71e6,2e6`).
pub fn parse_sn_curve(s: &str) -> Result<SnCurve, String> {
    let [slope, reference_range, reference_cycles] = three_numbers(
        s,
        ["slope", "range", "cycle count"],
        "SLOPE,RANGE,CYCLES, e.g. 3,71e6,2e6 (m, the stress range in Pa at the cycle count)",
    )?;
    Ok(SnCurve {
        slope,
        reference_range,
        reference_cycles,
    })
}

/// Parses a strap `X,STIFFNESS,PRETENSION` (`1.5,5e5,10000`).
pub fn parse_strap(s: &str) -> Result<Strap, String> {
    let [beam_position, stiffness, pretension] = three_numbers(
        s,
        ["position", "stiffness", "pretension"],
        "X,STIFFNESS,PRETENSION, e.g. 1.5,5e5,10000 (m from the beam's left end, N/m, N)",
    )?;
    Ok(Strap {
        beam_position,
        stiffness,
        damping: 0.0,
        pretension,
    })
}

/// Parses a study name.
pub fn parse_study(s: &str) -> Result<Study, String> {
    s.parse()
}

/// The scenario of a file, or the defaults; not yet validated.
pub fn read_scenario(path: Option<&Path>) -> anyhow::Result<Scenario> {
    match path {
        None => Ok(Scenario::default()),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario file {}", p.display()))?;
            let mut s =
                Scenario::parse_toml(&text).with_context(|| format!("in {}", p.display()))?;
            // `road.profile` is named relative to the scenario file.
            let dir = p.parent().unwrap_or(Path::new(""));
            if let Some(profile) = &mut s.road.profile {
                profile.load(|name| read_profile(&dir.join(name)))?;
            }
            for leg in &mut s.route {
                if let Some(profile) = &mut leg.profile {
                    profile.load(|name| read_profile(&dir.join(name)))?;
                }
            }
            Ok(s)
        }
    }
}

/// The route flags `trip` and `simulate` share: the legs of a file, and legs one by one.
#[derive(Debug, Args)]
pub struct RouteArgs {
    /// A route: the `[[route]]` legs of this TOML file (a scenario file's, or a file of legs
    /// alone), each a road and a speed over a distance or a duration. Profiles are named
    /// relative to the file.
    #[arg(long, value_name = "FILE.toml")]
    route: Option<PathBuf>,
    /// A leg of the route, repeated in order: `grade=C,speed=15,distance=40e3` (also `name`,
    /// `band_min`, `band_max`, `seed`, `profile`, `duration` in s instead of `distance`).
    #[arg(long, value_name = "KEY=V,…", value_parser = Leg::parse_pairs)]
    leg: Vec<Leg>,
}

impl RouteArgs {
    /// Whether any route flag was given.
    pub fn given(&self) -> bool {
        self.route.is_some() || !self.leg.is_empty()
    }

    /// Sets `scenario`'s route: the file's legs instead of the scenario's, then the `--leg`s;
    /// every leg's profile read.
    pub fn apply(&self, scenario: &mut Scenario) -> anyhow::Result<()> {
        if let Some(path) = &self.route {
            scenario.route = route_file(path)?;
        }
        scenario.route.extend(self.leg.iter().cloned());
        for (i, leg) in scenario.route.iter_mut().enumerate() {
            if let Some(p) = &mut leg.profile
                && p.profile().is_none()
            {
                p.load(|name| read_profile(Path::new(name)))
                    .with_context(|| format!("route.{i}.profile"))?;
            }
        }
        Ok(())
    }
}

/// The legs of a route file, profiles read relative to it.
fn route_file(path: &Path) -> anyhow::Result<Vec<Leg>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read route file {}", path.display()))?;
    let table: toml::Table =
        toml::from_str(&text).with_context(|| format!("in {}", path.display()))?;
    let Some(route) = table.get("route") else {
        anyhow::bail!(
            "{}: no [[route]] legs (each a table with grade, speed, distance, …)",
            path.display()
        );
    };
    let mut legs: Vec<Leg> = serde_path_to_error::deserialize(route.clone())
        .map_err(|e| anyhow::anyhow!("{}: route{}: {}", path.display(), leg_path(&e), e.inner()))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    for (i, leg) in legs.iter_mut().enumerate() {
        if let Some(p) = &mut leg.profile {
            p.load(|name| read_profile(&dir.join(name)))
                .with_context(|| format!("route.{i}.profile"))?;
        }
    }
    Ok(legs)
}

/// `.1.speed` of a deserialiser's path into the legs.
fn leg_path(e: &serde_path_to_error::Error<toml::de::Error>) -> String {
    let path = e.path().to_string();
    if path == "." {
        String::new()
    } else {
        format!(".{}", path.replace(['[', ']'], ""))
    }
}

/// The text of a profile file, or why it cannot be read.
pub fn read_profile(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

impl ScenarioArgs {
    /// The scenario: defaults, then the file, then the flags; validated.
    pub fn build(&self) -> anyhow::Result<Scenario> {
        let mut s = read_scenario(self.scenario.as_deref())?;
        if let Some(p) = self.vehicle {
            s.set_vehicle(p);
        }
        if let Some(v) = self.speed {
            s.run.speed = v;
        }
        if let Some(g) = self.grade {
            s.road.grade = g;
        }
        if let Some(path) = &self.profile {
            let mut profile = ProfileSource::named(&path.display().to_string());
            profile.load(|_| read_profile(path))?;
            s.road.profile = Some(profile);
        }
        if let Some(c) = self.contact {
            s.contact.model = c.into();
        }
        if let Some(l) = self.contact_length {
            s.contact.length = l;
        }
        if let Some(k) = self.brace_stiffness {
            s.set_brace_stiffness(k);
        }
        if let Some(n) = self.elements {
            s.beam.elements = n;
        }
        if let Some(m) = self.damping_model {
            s.beam.damping_model = m;
        }
        if let Some(n) = self.band_min {
            s.road.band_min = n;
        }
        if let Some(n) = self.band_max {
            s.road.band_max = n;
        }
        if let Some(d) = self.duration {
            s.run.duration = d;
        }
        if let Some(w) = self.warm_up {
            s.run.warm_up = w;
        }
        if self.dt.is_some() {
            s.run.time_step = self.dt;
        }
        if let Some(seed) = self.seed {
            s.road.seed = seed;
        }
        s.add_points(&self.points);
        // A flag replaces the file's trip length, whichever form either gives it in.
        if let Some(d) = self.trip_duration {
            s.trip.duration = Some(d);
            s.trip.distance = None;
        }
        if let Some(x) = self.trip_distance {
            s.trip.distance = Some(x);
            s.trip.duration = None;
        }
        s.trip.thresholds.extend(self.thresholds.iter().cloned());
        if let Some(f) = self.tensile_strength {
            s.beam.section.tensile_strength = Some(f);
        }
        if let Some(c) = self.sn_curve {
            s.fatigue = Some(c);
        }
        if self.nonlinear {
            s.run.nonlinear = true;
        }
        s.straps.extend(self.straps.iter().cloned());
        self.obstacle.apply(&mut s);
        self.tyre.apply(&mut s);
        s.validate()?;
        Ok(s)
    }
}
