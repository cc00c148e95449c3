//! Compensated tilts: the partial turn that leaves the lattice (thesis
//! §3.4: "the links do not have to complete 90-degree motions").
//!
//! A straight link's end joints J1 and J3 turn about parallel axes, both
//! normal to their faceplates (na = nb) and two cells apart. Turning the
//! pivot end's joint by β while the far end's joint turns by −β carries
//! the far side along a circle of radius 2d about the pivot axis without
//! turning it. The far side stays level and moves by 2d (R(β) s − s), s the
//! unit vector from the pivot joint to the far one. [`landing_tilts`] finds
//! the angles at which the far side's lowest cubes meet a support level (the
//! ground, or the top of the step) over that support. From a pivot one cell
//! up, that puts a cube on the top of a step of height d, which no lattice
//! move can (docs/planning.md, "Towards the step of height d").
//!
//! A tilt is certified as every move is:
//! - the parts, swept together, hit nothing ([`sweep_clear_together`]);
//! - the motion of the two joints' URDF tree is analysed at every grid
//!   instant (potential stability; unknown is not executable), with the
//!   passive cubes' contacts (§5.6).
//!
//! Its end is off the lattice: no [`Configuration`] holds it, so a tilt
//! ends a plan.

use std::collections::BTreeMap;
use std::f64::consts::FRAC_PI_2;

use serde::Serialize;
use steadfast::dynamics::TrajectorySpec;
use steadfast::error::Result;
use steadfast::icubes::CUBE_EDGE;
use steadfast::urdf::UrdfMotionScenario;

use crate::certify::{certify_model, passive_contacts, MoveSettings, StabilitySummary};
use crate::constraints::{has_cube, rotate_vec, split, sweep_clear_together, Joint, TurningGroup};
use crate::lattice::{cross, sub, Cell, Configuration, Terrain};
use crate::moves::passive_supported;
use crate::problem::PlanProblem;
use crate::simultaneous::{link_joint_name, tree_robot, tree_scenario, tree_text, TreeJoint};

/// A compensated tilt of one straight link.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Tilt {
    /// The link, 0-based.
    pub link: usize,
    /// The end whose joint stands on the passive parts: 0 (J1, end a) or
    /// 1 (J3, end b).
    pub pivot: usize,
    /// β, rad: the pivot joint's turn, right-handed about its connector
    /// direction (na or nb); the far joint turns by −β.
    pub angle: f64,
}

/// How a plan that asks to finish with a tilt (`finish_with_tilt`) ended:
/// how many landing tilts of its last configuration were tried, nearest
/// first, and the first certified executable and collision-free.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TiltFinish {
    /// Landing tilts tried ([`landing_tilts`]).
    pub tried: usize,
    /// The tilt that ends the plan, or `None` when no landing tilt is
    /// collision-free and executable.
    #[serde(rename = "move")]
    pub chosen: Option<TiltMove>,
}

/// The first landing tilt of `end` (nearest first) that is collision-free
/// and certified executable, at the problem's T (its shortest) and μ.
pub fn finish(problem: &PlanProblem, end: &Configuration) -> Result<TiltFinish> {
    let settings = problem.settings()?;
    let t = problem.duration_set()?[0];
    let mut tried = 0;
    for tilt in landing_tilts(end, &problem.terrain) {
        tried += 1;
        if let Some(m) = tilt_move(end, &problem.terrain, &tilt, t, &settings)? {
            if m.stability.executable {
                return Ok(TiltFinish {
                    tried,
                    chosen: Some(m),
                });
            }
        }
    }
    Ok(TiltFinish {
        tried,
        chosen: None,
    })
}

/// A tilt certified: its joints, what it does, its evidence, and the
/// scenario and URDF text that were analysed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TiltMove {
    /// The tilt.
    pub tilt: Tilt,
    /// The URDF names of the pivot joint and the far joint.
    pub joints: [String; 2],
    /// The far side's displacement, m (it does not turn).
    pub translation: [f64; 3],
    /// T·|β|/90°, s.
    pub duration: f64,
    /// The motion analysis.
    pub stability: StabilitySummary,
    /// The motion scenario analysed (the URDF file named `robot.urdf`).
    #[serde(skip)]
    pub scenario: UrdfMotionScenario,
    /// The URDF text of the tree.
    #[serde(skip)]
    pub urdf: String,
}

/// The two joints of a tilt of `link` about end `pivot`, as the tree
/// writes them: the pivot joint standing on the passive parts, then the
/// far joint on its side. `None` unless the link is straight with both ends
/// attached, and the far joint's side lies inside the pivot joint's (no
/// loop through the rest).
fn joints(c: &Configuration, link: usize, pivot: usize) -> Option<[TreeJoint; 2]> {
    let k = c.links.get(link)?;
    if k.bend() != Some(0) || !k.attached[0] || !k.attached[1] || pivot > 1 {
        return None;
    }
    // split()[0] is the side of the end's cube, [1] the side of the link.
    let [s1, s3] = [split(c, link, Joint::J1)?, split(c, link, Joint::J3)?];
    let (j1, j3) = ((Joint::J1, k.a, k.na, s1), (Joint::J3, k.b, k.nb, s3));
    let ((pj, pc, pa, [_, turning]), (fj, fc, fa, [far, _])) =
        if pivot == 0 { (j1, j3) } else { (j3, j1) };
    let nested = far.iter().zip(&turning).all(|(&f, &t)| !f || t);
    nested.then(|| {
        [
            TreeJoint {
                name: link_joint_name(link, pj),
                centre: pc,
                axis: pa,
                moving: turning,
                parent: None,
            },
            TreeJoint {
                name: link_joint_name(link, fj),
                centre: fc,
                axis: fa,
                moving: far,
                parent: Some(0),
            },
        ]
    })
}

/// The far side's displacement for a tilt by β, m: 2d (R(β) s − s).
fn displacement(from: Cell, to: Cell, axis: Cell, beta: f64) -> [f64; 3] {
    let s = sub(to, from).map(|v| f64::from(v) / 2.0);
    let r = rotate_vec(s, axis.map(f64::from), beta);
    std::array::from_fn(|i| 2.0 * CUBE_EDGE * (r[i] - s[i]))
}

/// Every tilt of `c` that sets the far side's lowest cubes down on a
/// support level other than their own (the ground, or the step top), level
/// and with each landing cube's centre over that support, by |β| (the
/// nearest first). The angles solve 2d (R(β) s − s)_z = Δz exactly; they
/// are candidates: [`tilt_move`] checks the sweep and the dynamics.
pub fn landing_tilts(c: &Configuration, terrain: &Terrain) -> Vec<Tilt> {
    let d = CUBE_EDGE;
    let mut levels = vec![0.0];
    if let Some(s) = terrain.step {
        levels.push(s.height as f64 * d);
    }
    let mut out = Vec::new();
    for link in 0..c.links.len() {
        for pivot in 0..2 {
            let Some([p, f]) = joints(c, link, pivot) else {
                continue;
            };
            let (pc, axis, fc, far) = (p.centre, p.axis, f.centre, &f.moving);
            let lows: Vec<Cell> = (0..c.cubes.len())
                .filter(|&i| has_cube(far, i))
                .map(|i| c.cubes[i])
                .collect();
            let Some(z0) = lows.iter().map(|q| q[2]).min() else {
                continue;
            };
            // Δz(β) = 2d (a (cos β − 1) + b sin β), a = s_z, b = (u × s)_z.
            let s = sub(fc, pc).map(|v| v / 2);
            let (a, b) = (f64::from(s[2]), f64::from(cross(axis, s)[2]));
            for &level in &levels {
                let dz = (level - z0 as f64 * d) / (2.0 * d);
                if dz.abs() < 1e-12 {
                    continue;
                }
                let mut betas = Vec::new();
                if b != 0.0 && (dz / b).abs() <= 1.0 {
                    let x = (dz / b).asin();
                    betas.extend([x, std::f64::consts::PI.copysign(x) - x]);
                }
                if a != 0.0 && (1.0 + dz / a).abs() <= 1.0 {
                    let x = (1.0 + dz / a).acos();
                    betas.extend([x, -x]);
                }
                betas.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
                for beta in betas {
                    let t = displacement(pc, fc, axis, beta);
                    let over = lows.iter().filter(|q| q[2] == z0).all(|q| {
                        let x = (q[0] as f64 + 0.5) * d + t[0];
                        let on_step = terrain.step.is_some_and(|s| x > s.x as f64 * d);
                        if level > 0.0 {
                            on_step
                        } else {
                            !on_step
                        }
                    });
                    if over {
                        out.push(Tilt {
                            link,
                            pivot,
                            angle: beta,
                        });
                    }
                }
            }
        }
    }
    out.sort_by(|x, y| x.angle.abs().total_cmp(&y.angle.abs()));
    out
}

/// The tilt certified from `c` with T = `duration` per 90°: `None` when it
/// is no compensated tilt of `c` (see [`landing_tilts`]), when nothing it
/// leaves rests on the ground or the step, or when its parts, swept
/// together, hit something; otherwise the move with its motion analysis
/// (which may find it not executable).
pub fn tilt_move(
    c: &Configuration,
    terrain: &Terrain,
    tilt: &Tilt,
    duration: f64,
    settings: &MoveSettings,
) -> Result<Option<TiltMove>> {
    let Some(tree) = joints(c, tilt.link, tilt.pivot) else {
        return Ok(None);
    };
    let turning = &tree[0].moving;
    if !tilt.angle.is_finite() || !passive_supported(c, terrain, turning) {
        return Ok(None);
    }
    // The pivot joint turns by β, the far joint back by −β.
    let angles = [tilt.angle, -tilt.angle];
    let groups: Vec<TurningGroup> = tree
        .iter()
        .zip(angles)
        .map(|(j, angle)| TurningGroup {
            parts: &j.moving,
            centre: j.centre,
            axis: j.axis,
            angle,
            parent: j.parent,
        })
        .collect();
    if !sweep_clear_together(c, terrain, &groups) {
        return Ok(None);
    }
    let robot = tree_robot(c, &tree)?;
    let urdf = tree_text(&robot);
    let names = tree.clone().map(|j| j.name);
    let t_f = duration * tilt.angle.abs() / FRAC_PI_2;
    let motion: BTreeMap<String, TrajectorySpec> = names
        .iter()
        .zip(angles)
        .map(|(n, qf)| (n.clone(), TrajectorySpec::Quintic { q0: 0.0, qf, t_f }))
        .collect();
    // N_d intervals over the whole tilt, however small.
    let scenario = tree_scenario(
        "planned tilt",
        format!(
            "{} by {:.3}° and {} by {:.3}° at once: the far side carried level (a compensated tilt), written by `steadfast plan`.",
            names[0],
            tilt.angle.to_degrees(),
            names[1],
            -tilt.angle.to_degrees()
        ),
        "tilt.urdf",
        motion,
        settings.steps_per_turn,
        settings,
        passive_contacts(c, terrain, turning),
    );
    let stability = certify_model(&scenario.build_robot(robot)?)?;
    Ok(Some(TiltMove {
        tilt: *tilt,
        joints: names,
        translation: displacement(tree[0].centre, tree[1].centre, tree[0].axis, tilt.angle),
        duration: t_f,
        stability,
        scenario,
        urdf,
    }))
}
