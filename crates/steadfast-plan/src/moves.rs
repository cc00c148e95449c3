//! The moves the hardware can make (thesis §3.1, Figs. 3.2a–c; §3.3): a
//! link turning one of its joints by a multiple of 90°, carrying whatever
//! hangs on the turning side (the active body system of §5.1; the rest is
//! the passive one), and attaching or detaching a link end at a cube face.

use serde::Serialize;

use crate::constraints::{connected, has_cube, has_section, lattice_ok, split, sweep_clear, Joint};
use crate::lattice::{turn, turn_about, Cell, Configuration, Terrain};

/// One move of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Move {
    /// Joint `joint` of link `link` turns by `turns` right-handed quarter
    /// turns about its axis (J1: na, J2: the hinge na × s1, J3: nb); `side`
    /// 0 moves the side of the joint's cube (J1/J3) or of section J1–J2
    /// (J2), side 1 the other.
    Rotate {
        /// The link.
        link: usize,
        /// The joint that turns.
        joint: Joint,
        /// Signed number of quarter turns (±1, ±2).
        turns: i32,
        /// Which side of the joint moves (0 or 1, see above).
        side: usize,
    },
    /// End `end` (0 = a, 1 = b) of `link` locks into the cube face it lies on.
    Attach {
        /// The link.
        link: usize,
        /// 0 = end a, 1 = end b.
        end: usize,
    },
    /// End `end` of `link` releases its cube face.
    Detach {
        /// The link.
        link: usize,
        /// 0 = end a, 1 = end b.
        end: usize,
    },
}

impl Move {
    /// The number of 90° rotations (0 for attach and detach).
    pub fn rotations(&self) -> u32 {
        match self {
            Move::Rotate { turns, .. } => turns.unsigned_abs(),
            _ => 0,
        }
    }

    /// "rotate", "attach" or "detach".
    pub fn label(&self) -> &'static str {
        match self {
            Move::Rotate { .. } => "rotate",
            Move::Attach { .. } => "attach",
            Move::Detach { .. } => "detach",
        }
    }

    /// The link that acts.
    pub fn link(&self) -> usize {
        match *self {
            Move::Rotate { link, .. } | Move::Attach { link, .. } | Move::Detach { link, .. } => {
                link
            }
        }
    }
}

/// What a rotation does: the axis (a lattice point and a unit lattice
/// direction), the angle, and which parts move (a side vector over cubes
/// then link sections).
#[derive(Clone, Debug, PartialEq)]
pub struct Rotation {
    /// The lattice point the joint axis passes through.
    pub centre: Cell,
    /// The axis direction (the turn is right-handed about it).
    pub axis: Cell,
    /// Signed quarter turns.
    pub turns: i32,
    /// Parts that move (cubes first, then 2 sections per link).
    pub moving: Vec<bool>,
}

impl Rotation {
    /// q_f = turns · π/2, rad.
    pub fn angle(&self) -> f64 {
        self.turns as f64 * std::f64::consts::FRAC_PI_2
    }
}

/// The rotation a [`Move::Rotate`] makes in `c`; `None` for other moves and
/// for joints that connect nothing or close a loop.
pub fn rotation(c: &Configuration, m: &Move) -> Option<Rotation> {
    let Move::Rotate {
        link,
        joint,
        turns,
        side,
    } = *m
    else {
        return None;
    };
    let sides = split(c, link, joint)?;
    let k = &c.links[link];
    let (centre, axis) = match joint {
        Joint::J1 => (k.a, k.na),
        Joint::J2 => (k.j2, k.hinge()),
        Joint::J3 => (k.b, k.nb),
    };
    let [s0, s1] = sides;
    Some(Rotation {
        centre,
        axis,
        turns,
        moving: if side == 0 { s0 } else { s1 },
    })
}

/// The configuration after `m` (no check): rotations turn every moving cube
/// and every lattice point of a moving section about the axis; attach and
/// detach flip the end's lock.
pub fn apply(c: &Configuration, m: &Move) -> Option<Configuration> {
    let mut out = c.clone();
    match *m {
        Move::Rotate { .. } => return Some(turned(c, &rotation(c, m)?)),
        Move::Attach { link, end } => out.links.get_mut(link)?.attached[end] = true,
        Move::Detach { link, end } => out.links.get_mut(link)?.attached[end] = false,
    }
    Some(out)
}

/// `c` with the parts `r.moving` turned about `r`'s axis (every moving
/// cube, every lattice point and connector direction of a moving section),
/// whatever the graph of `c` says: the turn of a rotation computed in
/// another configuration with the same parts.
pub fn turned(c: &Configuration, r: &Rotation) -> Configuration {
    let mut out = c.clone();
    let (o, u, t) = (r.centre, r.axis, r.turns);
    for (i, q) in out.cubes.iter_mut().enumerate() {
        if has_cube(&r.moving, i) {
            *q = turn_about(*q, o, u, t);
            if let Some(f) = out.tops.get_mut(i) {
                *f = turn(*f, u, t);
            }
        }
    }
    for (l, k) in out.links.iter_mut().enumerate() {
        let s0 = has_section(c, &r.moving, l, 0);
        let s1 = has_section(c, &r.moving, l, 1);
        if s0 {
            k.a = turn_about(k.a, o, u, t);
            k.na = turn(k.na, u, t);
        }
        if s0 || s1 {
            k.j2 = turn_about(k.j2, o, u, t);
        }
        if s1 {
            k.b = turn_about(k.b, o, u, t);
            k.nb = turn(k.nb, u, t);
        }
    }
    out
}

/// True when some cube that does not move rests on the ground or the
/// step: the passive body system must stand on something (§5.1, §5.6).
pub fn passive_supported(c: &Configuration, terrain: &Terrain, moving: &[bool]) -> bool {
    c.cubes
        .iter()
        .enumerate()
        .any(|(i, &q)| !moving[i] && terrain.supports(q))
}

/// True unless `m` turns a J2 out of its range (the link's bend `bend` in
/// quarter turns): J2 turns 270° in all (§3.1), φ stays in −90°…180°;
/// turning the b side by q raises φ by q, the a side lowers it.
pub fn within_range(bend: i32, m: &Move) -> bool {
    match *m {
        Move::Rotate {
            joint: Joint::J2,
            turns,
            side,
            ..
        } => (-1..=2).contains(&(bend + if side == 1 { turns } else { -turns })),
        _ => true,
    }
}

/// Every rotation of `link` that may be tried from `c`, with the side it
/// turns: each joint that splits the assembly in two, each side whose
/// passive rest still stands on something, every turn up to `max_turns`
/// either way that J2's range allows. Nothing else is checked here.
pub(crate) fn rotation_candidates(
    c: &Configuration,
    terrain: &Terrain,
    max_turns: i32,
    link: usize,
    mut visit: impl FnMut(Move, &[bool]),
) {
    let bend = c.links[link].bend().unwrap_or(0);
    for joint in [Joint::J1, Joint::J2, Joint::J3] {
        let Some(sides) = split(c, link, joint) else {
            continue;
        };
        for (side, moving) in sides.iter().enumerate() {
            if !passive_supported(c, terrain, moving) {
                continue;
            }
            for t in 1..=max_turns {
                for turns in [t, -t] {
                    let m = Move::Rotate {
                        link,
                        joint,
                        turns,
                        side,
                    };
                    if within_range(bend, &m) {
                        visit(m, moving);
                    }
                }
            }
        }
    }
}

/// Every geometrically admissible move from `c`, with its result: the
/// passive side stands on the ground, the swept volume is clear, the new
/// configuration is a valid lattice configuration, and the assembly stays
/// connected. Stability is not checked here (see `plan::certify`).
pub fn successors(
    c: &Configuration,
    terrain: &Terrain,
    max_turns: i32,
) -> Vec<(Move, Configuration, Option<Rotation>)> {
    let mut out = Vec::new();
    for (link, k) in c.links.iter().enumerate() {
        rotation_candidates(c, terrain, max_turns, link, |m, _| {
            let Some(next) = apply(c, &m) else { return };
            if !lattice_ok(&next, terrain) {
                return;
            }
            let r = rotation(c, &m).expect("a rotation that applied");
            if sweep_clear(c, terrain, &r.moving, r.centre, r.axis, r.angle()) {
                out.push((m, next, Some(r)));
            }
        });
        for end in 0..2 {
            let m = if k.attached[end] {
                Move::Detach { link, end }
            } else {
                Move::Attach { link, end }
            };
            if let Some(next) = lock_move(c, &m) {
                out.push((m, next, None));
            }
        }
    }
    out
}

/// The configuration after an attach or a detach when it is admissible in
/// `c`: an attach of a free end whose connector faces a cube, a detach of
/// a locked end that leaves the assembly connected (§3.3, §3.4).
pub fn lock_move(c: &Configuration, m: &Move) -> Option<Configuration> {
    let (Move::Attach { link, end } | Move::Detach { link, end }) = *m else {
        return None;
    };
    let k = c.links.get(link).filter(|_| end < 2)?;
    let ok = match m {
        Move::Attach { .. } => !k.attached[end] && c.cube_at(k.faces()[end]).is_some(),
        _ => k.attached[end],
    };
    let next = apply(c, m)?;
    (ok && connected(&next)).then_some(next)
}
