//! `step` of every generated controller against the engine's reference law
//! (dynamic matrices: `MracReference`, `FailureReference`). A counting allocator asserts that the generated `step`
//! allocates nothing; the reference's allocations per step are printed beside it.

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

fn bench(c: &mut Criterion) {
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
