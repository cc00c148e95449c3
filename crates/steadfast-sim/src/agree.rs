//! The analysis against the simulation, instant by instant: where the
//! analysis says unstable (PS = 0, or V_N empty) the body must move; where
//! it says guaranteed (PS = 100 %) it must stay; partial and unknown instants
//! are reported, not judged.

use serde::Serialize;
use steadfast::motion::InstantClass;

use crate::Simulation;

/// The verdict on one instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Judgement {
    /// The simulation did what the analysis says.
    Agree,
    /// It did not.
    Disagree,
    /// Not judged: a partial or unknown instant, or a guaranteed one after
    /// the body has already been moved by an earlier unstable instant (the
    /// analysis assumes the body still at its start pose).
    NotJudged,
}

/// One instant of the comparison.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct InstantAgreement {
    /// t, s.
    pub t: f64,
    /// The analysis' class.
    pub class: InstantClass,
    /// Whether the simulated body had moved by t (unstable instants: by
    /// t + grace).
    pub moved: bool,
    /// The verdict.
    pub judgement: Judgement,
}

/// The comparison of a run.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Agreement {
    /// Every instant.
    pub instants: Vec<InstantAgreement>,
    /// True when no judged instant disagrees.
    pub agree: bool,
    /// The grace after an unstable instant within which the body must have
    /// moved, s.
    pub grace: f64,
}

/// Compares `classes` (instant t, class) with `sim`. An unstable instant
/// agrees when the body has moved by t + `grace` (a body starts at rest and
/// needs time to pass the thresholds); a guaranteed one when it has not
/// moved by t, judged only while no earlier instant was unstable.
pub fn agreement(classes: &[(f64, InstantClass)], sim: &Simulation, grace: f64) -> Agreement {
    let mut unstable_seen = false;
    let mut instants = Vec::with_capacity(classes.len());
    for &(t, class) in classes {
        let moved_by = |t: f64| sim.moved_at.is_some_and(|m| m <= t + 1e-12);
        let (moved, judgement) = match class {
            InstantClass::Unstable => {
                unstable_seen = true;
                let m = moved_by(t + grace);
                (
                    m,
                    if m {
                        Judgement::Agree
                    } else {
                        Judgement::Disagree
                    },
                )
            }
            InstantClass::Guaranteed if !unstable_seen => {
                let m = moved_by(t);
                (
                    m,
                    if m {
                        Judgement::Disagree
                    } else {
                        Judgement::Agree
                    },
                )
            }
            _ => (moved_by(t), Judgement::NotJudged),
        };
        instants.push(InstantAgreement {
            t,
            class,
            moved,
            judgement,
        });
    }
    Agreement {
        agree: instants.iter().all(|i| i.judgement != Judgement::Disagree),
        instants,
        grace,
    }
}
