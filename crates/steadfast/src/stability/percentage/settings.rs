//! The settings of percentage stability check themselves, Clarabel style:
//! [`PercentageOptions::builder`] collects them and
//! [`PercentageOptionsBuilder::build`] returns them or a typed error naming
//! the field (`method`, `hs`, `samples`, `sampler`, `cone_width`,
//! `max_faces`, `cone_max_solves`, `independent`: the builder's setters,
//! which the command line's flags and Python's arguments are named after).
//! Method and sampler names parse with [`FromStr`].
//!
//! One rule for the independent contacts: 1-based contact numbers, P1 … Pn,
//! as the scenario files, the command line, Python and the JSON output
//! (`percentage.plot.independent`) number them.

use std::borrow::Cow;
use std::fmt;
use std::str::FromStr;

use super::{Method, PercentageOptions, Sampling};
use crate::error::{Error, Result};

/// The name of a [`Method`], without its parameters: what a user types.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MethodName {
    /// [`Method::Auto`].
    #[default]
    Auto,
    /// [`Method::Exact`].
    Exact,
    /// [`Method::Grid`].
    Grid,
    /// [`Method::MonteCarlo`].
    MonteCarlo,
}

impl MethodName {
    /// Every name, in the order help texts list them.
    pub const ALL: [MethodName; 4] = [
        MethodName::Auto,
        MethodName::Exact,
        MethodName::Grid,
        MethodName::MonteCarlo,
    ];

    /// "auto", "exact", "grid" or "monte-carlo".
    pub fn label(&self) -> &'static str {
        match self {
            MethodName::Auto => "auto",
            MethodName::Exact => "exact",
            MethodName::Grid => "grid",
            MethodName::MonteCarlo => "monte-carlo",
        }
    }
}

impl fmt::Display for MethodName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

impl FromStr for MethodName {
    type Err = Error;

    /// "auto", "exact", "grid" or "monte-carlo"; errors name `method`.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.label() == s)
            .ok_or_else(|| {
                Error::invalid(
                    "method",
                    format!("unknown method '{s}': auto, exact, grid or monte-carlo"),
                )
            })
    }
}

impl Sampling {
    /// Every sampler, in the order help texts list them.
    pub const ALL: [Sampling; 3] = [Sampling::Auto, Sampling::Rejection, Sampling::HitAndRun];

    /// "auto", "rejection" or "hit-and-run", as in JSON.
    pub fn label(&self) -> &'static str {
        match self {
            Sampling::Auto => "auto",
            Sampling::Rejection => "rejection",
            Sampling::HitAndRun => "hit-and-run",
        }
    }
}

impl fmt::Display for Sampling {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

impl FromStr for Sampling {
    type Err = Error;

    /// "auto", "rejection" or "hit-and-run"; errors name `sampler`.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.label() == s)
            .ok_or_else(|| {
                Error::invalid(
                    "sampler",
                    format!("unknown sampler '{s}': auto, rejection or hit-and-run"),
                )
            })
    }
}

/// Collects the settings of [`PercentageOptions`]; [`Self::build`] checks
/// them. Defaults: those of [`PercentageOptions::default`], 10⁵ Monte
/// Carlo samples, seed 0, no h_s.
#[derive(Clone, Debug, PartialEq)]
pub struct PercentageOptionsBuilder {
    method: MethodName,
    hs: Option<f64>,
    samples: u64,
    seed: u64,
    sampler: Sampling,
    cone_width: f64,
    max_faces: usize,
    cone_max_solves: usize,
    independent: Option<Vec<usize>>,
}

impl Default for PercentageOptionsBuilder {
    fn default() -> Self {
        let d = PercentageOptions::default();
        Self {
            method: MethodName::Auto,
            hs: None,
            samples: super::AUTO_SAMPLES,
            seed: 0,
            sampler: d.sampling,
            cone_width: d.cone_width,
            max_faces: d.max_faces,
            cone_max_solves: d.cone_max_solves,
            independent: None,
        }
    }
}

impl PercentageOptionsBuilder {
    /// The method.
    pub fn method(mut self, m: MethodName) -> Self {
        self.method = m;
        self
    }

    /// The grid spacing h_s, N (needed by [`MethodName::Grid`]).
    pub fn hs(mut self, hs: Option<f64>) -> Self {
        self.hs = hs;
        self
    }

    /// Monte Carlo samples.
    pub fn samples(mut self, n: u64) -> Self {
        self.samples = n;
        self
    }

    /// Monte Carlo seed.
    pub fn seed(mut self, s: u64) -> Self {
        self.seed = s;
        self
    }

    /// Monte Carlo sampler.
    pub fn sampler(mut self, s: Sampling) -> Self {
        self.sampler = s;
        self
    }

    /// Width (PS points) of the cone's certified interval.
    pub fn cone_width(mut self, w: f64) -> Self {
        self.cone_width = w;
        self
    }

    /// Most pyramid faces tried while narrowing the cone's interval.
    pub fn max_faces(mut self, n: usize) -> Self {
        self.max_faces = n;
        self
    }

    /// Most SOCPs spent locating the cone's S.
    pub fn cone_max_solves(mut self, n: usize) -> Self {
        self.cone_max_solves = n;
        self
    }

    /// The independent contacts, as 1-based contact numbers.
    pub fn independent(mut self, i: Option<Vec<usize>>) -> Self {
        self.independent = i;
        self
    }

    /// The options, or an error naming the first bad setting.
    pub fn build(self) -> Result<PercentageOptions> {
        let method = match self.method {
            MethodName::Auto => Method::Auto,
            MethodName::Exact => Method::Exact,
            MethodName::Grid => Method::Grid {
                hs: self
                    .hs
                    .ok_or_else(|| Error::invalid("hs", "the grid method needs a spacing h_s"))?,
            },
            MethodName::MonteCarlo => Method::MonteCarlo {
                samples: self.samples,
                seed: self.seed,
            },
        };
        // Checked whatever the method: a wrong value is wrong input even
        // where it is not used.
        check_hs(self.hs, "hs")?;
        check_samples(self.samples, "samples")?;
        let options = PercentageOptions {
            method,
            cone_width: self.cone_width,
            max_faces: self.max_faces,
            cone_max_solves: self.cone_max_solves,
            sampling: self.sampler,
            independent: self.independent,
        };
        options.check_fields("")?;
        Ok(options)
    }
}

fn check_hs(hs: Option<f64>, field: &str) -> Result<()> {
    match hs {
        Some(hs) if !(hs.is_finite() && hs > 0.0) => Err(Error::invalid(
            field,
            format!("must be a positive number of newtons, got {hs}"),
        )),
        _ => Ok(()),
    }
}

fn check_samples(n: u64, field: &str) -> Result<()> {
    if n == 0 {
        return Err(Error::invalid(field, "must be at least 1"));
    }
    if n > crate::limits::MAX_SAMPLES {
        return Err(Error::invalid(
            field,
            format!(
                "at most {} samples are supported, got {n}",
                crate::limits::MAX_SAMPLES
            ),
        ));
    }
    Ok(())
}

/// 1-based contact numbers: each ≥ 1 and named once.
fn check_numbers(list: &[usize], field: &str) -> Result<()> {
    for (k, &i) in list.iter().enumerate() {
        if i == 0 {
            return Err(Error::invalid(
                field,
                "contact 0 is out of range: contact numbers start at 1",
            ));
        }
        if list[..k].contains(&i) {
            return Err(Error::invalid(field, format!("contact {i} is named twice")));
        }
    }
    Ok(())
}

impl PercentageOptions {
    /// A builder that checks the settings ([`PercentageOptionsBuilder`]).
    pub fn builder() -> PercentageOptionsBuilder {
        PercentageOptionsBuilder::default()
    }

    /// Checks every setting that does not depend on the contacts; errors
    /// name the field (`method.hs`, `method.samples`,
    /// `cone_width`, `max_faces`, `cone_max_solves`, `independent`).
    /// [`percentage_stability`](super::percentage_stability) calls it, so
    /// options written as a struct literal are checked too.
    pub fn validate(&self) -> Result<()> {
        match &self.method {
            Method::Grid { hs } => check_hs(Some(*hs), "method.hs")?,
            Method::MonteCarlo { samples, .. } => check_samples(*samples, "method.samples")?,
            Method::Auto | Method::Exact => {}
        }
        self.check_fields("")
    }

    fn check_fields(&self, prefix: &str) -> Result<()> {
        let field = |f: &str| format!("{prefix}{f}");
        if !(self.cone_width.is_finite() && self.cone_width > 0.0) {
            return Err(Error::invalid(
                field("cone_width"),
                "must be a positive number",
            ));
        }
        if self.max_faces < 3 {
            return Err(Error::invalid(
                field("max_faces"),
                format!("a pyramid needs at least 3 faces, got {}", self.max_faces),
            ));
        }
        if self.cone_max_solves == 0 {
            return Err(Error::invalid(
                field("cone_max_solves"),
                "must be at least 1",
            ));
        }
        if let Some(i) = &self.independent {
            check_numbers(i, &field("independent"))?;
        }
        Ok(())
    }

    /// Checks the independent contacts against n_c: n_z = n_c − 3 distinct
    /// contact numbers in 1 … n_c (errors name `independent`). Whether the
    /// solved three are collinear is left to the chart.
    pub fn check_independent(&self, n_c: usize) -> Result<()> {
        let Some(list) = &self.independent else {
            return Ok(());
        };
        let field = "independent";
        for (k, &i) in list.iter().enumerate() {
            if i == 0 || i > n_c {
                return Err(Error::invalid(
                    field,
                    format!("contact {i} is out of range: contacts are numbered 1 … {n_c}"),
                ));
            }
            if list[..k].contains(&i) {
                return Err(Error::invalid(field, format!("contact {i} is named twice")));
            }
        }
        let n_z = n_c.saturating_sub(3);
        if list.len() != n_z {
            return Err(Error::invalid(
                field,
                format!(
                    "must name n_z = n_c − 3 = {n_z} contacts, got {}",
                    list.len()
                ),
            ));
        }
        Ok(())
    }

    /// The options with the independent contacts 0-based, as the charts
    /// index them (borrowed when there are none).
    pub(super) fn zero_based(&self) -> Cow<'_, PercentageOptions> {
        match &self.independent {
            None => Cow::Borrowed(self),
            Some(i) => Cow::Owned(PercentageOptions {
                independent: Some(i.iter().map(|i| i - 1).collect()),
                ..self.clone()
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each bad setting is refused by name, and the names parse back from
    /// their labels.
    #[test]
    fn bad_settings_are_refused_by_name() {
        let field = |b: PercentageOptionsBuilder| b.build().unwrap_err().field().to_string();
        let b = PercentageOptions::builder;
        assert_eq!(field(b().method(MethodName::Grid)), "hs");
        assert_eq!(field(b().hs(Some(-1.0))), "hs");
        assert_eq!(field(b().hs(Some(f64::NAN))), "hs");
        assert_eq!(field(b().samples(0)), "samples");
        assert_eq!(
            field(b().samples(crate::limits::MAX_SAMPLES + 1)),
            "samples"
        );
        assert_eq!(field(b().cone_width(0.0)), "cone_width");
        assert_eq!(field(b().max_faces(2)), "max_faces");
        assert_eq!(field(b().cone_max_solves(0)), "cone_max_solves");
        assert_eq!(field(b().independent(Some(vec![0, 1]))), "independent");
        assert_eq!(field(b().independent(Some(vec![2, 2]))), "independent");
        let ok = b()
            .method(MethodName::Grid)
            .hs(Some(0.1))
            .independent(Some(vec![4, 5]))
            .build()
            .unwrap();
        assert_eq!(ok.method, Method::Grid { hs: 0.1 });
        assert_eq!(ok.independent, Some(vec![4, 5]));
        assert_eq!(ok.check_independent(5), Ok(()));
        for (n, why) in [(4, "out of range"), (6, "n_z = n_c − 3 = 3")] {
            let e = ok.check_independent(n).unwrap_err().to_string();
            assert!(e.starts_with("independent: ") && e.contains(why), "{e}");
        }
        for m in MethodName::ALL {
            assert_eq!(m.label().parse::<MethodName>(), Ok(m));
        }
        for s in Sampling::ALL {
            assert_eq!(s.label().parse::<Sampling>(), Ok(s));
        }
        assert_eq!("fast".parse::<MethodName>().unwrap_err().field(), "method");
        assert_eq!("mcmc".parse::<Sampling>().unwrap_err().field(), "sampler");
        // A struct literal is checked too.
        let lit = PercentageOptions {
            method: Method::MonteCarlo {
                samples: 0,
                seed: 0,
            },
            ..PercentageOptions::default()
        };
        assert_eq!(lit.validate().unwrap_err().field(), "method.samples");
    }
}
