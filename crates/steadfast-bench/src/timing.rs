//! The one timing harness (`bench` and `plot timing`): medians of repeated
//! samples, and durations printed for people.

use std::time::Instant;

/// Median time per call of `f`, µs, over `samples` samples: the one timing
/// harness (`bench` and `plot timing`).
pub fn median_us(samples: usize, sample_us: f64, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    f();
    let once = t.elapsed().as_secs_f64() * 1e6;
    let reps = ((sample_us / once.max(1e-3)) as usize).clamp(1, 1_000_000);
    let mut times: Vec<f64> = (0..samples.max(1))
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / reps as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// A duration given in µs, for people: 4 significant digits in µs, ms or
/// s (JSON keeps the raw µs).
pub fn duration(us: f64) -> String {
    let (v, unit) = if us < 1e3 {
        (us, "µs")
    } else if us < 1e6 {
        (us / 1e3, "ms")
    } else {
        (us / 1e6, "s")
    };
    let decimals = match v {
        v if v < 10.0 => 3,
        v if v < 100.0 => 2,
        v if v < 1000.0 => 1,
        _ => 0,
    };
    format!("{v:.decimals$} {unit}")
}
