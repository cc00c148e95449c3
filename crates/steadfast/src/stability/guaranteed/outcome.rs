//! The answer of guaranteed stability (§4.3, PS = 100 %): the verdict, the
//! method that decided it and, when it fails, a vertex of V_N outside S.
//! Below both methods (`super` and `facets`), which build it.

use serde::Serialize;

/// The answer of [`guaranteed_stability`](super::guaranteed_stability).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Guaranteed {
    /// True iff PS = 100 %: every valid normal-force distribution is stable.
    /// False when V_N is empty (the body tips).
    pub verdict: bool,
    /// A vertex of V_N that friction cannot hold, when there is one: the
    /// first one met (the search stops there, so `vertices_checked` then
    /// counts the vertices examined up to it). Deterministic: the vertices
    /// are met in angular order about the centre of pressure (lexicographic
    /// triples i < j < k where it lies on a contact or on a line through
    /// two), and `direction` is the first violated facet normal in the
    /// order pairs (i, j), (i, k), (j, k), then single contacts i, j, k.
    pub counterexample: Option<Counterexample>,
    /// Vertices of V_N examined.
    pub vertices_checked: usize,
    /// V_N is empty: no normal forces ≥ 0 satisfy (4.22).
    pub valid_normal_forces_empty: bool,
    /// How it was decided; with [`GuaranteedMethod::FacetLps`],
    /// `vertices_checked` counts the LPs solved (each minimum is a vertex).
    pub method: GuaranteedMethod,
    /// Why the answer is unknown, when no vertex failed with evidence but
    /// some (the cone only: between the bracketing pyramids) got neither
    /// re-checked forces nor a re-checked separating direction. `verdict`
    /// is then false, since a guarantee needs proof, and there is no
    /// counterexample.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unknown: Option<String>,
}

/// The method of [`guaranteed_stability`](super::guaranteed_stability) (see
/// the [module docs](super)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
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
pub struct Counterexample {
    /// F_z1 … F_zn, N (zero off the three basis contacts).
    pub normal_forces: Vec<f64>,
    /// The basis contacts (0-based; serialised 1-based, as contacts are
    /// numbered for people: P1 … Pn, like `percentage.plot.independent`).
    #[serde(serialize_with = "one_based_support")]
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
