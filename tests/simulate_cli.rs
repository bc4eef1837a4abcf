//! The `simulate` example as a user meets it: its CSV, its help, and its refusals.

use std::process::{Command, Output};

/// The example binary, built by `cargo test` beside this test's own executable.
fn simulate(args: &[&str]) -> Output {
    let mut dir = std::env::current_exe().unwrap();
    dir.pop();
    if dir.ends_with("deps") {
        dir.pop();
    }
    let exe = dir.join("examples").join(format!("simulate{}", std::env::consts::EXE_SUFFIX));
    Command::new(&exe)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", exe.display()))
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn it_prints_one_row_per_output_time_with_the_documented_header() {
    let o = simulate(&["--x", "0", "--y", "1", "--t-end", "1.8", "--dt", "0.1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "t,x,y,z,vx,vy,vz,theta,phi,tension,jacobi");
    assert_eq!(lines.len(), 1 + 19);
    let last: Vec<f64> = lines[19].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last.len(), 11);
    assert!((last[0] - 1.8).abs() < 1e-15);
    // Near half the in-plane period (1.8184 s): m1 is close to y = −1 m, still at x = 0.
    assert_eq!(last[1], 0.0);
    assert!((last[2] + 1.0).abs() < 0.01, "{}", last[2]);
    // The Jacobi integral ½ω²(x² − 3z²) = −148.5 J/kg at the start, and constant.
    assert!((last[10] + 148.5).abs() < 1e-8);
}

#[test]
fn a_spherical_start_and_the_exact_model_work() {
    let o = simulate(&[
        "--model", "exact", "--b", "1000", "--theta", "0.2", "--phi", "0", "--t-end", "1", "--dt",
        "0.5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().count(), 4);
}

#[test]
fn it_writes_the_trace_as_svg_when_asked() {
    let file = std::env::temp_dir().join(format!("simulate-test-{}.svg", std::process::id()));
    let o = simulate(&[
        "--x",
        "0",
        "--y",
        "0",
        "--vx",
        "10",
        "--vy",
        "10",
        "--t-end",
        "5",
        "--dt",
        "0.05",
        "--svg",
        file.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&file).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("<title>"));
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn help_describes_every_option() {
    let o = simulate(&["--help"]);
    assert!(o.status.success());
    let help = stdout(&o);
    for option in [
        "--r1",
        "--omega",
        "--m1",
        "--m2",
        "--model",
        "--b",
        "--theta",
        "--phi",
        "--theta-dot",
        "--phi-dot",
        "--x",
        "--y",
        "--z",
        "--vx",
        "--vy",
        "--vz",
        "--t-end",
        "--dt",
        "--rtol",
        "--svg",
    ] {
        assert!(help.contains(option), "help lacks {option}");
    }
}

/// Exit status 2, nothing on stdout, and a message on stderr containing `needle`.
fn refused(args: &[&str], needle: &str) {
    let o = simulate(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}");
    assert!(o.stdout.is_empty(), "{args:?} printed {}", stdout(&o));
    assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
}

#[test]
fn bad_arguments_are_refused_with_a_useful_message() {
    let tail = ["--t-end", "1", "--dt", "0.1"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        extra.iter().chain(tail.iter()).copied().collect()
    };
    refused(&with(&["--x", "0", "--y", "11"]), "outside the sphere");
    refused(&with(&["--x", "0", "--y", "1", "--z", "9"]), "must lie on the sphere");
    refused(&with(&["--x", "0", "--y", "1", "--vz", "1"]), "tangent");
    refused(&with(&["--theta", "0.2", "--x", "1"]), "not both");
    refused(&with(&["--theta", "0.2"]), "--phi is required");
    refused(&with(&[]), "a start is required");
    refused(&with(&["--x", "0", "--y", "1", "--model", "exact"]), "--b is required");
    refused(&with(&["--x", "0", "--y", "1", "--model", "near"]), "far or exact");
    refused(&with(&["--x", "0", "--y", "1", "--m1", "-2"]), "m1");
    refused(&with(&["--x", "0", "--y", "1", "--rtol", "1e-20"]), "rtol");
    refused(&with(&["--x", "abc", "--y", "1"]), "must be a number");
    refused(&with(&["--x", "0", "--y", "1", "--speed", "3"]), "unknown option --speed");
    refused(&["--x", "0", "--y", "1", "--t-end", "1"], "--dt is required");
    refused(&with(&["--x", "0", "--y", "1", "--x", "2"]), "given twice");
}
