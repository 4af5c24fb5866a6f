//! Reachability of the face: which face points each boom can drill from a located carriage
//! pose, under a direction policy (holes parallel to the tunnel, looking out, looking down).
//!
//! [`policy`] turns a policy into a drill direction per face point; [`map`] solves the IK on a
//! grid over the profile and summarises it; [`workspace`] is an independent FK-sampling model
//! used to cross-check the map.

pub mod map;
pub mod policy;
pub mod workspace;

pub use map::{ReachCell, ReachMap, ReachOptions, reach_map};
pub use policy::DirectionPolicy;
