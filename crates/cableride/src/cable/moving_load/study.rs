//! Comparison studies between the moving-load models, as typed rows.
//!
//! - [`compare_models`]: two models on one case, RMSE of the deflection under the load on a
//!   common grid (as published ÷ span, thesis eq. 20, and ÷ the reference peak).
//! - [`compare_sweep`]: the same over spans × speeds × distances to the right support, the sag
//!   scaled to keep the case's sag-to-span ratio (thesis Table 5, Figs. 30, 36–37).
//! - [`reference_study`]: the two spring-mass model (as published and corrected) against the
//!   elastic catenary (static deflection under the robot) and the lumped-mass cable (dynamic
//!   response to a whole-span crossing), for conductor presets on the thesis's Table 2 spans
//!   (physics.md §5).

use crate::cable::case::Case;
use crate::cable::compare::{Comparison, compare};
use crate::cable::conductor::{MovingLoad, preset};
use crate::cable::irvine::IrvineCable;
use crate::cable::lumped::CrossingSettings;
use crate::cable::response::{ModelResponse, ResponseModel, ResponseOptions, respond};
use crate::cable::two_spring::{StiffnessModel, TwoSpringModel};
use crate::error::{Error, ParameterError, Result};

/// One comparison of two models' deflection under the load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComparisonRow {
    /// Span, m.
    pub span: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// First load position of the common grid, m.
    pub grid_start_x: f64,
    /// Last load position of the common grid, m.
    pub grid_end_x: f64,
    /// RMSE on the grid, m.
    pub rmse: f64,
    /// RMSE ÷ span × 100, % (thesis eq. 20 as published).
    pub rmse_over_span_percent_as_published: f64,
    /// RMSE ÷ the reference's peak |deflection|.
    pub rmse_over_reference_peak: f64,
    /// Reference peak |deflection| on the grid, m.
    pub reference_peak: f64,
    /// Other model's peak |deflection| on the grid, m.
    pub other_peak: f64,
}

/// Two models on one case: the row, the grid and both responses.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelComparison {
    /// The summary numbers.
    pub row: ComparisonRow,
    /// Both deflections on the common grid.
    pub comparison: Comparison,
    /// The reference model's response.
    pub reference: ModelResponse,
    /// The other model's response.
    pub other: ModelResponse,
}

/// Runs `reference` and `other` on `case` and compares them on `grid_points` load positions
/// over the overlap of their rides.
///
/// # Errors
/// Either model's error, or [`Error::CompareNoOverlap`] / [`Error::CompareTooFewPoints`].
pub fn compare_models(
    case: &Case,
    reference: ResponseModel,
    other: ResponseModel,
    options: &ResponseOptions,
    grid_points: usize,
) -> Result<ModelComparison> {
    let reference = respond(reference, case, options)?;
    let other = respond(other, case, options)?;
    let c = compare(
        &reference.trajectory,
        &other.trajectory,
        case.conductor.span,
        grid_points,
    )?;
    let other_peak = c
        .other_deflection_down
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max);
    let row = ComparisonRow {
        span: case.conductor.span,
        speed: case.load.speed,
        grid_start_x: c.load_x[0],
        grid_end_x: *c.load_x.last().unwrap_or(&f64::NAN),
        rmse: c.rmse,
        rmse_over_span_percent_as_published: c.rmse_over_span_percent_as_published(),
        rmse_over_reference_peak: c.rmse_over_reference_peak(),
        reference_peak: c.reference_peak,
        other_peak,
    };
    Ok(ModelComparison {
        row,
        comparison: c,
        reference,
        other,
    })
}

/// The grid of a [`compare_sweep`]; an empty list keeps the base case's value (spans,
/// speeds) or its own ride (distances).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepGrid {
    /// Spans, m (the sag keeps the base case's sag-to-span ratio).
    pub spans: Vec<f64>,
    /// Speeds, m/s.
    pub speeds: Vec<f64>,
    /// Rides of the last D metres before the right support, m.
    pub distances_to_support: Vec<f64>,
}

/// One point of a [`compare_sweep`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepRow {
    /// Distance to the right support ridden, m (`None`: the base case's ride).
    pub distance_to_support: Option<f64>,
    /// The comparison at this point.
    pub row: ComparisonRow,
}

/// [`compare_models`] at every (span, speed, distance) of `grid`, rows in that nesting order.
///
/// # Errors
/// [`Error::Parameter`] for a grid value outside its domain; a failed point as
/// [`Error::StudyPoint`] carrying the span, speed and cause.
pub fn compare_sweep(
    base: &Case,
    reference: ResponseModel,
    other: ResponseModel,
    options: &ResponseOptions,
    grid_points: usize,
    grid: &SweepGrid,
) -> Result<Vec<SweepRow>> {
    let spans = if grid.spans.is_empty() {
        vec![base.conductor.span]
    } else {
        grid.spans.clone()
    };
    let speeds = if grid.speeds.is_empty() {
        vec![base.load.speed]
    } else {
        grid.speeds.clone()
    };
    let mut distances: Vec<Option<f64>> = grid
        .distances_to_support
        .iter()
        .copied()
        .map(Some)
        .collect();
    if distances.is_empty() {
        distances.push(None);
    }
    let mut rows = Vec::with_capacity(spans.len() * speeds.len() * distances.len());
    for &span in &spans {
        for &speed in &speeds {
            for &distance in &distances {
                let case = base.scaled(span, speed, distance)?;
                let c =
                    compare_models(&case, reference, other, options, grid_points).map_err(|e| {
                        Error::StudyPoint {
                            span: case.conductor.span,
                            speed,
                            source: Box::new(e),
                        }
                    })?;
                rows.push(SweepRow {
                    distance_to_support: distance,
                    row: c.row,
                });
            }
        }
    }
    Ok(rows)
}

/// Inputs of the reference-cable [`reference_study`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceStudySpec {
    /// Conductor presets (their cross-section and material; span and sag from Table 2).
    pub conductors: Vec<String>,
    /// Thesis Table 2 sets, 1–7.
    pub sets: Vec<usize>,
    /// Robot mass, kg.
    pub load_mass: f64,
    /// Robot speed, m/s (the crossing covers the whole span).
    pub speed: f64,
    /// Lumped-mass cable segments.
    pub segments: usize,
    /// Lumped-mass largest time step, s.
    pub max_step: f64,
}

impl Default for ReferenceStudySpec {
    fn default() -> Self {
        Self {
            conductors: vec!["table1".into(), "aster570".into(), "drake".into()],
            sets: (1..=7).collect(),
            load_mass: 90.0,
            speed: 0.43,
            segments: 200,
            max_step: 0.02,
        }
    }
}

/// One row of the reference-cable study.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceStudyRow {
    /// Conductor preset name.
    pub conductor: String,
    /// Span, m.
    pub span: f64,
    /// Sag, m.
    pub sag: f64,
    /// Irvine's λ².
    pub irvine_lambda_squared: f64,
    /// Exact (elastic catenary) static deflection with the robot at mid-span, m.
    pub static_exact_midspan: f64,
    /// Two spring-mass (as published) static deflection at mid-span, m.
    pub static_published_midspan: f64,
    /// Two spring-mass (corrected) static deflection at mid-span, m.
    pub static_corrected_midspan: f64,
    /// Worst relative static error of the published model over x/L = 0.05 … 0.95.
    pub static_worst_relative_error_published: f64,
    /// Worst relative static error of the corrected model over x/L = 0.05 … 0.95.
    pub static_worst_relative_error_corrected: f64,
    /// Lumped-mass peak deflection under the load, m.
    pub lumped_peak: f64,
    /// Two spring-mass (as published) peak deflection under the load, m.
    pub published_peak: f64,
    /// Two spring-mass (corrected) peak deflection under the load, m.
    pub corrected_peak: f64,
    /// RMSE published vs lumped mass, m.
    pub rmse_published: f64,
    /// RMSE corrected vs lumped mass, m.
    pub rmse_corrected: f64,
    /// RMSE published ÷ span × 100, % (thesis eq. 20 as published).
    pub rmse_published_over_span_percent: f64,
    /// Fundamental frequency of the unloaded lumped cable, Hz.
    pub lumped_fundamental_hz: f64,
}

impl ReferenceStudyRow {
    /// RMSE published ÷ lumped peak.
    #[must_use]
    pub fn rmse_published_over_lumped_peak(&self) -> f64 {
        self.rmse_published / self.lumped_peak
    }

    /// RMSE corrected ÷ lumped peak.
    #[must_use]
    pub fn rmse_corrected_over_lumped_peak(&self) -> f64 {
        self.rmse_corrected / self.lumped_peak
    }
}

/// One (conductor, set) of the reference study with the curves behind its row.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceStudyCase {
    /// The summary row.
    pub row: ReferenceStudyRow,
    /// The case studied.
    pub case: Case,
    /// Load positions of the static comparison, m (x/L = 0.05 … 0.95).
    pub static_x: Vec<f64>,
    /// Exact static deflection under the robot at `static_x`, m.
    pub static_exact: Vec<f64>,
    /// Two spring-mass (as published) static deflection at `static_x`, m.
    pub static_published: Vec<f64>,
    /// Two spring-mass (corrected) static deflection at `static_x`, m.
    pub static_corrected: Vec<f64>,
    /// The lumped-mass crossing.
    pub lumped: ModelResponse,
    /// The two spring-mass (as published) crossing.
    pub published: ModelResponse,
    /// The two spring-mass (corrected) crossing.
    pub corrected: ModelResponse,
}

/// The case of one (conductor, Table 2 set) of the study: the conductor preset's cross-section
/// and material on the set's span and sag, the robot crossing the whole span.
///
/// # Errors
/// [`Error::UnknownPreset`] for the conductor, [`Error::Parameter`] naming `sets` (outside
/// [1, 7]) or a load field.
pub fn reference_study_input(
    conductor: &str,
    set: usize,
    spec: &ReferenceStudySpec,
) -> Result<Case> {
    let base = preset(conductor)?;
    #[allow(clippy::cast_precision_loss)]
    let table2 = preset(&format!("table2-set{set}"))
        .map_err(|_| ParameterError::new("sets", set as f64, "", "[1, 7]"))?;
    let mut c = base.conductor;
    c.span = table2.conductor.span;
    c.sag = table2.conductor.sag;
    let mut load = MovingLoad::whole_span(spec.load_mass, spec.speed, c.span);
    load.gravity = base.load.gravity;
    load.validate(c.span)?;
    Ok(Case {
        conductor: c,
        load,
        distance_given: false,
    })
}

/// One (conductor, set) of the reference study (module docs).
///
/// # Errors
/// See [`reference_study_input`]; any model's error.
pub fn reference_study_case(
    conductor: &str,
    set: usize,
    spec: &ReferenceStudySpec,
) -> Result<ReferenceStudyCase> {
    let case = reference_study_input(conductor, set, spec)?;
    let span = case.conductor.span;
    let load = case.load;
    let elastic = case.elastic_catenary()?;
    let irvine = IrvineCable::from_elastic(&elastic);
    let published = TwoSpringModel::new(&case.conductor, &load, StiffnessModel::AsPublished)?;
    let corrected = TwoSpringModel::new(&case.conductor, &load, StiffnessModel::Corrected)?;
    #[allow(clippy::cast_precision_loss)]
    let xs: Vec<f64> = (1..=19).map(|i| span * f64::from(i) / 20.0).collect();
    let exact = elastic.point_load_deflection_profile(&xs, load.weight())?;
    let pub_static: Vec<f64> = xs.iter().map(|&x| published.static_deflection(x)).collect();
    let cor_static: Vec<f64> = xs.iter().map(|&x| corrected.static_deflection(x)).collect();
    let worst = |model: &[f64]| {
        model
            .iter()
            .zip(&exact)
            .map(|(m, e)| ((m - e) / e).abs())
            .fold(0.0, f64::max)
    };
    let options = ResponseOptions {
        lumped: CrossingSettings {
            segments: spec.segments,
            max_step: spec.max_step,
            settle_time: 0.0,
            snapshot_interval: None,
        },
        ..ResponseOptions::default()
    };
    let lumped = respond(ResponseModel::LumpedMass, &case, &options)?;
    let pub_run = respond(ResponseModel::TwoSpring, &case, &options)?;
    let cor_run = respond(ResponseModel::TwoSpringCorrected, &case, &options)?;
    let c_pub = compare(&lumped.trajectory, &pub_run.trajectory, span, 2001)?;
    let c_cor = compare(&lumped.trajectory, &cor_run.trajectory, span, 2001)?;
    let row = ReferenceStudyRow {
        conductor: conductor.to_string(),
        span,
        sag: case.conductor.sag,
        irvine_lambda_squared: irvine.lambda_squared(),
        static_exact_midspan: exact[9],
        static_published_midspan: pub_static[9],
        static_corrected_midspan: cor_static[9],
        static_worst_relative_error_published: worst(&pub_static),
        static_worst_relative_error_corrected: worst(&cor_static),
        lumped_peak: lumped.trajectory.max_deflection_down(),
        published_peak: pub_run.trajectory.max_deflection_down(),
        corrected_peak: cor_run.trajectory.max_deflection_down(),
        rmse_published: c_pub.rmse,
        rmse_corrected: c_cor.rmse,
        rmse_published_over_span_percent: c_pub.rmse_over_span_percent_as_published(),
        lumped_fundamental_hz: lumped.fundamental_frequency_hz(),
    };
    Ok(ReferenceStudyCase {
        row,
        case,
        static_x: xs,
        static_exact: exact,
        static_published: pub_static,
        static_corrected: cor_static,
        lumped,
        published: pub_run,
        corrected: cor_run,
    })
}

/// Every (conductor, set) of `spec`, conductors outer, as rows.
///
/// # Errors
/// See [`reference_study_case`].
pub fn reference_study(spec: &ReferenceStudySpec) -> Result<Vec<ReferenceStudyRow>> {
    let mut rows = Vec::with_capacity(spec.conductors.len() * spec.sets.len());
    for name in &spec.conductors {
        for &set in &spec.sets {
            rows.push(reference_study_case(name, set, spec)?.row);
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::case::CaseOverrides;

    #[test]
    fn a_model_compared_with_itself_has_zero_rmse() {
        let case = Case::from_preset(
            "table1",
            &CaseOverrides {
                start_x: Some(60.0),
                distance: Some(5.0),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        let options = ResponseOptions::default();
        let c = compare_models(
            &case,
            ResponseModel::Beam,
            ResponseModel::Beam,
            &options,
            101,
        )
        .unwrap();
        assert_eq!(c.row.rmse, 0.0);
        assert_eq!(c.row.reference_peak, c.row.other_peak);
        assert!((c.row.grid_start_x - 60.0).abs() < 1e-12);
        assert!((c.row.grid_end_x - 65.0).abs() < 1e-12);
    }

    #[test]
    fn sweep_rows_follow_span_speed_distance_order_and_scale_the_sag() {
        let base = Case::from_preset("table1", &CaseOverrides::default()).unwrap();
        let grid = SweepGrid {
            spans: vec![100.0, 200.0],
            speeds: vec![0.3, 0.4],
            distances_to_support: vec![2.0],
        };
        let rows = compare_sweep(
            &base,
            ResponseModel::Beam,
            ResponseModel::String,
            &ResponseOptions {
                modes: 10,
                points: 201,
                ..ResponseOptions::default()
            },
            101,
            &grid,
        )
        .unwrap();
        let order: Vec<(f64, f64)> = rows.iter().map(|r| (r.row.span, r.row.speed)).collect();
        assert_eq!(
            order,
            [(100.0, 0.3), (100.0, 0.4), (200.0, 0.3), (200.0, 0.4)]
        );
        // The last 2 m before the support: grid from L − 2 to L.
        assert!((rows[2].row.grid_start_x - 198.0).abs() < 1e-9);
        // sag/span of Table 1, 2.5/137, kept: checked through the scaled case.
        let scaled = base.scaled(200.0, 0.3, Some(2.0)).unwrap();
        assert!((scaled.conductor.sag - 200.0 * 2.5 / 137.0).abs() < 1e-12);
        let bad = compare_sweep(
            &base,
            ResponseModel::Beam,
            ResponseModel::String,
            &ResponseOptions::default(),
            1,
            &SweepGrid::default(),
        )
        .unwrap_err();
        assert!(matches!(bad, Error::StudyPoint { .. }), "{bad}");
    }

    #[test]
    fn reference_study_inputs_take_span_and_sag_from_table2() {
        let spec = ReferenceStudySpec::default();
        let c = reference_study_input("aster570", 7, &spec).unwrap();
        // Table 2 set 7: 457.2 m span, 23.8 m sag; ASTER 570: 1.571 kg/m.
        assert_eq!((c.conductor.span, c.conductor.sag), (457.2, 23.8));
        assert!((c.conductor.mass_per_length() - 1.571).abs() < 1e-12);
        assert_eq!(c.load.distance, 457.2);
        let e = reference_study_input("table1", 8, &spec).unwrap_err();
        assert!(matches!(e, Error::Parameter(p) if p.name == "sets"));
    }
}
