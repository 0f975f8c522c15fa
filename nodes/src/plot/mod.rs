//! PNG plots for the `cricket` tools, on plotters' bitmap backend: line plots with several
//! series, and heat maps of a 2-D field with contour lines and a colour bar.
//!
//! Text uses the DejaVu Sans font compiled in (crate `dejavu`), so plots look the same on
//! every machine and no system font is needed. Missing values (NaN) are allowed: a line
//! breaks at them, a heat-map cell without a value is drawn light grey.
//!
//! ```no_run
//! use cricket_nodes::plot::{LinePlot, Series, line_plot};
//! let p = LinePlot::new("Energy", "time [s]", "energy [J]")
//!     .with(Series::line("motor 1", vec![(0.0, 0.0), (1.0, 2.0)]));
//! line_plot("out/energy.png", &p).unwrap();
//! ```

pub mod filmstrip;

use std::path::Path;
use std::sync::Once;

/// Where a legend goes, for [`LinePlot::legend_at`].
pub use plotters::chart::SeriesLabelPosition;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Drawing failed (file, backend or font); one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("plot {path}: {message}")]
pub struct PlotError {
    pub path: String,
    pub message: String,
}

const FONT: &str = "sans-serif";
static FONTS: Once = Once::new();

fn register_fonts() {
    FONTS.call_once(|| {
        // The bytes are a valid TTF shipped by the crate; a failure would only drop text.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    Line,
    Points,
    LineAndPoints,
    /// A dashed line (for references: closed forms, thresholds).
    Dashed,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub mark: Mark,
    /// Palette index; `None` takes the series' position.
    pub color: Option<usize>,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { label: label.into(), points, mark: Mark::Line, color: None }
    }
    pub fn points(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { label: label.into(), points, mark: Mark::Points, color: None }
    }
    pub fn mark(mut self, mark: Mark) -> Self {
        self.mark = mark;
        self
    }
    pub fn color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }
}

/// A line plot: title, axis labels (with units), series, optional fixed ranges.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes (upper left unless set).
    pub legend_at: SeriesLabelPosition,
    /// Pixel size.
    pub size: (u32, u32),
}

impl LinePlot {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        LinePlot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: vec![],
            x_range: None,
            y_range: None,
            legend_at: SeriesLabelPosition::UpperLeft,
            size: (1000, 650),
        }
    }
    pub fn legend_at(mut self, at: SeriesLabelPosition) -> Self {
        self.legend_at = at;
        self
    }
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    pub fn x_range(mut self, a: f64, b: f64) -> Self {
        self.x_range = Some((a, b));
        self
    }
    pub fn y_range(mut self, a: f64, b: f64) -> Self {
        self.y_range = Some((a, b));
        self
    }
}

/// Colour-blind-safe palette (Okabe-Ito), then darker repeats.
pub fn palette(i: usize) -> RGBColor {
    const P: [(u8, u8, u8); 8] =
        [(0, 114, 178), (213, 94, 0), (0, 158, 115), (204, 121, 167), (230, 159, 0), (86, 180, 233), (0, 0, 0), (240, 228, 66)];
    let (r, g, b) = P[i % P.len()];
    let k = 1.0 - 0.25 * ((i / P.len()) % 3) as f64;
    RGBColor((r as f64 * k) as u8, (g as f64 * k) as u8, (b as f64 * k) as u8)
}

/// Viridis colour map at u ∈ [0, 1] (piecewise linear through 9 of its anchors).
pub fn viridis(u: f64) -> RGBColor {
    const A: [(f64, f64, f64); 9] = [
        (68.0, 1.0, 84.0),
        (71.0, 44.0, 122.0),
        (59.0, 81.0, 139.0),
        (44.0, 113.0, 142.0),
        (33.0, 144.0, 141.0),
        (39.0, 173.0, 129.0),
        (92.0, 200.0, 99.0),
        (170.0, 220.0, 50.0),
        (253.0, 231.0, 37.0),
    ];
    let u = if u.is_finite() { u.clamp(0.0, 1.0) } else { 0.0 };
    let x = u * (A.len() - 1) as f64;
    let i = (x.floor() as usize).min(A.len() - 2);
    let f = x - i as f64;
    let l = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    RGBColor(l(A[i].0, A[i + 1].0), l(A[i].1, A[i + 1].1), l(A[i].2, A[i + 1].2))
}

fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    if hi - lo < 1e-12 * hi.abs().max(1.0) {
        let pad = 0.5 * hi.abs().max(1.0);
        return Some((lo - pad, hi + pad));
    }
    Some((lo, hi))
}

fn padded((a, b): (f64, f64)) -> (f64, f64) {
    let pad = 0.04 * (b - a);
    (a - pad, b + pad)
}

fn err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError { path: path.display().to_string(), message: e.to_string().lines().next().unwrap_or("").to_string() }
}

fn prepare(path: &Path) -> Result<(), PlotError> {
    register_fonts();
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| err(path, e))?;
    }
    Ok(())
}

/// Split a series at NaNs into runs that can be drawn as lines.
fn runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![vec![]];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            out.last_mut().expect("non-empty").push((x, y));
        } else if !out.last().expect("non-empty").is_empty() {
            out.push(vec![]);
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

fn set_label<'a, DB: DrawingBackend + 'a>(anno: &mut plotters::chart::SeriesAnno<'a, DB>, label: &str, color: RGBColor, mark: Mark) {
    anno.label(label).legend(move |(x, y)| match mark {
        Mark::Points => Circle::new((x + 10, y), 4, color.filled()).into_dyn(),
        _ => PathElement::new(vec![(x, y), (x + 22, y)], color.stroke_width(3)).into_dyn(),
    });
}

/// Draw a line plot to a PNG file.
pub fn line_plot(path: impl AsRef<Path>, plot: &LinePlot) -> Result<(), PlotError> {
    let path = path.as_ref();
    prepare(path)?;
    let all = || plot.series.iter().flat_map(|s| s.points.iter().copied());
    let xr = plot.x_range.or_else(|| finite_range(all().map(|p| p.0)).map(padded)).unwrap_or((0.0, 1.0));
    let yr = plot.y_range.or_else(|| finite_range(all().map(|p| p.1)).map(padded)).unwrap_or((0.0, 1.0));
    let root = BitMapBackend::new(path, plot.size).into_drawing_area();
    draw_lines(&root, plot, xr, yr).map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))
}

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

fn draw_lines(root: &DrawingArea<BitMapBackend, Shift>, plot: &LinePlot, xr: (f64, f64), yr: (f64, f64)) -> DrawResult<()> {
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(&plot.title, (FONT, 24).into_font().style(FontStyle::Bold))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    chart
        .configure_mesh()
        .x_desc(&plot.x_label)
        .y_desc(&plot.y_label)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (i, s) in plot.series.iter().enumerate() {
        let color = palette(s.color.unwrap_or(i));
        let mut labelled = false;
        if matches!(s.mark, Mark::Line | Mark::LineAndPoints | Mark::Dashed) {
            for run in runs(&s.points) {
                let anno = if s.mark == Mark::Dashed {
                    chart.draw_series(DashedLineSeries::new(run, 8, 5, color.stroke_width(2)))?
                } else {
                    chart.draw_series(LineSeries::new(run, color.stroke_width(2)))?
                };
                if !labelled && !s.label.is_empty() {
                    set_label(anno, &s.label, color, s.mark);
                    labelled = true;
                }
            }
        }
        if matches!(s.mark, Mark::Points | Mark::LineAndPoints) {
            let pts: Vec<_> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
            let anno = chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 3, color.filled())))?;
            if !labelled && !s.label.is_empty() {
                set_label(anno, &s.label, color, Mark::Points);
            }
        }
    }
    if plot.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(plot.legend_at.clone())
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(150, 150, 150))
            .label_font((FONT, 15))
            .draw()?;
    }
    Ok(())
}

/// A scalar field on a rectangular grid: `values[j][i]` at (`xs[i]`, `ys[j]`), drawn as
/// cells centred on the grid points, with optional contour lines and overlaid series.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Label of the colour bar (quantity and unit).
    pub value_label: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    /// Colour range; `None` takes the finite values' range.
    pub value_range: Option<(f64, f64)>,
    /// Contour levels with their legend labels.
    pub contours: Vec<(f64, String)>,
    pub overlay: Vec<Series>,
    pub size: (u32, u32),
}

impl HeatMap {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        value_label: impl Into<String>,
        xs: Vec<f64>,
        ys: Vec<f64>,
        values: Vec<Vec<f64>>,
    ) -> Self {
        HeatMap {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            value_label: value_label.into(),
            xs,
            ys,
            values,
            value_range: None,
            contours: vec![],
            overlay: vec![],
            size: (1000, 700),
        }
    }
    pub fn contour(mut self, level: f64, label: impl Into<String>) -> Self {
        self.contours.push((level, label.into()));
        self
    }
}

/// Line segments where a grid field crosses `level`, by marching squares with linear
/// interpolation along the cell edges; cells with a missing corner are skipped.
pub fn contour_segments(xs: &[f64], ys: &[f64], v: &[Vec<f64>], level: f64) -> Vec<[(f64, f64); 2]> {
    let mut out = vec![];
    for j in 0..ys.len().saturating_sub(1) {
        for i in 0..xs.len().saturating_sub(1) {
            // Corners counter-clockwise from bottom-left.
            let c = [
                (xs[i], ys[j], v[j][i]),
                (xs[i + 1], ys[j], v[j][i + 1]),
                (xs[i + 1], ys[j + 1], v[j + 1][i + 1]),
                (xs[i], ys[j + 1], v[j + 1][i]),
            ];
            if c.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            let mut cross = vec![];
            for k in 0..4 {
                let (a, b) = (c[k], c[(k + 1) % 4]);
                if (a.2 < level) != (b.2 < level) {
                    let f = (level - a.2) / (b.2 - a.2);
                    cross.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
                }
            }
            if cross.len() == 2 {
                out.push([cross[0], cross[1]]);
            } else if cross.len() == 4 {
                // Saddle: pair the crossings by the centre's side.
                out.push([cross[0], cross[1]]);
                out.push([cross[2], cross[3]]);
            }
        }
    }
    out
}

/// Draw a heat map with a colour bar to a PNG file.
pub fn heat_map(path: impl AsRef<Path>, map: &HeatMap) -> Result<(), PlotError> {
    let path = path.as_ref();
    prepare(path)?;
    if map.xs.is_empty() || map.ys.is_empty() || map.values.len() != map.ys.len() || map.values.iter().any(|r| r.len() != map.xs.len()) {
        return Err(err(path, "heat map values must be ys.len() rows of xs.len() values"));
    }
    let vr = map.value_range.or_else(|| finite_range(map.values.iter().flatten().copied())).unwrap_or((0.0, 1.0));
    let root = BitMapBackend::new(path, map.size).into_drawing_area();
    draw_heat(&root, map, vr).map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))
}

fn edges(c: &[f64]) -> Vec<f64> {
    if c.len() == 1 {
        return vec![c[0] - 0.5, c[0] + 0.5];
    }
    let mut e = vec![c[0] - 0.5 * (c[1] - c[0])];
    for w in c.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(c[c.len() - 1] + 0.5 * (c[c.len() - 1] - c[c.len() - 2]));
    e
}

/// The axes of a map of cells over edges `ex`, `ey` (the heat and category maps): a bold
/// title of `title.1` px, the axis labels, no mesh.
fn cell_chart<'a, 'b>(
    area: &'a DrawingArea<BitMapBackend<'b>, Shift>,
    title: (&str, u32),
    (ex, ey): (&[f64], &[f64]),
    (x_label, y_label): (&str, &str),
) -> DrawResult<
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>,
> {
    let mut chart = ChartBuilder::on(area)
        .caption(title.0, (FONT, title.1).into_font().style(FontStyle::Bold))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(ex[0]..ex[ex.len() - 1], ey[0]..ey[ey.len() - 1])?;
    chart.configure_mesh().disable_mesh().x_desc(x_label).y_desc(y_label).label_style((FONT, 15)).axis_desc_style((FONT, 18)).draw()?;
    Ok(chart)
}

fn draw_heat(root: &DrawingArea<BitMapBackend, Shift>, map: &HeatMap, vr: (f64, f64)) -> DrawResult<()> {
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    let (main, bar) = root.split_horizontally(w.saturating_sub(130));
    let ex = edges(&map.xs);
    let ey = edges(&map.ys);
    let mut chart = cell_chart(&main, (&map.title, 24), (&ex, &ey), (&map.x_label, &map.y_label))?;
    let norm = |v: f64| (v - vr.0) / (vr.1 - vr.0);
    chart.draw_series(map.ys.iter().enumerate().flat_map(|(j, _)| {
        let (ex, ey) = (&ex, &ey);
        map.xs.iter().enumerate().map(move |(i, _)| {
            let v = map.values[j][i];
            let color = if v.is_finite() { viridis(norm(v)) } else { RGBColor(215, 215, 215) };
            Rectangle::new([(ex[i], ey[j]), (ex[i + 1], ey[j + 1])], color.filled())
        })
    }))?;
    for (k, (level, label)) in map.contours.iter().enumerate() {
        let segs = contour_segments(&map.xs, &map.ys, &map.values, *level);
        let color = if k == 0 { WHITE } else { palette(k + 3) };
        let anno = chart.draw_series(segs.into_iter().map(|s| PathElement::new(vec![s[0], s[1]], color.stroke_width(3))))?;
        anno.label(label.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], color.stroke_width(3)));
    }
    for (i, s) in map.overlay.iter().enumerate() {
        let color = palette(s.color.unwrap_or(i + 1));
        let pts: Vec<_> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        let anno = match s.mark {
            Mark::Points => chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))?,
            _ => chart.draw_series(LineSeries::new(pts, color.stroke_width(2)))?,
        };
        if !s.label.is_empty() {
            anno.label(s.label.clone()).legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        }
    }
    if !map.contours.is_empty() || map.overlay.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(RGBColor(120, 120, 120).mix(0.8))
            .border_style(BLACK)
            .label_font((FONT, 15).into_font().color(&WHITE))
            .draw()?;
    }
    // Colour bar.
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(60)
        .margin_bottom(68)
        .margin_right(10)
        .y_label_area_size(75)
        .set_label_area_size(LabelAreaPosition::Left, 0)
        .set_label_area_size(LabelAreaPosition::Right, 75)
        .build_cartesian_2d(0.0..1.0, vr.0..vr.1)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(&map.value_label)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()?;
    let n = 100;
    cb.draw_series((0..n).map(|k| {
        let a = vr.0 + (vr.1 - vr.0) * k as f64 / n as f64;
        let b = vr.0 + (vr.1 - vr.0) * (k + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], viridis((k as f64 + 0.5) / n as f64).filled())
    }))?;
    Ok(())
}

/// A map of classes over a 2-D grid (which outcome won in each cell), with a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct CategoryMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Cell centres along x and y (any spacing; each cell reaches halfway to its neighbours).
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    /// `classes[j][i]`: class index of the cell (xs[i], ys[j]); `None` is drawn light grey.
    pub classes: Vec<Vec<Option<usize>>>,
    /// Name of each class, coloured by the palette in this order.
    pub labels: Vec<String>,
    /// Lines or points drawn over the cells (measured edges), black.
    pub overlay: Vec<Series>,
    pub size: (u32, u32),
}

/// Colour of class `k`: the palette with its two blues apart (the sky blue moved last).
fn category_color(k: usize) -> RGBColor {
    const ORDER: [usize; 8] = [0, 1, 2, 3, 4, 7, 6, 5];
    palette(ORDER[k % ORDER.len()] + 8 * (k / ORDER.len()))
}

/// Draw a [`CategoryMap`] to a PNG file.
pub fn category_map(path: impl AsRef<Path>, map: &CategoryMap) -> Result<(), PlotError> {
    let path = path.as_ref();
    prepare(path)?;
    if map.xs.is_empty() || map.ys.is_empty() || map.classes.len() != map.ys.len() || map.classes.iter().any(|r| r.len() != map.xs.len()) {
        return Err(err(path, "category map classes must be ys.len() rows of xs.len() cells"));
    }
    if map.classes.iter().flatten().flatten().any(|c| *c >= map.labels.len()) {
        return Err(err(path, "a cell's class has no label"));
    }
    let root = BitMapBackend::new(path, map.size).into_drawing_area();
    draw_categories(&root, map).map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))
}

fn draw_categories(root: &DrawingArea<BitMapBackend, Shift>, map: &CategoryMap) -> DrawResult<()> {
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    // The legend gets its own pane on the right, so it hides no cell.
    let (main, side) = root.split_horizontally(w.saturating_sub(340));
    let (ex, ey) = (edges(&map.xs), edges(&map.ys));
    let mut chart = cell_chart(&main, (&map.title, 22), (&ex, &ey), (&map.x_label, &map.y_label))?;
    chart.draw_series(map.classes.iter().enumerate().flat_map(|(j, row)| {
        let (ex, ey) = (&ex, &ey);
        row.iter().enumerate().map(move |(i, c)| {
            let color = c.map_or(RGBColor(215, 215, 215), category_color);
            Rectangle::new([(ex[i], ey[j]), (ex[i + 1], ey[j + 1])], color.filled())
        })
    }))?;
    let style = BLACK.stroke_width(2);
    for s in &map.overlay {
        let pts: Vec<_> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        match s.mark {
            Mark::Points => chart.draw_series(pts.into_iter().map(move |p| Circle::new(p, 5, style)))?,
            Mark::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, style))?,
            _ => chart.draw_series(LineSeries::new(pts, style))?,
        };
    }
    // Legend: the classes that occur, then the overlays, each with its sample.
    let text = (FONT, 15).into_font();
    let mut y = 70;
    for (k, label) in map.labels.iter().enumerate() {
        if !map.classes.iter().flatten().any(|c| *c == Some(k)) {
            continue;
        }
        side.draw(&Rectangle::new([(8, y - 8), (26, y + 8)], category_color(k).filled()))?;
        side.draw(&Text::new(label.clone(), (34, y - 8), text.clone()))?;
        y += 26;
    }
    for s in map.overlay.iter().filter(|s| !s.label.is_empty()) {
        y += 6;
        match s.mark {
            Mark::Points => side.draw(&Circle::new((17, y), 5, style))?,
            Mark::Dashed => side
                .draw(&PathElement::new(vec![(6, y), (13, y), (17, y), (17, y)], style))
                .and(side.draw(&PathElement::new(vec![(21, y), (28, y)], style)))?,
            _ => side.draw(&PathElement::new(vec![(6, y), (28, y)], style))?,
        }
        side.draw(&Text::new(s.label.clone(), (34, y - 8), text.clone()))?;
        y += 26;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contour_of_a_plane_is_the_straight_line() {
        // v = x + y crosses 1 on the line y = 1 − x: every segment end must lie on it.
        let xs: Vec<f64> = (0..5).map(|i| i as f64 * 0.25).collect();
        let ys = xs.clone();
        let v: Vec<Vec<f64>> = ys.iter().map(|y| xs.iter().map(|x| x + y).collect()).collect();
        let segs = contour_segments(&xs, &ys, &v, 1.0 + 1e-9);
        assert!(!segs.is_empty());
        for s in &segs {
            for p in s {
                assert!((p.0 + p.1 - 1.0).abs() < 1e-6, "{p:?}");
            }
        }
    }

    #[test]
    fn plots_are_written_as_png_files() {
        let dir = std::env::temp_dir().join(format!("cricket-plot-test-{}", std::process::id()));
        let lp = LinePlot::new("Test", "x [m]", "y [J]")
            .with(Series::line("a", vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (3.0, 2.0)]))
            .with(Series::points("b", vec![(0.5, 2.0)]));
        line_plot(dir.join("line.png"), &lp).unwrap();
        let hm = HeatMap::new(
            "Field",
            "x [m]",
            "y [s]",
            "E [J]",
            vec![0.0, 1.0, 2.0],
            vec![0.0, 1.0],
            vec![vec![1.0, 2.0, f64::NAN], vec![2.0, 3.0, 4.0]],
        )
        .contour(2.5, "E = 2.5 J");
        heat_map(dir.join("heat.png"), &hm).unwrap();
        for f in ["line.png", "heat.png"] {
            let bytes = std::fs::read(dir.join(f)).unwrap();
            assert_eq!(&bytes[1..4], b"PNG");
        }
        let bad = HeatMap::new("x", "x", "y", "v", vec![0.0], vec![0.0], vec![]);
        assert!(heat_map(dir.join("bad.png"), &bad).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }
}
