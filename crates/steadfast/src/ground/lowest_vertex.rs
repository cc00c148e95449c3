//! The minimum of a linear function Σ c_i F_zi over V_N (eq. 4.22 with
//! F_zi ≥ 0, eq. 4.6): an LP with only the three rows of (4.22), so a
//! revised simplex with a 3 × 3 basis, O(n_c) work per pivot and O(n_c)
//! memory. Its optimum is a vertex of V_N (a basic feasible solution on
//! three contacts), and its dual gives a lower bound that holds in plain
//! arithmetic: for any y, Σ c_i F_i = y·b + Σ (c_i − y·a_i) F_i ≥ y·b +
//! b₁ · min(0, min_i (c_i − y·a_i)), since Σ F_i = b₁ (row 1 of (4.22)) on
//! all of V_N.
//!
//! A feasible basis is found once (phase 1 with three artificial columns)
//! and every later LP starts from the previous optimum, since only the
//! costs change between them.

use crate::ground::problem::GroundProblem;
use crate::ground::valid_normal_forces::{Vertex, FEAS};
use crate::numerics::solve::det3;

/// Most pivots of one LP before it is given up (never reached in tests: a
/// 3-row LP walks across a few contact triangles).
const MAX_PIVOTS: usize = 20_000;

/// The outcome of phase 1.
pub(crate) enum Start {
    /// V_N is non-empty; the LP is ready.
    Feasible(LowestVertex),
    /// No F_z ≥ 0 satisfies (4.22): the body tips.
    Empty,
    /// The simplex could not settle (contacts on one line, or no progress).
    Failed,
}

/// A minimum over V_N.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Minimum {
    /// The minimising vertex.
    pub(crate) vertex: Vertex,
    /// Σ c_i F_zi at it.
    pub(crate) value: f64,
    /// A lower bound of Σ c_i F_zi on all of V_N from the dual (≤ `value`).
    pub(crate) lower: f64,
}

/// The LP over V_N of one ground problem, with its current basis.
pub(crate) struct LowestVertex {
    cols: Vec<[f64; 3]>,
    b: [f64; 3],
    /// Basis columns: j < n_c a contact, n_c + r the artificial of row r.
    basis: [usize; 3],
    inv: [[f64; 3]; 3],
    x: [f64; 3],
    /// Signs of the artificial columns (b made non-negative).
    sign: [f64; 3],
}

/// The inverse of the 3 × 3 matrix with columns `c`, by cofactors.
fn inverse(c: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let d = det3(c);
    // Also refuses a NaN determinant.
    if d.abs() <= 1e-14 || d.is_nan() {
        return None;
    }
    // inv[r] is row r of the inverse: the cross product of the other two
    // columns over the determinant.
    let cr = |a: [f64; 3], b: [f64; 3]| crate::numerics::vec3::cross(a, b);
    let r0 = cr(c[1], c[2]);
    let r1 = cr(c[2], c[0]);
    let r2 = cr(c[0], c[1]);
    Some([r0, r1, r2].map(|r| r.map(|x| x / d)))
}

fn mul(inv: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    inv.map(|r| r[0] * v[0] + r[1] * v[1] + r[2] * v[2])
}

impl LowestVertex {
    /// Phase 1 on `g`'s normal system.
    pub(crate) fn start(g: &GroundProblem) -> Start {
        let n = g.len();
        let b = g.b;
        let sign = b.map(|x| if x < 0.0 { -1.0 } else { 1.0 });
        let mut lp = Self {
            cols: (0..n).map(|i| g.a_z(i)).collect(),
            b,
            basis: [n, n + 1, n + 2],
            inv: [
                [sign[0], 0.0, 0.0],
                [0.0, sign[1], 0.0],
                [0.0, 0.0, sign[2]],
            ],
            x: [b[0].abs(), b[1].abs(), b[2].abs()],
            sign,
        };
        let phase1 = |j: usize| if j >= n { 1.0 } else { 0.0 };
        let Some(value) = lp.optimise(&phase1) else {
            return Start::Failed;
        };
        let tol = FEAS * (1.0 + b.iter().map(|x| x.abs()).fold(0.0, f64::max));
        if value > tol {
            return Start::Empty;
        }
        // Artificials left in the basis sit at zero: swap in contacts.
        for r in 0..3 {
            if lp.basis[r] < n {
                continue;
            }
            let best = (0..n)
                .filter(|j| !lp.basis.contains(j))
                .map(|j| (j, mul(&lp.inv, lp.cols[j])[r].abs()))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((j, d)) if d > 1e-9 => {
                    if !lp.pivot(r, j) {
                        return Start::Failed;
                    }
                }
                _ => return Start::Failed,
            }
        }
        Start::Feasible(lp)
    }

    fn col(&self, j: usize) -> [f64; 3] {
        let n = self.cols.len();
        if j < n {
            self.cols[j]
        } else {
            let mut e = [0.0; 3];
            e[j - n] = self.sign[j - n];
            e
        }
    }

    /// Replaces basis entry `r` by column `j`; false when the new basis is
    /// singular.
    fn pivot(&mut self, r: usize, j: usize) -> bool {
        let mut basis = self.basis;
        basis[r] = j;
        let Some(inv) = inverse(basis.map(|k| self.col(k))) else {
            return false;
        };
        self.basis = basis;
        self.inv = inv;
        // x recomputed from b (no drift); rounding below zero is clipped.
        self.x = mul(&inv, self.b).map(|v| v.max(0.0));
        true
    }

    /// Phase-2 simplex (Dantzig pricing, Bland's rule after a stall) for
    /// costs `c` (artificials included in phase 1); the optimal value.
    fn optimise(&mut self, c: &dyn Fn(usize) -> f64) -> Option<f64> {
        let n = self.cols.len();
        let cmax = (0..n).map(|j| c(j).abs()).fold(1e-300, f64::max);
        let eps = 1e-12 * cmax;
        let mut last = f64::INFINITY;
        let mut stalls = 0usize;
        for _ in 0..MAX_PIVOTS {
            let cb = self.basis.map(c);
            // y = c_B B⁻¹.
            let y = [0, 1, 2].map(|k| (0..3).map(|r| cb[r] * self.inv[r][k]).sum::<f64>());
            let value: f64 = (0..3).map(|r| cb[r] * self.x[r]).sum();
            if value < last - eps {
                stalls = 0;
            } else {
                stalls += 1;
            }
            last = last.min(value);
            let bland = stalls > 10;
            let mut enter = None;
            let mut best = -eps;
            for (j, a) in self.cols.iter().enumerate() {
                let r = c(j) - (y[0] * a[0] + y[1] * a[1] + y[2] * a[2]);
                if r < best {
                    enter = Some(j);
                    if bland {
                        break;
                    }
                    best = r;
                }
            }
            let Some(j) = enter else {
                return Some(value);
            };
            let d = mul(&self.inv, self.cols[j]);
            let mut leave = None;
            let mut theta = f64::INFINITY;
            for (r, &dr) in d.iter().enumerate() {
                if dr > 1e-12 {
                    let t = self.x[r] / dr;
                    let tie =
                        t == theta && leave.is_some_and(|l: usize| self.basis[r] < self.basis[l]);
                    if t < theta || tie {
                        theta = t;
                        leave = Some(r);
                    }
                }
            }
            // V_N is bounded (Σ F_i = b₁), so some entry limits the step.
            let r = leave?;
            if !self.pivot(r, j) {
                return None;
            }
        }
        None
    }

    /// min Σ c_i F_zi over V_N (`c` has n_c entries), with its vertex and
    /// the dual lower bound; `None` if the simplex did not settle.
    pub(crate) fn minimise(&mut self, c: &[f64]) -> Option<Minimum> {
        let n = self.cols.len();
        let value = self.optimise(&|j| if j < n { c[j] } else { 0.0 })?;
        let cb = self.basis.map(|j| c[j]);
        let y = [0, 1, 2].map(|k| (0..3).map(|r| cb[r] * self.inv[r][k]).sum::<f64>());
        let low = self
            .cols
            .iter()
            .zip(c)
            .map(|(a, cj)| cj - (y[0] * a[0] + y[1] * a[1] + y[2] * a[2]))
            .fold(0.0, f64::min);
        let lower = y[0] * self.b[0] + y[1] * self.b[1] + y[2] * self.b[2] + self.b[0] * low;
        Some(Minimum {
            vertex: self.vertex(),
            value,
            lower: lower.min(value),
        })
    }

    /// The current basic solution as a vertex (contacts sorted).
    pub(crate) fn vertex(&self) -> Vertex {
        let mut s: [(usize, f64); 3] = [0, 1, 2].map(|r| (self.basis[r], self.x[r]));
        s.sort_unstable_by_key(|e| e.0);
        Vertex {
            support: s.map(|e| e.0),
            forces: s.map(|e| e.1),
        }
    }
}
