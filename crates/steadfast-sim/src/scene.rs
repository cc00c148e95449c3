//! The rapier scene: ground, passive body on ball colliders at the contact
//! points, the active body systems as multibody links, the loads.

use rapier3d_f64::prelude::*;
use steadfast::motion::MotionScenario;
use steadfast::scenario::Scenario;
use steadfast::{Contact, ContactSet, Error, Result};

use crate::{Sample, SimSettings, Simulation};

type V = Vector;

fn v3(a: [f64; 3]) -> V {
    V::new(a[0], a[1], a[2])
}

/// Rows `m[i][j]` to a rapier matrix.
fn mat(m: [[f64; 3]; 3]) -> Matrix {
    Matrix::from_cols(
        V::new(m[0][0], m[1][0], m[2][0]),
        V::new(m[0][1], m[1][1], m[2][1]),
        V::new(m[0][2], m[1][2], m[2][2]),
    )
}

fn na_mat(m: &nalgebra::Matrix3<f64>) -> Matrix {
    mat(std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])))
}

fn na_v(v: &nalgebra::Vector3<f64>) -> V {
    V::new(v.x, v.y, v.z)
}

/// The contacts must lie on one horizontal ground plane z = z₀ with normal
/// +z: that is the ground the scene builds. Returns z₀.
fn ground_plane(contacts: &[Contact]) -> Result<f64> {
    let z0 = contacts.first().map_or(0.0, |c| c.position[2]);
    for (i, c) in contacts.iter().enumerate() {
        let n = c.normal;
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if (n[0] / len).abs() > 1e-9 || (n[1] / len).abs() > 1e-9 || n[2] <= 0.0 {
            return Err(Error::invalid(
                format!("contacts[{i}].normal"),
                "simulate needs every contact on the horizontal ground (normal +z)",
            ));
        }
        if (c.position[2] - z0).abs() > 1e-9 {
            return Err(Error::invalid(
                format!("contacts[{i}].position"),
                format!(
                    "simulate needs every contact on one ground plane: z = {} here, {z0} at contacts[0]",
                    c.position[2]
                ),
            ));
        }
    }
    Ok(z0)
}

/// A driven joint: the link's rapier body and its active body system.
struct Driven {
    link: RigidBodyHandle,
    joint: MultibodyJointHandle,
}

/// The world, the passive body and what drives it.
struct Scene {
    world: PhysicsWorld,
    passive: RigidBodyHandle,
    com0: V,
    /// Forces fixed in the world, at points fixed in the body (body frame).
    forces: Vec<(V, V)>,
    torques: Vec<V>,
}

impl Scene {
    fn new(settings: &SimSettings, gravity: V) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = gravity;
        let p = &mut world.integration_parameters;
        p.dt = settings.dt;
        p.num_solver_iterations = settings.solver_iterations;
        p.length_unit = settings.length_unit;
        // One isotropic cone per contact point, |f_t| ≤ μ f_n (docs/simulate.md).
        p.friction_model = match settings.friction {
            crate::EngineFriction::Coulomb => FrictionModel::Coulomb,
            crate::EngineFriction::Simplified => FrictionModel::Simplified,
        };
        Self {
            world,
            passive: RigidBodyHandle::invalid(),
            com0: V::ZERO,
            forces: Vec::new(),
            torques: Vec::new(),
        }
    }

    /// The ground: a fixed box whose top face is z = z₀, friction 1 so that
    /// the product rule leaves each contact its own μ.
    fn ground(&mut self, z0: f64) {
        let w = &mut self.world;
        let g = w
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(V::new(0.0, 0.0, z0 - 1.0)));
        let c = ColliderBuilder::cuboid(100.0, 100.0, 1.0)
            .friction(1.0)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .restitution(0.0)
            .restitution_combine_rule(CoefficientCombineRule::Min);
        w.colliders.insert_with_parent(c, g, &mut w.bodies);
    }

    /// The passive body at the identity pose (its frame is F_0), with a ball
    /// of radius r touching the ground at every contact point.
    fn passive(
        &mut self,
        mass: f64,
        com: V,
        inertia: Matrix,
        contacts: &[Contact],
        mu: f64,
        r: f64,
    ) {
        let w = &mut self.world;
        let h = w.bodies.insert(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::with_inertia_matrix(
                    com, mass, inertia,
                )),
        );
        for c in contacts {
            let p = v3(c.position) + V::new(0.0, 0.0, r);
            let ball = ColliderBuilder::ball(r)
                .translation(p)
                .density(0.0)
                .friction(c.mu.unwrap_or(mu))
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .restitution(0.0)
                .restitution_combine_rule(CoefficientCombineRule::Min);
            w.colliders.insert_with_parent(ball, h, &mut w.bodies);
        }
        self.passive = h;
        self.com0 = com;
    }

    /// Re-applies the external loads at the body's current pose.
    fn apply_loads(&mut self) {
        let b = &mut self.world.bodies[self.passive];
        b.reset_forces(false);
        b.reset_torques(false);
        let pose = *b.position();
        for (f, p) in &self.forces {
            b.add_force_at_point(*f, pose.transform_point(*p), false);
        }
        for t in &self.torques {
            b.add_torque(*t, false);
        }
    }

    fn sample(&self, t: f64) -> Sample {
        let b = &self.world.bodies[self.passive];
        let d = b.center_of_mass() - self.com0;
        let q = *b.rotation();
        let rotation = 2.0 * q.w.abs().min(1.0).acos();
        let up = q * V::Z;
        Sample {
            t,
            displacement_m: (d.x * d.x + d.y * d.y).sqrt(),
            vertical_m: d.z,
            rotation_deg: rotation.to_degrees(),
            tilt_deg: up.z.clamp(-1.0, 1.0).acos().to_degrees(),
            tracking_error_deg: 0.0,
        }
    }
}

/// Steps between two progress reports: often enough for a bar to move,
/// rare enough to cost nothing beside a rapier step.
const PROGRESS_EVERY: usize = 256;

/// Runs `steps` steps of `scene`, calling `drive(scene, t_next)` before each,
/// `track(scene, t)` after each and `progress(done, steps)` every
/// [`PROGRESS_EVERY`] steps and at the end; samples at `times`.
fn run(
    mut scene: Scene,
    settings: &SimSettings,
    steps: usize,
    times: &[f64],
    mut drive: impl FnMut(&mut Scene, f64),
    mut track: impl FnMut(&Scene, f64) -> f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Simulation {
    let dt = settings.dt;
    let th = settings.thresholds;
    let mut samples = Vec::with_capacity(times.len());
    let mut next = 0;
    let (mut max_d, mut max_r, mut max_t, mut max_e) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut moved_at = None;
    let record = |s: Sample, samples: &mut Vec<Sample>, next: &mut usize| {
        while *next < times.len() && times[*next] <= s.t + 0.5 * dt {
            samples.push(Sample {
                t: times[*next],
                ..s
            });
            *next += 1;
        }
    };
    // The start pose itself (rapier updates the mass centre only in a step).
    let s0 = Sample {
        t: 0.0,
        displacement_m: 0.0,
        vertical_m: 0.0,
        rotation_deg: 0.0,
        tilt_deg: 0.0,
        tracking_error_deg: 0.0,
    };
    record(s0, &mut samples, &mut next);
    for i in 0..steps {
        let t = (i + 1) as f64 * dt;
        drive(&mut scene, t);
        scene.apply_loads();
        scene.world.step();
        let mut s = scene.sample(t);
        s.tracking_error_deg = track(&scene, t);
        max_d = max_d.max(s.displacement_m);
        max_r = max_r.max(s.rotation_deg);
        max_t = max_t.max(s.tilt_deg);
        max_e = max_e.max(s.tracking_error_deg);
        if moved_at.is_none() && th.exceeded(&s) {
            moved_at = Some(t);
        }
        record(s, &mut samples, &mut next);
        if (i + 1) % PROGRESS_EVERY == 0 || i + 1 == steps {
            progress(i + 1, steps);
        }
    }
    Simulation {
        outcome: if moved_at.is_some() {
            crate::Outcome::Moved
        } else {
            crate::Outcome::Stayed
        },
        max_displacement_m: max_d,
        max_rotation_deg: max_r,
        max_tilt_deg: max_t,
        max_tracking_error_deg: max_e,
        moved_at,
        samples,
        settings: *settings,
    }
}

/// A static scenario: one rigid body of the scenario's mass at its centre
/// of mass, on balls at its contact points, under its forces and moments,
/// for `settings.duration`. Its inertia is that of a solid box spanning the
/// footprint and twice the height of the mass centre (a static scenario
/// gives none; it changes how fast the body moves, not whether).
pub fn simulate_static(s: &Scenario, settings: &SimSettings) -> Result<Simulation> {
    simulate_static_with_progress(s, settings, &mut |_, _| {})
}

/// [`simulate_static`], calling `progress(done, total)` every few hundred
/// time steps (for a progress bar; the library itself prints nothing).
pub fn simulate_static_with_progress(
    s: &Scenario,
    settings: &SimSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Simulation> {
    settings.validate()?;
    let loads = s
        .loads
        .as_ref()
        .ok_or_else(|| {
            Error::invalid(
                "loads",
                "simulate needs `loads` (mass, centre of mass): a ground reaction alone has no body",
            )
        })?
        .to_loads()?;
    ContactSet::new(&s.contacts, s.mu)?;
    let z0 = ground_plane(&s.contacts)?;
    if loads.mass <= 0.0 {
        return Err(Error::invalid(
            "loads.mass",
            "simulate needs a body of positive mass",
        ));
    }
    let com = v3(loads.center_of_mass);
    let h = com.z - z0;
    if h <= 0.0 {
        return Err(Error::invalid(
            "loads.center_of_mass",
            "must be above the ground plane of the contacts for simulate",
        ));
    }
    // The passive body and one ball per contact.
    let steps = settings.steps(settings.duration, "the duration", s.contacts.len() + 1)?;
    let (mut lo, mut hi) = (com, com);
    for c in &s.contacts {
        lo = lo.min(v3(c.position));
        hi = hi.max(v3(c.position));
    }
    let (lx, ly, lz) = (hi.x - lo.x, hi.y - lo.y, 2.0 * h);
    let m = loads.mass;
    let inertia = Matrix::from_diagonal(V::new(
        m / 12.0 * (ly * ly + lz * lz),
        m / 12.0 * (lx * lx + lz * lz),
        m / 12.0 * (lx * lx + ly * ly),
    ));
    let mut scene = Scene::new(settings, v3(loads.gravity));
    scene.ground(z0);
    scene.passive(m, com, inertia, &s.contacts, s.mu, settings.contact_radius);
    scene.forces = loads
        .forces
        .iter()
        .map(|f| (v3(f.force), v3(f.point)))
        .collect();
    scene.torques = loads.moments.iter().map(|&t| v3(t)).collect();
    let times: Vec<f64> = (0..=20)
        .map(|k| settings.duration * k as f64 / 20.0)
        .collect();
    Ok(run(
        scene,
        settings,
        steps,
        &times,
        |_, _| {},
        |_, _| 0.0,
        progress,
    ))
}

/// A motion scenario over its t_f: the passive body system as one free
/// rigid body (catalogue mass, mass centre and inertia, eq. 5.1) on balls at
/// the contact points; each active body system a multibody link with its
/// mass and inertia (eqs. 5.2–5.9), jointed to the one before about
/// u_3^(k−1) and driven along θ_k(t).
pub fn simulate_motion(s: &MotionScenario, settings: &SimSettings) -> Result<Simulation> {
    simulate_motion_with_progress(s, settings, &mut |_, _| {})
}

/// [`simulate_motion`], calling `progress(done, total)` every few hundred
/// time steps (for a progress bar; the library itself prints nothing).
pub fn simulate_motion_with_progress(
    s: &MotionScenario,
    settings: &SimSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Simulation> {
    settings.validate()?;
    let model = s.build()?;
    let contacts = s.contact_points()?;
    let z0 = ground_plane(&contacts)?;
    let grid = model.grid();
    let t_f = grid.time(grid.len() - 1).unwrap_or(0.0);
    let chain = model
        .chain()
        .ok_or_else(|| Error::invalid("robot", "the simulation drives I-Cubes body systems"))?;
    // The passive body, one ball per contact, one body per active system.
    let colliders = 1 + contacts.len() + chain.joint_count();
    let steps = settings.steps(t_f, "the motion's t_f", colliders)?;
    let mut ws = model.workspace();
    model.ground_reaction(&mut ws, 0.0)?;
    let pb = chain.passive();
    let mut scene = Scene::new(settings, V::new(0.0, 0.0, -chain.gravity()));
    scene.ground(z0);
    scene.passive(
        pb.mass,
        v3(pb.center_of_mass),
        mat(pb.inertia),
        &contacts,
        s.mu,
        settings.contact_radius,
    );
    let mut driven = Vec::with_capacity(chain.joint_count());
    let mut parent = (scene.passive, Pose::IDENTITY);
    let mut anchor = v3(chain.passive_origin());
    for (k, l) in chain.links().iter().enumerate() {
        let st = ws.body_systems().and_then(|w| w.link(k)).ok_or_else(|| {
            Error::invalid(format!("robot.active[{k}]"), "no state after evaluation")
        })?;
        let pose = Pose::from_parts(na_v(&st.origin), Rotation::from_mat3(&na_mat(&st.rotation)));
        let w = &mut scene.world;
        let h = w.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(pose)
                .can_sleep(false)
                .additional_mass_properties(MassProperties::with_inertia_matrix(
                    v3(l.body.center_of_mass),
                    l.body.mass,
                    mat(l.body.inertia),
                )),
        );
        // The joint frame: origin on the axis, x along u_3^(k−1).
        let frame = Pose::from_parts(anchor, Rotation::from_rotation_arc(V::X, na_v(&st.axis)));
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(parent.1.inverse() * frame)
            .local_frame2(pose.inverse() * frame)
            .contacts_enabled(false)
            .build();
        let j = w
            .multibody_joints
            .insert_kinematic(parent.0, h, joint, true)
            .ok_or_else(|| {
                Error::invalid(format!("robot.active[{k}]"), "rapier refused the joint")
            })?;
        driven.push(Driven { link: h, joint: j });
        parent = (h, pose);
        anchor = na_v(&st.origin);
    }
    let times: Vec<f64> = grid.times().collect();
    let q0: Vec<f64> = model.trajectories().iter().map(|m| m.eval(0.0).q).collect();
    let dt = settings.dt;
    let drive = |sc: &mut Scene, t: f64| {
        for (d, (m, q0)) in driven.iter().zip(model.trajectories().iter().zip(&q0)) {
            let Some((mb, link_id)) = sc.world.multibody_joints.get_mut(d.joint) else {
                continue;
            };
            let link = mb.link(link_id).expect("link of its joint");
            let (q, at) = (link.joint.coords()[3], link.assembly_id());
            let target = m.eval(t).q - q0;
            mb.generalized_velocity_mut()[at] = (target - q) / dt;
        }
    };
    let mut ws2 = model.workspace();
    let track = |sc: &Scene, t: f64| -> f64 {
        if model.ground_reaction(&mut ws2, t).is_err() {
            return f64::NAN;
        }
        let passive = *sc.world.bodies[sc.passive].rotation();
        let mut worst = 0.0f64;
        for (k, d) in driven.iter().enumerate() {
            let Some(st) = ws2.body_systems().and_then(|w| w.link(k)) else {
                continue;
            };
            // The link relative to the passive body, against θ(t) from F_0.
            let rel = passive.inverse() * *sc.world.bodies[d.link].rotation();
            let want = Rotation::from_mat3(&na_mat(&st.rotation));
            worst = worst.max(rel.angle_between(want).to_degrees());
        }
        worst
    };
    Ok(run(scene, settings, steps, &times, drive, track, progress))
}
