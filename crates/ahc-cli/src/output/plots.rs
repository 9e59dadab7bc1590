//! Line charts as SVG and PNG (plotters), with an embedded font so a bare machine renders text.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

/// One curve.
pub struct Series<'a> {
    pub name: &'a str,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
}

/// A chart: title, axis labels with units, curves, optional horizontal reference lines.
pub struct Chart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: Vec<Series<'a>>,
    pub hlines: Vec<(&'a str, f64, RGBColor)>,
    /// Fixed x range (a zoom); the data range otherwise.
    pub x_range: Option<(f64, f64)>,
}

pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

fn bounds(chart: &Chart) -> ((f64, f64), (f64, f64)) {
    let (x0, x1) = chart.x_range.unwrap_or_else(|| {
        let xs = chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0));
        xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        })
    });
    let in_x = |p: &&(f64, f64)| p.0 >= x0 && p.0 <= x1;
    let ys = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().filter(in_x).map(|p| p.1))
        .chain(chart.hlines.iter().map(|h| h.1));
    let (mut y0, mut y1) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if !(y0.is_finite() && y1.is_finite()) {
        (y0, y1) = (0.0, 1.0);
    }
    let pad = ((y1 - y0) * 0.08).max(1e-9 * y1.abs().max(1.0));
    ((x0, x1.max(x0 + 1e-9)), (y0 - pad, y1 + pad))
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    chart: &Chart,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e:?}"))?;
    let ((x0, x1), (y0, y1)) = bounds(chart);
    let mut c = ChartBuilder::on(&root)
        .caption(chart.title, ("sans-serif", 24))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(78)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| anyhow!("{e:?}"))?;
    c.configure_mesh()
        .x_desc(chart.x_label)
        .y_desc(chart.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    for (name, y, color) in &chart.hlines {
        let color = *color;
        let line = c
            .draw_series(LineSeries::new([(x0, *y), (x1, *y)], color.stroke_width(2)))
            .map_err(|e| anyhow!("{e:?}"))?;
        // A second line of a pair (the −100 % of ±100 %) gets no legend entry of its own.
        if !name.is_empty() {
            line.label(*name).legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
    }
    for s in &chart.series {
        let color = s.color;
        let pts = s.points.iter().copied().filter(|p| p.0 >= x0 && p.0 <= x1);
        c.draw_series(LineSeries::new(pts, color.stroke_width(2)))
            .map_err(|e| anyhow!("{e:?}"))?
            .label(s.name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    root.present().map_err(|e| anyhow!("{e:?}"))?;
    Ok(())
}

/// Write `DIR/NAME.svg` and `DIR/NAME.png` (960 × 540).
pub fn write_chart(dir: &Path, name: &str, chart: &Chart) -> Result<()> {
    register_font();
    std::fs::create_dir_all(dir)?;
    let svg = dir.join(format!("{name}.svg"));
    let png = dir.join(format!("{name}.png"));
    let tmp_svg = dir.join(format!(".{name}.svg.tmp"));
    let tmp_png = dir.join(format!(".{name}.tmp.png"));
    draw(
        SVGBackend::new(&tmp_svg, (960, 540)).into_drawing_area(),
        chart,
    )?;
    draw(
        BitMapBackend::new(&tmp_png, (960, 540)).into_drawing_area(),
        chart,
    )?;
    std::fs::rename(&tmp_svg, &svg)?;
    std::fs::rename(&tmp_png, &png)?;
    Ok(())
}
