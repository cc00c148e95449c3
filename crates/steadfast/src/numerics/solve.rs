//! Small dense solves: 3×3 determinants and Cramer's rule, the size of the
//! three dependent normal forces of a chart (eq. 4.24) and of the tangential
//! rows (F_x, F_y, M_z) of (4.9).

/// det[c₀ c₁ c₂].
pub(crate) fn det3(c: [[f64; 3]; 3]) -> f64 {
    c[0][0] * (c[1][1] * c[2][2] - c[2][1] * c[1][2])
        - c[1][0] * (c[0][1] * c[2][2] - c[2][1] * c[0][2])
        + c[2][0] * (c[0][1] * c[1][2] - c[1][1] * c[0][2])
}

/// Solves [c₀ c₁ c₂]·x = b (columns c_k) by Cramer's rule.
pub(crate) fn solve3(c: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let d = det3(c);
    if d.abs() < 1e-12 {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut m = c;
        m[k] = b;
        *xk = det3(m) / d;
    }
    Some(x)
}

/// Solves the symmetric 3×3 system m·y = r by Cramer's rule, with no
/// absolute threshold on the determinant (m's scale follows the weights).
pub(crate) fn solve3_scaled(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let d = det3(m);
    let scale = m.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
    if d.is_nan() || d.abs() <= 1e-14 * scale.powi(3) {
        return None;
    }
    let mut y = [0.0; 3];
    for (k, yk) in y.iter_mut().enumerate() {
        let mut c = m;
        c[k] = r;
        *yk = det3(c) / d;
    }
    Some(y)
}

/// A least-squares solution of the symmetric positive semi-definite system
/// `a`·y = `b` (6×6): Gaussian elimination with full pivoting, where a pivot
/// below 1e-12 of the largest diagonal entry ends the elimination and the
/// remaining unknowns are 0 (the system's null space is left alone). `None`
/// for a zero or non-finite matrix.
pub(crate) fn solve6_semidefinite(mut a: [[f64; 6]; 6], mut b: [f64; 6]) -> Option<[f64; 6]> {
    let big = (0..6).map(|i| a[i][i].abs()).fold(0.0, f64::max);
    if !(big > 0.0 && big.is_finite()) {
        return None;
    }
    let mut perm = [0, 1, 2, 3, 4, 5];
    let mut rank = 0;
    for k in 0..6 {
        // Largest remaining diagonal entry: symmetric pivoting keeps the
        // remaining block symmetric and semi-definite.
        let (p, v) = (k..6)
            .map(|i| (i, a[i][i]))
            .fold((k, f64::NEG_INFINITY), |m, x| if x.1 > m.1 { x } else { m });
        if v <= 1e-12 * big {
            break;
        }
        a.swap(k, p);
        for row in a.iter_mut() {
            row.swap(k, p);
        }
        b.swap(k, p);
        perm.swap(k, p);
        let (pivot_row, bk) = (a[k], b[k]);
        for (row, bi) in a.iter_mut().zip(b.iter_mut()).skip(k + 1) {
            let f = row[k] / pivot_row[k];
            for (v, p) in row.iter_mut().zip(&pivot_row).skip(k) {
                *v -= f * p;
            }
            *bi -= f * bk;
        }
        rank = k + 1;
    }
    let mut y = [0.0; 6];
    for k in (0..rank).rev() {
        let s: f64 = (k + 1..rank).map(|j| a[k][j] * y[j]).sum();
        y[k] = (b[k] - s) / a[k][k];
    }
    let mut out = [0.0; 6];
    for (k, &p) in perm.iter().enumerate() {
        out[p] = y[k];
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

#[cfg(test)]
mod semidefinite_tests {
    use super::solve6_semidefinite;

    #[test]
    fn a_full_rank_system_is_solved_and_a_singular_one_in_its_range() {
        let mut a = [[0.0; 6]; 6];
        for (i, row) in a.iter_mut().enumerate() {
            row[i] = (i + 1) as f64;
        }
        a[0][1] = 0.5;
        a[1][0] = 0.5;
        let y = solve6_semidefinite(a, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
        for (i, row) in a.iter().enumerate() {
            let r: f64 = row.iter().zip(&y).map(|(p, q)| p * q).sum();
            assert!((r - (i + 1) as f64).abs() < 1e-12, "row {i}: {r}");
        }
        // Rank 5: the last unknown is in the null space and stays 0.
        a[5][5] = 0.0;
        let y = solve6_semidefinite(a, [1.0, 2.0, 3.0, 4.0, 5.0, 0.0]).unwrap();
        assert_eq!(y[5], 0.0);
        assert!((y[4] - 1.0).abs() < 1e-12);
        assert!(solve6_semidefinite([[0.0; 6]; 6], [1.0; 6]).is_none());
    }
}
