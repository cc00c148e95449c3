//! Reconfiguration planning for I-Cubes with every step certified stable
//! (the thesis' future work, ch. 7: "optimal motion planning of I-Cubes").
//! A lattice model of configurations ([`lattice`], §§3.1–3.4, §5.1), the
//! moves the hardware can make ([`moves`], Figs. 3.2a–c), collision and
//! connectivity ([`constraints`]), each rotation checked as a motion by the
//! analysis of Fig. 6.1 ([`mod@certify`]), a lattice parity invariant that
//! rules goals out before any search ([`parity`]), and the searches:
//! bidirectional A* for one goal configuration ([`bidirectional`]), a guided
//! pass then A* for height goals ([`forward`]), shared parts in
//! [`mod@search`]. Design notes: docs/planning.md.

pub mod bidirectional;
pub mod certify;
pub mod constraints;
pub mod forward;
pub mod lattice;
pub mod margins;
pub mod moves;
pub mod parity;
pub mod problem;
pub mod search;

pub use certify::{certify, motion_scenario, scenario_parts, MoveSettings, StabilitySummary};
pub use constraints::Joint;
pub use lattice::{Cell, Configuration, Link, Step, Terrain};
pub use margins::{margins, Margins};
pub use moves::{apply, successors, Move, Rotation};
pub use problem::{Goal, Limits, Objective, PlanProblem};
pub use search::{plan, Outcome, PlanResult, PlannedMove, SearchStats};
