//! Friction models: the Coulomb cone (eq. 4.5) and its linearisations by
//! regular pyramids (eqs. 4.16–4.20).
//!
//! In a contact's tangent frame (t₁, t₂, n) a force is (λ₁, λ₂, λₙ). The
//! inscribed pyramid with N faces has facet normals at angles
//! φ_k = π/2 + 2πk/N in the tangent plane and apothem μ·cos(π/N), so its edges
//! lie on the cone; this is exactly the orientation of the thesis' printed
//! rows (e.g. N = 4: |F_x| ≤ (μ/√2) F_z, |F_y| ≤ (μ/√2) F_z). The
//! circumscribed pyramid has the same facet normals and apothem μ, so it
//! contains the cone: an outer bound.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::limits::MAX_FACES;

/// How the friction cone of every contact is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(try_from = "String", into = "String")]
pub enum FrictionModel {
    /// The pyramid inscribed in the cone with `faces` faces (eqs. 4.16–4.20):
    /// conservative, "stable" under it implies stable under the cone.
    Pyramid {
        /// n_f, an even number ≥ 4.
        faces: usize,
    },
    /// The pyramid circumscribed about the cone: "unstable" under it implies
    /// unstable under the cone.
    Outer {
        /// n_f, an even number ≥ 4.
        faces: usize,
    },
    /// The exact Coulomb cone F_x² + F_y² ≤ (μ F_z)², eq. (4.5).
    Cone,
}

/// The scenarios' default: the four-sided inscribed pyramid `pyramid:4` of
/// eqs. (4.16–4.20), the model of the thesis' cases.
impl Default for FrictionModel {
    fn default() -> Self {
        FrictionModel::Pyramid { faces: 4 }
    }
}

impl FrictionModel {
    /// `pyramid:N` after checking N.
    pub fn pyramid(faces: usize) -> Result<Self> {
        check_faces(faces)?;
        Ok(FrictionModel::Pyramid { faces })
    }

    /// `outer:N` after checking N.
    pub fn outer(faces: usize) -> Result<Self> {
        check_faces(faces)?;
        Ok(FrictionModel::Outer { faces })
    }

    /// Number of faces, `None` for the cone.
    pub fn faces(&self) -> Option<usize> {
        match *self {
            FrictionModel::Pyramid { faces } | FrictionModel::Outer { faces } => Some(faces),
            FrictionModel::Cone => None,
        }
    }

    /// Distance of each facet from the axis per unit μ and unit normal force:
    /// cos(π/N) for the inscribed pyramid, 1 for the outer one and the cone.
    pub fn apothem(&self) -> f64 {
        match *self {
            FrictionModel::Pyramid { faces } => (PI / faces as f64).cos(),
            FrictionModel::Outer { .. } | FrictionModel::Cone => 1.0,
        }
    }

    /// Unit facet normals a_k in the tangent plane; the facet inequality is
    /// a_k·(λ₁, λ₂) ≤ μ·apothem·λₙ. Empty for the cone.
    pub fn facet_normals(&self) -> Vec<[f64; 2]> {
        match self.faces() {
            None => Vec::new(),
            Some(n) => (0..n)
                .map(|k| {
                    let phi = PI / 2.0 + 2.0 * PI * k as f64 / n as f64;
                    [phi.cos(), phi.sin()]
                })
                .collect(),
        }
    }

    /// The pyramid's edges per unit μ and unit normal force: the polygon's
    /// vertices (λ₁, λ₂), at radius apothem / cos(π/N), between consecutive
    /// facets. Empty for the cone.
    pub fn edges(&self) -> Vec<[f64; 2]> {
        match self.faces() {
            None => Vec::new(),
            Some(n) => {
                let r = self.apothem() / (PI / n as f64).cos();
                (0..n)
                    .map(|k| {
                        let phi = PI / 2.0 + PI / n as f64 + 2.0 * PI * k as f64 / n as f64;
                        [r * phi.cos(), r * phi.sin()]
                    })
                    .collect()
            }
        }
    }

    /// η_ℓ, the linearisation efficiency of Fig. 4.6: pyramid volume over cone
    /// volume, equal to the ratio of the cross-sections. Inscribed:
    /// (N/2)·sin(2π/N)/π; outer: N·tan(π/N)/π (> 1); cone: 1.
    pub fn efficiency(&self) -> f64 {
        match *self {
            FrictionModel::Pyramid { faces } => {
                let n = faces as f64;
                0.5 * n * (2.0 * PI / n).sin() / PI
            }
            FrictionModel::Outer { faces } => {
                let n = faces as f64;
                n * (PI / n).tan() / PI
            }
            FrictionModel::Cone => 1.0,
        }
    }

    /// Whether the model is polyhedral (an LP) rather than the exact cone.
    pub fn is_polyhedral(&self) -> bool {
        self.faces().is_some()
    }
}

/// How every method brackets the exact cone where it needs polyhedral
/// friction: pyramid:N ⊂ cone ⊂ outer:N (Fig. 4.6), the inner model proving
/// and the outer one refuting, with N on this one ladder of doublings. Each
/// method climbs it as far as its cost allows, since its work grows with N
/// at a different rate: [`ConeBracket::MEMBERSHIP`] for the per-sample zonotope
/// test (rows ∝ N²), [`ConeBracket::VERTEX_TEST`] for guaranteed stability's
/// per-vertex tables (∝ N²), [`ConeBracket::HIGH_DIM_VOLUME`] for exact volumes
/// with n_z ≥ 4 (S's rows ∝ (n_c·N)²), and the whole ladder up to
/// [`crate::limits::MAX_FACES`] where each rung is one cheap LP or polygon clip.
pub(crate) struct ConeBracket;

impl ConeBracket {
    /// N = 8, 16, …, 256: every rung doubles the faces.
    pub(crate) const LADDER: [usize; 6] = [8, 16, 32, 64, 128, 256];
    /// Faces of the bracketing pyramids in Monte Carlo membership tests.
    pub(crate) const MEMBERSHIP: usize = Self::LADDER[2];
    /// Faces of the coarser brackets tried before [`Self::MEMBERSHIP`]'s.
    pub(crate) const MEMBERSHIP_COARSE: [usize; 2] = [Self::LADDER[0], Self::LADDER[1]];
    /// Faces of the bracketing pyramids in guaranteed stability's vertex test.
    pub(crate) const VERTEX_TEST: usize = Self::LADDER[1];
    /// Most faces of the bracketing pyramids for exact volumes with n_z ≥ 4.
    pub(crate) const HIGH_DIM_VOLUME: usize = Self::LADDER[1];
    /// The finest rung.
    pub(crate) const FINEST: usize = Self::LADDER[5];
}

/// A friction model's geometry in a contact's tangent frame, computed once:
/// facet normals a_k, edges e_k (per unit μ and unit normal force) and the
/// apothem. Empty facets and edges for the cone.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionGeometry {
    /// [`FrictionModel::facet_normals`].
    pub facets: Vec<[f64; 2]>,
    /// [`FrictionModel::edges`].
    pub edges: Vec<[f64; 2]>,
    /// [`FrictionModel::apothem`].
    pub apothem: f64,
}

impl FrictionGeometry {
    /// The geometry of `model`.
    pub fn of(model: FrictionModel) -> Self {
        Self {
            facets: model.facet_normals(),
            edges: model.edges(),
            apothem: model.apothem(),
        }
    }
}

/// The world force of the pyramid edge (μ·e₁, μ·e₂, 1), in the frame with
/// axes (t₁, t₂, n): a generator of the contact's friction cone per unit
/// normal force (eq. 4.16).
pub(crate) fn edge_force(axes: &[[f64; 3]; 3], mu: f64, e: [f64; 2]) -> [f64; 3] {
    let local = [mu * e[0], mu * e[1], 1.0];
    let mut world = [0.0; 3];
    for (k, wk) in world.iter_mut().enumerate() {
        *wk = axes[0][k] * local[0] + axes[1][k] * local[1] + axes[2][k] * local[2];
    }
    world
}

/// The wrench (f, r̂ × f) of a force f at lever arm r̂ (eq. 4.7's columns).
pub(crate) fn wrench(r: [f64; 3], f: [f64; 3]) -> [f64; 6] {
    let m = crate::numerics::vec3::cross(r, f);
    [f[0], f[1], f[2], m[0], m[1], m[2]]
}

fn check_faces(faces: usize) -> Result<()> {
    if faces < 4 || !faces.is_multiple_of(2) {
        return Err(Error::invalid(
            "friction",
            format!("the number of pyramid faces must be even and at least 4, got {faces}"),
        ));
    }
    if faces > MAX_FACES {
        return Err(Error::invalid(
            "friction",
            format!("at most {MAX_FACES} pyramid faces are supported, got {faces}"),
        ));
    }
    Ok(())
}

impl fmt::Display for FrictionModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrictionModel::Pyramid { faces } => write!(f, "pyramid:{faces}"),
            FrictionModel::Outer { faces } => write!(f, "outer:{faces}"),
            FrictionModel::Cone => write!(f, "cone"),
        }
    }
}

impl FromStr for FrictionModel {
    type Err = Error;

    /// Parses `pyramid:N`, `outer:N` or `cone`.
    fn from_str(s: &str) -> Result<Self> {
        let s = s.trim();
        if s == "cone" {
            return Ok(FrictionModel::Cone);
        }
        let bad = || {
            Error::invalid(
                "friction",
                format!("expected `pyramid:N`, `outer:N` or `cone`, got `{s}`"),
            )
        };
        let (kind, n) = s.split_once(':').ok_or_else(bad)?;
        let n = n.trim();
        let faces: usize = match n.parse() {
            Ok(f) => f,
            // All digits but past usize: too many faces, not a typo.
            Err(_) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
                return Err(Error::invalid(
                    "friction",
                    format!("at most {MAX_FACES} pyramid faces are supported, got {n}"),
                ))
            }
            Err(_) => return Err(bad()),
        };
        match kind.trim() {
            "pyramid" => FrictionModel::pyramid(faces),
            "outer" => FrictionModel::outer(faces),
            _ => Err(bad()),
        }
    }
}

impl TryFrom<String> for FrictionModel {
    type Error = Error;
    fn try_from(s: String) -> Result<Self> {
        s.parse()
    }
}

impl From<FrictionModel> for String {
    fn from(m: FrictionModel) -> String {
        m.to_string()
    }
}
