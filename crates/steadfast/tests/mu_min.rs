//! μ_min (Fig. 4.11) to 1e-9: closed forms, and bisection with an
//! independent simplex solver (to its feasibility tolerance).

use crate::common::{microlp_solve, random_instance, rng};
use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::stability::{mu_min, MuMin};
use steadfast::GroundReaction;

fn square(h: f64) -> ContactSet {
    ContactSet::on_ground(&[[-h, -h, 0.], [-h, h, 0.], [h, h, 0.], [h, -h, 0.]], 0.3).unwrap()
}

#[test]
fn pure_sliding_load_on_a_square_has_closed_form_mu_min() {
    // F_x alone: the tangential capacity is μ·apothem·W whatever the normal
    // distribution, so μ_min = F_x / (apothem(direction)·W).
    let r = GroundReaction::new([0.7, 0.0, 2.0], [0.0; 3]).unwrap();
    let cases = [
        ("pyramid:4", 0.35 * std::f64::consts::SQRT_2),
        ("outer:4", 0.35),
        ("cone", 0.35),
        ("pyramid:8", 0.35 / (std::f64::consts::PI / 8.0).cos()),
        ("pyramid:12", 0.35 / (std::f64::consts::PI / 12.0).cos()),
    ];
    for (m, want) in cases {
        let p = ContactProblem::new(square(0.03), m.parse().unwrap())
            .with_origin([0.0; 3])
            .unwrap();
        let MuMin::Value(got) = mu_min(&p, &r) else {
            panic!("{m}")
        };
        assert!((got - want).abs() < 1e-9, "{m}: {got} vs {want}");
    }
}

/// μ_min by bisection on microlp's feasibility verdicts, to 1e-12.
fn bisect(p: &ContactProblem, r: &GroundReaction) -> Option<f64> {
    let at = |mu: f64| {
        let q = ContactProblem::new(p.contacts().with_common_mu(mu), p.model())
            .with_origin(p.origin())
            .unwrap();
        microlp_solve(&q, r).map(|x| x.is_some())
    };
    let mut hi = 4.0;
    if at(hi) != Ok(true) {
        return None;
    }
    let mut lo = 0.0;
    while hi - lo > 1e-12 {
        // microlp now and then stalls on one μ: any other point of the
        // bracket serves as well.
        let (mid, ok) = (0..8)
            .map(|k| lo + (hi - lo) * (0.5 + 0.03 * k as f64))
            .find_map(|mid| at(mid).ok().map(|ok| (mid, ok)))?;
        if ok {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// microlp accepts violations up to its feasibility tolerance (1e-9 N), so
/// its bisection lands below the exact μ_min by about that tolerance over
/// the lightest loaded contact's normal force (never above).
fn agree(got: f64, want: f64, slack: f64, what: &str) {
    assert!(
        want <= got + 1e-12 && got - want < slack,
        "{what}: {got} vs microlp {want}"
    );
}

#[test]
fn mu_min_matches_bisection_with_microlp() {
    let r = GroundReaction::new([0.2, 0.1, 5.0], [0.01, 0.01, 0.05]).unwrap();
    let mut stalled = 0;
    for faces in [4, 6, 8, 10, 12] {
        for model in [
            FrictionModel::Pyramid { faces },
            FrictionModel::Outer { faces },
        ] {
            let p = ContactProblem::new(square(0.03), model)
                .with_origin([0.0; 3])
                .unwrap();
            let MuMin::Value(got) = mu_min(&p, &r) else {
                panic!("{model}")
            };
            // microlp stalls outright on some of these LPs; count those.
            match bisect(&p, &r) {
                Some(want) => agree(got, want, 3e-9, &model.to_string()),
                None => stalled += 1,
            }
        }
    }
    let mut g = rng(7);
    let mut compared = 0;
    for k in 0..200 {
        let model = FrictionModel::Pyramid {
            faces: [4, 6, 8][k % 3],
        };
        let (p, r) = random_instance(&mut g, model);
        if !p.contacts().is_planar_ground() {
            continue;
        }
        let Some(want) = bisect(&p, &r) else { continue };
        let MuMin::Value(got) = mu_min(&p, &r) else {
            panic!("instance {k}: no mu_min but microlp found {want}")
        };
        agree(got, want, 1e-7, &format!("instance {k}"));
        compared += 1;
    }
    assert!(
        stalled <= 3,
        "microlp stalled on {stalled} of the 10 models"
    );
    assert!(compared > 50, "{compared}");
}

/// The dense simplex behind μ_min on contacts on one plane, against the
/// same decoupled LP posed to clarabel, on thousands of random instances
/// (inscribed and outer pyramids, per-contact μ, repeated points, μ = 0
/// contacts).
#[test]
fn mu_min_by_the_dense_simplex_matches_clarabel_on_random_instances() {
    use steadfast::stability::mu_min_general;
    let mut g = rng(11);
    let (mut compared, mut never, mut planar) = (0, 0, 0);
    for k in 0..4000 {
        let faces = [4, 6, 8, 10, 12][k % 5];
        let model = if k % 7 == 3 {
            FrictionModel::Outer { faces }
        } else {
            FrictionModel::Pyramid { faces }
        };
        let (p, r) = random_instance(&mut g, model);
        if !p.contacts().is_planar_ground() {
            continue;
        }
        planar += 1;
        match (mu_min(&p, &r), mu_min_general(&p, &r)) {
            (MuMin::Value(a), MuMin::Value(b)) => {
                assert!(
                    (a - b).abs() <= 1e-6 * b.max(1e-9),
                    "instance {k} ({model}): dense simplex {a}, clarabel {b}"
                );
                compared += 1;
            }
            (MuMin::Never, MuMin::Never) => never += 1,
            // clarabel's own trouble is not a disagreement.
            (_, MuMin::Unknown { .. }) => {}
            (a, b) => panic!("instance {k} ({model}): dense simplex {a:?}, clarabel {b:?}"),
        }
    }
    assert!(
        compared + never >= planar * 99 / 100 && compared > 1000 && never > 1000,
        "{compared} values and {never} nevers compared of {planar} planar instances"
    );
}
