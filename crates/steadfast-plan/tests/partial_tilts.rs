//! The partial turn that breaks the lattice's cell parity, in the real
//! geometry (docs/planning.md, "Towards the step of height d"): a straight
//! link's J1 turning by β while its J3 turns by −β (a simultaneous move)
//! carries the cube at its far end along a circle of radius 2d about the
//! near one without turning it, so the cube stays level and rises by
//! 2d sin β. At sin β = 1/2 it rises by exactly d, onto the top of a step
//! of height d.
//!
//! These tests check, with the link's real sub-link boxes (§5.1.2), where
//! such a tilt can set a cube down on that step:
//! - never from a pivot cube resting on the ground: the one landing over
//!   the step drives the link into the step's edge;
//! - from a pivot held one cell up, clear all the way down.
//!
//! The planner's own tilt (`finish_with_tilt`, src/tilt.rs) does so from
//! the configuration its lattice plan reaches, certified and replayed in
//! the real geometry.

mod common;

use common::{check_pose, depth, load, step_box, sweep, tree_poses, Box3};
use steadfast::icubes::{CUBE_EDGE, SUB_LINK_DIMS};
use steadfast_plan::{plan, Outcome, Step};

const D: f64 = CUBE_EDGE;
/// The step of the 4L4C benchmark: x ≥ 7d, height d.
const STEP_X: f64 = 7.0 * D;
use common::EPS;

fn step() -> Box3 {
    step_box(Step { x: 7, height: 1 })
}

fn cube(c: [f64; 3]) -> Box3 {
    Box3 {
        c,
        h: [D / 2.0; 3],
        u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The centre of lattice cell q (its cube's centre).
fn centre(q: [i32; 3]) -> [f64; 3] {
    q.map(|v| (v as f64 + 0.5) * D)
}

/// A straight link from the pivot cube at `p` (its joints one cell out
/// along `side`) in direction `s`: its two sub-links and the cube at its
/// far end (axis 1 along s, axis 3 along the connector, −side).
fn tilted(p: [f64; 3], side: [f64; 3], s: [f64; 3]) -> (Vec<Box3>, Box3) {
    let n = side.map(|v| -v);
    let w = common::cross(n, s);
    let j1: [f64; 3] = std::array::from_fn(|i| p[i] + side[i] * D);
    let sections = [0.5, 1.5]
        .map(|k| Box3 {
            c: std::array::from_fn(|i| j1[i] + s[i] * k * D),
            h: SUB_LINK_DIMS.map(|v| v / 2.0),
            u: [s, w, n],
        })
        .to_vec();
    let m = cube(std::array::from_fn(|i| p[i] + 2.0 * D * s[i]));
    (sections, m)
}

#[test]
fn no_partial_tilt_from_a_grounded_pivot_sets_a_cube_on_a_step_of_height_d() {
    let mut over_the_step = 0;
    for x in [0, 2, 4, 6] {
        let p = centre([x, 0, 0]);
        // The link along x on a ±y face (its joints turn about y), or along
        // y on a ±x face (about x); the cube rises by d at β = 30° or 150°.
        for (side, along) in [
            ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
            ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0]),
            ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            ([-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ] {
            for beta in [30.0_f64, 150.0] {
                let (sn, cs) = beta.to_radians().sin_cos();
                let s: [f64; 3] = std::array::from_fn(|i| along[i] * cs + [0.0, 0.0, sn][i]);
                let (sections, m) = tilted(p, side, s);
                assert!((m.c[2] - m.h[2] - D).abs() < 1e-12, "its bottom at d");
                if m.c[0] < STEP_X {
                    // Its mass centre is not over the step: it would tip.
                    continue;
                }
                over_the_step += 1;
                let worst = sections
                    .iter()
                    .map(|b| depth(b, &step()))
                    .fold(f64::MIN, f64::max);
                assert!(
                    worst > EPS,
                    "x = {x}, β = {beta}°: the link clears the step"
                );
            }
        }
    }
    // Only the pivot next to the step, at 30°, reaches over it (both faces).
    assert_eq!(over_the_step, 2);
}

#[test]
fn a_pivot_one_cell_up_lowers_a_cube_onto_a_step_of_height_d_clear_of_its_edge() {
    // Pivot at cell (6, 0, 2), the cube at (8, 0, 2) above the step top,
    // the link on their +y faces; β from 0 down to −30°.
    let p = centre([6, 0, 2]);
    let n = 3000;
    let mut last = None;
    for k in 0..=n {
        let beta = -30.0_f64.to_radians() * k as f64 / n as f64;
        let s = [beta.cos(), 0.0, beta.sin()];
        let (sections, m) = tilted(p, [0.0, 1.0, 0.0], s);
        for b in sections.iter().chain([&m]) {
            let e = depth(b, &step());
            assert!(e < EPS, "β = {}°: {e} m into the step", beta.to_degrees());
        }
        last = Some(m);
    }
    let m = last.unwrap();
    // Set down on the step top, level, its mass centre over the step.
    assert!((m.c[2] - m.h[2] - D).abs() < 1e-12);
    assert!(m.c[0] - m.h[0] > STEP_X);
    assert!((m.c[0] - (6.5 + 3f64.sqrt()) * D).abs() < 1e-12);
}

#[test]
fn the_planner_sets_its_first_cube_on_a_step_of_height_d_by_a_certified_tilt() {
    let p = load("4l4c-step-first-cube.toml");
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Solved);
    assert!(r.optimal && r.executable);
    assert_eq!(r.total_rotations, 13);
    let finish = r.tilt.as_ref().expect("the problem asks for a tilt");
    let m = finish.chosen.as_ref().expect("a certified tilt");
    // The nearest landing tilt: −30°, J1 of the link turning, J3 back.
    assert_eq!(finish.tried, 1);
    assert!((m.tilt.angle + 30f64.to_radians()).abs() < 1e-12);
    assert_eq!(m.tilt.pivot, 0);
    assert!(m.stability.executable);
    assert_eq!(
        m.stability.unstable_instants + m.stability.unknown_instants,
        0
    );
    let expected = [(3f64.sqrt() - 2.0) * D, 0.0, -D];
    for (got, want) in m.translation.iter().zip(expected) {
        assert!((got - want).abs() < 1e-15, "{:?}", m.translation);
    }
    assert!((m.duration - 2.0 / 3.0).abs() < 1e-12);

    // The same tree posed by the engine (each body a URDF link: its frame
    // turned from the start pose), checked as the plans' replay checks.
    let c = &r.moves.last().unwrap().after;
    let model = m.scenario.build(&m.urdf).unwrap();
    let pose = |t: f64| tree_poses(&model, c, t);
    let times: Vec<f64> = model.grid().times().collect();
    let nc = c.cubes.len();
    assert_eq!(pose(0.0).len(), nc + 2 * c.links.len());
    let mut last = Vec::new();
    let poses = sweep(&times, pose, |bodies, t| {
        check_pose(c, &p, bodies, &format!("the tilt at t = {t}"));
        last = bodies.to_vec();
    });
    assert!(poses > 50, "{poses} poses");
    // At the end the cube that moved rests on the step top, level, its
    // mass centre over the step, one d lower and (2 − √3) d back.
    let moved = (0..nc)
        .find(|&i| (last[i].1.c[2] - 1.5 * D).abs() < 1e-9)
        .expect("a cube on the step top");
    let q = c.cubes[moved];
    let b = &last[moved].1;
    assert_eq!(q[2], 2);
    assert!(
        b.c[0] - b.h[0] > STEP_X && (b.c[0] - ((q[0] as f64 + 0.5) * D + expected[0])).abs() < 1e-9
    );
    assert!(b
        .u
        .iter()
        .all(|a| a.iter().filter(|v| v.abs() > 1.0 - 1e-9).count() == 1));
}
