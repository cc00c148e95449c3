//! Criterion benchmarks of the potential-stability check on the standard
//! instance (`steadfast::bench_instance`), the same configurations as
//! `steadfast bench`: one-shot edge simplex, repeated face-matrix queries
//! (and their set-up), the general solver for reference, and check_many.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{check_many, EdgeSimplex, RepeatedChecker};
use steadfast::loads::GroundReaction;
use steadfast::potential_stability;

const CONTACTS: [usize; 4] = [4, 64, 256, 1024];

fn one_shot(c: &mut Criterion) {
    let load = standard_load();
    for model in [FrictionModel::Pyramid { faces: 4 }, FrictionModel::Cone] {
        let mut g = c.benchmark_group(format!("one-shot/{model}"));
        for n in CONTACTS {
            let p = standard(n, model).unwrap();
            let mut lp = EdgeSimplex::new();
            g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
                b.iter(|| lp.check(black_box(p), black_box(&load)))
            });
        }
        g.finish();
    }
}

fn repeated(c: &mut Criterion) {
    let load = standard_load();
    let model = FrictionModel::Pyramid { faces: 4 };
    let mut g = c.benchmark_group("repeated/pyramid:4");
    for n in CONTACTS {
        let p = standard(n, model).unwrap();
        g.bench_with_input(BenchmarkId::new("setup", n), &p, |b, p| {
            b.iter(|| RepeatedChecker::new(black_box(p)))
        });
        let mut rc = RepeatedChecker::new(&p);
        g.bench_with_input(BenchmarkId::new("query", n), &p, |b, _| {
            b.iter(|| rc.query(black_box(&load)))
        });
    }
    g.finish();
}

fn general(c: &mut Criterion) {
    let load = standard_load();
    let mut g = c.benchmark_group("general/clarabel");
    g.sample_size(10);
    for model in [FrictionModel::Pyramid { faces: 4 }, FrictionModel::Cone] {
        for n in [4, 64] {
            let p = standard(n, model).unwrap();
            g.bench_with_input(BenchmarkId::new(model.to_string(), n), &p, |b, p| {
                b.iter(|| potential_stability(black_box(p), black_box(&load)))
            });
        }
    }
    g.finish();
}

/// Loads spread around the standard load, some of them unstable.
fn sweep(count: usize) -> Vec<GroundReaction> {
    let base = standard_load();
    (0..count)
        .map(|k| {
            let t = k as f64 / count as f64 * std::f64::consts::TAU;
            GroundReaction {
                force: [
                    base.force[0] + 0.6 * t.cos(),
                    base.force[1] + 0.6 * t.sin(),
                    5.0,
                ],
                moment: [
                    0.02 * (3.0 * t).sin(),
                    0.02 * (2.0 * t).cos(),
                    0.05 * t.cos(),
                ],
            }
        })
        .collect()
}

fn batch(c: &mut Criterion) {
    let loads = sweep(10_000);
    let mut g = c.benchmark_group("check_many/pyramid:4");
    g.sample_size(10);
    g.throughput(Throughput::Elements(loads.len() as u64));
    for n in [4, 64] {
        let p = standard(n, FrictionModel::Pyramid { faces: 4 }).unwrap();
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| check_many(black_box(p), black_box(&loads)))
        });
    }
    g.finish();
}

criterion_group!(benches, one_shot, repeated, general, batch);
criterion_main!(benches);
