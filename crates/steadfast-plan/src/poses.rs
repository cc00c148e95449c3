//! Configurations off the lattice (thesis §3.4: "the links do not have to
//! complete 90-degree motions"): every cube and link joint at a world
//! position, in units of d with the lattice's convention (a cell's point
//! p has its centre at (p + ½)·d, z = 0 rests on the ground), so that a
//! lattice [`Configuration`] is one of them. Cubes stay level, with their
//! faces along the world axes: the moves that leave the lattice are
//! compensated tilts ([`crate::tilt`]) and swings of a link alone, which
//! carry cubes without turning them.
//!
//! The attach condition is geometry: an end is attached to the cube whose
//! centre lies one cell from its joint along its connector direction (the
//! faceplate on the face centre, §3.3), within [`POSE_TOLERANCE`]; a free
//! end attaches only to a face no other end holds.

use serde::{Deserialize, Serialize};
use steadfast::contact::Contact;
use steadfast::icubes::{convex_hull, Body, CUBE_EDGE};

use crate::constraints::{fcross, fdot, section_axes_of};
use crate::lattice::{Configuration, Terrain};

/// A point or direction in units of d.
pub type Point = [f64; 3];

/// How far two points may lie apart and still be one, in units of d (the
/// attach condition's centring and alignment; positions are sums of a few
/// exact turns, so their rounding error is far below it).
pub const POSE_TOLERANCE: f64 = 1e-6;

/// One link off the lattice: J1, J2, J3 and the two connector directions,
/// as [`crate::lattice::Link`] with world positions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct PoseLink {
    /// J1, J2, J3.
    pub joints: [Point; 3],
    /// The unit directions from J1 and J3 to their faceplates.
    pub normals: [Point; 2],
    /// Whether end a and end b are attached.
    pub attached: [bool; 2],
}

/// A configuration off the lattice: cube centres (less ½ in each
/// coordinate, as lattice cells) and links.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct PoseConfiguration {
    /// The cubes, level.
    pub cubes: Vec<Point>,
    /// The links.
    pub links: Vec<PoseLink>,
}

/// A relabelling-free key: positions rounded to 10⁻⁴ d.
pub type PoseKey = (Vec<[i64; 3]>, Vec<([[i64; 3]; 5], [bool; 2])>);

pub(crate) fn padd(a: Point, b: Point) -> Point {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn psub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn same(a: Point, b: Point) -> bool {
    let d = psub(a, b);
    fdot(d, d).sqrt() < POSE_TOLERANCE
}

/// True when `x` is a whole number of cells (within the tolerance).
pub(crate) fn whole(x: f64) -> bool {
    (x - x.round()).abs() < POSE_TOLERANCE
}

/// A point in metres, as [`crate::constraints::world`].
pub(crate) fn metres(p: Point) -> [f64; 3] {
    p.map(|v| (v + 0.5) * CUBE_EDGE)
}

fn rounded(v: Point) -> [i64; 3] {
    v.map(|x| (x * 1e4).round() as i64)
}

impl From<&Configuration> for PoseConfiguration {
    fn from(c: &Configuration) -> Self {
        let f = |v: [i32; 3]| v.map(f64::from);
        Self {
            cubes: c.cubes.iter().map(|&q| f(q)).collect(),
            links: c
                .links
                .iter()
                .map(|k| PoseLink {
                    joints: [f(k.a), f(k.j2), f(k.b)],
                    normals: [f(k.na), f(k.nb)],
                    attached: k.attached,
                })
                .collect(),
        }
    }
}

impl PoseConfiguration {
    /// Cubes, then two sections per link.
    pub fn n_parts(&self) -> usize {
        self.cubes.len() + 2 * self.links.len()
    }

    /// The cube whose centre is at `p`.
    pub fn cube_at(&self, p: Point) -> Option<usize> {
        self.cubes.iter().position(|&q| same(q, p))
    }

    /// The cube end `e` of link `l` faces (attached or not).
    pub fn facing(&self, l: usize, e: usize) -> Option<usize> {
        let k = &self.links[l];
        self.cube_at(padd(k.joints[2 * e], k.normals[e]))
    }

    /// Cubes sorted, each link named from its smaller end.
    pub fn key(&self) -> PoseKey {
        let mut cubes: Vec<_> = self.cubes.iter().map(|&c| rounded(c)).collect();
        cubes.sort_unstable();
        let mut links: Vec<_> = self
            .links
            .iter()
            .map(|k| {
                let [a, j, b] = k.joints.map(rounded);
                let [na, nb] = k.normals.map(rounded);
                let f = ([a, j, b, na, nb], k.attached);
                let r = ([b, j, a, nb, na], [k.attached[1], k.attached[0]]);
                f.min(r)
            })
            .collect();
        links.sort_unstable();
        (cubes, links)
    }

    /// Edges of the connection graph (part, part, link, joint 0/1/2).
    fn edges(&self) -> Vec<(usize, usize, usize, usize)> {
        let nc = self.cubes.len();
        let mut out = Vec::with_capacity(3 * self.links.len());
        for (l, k) in self.links.iter().enumerate() {
            out.push((nc + 2 * l, nc + 2 * l + 1, l, 1));
            for e in 0..2 {
                if k.attached[e] {
                    if let Some(i) = self.facing(l, e) {
                        out.push((nc + 2 * l + e, i, l, 2 * e));
                    }
                }
            }
        }
        out
    }

    /// Parts reachable from `from` without crossing joint `cut`.
    fn reach(&self, from: usize, cut: Option<(usize, usize)>) -> Vec<bool> {
        let n = self.n_parts();
        let mut adj = vec![Vec::new(); n];
        for (p, q, l, j) in self.edges() {
            if cut != Some((l, j)) {
                adj[p].push(q);
                adj[q].push(p);
            }
        }
        let mut seen = vec![false; n];
        let mut stack = vec![from];
        seen[from] = true;
        while let Some(u) = stack.pop() {
            for &v in &adj[u] {
                if !seen[v] {
                    seen[v] = true;
                    stack.push(v);
                }
            }
        }
        seen
    }

    /// One connected graph (§3).
    pub fn connected(&self) -> bool {
        self.n_parts() == 0 || self.reach(0, None).iter().all(|&b| b)
    }

    /// The two sides of joint `j` (0 = J1, 1 = J2, 2 = J3) of link `l`:
    /// for an end joint [the end cube's side, the link's side], for J2
    /// [section 1's side, section 2's]; `None` for a free end or a loop.
    pub fn split(&self, l: usize, j: usize) -> Option<[Vec<bool>; 2]> {
        let nc = self.cubes.len();
        let (p, q) = match j {
            1 => (nc + 2 * l, nc + 2 * l + 1),
            _ => {
                let e = j / 2;
                if !self.links[l].attached[e] {
                    return None;
                }
                (self.facing(l, e)?, nc + 2 * l + e)
            }
        };
        let side_p = self.reach(p, Some((l, j)));
        if side_p[q] {
            return None;
        }
        let side_q = side_p.iter().map(|b| !b).collect();
        Some([side_p, side_q])
    }

    /// J2's angle in quarter turns (−1, 0, 1, 2), as
    /// [`crate::lattice::Link::bend`].
    pub fn bend(&self, l: usize) -> Option<i32> {
        let k = &self.links[l];
        let s1 = psub(k.joints[1], k.joints[0]);
        let s2 = psub(k.joints[2], k.joints[1]);
        let h = fcross(k.normals[0], s1);
        (-1..=2).find(|&q| {
            let a = f64::from(q) * std::f64::consts::FRAC_PI_2;
            same(crate::constraints::rotate_vec(s1, h, a), s2)
                && same(
                    crate::constraints::rotate_vec(k.normals[0], h, a),
                    k.normals[1],
                )
        })
    }

    /// The support level cube `i` rests on (0 the ground, the step's
    /// height on the step top), if it rests.
    pub fn rests_on(&self, i: usize, terrain: &Terrain) -> Option<f64> {
        let q = self.cubes[i];
        if whole(q[2]) && q[2].round() == 0.0 {
            return Some(0.0);
        }
        let s = terrain.step?;
        let top = f64::from(s.height);
        (whole(q[2]) && q[2].round() == top && q[0] + 1.0 > f64::from(s.x) + POSE_TOLERANCE)
            .then_some(top)
    }

    /// True when cube `i`'s bottom lies on the step top, whole.
    pub fn on_step_top(&self, i: usize, terrain: &Terrain) -> bool {
        let q = self.cubes[i];
        terrain.step.is_some_and(|s| {
            whole(q[2])
                && q[2].round() == f64::from(s.height)
                && q[0] >= f64::from(s.x) - POSE_TOLERANCE
        })
    }

    /// How many cubes rest with their bottoms on the step top, whole.
    pub fn cubes_on_step_top(&self, terrain: &Terrain) -> usize {
        (0..self.cubes.len())
            .filter(|&i| self.on_step_top(i, terrain))
            .count()
    }

    /// The world bodies (cubes, then two sub-links per link), as
    /// [`crate::certify::configuration_bodies`].
    pub fn bodies(&self) -> Vec<Body> {
        let cubes = self.cubes.iter().map(|&q| Body::cube(metres(q)));
        let sections = self.links.iter().flat_map(|k| {
            [(0, 1, 0), (1, 2, 1)].map(|(p, r, n)| {
                let (wp, wr) = (metres(k.joints[p]), metres(k.joints[r]));
                let ax = section_axes_of(psub(k.joints[r], k.joints[p]), k.normals[n]);
                let rows = std::array::from_fn(|i| std::array::from_fn(|j| ax[j][i]));
                Body::sub_link(std::array::from_fn(|i| (wp[i] + wr[i]) / 2.0), rows)
            })
        });
        cubes.chain(sections).collect()
    }

    /// The §5.6 contacts of the cubes not in `moving`: per support level,
    /// the hull of the bottom corners resting there, clipped to the step
    /// top on the step.
    pub fn passive_contacts(&self, terrain: &Terrain, moving: &[bool]) -> Vec<Contact> {
        let d = CUBE_EDGE;
        let mut levels: Vec<(f64, Vec<[f64; 2]>)> = Vec::new();
        for (i, _) in moving
            .iter()
            .enumerate()
            .take(self.cubes.len())
            .filter(|(_, &m)| !m)
        {
            let Some(z) = self.rests_on(i, terrain) else {
                continue;
            };
            let q = self.cubes[i];
            let mut x0 = q[0];
            if z > 0.0 {
                x0 = x0.max(terrain.step.map_or(x0, |s| f64::from(s.x)));
            }
            let corners = [
                [x0, q[1]],
                [q[0] + 1.0, q[1]],
                [q[0] + 1.0, q[1] + 1.0],
                [x0, q[1] + 1.0],
            ]
            .map(|[x, y]| [x * d, y * d]);
            match levels.iter_mut().find(|(l, _)| *l == z) {
                Some((_, c)) => c.extend(corners),
                None => levels.push((z, corners.to_vec())),
            }
        }
        levels.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut out = Vec::new();
        for (z, corners) in levels {
            let hull = convex_hull(&corners).unwrap_or(corners);
            out.extend(
                hull.into_iter()
                    .map(|[x, y]| Contact::ground([x, y, z * d])),
            );
        }
        out
    }
}
