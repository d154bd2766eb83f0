//! A sink fed beside the stepping: the loop on this thread hands its samples in chunks to a
//! second thread that consumes them in order, so that a single long ride uses two cores and
//! gives the same numbers as a serial loop (the sink sees the same samples in the same order).
//!
//! The chunks circulate in a fixed set of buffers (allocated once, then recycled), so the hot
//! loop stays free of allocation; a push is a store and a length check.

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

#[cfg(test)]
mod tests {
    use super::*;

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
