//! Splitting a sweep into independent shards (docs/interfaces.md "Cluster"; docs/interfaces.md): shard
//! `K/N` takes the points `i` with `i mod N = K − 1`, so every shard gets a similar mix of cheap
//! and costly points, and merging the shards in index order gives the single-machine result.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Shard `index` of `count` (1-based, as `SLURM_ARRAY_TASK_ID` counts).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: u32,
    pub count: u32,
}

impl Shard {
    /// Parse `K/N` with `1 <= K <= N <= 10000`; `key` names the flag in errors.
    pub fn parse(text: &str, key: &str) -> Result<Shard> {
        let bad = || {
            Error::invalid(
                key,
                format!("\"{text}\""),
                "K/N with 1 <= K <= N <= 10000, e.g. 2/8",
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (u32, u32) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count || count > 10_000 {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// [`Shard::parse`] of a flag that may be absent (the whole sweep).
    pub fn parse_flag(text: Option<&str>, key: &str) -> Result<Option<Shard>> {
        text.map(|t| Shard::parse(t, key)).transpose()
    }

    /// Whether point `i` (0-based) belongs to this shard.
    pub fn picks(&self, i: usize) -> bool {
        i % self.count as usize == (self.index - 1) as usize
    }

    /// The indices of `0..n` this shard (or, without one, the whole sweep) runs.
    pub fn indices(shard: Option<Shard>, n: usize) -> Vec<usize> {
        (0..n)
            .filter(|&i| shard.is_none_or(|s| s.picks(i)))
            .collect()
    }
}

/// Check that `shards` are exactly `1/N … N/N` of one split, in any order.
pub fn check_complete(shards: &[Shard]) -> Result<()> {
    let n = shards.first().map_or(0, |s| s.count);
    let mut seen = vec![false; n as usize];
    for s in shards {
        if s.count != n || seen[(s.index - 1) as usize] {
            return Err(Error::invalid(
                "shards",
                format!("{}/{}", s.index, s.count),
                format!("each of 1/{n} … {n}/{n} exactly once"),
            ));
        }
        seen[(s.index - 1) as usize] = true;
    }
    match seen.iter().position(|x| !x) {
        Some(k) => Err(Error::invalid(
            "shards",
            format!("{} of {n} given", shards.len()),
            format!("every shard of the split (missing {}/{n})", k + 1),
        )),
        None if n == 0 => Err(Error::invalid("shards", "none", "at least one shard")),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_points() {
        let n = 23;
        let mut all: Vec<usize> = (1..=4)
            .flat_map(|k| Shard::indices(Some(Shard { index: k, count: 4 }), n))
            .collect();
        all.sort();
        assert_eq!(all, (0..n).collect::<Vec<_>>());
        assert_eq!(Shard::indices(None, 3), vec![0, 1, 2]);
        assert_eq!(
            Shard::parse("2/8", "--shard").unwrap(),
            Shard { index: 2, count: 8 }
        );
        for bad in ["0/3", "4/3", "x", "1/", "1/0"] {
            assert!(
                Shard::parse(bad, "--shard")
                    .unwrap_err()
                    .to_string()
                    .contains("--shard")
            );
        }
        let s = |index| Shard { index, count: 3 };
        assert!(check_complete(&[s(2), s(1), s(3)]).is_ok());
        assert!(
            check_complete(&[s(1), s(3)])
                .unwrap_err()
                .to_string()
                .contains("missing 2/3")
        );
        assert!(check_complete(&[s(1), s(1), s(3)]).is_err());
    }
}
