//! Figures: line plots written as SVG and PNG, with title, axis labels with units and a legend.

use crate::common::write_file;
use anyhow::{anyhow, Context, Result};
use image::ImageEncoder;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;
use std::sync::Once;

/// One curve of a figure.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Markers instead of a line (measured or simulated points against an analytic curve).
    pub markers: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { label: label.into(), points, markers: false }
    }
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { label: label.into(), points, markers: true }
    }
}

/// A line plot; log axes plot log10 of the data with ticks labelled in the data's units.
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    /// The y-range in the data's units (None: all the data).
    pub y_range: Option<(f64, f64)>,
    pub series: Vec<Series>,
}

/// A tick label with four significant digits and no trailing zeros.
fn tick(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() < 1e-3 || v.abs() >= 1e5 {
        let s = format!("{v:.2e}");
        return match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.')),
            None => s,
        };
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A tick label of a linear axis spanning `span`: as [`tick`], with more decimals where the axis
/// spans little of its values' size (ticks between 1.1100 and 1.1112 must not all read 1.11).
fn tick_on(v: f64, span: f64) -> String {
    if !(span > 0.0 && span.is_finite() && v.is_finite() && (1e-3..1e5).contains(&v.abs())) {
        return tick(v);
    }
    let step_decimals = -(span / 10.0).log10().floor() as i32;
    let digits = step_decimals.max(3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Above this many points a line is drawn 1 px wide (more points than the plot has pixels across).
const DENSE_POINTS: usize = 1500;

/// Ticks of a log axis spanning log10 values `lo..hi`: 1, 2, 5 × 10^k, only the decades when that gives
/// more than 15, and 1…9 × 10^k when the span is too short for three.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let within = |mantissas: &[f64]| -> Vec<f64> {
        let (k0, k1) = (lo.floor() as i32, hi.ceil() as i32);
        (k0..=k1)
            .flat_map(|k| mantissas.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| (lo..=hi).contains(&v.log10()))
            .collect()
    };
    let ticks = within(&[1.0, 2.0, 5.0]);
    if ticks.len() > 15 {
        within(&[1.0])
    } else if ticks.len() < 3 {
        within(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
    } else {
        ticks
    }
}

/// Draws a figure twice, as `DIR/NAME.svg` and `DIR/NAME.png`.
/// Every figure's size, pixels.
const SIZE: (u32, u32) = (1100, 560);

fn save_both(
    dir: &Path,
    name: &str,
    svg_draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
    png_draw: impl FnOnce(&DrawingArea<BitMapBackend, Shift>) -> Result<()>,
) -> Result<()> {
    register_font();
    let svg = dir.join(format!("{name}.svg"));
    let png = dir.join(format!("{name}.png"));
    // Drawn in memory and written through `write_file`: a backend opening the path itself would
    // follow a link planted there.
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        svg_draw(&root).with_context(|| format!("cannot draw {}", svg.display()))?;
        root.present().map_err(|e| anyhow!("cannot draw {}: {e}", svg.display()))?;
    }
    let mut pixels = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, SIZE).into_drawing_area();
        png_draw(&root).with_context(|| format!("cannot draw {}", png.display()))?;
        root.present().map_err(|e| anyhow!("cannot draw {}: {e}", png.display()))?;
    }
    let mut encoded = Vec::new();
    image::codecs::png::PngEncoder::new(&mut encoded)
        .write_image(&pixels, SIZE.0, SIZE.1, image::ColorType::Rgb8)
        .with_context(|| format!("cannot encode {}", png.display()))?;
    write_file(&svg, text.as_bytes())?;
    write_file(&png, &encoded)
}

/// Twelve colours told apart at a glance (the "Paired"-free part of Tableau 10 and four more).
const COLORS: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(0, 0, 0),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
];

/// Width of the legend panel beside the axes, px.
const LEGEND_W: i32 = 230;

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
enum Swatch {
    Line,
    Marker,
    Bar,
}

/// The legend in its own panel right of the axes: it never covers data.
fn side_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, RGBColor, Swatch)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e:?}");
    let style = ("sans-serif", 13).into_font().color(&BLACK);
    for (i, (label, color, swatch)) in entries.iter().enumerate() {
        let y = 70 + 22 * i as i32;
        match swatch {
            Swatch::Line => {
                area.draw(&PathElement::new(vec![(8, y), (30, y)], color.stroke_width(2))).map_err(err)?
            }
            Swatch::Marker => area.draw(&Circle::new((19, y), 3, color.filled())).map_err(err)?,
            Swatch::Bar => {
                area.draw(&Rectangle::new([(12, y - 5), (26, y + 5)], color.filled())).map_err(err)?
            }
        }
        // Long labels are cut to the panel (the CSV keeps the full names).
        let text: String = if label.chars().count() > 30 {
            label.chars().take(29).collect::<String>() + "…"
        } else {
            label.clone()
        };
        area.draw(&Text::new(text, (36, y - 7), style.clone())).map_err(err)?;
    }
    Ok(())
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
        // The font is compiled in; failure here would be a build defect.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

impl Figure {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_log: false,
            y_log: false,
            y_range: None,
            series: Vec::new(),
        }
    }
    /// Shows y only within [lo, hi] (data units).
    pub fn y_within(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }
    pub fn log_x(mut self) -> Self {
        self.x_log = true;
        self
    }
    pub fn log_y(mut self) -> Self {
        self.y_log = true;
        self
    }
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Writes `DIR/NAME.svg` and `DIR/NAME.png`.
    pub fn save(&self, dir: &Path, name: &str) -> Result<()> {
        save_both(dir, name, |root| self.draw(root), |root| self.draw(root))
    }

    fn transform(&self, (x, y): (f64, f64)) -> Option<(f64, f64)> {
        let x = if self.x_log { (x > 0.0).then(|| x.log10())? } else { x };
        let y = if self.y_log { (y > 0.0).then(|| y.log10())? } else { y };
        (x.is_finite() && y.is_finite()).then_some((x, y))
    }

    fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let pts = self.series.iter().flat_map(|s| s.points.iter()).filter_map(|&p| self.transform(p));
        let (mut x0, mut x1, mut y0, mut y1) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for (x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !x0.is_finite() {
            return (0.0..1.0, 0.0..1.0);
        }
        if let Some((lo, hi)) = self.y_range {
            let t = |v: f64| if self.y_log { v.max(f64::MIN_POSITIVE).log10() } else { v };
            y0 = t(lo);
            y1 = t(hi);
        }
        let pad = |a: f64, b: f64| {
            let d = if b > a { (b - a) * 0.05 } else { a.abs().max(1.0) * 0.05 };
            (a - d)..(b + d)
        };
        (pad(x0, x1), pad(y0, y1))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e:?}");
        root.fill(&WHITE).map_err(err)?;
        let (xr, yr) = self.ranges();
        let (x_span, y_span) = (xr.end - xr.start, yr.end - yr.start);
        let (w, _) = root.dim_in_pixel();
        let (plot, side) = root.split_horizontally(w as i32 - LEGEND_W);
        let mut chart = ChartBuilder::on(&plot)
            .caption(&self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(xr, yr)
            .map_err(err)?;
        let fx = |v: &f64| tick_on(*v, x_span);
        let fy = |v: &f64| tick_on(*v, y_span);
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16));
        // Log axes get 1-2-5 ticks drawn below, not plotters' ticks at fractions of a decade.
        if self.x_log {
            mesh.disable_x_mesh().x_labels(0);
        }
        if self.y_log {
            mesh.disable_y_mesh().y_labels(0);
        }
        mesh.draw().map_err(err)?;
        let (xlo, xhi) = (chart.x_range().start, chart.x_range().end);
        let (ylo, yhi) = (chart.y_range().start, chart.y_range().end);
        let grid = RGBColor(225, 225, 225);
        let label = ("sans-serif", 14).into_font().color(&BLACK);
        if self.x_log {
            for v in log_ticks(xlo, xhi) {
                let x = v.log10();
                chart.draw_series(LineSeries::new([(x, ylo), (x, yhi)], grid)).map_err(err)?;
                let (px, py) = chart.backend_coord(&(x, ylo));
                plot.draw(&PathElement::new(vec![(px, py), (px, py + 5)], BLACK)).map_err(err)?;
                let style = label.clone().pos(Pos::new(HPos::Center, VPos::Top));
                plot.draw(&Text::new(tick(v), (px, py + 8), style)).map_err(err)?;
            }
        }
        if self.y_log {
            for v in log_ticks(ylo, yhi) {
                let y = v.log10();
                chart.draw_series(LineSeries::new([(xlo, y), (xhi, y)], grid)).map_err(err)?;
                let (px, py) = chart.backend_coord(&(xlo, y));
                plot.draw(&PathElement::new(vec![(px - 5, py), (px, py)], BLACK)).map_err(err)?;
                let style = label.clone().pos(Pos::new(HPos::Right, VPos::Center));
                plot.draw(&Text::new(tick(v), (px - 8, py), style)).map_err(err)?;
            }
        }
        let mut entries = Vec::new();
        for (i, s) in self.series.iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            let pts: Vec<(f64, f64)> = s.points.iter().filter_map(|&p| self.transform(p)).collect();
            if s.markers {
                let inside = pts.into_iter().filter(|p| p.1 >= ylo && p.1 <= yhi);
                chart.draw_series(inside.map(|p| Circle::new(p, 3, color.filled()))).map_err(err)?;
                entries.push((s.label.clone(), color, Swatch::Marker));
            } else {
                // A line breaks where it leaves the y-range (clamped to the edge it would read as data).
                let inside = |p: &(f64, f64)| p.1 >= ylo && p.1 <= yhi;
                for run in pts.split(|p| !inside(p)).filter(|run| run.len() > 1) {
                    // Dense series are drawn 1 px wide: plotters' 2 px polyline joins a reversal (a
                    // bang-bang field at the loop rate) with a miter spike across the whole image.
                    let width = if run.len() > DENSE_POINTS { 1 } else { 2 };
                    chart
                        .draw_series(LineSeries::new(run.to_vec(), color.stroke_width(width)))
                        .map_err(err)?;
                }
                entries.push((s.label.clone(), color, Swatch::Line));
            }
        }
        side_legend(&side, &entries)
    }
}

/// A grouped bar chart: one group per category, one bar per series in each group.
pub struct BarChart {
    pub title: String,
    pub y_label: String,
    pub categories: Vec<String>,
    /// (series label, one value per category).
    pub series: Vec<(String, Vec<f64>)>,
}

impl BarChart {
    /// Writes `DIR/NAME.svg` and `DIR/NAME.png`.
    pub fn save(&self, dir: &Path, name: &str) -> Result<()> {
        save_both(dir, name, |root| self.draw(root), |root| self.draw(root))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e:?}");
        root.fill(&WHITE).map_err(err)?;
        let n = self.categories.len().max(1) as f64;
        let top = self
            .series
            .iter()
            .flat_map(|(_, v)| v.iter())
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
            * 1.15;
        let cats = self.categories.clone();
        let (w, _) = root.dim_in_pixel();
        let (plot, side) = root.split_horizontally(w as i32 - LEGEND_W);
        let mut chart = ChartBuilder::on(&plot)
            .caption(&self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(0.0..n, 0.0..top.max(1e-12))
            .map_err(err)?;
        let fx = move |v: &f64| {
            let i = v.floor() as usize;
            if (v - i as f64 - 0.5).abs() < 0.26 {
                cats.get(i).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        let fy = |v: &f64| tick(*v);
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(self.categories.len() * 4 + 1)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(err)?;
        let k = self.series.len().max(1) as f64;
        let width = 0.8 / k;
        let mut entries = Vec::new();
        for (j, (label, values)) in self.series.iter().enumerate() {
            let color = COLORS[j % COLORS.len()];
            let bars: Vec<Rectangle<(f64, f64)>> = values
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(|(i, &v)| {
                    let x0 = i as f64 + 0.1 + j as f64 * width;
                    Rectangle::new([(x0, 0.0), (x0 + width * 0.95, v)], color.filled())
                })
                .collect();
            chart.draw_series(bars).map_err(err)?;
            entries.push((label.clone(), color, Swatch::Bar));
        }
        side_legend(&side, &entries)
    }
}

/// Zips two equal-length slices into plot points.
pub fn points(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

#[cfg(test)]
mod tests {
    use super::{log_ticks, tick, tick_on};

    #[test]
    fn ticks_of_a_narrow_axis_keep_the_digits_that_tell_them_apart() {
        let labels: Vec<String> =
            [1.1100, 1.1102, 1.1104, 1.1106].iter().map(|&v| tick_on(v, 0.0012)).collect();
        assert_eq!(labels, ["1.11", "1.1102", "1.1104", "1.1106"]);
        assert_eq!(tick_on(12.5, 40.0), tick(12.5));
        assert_eq!(tick_on(0.25, 1.0), "0.25");
    }

    #[test]
    fn log_ticks_are_one_two_five_per_decade() {
        let t = log_ticks(-0.31, 2.0); // 0.49 .. 100
        let want = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0];
        assert_eq!(t.len(), want.len(), "{t:?}");
        for (a, b) in t.iter().zip(want) {
            assert!((a - b).abs() < 1e-12 * b, "{t:?}");
        }
    }

    #[test]
    fn many_decades_keep_only_powers_of_ten_and_short_spans_get_more() {
        let t = log_ticks(-10.0, 0.0);
        assert_eq!(t.len(), 11, "{t:?}");
        let t = log_ticks(0.1, 0.5); // 1.26 .. 3.16
        assert_eq!(t, vec![2.0, 3.0], "{t:?}");
    }
}
