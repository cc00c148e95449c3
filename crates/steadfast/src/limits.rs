//! Limits on every input that scales work or memory. Each is checked where
//! the input is validated, before anything of that size is allocated, and
//! an input beyond it is an [`Error`](crate::Error) naming the field and the
//! limit. The limits are generous: the thesis' own inputs (chapters 4–6)
//! are orders of magnitude below each of them.

/// The most faces N of a `pyramid:N` or `outer:N` friction model. At N = 256
/// the inscribed pyramid already holds 99.99 % of the cone's volume (η_ℓ of
/// Fig. 4.6), and the LP has 256 columns per contact.
pub const MAX_FACES: usize = 256;

/// The most contacts n_c of one contact set. Potential stability, the
/// margin, μ_min and guaranteed stability keep O(n_c·k) memory (k the
/// friction model's generators per contact); on the ground, contacts inside
/// the hull of a uniform set cost only their share of O(n_c) passes (see
/// `steadfast bench --suite large` for 10 000).
pub const MAX_CONTACTS: usize = 100_000;

/// The most intervals N_d of a motion's time grid (§5.5), given as `n_d` or
/// implied by t_f / h. Every instant keeps its record (about 1 kB).
pub const MAX_INTERVALS: usize = 1_000_000;

/// The most Monte Carlo samples of percentage stability (§4.3).
pub const MAX_SAMPLES: u64 = 100_000_000;

/// The most samples (t_j, q_j) of one sampled joint trajectory.
pub const MAX_TRAJECTORY_SAMPLES: usize = 1_000_000;

/// The most active body systems (moving joints) of a motion chain (§5.2).
pub const MAX_ACTIVE_BODY_SYSTEMS: usize = 1_000;

/// The most rigid bodies of one body system (§5.1).
pub const MAX_BODIES: usize = 10_000;

/// The most external forces plus free moments of a static scenario's loads
/// (eq. 4.1).
pub const MAX_LOAD_TERMS: usize = 100_000;

/// The most joint angles of one motion analysis: moving joints × grid
/// instants (§5.5). Every instant keeps and writes one angle per moving
/// joint (8 bytes in memory, about 25 bytes of JSON), so this bounds the
/// analysis' memory (160 MB of angles) and its per-instant output. It
/// admits 10⁶ instants of 19 joints, or 10⁴ of 1 000.
pub const MAX_JOINT_INSTANTS: usize = 20_000_000;

/// The most Newton–Euler link evaluations of one motion analysis: bodies
/// evaluated per instant (the I-Cubes' body systems, a URDF robot's links)
/// × grid instants (§5.2, §5.5): the work of the ground loads. It admits
/// 10⁶ instants of 100 links, or 10⁴ instants of 10 000.
pub const MAX_BODY_INSTANTS: usize = 100_000_000;

/// Checks a motion's size as products: `joints` moving joints and `bodies`
/// evaluated bodies over `instants` grid instants, against
/// [`MAX_JOINT_INSTANTS`] and [`MAX_BODY_INSTANTS`]. `grid_field` names
/// where the instants come from (`discretisation.n_d`, `discretisation.h`);
/// the error names it with the other factor. Cheap: call it before the
/// analysis allocates anything per instant.
pub fn check_motion_size(
    grid_field: &str,
    instants: usize,
    joints: usize,
    bodies: usize,
) -> crate::error::Result<()> {
    let over = |what: &str, n: usize, limit: usize| {
        let product = (instants as u128) * (n as u128);
        (product > limit as u128).then(|| {
            crate::error::Error::invalid(
                format!("{grid_field} × {what}"),
                format!(
                    "{instants} instants × {n} {what} = {product} exceeds the limit {limit} \
                     (steadfast::limits): use fewer instants (a larger h or a smaller n_d) \
                     or fewer {what}"
                ),
            )
        })
    };
    match over("joints", joints, MAX_JOINT_INSTANTS)
        .or_else(|| over("bodies", bodies, MAX_BODY_INSTANTS))
    {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
