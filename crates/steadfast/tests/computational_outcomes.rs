//! Computational outcomes are results, not errors (error.rs): a rejection
//! sampler that runs out of draws leaves PS unknown in the static report,
//! with its reason, even when the method was asked for explicitly.

use steadfast::analysis::{analyze_static, StaticOptions};
use steadfast::bench_instance::standard;
use steadfast::stability::{Method, PercentageOptions, Sampling};
use steadfast::{FrictionModel, GroundReaction};

#[test]
fn rejection_out_of_draws_is_an_unknown_ps_in_the_static_report() {
    // n_c = 64: V_N fills far too little of its bounding box for rejection.
    let p = standard(64, FrictionModel::pyramid(4).unwrap()).unwrap();
    let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.02]).unwrap();
    let options = StaticOptions {
        percentage: PercentageOptions {
            sampling: Sampling::Rejection,
            ..PercentageOptions::with_method(Method::MonteCarlo {
                samples: 2_000,
                seed: 5,
            })
        },
        bounds: false,
    };
    let report = analyze_static(&p, &r, &options).unwrap();
    let ps = report.percentage.percentage().expect("PS applies");
    match &ps.unknown {
        Some(reason) => assert!(reason.to_string().contains("ran out of"), "{reason}"),
        None => panic!("expected an unknown PS, got {ps:?}"),
    }
    assert_eq!(ps.value, None);
    // The guaranteed test, exact, still ran.
    assert!(report.percentage.guaranteed().is_some());
}
