//! Cases 2–5 of chapter 6: statics at rest, contact selection (§5.6), and
//! the evidence for the errata about Case 5's printed data.
#![allow(clippy::needless_range_loop)] // index loops read like the matrix algebra

use crate::dynamics_support::{case2, case3, case4, case5, close, world_bodies, D};
use steadfast::dynamics::{
    BodySystemChain, BodySystemChainSpec, Discretisation, JointState, Quintic, TimeGrid, Trajectory,
};
use steadfast::icubes::{contact_points, convex_hull, Body, BodyInertia};

fn cases() -> Vec<(&'static str, BodySystemChainSpec, Quintic)> {
    vec![
        ("case2", case2().0, case2().1),
        ("case3", case3().0, case3().1),
        ("case4", case4().0, case4().1),
        ("case5", case5().0, case5().1),
    ]
}

/// At rest (t = 0 and t = t_f, and at any angle with q̇ = q̈ = 0) the ground
/// loads are the weight and its moment about O_0, computed here from the
/// bodies' world positions.
#[test]
fn at_rest_loads_equal_weight_and_its_moment() {
    for (name, spec, q) in cases() {
        let chain = BodySystemChain::new(&spec).unwrap();
        let mut ws = chain.workspace();
        let g = spec.gravity;
        for angle in [q.q0, q.qf, 0.7, -2.1] {
            let w = chain
                .ground_loads(
                    &mut ws,
                    &[JointState {
                        q: angle,
                        qd: 0.0,
                        qdd: 0.0,
                    }],
                )
                .unwrap();
            let bodies = world_bodies(&spec, angle);
            let m: f64 = bodies.iter().map(|b| b.0).sum();
            let mx: f64 = bodies.iter().map(|b| b.0 * b.1[0]).sum();
            let my: f64 = bodies.iter().map(|b| b.0 * b.1[1]).sum();
            let expect = [0.0, 0.0, m * g, my * g, -mx * g, 0.0];
            for k in 0..6 {
                close(
                    &format!("{name} q={angle} [{k}]"),
                    w.as_array()[k],
                    expect[k],
                    1e-14,
                );
            }
        }
        // Also through the trajectory at its ends.
        let traj = [Trajectory::from(q)];
        let w0 = chain.ground_loads_at(&mut ws, &traj, 0.0).unwrap();
        let bodies = world_bodies(&spec, q.q0);
        let m: f64 = bodies.iter().map(|b| b.0).sum();
        close(name, w0.force[2], m * g, 1e-14);
    }
}

#[test]
fn total_weights_of_the_cases() {
    // 1C1L: 0.4 kg → 3.924 N (Table 6.2); 2C1L 0.605 kg; 3C2L 1.005 kg;
    // 4C4L 1.6 kg (4 cubes, 8 sub-links).
    for ((_, spec, _), m) in cases().into_iter().zip([0.4, 0.605, 1.005, 1.6]) {
        close(
            "mass",
            BodySystemChain::new(&spec).unwrap().total_mass(),
            m,
            1e-12,
        );
    }
}

#[test]
fn contact_points_of_the_cases() {
    let h = D / 2.0;
    // Cases 2, 3: one passive cube → r_1..r_4 = (0,0),(0,d),(d,d),(d,0).
    let c2 = contact_points(&[[h, h, h]], D).unwrap();
    assert_eq!(
        c2,
        vec![[0.0, 0.0, 0.0], [D, 0.0, 0.0], [D, D, 0.0], [0.0, D, 0.0]]
    );
    // Case 4: cubes at x ∈ [0,d] and [2d,3d] → (0,0),(3d,0),(3d,d),(0,d).
    let c4 = contact_points(&[[5.0 * h, h, h], [h, h, h]], D).unwrap();
    assert_eq!(
        c4,
        vec![
            [0.0, 0.0, 0.0],
            [3.0 * D, 0.0, 0.0],
            [3.0 * D, D, 0.0],
            [0.0, D, 0.0]
        ]
    );
    // Case 5: three cubes → the five r_i of the thesis, counter-clockwise;
    // a cube off the ground is ignored.
    let c5 = contact_points(
        &[[5.0 * h, h, h], [h, h, h], [h, 5.0 * h, h], [h, h, 3.0 * h]],
        D,
    )
    .unwrap();
    let expect = [
        [0.0, 0.0],
        [3.0 * D, 0.0],
        [3.0 * D, D],
        [D, 3.0 * D],
        [0.0, 3.0 * D],
    ];
    assert_eq!(c5.len(), 5);
    for (p, e) in c5.iter().zip(expect) {
        close("r_x", p[0], e[0], 1e-15);
        close("r_y", p[1], e[1], 1e-15);
    }
}

#[test]
fn convex_hull_is_ccw_without_collinear_points() {
    let pts = [
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [2.0, 2.0],
        [1.0, 1.0],
        [0.0, 2.0],
        [1.0, 0.0],
    ];
    let h = convex_hull(&pts).unwrap();
    assert_eq!(h, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
    assert_eq!(
        convex_hull(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]).unwrap(),
        vec![[0.0, 0.0], [2.0, 2.0]]
    );
    assert_eq!(convex_hull(&[[3.0, 1.0]]).unwrap(), vec![[3.0, 1.0]]);
}

/// Erratum evidence: with Case 5's printed α_1 = π/2, G_a3 = (−2d, 0, −d/2)
/// and q_f = π/2, the active cube's centre ends at z = −3d/2, below the
/// floor, and at t = 0 sub-link a1 sits inside passive cube p9.
#[test]
fn case5_printed_data_drive_the_cube_through_the_floor() {
    let (spec, q) = case5();
    let end = world_bodies(&spec, q.qf);
    close("a3 z at t_f", end[11].1[2], -1.5 * D, 1e-15);
    let start = world_bodies(&spec, q.q0);
    let (a1, p9) = (start[9].1, start[8].1);
    assert!(
        (0..3).all(|k| (a1[k] - p9[k]).abs() < D / 2.0 + 1e-12),
        "{a1:?} in {p9:?}"
    );
    // Case 4's reconstruction: every body stays above the floor and the ABS
    // cube ends on top of passive cube p1.
    let (spec4, q4) = case4();
    for k in 0..=20 {
        let a = q4.q0 + (q4.qf - q4.q0) * k as f64 / 20.0;
        assert!(world_bodies(&spec4, a)
            .iter()
            .all(|b| b.1[2] >= D / 2.0 - 1e-12));
    }
    let fin = world_bodies(&spec4, q4.qf)[6].1;
    close("x", fin[0], 2.5 * D, 1e-15);
    close("z", fin[2], 2.5 * D, 1e-15);
}

#[test]
fn time_grid_of_the_thesis_and_at_one_millisecond() {
    let g = TimeGrid::new(10.0, Discretisation::Step(2.0)).unwrap();
    assert_eq!(
        g.times().collect::<Vec<_>>(),
        vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
    );
    let g = TimeGrid::new(10.0, Discretisation::Step(0.001)).unwrap();
    assert_eq!(g.len(), 10_001);
    assert_eq!(g.time(10_000), Some(10.0));
    let g = TimeGrid::new(1.0, Discretisation::Step(0.3)).unwrap();
    assert_eq!(g.intervals(), 4);
    assert_eq!(g.time(4), Some(1.0));
    assert_eq!(
        TimeGrid::new(10.0, Discretisation::Intervals(5))
            .unwrap()
            .step(),
        2.0
    );
}

/// A whole Case 3 sweep at h = 1 ms: 10 001 evaluations (kept as a smoke
/// test of the hot path; timing belongs in benches).
#[test]
fn case3_sweep_at_one_millisecond() {
    let (spec, q) = case3();
    let chain = BodySystemChain::new(&spec).unwrap();
    let mut ws = chain.workspace();
    let traj = [Trajectory::from(q)];
    let grid = TimeGrid::new(q.t_f, Discretisation::Step(0.001)).unwrap();
    let mut fz_min = f64::INFINITY;
    for t in grid.times() {
        fz_min = fz_min.min(chain.ground_loads_at(&mut ws, &traj, t).unwrap().force[2]);
    }
    assert!(fz_min > 0.0 && fz_min < 0.605 * 9.81);
}

#[test]
fn tensor_and_point_mass_bodies_are_accepted() {
    // Bodies may carry a given tensor or be point masses.
    let b = Body {
        mass: 1.0,
        center_of_mass: [0.0; 3],
        orientation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        inertia: BodyInertia::Tensor {
            tensor: [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]],
        },
    };
    let mut spec = case2().0;
    spec.active[0].bodies.push(b);
    spec.passive.bodies.push(Body {
        inertia: BodyInertia::PointMass,
        ..spec.passive.bodies[0].clone()
    });
    assert!(BodySystemChain::new(&spec).is_ok());
}
