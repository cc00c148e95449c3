//! The studio's lattice mode: an I-Cubes group as the planner models it
//! (cubes on lattice cells, links of §3.1 attached to their faces, §§3.1–3.4;
//! docs/planning.md), read from a planning problem file. The page shows the
//! group, the moves the model allows from it (each 90° rotation of a joint
//! J1, J2 or J3 with the quintic of eq. 5.32, certified by the planner's
//! analysis; attach and detach), opens a rotation as a motion (the motion
//! mode analyses it as `analyze` does), applies a move, and runs the planner
//! itself (`steadfast plan`) to play its plan move by move.

use serde::Serialize;
use serde_json::json;
use steadfast::icubes::{convex_hull, BodyInertia};
use steadfast_plan::{
    certify, configuration_bodies, motion_scenario, motions, plan, successors, Configuration, Move,
    PlanMotion, PlanProblem, Rotation, StabilitySummary,
};

use serde_json::Value;
use steadfast::text::Format;

use crate::boundary::{engine_error, error, text_error};

/// One body of the group, posed in the world frame.
#[derive(Serialize)]
struct Part {
    /// `cube N` or `link N, section S` (1-based).
    name: String,
    /// Box edges along the body axes, m.
    dims: [f64; 3],
    /// G (3) then the rotation row by row (9), as the motion mode's poses.
    pose: [f64; 12],
}

/// A move the model allows from the group.
#[derive(Serialize)]
struct Offered {
    /// The move as `steadfast plan` writes it (`kind`, `link`, …).
    #[serde(rename = "move")]
    step: Move,
    /// In words: `link 2: J3 +90° (moving end b's side)`.
    label: String,
    /// The group after the move.
    after: Configuration,
    /// A rotation's potential stability at every instant of its quintic.
    #[serde(skip_serializing_if = "Option::is_none")]
    stability: Option<StabilitySummary>,
}

#[derive(Serialize)]
struct LatticeAnswer {
    ok: bool,
    kind: &'static str,
    parts: Vec<Part>,
    /// The ground contacts of the group at rest (§5.6: the hull of the
    /// bottom corners of the cubes on each supporting level).
    contacts: Vec<[f64; 3]>,
    support_polygon: Vec<[f64; 2]>,
    moves: Vec<Offered>,
    /// T, s per 90°, of the rotations offered.
    duration: f64,
}

/// Whether the page's state is a planning problem (it has `start`).
pub(crate) fn is_lattice(state: &str) -> bool {
    serde_json::from_str::<Value>(state).is_ok_and(|v| v.get("start").is_some())
}

/// The planning problem of the page's state, read and checked as `steadfast
/// plan` checks it.
pub(crate) fn problem_of(state: &str) -> Result<PlanProblem, String> {
    let p: PlanProblem = steadfast::text::parse(state, Format::Json).map_err(|e| text_error(&e))?;
    p.validate().map_err(|e| engine_error(&e))?;
    Ok(p)
}

fn label(m: &Move) -> String {
    match *m {
        Move::Rotate {
            link,
            joint,
            turns,
            side,
        } => format!(
            "link {}: {} {:+}° (the side of end {} turns)",
            link + 1,
            joint.label(),
            turns * 90,
            ["a", "b"][side]
        ),
        Move::Attach { link, end } => format!("link {}: attach end {}", link + 1, ["a", "b"][end]),
        Move::Detach { link, end } => format!("link {}: detach end {}", link + 1, ["a", "b"][end]),
    }
}

/// The group of the page's state, the moves from it and their
/// certification: `{"ok": true, "kind": "lattice", "parts", "moves", …}`.
pub fn analyze_lattice(state: &str) -> String {
    let p = match problem_of(state) {
        Ok(p) => p,
        Err(e) => return e,
    };
    match lattice_answer(&p) {
        Ok(a) => serde_json::to_string(&a).unwrap_or_else(|e| error("", &e.to_string())),
        Err(e) => engine_error(&e),
    }
}

fn lattice_answer(p: &PlanProblem) -> Result<LatticeAnswer, steadfast::Error> {
    let c = &p.start;
    let settings = p.settings()?;
    let duration = p.duration_set()?[0];
    let parts = parts(c)?;
    let mut moves = Vec::new();
    for (m, after, r) in successors(c, &p.terrain, p.max_turns) {
        let stability = match &r {
            Some(r) => Some(certify(&motion_scenario(
                c, &p.terrain, r, duration, &settings,
            ))?),
            None => None,
        };
        moves.push(Offered {
            label: label(&m),
            step: m,
            after,
            stability,
        });
    }
    let still = vec![false; c.cubes.len() + 2 * c.links.len()];
    let contacts: Vec<[f64; 3]> = steadfast_plan::certify::passive_contacts(c, &p.terrain, &still)
        .iter()
        .map(|k| k.position)
        .collect();
    let xy: Vec<[f64; 2]> = contacts.iter().map(|q| [q[0], q[1]]).collect();
    Ok(LatticeAnswer {
        ok: true,
        kind: "lattice",
        parts,
        support_polygon: convex_hull(&xy)?,
        contacts,
        moves,
        duration,
    })
}

fn parts(c: &Configuration) -> Result<Vec<Part>, steadfast::Error> {
    let n = c.cubes.len();
    configuration_bodies(c)
        .into_iter()
        .enumerate()
        .map(|(k, b)| {
            let BodyInertia::Box { dims } = b.inertia else {
                return Err(steadfast::Error::invalid(
                    "start",
                    "a body without box geometry",
                ));
            };
            let mut pose = [0.0; 12];
            pose[..3].copy_from_slice(&b.center_of_mass);
            for i in 0..3 {
                pose[3 + 3 * i..6 + 3 * i].copy_from_slice(&b.orientation[i]);
            }
            let name = if k < n {
                format!("cube {}", k + 1)
            } else {
                format!("link {}, section {}", (k - n) / 2 + 1, (k - n) % 2 + 1)
            };
            Ok(Part { name, dims, pose })
        })
        .collect()
}

/// The rotation `index` of the moves offered (in `analyze_lattice`'s order)
/// as a motion scenario, as `steadfast plan --export` writes it: `{"ok":
/// true, "scenario": …}`.
pub fn lattice_move(state: &str, index: usize) -> String {
    let p = match problem_of(state) {
        Ok(p) => p,
        Err(e) => return e,
    };
    let all = successors(&p.start, &p.terrain, p.max_turns);
    let Some((_, _, r)) = all.get(index) else {
        return error("move", &format!("{index}: there are {} moves", all.len()));
    };
    let Some(r) = r else {
        return error(
            "move",
            &format!("{index}: attach and detach have no motion"),
        );
    };
    match scenario_of_rotation(&p, &p.start, r) {
        Ok(sc) => json!({"ok": true, "scenario": sc}).to_string(),
        Err(e) => engine_error(&e),
    }
}

fn scenario_of_rotation(
    p: &PlanProblem,
    c: &Configuration,
    r: &Rotation,
) -> Result<steadfast::motion::MotionScenario, steadfast::Error> {
    Ok(motion_scenario(
        c,
        &p.terrain,
        r,
        p.duration_set()?[0],
        &p.settings()?,
    ))
}

/// Runs the planner on the page's problem (`steadfast plan`, its search
/// limits; the μ and T margins are not bisected here, `plan` reports them):
/// `{"ok": true, "result": … (as `plan --format json`), "motions": [{"index",
/// "name", "scenario", "urdf"}, …]}`, the plan's motions in the order they
/// run ([`steadfast_plan::motions()`]): a rotation's I-Cubes scenario, or a
/// simultaneous move's or the tilt's URDF scenario with `urdf` = `{"name":
/// the file its scenario names, "text"}` (`null` for a rotation).
pub fn plan_lattice(state: &str) -> String {
    let mut p = match problem_of(state) {
        Ok(p) => p,
        Err(e) => return e,
    };
    p.margins = false;
    match plan(&p) {
        Ok(r) => {
            let motions: Vec<Value> = motions(&p.start, &r)
                .into_iter()
                .map(|s| match s.motion {
                    PlanMotion::Chain { scenario, .. } => json!({
                        "index": s.index, "name": s.label, "scenario": scenario, "urdf": null,
                    }),
                    PlanMotion::Tree { scenario, urdf } => json!({
                        "index": s.index, "name": s.label, "scenario": scenario,
                        "urdf": {"name": scenario.robot.urdf, "text": urdf},
                    }),
                })
                .collect();
            json!({"ok": true, "result": r, "motions": motions}).to_string()
        }
        Err(e) => engine_error(&e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{analyze_motion, analyze_urdf, export, parse};

    const TRANSLATE: &str = include_str!("../../../scenarios/planning/3l3c-translate.toml");

    fn lattice_state() -> String {
        let v: Value = serde_json::from_str(&parse(TRANSLATE, "p.toml")).unwrap();
        assert_eq!(v["kind"], "lattice", "{v}");
        v["scenario"].to_string()
    }

    #[test]
    fn the_3l3c_group_has_its_parts_and_certified_moves() {
        let a: Value = serde_json::from_str(&analyze_lattice(&lattice_state())).unwrap();
        assert_eq!(a["ok"], true, "{a}");
        assert_eq!(a["parts"].as_array().unwrap().len(), 3 + 6);
        let moves = a["moves"].as_array().unwrap();
        assert!(moves.iter().any(|m| m["move"]["kind"] == "rotate"));
        for m in moves {
            assert_eq!(
                m["move"]["kind"] == "rotate",
                m["stability"].is_object(),
                "{m}"
            );
        }
        // The first rotation's scenario is the one `plan --export` writes,
        // and its analysis agrees with the certification.
        let k = moves
            .iter()
            .position(|m| m["move"]["kind"] == "rotate")
            .unwrap();
        let sc: Value = serde_json::from_str(&lattice_move(&lattice_state(), k)).unwrap();
        let motion: Value =
            serde_json::from_str(&analyze_motion(&sc["scenario"].to_string())).unwrap();
        assert_eq!(
            motion["report"]["executable"], moves[k]["stability"]["executable"],
            "{motion}"
        );
    }

    /// A plan whose only motion is the tilt that ends it (the start is the
    /// raised pivot of `4l4c-step-first-cube.toml`): played as a URDF
    /// scenario with its URDF, which the page's analysis finds executable,
    /// its bodies drawn as their boxes.
    #[test]
    fn a_plan_ending_with_a_tilt_plays_it_as_a_urdf_motion_with_its_boxes() {
        const FIRST_CUBE: &str =
            include_str!("../../../scenarios/planning/4l4c-step-first-cube.toml");
        let v: Value = serde_json::from_str(&parse(FIRST_CUBE, "p.toml")).unwrap();
        let mut state = v["scenario"].clone();
        state["start"] = state["goal"]["configuration"].clone();
        let r: Value = serde_json::from_str(&plan_lattice(&state.to_string())).unwrap();
        assert_eq!(r["ok"], true, "{r}");
        let motions = r["motions"].as_array().unwrap();
        assert_eq!(motions.len(), 1, "{r}");
        let tilt = &motions[0];
        let name = tilt["name"].as_str().unwrap();
        assert!(
            name.starts_with("tilt: link") && name.contains("_J1 -30°, link"),
            "{name}"
        );
        assert!(name.ends_with("_J3 +30°"), "{name}");
        let urdf = &tilt["urdf"];
        assert_eq!(urdf["name"], tilt["scenario"]["robot"]["urdf"]);
        let a: Value = serde_json::from_str(&analyze_urdf(
            &tilt["scenario"].to_string(),
            urdf["text"].as_str().unwrap(),
        ))
        .unwrap();
        assert_eq!(a["ok"], true, "{a}");
        assert_eq!(a["report"]["executable"], true);
        let bodies = a["bodies"].as_array().unwrap();
        assert_eq!(bodies.len(), 4 + 2 * 4);
        assert!(bodies.iter().all(|b| b["dims"].is_array()), "{bodies:?}");
    }

    /// A plan off the lattice (`4l4c-step-off-lattice.toml`: a cube onto
    /// the step of height d) plays motion by motion, each a URDF scenario
    /// with its URDF that the page's analysis finds executable.
    #[test]
    fn an_off_lattice_plan_plays_each_motion_as_a_urdf_motion() {
        const OFF: &str = include_str!("../../../scenarios/planning/4l4c-step-off-lattice.toml");
        let v: Value = serde_json::from_str(&parse(OFF, "p.toml")).unwrap();
        let r: Value = serde_json::from_str(&plan_lattice(&v["scenario"].to_string())).unwrap();
        assert_eq!(r["ok"], true, "{r}");
        let motions = r["motions"].as_array().unwrap();
        assert_eq!(
            motions.len() as u64,
            r["result"]["off_lattice"]["motions"].as_u64().unwrap()
        );
        for m in motions {
            let a: Value = serde_json::from_str(&analyze_urdf(
                &m["scenario"].to_string(),
                m["urdf"]["text"].as_str().unwrap(),
            ))
            .unwrap();
            assert_eq!(a["report"]["executable"], true, "{}", m["name"]);
        }
    }

    #[test]
    fn a_bad_group_is_named_and_a_move_out_of_range_refused() {
        let mut s: Value = serde_json::from_str(&lattice_state()).unwrap();
        s["start"]["cubes"][1] = json!([0, 0, 0]);
        let a: Value = serde_json::from_str(&analyze_lattice(&s.to_string())).unwrap();
        assert_eq!(a["ok"], false, "{a}");
        assert!(
            a["error"]["field"].as_str().unwrap().starts_with("start"),
            "{a}"
        );
        let e: Value = serde_json::from_str(&lattice_move(&lattice_state(), 10_000)).unwrap();
        assert_eq!(e["error"]["field"], "move");
    }

    #[test]
    fn the_export_of_a_problem_reads_back() {
        let state = lattice_state();
        for (format, name) in [("toml", "x.toml"), ("json", "x.json")] {
            let e: Value = serde_json::from_str(&export(&state, format)).unwrap();
            let text = e["text"].as_str().unwrap();
            let v: Value = serde_json::from_str(&parse(text, name)).unwrap();
            assert_eq!(v["scenario"].to_string(), state, "{format}: {text}");
        }
    }
}
