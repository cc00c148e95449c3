//! Ground contacts from a link's collision geometry, the §5.6 rule ("the
//! contact points are the vertices of the convex hull of the points on the
//! ground") for any shape: the points of its boxes, cylinders and spheres
//! that lie on the ground plane z = 0 within a tolerance, reduced to the
//! vertices of their convex hull. The base's, for a robot resting on its
//! base; each named link's, for a robot standing on its feet, where each
//! point is also the stance feature the motion must keep in place.

use nalgebra::{Matrix3, Vector3};

use crate::error::{finite, Error, Result};
use crate::motion::stance::StanceFeature;
use crate::urdf::parse::{CollisionShape, Shape};

/// Vertices of the polygon inscribed in a cylinder's end circle when the
/// cylinder stands on that end: inscribed, so the support polygon is never
/// larger than the true disc (a conservative contact set).
pub const CIRCLE_VERTICES: usize = 16;

/// The features of one shape that can touch a plane below it, in the
/// link frame; `rotation` (the link frame in F_0) decides whether a
/// cylinder stands on an end disc or lies on its rims.
fn shape_features(s: &CollisionShape, rotation: &Matrix3<f64>, out: &mut Vec<StanceFeature>) {
    let local = |v: Vector3<f64>| -> [f64; 3] { (s.translation + s.rotation * v).into() };
    match s.geometry {
        Shape::Box([a, b, c]) => {
            for k in 0..8 {
                let sign = |bit: usize| if k & bit == 0 { -0.5 } else { 0.5 };
                let corner = Vector3::new(a * sign(1), b * sign(2), c * sign(4));
                out.push(StanceFeature::Point(local(corner)));
            }
        }
        Shape::Cylinder { radius, length } => {
            let u = (rotation * s.rotation).column(2).into_owned();
            let down = Vector3::new(0.0, 0.0, -1.0);
            let standing = (down - u * down.dot(&u)).norm() <= 1e-9;
            for end in [-0.5, 0.5] {
                let c = Vector3::new(0.0, 0.0, length * end);
                if standing {
                    // Standing on an end: the inscribed polygon of the disc.
                    for i in 0..CIRCLE_VERTICES {
                        let phi = std::f64::consts::TAU * i as f64 / CIRCLE_VERTICES as f64;
                        let v = c + Vector3::new(phi.cos(), phi.sin(), 0.0) * radius;
                        out.push(StanceFeature::Point(local(v)));
                    }
                } else {
                    // Otherwise each end circle's lowest point.
                    out.push(StanceFeature::Rim {
                        centre: local(c),
                        axis: (s.rotation * Vector3::z()).into(),
                        radius,
                    });
                }
            }
        }
        Shape::Sphere(r) => out.push(StanceFeature::Sphere {
            centre: s.translation.into(),
            radius: r,
        }),
        Shape::Other(_) => {}
    }
}

/// The features of a link's collision shapes that can be lowest in any
/// pose, in the link frame: a box's corners, each rim of a cylinder (its
/// lowest point, or its centre when it lies flat), a sphere's lowest point.
/// Meshes and capsules give none.
pub fn lowest_features(shapes: &[CollisionShape]) -> Vec<StanceFeature> {
    let mut out = Vec::new();
    for s in shapes {
        match s.geometry {
            Shape::Cylinder { radius, length } => {
                for end in [-0.5, 0.5] {
                    out.push(StanceFeature::Rim {
                        centre: (s.translation + s.rotation * Vector3::new(0.0, 0.0, length * end))
                            .into(),
                        axis: (s.rotation * Vector3::z()).into(),
                        radius,
                    });
                }
            }
            // A box's corners and a sphere's lowest point whatever the pose.
            _ => shape_features(s, &Matrix3::identity(), &mut out),
        }
    }
    out
}

/// The features of a link's collision shapes that touch the ground z = 0
/// within `tolerance`, with their points in F_0, reduced to the vertices
/// (counter-clockwise) of the convex hull of those points (§5.6). An error
/// when a shape reaches below −`tolerance` (the link is in the ground, not
/// on it), when no point touches the ground, or when a mesh or capsule is
/// among the shapes (their points are unknown). `rotation`, `translation`:
/// the link frame in F_0.
pub fn ground_features(
    link: &str,
    shapes: &[CollisionShape],
    rotation: &Matrix3<f64>,
    translation: &Vector3<f64>,
    tolerance: f64,
) -> Result<Vec<(StanceFeature, [f64; 3])>> {
    let tol = finite("contact_tolerance", tolerance)?;
    if tol < 0.0 {
        return Err(Error::invalid("contact_tolerance", "must not be negative"));
    }
    let field = format!("link \"{link}\"");
    if shapes.is_empty() {
        return Err(Error::invalid(
            format!("{field}: collision"),
            "contacts from geometry need a <collision> box, cylinder or sphere on the link",
        ));
    }
    let mut features = Vec::new();
    let mut points: Vec<Vector3<f64>> = Vec::new();
    for (i, s) in shapes.iter().enumerate() {
        if let Shape::Other(kind) = s.geometry {
            return Err(Error::invalid(
                format!("{field}: collision[{i}]"),
                format!("a {kind} gives no contact points: use a box, cylinder or sphere, or list the contacts"),
            ));
        }
        let start = features.len();
        shape_features(s, rotation, &mut features);
        points.extend(
            features[start..]
                .iter()
                .map(|f| f.position(rotation, translation)),
        );
        if let Some(z) = points[start..].iter().map(|p| p.z).reduce(f64::min) {
            if z < -tol {
                return Err(Error::invalid(
                    format!("{field}: collision[{i}]"),
                    format!("reaches z = {z} m, below the ground plane z = 0 (move the robot up with robot.base_xyz)"),
                ));
            }
        }
    }
    let on_ground: Vec<usize> = (0..points.len()).filter(|&i| points[i].z <= tol).collect();
    if on_ground.is_empty() {
        let z = points.iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
        return Err(Error::invalid(
            format!("{field}: collision"),
            format!("no point lies on the ground (the lowest is at z = {z} m)"),
        ));
    }
    let xy: Vec<[f64; 2]> = on_ground
        .iter()
        .map(|&i| [points[i].x, points[i].y])
        .collect();
    for (i, p) in xy.iter().enumerate() {
        for (k, v) in p.iter().enumerate() {
            finite(&format!("{field}: points[{i}][{k}]"), *v)?;
        }
    }
    Ok(crate::numerics::hull::convex_hull(&xy, 1e-12)
        .into_iter()
        .map(|h| {
            let i = on_ground[h];
            (features[i], [points[i].x, points[i].y, 0.0])
        })
        .collect())
}

/// The contact points r_i on z = 0 of a link resting on the ground: the
/// points of [`ground_features`].
pub fn ground_contacts(
    link: &str,
    shapes: &[CollisionShape],
    rotation: &Matrix3<f64>,
    translation: &Vector3<f64>,
    tolerance: f64,
) -> Result<Vec<[f64; 3]>> {
    Ok(
        ground_features(link, shapes, rotation, translation, tolerance)?
            .into_iter()
            .map(|(_, p)| p)
            .collect(),
    )
}
