//! The answer of guaranteed stability (§4.3, PS = 100 %): the verdict, the
//! method that decided it and, when it fails, a vertex of V_N outside S.
//! Below both methods (`super` and `facets`), which build it.

use serde::Serialize;

use crate::stability::unknown::UnknownReason;

/// The answer of [`guaranteed_stability`](super::guaranteed_stability): one of four outcomes, each with
/// only what belongs to it.
///
/// Serialised (by hand, the document `check --format json` has always
/// printed) as `{verdict, counterexample, vertices_checked,
/// valid_normal_forces_empty, method, unknown?}`: `verdict` true only for
/// [`Guaranteed::Yes`].
#[derive(Clone, Debug, PartialEq)]
pub enum Guaranteed {
    /// PS = 100 %: every valid normal-force distribution is stable.
    Yes {
        /// How it was decided.
        method: GuaranteedMethod,
        /// Vertices of V_N examined (with [`GuaranteedMethod::FacetLps`],
        /// the LPs solved: each minimum is a vertex; 0 when none was
        /// needed).
        vertices_checked: usize,
    },
    /// A vertex of V_N that friction cannot hold.
    No {
        /// How it was decided.
        method: GuaranteedMethod,
        /// Vertices examined up to the counterexample (the search stops
        /// there).
        vertices_checked: usize,
        /// The first failing vertex met. Deterministic: the vertices are
        /// met in angular order about the centre of pressure (lexicographic
        /// triples i < j < k where it lies on a contact or on a line
        /// through two), and `direction` is the first violated facet normal
        /// in the order pairs (i, j), (i, k), (j, k), then single contacts
        /// i, j, k.
        counterexample: Counterexample,
    },
    /// V_N is empty: no normal forces ≥ 0 satisfy (4.22); the body tips.
    Tips {
        /// How it was decided.
        method: GuaranteedMethod,
    },
    /// No vertex failed with evidence, but some (the cone only: between
    /// the bracketing pyramids) got neither re-checked forces nor a
    /// re-checked separating direction; a guarantee needs proof.
    Unknown {
        /// How it was decided.
        method: GuaranteedMethod,
        /// Vertices of V_N examined.
        vertices_checked: usize,
        /// Why.
        reason: UnknownReason,
    },
}

impl Guaranteed {
    /// True iff PS = 100 % was proved ([`Guaranteed::Yes`]).
    pub fn is_guaranteed(&self) -> bool {
        matches!(self, Guaranteed::Yes { .. })
    }

    /// The answer as a boolean when it is one: `Some(true)` for
    /// [`Guaranteed::Yes`], `Some(false)` for [`Guaranteed::No`] and
    /// [`Guaranteed::Tips`], `None` when unknown.
    pub fn decided(&self) -> Option<bool> {
        match self {
            Guaranteed::Yes { .. } => Some(true),
            Guaranteed::No { .. } | Guaranteed::Tips { .. } => Some(false),
            Guaranteed::Unknown { .. } => None,
        }
    }

    /// The counterexample of [`Guaranteed::No`].
    pub fn counterexample(&self) -> Option<&Counterexample> {
        match self {
            Guaranteed::No { counterexample, .. } => Some(counterexample),
            _ => None,
        }
    }

    /// Why the answer is unknown ([`Guaranteed::Unknown`]).
    pub fn unknown(&self) -> Option<&UnknownReason> {
        match self {
            Guaranteed::Unknown { reason, .. } => Some(reason),
            _ => None,
        }
    }

    /// V_N is empty ([`Guaranteed::Tips`]).
    pub fn tips(&self) -> bool {
        matches!(self, Guaranteed::Tips { .. })
    }

    /// Vertices of V_N examined (0 when the body tips).
    pub fn vertices_checked(&self) -> usize {
        match self {
            Guaranteed::Yes {
                vertices_checked, ..
            }
            | Guaranteed::No {
                vertices_checked, ..
            }
            | Guaranteed::Unknown {
                vertices_checked, ..
            } => *vertices_checked,
            Guaranteed::Tips { .. } => 0,
        }
    }

    /// How it was decided.
    pub fn method(&self) -> GuaranteedMethod {
        match self {
            Guaranteed::Yes { method, .. }
            | Guaranteed::No { method, .. }
            | Guaranteed::Tips { method }
            | Guaranteed::Unknown { method, .. } => *method,
        }
    }
}

/// Guaranteed stability (thesis §4.3): whether every valid normal-force
/// distribution (all of V_N) is stable. Serialised form of [`Guaranteed`].
#[derive(Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct GuaranteedWire<'a> {
    /// True when guaranteed stable: every vertex of V_N lies in S.
    verdict: bool,
    /// When not guaranteed: a vertex of V_N outside S.
    counterexample: Option<&'a Counterexample>,
    /// How many vertices of V_N were tested (or facets minimised).
    vertices_checked: usize,
    /// True when V_N is empty: no valid normal forces, the body tips.
    valid_normal_forces_empty: bool,
    /// How it was decided.
    method: GuaranteedMethod,
    /// Why it is unknown, when it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    unknown: Option<&'a UnknownReason>,
}

impl Serialize for Guaranteed {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        GuaranteedWire {
            verdict: self.is_guaranteed(),
            counterexample: self.counterexample(),
            vertices_checked: self.vertices_checked(),
            valid_normal_forces_empty: self.tips(),
            method: self.method(),
            unknown: self.unknown(),
        }
        .serialize(s)
    }
}

/// Its schema: that of the document it serialises as.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for Guaranteed {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Guaranteed".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        GuaranteedWire::json_schema(g)
    }
}

/// The method of [`guaranteed_stability`](super::guaranteed_stability) (see
/// the [module docs](super)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum GuaranteedMethod {
    /// Every vertex of V_N tested against its zonotope.
    Vertices,
    /// Every facet inequality of S minimised over V_N.
    FacetLps,
}

/// Contact indices as people number them, 1 … n_c.
fn one_based_support<S: serde::Serializer>(
    v: &[usize; 3],
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|i| i + 1))
}

/// A valid normal-force distribution (a vertex of V_N) outside S.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Counterexample {
    /// F_z1 … F_zn, N (zero off the three basis contacts).
    pub normal_forces: Vec<f64>,
    /// The basis contacts (0-based; serialised 1-based, as contacts are
    /// numbered for people: P1 … Pn, like `percentage.plot.independent`).
    #[serde(serialize_with = "one_based_support")]
    #[cfg_attr(feature = "schema", schemars(
        description = "The three basis contacts of the vertex, numbered 1 … n_c (P1 … Pn), like `percentage.plot.independent`.",
        extend("items" = { "type": "integer", "minimum": 1 })
    ))]
    pub support: [usize; 3],
    /// A unit direction a in (F_x, F_y, M_z/L) with |a·w_t| > Σ_i F_zi h_i(a),
    /// h_i the support of contact i's friction polygon (the disc for the
    /// cone: a violated facet of the outer pyramid, or the SOCP's Farkas
    /// direction, re-checked). Always given by this version; an `Option`
    /// for the serialised form's sake.
    pub direction: Option<[f64; 3]>,
    /// |a·w_t| − Σ_i F_zi h_i(a), N: how far the tangential load is beyond
    /// what friction can supply along a.
    pub shortfall: Option<f64>,
}
