//! The fast paths against independent solvers on random instances.
//!
//! Bulk: every polyhedral instance is decided by the edge simplex and by
//! microlp (an independent simplex on the same edge LP); a sparse sample is
//! also decided by clarabel. The exact cone is compared with clarabel. Every
//! piece of fast evidence is re-checked with the library's own
//! `check_witness` / `check_certificate`.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::{check_many, EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::loads::GroundReaction;
use steadfast::potential_stability;
use steadfast::stability::potential::{check_certificate, check_witness};

const POLYHEDRAL: usize = 50_000;
const CONE: usize = 2_000;
/// One clarabel comparison per this many polyhedral instances.
const CLARABEL_EVERY: usize = 50;

fn models() -> Vec<FrictionModel> {
    vec![
        FrictionModel::pyramid(4).unwrap(),
        FrictionModel::pyramid(6).unwrap(),
        FrictionModel::pyramid(8).unwrap(),
        FrictionModel::outer(4).unwrap(),
        FrictionModel::outer(8).unwrap(),
    ]
}

/// Random contacts: ground or general normals, repeated and collinear
/// points, zero and per-contact μ.
fn contacts(rng: &mut StdRng, model: FrictionModel) -> ContactProblem {
    loop {
        let n = rng.random_range(3..=10);
        let ground = rng.random_bool(0.75);
        let common_mu = if rng.random_bool(0.1) {
            0.0
        } else {
            rng.random_range(0.0..1.0)
        };
        let mut pts: Vec<[f64; 3]> = Vec::new();
        let line = rng.random_bool(0.15);
        for k in 0..n {
            let p = if !pts.is_empty() && rng.random_bool(0.15) {
                pts[rng.random_range(0..pts.len())]
            } else if line && k + 1 < n {
                let t = rng.random_range(-0.05..0.05);
                [t, 0.5 * t, 0.0]
            } else {
                [
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                    0.0,
                ]
            };
            pts.push(p);
        }
        let cs: Vec<Contact> = pts
            .iter()
            .map(|&p| {
                let mut c = Contact::ground(p);
                if !ground {
                    c.position[2] = rng.random_range(-0.05..0.05);
                    c.normal = [
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-0.2..1.0),
                    ];
                }
                if rng.random_bool(0.1) {
                    c.mu = Some(if rng.random_bool(0.3) {
                        0.0
                    } else {
                        rng.random_range(0.0..1.0)
                    });
                }
                c
            })
            .collect();
        if let Some(set) = ContactSet::new(&cs, common_mu)
            .ok()
            .filter(|s| s.support() == steadfast::Support::Area)
        {
            let o = [
                rng.random_range(-0.03..0.03),
                rng.random_range(-0.03..0.03),
                0.0,
            ];
            return ContactProblem::new(set, model).with_origin(o).unwrap();
        }
    }
}

fn load(rng: &mut StdRng) -> GroundReaction {
    let mut g = |a: f64| rng.random_range(-a..a);
    let force = [g(1.0), g(1.0), g(1.0) + 2.5];
    let moment = [g(0.1), g(0.1), g(0.05)];
    GroundReaction { force, moment }
}

/// microlp on the edge LP: Σ λ_ik ĝ_ik = ŵ, λ ≥ 0.
fn microlp_feasible(p: &ContactProblem, r: &GroundReaction) -> bool {
    use microlp::{ComparisonOp, OptimizationDirection, Problem};
    let l = p.lever();
    let o = p.origin();
    let mut lp = Problem::new(OptimizationDirection::Minimize);
    let mut rows: [Vec<(microlp::Variable, f64)>; 6] = Default::default();
    for f in p.contacts().frames() {
        let rv = [
            f.position[0] - o[0],
            f.position[1] - o[1],
            f.position[2] - o[2],
        ];
        for e in p.model().edges() {
            let loc = [f.mu * e[0], f.mu * e[1], 1.0];
            let w: [f64; 3] =
                std::array::from_fn(|k| f.t1[k] * loc[0] + f.t2[k] * loc[1] + f.normal[k] * loc[2]);
            let m = [
                rv[1] * w[2] - rv[2] * w[1],
                rv[2] * w[0] - rv[0] * w[2],
                rv[0] * w[1] - rv[1] * w[0],
            ];
            let v = lp.add_var(0.0, (0.0, f64::INFINITY));
            let col = [w[0], w[1], w[2], m[0] / l, m[1] / l, m[2] / l];
            for k in 0..6 {
                if col[k] != 0.0 {
                    rows[k].push((v, col[k]));
                }
            }
        }
    }
    let w = r.as_array();
    for k in 0..6 {
        let rhs = if k < 3 { w[k] } else { w[k] / l };
        lp.add_constraint(rows[k].as_slice(), ComparisonOp::Eq, rhs);
    }
    lp.solve().is_ok()
}

/// Re-checks the fast evidence with the library's own checks; returns the
/// label, or `None` for Unknown.
fn checked(
    p: &ContactProblem,
    r: &GroundReaction,
    lp: &EdgeSimplex,
    a: &FastAnswer,
) -> Option<bool> {
    match a {
        FastAnswer::Stable => {
            check_witness(p, r, lp.forces()).expect("fast witness re-checks");
            Some(true)
        }
        FastAnswer::Unstable(c) => {
            check_certificate(p, r, c.direction).expect("fast certificate re-checks");
            Some(false)
        }
        FastAnswer::Unknown(_) => None,
    }
}

#[test]
fn edge_simplex_and_face_matrix_agree_with_microlp_and_clarabel() {
    let mut rng = StdRng::seed_from_u64(3);
    let models = models();
    let mut lp = EdgeSimplex::new();
    let (mut unknown, mut stable, mut disagree, mut clarabel_checks) = (0, 0, 0, 0);
    let (mut face_queries, mut boundary, mut microlp_wrong) = (0, 0, 0);
    let mut i = 0;
    while i < POLYHEDRAL {
        let m = models[rng.random_range(0..models.len())];
        let p = contacts(&mut rng, m);
        let mut rc = RepeatedChecker::new(&p);
        // Several loads per contact set, as a planner would ask.
        for _ in 0..4 {
            let mut r = load(&mut rng);
            // Every 8th load is pushed onto the cone's boundary along a face.
            let on_boundary = i % 8 == 7 && rc.face_matrix().is_ok();
            if on_boundary {
                let f = rc.face_matrix().unwrap();
                // The boundary point on the ray from d (pure weight over O,
                // inside when O is over the support) through w.
                let w = r.as_array();
                let d = [0.0, 0.0, 2.5, 0.0, 0.0, 0.0];
                let (mut s_exit, mut inside) = (f64::INFINITY, true);
                for j in 0..f.faces() {
                    let q = f.row(j);
                    let at_w: f64 = (0..6).map(|k| q[k] * w[k]).sum();
                    let at_d: f64 = (0..6).map(|k| q[k] * d[k]).sum();
                    inside &= at_d < -1e-6;
                    if at_w > at_d {
                        s_exit = s_exit.min(-at_d / (at_w - at_d));
                    }
                }
                if inside && s_exit.is_finite() {
                    let wb: [f64; 6] = std::array::from_fn(|k| d[k] + s_exit * (w[k] - d[k]));
                    r = GroundReaction {
                        force: [wb[0], wb[1], wb[2]],
                        moment: [wb[3], wb[4], wb[5]],
                    };
                    boundary += 1;
                }
            }
            let a = lp.check(&p, &r);
            let fast = checked(&p, &r, &lp, &a);
            let reference = microlp_feasible(&p, &r);
            match fast {
                None => unknown += 1,
                Some(s) => {
                    stable += s as usize;
                    if s != reference {
                        disagree += 1;
                        // microlp decides with its own tolerances; clarabel
                        // breaks the tie off the boundary.
                        let v = potential_stability(&p, &r);
                        assert!(
                            on_boundary || v.label() == "unknown" || v.is_stable() == s,
                            "fast {a:?} vs microlp {reference} vs clarabel {v:?}: {p:?} {r:?}"
                        );
                        if !on_boundary {
                            microlp_wrong += 1;
                            eprintln!("microlp disagrees (clarabel sides with fast): {a:?}");
                        }
                    }
                }
            }
            // The face matrix agrees with the simplex, and its verdicts re-check.
            let q = rc.query(&r);
            if let Ok(f) = rc.face_matrix() {
                face_queries += 1;
                if let (Some(s), false) = (fast, on_boundary) {
                    assert_eq!(q.stable, s, "face matrix vs simplex: {p:?} {r:?}");
                }
                if let Some(face) = q.face {
                    if !on_boundary {
                        check_certificate(&p, &r, f.certificate_direction(face))
                            .expect("face certificate");
                    }
                }
            }
            if i % CLARABEL_EVERY == 0 {
                clarabel_checks += 1;
                let v = potential_stability(&p, &r);
                if let (Some(s), false) = (fast, on_boundary || v.label() == "unknown") {
                    assert_eq!(s, v.is_stable(), "fast vs clarabel: {p:?} {r:?}");
                }
                let rv = rc.verdict(&r);
                if !on_boundary && v.label() != "unknown" {
                    assert_eq!(rv.label(), v.label());
                }
            }
            i += 1;
        }
    }
    eprintln!(
        "{POLYHEDRAL} polyhedral: {stable} stable, {unknown} unknown (clarabel answers those), \
         {disagree} disagreements with microlp ({microlp_wrong} off the boundary, where clarabel \
         sided with the fast path) among {boundary} boundary loads, \
         {face_queries} face-matrix queries, {clarabel_checks} clarabel comparisons"
    );
    assert!(unknown * 1000 <= POLYHEDRAL, "too many unknowns: {unknown}");
    assert!(stable > POLYHEDRAL / 10 && stable < POLYHEDRAL * 9 / 10);
}

#[test]
fn cone_column_generation_agrees_with_clarabel() {
    let mut rng = StdRng::seed_from_u64(5);
    let mut lp = EdgeSimplex::new();
    let (mut unknown, mut stable) = (0, 0);
    for _ in 0..CONE {
        let p = contacts(&mut rng, FrictionModel::Cone);
        let r = load(&mut rng);
        let a = lp.check(&p, &r);
        let v = potential_stability(&p, &r);
        match checked(&p, &r, &lp, &a) {
            None => unknown += 1,
            Some(s) => {
                stable += s as usize;
                if v.label() != "unknown" {
                    assert_eq!(s, v.is_stable(), "{p:?} {r:?}");
                }
            }
        }
    }
    eprintln!("{CONE} cone: {stable} stable, {unknown} unknown");
    assert!(unknown * 100 <= CONE, "too many unknowns: {unknown}");
}

#[test]
fn check_many_matches_one_by_one() {
    use steadfast::bench_instance::standard;
    use steadfast::stability::Verdict;
    let mut rng = StdRng::seed_from_u64(9);
    let ring: Vec<[f64; 3]> = (0..5)
        .map(|k| {
            let a = k as f64 * 1.3;
            [0.05 * a.cos(), 0.05 * a.sin(), 0.0]
        })
        .collect();
    let ring = ContactSet::on_ground(&ring, 0.5).unwrap();
    let problems = [
        ContactProblem::new(ring, FrictionModel::pyramid(6).unwrap())
            .with_origin([0.0; 3])
            .unwrap(),
        // Interior contacts are pruned from the batch's LP: the witness must
        // still cover every contact.
        standard(68, FrictionModel::pyramid(4).unwrap()).unwrap(),
    ];
    let (mut total, mut total_stable) = (0, 0);
    for p in &problems {
        let loads: Vec<GroundReaction> = (0..2000)
            .map(|_| {
                let mut r = load(&mut rng);
                r.force[2] = r.force[2].abs() + 2.0;
                r.force[0] *= 2.0;
                r.force[1] *= 2.0;
                r
            })
            .collect();
        let batch = check_many(p, &loads);
        let mut lp = EdgeSimplex::new();
        let mut stable = 0;
        for (r, v) in loads.iter().zip(&batch) {
            assert_eq!(v.label(), lp.verdict(p, r).label());
            match v {
                Verdict::Stable { forces } => {
                    stable += 1;
                    check_witness(p, r, forces).unwrap();
                }
                Verdict::Unstable { certificate } => {
                    check_certificate(p, r, certificate.direction).unwrap();
                }
                Verdict::Unknown { reason } => panic!("{reason}"),
            }
        }
        total += loads.len();
        total_stable += stable;
    }
    assert!(
        total_stable > total / 10 && total_stable < total * 9 / 10,
        "{total_stable} of {total}"
    );
}
