//! Properties of potential stability: two independent solvers agree,
//! monotone in μ, inner ⇒ exact ⇒ outer, invariant under rigid motions and
//! permutations of the contacts.

use crate::common::{all_models, apply, microlp_solve, random_instance, rng, rotation};
use proptest::prelude::*;
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::stability::potential::check_witness;
use steadfast::stability::{potential_stability, Verdict};
use steadfast::GroundReaction;

#[test]
fn clarabel_and_microlp_agree_on_ten_thousand_random_instances() {
    let models: Vec<FrictionModel> = all_models()
        .into_iter()
        .filter(|m| m.is_polyhedral())
        .collect();
    let mut rng = rng(2005);
    let (mut stable, mut unstable, mut unknown, mut failed) = (0, 0, 0, 0);
    for k in 0..10_000 {
        let model = models[k % models.len()];
        let (p, r) = random_instance(&mut rng, model);
        let v = potential_stability(&p, &r);
        let Ok(other) = microlp_solve(&p, &r) else {
            failed += 1;
            continue;
        };
        match (&v, &other) {
            (Verdict::Stable { .. }, Some(_)) => stable += 1,
            (Verdict::Unstable { .. }, None) => unstable += 1,
            (Verdict::Unknown { .. }, _) => unknown += 1,
            _ => panic!("instance {k} ({model}): clarabel {v:?}, microlp {other:?}\n{p:?}\n{r:?}"),
        }
        if let Some(f) = &other {
            check_witness(&p, &r, f)
                .unwrap_or_else(|e| panic!("instance {k}: microlp witness {e}"));
        }
    }
    eprintln!("stable {stable}, unstable {unstable}, unknown {unknown}, microlp failed {failed}");
    assert!(failed <= 100, "microlp failed on {failed} instances");
    assert!(
        stable > 2_000 && unstable > 2_000,
        "the instances must exercise both verdicts"
    );
    assert!(unknown <= 10, "{unknown} unknown verdicts");
}

fn label(v: &Verdict) -> Option<bool> {
    match v {
        Verdict::Stable { .. } => Some(true),
        Verdict::Unstable { .. } => Some(false),
        Verdict::Unknown { .. } => None,
    }
}

#[test]
fn more_friction_never_hurts() {
    let mut rng = rng(1);
    for k in 0..600 {
        let model = all_models()[k % 10];
        let (p, r) = random_instance(&mut rng, model);
        let mu = 0.02 * (k % 40) as f64;
        let lo = ContactProblem::new(p.contacts().with_common_mu(mu), model)
            .with_origin([0.0; 3])
            .unwrap();
        let hi = ContactProblem::new(p.contacts().with_common_mu(mu + 0.05), model)
            .with_origin([0.0; 3])
            .unwrap();
        if label(&potential_stability(&lo, &r)) == Some(true) {
            assert_ne!(
                label(&potential_stability(&hi, &r)),
                Some(false),
                "instance {k}"
            );
        }
    }
}

#[test]
fn inner_pyramid_implies_cone_implies_outer_pyramid() {
    let mut rng = rng(2);
    for k in 0..500 {
        let faces = [4, 6, 8, 10, 12][k % 5];
        let (p, r) = random_instance(&mut rng, FrictionModel::Cone);
        let inner = label(&potential_stability(
            &p.with_model(FrictionModel::Pyramid { faces }),
            &r,
        ));
        let cone = label(&potential_stability(&p, &r));
        let outer = label(&potential_stability(
            &p.with_model(FrictionModel::Outer { faces }),
            &r,
        ));
        if inner == Some(true) {
            assert_ne!(cone, Some(false), "instance {k}");
        }
        if cone == Some(true) {
            assert_ne!(outer, Some(false), "instance {k}");
        }
        if outer == Some(false) {
            assert_ne!(cone, Some(true), "instance {k}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn verdicts_are_invariant_under_a_rigid_motion(
        seed in 0u64..1_000_000,
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in -3.2f64..3.2,
        shift in prop::array::uniform3(-1.0f64..1.0),
        m in 0usize..10,
    ) {
        prop_assume!(axis.iter().map(|a| a * a).sum::<f64>() > 1e-3);
        let model = all_models()[m];
        let (p, r) = random_instance(&mut rng(seed), model);
        let rot = rotation(axis, angle);
        let moved: Vec<Contact> = p.contacts().frames().iter().map(|f| {
            let q = apply(&rot, f.position);
            Contact {
                position: [q[0] + shift[0], q[1] + shift[1], q[2] + shift[2]],
                normal: apply(&rot, f.normal),
                mu: Some(f.mu),
                tangent: Some(apply(&rot, f.t1)),
            }
        }).collect();
        let o = apply(&rot, p.origin());
        let q = ContactProblem::new(ContactSet::new(&moved, 0.5).unwrap(), model)
            .with_origin([o[0] + shift[0], o[1] + shift[1], o[2] + shift[2]]).unwrap();
        let rr = GroundReaction::new(apply(&rot, r.force), apply(&rot, r.moment)).unwrap();
        let (a, b) = (label(&potential_stability(&p, &r)), label(&potential_stability(&q, &rr)));
        if a.is_some() && b.is_some() {
            prop_assert_eq!(a, b);
        }
    }

    #[test]
    fn verdicts_are_invariant_under_permuting_contacts(seed in 0u64..1_000_000, m in 0usize..10) {
        let model = all_models()[m];
        let mut g = rng(seed);
        let (p, r) = random_instance(&mut g, model);
        let mut order: Vec<usize> = (0..p.contacts().len()).collect();
        order.reverse();
        let k = seed as usize % order.len();
        order.rotate_left(k);
        let frames = p.contacts().frames();
        let shuffled: Vec<Contact> = order.iter().map(|&i| {
            let f = frames[i];
            Contact { position: f.position, normal: f.normal, mu: Some(f.mu), tangent: Some(f.t1) }
        }).collect();
        let q = ContactProblem::new(ContactSet::new(&shuffled, 0.5).unwrap(), model)
            .with_origin(p.origin()).unwrap();
        let (a, b) = (potential_stability(&p, &r), potential_stability(&q, &r));
        if let (Some(x), Some(y)) = (label(&a), label(&b)) {
            prop_assert_eq!(x, y);
        }
        // The witness follows the permutation.
        if let (Verdict::Stable { .. }, Verdict::Stable { forces }) = (&a, &b) {
            let back: Vec<[f64; 3]> = (0..order.len())
                .map(|i| forces[order.iter().position(|&j| j == i).unwrap()])
                .collect();
            prop_assert!(check_witness(&p, &r, &back).is_ok());
        }
    }
}
