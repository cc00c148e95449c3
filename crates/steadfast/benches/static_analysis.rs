//! Criterion benchmarks of the full static analysis (`analyze_static`:
//! potential stability, robustness margin, μ_min, percentage stability and
//! guaranteed stability) and of each of its components, at n_c = 4 (the
//! standard 4-contact square), 5 (thesis Case 1) and 8 (a 2×4 grid under a
//! moderate load), pyramid:4 and cone. `potential` is the fast path the
//! analysis uses, `potential-general` clarabel alone.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use steadfast::analysis::{analyze_static, PotentialReport, StaticOptions};
use steadfast::bench_instance::static_instances;
use steadfast::stability::{
    guaranteed_stability, mu_min, percentage_stability, potential_stability, robustness_margin,
    PercentageOptions,
};

fn components(c: &mut Criterion) {
    for inst in static_instances().expect("the static instances build") {
        let (p, r) = (&inst.problem, &inst.reaction);
        let mut g = c.benchmark_group(format!("static/{}", inst.name));
        g.sample_size(20);
        let opts = StaticOptions::default();
        g.bench_function(BenchmarkId::from_parameter("full"), |b| {
            b.iter(|| analyze_static(black_box(p), black_box(r), &opts))
        });
        g.bench_function(BenchmarkId::from_parameter("potential"), |b| {
            b.iter(|| PotentialReport::new(black_box(p), black_box(r)))
        });
        g.bench_function(BenchmarkId::from_parameter("potential-general"), |b| {
            b.iter(|| potential_stability(black_box(p), black_box(r)))
        });
        let verdict = potential_stability(p, r);
        g.bench_function(BenchmarkId::from_parameter("margin"), |b| {
            b.iter(|| robustness_margin(black_box(p), black_box(r), &verdict))
        });
        g.bench_function(BenchmarkId::from_parameter("mu_min"), |b| {
            b.iter(|| mu_min(black_box(p), black_box(r)))
        });
        let popts = PercentageOptions::default();
        g.bench_function(BenchmarkId::from_parameter("percentage"), |b| {
            b.iter(|| percentage_stability(black_box(p), black_box(r), &popts))
        });
        g.bench_function(BenchmarkId::from_parameter("guaranteed"), |b| {
            b.iter(|| guaranteed_stability(black_box(p), black_box(r)))
        });
        g.finish();
    }
}

criterion_group!(benches, components);
criterion_main!(benches);
