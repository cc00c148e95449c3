//! The limits of `steadfast::limits`, each checked where the input is
//! validated and reported as an error naming the field.

use steadfast::dynamics::{Discretisation, Interpolation, SampledTrajectory, TimeGrid};
use steadfast::limits::{
    MAX_CONTACTS, MAX_FACES, MAX_INTERVALS, MAX_SAMPLES, MAX_TRAJECTORY_SAMPLES,
};
use steadfast::stability::{percentage_stability, Method, PercentageOptions};
use steadfast::{ContactProblem, ContactSet, FrictionModel, GroundReaction};

#[test]
fn pyramids_up_to_the_face_limit_parse_and_beyond_it_do_not() {
    assert!(format!("pyramid:{MAX_FACES}")
        .parse::<FrictionModel>()
        .is_ok());
    for s in [
        format!("pyramid:{}", MAX_FACES + 2),
        "outer:4000".into(),
        "pyramid:1000000000".into(),
        "pyramid:99999999999999999999999".into(),
    ] {
        let e = s.parse::<FrictionModel>().unwrap_err();
        assert_eq!(e.field(), "friction");
        assert!(e.to_string().contains("at most 256"), "{e}");
    }
    assert!(FrictionModel::pyramid(4000).is_err());
}

#[test]
fn a_time_grid_beyond_the_interval_limit_is_refused() {
    assert!(TimeGrid::new(1.0, Discretisation::Intervals(MAX_INTERVALS)).is_ok());
    let e = TimeGrid::new(1.0, Discretisation::Intervals(100_000_000_000)).unwrap_err();
    assert_eq!(e.field(), "N_d");
    let e = TimeGrid::new(1.44, Discretisation::Step(1e-7)).unwrap_err();
    assert_eq!(e.field(), "h");
}

#[test]
fn a_contact_set_beyond_the_contact_limit_is_refused() {
    let points: Vec<[f64; 3]> = (0..=MAX_CONTACTS)
        .map(|k| [(k % 317) as f64, (k / 317) as f64, 0.0])
        .collect();
    let e = ContactSet::on_ground(&points, 0.5).unwrap_err();
    assert_eq!(e.field(), "contacts");
    assert!(e.to_string().contains("at most 100000"), "{e}");
    // 10 000 contacts must still work.
    const { assert!(MAX_CONTACTS >= 10_000) };
}

#[test]
fn a_sampled_trajectory_beyond_the_sample_limit_is_refused() {
    let samples: Vec<(f64, f64)> = (0..=MAX_TRAJECTORY_SAMPLES)
        .map(|k| (k as f64, 0.0))
        .collect();
    let e = SampledTrajectory::new(&samples, Interpolation::Linear).unwrap_err();
    assert_eq!(e.field(), "samples");
}

#[test]
fn monte_carlo_beyond_the_sample_limit_is_refused() {
    let d = 0.06;
    let set = ContactSet::on_ground(
        &[
            [0., 0., 0.],
            [0., d, 0.],
            [d, d, 0.],
            [d, 0., 0.],
            [d / 2., d / 2., 0.],
        ],
        0.3,
    )
    .unwrap();
    let problem = ContactProblem::new(set, FrictionModel::Pyramid { faces: 4 });
    let load = GroundReaction::new([0., 0., 1.], [0.03, -0.03, -0.01]).unwrap();
    let options = PercentageOptions {
        method: Method::MonteCarlo {
            samples: MAX_SAMPLES + 1,
            seed: 0,
        },
        ..PercentageOptions::default()
    };
    let e = percentage_stability(&problem, &load, &options).unwrap_err();
    assert_eq!(e.field(), "method.samples");
    // A wrong choice of independent contacts is an error whatever the method.
    let options = PercentageOptions {
        method: Method::MonteCarlo {
            samples: 1000,
            seed: 0,
        },
        independent: Some(vec![1, 1]),
        ..PercentageOptions::default()
    };
    let e = percentage_stability(&problem, &load, &options).unwrap_err();
    assert_eq!(e.field(), "independent");
}
