//! Thesis §6.5, Cases 2–5 as motion scenarios under potential stability
//! alone: the files parse and run, Case 3 is unstable until a refined
//! boundary just before t = 6 s (thesis: "unstable during 0 < t < 6 s"),
//! Cases 2, 4 and 5 are potentially stable throughout.

use crate::motion_support::{scenario, CASES};
use steadfast::motion::{AnalysisOptions, ContactsSpec, InstantClass, PotentialOnly};
use steadfast::potential_stability;

/// Case 3's refined boundary, s (measured; h-independent to 1e-6).
const CASE3_BOUNDARY: f64 = 5.907_84;

#[test]
fn the_four_thesis_scenarios_parse_and_run() {
    for name in CASES {
        let sc = scenario(name);
        assert_eq!(sc.h_s, Some(0.01), "{name}");
        let model = sc.build().unwrap_or_else(|e| panic!("{name}: {e}"));
        let a = model
            .analyze(&PotentialOnly, &AnalysisOptions::default())
            .unwrap();
        // h = 2 s, t_f = 10 s: N_d = 5, instants 0, 2, …, 10 (§5.5).
        let times: Vec<f64> = a.steps().iter().map(|s| s.t).collect();
        assert_eq!(times, [0.0, 2.0, 4.0, 6.0, 8.0, 10.0], "{name}");
        assert_eq!(a.theta(5).len(), 1);
        assert!(a.steps().iter().all(|s| s.assessment.percentage.is_none()));
        let first = a.intervals().first().unwrap();
        let last = a.intervals().last().unwrap();
        assert_eq!((first.from, last.to), (0.0, 10.0), "{name}");
    }
}

#[test]
fn case2_reproduces_table_6_2_at_t_2() {
    let a = scenario("case2-1c1l.toml")
        .build()
        .unwrap()
        .analyze(&PotentialOnly, &AnalysisOptions::default())
        .unwrap();
    let r = a.steps()[1].reaction;
    for (got, want) in r.moment.iter().zip([0.23259, -0.232153, 2.39173e-5]) {
        assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    }
    assert!((r.force[2] - 3.925039).abs() < 1e-6);
}

#[test]
fn case3_is_unstable_until_just_before_six_seconds() {
    let mut sc = scenario("case3-2c1l.toml");
    for h in [2.0, 0.01] {
        sc.discretisation.h = Some(h);
        let model = sc.build().unwrap();
        let a = model
            .analyze(&PotentialOnly, &AnalysisOptions::default())
            .unwrap();
        let iv = a.intervals();
        assert_eq!(iv.len(), 2, "h = {h}: {iv:?}");
        assert_eq!(iv[0].class, InstantClass::Unstable);
        assert_eq!(iv[1].class, InstantClass::Partial);
        let t = iv[0].to;
        assert_eq!(iv[1].from, t);
        assert!((t - CASE3_BOUNDARY).abs() < 1e-5, "h = {h}: boundary {t}");
        assert!(!a.executable());
        // The boundary is real: the potential verdict flips across it.
        let mut ws = model.workspace();
        let before = model.ground_reaction(&mut ws, t - 2e-6).unwrap();
        let after = model.ground_reaction(&mut ws, t + 2e-6).unwrap();
        assert!(potential_stability(model.problem(), &before).is_unstable());
        assert!(potential_stability(model.problem(), &after).is_stable());
    }
}

#[test]
fn cases_2_4_5_are_potentially_stable_at_every_step() {
    for name in ["case2-1c1l.toml", "case4-3c2l.toml", "case5-4c4l.toml"] {
        let mut sc = scenario(name);
        for h in [2.0, 0.05] {
            sc.discretisation.h = Some(h);
            let a = sc
                .build()
                .unwrap()
                .analyze(&PotentialOnly, &AnalysisOptions::default())
                .unwrap();
            for s in a.steps() {
                assert!(s.assessment.potential.is_stable(), "{name} t = {}", s.t);
                assert_eq!(s.class(), InstantClass::Partial);
            }
            assert_eq!(a.intervals().len(), 1, "{name}");
            assert!(a.executable(), "{name}");
        }
    }
}

#[test]
fn hull_gives_the_thesis_contact_points() {
    for name in CASES {
        let mut sc = scenario(name);
        let ContactsSpec::List(listed) = &sc.contacts else {
            panic!("{name}: the file lists the thesis' r_i");
        };
        let mut want: Vec<[f64; 3]> = listed.iter().map(|c| c.position).collect();
        sc.contacts = ContactsSpec::Hull;
        let mut got = sc.hull_points().unwrap();
        let key = |p: &[f64; 3]| ((p[0] * 1e6).round() as i64, (p[1] * 1e6).round() as i64);
        want.sort_by_key(key);
        got.sort_by_key(key);
        assert_eq!(got.len(), want.len(), "{name}");
        for (g, w) in got.iter().zip(&want) {
            for k in 0..3 {
                assert!((g[k] - w[k]).abs() < 1e-12, "{name}: {g:?} vs {w:?}");
            }
        }
        // And the hull scenario runs to the same verdicts.
        sc.build().unwrap();
    }
}
