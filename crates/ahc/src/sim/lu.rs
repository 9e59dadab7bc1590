//! Dense LU factorization with partial pivoting for the small iteration matrices of the
//! implicit methods (Golub & Van Loan, *Matrix Computations*, Alg. 3.4.1).
//!
//! Row-major and allocation-free after the first factorization: the Newton matrices here have
//! 10–30 rows, where a general library's column-major solve with its permutation bookkeeping
//! cost more than the arithmetic (README "Integrator", profile).

/// `P A = L U` of a square matrix, factored in place (unit lower `L` below the diagonal).
#[derive(Debug, Clone, Default)]
pub(crate) struct Lu {
    n: usize,
    a: Vec<f64>,
    /// The factors column by column, for the solve (see [`Lu::solve`]).
    columns: Vec<f64>,
    /// `1 / U_kk`.
    inv_diag: Vec<f64>,
    pivot: Vec<usize>,
    ok: bool,
}

impl Lu {
    /// Factor the `n × n` matrix whose entry `(i, j)` is `entry(i, j)`; false when singular.
    pub fn factor(&mut self, n: usize, mut entry: impl FnMut(usize, usize) -> f64) -> bool {
        self.n = n;
        self.a.resize(n * n, 0.0);
        self.pivot.resize(n, 0);
        for i in 0..n {
            for j in 0..n {
                self.a[i * n + j] = entry(i, j);
            }
        }
        self.ok = self.eliminate();
        self.columns.resize(n * n, 0.0);
        self.inv_diag.resize(n, 0.0);
        for i in 0..n {
            self.inv_diag[i] = 1.0 / self.a[i * n + i];
            for j in 0..n {
                self.columns[j * n + i] = self.a[i * n + j];
            }
        }
        self.ok
    }

    /// Gaussian elimination with row pivoting on the stored matrix.
    fn eliminate(&mut self) -> bool {
        let n = self.n;
        let a = &mut self.a;
        for k in 0..n {
            let p = (k..n)
                .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
                .unwrap_or(k);
            self.pivot[k] = p;
            if a[p * n + k] == 0.0 || !a[p * n + k].is_finite() {
                return false;
            }
            if p != k {
                for j in 0..n {
                    a.swap(k * n + j, p * n + j);
                }
            }
            let inv = 1.0 / a[k * n + k];
            let (top, rest) = a.split_at_mut((k + 1) * n);
            let row_k = &top[k * n..];
            for row in rest.chunks_exact_mut(n) {
                let l = row[k] * inv;
                row[k] = l;
                if l != 0.0 {
                    for (x, u) in row[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                        *x -= l * u;
                    }
                }
            }
        }
        true
    }

    /// Overwrite `b` with `A⁻¹ b`; false when the factorization failed. Column-oriented
    /// substitution: once `x_k` is known it is subtracted from all later rows at once, so the
    /// chain from one unknown to the next is one multiply-add (a row-wise dot product waits for
    /// the whole sum, and that latency bounded the solve).
    pub fn solve(&self, b: &mut [f64]) -> bool {
        if !self.ok {
            return false;
        }
        let n = self.n;
        for k in 0..n {
            b.swap(k, self.pivot[k]);
        }
        for k in 0..n {
            let (x, col) = (b[k], &self.columns[k * n..(k + 1) * n]);
            for (bi, l) in b[k + 1..].iter_mut().zip(&col[k + 1..]) {
                *bi -= l * x;
            }
        }
        for k in (0..n).rev() {
            b[k] *= self.inv_diag[k];
            let (x, col) = (b[k], &self.columns[k * n..k * n + k]);
            for (bi, u) in b[..k].iter_mut().zip(col) {
                *bi -= u * x;
            }
        }
        true
    }
}

/// `Σ a_i b_i` with four independent partial sums: a single running sum waits for every add
/// (its latency, not the arithmetic, bounded the solve), four let the adds overlap.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut acc = [0.0; 4];
    for (x, y) in a4.zip(b4) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: `A x = b` for a matrix that needs pivoting (zero leading entry); the residual
    /// is at round-off.
    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [4.0, -1.0, 3.0]];
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = a
            .iter()
            .map(|r| r.iter().zip(&x).map(|(p, q)| p * q).sum())
            .collect();
        let mut lu = Lu::default();
        assert!(lu.factor(3, |i, j| a[i][j]));
        assert!(lu.solve(&mut b));
        for (got, want) in b.iter().zip(&x) {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn refuses_a_singular_matrix() {
        let mut lu = Lu::default();
        assert!(!lu.factor(2, |i, _| if i == 0 { 1.0 } else { 0.0 }));
        assert!(!lu.solve(&mut [1.0, 1.0]));
    }
}
