//! Planning: turning located, reachable holes into a round the rig can drill. So far this is
//! the assignment-and-sequencing stage ([`sequence`]); depth compensation and clearance will
//! sit beside it, each in its own module.

pub mod sequence;
