//! `hpr mc`'s progress: a bar with the flights flown, flights a second and the time left, on
//! standard error when it is a terminal (silent when piped, and with `--json`); and Ctrl-C,
//! which stops the run at once, says how many of its flights had flown, and leaves no file
//! half written behind (a streamed `--export` is removed).

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};

/// The exit status of a run stopped by Ctrl-C (128 + SIGINT, as shells report it).
pub const STOPPED_EXIT_CODE: i32 = 130;

/// A run's progress, and its Ctrl-C handler.
#[derive(Debug)]
pub struct RunProgress {
    bar: ProgressBar,
    flown: Arc<AtomicUsize>,
    finished: Arc<AtomicBool>,
}

impl RunProgress {
    /// Progress over `runs` flights, drawn when `shown` (a terminal, no `--json`). Ctrl-C from
    /// now on stops the process, removing `partial_file` (the export being written) if given.
    pub fn new(runs: usize, shown: bool, partial_file: Option<PathBuf>) -> Self {
        let target = if shown { ProgressDrawTarget::stderr() } else { ProgressDrawTarget::hidden() };
        let bar = ProgressBar::with_draw_target(Some(runs as u64), target);
        // The template is fixed; a bad one would be a bug seen on the first run, so fall back quietly.
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} flights  {rate}  {eta} left") {
            let rate = |state: &ProgressState, out: &mut dyn std::fmt::Write| {
                let _ = write!(out, "{:.1} flights/s", state.per_sec());
            };
            bar.set_style(style.with_key("rate", rate).progress_chars("=> "));
        }
        let flown = Arc::new(AtomicUsize::new(0));
        let finished = Arc::new(AtomicBool::new(false));
        let (stopped_bar, counted, over) = (bar.clone(), Arc::clone(&flown), Arc::clone(&finished));
        // The flights fly on every core and can't be waited for one by one: the handler clears
        // the bar, removes what was half written, says how far the run got and ends the process.
        let handler = ctrlc::set_handler(move || {
            stopped_bar.abandon();
            // A file the finished run wrote is whole: it stays.
            let half_written = partial_file.as_ref().filter(|_| !over.load(Ordering::SeqCst));
            let removed = half_written.filter(|path| std::fs::remove_file(path).is_ok());
            let flown = counted.load(Ordering::Relaxed);
            let written = match removed {
                Some(path) => format!("{} removed, half written", path.display()),
                None => "nothing written".to_owned(),
            };
            eprintln!("\nstopped by Ctrl-C: {flown} of {runs} flights flown; {written}");
            std::process::exit(STOPPED_EXIT_CODE);
        });
        if let Err(error) = handler {
            // Only a second handler in one process fails; the run goes on without one.
            eprintln!("note: Ctrl-C will end the run without a word ({error})");
        }
        Self { bar, flown, finished }
    }

    /// One more flight flown (called from any thread).
    pub fn flight_flown(&self) {
        self.flown.fetch_add(1, Ordering::Relaxed);
        self.bar.inc(1);
    }

    /// The run is over: the bar goes.
    pub fn finish(&self) {
        self.finished.store(true, Ordering::SeqCst);
        self.bar.finish_and_clear();
    }
}
