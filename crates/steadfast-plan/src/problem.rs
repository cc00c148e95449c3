//! The planning problem file (TOML or JSON; the CLI parses, the library
//! validates): start configuration, goal, terrain, μ, move durations,
//! objective and search limits. Every error names its field.

use serde::{Deserialize, Serialize};
use steadfast::contact::FrictionModel;
use steadfast::error::{Error, Result};

use crate::certify::MoveSettings;
use crate::constraints::{check_lattice, connected};
use crate::lattice::{Configuration, Terrain, UP};

/// Most cubes or links a problem may have (checked before any search
/// storage is allocated).
pub const MAX_MODULES: usize = 24;
/// Hard cap on `limits.max_nodes`.
pub const MAX_NODES_CAP: usize = 10_000_000;
/// Hard cap on `limits.max_open`.
pub const MAX_OPEN_CAP: usize = 20_000_000;

/// What the plan must reach.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Goal {
    /// The start configuration moved by `cells`·d along x and `rise`·d up
    /// (same shape, modules relabelled freely: they are identical).
    Translate {
        /// k, in cells (units of d).
        cells: i32,
        /// Cells up (default 0): onto a step, for instance.
        #[serde(default)]
        rise: i32,
    },
    /// Exactly this configuration (up to relabelling).
    Target {
        /// The target.
        configuration: Configuration,
    },
    /// Every cube's bottom face at height ≥ `height`·d (over a step); off
    /// the lattice, the bottoms of `cubes` of them (default all) on the
    /// step top.
    Height {
        /// h, in cells (units of d).
        height: i32,
        /// How many cubes must get there (`off_lattice` only; default all).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        cubes: Option<usize>,
    },
}

/// What the search minimises.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// Fewest 90° rotations (attach and detach are free).
    #[default]
    Rotations,
    /// Fewest moves (a rotation of any angle, an attach, a detach: one each).
    Moves,
    /// Least time: each rotation takes T·|turns| with T from `durations`
    /// (attach and detach take no time).
    Time,
}

/// Search limits, each checked before the storage it bounds grows.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Most configurations expanded.
    #[serde(default = "default_nodes")]
    pub max_nodes: usize,
    /// Most entries in the open list.
    #[serde(default = "default_open")]
    pub max_open: usize,
    /// Most wall-clock seconds.
    #[serde(default = "default_seconds")]
    pub max_seconds: f64,
}

fn default_nodes() -> usize {
    200_000
}
fn default_open() -> usize {
    2_000_000
}
fn default_seconds() -> f64 {
    60.0
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_nodes: default_nodes(),
            max_open: default_open(),
            max_seconds: default_seconds(),
        }
    }
}

fn default_steps() -> usize {
    8
}
fn default_turns() -> i32 {
    1
}

/// A planning problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct PlanProblem {
    /// Short title.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The start configuration.
    pub start: Configuration,
    /// The goal.
    pub goal: Goal,
    /// Ground and step.
    #[serde(default)]
    pub terrain: Terrain,
    /// μ at every contact.
    pub mu: f64,
    /// Friction model (default `pyramid:4`).
    #[serde(default)]
    pub friction: FrictionModel,
    /// T, s per 90°, for the objectives `rotations` and `moves`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    /// The T values (s per 90°) a move may use, for the objective `time`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub durations: Option<Vec<f64>>,
    /// What to minimise (default `rotations`).
    #[serde(default)]
    pub objective: Objective,
    /// N_d per 90° of each move's §5.5 grid (default 8).
    #[serde(default = "default_steps")]
    pub steps_per_turn: usize,
    /// Largest |turns| of one rotation move, 1 or 2 (default 1).
    #[serde(default = "default_turns")]
    pub max_turns: i32,
    /// Search limits.
    #[serde(default)]
    pub limits: Limits,
    /// Whether to bisect the plan's μ and T margins (default true).
    #[serde(default = "yes")]
    pub margins: bool,
    /// Simultaneous moves, each certified as one motion (default false;
    /// the result's `schedule`): with the objective `time` the search
    /// expands pairs of rotations turning together ([`crate::timed`]);
    /// otherwise runs of the plan's rotations are merged.
    #[serde(default)]
    pub simultaneous: bool,
    /// Whether every cube must end with the face up that was up at the
    /// start (default false): the hand sequence of §3.4, Fig. 3.11 (f),
    /// "the cubes keep the same faces up". The planner then tracks each
    /// cube's start top face (`Configuration::tops`).
    #[serde(default)]
    pub same_faces_up: bool,
    /// Whether to end the plan with a compensated tilt, a partial turn
    /// that leaves the lattice (default false): the nearest that sets the
    /// far side's lowest cubes down on another support level, certified
    /// collision-free and executable (the result's `tilt`; src/tilt.rs).
    #[serde(default)]
    pub finish_with_tilt: bool,
    /// Whether to plan off the lattice (default false): lattice turns,
    /// compensated tilts and swings by multiples of 30°, attach and detach,
    /// on world poses, for a height goal onto the step (the result's
    /// `off_lattice`; src/pose_search.rs).
    #[serde(default)]
    pub off_lattice: bool,
}

fn yes() -> bool {
    true
}

impl PlanProblem {
    /// The durations the search may use, ascending, checked.
    pub fn duration_set(&self) -> Result<Vec<f64>> {
        let list = match (self.objective, self.duration, &self.durations) {
            (Objective::Time, _, Some(list)) => list.clone(),
            (Objective::Time, Some(t), None) => vec![t],
            (Objective::Time, None, None) => {
                return Err(Error::invalid(
                    "durations",
                    "the objective `time` needs a list of durations (s per 90°)",
                ))
            }
            (_, Some(t), None) => vec![t],
            (_, None, _) => {
                return Err(Error::invalid(
                    "duration",
                    "missing: T, the duration of a 90° rotation, s",
                ))
            }
            (_, Some(_), Some(_)) => {
                return Err(Error::invalid(
                    "durations",
                    "only for the objective `time`; give `duration` alone",
                ))
            }
        };
        if list.is_empty() || list.len() > 16 {
            return Err(Error::invalid("durations", "give 1 to 16 values"));
        }
        let mut out = Vec::with_capacity(list.len());
        for (i, t) in list.iter().enumerate() {
            let f = if self.durations.is_some() {
                format!("durations[{i}]")
            } else {
                "duration".into()
            };
            if finite(&f, *t)? <= 0.0 {
                return Err(Error::invalid(f, "must be positive"));
            }
            out.push(*t);
        }
        out.sort_by(f64::total_cmp);
        out.dedup();
        Ok(out)
    }

    /// The physical move settings, checked.
    pub fn settings(&self) -> Result<MoveSettings> {
        if finite("mu", self.mu)? < 0.0 {
            return Err(Error::invalid("mu", "must be non-negative"));
        }
        if self.steps_per_turn == 0 || self.steps_per_turn > 1000 {
            return Err(Error::invalid("steps_per_turn", "must be 1 to 1000"));
        }
        Ok(MoveSettings {
            mu: self.mu,
            friction: self.friction,
            steps_per_turn: self.steps_per_turn,
        })
    }

    /// The problem the searches solve: with `same_faces_up`, every start
    /// cube's top face tracked (`tops` all up) and a target's as well, so a
    /// translated start and a target are goals only with every face up.
    pub fn tracked(&self) -> PlanProblem {
        let mut p = self.clone();
        if p.same_faces_up {
            p.start.tops = vec![UP; p.start.cubes.len()];
            if let Goal::Target { configuration } = &mut p.goal {
                configuration.tops = vec![UP; configuration.cubes.len()];
            }
        }
        p
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        let s = &self.start;
        let target = match &self.goal {
            Goal::Target { configuration } => Some(configuration),
            _ => None,
        };
        for (field, c) in [("start.tops", Some(s)), ("goal.configuration.tops", target)] {
            if c.is_some_and(|c| !c.tops.is_empty()) {
                return Err(Error::invalid(
                    field,
                    "set by the planner, not by the problem: `same_faces_up = true` tracks every cube's start top face",
                ));
            }
        }
        if s.cubes.len() > MAX_MODULES || s.links.len() > MAX_MODULES {
            return Err(Error::invalid(
                "start",
                format!("at most {MAX_MODULES} cubes and {MAX_MODULES} links"),
            ));
        }
        if s.cubes.is_empty() {
            return Err(Error::invalid("start.cubes", "needs at least one cube"));
        }
        for (i, c) in s.cubes.iter().enumerate() {
            if c.iter().any(|v| v.abs() > 1000) {
                return Err(Error::invalid(
                    format!("start.cubes[{i}]"),
                    "cells must lie within ±1000",
                ));
            }
        }
        for (l, k) in s.links.iter().enumerate() {
            if k.points().iter().flatten().any(|v| v.abs() > 1000) {
                return Err(Error::invalid(
                    format!("start.links[{l}]"),
                    "joint cells must lie within ±1000",
                ));
            }
        }
        self.terrain.validate("terrain")?;
        if self.off_lattice {
            for (field, on) in [
                ("simultaneous", self.simultaneous),
                ("same_faces_up", self.same_faces_up),
                ("finish_with_tilt", self.finish_with_tilt),
                ("objective", self.objective == Objective::Time),
            ] {
                if on {
                    return Err(Error::invalid(
                        field,
                        "not with off_lattice: the off-lattice search counts motions, one at a time",
                    ));
                }
            }
        }
        check_lattice(s, &self.terrain, "start")?;
        if !connected(s) {
            return Err(Error::invalid(
                "start",
                "the modules do not form one connected assembly",
            ));
        }
        if !s.cubes.iter().any(|&c| self.terrain.supports(c)) {
            return Err(Error::invalid(
                "start.cubes",
                "no cube rests on the ground or the step",
            ));
        }
        match &self.goal {
            Goal::Target { configuration: t } => {
                if t.cubes.len() != s.cubes.len() || t.links.len() != s.links.len() {
                    return Err(Error::invalid(
                        "goal.configuration",
                        "must have as many cubes and links as the start",
                    ));
                }
                check_lattice(t, &self.terrain, "goal.configuration")?;
            }
            Goal::Translate { cells, rise } => {
                if cells.abs() > 1000 {
                    return Err(Error::invalid("goal.cells", "must lie within ±1000"));
                }
                if rise.abs() > 1000 {
                    return Err(Error::invalid("goal.rise", "must lie within ±1000"));
                }
                let t = s.translated(*cells, *rise);
                check_lattice(&t, &self.terrain, "goal (the start translated)")?;
                if !t.cubes.iter().any(|&c| self.terrain.supports(c)) {
                    return Err(Error::invalid(
                        "goal",
                        "no cube of the translated start rests on the ground or the step",
                    ));
                }
            }
            Goal::Height { height, cubes } => {
                if cubes.is_some() && !self.off_lattice {
                    return Err(Error::invalid(
                        "goal.cubes",
                        "only with off_lattice = true (the lattice searches bring every cube up)",
                    ));
                }
                if cubes.is_some_and(|k| k == 0 || k > s.cubes.len()) {
                    return Err(Error::invalid(
                        "goal.cubes",
                        "must be from 1 to the number of cubes",
                    ));
                }
                if !(0..=1000).contains(height) {
                    return Err(Error::invalid("goal.height", "must be 0 to 1000 cells"));
                }
            }
        }
        if !(1..=2).contains(&self.max_turns) {
            return Err(Error::invalid("max_turns", "must be 1 or 2"));
        }
        let l = &self.limits;
        if l.max_nodes == 0 || l.max_nodes > MAX_NODES_CAP {
            return Err(Error::invalid(
                "limits.max_nodes",
                format!("must be 1 to {MAX_NODES_CAP}"),
            ));
        }
        if l.max_open == 0 || l.max_open > MAX_OPEN_CAP {
            return Err(Error::invalid(
                "limits.max_open",
                format!("must be 1 to {MAX_OPEN_CAP}"),
            ));
        }
        if finite("limits.max_seconds", l.max_seconds)? <= 0.0 {
            return Err(Error::invalid("limits.max_seconds", "must be positive"));
        }
        self.settings()?;
        self.duration_set()?;
        Ok(())
    }
}

/// Rejects NaN and infinities in a scalar, naming the field.
fn finite(field: &str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(
            field,
            format!("must be a finite number, got {x}"),
        ))
    }
}
