//! The figures' tests: the set's plumbing, thinning, and what the SVG text shows.

use super::*;
use crate::study::captions::grid_name;

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("qsd-figures-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn prepare_creates_a_directory_and_refuses_a_file() {
    let dir = scratch("prepare");
    let nested = dir.join("a/b");
    assert_eq!(prepare(&nested), Ok(()));
    assert!(nested.is_dir());
    assert_eq!(
        std::fs::read_dir(&nested).unwrap().count(),
        0,
        "probe removed"
    );
    let file = dir.join("file.svg");
    std::fs::write(&file, "x").unwrap();
    let e = prepare(&file).unwrap_err();
    assert_eq!(e.field(), "out");
    assert!(e.to_string().ends_with("is a file, not a directory"), "{e}");
    let e = prepare(&file.join("under")).unwrap_err();
    assert!(e.to_string().contains("cannot create the directory"), "{e}");
    assert_eq!(prepare(Path::new("")).unwrap_err().field(), "out");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn long_curves_are_thinned_to_the_pixels_they_cover() {
    let short: Vec<(f64, f64)> = (0..100).map(|e| (e as f64, e as f64)).collect();
    assert_eq!(thin(&short), short);
    let long: Vec<(f64, f64)> = (0..100_000)
        .map(|e| (e as f64, if e == 54_321 { 9.0 } else { (e % 7) as f64 }))
        .collect();
    let thinned = thin(&long);
    assert!(thinned.len() <= MAX_POINTS, "{}", thinned.len());
    assert!(thinned.windows(2).all(|w| w[0].0 < w[1].0), "x order");
    assert!(thinned.contains(&(54_321.0, 9.0)), "a spike survives");
    let band: Vec<_> = long.iter().map(|&(x, y)| (x, y - 1.0, y + 1.0)).collect();
    let b = thin_band(&band);
    assert!(b.len() <= BUCKETS);
    assert!(b.iter().any(|t| t.2 == 10.0) && b.iter().all(|t| t.1 >= -1.0));
}

// ---- What the SVG text shows -------------------------------------------------------------

use crate::config::presets::Preset;
use chart::{render, Drawn};

/// A small sweep of `preset` over `scales` (seed 7, so the title's seed is not the default).
fn sweep(preset: Preset, scales: &[f64], runs: u32, episodes: u32) -> SweepReport {
    let mut c = preset.config();
    (c.runs, c.episodes, c.seed) = (runs, episodes, 7);
    let checked = c.check().unwrap();
    let mut sweep = crate::study::sweep::Sweep::new(&checked, scales).unwrap();
    while !sweep.advance_runs(u64::from(runs)) {}
    sweep.report().unwrap()
}

fn paper_3x3() -> &'static SweepReport {
    static R: std::sync::OnceLock<SweepReport> = std::sync::OnceLock::new();
    R.get_or_init(|| {
        sweep(
            Preset::Paper3x3,
            crate::study::paper::PAPER_3X3.scales,
            12,
            40,
        )
    })
}

fn paper_4x4() -> &'static SweepReport {
    static R: std::sync::OnceLock<SweepReport> = std::sync::OnceLock::new();
    R.get_or_init(|| {
        sweep(
            Preset::Paper4x4,
            crate::study::paper::PAPER_4X4.scales,
            8,
            30,
        )
    })
}

/// Each figure of `report`: its file, SVG text and panels.
fn drawn(report: &SweepReport) -> Vec<(&'static str, String, Vec<Drawn>)> {
    figures(report)
        .into_iter()
        .map(|(file, fig)| {
            let (svg, d) = render(&fig).unwrap();
            (file, svg, d)
        })
        .collect()
}

fn find<'a>(
    all: &'a [(&'static str, String, Vec<Drawn>)],
    file: &str,
) -> &'a (&'static str, String, Vec<Drawn>) {
    all.iter()
        .find(|f| f.0 == file)
        .unwrap_or_else(|| panic!("no {file}"))
}

/// One SVG element: its attributes and, for `<text>`, its text.
#[derive(Debug)]
struct El {
    attrs: std::collections::BTreeMap<String, String>,
    text: String,
}

impl El {
    fn get(&self, k: &str) -> &str {
        self.attrs.get(k).map_or("", String::as_str)
    }
    fn num(&self, k: &str) -> i32 {
        self.get(k)
            .parse()
            .unwrap_or_else(|_| panic!("{k} of {self:?}"))
    }
}

/// Every `<tag …>` of `svg`, in order (attribute values hold no `>` in plotters' output).
fn elements(svg: &str, tag: &str) -> Vec<El> {
    let open = format!("<{tag} ");
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        rest = &rest[i + open.len()..];
        let end = rest.find('>').unwrap();
        let mut attrs = std::collections::BTreeMap::new();
        for part in rest[..end].split("\" ") {
            if let Some((k, v)) = part.split_once("=\"") {
                attrs.insert(
                    k.trim().to_string(),
                    v.trim_end_matches(['"', '/']).to_string(),
                );
            }
        }
        let text = if tag == "text" {
            let body = &rest[end + 1..];
            let raw = body[..body.find("</text>").unwrap()].trim();
            raw.replace("&apos;", "'")
                .replace("&quot;", "\"")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
        } else {
            String::new()
        };
        out.push(El { attrs, text });
    }
    out
}

/// The SVG before its first legend (the data, axes and titles), and the legends' boxes.
fn split_legends(svg: &str) -> (&str, Vec<legend::Rect>) {
    let data = svg.split("<!-- legend ").next().unwrap();
    let boxes = svg
        .split("<!-- legend ")
        .skip(1)
        .map(|s| {
            let n: Vec<i32> = s
                .split(" -->")
                .next()
                .unwrap()
                .split(' ')
                .map(|v| v.parse().unwrap())
                .collect();
            legend::Rect {
                x0: n[0],
                y0: n[1],
                x1: n[2],
                y1: n[3],
            }
        })
        .collect();
    (data, boxes)
}

fn points(el: &El) -> Vec<(i32, i32)> {
    el.get("points")
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn texts(svg: &str) -> Vec<String> {
    elements(svg, "text").into_iter().map(|t| t.text).collect()
}

#[test]
fn every_figure_is_titled_with_its_configuration() {
    for report in [paper_3x3(), paper_4x4()] {
        let grid = grid_name(&report.config.grid);
        for (file, svg, _) in drawn(report) {
            let t = texts(&svg);
            let want_title = match file {
                "reward.svg" => "Fig. 5 — Average reward",
                "success.svg" => "Fig. 6 — Success rate",
                "distance.svg" => "Fig. 7 — Average distance per step",
                "normalised.svg" => "Fig. 8 — Normalised",
                _ => "Reproduction of Tables",
            };
            assert!(
                t[0].starts_with(want_title) && t[0].contains(&grid),
                "{file}: {}",
                t[0]
            );
            let runs = format!(
                "{} runs × {} episodes · seed 7",
                report.config.runs, report.config.episodes
            );
            assert!(
                t[1].contains(&grid) && t[1].contains("rule qsd") && t[1].contains(&runs),
                "{file}: {}",
                t[1]
            );
            assert!(t[1].contains("s = 0, 0.04,"), "{file}: {}", t[1]);
            assert!(
                t.iter()
                    .any(|l| l.contains("scale factor s") || l == "episode"),
                "{file}: x label"
            );
        }
    }
}

/// The x tick labels of a panel: centred text just under the plot.
fn x_ticks(svg: &str, d: &Drawn) -> Vec<String> {
    elements(svg, "text")
        .into_iter()
        .filter(|t| {
            t.get("text-anchor") == "middle"
                && t.get("dy") == "0.76em"
                && t.get("transform").is_empty()
        })
        .filter(|t| (d.plot.x0 - 20..=d.plot.x1 + 20).contains(&t.num("x")))
        .filter(|t| (d.plot.y1 + 1..=d.plot.y1 + 20).contains(&t.num("y")))
        .map(|t| t.text)
        .collect()
}

#[test]
fn episode_ticks_are_whole_numbers() {
    let odd = sweep(Preset::Paper3x3, &[0.0, 0.1], 3, 7);
    for report in [paper_3x3(), &odd] {
        let all = drawn(report);
        for file in ["reward.svg", "success.svg", "distance.svg"] {
            let (_, svg, d) = find(&all, file);
            let ticks = x_ticks(svg, &d[0]);
            assert!(ticks.len() >= 3, "{file}: {ticks:?}");
            for t in &ticks {
                let e: u32 = t
                    .parse()
                    .unwrap_or_else(|_| panic!("{file}: tick {t:?} is not a whole number"));
                assert!((1..=report.config.episodes).contains(&e), "{file}: {t}");
            }
        }
    }
    // The axes of s are labelled at the swept s.
    let all = drawn(paper_3x3());
    let (_, svg, d) = find(&all, "normalised.svg");
    assert_eq!(
        x_ticks(svg, &d[0]),
        ["0.00", "0.04", "0.08", "0.10", "0.15", "0.20", "0.24"]
    );
}

/// Whether segment `a`–`b` passes through `r`, by 1-pixel steps (independent of the layout's
/// own clipping).
fn crosses(r: &legend::Rect, a: (i32, i32), b: (i32, i32)) -> bool {
    let n = (b.0 - a.0).abs().max((b.1 - a.1).abs()).max(1);
    (0..=n).any(|k| {
        let t = f64::from(k) / f64::from(n);
        let x = (f64::from(a.0) + t * f64::from(b.0 - a.0)).round() as i32;
        let y = (f64::from(a.1) + t * f64::from(b.1 - a.1)).round() as i32;
        r.contains((x, y))
    })
}

#[test]
fn no_legend_covers_a_curve_a_band_or_a_marker() {
    let mut inside = 0;
    let mut outside = 0;
    for report in [paper_3x3(), paper_4x4()] {
        for (file, svg, d) in drawn(report) {
            let (data, boxes) = split_legends(&svg);
            assert_eq!(boxes.len(), d.len(), "{file}: one legend per panel");
            let lines: Vec<Vec<(i32, i32)>> = elements(data, "polyline")
                .iter()
                .filter(|l| l.get("stroke-width") == "2")
                .map(points)
                .chain(elements(data, "polygon").iter().map(points))
                .collect();
            assert!(!lines.is_empty(), "{file}: no data found");
            let marks: Vec<(i32, i32)> = elements(data, "circle")
                .iter()
                .map(|c| (c.num("cx"), c.num("cy")))
                .collect();
            for (b, panel) in boxes.iter().zip(&d) {
                assert_eq!(
                    *b, panel.legend,
                    "{file}: the marker comment names the box drawn"
                );
                if panel.inside {
                    inside += 1
                } else {
                    outside += 1
                }
                for line in &lines {
                    let hit = line.windows(2).any(|w| crosses(b, w[0], w[1]))
                        || line.iter().any(|&p| b.contains(p));
                    assert!(!hit, "{file}: the legend {b:?} covers a line");
                }
                for &(x, y) in &marks {
                    let grown = legend::Rect {
                        x0: b.x0 - chart::MARK,
                        y0: b.y0 - chart::MARK,
                        x1: b.x1 + chart::MARK,
                        y1: b.y1 + chart::MARK,
                    };
                    assert!(
                        !grown.contains((x, y)),
                        "{file}: the legend {b:?} covers a marker at {x},{y}"
                    );
                }
                // Every series' own points, from the layout: none in the box either.
                assert!(
                    panel.points.iter().flatten().all(|&p| !b.contains(p)),
                    "{file}"
                );
            }
        }
    }
    assert!(
        inside > 0 && outside > 0,
        "both placements tried: {inside} inside, {outside} outside"
    );
}

/// The data's circles of one colour (plotters writes `#RRGGBB`).
fn dots(data: &str, colour: palette::Colour) -> Vec<(i32, i32)> {
    let hex = colour.hex().to_uppercase();
    elements(data, "circle")
        .iter()
        .filter(|c| c.get("fill") == hex)
        .map(|c| (c.num("cx"), c.num("cy")))
        .collect()
}

#[test]
fn fig8_marks_every_swept_s_and_both_picks() {
    for (report, paper_pick) in [(paper_3x3(), "0.10"), (paper_4x4(), "0.08")] {
        let all = drawn(report);
        let (_, svg, d) = find(&all, "normalised.svg");
        let (data, _) = split_legends(svg);
        let d = &d[0];
        for (colour, f) in [
            (
                palette::BLACK,
                (|n| n.total_distance) as fn(&crate::run::tables::Normalised) -> f64,
            ),
            (palette::BLUE, |n| n.min_distance),
            (palette::VERMILLION, |n| n.episode_count),
        ] {
            let want: Vec<(i32, i32)> = report
                .results
                .iter()
                .map(|r| d.pixel((r.scale, f(&r.normalised))))
                .collect();
            assert_eq!(
                dots(data, colour),
                want,
                "{}: a marker at every swept s",
                colour.name
            );
        }
        let t = texts(svg).join("\n");
        // Each pick named in the legend with its s (picks at one s share a row: "a = b: s").
        let named = |who: &str, s: f64| {
            t.lines()
                .any(|l| l.contains(who) && l.ends_with(&format!(": s = {s:.2}")))
        };
        assert!(named("paper's pick", paper_pick.parse().unwrap()), "{t}");
        assert!(named("Fig. 8 rule", report.optimum_scale), "{t}");
        assert!(named("balanced (ours)", report.balanced_scale), "{t}");
        // A vertical line from the plot's top to its bottom at each pick.
        let verticals: Vec<i32> = elements(data, "polyline")
            .iter()
            .map(points)
            .filter(|p| p.len() >= 2 && p.iter().all(|q| q.0 == p[0].0))
            .flat_map(|p| p.into_iter().map(|q| q.0).take(1))
            .collect();
        for s in [
            report.optimum_scale,
            report.balanced_scale,
            paper_pick.parse().unwrap(),
        ] {
            let x = d.pixel((s, 0.0)).0;
            assert!(
                verticals.contains(&x),
                "no pick line at s = {s} (x {x}): {verticals:?}"
            );
        }
    }
}

#[test]
fn the_reproduction_figure_sets_the_papers_points_beside_ours() {
    for (report, published) in [
        (paper_3x3(), crate::study::paper::PAPER_3X3),
        (paper_4x4(), crate::study::paper::PAPER_4X4),
    ] {
        let all = drawn(report);
        let (_, svg, d) = find(&all, REPRODUCTION);
        assert!(
            texts(svg)[0].contains(published.tables),
            "{}",
            texts(svg)[0]
        );
        let (data, _) = split_legends(svg);
        let squares: Vec<(String, i32, i32)> = elements(data, "rect")
            .iter()
            .filter(|r| r.get("fill") == "none" && r.get("width") == "10")
            .map(|r| (r.get("stroke").to_string(), r.num("x") + 5, r.num("y") + 5))
            .collect();
        let panels: [(&Drawn, palette::Colour, Column); 3] = [
            (&d[0], palette::BLACK, |t| t.max_success_rate * 100.0),
            (&d[1], palette::BLUE, |t| t.total_distance),
            (&d[1], palette::VERMILLION, |t| t.min_distance),
        ];
        for (panel, colour, value) in panels {
            let hex = colour.hex().to_uppercase();
            for (&s, row) in published.scales.iter().zip(published.rows) {
                let (x, y) = panel.pixel((s, value(row)));
                assert!(
                    squares
                        .iter()
                        .any(|q| q.0 == hex && (q.1 - x).abs() <= 1 && (q.2 - y).abs() <= 1),
                    "{}: no paper point at s = {s} ({x}, {y})",
                    colour.name
                );
            }
            // Ours: a dot at every swept s.
            assert_eq!(
                dots(data, colour).len(),
                report.results.len(),
                "{}",
                colour.name
            );
        }
        let legend = texts(svg).join("\n");
        let (iii, v) = published
            .tables
            .trim_start_matches("Tables ")
            .split_once(" and ")
            .unwrap();
        assert!(
            legend.contains(&format!("paper (Table {iii})"))
                && legend.contains(&format!("total, paper (Table {v})")),
            "{legend}"
        );
        assert!(legend.contains("ours (95% interval)"), "{legend}");
    }
    // Not the paper's layout (distances in metres): no reproduction figure.
    let mut c = Preset::Paper3x3.config();
    (c.runs, c.episodes, c.distance) = (2, 5, crate::task::distance::DistanceModel::Metres);
    let checked = c.check().unwrap();
    let mut s = crate::study::sweep::Sweep::new(&checked, &[0.0, 0.1]).unwrap();
    while !s.advance_runs(2) {}
    let names: Vec<&str> = figures(&s.report().unwrap())
        .into_iter()
        .map(|f| f.0)
        .collect();
    assert_eq!(
        names,
        [
            "reward.svg",
            "success.svg",
            "distance.svg",
            "normalised.svg"
        ]
    );
}

use crate::run::tables::TableRow;

/// One column of a row, as drawn.
type Column = fn(&TableRow) -> f64;

#[test]
fn the_figures_use_the_one_palette_and_the_same_report_gives_the_same_bytes() {
    let hexes: Vec<String> = palette::OKABE_ITO
        .iter()
        .map(|c| c.hex().to_uppercase())
        .collect();
    let a = render_all(paper_3x3(), "set-1").unwrap();
    let b = render_all(paper_3x3(), "set-1").unwrap();
    assert_eq!(a, b, "deterministic");
    for (file, svg) in &a {
        for l in elements(svg, "polyline")
            .iter()
            .filter(|l| l.get("stroke-width") == "2")
        {
            assert!(
                hexes.contains(&l.get("stroke").to_string()),
                "{file}: {}",
                l.get("stroke")
            );
        }
    }
}

#[test]
fn a_long_curve_is_drawn_from_at_most_max_points() {
    let long = sweep(Preset::Paper3x3, &[0.0], 2, 5000);
    for (file, svg) in render_all(&long, "x").unwrap() {
        let (data, _) = split_legends(&svg);
        for l in elements(data, "polyline") {
            assert!(
                points(&l).len() <= MAX_POINTS,
                "{file}: {}",
                points(&l).len()
            );
        }
        assert!(svg.len() < 400_000, "{file}: {} bytes", svg.len());
    }
}

#[test]
fn the_pages_words_are_the_cli_figures_words() {
    // The page draws its exported figures with `captions` and `marks` (the wasm binding
    // `figure_words`, `sweep_pick`): each must be what the CLI's SVG prints.
    for report in [paper_3x3(), paper_4x4()] {
        let scales: Vec<f64> = report.results.iter().map(|r| r.scale).collect();
        let words = crate::study::captions::captions(&report.config, &scales);
        let all = drawn(report);
        for (i, w) in words.figures.iter().enumerate() {
            let (_, svg, _) = find(&all, w.file);
            let t = texts(svg);
            assert_eq!(t[0], w.title, "{}", w.file);
            let band = if i < 3 { words.band_note } else { "" };
            assert_eq!(t[1], words.lines[0], "{}", w.file);
            assert_eq!(t[2], format!("{}{band}", words.lines[1]), "{}", w.file);
            assert!(
                t.contains(&w.x_label) && t.contains(&w.y_label),
                "{}: {t:?}",
                w.file
            );
        }
        let (_, svg, _) = find(&all, "normalised.svg");
        let t = texts(svg);
        for m in crate::study::captions::marks(report) {
            assert!(t.contains(&m.label), "{}: {t:?}", m.label);
        }
        for m in crate::study::captions::FIG8 {
            assert!(t.contains(&m.label.to_string()), "{}", m.label);
        }
    }
}
