//! `region`: where the centre of mass may go — the equilibrium region of a
//! static scenario, or of a motion at an instant (`--at T`), with each
//! vertex's forces and each edge's certificate.

use serde::Serialize;
use steadfast::contact::ContactProblem;
use steadfast::motion::MotionModel;
use steadfast::scenario::Document;
use steadfast::stability::{
    equilibrium_region, percentage_map, PercentageMap, PercentageOptions, Region,
};
use steadfast::{FrictionModel, Loads};

use crate::check::{force_cell, load};
use crate::input::Input;
use crate::output::{json, table, vec, Format};
use crate::Failure;

/// The output of `steadfast region --format json`.
#[derive(Serialize, schemars::JsonSchema)]
pub struct RegionOut {
    /// The scenario's `name`, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scenario: Option<String>,
    /// The friction model, as written in a scenario (`pyramid:4`, …).
    pub friction: String,
    /// With --at T (a motion scenario): the instant and the loads it gives.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at: Option<AtInstant>,
    /// The equilibrium region: the CoM positions across gravity (mass,
    /// height and the other loads as the scenario gives them) at which the
    /// body is potentially stable.
    pub equilibrium: Region,
    /// With --ps-map N: PS on an N × N grid over the region's bounding box.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ps_map: Option<PercentageMap>,
}

/// The instant of a motion the region is taken at.
#[derive(Serialize, schemars::JsonSchema)]
pub struct AtInstant {
    /// T, s.
    pub t: f64,
    /// The static load the motion gives at T (`MotionModel::loads_at`): the
    /// robot's mass, its centre of mass C_m(T), gravity, and the inertial
    /// terms of the Newton–Euler recursion (eqs. 5.24–5.31) as one force at
    /// C_m(T) (`forces[0]`, −Σ m_k a_k) and one free moment (`moments[0]`),
    /// held where they are while the CoM moves. At C_m(T) they give back the
    /// ground reaction `analyze` finds at T.
    pub loads: Loads,
}

/// The contact problem and the loads of `input`: a static scenario's, or a
/// motion's at time `at`.
fn problem_and_loads(
    input: &Input,
    friction: Option<FrictionModel>,
    at: Option<f64>,
) -> Result<(Option<String>, ContactProblem, Loads), Failure> {
    let model = |mut m: MotionModel, t: f64| {
        if let Some(f) = friction {
            m = m.with_friction(f);
        }
        let mut ws = m.workspace();
        let loads = m.loads_at(&mut ws, t).map_err(|e| match e {
            steadfast::Error::Invalid { field, reason } if field == "t" => {
                Failure::Input(format!("--at: {reason}"))
            }
            e => e.into(),
        })?;
        Ok::<_, Failure>((m.problem().clone(), loads))
    };
    match (&input.doc, at) {
        (Document::Static(_), None) => {
            let (sc, problem, _) = load(input, friction, "region")?;
            let Some(spec) = &sc.loads else {
                return Err(Failure::Input(
                    "loads: the region moves the centre of mass, so the scenario must give `loads` (mass and centre of mass), not `reaction`".into(),
                ));
            };
            Ok((sc.name.clone(), problem, spec.to_loads()?))
        }
        (Document::Static(_), Some(_)) => Err(Failure::Input(format!(
            "--at: {}: a static scenario has no instants; --at T takes a motion scenario (one with `[robot]`)",
            input.name
        ))),
        (Document::Motion(_) | Document::UrdfMotion(_), None) => Err(Failure::Input(format!(
            "--at: {}: a motion scenario: `region` takes it at an instant, --at T (0 ≤ T ≤ t_f, s)",
            input.name
        ))),
        (Document::Motion(sc), Some(t)) => {
            let (p, l) = model(sc.build()?, t)?;
            Ok((sc.name.clone(), p, l))
        }
        (Document::UrdfMotion(sc), Some(t)) => {
            let (p, l) = model(sc.build(&input.urdf()?)?, t)?;
            Ok((sc.name.clone(), p, l))
        }
        _ => Err(input.refuse("region")),
    }
}

/// `steadfast region FILE`.
pub fn run(
    file: &str,
    friction: Option<FrictionModel>,
    ps_map: Option<usize>,
    at: Option<f64>,
    format: Format,
) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let (name, problem, loads) = problem_and_loads(&input, friction, at)?;
    let equilibrium = equilibrium_region(&problem, &loads)?;
    let ps_map = match (ps_map, &equilibrium) {
        (None, _) => None,
        (Some(n), Region::Polygon { region }) => Some(percentage_map(
            &problem,
            &loads,
            region,
            n,
            &PercentageOptions::default(),
        )?),
        (Some(_), _) => {
            return Err(Failure::Input(
                "--ps-map: the equilibrium region is not a polygon, so there is no box to map"
                    .into(),
            ))
        }
    };
    let out = RegionOut {
        scenario: name,
        friction: problem.model().to_string(),
        at: at.map(|t| AtInstant { t, loads }),
        equilibrium,
        ps_map,
    };
    match format {
        Format::Json => json(&out),
        Format::Table => Ok(region_table(&out)),
    }
}

fn region_table(out: &RegionOut) -> String {
    let head = match &out.at {
        None => format!("equilibrium region under {}: ", out.friction),
        Some(a) => format!(
            "at t = {} s (mass {} kg, centre of mass {}, inertial force {} N at it, free moment {} N·m, held while the CoM moves)\nequilibrium region under {}: ",
            a.t,
            a.loads.mass,
            vec(&a.loads.center_of_mass),
            vec(&a.loads.forces[0].force),
            vec(&a.loads.moments[0]),
            out.friction
        ),
    };
    match &out.equilibrium {
        Region::Empty { .. } => {
            head + "empty: no position of the centre of mass lets the body stand\n"
        }
        Region::Unbounded => head + "unbounded: the contacts do not oppose the weight\n",
        Region::Unknown { reason } => head + &format!("unknown: {reason}\n"),
        Region::Polygon { region: r } => {
            let shape = match r.vertices.len() {
                1 => "a point".to_string(),
                2 => "a segment".to_string(),
                n => format!("a polygon of {n} vertices"),
            };
            let mut s = format!(
                "{head}{shape} ({} support LPs); each vertex held by re-checked contact forces, the outside of each edge shown unstable by a re-checked certificate\n",
                r.lps
            );
            let mut rows = vec![vec![
                "vertex".to_string(),
                "centre of mass (m)".to_string(),
                "edge to next: outward normal".to_string(),
            ]];
            for (k, v) in r.vertices.iter().enumerate() {
                let normal = r.edges.get(k).map_or_else(String::new, |e| {
                    // A unit normal's rounding noise (1e-16) is printed 0.
                    let c = |x: f64| force_cell(x, 1.0);
                    format!("({}, {})", c(e.normal[0]), c(e.normal[1]))
                });
                rows.push(vec![format!("{}", k + 1), vec(&v.com), normal]);
            }
            s += &table(&rows);
            if let Some(m) = &out.ps_map {
                let count =
                    |f: &dyn Fn(f64) -> bool| m.values.iter().filter(|v| v.is_some_and(f)).count();
                s += &format!(
                    "PS map: {n} × {n} points over the region's bounding box: 100 % at {}, between 0 and 100 % at {}, 0 at {}, unknown at {}\n",
                    count(&|v| v >= 100.0),
                    count(&|v| v > 0.0 && v < 100.0),
                    count(&|v| v <= 0.0),
                    m.values.iter().filter(|v| v.is_none()).count(),
                    n = m.side
                );
            }
            s
        }
    }
}
