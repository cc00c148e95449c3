//! The thesis' grid search (§4.3, Case 1; Table 6.1): grid points k·h_s in
//! the independent F_z's of a chart, counted in V_N and in S.

use super::outcome::{Grid, GridPoint, Percentage, PercentageDetail};
use crate::error::{Error, Result};
use crate::ground::membership::Membership;
use crate::ground::tangential::tangential_witness;
use crate::ground::valid_normal_forces::for_each_vertex;
use crate::ground::{Chart, GroundProblem};

/// The error of a grid coarser than V_N: `than` says what h_s exceeds,
/// `limit` (N) is the largest h_s that passes.
fn coarse(hs: f64, than: String, limit: f64) -> Error {
    // Six significant digits, rounded down so that the value given passes.
    let digits = 10f64.powi(5 - limit.abs().log10().floor() as i32);
    let limit = if limit > 0.0 && digits.is_finite() {
        (limit * digits).floor() / digits
    } else {
        limit
    };
    Error::invalid(
        "method.hs",
        format!(
            "h_s = {} N is larger than {than}, so the grid measures no volume; take h_s ≤ {} N (several times smaller for a meaningful PS), or the exact or Monte Carlo method",
            short(hs),
            short(limit)
        ),
    )
}

/// A force for a message: plain in [10⁻³, 10⁶), else with an exponent
/// (`1e300`, not three hundred digits).
fn short(x: f64) -> String {
    if x != 0.0 && !(1e-3..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{}", (x * 1e9).round() / 1e9)
    }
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
    // Every F_z of V_N lies in [0, F_Rz] (the F_z's are ≥ 0 and sum to
    // F_Rz, eq. 4.22): a coarser grid holds at most its origin. Checked
    // first, as it costs nothing whatever n_c.
    let side = g.b[0].max(0.0);
    if h > side * (1.0 + 1e-9) {
        return Err(coarse(
            hs,
            format!(
                "the total normal load F_Rz = {} N, which bounds every F_z of V_N (the grid would hold at most one point)",
                short(side * g.scale)
            ),
            side * g.scale,
        ));
    }
    let k_max = (side / h + 1e-9).floor();
    if (k_max + 1.0).powi(nz as i32) > MAX_GRID {
        return Err(Error::invalid(
            "method.hs",
            format!("h_s = {hs} N gives more than {MAX_GRID} grid points in {nz} dimensions"),
        ));
    }
    // V_N's extent along each independent F_z, from its vertices (V_N is
    // their convex hull): h_s beyond it leaves at most one slice of grid
    // points across V_N in that direction, which measures no volume. Past
    // the check above n_z ≤ 23, so the O(n_c³) vertex pass is small.
    let (mut lo, mut hi) = (vec![f64::INFINITY; nz], vec![f64::NEG_INFINITY; nz]);
    for_each_vertex(g, |v| {
        for (j, &i) in chart.independent.iter().enumerate() {
            let f = v
                .support
                .iter()
                .position(|&s| s == i)
                .map_or(0.0, |t| v.forces[t]);
            lo[j] = lo[j].min(f);
            hi[j] = hi[j].max(f);
        }
        true
    });
    for (j, &i) in chart.independent.iter().enumerate() {
        let extent = (hi[j] - lo[j]).max(0.0);
        if h > extent * (1.0 + 1e-9) {
            return Err(coarse(
                hs,
                format!(
                    "V_N's extent along F_z{} ({} N, from its vertices; the grid would cut V_N in at most one slice across that axis)",
                    i + 1,
                    short(extent * g.scale)
                ),
                extent * g.scale,
            ));
        }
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
            Some(crate::stability::UnknownReason::GridPointsUndecided {
                undecided: u,
                points,
                interval: [pct(stable), pct(stable + u)],
            }),
        ),
    };
    Ok(Percentage {
        value,
        interval,
        unknown,
        potentially_stable: stable > 0,
        detail: PercentageDetail::Grid(Some(Grid {
            hs,
            points,
            stable,
            undecided,
            nodes,
        })),
        ..base
    })
}
