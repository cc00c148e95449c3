//! The exact cone's certified PS interval (n_z ≤ 2), and the honest
//! reporting of zero-volume S and degenerate V_N.

use crate::common::{case1, D};

use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::GroundReaction;
use steadfast::stability::percentage::Measure;
use steadfast::stability::{percentage_stability, Method, PercentageMethod, PercentageOptions};

#[test]
fn case1_cone_interval_is_certified_and_narrow() {
    let (p, r) = case1(FrictionModel::Cone, 0.01);
    let opts = PercentageOptions::default();
    let ps = percentage_stability(&p, &r, &opts).unwrap();
    let [lo, hi] = ps.interval.unwrap();
    let c = ps.cone().unwrap();
    eprintln!(
        "Case 1 cone: PS ∈ [{lo:.10}, {hi:.10}] %, width {:.2e}, {} solves, {} cuts",
        hi - lo,
        c.solves,
        c.cuts,
    );
    assert_eq!(ps.method(), PercentageMethod::ExactBracket);
    assert!(c.converged && hi - lo <= opts.cone_width);
    assert!(lo <= ps.value.unwrap() && ps.value.unwrap() <= hi);
    // pyramid:4 ⊂ cone, so PS(cone) ≥ PS(pyramid:4) = 31/81.
    let pyr4 = 100.0 * 31.0 / 81.0;
    assert!(hi >= pyr4 - 1e-9);
}

/// Monte Carlo under the cone's own membership (its SOCP where the 32-gon
/// brackets disagree), independent of the sandwich: the certified
/// interval must lie within its 99.9 % band.
fn check_against_monte_carlo(p: &ContactProblem, r: &GroundReaction, samples: u64) {
    let ps = percentage_stability(p, r, &PercentageOptions::default()).unwrap();
    let [lo, hi] = ps.interval.unwrap();
    assert!(hi - lo <= 1e-6, "width {}", hi - lo);
    let mc = percentage_stability(
        p,
        r,
        &PercentageOptions::with_method(Method::MonteCarlo { samples, seed: 3 }),
    )
    .unwrap();
    let v = mc.value.unwrap() / 100.0;
    let sigma = 100.0 * (v * (1.0 - v) / samples as f64).sqrt();
    let mid = 0.5 * (lo + hi);
    eprintln!("cone [{lo}, {hi}] vs Monte Carlo {} ± {sigma}", 100.0 * v);
    assert!((100.0 * v - mid).abs() <= 3.3 * sigma + 1e-9);
}

#[test]
fn cone_interval_agrees_with_monte_carlo_in_two_dimensions() {
    // Case 1 with a larger torque and a shifted weight: a curved boundary.
    let pts = [
        [0.0, 0.0, 0.0],
        [0.0, D, 0.0],
        [D, D, 0.0],
        [D, 0.0, 0.0],
        [0.4 * D, 0.6 * D, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.3).unwrap();
    let r = GroundReaction::new([0.05, 0.1, 1.0], [0.55 * D, -0.45 * D, 0.004]).unwrap();
    check_against_monte_carlo(&ContactProblem::new(set, FrictionModel::Cone), &r, 200_000);
}

#[test]
fn cone_interval_agrees_with_monte_carlo_in_one_dimension() {
    let pts = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.2, 0.9, 0.0],
        [-0.1, 1.0, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.4).unwrap();
    let r = GroundReaction::new([0.2, 0.1, 1.0], [0.5, -0.5, 0.15]).unwrap();
    check_against_monte_carlo(&ContactProblem::new(set, FrictionModel::Cone), &r, 200_000);
}

#[test]
fn stable_set_without_volume_is_reported_as_potentially_stable_with_ps_zero() {
    // Case 1 under pyramid:4 with M_z = μ·W·d/√2: the corners hold the
    // torque about P5 only with F_z5 = 0, so S is the face F_z5 = 0 of V_N.
    let w = 1.0;
    let m = 0.3 * w * D / 2f64.sqrt();
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), m);
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    eprintln!("{:?} {:?}", ps.value, ps.interval);
    assert_eq!(ps.measure, Measure::Full);
    assert!(ps.value.unwrap().abs() < 1e-9);
    assert!(ps.potentially_stable);
    assert!(ps.zero_volume_stable_set);
    // Just beyond, nothing is stable.
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), m * 1.001);
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!(ps.value, Some(0.0));
    assert!(!ps.potentially_stable && !ps.zero_volume_stable_set);
}

#[test]
fn degenerate_valid_normal_forces_state_why_the_value_is_null() {
    // A square's corners with the centre of pressure on the edge P1P2: only
    // F_z1, F_z2 can carry load, V_N is a segment of zero area in n_z = 1.
    let sq = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let set = ContactSet::on_ground(&sq, 0.5).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    // Centre of pressure (0.5, 0): moment (y, −x)·F_z.
    let stable = GroundReaction::new([0.0, 0.0, 1.0], [0.0, -0.5, 0.0]).unwrap();
    let ps = percentage_stability(&p, &stable, &PercentageOptions::default()).unwrap();
    eprintln!("{:?}", (ps.measure, ps.value));
    assert_eq!(ps.measure, Measure::Point);
}

#[test]
fn degenerate_segment_of_valid_normal_forces_part_stable_has_no_value() {
    // P1, P5, P2 on the x-axis, the centre of pressure (0.3, 0) on it: V_N
    // is the segment from (F_z1, F_z5) = (0.4, 0.6) to (F_z1, F_z2) =
    // (0.7, 0.3), of zero area in n_z = 2. The torque is held at the second
    // end (lever 1) but not the first (lever 0.5).
    let pts = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.5, 0.0, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.5).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.0, -0.3, 0.09]).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!(ps.measure, Measure::Degenerate);
    // No ratio of n_z-volumes exists and none is invented.
    assert_eq!((ps.value, ps.interval), (None, None));
    assert!(ps.potentially_stable && !ps.zero_volume_stable_set);
    let json = serde_json::to_value(&ps).unwrap();
    assert!(json["value"].is_null());
    assert_eq!(json["measure"], "degenerate");
}
