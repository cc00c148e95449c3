//! Boxes and their separating-axis test, shared by the geometric tests:
//! written here, apart from the planner's own (src/constraints.rs).
#![allow(dead_code)]

use steadfast::dynamics::BodyPose;
use steadfast::icubes::CUBE_EDGE;
use steadfast_plan::lattice::Configuration;
use steadfast_plan::{configuration_bodies, PlanProblem, Step};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/planning/");

/// The geometric tests' resolution, m: 1 % of d.
pub const EPS: f64 = 0.01 * CUBE_EDGE;

/// A shipped planning problem.
pub fn load(name: &str) -> PlanProblem {
    let text = std::fs::read_to_string(format!("{ROOT}{name}")).unwrap();
    toml::from_str(&text).unwrap()
}

/// A box: centre, half edges, unit axes.
#[derive(Clone, Copy, Debug)]
pub struct Box3 {
    /// Centre, m.
    pub c: [f64; 3],
    /// Half edges, m.
    pub h: [f64; 3],
    /// Unit axes.
    pub u: [[f64; 3]; 3],
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Box3 {
    /// A posed body's box.
    pub fn from_pose(p: &BodyPose) -> Self {
        let dims = p.dims.expect("I-Cubes bodies are boxes");
        Self {
            c: p.center,
            h: dims.map(|v| v / 2.0),
            u: std::array::from_fn(|j| std::array::from_fn(|i| p.rotation[i][j])),
        }
    }

    /// Half its extent along unit n.
    pub fn radius(&self, n: [f64; 3]) -> f64 {
        (0..3).map(|k| self.h[k] * dot(self.u[k], n).abs()).sum()
    }

    /// Its eight corners.
    pub fn vertices(&self) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(8);
        for s in 0..8 {
            let sign = |k: usize| if s >> k & 1 == 1 { 1.0 } else { -1.0 };
            out.push(std::array::from_fn(|i| {
                self.c[i]
                    + (0..3)
                        .map(|k| sign(k) * self.h[k] * self.u[k][i])
                        .sum::<f64>()
            }));
        }
        out
    }
}

/// How deep two boxes interpenetrate: the least overlap along the 15
/// separating axes (negative: apart).
pub fn depth(a: &Box3, b: &Box3) -> f64 {
    let d: [f64; 3] = std::array::from_fn(|i| b.c[i] - a.c[i]);
    let mut axes: Vec<[f64; 3]> = a.u.iter().chain(&b.u).copied().collect();
    for x in a.u {
        for y in b.u {
            let n = cross(x, y);
            let l = dot(n, n).sqrt();
            if l > 1e-9 {
                axes.push(n.map(|v| v / l));
            }
        }
    }
    axes.iter()
        .map(|&n| a.radius(n) + b.radius(n) - dot(d, n).abs())
        .fold(f64::INFINITY, f64::min)
}

/// The step as a box: from x = s.x·d on, up to its height, and far
/// beyond in x and y.
pub fn step_box(s: Step) -> Box3 {
    let far = 1.0e3 * CUBE_EDGE;
    let top = s.height as f64 * CUBE_EDGE;
    Box3 {
        c: [s.x as f64 * CUBE_EDGE + far, 0.0, top / 2.0],
        h: [far, far, top / 2.0],
        u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The checks of one pose: no two bodies interpenetrate by more than ε
/// (the two sub-links of one link excepted: they meet at J2), none enters
/// the ground or the step, and every end attached in `c` (the
/// configuration the move starts from) sits on a cube face.
pub fn check_pose(c: &Configuration, p: &PlanProblem, bodies: &[(usize, Box3)], what: &str) {
    let ends: Vec<(usize, usize)> = c
        .links
        .iter()
        .enumerate()
        .flat_map(|(l, k)| (0..2).filter(|&e| k.attached[e]).map(move |e| (l, e)))
        .collect();
    check_pose_ends(c.cubes.len(), &ends, p, bodies, what);
}

/// [`check_pose`] of `nc` cubes with the attached ends (link, end) `ends`,
/// for configurations on the lattice and off it.
pub fn check_pose_ends(
    nc: usize,
    ends: &[(usize, usize)],
    p: &PlanProblem,
    bodies: &[(usize, Box3)],
    what: &str,
) {
    let link_of = |part: usize| (part >= nc).then(|| (part - nc) / 2);
    let step = p.terrain.step.map(step_box);
    for (i, (pa, a)) in bodies.iter().enumerate() {
        let low = a
            .vertices()
            .iter()
            .map(|v| v[2])
            .fold(f64::INFINITY, f64::min);
        assert!(low > -EPS, "{what}: part {pa} {low} m below the ground");
        if let Some(step) = &step {
            let e = depth(a, step);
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
    for &(l, end) in ends {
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

/// The farthest any box vertex moves from one pose to the other, m.
pub fn travel(a: &[(usize, Box3)], b: &[(usize, Box3)]) -> f64 {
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

/// Poses at `times` and between them, each interval bisected until no
/// vertex moves more than ε/2 from one pose to the next; `check` sees every
/// pose after the first and its time. Returns the poses checked.
pub fn sweep(
    times: &[f64],
    pose: impl Fn(f64) -> Vec<(usize, Box3)>,
    mut check: impl FnMut(&[(usize, Box3)], f64),
) -> usize {
    let mut prev = pose(times[0]);
    check(&prev, times[0]);
    let mut checked = 1;
    for w in times.windows(2) {
        let mut stack = vec![(w[0], w[1])];
        while let Some((t0, t1)) = stack.pop() {
            let next = pose(t1);
            if travel(&prev, &next) > EPS / 2.0 {
                stack.push((0.5 * (t0 + t1), t1));
                stack.push((t0, 0.5 * (t0 + t1)));
                continue;
            }
            check(&next, t1);
            checked += 1;
            prev = next;
        }
    }
    checked
}

/// The bodies of configuration `c` posed at time t by the URDF tree of a
/// move written from it (simultaneous::urdf, tilt): each body is a URDF
/// link of its own (cube{i}, link{l}_section{s}), its frame at the start
/// with F_0's axes, so its box is its start box carried by that frame.
pub fn tree_poses(
    model: &steadfast::motion::MotionModel,
    c: &Configuration,
    t: f64,
) -> Vec<(usize, Box3)> {
    tree_poses_of(model, &configuration_bodies(c), c.cubes.len(), t)
}

/// [`tree_poses`] of a tree written from the bodies `start` (the first
/// `nc` of them cubes), on the lattice or off it.
pub fn tree_poses_of(
    model: &steadfast::motion::MotionModel,
    start: &[steadfast::icubes::Body],
    nc: usize,
    t: f64,
) -> Vec<(usize, Box3)> {
    let part = |name: &str| -> usize {
        if let Some(i) = name.strip_prefix("cube") {
            return i.parse::<usize>().unwrap() - 1;
        }
        let (l, s) = name
            .strip_prefix("link")
            .and_then(|x| x.split_once("_section"))
            .unwrap();
        nc + 2 * (l.parse::<usize>().unwrap() - 1) + s.parse::<usize>().unwrap() - 1
    };
    let mut ws = model.workspace();
    let mut out: Vec<(usize, Box3)> = model
        .link_poses(&mut ws, t)
        .unwrap()
        .into_iter()
        .map(|lp| {
            let k = part(&lp.name);
            let b = &start[k];
            let steadfast::icubes::BodyInertia::Box { dims } = b.inertia else {
                panic!("the I-Cubes bodies are boxes")
            };
            let axis = |j: usize| -> [f64; 3] {
                std::array::from_fn(|i| {
                    (0..3)
                        .map(|q| lp.rotation[i][q] * b.orientation[q][j])
                        .sum()
                })
            };
            let bx = Box3 {
                c: lp.center,
                h: dims.map(|v| v / 2.0),
                u: [axis(0), axis(1), axis(2)],
            };
            (k, bx)
        })
        .collect();
    out.sort_by_key(|(k, _)| *k);
    out
}
