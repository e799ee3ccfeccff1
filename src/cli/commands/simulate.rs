//! `beamride simulate`: the time histories of a Newmark run as CSV, its peaks, and the trip
//! section's key lines and the warnings on stderr.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;

use crate::cli::args::{RouteArgs, ScenarioArgs};
use crate::cli::output;
use crate::physics::{
    Channel, Contact, Location, Model, Quantity, RoadProfile, Scenario, ShapeFunctions, Simulation,
    SpectralSolver, TimeGrid, route_run, run_warnings, separation_summary, slowest_decay,
    spectral_report_with,
};

/// `beamride simulate`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct SimulateArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output CSV file.
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
    /// Drive a route instead: its legs in order on one road, with the leg, the position and
    /// the speed in three more columns after the time.
    #[command(flatten)]
    route: RouteArgs,
}

/// Runs `beamride simulate`.
pub fn run(a: &SimulateArgs) -> anyhow::Result<()> {
    let mut s = a.scenario.build()?;
    a.route.apply(&mut s)?;
    if !s.route.is_empty() {
        return run_route(a, &s);
    }
    let model = Model::new(&s)?;
    let road = RoadProfile::for_run(&s);
    let grid = TimeGrid::of(&s, &model.structure);
    let mut sim = Simulation::new(
        &model.structure,
        &model.input,
        grid.dt,
        &road,
        grid.start_position(s.run.speed),
    )?;
    sim.set_unilateral(&model.structure, s.run.nonlinear);
    for _ in 0..grid.warm_steps {
        sim.step(&road);
    }
    sim.reset_separation();
    let t0 = sim.time();
    let file = std::fs::File::create(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(file));
    let columns = Columns::new(&model, s.run.nonlinear);
    let mut header = vec!["t_s".to_owned()];
    columns.extend_header(&model, &mut header);
    w.write_record(&header)?;
    let mut row: Vec<String> = Vec::with_capacity(header.len());
    let mut peaks = Peaks::new(&model);
    for _ in 0..grid.steps {
        sim.step(&road);
        peaks.push(&sim);
        row.clear();
        row.push(format!("{:.6}", sim.time() - t0));
        columns.extend_row(&sim, &mut row);
        w.write_record(&row)?;
    }
    w.flush()?;
    let seconds = grid.steps as f64 * grid.dt;
    if let Some(summary) = separation_summary(sim.separation(), seconds, grid.dt, s.run.nonlinear) {
        let follow = if s.run.nonlinear {
            ""
        } else {
            "; the linear model holds them on (--nonlinear lets them go)"
        };
        eprintln!("warning: {summary}{follow}");
    }
    peaks.print(&s);
    // The trip section's key lines and every warning (the run's own and the stationary ones).
    let stationary = SpectralSolver::new(&model.structure).and_then(|solver| {
        let report = spectral_report_with(&model, &solver)?;
        Ok((report, slowest_decay(&solver.modes().eigenvalues)))
    });
    match stationary {
        Ok((mut report, decay)) => {
            report
                .warnings
                .extend(run_warnings(&s, road.period(), decay));
            for line in output::trip::trip_key_lines(&s, &report) {
                eprintln!("{line}");
            }
            output::print_warnings(&report);
        }
        Err(e) => {
            eprintln!("warning: no trip statistics: the spectral solution failed ({e})");
            for w in run_warnings(&s, road.period(), None) {
                eprintln!("warning: {}", w.message);
            }
        }
    }
    eprintln!("wrote {} rows to {}", grid.steps, a.out.display());
    Ok(())
}

/// Runs `beamride simulate --route`: the route's time histories, a row a step.
fn run_route(a: &SimulateArgs, s: &Scenario) -> anyhow::Result<()> {
    if s.road.obstacle.is_some() {
        eprintln!(
            "note: the route's time run leaves the obstacle out (a route is its legs' roads)"
        );
    }
    let first = s
        .leg_scenario(0)
        .context("route: the first leg is missing")?;
    let model = Model::new(&first)?;
    let file = std::fs::File::create(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(file));
    let columns = Columns::new(&model, s.run.nonlinear);
    let mut header: Vec<String> = ["t_s", "leg", "position_m", "speed_m_s"]
        .map(String::from)
        .into();
    columns.extend_header(&model, &mut header);
    w.write_record(&header)?;
    let mut row: Vec<String> = Vec::with_capacity(header.len());
    let mut peaks = Peaks::new(&model);
    let (mut rows, mut failed, mut t0) = (0u64, None, None);
    let run = route_run(s, |sim, leg| {
        if failed.is_some() {
            return;
        }
        let t0 = *t0.get_or_insert(sim.time() - sim.time_step());
        peaks.push(sim);
        row.clear();
        row.push(format!("{:.6}", sim.time() - t0));
        row.push(s.route[leg].label(leg));
        row.push(format!("{:.4}", sim.rear_position()));
        row.push(format!("{:.4}", sim.speed()));
        columns.extend_row(sim, &mut row);
        match w.write_record(&row) {
            Ok(()) => rows += 1,
            Err(e) => failed = Some(e),
        }
    })?;
    if let Some(e) = failed {
        return Err(e).with_context(|| format!("cannot write {}", a.out.display()));
    }
    w.flush()?;
    for p in &run.parts {
        eprintln!(
            "{}: {:.1} s from {:.3} km, {:.1} km",
            p.name,
            p.time,
            p.start / 1e3,
            p.length / 1e3
        );
    }
    peaks.print(s);
    eprintln!("wrote {rows} rows to {}", a.out.display());
    Ok(())
}

/// The columns after the time (and a route's leg, position and speed): the road under each
/// tyre, every DOF, the beam points' displacement, velocity and acceleration, each contact's
/// total force, and with separating contacts each one's gap.
struct Columns {
    channels: Vec<Channel>,
    contacts: usize,
    nonlinear: bool,
}

impl Columns {
    fn new(model: &Model, nonlinear: bool) -> Self {
        let channels = model
            .channels()
            .into_iter()
            .filter(|c| {
                matches!(c.location, Location::Point(_))
                    && matches!(
                        c.quantity,
                        Quantity::Displacement | Quantity::Velocity | Quantity::Acceleration
                    )
            })
            .collect();
        let s = &model.structure;
        Self {
            channels,
            contacts: s.axle_count() + s.braces.len() + s.straps.len(),
            nonlinear,
        }
    }

    fn extend_header(&self, model: &Model, header: &mut Vec<String>) {
        let axles = model.structure.axle_count();
        // The paper's two axles keep their names; more are numbered.
        if axles == 2 {
            header.extend(["road_front_m".to_owned(), "road_rear_m".to_owned()]);
        } else {
            header.extend((1..=axles).map(|i| format!("road_{i}_m")));
        }
        header.extend(model.structure.dofs.names());
        for c in &self.channels {
            let Location::Point(i) = c.location else {
                continue;
            };
            header.push(format!(
                "{}_{}_{}",
                model.points[i].name,
                c.quantity.key(),
                c.quantity.unit_key()
            ));
        }
        // Each contact's total force (static + dynamic: a tyre's load, a brace's compression,
        // a strap's tension), and with separating contacts its gap.
        let layout = &model.structure.contacts;
        let key = |i: usize| {
            let name = layout
                .contact(i)
                .map_or_else(|| format!("contact {}", i + 1), Contact::name);
            name.replace(' ', "")
        };
        header.extend((0..self.contacts).map(|i| format!("{}_force_n", key(i))));
        if self.nonlinear {
            header.extend((0..self.contacts).map(|i| format!("{}_gap_m", key(i))));
        }
    }

    fn extend_row(&self, sim: &Simulation, row: &mut Vec<String>) {
        row.extend(
            sim.road_under_tyres()
                .iter()
                .map(|r| format!("{:e}", r.height)),
        );
        row.extend(sim.displacement().iter().map(|z| format!("{z:e}")));
        row.extend(
            self.channels
                .iter()
                .map(|c| format!("{:e}", sim.observe(&c.functional))),
        );
        let totals = |statics: &[f64], dynamic: &[f64]| -> Vec<f64> {
            statics.iter().zip(dynamic).map(|(s, d)| s + d).collect()
        };
        let forces = [
            totals(sim.static_tyre_loads(), sim.tyre_forces()),
            totals(sim.static_brace_loads(), sim.brace_forces()),
            totals(sim.static_strap_loads(), sim.strap_forces()),
        ];
        row.extend(forces.iter().flatten().map(|f| format!("{f:e}")));
        if self.nonlinear {
            row.extend((0..self.contacts).map(|i| format!("{:e}", sim.contact_gap(i))));
        }
    }
}

/// Peak responses of a time run, printed after `beamride simulate`.
struct Peaks {
    names: Vec<String>,
    shapes: Vec<ShapeFunctions>,
    disp: Vec<f64>,
    acc: Vec<f64>,
    brace: Vec<f64>,
    tyre: Vec<f64>,
    least_tyre_load: Vec<f64>,
}

impl Peaks {
    fn new(model: &Model) -> Self {
        let (np, nb, na) = (
            model.points.len(),
            model.structure.braces.len(),
            model.structure.axle_count(),
        );
        Self {
            names: model.points.iter().map(|p| p.name.clone()).collect(),
            shapes: model
                .points
                .iter()
                .map(|p| model.structure.beam.shape_functions(p.x))
                .collect(),
            disp: vec![0.0; np],
            acc: vec![0.0; np],
            brace: vec![0.0; nb],
            tyre: vec![0.0; na],
            least_tyre_load: vec![f64::INFINITY; na],
        }
    }

    fn push(&mut self, sim: &Simulation) {
        for (i, shape) in self.shapes.iter().enumerate() {
            let [d, _, a] = sim.beam_point(shape);
            self.disp[i] = self.disp[i].max(d.abs());
            self.acc[i] = self.acc[i].max(a.abs());
        }
        for (peak, f) in self.brace.iter_mut().zip(sim.brace_forces()) {
            *peak = peak.max(f.abs());
        }
        let tyres = sim.tyre_forces().iter().zip(sim.static_tyre_loads());
        for ((peak, least), (f, st)) in self
            .tyre
            .iter_mut()
            .zip(&mut self.least_tyre_load)
            .zip(tyres)
        {
            *peak = peak.max(f.abs());
            *least = least.min(st + f);
        }
    }

    fn print(&self, s: &Scenario) {
        if let Some(o) = &s.road.obstacle {
            eprintln!(
                "obstacle: {} {:.3} m {}, {:.3} m long, from s = {} m",
                if o.height < 0.0 { "pothole" } else { "bump" },
                o.height.abs(),
                if o.height < 0.0 { "deep" } else { "high" },
                o.length,
                o.position
            );
        }
        for (i, n) in self.names.iter().enumerate() {
            eprintln!(
                "peak {n}: |disp| {:.4} mm, |acc| {:.4} m/s²",
                1e3 * self.disp[i],
                self.acc[i]
            );
        }
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:.1} N"))
                .collect::<Vec<_>>()
                .join(" / ")
        };
        eprintln!(
            "peak dynamic force: braces {}, tyres {}; least total tyre load {} (front first)",
            list(&self.brace),
            list(&self.tyre),
            list(&self.least_tyre_load)
        );
    }
}
