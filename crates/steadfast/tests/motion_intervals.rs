//! Class intervals: bisection finds a known switching time to the tolerance,
//! on a bare class function and through a synthetic assessor on a real
//! motion; an undecided instant is never classed stable.

use crate::motion_support::scenario;
use steadfast::contact::ContactProblem;
use steadfast::motion::{
    class_intervals, AnalysisOptions, Assessment, InstantAssessor, InstantClass,
};
use steadfast::{GroundReaction, Verdict};

use InstantClass::{Guaranteed, Partial, Unknown, Unstable};

fn grid(n: usize, h: f64) -> Vec<f64> {
    (0..=n).map(|k| k as f64 * h).collect()
}

#[test]
fn bisection_finds_a_known_switching_time() {
    let t_star = std::f64::consts::PI;
    let class = |t: f64| if t < t_star { Unstable } else { Partial };
    let times = grid(10, 1.0);
    let classes: Vec<_> = times.iter().map(|&t| class(t)).collect();
    for tol in [1e-6, 1e-9] {
        let iv = class_intervals(&times, &classes, tol, |t| Ok(class(t))).unwrap();
        assert_eq!(iv.len(), 2);
        assert!((iv[0].to - t_star).abs() <= tol, "{} vs {t_star}", iv[0].to);
        assert_eq!((iv[0].first_step, iv[0].last_step), (0, 3));
        assert_eq!((iv[1].first_step, iv[1].last_step), (4, 10));
        assert_eq!((iv[0].from, iv[1].to), (0.0, 10.0));
    }
}

#[test]
fn several_switches_give_several_intervals() {
    let class = |t: f64| match t {
        t if t < 1.25 => Unstable,
        t if t < 6.5 => Partial,
        _ => Unknown,
    };
    let times = grid(20, 0.5);
    let classes: Vec<_> = times.iter().map(|&t| class(t)).collect();
    let iv = class_intervals(&times, &classes, 1e-6, |t| Ok(class(t))).unwrap();
    let got: Vec<_> = iv.iter().map(|i| i.class).collect();
    assert_eq!(got, [Unstable, Partial, Unknown]);
    assert!((iv[0].to - 1.25).abs() <= 1e-6);
    assert!((iv[1].to - 6.5).abs() <= 1e-6);
}

#[test]
fn bad_tolerance_names_the_field() {
    let e = class_intervals(&[0.0, 1.0], &[Partial, Partial], 0.0, |_| Ok(Partial)).unwrap_err();
    assert_eq!(e.field(), "tolerance");
    let model = scenario("case2-1c1l.toml").build().unwrap();
    let bad = AnalysisOptions {
        tolerance: f64::NAN,
    };
    let e = model
        .analyze(&steadfast::motion::PotentialOnly, &bad)
        .unwrap_err();
    assert_eq!(e.field(), "tolerance");
}

/// Guaranteed while M_Oy ≥ `threshold`, undecided below it.
struct Threshold {
    threshold: f64,
}

impl InstantAssessor for Threshold {
    fn assess(&self, _: &ContactProblem, r: &GroundReaction) -> Assessment {
        if r.moment[1] >= self.threshold {
            Assessment {
                potential: Verdict::Stable { forces: vec![] },
                percentage: Some(100.0),
                guaranteed: Some(true),
                unknown: None,
            }
        } else {
            Assessment {
                potential: Verdict::Unknown {
                    reason: steadfast::stability::UnknownReason::Numerical("synthetic"),
                },
                percentage: None,
                guaranteed: None,
                unknown: None,
            }
        }
    }
}

#[test]
fn a_synthetic_assessor_switches_where_its_load_threshold_is_crossed() {
    // Case 2: M_Oy(t) rises from −0.2325 to −0.1177 N·m as the link stands
    // up; the assessor switches where M_Oy passes its value at t* = 3.3 s.
    let model = scenario("case2-1c1l.toml").build().unwrap();
    let t_star = 3.3;
    let mut ws = model.workspace();
    let threshold = model.ground_reaction(&mut ws, t_star).unwrap().moment[1];
    let a = model
        .analyze(&Threshold { threshold }, &AnalysisOptions::default())
        .unwrap();
    let iv = a.intervals();
    assert_eq!(iv.len(), 2, "{iv:?}");
    assert_eq!((iv[0].class, iv[1].class), (Unknown, Guaranteed));
    assert!(
        (iv[0].to - t_star).abs() <= 1e-6,
        "{} vs {t_star}",
        iv[0].to
    );
    // Unknown is never executable.
    assert!(!a.executable());
}

#[test]
fn unknown_is_never_classed_stable() {
    let a = Assessment {
        potential: Verdict::Unknown {
            reason: steadfast::stability::UnknownReason::Numerical("x"),
        },
        percentage: Some(100.0),
        guaranteed: Some(true),
        unknown: None,
    };
    assert_eq!(a.class(), Unknown);
    assert!(!Unknown.is_executable());
    let b = Assessment {
        potential: Verdict::Stable { forces: vec![] },
        percentage: Some(100.0),
        guaranteed: None,
        unknown: None,
    };
    assert_eq!(b.class(), Partial);
}
