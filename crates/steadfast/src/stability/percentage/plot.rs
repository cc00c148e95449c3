//! Plot data of Fig. 6.3: V_N and S in a chart's coordinates, as polygons
//! (n_z = 2) or as intervals of the one independent force (n_z = 1).

use serde::Serialize;

use super::chart::{chart, volumes};
use super::options::PercentageOptions;
use super::outcome::one_based_index;
use crate::contact::{ContactProblem, FrictionModel};
use crate::error::Result;
use crate::ground::cone_stable_set::cone_bracket;
use crate::ground::valid_normal_forces::vertices;
use crate::ground::volume::{clip_all, Clipped};
use crate::ground::{GroundProblem, StableSet};
use crate::loads::GroundReaction;

/// For plotting Fig. 6.3 when n_z = 1: V_N and S as intervals of the one
/// independent normal force, N (the companion of [`Plot`](super::Plot) for n_z = 2).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Segment {
    /// The independent contact (the axis), 0-based (serialised 1-based, as
    /// contacts are numbered for people: P1 … Pn, like [`Plot`](super::Plot)'s).
    #[serde(serialize_with = "one_based_index")]
    #[cfg_attr(
        feature = "schema",
        schemars(
            description = "The independent contact (the axis), numbered 1 … n_c (P1 … Pn).",
            range(min = 1)
        )
    )]
    pub independent: usize,
    /// V_N = [lo, hi] of its normal force, N.
    pub valid_normal_forces: [f64; 2],
    /// S = [lo, hi] ⊆ V_N, N; `None` when S has no length. Under the cone
    /// this is the certified inner interval (every point of it is stable).
    pub stable_set: Option<[f64; 2]>,
}

/// V_N and S of a body on n_c = 4 ground contacts (n_z = 1) in the chart of
/// `options.independent` (default: the thesis' F_z4); `Ok(None)` when
/// n_z ≠ 1 or V_N is empty. Errors as [`percentage_stability`](super::percentage_stability).
pub fn segment(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
) -> Result<Option<Segment>> {
    options.validate()?;
    let options = &*options.zero_based();
    let g = GroundProblem::new(problem, reaction)?;
    if g.len() != 4 || vertices(&g).is_empty() {
        return Ok(None);
    }
    let chart = chart(&g, options.independent.as_deref())?;
    let side = g.b[0].max(0.0);
    let Some(vn) = clip_all(1, side, &chart.vn_halfspaces()) else {
        return Ok(None);
    };
    let ends = |c: &Clipped| -> Option<[f64; 2]> {
        match *c {
            Clipped::Interval(lo, hi) if lo <= hi => Some([lo * g.scale, hi * g.scale]),
            _ => None,
        }
    };
    let Some(valid) = ends(&vn) else {
        return Ok(None);
    };
    let stable = match problem.model() {
        FrictionModel::Cone => cone_bracket(
            &g,
            &chart,
            &vn,
            options.cone_width.max(0.0) / 100.0,
            options.cone_max_solves.max(1),
        )
        .and_then(|b| {
            let (lo, hi) = b
                .inner_points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[0]), hi.max(p[0]))
                });
            (lo < hi).then_some([lo * g.scale, hi * g.scale])
        }),
        m => {
            let s = StableSet::new(&g, m).expect("a pyramid model");
            let v = volumes(&g, &chart, &s);
            if v.s > 0.0 {
                ends(&v.s_shape)
            } else {
                None
            }
        }
    };
    Ok(Some(Segment {
        independent: chart.independent[0],
        valid_normal_forces: valid,
        stable_set: stable,
    }))
}
