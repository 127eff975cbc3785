{{ banner }}
//! The C API of `{{ crate_name }}`: `unsafe extern "C"` functions (unsafe to call from
//! Rust: each trusts the caller's pointers, as C does) over `#[repr(C)]` structs,
//! built as the static library `lib{{ lib }}_c.a` (`cargo build --release` in this
//! directory) and declared in `include/{{ lib }}.h`, which cbindgen generates from this
//! file. Owns: the boundary only; the law is the Rust crate's `Controller`, stepped
//! exactly as Rust callers step it, so C and Rust outputs are equal bit for bit.
//! Invariants: no allocation (the state is the caller's memory, static or on the
//! stack); a null pointer or a state `{{ lib }}_init` has not written is refused, never
//! dereferenced as a controller; a non-finite input keeps the crate's fault behaviour
//! (state untouched, last command held, fault flag raised); no panic crosses the
//! boundary: the package is built with `panic = "abort"` and its handler calls the C
//! library's `abort()` (with the feature `panic-is-link-error` it calls an undefined
//! symbol, so a link with `--gc-sections` proves that no panic is reachable).

#![no_std]
#![allow(non_camel_case_types)]

use {{ lib }}::constants::{M, N};
use {{ lib }}::{Controller, OUT};

/// Plant states: the length of `{{ lib }}_input.x`.
pub const {{ up }}_N: usize = {{ n }};
/// References (outputs tracked): the length of `{{ lib }}_input.r`.
pub const {{ up }}_M: usize = {{ m }};
/// Commands: the length of `{{ lib }}_output.u` ({{ out_doc }}).
pub const {{ up }}_OUT: usize = {{ out }};
/// 8-byte words of a state's storage: at least the controller's size (checked when
/// this package compiles).
pub const {{ up }}_STATE_WORDS: usize = {{ words }};

const _: () = assert!({{ up }}_N == N);
const _: () = assert!({{ up }}_M == M);
const _: () = assert!({{ up }}_OUT == OUT);
const STORAGE_BYTES: usize = 8 * {{ up }}_STATE_WORDS;
const _: () = assert!(size_of::<Controller>() <= STORAGE_BYTES);
const _: () = assert!(align_of::<Controller>() <= 8);

/// Marks a state that `{{ lib }}_init` has written.
const MAGIC: u64 = 0x{{ magic }};

/// One controller: estimates, filter states and the last command, in memory the caller
/// owns. Opaque: only the functions below read or write it.
#[repr(C)]
pub struct {{ lib }}_state {
    magic: u64,
    storage: [u64; {{ up }}_STATE_WORDS],
}

/// One sample's input: the state deviation x from the trim and the reference r.
#[repr(C)]
pub struct {{ lib }}_input {
    pub x: [f64; {{ up }}_N],
    pub r: [f64; {{ up }}_M],
}

/// One sample's command: the deviation from the trim ({{ out_doc }}).
#[repr(C)]
pub struct {{ lib }}_output {
    pub u: [f64; {{ up }}_OUT],
}

/// The controller inside an initialised state; `None` for null or a state not written by init.
///
/// # Safety
/// `state` is null or points to a `{{ lib }}_state` the caller owns.
{{ sig_controller }}
    if state.is_null() {
        return None;
    }
    // SAFETY: `state` points to a `{{ lib }}_state` (the contract); its first word is
    // always readable.
    let magic = unsafe { core::ptr::addr_of!((*state).magic).read() };
    // The storage is 8-aligned and at least the controller's size (the asserts above).
    (magic == MAGIC).then(|| unsafe { core::ptr::addr_of_mut!((*state).storage) }.cast())
}

/// Writes a new controller (`Controller::new()`: the nominal estimates, filters at rest,
/// the crate's default gains) into `state`. A null `state` is ignored.
///
/// # Safety
/// `state` is null or points to writable memory of a `{{ lib }}_state`.
#[unsafe(no_mangle)]
{{ sig_init }}
    if state.is_null() {
        return;
    }
    // SAFETY: `state` is writable (the contract); the storage holds a controller (size
    // and alignment asserted above), written whole before the marker says so.
    unsafe {
        core::ptr::addr_of_mut!((*state).storage)
            .cast::<Controller>()
            .write(Controller::new());
        core::ptr::addr_of_mut!((*state).magic).write(MAGIC);
    }
}

/// Back to the state `init` writes, keeping the gains. Ignored for a null or
/// uninitialised state.
///
/// # Safety
/// `state` is null or points to a `{{ lib }}_state` the caller owns.
#[unsafe(no_mangle)]
{{ sig_reset }}
    // SAFETY: the contract; an initialised state holds a controller (`controller`).
    if let Some(c) = unsafe { controller(state) } {
        unsafe { (*c).reset() }
    }
}

/// One sample: writes the command for `input` into `output` and returns true when the
/// step was accepted. False when it was rejected (a non-finite input or result: the
/// state is unchanged, `output` holds the last command and the fault flag is raised),
/// or when a pointer is null or the state uninitialised (nothing is written).
///
/// # Safety
/// Each pointer is null or points to an object of its type that the caller owns.
#[unsafe(no_mangle)]
{{ sig_step }}
    // SAFETY: the contract; an initialised state holds a controller (`controller`).
    let Some(c) = (unsafe { controller(state) }) else {
        return false;
    };
    if input.is_null() || output.is_null() {
        return false;
    }
    // SAFETY: non-null `input` and `output` are the caller's objects (the contract).
    unsafe {
        (*output).u = (*c).step(&(*input).x, &(*input).r);
        !(*c).fault()
    }
}

/// Whether the last step was rejected; true for a null or uninitialised state.
///
/// # Safety
/// `state` is null or points to a `{{ lib }}_state` the caller owns.
#[unsafe(no_mangle)]
{{ sig_fault }}
    // SAFETY: the contract; the controller is only read.
    unsafe { controller(state.cast_mut()) }.is_none_or(|c| unsafe { (*c).fault() })
}

/// Rejected steps since `init` or `reset` (saturating); 0 for a null or uninitialised state.
///
/// # Safety
/// `state` is null or points to a `{{ lib }}_state` the caller owns.
#[unsafe(no_mangle)]
{{ sig_fault_count }}
    // SAFETY: as for `{{ lib }}_fault`.
    unsafe { controller(state.cast_mut()) }.map_or(0, |c| unsafe { (*c).fault_count() })
}

#[cfg(not(feature = "panic-is-link-error"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "C" {
        fn abort() -> !;
    }
    // SAFETY: the C library's abort() takes nothing and does not return.
    unsafe { abort() }
}

#[cfg(feature = "panic-is-link-error")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "C" {
        fn {{ lib }}_a_panic_is_reachable() -> !;
    }
    // SAFETY: never linked: a reachable panic makes the link fail, by design.
    unsafe { {{ lib }}_a_panic_is_reachable() }
}
