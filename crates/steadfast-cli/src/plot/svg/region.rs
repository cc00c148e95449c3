//! Fig. 6.3: the valid normal-force distributions V_N, the stable ones S and
//! the classified grid points, for n_z = 2 (polygons) and n_z = 1 (segments).

use plotters::prelude::*;

use super::colour::{STABLE, STABLE_EDGE, STABLE_REGION, UNSTABLE, VALID, VALID_EDGE};
use super::{extent, finite, padded, render, titled, PlotError, FONT};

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
    render((700, 650), |root| {
        let area = titled(root, TITLE, &p.subtitle)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(padded(xlo, xhi, 0.05), padded(ylo, yhi, 0.05))?;
        chart
            .configure_mesh()
            .x_desc(p.axes[0].as_str())
            .y_desc(p.axes[1].as_str())
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        chart
            .draw_series(std::iter::once(Polygon::new(
                p.valid.iter().map(xy).collect::<Vec<_>>(),
                VALID.filled(),
            )))?
            .label("V_N, valid normal-force distributions")
            .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], VALID.filled()));
        chart.draw_series(std::iter::once(PathElement::new(
            closed(&p.valid),
            VALID_EDGE.stroke_width(2),
        )))?;
        // S may be degenerate (a point or an edge) or empty.
        let label = s_label(p.percentage);
        let swatch = |(x, y): (i32, i32)| {
            Rectangle::new([(x, y - 6), (x + 20, y + 6)], STABLE_REGION.filled())
        };
        match p.stable.len() {
            0 => {
                chart
                    .draw_series(std::iter::empty::<Polygon<(f64, f64)>>())?
                    .label("S = ∅: no stable distribution")
                    .legend(swatch);
            }
            1 | 2 => {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        closed(&p.stable),
                        STABLE_EDGE.stroke_width(3),
                    )))?
                    .label(label)
                    .legend(swatch);
            }
            _ => {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        p.stable.iter().map(xy).collect::<Vec<_>>(),
                        STABLE_REGION.filled(),
                    )))?
                    .label(label)
                    .legend(swatch);
                chart.draw_series(std::iter::once(PathElement::new(
                    closed(&p.stable),
                    STABLE_EDGE.stroke_width(2),
                )))?;
            }
        }
        draw_points(
            &mut chart,
            p.points.iter().map(|q| ((q.at[0], q.at[1]), q.stable)),
        )?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 14))
            .draw()?;
        Ok(())
    })
}

/// Grid points, stable and unstable, each class with one legend entry.
fn draw_points<'a, 'b>(
    chart: &mut ChartContext<
        'a,
        SVGBackend<'b>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    points: impl Iterator<Item = ((f64, f64), bool)> + Clone,
) -> Result<(), PlotError> {
    for (stable, c, label) in [
        (true, STABLE, "stable grid point"),
        (false, UNSTABLE, "unstable grid point"),
    ] {
        chart
            .draw_series(
                points
                    .clone()
                    .filter(move |&(_, s)| s == stable)
                    .map(move |(at, _)| Circle::new(at, 4, c.filled())),
            )?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    Ok(())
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
    render((800, 320), |root| {
        let area = titled(root, TITLE, &p.subtitle)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(20)
            .build_cartesian_2d(padded(xlo, xhi, 0.05), -1.0..1.6)?;
        chart
            .configure_mesh()
            .disable_y_axis()
            .disable_y_mesh()
            .x_desc(p.axis.as_str())
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        let band = |lo: f64, hi: f64, h: f64| [(lo, -h), (hi, h)];
        chart
            .draw_series(std::iter::once(Rectangle::new(
                band(p.valid[0], p.valid[1], 0.35),
                VALID.filled(),
            )))?
            .label("V_N, valid normal-force distributions")
            .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], VALID.filled()));
        let swatch = |(x, y): (i32, i32)| {
            Rectangle::new([(x, y - 6), (x + 20, y + 6)], STABLE_REGION.filled())
        };
        match p.stable {
            Some(s) => {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        band(s[0], s[1], 0.2),
                        STABLE_REGION.filled(),
                    )))?
                    .label(s_label(p.percentage))
                    .legend(swatch);
            }
            None => {
                chart
                    .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                    .label("S = ∅: no stable distribution")
                    .legend(swatch);
            }
        }
        draw_points(&mut chart, p.points.iter().map(|q| ((q.at, 0.0), q.stable)))?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 14))
            .draw()?;
        Ok(())
    })
}
