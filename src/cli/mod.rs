//! The command line: the paper's quantities for scripts and CI.
//!
//! Every subcommand builds one [`Scenario`] (defaults, then `--scenario FILE.toml`, then the
//! flags), validates it once, and calls the physics; errors go to stderr with exit code 2.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::physics::integrator::Simulation;
use crate::physics::report::{self, Method, Report};
use crate::physics::road::RoadProfile;
use crate::physics::{ContactModel, Model, RoadClass, Scenario};

/// `println!` that ends quietly on a closed pipe (`beamride rms | head`) instead of panicking.
macro_rules! outln {
    ($($t:tt)*) => {
        $crate::cli::emit(&format!("{}\n", format_args!($($t)*)))
    };
}

mod study;

/// beamride: vibration of a beam-shaped package on braces on a truck over a rough road.
#[derive(Debug, Parser)]
#[command(name = "beamride", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// RMS displacement, velocity and acceleration at the beam's points #1 (x = L), #2 (L/4),
    /// #3 (L/2), plus brace and tyre forces and bending moments.
    Rms(RmsArgs),
    /// Natural frequencies of the whole undamped beam-vehicle system, ascending.
    Modes(ModesArgs),
    /// Time histories of a Newmark run as CSV: the road under each tyre, every DOF and the three
    /// points (displacement, velocity, acceleration), one row per step.
    Simulate(SimulateArgs),
    /// The road realisation of a scenario's grade, band and seed: its period, grid, RMS height
    /// and digest (the fingerprint the web app shows too), optionally the profile as CSV.
    Road(RoadArgs),
    /// A parameter study of the paper (contact length, speed, grade, brace stiffness) as
    /// DIR/<study>.csv and DIR/<study>.svg.
    Study(study::StudyArgs),
    /// Every table and figure of the paper's results section (Table 2, Figs. 2–4) into one folder.
    Paper(study::PaperArgs),
    /// The tyre footprint length from tyre data and the static axle loads (paper Eqs. 11–15).
    ContactLength(study::ContactLengthArgs),
    /// The interactive visualiser in a window (the same app as the web page).
    App(AppArgs),
}

#[derive(Debug, Args)]
struct AppArgs {
    /// Scenario file (TOML) to start with.
    #[arg(long, value_name = "FILE.toml")]
    scenario: Option<PathBuf>,
    /// A link or URL fragment to start with, e.g. `#speed=20&grade=D&k=3e7`.
    #[arg(long, value_name = "LINK")]
    link: Option<String>,
}

/// Contact model on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum ContactArg {
    /// Point contact.
    Point,
    /// Patch (footprint-averaged) contact.
    Patch,
}

/// Method on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum MethodArg {
    /// Exact stationary RMS from the frequency domain.
    Spectral,
    /// Newmark-β time run (after --warm-up, over --duration).
    Newmark,
}

/// Flags that set scenario fields; each overrides `--scenario`.
#[derive(Debug, Args)]
struct ScenarioArgs {
    /// Scenario file (TOML, the format `beamride` and the web app save); flags override it.
    #[arg(long, value_name = "FILE.toml")]
    scenario: Option<PathBuf>,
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
    #[command(flatten)]
    obstacle: study::ObstacleArgs,
    #[command(flatten)]
    tyre: study::TyreArgs,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct RmsArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Spectral (exact stationary) or Newmark (time run).
    #[arg(long, value_enum, default_value = "spectral")]
    method: MethodArg,
    /// Extra observation point, m from the beam's left end (repeatable).
    #[arg(long = "point", value_name = "X")]
    points: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct ModesArgs {
    /// Scenario file (TOML); flags override it.
    #[arg(long, value_name = "FILE.toml")]
    scenario: Option<PathBuf>,
    /// Number of beam elements (default 4).
    #[arg(long, value_name = "N")]
    elements: Option<usize>,
    /// Stiffness of both braces, N/m (default 1e8).
    #[arg(long, value_name = "N_M")]
    brace_stiffness: Option<f64>,
    /// Print JSON: `{"frequencies_hz": […], …}`.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct SimulateArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output CSV file.
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct RoadArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Shortest period of the realisation, m (default 0: the shortest allowed, 10/nmin, which is
    /// the road the web app drives on).
    #[arg(long, value_name = "M", default_value_t = 0.0)]
    length: f64,
    /// Write the profile at the grid points as CSV: position, height, slope.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

fn parse_grade(s: &str) -> Result<RoadClass, String> {
    s.parse()
}

fn read_scenario(path: Option<&Path>) -> anyhow::Result<Scenario> {
    match path {
        None => Ok(Scenario::default()),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario file {}", p.display()))?;
            Scenario::parse_toml(&text).with_context(|| format!("in {}", p.display()))
        }
    }
}

impl ScenarioArgs {
    fn build(&self) -> anyhow::Result<Scenario> {
        let mut s = read_scenario(self.scenario.as_deref())?;
        if let Some(v) = self.speed {
            s.run.speed = v;
        }
        if let Some(g) = self.grade {
            s.road.grade = g;
        }
        if let Some(c) = self.contact {
            s.contact.model = match c {
                ContactArg::Point => ContactModel::Point,
                ContactArg::Patch => ContactModel::Patch,
            };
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
        self.obstacle.apply(&mut s);
        self.tyre.apply(&mut s);
        s.validate()?;
        Ok(s)
    }
}

/// Runs the command line; returns the process exit code.
pub fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Rms(a) => rms(&a),
        Command::Modes(a) => modes(&a),
        Command::Simulate(a) => simulate(&a),
        Command::Road(a) => road(&a),
        Command::Study(a) => study::study(&a),
        Command::Paper(a) => study::paper(&a),
        Command::ContactLength(a) => study::contact_length(&a),
        Command::App(a) => app(a),
    }
}

fn app(a: AppArgs) -> anyhow::Result<()> {
    let toml = match &a.scenario {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario file {}", p.display()))?,
        ),
        None => None,
    };
    let fragment = a
        .link
        .map(|l| l.split_once('#').map_or(l.clone(), |(_, f)| f.to_owned()));
    crate::app::run_native(fragment, toml).map_err(|e| anyhow::anyhow!("the app failed: {e}"))
}

fn rms(a: &RmsArgs) -> anyhow::Result<()> {
    let scenario = a.scenario.build()?;
    let model = Model::new(&scenario)?;
    let method = match a.method {
        MethodArg::Spectral => Method::Spectral,
        MethodArg::Newmark => Method::Newmark,
    };
    study::warn_if_obstacle_ignored(&scenario, method);
    let report = report::report(&model, method, &a.points)?;
    if let Some(sep) = &report.separation
        && sep.any()
    {
        eprintln!(
            "warning: the linear model left its range during the run (tyre off the road: \
             {:.2} % / {:.2} % of steps, brace in tension: {:.2} % / {:.2} %); the RMS assumes \
             the tyres and braces hold",
            100.0 * sep.tyre_loss_fraction[0],
            100.0 * sep.tyre_loss_fraction[1],
            100.0 * sep.brace_tension_fraction[0],
            100.0 * sep.brace_tension_fraction[1]
        );
    }
    if a.json {
        let json = serde_json::json!({
            "scenario": scenario,
            "method": report.method,
            "points": report.points,
            "braces": report.braces,
            "tyres": report.tyres,
            "contact_length": report.contact_length,
            "relative_error": report.relative_error,
            "time_step": report.time_step,
            "separation": report.separation,
        });
        outln!("{}", serde_json::to_string(&json)?);
    } else {
        print_table(&scenario, &report);
    }
    Ok(())
}

fn print_table(s: &Scenario, r: &Report) {
    use std::fmt::Write as _;
    let mut out = String::new();
    // Writing to a String cannot fail.
    macro_rules! line {
        ($($t:tt)*) => {{ let _ = writeln!(out, $($t)*); }};
    }
    macro_rules! part {
        ($($t:tt)*) => {{ let _ = write!(out, $($t)*); }};
    }
    line!(
        "{} RMS, {} m/s, grade {}, {} contact (footprint {:.3} m), braces {:.3e} / {:.3e} N/m",
        match r.method {
            Method::Spectral => "stationary (spectral)",
            Method::Newmark => "Newmark",
        },
        s.run.speed,
        s.road.grade,
        s.contact.model,
        r.contact_length,
        s.braces.front.stiffness,
        s.braces.rear.stiffness
    );
    line!(
        "{:<8} {:>8} {:>12} {:>12} {:>12} {:>12}{}",
        "point",
        "x [m]",
        "disp [mm]",
        "vel [m/s]",
        "acc [m/s²]",
        "moment [N·m]",
        if r.method == Method::Newmark {
            "   max disp [mm]"
        } else {
            ""
        }
    );
    for p in &r.points {
        part!(
            "{:<8} {:>8.3} {:>12.4} {:>12.5} {:>12.4} {:>12.1}",
            p.name,
            p.x,
            1e3 * p.disp,
            p.vel,
            p.acc,
            p.moment
        );
        match p.max_disp {
            Some(m) => line!(" {:>15.4}", 1e3 * m),
            None => line!(),
        }
    }
    for f in r.braces.iter().chain(&r.tyres) {
        part!(
            "{:<8} static {:>10.1} N   RMS {:>10.1} N   P(sign change) {:.2e}",
            f.name,
            f.static_load,
            f.rms,
            f.separation_probability
        );
        match f.peak {
            Some(p) => line!("   peak {p:>10.1} N"),
            None => line!(),
        }
    }
    emit(&out);
}

/// Writes to stdout; a closed pipe (`beamride rms | head`) ends the output quietly.
pub(crate) fn emit(text: &str) {
    use std::io::Write as _;
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        eprintln!("error: cannot write the output: {e}");
    }
}

fn modes(a: &ModesArgs) -> anyhow::Result<()> {
    let mut s = read_scenario(a.scenario.as_deref())?;
    if let Some(n) = a.elements {
        s.beam.elements = n;
    }
    if let Some(k) = a.brace_stiffness {
        s.set_brace_stiffness(k);
    }
    s.validate()?;
    let model = Model::new(&s)?;
    let modes = model.modes()?;
    let freqs = modes.frequencies_hz();
    let names = dof_names(&model);
    if a.json {
        let shapes: Vec<Vec<f64>> = (0..freqs.len())
            .map(|k| modes.shapes.column(k).iter().copied().collect())
            .collect();
        let json = serde_json::json!({
            "frequencies_hz": freqs,
            "dofs": names,
            "mode_shapes": shapes,
            "rayleigh": {
                "alpha": model.rayleigh.alpha,
                "beta": model.rayleigh.beta,
                "fitted_frequencies_hz": model.rayleigh.frequencies_hz(),
            },
        });
        outln!("{}", serde_json::to_string(&json)?);
    } else {
        outln!("natural frequencies of the undamped beam-vehicle system");
        for (k, f) in freqs.iter().enumerate() {
            // Name the DOF that dominates the mode's kinetic energy.
            let col = modes.shapes.column(k);
            let main = (0..col.len())
                .max_by(|&i, &j| {
                    let ei = col[i] * col[i] * model.mass[(i, i)];
                    let ej = col[j] * col[j] * model.mass[(j, j)];
                    ei.total_cmp(&ej)
                })
                .unwrap_or(0);
            outln!("{:>3}  {:>10.4} Hz   (mostly {})", k + 1, f, names[main]);
        }
        let [f1, f2] = model.rayleigh.frequencies_hz();
        outln!(
            "Rayleigh: alpha = {:.4e} 1/s, beta = {:.4e} s (fitted at {f1:.3} and {f2:.3} Hz)",
            model.rayleigh.alpha,
            model.rayleigh.beta
        );
    }
    Ok(())
}

/// Names of the DOFs of `Z`, for CSV headers and mode tables.
pub fn dof_names(model: &Model) -> Vec<String> {
    let mut names = Vec::with_capacity(model.dofs.total);
    for node in 0..=model.beam.elements {
        names.push(format!("w{node}"));
        names.push(format!("phi{node}"));
    }
    names.extend(["yv", "thetav", "y1", "y2"].map(String::from));
    names
}

fn road(a: &RoadArgs) -> anyhow::Result<()> {
    let s = a.scenario.build()?;
    if !(a.length.is_finite() && (0.0..=1e7).contains(&a.length)) {
        anyhow::bail!("--length = {} is out of range: 0 to 1e7 m", a.length);
    }
    let road = RoadProfile::generate(&s.road, a.length);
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
        outln!("{}", serde_json::to_string(&r)?);
    } else {
        outln!(
            "road grade {} seed {}, band {}..{} cycles/m",
            r.grade,
            r.seed,
            r.band_min,
            r.band_max
        );
        outln!(
            "period {:.3} m on {} grid points ({:.4} m apart)",
            r.period_m,
            r.grid_points,
            r.grid_spacing_m
        );
        outln!(
            "RMS height {:.6e} m (band integral: {:.6e} m)",
            r.rms_height_m,
            r.band_rms_m
        );
        outln!("digest {}", r.digest);
    }
    Ok(())
}

fn simulate(a: &SimulateArgs) -> anyhow::Result<()> {
    let s = a.scenario.build()?;
    let model = Model::new(&s)?;
    let road = RoadProfile::generate(&s.road, s.run.speed * s.run.duration);
    let report::TimeGrid {
        dt,
        warm_steps,
        steps,
    } = report::TimeGrid::of(&s);
    let mut sim = Simulation::new(&model, dt, &road, -s.run.speed * warm_steps as f64 * dt)?;
    for _ in 0..warm_steps {
        sim.step(&road);
    }
    sim.reset_separation();
    let t0 = sim.time();
    let points = report::observation_points(&model, &[]);
    let shapes: Vec<_> = points
        .iter()
        .map(|(_, x)| model.beam.shape_functions(*x))
        .collect();
    let file = std::fs::File::create(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(file));
    let mut header = vec![
        "t_s".to_owned(),
        "road_front_m".to_owned(),
        "road_rear_m".to_owned(),
    ];
    header.extend(dof_names(&model));
    for (name, _) in &points {
        for q in ["disp_m", "vel_m_s", "acc_m_s2"] {
            header.push(format!("{name}_{q}"));
        }
    }
    w.write_record(&header)?;
    let mut row: Vec<String> = Vec::with_capacity(header.len());
    let mut peaks = study::Peaks::new(&points);
    for _ in 0..steps {
        sim.step(&road);
        peaks.push(&sim, &shapes);
        row.clear();
        let r = sim.road_under_tyres();
        row.push(format!("{:.6}", sim.time() - t0));
        row.push(format!("{:e}", r[0].height));
        row.push(format!("{:e}", r[1].height));
        row.extend(sim.displacement().iter().map(|z| format!("{z:e}")));
        for sh in &shapes {
            row.extend(sim.beam_point(sh).iter().map(|z| format!("{z:e}")));
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    let sep = sim.separation();
    if sep.any() {
        eprintln!(
            "warning: tyre off the road in {} / {} steps, brace in tension in {} / {} steps \
             (front / rear); the linear model assumes they hold",
            sep.tyre_loss_steps[0],
            sep.tyre_loss_steps[1],
            sep.brace_tension_steps[0],
            sep.brace_tension_steps[1]
        );
    }
    peaks.print(&s);
    eprintln!("wrote {} rows to {}", steps, a.out.display());
    Ok(())
}
