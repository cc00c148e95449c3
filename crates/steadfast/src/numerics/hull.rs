//! The one 2-D convex hull of the crate (Andrew's monotone chain), used for
//! the contact polygon of §5.6, for the contacts that generate the wrench
//! cone, and for the certified inner polygon of S under the cone.

/// Vertices of the convex hull of `points`, as indices into `points`:
/// counter-clockwise, starting from the lexicographically smallest point
/// (x, then y, by `total_cmp`). Repeated points count once (the first
/// index). Turns are measured in coordinates centred on the points' bounding
/// box, so the test is the same wherever the footprint lies: with `D` the
/// footprint's half-extent (the largest centred |coordinate|) a point whose
/// turn is at most `collinear_tol`·D² lies on an edge and is dropped; when
/// `collinear_tol` > 0, so is one whose turn is within what the coordinates
/// themselves carry (16ε·|p|max·D: a point given at 1e5 m is known to
/// ulp(1e5 m) only). Fewer than three distinct points give the distinct ones
/// in lexicographic order; collinear points give the two ends of their
/// segment. The caller validates finiteness: NaN sorts last and is not
/// rejected here.
pub(crate) fn convex_hull(points: &[[f64; 2]], collinear_tol: f64) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    // Stable, so among repeated points the first index is kept.
    order.sort_by(|&a, &b| {
        let (p, q) = (points[a], points[b]);
        p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]))
    });
    order.dedup_by(|a, b| points[*a] == points[*b]);
    if order.len() < 3 {
        return order;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in &order {
        for k in 0..2 {
            lo[k] = lo[k].min(points[i][k]);
            hi[k] = hi[k].max(points[i][k]);
        }
    }
    let centre = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let centred: Vec<[f64; 2]> = points
        .iter()
        .map(|p| [p[0] - centre[0], p[1] - centre[1]])
        .collect();
    let extent = order
        .iter()
        .flat_map(|&i| centred[i])
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let eps = if collinear_tol > 0.0 {
        let far = lo.iter().chain(&hi).fold(0.0_f64, |m, v| m.max(v.abs()));
        collinear_tol * extent * extent + 16.0 * f64::EPSILON * far * extent
    } else {
        0.0
    };
    let turn = |o: usize, a: usize, b: usize| {
        let (o, a, b) = (centred[o], centred[a], centred[b]);
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<usize> = Vec::with_capacity(2 * order.len());
    for pass in 0..2 {
        let start = hull.len();
        let chain: Box<dyn Iterator<Item = &usize>> = if pass == 0 {
            Box::new(order.iter())
        } else {
            Box::new(order.iter().rev())
        };
        for &p in chain {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], p) <= eps
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop(); // the last point starts the other chain
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::convex_hull;

    fn pts(idx: &[usize], p: &[[f64; 2]]) -> Vec<[f64; 2]> {
        idx.iter().map(|&i| p[i]).collect()
    }

    #[test]
    fn square_with_interior_edge_and_repeated_points_keeps_its_corners_ccw() {
        let p = [
            [1.0, 1.0],
            [0.5, 0.5], // interior
            [0.0, 0.0],
            [1.0, 0.0],
            [0.5, 0.0], // on an edge
            [0.0, 1.0],
            [1.0, 1.0], // repeated
            [0.0, 0.0], // repeated
        ];
        let h = convex_hull(&p, 0.0);
        assert_eq!(h, vec![2, 3, 0, 5]);
        assert_eq!(
            pts(&h, &p),
            vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
        );
    }

    #[test]
    fn collinear_points_give_the_two_ends() {
        let p = [[1.0, 1.0], [0.0, 0.0], [2.0, 2.0], [3.0, 3.0], [2.0, 2.0]];
        assert_eq!(convex_hull(&p, 0.0), vec![1, 3]);
        assert_eq!(convex_hull(&p, 1e-12), vec![1, 3]);
    }

    #[test]
    fn repeated_points_alone_give_one_or_two_points() {
        assert_eq!(convex_hull(&[[3.0, 1.0], [3.0, 1.0]], 0.0), vec![0]);
        assert_eq!(
            convex_hull(&[[2.0, 0.0], [1.0, 0.0], [2.0, 0.0]], 0.0),
            vec![1, 0]
        );
        assert!(convex_hull(&[], 0.0).is_empty());
    }

    #[test]
    fn the_tolerance_drops_nearly_collinear_points_only_when_asked() {
        // (0.5, 1e-14) is 1e-14 off the edge from (0, 0) to (1, 0).
        let p = [[0.0, 0.0], [0.5, -1e-14], [1.0, 0.0], [0.5, 1.0]];
        assert_eq!(convex_hull(&p, 0.0), vec![0, 1, 2, 3]);
        assert_eq!(convex_hull(&p, 1e-12), vec![0, 2, 3]);
    }

    #[test]
    fn the_hull_of_a_footprint_is_the_same_wherever_it_lies() {
        // An L of three 6 cm squares (12 corners, 5 hull vertices), moved
        // from the origin out to 1e8 m: the tolerance follows the footprint,
        // not the coordinates (it was 1e-12·|x|max², which dropped a real
        // vertex from 65 km on).
        let d = 0.06;
        let mut base = Vec::new();
        for (cx, cy) in [(0.0, 0.0), (d, 0.0), (0.0, d)] {
            for (sx, sy) in [(0.0, 0.0), (d, 0.0), (d, d), (0.0, d)] {
                base.push([cx + sx, cy + sy]);
            }
        }
        let at_origin = convex_hull(&base, 1e-12);
        assert_eq!(at_origin.len(), 5);
        for shift in [1e3, 5e4, 6.5e4, 8e4, 9e4, 1e5, 1e6, 1e7, 1e8] {
            for dir in [[1.0, 0.0], [0.0, -1.0], [0.6, 0.8]] {
                let moved: Vec<[f64; 2]> = base
                    .iter()
                    .map(|p| [p[0] + dir[0] * shift, p[1] + dir[1] * shift])
                    .collect();
                let h = convex_hull(&moved, 1e-12);
                assert_eq!(h.len(), 5, "shift {shift} along {dir:?}: {h:?}");
                let mut a = at_origin.clone();
                let mut b = h.clone();
                a.sort_unstable();
                b.sort_unstable();
                assert_eq!(a, b, "shift {shift} along {dir:?}");
            }
        }
    }
}
