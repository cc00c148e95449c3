//! The thesis cases in rapier: Case 2 stays, Case 3 tips, Case 1 holds and
//! turns at the torques the friction cone predicts (docs/simulate.md).

use steadfast::motion::{InstantClass, MotionScenario};
use steadfast::scenario::Scenario;
use steadfast::stability::{guaranteed_stability, potential_stability};
use steadfast_sim::{agreement, simulate_motion, simulate_static, Judgement, Outcome, SimSettings};

fn scenario_path(name: &str) -> String {
    format!(
        "{}/../../scenarios/thesis/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn motion(name: &str) -> MotionScenario {
    toml::from_str(&std::fs::read_to_string(scenario_path(name)).unwrap()).unwrap()
}

fn case1(corners_only: bool, torque: f64) -> Scenario {
    let mut s: Scenario =
        toml::from_str(&std::fs::read_to_string(scenario_path("case1-torque.toml")).unwrap())
            .unwrap();
    if corners_only {
        s.contacts.truncate(4);
    }
    s.loads.as_mut().unwrap().moments = vec![[0.0, 0.0, torque]];
    s
}

#[test]
fn case2_link_raised_on_one_cube_stays_put() {
    let sim = simulate_motion(&motion("case2-1c1l.toml"), &SimSettings::default()).unwrap();
    assert_eq!(sim.outcome, Outcome::Stayed, "{sim:?}");
    assert!(sim.max_tilt_deg < 0.5, "tilt {}", sim.max_tilt_deg);
    // The kinematic joint follows θ(t) (relative to the passive body).
    assert!(
        sim.max_tracking_error_deg < 0.01,
        "tracking {}",
        sim.max_tracking_error_deg
    );
    assert_eq!(sim.samples.len(), 6);
}

#[test]
fn case3_cube_lifted_over_the_edge_tips_early() {
    let mut s = motion("case3-2c1l.toml");
    s.discretisation.h = Some(0.1);
    let sim = simulate_motion(&s, &SimSettings::default()).unwrap();
    assert_eq!(sim.outcome, Outcome::Moved);
    let early = sim.samples.iter().filter(|x| x.t <= 0.5);
    assert!(
        early.clone().any(|x| x.tilt_deg > 2.0),
        "{:?}",
        early.collect::<Vec<_>>()
    );
}

#[test]
fn case1_on_four_corners_holds_at_0_01_and_turns_at_0_02() {
    let settings = SimSettings::default();
    let hold = simulate_static(&case1(true, 0.01), &settings).unwrap();
    assert_eq!(hold.outcome, Outcome::Stayed, "{hold:?}");
    let turn = simulate_static(&case1(true, 0.02), &settings).unwrap();
    assert_eq!(turn.outcome, Outcome::Moved, "{turn:?}");
    assert!(turn.max_rotation_deg > 5.0, "{}", turn.max_rotation_deg);
}

/// With the centre point the load split is statically indeterminate
/// (PS = 38 %): the analysis does not judge, and rapier's split is reported.
#[test]
fn case1_with_five_contacts_is_reported_not_judged() {
    let s = case1(false, 0.01);
    let problem = s.problem_with("cone".parse().unwrap()).unwrap();
    let r = s.reaction(&problem).unwrap();
    assert!(potential_stability(&problem, &r).is_stable());
    assert!(!guaranteed_stability(&problem, &r).unwrap().is_guaranteed());
    let sim = simulate_static(&s, &SimSettings::default()).unwrap();
    let a = agreement(&[(1.0, InstantClass::Partial)], &sim, 0.0);
    assert_eq!(a.instants[0].judgement, Judgement::NotJudged);
    assert!(a.agree);
    eprintln!(
        "Case 1, 5 contacts, tau = 0.01: rapier {} (rotation {} deg)",
        sim.outcome.label(),
        sim.max_rotation_deg
    );
}

#[test]
fn case3_analysis_and_simulation_agree() {
    let mut s = motion("case3-2c1l.toml");
    s.discretisation.h = Some(1.0);
    let sim = simulate_motion(&s, &SimSettings::default()).unwrap();
    let model = s.build().unwrap();
    let an = model
        .analyze(&steadfast::motion::Complete::default(), &Default::default())
        .unwrap();
    let classes: Vec<_> = an.steps().iter().map(|r| (r.t, r.class())).collect();
    let a = agreement(&classes, &sim, 0.5);
    assert!(a.agree, "{a:?}");
    assert!(a
        .instants
        .iter()
        .any(|i| i.judgement == Judgement::Agree && i.class == InstantClass::Unstable));
}

#[test]
fn bad_settings_and_inputs_name_the_field() {
    let s = case1(true, 0.01);
    let bad = SimSettings {
        dt: 0.0,
        ..SimSettings::default()
    };
    assert!(simulate_static(&s, &bad)
        .unwrap_err()
        .to_string()
        .contains("dt"));
    let long = SimSettings {
        duration: 1e9,
        ..SimSettings::default()
    };
    assert!(simulate_static(&s, &long)
        .unwrap_err()
        .to_string()
        .contains("duration"));
    let mut weightless = s.clone();
    weightless.loads.as_mut().unwrap().weight = Some(0.0);
    assert!(simulate_static(&weightless, &SimSettings::default())
        .unwrap_err()
        .to_string()
        .contains("loads.mass"));
    let mut wall = s.clone();
    wall.contacts[1].normal = [1.0, 0.0, 0.0];
    assert!(simulate_static(&wall, &SimSettings::default())
        .unwrap_err()
        .to_string()
        .contains("contacts[1].normal"));
    let mut reaction_only = s;
    reaction_only.loads = None;
    reaction_only.reaction = Some(steadfast::scenario::ReactionSpec {
        force: [0.0, 0.0, 1.0],
        moment: [0.0; 3],
    });
    assert!(simulate_static(&reaction_only, &SimSettings::default())
        .unwrap_err()
        .to_string()
        .contains("loads"));
}

/// The smallest τ (N·m) at which rapier turns the cube, by bisection.
fn turning_torque(corners_only: bool) -> f64 {
    let (mut lo, mut hi) = (0.0, 0.02);
    for _ in 0..10 {
        let mid = 0.5 * (lo + hi);
        match simulate_static(&case1(corners_only, mid), &SimSettings::default())
            .unwrap()
            .outcome
        {
            Outcome::Moved => hi = mid,
            Outcome::Stayed => lo = mid,
        }
    }
    0.5 * (lo + hi)
}

/// Four corners share W and turn at the cone value μ·W·d/√2 = 0.0127 N·m;
/// with the centre point rapier loads the centre, and the cube turns at
/// about half of it (docs/simulate.md).
#[test]
fn case1_turning_torques_show_rapiers_load_split() {
    let four = turning_torque(true);
    let five = turning_torque(false);
    eprintln!("Case 1 turning torque: 4 corners {four} N·m, 5 contacts {five} N·m");
    assert!((four - 0.0127).abs() < 0.0008, "{four}");
    assert!(five > 0.004 && five < 0.009, "{five}");
}

/// Weightless Case 2 with the link swung up in 0.3 s: the analysis' ground
/// loads are then the link's inertial reaction alone, and it must move the
/// passive body through the kinematic joint (docs/simulate.md, "How much
/// of the reaction the kinematic drive passes on").
#[test]
fn weightless_fast_swing_reaction_reaches_the_passive_body() {
    use steadfast::dynamics::TrajectorySpec;
    let mut s = motion("case2-1c1l.toml");
    s.robot.gravity = 0.0;
    s.motion[0] = TrajectorySpec::Quintic {
        q0: 0.0,
        qf: -std::f64::consts::FRAC_PI_2,
        t_f: 0.3,
    };
    s.discretisation.h = Some(0.05);
    s.discretisation.t_f = Some(0.3);
    let model = s.build().unwrap();
    let mut ws = model.workspace();
    let m = model.ground_reaction(&mut ws, 0.05).unwrap();
    let sim = simulate_motion(&s, &SimSettings::default()).unwrap();
    eprintln!(
        "weightless swing: analysis M_O(0.05) = {:?}; rapier tilt {} deg, rotation {} deg, displacement {} m",
        m.moment, sim.max_tilt_deg, sim.max_rotation_deg, sim.max_displacement_m
    );
    assert!(m.moment.iter().any(|c| c.abs() > 0.01), "{m:?}");
    assert_eq!(sim.outcome, Outcome::Moved);
    assert!(sim.max_tilt_deg > 0.5, "{}", sim.max_tilt_deg);
}

#[test]
fn progress_reports_every_step_up_to_the_total() {
    // 1 s at dt = 1/480: 480 steps, reported in order and once at the end.
    let mut seen = Vec::new();
    let sim = steadfast_sim::simulate_static_with_progress(
        &case1(true, 0.0),
        &SimSettings::default(),
        &mut |done, total| seen.push((done, total)),
    )
    .unwrap();
    assert_eq!(sim.outcome, Outcome::Stayed);
    assert_eq!(seen.last(), Some(&(480, 480)), "{seen:?}");
    assert!(seen.windows(2).all(|w| w[0].0 < w[1].0), "{seen:?}");
    assert!(seen.len() >= 2, "{seen:?}");
}

#[test]
fn step_limits_and_the_time_step_range_are_checked_before_the_run() {
    use steadfast_sim::{DT_MAX, DT_MIN, MAX_STEPS, MAX_STEP_WORK};
    let s = case1(true, 0.0);
    let with = |duration: f64, dt: f64| SimSettings {
        duration,
        dt,
        ..SimSettings::default()
    };
    let err = |st: SimSettings| simulate_static(&s, &st).unwrap_err();
    // dt below the run, and within its range.
    assert_eq!(err(with(1.0, 1e9)).field(), "dt");
    assert_eq!(err(with(0.01, 0.01)).field(), "dt");
    assert_eq!(err(with(1.0, DT_MIN / 2.0)).field(), "dt");
    assert_eq!(err(with(1.0, DT_MAX * 1.5)).field(), "dt");
    // More steps than the cap.
    let e = err(with(2.0 * MAX_STEPS * 1e-5, 1e-5));
    assert_eq!(e.field(), "duration");
    assert!(e.to_string().contains("about a minute"), "{e}");
    // Within the step cap, beyond the work cap: the 1 024-contact grid
    // (1 025 bodies and balls) for 10⁴ steps.
    let grid: Scenario = toml::from_str(
        &std::fs::read_to_string(format!(
            "{}/../../scenarios/large/grid-1024.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap(),
    )
    .unwrap();
    const { assert!(1e4 < MAX_STEPS && 1e4 * 1025.0 > MAX_STEP_WORK) };
    let e = simulate_static(&grid, &with(10.0, 1e-3)).unwrap_err();
    assert_eq!(e.field(), "duration");
    assert!(
        e.to_string().contains("1025 bodies and contact points"),
        "{e}"
    );
    // A thesis-sized run well inside both.
    simulate_static(&grid, &with(0.01, 1e-3)).unwrap();
}
