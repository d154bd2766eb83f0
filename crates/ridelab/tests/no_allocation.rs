//! The hot loop does not touch the heap: a counting allocator watches a thousand coupled
//! truck + seat + SMC steps (and the controller samples in them).

use ridelab::control::ControllerKind;
use ridelab::ride::{self, RideConfig};
use ridelab::sim::ClosedLoop;
use ridelab::System;
use std::alloc::{GlobalAlloc, Layout, System as Heap};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { Heap.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { Heap.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// The heap allocations of 1000 calls of `step`.
fn allocations_in(mut step: impl FnMut()) -> usize {
    let before = allocations();
    for _ in 0..1000 {
        step();
    }
    allocations() - before
}

#[test]
fn coupled_steps_do_not_allocate() {
    for kind in [ControllerKind::Smc, ControllerKind::Skyhook, ControllerKind::Passive] {
        let mut s = System::default();
        s.er_damper = s.er_damper.with_field_lag(0.01);
        let (_, road) = ride::RideRoad::sample(&s, &RideConfig::default(), None).unwrap();
        let controller = s.controller(kind).unwrap();
        let mut lp = ClosedLoop::new(s.ride_plant(&road), controller, 1e-3, 500.0).unwrap();
        let during = allocations_in(|| {
            lp.step();
        });
        assert!(lp.is_finite());
        assert_eq!(during, 0, "{kind:?}: {during} heap allocations in 1000 steps");
        // The counter does see allocations.
        let v = allocations_in(|| {
            std::hint::black_box(vec![0u8; 16]);
        });
        assert_eq!(v, 1000);
    }
}

#[test]
fn steps_of_a_users_seat_do_not_allocate() {
    // An air spring, friction, buffers, a dyno-table damper and the end-stop guard.
    let mut sc = ridelab::scenario::Scenario::default();
    sc.set_many(&[
        ("seat.spring.model", "air"),
        ("seat.friction.force_n", "60"),
        ("seat.end_stops.model", "hunt-crossley"),
        ("control.end_stop_guard.margin_m", "0.01"),
        ("damper.model", "table"),
        ("damper.table.file", concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/damper_table_mr.csv")),
        ("damper.table.command_signal", "current_a"),
    ])
    .unwrap();
    let s = sc.system().unwrap();
    let (_, road) = ride::RideRoad::sample(&s, &RideConfig::default(), None).unwrap();
    let controller = s.controller(ControllerKind::Smc).unwrap();
    ridelab::with_seat!(s, |seat| {
        let plant =
            ridelab::sim::SeatOn { base: ridelab::sim::TruckOnRoad { truck: s.truck, road: &road }, seat };
        let mut lp = ClosedLoop::new(plant, controller, 1e-3, 1000.0).unwrap();
        let during = allocations_in(|| {
            lp.step();
        });
        assert!(lp.is_finite());
        assert_eq!(during, 0, "{during} heap allocations in 1000 steps");
    });
}
