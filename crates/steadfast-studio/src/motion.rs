//! The studio's motion mode: an I-Cubes motion scenario (thesis §5, a
//! passive body system on the ground and active ones turning on quintic
//! joint trajectories, eq. 5.32) analysed instant by instant as `steadfast
//! analyze` does with its default options (Fig. 6.1: the ground load by the
//! Newton–Euler recursion, eqs. 5.10–5.31, then potential, percentage and
//! guaranteed stability, and the class intervals with refined boundaries),
//! with the body poses the page draws.

use serde::Serialize;
use steadfast::icubes::support_polygon;
use steadfast::motion::{MotionAnalysis, MotionModel, MotionWorkspace, RobotDynamics};
use steadfast::urdf::UrdfMotionScenario;

use serde_json::Value;
use steadfast::motion::{
    AnalysisOptions, AssessorKind, Complete, MotionReport, MotionScenario, DEFAULT_TOLERANCE,
};
use steadfast::text::Format;

use crate::boundary::{check_options, engine_error, text_error};

/// The most grid instants the page analyses: Case 3 at h = 1 ms is 10 001;
/// more would keep the page busy for minutes, so it is refused first.
pub const MAX_INSTANTS: usize = 100_001;
/// The most posed frames an answer carries (as the viewer's pages): the
/// instants beyond are sampled evenly, the class boundaries kept.
pub const MAX_FRAMES: usize = 1200;

/// One posed instant.
#[derive(Serialize)]
#[allow(non_snake_case)]
struct Frame {
    /// Its index in the report's `instants`.
    step: usize,
    t: f64,
    /// θ of each moving joint, rad.
    theta: Vec<f64>,
    class: &'static str,
    ps: Option<f64>,
    F_R: [f64; 3],
    /// Where F_R meets the ground plane z = 0 (with a free moment about z),
    /// when the ground carries the robot.
    cop: Option<[f64; 3]>,
    /// Per body, as in `bodies`: G (3) then Ĉ^(0,·) row by row (9).
    poses: Vec<[f64; 12]>,
}

#[derive(Serialize)]
struct BodyInfo {
    /// `passive` or `active N` (1-based).
    system: String,
    body: usize,
    mass: f64,
    /// Box edges along the body's axes, m.
    dims: Option<[f64; 3]>,
}

#[derive(Serialize)]
struct MotionAnswer<'a> {
    ok: bool,
    kind: &'static str,
    /// `steadfast analyze --format json`, as it prints it.
    report: MotionReport<'a>,
    contacts: Vec<[f64; 3]>,
    support_polygon: Vec<[f64; 2]>,
    /// Largest |F_R| over the frames, N (the page's arrow scale).
    max_force: f64,
    bodies: Vec<BodyInfo>,
    frames: Vec<Frame>,
}

/// Whether the page's state is a URDF robot's motion (`robot.urdf`).
pub(crate) fn is_urdf(state: &str) -> bool {
    serde_json::from_str::<Value>(state).is_ok_and(|v| v["robot"].get("urdf").is_some())
}

/// Whether the page's state is a motion (it has a `robot` table).
pub(crate) fn is_motion(state: &str) -> bool {
    serde_json::from_str::<Value>(state).is_ok_and(|v| v.get("robot").is_some())
}

/// The motion scenario of the page's state, read by the library's reader.
pub(crate) fn motion_of(state: &str) -> Result<MotionScenario, String> {
    steadfast::text::parse::<MotionScenario>(state, Format::Json).map_err(|e| text_error(&e))
}

/// The analysis of the page's motion state: `{"ok": true, "kind":
/// "motion", "report", "bodies", "frames", …}` or an error naming the field.
pub fn analyze_motion(state: &str) -> String {
    let sc = match motion_of(state) {
        Ok(sc) => sc,
        Err(e) => return e,
    };
    match motion_answer(&sc) {
        Ok(text) => text,
        Err(e) => engine_error(&e),
    }
}

/// The analysis of a URDF robot's motion (the page's state, a URDF motion
/// scenario) with `urdf`, the text of the file its `robot.urdf` names: as
/// [`analyze_motion`], the links with mass drawn as spheres at their mass
/// centres (the tree keeps no link geometry), as the viewer draws them.
pub fn analyze_urdf(state: &str, urdf: &str) -> String {
    let sc: UrdfMotionScenario = match steadfast::text::parse(state, Format::Json) {
        Ok(sc) => sc,
        Err(e) => return text_error(&e),
    };
    match sc
        .build(urdf)
        .and_then(|model| answer_of(&model, sc.name.as_deref(), sc.mu))
    {
        Ok(text) => text,
        Err(e) => engine_error(&e),
    }
}

fn motion_answer(sc: &MotionScenario) -> Result<String, steadfast::Error> {
    answer_of(&sc.build()?, sc.name.as_deref(), sc.mu)
}

fn answer_of(model: &MotionModel, name: Option<&str>, mu: f64) -> Result<String, steadfast::Error> {
    let n = model.grid().len();
    if n > MAX_INSTANTS {
        return Err(steadfast::Error::invalid(
            "discretisation.h",
            format!("{n} instants: the studio analyses at most {MAX_INSTANTS} (use a larger h)"),
        ));
    }
    // `analyze`'s defaults: the options of `check` (the scenario's h_s
    // only for the grid method, which the automatic choice never takes).
    let complete = Complete {
        options: check_options()?.percentage,
    };
    let options = AnalysisOptions {
        tolerance: DEFAULT_TOLERANCE,
    };
    let analysis = model.analyze(&complete, &options)?;
    let frames = frames(model, &analysis)?;
    let (bodies, _) = posed(model, &mut model.workspace(), 0.0)?;
    let max_force = frames
        .iter()
        .map(|f| f.F_R.iter().map(|x| x * x).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    let contact_frames = model.problem().contacts().frames();
    let answer = MotionAnswer {
        ok: true,
        kind: "motion",
        report: MotionReport::new(name, mu, model, &analysis, &options, AssessorKind::Complete),
        contacts: contact_frames.iter().map(|c| c.position).collect(),
        support_polygon: support_polygon(contact_frames)?,
        max_force,
        bodies,
        frames,
    };
    serde_json::to_string(&answer).map_err(|e| steadfast::Error::invalid("", e.to_string()))
}

/// The frames to pose: every instant up to [`MAX_FRAMES`], else an even
/// sample with the first and last instant of every class interval.
fn frame_steps(analysis: &MotionAnalysis) -> Vec<usize> {
    let n = analysis.steps().len();
    if n <= MAX_FRAMES {
        return (0..n).collect();
    }
    let mut keep: Vec<usize> = (0..MAX_FRAMES)
        .map(|i| i * (n - 1) / (MAX_FRAMES - 1))
        .collect();
    for i in analysis.intervals() {
        keep.extend([i.first_step, i.last_step]);
    }
    keep.sort_unstable();
    keep.dedup();
    keep
}

fn frames(model: &MotionModel, analysis: &MotionAnalysis) -> Result<Vec<Frame>, steadfast::Error> {
    let mut ws = model.workspace();
    let origin = model.problem().origin();
    frame_steps(analysis)
        .into_iter()
        .map(|k| {
            let st = &analysis.steps()[k];
            let (_, poses) = posed(model, &mut ws, st.t)?;
            Ok(Frame {
                step: k,
                t: st.t,
                theta: analysis.theta(k).to_vec(),
                class: st.class().label(),
                ps: st.assessment.percentage,
                F_R: st.reaction.force,
                cop: st.reaction.centre_of_pressure(origin, 0.0),
                poses,
            })
        })
        .collect()
}

/// The bodies at t and their poses (G, then Ĉ row by row): the I-Cubes'
/// bodies by the library's kinematics (§5.2.1), a URDF robot's links with
/// mass from the forward recursion of the instant's Newton–Euler
/// evaluation (a link with one collision box: that box's centre and axes).
fn posed(
    model: &MotionModel,
    ws: &mut MotionWorkspace,
    t: f64,
) -> Result<(Vec<BodyInfo>, Vec<[f64; 12]>), steadfast::Error> {
    if let RobotDynamics::Tree(_) = model.robot() {
        let links = model.link_poses(ws, t)?;
        let info = links
            .iter()
            .map(|l| BodyInfo {
                system: format!("link {}", l.name),
                body: l.link,
                mass: l.mass,
                dims: l.collision_box.map(|b| b.dims),
            })
            .collect();
        // A link with one collision box is drawn as that box.
        let place = |l: &steadfast::motion::LinkPose| match l.collision_box {
            Some(b) => pose_row(b.center, &b.rotation),
            None => pose_row(l.center, &l.rotation),
        };
        return Ok((info, links.iter().map(place).collect()));
    }
    let poses = model.body_poses(ws, t)?;
    let info = poses
        .iter()
        .map(|p| BodyInfo {
            system: match p.system {
                steadfast::dynamics::BodySystemId::Passive => "passive".into(),
                steadfast::dynamics::BodySystemId::Active { index } => {
                    format!("active {}", index + 1)
                }
            },
            body: p.body,
            mass: p.mass,
            dims: p.dims,
        })
        .collect();
    let placed = poses
        .iter()
        .map(|p| pose_row(p.center, &p.rotation))
        .collect();
    Ok((info, placed))
}

/// G (3) then the rotation row by row (9).
fn pose_row(center: [f64; 3], rotation: &[[f64; 3]; 3]) -> [f64; 12] {
    let mut v = [0.0; 12];
    v[..3].copy_from_slice(&center);
    for i in 0..3 {
        v[3 + 3 * i..6 + 3 * i].copy_from_slice(&rotation[i]);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{export, parse};
    use serde_json::json;

    const CASE3: &str = include_str!("../../../scenarios/thesis/case3-2c1l.toml");

    fn motion_state(text: &str) -> String {
        let v: Value = serde_json::from_str(&parse(text, "m.toml")).unwrap();
        assert_eq!(v["kind"], "motion", "{v}");
        v["scenario"].to_string()
    }

    #[test]
    fn case3_answer_has_the_thesis_intervals_and_posed_frames() {
        let a: Value = serde_json::from_str(&analyze_motion(&motion_state(CASE3))).unwrap();
        assert_eq!(a["ok"], true, "{a}");
        let iv = a["report"]["intervals"].as_array().unwrap();
        assert_eq!(iv[0]["class"], "unstable", "{iv:?}");
        // The CLI's refined boundary (docs: Case 3 unstable until 5.90784 s).
        let to = iv[0]["to"].as_f64().unwrap();
        assert!((to - 5.90784).abs() < 1e-5, "{to}");
        assert_eq!(a["report"]["executable"], false);
        let frames = a["frames"].as_array().unwrap();
        assert_eq!(frames.len(), a["report"]["steps"].as_array().unwrap().len());
        assert_eq!(a["bodies"].as_array().unwrap().len(), 4);
        assert_eq!(frames[0]["poses"].as_array().unwrap().len(), 4);
    }

    #[test]
    fn a_motion_export_reads_back_and_a_bad_motion_field_is_named() {
        let state = motion_state(CASE3);
        for (format, name) in [("toml", "x.toml"), ("json", "x.json")] {
            let e: Value = serde_json::from_str(&export(&state, format)).unwrap();
            let text = e["text"].as_str().unwrap();
            let v: Value = serde_json::from_str(&parse(text, name)).unwrap();
            assert_eq!(v["scenario"].to_string(), state, "{format}: {text}");
        }
        let mut s: Value = serde_json::from_str(&state).unwrap();
        s["discretisation"]["h"] = json!(5e-5);
        let a: Value = serde_json::from_str(&analyze_motion(&s.to_string())).unwrap();
        assert_eq!(a["error"]["field"], "discretisation.h", "{a}");
        s["discretisation"]["h"] = json!(-1.0);
        let a: Value = serde_json::from_str(&analyze_motion(&s.to_string())).unwrap();
        assert_eq!(a["ok"], false, "{a}");
        assert!(a["error"]["field"].as_str().unwrap().contains("h"), "{a}");
    }

    #[test]
    fn a_urdf_robot_opens_with_its_urdf_and_is_named_without_it() {
        let text = include_str!("../../../scenarios/urdf/arm/reach-and-lift.toml");
        let urdf = include_str!("../../../scenarios/urdf/arm/box-arm.urdf");
        let v: Value = serde_json::from_str(&parse(text, "arm.toml")).unwrap();
        assert_eq!(v["kind"], "urdf", "{v}");
        assert_eq!(v["urdf"], "box-arm.urdf");
        let state = v["scenario"].to_string();
        let a: Value = serde_json::from_str(&analyze_urdf(&state, urdf)).unwrap();
        assert_eq!(a["ok"], true, "{a}");
        assert!(!a["bodies"].as_array().unwrap().is_empty());
        assert!(!a["report"]["intervals"].as_array().unwrap().is_empty());
        let e: Value = serde_json::from_str(&analyze_urdf(&state, "<robot")).unwrap();
        assert!(
            e["error"]["field"]
                .as_str()
                .unwrap()
                .starts_with("robot.urdf"),
            "{e}"
        );
        let x: Value = serde_json::from_str(&export(&state, "toml")).unwrap();
        let back: Value =
            serde_json::from_str(&parse(x["text"].as_str().unwrap(), "x.toml")).unwrap();
        assert_eq!(back["scenario"].to_string(), state);
    }

    #[test]
    fn frames_are_sampled_beyond_the_cap_with_every_class_boundary() {
        let mut s: Value = serde_json::from_str(&motion_state(CASE3)).unwrap();
        s["discretisation"]["h"] = json!(0.005);
        let sc = motion_of(&s.to_string()).unwrap();
        let model = sc.build().unwrap();
        let complete = Complete {
            options: check_options().unwrap().percentage,
        };
        let analysis = model
            .analyze(&complete, &AnalysisOptions::default())
            .unwrap();
        assert_eq!(analysis.steps().len(), 2001);
        let steps = frame_steps(&analysis);
        assert!(steps.len() <= MAX_FRAMES + 2 * analysis.intervals().len());
        assert!(steps.windows(2).all(|w| w[0] < w[1]));
        assert_eq!((steps[0], *steps.last().unwrap()), (0, 2000));
        for iv in analysis.intervals() {
            assert!(steps.contains(&iv.first_step) && steps.contains(&iv.last_step));
        }
    }
}
