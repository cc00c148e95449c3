//! The per-instant assessment of thesis Fig. 6.1: at one instant of the
//! motion, the ground reaction (F_R, M_O) of eqs. (5.24)–(5.31) meets the
//! contact problem, and the instant is classed by potential, percentage and
//! guaranteed stability (§4.1, §4.4).

use serde::Serialize;

use crate::analysis::{percentage_applies, reconcile};
use crate::contact::ContactProblem;
use crate::error::{MAX_FORCE, MAX_MOMENT};
use crate::loads::GroundReaction;
use std::cell::RefCell;

use crate::error::Result;
use crate::stability::percentage::exact_method_fits;
use crate::stability::potential::fast::{EdgeSimplex, RepeatedChecker};
use crate::stability::{
    guaranteed_stability, percentage_stability, Percentage, PercentageOptions, UnknownReason,
    Verdict,
};

thread_local! {
    /// The potential checker of the problem this thread assessed last.
    static CHECKER: RefCell<Checker> = RefCell::new(Checker::default());
}

/// A motion's contacts are fixed (§5.3: the same ground problem at every
/// instant), which is the repeated checker's case: its face matrix answers
/// the unstable instants with one mat-vec and a re-checked face, and its
/// simplex, loaded once with the contacts that generate the wrench cone,
/// finds the witness of the stable ones. It is set up at the second
/// consecutive instant on one problem, so that assessing unrelated problems
/// one after the other costs a plain one-shot check each, not a set-up.
#[derive(Default)]
struct Checker {
    /// The problem of the previous call, while no checker is set up for it.
    last: Option<ContactProblem>,
    repeated: Option<RepeatedChecker<'static>>,
    one_shot: EdgeSimplex,
}

/// Potential stability by the fast path (its evidence re-checked), with the
/// general solver answering where the fast path cannot.
fn potential(problem: &ContactProblem, reaction: &GroundReaction) -> Verdict {
    CHECKER.with(|c| {
        let mut c = c.borrow_mut();
        if let Some(rc) = &mut c.repeated {
            if rc.problem() == problem {
                return rc.verdict(reaction);
            }
            c.repeated = None;
        }
        if c.last.as_ref() == Some(problem) {
            let mut rc = RepeatedChecker::owned(problem.clone());
            c.last = None;
            let verdict = rc.verdict(reaction);
            c.repeated = Some(rc);
            return verdict;
        }
        c.last = Some(problem.clone());
        c.one_shot.verdict(problem, reaction)
    })
}

/// What an [`InstantAssessor`] found at one instant.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Assessment {
    /// Potential stability (§4.1) with its re-checked evidence.
    pub potential: Verdict,
    /// PS, the percentage stability (§4.4), 0–100; `None` when not computed.
    pub percentage: Option<f64>,
    /// Guaranteed stability (PS = 100 %); `None` when not computed.
    pub guaranteed: Option<bool>,
    /// Why PS or the guaranteed test, which apply here, were left
    /// undecided: the PS's own reason ([`Percentage::unknown`]), or the
    /// guaranteed test's. Absent when both were decided or do not apply.
    ///
    /// [`Percentage::unknown`]: crate::stability::Percentage::unknown
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unknown: Option<UnknownReason>,
}

/// The class of an instant, from which the intervals of a motion are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum InstantClass {
    /// Not potentially stable (PS = 0): the robot tips or slides.
    Unstable,
    /// Potentially stable, but not shown guaranteed stable.
    Partial,
    /// Guaranteed stable (PS = 100 %): every admissible distribution of the
    /// normal forces holds the robot.
    Guaranteed,
    /// The potential check could not decide. Never counted as stable.
    Unknown,
}

impl InstantClass {
    /// "unstable", "partial", "guaranteed" or "unknown".
    pub fn label(&self) -> &'static str {
        match self {
            InstantClass::Unstable => "unstable",
            InstantClass::Partial => "partial",
            InstantClass::Guaranteed => "guaranteed",
            InstantClass::Unknown => "unknown",
        }
    }

    /// The label under an assessor: without percentage stability
    /// ([`AssessorKind::Potential`]) a potentially stable instant is
    /// "stable", not "partial", since nothing was measured to be partial.
    pub fn label_under(&self, assessor: AssessorKind) -> &'static str {
        match (self, assessor) {
            (InstantClass::Partial, AssessorKind::Potential) => "stable",
            _ => self.label(),
        }
    }

    /// True for the classes a motion may pass through (Partial, Guaranteed).
    pub fn is_executable(&self) -> bool {
        matches!(self, InstantClass::Partial | InstantClass::Guaranteed)
    }
}

impl Assessment {
    /// The class: Unknown and Unstable follow the potential verdict; a
    /// potentially stable instant is Guaranteed only when `guaranteed` says
    /// so (a percentage of 100 on a grid is not a proof), else Partial.
    pub fn class(&self) -> InstantClass {
        match self.potential {
            Verdict::Unknown { .. } => InstantClass::Unknown,
            Verdict::Unstable { .. } => InstantClass::Unstable,
            Verdict::Stable { .. } => match self.guaranteed {
                Some(true) => InstantClass::Guaranteed,
                _ => InstantClass::Partial,
            },
        }
    }
}

/// Why the ground load of an instant cannot be judged, if it cannot: a
/// component of F_R or M_O that is not finite or lies beyond the supported
/// range (|F| ≤ [`MAX_FORCE`], |M| ≤ [`MAX_MOMENT`]). An overflowing
/// Newton–Euler recursion gives such a load, and no checker's answer on it
/// means anything (a NaN moment fails every inequality a checker tests).
pub fn unjudgeable_load(reaction: &GroundReaction) -> Option<UnknownReason> {
    let in_range = |v: &[f64; 3], max: f64| v.iter().all(|x| x.abs() <= max);
    if in_range(&reaction.force, MAX_FORCE) && in_range(&reaction.moment, MAX_MOMENT) {
        return None;
    }
    Some(UnknownReason::LoadOutOfRange {
        force: reaction.force,
        moment: reaction.moment,
        max_force: MAX_FORCE,
        max_moment: MAX_MOMENT,
    })
}

impl Assessment {
    /// An instant that could not be judged, for `reason`: class Unknown.
    pub fn unknown(reason: UnknownReason) -> Self {
        Self {
            potential: Verdict::Unknown { reason },
            percentage: None,
            guaranteed: None,
            unknown: None,
        }
    }
}

/// `assessor`'s assessment of `reaction`, unless the load cannot be judged
/// ([`unjudgeable_load`]): then Unknown with the reason, whatever the
/// assessor would say. The motion analysis assesses every instant by it.
pub fn assess_instant(
    assessor: &dyn InstantAssessor,
    problem: &ContactProblem,
    reaction: &GroundReaction,
) -> Assessment {
    match unjudgeable_load(reaction) {
        Some(reason) => Assessment::unknown(reason),
        None => assessor.assess(problem, reaction),
    }
}

/// Assesses one instant of a motion. Called once per grid instant and again
/// at the bisection times of every class boundary, so it should be cheap and
/// should not allocate beyond its [`Assessment`]. It must never class an
/// undecided instant as stable: report [`Verdict::Unknown`] instead.
pub trait InstantAssessor {
    /// The assessment of `reaction` (about the problem's origin O_0) on
    /// `problem`.
    fn assess(&self, problem: &ContactProblem, reaction: &GroundReaction) -> Assessment;

    /// Whether the assessor's settings can run on `problem` at all: bad
    /// input is an error before the first instant, named by field, so that
    /// no instant has to turn it into an unknown. The motion analysis calls
    /// it once.
    fn check(&self, problem: &ContactProblem) -> Result<()> {
        let _ = problem;
        Ok(())
    }
}

/// Which of the library's assessors analyzed a motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum AssessorKind {
    /// [`Complete`]: potential, percentage and guaranteed stability.
    Complete,
    /// [`PotentialOnly`]: potential stability alone.
    Potential,
}

impl AssessorKind {
    /// "complete" or "potential".
    pub fn label(&self) -> &'static str {
        match self {
            AssessorKind::Complete => "complete",
            AssessorKind::Potential => "potential",
        }
    }
}

impl std::fmt::Display for AssessorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// Potential stability alone (the fast path with the general solver behind
/// it, evidence re-checked): classes Unstable, Partial and Unknown; never
/// Guaranteed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PotentialOnly;

impl InstantAssessor for PotentialOnly {
    fn assess(&self, problem: &ContactProblem, reaction: &GroundReaction) -> Assessment {
        if let Some(reason) = unjudgeable_load(reaction) {
            return Assessment::unknown(reason);
        }
        Assessment {
            potential: potential(problem, reaction),
            percentage: None,
            guaranteed: None,
            unknown: None,
        }
    }
}

/// Potential, percentage and guaranteed stability together (§4.1–4.4),
/// where they apply: contacts on one plane with n_c ≥ 4. Elsewhere it
/// reports potential stability alone. The three answers come from
/// independent computations, so they are cross-checked: a percentage above
/// zero or a guaranteed verdict on a load the potential check calls
/// unstable (or the reverse) makes the instant Unknown, never stable.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Complete {
    /// How PS is computed.
    pub options: PercentageOptions,
}

impl InstantAssessor for Complete {
    /// The options' own checks, the independent contacts against n_c, and
    /// an exact method named for more than the exact volume's n_z.
    fn check(&self, problem: &ContactProblem) -> Result<()> {
        self.options.validate()?;
        if percentage_applies(problem.contacts()).is_err() {
            return Ok(());
        }
        let nc = problem.contacts().len();
        self.options.check_independent(nc)?;
        exact_method_fits(&self.options.method, nc - 3)
    }

    fn assess(&self, problem: &ContactProblem, reaction: &GroundReaction) -> Assessment {
        if let Some(reason) = unjudgeable_load(reaction) {
            return Assessment::unknown(reason);
        }
        let potential = potential(problem, reaction);
        if percentage_applies(problem.contacts()).is_err() {
            return Assessment {
                potential,
                percentage: None,
                guaranteed: None,
                unknown: None,
            };
        }
        // `check` has refused what cannot run on these contacts, so an error
        // left here is the method's limit on this load: an unknown, typed,
        // as `analyze_static` would report it.
        let pct = percentage_stability(problem, reaction, &self.options).unwrap_or_else(|e| {
            Percentage::unknown_for(problem, &self.options, UnknownReason::MethodLimit(e))
        });
        let (guaranteed, guaranteed_unknown) = match guaranteed_stability(problem, reaction) {
            Ok(g) => (g.decided(), g.unknown().cloned()),
            Err(e) => (None, Some(UnknownReason::MethodLimit(e))),
        };
        let potential = reconcile(potential, pct.stable_set_empty(), guaranteed);
        Assessment {
            potential,
            percentage: pct.value,
            guaranteed,
            unknown: pct.unknown.or(guaranteed_unknown),
        }
    }
}
