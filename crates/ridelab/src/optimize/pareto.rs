//! The non-dominated points of two objectives, both minimised.

/// Indices of the points no other point is at least as good as in both coordinates and better in
/// one, by the first coordinate ascending (ties: the earlier index first; exact duplicates kept).
pub fn front(points: &[(f64, f64)]) -> Vec<usize> {
    let dominates = |a: (f64, f64), b: (f64, f64)| a.0 <= b.0 && a.1 <= b.1 && (a.0 < b.0 || a.1 < b.1);
    let mut out: Vec<usize> =
        (0..points.len()).filter(|&i| !points.iter().any(|&p| dominates(p, points[i]))).collect();
    out.sort_by(|&a, &b| points[a].0.total_cmp(&points[b].0).then(a.cmp(&b)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a brute-force reading of the definition on a set whose front is known: the lower
    /// left staircase of a grid with dominated points inside it.
    #[test]
    fn the_front_is_the_staircase_of_non_dominated_points() {
        let pts = [(3.0, 1.0), (1.0, 3.0), (2.0, 2.0), (2.5, 2.5), (3.0, 3.0), (1.0, 3.5), (2.0, 2.0)];
        assert_eq!(front(&pts), vec![1, 2, 6, 0]);
        assert!(front(&[]).is_empty());
        assert_eq!(front(&[(1.0, 1.0)]), vec![0]);
    }
}
