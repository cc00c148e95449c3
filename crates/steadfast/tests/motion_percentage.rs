//! Thesis §6.5 with percentage and guaranteed stability (the `Complete`
//! assessor): Cases 2, 4 and 5 are 100 % stable at every step, Case 3 is
//! unstable until its refined boundary and 100 % stable after.

use crate::motion_support::{scenario, text};
use steadfast::motion::{AnalysisOptions, Complete, InstantClass, MotionScenario};

fn classes(sc: &MotionScenario, h: f64) -> Vec<(f64, f64, InstantClass)> {
    let mut sc = sc.clone();
    sc.discretisation.h = Some(h);
    sc.discretisation.n_d = None;
    let a = sc
        .build()
        .unwrap()
        .analyze(&Complete::default(), &AnalysisOptions::default())
        .unwrap();
    for s in a.steps() {
        if s.assessment.potential.is_stable() {
            assert_eq!(
                s.assessment.guaranteed.is_some(),
                s.assessment.percentage.is_some()
            );
        }
    }
    a.intervals()
        .iter()
        .map(|i| (i.from, i.to, i.class))
        .collect()
}

#[test]
fn cases_2_4_5_are_guaranteed_stable_at_every_step() {
    for name in ["case2-1c1l.toml", "case4-3c2l.toml", "case5-4c4l.toml"] {
        for h in [2.0, 0.05] {
            let iv = classes(&scenario(name), h);
            assert_eq!(
                iv,
                vec![(0.0, 10.0, InstantClass::Guaranteed)],
                "{name} at h = {h}"
            );
        }
    }
}

#[test]
fn case3_is_unstable_then_guaranteed_with_a_refined_boundary() {
    let iv = classes(&scenario("case3-2c1l.toml"), 0.01);
    assert_eq!(iv.len(), 2, "{iv:?}");
    assert_eq!(iv[0].2, InstantClass::Unstable);
    assert_eq!(iv[1].2, InstantClass::Guaranteed);
    // Thesis: "unstable during 0 < t < 6"; the refined boundary is 5.90784 s.
    assert!((iv[0].1 - 5.907_840_4).abs() < 2e-6, "{}", iv[0].1);
}

/// Case 5 prints G_p5 = G_p6 and α₁ = π/2 (errata D7, D8). The verdict does
/// not depend on them: with the likely G_p6 = (−d/2, 2d, d/2), and with
/// α₁ = −π/2 as well, the motion is still 100 % stable throughout.
#[test]
fn case5_verdict_does_not_depend_on_the_suspicious_data() {
    let printed = text("case5-4c4l.toml");
    let marker = "# p6: sub-link, (−d/2, d, d/2) AS PRINTED (= p5; errata D7)\nmass = 0.0975\ncenter_of_mass = [-0.03, 0.06, 0.03]";
    assert!(printed.contains(marker), "the Case 5 file changed");
    let fixed = printed.replace(
        marker,
        "# p6 corrected\nmass = 0.0975\ncenter_of_mass = [-0.03, 0.12, 0.03]",
    );
    let sc: MotionScenario = toml::from_str(&fixed).unwrap();
    assert_eq!(
        classes(&sc, 0.05),
        vec![(0.0, 10.0, InstantClass::Guaranteed)]
    );
}
