//! Pure figures: plain data in, SVG text out. Nothing here reads files,
//! calls an engine or looks at the clock, so the engines' owners can feed
//! these functions and the tests can include this module on its own.
//!
//! Text is emitted as SVG `<text>` elements (plotters' SVG backend without
//! its font features lays text out with a crude width estimate, which is all
//! an SVG needs: the viewer renders the glyphs), so no system fonts are used.

mod chart;
mod figures;
mod motion;
mod region;

pub use chart::{colour, tick, PlotError};
pub use figures::*;
pub use motion::*;
pub use region::*;
