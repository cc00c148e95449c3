//! Large contact sets: the hull reduction of coplanar contacts
//! with one frame and one μ checked against the full problem on random
//! instances, and guaranteed stability by facet LPs on grids of 1024 and
//! 10 000 contacts. Speed is measured in `steadfast bench --suite large`,
//! not here.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::EdgeSimplex;
use steadfast::loads::GroundReaction;
use steadfast::stability::potential::check_witness;
use steadfast::stability::{
    guaranteed_stability, mu_min, potential_stability, robustness_margin, GuaranteedMethod, Verdict,
};

/// Random coplanar points: a hull with points inside (and some repeats and
/// points on its edges, which the reduction also drops).
fn points(rng: &mut StdRng) -> Vec<[f64; 3]> {
    let n = rng.random_range(4..=40);
    let mut pts: Vec<[f64; 3]> = Vec::with_capacity(n);
    for i in 0..n {
        let q = if i > 1 && rng.random_bool(0.1) {
            let (a, b) = (pts[0], pts[1]);
            let t = rng.random_range(0.0..1.0);
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), 0.0]
        } else if i > 0 && rng.random_bool(0.05) {
            pts[rng.random_range(0..i)]
        } else {
            [rng.random_range(0.0..0.1), rng.random_range(0.0..0.1), 0.0]
        };
        pts.push(q);
    }
    pts
}

fn model(rng: &mut StdRng) -> (FrictionModel, f64) {
    // The model and a turn of its pyramid onto itself (2π/N; any for the
    // cone): a contact turned so has the same friction set, but a frame of
    // its own, which switches the hull reduction off.
    match rng.random_range(0..4) {
        0 => (
            FrictionModel::Pyramid { faces: 4 },
            std::f64::consts::FRAC_PI_2,
        ),
        1 => (
            FrictionModel::Pyramid { faces: 8 },
            std::f64::consts::FRAC_PI_4,
        ),
        2 => (
            FrictionModel::Outer { faces: 6 },
            std::f64::consts::PI / 3.0,
        ),
        _ => (FrictionModel::Cone, 1.0),
    }
}

/// The same contacts twice: one frame for all (reduced to the hull), and
/// with one contact's pyramid turned onto itself (every contact posed).
fn pair(rng: &mut StdRng, pts: &[[f64; 3]], mu: f64) -> Option<(ContactProblem, ContactProblem)> {
    let (m, turn) = model(rng);
    let reduced = ContactSet::on_ground(pts, mu).ok()?;
    let mut full: Vec<Contact> = pts.iter().map(|&q| Contact::ground(q)).collect();
    full[rng.random_range(0..pts.len())].tangent = Some([turn.cos(), turn.sin(), 0.0]);
    let full = ContactSet::new(&full, mu).ok()?;
    Some((
        ContactProblem::new(reduced, m).with_origin([0.0; 3]).ok()?,
        ContactProblem::new(full, m).with_origin([0.0; 3]).ok()?,
    ))
}

fn load(rng: &mut StdRng, mu: f64) -> GroundReaction {
    let fz = rng.random_range(1.0..10.0);
    // The centre of pressure near the points (mostly inside their hull),
    // a shear and a twist around friction's reach.
    let c = [rng.random_range(0.0..0.1), rng.random_range(0.0..0.1)];
    let t = mu * fz;
    GroundReaction::new(
        [
            rng.random_range(-0.6..0.6) * t,
            rng.random_range(-0.6..0.6) * t,
            fz,
        ],
        [fz * c[1], -fz * c[0], rng.random_range(-0.02..0.02) * t],
    )
    .unwrap()
}

#[test]
fn hull_reduced_potential_stability_matches_the_full_problem() {
    let mut rng = StdRng::seed_from_u64(0x0b1a_4e11);
    let (mut compared, mut stable, mut unstable, mut unknown) = (0, 0, 0, 0);
    while compared < 3000 {
        let pts = points(&mut rng);
        let mu = rng.random_range(0.1..1.0);
        let Some((reduced, full)) = pair(&mut rng, &pts, mu) else {
            continue;
        };
        let r = load(&mut rng, mu);
        // The general solver on the hull vertices alone, its witness
        // re-checked against every contact's equations …
        let a = potential_stability(&reduced, &r);
        if let Verdict::Stable { forces } = &a {
            assert_eq!(forces.len(), pts.len());
            check_witness(&reduced, &r, forces).unwrap();
            check_witness(&full, &r, forces).unwrap();
        }
        // … against the fast path with every contact loaded.
        let b = EdgeSimplex::new().verdict(&full, &r);
        compared += 1;
        match (&a, &b) {
            (Verdict::Stable { .. }, Verdict::Stable { .. }) => stable += 1,
            (Verdict::Unstable { .. }, Verdict::Unstable { .. }) => unstable += 1,
            (Verdict::Unknown { .. }, _) | (_, Verdict::Unknown { .. }) => unknown += 1,
            _ => panic!("reduced {a:?} vs full {b:?} at {pts:?}, {r:?}"),
        }
    }
    eprintln!("{compared}: {stable} stable, {unstable} unstable, {unknown} unknown");
    assert!(stable > 500 && unstable > 500 && unknown < 30);
}

#[test]
fn hull_reduced_margin_and_mu_min_match_the_full_problem() {
    let mut rng = StdRng::seed_from_u64(0x3a91_0001);
    let mut compared = 0;
    while compared < 150 {
        let pts = points(&mut rng);
        if pts.len() > 12 {
            continue;
        }
        let mu = rng.random_range(0.1..1.0);
        let Some((reduced, full)) = pair(&mut rng, &pts, mu) else {
            continue;
        };
        let r = load(&mut rng, mu);
        let (va, vb) = (
            potential_stability(&reduced, &r),
            potential_stability(&full, &r),
        );
        if va.is_stable() != vb.is_stable() || matches!(va, Verdict::Unknown { .. }) {
            continue;
        }
        compared += 1;
        let (ma, mb) = (
            robustness_margin(&reduced, &r, &va).value(),
            robustness_margin(&full, &r, &vb).value(),
        );
        if let (Some(x), Some(y)) = (ma, mb) {
            assert!((x - y).abs() <= 1e-6 * (1.0 + x.abs()), "margin {x} vs {y}");
        }
        let (ua, ub) = (mu_min(&reduced, &r), mu_min(&full, &r));
        match (ua.value(), ub.value()) {
            (Some(x), Some(y)) => assert!((x - y).abs() <= 1e-6 * (1.0 + x), "μ_min {x} vs {y}"),
            _ => assert_eq!(ua.status(), ub.status(), "{ua:?} vs {ub:?}"),
        }
    }
}

fn grid(n: usize, model: FrictionModel) -> ContactProblem {
    let pts: Vec<[f64; 3]> = (0..n * n)
        .map(|k| [(k % n) as f64 * 0.01, (k / n) as f64 * 0.01, 0.0])
        .collect();
    ContactProblem::new(ContactSet::on_ground(&pts, 0.5).unwrap(), model)
        .with_origin([0.0; 3])
        .unwrap()
}

/// Weight w at (x, y) on the ground plane, plus a twist τ about z.
fn weight(w: f64, at: [f64; 2], twist: f64) -> GroundReaction {
    GroundReaction::new([0.0, 0.0, w], [w * at[1], -w * at[0], twist]).unwrap()
}

#[test]
fn guaranteed_on_a_10000_contact_grid_under_gravity_needs_no_lp() {
    let p = grid(100, FrictionModel::Pyramid { faces: 4 });
    let g = guaranteed_stability(&p, &weight(200.0, [0.41, 0.35], 0.0)).unwrap();
    assert!(g.is_guaranteed(), "{g:?}");
    assert_eq!(g.method(), GuaranteedMethod::FacetLps);
    assert_eq!(g.vertices_checked(), 0);
    // Outside the grid V_N is empty: the body tips.
    let g = guaranteed_stability(&p, &weight(200.0, [1.2, 0.35], 0.0)).unwrap();
    assert!(!g.is_guaranteed() && g.tips());
}

#[test]
fn a_twisted_grid_is_not_guaranteed_and_the_counterexample_is_a_vertex() {
    // A twist that friction resists when the load is spread, not when it
    // all sits on the contacts nearest the centre of pressure.
    for model in [FrictionModel::Pyramid { faces: 4 }, FrictionModel::Cone] {
        let p = grid(32, model);
        let (w, at) = (100.0, [0.1234, 0.1111]);
        let g = guaranteed_stability(&p, &weight(w, at, 0.5)).unwrap();
        assert!(!g.is_guaranteed(), "{g:?}");
        assert_eq!(g.method(), GuaranteedMethod::FacetLps);
        let c = g.counterexample().unwrap();
        let f = &c.normal_forces;
        assert!(f.iter().filter(|x| **x > 0.0).count() <= 3);
        assert!(f.iter().all(|x| *x >= 0.0));
        // (4.22): the forces carry the weight at the centre of pressure.
        let pts = p.contacts().frames();
        let sum: f64 = f.iter().sum();
        let mx: f64 = f.iter().zip(pts).map(|(x, q)| x * q.position[0]).sum();
        let my: f64 = f.iter().zip(pts).map(|(x, q)| x * q.position[1]).sum();
        assert!((sum - w).abs() <= 1e-9 * w);
        assert!((mx / w - at[0]).abs() <= 1e-9 && (my / w - at[1]).abs() <= 1e-9);
        // A small twist is guaranteed: the nearest contacts hold it.
        let g = guaranteed_stability(&p, &weight(w, at, 1e-4)).unwrap();
        assert!(g.is_guaranteed(), "{g:?}");
    }
}

/// A load centred on a 144-contact square grid (the many-contact sampler):
/// PS is known, 100 % under gravity, and falls with a twist. (The sampler's
/// chart at a grid centre is unit-tested in `polytope::sampling`.)
#[test]
fn many_contact_percentage_of_a_load_centred_on_a_square_grid_is_known() {
    use steadfast::stability::{percentage_stability, Method, PercentageOptions};
    let p = grid(12, FrictionModel::Pyramid { faces: 4 });
    let options = PercentageOptions {
        method: Method::MonteCarlo {
            samples: 2_000,
            seed: 3,
        },
        ..PercentageOptions::default()
    };
    let centre = [0.055, 0.055];
    // Gravity alone: every distribution is held (λ = 0), PS = 100 %.
    let ps = percentage_stability(&p, &weight(10.0, centre, 0.0), &options).unwrap();
    assert!(ps.unknown.is_none(), "{ps:?}");
    assert_eq!(ps.value, Some(100.0));
    // With a twist friction holds only the spread-out distributions.
    // (Spread loads resist about μ·W·0.04 m = 0.2 N·m: PS falls from 100 %
    // to 0 between twists of 0.18 and 0.25 N·m.)
    let ps = percentage_stability(&p, &weight(10.0, centre, 0.21), &options).unwrap();
    assert!(ps.unknown.is_none(), "{ps:?}");
    let v = ps.value.unwrap();
    assert!(v > 0.0 && v < 100.0, "{v}");
}
