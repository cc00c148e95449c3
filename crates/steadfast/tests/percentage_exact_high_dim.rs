//! Exact PS for 4 ≤ n_z ≤ 7 (vertex enumeration and triangulation of
//! S ∩ V_N) against Monte Carlo on random instances, against the clipping
//! method through n_z = 3 and on the limits of its reach.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::bench_instance::standard;
use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::GroundReaction;
use steadfast::stability::percentage::Measure;
use steadfast::stability::{
    percentage_stability, percentage_stability_with_progress, Method, PercentageMethod,
    PercentageOptions, Sampling,
};

/// n_c contacts in a 0.1 m disc, μ in [0.3, 0.6], a load of weight 1 N
/// pressing near the centre with a tangential push and a twist of the order
/// friction can resist, so that PS falls strictly between 0 and 100 often.
fn instance(rng: &mut StdRng, nc: usize, model: FrictionModel) -> (ContactProblem, GroundReaction) {
    let pts: Vec<[f64; 3]> = (0..nc)
        .map(|_| {
            let (r, a) = (
                0.05 * rng.random::<f64>().sqrt(),
                rng.random::<f64>() * std::f64::consts::TAU,
            );
            [r * a.cos(), r * a.sin(), 0.0]
        })
        .collect();
    let mu = rng.random_range(0.3..0.6);
    let set = ContactSet::on_ground(&pts, mu).unwrap();
    let (t, a) = (
        mu * rng.random_range(0.1..0.7),
        rng.random::<f64>() * std::f64::consts::TAU,
    );
    let f = [t * a.cos(), t * a.sin(), 1.0];
    let m = [
        rng.random_range(-0.005..0.005),
        rng.random_range(-0.005..0.005),
        mu * 0.01 * rng.random_range(-1.0..1.0),
    ];
    (
        ContactProblem::new(set, model),
        GroundReaction::new(f, m).unwrap(),
    )
}

fn exact(p: &ContactProblem, r: &GroundReaction) -> steadfast::stability::Percentage {
    percentage_stability(p, r, &PercentageOptions::with_method(Method::Exact)).unwrap()
}

#[test]
fn exact_volume_lies_in_the_monte_carlo_interval_for_n_z_4_to_7() {
    // Random instances until 24 have 0.5 < PS < 99.5 (the others, 0 or 100
    // mostly, are compared too, one in four).
    let mut rng = StdRng::seed_from_u64(11);
    let (mut compared, mut inside, mut nontrivial) = (0, 0, 0);
    for case in 0..2000 {
        if nontrivial == 24 {
            break;
        }
        let nc = 7 + case % 4;
        let model = [
            FrictionModel::pyramid(4).unwrap(),
            FrictionModel::pyramid(6).unwrap(),
            FrictionModel::Outer { faces: 4 },
        ][case % 3];
        let (p, r) = instance(&mut rng, nc, model);
        let e = exact(&p, &r);
        assert_eq!(e.method(), PercentageMethod::Exact);
        assert_eq!(e.dimension, nc - 3);
        // A V_N of zero volume (the centre of pressure on the contacts'
        // hull) has its own tests; Monte Carlo cannot sample it.
        if e.measure != Measure::Full {
            continue;
        }
        let want = e.value.unwrap();
        assert_eq!(e.interval, Some([want, want]));
        let interesting = want > 0.5 && want < 99.5;
        if !interesting && case % 4 != 0 {
            continue;
        }
        let mc = percentage_stability(
            &p,
            &r,
            &PercentageOptions {
                sampling: Sampling::Rejection,
                ..PercentageOptions::with_method(Method::MonteCarlo {
                    samples: 40_000,
                    seed: case as u64,
                })
            },
        );
        // Rejection may run out of draws on a thin V_N (an unknown PS):
        // nothing to compare.
        let mc = mc.unwrap();
        let Some([lo, hi]) = mc.interval else {
            continue;
        };
        nontrivial += usize::from(interesting);
        compared += 1;
        // A 95 % interval misses 1 case in 20: widen it by its own width
        // (≈ 4 σ) so the fixed seeds cannot fail by chance, while a wrong
        // volume (off by more than a few PS points) still would.
        let w = hi - lo;
        assert!(
            lo - w <= want && want <= hi + w,
            "case {case} n_c = {nc} {model}: exact {want} vs MC {} [{lo}, {hi}]",
            mc.value.unwrap()
        );
        inside += usize::from(lo <= want && want <= hi);
    }
    assert_eq!(nontrivial, 24, "too few instances with 0.5 < PS < 99.5");
    assert!(
        inside * 10 >= compared * 8,
        "only {inside} of {compared} within the 95 % interval"
    );
}

#[test]
fn exact_ps_in_five_dimensions_does_not_depend_on_the_chart() {
    // Eq. (4.24): any three solved contacts (not collinear) give the same
    // ratio, although V_N and S look different in each chart.
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..20 {
        let (p, r) = instance(&mut rng, 8, FrictionModel::pyramid(4).unwrap());
        let want = exact(&p, &r).value.unwrap();
        for independent in [
            vec![1, 2, 3, 4, 5],
            vec![4, 5, 6, 7, 8],
            vec![1, 3, 5, 7, 8],
        ] {
            let o = PercentageOptions {
                independent: Some(independent),
                ..PercentageOptions::with_method(Method::Exact)
            };
            let Ok(ps) = percentage_stability(&p, &r, &o) else {
                continue;
            };
            let v = ps.value.unwrap();
            assert!((v - want).abs() < 1e-6, "{v} vs {want}");
        }
    }
}

#[test]
fn auto_is_exact_for_pyramids_up_to_n_z_7_and_samples_beyond() {
    let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.05]).unwrap();
    for (nc, want) in [(8, PercentageMethod::Exact), (10, PercentageMethod::Exact)] {
        let p = standard(nc, FrictionModel::pyramid(4).unwrap()).unwrap();
        let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
        assert_eq!(ps.method(), want, "n_c = {nc}");
    }
    let p = standard(11, FrictionModel::pyramid(4).unwrap()).unwrap();
    let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    assert_eq!(ps.method(), PercentageMethod::MonteCarlo);
    let err = percentage_stability(&p, &r, &PercentageOptions::with_method(Method::Exact));
    assert!(err.unwrap_err().to_string().contains("n_z ≤ 7"));
}

#[test]
fn cone_bracket_for_n_z_4_contains_the_monte_carlo_estimate() {
    let mut rng = StdRng::seed_from_u64(3);
    let (p, r) = instance(&mut rng, 7, FrictionModel::Cone);
    let e = exact(&p, &r);
    assert_eq!(e.method(), PercentageMethod::ExactBracket);
    let [lo, hi] = e.interval.unwrap();
    assert!(lo <= hi && hi - lo < 5.0, "[{lo}, {hi}]");
    let mc = percentage_stability(
        &p,
        &r,
        &PercentageOptions::with_method(Method::MonteCarlo {
            samples: 20_000,
            seed: 1,
        }),
    )
    .unwrap();
    let [mlo, mhi] = mc.interval.unwrap();
    assert!(
        mlo <= hi + 1.0 && lo - 1.0 <= mhi,
        "[{lo}, {hi}] vs [{mlo}, {mhi}]"
    );
}

#[test]
fn monte_carlo_reports_progress_up_to_the_total() {
    let p = standard(8, FrictionModel::pyramid(4).unwrap()).unwrap();
    let r = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.05]).unwrap();
    let o = PercentageOptions::with_method(Method::MonteCarlo {
        samples: 10_000,
        seed: 2,
    });
    let mut seen = Vec::new();
    let a = percentage_stability_with_progress(&p, &r, &o, &mut |q| seen.push(q)).unwrap();
    assert_eq!(a, percentage_stability(&p, &r, &o).unwrap());
    assert!(seen.len() >= 3, "{seen:?}");
    assert!(seen.windows(2).all(|w| w[0].done <= w[1].done));
    let last = seen.last().unwrap();
    assert_eq!((last.done, last.total), (10_000, 10_000));
}
