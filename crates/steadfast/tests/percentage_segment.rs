//! `percentage_segment`: V_N and S of n_z = 1 (Fig. 6.3's one-dimensional
//! form) agree with the exact PS and with the grid's classification.

use steadfast::contact::{ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::GroundReaction;
use steadfast::stability::{percentage_segment, percentage_stability, Method, PercentageOptions};

/// Loads (4.21) on the centred d-square (scenarios/thesis/fig4-7.toml).
fn fig47(model: FrictionModel) -> (ContactProblem, GroundReaction) {
    let h = 0.03;
    let pts = [[-h, -h, 0.0], [-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0]];
    let set = ContactSet::on_ground(&pts, 0.3).unwrap();
    let p = ContactProblem::new(set, model)
        .with_origin([0.0; 3])
        .unwrap();
    let r = GroundReaction::new([0.2, 0.1, 5.0], [0.01, 0.01, 0.05]).unwrap();
    (p, r)
}

#[test]
fn segment_length_ratio_is_the_exact_ps() {
    for model in [FrictionModel::pyramid(4).unwrap(), FrictionModel::Cone] {
        let (p, r) = fig47(model);
        let opts = PercentageOptions::default();
        let seg = percentage_segment(&p, &r, &opts).unwrap().expect("n_z = 1");
        assert_eq!(seg.independent, 3, "the thesis' F_z4");
        let [lo, hi] = seg.valid_normal_forces;
        assert!(0.0 <= lo && lo < hi && hi <= 5.0 + 1e-9, "{lo} {hi}");
        let [slo, shi] = seg.stable_set.expect("S has length");
        assert!(lo - 1e-9 <= slo && slo < shi && shi <= hi + 1e-9);
        let ps = percentage_stability(&p, &r, &opts).unwrap();
        let [plo, phi] = ps.interval.unwrap();
        let ratio = 100.0 * (shi - slo) / (hi - lo);
        assert!(
            plo - 1e-6 <= ratio && ratio <= phi + 1e-6,
            "{model}: {ratio} vs [{plo}, {phi}]"
        );
    }
}

#[test]
fn grid_points_are_stable_exactly_inside_the_segment() {
    let (p, r) = fig47(FrictionModel::pyramid(4).unwrap());
    let seg = percentage_segment(&p, &r, &PercentageOptions::default())
        .unwrap()
        .unwrap();
    let [slo, shi] = seg.stable_set.unwrap();
    let grid = percentage_stability(
        &p,
        &r,
        &PercentageOptions::with_method(Method::Grid { hs: 0.05 }),
    )
    .unwrap();
    let grid = grid.grid().unwrap();
    assert!(grid.points > 10);
    for n in &grid.nodes {
        let x = n.coordinates[0];
        if (x - slo).abs() > 1e-6 && (x - shi).abs() > 1e-6 {
            assert_eq!(n.stable, slo < x && x < shi, "F_z4 = {x}");
        }
    }
}

#[test]
fn segment_is_none_unless_n_z_is_1() {
    let d = 0.06;
    let pts = [
        [0.0, 0.0, 0.0],
        [0.0, d, 0.0],
        [d, d, 0.0],
        [d, 0.0, 0.0],
        [d / 2.0, d / 2.0, 0.0],
    ];
    let set = ContactSet::on_ground(&pts, 0.3).unwrap();
    let p = ContactProblem::new(set, FrictionModel::pyramid(4).unwrap());
    let r = GroundReaction::new([0.0, 0.0, 1.0], [0.03, -0.03, 0.01]).unwrap();
    assert!(percentage_segment(&p, &r, &PercentageOptions::default())
        .unwrap()
        .is_none());
}

#[test]
fn segment_json_numbers_its_contact_from_one_like_the_flags() {
    let (p, r) = fig47(FrictionModel::pyramid(4).unwrap());
    let seg = percentage_segment(&p, &r, &PercentageOptions::default())
        .unwrap()
        .expect("n_z = 1");
    assert_eq!(seg.independent, 3);
    let json = serde_json::to_value(&seg).unwrap();
    assert_eq!(json["independent"], 4, "P4, as --independent 4 names it");
}
