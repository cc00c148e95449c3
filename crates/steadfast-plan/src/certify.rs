//! Every move is a motion the analysis checks (thesis Fig. 6.1): a
//! rotation becomes a [`MotionScenario`] — the passive body system is every
//! cube and sub-link that does not move, the active one is what the joint
//! carries about its axis (any lattice direction), θ_2(t) is the quintic of eq. (5.32) over T per 90°, and the
//! contacts are the §5.6 hull of the passive cubes' bottom faces on the
//! ground or the step — and [`MotionModel::analyze`] classes it. A move is
//! valid only when executable: never unstable, and never undecided.

use serde::Serialize;
use steadfast::contact::{Contact, FrictionModel};
use steadfast::dynamics::{
    ActiveBodySystem, BodySystemChainSpec, DhJoint, TrajectorySpec, THESIS_GRAVITY,
};
use steadfast::error::Result;
use steadfast::icubes::{convex_hull, Body, CUBE_EDGE};
use steadfast::motion::{
    AnalysisOptions, ClassInterval, ContactsSpec, DiscretisationSpec, InstantClass, MotionModel,
    MotionScenario, PotentialOnly,
};

use crate::constraints::{has_cube, has_section, section_axes, world};
use crate::lattice::{Cell, Configuration, Terrain};
use crate::moves::Rotation;

/// The physical settings of every move.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoveSettings {
    /// μ at every contact.
    pub mu: f64,
    /// The friction model.
    pub friction: FrictionModel,
    /// N_d per 90° of the §5.5 grid.
    pub steps_per_turn: usize,
}

/// (θ_1, α_1) of the passive frame F_1 whose u_3^(1) is the unit lattice
/// axis `u` (Ĉ^(0,1) = R_z(θ_1) R_x(α_1), eq. 5.10): R_x(α_1) u_3 =
/// (0, −sin α_1, cos α_1), then R_z(θ_1) turns it about z. For +y this is
/// the thesis' Case 3 frame (θ_1 = 0, α_1 = −π/2).
pub(crate) fn frame_angles(u: Cell) -> (f64, f64) {
    use std::f64::consts::{FRAC_PI_2, PI};
    match u {
        [0, 0, 1] => (0.0, 0.0),
        [0, 0, -1] => (0.0, PI),
        [0, 1, 0] => (0.0, -FRAC_PI_2),
        [0, -1, 0] => (PI, -FRAC_PI_2),
        [1, 0, 0] => (-FRAC_PI_2, -FRAC_PI_2),
        _ => (FRAC_PI_2, -FRAC_PI_2),
    }
}

/// Ĉ^(0,1) = R_z(θ) R_x(α).
fn c01(theta: f64, alpha: f64) -> [[f64; 3]; 3] {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    let rz = [[ct, -st, 0.0], [st, ct, 0.0], [0.0, 0.0, 1.0]];
    let rx = [[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]];
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| rz[i][k] * rx[k][j]).sum()))
}

fn to_frame1(c: &[[f64; 3]; 3], p: [f64; 3], o: [f64; 3]) -> [f64; 3] {
    let v = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
    // Ĉ^(0,1)ᵀ v.
    std::array::from_fn(|i| (0..3).map(|k| c[k][i] * v[k]).sum())
}

fn rot_to_frame1(c: &[[f64; 3]; 3], r: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| c[k][i] * r[k][j]).sum()))
}

/// A sub-link from lattice point p to r with connector side n: body axis 1
/// along the section, axis 3 along n, axis 2 = axis 3 × axis 1 (Fig. 5.2;
/// d_l3 normal to the faceplate as in Case 2, Γ^(a1) = I with u_3 = +y),
/// centre at the section's middle.
fn sub_link(p: Cell, r: Cell, n: Cell) -> Body {
    let (wp, wr) = (world(p), world(r));
    let ax = section_axes(p, r, n);
    // Rows of the matrix whose columns are the body axes.
    let rows = std::array::from_fn(|i| std::array::from_fn(|j| ax[j][i]));
    Body::sub_link(std::array::from_fn(|i| (wp[i] + wr[i]) / 2.0), rows)
}

/// The bodies of configuration `c` in the world frame, by part: cube i at
/// index i, then sub-link s of link l at n_cubes + 2l + s (the order of
/// [`scenario_parts`]).
pub fn configuration_bodies(c: &Configuration) -> Vec<Body> {
    let cubes = c.cubes.iter().map(|&q| Body::cube(world(q)));
    let sections = c
        .links
        .iter()
        .flat_map(|k| [sub_link(k.a, k.j2, k.na), sub_link(k.j2, k.b, k.nb)]);
    cubes.chain(sections).collect()
}

/// §5.6 on a terrain with a step: on each supporting level, the hull of the
/// bottom corners of the passive cubes resting there (a corner inside the
/// hull adds no wrench a hull vertex cannot give).
pub fn passive_contacts(c: &Configuration, terrain: &Terrain, moving: &[bool]) -> Vec<Contact> {
    let mut levels: Vec<i32> = Vec::new();
    for (i, &q) in c.cubes.iter().enumerate() {
        if !has_cube(moving, i) && terrain.supports(q) && !levels.contains(&q[2]) {
            levels.push(q[2]);
        }
    }
    levels.sort_unstable();
    let d = CUBE_EDGE;
    let mut out = Vec::new();
    for z in levels {
        let mut corners = Vec::new();
        for (i, &q) in c.cubes.iter().enumerate() {
            if !has_cube(moving, i) && terrain.supports(q) && q[2] == z {
                let (x, y) = (q[0] as f64 * d, q[1] as f64 * d);
                corners.extend([[x, y], [x + d, y], [x + d, y + d], [x, y + d]]);
            }
        }
        // Corners are finite lattice values: the hull cannot fail.
        let hull = convex_hull(&corners).unwrap_or(corners);
        out.extend(
            hull.into_iter()
                .map(|[x, y]| Contact::ground([x, y, z as f64 * d])),
        );
    }
    out
}

/// The motion scenario of rotation `r` from configuration `c` with T =
/// `duration` per 90°: `steadfast analyze` accepts it as written. F_1 has
/// its origin on the joint axis (at the joint's lattice point) and u_3^(1)
/// along it, so θ_2 is the joint's angle.
pub fn motion_scenario(
    c: &Configuration,
    terrain: &Terrain,
    r: &Rotation,
    duration: f64,
    settings: &MoveSettings,
) -> MotionScenario {
    let origin = world(r.centre);
    let (theta, alpha) = frame_angles(r.axis);
    let frame = c01(theta, alpha);
    let mut passive = Vec::new();
    let mut active = Vec::new();
    let n = c.cubes.len();
    for (part, b) in configuration_bodies(c).into_iter().enumerate() {
        let moving = if part < n {
            has_cube(&r.moving, part)
        } else {
            has_section(c, &r.moving, (part - n) / 2, (part - n) % 2)
        };
        if moving {
            active.push(b);
        } else {
            passive.push(b);
        }
    }
    let active = active
        .into_iter()
        .map(|b| Body {
            center_of_mass: to_frame1(&frame, b.center_of_mass, origin),
            orientation: rot_to_frame1(&frame, b.orientation),
            ..b
        })
        .collect();
    let turns = r.turns.unsigned_abs() as usize;
    MotionScenario {
        name: Some("planned move".into()),
        description: Some(format!(
            "A {}° turn about the axis ({}, {}, {}) through ({:.3}, {:.3}, {:.3}) m, written by \
             `steadfast plan`.",
            r.turns * 90,
            r.axis[0],
            r.axis[1],
            r.axis[2],
            origin[0],
            origin[1],
            origin[2]
        )),
        robot: BodySystemChainSpec {
            passive: steadfast::dynamics::PassiveBodySystem {
                bodies: passive,
                origin,
                alpha,
                theta,
            },
            active: vec![ActiveBodySystem {
                joint: DhJoint::new(0.0, 0.0),
                bodies: active,
            }],
            gravity: THESIS_GRAVITY,
        },
        motion: vec![TrajectorySpec::Quintic {
            q0: 0.0,
            qf: r.angle(),
            t_f: duration * turns as f64,
        }],
        discretisation: DiscretisationSpec {
            h: None,
            n_d: Some(settings.steps_per_turn * turns),
            t_f: None,
        },
        mu: settings.mu,
        friction: settings.friction,
        contacts: ContactsSpec::List(passive_contacts(c, terrain, &r.moving)),
        h_s: None,
    }
}

/// The parts (cube i, or sub-link n_cubes + 2l + s) behind the bodies of
/// [`motion_scenario`]'s passive and active lists, in their order.
pub fn scenario_parts(c: &Configuration, r: &Rotation) -> [Vec<usize>; 2] {
    let nc = c.cubes.len();
    let n = nc + 2 * c.links.len();
    let mut out = [Vec::new(), Vec::new()];
    for (side, list) in out.iter_mut().enumerate() {
        for cubes_first in [true, false] {
            for (id, &m) in r.moving.iter().enumerate().take(n) {
                if (id < nc) == cubes_first && usize::from(m) == side {
                    list.push(id);
                }
            }
        }
    }
    out
}

/// What the motion analysis found for one move.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StabilitySummary {
    /// Never unstable, never unknown.
    pub executable: bool,
    /// Grid instants assessed.
    pub instants: usize,
    /// Instants classed unstable.
    pub unstable_instants: usize,
    /// Instants the potential check could not decide.
    pub unknown_instants: usize,
    /// The maximal intervals of each class, refined by bisection.
    pub intervals: Vec<ClassInterval>,
}

/// Bisection tolerance of the planner's analyses, s. Executability depends
/// only on the classes of the grid instants (bisection places a boundary,
/// it never adds a class), so a coarse tolerance changes no verdict; the
/// exported scenarios are re-analyzed at the default one.
pub const PLANNER_TOLERANCE: f64 = 1e-3;

/// Analyses a motion scenario by potential stability (§4.1) at every grid
/// instant, boundaries refined to [`PLANNER_TOLERANCE`] (Fig. 6.1).
pub fn certify(scenario: &MotionScenario) -> Result<StabilitySummary> {
    certify_model(&scenario.build()?)
}

/// [`certify`] of a motion model already built (a simultaneous move's
/// kinematic tree, [`crate::simultaneous`]).
pub fn certify_model(model: &MotionModel) -> Result<StabilitySummary> {
    let options = AnalysisOptions {
        tolerance: PLANNER_TOLERANCE,
    };
    let a = model.analyze(&PotentialOnly, &options)?;
    let count = |k: InstantClass| a.steps().iter().filter(|s| s.class() == k).count();
    Ok(StabilitySummary {
        executable: a.executable(),
        instants: a.steps().len(),
        unstable_instants: count(InstantClass::Unstable),
        unknown_instants: count(InstantClass::Unknown),
        intervals: a.intervals().to_vec(),
    })
}
