//! The fast guaranteed-stability test (per-vertex zonotopes of the three
//! basis contacts, centre-of-pressure enumeration, skipped supports) against
//! a slow reference kept here: every triple of contacts (all basic feasible
//! solutions of (4.22)) tested against the full H-polytope S of all
//! contacts' facet normals ([`StableSet`]).

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::ground::valid_normal_forces::vertices;
use steadfast::ground::{GroundProblem, StableSet};
use steadfast::loads::GroundReaction;
use steadfast::stability::guaranteed_stability;

/// The zonotope test's tolerance (scaled units), as in the library.
const TOL: f64 = 1e-9;

/// Slow reference: (verdict, min over all vertices of the S margin).
fn reference(p: &ContactProblem, r: &GroundReaction) -> (bool, f64) {
    let g = GroundProblem::new(p, r).unwrap();
    let s = StableSet::new(&g, p.model()).unwrap();
    let vs = vertices(&g);
    let mut worst = f64::INFINITY;
    let mut ok = !vs.is_empty();
    for v in &vs {
        let mut f = vec![0.0; g.len()];
        for (t, &i) in v.support.iter().enumerate() {
            f[i] = v.forces[t];
        }
        worst = worst.min(s.margin(&f));
        ok &= s.contains(&f, TOL);
    }
    (ok, worst)
}

/// The tangential scale s* at which the reference's S margin reaches zero
/// for the tangential load direction of `r` (∞ when none binds).
fn critical_scale(p: &ContactProblem, r: &GroundReaction) -> f64 {
    let g = GroundProblem::new(p, r).unwrap();
    let s = StableSet::new(&g, p.model()).unwrap();
    let mut best = f64::INFINITY;
    for v in vertices(&g) {
        for (c, rhs) in s.halfspaces() {
            if rhs > 1e-14 {
                let h: f64 = v.support.iter().zip(v.forces).map(|(&i, f)| c[i] * f).sum();
                best = best.min(h / rhs);
            }
        }
    }
    best
}

fn random_points(rng: &mut StdRng) -> Vec<[f64; 3]> {
    let n = rng.random_range(3..=12);
    let mut pts: Vec<[f64; 3]> = Vec::with_capacity(n);
    let kind = rng.random_range(0..4);
    for i in 0..n {
        let q = match kind {
            // On a coarse grid: many collinear triples and exact repeats.
            0 => [
                rng.random_range(0..4) as f64 * 0.02,
                rng.random_range(0..4) as f64 * 0.02,
                0.0,
            ],
            // A repeat of an earlier point now and then.
            1 if i > 0 && rng.random_bool(0.3) => pts[rng.random_range(0..i)],
            // Some points on one line.
            2 if i > 1 && rng.random_bool(0.4) => {
                let t = rng.random_range(-1.0..2.0);
                [
                    pts[0][0] + t * (pts[1][0] - pts[0][0]),
                    pts[0][1] + t * (pts[1][1] - pts[0][1]),
                    0.0,
                ]
            }
            _ => [
                rng.random_range(0.0..0.06),
                rng.random_range(0.0..0.06),
                0.0,
            ],
        };
        pts.push(q);
    }
    pts
}

fn random_model(rng: &mut StdRng) -> FrictionModel {
    match rng.random_range(0..5) {
        0 => FrictionModel::pyramid(4).unwrap(),
        1 => FrictionModel::pyramid(6).unwrap(),
        2 => FrictionModel::pyramid(8).unwrap(),
        3 => FrictionModel::outer(4).unwrap(),
        _ => FrictionModel::outer(8).unwrap(),
    }
}

#[test]
fn fast_guaranteed_equals_the_all_triples_reference() {
    let mut rng = StdRng::seed_from_u64(0x5eed_f457);
    let (mut compared, mut near, mut ambiguous) = (0, 0, 0);
    let (mut stable, mut unstable) = (0, 0);
    let mut attempts = 0;
    while compared < 1000 {
        attempts += 1;
        assert!(attempts < 20_000, "too few valid instances");
        let pts = random_points(&mut rng);
        let mu = match rng.random_range(0..6) {
            0 => 0.0,
            _ => rng.random_range(0.1..1.0),
        };
        let contacts: Vec<Contact> = pts
            .iter()
            .map(|&q| {
                let mut c = Contact::ground(q);
                // Per-contact μ (zero now and then) and turned pyramids.
                if rng.random_bool(0.3) {
                    c.mu = Some(if rng.random_bool(0.3) {
                        0.0
                    } else {
                        rng.random_range(0.0..1.0)
                    });
                }
                if rng.random_bool(0.3) {
                    let a: f64 = rng.random_range(0.0..std::f64::consts::PI);
                    c.tangent = Some([a.cos(), a.sin(), 0.0]);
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
        let p = ContactProblem::new(set, random_model(&mut rng))
            .with_origin([0.0; 3])
            .unwrap();
        // The centre of pressure at a random convex combination of the
        // contacts (now and then exactly on a contact or an edge).
        let mut w: Vec<f64> = pts.iter().map(|_| rng.random_range(0.0..1.0)).collect();
        match rng.random_range(0..4) {
            0 => w.iter_mut().skip(1).for_each(|x| *x = 0.0),
            1 => w.iter_mut().skip(2).for_each(|x| *x = 0.0),
            _ => {}
        }
        let sw: f64 = w.iter().sum();
        let cop = pts.iter().zip(&w).fold([0.0, 0.0], |a, (q, x)| {
            [a[0] + q[0] * x / sw, a[1] + q[1] * x / sw]
        });
        let fz = rng.random_range(1.0..10.0);
        let dir = [
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-0.05..0.05),
        ];
        let reaction = |s: f64| {
            GroundReaction::new(
                [s * dir[0], s * dir[1], fz],
                [fz * cop[1], -fz * cop[0], s * dir[2]],
            )
            .unwrap()
        };
        let s_star = critical_scale(&p, &reaction(1.0));
        let s = if !s_star.is_finite() {
            rng.random_range(0.0..2.0)
        } else {
            // Near the boundary (both sides), and well inside and outside.
            let f = [0.999, 1.001, 1.0 - 1e-5, 1.0 + 1e-5, 0.5, 1.5, 0.0];
            s_star * f[rng.random_range(0..f.len())]
        };
        let r = reaction(s);
        let fast = guaranteed_stability(&p, &r).unwrap();
        let (slow, margin) = reference(&p, &r);
        compared += 1;
        // Within the tolerance the per-vertex facet test and the full S
        // (extra, non-facet normals) may legitimately round either way.
        if margin.abs() <= 100.0 * TOL {
            near += 1;
        }
        if fast.is_guaranteed() != slow {
            assert!(
                margin.abs() <= 100.0 * TOL,
                "fast {fast:?} vs reference {slow} (margin {margin}) at {pts:?}, s = {s}, s* = {s_star}"
            );
            ambiguous += 1;
            continue;
        }
        assert_eq!(fast.tips(), margin == f64::INFINITY);
        if slow {
            stable += 1;
        } else if let Some(c) = fast.counterexample() {
            unstable += 1;
            // The counterexample is a vertex outside S, by the reference too.
            let g = GroundProblem::new(&p, &r).unwrap();
            let set = StableSet::new(&g, p.model()).unwrap();
            let f: Vec<f64> = c.normal_forces.iter().map(|x| x / g.scale()).collect();
            assert!(set.margin(&f) < 0.0, "{c:?}");
            assert!(c.shortfall.unwrap() > 0.0);
            // Deterministic: the same answer again.
            assert_eq!(guaranteed_stability(&p, &r).unwrap(), fast);
        }
    }
    eprintln!(
        "{compared} compared: {stable} stable, {unstable} unstable, {near} within 1e-7 of the boundary, {ambiguous} of them decided differently"
    );
    assert!(stable >= 150 && unstable >= 150);
    assert!(ambiguous <= 5);
}
