//! The evidence of a potential-stability verdict and its one re-checker
//! (thesis §4.1–4.3, eqs. 4.4–4.7): witness forces for "stable" are checked
//! for statical equivalence (4.4) and admissibility (4.5/4.16–4.20, 4.6), a
//! Farkas certificate for "unstable" against every edge of every friction
//! cone, in plain arithmetic with the scale-invariant tolerances of
//! docs/reliability.md. Every path (the general solver, the fast simplex,
//! the face matrix) goes through these functions; the fast paths pass a
//! [`ModelCache`] so that the check allocates nothing.

use serde::Serialize;

use crate::contact::constraints::friction_excess;
use crate::contact::{ContactFrame, ContactProblem, FrictionModel};
use crate::loads::GroundReaction;
use crate::numerics::vec3::{add, cross, dot, norm, sub};
use crate::stability::unknown::UnknownReason;

/// Relative tolerance of every re-check: residuals of (4.7) may be at most
/// `TOLERANCE` times the load's scale (forces in N, moments about the
/// contacts' centroid divided by the contact radius L), and the friction
/// excess at most `TOLERANCE` times μ·f_n.
pub const TOLERANCE: f64 = 1e-7;

/// The outcome of a potential-stability check.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "verdict", rename_all = "lowercase")]
pub enum Verdict {
    /// Potentially stable: these contact forces (world [F_x, F_y, F_z] per
    /// contact, N) hold the body still.
    Stable {
        /// One force per contact, in the order of the contacts.
        forces: Vec<[f64; 3]>,
    },
    /// Not potentially stable, with the proof.
    Unstable {
        /// A wrench direction that separates the load from everything the
        /// contacts can supply.
        certificate: Certificate,
    },
    /// The solver could not decide; the reason says why.
    Unknown {
        /// What went wrong.
        reason: UnknownReason,
    },
}

impl Verdict {
    /// "stable", "unstable" or "unknown".
    pub fn label(&self) -> &'static str {
        match self {
            Verdict::Stable { .. } => "stable",
            Verdict::Unstable { .. } => "unstable",
            Verdict::Unknown { .. } => "unknown",
        }
    }

    /// True for [`Verdict::Stable`].
    pub fn is_stable(&self) -> bool {
        matches!(self, Verdict::Stable { .. })
    }

    /// True for [`Verdict::Unstable`].
    pub fn is_unstable(&self) -> bool {
        matches!(self, Verdict::Unstable { .. })
    }
}

/// Farkas certificate of infeasibility: a direction c = (c_F, c_M) in wrench
/// space with c·W ≥ 0 for the wrench W (about the contacts' centroid C) of
/// every admissible contact force, yet c·w < 0 for the required ground
/// reaction w = (F_R, M_C). Moments are about C, not O, so that the
/// certificate does not depend on where O lies.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Certificate {
    /// (c_F; c_M) about C, scaled so that max(‖c_F‖, L·‖c_M‖) = 1 with L
    /// the contact radius.
    pub direction: [f64; 6],
    /// c·w (N), negative: how far the load lies beyond the separating plane.
    pub load_value: f64,
}

/// What a general solver returns before its evidence is checked.
#[derive(Clone, Debug, PartialEq)]
pub enum RawOutcome {
    /// Candidate contact forces (world frame, one per contact).
    Feasible(Vec<[f64; 3]>),
    /// Candidate certificate direction (c_F; c_M), moments about C.
    Infeasible([f64; 6]),
    /// The solver failed; the reason says how.
    Failed(UnknownReason),
}

/// Turns a raw solver answer into a verdict after re-checking its evidence.
pub(crate) fn verify(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    raw: RawOutcome,
) -> Verdict {
    match raw {
        RawOutcome::Feasible(mut forces) => match check_witness(problem, reaction, &forces) {
            Ok(()) => Verdict::Stable { forces },
            Err(e) => {
                let polished = polish(
                    problem,
                    problem.lever(),
                    &problem.about_pivot(reaction),
                    &mut forces,
                );
                match check_witness(problem, reaction, &forces) {
                    Ok(()) if polished => Verdict::Stable { forces },
                    _ => Verdict::Unknown {
                        reason: UnknownReason::WitnessRejected(e.to_string()),
                    },
                }
            }
        },
        RawOutcome::Infeasible(dir) => match check_certificate(problem, reaction, dir) {
            Ok(certificate) => Verdict::Unstable { certificate },
            Err(e) => Verdict::Unknown {
                reason: UnknownReason::CertificateRejected(e.to_string()),
            },
        },
        RawOutcome::Failed(reason) => Verdict::Unknown { reason },
    }
}

/// The load's scale s = max(‖F_R‖, ‖M_C‖/L) in newtons, with the moment
/// about the contacts' centroid C and L the contact radius; 0 for no load.
pub fn load_scale(problem: &ContactProblem, reaction: &GroundReaction) -> f64 {
    scale_with_lever(&problem.about_pivot(reaction), problem.lever())
}

/// [`load_scale`] of a reaction already about C, with L known.
pub(crate) fn scale_with_lever(reaction: &GroundReaction, lever: f64) -> f64 {
    norm(reaction.force).max(norm(reaction.moment) / lever)
}

/// Largest violation of one contact's friction model by local force
/// (λ₁, λ₂, λₙ): positive means outside, in newtons.
pub fn friction_violation(model: FrictionModel, frame: &ContactFrame, local: [f64; 3]) -> f64 {
    // facet_normals() is empty for the cone.
    let facets = model.facet_normals();
    (-local[2]).max(friction_excess(&facets, model.apothem(), frame.mu, local))
}

/// Rounding allowance of the friction re-check, per unit ‖f‖: a world force
/// turned into local components carries a few ulps of error.
const ROUNDING: f64 = 8.0 * f64::EPSILON;

/// Whether one contact's local force (λ₁, λ₂, λₙ) is admissible, with
/// `scale` the load's scale in N: λₙ ≥ −[`TOLERANCE`]·scale, and the
/// friction excess a·λₜ − μ·c·λₙ (or ‖λₜ‖ − μλₙ) at most [`TOLERANCE`] of
/// μ·c·max(λₙ, scale), plus the rounding of the frame change. The friction
/// test is relative to μ times the normal force, so it means the same for
/// μ = 1e-9 as for μ = 1. `Err` holds the excess in those units.
pub(crate) fn admissible(
    normals: &[[f64; 2]],
    apothem: f64,
    mu: f64,
    local: [f64; 3],
    scale: f64,
) -> Result<(), (f64, &'static str)> {
    let [l1, l2, ln] = local;
    if -ln > TOLERANCE * scale {
        return Err((-ln / scale, "a negative normal force"));
    }
    let c = mu * apothem;
    let excess = friction_excess(normals, apothem, mu, local);
    let unit = c * ln.max(scale);
    // The last term lets a μ = 0 contact carry round-off tangential force
    // (1e-30 N) without a rejection; it is 1e-21 of the load.
    let allowed = TOLERANCE * unit + ROUNDING * (l1.abs() + l2.abs() + ln.abs() + 1e-6 * scale);
    if excess > allowed {
        let rel = if unit > 0.0 { excess / unit } else { excess };
        return Err((rel, "friction exceeded"));
    }
    Ok(())
}

/// The witness re-check in the normal frame: `rc` is the reaction about
/// C = `problem.pivot()` and `l` = `problem.lever()`. Equilibrium to
/// [`TOLERANCE`] of the load (forces in N, moments about C divided by L),
/// friction per [`admissible`].
pub(crate) fn witness_about_pivot(
    normals: &[[f64; 2]],
    problem: &ContactProblem,
    l: f64,
    rc: &GroundReaction,
    forces: &[[f64; 3]],
) -> Result<(), String> {
    let frames = problem.contacts().frames();
    if forces.len() != frames.len() {
        return Err(format!(
            "{} forces for {} contacts",
            forces.len(),
            frames.len()
        ));
    }
    if forces.iter().flatten().any(|x| !x.is_finite()) {
        return Err("a force is not finite".into());
    }
    let s = scale_with_lever(rc, l);
    if !s.is_finite() {
        return Err("the load is too large to be represented".into());
    }
    // √ is monotone: one root of the largest ‖f‖², the same number.
    let fmax = forces
        .iter()
        .map(|f| dot(*f, *f))
        .fold(0.0, f64::max)
        .sqrt();
    let scale = s.max(fmax).max(f64::MIN_POSITIVE);
    let apothem = problem.model().apothem();
    let c = problem.pivot();
    let (mut f_sum, mut m_sum) = ([0.0; 3], [0.0; 3]);
    // Σ|terms| of each row, rows taken along the first contact's frame
    // (t₁, t₂, n): the residual of a row is judged against the size of what
    // enters it, so the tangential rows of a μ = 1e-9 problem (terms ~ μ·f_n)
    // are held to μ·f_n, not to the load's scale, in any orientation.
    let axes = [frames[0].t1, frames[0].t2, frames[0].normal];
    let (mut f_abs, mut m_abs) = ([0.0; 3], [0.0; 3]);
    let (mut f_round, mut m_round) = (0.0, 0.0);
    for (i, (fr, f)) in frames.iter().zip(forces).enumerate() {
        // A zero force adds nothing to any sum and is admissible under every
        // model; a simplex witness has at most 6 non-zero ones.
        if *f == [0.0; 3] {
            continue;
        }
        let r = sub(fr.position, c);
        let m = cross(r, *f);
        f_sum = add(f_sum, *f);
        m_sum = add(m_sum, m);
        for k in 0..3 {
            f_abs[k] += dot(axes[k], *f).abs();
            m_abs[k] += dot(axes[k], m).abs();
        }
        f_round += norm(*f);
        m_round += norm(r) * norm(*f);
        if let Err((v, what)) = admissible(normals, apothem, fr.mu, fr.local(*f), scale) {
            return Err(format!(
                "contact P{}: {what} under {} ({v:.3e} relative to μ·f_n)",
                i + 1,
                problem.model()
            ));
        }
    }
    let (df, dm) = (sub(f_sum, rc.force), sub(m_sum, rc.moment));
    // What the sums' own rounding may leave, and what M_C carries from
    // M_O = M_C − (O − C) × F_R (see `conversion_noise`).
    let f_round = ROUNDING * (f_round + norm(rc.force));
    let m_round = (ROUNDING * (m_round + norm(rc.moment)) + conversion_noise(problem, rc)) / l;
    for k in 0..3 {
        let ef = dot(axes[k], df).abs();
        let em = dot(axes[k], dm).abs() / l;
        let tf = (TOLERANCE * (f_abs[k] + dot(axes[k], rc.force).abs()) + f_round)
            .min(TOLERANCE * scale);
        let tm = (TOLERANCE * (m_abs[k] + dot(axes[k], rc.moment).abs()) / l + m_round)
            .min(TOLERANCE * scale);
        if ef > tf || em > tm {
            return Err(format!(
                "statical equivalence (4.4) off by {:.3e} N in row {k}",
                ef.max(em)
            ));
        }
    }
    Ok(())
}

/// Witness forces moved onto exact statical equivalence (4.4): a solver's
/// forces leave a residual of its own tolerance in each row (clarabel's is
/// absolute, about 1e-9 of the load), which the per-row re-check rightly
/// refuses where a row is small (a 1e-8 N push on a 5 N box). The residual
/// is spread over the loaded contacts in proportion to their normal force,
/// as the least-squares correction δ_i = ω_i W_iᵀ y with
/// (Σ ω_i W_i W_iᵀ) y = residual (moments about C per unit L; contacts
/// with μ = 0 are corrected along their normal only). Twice, for the
/// rounding of the first pass. The result is an ordinary witness: it is
/// re-checked like any other, so polishing can turn no load stable that
/// the forces do not hold; and it is kept only when every contact is within
/// its own friction limit (to [`TOLERANCE`] of μ·its own f_n, not of the
/// load's scale), so a polished witness is never a borderline one. Returns
/// whether the forces were polished (else they are unchanged). `rc` is
/// about C = `problem.pivot()`.
pub(crate) fn polish(
    problem: &ContactProblem,
    l: f64,
    rc: &GroundReaction,
    forces: &mut [[f64; 3]],
) -> bool {
    let before = forces.to_vec();
    polish_in_place(problem, l, rc, forces);
    let geometry = problem.friction_geometry();
    let frames = problem.contacts().frames();
    let strict = frames.iter().zip(forces.iter()).all(|(fr, f)| {
        let local = fr.local(*f);
        let excess = friction_excess(&geometry.facets, geometry.apothem, fr.mu, local);
        let own = TOLERANCE * fr.mu * geometry.apothem * local[2].max(0.0);
        local[2] >= 0.0 && excess <= own + ROUNDING * norm(*f)
    });
    if !strict {
        forces.copy_from_slice(&before);
    }
    strict
}

fn polish_in_place(problem: &ContactProblem, l: f64, rc: &GroundReaction, forces: &mut [[f64; 3]]) {
    let frames = problem.contacts().frames();
    let c = problem.pivot();
    let total: f64 = frames
        .iter()
        .zip(forces.iter())
        .map(|(fr, f)| dot(fr.normal, *f).max(0.0))
        .sum();
    if !(total > 0.0 && total.is_finite()) || forces.len() != frames.len() {
        return;
    }
    // The columns a contact may be corrected along (the world axes, or its
    // normal alone when it has no friction) as wrench columns about C per
    // unit L, and the contact's weight ω_i.
    let columns = |fr: &ContactFrame, f: [f64; 3]| {
        let w = dot(fr.normal, f).max(0.0) / total;
        let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let (dirs, n) = if fr.mu > 0.0 {
            (axes, 3)
        } else {
            ([fr.normal, [0.0; 3], [0.0; 3]], 1)
        };
        let r = sub(fr.position, c).map(|x| x / l);
        let cols = dirs.map(|e| {
            let m = cross(r, e);
            (e, [e[0], e[1], e[2], m[0], m[1], m[2]])
        });
        (w, cols, n)
    };
    for _ in 0..2 {
        let (mut f_sum, mut m_sum) = ([0.0; 3], [0.0; 3]);
        for (fr, f) in frames.iter().zip(forces.iter()) {
            f_sum = add(f_sum, *f);
            m_sum = add(m_sum, cross(sub(fr.position, c), *f));
        }
        let (df, dm) = (sub(rc.force, f_sum), sub(rc.moment, m_sum));
        let b = [df[0], df[1], df[2], dm[0] / l, dm[1] / l, dm[2] / l];
        if b.iter().all(|&v| v == 0.0) {
            return;
        }
        let mut a = [[0.0; 6]; 6];
        for (fr, f) in frames.iter().zip(forces.iter()) {
            let (w, cols, n) = columns(fr, *f);
            for (_, col) in cols.iter().take(if w > 0.0 { n } else { 0 }) {
                for (i, row) in a.iter_mut().enumerate() {
                    for (j, v) in row.iter_mut().enumerate() {
                        *v += w * col[i] * col[j];
                    }
                }
            }
        }
        let Some(y) = crate::numerics::solve::solve6_semidefinite(a, b) else {
            return;
        };
        for (fr, f) in frames.iter().zip(forces.iter_mut()) {
            let (w, cols, n) = columns(fr, *f);
            for (e, col) in cols.iter().take(if w > 0.0 { n } else { 0 }) {
                let step = w * col.iter().zip(&y).map(|(p, q)| p * q).sum::<f64>();
                *f = add(*f, e.map(|x| x * step));
            }
        }
    }
}

/// The rounding M_C inherits from the user's frame, N·m: M_C is computed
/// from M_O (and M_O from lever arms about O) with an error of a few ulps of
/// ‖O − C‖·‖F_R‖. Negligible against a contact radius of centimetres, it is
/// what decides a support with no radius (one point) or a moment about a
/// line of contacts: there a moment within this noise of zero is neither
/// proven held nor proven unbalanced (on the boundary).
fn conversion_noise(problem: &ContactProblem, rc: &GroundReaction) -> f64 {
    16.0 * f64::EPSILON * norm(sub(problem.origin(), problem.pivot())) * norm(rc.force)
}

/// Re-checks witness forces: (4.7) holds to [`TOLERANCE`] of the load
/// (moments about the contacts' centroid divided by the contact radius, so
/// the test does not depend on where O or the scene lies), and every force
/// is admissible, its friction to [`TOLERANCE`] of μ·f_n (f_n at least the
/// load's scale).
pub fn check_witness(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    forces: &[[f64; 3]],
) -> Result<(), String> {
    let normals = problem.model().facet_normals();
    witness_about_pivot(
        &normals,
        problem,
        problem.lever(),
        &problem.about_pivot(reaction),
        forces,
    )
}

/// Re-checks a Farkas certificate (direction about the contacts' centroid
/// C): c·W_i(e) ≥ 0 on every edge e of every contact's friction cone (for
/// the exact cone: the dual-cone inequality u_n ≥ μ‖u_t‖), and c·w < 0 by
/// more than the tolerance.
pub fn check_certificate(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    dir: [f64; 6],
) -> Result<Certificate, String> {
    let model = problem.model();
    certificate_about_pivot(
        &model.edges(),
        problem,
        problem.lever(),
        &problem.about_pivot(reaction),
        dir,
    )
    .map_err(String::from)
}

/// [`check_certificate`] with the reaction `rc` already about C and the
/// model's edges given (empty for the cone).
pub(crate) fn certificate_about_pivot(
    edges: &[[f64; 2]],
    problem: &ContactProblem,
    l: f64,
    rc: &GroundReaction,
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
    let s = scale_with_lever(rc, l);
    if !s.is_finite() {
        return Err("the load is too large to be represented");
    }
    let value = dot(cf, rc.force) + dot(cm, rc.moment);
    if s == 0.0 || value >= 0.0 {
        return Err("c·w is not negative");
    }
    let p = problem.pivot();
    let frames = problem.contacts().frames();
    let n0 = frames[0].normal;
    let common_normal = frames.iter().all(|f| f.normal == n0);
    let (mut short, mut mu_max) = (0.0f64, 0.0f64);
    for fr in frames {
        // c·W_i e = e·(c_F + c_M × r) for a world force e at r.
        let v = add(cf, cross(cm, sub(fr.position, p)));
        let u = [dot(fr.t1, v), dot(fr.t2, v), dot(fr.normal, v)];
        let worst = if edges.is_empty() {
            u[2] - fr.mu * u[0].hypot(u[1])
        } else {
            edges
                .iter()
                .map(|e| (u[2] + fr.mu * (e[0] * u[0] + e[1] * u[1])) / (1.0 + fr.mu))
                .fold(u[2], f64::min)
        };
        if worst < -TOLERANCE {
            return Err("a contact can supply a wrench on the wrong side of the certificate");
        }
        short = short.max(-worst);
        mu_max = mu_max.max(fr.mu);
    }
    // How negative c·w must be. Every admissible force is f_n times a
    // generator on which c·W ≥ −short·(1 + μ), so c·w ≥ −short·(1+μ)·Σf_n
    // for any balancing forces. With one common normal Σf_n = n·F_R, and the
    // certificate is exact once c·w is below that bound (plus its own
    // rounding): no tolerance in units of the load, so a μ = 1e-9 load just
    // beyond the boundary is still certified. Otherwise Σf_n is not bounded
    // and c·w must clear TOLERANCE·s.
    let rounding = 16.0 * f64::EPSILON * s;
    let needed = conversion_noise(problem, rc) / l
        + if common_normal {
            short * (1.0 + mu_max) * dot(n0, rc.force).max(0.0) + rounding
        } else {
            TOLERANCE * s
        };
    if value >= -needed {
        return Err(
            "c·w is not clearly negative: the load lies within tolerance of the stability boundary",
        );
    }
    Ok(Certificate {
        direction: c,
        load_value: value,
    })
}

/// A friction model's facet normals and edges, computed once per model, so
/// that the fast paths re-check without allocating.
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
}

/// [`check_witness`] with the model cached; `rc` is the reaction about
/// C = `problem.pivot()` and `l` is `problem.lever()`.
pub(crate) fn witness(
    cache: &ModelCache,
    problem: &ContactProblem,
    l: f64,
    rc: &GroundReaction,
    forces: &[[f64; 3]],
) -> Result<(), &'static str> {
    witness_about_pivot(&cache.facets, problem, l, rc, forces)
        .map_err(|_| "the witness forces failed the re-check")
}

/// [`check_certificate`] with the model cached; `rc` is about C, `l` is
/// `problem.lever()`.
pub(crate) fn certificate(
    cache: &ModelCache,
    problem: &ContactProblem,
    l: f64,
    rc: &GroundReaction,
    dir: [f64; 6],
) -> Result<Certificate, &'static str> {
    certificate_about_pivot(&cache.edges, problem, l, rc, dir)
}
