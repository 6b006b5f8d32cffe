//! A square banded matrix with an in-place LU factorisation without pivoting.
//!
//! The lumped-mass cable couples each node only to its neighbours, so with the degrees of
//! freedom ordered node by node (x₁, y₁, x₂, y₂, …) its stiffness, mass and Newton matrices
//! have half-bandwidth 3. Those matrices are symmetric positive definite (static tangent
//! stiffness of a taut cable; M + γK in the time stepper) or very nearly so (the small
//! non-symmetric convective terms of the moving mass), so LU without pivoting is stable.
//!
//! For a symmetric matrix the LU without pivoting is LDLᵀ with U = D Lᵀ, so the number of
//! negative pivots is the number of negative eigenvalues (Sylvester's law of inertia). The
//! eigenvalue counter [`BandedMatrix::negative_pivots`] of a shifted pencil K − σM is the
//! classic Sturm-sequence check of structural eigen-solvers (Bathe, *Finite Element
//! Procedures*, §11.4.3), used here with bisection to find the lowest natural frequencies.

/// Square matrix of order `n` with `bandwidth` nonzero diagonals on each side of the main one,
/// stored densely by row over the band (entry (i, j) lives at `i * width + (j + bw − i)`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BandedMatrix {
    n: usize,
    bw: usize,
    data: Vec<f64>,
    /// 1 / U_kk after [`Self::factorize`] (the back substitution multiplies: no division in
    /// its serial dependency chain).
    inverse_pivots: Vec<f64>,
}

impl BandedMatrix {
    /// Zero matrix of order `n`, half-bandwidth `bw`.
    pub(crate) fn zeros(n: usize, bw: usize) -> Self {
        Self {
            n,
            bw,
            data: vec![0.0; n * (2 * bw + 1)],
            inverse_pivots: vec![0.0; n],
        }
    }

    /// Order of the matrix.
    pub(crate) fn order(&self) -> usize {
        self.n
    }

    /// Set every entry to zero (keeps the allocation).
    pub(crate) fn clear(&mut self) {
        self.data.iter_mut().for_each(|v| *v = 0.0);
    }

    fn index(&self, i: usize, j: usize) -> usize {
        debug_assert!(
            j + self.bw >= i && j <= i + self.bw,
            "({i}, {j}) outside the band"
        );
        i * (2 * self.bw + 1) + (j + self.bw - i)
    }

    /// Add `value` to entry (i, j), which must lie inside the band.
    pub(crate) fn add(&mut self, i: usize, j: usize, value: f64) {
        let k = self.index(i, j);
        self.data[k] += value;
    }

    /// Entry (i, j); zero outside the band.
    pub(crate) fn get(&self, i: usize, j: usize) -> f64 {
        if j + self.bw < i || j > i + self.bw || i >= self.n || j >= self.n {
            0.0
        } else {
            self.data[self.index(i, j)]
        }
    }

    /// y = A x.
    pub(crate) fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let lo = i.saturating_sub(self.bw);
            let hi = (i + self.bw).min(self.n - 1);
            *yi = (lo..=hi).map(|j| self.data[self.index(i, j)] * x[j]).sum();
        }
    }

    /// In-place LU factorisation without pivoting (Doolittle; L unit lower, U upper, both
    /// inside the band). Returns `Err(row)` at the first pivot that is zero or not finite.
    pub(crate) fn factorize(&mut self) -> Result<(), usize> {
        let (n, bw) = (self.n, self.bw);
        let w = 2 * bw + 1;
        for k in 0..n {
            let pivot = self.data[k * w + bw];
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(k);
            }
            let inverse = 1.0 / pivot;
            self.inverse_pivots[k] = inverse;
            let last = (k + bw).min(n - 1);
            // Row k of U (entries k+1..=last), then eliminate below the pivot.
            let (upper, lower) = self.data.split_at_mut((k + 1) * w);
            let row_k = &upper[k * w + bw + 1..k * w + bw + 1 + (last - k)];
            for i in k + 1..=last {
                let row_i = &mut lower[(i - k - 1) * w..(i - k) * w];
                let ik = bw - (i - k);
                let factor = row_i[ik] * inverse;
                row_i[ik] = factor;
                // (i, j) for j = k+1..=last sits at bw + j − i = ik + (j − k).
                for (dst, &u) in row_i[ik + 1..ik + 1 + (last - k)].iter_mut().zip(row_k) {
                    *dst -= factor * u;
                }
            }
        }
        Ok(())
    }

    /// Solve A x = b in place (`b` becomes x) with the factors from [`Self::factorize`].
    pub(crate) fn solve_in_place(&self, b: &mut [f64]) {
        let (n, bw) = (self.n, self.bw);
        let w = 2 * bw + 1;
        for i in 0..n {
            let row = &self.data[i * w..i * w + bw];
            let kmax = bw.min(i);
            let mut s = 0.0;
            for k in 1..=kmax {
                s += row[bw - k] * b[i - k];
            }
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let row = &self.data[i * w + bw..(i + 1) * w];
            let kmax = bw.min(n - 1 - i);
            let mut s = 0.0;
            for k in 1..=kmax {
                s += row[k] * b[i + k];
            }
            b[i] = (b[i] - s) * self.inverse_pivots[i];
        }
    }

    /// After [`Self::factorize`] of a symmetric matrix: the number of negative pivots, which
    /// equals its number of negative eigenvalues (module docs).
    pub(crate) fn negative_pivots(&self) -> usize {
        (0..self.n)
            .filter(|&k| self.data[self.index(k, k)] < 0.0)
            .count()
    }
}

/// Why a banded generalised eigen solve failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum EigenFailure {
    /// A zero pivot in row `row` of a shifted matrix, or no upper bound found for the spectrum.
    Singular {
        /// Row of the zero pivot (0 when no bound was found).
        row: usize,
    },
    /// Inverse iteration produced a zero or non-finite vector.
    NonFinite,
}

/// How many times [`count_below`] nudges a shift that lands exactly on an eigenvalue before it
/// gives up: one nudge is enough for a genuine coincidence; a factorisation that keeps failing
/// (a matrix whose entries underflow, e.g. a cable with a sag of 1e-200 m) must end in an error,
/// not in an unbounded retry (it used to recurse until the stack overflowed).
const MAX_SHIFT_NUDGES: usize = 8;

/// Number of eigenvalues of K φ = λ M φ below `sigma` (Sturm count on K − σM).
fn count_below(
    k: &BandedMatrix,
    m: &BandedMatrix,
    bandwidth: usize,
    sigma: f64,
) -> Result<usize, EigenFailure> {
    let n = k.order();
    let mut shift = sigma;
    let mut last_row = 0;
    for _ in 0..=MAX_SHIFT_NUDGES {
        if !shift.is_finite() {
            break;
        }
        let mut a = BandedMatrix::zeros(n, bandwidth);
        for i in 0..n {
            for j in i.saturating_sub(bandwidth)..=(i + bandwidth).min(n - 1) {
                let v = k.get(i, j) - shift * m.get(i, j);
                if v != 0.0 {
                    a.add(i, j, v);
                }
            }
        }
        match a.factorize() {
            Ok(()) => return Ok(a.negative_pivots()),
            // σ exactly on an eigenvalue: nudge it.
            Err(row) => {
                last_row = row;
                shift = shift * (1.0 + 1e-12) + 1e-300;
            }
        }
    }
    Err(EigenFailure::Singular { row: last_row })
}

/// Lowest `count` eigenvalues λ = ω² of K φ = λ M φ (K, M symmetric, M positive definite), by
/// bisection on the Sturm count to 1e-13 relative.
pub(crate) fn lowest_eigenvalues(
    k: &BandedMatrix,
    m: &BandedMatrix,
    bandwidth: usize,
    count: usize,
    lower: f64,
) -> Result<Vec<f64>, EigenFailure> {
    if count == 0 {
        return Ok(Vec::new());
    }
    // Upper bound: grow until `count` eigenvalues lie below it.
    let diag_ratio = (0..k.order())
        .map(|i| k.get(i, i).abs() / m.get(i, i))
        .fold(0.0, f64::max)
        .max(1e-12);
    if !diag_ratio.is_finite() {
        return Err(EigenFailure::NonFinite);
    }
    let mut hi = diag_ratio * 1e-6;
    let mut guard = 0;
    while count_below(k, m, bandwidth, hi)? < count {
        hi *= 4.0;
        guard += 1;
        if guard > 200 {
            return Err(EigenFailure::Singular { row: 0 });
        }
    }
    let mut values = Vec::with_capacity(count);
    let mut lo_bound = lower;
    for idx in 0..count {
        // The (idx+1)-th eigenvalue: smallest σ with count_below(σ) ≥ idx + 1.
        let (mut lo, mut up) = (lo_bound, hi);
        for _ in 0..200 {
            let midpoint = 0.5 * (lo + up);
            if count_below(k, m, bandwidth, midpoint)? > idx {
                up = midpoint;
            } else {
                lo = midpoint;
            }
            if up - lo <= 1e-13 * up {
                break;
            }
        }
        values.push(0.5 * (lo + up));
        lo_bound = lo;
    }
    Ok(values)
}

/// Width (relative) of the Sturm bracket below which [`lowest_eigenpairs`] hands an isolated
/// eigenvalue to inverse iteration.
const ISOLATION_WIDTH: f64 = 1e-4;

/// The lowest `count` eigenpairs (λ = ω², φ) of K φ = λ M φ, ascending: each eigenvalue is
/// bracketed alone by the Sturm count (the counts of every shift tried are kept, so later
/// eigenvalues start from the tightest brackets known) to [`ISOLATION_WIDTH`] relative, then
/// found by inverse iteration at the bracket's middle and again just below its Rayleigh
/// quotient, whose error is the square of the vector's (round-off after the second pass),
/// and checked by two Sturm counts to lie within 1e-12 (relative) of the idx-th eigenvalue.
/// About 24 factorisations per eigenvalue instead of the 50 of bisection to 1e-13
/// ([`lowest_eigenvalues`]); an eigenvalue that cannot be isolated (a cluster within 1e-13),
/// or whose Rayleigh quotient fails the check, is bisected to 1e-13 as there.
pub(crate) fn lowest_eigenpairs(
    k: &BandedMatrix,
    m: &BandedMatrix,
    bandwidth: usize,
    count: usize,
    lower: f64,
) -> Result<Vec<(f64, Vec<f64>)>, EigenFailure> {
    if count == 0 {
        return Ok(Vec::new());
    }
    let diag_ratio = (0..k.order())
        .map(|i| k.get(i, i).abs() / m.get(i, i))
        .fold(0.0, f64::max)
        .max(1e-12);
    if !diag_ratio.is_finite() {
        return Err(EigenFailure::NonFinite);
    }
    // (shift, eigenvalues below it), sorted by shift.
    let mut samples: Vec<(f64, usize)> = vec![(lower, count_below(k, m, bandwidth, lower)?)];
    let mut hi = diag_ratio * 1e-6;
    let mut guard = 0;
    loop {
        let c = count_below(k, m, bandwidth, hi)?;
        samples.push((hi, c));
        if c >= count {
            break;
        }
        hi *= 4.0;
        guard += 1;
        if guard > 200 {
            return Err(EigenFailure::Singular { row: 0 });
        }
    }
    let record = |samples: &mut Vec<(f64, usize)>, sigma: f64, c: usize| {
        let at = samples.partition_point(|s| s.0 < sigma);
        samples.insert(at, (sigma, c));
    };
    let n = k.order();
    let (mut kv, mut mv) = (vec![0.0; n], vec![0.0; n]);
    let mut out = Vec::with_capacity(count);
    for idx in 0..count {
        // Tightest bracket known: the largest shift with ≤ idx below, the smallest with > idx.
        let bracket = |samples: &[(f64, usize)]| {
            let lo = samples
                .iter()
                .rev()
                .find(|s| s.1 <= idx)
                .copied()
                .unwrap_or((lower, 0));
            let up = samples
                .iter()
                .find(|s| s.1 > idx)
                .copied()
                .unwrap_or((hi, count));
            (lo, up)
        };
        let ((mut lo, mut c_lo), (mut up, mut c_up)) = bracket(&samples);
        loop {
            let isolated = c_lo == idx && c_up == idx + 1;
            if (isolated && up - lo <= ISOLATION_WIDTH * up) || up - lo <= 1e-13 * up {
                break;
            }
            let mid = 0.5 * (lo + up);
            let c = count_below(k, m, bandwidth, mid)?;
            record(&mut samples, mid, c);
            if c > idx {
                (up, c_up) = (mid, c);
            } else {
                (lo, c_lo) = (mid, c);
            }
        }
        let mut found = None;
        if c_lo == idx && c_up == idx + 1 && up - lo > 1e-13 * up {
            let rayleigh = |v: &[f64], kv: &mut [f64], mv: &mut [f64]| {
                k.mul_vec(v, kv);
                m.mul_vec(v, mv);
                let num: f64 = v.iter().zip(kv.iter()).map(|(a, b)| a * b).sum();
                let den: f64 = v.iter().zip(mv.iter()).map(|(a, b)| a * b).sum();
                num / den
            };
            // A failed factorisation here (a shift landing on an eigenvalue) falls back below.
            if let Ok(v) = inverse_iteration_at(k, m, bandwidth, 0.5 * (lo + up), 4) {
                let first = rayleigh(&v, &mut kv, &mut mv);
                if first > lo
                    && first < up
                    && let Ok(v) = inverse_iteration_at(k, m, bandwidth, first * (1.0 - 1e-9), 2)
                {
                    let lambda = rayleigh(&v, &mut kv, &mut mv);
                    // Checked by the Sturm count: the idx-th eigenvalue lies within 1e-12 of it
                    // (a vector spoilt by a close neighbour fails this).
                    let (below, above) = (lambda * (1.0 - 1e-12), lambda * (1.0 + 1e-12));
                    if below > lo
                        && above < up
                        && count_below(k, m, bandwidth, below)? == idx
                        && count_below(k, m, bandwidth, above)? == idx + 1
                    {
                        found = Some((lambda, v));
                    }
                }
            }
        }
        let pair = if let Some(pair) = found {
            pair
        } else {
            // Bisection to 1e-13, as lowest_eigenvalues.
            for _ in 0..200 {
                if up - lo <= 1e-13 * up {
                    break;
                }
                let mid = 0.5 * (lo + up);
                let c = count_below(k, m, bandwidth, mid)?;
                record(&mut samples, mid, c);
                if c > idx {
                    up = mid;
                } else {
                    lo = mid;
                }
            }
            let lambda = 0.5 * (lo + up);
            (lambda, inverse_iteration(k, m, bandwidth, lambda)?)
        };
        out.push(pair);
    }
    Ok(out)
}

/// `iterations` steps of inverse iteration at `shift` (the vector normalised to unit length).
fn inverse_iteration_at(
    k: &BandedMatrix,
    m: &BandedMatrix,
    bandwidth: usize,
    shift: f64,
    iterations: usize,
) -> Result<Vec<f64>, EigenFailure> {
    let n = k.order();
    let mut a = BandedMatrix::zeros(n, bandwidth);
    for i in 0..n {
        for j in i.saturating_sub(bandwidth)..=(i + bandwidth).min(n - 1) {
            let v = k.get(i, j) - shift * m.get(i, j);
            if v != 0.0 {
                a.add(i, j, v);
            }
        }
    }
    a.factorize()
        .map_err(|row| EigenFailure::Singular { row })?;
    // A start vector with no special symmetry.
    let mut x: Vec<f64> = (0..n).map(|i| 1.0 + (i as f64 * 0.7373).sin()).collect();
    let mut y = vec![0.0; n];
    for _ in 0..iterations {
        m.mul_vec(&x, &mut y);
        a.solve_in_place(&mut y);
        let norm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(EigenFailure::NonFinite);
        }
        for (xi, yi) in x.iter_mut().zip(&y) {
            *xi = yi / norm;
        }
    }
    Ok(x)
}

/// Eigenvector for eigenvalue `lambda` of K φ = λ M φ by shifted inverse iteration: four
/// steps at a shift just below λ (1e-7 relative, so K − shift·M stays factorisable).
pub(crate) fn inverse_iteration(
    k: &BandedMatrix,
    m: &BandedMatrix,
    bandwidth: usize,
    lambda: f64,
) -> Result<Vec<f64>, EigenFailure> {
    inverse_iteration_at(k, m, bandwidth, lambda * (1.0 - 1e-7), 4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The n × n second-difference matrix tridiag(−1, 2, −1): its eigenvalues are
    /// 2 − 2 cos(kπ/(n+1)), k = 1..n (closed form, e.g. Strang, *Linear Algebra*, §8.1).
    fn second_difference(n: usize) -> BandedMatrix {
        let mut a = BandedMatrix::zeros(n, 1);
        for i in 0..n {
            a.add(i, i, 2.0);
            if i + 1 < n {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        a
    }

    #[test]
    fn solves_a_known_system() {
        // A x = b with x = (1, 2, …, n) chosen first, b = A x computed by mul_vec.
        let n = 12;
        let a = second_difference(n);
        let x: Vec<f64> = (1..=n).map(|k| k as f64).collect();
        let mut b = vec![0.0; n];
        a.mul_vec(&x, &mut b);
        // Second difference of a linear sequence vanishes except at the ends.
        assert_eq!(b[0], 0.0);
        assert_eq!(b[n - 1], (n + 1) as f64);
        let mut lu = a.clone();
        lu.factorize().unwrap();
        lu.solve_in_place(&mut b);
        for (xi, bi) in x.iter().zip(&b) {
            assert!((xi - bi).abs() < 1e-12);
        }
    }

    #[test]
    fn negative_pivots_count_eigenvalues_below_a_shift() {
        let n = 9;
        for shift_index in 0..n {
            // Shift halfway between eigenvalues k and k+1 (1-based): exactly k below it.
            let lam = |k: usize| 2.0 - 2.0 * (k as f64 * std::f64::consts::PI / 10.0).cos();
            let sigma = 0.5 * (lam(shift_index) + lam(shift_index + 1));
            let mut a = second_difference(n);
            for i in 0..n {
                a.add(i, i, -sigma);
            }
            a.factorize().unwrap();
            assert_eq!(a.negative_pivots(), shift_index);
        }
    }

    #[test]
    fn eigenpairs_match_the_closed_form_and_bisection() {
        // tridiag(−1, 2, −1) with M = diag(1 … ) : λ_k = 2 − 2 cos(kπ/(n+1)) (closed form).
        // Tolerance 1e-12 relative on λ; each vector satisfies K φ = λ M φ to 1e-10 |φ|.
        let n = 200;
        let k = second_difference(n);
        let mut m = BandedMatrix::zeros(n, 1);
        for i in 0..n {
            m.add(i, i, 1.0);
        }
        let pairs = lowest_eigenpairs(&k, &m, 1, 8, 0.0).unwrap();
        let bisected = lowest_eigenvalues(&k, &m, 1, 8, 0.0).unwrap();
        for (idx, (lambda, v)) in pairs.iter().enumerate() {
            let exact =
                2.0 - 2.0 * ((idx + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
            assert!(
                (lambda / exact - 1.0).abs() < 1e-12,
                "{idx}: {lambda} vs {exact}"
            );
            assert!((lambda / bisected[idx] - 1.0).abs() < 1e-12);
            let (mut kv, mut mv) = (vec![0.0; n], vec![0.0; n]);
            k.mul_vec(v, &mut kv);
            m.mul_vec(v, &mut mv);
            let residual = kv
                .iter()
                .zip(&mv)
                .map(|(a, b)| (a - lambda * b).powi(2))
                .sum::<f64>()
                .sqrt();
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(
                residual < 1e-10 * norm * lambda.max(1.0),
                "{idx}: {residual}"
            );
        }
        // A near-degenerate pair (two decoupled blocks with eigenvalues 1 and 1 + 1e-9): the
        // Rayleigh quotient of a vector spoilt by the neighbour fails the Sturm check, and the
        // bisection still finds both (tolerance 1e-12).
        let mut k2 = BandedMatrix::zeros(3, 1);
        let mut m2 = BandedMatrix::zeros(3, 1);
        for (i, v) in [1.0, 1.0 + 1e-9, 5.0].into_iter().enumerate() {
            k2.add(i, i, v);
            m2.add(i, i, 1.0);
        }
        let pairs = lowest_eigenpairs(&k2, &m2, 1, 3, 0.0).unwrap();
        for (got, want) in pairs.iter().map(|p| p.0).zip([1.0, 1.0 + 1e-9, 5.0]) {
            assert!((got - want).abs() < 1e-12 * want, "{got} vs {want}");
        }
    }

    #[test]
    fn zero_pivot_is_reported() {
        let mut a = BandedMatrix::zeros(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 1, 0.0);
        a.add(2, 2, 1.0);
        assert_eq!(a.factorize(), Err(1));
        assert_eq!(a.order(), 3);
        assert_eq!(a.get(0, 2), 0.0);
    }

    /// Regression (issue 13, item 4): a pencil whose shifted matrix never factorises (here
    /// K = M = 0, so K − σM is singular for every σ) used to recurse until the stack overflowed
    /// (exit 134 for `cable modes --sag 1e-200`); it must end in a named failure.
    #[test]
    fn a_factorisation_that_keeps_failing_is_an_error_not_a_stack_overflow() {
        let k = BandedMatrix::zeros(4, 1);
        let mut m = BandedMatrix::zeros(4, 1);
        for i in 0..4 {
            m.add(i, i, 1.0);
        }
        assert!(matches!(
            count_below(&k, &k, 1, 1.0),
            Err(EigenFailure::Singular { .. })
        ));
        // K = 0, M = I: σ = 0 is singular, the nudged shifts are not; the count is exact.
        assert_eq!(count_below(&k, &m, 1, 0.0), Ok(4));
        assert!(lowest_eigenvalues(&k, &k, 1, 2, 0.0).is_err());
        assert!(count_below(&k, &m, 1, f64::NAN).is_err());
    }
}
