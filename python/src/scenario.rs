//! Scenario files from Python: `load_scenario`, `urdf_scenario_json` and
//! the `Scenario` class (static, an I-Cubes motion or a URDF robot's
//! motion), with the helpers of the crate root.

use super::*;
use steadfast::motion::{DiscretisationSpec, MotionModel, MotionReport};
use steadfast::scenario::{Document, NamedText};
use steadfast::text::{Format, TextError};
use steadfast::urdf::UrdfMotionScenario;

enum ScenarioKind {
    Static(Box<StaticScenario>),
    Motion(Box<MotionScenario>),
    /// With the text of its URDF file: the library reads no file, and a
    /// pickled scenario must not depend on one.
    Urdf(Box<UrdfMotionScenario>, String),
}

/// A scenario read by [`load_scenario`] (or built by `urdf_scenario_json`):
/// static (contacts and loads) or a motion (a `[robot]` table), of the
/// I-Cubes or of a URDF robot.
#[pyclass(module = "steadfast._native", frozen)]
pub struct Scenario {
    kind: ScenarioKind,
    path: String,
}

/// What a pickled [`Scenario`] is rebuilt from: its document's JSON, its
/// path and a URDF motion's URDF text.
type ScenarioState = (String, String, Option<String>);

/// A motion's model, either kind, with what its report needs.
struct BuiltMotion {
    model: MotionModel,
    name: Option<String>,
    mu: f64,
    h_s: Option<f64>,
}

/// A library text error as [`InvalidInput`]: the field (else `whole`, what
/// the text was) and, with `located`, the line and column in the text.
fn text_err(py: Python<'_>, e: &TextError, whole: &str, located: bool) -> PyErr {
    let file = e.file.as_deref().unwrap_or(whole);
    let field = if e.field.is_empty() { file } else { &e.field };
    match e.location.filter(|_| located) {
        Some((l, c)) => {
            let err = invalid(py, field, &format!("{} (line {l}, column {c})", e.reason));
            let value = err.value(py);
            let _ = value.setattr("line", l);
            let _ = value.setattr("column", c);
            err
        }
        None => invalid(py, field, &e.reason),
    }
}

/// The kind of a document read from `field` (`path` or `state`); a
/// planning problem is refused, and a URDF motion takes the text `urdf`
/// gives for its file.
fn kind_of(
    py: Python<'_>,
    doc: Document,
    field: &str,
    urdf: impl FnOnce(&str) -> PyResult<String>,
) -> PyResult<ScenarioKind> {
    Ok(match doc {
        Document::Static(s) => ScenarioKind::Static(s),
        Document::Motion(m) => ScenarioKind::Motion(m),
        Document::UrdfMotion(u) => {
            let text = urdf(&u.robot.urdf)?;
            ScenarioKind::Urdf(u, text)
        }
        Document::Plan(_) => {
            return Err(invalid(
                py,
                field,
                "a planning problem (it has `start` and `goal`): a Scenario is a static \
                 or a motion scenario; plan it with `steadfast plan`",
            ))
        }
    })
}

/// The text of `path`, read with the library's cap on scenario text (so a
/// huge file is refused after 16 MiB, not read whole), a leading byte-order
/// mark dropped (as the CLI reads it); the error is the message.
fn read_text(path: &std::path::Path) -> Result<String, String> {
    use std::io::Read;
    let shown = path.display();
    let cannot = |e: std::io::Error| format!("{shown}: cannot read: {e}");
    let max = steadfast::text::MAX_TEXT_BYTES;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(cannot)?
        .take(max as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() > max {
        return Err(format!(
            "{shown}: larger than the {} MiB limit on scenario text",
            max >> 20
        ));
    }
    let mut text = String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        format!("{shown}: not UTF-8 text (invalid byte at offset {at})")
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// Reads a scenario file (TOML, or JSON by extension) into the library's
/// one [`Document`], as the CLI does (the same size cap, strict lengths and
/// CSV files of samples taken relative to the scenario file); a file with a
/// `robot` table is a motion scenario. A planning problem is refused.
#[pyfunction]
pub(crate) fn load_scenario(py: Python<'_>, path: &str) -> PyResult<Scenario> {
    let text = read_text(std::path::Path::new(path)).map_err(|m| invalid(py, "path", &m))?;
    let dir = std::path::Path::new(path)
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."))
        .to_path_buf();
    let mut files = |p: &str| {
        let path = dir.join(p);
        read_text(&path).map(|text| NamedText {
            shown: path.display().to_string(),
            text,
        })
    };
    // The document itself (a syntax error) is named by its file, a CSV
    // file's row by that file.
    let doc = Document::parse_with(&text, Format::of_path(path), &mut files)
        .map_err(|e| text_err(py, &e, path, true))?;
    // The URDF file, as the CLI reads it: beside the scenario file, under
    // the same cap (the library's own, larger, cap on URDF text is then
    // never reached).
    let kind = kind_of(py, doc, "start", |urdf| {
        read_text(&dir.join(urdf)).map_err(|m| invalid(py, "robot.urdf", &m))
    })?;
    Ok(Scenario {
        kind,
        path: path.to_string(),
    })
}

/// Rebuilds a pickled [`Scenario`]: its document's JSON, read by the
/// library's one reader (so it is validated as a file would be), and a
/// URDF motion's URDF text.
#[pyfunction]
#[pyo3(signature = (state, path, urdf=None))]
pub(crate) fn _scenario_from_state(
    py: Python<'_>,
    state: &str,
    path: &str,
    urdf: Option<String>,
) -> PyResult<Scenario> {
    let doc = Document::parse(state, Format::Json).map_err(|e| invalid(py, "state", &e.reason))?;
    let kind = kind_of(py, doc, "state", |_| {
        urdf.ok_or_else(|| invalid(py, "urdf", "a URDF motion's state needs its URDF text"))
    })?;
    Ok(Scenario {
        kind,
        path: path.to_string(),
    })
}

/// A URDF motion scenario from a document built in Python (`urdf_scenario`:
/// the JSON of what a scenario file would hold) and the URDF text, read by
/// the library's one reader, so every field is named and checked as in a
/// file. The JSON's line and column are not the caller's text: errors name
/// the field only. The model is built once here, so a bad joint or a
/// missing trajectory is refused at once, not at the first analysis.
#[pyfunction]
pub(crate) fn urdf_scenario_json(
    py: Python<'_>,
    document: &str,
    urdf: String,
    path: &str,
) -> PyResult<Scenario> {
    let doc =
        Document::parse(document, Format::Json).map_err(|e| text_err(py, &e, "document", false))?;
    let Document::UrdfMotion(u) = doc else {
        return Err(invalid(
            py,
            "robot.urdf",
            "missing: not a URDF motion scenario",
        ));
    };
    u.build(&urdf).map_err(|e| lib_err(py, e))?;
    Ok(Scenario {
        kind: ScenarioKind::Urdf(u, urdf),
        path: path.to_string(),
    })
}

#[pymethods]
impl Scenario {
    /// The scenario's name, if it has one.
    #[getter]
    fn name(&self) -> Option<String> {
        match &self.kind {
            ScenarioKind::Static(s) => s.name.clone(),
            ScenarioKind::Motion(m) => m.name.clone(),
            ScenarioKind::Urdf(u, _) => u.name.clone(),
        }
    }

    /// True for a motion scenario (use `analyze`), false for a static one.
    #[getter]
    fn is_motion(&self) -> bool {
        !matches!(self.kind, ScenarioKind::Static(_))
    }

    /// True for a URDF robot's motion.
    #[getter]
    fn is_urdf(&self) -> bool {
        matches!(self.kind, ScenarioKind::Urdf(..))
    }

    /// The URDF text of a URDF robot's motion, else None.
    #[getter]
    fn urdf(&self) -> Option<String> {
        match &self.kind {
            ScenarioKind::Urdf(_, text) => Some(text.clone()),
            _ => None,
        }
    }

    /// The file it was read from.
    #[getter]
    fn path(&self) -> String {
        self.path.clone()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        // Python's spelling: the repr of a str, or None.
        let repr = |s: &str| -> PyResult<String> {
            Ok(pyo3::types::PyString::new(py, s).repr()?.to_string())
        };
        let name = match self.name() {
            Some(n) => repr(&n)?,
            None => "None".to_string(),
        };
        let urdf = if self.is_urdf() { ", urdf=True" } else { "" };
        Ok(format!(
            "Scenario(path={}, name={name}, motion={}{urdf})",
            repr(&self.path)?,
            if self.is_motion() { "True" } else { "False" }
        ))
    }

    /// The contact problem, under the scenario's friction model or `friction`.
    #[pyo3(signature = (friction=None))]
    fn problem(&self, py: Python<'_>, friction: Option<&str>) -> PyResult<Problem> {
        let model = friction.map(|f| parse_model(py, f)).transpose()?;
        match &self.kind {
            ScenarioKind::Static(s) => {
                let friction = model.unwrap_or(s.friction);
                let inner = s.problem_with(friction).map_err(|e| lib_err(py, e))?;
                let source = Source {
                    contacts: s.contacts.clone(),
                    mu: s.mu,
                    friction,
                    reference_point: inner.origin(),
                };
                Ok(Problem { inner, source })
            }
            _ => {
                let built = self.motion(py, None, model)?.expect("a motion");
                Ok(Problem::wrap(built.model.problem().clone()))
            }
        }
    }

    /// Pickle and copy: the scenario's document as JSON (the library's
    /// serde types) and the path it was read from.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, ScenarioState)> {
        let json = match &self.kind {
            ScenarioKind::Static(s) => serde_json::to_string(s),
            ScenarioKind::Motion(m) => serde_json::to_string(m),
            ScenarioKind::Urdf(u, _) => serde_json::to_string(u),
        }
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let f = py
            .import("steadfast._native")?
            .getattr("_scenario_from_state")?;
        Ok((f, (json, self.path.clone(), self.urdf())))
    }

    /// The ground reaction (F_R, M_O) of a static scenario about its O.
    fn reaction(&self, py: Python<'_>) -> PyResult<[f64; 6]> {
        match &self.kind {
            ScenarioKind::Static(s) => {
                let p = s.problem().map_err(|e| lib_err(py, e))?;
                Ok(s.reaction(&p).map_err(|e| lib_err(py, e))?.as_array())
            }
            _ => Err(invalid(
                py,
                "robot",
                "a motion scenario has a ground reaction per instant: use analyze()",
            )),
        }
    }

    /// The equilibrium region of the CoM (`stability::equilibrium_region`)
    /// of a static scenario with `loads`, or of a motion at time `at`, as
    /// JSON text.
    #[pyo3(signature = (friction=None, at=None))]
    fn region_json(
        &self,
        py: Python<'_>,
        friction: Option<&str>,
        at: Option<f64>,
    ) -> PyResult<String> {
        let (problem, loads) = self.region_load(py, friction, at)?;
        let region = py
            .detach(|| steadfast::stability::equilibrium_region(&problem, &loads))
            .map_err(|e| lib_err(py, e))?;
        serde_json::to_string(&region).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The guaranteed region (`stability::guaranteed_region`, PS = 100 %)
    /// with `rays` rays, as JSON text; `null` when the equilibrium region is
    /// not a polygon.
    #[pyo3(signature = (friction=None, at=None, rays=32))]
    fn guaranteed_region_json(
        &self,
        py: Python<'_>,
        friction: Option<&str>,
        at: Option<f64>,
        rays: usize,
    ) -> PyResult<String> {
        let (problem, loads) = self.region_load(py, friction, at)?;
        let g = py
            .detach(
                || match steadfast::stability::equilibrium_region(&problem, &loads)? {
                    steadfast::stability::Region::Polygon { region } => {
                        steadfast::stability::guaranteed_region(&problem, &loads, &region, rays)
                            .map(Some)
                    }
                    _ => Ok(None),
                },
            )
            .map_err(|e| lib_err(py, e))?;
        serde_json::to_string(&g).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The robust region (`stability::robust_region`, margin ≥ `margin`),
    /// as JSON text.
    #[pyo3(signature = (margin, friction=None, at=None))]
    fn robust_region_json(
        &self,
        py: Python<'_>,
        margin: f64,
        friction: Option<&str>,
        at: Option<f64>,
    ) -> PyResult<String> {
        let (problem, loads) = self.region_load(py, friction, at)?;
        let r = py
            .detach(|| steadfast::stability::robust_region(&problem, &loads, margin))
            .map_err(|e| lib_err(py, e))?;
        serde_json::to_string(&r).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// `analyze_static` of a static scenario, as the JSON text of `check`.
    #[pyo3(signature = (friction=None, bounds=false, method="auto", hs=None, samples=100_000, seed=0, sampler="auto", cone_width=1e-6, independent=None))]
    #[allow(clippy::too_many_arguments)]
    fn check_json(
        &self,
        py: Python<'_>,
        friction: Option<&str>,
        bounds: bool,
        method: &str,
        hs: Option<f64>,
        samples: u64,
        seed: u64,
        sampler: &str,
        cone_width: f64,
        independent: Option<Vec<usize>>,
    ) -> PyResult<String> {
        let ScenarioKind::Static(s) = &self.kind else {
            return Err(invalid(py, "robot", "a motion scenario: use analyze()"));
        };
        let model = friction.map(|f| parse_model(py, f)).transpose()?;
        let options = StaticOptions {
            percentage: percentage_options(
                py,
                method,
                hs.or(s.h_s),
                samples,
                seed,
                sampler,
                cone_width,
                independent,
            )?,
            bounds,
        };
        options
            .percentage
            .check_independent(s.contacts.len())
            .map_err(|e| lib_err(py, e))?;
        let report = py
            .detach(|| s.analyze_static(model, &options))
            .map_err(|e| lib_err(py, e))?;
        serde_json::to_string(&report).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Stability of a motion (thesis Fig. 6.1): a dict of per-step arrays,
    /// the intervals and whether the motion is executable.
    #[pyo3(signature = (step=None, friction=None, tolerance=DEFAULT_TOLERANCE, potential_only=false, method="auto", hs=None, samples=100_000, seed=0, sampler="auto", cone_width=1e-6))]
    #[allow(clippy::too_many_arguments)]
    fn analyze<'py>(
        &self,
        py: Python<'py>,
        step: Option<f64>,
        friction: Option<&str>,
        tolerance: f64,
        potential_only: bool,
        method: &str,
        hs: Option<f64>,
        samples: u64,
        seed: u64,
        sampler: &str,
        cone_width: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let friction = friction.map(|f| parse_model(py, f)).transpose()?;
        let Some(BuiltMotion {
            model,
            name,
            mu,
            h_s,
        }) = self.motion(py, step, friction)?
        else {
            return Err(invalid(
                py,
                "robot",
                "missing: a static scenario has no motion: use check()",
            ));
        };
        let options = AnalysisOptions { tolerance };
        let complete = Complete {
            options: percentage_options(
                py,
                method,
                hs.or(h_s),
                samples,
                seed,
                sampler,
                cone_width,
                None,
            )?,
        };
        let (assessor, kind): (&(dyn InstantAssessor + Sync), AssessorKind) = if potential_only {
            (&PotentialOnly, AssessorKind::Potential)
        } else {
            (&complete, AssessorKind::Complete)
        };
        let analysis = py
            .detach(|| model.analyze(assessor, &options))
            .map_err(|e| lib_err(py, e))?;
        let report = MotionReport::new(name.as_deref(), mu, &model, &analysis, &options, kind);
        let steps: Vec<_> = report.instant_reports().collect();
        let k = steps.len();
        let j = model.joint_count();
        let d = PyDict::new(py);
        d.set_item("scenario", report.name())?;
        // A URDF robot's joint names in the order of theta's columns (as the
        // CLI's JSON), None for the I-Cubes.
        d.set_item("joints", report.joints())?;
        d.set_item("friction", report.friction())?;
        d.set_item("mu", report.mu())?;
        let contacts: Vec<f64> = report.contacts().into_iter().flatten().collect();
        let nc = contacts.len() / 3;
        d.set_item(
            "contacts",
            Array2::from_shape_vec((nc, 3), contacts)
                .expect("n×3")
                .into_pyarray(py),
        )?;
        d.set_item("h", report.step())?;
        d.set_item("instants", report.instants())?;
        d.set_item("tolerance", report.tolerance())?;
        d.set_item("assessor", report.assessor().label())?;
        let t: Vec<f64> = steps.iter().map(|s| s.t).collect();
        d.set_item("t", t.into_pyarray(py))?;
        let theta: Vec<f64> = steps.iter().flat_map(|s| s.theta.to_vec()).collect();
        d.set_item(
            "theta",
            Array2::from_shape_vec((k, j), theta)
                .expect("k×j")
                .into_pyarray(py),
        )?;
        let f: Vec<f64> = steps.iter().flat_map(|s| s.F_R).collect();
        d.set_item(
            "F_R",
            Array2::from_shape_vec((k, 3), f)
                .expect("k×3")
                .into_pyarray(py),
        )?;
        let mo: Vec<f64> = steps.iter().flat_map(|s| s.M_O).collect();
        d.set_item(
            "M_O",
            Array2::from_shape_vec((k, 3), mo)
                .expect("k×3")
                .into_pyarray(py),
        )?;
        let potential: Vec<&str> = steps.iter().map(|s| s.potential).collect();
        d.set_item("potential", potential)?;
        let class: Vec<&str> = steps.iter().map(|s| s.class).collect();
        d.set_item("class", class)?;
        let pct: Vec<f64> = steps
            .iter()
            .map(|s| s.percentage.unwrap_or(f64::NAN))
            .collect();
        d.set_item("percentage", pct.into_pyarray(py))?;
        let guaranteed: Vec<Option<bool>> = steps.iter().map(|s| s.guaranteed).collect();
        d.set_item("guaranteed", guaranteed)?;
        let intervals = PyList::empty(py);
        for i in report.intervals() {
            let iv = PyDict::new(py);
            iv.set_item("from", i.from)?;
            iv.set_item("to", i.to)?;
            iv.set_item("class", i.class)?;
            iv.set_item("first_step", i.first_step)?;
            iv.set_item("last_step", i.last_step)?;
            intervals.append(iv)?;
        }
        d.set_item("intervals", intervals)?;
        // A stance's contacts and the instants one moved (as the CLI's
        // JSON: `contacts = { links = [...] }`), else None.
        let stance = match report.stance() {
            Some(st) => {
                let text =
                    serde_json::to_string(&st).map_err(|e| PyValueError::new_err(e.to_string()))?;
                py.import("json")?.call_method1("loads", (text,))?
            }
            None => py.None().into_bound(py),
        };
        d.set_item("stance", stance)?;
        d.set_item("executable", report.executable())?;
        Ok(d)
    }
}

impl Scenario {
    /// The motion model of either kind of motion scenario (None for a
    /// static one), with the grid step `step` (h, replacing h or N_d) and
    /// the friction model `friction` in place of the scenario's, as
    /// `steadfast analyze --step --friction` takes them.
    fn motion(
        &self,
        py: Python<'_>,
        step: Option<f64>,
        friction: Option<FrictionModel>,
    ) -> PyResult<Option<BuiltMotion>> {
        let overridden = |disc: &mut DiscretisationSpec, model: &mut FrictionModel| {
            if let Some(h) = step {
                disc.h = Some(h);
                disc.n_d = None;
            }
            if let Some(f) = friction {
                *model = f;
            }
        };
        let (built, sc_name, mu, h_s) = match &self.kind {
            ScenarioKind::Static(_) => return Ok(None),
            ScenarioKind::Motion(m) => {
                let mut sc = (**m).clone();
                overridden(&mut sc.discretisation, &mut sc.friction);
                (sc.build(), sc.name, sc.mu, sc.h_s)
            }
            ScenarioKind::Urdf(u, urdf) => {
                let mut sc = (**u).clone();
                overridden(&mut sc.discretisation, &mut sc.friction);
                (sc.build(urdf), sc.name, sc.mu, sc.h_s)
            }
        };
        Ok(Some(BuiltMotion {
            model: built.map_err(|e| lib_err(py, e))?,
            name: sc_name,
            mu,
            h_s,
        }))
    }

    /// The contact problem and the loads a region is taken under: a static
    /// scenario's `loads`, or a motion's at time `at` (`MotionModel::loads_at`).
    fn region_load(
        &self,
        py: Python<'_>,
        friction: Option<&str>,
        at: Option<f64>,
    ) -> PyResult<(steadfast::ContactProblem, steadfast::Loads)> {
        let model = friction.map(|f| parse_model(py, f)).transpose()?;
        match (&self.kind, at) {
            (ScenarioKind::Static(s), None) => {
                let loads = s.movable_loads().map_err(|e| lib_err(py, e))?;
                let problem = s
                    .problem_with(model.unwrap_or(s.friction))
                    .map_err(|e| lib_err(py, e))?;
                Ok((problem, loads))
            }
            (ScenarioKind::Static(_), Some(_)) => Err(invalid(
                py,
                "at",
                "a static scenario has no instants; `at` takes a motion scenario",
            )),
            (_, None) => Err(invalid(
                py,
                "at",
                "a motion scenario: give the instant, at = T (0 <= T <= t_f, s)",
            )),
            (_, Some(t)) => {
                let built = self.motion(py, None, model)?.expect("a motion").model;
                let mut ws = built.workspace();
                let loads = built.loads_at(&mut ws, t).map_err(|e| lib_err(py, e))?;
                Ok((built.problem().clone(), loads))
            }
        }
    }
}
