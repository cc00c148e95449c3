//! Discretisation of the motion, thesis §5.5: N_d = t_f / h intervals, the
//! stability being checked at t = 0, h, 2h, …, t_f.

use serde::{Deserialize, Serialize};

use crate::error::{finite, Error, Result};
use crate::limits::MAX_INTERVALS;

/// How the interval [0, t_f] is divided (§5.5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Discretisation {
    /// Step size h, s. When t_f/h is not an integer the last interval is
    /// shorter, so that t_f is always an instant.
    Step(f64),
    /// Number of intervals N_d (≥ 1).
    Intervals(usize),
}

/// The instants t_k, k = 0, …, N_d, of §5.5; computed on demand, so a grid
/// of any size costs nothing to build.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    t_f: f64,
    h: f64,
    n_d: usize,
}

impl TimeGrid {
    /// The grid over [0, `t_f`].
    pub fn new(t_f: f64, discretisation: Discretisation) -> Result<Self> {
        let t_f = finite("t_f", t_f)?;
        if t_f <= 0.0 {
            return Err(Error::invalid("t_f", "must be positive"));
        }
        match discretisation {
            Discretisation::Step(h) => {
                let h = finite("h", h)?;
                if h <= 0.0 {
                    return Err(Error::invalid("h", "must be positive"));
                }
                let ratio = t_f / h;
                if ratio > MAX_INTERVALS as f64 {
                    return Err(Error::invalid(
                        "h",
                        format!(
                            "t_f / h = {t_f} / {h} gives more than {MAX_INTERVALS} intervals (the limit)"
                        ),
                    ));
                }
                // t_f/h is rarely an exact float (10 / 0.001): round when close.
                let n_d = if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) {
                    ratio.round() as usize
                } else {
                    ratio.ceil() as usize
                }
                .max(1);
                Ok(Self { t_f, h, n_d })
            }
            Discretisation::Intervals(n_d) => {
                if n_d == 0 {
                    return Err(Error::invalid("N_d", "must be at least 1"));
                }
                if n_d > MAX_INTERVALS {
                    return Err(Error::invalid(
                        "N_d",
                        format!("at most {MAX_INTERVALS} intervals are supported, got {n_d}"),
                    ));
                }
                Ok(Self {
                    t_f,
                    h: t_f / n_d as f64,
                    n_d,
                })
            }
        }
    }

    /// t_f, s: the grid's last instant.
    pub fn t_f(&self) -> f64 {
        self.t_f
    }

    /// N_d, the number of intervals.
    pub fn intervals(&self) -> usize {
        self.n_d
    }

    /// N_d + 1, the number of instants.
    pub fn len(&self) -> usize {
        self.n_d + 1
    }

    /// Always false: a grid has at least two instants.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// h, the step size, s.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// t_k = k h (t_{N_d} = t_f exactly); `None` past the end.
    pub fn time(&self, k: usize) -> Option<f64> {
        match k.cmp(&self.n_d) {
            std::cmp::Ordering::Less => Some(k as f64 * self.h),
            std::cmp::Ordering::Equal => Some(self.t_f),
            std::cmp::Ordering::Greater => None,
        }
    }

    /// The instants in order.
    pub fn times(&self) -> impl Iterator<Item = f64> + '_ {
        (0..=self.n_d).map(|k| self.time(k).unwrap_or(self.t_f))
    }
}
