//! Planning a round: from located carriage and designed holes to a schedule the rig can
//! run. Stages live in their own modules; so far [`clearance`] (how close booms, carriage
//! and rock come, at a configuration and along a move).

pub mod clearance;
