//! One fixed-duration solve of the planner's problem (3 m, 0.3 m/s, 1 m/s², Table 7 robot at
//! 0.4747 Hz ± 10 %, 64 band samples, undamped, G = 1/9.81 rad per m/s²; T = 11.2 s on
//! N = 112 intervals) with three formulations:
//!
//! 1. clarabel, one second-order cone per sample with the dense residual rows (N entries);
//! 2. clarabel with the rows factored R = L Q (the planner's formulation, r ≈ 20 extra variables);
//! 3. microlp (simplex), each cone replaced by an inscribed K-gon (K = 8, 16): K linear rows
//!    per sample, so its answer meets the true cone (conservative by up to 1/cos(π/K)).
//!
//! Prints the minimal worst residual t* (in units of G a_max) and the median wall time of
//! `REPEATS` solves. `cargo run --release` in this directory.

use std::f64::consts::PI;
use std::time::Instant;

const D: f64 = 3.0;
const V: f64 = 0.3;
const A: f64 = 1.0;
const T: f64 = 11.2;
const N: usize = 112;
const SAMPLES: usize = 64;
const REPEATS: usize = 7;

/// Residual rows per sample, in units of G a_max per unit a/a_max: (δ_T, δ'_T/ω).
fn rows() -> Vec<Vec<f64>> {
    let h = T / N as f64;
    let mut out = Vec::new();
    for j in 0..SAMPLES {
        let f = 0.4747 * (0.9 + 0.2 * j as f64 / (SAMPLES - 1) as f64);
        let w = 2.0 * PI * f;
        let (mut r0, mut r1) = (vec![0.0; N], vec![0.0; N]);
        for k in 0..N {
            let (ta, tb) = (T - k as f64 * h, T - (k + 1) as f64 * h);
            r0[k] = -((w * tb).cos() - (w * ta).cos());
            r1[k] = -((w * ta).sin() - (w * tb).sin());
        }
        out.push(r0);
        out.push(r1);
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Kinematic rows shared by all formulations: (coefficients over a_0..a_{N-1}) for
/// v_j = h Σ_{k<j} a_k (j = 1..N-1), v_N = 0 and the distance.
fn velocity_row(j: usize) -> Vec<f64> {
    let h = T / N as f64;
    (0..N).map(|k| if k < j { h } else { 0.0 }).collect()
}

fn position_row() -> Vec<f64> {
    let h = T / N as f64;
    (0..N).map(|k| h * (T - (k as f64 + 0.5) * h)).collect()
}

mod conic {
    use super::*;
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::*;

    pub fn solve(rows: &[Vec<f64>], low_rank: bool) -> f64 {
        // Variables: a (N), t, [z (r)].
        let (basis, coeffs) = if low_rank {
            factor(rows)
        } else {
            (Vec::new(), Vec::new())
        };
        let r = basis.len();
        let nv = N + 1 + r;
        let (mut ii, mut jj, mut vv) = (Vec::new(), Vec::new(), Vec::new());
        let mut b = Vec::new();
        let mut push = |i: usize, j: usize, v: f64| {
            ii.push(i);
            jj.push(j);
            vv.push(v);
        };
        // Zero cone: v_N = 0, distance, z = Q a.
        let vn = velocity_row(N);
        for k in 0..N {
            push(0, k, vn[k]);
        }
        b.push(0.0);
        let p = position_row();
        for k in 0..N {
            push(1, k, p[k] / D);
        }
        b.push(1.0);
        for (i, q) in basis.iter().enumerate() {
            let row = b.len();
            push(row, N + 1 + i, 1.0);
            for k in 0..N {
                push(row, k, -q[k]);
            }
            b.push(0.0);
        }
        let zeros = b.len();
        // Nonnegative: |a| ≤ A, |v_j| ≤ V (dense velocity rows).
        for k in 0..N {
            for s in [1.0, -1.0] {
                let row = b.len();
                push(row, k, s);
                b.push(A);
            }
        }
        for j in 1..N {
            let vr = velocity_row(j);
            for s in [1.0, -1.0] {
                let row = b.len();
                for k in 0..j {
                    push(row, k, s * vr[k]);
                }
                b.push(V);
            }
        }
        let nonneg = b.len() - zeros;
        let mut cones = vec![
            SupportedConeT::ZeroConeT(zeros),
            SupportedConeT::NonnegativeConeT(nonneg),
        ];
        for pair in 0..SAMPLES {
            let row = b.len();
            push(row, N, -1.0);
            b.push(0.0);
            for m in 0..2 {
                let row = b.len();
                if low_rank {
                    for (i, &c) in coeffs[2 * pair + m].iter().enumerate() {
                        push(row, N + 1 + i, c);
                    }
                } else {
                    for k in 0..N {
                        push(row, k, rows[2 * pair + m][k]);
                    }
                }
                b.push(0.0);
            }
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
        let a = CscMatrix::new_from_triplets(b.len(), nv, ii, jj, vv);
        let pm = CscMatrix::zeros((nv, nv));
        let mut q = vec![0.0; nv];
        q[N] = 1.0;
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .tol_gap_abs(1e-7)
            .tol_gap_rel(1e-7)
            .tol_feas(1e-7)
            .build()
            .unwrap();
        let mut solver = DefaultSolver::new(&pm, &q, &a, &b, &cones, settings).unwrap();
        solver.solve();
        assert!(matches!(
            solver.solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ));
        solver.solution.x[N]
    }

    fn factor(rows: &[Vec<f64>]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let largest = rows.iter().map(|r| norm(r)).fold(0.0, f64::max);
        let mut rem = rows.to_vec();
        let mut basis: Vec<Vec<f64>> = Vec::new();
        loop {
            let (piv, size) = rem
                .iter()
                .map(|r| norm(r))
                .enumerate()
                .fold((0, 0.0), |b, x| if x.1 > b.1 { x } else { b });
            if size <= 1e-10 * largest {
                break;
            }
            let mut q: Vec<f64> = rem[piv].iter().map(|x| x / size).collect();
            for _ in 0..2 {
                for e in &basis {
                    let d: f64 = q.iter().zip(e).map(|(a, b)| a * b).sum();
                    q.iter_mut().zip(e).for_each(|(a, b)| *a -= d * b);
                }
                let n = norm(&q);
                q.iter_mut().for_each(|a| *a /= n);
            }
            for r in &mut rem {
                let d: f64 = r.iter().zip(&q).map(|(a, b)| a * b).sum();
                r.iter_mut().zip(&q).for_each(|(a, b)| *a -= d * b);
            }
            basis.push(q);
        }
        let coeffs = rows
            .iter()
            .map(|r| {
                basis
                    .iter()
                    .map(|q| r.iter().zip(q).map(|(a, b)| a * b).sum())
                    .collect()
            })
            .collect();
        (basis, coeffs)
    }
}

mod lp {
    use super::*;
    use microlp::{ComparisonOp, OptimizationDirection, Problem};

    pub fn solve(rows: &[Vec<f64>], sides: usize) -> f64 {
        let mut p = Problem::new(OptimizationDirection::Minimize);
        let a: Vec<_> = (0..N).map(|_| p.add_var(0.0, (-A, A))).collect();
        let t = p.add_var(1.0, (0.0, f64::INFINITY));
        let vn = velocity_row(N);
        p.add_constraint(
            a.iter().zip(&vn).map(|(&x, &c)| (x, c)).collect::<Vec<_>>(),
            ComparisonOp::Eq,
            0.0,
        );
        let pr = position_row();
        p.add_constraint(
            a.iter().zip(&pr).map(|(&x, &c)| (x, c)).collect::<Vec<_>>(),
            ComparisonOp::Eq,
            D,
        );
        for j in 1..N {
            let vr = velocity_row(j);
            let terms: Vec<_> = (0..j).map(|k| (a[k], vr[k])).collect();
            p.add_constraint(terms.clone(), ComparisonOp::Le, V);
            p.add_constraint(terms, ComparisonOp::Ge, -V);
        }
        // Inscribed K-gon: u_j · (x, y) ≤ t cos(π/K) keeps ‖(x, y)‖ ≤ t.
        let c = (PI / sides as f64).cos();
        for s in 0..SAMPLES {
            for m in 0..sides {
                let th = 2.0 * PI * m as f64 / sides as f64;
                let (sn, cs) = th.sin_cos();
                let mut terms: Vec<_> = (0..N)
                    .map(|k| (a[k], cs * rows[2 * s][k] + sn * rows[2 * s + 1][k]))
                    .collect();
                terms.push((t, -c));
                p.add_constraint(terms, ComparisonOp::Le, 0.0);
            }
        }
        let out = p.solve().expect("LP solves");
        out.solution().expect("a solution").objective()
    }
}

fn main() {
    let rows = rows();
    let mut report = |name: &str, f: &dyn Fn() -> f64| {
        let mut times = Vec::new();
        let mut value = 0.0;
        for _ in 0..REPEATS {
            let t0 = Instant::now();
            value = f();
            times.push(t0.elapsed().as_secs_f64());
        }
        println!(
            "{name:<44} t* = {value:.6} (G a_max)   median {:.1} ms",
            1e3 * median(times)
        );
    };
    report("clarabel, dense cone rows", &|| conic::solve(&rows, false));
    report("clarabel, factored rows (planner)", &|| {
        conic::solve(&rows, true)
    });
    report("microlp, inscribed 8-gon per sample", &|| {
        lp::solve(&rows, 8)
    });
    report("microlp, inscribed 16-gon per sample", &|| {
        lp::solve(&rows, 16)
    });
}
