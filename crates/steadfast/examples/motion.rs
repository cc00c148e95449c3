//! A motion analyzed: thesis Case 3 (§6.5, 2C1L), an I-Cubes link lifting a
//! cube over another, read from the shipped scenario file. Prints the
//! maximal intervals of each class (refined by bisection) and whether the
//! motion may be executed.
//!
//! Run: `cargo run --release -p steadfast --example motion`

use steadfast::motion::{AnalysisOptions, Complete, MotionScenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/thesis/case3-2c1l.toml"
    );
    let scenario: MotionScenario = toml::from_str(&std::fs::read_to_string(file)?)?;
    let model = scenario.build()?;
    // Potential, percentage and guaranteed stability at every instant.
    let assessor = Complete::default();
    let analysis = model.analyze(&assessor, &AnalysisOptions::default())?;
    for i in analysis.intervals() {
        println!("{:>9.5} s – {:>9.5} s  {}", i.from, i.to, i.class.label());
    }
    println!("executable: {}", analysis.executable());
    Ok(())
}
