//! steadfast-sim: the physics cross-check that ADAMS simulations gave the
//! thesis (§6.5 compares its analysis with them), done with the rapier
//! engine (`rapier3d-f64`).
//!
//! [`simulate_static`] puts one rigid body on its contact points under the
//! scenario's loads; [`simulate_motion`] builds the passive body system as a
//! free rigid body on the ground, carrying the active body systems by
//! revolute joints driven along θ(t). Both report the passive body's
//! displacement, rotation and tilt, and an [`Outcome`]. [`agreement`]
//! compares that with the analysis instant by instant. What rapier's contact
//! model does, and where it cannot settle a verdict, is in `docs/simulate.md`.
#![deny(missing_docs)]

mod agree;
mod scene;

pub use agree::{agreement, Agreement, InstantAgreement, Judgement};
pub use scene::{
    simulate_motion, simulate_motion_with_progress, simulate_static, simulate_static_with_progress,
};

use serde::Serialize;

/// Engine settings and outcome thresholds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct SimSettings {
    /// Simulated time, s (static scenarios; a motion runs over its t_f).
    pub duration: f64,
    /// Time step, s (1/480 by default: at 1/60 near-limit loads creep).
    pub dt: f64,
    /// Solver iterations per step.
    pub solver_iterations: usize,
    /// Radius of the ball collider at each contact point, m.
    pub contact_radius: f64,
    /// rapier's length unit, m: its slop and prediction distance scale with
    /// it (the defaults are for metre-sized bodies; the cubes are 6 cm).
    pub length_unit: f64,
    /// rapier's friction model (Coulomb: one cone per contact point).
    pub friction: EngineFriction,
    /// Thresholds of the [`Outcome`].
    pub thresholds: Thresholds,
}

/// rapier's two friction models (`FrictionModel` of its integration
/// parameters; docs/simulate.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum EngineFriction {
    /// One isotropic cone per contact point: |f_t| ≤ μ f_n (the thesis'
    /// model, eq. 4.14).
    #[default]
    Coulomb,
    /// rapier's default: one friction constraint per group of contacts of a
    /// manifold plus a twist constraint, capped separately. Kept only to
    /// show why it is not used.
    Simplified,
}

/// When a body counts as moved.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Thresholds {
    /// Horizontal displacement of the mass centre, m.
    pub displacement_m: f64,
    /// Rotation angle of the body from its start pose, degrees.
    pub rotation_deg: f64,
    /// Tilt: the angle between the body's vertical axis and the world's, degrees.
    pub tilt_deg: f64,
}

impl Default for Thresholds {
    fn default() -> Self {
        Self {
            displacement_m: 1e-3,
            rotation_deg: 0.5,
            tilt_deg: 0.5,
        }
    }
}

/// Largest number of time steps one run may take (checked before anything
/// is allocated). Measured (release build, 2-core VM): a step of a thesis
/// case (one to five bodies, four or five contacts) takes 46–58 µs of CPU,
/// so 10⁶ steps are about a minute (docs/simulate.md).
pub const MAX_STEPS: f64 = 1e6;

/// Largest steps × (bodies + contact points) of one run: a step costs
/// rapier about 6–10 µs per body or contact ball (a thesis case 46–58 µs,
/// the 1 024-contact grid 6.5 ms), so this too is about a minute, whatever
/// the scene's size.
pub const MAX_STEP_WORK: f64 = 1e7;

/// Smallest time step, s: below it a second of simulated time is more than
/// [`MAX_STEPS`] steps.
pub const DT_MIN: f64 = 1e-6;

/// Largest time step, s: rapier's soft contacts are springs of 30 Hz
/// (60 Hz against the ground), which a step of 0.1 s already under-samples
/// by 3–6×; rapier itself only needs dt > 0 (its default is 1/60 s).
pub const DT_MAX: f64 = 0.1;

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            duration: 1.0,
            dt: 1.0 / 480.0,
            solver_iterations: 8,
            contact_radius: 1e-3,
            length_unit: 0.01,
            friction: EngineFriction::Coulomb,
            thresholds: Thresholds::default(),
        }
    }
}

impl SimSettings {
    /// Checks every field; errors name it.
    pub fn validate(&self) -> steadfast::Result<()> {
        let pos = |f: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(steadfast::Error::invalid(
                    f,
                    format!("must be finite and > 0, got {v}"),
                ))
            }
        };
        pos("duration", self.duration)?;
        pos("dt", self.dt)?;
        if !(DT_MIN..=DT_MAX).contains(&self.dt) {
            return Err(steadfast::Error::invalid(
                "dt",
                format!("must be within {DT_MIN:e} … {DT_MAX} s, got {} s", self.dt),
            ));
        }
        pos("contact_radius", self.contact_radius)?;
        pos("length_unit", self.length_unit)?;
        pos("thresholds.displacement_m", self.thresholds.displacement_m)?;
        pos("thresholds.rotation_deg", self.thresholds.rotation_deg)?;
        pos("thresholds.tilt_deg", self.thresholds.tilt_deg)?;
        if self.solver_iterations == 0 || self.solver_iterations > 1000 {
            return Err(steadfast::Error::invalid(
                "solver_iterations",
                format!("must be 1–1000, got {}", self.solver_iterations),
            ));
        }
        Ok(())
    }

    /// The steps over `duration` (the static run's, or the motion's t_f,
    /// named by `what` in the error) of a scene of `colliders` bodies and
    /// contact balls: dt must be below `duration`, the steps within
    /// [`MAX_STEPS`] and steps × colliders within [`MAX_STEP_WORK`].
    pub(crate) fn steps(
        &self,
        duration: f64,
        what: &str,
        colliders: usize,
    ) -> steadfast::Result<usize> {
        // One step would report the body's pose at t = dt, past the run
        // (both are finite: `validate` and the time grid checked them).
        if self.dt >= duration {
            return Err(steadfast::Error::invalid(
                "dt",
                format!("must be below {what} ({duration} s), got {} s", self.dt),
            ));
        }
        let n = (duration / self.dt).ceil();
        if n.is_nan() || n > MAX_STEPS {
            return Err(steadfast::Error::invalid(
                "duration",
                format!(
                    "{duration} s at dt = {} s is {n} steps, more than the limit {MAX_STEPS} \
                     (about a minute of rapier)",
                    self.dt
                ),
            ));
        }
        let work = n * colliders as f64;
        if work > MAX_STEP_WORK {
            return Err(steadfast::Error::invalid(
                "duration",
                format!(
                    "{duration} s at dt = {} s is {n} steps of {colliders} bodies and contact \
                     points = {work:e}, more than the limit {MAX_STEP_WORK:e} (about a minute \
                     of rapier): shorten the run or take a larger dt",
                    self.dt
                ),
            ));
        }
        Ok(n as usize)
    }
}

/// Moved or stayed, by the [`Thresholds`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// Some threshold was exceeded.
    Moved,
    /// None was.
    Stayed,
}

impl Outcome {
    /// "moved" or "stayed".
    pub fn label(&self) -> &'static str {
        match self {
            Outcome::Moved => "moved",
            Outcome::Stayed => "stayed",
        }
    }
}

/// The passive body at one instant, relative to its start pose.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Sample {
    /// t, s.
    pub t: f64,
    /// Horizontal displacement of the mass centre, m.
    pub displacement_m: f64,
    /// Vertical displacement of the mass centre, m (negative: sinking into
    /// the soft contacts, or tipping).
    pub vertical_m: f64,
    /// Rotation angle from the start pose, degrees.
    pub rotation_deg: f64,
    /// Tilt of the body's vertical axis, degrees.
    pub tilt_deg: f64,
    /// Largest deviation of a driven joint from θ_k(t), degrees (0 for a
    /// static scenario).
    pub tracking_error_deg: f64,
}

/// The result of one run.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Simulation {
    /// "moved" or "stayed".
    pub outcome: Outcome,
    /// Largest horizontal displacement over the run, m.
    pub max_displacement_m: f64,
    /// Largest rotation over the run, degrees.
    pub max_rotation_deg: f64,
    /// Largest tilt over the run, degrees.
    pub max_tilt_deg: f64,
    /// Largest joint tracking error over the run, degrees.
    pub max_tracking_error_deg: f64,
    /// The first time a threshold was exceeded, s.
    pub moved_at: Option<f64>,
    /// The samples: the scenario's grid instants for a motion, every
    /// `duration / 20` for a static scenario.
    pub samples: Vec<Sample>,
    /// The settings of the run.
    pub settings: SimSettings,
}

impl Thresholds {
    /// Whether `s` exceeds a threshold.
    pub fn exceeded(&self, s: &Sample) -> bool {
        s.displacement_m > self.displacement_m
            || s.rotation_deg > self.rotation_deg
            || s.tilt_deg > self.tilt_deg
    }
}
