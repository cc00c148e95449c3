//! The lattice model of an I-Cubes configuration (thesis §§3.1–3.4, §5.1):
//! cubes of edge d on the cells of a cubic lattice ("cube positions fit a
//! cubic lattice", §3), and links attached to any of a cube's six faces.
//!
//! A link (§3.1, sections d/2, d, d, d/2) puts its three joints on lattice
//! points: end section d/2 from the faceplate to J1, so J1 sits at the
//! centre of the cell next to the face; J2 one cell (d) further, J3 one
//! cell beyond J2. The end joints J1 and J3 turn about the connector axis,
//! normal to the faceplate (the thesis' Case 3, §6.5: J about u_3^(1) = +y
//! through the centre of the cube's +y face, sub-links one cell out at
//! y = 3d/2); J2 is the hinge between the sections, its axis parallel to
//! the faceplate and across the link (na × s1). J2 turns 270° in all:
//! φ ∈ {−90°, 0, 90°, 180°}, 180° being the two middle sections "closed to
//! touch" that joins two cubes facing each other across a gap d (§3.1).

use std::cmp::Ordering;

use serde::{Deserialize, Serialize};
use steadfast::error::{Error, Result};

/// A lattice point (x, y, z), in units of d; z is up, z = 0 rests on the
/// ground. Also used for unit lattice directions.
pub type Cell = [i32; 3];

/// a + b.
pub(crate) fn add(a: Cell, b: Cell) -> Cell {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b.
pub(crate) fn sub(a: Cell, b: Cell) -> Cell {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a · b.
pub(crate) fn dot(a: Cell, b: Cell) -> i32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
pub(crate) fn cross(a: Cell, b: Cell) -> Cell {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// True for the six unit lattice directions.
pub(crate) fn is_unit(v: Cell) -> bool {
    v[0].abs() + v[1].abs() + v[2].abs() == 1
}

/// `v` turned by `turns` right-handed quarter turns about the unit lattice
/// axis `u`: one turn maps v to (u·v)u + u × v.
pub(crate) fn turn(v: Cell, u: Cell, turns: i32) -> Cell {
    let mut v = v;
    for _ in 0..turns.rem_euclid(4) {
        let k = dot(u, v);
        v = add([k * u[0], k * u[1], k * u[2]], cross(u, v));
    }
    v
}

/// `p` turned about the axis through `centre` along `u`.
pub(crate) fn turn_about(p: Cell, centre: Cell, u: Cell, turns: i32) -> Cell {
    add(centre, turn(sub(p, centre), u, turns))
}

/// One I-Cubes link (§3.1): J1 at `a`, J2 at `j2`, J3 at `b`; `na` and `nb`
/// point from J1 and J3 to the faceplates their connectors enter (the cube
/// of end a is in cell a + na); each end attached (twist-and-lock, §3.3)
/// or free. Sub-link 1 spans J1–J2, sub-link 2 spans J2–J3 (Fig. 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Link {
    /// Lattice point of J1 (end a).
    pub a: Cell,
    /// Lattice point of J2.
    pub j2: Cell,
    /// Lattice point of J3 (end b).
    pub b: Cell,
    /// Unit direction from J1 to its faceplate (J1's axis).
    pub na: Cell,
    /// Unit direction from J3 to its faceplate (J3's axis).
    pub nb: Cell,
    /// Whether end a and end b are attached.
    #[serde(default = "both")]
    pub attached: [bool; 2],
}

fn both() -> [bool; 2] {
    [true, true]
}

impl Link {
    /// The end lattice points, [a, b].
    pub fn ends(&self) -> [Cell; 2] {
        [self.a, self.b]
    }

    /// The cells of the faceplates' cubes, [a + na, b + nb].
    pub fn faces(&self) -> [Cell; 2] {
        [add(self.a, self.na), add(self.b, self.nb)]
    }

    /// The joints' lattice points: J1, J2, J3.
    pub fn points(&self) -> [Cell; 3] {
        [self.a, self.j2, self.b]
    }

    /// The same link named from its other end (J1 ↔ J3).
    pub fn reversed(&self) -> Self {
        Self {
            a: self.b,
            j2: self.j2,
            b: self.a,
            na: self.nb,
            nb: self.na,
            attached: [self.attached[1], self.attached[0]],
        }
    }

    /// J2's hinge axis, na × s1 (parallel to end a's faceplate).
    pub fn hinge(&self) -> Cell {
        cross(self.na, sub(self.j2, self.a))
    }

    /// J2's angle φ in quarter turns (−1, 0, 1, 2): section 2 and nb are
    /// section 1 and na turned by φ about the hinge; `None` when the
    /// geometry is no link of §3.1.
    pub fn bend(&self) -> Option<i32> {
        let (s1, s2) = (sub(self.j2, self.a), sub(self.b, self.j2));
        if !is_unit(s1) || !is_unit(s2) || !is_unit(self.na) || !is_unit(self.nb) {
            return None;
        }
        if dot(s1, self.na) != 0 {
            return None;
        }
        let h = self.hinge();
        (-1..=2).find(|&q| turn(s1, h, q) == s2 && turn(self.na, h, q) == self.nb)
    }

    /// Checks the §3.1 geometry: J2 one cell from each end, the connectors
    /// normal to section 1 and 2, and the bend one of J2's four positions.
    pub fn validate(&self, field: &str) -> Result<()> {
        if self.bend().is_none() {
            return Err(Error::invalid(
                field,
                "not a link of §3.1: J2 must be one cell from J1 and J3, na and nb unit \
                 vectors normal to their sections, and section 2 with nb section 1 with na \
                 turned by −90°, 0, 90° or 180° about J2's hinge na × (j2 − a)",
            ));
        }
        Ok(())
    }

    fn map(&self, f: impl Fn(Cell) -> Cell) -> Self {
        Self {
            a: f(self.a),
            j2: f(self.j2),
            b: f(self.b),
            ..*self
        }
    }
}

/// A fixed step of the terrain: every cell with x ≥ `x` and z < `height` is
/// solid (the ground is z < 0 everywhere).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// First cell column of the step.
    pub x: i32,
    /// Height of the step, in cells (units of d).
    pub height: i32,
}

/// The terrain: flat ground at z = 0, and an optional step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Terrain {
    /// The step, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<Step>,
}

impl Terrain {
    /// True when the cell is ground or step.
    pub fn solid(&self, c: Cell) -> bool {
        c[2] < 0 || self.step.is_some_and(|s| c[0] >= s.x && c[2] < s.height)
    }

    /// True when a cube in cell `c` rests on the ground or on the step top.
    pub fn supports(&self, c: Cell) -> bool {
        !self.solid(c) && self.solid([c[0], c[1], c[2] - 1])
    }

    /// Checks the step: height ≥ 1.
    pub fn validate(&self, field: &str) -> Result<()> {
        if let Some(s) = self.step {
            if s.height < 1 {
                return Err(Error::invalid(
                    format!("{field}.step.height"),
                    "must be at least 1 cell",
                ));
            }
        }
        Ok(())
    }
}

/// A configuration: the cube cells and the links. Cubes are identical, and
/// so are links (§3: "any link can connect to any cube"), so two
/// configurations that differ by a relabelling are the same state
/// ([`Configuration::canonical`]). A cube's orientation is tracked only
/// through one of its faces, and only when the problem asks that the cubes
/// end with the faces up that were up at the start (`same_faces_up`,
/// §3.4, Fig. 3.11 f): `tops`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    /// Cube cells (x, y, z); z = 0 rests on the ground.
    pub cubes: Vec<Cell>,
    /// The links.
    #[serde(default)]
    pub links: Vec<Link>,
    /// Per cube, the unit lattice direction its start top face looks in
    /// now (turned with the cube by every rotation); empty when not
    /// tracked. Set by the planner, not in problem files.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tops: Vec<Cell>,
}

/// A relabelling-free key of a configuration.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CanonicalKey {
    cubes: Vec<(Cell, Cell)>,
    links: Vec<Link>,
}

impl Configuration {
    /// The index of the cube in cell `c`.
    pub fn cube_at(&self, c: Cell) -> Option<usize> {
        self.cubes.iter().position(|&q| q == c)
    }

    /// Cubes sorted (each with its tracked face), each link named from its
    /// smaller end, links sorted.
    pub fn canonical(&self) -> CanonicalKey {
        let mut cubes: Vec<(Cell, Cell)> = self
            .cubes
            .iter()
            .enumerate()
            .map(|(i, &q)| (q, self.tops.get(i).copied().unwrap_or([0; 3])))
            .collect();
        cubes.sort_unstable();
        let mut links: Vec<Link> = self
            .links
            .iter()
            .map(|l| match (l.a, l.na).cmp(&(l.b, l.nb)) {
                Ordering::Greater => l.reversed(),
                _ => *l,
            })
            .collect();
        links.sort_unstable();
        CanonicalKey { cubes, links }
    }

    /// The configuration moved by `dx` cells along x and `dz` up.
    pub fn translated(&self, dx: i32, dz: i32) -> Self {
        let sh = |c: Cell| [c[0] + dx, c[1], c[2] + dz];
        Self {
            cubes: self.cubes.iter().map(|&c| sh(c)).collect(),
            links: self.links.iter().map(|l| l.map(sh)).collect(),
            tops: self.tops.clone(),
        }
    }

    /// True when every tracked face looks up (also when none is tracked).
    pub fn faces_up(&self) -> bool {
        self.tops.iter().all(|&t| t == UP)
    }
}

/// The unit lattice direction up, +z.
pub const UP: Cell = [0, 0, 1];
