//! The robust region (margin ≥ ε): a convex polygon whose vertices have
//! margin ε, whose inside has more and whose outside less (measured by the
//! margin's own LPs); at ε = 0 the equilibrium region, for a large ε empty;
//! translating the scene moves it rigidly.

use steadfast::contact::{ContactProblem, ContactSet};
use steadfast::loads::{Loads, PointForce};
use steadfast::stability::{
    equilibrium_region, measured_margin, robust_region, Region, RobustRegion,
};

use crate::region_support::shipped_case1;

fn margin_at(p: &ContactProblem, loads: &Loads, com: [f64; 3]) -> f64 {
    let moved = Loads {
        center_of_mass: com,
        ..loads.clone()
    };
    let r = p.denoised(moved.ground_reaction(p.origin()).unwrap());
    measured_margin(p, &r, 1e-9).value().unwrap()
}

fn vertices(r: RobustRegion) -> Vec<[f64; 3]> {
    match r {
        RobustRegion::Polygon { vertices, .. } => vertices,
        other => panic!("expected a polygon, got {other:?}"),
    }
}

/// Vertices at margin ε; points 2 % of the way towards the vertex mean
/// have more, 2 % away from it less.
fn check(p: &ContactProblem, loads: &Loads, eps: f64) -> usize {
    let vs = vertices(robust_region(p, loads, eps).unwrap());
    let n = vs.len() as f64;
    let mean: [f64; 3] = std::array::from_fn(|k| vs.iter().map(|v| v[k]).sum::<f64>() / n);
    for v in &vs {
        let m = margin_at(p, loads, *v);
        assert!((m - eps).abs() < 1e-6, "vertex {v:?}: margin {m} vs {eps}");
        let toward =
            |s: f64| -> [f64; 3] { std::array::from_fn(|k| mean[k] + s * (v[k] - mean[k])) };
        assert!(margin_at(p, loads, toward(0.98)) > eps, "inside {v:?}");
        assert!(margin_at(p, loads, toward(1.02)) < eps, "outside {v:?}");
    }
    vs.len()
}

#[test]
fn case1_robust_region_has_margin_eps_on_its_vertices_more_inside_less_outside() {
    let (p, loads) = shipped_case1(None);
    // The CoM as given has margin 0.0205 (`check`): inside for ε = 0.01.
    for eps in [0.005, 0.01, 0.02] {
        assert!(check(&p, &loads, eps) >= 3);
    }
}

#[test]
fn a_pushed_square_robust_region_has_margin_eps_on_its_vertices() {
    let d = 0.1;
    let corners = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [d, d, 0.0], [0.0, d, 0.0]];
    let p = ContactProblem::new(
        ContactSet::on_ground(&corners, 0.5).unwrap(),
        "pyramid:8".parse().unwrap(),
    );
    let mut loads = Loads::weight(2.0, [0.05, 0.05, 0.08]);
    loads.forces.push(PointForce {
        force: [2.0, 1.0, 0.0],
        point: [0.05, 0.05, 0.08],
    });
    assert!(check(&p, &loads, 0.05) >= 3);
}

#[test]
fn at_zero_margin_it_is_the_equilibrium_region_and_too_much_margin_is_empty() {
    let (p, loads) = shipped_case1(None);
    let Region::Polygon { region } = equilibrium_region(&p, &loads).unwrap() else {
        panic!()
    };
    let vs = vertices(robust_region(&p, &loads, 0.0).unwrap());
    assert_eq!(vs.len(), region.vertices.len());
    for v in &region.vertices {
        assert!(
            vs.iter()
                .any(|w| (0..3).all(|k| (w[k] - v.com[k]).abs() < 1e-9)),
            "{v:?} not in {vs:?}"
        );
    }
    assert!(matches!(
        robust_region(&p, &loads, 0.5).unwrap(),
        RobustRegion::Empty { .. }
    ));
    assert_eq!(
        robust_region(&p, &loads, -0.1).unwrap_err().field(),
        "margin"
    );
}

#[test]
fn translating_the_scene_moves_the_robust_region_rigidly() {
    use steadfast::contact::Contact;
    let (p, loads) = shipped_case1(None);
    let shift = [1.5, -2.0, 0.7];
    let add = |a: [f64; 3]| -> [f64; 3] { std::array::from_fn(|k| a[k] + shift[k]) };
    let moved_contacts: Vec<Contact> = p
        .contacts()
        .frames()
        .iter()
        .map(|f| Contact {
            position: add(f.position),
            normal: f.normal,
            mu: Some(f.mu),
            tangent: Some(f.t1),
        })
        .collect();
    let q = ContactProblem::new(ContactSet::new(&moved_contacts, 0.3).unwrap(), p.model())
        .with_origin(add(p.origin()))
        .unwrap();
    let mut moved = loads.clone();
    moved.center_of_mass = add(loads.center_of_mass);
    for f in &mut moved.forces {
        f.point = add(f.point);
    }
    let a = vertices(robust_region(&p, &loads, 0.01).unwrap());
    let b = vertices(robust_region(&q, &moved, 0.01).unwrap());
    assert_eq!(a.len(), b.len());
    for v in &a {
        let w = add(*v);
        assert!(
            b.iter().any(|x| (0..3).all(|k| (x[k] - w[k]).abs() < 1e-9)),
            "{w:?} not in {b:?}"
        );
    }
}
