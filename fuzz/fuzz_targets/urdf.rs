//! `urdf`: a URDF text parsed, built into the kinematic tree, and, with a
//! fixed small motion (every moving joint a quintic over 1 s, N_d = 4, μ =
//! 0.5), into a motion model whose ground loads (the recursive
//! Newton–Euler of §5.2–5.3 over the tree) are evaluated and analyzed at a
//! few instants, on trees bounded to fit the time limit.
#![cfg_attr(feature = "libfuzzer", no_main)]

use std::collections::BTreeMap;

use steadfast::contact::{Contact, FrictionModel};
use steadfast::dynamics::TrajectorySpec;
use steadfast::motion::{assess_instant, AnalysisOptions, DiscretisationSpec, PotentialOnly};
use steadfast::urdf::{
    UrdfContactsSpec, UrdfMotionScenario, UrdfRobotSpec, DEFAULT_CONTACT_TOLERANCE,
};
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;
use steadfast_fuzz::MAX_LINKS;

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

/// The fixed scenario around the fuzzed URDF: base frame = F_0, contacts
/// from the base link's collision geometry (§5.6) or, when it gives none,
/// a 0.1 m square under the base.
fn scenario(motion: BTreeMap<String, TrajectorySpec>, geometry: bool) -> UrdfMotionScenario {
    let square = [[0.05, 0.05], [-0.05, 0.05], [-0.05, -0.05], [0.05, -0.05]];
    UrdfMotionScenario {
        name: None,
        description: None,
        robot: UrdfRobotSpec {
            urdf: "fuzz.urdf".into(),
            base_xyz: [0.0; 3],
            base_rpy: [0.0; 3],
            gravity: 9.81,
            posture: Default::default(),
            base: Default::default(),
        },
        motion,
        discretisation: DiscretisationSpec {
            h: None,
            n_d: Some(4),
            t_f: Some(1.0),
        },
        mu: 0.5,
        friction: FrictionModel::default(),
        contacts: if geometry {
            UrdfContactsSpec::Geometry
        } else {
            UrdfContactsSpec::List(
                square
                    .iter()
                    .map(|&[x, y]| Contact::ground([x, y, 0.0]))
                    .collect(),
            )
        },
        contact_tolerance: DEFAULT_CONTACT_TOLERANCE,
        h_s: None,
        stance_tolerance: None,
    }
}

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok((_, tree)) = scenario(BTreeMap::new(), true).tree(text) else {
        return;
    };
    if tree.links().len() > MAX_LINKS {
        return;
    }
    let motion: BTreeMap<String, TrajectorySpec> = tree
        .joint_names()
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let qf = if k % 2 == 0 { 0.5 } else { -0.5 };
            let spec = TrajectorySpec::Quintic {
                q0: 0.0,
                qf,
                t_f: 1.0,
            };
            (name.clone(), spec)
        })
        .collect();
    let model = match scenario(motion.clone(), true).build(text) {
        Ok(m) => m,
        Err(_) => match scenario(motion, false).build(text) {
            Ok(m) => m,
            Err(_) => return,
        },
    };
    let mut ws = model.workspace();
    let mut q = vec![0.0; model.joint_count()];
    for k in 0..=4 {
        let t = 0.25 * k as f64;
        model.joint_angles(t, &mut q);
        if let Ok(reaction) = model.ground_reaction(&mut ws, t) {
            let _ = assess_instant(&PotentialOnly, model.problem(), &reaction);
        }
    }
    let _ = model.analyze(&PotentialOnly, &AnalysisOptions::default());
});
