//! Properties that guard whole classes of defect, each on ≥ 10⁴ cases
//! (docs/reliability.md, "Property tests"):
//! - the same answer wherever the scene stands: every shipped scenario kind
//!   (static thesis files under any rotation, so on tilted planes too;
//!   I-Cubes motion with `contacts = "hull"`; a URDF robot with
//!   `contacts = "geometry"`) moved by up to 1e8 m and turned;
//! - the same load, any spelling: `[loads]` or `[reaction]`, about any O;
//! - tiny perturbations of a load with a margin of at least 1 % are
//!   decided, the same way;
//! - a non-finite number anywhere in a scenario file is an error or an
//!   unknown, never a verdict of stable.

use crate::motion_support;

use crate::common::{apply, random_instance, rng, rotation};
use rand::rngs::StdRng;
use rand::Rng;
use steadfast::contact::FrictionModel;
use steadfast::fast::EdgeSimplex;
use steadfast::loads::{PointForce, STANDARD_GRAVITY};
use steadfast::motion::{
    AnalysisOptions, ClassInterval, Complete, ContactsSpec, InstantClass, MotionScenario,
};
use steadfast::scenario::{LoadsSpec, ReactionSpec, Scenario};
use steadfast::stability::{
    guaranteed_stability, mu_min, percentage_stability, potential_stability, robustness_margin,
    Margin, MuMin, PercentageOptions, Verdict,
};

type Mat = [[f64; 3]; 3];

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn unit_vector(g: &mut StdRng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = [0; 3].map(|_| g.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

/// A shift of log-uniform length in [1e-3, 1e8] m along a random direction
/// (horizontal when `ground` is set: the ground plane stays z = 0).
fn shift(g: &mut StdRng, ground: bool) -> [f64; 3] {
    let len = 10f64.powf(g.random_range(-3.0..8.0));
    let mut d = unit_vector(g);
    if ground {
        d[2] = 0.0;
        let n = d[0].hypot(d[1]).max(1e-9);
        d = [d[0] / n, d[1] / n, 0.0];
    }
    d.map(|x| x * len)
}

fn label(v: &Verdict) -> Option<bool> {
    match v {
        Verdict::Stable { .. } => Some(true),
        Verdict::Unstable { .. } => Some(false),
        Verdict::Unknown { .. } => None,
    }
}

/// A static scenario turned by `r` and moved by `t`, loads and all (the
/// gravity turns with it, so the physics is the same).
fn moved(sc: &Scenario, r: &Mat, t: [f64; 3]) -> Scenario {
    let mut m = sc.clone();
    let first = sc.contacts[0].position;
    for c in &mut m.contacts {
        // The pyramid's t₁ turns too (by default world x on the tangent
        // plane, which would stay put and turn the pyramid under the body).
        let t1 = c.tangent.unwrap_or_else(|| default_tangent(c.normal));
        c.position = add(apply(r, c.position), t);
        c.normal = apply(r, c.normal);
        c.tangent = Some(apply(r, t1));
    }
    // O turns and moves with the scene (it defaults to the first contact).
    m.reference_point = Some(add(apply(r, sc.reference_point.unwrap_or(first)), t));
    if let Some(l) = &mut m.loads {
        l.center_of_mass = add(apply(r, l.center_of_mass), t);
        l.gravity = Some(apply(r, l.gravity.unwrap_or([0.0, 0.0, -STANDARD_GRAVITY])));
        for f in &mut l.forces {
            f.force = apply(r, f.force);
            f.point = add(apply(r, f.point), t);
        }
        l.moments = l.moments.iter().map(|v| apply(r, *v)).collect();
        l.com_acceleration = l.com_acceleration.map(|v| apply(r, v));
        l.angular_momentum_rate = l.angular_momentum_rate.map(|v| apply(r, v));
    }
    if let Some(re) = &mut m.reaction {
        re.force = apply(r, re.force);
        re.moment = apply(r, re.moment);
    }
    m
}

/// The default t₁ of a contact: world x on its tangent plane (y when x is
/// normal to it).
fn default_tangent(n: [f64; 3]) -> [f64; 3] {
    let nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let n = n.map(|x| x / nn);
    for e in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        let d = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
        let w = [e[0] - d * n[0], e[1] - d * n[1], e[2] - d * n[2]];
        let nw = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        if nw > 1e-6 {
            return w.map(|x| x / nw);
        }
    }
    unreachable!("x or y is not parallel to a unit normal")
}

const STATIC: [&str; 3] = ["case1-torque.toml", "fig4-7.toml", "case6-two-face.toml"];

#[test]
fn static_verdicts_mu_min_guaranteed_and_ps_are_the_same_anywhere_and_in_any_attitude() {
    let mut g = rng(8181);
    let bases: Vec<Scenario> = STATIC
        .iter()
        .map(|n| toml::from_str(&motion_support::text(n)).unwrap())
        .collect();
    let reference: Vec<_> = bases
        .iter()
        .map(|sc| {
            let p = sc.problem().unwrap();
            let r = sc.reaction(&p).unwrap();
            let v = label(&EdgeSimplex::new().verdict(&p, &r));
            let m = mu_min(&p, &r);
            let gs = guaranteed_stability(&p, &r).ok().map(|x| x.is_guaranteed());
            let ps = percentage_stability(&p, &r, &PercentageOptions::default())
                .ok()
                .and_then(|x| x.value);
            (v, m, gs, ps, p.lever())
        })
        .collect();
    let (mut cases, mut undecided) = (0, 0);
    let mut lp = EdgeSimplex::new();
    for k in 0..10_000 {
        let which = k % bases.len();
        let rot = rotation(
            unit_vector(&mut g),
            g.random_range(0.0..std::f64::consts::TAU),
        );
        let t = shift(&mut g, false);
        let sc = moved(&bases[which], &rot, t);
        let (v0, m0, g0, ps0, l) = &reference[which];
        let p = sc.problem().unwrap();
        let r = sc.reaction(&p).unwrap();
        let far = t.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        // What coordinates at that distance still carry, per unit of L.
        let carried = 16.0 * f64::EPSILON * far / l;
        cases += 1;
        match label(&lp.verdict(&p, &r)) {
            None => undecided += 1,
            v => assert_eq!(v, *v0, "{} turned, moved by {t:?}", STATIC[which]),
        }
        if k % 10 == 0 {
            match (mu_min(&p, &r), m0) {
                (MuMin::Value(a), MuMin::Value(b)) => assert!(
                    (a - b).abs() <= (1e-6 + 1e3 * carried) * b.max(1e-9),
                    "{} moved by {t:?}: μ_min {a} vs {b}",
                    STATIC[which]
                ),
                (a, b) => assert_eq!(&a, b, "{} moved by {t:?}", STATIC[which]),
            }
            let gs = guaranteed_stability(&p, &r).ok().map(|x| x.is_guaranteed());
            assert_eq!(gs, *g0, "{} moved by {t:?}: guaranteed", STATIC[which]);
        }
        if k % 50 == 0 {
            let ps = percentage_stability(&p, &r, &PercentageOptions::default())
                .ok()
                .and_then(|x| x.value);
            match (ps, ps0) {
                (Some(a), Some(b)) => assert!(
                    (a - b).abs() <= (1e-9 + 1e3 * carried) * b.max(1.0),
                    "{} moved by {t:?}: PS {a} vs {b}",
                    STATIC[which]
                ),
                (a, b) => assert_eq!(a, *b, "{} moved by {t:?}", STATIC[which]),
            }
        }
    }
    eprintln!("{cases} moved scenes, {undecided} undecided");
    assert!(undecided <= cases / 100, "{undecided} undecided of {cases}");
}

fn same_intervals(a: &[ClassInterval], b: &[ClassInterval], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: {a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x.class, y.class, "{what}: {a:?} vs {b:?}");
        assert!(
            (x.from - y.from).abs() <= tol && (x.to - y.to).abs() <= tol,
            "{what}: {a:?} vs {b:?}"
        );
    }
}

fn case3_hull(phi: f64, t: [f64; 3]) -> Vec<ClassInterval> {
    let mut sc: MotionScenario = motion_support::scenario("case3-2c1l.toml");
    sc.contacts = ContactsSpec::Hull;
    sc.discretisation.h = Some(1.0);
    let rot = rotation([0.0, 0.0, 1.0], phi);
    let passive = &mut sc.robot.passive;
    passive.origin = add(apply(&rot, passive.origin), t);
    passive.theta += phi;
    for b in &mut passive.bodies {
        b.center_of_mass = add(apply(&rot, b.center_of_mass), t);
    }
    let model = sc
        .build()
        .unwrap_or_else(|e| panic!("φ = {phi}, {t:?}: {e}"));
    let a = model
        .analyze(&Complete::default(), &AnalysisOptions::default())
        .unwrap();
    a.intervals().to_vec()
}

/// The URDF snake turned and moved (the `urdf` feature: on in the workspace).
#[cfg(feature = "urdf")]
fn snake(phi: f64, t: [f64; 3]) -> Vec<ClassInterval> {
    use steadfast::urdf::UrdfMotionScenario;
    let dir = motion_support::path("../urdf/snake");
    let text = std::fs::read_to_string(dir.join("lift-head.toml")).unwrap();
    let urdf = std::fs::read_to_string(dir.join("snake5.urdf")).unwrap();
    let mut sc: UrdfMotionScenario = toml::from_str(&text).unwrap();
    sc.discretisation.h = Some(0.1);
    let rot = rotation([0.0, 0.0, 1.0], phi);
    sc.robot.base_xyz = add(apply(&rot, sc.robot.base_xyz), t);
    sc.robot.base_rpy[2] += phi;
    let model = sc
        .build(&urdf)
        .unwrap_or_else(|e| panic!("φ = {phi}, {t:?}: {e}"));
    model
        .analyze(&Complete::default(), &AnalysisOptions::default())
        .unwrap()
        .intervals()
        .to_vec()
}

#[test]
fn motion_intervals_are_the_same_anywhere_and_facing_any_way() {
    let mut g = rng(9292);
    let base3 = case3_hull(0.0, [0.0; 3]);
    #[cfg(feature = "urdf")]
    let base_snake = snake(0.0, [0.0; 3]);
    assert!(base3.len() >= 2);
    for k in 0..60 {
        let phi = g.random_range(-3.2..3.2);
        let t = shift(&mut g, true);
        let far = t[0].abs().max(t[1].abs());
        // The refinement tolerance (1e-6 s), and what positions at that
        // distance still carry.
        let tol = 2e-6 + 1e-12 * far;
        if k % 2 == 0 {
            same_intervals(
                &case3_hull(phi, t),
                &base3,
                tol,
                &format!("Case 3, φ = {phi}, {t:?}"),
            );
        } else {
            #[cfg(feature = "urdf")]
            same_intervals(
                &snake(phi, t),
                &base_snake,
                tol,
                &format!("snake, φ = {phi}, {t:?}"),
            );
        }
    }
}

/// Random loads on a random problem: a mass at a CoM, 0–2 forces at
/// points, 0–1 torque, about a random O up to 1e7 m away.
fn random_loads(g: &mut StdRng) -> LoadsSpec {
    LoadsSpec {
        mass: Some(g.random_range(0.1..10.0)),
        weight: None,
        center_of_mass: [
            g.random_range(-0.02..0.12),
            g.random_range(-0.02..0.12),
            g.random_range(0.0..0.2),
        ],
        gravity: None,
        forces: (0..g.random_range(0..3))
            .map(|_| PointForce {
                force: [0; 3].map(|_| g.random_range(-3.0..3.0)),
                point: [0; 3].map(|_| g.random_range(0.0..0.1)),
            })
            .collect(),
        moments: (0..g.random_range(0..2))
            .map(|_| [0; 3].map(|_| g.random_range(-0.1..0.1)))
            .collect(),
        // Half of them held in motion: a CoM acceleration and an angular
        // momentum rate.
        com_acceleration: g
            .random_bool(0.5)
            .then(|| [0; 3].map(|_| g.random_range(-3.0..3.0))),
        angular_momentum_rate: g
            .random_bool(0.5)
            .then(|| [0; 3].map(|_| g.random_range(-0.1..0.1))),
    }
}

#[test]
fn the_same_load_as_loads_or_as_a_reaction_about_any_point_gives_the_same_verdict() {
    let mut g = rng(7373);
    let (mut decided, mut undecided) = (0, 0);
    let mut lp = EdgeSimplex::new();
    for k in 0..10_000 {
        let (p, _) = random_instance(&mut g, FrictionModel::Pyramid { faces: 4 });
        let contacts: Vec<_> = p
            .contacts()
            .frames()
            .iter()
            .map(|f| steadfast::Contact {
                position: f.position,
                normal: f.normal,
                mu: Some(f.mu),
                tangent: Some(f.t1),
            })
            .collect();
        let o = add(
            [0.05, 0.05, 0.0],
            unit_vector(&mut g).map(|x| x * 10f64.powf(g.random_range(-2.0..7.0))),
        );
        let loads = random_loads(&mut g);
        let with_loads = Scenario {
            name: None,
            description: None,
            mu: 0.5,
            friction: FrictionModel::Pyramid { faces: 4 },
            reference_point: Some(o),
            h_s: None,
            contacts,
            loads: Some(loads.clone()),
            reaction: None,
        };
        // The wrench typed in by hand about O: F_R = −Σ F, M_O = −Σ (x − O) × F − Σ τ.
        let m = loads.mass.unwrap();
        // The d'Alembert force −m a at the CoM, with the weight.
        let a = loads.com_acceleration.unwrap_or([0.0; 3]);
        let mut forces = vec![(
            [-m * a[0], -m * a[1], -m * (STANDARD_GRAVITY + a[2])],
            loads.center_of_mass,
        )];
        forces.extend(loads.forces.iter().map(|f| (f.force, f.point)));
        let (mut fr, mut mo) = ([0.0; 3], [0.0; 3]);
        for (f, x) in forces {
            let d = [x[0] - o[0], x[1] - o[1], x[2] - o[2]];
            let c = [
                d[1] * f[2] - d[2] * f[1],
                d[2] * f[0] - d[0] * f[2],
                d[0] * f[1] - d[1] * f[0],
            ];
            for i in 0..3 {
                fr[i] -= f[i];
                mo[i] -= c[i];
            }
        }
        for t in &loads.moments {
            for i in 0..3 {
                mo[i] -= t[i];
            }
        }
        // M_O = L̇ − Σ moments of the loads.
        for (i, l) in loads
            .angular_momentum_rate
            .unwrap_or([0.0; 3])
            .iter()
            .enumerate()
        {
            mo[i] += l;
        }
        let mut with_reaction = with_loads.clone();
        with_reaction.loads = None;
        with_reaction.reaction = Some(ReactionSpec {
            force: fr,
            moment: mo,
        });
        let verdict = |sc: &Scenario, lp: &mut EdgeSimplex| {
            let p = sc.problem().unwrap();
            let r = sc.reaction(&p).unwrap();
            label(&lp.verdict(&p, &r))
        };
        let (a, b) = (
            verdict(&with_loads, &mut lp),
            verdict(&with_reaction, &mut lp),
        );
        match (a, b) {
            (Some(x), Some(y)) => {
                assert_eq!(x, y, "instance {k}: O = {o:?}");
                decided += 1;
            }
            _ => undecided += 1,
        }
    }
    eprintln!("{decided} decided pairs, {undecided} with an unknown");
    assert!(undecided <= 100, "{undecided} undecided");
}

#[test]
fn tiny_perturbations_of_a_load_with_a_one_percent_margin_are_decided_alike() {
    let mut g = rng(6464);
    let mut lp = EdgeSimplex::new();
    let (mut perturbed, mut bases) = (0, 0);
    while perturbed < 10_000 {
        let model = [
            FrictionModel::Pyramid { faces: 4 },
            FrictionModel::Pyramid { faces: 6 },
            FrictionModel::Cone,
        ][bases % 3];
        let (p, r) = random_instance(&mut g, model);
        let v = potential_stability(&p, &r);
        let Margin::Value(m) = robustness_margin(&p, &r, &v) else {
            continue;
        };
        let Some(want) = label(&v) else { continue };
        if m.abs() < 0.01 {
            continue;
        }
        bases += 1;
        let s = steadfast::stability::potential::load_scale(&p, &r);
        let l = p.lever();
        for _ in 0..5 {
            let mut w = r.as_array();
            let k = g.random_range(0..6);
            let rel = 10f64.powf(g.random_range(-15.0..-7.0)) * [1.0, -1.0][g.random_range(0..2)];
            let unit = if k < 3 { s } else { s * l };
            w[k] += rel * w[k].abs().max(unit);
            let q = steadfast::GroundReaction::new([w[0], w[1], w[2]], [w[3], w[4], w[5]]).unwrap();
            for (which, got) in [
                ("fast", label(&lp.verdict(&p, &q))),
                ("clarabel", label(&potential_stability(&p, &q))),
            ] {
                assert_eq!(
                    got,
                    Some(want),
                    "{which}: margin {m}, component {k} moved by {rel:e}\n{p:?}\n{q:?}"
                );
            }
            perturbed += 1;
        }
    }
    eprintln!("{perturbed} perturbations of {bases} loads");
}

/// Every numeric literal of a TOML text outside comments, as byte ranges.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        let b = code.as_bytes();
        let mut i = 0;
        while i < b.len() {
            let starts = (b[i].is_ascii_digit() || b[i] == b'-')
                && (i == 0
                    || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.'));
            if starts && b[i..].iter().take(2).any(|c| c.is_ascii_digit()) {
                let mut j = i + 1;
                while j < b.len() && (b[j].is_ascii_digit() || b"._eE+-".contains(&b[j])) {
                    j += 1;
                }
                // Inside a string (a name, a file) is not a number.
                let quotes = code[..i].matches('"').count();
                if quotes % 2 == 0 {
                    out.push((offset + i, offset + j));
                }
                i = j;
            } else {
                i += 1;
            }
        }
        offset += line.len();
    }
    out
}

#[test]
fn a_non_finite_number_anywhere_is_an_error_or_unknown_never_stable() {
    let mut g = rng(5151);
    let statics: Vec<String> = STATIC.iter().map(|n| motion_support::text(n)).collect();
    let motions: Vec<String> = motion_support::CASES
        .iter()
        .map(|n| motion_support::text(n))
        .collect();
    let (mut errors, mut answered) = (0, 0);
    let mut cases = 0;
    while cases < 10_000 {
        let motion = cases % 4 == 3;
        let text = if motion {
            &motions[g.random_range(0..motions.len())]
        } else {
            &statics[g.random_range(0..statics.len())]
        };
        let spots = numbers(text);
        let (a, b) = spots[g.random_range(0..spots.len())];
        let bad = ["nan", "inf", "-inf", "+nan"][g.random_range(0..4)];
        let mutated = format!("{}{bad}{}", &text[..a], &text[b..]);
        cases += 1;
        if motion {
            let Ok(sc) = toml::from_str::<MotionScenario>(&mutated) else {
                errors += 1;
                continue;
            };
            let Ok(model) = sc.build() else {
                errors += 1;
                continue;
            };
            let a = model.analyze(&Complete::default(), &AnalysisOptions::default());
            if let Ok(a) = a {
                answered += 1;
                for i in a.steps() {
                    let finite = i.reaction.as_array().iter().all(|x| x.is_finite());
                    assert!(
                        finite
                            || matches!(i.class(), InstantClass::Unstable | InstantClass::Unknown),
                        "a non-finite load classed {:?} at t = {}:\n{mutated}",
                        i.class(),
                        i.t
                    );
                }
            } else {
                errors += 1;
            }
        } else {
            let Ok(sc) = toml::from_str::<Scenario>(&mutated) else {
                errors += 1;
                continue;
            };
            let (Ok(p), Ok(r)) = (sc.problem(), sc.problem().and_then(|p| sc.reaction(&p))) else {
                errors += 1;
                continue;
            };
            answered += 1;
            let v = potential_stability(&p, &r);
            assert!(!v.is_stable(), "stable with a non-finite input:\n{mutated}");
        }
    }
    eprintln!("{cases} mutated files: {errors} errors, {answered} answered (never stable)");
}
