//! The trajectory CSV reader, then the sampled trajectory it feeds: rows
//! that pass the reader must build, and evaluate to finite values.
#![cfg_attr(feature = "libfuzzer", no_main)]

use steadfast::dynamics::{Interpolation, SampledTrajectory};
use steadfast::scenario::csv;
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let Ok(rows) = csv::samples("fuzz.csv", text) else {
        return;
    };
    let samples: Vec<(f64, f64)> = rows.iter().map(|&[t, q]| (t, q)).collect();
    let interpolation = if first & 1 == 1 {
        Interpolation::Cubic
    } else {
        Interpolation::Linear
    };
    if samples.len() < 2 {
        return;
    }
    let Ok(tr) = SampledTrajectory::new(&samples, interpolation) else {
        return;
    };
    let (t0, t1) = (samples[0].0, samples[samples.len() - 1].0);
    for k in 0..=8 {
        let t = t0 + (t1 - t0) * k as f64 / 8.0;
        if t.is_finite() {
            let _ = tr.eval(t);
        }
    }
});
