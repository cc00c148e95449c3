//! The fast paths on the standard instance agree with clarabel.

use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::potential_stability;
use steadfast::stability::potential::{check_certificate, check_witness};

#[test]
fn standard_instances_agree_with_clarabel() {
    for n in [4, 5, 8, 20, 64, 256] {
        for m in [
            FrictionModel::pyramid(4).unwrap(),
            FrictionModel::pyramid(8).unwrap(),
            FrictionModel::outer(4).unwrap(),
            FrictionModel::Cone,
        ] {
            let p = standard(n, m).unwrap();
            let r = standard_load();
            let want = potential_stability(&p, &r);
            let mut lp = EdgeSimplex::new();
            let got = lp.check(&p, &r);
            match &got {
                FastAnswer::Stable => check_witness(&p, &r, lp.forces()).unwrap(),
                FastAnswer::Unstable(c) => {
                    check_certificate(&p, &r, c.direction).unwrap();
                }
                FastAnswer::Unknown(w) => panic!("{n} {m}: unknown {w}"),
            }
            assert_eq!(got == FastAnswer::Stable, want.is_stable(), "{n} {m}");
            let mut rc = RepeatedChecker::new(&p);
            let q = rc.query(&r);
            assert_eq!(q.stable, want.is_stable(), "{n} {m} {}", rc.path());
            let v = rc.verdict(&r);
            assert_eq!(v.label(), want.label());
            eprintln!(
                "{n} {m}: {} iters {} path {} faces {:?}",
                want.label(),
                lp.iterations(),
                rc.path(),
                rc.face_matrix().map(|f| f.faces())
            );
        }
    }
}
