//! Integrating the models: the Cartesian form with the multiplier (regular everywhere on the
//! sphere, the default), optionally projected back onto the sphere after each step, and the
//! spherical form (F.5.7), which stops with an error at the poles.

use crate::cartesian::{Model, constrained_acceleration};
use crate::error::{Error, Result, positive};
use crate::geometry::{AngularAcceleration, Attitude, CartesianState};
use crate::integrate::{
    Control, DEFAULT_MAX_STEPS, Direction, Event, Solution, Stats, Tolerance, solve,
};
use crate::model::Orbit;
use crate::spherical::angular_acceleration_far;
use nalgebra::Vector3;

/// How to integrate.
///
/// By default the state is projected back onto the sphere |u| = r1 and its velocity onto
/// the tangent plane after every step (one extra evaluation per step). Without it, the
/// constraint error e = |u|² − r1² obeys ë ≈ −2λ(t) e: an oscillation that stays at the
/// level of the local error when λ is nearly constant, but that a strongly varying tension
/// can drive parametrically, like a swing pumped at the right rhythm. (At J = −100 J/kg,
/// an unprojected run of the far model loses the sphere after about 400 s.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Error tolerances.
    pub tolerance: Tolerance,
    /// Project u back onto |u| = r1 and v onto the tangent plane after every step.
    pub project: bool,
    /// Budget of step attempts.
    pub max_steps: usize,
}

impl Options {
    /// rtol = atol = `tol`, with projection, the default step budget.
    pub fn with_tolerance(tol: f64) -> Result<Self> {
        Ok(Self {
            tolerance: Tolerance::uniform(tol)?,
            project: true,
            max_steps: DEFAULT_MAX_STEPS,
        })
    }

    /// The integrator's part of the options.
    pub fn control(&self) -> Control {
        Control { tolerance: self.tolerance, max_steps: self.max_steps }
    }

    /// The same options with projection switched on or off.
    pub fn projected(mut self, project: bool) -> Self {
        self.project = project;
        self
    }
}

impl Default for Options {
    /// rtol = atol = 1e-10, with projection.
    fn default() -> Self {
        Self::with_tolerance(1e-10).expect("1e-10 is a valid tolerance")
    }
}

/// One sample of a trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Position u of m1, m.
    pub position: Vector3<f64>,
    /// Velocity v of m1, m/s.
    pub velocity: Vector3<f64>,
    /// Acceleration ü of m1, m/s².
    pub acceleration: Vector3<f64>,
    /// Polar angle θ = atan2(√(x² + y²), z), rad.
    pub theta: f64,
    /// Azimuth φ = atan2(y, x) in (−π, π], rad (0 on the pole, where it is undefined).
    pub phi: f64,
    /// Stick tension T = m1 r1 λ, N.
    pub tension: f64,
    /// The model's conserved integral (the Jacobi integral for the far model), J/kg.
    pub integral: f64,
}

impl Sample {
    /// The sample of `model` at time t and state y = (u, v).
    pub fn of<M: Model + ?Sized>(model: &M, t: f64, y: &[f64; 6]) -> Self {
        let (u, v) = split(y);
        let (acceleration, lambda) = constrained_acceleration(model, &u, &v);
        let d = model.dumbbell();
        Self {
            t,
            position: u,
            velocity: v,
            acceleration,
            theta: u.x.hypot(u.y).atan2(u.z),
            phi: u.y.atan2(u.x),
            tension: d.m1() * d.r1() * lambda,
            integral: model.integral(&u, &v),
        }
    }

    /// The Cartesian state of this sample.
    pub fn state(&self) -> CartesianState {
        CartesianState::from_parts(self.position, self.velocity)
    }
}

/// A trajectory: samples at the requested times, and the work it took.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The samples, in time order.
    pub samples: Vec<Sample>,
    /// Work done by the integrator.
    pub stats: Stats,
}

fn split(y: &[f64; 6]) -> (Vector3<f64>, Vector3<f64>) {
    (Vector3::new(y[0], y[1], y[2]), Vector3::new(y[3], y[4], y[5]))
}

fn join(state: &CartesianState) -> [f64; 6] {
    let (u, v) = (state.position(), state.velocity());
    [u.x, u.y, u.z, v.x, v.y, v.z]
}

/// The first-order system y = (u, v), y′ = (v, f − λu) of a model.
fn cartesian_system<M: Model + ?Sized>(
    model: &M,
) -> impl FnMut(f64, &[f64; 6]) -> Result<[f64; 6]> + '_ {
    move |_t, y| {
        let (u, v) = split(y);
        let (a, _) = constrained_acceleration(model, &u, &v);
        Ok([v.x, v.y, v.z, a.x, a.y, a.z])
    }
}

/// Puts u back on |u| = r1 and removes v's radial part.
fn projection(r1: f64) -> impl FnMut(&[f64; 6]) -> Option<[f64; 6]> {
    move |y| {
        let (u, v) = split(y);
        let u = u * (r1 / u.norm());
        let v = v - u * (u.dot(&v) / (r1 * r1));
        Some([u.x, u.y, u.z, v.x, v.y, v.z])
    }
}

// ANCHOR: sample_times
/// The times k·dt for k = 0 … round(t_end/dt), s.
pub fn sample_times(t_end: f64, dt: f64) -> Result<Vec<f64>> {
    let t_end = positive("t_end (end time, s)", t_end)?;
    let dt = positive("dt (output interval, s)", dt)?;
    let n = (t_end / dt).round();
    if n > 1e7 {
        return Err(Error::OutOfRange {
            quantity: "t_end/dt (number of output rows)",
            value: n,
            valid: "at most 1e7 rows",
        });
    }
    Ok((0..=n as usize).map(|k| k as f64 * dt).collect())
}
// ANCHOR_END: sample_times

fn run<M: Model + ?Sized>(
    model: &M,
    start: &CartesianState,
    t_end: f64,
    times: &[f64],
    events: &[Event<'_, 6>],
    options: &Options,
) -> Result<Solution<6>> {
    let t_end = crate::error::finite("t_end (end time, s)", t_end)?;
    let r1 = model.dumbbell().r1();
    let mut project = projection(r1);
    let project = move |y: &[f64; 6]| if options.project { project(y) } else { None };
    solve(
        cartesian_system(model),
        (0.0, join(start)),
        t_end,
        options.control(),
        times,
        events,
        project,
    )
}

// ANCHOR: simulate
/// Integrates `model` from `start` at t = 0, returning a sample at each of `times` (s,
/// ascending, from 0) computed from the dense output.
pub fn simulate<M: Model + ?Sized>(
    model: &M,
    start: &CartesianState,
    times: &[f64],
    options: &Options,
) -> Result<Trajectory> {
    let t_end = times.last().copied().unwrap_or(0.0);
    let solution = run(model, start, t_end, times, &[], options)?;
    let samples =
        times.iter().zip(&solution.outputs).map(|(&t, y)| Sample::of(model, t, y)).collect();
    Ok(Trajectory { samples, stats: solution.stats })
}
// ANCHOR_END: simulate

// ANCHOR: crossings
/// The samples at which `g(sample)` crosses zero in `direction`, up to t_end or until
/// `count` crossings are found, whichever is first.
pub fn crossings<M: Model + ?Sized>(
    model: &M,
    start: &CartesianState,
    t_end: f64,
    g: impl Fn(&Sample) -> f64,
    direction: Direction,
    count: Option<usize>,
    options: &Options,
) -> Result<Vec<Sample>> {
    let event_fn = |t: f64, y: &[f64; 6]| g(&Sample::of(model, t, y));
    let event = Event { g: &event_fn, direction, stop_after: count };
    let solution = run(model, start, t_end, &[], &[event], options)?;
    Ok(solution.crossings[0].iter().map(|(t, y)| Sample::of(model, *t, y)).collect())
}
// ANCHOR_END: crossings

/// A sample of the spherical form: time and attitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeSample {
    /// Time, s.
    pub t: f64,
    /// The attitude (θ, φ, θ̇, φ̇) at t.
    pub attitude: Attitude,
}

/// The first-order spherical system y = (θ, φ, θ̇, φ̇) of (F.5.7): an error at the poles.
fn spherical_system(orbit: &Orbit) -> impl FnMut(f64, &[f64; 4]) -> Result<[f64; 4]> + '_ {
    move |_t: f64, y: &[f64; 4]| -> Result<[f64; 4]> {
        let attitude = Attitude::new(y[0], y[1], y[2], y[3])?;
        let AngularAcceleration { theta_ddot, phi_ddot } =
            angular_acceleration_far(orbit, &attitude)?;
        Ok([y[2], y[3], theta_ddot, phi_ddot])
    }
}

fn attitude_sample(t: f64, y: &[f64; 4]) -> Result<AttitudeSample> {
    Ok(AttitudeSample { t, attitude: Attitude::new(y[0], y[1], y[2], y[3])? })
}

// ANCHOR: simulate_spherical
/// Integrates the spherical equations (F.5.7) from `start` at t = 0 and samples them at
/// `times`. Stops with [`Error::AtPole`] if the motion comes within `POLE_TOLERANCE` of
/// θ = 0 or π, where the spherical form is singular: integrate the Cartesian form instead.
pub fn simulate_spherical(
    orbit: &Orbit,
    start: &Attitude,
    times: &[f64],
    options: &Options,
) -> Result<Vec<AttitudeSample>> {
    start.off_pole()?;
    let y0 = [start.theta(), start.phi(), start.theta_dot(), start.phi_dot()];
    let t_end = times.last().copied().unwrap_or(0.0);
    let solution =
        solve(spherical_system(orbit), (0.0, y0), t_end, options.control(), times, &[], |_| None)?;
    times.iter().zip(&solution.outputs).map(|(&t, y)| attitude_sample(t, y)).collect()
}
// ANCHOR_END: simulate_spherical

/// The samples of the spherical form (F.5.7) at which `g(sample)` crosses zero in
/// `direction`, up to t_end or until `count` crossings are found.
pub fn spherical_crossings(
    orbit: &Orbit,
    start: &Attitude,
    t_end: f64,
    g: impl Fn(&Attitude) -> f64,
    direction: Direction,
    count: Option<usize>,
    options: &Options,
) -> Result<Vec<AttitudeSample>> {
    start.off_pole()?;
    let y0 = [start.theta(), start.phi(), start.theta_dot(), start.phi_dot()];
    // The event function sees states that passed the system's checks, hence finite.
    let event_fn =
        |_t: f64, y: &[f64; 4]| Attitude::new(y[0], y[1], y[2], y[3]).map_or(f64::NAN, |a| g(&a));
    let event = Event { g: &event_fn, direction, stop_after: count };
    let solution =
        solve(spherical_system(orbit), (0.0, y0), t_end, options.control(), &[], &[event], |_| {
            None
        })?;
    solution.crossings[0].iter().map(|(t, y)| attitude_sample(*t, y)).collect()
}
