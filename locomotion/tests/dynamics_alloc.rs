//! The DeNOC routines allocate nothing once the workspace is built (counted by a global
//! allocator of this test binary, which holds only this test).
mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use locomotion::dynamics::{DynamicsWorkspace, TipWrench, convective, forward_dynamics, inverse_dynamics, mass_matrix};
use nalgebra::Vector3;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
thread_local! {
    // Count only on the test's own thread (the harness may allocate on others).
    static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn id_fd_gim_and_h_do_not_allocate() {
    let mut r = common::rng(41);
    let chain = common::random_chain(&mut r, 6);
    let q = common::random_vec(&mut r, 6, 2.0);
    let qd = common::random_vec(&mut r, 6, 2.0);
    let qdd = common::random_vec(&mut r, 6, 2.0);
    let tip = TipWrench { force: Vector3::new(1.0, 2.0, 3.0), moment: Vector3::zeros(), point: Vector3::zeros() };
    let g = Vector3::new(0.0, 0.0, -9.81);
    let mut ws = DynamicsWorkspace::new(&chain).unwrap();
    let mut tau = [0.0; 6];
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for _ in 0..10 {
        let t = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, g, Some(&tip)).unwrap();
        tau.copy_from_slice(t.as_slice());
        forward_dynamics(&chain, &mut ws, &q, &qd, &tau, g, Some(&tip)).unwrap();
        mass_matrix(&chain, &mut ws, &q).unwrap();
        convective(&chain, &mut ws, &q, &qd, g).unwrap();
    }
    COUNTING.with(|c| c.set(false));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "the dynamics routines allocated");
}
