//! A small builder over clarabel: rows in clarabel's form `b − a·x ∈ K`,
//! grouped by cone, assembled into one sparse problem at solve time.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

use crate::contact::{ContactFrame, FrictionModel};

/// One constraint row: sparse coefficients `a` and right side `b`.
pub(crate) type Row = (Vec<(usize, f64)>, f64);

#[derive(Default)]
pub(crate) struct Conic {
    pub n: usize,
    pub zero: Vec<Row>,
    pub nonneg: Vec<Row>,
    pub soc: Vec<[Row; 3]>,
    pub q: Vec<f64>,
}

pub(crate) struct ConicSolution {
    pub status: SolverStatus,
    pub x: Vec<f64>,
    /// Dual variables in row order: zero rows, then nonneg, then SOC blocks.
    pub z: Vec<f64>,
}

impl Conic {
    pub fn new(n: usize) -> Self {
        Self {
            n,
            q: vec![0.0; n],
            ..Self::default()
        }
    }

    /// Friction constraints of one contact whose local force (λ₁, λ₂, λₙ)
    /// sits at variables v, v+1, v+2, with friction coefficient `mu`.
    pub fn push_friction(&mut self, model: FrictionModel, mu: f64, v: usize) {
        self.push_friction_slack(model, mu, v, None);
    }

    /// As [`Conic::push_friction`], each constraint tightened by the slack
    /// variable `t` (when given): λₙ ≥ t, a·λₜ ≤ μcλₙ − t, ‖λₜ‖ ≤ μλₙ − t.
    pub fn push_friction_slack(
        &mut self,
        model: FrictionModel,
        mu: f64,
        v: usize,
        t: Option<usize>,
    ) {
        let with_t = |mut a: Vec<(usize, f64)>| {
            if let Some(t) = t {
                a.push((t, 1.0));
            }
            a
        };
        // λₙ ≥ 0, eq. (4.6).
        self.nonneg.push((with_t(vec![(v + 2, -1.0)]), 0.0));
        match model {
            FrictionModel::Cone => self.soc.push([
                (with_t(vec![(v + 2, -mu)]), 0.0),
                (vec![(v, -1.0)], 0.0),
                (vec![(v + 1, -1.0)], 0.0),
            ]),
            _ => {
                let c = mu * model.apothem();
                for a in model.facet_normals() {
                    // a·λₜ ≤ μ·c·λₙ
                    self.nonneg
                        .push((with_t(vec![(v, a[0]), (v + 1, a[1]), (v + 2, -c)]), 0.0));
                }
            }
        }
    }

    pub fn solve(&self, tight: bool) -> Result<ConicSolution, String> {
        let m = self.zero.len() + self.nonneg.len() + 3 * self.soc.len();
        let (mut ri, mut ci, mut vals) = (Vec::new(), Vec::new(), Vec::new());
        let mut b = Vec::with_capacity(m);
        let mut r = 0;
        let mut push = |row: &Row, r: &mut usize, b: &mut Vec<f64>| {
            for &(j, a) in &row.0 {
                if a != 0.0 {
                    ri.push(*r);
                    ci.push(j);
                    vals.push(a);
                }
            }
            b.push(row.1);
            *r += 1;
        };
        for row in &self.zero {
            push(row, &mut r, &mut b);
        }
        for row in &self.nonneg {
            push(row, &mut r, &mut b);
        }
        for blk in &self.soc {
            for row in blk {
                push(row, &mut r, &mut b);
            }
        }
        let a = CscMatrix::new_from_triplets(m, self.n, ri, ci, vals);
        let p = CscMatrix::<f64>::zeros((self.n, self.n));
        let mut cones = Vec::new();
        if !self.zero.is_empty() {
            cones.push(SupportedConeT::ZeroConeT(self.zero.len()));
        }
        if !self.nonneg.is_empty() {
            cones.push(SupportedConeT::NonnegativeConeT(self.nonneg.len()));
        }
        for _ in &self.soc {
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
        let tol = if tight { 1e-11 } else { 1e-9 };
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(200)
            .tol_feas(tol)
            .tol_gap_abs(tol)
            .tol_gap_rel(tol)
            .tol_infeas_abs(tol)
            .tol_infeas_rel(tol)
            .build()
            .map_err(|e| format!("solver settings: {e:?}"))?;
        let mut solver = DefaultSolver::new(&p, &self.q, &a, &b, &cones, settings)
            .map_err(|e| format!("solver set-up: {e}"))?;
        solver.solve();
        Ok(ConicSolution {
            status: solver.solution.status,
            x: solver.solution.x.clone(),
            z: solver.solution.z.clone(),
        })
    }
}

/// The 6×3 block W_i mapping a contact's local force (λ₁, λ₂, λₙ) to its
/// wrench (force; moment about `o`), scaled: moment rows divided by `l`.
pub(crate) fn wrench_block(f: &ContactFrame, o: [f64; 3], l: f64) -> [[f64; 3]; 6] {
    let r = crate::vec3::sub(f.position, o);
    let cols = [f.t1, f.t2, f.normal];
    let mut w = [[0.0; 3]; 6];
    for (j, c) in cols.iter().enumerate() {
        let m = crate::vec3::cross(r, *c);
        for k in 0..3 {
            w[k][j] = c[k];
            w[3 + k][j] = m[k] / l;
        }
    }
    w
}
