//! Degenerate V_N (§4.3): a single point, or non-empty with zero volume,
//! where PS is decided from V_N's vertices since S is convex.

use super::{Measure, Percentage};
use crate::contact::FrictionModel;
use crate::ground::membership::Membership;
use crate::ground::valid_normal_forces::{for_each_vertex, Vertex};
use crate::ground::GroundProblem;

/// What V_N's vertices say before any volume: none, one point, or more.
pub(super) enum Extent {
    /// No vertex: V_N is empty.
    Empty,
    /// Every vertex is this one point (scaled F_z).
    Point(Vec<f64>),
    /// At least two distinct vertices.
    Spread,
}

/// Streams V_N's vertices (no list kept, so large n_c costs no memory)
/// until two distinct ones are seen.
pub(super) fn extent(g: &GroundProblem) -> Extent {
    let tol = 1e-9 * (1.0 + g.b[0].abs());
    let mut first: Option<Vec<f64>> = None;
    let mut spread = false;
    let mut f = vec![0.0; g.len()];
    for_each_vertex(g, |v| {
        f.fill(0.0);
        for (k, &i) in v.support.iter().enumerate() {
            f[i] = v.forces[k];
        }
        match &first {
            None => {
                first = Some(f.clone());
                true
            }
            Some(p) => {
                spread = f.iter().zip(p).any(|(a, b)| (a - b).abs() > tol);
                !spread
            }
        }
    });
    match (first, spread) {
        (None, _) => Extent::Empty,
        (Some(_), true) => Extent::Spread,
        (Some(p), false) => Extent::Point(p),
    }
}

/// V_N non-empty with zero volume: decided from its vertices (S is convex).
pub(super) fn degenerate(
    g: &GroundProblem,
    verts: &[Vertex],
    model: FrictionModel,
    base: Percentage,
) -> Percentage {
    let m = Membership::new(g, model);
    let ins: Vec<Option<bool>> = verts
        .iter()
        .map(|v| m.contains(g, &v.dense(g.len())))
        .collect();
    let all = ins.iter().all(|x| *x == Some(true));
    let any = ins.contains(&Some(true));
    // Not all stable: PS is undefined unless no point of V_N is stable,
    // which the caller settles with the potential-stability check. An
    // undecided vertex leaves both open.
    let unknown = ins
        .iter()
        .any(Option::is_none)
        .then_some(crate::stability::unknown::UnknownReason::ConePointUndecided);
    let value = all.then_some(100.0);
    Percentage {
        value,
        interval: value.map(|v| [v, v]),
        potentially_stable: any,
        measure: Measure::Degenerate,
        unknown,
        ..base
    }
}
