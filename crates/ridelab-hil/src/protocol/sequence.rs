//! Sequence numbers: u32 ticks that wrap after 0xFFFFFFFF, compared in serial-number arithmetic
//! (RFC 1982): `a` is after `b` when the forward distance from `b` to `a` is under 2^31.

/// The signed distance from `b` to `a` on the 2^32 circle (positive: `a` is after `b`).
#[inline]
pub fn distance(a: u32, b: u32) -> i32 {
    a.wrapping_sub(b) as i32
}

/// What a received sequence number is, against those seen before.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// Not seen before; `out_of_order` when a later one came first.
    Fresh {
        /// A later number was received before this one.
        out_of_order: bool,
    },
    /// Seen before.
    Duplicate,
    /// Older than the window of remembered numbers: cannot be told from a duplicate.
    Stale,
}

/// The highest number received and a bitmap of the 64 up to it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SeenWindow {
    highest: Option<u32>,
    seen: u64,
}

impl SeenWindow {
    /// Records `seq`.
    pub fn mark(&mut self, seq: u32) -> Mark {
        let Some(h) = self.highest else {
            self.highest = Some(seq);
            self.seen = 1;
            return Mark::Fresh { out_of_order: false };
        };
        let d = distance(seq, h);
        if d > 0 {
            let shift = d as u32;
            self.seen = if shift >= 64 { 0 } else { self.seen << shift };
            self.seen |= 1;
            self.highest = Some(seq);
            return Mark::Fresh { out_of_order: false };
        }
        let back = d.unsigned_abs();
        if back >= 64 {
            return Mark::Stale;
        }
        let bit = 1u64 << back;
        if self.seen & bit != 0 {
            return Mark::Duplicate;
        }
        self.seen |= bit;
        Mark::Fresh { out_of_order: back > 0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Any run of consecutive numbers, wherever it starts (across the wrap too), is fresh and in
        /// order once, then duplicate.
        #[test]
        fn consecutive_numbers_across_the_wrap(start in any::<u32>(), n in 1u32..300) {
            let mut w = SeenWindow::default();
            for i in 0..n {
                prop_assert_eq!(w.mark(start.wrapping_add(i)), Mark::Fresh { out_of_order: false });
            }
            for i in n.saturating_sub(64)..n {
                prop_assert_eq!(w.mark(start.wrapping_add(i)), Mark::Duplicate);
            }
        }

        /// A number skipped and received later within the window is fresh, out of order, once.
        #[test]
        fn a_late_number_within_the_window(start in any::<u32>(), skip in 0u32..60, after in 1u32..4) {
            let mut w = SeenWindow::default();
            for i in 0..=skip + after {
                if i != skip {
                    w.mark(start.wrapping_add(i));
                }
            }
            let late = start.wrapping_add(skip);
            prop_assert_eq!(w.mark(late), Mark::Fresh { out_of_order: true });
            prop_assert_eq!(w.mark(late), Mark::Duplicate);
        }

        #[test]
        fn distance_is_antisymmetric_and_wraps(a in any::<u32>(), d in -1_000_000i32..1_000_000) {
            let b = a.wrapping_add(d as u32);
            prop_assert_eq!(distance(b, a), d);
            prop_assert_eq!(distance(a, b), -d);
        }
    }

    #[test]
    fn the_counters_stay_right_after_0xffffffff() {
        let mut w = SeenWindow::default();
        assert_eq!(w.mark(u32::MAX - 1), Mark::Fresh { out_of_order: false });
        assert_eq!(w.mark(u32::MAX), Mark::Fresh { out_of_order: false });
        assert_eq!(w.mark(0), Mark::Fresh { out_of_order: false });
        assert_eq!(w.mark(1), Mark::Fresh { out_of_order: false });
        assert_eq!(w.mark(u32::MAX), Mark::Duplicate);
        assert_eq!(w.mark(u32::MAX - 100), Mark::Stale);
        assert_eq!(distance(0, u32::MAX), 1);
    }
}
