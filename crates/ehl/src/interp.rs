//! C¹ piecewise-cubic Hermite interpolation on non-uniform nodes, as weights on nodal values.
//!
//! The slope at an interior node is that of the parabola through it and its two neighbours
//! (at an end node, of the parabola through the first or last three nodes); on each interval
//! the cubic Hermite polynomial of the two end values and slopes. The interpolant is C¹ and
//! exact for quadratics; because the slopes are linear in the data, each value is a fixed
//! linear combination of at most five nodal values, so a tensor-product evaluation is a small
//! weighted sum.

/// Slope weights at node `i` of `x` (at most three entries).
fn slope_weights(x: &[f64], i: usize) -> Vec<(usize, f64)> {
    let n = x.len();
    if n == 2 {
        let h = x[1] - x[0];
        return vec![(0, -1.0 / h), (1, 1.0 / h)];
    }
    if i == 0 {
        let (h0, h1) = (x[1] - x[0], x[2] - x[1]);
        vec![
            (0, -(2.0 * h0 + h1) / (h0 * (h0 + h1))),
            (1, (h0 + h1) / (h0 * h1)),
            (2, -h0 / (h1 * (h0 + h1))),
        ]
    } else if i == n - 1 {
        let (h0, h1) = (x[n - 2] - x[n - 3], x[n - 1] - x[n - 2]);
        vec![
            (n - 3, h1 / (h0 * (h0 + h1))),
            (n - 2, -(h0 + h1) / (h0 * h1)),
            (n - 1, (2.0 * h1 + h0) / (h1 * (h0 + h1))),
        ]
    } else {
        let (hm, hp) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        vec![
            (i - 1, -hp / (hm * (hm + hp))),
            (i, (hp - hm) / (hm * hp)),
            (i + 1, hm / (hp * (hm + hp))),
        ]
    }
}

/// Weights (node, weight) of the interpolant at `t`, which must lie in [x_0, x_{n−1}] except
/// that `t > x_{n−1}` continues linearly with the end slope (used by the caller's documented
/// extrapolation rule only).
pub(crate) fn weights(x: &[f64], t: f64) -> Vec<(usize, f64)> {
    let n = x.len();
    if n == 1 {
        return vec![(0, 1.0)];
    }
    if t >= x[n - 1] {
        let mut w = vec![(n - 1, 1.0)];
        let dt = t - x[n - 1];
        if dt > 0.0 {
            w.extend(
                slope_weights(x, n - 1)
                    .into_iter()
                    .map(|(k, s)| (k, s * dt)),
            );
        }
        return w;
    }
    let i = match x.partition_point(|&v| v <= t) {
        0 => 0,
        k => k - 1,
    };
    let h = x[i + 1] - x[i];
    let s = (t - x[i]) / h;
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    let mut w = vec![(i, h00), (i + 1, h01)];
    w.extend(
        slope_weights(x, i)
            .into_iter()
            .map(|(k, v)| (k, v * h * h10)),
    );
    w.extend(
        slope_weights(x, i + 1)
            .into_iter()
            .map(|(k, v)| (k, v * h * h11)),
    );
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(x: &[f64], f: &[f64], t: f64) -> f64 {
        weights(x, t).iter().map(|&(k, w)| w * f[k]).sum()
    }

    #[test]
    fn reproduces_quadratics_and_nodes() {
        let x = [0.0, 0.3, 1.0, 1.2, 2.5, 4.0];
        let q = |t: f64| 1.0 - 2.0 * t + 0.7 * t * t;
        let f: Vec<f64> = x.iter().map(|&t| q(t)).collect();
        for &t in &[0.0, 0.1, 0.3, 0.65, 1.1, 2.0, 3.9, 4.0] {
            assert!((eval(&x, &f, t) - q(t)).abs() < 1e-12, "t = {t}");
        }
    }

    #[test]
    fn is_continuous_with_continuous_slope_at_nodes() {
        let x = [0.0, 0.5, 1.7, 2.0, 3.0];
        let f = [0.2, 1.5, -0.3, 0.8, 2.0];
        for &xi in &x[1..4] {
            let e = 1e-7;
            let (a, b) = (eval(&x, &f, xi - e), eval(&x, &f, xi + e));
            assert!((a - b).abs() < 1e-6);
            let sl = (eval(&x, &f, xi - e) - eval(&x, &f, xi - 2.0 * e)) / e;
            let sr = (eval(&x, &f, xi + 2.0 * e) - eval(&x, &f, xi + e)) / e;
            assert!((sl - sr).abs() < 1e-4, "slope jump at {xi}: {sl} vs {sr}");
        }
    }
}
