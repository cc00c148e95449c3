//! steadfast: does a modular robot stay put on the ground, and how sure is that?
//!
//! The engine of the thesis "Dynamic stability analysis of modular,
//! self-reconfigurable robotic systems" (METU, 2005), chapters 4–6: contact
//! stability of a rigid body on Coulomb-friction contacts (potential,
//! percentage and guaranteed stability) and the ground loads of an I-Cubes
//! robot during a joint motion.
//!
//! ```
//! use steadfast::{ContactProblem, ContactSet, FrictionModel, GroundReaction};
//! use steadfast::stability::{potential_stability, Verdict};
//!
//! // Thesis Case 1: a 6 cm cube, W = 1 N, τ = 0.01 N·m about z.
//! let d = 0.06;
//! let contacts = ContactSet::on_ground(
//!     &[[0., 0., 0.], [0., d, 0.], [d, d, 0.], [d, 0., 0.], [d / 2., d / 2., 0.]],
//!     0.3,
//! )?;
//! let problem = ContactProblem::new(contacts, "pyramid:4".parse()?);
//! let load = GroundReaction::new([0., 0., 1.], [0.03, -0.03, -0.01])?;
//! match potential_stability(&problem, &load) {
//!     Verdict::Stable { forces } => assert_eq!(forces.len(), 5),
//!     other => panic!("{other:?}"),
//! }
//! # Ok::<(), steadfast::Error>(())
//! ```
//!
//! The static analysis in one call, [`analyze_static`] (the same report as
//! `steadfast check`):
//!
//! ```
//! use steadfast::analysis::{analyze_static, StaticOptions};
//! use steadfast::stability::Verdict;
//! use steadfast::{ContactProblem, ContactSet, GroundReaction};
//!
//! let d = 0.06;
//! let contacts = ContactSet::on_ground(&[[0., 0., 0.], [0., d, 0.], [d, d, 0.], [d, 0., 0.]], 0.3)?;
//! let problem = ContactProblem::new(contacts, "pyramid:4".parse()?);
//! let load = GroundReaction::new([0., 0., 1.], [0.03, -0.03, 0.0])?;
//! let report = analyze_static(&problem, &load, &StaticOptions::default())?;
//! if let Verdict::Stable { forces } = &report.potential.verdict { /* … */ }
//! let ps = report.percentage.percentage().and_then(|p| p.value); // PS in %
//! # assert!(report.potential.verdict.is_stable());
//! # assert!(ps.is_some());
//! # Ok::<(), steadfast::Error>(())
//! ```
//!
//! Potential stability alone (docs/library.md):
//!
//! ```
//! use steadfast::{ContactProblem, ContactSet, GroundReaction};
//! use steadfast::stability::{potential_stability, Verdict};
//!
//! let d = 0.06;
//! let contacts = ContactSet::on_ground(&[[0., 0., 0.], [0., d, 0.], [d, d, 0.], [d, 0., 0.]], 0.3)?;
//! let problem = ContactProblem::new(contacts, "pyramid:4".parse()?);
//! let load = GroundReaction::new([0., 0., 1.], [0.03, -0.03, 0.0])?;
//! if let Verdict::Stable { forces } = potential_stability(&problem, &load) { /* … */ }
//! # Ok::<(), steadfast::Error>(())
//! ```
#![deny(missing_docs)]

pub mod analysis;
#[doc(hidden)] // the CLI's and the benches' standard instance, not API
pub mod bench_instance;
pub mod contact;
pub mod dynamics;
pub mod error;
/// The fast potential-stability checkers, at their short path
/// ([`stability::potential::fast`]).
pub use stability::potential::fast;
pub mod ground;
pub mod icubes;
pub mod limits;
pub mod loads;
pub mod motion;
mod numerics;
pub mod scenario;
pub mod stability;
pub mod text;
#[cfg(feature = "urdf")]
pub mod urdf;

pub use analysis::{analyze_static, StaticOptions, StaticReport};
pub use contact::{Contact, ContactProblem, ContactSet, FrictionModel, Support};
pub use error::{Error, Result};
pub use loads::{GroundReaction, Loads, PointForce};
pub use stability::{potential_stability, Verdict};
