//! The chapter-4 figures: linearisation efficiency (Fig. 4.6), μ_min vs
//! faces (Fig. 4.11) and potential-check time vs contacts (Fig. 4.8).

use plotters::prelude::*;

use super::chart::colour::{CONE, INSCRIBED, OUTER, PALETTE};
use super::chart::{extent, finite, headroom, padded, render, titled, PlotError, FONT};

/// How the points of a series are marked.
#[derive(Clone, Copy)]
enum Mark {
    Circle,
    Triangle,
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A line through `pts` with a marker at each point, and its legend entry
/// (the line with one marker).
fn marked_line<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    pts: &[(f64, f64)],
    colour: RGBColor,
    mark: Mark,
    label: &str,
) -> Result<(), PlotError> {
    let line = move |(x, y): (i32, i32)| {
        EmptyElement::at((x, y)) + PathElement::new([(0, 0), (20, 0)], colour.stroke_width(2))
    };
    let series = chart
        .draw_series(LineSeries::new(pts.iter().copied(), colour.stroke_width(2)))?
        .label(label);
    match mark {
        Mark::Circle => {
            series.legend(move |p| line(p) + Circle::new((10, 0), 4, colour.filled()));
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, colour.filled())))?;
        }
        Mark::Triangle => {
            series.legend(move |p| line(p) + TriangleMarker::new((10, 0), 5, colour.filled()));
            chart.draw_series(
                pts.iter()
                    .map(|&p| TriangleMarker::new(p, 5, colour.filled())),
            )?;
        }
    }
    Ok(())
}

/// η of the inscribed and the outer pyramid with `faces` faces.
#[derive(Clone, Debug, PartialEq)]
pub struct EfficiencyRow {
    /// N.
    pub faces: usize,
    /// η of the inscribed pyramid.
    pub inscribed: f64,
    /// η of the outer pyramid.
    pub outer: f64,
}

/// Fig. 4.6: η vs number of faces, inscribed and outer, the cone (η = 1) as
/// a line.
pub fn efficiency_svg(rows: &[EfficiencyRow]) -> Result<String, PlotError> {
    if rows.is_empty() {
        return Err(PlotError("efficiency: no rows to plot".into()));
    }
    for (i, r) in rows.iter().enumerate() {
        finite(|| format!("efficiency[{i}].inscribed"), r.inscribed)?;
        finite(|| format!("efficiency[{i}].outer"), r.outer)?;
    }
    let (nlo, nhi) = extent(rows.iter().map(|r| r.faces as f64));
    let (ylo, yhi) = extent(rows.iter().flat_map(|r| [r.inscribed, r.outer, 1.0]));
    render((800, 500), |root| {
        let area = titled(
            root,
            "Linearisation efficiency η vs number of faces (thesis Fig. 4.6)",
            "η = volume of the friction pyramid / volume of the friction cone",
        )?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(padded(nlo, nhi, 0.05), headroom(ylo, yhi))?;
        chart
            .configure_mesh()
            .x_desc("number of pyramid faces N (–)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_desc("efficiency η (–)")
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        let x = |r: &EfficiencyRow| r.faces as f64;
        chart
            .draw_series(LineSeries::new(
                [(nlo, 1.0), (nhi, 1.0)],
                CONE.stroke_width(2),
            ))?
            .label("cone (exact), η = 1")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], CONE.stroke_width(2)));
        let inscribed: Vec<_> = rows.iter().map(|r| (x(r), r.inscribed)).collect();
        marked_line(
            &mut chart,
            &inscribed,
            INSCRIBED,
            Mark::Circle,
            "inscribed pyramid (inner bound)",
        )?;
        let outer: Vec<_> = rows.iter().map(|r| (x(r), r.outer)).collect();
        marked_line(
            &mut chart,
            &outer,
            OUTER,
            Mark::Triangle,
            "outer pyramid (outer bound)",
        )?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .draw()?;
        Ok(())
    })
}

/// μ_min of one scenario under the inscribed and outer pyramids and the cone.
#[derive(Clone, Debug, PartialEq)]
pub struct MuMinPlot {
    /// Shown under the title: which scenario.
    pub subtitle: String,
    /// (N, μ_min) of the inscribed pyramids that have a value.
    pub inscribed: Vec<(usize, f64)>,
    /// (N, μ_min) of the outer pyramids that have a value.
    pub outer: Vec<(usize, f64)>,
    /// μ_min under the exact cone, when it has a value.
    pub cone: Option<f64>,
    /// Models without a value and why, e.g. "pyramid:4: no μ suffices".
    pub notes: Vec<String>,
}

/// Fig. 4.11: μ_min vs number of faces, the cone's value as a horizontal line.
pub fn mu_min_svg(p: &MuMinPlot) -> Result<String, PlotError> {
    for (name, s) in [("inscribed", &p.inscribed), ("outer", &p.outer)] {
        for (i, &(_, mu)) in s.iter().enumerate() {
            finite(|| format!("mu_min.{name}[{i}]"), mu)?;
        }
    }
    if let Some(c) = p.cone {
        finite(|| "mu_min.cone".into(), c)?;
    }
    let faces = p.inscribed.iter().chain(&p.outer).map(|&(n, _)| n as f64);
    let (mut nlo, mut nhi) = extent(faces);
    if nlo > nhi {
        (nlo, nhi) = (4.0, 20.0);
    }
    let mus = p.inscribed.iter().chain(&p.outer).map(|&(_, m)| m);
    let (mut ylo, mut yhi) = extent(mus.chain(p.cone));
    if ylo > yhi {
        (ylo, yhi) = (0.0, 1.0);
    }
    let mut subtitle = p.subtitle.clone();
    if !p.notes.is_empty() {
        subtitle = format!("{subtitle} — not shown: {}", p.notes.join("; "));
    }
    render((800, 500), |root| {
        let area = titled(
            root,
            "Smallest friction coefficient μ_min vs number of faces (thesis Fig. 4.11)",
            &subtitle,
        )?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(padded(nlo, nhi, 0.05), headroom(ylo, yhi))?;
        chart
            .configure_mesh()
            .x_desc("number of pyramid faces N (–)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_desc("μ_min (–)")
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        if let Some(c) = p.cone {
            chart
                .draw_series(LineSeries::new([(nlo, c), (nhi, c)], CONE.stroke_width(2)))?
                .label(format!("cone (exact), μ_min = {c:.6}"))
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], CONE.stroke_width(2)));
        }
        let x = |n: usize| n as f64;
        if !p.inscribed.is_empty() {
            let pts: Vec<_> = p.inscribed.iter().map(|&(n, m)| (x(n), m)).collect();
            let label = "inscribed pyramid (upper bound on μ_min)";
            marked_line(&mut chart, &pts, INSCRIBED, Mark::Circle, label)?;
        }
        if !p.outer.is_empty() {
            let pts: Vec<_> = p.outer.iter().map(|&(n, m)| (x(n), m)).collect();
            let label = "outer pyramid (lower bound on μ_min)";
            marked_line(&mut chart, &pts, OUTER, Mark::Triangle, label)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .draw()?;
        Ok(())
    })
}

/// Median potential-check times of one friction model.
#[derive(Clone, Debug, PartialEq)]
pub struct TimingSeries {
    /// The model, e.g. "pyramid:4".
    pub label: String,
    /// (n_c, median seconds).
    pub points: Vec<(usize, f64)>,
}

/// Fig. 4.8: potential-check time vs number of contacts.
#[derive(Clone, Debug, PartialEq)]
pub struct TimingPlot {
    /// Shown under the title: the instance and the machine's build.
    pub subtitle: String,
    /// One series per model.
    pub series: Vec<TimingSeries>,
}

/// Fig. 4.8 on log–log axes, time in milliseconds.
pub fn timing_svg(p: &TimingPlot) -> Result<String, PlotError> {
    let mut all = Vec::new();
    for s in &p.series {
        for (i, &(n, t)) in s.points.iter().enumerate() {
            finite(|| format!("timing.{}[{i}]", s.label), t)?;
            if t <= 0.0 || n == 0 {
                return Err(PlotError(format!(
                    "timing.{}[{i}]: n_c and time must be positive on log axes",
                    s.label
                )));
            }
            all.push((n as f64, t * 1e3));
        }
    }
    if all.is_empty() {
        return Err(PlotError("timing: no measurements to plot".into()));
    }
    let (nlo, nhi) = extent(all.iter().map(|p| p.0));
    let (tlo, thi) = extent(all.iter().map(|p| p.1));
    render((800, 500), |root| {
        let area = titled(
            root,
            "Potential-stability check time vs number of contacts (thesis Fig. 4.8)",
            &p.subtitle,
        )?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(
                ((nlo / 1.3)..(nhi * 1.3)).log_scale(),
                ((tlo / 2.0)..(thi * 2.0)).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc("number of contacts n_c (–, log scale)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| {
                if *v >= 1.0 {
                    format!("{v:.0}")
                } else {
                    format!("{v:.2}")
                }
            })
            .y_desc("median time per check (ms, log scale)")
            .axis_desc_style((FONT, 16))
            .label_style((FONT, 14))
            .draw()?;
        for (k, s) in p.series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s.points.iter().map(|&(n, t)| (n as f64, t * 1e3)).collect();
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?
                .label(s.label.clone())
                .legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (20, 0)], c.stroke_width(2))
                        + Circle::new((10, 0), 4, c.filled())
                });
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .draw()?;
        Ok(())
    })
}
