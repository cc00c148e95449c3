//! What every figure shares: the drawing area and its title, axis ranges
//! and ticks, legends, colours and the error type.

use std::fmt;
use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// An axis tick label: up to 4 decimals, trailing zeros dropped, and never
/// "-0" (a tick at a value rounded to zero is 0).
pub fn tick(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".into(),
        s => s.to_string(),
    }
}

/// Why a figure could not be drawn: bad data (the message names the field)
/// or a failure inside the drawing library.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotError(pub String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PlotError {}

impl From<DrawingAreaErrorKind<std::io::Error>> for PlotError {
    fn from(e: DrawingAreaErrorKind<std::io::Error>) -> Self {
        PlotError(format!("drawing failed: {e}"))
    }
}

/// The colours of the figures; tests count elements by them.
pub mod colour {
    use plotters::style::RGBColor;

    /// Inscribed pyramids (inner bound).
    pub const INSCRIBED: RGBColor = RGBColor(0x1F, 0x77, 0xB4);
    /// Outer pyramids (outer bound).
    pub const OUTER: RGBColor = RGBColor(0xFF, 0x7F, 0x0E);
    /// The exact cone.
    pub const CONE: RGBColor = RGBColor(0x33, 0x33, 0x33);
    /// V_N, the valid normal-force distributions.
    pub const VALID: RGBColor = RGBColor(0xD9, 0xD9, 0xD9);
    /// Outline of V_N.
    pub const VALID_EDGE: RGBColor = RGBColor(0x60, 0x60, 0x60);
    /// S, the stable distributions.
    pub const STABLE_REGION: RGBColor = RGBColor(0xA6, 0xDB, 0xA0);
    /// Outline of S.
    pub const STABLE_EDGE: RGBColor = RGBColor(0x1B, 0x78, 0x37);
    /// A stable grid point; also the guaranteed band.
    pub const STABLE: RGBColor = RGBColor(0x1A, 0x98, 0x50);
    /// An unstable grid point; also the unstable band.
    pub const UNSTABLE: RGBColor = RGBColor(0xD7, 0x30, 0x27);
    /// The partially stable band.
    pub const PARTIAL: RGBColor = RGBColor(0xFD, 0xAE, 0x61);
    /// x, y, z components of a vector series.
    pub const XYZ: [RGBColor; 3] = [
        RGBColor(0x37, 0x7E, 0xB8),
        RGBColor(0x4D, 0xAF, 0x4A),
        RGBColor(0x98, 0x4E, 0xA3),
    ];
    /// Further series (timing plot), cycled.
    pub const PALETTE: [RGBColor; 6] = [
        RGBColor(0x1F, 0x77, 0xB4),
        RGBColor(0xFF, 0x7F, 0x0E),
        RGBColor(0x2C, 0xA0, 0x2C),
        RGBColor(0x94, 0x67, 0xBD),
        RGBColor(0x8C, 0x56, 0x4B),
        RGBColor(0x33, 0x33, 0x33),
    ];
}

pub(super) const FONT: &str = "sans-serif";

/// Draws into an SVG of `size` pixels and returns its text.
pub(super) fn render(
    size: (u32, u32),
    draw: impl for<'a> FnOnce(&DrawingArea<SVGBackend<'a>, Shift>) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE)?;
        draw(&root)?;
        root.present()?;
    }
    Ok(buf)
}

/// Writes the title (and a smaller subtitle) across the top of `area` and
/// returns the rest; charts' own captions are too small for a figure title.
pub(super) fn titled<'a>(
    area: &DrawingArea<SVGBackend<'a>, Shift>,
    title: &str,
    subtitle: &str,
) -> Result<DrawingArea<SVGBackend<'a>, Shift>, PlotError> {
    let (w, _) = area.dim_in_pixel();
    let centre = Pos::new(HPos::Center, VPos::Top);
    area.draw(&Text::new(
        crate::output::printable(title).into_owned(),
        (w as i32 / 2, 10),
        TextStyle::from((FONT, 22).into_font()).pos(centre),
    ))?;
    let mut top = 40;
    if !subtitle.is_empty() {
        area.draw(&Text::new(
            crate::output::printable(subtitle).into_owned(),
            (w as i32 / 2, 38),
            TextStyle::from((FONT, 15).into_font())
                .pos(centre)
                .color(&RGBColor(0x40, 0x40, 0x40)),
        ))?;
        top = 60;
    }
    Ok(area.split_vertically(top).1)
}

/// `lo..hi` widened by `frac` of its span each side (one unit when empty).
pub(super) fn padded(lo: f64, hi: f64, frac: f64) -> Range<f64> {
    let span = hi - lo;
    if !span.is_finite() || span <= 0.0 {
        let w = if lo.is_finite() && lo != 0.0 {
            lo.abs() * 0.1
        } else {
            1.0
        };
        let c = if lo.is_finite() { lo } else { 0.0 };
        return (c - w)..(c + w);
    }
    (lo - frac * span)..(hi + frac * span)
}

/// Like [`padded`], with room at the top for an in-chart legend.
pub(super) fn headroom(lo: f64, hi: f64) -> Range<f64> {
    let r = padded(lo, hi, 0.08);
    let span = r.end - r.start;
    r.start..(r.end + 0.45 * span)
}

/// The smallest and largest of `xs` (`(+inf, -inf)` when empty).
pub(super) fn extent(xs: impl IntoIterator<Item = f64>) -> (f64, f64) {
    xs.into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        })
}

/// `Err` naming `field` unless `x` is finite.
pub(super) fn finite(field: impl FnOnce() -> String, x: f64) -> Result<(), PlotError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(PlotError(format!("{}: not a finite number ({x})", field())))
    }
}

/// A legend entry's sample.
#[derive(Clone, Copy)]
pub(super) enum Mark {
    /// A line segment.
    Line(ShapeStyle),
    /// A filled square.
    Swatch(ShapeStyle),
    /// A filled circle.
    Dot(RGBColor),
}

/// A legend drawn beside the chart, in its own column, so that it never
/// hides data (figures whose data fill the plotting area).
pub(super) fn side_legend(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    entries: &[(Mark, String)],
) -> Result<(), PlotError> {
    let left = Pos::new(HPos::Left, VPos::Center);
    for (i, (mark, label)) in entries.iter().enumerate() {
        let y = 30 + 22 * i as i32;
        match *mark {
            Mark::Line(s) => area.draw(&PathElement::new([(4, y), (26, y)], s))?,
            Mark::Swatch(s) => area.draw(&Rectangle::new([(6, y - 7), (24, y + 7)], s))?,
            Mark::Dot(c) => area.draw(&Circle::new((15, y), 4, c.filled()))?,
        }
        area.draw(&Text::new(
            label.clone(),
            (32, y),
            TextStyle::from((FONT, 14).into_font()).pos(left),
        ))?;
    }
    Ok(())
}
