//! Shared inputs of the dynamics tests: the thesis' Cases 2–5 (chapter 6).
#![allow(dead_code)]

use std::f64::consts::FRAC_PI_2;

use steadfast::dynamics::{
    ActiveBodySystem, BodySystemChainSpec, DhJoint, PassiveBodySystem, Quintic, THESIS_GRAVITY,
};
use steadfast::icubes::{Body, CUBE_EDGE};

pub const D: f64 = CUBE_EDGE;
pub const I3: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// Γ^(a3) of Cases 3 and 5.
pub const GAMMA_A3_C3: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
/// Γ^(a3) of Case 4.
pub const GAMMA_A3_C4: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]];

fn spec(
    passive: Vec<Body>,
    origin: [f64; 3],
    alpha1: f64,
    active: Vec<Body>,
) -> BodySystemChainSpec {
    BodySystemChainSpec {
        passive: PassiveBodySystem {
            bodies: passive,
            origin,
            alpha: alpha1,
            theta: 0.0,
        },
        active: vec![ActiveBodySystem {
            joint: DhJoint::new(0.0, 0.0),
            bodies: active,
        }],
        gravity: THESIS_GRAVITY,
    }
}

/// Case 2, 1C1L (§6.5).
pub fn case2() -> (BodySystemChainSpec, Quintic) {
    let s = spec(
        vec![Body::cube([D / 2.0, D / 2.0, D / 2.0])],
        [D / 2.0, D, D / 2.0],
        -FRAC_PI_2,
        vec![
            Body::sub_link([D / 2.0, 0.0, D / 2.0], I3),
            Body::sub_link([3.0 * D / 2.0, 0.0, D / 2.0], I3),
        ],
    );
    (s, Quintic::new(0.0, -FRAC_PI_2, 10.0).unwrap())
}

/// Case 3, 2C1L.
pub fn case3() -> (BodySystemChainSpec, Quintic) {
    let (mut s, q) = case2();
    let mut cube = Body::cube([2.0 * D, 0.0, -D / 2.0]);
    cube.orientation = GAMMA_A3_C3;
    s.active[0].bodies.push(cube);
    (s, q)
}

/// Case 4, 3C2L: the thesis prints no G_pi, G_ai, P_01; reconstructed (see
/// scenarios/thesis/dynamics-notes.md).
pub fn case4() -> (BodySystemChainSpec, Quintic) {
    let mut cube = Body::cube([2.0 * D, 0.0, D / 2.0]);
    cube.orientation = GAMMA_A3_C4;
    let s = spec(
        vec![
            Body::cube([5.0 * D / 2.0, D / 2.0, D / 2.0]),
            Body::sub_link([2.0 * D, -D / 2.0, D / 2.0], I3),
            Body::sub_link([D, -D / 2.0, D / 2.0], I3),
            Body::cube([D / 2.0, D / 2.0, D / 2.0]),
        ],
        [5.0 * D / 2.0, D, D / 2.0],
        FRAC_PI_2,
        vec![
            Body::sub_link([D / 2.0, 0.0, -D / 2.0], I3),
            Body::sub_link([3.0 * D / 2.0, 0.0, -D / 2.0], I3),
            cube,
        ],
    );
    (s, Quintic::new(0.0, FRAC_PI_2, 10.0).unwrap())
}

/// Case 5, 4C4L, as printed (G_p5 = G_p6 kept).
pub fn case5() -> (BodySystemChainSpec, Quintic) {
    let h = D / 2.0;
    let mut cube = Body::cube([-2.0 * D, 0.0, -h]);
    cube.orientation = GAMMA_A3_C3;
    let s = spec(
        vec![
            Body::cube([5.0 * h, h, h]),
            Body::sub_link([2.0 * D, -h, h], I3),
            Body::sub_link([D, -h, h], I3),
            Body::cube([h, h, h]),
            Body::sub_link([-h, D, h], I3),
            Body::sub_link([-h, D, h], I3),
            Body::sub_link([h, D, 3.0 * h], I3),
            Body::sub_link([h, 2.0 * D, 3.0 * h], I3),
            Body::cube([h, 5.0 * h, h]),
        ],
        [h, 3.0 * D, h],
        FRAC_PI_2,
        vec![
            Body::sub_link([-h, 0.0, h], I3),
            Body::sub_link([-3.0 * h, 0.0, h], I3),
            cube,
        ],
    );
    (s, Quintic::new(0.0, FRAC_PI_2, 10.0).unwrap())
}

/// World positions (F_0) and masses of every body of a one-joint spec at
/// joint angle q: Ḡ_pi^(0), and P_01 + Φ_2 Ḡ_ai^(2) with Φ_2 = R_x(α_1)R_z(q)
/// (θ_1 = α_2 = θ_2-offset = 0 in all thesis cases).
pub fn world_bodies(s: &BodySystemChainSpec, q: f64) -> Vec<(f64, [f64; 3])> {
    let (ca, sa) = (s.passive.alpha.cos(), s.passive.alpha.sin());
    let (cq, sq) = (q.cos(), q.sin());
    let mut out: Vec<(f64, [f64; 3])> = s
        .passive
        .bodies
        .iter()
        .map(|b| (b.mass, b.center_of_mass))
        .collect();
    let o = s.passive.origin;
    for b in &s.active[0].bodies {
        let [x, y, z] = b.center_of_mass;
        let (x1, y1) = (cq * x - sq * y, sq * x + cq * y);
        let (y2, z2) = (ca * y1 - sa * z, sa * y1 + ca * z);
        out.push((b.mass, [o[0] + x1, o[1] + y2, o[2] + z2]));
    }
    out
}

/// Asserts |a − b| ≤ tol with a message.
pub fn close(what: &str, a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tol {tol:e})");
}
