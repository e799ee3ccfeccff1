//! The figures of the studies: which responses of which rows become which curves (drawn by
//! [`super::svg`]).

use super::svg::{Figure, Panel, Series, point_color};
use crate::physics::{
    ContactModel, Location, Method, Quantity, RoadClass, Scenario, Study, StudyRow,
};

/// Which response a panel shows: the RMS or (time runs) the peak of a point quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Response {
    /// The RMS of a quantity.
    Rms(Quantity),
    /// The largest absolute value of a quantity over a time run.
    Peak(Quantity),
}

impl Response {
    /// RMS displacement, velocity, acceleration.
    pub const MOTION: [Self; 3] = [
        Self::Rms(Quantity::Displacement),
        Self::Rms(Quantity::Velocity),
        Self::Rms(Quantity::Acceleration),
    ];

    /// The value at point `i` of a row, in the shown unit.
    fn of(self, row: &StudyRow, i: usize) -> Option<f64> {
        let (q, peak) = match self {
            Self::Rms(q) => (q, false),
            Self::Peak(q) => (q, true),
        };
        let c = row.report.channel(q, Location::Point(i))?;
        let v = if peak { c.peak? } else { c.rms };
        Some(q.display().0 * v)
    }

    /// Panel caption.
    pub fn title(self) -> String {
        match self {
            Self::Rms(q) => format!("RMS {}", q.name()),
            Self::Peak(q) => format!("maximum {} (time run)", q.name()),
        }
    }

    /// Axis label with the shown unit.
    pub fn unit(self) -> String {
        match self {
            Self::Rms(q) => format!("RMS {} [{}]", q.name(), q.display().1),
            Self::Peak(q) => format!("max |{}| [{}]", q.name(), q.display().1),
        }
    }
}

/// Series of one response at every observation point, coloured as in the app.
pub fn point_series(
    rows: &[StudyRow],
    response: Response,
    suffix: Option<&str>,
    dashed: bool,
    markers: bool,
) -> Vec<Series> {
    let Some(first) = rows.first() else {
        return Vec::new();
    };
    first
        .report
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| Series {
            label: suffix.map(|x| format!("{}{x}", p.name)).unwrap_or_default(),
            color: point_color(i),
            dashed,
            markers,
            points: rows
                .iter()
                .filter_map(|r| Some((r.value, response.of(r, i)?)))
                .collect(),
        })
        .collect()
}

/// The linear twin's values of a response at every point of nonlinear rows, dashed, unlabelled.
fn linear_series(rows: &[StudyRow], response: Response) -> Vec<Series> {
    let Some(first) = rows.first() else {
        return Vec::new();
    };
    let of = |row: &StudyRow, i: usize| -> Option<f64> {
        let (q, peak) = match response {
            Response::Rms(q) => (q, false),
            Response::Peak(q) => (q, true),
        };
        let c = row.report.channel(q, Location::Point(i))?;
        let v = if peak { c.linear_peak? } else { c.linear_rms? };
        Some(q.display().0 * v)
    };
    (0..first.report.points.len())
        .map(|i| Series {
            label: String::new(),
            color: point_color(i),
            dashed: true,
            markers: false,
            points: rows
                .iter()
                .filter_map(|r| Some((r.value, of(r, i)?)))
                .collect(),
        })
        .collect()
}

/// A legend entry for a line style or marker, in black, with no data.
pub fn style_key(label: &str, dashed: bool, markers: bool) -> Series {
    Series {
        label: label.to_owned(),
        color: plotters::style::RGBColor(40, 40, 40),
        dashed,
        markers,
        points: Vec::new(),
    }
}

/// Dynamic load ratios `σ_F/F_static` of the braces and tyres.
fn margin_panel(rows: &[StudyRow]) -> Panel {
    let Some(first) = rows.first() else {
        return Panel {
            title: String::new(),
            y_label: String::new(),
            log_y: false,
            series: Vec::new(),
        };
    };
    let forces = first
        .report
        .of(Quantity::BraceForce)
        .chain(first.report.of(Quantity::TyreForce));
    let series = forces
        .enumerate()
        .map(|(k, f)| Series {
            label: f.label.trim_end_matches(" force").to_owned(),
            color: point_color(3 + k % 3),
            dashed: f.quantity == Quantity::TyreForce,
            markers: false,
            points: rows
                .iter()
                .filter_map(|r| {
                    let c = r.report.by_id(&f.id)?;
                    let s = c.static_value?;
                    (s > 0.0).then(|| (r.value, c.rms / s))
                })
                .collect(),
        })
        .collect();
    Panel {
        title: "dynamic load ratio (RMS / static load)".into(),
        y_label: "σ_F / F_static [-]".into(),
        log_y: false,
        series,
    }
}

/// The scenario values a study holds fixed, for a caption.
pub fn scenario_caption(s: &Scenario, study: Study) -> String {
    let mut parts = Vec::new();
    if study != Study::Speed {
        parts.push(format!("v = {} m/s", s.run.speed));
    }
    if study != Study::Grade {
        parts.push(format!("grade {}", s.road.grade));
    }
    if study != Study::ContactLength {
        parts.push(match s.contact.model {
            ContactModel::Point => "point contact".to_owned(),
            ContactModel::Patch => match &s.contact.tyre {
                Some(_) => "patch contact (Eqs. 11–15)".to_owned(),
                None => format!("patch lc = {} m", s.contact.length),
            },
        });
    }
    if study != Study::BraceStiffness {
        parts.push(format!("k = {:.0e} N/m", s.braces.front.stiffness));
    }
    parts.push(format!(
        "band {}–{} cycles/m",
        s.road.band_min, s.road.band_max
    ));
    parts.join(", ")
}

/// Names of the integer x positions of a grade study.
pub fn grade_categories(study: Study) -> Option<Vec<String>> {
    (study == Study::Grade).then(|| RoadClass::ALL.iter().map(|c| c.to_string()).collect())
}

/// What the contacts of nonlinear rows did: lift-offs per hour and the peak landing impact
/// (tyres and braces) or peak tension (straps), one series per contact.
fn contact_panels(rows: &[StudyRow]) -> Vec<Panel> {
    let Some(first) = rows.iter().find_map(|r| r.report.contacts.as_ref()) else {
        return Vec::new();
    };
    let series = |pick: fn(&crate::physics::ContactReport) -> f64| -> Vec<Series> {
        first
            .iter()
            .enumerate()
            .map(|(i, c)| Series {
                label: c.name.clone(),
                color: super::svg::point_color(i),
                dashed: c.name.starts_with("tyre"),
                markers: false,
                points: rows
                    .iter()
                    .filter_map(|r| Some((r.value, pick(r.report.contacts.as_ref()?.get(i)?))))
                    .collect(),
            })
            .collect()
    };
    vec![
        Panel {
            title: "lift-offs per hour (slack, for a strap)".into(),
            y_label: "events per hour".into(),
            log_y: false,
            series: series(|c| c.lift_offs_per_hour),
        },
        Panel {
            title: "peak landing impact (straps: peak tension)".into(),
            y_label: "force [N]".into(),
            log_y: false,
            series: series(|c| {
                if c.name.starts_with("strap") {
                    c.events.peak_force
                } else {
                    c.events.peak_impact
                }
            }),
        },
    ]
}

/// The figure of one `beamride study` run.
pub fn study_figure(study: Study, base: &Scenario, method: Method, rows: &[StudyRow]) -> Figure {
    let markers = study == Study::Grade;
    let log_y = false;
    // Nonlinear time runs carry their linear twin's values: drawn dashed beside, so the study
    // shows where the two part.
    let nonlinear = rows.iter().any(|r| r.report.contacts.is_some());
    let panel = |r: Response| {
        let mut series = point_series(rows, r, Some(""), false, markers);
        if nonlinear {
            series.extend(linear_series(rows, r));
            series.push(style_key("nonlinear", false, markers));
            series.push(style_key("linear twin", true, false));
        }
        Panel {
            title: r.title(),
            y_label: r.unit(),
            log_y,
            series,
        }
    };
    let mut panels: Vec<Panel> = Response::MOTION.into_iter().map(panel).collect();
    if method == Method::Newmark {
        panels.push(panel(Response::Peak(Quantity::Displacement)));
        panels.extend(contact_panels(rows));
    } else {
        panels.push(margin_panel(rows));
    }
    let how = match method {
        Method::Spectral => "stationary RMS (spectral)".to_owned(),
        Method::Newmark => format!(
            "Newmark, {} s after {} s warm-up, seed {}",
            base.run.duration, base.run.warm_up, base.road.seed
        ),
    };
    Figure {
        title: format!(
            "{} study: {how}; {}",
            study.name(),
            scenario_caption(base, study)
        ),
        x_label: study.axis_label().into(),
        log_x: study.log_axis(),
        categories: grade_categories(study),
        panels,
        columns: 2,
    }
}
