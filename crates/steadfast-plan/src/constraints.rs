//! The constraints of a configuration and of a move (issue: "no collision
//! with other modules or with the ground; the assembly stays connected, as
//! Ünsal and Khosla require", thesis §3 p. 17): lattice occupancy, the
//! connection graph, and a swept-volume collision check of a rotation at
//! sampled angles.

use std::collections::HashSet;

use steadfast::error::{Error, Result};
use steadfast::icubes::{CUBE_EDGE, SUB_LINK_DIMS};

use crate::lattice::{Cell, Configuration, Terrain};

/// Width of a link section in its layer: the sub-link's d_l2 (§5.1.2).
pub const LINK_WIDTH: f64 = SUB_LINK_DIMS[1];

/// A node of the connection graph: a cube, or one sub-link (section) of a
/// link (section 0 spans J1–J2, section 1 spans J2–J3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    /// Cube `i`.
    Cube(usize),
    /// Link `l`, section `s` (0 or 1).
    Section(usize, usize),
}

/// The joints of a link (§3.1): J1 at end a, J2 in the middle, J3 at end b.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum Joint {
    /// The end joint at end a.
    J1,
    /// The middle joint.
    J2,
    /// The end joint at end b.
    J3,
}

impl Joint {
    /// "J1", "J2" or "J3".
    pub fn label(&self) -> &'static str {
        match self {
            Joint::J1 => "J1",
            Joint::J2 => "J2",
            Joint::J3 => "J3",
        }
    }
}

/// The edges of the connection graph, each through one joint: (part, part,
/// link, joint). A free end has no edge.
fn edges(c: &Configuration) -> Vec<(Part, Part, usize, Joint)> {
    let mut out = Vec::with_capacity(3 * c.links.len());
    for (l, k) in c.links.iter().enumerate() {
        out.push((Part::Section(l, 0), Part::Section(l, 1), l, Joint::J2));
        for (e, (p, j)) in [(k.faces()[0], Joint::J1), (k.faces()[1], Joint::J3)]
            .into_iter()
            .enumerate()
        {
            if k.attached[e] {
                if let Some(i) = c.cube_at(p) {
                    out.push((Part::Section(l, e), Part::Cube(i), l, j));
                }
            }
        }
    }
    out
}

fn index(c: &Configuration, p: Part) -> usize {
    match p {
        Part::Cube(i) => i,
        Part::Section(l, s) => c.cubes.len() + 2 * l + s,
    }
}

/// The parts reachable from `from` without crossing the joint `cut`
/// (link, joint), as a membership vector over cubes then sections.
fn reach(c: &Configuration, from: Part, cut: Option<(usize, Joint)>) -> Vec<bool> {
    let n = c.cubes.len() + 2 * c.links.len();
    let es = edges(c);
    let mut adj = vec![Vec::new(); n];
    for (p, q, l, j) in es {
        if cut == Some((l, j)) {
            continue;
        }
        let (ip, iq) = (index(c, p), index(c, q));
        adj[ip].push(iq);
        adj[iq].push(ip);
    }
    let mut seen = vec![false; n];
    let mut stack = vec![index(c, from)];
    seen[index(c, from)] = true;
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

/// True when every cube and link is in one connected graph (§3: "all
/// elements form a single connected (pseudo-) graph").
pub fn connected(c: &Configuration) -> bool {
    if c.cubes.is_empty() && c.links.is_empty() {
        return true;
    }
    let start = if c.cubes.is_empty() {
        Part::Section(0, 0)
    } else {
        Part::Cube(0)
    };
    reach(c, start, None).iter().all(|&b| b)
}

/// The two sides of a joint: which parts move when the joint turns with
/// the side of `link`'s section (`outer` = the side away from the joint's
/// cube for J1/J3, the b side for J2). `None` when the joint connects
/// nothing (a free end) or the two sides are joined elsewhere (a closed
/// loop, which a single joint cannot move).
pub fn split(c: &Configuration, link: usize, joint: Joint) -> Option<[Vec<bool>; 2]> {
    let k = &c.links[link];
    let (p, q) = match joint {
        Joint::J2 => (Part::Section(link, 0), Part::Section(link, 1)),
        Joint::J1 => {
            if !k.attached[0] {
                return None;
            }
            (Part::Cube(c.cube_at(k.faces()[0])?), Part::Section(link, 0))
        }
        Joint::J3 => {
            if !k.attached[1] {
                return None;
            }
            (Part::Cube(c.cube_at(k.faces()[1])?), Part::Section(link, 1))
        }
    };
    let side_p = reach(c, p, Some((link, joint)));
    if side_p[index(c, q)] {
        return None;
    }
    let side_q: Vec<bool> = side_p.iter().map(|b| !b).collect();
    Some([side_p, side_q])
}

/// Membership of cube `i` in a side vector.
pub fn has_cube(side: &[bool], i: usize) -> bool {
    side[i]
}

/// Membership of link `l`'s section `s` in a side vector.
pub fn has_section(c: &Configuration, side: &[bool], l: usize, s: usize) -> bool {
    side[c.cubes.len() + 2 * l + s]
}

/// Lattice validity: cubes in distinct free cells; every link joint on a
/// free cell that no cube and no other link uses (a link's own J1 and J3
/// share a cell when J2 is folded to 180°); attached ends facing a cube;
/// link geometry of §3.1. `field` names the configuration.
pub fn check_lattice(c: &Configuration, terrain: &Terrain, field: &str) -> Result<()> {
    let mut cells = HashSet::with_capacity(c.cubes.len());
    for (i, &q) in c.cubes.iter().enumerate() {
        if terrain.solid(q) {
            return Err(Error::invalid(
                format!("{field}.cubes[{i}]"),
                "lies in the ground or the step",
            ));
        }
        if !cells.insert(q) {
            return Err(Error::invalid(
                format!("{field}.cubes[{i}]"),
                "two cubes in one cell",
            ));
        }
    }
    let mut used: HashSet<Cell> = HashSet::with_capacity(3 * c.links.len());
    for (l, k) in c.links.iter().enumerate() {
        let f = format!("{field}.links[{l}]");
        k.validate(&f)?;
        let mut own: Vec<Cell> = k.points().to_vec();
        own.sort_unstable();
        own.dedup();
        for p in own {
            if terrain.solid(p) {
                return Err(Error::invalid(&f, "a joint lies in the ground or the step"));
            }
            if cells.contains(&p) {
                return Err(Error::invalid(&f, "a joint lies in a cube's cell"));
            }
            if !used.insert(p) {
                return Err(Error::invalid(
                    &f,
                    "a joint shares a cell with another link",
                ));
            }
        }
        for (e, p) in k.faces().into_iter().enumerate() {
            if k.attached[e] && !cells.contains(&p) {
                return Err(Error::invalid(
                    format!("{f}.attached[{e}]"),
                    "the end is attached but no cube faces its connector",
                ));
            }
        }
    }
    Ok(())
}

/// True when [`check_lattice`] passes (no message built on failure).
pub fn lattice_ok(c: &Configuration, terrain: &Terrain) -> bool {
    let mut cells = HashSet::with_capacity(c.cubes.len() + 3 * c.links.len());
    for &q in &c.cubes {
        if terrain.solid(q) || !cells.insert(q) {
            return false;
        }
    }
    for k in &c.links {
        if k.bend().is_none() {
            return false;
        }
        for (i, p) in k.points().into_iter().enumerate() {
            if i == 2 && p == k.a {
                continue;
            }
            if terrain.solid(p) || !cells.insert(p) {
                return false;
            }
        }
    }
    c.links.iter().all(|k| {
        k.faces()
            .into_iter()
            .enumerate()
            .all(|(e, p)| !k.attached[e] || c.cube_at(p).is_some())
    })
}

/// An oriented box: centre, half-extents along its own axes, the axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Obb {
    pub(crate) c: [f64; 3],
    pub(crate) h: [f64; 3],
    pub(crate) u: [[f64; 3]; 3],
}

pub(crate) fn fdot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn fcross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Obb {
    pub(crate) fn radius(&self, n: [f64; 3]) -> f64 {
        (0..3).map(|i| self.h[i] * fdot(self.u[i], n).abs()).sum()
    }

    pub(crate) fn bound(&self) -> f64 {
        (self.h[0] * self.h[0] + self.h[1] * self.h[1] + self.h[2] * self.h[2]).sqrt()
    }

    pub(crate) fn lowest(&self) -> f64 {
        self.c[2] - self.radius([0.0, 0.0, 1.0])
    }

    pub(crate) fn turned(&self, o: [f64; 3], u: [f64; 3], q: f64) -> Self {
        let r = |v: [f64; 3]| rotate_vec(v, u, q);
        let rel = [self.c[0] - o[0], self.c[1] - o[1], self.c[2] - o[2]];
        let rc = r(rel);
        Self {
            c: [o[0] + rc[0], o[1] + rc[1], o[2] + rc[2]],
            h: self.h,
            u: [r(self.u[0]), r(self.u[1]), r(self.u[2])],
        }
    }
}

/// Rodrigues' rotation of `v` by `q` rad about the unit axis `u`.
pub(crate) fn rotate_vec(v: [f64; 3], u: [f64; 3], q: f64) -> [f64; 3] {
    let (s, co) = q.sin_cos();
    let k = fdot(u, v) * (1.0 - co);
    let x = fcross(u, v);
    std::array::from_fn(|i| v[i] * co + x[i] * s + u[i] * k)
}

/// Separating-axis test (15 axes): true when the interiors overlap by
/// more than `tol`.
pub(crate) fn overlap(p: &Obb, q: &Obb, tol: f64) -> bool {
    let d = [q.c[0] - p.c[0], q.c[1] - p.c[1], q.c[2] - p.c[2]];
    if fdot(d, d).sqrt() >= p.bound() + q.bound() {
        return false;
    }
    let separates = |n: [f64; 3]| fdot(d, n).abs() >= p.radius(n) + q.radius(n) - tol;
    if p.u.into_iter().chain(q.u).any(separates) {
        return false;
    }
    for a in p.u {
        for b in q.u {
            let n = fcross(a, b);
            let l = fdot(n, n).sqrt();
            if l > 1e-9 && separates([n[0] / l, n[1] / l, n[2] / l]) {
                return false;
            }
        }
    }
    true
}

/// The world position of lattice point `p` (its cell centre), m.
pub(crate) fn world(p: Cell) -> [f64; 3] {
    p.map(|v| (v as f64 + 0.5) * CUBE_EDGE)
}

/// A unit lattice direction as floats.
pub(crate) fn unit(v: Cell) -> [f64; 3] {
    v.map(f64::from)
}

fn cube_box(q: Cell) -> Obb {
    let h = CUBE_EDGE / 2.0;
    Obb {
        c: world(q),
        h: [h; 3],
        u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The sub-link from lattice point `p` to `r` whose connector side is `n`:
/// axis 1 along the section, axis 3 along n (the thin d_l3 normal to the
/// faceplate), axis 2 = axis 3 × axis 1 (Fig. 5.2, §5.1.2).
pub(crate) fn section_axes(p: Cell, r: Cell, n: Cell) -> [[f64; 3]; 3] {
    section_axes_of(unit(crate::lattice::sub(r, p)), unit(n))
}

/// [`section_axes`] of a section along `s` (any length) with connector
/// side `n`, at any pose.
pub(crate) fn section_axes_of(s: [f64; 3], n: [f64; 3]) -> [[f64; 3]; 3] {
    let l = fdot(s, s).sqrt();
    let s = s.map(|v| v / l);
    [s, fcross(n, s), n]
}

fn section_box(p: Cell, r: Cell, n: Cell) -> Obb {
    let (wp, wr) = (world(p), world(r));
    Obb {
        c: std::array::from_fn(|i| (wp[i] + wr[i]) / 2.0),
        h: SUB_LINK_DIMS.map(|v| v / 2.0),
        u: section_axes(p, r, n),
    }
}

pub(crate) fn terrain_boxes(terrain: &Terrain) -> Vec<Obb> {
    let d = CUBE_EDGE;
    let far = 1.0e3 * d;
    let mut out = Vec::new();
    if let Some(s) = terrain.step {
        out.push(Obb {
            c: [s.x as f64 * d + far, 0.0, s.height as f64 * d / 2.0],
            h: [far, far, s.height as f64 * d / 2.0],
            u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        });
    }
    out
}

/// The sections of link `l`: (section index, J, J, connector side).
fn sections(k: &crate::lattice::Link) -> [(usize, Cell, Cell, Cell); 2] {
    [(0, k.a, k.j2, k.na), (1, k.j2, k.b, k.nb)]
}

/// The swept-volume check of a rotation by `q_total` rad about the axis
/// along `axis` through lattice point `centre` of the parts in `moving`:
/// [`sweep_clear_together`] with one turning group.
pub fn sweep_clear(
    c: &Configuration,
    terrain: &Terrain,
    moving: &[bool],
    centre: Cell,
    axis: Cell,
    q_total: f64,
) -> bool {
    let group = TurningGroup {
        parts: moving,
        centre,
        axis,
        angle: q_total,
        parent: None,
    };
    sweep_clear_together(c, terrain, &[group])
}

/// Parts turning about one joint axis during a move.
#[derive(Clone, Copy, Debug)]
pub struct TurningGroup<'a> {
    /// The parts that turn with it (cubes, then sections), its nested
    /// groups' included.
    pub parts: &'a [bool],
    /// The axis' lattice point at the start of the move.
    pub centre: Cell,
    /// Its direction at the start.
    pub axis: Cell,
    /// The whole angle, rad.
    pub angle: f64,
    /// The group that carries this one's joint (its parts contain these),
    /// or `None` when the joint stands on the passive parts.
    pub parent: Option<usize>,
}

/// The swept-volume check of groups turning at once (a simultaneous move,
/// §3.4), each about its own joint axis, a nested group's axis carried by
/// its parent: every group runs the same normalised quintic, so at an
/// instant its angle is s·angle for all groups at once, and they are
/// sampled at the same s = k/n, n chosen so that no two moving points
/// approach each other by more than half a sub-link's thickness d_l3
/// between samples. A part turns with the smallest group holding it, then
/// with that group's parent, and so on. At each sample, every moving cube
/// and sub-link box must stay out of the static cubes, the static sub-links
/// of other links, the ground, the step, and the parts that turn with
/// another group. Touching a module is allowed; touching the ground or the
/// step only at the end (set-down): a part dragged along the terrain would
/// have contacts the analysis does not model. The connectors (inside the
/// joint cells) are not modelled. Returns false on a collision.
pub fn sweep_clear_together(c: &Configuration, terrain: &Terrain, groups: &[TurningGroup]) -> bool {
    let tol = 1e-6 * CUBE_EDGE;
    let nc = c.cubes.len();
    let size = |g: usize| groups[g].parts.iter().filter(|&&b| b).count();
    let innermost = |part: usize| {
        (0..groups.len())
            .filter(|&g| groups[g].parts[part])
            .min_by_key(|&g| size(g))
    };
    // Movers: (innermost group, link of a section, box); statics likewise.
    let mut movers: Vec<(usize, Option<usize>, Obb)> = Vec::new();
    let mut statics: Vec<(Option<usize>, Obb)> = Vec::new();
    let mut put = |part: usize, link: Option<usize>, b: Obb| match innermost(part) {
        Some(g) => movers.push((g, link, b)),
        None => statics.push((link, b)),
    };
    for (i, &q) in c.cubes.iter().enumerate() {
        put(i, None, cube_box(q));
    }
    for (l, k) in c.links.iter().enumerate() {
        for (s, p, r, n) in sections(k) {
            put(nc + 2 * l + s, Some(l), section_box(p, r, n));
        }
    }
    let frames: Vec<([f64; 3], [f64; 3], f64)> = groups
        .iter()
        .map(|g| (world(g.centre), unit(g.axis), g.angle))
        .collect();
    let chain = |g: usize| {
        let mut v = vec![g];
        while let Some(p) = groups[*v.last().unwrap()].parent {
            v.push(p);
        }
        v
    };
    // The arc each group's farthest part travels about its axis; two
    // moving points approach by at most the sum.
    let mut arc = vec![0.0_f64; groups.len()];
    for (g0, _, b) in &movers {
        for g in chain(*g0) {
            let (o, _, q) = frames[g];
            let rel = [b.c[0] - o[0], b.c[1] - o[1], b.c[2] - o[2]];
            arc[g] = arc[g].max((fdot(rel, rel).sqrt() + b.bound()) * q.abs());
        }
    }
    let terrain = terrain_boxes(terrain);
    statics.extend(terrain.iter().map(|b| (None, *b)));
    let n = ((arc.iter().sum::<f64>() / (SUB_LINK_DIMS[2] / 2.0)).ceil() as usize).max(4);
    let chains: Vec<Vec<usize>> = movers.iter().map(|m| chain(m.0)).collect();
    let mut near_statics = Vec::with_capacity(movers.len());
    for ((_, lm, b), ch) in movers.iter().zip(&chains) {
        let others = statics.iter().filter(|(ls, _)| !(lm.is_some() && lm == ls));
        if ch.len() > 1 {
            near_statics.push(others.map(|(_, s)| s).collect::<Vec<&Obb>>());
            continue;
        }
        // About one fixed axis the mover's centre stays on a circle about
        // its foot on the axis: only statics within reach can be hit.
        let (o, u, _) = frames[ch[0]];
        let rel = [b.c[0] - o[0], b.c[1] - o[1], b.c[2] - o[2]];
        let along = fdot(rel, u);
        let foot: [f64; 3] = std::array::from_fn(|i| o[i] + along * u[i]);
        let rho = {
            let v: [f64; 3] = std::array::from_fn(|i| b.c[i] - foot[i]);
            fdot(v, v).sqrt()
        };
        near_statics.push(
            others
                .map(|(_, s)| s)
                .filter(|s| {
                    let v: [f64; 3] = std::array::from_fn(|i| s.c[i] - foot[i]);
                    fdot(v, v).sqrt() < rho + b.bound() + s.bound()
                })
                .collect(),
        );
    }
    let mut now: Vec<Obb> = movers.iter().map(|m| m.2).collect();
    for k in 1..=n {
        let s = k as f64 / n as f64;
        for (m, ((_, _, b), ch)) in movers.iter().zip(&chains).enumerate() {
            // Innermost turn first, then each carrier's, all about their
            // axes at the start (the composition of the nested turns).
            now[m] = ch.iter().fold(*b, |x, &g| {
                let (o, u, q) = frames[g];
                x.turned(o, u, q * s)
            });
        }
        // Between lift-off and set-down a moving part must be clear of the
        // terrain, not sliding on it: the analysis has contacts on the
        // passive cubes only (§5.6).
        let slack = if k < n { -tol } else { tol };
        for (m, r) in now.iter().enumerate() {
            if r.lowest() < -slack || near_statics[m].iter().any(|s| overlap(r, s, tol)) {
                return false;
            }
            if k < n && terrain.iter().any(|s| overlap(r, s, -tol)) {
                return false;
            }
            let (g, lm, _) = movers[m];
            let hit = movers.iter().zip(&now).skip(m + 1).any(|((h, lh, _), o)| {
                *h != g && !(lm.is_some() && lm == *lh) && overlap(r, o, tol)
            });
            if hit {
                return false;
            }
        }
    }
    true
}
