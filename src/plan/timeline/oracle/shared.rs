//! The moves' geometry that the oracles of one plan share: both search starts meet many of
//! the same moves (about a quarter of each one's), and a move's boxes, its clearance of rock
//! and carriage, and its verdict against each standing spot of the other boom are the same
//! whichever oracle asks first.
//!
//! What is shared is only what the geometry says, never what an oracle knows: each oracle
//! keeps its own tables of the pairs it has settled, and takes from here only the answers it
//! would have computed itself. So each search sees exactly what it saw with a cache of its
//! own, and its result does not depend on the other search or on the thread count; the
//! other search only saves it the work.
//!
//! A move is computed by the first oracle that needs it; should both need it at once, each
//! computes it and the first published is kept (the same values). A pair's verdict is
//! computed with the move's solids locked, after looking again under the lock, so it is
//! computed once.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU8, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use super::super::super::clearance::{BoomBoxes, SweptMove};
use super::super::super::sequence::model::BOOMS;
use super::UNKNOWN;

/// One move and what the geometry says about it.
pub(super) struct MoveGeometry {
    /// The move, with the solids posed along it so far.
    swept: Mutex<SweptMove>,
    /// Its swept boxes.
    pub(super) fine: BoomBoxes,
    /// Whether the move keeps its margins to rock and carriage.
    pub(super) rock_clear: bool,
    /// Against each standing spot of the other boom: unknown, clear or conflict (the
    /// oracle's codes).
    vs_stand: Vec<AtomicU8>,
}

impl MoveGeometry {
    /// `swept` with its swept boxes `fine` and its rock verdict, against `spots` standing
    /// spots of the other boom.
    pub(super) fn new(
        swept: SweptMove,
        fine: BoomBoxes,
        rock_clear: bool,
        spots: usize,
    ) -> MoveGeometry {
        MoveGeometry {
            fine,
            swept: Mutex::new(swept),
            rock_clear,
            vs_stand: (0..spots).map(|_| AtomicU8::new(UNKNOWN)).collect(),
        }
    }

    /// The verdict against standing spot `s`, if some oracle has computed it.
    pub(super) fn verdict(&self, s: usize) -> Option<u8> {
        let v = self.vs_stand[s].load(Ordering::Acquire);
        (v != UNKNOWN).then_some(v)
    }

    /// Records the verdict against standing spot `s`.
    pub(super) fn set_verdict(&self, s: usize, v: u8) {
        self.vs_stand[s].store(v, Ordering::Release);
    }

    /// The move's solids, for computing a verdict. A lock poisoned by a panic elsewhere still
    /// holds a valid move (a verdict is stored only once computed).
    pub(super) fn lock(&self) -> MutexGuard<'_, SweptMove> {
        self.swept.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// One boom's moves by (from spot, to spot).
type Moves = HashMap<(usize, usize), Arc<MoveGeometry>>;

/// The moves of one plan's oracles, per boom.
#[derive(Default)]
pub(crate) struct SharedGeometry {
    moves: [Mutex<Moves>; BOOMS],
    /// Move-against-standing verdicts computed, each once.
    computed: AtomicUsize,
}

impl SharedGeometry {
    /// The move of boom `k` from `key.0` to `key.1`, if some oracle has published it.
    pub(super) fn get(&self, k: usize, key: (usize, usize)) -> Option<Arc<MoveGeometry>> {
        self.map(k).get(&key).cloned()
    }

    /// Publishes `made` as boom `k`'s move `key`, unless another oracle did first; returns
    /// the one kept.
    pub(super) fn publish(
        &self,
        k: usize,
        key: (usize, usize),
        made: MoveGeometry,
    ) -> Arc<MoveGeometry> {
        self.map(k)
            .entry(key)
            .or_insert_with(|| Arc::new(made))
            .clone()
    }

    /// Counts one verdict computed.
    pub(super) fn count_computed(&self) {
        self.computed.fetch_add(1, Ordering::Relaxed);
    }

    /// Move-against-standing verdicts computed so far, over every oracle.
    pub(crate) fn computed(&self) -> usize {
        self.computed.load(Ordering::Relaxed)
    }

    fn map(&self, k: usize) -> MutexGuard<'_, Moves> {
        self.moves[k].lock().unwrap_or_else(PoisonError::into_inner)
    }
}
