//! Training throughput: environment steps per second of the paper's experiments.
//!
//! `cargo bench --bench steps` (add `-- --quick` for a fast check). The two `train` benchmarks
//! report throughput in elements = environment steps, so criterion prints steps/s; the sweep
//! benchmark reports the steps of all seven of the paper's 3x3 scale factors.

use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use qsd::config::presets::Preset;
use qsd::study::sweep::Sweep;
use qsd::{Checked, Experiment};
use std::hint::black_box;
use std::time::Duration;

const RUNS: u32 = 100;
const SCALE: f64 = 0.1;

fn checked(preset: Preset, scale: f64) -> Checked {
    let mut c = preset.config();
    c.runs = RUNS;
    c.scale = scale;
    c.check().expect("preset is valid")
}

/// The group every benchmark shares: short, because each iteration takes milliseconds.
fn group(c: &mut Criterion) -> BenchmarkGroup<'_, WallTime> {
    let mut group = c.benchmark_group("steps");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    group
}

fn train(c: &mut Criterion) {
    let mut group = group(c);
    for (name, preset) in [
        ("train paper-3x3 100 runs", Preset::Paper3x3),
        ("train paper-4x4 100 runs", Preset::Paper4x4),
    ] {
        let exp = Experiment::new(checked(preset, SCALE));
        // Training is deterministic, so one run tells how many steps every iteration takes.
        let steps = exp.train().total_steps;
        group.throughput(Throughput::Elements(steps));
        group.bench_function(name, |b| {
            b.iter(|| black_box(exp.train()).total_steps);
        });
    }
    group.finish();
}

fn sweep(c: &mut Criterion) {
    let preset = Preset::Paper3x3;
    let base = checked(preset, 0.0);
    let scales = preset.paper_scales();
    let run = || {
        let mut sweep = Sweep::new(&base, scales).expect("paper scales are valid");
        sweep.advance_runs(u64::MAX);
        sweep.report().expect("finished")
    };
    let steps = run().results.iter().map(|r| r.total_steps).sum();
    let mut group = group(c);
    group.throughput(Throughput::Elements(steps));
    group.bench_function("sweep paper-3x3 (all paper scales)", |b| {
        b.iter(|| black_box(run()).optimum_scale);
    });
    group.finish();
}

criterion_group!(benches, train, sweep);
criterion_main!(benches);
