//! A contact's friction model written as constraints: the rows of (4.6) and
//! (4.5)/(4.16–4.20) for the conic builder, the one formula of their
//! violation used by every re-check, and the 6×3 wrench block W_i of (4.4)
//! that maps a contact's local force to its wrench.

use crate::contact::{ContactFrame, FrictionModel};
use crate::numerics::conic::Conic;
use crate::numerics::vec3::{cross, sub};

impl Conic {
    /// Friction constraints of one contact whose local force (λ₁, λ₂, λₙ)
    /// sits at variables v, v+1, v+2, with friction coefficient `mu`.
    pub(crate) fn push_friction(&mut self, model: FrictionModel, mu: f64, v: usize) {
        self.push_friction_slack(model, mu, v, None);
    }

    /// Friction constraints of one contact whose normal force is fixed:
    /// its tangential force (λ₁, λ₂) sits at variables v, v+1 and `cap` is
    /// μ·λₙ (> 0; a contact with none carries no friction and gets no
    /// variables, since a cone's apex stalls interior-point methods).
    pub(crate) fn push_tangential_friction(&mut self, model: FrictionModel, cap: f64, v: usize) {
        match model {
            // (μλₙ, λ₁, λ₂) in the second-order cone.
            FrictionModel::Cone => self.soc.push([
                (Vec::new(), cap),
                (vec![(v, -1.0)], 0.0),
                (vec![(v + 1, -1.0)], 0.0),
            ]),
            _ => {
                let c = cap * model.apothem();
                for a in model.facet_normals() {
                    // a·λₜ ≤ μ·c·λₙ
                    self.nonneg.push((vec![(v, a[0]), (v + 1, a[1])], c));
                }
            }
        }
    }

    /// As [`Conic::push_friction`], each constraint tightened by the slack
    /// variable `t` (when given): λₙ ≥ t, a·λₜ ≤ μcλₙ − t, ‖λₜ‖ ≤ μλₙ − t.
    pub(crate) fn push_friction_slack(
        &mut self,
        model: FrictionModel,
        mu: f64,
        v: usize,
        t: Option<usize>,
    ) {
        let with_t = |mut a: Vec<(usize, f64)>| {
            if let Some(t) = t {
                a.push((t, 1.0));
            }
            a
        };
        // λₙ ≥ 0, eq. (4.6).
        self.nonneg.push((with_t(vec![(v + 2, -1.0)]), 0.0));
        match model {
            FrictionModel::Cone => self.soc.push([
                (with_t(vec![(v + 2, -mu)]), 0.0),
                (vec![(v, -1.0)], 0.0),
                (vec![(v + 1, -1.0)], 0.0),
            ]),
            _ => {
                let c = mu * model.apothem();
                for a in model.facet_normals() {
                    // a·λₜ ≤ μ·c·λₙ
                    self.nonneg
                        .push((with_t(vec![(v, a[0]), (v + 1, a[1]), (v + 2, -c)]), 0.0));
                }
            }
        }
    }
}

/// The 6×3 block W_i mapping a contact's local force (λ₁, λ₂, λₙ) to its
/// wrench (force; moment about `o`), scaled: moment rows divided by `l`.
pub(crate) fn wrench_block(f: &ContactFrame, o: [f64; 3], l: f64) -> [[f64; 3]; 6] {
    let r = sub(f.position, o);
    let cols = [f.t1, f.t2, f.normal];
    let mut w = [[0.0; 3]; 6];
    for (j, c) in cols.iter().enumerate() {
        let m = cross(r, *c);
        for k in 0..3 {
            w[k][j] = c[k];
            w[3 + k][j] = m[k] / l;
        }
    }
    w
}

/// The friction excess of a local force (λ₁, λ₂, λₙ), eq. (4.5)/(4.16–4.20):
/// max over the pyramid's facet normals a of a·λₜ − μ·c·λₙ (c the apothem),
/// or ‖λₜ‖ − μλₙ for the exact cone (`facets` empty). Positive means outside;
/// in the units of λ. The one formula behind every friction re-check.
pub(crate) fn friction_excess(facets: &[[f64; 2]], apothem: f64, mu: f64, local: [f64; 3]) -> f64 {
    let [l1, l2, ln] = local;
    if facets.is_empty() {
        return l1.hypot(l2) - mu * ln;
    }
    let c = mu * apothem;
    facets.iter().fold(f64::NEG_INFINITY, |v, a| {
        v.max(a[0] * l1 + a[1] * l2 - c * ln)
    })
}
