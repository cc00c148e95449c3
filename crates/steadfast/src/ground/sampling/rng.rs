//! The generator of the samplers: xoshiro256++ seeded through SplitMix64,
//! written out so that a seed gives the same samples on every platform and
//! crate version.

/// xoshiro256++, a small fast generator (Blackman & Vigna).
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// Seeds the state from `seed` by SplitMix64.
    pub fn new(seed: u64) -> Self {
        let mut z = seed;
        let mut next = || {
            z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut x = z;
            x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            x ^ (x >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let r = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        r
    }

    /// Uniform in [0, 1) with 53 random bits.
    #[inline]
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0 … n − 1 (n ≤ 2³²) from the top 32 bits, by a multiply
    /// and a shift: no division or float conversion on the chain's hot
    /// path; the bias is under n/2³².
    #[inline]
    pub fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    /// The seed of stream `k` of `seed`: SplitMix64's hash of both, so that
    /// the streams of one seed start far apart in xoshiro's state space
    /// (parallel Monte Carlo chains, one stream each).
    pub fn stream_seed(seed: u64, k: u64) -> u64 {
        let mut h = Rng::new(seed ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
        h.next_u64()
    }
}
