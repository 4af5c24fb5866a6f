//! Sweeps FK∘IK over random joint vectors and prints the success rate and iteration counts.
//!
//! `cargo run --release --example ik_sweep -- [N]`

use jumbo::ik::{IkOptions, Task, solve};
use jumbo::rig::paper_rig;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2000);
    let rig = paper_rig();
    let mut state = 12345u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let refine: usize = std::env::var("REFINE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(12);
    let opts = IkOptions {
        refine_iterations: refine,
        ..IkOptions::default()
    };
    for boom in [&rig.left, &rig.right] {
        let (mut ok, mut iters, mut seeds) = (0, 0, 0);
        let mut times = Vec::with_capacity(n);
        let mut seed_hist = [0usize; 40];
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            let q: [f64; 6] = std::array::from_fn(|i| {
                let j = &boom.joints[i];
                j.min + (j.max - j.min) * next()
            });
            let f = boom.feed_in_base(&q);
            let task = Task::hole(
                f.translation.vector,
                f.rotation.matrix().column(2).into_owned(),
            );
            let t = std::time::Instant::now();
            let out = solve(boom, &task, None, &opts);
            times.push(t.elapsed().as_secs_f64() * 1e6);
            seed_hist[out.seeds_tried.min(39)] += 1;
            iters += out.iterations;
            seeds += out.seeds_tried;
            if out.solved {
                ok += 1;
            } else if n <= 5000 && ok + 3 > 0 {
                eprintln!("fail {:?}: err {:?}", q, out.error);
            }
        }
        let dt = t0.elapsed().as_secs_f64();
        times.sort_by(f64::total_cmp);
        println!(
            "  median {:.1} us, p99 {:.1} us; seeds histogram {:?}",
            times[n / 2],
            times[n * 99 / 100],
            &seed_hist[..12]
        );
        println!(
            "{} boom: {ok}/{n} solved, mean {:.1} iterations, {:.2} seeds, {:.1} us/solve",
            boom.side,
            iters as f64 / n as f64,
            seeds as f64 / n as f64,
            dt / n as f64 * 1e6
        );
    }
}
