//! Allocation-free re-checks of witnesses and certificates: the same
//! arithmetic and tolerance as `check_witness` / `check_certificate` in
//! `stability::potential`, which allocate per contact (`facet_normals()`,
//! `edges()`, a `Vec` for u); here the model's facets and edges come cached.

use crate::contact::{ContactFrame, ContactProblem, FrictionModel};
use crate::loads::GroundReaction;
use crate::stability::potential::{Certificate, TOLERANCE};
use crate::vec3::{add, cross, dot, norm, sub};

/// A friction model's facet normals and edges, computed once per model.
#[derive(Clone, Debug, Default)]
pub(crate) struct ModelCache {
    pub model: Option<FrictionModel>,
    pub facets: Vec<[f64; 2]>,
    pub edges: Vec<[f64; 2]>,
    pub apothem: f64,
}

impl ModelCache {
    /// Refreshes the cache when the model changed (allocates only then).
    pub fn set(&mut self, model: FrictionModel) {
        if self.model != Some(model) {
            self.model = Some(model);
            self.facets = model.facet_normals();
            self.edges = model.edges();
            self.apothem = model.apothem();
        }
    }

    fn violation(&self, frame: &ContactFrame, local: [f64; 3]) -> f64 {
        let [l1, l2, ln] = local;
        let mut v = -ln;
        if self.facets.is_empty() {
            v = v.max(l1.hypot(l2) - frame.mu * ln);
        } else {
            let c = frame.mu * self.apothem;
            for a in &self.facets {
                v = v.max(a[0] * l1 + a[1] * l2 - c * ln);
            }
        }
        v
    }
}

/// s = max(‖F_R‖, ‖M_O‖/L_O), as `load_scale`, with L_O given.
pub(crate) fn scale(reaction: &GroundReaction, lever: f64) -> f64 {
    norm(reaction.force).max(norm(reaction.moment) / lever)
}

/// `check_witness` without allocation; `l` is `problem.lever()`, passed in
/// because computing it is O(n_c) square roots.
pub(crate) fn witness(
    cache: &ModelCache,
    problem: &ContactProblem,
    l: f64,
    reaction: &GroundReaction,
    forces: &[[f64; 3]],
) -> Result<(), &'static str> {
    let frames = problem.contacts().frames();
    if forces.len() != frames.len() {
        return Err("wrong number of forces");
    }
    if forces.iter().flatten().any(|x| !x.is_finite()) {
        return Err("a force is not finite");
    }
    let fmax = forces.iter().map(|f| norm(*f)).fold(0.0, f64::max);
    let tol = TOLERANCE * scale(reaction, l).max(fmax).max(f64::MIN_POSITIVE);
    let (mut f_sum, mut m_sum) = ([0.0; 3], [0.0; 3]);
    let o = problem.origin();
    for (fr, f) in frames.iter().zip(forces) {
        f_sum = add(f_sum, *f);
        m_sum = add(m_sum, cross(sub(fr.position, o), *f));
        if cache.violation(fr, fr.local(*f)) > tol {
            return Err("a witness force violates the friction model");
        }
    }
    for k in 0..3 {
        let ef = (f_sum[k] - reaction.force[k]).abs();
        let em = (m_sum[k] - reaction.moment[k]).abs() / l;
        if ef > tol || em > tol {
            return Err("the witness forces are not statically equivalent to the load");
        }
    }
    Ok(())
}

/// `check_certificate` without allocation; `l` is `problem.lever()`.
pub(crate) fn certificate(
    cache: &ModelCache,
    problem: &ContactProblem,
    l: f64,
    reaction: &GroundReaction,
    dir: [f64; 6],
) -> Result<Certificate, &'static str> {
    if dir.iter().any(|x| !x.is_finite()) {
        return Err("the certificate is not finite");
    }
    let cf = [dir[0], dir[1], dir[2]];
    let cm = [dir[3], dir[4], dir[5]];
    let size = norm(cf).max(l * norm(cm));
    if size == 0.0 {
        return Err("the certificate is zero");
    }
    let c: [f64; 6] = dir.map(|x| x / size);
    let (cf, cm) = ([c[0], c[1], c[2]], [c[3], c[4], c[5]]);
    let s = scale(reaction, l);
    let value = dot(cf, reaction.force) + dot(cm, reaction.moment);
    if value >= -TOLERANCE * s || s == 0.0 {
        return Err("the load lies within tolerance of the stability boundary");
    }
    let o = problem.origin();
    for fr in problem.contacts().frames() {
        // c·W_i e = e·(c_F + c_M × r) for a world force e at r.
        let v = add(cf, cross(cm, sub(fr.position, o)));
        let u = [dot(fr.t1, v), dot(fr.t2, v), dot(fr.normal, v)];
        let worst = if cache.edges.is_empty() {
            u[2] - fr.mu * u[0].hypot(u[1])
        } else {
            cache
                .edges
                .iter()
                .map(|e| (u[2] + fr.mu * (e[0] * u[0] + e[1] * u[1])) / (1.0 + fr.mu))
                .fold(u[2], f64::min)
        };
        if worst < -TOLERANCE {
            return Err("a contact can supply a wrench on the wrong side of the certificate");
        }
    }
    Ok(Certificate {
        direction: c,
        load_value: value,
    })
}
