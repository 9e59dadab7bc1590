//! Column groups for a finite-difference Jacobian (Curtis, Powell & Reid 1974): columns whose
//! non-zero rows do not overlap are perturbed together, so a Jacobian costs one right-hand side
//! per group instead of one per state. The plant's forces couple a body to its neighbours
//! only, so the 24 states of a 7-sheave plant fall into 13 to 16 groups.
//!
//! The pattern is learnt, not declared: every full (one column at a time) Jacobian adds its
//! non-zero entries to the pattern, which never shrinks. A coupling that only appears in some
//! regime (a valve at its stop, a wire going slack) enters at the next full Jacobian, taken
//! every [`FULL_EVERY`] updates. Until then the grouped Jacobian lacks it, which only slows
//! Newton: the iteration matrix steers Newton and filters the error estimate, and any matrix
//! keeps a W-method's order. (Forcing a full Jacobian after every Newton failure cost 7 % of an
//! irregular-sea run and saved no iteration: those failures are a sheave crossing its
//! friction zone, not a missing coupling.)

/// Grouped Jacobians between two full ones.
pub(crate) const FULL_EVERY: usize = 20;

/// The learnt pattern of the rows that matter (`first_row..n`) and its column groups.
#[derive(Debug, Clone, Default)]
pub(crate) struct Coloring {
    n: usize,
    first_row: usize,
    /// `nonzero[(i − first_row) * n + j]`.
    nonzero: Vec<bool>,
    /// For each column, its non-zero rows.
    rows: Vec<Vec<usize>>,
    groups: Vec<Vec<usize>>,
    since_full: usize,
}

impl Coloring {
    /// No pattern yet for `n` states whose rows from `first_row` on are used.
    pub fn new(n: usize, first_row: usize) -> Self {
        Coloring {
            n,
            first_row,
            nonzero: vec![false; (n - first_row) * n],
            rows: vec![Vec::new(); n],
            groups: Vec::new(),
            since_full: FULL_EVERY,
        }
    }

    /// Whether the next Jacobian must be a full one.
    pub fn needs_full(&self) -> bool {
        self.since_full >= FULL_EVERY
    }

    /// Learn from a full Jacobian (row-major `n × n`) and regroup if the pattern grew.
    pub fn learn(&mut self, jac: &[f64]) {
        let (n, r0) = (self.n, self.first_row);
        let mut grew = self.groups.is_empty();
        for i in r0..n {
            for j in 0..n {
                let k = (i - r0) * n + j;
                if jac[i * n + j] != 0.0 && !self.nonzero[k] {
                    self.nonzero[k] = true;
                    self.rows[j].push(i);
                    grew = true;
                }
            }
        }
        if grew {
            self.regroup();
        }
        self.since_full = 0;
    }

    /// Count a grouped Jacobian.
    pub fn used(&mut self) {
        self.since_full += 1;
    }

    /// Greedy grouping, densest columns first: a column joins the first group none of whose
    /// columns shares a row with it.
    fn regroup(&mut self) {
        let n = self.n;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&j| std::cmp::Reverse(self.rows[j].len()));
        let mut groups: Vec<(Vec<usize>, Vec<bool>)> = Vec::new();
        for j in order {
            let free = |taken: &[bool]| self.rows[j].iter().all(|&i| !taken[i]);
            let slot = match groups.iter().position(|(_, taken)| free(taken)) {
                Some(g) => g,
                None => {
                    groups.push((Vec::new(), vec![false; n]));
                    groups.len() - 1
                }
            };
            let (columns, taken) = &mut groups[slot];
            columns.push(j);
            for &i in &self.rows[j] {
                taken[i] = true;
            }
        }
        self.groups = groups.into_iter().map(|(c, _)| c).collect();
    }

    /// The column groups.
    pub fn groups(&self) -> &[Vec<usize>] {
        &self.groups
    }

    /// The non-zero rows of column `j`.
    pub fn rows(&self, j: usize) -> &[usize] {
        &self.rows[j]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tridiagonal pattern needs three groups, and no two columns of a group share a row.
    #[test]
    fn tridiagonal_columns_fall_into_three_groups() {
        let n = 9;
        let mut jac = vec![0.0; n * n];
        for i in 0..n {
            for j in i.saturating_sub(1)..(i + 2).min(n) {
                jac[i * n + j] = 1.0 + (i * n + j) as f64;
            }
        }
        let mut c = Coloring::new(n, 0);
        assert!(c.needs_full());
        c.learn(&jac);
        assert!(!c.needs_full());
        assert_eq!(c.groups().len(), 3);
        for g in c.groups() {
            for (a, &j) in g.iter().enumerate() {
                for &k in &g[a + 1..] {
                    assert!(c.rows(j).iter().all(|i| !c.rows(k).contains(i)));
                }
            }
        }
        for _ in 0..FULL_EVERY {
            c.used();
        }
        assert!(c.needs_full());
    }
}
