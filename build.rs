//! Records the source revision guideway is built from, for the reports' document control:
//! `git rev-parse HEAD`, with `-dirty` when tracked files differ from it, in the compile-time
//! variable GUIDEWAY_BUILD_REVISION. Without git or a repository (a crate tarball) it is
//! "unknown"; the build never fails for it. It reruns only when HEAD, the branch it points to
//! or the index change, not on every build. Git is run without optional locks: a plain
//! `git status` refreshes and rewrites the index it reads, and since the index is watched,
//! that rewrite made the next `cargo` command rebuild guideway with no source change.

use std::path::PathBuf;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .arg("--no-optional-locks")
        .args(args)
        .env("GIT_OPTIONAL_LOCKS", "0")
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    Some(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let revision = match git(&["rev-parse", "HEAD"]) {
        Some(head) if !head.is_empty() => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"])
                .map(|s| !s.is_empty())
                .unwrap_or(false);
            if dirty { format!("{head}-dirty") } else { head }
        }
        _ => "unknown".to_string(),
    };
    // Rerun when HEAD moves: the HEAD file, the ref it names and the index (for the dirty
    // flag), each only if it exists (a missing path would make cargo rerun every build).
    let mut watch: Vec<PathBuf> = vec![];
    if let Some(dir) = git(&["rev-parse", "--git-dir"]) {
        let dir = PathBuf::from(dir);
        watch.push(dir.join("HEAD"));
        watch.push(dir.join("index"));
        if let (Some(common), Some(name)) = (
            git(&["rev-parse", "--git-common-dir"]),
            git(&["symbolic-ref", "-q", "HEAD"]),
        ) {
            watch.push(PathBuf::from(&common).join(name));
            watch.push(PathBuf::from(common).join("packed-refs"));
        }
    }
    for p in watch.iter().filter(|p| p.exists()) {
        println!("cargo:rerun-if-changed={}", p.display());
    }
    println!("cargo:rustc-env=GUIDEWAY_BUILD_REVISION={revision}");
}
