//! Properties of percentage and guaranteed stability: chart invariance
//! (eq. 4.24), convergence of grid and Monte Carlo to the exact value, the
//! zonotope test against an independent LP, guaranteed ⟺ PS = 100 %.

use crate::common::case1;

use microlp::{ComparisonOp, OptimizationDirection, Problem};
use proptest::prelude::*;
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::ground::{GroundProblem, StableSet};
use steadfast::loads::GroundReaction;
use steadfast::stability::percentage::Measure;
use steadfast::stability::{guaranteed_stability, percentage_stability, Method, PercentageOptions};

fn exact(p: &ContactProblem, r: &GroundReaction, independent: Option<Vec<usize>>) -> f64 {
    let o = PercentageOptions {
        method: Method::Exact,
        independent,
        ..PercentageOptions::default()
    };
    percentage_stability(p, r, &o).unwrap().value.unwrap()
}

fn grid(p: &ContactProblem, r: &GroundReaction, hs: f64, independent: Option<Vec<usize>>) -> f64 {
    let o = PercentageOptions {
        independent,
        ..PercentageOptions::with_method(Method::Grid { hs })
    };
    percentage_stability(p, r, &o).unwrap().value.unwrap()
}

/// Every pair of independent F_z's whose complement is not collinear.
fn charts(nc: usize) -> Vec<Vec<usize>> {
    let mut v = Vec::new();
    for i in 0..nc {
        for j in i + 1..nc {
            v.push(vec![i, j]);
        }
    }
    v
}

#[test]
fn case1_ps_does_not_depend_on_the_independent_forces() {
    for m in [
        FrictionModel::pyramid(4).unwrap(),
        FrictionModel::pyramid(8).unwrap(),
    ] {
        let (p, r) = case1(m, 0.01);
        let want = exact(&p, &r, None);
        let mut used = 0;
        for c in charts(5) {
            let o = PercentageOptions {
                method: Method::Exact,
                independent: Some(c.iter().map(|i| i + 1).collect()),
                ..PercentageOptions::default()
            };
            // Charts whose solved contacts are collinear are rejected.
            let Ok(ps) = percentage_stability(&p, &r, &o) else {
                continue;
            };
            used += 1;
            assert!(
                (ps.value.unwrap() - want).abs() < 1e-9,
                "{m} {c:?}: {:?} vs {want}",
                ps.value
            );
        }
        assert!(used >= 6, "{used}");
    }
}

#[test]
fn grid_converges_to_exact_in_every_chart() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let want = exact(&p, &r, None);
    for c in [None, Some(vec![1, 5]), Some(vec![2, 3])] {
        let coarse = (grid(&p, &r, 0.05, c.clone()) - want).abs();
        let fine = (grid(&p, &r, 0.002, c.clone()) - want).abs();
        eprintln!("grid error {c:?}: h=0.05 {coarse:.4}, h=0.002 {fine:.4}");
        assert!(fine < 0.5, "{c:?}: {fine}");
    }
}

#[test]
fn monte_carlo_converges_to_exact_and_is_reproducible() {
    for m in [
        FrictionModel::pyramid(4).unwrap(),
        FrictionModel::pyramid(6).unwrap(),
    ] {
        let (p, r) = case1(m, 0.01);
        let want = exact(&p, &r, None);
        let o = PercentageOptions::with_method(Method::MonteCarlo {
            samples: 200_000,
            seed: 7,
        });
        let a = percentage_stability(&p, &r, &o).unwrap();
        let b = percentage_stability(&p, &r, &o).unwrap();
        assert_eq!(a, b);
        let [lo, hi] = a.interval.unwrap();
        eprintln!(
            "{m}: MC {:.4} [{lo:.4}, {hi:.4}] exact {want:.4}",
            a.value.unwrap()
        );
        assert!(lo - 0.1 <= want && want <= hi + 0.1);
        assert!((a.value.unwrap() - want).abs() < 0.5);
        let json = serde_json::to_value(&a).unwrap();
        assert_eq!(json["method"], "monte_carlo");
        assert!(json["interval"].is_array());
    }
}

#[test]
fn zero_measure_cases_are_stated() {
    let sq = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let set = ContactSet::on_ground(&sq, 0.5).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    // Centre of pressure outside the contacts: V_N empty, the body tips.
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.5, -2.0, 0.0]).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!(
        (ps.measure, ps.value, ps.potentially_stable),
        (Measure::Empty, Some(0.0), false)
    );
    let g = guaranteed_stability(&p, &r).unwrap();
    assert!(!g.is_guaranteed() && g.tips());
    // Centre of pressure on a corner: V_N is one point.
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!((ps.measure, ps.value), (Measure::Point, Some(100.0)));
    // Friction-free, with a tangential load: S is empty.
    let set = ContactSet::on_ground(&sq, 0.0).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    let r = GroundReaction::new([0.1, 0.0, 1.0], [0.5, -0.5, 0.0]).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!(
        (ps.measure, ps.value, ps.potentially_stable),
        (Measure::Full, Some(0.0), false)
    );
    // …and without it S = V_N.
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.5, -0.5, 0.0]).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert!((ps.value.unwrap() - 100.0).abs() < 1e-9);
    assert!(guaranteed_stability(&p, &r).unwrap().is_guaranteed());
}

#[test]
fn non_ground_contacts_are_a_typed_error() {
    let c = vec![
        Contact::ground([0.0, 0.0, 0.0]),
        Contact::ground([1.0, 0.0, 0.0]),
        Contact::ground([0.0, 1.0, 0.0]),
        Contact::ground([0.0, 1.0, 1.0]).with_normal([0.0, -1.0, 0.0]),
    ];
    let p = ContactProblem::new(ContactSet::new(&c, 0.3).unwrap(), FrictionModel::Cone);
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.1, -0.1, 0.0]).unwrap();
    let e = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap_err();
    assert_eq!(e.field(), "contacts");
    assert_eq!(
        guaranteed_stability(&p, &r).unwrap_err().field(),
        "contacts"
    );
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let bad = PercentageOptions::with_method(Method::Grid { hs: -1.0 });
    assert_eq!(
        percentage_stability(&p, &r, &bad).unwrap_err().field(),
        "method.hs"
    );
    let bad = PercentageOptions {
        independent: Some(vec![4, 4]),
        ..PercentageOptions::with_method(Method::Grid { hs: 0.1 })
    };
    assert_eq!(
        percentage_stability(&p, &r, &bad).unwrap_err().field(),
        "independent"
    );
}

/// Independent check: is there (F_xi, F_yi) with (4.9) and the pyramid's
/// facets, by microlp? Ground contacts with default tangents (t₁ = x).
fn lp_feasible(
    pts: &[[f64; 2]],
    mu: &[f64],
    model: FrictionModel,
    fz: &[f64],
    w: [f64; 3],
) -> bool {
    let mut lp = Problem::new(OptimizationDirection::Minimize);
    let c = model.apothem();
    let vars: Vec<_> = pts
        .iter()
        .map(|_| {
            (
                lp.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)),
                lp.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)),
            )
        })
        .collect();
    for (i, &(x, y)) in vars.iter().enumerate() {
        for a in model.facet_normals() {
            lp.add_constraint([(x, a[0]), (y, a[1])], ComparisonOp::Le, mu[i] * c * fz[i]);
        }
    }
    let p0 = pts[0];
    let fx: Vec<_> = vars.iter().map(|v| (v.0, 1.0)).collect();
    let fy: Vec<_> = vars.iter().map(|v| (v.1, 1.0)).collect();
    let mut mz = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        let (rx, ry) = (pts[i][0] - p0[0], pts[i][1] - p0[1]);
        mz.push((v.0, -ry));
        mz.push((v.1, rx));
    }
    lp.add_constraint(&fx, ComparisonOp::Eq, w[0]);
    lp.add_constraint(&fy, ComparisonOp::Eq, w[1]);
    lp.add_constraint(&mz, ComparisonOp::Eq, w[2]);
    lp.solve().is_ok()
}

#[test]
fn zonotope_test_agrees_with_an_lp() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(42);
    let (mut checked, mut skipped, mut stable) = (0, 0, 0);
    let models = [
        FrictionModel::pyramid(4).unwrap(),
        FrictionModel::pyramid(6).unwrap(),
        FrictionModel::pyramid(8).unwrap(),
        FrictionModel::outer(4).unwrap(),
    ];
    while checked < 10_000 {
        let nc = rng.random_range(4..8);
        let mut pts: Vec<[f64; 2]> = Vec::new();
        for k in 0..nc {
            let p = match rng.random_range(0..5) {
                0 if k > 0 => pts[rng.random_range(0..k)], // repeated contact
                1 if k > 1 => {
                    let (a, b) = (pts[0], pts[1]); // collinear with P1, P2
                    let t: f64 = rng.random_range(-1.0..2.0);
                    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
                }
                _ => [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)],
            };
            pts.push(p);
        }
        let mu: Vec<f64> = (0..nc)
            .map(|_| {
                if rng.random_bool(0.15) {
                    0.0
                } else {
                    rng.random_range(0.1..1.0)
                }
            })
            .collect();
        let contacts: Vec<Contact> = pts
            .iter()
            .zip(&mu)
            .map(|(p, m)| Contact {
                mu: Some(*m),
                ..Contact::ground([p[0], p[1], 0.0])
            })
            .collect();
        let Ok(set) = ContactSet::new(&contacts, 0.5) else {
            continue;
        };
        // A line or point support has no V_N chart; these draws want an area.
        if set.support() != steadfast::Support::Area {
            continue;
        }
        let model = models[rng.random_range(0..models.len())];
        let w = [
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
        ];
        let r = GroundReaction::new([w[0], w[1], 1.0], [0.0, 0.0, w[2]]).unwrap();
        let p = ContactProblem::new(set, model);
        let g = GroundProblem::new(&p, &r).unwrap();
        let s = StableSet::new(&g, model).unwrap();
        for _ in 0..20 {
            let fz: Vec<f64> = (0..nc)
                .map(|_| {
                    if rng.random_bool(0.3) {
                        0.0
                    } else {
                        rng.random_range(0.0..1.0)
                    }
                })
                .collect();
            let scaled: Vec<f64> = fz.iter().map(|f| f / g.scale()).collect();
            let m = s.margin(&scaled);
            if m.abs() < 1e-7 {
                skipped += 1;
                continue;
            }
            let lp = lp_feasible(&pts, &mu, model, &fz, w);
            assert_eq!(
                m > 0.0,
                lp,
                "{model} pts {pts:?} mu {mu:?} fz {fz:?} w {w:?} margin {m}"
            );
            stable += lp as usize;
            checked += 1;
        }
    }
    eprintln!(
        "zonotope vs LP: {checked} agreed ({stable} stable), {skipped} on the boundary skipped"
    );
    assert!(skipped < checked / 20);
    assert!(stable > 1000 && checked - stable > 1000);
}

fn random_instance() -> impl Strategy<Value = (Vec<[f64; 2]>, f64, [f64; 2], [f64; 3], usize)> {
    (
        proptest::collection::vec((-1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y)| [x, y]), 4..7),
        0.1..1.0f64,
        (0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b)| [a, b]),
        (-0.2..0.2f64, -0.2..0.2f64, -0.2..0.2f64).prop_map(|(a, b, c)| [a, b, c]),
        0..3usize,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn guaranteed_iff_ps_is_100((pts, mu, bary, w, m) in random_instance()) {
        let model = [FrictionModel::pyramid(4).unwrap(), FrictionModel::pyramid(6).unwrap(), FrictionModel::outer(8).unwrap()][m];
        let set = ContactSet::on_ground(&pts.iter().map(|p| [p[0], p[1], 0.0]).collect::<Vec<_>>(), mu);
        prop_assume!(set.is_ok());
        let set = set.unwrap();
        // Centre of pressure inside the triangle P1 P2 P3 (when not collinear).
        let (a, b, c) = (pts[0], pts[1], pts[2]);
        let (s, t) = if bary[0] + bary[1] > 1.0 { (1.0 - bary[0], 1.0 - bary[1]) } else { (bary[0], bary[1]) };
        let cop = [a[0] + s * (b[0] - a[0]) + t * (c[0] - a[0]), a[1] + s * (b[1] - a[1]) + t * (c[1] - a[1])];
        let o = [pts[0][0], pts[0][1], 0.0];
        let p = ContactProblem::new(set, model);
        // M about P1 of a unit normal load at the centre of pressure.
        let r = GroundReaction::new([w[0], w[1], 1.0], [cop[1] - o[1], -(cop[0] - o[0]), w[2]]).unwrap();
        let ps = percentage_stability(&p, &r, &PercentageOptions::default());
        prop_assume!(ps.is_ok());
        let ps = ps.unwrap();
        prop_assume!(ps.measure == Measure::Full);
        let v = ps.value.unwrap();
        let g = guaranteed_stability(&p, &r).unwrap();
        if g.is_guaranteed() {
            prop_assert!(v > 100.0 - 1e-6, "guaranteed but PS = {v}");
        } else {
            let tiny = g.unknown().is_some()
                || g.counterexample().as_ref().and_then(|c| c.shortfall).is_some_and(|s| s < 1e-6);
            prop_assert!(v < 100.0 - 1e-12 || tiny, "not guaranteed but PS = {v}: {g:?}");
        }
    }
}
