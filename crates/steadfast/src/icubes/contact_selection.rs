//! Contact point selection, thesis §5.6: the vertices of the convex hull of
//! the bottom corners of the passive cubes that lie on the ground.

use crate::contact::ContactFrame;
use crate::error::{finite, finite3, Error, Result};

/// The contact points r_i^(0) of §5.6: of the cubes with centres
/// `cube_centers` (in F_0) and edge `edge`, those whose bottom face lies on
/// the ground plane z = 0 contribute their four bottom corners; the result is
/// the vertices of the corners' convex hull, counter-clockwise seen from +z,
/// with no collinear points, starting from the lowest-x (then lowest-y) one.
/// Every point has z = 0. Cubes off the ground are ignored.
pub fn contact_points(cube_centers: &[[f64; 3]], edge: f64) -> Result<Vec<[f64; 3]>> {
    contact_points_turned(cube_centers, edge, 0.0)
}

/// [`contact_points`] for cubes turned by `yaw` (rad) about the vertical:
/// a passive body system whose θ₁ turns it about z₀ turns its cubes' bottom
/// faces with it, and so their corners.
pub fn contact_points_turned(
    cube_centers: &[[f64; 3]],
    edge: f64,
    yaw: f64,
) -> Result<Vec<[f64; 3]>> {
    let (sin, cos) = finite("yaw", yaw)?.sin_cos();
    let d = finite("edge", edge)?;
    if d <= 0.0 {
        return Err(Error::invalid("edge", "must be positive"));
    }
    let mut corners = Vec::with_capacity(4 * cube_centers.len());
    for (i, c) in cube_centers.iter().enumerate() {
        let [x, y, z] = finite3(&format!("cube_centers[{i}]"), *c)?;
        // A cube rests on the ground when its bottom face is at z = 0.
        if (z - d / 2.0).abs() <= 1e-9 * d {
            let h = d / 2.0;
            for (u, v) in [(-h, -h), (h, -h), (h, h), (-h, h)] {
                corners.push([x + cos * u - sin * v, y + sin * u + cos * v]);
            }
        }
    }
    if corners.is_empty() {
        return Err(Error::invalid("cube_centers", "no cube lies on the ground"));
    }
    Ok(convex_hull(&corners)?
        .into_iter()
        .map(|[x, y]| [x, y, 0.0])
        .collect())
}

/// Vertices of the 2-D convex hull of `points` (Andrew's monotone chain):
/// counter-clockwise, no collinear (to 1e-12 of the footprint's squared
/// half-extent, in coordinates centred on it: the same wherever it lies) or
/// repeated points, starting from the lexicographically smallest (x, then
/// y). Degenerate inputs give one point or the two ends of a segment.
/// Errors name the first non-finite coordinate.
pub fn convex_hull(points: &[[f64; 2]]) -> Result<Vec<[f64; 2]>> {
    for (i, p) in points.iter().enumerate() {
        for (k, v) in p.iter().enumerate() {
            finite(&format!("points[{i}][{k}]"), *v)?;
        }
    }
    Ok(crate::numerics::hull::convex_hull(points, 1e-12)
        .into_iter()
        .map(|i| points[i])
        .collect())
}

/// z of the ground when every contact lies on one horizontal plane with an
/// upward inward normal (where a support polygon and a centre of pressure
/// mean something).
pub fn ground_plane(frames: &[ContactFrame]) -> Option<f64> {
    let z0 = frames.first()?.position[2];
    frames
        .iter()
        .all(|c| (c.position[2] - z0).abs() < 1e-9 && (c.normal[2] - 1.0).abs() < 1e-9)
        .then_some(z0)
}

/// The support polygon: the convex hull of the contacts (x, y,
/// counter-clockwise), when they all lie on one ground plane
/// ([`ground_plane`]); empty otherwise.
pub fn support_polygon(frames: &[ContactFrame]) -> Result<Vec<[f64; 2]>> {
    if ground_plane(frames).is_none() {
        return Ok(Vec::new());
    }
    let pts: Vec<[f64; 2]> = frames
        .iter()
        .map(|c| [c.position[0], c.position[1]])
        .collect();
    convex_hull(&pts)
}
