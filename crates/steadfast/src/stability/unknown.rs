//! Why an answer is unknown: the one reason type of every "unknown" the
//! library reports (a potential-stability verdict, the robustness margin,
//! μ_min, PS, guaranteed stability, a motion instant). An unknown is a
//! computational outcome (the solver stopped, evidence failed its re-check,
//! a limit was met), never bad input, which is an [`Error`](crate::Error).
//!
//! Serialised as its message ([`Display`](fmt::Display)), the sentence the
//! JSON documents have always carried.

use std::fmt;

use serde::{Serialize, Serializer};

/// Why an answer is unknown.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum UnknownReason {
    /// Clarabel stopped with a status that is neither solved nor
    /// infeasible (its `Debug` name, e.g. `MaxIterations`).
    SolverStatus(String),
    /// The conic solver refused the problem as posed (its message).
    SolverSetup(String),
    /// The load's scale is not a finite number.
    LoadTooLarge,
    /// A numerical step of a solver failed (what failed).
    Numerical(&'static str),
    /// The solver's witness forces failed the plain-arithmetic re-check.
    WitnessRejected(String),
    /// The solver's Farkas certificate failed the plain-arithmetic re-check.
    CertificateRejected(String),
    /// The ground load of a motion instant is not finite or outside the
    /// supported range (|F| ≤ `max_force`, |M| ≤ `max_moment`).
    LoadOutOfRange {
        /// F_R, N.
        force: [f64; 3],
        /// M_O, N·m.
        moment: [f64; 3],
        /// Largest supported |F|, N.
        max_force: f64,
        /// Largest supported |M|, N·m.
        max_moment: f64,
    },
    /// Guaranteed stability: some vertices of V_N lie between the cone's
    /// bracketing pyramids, where the tangential SOCP gave neither
    /// re-checked forces nor a re-checked separating direction.
    ConeVerticesUndecided {
        /// Vertices left undecided.
        undecided: usize,
        /// Vertices examined.
        checked: usize,
    },
    /// PS on a zero-volume V_N: its point lies between the cone's
    /// bracketing pyramids, undecided as in
    /// [`UnknownReason::ConeVerticesUndecided`].
    ConePointUndecided,
    /// The grid: some points stayed undecided (between the cone's
    /// bracketing pyramids, no re-checked witness or separating direction).
    GridPointsUndecided {
        /// Points left undecided.
        undecided: usize,
        /// Points of V_N on the grid.
        points: usize,
        /// PS counting the undecided points unstable, then stable, %.
        interval: [f64; 2],
    },
    /// Monte Carlo: some samples stayed undecided (the tangential LP gave
    /// neither a re-checked witness nor a separating direction).
    SamplesUndecided {
        /// Samples left undecided.
        undecided: u64,
        /// Samples drawn.
        samples: u64,
        /// The 95 % interval counting them unstable, then stable, %.
        interval: [f64; 2],
    },
    /// Monte Carlo: V_N has no well-conditioned chart to sample it in.
    NoSamplingChart,
    /// Monte Carlo, many contacts: no contact triangle around the centre of
    /// pressure carries three positive loads.
    NoPositiveTriangle,
    /// Monte Carlo: rejection sampling used its whole budget of draws.
    RejectionBudget {
        /// The budget, draws.
        draws: u64,
    },
    /// The default PS method could not run on these contacts (a limit of
    /// the exact volume, a chart it needs): the error it met.
    MethodLimit(crate::Error),
    /// Independent computations disagree: the potential check (its label)
    /// and the percentage/guaranteed tests.
    Contradiction {
        /// The potential verdict's label.
        potential: &'static str,
    },
}

impl fmt::Display for UnknownReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use UnknownReason as U;
        match self {
            U::SolverStatus(s) => write!(f, "clarabel stopped with status {s}"),
            U::SolverSetup(s) => f.write_str(s),
            U::LoadTooLarge => f.write_str("the load is too large to be represented"),
            U::Numerical(s) => f.write_str(s),
            U::WitnessRejected(e) => write!(f, "the solver's witness failed the re-check: {e}"),
            U::CertificateRejected(e) => {
                write!(f, "the solver's certificate failed the re-check: {e}")
            }
            U::LoadOutOfRange {
                force: [fx, fy, fz],
                moment: [mx, my, mz],
                max_force,
                max_moment,
            } => write!(
                f,
                "the ground load F_R = [{fx:e}, {fy:e}, {fz:e}] N, M_O = [{mx:e}, {my:e}, {mz:e}] N·m \
                 is not finite or outside the supported range (|F| ≤ {max_force:e} N, \
                 |M| ≤ {max_moment:e} N·m): the instant is not judged"
            ),
            U::ConeVerticesUndecided { undecided, checked } => write!(
                f,
                "{undecided} of the {checked} vertices of V_N lie between the cone's bracketing pyramids, and the tangential SOCP gave neither re-checked forces nor a re-checked separating direction there"
            ),
            U::ConePointUndecided => f.write_str(
                "a point of V_N lies between the cone's bracketing pyramids, and the tangential SOCP gave neither a re-checked witness nor a re-checked separating direction",
            ),
            U::GridPointsUndecided {
                undecided,
                points,
                interval: [lo, hi],
            } => write!(
                f,
                "{undecided} of {points} grid points stayed undecided (between the cone's bracketing pyramids, the tangential SOCP gave no re-checked witness or separating direction): PS lies in [{lo:.2}, {hi:.2}] %"
            ),
            U::SamplesUndecided {
                undecided,
                samples,
                interval: [lo, hi],
            } => write!(
                f,
                "{undecided} of {samples} samples stayed undecided (the tangential LP gave neither a re-checked witness nor a re-checked separating direction): PS lies in [{lo:.2}, {hi:.2}] % at 95 %"
            ),
            U::NoSamplingChart => f.write_str("V_N has no well-conditioned chart to sample it in"),
            U::NoPositiveTriangle => f.write_str(
                "no contact triangle found around the centre of pressure with all three loads positive (it is on or near the boundary of the contacts' hull, or V_N is empty): the many-contact sampler needs one",
            ),
            U::RejectionBudget { draws } => write!(
                f,
                "rejection sampling of V_N ran out of {draws} draws: V_N fills too little of its bounding box (or has zero volume)"
            ),
            U::MethodLimit(e) => write!(f, "{e}"),
            U::Contradiction { potential } => write!(
                f,
                "the potential check ({potential}) and the percentage/guaranteed tests disagree"
            ),
        }
    }
}

impl UnknownReason {
    /// Clarabel's status `status`, by its `Debug` name.
    pub(crate) fn status(status: impl fmt::Debug) -> Self {
        UnknownReason::SolverStatus(format!("{status:?}"))
    }
}

impl Serialize for UnknownReason {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// Its schema: the sentence it serialises as.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for UnknownReason {
    fn inline_schema() -> bool {
        true
    }
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "UnknownReason".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "string",
            "description": "Why the answer is unknown, as a sentence (the solver stopped, evidence failed its re-check, a limit was met); never bad input."
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reason serialises as its message, the JSON string it always was.
    #[test]
    fn a_reason_serialises_as_its_message() {
        let r = UnknownReason::ConeVerticesUndecided {
            undecided: 2,
            checked: 7,
        };
        let json = serde_json::to_string(&r).unwrap();
        assert_eq!(json, serde_json::to_string(&r.to_string()).unwrap());
        assert!(json.starts_with("\"2 of the 7 vertices"), "{json}");
        assert_eq!(
            UnknownReason::status(clarabel::solver::SolverStatus::MaxIterations).to_string(),
            "clarabel stopped with status MaxIterations"
        );
    }
}
