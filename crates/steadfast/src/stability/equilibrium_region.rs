//! Where may the centre of mass go? The equilibrium region: the positions of
//! C_m, moved across gravity with everything else held as given (the mass,
//! the CoM's height along g, the external forces at their points, the free
//! moments), at which the body is potentially stable (§4.1, eqs. 4.4–4.7).
//!
//! Moving C_m by δ ⊥ g adds −δ × m·g to M_O and leaves F_R alone (eq. 4.1),
//! so the ground load is affine in δ: w(δ) = w₀ + J δ. Under a pyramid
//! (eq. 4.16) the contact wrenches are the cone of the edge wrenches W_j, and
//! the region is the projection of {(λ, δ): Σ λ_j W_j = w₀ + J δ, λ ≥ 0} onto
//! δ: a convex polygon. It is found exactly by incremental projection (Bretl
//! and Lall, IEEE T-RO 2008): a support LP in the outer normal of each edge
//! of the polygon found so far, until every edge is a support line. Each
//! vertex keeps the LP's contact forces, re-checked at that CoM; each edge a
//! Farkas certificate of the load just beyond its midpoint, re-checked.

use serde::Serialize;

use crate::contact::friction::{edge_force, wrench};
use crate::contact::{ContactProblem, FrictionModel};
use crate::error::{Error, Result};
use crate::loads::{GroundReaction, Loads};
use crate::numerics::dense_lp::{self, LpOutcome, ROWS};
use crate::numerics::vec3::{cross, dot, norm, scale, sub};
use crate::stability::potential::fast::potential_stability_fast;
use crate::stability::potential::{check_certificate, check_witness, load_scale};
use crate::stability::{UnknownReason, Verdict};

/// Most vertices of a region before it is left unknown: the polygon of a
/// pyramid with n_g edge wrenches has at most n_g·(n_g − 1) vertices, far
/// fewer in practice; this bounds the LPs (one per vertex and edge).
pub const MAX_REGION_VERTICES: usize = 4096;

/// Support points closer than this, per contact radius L, are one vertex;
/// an edge whose support LP gains less is final.
const SAME_POINT: f64 = 1e-9;

/// How far beyond an edge's midpoint, per contact radius, its certificate is
/// taken: outside the re-check's band (1e-7 of the load), inside every
/// real margin.
const BEYOND: f64 = 1e-5;

/// A vertex of the equilibrium region, with its evidence.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct RegionVertex {
    /// The CoM there, m (the given CoM moved across gravity).
    pub com: [f64; 3],
    /// Contact forces holding the body with the CoM there, N, one per
    /// contact, re-checked (eq. 4.7 and the pyramid).
    pub forces: Vec<[f64; 3]>,
}

/// An edge of the equilibrium region, from vertex k to vertex k + 1.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct RegionEdge {
    /// Its outward unit normal in the region's plane (components along the
    /// region's axes u, v).
    pub normal: [f64; 2],
    /// The CoM tried just beyond the edge's midpoint, m.
    pub beyond: [f64; 3],
    /// The Farkas direction c (about the contacts' centroid, moments per
    /// contact radius) proving that no admissible contact forces hold the
    /// body with the CoM at `beyond`: c·W ≥ 0 on every edge wrench, c·w < 0,
    /// re-checked.
    pub certificate: [f64; 6],
}

/// The equilibrium region: a convex polygon in the plane through the given
/// CoM across gravity, vertices counter-clockwise seen from above (against
/// g).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct EquilibriumRegion {
    /// The plane's axes u, v (unit, ⊥ g, (u, v, −ĝ) right-handed): x and y
    /// under gravity along −z.
    pub axes: [[f64; 3]; 2],
    /// Its vertices. One vertex: the region is a point; two: a segment.
    pub vertices: Vec<RegionVertex>,
    /// Its edges, edge k from vertex k to vertex k + 1 (mod n); none for a
    /// point, two (both sides) for a segment.
    pub edges: Vec<RegionEdge>,
    /// Support LPs solved.
    pub lps: usize,
}

impl EquilibriumRegion {
    /// How deep `com` lies in the region, m, measured in its plane (the
    /// point projected along gravity): inside, the distance to the nearest
    /// edge; outside, minus the largest distance beyond an edge's line (a
    /// lower bound on minus the distance to the polygon). A stability margin
    /// in metres: how far the CoM may move before the body can tip or slide.
    pub fn depth(&self, com: [f64; 3]) -> f64 {
        let at = |p: [f64; 3]| plane_coordinates(&self.axes, com, p);
        if self.edges.is_empty() {
            // One vertex: the region is a point.
            return self.vertices.first().map_or(f64::NEG_INFINITY, |w| {
                let a = at(w.com);
                -a[0].hypot(a[1])
            });
        }
        let n = self.vertices.len();
        self.edges
            .iter()
            .enumerate()
            .map(|(k, e)| dot2(e.normal, at(self.vertices[k % n].com)))
            .fold(f64::INFINITY, f64::min)
    }

    /// The box of the vertices in plane coordinates about `from`
    /// ([`plane_coordinates`]): (lowest, highest) along u and along v.
    pub(crate) fn bounds(&self, from: [f64; 3]) -> ([f64; 2], [f64; 2]) {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for vx in &self.vertices {
            let q = plane_coordinates(&self.axes, from, vx.com);
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        (lo, hi)
    }
}

/// `p`'s coordinates along a region's axes u, v about `from`, m (taken as
/// differences first, so that a scene far from the origin loses nothing).
pub(crate) fn plane_coordinates(axes: &[[f64; 3]; 2], from: [f64; 3], p: [f64; 3]) -> [f64; 2] {
    let d = sub(p, from);
    [dot(d, axes[0]), dot(d, axes[1])]
}

/// The point at plane coordinates `q` about `from`: from + q_u u + q_v v.
pub(crate) fn plane_point(axes: &[[f64; 3]; 2], from: [f64; 3], q: [f64; 2]) -> [f64; 3] {
    let [u, v] = axes;
    std::array::from_fn(|k| from[k] + q[0] * u[k] + q[1] * v[k])
}

/// The ground reaction of `loads` with the CoM moved to `com`, everything
/// else held, denoised as the problem's checks take it.
pub(crate) fn reaction_with_com(
    problem: &ContactProblem,
    loads: &Loads,
    com: [f64; 3],
) -> Result<GroundReaction> {
    let moved = Loads {
        center_of_mass: com,
        ..loads.clone()
    };
    Ok(problem.denoised(moved.ground_reaction(problem.origin())?))
}

/// What [`equilibrium_region`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Region {
    /// A bounded convex polygon (or a segment, or a point).
    Polygon {
        /// The polygon with its evidence.
        #[serde(flatten)]
        region: EquilibriumRegion,
    },
    /// No CoM position across gravity lets the body stand (the other loads
    /// alone tip or slide it): the support LP has no feasible point, and at
    /// the CoM as given the body is shown unstable by `certificate`.
    Empty {
        /// The Farkas direction (about the contacts' centroid, moments per
        /// contact radius) for the CoM as given, re-checked.
        certificate: [f64; 6],
    },
    /// The region is unbounded (the weight is not opposed by the contacts'
    /// normals: e.g. gravity along the ground).
    Unbounded,
    /// The region could not be computed with evidence.
    Unknown {
        /// Why.
        reason: UnknownReason,
    },
}

/// The plane across gravity: u, v with (u, v, −ĝ) right-handed.
fn axes(g: [f64; 3]) -> [[f64; 3]; 2] {
    let up = scale(g, -1.0 / norm(g));
    // The world axis least aligned with up, made ⊥ up.
    let pick = if up[0].abs() <= up[1].abs().min(up[2].abs()) {
        [1.0, 0.0, 0.0]
    } else if up[1].abs() <= up[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let u = sub(pick, scale(up, dot(pick, up)));
    let u = scale(u, 1.0 / norm(u));
    [u, cross(up, u)]
}

/// The region's set-up: scaled columns, load and the map from the plane.
struct Projection<'a> {
    problem: &'a ContactProblem,
    loads: &'a Loads,
    axes: [[f64; 3]; 2],
    /// The LP's columns, built once: the edge wrenches W_j (about C,
    /// moments per L, per unit normal force), then −J_u, J_u, −J_v, J_v
    /// (∂w/∂a, ∂w/∂b for δ = L·(a u + b v), per unit load) for a⁺, a⁻, b⁺, b⁻.
    cols: Vec<[f64; ROWS]>,
    /// World force of each edge column, per unit λ.
    forces: Vec<(usize, [f64; 3])>,
    /// w₀ per unit load s.
    w0: [f64; ROWS],
    /// s, N, and L, m.
    s: f64,
    l: f64,
}

impl Projection<'_> {
    /// The CoM at plane coordinates (a, b), per contact radius.
    fn com(&self, p: [f64; 2]) -> [f64; 3] {
        let c = self.loads.center_of_mass;
        let [u, v] = self.axes;
        let mut out = c;
        for k in 0..3 {
            out[k] += self.l * (p[0] * u[k] + p[1] * v[k]);
        }
        out
    }

    fn reaction(&self, p: [f64; 2]) -> Result<GroundReaction> {
        reaction_with_com(self.problem, self.loads, self.com(p))
    }

    /// The support LP in direction d: the point maximising d·(a, b) and its
    /// witness forces.
    fn support(&self, d: [f64; 2]) -> Support {
        let n = self.forces.len();
        let mut cost = vec![0.0; n];
        cost.extend([-d[0], d[0], -d[1], d[1]]);
        match dense_lp::solve(&self.cols, &cost, self.w0) {
            LpOutcome::Optimal { x, .. } => {
                let p = [x[n] - x[n + 1], x[n + 2] - x[n + 3]];
                let mut f = vec![[0.0; 3]; self.problem.contacts().len()];
                for (j, &(i, e)) in self.forces.iter().enumerate() {
                    for k in 0..3 {
                        f[i][k] += x[j] * e[k] * self.s;
                    }
                }
                Support::Point(p, f)
            }
            LpOutcome::Infeasible => Support::Empty,
            LpOutcome::Unbounded => Support::Unbounded,
            LpOutcome::Failed(why) => Support::Failed(why),
        }
    }
}

enum Support {
    Point([f64; 2], Vec<[f64; 3]>),
    Empty,
    Unbounded,
    Failed(&'static str),
}

/// The equilibrium region of a body on `problem`'s contacts under `loads`
/// (its CoM moved across gravity; see the module docs). Errors name the
/// field: `loads.mass` (no weight: the CoM does not matter), `friction`
/// (the cone, whose region is not a polygon: pyramid:N bounds it from
/// inside, outer:N from outside), and those of [`Loads::ground_reaction`].
pub fn equilibrium_region(problem: &ContactProblem, loads: &Loads) -> Result<Region> {
    if problem.model() == FrictionModel::Cone {
        return Err(Error::invalid(
            "friction",
            "the cone's equilibrium region is not a polygon: pyramid:N gives a region inside it, outer:N one containing it",
        ));
    }
    let reaction = problem.denoised(loads.ground_reaction(problem.origin())?);
    // What moves with the CoM: the weight and the d'Alembert force,
    // m (g − a). Finite: `ground_reaction` has bounded m, g and a.
    let weight = scale(sub(loads.gravity, loads.com_acceleration), loads.mass);
    if norm(weight) <= 0.0 {
        return Err(Error::invalid(
            "loads.mass",
            "the equilibrium region needs a weight (m·(g − a) ≠ 0): without one the CoM's position does not matter",
        ));
    }
    let (l, s) = (problem.lever(), load_scale(problem, &reaction));
    let axes = axes(loads.gravity);
    let mut cols = Vec::new();
    let mut forces = Vec::new();
    let edges = problem.model().edges();
    for (i, fr) in problem.contacts().frames().iter().enumerate() {
        let r = problem.lever_arm(fr.position);
        let frame = [fr.t1, fr.t2, fr.normal];
        for e in &edges {
            let f = edge_force(&frame, fr.mu, *e);
            cols.push(wrench(r, f));
            forces.push((i, f));
        }
    }
    let rc = problem.about_pivot(&reaction);
    let w0 = [
        rc.force[0] / s,
        rc.force[1] / s,
        rc.force[2] / s,
        rc.moment[0] / (l * s),
        rc.moment[1] / (l * s),
        rc.moment[2] / (l * s),
    ];
    // δ = L·u moves M by −L·u × m·g: per unit load and per L, −u × m·g / s.
    let j = |u: [f64; 3]| {
        let m = scale(cross(u, weight), -1.0 / s);
        [0.0, 0.0, 0.0, m[0], m[1], m[2]]
    };
    let (ju, jv) = (j(axes[0]), j(axes[1]));
    let neg = |c: [f64; ROWS]| c.map(|x| -x);
    cols.extend([neg(ju), ju, neg(jv), jv]);
    let pr = Projection {
        problem,
        loads,
        axes,
        cols,
        forces,
        w0,
        s,
        l,
    };
    Ok(project(&pr))
}

/// Incremental projection: the polygon of support points, refined edge by
/// edge until every edge's outer normal adds nothing.
fn project(pr: &Projection) -> Region {
    let mut lps = 0;
    let mut pts: Vec<([f64; 2], Vec<[f64; 3]>)> = Vec::new();
    // Three directions 120° apart span the plane.
    for k in 0..3 {
        let t = 2.0 * std::f64::consts::PI * k as f64 / 3.0;
        lps += 1;
        match pr.support([t.cos(), t.sin()]) {
            Support::Point(p, f) => {
                if !pts.iter().any(|(q, _)| close(*q, p)) {
                    pts.push((p, f));
                }
            }
            Support::Empty => return empty(pr),
            Support::Unbounded => return Region::Unbounded,
            Support::Failed(why) => {
                return Region::Unknown {
                    reason: UnknownReason::Numerical(why),
                }
            }
        }
    }
    // Counter-clockwise about their mean.
    let mean = pts.iter().fold([0.0; 2], |m, (p, _)| {
        [
            m[0] + p[0] / pts.len() as f64,
            m[1] + p[1] / pts.len() as f64,
        ]
    });
    pts.sort_by(|(p, _), (q, _)| angle(*p, mean).total_cmp(&angle(*q, mean)));
    let mut done = vec![false; pts.len()];
    let mut k = 0;
    while pts.len() >= 2 && done.iter().any(|d| !d) {
        if pts.len() > MAX_REGION_VERTICES {
            return Region::Unknown {
                reason: UnknownReason::Numerical("the region has more vertices than the limit"),
            };
        }
        let n = pts.len();
        if done[k % n] {
            k += 1;
            continue;
        }
        let i = k % n;
        let (a, b) = (pts[i].0, pts[(i + 1) % n].0);
        let normal = outward(a, b);
        lps += 1;
        match pr.support(normal) {
            Support::Point(p, f) => {
                let gain = dot2(normal, p) - dot2(normal, a);
                if gain > SAME_POINT && !close(p, a) && !close(p, b) {
                    pts.insert(i + 1, (p, f));
                    done.insert(i + 1, false);
                    done[i] = false;
                } else {
                    done[i] = true;
                    k += 1;
                }
            }
            Support::Empty => return empty(pr),
            Support::Unbounded => return Region::Unbounded,
            Support::Failed(why) => {
                return Region::Unknown {
                    reason: UnknownReason::Numerical(why),
                }
            }
        }
    }
    drop_collinear(&mut pts);
    evidence(pr, pts, lps)
}

/// Removes support points that lie on the segment between their
/// neighbours (an LP whose optimal face is an edge may return a point
/// inside it): they are not vertices.
fn drop_collinear(pts: &mut Vec<([f64; 2], Vec<[f64; 3]>)>) {
    let mut i = 0;
    while pts.len() > 2 && i < pts.len() {
        let n = pts.len();
        let (a, p, b) = (pts[(i + n - 1) % n].0, pts[i].0, pts[(i + 1) % n].0);
        let off = dot2(outward(a, b), [p[0] - a[0], p[1] - a[1]]);
        // Between them too: of three points on one line (a segment region)
        // each is on the others' line, and only the middle one goes.
        let ab = [b[0] - a[0], b[1] - a[1]];
        let along = dot2(ab, [p[0] - a[0], p[1] - a[1]]);
        if off.abs() <= SAME_POINT && along > 0.0 && along < dot2(ab, ab) {
            pts.remove(i);
        } else {
            i += 1;
        }
    }
}

/// The support LP found no feasible point: the region is empty, confirmed
/// at the CoM as given by a re-checked certificate (else unknown).
fn empty(pr: &Projection) -> Region {
    let verdict = match pr.reaction([0.0, 0.0]) {
        Ok(r) => potential_stability_fast(pr.problem, &r),
        Err(e) => {
            return Region::Unknown {
                reason: UnknownReason::CertificateRejected(e.to_string()),
            }
        }
    };
    match verdict {
        Verdict::Unstable { certificate } => Region::Empty {
            certificate: certificate.direction,
        },
        _ => Region::Unknown {
            reason: UnknownReason::CertificateRejected(
                "the support LP found no stable CoM, but the CoM as given was not shown unstable"
                    .into(),
            ),
        },
    }
}

/// The polygon with its evidence re-checked: witnesses at the vertices, a
/// certificate just beyond each edge.
fn evidence(pr: &Projection, pts: Vec<([f64; 2], Vec<[f64; 3]>)>, lps: usize) -> Region {
    let unknown = |why: String| Region::Unknown {
        reason: UnknownReason::WitnessRejected(why),
    };
    let mut vertices = Vec::with_capacity(pts.len());
    for (p, f) in &pts {
        let r = match pr.reaction(*p) {
            Ok(r) => r,
            Err(e) => return unknown(e.to_string()),
        };
        if let Err(why) = check_witness(pr.problem, &r, f) {
            return unknown(format!("at vertex {:?}: {why}", pr.com(*p)));
        }
        vertices.push(RegionVertex {
            com: pr.com(*p),
            forces: f.clone(),
        });
    }
    let n = pts.len();
    let sides = match n {
        1 => 0,
        2 => 2,
        _ => n,
    };
    let mut edges = Vec::with_capacity(sides);
    for i in 0..sides {
        let (a, b) = (pts[i].0, pts[(i + 1) % n].0);
        let normal = outward(a, b);
        let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let q = [mid[0] + BEYOND * normal[0], mid[1] + BEYOND * normal[1]];
        let r = match pr.reaction(q) {
            Ok(r) => r,
            Err(e) => return unknown(e.to_string()),
        };
        let Verdict::Unstable { certificate } = potential_stability_fast(pr.problem, &r) else {
            return Region::Unknown {
                reason: UnknownReason::CertificateRejected(format!(
                    "the CoM {:?} just beyond an edge was not shown unstable",
                    pr.com(q)
                )),
            };
        };
        if let Err(why) = check_certificate(pr.problem, &r, certificate.direction) {
            return Region::Unknown {
                reason: UnknownReason::CertificateRejected(why),
            };
        }
        edges.push(RegionEdge {
            normal,
            beyond: pr.com(q),
            certificate: certificate.direction,
        });
    }
    Region::Polygon {
        region: EquilibriumRegion {
            axes: pr.axes,
            vertices,
            edges,
            lps,
        },
    }
}

fn close(p: [f64; 2], q: [f64; 2]) -> bool {
    (p[0] - q[0]).abs() <= SAME_POINT && (p[1] - q[1]).abs() <= SAME_POINT
}

fn angle(p: [f64; 2], c: [f64; 2]) -> f64 {
    (p[1] - c[1]).atan2(p[0] - c[0])
}

fn dot2(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// The outward unit normal of the counter-clockwise edge a → b.
fn outward(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let n = dx.hypot(dy);
    [dy / n, -dx / n]
}

/// Most grid points of a [`percentage_map`] per axis.
pub const MAX_MAP_SIDE: usize = 1000;

/// PS over a grid of CoM positions (thesis eq. 4.23 at each): the region's
/// bounding box in the plane across gravity, `side` × `side` points.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PercentageMap {
    /// The plane's axes u, v, as the region's.
    pub axes: [[f64; 3]; 2],
    /// The CoM at grid point (0, 0), m.
    pub origin: [f64; 3],
    /// The grid's spacing along u and v, m.
    pub step: [f64; 2],
    /// Points per axis.
    pub side: usize,
    /// PS in % at point (i, j) (CoM at origin + i·step_u·u + j·step_v·v),
    /// row j after row j − 1; `null` where it is unknown or undefined. A
    /// Monte Carlo point's value is its estimate.
    pub values: Vec<Option<f64>>,
    /// PS's interval at each point, in %, in the order of `values`: [PS,
    /// PS] where it is exact, the cone's certified interval, the 95 %
    /// Wilson interval of a Monte Carlo estimate; `null` where PS is
    /// unknown or undefined, or the grid method gave it (no interval).
    pub intervals: Vec<Option<[f64; 2]>>,
    /// The methods that computed the points, each with how many points it
    /// computed (unknown points included), in the order first met.
    pub methods: Vec<MapMethod>,
}

/// One method of a [`PercentageMap`] and how many of its points it gave.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct MapMethod {
    /// `exact`, `exact_bracket`, `grid` or `monte_carlo`.
    pub method: crate::stability::PercentageMethod,
    /// Grid points it computed.
    pub points: usize,
}

/// PS at every point of a `side` × `side` grid over `region`'s bounding box
/// (outside the region PS is 0: S is empty), computed as
/// [`percentage_stability`](crate::stability::percentage_stability) computes
/// it with `options` (the default: exact for n_z ≤ 7, Monte Carlo with its
/// 95 % interval beyond; every point with the same seed), each point with
/// its interval and the map with the methods used. Errors name `side` (2 … [`MAX_MAP_SIDE`]) and those of
/// percentage stability (contacts not on one plane, n_c < 4).
pub fn percentage_map(
    problem: &ContactProblem,
    loads: &Loads,
    region: &EquilibriumRegion,
    side: usize,
    options: &crate::stability::PercentageOptions,
) -> Result<PercentageMap> {
    if !(2..=MAX_MAP_SIDE).contains(&side) {
        return Err(Error::invalid(
            "side",
            format!("a map needs 2 to {MAX_MAP_SIDE} points per axis, got {side}"),
        ));
    }
    let c0 = loads.center_of_mass;
    let (lo, hi) = region.bounds(c0);
    let step = [
        (hi[0] - lo[0]) / (side - 1) as f64,
        (hi[1] - lo[1]) / (side - 1) as f64,
    ];
    let at = |i: usize, j: usize| {
        let q = [lo[0] + i as f64 * step[0], lo[1] + j as f64 * step[1]];
        plane_point(&region.axes, c0, q)
    };
    let mut values = Vec::with_capacity(side * side);
    let mut intervals = Vec::with_capacity(side * side);
    let mut methods: Vec<MapMethod> = Vec::new();
    for j in 0..side {
        for i in 0..side {
            let r = reaction_with_com(problem, loads, at(i, j))?;
            let ps = crate::stability::percentage_stability(problem, &r, options)?;
            let value = ps.unknown.is_none().then_some(ps.value).flatten();
            values.push(value);
            intervals.push(value.and(ps.interval));
            let method = ps.method();
            match methods.iter_mut().find(|m| m.method == method) {
                Some(m) => m.points += 1,
                None => methods.push(MapMethod { method, points: 1 }),
            }
        }
    }
    Ok(PercentageMap {
        axes: region.axes,
        origin: at(0, 0),
        step,
        side,
        values,
        intervals,
        methods,
    })
}
