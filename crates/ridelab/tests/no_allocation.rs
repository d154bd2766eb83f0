//! The hot loop does not touch the heap: a counting allocator watches a thousand coupled
//! truck + seat + SMC steps (and the controller samples in them).

use ridelab::control::{AnyController, ControllerKind, SemiActiveActuator};
use ridelab::experiments::ride;
use ridelab::scenario::Scenario;
use ridelab::sim::{ClosedLoop, RidePlant, RideState};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn coupled_steps_do_not_allocate() {
    for kind in [ControllerKind::Smc, ControllerKind::Skyhook, ControllerKind::Passive] {
        let s = Scenario::default();
        let (_, road) = ride::road_signal(&s, None).unwrap();
        let damper = s.damper_model();
        let plant = RidePlant { model: s.ride_model(), damper, road: &road };
        let controller = AnyController::build(kind, &s).unwrap();
        let mut lp =
            ClosedLoop::new(plant, controller, SemiActiveActuator::new(damper, 0.01), 1e-3, 500.0).unwrap();
        let mut x = RideState::zeros();
        let before = allocations();
        for i in 0..1000 {
            x = lp.step(i as f64 * 1e-3, &x);
        }
        let during = allocations() - before;
        assert!(x.iter().all(|v| v.is_finite()));
        assert_eq!(during, 0, "{kind:?}: {during} heap allocations in 1000 steps");
        // The counter does see allocations.
        let v = std::hint::black_box(vec![0u8; 16]);
        assert!(allocations() > before && v.len() == 16);
    }
}
