//! Picking the quantity a chart shows. The quantities, their names and units are physics'
//! [`Quantity`]; here are only the app's selector and axis texts built from them.

pub use crate::physics::Quantity;

/// The quantities of a beam point, in report order (what the sweep charts can show).
pub fn point_quantities() -> impl Iterator<Item = Quantity> {
    Quantity::ALL.into_iter().filter(|q| q.at_point())
}

/// The quantities the deflection PSD can be shown as (the deflection and its time derivatives).
pub const PSD_QUANTITIES: [Quantity; 3] = [
    Quantity::Displacement,
    Quantity::Velocity,
    Quantity::Acceleration,
];

/// How many time derivatives of the deflection `quantity` is (0 for any other quantity).
pub fn derivative_order(quantity: Quantity) -> i32 {
    match quantity {
        Quantity::Velocity => 1,
        Quantity::Acceleration => 2,
        _ => 0,
    }
}

/// The unit a reader is shown, `mm` for displacements (see [`Quantity::display`]).
pub fn display_unit(quantity: Quantity) -> &'static str {
    quantity.display().1
}

/// `name [unit]`, in the unit shown.
pub fn heading(quantity: Quantity) -> String {
    format!("{} [{}]", quantity.name(), display_unit(quantity))
}

/// Axis label of an RMS value, `RMS displacement [mm]`.
pub fn rms_label(quantity: Quantity) -> String {
    format!("RMS {}", heading(quantity))
}

/// The unit of a one-sided PSD of `quantity` in SI units: `m²/Hz`, `(m/s)²/Hz`.
pub fn psd_unit(quantity: Quantity) -> String {
    let unit = quantity.unit();
    if unit.contains('/') {
        format!("({unit})²/Hz")
    } else {
        format!("{unit}²/Hz")
    }
}

/// A row of radio buttons choosing one of `choices`.
pub fn select(
    ui: &mut egui::Ui,
    quantity: &mut Quantity,
    choices: impl IntoIterator<Item = Quantity>,
) {
    ui.horizontal_wrapped(|ui| {
        for q in choices {
            ui.radio_value(quantity, q, q.name());
        }
    });
}

/// A drop-down choosing one of `choices` (a chart's header has no room for nine radio
/// buttons), its id salted with `id`.
pub fn select_menu(
    ui: &mut egui::Ui,
    id: &str,
    quantity: &mut Quantity,
    choices: impl IntoIterator<Item = Quantity>,
) -> egui::Response {
    egui::ComboBox::from_id_salt(id)
        .selected_text(quantity.name())
        .show_ui(ui, |ui| {
            for q in choices {
                ui.selectable_value(quantity, q, q.name())
                    .on_hover_text(q.description());
            }
        })
        .response
}

/// Formats a log10 axis value as a power of ten.
pub fn power_of_ten(log: f64) -> String {
    let v = 10f64.powf(log);
    if (log - log.round()).abs() < 1e-9 {
        format!("1e{}", log.round())
    } else {
        format!("{v:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_the_ones_shown_before() {
        assert_eq!(rms_label(Quantity::Displacement), "RMS displacement [mm]");
        assert_eq!(rms_label(Quantity::Velocity), "RMS velocity [m/s]");
        assert_eq!(rms_label(Quantity::Acceleration), "RMS acceleration [m/s²]");
        assert_eq!(psd_unit(Quantity::Displacement), "m²/Hz");
        assert_eq!(psd_unit(Quantity::Velocity), "(m/s)²/Hz");
        assert_eq!(psd_unit(Quantity::Acceleration), "(m/s²)²/Hz");
    }
}
