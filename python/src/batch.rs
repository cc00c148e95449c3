//! The static analysis' numbers for many loads on one problem: robustness
//! margin, μ_min and percentage stability per row, in parallel with the GIL
//! released (what `check` gives one load at a time).

use rayon::prelude::*;

use super::*;
use steadfast::analysis::percentage_applies;
use steadfast::stability::{mu_min, percentage_stability, robustness_margin};

/// The rows' values (NaN where a row has none) and the invalid-row mask.
type Values<'py> = (
    Bound<'py, PyArray1<f64>>,
    Option<Bound<'py, PyArray1<bool>>>,
);

/// `f` of every valid row of `loads` on rayon's pool, GIL released; NaN for
/// the invalid rows (with `on_invalid="unknown"`, marked in the mask).
fn per_row<'py>(
    py: Python<'py>,
    loads: &PyReadonlyArray2<'py, f64>,
    on_invalid: &str,
    f: impl Fn(&GroundReaction) -> steadfast::Result<f64> + Sync,
) -> PyResult<Values<'py>> {
    let mode = self::on_invalid(py, on_invalid)?;
    let a = load_rows(py, loads)?;
    let rows = checked_rows(py, &a, mode)?;
    let mut skip = vec![false; rows.reactions.len()];
    for (i, _) in &rows.bad {
        skip[*i] = true;
    }
    let values: Vec<steadfast::Result<f64>> = py.detach(|| {
        rows.reactions
            .par_iter()
            .zip(skip.par_iter())
            .with_min_len(4)
            .map(|(r, &skip)| if skip { Ok(f64::NAN) } else { f(r) })
            .collect()
    });
    let values = values
        .into_iter()
        .collect::<steadfast::Result<Vec<f64>>>()
        .map_err(|e| lib_err(py, e))?;
    let mut flags = vec![false; values.len()];
    let mask = rows.finish(py, &mut flags, mode);
    Ok((values.into_pyarray(py), mask))
}

/// The robustness margin of every row (F_R, M_O) of `loads`, the one
/// `check` reports (signed: ≥ 0 inside the stable set, < 0 outside; its
/// norm is the report's `margin_norm`); NaN where the verdict is unknown.
#[pyfunction]
#[pyo3(signature = (problem, loads, on_invalid="raise"))]
pub(crate) fn margin_many<'py>(
    py: Python<'py>,
    problem: &Problem,
    loads: PyReadonlyArray2<'py, f64>,
    on_invalid: &str,
) -> PyResult<Values<'py>> {
    let p = &problem.inner;
    per_row(py, &loads, on_invalid, |r| {
        let verdict = potential_stability_fast(p, r);
        Ok(robustness_margin(p, r, &verdict)
            .value()
            .unwrap_or(f64::NAN))
    })
}

/// μ_min of every row (Fig. 4.11: the smallest common μ that holds the
/// load), the one `check` reports; +inf where no μ suffices, NaN where the
/// solver could not decide.
#[pyfunction]
#[pyo3(signature = (problem, loads, on_invalid="raise"))]
pub(crate) fn mu_min_many<'py>(
    py: Python<'py>,
    problem: &Problem,
    loads: PyReadonlyArray2<'py, f64>,
    on_invalid: &str,
) -> PyResult<Values<'py>> {
    let p = &problem.inner;
    per_row(py, &loads, on_invalid, |r| {
        let m = mu_min(p, r);
        Ok(match m.status() {
            steadfast::stability::MuMinStatus::Value => m.value().unwrap_or(f64::NAN),
            steadfast::stability::MuMinStatus::Never => f64::INFINITY,
            steadfast::stability::MuMinStatus::Unknown => f64::NAN,
        })
    })
}

/// Percentage stability PS (eq. 4.23, in %) of every row, computed as
/// `check` computes it with the same options; NaN where PS is unknown or,
/// with the default method, cannot be computed. The value is read from
/// the result's JSON (the form `check` reports), not from its fields.
#[pyfunction]
#[pyo3(signature = (problem, loads, method="auto", hs=None, samples=100_000, seed=0, sampler="auto", cone_width=1e-6, independent=None, on_invalid="raise"))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn percentage_many<'py>(
    py: Python<'py>,
    problem: &Problem,
    loads: PyReadonlyArray2<'py, f64>,
    method: &str,
    hs: Option<f64>,
    samples: u64,
    seed: u64,
    sampler: &str,
    cone_width: f64,
    independent: Option<Vec<usize>>,
    on_invalid: &str,
) -> PyResult<Values<'py>> {
    let p = &problem.inner;
    // As analyze_static: an error of the default method is an unknown PS,
    // one of a method the caller chose is raised (decided from the
    // arguments, not from the options' fields).
    let lenient = method == "auto" && independent.is_none();
    let options = percentage_options(
        py,
        method,
        hs,
        samples,
        seed,
        sampler,
        cone_width,
        independent,
    )?;
    options
        .check_independent(p.contacts().len())
        .map_err(|e| lib_err(py, e))?;
    if let Err(why) = percentage_applies(p.contacts()) {
        return Err(invalid(py, "contacts", &why.to_string()));
    }
    per_row(py, &loads, on_invalid, |r| {
        match percentage_stability(p, r, &options) {
            Ok(pct) => {
                let json = serde_json::to_value(&pct).expect("numbers and labels");
                Ok(json
                    .get("value")
                    .and_then(serde_json::Value::as_f64)
                    .filter(|_| json.get("unknown").is_none_or(|u| u.is_null()))
                    .unwrap_or(f64::NAN))
            }
            Err(_) if lenient => Ok(f64::NAN),
            Err(e) => Err(e),
        }
    })
}
