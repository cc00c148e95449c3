//! `BatchQuery::stable_into` (f32 screen, f64 test for the loads within the
//! screen's bound) against `query_many` — answer for answer — and against
//! clarabel, on random instances with O near and far from the contacts,
//! loads over 10⁻¹²…10¹², and loads placed in the tolerance band of a face.

use crate::common;

use rand::Rng;
use steadfast::fast::{query_many, stable_many, BatchQuery, RepeatedChecker};
use steadfast::stability::potential::check_certificate;
use steadfast::stability::potential::load_scale;
use steadfast::stability::{Verdict, TOLERANCE};
use steadfast::{potential_stability, ContactProblem, GroundReaction};

fn reaction(w: &[f64; 6]) -> GroundReaction {
    GroundReaction {
        force: [w[0], w[1], w[2]],
        moment: [w[3], w[4], w[5]],
    }
}

/// The problem with O moved `far` contact radii away from C (in x).
fn moved(p: ContactProblem, far: f64) -> ContactProblem {
    let c = p.pivot();
    let l = p.lever();
    p.with_origin([c[0] + far * l, c[1] - 0.3 * l, c[2]])
        .unwrap()
}

/// Loads about O: the instance's load scaled by 10^±12, random loads, and
/// loads put onto a face of the face matrix (about C) then offset along it
/// by a multiple of TOLERANCE·s — at, inside and outside the band.
/// `rc` is `p`'s checker, passed in because its face matrix is most of an
/// instance's cost.
fn loads(
    rng: &mut rand::rngs::StdRng,
    p: &ContactProblem,
    r: &GroundReaction,
    rc: &RepeatedChecker,
) -> Vec<[f64; 6]> {
    let mut out = Vec::new();
    let d = {
        let (o, c) = (p.origin(), p.pivot());
        [o[0] - c[0], o[1] - c[1], o[2] - c[2]]
    };
    for _ in 0..40 {
        let s = 10f64.powf(rng.random_range(-12.0..12.0));
        let mut w = r.as_array();
        for x in &mut w {
            *x = (*x + rng.random_range(-0.3..0.3) * x.abs()) * s;
        }
        out.push(w);
    }
    if let Ok(f) = rc.face_matrix() {
        let l = p.lever();
        for _ in 0..40 {
            let face = rng.random_range(0..f.faces());
            let q = f.row(face);
            let s = 10f64.powf(rng.random_range(-12.0..12.0));
            let wc0 = p.about_pivot(r).as_array();
            let mut wc: [f64; 6] = std::array::from_fn(|k| wc0[k] * s);
            // Onto the face: remove the component along q (in units where
            // moments are divided by L, then back).
            let qs: [f64; 6] = std::array::from_fn(|k| if k < 3 { q[k] } else { q[k] * l });
            let ws: [f64; 6] = std::array::from_fn(|k| if k < 3 { wc[k] } else { wc[k] / l });
            let qq: f64 = qs.iter().map(|x| x * x).sum();
            let t = qs.iter().zip(&ws).map(|(a, b)| a * b).sum::<f64>() / qq;
            let scale = ws.iter().map(|x| x * x).sum::<f64>().sqrt();
            let off = [0.0, 0.5, 0.99, 1.01, 1.5, 2.0, 2.5, 4.0, -1.0, -3.0]
                [rng.random_range(0..10)]
                * TOLERANCE
                * scale;
            for k in 0..6 {
                let v = ws[k] - t * qs[k] + off * qs[k] / qq.sqrt();
                wc[k] = if k < 3 { v } else { v * l };
            }
            // Back about O: M_O = M_C − (O − C) × F.
            let f3 = [wc[0], wc[1], wc[2]];
            let x = [
                d[1] * f3[2] - d[2] * f3[1],
                d[2] * f3[0] - d[0] * f3[2],
                d[0] * f3[1] - d[1] * f3[0],
            ];
            out.push([
                wc[0],
                wc[1],
                wc[2],
                wc[3] - x[0],
                wc[4] - x[1],
                wc[5] - x[2],
            ]);
        }
    }
    out.push([0.0; 6]);
    out.push([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    out.push([f64::NAN, 0.0, 1.0, 0.0, 0.0, 0.0]);
    out.push([0.0, 0.0, 1e300, 0.0, 0.0, 0.0]);
    out
}

#[test]
fn stable_into_equals_query_many_on_every_load() {
    let mut rng = common::rng(41);
    let models = common::all_models();
    let (mut screened, mut banded) = (0, 0);
    for i in 0..600 {
        let (p, r) = common::random_instance(&mut rng, models[i % models.len()]);
        let p = match i % 4 {
            0 => moved(p, 3.0),
            1 => moved(p, 20.0),
            _ => p,
        };
        let w = loads(&mut rng, &p, &r, &RepeatedChecker::new(&p));
        let reactions: Vec<GroundReaction> = w.iter().map(reaction).collect();
        let want = query_many(&p, &reactions);
        let batch = BatchQuery::new(&p);
        screened += usize::from(batch.screened());
        let mut got = vec![false; w.len()];
        batch.stable_into(&w, &mut got).unwrap();
        for (k, (g, q)) in got.iter().zip(&want).enumerate() {
            assert_eq!(*g, q.stable, "instance {i}, load {k}: {:?}", w[k]);
        }
        banded += w.len();
    }
    assert!(screened > 200, "{screened} screened");
    assert!(banded > 30_000);
}

/// A long batch (many rayon tasks, a partial last block) answers as
/// `query_many` does.
#[test]
fn a_long_batch_equals_query_many() {
    let mut rng = common::rng(42);
    let p = steadfast::bench_instance::standard(4, steadfast::FrictionModel::pyramid(4).unwrap())
        .unwrap()
        .with_origin([0.01, -0.02, 0.03])
        .unwrap();
    let r = steadfast::bench_instance::standard_load();
    let w: Vec<[f64; 6]> = (0..50_003)
        .map(|_| {
            let mut w = r.as_array();
            for x in &mut w {
                *x += rng.random_range(-0.5..0.5) * x.abs();
            }
            w
        })
        .collect();
    let reactions: Vec<GroundReaction> = w.iter().map(reaction).collect();
    let want = query_many(&p, &reactions);
    let mut got = vec![false; w.len()];
    stable_many(&p, &w, &mut got).unwrap();
    let stable = got.iter().filter(|&&s| s).count();
    assert!(stable > 1000 && stable < w.len() - 1000, "{stable} stable");
    for (k, (g, q)) in got.iter().zip(&want).enumerate() {
        assert_eq!(*g, q.stable, "load {k}");
    }
}

/// Against the general solver: a stable answer is never contradicted by
/// clarabel, a not-stable one never; loads in the band are covered by
/// evidence — a stable answer's re-checked verdict is not unstable, a
/// not-stable answer's rejecting face re-checks as a certificate.
#[test]
fn stable_into_agrees_with_clarabel_and_the_evidence() {
    let mut rng = common::rng(43);
    let models = common::all_models();
    let (mut stable, mut unstable, mut in_band) = (0, 0, 0);
    for i in 0..3000 {
        let (p, r) = common::random_instance(&mut rng, models[i % models.len()]);
        let p = if i % 3 == 0 { moved(p, 12.0) } else { p };
        let s = 10f64.powf(rng.random_range(-12.0..12.0));
        let w = r.as_array().map(|x| x * s);
        let mut batch_loads = vec![w];
        let mut rc = RepeatedChecker::new(&p);
        if rc.face_matrix().is_ok() {
            // One load in the band of a face as well.
            let mut all = loads(&mut rng, &p, &r, &rc);
            let pick = rng.random_range(40..all.len() - 4);
            batch_loads.push(all.swap_remove(pick));
        }
        let mut got = vec![false; batch_loads.len()];
        BatchQuery::new(&p)
            .stable_into(&batch_loads, &mut got)
            .unwrap();
        // The plain load, against clarabel.
        let general = potential_stability(&p, &reaction(&w));
        if got[0] {
            assert!(
                !general.is_unstable(),
                "instance {i}: clarabel says unstable"
            );
            stable += 1;
        } else {
            assert!(!general.is_stable(), "instance {i}: clarabel says stable");
            unstable += 1;
        }
        // Every load, against its evidence.
        for (k, wk) in batch_loads.iter().enumerate() {
            let rk = reaction(wk);
            let q = rc.query(&rk);
            assert_eq!(q.stable, got[k]);
            if got[k] {
                // Stable up to the tolerance: a certificate the solver may
                // still find shows the load at most within the band.
                if let Verdict::Unstable { certificate } = rc.verdict(&rk) {
                    let band = TOLERANCE * load_scale(&p, &rk);
                    assert!(
                        certificate.load_value >= -2.0 * band,
                        "instance {i}, load {k}: stable, yet {} beyond (band {band})",
                        -certificate.load_value
                    );
                    in_band += 1;
                }
            } else if let (Some(face), Ok(f)) = (q.face, rc.face_matrix()) {
                check_certificate(&p, &rk, f.certificate_direction(face))
                    .unwrap_or_else(|e| panic!("instance {i}, load {k}: {e}"));
            }
        }
    }
    assert!(stable > 300 && unstable > 300, "{stable} / {unstable}");
    eprintln!("{in_band} stable answers within the band");
}

#[test]
fn out_of_another_length_is_an_error_naming_out() {
    let p = steadfast::bench_instance::standard(4, steadfast::FrictionModel::pyramid(4).unwrap())
        .unwrap();
    let mut out = vec![false; 2];
    let e = stable_many(&p, &[[0.0; 6]; 3], &mut out).unwrap_err();
    assert!(e.to_string().starts_with("out: "), "{e}");
}
