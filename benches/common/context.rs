//! What a bench figure was measured on: the checkout's commit and the machine's load, printed
//! beside the figures, since on a shared 2-core VM the same code runs up to twice as slow when
//! other work runs (docs/performance.md, "How to measure").

use std::path::PathBuf;
use std::process::Command;

/// The 1, 5 and 15 minute load averages, from /proc/loadavg.
pub fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The output of `git args` in the repository, trimmed, if git ran.
fn git(args: &[&str]) -> Option<String> {
    Command::new("git")
        .args(args)
        .current_dir(root())
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

/// The checkout's commit, and whether tracked files differ from it.
pub fn commit() -> String {
    let head = git(&["rev-parse", "--short", "HEAD"]).unwrap_or_else(|| "unknown".into());
    match git(&["status", "--porcelain", "--untracked-files=no"]) {
        Some(s) if !s.is_empty() => format!("{head} with local changes"),
        _ => head,
    }
}

/// One line naming the commit and the load average, for the top of a bench's output.
pub fn banner(bench: &str) -> String {
    format!(
        "{bench}: commit {}, load average {} (1, 5, 15 min)",
        commit(),
        load_average()
    )
}
