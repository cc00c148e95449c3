//! Scenario files from Python: `load_scenario` and the `Scenario` class
//! (static or motion), with the helpers of the crate root.

use super::*;
use steadfast::motion::MotionReport;
use steadfast::scenario::{Document, NamedText};
use steadfast::text::Format;

enum ScenarioKind {
    Static(Box<StaticScenario>),
    Motion(Box<MotionScenario>),
}

/// A scenario file read by [`load_scenario`]: static (contacts and loads) or
/// a motion (a `[robot]` table).
#[pyclass(module = "steadfast._native", frozen)]
pub struct Scenario {
    kind: ScenarioKind,
    path: String,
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
    let doc = Document::parse_with(&text, Format::of_path(path), &mut files).map_err(|e| {
        // The document itself (a syntax error) is named by its file, a
        // CSV file's row by that file.
        let file = e.file.as_deref().unwrap_or(path);
        let field = if e.field.is_empty() { file } else { &e.field };
        let reason = match e.location {
            Some((l, c)) => format!("{} (line {l}, column {c})", e.reason),
            None => e.reason.clone(),
        };
        let err = invalid(py, field, &reason);
        if let Some((l, c)) = e.location {
            let value = err.value(py);
            let _ = value.setattr("line", l);
            let _ = value.setattr("column", c);
        }
        err
    })?;
    let kind = match doc {
        Document::Static(s) => ScenarioKind::Static(s),
        Document::Motion(m) => ScenarioKind::Motion(m),
        Document::Plan(_) => {
            return Err(invalid(
                py,
                "start",
                "a planning problem (it has `start` and `goal`): load_scenario reads \
                 static and motion scenarios; plan it with `steadfast plan`",
            ))
        }
    };
    Ok(Scenario {
        kind,
        path: path.to_string(),
    })
}

/// Rebuilds a pickled [`Scenario`]: its document's JSON, read by the
/// library's one reader (so it is validated as a file would be).
#[pyfunction]
pub(crate) fn _scenario_from_state(py: Python<'_>, state: &str, path: &str) -> PyResult<Scenario> {
    let doc = Document::parse(state, Format::Json).map_err(|e| invalid(py, "state", &e.reason))?;
    let kind = match doc {
        Document::Static(s) => ScenarioKind::Static(s),
        Document::Motion(m) => ScenarioKind::Motion(m),
        Document::Plan(_) => return Err(invalid(py, "state", "not a Scenario's state")),
    };
    Ok(Scenario {
        kind,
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
        }
    }

    /// True for a motion scenario (use `analyze`), false for a static one.
    #[getter]
    fn is_motion(&self) -> bool {
        matches!(self.kind, ScenarioKind::Motion(_))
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
        Ok(format!(
            "Scenario(path={}, name={name}, motion={})",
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
            ScenarioKind::Motion(m) => {
                let mut m = m.clone();
                if let Some(f) = model {
                    m.friction = f;
                }
                let built = m.build().map_err(|e| lib_err(py, e))?;
                Ok(Problem::wrap(built.problem().clone()))
            }
        }
    }

    /// Pickle and copy: the scenario's document as JSON (the library's
    /// serde types) and the path it was read from.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let json = match &self.kind {
            ScenarioKind::Static(s) => serde_json::to_string(s),
            ScenarioKind::Motion(m) => serde_json::to_string(m),
        }
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let f = py
            .import("steadfast._native")?
            .getattr("_scenario_from_state")?;
        Ok((f, (json, self.path.clone())))
    }

    /// The ground reaction (F_R, M_O) of a static scenario about its O.
    fn reaction(&self, py: Python<'_>) -> PyResult<[f64; 6]> {
        match &self.kind {
            ScenarioKind::Static(s) => {
                let p = s.problem().map_err(|e| lib_err(py, e))?;
                Ok(s.reaction(&p).map_err(|e| lib_err(py, e))?.as_array())
            }
            ScenarioKind::Motion(_) => Err(invalid(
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
        let ScenarioKind::Motion(m) = &self.kind else {
            return Err(invalid(
                py,
                "robot",
                "missing: a static scenario has no motion: use check()",
            ));
        };
        let mut sc = (**m).clone();
        if let Some(h) = step {
            sc.discretisation.h = Some(h);
            sc.discretisation.n_d = None;
        }
        if let Some(f) = friction {
            sc.friction = parse_model(py, f)?;
        }
        let model = sc.build().map_err(|e| lib_err(py, e))?;
        let options = AnalysisOptions { tolerance };
        let complete = Complete {
            options: percentage_options(
                py,
                method,
                hs.or(sc.h_s),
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
        let report =
            MotionReport::new(sc.name.as_deref(), sc.mu, &model, &analysis, &options, kind);
        let steps: Vec<_> = report.instant_reports().collect();
        let k = steps.len();
        let j = model.joint_count();
        let d = PyDict::new(py);
        d.set_item("scenario", report.name())?;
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
        d.set_item("executable", report.executable())?;
        Ok(d)
    }
}

impl Scenario {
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
            (ScenarioKind::Motion(_), None) => Err(invalid(
                py,
                "at",
                "a motion scenario: give the instant, at = T (0 <= T <= t_f, s)",
            )),
            (ScenarioKind::Motion(m), Some(t)) => {
                let mut built = m.build().map_err(|e| lib_err(py, e))?;
                if let Some(f) = model {
                    built = built.with_friction(f);
                }
                let mut ws = built.workspace();
                let loads = built.loads_at(&mut ws, t).map_err(|e| lib_err(py, e))?;
                Ok((built.problem().clone(), loads))
            }
        }
    }
}
