//! The JSON boundary every mode shares: errors naming the field as the page
//! shows them, the static scenario of a state, and the options of `steadfast
//! check` (and `analyze`) with no flags.

use serde_json::json;
use steadfast::analysis::StaticOptions;
use steadfast::scenario::Scenario;
use steadfast::stability::{MethodName, PercentageOptions, Sampling};
use steadfast::text::{Format, TextError};

/// An error naming the field, as the page shows it.
pub(crate) fn error(field: &str, reason: &str) -> String {
    let message = if field.is_empty() {
        reason.to_string()
    } else {
        format!("{field}: {reason}")
    };
    json!({"ok": false, "error": {"field": field, "reason": reason, "message": message}})
        .to_string()
}

pub(crate) fn text_error(e: &TextError) -> String {
    let reason = match e.location {
        Some((l, c)) => format!("{} (line {l}, column {c})", e.reason),
        None => e.reason.clone(),
    };
    error(&e.field, &reason)
}

pub(crate) fn engine_error(e: &steadfast::Error) -> String {
    match e {
        steadfast::Error::Invalid { field, reason } => error(field, reason),
    }
}

/// The scenario of the page's state (a static scenario as JSON, the schema
/// of scenario files), read by the library's own reader.
pub(crate) fn scenario_of(state: &str) -> Result<Scenario, String> {
    steadfast::text::parse::<Scenario>(state, Format::Json).map_err(|e| text_error(&e))
}

/// The options of `steadfast check` with no flags (percentage::PercentageArgs's
/// defaults in the CLI): automatic method, 100 000 Monte Carlo samples,
/// seed 0, cone width 1e-6, no bounds.
pub(crate) fn check_options() -> Result<StaticOptions, steadfast::Error> {
    Ok(StaticOptions {
        percentage: PercentageOptions::builder()
            .method(MethodName::Auto)
            .hs(None)
            .samples(100_000)
            .seed(0)
            .sampler(Sampling::Auto)
            .cone_width(1e-6)
            .independent(None)
            .build()?,
        bounds: false,
    })
}
