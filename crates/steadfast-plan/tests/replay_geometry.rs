//! Plans replayed in the real geometry, apart from the planner's lattice:
//! every rotation's exported motion scenario is posed by the engine's
//! forward kinematics (§5.2.1) on a grid fine enough that no point of any
//! body moves more than half of a stated ε between two poses, and at every
//! pose
//! - no two bodies (cubes d³, sub-links d_l1 × d_l2 × d_l3, §5.1.2)
//!   interpenetrate by more than ε, by a separating-axis test of this file,
//!   the two sub-links of one link excepted (they meet at J2);
//! - no body enters the ground or the step by more than ε;
//! - every attached end is on a cube face: the cube's centre lies one d
//!   beyond the end's joint along the connector, which is normal to one of
//!   the cube's faces, within ε;
//! and in every state no face carries two attached ends, and the plan ends
//! at its goal.

mod common;

use common::{depth, dot, Box3};
use steadfast::icubes::CUBE_EDGE;
use steadfast_plan::lattice::Configuration;
use steadfast_plan::moves::rotation;
use steadfast_plan::{plan, scenario_parts, Goal, PlanProblem, PlanResult};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/planning/");

/// The replay's resolution, m: 1 % of d.
const EPS: f64 = 0.01 * CUBE_EDGE;

fn load(name: &str) -> PlanProblem {
    let text = std::fs::read_to_string(format!("{ROOT}{name}")).unwrap();
    toml::from_str(&text).unwrap()
}

/// The part (cube i, or sub-link n_cubes + 2l + s) behind each posed body.
fn posed(model: &steadfast::motion::MotionModel, parts: &[usize], t: f64) -> Vec<(usize, Box3)> {
    let mut ws = model.workspace();
    let poses = model.body_poses(&mut ws, t).unwrap();
    assert_eq!(poses.len(), parts.len());
    let mut out: Vec<(usize, Box3)> = parts
        .iter()
        .zip(&poses)
        .map(|(&p, b)| (p, Box3::from_pose(b)))
        .collect();
    out.sort_by_key(|(p, _)| *p);
    out
}

/// The checks of one pose (module docs); `c` is the configuration the move
/// starts from, for which ends are attached.
fn check_pose(c: &Configuration, p: &PlanProblem, bodies: &[(usize, Box3)], what: &str) {
    let nc = c.cubes.len();
    let link_of = |part: usize| (part >= nc).then(|| (part - nc) / 2);
    for (i, (pa, a)) in bodies.iter().enumerate() {
        let low = a
            .vertices()
            .iter()
            .map(|v| v[2])
            .fold(f64::INFINITY, f64::min);
        assert!(low > -EPS, "{what}: part {pa} {low} m below the ground");
        if let Some(s) = p.terrain.step {
            let far = 1.0e3 * CUBE_EDGE;
            let top = s.height as f64 * CUBE_EDGE;
            let step = Box3 {
                c: [s.x as f64 * CUBE_EDGE + far, 0.0, top / 2.0],
                h: [far, far, top / 2.0],
                u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            };
            let e = depth(a, &step);
            assert!(e < EPS, "{what}: part {pa} {e} m into the step");
        }
        for (pb, b) in &bodies[i + 1..] {
            if link_of(*pa).is_some() && link_of(*pa) == link_of(*pb) {
                continue;
            }
            let e = depth(a, b);
            assert!(
                e < EPS,
                "{what}: parts {pa} and {pb} interpenetrate by {e} m"
            );
        }
    }
    // Each attached end on a cube face: J ± s·d/2 from its sub-link's
    // centre (s the section's axis 1, from J1 to J2 and from J2 to J3), the
    // cube's centre one d beyond along the connector (axis 3).
    for (l, k) in c.links.iter().enumerate() {
        for end in 0..2 {
            if !k.attached[end] {
                continue;
            }
            let sec = &bodies
                .iter()
                .find(|(q, _)| *q == nc + 2 * l + end)
                .unwrap()
                .1;
            let sign = if end == 0 { -1.0 } else { 1.0 };
            let n = sec.u[2];
            let face_cube: [f64; 3] = std::array::from_fn(|i| {
                sec.c[i] + sign * sec.u[0][i] * CUBE_EDGE / 2.0 + n[i] * CUBE_EDGE
            });
            let on = bodies[..nc].iter().any(|(_, q)| {
                let gap = (0..3)
                    .map(|i| (q.c[i] - face_cube[i]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                gap < EPS && q.u.iter().any(|&a| (dot(a, n).abs() - 1.0).abs() < 1e-6)
            });
            assert!(on, "{what}: link {} end {end} is on no cube face", l + 1);
        }
    }
}

/// The farthest any box vertex moves from one pose to the other, m.
fn travel(a: &[(usize, Box3)], b: &[(usize, Box3)]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|((_, x), (_, y))| {
            x.vertices()
                .into_iter()
                .zip(y.vertices())
                .map(|(p, q)| (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt())
        })
        .fold(0.0, f64::max)
}

/// The whole replay of plan `r` of problem `p`; returns the poses checked.
fn replay(file: &str, p: &PlanProblem, r: &PlanResult) -> usize {
    assert!(r.executable);
    let mut c = p.start.clone();
    let mut checked = 0;
    for (k, m) in r.moves.iter().enumerate() {
        // No face carries two attached ends.
        let mut faces = Vec::new();
        for l in &m.after.links {
            for end in 0..2 {
                if l.attached[end] {
                    let face = (l.faces()[end], [l.na, l.nb][end]);
                    assert!(
                        !faces.contains(&face),
                        "{file}, move {k}: two ends on {face:?}"
                    );
                    faces.push(face);
                }
            }
        }
        let Some(rot) = rotation(&c, &m.step) else {
            c = m.after.clone();
            continue;
        };
        let sc = m.scenario.as_ref().expect("a rotation's scenario");
        let model = sc.build().unwrap();
        let [passive, active] = scenario_parts(&c, &rot);
        let parts: Vec<usize> = passive.into_iter().chain(active).collect();
        let times: Vec<f64> = model.grid().times().collect();
        let mut prev = posed(&model, &parts, times[0]);
        check_pose(&c, p, &prev, &format!("{file}, move {k} at t = 0"));
        for w in times.windows(2) {
            // Bisect each grid interval until no vertex moves more than ε/2.
            let mut stack = vec![(w[0], w[1])];
            while let Some((t0, t1)) = stack.pop() {
                let next = posed(&model, &parts, t1);
                if travel(&prev, &next) > EPS / 2.0 {
                    stack.push((0.5 * (t0 + t1), t1));
                    stack.push((t0, 0.5 * (t0 + t1)));
                    continue;
                }
                check_pose(&c, p, &next, &format!("{file}, move {k} at t = {t1}"));
                checked += 1;
                prev = next;
            }
        }
        c = m.after.clone();
    }
    match &p.goal {
        Goal::Height { height } => assert!(c.cubes.iter().all(|q| q[2] >= *height)),
        Goal::Translate { cells, rise } => assert_eq!(
            c.canonical(),
            p.tracked().start.translated(*cells, *rise).canonical()
        ),
        Goal::Target { .. } => {
            let Goal::Target { configuration } = p.tracked().goal else {
                unreachable!()
            };
            assert_eq!(c.canonical(), configuration.canonical());
        }
    }
    checked
}

#[test]
fn the_shipped_plans_replay_without_interpenetration_and_with_every_end_on_a_face() {
    for (file, nodes) in [
        ("3l3c-detour.toml", None),
        ("3l3c-translate.toml", None),
        ("3l3c-translate-faces-up.toml", None),
        // The guided pass's plan (1 141 expansions), not A*'s bound.
        ("4l4c-step-2d.toml", Some(1_200)),
    ] {
        let mut p = load(file);
        p.margins = false;
        if let Some(n) = nodes {
            p.limits.max_nodes = n;
            p.limits.max_seconds = 3600.0;
        }
        let r = plan(&p).unwrap();
        let poses = replay(file, &p, &r);
        assert!(
            poses > 100 * r.total_rotations as usize,
            "{file}: {poses} poses"
        );
    }
}
