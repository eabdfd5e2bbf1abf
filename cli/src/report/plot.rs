//! SVG line plots from plain data series (no physics here).
//!
//! The report draws every figure through [`render_svg`]: a [`Plot`] is a title,
//! axis labels, axis kinds (linear or logarithmic) and a list of [`Series`].
//! The SVG backend of `plotters` writes text as `<text>` elements, so no font
//! files are needed to produce the plots.

// A general helper: not every axis kind, pattern or legend place is used by the report.
#![allow(dead_code)]

use plotters::coord::Shift;
use plotters::prelude::*;

/// Kind of an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    Linear,
    Log,
}

/// Line pattern of a series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
    /// Markers only, no line.
    None,
}

/// One curve.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub dash: Dash,
    pub markers: bool,
    /// Index into the report's colour list; series with the same index share a colour.
    pub color: usize,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Series {
            label: label.into(),
            points,
            dash: Dash::Solid,
            markers: false,
            color,
        }
    }

    pub fn dashed(mut self) -> Self {
        self.dash = Dash::Dashed;
        self
    }

    pub fn dotted(mut self) -> Self {
        self.dash = Dash::Dotted;
        self
    }

    pub fn with_markers(mut self) -> Self {
        self.markers = true;
        self
    }

    pub fn markers_only(mut self) -> Self {
        self.markers = true;
        self.dash = Dash::None;
        self
    }
}

/// Where the legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
    MiddleRight,
    /// No legend in the plot (e.g. when a [`Plot::legend_panel`] shows it).
    Hidden,
}

/// A 2D line plot.
#[derive(Clone, Debug)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_axis: Axis,
    pub y_axis: Axis,
    pub series: Vec<Series>,
    /// Axis ranges; `None` = from the data (with a small margin on linear axes).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Draw the line y = 0 (force curves: attraction is below it).
    pub zero_line: bool,
    pub legend: Legend,
    /// Draw only the legend of `series` (no axes, no data): a shared legend panel.
    pub legend_only: bool,
}

impl Plot {
    /// A panel that shows only the legend of `series` (with `title` above it), for
    /// figures whose panels share one legend.
    pub fn legend_panel(title: impl Into<String>, series: Vec<Series>) -> Self {
        let mut p = Plot::new(title, "", "");
        p.series = series;
        p.legend_only = true;
        p
    }

    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Plot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_axis: Axis::Linear,
            y_axis: Axis::Linear,
            series: Vec::new(),
            x_range: None,
            y_range: None,
            zero_line: false,
            legend: Legend::UpperRight,
            legend_only: false,
        }
    }
}

/// Colour-blind friendly palette (Okabe & Ito 2008), then grey/black.
const COLORS: [RGBColor; 9] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

fn color(i: usize) -> RGBColor {
    COLORS[i % COLORS.len()]
}

/// Points that can be drawn on the given axes (finite, positive on log axes).
fn drawable(points: &[(f64, f64)], x: Axis, y: Axis) -> Vec<(f64, f64)> {
    points
        .iter()
        .copied()
        .filter(|&(px, py)| {
            px.is_finite() && py.is_finite() && (x == Axis::Linear || px > 0.0) && (y == Axis::Linear || py > 0.0)
        })
        .collect()
}

/// Drops points closer than 1/3000 of the plot's extent to the last point kept
/// (dense histories would otherwise make SVGs of megabytes); ends are kept.
fn thin(points: Vec<(f64, f64)>, plot: &Plot, span: [(f64, f64); 2]) -> Vec<(f64, f64)> {
    let map = |v: f64, axis: Axis, (lo, hi): (f64, f64)| match axis {
        Axis::Linear => (v - lo) / (hi - lo),
        Axis::Log => (v.ln() - lo.ln()) / (hi.ln() - lo.ln()),
    };
    let unit = |p: (f64, f64)| (map(p.0, plot.x_axis, span[0]), map(p.1, plot.y_axis, span[1]));
    let tol = 1.0 / 3000.0;
    let n = points.len();
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(n.min(4096));
    let mut last = (f64::NAN, f64::NAN);
    for (i, p) in points.into_iter().enumerate() {
        let u = unit(p);
        if i == 0 || i + 1 == n || (u.0 - last.0).abs() > tol || (u.1 - last.1).abs() > tol {
            out.push(p);
            last = u;
        }
    }
    out
}

/// Range of the data on one axis, widened so that it is never empty.
fn data_range(values: impl Iterator<Item = f64>, axis: Axis, zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if zero && axis == Axis::Linear {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if !lo.is_finite() || !hi.is_finite() {
        return match axis {
            Axis::Linear => (0.0, 1.0),
            Axis::Log => (0.1, 10.0),
        };
    }
    match axis {
        Axis::Linear => {
            let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
            (lo - 0.04 * span, hi + 0.04 * span)
        }
        Axis::Log => {
            // Whole decades look best on log axes.
            let (l, h) = (lo.log10().floor(), hi.log10().ceil());
            let h = if h <= l { l + 1.0 } else { h };
            (10f64.powf(l), 10f64.powf(h))
        }
    }
}

/// Tick label of a value on a log axis: 1e-3, 0.1, 1, 10, 1e3 ...
fn log_label(v: f64) -> String {
    if v <= 0.0 || !v.is_finite() {
        return String::new();
    }
    let l = v.log10();
    if (l - l.round()).abs() < 1e-9 {
        let p = l.round() as i32;
        match p {
            -1 => "0.1".into(),
            0 => "1".into(),
            1 => "10".into(),
            2 => "100".into(),
            _ => format!("1e{p}"),
        }
    } else {
        format!("{v:.1e}")
    }
}

fn linear_label(v: f64) -> String {
    let a = v.abs();
    // Ticks computed as sums of steps land a few ulp off zero.
    if a < 1e-12 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        format!("{v:.1e}")
    } else {
        // Shortest of a few fixed precisions that represents the tick exactly enough.
        for prec in 0..5 {
            let s = format!("{v:.prec$}");
            if (s.parse::<f64>().unwrap_or(f64::NAN) - v).abs() <= 1e-9 * a.max(1.0) {
                return s;
            }
        }
        format!("{v:.4}")
    }
}

fn legend_position(l: Legend) -> SeriesLabelPosition {
    match l {
        Legend::UpperRight => SeriesLabelPosition::UpperRight,
        Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
        Legend::LowerRight => SeriesLabelPosition::LowerRight,
        Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        Legend::MiddleRight | Legend::Hidden => SeriesLabelPosition::MiddleRight,
    }
}

type PlotResult = Result<(), Box<dyn std::error::Error>>;

/// Draws `plot` on the given axes; one body for all four linear/log combinations.
macro_rules! draw_on {
    ($area:expr, $plot:expr, $xr:expr, $yr:expr, $xfmt:expr, $yfmt:expr, $zero:expr, $span:expr) => {{
        let plot: &Plot = $plot;
        let mut chart = ChartBuilder::on($area)
            .caption(&plot.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d($xr, $yr)?;
        chart
            .configure_mesh()
            .x_desc(plot.x_label.as_str())
            .y_desc(plot.y_label.as_str())
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .x_label_formatter(&$xfmt)
            .y_label_formatter(&$yfmt)
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(200, 200, 200))
            .draw()?;
        if let Some((x0, x1)) = $zero {
            chart.draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.mix(0.6).stroke_width(1)))?;
        }
        let mut labelled = false;
        for s in &plot.series {
            let pts = thin(drawable(&s.points, plot.x_axis, plot.y_axis), plot, $span);
            let c = color(s.color);
            let style = c.stroke_width(2);
            let mut anno = match s.dash {
                Dash::Solid => chart.draw_series(LineSeries::new(pts.clone(), style))?,
                Dash::Dashed => chart.draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))?,
                Dash::Dotted => chart.draw_series(DashedLineSeries::new(pts.clone(), 2, 4, style))?,
                Dash::None => chart.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?,
            };
            if !s.label.is_empty() {
                labelled = true;
                let glyph = LegendGlyph {
                    dash: s.dash,
                    markers: s.markers,
                    style: c.stroke_width(2),
                    fill: c.filled(),
                };
                anno = anno.label(s.label.as_str());
                anno.legend(move |(x, y)| glyph.at((x, y)));
            }
            if s.markers {
                chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
            }
        }
        if labelled && plot.legend != Legend::Hidden {
            chart
                .configure_series_labels()
                .position(legend_position(plot.legend))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .label_font(("sans-serif", 15))
                .draw()?;
        }
        Ok(())
    }};
}

/// The legend sample of a series: a short line in its pattern, a marker if it has them.
#[derive(Clone, Copy)]
struct LegendGlyph {
    dash: Dash,
    markers: bool,
    style: ShapeStyle,
    fill: ShapeStyle,
}

impl LegendGlyph {
    /// The legend sample with its left end at backend coordinate `at`: always five
    /// segments (coordinates relative to `at`), so that every pattern has one type.
    fn at<'b, DB: DrawingBackend + 'b>(
        self,
        at: (i32, i32),
    ) -> impl plotters::element::IntoDynElement<'b, DB, (i32, i32)> + 'b {
        let segs: [(i32, i32); 5] = match self.dash {
            Dash::Solid => [(0, 5), (5, 10), (10, 15), (15, 20), (20, 24)],
            Dash::Dashed => [(0, 7), (11, 18), (22, 24), (0, 7), (11, 18)],
            Dash::Dotted => [(0, 2), (5, 7), (10, 12), (15, 17), (20, 22)],
            Dash::None => [(12, 12); 5],
        };
        let style = if self.dash == Dash::None {
            TRANSPARENT.stroke_width(0)
        } else {
            self.style
        };
        let seg = |i: usize| PathElement::new(vec![(segs[i].0, 0), (segs[i].1, 0)], style);
        let marker = if self.markers { 3 } else { 0 };
        EmptyElement::at(at) + seg(0) + seg(1) + seg(2) + seg(3) + seg(4) + Circle::new((12, 0), marker, self.fill)
    }
}

/// Draws one plot into a drawing area.
pub fn draw_plot(area: &DrawingArea<SVGBackend, Shift>, plot: &Plot) -> PlotResult {
    if plot.legend_only {
        let (x, mut y) = (60, 70);
        area.draw(&Text::new(plot.title.clone(), (x, y - 36), ("sans-serif", 20)))?;
        for s in &plot.series {
            let glyph = LegendGlyph {
                dash: s.dash,
                markers: s.markers,
                style: color(s.color).stroke_width(2),
                fill: color(s.color).filled(),
            };
            area.draw(&plotters::element::IntoDynElement::into_dyn(
                glyph.at::<SVGBackend>((x, y)),
            ))?;
            area.draw(&Text::new(s.label.clone(), (x + 34, y - 9), ("sans-serif", 18)))?;
            y += 32;
        }
        return Ok(());
    }
    let pts: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| drawable(&s.points, plot.x_axis, plot.y_axis))
        .collect();
    let (x0, x1) = plot
        .x_range
        .unwrap_or_else(|| data_range(pts.iter().map(|p| p.0), plot.x_axis, false));
    let (y0, y1) = plot
        .y_range
        .unwrap_or_else(|| data_range(pts.iter().map(|p| p.1), plot.y_axis, plot.zero_line));
    let zero = if plot.zero_line && plot.y_axis == Axis::Linear {
        Some((x0, x1))
    } else {
        None
    };
    let lin = |v: &f64| linear_label(*v);
    let log = |v: &f64| log_label(*v);
    let span = [(x0, x1), (y0, y1)];
    match (plot.x_axis, plot.y_axis) {
        (Axis::Linear, Axis::Linear) => draw_on!(area, plot, x0..x1, y0..y1, lin, lin, zero, span),
        (Axis::Log, Axis::Linear) => draw_on!(area, plot, (x0..x1).log_scale(), y0..y1, log, lin, zero, span),
        (Axis::Linear, Axis::Log) => draw_on!(area, plot, x0..x1, (y0..y1).log_scale(), lin, log, zero, span),
        (Axis::Log, Axis::Log) => {
            draw_on!(
                area,
                plot,
                (x0..x1).log_scale(),
                (y0..y1).log_scale(),
                log,
                log,
                zero,
                span
            )
        }
    }
}

/// Renders plots side by side (`columns` per row) into one SVG document.
pub fn render_svg_string(plots: &[Plot], columns: usize, panel: (u32, u32)) -> Result<String, String> {
    let columns = columns.max(1);
    let rows = plots.len().div_ceil(columns).max(1);
    let size = (panel.0 * columns as u32, panel.1 * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((rows, columns));
        for (area, plot) in areas.iter().zip(plots) {
            draw_plot(area, plot).map_err(|e| format!("plot '{}': {e}", plot.title))?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Renders plots (see [`render_svg_string`]) into the file `path`.
pub fn render_svg(path: &std::path::Path, plots: &[Plot], columns: usize, panel: (u32, u32)) -> Result<(), String> {
    let svg = render_svg_string(plots, columns, panel)?;
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_contains_labels_and_paths() {
        let mut p = Plot::new("Test title", "time t/t0", "force F/F0");
        p.zero_line = true;
        p.series.push(Series::line(
            "a = 0.5",
            (0..50).map(|i| (i as f64 * 0.1, (i as f64 * 0.1).sin())).collect(),
            0,
        ));
        p.series.push(
            Series::line(
                "dashed",
                (0..50).map(|i| (i as f64 * 0.1, (i as f64 * 0.1).cos())).collect(),
                1,
            )
            .dashed(),
        );
        let svg = render_svg_string(&[p], 1, (600, 400)).unwrap();
        for needle in [
            "Test title",
            "time t/t0",
            "force F/F0",
            "a = 0.5",
            "dashed",
            "<polyline",
        ] {
            assert!(svg.contains(needle), "missing {needle}");
        }
    }

    #[test]
    fn log_axes_skip_nonpositive_and_nan() {
        let mut p = Plot::new("log", "x", "y");
        p.x_axis = Axis::Log;
        p.y_axis = Axis::Log;
        p.series.push(
            Series::line(
                "s",
                vec![(0.0, 1.0), (1e-3, 1e-6), (f64::NAN, 1.0), (1.0, 1e-2), (10.0, -1.0)],
                2,
            )
            .with_markers(),
        );
        let svg = render_svg_string(&[p.clone(), p], 2, (400, 300)).unwrap();
        assert!(svg.contains("1e-3"));
        assert!(!svg.contains("NaN"));
    }

    #[test]
    fn thinning_keeps_ends_and_shape() {
        let p = Plot::new("t", "x", "y");
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64 * 1e-5, (i as f64 * 1e-5).sin()))
            .collect();
        let t = thin(pts.clone(), &p, [(0.0, 1.0), (0.0, 1.0)]);
        assert!(t.len() < 5000 && t.len() > 1000, "{}", t.len());
        assert_eq!(t.first(), pts.first());
        assert_eq!(t.last(), pts.last());
    }

    #[test]
    fn tick_labels() {
        assert_eq!(log_label(1e-3), "1e-3");
        assert_eq!(log_label(0.1), "0.1");
        assert_eq!(log_label(100.0), "100");
        assert_eq!(linear_label(0.5), "0.5");
        assert_eq!(linear_label(2.0), "2");
        assert_eq!(linear_label(-0.25), "-0.25");
        assert_eq!(linear_label(0.0), "0");
        assert_eq!(linear_label(-2.2e-16), "0");
    }

    #[test]
    fn data_range_is_never_empty() {
        let (a, b) = data_range([2.0, 2.0].into_iter(), Axis::Linear, false);
        assert!(a < 2.0 && b > 2.0);
        let (a, b) = data_range([3.0].into_iter(), Axis::Log, false);
        assert!(a <= 3.0 && b >= 3.0 && b > a);
        let (a, b) = data_range([0.5, 1.0].into_iter(), Axis::Linear, true);
        assert!(a < 0.0 && b > 1.0);
    }
}
