//! Numbers in prose cannot go stale: every number that the README, the docs or an example's
//! comments quote about a shipped example carries a marker naming the example, the place of
//! the number in that example's stored result (`tests/fixtures/results/<example>.json`, the
//! `check --format json` document that `example_results.rs` holds to the code) and the
//! decimals it is printed with. This test reads every marker and compares the printed number
//! with the stored value rounded to those decimals, so a change that moves a result and is
//! blessed fails here until the prose says the new number.
//!
//! Marker: `<!-- n: EXAMPLE PATH DECIMALS -->` directly after the number (in an example's own
//! comments EXAMPLE may be `.`, the file itself). PATH is `/`-separated; on an array a segment
//! picks the element whose `id` is that segment, or the element at that index.

use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files whose prose quotes results: the README, the docs and every example.
fn quoting_files() -> Vec<PathBuf> {
    let mut v = vec![root().join("README.md")];
    for dir in ["docs", "examples", "rules"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "md" || x == "yaml") {
                v.push(p);
            }
        }
    }
    v.sort();
    v
}

/// (line, number as printed, example, path, decimals) of every marker in `text`.
fn markers(text: &str) -> Vec<(usize, String, String, String, usize)> {
    let mut out = vec![];
    for (n, line) in text.lines().enumerate() {
        let mut rest = line;
        while let Some(i) = rest.find("<!-- n: ") {
            let before = &rest[..i];
            let number: String = before
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '−' | ' '))
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect::<String>()
                .trim()
                .to_string();
            let after = &rest[i + "<!-- n: ".len()..];
            let end = after.find("-->").expect("a marker ends with -->");
            let fields: Vec<&str> = after[..end].split_whitespace().collect();
            assert_eq!(
                fields.len(),
                3,
                "line {}: marker `{}`",
                n + 1,
                &after[..end]
            );
            out.push((
                n + 1,
                number,
                fields[0].to_string(),
                fields[1].to_string(),
                fields[2].parse().expect("decimals"),
            ));
            rest = &after[end..];
        }
    }
    out
}

fn lookup<'a>(doc: &'a Value, path: &str) -> Option<&'a Value> {
    let mut v = doc;
    for seg in path.split('/') {
        v = match v {
            Value::Array(a) => a
                .iter()
                .find(|e| e["id"].as_str() == Some(seg))
                .or_else(|| seg.parse::<usize>().ok().and_then(|i| a.get(i)))?,
            Value::Object(o) => o.get(seg)?,
            _ => return None,
        };
    }
    Some(v)
}

fn stored(example: &str) -> Value {
    let p = root()
        .join("tests/fixtures/results")
        .join(format!("{example}.json"));
    serde_json::from_str(
        &std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
    )
    .unwrap()
}

fn example_of(file: &Path, named: &str) -> String {
    if named == "." {
        file.file_stem().unwrap().to_string_lossy().into_owned()
    } else {
        named.to_string()
    }
}

#[test]
fn every_marked_number_is_the_stored_result_at_its_printed_precision() {
    let mut count = 0;
    let mut wrong = vec![];
    for file in quoting_files() {
        let text = std::fs::read_to_string(&file).unwrap();
        for (line, printed, example, path, decimals) in markers(&text) {
            count += 1;
            let example = example_of(&file, &example);
            let doc = stored(&example);
            let Some(value) = lookup(&doc, &path).and_then(Value::as_f64) else {
                wrong.push(format!(
                    "{}:{line}: {example} has no number at {path}",
                    file.display()
                ));
                continue;
            };
            let expected = format!("{value:.decimals$}");
            let printed = printed.replace([' ', ' '], "").replace('−', "-");
            if printed != expected {
                wrong.push(format!(
                    "{}:{line}: prints {printed}, {example} {path} is {expected} ({value})",
                    file.display()
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "stale numbers:\n{}", wrong.join("\n"));
    assert!(count >= 10, "only {count} marked numbers");
}

#[test]
fn a_marker_reads_the_number_just_before_it() {
    let m = markers(
        "a DAF of 1.123<!-- n: x checks/SHM-DAF/value 3 --> and −3 877<!-- n: y a/0 0 -->.",
    );
    assert_eq!(m.len(), 2);
    assert_eq!((m[0].1.as_str(), m[0].4), ("1.123", 3));
    assert_eq!(m[1].1, "−3 877");
    let doc: Value = serde_json::json!({"checks": [{"id": "SHM-DAF", "value": 1.1234}]});
    assert_eq!(
        lookup(&doc, "checks/SHM-DAF/value").and_then(Value::as_f64),
        Some(1.1234)
    );
    assert_eq!(
        lookup(&doc, "checks/0/id").and_then(Value::as_str),
        Some("SHM-DAF")
    );
    assert!(lookup(&doc, "checks/EN-ACC/value").is_none());
}

/// The README's terminal transcript of `check` is what the command prints today on the
/// quick start's example, line for line (a code block cannot carry markers).
#[test]
fn the_readme_transcript_of_check_is_the_output() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let example = "examples/shanghai-double-span-n8.yaml";
    assert!(
        readme.contains(&format!("report {example}")),
        "the quick start runs {example}"
    );
    let intro = "`cargo run -- check FILE` prints";
    let after = &readme[readme.find(intro).expect("the transcript's introduction")..];
    let start = after.find("```\n").expect("a code block") + 4;
    let block = &after[start..start + after[start..].find("```").expect("its end")];
    let out = crate::support::guideway(&["check", root().join(example).to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let printed = String::from_utf8(out.stdout).unwrap();
    assert_eq!(block, printed, "the README's transcript is stale");
}
