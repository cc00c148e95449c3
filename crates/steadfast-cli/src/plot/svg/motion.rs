//! A motion: percentage stability PS(t) over shaded unstable / partial /
//! guaranteed intervals, and the six ground-load components over time.

use plotters::prelude::*;

use super::chart::colour::{PARTIAL, STABLE, UNSTABLE, XYZ};
use super::chart::{
    extent, finite, padded, render, side_legend, tick, titled, Mark, PlotError, FONT,
};

/// How stable the body is over an interval of the motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StabilityClass {
    /// Not potentially stable.
    Unstable,
    /// Potentially but not guaranteed stable (0 < PS < 100 %).
    Partial,
    /// Guaranteed stable (PS = 100 %).
    Guaranteed,
}

impl StabilityClass {
    /// All classes, in legend order.
    pub const ALL: [StabilityClass; 3] = [
        StabilityClass::Unstable,
        StabilityClass::Partial,
        StabilityClass::Guaranteed,
    ];

    /// The band colour.
    pub fn colour(self) -> RGBColor {
        match self {
            StabilityClass::Unstable => UNSTABLE,
            StabilityClass::Partial => PARTIAL,
            StabilityClass::Guaranteed => STABLE,
        }
    }

    /// The legend text.
    pub fn label(self) -> &'static str {
        match self {
            StabilityClass::Unstable => "unstable",
            StabilityClass::Partial => "partially stable",
            StabilityClass::Guaranteed => "guaranteed stable",
        }
    }
}

/// An interval [start, end] of time, s, with its class.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// s.
    pub start: f64,
    /// s, ≥ start.
    pub end: f64,
    /// Its class.
    pub class: StabilityClass,
}

/// The time series of one motion, one entry per step.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionPlot {
    /// Shown under the title: scenario, trajectory.
    pub subtitle: String,
    /// Step times t, s, non-decreasing.
    pub t: Vec<f64>,
    /// PS(t), %, `None` where it is unknown (the line has a gap there).
    pub percentage: Vec<Option<f64>>,
    /// F_R(t), N.
    pub force: Vec<[f64; 3]>,
    /// M_O(t), N·m.
    pub moment: Vec<[f64; 3]>,
    /// The classified intervals, shaded behind PS(t).
    pub intervals: Vec<Interval>,
}

fn check(p: &MotionPlot) -> Result<(), PlotError> {
    let n = p.t.len();
    if n == 0 {
        return Err(PlotError("motion.t: no steps to plot".into()));
    }
    for (field, len) in [
        ("percentage", p.percentage.len()),
        ("force", p.force.len()),
        ("moment", p.moment.len()),
    ] {
        if len != n {
            return Err(PlotError(format!(
                "motion.{field}: {len} values for {n} step times"
            )));
        }
    }
    for (i, &t) in p.t.iter().enumerate() {
        finite(|| format!("motion.t[{i}]"), t)?;
        if i > 0 && t < p.t[i - 1] {
            return Err(PlotError(format!("motion.t[{i}]: times must not decrease")));
        }
    }
    for (i, v) in p.percentage.iter().enumerate() {
        if let Some(v) = *v {
            finite(|| format!("motion.percentage[{i}]"), v)?;
        }
    }
    for (field, s) in [("force", &p.force), ("moment", &p.moment)] {
        for (i, v) in s.iter().enumerate() {
            for (k, &x) in v.iter().enumerate() {
                finite(|| format!("motion.{field}[{i}][{k}]"), x)?;
            }
        }
    }
    for (i, iv) in p.intervals.iter().enumerate() {
        finite(|| format!("motion.intervals[{i}].start"), iv.start)?;
        finite(|| format!("motion.intervals[{i}].end"), iv.end)?;
        if iv.end < iv.start {
            return Err(PlotError(format!(
                "motion.intervals[{i}]: end {} before start {}",
                iv.end, iv.start
            )));
        }
    }
    Ok(())
}

/// PS(t) with its intervals above F_R(t) and M_O(t), sharing the time axis.
pub fn motion_svg(p: &MotionPlot) -> Result<String, PlotError> {
    check(p)?;
    let (t0, t1) = extent(p.t.iter().copied());
    let trange = padded(t0, t1, 0.0);
    render((950, 1000), |root| {
        let area = titled(root, "Stability over a motion", &p.subtitle)?;
        let panels: Vec<_> = area
            .split_evenly((3, 1))
            .into_iter()
            .map(|a| a.split_horizontally(770))
            .collect();

        let mut ps = ChartBuilder::on(&panels[0].0)
            .caption("percentage stability PS(t)", (FONT, 17))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(65)
            .build_cartesian_2d(trange.clone(), 0.0..105.0)?;
        ps.configure_mesh()
            .x_desc("time t (s)")
            .y_desc("PS (%)")
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .axis_desc_style((FONT, 15))
            .label_style((FONT, 13))
            .draw()?;
        for class in StabilityClass::ALL {
            let c = class.colour();
            ps.draw_series(p.intervals.iter().filter(move |iv| iv.class == class).map(
                move |iv| Rectangle::new([(iv.start, 0.0), (iv.end, 105.0)], c.mix(0.25).filled()),
            ))?;
        }
        // One line per run of known values: unknown steps leave a gap.
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for (&t, v) in p.t.iter().zip(&p.percentage) {
            match v {
                Some(v) => runs.last_mut().expect("never empty").push((t, *v)),
                None if runs.last().is_some_and(|r| !r.is_empty()) => runs.push(Vec::new()),
                None => {}
            }
        }
        runs.retain(|r| !r.is_empty());
        for run in runs {
            ps.draw_series(LineSeries::new(run, BLACK.stroke_width(2)))?;
        }
        let mut entries = vec![(Mark::Line(BLACK.stroke_width(2)), "PS(t)".to_string())];
        for class in StabilityClass::ALL {
            entries.push((
                Mark::Swatch(class.colour().mix(0.25).filled()),
                class.label().to_string(),
            ));
        }
        side_legend(&panels[0].1, &entries)?;

        for (panel, (series, what, unit, names)) in panels[1..].iter().zip([
            (
                &p.force,
                "ground reaction force F_R(t)",
                "F_R (N)",
                ["F_x", "F_y", "F_z"],
            ),
            (
                &p.moment,
                "ground reaction moment M_O(t) about O",
                "M_O (N·m)",
                ["M_x", "M_y", "M_z"],
            ),
        ]) {
            let (lo, hi) = extent(series.iter().flatten().copied());
            let mut chart = ChartBuilder::on(&panel.0)
                .caption(what, (FONT, 17))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(65)
                .build_cartesian_2d(trange.clone(), padded(lo, hi, 0.08))?;
            chart
                .configure_mesh()
                .x_desc("time t (s)")
                .y_desc(unit)
                .x_label_formatter(&|v| tick(*v))
                .y_label_formatter(&|v| tick(*v))
                .axis_desc_style((FONT, 15))
                .label_style((FONT, 13))
                .draw()?;
            let mut entries = Vec::new();
            for (k, name) in names.iter().enumerate() {
                let c = XYZ[k];
                chart.draw_series(LineSeries::new(
                    p.t.iter().zip(series.iter()).map(|(&t, v)| (t, v[k])),
                    c.stroke_width(2),
                ))?;
                entries.push((Mark::Line(c.stroke_width(2)), name.to_string()));
            }
            side_legend(&panel.1, &entries)?;
        }
        Ok(())
    })
}
