//! Independent random streams from one seed (docs/seas.md §2). Every purpose draws from its
//! own generator, seeded by SplitMix64 of the user's seed mixed with the purpose: neighbouring
//! seeds (2k and 2k + 1) give unrelated records — fed raw into the generator they gave sea
//! records correlated at −0.4 … −0.6 — and drawing more for one purpose changes no other.

/// What a stream of random numbers is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// Each wave component's frequency inside its energy bin.
    WaveFrequencies,
    /// Each wave component's phase.
    WavePhases,
    /// Each wave component's Rayleigh amplitude factor (`sea.amplitudes = "random"`).
    WaveAmplitudes,
    /// The sensors' white noise.
    SensorNoise,
    /// The acoustic payload position's noise.
    AcousticNoise,
    /// The bootstrap's resampling of maxima (docs/seas.md §10).
    Bootstrap,
}

/// The generator of `stream` for `seed`: the same pair, the same numbers.
pub fn rng(seed: u64, stream: Stream) -> fastrand::Rng {
    fastrand::Rng::with_seed(splitmix64(splitmix64(seed) ^ stream as u64))
}

/// SplitMix64's finalizer (Steele, Lea & Flood 2014): a bijection of `u64` whose output bits
/// each depend on every input bit.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: SplitMix64's published first output for state 0 (0xe220a8397b1dcdaf, the
    /// reference implementation's `next()` from seed 0). Streams of one seed differ, and one
    /// stream of one seed repeats.
    #[test]
    fn streams_are_reproducible_and_distinct() {
        assert_eq!(splitmix64(0), 0xe220_a839_7b1d_cdaf);
        let draw = |seed, s| rng(seed, s).u64(..);
        assert_eq!(draw(7, Stream::WavePhases), draw(7, Stream::WavePhases));
        assert_ne!(
            draw(7, Stream::WavePhases),
            draw(7, Stream::WaveFrequencies)
        );
        assert_ne!(draw(7, Stream::WavePhases), draw(8, Stream::WavePhases));
    }
}
