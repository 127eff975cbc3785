//! Classical fixed-step fourth-order Runge–Kutta: deterministic, no step control.

/// One step of size h from (t, x) for ẋ = f(t, x).
pub fn rk4_step<const S: usize>(
    f: &impl Fn(f64, &[f64; S]) -> [f64; S],
    t: f64,
    x: &[f64; S],
    h: f64,
) -> [f64; S] {
    let k1 = f(t, x);
    let k2 = f(t + h / 2.0, &axpy(x, h / 2.0, &k1));
    let k3 = f(t + h / 2.0, &axpy(x, h / 2.0, &k2));
    let k4 = f(t + h, &axpy(x, h, &k3));
    let mut out = *x;
    for i in 0..S {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// x + a·y.
fn axpy<const S: usize>(x: &[f64; S], a: f64, y: &[f64; S]) -> [f64; S] {
    let mut out = *x;
    for (o, v) in out.iter_mut().zip(y) {
        *o += a * v;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ẋ = (x₂, −x₁) + (0, cos t)·0: the harmonic oscillator, x(t) = (cos t, −sin t).
    fn error_at_one(steps: usize) -> f64 {
        let f = |_t: f64, x: &[f64; 2]| [x[1], -x[0]];
        let h = 1.0 / steps as f64;
        let mut x = [1.0, 0.0];
        for k in 0..steps {
            x = rk4_step(&f, k as f64 * h, &x, h);
        }
        ((x[0] - 1f64.cos()).powi(2) + (x[1] + 1f64.sin()).powi(2)).sqrt()
    }

    #[test]
    fn converges_with_order_four() {
        let (e1, e2) = (error_at_one(10), error_at_one(20));
        let order = (e1 / e2).log2();
        assert!(
            (order - 4.0).abs() < 0.15,
            "observed order {order} ({e1:e}, {e2:e})"
        );
    }

    #[test]
    fn time_dependent_rhs_is_exact_for_cubics() {
        // ẋ = 3t², x(0) = 0 → x = t³; RK4 (Simpson) integrates cubics exactly.
        let f = |t: f64, _x: &[f64; 1]| [3.0 * t * t];
        let x = rk4_step(&f, 0.0, &[0.0], 2.0);
        assert!((x[0] - 8.0).abs() < 1e-12, "{x:?}");
    }
}
