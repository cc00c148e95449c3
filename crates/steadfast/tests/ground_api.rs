//! The public read-only view of the ground problem of §4.1 and of a chart of
//! V_N (eq. 4.24): the accessors agree with the equations they name.

use crate::common::case1;
use steadfast::contact::FrictionModel;
use steadfast::ground::valid_normal_forces::vertices;
use steadfast::ground::{Chart, GroundProblem};

#[test]
fn every_vertex_of_v_n_balances_the_normal_load_of_eq_4_8() {
    let (p, r) = case1(FrictionModel::Pyramid { faces: 4 }, 0.01);
    let g = GroundProblem::new(&p, &r).unwrap();
    assert_eq!(g.len(), 5);
    assert_eq!(g.model(), FrictionModel::Pyramid { faces: 4 });
    assert!((0..5).all(|i| g.mu(i) == 0.3));
    assert!(g.lever() > 0.0 && g.scale() > 0.0);
    let verts = vertices(&g);
    assert!(!verts.is_empty());
    for v in verts {
        let f = v.dense(g.len());
        assert!(f.iter().filter(|x| **x != 0.0).count() <= 3);
        let mut b = [0.0; 3];
        for (i, fi) in f.iter().enumerate() {
            let a = g.a_z(i);
            assert_eq!(a, [1.0, g.point(i)[1], -g.point(i)[0]]);
            for k in 0..3 {
                b[k] += a[k] * fi;
            }
        }
        for k in 0..3 {
            assert!((b[k] - g.normal_load()[k]).abs() < 1e-9, "{b:?}");
        }
    }
}

#[test]
fn a_chart_is_f0_plus_n_f_z() {
    let (p, r) = case1(FrictionModel::Pyramid { faces: 4 }, 0.01);
    let g = GroundProblem::new(&p, &r).unwrap();
    let c = Chart::new(&g, None).unwrap();
    assert_eq!(c.dim(), 2);
    assert!(c.det() > 0.0);
    let x = [0.1, 0.2];
    let f = c.forces(&x);
    for (i, fi) in f.iter().enumerate() {
        let expect = c.offset()[i] + c.column(0)[i] * x[0] + c.column(1)[i] * x[1];
        assert!((fi - expect).abs() < 1e-12);
    }
    // The tangential load b₂ of (4.9): M_z alone in Case 1.
    let wt = g.tangential_load();
    assert!(wt[0].abs() < 1e-12 && wt[1].abs() < 1e-12 && wt[2] != 0.0);
    assert_eq!(g.newtons(&[1.0]), vec![g.scale()]);
}
