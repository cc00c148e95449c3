//! Thesis chapter 4 and Cases 1 and 6 (§6.3, §6.6) as acceptance tests.

use crate::common::{case1, D};

use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::{GroundReaction, Loads, PointForce};
use steadfast::stability::{mu_min, potential_stability, robustness_margin, Margin, MuMin};

fn models() -> Vec<FrictionModel> {
    let mut v: Vec<_> = [4, 6, 8, 10, 12]
        .iter()
        .map(|&n| FrictionModel::pyramid(n).unwrap())
        .collect();
    v.extend([4, 8, 12].iter().map(|&n| FrictionModel::outer(n).unwrap()));
    v.push(FrictionModel::Cone);
    v
}

#[test]
fn case1_loads_match_the_thesis() {
    let (_, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let want = [0.0, 0.0, 1.0, 0.03, -0.03, -0.01];
    for (a, b) in r.as_array().iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}

#[test]
fn case1_is_potentially_stable_under_every_model() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    for m in models() {
        let v = potential_stability(&p.with_model(m), &r);
        assert!(v.is_stable(), "{m}: {v:?}");
    }
}

fn case6() -> (ContactProblem, GroundReaction) {
    let floor = [[0.0, 0.0, 0.0], [0.0, D, 0.0], [D, D, 0.0], [D, 0.0, 0.0]];
    let wall = [[0.0, D, 0.0], [0.0, D, D], [D, D, D], [D, D, 0.0]];
    let mut contacts: Vec<Contact> = floor.iter().map(|&p| Contact::ground(p)).collect();
    contacts.extend(
        wall.iter()
            .map(|&p| Contact::ground(p).with_normal([0.0, -1.0, 0.0])),
    );
    let set = ContactSet::new(&contacts, 0.3).unwrap();
    let mut loads = Loads::weight(1.0 / 9.81, [D / 2.0, D / 2.0, D / 2.0]);
    loads.gravity = [0.0, 0.0, -9.81];
    loads.forces.push(PointForce {
        force: [0.01, 5.0, -5.0],
        point: [D / 2.0, D / 2.0, D],
    });
    let r = loads.ground_reaction([0.0; 3]).unwrap();
    (
        ContactProblem::new(set, FrictionModel::pyramid(4).unwrap()),
        r,
    )
}

#[test]
fn case6_loads_match_the_thesis_to_printed_precision() {
    let (_, r) = case6();
    let want = [-0.01, -5.0, 6.0, 0.48, -0.1806, -0.1497];
    for (a, b) in r.as_array().iter().zip(want) {
        assert!((a - b).abs() < 5e-5, "{a} vs {b}");
    }
}

#[test]
fn case6_is_potentially_stable_under_every_model() {
    let (p, r) = case6();
    for m in models() {
        let v = potential_stability(&p.with_model(m), &r);
        assert!(v.is_stable(), "{m}: {v:?}");
    }
}

fn fig47(centred: bool) -> (ContactProblem, GroundReaction) {
    let h = if centred { D / 2.0 } else { 0.0 };
    let pts = [
        [-h, -h, 0.0],
        [-h, D - h, 0.0],
        [D - h, D - h, 0.0],
        [D - h, -h, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.3).unwrap();
    let r = GroundReaction::new([0.2, 0.1, 5.0], [0.01, 0.01, 0.05]).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap())
        .with_origin([0.0; 3])
        .unwrap();
    (p, r)
}

#[test]
fn fig47_with_p1_at_a_corner_is_infeasible_for_every_mu() {
    let (p, r) = fig47(false);
    assert_eq!(mu_min(&p, &r), MuMin::Never);
    let v = potential_stability(&p, &r);
    assert!(v.is_unstable(), "{v:?}");
}

#[test]
fn fig47_centred_mu_min_is_bracketed_by_certified_verdicts() {
    let (p, r) = fig47(true);
    for m in models() {
        let p = p.with_model(m);
        let MuMin::Value(mu) = mu_min(&p, &r) else {
            panic!("{m}: no mu_min")
        };
        let at = |mu: f64| {
            let q = ContactProblem::new(p.contacts().with_common_mu(mu), m)
                .with_origin([0.0; 3])
                .unwrap();
            potential_stability(&q, &r)
        };
        assert!(at(mu + 1e-6).is_stable(), "{m} {mu}");
        let below = at(mu - 1e-6);
        assert!(below.is_unstable(), "{m} {mu} {below:?}");
        eprintln!("{m}: mu_min = {mu:.10}");
    }
}

#[test]
fn margin_signs() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let v = potential_stability(&p, &r);
    let Margin::Value(m) = robustness_margin(&p, &r, &v) else {
        panic!()
    };
    assert!(m > 0.0, "{m}");
    let (p, r) = fig47(false);
    let v = potential_stability(&p, &r);
    let Margin::Value(m) = robustness_margin(&p, &r, &v) else {
        panic!()
    };
    assert!(m < 0.0, "{m}");
}

/// The thesis' printed LP solution of Case 6 (its 18 free variables, the
/// other six from eqs. 6.2), checked against (6.1) and the friction
/// pyramids (4.16), (6.4) to the 6 digits it prints.
#[test]
fn case6_printed_solution_is_a_witness_to_printed_precision() {
    let (p, r) = case6();
    // [F_x, F_y, F_z] of P1..P8; P1..P3's components solved from (6.2).
    let d = D;
    let (fz4, fz5, fz7) = (1.10897e-15, -0.768973, -0.624388);
    let (fx3, fx4, fx5, fx7) = (0.638517, -1.20692e-17, -0.553733, -0.624388);
    let (fy2, fy3, fy5, fy6, fy7) = (0.729727, 0.638517, -3.62498, -7.61448e-16, -2.94339);
    let fz1 = 6.0 - 0.48 / d - fy6 - fy7 - fz4;
    let fx1 = -0.01 - 0.1497 / d - fx4 - fy3 - fy7;
    let fy1 = -5.0 - fy2 - fy3 - fy5 - fy6 - fy7;
    let fz2 = 0.2994 / d - fx7 + fy6 + fy7 + fz4 - fz5;
    let fx2 = 0.1497 / d - fx3 - fx5 - fx7 + fy3 + fy7;
    let fz3 = 0.1806 / d + fx7 - fz4 - fz7;
    let forces = [
        [fx1, fy1, fz1],
        [fx2, fy2, fz2],
        [fx3, fy3, fz3],
        [fx4, 0.0, fz4],
        [fx5, fy5, fz5],
        [0.0, fy6, 0.0],
        [fx7, fy7, fz7],
        [0.0, 0.0, 0.0],
    ];
    let (mut f, mut m) = ([0.0; 3], [0.0; 3]);
    for (fr, x) in p.contacts().frames().iter().zip(&forces) {
        let q = fr.position;
        let mm = [
            q[1] * x[2] - q[2] * x[1],
            q[2] * x[0] - q[0] * x[2],
            q[0] * x[1] - q[1] * x[0],
        ];
        for k in 0..3 {
            f[k] += x[k];
            m[k] += mm[k];
        }
        let v = steadfast::stability::potential::friction_violation(p.model(), fr, fr.local(*x));
        assert!(v < 5e-6, "{:?}: violation {v}", fr.position);
    }
    for k in 0..3 {
        assert!((f[k] - r.force[k]).abs() < 1e-5);
        assert!((m[k] - r.moment[k]).abs() < 1e-5);
    }
}

/// (4.7) as printed equals the general 6×3n_c route: A·x reproduces the
/// wrench of the forces, and the blocks are as printed for Case 1.
#[test]
fn coefficient_matrix_4_7_matches_the_wrench_of_the_forces() {
    use steadfast::stability::statical_equivalence::{coefficient_matrix, right_hand_side};
    let (p, _) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let a = coefficient_matrix(&p).unwrap();
    let n = 5;
    // Row 2 of (4.7) is (r_y1 … r_yn, 0 …): 0, d, d, 0, d/2 for Case 1.
    assert_eq!(&a[1][..n], &[0.0, D, D, 0.0, D / 2.0]);
    assert!(a[1][n..].iter().all(|&x| x == 0.0));
    let forces: Vec<[f64; 3]> = (0..n)
        .map(|i| [0.1 * i as f64 - 0.2, 0.05 * (i * i) as f64, 1.0 + i as f64])
        .collect();
    let mut x = vec![0.0; 3 * n];
    for (i, f) in forces.iter().enumerate() {
        x[i] = f[2];
        x[n + i] = f[0];
        x[2 * n + i] = f[1];
    }
    let (mut fsum, mut msum) = ([0.0; 3], [0.0; 3]);
    for (fr, f) in p.contacts().frames().iter().zip(&forces) {
        let r = fr.position;
        let m = [
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0],
        ];
        for k in 0..3 {
            fsum[k] += f[k];
            msum[k] += m[k];
        }
    }
    let b = right_hand_side(&GroundReaction::new(fsum, msum).unwrap());
    for k in 0..6 {
        let ax: f64 = a[k].iter().zip(&x).map(|(p, q)| p * q).sum();
        assert!((ax - b[k]).abs() < 1e-12, "row {k}");
    }
    let (q, _) = case6();
    assert!(coefficient_matrix(&q).is_err(), "Case 6 has wall contacts");
}

/// The margin is zero on the stability boundary: at μ = μ_min the load (4.21)
/// on the centred square is just stable, and just outside a little friction
/// is missing.
#[test]
fn margin_is_zero_on_the_boundary() {
    let (p, r) = fig47(true);
    let MuMin::Value(mu) = mu_min(&p, &r) else {
        panic!()
    };
    for (dmu, sign) in [(0.0, 0.0), (1e-3, 1.0), (-1e-3, -1.0)] {
        let q = ContactProblem::new(p.contacts().with_common_mu(mu + dmu), p.model())
            .with_origin([0.0; 3])
            .unwrap();
        let v = potential_stability(&q, &r);
        if let Margin::Value(m) = robustness_margin(&q, &r, &v) {
            if sign == 0.0 {
                assert!(m.abs() < 1e-6, "at mu_min: {m}");
            } else {
                assert!(m * sign > 0.0 && m.abs() < 1e-2, "mu_min {dmu:+}: {m}");
            }
        } else {
            assert_eq!(sign, 0.0, "only the boundary itself may be undecided");
        }
    }
}
