//! Parameter sweeps over a grid (issue 21's terrain maps), as pure bookkeeping: where the
//! edges of an outcome lie along one axis, which cells a shard of a job array runs.
//!
//! - [`refine`]: the values still to evaluate so that every change of an outcome between
//!   neighbouring evaluated values is bracketed to a resolution (bisection; every change is
//!   refined, so an outcome that is not monotone along the axis shows each of its edges).
//! - [`edges`]: the brackets of those changes.
//! - [`Shard`]: `i/n` of a job array; cell k belongs to shard `k mod n + 1`, so the shards
//!   of one grid are disjoint and together cover it, whatever the grid's order.

/// One change of outcome `key` between two evaluated axis values `lo` < `hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    pub key: usize,
    pub lo: f64,
    pub hi: f64,
    /// The outcome at `lo` and at `hi`.
    pub at_lo: bool,
    pub at_hi: bool,
}

fn sorted(points: &[(f64, Vec<bool>)]) -> Vec<&(f64, Vec<bool>)> {
    let mut v: Vec<_> = points.iter().filter(|p| p.0.is_finite()).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v.dedup_by(|a, b| a.0 == b.0);
    v
}

/// Every change of each outcome between neighbouring evaluated values (sorted by value).
/// `points`: (axis value, outcomes); every point has the same number of outcomes.
pub fn edges(points: &[(f64, Vec<bool>)]) -> Vec<Edge> {
    let p = sorted(points);
    let keys = p.first().map_or(0, |x| x.1.len());
    let mut out = vec![];
    for key in 0..keys {
        for w in p.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.1[key] != b.1[key] {
                out.push(Edge { key, lo: a.0, hi: b.0, at_lo: a.1[key], at_hi: b.1[key] });
            }
        }
    }
    out
}

/// Midpoints of every edge wider than `resolution`, rounded to 1e-6 and without repeats:
/// what to evaluate next. Empty once every edge is bracketed to `resolution`.
pub fn refine(points: &[(f64, Vec<bool>)], resolution: f64) -> Vec<f64> {
    let mut mids: Vec<f64> =
        edges(points).iter().filter(|e| e.hi - e.lo > resolution + 1e-12).map(|e| (0.5 * (e.lo + e.hi) * 1e6).round() / 1e6).collect();
    mids.sort_by(f64::total_cmp);
    mids.dedup();
    mids
}

/// Shard `index` (1-based) of `count` of a job array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole grid.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Parse `i/n` with 1 <= i <= n (Slurm's `$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`).
    pub fn parse(s: &str) -> Result<Shard, String> {
        let bad = || format!("shard `{s}`: expected i/n with 1 <= i <= n, e.g. 2/8");
        let (i, n) = s.trim().split_once('/').ok_or_else(bad)?;
        let (index, count) = (i.trim().parse::<usize>().map_err(|_| bad())?, n.trim().parse::<usize>().map_err(|_| bad())?);
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Does cell `k` of the grid belong to this shard?
    pub fn owns(&self, k: usize) -> bool {
        k % self.count + 1 == self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bisection against a known step: the bracket ends up within the resolution and
    /// around the true edge, in the number of halvings a closed form gives.
    #[test]
    fn refine_brackets_a_step_to_the_resolution() {
        let edge = 0.8437;
        let f = |x: f64| vec![x >= edge, x >= 1.2];
        let mut pts: Vec<(f64, Vec<bool>)> = (0..10).map(|k| 0.6 + 0.1 * k as f64).map(|x| (x, f(x))).collect();
        let mut rounds = 0;
        loop {
            let next = refine(&pts, 0.01);
            if next.is_empty() {
                break;
            }
            pts.extend(next.into_iter().map(|x| (x, f(x))));
            rounds += 1;
        }
        // 0.1 -> 0.05 -> 0.025 -> 0.0125 -> 0.00625: four halvings.
        assert_eq!(rounds, 4);
        let e = edges(&pts);
        assert_eq!(e.len(), 2);
        let first = e.iter().find(|e| e.key == 0).unwrap();
        assert!(first.lo < edge && edge <= first.hi && first.hi - first.lo <= 0.01, "{first:?}");
        assert!(!first.at_lo && first.at_hi);
        // The grid value 1.2 is itself the second edge's upper end: nothing to refine there
        // beyond the 0.00625 bracket.
        let second = e.iter().find(|e| e.key == 1).unwrap();
        assert!(second.lo < 1.2 && (second.hi - 1.2).abs() < 1e-9);
    }

    #[test]
    fn every_change_of_a_non_monotone_outcome_is_an_edge() {
        let pts: Vec<(f64, Vec<bool>)> =
            [(0.0, false), (1.0, true), (2.0, false), (3.0, false)].iter().map(|(x, b)| (*x, vec![*b])).collect();
        let e = edges(&pts);
        assert_eq!(e.len(), 2);
        assert_eq!((e[0].lo, e[0].hi, e[1].lo, e[1].hi), (0.0, 1.0, 1.0, 2.0));
        assert_eq!(refine(&pts, 0.3), vec![0.5, 1.5]);
        assert!(refine(&pts, 1.0).is_empty());
    }

    #[test]
    fn shards_are_disjoint_and_cover_the_grid() {
        for n in 1..6 {
            let shards: Vec<Shard> = (1..=n).map(|i| Shard::parse(&format!("{i}/{n}")).unwrap()).collect();
            for k in 0..37 {
                assert_eq!(shards.iter().filter(|s| s.owns(k)).count(), 1, "cell {k} of {n} shards");
            }
        }
        assert!(Shard::ALL.owns(5));
        for bad in ["0/3", "4/3", "1/0", "a/b", "3", "", "1/2/3"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
