//! Bad motion input: every error names its field; nothing panics.

mod motion_support;

use motion_support::{scenario, text};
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
