//! The chart of V_N (eq. 4.24) PS is measured in, and the clipped volumes
//! of V_N and S ∩ V_N in it (n_z ≤ 3), shared by the exact method, the
//! cone's interval and the plot.

use crate::error::Result;
use crate::ground::valid_normal_forces::best_dependent;
use crate::ground::volume::{clip_all, Clipped, Halfspace};
use crate::ground::{Chart, GroundProblem, StableSet};

/// The chart asked for, or, when its solved contacts are collinear and none
/// was asked for, the best-conditioned one.
pub(super) fn chart(g: &GroundProblem, independent: Option<&[usize]>) -> Result<Chart> {
    match Chart::new(g, independent) {
        Ok(c) if independent.is_some() || c.det > 1e-9 => Ok(c),
        Err(e) if independent.is_some() => Err(e),
        _ => {
            let nc = g.len();
            let dep = best_dependent(g, 0.0, |_| 1.0).unwrap_or([0, 1, 2]);
            let indep: Vec<usize> = (0..nc).filter(|i| !dep.contains(i)).collect();
            Chart::new(g, Some(&indep))
        }
    }
}

/// S's rows pulled back into the chart.
pub(super) fn s_halfspaces(chart: &Chart, s: &StableSet) -> Vec<Halfspace> {
    s.halfspaces().map(|(c, r)| chart.pull_back(c, r)).collect()
}

/// vol(V_N) and vol(S ∩ V_N) in a chart (n_z ≤ 3), with their shapes.
pub(super) struct Volumes {
    /// vol(V_N).
    pub vn: f64,
    /// vol(S ∩ V_N).
    pub s: f64,
    /// V_N clipped from the box.
    pub vn_shape: Clipped,
    /// S ∩ V_N clipped from V_N.
    pub s_shape: Clipped,
}

/// vol(V_N) and vol(S) in the chart, with their clipped shapes (n_z ≤ 3).
pub(super) fn volumes(g: &GroundProblem, chart: &Chart, s: &StableSet) -> Volumes {
    let side = g.b[0].max(0.0);
    let vn = clip_all(chart.dim(), side, &chart.vn_halfspaces()).expect("n_z in 1..=3");
    let mut sp = vn.clone();
    for (a, h) in s_halfspaces(chart, s) {
        if sp.is_empty() {
            break;
        }
        sp.clip(&a, h);
    }
    Volumes {
        vn: vn.measure(),
        s: sp.measure(),
        vn_shape: vn,
        s_shape: sp,
    }
}

/// A clipped polygon's vertices in newtons (the chart works in units of the
/// load).
pub(super) fn plot_vertices(c: &Clipped, scale: f64) -> Vec<[f64; 2]> {
    c.vertices()
        .iter()
        .map(|v| [v[0] * scale, v[1] * scale])
        .collect()
}
