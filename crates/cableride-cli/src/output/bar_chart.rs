//! Grouped bar charts: categories on x, one bar per series in each, the value printed on each
//! bar; rendered like the line plots (embedded font, SVG or antialiased PNG, atomic writes).

use super::plot::{
    Drawable, FAMILY, PALETTE, axis_desc_size, draw_note, draw_title, drawing_error, px,
    render_to_file, tick_label, upx,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// One series of a bar chart: a value per category (NaN: no bar).
#[derive(Debug, Clone, PartialEq)]
pub struct BarSeries {
    /// Legend label.
    pub label: String,
    /// One value per category, in the chart's unit.
    pub values: Vec<f64>,
}

/// A grouped bar chart (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Title.
    pub title: String,
    /// x-axis label (what the categories are).
    pub x_label: String,
    /// y-axis label, with its unit.
    pub y_label: String,
    /// The category names, left to right.
    pub categories: Vec<String>,
    /// The series, drawn side by side within each category in this order.
    pub series: Vec<BarSeries>,
    /// Logarithmic y axis (bars rise from the bottom of the axis; values ≤ 0 get no bar).
    pub log_y: bool,
    /// A note drawn in red under the title.
    pub note: Option<String>,
}

/// Share of a category's width its bars take.
const GROUP_WIDTH: f64 = 0.8;
/// Headroom above the largest bar for its value label: decades on a log axis, a fraction of
/// the largest value on a linear one.
const HEADROOM_DECADES: f64 = 0.35;
const HEADROOM_LINEAR: f64 = 0.12;

impl BarChart {
    /// Renders the chart to `path` (`.svg` or `.png`), atomically.
    ///
    /// # Errors
    /// A series whose length is not the number of categories, an infinite value, no value to
    /// draw, or the write's errors; nothing is written then.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        self.check(path)?;
        render_to_file(self, path)
    }

    fn check(&self, path: &Path) -> anyhow::Result<()> {
        for s in &self.series {
            if s.values.len() != self.categories.len() {
                anyhow::bail!(
                    "plot {}: series {:?} has {} values for {} categories; the plot was not drawn",
                    path.display(),
                    s.label,
                    s.values.len(),
                    self.categories.len()
                );
            }
            if let Some(v) = s.values.iter().find(|v| v.is_infinite()) {
                anyhow::bail!(
                    "plot {}: series {:?} has the value {v}; the plot was not drawn",
                    path.display(),
                    s.label
                );
            }
        }
        if self.shown().all(|v| !v.is_finite()) {
            anyhow::bail!(
                "plot {}: no finite{} value to draw; the plot was not drawn",
                path.display(),
                if self.log_y { " positive" } else { "" }
            );
        }
        Ok(())
    }

    /// y as drawn: log10 on a log axis (NaN for v ≤ 0), else v.
    fn shown_y(&self, v: f64) -> f64 {
        if !self.log_y {
            v
        } else if v > 0.0 {
            v.log10()
        } else {
            f64::NAN
        }
    }

    fn shown(&self) -> impl Iterator<Item = f64> + '_ {
        self.series
            .iter()
            .flat_map(|s| s.values.iter().map(|&v| self.shown_y(v)))
    }

    /// The y range as drawn: whole decades below the smallest bar (at least 0.3 of a decade of
    /// it visible) on a log axis, 0 on a linear one; headroom above the largest.
    fn y_range(&self) -> std::ops::Range<f64> {
        let (lo, hi) = self
            .shown()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        if self.log_y {
            (lo - 0.3).floor()..hi + HEADROOM_DECADES
        } else {
            let (lo, hi) = (lo.min(0.0), hi.max(0.0));
            let room = if hi > lo { hi - lo } else { 1.0 };
            lo..hi + HEADROOM_LINEAR * room
        }
    }

    fn colour(k: usize) -> RGBColor {
        PALETTE[k % PALETTE.len()]
    }
}

/// `v` to 3 significant digits, as printed on a bar.
fn bar_value(v: f64) -> String {
    crate::output::human_number_digits(v, 3)
}

impl Drawable for BarChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let err = drawing_error::<DB::ErrorType>;
        root.fill(&WHITE).map_err(err)?;
        let mut body = draw_title(root, &self.title)?;
        if let Some(note) = &self.note {
            body = draw_note(&body, note)?;
        }
        // The legend in a strip of its own under the title: it can never cover a bar.
        let (legend, chart_area) = body.split_vertically(upx(30));
        let font = (FAMILY, px(15)).into_font();
        let widths: Vec<i32> = self
            .series
            .iter()
            .map(|s| {
                let text = legend
                    .estimate_text_size(&s.label, &TextStyle::from(font.clone()))
                    .map_or(0, |(w, _)| w as i32);
                px(26) + text + px(24)
            })
            .collect();
        let total: i32 = widths.iter().sum();
        let mut x = (legend.dim_in_pixel().0 as i32 - total).max(0) / 2;
        for (k, (s, w)) in self.series.iter().zip(&widths).enumerate() {
            legend
                .draw(&Rectangle::new(
                    [(x, px(8)), (x + px(18), px(22))],
                    Self::colour(k).filled(),
                ))
                .map_err(err)?;
            legend
                .draw(&Text::new(
                    s.label.clone(),
                    (x + px(26), px(6)),
                    font.clone().color(&BLACK),
                ))
                .map_err(err)?;
            x += w;
        }
        let n = self.categories.len();
        let y_range = self.y_range();
        let desc_size = axis_desc_size(&chart_area, &self.y_label);
        let mut chart = ChartBuilder::on(&chart_area)
            .margin(px(16))
            .margin_top(px(4))
            .x_label_area_size(px(56))
            .y_label_area_size(px(84))
            .build_cartesian_2d(-0.5..n as f64 - 0.5, y_range.clone())
            .map_err(err)?;
        let log_y = self.log_y;
        let y_span = y_range.end - y_range.start;
        let y_tick = |v: &f64| {
            if !log_y {
                tick_label(*v, y_span)
            } else if (v - v.round()).abs() < 1e-9 {
                let p = 10f64.powf(v.round());
                tick_label(p, p)
            } else {
                String::new()
            }
        };
        let x_tick = |v: &f64| {
            let k = v.round();
            if (v - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < n {
                self.categories[k as usize].clone()
            } else {
                String::new()
            }
        };
        let mut mesh = chart.configure_mesh();
        // No light lines: evenly spaced between decades they would read as 2, 3, … on a log
        // axis.
        mesh.disable_x_mesh()
            .max_light_lines(0)
            .x_labels(n)
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick)
            .label_style((FAMILY, px(15)))
            .axis_desc_style((FAMILY, px(desc_size)))
            .bold_line_style(RGBColor(220, 220, 220).stroke_width(upx(1)))
            .axis_style(RGBColor(60, 60, 60).stroke_width(upx(1)));
        if log_y {
            // One tick per decade (plotters picks steps of one decade for up to 12).
            let decades = (y_span.ceil() as usize + 1).clamp(2, 13);
            mesh.y_labels(decades);
        }
        mesh.draw().map_err(err)?;
        let bars = self.series.len().max(1) as f64;
        let width = GROUP_WIDTH / bars;
        let value_style = TextStyle::from((FAMILY, px(12)).into_font())
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Bottom));
        for (j, s) in self.series.iter().enumerate() {
            let colour = Self::colour(j);
            for (k, &v) in s.values.iter().enumerate() {
                let top = self.shown_y(v);
                if !top.is_finite() {
                    continue;
                }
                let left = k as f64 - 0.5 * GROUP_WIDTH + j as f64 * width;
                // A hair between neighbouring bars.
                let (l, r) = (left + 0.04 * width, left + 0.96 * width);
                let base = if log_y { y_range.start } else { 0.0 };
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(l, base), (r, top)],
                        colour.filled(),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((0.5 * (l + r), top))
                            + Text::new(bar_value(v), (0, -px(3)), value_style.clone()),
                    ))
                    .map_err(err)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> BarChart {
        BarChart {
            title: "test bars".into(),
            x_label: "shaper".into(),
            y_label: "residual (deg)".into(),
            categories: vec!["a".into(), "b".into(), "c".into()],
            series: vec![
                BarSeries {
                    label: "one".into(),
                    values: vec![7.0, 0.02, 0.001],
                },
                BarSeries {
                    label: "two".into(),
                    values: vec![6.0, f64::NAN, 0.0008],
                },
            ],
            log_y: true,
            note: None,
        }
    }

    #[test]
    fn bar_charts_render_and_refuse_bad_values() {
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("b.svg");
        sample().render(&svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        // Every category, legend label and printed value is in the drawing.
        for s in [
            "a",
            "b",
            "c",
            "one",
            "two",
            "7",
            "0.02",
            "0.0008",
            "residual (deg)",
        ] {
            assert!(text.contains(&format!("\n{s}\n</text>")), "{s} not drawn");
        }
        let bad = dir.path().join("bad.svg");
        let mut inf = sample();
        inf.series[0].values[1] = f64::INFINITY;
        assert!(inf.render(&bad).is_err());
        let mut short = sample();
        short.series[1].values.pop();
        let e = short.render(&bad).unwrap_err().to_string();
        assert!(e.contains("2 values for 3 categories"), "{e}");
        let mut none = sample();
        for s in &mut none.series {
            s.values.iter_mut().for_each(|v| *v = 0.0);
        }
        let e = none.render(&bad).unwrap_err().to_string();
        assert!(e.contains("no finite positive value"), "{e}");
        assert!(!bad.exists());
    }
}
