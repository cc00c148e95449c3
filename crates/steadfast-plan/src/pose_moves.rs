//! The moves off the lattice ([`PoseConfiguration`]) and their geometric
//! check (thesis §3.4: partial turns, several joints at once, a link on a
//! pivot cube held in the air).
//!
//! - **Turn**: one joint by ±90° or 180°, as on the lattice, about its axis
//!   wherever it now stands; only axes along a world axis (a tilted link's
//!   J2 would tilt the cubes it carries).
//! - **Tilt**: a straight link's end joints turn by β and −β at once, β a
//!   multiple of 30°: the far side is carried level along a circle of
//!   radius 2d ([`crate::tilt`]). 30° sets a cube one cell up or down
//!   and √3 d along; multiples of 90° are lattice translations.
//! - **Swing**: a straight link with one end free turns about its attached
//!   end's joint by a multiple of 30° (its far connector carried level by
//!   J3) and attaches where its free end then meets a free cube face:
//!   how a link reaches a cube off its own lattice.
//! - **Attach**, **detach**, keeping one connected graph (§3.4).
//!
//! Every cube must end with whole y and z (each at a support level or a
//! whole number of cells above one; x takes the tilts' √3 d), and the
//! moving parts, swept, hit nothing ([`sweep`], the check of
//! [`crate::constraints::sweep_clear_together`] on world poses). The
//! search also asks the quasi-static condition at every sweep sample (the
//! mass centre over the passive cubes' support, by
//! [`QUASI_STATIC_MARGIN`]) before the dynamics certify a move.

use serde::Serialize;
use steadfast::icubes::{CUBE_EDGE, CUBE_MASS, SUB_LINK_DIMS, SUB_LINK_MASS};

use crate::constraints::{
    fcross, fdot, overlap, rotate_vec, section_axes_of, terrain_boxes, Joint, Obb,
};
use crate::lattice::Terrain;
use crate::poses::{metres, padd, psub, same, whole, Point, PoseConfiguration};

/// The margin, in units of d, by which the mass centre must lie inside
/// the passive support at every sweep sample for the search to try a move:
/// a pruning rule of the search, not part of any verdict (the motion
/// analysis decides executability).
pub const QUASI_STATIC_MARGIN: f64 = 0.05;

/// The angles a tilt tries, degrees.
const TILT_ANGLES: [i32; 11] = [30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180];

/// The angles a swing tries, degrees (±90° and 180° are lattice turns).
const SWING_ANGLES: [i32; 8] = [30, -30, 60, -60, 120, -120, 150, -150];

/// A move off the lattice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PoseMove {
    /// One joint turns; `side` 0 moves the end cube's side of J1/J3 (J2:
    /// section 1's), 1 the other.
    Turn {
        /// The link.
        link: usize,
        /// The joint.
        joint: Joint,
        /// Which side moves.
        side: usize,
        /// The angle, degrees, right-handed about the joint's axis.
        degrees: i32,
    },
    /// A compensated tilt: the `pivot` end's joint by `degrees`, the far
    /// end's by the opposite.
    Tilt {
        /// The link.
        link: usize,
        /// 0 (J1) or 1 (J3).
        pivot: usize,
        /// β, degrees.
        degrees: i32,
    },
    /// A free link's swing about end `pivot`'s joint, then its other end
    /// attaches.
    Swing {
        /// The link.
        link: usize,
        /// The attached end, 0 or 1.
        pivot: usize,
        /// The angle, degrees.
        degrees: i32,
    },
    /// An end attaches to the face it meets.
    Attach {
        /// The link.
        link: usize,
        /// 0 (end a) or 1 (end b).
        end: usize,
    },
    /// An end detaches.
    Detach {
        /// The link.
        link: usize,
        /// 0 (end a) or 1 (end b).
        end: usize,
    },
}

impl PoseMove {
    /// True for a move that turns joints (not an attach or a detach).
    pub fn is_motion(&self) -> bool {
        !matches!(self, PoseMove::Attach { .. } | PoseMove::Detach { .. })
    }
}

/// One turning group of a move: its axis at the start (a point in units
/// of d, a unit direction), its angle, the parts it carries (nested
/// groups' included) and the group that carries its axis.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseGroup {
    /// A point of the axis.
    pub centre: Point,
    /// Its direction.
    pub axis: Point,
    /// Rad.
    pub angle: f64,
    /// Parts (cubes, then sections) turning with it.
    pub moving: Vec<bool>,
    /// Its carrier.
    pub parent: Option<usize>,
    /// Its joint: (link, joint).
    pub joint: (usize, Joint),
}

fn joint_of(j: usize) -> Joint {
    [Joint::J1, Joint::J2, Joint::J3][j]
}

fn on_axis(u: Point) -> bool {
    u.iter().all(|&x| whole(x))
}

/// The turning groups of move `m` from `c` (empty for attach and detach),
/// or `None` when it is no move of `c`.
pub fn groups(c: &PoseConfiguration, m: &PoseMove) -> Option<Vec<PoseGroup>> {
    let rad = |d: i32| f64::from(d).to_radians();
    match *m {
        PoseMove::Turn {
            link,
            joint,
            side,
            degrees,
        } => {
            let j = joint as usize;
            let k = c.links.get(link)?;
            let sides = c.split(link, j)?;
            let (centre, axis) = match joint {
                Joint::J1 => (k.joints[0], k.normals[0]),
                Joint::J3 => (k.joints[2], k.normals[1]),
                Joint::J2 => {
                    let h = fcross(k.normals[0], psub(k.joints[1], k.joints[0]));
                    (k.joints[1], h)
                }
            };
            on_axis(axis).then(|| {
                vec![PoseGroup {
                    centre,
                    axis,
                    angle: rad(degrees),
                    moving: sides[side.min(1)].clone(),
                    parent: None,
                    joint: (link, joint),
                }]
            })
        }
        PoseMove::Tilt {
            link,
            pivot,
            degrees,
        } => {
            let k = c.links.get(link)?;
            if c.bend(link) != Some(0) || !k.attached[0] || !k.attached[1] || pivot > 1 {
                return None;
            }
            let (s1, s3) = (c.split(link, 0)?, c.split(link, 2)?);
            let (pj, fj, turning, far) = if pivot == 0 {
                (0, 2, &s1[1], &s3[0])
            } else {
                (2, 0, &s3[1], &s1[0])
            };
            if !far.iter().zip(turning).all(|(&f, &t)| !f || t) {
                return None;
            }
            let u = k.normals[pivot];
            Some(vec![
                PoseGroup {
                    centre: k.joints[pj],
                    axis: u,
                    angle: rad(degrees),
                    moving: turning.clone(),
                    parent: None,
                    joint: (link, joint_of(pj)),
                },
                PoseGroup {
                    centre: k.joints[fj],
                    axis: u,
                    angle: -rad(degrees),
                    moving: far.clone(),
                    parent: Some(0),
                    joint: (link, joint_of(fj)),
                },
            ])
        }
        PoseMove::Swing {
            link,
            pivot,
            degrees,
        } => {
            let k = c.links.get(link)?;
            if c.bend(link) != Some(0) || pivot > 1 || !k.attached[pivot] || k.attached[1 - pivot] {
                return None;
            }
            let sides = c.split(link, 2 * pivot)?;
            Some(vec![PoseGroup {
                centre: k.joints[2 * pivot],
                axis: k.normals[pivot],
                angle: rad(degrees),
                moving: sides[1].clone(),
                parent: None,
                joint: (link, joint_of(2 * pivot)),
            }])
        }
        PoseMove::Attach { .. } | PoseMove::Detach { .. } => Some(Vec::new()),
    }
}

fn fold(groups: &[PoseGroup], g: usize, s: f64, p: Point, point: bool) -> Point {
    let mut chain = vec![g];
    let mut at = g;
    while let Some(q) = groups[at].parent {
        chain.push(q);
        at = q;
    }
    chain.iter().fold(p, |x, &h| {
        let gr = &groups[h];
        if point {
            padd(
                gr.centre,
                rotate_vec(psub(x, gr.centre), gr.axis, gr.angle * s),
            )
        } else {
            rotate_vec(x, gr.axis, gr.angle * s)
        }
    })
}

/// The smallest group holding each part.
fn innermost(groups: &[PoseGroup], n: usize) -> Vec<Option<usize>> {
    let size = |g: usize| groups[g].moving.iter().filter(|&&b| b).count();
    (0..n)
        .map(|p| {
            (0..groups.len())
                .filter(|&g| groups[g].moving[p])
                .min_by_key(|&g| size(g))
        })
        .collect()
}

fn snap(v: Point) -> Point {
    v.map(|x| if whole(x) { x.round() } else { x })
}

/// `c` with `groups` turned to fraction `s` of their angles.
pub fn turned(c: &PoseConfiguration, groups: &[PoseGroup], s: f64) -> PoseConfiguration {
    let nc = c.cubes.len();
    let inner = innermost(groups, c.n_parts());
    let mv = |part: usize, p: Point, point: bool| match inner[part] {
        Some(g) => snap(fold(groups, g, s, p, point)),
        None => p,
    };
    let mut out = c.clone();
    for (i, q) in out.cubes.iter_mut().enumerate() {
        *q = mv(i, *q, true);
    }
    for (l, k) in out.links.iter_mut().enumerate() {
        let (s0, s1) = (nc + 2 * l, nc + 2 * l + 1);
        // J2 lies on both sections; it moves with section 1's side.
        k.joints = [
            mv(s0, k.joints[0], true),
            mv(s0, k.joints[1], true),
            mv(s1, k.joints[2], true),
        ];
        k.normals = [mv(s0, k.normals[0], false), mv(s1, k.normals[1], false)];
    }
    out
}

fn boxes(c: &PoseConfiguration) -> Vec<(Option<usize>, Obb, f64)> {
    let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut out: Vec<_> = c
        .cubes
        .iter()
        .map(|&q| {
            (
                None,
                Obb {
                    c: metres(q),
                    h: [CUBE_EDGE / 2.0; 3],
                    u: axes,
                },
                CUBE_MASS,
            )
        })
        .collect();
    for (l, k) in c.links.iter().enumerate() {
        for (p, r, n) in [(0, 1, 0), (1, 2, 1)] {
            let (wp, wr) = (metres(k.joints[p]), metres(k.joints[r]));
            let b = Obb {
                c: std::array::from_fn(|i| (wp[i] + wr[i]) / 2.0),
                h: SUB_LINK_DIMS.map(|v| v / 2.0),
                u: section_axes_of(psub(k.joints[r], k.joints[p]), k.normals[n]),
            };
            out.push((Some(l), b, SUB_LINK_MASS));
        }
    }
    out
}

/// The 2-D convex hull of `pts`, counter-clockwise (Andrew's chain).
fn hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let turn = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let chain = |it: &mut dyn Iterator<Item = [f64; 2]>| {
        let mut h: Vec<[f64; 2]> = Vec::new();
        for p in it {
            while h.len() >= 2 && turn(h[h.len() - 2], h[h.len() - 1], p) <= 1e-15 {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
        h
    };
    let mut lower = chain(&mut pts.iter().copied());
    lower.extend(chain(&mut pts.iter().rev().copied()));
    lower
}

fn inside(h: &[[f64; 2]], p: [f64; 2], margin: f64) -> bool {
    h.len() >= 3
        && (0..h.len()).all(|i| {
            let (a, b) = (h[i], h[(i + 1) % h.len()]);
            let e = [b[0] - a[0], b[1] - a[1]];
            (e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])) / e[0].hypot(e[1]) >= margin
        })
}

/// The mass centre of the parts posed as `posed` lies over the support of
/// the cubes of `c` not in `moving` (they stay put) by `margin` (units of
/// d).
pub(crate) fn quasi_static(
    c: &PoseConfiguration,
    terrain: &Terrain,
    moving: &[bool],
    posed: &[(Option<usize>, Obb, f64)],
    margin: f64,
) -> bool {
    let pts: Vec<[f64; 2]> = c
        .passive_contacts(terrain, moving)
        .iter()
        .map(|k| [k.position[0] / CUBE_EDGE, k.position[1] / CUBE_EDGE])
        .collect();
    let (mut m, mut x) = (0.0, [0.0; 2]);
    for (_, b, w) in posed {
        m += w;
        x = [x[0] + w * b.c[0], x[1] + w * b.c[1]];
    }
    inside(
        &hull(pts),
        [x[0] / m / CUBE_EDGE, x[1] / m / CUBE_EDGE],
        margin,
    )
}

/// The start boxes `start` turned to fraction `s` of `groups`: each box by
/// its innermost group, then by that group's carriers, each about its axis
/// at the start (a cube turns with its group, and ends level).
fn posed(
    start: &[(Option<usize>, Obb, f64)],
    groups: &[PoseGroup],
    inner: &[Option<usize>],
    s: f64,
) -> Vec<(Option<usize>, Obb, f64)> {
    start
        .iter()
        .zip(inner)
        .map(|(&(l, b, w), g)| {
            let mut b = b;
            let mut at = *g;
            while let Some(h) = at {
                let gr = &groups[h];
                b = b.turned(metres(gr.centre), gr.axis, gr.angle * s);
                at = gr.parent;
            }
            (l, b, w)
        })
        .collect()
}

/// The end of move `groups` from `c` when its parts, swept together
/// (samples as [`crate::constraints::sweep_clear_together`]: no two moving
/// points approach by more than half a sub-link's thickness between them),
/// hit nothing and the terrain only at the end, and, with `margin`, the
/// mass centre stays over the passive support by it at every sample.
pub fn sweep(
    c: &PoseConfiguration,
    terrain: &Terrain,
    groups: &[PoseGroup],
    margin: Option<f64>,
) -> Option<PoseConfiguration> {
    let tol = 1e-6 * CUBE_EDGE;
    let np = c.n_parts();
    let moving: Vec<bool> = (0..np)
        .map(|p| groups.iter().any(|g| g.moving[p]))
        .collect();
    let inner = innermost(groups, np);
    let start = boxes(c);
    let arc: f64 = groups
        .iter()
        .map(|g| {
            let o = metres(g.centre);
            let r = start
                .iter()
                .enumerate()
                .filter(|(p, _)| g.moving[*p])
                .map(|(_, (_, b, _))| fdot(psub(b.c, o), psub(b.c, o)).sqrt() + b.bound())
                .fold(0.0, f64::max);
            r * g.angle.abs()
        })
        .sum();
    let n = ((arc / (SUB_LINK_DIMS[2] / 2.0)).ceil() as usize).max(4);
    let terrain_b = terrain_boxes(terrain);
    // The end first: most candidates fail there.
    let mut end = None;
    for k in std::iter::once(n).chain(1..n) {
        let bx = posed(&start, groups, &inner, k as f64 / n as f64);
        if let Some(m) = margin {
            if !quasi_static(c, terrain, &moving, &bx, m) {
                return None;
            }
        }
        let slack = if k < n { -tol } else { tol };
        for (i, (li, r, _)) in bx.iter().enumerate() {
            if !moving[i] {
                continue;
            }
            if r.lowest() < -slack || terrain_b.iter().any(|s| overlap(r, s, slack)) {
                return None;
            }
            let hit = bx.iter().enumerate().any(|(j, (lj, o, _))| {
                j != i
                    && !(li.is_some() && li == lj)
                    && !(moving[j] && (inner[j] == inner[i] || j < i))
                    && overlap(r, o, tol)
            });
            if hit {
                return None;
            }
        }
        if k == n {
            end = Some(turned(c, groups, 1.0));
        }
    }
    end
}

/// True when every cube ends level at whole y and z.
fn lands(c: &PoseConfiguration) -> bool {
    c.cubes.iter().all(|q| whole(q[1]) && whole(q[2]))
}

/// Every move of `c` that [`sweep`] clears with the quasi-static margin
/// and whose passive parts rest on a support, with its end; attach and
/// detach keep one connected graph, attach only on a free face.
pub fn successors(c: &PoseConfiguration, terrain: &Terrain) -> Vec<(PoseMove, PoseConfiguration)> {
    let mut out = Vec::new();
    let supported = |moving: &[bool]| {
        (0..c.cubes.len()).any(|i| !moving[i] && c.rests_on(i, terrain).is_some())
    };
    let try_move = |m: PoseMove, out: &mut Vec<(PoseMove, PoseConfiguration)>| {
        let Some(gs) = groups(c, &m) else { return };
        if !supported(&gs[0].moving) {
            return;
        }
        if let Some(e) = sweep(c, terrain, &gs, Some(QUASI_STATIC_MARGIN)) {
            if !lands(&e) {
                return;
            }
            if let PoseMove::Swing { link, pivot, .. } = m {
                let mut e = e;
                if !free_face(&e, link, 1 - pivot) {
                    return;
                }
                e.links[link].attached[1 - pivot] = true;
                out.push((m, e));
            } else {
                out.push((m, e));
            }
        }
    };
    for link in 0..c.links.len() {
        for joint in [Joint::J1, Joint::J2, Joint::J3] {
            for side in 0..2 {
                for degrees in [90, -90, 180] {
                    if joint == Joint::J2 && !within_bend(c, link, side, degrees) {
                        continue;
                    }
                    try_move(
                        PoseMove::Turn {
                            link,
                            joint,
                            side,
                            degrees,
                        },
                        &mut out,
                    );
                }
            }
        }
        for pivot in 0..2 {
            for degrees in TILT_ANGLES {
                try_move(
                    PoseMove::Tilt {
                        link,
                        pivot,
                        degrees,
                    },
                    &mut out,
                );
            }
            for degrees in SWING_ANGLES {
                try_move(
                    PoseMove::Swing {
                        link,
                        pivot,
                        degrees,
                    },
                    &mut out,
                );
            }
        }
        for end in 0..2 {
            let mut e = c.clone();
            if c.links[link].attached[end] {
                e.links[link].attached[end] = false;
                if e.connected() {
                    out.push((PoseMove::Detach { link, end }, e));
                }
            } else if free_face(c, link, end) {
                e.links[link].attached[end] = true;
                out.push((PoseMove::Attach { link, end }, e));
            }
        }
    }
    out
}

/// J2 stays within its 270° (φ ∈ [−90°, 180°], §3.1) after turning by
/// `degrees` with `side` moving.
fn within_bend(c: &PoseConfiguration, link: usize, side: usize, degrees: i32) -> bool {
    c.bend(link).is_some_and(|b| {
        let d = degrees / 90;
        (-1..=2).contains(&if side == 1 { b + d } else { b - d })
    })
}

/// End `end` of `link` meets a cube's face that no other attached end
/// holds (the same joint point and connector direction).
fn free_face(c: &PoseConfiguration, link: usize, end: usize) -> bool {
    let k = &c.links[link];
    let (p, n) = (k.joints[2 * end], k.normals[end]);
    c.cube_at(padd(p, n)).is_some()
        && !c.links.iter().enumerate().any(|(l, o)| {
            l != link
                && (0..2)
                    .any(|e| o.attached[e] && same(o.joints[2 * e], p) && same(o.normals[e], n))
        })
}
