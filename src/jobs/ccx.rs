//! Running CalculiX: the deck is written into a fresh scratch folder
//! `bevelforge-fe-PID-N` in the temp dir, `ccx` runs there
//! (OMP_NUM_THREADS from the environment, default 2), and the .frd and .dat
//! text are read back; the folder is removed unless asked to keep it. This
//! is the job layer's I/O; the model and the readers are pure.
//!
//! Nothing is left running or lying around:
//! - ccx runs in its own process group, so its helper processes go with it;
//!   a guard kills the whole group and reaps it on every way out of
//!   [`run_ccx`] (an error, a panic, a signal).
//! - SIGINT and SIGTERM while ccx runs are caught (`signal-hook`): the group
//!   is killed and reaped, the scratch folder removed, then the signal's
//!   default action ends bevelforge as it would have. Outside a ccx run the
//!   signals act as always.
//! - A run killed with SIGKILL cannot clean up: every run first removes the
//!   scratch folders of processes that no longer run (as the output
//!   folders' staging entries are, `export::folder`).
//!
//! Every failure of ccx (a non-zero exit, an `*ERROR` line, no results) is
//! [`FeError::SolverFailed`], exit code 2, with the deck's name and ccx's
//! last lines of output; with `--keep` the scratch folder is kept (renamed
//! `bevelforge-fe-kept-PID-N`) and named.

use crate::fe::FeError;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

/// The text CalculiX wrote.
#[derive(Debug, Clone)]
pub struct CcxOutput {
    /// The .frd results file.
    pub frd: String,
    /// The .dat printed results.
    pub dat: String,
}

/// The solver program: `$CCX` if set, else `ccx` on PATH.
pub fn solver_program() -> String {
    std::env::var("CCX").unwrap_or_else(|_| "ccx".into())
}

/// Checks that the solver can be started (before any computation).
pub fn check_solver() -> Result<(), FeError> {
    let program = solver_program();
    // `ccx -v` prints the version and exits 0 (ccx 2.20). Its own process
    // group and a guard, like a solve: a `ccx` that hangs here is stopped
    // by Ctrl-C like one that hangs solving.
    let child = Command::new(&program)
        .arg("-v")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .process_group(0)
        .spawn();
    let sig = signals()?;
    sig.enter();
    let result = match child {
        Ok(child) => Group::new(child).wait_or_signal().map(|_| ()),
        Err(e) => Err(FeError::MissingSolver {
            program,
            why: e.to_string(),
        }),
    };
    sig.leave();
    result
}

/// Lines of ccx's output a failure quotes.
const TAIL_LINES: usize = 12;

static SCRATCH: AtomicUsize = AtomicUsize::new(0);

/// Prefix of the scratch folders in the temp dir.
const SCRATCH_PREFIX: &str = "bevelforge-fe-";

fn scratch_dir() -> PathBuf {
    let n = SCRATCH.fetch_add(1, Ordering::Relaxed);
    std::env::temp_dir().join(format!("{SCRATCH_PREFIX}{}-{n}", std::process::id()))
}

/// The PID a scratch folder name `bevelforge-fe-PID-N` carries.
fn scratch_pid(name: &str) -> Option<u32> {
    let (pid, n) = name.strip_prefix(SCRATCH_PREFIX)?.split_once('-')?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (digits(pid) && digits(n))
        .then(|| pid.parse().ok())
        .flatten()
}

/// Removes the scratch folders of processes that no longer run from the
/// temp dir (a run killed with SIGKILL); returns what was removed. Kept
/// folders (`bevelforge-fe-kept-*`) are the user's and stay.
pub fn remove_stale_scratch() -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(std::env::temp_dir()) else {
        return vec![];
    };
    let mut removed = vec![];
    for entry in entries.flatten() {
        let Some(pid) = entry.file_name().to_str().and_then(scratch_pid) else {
            continue;
        };
        let is_dir = entry.file_type().is_ok_and(|t| t.is_dir());
        if !is_dir || pid == std::process::id() || crate::export::folder::process_runs(pid) {
            continue;
        }
        if std::fs::remove_dir_all(entry.path()).is_ok() {
            removed.push(entry.path());
        }
    }
    removed
}

fn io(path: &Path, e: std::io::Error) -> FeError {
    FeError::Read {
        file: path.display().to_string(),
        why: e.to_string(),
    }
}

/// SIGINT and SIGTERM as seen by the ccx runs: each flag is set when its
/// signal arrives; `outside` is true while no ccx runs, and then the
/// signal takes its default action at once.
struct Signals {
    int: Arc<AtomicBool>,
    term: Arc<AtomicBool>,
    outside: Arc<AtomicBool>,
    running: AtomicUsize,
}

fn signals() -> Result<&'static Signals, FeError> {
    static SIGNALS: OnceLock<Result<Signals, String>> = OnceLock::new();
    let s = SIGNALS.get_or_init(|| {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let s = Signals {
            int: Arc::new(AtomicBool::new(false)),
            term: Arc::new(AtomicBool::new(false)),
            outside: Arc::new(AtomicBool::new(true)),
            running: AtomicUsize::new(0),
        };
        for (sig, flag) in [(SIGINT, &s.int), (SIGTERM, &s.term)] {
            // The default action when no ccx runs (registered first, so it
            // runs first), else only the flag the wait loop polls.
            signal_hook::flag::register_conditional_default(sig, s.outside.clone())
                .and_then(|_| signal_hook::flag::register(sig, flag.clone()))
                .map_err(|e| e.to_string())?;
        }
        Ok(s)
    });
    s.as_ref().map_err(|why| FeError::Read {
        file: "signal handlers".into(),
        why: why.clone(),
    })
}

impl Signals {
    fn pending(&self) -> Option<i32> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        if self.term.load(Ordering::SeqCst) {
            Some(SIGTERM)
        } else if self.int.load(Ordering::SeqCst) {
            Some(SIGINT)
        } else {
            None
        }
    }

    fn enter(&self) {
        if self.running.fetch_add(1, Ordering::SeqCst) == 0 {
            self.outside.store(false, Ordering::SeqCst);
        }
    }

    /// Leaves a ccx run; the last one out passes on a signal that came
    /// meanwhile (the default action: bevelforge ends as if not caught).
    fn leave(&self) {
        if self.running.fetch_sub(1, Ordering::SeqCst) == 1 {
            self.outside.store(true, Ordering::SeqCst);
            if let Some(sig) = self.pending() {
                let _ = signal_hook::low_level::emulate_default_handler(sig);
            }
        }
    }
}

/// A ccx process group: killed (SIGTERM, then SIGKILL after a grace
/// period) and reaped when dropped, whichever way the run ends.
struct Group {
    child: Option<Child>,
}

/// How long ccx may take to end after SIGTERM before it gets SIGKILL.
const GRACE: Duration = Duration::from_secs(2);

/// How often the wait looks at the child and at the signals.
const POLL: Duration = Duration::from_millis(20);

impl Group {
    fn new(child: Child) -> Group {
        Group { child: Some(child) }
    }

    /// Waits for ccx to end; a SIGINT or SIGTERM meanwhile kills its group
    /// and returns [`FeError::Interrupted`] (the caller cleans up, and the
    /// last run out passes the signal on).
    fn wait_or_signal(&mut self) -> Result<std::process::ExitStatus, FeError> {
        let sig = signals()?;
        let child = self.child.as_mut().expect("a running child");
        loop {
            let done = child.try_wait().map_err(|e| FeError::Read {
                file: "ccx".into(),
                why: e.to_string(),
            })?;
            if let Some(status) = done {
                return Ok(status);
            }
            if let Some(s) = sig.pending() {
                self.kill();
                return Err(FeError::Interrupted { signal: s });
            }
            std::thread::sleep(POLL);
        }
    }

    /// Kills the whole group and reaps the child.
    fn kill(&mut self) {
        use nix::sys::signal::{killpg, Signal};
        use nix::unistd::Pid;
        let Some(mut child) = self.child.take() else {
            return;
        };
        let group = Pid::from_raw(child.id() as i32);
        if matches!(child.try_wait(), Ok(None)) {
            let _ = killpg(group, Signal::SIGTERM);
            let start = std::time::Instant::now();
            while matches!(child.try_wait(), Ok(None)) && start.elapsed() < GRACE {
                std::thread::sleep(POLL);
            }
        }
        // Whatever is left of the group (the leader may have ended, its
        // helpers not): SIGKILL, then reap.
        let _ = killpg(group, Signal::SIGKILL);
        let _ = child.wait();
    }
}

impl Drop for Group {
    fn drop(&mut self) {
        self.kill();
    }
}

/// Solves `inp` as job `job`. With `keep`, a failed run's scratch folder
/// (the deck and every ccx file) is kept and named in the error.
pub fn run_ccx(inp: &str, job: &str, keep: bool) -> Result<CcxOutput, FeError> {
    let sig = signals()?;
    remove_stale_scratch();
    sig.enter();
    let dir = scratch_dir();
    let result = match sig.pending() {
        Some(s) => Err(FeError::Interrupted { signal: s }),
        None => std::fs::create_dir_all(&dir)
            .map_err(|e| io(&dir, e))
            .and_then(|()| run_in(&dir, inp, job)),
    };
    let result = match result {
        Err(FeError::SolverFailed {
            job,
            status,
            tail,
            kept: _,
        }) => Err(FeError::SolverFailed {
            kept: keep_failed(&dir, keep),
            job,
            status,
            tail,
        }),
        other => other,
    };
    let _ = std::fs::remove_dir_all(&dir);
    sig.leave();
    result
}

/// With `keep`, renames the scratch folder of a failed run to
/// `bevelforge-fe-kept-PID-N` (which the stale clean-up leaves alone) and
/// says where; without, says how to keep it.
fn keep_failed(dir: &Path, keep: bool) -> String {
    if !keep {
        return "rerun with --keep to keep the deck and ccx's files".into();
    }
    let name = dir.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let kept = dir.with_file_name(name.replacen(SCRATCH_PREFIX, "bevelforge-fe-kept-", 1));
    match std::fs::rename(dir, &kept) {
        Ok(()) => format!("the deck and ccx's files are kept in {}", kept.display()),
        Err(e) => format!("the deck could not be kept ({e})"),
    }
}

fn run_in(dir: &Path, inp: &str, job: &str) -> Result<CcxOutput, FeError> {
    let deck = dir.join(format!("{job}.inp"));
    std::fs::write(&deck, inp).map_err(|e| io(&deck, e))?;
    let program = solver_program();
    let threads = std::env::var("OMP_NUM_THREADS").unwrap_or_else(|_| "2".into());
    let log_path = dir.join(format!("{job}.log"));
    let log_file = std::fs::File::create(&log_path).map_err(|e| io(&log_path, e))?;
    let log_err = log_file.try_clone().map_err(|e| io(&log_path, e))?;
    let child = Command::new(&program)
        .arg("-i")
        .arg(job)
        .current_dir(dir)
        .env("OMP_NUM_THREADS", &threads)
        .env("CCX_NPROC_EQUATION_SOLVER", &threads)
        .stdin(Stdio::null())
        .stdout(log_file)
        .stderr(log_err)
        .process_group(0)
        .spawn()
        .map_err(|e| FeError::MissingSolver {
            program: program.clone(),
            why: e.to_string(),
        })?;
    let mut group = Group::new(child);
    let status = group.wait_or_signal()?;
    // The log is ccx's own output; at most its tail is quoted.
    let log_bytes = crate::input::read_bounded(&log_path, LOG_MAX_BYTES).unwrap_or_default();
    let log = String::from_utf8_lossy(&log_bytes).into_owned();
    // ccx 2.20 exits 0 even after some *ERROR messages; an *ERROR line in
    // its output or a missing .frd is a failure.
    let errored = log.lines().any(|l| l.contains("*ERROR"));
    let frd_path = dir.join(format!("{job}.frd"));
    let dat_path = dir.join(format!("{job}.dat"));
    let missing: Vec<String> = [&frd_path, &dat_path]
        .iter()
        .filter(|p| !p.is_file())
        .map(|p| {
            p.file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    if !status.success() || errored || !missing.is_empty() {
        let mut why = match status.code() {
            Some(code) => format!("ccx exited with status {code}"),
            None => "ccx was ended by a signal".to_string(),
        };
        if errored {
            why.push_str(", printed *ERROR");
        }
        if !missing.is_empty() {
            why.push_str(&format!(", wrote no {}", missing.join(" nor ")));
        }
        return Err(FeError::SolverFailed {
            job: job.into(),
            status: why,
            tail: tail(&log),
            kept: String::new(),
        });
    }
    let frd = std::fs::read_to_string(&frd_path).map_err(|e| io(&frd_path, e))?;
    let dat = std::fs::read_to_string(&dat_path).map_err(|e| io(&dat_path, e))?;
    Ok(CcxOutput { frd, dat })
}

/// Most of ccx's log read back, bytes (only its tail is quoted).
const LOG_MAX_BYTES: u64 = 64 << 20;

/// The last [`TAIL_LINES`] non-empty lines of `log`, each cut to a
/// message's length, joined by " | "; "(nothing)" for an empty log.
fn tail(log: &str) -> String {
    let lines: Vec<String> = log
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .rev()
        .take(TAIL_LINES)
        .map(crate::spec::clip)
        .collect();
    if lines.is_empty() {
        return "(nothing)".into();
    }
    lines.into_iter().rev().collect::<Vec<_>>().join(" | ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scratch_names_and_their_pids() {
        assert_eq!(scratch_pid("bevelforge-fe-7754-0"), Some(7754));
        assert_eq!(scratch_pid("bevelforge-fe-12-31"), Some(12));
        assert_eq!(scratch_pid("bevelforge-fe-kept-12-3"), None);
        assert_eq!(scratch_pid("bevelforge-fe-12"), None);
        assert_eq!(scratch_pid("bevelforge-fe-12-x"), None);
        assert_eq!(scratch_pid("other-12-3"), None);
    }

    #[test]
    fn the_tail_quotes_the_last_lines_cut() {
        let log: String = (1..=20).map(|i| format!("line {i}\n\n")).collect();
        let t = tail(&log);
        assert!(
            t.starts_with("line 9 | ") && t.ends_with("| line 20"),
            "{t}"
        );
        assert_eq!(tail(""), "(nothing)");
        let long = "x".repeat(5000);
        assert!(tail(&long).contains("(5000 characters)"));
    }
}
