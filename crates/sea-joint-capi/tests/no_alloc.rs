//! `sea_coupler_step` and `sea_coupler_step_detailed` allocate nothing once the coupler's
//! buffers have grown to the `n` used. A counting global allocator (local to this test binary)
//! counts the allocations made on this test's thread while it steps.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ptr;

use sea_joint_c::*;

/// The system allocator, counting the allocations of threads that asked for it.
struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    // `try_with`: the slots may be gone during thread teardown.
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
    }
}

// SAFETY: every call is forwarded to `System` unchanged; counting touches only `const`
// thread-locals without destructors, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: forwarded with the caller's pointer, layout and size.
        unsafe { System.realloc(p, layout, new_size) }
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: forwarded with the caller's pointer and layout.
        unsafe { System.dealloc(p, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made on this thread while `f` runs.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(Cell::get)
}

#[test]
fn coupler_step_does_not_allocate() {
    let mut params = ptr::null_mut();
    let mut joints = [ptr::null_mut(); 3];
    // SAFETY: valid pointers; every handle is freed once at the end.
    unsafe {
        assert_eq!(
            sea_params_preset(c"williamson1995".as_ptr(), &mut params),
            SeaStatus::SEA_OK
        );
        for (k, j) in joints.iter_mut().enumerate() {
            assert_eq!(
                sea_joint_new_with_seed(params, 50 + k as u64, j),
                SeaStatus::SEA_OK
            );
            assert_eq!(
                sea_joint_command_torque(*j, 0.1 * k as f64 - 0.1),
                SeaStatus::SEA_OK
            );
        }
    }
    let mut coupler = ptr::null_mut();
    // SAFETY: writable out.
    assert_eq!(unsafe { sea_coupler_new(&mut coupler) }, SeaStatus::SEA_OK);
    let w = [2.0, 0.5, 0.1, 0.5, 3.0, 0.2, 0.1, 0.2, 1.5];
    let dv = [1e-4, -2e-4, 5e-5];
    let mut tau = [0.0; 3];
    let mut out = [SeaCoupledOutput::default(); 3];
    let mut report = SeaCoupledReport::default();
    let mut step = |i: usize, n: usize| {
        let t = i as f64 * 1e-3;
        let q = [0.1 * t, -0.2 * t, 0.05 * t];
        let qd = [0.1, -0.2, 0.05];
        // SAFETY: live coupler and distinct live joints; arrays of at least the stated sizes.
        let (a, b) = unsafe {
            (
                sea_coupler_step(
                    coupler,
                    joints.as_ptr(),
                    n,
                    1e-3,
                    2,
                    q.as_ptr(),
                    qd.as_ptr(),
                    w.as_ptr(),
                    dv.as_ptr(),
                    tau.as_mut_ptr(),
                ),
                sea_coupler_step_detailed(
                    coupler,
                    joints.as_ptr(),
                    n,
                    1e-3,
                    2,
                    q.as_ptr(),
                    qd.as_ptr(),
                    w.as_ptr(),
                    dv.as_ptr(),
                    out.as_mut_ptr(),
                    &mut report,
                ),
            )
        };
        assert_eq!((a, b), (SeaStatus::SEA_OK, SeaStatus::SEA_OK));
    };
    // The first step at the largest `n` grows the buffers.
    step(0, 3);
    let during = allocations(|| {
        for i in 1..500 {
            // Smaller bodies reuse the buffers too.
            step(i, 1 + i % 3);
        }
    });
    assert_eq!(during, 0, "the per-step path allocated {during} times");
    assert!(tau
        .iter()
        .chain(out.iter().map(|o| &o.torque_nm))
        .all(|t| t.is_finite()));
    // SAFETY: live handles, freed once.
    unsafe {
        sea_coupler_free(coupler);
        for j in joints {
            sea_joint_free(j);
        }
        sea_params_free(params);
    }
}

#[test]
fn the_counter_counts() {
    let n = allocations(|| drop(std::hint::black_box(vec![1u8; 16])));
    assert_eq!(n, 1);
}
