//! Contact point selection, thesis §5.6: the vertices of the convex hull of
//! the bottom corners of the passive cubes that lie on the ground.

use crate::error::{finite, finite3, Error, Result};

/// The contact points r_i^(0) of §5.6: of the cubes with centres
/// `cube_centers` (in F_0) and edge `edge`, those whose bottom face lies on
/// the ground plane z = 0 contribute their four bottom corners; the result is
/// the vertices of the corners' convex hull, counter-clockwise seen from +z,
/// with no collinear points, starting from the lowest-x (then lowest-y) one.
/// Every point has z = 0. Cubes off the ground are ignored.
pub fn contact_points(cube_centers: &[[f64; 3]], edge: f64) -> Result<Vec<[f64; 3]>> {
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
            corners.extend([
                [x - h, y - h],
                [x + h, y - h],
                [x + h, y + h],
                [x - h, y + h],
            ]);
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
/// counter-clockwise, no collinear or repeated points, starting from the
/// lexicographically smallest (x, then y). Degenerate inputs give one point
/// or the two ends of a segment.
pub fn convex_hull(points: &[[f64; 2]]) -> Result<Vec<[f64; 2]>> {
    for (i, p) in points.iter().enumerate() {
        for (k, v) in p.iter().enumerate() {
            finite(&format!("points[{i}][{k}]"), *v)?;
        }
    }
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return Ok(pts);
    }
    // Collinearity tolerance relative to the extent of the point set.
    let extent = pts
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let eps = 1e-12 * extent * extent;
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= eps
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop(); // the last point starts the other chain
    }
    if hull.len() < 3 {
        // All points collinear: the two ends of the segment.
        return Ok(vec![pts[0], pts[pts.len() - 1]]);
    }
    Ok(hull)
}
