//! `region`: where the centre of mass may go — the equilibrium region of a
//! static scenario, or of a motion at an instant (`--at T`), with each
//! vertex's forces and each edge's certificate.

pub mod svg;

use clap::ValueEnum;
use serde::Serialize;
use steadfast::contact::ContactProblem;
use steadfast::motion::MotionModel;
use steadfast::scenario::Document;
use steadfast::stability::{
    equilibrium_region, guaranteed_region, percentage_map, robust_region, GuaranteedRegion,
    PercentageMap, PercentageOptions, Region, RobustRegion,
};
use steadfast::{FrictionModel, Loads};

use crate::check::{force_cell, load};
use crate::input::Input;
use crate::output::{json, table, vec};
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
    /// With `--what guaranteed`: the guaranteed region (PS = 100 %, thesis
    /// §4.3): the equilibrium region itself when there is no tangential
    /// load, else its exact convex pieces under a pyramid (gravity along
    /// the contacts' normal or not); beyond their work bound, bracketed
    /// along rays from a guaranteed CoM, each ray with a CoM that passes
    /// the exact test and, where it leaves the region inside the
    /// equilibrium region, one just beyond with a counterexample.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub guaranteed: Option<GuaranteedRegion>,
    /// With --margin ε (`--what robust`): the robust region, the CoMs whose
    /// robustness margin is at least ε (the intersection of the 64
    /// equilibrium regions of the load shifted by the margin box's corners).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustRegion>,
    /// With `--what ps` or --grid N: PS on an N × N grid over the region's
    /// bounding box.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ps_map: Option<PercentageMap>,
    /// With --heights: the equilibrium region with the CoM at each height.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub heights: Vec<HeightRegion>,
}

/// The equilibrium region with the CoM at one height.
#[derive(Serialize, schemars::JsonSchema)]
pub struct HeightRegion {
    /// The CoM's coordinate along −g, m.
    pub height: f64,
    /// The region there (its vertices at that height).
    pub equilibrium: Region,
}

/// Most heights one run takes.
pub const MAX_HEIGHTS: usize = 64;

/// What `region` computes (`--what`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum What {
    /// The equilibrium region (always computed: the others lie in it).
    Equilibrium,
    /// The guaranteed region, PS = 100 % (§4.3).
    Guaranteed,
    /// The PS map on a grid (--grid N, default 40).
    Ps,
    /// The robust region, margin ≥ ε (--margin ε).
    Robust,
}

/// The PS map's side when `--what ps` is given without --grid.
pub const DEFAULT_GRID: usize = 40;

/// The options of `steadfast region`.
pub struct RegionRequest<'a> {
    /// Friction model overriding the scenario's.
    pub friction: Option<FrictionModel>,
    /// What to compute.
    pub what: &'a [What],
    /// The PS map's side.
    pub grid: Option<usize>,
    /// Rays bracketing the guaranteed region.
    pub rays: usize,
    /// ε of the robust region.
    pub margin: Option<f64>,
    /// A motion scenario's instant, s.
    pub at: Option<f64>,
    /// CoM heights (along −g, m) to take the equilibrium region at too.
    pub heights: &'a [f64],
    /// Output format.
    pub format: RegionFormat,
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
            Ok((sc.name.clone(), problem, sc.movable_loads()?))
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

/// How `region` prints its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RegionFormat {
    /// Aligned text for people.
    Table,
    /// One JSON document with stable field names.
    Json,
    /// A picture of the footprint seen from above: the support polygon,
    /// the equilibrium region, the PS contours (with --ps-map) and the CoM.
    Svg,
}

/// `steadfast region FILE`; with `out`, the result is written there (a note
/// on standard error) and nothing is returned for standard output.
pub fn run(file: &str, req: &RegionRequest, out: Option<&str>) -> Result<String, Failure> {
    let text = render(file, req)?;
    match out {
        None => Ok(text),
        Some(path) => {
            crate::output::write_atomic(std::path::Path::new(path), text.as_bytes())?;
            eprintln!("wrote {path}");
            Ok(String::new())
        }
    }
}

fn render(file: &str, req: &RegionRequest) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let (name, problem, loads) = problem_and_loads(&input, req.friction, req.at)?;
    let at = req.at;
    let ps_map = match (req.grid, req.what.contains(&What::Ps)) {
        (Some(n), _) => Some(n),
        (None, true) => Some(DEFAULT_GRID),
        (None, false) => None,
    };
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
                "--grid: the equilibrium region is not a polygon, so there is no box to map".into(),
            ))
        }
    };
    let robust =
        match (req.margin, req.what.contains(&What::Robust)) {
            (None, false) => None,
            (None, true) => return Err(Failure::Input(
                "--what robust: give the margin, --margin ε (per unit ‖F_R‖, as `check` prints it)"
                    .into(),
            )),
            (Some(eps), _) => Some(robust_region(&problem, &loads, eps).map_err(|e| match e {
                steadfast::Error::Invalid { field, reason } if field == "margin" => {
                    Failure::Input(format!("--margin: {reason}"))
                }
                e => e.into(),
            })?),
        };
    let guaranteed = match (req.what.contains(&What::Guaranteed), &equilibrium) {
        (false, _) => None,
        (true, Region::Polygon { region }) => Some(
            guaranteed_region(&problem, &loads, region, req.rays).map_err(|e| match e {
                steadfast::Error::Invalid { field, reason } if field == "rays" => {
                    Failure::Input(format!("--rays: {reason}"))
                }
                e => Failure::Input(format!("--what guaranteed: {e}")),
            })?,
        ),
        (true, _) => {
            return Err(Failure::Input(
                "--what guaranteed: the equilibrium region is not a polygon, so nothing in it is guaranteed either"
                    .into(),
            ))
        }
    };
    let heights = heights(&problem, &loads, req.heights)?;
    let loads_com = loads.center_of_mass;
    let out = RegionOut {
        scenario: name,
        friction: problem.model().to_string(),
        at: at.map(|t| AtInstant { t, loads }),
        equilibrium,
        guaranteed,
        robust,
        ps_map,
        heights,
    };
    match req.format {
        RegionFormat::Json => json(&out),
        RegionFormat::Table => Ok(region_table(&out)),
        RegionFormat::Svg => region_picture(&out, &problem, &loads_com),
    }
}

/// The equilibrium region with the CoM moved along gravity to each height.
fn heights(
    problem: &ContactProblem,
    loads: &Loads,
    heights: &[f64],
) -> Result<Vec<HeightRegion>, Failure> {
    if heights.len() > MAX_HEIGHTS {
        return Err(Failure::Input(format!(
            "--heights: at most {MAX_HEIGHTS} heights, got {}",
            heights.len()
        )));
    }
    let g = loads.gravity;
    let gn = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    if !heights.is_empty() && (gn.is_nan() || gn <= 0.0) {
        return Err(Failure::Input(
            "--heights: gravity is zero, so there is no height".into(),
        ));
    }
    let up = g.map(|x| -x / gn);
    let c = loads.center_of_mass;
    let now = up[0] * c[0] + up[1] * c[1] + up[2] * c[2];
    heights
        .iter()
        .map(|&h| {
            if !h.is_finite() {
                return Err(Failure::Input(format!("--heights: {h} is not a number")));
            }
            let moved = Loads {
                center_of_mass: std::array::from_fn(|k| c[k] + (h - now) * up[k]),
                ..loads.clone()
            };
            Ok(HeightRegion {
                height: h,
                equilibrium: equilibrium_region(problem, &moved)?,
            })
        })
        .collect()
}

/// The SVG of a polygon region; another kind is said in words, exit 2.
fn region_picture(
    out: &RegionOut,
    problem: &ContactProblem,
    com: &[f64; 3],
) -> Result<String, Failure> {
    let Region::Polygon { region } = &out.equilibrium else {
        return Err(Failure::Input(format!(
            "--format svg: {}",
            region_table(out).trim_end()
        )));
    };
    let mut title = out.scenario.clone().unwrap_or_else(|| "region".into());
    if let Some(a) = &out.at {
        title += &format!(", t = {} s", a.t);
    }
    title += &format!(", {}", out.friction);
    let mut picture = svg::RegionPicture::new(title, problem, region, *com, out.ps_map.as_ref());
    picture.guaranteed = out
        .guaranteed
        .as_ref()
        .map(|g| svg::GuaranteedPicture::new(region, g));
    if let Some(RobustRegion::Polygon {
        margin, vertices, ..
    }) = &out.robust
    {
        let points = vertices.iter().map(|&p| svg::project(&region.axes, p));
        picture.robust = Some((*margin, points.collect()));
    }
    Ok(svg::region_svg(&picture))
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
    let main = match &out.equilibrium {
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
            if let Some(g) = &out.guaranteed {
                s += &guaranteed_line(g);
            }
            if let Some(r) = &out.robust {
                s += &robust_lines(r);
            }
            if let Some(m) = &out.ps_map {
                let count =
                    |f: &dyn Fn(f64) -> bool| m.values.iter().filter(|v| v.is_some_and(f)).count();
                let how: Vec<String> = m
                    .methods
                    .iter()
                    .map(|x| match x.method {
                        steadfast::stability::PercentageMethod::MonteCarlo => format!(
                            "monte_carlo at {} (estimates, each with its 95 % interval)",
                            x.points
                        ),
                        method => format!("{method} at {}", x.points),
                    })
                    .collect();
                s += &format!(
                    "PS map: {n} × {n} points over the region's bounding box: 100 % at {}, between 0 and 100 % at {}, 0 at {}, unknown at {}; {}\n",
                    count(&|v| v >= 100.0),
                    count(&|v| v > 0.0 && v < 100.0),
                    count(&|v| v <= 0.0),
                    m.values.iter().filter(|v| v.is_none()).count(),
                    how.join(", "),
                    n = m.side
                );
            }
            s
        }
    };
    main + &height_lines(&out.heights)
}

/// One line per height of --heights: the region's shape and area there.
fn height_lines(heights: &[HeightRegion]) -> String {
    let mut s = String::new();
    for h in heights {
        let what = match &h.equilibrium {
            Region::Polygon { region } => {
                let q: Vec<[f64; 2]> = region
                    .vertices
                    .iter()
                    .map(|v| svg::project(&region.axes, v.com))
                    .collect();
                let n = q.len();
                let area = 0.5
                    * (0..n)
                        .map(|k| q[k][0] * q[(k + 1) % n][1] - q[k][1] * q[(k + 1) % n][0])
                        .sum::<f64>()
                        .abs();
                format!("a polygon of {n} vertices, {} m²", crate::output::num(area))
            }
            Region::Empty { .. } => "empty".into(),
            Region::Unbounded => "unbounded".into(),
            Region::Unknown { reason } => format!("unknown: {reason}"),
        };
        s += &format!(
            "with the CoM at height {} m: equilibrium region {what}\n",
            crate::output::num(h.height)
        );
    }
    s
}

/// The table's line on the guaranteed region.
fn guaranteed_line(g: &GuaranteedRegion) -> String {
    match g {
        GuaranteedRegion::Equilibrium => "guaranteed region (PS = 100 %): the equilibrium region itself (no tangential load: zero friction forces hold every valid distribution)\n".into(),
        GuaranteedRegion::NoneFound { tried } => format!(
            "guaranteed region (PS = 100 %): no guaranteed centre of mass found among {tried} tried (the CoM as given, the region's vertex mean, a grid over it); not a proof that there is none\n"
        ),
        GuaranteedRegion::Exact { pieces, area, cells } if pieces.is_empty() => format!(
            "guaranteed region (PS = 100 %): empty, exactly: no centre of mass is guaranteed in any of the {cells} cells of the equilibrium region cut by the lines through two contacts\n"
        ),
        GuaranteedRegion::Exact { pieces, area, cells } => format!(
            "guaranteed region (PS = 100 %): exact, {} convex pieces of {cells} cells (the equilibrium region cut by the lines through two contacts), {} m² in all\n",
            pieces.len(),
            crate::output::num(*area)
        ),
        GuaranteedRegion::Rays {
            seed,
            rays,
            gap,
            tests,
        } => {
            let cut = rays.iter().filter(|r| r.outside.is_some()).count();
            let samples = steadfast::stability::guaranteed_region::RAY_SAMPLES;
            let head = format!(
                "guaranteed region (PS = {}): {} rays from {} (guaranteed), {samples} CoMs tested exactly along each out to the equilibrium region's edge",
                "100 %",
                rays.len(),
                vec(seed)
            );
            if cut == 0 {
                format!("{head}: every one guaranteed ({tests} exact tests)\n")
            } else {
                format!(
                    "{head}: {} reach the edge guaranteed, {cut} leave the guaranteed region inside it, bracketed by a CoM that passes and one at most {} m beyond with a counterexample ({tests} exact tests)\n",
                    rays.len() - cut,
                    crate::output::num(*gap)
                )
            }
        }
    }
}

/// The table's lines on the robust region.
fn robust_lines(r: &RobustRegion) -> String {
    match r {
        RobustRegion::Polygon {
            margin,
            vertices,
            lps,
        } => {
            let mut s = format!(
                "robust region (margin ≥ {}): a polygon of {} vertices, the 64 equilibrium regions of the load shifted by the margin box's corners intersected ({lps} support LPs)\n",
                crate::output::num(*margin),
                vertices.len()
            );
            let mut rows = vec![vec!["vertex".to_string(), "centre of mass (m)".to_string()]];
            for (k, v) in vertices.iter().enumerate() {
                rows.push(vec![format!("{}", k + 1), vec(v)]);
            }
            s += &table(&rows);
            s
        }
        RobustRegion::Empty { margin, corner } => match corner {
            Some(c) => format!(
                "robust region (margin ≥ {}): empty: with the box corner {} added no CoM holds the load\n",
                crate::output::num(*margin),
                vec(c)
            ),
            None => format!(
                "robust region (margin ≥ {}): empty: the 64 shifted loads' regions do not meet\n",
                crate::output::num(*margin)
            ),
        },
        RobustRegion::Unknown { reason } => format!("robust region: unknown: {reason}\n"),
    }
}
