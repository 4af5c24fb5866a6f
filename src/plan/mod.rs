//! Planning: everything between a located face and a plan the rig can load (issue 5).
//!
//! Each stage of the pipeline is its own module. [`depth`] chooses hole lengths so that the
//! next face comes out flat; assignment, sequencing and clearance follow.

pub mod depth;
