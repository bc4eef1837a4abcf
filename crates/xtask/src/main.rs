//! Build and test automation for the book, run as `cargo xtask <command>` from anywhere in
//! the repository (the alias lives in `.cargo/config.toml`).
//!
//! - `cargo xtask book`: render every figure afresh, then build the HTML book into
//!   `target/book` (installing mdbook and mdbook-katex first if they are missing).
//! - `cargo xtask test`: every test: the workspace's cargo tests (figure freshness
//!   included), `mdbook test` with the companion crate linked, and a check of the built HTML
//!   (links, anchors, images, nothing loaded from the network).
//! - `cargo xtask figures`: render the figures only.
//! - `cargo xtask snippets [CHAPTER]`: `mdbook test` alone (one chapter, by its title, if
//!   given), with the companion crate linked: the quick loop while writing a chapter.
//! - `cargo xtask screenshots [PAGE…]`: headless-Chromium screenshots of built pages, light
//!   and dark, desktop and phone width, into `target/screenshots`.

mod html_check;
mod tools;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

type Result<T> = std::result::Result<T, String>;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    let outcome = match args.first().map(String::as_str) {
        Some("book") => build_book(&root),
        Some("test") => test_everything(&root),
        Some("figures") => render_figures(&root),
        Some("snippets") => test_snippets(&root, args.get(1)),
        Some("screenshots") => screenshots(&root, &args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask <book | test | figures | snippets [CHAPTER] | screenshots [PAGE…]>"
            );
            return ExitCode::from(2);
        }
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The repository root: two levels above this crate's manifest.
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("crates/xtask is two levels deep")
        .to_path_buf()
}

/// Runs a command to completion, failing with its description if it fails.
fn run(command: &mut Command) -> Result<()> {
    let description = format!("{command:?}");
    let status = command.status().map_err(|e| format!("could not start {description}: {e}"))?;
    if status.success() { Ok(()) } else { Err(format!("{description} failed with {status}")) }
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

fn step(name: &str) -> Instant {
    eprintln!("\n== {name}");
    Instant::now()
}

fn done(start: Instant) {
    eprintln!("   ({:.1} s)", start.elapsed().as_secs_f64());
}

fn render_figures(root: &Path) -> Result<()> {
    let t = step("rendering the figures into book/figures");
    run(cargo().current_dir(root).args([
        "run",
        "--release",
        "--quiet",
        "-p",
        "dumbbell-figures",
        "--bin",
        "render-figures",
        "--",
        "book/figures",
    ]))?;
    done(t);
    Ok(())
}

fn build_book(root: &Path) -> Result<()> {
    let tools = tools::ensure(root)?;
    render_figures(root)?;
    let t = step("building the book into target/book");
    run(tools.mdbook(root).arg("build"))?;
    done(t);
    eprintln!(
        "\nThe book is at {}; open it in a browser, or serve it with",
        root.join("target/book/index.html").display()
    );
    eprintln!(
        "  python3 -m http.server --directory target/book 8000   (then http://localhost:8000)"
    );
    Ok(())
}

fn test_everything(root: &Path) -> Result<()> {
    let tools = tools::ensure(root)?;

    let t = step("cargo test --workspace (physics, numerics, figure freshness)");
    run(cargo().current_dir(root).args(["test", "--workspace", "--quiet"]))?;
    done(t);

    let t = step("mdbook test, with the companion crate linked");
    let link_dir = link_folder(root)?;
    let outcome = run(tools.mdbook(root).arg("test").arg("-L").arg(&link_dir));
    let _ = std::fs::remove_dir_all(&link_dir);
    outcome?;
    done(t);

    let t = step("mdbook build and a check of the HTML: links, anchors, images, no network");
    run(tools.mdbook(root).arg("build"))?;
    let report = html_check::check(&root.join("target/book"))?;
    eprintln!("   {report}");
    done(t);
    eprintln!("\nAll tests passed.");
    Ok(())
}

fn test_snippets(root: &Path, chapter: Option<&String>) -> Result<()> {
    let tools = tools::ensure(root)?;
    let t = step("mdbook test, with the companion crate linked");
    let link_dir = link_folder(root)?;
    let mut command = tools.mdbook(root);
    command.arg("test").arg("-L").arg(&link_dir);
    if let Some(chapter) = chapter {
        command.arg("--chapter").arg(chapter);
    }
    let outcome = run(&mut command);
    let _ = std::fs::remove_dir_all(&link_dir);
    outcome?;
    done(t);
    Ok(())
}

/// A folder holding exactly the rlibs of the companion crate and its dependencies, for
/// `mdbook test -L`. Pointing `-L` at target/debug/deps instead breaks as soon as a second
/// build (clippy, doc, another feature set) leaves a second `libdumbbell-*.rlib` there:
/// rustdoc then fails with E0464, "multiple candidates for rlib dependency".
fn link_folder(root: &Path) -> Result<PathBuf> {
    let output = cargo()
        .current_dir(root)
        .args(["build", "--quiet", "-p", "dumbbell", "--message-format=json-render-diagnostics"])
        .output()
        .map_err(|e| format!("could not run cargo build: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "cargo build -p dumbbell failed:\n{}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    // One folder per run, so that two runs at once cannot pull it from under each other.
    let dir = root.join(format!("target/mdbook-test-deps/{}", std::process::id()));
    if dir.exists() {
        std::fs::remove_dir_all(&dir)
            .map_err(|e| format!("could not empty {}: {e}", dir.display()))?;
    }
    std::fs::create_dir_all(&dir)
        .map_err(|e| format!("could not create {}: {e}", dir.display()))?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let mut linked = 0;
    for line in stdout.lines().filter(|l| l.contains("\"reason\":\"compiler-artifact\"")) {
        for file in json_string_array(line, "filenames") {
            let path = PathBuf::from(&file);
            if matches!(path.extension().and_then(|e| e.to_str()), Some("rlib" | "so")) {
                let target = dir.join(path.file_name().expect("an artifact has a file name"));
                std::fs::hard_link(&path, &target)
                    .or_else(|_| std::fs::copy(&path, &target).map(|_| ()))
                    .map_err(|e| format!("could not link {}: {e}", path.display()))?;
                linked += 1;
            }
        }
    }
    if linked == 0 {
        return Err("cargo reported no rlib artifacts for the companion crate".into());
    }
    Ok(dir)
}

/// The strings of the JSON array `"key":[…]` in one line of cargo's JSON messages.
fn json_string_array(line: &str, key: &str) -> Vec<String> {
    let Some(start) = line.find(&format!("\"{key}\":[")) else { return vec![] };
    let mut chars = line[start + key.len() + 4..].chars();
    let (mut items, mut current, mut in_string) = (vec![], String::new(), false);
    while let Some(c) = chars.next() {
        match (in_string, c) {
            (false, ']') => break,
            (false, '"') => in_string = true,
            (true, '"') => {
                items.push(std::mem::take(&mut current));
                in_string = false;
            }
            (true, '\\') => match chars.next() {
                Some('n') => current.push('\n'),
                Some('t') => current.push('\t'),
                Some(other) => current.push(other),
                None => break,
            },
            (true, c) => current.push(c),
            _ => {}
        }
    }
    items
}

fn screenshots(root: &Path, pages: &[String]) -> Result<()> {
    let chromium = ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|c| Command::new(c).arg("--version").output().is_ok_and(|o| o.status.success()))
        .ok_or("no Chromium found: install Debian's `chromium` package")?;
    let book = root.join("target/book");
    if !book.join("index.html").exists() {
        return Err("no built book: run `cargo xtask book` first".into());
    }
    let default_pages = ["introduction.html".to_string()];
    let pages = if pages.is_empty() { &default_pages[..] } else { pages };
    let out = root.join("target/screenshots");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    for page in pages {
        // mdBook picks its dark theme (navy) when the browser prefers a dark colour scheme.
        for (theme, width) in [("light", 1280), ("dark", 1280), ("light", 400), ("dark", 400)] {
            let name =
                format!("{}-{theme}-{width}.png", page.trim_end_matches(".html").replace('/', "_"));
            let url = format!("file://{}", book.join(page).display());
            let profile =
                std::env::temp_dir().join(format!("xtask-chromium-{}", std::process::id()));
            let mut chrome = Command::new(chromium);
            if theme == "dark" {
                chrome.arg("--force-dark-mode");
            }
            run(chrome.args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--hide-scrollbars",
                &format!("--user-data-dir={}", profile.display()),
                &format!("--window-size={width},{}", if width < 600 { 2400 } else { 3000 }),
                &format!("--screenshot={}", out.join(&name).display()),
                &url,
            ]))?;
            eprintln!("   {}", out.join(&name).display());
        }
    }
    Ok(())
}
