//! The thesis' grid search (§4.3, Case 1; Table 6.1): grid points k·h_s in
//! the independent F_z's of a chart, counted in V_N and in S.

use serde::Serialize;

use super::Percentage;
use crate::error::{Error, Result};
use crate::polytope::membership::Membership;
use crate::polytope::tangential::tangential_witness;
use crate::polytope::{Chart, GroundProblem};

/// One grid point of the thesis' search (a row of Table 6.1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GridPoint {
    /// The independent F_z's, N.
    pub coordinates: Vec<f64>,
    /// All F_z1 … F_zn, N.
    pub normal_forces: Vec<f64>,
    /// Whether the point is proven to lie in S (false also for an
    /// undecided point, counted in [`Grid::undecided`]).
    pub stable: bool,
    /// Witness friction forces (F_xi, F_yi) in the plane frame, N, for
    /// stable points (when the grid has at most 10⁴ points).
    pub tangential: Option<Vec<[f64; 2]>>,
}

/// The thesis' grid search.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grid {
    /// h_s, N.
    pub hs: f64,
    /// Grid points in V_N.
    pub points: usize,
    /// Of which stable.
    pub stable: usize,
    /// Of which undecided (the cone only: between the bracketing pyramids,
    /// with neither a re-checked witness nor a separating direction); PS is
    /// then unknown, bracketed by `stable` and `stable + undecided`.
    #[serde(skip_serializing_if = "is_zero")]
    pub undecided: usize,
    /// Every grid point in V_N, in lexicographic order of the coordinates.
    pub nodes: Vec<GridPoint>,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// Largest number of grid points searched.
const MAX_GRID: f64 = 1e7;

pub(super) fn grid(
    g: &GroundProblem,
    hs: f64,
    independent: Option<&[usize]>,
    base: Percentage,
) -> Result<Percentage> {
    if !(hs.is_finite() && hs > 0.0) {
        return Err(Error::invalid(
            "method.hs",
            format!("must be a positive number of newtons, got {hs}"),
        ));
    }
    let chart = Chart::new(g, independent)?;
    let nz = chart.dim();
    let h = hs / g.scale;
    let side = g.b[0].max(0.0);
    let k_max = (side / h + 1e-9).floor();
    if (k_max + 1.0).powi(nz as i32) > MAX_GRID {
        return Err(Error::invalid(
            "method.hs",
            format!("h_s = {hs} N gives more than {MAX_GRID} grid points in {nz} dimensions"),
        ));
    }
    let k_max = k_max as usize;
    let member = Membership::new(g, base.model);
    let tol = 1e-9 * (1.0 + side);
    let mut nodes = Vec::new();
    let mut idx = vec![0usize; nz];
    let mut f = vec![0.0; nz];
    'outer: loop {
        for (x, k) in f.iter_mut().zip(&idx) {
            *x = *k as f64 * h;
        }
        let mut fz = chart.forces(&f);
        if fz.iter().all(|x| *x >= -tol) {
            fz.iter_mut().for_each(|x| *x = x.max(0.0));
            let stable = member.contains(g, &fz);
            nodes.push((f.clone(), fz, stable));
        }
        // Next multi-index, last coordinate fastest.
        let mut d = nz;
        loop {
            if d == 0 {
                break 'outer;
            }
            d -= 1;
            idx[d] += 1;
            if idx[d] <= k_max {
                break;
            }
            idx[d] = 0;
        }
    }
    let witnesses = nodes.len() <= 10_000;
    let undecided = nodes.iter().filter(|n| n.2.is_none()).count();
    let nodes: Vec<GridPoint> = nodes
        .into_iter()
        .map(|(f, fz, stable)| {
            let tangential = (stable == Some(true) && witnesses)
                .then(|| tangential_witness(g, base.model, &fz))
                .flatten()
                .map(|lam| {
                    lam.iter()
                        .enumerate()
                        .map(|(i, l)| {
                            let w = g.tangential_wrench(i, *l);
                            [w[0] * g.scale, w[1] * g.scale]
                        })
                        .collect()
                });
            GridPoint {
                coordinates: g.newtons(&f),
                normal_forces: g.newtons(&fz),
                stable: stable == Some(true),
                tangential,
            }
        })
        .collect();
    let points = nodes.len();
    let stable = nodes.iter().filter(|n| n.stable).count();
    let pct = |n: usize| 100.0 * n as f64 / points as f64;
    let (value, interval, unknown) = match undecided {
        0 => ((points > 0).then(|| pct(stable)), None, None),
        u => (
            None,
            Some([pct(stable), pct(stable + u)]),
            Some(format!(
                "{u} of {points} grid points stayed undecided (between the cone's bracketing pyramids, the tangential SOCP gave no re-checked witness or separating direction): PS lies in [{:.2}, {:.2}] %",
                pct(stable),
                pct(stable + u)
            )),
        ),
    };
    Ok(Percentage {
        value,
        interval,
        unknown,
        potentially_stable: stable > 0,
        grid: Some(Grid {
            hs,
            points,
            stable,
            undecided,
            nodes,
        }),
        ..base
    })
}
