//! Charts as SVG and PNG (plotters) with an embedded font, so a bare machine renders the same
//! text: the PNG is typeset here from the font's outlines, the SVG carries the font itself.
//! [`Chart`] draws curves (linear or log y), histograms and reference lines; any other
//! [`Figure`] (the operability heat map) is written the same way by [`write_chart`].

use crate::display::tick;
use crate::{Error, Result};
use ab_glyph::{Font, FontRef, Glyph, PxScale, ScaleFont, point};
use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontStyle;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind};
use std::path::Path;
use std::sync::{Once, OnceLock};

/// How a curve is drawn. Curves that lie on top of each other (a reference and what follows it)
/// stay visible when they differ in kind: a wide pale band below, a solid line, a dashed line on
/// top; charts draw them in that order whatever order the series come in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stroke {
    /// Wide and pale, drawn first: the thing the others are compared with (rig heave).
    Wide,
    Solid,
    /// Dashed, drawn last: the solid curve below shows through its gaps (references, commands).
    Dashed,
}

/// One curve.
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub stroke: Stroke,
}

/// A horizontal reference line: a limit or a level (relief pressure, zero force, the seabed).
pub struct Level {
    pub name: String,
    pub y: f64,
    pub color: RGBColor,
}

/// Time spans to shade over the whole height: when the run was slack, relieving, cavitating.
pub struct Band {
    pub name: String,
    pub spans: Vec<(f64, f64)>,
    pub color: RGBColor,
}

/// A vertical reference line: a value marked on the x axis (±significant residual, first
/// contact).
#[derive(Clone)]
pub struct Marker {
    pub name: String,
    pub x: f64,
    pub color: RGBColor,
}

/// Histogram bars `(from x, to x, height)`, drawn filled under the curves.
pub struct Histogram {
    pub name: String,
    pub bins: Vec<(f64, f64, f64)>,
    pub color: RGBColor,
}

/// A chart: title, axis labels with units, curves, reference lines and shaded spans.
#[derive(Default)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Levels; several with one name get one legend entry (the ±100 % pair).
    pub levels: Vec<Level>,
    pub bands: Vec<Band>,
    /// Fixed x range (a zoom); the data range otherwise.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; the padded data range otherwise. Points outside it are drawn at its edge.
    pub y_range: Option<(f64, f64)>,
    /// Logarithmic y axis (spectra); needs a positive y range.
    pub log_y: bool,
    pub histogram: Option<Histogram>,
    /// Vertical lines; several with one name get one legend entry (a ± pair).
    pub markers: Vec<Marker>,
}

/// Anything [`write_chart`] can render on a 960 × 540 canvas with the embedded font.
pub trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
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

/// Canvas of every chart [px].
pub const SIZE: (u32, u32) = (960, 540);
/// Font sizes [px]: title, axis titles, tick and legend labels. The report shows a chart about
/// 560 px wide (one column on a 600 px screen, each of two columns on a wider one; see
/// `report::layout`), 0.58 of the canvas: these sizes keep its smallest text above 11 px there.
/// The title stays at the labels' size: the longest titles (a sea run's with its crane-tip Hs)
/// already fill the canvas.
pub const TITLE_PX: u32 = 22;
pub const AXIS_PX: u32 = 22;
pub const LABEL_PX: u32 = 22;
/// Family name the charts ask for; plotters (layout) and the SVG `@font-face` both resolve it to
/// the embedded font.
pub const FAMILY: &str = "sans-serif";
/// Name of the embedded font inside SVG and HTML.
pub const FONT_NAME: &str = "ahc-ubuntu-light";

/// The embedded font (Ubuntu Light, from egui's default fonts).
fn font_bytes() -> &'static [u8] {
    epaint_default_fonts::UBUNTU_LIGHT
}

fn face() -> &'static FontRef<'static> {
    static FACE: OnceLock<FontRef<'static>> = OnceLock::new();
    FACE.get_or_init(|| FontRef::try_from_slice(font_bytes()).expect("the embedded font parses"))
}

/// Whether the embedded font draws `c` (else a chart must not use it).
pub fn has_glyph(c: char) -> bool {
    face().glyph_id(c).0 != 0
}

/// The em [px] of text drawn at `px`: the font is scaled so that ascent − descent is `px`, as
/// in the PNG and, through [`font_css`]'s `size-adjust`, in the SVG.
pub fn em_of(px: u32) -> f64 {
    let f = face();
    f64::from(px) * f64::from(f.units_per_em().unwrap_or(1000.0) / f.height_unscaled())
}

pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // plotters measures text with it (tick-label widths, label areas) for both backends.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, font_bytes());
    });
}

/// One line of text laid out with the font: positioned glyphs (baseline at y = ascent, so the
/// line box starts at y = 0), its advance width and height [px].
fn layout(text: &str, size: f64) -> (Vec<Glyph>, f32, f32) {
    let font = face().as_scaled(PxScale::from(size as f32));
    let mut caret = 0.0f32;
    let mut prev = None;
    let mut glyphs = Vec::with_capacity(text.len());
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            caret += font.kern(p, id);
        }
        glyphs.push(id.with_scale_and_position(font.scale(), point(caret, font.ascent())));
        caret += font.h_advance(id);
        prev = Some(id);
    }
    (glyphs, caret, font.height())
}

/// A raster backend whose text is typeset here.
///
/// plotters' `ab_glyph` text (0.3.7, `style/font/ab_glyph.rs`) draws each glyph's coverage at the
/// caret without adding the glyph's left side bearing (`px_bounds().min.x`): narrow glyphs with a
/// large bearing (l, i, t) shift left into their neighbour while the gap after them grows, which
/// turned "rig heave" into "righeave" and "payload" into "payl oad". Here every glyph is placed at
/// its real bounds; everything else goes to the wrapped backend unchanged.
struct Typeset<B>(B);

impl<B: DrawingBackend> DrawingBackend for Typeset<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_pixel(point, color)
    }
    fn draw_line<S: plotters_backend::BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_line(from, to, style)
    }
    fn draw_rect<S: plotters_backend::BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_path(path, style)
    }
    fn draw_circle<S: plotters_backend::BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let (_, w, h) = layout(text, style.size());
        Ok((w.ceil() as u32, h.ceil() as u32))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let (glyphs, w, h) = layout(text, style.size());
        let anchor = style.anchor();
        let dx = match anchor.h_pos {
            HPos::Left => 0.0,
            HPos::Center => -w / 2.0,
            HPos::Right => -w,
        };
        let dy = match anchor.v_pos {
            VPos::Top => 0.0,
            VPos::Center => -h / 2.0,
            VPos::Bottom => -h,
        };
        let turn = style.transform();
        let mut result = Ok(());
        for glyph in glyphs {
            let Some(outline) = face().outline_glyph(glyph) else {
                continue; // a space
            };
            let b = outline.px_bounds();
            outline.draw(|x, y, coverage| {
                let (tx, ty) = turn.transform(
                    (b.min.x + dx) as i32 + x as i32,
                    (b.min.y + dy) as i32 + y as i32,
                );
                if result.is_ok() && coverage > 0.0 {
                    result = self.0.draw_pixel(
                        (pos.0 + tx, pos.1 + ty),
                        BackendColor {
                            alpha: color.alpha * f64::from(coverage.min(1.0)),
                            rgb: color.rgb,
                        },
                    );
                }
            });
            result.as_ref().map_err(|_| {
                DrawingErrorKind::FontError(format!("drawing a glyph of {text:?} failed").into())
            })?;
        }
        Ok(())
    }
}

/// A drawing error of plotters as a render failure.
pub fn err<E: std::fmt::Debug>(e: E) -> Error {
    Error::Render(format!("{e:?}"))
}

/// The x range shown and a padded y range holding every point in it, every level and zero
/// when a level sits at zero.
fn bounds(chart: &Chart) -> ((f64, f64), (f64, f64)) {
    let bins = chart.histogram.iter().flat_map(|h| h.bins.iter());
    let (x0, x1) = chart.x_range.unwrap_or_else(|| {
        let xs = chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0))
            .chain(bins.clone().flat_map(|b| [b.0, b.1]))
            .chain(chart.markers.iter().map(|m| m.x));
        xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        })
    });
    let x_range = (x0, x1.max(x0 + 1e-9));
    if let Some(y) = chart.y_range {
        return (x_range, y);
    }
    let in_x = |p: &&(f64, f64)| p.0 >= x0 && p.0 <= x1;
    let ys = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().filter(in_x).map(|p| p.1))
        .chain(chart.levels.iter().map(|h| h.y))
        // Bars stand on zero.
        .chain(bins.flat_map(|b| [0.0, b.2]));
    let (mut y0, mut y1) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if !(y0.is_finite() && y1.is_finite()) {
        (y0, y1) = (0.0, 1.0);
    }
    let pad = ((y1 - y0) * 0.08).max(1e-9 * y1.abs().max(1.0));
    (x_range, (y0 - pad, y1 + pad))
}

/// What a legend entry shows before its name.
#[derive(Clone, Copy)]
enum Mark {
    Curve(Stroke, RGBColor),
    Level(RGBColor),
    Band(RGBColor),
    Bar(RGBColor),
}

/// Shape style of a curve of `stroke` (also its legend mark).
fn curve_style(stroke: Stroke, color: RGBColor) -> ShapeStyle {
    match stroke {
        Stroke::Wide => color.mix(0.35).stroke_width(7),
        Stroke::Solid | Stroke::Dashed => color.stroke_width(2),
    }
}

/// How often a curve turns back (its slope changes sign): more than once per 4 px is a zig-zag.
fn reversals(pts: &[(f64, f64)]) -> usize {
    pts.windows(3)
        .filter(|w| (w[1].1 - w[0].1) * (w[2].1 - w[1].1) < 0.0)
        .count()
}

/// [`curve_style`] for a curve denser than the pixels: thin, so no join overshoots.
fn dense_style(stroke: Stroke, color: RGBColor) -> ShapeStyle {
    match stroke {
        Stroke::Wide => color.mix(0.35).stroke_width(3),
        Stroke::Solid | Stroke::Dashed => color.stroke_width(1),
    }
}

/// Dash and gap [px] of dashed curves, and of levels (longer: they are limits, not data).
const CURVE_DASH: (i32, i32) = (7, 6);
const LEVEL_DASH: (i32, i32) = (14, 6);

/// Fill of a shaded band (also its legend mark).
fn band_style(color: RGBColor) -> ShapeStyle {
    color.mix(0.18).filled()
}

/// Fill of a histogram bar (also its legend mark).
fn bar_style(color: RGBColor) -> ShapeStyle {
    color.mix(0.55).filled()
}

/// Draw a polyline of `points` (pixel or data coordinates alike) in `stroke`.
fn polyline<DB: DrawingBackend, CT: plotters::coord::CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    points: Vec<CT::From>,
    style: ShapeStyle,
    dash: Option<(i32, i32)>,
) -> Result<()>
where
    CT::From: Clone,
    DB::ErrorType: 'static,
{
    match dash {
        Some((on, off)) => area.draw(&DashedPathElement::new(points, on, off, style)),
        None => area.draw(&PathElement::new(points, style)),
    }
    .map_err(err)
}

/// Legend entries in drawing order: the histogram, curves, levels and markers (one per name),
/// bands that have spans.
fn legend_entries(chart: &Chart) -> Vec<(&str, Mark)> {
    let mut out: Vec<(&str, Mark)> = chart
        .histogram
        .iter()
        .map(|h| (h.name.as_str(), Mark::Bar(h.color)))
        .collect();
    out.extend(
        chart
            .series
            .iter()
            .map(|s| (s.name.as_str(), Mark::Curve(s.stroke, s.color))),
    );
    let lines = chart.levels.iter().map(|l| (l.name.as_str(), l.color));
    for (name, color) in lines.chain(chart.markers.iter().map(|m| (m.name.as_str(), m.color))) {
        if !out.iter().any(|(n, _)| *n == name) {
            out.push((name, Mark::Level(color)));
        }
    }
    out.extend(
        chart
            .bands
            .iter()
            .filter(|b| !b.spans.is_empty())
            .map(|b| (b.name.as_str(), Mark::Band(b.color))),
    );
    out
}

/// Legend geometry [px]: mark length, gaps, row height, side margin.
const MARK_W: i32 = 30;
const ROW_H: i32 = 30;
const SIDE: i32 = 16;

/// The legend laid out in rows under the chart, where it never covers data: each entry's
/// x offset and row, and the strip height needed.
fn legend_layout<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[(&str, Mark)],
) -> Result<(Vec<(i32, i32)>, i32)> {
    let font = TextStyle::from((FAMILY, LABEL_PX).into_font());
    let width = SIZE.0 as i32 - 2 * SIDE;
    let (mut x, mut row) = (0, 0);
    let mut at = Vec::with_capacity(entries.len());
    for (name, _) in entries {
        let w = MARK_W + 6 + root.estimate_text_size(name, &font).map_err(err)?.0 as i32 + 22;
        if x > 0 && x + w > width {
            (x, row) = (0, row + 1);
        }
        at.push((x, row));
        x += w;
    }
    let rows = if entries.is_empty() { 0 } else { row + 1 };
    Ok((at, rows * ROW_H + 6))
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, Mark)],
    at: &[(i32, i32)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let text =
        TextStyle::from((FAMILY, LABEL_PX).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for ((name, mark), (x, row)) in entries.iter().zip(at) {
        let (x, y) = (SIDE + x, row * ROW_H + ROW_H / 2);
        let line = vec![(x, y), (x + MARK_W, y)];
        match *mark {
            Mark::Curve(stroke, color) => polyline(
                area,
                line,
                curve_style(stroke, color),
                (stroke == Stroke::Dashed).then_some((7, 4)),
            )?,
            Mark::Level(color) => polyline(area, line, color.stroke_width(2), Some((8, 4)))?,
            Mark::Band(color) | Mark::Bar(color) => {
                let fill = match *mark {
                    Mark::Bar(_) => bar_style(color),
                    _ => band_style(color),
                };
                area.draw(&Rectangle::new([(x, y - 7), (x + MARK_W, y + 7)], fill))
                    .map_err(err)?;
            }
        }
        area.draw(&Text::new(
            name.to_string(),
            (x + MARK_W + 6, y),
            text.clone(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

impl Figure for Chart {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let entries = legend_entries(self);
        let (at, legend_h) = legend_layout(&root, &entries)?;
        let (plot, legend) = root.split_vertically(SIZE.1 as i32 - legend_h);
        let ((x0, x1), (y0, y1)) = bounds(self);
        let mut builder = ChartBuilder::on(&plot);
        builder
            .caption(&self.title, (FAMILY, TITLE_PX))
            .margin(10)
            // Room for half of the last x tick label, which is centred on the right edge.
            .margin_right(34)
            .x_label_area_size(60)
            .y_label_area_size(96);
        if self.log_y {
            let c = builder
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .map_err(err)?;
            plot_area(c, self, &log_tick)?;
        } else {
            let c = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
            plot_area(c, self, &|v| tick(*v))?;
        }
        draw_legend(&legend, &entries, &at)?;
        root.present().map_err(err)?;
        Ok(())
    }
}

/// A tick of a logarithmic axis: plain between 0.01 and 10,000, else `2e-5`.
fn log_tick(v: &f64) -> String {
    if (0.01..1e4).contains(&v.abs()) {
        tick(*v)
    } else {
        format!("{v:e}")
    }
}

/// The mesh, bands, histogram, levels, markers and curves of `chart` on `c`, whose y axis is
/// linear or logarithmic.
fn plot_area<DB, Y>(
    mut c: ChartContext<'_, DB, Cartesian2d<RangedCoordf64, Y>>,
    chart: &Chart,
    y_fmt: &dyn Fn(&f64) -> String,
) -> Result<()>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let (x0, x1) = (c.x_range().start, c.x_range().end);
    let (y0, y1) = (c.y_range().start, c.y_range().end);
    let fmt = |v: &f64| tick(*v);
    c.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&fmt)
        .y_label_formatter(y_fmt)
        .label_style((FAMILY, LABEL_PX))
        .axis_desc_style((FAMILY, AXIS_PX))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(err)?;
    let area = c.plotting_area();
    // Bands first, so curves and levels stay on top of the shading; a span narrower than a few
    // pixels is widened to stay visible.
    let min_w = 0.004 * (x1 - x0);
    for b in &chart.bands {
        for &(a, e) in &b.spans {
            let mid = 0.5 * (a + e);
            let half = (0.5 * (e - a)).max(0.5 * min_w);
            area.draw(&Rectangle::new(
                [(mid - half, y0), (mid + half, y1)],
                band_style(b.color),
            ))
            .map_err(err)?;
        }
    }
    let clamp_y = |y: f64| y.clamp(y0, y1);
    if let Some(h) = &chart.histogram {
        for &(a, b, v) in &h.bins {
            let (a, b) = (a.max(x0), b.min(x1));
            if b > a && v > 0.0 {
                let corners = [(a, clamp_y(0.0)), (b, clamp_y(v))];
                area.draw(&Rectangle::new(corners, bar_style(h.color)))
                    .map_err(err)?;
                area.draw(&Rectangle::new(corners, h.color.stroke_width(1)))
                    .map_err(err)?;
            }
        }
    }
    for l in &chart.levels {
        polyline(
            area,
            vec![(x0, l.y), (x1, l.y)],
            l.color.stroke_width(2),
            Some(LEVEL_DASH),
        )?;
    }
    for m in chart.markers.iter().filter(|m| m.x >= x0 && m.x <= x1) {
        polyline(
            area,
            vec![(m.x, y0), (m.x, y1)],
            m.color.stroke_width(2),
            Some(LEVEL_DASH),
        )?;
    }
    let mut order: Vec<&Series> = chart.series.iter().collect();
    order.sort_by_key(|s| s.stroke);
    for s in order {
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|p| p.0 >= x0 && p.0 <= x1)
            .map(|p| (p.0, clamp_y(p.1)))
            .collect();
        let dash = (s.stroke == Stroke::Dashed).then_some(CURVE_DASH);
        // A curve that turns back every few pixels (a 20 min record): thick strokes' joins then
        // shoot spikes past the data (a −118 % spool over a −60 % record), so draw it thin.
        let style = if reversals(&pts) > SIZE.0 as usize / 4 {
            dense_style(s.stroke, s.color)
        } else {
            curve_style(s.stroke, s.color)
        };
        polyline(area, pts, style, dash)?;
    }
    Ok(())
}

/// Standard base64 (RFC 4648, padded) for the `data:` URL of the embedded font.
fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(ABC[(n >> (18 - 6 * i)) as usize & 63] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// CSS that makes every `<text>` use the embedded font: an `@font-face` with the font inline and
/// a rule that overrides plotters' `font-family="sans-serif"` attribute (a presentation
/// attribute loses to any style rule).
///
/// plotters writes `font-size` as its pixel size / 1.24, while the PNG (ab_glyph) scales the
/// font so that ascent − descent equals that pixel size; `size-adjust` makes the browser draw the
/// glyphs as large as the PNG does and as plotters measured them for the layout.
pub fn font_css() -> &'static str {
    static CSS: OnceLock<String> = OnceLock::new();
    CSS.get_or_init(|| {
        let f = face();
        let em_per_height = f.units_per_em().unwrap_or(1000.0) / f.height_unscaled();
        format!(
            "@font-face{{font-family:\"{FONT_NAME}\";src:url(data:font/ttf;base64,{});size-adjust:{:.2}%}}\
             svg text{{font-family:\"{FONT_NAME}\",sans-serif}}",
            base64(font_bytes()),
            100.0 * 1.24 * em_per_height
        )
    })
}

/// Opening and closing of the style element [`write_chart`] puts into each SVG; the report strips
/// it from every figure it inlines and carries the font once.
const STYLE_OPEN: &str = "<style id=\"ahc-font\">";
const STYLE_CLOSE: &str = "</style>";

/// `svg` without the embedded-font style element [`write_chart`] adds.
pub fn without_font(svg: &str) -> String {
    match svg.find(STYLE_OPEN) {
        Some(i) => match svg[i..].find(STYLE_CLOSE) {
            Some(j) => format!("{}{}", &svg[..i], &svg[i + j + STYLE_CLOSE.len()..]),
            None => svg.to_string(),
        },
        None => svg.to_string(),
    }
}

/// Write `DIR/NAME.svg` and `DIR/NAME.png` (960 × 540).
pub fn write_chart(dir: &Path, name: &str, chart: &impl Figure) -> Result<()> {
    register_font();
    std::fs::create_dir_all(dir).map_err(Error::io("create", dir))?;
    let mut svg = String::new();
    chart.draw(SVGBackend::with_string(&mut svg, SIZE).into_drawing_area())?;
    let open = svg
        .find("<svg")
        .and_then(|i| svg[i..].find('>').map(|j| i + j + 1));
    let open = open.ok_or_else(|| Error::Render("plotters wrote no <svg> element".into()))?;
    svg.insert_str(open, &format!("\n{STYLE_OPEN}{}{STYLE_CLOSE}", font_css()));
    crate::write_atomic(&dir.join(format!("{name}.svg")), svg.as_bytes())?;
    let png = dir.join(format!("{name}.png"));
    let tmp_png = dir.join(format!(".{name}.tmp.png"));
    chart.draw(Typeset(BitMapBackend::new(&tmp_png, SIZE)).into_drawing_area())?;
    std::fs::rename(&tmp_png, &png).map_err(Error::io("write", &png))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glyphs_the_charts_use() {
        for c in "ηΔ±−–×σ²√·≤".chars() {
            assert!(has_glyph(c), "{c}");
        }
        // Not in Ubuntu Light: charts outline a failing cell where the terminal table writes ✗.
        assert!(!has_glyph('✗'));
    }

    #[test]
    fn base64_matches_rfc4648() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    /// The bug plotters has: a glyph must start at its bearing, not at the caret.
    #[test]
    fn glyphs_keep_their_side_bearing() {
        let (glyphs, w, _) = layout("il", 15.0);
        let l = face().outline_glyph(glyphs[1].clone()).unwrap().px_bounds();
        assert!(
            l.min.x > glyphs[1].position.x,
            "the l starts right of its caret"
        );
        assert!(w > 0.0);
    }

    #[test]
    fn the_font_style_is_stripped_for_the_report() {
        let svg = format!("<svg a=\"1\">\n{STYLE_OPEN}x{STYLE_CLOSE}<text/></svg>");
        assert_eq!(without_font(&svg), "<svg a=\"1\">\n<text/></svg>");
    }
}
