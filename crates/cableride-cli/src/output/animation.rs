//! The ride as an animation: one self-contained HTML page (inline SVG, CSS and script, no
//! network) or an animated SVG (SMIL), both drawn from a [`RideResult`]'s time series.
//!
//! Layout, top to bottom: a close-up of each run (unshaped and shaped side by side), drawn to
//! scale from the robot parameters — pivot P on the cable, the upper link l_up to the pulley
//! units' mass m_t, the lower frame l_low down to the counterweight rail and the counterweight
//! m_act at l_act behind it — following the pivot along the cable (the catenary drawn at the same
//! scale, so its local slope shows); an overview of the whole cable with each run's position;
//! and θ(t) of every run with a time cursor. The page has play/pause, a scrubber, honours a
//! `#t=SECONDS` fragment (it opens paused there) and exposes its state as `window.cableride`
//! (`time_s`, `theta_deg_unshaped`, `theta_deg_shaped`, `duration_s`, `seek(t)`) and on the
//! root element (`data-cableride-status` = `ready` once its script ran to the end, `error: …`
//! if any script error occurred; `data-time-s`, `data-theta-deg-<run>`).
//!
//! The pulley is drawn at a nominal radius (it is not a model parameter; the caption says so).

use crate::output::atomic::{naming_path, write_atomic};
use crate::output::plot::{css_colour, shaper_colour};
use anyhow::bail;
use cableride::robot::{Direction, PathModel, RobotParameters};
use cableride::scenario::{ResolvedScenario, RideResult};
use std::fmt::Write as _;
use std::path::Path;

/// Frame interval of the animation, s (25 frames per second).
pub const FRAME_INTERVAL_S: f64 = 0.04;
/// Radius the pulley is drawn with, m (nominal: not a model parameter).
const PULLEY_RADIUS_M: f64 = 0.05;
/// Canvas size, px.
const WIDTH: f64 = 1000.0;
const HEIGHT: f64 = 700.0;

/// Checks `path`'s extension: `Ok(true)` for `.html`/`.htm`, `Ok(false)` for `.svg`, else an
/// error naming the flag and the path.
pub fn check_extension(path: &Path) -> anyhow::Result<bool> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("html" | "htm") => Ok(true),
        Some("svg") => Ok(false),
        _ => bail!(
            "--animate = {}: the animation file must end in .html or .svg",
            path.display()
        ),
    }
}

/// Where things go on the canvas (shared by the SVG and the page's script).
struct Layout {
    panel_w: f64,
    panel_h: f64,
    /// Close-up scale, px per m.
    scale: f64,
    /// Pivot position inside a close-up panel, px.
    cx: f64,
    cy: f64,
    /// Side of the counterweight's square, px.
    weight_w: f64,
    /// Overview: canvas x of the cable's leftmost point, its x (m), canvas y of its top, its
    /// top y (m), px per m.
    overview: (f64, f64, f64, f64, f64),
    /// Trace: canvas x of t = 0 and width for the whole duration, px.
    trace_x0: f64,
    trace_w: f64,
}

/// Gap between panels, px.
const GAP: f64 = 10.0;

/// One run resampled on the animation's frame grid.
#[derive(Debug, Clone, PartialEq)]
pub struct AnimatedRun {
    /// Key of the run in `window.cableride` and the data attributes: `unshaped` or `shaped`.
    pub key: String,
    /// Caption, e.g. `ZV-shaped`.
    pub label: String,
    /// CSS colour (the shaper's colour in every figure).
    pub colour: String,
    /// θ at each frame, deg.
    pub theta_deg: Vec<f64>,
    /// Pivot position at each frame, cable coordinates (x from the left support, y up), m.
    pub pivot: Vec<[f64; 2]>,
    /// Counterweight offset l_act at each frame, m.
    pub l_act: Vec<f64>,
    /// Frames up to this index carry the run's samples; later ones hold its last state (a
    /// shorter run has ended), and its θ trace stops there.
    pub last_frame: usize,
}

/// Everything the page draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// Title line.
    pub title: String,
    /// The robot (its link lengths set the drawing's geometry).
    pub robot: RobotParameters,
    /// True when the ride travels toward the left support (the robot's forward is −x).
    pub mirrored: bool,
    /// The cable as a polyline, cable coordinates, m.
    pub cable: Vec<[f64; 2]>,
    /// Number of frames (every run has this many), at [`FRAME_INTERVAL_S`].
    pub frames: usize,
    /// The runs, unshaped first.
    pub runs: Vec<AnimatedRun>,
}

/// Linear interpolation of `values` (sampled at increasing `time`) at `t`, held constant
/// outside the samples.
fn interpolate(time: &[f64], values: &[f64], t: f64) -> f64 {
    let k = time.partition_point(|&x| x <= t);
    if k == 0 {
        return values[0];
    }
    if k >= time.len() {
        return values[values.len() - 1];
    }
    let (t0, t1) = (time[k - 1], time[k]);
    let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    values[k - 1] + w * (values[k] - values[k - 1])
}

impl Animation {
    /// The animation of `result`'s runs on `resolved`'s cable. Fails when a run has no time
    /// series (the linear solver records none) or the series hold non-finite values.
    ///
    /// # Panics
    /// Never: every run's series is checked before it is resampled.
    pub fn of_ride(resolved: &ResolvedScenario, result: &RideResult) -> anyhow::Result<Self> {
        let path = &resolved.path;
        let mut end = 0.0_f64;
        for run in &result.runs {
            let run_name = if run.shaper.is_none() {
                "unshaped"
            } else {
                run.shaper_name()
            };
            let Some(ts) = &run.series else {
                bail!(
                    "--animate: the {run_name} run has no time series (solver.method = \"linear\" \
                     records nothing); use the nonlinear solver"
                );
            };
            if ts.time.is_empty() {
                bail!("--animate: the {run_name} run recorded no samples");
            }
            for (name, column) in [
                ("theta", &ts.theta),
                ("travel position", &ts.travel_position),
                ("l_act", &ts.l_act),
            ] {
                if let Some(v) = column.iter().find(|v| !v.is_finite()) {
                    bail!("--animate: the {run_name} run's {name} is {v}; nothing written");
                }
            }
            end = end.max(ts.time[ts.time.len() - 1]);
        }
        if result.runs.is_empty() {
            bail!("--animate: the scenario has no run to animate");
        }
        let frames = (end / FRAME_INTERVAL_S).ceil() as usize + 1;
        let grid: Vec<f64> = (0..frames).map(|k| k as f64 * FRAME_INTERVAL_S).collect();
        let runs = result
            .runs
            .iter()
            .map(|run| {
                let ts = run.series.as_ref().expect("checked above");
                let at = |column: &[f64]| -> Vec<f64> {
                    grid.iter()
                        .map(|&t| interpolate(&ts.time, column, t))
                        .collect()
                };
                let label = if run.shaper.is_none() {
                    "unshaped".to_string()
                } else {
                    format!("{}-shaped", run.shaper_name().to_uppercase())
                };
                let colour = css_colour(
                    shaper_colour(run.shaper_name()).unwrap_or(plotters::style::RGBColor(0, 0, 0)),
                );
                AnimatedRun {
                    key: if run.shaper.is_none() {
                        "unshaped".into()
                    } else {
                        "shaped".into()
                    },
                    label,
                    colour,
                    theta_deg: at(&ts.theta).into_iter().map(f64::to_degrees).collect(),
                    pivot: at(&ts.travel_position)
                        .into_iter()
                        .map(|s| {
                            let p = path.world_point(s);
                            [p.x, p.y]
                        })
                        .collect(),
                    l_act: at(&ts.l_act),
                    last_frame: grid
                        .partition_point(|&t| t <= ts.time[ts.time.len() - 1])
                        .saturating_sub(1),
                }
            })
            .collect();
        // The cable every 0.25 m of arc (at most 4000 points), both ends included.
        let length = path.model().length();
        let pieces = ((length / 0.25).ceil() as usize).clamp(16, 4000);
        let cable = (0..=pieces)
            .map(|k| {
                let sigma = length * k as f64 / pieces as f64;
                match path.model() {
                    PathModel::Catenary(c) => {
                        let q = c.point_at_arc_length(sigma);
                        [q.x, q.y]
                    }
                    PathModel::Straight(s) => {
                        use cableride::robot::Path as _;
                        let q = s.point_at(sigma);
                        [q.x, q.y]
                    }
                    // The pivot's path (the locus of the loaded point), not the cable's
                    // kinked shape at one instant: that would be a curve per frame.
                    PathModel::Loaded(p) => {
                        use cableride::robot::Path as _;
                        let q = p.point_at(sigma);
                        [q.x, q.y]
                    }
                }
            })
            .collect();
        let sc = &resolved.filled.command;
        Ok(Self {
            title: format!(
                "Expliner ride: {} m at {} m/s, {} m/s² (f = {:.3} Hz)",
                sc.distance, sc.max_velocity, sc.max_acceleration, result.natural_frequency_hz
            ),
            robot: resolved.robot,
            mirrored: path.direction() == Direction::Backward,
            cable,
            frames,
            runs,
        })
    }

    /// Duration of the animation, s.
    pub fn duration_s(&self) -> f64 {
        (self.frames - 1) as f64 * FRAME_INTERVAL_S
    }

    /// Writes the animation to `path`: `.html` the interactive page, `.svg` the SMIL SVG;
    /// atomically.
    pub fn write(&self, path: &Path) -> anyhow::Result<()> {
        let text = if check_extension(path)? {
            self.html()
        } else {
            self.svg(true)
        };
        write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))
            .map_err(|e| naming_path(e, "writing animation", path))
    }

    /// Largest reach of the drawn robot from the pivot, m.
    fn reach_m(&self) -> f64 {
        let l_act = self
            .runs
            .iter()
            .flat_map(|r| r.l_act.iter().copied())
            .fold(self.robot.l_act, f64::max);
        self.robot
            .l_up
            .max(self.robot.l_low.hypot(l_act))
            .max(PULLEY_RADIUS_M * 2.0)
    }

    fn layout(&self) -> Layout {
        let n = self.runs.len().max(1);
        let panel_w = (WIDTH - GAP * (n as f64 + 1.0)) / n as f64;
        let panel_h = 300.0;
        let scale = 0.40 * panel_h / self.reach_m();
        let r = &self.robot;
        let weight_w = mass_radius_px(scale, r.m_act, r.m_act.max(r.m_t)) * 2.0;
        let (ox, oy, ow, oh) = (GAP, 352.0, WIDTH - 2.0 * GAP, 110.0);
        let (mut xlo, mut xhi, mut ylo, mut yhi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for p in &self.cable {
            xlo = xlo.min(p[0]);
            xhi = xhi.max(p[0]);
            ylo = ylo.min(p[1]);
            yhi = yhi.max(p[1]);
        }
        let overview_scale =
            ((ow - 40.0) / (xhi - xlo).max(1e-9)).min((oh - 46.0) / (yhi - ylo).max(1e-9));
        Layout {
            panel_w,
            panel_h,
            scale,
            cx: panel_w / 2.0,
            cy: 0.40 * panel_h,
            weight_w,
            overview: (ox + 20.0, xlo, oy + 30.0, yhi, overview_scale),
            trace_x0: GAP + 60.0,
            trace_w: WIDTH - 2.0 * GAP - 80.0,
        }
    }

    /// The SVG (with SMIL animation elements when `animated`, else the first frame, for the
    /// page's script to move).
    #[allow(clippy::too_many_lines)]
    pub fn svg(&self, animated: bool) -> String {
        let dur = format!("{}s", num(self.duration_s().max(FRAME_INTERVAL_S)));
        let anim = |attr: &str, values: String| -> String {
            if animated {
                format!(
                    "<animate attributeName=\"{attr}\" dur=\"{dur}\" repeatCount=\"indefinite\" \
                     calcMode=\"linear\" values=\"{values}\"/>"
                )
            } else {
                String::new()
            }
        };
        let anim_transform = |kind: &str, values: String| -> String {
            if animated {
                format!(
                    "<animateTransform attributeName=\"transform\" type=\"{kind}\" dur=\"{dur}\" \
                     repeatCount=\"indefinite\" calcMode=\"linear\" values=\"{values}\"/>"
                )
            } else {
                String::new()
            }
        };
        let join = |v: &mut dyn Iterator<Item = String>| v.collect::<Vec<_>>().join(";");
        let mut s = String::new();
        let _ = writeln!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"cableride-svg\" width=\"{WIDTH}\" \
             height=\"{HEIGHT}\" viewBox=\"0 0 {WIDTH} {HEIGHT}\" font-family=\"DejaVu Sans, \
             Arial, sans-serif\">\n<rect width=\"{WIDTH}\" height=\"{HEIGHT}\" fill=\"white\"/>\n\
             <text x=\"{}\" y=\"26\" font-size=\"18\" text-anchor=\"middle\">{}</text>",
            WIDTH / 2.0,
            escape(&self.title)
        );
        // Close-ups.
        let layout = self.layout();
        let gap = GAP;
        let (panel_w, panel_h, scale, cx, cy) = (
            layout.panel_w,
            layout.panel_h,
            layout.scale,
            layout.cx,
            layout.cy,
        );
        let mirror = if self.mirrored { -1.0 } else { 1.0 };
        let cable_points = self
            .cable
            .iter()
            .map(|p| format!("{},{}", num(p[0] * scale), num(-p[1] * scale)))
            .collect::<Vec<_>>()
            .join(" ");
        let r = &self.robot;
        let mass_radius = |m: f64| mass_radius_px(scale, m, r.m_act.max(r.m_t));
        for (k, run) in self.runs.iter().enumerate() {
            let x0 = gap + k as f64 * (panel_w + gap);
            let y0 = 40.0;
            let translate =
                |p: &[f64; 2]| format!("{},{}", num(cx - p[0] * scale), num(cy + p[1] * scale));
            let _ = writeln!(
                s,
                "<svg x=\"{x0}\" y=\"{y0}\" width=\"{panel_w}\" height=\"{panel_h}\" \
                 viewBox=\"0 0 {panel_w} {panel_h}\" overflow=\"hidden\">\n\
                 <rect width=\"{panel_w}\" height=\"{panel_h}\" fill=\"#f7f9fc\" stroke=\"#999\"/>\n\
                 <line x1=\"{cx}\" y1=\"{}\" x2=\"{cx}\" y2=\"{panel_h}\" stroke=\"#bbb\" \
                 stroke-dasharray=\"4 4\"/>\n\
                 <g id=\"cable-{key}\" transform=\"translate({})\">{}\
                 <polyline points=\"{cable_points}\" fill=\"none\" stroke=\"#333\" \
                 stroke-width=\"2\"/></g>\n\
                 <g transform=\"translate({cx},{cy}) scale({mirror},1)\">\
                 <g id=\"body-{key}\" transform=\"rotate({})\" data-rotation-deg=\"{}\">{}",
                cy - 0.35 * panel_h,
                translate(&run.pivot[0]),
                anim_transform("translate", join(&mut run.pivot.iter().map(translate))),
                num(-run.theta_deg[0]),
                num(run.theta_deg[0]),
                anim_transform("rotate", join(&mut run.theta_deg.iter().map(|t| num(-t)))),
                key = run.key,
            );
            let (up, low, act) = (r.l_up * scale, r.l_low * scale, run.l_act[0] * scale);
            let act_values = || join(&mut run.l_act.iter().map(|l| num(-l * scale)));
            let weight_w = layout.weight_w;
            let _ = writeln!(
                s,
                "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"{}\" stroke=\"#555\" stroke-width=\"4\"/>\
                 <circle cx=\"0\" cy=\"{}\" r=\"{}\" fill=\"{c}\" stroke=\"#222\"/>\
                 <line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"{low}\" stroke=\"#555\" stroke-width=\"4\"/>\
                 <line id=\"arm-{key}\" x1=\"0\" y1=\"{low}\" x2=\"{}\" y2=\"{low}\" \
                 stroke=\"#555\" stroke-width=\"4\">{}</line>\
                 <rect id=\"weight-{key}\" x=\"{}\" y=\"{}\" width=\"{weight_w}\" \
                 height=\"{weight_w}\" fill=\"{c}\" stroke=\"#222\">{}</rect>\
                 <circle cx=\"0\" cy=\"0\" r=\"{}\" fill=\"white\" stroke=\"#222\" \
                 stroke-width=\"2\"/><circle cx=\"0\" cy=\"0\" r=\"2\" fill=\"#222\"/>\
                 </g></g>",
                num(-up),
                num(-up),
                num(mass_radius(r.m_t)),
                num(-act),
                anim("x2", act_values()),
                num(-act - weight_w / 2.0),
                num(low - weight_w / 2.0),
                anim(
                    "x",
                    join(&mut run.l_act.iter().map(|l| num(-l * scale - weight_w / 2.0)))
                ),
                num(PULLEY_RADIUS_M * scale),
                c = run.colour,
                key = run.key,
            );
            // The page's script updates the θ readout; SMIL cannot animate text, so the
            // animated SVG has none.
            let readout = if animated {
                String::new()
            } else {
                format!(
                    "<text id=\"readout-{}\" x=\"10\" y=\"42\" font-size=\"14\">θ = {}°</text>",
                    run.key,
                    num1(run.theta_deg[0])
                )
            };
            let _ = writeln!(
                s,
                "<text x=\"10\" y=\"22\" font-size=\"16\" fill=\"{}\">{}</text>{readout}\
                 <text x=\"10\" y=\"{}\" font-size=\"11\" fill=\"#555\">to scale: 1 m = {} px \
                 (pulley radius nominal)</text>\n</svg>",
                run.colour,
                escape(&run.label),
                panel_h - 8.0,
                num1(scale)
            );
        }
        // Overview of the whole cable.
        let (ox, oy, ow, oh) = (gap, 352.0, WIDTH - 2.0 * gap, 110.0);
        let (ox0, xlo, oy0, yhi, overview_scale) = layout.overview;
        let xhi = self.cable.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
        let to_overview = |p: &[f64; 2]| {
            (
                ox0 + (p[0] - xlo) * overview_scale,
                oy0 + (yhi - p[1]) * overview_scale,
            )
        };
        let overview_points = self
            .cable
            .iter()
            .map(|p| {
                let (x, y) = to_overview(p);
                format!("{},{}", num(x), num(y))
            })
            .collect::<Vec<_>>()
            .join(" ");
        let _ = writeln!(
            s,
            "<rect x=\"{ox}\" y=\"{oy}\" width=\"{ow}\" height=\"{oh}\" fill=\"#fbfbfb\" \
             stroke=\"#999\"/>\n<text x=\"{}\" y=\"{}\" font-size=\"13\">whole cable (span {} m, \
             true aspect)</text>\n<polyline points=\"{overview_points}\" fill=\"none\" \
             stroke=\"#333\" stroke-width=\"1.5\"/>",
            ox + 8.0,
            oy + 16.0,
            num1(xhi - xlo)
        );
        for (k, run) in self.runs.iter().enumerate() {
            let point = |p: &[f64; 2]| {
                let (x, y) = to_overview(p);
                format!("{},{}", num(x), num(y))
            };
            let _ = writeln!(
                s,
                "<g id=\"dot-{}\" transform=\"translate({})\">{}<circle r=\"{}\" fill=\"{}\" \
                 fill-opacity=\"0.8\"/></g>",
                run.key,
                point(&run.pivot[0]),
                anim_transform("translate", join(&mut run.pivot.iter().map(point))),
                7.0 - 3.0 * k as f64,
                run.colour
            );
        }
        // θ(t) trace.
        let (tx, ty, tw, th) = (layout.trace_x0, 490.0, layout.trace_w, 160.0);
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for v in self.runs.iter().flat_map(|r| r.theta_deg.iter().copied()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if hi - lo < 1e-6 {
            lo -= 1.0;
            hi += 1.0;
        }
        let pad = 0.05 * (hi - lo);
        let (lo, hi) = (lo - pad, hi + pad);
        let duration = self.duration_s().max(FRAME_INTERVAL_S);
        let px = |t: f64| tx + tw * t / duration;
        let py = |v: f64| ty + th * (hi - v) / (hi - lo);
        let _ = writeln!(
            s,
            "<rect x=\"{tx}\" y=\"{ty}\" width=\"{tw}\" height=\"{th}\" fill=\"none\" \
             stroke=\"#999\"/>\n<text x=\"{}\" y=\"{}\" font-size=\"13\" text-anchor=\"middle\">\
             time (s)</text>\n<text transform=\"translate({},{}) rotate(-90)\" font-size=\"13\" \
             text-anchor=\"middle\">θ (deg)</text>",
            tx + tw / 2.0,
            ty + th + 36.0,
            tx - 46.0,
            ty + th / 2.0
        );
        for tick in nice_ticks(0.0, duration) {
            let _ = writeln!(
                s,
                "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\" stroke=\"#999\"/><text x=\"{x}\" \
                 y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
                ty + th,
                ty + th + 5.0,
                ty + th + 18.0,
                num(tick),
                x = num(px(tick))
            );
        }
        for tick in nice_ticks(lo, hi) {
            let _ = writeln!(
                s,
                "<line x1=\"{}\" y1=\"{y}\" x2=\"{tx}\" y2=\"{y}\" stroke=\"#999\"/><text x=\"{}\" \
                 y=\"{}\" font-size=\"11\" text-anchor=\"end\">{}</text>",
                tx - 5.0,
                tx - 8.0,
                py(tick) + 4.0,
                num(tick),
                y = num(py(tick))
            );
        }
        for (k, run) in self.runs.iter().enumerate() {
            let points = run
                .theta_deg
                .iter()
                .enumerate()
                .take(run.last_frame + 1)
                .map(|(i, v)| format!("{},{}", num(px(i as f64 * FRAME_INTERVAL_S)), num(py(*v))))
                .collect::<Vec<_>>()
                .join(" ");
            let _ = writeln!(
                s,
                "<polyline points=\"{points}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"/>\n\
                 <line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{c}\" stroke-width=\"3\"/>\
                 <text x=\"{}\" y=\"{}\" font-size=\"12\">{}</text>",
                run.colour,
                tx + tw - 150.0,
                tx + tw - 126.0,
                tx + tw - 120.0,
                ty + 18.0 + 16.0 * k as f64,
                escape(&run.label),
                c = run.colour,
                y = ty + 14.0 + 16.0 * k as f64,
            );
        }
        let cursor_values = join(
            &mut (0..self.frames).map(|i| format!("{},0", num(px(i as f64 * FRAME_INTERVAL_S)))),
        );
        let _ = writeln!(
            s,
            "<g id=\"cursor\" transform=\"translate({},0)\">{}<line x1=\"0\" y1=\"{ty}\" x2=\"0\" \
             y2=\"{}\" stroke=\"#c00\" stroke-width=\"1.5\"/></g>\n</svg>",
            num(px(0.0)),
            anim_transform("translate", cursor_values),
            ty + th
        );
        s
    }

    /// The interactive page.
    pub fn html(&self) -> String {
        let layout = self.layout();
        let duration = self.duration_s().max(FRAME_INTERVAL_S);
        let mut data = String::new();
        let _ = write!(
            data,
            "{{\"dt\":{FRAME_INTERVAL_S},\"frames\":{},\"duration\":{},\"scale\":{},\"cx\":{},\
             \"cy\":{},\"weight\":{},\"trace\":{{\"x0\":{},\"width\":{}}},\
             \"overview\":[{},{},{},{},{}],\"runs\":[",
            self.frames,
            num(duration),
            num(layout.scale),
            num(layout.cx),
            num(layout.cy),
            num(layout.weight_w),
            num(layout.trace_x0),
            num(layout.trace_w),
            num(layout.overview.0),
            num(layout.overview.1),
            num(layout.overview.2),
            num(layout.overview.3),
            num(layout.overview.4),
        );
        for (k, run) in self.runs.iter().enumerate() {
            if k > 0 {
                data.push(',');
            }
            let list = |v: &mut dyn Iterator<Item = String>| v.collect::<Vec<_>>().join(",");
            let _ = write!(
                data,
                "{{\"key\":\"{}\",\"theta\":[{}],\"x\":[{}],\"y\":[{}],\"lact\":[{}]}}",
                run.key,
                list(&mut run.theta_deg.iter().map(|v| num(*v))),
                list(&mut run.pivot.iter().map(|p| num(p[0]))),
                list(&mut run.pivot.iter().map(|p| num(p[1]))),
                list(&mut run.l_act.iter().map(|v| num(*v))),
            );
        }
        data.push_str("]}");
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\" data-cableride-status=\"loading\">\n<head>\n\
             <meta charset=\"utf-8\">\n<title>{title}</title>\n\
             <script>window.onerror = function (message) {{ \
             document.documentElement.setAttribute('data-cableride-status', 'error: ' + message); \
             }};</script>\n<style>\n\
             body {{ font-family: 'DejaVu Sans', Arial, sans-serif; margin: 12px; }}\n\
             #controls {{ display: flex; gap: 12px; align-items: center; width: {WIDTH}px; }}\n\
             #scrub {{ flex: 1; }}\n #clock {{ font-variant-numeric: tabular-nums; width: 7em; }}\n\
             p.note {{ color: #555; font-size: 13px; width: {WIDTH}px; }}\n</style>\n</head>\n\
             <body>\n{svg}<div id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>\
             <input id=\"scrub\" type=\"range\" min=\"0\" max=\"{duration}\" step=\"{FRAME_INTERVAL_S}\" \
             value=\"0\" aria-label=\"time\"><span id=\"clock\">t = 0.00 s</span></div>\n\
             <p class=\"note\">θ is the body's rotation (counter-clockwise, 0 with the upper link \
             vertical); the dashed line is the plumb line through the pivot. Close-ups follow the \
             pivot at the scale stated in them; the cable is drawn at the same scale. The time \
             series come from cableride's simulation (sampled every {dt} s here). Open with \
             <code>#t=SECONDS</code> to start paused at that time.</p>\n\
             <script id=\"cableride-data\" type=\"application/json\">{data}</script>\n\
             <script>\n{script}</script>\n</body>\n</html>\n",
            title = escape(&self.title),
            svg = self.svg(false),
            duration = num(duration),
            dt = FRAME_INTERVAL_S,
            script = SCRIPT,
        )
    }
}

/// The page's script: reads the data, moves the drawing, wires the controls.
const SCRIPT: &str = r"(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('cableride-data').textContent);
  var root = document.documentElement;
  var state = { time_s: 0, duration_s: D.duration, playing: false };
  function sample(values, t) {
    var f = Math.min(Math.max(t / D.dt, 0), D.frames - 1);
    var i = Math.floor(f), a = f - i;
    if (i >= D.frames - 1) { return values[D.frames - 1]; }
    return values[i] + a * (values[i + 1] - values[i]);
  }
  function byId(id) { return document.getElementById(id); }
  function seek(t) {
    t = Math.min(Math.max(Number(t) || 0, 0), D.duration);
    state.time_s = t;
    root.setAttribute('data-time-s', t.toFixed(3));
    D.runs.forEach(function (run) {
      var theta = sample(run.theta, t), x = sample(run.x, t), y = sample(run.y, t);
      var lact = sample(run.lact, t);
      byId('cable-' + run.key).setAttribute('transform',
        'translate(' + (D.cx - x * D.scale) + ',' + (D.cy + y * D.scale) + ')');
      var body = byId('body-' + run.key);
      body.setAttribute('transform', 'rotate(' + (-theta) + ')');
      body.setAttribute('data-rotation-deg', theta.toFixed(6));
      byId('arm-' + run.key).setAttribute('x2', -lact * D.scale);
      byId('weight-' + run.key).setAttribute('x', -lact * D.scale - D.weight / 2);
      byId('readout-' + run.key).textContent = '\u03b8 = ' + theta.toFixed(1) + '\u00b0';
      state['theta_deg_' + run.key] = theta;
      root.setAttribute('data-theta-deg-' + run.key, theta.toFixed(6));
    });
    var o = D.overview;
    D.runs.forEach(function (run) {
      var x = sample(run.x, t), y = sample(run.y, t);
      byId('dot-' + run.key).setAttribute('transform',
        'translate(' + (o[0] + (x - o[1]) * o[4]) + ',' + (o[2] + (o[3] - y) * o[4]) + ')');
    });
    byId('cursor').setAttribute('transform',
      'translate(' + (D.trace.x0 + D.trace.width * t / D.duration) + ',0)');
    byId('scrub').value = t;
    byId('clock').textContent = 't = ' + t.toFixed(2) + ' s';
    window.cableride.time_s = t;
    D.runs.forEach(function (run) {
      window.cableride['theta_deg_' + run.key] = state['theta_deg_' + run.key];
    });
    return t;
  }
  var last = null;
  function tick(now) {
    if (!state.playing) { last = null; return; }
    if (last !== null) {
      var t = state.time_s + (now - last) / 1000;
      seek(t > D.duration ? 0 : t);
    }
    last = now;
    window.requestAnimationFrame(tick);
  }
  function play() {
    if (state.playing) { return; }
    state.playing = true;
    byId('play').textContent = 'Pause';
    window.requestAnimationFrame(tick);
  }
  function pause() {
    state.playing = false;
    byId('play').textContent = 'Play';
  }
  window.cableride = {
    time_s: 0, duration_s: D.duration, seek: seek, play: play, pause: pause,
    runs: D.runs.map(function (r) { return r.key; })
  };
  byId('play').addEventListener('click', function () { if (state.playing) { pause(); } else { play(); } });
  byId('scrub').addEventListener('input', function (e) { pause(); seek(e.target.value); });
  var match = /(?:^|[#&])t=([0-9.eE+-]+)/.exec(window.location.hash);
  if (match) { pause(); seek(parseFloat(match[1])); } else { seek(0); play(); }
  if (root.getAttribute('data-cableride-status') === 'loading') {
    root.setAttribute('data-cableride-status', 'ready');
  }
})();
";

/// Radius of a mass's disc, px: 5 cm at the close-up scale for the heavier mass, by the cube
/// root of the mass ratio for the other (equal density), at least 3 px.
fn mass_radius_px(scale: f64, mass: f64, heaviest: f64) -> f64 {
    (0.05 * scale * (mass / heaviest).cbrt()).max(3.0)
}

/// Number with up to 4 decimals, trailing zeros trimmed (-0 written as 0).
fn num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Number with one decimal.
fn num1(v: f64) -> String {
    format!("{v:.1}")
}

/// About five round tick values inside [lo, hi].
fn nice_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if span.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return vec![lo];
    }
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// Text escaped for XML content and attributes.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_holds_outside_and_is_linear_inside() {
        let t = [0.0, 1.0, 2.0];
        let v = [0.0, 10.0, 30.0];
        assert_eq!(interpolate(&t, &v, -1.0), 0.0);
        assert_eq!(interpolate(&t, &v, 0.5), 5.0);
        assert_eq!(interpolate(&t, &v, 1.5), 20.0);
        assert_eq!(interpolate(&t, &v, 9.0), 30.0);
    }

    #[test]
    fn ticks_are_round_and_inside() {
        assert_eq!(nice_ticks(0.0, 10.0), vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let t = nice_ticks(44.3, 49.9);
        assert!(
            t.iter().all(|v| (44.3..=49.9).contains(v)) && t.len() >= 3,
            "{t:?}"
        );
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-0.00001), "0");
        assert_eq!(num(2.123456), "2.1235");
    }
}
