//! The engine's worker threads: every parallel loop below (patterns, facets,
//! symmetry classes) runs on the pool a request is run in.

/// The most worker threads a pool may have: more only costs memory and
/// scheduling on any machine this runs on (docs/limits.md).
pub const MAX_JOBS: usize = 256;

/// Each worker's stack (std's default for spawned threads): the request itself
/// runs on a worker, and no reader recurses deeper than its input limits allow.
pub const WORKER_STACK_BYTES: usize = 2 << 20;

/// Address space asked for per thread beyond its stack (guard pages, the
/// signal stack, rayon's deque), and once for the work itself.
const PER_THREAD_SLACK: usize = 256 << 10;
const WORK_SLACK: usize = 64 << 20;
/// glibc's malloc reserves this much address space for each arena it adds, one per
/// thread that allocates while the others hold theirs, up to 8 per core.
const ARENA_BYTES: usize = 64 << 20;
const ARENAS_PER_CORE: usize = 8;

/// Why a pool does not start: a thread count out of range, or the system
/// refusing the threads. `problem` does not name the field (the caller does).
#[derive(Debug, thiserror::Error)]
#[error("jobs: {problem}")]
pub struct PoolError {
    pub problem: String,
}

/// Runs `f` on a pool of `jobs` threads (`None`: one per core, at most
/// [`MAX_JOBS`]). Results do not depend on the count: parallel loops
/// collect in their sequential order.
pub fn in_pool<T: Send>(jobs: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T, PoolError> {
    let fail = |problem: String| PoolError { problem };
    if let Some(n) = jobs.filter(|n| !(1..=MAX_JOBS).contains(n)) {
        return Err(fail(format!("must lie in 1..={MAX_JOBS} (got {n})")));
    }
    let threads = jobs.unwrap_or_else(|| cores().min(MAX_JOBS));
    reserve(threads).map_err(fail)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .stack_size(WORKER_STACK_BYTES)
        .build()
        .map_err(|e| fail(format!("cannot start {threads} worker threads: {e}")))?;
    Ok(pool.install(f))
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// The pieces of address space a pool of `threads` takes: a stack each, a malloc
/// arena for each (at most [`ARENAS_PER_CORE`] per core), and the work's slack.
fn pool_pieces(threads: usize) -> impl Iterator<Item = usize> {
    let arenas = threads.min(ARENAS_PER_CORE * cores());
    let stack = WORKER_STACK_BYTES + PER_THREAD_SLACK;
    std::iter::repeat_n(stack, threads)
        .chain(std::iter::repeat_n(ARENA_BYTES, arenas))
        .chain(std::iter::once(WORK_SLACK))
}

/// The address space [`in_pool`] asks for before it starts `threads` workers
/// (what a `ulimit -v` must leave free).
pub fn pool_address_space(threads: usize) -> usize {
    pool_pieces(threads).sum()
}

/// Asks for (and gives back) the address space the threads will take, piece by
/// piece as they will, so that a refusal (`ulimit -v`) is this error rather than
/// an abort inside a thread that could not get its signal stack or its first
/// allocation.
fn reserve(threads: usize) -> Result<(), String> {
    let mut held: Vec<Vec<u8>> = Vec::new();
    for bytes in pool_pieces(threads) {
        let mut piece = Vec::new();
        piece.try_reserve_exact(bytes).map_err(|_| {
            format!(
                "{threads} worker threads need {} MiB of address space, which the system refuses",
                pool_address_space(threads) >> 20
            )
        })?;
        held.push(piece);
    }
    Ok(())
}
