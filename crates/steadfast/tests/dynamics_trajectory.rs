//! Sampled trajectories: linear and natural cubic interpolation.
#![allow(clippy::needless_range_loop)] // index loops read like the matrix algebra

use steadfast::dynamics::{Interpolation, Quintic, SampledTrajectory, Trajectory};

#[test]
fn linear_interpolation() {
    let s = SampledTrajectory::new(&[(0.0, 0.0), (1.0, 2.0), (3.0, 0.0)], Interpolation::Linear)
        .unwrap();
    let j = s.eval(0.5);
    assert_eq!((j.q, j.qd, j.qdd), (1.0, 2.0, 0.0));
    let j = s.eval(2.0);
    assert_eq!((j.q, j.qd, j.qdd), (1.0, -1.0, 0.0));
    assert_eq!(s.eval(-1.0).q, 0.0);
    assert_eq!(s.eval(5.0).qd, 0.0);
}

#[test]
fn cubic_spline_reproduces_samples_and_is_smooth() {
    let q = Quintic::new(0.0, 1.0, 1.0).unwrap();
    let samples: Vec<(f64, f64)> = (0..=100)
        .map(|k| k as f64 / 100.0)
        .map(|t| (t, q.eval(t).q))
        .collect();
    let s = Trajectory::from(SampledTrajectory::new(&samples, Interpolation::Cubic).unwrap());
    for &(t, v) in &samples[..100] {
        assert!((s.eval(t).q - v).abs() < 1e-14);
    }
    // A dense spline of the quintic follows its rate and acceleration.
    for k in 1..20 {
        let t = 0.05 * k as f64 + 0.003;
        let (a, b) = (s.eval(t), q.eval(t));
        assert!((a.q - b.q).abs() < 1e-7, "q at {t}");
        assert!((a.qd - b.qd).abs() < 1e-4, "qd at {t}");
        assert!((a.qdd - b.qdd).abs() < 2e-2, "qdd at {t}");
    }
    // Continuity of q̇ and q̈ across a knot.
    let (l, r) = (s.eval(0.5 - 1e-12), s.eval(0.5 + 1e-12));
    assert!((l.qd - r.qd).abs() < 1e-8 && (l.qdd - r.qdd).abs() < 1e-6);
}

#[test]
fn trajectory_spec_builds_both_kinds() {
    use steadfast::dynamics::TrajectorySpec;
    let q = TrajectorySpec::Quintic {
        q0: 0.0,
        qf: 1.0,
        t_f: 2.0,
    }
    .build()
    .unwrap();
    assert_eq!(q.eval(2.0).q, 1.0);
    let s = TrajectorySpec::Samples {
        samples: vec![[0.0, 0.0], [1.0, 1.0]],
        interpolation: Interpolation::Linear,
    };
    assert_eq!(s.build().unwrap().eval(0.5).q, 0.5);
    let bad = TrajectorySpec::Samples {
        samples: vec![[1.0, 0.0], [0.0, 1.0]],
        interpolation: Interpolation::Cubic,
    };
    assert_eq!(bad.build().unwrap_err().field(), "samples[1].t");
}
