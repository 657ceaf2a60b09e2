//! The job benchmark: the release binary run as a whole process on the jobs users run (the EN
//! check and report of one span, a three-span EN check, compare, the Shanghai report, the
//! engine benchmark's sweep and check), several times each, with the median wall time, the
//! median CPU time (user + system) and the largest peak resident set of the runs. The
//! in-process benchmarks (`benches/sweep.rs`) time the kernel; these time what a user waits
//! for, start-up, reading, analysis, rules and writing included.
//!
//! Run: `cargo bench --bench jobs` (builds the release binary: 12 to 16 minutes the first
//! time). Arguments after `--`:
//! - `--runs N`: runs per job (default 5);
//! - `--baseline PATH`: a second guideway binary (say a release build of an older commit), run
//!   in turn with this one, run by run, so that a before/after is a ratio from one sitting on
//!   the same machine load;
//! - `--only NAME[,NAME...]`: just these jobs (names as in the table);
//! - `--binary PATH`: time another binary instead of this build's.
//!
//! The designs that are not examples live in `benches/jobs/`, so the example-wide tests do not
//! pay for them. Every job runs from the repository root and writes into a fresh temporary
//! folder, removed afterwards. A job whose exit code is not 0 or 1 (a failing design is a
//! result, exit 1) is reported as failed with its standard error.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// One job: a name, the arguments (`{out}` is replaced by the run's temporary folder) and the
/// issue's target, in words.
struct Job {
    name: &'static str,
    args: &'static [&'static str],
    target: &'static str,
}

const JOBS: &[Job] = &[
    Job {
        name: "en-check",
        args: &["check", "examples/hslm-a-high-speed-rail.yaml"],
        target: "<= 1.0 s, <= 1.5 x en-check-no-deck",
    },
    Job {
        name: "en-check-no-deck",
        args: &[
            "check",
            "examples/hslm-a-high-speed-rail.yaml",
            "--rules",
            "benches/jobs/en-1991-2-without-deck.yaml",
        ],
        target: "(reference)",
    },
    Job {
        name: "en-report",
        args: &[
            "report",
            "examples/hslm-a-high-speed-rail.yaml",
            "--out-dir",
            "{out}",
        ],
        target: "<= 1.5 s",
    },
    Job {
        name: "continuous-check",
        args: &["check", "benches/jobs/continuous-20-30-20.yaml"],
        target: "<= 10 s",
    },
    Job {
        name: "compare",
        args: &[
            "compare",
            "examples/shanghai-double-span-n8.yaml",
            "examples/hslm-a-high-speed-rail.yaml",
            "examples/medium-low-speed-maglev.yaml",
            "--html",
            "{out}/compare.html",
            "--pdf",
            "{out}/compare.pdf",
        ],
        target: "<= 2.5 s",
    },
    Job {
        name: "shanghai-report",
        args: &[
            "report",
            "examples/shanghai-double-span-n8.yaml",
            "--out-dir",
            "{out}",
        ],
        target: "<= 0.35 s",
    },
    Job {
        name: "engine-sweep",
        args: &[
            "sweep",
            "benches/jobs/engine-benchmark.yaml",
            "--output",
            "{out}/sweep.csv",
        ],
        target: "<= 0.5 s, <= 3 x engine-check",
    },
    Job {
        name: "engine-check",
        args: &["check", "benches/jobs/engine-benchmark.yaml"],
        target: "(reference)",
    },
];

/// What one run of a job cost.
#[derive(Debug, Clone, Copy)]
struct Cost {
    /// Wall time, s.
    wall: f64,
    /// User + system CPU time of the process, s.
    cpu: f64,
    /// Peak resident set, MB (10^6 bytes).
    rss_mb: f64,
}

struct Settings {
    runs: usize,
    binary: PathBuf,
    baseline: Option<PathBuf>,
    only: Option<Vec<String>>,
}

fn settings() -> Settings {
    let mut s = Settings {
        runs: 5,
        binary: PathBuf::from(env!("CARGO_BIN_EXE_guideway")),
        baseline: None,
        only: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--runs" => {
                s.runs = args
                    .next()
                    .and_then(|n| n.parse().ok())
                    .filter(|&n: &usize| n > 0)
                    .expect("--runs takes a whole number above 0")
            }
            "--baseline" => s.baseline = Some(args.next().expect("--baseline takes a path").into()),
            "--binary" => s.binary = args.next().expect("--binary takes a path").into(),
            "--only" => {
                s.only = Some(
                    args.next()
                        .expect("--only takes job names")
                        .split(',')
                        .map(str::to_string)
                        .collect(),
                )
            }
            // cargo bench passes `--bench`; anything else is a filter word for the job name.
            "--bench" => {}
            other if !other.starts_with('-') => {
                s.only.get_or_insert_with(Vec::new).push(other.to_string())
            }
            other => panic!("unknown argument {other}"),
        }
    }
    s
}

/// Runs `binary` with `job`'s arguments from `root` once; `Err` with its standard error when
/// it exits with anything but 0 or 1.
fn run_once(binary: &Path, job: &Job, root: &Path) -> Result<Cost, String> {
    let out = tempfile::tempdir().map_err(|e| e.to_string())?;
    let out_s = out.path().to_string_lossy().to_string();
    let args: Vec<String> = job
        .args
        .iter()
        .map(|a| a.replace("{out}", &out_s))
        .collect();
    let start = Instant::now();
    let child = Command::new(binary)
        .args(&args)
        .current_dir(root)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e}", binary.display()))?;
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: an all-zero `rusage` is a valid value of the plain C struct.
    #[allow(unsafe_code)]
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: `pid` is our own child, not yet waited for (`child` is never waited on or
    // killed); `status` and `usage` are valid for writes for the call.
    #[allow(unsafe_code)]
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    let wall = start.elapsed().as_secs_f64();
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr {
        use std::io::Read;
        let _ = e.read_to_string(&mut stderr);
    }
    if reaped != pid {
        return Err(format!("wait4 failed: {}", std::io::Error::last_os_error()));
    }
    let code = libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status));
    if !matches!(code, Some(0) | Some(1)) {
        return Err(format!("exit {code:?}: {}", stderr.trim()));
    }
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    Ok(Cost {
        wall,
        cpu: secs(usage.ru_utime) + secs(usage.ru_stime),
        // Linux reports ru_maxrss in KiB.
        rss_mb: usage.ru_maxrss as f64 * 1024.0 / 1e6,
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median wall, median CPU and largest peak resident set of `costs`.
fn summary(costs: &[Cost]) -> (f64, f64, f64) {
    (
        median(costs.iter().map(|c| c.wall).collect()),
        median(costs.iter().map(|c| c.cpu).collect()),
        costs.iter().map(|c| c.rss_mb).fold(0.0, f64::max),
    )
}

fn main() {
    let s = settings();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let jobs: Vec<&Job> = JOBS
        .iter()
        .filter(|j| {
            s.only
                .as_ref()
                .is_none_or(|o| o.iter().any(|w| j.name.contains(w.as_str())))
        })
        .collect();
    println!(
        "job benchmark: {} run(s) per job, medians; binary {}{}",
        s.runs,
        s.binary.display(),
        s.baseline
            .as_ref()
            .map(|b| format!(", baseline {} (run in turn)", b.display()))
            .unwrap_or_default()
    );
    println!(
        "{:<18} {:>9} {:>9} {:>8}  {:>9} {:>7}  target",
        "job", "wall s", "cpu s", "rss MB", "base s", "ratio"
    );
    for job in jobs {
        let mut mine = vec![];
        let mut base = vec![];
        let mut failed = None;
        for _ in 0..s.runs {
            match run_once(&s.binary, job, &root) {
                Ok(c) => mine.push(c),
                Err(e) => failed = Some(e),
            }
            if let Some(b) = &s.baseline {
                match run_once(b, job, &root) {
                    Ok(c) => base.push(c),
                    Err(e) => failed = Some(format!("baseline: {e}")),
                }
            }
            if failed.is_some() {
                break;
            }
        }
        if let Some(e) = failed {
            println!("{:<18} failed: {e}", job.name);
            continue;
        }
        let (wall, cpu, rss) = summary(&mine);
        let (b, ratio) = if base.is_empty() {
            ("-".to_string(), "-".to_string())
        } else {
            let (bw, _, _) = summary(&base);
            (format!("{bw:.3}"), format!("{:.2}", bw / wall))
        };
        println!(
            "{:<18} {wall:>9.3} {cpu:>9.3} {rss:>8.1}  {b:>9} {ratio:>7}  {}",
            job.name, job.target
        );
    }
    println!("(ratio: baseline wall over this binary's wall; above 1 is faster)");
}
