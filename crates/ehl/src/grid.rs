//! The uniform grid, the elastic influence coefficients and point interpolation.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};
use wheelrail_validate::{InvalidValue, at_least, at_most, finite, non_negative, positive};

use crate::error::EhlError;

/// Largest grid the solvers accept (the dense Jacobian is `nodes²` doubles).
pub const MAX_NODES: usize = 8193;

/// Where the computational domain ends.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Domain {
    /// Fixed ends X_in < 0 < X_out (units of b).
    Fixed {
        /// Inlet end.
        inlet: f64,
        /// Outlet end.
        outlet: f64,
    },
    /// Ends scaled with the film: with w = (2 H_est)^{1/2}, H_est Moes' central film in H units
    /// (the half-width, in b, over which the pressure of a rigid-isoviscous film of that
    /// thickness spreads), X_in = −max(`min_inlet`, 1 + `inlet_widths` w) and
    /// X_out = max(`min_outlet`, 1 + `outlet_widths` w). A thin, heavily loaded film needs only a
    /// short inlet (and gets a finer grid for the same node count); a thick one has a long
    /// pressure tail (it decays like |X|^{−3}) that a fixed inlet would cut off (starving it).
    FilmScaled {
        /// Inlet length beyond X = −1 in film widths w.
        inlet_widths: f64,
        /// Outlet length beyond X = 1 in film widths w.
        outlet_widths: f64,
        /// Shortest inlet |X_in|.
        min_inlet: f64,
        /// Shortest outlet X_out.
        min_outlet: f64,
    },
}

/// The computational domain and its resolution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridSettings {
    /// Number of nodes, ends included (P = 0 at both ends).
    pub nodes: usize,
    /// The domain rule.
    pub domain: Domain,
    /// Length unit of the elastic log kernel, in units of the reference b: the elastic
    /// displacements are measured from surface points at this distance from the load.
    pub elastic_reference: f64,
}

impl Default for GridSettings {
    fn default() -> Self {
        Self {
            nodes: 1001,
            domain: Domain::FilmScaled {
                inlet_widths: 8.0,
                outlet_widths: 1.0,
                min_inlet: 2.0,
                min_outlet: 1.25,
            },
            elastic_reference: 1.0,
        }
    }
}

impl GridSettings {
    pub(crate) fn validate(&self) -> Result<(), EhlError> {
        at_least("nodes", self.nodes as u64, 9, "at least 9 nodes")?;
        at_most(
            "nodes",
            self.nodes as u64,
            MAX_NODES as u64,
            "at most 8193 nodes (dense Jacobian)",
        )?;
        match self.domain {
            Domain::Fixed { inlet, outlet } => {
                finite("inlet", inlet)?;
                finite("outlet", outlet)?;
                if inlet >= 0.0 {
                    return Err(InvalidValue {
                        field: "inlet",
                        value: inlet,
                        reason: "the inlet must lie upstream of X = 0",
                    }
                    .into());
                }
                if outlet <= 0.0 {
                    return Err(InvalidValue {
                        field: "outlet",
                        value: outlet,
                        reason: "the outlet must lie downstream of X = 0",
                    }
                    .into());
                }
            }
            Domain::FilmScaled {
                inlet_widths,
                outlet_widths,
                min_inlet,
                min_outlet,
            } => {
                non_negative("inlet_widths", inlet_widths)?;
                non_negative("outlet_widths", outlet_widths)?;
                positive("min_inlet", min_inlet)?;
                positive("min_outlet", min_outlet)?;
            }
        }
        positive("elastic_reference", self.elastic_reference)?;
        Ok(())
    }

    /// The ends (X_in, X_out) for an estimated central film `h_est` (H units).
    pub fn ends(&self, h_est: f64) -> (f64, f64) {
        match self.domain {
            Domain::Fixed { inlet, outlet } => (inlet, outlet),
            Domain::FilmScaled {
                inlet_widths,
                outlet_widths,
                min_inlet,
                min_outlet,
            } => {
                let w = (2.0 * h_est).sqrt();
                (
                    -(1.0 + inlet_widths * w).max(min_inlet),
                    (1.0 + outlet_widths * w).max(min_outlet),
                )
            }
        }
    }
}

/// A uniform grid X_i = X_in + i ΔX on [X_in, X_out].
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    pub(crate) nodes: usize,
    pub(crate) x0: f64,
    pub(crate) dx: f64,
}

impl Grid {
    pub(crate) fn new(nodes: usize, inlet: f64, outlet: f64) -> Self {
        Self {
            nodes,
            x0: inlet,
            dx: (outlet - inlet) / (nodes - 1) as f64,
        }
    }

    #[inline]
    pub(crate) fn x(&self, i: isize) -> f64 {
        self.x0 + i as f64 * self.dx
    }

    pub(crate) fn outlet(&self) -> f64 {
        self.x(self.nodes as isize - 1)
    }

    /// Node indices and weights of 4-point Lagrange interpolation at `x` (one node, weight 1,
    /// when `x` is a node to 1e-9 ΔX).
    pub(crate) fn weights_at(&self, x: f64) -> Vec<(usize, f64)> {
        let s = (x - self.x0) / self.dx;
        let k = s.round();
        if (s - k).abs() < 1e-9 && k >= 0.0 && k <= (self.nodes - 1) as f64 {
            return vec![(k as usize, 1.0)];
        }
        let last = self.nodes as isize - 1;
        let j0 = (s.floor() as isize - 1).clamp(0, last - 3);
        let mut w = Vec::with_capacity(4);
        for a in 0..4 {
            let ja = j0 + a;
            let mut l = 1.0;
            for b in 0..4 {
                if b != a {
                    let jb = (j0 + b) as f64;
                    l *= (s - jb) / (ja as f64 - jb);
                }
            }
            w.push((ja as usize, l));
        }
        w
    }
}

/// Influence coefficients of the elastic term −(1/π) ∫ ln(|X − X'|/ℓ) P(X') dX' for a
/// piecewise-linear P on the grid: D_i = Σ_j K_{|i−j|} P_j, exact for piecewise-linear P,
///
/// K_m = −(ΔX/π) [ln(ΔX/ℓ) + Φ(m+1) − 2Φ(m) + Φ(m−1)],  Φ(u) = u² ln|u|/2 − 3u²/4,
///
/// (the hat function is the second difference of a ramp, and Φ'' = ln|u|). Returns K_0 … K_len−1.
pub(crate) fn elastic_kernel(dx: f64, reference: f64, len: usize) -> Vec<f64> {
    let phi = |u: f64| {
        if u == 0.0 {
            0.0
        } else {
            0.5 * u * u * u.abs().ln() - 0.75 * u * u
        }
    };
    (0..len)
        .map(|m| {
            let mf = m as f64;
            // the second difference of Φ, = ln m − 1/(12m²) − 1/(60m⁴) − 1/(168m⁶) − … (its
            // Taylor series: 2Φ^(2k)/(2k)!), used where the direct difference cancels
            let second = if m >= 20 {
                let r = 1.0 / (mf * mf);
                mf.ln() - r / 12.0 - r * r / 60.0 - r * r * r / 168.0
            } else {
                phi(mf + 1.0) - 2.0 * phi(mf) + phi(mf - 1.0)
            };
            -(dx / PI) * ((dx / reference).ln() + second)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_reproduces_the_hertz_deformation() {
        // For P = (1 − X²)^{1/2} on |X| ≤ 1, X²/2 − (1/π)∫ ln|X − X'| P dX' is constant on
        // |X| ≤ 1 (Johnson 1985, §2.8, the Hertz line contact) and equals 1/4 + (ln 2)/2.
        let n = 2001;
        let g = Grid::new(n, -2.0, 2.0);
        let k = elastic_kernel(g.dx, 1.0, n);
        let p: Vec<f64> = (0..n)
            .map(|i| (1.0 - g.x(i as isize).powi(2)).max(0.0).sqrt())
            .collect();
        let want = 0.25 + 0.5 * 2f64.ln();
        for &i in &[500usize, 800, 1000, 1300, 1400] {
            let d: f64 = (0..n).map(|j| k[i.abs_diff(j)] * p[j]).sum();
            let total = 0.5 * g.x(i as isize).powi(2) + d;
            // the square-root edges limit the piecewise-linear quadrature to O(ΔX^{3/2})
            assert!((total - want).abs() < 2e-4, "node {i}: {total} vs {want}");
        }
    }

    #[test]
    fn series_and_direct_second_differences_agree() {
        let a = elastic_kernel(0.01, 1.0, 21);
        // m = 20 by the series against the direct formula
        let m = 20.0_f64;
        let phi = |u: f64| 0.5 * u * u * u.ln() - 0.75 * u * u;
        let direct = -(0.01 / PI) * (0.01f64.ln() + phi(m + 1.0) - 2.0 * phi(m) + phi(m - 1.0));
        assert!((a[20] - direct).abs() < 1e-14);
    }

    #[test]
    fn interpolation_weights_are_exact_for_cubics() {
        let g = Grid::new(11, -1.0, 1.0);
        let f = |x: f64| 1.0 + x - 2.0 * x * x + 0.5 * x * x * x;
        for &x in &[-0.93, -0.2, 0.0, 0.05, 0.97] {
            let v: f64 = g
                .weights_at(x)
                .iter()
                .map(|&(i, w)| w * f(g.x(i as isize)))
                .sum();
            assert!((v - f(x)).abs() < 1e-13);
        }
    }
}
