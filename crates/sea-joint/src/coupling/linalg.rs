//! The small dense linear algebra of the coupled step (and of the rapier adapter's mass
//! matrix): row-major `f64` slices, in place, allocation-free.

/// In-place Cholesky factorisation of the symmetric `n × n` row-major matrix `m` (lower
/// triangle). Returns `false` if it is not positive definite.
// Used by the rapier adapter's mass matrix (and the tests).
#[cfg_attr(not(feature = "rapier"), allow(dead_code))]
pub(crate) fn cholesky(m: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let mut diag = m[j * n + j];
        for k in 0..j {
            diag -= m[j * n + k] * m[j * n + k];
        }
        if !(diag > 0.0 && diag.is_finite()) {
            return false;
        }
        let l_jj = diag.sqrt();
        m[j * n + j] = l_jj;
        for i in j + 1..n {
            let mut s = m[i * n + j];
            for k in 0..j {
                s -= m[i * n + k] * m[j * n + k];
            }
            m[i * n + j] = s / l_jj;
        }
    }
    true
}

/// Solves `L·Lᵀ·x = b` in place, with `l` from [`cholesky`].
#[cfg_attr(not(feature = "rapier"), allow(dead_code))]
pub(crate) fn cholesky_solve(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// Solves the general `n × n` row-major system `a·x = b` in place by Gaussian elimination with
/// partial pivoting (`a` is destroyed, `b` becomes `x`). Returns `false` if `a` is singular.
pub(crate) fn solve_dense(a: &mut [f64], n: usize, b: &mut [f64]) -> bool {
    for col in 0..n {
        let mut pivot = col;
        for row in col + 1..n {
            if a[row * n + col].abs() > a[pivot * n + col].abs() {
                pivot = row;
            }
        }
        let p = a[pivot * n + col];
        if !(p.abs() > 0.0 && p.is_finite()) {
            return false;
        }
        if pivot != col {
            for k in 0..n {
                a.swap(col * n + k, pivot * n + k);
            }
            b.swap(col, pivot);
        }
        for row in col + 1..n {
            let f = a[row * n + col] / p;
            if f != 0.0 {
                for k in col..n {
                    a[row * n + k] -= f * a[col * n + k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * b[k];
        }
        b[row] = s / a[row * n + row];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_and_dense_solvers_invert_a_small_system() {
        let m0 = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
        let x0 = [0.3, -1.2, 2.5];
        let mut b = [0.0; 3];
        for i in 0..3 {
            b[i] = (0..3).map(|k| m0[i * 3 + k] * x0[k]).sum();
        }
        let mut l = m0;
        assert!(cholesky(&mut l, 3));
        let mut x = b;
        cholesky_solve(&l, 3, &mut x);
        let mut a = m0;
        let mut y = b;
        assert!(solve_dense(&mut a, 3, &mut y));
        for k in 0..3 {
            assert!((x[k] - x0[k]).abs() < 1e-12);
            assert!((y[k] - x0[k]).abs() < 1e-12);
        }
        let mut not_spd = [1.0, 2.0, 2.0, 1.0];
        assert!(!cholesky(&mut not_spd, 2));
        let mut singular = [1.0, 2.0, 2.0, 4.0];
        assert!(!solve_dense(&mut singular, 2, &mut [1.0, 1.0]));
    }
}
