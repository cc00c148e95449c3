//! A static check in one call: thesis Case 1 (§6.3), a 6 cm cube of weight
//! W = 1 N under a torque τ = 0.01 N·m about z, on its four corners and its
//! centre. Prints the verdict with its evidence, μ_min, PS and guaranteed
//! stability, then the same report as `steadfast check --format json`.
//!
//! Run: `cargo run --release -p steadfast --example static_check`

use steadfast::analysis::{analyze_static, PercentageReport, StaticOptions};
use steadfast::stability::{MuMin, Verdict};
use steadfast::{ContactProblem, ContactSet, GroundReaction};

fn main() -> Result<(), steadfast::Error> {
    let d = 0.06;
    let contacts = ContactSet::on_ground(
        &[
            [0., 0., 0.],
            [0., d, 0.],
            [d, d, 0.],
            [d, 0., 0.],
            [d / 2., d / 2., 0.],
        ],
        0.3,
    )?;
    let problem = ContactProblem::new(contacts, "pyramid:4".parse()?);
    // Eq. (4.1) about O = P1: F_R = (0, 0, W), M_O = (W d/2, −W d/2, −τ).
    let load = GroundReaction::new([0., 0., 1.], [0.03, -0.03, -0.01])?;
    let report = analyze_static(&problem, &load, &StaticOptions::default())?;

    match &report.potential.verdict {
        Verdict::Stable { forces } => {
            println!("potentially stable; witness forces (N):");
            for (i, f) in forces.iter().enumerate() {
                println!("  P{}: [{:.4}, {:.4}, {:.4}]", i + 1, f[0], f[1], f[2]);
            }
        }
        Verdict::Unstable { certificate } => {
            println!("not potentially stable: c·w = {} N", certificate.load_value)
        }
        Verdict::Unknown { reason } => println!("unknown: {reason}"),
    }
    if let MuMin::Value(mu) = report.mu_min {
        println!("mu_min = {mu:.6}");
    }
    match &report.percentage {
        PercentageReport::Applies {
            percentage,
            guaranteed,
        } => match (&percentage.unknown, percentage.value) {
            (Some(why), _) => println!("PS unknown: {why}"),
            (None, v) => println!(
                "PS = {:.4} % ({}), guaranteed: {}",
                v.unwrap_or(f64::NAN),
                percentage.method(),
                guaranteed.is_guaranteed()
            ),
        },
        PercentageReport::NotApplicable(why) => println!("PS does not apply: {why}"),
    }
    let json = serde_json::to_string_pretty(&report).expect("a report serialises");
    println!(
        "{} bytes of JSON, as `check --format json` prints",
        json.len()
    );
    Ok(())
}
