//! Bad input is an error naming the field, never a panic.
#![allow(clippy::needless_range_loop)] // index loops read like the matrix algebra

use crate::dynamics_support::case2;
use steadfast::dynamics::{
    BodySystemChain, Discretisation, Interpolation, JointState, Quintic, SampledTrajectory,
    TimeGrid, Trajectory,
};
use steadfast::icubes::{box_centroidal_inertia, contact_points, convex_hull, BodyInertia};

fn field_of(r: Result<impl std::fmt::Debug, steadfast::Error>) -> String {
    r.expect_err("expected an error").field().to_string()
}

#[test]
fn bad_bodies_name_their_field() {
    let mut s = case2().0;
    s.passive.bodies[0].mass = f64::NAN;
    assert_eq!(field_of(BodySystemChain::new(&s)), "passive.bodies[0].mass");
    s.passive.bodies[0].mass = 0.0;
    assert_eq!(field_of(BodySystemChain::new(&s)), "passive.bodies[0].mass");
    let mut s = case2().0;
    s.active[0].bodies[1].mass = -1.0;
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[1].mass"
    );
    let mut s = case2().0;
    s.active[0].bodies[0].center_of_mass[2] = f64::INFINITY;
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].center_of_mass[2]"
    );
    let mut s = case2().0;
    s.active[0].bodies[0].orientation[0][0] = 2.0;
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].orientation"
    );
    let mut s = case2().0;
    s.active[0].bodies[0].orientation[2][2] = -1.0; // a reflection
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].orientation"
    );
    let mut s = case2().0;
    s.active[0].bodies[0].inertia = BodyInertia::Box {
        dims: [0.1, 0.0, 0.1],
    };
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].dims[1]"
    );
    let mut s = case2().0;
    s.active[0].bodies[0].inertia = BodyInertia::Tensor {
        tensor: [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    };
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].inertia.tensor"
    );
    s.active[0].bodies[0].inertia = BodyInertia::Tensor {
        tensor: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]],
    };
    assert_eq!(
        field_of(BodySystemChain::new(&s)),
        "active[0].bodies[0].inertia.tensor"
    );
    let mut s = case2().0;
    s.passive.bodies.clear();
    assert_eq!(field_of(BodySystemChain::new(&s)), "passive.bodies");
}

#[test]
fn bad_frames_and_gravity_name_their_field() {
    let mut s = case2().0;
    s.passive.origin[1] = f64::NAN;
    assert_eq!(field_of(BodySystemChain::new(&s)), "passive.origin[1]");
    let mut s = case2().0;
    s.passive.alpha = f64::NAN;
    assert_eq!(field_of(BodySystemChain::new(&s)), "passive.alpha");
    let mut s = case2().0;
    s.active[0].joint.a = f64::NEG_INFINITY;
    assert_eq!(field_of(BodySystemChain::new(&s)), "active[0].joint.a");
    let mut s = case2().0;
    s.gravity = f64::NAN;
    assert_eq!(field_of(BodySystemChain::new(&s)), "gravity");
}

#[test]
fn bad_motion_names_its_field() {
    assert_eq!(field_of(Quintic::new(0.0, 1.0, 0.0)), "trajectory.t_f");
    assert_eq!(field_of(Quintic::new(f64::NAN, 1.0, 1.0)), "trajectory.q0");
    assert_eq!(
        field_of(SampledTrajectory::new(&[(0.0, 0.0)], Interpolation::Linear)),
        "samples"
    );
    assert_eq!(
        field_of(SampledTrajectory::new(
            &[(0.0, 0.0), (1.0, 1.0), (1.0, 2.0)],
            Interpolation::Cubic
        )),
        "samples[2].t"
    );
    assert_eq!(
        field_of(SampledTrajectory::new(
            &[(0.0, 0.0), (1.0, f64::NAN)],
            Interpolation::Cubic
        )),
        "samples[1].q"
    );
    assert_eq!(
        field_of(TimeGrid::new(10.0, Discretisation::Step(0.0))),
        "h"
    );
    assert_eq!(
        field_of(TimeGrid::new(10.0, Discretisation::Step(f64::NAN))),
        "h"
    );
    assert_eq!(
        field_of(TimeGrid::new(-1.0, Discretisation::Step(1.0))),
        "t_f"
    );
    assert_eq!(
        field_of(TimeGrid::new(10.0, Discretisation::Intervals(0))),
        "N_d"
    );

    let chain = BodySystemChain::new(&case2().0).unwrap();
    let mut ws = chain.workspace();
    assert_eq!(field_of(chain.ground_loads(&mut ws, &[])), "joints");
    let bad = JointState {
        q: 0.0,
        qd: f64::NAN,
        qdd: 0.0,
    };
    assert_eq!(
        field_of(chain.ground_loads(&mut ws, &[bad])),
        "joints[0].qd"
    );
    let q = Trajectory::from(Quintic::new(0.0, 1.0, 1.0).unwrap());
    assert_eq!(
        field_of(chain.ground_loads_at(&mut ws, &[q.clone(), q.clone()], 0.0)),
        "motion"
    );
    assert_eq!(
        field_of(chain.ground_loads_at(&mut ws, &[q], f64::NAN)),
        "t"
    );
}

#[test]
fn bad_geometry_names_its_field() {
    assert_eq!(
        field_of(box_centroidal_inertia("cube", 0.0, [1.0; 3])),
        "cube.mass"
    );
    assert_eq!(field_of(contact_points(&[[0.03; 3]], 0.0)), "edge");
    assert_eq!(
        field_of(contact_points(&[[0.03, f64::NAN, 0.03]], 0.06)),
        "cube_centers[0][1]"
    );
    assert_eq!(
        field_of(contact_points(&[[0.03, 0.03, 0.5]], 0.06)),
        "cube_centers"
    );
    assert_eq!(field_of(convex_hull(&[[0.0, f64::NAN]])), "points[0][1]");
}
