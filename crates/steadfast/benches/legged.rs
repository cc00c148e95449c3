//! The quadruped's first static-gait step (scenarios/legged/, a floating
//! base, 12 leg joints from a CSV file, a stance on four feet) at h = 1 ms
//! (1 501 instants): the whole motion analysis with potential stability,
//! the stance check included, and the Newton–Euler loads alone.

use criterion::{criterion_group, criterion_main, Criterion};
use steadfast::motion::{AnalysisOptions, PotentialOnly};
use steadfast::scenario::{Document, NamedText};
use steadfast::text::Format;

fn quadruped_step_h_1ms(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/legged/");
    let read = |name: &str| std::fs::read_to_string(format!("{dir}{name}")).unwrap();
    let mut files = |name: &str| {
        Ok(NamedText {
            shown: name.to_string(),
            text: read(name),
        })
    };
    let text = read("quadruped-step-1-shift.toml");
    let Document::UrdfMotion(mut sc) =
        Document::parse_with(&text, Format::Toml, &mut files).unwrap()
    else {
        panic!("a URDF motion");
    };
    sc.discretisation.h = Some(1e-3);
    let model = sc.build(&read("quadruped.urdf")).unwrap();
    assert_eq!(model.grid().len(), 1_501);
    let options = AnalysisOptions::default();
    let mut group = c.benchmark_group("legged");
    group.sample_size(20);
    group.bench_function("quadruped_step_h1ms_potential_only", |b| {
        b.iter(|| model.analyze(&PotentialOnly, &options).unwrap())
    });
    let mut ws = model.workspace();
    let times: Vec<f64> = model.grid().times().collect();
    group.bench_function("quadruped_step_h1ms_loads_only", |b| {
        b.iter(|| {
            for &t in &times {
                std::hint::black_box(model.ground_reaction(&mut ws, t).unwrap());
            }
        })
    });
    group.finish();
}

criterion_group!(benches, quadruped_step_h_1ms);
criterion_main!(benches);
