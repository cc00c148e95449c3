//! The targets' own runner when libFuzzer is not linked (the test command's
//! build, without the `libfuzzer` feature): `TARGET FILE…` runs the body on
//! each file and stops the process at the limits `scripts/fuzz.sh` gives
//! libFuzzer (`-timeout=1 -rss_limit_mb=1024`), so a replay fails where a
//! fuzzing run would have reported a crash. A panic exits non-zero, as
//! does the targets' allocator on a request over its limit.

use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
use std::time::{Duration, Instant};

/// One input's time limit (libFuzzer's `-timeout=1`).
pub const TIMEOUT: Duration = Duration::from_secs(1);
/// The peak resident set allowed, in KiB (libFuzzer's `-rss_limit_mb=1024`).
pub const MAX_RSS_KIB: u64 = 1 << 20;

/// Milliseconds after the start at which the current input began;
/// `u64::MAX` between inputs.
static BUSY_SINCE: AtomicU64 = AtomicU64::new(u64::MAX);

/// Runs `body` on every file named on the command line, in order, printing
/// `Executed FILE in N ms` for each (the line libFuzzer prints, which the
/// replay test counts).
pub fn run(body: impl Fn(&[u8])) {
    let start = Instant::now();
    // A watchdog, since an input that never returns must still fail.
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(20));
        let since = BUSY_SINCE.load(Relaxed);
        let now = start.elapsed().as_millis() as u64;
        if since != u64::MAX && now.saturating_sub(since) > TIMEOUT.as_millis() as u64 {
            eprintln!("timeout: one input ran over {TIMEOUT:?}");
            std::process::abort();
        }
    });
    for path in std::env::args_os().skip(1) {
        let shown = path.to_string_lossy().into_owned();
        let data = std::fs::read(&path).unwrap_or_else(|e| {
            eprintln!("{shown}: {e}");
            std::process::exit(1)
        });
        eprintln!("Running {shown}");
        let began = Instant::now();
        BUSY_SINCE.store(start.elapsed().as_millis() as u64, Relaxed);
        body(&data);
        BUSY_SINCE.store(u64::MAX, Relaxed);
        if let Some(kib) = peak_rss_kib() {
            if kib > MAX_RSS_KIB {
                eprintln!("{shown}: peak resident set {kib} KiB, over {MAX_RSS_KIB} KiB");
                std::process::exit(1);
            }
        }
        eprintln!("Executed {shown} in {} ms", began.elapsed().as_millis());
    }
}

/// The process's peak resident set (`VmHWM` of /proc/self/status), where
/// the system reports it.
fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}
