//! Membership in S (§4.3): is a normal-force distribution F_z potentially
//! stable, i.e. can friction balance the tangential load (4.9) with it?
//!
//! Pyramids: the exact zonotope test of [`StableSet`]. The cone: its S lies
//! between the inner pyramid's and the outer pyramid's (pyramid:N ⊂ cone ⊂
//! outer:N); where those two disagree, the SOCP of the tangential problem
//! decides. The N = 8 and N = 16 pairs are tried first: their tables have a
//! sixteenth and a quarter of the N = 32 pair's rows, and they settle most
//! samples (every pair brackets the cone itself, so the answer does not
//! depend on which one settles it).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

use crate::contact::FrictionModel;
use crate::ground::stable_set::facet_normals;
use crate::ground::tangential::tangential_membership;
use crate::ground::{GroundProblem, StableSet};

/// Tolerance of the zonotope test (scaled units).
pub(crate) const MEMBER_TOL: f64 = 1e-9;

/// Faces of the polygons that bracket the cone in membership tests.
pub(crate) const CONE_FACES: usize = crate::contact::friction::ConeBracket::MEMBERSHIP;
/// Faces of the coarser brackets tried first, coarsest first.
const COARSE_FACES: [usize; 2] = crate::contact::friction::ConeBracket::MEMBERSHIP_COARSE;

/// The stable sets of the inner and the outer pyramid of `faces` faces,
/// which bracket the cone's.
fn bracket(g: &GroundProblem, faces: usize) -> (StableSet, StableSet) {
    let set = |model| StableSet::new(g, model).expect("a pyramid has a stable set");
    (
        set(FrictionModel::Pyramid { faces }),
        set(FrictionModel::Outer { faces }),
    )
}

/// What a bracketing pair (inner, outer) settles: inside the inner
/// pyramid's S is inside the cone's, outside the outer one's is outside.
fn settled(inner: &StableSet, outer: &StableSet, fz: &[f64]) -> Option<bool> {
    if inner.contains(fz, MEMBER_TOL) {
        Some(true)
    } else if !outer.contains(fz, MEMBER_TOL) {
        Some(false)
    } else {
        None
    }
}

/// A membership test for S under one friction model.
#[derive(Clone, Debug)]
pub(crate) enum Membership {
    Pyramid(StableSet),
    Cone {
        /// The coarser brackets (inner, outer), coarsest first.
        coarse: Vec<(StableSet, StableSet)>,
        inner: StableSet,
        outer: StableSet,
    },
}

impl Membership {
    pub(crate) fn new(g: &GroundProblem, model: FrictionModel) -> Self {
        match model {
            FrictionModel::Cone => {
                let (inner, outer) = bracket(g, CONE_FACES);
                Membership::Cone {
                    coarse: COARSE_FACES.map(|faces| bracket(g, faces)).into(),
                    inner,
                    outer,
                }
            }
            m => Membership::Pyramid(StableSet::new(g, m).expect("a pyramid has a stable set")),
        }
    }

    /// Whether F_z (scaled) ∈ S: `None` only for the cone, where F_z lies
    /// between the bracketing pyramids and the tangential SOCP gives
    /// neither a re-checked witness nor a re-checked separating direction.
    pub(crate) fn contains(&self, g: &GroundProblem, fz: &[f64]) -> Option<bool> {
        match self {
            Membership::Pyramid(s) => Some(s.contains(fz, MEMBER_TOL)),
            Membership::Cone {
                coarse,
                inner,
                outer,
            } => coarse
                .iter()
                .find_map(|(i, o)| settled(i, o, fz))
                .or_else(|| settled(inner, outer, fz))
                .or_else(|| tangential_membership(g, FrictionModel::Cone, fz)),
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
#[derive(Debug)]
pub(crate) enum Decider {
    /// No tangential load (w_t = 0): λ = 0 balances (4.9) for every
    /// F_z ≥ 0, so every point of V_N is in S, and no sample needs its F_z.
    Free,
    /// The exact table of [`Membership`].
    Table(Membership),
    /// Per sample: for the cone, the coarse brackets' tables that fit,
    /// coarsest first (either table of a pair settles F_z; the finer ones
    /// are built once [`LAZY_AFTER`] samples got past the coarsest, since
    /// their tables cost more than that many SOCPs); some facet rows of S,
    /// each a necessary condition (a failed row proves F_z ∉ S); else the
    /// tangential LP's witness or separating direction, re-checked; else
    /// undecided.
    Lp {
        model: FrictionModel,
        bracket: Option<Box<(StableSet, StableSet)>>,
        finer: Finer,
        necessary: StableSet,
    },
}

/// Samples that get past the coarsest bracket before the finer ones that
/// fit are built.
const LAZY_AFTER: usize = 256;

/// The finer coarse brackets of the LP path, built on demand.
#[derive(Debug, Default)]
pub(crate) struct Finer {
    /// Their faces (those whose tables fit).
    faces: Vec<usize>,
    /// Samples that got past the eager brackets so far.
    reached: AtomicUsize,
    pairs: OnceLock<Vec<(StableSet, StableSet)>>,
}

impl Finer {
    /// The pairs to try for one more sample: none until [`LAZY_AFTER`]
    /// samples asked.
    fn pairs(&self, g: &GroundProblem) -> &[(StableSet, StableSet)] {
        if self.faces.is_empty() || self.reached.fetch_add(1, Ordering::Relaxed) < LAZY_AFTER {
            return &[];
        }
        self.pairs
            .get_or_init(|| self.faces.iter().map(|&n| bracket(g, n)).collect())
    }
}

/// An upper bound of the facet table's entries for `model`, without
/// building it: rows ≤ m(m−1)/2 for m generator directions.
fn table_entries(g: &GroundProblem, model: FrictionModel) -> usize {
    let nc = g.len();
    let entries = |faces: usize, tables: usize| {
        let m = nc.saturating_mul(faces / 2);
        m.saturating_mul(m.saturating_sub(1))
            .saturating_div(2)
            .saturating_mul(nc)
            .saturating_mul(tables)
    };
    match model {
        FrictionModel::Cone => COARSE_FACES.iter().fold(entries(CONE_FACES, 2), |sum, &n| {
            sum.saturating_add(entries(n, 2))
        }),
        m => entries(m.faces().unwrap_or(0), 1),
    }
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
        // The coarse pairs while their tables together fit: each finer one
        // settles about a quarter of the samples the one before left.
        let mut coarsest = None;
        let mut finer = Finer::default();
        let mut entries = 0usize;
        for faces in COARSE_FACES {
            entries = entries.saturating_add(
                table_entries(g, FrictionModel::Pyramid { faces }).saturating_mul(2),
            );
            if model != FrictionModel::Cone || entries > max_entries {
                break;
            }
            if coarsest.is_none() {
                coarsest = Some(Box::new(bracket(g, faces)));
            } else {
                finer.faces.push(faces);
            }
        }
        Decider::Lp {
            model,
            bracket: coarsest,
            finer,
            necessary,
        }
    }

    /// The answer for every F_z when it does not depend on F_z (no
    /// tangential load): then the sampler need not write F_z out.
    pub(crate) fn settled(&self) -> Option<bool> {
        matches!(self, Decider::Free).then_some(true)
    }

    /// Whether F_z (scaled) ∈ S: `None` when undecided (the LP found
    /// neither a witness nor a separating direction that survives its
    /// re-check, and no row rules F_z out).
    pub(crate) fn decide(&self, g: &GroundProblem, fz: &[f64]) -> Option<bool> {
        match self {
            Decider::Free => Some(true),
            Decider::Table(m) => m.contains(g, fz),
            Decider::Lp {
                model,
                bracket,
                finer,
                necessary,
            } => {
                if let Some((inner, outer)) = bracket.as_deref() {
                    // The finer pairs only once this one left F_z open.
                    let by_brackets = settled(inner, outer, fz)
                        .or_else(|| finer.pairs(g).iter().find_map(|(i, o)| settled(i, o, fz)));
                    if by_brackets.is_some() {
                        return by_brackets;
                    }
                }
                if !necessary.contains(fz, MEMBER_TOL) {
                    Some(false)
                } else {
                    tangential_membership(g, *model, fz)
                }
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::contact::{Contact, ContactProblem, ContactSet};
    use crate::ground::tangential::separation;
    use crate::loads::GroundReaction;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    /// A cone problem on `lo..=12` random ground contacts under a load with
    /// a tangential part of size `s_lo..0.5` per unit F_z (`None`: rejected
    /// as input), with its contact count.
    pub(crate) fn cone_instance(
        rng: &mut StdRng,
        lo: usize,
        s_lo: f64,
    ) -> Option<(usize, GroundProblem)> {
        let n = rng.random_range(lo..=12);
        let contacts: Vec<Contact> = (0..n)
            .map(|_| {
                Contact::ground([
                    rng.random_range(0.0..0.06),
                    rng.random_range(0.0..0.06),
                    0.0,
                ])
            })
            .collect();
        let set = ContactSet::new(&contacts, rng.random_range(0.1..1.0)).ok()?;
        let p = ContactProblem::new(set, FrictionModel::Cone)
            .with_origin([0.0; 3])
            .ok()?;
        let s = rng.random_range(s_lo..0.5);
        let r = GroundReaction::new(
            [
                s * rng.random_range(-1.0..1.0),
                s * rng.random_range(-1.0..1.0),
                1.0,
            ],
            [0.03, -0.03, 0.02 * s * rng.random_range(-1.0..1.0)],
        )
        .unwrap();
        Some((n, GroundProblem::new(&p, &r).ok()?))
    }

    /// The largest scale of w_t that the rows of `s` allow with normal
    /// forces `fz`, and the normal of the row that binds there.
    fn reach(s: &StableSet, fz: &[f64]) -> (f64, [f64; 3]) {
        s.halfspaces()
            .zip(&s.normals)
            .fold((f64::INFINITY, [0.0; 3]), |(t, b), ((h, r), a)| {
                let supply: f64 = h.iter().zip(fz).map(|(h, f)| h * f).sum();
                if r > 0.0 && supply / r < t {
                    (supply / r, *a)
                } else {
                    (t, b)
                }
            })
    }

    /// A random distribution of as much normal force as the load's F_z.
    fn distribution(rng: &mut StdRng, g: &GroundProblem, n: usize) -> Vec<f64> {
        let mut fz: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
        let sum: f64 = fz.iter().sum();
        fz.iter_mut().for_each(|f| *f *= g.b[0] / sum);
        fz
    }

    /// The coarser brackets settle samples without changing any answer: the
    /// cone's membership equals that of the N = 32 bracket and the SOCP
    /// alone, on random contacts, loads and normal-force distributions.
    #[test]
    fn the_coarse_cone_brackets_change_no_answer() {
        let mut rng = StdRng::seed_from_u64(0xc0a5);
        let (mut inside, mut outside, mut by_socp) = (0, 0, 0);
        for _ in 0..200 {
            let Some((n, g)) = cone_instance(&mut rng, 4, 0.0) else {
                continue;
            };
            let m = Membership::new(&g, FrictionModel::Cone);
            let Membership::Cone { inner, outer, .. } = &m else {
                unreachable!()
            };
            for _ in 0..20 {
                let fz = distribution(&mut rng, &g, n);
                let reference = if inner.contains(&fz, MEMBER_TOL) {
                    Some(true)
                } else if !outer.contains(&fz, MEMBER_TOL) {
                    Some(false)
                } else {
                    by_socp += 1;
                    tangential_membership(&g, FrictionModel::Cone, &fz)
                };
                assert_eq!(m.contains(&g, &fz), reference, "{fz:?}");
                match reference {
                    Some(true) => inside += 1,
                    Some(false) => outside += 1,
                    None => {}
                }
            }
        }
        assert!(
            inside > 200 && outside > 200 && by_socp > 0,
            "{inside} {outside} {by_socp}"
        );
    }

    /// Past the table cap the cone keeps the coarse brackets that fit (the
    /// N = 8 pair alone, or with the N = 16 one): every answer it gives is
    /// the exact table's, and it leaves no more samples undecided than the
    /// rows and the SOCP alone.
    #[test]
    fn the_lp_path_with_the_coarse_bracket_agrees_with_the_table() {
        let mut rng = StdRng::seed_from_u64(0x1b5a);
        let (mut decided, mut compared) = (0, 0);
        for _ in 0..40 {
            let Some((n, g)) = cone_instance(&mut rng, 6, 0.05) else {
                continue;
            };
            let pair = |faces| table_entries(&g, FrictionModel::Pyramid { faces }) * 2;
            let both = rng.random_bool(0.5);
            let cap = pair(COARSE_FACES[0]) + if both { pair(COARSE_FACES[1]) } else { 0 };
            let d = Decider::new(&g, FrictionModel::Cone, cap);
            let Decider::Lp {
                necessary,
                bracket,
                finer,
                ..
            } = &d
            else {
                panic!("the table fits under {cap} entries")
            };
            assert!(bracket.is_some());
            assert_eq!(finer.faces.len(), usize::from(both));
            // The finer pairs join in, as they do after LAZY_AFTER samples.
            finer.reached.store(LAZY_AFTER, Ordering::Relaxed);
            let plain = Decider::Lp {
                model: FrictionModel::Cone,
                bracket: None,
                finer: Finer::default(),
                necessary: necessary.clone(),
            };
            let exact = Membership::new(&g, FrictionModel::Cone);
            for _ in 0..10 {
                let fz = distribution(&mut rng, &g, n);
                let (a, b) = (d.decide(&g, &fz), plain.decide(&g, &fz));
                if let (Some(a), Some(e)) = (a, exact.contains(&g, &fz)) {
                    assert_eq!(a, e, "{fz:?}");
                    decided += 1;
                }
                if let (Some(a), Some(b)) = (a, b) {
                    assert_eq!(a, b);
                    compared += 1;
                }
                assert!(a.is_some() || b.is_none(), "the bracket lost an answer");
            }
        }
        assert!(decided > 300 && compared > 300, "{decided} {compared}");
    }

    /// The separating direction's inequality holds for every direction when
    /// w_t is inside: with w_t scaled to just inside the inscribed 32-gon's
    /// S for F_z (so inside the cone's), a·w_t ≤ Σ F_zi μ_i h((B_i R_i)ᵀa)
    /// along the binding facet normal and random unit a. A support that is
    /// too small (μ left out, the disc's norm replaced by the max norm)
    /// breaks it.
    #[test]
    fn no_direction_separates_a_load_friction_can_hold() {
        let mut rng = StdRng::seed_from_u64(0x5e9a);
        let mut tried = 0;
        for _ in 0..200 {
            let Some((n, mut g)) = cone_instance(&mut rng, 4, 0.05) else {
                continue;
            };
            // μ_i on both sides of 1, so that a support off by a factor μ
            // is too small somewhere.
            g.mu.iter_mut()
                .for_each(|m| *m = rng.random_range(0.2..4.0));
            let w0 = g.wt;
            let (inner, _) = bracket(&g, CONE_FACES);
            for _ in 0..10 {
                let fz = distribution(&mut rng, &g, n);
                let (t, binding) = reach(&inner, &fz);
                if !t.is_finite() {
                    continue;
                }
                g.wt = w0.map(|w| w * t * 0.999_999);
                for k in 0..20 {
                    let a = if k == 0 {
                        binding
                    } else {
                        [0; 3].map(|_| rng.random_range(-1.0..1.0))
                    };
                    for model in [FrictionModel::Cone, FrictionModel::Outer { faces: 8 }] {
                        let s = separation(&g, model, &fz, a);
                        assert!(s <= 1e-12, "{s} along {a:?} for {fz:?}");
                    }
                    tried += 1;
                }
                g.wt = w0;
            }
        }
        assert!(tried > 2000, "{tried}");
    }

    /// Between the bracketing 32-gons the SOCP's Farkas direction decides
    /// the samples outside S. Tangential loads are scaled so that each
    /// sample lies in that gap; every answer agrees with the 64-gon pair
    /// (inner ⊂ cone ⊂ outer) wherever that pair decides, and almost no
    /// sample is left undecided.
    #[test]
    fn the_separating_direction_decides_gap_samples_outside_s() {
        let mut rng = StdRng::seed_from_u64(0x6a95);
        let (mut gap, mut separated, mut checked, mut undecided) = (0, 0, 0, 0);
        for _ in 0..200 {
            let Some((n, mut g)) = cone_instance(&mut rng, 4, 0.1) else {
                continue;
            };
            if n > 6 {
                continue;
            }
            let w0 = g.wt;
            let (inner, outer) = bracket(&g, CONE_FACES);
            for _ in 0..5 {
                let fz = distribution(&mut rng, &g, n);
                let (lo, hi) = (reach(&inner, &fz).0, reach(&outer, &fz).0);
                if !(lo.is_finite() && hi > lo * 1.000_01) {
                    continue;
                }
                let t = rng.random_range(lo * 1.000_001..hi * 0.999_999);
                g.wt = w0.map(|w| w * t);
                let (in64, out64) = bracket(&g, 64);
                gap += 1;
                match tangential_membership(&g, FrictionModel::Cone, &fz) {
                    Some(false) => {
                        separated += 1;
                        assert!(!in64.contains(&fz, 0.0), "{fz:?}");
                        checked += usize::from(!out64.contains(&fz, 0.0));
                    }
                    Some(true) => {
                        assert!(out64.contains(&fz, 0.0), "{fz:?}");
                        checked += usize::from(in64.contains(&fz, 0.0));
                    }
                    None => undecided += 1,
                }
                g.wt = w0;
            }
        }
        assert!(
            gap > 100 && separated > 20 && checked > 50 && undecided * 20 <= gap,
            "{gap} gap samples, {separated} separated, {checked} also settled by the 64-gons, {undecided} undecided"
        );
    }
}
