//! The statical-equivalence equations (4.4) in the matrix form of the
//! thesis: \[A_nc\]·x = b (eq. 4.7) and its decoupling (eqs. 4.8, 4.9) for
//! contacts on the ground plane z = O_z with normal +z.
//!
//! The general solver never needs these: it builds the 6×3n_c system from
//! each contact's own frame, which equals (4.7) up to the order of rows and
//! columns for ground contacts. They are here for readers of the thesis and
//! for structure-exploiting code (the normal forces meet b₁ alone).

use crate::contact::ContactProblem;
use crate::error::{Error, Result};
use crate::loads::GroundReaction;

/// b of eq. (4.7): (F_Rz, M_Ox, M_Oy, F_Rx, F_Ry, M_Oz).
pub fn right_hand_side(r: &GroundReaction) -> [f64; 6] {
    [
        r.force[2],
        r.moment[0],
        r.moment[1],
        r.force[0],
        r.force[1],
        r.moment[2],
    ]
}

/// Three rows of a coefficient matrix, each a dense row.
pub type Rows3 = [Vec<f64>; 3];

/// \[A_nc,11\] (3×n_c, columns a_zi = (1, r_yi, −r_xi)) and \[A_nc,22\] (3×2n_c,
/// columns for F_x1…F_xn then F_y1…F_yn) of eqs. (4.8), (4.9), with r_i
/// taken from O. Errors unless every contact has normal +z and lies in the
/// plane of O.
pub fn decoupled(problem: &ContactProblem) -> Result<(Rows3, Rows3)> {
    let o = problem.origin();
    let frames = problem.contacts().frames();
    let tol = 1e-9 * problem.lever();
    let n = frames.len();
    let (mut a11, mut a22) = (
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        [vec![0.0; 2 * n], vec![0.0; 2 * n], vec![0.0; 2 * n]],
    );
    for (i, f) in frames.iter().enumerate() {
        let ground = (f.normal[2] - 1.0).abs() < 1e-12 && (f.position[2] - o[2]).abs() <= tol;
        if !ground {
            return Err(Error::invalid(
                format!("contacts[{i}]"),
                "the decoupled form (4.8), (4.9) needs every contact on the ground plane through O with normal +z",
            ));
        }
        let (rx, ry) = (f.position[0] - o[0], f.position[1] - o[1]);
        a11[0][i] = 1.0;
        a11[1][i] = ry;
        a11[2][i] = -rx;
        a22[0][i] = 1.0;
        a22[1][n + i] = 1.0;
        a22[2][i] = -ry;
        a22[2][n + i] = rx;
    }
    Ok((a11, a22))
}

/// \[A_nc\] of eq. (4.7): 6 rows × 3n_c columns ordered F_z1…F_zn, F_x1…F_xn,
/// F_y1…F_yn; block diagonal with \[A_nc,11\] and \[A_nc,22\].
pub fn coefficient_matrix(problem: &ContactProblem) -> Result<Vec<Vec<f64>>> {
    let (a11, a22) = decoupled(problem)?;
    let n = a11[0].len();
    let mut a = vec![vec![0.0; 3 * n]; 6];
    for k in 0..3 {
        a[k][..n].copy_from_slice(&a11[k]);
        a[3 + k][n..].copy_from_slice(&a22[k]);
    }
    Ok(a)
}
