//! Locates the paper's carriage with every method, using the library directly.
//!
//! `cargo run --example locate_paper`

use jumbo::locate::{FusedOptions, Inputs, Method, RootRule, ThetaSource, locate};
use jumbo::rig::Side;

fn main() {
    let rig = jumbo::rig::paper_rig();
    let site = jumbo::site::paper_site();
    let obs = jumbo::obs::paper_observation();
    let inputs = Inputs {
        rig: &rig,
        site: &site,
        left: obs.left_readings(),
        right: obs.right_readings(),
        survey: obs.total_station.as_ref(),
    };
    let methods = [
        Method::Dual(RootRule::Agreement),
        Method::Fused(FusedOptions::default()),
        Method::Single(Side::Left, ThetaSource::Assumed(0.0)),
        Method::TotalStation,
    ];
    for m in &methods {
        match locate(&inputs, m) {
            Ok(loc) => println!(
                "{:14} E = {:8.2} mm  H = {:8.2} mm  pitch = {:6.3}°  roll = {:6.3}°",
                loc.method,
                loc.e.unwrap_or(f64::NAN),
                loc.h.unwrap_or(f64::NAN),
                loc.pitch.map_or(f64::NAN, f64::to_degrees),
                loc.roll.map_or(f64::NAN, f64::to_degrees),
            ),
            Err(e) => println!("{:14} failed: {e}", m.name()),
        }
    }
}
