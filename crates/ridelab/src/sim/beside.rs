//! A sink fed beside the stepping: the loop on this thread hands its samples in chunks to a
//! second thread that consumes them in order, so that a single long ride uses two cores and
//! gives the same numbers as a serial loop (the sink sees the same samples in the same order).
//!
//! The other way round, [`run_ahead`] runs a source ahead of the stepping on a second thread (the
//! truck's floor, [`FloorTrack`](super::FloorTrack), ahead of the seat that rides it).
//!
//! The chunks circulate in a fixed set of buffers (allocated once, then recycled), so the hot
//! loop stays free of allocation; a push or a pull is a memory access and a length check.

use std::sync::mpsc::{sync_channel, Receiver, SyncSender};

/// Samples per chunk handed over.
const CHUNK: usize = 8192;

/// Buffers in circulation: one being filled, the others queued or being consumed.
const BUFFERS: usize = 4;

/// The stepping side of [`run_beside`]: where the loop pushes its samples.
#[derive(Debug)]
pub struct Beside<T> {
    buf: Vec<T>,
    full: SyncSender<Vec<T>>,
    empty: Receiver<Vec<T>>,
}

impl<T> Beside<T> {
    /// Hands `sample` to the sink (with the chunk it completes).
    #[inline(always)]
    pub fn push(&mut self, sample: T) {
        self.buf.push(sample);
        if self.buf.len() == CHUNK {
            self.hand_over();
        }
    }

    /// Sends the filled buffer and takes an empty one (a fresh one only if the sink thread is
    /// gone, which [`run_beside`] then reports).
    #[cold]
    fn hand_over(&mut self) {
        let next = self.empty.recv().unwrap_or_else(|_| Vec::with_capacity(CHUNK));
        let full = std::mem::replace(&mut self.buf, next);
        // A closed channel means the sink panicked; the join below resumes its panic.
        let _ = self.full.send(full);
    }
}

/// Runs `body` on this thread and `sink` on a second one, fed in order with every sample that
/// `body` pushes; returns what `body` returns once the sink has consumed the last sample.
pub fn run_beside<T: Send, R>(mut sink: impl FnMut(&T) + Send, body: impl FnOnce(&mut Beside<T>) -> R) -> R {
    std::thread::scope(|scope| {
        let (full_tx, full_rx) = sync_channel::<Vec<T>>(BUFFERS);
        let (empty_tx, empty_rx) = sync_channel::<Vec<T>>(BUFFERS);
        for _ in 1..BUFFERS {
            // The receiver is alive and the channel has room: this cannot fail.
            let _ = empty_tx.send(Vec::with_capacity(CHUNK));
        }
        let consumer = scope.spawn(move || {
            for mut chunk in full_rx {
                chunk.iter().for_each(&mut sink);
                chunk.clear();
                let _ = empty_tx.send(chunk);
            }
        });
        let mut feed = Beside { buf: Vec::with_capacity(CHUNK), full: full_tx, empty: empty_rx };
        let out = body(&mut feed);
        let Beside { buf, full, .. } = feed;
        if !buf.is_empty() {
            let _ = full.send(buf);
        }
        drop(full);
        if let Err(panic) = consumer.join() {
            std::panic::resume_unwind(panic);
        }
        out
    })
}

/// Items per chunk a source hands ahead. Small, so that the buffers in circulation stay in the
/// cores' caches: a floor step is 128 bytes, 32 KiB a chunk. A 10 000 s ride took 1.1–1.25 s
/// at 128 and 1.5–2.1 s at 1024 (3 runs each, 2 cores), the source stalling on the lines that
/// the other core last read.
const AHEAD_CHUNK: usize = 256;

/// The stepping side of [`run_ahead`]: where the loop pulls the source's items, in order.
#[derive(Debug)]
pub struct Ahead<T> {
    buf: Vec<T>,
    at: usize,
    full: Receiver<Vec<T>>,
    empty: SyncSender<Vec<T>>,
}

impl<T: Copy> Ahead<T> {
    /// The next item; `None` after the last.
    #[inline(always)]
    pub fn pull(&mut self) -> Option<T> {
        if self.at == self.buf.len() && !self.take_next() {
            return None;
        }
        self.at += 1;
        Some(self.buf[self.at - 1])
    }

    /// Returns the consumed buffer and takes the next filled one (false: the source is done).
    #[cold]
    fn take_next(&mut self) -> bool {
        let Ok(next) = self.full.recv() else { return false };
        let used = std::mem::replace(&mut self.buf, next);
        // A closed channel means the source is done or panicked; the join reports a panic.
        let _ = self.empty.send(used);
        self.at = 0;
        !self.buf.is_empty()
    }
}

/// Runs `source` on a second thread, `items` of its items ahead of `body` on this one, which
/// pulls them in order from its [`Ahead`]; returns what `body` returns. `source` fills a slice
/// with its next items each time (the same items in the same order as a serial loop calling it
/// on slices of any length). A `body` that returns or unwinds early stops the source.
pub fn run_ahead<T: Copy + Default + Send, R>(
    items: usize,
    mut source: impl FnMut(&mut [T]) + Send,
    body: impl FnOnce(&mut Ahead<T>) -> R,
) -> R {
    std::thread::scope(|scope| {
        let (full_tx, full_rx) = sync_channel::<Vec<T>>(BUFFERS);
        let (empty_tx, empty_rx) = sync_channel::<Vec<T>>(BUFFERS);
        for _ in 1..BUFFERS {
            let _ = empty_tx.send(vec![T::default(); AHEAD_CHUNK]);
        }
        let producer = scope.spawn(move || {
            let mut left = items;
            while left > 0 {
                // The consumer is gone (done or unwinding): stop.
                let Ok(mut buf) = empty_rx.recv() else { return };
                let n = left.min(AHEAD_CHUNK);
                buf.resize(n, T::default());
                source(&mut buf);
                left -= n;
                if full_tx.send(buf).is_err() {
                    return;
                }
            }
        });
        let mut ahead = Ahead { buf: Vec::new(), at: 0, full: full_rx, empty: empty_tx };
        let out = body(&mut ahead);
        drop(ahead);
        if let Err(panic) = producer.join() {
            std::panic::resume_unwind(panic);
        }
        out
    })
}

/// Hands `consume` the `total` items `chunk` at a time (each chunk with the index of its first
/// item) while `make` fills the next chunk beside it on the thread pool (`rayon::join`); `done`
/// after each chunk, with the items consumed so far. `make` fills consecutive slices in order,
/// so the items are those of a serial loop. The pool's version of [`run_ahead`], for work that
/// is itself parallel (the rides of one floor, a batch's lanes).
pub fn run_ahead_in_pool<I: Copy + Default + Send + Sync>(
    total: usize,
    chunk: usize,
    mut make: impl FnMut(&mut [I], usize) + Send,
    mut consume: impl FnMut(&[I], usize) + Send,
    mut done: impl FnMut(usize),
) {
    let len = |first: usize| chunk.min(total - first);
    let mut now = vec![I::default(); chunk.min(total)];
    let mut next = now.clone();
    if total > 0 {
        make(&mut now[..len(0)], 0);
    }
    for first in (0..total).step_by(chunk) {
        let following = first + len(first);
        let (input, into, make, consume) = (&now[..len(first)], &mut next, &mut make, &mut consume);
        rayon::join(
            move || consume(input, first),
            move || {
                if following < total {
                    make(&mut into[..len(following)], following);
                }
            },
        );
        std::mem::swap(&mut now, &mut next);
        done(following);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn in_the_pool_every_item_is_consumed_once_in_order() {
        for n in [0, 1, 99, 100, 101, 905] {
            let mut next = 0usize;
            let make = |out: &mut [usize], first: usize| {
                assert_eq!(first, next, "made in order");
                out.iter_mut().for_each(|x| {
                    *x = next;
                    next += 1;
                })
            };
            let mut got = Vec::new();
            let mut told = Vec::new();
            run_ahead_in_pool(
                n,
                100,
                make,
                |chunk: &[usize], first| {
                    assert_eq!(chunk.first().copied().unwrap_or(first), first);
                    got.extend_from_slice(chunk)
                },
                |done| told.push(done),
            );
            assert_eq!(got, (0..n).collect::<Vec<_>>(), "n = {n}");
            assert_eq!(told, (1..=n.div_ceil(100)).map(|k| (100 * k).min(n)).collect::<Vec<_>>());
        }
    }

    #[test]
    fn the_body_pulls_every_item_in_order_and_an_early_stop_ends_the_source() {
        for n in [0, 1, AHEAD_CHUNK - 1, AHEAD_CHUNK, AHEAD_CHUNK + 1, 9 * AHEAD_CHUNK + 5] {
            let mut next = 0usize;
            let source = |out: &mut [usize]| {
                out.iter_mut().for_each(|x| {
                    *x = next;
                    next += 1;
                })
            };
            let got = run_ahead(n, source, |a| std::iter::from_fn(|| a.pull()).collect::<Vec<_>>());
            assert_eq!(got, (0..n).collect::<Vec<_>>(), "n = {n}");
        }
        // A body that stops after 3 items of a source of 10⁹ returns at once.
        let first =
            run_ahead(1_000_000_000, |out: &mut [u8]| out.fill(7), |a| [a.pull(), a.pull(), a.pull()]);
        assert_eq!(first, [Some(7); 3]);
        let r = std::panic::catch_unwind(|| {
            run_ahead(usize::MAX, |out: &mut [u8]| out.fill(1), |_| panic!("the consumer failed"))
        });
        assert!(r.is_err());
    }

    #[test]
    fn the_sink_sees_every_sample_in_order_across_chunk_boundaries() {
        for n in [0, 1, CHUNK - 1, CHUNK, CHUNK + 1, 5 * CHUNK + 7] {
            let mut seen = Vec::new();
            let pushed = run_beside(
                |x: &usize| seen.push(*x),
                |feed| {
                    (0..n).for_each(|i| feed.push(i));
                    n
                },
            );
            assert_eq!(pushed, n);
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "n = {n}");
        }
    }

    #[test]
    fn a_panicking_sink_is_reported_not_hung() {
        let r = std::panic::catch_unwind(|| {
            run_beside(
                |x: &usize| assert!(*x < 3000, "sink failed at {x}"),
                |feed| (0..10 * CHUNK).for_each(|i| feed.push(i)),
            )
        });
        assert!(r.is_err());
    }
}
