//! Depth compensation on synthetic faces of 50, 100, 200 and 400 holes: the paper's
//! 105.9 mm tilt across the face, 3550 mm rods so that the right-hand side binds, k = 4
//! neighbours. Times the whole stage (neighbours, assembly, Clarabel, polish, report).

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use jumbo::plan::depth::{DepthInput, DepthSettings, HoleInput, compensate};
use nalgebra::{Point3, Vector3};

fn face(n: usize, settings: &DepthSettings) -> DepthInput {
    let cols = ((n as f64) * 1.2).sqrt().ceil() as usize;
    let holes = (0..n)
        .map(|k| {
            let (col, row) = (k % cols, k / cols);
            let x_mm = 2500.0 - 5000.0 * col as f64 / (cols - 1).max(1) as f64;
            let y_mm = 300.0 + 4200.0 * row as f64 / (n / cols).max(1) as f64;
            HoleInput {
                id: format!("H{k}"),
                collar_in_face_mm: Point3::new(x_mm, y_mm, -105.9 * (1645.0 - x_mm) / 3225.0),
                direction_in_face: Vector3::z(),
                design_length_mm: 3500.0,
                overdrill_mm: 0.0,
                length_bounds_mm: settings.length_bounds_mm(),
            }
        })
        .collect();
    DepthInput::with_settings(holes, 3500.0, settings)
}

fn bench_depth(c: &mut Criterion) {
    let settings = DepthSettings {
        max_length_mm: 3550.0,
        ..DepthSettings::default()
    };
    let mut group = c.benchmark_group("depth_compensate");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(3));
    for n in [50, 100, 200, 400] {
        let holes = face(n, &settings).holes;
        group.bench_with_input(BenchmarkId::from_parameter(n), &holes, |b, holes| {
            b.iter(|| {
                let input = DepthInput::with_settings(holes.clone(), 3500.0, &settings);
                black_box(compensate(&input))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_depth);
criterion_main!(benches);
