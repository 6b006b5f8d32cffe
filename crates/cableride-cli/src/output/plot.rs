//! Plots rendered to SVG or PNG with an embedded font (no system fontconfig needed).
//!
//! The DejaVu Sans font (`assets/DejaVuSans.ttf`, DejaVu/Bitstream Vera licence, free to
//! redistribute) is compiled into the binary and registered with plotters once, so text
//! renders identically on any machine. Plots are written atomically.

use crate::output::atomic::{naming_path, write_atomic};
use anyhow::bail;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
/// Family name the embedded font is registered under.
pub(crate) const FAMILY: &str = "sans-serif";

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
pub(crate) const PALETTE: [RGBColor; 10] = [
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
        // The planner's optimum (`plan --plot`), beside the shapers it beats.
        "optimum" => return Some(RGBColor(170, 0, 120)),
        _ => return None,
    };
    Some(PALETTE[index])
}

/// `c` at `opacity` over white, as an opaque colour (overlapping segments of one wide line
/// then do not darken where they meet).
fn blend_on_white(c: RGBColor, opacity: f64) -> RGBColor {
    let mix = |v: u8| (255.0 - opacity * (255.0 - f64::from(v))).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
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
    /// Markers, log axis, bands, reference lines and notes (none by default).
    pub decor: Decor,
}

/// What a line plot adds to its lines (all off by default).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Decor {
    /// Hollow markers of a different shape per series at (up to 40 of) each series' points, so
    /// that curves lying on top of each other stay visible.
    pub markers: bool,
    /// Logarithmic y axis (decades); non-positive values are left out of the lines.
    pub log_y: bool,
    /// Shaded x ranges with a label, e.g. the design band f ± Δ: (from, to, label).
    pub x_bands: Vec<(f64, f64, String)>,
    /// Dashed horizontal reference lines with a label, e.g. V_tol: (y, label).
    pub y_lines: Vec<(f64, String)>,
    /// Dashed vertical reference lines with a label, e.g. the design frequency: (x, label).
    pub x_lines: Vec<(f64, String)>,
    /// A warning drawn in red inside the plot (e.g. a model used outside its validity).
    pub note: Option<String>,
    /// Indices of series that are measurements, drawn as a wide light band so that a fit
    /// drawn over them (a normal line) leaves them visible on either side.
    pub measured: Vec<usize>,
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
    render_sized(plot, path, SIZE)
}

/// [`render_to_file`] on a canvas of `size` pixels.
pub fn render_sized(plot: &impl Drawable, path: &Path, size: (u32, u32)) -> anyhow::Result<()> {
    register_font();
    match Format::of(path)? {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                plot.draw(&root)?;
                root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
            }
            write_atomic(path, |w| Ok(w.write_all(svg.as_bytes())?))
        }
        Format::Png => {
            let png = antialiased_png(plot, size)?;
            write_atomic(path, |w| Ok(w.write_all(&png)?))
        }
    }
    .map_err(|e| naming_path(e, "writing plot", path))
}

/// Linear supersampling factor of PNG plots: drawn at 3× the size with every length scaled
/// (see [`px`]), then averaged over 3 × 3 pixel blocks. plotters' bitmap backend draws lines
/// and shapes without antialiasing; the average gives their edges 10 grey levels.
pub const SUPERSAMPLE: u32 = 3;

thread_local! {
    /// The drawing scale of the plot being drawn on this thread (1 for SVG).
    static SCALE: std::cell::Cell<u32> = const { std::cell::Cell::new(1) };
}

/// `length` (pixels of the final image) in pixels of the surface being drawn.
pub fn px(length: i32) -> i32 {
    length * SCALE.with(std::cell::Cell::get) as i32
}

/// [`px`] for unsigned lengths.
pub fn upx(length: u32) -> u32 {
    length * SCALE.with(std::cell::Cell::get)
}

/// Resets the thread's drawing scale when dropped (also on an error or a panic).
struct ScaleGuard;

impl Drop for ScaleGuard {
    fn drop(&mut self) {
        SCALE.with(|s| s.set(1));
    }
}

/// The PNG bytes of `plot`, drawn at [`SUPERSAMPLE`]× and box-filtered down to `size`.
fn antialiased_png(plot: &impl Drawable, size: (u32, u32)) -> anyhow::Result<Vec<u8>> {
    use image::ImageEncoder as _;
    let k = SUPERSAMPLE;
    let (w, h) = (size.0 * k, size.1 * k);
    let mut big = vec![255u8; (w * h * 3) as usize];
    {
        SCALE.with(|s| s.set(k));
        let _guard = ScaleGuard;
        let root = BitMapBackend::with_buffer(&mut big, (w, h)).into_drawing_area();
        plot.draw(&root)?;
        root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    // Average k × k blocks, one output row at a time (slices, not per-pixel indexing: this
    // runs unoptimised in debug builds, e.g. the golden test's `reproduce`).
    let (sw, k, row_len) = (size.0 as usize, k as usize, w as usize * 3);
    let blocks = (k * k) as u32;
    let mut small = vec![0u8; sw * size.1 as usize * 3];
    let mut sums = vec![0u32; sw * 3];
    for (band, out) in big
        .chunks_exact(row_len * k)
        .zip(small.chunks_exact_mut(sw * 3))
    {
        sums.fill(0);
        for row in band.chunks_exact(row_len) {
            for (block, sum) in row.chunks_exact(3 * k).zip(sums.chunks_exact_mut(3)) {
                for p in block.chunks_exact(3) {
                    sum[0] += u32::from(p[0]);
                    sum[1] += u32::from(p[1]);
                    sum[2] += u32::from(p[2]);
                }
            }
        }
        for (o, s) in out.iter_mut().zip(&sums) {
            *o = ((s + blocks / 2) / blocks) as u8;
        }
    }
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&small, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| anyhow::anyhow!("encoding PNG: {e}"))?;
    Ok(png)
}

/// Font sizes, px, a centred text tries: one line from `one_line.0` down to `one_line.1` in
/// steps of 2, then two lines (broken at the space nearest the middle) from `two_lines.0`
/// down to `two_lines.1`.
#[derive(Debug, Clone, Copy)]
struct TextSizes {
    one_line: (i32, i32),
    two_lines: (i32, i32),
}

/// Titles: 24 px down to 16 px on one line, 20 px down to 14 px on two.
const TITLE_SIZES: TextSizes = TextSizes {
    one_line: (24, 16),
    two_lines: (20, 14),
};

/// Notes under a title (a validity warning): 16 px down to 12 px on one line, 14 px down to
/// 10 px on two.
const NOTE_SIZES: TextSizes = TextSizes {
    one_line: (16, 12),
    two_lines: (14, 10),
};

/// The lines and font size (px of the final image) at which `text` fits `area`'s width less
/// 24 px, trying `sizes` in order; the smallest two-line size when nothing fits.
fn text_layout<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    sizes: TextSizes,
) -> (Vec<String>, i32) {
    let room = area.dim_in_pixel().0.saturating_sub(upx(24));
    let fits = |line: &str, size: i32| {
        area.estimate_text_size(line, &TextStyle::from((FAMILY, px(size)).into_font()))
            .is_ok_and(|(w, _)| w <= room)
    };
    let mut size = sizes.one_line.0;
    while size > sizes.one_line.1 && !fits(text, size) {
        size -= 2;
    }
    if fits(text, size) {
        return (vec![text.to_string()], size);
    }
    // Two lines, broken at the space nearest the middle.
    let middle = text.len() / 2;
    let lines = text
        .char_indices()
        .filter(|(_, c)| *c == ' ')
        .map(|(i, _)| i)
        .min_by_key(|i| i.abs_diff(middle))
        .map_or_else(
            || vec![text.to_string()],
            |at| vec![text[..at].to_string(), text[at + 1..].to_string()],
        );
    let mut size = sizes.two_lines.0;
    while size > sizes.two_lines.1 && !lines.iter().all(|l| fits(l, size)) {
        size -= 2;
    }
    (lines, size)
}

/// Draws `text` centred at the top of `area` in `colour`, laid out by [`text_layout`], `top`
/// px below the area's top; returns the area below it (`gap` px further down).
fn draw_centred<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    sizes: TextSizes,
    colour: RGBColor,
    (top, gap): (i32, i32),
) -> anyhow::Result<DrawingArea<DB, Shift>> {
    let (lines, size) = text_layout(area, text, sizes);
    let width = area.dim_in_pixel().0 as i32;
    let line_h = px(size) * 5 / 4;
    let style = TextStyle::from((FAMILY, px(size)).into_font())
        .color(&colour)
        .pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Top,
        ));
    for (i, line) in lines.iter().enumerate() {
        area.draw(&Text::new(
            line.clone(),
            (width / 2, px(top) + line_h * i as i32),
            style.clone(),
        ))
        .map_err(drawing_error::<DB::ErrorType>)?;
    }
    let used = px(top) + line_h * lines.len() as i32 + px(gap);
    Ok(area.split_vertically(used as u32).1)
}

/// Draws `title` centred at the top of `area`, shrinking the font (24 px down to 16 px) and
/// breaking it into two lines at a space if it does not fit the width; returns the area
/// below it.
pub fn draw_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> anyhow::Result<DrawingArea<DB, Shift>> {
    draw_centred(area, title, TITLE_SIZES, BLACK, (10, 4))
}

/// Draws `note` in red centred at the top of `area`, where no line or legend can hide it,
/// shrunk or broken in two like a title to fit the width; returns the area below it.
pub(crate) fn draw_note<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    note: &str,
) -> anyhow::Result<DrawingArea<DB, Shift>> {
    draw_centred(area, note, NOTE_SIZES, RGBColor(190, 0, 0), (0, 4))
}

/// Font size (px of the final image, 18 down to 12) at which the vertical `y_label`, centred
/// on the plot, fits the height of the chart's `area` (less 8 px): a label too long for a
/// short panel is shrunk rather than cut at the panel's edges.
pub(crate) fn axis_desc_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    y_label: &str,
) -> i32 {
    let room = area.dim_in_pixel().1.saturating_sub(upx(8));
    (12..=18)
        .rev()
        .find(|&size| {
            area.estimate_text_size(y_label, &TextStyle::from((FAMILY, px(size)).into_font()))
                .is_ok_and(|(w, _)| w <= room)
        })
        .unwrap_or(12)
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
        self.check(path)?;
        render_to_file(self, path)
    }

    /// Refuses infinite values and plots without a finite point (nothing is drawn).
    fn check(&self, path: &Path) -> anyhow::Result<()> {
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
        Ok(())
    }

    /// Axis ranges covering every finite point, padded by 5 %; a flat series gets ±1 (or
    /// ±10 %) so the axis is never empty.
    fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let xs = self.series.iter().flat_map(|s| s.x.iter().copied());
        let ys = self
            .series
            .iter()
            .flat_map(|s| s.y.iter().map(|&y| self.shown_y(y)))
            .chain(self.decor.y_lines.iter().map(|(y, _)| self.shown_y(*y)));
        (padded_range(xs), padded_range(ys))
    }
}

impl LinePlot {
    /// The colour of each series: its shaper's (see [`shaper_colour`]) when its label names
    /// one, else the next palette colour that no shaper of this plot uses.
    fn colours(&self) -> Vec<RGBColor> {
        let fixed: Vec<Option<RGBColor>> = self
            .series
            .iter()
            .map(|s| shaper_colour(&s.label))
            .collect();
        let taken: Vec<RGBColor> = fixed.iter().flatten().copied().collect();
        let mut free = PALETTE
            .iter()
            .copied()
            .filter(|c| !taken.contains(c))
            .cycle();
        fixed
            .into_iter()
            .map(|c| c.unwrap_or_else(|| free.next().unwrap_or(PALETTE[0])))
            .collect()
    }

    /// y as drawn: log10(y) on a log axis (NaN for y ≤ 0, a gap), else y.
    fn shown_y(&self, y: f64) -> f64 {
        if self.decor.log_y {
            if y > 0.0 { y.log10() } else { f64::NAN }
        } else {
            y
        }
    }
}

impl Drawable for LinePlot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let err = drawing_error::<DB::ErrorType>;
        root.fill(&WHITE).map_err(err)?;
        let (x_range, y_range) = self.ranges();
        let (x_span, y_span) = (x_range.end - x_range.start, y_range.end - y_range.start);
        let scale = SCALE.with(std::cell::Cell::get).max(1);
        let (w, h) = root.dim_in_pixel();
        let placement = self.legend_placement_on((w / scale, h / scale));
        let mut body = draw_title(root, &self.title)?;
        if let Some(note) = &self.decor.note {
            body = draw_note(&body, note)?;
        }
        // An outside legend gets a panel on the right; the chart takes the rest.
        let (chart_area, legend_area) = match placement {
            LegendPlacement::Outside => {
                let width = body.dim_in_pixel().0;
                let (a, b) = body.split_horizontally(width - upx(self.legend_width_px()));
                (a, Some(b))
            }
            LegendPlacement::Inside(_) => (body.clone(), None),
        };
        let desc_size = axis_desc_size(&chart_area, &self.y_label);
        let mut chart = ChartBuilder::on(&chart_area)
            .margin(px(16))
            .margin_top(px(4))
            .x_label_area_size(px(56))
            .y_label_area_size(px(84))
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(err)?;
        let log_y = self.decor.log_y;
        let y_tick = |v: &f64| {
            if log_y {
                tick_label(10f64.powf(*v), 10f64.powf(*v))
            } else {
                tick_label(*v, y_span)
            }
        };
        let x_tick = |v: &f64| tick_label(*v, x_span);
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick)
            .label_style((FAMILY, px(15)))
            .axis_desc_style((FAMILY, px(desc_size)))
            .light_line_style(RGBColor(238, 238, 238).stroke_width(upx(1)))
            .bold_line_style(RGBColor(220, 220, 220).stroke_width(upx(1)))
            .axis_style(RGBColor(60, 60, 60).stroke_width(upx(1)));
        if log_y {
            // One tick per decade (at most 12).
            let decades = ((y_range.end.floor() - y_range.start.ceil()) as usize + 1).clamp(2, 12);
            mesh.y_labels(decades);
        }
        mesh.draw().map_err(err)?;
        // Bands under the lines; bands and reference lines are legend entries (a label on the
        // plot would sit on a curve).
        let shade = RGBColor(255, 200, 120).mix(0.3);
        for (lo, hi, label) in &self.decor.x_bands {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*lo, y_range.start), (*hi, y_range.end)],
                    shade.filled(),
                )))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - px(6)), (x + px(24), y + px(6))], shade.filled())
                });
        }
        let grey = RGBColor(90, 90, 90);
        let dashed = |from: (f64, f64), to: (f64, f64)| {
            // 40 dashes along the line.
            (0..40).map(move |i| {
                let (a, b) = (f64::from(i) / 40.0, (f64::from(i) + 0.55) / 40.0);
                PathElement::new(
                    vec![
                        (from.0 + a * (to.0 - from.0), from.1 + a * (to.1 - from.1)),
                        (from.0 + b * (to.0 - from.0), from.1 + b * (to.1 - from.1)),
                    ],
                    grey.stroke_width(upx(2)),
                )
            })
        };
        let dash_legend = move |(x, y): (i32, i32)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (px(9), 0)], grey.stroke_width(upx(2)))
                + PathElement::new(vec![(px(15), 0), (px(24), 0)], grey.stroke_width(upx(2)))
        };
        for (y, label) in &self.decor.y_lines {
            let y = self.shown_y(*y);
            if !y.is_finite() {
                continue;
            }
            chart
                .draw_series(dashed((x_range.start, y), (x_range.end, y)))
                .map_err(err)?
                .label(label)
                .legend(dash_legend);
        }
        for (x, label) in &self.decor.x_lines {
            chart
                .draw_series(dashed((*x, y_range.start), (*x, y_range.end)))
                .map_err(err)?
                .label(label)
                .legend(dash_legend);
        }
        let colours = self.colours();
        for (k, s) in self.series.iter().enumerate() {
            let measured = self.decor.measured.contains(&k);
            // A measured series: 6 px wide at 45 % opacity, its legend sample too.
            let color = if measured {
                blend_on_white(colours[k], 0.45)
            } else {
                colours[k]
            };
            let style = ShapeStyle::from(&color).stroke_width(upx(if measured { 6 } else { 2 }));
            let ys: Vec<f64> = s.y.iter().map(|&y| self.shown_y(y)).collect();
            let mut first = true;
            let marker = self.decor.markers.then_some(k % 4);
            for run in finite_runs(&s.x, &ys) {
                if let Some(shape) = marker {
                    let every = run.len().div_ceil(40).max(1);
                    // Stagger the markers of successive series so equal curves show each one.
                    let offset = (k * every / 4) % every;
                    let size = px(5 + (k % 3) as i32);
                    let points: Vec<(f64, f64)> =
                        run.iter().skip(offset).step_by(every).copied().collect();
                    draw_markers(&mut chart, &points, shape, size, color).map_err(err)?;
                }
                let drawn = chart
                    .draw_series(LineSeries::new(run, style))
                    .map_err(err)?;
                if first && !s.label.is_empty() {
                    let outline =
                        marker.map_or_else(Vec::new, |shape| marker_outline(shape, px(5)));
                    drawn.label(&s.label).legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(
                                vec![(0, 0), (px(24), 0)],
                                color.stroke_width(upx(3)),
                            )
                            + PathElement::new(
                                outline
                                    .iter()
                                    .map(|&(a, b)| (a + px(12), b))
                                    .collect::<Vec<_>>(),
                                color.stroke_width(upx(2)),
                            )
                    });
                    first = false;
                }
            }
        }
        match (placement, legend_area) {
            (LegendPlacement::Inside(corner), _) if self.has_labels() => {
                chart
                    .configure_series_labels()
                    .label_font((FAMILY, px(15)))
                    .legend_area_size(px(30))
                    .margin(px(10))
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
                    let color = if self.decor.measured.contains(&k) {
                        blend_on_white(colours[k], 0.45)
                    } else {
                        colours[k]
                    };
                    let y = px(24 + 22 * row as i32);
                    panel
                        .draw(&PathElement::new(
                            vec![(px(4), y), (px(28), y)],
                            color.stroke_width(upx(3)),
                        ))
                        .map_err(err)?;
                    if self.decor.markers {
                        panel
                            .draw(&PathElement::new(
                                marker_outline(k % 4, px(5))
                                    .into_iter()
                                    .map(|(a, b)| (a + px(16), b + y))
                                    .collect::<Vec<_>>(),
                                color.stroke_width(upx(2)),
                            ))
                            .map_err(err)?;
                    }
                    panel
                        .draw(&Text::new(
                            s.label.clone(),
                            (px(36), y - px(8)),
                            (FAMILY, px(15)).into_font().color(&BLACK),
                        ))
                        .map_err(err)?;
                }
                let first_row = self.series.iter().filter(|s| !s.label.is_empty()).count();
                let decor_rows = self
                    .decor
                    .x_bands
                    .iter()
                    .map(|b| (true, b.2.clone()))
                    .chain(self.decor.y_lines.iter().map(|l| (false, l.1.clone())))
                    .chain(self.decor.x_lines.iter().map(|l| (false, l.1.clone())));
                for (row, (is_band, label)) in decor_rows.enumerate() {
                    let y = px(24 + 22 * (first_row + row) as i32);
                    if is_band {
                        panel
                            .draw(&Rectangle::new(
                                [(px(4), y - px(6)), (px(28), y + px(6))],
                                shade.filled(),
                            ))
                            .map_err(err)?;
                    } else {
                        panel.draw(&dash_legend((px(4), y))).map_err(err)?;
                    }
                    panel
                        .draw(&Text::new(
                            label,
                            (px(36), y - px(8)),
                            (FAMILY, px(15)).into_font().color(&BLACK),
                        ))
                        .map_err(err)?;
                }
            }
            _ => {}
        }
        Ok(())
    }
}

/// Outline of a hollow marker around (0, 0): 0 circle (a 16-gon), 1 triangle, 2 square,
/// 3 diamond; `size` px from the centre.
fn marker_outline(shape: usize, size: i32) -> Vec<(i32, i32)> {
    match shape {
        1 => vec![(0, -size), (size, size), (-size, size), (0, -size)],
        2 => vec![
            (-size, -size),
            (size, -size),
            (size, size),
            (-size, size),
            (-size, -size),
        ],
        3 => vec![(0, -size), (size, 0), (0, size), (-size, 0), (0, -size)],
        _ => (0..=16)
            .map(|i| {
                let a = f64::from(i) * std::f64::consts::TAU / 16.0;
                (
                    (f64::from(size) * a.cos()).round() as i32,
                    (f64::from(size) * a.sin()).round() as i32,
                )
            })
            .collect(),
    }
}

/// Draws hollow markers of `shape` at `points` (data coordinates).
fn draw_markers<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    points: &[(f64, f64)],
    shape: usize,
    size: i32,
    color: RGBColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = color.stroke_width(upx(2));
    let outline = marker_outline(shape, size);
    chart.draw_series(
        points
            .iter()
            .map(|&p| EmptyElement::at(p) + PathElement::new(outline.clone(), style)),
    )?;
    Ok(())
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
        self.legend_labels().next().is_some()
    }

    /// Every legend entry's text: the labelled series, then the bands and reference lines.
    fn legend_labels(&self) -> impl Iterator<Item = &str> {
        self.series
            .iter()
            .map(|s| s.label.as_str())
            .filter(|l| !l.is_empty())
            .chain(self.decor.x_bands.iter().map(|b| b.2.as_str()))
            .chain(self.decor.y_lines.iter().map(|l| l.1.as_str()))
            .chain(self.decor.x_lines.iter().map(|l| l.1.as_str()))
    }

    /// Width of the outside legend panel, px: the longest label plus the line sample.
    fn legend_width_px(&self) -> u32 {
        let longest = self
            .legend_labels()
            .map(|l| l.chars().count())
            .max()
            .unwrap_or(0);
        ((longest as f64 * 8.5 + 56.0) as u32).clamp(120, 360)
    }

    /// [`Self::legend_placement_on`] a figure of [`SIZE`].
    pub fn legend_placement(&self) -> LegendPlacement {
        self.legend_placement_on(SIZE)
    }

    /// The plotting area, px, of this plot drawn on a figure (or panel) of `figure` px: the
    /// figure less the axis-label areas, margins, title and note.
    fn plotting_area_px(&self, figure: (u32, u32)) -> (f64, f64) {
        let note = if self.decor.note.is_some() { 24.0 } else { 0.0 };
        (
            (f64::from(figure.0) - 84.0 - 32.0).max(100.0),
            (f64::from(figure.1) - 44.0 - note - 56.0 - 20.0).max(60.0),
        )
    }

    /// The corner whose legend-sized box covers the least of the drawn lines and reference
    /// lines (each segment sampled at up to 32 points in axis-fraction coordinates; ties go to
    /// the earlier corner in [`Corner`]'s order), or [`LegendPlacement::Outside`] when even
    /// that corner would hide more than 0.2 % of the samples. `figure` is the size, px, of the
    /// figure or panel the plot is drawn on: the legend's share of a short panel is larger.
    pub fn legend_placement_on(&self, figure: (u32, u32)) -> LegendPlacement {
        let (xr, yr) = self.ranges();
        let labelled = self.legend_labels().count();
        if labelled == 0 {
            // No legend to place: never give up plot width for it.
            return LegendPlacement::Inside(Corner::UpperRight);
        }
        // Legend box in axis fractions: its width (see legend_width_px) and 22 px per entry
        // plus padding, on the plotting area.
        let (area_w, area_h) = self.plotting_area_px(figure);
        let w = (f64::from(self.legend_width_px()) / area_w).min(1.0);
        let h = ((labelled as f64 * 22.0 + 16.0) / area_h).min(1.0);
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
        // The reference lines (V_tol, a design frequency) are data a legend must not hide.
        let reference_lines = self
            .decor
            .y_lines
            .iter()
            .map(|&(y, _)| vec![(xr.start, self.shown_y(y)), (xr.end, self.shown_y(y))])
            .chain(
                self.decor
                    .x_lines
                    .iter()
                    .map(|&(x, _)| vec![(x, yr.start), (x, yr.end)]),
            )
            .filter(|line| line.iter().all(|p| p.0.is_finite() && p.1.is_finite()))
            // A straight line across the plot weighs as much as a long curve: 2048 samples.
            .map(|line| (line, 2048));
        let lines = self
            .series
            .iter()
            .flat_map(|s| {
                let ys: Vec<f64> = s.y.iter().map(|&y| self.shown_y(y)).collect();
                finite_runs(&s.x, &ys)
            })
            // Up to 32 samples per segment on short runs, fewer on long ones (≥ 1).
            .map(|run| {
                let per = (2048 / run.len()).clamp(1, 32);
                (run, per)
            })
            .chain(reference_lines);
        for (run, per) in lines {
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
            decor: Decor::default(),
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
            decor: Decor::default(),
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

    /// A legend must not hide a reference line (V_tol across the bottom of a sensitivity
    /// plot, as `shaper --sensitivity --plot` had it), and a short panel (the plan figure's)
    /// gives the legend a larger share of its height than a full figure does.
    #[test]
    fn legend_avoids_reference_lines_and_fits_short_panels() {
        // Three sensitivity curves of 401 points, a V and two parabolas, as `shaper zv zvd ei
        // --sensitivity` draws them: only the lower corners are free of them...
        let curve = |label: &str, v: fn(f64) -> f64| {
            let points: Vec<(f64, f64)> = (0..=400)
                .map(|i| {
                    let x = f64::from(i) / 400.0;
                    (x, v(x))
                })
                .collect();
            line(label, &points)
        };
        let curves = || {
            vec![
                curve("zv (0.475 Hz)", |x| 1.4 * (x - 0.5).abs()),
                curve("zvd (0.475 Hz)", |x| 2.0 * (x - 0.5).powi(2)),
                curve("ei (0.475 Hz)", |x| 1.9 * (x - 0.5).powi(2)),
            ]
        };
        let bare = plot_of(curves());
        assert!(matches!(
            bare.legend_placement(),
            LegendPlacement::Inside(Corner::LowerRight | Corner::LowerLeft)
        ));
        // ... until the dashed V_tol line runs through them.
        let mut with_tolerance = plot_of(curves());
        with_tolerance.decor.y_lines = vec![(0.05, "V_tol = 0.05".into())];
        let placement = with_tolerance.legend_placement();
        assert!(
            !matches!(
                placement,
                LegendPlacement::Inside(Corner::LowerRight | Corner::LowerLeft)
            ),
            "legend over V_tol: {placement:?}"
        );
        // A line at 75 % of the height: clear of a three-entry legend in the top corners of a
        // 1000 × 640 figure (legend ≈ 16 % of the plot height), covered by it on a 1000 × 352
        // panel (≈ 35 %).
        let three = plot_of(vec![
            line("low", &[(0.0, 0.0), (1.0, 0.0)]),
            line("mid", &[(0.0, 0.775), (1.0, 0.775)]),
            line("top", &[(0.5, 1.0)]),
        ]);
        assert_eq!(
            three.legend_placement_on(SIZE),
            LegendPlacement::Inside(Corner::UpperRight)
        );
        assert_eq!(
            three.legend_placement_on((1000, 352)),
            LegendPlacement::Outside
        );
    }

    /// No clipped titles or notes (issue 14: fig22, the `cable static` and `cable study`
    /// plots): every line of a laid-out title or note is narrower than the figure less its
    /// margins, on a full figure, a stacked panel's width and a narrow one, for texts as long
    /// as the longest the tool writes and longer; the PNG's 3× canvas lays out the same.
    #[test]
    fn titles_and_notes_fit_the_figure_width() {
        register_font();
        let long_study = "aster570: crossing at 0.43 m/s, span 137.1 m (lumped mass: 200 \
                          segments), two spring-mass as published and corrected against it";
        let too_long_for_one_line = "Two spring-mass as published and corrected against the \
             lumped-mass reference cable at 0.3, 0.38 and 0.43 m/s on the Table 1 rod, the \
             Aster 570 and the Drake conductors";
        let texts = [
            "fig22: two spring-mass frequency ω(x)/2π, Table 1 (137 m, 2.5 m sag)",
            "Static deflection under 90 kg moving along the span (137 m, sag 2.5 m)",
            "fig29: Two spring-mass vs beam, Table 4 (131 m), 0.43 m/s — corrected beam",
            "Outside the beam model's validity: it deflects 50.26 m, 38 % of the span \
             (small-deflection theory: ≤ 2 %)",
            long_study,
        ];
        let layout = |size: (u32, u32), scale: u32, text: &str, sizes: TextSizes| {
            let mut svg = String::new();
            let root = SVGBackend::with_string(&mut svg, (size.0 * scale, size.1 * scale))
                .into_drawing_area();
            SCALE.with(|s| s.set(scale));
            let _guard = ScaleGuard;
            let (lines, font) = text_layout(&root, text, sizes);
            let widths: Vec<u32> = lines
                .iter()
                .map(|l| {
                    root.estimate_text_size(l, &TextStyle::from((FAMILY, px(font)).into_font()))
                        .unwrap()
                        .0
                })
                .collect();
            (lines, font, widths)
        };
        for size in [(1000, 640), (1000, 352), (700, 400)] {
            for text in texts {
                for sizes in [TITLE_SIZES, NOTE_SIZES] {
                    let (lines, font, widths) = layout(size, 1, text, sizes);
                    assert!(lines.len() <= 2 && font >= sizes.two_lines.1, "{text}");
                    for (line, w) in lines.iter().zip(&widths) {
                        assert!(w + 24 <= size.0, "{w} px of {}: {line:?}", size.0);
                    }
                    // The same lines and font size on the 3× canvas a PNG is drawn on.
                    let (big_lines, big_font, _) = layout(size, SUPERSAMPLE, text, sizes);
                    assert_eq!((big_lines, big_font), (lines, font), "{text} at 3×");
                }
            }
        }
        // A 170-character title does not fit a 1000 px figure on one line at 16 px: it is
        // broken in two, each line within the width.
        let (lines, _, widths) = layout((1000, 640), 1, too_long_for_one_line, TITLE_SIZES);
        assert_eq!(lines.len(), 2);
        assert!(widths.iter().all(|w| w + 24 <= 1000), "{widths:?}");
    }

    /// A measured series (identify's record under its fit) is drawn as a wide light band, so
    /// the fit over it leaves it visible; the other series keep the normal line.
    #[test]
    fn measured_series_are_wide_light_bands() {
        let mut plot = sample();
        plot.decor.measured = vec![0];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fit.svg");
        plot.render(&path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        // Tableau blue (31, 119, 180) at 45 % over white: 255 − 0.45 (255 − v).
        let band = blend_on_white(PALETTE[0], 0.45);
        assert_eq!(band, RGBColor(154, 194, 221));
        let stroke = |colour: RGBColor, width: u32| {
            format!(
                "stroke=\"#{:02X}{:02X}{:02X}\" stroke-width=\"{width}\"",
                colour.0, colour.1, colour.2
            )
        };
        assert!(svg.contains(&stroke(band, 6)), "no light band");
        assert!(
            svg.contains(&stroke(PALETTE[1], 2)),
            "the second series is a normal line"
        );
        assert!(
            !svg.contains(&stroke(PALETTE[0], 2)),
            "the measured series drawn as a line"
        );
    }

    /// A y label too long for a short panel is shrunk to fit the panel's height; one that
    /// fits keeps 18 px.
    #[test]
    fn long_y_labels_shrink_to_the_panel_height() {
        register_font();
        let label = "deflection under the load, down (m)";
        let mut svg = String::new();
        let full = SVGBackend::with_string(&mut svg, (1000, 640)).into_drawing_area();
        assert_eq!(axis_desc_size(&full, label), 18);
        // A 240 px chart area (a short stacked panel less its title).
        let mut svg = String::new();
        let panel = SVGBackend::with_string(&mut svg, (1000, 240)).into_drawing_area();
        let size = axis_desc_size(&panel, label);
        assert!((12..18).contains(&size), "{size}");
        let (w, _) = panel
            .estimate_text_size(label, &TextStyle::from((FAMILY, size).into_font()))
            .unwrap();
        assert!(w + 8 <= 240, "{w} px on a 240 px panel");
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
    /// The colour scale's ends (z units); `None`: the finite extent of `z`. Panels that are
    /// compared share one.
    pub z_limits: Option<(f64, f64)>,
    /// A warning drawn in red under the title (e.g. a comparison against a model used outside
    /// its validity), as [`Decor::note`] on a line plot.
    pub note: Option<String>,
}

/// Line plots stacked in one figure, each panel [`SIZE`]'s width and 55 % of its height.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePanels {
    /// The panels, top to bottom.
    pub panels: Vec<LinePlot>,
}

impl LinePanels {
    /// Renders every panel into `path` (`.svg` or `.png`), atomically.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        for p in &self.panels {
            p.check(path)?;
        }
        let rows = self.panels.len().max(1) as u32;
        render_sized(self, path, (SIZE.0, SIZE.1 * 11 / 20 * rows))
    }
}

impl Drawable for LinePanels {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let areas = root.split_evenly((self.panels.len().max(1), 1));
        for (panel, area) in self.panels.iter().zip(&areas) {
            panel.draw(area)?;
        }
        Ok(())
    }
}

/// Heatmaps side by side in one figure (two per row).
#[derive(Debug, Clone, PartialEq)]
pub struct HeatmapPanels {
    /// The panels, each with its own title.
    pub panels: Vec<Heatmap>,
}

impl HeatmapPanels {
    /// Renders every panel into `path` (`.svg` or `.png`), atomically. Each panel keeps its
    /// own colour bar (set [`Heatmap::z_limits`] to share one): a shaped residual thousands
    /// of times smaller than the unshaped one would be a single colour on a shared scale.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        let columns = self.panels.len().clamp(1, 2) as u32;
        let rows = self.panels.len().div_ceil(2).max(1) as u32;
        render_sized(self, path, (SIZE.0 * columns, SIZE.1 * rows))
    }
}

impl Drawable for HeatmapPanels {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let columns = self.panels.len().clamp(1, 2);
        let rows = self.panels.len().div_ceil(2).max(1);
        let areas = root.split_evenly((rows, columns));
        root.fill(&WHITE).map_err(drawing_error::<DB::ErrorType>)?;
        for (panel, area) in self.panels.iter().zip(&areas) {
            panel.draw(area)?;
        }
        Ok(())
    }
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

/// Cell (from, to) for each grid value of `v`: the cells tile the axis, each inner boundary
/// halfway between two neighbouring samples and the outer cells as wide on the outside as on
/// the inside. On a regular grid every cell is centred on its sample; on an irregular one a
/// point is coloured by its nearest sample (no white gaps, which would read as missing data),
/// and the samples themselves are marked (see [`Heatmap::irregular`]).
fn cells(v: &[f64]) -> Vec<(f64, f64)> {
    match v.len() {
        0 => vec![(0.0, 1.0)],
        1 => vec![(v[0] - 0.5, v[0] + 0.5)],
        n => {
            let mid: Vec<f64> = v.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
            (0..n)
                .map(|i| {
                    let from = if i > 0 {
                        mid[i - 1]
                    } else {
                        v[0] - (mid[0] - v[0])
                    };
                    let to = if i + 1 < n {
                        mid[i]
                    } else {
                        v[n - 1] + (v[n - 1] - mid[n - 2])
                    };
                    (from, to)
                })
                .collect()
        }
    }
}

/// Most samples along a heat-map axis that are each given a tick (a coarse grid such as
/// fig30's five spans): the ticks then sit at the cell centres, not at round values between
/// them.
const MAX_SAMPLE_TICKS: usize = 12;

/// A linear f64 axis with ticks at given values (plotters' `WithKeyPoints` over f64 has no
/// label formatter, so `configure_mesh` refuses it).
struct TickedAxis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl TickedAxis {
    fn new(range: std::ops::Range<f64>, ticks: Vec<f64>) -> Self {
        Self {
            linear: range.into(),
            ticks,
        }
    }
}

impl plotters::coord::ranged1d::Ranged for TickedAxis {
    type ValueType = f64;
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // Ticks only; the heat map draws no light mesh lines.
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }
}

/// Tick positions of a heat-map axis over `lo`..`hi` with grid values `samples`: the samples
/// themselves on a coarse grid (at most [`MAX_SAMPLE_TICKS`]), else about eight round values
/// (steps of 1, 2, 2.5 or 5 × 10ᵏ).
fn heatmap_ticks(samples: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    if (1..=MAX_SAMPLE_TICKS).contains(&samples.len()) {
        return samples.to_vec();
    }
    let raw = (hi - lo) / 8.0;
    if !(raw.is_finite() && raw > 0.0) {
        return vec![lo, hi];
    }
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * magnitude);
    let (first, last) = ((lo / step).ceil() as i64, (hi / step).floor() as i64);
    (first..=last).map(|k| k as f64 * step).collect()
}

impl Heatmap {
    /// Renders the heatmap to `path` (`.svg` or `.png`), atomically.
    pub fn render(&self, path: &Path) -> anyhow::Result<()> {
        render_to_file(self, path)
    }
}

impl Heatmap {
    /// True when the grid's spacing varies along x or y by more than 1 % of its mean (then
    /// the cells are not all the same size and the sampled points are marked).
    fn irregular(&self) -> bool {
        let uneven = |v: &[f64]| {
            if v.len() < 3 {
                return false;
            }
            let steps: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
            let mean = steps.iter().sum::<f64>() / steps.len() as f64;
            steps.iter().any(|d| (d - mean).abs() > 0.01 * mean.abs())
        };
        uneven(&self.x) || uneven(&self.y)
    }
}

impl Drawable for Heatmap {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let err = drawing_error::<DB::ErrorType>;
        root.fill(&WHITE).map_err(err)?;
        let mut body = draw_title(root, &self.title)?;
        if let Some(note) = &self.note {
            body = draw_note(&body, note)?;
        }
        let width = body.dim_in_pixel().0;
        let (main, bar) = body.split_horizontally(width - upx(150));
        let desc_size = axis_desc_size(&main, &self.y_label);
        // The cells tile the grid (see `cells`); the axes end at the outer cells' edges.
        let xc = cells(&self.x);
        let yc = cells(&self.y);
        let (x0, x1) = (xc[0].0, xc[xc.len() - 1].1);
        let (y0, y1) = (yc[0].0, yc[yc.len() - 1].1);
        let z_range = padded_range(self.z.iter().flatten().copied());
        let (z_lo, z_hi) = if let Some(limits) = self.z_limits {
            limits
        } else {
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
        let (x_span, y_span) = (x1 - x0, y1 - y0);
        let mut chart = ChartBuilder::on(&main)
            .margin(px(16))
            .margin_top(px(4))
            .x_label_area_size(px(56))
            .y_label_area_size(px(84))
            .build_cartesian_2d(
                TickedAxis::new(x0..x1, heatmap_ticks(&self.x, x0, x1)),
                TickedAxis::new(y0..y1, heatmap_ticks(&self.y, y0, y1)),
            )
            .map_err(err)?;
        let (x_tick, y_tick) = (
            |v: &f64| tick_label(*v, x_span),
            |v: &f64| tick_label(*v, y_span),
        );
        chart
            .configure_mesh()
            .disable_mesh()
            .axis_style(RGBColor(60, 60, 60).stroke_width(upx(1)))
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick)
            .label_style((FAMILY, px(15)))
            .axis_desc_style((FAMILY, px(desc_size)))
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
                    [(xc[i].0, yc[j].0), (xc[i].1, yc[j].1)],
                    viridis(unit(v)).filled(),
                )
            }))
            .map_err(err)?;
        if self.irregular() {
            // The sampled points, where cells of different sizes would hide the grid.
            let size = px(3);
            chart
                .draw_series(self.y.iter().flat_map(|&y| {
                    self.x.iter().map(move |&x| {
                        EmptyElement::at((x, y))
                            + Circle::new((0, 0), size, WHITE.mix(0.9).filled())
                            + Circle::new((0, 0), size, BLACK.mix(0.7).stroke_width(upx(1)))
                    })
                }))
                .map_err(err)?;
        }
        // Colour bar: 100 bands over [z_lo, z_hi], labelled with the z unit.
        let mut colorbar = ChartBuilder::on(&bar)
            .margin_top(px(40))
            .margin_bottom(px(72))
            .margin_right(px(8))
            .y_label_area_size(px(70))
            .build_cartesian_2d(0.0..1.0, z_lo..z_hi)
            .map_err(err)?;
        let z_tick = |v: &f64| tick_label(*v, z_hi - z_lo);
        colorbar
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.z_label)
            .y_label_formatter(&z_tick)
            .label_style((FAMILY, px(13)))
            .axis_desc_style((FAMILY, px(15)))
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
            z_limits: None,
            note: Some("a note under the title".into()),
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
        for label in [
            "distance (m)",
            "speed (m/s)",
            "residual (deg)",
            "a note under the title",
        ] {
            assert!(text.contains(label), "missing {label}");
        }
        map.render(&dir.path().join("h.png")).unwrap();
    }

    /// The cells tile the axis (no gaps, no overlaps), each sample lies inside its own cell,
    /// and a regular grid's cells are centred on their samples.
    #[test]
    fn cells_tile_and_hold_their_samples() {
        // fig30's irregular spans (m) and speeds (m/s).
        for grid in [
            vec![131.0, 200.0, 300.0, 400.0, 472.0],
            vec![0.3, 0.34, 0.38, 0.43],
            vec![2.0, 2.5, 3.0, 3.5],
        ] {
            let c = cells(&grid);
            assert_eq!(c.len(), grid.len());
            for pair in c.windows(2) {
                assert_eq!(pair[0].1, pair[1].0, "gap or overlap in {grid:?}");
            }
            for (v, (from, to)) in grid.iter().zip(&c) {
                assert!(from < v && v < to, "{v} outside its cell ({from}, {to})");
            }
        }
        // Regular: centred, width 0.5 (exact in binary).
        for ((from, to), v) in cells(&[2.0, 2.5, 3.0, 3.5])
            .iter()
            .zip([2.0, 2.5, 3.0, 3.5])
        {
            assert_eq!((*from, *to), (v - 0.25, v + 0.25));
        }
        // Irregular: the boundary between 0.38 and 0.43 is their midpoint 0.405, and the outer
        // cells extend as far outside as inside (0.3 ± 0.02, 0.43 ± 0.025).
        let c = cells(&[0.3, 0.34, 0.38, 0.43]);
        assert!((c[2].1 - 0.405).abs() < 1e-12);
        assert!((c[0].0 - 0.28).abs() < 1e-12 && (c[3].1 - 0.455).abs() < 1e-12);
    }

    /// A coarse grid's ticks are its samples (cell centres); a dense one's are round values
    /// inside the axis.
    #[test]
    fn heatmap_ticks_mark_coarse_samples_and_round_dense_axes() {
        let spans = [131.0, 200.0, 300.0, 400.0, 472.0];
        assert_eq!(heatmap_ticks(&spans, 96.5, 507.5), spans.to_vec());
        // fig65's 31 speeds 0.3 … 0.6 m/s, cells ± 0.005: steps of 0.05 from 0.3 to 0.6.
        let speeds: Vec<f64> = (0..31).map(|i| 0.3 + 0.01 * f64::from(i)).collect();
        let ticks = heatmap_ticks(&speeds, 0.295, 0.605);
        assert_eq!(ticks.len(), 7, "{ticks:?}");
        for (t, want) in ticks.iter().zip([0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6]) {
            assert!((t - want).abs() < 1e-12, "{ticks:?}");
        }
        assert!(ticks.iter().all(|t| (0.295..=0.605).contains(t)));
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }
}
