//! A heat map [`Figure`]: a value per cell of a rows × columns grid (η_rms over Hs × Tp), each
//! cell coloured on a scale shown beside it and labelled with its value; failing cells hatched,
//! outlined and labelled with what failed, cells without a value grey with why.

use crate::Result;
use crate::display::tick;
use crate::plots::{AXIS_PX, FAMILY, Figure, LABEL_PX, SIZE, TITLE_PX, err};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One cell of the map.
pub struct HeatCell {
    /// The coloured value (in the scale's unit); `None` = not computed (grey).
    pub value: Option<f64>,
    /// Lines of text in the cell: the value, what failed, why it is grey.
    pub text: Vec<String>,
    /// Hatched and outlined: the cell fails.
    pub fail: bool,
}

/// A heat map: `cells[row * columns.len() + col]`, row 0 drawn at the bottom.
pub struct HeatMap {
    pub title: String,
    /// One line under the title (what was run).
    pub subtitle: String,
    pub x_label: String,
    pub y_label: String,
    pub columns: Vec<String>,
    pub rows: Vec<String>,
    pub cells: Vec<HeatCell>,
    /// Colour scale `(low, high)` and its title; values outside take the end colours (the
    /// lowest tick then reads `≤ low`).
    pub scale: (f64, f64),
    pub scale_label: String,
    /// Legend text of the hatched cells and of the grey cells.
    pub fail_legend: String,
    pub blank_legend: String,
}

const FAIL: RGBColor = RGBColor(200, 20, 20);
const BLANK: RGBColor = RGBColor(205, 205, 205);

/// Viridis at nine stops (dark blue-purple = low, yellow = high): ordered in lightness, readable
/// in grey and for colour-blind readers.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// The colour of `t` in 0…1 on the viridis scale.
fn colour(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Black or white, whichever reads on `c`.
fn ink(c: RGBColor) -> RGBColor {
    let lum = 0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2);
    if lum > 140.0 { BLACK } else { WHITE }
}

/// Canvas layout [px]: title strip (title, subtitle and, below them, the colour bar's title),
/// left (row labels, axis title), right (colour bar), bottom (column labels, axis title, legend).
const TOP: i32 = 100;
const LEFT: i32 = 96;
const RIGHT: i32 = 130;
const BOTTOM: i32 = 96;
/// Spacing of the hatch lines [px].
const HATCH: i32 = 9;

fn text_style(px: u32, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
    TextStyle {
        font: (FAMILY, px).into_font(),
        color: color.to_backend_color(),
        pos: Pos::new(h, v),
    }
}

/// Diagonal lines across the pixel rectangle `(x0, y0)–(x1, y1)`, clipped to it.
fn hatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x0, y0): (i32, i32),
    (x1, y1): (i32, i32),
    color: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    // Lines x + y = c, from the top-left corner to the bottom-right one.
    let mut c = x0 + y0 + HATCH;
    while c < x1 + y1 {
        let (xa, xb) = ((c - y1).max(x0), (c - y0).min(x1));
        area.draw(&PathElement::new(
            vec![(xa, c - xa), (xb, c - xb)],
            color.mix(0.4).stroke_width(1),
        ))
        .map_err(err)?;
        c += HATCH;
    }
    Ok(())
}

impl Figure for HeatMap {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let (w, h) = (SIZE.0 as i32, SIZE.1 as i32);
        root.draw(&Text::new(
            self.title.clone(),
            (w / 2, 14),
            text_style(TITLE_PX, BLACK, HPos::Center, VPos::Top),
        ))
        .map_err(err)?;
        root.draw(&Text::new(
            self.subtitle.clone(),
            (w / 2, 42),
            text_style(LABEL_PX, RGBColor(80, 80, 80), HPos::Center, VPos::Top),
        ))
        .map_err(err)?;
        let (cols, rows) = (
            self.columns.len().max(1) as i32,
            self.rows.len().max(1) as i32,
        );
        let (px0, py0, px1, py1) = (LEFT, TOP, w - RIGHT, h - BOTTOM);
        let cw = (px1 - px0) / cols;
        let ch = (py1 - py0) / rows;
        let (px1, py0) = (px0 + cw * cols, py1 - ch * rows);
        let (lo, hi) = self.scale;
        let t = |v: f64| (v - lo) / (hi - lo).max(1e-12);
        let value_px = if ch < 50 || cw < 90 {
            LABEL_PX - 1
        } else {
            LABEL_PX + 1
        };
        for (k, cell) in self.cells.iter().enumerate() {
            let (r, c) = ((k as i32) / cols, (k as i32) % cols);
            let (x0, x1) = (px0 + c * cw, px0 + (c + 1) * cw);
            let (y0, y1) = (py1 - (r + 1) * ch, py1 - r * ch);
            let fill = cell.value.map_or(BLANK, |v| colour(t(v)));
            root.draw(&Rectangle::new([(x0, y0), (x1, y1)], fill.filled()))
                .map_err(err)?;
            let mut text_ink = ink(fill);
            if cell.fail {
                hatch(
                    &root,
                    (x0, y0),
                    (x1, y1),
                    if text_ink == WHITE { WHITE } else { BLACK },
                )?;
            }
            root.draw(&Rectangle::new([(x0, y0), (x1, y1)], WHITE.stroke_width(1)))
                .map_err(err)?;
            if cell.fail {
                root.draw(&Rectangle::new(
                    [(x0 + 2, y0 + 2), (x1 - 2, y1 - 2)],
                    FAIL.stroke_width(3),
                ))
                .map_err(err)?;
                // A white box keeps the label readable over the hatching.
                let n = cell.text.len() as i32;
                let bh = n * (value_px as i32 + 3) + 2;
                let (cx, cy) = ((x0 + x1) / 2, (y0 + y1) / 2);
                let font = TextStyle::from((FAMILY, value_px).into_font());
                let widest = cell
                    .text
                    .iter()
                    .map(|t| root.estimate_text_size(t, &font).map_or(0, |s| s.0 as i32))
                    .max()
                    .unwrap_or(0);
                let bw = (widest + 12).min(cw - 8);
                root.draw(&Rectangle::new(
                    [(cx - bw / 2, cy - bh / 2), (cx + bw / 2, cy + bh / 2)],
                    WHITE.mix(0.85).filled(),
                ))
                .map_err(err)?;
                text_ink = BLACK;
            }
            let n = cell.text.len() as i32;
            let line_h = value_px as i32 + 3;
            for (i, line) in cell.text.iter().enumerate() {
                let y = (y0 + y1) / 2 - (n - 1) * line_h / 2 + i as i32 * line_h;
                let color = if cell.fail && i > 0 { FAIL } else { text_ink };
                root.draw(&Text::new(
                    line.clone(),
                    ((x0 + x1) / 2, y),
                    text_style(value_px, color, HPos::Center, VPos::Center),
                ))
                .map_err(err)?;
            }
        }
        for (c, label) in self.columns.iter().enumerate() {
            let x = px0 + c as i32 * cw + cw / 2;
            root.draw(&Text::new(
                label.clone(),
                (x, py1 + 6),
                text_style(LABEL_PX, BLACK, HPos::Center, VPos::Top),
            ))
            .map_err(err)?;
        }
        for (r, label) in self.rows.iter().enumerate() {
            let y = py1 - r as i32 * ch - ch / 2;
            root.draw(&Text::new(
                label.clone(),
                (px0 - 8, y),
                text_style(LABEL_PX, BLACK, HPos::Right, VPos::Center),
            ))
            .map_err(err)?;
        }
        root.draw(&Text::new(
            self.x_label.clone(),
            ((px0 + px1) / 2, py1 + 28),
            text_style(AXIS_PX, BLACK, HPos::Center, VPos::Top),
        ))
        .map_err(err)?;
        root.draw(&Text::new(
            self.y_label.clone(),
            (22, (py0 + py1) / 2),
            text_style(AXIS_PX, BLACK, HPos::Center, VPos::Center)
                .transform(FontTransform::Rotate270),
        ))
        .map_err(err)?;
        self.colour_bar(&root, (px1 + 34, py0), py1)?;
        self.legend(&root, px0, h - 26)
    }
}

impl HeatMap {
    /// The colour scale, top = high, with five ticks and its title.
    fn colour_bar<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        (x, y0): (i32, i32),
        y1: i32,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let bw = 22;
        // Strips of 2 px that overlap by 1: a browser's anti-aliasing leaves no seams.
        for y in y0..y1 {
            let t = f64::from(y1 - y) / f64::from((y1 - y0).max(1));
            let bottom = (y + 2).min(y1);
            root.draw(&Rectangle::new(
                [(x, y), (x + bw, bottom)],
                colour(t).filled(),
            ))
            .map_err(err)?;
        }
        root.draw(&Rectangle::new(
            [(x, y0), (x + bw, y1)],
            BLACK.stroke_width(1),
        ))
        .map_err(err)?;
        let (lo, hi) = self.scale;
        let below = self.cells.iter().any(|c| c.value.is_some_and(|v| v < lo));
        for i in 0..=4 {
            let y = y1 - i * (y1 - y0) / 4;
            root.draw(&PathElement::new(vec![(x + bw, y), (x + bw + 5, y)], BLACK))
                .map_err(err)?;
            let value = tick(lo + f64::from(i) * (hi - lo) / 4.0);
            root.draw(&Text::new(
                if i == 0 && below {
                    format!("≤ {value}")
                } else {
                    value
                },
                (x + bw + 8, y),
                text_style(LABEL_PX, BLACK, HPos::Left, VPos::Center),
            ))
            .map_err(err)?;
        }
        root.draw(&Text::new(
            self.scale_label.clone(),
            (x + bw / 2, y0 - 8),
            text_style(LABEL_PX, BLACK, HPos::Center, VPos::Bottom),
        ))
        .map_err(err)?;
        Ok(())
    }

    /// What the hatched and the grey cells mean, in one row under the map.
    fn legend<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        x: i32,
        y: i32,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let font = TextStyle::from((FAMILY, LABEL_PX).into_font());
        let mut x = x;
        for (fail, text) in [(true, &self.fail_legend), (false, &self.blank_legend)] {
            let (a, b) = ((x, y - 9), (x + 30, y + 9));
            if fail {
                root.draw(&Rectangle::new([a, b], colour(0.6).filled()))
                    .map_err(err)?;
                hatch(root, a, b, BLACK)?;
                root.draw(&Rectangle::new([a, b], FAIL.stroke_width(3)))
                    .map_err(err)?;
            } else {
                root.draw(&Rectangle::new([a, b], BLANK.filled()))
                    .map_err(err)?;
            }
            root.draw(&Text::new(
                text.clone(),
                (x + 38, y),
                text_style(LABEL_PX, BLACK, HPos::Left, VPos::Center),
            ))
            .map_err(err)?;
            x += 38 + root.estimate_text_size(text, &font).map_err(err)?.0 as i32 + 30;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_from_dark_to_light() {
        assert_eq!(colour(0.0), RGBColor(68, 1, 84));
        assert_eq!(colour(1.0), RGBColor(253, 231, 37));
        assert_eq!(colour(f64::NAN), colour(0.0));
        assert_eq!(ink(colour(0.0)), WHITE);
        assert_eq!(ink(colour(1.0)), BLACK);
    }
}
