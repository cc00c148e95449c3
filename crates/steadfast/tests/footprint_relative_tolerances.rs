//! Every geometric and numeric tolerance is relative to the footprint and
//! to the load in the contacts' own frame (docs/reliability.md): the hull of
//! §5.6, the coplanarity test of §4.3, the denoising of ground loads and the
//! witness re-check answer the same at the origin and at 1e8 m, about any
//! reference point, for loads with tiny components.

use crate::motion_support;

use steadfast::analysis::StaticOptions;
use steadfast::contact::FrictionModel;
use steadfast::icubes::contact_points;
use steadfast::motion::{AnalysisOptions, ClassInterval, Complete, ContactsSpec, InstantClass};
use steadfast::scenario::{ReactionSpec, Scenario};
use steadfast::stability::{potential_stability, robustness_margin, Margin, Verdict};

#[test]
fn an_l_of_three_cubes_keeps_its_five_hull_corners_anywhere() {
    let d = 0.06;
    let base = [[0.03, 0.03, 0.03], [0.09, 0.03, 0.03], [0.03, 0.09, 0.03]];
    let at_origin = contact_points(&base, d).unwrap();
    assert_eq!(at_origin.len(), 5, "{at_origin:?}");
    for shift in [5e4, 6.5e4, 8e4, 9e4, 1e5, 1e6, 1e7, 1e8] {
        let moved: Vec<[f64; 3]> = base
            .iter()
            .map(|c| [c[0] + shift, c[1] - 0.5 * shift, c[2]])
            .collect();
        let hull = contact_points(&moved, d).unwrap();
        assert_eq!(hull.len(), 5, "shift {shift}: {hull:?}");
        for p in &at_origin {
            let q = [p[0] + shift, p[1] - 0.5 * shift];
            assert!(
                hull.iter()
                    .any(|h| (h[0] - q[0]).abs() <= 1e-15 * shift.max(1.0) * 8.0
                        && (h[1] - q[1]).abs() <= 1e-15 * shift.max(1.0) * 8.0),
                "shift {shift}: corner {q:?} missing from {hull:?}"
            );
        }
    }
}

fn case3_hull_intervals(shift: f64) -> Vec<ClassInterval> {
    let mut sc = motion_support::scenario("case3-2c1l.toml");
    sc.contacts = ContactsSpec::Hull;
    let passive = &mut sc.robot.passive;
    passive.origin[0] += shift;
    passive.origin[1] -= shift;
    for b in &mut passive.bodies {
        b.center_of_mass[0] += shift;
        b.center_of_mass[1] -= shift;
    }
    let model = sc.build().unwrap_or_else(|e| panic!("shift {shift}: {e}"));
    model
        .analyze(&Complete::default(), &AnalysisOptions::default())
        .unwrap()
        .intervals()
        .to_vec()
}

#[test]
fn case3_with_hull_contacts_has_the_same_intervals_up_to_1e5_m_away() {
    let base = case3_hull_intervals(0.0);
    assert_eq!(base.len(), 2, "{base:?}");
    assert_eq!(base[0].class, InstantClass::Unstable);
    for shift in [5e4, 7e4, 9e4, 1e5] {
        let moved = case3_hull_intervals(shift);
        assert_eq!(moved.len(), base.len(), "shift {shift}: {moved:?}");
        for (a, b) in moved.iter().zip(&base) {
            assert_eq!(a.class, b.class, "shift {shift}");
            assert!(
                (a.from - b.from).abs() <= 2e-6 && (a.to - b.to).abs() <= 2e-6,
                "shift {shift}: {a:?} vs {b:?}"
            );
        }
    }
}

/// Case 1 at μ = 1e-9 with a free torque of 9e-8 N·m instead of 0.01.
fn case1_tiny_torque() -> Scenario {
    let text = motion_support::text("case1-torque.toml")
        .replace("mu = 0.3", "mu = 1e-9")
        .replace(
            "moments = [[0.0, 0.0, 0.01]]",
            "moments = [[0.0, 0.0, 9e-8]]",
        );
    toml::from_str(&text).unwrap()
}

#[test]
fn a_tiny_torque_survives_a_far_reference_point() {
    // (At |O − C| = 1e8 m, M_C itself carries 16ε·1e8 m·1 N = 4e-7 N·m of
    // rounding, more than the torque: there the answer is rightly unknown.)
    for o in [
        None,
        Some([1e3, 1e3, 0.0]),
        Some([1e7, 1e7, 0.0]),
        Some([-3e6, 5e6, 30.0]),
    ] {
        let mut sc = case1_tiny_torque();
        sc.reference_point = o;
        let p = sc.problem().unwrap();
        let r = sc.reaction(&p).unwrap();
        let rc = p.about_pivot(&r);
        assert!(
            (rc.moment[2] - (-9e-8)).abs() <= 1e-9 * 9e-8 + 1e-15,
            "O = {o:?}: M_C,z = {}",
            rc.moment[2]
        );
        let v = potential_stability(&p, &r);
        assert!(v.is_unstable(), "O = {o:?}: {v:?}");
        match robustness_margin(&p, &r, &v) {
            Margin::Value(margin) => assert!(margin < -1e-6, "O = {o:?}: {margin}"),
            other => panic!("O = {o:?}: {other:?}"),
        }
        let report = sc.analyze_static(None, &StaticOptions::default()).unwrap();
        assert!(report.potential.verdict.is_unstable(), "O = {o:?}");
    }
}

#[test]
fn the_same_load_as_loads_or_as_a_reaction_gives_the_same_verdict() {
    // Case 1's weight (1 N at (0.03, 0.03, 0.03)) and a 9e-8 N·m torque,
    // typed in as (F_R, M_O) about O by hand: M_O = −((C_m − O) × W + τ).
    for o in [[0.0, 0.0, 0.0], [1e7, 1e7, 0.0], [3.0, -2e6, 1e4]] {
        let mut sc = case1_tiny_torque();
        sc.reference_point = Some(o);
        let p = sc.problem().unwrap();
        let from_loads = sc.reaction(&p).unwrap();
        let (cx, cy) = (0.03 - o[0], 0.03 - o[1]);
        let mut typed = sc.clone();
        typed.loads = None;
        typed.reaction = Some(ReactionSpec {
            force: [0.0, 0.0, 1.0],
            moment: [cy, -cx, -9e-8],
        });
        let p2 = typed.problem().unwrap();
        let from_reaction = typed.reaction(&p2).unwrap();
        let (a, b) = (
            potential_stability(&p, &from_loads),
            potential_stability(&p2, &from_reaction),
        );
        assert!(a.is_unstable(), "loads about {o:?}: {a:?}");
        assert!(b.is_unstable(), "reaction about {o:?}: {b:?}");
    }
}

/// A 5 N box centred on a 6 cm square of 4 contacts, pushed sideways.
fn pushed_box(push: [f64; 3], torsion: f64, model: FrictionModel) -> Verdict {
    let text = format!(
        r#"
mu = 0.5
friction = "{model}"
contacts = [
  {{ position = [0.0, 0.0, 0.0] }}, {{ position = [0.06, 0.0, 0.0] }},
  {{ position = [0.06, 0.06, 0.0] }}, {{ position = [0.0, 0.06, 0.0] }},
]
[reaction]
F_R = [{}, {}, {}]
M_O = [{}, {}, {}]
"#,
        push[0],
        push[1],
        5.0 + push[2],
        0.06 * 0.5 * (5.0 + push[2]) - 0.0,
        -0.06 * 0.5 * (5.0 + push[2]),
        torsion + 0.03 * push[1] - 0.03 * push[0],
    );
    let sc: Scenario = toml::from_str(&text).unwrap();
    let p = sc.problem().unwrap();
    let r = sc.reaction(&p).unwrap();
    potential_stability(&p, &r)
}

#[test]
fn a_centred_box_under_a_tiny_push_is_stable_with_its_witness() {
    for model in [
        FrictionModel::Pyramid { faces: 4 },
        FrictionModel::Pyramid { faces: 6 },
        FrictionModel::Cone,
    ] {
        for e in -15..=-6 {
            let t = 5.0 * 10f64.powi(e);
            for (push, torsion) in [
                ([t, 0.0, 0.0], 0.0),
                ([0.0, -t, 0.0], 0.0),
                ([0.0; 3], t * 0.03),
            ] {
                let v = pushed_box(push, torsion, model);
                assert!(
                    v.is_stable(),
                    "{model}, push {push:?}, torsion {torsion}: {v:?}"
                );
            }
        }
    }
}

/// R_x(10°) applied to a vector.
fn tilt(v: [f64; 3]) -> [f64; 3] {
    let (s, c) = 10f64.to_radians().sin_cos();
    [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]]
}

#[test]
fn case1_on_a_tilted_plane_at_map_coordinates_keeps_its_percentage() {
    let at = [5e5, 5e6, 100.0];
    let mut sc: Scenario = toml::from_str(&motion_support::text("case1-torque.toml")).unwrap();
    let base = sc.analyze_static(None, &StaticOptions::default()).unwrap();
    let ps = |r: &steadfast::analysis::StaticReport| match &r.percentage {
        steadfast::analysis::PercentageReport::Applies { percentage, .. } => {
            percentage.value.unwrap()
        }
        other => panic!("{other:?}"),
    };
    assert!((ps(&base) - 38.2716).abs() < 1e-4, "{}", ps(&base));
    let moved = |p: [f64; 3]| {
        let q = tilt(p);
        [q[0] + at[0], q[1] + at[1], q[2] + at[2]]
    };
    for c in &mut sc.contacts {
        c.position = moved(c.position);
        c.normal = tilt(c.normal);
    }
    sc.reference_point = None;
    let loads = sc.loads.as_mut().unwrap();
    loads.center_of_mass = moved(loads.center_of_mass);
    loads.gravity = Some(tilt([0.0, 0.0, -steadfast::loads::STANDARD_GRAVITY]));
    loads.moments = loads.moments.iter().map(|m| tilt(*m)).collect();
    let report = sc.analyze_static(None, &StaticOptions::default()).unwrap();
    assert!(
        (ps(&report) - ps(&base)).abs() < 1e-4,
        "{} vs {}",
        ps(&report),
        ps(&base)
    );
}

#[test]
fn the_cones_interval_holds_what_its_inscribed_pyramid_proves_at_huge_mu() {
    use steadfast::stability::{percentage_stability, PercentageOptions};
    for mu in [2.5e5, 1e6] {
        let mut sc: Scenario = toml::from_str(&motion_support::text("case1-torque.toml")).unwrap();
        sc.mu = mu;
        let opts = PercentageOptions::default();
        let inscribed = {
            let p = sc
                .problem_with(FrictionModel::Pyramid { faces: 16 })
                .unwrap();
            let r = sc.reaction(&p).unwrap();
            percentage_stability(&p, &r, &opts).unwrap().value.unwrap()
        };
        let p = sc.problem_with(FrictionModel::Cone).unwrap();
        let r = sc.reaction(&p).unwrap();
        let cone = percentage_stability(&p, &r, &opts).unwrap();
        let [lo, hi] = cone.interval.unwrap();
        assert!(
            lo >= inscribed - 1e-9,
            "μ = {mu}: [{lo}, {hi}] below pyramid:16's {inscribed}"
        );
        assert!(hi <= 100.0 && lo <= hi, "μ = {mu}: [{lo}, {hi}]");
    }
}
