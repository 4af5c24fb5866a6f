//! The kick of the safe-timeline search's restarts (iterated local search): when the levels
//! end in a local optimum with budget left, the search moves a run of one to three holes of
//! the best orders found to a place on the other boom and descends again from there. The
//! places come from a fixed-seed generator, so a search is still deterministic.

use super::super::model::{BOOMS, Problem};

/// A fixed-seed generator of the kicks (64-bit linear congruential, Knuth's constants).
#[derive(Debug, Clone)]
pub(super) struct Kicks {
    state: u64,
}

impl Default for Kicks {
    fn default() -> Self {
        Kicks {
            state: 0x9e37_79b9_7f4a_7c15,
        }
    }
}

impl Kicks {
    /// A number in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        self.state = self
            .state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        // The high bits are the generator's good ones.
        (self.state >> 33) as usize % n
    }

    /// `orders` with a run of one to three holes of a boom moved to a place on the other
    /// boom that reaches them all; `None` when twenty draws find no such run (every boom
    /// empty, or holes only one boom reaches).
    pub(super) fn kick(
        &mut self,
        p: &Problem,
        orders: &[Vec<usize>; BOOMS],
    ) -> Option<[Vec<usize>; BOOMS]> {
        for _ in 0..20 {
            let mut k = self.below(BOOMS);
            if orders[k].is_empty() {
                k = 1 - k;
            }
            let m = orders[k].len();
            if m == 0 {
                return None;
            }
            let len = (1 + self.below(3)).min(m);
            let i = self.below(m - len + 1);
            let o = 1 - k;
            if !orders[k][i..i + len].iter().all(|&h| p.reaches(o, h)) {
                continue;
            }
            let mut c = orders.clone();
            let run: Vec<usize> = c[k].drain(i..i + len).collect();
            let at = self.below(c[o].len() + 1);
            c[o].splice(at..at, run);
            return Some(c);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::model::uniform_instance;

    #[test]
    fn a_kick_moves_a_run_to_the_other_boom_and_keeps_every_hole_where_it_is_reached() {
        let mut inst = uniform_instance(vec![1.0; 9], Vec::new());
        // Holes 0-2 only the left boom reaches.
        for h in 0..3 {
            inst.holes[h].drill_s[1] = None;
        }
        let p = Problem::new(&inst).expect("valid");
        let orders = [vec![0, 1, 2, 3, 4], vec![5, 6, 7, 8]];
        let mut kicks = Kicks::default();
        let mut again = Kicks::default();
        for _ in 0..200 {
            let c = kicks.kick(&p, &orders).expect("a kick");
            // The same seed gives the same kicks.
            assert_eq!(again.kick(&p, &orders), Some(c.clone()));
            let mut all: Vec<usize> = c.iter().flatten().copied().collect();
            all.sort_unstable();
            assert_eq!(all, (0..9).collect::<Vec<_>>());
            for (k, order) in c.iter().enumerate() {
                assert!(order.iter().all(|&h| p.reaches(k, h)), "{c:?}");
            }
            // One run of one to three holes changed boom.
            let moved = (0..BOOMS)
                .map(|k| c[k].iter().filter(|h| !orders[k].contains(h)).count())
                .sum::<usize>();
            assert!((1..=3).contains(&moved), "{c:?}");
        }
        // No boom but the left reaches anything: nothing to kick.
        let mut inst = uniform_instance(vec![1.0; 3], Vec::new());
        for hole in &mut inst.holes {
            hole.drill_s[1] = None;
        }
        let p = Problem::new(&inst).expect("valid");
        assert_eq!(Kicks::default().kick(&p, &[vec![0, 1, 2], vec![]]), None);
    }
}
