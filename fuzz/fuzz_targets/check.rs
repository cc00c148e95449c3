//! `check`: a parsed static scenario through every verdict the command
//! reports (potential with its evidence, margin, μ_min, guaranteed and
//! percentage stability), on inputs bounded to fit the time limit.
#![cfg_attr(feature = "libfuzzer", no_main)]

use steadfast::scenario::Document;
use steadfast::stability::{
    guaranteed_stability, mu_min, percentage_stability, potential_stability, robustness_margin,
    Method, PercentageOptions,
};
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;
use steadfast_fuzz::{input, split, MAX_CONTACTS, MAX_FACES};

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Some((name, text)) = split(data) else {
        return;
    };
    let Ok(Document::Static(sc)) = input::document(name, text) else {
        return;
    };
    if sc.contacts.len() > MAX_CONTACTS || sc.friction.faces().is_some_and(|n| n > MAX_FACES) {
        return;
    }
    let Ok(problem) = sc.problem() else {
        return;
    };
    let Ok(reaction) = sc.reaction(&problem) else {
        return;
    };
    let verdict = potential_stability(&problem, &reaction);
    let _ = robustness_margin(&problem, &reaction, &verdict);
    let _ = mu_min(&problem, &reaction);
    let contacts = problem.contacts();
    if contacts.is_planar_ground() && contacts.len() >= 4 {
        let _ = guaranteed_stability(&problem, &reaction);
        let options = PercentageOptions {
            method: if contacts.len() <= 6 {
                Method::Auto
            } else {
                Method::MonteCarlo {
                    samples: 2_000,
                    seed: 1,
                }
            },
            ..PercentageOptions::default()
        };
        let _ = percentage_stability(&problem, &reaction, &options);
    }
});
