//! PS by Monte Carlo (§4.3): uniform samples of V_N by exact rejection from
//! a bounding box, or by coordinate hit-and-run where rejection accepts too
//! little; 95 % intervals by Wilson's score or by batch means.

use super::options::Sampling;
use super::outcome::{Percentage, PercentageDetail, Progress, SamplerKind, Samples};
use super::wilson::{batch_means, wilson};
use crate::error::{Error, Result};
use crate::ground::membership::{Decider, MAX_TABLE_ENTRIES};
use crate::ground::sampling::{run_lanes, HitAndRun, Rng, Sampler};
use crate::ground::GroundProblem;
use crate::stability::unknown::UnknownReason;

/// From this many contacts on, Monte Carlo sets up in O(n_c) (see
/// [`Sampler::new_large`]) instead of streaming V_N's O(n_c³) vertices.
pub(crate) const LARGE_CONTACTS: usize = 100;

/// Where the many-contact path starts: the default, or lowered by tests to
/// compare both paths on the same instances.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tuning {
    /// n_c from which the O(n_c) set-up is used.
    pub large_contacts: usize,
    /// Entries of S's facet table above which membership goes to the LP.
    pub max_table_entries: usize,
}

impl Default for Tuning {
    fn default() -> Self {
        Self {
            large_contacts: LARGE_CONTACTS,
            max_table_entries: MAX_TABLE_ENTRIES,
        }
    }
}

/// How often (in samples) the progress callback is told.
const PROGRESS_EVERY: u64 = 4096;

/// A Monte Carlo request: how many samples, from which seed, by which
/// sampler.
#[derive(Clone, Copy, Debug)]
pub(super) struct Request {
    pub samples: u64,
    pub seed: u64,
    pub sampling: Sampling,
    pub tuning: Tuning,
}

/// What both samplers share: the problem, V_N's sampler, S's membership test
/// and the request.
struct Run<'a> {
    g: &'a GroundProblem,
    sampler: &'a Sampler,
    member: &'a Decider,
    samples: u64,
    seed: u64,
    /// Moves between samples per independent force: 5, or 1 on the
    /// many-contact path (one sweep on average; batch means absorb the
    /// stronger correlation).
    thin_per_dim: u64,
}

/// PS by uniform samples of V_N. Errors name `method.samples` (none, too
/// many, or rejection out of draws) and `contacts` (V_N unbounded).
pub(super) fn monte_carlo(
    g: &GroundProblem,
    request: Request,
    base: Percentage,
    progress: &mut dyn FnMut(Progress),
) -> Result<Percentage> {
    let Request {
        samples,
        seed,
        sampling,
        tuning,
    } = request;
    if samples == 0 {
        return Err(Error::invalid("method.samples", "must be at least 1"));
    }
    if samples > crate::limits::MAX_SAMPLES {
        return Err(Error::invalid(
            "method.samples",
            format!(
                "at most {} samples are supported, got {samples}",
                crate::limits::MAX_SAMPLES
            ),
        ));
    }
    let large = g.len() >= tuning.large_contacts;
    let sampler = if large {
        Sampler::new_large(g)
    } else {
        Sampler::new(g)
    };
    let Some(sampler) = sampler else {
        return Ok(unknown(
            base,
            if large {
                UnknownReason::NoPositiveTriangle
            } else {
                UnknownReason::NoSamplingChart
            },
        ));
    };
    let member = Decider::new(g, base.model, tuning.max_table_entries);
    let mut fz = vec![0.0; g.len()];
    // With `Auto`, a pilot on its own stream decides the sampler: rejection
    // when it keeps at least one draw in a thousand.
    let pilot_rejects = |fz: &mut [f64]| {
        const PILOT: u64 = 20_000;
        let mut pilot = Rng::new(seed ^ 0x0005_EED0_F5A3_B1E5);
        let (mut tried, mut kept) = (0u64, 0u64);
        while let Some(d) = sampler.sample(&mut pilot, fz, PILOT - tried) {
            tried += d;
            kept += 1;
            if tried >= PILOT {
                break;
            }
        }
        kept * 1000 < PILOT
    };
    let chain = match sampling {
        // The many-contact box (0 ≤ F_zj ≤ b₁) accepts next to nothing.
        Sampling::Auto if large => true,
        Sampling::Auto => pilot_rejects(&mut fz),
        Sampling::Rejection => false,
        Sampling::HitAndRun => true,
    };
    let run = Run {
        g,
        sampler: &sampler,
        member: &member,
        samples,
        seed,
        thin_per_dim: if large { 1 } else { 5 },
    };
    if chain {
        return Ok(hit_and_run(&run, base, progress));
    }
    let mut rng = Rng::new(seed);
    let budget = samples.saturating_mul(1_000).max(10_000_000);
    let (mut draws, mut stable, mut undecided) = (0u64, 0u64, 0u64);
    for n in 0..samples {
        if n % PROGRESS_EVERY == 0 {
            progress(Progress {
                done: n,
                total: samples,
            });
        }
        let Some(d) = sampler.sample(&mut rng, &mut fz, budget.saturating_sub(draws)) else {
            return Ok(unknown(
                base,
                UnknownReason::RejectionBudget { draws: budget },
            ));
        };
        draws += d;
        match member.decide(g, &fz) {
            Some(true) => stable += 1,
            Some(false) => {}
            None => undecided += 1,
        }
    }
    progress(Progress {
        done: samples,
        total: samples,
    });
    let interval = [
        wilson(stable, samples)[0],
        wilson(stable + undecided, samples)[1],
    ];
    Ok(finish(
        base,
        interval,
        Samples {
            samples,
            stable,
            draws,
            sampler: SamplerKind::Rejection,
            seed,
            chains: 1,
            independent: sampler.independent().to_vec(),
            undecided,
        },
    ))
}

/// The estimate from the counts; unknown (with the interval kept) when
/// some samples stayed undecided.
fn finish(base: Percentage, interval: [f64; 2], s: Samples) -> Percentage {
    let value = 100.0 * s.stable as f64 / s.samples as f64;
    let unknown = (s.undecided > 0).then_some(UnknownReason::SamplesUndecided {
        undecided: s.undecided,
        samples: s.samples,
        interval,
    });
    Percentage {
        value: unknown.is_none().then_some(value),
        interval: Some(interval),
        potentially_stable: s.stable > 0,
        unknown,
        detail: PercentageDetail::MonteCarlo(Some(s)),
        ..base
    }
}

/// Batches of the hit-and-run estimate: their means give the interval,
/// since successive samples of a chain are correlated.
const BATCHES: u64 = 32;

/// Most independent chains of hit-and-run (a divisor of [`BATCHES`]).
const MAX_CHAINS: u64 = 8;

/// The number of independent chains for a request: fixed by the request
/// alone (never by the thread count), so that a seed gives the same result
/// on any machine. The largest power of two up to [`MAX_CHAINS`] whose
/// burn-ins (500·n_z moves each) stay within a tenth of the sampling moves
/// (`thin_per_dim`·n_z per sample); one chain for fewer samples than
/// batches.
fn chains_for(samples: u64, thin_per_dim: u64) -> u64 {
    if samples < BATCHES {
        return 1;
    }
    let mut c = 1;
    while c < MAX_CHAINS && 2 * c * 500 * 10 <= samples * thin_per_dim {
        c *= 2;
    }
    c
}

/// One chain of hit-and-run with its own stream and its share of the
/// batches.
struct Chain<'a> {
    walk: HitAndRun<'a>,
    rng: Rng,
    /// Burn-in moves still to make.
    burn: u64,
    /// Samples of each of this chain's batches, and the stable and
    /// undecided counts so far.
    batches: Vec<Batch>,
    /// The batch being filled.
    current: usize,
    fz: Vec<f64>,
}

#[derive(Clone, Copy, Debug, Default)]
struct Batch {
    size: u64,
    done: u64,
    stable: u64,
    undecided: u64,
}

impl Chain<'_> {
    /// Samples still to take.
    fn remaining(&self) -> u64 {
        self.batches.iter().map(|b| b.size - b.done).sum()
    }

    /// Tests the chain's current point and counts it in its batch.
    fn record(&mut self, run: &Run<'_>) {
        while self.batches[self.current].done == self.batches[self.current].size {
            self.current += 1;
        }
        let verdict = run.member.settled().map(Some).unwrap_or_else(|| {
            self.walk.point(&mut self.fz);
            run.member.decide(run.g, &self.fz)
        });
        let b = &mut self.batches[self.current];
        match verdict {
            Some(true) => b.stable += 1,
            Some(false) => {}
            None => b.undecided += 1,
        }
        b.done += 1;
    }
}

/// Chains stepped in lockstep on one thread ([`run_lanes`]): they overlap
/// their moves' dependent arithmetic.
const LANES: usize = 2;

/// `moves` moves of each chain of `group` (N of them) in lockstep.
fn lockstep<const N: usize>(group: &mut [Chain<'_>], moves: u64) {
    let mut it = group.iter_mut();
    run_lanes::<N>(
        std::array::from_fn(|_| {
            let c = it.next().expect("N chains");
            (&mut c.walk, &mut c.rng)
        }),
        moves,
    );
}

/// `moves` moves of each chain of `group`, in lockstep where its size has
/// a lane count.
fn step_all(group: &mut [Chain<'_>], moves: u64) {
    match group.len() {
        0 => {}
        1 => lockstep::<1>(group, moves),
        2 => lockstep::<2>(group, moves),
        4 => lockstep::<4>(group, moves),
        _ => group.iter_mut().for_each(|c| c.walk.run(&mut c.rng, moves)),
    }
}

/// Burns in the chains of `group`, then takes up to `quota` samples of each
/// (fewer where its batches are full); returns how many it took. A chain's
/// moves and samples are the same whichever group it is in.
fn advance(group: &mut [Chain<'_>], run: &Run<'_>, thin: u64, quota: u64) -> u64 {
    let burn = group.iter().map(|c| c.burn).max().unwrap_or(0);
    if burn > 0 && group.iter().all(|c| c.burn == burn) {
        step_all(group, burn);
    } else {
        for c in group.iter_mut() {
            c.walk.run(&mut c.rng, c.burn);
        }
    }
    group.iter_mut().for_each(|c| c.burn = 0);
    let want: Vec<u64> = group.iter().map(|c| quota.min(c.remaining())).collect();
    let together = want.iter().copied().min().unwrap_or(0);
    for _ in 0..together {
        step_all(group, thin);
        for c in group.iter_mut() {
            c.record(run);
        }
    }
    for (c, &w) in group.iter_mut().zip(&want) {
        for _ in together..w {
            c.walk.run(&mut c.rng, thin);
            c.record(run);
        }
    }
    want.iter().sum()
}

/// PS by coordinate hit-and-run: `chains_for` independent chains (in
/// parallel on rayon's pool), chain c on the stream [`Rng::stream_seed`]
/// (seed, c), each burnt in for 500·n_z moves from V_N's interior point,
/// then one sample every 5·n_z moves (n_z on the many-contact path). The
/// 32 batches are split evenly over the chains (consecutive samples of one
/// chain each); the 95 % interval is by batch means over them (of the
/// stable count for its lower end, of stable and undecided for its upper).
/// Each chain is sequential and the counts are combined in chain order,
/// so the result does not depend on the number of threads.
fn hit_and_run(run: &Run<'_>, base: Percentage, progress: &mut dyn FnMut(Progress)) -> Percentage {
    use rayon::prelude::*;
    let (g, samples) = (run.g, run.samples);
    let nz = g.len() as u64 - 3;
    let (burn, thin) = (500 * nz, run.thin_per_dim * nz);
    let n_chains = chains_for(samples, run.thin_per_dim);
    // Exactly `samples` samples: the first `samples % batches` batches take
    // one more than the others.
    let batches = BATCHES.min(samples);
    let per_chain = batches / n_chains;
    let (per_min, extra) = (samples / batches, samples % batches);
    let mut chains: Vec<Chain<'_>> = (0..n_chains)
        .map(|c| Chain {
            walk: HitAndRun::new(run.sampler),
            rng: Rng::new(Rng::stream_seed(run.seed, c)),
            burn,
            batches: (c * per_chain..(c + 1) * per_chain)
                .map(|j| Batch {
                    size: per_min + u64::from(j < extra),
                    ..Batch::default()
                })
                .collect(),
            current: 0,
            fz: vec![0.0; g.len()],
        })
        .collect();
    // Rounds of PROGRESS_EVERY samples over all chains, the progress told
    // between rounds (the callback stays on this thread).
    let quota = PROGRESS_EVERY.div_ceil(n_chains);
    let mut done = 0u64;
    while done < samples {
        progress(Progress {
            done,
            total: samples,
        });
        let took: u64 = chains
            .par_chunks_mut(LANES)
            .map(|group| advance(group, run, thin, quota))
            .sum();
        if took == 0 {
            break;
        }
        done += took;
    }
    progress(Progress {
        done: samples,
        total: samples,
    });
    let all: Vec<Batch> = chains.iter().flat_map(|c| c.batches.clone()).collect();
    let stable: u64 = all.iter().map(|b| b.stable).sum();
    let undecided: u64 = all.iter().map(|b| b.undecided).sum();
    let means: Vec<f64> = all
        .iter()
        .map(|b| b.stable as f64 / b.size as f64)
        .collect();
    let upper: Vec<f64> = all
        .iter()
        .map(|b| (b.stable + b.undecided) as f64 / b.size as f64)
        .collect();
    let interval = [
        batch_means(&means, stable, samples)[0],
        batch_means(&upper, stable + undecided, samples)[1],
    ];
    finish(
        base,
        interval,
        Samples {
            samples,
            stable,
            draws: n_chains * burn + samples * thin,
            sampler: SamplerKind::HitAndRun,
            seed: run.seed,
            chains: n_chains,
            independent: run.sampler.independent().to_vec(),
            undecided,
        },
    )
}

/// PS left unknown, with the reason: a computational outcome, not an error.
fn unknown(base: Percentage, reason: UnknownReason) -> Percentage {
    Percentage {
        unknown: Some(reason),
        ..base
    }
}

#[cfg(test)]
mod tests {
    use super::{Tuning, MAX_TABLE_ENTRIES};
    use crate::contact::{ContactProblem, ContactSet, FrictionModel};
    use crate::ground::membership::Decider;
    use crate::ground::sampling::{HitAndRun, Rng, Sampler};
    use crate::ground::GroundProblem;
    use crate::loads::Loads;
    use crate::stability::percentage::{
        percentage_stability_tuned, Method, PercentageOptions, Sampling,
    };
    use crate::GroundReaction;

    /// n contacts in a 0.1 m square about O, 1 N of weight near O and a
    /// free moment about z of up to 0.012 N·m, so that PS takes all values.
    fn instance(rng: &mut Rng, n: usize) -> (ContactProblem, GroundReaction) {
        let pts: Vec<[f64; 3]> = (0..n)
            .map(|_| [0.1 * rng.uniform() - 0.05, 0.1 * rng.uniform() - 0.05, 0.0])
            .collect();
        let set = ContactSet::on_ground(&pts, 0.3).unwrap();
        let com = [
            0.02 * rng.uniform() - 0.01,
            0.02 * rng.uniform() - 0.01,
            0.03,
        ];
        let mut loads = Loads::weight(1.0 / 9.81, com);
        loads.gravity = [0.0, 0.0, -9.81];
        loads.moments.push([0.0, 0.0, 0.012 * rng.uniform()]);
        // About P₁, the problem's default reference point.
        let r = loads.ground_reaction(pts[0]).unwrap();
        (
            ContactProblem::new(set, FrictionModel::pyramid(4).unwrap()),
            r,
        )
    }

    #[test]
    fn many_contact_sampler_agrees_with_the_vertex_sampler() {
        let mut rng = Rng::new(11);
        let options = PercentageOptions {
            sampling: Sampling::HitAndRun,
            ..PercentageOptions::with_method(Method::MonteCarlo {
                samples: 2000,
                seed: 5,
            })
        };
        let small = Tuning {
            large_contacts: usize::MAX,
            max_table_entries: MAX_TABLE_ENTRIES,
        };
        let large = Tuning {
            large_contacts: 4,
            max_table_entries: MAX_TABLE_ENTRIES,
        };
        let (mut compared, mut between) = (0, 0);
        for _ in 0..24 {
            let n = 30 + (rng.uniform() * 11.0) as usize;
            let (p, r) = instance(&mut rng, n);
            let a = percentage_stability_tuned(&p, &r, &options, &mut |_| {}, small).unwrap();
            let b = percentage_stability_tuned(&p, &r, &options, &mut |_| {}, large).unwrap();
            if b.unknown.is_some() {
                // No positive triangle around p: allowed, never a guess.
                assert!(b.value.is_none());
                continue;
            }
            let (ia, ib) = (a.interval.unwrap(), b.interval.unwrap());
            assert!(
                ia[0] <= ib[1] + 1e-9 && ib[0] <= ia[1] + 1e-9,
                "n_c = {n}: {ia:?} vs {ib:?}"
            );
            compared += 1;
            between += usize::from(ia[0] > 1.0 && ia[1] < 99.0);
        }
        assert!(compared >= 20, "only {compared} instances compared");
        assert!(
            between >= 4,
            "only {between} instances with PS strictly between"
        );
    }

    #[test]
    fn lp_membership_never_contradicts_the_facet_table() {
        let mut rng = Rng::new(12);
        let (mut decided, mut total) = (0usize, 0usize);
        for _ in 0..12 {
            let n = 30 + (rng.uniform() * 11.0) as usize;
            let (p, r) = instance(&mut rng, n);
            let g = GroundProblem::new(&p, &r).unwrap();
            let Some(sampler) = Sampler::new_large(&g) else {
                continue;
            };
            let table = Decider::new(&g, p.model(), usize::MAX);
            let lp = Decider::new(&g, p.model(), 0);
            assert!(matches!(table, Decider::Table(_)));
            assert!(matches!(lp, Decider::Lp { .. }));
            let mut chain = HitAndRun::new(&sampler);
            let mut fz = vec![0.0; n];
            for _ in 0..200 {
                chain.run(&mut rng, n as u64);
                chain.point(&mut fz);
                let t = table.decide(&g, &fz).unwrap();
                total += 1;
                if let Some(x) = lp.decide(&g, &fz) {
                    assert_eq!(x, t, "n_c = {n}, F_z = {fz:?}");
                    decided += 1;
                }
            }
        }
        assert!(
            total >= 2000 && decided * 100 >= total * 95,
            "{decided} of {total}"
        );
    }

    /// Random instances small enough for the exact volume (n_z = 5 … 7)
    /// with PS strictly between 1 and 99 %: the parallel chains' 95 %
    /// batch-means interval must cover the exact PS about 95 % of the time,
    /// on both set-ups (the vertex chart, and the many-contact one forced).
    #[test]
    fn parallel_chains_cover_the_exact_volume_on_random_instances() {
        let mut rng = Rng::new(13);
        let exact = PercentageOptions::with_method(Method::Exact);
        let (mut runs, mut covered, mut instances) = (0usize, 0usize, 0usize);
        let mut worst = 0.0f64;
        for k in 0..400u64 {
            if instances == 30 {
                break;
            }
            let n = 8 + (k % 3) as usize;
            let (p, r) = instance(&mut rng, n);
            let e =
                percentage_stability_tuned(&p, &r, &exact, &mut |_| {}, Tuning::default()).unwrap();
            let Some(v) = e.value.filter(|v| *v > 1.0 && *v < 99.0) else {
                continue;
            };
            instances += 1;
            for large_contacts in [usize::MAX, 4] {
                let options = PercentageOptions {
                    sampling: Sampling::HitAndRun,
                    ..PercentageOptions::with_method(Method::MonteCarlo {
                        samples: 20_000,
                        seed: k,
                    })
                };
                let tuning = Tuning {
                    large_contacts,
                    max_table_entries: MAX_TABLE_ENTRIES,
                };
                let m = percentage_stability_tuned(&p, &r, &options, &mut |_| {}, tuning).unwrap();
                // Unknown: no positive triangle around p (many-contact set-up).
                let Some(samples) = m.samples().filter(|_| m.unknown.is_none()) else {
                    continue;
                };
                assert!(samples.chains >= 2);
                let [lo, hi] = m.interval.unwrap();
                runs += 1;
                covered += usize::from(lo <= v && v <= hi);
                worst = worst.max((m.value.unwrap() - v).abs());
            }
        }
        assert!(
            instances == 30 && runs >= 50,
            "{instances} instances, {runs} runs"
        );
        // At 95 % coverage, under 87 % covered has odds under 1 in 100.
        assert!(
            covered * 100 >= runs * 87,
            "{covered} of {runs} intervals cover the exact PS"
        );
        assert!(worst < 3.0, "an estimate {worst} points off");
    }

    #[test]
    fn many_contact_chains_give_the_same_result_on_one_and_two_threads() {
        let mut rng = Rng::new(14);
        let options = PercentageOptions {
            sampling: Sampling::HitAndRun,
            ..PercentageOptions::with_method(Method::MonteCarlo {
                samples: 40_000,
                seed: 3,
            })
        };
        let tuning = Tuning {
            large_contacts: 4,
            max_table_entries: MAX_TABLE_ENTRIES,
        };
        let mut compared = 0;
        for _ in 0..6 {
            let (p, r) = instance(&mut rng, 12);
            let on = |threads: usize| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap()
                    .install(|| {
                        percentage_stability_tuned(&p, &r, &options, &mut |_| {}, tuning).unwrap()
                    })
            };
            let one = on(1);
            if one.unknown.is_some() {
                continue;
            }
            assert_eq!(one.samples().unwrap().chains, 8);
            assert_eq!(one, on(2));
            compared += 1;
        }
        assert!(compared >= 3, "only {compared} instances compared");
    }
}
