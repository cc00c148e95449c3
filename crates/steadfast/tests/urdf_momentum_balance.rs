//! The tree Newton–Euler ground loads against an independent momentum
//! balance on random URDF trees (revolute, continuous, prismatic and fixed
//! joints; inertial origins with rotations and full inertia tensors).
//!
//! The check uses no recursion of ω, α or accelerations: the pose of every
//! link is composed on second-order jets (R, Ṙ, R̈; p, ṗ, p̈), exact to
//! rounding, with R(q) = exp(K q) so that Ṙ = K R q̇, R̈ = K R q̈ + K² R q̇².
//! Then F_R = Σ m_k (G̈_k − g) and M_O = dH_O/dt − Σ G_k × m_k g with
//! H_O = Σ m_k G_k × Ġ_k + I_k ω_k, ω = vee(Ṙ Rᵀ).
#![cfg(feature = "urdf")]

use std::fmt::Write;

use nalgebra::{Matrix3, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use steadfast::dynamics::JointState;
use steadfast::urdf::{KinematicTree, UrdfRobot};

const G: f64 = 9.81;

#[derive(Clone, Copy)]
struct Jet {
    r: [Matrix3<f64>; 3],
    p: [Vector3<f64>; 3],
}

impl Jet {
    fn fixed(r: Matrix3<f64>, p: Vector3<f64>) -> Self {
        Jet {
            r: [r, Matrix3::zeros(), Matrix3::zeros()],
            p: [p, Vector3::zeros(), Vector3::zeros()],
        }
    }
    /// self · o (product rule to second order).
    fn then(&self, o: &Jet) -> Jet {
        let (a, b) = (&self.r, &o.r);
        Jet {
            r: [
                a[0] * b[0],
                a[1] * b[0] + a[0] * b[1],
                a[2] * b[0] + a[1] * b[1] * 2.0 + a[0] * b[2],
            ],
            p: [
                self.p[0] + a[0] * o.p[0],
                self.p[1] + a[1] * o.p[0] + a[0] * o.p[1],
                self.p[2] + a[2] * o.p[0] + a[1] * o.p[1] * 2.0 + a[0] * o.p[2],
            ],
        }
    }
}

fn skew(u: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -u.z, u.y, u.z, 0.0, -u.x, -u.y, u.x, 0.0)
}

fn vee(a: &Matrix3<f64>) -> Vector3<f64> {
    let s = (a - a.transpose()) * 0.5;
    Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
}

/// Rodrigues: exp(K q) for the unit axis u.
fn exp_rot(u: &Vector3<f64>, q: f64) -> Matrix3<f64> {
    let k = skew(u);
    Matrix3::identity() + k * q.sin() + k * k * (1.0 - q.cos())
}

/// URDF rpy from elementary rotations: Rz(y) Ry(p) Rx(r).
fn rpy(a: [f64; 3]) -> Matrix3<f64> {
    exp_rot(&Vector3::z(), a[2]) * exp_rot(&Vector3::y(), a[1]) * exp_rot(&Vector3::x(), a[0])
}

#[derive(Clone)]
struct Link {
    parent: usize,
    kind: &'static str,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: Vector3<f64>,
    mass: f64,
    com: [f64; 3],
    com_rpy: [f64; 3],
    inertia: Matrix3<f64>,
    state: JointState,
}

fn v3(rng: &mut StdRng, s: f64) -> [f64; 3] {
    [0, 1, 2].map(|_| rng.random_range(-s..s))
}

fn random_tree(rng: &mut StdRng) -> Vec<Link> {
    let n = rng.random_range(2..=8);
    (0..n)
        .map(|k| {
            let kinds = ["revolute", "continuous", "prismatic", "fixed"];
            // A realisable tensor: principal moments from a random ellipsoid
            // box, turned by a random rotation.
            let d = [0, 1, 2].map(|_| rng.random_range(0.05..0.5));
            let m: f64 = rng.random_range(0.1..3.0);
            let p = Matrix3::from_diagonal(&Vector3::new(
                m * (d[1] * d[1] + d[2] * d[2]) / 12.0,
                m * (d[0] * d[0] + d[2] * d[2]) / 12.0,
                m * (d[0] * d[0] + d[1] * d[1]) / 12.0,
            ));
            let q = rpy(v3(rng, 3.0));
            let inertia = q * p * q.transpose();
            let inertia = (inertia + inertia.transpose()) * 0.5;
            Link {
                parent: if k == 0 { 0 } else { rng.random_range(0..k) },
                kind: kinds[rng.random_range(0..4)],
                xyz: v3(rng, 0.4),
                rpy: v3(rng, 3.0),
                axis: Vector3::from(v3(rng, 1.0)) + Vector3::new(0.0, 0.0, 0.1),
                mass: if rng.random_bool(0.1) { 0.0 } else { m },
                com: v3(rng, 0.2),
                com_rpy: v3(rng, 3.0),
                inertia,
                state: JointState {
                    q: rng.random_range(-2.0..2.0),
                    qd: rng.random_range(-3.0..3.0),
                    qdd: rng.random_range(-5.0..5.0),
                },
            }
        })
        .collect()
}

fn f(x: [f64; 3]) -> String {
    format!("{:?} {:?} {:?}", x[0], x[1], x[2])
}

/// The tree as URDF, links written in reverse order (the parser sorts).
fn urdf(links: &[Link]) -> String {
    let mut s = String::from("<robot name=\"random\">\n");
    for (k, l) in links.iter().enumerate().rev() {
        let i = &l.inertia;
        let _ = writeln!(
            s,
            "<link name=\"l{k}\"><inertial><origin xyz=\"{}\" rpy=\"{}\"/><mass value=\"{:?}\"/>\
             <inertia ixx=\"{:?}\" ixy=\"{:?}\" ixz=\"{:?}\" iyy=\"{:?}\" iyz=\"{:?}\" izz=\"{:?}\"/>\
             </inertial></link>",
            f(l.com),
            f(l.com_rpy),
            l.mass,
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        );
        if k > 0 {
            let _ = writeln!(
                s,
                "<joint name=\"j{k}\" type=\"{}\"><origin xyz=\"{}\" rpy=\"{}\"/><parent link=\"l{}\"/>\
                 <child link=\"l{k}\"/><axis xyz=\"{}\"/></joint>",
                l.kind,
                f(l.xyz),
                f(l.rpy),
                l.parent,
                f(l.axis.into())
            );
        }
    }
    s.push_str("</robot>\n");
    s
}

/// (F_R, M_O) by the momentum balance.
fn balance(links: &[Link], base: &Jet) -> (Vector3<f64>, Vector3<f64>) {
    let g = Vector3::new(0.0, 0.0, -G);
    let mut poses: Vec<Jet> = Vec::with_capacity(links.len());
    let (mut force, mut dh, mut mg) = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
    for (k, l) in links.iter().enumerate() {
        let pose = if k == 0 {
            *base
        } else {
            let u = l.axis.normalize();
            let JointState { q, qd, qdd } = l.state;
            let motion = match l.kind {
                "revolute" | "continuous" => {
                    let r = exp_rot(&u, q);
                    let kk = skew(&u);
                    Jet {
                        r: [r, kk * r * qd, kk * r * qdd + kk * kk * r * (qd * qd)],
                        p: [Vector3::zeros(); 3],
                    }
                }
                "prismatic" => Jet {
                    r: [Matrix3::identity(), Matrix3::zeros(), Matrix3::zeros()],
                    p: [u * q, u * qd, u * qdd],
                },
                _ => Jet::fixed(Matrix3::identity(), Vector3::zeros()),
            };
            poses[l.parent]
                .then(&Jet::fixed(rpy(l.rpy), Vector3::from(l.xyz)))
                .then(&motion)
        };
        let c = Vector3::from(l.com);
        let (r, p) = (&pose.r, &pose.p);
        let gk = [p[0] + r[0] * c, p[1] + r[1] * c, p[2] + r[2] * c];
        let ci = rpy(l.com_rpy) * l.inertia * rpy(l.com_rpy).transpose();
        let iw = r[0] * ci * r[0].transpose();
        let diw = r[1] * ci * r[0].transpose() + r[0] * ci * r[1].transpose();
        let w = vee(&(r[1] * r[0].transpose()));
        let dw = vee(&(r[2] * r[0].transpose() + r[1] * r[1].transpose()));
        force += (gk[2] - g) * l.mass;
        dh += gk[0].cross(&gk[2]) * l.mass + diw * w + iw * dw;
        mg += gk[0].cross(&(g * l.mass));
        poses.push(pose);
    }
    (force, dh - mg)
}

/// The tree's ground reaction at `states` equals the balance of `links`
/// on `base` to 1e-9 of the loads' size.
fn agrees(tree: &KinematicTree, states: &[JointState], links: &[Link], base: &Jet, what: &str) {
    let mut ws = tree.workspace();
    let r = tree.ground_loads(&mut ws, states).unwrap();
    let (fw, mw) = balance(links, base);
    let scale = 1.0 + fw.norm() + mw.norm();
    for k in 0..3 {
        assert!(
            (r.force[k] - fw[k]).abs() < 1e-9 * scale && (r.moment[k] - mw[k]).abs() < 1e-9 * scale,
            "{what}: F_R {:?}, M_O {:?} vs {fw:?}, {mw:?}",
            r.force,
            r.moment
        );
    }
}

#[test]
fn tree_newton_euler_matches_the_momentum_balance_on_random_trees() {
    let mut rng = StdRng::seed_from_u64(15);
    let mut moving_kinds = [0usize; 3];
    for case in 0..2000 {
        let links = random_tree(&mut rng);
        let text = urdf(&links);
        let robot = UrdfRobot::parse(&text).unwrap_or_else(|e| panic!("case {case}: {e}\n{text}"));
        let base_rpy = v3(&mut rng, 3.0);
        let base_xyz = v3(&mut rng, 1.0);
        let base = Jet::fixed(rpy(base_rpy), Vector3::from(base_xyz));
        let tree = KinematicTree::new(robot.links, rpy(base_rpy), Vector3::from(base_xyz), G);
        let Ok(tree) = tree else {
            // Only a massless tree is refused.
            assert!(links.iter().all(|l| l.mass == 0.0), "case {case}");
            continue;
        };
        let states: Vec<JointState> = tree
            .joint_names()
            .iter()
            .map(|n| links[n[1..].parse::<usize>().unwrap()].state)
            .collect();
        for l in &links[1..] {
            match l.kind {
                "revolute" => moving_kinds[0] += 1,
                "continuous" => moving_kinds[1] += 1,
                "prismatic" => moving_kinds[2] += 1,
                _ => {}
            }
        }
        agrees(
            &tree,
            &states,
            &links,
            &base,
            &format!("case {case}\n{text}"),
        );
    }
    assert!(moving_kinds.iter().all(|&n| n > 500), "{moving_kinds:?}");
}

/// A rotation jet about the fixed unit axis `u` at angle q (rates qd, qdd).
fn turn(u: &Vector3<f64>, q: f64, qd: f64, qdd: f64) -> Jet {
    let r = exp_rot(u, q);
    let k = skew(u);
    Jet {
        r: [r, k * r * qd, k * r * qdd + k * k * r * (qd * qd)],
        p: [Vector3::zeros(); 3],
    }
}

#[test]
fn a_floating_base_matches_the_momentum_balance_of_the_moving_robot() {
    use steadfast::urdf::{UrdfMotionScenario, BASE_COORDINATES};
    let mut rng = StdRng::seed_from_u64(28);
    let mut checked = 0;
    for case in 0..500 {
        let links = random_tree(&mut rng);
        let text = urdf(&links);
        let (base_xyz, base_rpy) = (v3(&mut rng, 1.0), v3(&mut rng, 3.0));
        let offsets: Vec<JointState> = (0..6)
            .map(|_| JointState {
                q: rng.random_range(-1.0..1.0),
                qd: rng.random_range(-2.0..2.0),
                qdd: rng.random_range(-4.0..4.0),
            })
            .collect();
        let doc = format!(
            "{{\"robot\": {{\"urdf\": \"r.urdf\", \"base_xyz\": {base_xyz:?}, \"base_rpy\": {base_rpy:?}, \
             \"base\": {{\"kind\": \"trajectory\"}}}}, \"motion\": {{}}, \"discretisation\": {{\"h\": 0.1, \"t_f\": 1.0}}, \
             \"mu\": 0.5, \"contacts\": [{{\"position\": [0, 0, 0]}}]}}"
        );
        let sc: UrdfMotionScenario = serde_json::from_str(&doc).unwrap();
        let Ok((_, tree)) = sc.tree(&text) else {
            assert!(links.iter().all(|l| l.mass == 0.0), "case {case}");
            continue;
        };
        assert_eq!(&tree.joint_names()[..6], BASE_COORDINATES);
        let states: Vec<JointState> = tree
            .joint_names()
            .iter()
            .enumerate()
            .map(|(k, n)| match k {
                0..6 => offsets[k],
                _ => links[n[1..].parse::<usize>().unwrap()].state,
            })
            .collect();
        // The base pose as F_0 sees it, built here from its definition:
        // p = xyz + (dx, dy, dz), R = Rz(ψ + dψ) Ry(θ + dθ) Rx(φ + dφ).
        let o = &offsets;
        let shift = Jet {
            r: [Matrix3::identity(), Matrix3::zeros(), Matrix3::zeros()],
            p: [
                Vector3::from(base_xyz) + Vector3::new(o[0].q, o[1].q, o[2].q),
                Vector3::new(o[0].qd, o[1].qd, o[2].qd),
                Vector3::new(o[0].qdd, o[1].qdd, o[2].qdd),
            ],
        };
        let base = shift
            .then(&turn(
                &Vector3::z(),
                base_rpy[2] + o[3].q,
                o[3].qd,
                o[3].qdd,
            ))
            .then(&turn(
                &Vector3::y(),
                base_rpy[1] + o[4].q,
                o[4].qd,
                o[4].qdd,
            ))
            .then(&turn(
                &Vector3::x(),
                base_rpy[0] + o[5].q,
                o[5].qd,
                o[5].qdd,
            ));
        agrees(
            &tree,
            &states,
            &links,
            &base,
            &format!("case {case}\n{text}"),
        );
        checked += 1;
    }
    assert!(checked > 400, "{checked}");
}
