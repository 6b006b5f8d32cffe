//! Plots rendered to SVG or PNG with an embedded font (no system fontconfig needed).
//!
//! The DejaVu Sans font (`assets/DejaVuSans.ttf`, DejaVu/Bitstream Vera licence, free to
//! redistribute) is compiled into the binary and registered with plotters once, so text
//! renders identically on any machine. Plots are written atomically.

use crate::output::atomic::{finish_atomic, naming_path, write_atomic};
use anyhow::bail;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
/// Family name the embedded font is registered under.
const FAMILY: &str = "sans-serif";

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a known-good TTF compiled into the binary; a failure here would be a
        // build defect caught by the plot tests.
        if plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_err() {
            unreachable!("embedded DejaVuSans.ttf failed to parse");
        }
    });
}

/// Tableau-10 colours: distinguishable, colour-blind-friendlier than the default palette.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The one colour of a shaper across every figure and the animation: the series label's
/// shaper (`"zv"`, `"ZVD-shaped"`, `"EI (V_tol 5 %)"`, `"unshaped"`, `"none"`) mapped to a
/// fixed Tableau-10 colour; `None` when the label names no shaper (the series then takes the
/// plot's running palette).
pub fn shaper_colour(label: &str) -> Option<RGBColor> {
    let lower = label.to_ascii_lowercase();
    let word = lower
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'))
        .find(|w| !w.is_empty())?;
    let word = word.trim_end_matches("-shaped").replace(['-', '_'], "");
    let index = match word.as_str() {
        "unshaped" | "none" => 7,
        "zv" => 0,
        "zvd" => 1,
        "zvdd" => 2,
        "zvddd" => 9,
        "mzv" => 4,
        "ei" => 3,
        "ei2" => 5,
        "ei3" => 6,
        "umzv" => 8,
        // Beyond Tableau-10: SI and custom impulse sets in black and dark olive.
        "si" => return Some(RGBColor(0, 0, 0)),
        "custom" => return Some(RGBColor(110, 110, 0)),
        _ => return None,
    };
    Some(PALETTE[index])
}

/// CSS form `#rrggbb` of a colour (for the HTML/SVG animation).
pub fn css_colour(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// Pixel size of rendered plots.
pub const SIZE: (u32, u32) = (1000, 640);

/// One named series of a line plot. Non-finite points break the line.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// x values, in the plot's x unit.
    pub x: Vec<f64>,
    /// y values, in the plot's y unit (same length as `x`).
    pub y: Vec<f64>,
}

/// A multi-series line plot with labelled axes and a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePlot {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit, e.g. `time (s)`.
    pub x_label: String,
    /// y-axis label, with unit, e.g. `θ − θ_eq (deg)`.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
}

/// The output format, chosen by the file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics (`.svg`).
    Svg,
    /// Portable network graphics (`.png`).
    Png,
}

impl Format {
    /// The format for `path`'s extension, or an error naming the path.
    pub fn of(path: &Path) -> anyhow::Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("svg") => Ok(Self::Svg),
            Some("png") => Ok(Self::Png),
            _ => bail!(
                "--plot = {}: the plot file must end in .svg or .png",
                path.display()
            ),
        }
    }
}

/// Something that can draw itself onto any plotters drawing area.
pub trait Drawable {
    /// Draws onto `root` (already sized to [`SIZE`]).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()>;
}

/// Renders `plot` for `path`'s format (SVG or PNG by extension) and writes it atomically.
pub fn render_to_file(plot: &impl Drawable, path: &Path) -> anyhow::Result<()> {
    register_font();
    match Format::of(path)? {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
                plot.draw(&root)?;
                root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
            }
            write_atomic(path, |w| Ok(w.write_all(svg.as_bytes())?))
        }
        Format::Png => finish_atomic(path, |tmp| {
            let root = BitMapBackend::new(tmp, SIZE).into_drawing_area();
            plot.draw(&root)?;
            root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
            Ok(())
        }),
    }
    .map_err(|e| naming_path(e, "writing plot", path))
}

/// Maps a plotters drawing error into an `anyhow` error.
pub fn drawing_error<E: std::error::Error + Send + Sync>(
    e: DrawingAreaErrorKind<E>,
) -> anyhow::Error {
    anyhow::anyhow!("plot drawing failed: {e}")
}

impl LinePlot {
    /// Renders the plot to `path` (`.svg` or `.png`), atomically.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        // No plot of infinite values, and no empty plot: NaN points are gaps (a series
        // shorter than the others), but a plot needs at least one finite point (issue 13).
        for s in &self.series {
            if let Some(v) = s.x.iter().chain(&s.y).find(|v| v.is_infinite()) {
                anyhow::bail!(
                    "plot {}: series {:?} has the value {v}; the plot was not drawn",
                    path.display(),
                    s.label
                );
            }
        }
        let finite_point = self.series.iter().any(|s| {
            s.x.iter()
                .zip(&s.y)
                .any(|(x, y)| x.is_finite() && y.is_finite())
        });
        if !finite_point {
            anyhow::bail!(
                "plot {}: no finite point to draw; the plot was not drawn",
                path.display()
            );
        }
        render_to_file(self, path)
    }

    /// Axis ranges covering every finite point, padded by 5 %; a flat series gets ±1 (or
    /// ±10 %) so the axis is never empty.
    fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let xs = self.series.iter().flat_map(|s| s.x.iter().copied());
        let ys = self.series.iter().flat_map(|s| s.y.iter().copied());
        (padded_range(xs), padded_range(ys))
    }
}

impl Drawable for LinePlot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let err = drawing_error::<DB::ErrorType>;
        root.fill(&WHITE).map_err(err)?;
        let (x_range, y_range) = self.ranges();
        let (x_span, y_span) = (x_range.end - x_range.start, y_range.end - y_range.start);
        let placement = self.legend_placement();
        // An outside legend gets a panel on the right; the chart takes the rest.
        let (chart_area, legend_area) = match placement {
            LegendPlacement::Outside => {
                let (a, b) = root.split_horizontally(SIZE.0 - self.legend_width_px());
                (a, Some(b))
            }
            LegendPlacement::Inside(_) => (root.clone(), None),
        };
        let mut chart = ChartBuilder::on(&chart_area)
            .caption(&self.title, (FAMILY, 24))
            .margin(16)
            .x_label_area_size(56)
            .y_label_area_size(84)
            .build_cartesian_2d(x_range, y_range)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| tick_label(*v, x_span))
            .y_label_formatter(&|v| tick_label(*v, y_span))
            .label_style((FAMILY, 15))
            .axis_desc_style((FAMILY, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        for (k, s) in self.series.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let style = ShapeStyle::from(&color).stroke_width(2);
            let mut first = true;
            for run in finite_runs(&s.x, &s.y) {
                let drawn = chart
                    .draw_series(LineSeries::new(run, style))
                    .map_err(err)?;
                if first && !s.label.is_empty() {
                    drawn.label(&s.label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                    });
                    first = false;
                }
            }
        }
        match (placement, legend_area) {
            (LegendPlacement::Inside(corner), _) if self.has_labels() => {
                chart
                    .configure_series_labels()
                    .label_font((FAMILY, 15))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK.mix(0.4))
                    .position(corner.position())
                    .draw()
                    .map_err(err)?;
            }
            (LegendPlacement::Outside, Some(panel)) => {
                // Entries from the top of the plotting area down, as the inside legend has.
                let labelled = self
                    .series
                    .iter()
                    .enumerate()
                    .filter(|(_, s)| !s.label.is_empty());
                for (row, (k, s)) in labelled.enumerate() {
                    let color = PALETTE[k % PALETTE.len()];
                    let y = 60 + 22 * row as i32;
                    panel
                        .draw(&PathElement::new(
                            vec![(4, y), (28, y)],
                            color.stroke_width(3),
                        ))
                        .map_err(err)?;
                    panel
                        .draw(&Text::new(
                            s.label.clone(),
                            (36, y - 8),
                            (FAMILY, 15).into_font().color(&BLACK),
                        ))
                        .map_err(err)?;
                }
            }
            _ => {}
        }
        Ok(())
    }
}

/// A corner of the plotting area, for the legend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// Top right (the default when the data leave every corner free).
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom right.
    LowerRight,
    /// Bottom left.
    LowerLeft,
}

impl Corner {
    fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
        }
    }
}

/// Where a line plot's legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPlacement {
    /// In this corner of the plotting area, which it leaves (almost) free of lines.
    Inside(Corner),
    /// In a panel right of the plot, because every corner would hide part of a line.
    Outside,
}

impl LinePlot {
    fn has_labels(&self) -> bool {
        self.series.iter().any(|s| !s.label.is_empty())
    }

    /// Width of the outside legend panel, px: the longest label plus the line sample.
    fn legend_width_px(&self) -> u32 {
        let longest = self
            .series
            .iter()
            .map(|s| s.label.chars().count())
            .max()
            .unwrap_or(0);
        ((longest as f64 * 8.5 + 56.0) as u32).clamp(120, 360)
    }

    /// The corner whose legend-sized box covers the least of the drawn lines (each segment
    /// sampled at up to 32 points in axis-fraction coordinates; ties go to the earlier corner in
    /// [`Corner`]'s order), or [`LegendPlacement::Outside`] when even that corner would hide
    /// more than 0.2 % of the samples.
    pub fn legend_placement(&self) -> LegendPlacement {
        let (xr, yr) = self.ranges();
        let labelled = self.series.iter().filter(|s| !s.label.is_empty()).count();
        if labelled == 0 {
            // No legend to place: never give up plot width for it.
            return LegendPlacement::Inside(Corner::UpperRight);
        }
        // Legend box in axis fractions: its width (see legend_width_px) and 22 px per entry
        // plus padding, on a plotting area of about 880 × 520 px.
        let w = (f64::from(self.legend_width_px()) / 880.0).min(1.0);
        let h = ((labelled as f64 * 22.0 + 16.0) / 520.0).min(1.0);
        let corners = [
            (Corner::UpperRight, 1.0 - w, 1.0, 1.0 - h, 1.0),
            (Corner::UpperLeft, 0.0, w, 1.0 - h, 1.0),
            (Corner::LowerRight, 1.0 - w, 1.0, 0.0, h),
            (Corner::LowerLeft, 0.0, w, 0.0, h),
        ];
        let mut counts = [0usize; 4];
        let mut total = 0usize;
        let fx = |x: f64| (x - xr.start) / (xr.end - xr.start);
        let fy = |y: f64| (y - yr.start) / (yr.end - yr.start);
        for s in &self.series {
            for run in finite_runs(&s.x, &s.y) {
                // Up to 32 samples per segment on short runs, fewer on long ones (≥ 1).
                let per = (2048 / run.len()).clamp(1, 32);
                let samples = run.windows(2).flat_map(move |p| {
                    (0..per).map(move |k| {
                        let t = k as f64 / per as f64;
                        (
                            p[0].0 + t * (p[1].0 - p[0].0),
                            p[0].1 + t * (p[1].1 - p[0].1),
                        )
                    })
                });
                for (x, y) in samples.chain(run.last().copied()) {
                    total += 1;
                    let (u, v) = (fx(x), fy(y));
                    for (count, &(_, u0, u1, v0, v1)) in counts.iter_mut().zip(&corners) {
                        if u >= u0 && u <= u1 && v >= v0 && v <= v1 {
                            *count += 1;
                        }
                    }
                }
            }
        }
        let best = (0..4).min_by_key(|&i| counts[i]).unwrap_or(0);
        if counts[best] * 500 > total {
            LegendPlacement::Outside
        } else {
            LegendPlacement::Inside(corners[best].0)
        }
    }
}

/// An axis tick label on an axis spanning `span`: integers without a trailing ".0",
/// round-off trimmed (0.30000000000000004 → 0.3, and a tick within 1e-9 of the span from
/// zero, such as −2.2e-16, → 0), scientific notation outside [1e-3, 1e6).
pub fn tick_label(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() || v == 0.0 {
        return "0".to_string();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return format!("{mantissa}e{exponent}");
    }
    let s = format!("{v:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Maximal runs of consecutive points where both coordinates are finite.
fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut current = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            current.push((a, b));
        } else if !current.is_empty() {
            runs.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        runs.push(current);
    }
    runs
}

/// The finite extent of `values`, padded by 5 % (see [`LinePlot`]).
pub fn padded_range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let span = hi - lo;
    if span <= f64::EPSILON * lo.abs().max(1e-300) {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - pad)..(hi + pad);
    }
    (lo - 0.05 * span)..(hi + 0.05 * span)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 13, items 7 and 11: no plot of infinite values, no empty plot; nothing written.
    #[test]
    fn plots_of_infinite_or_no_values_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("p.svg");
        let mut inf = sample();
        inf.series[0].y[3] = f64::INFINITY;
        assert!(inf.render(&svg).is_err());
        let mut empty = sample();
        for s in &mut empty.series {
            s.y.iter_mut().for_each(|y| *y = f64::NAN);
        }
        let e = empty.render(&svg).unwrap_err().to_string();
        assert!(e.contains("no finite point"), "{e}");
        assert!(!svg.exists());
    }

    fn sample() -> LinePlot {
        let x: Vec<f64> = (0..200).map(|i| f64::from(i) * 0.05).collect();
        LinePlot {
            title: "test plot".into(),
            x_label: "time (s)".into(),
            y_label: "angle (deg)".into(),
            series: vec![
                Series {
                    label: "sin".into(),
                    y: x.iter().map(|t| t.sin()).collect(),
                    x: x.clone(),
                },
                Series {
                    label: "cos with a gap".into(),
                    y: x.iter()
                        .map(|t| {
                            if (4.0..5.0).contains(t) {
                                f64::NAN
                            } else {
                                t.cos()
                            }
                        })
                        .collect(),
                    x,
                },
            ],
        }
    }

    #[test]
    fn renders_svg_with_labels_and_png_with_pixels() {
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("p.svg");
        sample().render(&svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        for label in ["time (s)", "angle (deg)", "test plot", "cos with a gap"] {
            assert!(text.contains(label), "SVG lacks {label}");
        }
        let png = dir.path().join("p.png");
        sample().render(&png).unwrap();
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        // Only the two plots: no temporary files left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }

    #[test]
    fn rejects_unknown_extension() {
        let dir = tempfile::tempdir().unwrap();
        let err = sample().render(&dir.path().join("p.jpg")).unwrap_err();
        assert!(format!("{err:#}").contains(".svg or .png"));
    }

    fn line(label: &str, points: &[(f64, f64)]) -> Series {
        Series {
            label: label.into(),
            x: points.iter().map(|p| p.0).collect(),
            y: points.iter().map(|p| p.1).collect(),
        }
    }

    fn plot_of(series: Vec<Series>) -> LinePlot {
        LinePlot {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series,
        }
    }

    #[test]
    fn legend_goes_to_the_emptiest_corner() {
        // Rising lines through the lower left and upper right: the upper-left corner is free.
        let rising = plot_of(vec![
            line("1 thread", &[(0.0, 0.0), (9000.0, 0.65)]),
            line("2 threads", &[(0.0, 0.0), (9000.0, 0.39)]),
        ]);
        assert_eq!(
            rising.legend_placement(),
            LegendPlacement::Inside(Corner::UpperLeft)
        );
        // Falling lines leave the upper right free (the default).
        let falling = plot_of(vec![line("a", &[(0.0, 1.0), (1.0, 0.0)])]);
        assert_eq!(
            falling.legend_placement(),
            LegendPlacement::Inside(Corner::UpperRight)
        );
        // Along the top and down the right edge: only the lower left is free.
        let hook = plot_of(vec![line("hook", &[(0.0, 1.0), (1.0, 1.0), (1.0, 0.0)])]);
        assert_eq!(
            hook.legend_placement(),
            LegendPlacement::Inside(Corner::LowerLeft)
        );
        // No data at all: the default corner.
        assert_eq!(
            plot_of(vec![]).legend_placement(),
            LegendPlacement::Inside(Corner::UpperRight)
        );
        // Eight flat lines from the bottom to the top (like fig. 68): no corner is free, so
        // the legend goes beside the plot, and the plot still renders.
        let crowded = plot_of(
            (0..8)
                .map(|k| {
                    line(
                        &format!("series {k}"),
                        &[(1.0, f64::from(k)), (7.0, f64::from(k))],
                    )
                })
                .collect(),
        );
        assert_eq!(crowded.legend_placement(), LegendPlacement::Outside);
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("crowded.svg");
        crowded.render(&svg).unwrap();
        assert!(std::fs::read_to_string(&svg).unwrap().contains("series 7"));
    }

    #[test]
    fn tick_labels_are_short() {
        for (v, want) in [
            (0.0, "0"),
            (1000.0, "1000"),
            (-2.0, "-2"),
            (0.30000000000000004, "0.3"),
            (2.5, "2.5"),
            (0.001, "0.001"),
            (1e-5, "1e-5"),
            (2.5e-7, "2.5e-7"),
            (3e6, "3e6"),
        ] {
            assert_eq!(tick_label(v, 1.0), want, "tick {v:e}");
        }
        // Round-off at a zero tick reads 0; a genuinely small axis keeps its values.
        assert_eq!(tick_label(-2.220446049250313e-16, 2.0), "0");
        assert_eq!(tick_label(2e-7, 1e-6), "2e-7");
    }

    #[test]
    fn flat_and_empty_ranges_are_not_degenerate() {
        let r = padded_range([2.0, 2.0].into_iter());
        assert!(r.start < 2.0 && r.end > 2.0);
        let e = padded_range(std::iter::empty());
        assert!(e.start < e.end);
    }
}

/// A heatmap of z over a regular grid of x and y values, with a labelled colour bar.
#[derive(Debug, Clone, PartialEq)]
pub struct Heatmap {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// Colour-bar label, with unit.
    pub z_label: String,
    /// Grid values along x (increasing).
    pub x: Vec<f64>,
    /// Grid values along y (increasing).
    pub y: Vec<f64>,
    /// `z[j][i]` at (`x[i]`, `y[j]`); NaN cells are left white.
    pub z: Vec<Vec<f64>>,
}

/// Viridis colour map (matplotlib's perceptually uniform map), 9 anchors, linear in between.
fn viridis(t: f64) -> RGBColor {
    const ANCHORS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 44, 122),
        (59, 81, 139),
        (44, 113, 142),
        (33, 144, 141),
        (39, 173, 129),
        (92, 200, 99),
        (170, 220, 50),
        (253, 231, 37),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let pos = t * (ANCHORS.len() - 1) as f64;
    let i = (pos.floor() as usize).min(ANCHORS.len() - 2);
    let f = pos - i as f64;
    let lerp = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (ANCHORS[i], ANCHORS[i + 1]);
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

/// Cell edges for grid centres `v`: midpoints, extended by half a cell at both ends.
fn cell_edges(v: &[f64]) -> Vec<f64> {
    match v.len() {
        0 => vec![0.0, 1.0],
        1 => vec![v[0] - 0.5, v[0] + 0.5],
        n => {
            let mut e = Vec::with_capacity(n + 1);
            e.push(v[0] - 0.5 * (v[1] - v[0]));
            e.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
            e
        }
    }
}

impl Heatmap {
    /// Renders the heatmap to `path` (`.svg` or `.png`), atomically.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        render_to_file(self, path)
    }
}

impl Drawable for Heatmap {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let err = drawing_error::<DB::ErrorType>;
        root.fill(&WHITE).map_err(err)?;
        let (main, bar) = root.split_horizontally(SIZE.0 - 150);
        let xe = cell_edges(&self.x);
        let ye = cell_edges(&self.y);
        let z_range = padded_range(self.z.iter().flatten().copied());
        let (z_lo, z_hi) = {
            let finite = self.z.iter().flatten().copied().filter(|v| v.is_finite());
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(v), h.max(v))
            });
            if lo.is_finite() && hi > lo {
                (lo, hi)
            } else {
                (z_range.start, z_range.end)
            }
        };
        let unit = |v: f64| (v - z_lo) / (z_hi - z_lo);
        let (x_span, y_span) = (xe[xe.len() - 1] - xe[0], ye[ye.len() - 1] - ye[0]);
        let mut chart = ChartBuilder::on(&main)
            .caption(&self.title, (FAMILY, 22))
            .margin(16)
            .x_label_area_size(56)
            .y_label_area_size(84)
            .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| tick_label(*v, x_span))
            .y_label_formatter(&|v| tick_label(*v, y_span))
            .label_style((FAMILY, 15))
            .axis_desc_style((FAMILY, 18))
            .draw()
            .map_err(err)?;
        let cells = self.z.iter().enumerate().flat_map(|(j, row)| {
            row.iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(move |(i, &v)| (i, j, v))
        });
        chart
            .draw_series(cells.map(|(i, j, v)| {
                Rectangle::new(
                    [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                    viridis(unit(v)).filled(),
                )
            }))
            .map_err(err)?;
        // Colour bar: 100 bands over [z_lo, z_hi], labelled with the z unit.
        let mut colorbar = ChartBuilder::on(&bar)
            .margin_top(60)
            .margin_bottom(72)
            .margin_right(8)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, z_lo..z_hi)
            .map_err(err)?;
        colorbar
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.z_label)
            .y_label_formatter(&|v| tick_label(*v, z_hi - z_lo))
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        let bands = 100;
        colorbar
            .draw_series((0..bands).map(|k| {
                let lo = z_lo + (z_hi - z_lo) * f64::from(k) / f64::from(bands);
                let hi = z_lo + (z_hi - z_lo) * f64::from(k + 1) / f64::from(bands);
                Rectangle::new(
                    [(0.0, lo), (1.0, hi)],
                    viridis((f64::from(k) + 0.5) / f64::from(bands)).filled(),
                )
            }))
            .map_err(err)?;
        Ok(())
    }
}

#[cfg(test)]
mod heatmap_tests {
    use super::*;

    #[test]
    fn heatmap_renders_with_colour_bar_label() {
        let x: Vec<f64> = (0..31).map(|i| 2.0 + 0.05 * f64::from(i)).collect();
        let y: Vec<f64> = (0..16).map(|j| 0.3 + 0.02 * f64::from(j)).collect();
        let z = y
            .iter()
            .map(|&v| {
                x.iter()
                    .map(|&d| (d * 3.0 / v).sin().abs() * 20.0)
                    .collect()
            })
            .collect();
        let map = Heatmap {
            title: "test heatmap".into(),
            x_label: "distance (m)".into(),
            y_label: "speed (m/s)".into(),
            z_label: "residual (deg)".into(),
            x,
            y,
            z,
        };
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("h.svg");
        map.render(&svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        for label in ["distance (m)", "speed (m/s)", "residual (deg)"] {
            assert!(text.contains(label), "missing {label}");
        }
        map.render(&dir.path().join("h.png")).unwrap();
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }
}
