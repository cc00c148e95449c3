//! S under the exact friction cone (§4.3, eq. 4.10's ‖(F_xi, F_yi)‖ ≤ μ_i F_zi)
//! for n_z ≤ 2: a certified inner polytope and a certified outer polytope,
//! refined until their measures differ by a requested fraction of vol(V_N).
//!
//! With the normal forces F_z fixed, the tangential wrenches the cones can
//! supply form the convex set Z(F_z) = Σ_i F_zi μ_i B_i(unit disk), whose
//! support function is h_F(a) = Σ_i F_zi μ_i ‖B_iᵀa‖ (B_i = [A_nc,22]'s
//! columns of contact i, eq. 4.9). So
//!
//! * **outer:** w_t ∈ Z(F_z) ⟹ |a·w_t| ≤ h_F(a) for *every* direction a
//!   (Z is symmetric), a halfspace in F_z. Any finite set of directions thus
//!   gives a polytope containing S, checked in plain arithmetic: no solver
//!   accuracy enters its validity, only its tightness;
//! * **inner:** a point is in S when friction forces λ_i with ‖λ_i‖ ≤ μ_i F_zi
//!   and Σ_i B_i λ_i = w_t are exhibited; S being convex, the hull of such
//!   points lies in S.
//!
//! Both come from one SOCP per point, the gauge ρ(F_z) = max{s : s·w_t ∈
//! Z(F_z)}: ρ ≥ 1 ⟺ F_z ∈ S, and ρ is concave in F_z (a minimum of linear
//! functions h_F(a)/(a·w_t)). Its primal λ/ρ is the witness, its equality
//! dual the direction a whose halfspace touches S where ρ = 1. The inner
//! and outer polygons are refined by the sandwich method: rays from an inner
//! centre towards the outer polygon's vertices, each boundary crossing
//! bracketed from below by chords of the concave ρ and from above by the
//! cuts, converge quadratically in the number of boundary points.

use crate::contact::FrictionModel;
use crate::ground::problem::GroundProblem;
use crate::ground::valid_normal_forces::Chart;
use crate::ground::volume::Clipped;
use crate::numerics::conic::Conic;
use crate::numerics::hull::convex_hull;
use crate::numerics::solve::solve3_scaled;

/// A point's certificate tolerance (scaled units): the witness must satisfy
/// Σ B_i λ_i = w_t to this after its correction, and ‖λ_i‖ ≤ μ_i F_zi to
/// rounding. It moves the certified boundary by ~1e-12 of V_N's size.
const WITNESS_TOL: f64 = 1e-12;

/// Smallest F_z counted as ≥ 0 (rounding of the chart's F₀ + N f_z).
const NONNEG_TOL: f64 = 1e-13;

/// The level 1 + δ of ρ aimed at on a ray: points with ρ − 1 below ~1e-10
/// cannot be certified (the witness' slack μF_zi(1 − 1/ρ) is smaller than
/// the solver's residual), so the inner boundary is sought where ρ = 1 + δ,
/// about δ·|∇ρ|⁻¹ ≈ 1e-9 of V_N's size inside S: far below any width asked.
const LEVEL: f64 = 1.0 + 1e-9;

/// The certified bracket of S under the cone, in a chart.
#[derive(Clone, Debug)]
pub(crate) struct ConeBracket {
    /// Measure of the hull of the certified inner points.
    pub inner: f64,
    /// Measure of V_N cut by the certified halfspaces.
    pub outer: f64,
    /// The certified inner points (chart coordinates; hull order in 2-D).
    pub inner_points: Vec<Vec<f64>>,
    /// Number of halfspaces h_F(a) ≥ |a·w_t| used.
    pub cuts: usize,
    /// Number of SOCPs solved.
    pub solves: usize,
}

/// One gauge evaluation at a point of the chart.
struct Eval {
    rho: f64,
    /// Certified in S.
    inner: bool,
    /// The halfspace g·f_z ≤ h of the cut, when the dual gave a direction.
    cut: Option<(Vec<f64>, f64)>,
}

/// ρ, the friction forces λ_i for ρ·w_t, the equality dual (a direction in
/// (F_x, F_y, M_z/L)) and, when f_z was free, the maximiser f_z.
type Gauge = (f64, Vec<[f64; 2]>, [f64; 3], Vec<f64>);

/// The SOCP max s s.t. Σ B_i λ_i = s·w_t, ‖λ_i‖ ≤ μ_i F_zi, with the chart
/// point f_z either fixed (`x = Some`) or free in V_N (`x = None`, then
/// the optimal f_z is returned too).
fn gauge_socp(g: &GroundProblem, chart: &Chart, x: Option<&[f64]>) -> Option<Gauge> {
    let nc = g.len();
    let nz = chart.dim();
    let (s, xv) = (2 * nc, 2 * nc + 1);
    let nvar = if x.is_some() { s + 1 } else { xv + nz };
    let mut lp = Conic::new(nvar);
    lp.q[s] = -1.0;
    for row in 0..3 {
        let mut c: Vec<(usize, f64)> = Vec::with_capacity(2 * nc + 1);
        for i in 0..nc {
            c.push((2 * i, g.tangential_wrench(i, [1.0, 0.0])[row]));
            c.push((2 * i + 1, g.tangential_wrench(i, [0.0, 1.0])[row]));
        }
        c.push((s, -g.wt[row]));
        lp.zero.push((c, 0.0));
    }
    // F_zi = F₀_i + Σ_k N_ik f_k; clarabel rows read b − a·x ∈ K.
    let fz = x.map(|x| chart.forces(x));
    for i in 0..nc {
        let mu = g.mu[i];
        let first = match &fz {
            Some(f) => (vec![], mu * f[i].max(0.0)),
            None => {
                let a = (0..nz).map(|k| (xv + k, -mu * chart.cols[k][i])).collect();
                lp.nonneg.push((
                    (0..nz).map(|k| (xv + k, -chart.cols[k][i])).collect(),
                    chart.f0[i],
                ));
                (a, mu * chart.f0[i])
            }
        };
        lp.soc.push([
            first,
            (vec![(2 * i, -1.0)], 0.0),
            (vec![(2 * i + 1, -1.0)], 0.0),
        ]);
    }
    let sol = lp.solve(true).ok()?;
    use clarabel::solver::SolverStatus as S;
    if !matches!(sol.status, S::Solved | S::AlmostSolved) {
        return None;
    }
    let lam = (0..nc).map(|i| [sol.x[2 * i], sol.x[2 * i + 1]]).collect();
    let a = [sol.z[0], sol.z[1], sol.z[2]];
    let xs = if x.is_some() {
        Vec::new()
    } else {
        sol.x[xv..xv + nz].to_vec()
    };
    Some((sol.x[s], lam, a, xs))
}

/// Whether `lam` (a solution for ρ·w_t) proves F_z ∈ S: λ/ρ, corrected by
/// the least-norm change that zeroes the residual of (4.9), must satisfy
/// every ‖λ_i‖ ≤ μ_i F_zi in plain arithmetic.
fn certify(g: &GroundProblem, fz: &[f64], rho: f64, lam: &[[f64; 2]]) -> bool {
    if rho.is_nan() || rho < 1.0 || fz.iter().any(|f| *f < -NONNEG_TOL) {
        return false;
    }
    let nc = g.len();
    // Unloaded contacts carry nothing.
    let mut l: Vec<[f64; 2]> = (0..nc)
        .map(|i| {
            if fz[i] > 0.0 {
                [lam[i][0] / rho, lam[i][1] / rho]
            } else {
                [0.0; 2]
            }
        })
        .collect();
    let cols = |i: usize| {
        (
            g.tangential_wrench(i, [1.0, 0.0]),
            g.tangential_wrench(i, [0.0, 1.0]),
        )
    };
    let residual = |l: &[[f64; 2]]| {
        let mut r = g.wt;
        for (i, li) in l.iter().enumerate() {
            let (c1, c2) = cols(i);
            for k in 0..3 {
                r[k] -= c1[k] * li[0] + c2[k] * li[1];
            }
        }
        r
    };
    // Δλ = W M_Jᵀ (M_J W M_Jᵀ)⁻¹ r over the loaded contacts J, weighted by
    // each contact's friction slack so that saturated contacts barely move;
    // a contact pushed out is pulled back radially and the residual
    // corrected again.
    for _ in 0..4 {
        let r = residual(&l);
        let w: Vec<f64> = (0..nc)
            .map(|i| {
                let slack = g.mu[i] * fz[i].max(0.0) - l[i][0].hypot(l[i][1]);
                if fz[i] > 0.0 {
                    slack.max(0.0) + 1e-300
                } else {
                    0.0
                }
            })
            .collect();
        let mut mm = [[0.0f64; 3]; 3];
        for i in (0..nc).filter(|&i| w[i] > 0.0) {
            let (c1, c2) = cols(i);
            for p in 0..3 {
                for q in 0..3 {
                    mm[p][q] += w[i] * (c1[p] * c1[q] + c2[p] * c2[q]);
                }
            }
        }
        let Some(y) = solve3_scaled(mm, r) else { break };
        for i in (0..nc).filter(|&i| w[i] > 0.0) {
            let (c1, c2) = cols(i);
            l[i][0] += w[i] * crate::numerics::vec3::dot(c1, y);
            l[i][1] += w[i] * crate::numerics::vec3::dot(c2, y);
            let (n, cap) = (l[i][0].hypot(l[i][1]), g.mu[i] * fz[i].max(0.0));
            if n > cap {
                let k = cap / n * (1.0 - 1e-15);
                l[i] = [l[i][0] * k, l[i][1] * k];
            }
        }
    }
    let r = residual(&l);
    let wn = 1.0 + crate::numerics::vec3::norm(g.wt);
    crate::numerics::vec3::norm(r) <= WITNESS_TOL * wn
        && (0..nc).all(|i| l[i][0].hypot(l[i][1]) <= g.mu[i] * fz[i].max(0.0) * (1.0 + 1e-15))
}

/// The halfspace h_F(a) ≥ |a·w_t| of direction a, pulled back to the chart.
fn cut(g: &GroundProblem, chart: &Chart, a: [f64; 3]) -> Option<(Vec<f64>, f64)> {
    let an = crate::numerics::vec3::norm(a);
    if !(an > 0.0 && an.is_finite()) {
        return None;
    }
    let a = a.map(|x| x / an);
    let c: Vec<f64> = (0..g.len())
        .map(|i| {
            let u = crate::numerics::vec3::dot(g.tangential_wrench(i, [1.0, 0.0]), a);
            let v = crate::numerics::vec3::dot(g.tangential_wrench(i, [0.0, 1.0]), a);
            g.mu[i] * u.hypot(v)
        })
        .collect();
    Some(chart.pull_back(&c, crate::numerics::vec3::dot(a, g.wt).abs()))
}

struct Sandwich<'a> {
    g: &'a GroundProblem,
    chart: &'a Chart,
    outer: Clipped,
    inner: Vec<Vec<f64>>,
    cuts: usize,
    solves: usize,
}

impl Sandwich<'_> {
    fn eval(&mut self, x: &[f64]) -> Option<Eval> {
        self.solves += 1;
        let (rho, lam, a, _) = gauge_socp(self.g, self.chart, Some(x))?;
        let fz = self.chart.forces(x);
        let inner = certify(self.g, &fz, rho, &lam);
        if inner {
            self.inner.push(x.to_vec());
        }
        let cut = cut(self.g, self.chart, a);
        if let Some((gv, h)) = &cut {
            self.outer.clip(gv, *h);
            self.cuts += 1;
        }
        Some(Eval { rho, inner, cut })
    }

    /// Refines along the ray c + t (v − c), t ∈ [0, 1], from the certified
    /// centre c (ρ(c) = rho_c) to the outer vertex v.
    fn ray(&mut self, c: &[f64], rho_c: f64, v: &[f64]) {
        let u: Vec<f64> = v.iter().zip(c).map(|(a, b)| a - b).collect();
        let len = u.iter().map(|x| x * x).sum::<f64>().sqrt();
        let at = |t: f64| -> Vec<f64> { c.iter().zip(&u).map(|(a, b)| a + t * b).collect() };
        // The cut's bound on the crossing: g·(c + t u) ≤ h.
        let bound = |cut: &Option<(Vec<f64>, f64)>| -> f64 {
            match cut {
                Some((gv, h)) => {
                    let gu: f64 = gv.iter().zip(&u).map(|(a, b)| a * b).sum();
                    let gc: f64 = gv.iter().zip(c).map(|(a, b)| a * b).sum();
                    if gu > 0.0 {
                        (h - gc) / gu
                    } else {
                        f64::INFINITY
                    }
                }
                None => f64::INFINITY,
            }
        };
        let Some(e) = self.eval(v) else { return };
        if e.inner {
            return;
        }
        let (mut t_lo, mut r_lo) = (0.0, rho_c);
        let (mut t_hi, mut r_hi) = (1.0, e.rho);
        let mut t_up = bound(&e.cut).min(1.0);
        for _ in 0..24 {
            if (t_up - t_lo) * len <= 1e-11 {
                break;
            }
            // Chord of the concave ρ between a point inside and one outside:
            // its root lies at or below the crossing.
            let mut t = if r_lo > r_hi {
                t_lo + (r_lo - LEVEL) / (r_lo - r_hi) * (t_hi - t_lo)
            } else {
                f64::NAN
            };
            if !(t > t_lo && t < t_up) {
                t = 0.5 * (t_lo + t_up);
            }
            let Some(e) = self.eval(&at(t)) else { return };
            t_up = t_up.min(bound(&e.cut));
            if e.inner {
                (t_lo, r_lo) = (t, e.rho);
            } else {
                (t_hi, r_hi) = (t, e.rho);
            }
        }
    }

    fn inner_measure(&mut self) -> f64 {
        if self.chart.dim() == 1 {
            let lo = self
                .inner
                .iter()
                .map(|p| p[0])
                .fold(f64::INFINITY, f64::min);
            let hi = self
                .inner
                .iter()
                .map(|p| p[0])
                .fold(f64::NEG_INFINITY, f64::max);
            self.inner = if lo <= hi {
                vec![vec![lo], vec![hi]]
            } else {
                Vec::new()
            };
            return (hi - lo).max(0.0);
        }
        self.inner = hull(&self.inner);
        Clipped::Polygon(self.inner.iter().map(|p| [p[0], p[1]]).collect()).measure()
    }

    /// Whether v lies in the inner hull (to `tol`).
    fn covered(&self, v: &[f64], tol: f64) -> bool {
        let q = &self.inner;
        if q.is_empty() {
            return false;
        }
        if self.chart.dim() == 1 {
            return v[0] >= q[0][0] - tol && v[0] <= q[1][0] + tol;
        }
        if q.len() < 3 {
            return q.iter().any(|p| (p[0] - v[0]).hypot(p[1] - v[1]) <= tol);
        }
        (0..q.len()).all(|k| {
            let (a, b) = (&q[k], &q[(k + 1) % q.len()]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let cr = ex * (v[1] - a[1]) - ey * (v[0] - a[0]);
            cr >= -tol * ex.hypot(ey)
        })
    }
}

/// Convex hull of chart points, counter-clockwise.
fn hull(p: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let q: Vec<[f64; 2]> = p.iter().map(|q| [q[0], q[1]]).collect();
    convex_hull(&q, 0.0)
        .into_iter()
        .map(|i| q[i].to_vec())
        .collect()
}

/// Brackets vol(S) under the cone in `chart` (n_z ∈ {1, 2}) until
/// (outer − inner)/vol(V_N) ≤ `width` (a fraction) or `max_solves` SOCPs
/// are spent. `vn` is V_N clipped in the chart. `None` when the chart is
/// not 1- or 2-dimensional or the solver fails at the centre.
pub(crate) fn cone_bracket(
    g: &GroundProblem,
    chart: &Chart,
    vn: &Clipped,
    width: f64,
    max_solves: usize,
) -> Option<ConeBracket> {
    debug_assert_eq!(g.model, FrictionModel::Cone);
    let nz = chart.dim();
    if !(1..=2).contains(&nz) {
        return None;
    }
    let vol = vn.measure();
    let mut sw = Sandwich {
        g,
        chart,
        outer: vn.clone(),
        inner: Vec::new(),
        cuts: 0,
        solves: 0,
    };
    // The centre: ρ's maximiser over V_N, pulled towards V_N's centroid
    // while ρ stays certifiably above 1 (concavity: ρ((1−t)c + t m) ≥
    // (1−t)ρ(c)).
    sw.solves += 1;
    let (rho_max, _, _, xmax) = gauge_socp(g, chart, None)?;
    let verts = vn.vertices();
    let m: Vec<f64> = (0..nz)
        .map(|k| verts.iter().map(|v| v[k]).sum::<f64>() / verts.len().max(1) as f64)
        .collect();
    let mut centre = None;
    if rho_max > 1.0 {
        let t = (0.5 * (rho_max - 1.0) / rho_max).min(0.5);
        for tt in [t, 0.0] {
            let c: Vec<f64> = xmax.iter().zip(&m).map(|(a, b)| a + tt * (b - a)).collect();
            if let Some(e) = sw.eval(&c) {
                if e.inner {
                    centre = Some((c, e.rho));
                    break;
                }
            }
        }
    }
    let tol = 1e-12 * (1.0 + g.b[0].abs());
    // Outer vertices already aimed at: one left uncovered is a point of ∂S
    // within ~1e-9 of the inner hull (see LEVEL), not worth another ray.
    let mut tried: Vec<Vec<f64>> = Vec::new();
    for _ in 0..64 {
        let inner = sw.inner_measure();
        let outer = sw.outer.measure();
        if outer - inner <= width * vol || sw.solves >= max_solves {
            break;
        }
        let targets: Vec<Vec<f64>> = sw
            .outer
            .vertices()
            .into_iter()
            .filter(|v| !sw.covered(v, tol))
            .filter(|v| {
                !tried.iter().any(|w| {
                    w.iter()
                        .zip(v)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max)
                        <= tol
                })
            })
            .collect();
        tried.extend(targets.iter().cloned());
        if targets.is_empty() {
            break;
        }
        for v in targets {
            match &centre {
                Some((c, rc)) => sw.ray(&c.clone(), *rc, &v),
                // No certified interior (S empty or without area): cutting
                // planes at the outer vertices alone shrink the outer bound.
                None => {
                    sw.eval(&v);
                }
            }
            if sw.solves >= max_solves {
                break;
            }
        }
    }
    let inner = sw.inner_measure();
    // Both ends hold to ~1e-12 of vol(V_N) (rounding, WITNESS_TOL): where
    // S's boundary is straight they may cross by that much; keep the order.
    let outer = sw.outer.measure();
    let (inner, outer) = (inner.min(outer), inner.max(outer));
    Some(ConeBracket {
        inner,
        outer,
        inner_points: sw.inner,
        cuts: sw.cuts,
        solves: sw.solves,
    })
}
