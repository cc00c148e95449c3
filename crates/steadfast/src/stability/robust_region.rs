//! The robust region: the CoM positions across gravity, everything else
//! held, at which the robustness margin ([`robustness_margin`]) is at
//! least ε.
//!
//! The margin is the largest box, in the norm of [`margin`] (components of
//! the ground load about the contacts' centroid C, moments per contact
//! radius L, all per unit W = ‖F_R‖), about the load that stays
//! potentially stable; since the stable loads form a convex cone, a box
//! fits iff its 64 corners are stable. Moving the CoM leaves F_R, hence W,
//! unchanged, so margin(δ) ≥ ε iff w(δ) + ε W v_j is potentially stable for
//! each corner v_j ∈ {−1, 1}⁶: the robust region is the intersection of the
//! 64 equilibrium regions of the load shifted by each corner, each a convex
//! polygon computed exactly with its evidence
//! ([`equilibrium_region`](crate::stability::equilibrium_region())), so
//! it is a convex polygon, exact.
//!
//! [`robustness_margin`]: crate::stability::robustness_margin
//! [`margin`]: crate::stability::margin

use serde::Serialize;

use crate::contact::ContactProblem;
use crate::error::{Error, Result};
use crate::loads::{Loads, PointForce};
use crate::numerics::vec3::norm;
use crate::stability::equilibrium_region::{
    equilibrium_region, plane_coordinates, plane_point, Region,
};
use crate::stability::unknown::UnknownReason;

/// Vertices closer than this, per contact radius, are one.
const SAME_POINT: f64 = 1e-9;

/// What [`robust_region`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RobustRegion {
    /// A convex polygon (or a segment, or a point).
    Polygon {
        /// ε, the margin asked for (per unit ‖F_R‖).
        margin: f64,
        /// Its vertices (CoMs, m), counter-clockwise seen from above.
        vertices: Vec<[f64; 3]>,
        /// Support LPs solved over the 64 shifted loads.
        lps: usize,
    },
    /// No CoM has margin ε: the load shifted by `corner` (ε W times it, in
    /// the margin's norm) has an empty equilibrium region, or the 64 regions
    /// do not meet.
    Empty {
        /// ε, the margin asked for.
        margin: f64,
        /// The box corner v_j ∈ {−1, 1}⁶ (F_x, F_y, F_z, M_x/L, M_y/L,
        /// M_z/L) whose shifted load no CoM holds, when one alone is empty.
        corner: Option<[f64; 6]>,
    },
    /// One of the 64 regions could not be computed with evidence.
    Unknown {
        /// Why.
        reason: UnknownReason,
    },
}

/// The robust region of `loads`' CoM on `problem` for the margin `margin`
/// (ε ≥ 0, per unit ‖F_R‖).
///
/// # Errors
/// `margin` negative or not finite (field `margin`), a load without a
/// resultant force (`loads`: the margin's unit would move with the CoM),
/// and those of [`equilibrium_region`].
pub fn robust_region(problem: &ContactProblem, loads: &Loads, margin: f64) -> Result<RobustRegion> {
    if !(margin.is_finite() && margin >= 0.0) {
        return Err(Error::invalid(
            "margin",
            format!("must be a finite number ≥ 0, got {margin}"),
        ));
    }
    let reaction = loads.ground_reaction(problem.origin())?;
    let w = norm(reaction.force);
    if w <= 0.0 {
        return Err(Error::invalid(
            "loads",
            "the robust region needs a resultant force F_R ≠ 0 (the margin's unit)",
        ));
    }
    let c = problem.contacts().centroid();
    let l = problem.lever();
    let mut clip: Option<Vec<[f64; 2]>> = None;
    let mut axes = None;
    let mut lps = 0;
    for j in 0..64u32 {
        let v: [f64; 6] = std::array::from_fn(|k| if j >> k & 1 == 1 { 1.0 } else { -1.0 });
        // Adding e to the ground reaction is a force −e_F at C and a free
        // moment −e_M on the body.
        let e_f: [f64; 3] = std::array::from_fn(|k| margin * w * v[k]);
        let e_m: [f64; 3] = std::array::from_fn(|k| margin * w * l * v[k + 3]);
        let mut shifted = loads.clone();
        shifted.forces.push(PointForce {
            force: e_f.map(|x| -x),
            point: c,
        });
        shifted.moments.push(e_m.map(|x| -x));
        let region = match equilibrium_region(problem, &shifted)? {
            Region::Polygon { region } => region,
            Region::Empty { .. } => {
                return Ok(RobustRegion::Empty {
                    margin,
                    corner: Some(v),
                })
            }
            Region::Unbounded => {
                return Ok(RobustRegion::Unknown {
                    reason: UnknownReason::Numerical("a shifted load's region is unbounded"),
                })
            }
            Region::Unknown { reason } => return Ok(RobustRegion::Unknown { reason }),
        };
        lps += region.lps;
        axes = Some(region.axes);
        let pts: Vec<[f64; 2]> = region
            .vertices
            .iter()
            .map(|x| plane_coordinates(&region.axes, loads.center_of_mass, x.com))
            .collect();
        clip = Some(match clip {
            None => pts,
            Some(subject) => {
                let mut out = subject;
                for (k, e) in region.edges.iter().enumerate() {
                    out = clip_half_plane(&out, pts[k], e.normal);
                    if out.is_empty() {
                        break;
                    }
                }
                out
            }
        });
        if clip.as_ref().is_some_and(Vec::is_empty) {
            return Ok(RobustRegion::Empty {
                margin,
                corner: None,
            });
        }
    }
    let (Some(poly), Some(axes)) = (clip, axes) else {
        unreachable!("64 corners were clipped")
    };
    let mut vertices: Vec<[f64; 3]> = Vec::with_capacity(poly.len());
    for p in poly {
        let x = plane_point(&axes, loads.center_of_mass, p);
        let same = |a: &[f64; 3]| norm(std::array::from_fn(|k| a[k] - x[k])) <= SAME_POINT * l;
        if !vertices.last().is_some_and(same) {
            vertices.push(x);
        }
    }
    if vertices.len() > 1
        && vertices.first().is_some_and(|a| {
            let b = vertices[vertices.len() - 1];
            norm(std::array::from_fn(|k| a[k] - b[k])) <= SAME_POINT * l
        })
    {
        vertices.pop();
    }
    Ok(RobustRegion::Polygon {
        margin,
        vertices,
        lps,
    })
}

/// The part of polygon `poly` (in order) on the inner side of the line
/// through `a` with outward normal `n` (Sutherland–Hodgman, one edge).
fn clip_half_plane(poly: &[[f64; 2]], a: [f64; 2], n: [f64; 2]) -> Vec<[f64; 2]> {
    let side = |p: [f64; 2]| n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]);
    let mut out = Vec::with_capacity(poly.len() + 1);
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp <= 0.0 {
            out.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
    out
}
