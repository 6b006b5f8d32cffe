//! The coupled-modes map as a plot: `cableride modes --along-span --plot` and `reproduce`'s
//! `coupled-frequency-map` draw the same two panels.

use super::plot::{Decor, LinePanels, LinePlot, Series};
use cableride::cable::lumped::CoupledMode;
use cableride::scenario::modes::{ModesStudy, PositionModes};

/// Two panels (in plane, out of plane): each mode's frequency along the span, one colour per
/// mode number; the rigid-path rocking frequency dashed in plane, the fixed-pivot roll as a
/// series out of plane. Also the main plot of `reproduce`'s `coupled-frequency-map`.
pub(crate) fn map_plot(s: &ModesStudy) -> LinePanels {
    let x: Vec<f64> = s.positions.iter().map(|p| p.x_m).collect();
    let panel = |title: String, pick: fn(&PositionModes) -> &Vec<CoupledMode>, in_plane: bool| {
        let count = s.positions.iter().map(|p| pick(p).len()).min().unwrap_or(0);
        let mut series: Vec<Series> = (0..count)
            .map(|k| Series {
                label: format!("mode {}", k + 1),
                x: x.clone(),
                y: s.positions
                    .iter()
                    .map(|p| pick(p)[k].frequency_hz)
                    .collect(),
            })
            .collect();
        let mut decor = Decor::default();
        if in_plane {
            decor.y_lines = vec![(
                s.rocking_rigid_path_hz,
                format!("rigid-path rocking {:.4} Hz", s.rocking_rigid_path_hz),
            )];
        } else {
            series.push(Series {
                label: "roll, pivot held still".into(),
                x: x.clone(),
                y: s.positions
                    .iter()
                    .map(|p| p.modes.roll_fixed_pivot_hz)
                    .collect(),
            });
        }
        LinePlot {
            title,
            x_label: "robot position x (m)".into(),
            y_label: "frequency (Hz)".into(),
            series,
            decor,
        }
    };
    LinePanels {
        panels: vec![
            panel(
                format!(
                    "Coupled in-plane modes (rocking + cable), {} kg on {}",
                    super::human_number(s.robot_mass_kg),
                    s.conductor
                ),
                |p| &p.modes.in_plane,
                true,
            ),
            panel(
                "Coupled out-of-plane modes (roll + sideways swing)".into(),
                |p| &p.modes.out_of_plane,
                false,
            ),
        ],
    }
}
