//! `Checker`: potential stability of many single loads on fixed contacts,
//! the library's [`RepeatedChecker`] behind a Python handle whose query costs
//! one face-matrix mat-vec plus the call.

use std::sync::Mutex;

use super::*;
use numpy::PyArrayMethods;
use steadfast::fast::{FaceMatrix, RepeatedChecker};

/// Loads from which `many` hands the batch to [`BatchQuery`] (its f32
/// screen and rayon pool repay its set-up); below, a serial loop over the
/// checker's own face matrix.
const BATCH_FROM: usize = 4096;

/// Potential stability (thesis §4.1, eq. 4.7) of single loads on one fixed
/// contact problem: the face matrix of the contact wrench cone is computed
/// once, each query is one mat-vec.
#[pyclass(module = "steadfast._native", frozen, subclass)]
pub struct Checker {
    problem: Py<Problem>,
    /// A copy of the checker's face matrix, for queries without the lock.
    faces: Option<FaceMatrix>,
    /// Verdicts (evidence) and, without a face matrix, every query.
    repeated: Mutex<RepeatedChecker<'static>>,
}

/// The 6 numbers (F_R, M_O) of `obj`: a float64 array of 6, or any
/// sequence of 6 numbers; a wrong length or type names `field`.
fn wrench_of(py: Python<'_>, field: &str, obj: &Bound<'_, PyAny>) -> PyResult<GroundReaction> {
    let w: [f64; 6] = if let Ok(a) = obj.cast::<PyArray1<f64>>() {
        // SAFETY: the GIL is held from here to the copy below and no Rust
        // reference into the array outlives it; skipping rust-numpy's
        // borrow registry (about 40 % of a query's cost) only forgoes its
        // check against a mutable borrow held by other Rust code, which
        // this crate never takes.
        if let Ok(&[a0, a1, a2, a3, a4, a5]) = unsafe { a.as_slice() } {
            return reaction_of(py, field, [a0, a1, a2, a3, a4, a5]);
        }
        let a = a
            .try_readonly()
            .map_err(|e| invalid(py, field, &e.to_string()))?;
        let v = a.as_array();
        if v.len() != 6 {
            return Err(invalid(
                py,
                field,
                &format!("must have 6 components (F_R, M_O), got {}", v.len()),
            ));
        }
        [v[0], v[1], v[2], v[3], v[4], v[5]]
    } else {
        let v: Vec<f64> = obj.extract().map_err(|_| {
            invalid(
                py,
                field,
                "must be 6 numbers (F_R in N, M_O in N·m about the problem's O)",
            )
        })?;
        <[f64; 6]>::try_from(v.as_slice()).map_err(|_| {
            invalid(
                py,
                field,
                &format!("must have 6 components (F_R, M_O), got {}", v.len()),
            )
        })?
    };
    reaction_of(py, field, w)
}

/// `w` as a ground reaction, validated as every load is; errors name `field`.
fn reaction_of(py: Python<'_>, field: &str, w: [f64; 6]) -> PyResult<GroundReaction> {
    GroundReaction::new([w[0], w[1], w[2]], [w[3], w[4], w[5]]).map_err(|e| match e {
        steadfast::Error::Invalid { field: f, reason } => {
            invalid(py, &f.replace("reaction", field), &reason)
        }
    })
}

impl Checker {
    fn repeated(&self) -> std::sync::MutexGuard<'_, RepeatedChecker<'static>> {
        // A panic inside the library would have been a bug; the checker's
        // state (a loaded simplex) stays consistent, so go on with it.
        self.repeated.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn query(&self, r: &GroundReaction) -> bool {
        match &self.faces {
            Some(f) => f.violated_face(r).is_none(),
            None => self.repeated().query(r).stable,
        }
    }
}

#[pymethods]
impl Checker {
    /// Set-up: the face matrix of `problem`'s contact wrench cone (double
    /// description), or, where there is none (exact cone, μ = 0, too many
    /// faces), the edge simplex loaded once.
    #[new]
    fn new(py: Python<'_>, problem: Py<Problem>) -> Self {
        let inner = problem.get().inner.clone();
        let repeated = py.detach(|| RepeatedChecker::owned(inner));
        let faces = repeated.face_matrix().ok().cloned();
        Checker {
            problem,
            faces,
            repeated: Mutex::new(repeated),
        }
    }

    /// The problem the checker is bound to.
    #[getter]
    fn problem(&self, py: Python<'_>) -> Py<Problem> {
        self.problem.clone_ref(py)
    }

    /// "face-matrix" (one mat-vec per query) or "edge-simplex".
    #[getter]
    fn path(&self) -> &'static str {
        self.repeated().path().label()
    }

    /// Whether `wrench` = (F_R, M_O) is potentially stable: the face test
    /// of `query_many`, no evidence.
    fn __call__(&self, py: Python<'_>, wrench: &Bound<'_, PyAny>) -> PyResult<bool> {
        let r = wrench_of(py, "wrench", wrench)?;
        Ok(self.query(&r))
    }

    /// The verdict with re-checked evidence, as a dict (see `potential`).
    fn verdict<'py>(
        &self,
        py: Python<'py>,
        wrench: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let r = wrench_of(py, "wrench", wrench)?;
        let v = py.detach(|| self.repeated().verdict(&r));
        verdict_dict(py, v)
    }

    /// The answer of `__call__` for every row (F_R, M_O) of `loads` (m×6
    /// float64), GIL released; errors name `loads[i]`, or, with
    /// `on_invalid="unknown"`, such rows are answered not stable and marked
    /// in the returned mask.
    /// (`steadfast.Checker.many` converts the dtype and masks.)
    #[pyo3(name = "_many", signature = (loads, on_invalid="raise"))]
    fn many<'py>(
        &self,
        py: Python<'py>,
        loads: PyReadonlyArray2<'py, f64>,
        on_invalid: &str,
    ) -> PyResult<Flags<'py>> {
        let mode = super::on_invalid(py, on_invalid)?;
        let a = load_rows(py, &loads)?;
        let rows = checked_rows(py, &a, mode)?;
        let mut stable = vec![false; rows.rows.len()];
        let problem = &self.problem.get().inner;
        py.detach(|| {
            if rows.rows.len() >= BATCH_FROM {
                BatchQuery::new(problem).stable_into(&rows.rows, &mut stable)
            } else {
                for (s, r) in stable.iter_mut().zip(&rows.reactions) {
                    *s = self.query(r);
                }
                Ok(())
            }
        })
        .map_err(|e| lib_err(py, e))?;
        let mask = rows.finish(py, &mut stable, mode);
        Ok((stable.into_pyarray(py), mask))
    }

    /// Pickle and copy: a new checker on the (pickled) problem.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Py<Problem>,))> {
        let cls = slf.get_type().into_any();
        Ok((cls, (slf.get().problem.clone_ref(py),)))
    }

    fn __repr__(&self) -> String {
        format!(
            "Checker(contacts={}, friction='{}', path='{}')",
            self.problem.get().inner.contacts().len(),
            self.problem.get().inner.model(),
            self.path()
        )
    }
}
