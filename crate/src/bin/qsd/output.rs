//! Rendering reports as text tables and CSV (JSON comes from `qsd::report::to_json`).

use qsd::compare::CompareReport;
use qsd::metrics::Curves;
use qsd::report::{OptimumReport, SweepReport, TrainReport};
use qsd::tables::TableRow;
use std::fmt::Write;

const CSV_HEADER: &str =
    "episode,success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance";

fn csv_rows(out: &mut String, prefix: &str, c: &Curves) {
    for e in 0..c.success_rate.len() {
        let _ = writeln!(
            out,
            "{prefix}{},{},{},{},{},{}",
            e + 1,
            c.success_rate[e],
            c.mean_reward[e],
            c.mean_steps[e],
            c.mean_episode_distance[e],
            c.mean_step_distance[e]
        );
    }
}

/// `qsd train --format csv`: one row per episode.
pub fn train_csv(r: &TrainReport) -> String {
    let mut out = format!("{CSV_HEADER}\n");
    csv_rows(&mut out, "", &r.curves);
    out
}

/// `qsd sweep --format csv`: one row per scale factor and episode.
pub fn sweep_csv(r: &SweepReport) -> String {
    let mut out = format!("scale,{CSV_HEADER}\n");
    for res in &r.results {
        csv_rows(&mut out, &format!("{},", res.scale), &res.curves);
    }
    out
}

fn row_line(scale: f64, t: &TableRow) -> String {
    format!(
        "{scale:>6.2} {:>9.1} {:>8} {:>10.2} {:>10.2} {:>8}",
        t.max_success_rate * 100.0,
        t.success_episode_count,
        t.total_distance,
        t.min_distance,
        t.distance_episode_count
    )
}

const ROW_HEADER: &str = "     s  max succ% episode  total dist   min dist  episode\n                 (III/IV)     (V/VI)                  (V/VI)";

/// `qsd train --format table`.
pub fn train_table(r: &TrainReport) -> String {
    let c = &r.config;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "grid {} objects {:?}  algorithm {:?}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} scale {} seed {}",
        c.grid, c.objects, c.algorithm, c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.scale, c.seed
    );
    let _ = writeln!(out, "\n{ROW_HEADER}\n{}", row_line(c.scale, &r.table));
    let _ = writeln!(
        out,
        "\nepisode  success%  mean reward  mean steps  episode dist  avg dist/step"
    );
    let n = r.curves.success_rate.len();
    let stride = (n / 10).max(1);
    for e in (0..n).filter(|e| (e + 1) % stride == 0 || *e == 0) {
        let k = &r.curves;
        let _ = writeln!(
            out,
            "{:>7} {:>9.1} {:>12.3} {:>11.2} {:>13.3} {:>14.4}",
            e + 1,
            k.success_rate[e] * 100.0,
            k.mean_reward[e],
            k.mean_steps[e],
            k.mean_episode_distance[e],
            k.mean_step_distance[e]
        );
    }
    let g = &r.greedy;
    let gap = match g.gap {
        Some(gap) => format!("{:.0}% further than the shortest tour", gap * 100.0),
        None => "not finished".to_string(),
    };
    let _ = writeln!(
        out,
        "\ngreedy policy (epsilon = 0): success {:.1}%, mean steps {:.2}, mean distance {:.3}\nrun 0 cleans {:?} (distance {:.3}; {gap})\nshortest tour {:.3}; total steps {}",
        g.success_rate * 100.0,
        g.mean_steps,
        g.mean_distance,
        g.sequence,
        g.sequence_distance,
        g.optimal_tour_length,
        r.total_steps
    );
    out
}

/// `qsd sweep --format table`: Tables III-VI, Fig. 8's values and the optimum.
pub fn sweep_table(r: &SweepReport) -> String {
    let c = &r.config;
    let mut out = format!(
        "grid {} objects {:?}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} seed {}\n\n{ROW_HEADER}\n",
        c.grid, c.objects, c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.seed
    );
    for res in &r.results {
        let _ = writeln!(out, "{}", row_line(res.scale, &res.table));
    }
    let _ = writeln!(
        out,
        "\nnormalised (Fig. 8)\n     s  total dist  min dist  episode count     sum"
    );
    for res in &r.results {
        let n = &res.normalised;
        let _ = writeln!(
            out,
            "{:>6.2} {:>11.3} {:>9.3} {:>14.3} {:>7.3}{}",
            res.scale,
            n.total_distance,
            n.min_distance,
            n.episode_count,
            n.total_distance + n.min_distance + n.episode_count,
            if res.scale == r.optimum_scale {
                "  <- optimum"
            } else {
                ""
            }
        );
    }
    let _ = writeln!(out, "\noptimum s = {}", r.optimum_scale);
    out
}

/// `qsd optimum --format table`.
pub fn optimum_table(r: &OptimumReport) -> String {
    format!(
        "grid {} objects {:?} distance {:?} start {:?}\nshortest tour {:.3} in {} steps: {:?}\n",
        r.grid,
        r.objects,
        r.distance,
        r.start,
        r.optimum.optimal_tour_length,
        r.optimum.optimal_steps,
        r.optimum.tour
    )
}

/// `qsd compare --format csv`: one row per algorithm and episode.
pub fn compare_csv(r: &CompareReport) -> String {
    let mut out = format!("algorithm,{CSV_HEADER}\n");
    for res in &r.results {
        csv_rows(&mut out, &format!("{},", res.algorithm.name()), &res.curves);
    }
    out
}

/// `qsd compare --format table`: each algorithm's table row and greedy evaluation.
pub fn compare_table(r: &CompareReport) -> String {
    let c = &r.config;
    let mut out = format!(
        "grid {} objects {:?}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} scale {} seed {}\n\n",
        c.grid, c.objects, c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.scale, c.seed
    );
    let _ = writeln!(
        out,
        "algorithm       max succ% episode  total dist   min dist   greedy succ%  greedy dist  shortest"
    );
    for res in &r.results {
        let (t, g) = (&res.table, &res.greedy);
        let _ = writeln!(
            out,
            "{:<15} {:>9.1} {:>7} {:>11.2} {:>10.2} {:>14.1} {:>12.3} {:>9.3}",
            res.algorithm.name(),
            t.max_success_rate * 100.0,
            t.success_episode_count,
            t.total_distance,
            t.min_distance,
            g.success_rate * 100.0,
            g.mean_distance,
            g.optimal_tour_length
        );
    }
    out
}
