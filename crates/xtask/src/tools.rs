//! The two tools the book needs beyond the Rust toolchain, pinned, installed with
//! `cargo install --locked` only when the right version is missing.

use super::{Result, cargo, done, run, step};
use std::path::{Path, PathBuf};
use std::process::Command;

/// (crate, version, binary): mdBook itself and the KaTeX preprocessor that renders the
/// maths at build time (so the book loads nothing from the network).
const PINNED: [(&str, &str, &str); 2] =
    [("mdbook", "0.5.4", "mdbook"), ("mdbook-katex", "0.10.0", "mdbook-katex")];

/// Where the tools were found.
pub struct Tools {
    bin_dirs: Vec<PathBuf>,
    mdbook: PathBuf,
}

impl Tools {
    /// A `mdbook` command run at the repository root, with the preprocessors on its PATH.
    pub fn mdbook(&self, root: &Path) -> Command {
        let mut command = Command::new(&self.mdbook);
        let path = std::env::var_os("PATH").unwrap_or_default();
        let dirs = self.bin_dirs.iter().cloned().chain(std::env::split_paths(&path));
        command.current_dir(root).env("PATH", std::env::join_paths(dirs).expect("paths join"));
        command
    }
}

fn cargo_bin() -> PathBuf {
    std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .unwrap_or_else(|| PathBuf::from(".cargo"))
        .join("bin")
}

/// The path of `binary` at `version`, looking in cargo's bin folder, then on PATH.
fn find(binary: &str, version: &str) -> Option<PathBuf> {
    let candidates =
        std::iter::once(cargo_bin().join(binary)).chain(std::iter::once(PathBuf::from(binary)));
    candidates.into_iter().find(|candidate| {
        Command::new(candidate).arg("--version").output().is_ok_and(|o| {
            o.status.success() && String::from_utf8_lossy(&o.stdout).contains(version)
        })
    })
}

/// Finds each pinned tool, installing it (a few minutes each, once) if it is missing.
pub fn ensure(_root: &Path) -> Result<Tools> {
    let mut found = vec![];
    for (krate, version, binary) in PINNED {
        let path = match find(binary, version) {
            Some(path) => path,
            None => {
                let t = step(&format!(
                    "installing {krate} {version} (not found; this takes a few minutes, once)"
                ));
                run(cargo().args(["install", krate, "--version", version, "--locked"]))?;
                done(t);
                find(binary, version)
                    .ok_or(format!("{binary} {version} still not found after cargo install"))?
            }
        };
        found.push(path);
    }
    let bin_dirs = found
        .iter()
        .filter_map(|p| p.parent().map(Path::to_path_buf))
        .filter(|d| !d.as_os_str().is_empty())
        .collect();
    Ok(Tools { bin_dirs, mdbook: found[0].clone() })
}
