//! Monte Carlo by hit-and-run, the sampler for large n_z: it converges to
//! the exact PS, its batch-means interval covers it, it is reproducible,
//! and it answers where rejection sampling gives up.

use crate::common::case1;
use steadfast::bench_instance::standard;
use steadfast::contact::FrictionModel;
use steadfast::stability::{
    percentage_stability, Method, PercentageOptions, SamplerKind, Sampling,
};
use steadfast::GroundReaction;

fn monte_carlo(samples: u64, seed: u64, sampling: Sampling) -> PercentageOptions {
    PercentageOptions {
        sampling,
        ..PercentageOptions::with_method(Method::MonteCarlo { samples, seed })
    }
}

#[test]
fn hit_and_run_converges_to_the_exact_value_of_case1() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let exact = 3100.0 / 81.0;
    let a = percentage_stability(&p, &r, &monte_carlo(100_000, 3, Sampling::HitAndRun)).unwrap();
    let [lo, hi] = a.interval.unwrap();
    let v = a.value.unwrap();
    assert_eq!(a.samples().unwrap().sampler, SamplerKind::HitAndRun);
    assert!(lo <= exact && exact <= hi, "{exact} not in [{lo}, {hi}]");
    assert!((v - exact).abs() < 1.0, "{v}");
    let b = percentage_stability(&p, &r, &monte_carlo(100_000, 3, Sampling::HitAndRun)).unwrap();
    assert_eq!(a, b, "the same seed gives the same result");
}

#[test]
fn hit_and_run_agrees_with_rejection_at_n_z_5() {
    // A twist on the standard 8-contact instance: PS well inside (0, 100).
    let p = standard(8, FrictionModel::pyramid(4).unwrap()).unwrap();
    let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.05]).unwrap();
    let rej = percentage_stability(&p, &r, &monte_carlo(100_000, 1, Sampling::Rejection)).unwrap();
    let har = percentage_stability(&p, &r, &monte_carlo(100_000, 1, Sampling::HitAndRun)).unwrap();
    let (a, b) = (rej.interval.unwrap(), har.interval.unwrap());
    assert!(
        a[0] <= b[1] && b[0] <= a[1],
        "rejection {a:?} vs hit-and-run {b:?}"
    );
    let (x, y) = (rej.value.unwrap(), har.value.unwrap());
    assert!(x > 5.0 && x < 95.0, "{x}");
    assert!((x - y).abs() < 3.0, "{x} vs {y}");
}

#[test]
fn auto_sampling_answers_at_n_z_61_where_rejection_gives_up() {
    let p = standard(64, FrictionModel::pyramid(4).unwrap()).unwrap();
    let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.02]).unwrap();
    let auto = percentage_stability(&p, &r, &monte_carlo(2_000, 5, Sampling::Auto)).unwrap();
    assert_eq!(auto.samples().unwrap().sampler, SamplerKind::HitAndRun);
    let [lo, hi] = auto.interval.unwrap();
    assert!(lo <= auto.value.unwrap() && auto.value.unwrap() <= hi);
    // Running out of draws is a computational outcome, not bad input
    // (error.rs): PS comes back unknown, with the reason.
    let rej = percentage_stability(&p, &r, &monte_carlo(2_000, 5, Sampling::Rejection)).unwrap();
    assert!(rej.value.is_none() && rej.interval.is_none());
    let why = rej.unknown.unwrap();
    assert!(
        matches!(
            why,
            steadfast::stability::UnknownReason::RejectionBudget { .. }
        ),
        "{why}"
    );
    assert!(why.to_string().contains("ran out of"), "{why}");
}

#[test]
fn parallel_chains_give_the_same_result_on_one_and_two_threads() {
    // Twists with PS strictly between 0 and 100, so that every chain's
    // counts matter: 8 chains at n_z = 5, 2 at n_z = 61 (fewer samples).
    // The many-contact set-up is checked likewise in the library's unit
    // tests.
    let cases = [(8, 0.05, 50_000, 8), (64, 0.03, 2_000, 2)];
    for (n, twist, samples, chains) in cases {
        let p = standard(n, FrictionModel::pyramid(4).unwrap()).unwrap();
        let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, twist]).unwrap();
        let options = monte_carlo(samples, 9, Sampling::HitAndRun);
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| percentage_stability(&p, &r, &options).unwrap())
        };
        let one = on(1);
        assert_eq!(one.samples().unwrap().chains, chains);
        let v = one.value.unwrap();
        assert!(v > 1.0 && v < 99.0, "n_c = {n}: PS {v}");
        assert_eq!(one, on(2), "n_c = {n}");
    }
}
