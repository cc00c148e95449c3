//! Thesis Case 3 (2C1L) at h = 1 ms (10 001 instants) with potential
//! stability alone: the whole motion analysis, boundaries refined to 1e-6 s.

use criterion::{criterion_group, criterion_main, Criterion};
use steadfast::motion::{
    AnalysisOptions, Assessment, InstantAssessor, MotionScenario, PotentialOnly,
};
use steadfast::{ContactProblem, GroundReaction, Verdict};

/// Classes by the sign of M_Oy + d·F_Rz (the tipping edge x = d of Case 3):
/// the pipeline's own cost, without a contact solver.
struct EdgeOnly;

impl InstantAssessor for EdgeOnly {
    fn assess(&self, _: &ContactProblem, r: &GroundReaction) -> Assessment {
        let potential = if r.moment[1] + 0.06 * r.force[2] >= 0.0 {
            Verdict::Stable { forces: Vec::new() }
        } else {
            Verdict::Unknown {
                reason: steadfast::stability::UnknownReason::Numerical(""),
            }
        };
        Assessment {
            potential,
            percentage: None,
            guaranteed: None,
            unknown: None,
        }
    }
}

fn case3_h_1ms(c: &mut Criterion) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/thesis/case3-2c1l.toml"
    );
    let mut sc: MotionScenario = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    sc.discretisation.h = Some(1e-3);
    let model = sc.build().unwrap();
    assert_eq!(model.grid().len(), 10_001);
    let options = AnalysisOptions::default();
    let mut group = c.benchmark_group("motion");
    group.sample_size(10);
    group.bench_function("case3_h1ms_potential_only", |b| {
        b.iter(|| model.analyze(&PotentialOnly, &options).unwrap())
    });
    group.sample_size(20);
    group.bench_function("case3_h1ms_pipeline_only", |b| {
        b.iter(|| model.analyze(&EdgeOnly, &options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, case3_h_1ms);
criterion_main!(benches);
