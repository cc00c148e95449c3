//! The standard benchmark instance: a square of contacts under
//! the load of thesis eq. (4.21).

use crate::contact::{ContactProblem, ContactSet, FrictionModel};
use crate::error::{Error, Result};
use crate::loads::GroundReaction;

/// Side d of the square, m.
pub const SIDE: f64 = 0.06;
/// Friction coefficient μ.
pub const MU: f64 = 0.3;

/// The standard instance with `contacts` = n_c ≥ 4 ground contacts and the
/// given friction model, O at the square's centre.
///
/// Contacts: the 4 corners of a d = 0.06 m square centred on O (in the
/// z = 0 plane), then the centres of a k×k grid of equal cells covering the
/// square, with k = ⌈√(n_c − 4)⌉, taken row by row (y outer, x inner) until
/// n_c contacts exist. For n_c = 4 + k² that is the whole grid (n_c = 4, 5,
/// 8, 13, 20, 68, 260, 1028, …); otherwise the last row is partial (64 = 4 +
/// 60 of an 8×8 grid, 256 = 4 + 252 of 16×16, 1024 = 4 + 1020 of 32×32).
pub fn standard(contacts: usize, model: FrictionModel) -> Result<ContactProblem> {
    if contacts < 4 {
        return Err(Error::invalid(
            "contacts",
            format!("the standard instance needs at least 4 contacts, got {contacts}"),
        ));
    }
    // Before the points are allocated: the contact set would refuse them
    // only once built.
    if contacts > crate::limits::MAX_CONTACTS {
        return Err(Error::invalid(
            "contacts",
            format!(
                "at most {} contacts are supported, got {contacts}",
                crate::limits::MAX_CONTACTS
            ),
        ));
    }
    let h = SIDE / 2.0;
    let mut pts = vec![[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]];
    let inner = contacts - 4;
    let k = (inner as f64).sqrt().ceil() as usize;
    'grid: for iy in 0..k {
        for ix in 0..k {
            if pts.len() == contacts {
                break 'grid;
            }
            let c = |i: usize| -h + SIDE * (i as f64 + 0.5) / k as f64;
            pts.push([c(ix), c(iy), 0.0]);
        }
    }
    let set = ContactSet::on_ground(&pts, MU)?;
    ContactProblem::new(set, model).with_origin([0.0; 3])
}

/// The load of eq. (4.21): F_R = (0.2, 0.1, 5) N, M_O = (0.01, 0.01, 0.05) N·m.
pub fn standard_load() -> GroundReaction {
    GroundReaction {
        force: [0.2, 0.1, 5.0],
        moment: [0.01, 0.01, 0.05],
    }
}

/// One instance of the static-analysis benchmark: a contact problem and the
/// ground reaction on it.
#[derive(Clone, Debug)]
pub struct StaticInstance {
    /// Short name: the contact layout, n_c and the friction model.
    pub name: String,
    /// The contacts and friction model, O as documented per instance.
    pub problem: ContactProblem,
    /// F_R and M_O about the problem's origin.
    pub reaction: GroundReaction,
}

/// The instances of the static-analysis benchmark (`steadfast bench
/// static`, `cargo bench --bench static_analysis`):
///
/// - `square-4`: [`standard`] with n_c = 4 under [`standard_load`];
/// - `case1-5`: thesis §6.3 Case 1 (scenarios/thesis/case1-torque.toml), the
///   cube's four bottom corners and the face centre, O = P1, F_R = (0, 0,
///   1) N, M_O = (0.03, −0.03, −0.01) N·m;
/// - `grid-8`: a 2×4 grid of contacts 0.06 m apart (μ = 0.3, O at the
///   first), under 5 N pushed by (0.4, 0.2) N at (0.08, 0.035, 0.05) m
///   with a 0.02 N·m twist;
///
/// each with the inscribed pyramid of 4 faces, and `square-4` and `case1-5`
/// again with the cone.
pub fn static_instances() -> Result<Vec<StaticInstance>> {
    let pyramid = FrictionModel::Pyramid { faces: 4 };
    let case1 = |model| -> Result<ContactProblem> {
        let pts = [
            [0.0, 0.0, 0.0],
            [0.0, 0.06, 0.0],
            [0.06, 0.06, 0.0],
            [0.06, 0.0, 0.0],
            [0.03, 0.03, 0.0],
        ];
        ContactProblem::new(ContactSet::on_ground(&pts, 0.3)?, model).with_origin([0.0; 3])
    };
    let case1_load = GroundReaction {
        force: [0.0, 0.0, 1.0],
        moment: [0.03, -0.03, -0.01],
    };
    let grid = |model| -> Result<ContactProblem> {
        let pts: Vec<[f64; 3]> = (0..2)
            .flat_map(|iy| (0..4).map(move |ix| [0.06 * ix as f64, 0.06 * iy as f64, 0.0]))
            .collect();
        ContactProblem::new(ContactSet::on_ground(&pts, MU)?, model).with_origin([0.0; 3])
    };
    // M_O = p × F + (0, 0, 0.02) for F = (0.4, 0.2, 5) at p = (0.08, 0.035, 0.05).
    let grid_load = GroundReaction {
        force: [0.4, 0.2, 5.0],
        moment: [0.165, -0.38, 0.022],
    };
    let inst = |name: &str, problem, reaction| StaticInstance {
        name: name.to_string(),
        problem,
        reaction,
    };
    Ok(vec![
        inst("square-4/pyramid:4", standard(4, pyramid)?, standard_load()),
        inst("case1-5/pyramid:4", case1(pyramid)?, case1_load),
        inst("grid-8/pyramid:4", grid(pyramid)?, grid_load),
        inst(
            "square-4/cone",
            standard(4, FrictionModel::Cone)?,
            standard_load(),
        ),
        inst("case1-5/cone", case1(FrictionModel::Cone)?, case1_load),
    ])
}
