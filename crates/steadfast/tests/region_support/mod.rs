//! What the region tests share: the shipped Case 1 as they take it, and
//! the polygon of an equilibrium region.

use steadfast::contact::ContactProblem;
use steadfast::loads::Loads;
use steadfast::stability::{EquilibriumRegion, Region};

/// The shipped Case 1 (scenarios/thesis/case1-torque.toml) as the region
/// questions take it: its contact problem (with μ = `mu` when given) and
/// its loads, whose CoM they move.
pub fn shipped_case1(mu: Option<f64>) -> (ContactProblem, Loads) {
    let mut sc: steadfast::scenario::Scenario =
        toml::from_str(&crate::motion_support::text("case1-torque.toml")).unwrap();
    if let Some(mu) = mu {
        sc.mu = mu;
    }
    (sc.problem().unwrap(), sc.movable_loads().unwrap())
}

/// The polygon of an equilibrium region; any other kind fails the test.
pub fn polygon(r: Region) -> EquilibriumRegion {
    match r {
        Region::Polygon { region } => region,
        other => panic!("expected a polygon, got {other:?}"),
    }
}
