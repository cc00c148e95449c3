//! Guaranteed stability (§4.3): PS = 100 %, the body is stable for every
//! valid normal-force distribution. S is convex and V_N a polytope, so this
//! holds exactly iff every vertex of V_N, a distribution with at most three
//! loaded contacts, lies in S.
//!
//! Two exact methods:
//!
//! - **Vertices** (n_c ≤ [`VERTEX_METHOD_MAX`]): each vertex is tested
//!   against its own small zonotope: with only the three basis contacts
//!   loaded, the tangential wrench set is spanned by their 3k generators
//!   (which span R³, the basis being non-collinear), so its facet normals
//!   are the cross products of those generators alone: O(k²) normals per
//!   vertex instead of the O(n_c²k²) of the full S. The vertices are listed
//!   as the contact triangles that contain the centre of pressure
//!   (`containing_triangles`), not by trying all C(n_c, 3) triples. The
//!   normals of contact pairs are tabulated only while the table is small
//!   (below [`TABLE_MAX`] entries), otherwise computed per vertex: memory
//!   O(n_c·k).
//! - **Facet LPs** (larger n_c, where V_N has O(n_c³) vertices): each facet
//!   inequality of S minimised over V_N by a 3-row LP, most of them settled
//!   without one by a bound at the centre of pressure (see `facets`).
//!   Memory O(n_c·k); a gravity load needs no LP at all.

use std::cell::RefCell;

mod facets;
mod outcome;

pub use outcome::{Counterexample, Guaranteed, GuaranteedMethod};

use crate::contact::{ContactProblem, FrictionModel};
use crate::error::Result;
use crate::ground::containing_triangles::for_each_vertex_by_angle;
use crate::ground::membership::MEMBER_TOL;
use crate::ground::problem::GeometryCache;
use crate::ground::tangential::{tangential_decision, Tangential};
use crate::ground::valid_normal_forces::Vertex;
use crate::ground::GroundProblem;
use crate::loads::GroundReaction;
use crate::numerics::vec3::{cross, dot, norm};
use crate::stability::unknown::UnknownReason;

/// Largest n_c decided by [`GuaranteedMethod::Vertices`].
pub const VERTEX_METHOD_MAX: usize = 24;

/// Faces of the polygons bracketing the cone in the vertex test.
const CONE_FACES: usize = crate::contact::friction::ConeBracket::VERTEX_TEST;

/// One facet normal of a vertex zonotope, precomputed: its unit direction
/// and the support h_p(a), h_q(a) of its two owner contacts (μ included).
#[derive(Clone, Copy)]
struct Normal {
    a: [f64; 3],
    hp: f64,
    hq: f64,
}

/// Most entries of the lazily filled own-normal support table; above it the
/// supports are computed per vertex instead.
const OWN_TABLE_MAX: usize = 1 << 21;

/// Most facet normals tabulated (pairs and own); above it they are computed
/// per vertex, so memory stays O(n_c·k).
pub const TABLE_MAX: usize = 1 << 18;

/// Per-contact zonotope generators and the facet normals of every pair of
/// contacts (cross products of one generator of each) and of every single
/// contact (pairs of its own generators). A vertex on contacts {i, j, k}
/// needs the normals of (i, j), (i, k), (j, k), i, j and k; only the third
/// contact's support has to be computed per vertex, and often not even that
/// (see [`Table::violation`]).
///
/// Nothing in it depends on the load, so the tables of the last few
/// geometries are kept per thread ([`TABLES`]): the instants of a motion
/// share one.
struct Table {
    nc: usize,
    k: usize,
    dirs: Vec<[f64; 3]>,
    mu: Vec<f64>,
    /// Whether `pair` and `own` hold the normals (else computed per vertex).
    tabulated: bool,
    pair: Vec<Normal>,
    pair_start: Vec<usize>,
    /// The own normals of every contact, contact after contact.
    own: Vec<Normal>,
    /// own[own_start[c]..own_start[c + 1]] are contact c's.
    own_start: Vec<usize>,
    /// h_r(a) of contact r along own normal t at `t * nc + r`, filled on
    /// first use (NaN until then); empty when it would be too large.
    own_support: Vec<f64>,
}

impl Table {
    fn new(g: &GroundProblem, model: FrictionModel) -> Self {
        let nc = g.len();
        let dirs: Vec<[f64; 3]> = (0..nc).flat_map(|i| g.generators(i, model)).collect();
        let k = dirs.len() / nc;
        let normals = nc * k * k.saturating_sub(1) / 2 + nc * nc.saturating_sub(1) / 2 * k * k;
        let tabulated = normals <= TABLE_MAX;
        let mut t = Self {
            nc,
            k,
            dirs,
            mu: g.mu.clone(),
            tabulated,
            pair: Vec::new(),
            pair_start: Vec::new(),
            own: Vec::new(),
            own_start: Vec::new(),
            own_support: Vec::new(),
        };
        if !tabulated {
            return t;
        }
        t.pair = Vec::with_capacity(nc * nc / 2 * k * k);
        t.pair_start = vec![0; nc * nc + 1];
        t.own_start = Vec::with_capacity(nc + 1);
        for i in 0..nc {
            t.own_start.push(t.own.len());
            let own: Vec<Normal> = t.computed_own(i).collect();
            t.own.extend(own);
        }
        t.own_start.push(t.own.len());
        if t.own.len().saturating_mul(nc) <= OWN_TABLE_MAX {
            t.own_support = vec![f64::NAN; t.own.len() * nc];
        }
        for i in 0..nc {
            for j in 0..nc {
                t.pair_start[i * nc + j] = t.pair.len();
                if j <= i {
                    continue;
                }
                let pair: Vec<Normal> = t.computed_pairs(i, j).collect();
                t.pair.extend(pair);
            }
        }
        t.pair_start[nc * nc] = t.pair.len();
        t
    }

    /// The facet normal along `a` (unnormalised) owned by contacts p and q.
    fn normal(&self, a: [f64; 3], p: usize, q: usize) -> Option<Normal> {
        let an = norm(a);
        (an > 1e-10).then(|| {
            let a = a.map(|x| x / an);
            Normal {
                a,
                hp: self.support(p, a),
                hq: self.support(q, a),
            }
        })
    }

    /// h_c(a) = μ_c Σ_j |a·d_cj| per unit normal force.
    #[inline]
    fn support(&self, c: usize, a: [f64; 3]) -> f64 {
        let d = &self.dirs[c * self.k..(c + 1) * self.k];
        self.mu[c] * d.iter().map(|d| dot(a, *d).abs()).sum::<f64>()
    }

    /// h_r along own normal `t` (an index into `own`), from the table when
    /// there is one. The same value as `support(r, own[t].a)`, bit for bit.
    #[inline]
    fn own_support(&mut self, t: usize, r: usize) -> f64 {
        let Some(slot) = self.own_support.get(t * self.nc + r).copied() else {
            return self.support(r, self.own[t].a);
        };
        if !slot.is_nan() {
            return slot;
        }
        let h = self.support(r, self.own[t].a);
        self.own_support[t * self.nc + r] = h;
        h
    }

    fn pair_range(&self, i: usize, j: usize) -> std::ops::Range<usize> {
        let s = i * self.nc + j;
        self.pair_start[s]..self.pair_start[s + 1]
    }

    /// The first of the vertex's facet normals a (unit) with
    /// Σ F h(a) − |a·w_t| < −`MEMBER_TOL` (w_t the scaled tangential load),
    /// in the fixed order: the pair normals of (i, j), (i, k), (j, k), then
    /// the own normals of i, j, k (i < j < k the basis); with that margin.
    /// `None`: the vertex is in S.
    ///
    /// A pair normal's margin is at least F_p h_p + F_q h_q − |a·w_t| (the
    /// third term F_r h_r is ≥ 0, and adding it cannot round the sum
    /// down), so the third contact's support is computed only where that
    /// bound alone does not clear the tolerance: the answer is the same,
    /// bit for bit, as evaluating every normal in full.
    fn violation(&mut self, v: &Vertex, w: [f64; 3]) -> Option<(f64, [f64; 3])> {
        let [i, j, k] = v.support;
        let [fi, fj, fk] = v.forces;
        let below = |m: f64, n: &Normal| (m < -MEMBER_TOL).then_some((m, n.a));
        // (owners p, q with loads, third contact and its load)
        for (p, q, fp, fq, r, fr) in [
            (i, j, fi, fj, k, fk),
            (i, k, fi, fk, j, fj),
            (j, k, fj, fk, i, fi),
        ] {
            let hit = self.first_pair_normal(p, q, |n| {
                let two = fp * n.hp + fq * n.hq;
                let aw = dot(n.a, w).abs();
                if two - aw >= -MEMBER_TOL {
                    return None;
                }
                below((two + fr * self.support(r, n.a)) - aw, n)
            });
            if hit.is_some() {
                return hit;
            }
        }
        for (c, fc, o1, f1, o2, f2) in [
            (i, fi, j, fj, k, fk),
            (j, fj, i, fi, k, fk),
            (k, fk, i, fi, j, fj),
        ] {
            let hit = self.first_own_normal(c, o1, o2, |n, h1, h2| {
                below((fc * n.hp + f1 * h1 + f2 * h2) - dot(n.a, w).abs(), n)
            });
            if hit.is_some() {
                return hit;
            }
        }
        None
    }

    /// The first `Some` of `test` over the pair normals of (p, q), p < q:
    /// from the table, or computed on the spot in the same order (the same
    /// values, bit for bit).
    fn first_pair_normal<R>(
        &self,
        p: usize,
        q: usize,
        test: impl FnMut(&Normal) -> Option<R>,
    ) -> Option<R> {
        if self.tabulated {
            self.pair[self.pair_range(p, q)].iter().find_map(test)
        } else {
            let mut test = test;
            self.computed_pairs(p, q).find_map(|n| test(&n))
        }
    }

    /// The first `Some` of `test(n, h_o1(a), h_o2(a))` over contact c's own
    /// normals, tabulated or computed as [`Table::first_pair_normal`].
    fn first_own_normal<R>(
        &mut self,
        c: usize,
        o1: usize,
        o2: usize,
        mut test: impl FnMut(&Normal, f64, f64) -> Option<R>,
    ) -> Option<R> {
        if self.tabulated {
            for t in self.own_start[c]..self.own_start[c + 1] {
                let (h1, h2) = (self.own_support(t, o1), self.own_support(t, o2));
                if let Some(r) = test(&self.own[t], h1, h2) {
                    return Some(r);
                }
            }
            return None;
        }
        self.computed_own(c)
            .find_map(|n| test(&n, self.support(o1, n.a), self.support(o2, n.a)))
    }

    /// The facet normals of contact pair (p, q): a_st = d_ps × d_qt, s
    /// outer, t inner (the table's order).
    fn computed_pairs(&self, p: usize, q: usize) -> impl Iterator<Item = Normal> + '_ {
        let k = self.k;
        (0..k).flat_map(move |s| {
            (0..k).filter_map(move |t| {
                self.normal(cross(self.dirs[p * k + s], self.dirs[q * k + t]), p, q)
            })
        })
    }

    /// Contact c's own facet normals: a_st = d_cs × d_ct, s < t.
    fn computed_own(&self, c: usize) -> impl Iterator<Item = Normal> + '_ {
        let k = self.k;
        (0..k).flat_map(move |s| {
            (s + 1..k).filter_map(move |t| {
                self.normal(cross(self.dirs[c * k + s], self.dirs[c * k + t]), c, c)
            })
        })
    }
}

/// Whether the body is guaranteed stable (PS = 100 %) on its ground contacts
/// under `reaction`. Errors (`contacts`) when the contacts are not all on
/// one plane with one normal.
pub fn guaranteed_stability(
    problem: &ContactProblem,
    reaction: &GroundReaction,
) -> Result<Guaranteed> {
    let g = GroundProblem::new(problem, reaction)?;
    let model = problem.model();
    if g.len() > VERTEX_METHOD_MAX {
        if let Some(r) = facets::guaranteed(&g, model) {
            return Ok(r);
        }
    }
    Ok(by_vertices(&g, model))
}

/// Most tabulated normals in a table kept for reuse (about 40 bytes each).
const CACHED_NORMALS: usize = 1 << 14;

thread_local! {
    /// The tables of the geometries this thread decided last.
    static TABLES: RefCell<GeometryCache<Table>> = const { RefCell::new(GeometryCache::new()) };
}

/// The table of `g`'s geometry under `model`: the cached one, or built.
fn table(g: &GroundProblem, model: FrictionModel) -> Table {
    TABLES
        .with(|c| c.borrow_mut().take(g, model))
        .unwrap_or_else(|| Table::new(g, model))
}

/// Returns a table to the cache, if it is small enough to keep.
fn keep(g: &GroundProblem, model: FrictionModel, t: Table) {
    if t.tabulated && t.pair.len() + t.own.len() <= CACHED_NORMALS {
        TABLES.with(|c| c.borrow_mut().put(g, model, t));
    }
}

/// [`GuaranteedMethod::Vertices`].
fn by_vertices(g: &GroundProblem, model: FrictionModel) -> Guaranteed {
    by_vertices_with(g, model, |fz| tangential_decision(g, model, fz))
}

/// [`by_vertices`] with the cone's tangential decision given (a test
/// replaces the solver's).
fn by_vertices_with(
    g: &GroundProblem,
    model: FrictionModel,
    mut decide: impl FnMut(&[f64]) -> Option<Tangential>,
) -> Guaranteed {
    let models = match model {
        FrictionModel::Cone => (
            FrictionModel::Pyramid { faces: CONE_FACES },
            Some(FrictionModel::Outer { faces: CONE_FACES }),
        ),
        m => (m, None),
    };
    let mut gens = table(g, models.0);
    let mut outer = models.1.map(|m| table(g, m));
    let w = g.wt;
    let mut checked = 0usize;
    let mut failure: Option<Counterexample> = None;
    let mut undecided = 0usize;
    for_each_vertex_by_angle(g, |v| {
        checked += 1;
        let Some((m, a)) = gens.violation(&v, w) else {
            return true;
        };
        let full = || v.dense(g.len());
        let fail = match &mut outer {
            None => Some((a, m)),
            Some(o) => {
                // The outer polygon contains the cone's disc, so its
                // violated normal separates the cone's load too.
                if let Some((mo, ao)) = o.violation(&v, w) {
                    Some((ao, mo))
                } else {
                    match decide(&full()) {
                        Some(Tangential::Held) => None,
                        Some(Tangential::Separated { a, by }) => Some((a, -by)),
                        // Neither: the search goes on, for a vertex that
                        // fails with evidence.
                        None => {
                            undecided += 1;
                            return true;
                        }
                    }
                }
            }
        };
        match fail {
            None => true,
            // `m`: the (negative) margin along `a`, scaled units.
            Some((a, m)) => {
                failure = Some(Counterexample {
                    normal_forces: g.newtons(&full()),
                    support: v.support,
                    direction: Some(a),
                    shortfall: Some(-m * g.scale),
                });
                false
            }
        }
    });
    keep(g, models.0, gens);
    if let (Some(m), Some(o)) = (models.1, outer) {
        keep(g, m, o);
    }
    let method = GuaranteedMethod::Vertices;
    match failure {
        _ if checked == 0 => Guaranteed::Tips { method },
        Some(counterexample) => Guaranteed::No {
            method,
            vertices_checked: checked,
            counterexample,
        },
        None if undecided > 0 => Guaranteed::Unknown {
            method,
            vertices_checked: checked,
            reason: UnknownReason::ConeVerticesUndecided { undecided, checked },
        },
        None => Guaranteed::Yes {
            method,
            vertices_checked: checked,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{Contact, ContactSet};
    use crate::ground::membership::tests::cone_instance;
    use crate::loads::GroundReaction;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    /// A cone vertex that the tangential problem leaves undecided is no
    /// counterexample: the search goes on, a vertex that fails with
    /// evidence still makes the answer "no", and without one the answer is
    /// unknown (verdict false, no counterexample), never "yes".
    #[test]
    fn an_undecided_cone_vertex_makes_the_answer_unknown_not_no() {
        let mut rng = StdRng::seed_from_u64(0x0dd);
        let (mut unknown, mut still_no, mut reached) = (0, 0, 0);
        for _ in 0..4000 {
            let Some((_, g)) = cone_instance(&mut rng, 4, 0.0) else {
                continue;
            };
            let real = by_vertices(&g, FrictionModel::Cone);
            // Every vertex that reaches the SOCP stays undecided.
            let mut calls = 0;
            let none = by_vertices_with(&g, FrictionModel::Cone, |_| {
                calls += 1;
                None
            });
            if calls == 0 {
                assert_eq!(none, real);
                continue;
            }
            reached += 1;
            match &none {
                Guaranteed::No { counterexample, .. } => {
                    // Found by the outer pyramid's table, with evidence.
                    assert!(counterexample.direction.is_some());
                    still_no += 1;
                }
                Guaranteed::Unknown { .. } => unknown += 1,
                other => panic!("{other:?}"),
            }
        }
        assert!(
            reached > 20 && unknown > 5 && still_no > 5,
            "{reached} {unknown} {still_no}"
        );
    }

    /// The cone's counterexamples carry a direction that re-checks with the
    /// disc's own support, computed here apart from the library's:
    /// |a·w_t| − Σ_i F_zi μ_i ‖(B_i R_i)ᵀa‖ is positive and at least the
    /// shortfall (per load scale), on random cone instances whose vertices
    /// fail between the bracketing pyramids or outside both.
    #[test]
    fn cone_counterexamples_separate_with_the_disc_support() {
        let mut rng = StdRng::seed_from_u64(0xd15c);
        let mut checked = 0;
        for _ in 0..400 {
            let Some((_, g)) = cone_instance(&mut rng, 4, 0.0) else {
                continue;
            };
            let Guaranteed::No {
                counterexample: ce, ..
            } = by_vertices(&g, FrictionModel::Cone)
            else {
                continue;
            };
            let a = ce.direction.expect("a re-checked direction");
            let w = g.tangential_load();
            let dot = |u: [f64; 3]| u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
            let supply: f64 = (0..g.len())
                .map(|i| {
                    let u = [
                        dot(g.tangential_wrench(i, [1.0, 0.0])),
                        dot(g.tangential_wrench(i, [0.0, 1.0])),
                    ];
                    ce.normal_forces[i] / g.scale() * g.mu(i) * u[0].hypot(u[1])
                })
                .sum();
            let gap = dot(w).abs() - supply;
            assert!(gap > 0.0, "{ce:?}: {gap}");
            let shortfall = ce.shortfall.expect("a shortfall") / g.scale();
            // The outer polygon's shortfall is at most the disc's.
            assert!(shortfall <= gap + 1e-12, "{shortfall} > {gap}");
            checked += 1;
        }
        assert!(checked > 100, "{checked}");
    }

    /// The table and the on-the-spot normals give the same first violation,
    /// bit for bit, at every vertex of random instances (the untabulated
    /// path is otherwise only taken on instances too large for a unit test).
    #[test]
    fn tabulated_and_computed_normals_give_the_same_violation() {
        let mut rng = StdRng::seed_from_u64(0x7ab1e);
        let (mut vertices, mut violated) = (0usize, 0usize);
        for _ in 0..800 {
            let n = rng.random_range(3..=9);
            let contacts: Vec<Contact> = (0..n)
                .map(|_| {
                    let mut c = Contact::ground([
                        rng.random_range(0.0..0.05),
                        rng.random_range(0.0..0.05),
                        0.0,
                    ]);
                    if rng.random_bool(0.3) {
                        c.mu = Some(rng.random_range(0.05..1.0));
                    }
                    c
                })
                .collect();
            let Ok(set) = ContactSet::new(&contacts, rng.random_range(0.05..1.0)) else {
                continue;
            };
            let model = [
                FrictionModel::Pyramid { faces: 4 },
                FrictionModel::Pyramid { faces: 8 },
                FrictionModel::Outer { faces: 6 },
            ][rng.random_range(0..3)];
            let Ok(pr) = ContactProblem::new(set, model).with_origin([0.0; 3]) else {
                continue;
            };
            let s = rng.random_range(0.0..0.6);
            let (x, y) = (rng.random_range(0.0..0.05), rng.random_range(0.0..0.05));
            let r = GroundReaction::new(
                [
                    s * rng.random_range(-1.0..1.0),
                    s * rng.random_range(-1.0..1.0),
                    1.0,
                ],
                [y, -x, 0.01 * s * rng.random_range(-1.0..1.0)],
            )
            .unwrap();
            let Ok(g) = GroundProblem::new(&pr, &r) else {
                continue;
            };
            let mut table = Table::new(&g, model);
            if !table.tabulated {
                continue;
            }
            let mut computed = Table::new(&g, model);
            computed.tabulated = false;
            computed.pair.clear();
            computed.own.clear();
            computed.own_support.clear();
            for_each_vertex_by_angle(&g, |v| {
                let a = table.violation(&v, g.wt);
                let b = computed.violation(&v, g.wt);
                assert_eq!(
                    a.map(|(m, a)| (m.to_bits(), a.map(f64::to_bits))),
                    b.map(|(m, a)| (m.to_bits(), a.map(f64::to_bits)))
                );
                vertices += 1;
                violated += usize::from(a.is_some());
                true
            });
        }
        assert!(
            vertices > 1000 && violated > 100 && violated < vertices,
            "{violated} of {vertices}"
        );
    }
}
