//! Percentage and guaranteed stability timings.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::{GroundReaction, Loads};
use steadfast::stability::{guaranteed_stability, percentage_stability, Method, PercentageOptions};

// The tests' thesis fixtures (Case 1), shared rather than copied.
#[path = "../tests/common/mod.rs"]
mod common;

use common::{case1, D};

/// An n×n grid of contacts under a cube of side D with a small torque.
fn grid_body(n: usize, torque: f64) -> (ContactProblem, GroundReaction) {
    let mut pts = Vec::new();
    for i in 0..n {
        for j in 0..n {
            // A slight jitter keeps triples off common lines.
            let jit = 1e-3 * ((i * 7 + j * 13) % 5) as f64;
            pts.push([
                D * i as f64 / (n - 1) as f64 + jit * D,
                D * j as f64 / (n - 1) as f64,
                0.0,
            ]);
        }
    }
    let set = ContactSet::on_ground(&pts, 0.5).unwrap();
    let mut loads = Loads::weight(1.0 / 9.81, [D / 2.0, D / 2.0, D / 2.0]);
    loads.gravity = [0.0, 0.0, -9.81];
    loads.moments.push([0.0, 0.0, torque]);
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    let r = loads.ground_reaction(p.origin()).unwrap();
    (p, r)
}

fn bench(c: &mut Criterion) {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let exact = PercentageOptions::with_method(Method::Exact);
    c.bench_function("exact PS, Case 1, pyramid:4", |b| {
        b.iter(|| percentage_stability(black_box(&p), black_box(&r), &exact).unwrap())
    });
    let p12 = p.with_model(FrictionModel::pyramid(12).unwrap());
    c.bench_function("exact PS, Case 1, pyramid:12", |b| {
        b.iter(|| percentage_stability(black_box(&p12), black_box(&r), &exact).unwrap())
    });
    let (p, r) = grid_body(8, 1e-6);
    let g = guaranteed_stability(&p, &r).unwrap();
    assert!(
        g.is_guaranteed(),
        "the benchmark instance must check every vertex"
    );
    eprintln!("n_c = 64: {} vertices checked", g.vertices_checked());
    c.bench_function("guaranteed, n_c = 64, pyramid:4 (all vertices)", |b| {
        b.iter(|| guaranteed_stability(black_box(&p), black_box(&r)).unwrap())
    });
    let (p, r) = grid_body(3, 0.004);
    let p8 = ContactProblem::new(
        ContactSet::on_ground(
            &p.contacts()
                .frames()
                .iter()
                .take(8)
                .map(|f| f.position)
                .collect::<Vec<_>>(),
            0.5,
        )
        .unwrap(),
        FrictionModel::pyramid(4).unwrap(),
    );
    let mc = PercentageOptions::with_method(Method::MonteCarlo {
        samples: 1_000_000,
        seed: 1,
    });
    let ps = percentage_stability(&p8, &r, &mc).unwrap();
    eprintln!(
        "n_c = 8 Monte Carlo: PS = {:?} {:?}, draws {}",
        ps.value,
        ps.interval,
        ps.samples().unwrap().draws
    );
    let mut group = c.benchmark_group("monte carlo");
    group.sample_size(10);
    group.bench_function("10^6 samples, n_c = 8, pyramid:4", |b| {
        b.iter(|| percentage_stability(black_box(&p8), black_box(&r), &mc).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
