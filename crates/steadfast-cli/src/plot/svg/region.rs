//! Fig. 6.3: the valid normal-force distributions V_N, the stable ones S and
//! the classified grid points, for n_z = 2 (polygons) and n_z = 1 (segments).

use plotters::prelude::*;

use super::chart::colour::{STABLE, STABLE_EDGE, STABLE_REGION, UNSTABLE, VALID, VALID_EDGE};
use super::chart::{
    extent, finite, padded, render, side_legend, tick, titled, Mark, PlotError, FONT,
};

/// A grid point of the normal-force parameter space and its class.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionPoint {
    /// Its coordinates (the two free normal-force parameters).
    pub at: [f64; 2],
    /// Whether friction can hold the body at this distribution.
    pub stable: bool,
}

/// n_z = 2: V_N and S as convex polygons with the grid points.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionPlot {
    /// Shown under the title: scenario, load step.
    pub subtitle: String,
    /// Axis labels with units, e.g. `["λ_n5 (N)", "λ_n6 (N)"]`.
    pub axes: [String; 2],
    /// Vertices of V_N in order (at least three).
    pub valid: Vec<[f64; 2]>,
    /// Vertices of S in order; empty when S = ∅, one or two when degenerate.
    pub stable: Vec<[f64; 2]>,
    /// The classified grid points.
    pub points: Vec<RegionPoint>,
    /// Percentage stability, %, for the legend.
    pub percentage: Option<f64>,
}

/// A grid point on the one free normal-force parameter and its class.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentPoint {
    /// Its coordinate.
    pub at: f64,
    /// Whether friction can hold the body at this distribution.
    pub stable: bool,
}

/// n_z = 1: V_N and S are intervals of the one free parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentPlot {
    /// Shown under the title.
    pub subtitle: String,
    /// Axis label with unit, e.g. `"λ_n5 (N)"`.
    pub axis: String,
    /// V_N = [lo, hi].
    pub valid: [f64; 2],
    /// S = [lo, hi] ⊆ V_N, `None` when S = ∅.
    pub stable: Option<[f64; 2]>,
    /// The classified grid points.
    pub points: Vec<SegmentPoint>,
    /// Percentage stability, %, for the legend.
    pub percentage: Option<f64>,
}

const TITLE: &str = "Stable and unstable normal-force distributions (thesis Fig. 6.3)";

fn s_label(percentage: Option<f64>) -> String {
    match percentage {
        Some(p) => format!("S, stable distributions ({p:.1} % of V_N)"),
        None => "S, stable distributions".into(),
    }
}

fn check_points2(field: &str, pts: &[[f64; 2]]) -> Result<(), PlotError> {
    for (i, v) in pts.iter().enumerate() {
        for (k, &x) in v.iter().enumerate() {
            finite(|| format!("region.{field}[{i}][{k}]"), x)?;
        }
    }
    Ok(())
}

/// The legend column shared by both forms; the grid-point entries only
/// when there are grid points to show (`stable`, `unstable`: how many).
fn legend_entries(
    empty_s: bool,
    percentage: Option<f64>,
    stable: usize,
    unstable: usize,
) -> Vec<(Mark, String)> {
    let mut entries = vec![
        (
            Mark::Swatch(VALID.filled()),
            "V_N, valid normal-force distributions".into(),
        ),
        (
            Mark::Swatch(STABLE_REGION.filled()),
            if empty_s {
                "S = ∅: no stable distribution".into()
            } else {
                s_label(percentage)
            },
        ),
    ];
    if stable > 0 {
        entries.push((Mark::Dot(STABLE), "stable grid point".into()));
    }
    if unstable > 0 {
        entries.push((Mark::Dot(UNSTABLE), "unstable grid point".into()));
    }
    entries
}

/// How many of `points` are stable and how many not.
fn counts(stable: impl Iterator<Item = bool>) -> (usize, usize) {
    stable.fold((0, 0), |(s, u), x| if x { (s + 1, u) } else { (s, u + 1) })
}

/// Fig. 6.3 for n_z = 2.
pub fn region_svg(p: &RegionPlot) -> Result<String, PlotError> {
    if p.valid.len() < 3 {
        return Err(PlotError(format!(
            "region.valid: V_N needs at least 3 vertices, got {}",
            p.valid.len()
        )));
    }
    check_points2("valid", &p.valid)?;
    check_points2("stable", &p.stable)?;
    let grid: Vec<[f64; 2]> = p.points.iter().map(|q| q.at).collect();
    check_points2("points", &grid)?;
    let all = || p.valid.iter().chain(&p.stable).chain(&grid);
    let (xlo, xhi) = extent(all().map(|v| v[0]));
    let (ylo, yhi) = extent(all().map(|v| v[1]));
    let xy = |v: &[f64; 2]| (v[0], v[1]);
    let closed =
        |vs: &[[f64; 2]]| -> Vec<(f64, f64)> { vs.iter().chain(vs.first()).map(xy).collect() };
    render((950, 650), |root| {
        let area = titled(root, TITLE, &p.subtitle)?;
        let (area, legend) = area.split_horizontally(640);
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(padded(xlo, xhi, 0.05), padded(ylo, yhi, 0.05))?;
        chart
            .configure_mesh()
            .x_desc(p.axes[0].as_str())
            .y_desc(p.axes[1].as_str())
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        chart.draw_series(std::iter::once(Polygon::new(
            p.valid.iter().map(xy).collect::<Vec<_>>(),
            VALID.filled(),
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            closed(&p.valid),
            VALID_EDGE.stroke_width(2),
        )))?;
        // S may be empty or degenerate (a point or an edge).
        if p.stable.len() >= 3 {
            chart.draw_series(std::iter::once(Polygon::new(
                p.stable.iter().map(xy).collect::<Vec<_>>(),
                STABLE_REGION.filled(),
            )))?;
        }
        if !p.stable.is_empty() {
            let width = if p.stable.len() >= 3 { 2 } else { 3 };
            chart.draw_series(std::iter::once(PathElement::new(
                closed(&p.stable),
                STABLE_EDGE.stroke_width(width),
            )))?;
        }
        chart.draw_series(p.points.iter().map(|q| {
            let c = if q.stable { STABLE } else { UNSTABLE };
            Circle::new((q.at[0], q.at[1]), 4, c.filled())
        }))?;
        {
            let (s, u) = counts(p.points.iter().map(|q| q.stable));
            side_legend(
                &legend,
                &legend_entries(p.stable.is_empty(), p.percentage, s, u),
            )
        }
    })
}

/// Fig. 6.3 for n_z = 1: V_N and S as bands on the one parameter's axis.
pub fn segment_svg(p: &SegmentPlot) -> Result<String, PlotError> {
    finite(|| "segment.valid[0]".into(), p.valid[0])?;
    finite(|| "segment.valid[1]".into(), p.valid[1])?;
    if p.valid[0] > p.valid[1] {
        return Err(PlotError("segment.valid: lower end above upper end".into()));
    }
    if let Some(s) = p.stable {
        finite(|| "segment.stable[0]".into(), s[0])?;
        finite(|| "segment.stable[1]".into(), s[1])?;
        if s[0] > s[1] {
            return Err(PlotError(
                "segment.stable: lower end above upper end".into(),
            ));
        }
    }
    for (i, q) in p.points.iter().enumerate() {
        finite(|| format!("segment.points[{i}]"), q.at)?;
    }
    let (xlo, xhi) = extent(
        p.valid
            .iter()
            .chain(p.stable.iter().flatten())
            .copied()
            .chain(p.points.iter().map(|q| q.at)),
    );
    render((950, 300), |root| {
        let area = titled(root, TITLE, &p.subtitle)?;
        let (area, legend) = area.split_horizontally(640);
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(20)
            .build_cartesian_2d(padded(xlo, xhi, 0.05), -1.0..1.0)?;
        chart
            .configure_mesh()
            .disable_y_axis()
            .disable_y_mesh()
            .x_desc(p.axis.as_str())
            .x_label_formatter(&|v| tick(*v))
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        let band = |lo: f64, hi: f64, h: f64| [(lo, -h), (hi, h)];
        chart.draw_series(std::iter::once(Rectangle::new(
            band(p.valid[0], p.valid[1], 0.5),
            VALID.filled(),
        )))?;
        if let Some(s) = p.stable {
            chart.draw_series(std::iter::once(Rectangle::new(
                band(s[0], s[1], 0.3),
                STABLE_REGION.filled(),
            )))?;
        }
        chart.draw_series(p.points.iter().map(|q| {
            let c = if q.stable { STABLE } else { UNSTABLE };
            Circle::new((q.at, 0.0), 4, c.filled())
        }))?;
        {
            let (s, u) = counts(p.points.iter().map(|q| q.stable));
            side_legend(
                &legend,
                &legend_entries(p.stable.is_none(), p.percentage, s, u),
            )
        }
    })
}
