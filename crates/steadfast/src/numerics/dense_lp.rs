//! A dense two-phase revised simplex for small LPs with six equality rows,
//! min c·x subject to A x = b, x ≥ 0: the size of every LP over a wrench
//! (three force and three moment rows). The basis inverse is 6×6, so an
//! iteration costs one pass over the columns; nothing here is specific to
//! contacts. Callers re-check what it returns.

/// Rows of every LP solved here.
pub(crate) const ROWS: usize = 6;
/// Phase-1 objective, relative to 1 + ‖b‖∞, below which the basis counts as
/// feasible.
const FEASIBLE: f64 = 1e-11;
/// Reduced-cost tolerance, relative to 1 + ‖y‖∞·(largest column entry).
const OPTIMAL: f64 = 1e-12;
/// Smallest pivot element accepted, relative to 1 + ‖d‖∞.
const PIVOT: f64 = 1e-9;
/// Degenerate pivots in a row before Bland's rule, which cannot cycle.
const DEGENERATE_RUN: usize = 12;
/// Iterations between refactorisations of B⁻¹.
const REFACTOR: usize = 24;

/// What [`solve`] found.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum LpOutcome {
    /// An optimal vertex x (one value per column) and its objective.
    Optimal { x: Vec<f64>, value: f64 },
    /// No x ≥ 0 meets A x = b.
    Infeasible,
    /// The objective decreases without bound.
    Unbounded,
    /// Numerical trouble or the iteration limit.
    Failed(&'static str),
}

/// Solves min c·x, A x = b, x ≥ 0 for the columns `cols` of A and costs `c`
/// (same length). Phase 1 starts from the artificial basis diag(sign b);
/// an artificial left basic at zero (a redundant row) is never allowed to
/// grow in phase 2: any pivot that would move it takes it out instead.
pub(crate) fn solve(cols: &[[f64; ROWS]], c: &[f64], b: [f64; ROWS]) -> LpOutcome {
    debug_assert_eq!(cols.len(), c.len());
    let n = cols.len();
    let mut lp = Tableau {
        cols,
        basis: [0; ROWS],
        binv: [[0.0; ROWS]; ROWS],
        x: [0.0; ROWS],
        b,
        n,
        iterations: 0,
        limit: 100 + 20 * n,
    };
    for (r, &br) in b.iter().enumerate() {
        lp.basis[r] = n + r;
        lp.binv[r][r] = if br < 0.0 { -1.0 } else { 1.0 };
        lp.x[r] = br.abs();
    }
    let scale = 1.0 + b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let phase1 = |j: usize| if j >= n { 1.0 } else { 0.0 };
    if let Err(e) = lp.run(&phase1, false) {
        return e;
    }
    let infeasibility: f64 = (0..ROWS)
        .filter(|&r| lp.basis[r] >= n)
        .map(|r| lp.x[r])
        .sum();
    if infeasibility > FEASIBLE * scale {
        return LpOutcome::Infeasible;
    }
    let phase2 = |j: usize| if j >= n { 0.0 } else { c[j] };
    if let Err(e) = lp.run(&phase2, true) {
        return e;
    }
    let mut x = vec![0.0; n];
    for r in 0..ROWS {
        if lp.basis[r] < n {
            x[lp.basis[r]] = lp.x[r].max(0.0);
        }
    }
    let value = x.iter().zip(c).map(|(a, b)| a * b).sum();
    LpOutcome::Optimal { x, value }
}

struct Tableau<'a> {
    cols: &'a [[f64; ROWS]],
    /// Basic variable of each row; `n + r` is row r's artificial.
    basis: [usize; ROWS],
    binv: [[f64; ROWS]; ROWS],
    x: [f64; ROWS],
    b: [f64; ROWS],
    n: usize,
    iterations: usize,
    limit: usize,
}

impl Tableau<'_> {
    fn column(&self, j: usize) -> [f64; ROWS] {
        if j < self.n {
            self.cols[j]
        } else {
            let mut e = [0.0; ROWS];
            e[j - self.n] = if self.b[j - self.n] < 0.0 { -1.0 } else { 1.0 };
            e
        }
    }

    /// Pivots until no column prices out; artificials never re-enter.
    fn run(&mut self, cost: &dyn Fn(usize) -> f64, phase2: bool) -> Result<(), LpOutcome> {
        let (mut bland, mut degenerate) = (false, 0);
        loop {
            if self.iterations >= self.limit {
                return Err(LpOutcome::Failed("the simplex reached its iteration limit"));
            }
            let mut y = [0.0; ROWS];
            for r in 0..ROWS {
                let cb = cost(self.basis[r]);
                if cb != 0.0 {
                    for (yk, bk) in y.iter_mut().zip(&self.binv[r]) {
                        *yk += cb * bk;
                    }
                }
            }
            let tol = OPTIMAL * (1.0 + y.iter().fold(0.0f64, |m, v| m.max(v.abs())));
            let mut enter = None;
            let mut best = -tol;
            for j in 0..self.n {
                if self.basis.contains(&j) {
                    continue;
                }
                let a = self.column(j);
                let d = cost(j) - (0..ROWS).map(|k| y[k] * a[k]).sum::<f64>();
                if d < best {
                    best = d;
                    enter = Some(j);
                    if bland {
                        break;
                    }
                }
            }
            let Some(q) = enter else { return Ok(()) };
            let a = self.column(q);
            let d: [f64; ROWS] = self
                .binv
                .map(|row| row.iter().zip(&a).map(|(p, v)| p * v).sum());
            let ptol = PIVOT * (1.0 + d.iter().fold(0.0f64, |m, v| m.max(v.abs())));
            // Ratio test; a zero-level artificial blocks at once in phase 2.
            let mut leave: Option<(usize, f64)> = None;
            for r in 0..ROWS {
                let ratio = if phase2 && self.basis[r] >= self.n && d[r].abs() > ptol {
                    0.0
                } else if d[r] > ptol {
                    self.x[r].max(0.0) / d[r]
                } else {
                    continue;
                };
                let better = match leave {
                    None => true,
                    Some((l, t)) => {
                        ratio < t
                            || (ratio == t
                                && if bland {
                                    self.basis[r] < self.basis[l]
                                } else {
                                    d[r].abs() > d[l].abs()
                                })
                    }
                };
                if better {
                    leave = Some((r, ratio));
                }
            }
            let Some((r, theta)) = leave else {
                return Err(if phase2 {
                    LpOutcome::Unbounded
                } else {
                    LpOutcome::Failed("phase 1 found an unbounded direction")
                });
            };
            for (xi, di) in self.x.iter_mut().zip(&d) {
                *xi -= theta * di;
            }
            self.x[r] = theta;
            let inv = 1.0 / d[r];
            let pivot_row = self.binv[r].map(|v| v * inv);
            for (i, row) in self.binv.iter_mut().enumerate() {
                if i != r {
                    for (v, p) in row.iter_mut().zip(&pivot_row) {
                        *v -= d[i] * p;
                    }
                }
            }
            self.binv[r] = pivot_row;
            self.basis[r] = q;
            self.iterations += 1;
            if theta == 0.0 {
                degenerate += 1;
                bland |= degenerate > DEGENERATE_RUN;
            } else {
                degenerate = 0;
            }
            if self.iterations.is_multiple_of(REFACTOR) {
                self.refactor()?;
            }
        }
    }

    /// Recomputes B⁻¹ from the basic columns and x_B = B⁻¹ b.
    fn refactor(&mut self) -> Result<(), LpOutcome> {
        let mut m = [[0.0; ROWS]; ROWS];
        for (c, &j) in self.basis.iter().enumerate() {
            let col = self.column(j);
            for (r, row) in m.iter_mut().enumerate() {
                row[c] = col[r];
            }
        }
        self.binv = invert(m).ok_or(LpOutcome::Failed("the simplex basis became singular"))?;
        self.x = self
            .binv
            .map(|row| row.iter().zip(&self.b).map(|(p, v)| p * v).sum());
        Ok(())
    }
}

/// Gauss–Jordan inverse with partial pivoting; `None` when singular.
pub(crate) fn invert(mut a: [[f64; ROWS]; ROWS]) -> Option<[[f64; ROWS]; ROWS]> {
    let mut inv = [[0.0; ROWS]; ROWS];
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for c in 0..ROWS {
        let p = (c..ROWS).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].abs() <= 1e-14 * scale {
            return None;
        }
        a.swap(c, p);
        inv.swap(c, p);
        let k = 1.0 / a[c][c];
        a[c] = a[c].map(|x| x * k);
        inv[c] = inv[c].map(|x| x * k);
        for r in 0..ROWS {
            if r != c {
                let f = a[r][c];
                if f != 0.0 {
                    for j in 0..ROWS {
                        a[r][j] -= f * a[c][j];
                        inv[r][j] -= f * inv[c][j];
                    }
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(r: usize) -> [f64; ROWS] {
        let mut e = [0.0; ROWS];
        e[r] = 1.0;
        e
    }

    #[test]
    fn a_small_lp_reaches_its_known_optimum() {
        // max x0 + x1 with x0 + s0 = 1, x1 + s1 = 2, rows 2..6 trivial:
        // x0 = 1, x1 = 2.
        let mut cols = vec![[0.0; ROWS]; 2 + ROWS];
        cols[0][0] = 1.0;
        cols[1][1] = 1.0;
        for r in 0..ROWS {
            cols[2 + r] = unit(r);
        }
        let mut c = vec![0.0; 2 + ROWS];
        c[0] = -1.0;
        c[1] = -1.0;
        let b = [1.0, 2.0, 0.0, 0.0, 0.0, 0.0];
        match solve(&cols, &c, b) {
            LpOutcome::Optimal { x, value } => {
                assert!((value + 3.0).abs() < 1e-12, "{value}");
                assert!((x[0] - 1.0).abs() < 1e-12 && (x[1] - 2.0).abs() < 1e-12);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn infeasible_and_unbounded_lps_are_named() {
        // x0 = −1 with x0 ≥ 0.
        let cols = vec![unit(0)];
        assert_eq!(
            solve(&cols, &[0.0], [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            LpOutcome::Infeasible
        );
        // min −x1 with x0 − x1 = 1.
        let mut a = unit(0);
        a[0] = -1.0;
        let cols = vec![unit(0), a];
        assert_eq!(
            solve(&cols, &[0.0, -1.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            LpOutcome::Unbounded
        );
    }
}
