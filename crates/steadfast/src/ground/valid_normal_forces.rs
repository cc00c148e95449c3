//! V_N, the set of valid normal forces, eq. (4.22) with F_zi ≥ 0 (4.6): an
//! n_z = n_c − 3 dimensional polytope, described in a chart of independent
//! normal forces f_z (eq. 4.24) or by its vertices, the basic feasible
//! solutions with at most 3 loaded contacts.

use crate::error::{Error, Result};
use crate::ground::problem::GroundProblem;
use crate::numerics::solve::{det3, solve3};

/// Relative tolerance for feasibility of a normal force (scaled units).
pub(crate) const FEAS: f64 = 1e-12;

/// A chart of V_N: the independent normal forces f_z = (F_zj)_{j∈J} of
/// §4.3; the three dependent ones are solved from (4.22),
/// F_D = A_D⁻¹ (b₁ − A_J f_z), so F_z = F₀ + N f_z. F₀, N and |det A_D|
/// are read through [`Chart::offset`], [`Chart::column`] and [`Chart::det`].
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// J, the independent contacts (0-based), in order.
    pub independent: Vec<usize>,
    /// D, the three solved contacts.
    pub dependent: [usize; 3],
    /// F₀ (scaled), n_c entries.
    pub(crate) f0: Vec<f64>,
    /// N's columns, one per independent force, n_c entries each.
    pub(crate) cols: Vec<Vec<f64>>,
    /// |det A_D| (scaled).
    pub(crate) det: f64,
}

impl Chart {
    /// The chart with independent forces `independent` (0-based); `None`
    /// takes the thesis' choice F_z4 … F_zn (F_z1, F_z2, F_z3 solved, Case 1).
    /// Errors name `independent`.
    pub fn new(g: &GroundProblem, independent: Option<&[usize]>) -> Result<Self> {
        let nc = g.len();
        let field = "independent";
        let indep: Vec<usize> = match independent {
            Some(j) => j.to_vec(),
            None => (3..nc).collect(),
        };
        if indep.len() + 3 != nc {
            return Err(Error::invalid(
                field,
                format!(
                    "must name n_c − 3 = {} contacts, got {}",
                    nc.saturating_sub(3),
                    indep.len()
                ),
            ));
        }
        let mut used = vec![false; nc];
        for &j in &indep {
            if j >= nc || used[j] {
                return Err(Error::invalid(
                    field,
                    format!(
                        "contact {} is out of range or repeated (contacts are numbered 1 … {nc})",
                        j + 1
                    ),
                ));
            }
            used[j] = true;
        }
        let dep: Vec<usize> = (0..nc).filter(|i| !used[*i]).collect();
        let dependent = [dep[0], dep[1], dep[2]];
        let a = dependent.map(|i| g.a_z(i));
        let det = det3(a).abs();
        let solve = |b: [f64; 3]| solve3(a, b);
        let Some(fd) = solve(g.b) else {
            return Err(Error::invalid(
                field,
                format!(
                    "the solved contacts P{}, P{}, P{} are collinear: (4.22) cannot be solved for them",
                    dependent[0] + 1,
                    dependent[1] + 1,
                    dependent[2] + 1
                ),
            ));
        };
        let mut f0 = vec![0.0; nc];
        for (k, &i) in dependent.iter().enumerate() {
            f0[i] = fd[k];
        }
        let cols = indep
            .iter()
            .map(|&j| {
                let x = solve(g.a_z(j)).unwrap_or([0.0; 3]);
                let mut c = vec![0.0; nc];
                c[j] = 1.0;
                for (k, &i) in dependent.iter().enumerate() {
                    c[i] = -x[k];
                }
                c
            })
            .collect();
        Ok(Self {
            independent: indep,
            dependent,
            f0,
            cols,
            det,
        })
    }

    /// n_z.
    pub fn dim(&self) -> usize {
        self.cols.len()
    }

    /// F₀ (scaled, n_c entries): F_z at the chart's origin f_z = 0.
    pub fn offset(&self) -> &[f64] {
        &self.f0
    }

    /// Column k of N (n_c entries): ∂F_z/∂f_k.
    pub fn column(&self, k: usize) -> &[f64] {
        &self.cols[k]
    }

    /// |det A_D| (scaled): how well the solved contacts D are conditioned.
    pub fn det(&self) -> f64 {
        self.det
    }

    /// F_z (scaled) at chart point f_z.
    pub fn forces(&self, f: &[f64]) -> Vec<f64> {
        let mut out = self.f0.clone();
        for (c, x) in self.cols.iter().zip(f) {
            for (o, ci) in out.iter_mut().zip(c) {
                *o += ci * x;
            }
        }
        out
    }

    /// The F-space halfspace c·F_z ≥ r as g·f_z ≤ h in the chart.
    pub(crate) fn pull_back(&self, c: &[f64], r: f64) -> (Vec<f64>, f64) {
        let dot = |u: &[f64]| u.iter().zip(c).map(|(a, b)| a * b).sum::<f64>();
        (
            self.cols.iter().map(|col| -dot(col)).collect(),
            dot(&self.f0) - r,
        )
    }

    /// V_N's rows F_zi ≥ 0 in the chart.
    pub(crate) fn vn_halfspaces(&self) -> Vec<(Vec<f64>, f64)> {
        let nc = self.f0.len();
        (0..nc)
            .map(|i| {
                let mut e = vec![0.0; nc];
                e[i] = 1.0;
                self.pull_back(&e, 0.0)
            })
            .collect()
    }
}

/// A vertex of V_N: a basic feasible solution of (4.22), F_z zero except on
/// three non-collinear contacts (some of which may carry zero load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// The basis: three contacts, not on one line.
    pub support: [usize; 3],
    /// Their normal forces (scaled), all ≥ 0.
    pub forces: [f64; 3],
}

impl Vertex {
    /// The vertex as a dense F_z vector of `nc` normal forces (scaled):
    /// zero off the support.
    pub fn dense(&self, nc: usize) -> Vec<f64> {
        let mut f = vec![0.0; nc];
        for (k, &i) in self.support.iter().enumerate() {
            f[i] = self.forces[k];
        }
        f
    }
}

/// The best-conditioned choice of the three dependent contacts D of a chart:
/// the triple maximising |det A_D|·Π_{i∈D} weight(i) among those with
/// |det A_D| ≥ `min_det` (scaled), first in the order i < j < k on ties.
/// `None` when there is none (fewer than three contacts, or all collinear).
pub(crate) fn best_dependent(
    g: &GroundProblem,
    min_det: f64,
    weight: impl Fn(usize) -> f64,
) -> Option<[usize; 3]> {
    let nc = g.len();
    let mut best: Option<(f64, [usize; 3])> = None;
    for i in 0..nc {
        for j in i + 1..nc {
            for k in j + 1..nc {
                let d = det3([g.a_z(i), g.a_z(j), g.a_z(k)]).abs();
                if d < min_det {
                    continue;
                }
                let score = d * weight(i) * weight(j) * weight(k);
                if best.is_none_or(|(s, _)| score > s) {
                    best = Some((score, [i, j, k]));
                }
            }
        }
    }
    best.map(|b| b.1)
}

/// Calls `visit` on every basic feasible solution of (4.22), in the order
/// of the triples (i < j < k); stops early when `visit` returns false.
pub(crate) fn for_each_vertex(g: &GroundProblem, mut visit: impl FnMut(Vertex) -> bool) {
    let nc = g.len();
    let a: Vec<[f64; 3]> = (0..nc).map(|i| g.a_z(i)).collect();
    let b = g.b;
    let tol = FEAS * (1.0 + b[0].abs());
    for i in 0..nc {
        for j in i + 1..nc {
            // Cofactors of column k in det[a_i a_j a_k] and of b: Cramer with
            // the (i, j) part shared across k.
            let cij = crate::numerics::vec3::cross(a[i], a[j]);
            let bij = crate::numerics::vec3::dot(b, cij);
            let cjb = crate::numerics::vec3::cross(b, a[j]);
            let cbi = crate::numerics::vec3::cross(a[i], b);
            for (k, ak) in a.iter().enumerate().skip(j + 1) {
                let d = crate::numerics::vec3::dot(*ak, cij);
                if d.abs() < 1e-12 {
                    continue;
                }
                // x_i = det[b a_j a_k]/d = a_k·(b × a_j)/d, and so on.
                let xk = bij / d;
                let xi = crate::numerics::vec3::dot(*ak, cjb) / d;
                let xj = crate::numerics::vec3::dot(*ak, cbi) / d;
                if xi < -tol || xj < -tol || xk < -tol {
                    continue;
                }
                let v = Vertex {
                    support: [i, j, k],
                    forces: [xi.max(0.0), xj.max(0.0), xk.max(0.0)],
                };
                if !visit(v) {
                    return;
                }
            }
        }
    }
}

/// Every vertex of V_N (with repetitions at degenerate vertices).
pub fn vertices(g: &GroundProblem) -> Vec<Vertex> {
    let mut out = Vec::new();
    for_each_vertex(g, |v| {
        out.push(v);
        true
    });
    out
}
