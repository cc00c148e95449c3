//! The one-shot fast path: a dense revised simplex on the 6-row LP
//! Σ_j λ_j ĝ_j = ŵ, λ ≥ 0, whose columns ĝ_j are the wrenches of the friction
//! cones' generators (edges (μ·e_k, 1) in a contact's local frame, moments
//! about the centroid C divided by the contact radius L, everything divided by the load's scale).
//!
//! Phase 1 only: artificials a ≥ 0 with B₀ = diag(sign ŵ) start feasible and
//! Σ a is minimised. Σ a = 0 gives the witness; at an optimum with Σ a > 0 the
//! simplex multipliers y satisfy y·ĝ_j ≤ 0 for every generator and y·ŵ = Σ a,
//! so c = −y is the Farkas certificate. Pricing never forms the columns:
//! y·ĝ for a force f at r̂ is f·(y_F + y_M × r̂), so each contact costs one
//! cross product, its frame and a scan of its edges (for the exact cone the
//! best generator is found in closed form, which turns the method into
//! column generation). Dantzig pricing with a Harris ratio test; after a run
//! of degenerate pivots it switches to Bland's rule, which cannot cycle.

use crate::contact::friction::{edge_force, wrench};
use crate::contact::{ContactProblem, FrictionModel};
use crate::loads::GroundReaction;
use crate::numerics::dense_lp::invert;
use crate::numerics::vec3::{cross, dot};
use crate::stability::potential::{Certificate, PotentialSolver, RawOutcome};
use crate::stability::{potential_stability, UnknownReason, Verdict};

use crate::stability::potential::evidence::{self as recheck, ModelCache};

const ROWS: usize = 6;
/// Phase-1 objective (in units of the load's scale) below which the basis
/// is taken as feasible.
const FEASIBLE: f64 = 1e-12;
/// Reduced-cost tolerance, relative to ‖y‖∞.
const OPTIMAL: f64 = 1e-12;
/// Smallest pivot element accepted by the ratio test, relative to ‖d‖∞.
const PIVOT: f64 = 1e-9;
/// Harris' primal feasibility slack.
const HARRIS: f64 = 1e-12;
/// Degenerate pivots in a row before switching to Bland's rule.
const DEGENERATE_RUN: usize = 12;
/// Iterations between refactorisations of B⁻¹.
const REFACTOR: usize = 24;

/// A basic variable: an artificial (row r) or a generator of a contact
/// (world force `world`, wrench `col`); `id` orders variables for Bland's rule.
#[derive(Clone, Copy, Debug, Default)]
struct Slot {
    id: usize,
    contact: usize,
    world: [f64; 3],
    col: [f64; ROWS],
}

const ARTIFICIAL: usize = usize::MAX;

/// What a fast check found. For [`FastAnswer::Stable`] the witness forces are
/// in [`EdgeSimplex::forces`]; both kinds of evidence have passed the re-check.
#[derive(Clone, Debug, PartialEq)]
pub enum FastAnswer {
    /// Potentially stable; the re-checked witness is in the workspace.
    Stable,
    /// Not potentially stable; the re-checked Farkas certificate.
    Unstable(Certificate),
    /// The fast path could not produce evidence that survives the re-check
    /// (numerical trouble, iteration limit, a load on the boundary).
    Unknown(&'static str),
}

/// The reusable workspace of the one-shot fast path (the mutable "Data" to
/// the immutable [`ContactProblem`]): after the first call with a given size
/// and friction model, a check allocates nothing.
#[derive(Clone, Debug, Default)]
pub struct EdgeSimplex {
    cache: ModelCache,
    cone: bool,
    faces: usize,
    lever: f64,
    scale: f64,
    /// (P_i − C)/L, C the contacts' centroid, by coordinate (the pricing
    /// loop reads them in vector-width chunks).
    rx: Vec<f64>,
    ry: Vec<f64>,
    rz: Vec<f64>,
    /// (t₁, t₂, n) per contact.
    axes: Vec<[[f64; 3]; 3]>,
    mu: Vec<f64>,
    /// The problem's index of each loaded contact.
    index: Vec<usize>,
    /// Every frame is (x, y, z): u = v needs no rotation.
    aligned: bool,
    w: [f64; ROWS],
    basis: [Slot; ROWS],
    binv: [[f64; ROWS]; ROWS],
    x: [f64; ROWS],
    forces: Vec<[f64; 3]>,
    iterations: usize,
}

impl EdgeSimplex {
    /// An empty workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// The witness forces of the last [`FastAnswer::Stable`] (world frame, N,
    /// one per contact).
    pub fn forces(&self) -> &[[f64; 3]] {
        &self.forces
    }

    /// Simplex iterations of the last check.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// One-shot check: loads the problem's contacts into the workspace and
    /// solves; the answer's evidence is re-checked.
    pub fn check(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> FastAnswer {
        self.load(problem);
        self.solve_loaded(problem, reaction)
    }

    /// Like [`EdgeSimplex::check`], but a full [`Verdict`]; when the fast path
    /// answers [`FastAnswer::Unknown`] the general solver (clarabel) decides.
    pub fn verdict(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> Verdict {
        self.load(problem);
        self.verdict_loaded(problem, reaction)
    }

    /// The raw outcome, before its evidence is re-checked.
    pub(crate) fn raw(
        &mut self,
        problem: &ContactProblem,
        reaction: &GroundReaction,
    ) -> RawOutcome {
        match self.check(problem, reaction) {
            FastAnswer::Stable => RawOutcome::Feasible(self.forces.clone()),
            FastAnswer::Unstable(c) => RawOutcome::Infeasible(c.direction),
            FastAnswer::Unknown(why) => RawOutcome::Failed(UnknownReason::Numerical(why)),
        }
    }

    /// Verdict for a problem already loaded by [`EdgeSimplex::load`].
    pub(crate) fn verdict_loaded(
        &mut self,
        problem: &ContactProblem,
        reaction: &GroundReaction,
    ) -> Verdict {
        match self.solve_loaded(problem, reaction) {
            FastAnswer::Stable => Verdict::Stable {
                forces: self.forces.clone(),
            },
            FastAnswer::Unstable(certificate) => Verdict::Unstable { certificate },
            FastAnswer::Unknown(_) => potential_stability(problem, reaction),
        }
    }

    /// Copies the per-contact data of `problem` into the workspace.
    pub(crate) fn load(&mut self, problem: &ContactProblem) {
        self.load_subset(problem, 0..problem.contacts().len());
    }

    /// Loads only the contacts `subset` (e.g. those that generate the whole
    /// wrench cone); witnesses still have one force per contact of `problem`.
    pub(crate) fn load_subset(
        &mut self,
        problem: &ContactProblem,
        subset: impl IntoIterator<Item = usize>,
    ) {
        let model = problem.model();
        self.cache.set(model);
        self.cone = matches!(model, FrictionModel::Cone);
        self.faces = model.faces().unwrap_or(0);
        self.lever = problem.lever();
        let frames = problem.contacts().frames();
        self.rx.clear();
        self.ry.clear();
        self.rz.clear();
        self.axes.clear();
        self.mu.clear();
        self.index.clear();
        self.aligned = true;
        for i in subset {
            let f = &frames[i];
            let [x, y, z] = problem.lever_arm(f.position);
            self.rx.push(x);
            self.ry.push(y);
            self.rz.push(z);
            self.axes.push([f.t1, f.t2, f.normal]);
            self.mu.push(f.mu);
            self.index.push(i);
            self.aligned &=
                f.t1 == [1.0, 0.0, 0.0] && f.t2 == [0.0, 1.0, 0.0] && f.normal == [0.0, 0.0, 1.0];
        }
        self.forces.clear();
        self.forces.resize(frames.len(), [0.0; 3]);
    }

    /// Solves for a problem already loaded by [`EdgeSimplex::load`].
    pub(crate) fn solve_loaded(
        &mut self,
        problem: &ContactProblem,
        reaction: &GroundReaction,
    ) -> FastAnswer {
        self.iterations = 0;
        // Moments about the centroid C (the workspace's r are relative to it).
        let reaction = &problem.about_pivot(reaction);
        let s = recheck::scale_with_lever(reaction, self.lever);
        if !s.is_finite() {
            return FastAnswer::Unknown("the load is too large to be represented");
        }
        self.scale = s;
        if s == 0.0 {
            self.forces.iter_mut().for_each(|f| *f = [0.0; 3]);
            return FastAnswer::Stable;
        }
        let l = self.lever;
        let [fx, fy, fz] = reaction.force;
        let [mx, my, mz] = reaction.moment;
        self.w = [
            fx / s,
            fy / s,
            fz / s,
            mx / (l * s),
            my / (l * s),
            mz / (l * s),
        ];
        if let Err(why) = self.phase1() {
            return FastAnswer::Unknown(why);
        }
        self.conclude(problem, reaction)
    }

    fn phase1(&mut self) -> Result<(), &'static str> {
        self.binv = [[0.0; ROWS]; ROWS];
        let m = self.rx.len() * self.faces.max(1);
        for r in 0..ROWS {
            let sign = if self.w[r] < 0.0 { -1.0 } else { 1.0 };
            self.binv[r][r] = sign;
            self.x[r] = self.w[r].abs();
            let mut col = [0.0; ROWS];
            col[r] = sign;
            self.basis[r] = Slot {
                id: m + r,
                contact: ARTIFICIAL,
                col,
                ..Slot::default()
            };
        }
        let limit = if self.cone { 4000 } else { 200 + 4 * m };
        let (mut bland, mut degenerate) = (false, 0);
        loop {
            if self.objective() <= FEASIBLE {
                return Ok(());
            }
            if self.iterations >= limit {
                return Err("the simplex reached its iteration limit");
            }
            if self.iterations > 0 && self.iterations.is_multiple_of(REFACTOR) {
                self.refactor()?;
            }
            let y = self.multipliers();
            let Some(enter) = self.price(&y, bland) else {
                return Ok(());
            };
            let d = mat_vec(&self.binv, &enter.col);
            let theta = self.pivot(enter, &d, bland)?;
            self.iterations += 1;
            if theta <= HARRIS {
                degenerate += 1;
                bland |= !self.cone && degenerate > DEGENERATE_RUN;
            } else {
                degenerate = 0;
            }
        }
    }

    fn objective(&self) -> f64 {
        (0..ROWS)
            .filter(|&r| self.basis[r].contact == ARTIFICIAL)
            .map(|r| self.x[r])
            .sum()
    }

    /// y = c_Bᵀ B⁻¹ with c = 1 on the artificials.
    fn multipliers(&self) -> [f64; ROWS] {
        let mut y = [0.0; ROWS];
        for r in 0..ROWS {
            if self.basis[r].contact == ARTIFICIAL {
                for (yj, b) in y.iter_mut().zip(&self.binv[r]) {
                    *yj += b;
                }
            }
        }
        y
    }

    /// The entering generator: largest y·ĝ (Dantzig) or, under Bland's rule,
    /// the first with y·ĝ above the tolerance; `None` at the optimum.
    fn price(&self, y: &[f64; ROWS], bland: bool) -> Option<Slot> {
        let tol = OPTIMAL * y.iter().fold(1.0f64, |a, b| a.max(b.abs()));
        if self.aligned && !self.cone && !bland {
            return self.price_aligned(y, tol);
        }
        let yf = [y[0], y[1], y[2]];
        let ym = [y[3], y[4], y[5]];
        let mut best = tol;
        let mut pick: Option<(usize, [f64; 2], usize)> = None;
        for i in 0..self.rx.len() {
            let c = cross(ym, self.lever_arm(i));
            let v = [yf[0] + c[0], yf[1] + c[1], yf[2] + c[2]];
            let u = if self.aligned {
                v
            } else {
                let a = &self.axes[i];
                [dot(a[0], v), dot(a[1], v), dot(a[2], v)]
            };
            let mu = self.mu[i];
            if self.cone {
                let t = u[0].hypot(u[1]);
                let score = u[2] + mu * t;
                if score > best {
                    let e = if t > 0.0 {
                        [u[0] / t, u[1] / t]
                    } else {
                        [1.0, 0.0]
                    };
                    best = score;
                    pick = Some((i, e, 0));
                }
                continue;
            }
            for (k, e) in self.cache.edges.iter().enumerate() {
                let score = u[2] + mu * (e[0] * u[0] + e[1] * u[1]);
                if score > best {
                    best = score;
                    pick = Some((i, *e, i * self.faces + k));
                    if bland {
                        break;
                    }
                }
            }
            if bland && pick.is_some() {
                break;
            }
        }
        pick.map(|(i, e, id)| self.slot(i, e, id))
    }

    /// Dantzig pricing of the pyramids' edges when every frame is (x, y, z):
    /// the same scores, in the same order of preference (the first largest),
    /// as the general loop in [`EdgeSimplex::price`], computed `LANES`
    /// contacts at a time without branches so that the loop vectorises.
    fn price_aligned(&self, y: &[f64; ROWS], tol: f64) -> Option<Slot> {
        const LANES: usize = 8;
        let [yf0, yf1, yf2, ym0, ym1, ym2] = *y;
        let edges = &self.cache.edges;
        // u = y_F + y_M × r̂ and the score of edge e, as in `price`.
        let u = |rx: f64, ry: f64, rz: f64| {
            [
                yf0 + (ym1 * rz - ym2 * ry),
                yf1 + (ym2 * rx - ym0 * rz),
                yf2 + (ym0 * ry - ym1 * rx),
            ]
        };
        let score = |u: [f64; 3], mu: f64, e: &[f64; 2]| u[2] + mu * (e[0] * u[0] + e[1] * u[1]);
        let mut best = tol;
        let mut pick: Option<(usize, usize)> = None;
        let n = self.rx.len();
        let full = n - n % LANES;
        let mut start = 0;
        while start < full {
            let end = start + LANES;
            let (rx, ry, rz, mu) = (
                &self.rx[start..end],
                &self.ry[start..end],
                &self.rz[start..end],
                &self.mu[start..end],
            );
            let (mut u0, mut u1, mut u2) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            for j in 0..LANES {
                [u0[j], u1[j], u2[j]] = u(rx[j], ry[j], rz[j]);
            }
            let mut top = [f64::NEG_INFINITY; LANES];
            for e in edges {
                for j in 0..LANES {
                    top[j] = top[j].max(score([u0[j], u1[j], u2[j]], mu[j], e));
                }
            }
            let chunk = top.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
            if chunk > best {
                let first = (0..LANES).find_map(|j| {
                    let uj = [u0[j], u1[j], u2[j]];
                    let k = edges.iter().position(|e| score(uj, mu[j], e) == chunk)?;
                    Some((start + j, k))
                });
                if first.is_some() {
                    (best, pick) = (chunk, first);
                }
            }
            start = end;
        }
        for i in full..n {
            let ui = u(self.rx[i], self.ry[i], self.rz[i]);
            for (k, e) in edges.iter().enumerate() {
                let s = score(ui, self.mu[i], e);
                if s > best {
                    best = s;
                    pick = Some((i, k));
                }
            }
        }
        pick.map(|(i, k)| self.slot(i, edges[k], i * self.faces + k))
    }

    fn lever_arm(&self, i: usize) -> [f64; 3] {
        [self.rx[i], self.ry[i], self.rz[i]]
    }

    fn slot(&self, i: usize, e: [f64; 2], id: usize) -> Slot {
        let world = edge_force(&self.axes[i], self.mu[i], e);
        Slot {
            id,
            contact: i,
            world,
            col: wrench(self.lever_arm(i), world),
        }
    }

    /// Ratio test and basis update; returns the step length.
    fn pivot(&mut self, enter: Slot, d: &[f64; ROWS], bland: bool) -> Result<f64, &'static str> {
        let dmax = d.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let tol = PIVOT * dmax.max(1.0);
        let leave = if bland {
            // Smallest ratio; ties go to the smallest variable index.
            let ratio = |r: usize| self.x[r].max(0.0) / d[r];
            let best = (0..ROWS)
                .filter(|&r| d[r] > tol)
                .map(ratio)
                .fold(f64::INFINITY, f64::min);
            (0..ROWS)
                .filter(|&r| d[r] > tol && ratio(r) <= best + HARRIS * (1.0 + best))
                .min_by_key(|&r| self.basis[r].id)
        } else {
            // Harris: the largest pivot among the rows whose ratio is within
            // the slackened bound, for a well-conditioned basis.
            let bound = (0..ROWS)
                .filter(|&r| d[r] > tol)
                .map(|r| (self.x[r] + HARRIS) / d[r])
                .fold(f64::INFINITY, f64::min);
            (0..ROWS)
                .filter(|&r| d[r] > tol && self.x[r] / d[r] <= bound)
                .max_by(|&a, &b| d[a].total_cmp(&d[b]))
        };
        let r = leave.ok_or("phase 1 found an unbounded direction (numerical trouble)")?;
        let theta = (self.x[r] / d[r]).max(0.0);
        for (xi, di) in self.x.iter_mut().zip(d) {
            *xi -= theta * di;
        }
        self.x[r] = theta;
        let inv = 1.0 / d[r];
        let pivot_row = self.binv[r].map(|b| b * inv);
        for (i, row) in self.binv.iter_mut().enumerate() {
            if i != r {
                for (b, p) in row.iter_mut().zip(&pivot_row) {
                    *b -= d[i] * p;
                }
            }
        }
        self.binv[r] = pivot_row;
        self.basis[r] = enter;
        Ok(theta)
    }

    /// Recomputes B⁻¹ from the basic columns and x_B = B⁻¹ŵ.
    fn refactor(&mut self) -> Result<(), &'static str> {
        let mut b = [[0.0; ROWS]; ROWS];
        for (c, slot) in self.basis.iter().enumerate() {
            for (r, row) in b.iter_mut().enumerate() {
                row[c] = slot.col[r];
            }
        }
        self.binv = invert(b).ok_or("the simplex basis became singular")?;
        self.x = mat_vec(&self.binv, &self.w);
        Ok(())
    }

    /// Turns the final basis into re-checked evidence.
    ///
    /// The updated B⁻¹ is tried first: the re-check guards it, and only when
    /// its evidence fails is B⁻¹ rebuilt from the basic columns and tried again.
    fn conclude(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> FastAnswer {
        match self.evidence(problem, reaction) {
            FastAnswer::Unknown(_) if self.iterations > 0 => {
                if self.refactor().is_err() {
                    return FastAnswer::Unknown("the final simplex basis is singular");
                }
                self.evidence(problem, reaction)
            }
            answer => answer,
        }
    }

    fn evidence(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> FastAnswer {
        let objective = self.objective();
        if objective <= 1e-9 {
            self.write_forces();
            if recheck::witness(&self.cache, problem, self.lever, reaction, &self.forces).is_ok() {
                return FastAnswer::Stable;
            }
            // The basis' residual (up to FEASIBLE of the load) may exceed a
            // small row's own tolerance: move the forces onto equilibrium.
            if recheck::polish(problem, self.lever, reaction, &mut self.forces)
                && recheck::witness(&self.cache, problem, self.lever, reaction, &self.forces)
                    .is_ok()
            {
                return FastAnswer::Stable;
            }
        }
        let y = self.multipliers();
        let l = self.lever;
        let dir = [-y[0], -y[1], -y[2], -y[3] / l, -y[4] / l, -y[5] / l];
        match recheck::certificate(&self.cache, problem, self.lever, reaction, dir) {
            Ok(c) => FastAnswer::Unstable(c),
            Err(why) => {
                if objective > 1e-9 && objective < 1e-6 {
                    // A load on the boundary: the near-feasible basis may
                    // still pass the witness tolerance.
                    self.write_forces();
                    if recheck::witness(&self.cache, problem, self.lever, reaction, &self.forces)
                        .is_ok()
                    {
                        return FastAnswer::Stable;
                    }
                }
                FastAnswer::Unknown(why)
            }
        }
    }

    fn write_forces(&mut self) {
        self.forces.iter_mut().for_each(|f| *f = [0.0; 3]);
        for (slot, &x) in self.basis.iter().zip(&self.x) {
            if slot.contact != ARTIFICIAL {
                let lam = x.max(0.0) * self.scale;
                let f = &mut self.forces[self.index[slot.contact]];
                for (fk, wk) in f.iter_mut().zip(&slot.world) {
                    *fk += lam * wk;
                }
            }
        }
    }
}

fn mat_vec(a: &[[f64; ROWS]; ROWS], v: &[f64; ROWS]) -> [f64; ROWS] {
    a.map(|row| row.iter().zip(v).map(|(x, y)| x * y).sum())
}

/// The one-shot fast path as a [`PotentialSolver`], so that
/// [`crate::stability::potential_stability_with`] re-checks it like any other
/// solver. It owns an [`EdgeSimplex`]: kept across calls, it allocates
/// nothing after the first problem of a given size.
#[derive(Clone, Debug, Default)]
pub struct FastLp {
    lp: EdgeSimplex,
}

impl FastLp {
    /// A solver with an empty workspace.
    pub fn new() -> Self {
        Self::default()
    }
}

impl PotentialSolver for FastLp {
    fn name(&self) -> &'static str {
        "edge-simplex"
    }

    fn solve(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> RawOutcome {
        self.lp.raw(problem, reaction)
    }
}
