//! The native half of the `steadfast` Python package (`steadfast._native`):
//! thin PyO3 bindings of the library's entry points. The pure-Python half
//! (`python/steadfast/__init__.py`) converts dtypes, wraps reports and
//! documents the API; everything that computes lives in the library.
//!
//! numpy arrays come in borrowed (`PyReadonlyArray`, any strides, no copy)
//! and go out as arrays built from vectors the library already owns (moved,
//! not copied).

use numpy::ndarray::{Array2, ArrayView2};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use steadfast::analysis::{analyze_static, StaticOptions};
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::fast::{check_many as batch_check, potential_stability_fast, BatchQuery};
use steadfast::loads::{GroundReaction, Loads, PointForce};
use steadfast::motion::{
    AnalysisOptions, AssessorKind, Complete, InstantAssessor, MotionScenario, PotentialOnly,
    DEFAULT_TOLERANCE,
};
use steadfast::scenario::Scenario as StaticScenario;
use steadfast::stability::{MethodName, PercentageOptions, Sampling, Verdict};

create_exception!(
    _native,
    InvalidInput,
    PyValueError,
    "Bad input: `.field` names the offending field (a dotted path such as \
     `points[2]` or `contacts[1].mu`), `.reason` says why it was rejected; \
     `.line` and `.column` (1-based) locate it in a scenario file, else None."
);

/// Most contacts a problem may have (checked before anything is allocated).
const MAX_CONTACTS: usize = 100_000;
/// Most loads one `check_many` call takes (48 bytes each on the Rust side).
const MAX_LOADS: usize = 10_000_000;

/// An [`InvalidInput`] naming `field`.
fn invalid(py: Python<'_>, field: &str, reason: &str) -> PyErr {
    let err = InvalidInput::new_err(format!("{field}: {reason}"));
    let value = err.value(py);
    // Setting attributes on a fresh exception instance cannot fail.
    let _ = value.setattr("field", field);
    let _ = value.setattr("reason", reason);
    // Where in a scenario file, when the error is about one (1-based).
    let _ = value.setattr("line", py.None());
    let _ = value.setattr("column", py.None());
    err
}

fn lib_err(py: Python<'_>, e: steadfast::Error) -> PyErr {
    match &e {
        steadfast::Error::Invalid { field, reason } => invalid(py, field, reason),
    }
}

/// Rows of an (n×3) array as `[f64; 3]`, naming `field` on a wrong shape.
fn rows3(
    py: Python<'_>,
    field: &str,
    a: &ArrayView2<'_, f64>,
    limit: usize,
) -> PyResult<Vec<[f64; 3]>> {
    if a.ncols() != 3 {
        return Err(invalid(
            py,
            field,
            &format!("must have shape (n, 3), got ({}, {})", a.nrows(), a.ncols()),
        ));
    }
    if a.nrows() > limit {
        return Err(invalid(
            py,
            field,
            &format!("at most {limit} rows are accepted, got {}", a.nrows()),
        ));
    }
    Ok(a.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect())
}

fn vec3(py: Python<'_>, field: &str, v: &[f64]) -> PyResult<[f64; 3]> {
    <[f64; 3]>::try_from(v).map_err(|_| {
        invalid(
            py,
            field,
            &format!("must have 3 components, got {}", v.len()),
        )
    })
}

fn parse_model(py: Python<'_>, s: &str) -> PyResult<FrictionModel> {
    s.parse::<FrictionModel>().map_err(|e| match e {
        steadfast::Error::Invalid { reason, .. } => invalid(py, "friction", &reason),
    })
}

/// A contact problem: validated contacts, a friction model and the
/// reference point O of the moments (the library's `ContactProblem`).
// `subclass`: the typed façade `steadfast.Problem` is declared as one.
#[pyclass(module = "steadfast._native", frozen, subclass)]
pub struct Problem {
    inner: ContactProblem,
    /// What `inner` was built from: pickling stores these inputs (serde
    /// JSON of the library's `Contact` and `FrictionModel`), so that the
    /// problem is rebuilt bit for bit (normalising a stored normal again
    /// could move its last bit).
    source: Source,
}

/// The inputs of a [`ContactProblem`]: contacts as given, the common μ, the
/// model and O.
#[derive(serde::Serialize, serde::Deserialize)]
struct Source {
    contacts: Vec<Contact>,
    mu: f64,
    friction: FrictionModel,
    reference_point: [f64; 3],
}

impl Source {
    fn build(self) -> steadfast::Result<Problem> {
        let set = ContactSet::new(&self.contacts, self.mu)?;
        let inner = ContactProblem::new(set, self.friction).with_origin(self.reference_point)?;
        Ok(Problem {
            inner,
            source: self,
        })
    }

    /// The inputs that rebuild `p` (a problem made by the library from a
    /// scenario's robot or the standard instance): its frames, with μ and
    /// t₁ per contact.
    fn of(p: &ContactProblem) -> Self {
        let contacts = p
            .contacts()
            .frames()
            .iter()
            .map(|f| Contact {
                position: f.position,
                normal: f.normal,
                mu: Some(f.mu),
                tangent: Some(f.t1),
            })
            .collect();
        Source {
            contacts,
            mu: 0.0,
            friction: p.model(),
            reference_point: p.origin(),
        }
    }
}

impl Problem {
    /// A problem the library built (not from Python's arrays).
    pub(crate) fn wrap(inner: ContactProblem) -> Self {
        let source = Source::of(&inner);
        Problem { inner, source }
    }

    fn state(&self) -> String {
        serde_json::to_string(&self.source).expect("plain numbers and strings")
    }
}

/// Rebuilds a pickled [`Problem`] from its state (the JSON of its inputs).
#[pyfunction]
fn _problem_from_state(py: Python<'_>, state: &str) -> PyResult<Problem> {
    let source: Source = serde_json::from_str(state)
        .map_err(|e| invalid(py, "state", &format!("not a Problem's state: {e}")))?;
    source.build().map_err(|e| lib_err(py, e))
}

#[pymethods]
impl Problem {
    #[new]
    #[pyo3(signature = (points, normals=None, mu=None, mu_common=0.0, friction="pyramid:4", reference_point=None, tangents=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        points: PyReadonlyArray2<'_, f64>,
        normals: Option<PyReadonlyArray2<'_, f64>>,
        mu: Option<PyReadonlyArray1<'_, f64>>,
        mu_common: f64,
        friction: &str,
        reference_point: Option<Vec<f64>>,
        tangents: Option<PyReadonlyArray2<'_, f64>>,
    ) -> PyResult<Self> {
        let pts = rows3(py, "points", &points.as_array(), MAX_CONTACTS)?;
        let n = pts.len();
        let mut contacts: Vec<Contact> = pts.iter().map(|&p| Contact::ground(p)).collect();
        if let Some(nm) = normals {
            let nm = rows3(py, "normals", &nm.as_array(), MAX_CONTACTS)?;
            if nm.len() != n {
                return Err(invalid(
                    py,
                    "normals",
                    &format!("must have one row per point ({n}), got {}", nm.len()),
                ));
            }
            for (c, v) in contacts.iter_mut().zip(nm) {
                c.normal = v;
            }
        }
        if let Some(t) = tangents {
            let t = rows3(py, "tangents", &t.as_array(), MAX_CONTACTS)?;
            if t.len() != n {
                return Err(invalid(
                    py,
                    "tangents",
                    &format!("must have one row per point ({n}), got {}", t.len()),
                ));
            }
            for (c, v) in contacts.iter_mut().zip(t) {
                c.tangent = Some(v);
            }
        }
        if let Some(mu) = mu {
            let mu = mu.as_array();
            if mu.len() != n {
                return Err(invalid(
                    py,
                    "mu",
                    &format!(
                        "must be one number or one per point ({n}), got {}",
                        mu.len()
                    ),
                ));
            }
            for (c, &m) in contacts.iter_mut().zip(mu.iter()) {
                c.mu = Some(m);
            }
        }
        let set = ContactSet::new(&contacts, mu_common).map_err(|e| lib_err(py, e))?;
        let model = parse_model(py, friction)?;
        let mut problem = ContactProblem::new(set, model);
        if let Some(o) = reference_point {
            problem = problem
                .with_origin(vec3(py, "reference_point", &o)?)
                .map_err(|e| lib_err(py, e))?;
        }
        let source = Source {
            contacts,
            mu: mu_common,
            friction: model,
            reference_point: problem.origin(),
        };
        Ok(Problem {
            inner: problem,
            source,
        })
    }

    /// Pickle and copy: the problem is rebuilt from the JSON of its inputs.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let f = py
            .import("steadfast._native")?
            .getattr("_problem_from_state")?;
        Ok((f, (self.state(),)))
    }

    /// Equal contacts (points, normals, tangents, μ), friction model and O.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<Problem>() {
            Ok(o) => self.inner == o.get().inner,
            Err(_) => false,
        }
    }

    /// n_c, the number of contacts.
    fn __len__(&self) -> usize {
        self.inner.contacts().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Problem(contacts={}, friction='{}', reference_point={:?})",
            self.inner.contacts().len(),
            self.inner.model(),
            self.inner.origin()
        )
    }

    /// The contact points P_i, (n, 3).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        self.frames_array(py, |f| f.position)
    }

    /// The unit inward normals n_i, (n, 3).
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        self.frames_array(py, |f| f.normal)
    }

    /// The first tangents t₁ (orienting the pyramids), (n, 3).
    #[getter]
    fn tangents<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        self.frames_array(py, |f| f.t1)
    }

    /// μ_i per contact, (n,).
    #[getter]
    fn mu<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v: Vec<f64> = self
            .inner
            .contacts()
            .frames()
            .iter()
            .map(|f| f.mu)
            .collect();
        v.into_pyarray(py)
    }

    /// The friction model, e.g. "pyramid:4".
    #[getter]
    fn friction(&self) -> String {
        self.inner.model().to_string()
    }

    /// O, the point the moments M_O are taken about.
    #[getter]
    fn reference_point(&self) -> [f64; 3] {
        self.inner.origin()
    }

    /// The same contacts under another friction model.
    fn with_friction(&self, py: Python<'_>, friction: &str) -> PyResult<Problem> {
        let model = parse_model(py, friction)?;
        Ok(Problem {
            inner: self.inner.with_model(model),
            source: Source {
                contacts: self.source.contacts.clone(),
                mu: self.source.mu,
                friction: model,
                reference_point: self.source.reference_point,
            },
        })
    }
}

impl Problem {
    fn frames_array<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&steadfast::contact::ContactFrame) -> [f64; 3],
    ) -> Bound<'py, numpy::PyArray2<f64>> {
        let frames = self.inner.contacts().frames();
        let flat: Vec<f64> = frames.iter().flat_map(&f).collect();
        Array2::from_shape_vec((frames.len(), 3), flat)
            .expect("n×3 by construction")
            .into_pyarray(py)
    }
}

/// The standard benchmark instance of the library (`bench_instance`): n_c
/// contacts on a 0.06 m square, μ = 0.3, O at its centre.
#[pyfunction]
#[pyo3(signature = (contacts, friction="pyramid:4"))]
fn standard_instance(py: Python<'_>, contacts: usize, friction: &str) -> PyResult<Problem> {
    if contacts > MAX_CONTACTS {
        return Err(invalid(py, "contacts", &format!("at most {MAX_CONTACTS}")));
    }
    let model = parse_model(py, friction)?;
    Ok(Problem::wrap(
        steadfast::bench_instance::standard(contacts, model).map_err(|e| lib_err(py, e))?,
    ))
}

/// The load of eq. (4.21) used by the standard instance, as (F_R, M_O).
#[pyfunction]
fn standard_load() -> [f64; 6] {
    steadfast::bench_instance::standard_load().as_array()
}

fn reaction6(py: Python<'_>, field: &str, v: &[f64]) -> PyResult<GroundReaction> {
    if v.len() != 6 {
        return Err(invalid(
            py,
            field,
            &format!("must have 6 components (F_R, M_O), got {}", v.len()),
        ));
    }
    GroundReaction::new([v[0], v[1], v[2]], [v[3], v[4], v[5]]).map_err(|e| match e {
        steadfast::Error::Invalid { field: f, reason } => {
            invalid(py, &f.replace("reaction", field), &reason)
        }
    })
}

/// Eq. (4.1): the ground reaction (F_R, M_O about the problem's O) that
/// balances the weight at the centre of mass plus external forces and moments.
#[pyfunction]
#[pyo3(signature = (problem, mass, center_of_mass, forces=None, force_points=None, moments=None, gravity=None))]
#[allow(clippy::too_many_arguments)]
fn ground_reaction(
    py: Python<'_>,
    problem: &Problem,
    mass: f64,
    center_of_mass: Vec<f64>,
    forces: Option<PyReadonlyArray2<'_, f64>>,
    force_points: Option<PyReadonlyArray2<'_, f64>>,
    moments: Option<PyReadonlyArray2<'_, f64>>,
    gravity: Option<Vec<f64>>,
) -> PyResult<[f64; 6]> {
    let mut loads = Loads::weight(mass, vec3(py, "center_of_mass", &center_of_mass)?);
    if let Some(g) = gravity {
        loads.gravity = vec3(py, "gravity", &g)?;
    }
    let limit = 1_000_000;
    match (forces, force_points) {
        (None, None) => {}
        (Some(f), Some(p)) => {
            let f = rows3(py, "forces", &f.as_array(), limit)?;
            let p = rows3(py, "force_points", &p.as_array(), limit)?;
            if f.len() != p.len() {
                return Err(invalid(
                    py,
                    "force_points",
                    &format!("must have one row per force ({}), got {}", f.len(), p.len()),
                ));
            }
            loads.forces = f
                .into_iter()
                .zip(p)
                .map(|(force, point)| PointForce { force, point })
                .collect();
        }
        (Some(_), None) => return Err(invalid(py, "force_points", "missing: one point per force")),
        (None, Some(_)) => return Err(invalid(py, "forces", "missing: one force per point")),
    }
    if let Some(m) = moments {
        loads.moments = rows3(py, "moments", &m.as_array(), limit)?;
    }
    let r = loads
        .ground_reaction(problem.inner.origin())
        .map_err(|e| lib_err(py, e))?;
    Ok(problem.inner.denoised(r).as_array())
}

/// A verdict as a dict: {"verdict": "stable", "forces": (n,3)} |
/// {"verdict": "unstable", "certificate": {"direction": (6,), "load_value"}} |
/// {"verdict": "unknown", "reason": str}.
fn verdict_dict<'py>(py: Python<'py>, v: Verdict) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("verdict", v.label())?;
    match v {
        Verdict::Stable { forces } => {
            let n = forces.len();
            let flat: Vec<f64> = forces.into_iter().flatten().collect();
            let a = Array2::from_shape_vec((n, 3), flat).expect("n×3 by construction");
            d.set_item("forces", a.into_pyarray(py))?;
        }
        Verdict::Unstable { certificate } => {
            let c = PyDict::new(py);
            c.set_item("direction", certificate.direction.to_vec().into_pyarray(py))?;
            c.set_item("load_value", certificate.load_value)?;
            d.set_item("certificate", c)?;
        }
        Verdict::Unknown { reason } => d.set_item("reason", reason.to_string())?,
    }
    Ok(d)
}

/// Potential stability of one load by the fast path (evidence re-checked,
/// the general solver behind it). Returns a verdict dict.
#[pyfunction]
fn potential<'py>(
    py: Python<'py>,
    problem: &Problem,
    reaction: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = reaction6(py, "reaction", &reaction)?;
    let v = py.detach(|| potential_stability_fast(&problem.inner, &r));
    verdict_dict(py, v)
}

/// What `query_many` and `Checker.many` return: the flags and the mask of
/// invalid rows (with `on_invalid="unknown"`).
type Flags<'py> = (
    Bound<'py, PyArray1<bool>>,
    Option<Bound<'py, PyArray1<bool>>>,
);

/// What `check_many` returns: the flags, the mask of invalid rows (with
/// `on_invalid="unknown"`) and, on demand, the verdict dicts.
type Batch<'py> = (
    Bound<'py, PyArray1<bool>>,
    Option<Bound<'py, PyArray1<bool>>>,
    Option<Bound<'py, PyList>>,
);

/// `loads` as an m×6 view, its shape and size checked (field `loads`).
fn load_rows<'a>(
    py: Python<'_>,
    loads: &'a PyReadonlyArray2<'_, f64>,
) -> PyResult<ArrayView2<'a, f64>> {
    let a = loads.as_array();
    if a.ncols() != 6 {
        return Err(invalid(
            py,
            "loads",
            &format!(
                "must have shape (m, 6): rows (F_R, M_O), got ({}, {})",
                a.nrows(),
                a.ncols()
            ),
        ));
    }
    if a.nrows() > MAX_LOADS {
        return Err(invalid(
            py,
            "loads",
            &format!(
                "at most {MAX_LOADS} rows per call (chunk larger sweeps), got {}",
                a.nrows()
            ),
        ));
    }
    Ok(a)
}

/// Row `i` of `loads` as a ground reaction, validated as a single load is
/// (finite, within range); the error names `loads[i]`: (field, reason).
fn row_reaction(i: usize, r: [f64; 6]) -> Result<GroundReaction, (String, String)> {
    GroundReaction::new([r[0], r[1], r[2]], [r[3], r[4], r[5]]).map_err(|e| match e {
        steadfast::Error::Invalid { field, reason } => {
            (field.replace("reaction", &format!("loads[{i}]")), reason)
        }
    })
}

/// What a batch does with a row that fails validation.
#[derive(Clone, Copy, PartialEq)]
enum OnInvalid {
    /// Raise InvalidInput naming the first such row.
    Raise,
    /// Answer it "unknown" (not stable) and mark it in the mask.
    Unknown,
}

fn on_invalid(py: Python<'_>, s: &str) -> PyResult<OnInvalid> {
    match s {
        "raise" => Ok(OnInvalid::Raise),
        "unknown" => Ok(OnInvalid::Unknown),
        _ => Err(invalid(
            py,
            "on_invalid",
            &format!("must be \"raise\" or \"unknown\", got {s:?}"),
        )),
    }
}

/// The validated rows of a batch: every row as given, its reaction (a zero
/// wrench stands in for an invalid one, whose answer is then overwritten)
/// and, per invalid row, its error message "field: reason".
struct Rows {
    rows: Vec<[f64; 6]>,
    reactions: Vec<GroundReaction>,
    bad: Vec<(usize, String)>,
}

fn checked_rows(py: Python<'_>, a: &ArrayView2<'_, f64>, mode: OnInvalid) -> PyResult<Rows> {
    let mut rows: Vec<[f64; 6]> = Vec::with_capacity(a.nrows());
    let mut reactions = Vec::with_capacity(a.nrows());
    let mut bad = Vec::new();
    for (i, r) in a.rows().into_iter().enumerate() {
        let mut w = [r[0], r[1], r[2], r[3], r[4], r[5]];
        match row_reaction(i, w) {
            Ok(g) => reactions.push(g),
            Err((field, reason)) => {
                if mode == OnInvalid::Raise {
                    return Err(invalid(py, &field, &reason));
                }
                bad.push((i, format!("{field}: {reason}")));
                w = [0.0; 6];
                reactions.push(GroundReaction::new([0.0; 3], [0.0; 3]).expect("zero is valid"));
            }
        }
        rows.push(w);
    }
    Ok(Rows {
        rows,
        reactions,
        bad,
    })
}

impl Rows {
    /// Marks the invalid rows not stable; the mask when they are reported.
    fn finish<'py>(
        &self,
        py: Python<'py>,
        stable: &mut [bool],
        mode: OnInvalid,
    ) -> Option<Bound<'py, PyArray1<bool>>> {
        let mut mask = vec![false; stable.len()];
        for (i, _) in &self.bad {
            stable[*i] = false;
            mask[*i] = true;
        }
        (mode == OnInvalid::Unknown).then(|| mask.into_pyarray(py))
    }
}

/// Potential stability of every row (F_R, M_O) of `loads` (m×6, borrowed),
/// in parallel on rayon's pool with the GIL released. Returns the bool array
/// (unknown counts as not stable), the mask of invalid rows (with
/// `on_invalid="unknown"`) and, with `detail`, the verdict dicts.
#[pyfunction]
#[pyo3(signature = (problem, loads, detail=false, on_invalid="raise"))]
fn check_many<'py>(
    py: Python<'py>,
    problem: &Problem,
    loads: PyReadonlyArray2<'py, f64>,
    detail: bool,
    on_invalid: &str,
) -> PyResult<Batch<'py>> {
    let mode = self::on_invalid(py, on_invalid)?;
    let a = load_rows(py, &loads)?;
    let rows = checked_rows(py, &a, mode)?;
    let inner = &problem.inner;
    let verdicts = py.detach(|| batch_check(inner, &rows.reactions));
    let mut stable: Vec<bool> = verdicts.iter().map(Verdict::is_stable).collect();
    let mask = rows.finish(py, &mut stable, mode);
    let details = if detail {
        let list = PyList::empty(py);
        for v in verdicts {
            list.append(verdict_dict(py, v)?)?;
        }
        for (i, reason) in &rows.bad {
            let d = PyDict::new(py);
            d.set_item("verdict", "unknown")?;
            d.set_item("reason", format!("invalid input: {reason}"))?;
            list.set_item(*i, d)?;
        }
        Some(list)
    } else {
        None
    };
    Ok((stable.into_pyarray(py), mask, details))
}

/// The fast yes/no of every row (F_R, M_O) of `loads` (m×6) by
/// [`BatchQuery::stable_into`]: the face-matrix answer without evidence,
/// GIL released; with `on_invalid="unknown"` also the mask of invalid rows.
#[pyfunction]
#[pyo3(signature = (problem, loads, on_invalid="raise"))]
fn query_many<'py>(
    py: Python<'py>,
    problem: &Problem,
    loads: PyReadonlyArray2<'py, f64>,
    on_invalid: &str,
) -> PyResult<Flags<'py>> {
    let mode = self::on_invalid(py, on_invalid)?;
    let a = load_rows(py, &loads)?;
    let rows = checked_rows(py, &a, mode)?;
    let inner = &problem.inner;
    let mut stable = vec![false; rows.rows.len()];
    py.detach(|| BatchQuery::new(inner).stable_into(&rows.rows, &mut stable))
        .map_err(|e| match e {
            steadfast::Error::Invalid { field, reason } => invalid(py, &field, &reason),
        })?;
    let mask = rows.finish(py, &mut stable, mode);
    Ok((stable.into_pyarray(py), mask))
}

/// Percentage options from the Python keywords, checked by the library's
/// builder (the CLI's flags go through the same one); `independent` holds
/// 1-based contact numbers, as in the scenario files and the CLI.
#[allow(clippy::too_many_arguments)]
fn percentage_options(
    py: Python<'_>,
    method: &str,
    hs: Option<f64>,
    samples: u64,
    seed: u64,
    sampler: &str,
    cone_width: f64,
    independent: Option<Vec<usize>>,
) -> PyResult<PercentageOptions> {
    let built = (|| {
        PercentageOptions::builder()
            .method(method.parse::<MethodName>()?)
            .hs(hs)
            .samples(samples)
            .seed(seed)
            .sampler(sampler.parse::<Sampling>()?)
            .cone_width(cone_width)
            .independent(independent)
            .build()
    })();
    built.map_err(|e| lib_err(py, e))
}

/// The full static analysis (`analyze_static`) of one load, as the JSON text
/// of `steadfast check --format json`.
#[pyfunction]
#[pyo3(signature = (problem, reaction, bounds=false, method="auto", hs=None, samples=100_000, seed=0, sampler="auto", cone_width=1e-6, independent=None))]
#[allow(clippy::too_many_arguments)]
fn check_json(
    py: Python<'_>,
    problem: &Problem,
    reaction: Vec<f64>,
    bounds: bool,
    method: &str,
    hs: Option<f64>,
    samples: u64,
    seed: u64,
    sampler: &str,
    cone_width: f64,
    independent: Option<Vec<usize>>,
) -> PyResult<String> {
    let r = reaction6(py, "reaction", &reaction)?;
    let options = StaticOptions {
        percentage: percentage_options(
            py,
            method,
            hs,
            samples,
            seed,
            sampler,
            cone_width,
            independent,
        )?,
        bounds,
    };
    let inner = &problem.inner;
    // The CLI's rule, in the library: n_c − 3 contact numbers in 1 … n_c.
    options
        .percentage
        .check_independent(inner.contacts().len())
        .map_err(|e| lib_err(py, e))?;
    let report = py
        .detach(|| analyze_static(inner, &r, &options))
        .map_err(|e| lib_err(py, e))?;
    serde_json::to_string(&report).map_err(|e| PyValueError::new_err(e.to_string()))
}

mod batch;
mod checker;
mod scenario;
use checker::Checker;
use scenario::{_scenario_from_state, load_scenario, urdf_scenario_json, Scenario};

/// The native module; `steadfast/__init__.py` is the documented API.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("InvalidInput", m.py().get_type::<InvalidInput>())?;
    m.add("MAX_CONTACTS", MAX_CONTACTS)?;
    m.add("MAX_LOADS", MAX_LOADS)?;
    m.add("STANDARD_GRAVITY", steadfast::loads::STANDARD_GRAVITY)?;
    m.add_class::<Problem>()?;
    m.add_class::<Scenario>()?;
    m.add_class::<Checker>()?;
    // One version for the crate, the wheel (pyproject: dynamic) and Python.
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(_problem_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(_scenario_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(standard_instance, m)?)?;
    m.add_function(wrap_pyfunction!(standard_load, m)?)?;
    m.add_function(wrap_pyfunction!(ground_reaction, m)?)?;
    m.add_function(wrap_pyfunction!(potential, m)?)?;
    m.add_function(wrap_pyfunction!(check_many, m)?)?;
    m.add_function(wrap_pyfunction!(query_many, m)?)?;
    m.add_function(wrap_pyfunction!(check_json, m)?)?;
    m.add_function(wrap_pyfunction!(batch::margin_many, m)?)?;
    m.add_function(wrap_pyfunction!(batch::mu_min_many, m)?)?;
    m.add_function(wrap_pyfunction!(batch::percentage_many, m)?)?;
    m.add_function(wrap_pyfunction!(load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(urdf_scenario_json, m)?)?;
    Ok(())
}
