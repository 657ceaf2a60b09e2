//! Hostile and broken inputs (issue 14): one case table per class of fault, each asserting the
//! promise itself: the documented exit code (never 101, a panic, or an abort), inputs left as
//! they were, nothing replaced on error, errors located by file:line:column and field path,
//! and nothing raw (ESC, BEL, U+202E) on the terminal. Hangs and blow-ups are asserted by
//! their refusal, which comes from the file check or from validation before any analysis;
//! every run has a time guard so that a regression fails instead of hanging the suite.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A design that checks in well under a second.
const DESIGN: &str = "project:
  name: Hostile input base
bridge:
  spans: [25 m]
  mass: 18 t/m
  f1: 2.09 Hz
  damping: 2 %
train:
  name: One force
  forces:
    - {offset: 0 m, load: 690 kN}
speeds:
  design: 505 km/h
  sweep: {from: 300 km/h, to: 620 km/h, step: 20 km/h}
rules: shanghai-hsm
";

struct Run {
    code: i32,
    stdout: Vec<u8>,
    stderr: String,
}

/// Runs guideway in `dir`; fails the test (and kills the run) after 60 s.
fn run_in(dir: &Path, args: &[&str]) -> Run {
    let out = dir.join(".stdout");
    let err = dir.join(".stderr");
    let mut child = crate::support::guideway_command()
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("run guideway");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("guideway {args:?} did not finish within 60 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let stdout = std::fs::read(&out).unwrap();
    let stderr = String::from_utf8_lossy(&std::fs::read(&err).unwrap()).into_owned();
    let _ = std::fs::remove_file(out);
    let _ = std::fs::remove_file(err);
    let code = status
        .code()
        .unwrap_or_else(|| panic!("{args:?}: killed by a signal: {stderr}"));
    assert_ne!(code, 101, "{args:?} panicked: {stderr}");
    assert!(
        !stderr.contains(['\u{1b}', '\u{7}', '\u{202e}']),
        "{args:?}: raw control or bidi character on stderr: {stderr:?}"
    );
    Run {
        code,
        stdout,
        stderr,
    }
}

fn folder() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Every file in `dir` (hidden ones included) with its bytes, for "nothing changed" checks.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .filter(|e| e.file_type().unwrap().is_file())
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

fn mkfifo(p: &Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo {}", p.display());
}

// Class 2: the atomic rename never replaces a special file or a link.
#[test]
fn outputs_through_links_and_devices_keep_them() {
    let d = folder();
    let dir = d.path();
    write(dir, "d.yaml", DESIGN);
    write(dir, "real.json", "old");
    std::os::unix::fs::symlink(dir.join("real.json"), dir.join("to-real.json")).unwrap();
    std::os::unix::fs::symlink("/dev/null", dir.join("to-null")).unwrap();
    std::fs::create_dir(dir.join("a-folder")).unwrap();
    // (output, expected exit code, the path that must still be a link)
    let cases: &[(&str, &[i32], Option<&str>)] = &[
        ("to-real.json", &[0, 1], Some("to-real.json")),
        ("to-null", &[0, 1], Some("to-null")),
        ("/dev/null", &[0, 1], None),
        ("a-folder", &[3], None),
    ];
    for (out, codes, link) in cases {
        let r = run_in(dir, &["check", "d.yaml", "--format", "json", "-o", out]);
        assert!(
            codes.contains(&r.code),
            "-o {out}: exit {}: {}",
            r.code,
            r.stderr
        );
        if let Some(l) = link {
            let m = std::fs::symlink_metadata(dir.join(l)).unwrap();
            assert!(
                m.file_type().is_symlink(),
                "-o {out}: the link was replaced"
            );
        }
    }
    let real = std::fs::read_to_string(dir.join("real.json")).unwrap();
    assert!(real.starts_with('{'), "the link's target holds the result");
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device_like()
    );
    // A full device (a copy of /dev/full where the system lets us make one; else the real one,
    // which is never renamed over because it is written in place).
    let full = dir.join("full");
    let made = Command::new("mknod")
        .arg(&full)
        .args(["c", "1", "7"])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    let full = if made {
        full
    } else {
        PathBuf::from("/dev/full")
    };
    if full.exists() {
        let r = run_in(dir, &["check", "d.yaml", "-o", full.to_str().unwrap()]);
        assert_eq!(r.code, 3, "ENOSPC is exit 3: {}", r.stderr);
        assert!(r.stderr.contains("No space left"), "{}", r.stderr);
        let m = std::fs::symlink_metadata(&full).unwrap();
        assert!(!m.is_file(), "the device was replaced by a regular file");
    }
    let hidden: Vec<_> = snapshot(dir)
        .into_iter()
        .filter(|(n, _)| n.ends_with(".tmp"))
        .collect();
    assert!(hidden.is_empty(), "temporaries left: {hidden:?}");
}

trait CharDeviceLike {
    fn is_char_device_like(&self) -> bool;
}
impl CharDeviceLike for std::fs::FileType {
    fn is_char_device_like(&self) -> bool {
        use std::os::unix::fs::FileTypeExt;
        self.is_char_device()
    }
}

// Class 3: a failed run replaces nothing and leaves no temporary.
#[test]
fn a_failed_write_replaces_none_of_the_outputs() {
    let d = folder();
    let dir = d.path();
    write(dir, "d.yaml", DESIGN);
    write(
        dir,
        "b.yaml",
        &DESIGN.replace("Hostile input base", "Variant b"),
    );
    write(dir, "keep.html", "old html");
    std::fs::create_dir(dir.join("in-the-way")).unwrap();
    // Stale temporaries of killed runs (a pid above the kernel's maximum never runs).
    write(dir, ".out.json.4999999.tmp", "half");
    let cases: &[(&[&str], i32, &[&str])] = &[
        (
            &[
                "report",
                "d.yaml",
                "--html",
                "keep.html",
                "--pdf",
                "in-the-way",
                "--json",
                "r.json",
            ],
            3,
            &["r.json"],
        ),
        (
            &[
                "compare",
                "d.yaml",
                "b.yaml",
                "--html",
                "keep.html",
                "-o",
                "in-the-way",
            ],
            3,
            &[],
        ),
    ];
    for (args, code, absent) in cases {
        let before = snapshot(dir);
        let r = run_in(dir, args);
        assert_eq!(r.code, *code, "{args:?}: {}", r.stderr);
        assert!(r.stderr.contains("in-the-way"), "{args:?}: {}", r.stderr);
        assert_eq!(snapshot(dir), before, "{args:?}: a file changed");
        for a in *absent {
            assert!(!dir.join(a).exists(), "{args:?}: {a} was written");
        }
    }
    let r = run_in(
        dir,
        &["check", "d.yaml", "--format", "json", "-o", "out.json"],
    );
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
    assert!(
        !dir.join(".out.json.4999999.tmp").exists(),
        "stale temporary kept"
    );
}

// Class 4: inputs that are not regular files, or too large, are refused before reading.
#[test]
fn fifos_devices_and_huge_files_are_refused_as_inputs() {
    let d = folder();
    let dir = d.path();
    mkfifo(&dir.join("fifo"));
    mkfifo(&dir.join("fifo.yaml"));
    mkfifo(&dir.join("fifo.csv"));
    write(dir, "d.yaml", DESIGN);
    write(
        dir,
        "t.yaml",
        &DESIGN.replace(
            "train:\n  name: One force\n  forces:\n    - {offset: 0 m, load: 690 kN}\n",
            "train: fifo.yaml\n",
        ),
    );
    write(
        dir,
        "h.yaml",
        &format!(
            "{DESIGN}measurements:\n  peaks:\n    - {{speed: 300 km/h, point: 1, deflection: 1 mm, history: fifo.csv}}\n"
        ),
    );
    let big = std::fs::File::create(dir.join("big.yaml")).unwrap();
    big.set_len(9 << 20).unwrap();
    let big_csv = std::fs::File::create(dir.join("big.csv")).unwrap();
    big_csv.set_len(33 << 20).unwrap();
    // (arguments, what the message says)
    let cases: &[(&[&str], &str)] = &[
        (&["check", "fifo"], "FIFO"),
        (&["check", "d.yaml", "--rules", "fifo"], "FIFO"),
        (&["check", "t.yaml"], "FIFO"),
        (&["report", "h.yaml", "--out-dir", "out"], "FIFO"),
        (&["identify", "fifo"], "FIFO"),
        (&["check", "d.yaml", "--baseline", "fifo"], "FIFO"),
        (&["compare", "fifo"], "FIFO"),
        (&["check", "/dev/zero"], "a device"),
        (&["identify", "/dev/zero"], "a device"),
        (&["check", "big.yaml"], "larger than 8 MiB"),
        (&["identify", "big.csv"], "larger than 32 MiB"),
        (&["check", "."], "a folder"),
    ];
    for (args, says) in cases {
        let r = run_in(dir, args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains(says),
            "{args:?} should say {says}: {}",
            r.stderr
        );
    }
    assert!(!dir.join("out").join("h.html").exists());
}

/// The design with `field: value` lines replaced (by exact old line).
fn design_with(replace: &[(&str, &str)]) -> String {
    let mut s = DESIGN.to_string();
    for (old, new) in replace {
        assert!(s.contains(old), "{old}");
        s = s.replace(old, new);
    }
    s
}

/// Asserts a refusal at validation: exit 2, the file:line: place and the field path.
fn assert_located(dir: &Path, args: &[&str], place: &str, field: &str) -> Run {
    let r = run_in(dir, args);
    assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
    assert!(
        r.stderr.contains(place),
        "{args:?}: no `{place}` in {}",
        r.stderr
    );
    assert!(
        r.stderr.contains(field),
        "{args:?}: no `{field}` in {}",
        r.stderr
    );
    r
}

// Class 5: small inputs that would blow up are refused up front, located.
#[test]
fn counts_and_lengths_are_bounded_before_analysis() {
    let d = folder();
    let dir = d.path();
    let long_name = "x".repeat(1 << 20);
    let points = vec!["12.5 m"; 10_000].join(", ");
    let train_line = "train:\n  name: One force\n  forces:\n    - {offset: 0 m, load: 690 kN}\n";
    // (design text, place, field path, what the message says)
    let cases: Vec<(String, &str, &str, &str)> = vec![
        (
            design_with(&[(train_line, "train: maglev-hsm-1000000x1000\n")]),
            "d.yaml:8:",
            "train",
            "1000000 sections are more than 50",
        ),
        (
            design_with(&[(train_line, "train: maglev-hsm-100000x1000\n")]),
            "d.yaml:8:",
            "train",
            "more than 50",
        ),
        (
            design_with(&[(train_line, "train: maglev-hsm-5x100000\n")]),
            "d.yaml:8:",
            "train",
            "100000 forces per section are more than 64",
        ),
        (
            design_with(&[(
                "  name: Hostile input base",
                &format!("  name: {long_name}"),
            )]),
            "d.yaml:2:",
            "project.name",
            "characters long (at most 200)",
        ),
        (
            design_with(&[(
                "  damping: 2 %\n",
                &format!("  damping: 2 %\n  evaluation_points: [{points}]\n"),
            )]),
            "d.yaml:8:",
            "bridge.evaluation_points",
            "10000 evaluation points are more than 100",
        ),
    ];
    for (text, place, field, says) in &cases {
        write(dir, "d.yaml", text);
        for cmd in ["check", "report"] {
            let r = assert_located(dir, &[cmd, "d.yaml"], place, field);
            assert!(
                r.stderr.contains(says),
                "{cmd}: {says}: {}",
                &r.stderr[..r.stderr.len().min(2000)]
            );
            assert!(
                r.stderr.len() < 8_000,
                "{cmd}: the message echoes the input whole"
            );
            assert!(!dir.join("d.html").exists());
        }
    }
}

// Class 6 (and 8): control and bidirectional characters in names are refused, located; what
// is quoted from inputs on a terminal is sanitised.
#[test]
fn control_characters_in_names_are_refused_and_never_printed_raw() {
    let d = folder();
    let dir = d.path();
    let rules = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/shanghai-hsm.yaml"),
    )
    .unwrap();
    let first_title = rules
        .lines()
        .find(|l| l.starts_with("title:"))
        .expect("the shipped rules have a title")
        .to_string();
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "d.yaml",
            design_with(&[(
                "  name: Hostile input base",
                "  name: \"red \\e[31m alarm \\a\"",
            )]),
            "d.yaml:2:",
            "project.name",
        ),
        (
            "d.yaml",
            design_with(&[("  name: One force", "  name: \"abc\\u202Edef\"")]),
            "d.yaml:9:",
            "train.name",
        ),
        (
            "d.yaml",
            design_with(&[("  name: One force", "  name: \"tab\\tname\"")]),
            "d.yaml:9:",
            "train.name",
        ),
        // Class 8: the names that once broke the report's SVG.
        (
            "d.yaml",
            design_with(&[("  name: One force", "  name: \"a\\x01\\x0b\"")]),
            "d.yaml:9:",
            "train.name",
        ),
        (
            "d.yaml",
            design_with(&[("rules: shanghai-hsm", "rules: r.yaml")]),
            "r.yaml:",
            "title",
        ),
    ];
    write(
        dir,
        "r.yaml",
        &rules.replacen(&first_title, "title: \"bell \\a here\"", 1),
    );
    for (file, text, place, field) in &cases {
        write(dir, file, text);
        for cmd in ["check", "report"] {
            assert_located(dir, &[cmd, file], place, field);
        }
    }
    // A value quoted in an error, a file name and an identify column name: escaped, not raw.
    write(
        dir,
        "d.yaml",
        &design_with(&[(
            "  damping: 2 %",
            "  damping: 2 %\n  type: \"\\e]0;pwned\\a\"",
        )]),
    );
    let r = run_in(dir, &["check", "d.yaml"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("\\u{1b}"), "{}", r.stderr);
    let record = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/records/maglev_300kmh_200hz.csv"),
    )
    .unwrap();
    write(
        dir,
        "rec\u{1b}[2J.csv",
        &record.replace("t,acc", "t,\u{1b}[31macc\u{202e}"),
    );
    let r = run_in(dir, &["identify", "rec\u{1b}[2J.csv"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let out = String::from_utf8_lossy(&r.stdout);
    assert!(!out.contains(['\u{1b}', '\u{202e}']), "{out}");
    assert!(out.contains("\\u{1b}[31macc\\u{202e}"), "{out}");
}

// Class 7: CSV cells that a spreadsheet would run are neutralised; numbers stay numbers.
#[test]
fn csv_text_cells_never_start_a_formula() {
    let d = folder();
    let dir = d.path();
    // (train name as written in YAML, the cell expected in the CSV)
    let cases = [
        (
            "'=HYPERLINK(\"http://x\",\"y\")'",
            "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"",
        ),
        ("'@SUM(A1)'", "'@SUM(A1)"),
        ("'+cmd'", "'+cmd"),
        ("'-2+3'", "'-2+3"),
        ("'-42'", "-42"),
    ];
    for (name, cell) in cases {
        write(
            dir,
            "d.yaml",
            &design_with(&[("  name: One force", &format!("  name: {name}"))]),
        );
        let r = run_in(dir, &["sweep", "d.yaml"]);
        assert_eq!(r.code, 0, "{name}: {}", r.stderr);
        let csv = String::from_utf8_lossy(&r.stdout);
        let row = csv.lines().nth(1).expect("a data row");
        assert!(row.contains(&format!(",{cell},")), "{name}: {row}");
    }
    // The study CSV: a rule code that starts like a formula.
    let rules = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/shanghai-hsm.yaml"),
    )
    .unwrap();
    let code_line = rules
        .lines()
        .find(|l| l.trim_start().starts_with("- code:") || l.trim_start().starts_with("code:"))
        .expect("a check code")
        .to_string();
    let code = code_line.split("code:").nth(1).unwrap().trim().to_string();
    write(
        dir,
        "r.yaml",
        &rules.replacen(&code_line, &code_line.replace(&code, "\"=1+1\""), 1),
    );
    write(dir, "d.yaml", DESIGN);
    let r = run_in(
        dir,
        &[
            "compare",
            "d.yaml",
            "--rules",
            "r.yaml",
            "--study",
            "span=24..25:1",
            "--format",
            "csv",
        ],
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let csv = String::from_utf8_lossy(&r.stdout);
    let header = csv.lines().next().unwrap();
    assert!(header.contains(",'=1+1"), "{header}");
    assert!(!csv.contains(",=1+1"), "{csv}");
}

// Class 9: errors carry their place, never a programmer's hint, never the whole value.
#[test]
fn errors_name_their_file_line_column_and_field() {
    let d = folder();
    let dir = d.path();
    let huge = "9".repeat(1 << 20);
    let mut bad_utf8 = DESIGN.as_bytes().to_vec();
    bad_utf8[DESIGN.find("Hostile").unwrap()] = 0xFF;
    // (file name, bytes, what stderr must say, what it must not say)
    let cases: Vec<(&str, Vec<u8>, &str, &str)> = vec![
        ("utf8.yaml", bad_utf8, "utf8.yaml:2:9:", "from_str_multiple"),
        (
            "multi.yaml",
            format!("{DESIGN}---\n{DESIGN}").into_bytes(),
            "several YAML documents",
            "from_str_multiple",
        ),
        (
            "huge.yaml",
            design_with(&[("  mass: 18 t/m", &format!("  mass: {huge} t/m"))]).into_bytes(),
            "huge.yaml:5:",
            &huge[..1_000],
        ),
    ];
    for (file, bytes, says, never) in &cases {
        std::fs::write(dir.join(file), bytes).unwrap();
        let r = run_in(dir, &["check", file]);
        assert_eq!(
            r.code,
            2,
            "{file}: {}",
            &r.stderr[..r.stderr.len().min(2000)]
        );
        assert!(
            r.stderr.contains(says),
            "{file}: no `{says}` in {}",
            &r.stderr[..r.stderr.len().min(2000)]
        );
        assert!(!r.stderr.contains(never), "{file}: says {never}");
        assert!(
            r.stderr.len() < 8_000,
            "{file}: {} bytes on stderr",
            r.stderr.len()
        );
    }
    // Values that once reached the analysis and came back as "refused" without a place (or
    // hung, for a 1000 km span): now refused at validation with their field.
    let cases = [
        (
            "  spans: [25 m]",
            "  spans: [1e6 m]",
            "v.yaml:4:",
            "bridge.spans[0]",
        ),
        (
            "  spans: [25 m]",
            "  spans: [1e-6 m]",
            "v.yaml:4:",
            "bridge.spans[0]",
        ),
        ("690 kN}", "1e308 kN}", "v.yaml:11:", "train.forces[0].load"),
        (
            "  design: 505 km/h",
            "  design: 1e308 km/h",
            "v.yaml:13:",
            "speeds.design",
        ),
        (
            "  mass: 18 t/m",
            "  mass: 1e308 t/m",
            "v.yaml:5:",
            "bridge.mass",
        ),
        ("  f1: 2.09 Hz", "  f1: 1e9 Hz", "v.yaml:6:", "bridge.f1"),
    ];
    for (old, new, place, field) in cases {
        write(dir, "v.yaml", &design_with(&[(old, new)]));
        let r = assert_located(dir, &["check", "v.yaml"], place, field);
        assert!(
            r.stderr.contains("outside the range"),
            "{new}: {}",
            r.stderr
        );
    }
    // identify: a UTF-8 byte order mark is accepted; repeated time stamps are named as such.
    let record = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/records/maglev_300kmh_200hz.csv"),
    )
    .unwrap();
    write(dir, "bom.csv", &format!("\u{feff}{record}"));
    let r = run_in(dir, &["identify", "bom.csv"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let frozen: String = record
        .lines()
        .map(|l| match l.split_once(',') {
            Some((t, v)) if t.parse::<f64>().is_ok() => format!("1.0,{v}\n"),
            _ => format!("{l}\n"),
        })
        .collect();
    write(dir, "frozen.csv", &frozen);
    let r = run_in(dir, &["identify", "frozen.csv"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("does not advance"), "{}", r.stderr);
    assert!(!r.stderr.contains("where 0 s is expected"), "{}", r.stderr);
}

// Class 11: a closed standard error is not a panic; the exit code stands.
#[test]
fn a_closed_stderr_keeps_the_exit_code() {
    let d = folder();
    let dir = d.path();
    write(dir, "d.yaml", DESIGN);
    write(dir, "bad.yaml", "bridge: [\n");
    let cases: &[(&[&str], &[i32])] = &[
        (&["check", "bad.yaml"], &[2]),
        (&["check", "d.yaml"], &[0, 1]),
        (&["init", "new.yaml"], &[0]),
        (&["check", "missing.yaml"], &[2]),
    ];
    for (args, codes) in cases {
        let mut child = crate::support::guideway_command()
            .args(*args)
            .current_dir(dir)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before guideway writes anything.
        drop(child.stderr.take());
        let start = Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            if start.elapsed() > Duration::from_secs(60) {
                let _ = child.kill();
                panic!("{args:?} hung");
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let code = status.code().expect("an exit code, not a signal");
        assert!(codes.contains(&code), "{args:?}: exit {code}");
    }
}

// Class 1: every file a command reads is an input, and no output may be one (nor two outputs
// one file). Each reproducer of issue 14 is a row; the refusal comes before any work (exit 2)
// and leaves every file in the folder as it was.

/// The one-force train as a trains file.
const TRAINS: &str = "name: One force\nforces:\n  - {offset: 0 m, load: 690 kN}\n";

/// A measured history a design can name (the shipped 200 Hz maglev record).
fn record() -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/records/maglev_300kmh_200hz.csv"),
    )
    .unwrap()
}

/// The base design with a measured peak whose history is `history`.
fn design_with_history(history: &str) -> String {
    format!(
        "{DESIGN}measurements:\n  peaks:\n    - {{speed: 505 km/h, deflection: 1 mm, history: {history}}}\n"
    )
}

#[test]
fn outputs_that_are_inputs_are_refused() {
    let d = folder();
    let dir = d.path();
    let rules = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/shanghai-hsm.yaml"),
    )
    .unwrap();
    write(dir, "a.yaml", DESIGN);
    write(dir, "b.yaml", DESIGN);
    write(dir, "rec.csv", &record());
    write(dir, "r.yaml", &rules);
    // A rules file given on the command line whose name is the default HTML output's.
    write(dir, "a.html", &rules);
    write(dir, "t.yaml", TRAINS);
    write(dir, "base.json", "{}");
    write(dir, "h.csv", &record());
    write(
        dir,
        "dr.yaml",
        &design_with(&[("rules: shanghai-hsm", "rules: r.yaml")]),
    );
    write(
        dir,
        "dt.yaml",
        &design_with(&[(
            "train:\n  name: One force\n  forces:\n    - {offset: 0 m, load: 690 kN}\n",
            "train: t.yaml\n",
        )]),
    );
    write(dir, "dh.yaml", &design_with_history("h.csv"));
    std::fs::create_dir(dir.join("tpl")).unwrap();
    write(dir, "tpl/report.html", "{{ view.design.project }}");
    std::fs::hard_link(dir.join("a.yaml"), dir.join("a-again.yaml")).unwrap();
    std::os::unix::fs::symlink("rec.csv", dir.join("rec-link.svg")).unwrap();
    std::os::unix::fs::symlink("a.yaml", dir.join("a-link.html")).unwrap();
    std::os::unix::fs::symlink("t.yaml", dir.join("t-link.csv")).unwrap();
    const INPUT: &str = "would overwrite the input";
    const TWICE: &str = "are the same file";
    let cases: &[(&[&str], &str)] = &[
        // check: the design, --rules, --baseline and the rules file the design names.
        (&["check", "a.yaml", "-o", "a.yaml"], INPUT),
        (&["check", "a.yaml", "-o", "tpl/../a.yaml"], INPUT),
        (&["check", "dr.yaml", "-o", "r.yaml"], INPUT),
        (
            &["check", "a.yaml", "--rules", "r.yaml", "-o", "r.yaml"],
            INPUT,
        ),
        (
            &[
                "check",
                "a.yaml",
                "--baseline",
                "base.json",
                "-o",
                "base.json",
            ],
            INPUT,
        ),
        (
            &["check", "dh.yaml", "--format", "json", "-o", "h.csv"],
            INPUT,
        ),
        // sweep: the trains file the design names, also through a link.
        (&["sweep", "dt.yaml", "-o", "t.yaml"], INPUT),
        (&["sweep", "dt.yaml", "-o", "t-link.csv"], INPUT),
        // compare: its files, the files they name, their variants' files.
        (&["compare", "a.yaml", "b.yaml", "-o", "a.yaml"], INPUT),
        (&["compare", "a.yaml", "b.yaml", "--html", "b.yaml"], INPUT),
        (
            &["compare", "a.yaml", "b.yaml", "-o", "a-again.yaml"],
            INPUT,
        ),
        (&["compare", "dr.yaml", "b.yaml", "--pdf", "r.yaml"], INPUT),
        (&["compare", "dt.yaml", "b.yaml", "-o", "t.yaml"], INPUT),
        (
            &[
                "compare",
                "dt.yaml",
                "--vary",
                "bridge.spans=[20 m];[25 m]",
                "-o",
                "t.yaml",
            ],
            INPUT,
        ),
        (
            &[
                "compare",
                "dt.yaml",
                "--study",
                "span=20..25:5",
                "-o",
                "t.yaml",
            ],
            INPUT,
        ),
        (&["compare", "dh.yaml", "b.yaml", "--html", "h.csv"], INPUT),
        (
            &[
                "compare", "a.yaml", "b.yaml", "--html", "o.html", "--pdf", "o.html",
            ],
            TWICE,
        ),
        // identify: the record, also through a link.
        (&["identify", "rec.csv", "--plot", "rec.csv"], INPUT),
        (&["identify", "rec.csv", "--plot", "rec-link.svg"], INPUT),
        // report: the design, a history, the default output over a given rules file, the
        // template of --templates, links, and two outputs that are one file (existing or not).
        (&["report", "a.yaml", "--html", "a-again.yaml"], INPUT),
        (&["report", "a.yaml", "--html", "a-link.html"], INPUT),
        (&["report", "dh.yaml", "--html", "h.csv"], INPUT),
        (&["report", "a.yaml", "--rules", "a.html"], INPUT),
        (
            &[
                "report",
                "a.yaml",
                "--templates",
                "tpl",
                "--pdf",
                "tpl/report.html",
            ],
            INPUT,
        ),
        (
            &["report", "a.yaml", "--html", "same", "--pdf", "same"],
            TWICE,
        ),
        (
            &[
                "report",
                "a.yaml",
                "--html",
                "tpl/../new.x",
                "--json",
                "new.x",
            ],
            TWICE,
        ),
        (
            &[
                "report",
                "a.yaml",
                "--html",
                "base.json",
                "--json",
                "base.json",
            ],
            TWICE,
        ),
    ];
    for (args, promise) in cases {
        let before = snapshot(dir);
        let tpl = snapshot(&dir.join("tpl"));
        let r = run_in(dir, args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(r.stderr.contains(promise), "{args:?}: {}", r.stderr);
        assert_eq!(snapshot(dir), before, "{args:?}: a file changed");
        assert_eq!(
            snapshot(&dir.join("tpl")),
            tpl,
            "{args:?}: a template changed"
        );
        assert!(r.stdout.is_empty(), "{args:?}: wrote to standard output");
    }
}

/// A design text, the command, extra arguments, the exit codes allowed and a text standard
/// error must hold.
type PolicyCase<'a> = (String, &'a str, &'a [&'a str], &'a [i32], &'a str);

// Class 10: files a design names stay inside its folder (absolute paths, `../`, links leading
// out are refused, exit 2, before anything of them is read) unless --allow-outside-paths is
// given; an error quotes only a short excerpt of a file it could not parse.
#[test]
fn named_files_stay_in_the_design_folder() {
    let top = folder();
    let outside = top.path();
    let d = outside.join("project");
    let dir = d.as_path();
    std::fs::create_dir_all(dir.join("data")).unwrap();
    let secret = "root:x:0:0:SECRET-FIRST-LINE\n1,2\n";
    write(outside, "secret.csv", secret);
    write(outside, "rec.csv", &record());
    write(outside, "t.yaml", TRAINS);
    write(
        outside,
        "r.yaml",
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/shanghai-hsm.yaml"),
        )
        .unwrap(),
    );
    write(dir, "data/rec.csv", &record());
    std::os::unix::fs::symlink("../rec.csv", dir.join("link.csv")).unwrap();
    let abs_secret = outside.join("secret.csv").display().to_string();
    let abs_trains = outside.join("t.yaml").display().to_string();
    let with_train = |t: &str| {
        design_with(&[(
            "train:\n  name: One force\n  forces:\n    - {offset: 0 m, load: 690 kN}\n",
            &format!("train: {t}\n"),
        )])
    };
    let refused = "outside the design file's folder";
    // (design text, command, extra arguments, expected exit codes, text stderr must hold)
    let cases: Vec<PolicyCase> = vec![
        (
            design_with_history(&abs_secret),
            "check",
            &[],
            &[2],
            refused,
        ),
        (
            design_with_history("../secret.csv"),
            "check",
            &[],
            &[2],
            refused,
        ),
        (
            design_with_history("../rec.csv"),
            "sweep",
            &[],
            &[2],
            refused,
        ),
        (design_with_history("link.csv"), "check", &[], &[2], refused),
        (with_train("../t.yaml"), "check", &[], &[2], refused),
        // A missing file outside is refused alike: whether it exists is not told.
        (
            design_with_history("../missing.csv"),
            "check",
            &[],
            &[2],
            refused,
        ),
        (
            design_with_history("/no-such-folder/x.csv"),
            "check",
            &[],
            &[2],
            refused,
        ),
        (with_train(&abs_trains), "sweep", &[], &[2], refused),
        (with_train("../t.yaml"), "compare", &[], &[2], refused),
        // A variant names files as its base does, under the same policy.
        (
            DESIGN.to_string(),
            "compare",
            &["--vary", "train=../t.yaml;t.yaml"],
            &[2],
            refused,
        ),
        (
            design_with(&[("rules: shanghai-hsm", "rules: ../r.yaml")]),
            "check",
            &[],
            &[2],
            refused,
        ),
        (
            design_with(&[("rules: shanghai-hsm", "rules: ../r.yaml")]),
            "report",
            &[],
            &[2],
            refused,
        ),
        // Inside the folder (a subfolder too), and outside with the flag: read.
        (
            design_with_history("data/rec.csv"),
            "check",
            &[],
            &[0, 1],
            "",
        ),
        (
            design_with_history("../rec.csv"),
            "check",
            &["--allow-outside-paths"],
            &[0, 1],
            "",
        ),
        (
            design_with_history("link.csv"),
            "sweep",
            &["--allow-outside-paths"],
            &[0],
            "",
        ),
        (
            with_train("../t.yaml"),
            "compare",
            &["--allow-outside-paths"],
            &[0, 1],
            "",
        ),
        // Allowed but not a record: the error quotes no more than a short excerpt.
        (
            design_with_history("../secret.csv"),
            "check",
            &["--allow-outside-paths"],
            &[2],
            "history",
        ),
    ];
    for (text, command, extra, codes, holds) in &cases {
        write(dir, "d.yaml", text);
        let before = (snapshot(dir), snapshot(outside));
        let mut args = vec![*command, "d.yaml"];
        args.extend_from_slice(extra);
        let r = run_in(dir, &args);
        let what = format!("{args:?} with\n{text}");
        assert!(
            codes.contains(&r.code),
            "{what}: exit {}: {}",
            r.code,
            r.stderr
        );
        assert!(r.stderr.contains(holds), "{what}: {}", r.stderr);
        // A refused file is never opened; one allowed but unparsable is quoted short (below).
        if *holds == refused {
            assert!(
                !r.stderr.contains("SECRET"),
                "{what}: echoed the file: {}",
                r.stderr
            );
        }
        if r.code == 2 {
            assert!(r.stdout.is_empty(), "{what}: wrote to standard output");
        }
        assert_eq!(
            (snapshot(dir), snapshot(outside)),
            before,
            "{what}: a file changed"
        );
    }
}

/// A record whose header is long is quoted by a short excerpt only, by `identify` and as a
/// design's history.
#[test]
fn a_record_that_does_not_parse_is_quoted_short() {
    let d = folder();
    let dir = d.path();
    let header: Vec<String> = (0..200).map(|i| format!("column_{i:03}")).collect();
    write(dir, "wide.csv", &format!("{}\nx\n", header.join(",")));
    write(dir, "d.yaml", &design_with_history("wide.csv"));
    for args in [&["identify", "wide.csv"][..], &["check", "d.yaml"]] {
        let r = run_in(dir, args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(r.stderr.contains("column_000"), "{args:?}: {}", r.stderr);
        assert!(!r.stderr.contains("column_100"), "{args:?}: {}", r.stderr);
    }
}

/// The template of `--templates` is an input like any other: bounded before it is read.
#[test]
fn a_huge_template_is_refused() {
    let d = folder();
    let dir = d.path();
    write(dir, "a.yaml", DESIGN);
    std::fs::create_dir(dir.join("tpl")).unwrap();
    std::fs::write(dir.join("tpl/report.html"), vec![b' '; (8 << 20) + 1]).unwrap();
    let r = run_in(dir, &["report", "a.yaml", "--templates", "tpl"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("larger than 8 MiB"), "{}", r.stderr);
    assert!(!dir.join("a.html").exists() && !dir.join("a.pdf").exists());
}

// Issue 29: the seven cases of the hostile-input campaign that were not handled as promised,
// one row each: refused at validation where the value can be judged there, located at the
// right file and field; and refusals that can only be judged after validation (the size of
// the load table, the finite-element mesh) located at the design field they follow from,
// naming the others and the rules file's line of a mode cut-off that causes them.
#[test]
fn issue_29_each_refusal_is_located_at_its_file_and_field() {
    let d = folder();
    let dir = d.path();
    let shanghai = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/shanghai-hsm.yaml"),
    )
    .unwrap();
    let with_cutoff = |cutoff: &str| {
        shanghai.replacen(
            "checks:",
            &format!("analysis:\n  mode_cutoff: {cutoff}\nchecks:"),
            1,
        )
    };
    let cutoff_line = with_cutoff("x")
        .lines()
        .position(|l| l.contains("mode_cutoff"))
        .unwrap()
        + 1;
    write(dir, "r-huge-cutoff.yaml", &with_cutoff("1e9"));
    write(dir, "r-cutoff.yaml", &with_cutoff("1000 Hz"));
    write(
        dir,
        "r-broken.yaml",
        &shanghai.replace("checks:", "checks:\n  - nonsense: 1"),
    );
    let spans = |n: usize| format!("  spans: [{}]", vec!["25 m"; n].join(", "));
    let two_forces = "{offset: 0 m, load: 690 kN}\n    - {offset: 1e7 m, load: 690 kN}";
    let cutoff_place = format!("r-cutoff.yaml:{cutoff_line}:");
    let huge_cutoff_place = format!("r-huge-cutoff.yaml:{cutoff_line}:");
    // (design text, the place and field path, what the message says, what it must not say)
    let cases: Vec<(String, &str, &str, &str, &str)> = vec![
        // 1. A speed above the limit; the hint reads as a sentence (1500 km/h itself passes,
        // below).
        (
            design_with(&[("to: 620 km/h", "to: 1500.5 km/h")]),
            "d.yaml:14:",
            "speeds.sweep.to",
            "expected: a value up to 1500 km/h",
            "a value from up to",
        ),
        // 2. 20 001 speeds: 20 000 on the grid and the end off it.
        (
            design_with(&[(
                "{from: 300 km/h, to: 620 km/h, step: 20 km/h}",
                "{from: 1000 km/h, to: 1499.999 km/h, step: 0.025 km/h}",
            )]),
            "d.yaml:14:",
            "speeds.sweep.step",
            "gives 20001 speeds, more than the 20000 allowed",
            "",
        ),
        // 3. A force 10 000 km behind the head.
        (
            design_with(&[("{offset: 0 m, load: 690 kN}", two_forces)]),
            "d.yaml:12:",
            "train.forces[1].offset",
            "outside the range guideway analyses (up to 10 km",
            "the analysis is refused",
        ),
        // 4. A rules file's mode cut-off of 1e9 Hz: the rules file is named, not the design.
        (
            design_with(&[("rules: shanghai-hsm", "rules: r-huge-cutoff.yaml")]),
            &huge_cutoff_place,
            "analysis.mode_cutoff",
            "up to 1000 Hz",
            "d.yaml",
        ),
        // 5. 1000 spans: the spans are named, not f1.
        (
            design_with(&[("  spans: [25 m]", &spans(1000))]),
            "d.yaml:4:",
            "bridge.spans",
            "1000 spans are more than the 500",
            "bridge.f1",
        ),
        // 6. A missing measured history: the design's line and field.
        (
            design_with_history("missing.csv"),
            "d.yaml:18:",
            "measurements.peaks[0].history",
            "cannot read measured history `missing.csv`",
            "",
        ),
        // 7. A rules file that does not parse: the hint is about rules files.
        (
            design_with(&[("rules: shanghai-hsm", "rules: r-broken.yaml")]),
            "r-broken.yaml:12:",
            "nonsense",
            "hint: rules files and every check kind are described in rules/README.md",
            "guideway schema",
        ),
        // After validation: 400 spans whose mesh is too large with EI given (with f1 given,
        // validation finds it while deriving EI, and names the spans).
        (
            design_with(&[
                ("  spans: [25 m]", &spans(400)),
                ("  f1: 2.09 Hz", "  ei: 3e10 N*m^2"),
            ]),
            "d.yaml:4:",
            "bridge.spans",
            "finite elements, more than 2000",
            "",
        ),
        (
            design_with(&[("  spans: [25 m]", &spans(400))]),
            "d.yaml:4:",
            "bridge.spans",
            "400 spans of 10000 m in all with the default modes",
            "bridge.f1",
        ),
        // ... a rule set's mode cut-off that makes the mesh too large: its line is named.
        (
            design_with(&[
                ("  spans: [25 m]", &spans(20)),
                ("  f1: 2.09 Hz", "  ei: 3e10 N*m^2"),
                ("rules: shanghai-hsm", "rules: r-cutoff.yaml"),
            ]),
            "d.yaml:4:",
            "bridge.spans",
            &cutoff_place,
            "",
        ),
        // ... and a load table too large: a 10 km train with 200 modes.
        (
            design_with(&[
                (
                    "{offset: 0 m, load: 690 kN}",
                    two_forces.replace("1e7 m", "10 km").as_str(),
                ),
                ("  damping: 2 %", "  damping: 2 %\n  modes: 200"),
            ]),
            "d.yaml:10:",
            "train",
            "the modal load table needs",
            "",
        ),
    ];
    for (text, place, field, says, never) in &cases {
        write(dir, "d.yaml", text);
        let r = assert_located(dir, &["check", "d.yaml"], place, field);
        assert!(
            r.stderr.contains(says),
            "{place} {field}: no `{says}` in {}",
            r.stderr
        );
        if !never.is_empty() {
            assert!(
                !r.stderr.contains(never),
                "{place} {field}: says `{never}`: {}",
                r.stderr
            );
        }
    }
    // The load table's refusal names what it follows from, with their places.
    let r = run_in(dir, &["check", "d.yaml"]);
    assert!(
        r.stderr.contains(
            "it follows from `train`, `bridge.spans` (line 4, column 11) and `bridge.modes` (line 8"
        ),
        "{}",
        r.stderr
    );
    // 1500 km/h, the bound itself, is accepted.
    write(
        dir,
        "d.yaml",
        &design_with(&[("to: 620 km/h", "to: 1500 km/h")]),
    );
    let r = run_in(dir, &["check", "d.yaml"]);
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
}
