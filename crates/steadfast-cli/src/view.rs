//! `steadfast view FILE [-o view.html]`: one self-contained HTML page with a
//! 3-D viewer of a motion (the robot posed along its trajectory, coloured by
//! its stability class, the ground reaction at the centre of pressure, a
//! timeline of the class intervals and PS(t)) or of a static scenario (the
//! body, its contacts, the friction pyramids or cones and the evidence of
//! the verdict). The thesis' closing chapter (ch. 7) asks for such a
//! simulator of I-Cube motions. `steadfast report` embeds the same section.
//!
//! The page is assets/viewer.{html,css,js} around vendored three.js
//! (assets/vendor/three, docs/viewer.md), all inlined, with the data as
//! embedded JSON: nothing is fetched, so it works offline from file://.
//! Every pose comes from the library's kinematics
//! ([`MotionModel::body_poses`], §5.2.1; a URDF robot's links from its
//! tree's forward recursion, drawn as spheres at their mass centres); the
//! page only draws.

use serde::Serialize;
use steadfast::contact::ContactProblem;
use steadfast::dynamics::BodySystemId;
use steadfast::motion::{MotionModel, MotionWorkspace, RobotDynamics};
use steadfast::scenario::Scenario;
use steadfast::stability::Verdict;
use steadfast::{FrictionModel, GroundReaction};

use crate::analyze::{self, Motion, MotionRequest};
use steadfast::analysis::StaticReport;

use crate::check::check_out;
use crate::input::Input;
use crate::percentage::PercentageArgs;
use crate::Failure;
use steadfast::scenario::Kind;

mod digits;
mod scene;
use digits::{round, round3};
use scene::{body_box, generators, ground_z, support_polygon, BodyBox};

const THREE: &str = include_str!("../assets/vendor/three/three.bundle.min.js");
const THREE_LICENSE: &str = include_str!("../assets/vendor/three/LICENSE");
const VIEWER_JS: &str = include_str!("../assets/viewer.js");
const VIEWER_CSS: &str = include_str!("../assets/viewer.css");
const VIEWER_HTML: &str = include_str!("../assets/viewer.html");

/// At most this many frames (posed instants) go into a page.
pub const MAX_FRAMES: usize = 1200;
/// The bytes of frame data a page may hold (three.js takes about 0.77 MB):
/// fewer frames for robots with many bodies, so a page stays under 2 MB.
pub const FRAME_BUDGET_BYTES: usize = 1_000_000;
/// Per-frame JSON size estimate: fixed part and per body (12 numbers).
const FRAME_BYTES: usize = 160;
const BODY_BYTES: usize = 120;

/// Marks the viewer section, so that a page's own text can be told apart.
pub const SECTION_START: &str = "<!-- steadfast viewer -->";
/// End of the viewer section.
pub const SECTION_END: &str = "<!-- /steadfast viewer -->";

/// `steadfast view FILE`: writes the page to `out` (default `view.html`).
pub fn view(
    file: &str,
    out: Option<&str>,
    step: Option<f64>,
    friction: Option<FrictionModel>,
) -> Result<String, Failure> {
    let out = out.unwrap_or("view.html");
    let input = Input::read(file)?;
    let file = input.name.as_str();
    let kind = input.kind();
    if kind == Kind::Plan {
        return Err(Failure::Input(format!(
            "{file}: a planning problem (it has {}): `view` does not read it; \
             `steadfast plan FILE --view OUT.html` writes the viewer page of its plan",
            kind.mark()
        )));
    }
    let (page, what) = if kind != Kind::Static {
        let args = PercentageArgs::default();
        let req = MotionRequest {
            step,
            friction,
            ..MotionRequest::defaults(&args)
        };
        let m = analyze::analyze(&input, &req, "view")?;
        let data = motion_data(&m, file)?;
        let frames = data.frames.len();
        let title = data.title.clone();
        (
            page(&title, &json_of(&ViewData::Motion(data))?),
            format!("{frames} frames"),
        )
    } else {
        if step.is_some() {
            return Err(Failure::Input(
                "--step: only a motion scenario (one with a [robot] table) has a time step".into(),
            ));
        }
        let args = PercentageArgs::default();
        let (sc, problem, reaction, check) = check_out(&input, friction, true, &args, "view")?;
        let data = static_data(file, &sc, &problem, &reaction, &check)?;
        let title = data.title.clone();
        (
            page(&title, &json_of(&ViewData::Static(data))?),
            "static scenario".to_string(),
        )
    };
    crate::output::write_atomic(std::path::Path::new(out), page.as_bytes())?;
    Ok(format!("wrote {out} ({} bytes, {what})\n", page.len()))
}

/// The viewer section of a motion, for `report`.
pub(crate) fn motion_section(m: &Motion, file: &str) -> Result<String, Failure> {
    Ok(section(&json_of(&ViewData::Motion(motion_data(m, file)?))?))
}

/// The viewer section of a static scenario, for `report`.
pub(crate) fn static_section(
    file: &str,
    sc: &Scenario,
    problem: &ContactProblem,
    reaction: &GroundReaction,
    check: &StaticReport,
) -> Result<String, Failure> {
    let data = static_data(file, sc, problem, reaction, check)?;
    Ok(section(&json_of(&ViewData::Static(data))?))
}

/// What the page reads: its `kind` says which viewer to build.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub(crate) enum ViewData<'a> {
    Motion(MotionView),
    Static(StaticView<'a>),
}

/// A body's fixed properties; its pose is in every frame.
#[derive(Serialize)]
pub(crate) struct BodyInfo {
    /// The I-Cubes body system it belongs to (none for a URDF link).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) system: Option<BodySystemId>,
    /// Its index in that system (for a URDF link: in the tree, base 0).
    pub(crate) body: usize,
    /// The URDF link's name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) link: Option<String>,
    pub(crate) mass: f64,
    /// Box edges; `None` draws a sphere at the mass centre.
    pub(crate) dims: Option<[f64; 3]>,
}

/// Where a drawn body is at one instant: its mass centre and rotation.
struct Placed {
    center: [f64; 3],
    rotation: [[f64; 3]; 3],
}

/// The bodies drawn at `t` and their places. I-Cubes: every body of every
/// body system, from the library's kinematics (§5.2.1). A URDF robot: each
/// link with mass, as its collision box when it has one, else as a sphere
/// at its mass centre, read from the forward recursion of the instant's
/// Newton–Euler evaluation (eqs. 5.10–5.23 as the tree generalises them).
fn bodies_at(
    model: &MotionModel,
    ws: &mut MotionWorkspace,
    t: f64,
) -> Result<(Vec<BodyInfo>, Vec<Placed>), Failure> {
    if let RobotDynamics::Tree(_) = model.robot() {
        let links = model.link_poses(ws, t)?;
        let info = links
            .iter()
            .map(|l| BodyInfo {
                system: None,
                body: l.link,
                link: Some(l.name.clone()),
                mass: l.mass,
                dims: l.collision_box.map(|b| b.dims),
            })
            .collect();
        let placed = links
            .iter()
            .map(|l| match l.collision_box {
                Some(b) => Placed {
                    center: b.center,
                    rotation: b.rotation,
                },
                None => Placed {
                    center: l.center,
                    rotation: l.rotation,
                },
            })
            .collect();
        return Ok((info, placed));
    }
    let poses = model.body_poses(ws, t)?;
    let info = poses
        .iter()
        .map(|p| BodyInfo {
            system: Some(p.system),
            body: p.body,
            link: None,
            mass: p.mass,
            dims: p.dims,
        })
        .collect();
    let placed = poses
        .iter()
        .map(|p| Placed {
            center: p.center,
            rotation: p.rotation,
        })
        .collect();
    Ok((info, placed))
}

/// One posed instant of the grid.
#[derive(Serialize)]
#[allow(non_snake_case)]
pub(crate) struct Frame {
    /// Index of the grid instant in the analysis.
    pub(crate) step: usize,
    pub(crate) t: f64,
    pub(crate) class: &'static str,
    pub(crate) ps: Option<f64>,
    pub(crate) F_R: [f64; 3],
    pub(crate) M_O: [f64; 3],
    /// The centre of pressure on z = 0, when F_Rz > 0.
    pub(crate) cop: Option<[f64; 3]>,
    /// Per body, as in `bodies`: G (3) then Ĉ^(0,ai) row by row (9).
    pub(crate) poses: Vec<[f64; 12]>,
}

#[derive(Serialize)]
pub(crate) struct IntervalView {
    pub(crate) from: f64,
    pub(crate) to: f64,
    pub(crate) class: &'static str,
    pub(crate) first_step: usize,
    pub(crate) last_step: usize,
}

/// The analysis, less its per-instant table (the frames carry a sample).
#[derive(Serialize)]
pub(crate) struct MotionReport {
    pub(crate) scenario: Option<String>,
    pub(crate) friction: String,
    pub(crate) mu: f64,
    pub(crate) h: f64,
    pub(crate) instants: usize,
    pub(crate) tolerance: f64,
    pub(crate) assessor: &'static str,
    pub(crate) intervals: Vec<IntervalView>,
    pub(crate) executable: bool,
}

#[derive(Serialize)]
pub(crate) struct MotionView {
    pub(crate) title: String,
    pub(crate) file: String,
    pub(crate) report: MotionReport,
    pub(crate) t_f: f64,
    pub(crate) contacts: Vec<[f64; 3]>,
    /// The convex hull of the contacts on the ground, counter-clockwise.
    pub(crate) support_polygon: Vec<[f64; 2]>,
    /// Largest |F_R| over the frames, N (for the arrow scale).
    pub(crate) max_force: f64,
    pub(crate) bodies: Vec<BodyInfo>,
    pub(crate) frames: Vec<Frame>,
    /// A line the page adds under the viewer (how a URDF robot is drawn).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) note: Option<String>,
    /// Solid terrain above the ground (a plan's step), drawn as boxes:
    /// [lowest corner, highest corner], m.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) terrain: Vec<[[f64; 3]; 2]>,
}

#[derive(Serialize)]
struct ContactView {
    position: [f64; 3],
    normal: [f64; 3],
    mu: f64,
    /// Directions n + μ·(λ₁t₁ + λ₂t₂) of the friction set's edges (the
    /// pyramid's, or 24 generators of the cone), per unit normal force.
    generators: Vec<[f64; 3]>,
}

#[derive(Serialize)]
#[allow(non_snake_case)]
pub(crate) struct StaticView<'a> {
    title: String,
    file: String,
    report: &'a StaticReport,
    class: &'static str,
    friction: String,
    cone: bool,
    reference_point: [f64; 3],
    center_of_mass: Option<[f64; 3]>,
    F_R: [f64; 3],
    M_O: [f64; 3],
    cop: Option<[f64; 3]>,
    contacts: Vec<ContactView>,
    support_polygon: Vec<[f64; 2]>,
    ground_z: Option<f64>,
    body: BodyBox,
    /// Witness contact forces (world, N), when potentially stable.
    witness: Option<Vec<[f64; 3]>>,
    /// The certificate's wrench direction (c_F; c_M), when unstable.
    certificate: Option<[f64; 6]>,
    /// Where the CoM may go (docs/regions.md), when the scenario has a CoM
    /// to move and a pyramid model: the equilibrium region's vertices and
    /// the exact guaranteed region's pieces, CoM positions (m).
    region: Option<RegionView>,
}

#[derive(Serialize)]
struct RegionView {
    equilibrium: Vec<[f64; 3]>,
    /// None when the guaranteed region is not exact here (beyond the exact
    /// pieces' work bound, where it is bracketed along rays).
    guaranteed: Option<Vec<Vec<[f64; 3]>>>,
}

/// The regions of the CoM for the page: a layer over the verdict, so none
/// where `steadfast region` would have none to draw or would refuse (no
/// loads, the cone, a region that is not a polygon); that command says why.
fn region_view(sc: &Scenario, problem: &ContactProblem) -> Option<RegionView> {
    use steadfast::stability::{equilibrium_region, guaranteed_region, Region};
    let loads = sc.movable_loads().ok()?;
    if !problem.model().is_polyhedral() {
        return None;
    }
    let Region::Polygon { region } = equilibrium_region(problem, &loads).ok()? else {
        return None;
    };
    let guaranteed = if problem.contacts().is_planar_ground() {
        guaranteed_region(problem, &loads, &region, 16)
            .ok()?
            .exact_pieces(&region)
    } else {
        None
    };
    Some(RegionView {
        equilibrium: region.vertices.iter().map(|v| v.com).collect(),
        guaranteed,
    })
}

/// The centre of pressure on the plane z = `plane_z`
/// ([`GroundReaction::centre_of_pressure`], the library's, which the studio
/// shares).
pub(crate) fn centre_of_pressure(
    force: [f64; 3],
    moment: [f64; 3],
    origin: [f64; 3],
    plane_z: f64,
) -> Option<[f64; 3]> {
    GroundReaction { force, moment }.centre_of_pressure(origin, plane_z)
}

/// The grid instants that become frames: evenly spaced ones (at most
/// `max`) and those on either side of every class boundary (their PS and
/// class are exact; the bands use the refined boundaries themselves).
pub(crate) fn frame_steps(n: usize, boundaries: &[(usize, usize)], max: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let max = max.max(2);
    let mut steps: Vec<usize> = if n <= max {
        (0..n).collect()
    } else {
        let stride = (n - 1).div_ceil(max - 1);
        (0..n).step_by(stride).chain([n - 1]).collect()
    };
    // Keep within twice the budget however many boundaries there are.
    for &(a, b) in boundaries.iter().take(max / 2) {
        steps.extend([a, b]);
    }
    steps.sort_unstable();
    steps.dedup();
    steps
}

pub(crate) fn motion_data(m: &Motion, file: &str) -> Result<MotionView, Failure> {
    let a = &m.analysis;
    let model: &MotionModel = &m.model;
    let mut ws = model.workspace();
    let (bodies, _) = bodies_at(model, &mut ws, 0.0)?;
    let per_frame = FRAME_BYTES + BODY_BYTES * bodies.len();
    let max = (FRAME_BUDGET_BYTES / per_frame).clamp(2, MAX_FRAMES);
    let boundaries: Vec<(usize, usize)> = a
        .intervals()
        .iter()
        .map(|i| (i.first_step, i.last_step))
        .collect();
    let steps = frame_steps(a.steps().len(), &boundaries, max);
    let mut frames = Vec::with_capacity(steps.len());
    let mut max_force = 0f64;
    for k in steps {
        let st = &a.steps()[k];
        let (_, poses) = bodies_at(model, &mut ws, st.t)?;
        let f = st.reaction.force;
        max_force = max_force.max(f.iter().map(|x| x * x).sum::<f64>().sqrt());
        frames.push(Frame {
            step: k,
            t: round(st.t, 9),
            class: st.class().label(),
            ps: st.assessment.percentage.map(|p| round(p, 4)),
            F_R: round3(f, 6),
            M_O: round3(st.reaction.moment, 7),
            cop: centre_of_pressure(f, st.reaction.moment, model.problem().origin(), 0.0)
                .map(|p| round3(p, 6)),
            poses: poses
                .iter()
                .map(|p| {
                    let mut v = [0.0; 12];
                    for i in 0..3 {
                        v[i] = round(p.center[i], 6);
                        for j in 0..3 {
                            v[3 + 3 * i + j] = round(p.rotation[i][j], 5);
                        }
                    }
                    v
                })
                .collect(),
        });
    }
    let sc = &m.scenario;
    let frames_c = model.problem().contacts().frames();
    let contacts: Vec<[f64; 3]> = frames_c.iter().map(|c| c.position).collect();
    let support_polygon = support_polygon(frames_c)?;
    let title = sc.name.clone().unwrap_or_else(|| file.to_string());
    Ok(MotionView {
        title,
        file: file.to_string(),
        report: MotionReport {
            scenario: sc.name.clone(),
            friction: model.problem().model().to_string(),
            mu: sc.mu,
            h: model.grid().step(),
            instants: model.grid().len(),
            tolerance: m.options.tolerance,
            assessor: m.assessor.label(),
            intervals: a
                .intervals()
                .iter()
                .map(|i| IntervalView {
                    from: i.from,
                    to: i.to,
                    class: i.class.label(),
                    first_step: i.first_step,
                    last_step: i.last_step,
                })
                .collect(),
            executable: a.executable(),
        },
        t_f: a.steps().last().map_or(0.0, |s| s.t),
        contacts,
        support_polygon,
        max_force,
        note: matches!(model.robot(), RobotDynamics::Tree(_)).then(|| {
            "URDF links are drawn as their collision box where that is one box, else as \
             spheres at their mass centres (visual geometry, meshes, cylinders and \
             several shapes per link are not drawn)."
                .to_string()
        }),
        terrain: Vec::new(),
        bodies,
        frames,
    })
}

fn static_data<'a>(
    file: &str,
    sc: &Scenario,
    problem: &ContactProblem,
    reaction: &GroundReaction,
    check: &'a StaticReport,
) -> Result<StaticView<'a>, Failure> {
    let frames = problem.contacts().frames();
    let model = problem.model();
    let com = sc.loads.as_ref().map(|l| l.center_of_mass);
    let gz = ground_z(frames);
    let class = match (&check.potential.verdict, check.percentage.guaranteed()) {
        (Verdict::Unstable { .. }, _) => "unstable",
        (Verdict::Unknown { .. }, _) => "unknown",
        (Verdict::Stable { .. }, Some(g)) if g.is_guaranteed() => "guaranteed",
        (Verdict::Stable { .. }, _) => "partial",
    };
    let (witness, certificate) = match &check.potential.verdict {
        Verdict::Stable { forces } => (Some(forces.iter().map(|f| round3(*f, 7)).collect()), None),
        Verdict::Unstable { certificate } => (None, Some(certificate.direction)),
        Verdict::Unknown { .. } => (None, None),
    };
    Ok(StaticView {
        title: crate::plot::scenario_title(sc, file),
        file: file.to_string(),
        report: check,
        class,
        friction: model.to_string(),
        cone: !model.is_polyhedral(),
        reference_point: problem.origin(),
        center_of_mass: com,
        F_R: reaction.force,
        M_O: reaction.moment,
        cop: gz
            .and_then(|z| centre_of_pressure(reaction.force, reaction.moment, problem.origin(), z)),
        contacts: frames
            .iter()
            .map(|c| ContactView {
                position: c.position,
                normal: c.normal,
                mu: c.mu,
                generators: generators(c, model),
            })
            .collect(),
        support_polygon: support_polygon(frames)?,
        ground_z: gz,
        body: body_box(frames, com),
        witness,
        certificate,
        region: region_view(sc, problem),
    })
}

/// JSON safe inside a `<script>` element: `</` becomes `<\/`, which JSON
/// reads back as the same text.
pub(crate) fn json_of(data: &ViewData) -> Result<String, Failure> {
    let s = serde_json::to_string(data).map_err(|e| Failure::Internal(e.to_string()))?;
    Ok(s.replace("</", "<\\/"))
}

/// Script text safe inside a `<script>` element.
fn script_text(js: &str) -> String {
    js.replace("</script", "<\\/script")
}

/// The viewer section: markup, style, data and scripts, all inline.
fn section(data_json: &str) -> String {
    format!(
        "{SECTION_START}\n<style>\n{VIEWER_CSS}</style>\n{VIEWER_HTML}\
         <script type=\"application/json\" id=\"sfv-data\">{data_json}</script>\n\
         <!-- three.js, MIT licence:\n{licence}-->\n<script>\n{three}\n</script>\n\
         <script>\n{viewer}</script>\n{SECTION_END}\n",
        licence = THREE_LICENSE.replace("--", "- -"),
        three = script_text(THREE),
        viewer = script_text(VIEWER_JS),
    )
}

/// The stand-alone page around the section.
pub(crate) fn page(title: &str, data_json: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>steadfast view: {t}</title>\n<style>\nbody{{font-family:system-ui,sans-serif;\
         margin:1em auto;max-width:1100px;padding:0 1em;color:#222}}h1{{font-size:1.3em}}\n\
         </style>\n</head>\n<body>\n<h1>{t}</h1>\n{s}</body>\n</html>\n",
        t = crate::html::esc(title),
        s = section(data_json),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_of_pressure_of_case1_is_the_centre_of_the_bottom_face() {
        // Thesis §6.3, Case 1: F_R = (0, 0, 1) N, M_O = (0.03, −0.03, −0.01)
        // N·m about O = P1 = 0.
        let p = centre_of_pressure([0.0, 0.0, 1.0], [0.03, -0.03, -0.01], [0.0; 3], 0.0).unwrap();
        assert!((p[0] - 0.03).abs() < 1e-12 && (p[1] - 0.03).abs() < 1e-12 && p[2] == 0.0);
    }

    #[test]
    fn centre_of_pressure_reproduces_the_moment_about_any_origin() {
        let (f, o, z) = ([0.2, -0.1, 2.0], [0.5, -0.3, 0.4], 0.1);
        let p = [0.12, 0.07, z];
        let r = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        let m = [
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0] + 0.3,
        ];
        let q = centre_of_pressure(f, m, o, z).unwrap();
        for i in 0..3 {
            assert!((q[i] - p[i]).abs() < 1e-12, "{q:?} vs {p:?}");
        }
    }

    #[test]
    fn no_centre_of_pressure_when_the_ground_pulls_or_carries_nothing() {
        assert!(centre_of_pressure([0.0, 0.0, -1.0], [0.0; 3], [0.0; 3], 0.0).is_none());
        assert!(centre_of_pressure([1.0, 0.0, 0.0], [0.0; 3], [0.0; 3], 0.0).is_none());
        assert!(centre_of_pressure([0.0; 3], [0.0; 3], [0.0; 3], 0.0).is_none());
    }

    #[test]
    fn frame_steps_stay_within_budget_and_keep_boundary_instants() {
        let s = frame_steps(10_001, &[(0, 5_999), (6_000, 10_000)], 1_200);
        assert!(s.len() <= 1_204, "{}", s.len());
        for k in [0, 5_999, 6_000, 10_000] {
            assert!(s.contains(&k), "{k}");
        }
        assert!(s.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(frame_steps(6, &[], 1_200), vec![0, 1, 2, 3, 4, 5]);
        assert!(frame_steps(0, &[], 10).is_empty());
    }
}
