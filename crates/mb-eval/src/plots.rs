//! Readable charts with plotters: line charts, scatter curves and grouped bar charts, each
//! written as PNG (bitmap backend) and SVG, atomically.
//!
//! Every chart has a title, axis labels (put the unit in the label: `"time (ms)"`), a legend
//! and optional log axes. Text uses the embedded DejaVu Sans ([`crate::fonts`]), so output does
//! not depend on the system's fonts. Non-finite points (and non-positive ones on a log axis) are
//! skipped, never drawn at a wrong place. Colours come from the Tableau 10 palette by series
//! index unless a series sets its own, so give methods the same order (or colour) in every
//! chart to keep them recognisable.

use std::path::{Path, PathBuf};

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::EvalError;
use crate::fonts::{ensure_fonts, FONT_FAMILY};

/// The Tableau 10 palette, the default series colours in order.
pub const PALETTE: [[u8; 3]; 10] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
];

/// One named data series of an x/y chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// `(x, y)` points, drawn in the given order when `line` is set.
    pub points: Vec<(f64, f64)>,
    /// Colour; `None` takes [`PALETTE`]`[index % 10]`.
    pub color: Option<[u8; 3]>,
    /// Connect the points with a line.
    pub line: bool,
    /// Draw a marker at each point (the shape cycles with the series index).
    pub markers: bool,
    /// Optional text next to each point (e.g. the voxel size of each point on an
    /// error-vs-compression curve); empty for none, otherwise one per point.
    pub point_labels: Vec<String>,
}

impl Series {
    /// A series with a line and markers, default colour, no point labels.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            color: None,
            line: true,
            markers: true,
            point_labels: Vec::new(),
        }
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPosition {
    /// The inside corner that covers the fewest data points (the default).
    #[default]
    Auto,
    /// Top left inside the plot.
    UpperLeft,
    /// Top right inside the plot.
    UpperRight,
    /// Bottom left inside the plot.
    LowerLeft,
    /// Bottom right inside the plot.
    LowerRight,
    /// No legend.
    Hidden,
}

/// An x/y chart: title, axis labels, log axes and series.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartSpec {
    /// Title above the plot.
    pub title: String,
    /// X axis label with unit, e.g. `"voxel size (m)"`.
    pub x_label: String,
    /// Y axis label with unit, e.g. `"mean error (mm)"`.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// The data.
    pub series: Vec<Series>,
    /// Image width in pixels (PNG) / user units (SVG). Default 1200.
    pub width: u32,
    /// Image height. Default 800.
    pub height: u32,
    /// Legend position. Default [`LegendPosition::Auto`].
    pub legend: LegendPosition,
}

impl Default for ChartSpec {
    fn default() -> Self {
        Self {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            log_x: false,
            log_y: false,
            series: Vec::new(),
            width: 1200,
            height: 800,
            legend: LegendPosition::Auto,
        }
    }
}

/// One series of a grouped bar chart: one value per category.
#[derive(Debug, Clone, PartialEq)]
pub struct BarSeries {
    /// Legend entry (e.g. the method).
    pub name: String,
    /// One value per category (NaN for a missing bar).
    pub values: Vec<f64>,
    /// Colour; `None` takes the palette by index.
    pub color: Option<[u8; 3]>,
}

/// A grouped bar chart: categories along x, one bar per series in each.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChartSpec {
    /// Title above the plot.
    pub title: String,
    /// X axis label (what the categories are), may be empty.
    pub x_label: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// Logarithmic y axis (bars start at the axis minimum).
    pub log_y: bool,
    /// Category names along x; a `\n` starts another line below.
    pub categories: Vec<String>,
    /// The series (bars of one colour).
    pub series: Vec<BarSeries>,
    /// Write the value above each bar.
    pub value_labels: bool,
    /// Width, default 1200.
    pub width: u32,
    /// Height, default 800.
    pub height: u32,
    /// Legend position. Default [`LegendPosition::Auto`].
    pub legend: LegendPosition,
}

impl Default for BarChartSpec {
    fn default() -> Self {
        Self {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            log_y: false,
            categories: Vec::new(),
            series: Vec::new(),
            value_labels: true,
            width: 1200,
            height: 800,
            legend: LegendPosition::Auto,
        }
    }
}

/// The two files a chart was written to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlotFiles {
    /// `<path>.png`
    pub png: PathBuf,
    /// `<path>.svg`
    pub svg: PathBuf,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum XyKind {
    Line,
    Scatter,
}

/// A line chart (lines and markers per series' flags) written to `<path>.png` and `<path>.svg`.
///
/// # Errors
/// [`EvalError::InvalidParameter`] for a zero size or point labels of the wrong length,
/// [`EvalError::Draw`], [`EvalError::Io`], [`EvalError::Encode`].
pub fn line_chart(path_without_ext: &Path, spec: &ChartSpec) -> Result<PlotFiles, EvalError> {
    xy_chart(path_without_ext, spec, XyKind::Line)
}

/// A scatter chart: markers always, a thinner connecting line where the series asks for one
/// (e.g. each method's error-vs-compression curve over voxel sizes).
///
/// # Errors
/// As [`line_chart`].
pub fn scatter(path_without_ext: &Path, spec: &ChartSpec) -> Result<PlotFiles, EvalError> {
    xy_chart(path_without_ext, spec, XyKind::Scatter)
}

/// A grouped bar chart written to `<path>.png` and `<path>.svg`.
///
/// # Errors
/// [`EvalError::LengthMismatch`] when a series has not one value per category, and as
/// [`line_chart`].
pub fn bar_chart(path_without_ext: &Path, spec: &BarChartSpec) -> Result<PlotFiles, EvalError> {
    check_size(spec.width, spec.height)?;
    for s in &spec.series {
        if s.values.len() != spec.categories.len() {
            return Err(EvalError::LengthMismatch {
                what: "bar series values",
                expected: spec.categories.len(),
                found: s.values.len(),
            });
        }
    }
    let values = spec.series.iter().flat_map(|s| s.values.iter().copied());
    let (lo, hi) = bar_range(values, spec.log_y);
    write_both(
        path_without_ext,
        spec.width,
        spec.height,
        &BarPainter { spec, lo, hi },
    )
}

fn check_size(w: u32, h: u32) -> Result<(), EvalError> {
    if w < 200 || h < 150 || w > 16384 || h > 16384 {
        return Err(EvalError::InvalidParameter {
            name: "chart size",
            value: format!("{w}x{h}"),
            reason: "width must be 200..=16384 and height 150..=16384 pixels",
        });
    }
    Ok(())
}

fn xy_chart(path: &Path, spec: &ChartSpec, kind: XyKind) -> Result<PlotFiles, EvalError> {
    check_size(spec.width, spec.height)?;
    for s in &spec.series {
        if !s.point_labels.is_empty() && s.point_labels.len() != s.points.len() {
            return Err(EvalError::LengthMismatch {
                what: "series point_labels",
                expected: s.points.len(),
                found: s.point_labels.len(),
            });
        }
    }
    let usable = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
    let xs = spec
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| usable(p.0, spec.log_x) && usable(p.1, spec.log_y));
    let (xr, yr) = {
        let pts: Vec<(f64, f64)> = xs.copied().collect();
        (
            axis_range(pts.iter().map(|p| p.0), spec.log_x),
            axis_range(pts.iter().map(|p| p.1), spec.log_y),
        )
    };
    write_both(
        path,
        spec.width,
        spec.height,
        &XyPainter { spec, kind, xr, yr },
    )
}

/// Something that draws itself on any plotters backend.
trait Painter {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

struct XyPainter<'a> {
    spec: &'a ChartSpec,
    kind: XyKind,
    xr: (f64, f64),
    yr: (f64, f64),
}

impl Painter for XyPainter<'_> {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (spec, kind) = (self.spec, self.kind);
        let ((x0, x1), (y0, y1)) = (self.xr, self.yr);
        let lx = || (x0..x1).log_scale().with_key_points(log_ticks(x0, x1));
        let ly = || (y0..y1).log_scale().with_key_points(log_ticks(y0, y1));
        match (spec.log_x, spec.log_y) {
            (false, false) => draw_xy(root, spec, kind, x0..x1, y0..y1),
            (true, false) => draw_xy(root, spec, kind, lx(), y0..y1),
            (false, true) => draw_xy(root, spec, kind, x0..x1, ly()),
            (true, true) => draw_xy(root, spec, kind, lx(), ly()),
        }
    }
}

struct BarPainter<'a> {
    spec: &'a BarChartSpec,
    lo: f64,
    hi: f64,
}

impl Painter for BarPainter<'_> {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (lo, hi) = (self.lo, self.hi);
        if self.spec.log_y {
            draw_bars(
                root,
                self.spec,
                (lo..hi).log_scale().with_key_points(log_ticks(lo, hi)),
                lo,
            )
        } else {
            draw_bars(root, self.spec, lo..hi, lo)
        }
    }
}

/// Tick values of a log axis over `[lo, hi]`: 1-2-5 per decade for up to 3 decades, every
/// decade up to 8, every other decade beyond.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let decades = d1 - d0;
    let mantissas: &[f64] = if decades <= 4 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    let step = if decades > 8 { 2 } else { 1 };
    let mut out = Vec::new();
    for d in (d0..=d1).step_by(step as usize) {
        for m in mantissas {
            let v = m * 10f64.powi(d);
            if v >= lo && v <= hi {
                out.push(v);
            }
        }
    }
    out
}

/// A padded axis range over finite values (positive ones on a log axis).
fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        if hi / lo < 1.0001 {
            return (lo / 2.0, hi * 2.0);
        }
        let f = (hi / lo).powf(0.06);
        (lo / f, hi * f)
    } else {
        if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
            let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            return (lo - d, hi + d);
        }
        let pad = (hi - lo) * 0.06;
        (lo - pad, hi + pad)
    }
}

/// Bar axis: from 0 (linear; or the data minimum when negative) / below the smallest value (log).
fn bar_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        let lo = 10f64.powf(lo.log10().floor());
        let hi = if hi / lo < 1.5 {
            hi * 2.0
        } else {
            hi * (hi / lo).powf(0.12)
        };
        (lo, hi)
    } else {
        let lo = lo.min(0.0);
        let hi = hi.max(0.0);
        let span = if hi - lo > 0.0 { hi - lo } else { 1.0 };
        (
            if lo < 0.0 { lo - 0.08 * span } else { 0.0 },
            hi + 0.12 * span,
        )
    }
}

/// Compact tick text: `0.05`, `1.5`, `250`, `12k`, `3.2M`, `1e-4`.
pub fn format_tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if a >= 1e9 {
        format!("{}G", trim(format!("{:.2}", v / 1e9)))
    } else if a >= 1e6 {
        format!("{}M", trim(format!("{:.2}", v / 1e6)))
    } else if a >= 1e4 {
        format!("{}k", trim(format!("{:.2}", v / 1e3)))
    } else if a >= 1e-3 {
        let digits = (3 - a.log10().floor() as i32).clamp(0, 6) as usize;
        trim(format!("{v:.digits$}"))
    } else {
        format!("{v:.0e}")
    }
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

fn series_color(i: usize, c: Option<[u8; 3]>) -> RGBColor {
    rgb(c.unwrap_or(PALETTE[i % PALETTE.len()]))
}

fn legend_pos(p: LegendPosition) -> Option<SeriesLabelPosition> {
    match p {
        LegendPosition::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
        LegendPosition::UpperRight => Some(SeriesLabelPosition::UpperRight),
        LegendPosition::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
        LegendPosition::LowerRight => Some(SeriesLabelPosition::LowerRight),
        LegendPosition::Hidden => None,
        LegendPosition::Auto => Some(SeriesLabelPosition::UpperRight),
    }
}

/// The corner whose legend box (in axis fractions, x from the left, y from the bottom) holds
/// the fewest of `fractions`; ties prefer upper right, upper left, lower right, lower left.
fn auto_legend(fractions: &[(f64, f64)], n_series: usize) -> LegendPosition {
    let (bw, bh) = (0.38, (0.05 + 0.045 * n_series as f64).min(0.6));
    let corners = [
        (LegendPosition::UpperRight, 1.0 - bw, 1.0, 1.0 - bh, 1.0),
        (LegendPosition::UpperLeft, 0.0, bw, 1.0 - bh, 1.0),
        (LegendPosition::LowerRight, 1.0 - bw, 1.0, 0.0, bh),
        (LegendPosition::LowerLeft, 0.0, bw, 0.0, bh),
    ];
    let mut best = (usize::MAX, LegendPosition::UpperRight);
    for (pos, x0, x1, y0, y1) in corners {
        let n = fractions
            .iter()
            .filter(|(x, y)| *x >= x0 && *x <= x1 && *y >= y0 && *y <= y1)
            .count();
        if n < best.0 {
            best = (n, pos);
        }
    }
    best.1
}

/// Position of `v` along an axis `[lo, hi]` as a fraction.
fn axis_fraction(v: f64, lo: f64, hi: f64, log: bool) -> f64 {
    if log {
        (v.ln() - lo.ln()) / (hi.ln() - lo.ln())
    } else {
        (v - lo) / (hi - lo)
    }
}

fn de<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

/// Paint a line or scatter chart of `spec` on `root` over the axes `x` and `y` (linear or
/// logarithmic ranges built by the caller).
fn draw_xy<DB, X, Y>(
    root: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    kind: XyKind,
    x: X,
    y: Y,
) -> Result<(), String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    // Every size below is in pixels of an 800-pixel-high chart, scaled to the actual height,
    // so a chart looks the same at any resolution.
    let scale = spec.height as f64 / 800.0;
    let px = |v: f64| (v * scale).round() as i32;
    root.fill(&WHITE).map_err(de)?;
    // 1. The frame: title, axes, grid and tick labels.
    let mut chart = ChartBuilder::on(root)
        .caption(&spec.title, (FONT_FAMILY, px(30.0)))
        .margin(px(18.0))
        .x_label_area_size(px(70.0))
        .y_label_area_size(px(100.0))
        .build_cartesian_2d(x, y)
        .map_err(de)?;
    chart
        .configure_mesh()
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .axis_desc_style((FONT_FAMILY, px(22.0)))
        .label_style((FONT_FAMILY, px(17.0)))
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| format_tick(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(de)?;
    // A point that cannot be placed (NaN, or ≤ 0 on a log axis) is left out, not clamped.
    let usable = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
    let mut any_named = false;
    // 2. Each series: its line, its legend entry, its markers, its point labels. Markers
    // cycle through five shapes (by series index) so series stay apart in black and white.
    for (i, s) in spec.series.iter().enumerate() {
        let color = series_color(i, s.color);
        // Keep each point's index: point labels are looked up by it after filtering.
        let pts: Vec<(usize, (f64, f64))> = s
            .points
            .iter()
            .copied()
            .enumerate()
            .filter(|(_, p)| usable(p.0, spec.log_x) && usable(p.1, spec.log_y))
            .collect();
        let width = if kind == XyKind::Line {
            px(3.0)
        } else {
            px(2.0)
        }
        .max(1) as u32;
        let draw_line = s.line && pts.len() > 1;
        let draw_markers = s.markers || kind == XyKind::Scatter || pts.len() == 1;
        let msize = px(6.0).max(2);
        let anno = if draw_line {
            chart
                .draw_series(LineSeries::new(
                    pts.iter().map(|(_, p)| *p),
                    color.stroke_width(width),
                ))
                .map_err(de)?
        } else {
            // An invisible anchor so the legend entry exists.
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(de)?
        };
        // The legend sample repeats what the plot shows: a line segment when the series has a
        // line, the series' marker shape when it has markers (or no line); the rest is drawn
        // transparent so every sample has the same width.
        if !s.name.is_empty() {
            any_named = true;
            let (line_too, mk) = (draw_line, draw_markers);
            let lstyle = if line_too {
                color.stroke_width(width)
            } else {
                TRANSPARENT.stroke_width(1)
            };
            let show = mk || !line_too;
            let fill = if show {
                color.filled()
            } else {
                TRANSPARENT.filled()
            };
            let stroke = if show {
                color.stroke_width(2)
            } else {
                TRANSPARENT.stroke_width(1)
            };
            let sz = msize;
            let base = move |(lx, ly): (i32, i32)| {
                EmptyElement::at((lx, ly)) + PathElement::new(vec![(0, 0), (24, 0)], lstyle)
            };
            let anno = anno.label(&s.name);
            match i % 5 {
                0 => anno.legend(move |p| base(p) + Circle::new((12, 0), sz, fill)),
                1 => anno.legend(move |p| base(p) + TriangleMarker::new((12, 0), sz + 1, fill)),
                2 => anno.legend(move |p| {
                    base(p) + Rectangle::new([(12 - sz, -sz), (12 + sz, sz)], fill)
                }),
                3 => anno.legend(move |p| base(p) + Cross::new((12, 0), sz, stroke)),
                _ => anno.legend(move |p| {
                    base(p)
                        + Polygon::new(
                            vec![(12, -sz - 1), (13 + sz, 0), (12, sz + 1), (11 - sz, 0)],
                            fill,
                        )
                }),
            };
        }
        if draw_markers {
            let at = pts.iter().map(|(_, p)| EmptyElement::at(*p));
            let (fill, stroke) = (color.filled(), color.stroke_width(2));
            let sz = msize;
            match i % 5 {
                0 => chart
                    .draw_series(at.map(|e| e + Circle::new((0, 0), sz, fill)))
                    .map(|_| ()),
                1 => chart
                    .draw_series(at.map(|e| e + TriangleMarker::new((0, 0), sz + 1, fill)))
                    .map(|_| ()),
                2 => chart
                    .draw_series(at.map(|e| e + Rectangle::new([(-sz, -sz), (sz, sz)], fill)))
                    .map(|_| ()),
                3 => chart
                    .draw_series(at.map(|e| e + Cross::new((0, 0), sz, stroke)))
                    .map(|_| ()),
                _ => chart
                    .draw_series(at.map(|e| {
                        e + Polygon::new(
                            vec![(0, -sz - 1), (sz + 1, 0), (0, sz + 1), (-sz - 1, 0)],
                            fill,
                        )
                    }))
                    .map(|_| ()),
            }
            .map_err(de)?;
        }
        if !s.point_labels.is_empty() {
            let style = TextStyle::from((FONT_FAMILY, px(15.0)).into_font()).color(&color);
            chart
                .draw_series(pts.iter().map(|(k, p)| {
                    EmptyElement::at(*p)
                        + Text::new(s.point_labels[*k].clone(), (8, -20), style.clone())
                }))
                .map_err(de)?;
        }
    }
    // 3. The legend: `Auto` places it in the corner covering the fewest points, measured as
    // fractions of the axes (on the log scale when the axis is logarithmic).
    let legend = if spec.legend == LegendPosition::Auto {
        let (xr, yr) = (chart.x_range(), chart.y_range());
        let fr: Vec<(f64, f64)> = spec
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| usable(p.0, spec.log_x) && usable(p.1, spec.log_y))
            .map(|p| {
                (
                    axis_fraction(p.0, xr.start, xr.end, spec.log_x),
                    axis_fraction(p.1, yr.start, yr.end, spec.log_y),
                )
            })
            .collect();
        auto_legend(&fr, spec.series.len())
    } else {
        spec.legend
    };
    if let (true, Some(pos)) = (any_named, legend_pos(legend)) {
        chart
            .configure_series_labels()
            .position(pos)
            .margin(px(14.0))
            .legend_area_size(px(34.0))
            .background_style(WHITE.mix(0.88))
            .border_style(RGBColor(150, 150, 150))
            .label_font((FONT_FAMILY, px(18.0)))
            .draw()
            .map_err(de)?;
    }
    root.present().map_err(de)?;
    Ok(())
}

/// The height of one line of a category name (names may span lines, split at `\n`).
const CATEGORY_LINE_PX: f64 = 21.0;

/// The most lines a category name of `spec` spans.
fn category_lines(spec: &BarChartSpec) -> usize {
    spec.categories
        .iter()
        .map(|c| c.lines().count())
        .max()
        .unwrap_or(1)
        .max(1)
}

/// Paint a grouped bar chart of `spec` on `root`: one group per category, one bar per
/// series in each group, over the value axis `y`; `y_floor` is where bars start on a log axis.
fn draw_bars<DB, Y>(
    root: &DrawingArea<DB, Shift>,
    spec: &BarChartSpec,
    y: Y,
    y_floor: f64,
) -> Result<(), String>
where
    DB: DrawingBackend,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let scale = spec.height as f64 / 800.0;
    let px = |v: f64| (v * scale).round() as i32;
    let n = spec.categories.len().max(1);
    root.fill(&WHITE).map_err(de)?;
    // 1. The frame. The x axis is continuous, 0..n, category `c` spanning [c, c + 1); the
    // area under it grows by one line for every extra line of the longest category name.
    let mut chart = ChartBuilder::on(root)
        .caption(&spec.title, (FONT_FAMILY, px(30.0)))
        .margin(px(18.0))
        .x_label_area_size(px(if spec.x_label.is_empty() { 50.0 } else { 80.0 }
            + CATEGORY_LINE_PX * (category_lines(spec) - 1) as f64))
        .y_label_area_size(px(100.0))
        .build_cartesian_2d(0.0..n as f64, y)
        .map_err(de)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .axis_desc_style((FONT_FAMILY, px(22.0)))
        .label_style((FONT_FAMILY, px(17.0)))
        .y_label_formatter(&|v| format_tick(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(de)?;
    // 2. The bars: a group fills the middle 80 % of its category, split evenly between the
    // series; each bar keeps 92 % of its slot, leaving a gap to its neighbour.
    let ns = spec.series.len().max(1) as f64;
    let group = 0.8;
    let bar_w = group / ns;
    let vstyle = TextStyle::from((FONT_FAMILY, px(14.0)).into_font()).pos(
        plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Bottom,
        ),
    );
    let usable = |v: f64| v.is_finite() && (!spec.log_y || v > 0.0);
    for (si, s) in spec.series.iter().enumerate() {
        let color = series_color(si, s.color);
        let rects: Vec<(f64, f64, f64)> = s
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| usable(**v))
            .map(|(ci, v)| {
                let x0 = ci as f64 + (1.0 - group) / 2.0 + si as f64 * bar_w;
                (x0, x0 + bar_w * 0.92, *v)
            })
            .collect();
        // A log axis has no zero: bars rise from the axis' floor instead.
        let base = if spec.log_y { y_floor } else { 0.0 };
        let anno = chart
            .draw_series(
                rects
                    .iter()
                    .map(|&(x0, x1, v)| Rectangle::new([(x0, base), (x1, v)], color.filled())),
            )
            .map_err(de)?;
        if !s.name.is_empty() {
            anno.label(&s.name).legend(move |(lx, ly)| {
                Rectangle::new([(lx, ly - 7), (lx + 18, ly + 7)], color.filled())
            });
        }
        if spec.value_labels {
            chart
                .draw_series(rects.iter().map(|&(x0, x1, v)| {
                    EmptyElement::at((0.5 * (x0 + x1), v))
                        + Text::new(format_tick(v), (0, -3), vstyle.clone())
                }))
                .map_err(de)?;
        }
    }
    // 3. Category names centred under each group, in pixel space below the plot (the chart's
    // own x labels are off: they would label the continuous axis, not the groups). A name's
    // lines go one under the other; pixel positions are relative to `root`'s origin.
    let cat_style = TextStyle::from((FONT_FAMILY, px(18.0)).into_font()).pos(
        plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Top,
        ),
    );
    let y_bottom = chart.plotting_area().get_pixel_range().1.end;
    let (ox, oy) = root.get_base_pixel();
    for (ci, name) in spec.categories.iter().enumerate() {
        let (cx, _) = chart.backend_coord(&(ci as f64 + 0.5, y_floor));
        for (li, line) in name.lines().enumerate() {
            root.draw(&Text::new(
                line.to_string(),
                (
                    cx - ox,
                    y_bottom - oy + px(8.0 + CATEGORY_LINE_PX * li as f64),
                ),
                cat_style.clone(),
            ))
            .map_err(de)?;
        }
    }
    // 4. The legend, placed like `draw_xy`'s; a bar counts as points all the way from its top
    // down to the axis, so the legend avoids the bars, not only their tops.
    let legend = if spec.legend == LegendPosition::Auto {
        let yr = chart.y_range();
        let fr: Vec<(f64, f64)> = spec
            .series
            .iter()
            .flat_map(|s| s.values.iter().enumerate())
            .filter(|(_, v)| usable(**v))
            .flat_map(|(ci, v)| {
                let top = axis_fraction(*v, yr.start, yr.end, spec.log_y);
                let x = (ci as f64 + 0.5) / n as f64;
                (0..=10).map(move |k| (x, top * k as f64 / 10.0))
            })
            .collect();
        auto_legend(&fr, spec.series.len())
    } else {
        spec.legend
    };
    if let (false, Some(pos)) = (spec.series.is_empty(), legend_pos(legend)) {
        chart
            .configure_series_labels()
            .position(pos)
            .margin(px(14.0))
            .legend_area_size(px(30.0))
            .background_style(WHITE.mix(0.88))
            .border_style(RGBColor(150, 150, 150))
            .label_font((FONT_FAMILY, px(18.0)))
            .draw()
            .map_err(de)?;
    }
    root.present().map_err(de)?;
    Ok(())
}

/// Draw with `draw` on a bitmap and on an SVG, write both atomically.
fn write_both(
    path: &Path,
    width: u32,
    height: u32,
    painter: &impl Painter,
) -> Result<PlotFiles, EvalError> {
    ensure_fonts()?;
    let with_ext = |ext: &str| {
        let mut p = path.as_os_str().to_owned();
        p.push(ext);
        PathBuf::from(p)
    };
    let png = with_ext(".png");
    let svg = with_ext(".svg");
    let what = |p: &Path| p.display().to_string();
    let mut buf = vec![255u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        painter.paint(&root).map_err(|message| EvalError::Draw {
            what: what(&png),
            message,
        })?;
    }
    let img = image::RgbImage::from_raw(width, height, buf).ok_or_else(|| EvalError::Draw {
        what: what(&png),
        message: "bitmap buffer has the wrong size".into(),
    })?;
    crate::render::save_png(&png, &img)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (width, height)).into_drawing_area();
        painter.paint(&root).map_err(|message| EvalError::Draw {
            what: what(&svg),
            message,
        })?;
    }
    crate::atomic::write_atomic(&svg, text.as_bytes())?;
    Ok(PlotFiles { png, svg })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(log: bool) -> ChartSpec {
        let mut s = ChartSpec {
            title: "Mean error against voxel size".into(),
            x_label: "voxel size (m)".into(),
            y_label: "mean error (mm)".into(),
            log_x: log,
            log_y: log,
            width: 600,
            height: 400,
            ..ChartSpec::default()
        };
        s.series.push(Series::new(
            "voxel planes",
            vec![(0.05, 2.0), (0.1, 3.5), (0.2, 7.0)],
        ));
        let mut mc = Series::new(
            "marching cubes",
            vec![(0.05, 20.0), (0.1, 0.0), (0.2, f64::NAN), (0.4, 90.0)],
        );
        mc.point_labels = vec!["a".into(), "b".into(), "c".into(), "d".into()];
        s.series.push(mc);
        s
    }

    #[test]
    fn line_and_scatter_charts_write_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        for (k, log) in [false, true].into_iter().enumerate() {
            let base = dir.path().join(format!("err.v{k}"));
            let files = line_chart(&base, &spec(log)).unwrap();
            assert_eq!(files.png, dir.path().join(format!("err.v{k}.png")));
            let img = image::open(&files.png).unwrap().to_rgb8();
            assert_eq!(img.dimensions(), (600, 400));
            // Something other than white was drawn in the series colour.
            let c = PALETTE[0];
            assert!(img.pixels().filter(|p| p.0 == c).count() > 50);
            let svg = std::fs::read_to_string(&files.svg).unwrap();
            assert!(
                svg.contains("Mean error against voxel size") && svg.contains("marching cubes")
            );
            let files = scatter(&dir.path().join(format!("sc{k}")), &spec(log)).unwrap();
            assert!(files.svg.exists() && files.png.exists());
        }
        let mut bad = spec(false);
        bad.series[1].point_labels.pop();
        assert!(matches!(
            line_chart(&dir.path().join("bad"), &bad),
            Err(EvalError::LengthMismatch { .. })
        ));
        let mut tiny = spec(false);
        tiny.width = 10;
        assert!(matches!(
            line_chart(&dir.path().join("t"), &tiny),
            Err(EvalError::InvalidParameter { .. })
        ));
        let empty = ChartSpec {
            title: "empty".into(),
            ..ChartSpec::default()
        };
        line_chart(&dir.path().join("empty"), &empty).unwrap();
    }

    #[test]
    fn bar_chart_groups_and_log_axis() {
        let dir = tempfile::tempdir().unwrap();
        let mut s = BarChartSpec {
            title: "Time per method".into(),
            y_label: "time (ms)".into(),
            categories: vec!["thermogauss".into(), "3dtk-sample".into()],
            series: vec![
                BarSeries {
                    name: "voxel planes".into(),
                    values: vec![10.0, 3.0],
                    color: None,
                },
                BarSeries {
                    name: "greedy projection".into(),
                    values: vec![300.0, f64::NAN],
                    color: None,
                },
            ],
            width: 500,
            height: 400,
            ..BarChartSpec::default()
        };
        bar_chart(&dir.path().join("b"), &s).unwrap();
        s.log_y = true;
        let f = bar_chart(&dir.path().join("blog"), &s).unwrap();
        let svg = std::fs::read_to_string(f.svg).unwrap();
        assert!(svg.contains("thermogauss") && svg.contains("3dtk-sample"));
        s.series[0].values.pop();
        assert!(matches!(
            bar_chart(&dir.path().join("x"), &s),
            Err(EvalError::LengthMismatch { .. })
        ));
    }

    #[test]
    fn tick_format() {
        assert_eq!(format_tick(0.05), "0.05");
        assert_eq!(format_tick(1.5), "1.5");
        assert_eq!(format_tick(250.0), "250");
        assert_eq!(format_tick(12000.0), "12k");
        assert_eq!(format_tick(3_200_000.0), "3.2M");
        assert_eq!(format_tick(0.0001), "1e-4");
        assert_eq!(format_tick(0.0), "0");
    }
}
