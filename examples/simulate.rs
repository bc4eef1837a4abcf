//! Simulate your own dumbbell: integrates the Cartesian equations of motion and prints a CSV
//! table of the motion of mass m1 at evenly spaced times.
//!
//!     cargo run --release --example simulate -- --help

use dumbbell::cartesian::Model;
use dumbbell::simulate::{Options, sample_times, simulate};
use dumbbell::{
    Attitude, CartesianState, Dumbbell, ExactModel, FarModel, Orbit, Trajectory, Vector3,
};
use dumbbell_figures::plot::{self, BLUE, Dot, GREY, Line, Plot, VERMILLION};
use std::collections::BTreeMap;
use std::process::ExitCode;

const HELP: &str = "\
simulate: the motion of a dumbbell satellite in the frame that turns with its orbit.

Integrates the Cartesian equations of motion of mass m1 (the far model of the book's F.8, or
the exact model beyond it) with the DOP853 integrator and prints CSV on stdout: one row at
each t = k·dt for k = 0 … round(t_end/dt), values at exactly those times.

Axes (Frame S): x out of the orbit plane, y along the orbit, z away from the Earth. SI units.

USAGE
    cargo run --release --example simulate -- [OPTIONS] START --t-end T --dt D

THE DUMBBELL AND ITS ORBIT
    --r1 R          distance of m1 from the centre of mass, m          [default: 10]
    --m1 M1         mass at the end we follow, kg                      [default: 1]
    --m2 M2         mass at the other end, kg                          [default: 1]
    --omega W       orbital rate ω, s⁻¹                                [default: 1]
    --model far|exact
                    far: the appendix's far approximation (r1 ≪ b);
                    exact: inverse-square gravity on both masses       [default: far]
    --b B           orbit radius, m (required by --model exact)

START (one of the two forms)
    --theta TH --phi PH [--theta-dot A] [--phi-dot B]
                    spherical: polar angle from +z and azimuth from +x, rad;
                    rates in rad/s [default 0]
    --x X --y Y [--z Z] [--vx VX] [--vy VY] [--vz VZ]
                    Cartesian, m and m/s. z defaults to +√(r1² − x² − y²) and vz
                    to the value that makes the velocity tangent to the sphere;
                    values given off the sphere or not tangent are refused.

TIME
    --t-end T       end time, s
    --dt D          output interval, s
    --rtol R        relative (and absolute) tolerance, 1e-14 … 1e-1 [default: 1e-10]

OUTPUT
    stdout          CSV with the header t,x,y,z,vx,vy,vz,theta,phi,tension,jacobi:
                    time s; position m; velocity m/s; θ, φ rad; stick tension N;
                    the model's conserved integral J/kg (the Jacobi integral
                    ½|v|² + ½ω²(x² − 3z²) for far, the rotating-frame energy for exact)
    --svg FILE      also draw the x–y trace (m1 seen from above) into FILE

EXAMPLES
    in-plane libration (the book's F.10.8):
        simulate --x 0 --y 1 --t-end 7.3 --dt 0.01
    the north-pole kick of F.10.17, with its trace:
        simulate --x 0 --y 0 --vx 10 --vy 10 --t-end 64 --dt 0.05 --svg kick.svg

Bad options or values are reported on stderr with exit status 2, and nothing is printed.
";

/// A usage error: the message says what was wrong and what is valid.
struct Usage(String);

impl From<dumbbell::Error> for Usage {
    fn from(e: dumbbell::Error) -> Self {
        Usage(e.to_string())
    }
}

fn parse_args(args: &[String]) -> Result<BTreeMap<String, String>, Usage> {
    const KNOWN: [&str; 20] = [
        "r1",
        "m1",
        "m2",
        "omega",
        "model",
        "b",
        "theta",
        "phi",
        "theta-dot",
        "phi-dot",
        "x",
        "y",
        "z",
        "vx",
        "vy",
        "vz",
        "t-end",
        "dt",
        "rtol",
        "svg",
    ];
    let mut options = BTreeMap::new();
    let mut i = 0;
    while i < args.len() {
        let name = args[i].strip_prefix("--").ok_or_else(|| {
            Usage(format!("unexpected argument '{}': options start with --", args[i]))
        })?;
        let (name, inline) = match name.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (name, None),
        };
        if !KNOWN.contains(&name) {
            return Err(Usage(format!("unknown option --{name}; see --help for the options")));
        }
        let value = match inline {
            Some(v) => v,
            None => {
                i += 1;
                args.get(i).cloned().ok_or_else(|| Usage(format!("--{name} needs a value")))?
            }
        };
        if options.insert(name.to_string(), value).is_some() {
            return Err(Usage(format!("--{name} is given twice")));
        }
        i += 1;
    }
    Ok(options)
}

fn number(options: &BTreeMap<String, String>, name: &str) -> Result<Option<f64>, Usage> {
    options
        .get(name)
        .map(|v| {
            v.parse::<f64>().map_err(|_| Usage(format!("--{name} must be a number, got '{v}'")))
        })
        .transpose()
}

fn number_or(options: &BTreeMap<String, String>, name: &str, default: f64) -> Result<f64, Usage> {
    Ok(number(options, name)?.unwrap_or(default))
}

fn required(options: &BTreeMap<String, String>, name: &str, why: &str) -> Result<f64, Usage> {
    number(options, name)?.ok_or_else(|| Usage(format!("--{name} is required {why}")))
}

/// The start of the motion from either the spherical or the Cartesian options.
fn start(options: &BTreeMap<String, String>, dumbbell: &Dumbbell) -> Result<CartesianState, Usage> {
    let spherical =
        ["theta", "phi", "theta-dot", "phi-dot"].iter().any(|k| options.contains_key(*k));
    let cartesian = ["x", "y", "z", "vx", "vy", "vz"].iter().any(|k| options.contains_key(*k));
    let r1 = dumbbell.r1();
    match (spherical, cartesian) {
        (true, true) => {
            Err(Usage("give the start either as --theta/--phi or as --x/--y, not both".into()))
        }
        (false, false) => Err(Usage(
            "a start is required: --theta TH --phi PH, or --x X --y Y (see --help)".into(),
        )),
        (true, false) => {
            let attitude = Attitude::new(
                required(options, "theta", "with the spherical start")?,
                required(options, "phi", "with the spherical start")?,
                number_or(options, "theta-dot", 0.0)?,
                number_or(options, "phi-dot", 0.0)?,
            )?;
            Ok(attitude.to_cartesian(dumbbell))
        }
        (false, true) => {
            let x = required(options, "x", "with the Cartesian start")?;
            let y = required(options, "y", "with the Cartesian start")?;
            let (vx, vy) = (number_or(options, "vx", 0.0)?, number_or(options, "vy", 0.0)?);
            let z = match number(options, "z")? {
                Some(z) => z,
                None => {
                    let z2 = r1 * r1 - x * x - y * y;
                    if z2.is_nan() || z2 < 0.0 {
                        return Err(Usage(format!(
                            "x² + y² = {} m² exceeds r1² = {} m²: the point ({x}, {y}) is outside the sphere of radius r1 = {r1} m",
                            x * x + y * y,
                            r1 * r1
                        )));
                    }
                    z2.sqrt()
                }
            };
            let vz = match number(options, "vz")? {
                Some(vz) => vz,
                None if z != 0.0 => 0.0 - (x * vx + y * vy) / z,
                None if x * vx + y * vy == 0.0 => 0.0,
                None => {
                    return Err(Usage(
                        "on the equator z = 0 the tangent condition does not fix vz: give --vz"
                            .into(),
                    ));
                }
            };
            Ok(CartesianState::new(Vector3::new(x, y, z), Vector3::new(vx, vy, vz), r1)?)
        }
    }
}

fn csv(trajectory: &Trajectory) -> String {
    let mut out = String::from("t,x,y,z,vx,vy,vz,theta,phi,tension,jacobi\n");
    for s in &trajectory.samples {
        let row = [
            s.t,
            s.position.x,
            s.position.y,
            s.position.z,
            s.velocity.x,
            s.velocity.y,
            s.velocity.z,
            s.theta,
            s.phi,
            s.tension,
            s.integral,
        ];
        out.push_str(&row.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(","));
        out.push('\n');
    }
    out
}

fn trace_svg(trajectory: &Trajectory, r1: f64) -> String {
    let xy: Vec<(f64, f64)> =
        trajectory.samples.iter().map(|s| (s.position.x, s.position.y)).collect();
    let extent =
        xy.iter().fold(0.0f64, |m, p| m.max(p.0.abs()).max(p.1.abs())).max(1e-3 * r1) * 1.15;
    let mut p = Plot::orbit(
        (-extent, extent),
        (-extent, extent),
        "x [m] (out of the orbit plane)",
        "y [m] (along the orbit)",
    );
    p.lines.push(Line::new(xy.clone(), BLUE).width(1.5).label("m1 seen from above"));
    let (first, last) = (xy[0], xy[xy.len() - 1]);
    p.dots.push(Dot { at: first, label: "t = 0".into(), color: GREY });
    p.dots.push(Dot {
        at: last,
        label: format!("t = {} s", plot::tick(trajectory.samples[xy.len() - 1].t)),
        color: VERMILLION,
    });
    plot::render(
        &p,
        "x–y trace of mass m1",
        "The path of mass m1 seen from above the satellite, in the plane x–y of Frame S.",
    )
}

fn run(args: &[String]) -> Result<(String, Option<(String, String)>), Usage> {
    let options = parse_args(args)?;
    let dumbbell = Dumbbell::new(
        number_or(&options, "m1", 1.0)?,
        number_or(&options, "m2", 1.0)?,
        number_or(&options, "r1", 10.0)?,
    )?;
    let omega = number_or(&options, "omega", 1.0)?;
    let model: Box<dyn Model> = match options.get("model").map(String::as_str).unwrap_or("far") {
        "far" => Box::new(FarModel::new(dumbbell, Orbit::from_rate(omega)?)),
        "exact" => {
            let b = required(&options, "b", "by --model exact (the orbit radius, m)")?;
            if b <= dumbbell.stick_length() {
                return Err(Usage(format!(
                    "--b {b} must exceed the stick length r1 + r2 = {} m",
                    dumbbell.stick_length()
                )));
            }
            Box::new(ExactModel::new(dumbbell, Orbit::new(b, omega)?))
        }
        other => return Err(Usage(format!("--model must be far or exact, got '{other}'"))),
    };
    if options.contains_key("b")
        && !matches!(options.get("model").map(String::as_str), Some("exact"))
    {
        return Err(Usage("--b is only used by --model exact".into()));
    }
    let start = start(&options, &dumbbell)?;
    let t_end = required(&options, "t-end", "(the end time, s)")?;
    let dt = required(&options, "dt", "(the output interval, s)")?;
    let times = sample_times(t_end, dt)?;
    let trajectory = simulate(
        model.as_ref(),
        &start,
        &times,
        &Options::with_tolerance(number_or(&options, "rtol", 1e-10)?)?,
    )?;
    let svg = options.get("svg").map(|file| (file.clone(), trace_svg(&trajectory, dumbbell.r1())));
    Ok((csv(&trajectory), svg))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        print!("{HELP}");
        return ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok((table, svg)) => {
            if let Some((file, contents)) = svg
                && let Err(e) = std::fs::write(&file, contents)
            {
                eprintln!("simulate: cannot write --svg {file}: {e}");
                return ExitCode::from(2);
            }
            print!("{table}");
            ExitCode::SUCCESS
        }
        Err(Usage(message)) => {
            eprintln!("simulate: {message}\n(run with --help for the options)");
            ExitCode::from(2)
        }
    }
}
