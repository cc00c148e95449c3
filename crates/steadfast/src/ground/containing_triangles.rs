//! The vertices of V_N (eq. 4.22) without trying every triple: a basic
//! feasible solution on contacts {i, j, k} writes the centre of pressure p
//! as a convex combination of P_i, P_j, P_k (row 1 of (4.22) is the total
//! load, rows 2–3 its moments), so the vertices are exactly the contact
//! triangles that contain p. Sorting the contacts by angle about p, the
//! triangle (a, b, c) (angular order) contains p iff each of its three
//! angular gaps is below π, and for fixed (a, b) those c form one contiguous
//! run of the sorted order: the containing triples are listed with O(1)
//! work each, after an O(n_c²) degeneracy check and an O(n_c log n_c) sort.
//!
//! Where p is (nearly) on a contact or on a line through two contacts,
//! triangles with p on their boundary are vertices with a zero load, and the
//! strict angular test would miss them: then every triple is tried
//! ([`for_each_vertex`]), which is exact there too.

use crate::ground::problem::GroundProblem;
use crate::ground::valid_normal_forces::{for_each_vertex, Vertex, FEAS};
use crate::numerics::solve::solve3;

/// Relative tolerance below which p counts as on a contact or on the line
/// through two contacts (sine of the angle they make at p).
const COLLINEAR: f64 = 1e-9;

/// Calls `visit` on every vertex of V_N (as [`for_each_vertex`] does, in
/// another order); stops early when `visit` returns false.
pub(crate) fn for_each_vertex_by_angle(g: &GroundProblem, mut visit: impl FnMut(Vertex) -> bool) {
    let nc = g.len();
    let b = g.b;
    // p from b = Σ F_zi (1, y_i, −x_i): y_p = b₂/b₁, x_p = −b₃/b₁.
    if b[0] <= FEAS {
        return for_each_vertex(g, visit);
    }
    let p = [-b[2] / b[0], b[1] / b[0]];
    let d: Vec<[f64; 2]> = g
        .points
        .iter()
        .map(|q| [q[0] - p[0], q[1] - p[1]])
        .collect();
    let r: Vec<f64> = d.iter().map(|v| v[0].hypot(v[1])).collect();
    let reach = r.iter().copied().fold(0.0, f64::max).max(1.0);
    let degenerate = r.iter().any(|&ri| ri <= COLLINEAR * reach)
        || (0..nc).any(|i| {
            (i + 1..nc)
                .any(|j| (d[i][0] * d[j][1] - d[i][1] * d[j][0]).abs() <= COLLINEAR * r[i] * r[j])
        });
    if degenerate {
        return for_each_vertex(g, visit);
    }
    let mut order: Vec<(f64, usize)> = d
        .iter()
        .enumerate()
        .map(|(i, v)| (v[1].atan2(v[0]), i))
        .collect();
    order.sort_by(|x, y| x.0.total_cmp(&y.0));
    let th: Vec<f64> = order.iter().map(|o| o.0).collect();
    let pi = std::f64::consts::PI;
    // first[a]: the first sorted index whose angle exceeds θ_a + π.
    let first_beyond = |t: f64| th.partition_point(|&x| x <= t);
    let a_z: Vec<[f64; 3]> = (0..nc).map(|i| g.a_z(i)).collect();
    for a in 0..nc {
        let lo = first_beyond(th[a] + pi);
        for bi in a + 1..nc {
            if th[bi] - th[a] >= pi {
                break;
            }
            // c > b with θ_c ∈ (θ_a + π, θ_b + π): gaps b→c and c→a below π.
            let hi = first_beyond(th[bi] + pi);
            for c in lo.max(bi + 1)..hi {
                let mut s = [order[a].1, order[bi].1, order[c].1];
                s.sort_unstable();
                let Some(x) = solve3(s.map(|i| a_z[i]), b) else {
                    continue;
                };
                let v = Vertex {
                    support: s,
                    forces: x.map(|f| f.max(0.0)),
                };
                if !visit(v) {
                    return;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{ContactProblem, ContactSet, FrictionModel};
    use crate::loads::GroundReaction;

    fn sorted(mut v: Vec<Vertex>) -> Vec<[usize; 3]> {
        v.sort_by_key(|v| v.support);
        v.iter().map(|v| v.support).collect()
    }

    #[test]
    fn angular_enumeration_lists_the_same_vertices() {
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in [4usize, 5, 7, 12, 20] {
            for _ in 0..20 {
                let pts: Vec<[f64; 3]> = (0..n).map(|_| [rnd(), rnd(), 0.0]).collect();
                let set = ContactSet::on_ground(&pts, 0.5).unwrap();
                let pr = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
                let cop = [rnd() * 0.6 + 0.2, rnd() * 0.6 + 0.2];
                let r = GroundReaction::new([0.0, 0.0, 1.0], [cop[1], -cop[0], 0.0]).unwrap();
                let g = GroundProblem::new(&pr, &r).unwrap();
                let mut all = Vec::new();
                for_each_vertex(&g, |v| {
                    all.push(v);
                    true
                });
                let mut fast = Vec::new();
                for_each_vertex_by_angle(&g, |v| {
                    fast.push(v);
                    true
                });
                assert_eq!(sorted(all), sorted(fast), "n = {n}");
            }
        }
    }
}
