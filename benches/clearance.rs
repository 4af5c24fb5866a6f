//! Clearance query times on the paper rig at its alignment readings: building one boom's
//! solids, boom-to-boom, boom-to-rock, boom-to-carriage, and a whole move.
//!
//! Run: `cargo bench --bench clearance`.

use criterion::{Criterion, criterion_group, criterion_main};
use jumbo::kinematics::Pose;
use jumbo::plan::clearance::{
    ClearanceGeometry, ClearanceModel, DEFAULT_MOTION_STEP_MM, FacePlane,
};
use jumbo::rig::{Side, paper_rig};
use jumbo::site::paper_site;
use nalgebra::{Matrix3, Rotation3, Translation3};
use std::hint::black_box;

const LEFT: [f64; 6] = [-25.840, -9.624, 0.309, 9.185, 28.330, 1183.680];
const RIGHT: [f64; 6] = [25.356, -10.063, 0.369, 9.053, -28.969, 1097.002];

fn bench(c: &mut Criterion) {
    let rig = paper_rig();
    let site = paper_site();
    // The carriage level on 406 mm of muck, 5.4 m behind the face (about the paper's pose).
    let level =
        Rotation3::from_matrix_unchecked(Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0));
    let carriage_in_face = Pose::from_parts(Translation3::new(49.4, 1662.5, -5414.0), level);
    let model = ClearanceModel::new(
        &rig,
        &ClearanceGeometry::paper(),
        &site.profile,
        &FacePlane::at_z(0.0),
        &carriage_in_face,
    )
    .unwrap();
    let ql = rig.left.joints_from_readings(&LEFT).unwrap();
    let qr = rig.right.joints_from_readings(&RIGHT).unwrap();
    let l = model.pose(Side::Left, &ql).unwrap();
    let r = model.pose(Side::Right, &qr).unwrap();
    c.bench_function("pose one boom", |b| {
        b.iter(|| model.pose(Side::Left, black_box(&ql)))
    });
    c.bench_function("boom to boom", |b| {
        b.iter(|| model.boom_to_boom(black_box(&l), black_box(&r)))
    });
    c.bench_function("boom to rock", |b| {
        b.iter(|| model.boom_to_rock(black_box(&l)))
    });
    c.bench_function("boom to carriage", |b| {
        b.iter(|| model.boom_to_carriage(black_box(&l)))
    });
    let mut to = rig.left.reference();
    to[0] = 20f64.to_radians();
    c.bench_function("move left boom 20 deg swing", |b| {
        b.iter(|| {
            model.motion(
                Side::Left,
                &ql,
                black_box(&to),
                Some(&r),
                DEFAULT_MOTION_STEP_MM,
            )
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
