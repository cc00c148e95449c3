//! `steadfast plan FILE --view OUT.html`: the whole plan in the 3-D viewer
//! (docs/viewer.md), one motion after another. Each move is analyzed as
//! `analyze` would (the viewer's own pipeline, potential and percentage
//! stability at the default tolerance); its bodies are put in the plan's
//! fixed order (cubes, then sub-links) so that the page draws one robot,
//! and times, grid steps and class intervals are offset by the moves
//! before it. A simultaneous move or a tilt is a URDF tree whose every body
//! is a link of its own: its box is that link's collision box. Attach and
//! detach take no time and show as nothing moving. The contacts drawn are
//! those of every move (they change from move to move); no single support
//! polygon is drawn. The terrain's step is drawn as a box.

use steadfast::dynamics::BodySystemId;
use steadfast::icubes::BodyInertia;
use steadfast::icubes::CUBE_EDGE;
use steadfast::motion::MotionModel;
use steadfast_plan::motions::Step;
use steadfast_plan::{configuration_bodies, Configuration, PlanMotion, Terrain};

use crate::analyze::{self, MotionRequest};
use crate::percentage::PercentageArgs;
use crate::view::{json_of, motion_data, page, BodyInfo, MotionReport, MotionView, ViewData};
use crate::Failure;

/// The plan part (cube i, or sub-link n_cubes + 2l + s) of a body written
/// as a URDF link by the planner: `cube{i}`, `link{l}_section{s}`.
fn part_of(name: &str, n_cubes: usize) -> Option<usize> {
    if let Some(i) = name.strip_prefix("cube") {
        return i.parse::<usize>().ok()?.checked_sub(1);
    }
    let (l, s) = name.strip_prefix("link")?.split_once("_section")?;
    let (l, s) = (l.parse::<usize>().ok()?, s.parse::<usize>().ok()?);
    Some(n_cubes + 2 * l.checked_sub(1)? + s.checked_sub(1)?)
}

/// Every part's pose at time t of a tree move from `start`: its collision
/// box (the planner writes each body's box) as the frames carry it: G,
/// then Ĉ (columns the body axes) row by row.
fn tree_poses(
    model: &MotionModel,
    start: &Configuration,
    n_parts: usize,
    t: f64,
) -> Result<Vec<[f64; 12]>, Failure> {
    let mut ws = model.workspace();
    let mut out = vec![[0.0; 12]; n_parts];
    for lp in model.link_poses(&mut ws, t)? {
        let k = part_of(&lp.name, start.cubes.len())
            .filter(|&k| k < n_parts)
            .ok_or_else(|| {
                Failure::Internal(format!("a tree link not of the plan: {}", lp.name))
            })?;
        let b = lp
            .collision_box
            .ok_or_else(|| Failure::Internal(format!("{} has no box", lp.name)))?;
        let mut v = [0.0; 12];
        v[..3].copy_from_slice(&b.center);
        for i in 0..3 {
            v[3 + 3 * i..6 + 3 * i].copy_from_slice(&b.rotation[i]);
        }
        out[k] = v;
    }
    Ok(out)
}

/// The step of `terrain` as a box to draw: from its face (x = x_s d) to
/// 3d beyond the farthest part, 2d beyond the parts on either side in y,
/// from the ground to its top (the step itself has no end).
fn step_box(terrain: &Terrain, frames: &[crate::view::Frame]) -> Option<[[f64; 3]; 2]> {
    let s = terrain.step?;
    let d = CUBE_EDGE;
    let (mut hi_x, mut lo_y, mut hi_y) = (f64::MIN, f64::MAX, f64::MIN);
    for p in frames.iter().flat_map(|f| &f.poses) {
        hi_x = hi_x.max(p[0]);
        lo_y = lo_y.min(p[1]);
        hi_y = hi_y.max(p[1]);
    }
    if lo_y > hi_y {
        return None; // no frame: nothing to draw it beside
    }
    let x0 = f64::from(s.x) * d;
    Some([
        [x0, lo_y - 2.0 * d, 0.0],
        [
            hi_x.max(x0) + 3.0 * d,
            hi_y + 2.0 * d,
            f64::from(s.height) * d,
        ],
    ])
}

/// The page of the plan's motions, drawn as one motion of `n_parts`
/// bodies, with the terrain's step.
pub(crate) fn plan_page(
    title: &str,
    moves: &[Step],
    n_parts: usize,
    terrain: &Terrain,
) -> Result<String, Failure> {
    let args = PercentageArgs::default();
    let req = MotionRequest::defaults(&args);
    let mut merged: Option<MotionView> = None;
    let (mut t0, mut k0) = (0.0, 0usize);
    for (i, step) in moves.iter().enumerate() {
        let m = match &step.motion {
            PlanMotion::Chain { scenario, .. } => {
                analyze::analyze_scenario((*scenario).clone(), &req)?
            }
            PlanMotion::Tree { scenario, urdf } => {
                analyze::analyze_urdf_scenario((*scenario).clone(), urdf, &req)?
            }
        };
        let mut v = motion_data(&m, &format!("move {}", i + 1))?;
        // Body k of this move is plan part order[k]; a tree move's frames
        // are posed here, part by part.
        let order: Vec<usize> = match &step.motion {
            PlanMotion::Chain { parts, .. } => v
                .bodies
                .iter()
                .map(|b| match b.system {
                    Some(BodySystemId::Active { .. }) => parts[1][b.body],
                    _ => parts[0][b.body],
                })
                .collect(),
            PlanMotion::Tree { .. } => {
                let start = &step.from;
                for f in v.frames.iter_mut() {
                    f.poses = tree_poses(&m.model, start, n_parts, f.t)?;
                }
                v.bodies = configuration_bodies(start)
                    .iter()
                    .enumerate()
                    .map(|(k, b)| BodyInfo {
                        system: Some(BodySystemId::Passive),
                        body: k,
                        link: None,
                        mass: b.mass,
                        dims: match b.inertia {
                            BodyInertia::Box { dims } => Some(dims),
                            _ => None,
                        },
                    })
                    .collect();
                (0..n_parts).collect()
            }
        };
        let out = merged.get_or_insert_with(|| MotionView {
            title: title.to_string(),
            file: title.to_string(),
            report: MotionReport {
                scenario: Some(title.to_string()),
                friction: v.report.friction.clone(),
                mu: v.report.mu,
                h: v.report.h,
                instants: 0,
                tolerance: v.report.tolerance,
                assessor: v.report.assessor,
                intervals: Vec::new(),
                executable: true,
            },
            t_f: 0.0,
            contacts: Vec::new(),
            support_polygon: Vec::new(),
            max_force: 0.0,
            bodies: Vec::new(),
            frames: Vec::new(),
            note: None,
            terrain: Vec::new(),
        });
        if out.bodies.is_empty() {
            let mut bodies: Vec<Option<BodyInfo>> = (0..n_parts).map(|_| None).collect();
            for (k, b) in v.bodies.iter().enumerate() {
                bodies[order[k]] = Some(BodyInfo {
                    system: Some(BodySystemId::Passive),
                    body: order[k],
                    link: None,
                    mass: b.mass,
                    dims: b.dims,
                });
            }
            out.bodies = bodies
                .into_iter()
                .collect::<Option<Vec<_>>>()
                .ok_or_else(|| Failure::Internal("a plan part without a body".into()))?;
        }
        for mut f in v.frames.drain(..) {
            let mut poses = vec![[0.0; 12]; n_parts];
            for (k, p) in f.poses.iter().enumerate() {
                poses[order[k]] = *p;
            }
            f.poses = poses;
            f.t += t0;
            f.step += k0;
            out.frames.push(f);
        }
        for mut iv in v.report.intervals.drain(..) {
            iv.from += t0;
            iv.to += t0;
            iv.first_step += k0;
            iv.last_step += k0;
            out.report.intervals.push(iv);
        }
        out.report.instants += v.report.instants;
        out.report.executable &= v.report.executable;
        out.contacts.extend(v.contacts.iter().copied());
        out.max_force = out.max_force.max(v.max_force);
        t0 += v.t_f;
        k0 += v.report.instants;
        out.t_f = t0;
    }
    let mut data =
        merged.ok_or_else(|| Failure::Input("--view: the plan has no rotation to show".into()))?;
    data.terrain.extend(step_box(terrain, &data.frames));
    Ok(page(title, &json_of(&ViewData::Motion(data))?))
}
