//! What percentage stability is asked: the method (grid, exact, Monte
//! Carlo or automatic, thesis §4.3) and its settings.

use serde::Serialize;

/// How PS is computed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// [`Method::Exact`] when n_z ≤ 3, and for the pyramid models when
    /// n_z ≤ 7; else (or when the exact volume gives up on too many
    /// vertices) [`Method::MonteCarlo`] with 10⁵ samples and seed 0.
    Auto,
    /// The thesis' search (§4.3, Case 1): grid points k·h_s in the
    /// independent F_z's, counted in V_N and in S.
    Grid {
        /// h_s, N (the thesis prints metres; it is a force step). The
        /// grid's axes are [`PercentageOptions::independent`].
        hs: f64,
    },
    /// The exact volume ratio (n_z ≤ 7: clipping for n_z ≤ 3, vertex
    /// enumeration and triangulation beyond). For the cone a certified interval:
    /// for n_z ≤ 2 from witnessed points of S (inner) and cuts of the cone's
    /// support function (outer), refined to `cone_width`; for n_z = 3 from
    /// the inscribed and circumscribed pyramids.
    Exact,
    /// Uniform samples of V_N (exact rejection sampling), with a 95 %
    /// Wilson interval.
    MonteCarlo {
        /// Number of samples of V_N.
        samples: u64,
        /// Seed of the generator: equal seeds give equal results.
        seed: u64,
    },
}

/// The sampler of [`Method::MonteCarlo`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum Sampling {
    /// Rejection where a pilot keeps at least one box draw in 1000 (exactly
    /// uniform, independent samples), hit-and-run elsewhere.
    Auto,
    /// Always rejection (fails with a typed error when V_N fills too little
    /// of its bounding box).
    Rejection,
    /// Always coordinate hit-and-run (asymptotically uniform; the interval
    /// from batch means).
    HitAndRun,
}

/// Options of [`percentage_stability`](super::percentage_stability). Build them with
/// [`PercentageOptions::builder`], which checks every setting and names the
/// bad one; options written as a literal are checked by
/// [`PercentageOptions::validate`] when used.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PercentageOptions {
    /// The method.
    pub method: Method,
    /// Largest width (in PS points) of the cone's certified interval.
    pub cone_width: f64,
    /// Most pyramid faces tried while narrowing the cone's interval
    /// (n_z = 3; for n_z ≤ 2 the cone's boundary is located directly).
    pub max_faces: usize,
    /// Most SOCPs spent locating the cone's S (n_z ≤ 2) before the interval
    /// is returned wider than `cone_width`.
    pub cone_max_solves: usize,
    /// How Monte Carlo draws its samples of V_N.
    pub sampling: Sampling,
    /// The independent contacts of the chart, as 1-based contact numbers
    /// (P1 … Pn, as everywhere): the grid's axes, and the plot's
    /// coordinates of the exact methods. `None` takes the thesis' F_z4 …
    /// F_zn, solving F_z1, F_z2, F_z3. PS itself does not depend on it
    /// (except through the grid's points).
    pub independent: Option<Vec<usize>>,
}

impl Default for PercentageOptions {
    fn default() -> Self {
        Self {
            method: Method::Auto,
            cone_width: 1e-6,
            max_faces: crate::limits::MAX_FACES,
            cone_max_solves: 20_000,
            sampling: Sampling::Auto,
            independent: None,
        }
    }
}

impl PercentageOptions {
    /// Default options with the given method.
    pub fn with_method(method: Method) -> Self {
        Self {
            method,
            ..Self::default()
        }
    }
}
