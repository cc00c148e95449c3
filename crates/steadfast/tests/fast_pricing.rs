//! The edge simplex's vectorised pricing (ground frames, pyramids: chunks of
//! contacts at a time) and the batch answers of `query_many`, against
//! clarabel on random ground sets large enough to fill several chunks.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::{query_many, EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::loads::GroundReaction;
use steadfast::potential_stability;
use steadfast::stability::potential::{check_certificate, check_witness};

const INSTANCES: usize = 3_000;

/// 9–`most` ground contacts (normal +z, so every frame is aligned), a common μ
/// or per-contact μ (then all contacts enter clarabel's LP too), some
/// repeated points.
fn ground_set(rng: &mut StdRng, model: FrictionModel, most: usize) -> ContactProblem {
    loop {
        let n = rng.random_range(9..=most);
        let per_contact = rng.random_bool(0.3);
        let mut cs: Vec<Contact> = Vec::with_capacity(n);
        for _ in 0..n {
            let c = if !cs.is_empty() && rng.random_bool(0.05) {
                cs[rng.random_range(0..cs.len())]
            } else {
                let mut c = Contact::ground([
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                    0.0,
                ]);
                if per_contact {
                    c.mu = Some(rng.random_range(0.0..1.0));
                }
                c
            };
            cs.push(c);
        }
        if let Some(set) = ContactSet::new(&cs, rng.random_range(0.05..1.0))
            .ok()
            .filter(|s| s.support() == steadfast::Support::Area)
        {
            let o = [
                rng.random_range(-0.03..0.03),
                rng.random_range(-0.03..0.03),
                0.0,
            ];
            return ContactProblem::new(set, model).with_origin(o).unwrap();
        }
    }
}

fn load(rng: &mut StdRng) -> GroundReaction {
    let mut g = |a: f64| rng.random_range(-a..a);
    GroundReaction {
        force: [g(1.0), g(1.0), g(1.0) + 2.5],
        moment: [g(0.1), g(0.1), g(0.05)],
    }
}

#[test]
fn vectorised_pricing_agrees_with_clarabel_on_large_ground_sets() {
    let mut rng = StdRng::seed_from_u64(11);
    let models = [
        FrictionModel::pyramid(4).unwrap(),
        FrictionModel::pyramid(8).unwrap(),
        FrictionModel::outer(6).unwrap(),
    ];
    let mut lp = EdgeSimplex::new();
    let (mut stable, mut unstable, mut unknown) = (0, 0, 0);
    for i in 0..INSTANCES {
        let p = ground_set(&mut rng, models[i % models.len()], 80);
        let r = load(&mut rng);
        let general = potential_stability(&p, &r);
        match lp.check(&p, &r) {
            FastAnswer::Stable => {
                check_witness(&p, &r, lp.forces()).expect("the witness re-checks");
                assert!(
                    !general.is_unstable(),
                    "instance {i}: clarabel says unstable"
                );
                stable += 1;
            }
            FastAnswer::Unstable(c) => {
                check_certificate(&p, &r, c.direction).expect("the certificate re-checks");
                assert!(!general.is_stable(), "instance {i}: clarabel says stable");
                unstable += 1;
            }
            FastAnswer::Unknown(_) => unknown += 1,
        }
    }
    // Both answers occur often, and the fast path rarely gives up.
    assert!(
        stable > INSTANCES / 10 && unstable > INSTANCES / 10,
        "{stable} / {unstable}"
    );
    assert!(unknown * 100 < INSTANCES, "{unknown} unknown");
}

#[test]
fn query_many_matches_the_repeated_checker_and_its_verdicts() {
    let mut rng = StdRng::seed_from_u64(12);
    for i in 0..40 {
        let model = if i % 5 == 4 {
            FrictionModel::Cone
        } else {
            FrictionModel::pyramid(4 + 2 * (i % 3)).unwrap()
        };
        let p = ground_set(&mut rng, model, 24);
        let loads: Vec<GroundReaction> = (0..300).map(|_| load(&mut rng)).collect();
        let batch = query_many(&p, &loads);
        assert_eq!(batch.len(), loads.len());
        let mut rc = RepeatedChecker::new(&p);
        for (r, q) in loads.iter().zip(&batch) {
            assert_eq!(*q, rc.query(r));
            if let Some(face) = q.face {
                let f = rc.face_matrix().unwrap();
                check_certificate(&p, r, f.certificate_direction(face))
                    .expect("a rejecting face is a certificate");
            }
            let v = rc.verdict(r);
            if q.stable {
                assert!(
                    !v.is_unstable(),
                    "instance {i}: a stable query, an unstable verdict"
                );
            } else if q.face.is_some() {
                assert!(
                    v.is_unstable(),
                    "instance {i}: a rejecting face, yet {}",
                    v.label()
                );
            }
        }
    }
}
