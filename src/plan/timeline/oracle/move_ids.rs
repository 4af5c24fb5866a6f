//! Move ids by the spots they join, for the oracle's cache.

/// Move ids by (from spot, to spot), dense: spots are few (holes and the park).
pub(super) struct MoveIds {
    spots: usize,
    id: Vec<u32>,
}

impl MoveIds {
    const NONE: u32 = u32::MAX;

    pub(super) fn new(spots: usize) -> MoveIds {
        MoveIds {
            spots,
            id: vec![Self::NONE; spots * spots],
        }
    }

    pub(super) fn get(&self, (from, to): (usize, usize)) -> Option<usize> {
        let id = self.id[from * self.spots + to];
        (id != Self::NONE).then_some(id as usize)
    }

    /// Records move `id`. Ids count moves, fewer than spots², so they fit in u32 for any
    /// round under 65,535 holes; one that did not would be left out and the move boxed
    /// again when next met (same answers, more work).
    pub(super) fn insert(&mut self, (from, to): (usize, usize), id: usize) {
        debug_assert!(id < Self::NONE as usize, "move id {id} does not fit");
        self.id[from * self.spots + to] = u32::try_from(id).unwrap_or(Self::NONE);
    }
}
