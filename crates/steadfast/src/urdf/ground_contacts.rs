//! Ground contacts from the base link's collision geometry, the §5.6 rule
//! ("the contact points are the vertices of the convex hull of the points
//! on the ground") for any base shape: the points of its boxes, cylinders
//! and spheres that lie on the ground plane z = 0 within a tolerance,
//! reduced to the vertices of their convex hull.

use nalgebra::{Matrix3, Vector3};

use crate::error::{finite, Error, Result};
use crate::icubes::contact_selection::convex_hull;
use crate::urdf::parse::{CollisionShape, Shape};

/// Vertices of the polygon inscribed in a cylinder's end circle when the
/// cylinder stands on that end: inscribed, so the support polygon is never
/// larger than the true disc (a conservative contact set).
pub const CIRCLE_VERTICES: usize = 16;

/// The candidate points of one shape that can touch a plane below it, in
/// F_0 (`rotation`, `translation`: the base frame in F_0).
fn lowest_points(
    s: &CollisionShape,
    rotation: &Matrix3<f64>,
    translation: &Vector3<f64>,
    out: &mut Vec<Vector3<f64>>,
) {
    let frame = rotation * s.rotation;
    let centre = rotation * s.translation + translation;
    match s.geometry {
        Shape::Box([a, b, c]) => {
            for k in 0..8 {
                let sign = |bit: usize| if k & bit == 0 { -0.5 } else { 0.5 };
                out.push(centre + frame * Vector3::new(a * sign(1), b * sign(2), c * sign(4)));
            }
        }
        Shape::Cylinder { radius, length } => {
            let u = frame.column(2).into_owned();
            let down = Vector3::new(0.0, 0.0, -1.0);
            let radial = down - u * down.dot(&u);
            for end in [-0.5, 0.5] {
                let c = centre + u * (length * end);
                if radial.norm() <= 1e-9 {
                    // Standing on an end: the inscribed polygon of the disc.
                    let (x, y) = (frame.column(0).into_owned(), frame.column(1).into_owned());
                    for i in 0..CIRCLE_VERTICES {
                        let phi = std::f64::consts::TAU * i as f64 / CIRCLE_VERTICES as f64;
                        out.push(c + (x * phi.cos() + y * phi.sin()) * radius);
                    }
                } else {
                    // Otherwise each end circle's lowest point.
                    out.push(c + radial.normalize() * radius);
                }
            }
        }
        Shape::Sphere(r) => out.push(centre + Vector3::new(0.0, 0.0, -r)),
        Shape::Other(_) => {}
    }
}

/// The contact points r_i on z = 0: the vertices (counter-clockwise) of the
/// convex hull of the base collision points within `tolerance` of the
/// ground. An error when a shape reaches below −`tolerance` (the base is
/// not resting on the ground but in it), when no point touches the ground,
/// or when a mesh or capsule is among the shapes (their points are unknown).
pub fn ground_contacts(
    link: &str,
    shapes: &[CollisionShape],
    rotation: &Matrix3<f64>,
    translation: &Vector3<f64>,
    tolerance: f64,
) -> Result<Vec<[f64; 3]>> {
    let tol = finite("contact_tolerance", tolerance)?;
    if tol < 0.0 {
        return Err(Error::invalid("contact_tolerance", "must not be negative"));
    }
    let field = format!("link \"{link}\"");
    if shapes.is_empty() {
        return Err(Error::invalid(
            format!("{field}: collision"),
            "contacts = \"geometry\" needs a <collision> box, cylinder or sphere on the base link",
        ));
    }
    let mut points = Vec::new();
    for (i, s) in shapes.iter().enumerate() {
        if let Shape::Other(kind) = s.geometry {
            return Err(Error::invalid(
                format!("{field}: collision[{i}]"),
                format!("a {kind} gives no contact points: use a box, cylinder or sphere, or list the contacts"),
            ));
        }
        let start = points.len();
        lowest_points(s, rotation, translation, &mut points);
        if let Some(z) = points[start..].iter().map(|p| p.z).reduce(f64::min) {
            if z < -tol {
                return Err(Error::invalid(
                    format!("{field}: collision[{i}]"),
                    format!("reaches z = {z} m, below the ground plane z = 0 (move the base up with robot.base_xyz)"),
                ));
            }
        }
    }
    let on_ground: Vec<[f64; 2]> = points
        .iter()
        .filter(|p| p.z <= tol)
        .map(|p| [p.x, p.y])
        .collect();
    if on_ground.is_empty() {
        let z = points.iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
        return Err(Error::invalid(
            format!("{field}: collision"),
            format!("no point lies on the ground (the lowest is at z = {z} m)"),
        ));
    }
    Ok(convex_hull(&on_ground)?
        .into_iter()
        .map(|[x, y]| [x, y, 0.0])
        .collect())
}
