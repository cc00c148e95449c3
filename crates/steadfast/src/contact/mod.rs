//! Contact points P_i, their inward normals and friction coefficients
//! (thesis §4, Fig. 4.2), and the friction models of §4.2.

pub(crate) mod constraints;
pub mod friction;
pub(crate) mod generating;
pub mod problem;

use serde::{Deserialize, Serialize};

use crate::error::{bounded3, finite, finite3, Error, Result, MAX_LENGTH, MAX_MU};
use crate::limits::MAX_CONTACTS;
use crate::numerics::vec3::{cross, dot, norm, scale, sub};

pub use friction::FrictionModel;
pub use problem::ContactProblem;

/// One contact point as given by the user.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// P_i, m, in the ground frame.
    pub position: [f64; 3],
    /// Inward unit normal (from the surface into the body); +z for the ground.
    #[serde(default = "up")]
    pub normal: [f64; 3],
    /// μ at this contact; `None` takes the common μ of the problem.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// First tangent direction t₁, which orients the friction pyramid. `None`
    /// takes the world x axis projected on the tangent plane (world y when x
    /// is normal to it), so ground contacts get t₁ = x, t₂ = y as in (4.16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangent: Option<[f64; 3]>,
}

fn up() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

impl Contact {
    /// A ground contact (normal +z) at `position` with the common μ.
    pub fn ground(position: [f64; 3]) -> Self {
        Self {
            position,
            normal: up(),
            mu: None,
            tangent: None,
        }
    }

    /// The same contact with a given inward normal.
    pub fn with_normal(mut self, normal: [f64; 3]) -> Self {
        self.normal = normal;
        self
    }
}

/// A validated contact: unit normal, orthonormal tangent frame, μ ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ContactFrame {
    /// P_i, m.
    pub position: [f64; 3],
    /// t₁ (unit).
    pub t1: [f64; 3],
    /// t₂ = n × t₁ (unit).
    pub t2: [f64; 3],
    /// n (unit, inward).
    pub normal: [f64; 3],
    /// μ_i ≥ 0.
    pub mu: f64,
}

impl ContactFrame {
    /// World force of local components (λ₁, λ₂, λₙ).
    pub fn force(&self, local: [f64; 3]) -> [f64; 3] {
        let mut f = [0.0; 3];
        for (k, fk) in f.iter_mut().enumerate() {
            *fk = self.t1[k] * local[0] + self.t2[k] * local[1] + self.normal[k] * local[2];
        }
        f
    }

    /// Local components (λ₁, λ₂, λₙ) of a world force.
    pub fn local(&self, f: [f64; 3]) -> [f64; 3] {
        [dot(self.t1, f), dot(self.t2, f), dot(self.normal, f)]
    }
}

/// What the contact points span: it decides which moments the contacts can
/// resist at all. Forces at points of a line L produce no moment about L;
/// forces at one point produce no moment about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Support {
    /// Every contact at one point (n_c = 1, or coincident contacts): the
    /// moment about that point must vanish.
    Point,
    /// Every contact on one straight line (n_c = 2, an edge, collinear
    /// feet): the moment about that line must vanish.
    Line,
    /// The contacts span a plane (or space): the general case of §4.
    Area,
}

/// The contact region: 1 ≤ n_c ≤ `MAX_CONTACTS` validated contacts, on a
/// point, a line or spanning a plane ([`Support`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ContactSet {
    frames: Vec<ContactFrame>,
    length: f64,
    centroid: [f64; 3],
    #[serde(skip)]
    support: Support,
}

/// Relative size below which two directions count as parallel, or a set of
/// points as collinear.
const DEGENERATE: f64 = 1e-9;

impl ContactSet {
    /// Validates contacts; `mu` is the common coefficient for contacts that
    /// give none. Errors name the field (`contacts[i].normal`, `mu`, …).
    pub fn new(contacts: &[Contact], mu: f64) -> Result<Self> {
        let mu = common_mu(mu)?;
        check_count(contacts.len())?;
        let mut frames = Vec::with_capacity(contacts.len());
        for (i, c) in contacts.iter().enumerate() {
            frames.push(frame(i, c, mu)?);
        }
        Self::from_frames(frames)
    }

    /// Ground contacts at `points` (normal +z, t₁ = x, t₂ = y) with a common
    /// μ: the same set as [`ContactSet::new`] builds from
    /// [`Contact::ground`] points, validated in one pass without building
    /// the [`Contact`]s.
    pub fn on_ground(points: &[[f64; 3]], mu: f64) -> Result<Self> {
        let mu = common_mu(mu)?;
        check_count(points.len())?;
        let mut frames = Vec::with_capacity(points.len());
        for (i, &p) in points.iter().enumerate() {
            frames.push(ContactFrame {
                position: position(i, p)?,
                t1: [1.0, 0.0, 0.0],
                t2: [0.0, 1.0, 0.0],
                normal: up(),
                mu,
            });
        }
        Self::from_frames(frames)
    }

    /// Centroid, L and the collinearity test of validated frames, in two
    /// passes over the points (the second usually stops at once).
    fn from_frames(frames: Vec<ContactFrame>) -> Result<Self> {
        let n = frames.len() as f64;
        let mut centroid = [0.0; 3];
        for f in &frames {
            for (c, p) in centroid.iter_mut().zip(f.position) {
                *c += p / n;
            }
        }
        // L about the centroid, and the farthest point from P_0 (the last
        // of equals), which fixes the direction of the collinearity test.
        let p0 = frames[0].position;
        let (mut length, mut far, mut far_norm) = (0.0f64, [0.0; 3], f64::NEG_INFINITY);
        for f in &frames {
            length = length.max(norm(sub(f.position, centroid)));
            let d = sub(f.position, p0);
            let nd = norm(d);
            if nd >= far_norm {
                (far, far_norm) = (d, nd);
            }
        }
        let noise = coordinate_noise(&frames);
        let support = if length <= noise {
            Support::Point
        } else if spans_a_plane(&frames, far, length, noise) {
            Support::Area
        } else {
            Support::Line
        };
        // A point support has no radius: L is then the coordinates' own
        // noise (at least 1e-100 m, so that M/L stays representable), and
        // the moment about the point must vanish to rounding.
        if support == Support::Point {
            length = noise.max(POINT_RADIUS);
        }
        Ok(Self {
            frames,
            length,
            centroid,
            support,
        })
    }

    /// What the contact points span.
    pub fn support(&self) -> Support {
        self.support
    }

    /// The validated contacts.
    pub fn frames(&self) -> &[ContactFrame] {
        &self.frames
    }

    /// n_c.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Never true: a set holds at least one contact.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Characteristic length L: the largest distance of a contact from the
    /// centroid of the contacts (> 0; for a [`Support::Point`] the
    /// coordinates' noise, see [`ContactSet::coordinate_noise`]). Moments
    /// are divided by it to compare them with forces.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Centroid of the contact points.
    pub fn centroid(&self) -> [f64; 3] {
        self.centroid
    }

    /// The same contacts with every μ_i replaced by `mu` (for μ_min sweeps).
    pub fn with_common_mu(&self, mu: f64) -> Self {
        let mut s = self.clone();
        for f in &mut s.frames {
            f.mu = mu;
        }
        s
    }

    /// True when all normals are equal and all points lie in one plane
    /// normal to them: the decoupled case of §4.1 (eqs. 4.8, 4.9).
    /// The heights are compared with DEGENERATE·L plus what the
    /// coordinates carry ([`ContactSet::coordinate_noise`]): a tilted plane
    /// at map coordinates is stored to ulp(5e6 m) ≈ 1e-9 m, more than
    /// 1e-9·L for a 4 cm footprint, yet it is one plane.
    pub fn is_planar_ground(&self) -> bool {
        let n0 = self.frames[0].normal;
        let p0 = self.frames[0].position;
        let tol = DEGENERATE * self.length + self.coordinate_noise();
        self.frames.iter().all(|f| {
            norm(sub(f.normal, n0)) <= DEGENERATE && dot(sub(f.position, p0), n0).abs() <= tol
        })
    }

    /// How far a point may be from where it was meant to be only because
    /// its coordinates are floating point numbers: 16ε·|coordinate|max (a
    /// few ulps of the farthest coordinate). Geometric tests add it to their
    /// footprint-relative tolerance so that they answer the same at the
    /// origin and at 1e8 m.
    pub fn coordinate_noise(&self) -> f64 {
        coordinate_noise(&self.frames)
    }
}

fn common_mu(mu: f64) -> Result<f64> {
    friction_coefficient("mu", mu)
}

/// μ within the range it may take, [0, `MAX_MU`]: a friction coefficient
/// is never negative, so the message gives the range from 0 (not the
/// symmetric one of the other bounded quantities).
fn friction_coefficient(field: &str, mu: f64) -> Result<f64> {
    finite(field, mu)?;
    if !(0.0..=MAX_MU).contains(&mu) {
        return Err(Error::invalid(
            field,
            format!("{mu:e} is outside the supported range [0, {MAX_MU:e}] (a friction coefficient is non-negative)"),
        ));
    }
    Ok(mu)
}

/// The contact radius L of a point support at the origin: small enough to
/// hold a moment to rounding, large enough that the largest supported moment
/// (1e20 N·m) divided by it stays finite when squared.
const POINT_RADIUS: f64 = 1e-100;

/// n_c within [1, `MAX_CONTACTS`], checked before anything is allocated.
fn check_count(n: usize) -> Result<()> {
    if n == 0 {
        return Err(Error::invalid(
            "contacts",
            "at least one contact is needed, got none",
        ));
    }
    if n > MAX_CONTACTS {
        return Err(Error::invalid(
            "contacts",
            format!("at most {MAX_CONTACTS} contacts are supported, got {n}"),
        ));
    }
    Ok(())
}

/// `contacts[i].position`, finite and within ±`MAX_LENGTH`; the field name
/// is only formatted for an error.
fn position(i: usize, p: [f64; 3]) -> Result<[f64; 3]> {
    // NaN fails `<=` too.
    if p.iter().all(|x| x.abs() <= MAX_LENGTH) {
        return Ok(p);
    }
    bounded3(&format!("contacts[{i}].position"), p, MAX_LENGTH, " m")
}

fn frame(i: usize, c: &Contact, mu_common: f64) -> Result<ContactFrame> {
    let position = position(i, c.position)?;
    let n = if c.normal.iter().all(|x| x.is_finite()) {
        c.normal
    } else {
        finite3(&format!("contacts[{i}].normal"), c.normal)?
    };
    let nn = norm(n);
    if nn == 0.0 {
        return Err(Error::invalid(
            format!("contacts[{i}].normal"),
            "must be a non-zero vector",
        ));
    }
    let normal = scale(n, 1.0 / nn);
    let mu = match c.mu {
        // The common case formats no field name.
        Some(m) if (0.0..=MAX_MU).contains(&m) => m,
        Some(m) => friction_coefficient(&format!("contacts[{i}].mu"), m)?,
        None => mu_common,
    };
    let t1 = match c.tangent {
        Some(t) => {
            let field = format!("contacts[{i}].tangent");
            let t = finite3(&field, t)?;
            project(t, normal).ok_or_else(|| {
                Error::invalid(
                    field,
                    "must be a non-zero vector not parallel to the normal",
                )
            })?
        }
        None => project([1.0, 0.0, 0.0], normal)
            .or_else(|| project([0.0, 1.0, 0.0], normal))
            .expect("x or y is not parallel to a unit normal"),
    };
    let t2 = cross(normal, t1);
    Ok(ContactFrame {
        position,
        t1,
        t2,
        normal,
        mu,
    })
}

/// Unit component of `v` orthogonal to the unit vector `n`, if not tiny.
fn project(v: [f64; 3], n: [f64; 3]) -> Option<[f64; 3]> {
    let nv = norm(v);
    if nv == 0.0 {
        return None;
    }
    let w = sub(v, scale(n, dot(v, n)));
    let nw = norm(w);
    (nw > 1e-6 * nv).then(|| scale(w, 1.0 / nw))
}

/// `far` is the farthest point from P_0, relative to it: it fixes a
/// direction, and any point off that line by more than DEGENERATE·L plus
/// `noise` (the coordinates' own, [`coordinate_noise`]) makes the set
/// non-collinear.
fn spans_a_plane(frames: &[ContactFrame], far: [f64; 3], length: f64, noise: f64) -> bool {
    let p0 = frames[0].position;
    let nf = norm(far);
    let tol = DEGENERATE * length + noise;
    if nf <= tol {
        return false;
    }
    let u = scale(far, 1.0 / nf);
    frames
        .iter()
        .any(|f| norm(cross(u, sub(f.position, p0))) > tol)
}

/// 16ε·|coordinate|max of the frames' points (see
/// [`ContactSet::coordinate_noise`]).
fn coordinate_noise(frames: &[ContactFrame]) -> f64 {
    let far = frames
        .iter()
        .flat_map(|f| f.position)
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    16.0 * f64::EPSILON * far
}
