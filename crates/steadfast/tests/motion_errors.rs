//! Bad motion input: every error names its field; nothing panics.

use crate::motion_support;

use crate::motion_support::{scenario, text};
use steadfast::motion::{ContactsSpec, MotionScenario};

fn field_of(sc: &MotionScenario) -> String {
    sc.build()
        .expect_err("should be rejected")
        .field()
        .to_string()
}

#[test]
fn nan_inputs_name_their_field() {
    let base = scenario("case2-1c1l.toml");
    let mut sc = base.clone();
    sc.discretisation.h = Some(f64::NAN);
    assert_eq!(field_of(&sc), "discretisation.h");
    let mut sc = base.clone();
    sc.mu = f64::NAN;
    assert_eq!(field_of(&sc), "mu");
    let mut sc = base.clone();
    sc.robot.passive.bodies[0].center_of_mass[2] = f64::NAN;
    assert!(field_of(&sc).starts_with("robot.passive.bodies[0]"));
    // TOML has a NaN literal.
    let t = text("case2-1c1l.toml").replace("q0 = 0.0", "q0 = nan");
    let sc: MotionScenario = toml::from_str(&t).unwrap();
    assert_eq!(field_of(&sc), "motion[0].q0");
}

#[test]
fn non_positive_times_name_their_field() {
    let base = scenario("case2-1c1l.toml");
    let mut sc = base.clone();
    sc.discretisation.h = Some(-0.1);
    assert_eq!(field_of(&sc), "discretisation.h");
    let mut sc = base.clone();
    sc.discretisation.t_f = Some(0.0);
    assert_eq!(field_of(&sc), "discretisation.t_f");
    let mut sc = base.clone();
    sc.motion[0] = steadfast::dynamics::TrajectorySpec::Quintic {
        q0: 0.0,
        qf: 1.0,
        t_f: -1.0,
    };
    assert_eq!(field_of(&sc), "motion[0].t_f");
    let mut sc = base.clone();
    sc.discretisation.h = None;
    sc.discretisation.n_d = Some(0);
    assert_eq!(field_of(&sc), "discretisation.n_d");
    let mut sc = base.clone();
    sc.discretisation.n_d = Some(5);
    assert_eq!(field_of(&sc), "discretisation");
    let mut sc = base.clone();
    sc.h_s = Some(-0.01);
    assert_eq!(field_of(&sc), "h_s");
}

#[test]
fn missing_joint_motions_name_the_field() {
    let mut sc = scenario("case3-2c1l.toml");
    sc.motion.clear();
    assert_eq!(field_of(&sc), "motion");
    // A missing `[[motion]]` table entirely is a parse error naming it.
    let t = text("case3-2c1l.toml").replace("[[motion]]", "[unused]");
    let e = toml::from_str::<MotionScenario>(&t).unwrap_err();
    assert!(e.to_string().contains("unknown field `unused`"), "{e}");
    let t = text("case3-2c1l.toml").replace("[[motion]]\n", "").replace(
        "kind = \"quintic\"\nq0 = 0.0\nqf = -1.5707963267948966\nt_f = 10.0\n",
        "",
    );
    let e = toml::from_str::<MotionScenario>(&t).unwrap_err();
    assert!(e.to_string().contains("missing field `motion`"), "{e}");
}

#[test]
fn unknown_keys_are_rejected_by_name() {
    let t = text("case2-1c1l.toml").replace("h = 2.0", "h = 2.0\nstep = 1.0");
    let e = toml::from_str::<MotionScenario>(&t).unwrap_err();
    assert!(e.to_string().contains("unknown field `step`"), "{e}");
    let t = text("case2-1c1l.toml").replace("mu = 0.3", "mu = 0.3\nmu_typo = 1");
    let e = toml::from_str::<MotionScenario>(&t).unwrap_err();
    assert!(e.to_string().contains("mu_typo"), "{e}");
}

#[test]
fn contacts_are_a_list_or_hull() {
    let t = text("case2-1c1l.toml");
    let start = t.find("contacts = [").unwrap();
    let end = start + t[start..].find("]\n\n").unwrap() + 2;
    let hull = format!("{}contacts = \"hull\"\n{}", &t[..start], &t[end..]);
    let sc: MotionScenario = toml::from_str(&hull).unwrap();
    assert_eq!(sc.contacts, ContactsSpec::Hull);
    sc.build().unwrap();
    let bad = hull.replace("\"hull\"", "\"hul\"");
    let e = toml::from_str::<MotionScenario>(&bad).unwrap_err();
    assert!(e.to_string().contains("hull"), "{e}");
    // No passive cube on the ground: the hull cannot be taken.
    let mut sc = sc;
    sc.robot.passive.bodies[0].center_of_mass[2] = 0.5;
    assert_eq!(field_of(&sc), "contacts");
    // A listed contact with a bad normal names it.
    let mut sc = scenario("case2-1c1l.toml");
    if let ContactsSpec::List(l) = &mut sc.contacts {
        l[2].normal = [0.0, 0.0, 0.0];
    }
    assert_eq!(field_of(&sc), "contacts[2].normal");
}

fn error_of(sc: &MotionScenario) -> steadfast::Error {
    sc.build().expect_err("should be rejected")
}

#[test]
fn joint_values_beyond_the_supported_range_are_errors() {
    use steadfast::dynamics::{Interpolation, TrajectorySpec};
    // Case 3 with q_f = 1e200 rad was classed guaranteed at every instant.
    let base = scenario("case3-2c1l.toml");
    let mut sc = base.clone();
    sc.motion[0] = TrajectorySpec::Quintic {
        q0: 0.0,
        qf: 1e200,
        t_f: 10.0,
    };
    let e = error_of(&sc);
    assert_eq!(e.field(), "motion[0].qf");
    assert!(
        e.to_string().contains("supported range [-1e6, 1e6] rad"),
        "{e}"
    );
    // In range, but its rate (15/8·Δ/t_f) is not.
    sc.motion[0] = TrajectorySpec::Quintic {
        q0: 0.0,
        qf: 1e3,
        t_f: 1e-3,
    };
    let e = error_of(&sc);
    assert_eq!(e.field(), "motion[0]");
    assert!(
        e.to_string().contains("peak rate") && e.to_string().contains("rad/s"),
        "{e}"
    );
    // …or its acceleration (10/√3·Δ/t_f²), with the rate in range.
    sc.motion[0] = TrajectorySpec::Quintic {
        q0: 0.0,
        qf: 500.0,
        t_f: 1e-3,
    };
    let e = error_of(&sc);
    assert!(e.to_string().contains("peak acceleration"), "{e}");
    // A sample of 1e300 (as a CSV row would give it).
    sc.motion[0] = TrajectorySpec::Samples {
        samples: vec![[0.0, 0.0], [1.0, 1e300], [2.0, 0.0]],
        interpolation: Interpolation::Linear,
    };
    let e = error_of(&sc);
    assert_eq!(e.field(), "motion[0].samples[1].q");
    // Samples in range whose interpolation is not: the linear rate, the
    // cubic's acceleration at a sample and its overshoot between samples.
    sc.motion[0] = TrajectorySpec::Samples {
        samples: vec![[0.0, 0.0], [1e-7, 1.0]],
        interpolation: Interpolation::Linear,
    };
    let e = error_of(&sc);
    assert_eq!(e.field(), "motion[0].samples[1]");
    assert!(e.to_string().contains("θ̇ = 1e7 rad/s"), "{e}");
    sc.motion[0] = TrajectorySpec::Samples {
        samples: vec![[0.0, 0.0], [1e-4, 50.0], [2e-4, 0.0]],
        interpolation: Interpolation::Cubic,
    };
    let e = error_of(&sc);
    assert!(e.to_string().contains("reaches θ̈ = -1.5e10 rad/s²"), "{e}");
    // The same samples, linear: every rate 5e5 rad/s, in range.
    sc.motion[0] = TrajectorySpec::Samples {
        samples: vec![[0.0, 0.0], [1e-4, 50.0], [2e-4, 0.0]],
        interpolation: Interpolation::Linear,
    };
    assert!(sc.build().is_ok());
    let overshoot = TrajectorySpec::Samples {
        // Every sample within 1e6 rad; the spline rises past t = 1 s.
        samples: vec![[0.0, 9.9e5], [1.0, 1e6], [3.0, 9.9e5]],
        interpolation: Interpolation::Cubic,
    };
    let mut over = base.clone();
    over.motion[0] = overshoot;
    over.discretisation.t_f = Some(4.0);
    let e = error_of(&over);
    assert!(e.to_string().contains("reaches θ = "), "{e}");
    // The thesis' own motion is far inside every range.
    assert!(base.build().is_ok());
}

#[test]
fn joint_states_given_directly_are_range_checked() {
    use steadfast::dynamics::{BodySystemChain, JointState};
    let sc = scenario("case3-2c1l.toml");
    let chain = BodySystemChain::new(&sc.robot).unwrap();
    let mut ws = chain.workspace();
    for (state, field) in [
        ((2e6, 0.0, 0.0), "joints[0].q"),
        ((0.0, -2e6, 0.0), "joints[0].qd"),
        ((0.0, 0.0, 2e9), "joints[0].qdd"),
    ] {
        let j = JointState {
            q: state.0,
            qd: state.1,
            qdd: state.2,
        };
        let e = chain.ground_loads(&mut ws, &[j]).unwrap_err();
        assert_eq!(e.field(), field);
        assert!(e.to_string().contains("supported range"), "{e}");
    }
    let ok = JointState {
        q: 1e6,
        qd: 1e6,
        qdd: 1e9,
    };
    assert!(chain.ground_loads(&mut ws, &[ok]).is_ok());
}

/// An assessor that calls every load guaranteed stable: what a checker
/// might say on a NaN load, since a NaN fails every inequality it tests.
struct Credulous;

impl steadfast::motion::InstantAssessor for Credulous {
    fn assess(
        &self,
        _: &steadfast::ContactProblem,
        _: &steadfast::GroundReaction,
    ) -> steadfast::motion::Assessment {
        steadfast::motion::Assessment {
            potential: steadfast::Verdict::Stable { forces: vec![] },
            percentage: Some(100.0),
            guaranteed: Some(true),
            unknown: None,
        }
    }
}

#[test]
fn an_unjudgeable_ground_load_is_unknown_never_stable() {
    use steadfast::motion::{assess_instant, Complete, InstantClass, PotentialOnly};
    use steadfast::GroundReaction;
    let model = scenario("case3-2c1l.toml").build().unwrap();
    let problem = model.problem();
    let at_rest = GroundReaction {
        force: [0.0, 0.0, 5.0],
        moment: [0.1, -0.1, 0.0],
    };
    assert_eq!(
        assess_instant(&Complete::default(), problem, &at_rest).class(),
        InstantClass::Guaranteed
    );
    for bad in [
        // Case 3 at q_f = 1e200: F_R denoised to 0, M_O NaN.
        GroundReaction {
            force: [0.0; 3],
            moment: [f64::NAN, 0.0, 0.0],
        },
        GroundReaction {
            force: [0.0, 0.0, f64::INFINITY],
            moment: [0.0; 3],
        },
        // Finite, but beyond the supported 1e12 N and 1e20 N·m.
        GroundReaction {
            force: [0.0, 0.0, 2e12],
            moment: [0.0; 3],
        },
        GroundReaction {
            force: [0.0, 0.0, 1.0],
            moment: [2e20, 0.0, 0.0],
        },
    ] {
        for assessor in [
            &Credulous as &dyn steadfast::motion::InstantAssessor,
            &Complete::default(),
            &PotentialOnly,
        ] {
            let a = assess_instant(assessor, problem, &bad);
            assert_eq!(a.class(), InstantClass::Unknown, "{bad:?}");
            assert!(
                matches!(&a.potential, steadfast::Verdict::Unknown { reason } if matches!(reason, steadfast::stability::UnknownReason::LoadOutOfRange { .. }) && reason.to_string().contains("supported range")),
                "{a:?}"
            );
            assert_eq!((a.percentage, a.guaranteed), (None, None));
        }
        // The library's assessors refuse it when called directly, too.
        use steadfast::motion::InstantAssessor;
        assert_eq!(
            Complete::default().assess(problem, &bad).class(),
            InstantClass::Unknown
        );
        assert_eq!(
            PotentialOnly.assess(problem, &bad).class(),
            InstantClass::Unknown
        );
    }
}

#[test]
fn a_motion_whose_ground_load_exceeds_the_supported_range_is_unknown_at_every_instant() {
    use steadfast::motion::{AnalysisOptions, InstantClass};
    // Every mass at the 1e12 kg limit: the weight, ~1e13 N, is beyond the
    // supported 1e12 N, so no instant can be judged (the same robot at
    // thesis masses is guaranteed stable after t = 6 s).
    let mut sc = scenario("case3-2c1l.toml");
    for b in sc.robot.passive.bodies.iter_mut() {
        b.mass = 1e12;
    }
    for a in sc.robot.active.iter_mut() {
        for b in a.bodies.iter_mut() {
            b.mass = 1e12;
        }
    }
    let model = sc.build().unwrap();
    for assessor in [
        &Credulous as &dyn steadfast::motion::InstantAssessor,
        &steadfast::motion::Complete::default(),
    ] {
        let run = model
            .analyze(assessor, &AnalysisOptions::default())
            .unwrap();
        assert!(run
            .steps()
            .iter()
            .all(|s| s.class() == InstantClass::Unknown));
        assert!(!run.executable());
    }
}

/// `base` with its one active body system and motion repeated `joints`
/// times, on `n_d` intervals.
fn long_chain(base: &MotionScenario, joints: usize, n_d: usize) -> MotionScenario {
    let mut sc = base.clone();
    sc.robot.active = vec![base.robot.active[0].clone(); joints];
    sc.motion = vec![base.motion[0].clone(); joints];
    sc.discretisation.h = None;
    sc.discretisation.n_d = Some(n_d);
    sc
}

#[test]
fn joints_times_instants_beyond_the_product_limit_are_refused_before_the_analysis() {
    use steadfast::limits::{MAX_INTERVALS, MAX_JOINT_INSTANTS};
    let base = scenario("case2-1c1l.toml");
    // 25 joints at 10⁶ intervals: each factor within its own limit, the
    // product (2.5·10⁷ angles) not.
    let sc = long_chain(&base, 25, MAX_INTERVALS);
    let e = sc.build().expect_err("25 × 10⁶ joint angles");
    assert_eq!(e.field(), "discretisation.n_d × joints");
    let msg = e.to_string();
    assert!(msg.contains("1000001 instants × 25 joints"), "{msg}");
    assert!(msg.contains(&MAX_JOINT_INSTANTS.to_string()), "{msg}");
    // Given as a step, the field is h.
    let mut sc = long_chain(&base, 50, 1);
    sc.discretisation.n_d = None;
    sc.discretisation.h = Some(2e-5);
    assert_eq!(field_of(&sc), "discretisation.h × joints");
    // Real runs stay inside: every thesis case at the finest grid, and
    // 10 000 instants of a chain of 1 000 joints (the body-system limit).
    for case in motion_support::CASES {
        let mut sc = scenario(case);
        sc.discretisation.h = None;
        sc.discretisation.n_d = Some(MAX_INTERVALS);
        sc.build().unwrap_or_else(|e| panic!("{case}: {e}"));
    }
    long_chain(&base, 1000, 9_999).build().unwrap();
}

#[test]
fn a_grid_set_after_building_is_checked_by_the_analysis_too() {
    use steadfast::dynamics::{Discretisation, TimeGrid};
    use steadfast::motion::{AnalysisOptions, PotentialOnly};
    let model = long_chain(&scenario("case2-1c1l.toml"), 25, 4)
        .build()
        .unwrap();
    let fine = model.with_grid(TimeGrid::new(10.0, Discretisation::Intervals(1_000_000)).unwrap());
    let e = fine
        .analyze(&PotentialOnly, &AnalysisOptions::default())
        .expect_err("25 × 10⁶ joint angles");
    assert_eq!(e.field(), "grid × joints");
}

#[test]
fn percentage_settings_that_cannot_run_on_the_contacts_are_errors_before_the_first_instant() {
    use steadfast::motion::{AnalysisOptions, Complete};
    use steadfast::stability::{Method, PercentageOptions};
    // Case 3 stands on four contacts: n_z = 1.
    let model = scenario("case3-2c1l.toml").build().unwrap();
    let analyze = |options: PercentageOptions| {
        model
            .analyze(&Complete { options }, &AnalysisOptions::default())
            .expect_err("refused")
            .field()
            .to_string()
    };
    let two = PercentageOptions {
        independent: Some(vec![3, 4]),
        ..PercentageOptions::default()
    };
    assert_eq!(analyze(two), "independent");
    assert_eq!(
        analyze(PercentageOptions::with_method(Method::Grid { hs: -1.0 })),
        "method.hs"
    );
}

#[test]
fn a_percentage_method_stopped_by_its_limit_on_one_load_leaves_a_typed_unknown() {
    use steadfast::motion::{Complete, InstantAssessor, InstantClass};
    use steadfast::stability::{Method, PercentageOptions};
    use steadfast::GroundReaction;
    let model = scenario("case3-2c1l.toml").build().unwrap();
    let at_rest = GroundReaction {
        force: [0.0, 0.0, 5.0],
        moment: [0.1, -0.1, 0.0],
    };
    // A grid so fine that its points exceed the limit on this load.
    let fine = Complete {
        options: PercentageOptions::with_method(Method::Grid { hs: 1e-12 }),
    };
    let a = fine.assess(model.problem(), &at_rest);
    let why = a.unknown.as_ref().expect("an unknown PS").to_string();
    assert!(why.contains("grid"), "{why}");
    assert_eq!(a.percentage, None);
    // Potential and guaranteed stability were still decided.
    assert_eq!(a.class(), InstantClass::Guaranteed);
    assert_eq!(
        Complete::default()
            .assess(model.problem(), &at_rest)
            .unknown,
        None
    );
}
