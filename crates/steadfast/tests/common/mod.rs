//! Random contact problems shared by the property tests.
#![allow(dead_code)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::GroundReaction;

/// A random problem: 3–8 contacts in a 0.1 m square (sometimes with
/// repeated points, sometimes with random normals), a load whose centre of
/// pressure wanders a little outside the contacts, so that stable and
/// unstable loads both occur.
pub fn random_instance(rng: &mut StdRng, model: FrictionModel) -> (ContactProblem, GroundReaction) {
    loop {
        let n = rng.random_range(3..=8);
        let general = rng.random_bool(0.25);
        let mut contacts = Vec::with_capacity(n);
        for i in 0..n {
            let p = if i > 0 && rng.random_bool(0.1) {
                contacts.last().map(|c: &Contact| c.position).unwrap()
            } else {
                [rng.random_range(0.0..0.1), rng.random_range(0.0..0.1), 0.0]
            };
            let mut c = Contact::ground(p);
            if general {
                c.position[2] = rng.random_range(-0.05..0.05);
                c.normal = [
                    rng.random_range(-0.7..0.7),
                    rng.random_range(-0.7..0.7),
                    1.0,
                ];
            }
            if rng.random_bool(0.2) {
                c.mu = Some(if rng.random_bool(0.3) {
                    0.0
                } else {
                    rng.random_range(0.0..1.0)
                });
            }
            contacts.push(c);
        }
        let mu = rng.random_range(0.05..0.8);
        let Ok(set) = ContactSet::new(&contacts, mu) else {
            continue;
        };
        let fz = rng.random_range(0.5..5.0);
        let ft = 0.6 * mu * fz;
        let c = set.centroid();
        let (cx, cy) = (
            c[0] + rng.random_range(-0.03..0.03),
            c[1] + rng.random_range(-0.03..0.03),
        );
        let force = [rng.random_range(-ft..ft), rng.random_range(-ft..ft), fz];
        let moment = [cy * fz, -cx * fz, rng.random_range(-0.03..0.03) * ft];
        let reaction = GroundReaction::new(force, moment).unwrap();
        let problem = ContactProblem::new(set, model)
            .with_origin([0.0; 3])
            .unwrap();
        return (problem, reaction);
    }
}

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

pub fn all_models() -> Vec<FrictionModel> {
    let mut v: Vec<_> = [4, 6, 8, 10, 12]
        .iter()
        .map(|&n| FrictionModel::pyramid(n).unwrap())
        .collect();
    v.extend(
        [4, 6, 8, 12]
            .iter()
            .map(|&n| FrictionModel::outer(n).unwrap()),
    );
    v.push(FrictionModel::Cone);
    v
}
