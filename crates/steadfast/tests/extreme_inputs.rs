//! Wrong answers once seen at the edges of the input range, each as a regression
//! test. Tiny μ, far frames, a translated motion, numbers beyond f64's
//! reach, and a zero load with a torque.

use crate::motion_support;

use steadfast::contact::{ContactProblem, FrictionModel};
use steadfast::fast::potential_stability_fast;
use steadfast::motion::{AnalysisOptions, ClassInterval, Complete, InstantClass};
use steadfast::scenario::Scenario;
use steadfast::stability::potential::check_witness;
use steadfast::stability::{
    guaranteed_stability, mu_min, percentage_stability, potential_stability, robustness_margin,
    Margin, MuMin, PercentageOptions, Verdict,
};
use steadfast::GroundReaction;

fn static_scenario(name: &str) -> Scenario {
    toml::from_str(&motion_support::text(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn problem(sc: &Scenario, model: FrictionModel) -> (ContactProblem, GroundReaction) {
    let p = sc.problem_with(model).unwrap();
    let r = sc.reaction(&p).unwrap();
    (p, r)
}

fn mu_value(m: MuMin) -> f64 {
    match m {
        MuMin::Value(v) => v,
        other => panic!("μ_min {other:?}"),
    }
}

/// |f_t| ≤ μ·f_n·(1 + 1e-7) at every contact: the strict friction test the
/// issue's witness failed (it exceeded μ by 6e-4 of μ·f_n).
fn within_friction(p: &ContactProblem, forces: &[[f64; 3]]) -> bool {
    p.contacts().frames().iter().zip(forces).all(|(f, w)| {
        let [l1, l2, ln] = f.local(*w);
        l1.hypot(l2) <= f.mu * ln * (1.0 + 1e-7) + 1e-15 * ln.abs().max(1.0)
    })
}

#[test]
fn tiny_mu_inscribed_pyramid_is_never_looser_than_the_cone() {
    let mut sc = static_scenario("case6-two-face.toml");
    sc.mu = 0.00090848;
    let (cone, r) = problem(&sc, FrictionModel::Cone);
    let cone_verdict = potential_stability(&cone, &r);
    assert!(!cone_verdict.is_stable(), "{cone_verdict:?}");
    let cone_mu = mu_value(mu_min(&cone, &r));
    let outer_mu = mu_value(mu_min(
        &cone.with_model(FrictionModel::Outer { faces: 6 }),
        &r,
    ));
    assert!(outer_mu <= cone_mu * (1.0 + 1e-9), "{outer_mu} > {cone_mu}");
    for faces in [6, 10, 14, 18] {
        let p = cone.with_model(FrictionModel::Pyramid { faces });
        match potential_stability(&p, &r) {
            Verdict::Stable { forces } => {
                panic!("pyramid:{faces} stable where the cone is not: {forces:?}")
            }
            Verdict::Unstable { .. } | Verdict::Unknown { .. } => {}
        }
        let m = mu_value(mu_min(&p, &r));
        assert!(
            m >= cone_mu * (1.0 - 1e-9),
            "pyramid:{faces}: {m} < {cone_mu}"
        );
        // The μ_min it reports is certified: stable there (by the fast path
        // that found it; clarabel may call a load this close to the
        // boundary unknown), with a witness inside the friction cone to 1e-7
        // of μ·f_n.
        let at = ContactProblem::new(p.contacts().with_common_mu(m), p.model())
            .with_origin(p.origin())
            .unwrap();
        match potential_stability_fast(&at, &r) {
            Verdict::Stable { forces } => assert!(within_friction(&at, &forces)),
            other => panic!("pyramid:{faces} at its μ_min {m}: {other:?}"),
        }
    }
}

#[test]
fn a_witness_beyond_friction_by_a_tiny_absolute_amount_is_rejected() {
    // The witness: right everywhere but |f_t|/f_n = 1.0006 μ, an
    // absolute excess of only ~1e-6 N on a load of 7.8 N.
    let mut sc = static_scenario("case6-two-face.toml");
    sc.mu = 0.00090848;
    let (p, r) = problem(&sc, FrictionModel::Cone);
    let stable = ContactProblem::new(p.contacts().with_common_mu(0.0009095), p.model())
        .with_origin(p.origin())
        .unwrap();
    let Verdict::Stable { forces } = potential_stability(&stable, &r) else {
        panic!("μ = 0.0009095 is above μ_min");
    };
    check_witness(&stable, &r, &forces).unwrap();
    // The same forces under the smaller μ exceed friction by < 6e-4·μ·f_n.
    assert!(check_witness(&p, &r, &forces).is_err());
}

/// Case 1 with μ = 0.2, below its μ_min 0.2357.
fn case1_low_mu() -> Scenario {
    let mut sc = static_scenario("case1-torque.toml");
    sc.mu = 0.2;
    sc
}

#[test]
fn far_reference_point_keeps_case1_unstable_below_its_mu_min() {
    for o in [1e5, 2e6, 5e6, 1e7] {
        let mut sc = case1_low_mu();
        sc.reference_point = Some([o, o, 0.0]);
        let (p, r) = problem(&sc, sc.friction);
        let v = potential_stability(&p, &r);
        assert!(v.is_unstable(), "O at {o} m: {v:?}");
        let m = mu_value(mu_min(&p, &r));
        assert!((m - 0.235702).abs() < 1e-6, "O at {o} m: μ_min {m}");
    }
}

#[test]
fn far_body_keeps_case1_unstable_below_its_mu_min() {
    for x in [1e5, 2e6, 5e6, 1e7] {
        let mut sc = case1_low_mu();
        for c in &mut sc.contacts {
            c.position[0] += x;
            c.position[1] += x;
        }
        let loads = sc.loads.as_mut().unwrap();
        loads.center_of_mass[0] += x;
        loads.center_of_mass[1] += x;
        let (p, r) = problem(&sc, sc.friction);
        let v = potential_stability(&p, &r);
        assert!(v.is_unstable(), "body at {x} m: {v:?}");
        let m = mu_value(mu_min(&p, &r));
        assert!((m - 0.235702).abs() < 1e-6, "body at {x} m: μ_min {m}");
        // Above μ_min it is stable again, wherever it is.
        sc.mu = 0.24;
        let (p, r) = problem(&sc, sc.friction);
        assert!(potential_stability(&p, &r).is_stable(), "body at {x} m");
    }
}

fn case3_intervals(shift: f64, h: f64) -> Vec<ClassInterval> {
    let mut sc = motion_support::scenario("case3-2c1l.toml");
    sc.discretisation.h = Some(h);
    if let steadfast::motion::ContactsSpec::List(cs) = &mut sc.contacts {
        for c in cs {
            c.position[0] += shift;
            c.position[1] += shift;
        }
    }
    let passive = &mut sc.robot.passive;
    passive.origin[0] += shift;
    passive.origin[1] += shift;
    for b in &mut passive.bodies {
        b.center_of_mass[0] += shift;
        b.center_of_mass[1] += shift;
    }
    let model = sc.build().unwrap();
    let assessor = Complete::default();
    model
        .analyze(&assessor, &AnalysisOptions::default())
        .unwrap()
        .intervals()
        .to_vec()
}

#[test]
fn translating_case3_keeps_its_class_boundary() {
    for h in [2.0, 0.01] {
        let base = case3_intervals(0.0, h);
        assert_eq!(base.len(), 2, "{base:?}");
        assert_eq!(base[0].class, InstantClass::Unstable);
        assert_eq!(base[1].class, InstantClass::Guaranteed);
        assert!((base[0].to - 5.90784).abs() < 5e-6, "{base:?}");
        for shift in [1.0, 1e4, 1e5] {
            let moved = case3_intervals(shift, h);
            assert_eq!(moved.len(), base.len(), "X = {shift}, h = {h}: {moved:?}");
            for (a, b) in moved.iter().zip(&base) {
                assert_eq!(a.class, b.class, "X = {shift}, h = {h}");
                // The refinement tolerance is 1e-6 s.
                assert!(
                    (a.from - b.from).abs() <= 2e-6 && (a.to - b.to).abs() <= 2e-6,
                    "X = {shift}, h = {h}: {a:?} vs {b:?}"
                );
            }
        }
    }
}

#[test]
fn a_passive_origin_beyond_the_supported_range_is_rejected() {
    let mut sc = motion_support::scenario("case3-2c1l.toml");
    sc.robot.passive.origin[0] = 1e154;
    let e = sc.build().unwrap_err();
    assert!(e.field().contains("passive.origin[0]"), "{e}");
    assert!(e.to_string().contains("supported range"), "{e}");
}

#[test]
fn a_huge_moment_is_rejected_not_guaranteed() {
    let mut sc = static_scenario("fig4-7.toml");
    sc.reaction.as_mut().unwrap().moment = [0.0, -1e160, 0.0];
    let p = sc.problem().unwrap();
    let e = sc.reaction(&p).unwrap_err();
    assert_eq!(e.field(), "reaction.M_O[1]", "{e}");
    assert!(e.to_string().contains("supported range"), "{e}");
}

#[test]
fn a_huge_mu_is_rejected_naming_mu() {
    for mu in [1.7e308, 1e15, 1.000_001e6] {
        let mut sc = static_scenario("case1-torque.toml");
        sc.mu = mu;
        let e = sc.problem().unwrap_err();
        assert_eq!(e.field(), "mu", "{e}");
        assert!(e.to_string().contains("supported range"), "{e}");
    }
}

#[test]
fn the_largest_supported_mu_is_computed_right() {
    // μ = 1e6: potentially stable, but not guaranteed: with all the weight
    // on the centre contact P5 no friction, however large, resists the
    // torque (a point contact has no torsional friction). The issue saw
    // PS = 100 % for μ ≥ 1e15.
    let mut sc = static_scenario("case1-torque.toml");
    sc.mu = 1e6;
    let (p, r) = problem(&sc, sc.friction);
    assert!(potential_stability(&p, &r).is_stable());
    let g = guaranteed_stability(&p, &r).unwrap();
    assert!(!g.is_guaranteed(), "{g:?}");
    let c = g.counterexample().unwrap();
    assert_eq!(c.normal_forces, [0.0, 0.0, 0.0, 0.0, 1.0]);
    let ps = percentage_stability(&p, &r, &PercentageOptions::default())
        .unwrap()
        .value
        .unwrap();
    assert!(ps > 0.0 && ps < 100.0, "PS {ps}");
}

#[test]
fn zero_load_with_a_torque_has_no_mu_min_and_a_sensible_margin() {
    let mut sc = static_scenario("case1-torque.toml");
    sc.loads.as_mut().unwrap().weight = Some(0.0);
    let (p, r) = problem(&sc, sc.friction);
    assert_eq!(r.force, [0.0; 3]);
    let v = potential_stability(&p, &r);
    assert!(v.is_unstable(), "{v:?}");
    assert_eq!(mu_min(&p, &r), MuMin::Never);
    assert_eq!(mu_min(&p.with_model(FrictionModel::Cone), &r), MuMin::Never);
    // The margin is per unit |M_C|/L, finite and negative.
    match robustness_margin(&p, &r, &v) {
        Margin::Value(m) => assert!((-1.0..0.0).contains(&m), "{m}"),
        other => panic!("{other:?}"),
    }
    let g = guaranteed_stability(&p, &r).unwrap();
    assert!(!g.is_guaranteed());
    // The counterexample is the one vertex of V_N, F_z = 0 at every contact.
    let c = g.counterexample().expect("a counterexample");
    assert_eq!(c.normal_forces, vec![0.0; 5]);
}

#[test]
fn a_coplanar_grid_is_solved_on_its_hull_vertices_alone() {
    // 32 × 32 ground contacts with one μ: the general solver poses only the
    // hull's four corners, and the witness gives every other contact zero.
    let n = 32;
    let pts: Vec<[f64; 3]> = (0..n * n)
        .map(|k| [(k % n) as f64 * 0.01, (k / n) as f64 * 0.01, 0.0])
        .collect();
    let set = steadfast::ContactSet::on_ground(&pts, 0.5).unwrap();
    let p = ContactProblem::new(set, FrictionModel::Pyramid { faces: 8 });
    let c = p.pivot();
    // 10 N at a point off the centre, a little shear and torsion, about O = P1.
    let at = [c[0] + 0.05, c[1] - 0.03, 0.0];
    let force = [0.5, -0.3, 10.0];
    let moment_c = [0.0, 0.0, 0.02];
    let r = GroundReaction::new(force, moment_c)
        .unwrap()
        .about(at, p.origin());
    let Verdict::Stable { forces } = potential_stability(&p, &r) else {
        panic!("a load well inside the grid is stable");
    };
    check_witness(&p, &r, &forces).unwrap();
    let loaded: Vec<usize> = (0..forces.len())
        .filter(|&i| forces[i] != [0.0; 3])
        .collect();
    assert!(
        loaded
            .iter()
            .all(|&i| [0, n - 1, n * (n - 1), n * n - 1].contains(&i)),
        "{loaded:?}"
    );
    // The same load beyond the hull is unstable, with a certificate.
    let r = GroundReaction::new(force, moment_c)
        .unwrap()
        .about([c[0] + 0.2, c[1], 0.0], p.origin());
    assert!(potential_stability(&p, &r).is_unstable());
}
