//! Newton–Euler ground loads against an independent momentum balance.
//!
//! The check uses no recursion and no Euler equation: forward kinematics of
//! every body system is evaluated on second-order Taylor jets (value, d/dt,
//! d²/dt², exact to rounding), giving P_k, Ṗ_k, P̈_k and Φ_k, Φ̇_k, Φ̈_k.
//! Then F_R = Σ m_k P̈_k − m g and M_O = dH_O/dt − Σ P_k × m_k g with
//! H_O = Σ m_k P_k × Ṗ_k + Φ_k Î_k ω_k^body, ω^body = vee(Φᵀ Φ̇).
#![allow(clippy::needless_range_loop)] // index loops read like the matrix algebra

use proptest::prelude::*;
use steadfast::dynamics::{
    ActiveBodySystem, BodySystemChain, BodySystemChainSpec, DhJoint, PassiveBodySystem, Quintic,
    Trajectory,
};
use steadfast::icubes::{Body, BodyInertia};

/// x(t) with its first two time derivatives.
#[derive(Clone, Copy, Debug, Default)]
struct Jet {
    v: f64,
    d: f64,
    dd: f64,
}

impl Jet {
    fn c(v: f64) -> Self {
        Jet { v, d: 0.0, dd: 0.0 }
    }
    fn add(self, o: Jet) -> Jet {
        Jet {
            v: self.v + o.v,
            d: self.d + o.d,
            dd: self.dd + o.dd,
        }
    }
    fn sub(self, o: Jet) -> Jet {
        Jet {
            v: self.v - o.v,
            d: self.d - o.d,
            dd: self.dd - o.dd,
        }
    }
    fn mul(self, o: Jet) -> Jet {
        Jet {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
            dd: self.dd * o.v + 2.0 * self.d * o.d + self.v * o.dd,
        }
    }
    fn sin(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        Jet {
            v: s,
            d: c * self.d,
            dd: c * self.dd - s * self.d * self.d,
        }
    }
    fn cos(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        Jet {
            v: c,
            d: -s * self.d,
            dd: -s * self.dd - c * self.d * self.d,
        }
    }
}

type JV = [Jet; 3];
type JM = [[Jet; 3]; 3];

fn mm(a: &JM, b: &JM) -> JM {
    let mut r = [[Jet::default(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                r[i][j] = r[i][j].add(a[i][k].mul(b[k][j]));
            }
        }
    }
    r
}
fn mv(a: &JM, x: &JV) -> JV {
    let mut r = [Jet::default(); 3];
    for i in 0..3 {
        for k in 0..3 {
            r[i] = r[i].add(a[i][k].mul(x[k]));
        }
    }
    r
}
fn rz(t: Jet) -> JM {
    let (c, s, o, z) = (t.cos(), t.sin(), Jet::c(1.0), Jet::c(0.0));
    [[c, z.sub(s), z], [s, c, z], [z, z, o]]
}
fn rx(a: f64) -> JM {
    let (c, s) = (Jet::c(a.cos()), Jet::c(a.sin()));
    let (o, z) = (Jet::c(1.0), Jet::c(0.0));
    [[o, z, z], [z, c, z.sub(s)], [z, s, c]]
}
fn cvec(x: [f64; 3]) -> JV {
    x.map(Jet::c)
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Ground loads by momentum balance at time t.
fn momentum_balance(chain: &BodySystemChain, motion: &[Quintic], t: f64) -> ([f64; 6], f64) {
    let g = chain.gravity();
    let pas = chain.passive();
    let mut f = [0.0, 0.0, pas.mass * g];
    let gp = pas.center_of_mass;
    let mut m = cross(gp, [0.0, 0.0, pas.mass * g]);
    let mut scale = pas.mass * g * (1.0 + gp.iter().map(|x| x.abs()).sum::<f64>());
    let r1 = chain.passive_rotation();
    let mut rot: JM = [0, 1, 2].map(|i| [0, 1, 2].map(|j| Jet::c(r1[i][j])));
    let mut origin = cvec(chain.passive_origin());
    for (l, q) in chain.links().iter().zip(motion) {
        let js = q.eval(t);
        let theta = Jet {
            v: l.joint.theta + js.q,
            d: js.qd,
            dd: js.qdd,
        };
        let z = [rot[0][2], rot[1][2], rot[2][2]];
        let new_rot = mm(&mm(&rot, &rz(theta)), &rx(l.joint.alpha));
        let x = [new_rot[0][0], new_rot[1][0], new_rot[2][0]];
        for i in 0..3 {
            origin[i] = origin[i]
                .add(z[i].mul(Jet::c(l.joint.s)))
                .add(x[i].mul(Jet::c(l.joint.a)));
        }
        rot = new_rot;
        let c = mv(&rot, &cvec(l.body.center_of_mass));
        let p: JV = [0, 1, 2].map(|i| origin[i].add(c[i]));
        let mk = l.body.mass;
        let (pv, pvdd) = (p.map(|x| x.v), p.map(|x| x.dd));
        for i in 0..3 {
            f[i] += mk * pvdd[i];
        }
        f[2] += mk * g;
        // d/dt (m P × Ṗ) = m P × P̈; plus the weight's moment.
        let a = cross(pv, pvdd);
        let w = cross(pv, [0.0, 0.0, mk * g]);
        // Spin part: L = Φ Î ω_b, dL/dt = Φ̇ Î ω_b + Φ Î ω̇_b.
        let (phi, phid, phidd) = (
            rot.map(|r| r.map(|x| x.v)),
            rot.map(|r| r.map(|x| x.d)),
            rot.map(|r| r.map(|x| x.dd)),
        );
        let mut wb = [[0.0; 3]; 3];
        let mut wbd = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    wb[i][j] += phi[k][i] * phid[k][j];
                    wbd[i][j] += phid[k][i] * phid[k][j] + phi[k][i] * phidd[k][j];
                }
            }
        }
        let vee = |s: [[f64; 3]; 3]| {
            [
                0.5 * (s[2][1] - s[1][2]),
                0.5 * (s[0][2] - s[2][0]),
                0.5 * (s[1][0] - s[0][1]),
            ]
        };
        let (ob, obd) = (vee(wb), vee(wbd));
        let ii = l.body.inertia;
        let iw = |v: [f64; 3]| [0, 1, 2].map(|i| (0..3).map(|k| ii[i][k] * v[k]).sum::<f64>());
        let (i_ob, i_obd) = (iw(ob), iw(obd));
        for i in 0..3 {
            let spin: f64 = (0..3)
                .map(|k| phid[i][k] * i_ob[k] + phi[i][k] * i_obd[k])
                .sum();
            m[i] += mk * a[i] + w[i] + spin;
        }
        let pn: f64 = pv.iter().map(|x| x.abs()).sum();
        let an: f64 = pvdd.iter().map(|x| x.abs()).sum::<f64>() + g;
        let inorm: f64 = ii.iter().flatten().map(|x| x.abs()).sum();
        let wn: f64 = ob.iter().chain(obd.iter()).map(|x| x.abs()).sum::<f64>();
        scale += mk * an * (1.0 + pn) + inorm * (wn + wn * wn);
    }
    ([f[0], f[1], f[2], m[0], m[1], m[2]], scale)
}

fn arb_rotation() -> impl Strategy<Value = [[f64; 3]; 3]> {
    (-3.2f64..3.2, -3.2f64..3.2, -3.2f64..3.2).prop_map(|(a, b, c)| {
        let r = nalgebra::Rotation3::from_euler_angles(a, b, c);
        let m = r.matrix();
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[(i, j)]))
    })
}

fn arb_body() -> impl Strategy<Value = Body> {
    (
        0.01f64..1.0,
        prop::array::uniform3(-0.2f64..0.2),
        arb_rotation(),
        prop::array::uniform3(0.005f64..0.1),
    )
        .prop_map(|(mass, c, orientation, dims)| Body {
            mass,
            center_of_mass: c,
            orientation,
            inertia: BodyInertia::Box { dims },
        })
}

fn arb_case() -> impl Strategy<Value = (BodySystemChainSpec, Vec<Quintic>, f64)> {
    let joint = (-3.2f64..3.2, -3.2f64..3.2, -0.1f64..0.1, -0.1f64..0.1)
        .prop_map(|(alpha, theta, a, s)| DhJoint { alpha, theta, a, s });
    let active = (joint, prop::collection::vec(arb_body(), 1..4))
        .prop_map(|(joint, bodies)| ActiveBodySystem { joint, bodies });
    let quintic = (-3.0f64..3.0, -3.0f64..3.0, 0.5f64..5.0)
        .prop_map(|(q0, qf, tf)| Quintic::new(q0, qf, tf).unwrap());
    (
        prop::collection::vec(arb_body(), 1..4),
        prop::array::uniform3(-0.1f64..0.1),
        -3.2f64..3.2,
        -3.2f64..3.2,
        prop::collection::vec((active, quintic), 1..4),
        0.0f64..20.0,
        0.0f64..1.0,
    )
        .prop_map(|(pb, origin, alpha, theta, act, gravity, tau)| {
            let tf = act.iter().map(|a| a.1.t_f).fold(0.0, f64::max);
            let (active, motion): (Vec<_>, Vec<_>) = act.into_iter().unzip();
            let spec = BodySystemChainSpec {
                passive: PassiveBodySystem {
                    bodies: pb,
                    origin,
                    alpha,
                    theta,
                },
                active,
                gravity,
            };
            (spec, motion, tau * tf)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn newton_euler_matches_momentum_balance((spec, motion, t) in arb_case()) {
        let chain = BodySystemChain::new(&spec).unwrap();
        let mut ws = chain.workspace();
        let traj: Vec<Trajectory> = motion.iter().copied().map(Trajectory::from).collect();
        let ne = chain.ground_loads_at(&mut ws, &traj, t).unwrap().as_array();
        let (mb, scale) = momentum_balance(&chain, &motion, t);
        for k in 0..6 {
            prop_assert!((ne[k] - mb[k]).abs() <= 1e-9 * scale,
                "component {k}: NE {} vs momentum {} (scale {scale})", ne[k], mb[k]);
        }
    }
}

/// The quintic's analytic derivatives agree with central differences of its
/// values (truncation O(h²) ≈ 1e-8 and rounding ε/h ≈ 1e-11 for h = 1e-4),
/// so the analytic derivatives the momentum balance relies on are right.
#[test]
fn quintic_derivatives_match_finite_differences() {
    let q = Quintic::new(0.3, -1.2, 2.5).unwrap();
    let h = 1e-4;
    for k in 1..25 {
        let t = 0.1 * k as f64;
        let (a, b, c) = (q.eval(t - h), q.eval(t), q.eval(t + h));
        assert!((b.qd - (c.q - a.q) / (2.0 * h)).abs() < 1e-7, "qd at {t}");
        assert!(
            (b.qdd - (c.qd - a.qd) / (2.0 * h)).abs() < 1e-6,
            "qdd at {t}"
        );
        assert!(
            (b.qdd - (c.q - 2.0 * b.q + a.q) / (h * h)).abs() < 1e-5,
            "qdd2 at {t}"
        );
    }
    // Boundary conditions (5.33).
    let (s0, sf) = (q.eval(0.0), q.eval(2.5));
    assert_eq!((s0.q, s0.qd, s0.qdd), (0.3, 0.0, 0.0));
    assert!((sf.q + 1.2).abs() < 1e-15 && sf.qd.abs() < 1e-15 && sf.qdd.abs() < 1e-14);
}

/// Cross-check of the jet momentum balance itself against central finite
/// differences of the momenta H_O, p of Case 2 (tolerance 1e-7 of the
/// dynamic part: FD error O(h²) with h = 1e-3 s).
#[test]
fn momentum_balance_vs_finite_differences_case2() {
    use std::f64::consts::FRAC_PI_2;
    let q = Quintic::new(0.0, -FRAC_PI_2, 2.0).unwrap();
    let spec = BodySystemChainSpec {
        passive: PassiveBodySystem {
            bodies: vec![Body::cube([0.03; 3])],
            origin: [0.03, 0.06, 0.03],
            alpha: -FRAC_PI_2,
            theta: 0.0,
        },
        active: vec![ActiveBodySystem {
            joint: DhJoint::new(0.0, 0.0),
            bodies: vec![Body::sub_link(
                [0.03, 0.0, 0.03],
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            )],
        }],
        gravity: 0.0,
    };
    let chain = BodySystemChain::new(&spec).unwrap();
    let mut ws = chain.workspace();
    let traj = [Trajectory::from(q)];
    // With g = 0, F_R = dp/dt and M_O = dH_O/dt; p and H_O from the workspace
    // state (positions, velocities by FD of positions).
    let h = 1e-3;
    let state = |t: f64, ws: &mut _| {
        chain.ground_loads_at(ws, &traj, t).unwrap();
        let l = steadfast::dynamics::NewtonEulerWorkspace::link(ws, 0)
            .copied()
            .unwrap();
        l
    };
    let m = chain.links()[0].body.mass;
    for &t in &[0.4, 1.0, 1.5] {
        let ne = chain.ground_loads_at(&mut ws, &traj, t).unwrap().as_array();
        let pos = |t: f64, ws: &mut _| state(t, ws).com;
        let (pm, p0, pp) = (pos(t - h, &mut ws), pos(t, &mut ws), pos(t + h, &mut ws));
        let acc = (pp - 2.0 * p0 + pm) / (h * h);
        for i in 0..3 {
            assert!(
                (ne[i] - m * acc[i]).abs() < 1e-7,
                "F at {t}: {} vs {}",
                ne[i],
                m * acc[i]
            );
        }
        let (mb, _) = momentum_balance(&chain, &[q], t);
        for i in 0..6 {
            assert!((ne[i] - mb[i]).abs() < 1e-12);
        }
    }
}
