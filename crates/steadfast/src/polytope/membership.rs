//! Membership in S (§4.3): is a normal-force distribution F_z potentially
//! stable, i.e. can friction balance the tangential load (4.9) with it?
//!
//! Pyramids: the exact zonotope test of [`StableSet`]. The cone: its S lies
//! between the inner pyramid's and the outer pyramid's (pyramid:N ⊂ cone ⊂
//! outer:N); where those two disagree, the SOCP of the tangential problem
//! decides.

use crate::contact::FrictionModel;
use crate::polytope::stable_set::facet_normals;
use crate::polytope::tangential::tangential_witness;
use crate::polytope::{GroundProblem, StableSet};

/// Tolerance of the zonotope test (scaled units).
pub(crate) const MEMBER_TOL: f64 = 1e-9;

/// Faces of the polygons that bracket the cone in membership tests.
pub(crate) const CONE_FACES: usize = crate::contact::friction::ConeBracket::MEMBERSHIP;

/// A membership test for S under one friction model.
#[derive(Clone, Debug)]
pub(crate) enum Membership {
    Pyramid(StableSet),
    Cone { inner: StableSet, outer: StableSet },
}

impl Membership {
    pub(crate) fn new(g: &GroundProblem, model: FrictionModel) -> Self {
        match model {
            FrictionModel::Cone => Membership::Cone {
                inner: StableSet::new(g, FrictionModel::Pyramid { faces: CONE_FACES })
                    .expect("a pyramid has a stable set"),
                outer: StableSet::new(g, FrictionModel::Outer { faces: CONE_FACES })
                    .expect("a pyramid has a stable set"),
            },
            m => Membership::Pyramid(StableSet::new(g, m).expect("a pyramid has a stable set")),
        }
    }

    /// Whether F_z (scaled) ∈ S.
    pub(crate) fn contains(&self, g: &GroundProblem, fz: &[f64]) -> bool {
        match self {
            Membership::Pyramid(s) => s.contains(fz, MEMBER_TOL),
            Membership::Cone { inner, outer } => {
                if inner.contains(fz, MEMBER_TOL) {
                    true
                } else if !outer.contains(fz, MEMBER_TOL) {
                    false
                } else {
                    tangential_witness(g, FrictionModel::Cone, fz).is_some()
                }
            }
        }
    }
}

/// Most entries (rows × n_c) of S's facet table that sampling builds: past
/// it (about 2²⁴ f64, 128 MB; pyramid:4 from n_c ≈ 200, the cone's 32-face
/// bracket from n_c ≈ 40) membership goes per sample to the tangential
/// problem instead. Checked on an upper bound of the rows before anything
/// is allocated.
pub(crate) const MAX_TABLE_ENTRIES: usize = 1 << 24;

/// Entries of the few necessary rows the LP path keeps (about 4 MB).
const NECESSARY_ENTRIES: usize = 1 << 19;

/// Membership in S for Monte Carlo, in memory bounded by
/// [`MAX_TABLE_ENTRIES`]: the facet table where it fits, else per sample the
/// tangential problem (4.9) on the sample's F_z, whose answer is certain or
/// left undecided.
#[derive(Clone, Debug)]
pub(crate) enum Decider {
    /// No tangential load (w_t = 0): λ = 0 balances (4.9) for every
    /// F_z ≥ 0, so every point of V_N is in S, and no sample needs its F_z.
    Free,
    /// The exact table of [`Membership`].
    Table(Membership),
    /// Per sample: some facet rows of S, each a necessary condition (a
    /// failed row proves F_z ∉ S); else the tangential LP's witness,
    /// re-checked; else undecided.
    Lp {
        model: FrictionModel,
        necessary: StableSet,
    },
}

/// An upper bound of the facet table's entries for `model`, without
/// building it: rows ≤ m(m−1)/2 for m generator directions.
fn table_entries(g: &GroundProblem, model: FrictionModel) -> usize {
    let nc = g.len();
    let (gens, tables) = match model {
        FrictionModel::Cone => (CONE_FACES / 2, 2),
        m => (m.faces().unwrap_or(0) / 2, 1),
    };
    let m = nc.saturating_mul(gens);
    m.saturating_mul(m.saturating_sub(1))
        .saturating_div(2)
        .saturating_mul(nc)
        .saturating_mul(tables)
}

impl Decider {
    /// The table when its entries stay within `max_entries`, else the LP
    /// path.
    pub(crate) fn new(g: &GroundProblem, model: FrictionModel, max_entries: usize) -> Self {
        if g.wt.iter().all(|w| *w == 0.0) {
            return Decider::Free;
        }
        if table_entries(g, model) <= max_entries {
            return Decider::Table(Membership::new(g, model));
        }
        // Rows from the generators of a few contacts spread over the set
        // (those of the outer pyramid for the cone: it contains the cone,
        // so its rows are necessary too), as many as NECESSARY_ENTRIES allows.
        let rows_model = match model {
            FrictionModel::Cone => FrictionModel::Outer { faces: CONE_FACES },
            m => m,
        };
        let nc = g.len();
        let gens = rows_model.faces().unwrap_or(0) / 2;
        let budget = (NECESSARY_ENTRIES / nc.max(1)).max(3);
        let mut picked = 1usize;
        while picked < nc && {
            let m = (picked + 1) * gens;
            m * m.saturating_sub(1) / 2 <= budget
        } {
            picked += 1;
        }
        let step = nc / picked;
        let dirs: Vec<[f64; 3]> = (0..picked)
            .flat_map(|s| g.generators(s * step, rows_model))
            .chain([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
            .collect();
        let necessary = StableSet::with_normals(g, rows_model, facet_normals(&dirs));
        Decider::Lp { model, necessary }
    }

    /// The answer for every F_z when it does not depend on F_z (no
    /// tangential load): then the sampler need not write F_z out.
    pub(crate) fn settled(&self) -> Option<bool> {
        matches!(self, Decider::Free).then_some(true)
    }

    /// Whether F_z (scaled) ∈ S: `None` when undecided (the LP found no
    /// witness that survives its re-check, and no row rules F_z out).
    pub(crate) fn decide(&self, g: &GroundProblem, fz: &[f64]) -> Option<bool> {
        match self {
            Decider::Free => Some(true),
            Decider::Table(m) => Some(m.contains(g, fz)),
            Decider::Lp { model, necessary } => {
                if !necessary.contains(fz, MEMBER_TOL) {
                    Some(false)
                } else {
                    tangential_witness(g, *model, fz).map(|_| true)
                }
            }
        }
    }
}
