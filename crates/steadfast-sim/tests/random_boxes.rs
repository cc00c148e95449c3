//! Random single-box scenarios, classed by the analysis as tips (V_N empty),
//! slides (potentially unstable, V_N non-empty) or holds (guaranteed), each
//! kept only when its class survives ±20 % changes of μ, of the horizontal
//! loads and of the mass-centre offset (clear of the boundary). rapier must
//! move the first two and keep the third: agreement ≥ 97 %, every
//! disagreement explained in docs/simulate.md.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::loads::PointForce;
use steadfast::scenario::{LoadsSpec, Scenario};
use steadfast::stability::{guaranteed_stability, potential_stability};
use steadfast::{Contact, FrictionModel};
use steadfast_sim::{simulate_static, Outcome, SimSettings};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Class {
    Tips,
    Slides,
    Holds,
    Partial,
}

/// A box on n ground contacts around the origin.
#[derive(Clone, Debug)]
struct Case {
    points: Vec<[f64; 2]>,
    mu: f64,
    mass: f64,
    com: [f64; 3],
    /// Horizontal force at the mass centre, N.
    force: [f64; 2],
    /// Moment about z, N·m.
    torque: f64,
}

impl Case {
    fn scenario(&self, mu_scale: f64, load_scale: f64, offset_scale: f64) -> Scenario {
        let c = |p: &[f64; 2]| Contact {
            position: [p[0], p[1], 0.0],
            normal: [0.0, 0.0, 1.0],
            mu: None,
            tangent: None,
        };
        Scenario {
            name: None,
            description: None,
            mu: self.mu * mu_scale,
            friction: FrictionModel::Cone,
            reference_point: None,
            h_s: None,
            contacts: self.points.iter().map(c).collect(),
            loads: Some(LoadsSpec {
                mass: Some(self.mass),
                weight: None,
                center_of_mass: [
                    self.com[0] * offset_scale,
                    self.com[1] * offset_scale,
                    self.com[2],
                ],
                gravity: None,
                forces: vec![PointForce {
                    force: [self.force[0] * load_scale, self.force[1] * load_scale, 0.0],
                    point: [
                        self.com[0] * offset_scale,
                        self.com[1] * offset_scale,
                        self.com[2],
                    ],
                }],
                moments: vec![[0.0, 0.0, self.torque * load_scale]],
                com_acceleration: None,
                angular_momentum_rate: None,
            }),
            reaction: None,
        }
    }
}

fn class(s: &Scenario) -> Class {
    let problem = s.problem().unwrap();
    let r = s.reaction(&problem).unwrap();
    let g = guaranteed_stability(&problem, &r).unwrap();
    if g.tips() {
        return Class::Tips;
    }
    let p = potential_stability(&problem, &r);
    if p.is_unstable() {
        Class::Slides
    } else if p.is_stable() && g.is_guaranteed() {
        Class::Holds
    } else {
        Class::Partial
    }
}

/// The class, if every ±20 % perturbation keeps it.
fn clear_class(case: &Case) -> Option<Class> {
    let c = class(&case.scenario(1.0, 1.0, 1.0));
    if c == Class::Partial {
        return None;
    }
    let perturbed = [
        (0.8, 1.0, 1.0),
        (1.2, 1.0, 1.0),
        (1.0, 0.8, 1.0),
        (1.0, 1.2, 1.0),
        (1.0, 1.0, 0.8),
        (1.0, 1.0, 1.2),
    ];
    perturbed
        .iter()
        .all(|&(m, l, o)| class(&case.scenario(m, l, o)) == c)
        .then_some(c)
}

fn random_case(rng: &mut StdRng) -> Case {
    let n = rng.random_range(4..=8);
    // A footprint: n points at increasing angles, radii 3–8 cm.
    let mut angles: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    let points: Vec<[f64; 2]> = angles
        .iter()
        .map(|a| {
            let r = rng.random_range(0.03..0.08);
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let mu = rng.random_range(0.1..0.8);
    let mass = rng.random_range(0.2..2.0);
    let w = mass * 9.80665;
    // The mass centre: near the middle, or beyond a contact (outside).
    let k = rng.random_range(0..n);
    let s = if rng.random_bool(0.3) {
        rng.random_range(1.2..1.8)
    } else {
        rng.random_range(0.0..0.4)
    };
    let com = [
        points[k][0] * s,
        points[k][1] * s,
        rng.random_range(0.01..0.06),
    ];
    // Horizontal force and torque: none, small or large against friction.
    let f = match rng.random_range(0..3) {
        0 => 0.0,
        1 => rng.random_range(0.0..0.5) * mu * w,
        _ => rng.random_range(1.3..2.5) * mu * w,
    };
    let phi = rng.random_range(0.0..std::f64::consts::TAU);
    let torque = match rng.random_range(0..3) {
        0 => 0.0,
        1 => rng.random_range(-0.3..0.3) * mu * w * 0.03,
        _ => {
            rng.random_range(1.5..3.0)
                * mu
                * w
                * 0.08
                * if rng.random_bool(0.5) { 1.0 } else { -1.0 }
        }
    };
    Case {
        points,
        mu,
        mass,
        com,
        force: [f * phi.cos(), f * phi.sin()],
        torque,
    }
}

#[test]
fn random_boxes_agree_with_the_analysis() {
    let mut rng = StdRng::seed_from_u64(14);
    let settings = SimSettings {
        duration: 0.5,
        ..SimSettings::default()
    };
    let mut counts = [0usize; 3];
    let (mut judged, mut agreed) = (0usize, 0usize);
    let mut disagreements = Vec::new();
    let mut drawn = 0;
    while judged < 240 {
        drawn += 1;
        assert!(drawn < 20_000, "too few clear cases");
        let case = random_case(&mut rng);
        let Some(c) = clear_class(&case) else {
            continue;
        };
        let idx = match c {
            Class::Tips => 0,
            Class::Slides => 1,
            _ => 2,
        };
        // Balance the classes: at most 100 of each.
        if counts[idx] >= 100 {
            continue;
        }
        counts[idx] += 1;
        let sim = simulate_static(&case.scenario(1.0, 1.0, 1.0), &settings).unwrap();
        let want = if c == Class::Holds {
            Outcome::Stayed
        } else {
            Outcome::Moved
        };
        judged += 1;
        if sim.outcome == want {
            agreed += 1;
        } else {
            disagreements.push((
                c,
                case,
                sim.max_displacement_m,
                sim.max_rotation_deg,
                sim.max_tilt_deg,
            ));
        }
    }
    for d in &disagreements {
        eprintln!("disagreement: {d:?}");
    }
    eprintln!(
        "tips {}, slides {}, holds {}; agreement {agreed}/{judged}",
        counts[0], counts[1], counts[2]
    );
    assert!(counts.iter().all(|&c| c >= 40), "{counts:?}");
    assert!(agreed * 100 >= judged * 97, "{agreed}/{judged}");
}
