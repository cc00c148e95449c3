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
