//! `analyze`: a parsed motion scenario built and analyzed instant by
//! instant (potential stability; the complete assessor on short grids), on
//! inputs bounded to fit the time limit.
#![cfg_attr(feature = "libfuzzer", no_main)]

use steadfast::motion::{AnalysisOptions, Complete, PotentialOnly};
use steadfast::scenario::Document;
use steadfast::stability::{Method, PercentageOptions};
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;
use steadfast_fuzz::{input, split, MAX_FACES, MAX_INSTANTS};

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Some((name, text)) = split(data) else {
        return;
    };
    let Ok(Document::Motion(sc)) = input::document(name, text) else {
        return;
    };
    if sc.friction.faces().is_some_and(|n| n > MAX_FACES) {
        return;
    }
    match sc.grid() {
        Ok(g) if g.len() <= MAX_INSTANTS => {}
        _ => return,
    }
    let Ok(model) = sc.build() else {
        return;
    };
    if model.problem().contacts().len() > 16 {
        return;
    }
    let options = AnalysisOptions::default();
    if model.grid().len() <= 8 {
        let complete = Complete {
            options: PercentageOptions {
                method: Method::MonteCarlo {
                    samples: 500,
                    seed: 1,
                },
                ..PercentageOptions::default()
            },
        };
        let _ = model.analyze(&complete, &options);
    } else {
        let _ = model.analyze(&PotentialOnly, &options);
    }
});
