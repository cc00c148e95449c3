//! `region`: where the centre of mass may go — the equilibrium region of a
//! static scenario, with each vertex's forces and each edge's certificate.

use serde::Serialize;
use steadfast::stability::{equilibrium_region, Region};
use steadfast::FrictionModel;

use crate::check::load;
use crate::input::Input;
use crate::output::{json, num, table, vec, Format};
use crate::Failure;

/// The output of `steadfast region --format json`.
#[derive(Serialize, schemars::JsonSchema)]
pub struct RegionOut {
    /// The scenario's `name`, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scenario: Option<String>,
    /// The friction model, as written in a scenario (`pyramid:4`, …).
    pub friction: String,
    /// The equilibrium region: the CoM positions across gravity (mass,
    /// height and the other loads as the scenario gives them) at which the
    /// body is potentially stable.
    pub equilibrium: Region,
}

/// `steadfast region FILE`.
pub fn run(file: &str, friction: Option<FrictionModel>, format: Format) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let (sc, problem, _) = load(&input, friction, "region")?;
    let Some(spec) = &sc.loads else {
        return Err(Failure::Input(
            "loads: the region moves the centre of mass, so the scenario must give `loads` (mass and centre of mass), not `reaction`".into(),
        ));
    };
    let loads = spec.to_loads()?;
    let out = RegionOut {
        scenario: sc.name.clone(),
        friction: problem.model().to_string(),
        equilibrium: equilibrium_region(&problem, &loads)?,
    };
    match format {
        Format::Json => json(&out),
        Format::Table => Ok(region_table(&out)),
    }
}

fn region_table(out: &RegionOut) -> String {
    let head = format!("equilibrium region under {}: ", out.friction);
    match &out.equilibrium {
        Region::Empty => head + "empty: no position of the centre of mass lets the body stand\n",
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
                    let c = |x: f64| num(if x.abs() < 1e-12 { 0.0 } else { x });
                    format!("({}, {})", c(e.normal[0]), c(e.normal[1]))
                });
                rows.push(vec![format!("{}", k + 1), vec(&v.com), normal]);
            }
            s += &table(&rows);
            s
        }
    }
}
