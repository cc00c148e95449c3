//! `steadfast bench --suite static`: the full static analysis
//! (`analyze_static`: potential, margin, μ_min, PS, guaranteed) and each of
//! its components on the instances of
//! [`static_instances`]
//! (n_c = 4, 5 and 8), the same as `cargo bench --bench static_analysis`;
//! then the CoM's equilibrium region on the standard instance at n_c = 4,
//! 8 and 64 (its weight alone, the CoM 5 cm above the contacts' centroid).

use std::hint::black_box;

use steadfast::analysis::{analyze_static, PotentialReport, StaticOptions};
use steadfast::bench_instance::{standard, static_instances};
use steadfast::loads::Loads;
use steadfast::stability::{
    equilibrium_region, guaranteed_stability, mu_min, percentage_stability, robustness_margin,
    PercentageOptions,
};
use steadfast::FrictionModel;

use crate::timing::median_us;

/// (task, median µs) of every instance: the full analysis first, then its
/// components.
pub fn run(samples: usize) -> Result<Vec<(String, f64)>, String> {
    let mut rows = Vec::new();
    let opts = StaticOptions::default();
    let popts = PercentageOptions::default();
    for inst in static_instances().map_err(|e| e.to_string())? {
        let (p, r) = (&inst.problem, &inst.reaction);
        let name = &inst.name;
        let verdict = PotentialReport::new(p, r).verdict;
        let mut time = |what: &str, f: &mut dyn FnMut()| {
            rows.push((format!("{what}, {name}"), median_us(samples, 2000.0, f)));
        };
        time("full static analysis", &mut || {
            black_box(analyze_static(p, r, &opts).ok());
        });
        time("potential (fast path)", &mut || {
            black_box(PotentialReport::new(p, r));
        });
        time("robustness margin", &mut || {
            black_box(robustness_margin(p, r, &verdict));
        });
        time("mu_min", &mut || {
            black_box(mu_min(p, r));
        });
        time("percentage (auto)", &mut || {
            black_box(percentage_stability(p, r, &popts).ok());
        });
        time("guaranteed", &mut || {
            black_box(guaranteed_stability(p, r).ok());
        });
    }
    for n in [4, 8, 64] {
        let p = standard(n, FrictionModel::default()).map_err(|e| e.to_string())?;
        let c = p.contacts().centroid();
        let loads = Loads::weight(1.0, [c[0], c[1], c[2] + 0.05]);
        rows.push((
            format!("equilibrium region, standard n_c = {n}"),
            median_us(samples, 2000.0, || {
                black_box(equilibrium_region(&p, &loads).ok());
            }),
        ));
    }
    Ok(rows)
}
