//! steadfast: does a modular robot stay put on the ground, and how sure is that?
//!
//! The engine of the thesis "Dynamic stability analysis of modular,
//! self-reconfigurable robotic systems" (METU, 2005), chapters 4–6.
#![deny(missing_docs)]

pub mod error;
pub mod loads;
mod vec3;

pub use error::{Error, Result};
pub use loads::{GroundReaction, Loads, PointForce};
pub mod bench_instance;
pub mod contact;
pub mod fast;
pub mod stability;

pub use contact::{Contact, ContactProblem, ContactSet, FrictionModel};
pub use stability::{potential_stability, Verdict};
