//! The progress observer long work reports to.

/// Observes long work: a task begins with the number of steps it will take,
/// advances, and finishes. Every method defaults to doing nothing, and the
/// engine never depends on what an observer does (the binary draws a bar on
/// a terminal; a library caller may ignore it with [`NoProgress`]).
pub trait Progress {
    /// A task of `total` steps begins (the previous one, if any, is done).
    fn begin(&self, task: &str, total: u64) {
        let _ = (task, total);
    }
    /// `n` more steps of the current task are done.
    fn advance(&self, n: u64) {
        let _ = n;
    }
    /// The current task is done.
    fn finish(&self) {}
}

/// Reports nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProgress;

impl Progress for NoProgress {}

/// Tracks a fraction in [0, 1] (the simulator's callback) as steps of 1/1000.
pub(crate) struct Fraction<'a> {
    progress: &'a dyn Progress,
    done: u64,
}

impl<'a> Fraction<'a> {
    pub const STEPS: u64 = 1000;

    pub fn begin(progress: &'a dyn Progress, task: &str) -> Fraction<'a> {
        progress.begin(task, Self::STEPS);
        Fraction { progress, done: 0 }
    }

    pub fn at(&mut self, f: f64) {
        let now = ((f.clamp(0.0, 1.0) * Self::STEPS as f64) as u64).min(Self::STEPS);
        if now > self.done {
            self.progress.advance(now - self.done);
            self.done = now;
        }
    }
}
