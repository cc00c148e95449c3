//! Scale-invariant evidence: on random instances with μ from 1e-9
//! to 1e-2 and loads from 1e-6 to 1e9 N, the inscribed pyramid is never
//! looser than the cone and the cone never looser than the outer pyramid,
//! in verdicts and in μ_min; verdicts, PS and a motion's class boundaries do
//! not change when the whole scene moves by up to 1e7 m or turns.
//!
//! Verdicts come from the fast path (its evidence re-checked; clarabel
//! answers where it cannot), and a subset is checked against clarabel alone.

use crate::motion_support;

use crate::common::{apply, rng, rotation};
use rand::rngs::StdRng;
use rand::Rng;
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::EdgeSimplex;
use steadfast::motion::{AnalysisOptions, Complete, ContactsSpec};
use steadfast::scenario::Scenario;
use steadfast::stability::{percentage_stability, potential_stability, PercentageOptions, Verdict};
use steadfast::GroundReaction;

fn label(v: &Verdict) -> Option<bool> {
    match v {
        Verdict::Stable { .. } => Some(true),
        Verdict::Unstable { .. } => Some(false),
        Verdict::Unknown { .. } => None,
    }
}

fn log_uniform(g: &mut StdRng, lo: f64, hi: f64) -> f64 {
    (g.random_range(lo.ln()..hi.ln())).exp()
}

/// A random ill-scaled instance: 3–8 contacts in a square of side 1 mm to
/// 100 m (a quarter with tilted normals and heights), one μ in
/// [1e-9, 1e-2], a load of 1e-6 to 1e9 N whose tangential part is up to 1.5
/// times what friction can give and whose centre of pressure wanders a
/// little outside the contacts.
fn instance(
    g: &mut StdRng,
    model: FrictionModel,
    planar: bool,
) -> (ContactProblem, GroundReaction) {
    loop {
        let side = log_uniform(g, 1e-3, 1e2);
        let n = g.random_range(3..=8);
        let tilted = !planar && g.random_bool(0.25);
        let contacts: Vec<Contact> = (0..n)
            .map(|_| {
                let mut c =
                    Contact::ground([g.random_range(0.0..side), g.random_range(0.0..side), 0.0]);
                if tilted {
                    c.position[2] = g.random_range(-0.3..0.3) * side;
                    c.normal = [g.random_range(-0.5..0.5), g.random_range(-0.5..0.5), 1.0];
                }
                c
            })
            .collect();
        let mu = log_uniform(g, 1e-9, 1e-2);
        let Ok(set) = ContactSet::new(&contacts, mu) else {
            continue;
        };
        // A line or point support has no V_N chart; these draws want an area.
        if set.support() != steadfast::Support::Area {
            continue;
        }
        let fz = log_uniform(g, 1e-6, 1e9);
        let ft = g.random_range(0.0..1.5) * mu * fz;
        let phi = g.random_range(0.0..std::f64::consts::TAU);
        let c = set.centroid();
        let l = set.length();
        let (cx, cy) = (
            c[0] + g.random_range(-0.6..0.6) * l,
            c[1] + g.random_range(-0.6..0.6) * l,
        );
        let force = [ft * phi.cos(), ft * phi.sin(), fz];
        let torsion = g.random_range(-0.5..0.5) * ft * l;
        // M about the world origin of a force at (cx, cy, 0) plus a torsion.
        let moment = [cy * fz, -cx * fz, cx * force[1] - cy * force[0] + torsion];
        let r = GroundReaction::new(force, moment).unwrap();
        let p = ContactProblem::new(set, model)
            .with_origin([0.0; 3])
            .unwrap();
        return (p, r);
    }
}

#[test]
fn inscribed_implies_cone_implies_outer_on_a_hundred_thousand_ill_scaled_instances() {
    let mut g = rng(9);
    let mut lp = EdgeSimplex::new();
    let (mut stable, mut unstable, mut unknown) = (0usize, 0usize, 0usize);
    const N: usize = 100_000;
    for k in 0..N {
        let faces = [4, 6, 8, 12][k % 4];
        let (cone, r) = instance(&mut g, FrictionModel::Cone, false);
        let inner = cone.with_model(FrictionModel::Pyramid { faces });
        let outer = cone.with_model(FrictionModel::Outer { faces });
        let vi = label(&lp.verdict(&inner, &r));
        let vc = label(&lp.verdict(&cone, &r));
        let vo = label(&lp.verdict(&outer, &r));
        for v in [vi, vc, vo] {
            match v {
                Some(true) => stable += 1,
                Some(false) => unstable += 1,
                None => unknown += 1,
            }
        }
        let ctx = || format!("instance {k} (pyramid:{faces}): {cone:?} {r:?}");
        if vi == Some(true) {
            assert_ne!(
                vc,
                Some(false),
                "inscribed stable, cone unstable: {}",
                ctx()
            );
        }
        if vc == Some(true) {
            assert_ne!(vo, Some(false), "cone stable, outer unstable: {}", ctx());
        }
        if vi == Some(true) {
            assert_ne!(
                vo,
                Some(false),
                "inscribed stable, outer unstable: {}",
                ctx()
            );
        }
    }
    eprintln!(
        "stable {stable}, unstable {unstable}, unknown {unknown} of {}",
        3 * N
    );
    assert!(
        stable > 3 * N / 5 / 2 && unstable > 3 * N / 5 / 2,
        "both verdicts occur"
    );
    assert!(unknown <= 3 * N / 100, "{unknown} unknown verdicts");
}

#[test]
fn fast_verdicts_agree_with_clarabel_on_ill_scaled_instances() {
    let mut g = rng(10);
    let mut lp = EdgeSimplex::new();
    let mut decided = 0;
    for k in 0..3_000 {
        let model = [
            FrictionModel::Pyramid { faces: 6 },
            FrictionModel::Cone,
            FrictionModel::Outer { faces: 4 },
        ][k % 3];
        let (p, r) = instance(&mut g, model, false);
        let a = label(&lp.verdict(&p, &r));
        let b = label(&potential_stability(&p, &r));
        if let (Some(x), Some(y)) = (a, b) {
            assert_eq!(x, y, "instance {k}: {p:?} {r:?}");
            decided += 1;
        }
    }
    assert!(decided >= 2_900, "{decided} of 3000 decided by both");
}

/// `problem` with every μ replaced by `mu`.
fn at_mu(problem: &ContactProblem, mu: f64) -> ContactProblem {
    ContactProblem::new(problem.contacts().with_common_mu(mu), problem.model())
        .with_origin(problem.origin())
        .unwrap()
}

/// A certified bracket of μ_min: unstable (certificate re-checked) at `lo`,
/// stable (witness re-checked) at `hi`.
#[derive(Clone, Copy, Debug)]
enum Bracket {
    Between {
        lo: f64,
        hi: f64,
    },
    /// Stable at μ = 0.
    Zero,
    /// Certified unstable at μ = 1e6 (the largest accepted).
    Never,
}

/// Brackets μ_min by certified fast-path verdicts: from `guess`, steps of 8
/// down or up until the verdict changes, then up to `steps` bisections in
/// log space (each halves log(hi/lo): 8^(2^-12) = 1 + 5.1e-4). None when a
/// verdict before the bisection is unknown.
fn bracket(
    lp: &mut EdgeSimplex,
    p: &ContactProblem,
    r: &GroundReaction,
    guess: f64,
    steps: usize,
) -> Option<Bracket> {
    let mut stable = |mu: f64| label(&lp.verdict(&at_mu(p, mu), r));
    // The body tips: one verdict at the largest μ says so.
    if !stable(1e6)? {
        return Some(Bracket::Never);
    }
    let (mut lo, mut hi);
    if stable(guess)? {
        hi = guess;
        lo = guess / 8.0;
        while stable(lo)? {
            hi = lo;
            lo /= 8.0;
            if lo < 1e-15 {
                return Some(if stable(0.0)? {
                    Bracket::Zero
                } else {
                    Bracket::Between { lo: 0.0, hi }
                });
            }
        }
    } else {
        lo = guess;
        hi = guess * 8.0;
        while !stable(hi)? {
            lo = hi;
            hi *= 8.0;
            if hi > 1e6 {
                hi = 1e6;
                break;
            }
        }
    }
    // An unknown verdict (a load within tolerance of the boundary, or a
    // solver that cannot give evidence) ends the bisection: the bracket so
    // far is still certified, only wider.
    for _ in 0..steps {
        let mid = (lo * hi).sqrt();
        match stable(mid) {
            Some(true) => hi = mid,
            Some(false) => lo = mid,
            None => break,
        }
    }
    Some(Bracket::Between { lo, hi })
}

/// μ_min(inscribed) ≥ μ_min(cone) ≥ μ_min(outer), and μ_min(inscribed) ≤
/// μ_min(outer)/cos²(π/N) (the inscribed pyramid contains the cone of
/// μ·cos(π/N), which contains the outer pyramid of μ·cos²(π/N)), on 3·10⁴
/// random instances, half on one plane (the decoupled case of §4.1), by
/// certified fast-path verdicts only.
///
/// Both pyramids' μ_min are bracketed to 5.1e-4 of themselves; then the cone
/// is checked at the ends: stable at the inscribed pyramid's `hi` and
/// unstable at the outer pyramid's `lo`, so lo_o < μ_min(cone) ≤ hi_i, and
/// the inscribed pyramid is stable at hi_o/cos²(π/N). A certified verdict
/// on the wrong side of any of these is a contradiction (the test fails);
/// an unknown verdict leaves the instance undecided (counted).
#[test]
fn mu_min_inscribed_at_least_cone_at_least_outer_on_thirty_thousand_instances() {
    let mut g = rng(11);
    let mut lp = EdgeSimplex::new();
    const N: usize = 30_000;
    let (mut ordered, mut undecided, mut zero, mut never) = (0usize, 0usize, 0usize, 0usize);
    let mut coarse = 0usize;
    for k in 0..N {
        let faces = [4, 6, 8, 12][k % 4];
        let (cone, r) = instance(&mut g, FrictionModel::Cone, k % 2 == 0);
        let inner = cone.with_model(FrictionModel::Pyramid { faces });
        let outer = cone.with_model(FrictionModel::Outer { faces });
        let guess = cone.contacts().frames()[0].mu;
        let ctx = || format!("instance {k} (N = {faces}): {cone:?} {r:?}");
        let (Some(bi), Some(bo)) = (
            bracket(&mut lp, &inner, &r, guess, 12),
            bracket(&mut lp, &outer, &r, guess, 12),
        ) else {
            undecided += 1;
            continue;
        };
        // A bisection stopped by an unknown verdict leaves a wider (still
        // certified) bracket: checked all the same, counted as undecided.
        let fine = |b: Bracket| match b {
            Bracket::Between { lo, hi } => hi <= lo * (1.0 + 6e-4),
            _ => true,
        };
        let mut decided = fine(bi) && fine(bo);
        if !decided {
            coarse += 1;
        }
        let mut check = |lp: &mut EdgeSimplex,
                         p: &ContactProblem,
                         mu: f64,
                         want: bool,
                         what: &str| {
            match label(&lp.verdict(&at_mu(p, mu), &r)) {
                Some(v) => assert_eq!(v, want, "{what} at μ = {mu:e}: {bi:?} {bo:?} {}", ctx()),
                None => decided = false,
            }
        };
        let cos = (std::f64::consts::PI / faces as f64).cos();
        match (bi, bo) {
            (Bracket::Between { hi: hi_i, .. }, Bracket::Between { lo: lo_o, hi: ho }) => {
                assert!(
                    hi_i > lo_o,
                    "inscribed stable below outer unstable: {}",
                    ctx()
                );
                check(
                    &mut lp,
                    &cone,
                    hi_i,
                    true,
                    "cone at the inscribed pyramid's μ_min",
                );
                check(
                    &mut lp,
                    &cone,
                    lo_o,
                    false,
                    "cone below the outer pyramid's μ_min",
                );
                check(
                    &mut lp,
                    &inner,
                    (ho / (cos * cos) * (1.0 + 1e-9)).min(1e6),
                    true,
                    "inscribed at μ_min(outer)/cos²",
                );
            }
            // Stable without friction: all three are, at μ = 0.
            (Bracket::Zero, Bracket::Zero) => {
                check(&mut lp, &cone, 0.0, true, "cone at μ = 0");
                zero += 1;
            }
            // Outer stable at μ = 0 while the inscribed needs friction: a contradiction
            // (at μ = 0 all three models are the same).
            (Bracket::Zero, _) | (_, Bracket::Zero) => {
                panic!("one model stable at μ = 0: {bi:?} {bo:?} {}", ctx())
            }
            // The body tips: no μ helps any model.
            (Bracket::Never, Bracket::Never) => {
                check(&mut lp, &cone, 1e6, false, "cone at μ = 1e6");
                never += 1;
            }
            // The inscribed pyramid may need a μ beyond 1e6 where the outer
            // does not, but not below μ_min(outer)/cos².
            (Bracket::Never, Bracket::Between { hi, .. }) => {
                assert!(
                    hi / (cos * cos) > 1e6,
                    "inscribed never stable: {bi:?} {bo:?} {}",
                    ctx()
                )
            }
            (Bracket::Between { .. }, Bracket::Never) => {
                panic!(
                    "outer never stable while inscribed is: {bi:?} {bo:?} {}",
                    ctx()
                )
            }
        }
        if decided {
            ordered += 1;
        } else {
            undecided += 1;
        }
    }
    eprintln!(
        "μ_min ordered to 6e-4 on {ordered} (of which {zero} at μ = 0, {never} never), \
         undecided on {undecided} of {N} ({coarse} with a bisection stopped by an unknown verdict)"
    );
    assert!(ordered - zero - never > N / 2, "{ordered} {zero} {never}");
    // Measured: 742 of 30 000 (684 with a bisection stopped early);
    // the unknown verdicts are at μ ≈ 1e-9 and next to the boundary (see
    // docs/reliability.md).
    assert!(undecided <= 7 * N / 100, "{undecided} of {N} undecided");
}

fn rotation_z(phi: f64) -> [[f64; 3]; 3] {
    let (s, c) = phi.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// The problem and load moved rigidly: x ↦ R·x + t, O with them.
fn moved(
    p: &ContactProblem,
    r: &GroundReaction,
    rot: &[[f64; 3]; 3],
    shift: [f64; 3],
) -> (ContactProblem, GroundReaction) {
    let contacts: Vec<Contact> = p
        .contacts()
        .frames()
        .iter()
        .map(|f| Contact {
            position: add(apply(rot, f.position), shift),
            normal: apply(rot, f.normal),
            mu: Some(f.mu),
            tangent: Some(apply(rot, f.t1)),
        })
        .collect();
    let q = ContactProblem::new(ContactSet::new(&contacts, 0.5).unwrap(), p.model())
        .with_origin(add(apply(rot, p.origin()), shift))
        .unwrap();
    let rr = GroundReaction::new(apply(rot, r.force), apply(rot, r.moment)).unwrap();
    (q, rr)
}

#[test]
fn verdicts_are_invariant_under_moving_the_scene_by_up_to_1e7_m_and_any_rotation() {
    let mut g = rng(12);
    let mut lp = EdgeSimplex::new();
    let (mut same, mut undecided) = (0, 0);
    const N: usize = 100_000;
    for k in 0..N {
        let model = [
            FrictionModel::Pyramid { faces: 4 },
            FrictionModel::Cone,
            FrictionModel::Outer { faces: 8 },
        ][k % 3];
        let (p, r) = instance(&mut g, model, false);
        let axis = [
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
            g.random_range(0.1..1.0),
        ];
        let rot = rotation(axis, g.random_range(-3.2..3.2));
        let far = log_uniform(&mut g, 1.0, 1e7);
        let dir = [
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
            g.random_range(-1.0..1.0),
        ];
        let shift = dir.map(|d| d * far);
        let (q, rr) = moved(&p, &r, &rot, shift);
        let a = label(&lp.verdict(&p, &r));
        let b = label(&lp.verdict(&q, &rr));
        match (a, b) {
            (Some(x), Some(y)) => {
                assert_eq!(
                    x,
                    y,
                    "instance {k}, shift {shift:?}: {p:?} {r:?}\n{:?}\n{:?}\n{:?}\n{:?}",
                    potential_stability(&p, &r),
                    potential_stability(&q, &rr),
                    lp.verdict(&p, &r),
                    lp.verdict(&q, &rr)
                );
                same += 1;
            }
            _ => undecided += 1,
        }
    }
    eprintln!("invariance: {same} pairs decided and equal, {undecided} undecided of {N}");
    assert!(undecided <= N / 50, "{undecided} undecided, {same} agree");
}

fn static_scenario(name: &str) -> Scenario {
    toml::from_str(&motion_support::text(name)).unwrap()
}

/// PS of a static scenario after moving it by `shift` and turning it by
/// `phi` about the vertical (PS is defined on the ground plane).
fn ps_moved(sc: &Scenario, shift: [f64; 3], phi: f64) -> f64 {
    let rot = rotation_z(phi);
    let p = sc.problem().unwrap();
    let r = sc.reaction(&p).unwrap();
    let (q, rr) = moved(&p, &r, &rot, shift);
    let ps = percentage_stability(&q, &rr, &PercentageOptions::default()).unwrap();
    assert_eq!(ps.method().label(), "exact");
    ps.value.unwrap()
}

#[test]
fn percentage_is_invariant_under_moving_the_thesis_scenes_and_turning_them() {
    for name in ["case1-torque.toml", "fig4-7.toml"] {
        let sc = static_scenario(name);
        let base = ps_moved(&sc, [0.0; 3], 0.0);
        for (shift, phi) in [
            ([1.0, 1.0, 0.0], 0.3),
            ([1e4, -1e4, 0.0], 1.1),
            ([5e6, 5e6, 0.0], -2.0),
            ([1e7, 1e7, 0.0], 2.9),
        ] {
            let ps = ps_moved(&sc, shift, phi);
            // 1e-9 relative, or what coordinates at |shift| still carry:
            // each is rounded to ulp(|shift|), i.e. 2^-52·|shift|/L of the
            // contact radius L (1.5e-8 at 5e6 m for Case 1's 0.042 m).
            let l = sc.problem().unwrap().lever();
            let carried = 10.0 * f64::EPSILON * shift[0].abs() / l;
            assert!(
                (ps - base).abs() <= (1e-9 + carried) * base.max(1.0),
                "{name} moved by {shift:?}, turned {phi}: PS {ps} vs {base}"
            );
        }
    }
}

fn case3_boundaries(shift: f64, phi: f64) -> Vec<f64> {
    let mut sc = motion_support::scenario("case3-2c1l.toml");
    sc.friction = FrictionModel::Cone;
    let rot = rotation_z(phi);
    let t = [shift, -0.5 * shift, 0.0];
    if let ContactsSpec::List(cs) = &mut sc.contacts {
        for c in cs {
            c.position = add(apply(&rot, c.position), t);
        }
    }
    let passive = &mut sc.robot.passive;
    passive.origin = add(apply(&rot, passive.origin), t);
    passive.theta += phi;
    for b in &mut passive.bodies {
        b.center_of_mass = add(apply(&rot, b.center_of_mass), t);
    }
    let model = sc.build().unwrap();
    let a = model
        .analyze(&Complete::default(), &AnalysisOptions::default())
        .unwrap();
    a.intervals().iter().map(|i| i.to).collect()
}

#[test]
fn case3_boundaries_are_invariant_under_moving_and_turning_the_robot() {
    let base = case3_boundaries(0.0, 0.0);
    assert!(base.len() >= 2, "{base:?}");
    for (shift, phi) in [(1.0, 0.7), (1e4, -1.3), (1e5, 2.2), (1e7, 0.4)] {
        let b = case3_boundaries(shift, phi);
        assert_eq!(
            b.len(),
            base.len(),
            "X = {shift}, φ = {phi}: {b:?} vs {base:?}"
        );
        for (x, y) in b.iter().zip(&base) {
            // The refinement tolerance is 1e-6 s, plus what positions at
            // that distance carry (ulp(1e7 m) = 1.9e-9 m, 3e-8 of a cube:
            // 2.9e-6 s measured at 1e7 m), as in whole_scene_properties.rs.
            assert!(
                (x - y).abs() <= 2e-6 + 1e-12 * shift,
                "X = {shift}, φ = {phi}: {b:?} vs {base:?}"
            );
        }
    }
}
