//! The engine's worker threads: every parallel loop below (patterns, facets,
//! symmetry classes) runs on the pool a request is run in.

use crate::EngineError;

/// Runs `f` on a pool of `jobs` threads (`None`: one per core, or
/// RAYON_NUM_THREADS). Results do not depend on the count: parallel loops
/// collect in their sequential order.
pub fn in_pool<T: Send>(
    jobs: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, EngineError> {
    if jobs == Some(0) {
        return Err(EngineError::Input("--jobs: must be at least 1".into()));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| EngineError::Input(format!("--jobs: cannot start the threads: {e}")))?;
    Ok(pool.install(f))
}
