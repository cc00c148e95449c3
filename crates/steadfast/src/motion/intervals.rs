//! The maximal time intervals of each [`InstantClass`] over [0, t_f]
//! (thesis §6, "unstable during 0 < t < 6 s"): the classes at the instants of
//! §5.5, with every class boundary refined by bisection on t.

use serde::Serialize;

use crate::error::{finite, Error, Result};
use crate::motion::assessment::InstantClass;

/// Default bisection tolerance on a class boundary, s.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// A maximal interval [from, to] on which the sampled class is constant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ClassInterval {
    /// Start, s: 0 or a refined boundary.
    pub from: f64,
    /// End, s: a refined boundary or t_f.
    pub to: f64,
    /// The class of every grid instant in the interval.
    pub class: InstantClass,
    /// Index of the first grid instant in the interval.
    pub first_step: usize,
    /// Index of the last grid instant in the interval.
    pub last_step: usize,
}

/// The switching time between t_lo (class `c_lo`) and t_hi (another class),
/// by bisection until the bracket is at most `tolerance` wide; returns its
/// midpoint, so the error is at most `tolerance`/2 for a single switch. Any
/// class other than `c_lo` counts as switched: a class that lives only
/// between two samples shows up, if at all, as an earlier boundary.
pub fn refine_boundary<F>(
    mut t_lo: f64,
    mut t_hi: f64,
    c_lo: InstantClass,
    tolerance: f64,
    class_at: &mut F,
) -> Result<f64>
where
    F: FnMut(f64) -> Result<InstantClass>,
{
    // Bounded even for a tolerance below the floating-point spacing of t.
    for _ in 0..200 {
        if t_hi - t_lo <= tolerance {
            break;
        }
        let mid = 0.5 * (t_lo + t_hi);
        if mid <= t_lo || mid >= t_hi {
            break;
        }
        if class_at(mid)? == c_lo {
            t_lo = mid;
        } else {
            t_hi = mid;
        }
    }
    Ok(0.5 * (t_lo + t_hi))
}

/// The maximal intervals of constant class of the instants `times`
/// (increasing) with classes `classes`, each boundary refined with
/// [`refine_boundary`] (`class_at` evaluates the class at any time). The
/// intervals cover [times\[0\], times\[last\]] without gaps.
pub fn class_intervals<F>(
    times: &[f64],
    classes: &[InstantClass],
    tolerance: f64,
    mut class_at: F,
) -> Result<Vec<ClassInterval>>
where
    F: FnMut(f64) -> Result<InstantClass>,
{
    let tolerance = finite("tolerance", tolerance)?;
    if tolerance <= 0.0 {
        return Err(Error::invalid("tolerance", "must be positive"));
    }
    if times.len() != classes.len() || times.is_empty() {
        return Err(Error::invalid(
            "classes",
            "needs one class per instant, and at least one instant",
        ));
    }
    let mut out = Vec::new();
    let mut current = ClassInterval {
        from: times[0],
        to: times[0],
        class: classes[0],
        first_step: 0,
        last_step: 0,
    };
    for k in 1..times.len() {
        if classes[k] == current.class {
            current.last_step = k;
            continue;
        }
        let t = refine_boundary(
            times[k - 1],
            times[k],
            classes[k - 1],
            tolerance,
            &mut class_at,
        )?;
        current.to = t;
        out.push(current);
        current = ClassInterval {
            from: t,
            to: t,
            class: classes[k],
            first_step: k,
            last_step: k,
        };
    }
    current.to = times[times.len() - 1];
    out.push(current);
    Ok(out)
}
