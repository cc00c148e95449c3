//! Percentage stability of thesis Case 1 (§6.3, Table 6.1, Fig. 6.3).

use crate::common::{case1, D};

use steadfast::contact::FrictionModel;
use steadfast::stability::percentage::Measure;
use steadfast::stability::{
    guaranteed_stability, percentage_stability, Method, PercentageMethod, PercentageOptions,
};

fn grid(hs: f64) -> PercentageOptions {
    PercentageOptions::with_method(Method::Grid { hs })
}

/// Table 6.1's stable points (F_z4, F_z5), N.
const STABLE: [(f64, f64); 16] = [
    (0.0, 0.0),
    (0.0, 0.1),
    (0.0, 0.2),
    (0.1, 0.0),
    (0.1, 0.1),
    (0.1, 0.2),
    (0.2, 0.0),
    (0.2, 0.1),
    (0.2, 0.2),
    (0.3, 0.0),
    (0.3, 0.1),
    (0.3, 0.2),
    (0.4, 0.0),
    (0.4, 0.1),
    (0.4, 0.2),
    (0.5, 0.0),
];

#[test]
fn grid_reproduces_table_6_1() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let ps = percentage_stability(&p, &r, &grid(0.1)).unwrap();
    let g = ps.grid().unwrap();
    assert_eq!((g.points, g.stable), (36, 16));
    assert!((ps.value.unwrap() - 100.0 * 16.0 / 36.0).abs() < 1e-12);
    assert!(ps.potentially_stable);
    for n in &g.nodes {
        let (f4, f5) = (n.coordinates[0], n.coordinates[1]);
        let listed = STABLE
            .iter()
            .any(|(a, b)| (a - f4).abs() < 1e-9 && (b - f5).abs() < 1e-9);
        assert_eq!(n.stable, listed, "point ({f4}, {f5})");
        // (4.22): F_z1 = F_z3 = 0.5 − F_z4 − F_z5/2, F_z2 = F_z4.
        let fz = &n.normal_forces;
        assert!((fz[0] - (0.5 - f4 - f5 / 2.0)).abs() < 1e-9);
        assert!((fz[2] - fz[0]).abs() < 1e-9 && (fz[1] - f4).abs() < 1e-9);
        if n.stable {
            let t = n
                .tangential
                .as_ref()
                .expect("a witness for every stable point");
            check_table_row(fz, t);
        }
    }
    let json = serde_json::to_value(&ps).unwrap();
    assert_eq!(json["grid"]["points"], 36);
    assert_eq!(json["grid"]["stable"], 16);
    assert_eq!(json["method"], "grid");
}

/// (4.9) for Case 1 and (4.16): |F_xi|, |F_yi| ≤ (μ/√2) F_zi.
fn check_table_row(fz: &[f64], t: &[[f64; 2]]) {
    let c = 0.3 / 2f64.sqrt();
    let pts = [[0.0, 0.0], [0.0, D], [D, D], [D, 0.0], [D / 2.0, D / 2.0]];
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for i in 0..5 {
        assert!(
            t[i][0].abs() <= c * fz[i] + 1e-6,
            "F_x{} = {}",
            i + 1,
            t[i][0]
        );
        assert!(
            t[i][1].abs() <= c * fz[i] + 1e-6,
            "F_y{} = {}",
            i + 1,
            t[i][1]
        );
        fx += t[i][0];
        fy += t[i][1];
        mz += -pts[i][1] * t[i][0] + pts[i][0] * t[i][1];
    }
    assert!(fx.abs() < 1e-6 && fy.abs() < 1e-6 && (mz + 0.01).abs() < 1e-7);
}

/// Table 6.1's printed stable rows: F_z4, F_z5, F_x3, F_x4, F_x5, F_y2,
/// F_y3, F_y4, F_y5 — with the two corrections of docs/errata.md (section "Percentage stability")
/// (row (0, 0.1): F_x5 = 0.0212132, not 0.212132; rows (0.1, ·): F_y4 =
/// −0.021213, not −0.21213).
const TABLE: [[f64; 9]; 16] = [
    [0.0, 0.0, 0.060601, 0.0, 0.0, 0.0, -0.10607, 0.0, 0.0],
    [0.0, 0.1, 0.060601, 0.0, 0.0212132, 0.0, -0.09546, 0.0, 0.0],
    [0.0, 0.2, 0.078775, 0.0, 0.0060779, 0.0, -0.08485, 0.0, 0.0],
    [
        0.1, 0.0, 0.039387, -0.02121, 0.0, 0.021213, -0.08485, -0.021213, 0.0,
    ],
    [
        0.1, 0.1, 0.039387, -0.02121, 0.0212132, 0.021213, -0.07425, -0.021213, 0.0,
    ],
    [
        0.1, 0.2, 0.057562, -0.02121, 0.0060779, 0.021213, -0.06364, -0.021213, 0.0,
    ],
    [
        0.2, 0.0, 0.018174, -0.04243, 0.0, 0.042426, -0.06364, -0.04243, 0.0,
    ],
    [
        0.2, 0.1, 0.018174, -0.04243, 0.0212132, 0.042426, -0.05303, -0.04243, 0.0,
    ],
    [
        0.2, 0.2, 0.036349, -0.04243, 0.0060779, 0.042426, -0.04243, -0.04243, 0.0,
    ],
    [
        0.3, 0.0, -0.00304, -0.06364, 0.0, 0.06364, -0.04243, -0.06364, 0.0,
    ],
    [
        0.3, 0.1, -0.00304, -0.06364, 0.0212132, 0.06364, -0.03182, -0.06364, 0.0,
    ],
    [
        0.3, 0.2, 0.015135, -0.06364, 0.0060779, 0.06364, -0.02121, -0.06364, 0.0,
    ],
    [
        0.4, 0.0, -0.02121, -0.08485, 0.0, 0.081818, -0.01817, -0.08485, 0.0,
    ],
    [
        0.4, 0.1, -0.01061, -0.08485, 0.0151353, 0.084853, 0.010607, -0.08485, -0.02121,
    ],
    [
        0.4, 0.2, 0.0, -0.08485, 0.0, 0.084853, 0.0, -0.07877, -0.00608,
    ],
    [0.5, 0.0, 0.0, -0.10607, 0.0, 0.060601, 0.0, -0.0606, 0.0],
];

/// Rebuilds each printed row's F_x1, F_y1, F_x2 by the thesis' (4.13)
/// solution and checks (4.9) and (4.16) to the printed precision.
fn row_forces(row: &[f64; 9]) -> (Vec<f64>, Vec<[f64; 2]>) {
    let [f4, f5, x3, x4, x5, y2, y3, y4, y5] = *row;
    let fz = vec![0.5 - f4 - f5 / 2.0, f4, 0.5 - f4 - f5 / 2.0, f4, f5];
    let x1 = -1.0 / 6.0 - x4 - 0.5 * x5 - y3 - y4 - 0.5 * y5;
    let y1 = -y2 - y3 - y4 - y5;
    let x2 = 1.0 / 6.0 - x3 - 0.5 * x5 + y3 + y4 + 0.5 * y5;
    (fz, vec![[x1, y1], [x2, y2], [x3, y3], [x4, y4], [x5, y5]])
}

fn row_violation(row: &[f64; 9]) -> f64 {
    let c = 0.3 / 2f64.sqrt();
    let (fz, t) = row_forces(row);
    (0..5)
        .map(|i| t[i][0].abs().max(t[i][1].abs()) - c * fz[i])
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn corrected_table_6_1_rows_satisfy_4_9_and_4_16() {
    for row in &TABLE {
        let v = row_violation(row);
        assert!(
            v < 2e-5,
            "row ({}, {}) violates (4.16) by {v}",
            row[0],
            row[1]
        );
    }
}

#[test]
fn printed_table_6_1_misprints_violate_4_16() {
    let mut r = TABLE[1];
    r[4] = 0.212132; // as printed
    assert!(row_violation(&r) > 0.1);
    let mut r = TABLE[3];
    r[7] = -0.21213; // as printed
    assert!(row_violation(&r) > 0.1);
    // μ/√2 · F_z5 = 0.0212132 at F_z5 = 0.1: the printed 0.212132 is ten times it.
    assert!((0.3 / 2f64.sqrt() * 0.1 - 0.0212132).abs() < 1e-7);
}

fn models() -> Vec<FrictionModel> {
    [4, 6, 8, 10, 12]
        .iter()
        .map(|&n| FrictionModel::pyramid(n).unwrap())
        .collect()
}

#[test]
fn exact_ps_of_case1_per_model() {
    let (p, r) = case1(FrictionModel::Cone, 0.01);
    let cone = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
    let [lo, hi] = cone.interval.unwrap();
    let v = cone.value.unwrap();
    eprintln!(
        "Case 1 exact PS under cone: {v:.8} % in [{lo:.8}, {hi:.8}] (N = {:?})",
        cone.faces()
    );
    assert_eq!(cone.method(), PercentageMethod::ExactBracket);
    assert!(lo <= v && v <= hi);
    for m in models() {
        let (p, r) = case1(m, 0.01);
        let ps = percentage_stability(&p, &r, &PercentageOptions::default()).unwrap();
        let v = ps.value.unwrap();
        eprintln!("Case 1 exact PS under {m}: {v:.10} %");
        assert_eq!(ps.method(), PercentageMethod::Exact);
        assert_eq!(ps.measure, Measure::Full);
        assert!(ps.potentially_stable);
        let outer = percentage_stability(
            &p.with_model(FrictionModel::outer(m.faces().unwrap()).unwrap()),
            &r,
            &PercentageOptions::default(),
        )
        .unwrap()
        .value
        .unwrap();
        eprintln!(
            "Case 1 exact PS under outer:{}: {outer:.10} %",
            m.faces().unwrap()
        );
        // pyramid:N ⊂ cone ⊂ outer:N.
        assert!(
            v <= hi + 1e-9 && outer >= lo - 1e-9,
            "{m}: {v} {outer} vs [{lo}, {hi}]"
        );
        let plot = ps.plot().unwrap();
        assert_eq!(plot.independent, vec![3, 4]);
        // V_N is the triangle (0,0), (0.5,0), (0,1) in (F_z4, F_z5).
        assert_eq!(plot.valid_normal_forces.len(), 3);
        assert!(!plot.stable_set.is_empty());
    }
}

#[test]
fn case1_is_not_guaranteed_and_the_counterexample_is_a_vertex() {
    let (p, r) = case1(FrictionModel::pyramid(4).unwrap(), 0.01);
    let g = guaranteed_stability(&p, &r).unwrap();
    assert!(!g.is_guaranteed());
    let c = g.counterexample().unwrap();
    let loaded = c.normal_forces.iter().filter(|f| **f > 1e-12).count();
    assert!(loaded <= 3);
    assert!(c.shortfall.unwrap() > 0.0);
    let json =
        serde_json::to_value(steadfast::stability::guaranteed_stability(&p, &r).unwrap()).unwrap();
    assert_eq!(json["verdict"], false);
    assert!(json["counterexample"].is_object());
}
