//! S, the potentially stable part of V_N (§4.3, Fig. 4.12), as an explicit
//! H-polytope in normal-force space.
//!
//! With the normal forces F_z fixed, the tangential wrenches (F_x, F_y, M_z)
//! the contacts can supply under an even-faced pyramid form the zonotope
//! Z(F_z) = Σ_i F_zi μ_i Σ_j [−d_ij, d_ij], d_ij = B_i R_i g_j. Its facet
//! normals are cross products of generator directions, which do not depend
//! on F_z, so w_t ∈ Z(F_z) ⟺ |a·w_t| ≤ Σ_i F_zi h_i(a) for every such a, with
//! h_i(a) = μ_i Σ_j |a·d_ij|: linear in F_z. Taking the cross products of
//! *all* directions (zero normal forces and μ_i = 0 included) keeps the
//! test exact when Z(F_z) is flat or a segment: the directions span R³, so
//! the extra normals pin w_t to the lower-dimensional span.

use std::cell::RefCell;
use std::collections::HashSet;

use crate::contact::FrictionModel;
use crate::ground::problem::{GeometryCache, GroundProblem};
use crate::numerics::vec3::{cross, dot, norm};

/// Most supports h_i(a) (rows × n_c) of a stable set kept for reuse.
const CACHED_MAX: usize = 1 << 15;

/// A stable set's facet normals and supports h_i(a), without the load.
type Rows = (Vec<[f64; 3]>, Vec<f64>);

thread_local! {
    /// The rows of the last geometries (they do not depend on the load:
    /// only the right-hand sides |a·w_t| do).
    static ROWS: RefCell<GeometryCache<Rows>> =
        const { RefCell::new(GeometryCache::new()) };
}

/// The H-representation of S: rows Σ_i F_zi h_i(a) ≥ |a·w_t| (scaled units).
#[derive(Clone, Debug, PartialEq)]
pub struct StableSet {
    /// n_c.
    pub(crate) nc: usize,
    /// h_i(a) for every row, row-major (rows × n_c).
    pub(crate) h: Vec<f64>,
    /// |a·w_t| for every row.
    pub(crate) rhs: Vec<f64>,
    /// The facet normals a (unit).
    pub(crate) normals: Vec<[f64; 3]>,
}

/// Rounds a unit direction, sign-canonicalised, to a hashable key.
fn key(a: [f64; 3]) -> [i64; 3] {
    let s = if a[0].abs() > 1e-12 {
        a[0].signum()
    } else if a[1].abs() > 1e-12 {
        a[1].signum()
    } else {
        a[2].signum()
    };
    a.map(|x| (s * x * 1e9).round() as i64)
}

/// Unit vector, or `None` when (relatively) zero.
fn unit(a: [f64; 3], scale: f64) -> Option<[f64; 3]> {
    let n = norm(a);
    (n > 1e-10 * scale).then(|| a.map(|x| x / n))
}

/// Every contact's zonotope generators under `model`.
fn generators(g: &GroundProblem, model: FrictionModel) -> Vec<Vec<[f64; 3]>> {
    (0..g.len()).map(|i| g.generators(i, model)).collect()
}

/// h_i(a) = μ_i Σ_j |a·d_ij| for every normal a (rows) and contact i.
fn supports(g: &GroundProblem, gens: &[Vec<[f64; 3]>], normals: &[[f64; 3]]) -> Vec<f64> {
    let mut h = Vec::with_capacity(normals.len() * gens.len());
    for a in normals {
        for (i, gi) in gens.iter().enumerate() {
            h.push(g.mu[i] * gi.iter().map(|d| dot(*a, *d).abs()).sum::<f64>());
        }
    }
    h
}

/// Facet normals of every zonotope spanned by (subsets of) `dirs`:
/// deduplicated unit cross products of all pairs.
pub(crate) fn facet_normals(dirs: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let mut seen = HashSet::new();
    let mut units = Vec::new();
    for d in dirs {
        if let Some(u) = unit(*d, 1.0) {
            if seen.insert(key(u)) {
                units.push(u);
            }
        }
    }
    let mut out = Vec::new();
    let mut seen = HashSet::new();
    for (p, a) in units.iter().enumerate() {
        for b in &units[p + 1..] {
            if let Some(c) = unit(cross(*a, *b), 1.0) {
                if seen.insert(key(c)) {
                    out.push(c);
                }
            }
        }
    }
    out
}

impl StableSet {
    /// S for a pyramid model (`pyramid:N` or `outer:N`); `None` for the cone,
    /// whose S is bracketed by the inner and outer pyramids instead.
    ///
    /// The normals and supports depend on the contacts' geometry alone, so
    /// the last few are reused (a motion's instants share one geometry); the
    /// answer is the same, bit for bit, as built afresh.
    pub fn new(g: &GroundProblem, model: FrictionModel) -> Option<Self> {
        model.faces()?;
        let cached = ROWS.with(|c| {
            c.borrow()
                .get(g, model)
                .map(|(normals, h)| (normals.clone(), h.clone()))
        });
        if let Some((normals, h)) = cached {
            return Some(Self::from_rows(g, normals, h));
        }
        let gens = generators(g, model);
        let all: Vec<[f64; 3]> = gens.iter().flatten().copied().collect();
        let normals = facet_normals(&all);
        let h = supports(g, &gens, &normals);
        if h.len() <= CACHED_MAX {
            ROWS.with(|c| c.borrow_mut().put(g, model, (normals.clone(), h.clone())));
        }
        Some(Self::from_rows(g, normals, h))
    }

    /// The rows of S for the facet normals `normals` only: each is a
    /// necessary condition of F_z ∈ S, so a subset of S's normals describes
    /// a superset of S.
    pub(crate) fn with_normals(
        g: &GroundProblem,
        model: FrictionModel,
        normals: Vec<[f64; 3]>,
    ) -> Self {
        let h = supports(g, &generators(g, model), &normals);
        Self::from_rows(g, normals, h)
    }

    /// S from its normals and supports; the right-hand sides |a·w_t| are
    /// the load's.
    fn from_rows(g: &GroundProblem, normals: Vec<[f64; 3]>, h: Vec<f64>) -> Self {
        Self {
            nc: g.len(),
            h,
            rhs: normals.iter().map(|a| dot(*a, g.wt).abs()).collect(),
            normals,
        }
    }

    /// Number of rows (facet normals).
    pub fn rows(&self) -> usize {
        self.rhs.len()
    }

    /// min over rows of Σ_i F_zi h_i(a) − |a·w_t|: ≥ 0 iff friction can
    /// balance the tangential load with these normal forces (scaled units).
    pub fn margin(&self, fz: &[f64]) -> f64 {
        let mut m = f64::INFINITY;
        for (row, r) in self.h.chunks_exact(self.nc).zip(&self.rhs) {
            let s: f64 = row.iter().zip(fz).map(|(h, f)| h * f).sum();
            m = m.min(s - r);
        }
        m
    }

    /// Whether `fz` (scaled) lies in S up to the relative tolerance `tol`.
    pub fn contains(&self, fz: &[f64], tol: f64) -> bool {
        for (row, r) in self.h.chunks_exact(self.nc).zip(&self.rhs) {
            let s: f64 = row.iter().zip(fz).map(|(h, f)| h * f).sum();
            if s < r - tol {
                return false;
            }
        }
        true
    }

    /// The rows' facet normals a (unit, in the tangential load's scaled
    /// coordinates), in the order of [`halfspaces`](Self::halfspaces).
    pub fn normals(&self) -> &[[f64; 3]] {
        &self.normals
    }

    /// The rows as halfspaces c·F_z ≥ r: (h_i(a))_i and |a·w_t|.
    pub fn halfspaces(&self) -> impl Iterator<Item = (&[f64], f64)> {
        self.h.chunks_exact(self.nc).zip(self.rhs.iter().copied())
    }
}
