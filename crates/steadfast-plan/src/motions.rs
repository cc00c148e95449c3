//! A plan as it is run, motion by motion: its schedule when it has one (a
//! simultaneous move is a URDF tree), otherwise its rotations, then the
//! compensated tilt that ends it; or the moves of a plan off the lattice
//! (each a URDF tree). Attach and detach take no time and are no motion.
//! What `plan --export` writes, `plan --view` draws and the studio plays,
//! in one order.

use steadfast::motion::MotionScenario;
use steadfast::urdf::UrdfMotionScenario;

use crate::certify::scenario_parts;
use crate::lattice::Configuration;
use crate::moves::{rotation, Move};
use crate::search::PlanResult;
use crate::simultaneous::StepScenario;

/// One motion of a plan.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanMotion<'a> {
    /// A single rotation: its I-Cubes scenario and, per body list (passive,
    /// active), the plan part behind each body.
    Chain {
        /// The scenario, as `steadfast analyze` reads it.
        scenario: &'a MotionScenario,
        /// The parts behind the scenario's bodies ([`scenario_parts`]).
        parts: [Vec<usize>; 2],
    },
    /// A simultaneous move or the tilt: its URDF scenario and URDF text.
    Tree {
        /// The scenario (its `robot.urdf` names the URDF file).
        scenario: &'a UrdfMotionScenario,
        /// The URDF text.
        urdf: &'a str,
    },
}

/// One motion of the plan with where it stands in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Step<'a> {
    /// Its 0-based index among the plan's moves (the schedule's when the
    /// plan has one; the tilt comes after the last), which names its files.
    pub index: usize,
    /// What it turns, in words ("link 2 J3 +90°"; every joint of a tree).
    pub label: String,
    /// The configuration it starts from; for a move off the lattice, the
    /// plan's start (the same parts in the same order: what a view needs
    /// to name and size the bodies its tree poses).
    pub from: Configuration,
    /// The motion.
    pub motion: PlanMotion<'a>,
}

fn signed(angle: f64) -> String {
    let a = (angle * 1e6).round() / 1e6;
    if a > 0.0 {
        format!("+{a}°")
    } else {
        format!("{a}°")
    }
}

/// The motions of `result`, planned from `start`, in the order they run.
pub fn motions<'a>(start: &Configuration, result: &'a PlanResult) -> Vec<Step<'a>> {
    let mut from = start.clone();
    let mut out = Vec::new();
    if let Some(p) = &result.off_lattice {
        for (index, m) in p.moves.iter().enumerate() {
            if let Some(sc) = &m.scenario {
                let label = m
                    .joints
                    .iter()
                    .map(|j| format!("{} {}", j.name, signed(j.to)))
                    .collect::<Vec<_>>()
                    .join(", ");
                out.push(Step {
                    index,
                    label,
                    from: start.clone(),
                    motion: PlanMotion::Tree {
                        scenario: sc,
                        urdf: &m.urdf,
                    },
                });
            }
        }
        return out;
    }
    let n = match &result.schedule {
        Some(schedule) => {
            for (index, m) in schedule.moves.iter().enumerate() {
                let label = m
                    .joints
                    .iter()
                    .map(|j| format!("{} {:?} {}", j.module, j.joint, signed(j.to - j.from)))
                    .collect::<Vec<_>>()
                    .join(", ");
                let motion = match (&m.scenario, m.joints.as_slice()) {
                    (Some(StepScenario::Chain(sc)), [j]) => {
                        let step = Move::Rotate {
                            link: j.link,
                            joint: j.joint,
                            turns: ((j.to - j.from) / 90.0).round() as i32,
                            side: j.side,
                        };
                        rotation(&from, &step).map(|r| PlanMotion::Chain {
                            scenario: sc,
                            parts: scenario_parts(&from, &r),
                        })
                    }
                    (Some(StepScenario::Tree(sc, urdf)), _) => {
                        Some(PlanMotion::Tree { scenario: sc, urdf })
                    }
                    _ => None,
                };
                if let Some(motion) = motion {
                    out.push(Step {
                        index,
                        label,
                        from: from.clone(),
                        motion,
                    });
                }
                from = m.after.clone();
            }
            schedule.moves.len()
        }
        None => {
            for (index, m) in result.moves.iter().enumerate() {
                if let (Some(sc), Some(r)) = (&m.scenario, rotation(&from, &m.step)) {
                    let joint = match m.step {
                        Move::Rotate { joint, .. } => format!(" {joint:?}"),
                        _ => String::new(),
                    };
                    out.push(Step {
                        index,
                        label: format!("{}{joint} {}", m.module, signed(m.angle)),
                        from: from.clone(),
                        motion: PlanMotion::Chain {
                            scenario: sc,
                            parts: scenario_parts(&from, &r),
                        },
                    });
                }
                from = m.after.clone();
            }
            result.moves.len()
        }
    };
    if let Some(m) = result.tilt.as_ref().and_then(|f| f.chosen.as_ref()) {
        out.push(Step {
            index: n,
            label: format!(
                "tilt: {} {}, {} {}",
                m.joints[0],
                signed(m.tilt.angle.to_degrees()),
                m.joints[1],
                signed(-m.tilt.angle.to_degrees())
            ),
            from,
            motion: PlanMotion::Tree {
                scenario: &m.scenario,
                urdf: &m.urdf,
            },
        });
    }
    out
}
