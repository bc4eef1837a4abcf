//! Beyond the appendix: is the in-plane libration stable? (The appendix's own question.)
//!
//! Along an in-plane libration (x ≡ 0) a small out-of-plane displacement δx obeys, to first
//! order, a Hill equation δẍ = −k(t) δx with k = λ(t) − ∂f_x/∂x: the stick's multiplier λ
//! does not change at first order in x (by the symmetry x → −x), and nothing else couples
//! x to the in-plane motion. k(t) repeats with the libration period T, so over one period
//! (δx, δẋ) is multiplied by a 2 × 2 monodromy matrix M with det M = 1 (Liouville). The
//! libration is linearly stable against out-of-plane perturbations when |tr M| < 2 and
//! unstable, with growth |μ| > 1 per period, when |tr M| > 2.

use crate::cartesian::{Model, constrained_acceleration};
use crate::error::Result;
use crate::geometry::CartesianState;
use crate::integrate::solve;
use crate::periods::in_plane_period_measured;
use crate::simulate::Options;
use nalgebra::Vector3;

/// The monodromy of out-of-plane perturbations over one in-plane period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Monodromy {
    /// The in-plane amplitude, rad.
    pub amplitude: f64,
    /// The libration period the map spans, s.
    pub period: f64,
    /// M, mapping (δx, δẋ) at t = 0 to t = T.
    pub matrix: [[f64; 2]; 2],
}

impl Monodromy {
    /// tr M: stable for |tr M| < 2.
    pub fn trace(&self) -> f64 {
        self.matrix[0][0] + self.matrix[1][1]
    }

    /// det M, which must be 1.
    pub fn determinant(&self) -> f64 {
        self.matrix[0][0] * self.matrix[1][1] - self.matrix[0][1] * self.matrix[1][0]
    }

    /// The largest |Floquet multiplier|: the growth of δx per period (1 when stable).
    pub fn growth_per_period(&self) -> f64 {
        let half = 0.5 * self.trace().abs();
        if half <= 1.0 { 1.0 } else { half + (half * half - 1.0).sqrt() }
    }

    /// Whether out-of-plane perturbations grow.
    pub fn is_unstable(&self) -> bool {
        self.trace().abs() > 2.0
    }
}

/// ∂f_x/∂x of a model at (u, v), by a central difference (f is smooth and, for the far
/// model, linear, so the difference is exact to rounding there).
fn df_x_dx<M: Model + ?Sized>(model: &M, u: &Vector3<f64>, v: &Vector3<f64>) -> f64 {
    let h = 1e-6 * model.dumbbell().r1();
    let dx = Vector3::new(h, 0.0, 0.0);
    (model.applied_acceleration(&(u + dx), v).x - model.applied_acceleration(&(u - dx), v).x)
        / (2.0 * h)
}

// ANCHOR: monodromy
/// The monodromy matrix of out-of-plane perturbations about the in-plane libration of
/// `model` released from rest at amplitude θ0 (rad): the in-plane motion and two solutions
/// of δẍ = −(λ − ∂f_x/∂x) δx, from (1, 0) and (0, 1), integrated together over one period
/// (itself measured on the model).
pub fn monodromy<M: Model + ?Sized>(
    model: &M,
    theta0: f64,
    options: &Options,
) -> Result<Monodromy> {
    let period = in_plane_period_measured(model, theta0, options)?;
    let r1 = model.dumbbell().r1();
    let start = CartesianState::new(
        Vector3::new(0.0, r1 * theta0.sin(), r1 * theta0.cos()),
        Vector3::zeros(),
        r1,
    )?;
    let (u0, v0) = (start.position(), start.velocity());
    let y0 = [u0.x, u0.y, u0.z, v0.x, v0.y, v0.z, 1.0, 0.0, 0.0, 1.0];
    let system = |_t: f64, y: &[f64; 10]| {
        let (u, v) = (Vector3::new(y[0], y[1], y[2]), Vector3::new(y[3], y[4], y[5]));
        let (a, lambda) = constrained_acceleration(model, &u, &v);
        let k = lambda - df_x_dx(model, &u, &v);
        Ok([v.x, v.y, v.z, a.x, a.y, a.z, y[7], -k * y[6], y[9], -k * y[8]])
    };
    let solution = solve(system, (0.0, y0), period, options.control(), &[], &[], |_| None)?;
    let y = solution.y_final;
    Ok(Monodromy { amplitude: theta0, period, matrix: [[y[6], y[8]], [y[7], y[9]]] })
}
// ANCHOR_END: monodromy

/// A band of amplitudes in which the in-plane libration is unstable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lower edge, rad.
    pub from: f64,
    /// Upper edge, rad.
    pub to: f64,
    /// The largest growth per period found on the scan inside it.
    pub peak_growth: f64,
    /// The amplitude of that peak, rad.
    pub peak_at: f64,
}

/// Bisects for an edge |tr M| = 2 between amplitudes `a` (stable when `a_stable`) and `b`.
fn edge<M: Model + ?Sized>(
    model: &M,
    mut a: f64,
    mut b: f64,
    a_stable: bool,
    tolerance: f64,
    options: &Options,
) -> Result<f64> {
    while (b - a).abs() > tolerance {
        let mid = 0.5 * (a + b);
        if monodromy(model, mid, options)?.is_unstable() == a_stable {
            b = mid;
        } else {
            a = mid;
        }
    }
    Ok(0.5 * (a + b))
}

// ANCHOR: instability_bands
/// Every band of unstable amplitudes on a scan of `points` amplitudes evenly spaced over
/// [`from`, `to`] (rad), each edge refined by bisection to `tolerance` (rad). A band
/// narrower than the scan's spacing can be missed; the scan reports what it resolves.
pub fn instability_bands<M: Model + ?Sized>(
    model: &M,
    from: f64,
    to: f64,
    points: usize,
    tolerance: f64,
    options: &Options,
) -> Result<Vec<Band>> {
    let amplitudes: Vec<f64> =
        (0..points).map(|i| from + (to - from) * i as f64 / (points - 1) as f64).collect();
    let maps: Vec<Monodromy> =
        amplitudes.iter().map(|&a| monodromy(model, a, options)).collect::<Result<_>>()?;
    let mut bands = vec![];
    let mut open: Option<(f64, f64, f64)> = None;
    for pair in maps.windows(2) {
        let (m0, m1) = (pair[0], pair[1]);
        match (m0.is_unstable(), m1.is_unstable(), open) {
            (false, true, _) => {
                let lower = edge(model, m0.amplitude, m1.amplitude, true, tolerance, options)?;
                open = Some((lower, m1.growth_per_period(), m1.amplitude));
            }
            (true, true, Some((lower, peak, _))) if m1.growth_per_period() > peak => {
                open = Some((lower, m1.growth_per_period(), m1.amplitude));
            }
            (true, false, Some((lower, peak, at))) => {
                let upper = edge(model, m0.amplitude, m1.amplitude, false, tolerance, options)?;
                bands.push(Band { from: lower, to: upper, peak_growth: peak, peak_at: at });
                open = None;
            }
            _ => {}
        }
    }
    Ok(bands)
}
// ANCHOR_END: instability_bands
