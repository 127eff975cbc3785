//! `step` of every generated controller against the engine's reference law
//! (dynamic matrices: `MracReference`, `FailureReference`). A counting allocator asserts that the generated `step`
//! allocates nothing; the reference's allocations per step are printed beside it. The
//! rotor crates' saturated step with the priority allocation is timed against the
//! clip-only step (the ratio printed).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_codegen::{FAILURE_DEFAULT_GAINS, FailureReference, MracReference, Recorded};
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting every allocation: the workspace denies
/// `unsafe_code`, and this is its one allowed use.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f`, run `times` times.
fn allocations(times: usize, mut f: impl FnMut()) -> usize {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for _ in 0..times {
        f();
    }
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

/// The reference law with the options the crate records in its Cargo.toml.
fn reference(name: &str) -> MracReference {
    let root = format!("{}/../..", env!("CARGO_MANIFEST_DIR"));
    let cargo =
        std::fs::read_to_string(format!("{root}/generated/{name}/Cargo.toml")).expect("Cargo.toml");
    let recorded = Recorded::parse(&cargo).expect("metadata");
    let text = std::fs::read_to_string(format!("{root}/{}", recorded.model)).expect("model file");
    let g = recorded.default_gains();
    MracReference::for_options(&recorded.options(&text, name), g).expect("reference law")
}

macro_rules! bench_crate {
    ($c:expr, $krate:ident, $name:expr) => {{
        use $krate::constants::{M, N};
        let (x, r) = ([0.01; N], [0.1; M]);
        let mut ctl = $krate::Controller::new();
        let generated = allocations(1000, || {
            black_box(ctl.step(black_box(&x), black_box(&r)));
        });
        assert_eq!(generated, 0, "{}: the generated step allocated", $name);
        $c.bench_function(concat!($name, " generated step"), |b| {
            b.iter(|| ctl.step(black_box(&x), black_box(&r)))
        });
        let mut law = reference($name);
        let per_step = allocations(1000, || {
            black_box(law.step(black_box(&x), black_box(&r)));
        }) as f64
            / 1000.0;
        eprintln!(
            "{}: reference law allocates {per_step} times per step; generated 0",
            $name
        );
        $c.bench_function(concat!($name, " reference step"), |b| {
            b.iter(|| law.step(black_box(&x), black_box(&r)))
        });
    }};
}

/// Median nanoseconds per `step` of `a` and of `b`, from fresh copies (so a step never
/// meets the state a previous one left), in 41 interleaved rounds of 256 steps each: the
/// machine's load falls on both alike.
fn ns_per_step<C: Copy>(a: C, b: C, mut step: impl FnMut(&mut C)) -> (f64, f64) {
    let mut round = |ctl: C| {
        let mut copies = [ctl; 256];
        let t = std::time::Instant::now();
        for c in &mut copies {
            step(black_box(c));
        }
        t.elapsed().as_nanos() as f64 / 256.0
    };
    let (mut ta, mut tb): (Vec<f64>, Vec<f64>) = (0..41).map(|_| (round(a), round(b))).unzip();
    ta.sort_by(f64::total_cmp);
    tb.sort_by(f64::total_cmp);
    (ta[20], tb[20])
}

/// The step with the priority allocation against the clip-only step (`allocate: false`:
/// the command C_d·u as it is, the plant clips), from the same state and a saturating
/// demand, in the same run; the ratio is printed. Also asserts the demand saturates.
macro_rules! bench_allocation {
    ($c:expr, $krate:ident, $name:expr) => {{
        use $krate::constants::{M, N};
        use $krate::{Controller, Gains};
        // Far from the trim and a large reference: the demanded thrusts leave the ranges.
        let (x, r) = ([0.5; N], [4.0; M]);
        let on = Controller::with_gains(Gains::DEFAULT);
        let off = Controller::with_gains(Gains {
            allocate: false,
            ..Gains::DEFAULT
        });
        let (mut a, mut b) = (on, off);
        assert_ne!(
            a.step(&x, &r),
            b.step(&x, &r),
            "{}: the demand does not saturate",
            $name
        );
        let mut a = on;
        let n = allocations(1000, || {
            black_box(a.step(black_box(&x), black_box(&r)));
        });
        assert_eq!(n, 0, "{}: the allocating step allocated", $name);
        for (label, ctl) in [("allocated", on), ("clip-only", off)] {
            $c.bench_function(&format!("{} saturated step, {label}", $name), |bench| {
                bench.iter_batched(
                    || ctl,
                    |mut c| c.step(black_box(&x), black_box(&r)),
                    criterion::BatchSize::SmallInput,
                )
            });
        }
        let (t_on, t_off) = ns_per_step(on, off, |c| {
            black_box(c.step(black_box(&x), black_box(&r)));
        });
        eprintln!(
            "{}: saturated step {t_on:.0} ns allocated, {t_off:.0} ns clip-only: ratio {:.3}",
            $name,
            t_on / t_off
        );
    }};
}

fn bench(c: &mut Criterion) {
    bench_allocation!(c, hexa_nnppnp_distributed, "hexa-nnppnp-distributed");
    bench_allocation!(c, octo_nnppnnpp_distributed, "octo-nnppnnpp-distributed");
    bench_allocation!(c, hexa_nnppnp_failure, "hexa-nnppnp-failure");
    bench_crate!(c, quad_x_mrac, "quad-x-mrac");
    bench_crate!(c, quad_x_mrac_wc, "quad-x-mrac-wc");
    bench_crate!(c, hexa_nnppnp_distributed, "hexa-nnppnp-distributed");
    bench_crate!(c, octo_nnppnnpp_distributed, "octo-nnppnnpp-distributed");
    bench_generated(c);
}

/// The failure crate (Ch. 8) against `FailureReference`.
fn bench_generated(c: &mut Criterion) {
    use hexa_nnppnp_failure::constants::{M, N};
    let (x, r) = ([0.01; N], [0.1; M]);
    let mut ctl = hexa_nnppnp_failure::Controller::new();
    let n = allocations(1000, || {
        black_box(ctl.step(black_box(&x), black_box(&r)));
    });
    assert_eq!(n, 0, "hexa-nnppnp-failure: the generated step allocated");
    c.bench_function("hexa-nnppnp-failure generated step", |b| {
        b.iter(|| ctl.step(black_box(&x), black_box(&r)))
    });
    let root = format!("{}/../..", env!("CARGO_MANIFEST_DIR"));
    let cargo = std::fs::read_to_string(format!("{root}/generated/hexa-nnppnp-failure/Cargo.toml"))
        .expect("Cargo.toml");
    let recorded = Recorded::parse(&cargo).expect("metadata");
    let text = std::fs::read_to_string(format!("{root}/{}", recorded.model)).expect("model file");
    let o = recorded.options(&text, "hexa-nnppnp-failure");
    let mut law = FailureReference::for_options(&o, FAILURE_DEFAULT_GAINS).expect("reference law");
    let per_step = allocations(1000, || {
        black_box(law.step(black_box(&x), black_box(&r)));
    }) as f64
        / 1000.0;
    eprintln!(
        "hexa-nnppnp-failure: reference law allocates {per_step} times per step; generated 0"
    );
    c.bench_function("hexa-nnppnp-failure reference step", |b| {
        b.iter(|| law.step(black_box(&x), black_box(&r)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
