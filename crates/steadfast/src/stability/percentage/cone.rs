//! The cone's certified PS interval (§4.2: the cone lies between its
//! inscribed pyramid:N and circumscribed outer:N, Fig. 4.6): for n_z ≤ 2 from
//! S's boundary located by SOCPs (`polytope::cone_stable_set`), for larger
//! n_z from the bracketing pyramids' exact volumes.

use super::chart::{plot_vertices, volumes};
use super::degenerate::degenerate;
use super::options::PercentageOptions;
use super::outcome::{ConeBracketing, ConeInterval, Percentage, Plot};
use crate::contact::friction::ConeBracket;
use crate::contact::FrictionModel;
use crate::ground::cone_stable_set::cone_bracket;
use crate::ground::valid_normal_forces::Vertex;
use crate::ground::volume::{clip_all, Clipped};
use crate::ground::{Chart, GroundProblem, StableSet};

/// The cone for n_z ≤ 2: S's boundary located by gauge SOCPs until the
/// certified interval is `cone_width` wide.
pub(super) fn cone_exact(
    g: &GroundProblem,
    verts: &[Vertex],
    chart: &Chart,
    options: &PercentageOptions,
    base: Percentage,
) -> Percentage {
    let nz = base.dimension;
    let side = g.b[0].max(0.0);
    let vn = clip_all(nz, side, &chart.vn_halfspaces()).expect("n_z in 1..=2");
    let vv = vn.measure();
    if vv <= 1e-12 * side.powi(nz as i32) {
        return degenerate(g, verts, base.model, base);
    }
    let width = options.cone_width.max(0.0);
    let b = cone_bracket(g, chart, &vn, width / 100.0, options.cone_max_solves.max(1));
    let Some(b) = b else {
        // The solver failed at the centre: the pyramids' bracket is still
        // certified (pyramid:N ⊂ cone ⊂ outer:N).
        let s_in = StableSet::new(
            g,
            FrictionModel::Pyramid {
                faces: ConeBracket::FINEST,
            },
        )
        .expect("pyramid");
        let s_out = StableSet::new(
            g,
            FrictionModel::Outer {
                faces: ConeBracket::FINEST,
            },
        )
        .expect("pyramid");
        let lo = volumes(g, chart, &s_in).s;
        let hi = volumes(g, chart, &s_out).s;
        let (lo, hi) = (100.0 * lo / vv, (100.0 * hi / vv).min(100.0));
        let mut out = Percentage {
            value: Some((lo + hi) / 2.0),
            interval: Some([lo, hi]),
            potentially_stable: lo > 0.0,
            ..base
        };
        out.set_bracket(ConeBracketing::Pyramids {
            faces: ConeBracket::FINEST,
        });
        return out;
    };
    let (mut lo, mut hi) = (
        (100.0 * b.inner / vv).min(100.0),
        (100.0 * b.outer / vv).min(100.0),
    );
    // When the SOCPs stall (μ = 2.5e5 on Case 1: [16.7, 100] %), the
    // bracketing pyramids still bound PS (pyramid:N ⊂ cone ⊂ outer:N, eq.
    // 4.18): the certified interval is the intersection of both brackets.
    let mut rung = 1;
    while hi - lo > width && rung < ConeBracket::LADDER.len() - 2 {
        let faces = ConeBracket::LADDER[rung];
        rung += 2;
        let ps = |model| StableSet::new(g, model).map(|s| 100.0 * volumes(g, chart, &s).s / vv);
        if let Some(v) = ps(FrictionModel::Pyramid { faces }) {
            lo = lo.max(v.min(100.0));
        }
        if let Some(v) = ps(FrictionModel::Outer { faces }) {
            hi = hi.min(v.min(100.0)).max(lo);
        }
    }
    let plot = (nz == 2).then(|| {
        let pts = |c: &Clipped| plot_vertices(c, g.scale);
        Plot {
            independent: chart.independent.clone(),
            valid_normal_forces: pts(&vn),
            stable_set: if b.inner > 0.0 {
                b.inner_points
                    .iter()
                    .map(|v| [v[0] * g.scale, v[1] * g.scale])
                    .collect()
            } else {
                Vec::new()
            },
        }
    });
    let mut out = Percentage {
        value: Some((lo + hi) / 2.0),
        interval: Some([lo, hi]),
        potentially_stable: !b.inner_points.is_empty() || lo > 0.0,
        ..base
    };
    out.set_bracket(ConeBracketing::Socp(ConeInterval {
        width: hi - lo,
        converged: hi - lo <= width,
        inner_points: b.inner_points.len(),
        cuts: b.cuts,
        solves: b.solves,
    }));
    out.set_plot(plot);
    out
}
