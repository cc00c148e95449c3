//! The static scene's geometry for the viewer: the support polygon, the
//! ground plane, the friction sets' edge directions and the body's box.

use serde::Serialize;
use steadfast::contact::ContactFrame;
use steadfast::FrictionModel;

use super::digits::round3;
use crate::Failure;

/// The support polygon (the library's, which the studio shares).
pub(super) fn support_polygon(frames: &[ContactFrame]) -> Result<Vec<[f64; 2]>, Failure> {
    Ok(steadfast::icubes::support_polygon(frames)?)
}

/// z of the ground (the library's [`steadfast::icubes::ground_plane`]).
pub(super) fn ground_z(frames: &[ContactFrame]) -> Option<f64> {
    steadfast::icubes::ground_plane(frames)
}

/// The friction set's edge directions at a contact, world frame.
pub(super) fn generators(c: &ContactFrame, model: FrictionModel) -> Vec<[f64; 3]> {
    let edges: Vec<[f64; 2]> = if model.is_polyhedral() {
        model.edges()
    } else {
        (0..24)
            .map(|k| {
                let phi = std::f64::consts::TAU * k as f64 / 24.0;
                [phi.cos(), phi.sin()]
            })
            .collect()
    };
    edges
        .iter()
        .map(|e| {
            let g = c.force([c.mu * e[0], c.mu * e[1], 1.0]);
            round3(g, 6)
        })
        .collect()
}

/// The static body's box: the bounding box of the contacts and the centre
/// of mass, raised so that the centre of mass sits at mid-height (a cube
/// resting on its bottom corners comes out as itself); without a centre of
/// mass, as tall as it is wide. Edges at least 5 % of the largest.
pub(super) fn body_box(frames: &[ContactFrame], com: Option<[f64; 3]>) -> BodyBox {
    let mut min = [f64::INFINITY; 3];
    let mut max = [f64::NEG_INFINITY; 3];
    for p in frames.iter().map(|c| c.position).chain(com) {
        for i in 0..3 {
            min[i] = min[i].min(p[i]);
            max[i] = max[i].max(p[i]);
        }
    }
    let rule;
    if let Some(g) = com {
        max[2] = max[2].max(2.0 * g[2] - min[2]);
        rule = "bounding box of the contacts and the centre of mass, raised so that the \
                centre of mass is at mid-height";
    } else {
        let w = (max[0] - min[0]).max(max[1] - min[1]);
        max[2] = max[2].max(min[2] + w);
        rule = "bounding box of the contacts, as tall as it is wide (no centre of mass given)";
    }
    let big = (0..3)
        .map(|i| max[i] - min[i])
        .fold(0.0, f64::max)
        .max(1e-3);
    for i in 0..3 {
        let short = 0.05 * big - (max[i] - min[i]);
        if short > 0.0 {
            min[i] -= short / 2.0;
            max[i] += short / 2.0;
        }
    }
    BodyBox {
        min: round3(min, 7),
        max: round3(max, 7),
        rule,
    }
}

/// The box drawn for a static body and how it was chosen.
#[derive(Serialize)]
pub(super) struct BodyBox {
    min: [f64; 3],
    max: [f64; 3],
    rule: &'static str,
}
