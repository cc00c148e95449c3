//! The static mode's optional layers on the ground (docs/regions.md, as
//! `steadfast region` computes them): the guaranteed region (PS = 100 %,
//! thesis §4.3) where it is exact, and the contour lines of the PS map
//! (eq. 4.23 over a grid of CoM positions). They cost more than an answer
//! (the map is grid² PS evaluations), so the page asks for them apart.

use serde_json::json;
use steadfast::stability::{
    equilibrium_region, guaranteed_region, percentage_map, ps_contour, GuaranteedRegion, Region,
};

use serde_json::Value;
use steadfast::scenario::Scenario;

use crate::boundary::{check_options, engine_error, error, scenario_of};

/// The most PS map points per axis the page asks for (64² evaluations).
pub const MAX_LAYER_GRID: usize = 64;
/// The PS levels drawn, %, as `region`'s pictures draw them.
const LEVELS: [f64; 4] = [25.0, 50.0, 75.0, 99.0];
/// Rays of the bracketing when the guaranteed region is not exact (as
/// `region`'s default).
const RAYS: usize = 16;

/// The layers of the page's static state: `{"ok": true, "guaranteed":
/// {"kind", "pieces"?}, "contours": [{"level", "segments"}]}`, with the PS
/// map on a `grid` × `grid` grid (0: none). A scene with no region to draw
/// (no CoM, the cone, an unbounded region) has `"guaranteed": null` and no
/// contours, and says why in `"why"`.
pub fn layers(state: &str, grid: usize) -> String {
    if grid == 1 || grid > MAX_LAYER_GRID {
        return error("grid", &format!("0 (no PS map) or 2 to {MAX_LAYER_GRID}"));
    }
    let sc = match scenario_of(state) {
        Ok(sc) => sc,
        Err(e) => return e,
    };
    match layers_of(&sc, grid) {
        Ok(v) => v.to_string(),
        Err(e) => engine_error(&e),
    }
}

fn layers_of(sc: &Scenario, grid: usize) -> Result<Value, steadfast::Error> {
    let problem = sc.problem()?;
    let none = |why: &str| json!({"ok": true, "guaranteed": null, "contours": [], "why": why});
    let Ok(loads) = sc.movable_loads() else {
        return Ok(none(
            "no centre of mass to move (a scenario with `reaction`)",
        ));
    };
    if !problem.model().is_polyhedral() || !problem.contacts().is_planar_ground() {
        return Ok(none(
            "regions beyond the equilibrium one need a pyramid model on one ground plane",
        ));
    }
    let Region::Polygon { region } = equilibrium_region(&problem, &loads)? else {
        return Ok(none("the equilibrium region is not a polygon"));
    };
    let g = guaranteed_region(&problem, &loads, &region, RAYS)?;
    let kind = serde_json::to_value(&g)
        .ok()
        .and_then(|v| v.get("kind").cloned())
        .unwrap_or(Value::Null);
    let mut guaranteed = json!({ "kind": kind });
    if let Some(pieces) = g.exact_pieces(&region) {
        guaranteed["pieces"] = json!(pieces);
    }
    if let GuaranteedRegion::Exact { area, .. } = g {
        guaranteed["area"] = json!(area);
    }
    let contours: Vec<Value> = if grid == 0 {
        Vec::new()
    } else {
        let map = percentage_map(
            &problem,
            &loads,
            &region,
            grid,
            &check_options()?.percentage,
        )?;
        LEVELS
            .iter()
            .map(|&level| json!({"level": level, "segments": ps_contour(&map, level)}))
            .collect()
    };
    Ok(json!({"ok": true, "guaranteed": guaranteed, "contours": contours}))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse;

    fn state_of(path_text: &str) -> String {
        let v: Value = serde_json::from_str(&parse(path_text, "s.toml")).unwrap();
        v["scenario"].to_string()
    }

    #[test]
    fn case1_at_mu_half_has_exact_guaranteed_pieces_and_contours_inside_its_region() {
        let text = include_str!("../../../docs/img/regions/case1-mu0.5.toml");
        let a: Value = serde_json::from_str(&layers(&state_of(text), 12)).unwrap();
        assert_eq!(a["ok"], true, "{a}");
        assert_eq!(a["guaranteed"]["kind"], "exact", "{a}");
        assert!(!a["guaranteed"]["pieces"].as_array().unwrap().is_empty());
        let c = a["contours"].as_array().unwrap();
        assert_eq!(c.len(), 4);
        assert!(c
            .iter()
            .any(|l| !l["segments"].as_array().unwrap().is_empty()));
    }

    #[test]
    fn a_grid_out_of_range_is_named() {
        let text = include_str!("../../../scenarios/thesis/case1-torque.toml");
        for g in [1, MAX_LAYER_GRID + 1] {
            let a: Value = serde_json::from_str(&layers(&state_of(text), g)).unwrap();
            assert_eq!(a["error"]["field"], "grid", "{a}");
        }
    }
}
