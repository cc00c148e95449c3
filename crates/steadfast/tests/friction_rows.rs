//! Every printed row of eqs. (4.16)–(4.20) and the efficiencies of Fig. 4.6.
#![allow(clippy::approx_constant)] // the thesis prints rounded constants on purpose

use std::f64::consts::PI;

use steadfast::FrictionModel;

/// The thesis' rows `p_x F_x + p_y F_y + p_z μ F_z ≥ 0`, as printed.
fn printed(faces: usize) -> Vec<[f64; 3]> {
    let cm = 0.707107; // μ/√2, eq. (4.16)
    let (c1, c2, c3) = (0.866025, 1.73205, 1.73205);
    let (c4, c5, c6) = (0.92388, (PI / 8.0).cos(), 1.30656);
    let (c7, c8, c9, c10, c11) = (0.951057, 3.07768, 3.07768, 0.726543, 1.17557);
    let (c12, c13, c14, c15, c16) = (0.965926, 0.57735, 1.11536, 1.73205, 1.93185);
    match faces {
        4 => vec![[1., 0., cm], [-1., 0., cm], [0., 1., cm], [0., -1., cm]],
        6 => vec![
            [0., -1., c1],
            [0., 1., c1],
            [c2, -1., c3],
            [c2, 1., c3],
            [-c2, 1., c3],
            [-c2, -1., c3],
        ],
        8 => vec![
            [0., -1., c4],
            [0., 1., c4],
            [1., 0., c5],
            [-1., 0., c5],
            [1., -1., c6],
            [1., 1., c6],
            [-1., 1., c6],
            [-1., -1., c6],
        ],
        10 => vec![
            [0., 1., c7],
            [0., -1., c7],
            [c8, 1., c9],
            [c8, -1., c9],
            [-c8, 1., c9],
            [-c8, -1., c9],
            [c10, 1., c11],
            [c10, -1., c11],
            [-c10, 1., c11],
            [-c10, -1., c11],
        ],
        12 => vec![
            [0., 1., c12],
            [0., -1., c12],
            [1., 0., c12],
            [-1., 0., c12],
            [c13, 1., c14],
            [c13, -1., c14],
            [-c13, 1., c14],
            [-c13, -1., c14],
            [c15, 1., c16],
            [c15, -1., c16],
            [-c15, 1., c16],
            [-c15, -1., c16],
        ],
        _ => unreachable!(),
    }
}

/// Agreement to the 6 significant digits the thesis prints.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 6e-6 * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn every_printed_row_of_4_16_to_4_20_is_a_facet_and_no_facet_is_missing() {
    for faces in [4, 6, 8, 10, 12] {
        let model = FrictionModel::pyramid(faces).unwrap();
        let c = model.apothem();
        // Our facet a·(F_x, F_y) ≤ μ c F_z is the row −a_x F_x − a_y F_y + μ c F_z ≥ 0.
        let ours: Vec<[f64; 3]> = model
            .facet_normals()
            .iter()
            .map(|a| [-a[0], -a[1], c])
            .collect();
        let rows = printed(faces);
        assert_eq!(rows.len(), faces);
        let mut used = vec![false; faces];
        for p in &rows {
            // Scale ours so that the coefficient the thesis prints as ±1 matches.
            let unit = if p[1] != 0.0 { 1 } else { 0 };
            let hit = ours.iter().enumerate().position(|(k, q)| {
                if used[k] || q[unit].abs() < 1e-12 || q[unit].signum() != p[unit].signum() {
                    return false;
                }
                let s = p[unit] / q[unit];
                (0..3).all(|j| {
                    if p[j] == 0.0 {
                        (q[j] * s).abs() < 1e-12
                    } else {
                        close(q[j] * s, p[j])
                    }
                })
            });
            let k = hit.unwrap_or_else(|| panic!("N = {faces}: printed row {p:?} is not a facet"));
            used[k] = true;
        }
        assert!(used.iter().all(|&u| u));
    }
}

#[test]
fn inscribed_edges_lie_on_the_cone_and_outer_facets_touch_it() {
    for faces in [4, 6, 8, 10, 12, 14, 64] {
        let inner = FrictionModel::pyramid(faces).unwrap();
        for e in inner.edges() {
            assert!((e[0].hypot(e[1]) - 1.0).abs() < 1e-12);
        }
        let outer = FrictionModel::outer(faces).unwrap();
        assert_eq!(outer.apothem(), 1.0);
        assert_eq!(outer.facet_normals(), inner.facet_normals());
    }
}

/// Area of the polygon through the edges, by the shoelace formula.
fn area(edges: &[[f64; 2]]) -> f64 {
    let n = edges.len();
    (0..n)
        .map(|k| {
            let (a, b) = (edges[k], edges[(k + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

#[test]
fn efficiency_closed_form_matches_the_polygon_areas_and_fig_4_6() {
    let printed = [
        (4, 0.636620),
        (6, 0.826993),
        (8, 0.900316),
        (10, 0.935489),
        (12, 0.954930),
    ];
    for (faces, eta) in printed {
        let m = FrictionModel::pyramid(faces).unwrap();
        assert!(
            (m.efficiency() - eta).abs() < 5e-7,
            "{faces}: {}",
            m.efficiency()
        );
        assert!((m.efficiency() - area(&m.edges()) / PI).abs() < 1e-12);
        let o = FrictionModel::outer(faces).unwrap();
        assert!((o.efficiency() - area(&o.edges()) / PI).abs() < 1e-12);
        assert!(o.efficiency() > 1.0);
    }
    assert_eq!(FrictionModel::Cone.efficiency(), 1.0);
}

#[test]
fn model_names_round_trip_and_bad_ones_are_rejected() {
    for s in ["pyramid:4", "pyramid:12", "outer:8", "cone", "pyramid:100"] {
        let m: FrictionModel = s.parse().unwrap();
        assert_eq!(m.to_string(), s);
    }
    for s in [
        "pyramid:5",
        "pyramid:2",
        "pyramid:0",
        "outer:3",
        "pyramid",
        "cone:4",
        "x:4",
        "pyramid:-4",
    ] {
        let e = s.parse::<FrictionModel>().unwrap_err();
        assert_eq!(e.field(), "friction", "{s}");
    }
}
