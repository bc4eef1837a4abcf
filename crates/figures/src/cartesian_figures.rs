//! F.10: the numerical solutions of the Cartesian equations, as traces of mass m1 seen from
//! above (the x–y plane), time series and tensions. ω = 1 s⁻¹, r1 = 10 m, m1 = m2 = 1 kg.

use crate::plot::{self, BLUE, Dot, GREY, Line, Plot, VERMILLION};
use crate::{Figure, csv};
use dumbbell::elliptic::in_plane_period;
use dumbbell::scenarios::{cartesian_in_plane, seed_dumbbell, unit_orbit};
use dumbbell::simulate::{Options, simulate};
use dumbbell::{CartesianState, FarModel, Sample};

/// Every figure integrates at this tolerance: far below what a plot can show.
const TOLERANCE: f64 = 1e-10;

fn far() -> FarModel {
    FarModel::new(seed_dumbbell(), unit_orbit())
}

/// `n + 1` samples from t = 0 to t_end.
fn run(start: &CartesianState, t_end: f64, n: usize) -> Result<Vec<Sample>, dumbbell::Error> {
    let times: Vec<f64> = (0..=n).map(|k| t_end * k as f64 / n as f64).collect();
    Ok(simulate(&far(), start, &times, &Options::with_tolerance(TOLERANCE)?)?.samples)
}

fn xy(samples: &[Sample]) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.position.x, s.position.y)).collect()
}

fn trace_csv(samples: &[Sample]) -> String {
    csv(
        &["t", "x", "y", "z"],
        samples.iter().map(|s| vec![s.t, s.position.x, s.position.y, s.position.z]),
    )
}

/// F.10.8: in-plane libration from x = 0, y = 1 m at rest, to half and to a quarter period.
fn in_plane_traces() -> Result<Vec<Figure>, dumbbell::Error> {
    let start = cartesian_in_plane();
    let theta0 = (start.position().y / seed_dumbbell().r1()).asin();
    let period = in_plane_period(&unit_orbit(), theta0)?;
    let mut figures = vec![];
    for (suffix, fraction, words) in [("a", 0.5, "half"), ("b", 0.25, "a quarter of")] {
        let t_end = fraction * period;
        let samples = run(&start, t_end, 400)?;
        let end = samples.last().expect("samples");
        let max_x = samples.iter().map(|s| s.position.x.abs()).fold(0.0, f64::max);
        let mut p = Plot::orbit(
            (-1.3, 1.3),
            (-1.3, 1.3),
            "x [m] (out of the orbit plane)",
            "y [m] (along the orbit)",
        );
        p.lines.push(Line::new(xy(&samples), BLUE).label("m1 seen from above"));
        p.dots.push(Dot { at: (0.0, 1.0), label: "start, t = 0".into(), color: GREY });
        p.dots.push(Dot {
            at: (end.position.x, end.position.y),
            label: format!("t = {:.3} s", end.t),
            color: VERMILLION,
        });
        let number = format!("F.10.8{suffix}");
        let title =
            format!("Figure {number}: in-plane libration seen from above, to {words} a period");
        let description = format!(
            "Mass m1 starts at x = 0, y = 1 m at rest and swings along the y axis to y = {:.4} m in {:.4} s; x stays 0.",
            end.position.y, end.t
        );
        figures.push(Figure {
            id: format!("f10-08{suffix}"),
            number: number.clone(),
            alt: description.clone(),
            caption: format!(
                "In-plane libration, $x(0) = 0$, $y(0) = 1$ m, released at rest, integrated to {words} the exact period \
                 $T = 4K(0.1)/\\sqrt{{3}}\\,\\omega = {period:.4}$ s, i.e. to $t = {t_end:.4}$ s. Seen from above, m1 swings along \
                 the $y$ axis only: it ends at $y = {y:.6}$ m, and $|x|$ never exceeds {max_x:.0e} m.",
                y = end.position.y,
            ),
            svg: plot::render(&p, &title, &description),
            csv: trace_csv(&samples),
        });
    }
    Ok(figures)
}

/// The F.10 figures, in book order.
pub fn all() -> Result<Vec<Figure>, dumbbell::Error> {
    in_plane_traces()
}
