//! The per-thread tables of S's rows and of the guaranteed test's normals
//! (`ground::problem::GeometryCache`) are reused across loads on one
//! geometry. A hit must give what a rebuild gives: here every answer on a
//! warm thread, met in a shuffled order of geometries that share points but
//! differ in μ, in one contact's μ, or in the model, is compared with the
//! answer of a fresh thread (cold caches), bit for bit.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::GroundReaction;
use steadfast::stability::{guaranteed_stability, percentage_stability, Method, PercentageOptions};

/// Both answers, printed (`{:?}` of an f64 round-trips, so equal text is
/// equal bits).
fn answers(problem: &ContactProblem, reaction: &GroundReaction) -> String {
    let exact = PercentageOptions::with_method(Method::Exact);
    format!(
        "{:?}\n{:?}",
        guaranteed_stability(problem, reaction),
        percentage_stability(problem, reaction, &exact)
    )
}

#[test]
fn a_cached_table_gives_the_answer_of_a_rebuilt_one() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(0xcac4e);
    let mut cases = Vec::new();
    for _ in 0..20 {
        let n = rng.random_range(4..=7);
        let points: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.random_range(0.0..0.1), rng.random_range(0.0..0.1), 0.0])
            .collect();
        let mu = rng.random_range(0.1..0.8);
        let odd = rng.random_range(0..n);
        // One geometry and its near twins: another μ, one contact's μ, the
        // cone's and another pyramid's tables on the same points.
        let twins = [
            (mu, None, FrictionModel::Pyramid { faces: 4 }),
            (mu * 1.5, None, FrictionModel::Pyramid { faces: 4 }),
            (mu, Some(mu * 0.5), FrictionModel::Pyramid { faces: 4 }),
            (mu, None, FrictionModel::Pyramid { faces: 8 }),
            (mu, None, FrictionModel::Outer { faces: 6 }),
            (mu, None, FrictionModel::Cone),
        ];
        for (mu, odd_mu, model) in twins {
            let contacts: Vec<Contact> = points
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let mut c = Contact::ground(*p);
                    if i == odd {
                        c.mu = odd_mu;
                    }
                    c
                })
                .collect();
            let Ok(set) = ContactSet::new(&contacts, mu) else {
                continue;
            };
            // A line or point support has no V_N chart; these draws want an area.
            if set.support() != steadfast::Support::Area {
                continue;
            }
            let problem = ContactProblem::new(set, model)
                .with_origin([0.0; 3])
                .unwrap();
            let c = problem.pivot();
            for _ in 0..3 {
                let fz = rng.random_range(0.5..5.0);
                let ft = 0.5 * mu * fz;
                let (x, y) = (
                    c[0] + rng.random_range(-0.02..0.02),
                    c[1] + rng.random_range(-0.02..0.02),
                );
                let reaction = GroundReaction::new(
                    [rng.random_range(-ft..ft), rng.random_range(-ft..ft), fz],
                    [y * fz, -x * fz, rng.random_range(-0.02..0.02) * ft],
                )
                .unwrap();
                cases.push((problem.clone(), reaction));
            }
        }
    }
    cases.shuffle(&mut rng);
    let mut guaranteed = 0;
    for (problem, reaction) in &cases {
        let warm = answers(problem, reaction);
        let (p, r) = (problem.clone(), *reaction);
        let cold = std::thread::spawn(move || answers(&p, &r)).join().unwrap();
        assert_eq!(warm, cold, "{problem:?} {reaction:?}");
        let yes = guaranteed_stability(problem, reaction).is_ok_and(|g| g.is_guaranteed());
        guaranteed += usize::from(yes);
    }
    // Both verdicts occur, so the rows decide something.
    assert!(
        cases.len() > 300 && guaranteed > 20 && guaranteed < cases.len() - 20,
        "{guaranteed} of {}",
        cases.len()
    );
}
