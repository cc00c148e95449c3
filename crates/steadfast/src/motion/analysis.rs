//! Stability analysis of a motion, thesis Fig. 6.1: at each instant of the
//! grid the ground load → contact problem → an [`Assessment`], then the
//! maximal intervals of each class with refined boundaries. The motion is
//! executable only if it is never unstable and never undecided, and, when
//! it stands on moving links, no stance contact moves ([`crate::motion::stance`]).

use serde::Serialize;

use crate::error::{finite, Error, Result};
use crate::loads::GroundReaction;
use crate::motion::assessment::{assess_instant, Assessment, InstantAssessor, InstantClass};
use crate::motion::intervals::{class_intervals, ClassInterval, DEFAULT_TOLERANCE};
use crate::motion::model::MotionModel;
use crate::motion::stance::{GroundPenetration, StanceSlip};

/// Options of [`MotionModel::analyze`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// Bisection tolerance on each class boundary, s (> 0).
    pub tolerance: f64,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            tolerance: DEFAULT_TOLERANCE,
        }
    }
}

/// One instant t_k of the grid.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct InstantRecord {
    /// t_k, s.
    pub t: f64,
    /// F_R(t_k), M_O(t_k) about O_0.
    pub reaction: GroundReaction,
    /// The assessment of the instant.
    pub assessment: Assessment,
}

impl InstantRecord {
    /// The class of the instant.
    pub fn class(&self) -> InstantClass {
        self.assessment.class()
    }
}

/// The outcome of a motion analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionAnalysis {
    steps: Vec<InstantRecord>,
    theta: Vec<f64>,
    joints: usize,
    intervals: Vec<ClassInterval>,
    slips: Vec<StanceSlip>,
    largest: Option<StanceSlip>,
    penetrations: Vec<GroundPenetration>,
}

impl MotionAnalysis {
    /// The grid instants, in order.
    pub fn steps(&self) -> &[InstantRecord] {
        &self.steps
    }

    /// θ_k(t) of every moving joint at grid instant `k` (empty past the end).
    pub fn theta(&self, k: usize) -> &[f64] {
        self.theta
            .get(k * self.joints..(k + 1) * self.joints)
            .unwrap_or(&[])
    }

    /// The maximal intervals of constant class over [0, t_f].
    pub fn intervals(&self) -> &[ClassInterval] {
        &self.intervals
    }

    /// The grid instants at which a stance contact moved more than the
    /// stance tolerance (the worst contact of each), in order; empty
    /// without a stance.
    pub fn stance_slips(&self) -> &[StanceSlip] {
        &self.slips
    }

    /// The grid instants at which a link other than the stance's went below
    /// the ground (the lowest at each), in order; empty without a stance.
    pub fn ground_penetrations(&self) -> &[GroundPenetration] {
        &self.penetrations
    }

    /// The largest stance displacement over the grid (the first instant
    /// of it), within the tolerance or not; `None` without a stance.
    pub fn stance_largest(&self) -> Option<&StanceSlip> {
        self.largest.as_ref()
    }

    /// True when no interval is unstable or unknown, every stance contact
    /// stayed put and no other link went into the ground: the motion may be
    /// executed (at the resolution of the grid).
    pub fn executable(&self) -> bool {
        self.slips.is_empty()
            && self.penetrations.is_empty()
            && self.intervals.iter().all(|i| i.class.is_executable())
    }
}

impl MotionModel {
    /// Assesses every instant of the grid with `assessor` and refines the
    /// class boundaries by bisection (re-evaluating the loads in between).
    pub fn analyze(
        &self,
        assessor: &dyn InstantAssessor,
        options: &AnalysisOptions,
    ) -> Result<MotionAnalysis> {
        self.analyze_with_progress(assessor, options, &mut |_, _| {})
    }

    /// [`Self::analyze`], calling `progress(done, total)` after each grid
    /// instant (for a progress bar; the library itself prints nothing).
    pub fn analyze_with_progress(
        &self,
        assessor: &dyn InstantAssessor,
        options: &AnalysisOptions,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<MotionAnalysis> {
        let tolerance = finite("tolerance", options.tolerance)?;
        if tolerance <= 0.0 {
            return Err(Error::invalid("tolerance", "must be positive"));
        }
        assessor.check(self.problem())?;
        let grid = self.grid();
        let n = grid.len();
        let joints = self.joint_count();
        // The scenarios check this naming their field; a grid set since
        // (`with_grid`) is checked here, before the per-instant storage.
        crate::limits::check_motion_size("grid", n, joints, self.robot().body_count())?;
        let mut ws = self.workspace();
        let mut steps = Vec::with_capacity(n);
        let mut theta = vec![0.0; n * joints];
        let mut times = Vec::with_capacity(n);
        let mut classes = Vec::with_capacity(n);
        let mut slips = Vec::new();
        let mut largest: Option<StanceSlip> = None;
        let mut penetrations = Vec::new();
        for (k, t) in grid.times().enumerate() {
            let reaction = self.ground_reaction(&mut ws, t)?;
            let (worst, below) = self.stance_at(&ws, t);
            penetrations.extend(below);
            if let (Some(w), Some(stance)) = (worst, self.stance()) {
                if stance.moved(&w) {
                    slips.push(w.clone());
                }
                let d = w.displacement;
                if largest
                    .as_ref()
                    .is_none_or(|l| d.is_nan() || d > l.displacement)
                {
                    largest = Some(w);
                }
            }
            let assessment = assess_instant(assessor, self.problem(), &reaction);
            self.joint_angles(t, &mut theta[k * joints..(k + 1) * joints]);
            times.push(t);
            classes.push(assessment.class());
            steps.push(InstantRecord {
                t,
                reaction,
                assessment,
            });
            progress(k + 1, n);
        }
        let intervals = class_intervals(&times, &classes, tolerance, |t| {
            let reaction = self.ground_reaction(&mut ws, t)?;
            Ok(assess_instant(assessor, self.problem(), &reaction).class())
        })?;
        Ok(MotionAnalysis {
            steps,
            theta,
            joints,
            intervals,
            slips,
            largest,
            penetrations,
        })
    }
}
