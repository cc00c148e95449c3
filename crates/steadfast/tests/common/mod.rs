//! Random contact problems shared by the property tests.
#![allow(dead_code)]

use microlp::{ComparisonOp, OptimizationDirection, Problem};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::Loads;
use steadfast::GroundReaction;

/// d, the I-Cube edge, m.
pub const D: f64 = 0.06;

/// Thesis Case 1 (§6.3): one cube, W = 1 N (g = 9.81), a torque τ about z,
/// five ground contacts (the bottom corners and the face centre), μ = 0.3,
/// O = P1.
pub fn case1(model: FrictionModel, torque: f64) -> (ContactProblem, GroundReaction) {
    let pts = [
        [0.0, 0.0, 0.0],
        [0.0, D, 0.0],
        [D, D, 0.0],
        [D, 0.0, 0.0],
        [D / 2.0, D / 2.0, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.3).unwrap();
    let mut loads = Loads::weight(1.0 / 9.81, [D / 2.0, D / 2.0, D / 2.0]);
    loads.gravity = [0.0, 0.0, -9.81];
    loads.moments.push([0.0, 0.0, torque]);
    let r = loads.ground_reaction([0.0; 3]).unwrap();
    (ContactProblem::new(set, model), r)
}

/// A random problem: 3–8 contacts in a 0.1 m square (sometimes with
/// repeated points, sometimes with random normals), a load whose centre of
/// pressure wanders a little outside the contacts, so that stable and
/// unstable loads both occur.
pub fn random_instance(rng: &mut StdRng, model: FrictionModel) -> (ContactProblem, GroundReaction) {
    loop {
        let n = rng.random_range(3..=8);
        let general = rng.random_bool(0.25);
        let mut contacts = Vec::with_capacity(n);
        for i in 0..n {
            let p = if i > 0 && rng.random_bool(0.1) {
                contacts.last().map(|c: &Contact| c.position).unwrap()
            } else {
                [rng.random_range(0.0..0.1), rng.random_range(0.0..0.1), 0.0]
            };
            let mut c = Contact::ground(p);
            if general {
                c.position[2] = rng.random_range(-0.05..0.05);
                c.normal = [
                    rng.random_range(-0.7..0.7),
                    rng.random_range(-0.7..0.7),
                    1.0,
                ];
            }
            if rng.random_bool(0.2) {
                c.mu = Some(if rng.random_bool(0.3) {
                    0.0
                } else {
                    rng.random_range(0.0..1.0)
                });
            }
            contacts.push(c);
        }
        let mu = rng.random_range(0.05..0.8);
        let Ok(set) = ContactSet::new(&contacts, mu) else {
            continue;
        };
        // A line or point support has no V_N chart; these draws want an area.
        if set.support() != steadfast::Support::Area {
            continue;
        }
        let fz = rng.random_range(0.5..5.0);
        let ft = 0.6 * mu * fz;
        let c = set.centroid();
        let (cx, cy) = (
            c[0] + rng.random_range(-0.03..0.03),
            c[1] + rng.random_range(-0.03..0.03),
        );
        let force = [rng.random_range(-ft..ft), rng.random_range(-ft..ft), fz];
        let moment = [cy * fz, -cx * fz, rng.random_range(-0.03..0.03) * ft];
        let reaction = GroundReaction::new(force, moment).unwrap();
        let problem = ContactProblem::new(set, model)
            .with_origin([0.0; 3])
            .unwrap();
        return (problem, reaction);
    }
}

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

pub fn all_models() -> Vec<FrictionModel> {
    let mut v: Vec<_> = [4, 6, 8, 10, 12]
        .iter()
        .map(|&n| FrictionModel::pyramid(n).unwrap())
        .collect();
    v.extend(
        [4, 6, 8, 12]
            .iter()
            .map(|&n| FrictionModel::outer(n).unwrap()),
    );
    v.push(FrictionModel::Cone);
    v
}

/// The same LP, posed to the simplex solver microlp: `Ok(Some(forces))` when
/// feasible, `Ok(None)` when it proves infeasibility, `Err` when it fails.
pub fn microlp_solve(
    p: &ContactProblem,
    r: &GroundReaction,
) -> Result<Option<Vec<[f64; 3]>>, String> {
    let model = p.model();
    let l = p.lever();
    let mut lp = Problem::new(OptimizationDirection::Minimize);
    let frames = p.contacts().frames();
    let vars: Vec<_> = frames
        .iter()
        .map(|_| {
            let inf = f64::INFINITY;
            [
                lp.add_var(0.0, (-inf, inf)),
                lp.add_var(0.0, (-inf, inf)),
                lp.add_var(0.0, (0.0, inf)),
            ]
        })
        .collect();
    let want = [
        r.force[0],
        r.force[1],
        r.force[2],
        r.moment[0] / l,
        r.moment[1] / l,
        r.moment[2] / l,
    ];
    for (row, &w) in want.iter().enumerate() {
        let mut terms = Vec::new();
        for (f, v) in frames.iter().zip(&vars) {
            let rr = [
                f.position[0] - p.origin()[0],
                f.position[1] - p.origin()[1],
                f.position[2] - p.origin()[2],
            ];
            for (j, e) in [f.t1, f.t2, f.normal].iter().enumerate() {
                let m = [
                    rr[1] * e[2] - rr[2] * e[1],
                    rr[2] * e[0] - rr[0] * e[2],
                    rr[0] * e[1] - rr[1] * e[0],
                ];
                let a = if row < 3 { e[row] } else { m[row - 3] / l };
                // Round-off residue (1e-17) breaks a simplex's scaling.
                if a.abs() > 1e-12 {
                    terms.push((v[j], a));
                }
            }
        }
        lp.add_constraint(terms, ComparisonOp::Eq, w);
    }
    for (f, v) in frames.iter().zip(&vars) {
        let c = f.mu * model.apothem();
        for a in model.facet_normals() {
            let terms: Vec<_> = [(v[0], a[0]), (v[1], a[1]), (v[2], -c)]
                .into_iter()
                .filter(|t| t.1.abs() > 1e-12)
                .collect();
            lp.add_constraint(terms, ComparisonOp::Le, 0.0);
        }
    }
    // Tight feasibility, so that its verdicts near the boundary are sharp;
    // the simplex sometimes stalls on degenerate instances, so a second try
    // goes without presolve.
    let mut options = microlp::SolveOptions::default();
    options.tolerances.feasibility = 1e-9;
    let first = lp.solve_with(options.clone());
    let outcome = match first {
        Err(microlp::Error::InternalError(_)) => {
            options.presolve = false;
            lp.solve_with(options)
        }
        other => other,
    };
    match outcome {
        Ok(out) => {
            let sol = out.solution().ok_or("interrupted")?.clone();
            Ok(Some(
                frames
                    .iter()
                    .zip(&vars)
                    .map(|(f, v)| {
                        f.force([
                            sol.var_value(v[0]),
                            sol.var_value(v[1]),
                            sol.var_value(v[2]),
                        ])
                    })
                    .collect(),
            ))
        }
        Err(microlp::Error::Infeasible) => Ok(None),
        Err(e) => Err(format!("{e:?}")),
    }
}

/// The rotation by `angle` about `axis` (Rodrigues).
pub fn rotation(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let [x, y, z] = axis.map(|a| a / n);
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]
}

/// r·v.
pub fn apply(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}
