//! Supports with no area: one contact, two contacts, contacts on one line
//! (a biped on two point feet, a body on an edge). Potential stability, its
//! evidence, the margin and μ_min are defined there as everywhere (§4.1,
//! eq. 4.7): forces at points of a line carry no moment about it, so the
//! load's moment about the line must vanish. Checked against an LP of our
//! own (microlp) on random supports whose loads are held by construction
//! or pushed off by a moment about the support or by too much friction.

use crate::common::{microlp_solve, rng};
use rand::Rng;
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::potential_stability_fast;
use steadfast::stability::potential::check_witness;
use steadfast::stability::{mu_min, potential_stability, MuMin, Verdict};
use steadfast::{GroundReaction, Support};

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

/// A random support of `n` contacts on one point (n = 1 or coincident
/// contacts) or one line, sometimes with tilted normals; its kind; and a
/// load that holds (`held`) or not.
fn instance(
    rng: &mut rand::rngs::StdRng,
    point: bool,
    held: bool,
    model: FrictionModel,
) -> (ContactProblem, GroundReaction, Support) {
    let n = if point {
        rng.random_range(1..=3)
    } else {
        rng.random_range(2..=6)
    };
    let base = [
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        0.0,
    ];
    let a = rng.random_range(0.0..std::f64::consts::PI);
    let u = [a.cos(), a.sin(), 0.0];
    let tilted = rng.random_bool(0.3);
    let contacts: Vec<Contact> = (0..n)
        .map(|i| {
            let t = if point || i == 0 {
                0.0
            } else {
                rng.random_range(0.02..0.3) * if i % 2 == 0 { -1.0 } else { 1.0 }
            };
            let mut c = Contact::ground([base[0] + t * u[0], base[1] + t * u[1], 0.0]);
            if tilted {
                c.normal = unit([
                    rng.random_range(-0.3..0.3),
                    rng.random_range(-0.3..0.3),
                    1.0,
                ]);
            }
            c
        })
        .collect();
    let mu = rng.random_range(0.1..0.9);
    let set = ContactSet::new(&contacts, mu).unwrap();
    let kind = set.support();
    let origin = [0.0, 0.0, 0.0];
    let problem = ContactProblem::new(set, model).with_origin(origin).unwrap();
    // Admissible forces: normal 0.5–5 N, tangential within 0.8 of the
    // inscribed friction disc (inside every pyramid of ≥ 4 faces).
    let (mut f, mut m) = ([0.0; 3], [0.0; 3]);
    for fr in problem.contacts().frames() {
        let fnorm = rng.random_range(0.5..5.0);
        let b = rng.random_range(0.0..std::f64::consts::TAU);
        let ft = 0.8 * fr.mu * fnorm * rng.random_range(0.0..1.0) * model.apothem();
        let world = fr.force([ft * b.cos(), ft * b.sin(), fnorm]);
        for k in 0..3 {
            f[k] += world[k];
        }
        let mm = cross(fr.position, world);
        for k in 0..3 {
            m[k] += mm[k];
        }
    }
    if !held {
        let size = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        if rng.random_bool(0.5) {
            // A moment about the support (the line, or any axis for a
            // point), of a relative size no force at the contacts can give.
            let axis = if point { unit([0.3, -0.5, 0.8]) } else { u };
            let e = rng.random_range(1e-4..1e-1) * size * 0.1;
            for k in 0..3 {
                m[k] += e * axis[k];
            }
        } else {
            // Far more friction than μ allows: a sideways force through C.
            let c = problem.pivot();
            let side = 3.0 * size * [1.0, 2.0][rng.random_range(0..2)];
            let push = [side * -u[1], side * u[0], 0.0];
            for k in 0..3 {
                f[k] += push[k];
            }
            let mm = cross(c, push);
            for k in 0..3 {
                m[k] += mm[k];
            }
        }
    }
    (problem, GroundReaction::new(f, m).unwrap(), kind)
}

fn label(v: &Verdict) -> &'static str {
    v.label()
}

#[test]
fn point_and_line_supports_agree_with_an_lp_of_our_own() {
    let mut rng = rng(4242);
    let models = [
        FrictionModel::Pyramid { faces: 4 },
        FrictionModel::Pyramid { faces: 8 },
        FrictionModel::Outer { faces: 6 },
    ];
    let (mut agreed, mut unknown, mut lp_failed, mut lp_decided) = (0, 0, 0, 0);
    let (mut points, mut lines) = (0, 0);
    let cases = 4_000;
    for k in 0..cases {
        let point = k % 3 == 0;
        let held = k % 2 == 0;
        let model = models[(k / 3) % models.len()];
        let (p, r, kind) = instance(&mut rng, point, held, model);
        assert_eq!(
            kind,
            if point { Support::Point } else { Support::Line },
            "{k}"
        );
        match kind {
            Support::Point => points += 1,
            _ => lines += 1,
        }
        let general = potential_stability(&p, &r);
        let fast = potential_stability_fast(&p, &r);
        for (which, v) in [("general", &general), ("fast", &fast)] {
            match v {
                Verdict::Stable { forces } => check_witness(&p, &r, forces).unwrap(),
                Verdict::Unknown { reason } => {
                    unknown += 1;
                    eprintln!("{which} {kind:?} held {held} {model}: {reason}");
                }
                Verdict::Unstable { .. } => {}
            }
        }
        // The construction decides the truth; the LP must agree where it
        // answers.
        let want = if held { "stable" } else { "unstable" };
        for v in [&general, &fast] {
            if !matches!(v, Verdict::Unknown { .. }) {
                assert_eq!(
                    label(v),
                    want,
                    "instance {k} ({kind:?}, {model}): {v:?}\n{p:?}\n{r:?}"
                );
                agreed += 1;
            }
        }
        match microlp_solve(&p, &r) {
            Ok(Some(_)) => assert!(held, "instance {k}: the LP holds an unheld load"),
            Ok(None) => assert!(!held, "instance {k}: the LP refuses a held load"),
            Err(_) => lp_failed += 1,
        }
        lp_decided += 1;
    }
    eprintln!(
        "{points} point and {lines} line supports: {agreed} verdicts agree, {unknown} unknown, LP failed on {lp_failed}"
    );
    assert!(unknown <= cases / 100, "{unknown} unknown verdicts");
    // microlp's simplex, tuned for sharp verdicts, gives up on some of the
    // ill-scaled moment rows of a point support; it must decide most.
    assert!(lp_failed <= cases / 10, "the LP failed {lp_failed} times");
    assert!(lp_decided - lp_failed >= 3 * cases / 4);
}

#[test]
fn a_biped_on_two_point_feet_holds_only_with_its_centre_of_mass_over_them() {
    // Feet at (±0.1, 0, 0), 60 kg, CoM at height 0.9 m.
    let feet = [[-0.1, 0.0, 0.0], [0.1, 0.0, 0.0]];
    let set = ContactSet::on_ground(&feet, 0.6).unwrap();
    assert_eq!(set.support(), Support::Line);
    let p = ContactProblem::new(set, FrictionModel::Pyramid { faces: 4 })
        .with_origin([0.0; 3])
        .unwrap();
    for (y, want) in [(0.0, "stable"), (1e-3, "unstable"), (-0.05, "unstable")] {
        let loads = steadfast::Loads::weight(60.0, [0.03, y, 0.9]);
        let r = loads.ground_reaction([0.0; 3]).unwrap();
        let v = potential_stability_fast(&p, &r);
        assert_eq!(v.label(), want, "CoM y = {y}: {v:?}");
        assert_eq!(potential_stability(&p, &r).label(), want, "CoM y = {y}");
        let m = mu_min(&p, &r);
        match want {
            "stable" => assert_eq!(m, MuMin::Value(0.0), "y = {y}"),
            _ => assert_eq!(m, MuMin::Never, "y = {y}"),
        }
    }
}

#[test]
fn one_contact_holds_a_load_through_it_and_nothing_else() {
    for at in [[0.0, 0.0, 0.0], [0.3, -0.2, 0.0], [1e5, 2e5, 0.0]] {
        let set = ContactSet::on_ground(&[at], 0.5).unwrap();
        assert_eq!(set.support(), Support::Point);
        let p = ContactProblem::new(set, FrictionModel::Cone);
        // Straight down through the contact, then slanted within μ, then
        // beyond μ, then with the CoM 1 mm aside.
        let through = |f: [f64; 3]| GroundReaction::new(f, [0.0; 3]).unwrap();
        assert!(potential_stability_fast(&p, &through([0.0, 0.0, 10.0])).is_stable());
        assert!(potential_stability_fast(&p, &through([4.0, 0.0, 10.0])).is_stable());
        assert!(potential_stability_fast(&p, &through([6.0, 0.0, 10.0])).is_unstable());
        let aside = GroundReaction::new([0.0, 0.0, 10.0], [0.01, 0.0, 0.0]).unwrap();
        assert!(potential_stability_fast(&p, &aside).is_unstable(), "{at:?}");
        assert!(potential_stability(&p, &aside).is_unstable(), "{at:?}");
    }
}

#[test]
fn no_contact_is_an_error_naming_contacts() {
    let e = ContactSet::on_ground(&[], 0.5).unwrap_err();
    assert_eq!(e.field(), "contacts");
}
