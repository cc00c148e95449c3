//! The stance of a motion: the contact points r_i of §5.6 are fixed for the
//! whole motion (inputs I-5 of Fig. 6.1), which is only true while the
//! robot keeps them where they were at t = 0. For a robot whose contacts
//! are points of moving links (a legged robot's feet), that is a kinematic
//! condition of the motion: each stance contact must neither slide nor
//! lift. [`Stance`] holds the points at t = 0 and measures, at an instant,
//! how far each has moved; the motion analysis reports every instant where
//! one moved more than the tolerance, and such a motion is not executable.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use crate::error::{finite, Error, Result};

/// Default stance tolerance, relative to the stance's size (see
/// [`Stance::new`]): a contact may move 0.1 % of it.
pub const DEFAULT_STANCE_TOLERANCE: f64 = 1e-3;

/// The point of a link that touches the ground, in the link's frame. A
/// sphere or a cylinder's rim touches at its lowest point, which is not a
/// fixed point of the link when it rolls: it is found again at each
/// instant, so rolling in place is not sliding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StanceFeature {
    /// A point fixed in the link (a box corner, a vertex of a cylinder's
    /// end disc standing on the ground).
    Point([f64; 3]),
    /// The lowest point of a sphere: centre, radius.
    Sphere {
        /// Centre in the link frame, m.
        centre: [f64; 3],
        /// Radius, m.
        radius: f64,
    },
    /// The lowest point of a circle (a cylinder's end rim when it lies on
    /// its side): centre, the circle's unit normal, radius.
    Rim {
        /// Centre in the link frame, m.
        centre: [f64; 3],
        /// The circle's axis in the link frame (unit).
        axis: [f64; 3],
        /// Radius, m.
        radius: f64,
    },
}

impl StanceFeature {
    /// Where the feature touches, in F_0, for the link frame at
    /// (`rotation`, `origin`).
    pub fn position(&self, rotation: &Matrix3<f64>, origin: &Vector3<f64>) -> Vector3<f64> {
        let at = |p: &[f64; 3]| rotation * Vector3::from(*p) + origin;
        let down = Vector3::new(0.0, 0.0, -1.0);
        match self {
            StanceFeature::Point(p) => at(p),
            StanceFeature::Sphere { centre, radius } => at(centre) + down * *radius,
            StanceFeature::Rim {
                centre,
                axis,
                radius,
            } => {
                let u = rotation * Vector3::from(*axis);
                let radial = down - u * down.dot(&u);
                // A disc lying flat touches everywhere at its centre's
                // height: the centre is as good a point as any.
                let n = radial.norm();
                if n > 1e-12 {
                    at(centre) + radial * (*radius / n)
                } else {
                    at(centre)
                }
            }
        }
    }
}

/// The names in order of first appearance, once each (a link gives
/// several contacts or features).
pub fn distinct<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for n in names {
        if !out.contains(&n) {
            out.push(n);
        }
    }
    out
}

/// One stance contact: a feature of a link and where it touched at t = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct StanceContact {
    /// The link's index in the robot's tree.
    pub link: usize,
    /// The link's name.
    pub link_name: String,
    /// What touches.
    pub feature: StanceFeature,
    /// Its position at t = 0 in F_0, m (the contact point r_i).
    pub start: [f64; 3],
}

/// The stance contacts and how far they may move.
#[derive(Clone, Debug, PartialEq)]
pub struct Stance {
    contacts: Vec<StanceContact>,
    relative: f64,
    tolerance: f64,
    clearance: Vec<(usize, String, StanceFeature)>,
}

/// An instant at which a link other than the stance's went below the
/// ground by more than the stance tolerance: the lowest one.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct GroundPenetration {
    /// t_k, s.
    pub t: f64,
    /// The link.
    pub link: String,
    /// The height of its lowest point, m (negative).
    pub height: f64,
}

/// An instant at which a stance contact moved more than the tolerance: the
/// worst contact at that instant.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StanceSlip {
    /// t_k, s.
    pub t: f64,
    /// The contact (index into the report's `contacts`).
    pub contact: usize,
    /// Its link.
    pub link: String,
    /// How far it is from where it was at t = 0, m.
    pub displacement: f64,
    /// Its height above the ground, m (positive: lifted).
    pub height: f64,
}

impl Stance {
    /// The stance of `contacts` with tolerance `relative` × the stance's
    /// size, the larger of the contacts' radius about their centroid and
    /// the distance from that centroid to the mass centre at t = 0
    /// (`com`), so that a one-point stance has a size too. The tolerance is
    /// then the same share of the scene however it is scaled.
    pub fn new(contacts: Vec<StanceContact>, relative: f64, com: [f64; 3]) -> Result<Self> {
        let relative = finite("stance_tolerance", relative)?;
        if relative <= 0.0 {
            return Err(Error::invalid("stance_tolerance", "must be positive"));
        }
        if contacts.is_empty() {
            return Err(Error::invalid("contacts.links", "needs at least one link"));
        }
        let n = contacts.len() as f64;
        let c = contacts
            .iter()
            .fold(Vector3::zeros(), |s, k| s + Vector3::from(k.start))
            / n;
        let radius = contacts
            .iter()
            .map(|k| (Vector3::from(k.start) - c).norm())
            .fold(0.0, f64::max);
        let size = radius.max((Vector3::from(com) - c).norm());
        if !(size > 0.0 && size.is_finite()) {
            return Err(Error::invalid(
                "contacts.links",
                "the stance has no size (one point, under the mass centre at the same point)",
            ));
        }
        Ok(Self {
            contacts,
            relative,
            tolerance: relative * size,
            clearance: Vec::new(),
        })
    }

    /// The same stance, also checking that the lowest points `features`
    /// (link index, link name, feature) of the other links stay above the
    /// ground: a swinging foot must not pass through it.
    pub fn with_clearance(self, features: Vec<(usize, String, StanceFeature)>) -> Self {
        Self {
            clearance: features,
            ..self
        }
    }

    /// The links checked for clearance, by name, once each.
    pub fn clearance_links(&self) -> Vec<&str> {
        distinct(self.clearance.iter().map(|(_, name, _)| name.as_str()))
    }

    /// The lowest of the clearance features at time `t`, if it is below the
    /// ground by more than the tolerance (NaN counts as below).
    pub fn penetration(
        &self,
        t: f64,
        pose: impl Fn(usize) -> Option<(Matrix3<f64>, Vector3<f64>)>,
    ) -> Option<GroundPenetration> {
        let mut lowest: Option<GroundPenetration> = None;
        for (link, name, f) in &self.clearance {
            let Some((r, o)) = pose(*link) else { continue };
            let z = f.position(&r, &o).z;
            let below = z.is_nan() || z < -self.tolerance;
            if below && lowest.as_ref().is_none_or(|l| z.is_nan() || z < l.height) {
                lowest = Some(GroundPenetration {
                    t,
                    link: name.clone(),
                    height: z,
                });
            }
        }
        lowest
    }

    /// The contacts, in the order of the contact problem's.
    pub fn contacts(&self) -> &[StanceContact] {
        &self.contacts
    }

    /// The tolerance as given, relative to the stance's size.
    pub fn relative_tolerance(&self) -> f64 {
        self.relative
    }

    /// How far a contact may move, m.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The stance contact that moved most at time `t` (NaN counts as the
    /// most); `pose(link)` is the link frame in F_0 at that instant.
    pub fn worst(
        &self,
        t: f64,
        pose: impl Fn(usize) -> Option<(Matrix3<f64>, Vector3<f64>)>,
    ) -> Option<StanceSlip> {
        let mut worst: Option<StanceSlip> = None;
        for (i, c) in self.contacts.iter().enumerate() {
            let Some((r, o)) = pose(c.link) else { continue };
            let p = c.feature.position(&r, &o);
            let d = (p - Vector3::from(c.start)).norm();
            if worst
                .as_ref()
                .is_none_or(|w| d.is_nan() || d > w.displacement)
            {
                worst = Some(StanceSlip {
                    t,
                    contact: i,
                    link: c.link_name.clone(),
                    displacement: d,
                    height: p.z,
                });
            }
        }
        worst
    }

    /// Whether `s` moved more than the tolerance (NaN moved: it is never
    /// within it).
    pub fn moved(&self, s: &StanceSlip) -> bool {
        s.displacement.is_nan() || s.displacement > self.tolerance
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn a_sphere_rolling_in_place_keeps_its_contact_and_a_corner_turning_does_not() {
        let sphere = StanceFeature::Sphere {
            centre: [0.0, 0.0, 0.0],
            radius: 0.02,
        };
        let corner = StanceFeature::Point([0.05, 0.0, -0.02]);
        let o = Vector3::new(1.0, 2.0, 0.02);
        let turned = Rotation3::from_euler_angles(0.0, 0.4, 0.0).into_inner();
        let still = Matrix3::identity();
        let p0 = sphere.position(&still, &o);
        let p1 = sphere.position(&turned, &o);
        assert!((p0 - p1).norm() < 1e-15 && p0.z.abs() < 1e-15);
        assert!((corner.position(&still, &o) - corner.position(&turned, &o)).norm() > 1e-2);
    }

    #[test]
    fn a_rim_touches_at_its_lowest_point_and_a_flat_disc_at_its_centre() {
        let rim = StanceFeature::Rim {
            centre: [0.0; 3],
            axis: [0.0, 1.0, 0.0],
            radius: 0.1,
        };
        let o = Vector3::new(0.0, 0.0, 0.1);
        let p = rim.position(&Matrix3::identity(), &o);
        assert!((p - Vector3::zeros()).norm() < 1e-15);
        // Tilted 0.5 rad about x: still the rim's lowest point, on its circle.
        let r = Rotation3::from_euler_angles(0.5, 0.0, 0.0).into_inner();
        let p = rim.position(&r, &o);
        assert!(((p - o).norm() - 0.1).abs() < 1e-15 && p.z < 0.1 && p.x.abs() < 1e-15);
        let flat = Rotation3::from_euler_angles(std::f64::consts::FRAC_PI_2, 0.0, 0.0).into_inner();
        assert!((rim.position(&flat, &o) - o).norm() < 1e-15);
    }

    #[test]
    fn a_slip_beyond_the_tolerance_is_reported_with_its_height() {
        let contact = |x: f64| StanceContact {
            link: 1,
            link_name: "foot".into(),
            feature: StanceFeature::Point([x, 0.0, 0.0]),
            start: [x, 0.0, 0.0],
        };
        let stance = Stance::new(vec![contact(0.0), contact(1.0)], 1e-3, [0.5, 0.0, 1.0]).unwrap();
        // Size: the CoM is 1 m above the centroid, more than the 0.5 m radius.
        assert!((stance.tolerance() - 1e-3).abs() < 1e-15);
        let lifted = |z: f64| move |_| Some((Matrix3::identity(), Vector3::new(0.0, 0.0, z)));
        assert!(!stance.moved(&stance.worst(0.0, lifted(0.9e-3)).unwrap()));
        let s = stance.worst(0.5, lifted(2e-3)).unwrap();
        assert!(stance.moved(&s));
        assert_eq!((s.contact, s.link.as_str()), (0, "foot"));
        assert!((s.height - 2e-3).abs() < 1e-15 && s.t == 0.5);
        assert!(stance.moved(&stance.worst(0.0, lifted(f64::NAN)).unwrap()));
        assert!(Stance::new(vec![contact(0.0)], 1e-3, [0.0; 3]).is_err());
        assert!(Stance::new(vec![contact(0.0)], -1.0, [0.0, 0.0, 1.0]).is_err());
    }
}
