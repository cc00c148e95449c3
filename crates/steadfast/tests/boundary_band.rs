//! "Within the tolerance band of the boundary, the answer is an
//! explicit boundary/unknown with the measured margin, never the wrong
//! side". Loads placed exactly on the boundary of potential stability, and
//! within 1e-12 relative of it on either side, must be reported on the
//! boundary (`StaticReport::on_boundary`) with a signed margin |m| ≤ band;
//! loads 1e-3 away must not, and carry the verdict of their side.

use crate::common;

use steadfast::analysis::{analyze_static, Boundary, StaticOptions, StaticReport};
use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::stability::{measured_margin, PercentageOptions, TOLERANCE};
use steadfast::GroundReaction;

/// Case 1's μ_min under pyramid:4 (τ = 0.01 N·m, W = 1 N): √2/6 =
/// 0.2357 (`steadfast mu-min scenarios/thesis/case1-torque.toml`; asserted
/// below against `mu_min`).
fn case1_mu_min() -> f64 {
    2f64.sqrt() / 6.0
}

/// Potential stability and margin only (PS is not what this file checks).
fn options() -> StaticOptions {
    StaticOptions {
        percentage: PercentageOptions {
            method: steadfast::stability::Method::MonteCarlo {
                samples: 200,
                seed: 1,
            },
            ..PercentageOptions::default()
        },
        bounds: false,
    }
}

fn case1_at(mu: f64) -> (ContactProblem, GroundReaction) {
    let (p, r) = common::case1(FrictionModel::Pyramid { faces: 4 }, 0.01);
    let q = ContactProblem::new(p.contacts().with_common_mu(mu), p.model())
        .with_origin(p.origin())
        .unwrap();
    (q, r)
}

fn assert_on_boundary(report: &StaticReport, what: &str) {
    let b = report
        .boundary
        .unwrap_or_else(|| panic!("{what}: no boundary entry: {report:?}"));
    assert!(b.within_band && report.on_boundary(), "{what}: {b:?}");
    assert!(b.margin.abs() <= b.band, "{what}: {b:?}");
    assert!(
        b.band >= TOLERANCE && b.band <= 10.0 * TOLERANCE,
        "{what}: {b:?}"
    );
    eprintln!(
        "{what}: {} verdict, margin {:e}, band {:e}",
        report.potential.verdict.label(),
        b.margin,
        b.band
    );
}

fn assert_clear_of_boundary(report: &StaticReport, stable: bool, what: &str) {
    assert!(!report.on_boundary(), "{what}: {:?}", report.boundary);
    assert_eq!(
        report.potential.verdict.is_stable(),
        stable,
        "{what}: {:?}",
        report.potential.verdict
    );
    assert_eq!(
        report.potential.verdict.is_unstable(),
        !stable,
        "{what}: {:?}",
        report.potential.verdict
    );
    let m = report.margin.value().unwrap();
    assert!((m > 0.0) == stable && m.abs() > 1e-6, "{what}: margin {m}");
    eprintln!("{what}: margin {m:e}");
}

#[test]
fn case1_at_its_mu_min_and_within_1e_12_of_it_is_reported_on_the_boundary() {
    let (p, r) = case1_at(0.3);
    let m = steadfast::stability::mu_min(&p, &r).value().unwrap();
    assert!((m / case1_mu_min() - 1.0).abs() < 1e-8, "μ_min {m}");
    for rel in [0.0, 1e-12, -1e-12, 4e-16, -4e-16] {
        let (p, r) = case1_at(case1_mu_min() * (1.0 + rel));
        let report = analyze_static(&p, &r, &options()).unwrap();
        assert_on_boundary(&report, &format!("μ = μ_min·(1 + {rel:e})"));
    }
}

#[test]
fn case1_a_thousandth_from_its_mu_min_is_clear_of_the_boundary_on_its_side() {
    for (rel, stable) in [(1e-3, true), (-1e-3, false)] {
        let (p, r) = case1_at(case1_mu_min() * (1.0 + rel));
        let report = analyze_static(&p, &r, &options()).unwrap();
        assert_clear_of_boundary(&report, stable, &format!("μ = μ_min·(1 + {rel:e})"));
    }
}

/// Four contacts on a square of side `a` (m), a vertical load `w` (N) whose
/// centre of pressure is at x = `x`·a, y = a/2: on the edge x = 0 for
/// `x` = 0 the body is about to tip (V_N reduced to two contacts).
fn tipping(a: f64, w: f64, x: f64, shift: f64) -> (ContactProblem, GroundReaction) {
    let pts = [
        [shift, shift, 0.0],
        [shift + a, shift, 0.0],
        [shift + a, shift + a, 0.0],
        [shift, shift + a, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.5).unwrap();
    let p = ContactProblem::new(set, FrictionModel::Pyramid { faces: 4 })
        .with_origin([shift, shift, 0.0])
        .unwrap();
    // F = (0, 0, w) at (x·a, a/2, 0) from O: M_O = r × F.
    let (cx, cy) = (x * a, 0.5 * a);
    let r = GroundReaction::new([0.0, 0.0, w], [cy * w, -cx * w, 0.0]).unwrap();
    (p, r)
}

#[test]
fn a_centre_of_pressure_on_the_support_edge_is_on_the_boundary_at_any_scale() {
    // Side 1 mm … 100 m, loads 1e-6 … 1e9 N, the square moved up to 1e6 m:
    // the margin is scale-invariant, so the band is the same everywhere.
    for (a, w, shift) in [
        (1.0, 10.0, 0.0),
        (1e-3, 1e-6, 0.0),
        (100.0, 1e9, 0.0),
        (0.06, 1.0, 1e6),
    ] {
        for x in [0.0, 1e-12, -1e-12] {
            let (p, r) = tipping(a, w, x, shift);
            let report = analyze_static(&p, &r, &options()).unwrap();
            assert_on_boundary(
                &report,
                &format!("a = {a}, W = {w}, shift {shift}, x = {x:e}·a"),
            );
        }
        for (x, stable) in [(1e-3, true), (-1e-3, false)] {
            let (p, r) = tipping(a, w, x, shift);
            let report = analyze_static(&p, &r, &options()).unwrap();
            assert_clear_of_boundary(
                &report,
                stable,
                &format!("a = {a}, W = {w}, shift {shift}, x = {x:e}·a"),
            );
        }
    }
}

#[test]
fn the_measured_margin_has_the_sign_of_the_side_and_is_small_on_the_boundary() {
    for (rel, sign) in [(1e-3, 1.0), (-1e-3, -1.0), (0.0, 0.0)] {
        let (p, r) = case1_at(case1_mu_min() * (1.0 + rel));
        let band = Boundary::band(&p, &r);
        let m = measured_margin(&p, &r, band).value().unwrap();
        if sign == 0.0 {
            assert!(m.abs() <= band, "{m}");
        } else {
            assert!(m * sign > band, "μ·(1 + {rel}): {m}");
        }
    }
    // A load far outside: minus its distance to the nearest stable load,
    // as robustness_margin gives for an unstable verdict.
    let (p, r) = tipping(1.0, 10.0, -0.5, 0.0);
    let m = measured_margin(&p, &r, Boundary::band(&p, &r))
        .value()
        .unwrap();
    assert!(m < -0.1, "{m}");
}
