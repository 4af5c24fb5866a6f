//! Shared by `benches/ik.rs` and `tests/k_chain.rs`: the benchmark's targets and the k
//! crate's copy of a jumbo boom. Kept under `benches/` because k is a dev-dependency only.

pub mod k_chain;
pub mod targets;
