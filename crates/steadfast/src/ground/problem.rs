//! The decoupled ground problem of §4.1: with every contact on one plane and
//! one common normal, (4.7) splits into the normal system (4.8)/(4.22) in the
//! F_zi and the tangential system (4.9) in the F_xi, F_yi.
//!
//! Everything here is dimensionless: forces are divided by the load scale
//! s = max(‖F_R‖, ‖M_O‖/L) and lengths by L, the contacts' lever, so that
//! tolerances are relative.

use crate::contact::{ContactProblem, FrictionModel, Support};
use crate::error::{Error, Result};
use crate::loads::GroundReaction;
use crate::numerics::vec3::{dot, norm, sub};

/// A body on the ground: contact coordinates in the plane, the normal load
/// b₁ = (F_Rz, M_Ox, M_Oy) of (4.8) and the tangential load
/// b₂ = (F_Rx, F_Ry, M_Oz) of (4.9), both about P₁ and scaled.
///
/// Public so that V_N, its charts and S can be inspected (read-only: every
/// quantity has an accessor; the fields stay private so that a problem is
/// always the split of a valid [`ContactProblem`]).
#[derive(Clone, Debug, PartialEq)]
pub struct GroundProblem {
    /// (r_xi, r_yi)/L relative to P₁ in the plane frame (t₁, t₂ of P₁).
    pub(crate) points: Vec<[f64; 2]>,
    /// μ_i.
    pub(crate) mu: Vec<f64>,
    /// Columns t₁ᵢ, t₂ᵢ of contact i in the plane frame (a rotation).
    pub(crate) rot: Vec<[[f64; 2]; 2]>,
    /// b₁ / s with the moment rows divided by L.
    pub(crate) b: [f64; 3],
    /// b₂ / s with the moment row divided by L.
    pub(crate) wt: [f64; 3],
    /// s, N.
    pub(crate) scale: f64,
    /// L, m.
    pub(crate) length: f64,
    /// The friction model.
    pub(crate) model: FrictionModel,
}

impl GroundProblem {
    /// Checks that the contacts lie on one plane with one normal and splits
    /// the load. Errors name `contacts`.
    pub fn new(problem: &ContactProblem, reaction: &GroundReaction) -> Result<Self> {
        let set = problem.contacts();
        if set.support() != Support::Area {
            return Err(Error::invalid(
                "contacts",
                "percentage and guaranteed stability need contacts that span a plane (these lie on one line or at one point, so V_N is not described by the charts of eq. 4.24)",
            ));
        }
        if !set.is_planar_ground() {
            return Err(Error::invalid(
                "contacts",
                "percentage and guaranteed stability require all contacts on one plane with one common normal (a body on the ground, §4.3)",
            ));
        }
        let frames = set.frames();
        let (p0, e1, e2, n) = (
            frames[0].position,
            frames[0].t1,
            frames[0].t2,
            frames[0].normal,
        );
        // About P₁, in the contact plane, the normal and tangential systems
        // decouple (a reference point off the plane would couple them).
        let r = reaction.about(problem.origin(), p0);
        let length = set.length();
        let scale = norm(r.force).max(norm(r.moment) / length);
        let s = if scale > 0.0 { scale } else { 1.0 };
        let points = frames
            .iter()
            .map(|f| {
                let d = sub(f.position, p0);
                [dot(d, e1) / length, dot(d, e2) / length]
            })
            .collect();
        let rot = frames
            .iter()
            .map(|f| {
                [
                    [dot(f.t1, e1), dot(f.t1, e2)],
                    [dot(f.t2, e1), dot(f.t2, e2)],
                ]
            })
            .collect();
        Ok(Self {
            points,
            mu: frames.iter().map(|f| f.mu).collect(),
            rot,
            b: [
                dot(r.force, n) / s,
                dot(r.moment, e1) / (length * s),
                dot(r.moment, e2) / (length * s),
            ],
            wt: [
                dot(r.force, e1) / s,
                dot(r.force, e2) / s,
                dot(r.moment, n) / (length * s),
            ],
            scale: s,
            length,
            model: problem.model(),
        })
    }

    /// n_c.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Never true (a contact set has at least 3 contacts).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// a_zi = (1, r_yi, −r_xi), column i of \[A_nc,11\] in (4.8), scaled.
    pub fn a_z(&self, i: usize) -> [f64; 3] {
        let [x, y] = self.points[i];
        [1.0, y, -x]
    }

    /// The tangential wrench (F_x, F_y, M_z) of contact i's local tangential
    /// force (λ₁, λ₂): B_i R_i λ, the columns of \[A_nc,22\] in (4.9).
    pub fn tangential_wrench(&self, i: usize, l: [f64; 2]) -> [f64; 3] {
        let [x, y] = self.points[i];
        let r = self.rot[i];
        let u = r[0][0] * l[0] + r[1][0] * l[1];
        let v = r[0][1] * l[0] + r[1][1] * l[1];
        [u, v, x * v - y * u]
    }

    /// Unit tangential-wrench directions B_i R_i g_j of contact i's
    /// zonotope generators (without μ_i): the friction polygon of `model`
    /// is Σ_j [−g_j, g_j], a regular 2k-gon being a sum of k segments.
    pub(crate) fn generators(&self, i: usize, model: FrictionModel) -> Vec<[f64; 3]> {
        let e = model.edges();
        let k = e.len() / 2;
        (0..k)
            .map(|j| {
                let g = [(e[j + 1][0] - e[j][0]) / 2.0, (e[j + 1][1] - e[j][1]) / 2.0];
                self.tangential_wrench(i, g)
            })
            .collect()
    }

    /// (r_xi, r_yi)/L of contact i, relative to P₁ in the plane frame.
    pub fn point(&self, i: usize) -> [f64; 2] {
        self.points[i]
    }

    /// μ_i of contact i.
    pub fn mu(&self, i: usize) -> f64 {
        self.mu[i]
    }

    /// b₁ = (F_Rz, M_Ox, M_Oy) of (4.8), about P₁, divided by s (moment
    /// rows also by L).
    pub fn normal_load(&self) -> [f64; 3] {
        self.b
    }

    /// b₂ = (F_Rx, F_Ry, M_Oz) of (4.9), about P₁, divided by s (moment row
    /// also by L).
    pub fn tangential_load(&self) -> [f64; 3] {
        self.wt
    }

    /// L, m: lengths in this problem are multiples of it.
    pub fn lever(&self) -> f64 {
        self.length
    }

    /// The friction model.
    pub fn model(&self) -> FrictionModel {
        self.model
    }

    /// s, N: forces in this problem's scaled units are multiples of it.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// F_z in newtons from scaled normal forces.
    pub fn newtons(&self, f: &[f64]) -> Vec<f64> {
        f.iter().map(|x| x * self.scale).collect()
    }
}

/// What a ground problem's load-independent tables are built from: the
/// contacts in the plane (scaled by L), their frames and μ_i, and a friction
/// model. The zonotope generators d_ij = B_i R_i g_j, the facet normals of S
/// and every support h_i(a) follow from these alone; only |a·w_t| and the
/// normal load change with the load. A motion's instants share them (§5.3:
/// one ground problem throughout), as do a planner's checks of one stance.
#[derive(Clone, Debug)]
pub(crate) struct GeometryKey {
    points: Vec<[f64; 2]>,
    rot: Vec<[[f64; 2]; 2]>,
    mu: Vec<f64>,
    model: FrictionModel,
}

impl GeometryKey {
    fn of(g: &GroundProblem, model: FrictionModel) -> Self {
        Self {
            points: g.points.clone(),
            rot: g.rot.clone(),
            mu: g.mu.clone(),
            model,
        }
    }

    /// Equal bit for bit (so a table found under this key is the one that
    /// `g` would build: same inputs, same operations).
    fn matches(&self, g: &GroundProblem, model: FrictionModel) -> bool {
        fn bits<const N: usize>(a: &[[f64; N]], b: &[[f64; N]]) -> bool {
            a.len() == b.len()
                && a.iter()
                    .zip(b)
                    .all(|(x, y)| x.iter().zip(y).all(|(x, y)| x.to_bits() == y.to_bits()))
        }
        self.model == model
            && bits(&self.points, &g.points)
            && self.mu.len() == g.mu.len()
            && self
                .mu
                .iter()
                .zip(&g.mu)
                .all(|(x, y)| x.to_bits() == y.to_bits())
            && self.rot.len() == g.rot.len()
            && self.rot.iter().zip(&g.rot).all(|(x, y)| bits(x, y))
    }
}

/// The few geometries a thread met last, each with a table built from it
/// alone: a cache that cannot change an answer, since a hit returns what a
/// rebuild would (the key is compared bit for bit). Callers put only tables
/// of bounded size, so a thread holds at most [`GeometryCache::ENTRIES`]
/// of them.
pub(crate) struct GeometryCache<V> {
    entries: Vec<(GeometryKey, V)>,
}

impl<V> GeometryCache<V> {
    /// Geometries kept per cache and thread: the cone's inner and outer
    /// bracketing pyramids, and a second stance, still hit.
    pub(crate) const ENTRIES: usize = 4;

    /// An empty cache.
    pub(crate) const fn new() -> Self {
        Self {
            entries: Vec::new(),
        }
    }

    /// The table of `g`'s geometry under `model`, taken out of the cache.
    pub(crate) fn take(&mut self, g: &GroundProblem, model: FrictionModel) -> Option<V> {
        let i = self.entries.iter().position(|(k, _)| k.matches(g, model))?;
        Some(self.entries.remove(i).1)
    }

    /// The table of `g`'s geometry under `model`, left in the cache.
    pub(crate) fn get(&self, g: &GroundProblem, model: FrictionModel) -> Option<&V> {
        self.entries
            .iter()
            .find(|(k, _)| k.matches(g, model))
            .map(|(_, v)| v)
    }

    /// Keeps `value` as the table of `g`'s geometry under `model`, the
    /// least recently put one leaving when the cache is full.
    pub(crate) fn put(&mut self, g: &GroundProblem, model: FrictionModel, value: V) {
        self.entries.retain(|(k, _)| !k.matches(g, model));
        if self.entries.len() == Self::ENTRIES {
            self.entries.pop();
        }
        self.entries.insert(0, (GeometryKey::of(g, model), value));
    }
}
