//! The guaranteed region (thesis §4.3): the CoM positions across gravity,
//! everything else held, at which the body is guaranteed stable (PS =
//! 100 %: every valid normal-force distribution can be held by friction).
//!
//! Its shape (docs/regions.md has the proofs). By §4.3 (and
//! [`guaranteed_stability`](crate::stability::guaranteed_stability())) the body is guaranteed stable iff every vertex
//! of V_N lies in S, and a vertex of V_N is a distribution on three
//! contacts i, j, k: F_z times the barycentric coordinates, in triangle
//! P_i P_j P_k, of the centre of pressure, which the CoM moves rigidly.
//! On a triangle the vertex is affine in the CoM and S convex, so the CoMs
//! whose vertex on that triangle is in S form a convex set G_T; the region
//! is G = E ∩ ⋂_T (G_T ∪ (plane ∖ T)), E the equilibrium region: in each
//! cell of the arrangement of the lines through two contacts a convex
//! polygon, but not convex (nor even connected) in general. So:
//!
//! - With **no tangential load** (F_R along the normal, no moment about it,
//!   wherever the CoM is) every valid distribution is held by zero friction
//!   forces: G = E exactly ([`GuaranteedRegion::Equilibrium`]).
//! - With a **pyramid model and a tangential load**, S is a polyhedron
//!   whose rows Σ_i F_zi h_i(a) ≥ |a·w_t| keep their normals a and
//!   supports h_i(a) (the geometry's) wherever the CoM is; F_z is F_R's
//!   and the CoM does not move it; the centre of pressure and w_t move with
//!   the CoM by affine maps (w_t only when gravity is off the contacts'
//!   normal, through M_Oz). So in each cell each row and containing
//!   triangle is one half-plane (w_t fixed) or two (F_z Σ h β ∓ a·w_t ≥ 0,
//!   w_t moving): the region is computed exactly, as convex pieces
//!   ([`GuaranteedRegion::Exact`]; each piece's mean re-checked).
//! - Beyond the exact construction's work bound ([`EXACT_WORK`]), or when a
//!   piece's re-check fails, it is bracketed along rays from a guaranteed
//!   CoM (the seed; [`guaranteed_rays`]):
//!   along each, [`RAY_SAMPLES`] CoMs out to the edge of E are tested with
//!   the exact vertex test; between the last that passes and the first that
//!   fails, bisection gives a CoM that passes and one at most `gap` farther
//!   out that fails with a counterexample (a vertex of V_N outside S). A
//!   ray whose samples all pass reaches the edge of E guaranteed, beyond
//!   which the body is not even potentially stable (E's certificates).
//!   Between samples nothing is claimed: G need not be star-shaped.

mod outcome;
mod pieces;
mod rays;

pub use outcome::{GuaranteedRay, GuaranteedRegion};
pub use pieces::EXACT_WORK;
pub use rays::{guaranteed_rays, RAY_GAP, RAY_SAMPLES};

use crate::contact::ContactProblem;
use crate::error::Result;
use crate::ground::GroundProblem;
use crate::loads::Loads;
use crate::stability::equilibrium_region::{
    plane_coordinates, plane_point, reaction_with_com, EquilibriumRegion,
};

use pieces::{exact_pieces, poly_area};

/// A tangential load below this, per unit of the load's scale, is none.
const NO_TANGENTIAL: f64 = 1e-12;

/// Whether the tangential load (F_Rx, F_Ry, M_Oz in the contacts' plane)
/// is zero at `com`, per unit of the load's scale.
fn no_tangential(problem: &ContactProblem, loads: &Loads, com: [f64; 3]) -> Result<bool> {
    let g = GroundProblem::new(problem, &reaction_with_com(problem, loads, com)?)?;
    let t = g.tangential_load();
    let n = g.normal_load();
    let size = |v: [f64; 3]| v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    Ok(size(t) <= NO_TANGENTIAL * size(n).max(size(t)).max(f64::MIN_POSITIVE))
}

/// The guaranteed region of `loads`' CoM on `problem`, within `region` (its
/// equilibrium region, from
/// [`equilibrium_region`](crate::stability::equilibrium_region())), with
/// `rays` rays (≥ 3) when it has to be bracketed.
///
/// # Errors
/// The contacts not on one plane with one normal (`contacts`: guaranteed
/// stability is defined there only, §4.3), `rays` below 3, and those of
/// [`Loads::ground_reaction`].
pub fn guaranteed_region(
    problem: &ContactProblem,
    loads: &Loads,
    region: &EquilibriumRegion,
    rays: usize,
) -> Result<GuaranteedRegion> {
    if rays < 3 {
        return Err(crate::error::Error::invalid("rays", "at least 3"));
    }
    let l = problem.contacts().length();
    let c0 = loads.center_of_mass;
    let at = |p: [f64; 2]| plane_point(&region.axes, c0, p);
    let verts: Vec<[f64; 2]> = region
        .vertices
        .iter()
        .map(|x| plane_coordinates(&region.axes, c0, x.com))
        .collect();
    // The tangential load is affine in the CoM: zero at three points not on
    // a line is zero everywhere.
    let zero = [[0.0, 0.0], [l, 0.0], [0.0, l]]
        .iter()
        .map(|&p| no_tangential(problem, loads, at(p)))
        .collect::<Result<Vec<bool>>>()?;
    if zero.iter().all(|&z| z) {
        return Ok(GuaranteedRegion::Equilibrium);
    }
    if let Some((pieces, cells)) = exact_pieces(problem, loads, &verts, &at)? {
        let area = pieces.iter().map(|q| poly_area(q).abs()).sum();
        return Ok(GuaranteedRegion::Exact {
            pieces: pieces
                .iter()
                .map(|q| q.iter().map(|&x| at(x)).collect())
                .collect(),
            area,
            cells,
        });
    }
    guaranteed_rays(problem, loads, region, rays)
}
