//! Which holes are smoothed against each other: a k-nearest-neighbour rule on the collars.
//!
//! Each hole is paired with its `k` nearest holes by collar distance in the face plane
//! (X_G, Y_G; Z_G is ignored, since the face's unevenness is what we compensate). The
//! relation is made symmetric: a pair is kept when either hole counts the other among its
//! `k` nearest. Ties in distance go to the lower index, so the pairs are deterministic.
//! This needs no triangulation, and for a drilling pattern (a roughly even spread of
//! holes) k = 4 links every hole to its ring of neighbours.

use nalgebra::Point3;

/// Neighbour pairs `(i, j)`, `i < j`, sorted, each once. O(n² log n); 400 holes take well
/// under a millisecond.
pub fn neighbour_pairs(collars_in_face_mm: &[Point3<f64>], k: usize) -> Vec<(usize, usize)> {
    let n = collars_in_face_mm.len();
    let mut pairs = Vec::with_capacity(n * k);
    let mut others: Vec<(f64, usize)> = Vec::with_capacity(n);
    for (i, a) in collars_in_face_mm.iter().enumerate() {
        others.clear();
        others.extend(
            collars_in_face_mm
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(j, b)| ((a.x - b.x).hypot(a.y - b.y), j)),
        );
        others.sort_by(|p, q| p.0.total_cmp(&q.0).then(p.1.cmp(&q.1)));
        pairs.extend(others.iter().take(k).map(|&(_, j)| (i.min(j), i.max(j))));
    }
    pairs.sort_unstable();
    pairs.dedup();
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(xs: &[f64]) -> Vec<Point3<f64>> {
        xs.iter().map(|&x| Point3::new(x, 0.0, 0.0)).collect()
    }

    #[test]
    fn a_row_links_each_hole_to_the_next() {
        assert_eq!(
            neighbour_pairs(&row(&[0.0, 100.0, 200.0, 300.0]), 1),
            vec![(0, 1), (1, 2), (2, 3)]
        );
    }

    #[test]
    fn pairs_are_symmetric_and_unique() {
        // Hole 3 is far away: its nearest is 2, which does not count 3 among its own nearest.
        let pairs = neighbour_pairs(&row(&[0.0, 100.0, 200.0, 1000.0]), 1);
        assert_eq!(pairs, vec![(0, 1), (1, 2), (2, 3)]);
    }

    #[test]
    fn face_unevenness_does_not_change_the_pairs() {
        let mut collars = row(&[0.0, 100.0, 250.0]);
        collars[2].z = -500.0;
        assert_eq!(neighbour_pairs(&collars, 1), vec![(0, 1), (1, 2)]);
    }

    #[test]
    fn k_beyond_the_pattern_gives_every_pair() {
        assert_eq!(
            neighbour_pairs(&row(&[0.0, 1.0, 2.0]), 10),
            vec![(0, 1), (0, 2), (1, 2)]
        );
        assert!(neighbour_pairs(&row(&[0.0]), 4).is_empty());
    }
}
