//! A fast, accurate `s^n` (fixed `n`, `s > 0`) for the integrators' hot loop.
//!
//! The Taylor model needs the damping factor `(1+Z)^n` at every RK4 stage, and two of the four
//! evaluations per step sit on the step's critical dependency chain. glibc's `pow` (an opaque call)
//! made RK4 run at 6.6 million steps per second; an inlined `exp(n ln s)` of our own, without FMA
//! (the baseline x86-64 target has none), was slower still (its latency is ~130 cycles). Since `n` is
//! fixed for a model, this version precomputes `s_i^n` on a log-uniform grid of nodes and corrects
//! with the binomial series:
//!
//! `s^n = s_i^n (1 + r)^n`, `r = (s − s_i)/s_i`, `(1 + r)^n = Σ_{k=0}^{5} C(n, k) r^k`.
//!
//! The nodes are the midpoints of the cells that share `s`'s sign, exponent and top 9 mantissa bits,
//! so the cell index is `bits(s) >> 43` and `|r| ≤ 2^-10`; for `|n| ≤ 4` the truncation error
//! `|C(n,6)| r^6 ≤ 100 · 2^-60` is below 8.7e-17 (the table is used when `|C(n,6)| ≤ 100` and
//! `|n| ≤ 8`, e.g. every `n ∈ [−4, 8]`). The table covers `s ∈ [2^-8, 2^4)` (12 octaves,
//! 6144 cells of 16 bytes; the physically relevant `1 + Z ∈ [0.3, 1.7]` touches about 20 KB of it);
//! outside it, or for other `n`, `powf` is used. The table entries are `powf(s_i, n)` and `1/s_i`,
//! computed once per model, deterministically. The tests bound the error against `powf` by 1e-15
//! relative.

use std::sync::Arc;

/// Mantissa bits kept in the cell index.
const CELL_BITS: u32 = 9;
/// Shift that leaves sign, exponent and `CELL_BITS` mantissa bits.
const SHIFT: u32 = 52 - CELL_BITS;
/// Smallest tabulated `s` (a power of two).
const S_MIN: f64 = 1.0 / 256.0;
/// Number of tabulated octaves (`s < S_MIN · 2^OCTAVES = 16`).
const OCTAVES: u64 = 12;
/// Number of cells.
const CELLS: u64 = OCTAVES << CELL_BITS;
/// Largest `|C(n, 6)|` for which the series is used: the truncation error is then at most
/// `100 · 2^-60 ≈ 8.7e-17` (the later terms shrink by `|n − k|/(k + 1) · 2^-10` each).
const C6_MAX: f64 = 100.0;
/// Largest `|n|` considered for the table (keeps the tail ratio `|n − k|/(k + 1)` below 2).
const N_MAX: f64 = 8.0;

/// `s ↦ s^n` for one fixed exponent `n`.
#[derive(Clone)]
pub(crate) struct PowTable {
    n: f64,
    /// `C(n, k)` for `k = 1..=5`.
    binomial: [f64; 5],
    /// `[s_i^n, 1/s_i]` per cell; empty when `|n| > N_MAX` or `n = 0` (no table needed).
    cells: Arc<[[f64; 2]]>,
}

impl std::fmt::Debug for PowTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PowTable")
            .field("n", &self.n)
            .field("cells", &self.cells.len())
            .finish()
    }
}

/// The cell index base: `bits(S_MIN) >> SHIFT`.
const BASE: u64 = S_MIN.to_bits() >> SHIFT;

/// The node (cell midpoint) of the cell holding `bits`.
#[inline(always)]
fn node_of(bits: u64) -> f64 {
    f64::from_bits((bits & !((1u64 << SHIFT) - 1)) | (1u64 << (SHIFT - 1)))
}

impl PowTable {
    /// The table for exponent `n` (finite).
    pub(crate) fn new(n: f64) -> Self {
        let mut binomial = [0.0; 5];
        let mut c = 1.0;
        for (k, b) in binomial.iter_mut().enumerate() {
            // C(n, k+1) = C(n, k) (n − k)/(k + 1)
            c *= (n - k as f64) / (k as f64 + 1.0);
            *b = c;
        }
        let c6 = binomial[4] * (n - 5.0) / 6.0;
        let cells: Arc<[[f64; 2]]> = if n == 0.0 || n.abs() > N_MAX || c6.abs() > C6_MAX {
            Arc::from(Vec::new())
        } else {
            (0..CELLS)
                .map(|i| {
                    let s = node_of((BASE + i) << SHIFT);
                    [s.powf(n), 1.0 / s]
                })
                .collect()
        };
        Self { n, binomial, cells }
    }

    /// The table cell of `s` and the series `c1 r + … + c5 r^5`, if `s` is tabulated.
    #[inline(always)]
    fn cell(&self, s: f64) -> Option<(f64, f64)> {
        let bits = s.to_bits();
        let i = (bits >> SHIFT).wrapping_sub(BASE) as usize;
        self.cells.get(i).map(|&[p, inv]| {
            let r = (s - node_of(bits)) * inv;
            let [c1, c2, c3, c4, c5] = self.binomial;
            // Estrin's scheme (short dependency chain).
            let r2 = r * r;
            let low = c1 * r + r2 * (c2 + c3 * r);
            let high = (r2 * r2) * (c4 + c5 * r);
            (p, low + high)
        })
    }

    /// `s^n` for `s > 0` (any other `s` gives `powf`'s answer).
    #[inline(always)]
    pub(crate) fn pow(&self, s: f64) -> f64 {
        if let Some((p, series)) = self.cell(s) {
            p + p * series
        } else if self.n == 0.0 {
            1.0
        } else {
            s.powf(self.n)
        }
    }

    /// [`PowTable::pow`] of every lane of `s`, bit for bit, in a form the compiler vectorises.
    #[inline(always)]
    pub(crate) fn pow_lanes<const L: usize>(&self, s: &[f64; L]) -> [f64; L] {
        self.lanes(s, |p, series| p + p * series, |x| self.pow(x))
    }

    /// [`PowTable::pow_m1`] of every lane of `s`, bit for bit, in a form the compiler vectorises.
    #[inline(always)]
    pub(crate) fn pow_m1_lanes<const L: usize>(&self, s: &[f64; L]) -> [f64; L] {
        self.lanes(s, |p, series| (p - 1.0) + p * series, |x| self.pow_m1(x))
    }

    /// `finish(p, series)` of [`PowTable::cell`] for every lane of `s`: the table lookup and series
    /// run branch-free over all lanes (an index outside the table is clamped to a valid cell), and
    /// only when some lane lies outside the table are those lanes recomputed by `scalar`, the
    /// one-value function whose in-table branch `finish` is.
    #[inline(always)]
    fn lanes<const L: usize>(
        &self,
        s: &[f64; L],
        finish: impl Fn(f64, f64) -> f64,
        scalar: impl Fn(f64) -> f64,
    ) -> [f64; L] {
        let mut out = [0.0; L];
        let Some(last) = self.cells.len().checked_sub(1) else {
            for (o, &x) in out.iter_mut().zip(s) {
                *o = scalar(x);
            }
            return out;
        };
        let cells = &self.cells[..=last];
        let [c1, c2, c3, c4, c5] = self.binomial;
        let mut outside = false;
        for l in 0..L {
            let bits = s[l].to_bits();
            let i = (bits >> SHIFT).wrapping_sub(BASE) as usize;
            outside |= i > last;
            let [p, inv] = cells[i.min(last)];
            // The operations of `cell`, in the same order.
            let r = (s[l] - node_of(bits)) * inv;
            let r2 = r * r;
            let low = c1 * r + r2 * (c2 + c3 * r);
            let high = (r2 * r2) * (c4 + c5 * r);
            out[l] = finish(p, low + high);
        }
        if outside {
            for (o, &x) in out.iter_mut().zip(s) {
                if (x.to_bits() >> SHIFT).wrapping_sub(BASE) as usize > last {
                    *o = scalar(x);
                }
            }
        }
        out
    }

    /// `s^n − 1` for `s > 0`, without cancellation beyond the rounding of `s` itself near `s = 1`
    /// (`p − 1` is exact there by Sterbenz' lemma).
    #[inline(always)]
    pub(crate) fn pow_m1(&self, s: f64) -> f64 {
        if let Some((p, series)) = self.cell(s) {
            (p - 1.0) + p * series
        } else if self.n == 0.0 {
            0.0
        } else {
            (self.n * s.ln()).exp_m1()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// The paper's damping indices (Table 3) and a spread of others within |n| ≤ 4.
    const INDICES: [f64; 13] = [
        -0.9408, -0.5893, -0.2204, -0.1102, -0.3481, -0.2973, -0.06912, -4.0, -2.5, 0.3, 1.0, 2.7,
        4.0,
    ];

    #[test]
    fn pow_matches_powf_within_1e_15() {
        // Reference: glibc powf (< 1 ulp). Budget: table entry ≤ 1 ulp, series rounding ≤ 1 ulp,
        // final product 0.5 ulp, truncation < 7.3e-17: below 4e-16 + the reference's own 1.1e-16.
        let mut worst: f64 = 0.0;
        for &n in &INDICES {
            let t = PowTable::new(n);
            for i in 0..=100_000 {
                // Log-uniform over the table [2^-8, 16) and a little beyond on each side.
                let s = 2f64.powf(-9.0 + 14.0 * i as f64 / 100_000.0);
                worst = worst.max(rel(t.pow(s), s.powf(n)));
            }
            for i in 1..=100_000 {
                // Uniform over 1 + Z ∈ (0, 3], the physically relevant range.
                let s = 3.0 * i as f64 / 100_000.0;
                worst = worst.max(rel(t.pow(s), s.powf(n)));
            }
        }
        assert!(worst < 1e-15, "worst relative error {worst:e}");
    }

    #[test]
    fn pow_m1_is_accurate_near_one_and_large_exponents_use_the_table() {
        // s^n − 1 against expm1(n·log1p(s − 1)) from libm: absolute error below 4 ulp of
        // max(s^n, |s^n − 1|) (p: 1 ulp, p − 1 and the final sum: 0.5 ulp each, the reference: ≤ 2 ulp
        // with the rounding of n·log1p). No cancellation loss near s = 1.
        for n in [4.422, 4.076, 1.0, -0.2204, 7.9] {
            let t = PowTable::new(n);
            assert!(!t.cells.is_empty(), "n = {n} tabulated");
            for i in -2000..=2000 {
                let z = i as f64 * 1e-4;
                let s = 1.0 + z;
                let exact = (n * (s - 1.0).ln_1p()).exp_m1();
                let scale = s.powf(n).max(exact.abs());
                assert!(
                    (t.pow_m1(s) - exact).abs() < 4.0 * f64::EPSILON * scale,
                    "n = {n}, s = {s}: {:e} vs scale {scale:e}, pow err {:e}",
                    t.pow_m1(s) - exact,
                    (t.pow(s) - s.powf(n)) / s.powf(n)
                );
            }
        }
        assert_eq!(PowTable::new(0.0).pow_m1(1.7).to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn the_lane_forms_give_the_one_value_bits_in_and_outside_the_table() {
        let s: [f64; 8] = [0.3, 1.0, 1.7, 1e-6, 16.0, 0.999_999, -0.5, f64::NAN];
        for n in [-0.2204, 4.076, 0.0, 9.0] {
            let t = PowTable::new(n);
            for ((x, y), y1) in s.iter().zip(t.pow_lanes(&s)).zip(t.pow_m1_lanes(&s)) {
                assert_eq!(y.to_bits(), t.pow(*x).to_bits(), "n = {n}, s = {x}");
                assert_eq!(y1.to_bits(), t.pow_m1(*x).to_bits(), "n = {n}, s = {x}");
            }
            // every lane inside the table (the branch-free path alone)
            let inside: [f64; 4] = std::array::from_fn(|l| 0.3 + 0.35 * l as f64);
            let (p, p1) = (t.pow_lanes(&inside), t.pow_m1_lanes(&inside));
            for (l, x) in inside.iter().enumerate() {
                assert_eq!(p[l].to_bits(), t.pow(*x).to_bits(), "n = {n}, s = {x}");
                assert_eq!(p1[l].to_bits(), t.pow_m1(*x).to_bits(), "n = {n}, s = {x}");
            }
        }
    }

    #[test]
    fn cell_edges_and_nodes() {
        // Both ends of a cell, where |r| is largest, and the nodes themselves.
        let t = PowTable::new(-0.2204);
        for i in [0u64, 1, 255, 256, 1000, CELLS - 1] {
            let lo = f64::from_bits((BASE + i) << SHIFT);
            let hi_bits = ((BASE + i + 1) << SHIFT) - 1;
            for s in [lo, f64::from_bits(hi_bits), node_of((BASE + i) << SHIFT)] {
                assert!(rel(t.pow(s), s.powf(-0.2204)) < 1e-15, "s = {s:e}");
            }
        }
    }

    #[test]
    fn zero_index_is_exactly_one_and_large_index_falls_back() {
        let t = PowTable::new(0.0);
        for s in [1e-300, 0.3, 1.0, 2.5, 1e300] {
            assert_eq!(t.pow(s).to_bits(), 1.0f64.to_bits());
        }
        for n in [-7.5, 9.0] {
            // |C(−7.5, 6)| = 2.4e3 > 100 and |n| > 8: powf.
            let t = PowTable::new(n);
            for s in [1e-3, 0.7, 1.3, 40.0] {
                assert_eq!(t.pow(s).to_bits(), s.powf(n).to_bits());
            }
        }
        // Outside the table: powf itself.
        let t = PowTable::new(-0.5);
        for s in [1e-6, 1e-3, 16.0, 1e9] {
            assert_eq!(t.pow(s).to_bits(), s.powf(-0.5).to_bits());
        }
    }
}
