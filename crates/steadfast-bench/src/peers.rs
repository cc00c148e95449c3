//! `steadfast bench --suite peers`: steadfast's side of the native
//! comparison with hpp-centroidal-dynamics (`bench/peers/hpp-cd/`), on the
//! identical instance: the standard contacts (`bench_instance::standard`),
//! μ = 0.3, the 4-edge pyramid (its edges on the cone at 45°, as hpp-cd's
//! generators), and a gravity load m = 0.4 kg at G = (0.005, 0.003, 0.03) m,
//! g = 9.81 m/s², O at the centre of the square.

use std::hint::black_box;

use serde::Serialize;
use steadfast::bench_instance::standard;
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::{ContactProblem, ContactSet, FrictionModel, GroundReaction, Loads};

use crate::timing::median_us;

/// m, kg.
pub const MASS: f64 = 0.4;
/// G, m.
pub const COM: [f64; 3] = [0.005, 0.003, 0.03];
/// g, m/s² (hpp-cd's).
pub const GRAVITY: f64 = 9.81;

/// One n_c of the comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PeerRow {
    /// n_c.
    pub n_c: usize,
    /// Whether the edge simplex says potentially stable.
    pub stable: bool,
    /// One-shot on a prebuilt problem, µs.
    pub one_shot_prebuilt_us: f64,
    /// One-shot from raw arrays: validation, problem, load and solve, µs.
    pub one_shot_raw_us: f64,
    /// Building the repeated checker, µs.
    pub repeated_setup_us: f64,
    /// One repeated query, µs.
    pub repeated_query_us: f64,
    /// The 4 edge directions of contact 0, unit force per unit normal
    /// force (to compare with hpp-cd's generators).
    pub edges_contact0: Vec<[f64; 3]>,
}

fn load(problem: &ContactProblem) -> steadfast::Result<GroundReaction> {
    let mut l = Loads::weight(MASS, COM);
    l.gravity = [0.0, 0.0, -GRAVITY];
    l.ground_reaction(problem.origin())
        .map(|r| problem.denoised(r))
}

/// Times every n_c.
pub fn run(contacts: &[usize], samples: usize) -> steadfast::Result<Vec<PeerRow>> {
    let model = FrictionModel::Pyramid { faces: 4 };
    let mut rows = Vec::new();
    for &n in contacts {
        let problem = standard(n, model)?;
        let points: Vec<[f64; 3]> = problem
            .contacts()
            .frames()
            .iter()
            .map(|f| f.position)
            .collect();
        let mu = problem.contacts().frames()[0].mu;
        let reaction = load(&problem)?;
        let mut lp = EdgeSimplex::new();
        let stable = match lp.check(&problem, &reaction) {
            FastAnswer::Stable => true,
            FastAnswer::Unstable(_) => false,
            FastAnswer::Unknown(why) => {
                return Err(steadfast::Error::invalid(
                    "peers",
                    format!("n_c = {n}: {why}"),
                ))
            }
        };
        let prebuilt = median_us(samples, 2000.0, || {
            black_box(lp.check(black_box(&problem), black_box(&reaction)));
        });
        let raw = median_us(samples, 2000.0, || {
            let set = ContactSet::on_ground(black_box(&points), mu).ok();
            let p = set.and_then(|s| ContactProblem::new(s, model).with_origin([0.0; 3]).ok());
            if let Some(p) = p {
                let w = load(&p).ok();
                if let Some(w) = w {
                    black_box(lp.check(&p, &w));
                }
            }
        });
        let setup = median_us(samples.min(11), 0.0, || {
            black_box(RepeatedChecker::new(black_box(&problem)));
        });
        let mut rc = RepeatedChecker::new(&problem);
        let query = median_us(samples, 2000.0, || {
            black_box(rc.query(black_box(&reaction)));
        });
        let f = &problem.contacts().frames()[0];
        let edges_contact0 = model
            .edges()
            .iter()
            .map(|e| {
                let m = f.mu;
                std::array::from_fn(|k| m * (e[0] * f.t1[k] + e[1] * f.t2[k]) + f.normal[k])
            })
            .collect();
        rows.push(PeerRow {
            n_c: n,
            stable,
            one_shot_prebuilt_us: prebuilt,
            one_shot_raw_us: raw,
            repeated_setup_us: setup,
            repeated_query_us: query,
            edges_contact0,
        });
    }
    Ok(rows)
}

/// The rows as an aligned text table.
pub fn table(rows: &[PeerRow]) -> String {
    let mut s = format!(
        "{:>6}  {:>6}  {:>12}  {:>12}  {:>12}  {:>12}\n",
        "n_c", "stable", "prebuilt_us", "raw_us", "setup_us", "query_us"
    );
    for r in rows {
        s.push_str(&format!(
            "{:>6}  {:>6}  {:>12.3}  {:>12.3}  {:>12.3}  {:>12.4}\n",
            r.n_c,
            r.stable,
            r.one_shot_prebuilt_us,
            r.one_shot_raw_us,
            r.repeated_setup_us,
            r.repeated_query_us
        ));
    }
    s
}
