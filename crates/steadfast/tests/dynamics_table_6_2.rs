//! Case 2 (1C1L) against the thesis: Table 6.2, the closed-form loads printed
//! before it (§6.5, Case 2), θ_2(t), and the intermediate quantities of §6.5.
#![allow(clippy::needless_range_loop)] // index loops read like the matrix algebra

use std::f64::consts::PI;

use crate::dynamics_support::{case2, close, D};
use steadfast::dynamics::{BodySystemChain, Trajectory};
use steadfast::icubes::{cube_inertia, sub_link_inertia, RigidBody, SUB_LINK_DIMS, SUB_LINK_MASS};

/// Half a unit in the last printed significant digit of `s`.
fn printed_tolerance(s: &str) -> f64 {
    let v: f64 = s.parse().unwrap();
    if v == 0.0 {
        return 1e-12;
    }
    let mantissa = s.split(['e', 'E']).next().unwrap();
    let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
    let significant = digits.trim_start_matches('0').len() as i32;
    let exponent = v.abs().log10().floor() as i32;
    0.5 * 10f64.powi(exponent - significant + 1) * (1.0 + 1e-9)
}

/// Table 6.2 as printed: k, t, F_Rx, F_Ry, F_Rz, M_Ox, M_Oy, M_Oz.
const TABLE_6_2: [[&str; 8]; 6] = [
    ["1", "0", "0", "0", "3.924", "0.232497", "-0.232497", "0"],
    [
        "2",
        "2",
        "-0.000265748",
        "0",
        "3.92504",
        "0.23259",
        "-0.232153",
        "0.0000239173",
    ],
    [
        "3",
        "4",
        "-0.00101017",
        "0",
        "3.92405",
        "0.232502",
        "-0.218599",
        "0.0000909156",
    ],
    [
        "4",
        "6",
        "0.0000526105",
        "0",
        "3.92299",
        "0.232406",
        "-0.172531",
        "-4.73495e-6",
    ],
    [
        "5",
        "8",
        "0.00103874",
        "0",
        "3.92373",
        "0.232473",
        "-0.128017",
        "-0.0000934868",
    ],
    ["6", "10", "0", "0", "3.924", "0.232497", "-0.11772", "0"],
];

#[test]
fn table_6_2_every_row_and_column() {
    let (spec, quintic) = case2();
    let chain = BodySystemChain::new(&spec).unwrap();
    let mut ws = chain.workspace();
    let motion = [Trajectory::from(quintic)];
    for row in TABLE_6_2 {
        let t: f64 = row[1].parse().unwrap();
        let w = chain
            .ground_loads_at(&mut ws, &motion, t)
            .unwrap()
            .as_array();
        for (c, printed) in row[2..].iter().enumerate() {
            let p: f64 = printed.parse().unwrap();
            close(
                &format!("Table 6.2 k={} column {}", row[0], c + 3),
                w[c],
                p,
                printed_tolerance(printed),
            );
        }
    }
}

#[test]
fn printed_theta_2_polynomial() {
    // θ_2(t) = −π t³/200 + 3π t⁴/4000 − 3π t⁵/100000 (after eq. 5.32 in §6.5).
    let (_, q) = case2();
    let a = q.coefficients();
    let printed = [
        0.0,
        0.0,
        0.0,
        -PI / 200.0,
        3.0 * PI / 4000.0,
        -3.0 * PI / 100000.0,
    ];
    for k in 0..6 {
        close(&format!("a_{k}"), a[k], printed[k], 1e-15);
    }
}

#[test]
fn printed_closed_form_loads() {
    let (spec, quintic) = case2();
    let chain = BodySystemChain::new(&spec).unwrap();
    let mut ws = chain.workspace();
    let motion = [Trajectory::from(quintic)];
    for &t in &[0.5, 1.0, 2.5, 3.3, 5.0, 6.7, 7.5, 9.1, 10.0] {
        let j = quintic.eval(t);
        let (c, s, td, tdd) = (j.q.cos(), j.q.sin(), j.qd, j.qdd);
        let (a, b) = (c * td * td + s * tdd, s * td * td - c * tdd);
        // Each printed term, so the tolerance can follow its 6-digit rounding.
        let f_rx = [-0.0117 * a];
        let f_rz = [3.924, 0.0117 * b];
        let m_ox = [0.232497, 0.001053 * b];
        let m_oy = [
            -0.0603315,
            -0.114777 * c,
            -0.0573885 * c * c,
            -0.0573885 * s * s,
            -0.000351 * td * td * (c + s),
            tdd * 0.00101715,
            tdd * 0.000351 * (c - s),
        ];
        let m_oz = [0.001053 * a];
        let w = chain
            .ground_loads_at(&mut ws, &motion, t)
            .unwrap()
            .as_array();
        let check = |name: &str, ours: f64, terms: &[f64]| {
            let v: f64 = terms.iter().sum();
            let tol = terms.iter().map(|x| x.abs()).sum::<f64>() * 5e-6 + 1e-15;
            close(&format!("{name}(t={t})"), ours, v, tol);
        };
        check("F_Rx", w[0], &f_rx);
        close("F_Ry", w[1], 0.0, 1e-15);
        check("F_Rz", w[2], &f_rz);
        check("M_Ox", w[3], &m_ox);
        check("M_Oy", w[4], &m_oy);
        check("M_Oz", w[5], &m_oz);
    }
}

#[test]
fn case_2_intermediate_quantities() {
    let (spec, quintic) = case2();
    let chain = BodySystemChain::new(&spec).unwrap();
    // Ḡ_1^(0) = (d/2, d/2, d/2), Ḡ_2^(2) = (d, 0, d/2) (eqs. 5.1, 5.2).
    let g1 = chain.passive().center_of_mass;
    let g2 = chain.links()[0].body.center_of_mass;
    for k in 0..3 {
        close("G_1", g1[k], [D / 2.0; 3][k], 1e-15);
        close("G_2", g2[k], [D, 0.0, D / 2.0][k], 1e-15);
    }
    // Ĉ^(0,1) as printed.
    let c01 = chain.passive_rotation();
    let printed = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]];
    for r in 0..3 {
        for c in 0..3 {
            close("C01", c01[r][c], printed[r][c], 1e-15);
        }
    }
    // Ĉ^(0,2), P̄_2^(0), ω̄_2^(0), ā_2^(0) as printed, at several t.
    let mut ws = chain.workspace();
    let motion = [Trajectory::from(quintic)];
    for &t in &[1.0, 4.0, 7.0] {
        chain.ground_loads_at(&mut ws, &motion, t).unwrap();
        let j = quintic.eval(t);
        let (c, s) = (j.q.cos(), j.q.sin());
        let l = ws.link(0).unwrap();
        let c02 = [[c, -s, 0.0], [0.0, 0.0, 1.0], [-s, -c, 0.0]];
        for r in 0..3 {
            for k in 0..3 {
                close("C02", l.rotation[(r, k)], c02[r][k], 1e-15);
            }
        }
        let p2 = [D / 2.0 + D * c, 1.5 * D, D / 2.0 - D * s];
        let w2 = [0.0, j.qd, 0.0];
        let al2 = [0.0, j.qdd, 0.0];
        let a2 = [
            -D * (c * j.qd * j.qd + s * j.qdd),
            0.0,
            D * (s * j.qd * j.qd - c * j.qdd),
        ];
        for k in 0..3 {
            close("P2", l.com[k], p2[k], 1e-15);
            close("omega2", l.omega[k], w2[k], 1e-15);
            close("alpha2", l.alpha[k], al2[k], 1e-15);
            close("a2", l.com_acceleration[k], a2[k], 1e-15);
        }
    }
}

#[test]
fn inertias_with_the_one_twelfth_factor() {
    // Eq. (5.4) with 1/12: J_l3 = m_l (d_l1² + d_l2²)/12 = 6.982625e-5 kg·m².
    let j = sub_link_inertia(SUB_LINK_MASS, SUB_LINK_DIMS).unwrap();
    close(
        "J_l1",
        j[0],
        0.0975 * (0.037f64.powi(2) + 0.018f64.powi(2)) / 12.0,
        1e-18,
    );
    close("J_l3", j[2], 6.982_625e-5, 1e-15);
    // Eq. (5.3) with 1/12: J_c = m_c d²/6.
    close(
        "J_c",
        cube_inertia(0.205, 0.06).unwrap(),
        0.205 * 0.0036 / 6.0,
        1e-18,
    );
    // Î_2 of the Case 2 ABS: I_zz enters M_Oy as 0.00101715 − m_a d² = 0.00031515.
    let (spec, _) = case2();
    let abs = RigidBody::combine("abs", &spec.active[0].bodies).unwrap();
    close("I_zz", abs.inertia[2][2], 0.00031515, 5e-9);
    assert_eq!(abs.products_of_inertia(), [0.0, 0.0, 0.0]);
}

/// Erratum D2 evidence: the printed eq. (5.7) (sums of squares) gives the
/// Case 2 ABS I_xy = I_zx = m_l d²/2. That tensor is not a physical inertia
/// (indefinite, so the library rejects it), and its extra terms
/// Φ̂_2 (ΔÎ ᾱ + ω̃ ΔÎ ω̄) would move Table 6.2's row t = 2 s off the printed
/// M_Ox and M_Oz: the thesis' own program used the correct products (zero).
#[test]
fn printed_eq_5_7_contradicts_table_6_2() {
    use nalgebra::{Matrix3, Vector3};
    use steadfast::icubes::{Body, BodyInertia};
    let (spec, quintic) = case2();
    let abs = RigidBody::combine("abs", &spec.active[0].bodies).unwrap();
    let p = SUB_LINK_MASS * D * D / 2.0;
    let mut printed = Matrix3::from_fn(|r, c| abs.inertia[r][c]);
    printed[(0, 1)] = -p;
    printed[(1, 0)] = -p;
    printed[(0, 2)] = -p;
    printed[(2, 0)] = -p;
    assert!(printed.symmetric_eigenvalues().min() < 0.0);
    let body = Body {
        mass: abs.mass,
        center_of_mass: abs.center_of_mass,
        orientation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        inertia: BodyInertia::Tensor {
            tensor: [0, 1, 2].map(|r| [0, 1, 2].map(|c| printed[(r, c)])),
        },
    };
    assert!(body.resolved("abs").is_err());
    // The extra moment at t = 2 s against the printed digits.
    let chain = BodySystemChain::new(&spec).unwrap();
    let mut ws = chain.workspace();
    let w = chain
        .ground_loads_at(&mut ws, &[Trajectory::from(quintic)], 2.0)
        .unwrap();
    let l = ws.link(0).unwrap();
    let phi = l.rotation;
    let (om, al) = (phi.transpose() * l.omega, phi.transpose() * l.alpha);
    let delta = printed - Matrix3::from_fn(|r, c| abs.inertia[r][c]);
    let extra: Vector3<f64> = phi * (delta * al + om.cross(&(delta * om)));
    let m_ox = w.moment[0] + extra[0];
    let m_oz = w.moment[2] + extra[2];
    assert!(
        (m_ox - 0.23259).abs() > printed_tolerance("0.23259"),
        "{m_ox}"
    );
    assert!(
        (m_oz - 0.0000239173).abs() > 10.0 * printed_tolerance("0.0000239173"),
        "{m_oz}"
    );
}
