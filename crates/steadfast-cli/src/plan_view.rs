//! `steadfast plan FILE --view OUT.html`: the whole plan in the 3-D viewer
//! (docs/viewer.md), one motion after another. Each rotation is analyzed as
//! `analyze` would (the viewer's own pipeline, potential and percentage
//! stability at the default tolerance); its bodies are put in the plan's
//! fixed order (cubes, then sub-links) so that the page draws one robot,
//! and times, grid steps and class intervals are offset by the moves
//! before it. Attach and detach take no time and show as nothing moving.
//! The contacts drawn are those of every move (they change from move to
//! move); no single support polygon is drawn.

use steadfast::dynamics::BodySystemId;
use steadfast::motion::MotionScenario;

use crate::analyze::{self, MotionRequest};
use crate::percentage::PercentageArgs;
use crate::view::{json_of, motion_data, page, BodyInfo, MotionReport, MotionView, ViewData};
use crate::Failure;

/// One rotation of the plan: its scenario and, per body list (passive,
/// active), the plan part behind each body.
pub(crate) struct PlanMotion {
    pub(crate) scenario: MotionScenario,
    pub(crate) parts: [Vec<usize>; 2],
}

/// The page of the plan's rotations, drawn as one motion of `n_parts`
/// bodies.
pub(crate) fn plan_page(
    title: &str,
    moves: &[PlanMotion],
    n_parts: usize,
) -> Result<String, Failure> {
    let args = PercentageArgs::default();
    let req = MotionRequest::defaults(&args);
    let mut merged: Option<MotionView> = None;
    let (mut t0, mut k0) = (0.0, 0usize);
    for (i, pm) in moves.iter().enumerate() {
        let m = analyze::analyze_scenario(pm.scenario.clone(), &req)?;
        let mut v = motion_data(&m, &format!("move {}", i + 1))?;
        // Body k of this move is plan part order[k].
        let order: Vec<usize> = v
            .bodies
            .iter()
            .map(|b| match b.system {
                Some(BodySystemId::Active { .. }) => pm.parts[1][b.body],
                _ => pm.parts[0][b.body],
            })
            .collect();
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
    let data =
        merged.ok_or_else(|| Failure::Input("--view: the plan has no rotation to show".into()))?;
    Ok(page(title, &json_of(&ViewData::Motion(data))?))
}
