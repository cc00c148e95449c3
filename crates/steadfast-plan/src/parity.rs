//! A lattice invariant that proves some goals unreachable before any
//! search: every move keeps the parity of each coordinate of every cube.
//!
//! Why: a 90° turn about a unit lattice axis u through a joint's lattice
//! point c maps a moving cube p to c + R(p − c), R swapping (with a sign)
//! the two coordinates normal to u. The joint is J1 or J3, one cell from
//! its cube along u = na (nb), so c differs from that cube only along u;
//! or J2 = J1 + s1, which differs from end a's cube along na and s1, the
//! two coordinates normal to J2's hinge na × s1 (end b's cube likewise,
//! along nb and s2, §3.1). A link joins two cubes whose cells differ by an
//! even vector (2·s1 straight, 2·(s1 − na) bent, −2·na folded, §3.1), so
//! every cube of a connected assembly has the parity of the cube whose
//! joint turns: p − c is even in the coordinates R swaps, or odd in both,
//! and R(p − c) is again. Attach and detach move nothing. So the multiset
//! of the cubes' parity vectors (x, y, z mod 2) never changes.
//!
//! Consequences: a translation by an odd number of cells, or a target whose
//! cubes' parities differ from the start's, is unreachable; and for
//! "reach height h ≥ 1" the last rotation's passive side must stand on
//! the step top z = H (§5.6: on the ground it would be at z = 0 < h), so a
//! cube must have z ≡ H (mod 2) and H ≥ h.

use crate::lattice::{Cell, Configuration, Terrain};
use crate::problem::{Goal, PlanProblem};

/// The parity vector (x, y, z mod 2) of a cell.
pub fn parity(c: Cell) -> [i32; 3] {
    c.map(|v| v.rem_euclid(2))
}

/// The sorted parity vectors of a configuration's cubes: invariant under
/// every move (module documentation).
pub fn signature(c: &Configuration) -> Vec<[i32; 3]> {
    let mut s: Vec<_> = c.cubes.iter().map(|&q| parity(q)).collect();
    s.sort_unstable();
    s
}

/// Why the goal is unreachable from the start by the invariant, or `None`
/// when the invariant does not rule it out.
pub fn unreachable(problem: &PlanProblem) -> Option<String> {
    let start = signature(&problem.start);
    let target = match &problem.goal {
        Goal::Translate { cells, rise } => Some(problem.start.translated(*cells, *rise)),
        Goal::Target { configuration } => Some(configuration.clone()),
        Goal::Height { height, .. } => return height_unreachable(problem, *height),
    };
    let t = signature(&target?);
    (t != start).then(|| {
        format!(
            "every move keeps each cube's cell parity (x, y, z mod 2); the start's cubes have \
             {start:?}, the goal's {t:?}"
        )
    })
}

fn height_unreachable(problem: &PlanProblem, h: i32) -> Option<String> {
    if h < 1 || problem.start.cubes.iter().all(|q| q[2] >= h) {
        return None;
    }
    let Terrain { step } = problem.terrain;
    let Some(s) = step else {
        return Some(format!(
            "with no step, the passive side of every rotation stands on the ground (z = 0), \
             below the goal height {h}"
        ));
    };
    if s.height < h {
        return Some(format!(
            "the step top (z = {}) is below the goal height {h}: the passive side of the last \
             rotation could stand nowhere",
            s.height
        ));
    }
    if problem
        .start
        .cubes
        .iter()
        .all(|q| (q[2] - s.height).rem_euclid(2) != 0)
    {
        return Some(format!(
            "the last rotation's passive side must rest on the step top, z = {}, but every move \
             keeps each cube's cell parity and every cube has z of the other parity: no cube can \
             ever rest there",
            s.height
        ));
    }
    None
}
