//! The motion of a joint, thesis §5.4: the fifth-order polynomial of
//! eq. (5.32)–(5.33), or a trajectory interpolated from (t, q) samples.

use serde::{Deserialize, Serialize};

use crate::error::{
    bounded, finite, Error, Result, MAX_JOINT_ACCELERATION, MAX_JOINT_POSITION, MAX_JOINT_RATE,
};
use crate::limits::MAX_TRAJECTORY_SAMPLES;

/// The supported range of a joint's q (rad), q̇ (rad/s) and q̈ (rad/s²):
/// each within ±[`MAX_JOINT_POSITION`], ±[`MAX_JOINT_RATE`] and
/// ±[`MAX_JOINT_ACCELERATION`] (m, m/s, m/s² for a prismatic joint), so
/// that every term of the Newton–Euler recursion stays a finite number
/// whose size the per-instant load check can judge.
pub(crate) fn check_joint_state(field: &str, j: &JointState) -> Result<()> {
    bounded(&format!("{field}.q"), j.q, MAX_JOINT_POSITION, " rad")?;
    bounded(&format!("{field}.qd"), j.qd, MAX_JOINT_RATE, " rad/s")?;
    bounded(
        &format!("{field}.qdd"),
        j.qdd,
        MAX_JOINT_ACCELERATION,
        " rad/s²",
    )?;
    Ok(())
}

/// True when [`check_joint_state`] accepts `j` (NaN fails every `<=`).
#[inline]
pub(crate) fn joint_state_in_range(j: &JointState) -> bool {
    j.q.abs() <= MAX_JOINT_POSITION
        && j.qd.abs() <= MAX_JOINT_RATE
        && j.qdd.abs() <= MAX_JOINT_ACCELERATION
}

/// The peaks of eq. (5.32) per unit Δ = q_f − q_0: max θ̇ = 15/8 · Δ/t_f
/// (at τ = 1/2) and max |θ̈| = 10/√3 · Δ/t_f² (at τ = 1/2 ∓ √3/6).
const QUINTIC_PEAK_RATE: f64 = 1.875;
const QUINTIC_PEAK_ACCELERATION: f64 = 5.773_502_691_896_258;

/// An error for a derived rate or acceleration outside its range.
fn derived_out_of_range(field: &str, what: &str, x: f64, max: f64, unit: &str) -> Result<()> {
    if x.abs() <= max {
        return Ok(());
    }
    Err(Error::invalid(
        field,
        format!("{what} = {x:e}{unit} is outside the supported range [-{max:e}, {max:e}]{unit}"),
    ))
}

/// A joint's angle q = θ_k(t), rate q̇ and acceleration q̈ at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct JointState {
    /// θ_k, rad.
    pub q: f64,
    /// θ̇_k, rad/s.
    pub qd: f64,
    /// θ̈_k, rad/s².
    pub qdd: f64,
}

/// θ_2(t) = a_0 + a_1 t + … + a_5 t⁵, eq. (5.32), under the boundary
/// conditions (5.33): θ(0) = q_0, θ(t_f) = q_f, zero rate and acceleration at
/// both ends. Before 0 and after t_f the joint rests at q_0 and q_f.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Quintic {
    /// q_0, rad.
    pub q0: f64,
    /// q_f, rad.
    pub qf: f64,
    /// t_f, s (> 0).
    pub t_f: f64,
}

impl Quintic {
    /// Checks the inputs.
    pub fn new(q0: f64, qf: f64, t_f: f64) -> Result<Self> {
        let q = Self { q0, qf, t_f };
        q.validate("trajectory")?;
        Ok(q)
    }

    /// Checks the fields, naming them under `field`.
    pub fn validate(&self, field: &str) -> Result<()> {
        let q0 = bounded(&format!("{field}.q0"), self.q0, MAX_JOINT_POSITION, " rad")?;
        let qf = bounded(&format!("{field}.qf"), self.qf, MAX_JOINT_POSITION, " rad")?;
        let t_f = finite(&format!("{field}.t_f"), self.t_f)?;
        if t_f <= 0.0 {
            return Err(Error::invalid(format!("{field}.t_f"), "must be positive"));
        }
        // θ stays between q_0 and q_f; its rate and acceleration peak inside.
        let dq = qf - q0;
        derived_out_of_range(
            field,
            "the peak rate 15/8·(qf − q0)/t_f",
            QUINTIC_PEAK_RATE * dq / t_f,
            MAX_JOINT_RATE,
            " rad/s",
        )?;
        derived_out_of_range(
            field,
            "the peak acceleration 10/√3·(qf − q0)/t_f²",
            QUINTIC_PEAK_ACCELERATION * dq / t_f / t_f,
            MAX_JOINT_ACCELERATION,
            " rad/s²",
        )
    }

    /// (a_0, …, a_5) of eq. (5.32): a_0 = q_0, a_1 = a_2 = 0,
    /// a_3 = 10Δ/t_f³, a_4 = −15Δ/t_f⁴, a_5 = 6Δ/t_f⁵ with Δ = q_f − q_0.
    pub fn coefficients(&self) -> [f64; 6] {
        let dq = self.qf - self.q0;
        let tf = self.t_f;
        [
            self.q0,
            0.0,
            0.0,
            10.0 * dq / tf.powi(3),
            -15.0 * dq / tf.powi(4),
            6.0 * dq / tf.powi(5),
        ]
    }

    /// θ, θ̇, θ̈ at time `t` (analytic derivatives).
    #[inline]
    pub fn eval(&self, t: f64) -> JointState {
        let dq = self.qf - self.q0;
        if t <= 0.0 {
            return JointState {
                q: self.q0,
                ..Default::default()
            };
        }
        if t >= self.t_f {
            return JointState {
                q: self.qf,
                ..Default::default()
            };
        }
        let tau = t / self.t_f;
        let t2 = tau * tau;
        let t3 = t2 * tau;
        JointState {
            q: self.q0 + dq * t3 * (10.0 - 15.0 * tau + 6.0 * t2),
            qd: dq / self.t_f * 30.0 * t2 * (1.0 - 2.0 * tau + t2),
            qdd: dq / (self.t_f * self.t_f) * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2),
        }
    }
}

/// How a sampled trajectory is interpolated between its samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Piecewise linear: constant rate on each interval, zero acceleration
    /// (the impulses at the samples are not represented).
    Linear,
    /// Natural cubic spline: continuous rate and acceleration, zero
    /// acceleration at the ends.
    Cubic,
}

/// A joint trajectory interpolated from samples (t_j, q_j), t strictly
/// increasing. Outside [t_0, t_last] the joint rests at the end values.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledTrajectory {
    t: Vec<f64>,
    q: Vec<f64>,
    /// Second derivatives at the samples (cubic), zeros (linear).
    m: Vec<f64>,
    interpolation: Interpolation,
}

impl SampledTrajectory {
    /// Builds the trajectory; needs at least two samples with finite values
    /// and strictly increasing times.
    pub fn new(samples: &[(f64, f64)], interpolation: Interpolation) -> Result<Self> {
        if samples.len() < 2 {
            return Err(Error::invalid("samples", "needs at least two samples"));
        }
        if samples.len() > MAX_TRAJECTORY_SAMPLES {
            return Err(Error::invalid(
                "samples",
                format!(
                    "at most {MAX_TRAJECTORY_SAMPLES} samples are supported, got {}",
                    samples.len()
                ),
            ));
        }
        let mut t = Vec::with_capacity(samples.len());
        let mut q = Vec::with_capacity(samples.len());
        for (j, &(tj, qj)) in samples.iter().enumerate() {
            let tj = finite(&format!("samples[{j}].t"), tj)?;
            let qj = bounded(&format!("samples[{j}].q"), qj, MAX_JOINT_POSITION, " rad")?;
            if let Some(&prev) = t.last() {
                if tj <= prev {
                    return Err(Error::invalid(
                        format!("samples[{j}].t"),
                        "times must be strictly increasing",
                    ));
                }
            }
            t.push(tj);
            q.push(qj);
        }
        let m = match interpolation {
            Interpolation::Linear => vec![0.0; t.len()],
            Interpolation::Cubic => natural_spline_moments(&t, &q),
        };
        let trajectory = Self {
            t,
            q,
            m,
            interpolation,
        };
        trajectory.check_range()?;
        Ok(trajectory)
    }

    /// Checks the interpolated θ, θ̇, θ̈ between every two samples against
    /// [`check_joint_state`]'s range, at their exact extremes: θ̈ is linear
    /// on an interval (extreme at its ends), θ̇ quadratic (at its ends or
    /// where θ̈ = 0), θ cubic (at its ends or where θ̇ = 0).
    fn check_range(&self) -> Result<()> {
        for j in 0..self.t.len() - 1 {
            let mut at = [0.0, 1.0, f64::NAN, f64::NAN, f64::NAN];
            if self.interpolation == Interpolation::Cubic {
                let (m0, m1, h) = (self.m[j], self.m[j + 1], self.t[j + 1] - self.t[j]);
                if m0 != m1 {
                    at[2] = m0 / (m0 - m1);
                }
                // θ̇(b) = c0 + c1·b + c2·b², b ∈ [0, 1] the fraction of the
                // interval (from `segment`).
                let c0 = (self.q[j + 1] - self.q[j]) / h - h * m0 / 3.0 - h * m1 / 6.0;
                let c1 = h * m0;
                let c2 = h * (m1 - m0) / 2.0;
                if c2 != 0.0 {
                    let disc = c1 * c1 - 4.0 * c2 * c0;
                    if disc >= 0.0 {
                        at[3] = (-c1 + disc.sqrt()) / (2.0 * c2);
                        at[4] = (-c1 - disc.sqrt()) / (2.0 * c2);
                    }
                } else if c1 != 0.0 {
                    at[3] = -c0 / c1;
                }
            }
            for b in at.into_iter().filter(|b| (0.0..=1.0).contains(b)) {
                let state = self.segment(j, b);
                let limits = [
                    ("θ", state.q, MAX_JOINT_POSITION, " rad"),
                    ("θ̇", state.qd, MAX_JOINT_RATE, " rad/s"),
                    ("θ̈", state.qdd, MAX_JOINT_ACCELERATION, " rad/s²"),
                ];
                for (what, x, max, unit) in limits {
                    // NaN fails `<=` too (an overflowing spline moment).
                    if x.abs() <= max {
                        continue;
                    }
                    let kind = match self.interpolation {
                        Interpolation::Linear => "linear",
                        Interpolation::Cubic => "cubic",
                    };
                    let t = self.t[j] + b * (self.t[j + 1] - self.t[j]);
                    return Err(Error::invalid(
                        format!("samples[{}]", j + 1),
                        format!(
                            "the {kind} interpolation between samples {j} and {} reaches \
                             {what} = {x:e}{unit} at t = {t} s, outside the supported range \
                             [-{max:e}, {max:e}]{unit}",
                            j + 1
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// The interpolation in use.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// θ, θ̇, θ̈ at time `t`.
    #[inline]
    pub fn eval(&self, t: f64) -> JointState {
        let n = self.t.len();
        if t <= self.t[0] {
            return JointState {
                q: self.q[0],
                ..Default::default()
            };
        }
        if t >= self.t[n - 1] {
            return JointState {
                q: self.q[n - 1],
                ..Default::default()
            };
        }
        // Interval j with t_j ≤ t < t_{j+1}.
        let j = self.t.partition_point(|&tj| tj <= t) - 1;
        self.eval_in(j, t)
    }

    /// θ, θ̇, θ̈ on interval j at the fraction b ∈ [0, 1] of it.
    fn segment(&self, j: usize, b: f64) -> JointState {
        let (t0, t1) = (self.t[j], self.t[j + 1]);
        self.eval_in(j, if b >= 1.0 { t1 } else { t0 + b * (t1 - t0) })
    }

    /// The interpolant of interval j (t_j ≤ t ≤ t_{j+1}) at t.
    #[inline]
    fn eval_in(&self, j: usize, t: f64) -> JointState {
        let (t0, t1) = (self.t[j], self.t[j + 1]);
        let (q0, q1) = (self.q[j], self.q[j + 1]);
        let h = t1 - t0;
        match self.interpolation {
            Interpolation::Linear => JointState {
                q: q0 + (q1 - q0) * (t - t0) / h,
                qd: (q1 - q0) / h,
                qdd: 0.0,
            },
            Interpolation::Cubic => {
                let (m0, m1) = (self.m[j], self.m[j + 1]);
                let a = (t1 - t) / h;
                let b = (t - t0) / h;
                JointState {
                    q: a * q0
                        + b * q1
                        + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0,
                    qd: (q1 - q0) / h - (3.0 * a * a - 1.0) * h * m0 / 6.0
                        + (3.0 * b * b - 1.0) * h * m1 / 6.0,
                    qdd: a * m0 + b * m1,
                }
            }
        }
    }
}

/// Second derivatives of the natural cubic spline through (t, q), by the
/// tridiagonal (Thomas) algorithm.
fn natural_spline_moments(t: &[f64], q: &[f64]) -> Vec<f64> {
    let n = t.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        let h0 = t[i] - t[i - 1];
        let h1 = t[i + 1] - t[i];
        let rhs = 6.0 * ((q[i + 1] - q[i]) / h1 - (q[i] - q[i - 1]) / h0);
        let diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        d[i] = (rhs - h0 * d[i - 1]) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

/// The motion of one joint.
#[derive(Clone, Debug, PartialEq)]
pub enum Trajectory {
    /// Eq. (5.32).
    Quintic(Quintic),
    /// Interpolated samples.
    Sampled(SampledTrajectory),
}

impl Trajectory {
    /// θ, θ̇, θ̈ at time `t`.
    #[inline]
    pub fn eval(&self, t: f64) -> JointState {
        match self {
            Trajectory::Quintic(p) => p.eval(t),
            Trajectory::Sampled(s) => s.eval(t),
        }
    }
}

impl From<Quintic> for Trajectory {
    fn from(q: Quintic) -> Self {
        Trajectory::Quintic(q)
    }
}

impl From<SampledTrajectory> for Trajectory {
    fn from(s: SampledTrajectory) -> Self {
        Trajectory::Sampled(s)
    }
}

/// A joint motion as it appears in a scenario file: the quintic of
/// eq. (5.32), or (t, q) samples with their interpolation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TrajectorySpec {
    /// Eq. (5.32) with q_0, q_f, t_f.
    Quintic {
        /// q_0, rad.
        q0: f64,
        /// q_f, rad.
        qf: f64,
        /// t_f, s.
        t_f: f64,
    },
    /// Samples [t, q] (s, rad), t strictly increasing.
    Samples {
        /// The samples.
        samples: Vec<[f64; 2]>,
        /// Linear or cubic.
        interpolation: Interpolation,
    },
}

impl TrajectorySpec {
    /// Checks the input and builds the trajectory.
    pub fn build(&self) -> Result<Trajectory> {
        match self {
            TrajectorySpec::Quintic { q0, qf, t_f } => Ok(Quintic::new(*q0, *qf, *t_f)?.into()),
            TrajectorySpec::Samples {
                samples,
                interpolation,
            } => {
                let s: Vec<(f64, f64)> = samples.iter().map(|p| (p[0], p[1])).collect();
                Ok(SampledTrajectory::new(&s, *interpolation)?.into())
            }
        }
    }
}

/// Evaluates `motion` at `t` into `joints`, one state per trajectory: the
/// first step of both Newton–Euler models' `ground_loads_at`. Errors name
/// `motion` (a count other than `expected`) and `t`.
pub(crate) fn joint_states_at(
    joints: &mut [JointState],
    motion: &[Trajectory],
    expected: usize,
    t: f64,
) -> Result<()> {
    if motion.len() != expected || joints.len() != expected {
        return Err(Error::invalid(
            "motion",
            format!("expected {expected} trajectories"),
        ));
    }
    finite("t", t)?;
    for (j, m) in joints.iter_mut().zip(motion) {
        *j = m.eval(t);
    }
    Ok(())
}
