//! The one binary's command line: every subcommand answers `--help`, and `odin-sim campaign`
//! writes the results.csv the campaign library's runner writes for the same plan.

use std::path::{Path, PathBuf};
use std::process::Command;

fn odin_sim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_odin-sim"))
}

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn help(args: &[&str]) -> String {
    let out = odin_sim().args(args).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "odin-sim {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn every_subcommand_answers_help() {
    let top = help(&["--help"]);
    for sub in ["run", "render", "campaign"] {
        assert!(top.contains(&format!("  {sub} ")), "{top}");
    }
    assert!(top.contains("--kappa-r") && top.contains("--no-images"), "{top}");
    let run = help(&["run", "--help"]);
    assert!(
        run.contains("Usage: odin-sim run [OPTIONS]") && run.contains("--coupling <COUPLING>"),
        "{run}"
    );
    let render = help(&["render", "--help"]);
    assert!(
        render.contains("Usage: odin-sim render [OPTIONS] [INPUTS]...")
            && render.contains("--frames <FRAMES>")
            && render.contains("[default: 1920x1080]"),
        "{render}"
    );
    let campaign = help(&["campaign", "--help"]);
    for flag in [
        "--out <OUT>",
        "--resume",
        "--skip-failed",
        "--threads <THREADS>",
        "--plan",
        "--check",
        "--quiet",
        "--run-json",
        "--metrics <METRICS>",
        "--fmu <FMU>",
    ] {
        assert!(campaign.contains(flag), "{flag} missing:\n{campaign}");
    }
    assert!(
        campaign.contains("Usage: odin-sim campaign [OPTIONS] [FILE]")
            && campaign.contains("[default: out/campaign]"),
        "{campaign}"
    );
    assert!(help(&["campaign", "--version"]).contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn bad_arguments_are_exit_2() {
    for args in [
        &["campaign"][..],
        &["campaign", "x.toml", "--run-json"],
        &["campaign", "--skip-failed", "x.toml"],
        &["render"],
        &["render", "x.csv", "--size", "0x1"],
        &["--coupling", "gauss-seidel"],
    ] {
        let out = odin_sim().args(args).output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(2),
            "odin-sim {args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

fn controller_fmu() -> PathBuf {
    let p = std::env::var_os("ODIN_CONTROLLER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/fmu/OdinRegionController.fmu"));
    assert!(p.exists(), "{} is missing: run `cargo xtask fmu` first", p.display());
    p
}

/// results.csv's rows by id, without the wall time (the last column).
fn rows(dir: &Path) -> (String, Vec<String>) {
    let text = std::fs::read_to_string(dir.join(campaign::results::RESULTS)).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    assert!(header.ends_with(",wall_time_s"), "{header}");
    let mut rows: Vec<String> = lines.map(|l| l.rsplit_once(',').unwrap().0.to_string()).collect();
    rows.sort();
    (header, rows)
}

#[test]
fn odin_sim_campaign_writes_the_library_runners_results() {
    let fmu = controller_fmu();
    let file = root().join("campaigns/smoke.toml");
    let dir = tempfile::tempdir().unwrap();
    let (cli_out, lib_out) = (dir.path().join("cli"), dir.path().join("lib"));

    let out = odin_sim()
        .arg("campaign")
        .arg(&file)
        .arg("--out")
        .arg(&cli_out)
        .arg("--fmu")
        .arg(&fmu)
        .arg("--quiet")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(
        stdout.starts_with("8 runs: 8 ran (0 failed), 0 already done; ")
            && stdout.trim_end().ends_with("every run ok"),
        "{stdout}"
    );

    let plan = campaign::plan::expand(&campaign::file::load(&file).unwrap());
    let options = campaign::runner::Options {
        fmu: &fmu,
        out: &lib_out,
        resume: false,
        retry_failed: true,
        threads: None,
    };
    let mut calls = Vec::new();
    let outcome =
        campaign::runner::execute(&plan, &options, |done, total| calls.push((done, total)))
            .unwrap();
    assert_eq!((outcome.total, outcome.ran, outcome.failed), (8, 8, 0));
    assert_eq!(
        calls,
        (0..=8).map(|k| (k, 8)).collect::<Vec<_>>(),
        "progress: once before the first run, then after each"
    );

    let (cli, lib) = (rows(&cli_out), rows(&lib_out));
    assert_eq!(cli.1.len(), 8);
    assert_eq!(cli, lib, "results.csv of odin-sim campaign and of the library runner differ");
    assert_eq!(
        std::fs::read(cli_out.join("plan.json")).unwrap(),
        std::fs::read(lib_out.join("plan.json")).unwrap()
    );

    // --plan and --check print the plan and the count, as the Dask runner reads them.
    let out = odin_sim().arg("campaign").arg(&file).arg("--plan").output().unwrap();
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(printed, serde_json::to_value(&plan).unwrap());
    let out = odin_sim().arg("campaign").arg(&file).arg("--check").output().unwrap();
    assert!(String::from_utf8_lossy(&out.stdout).trim_end().ends_with(": 8 runs"));
}

/// `odin-sim run` of the four runs, 30.05 s each (3006 samples: the last, k = 3005, on no
/// multiple of 10 or 100), into `out`, with `extra` arguments.
fn short_run(out: &Path, extra: &[&str]) {
    let args = [
        "run",
        "--no-images",
        "--quiet",
        "--duration",
        "30.05",
        "--fault",
        "1@10",
        "--fault",
        "5@10",
    ];
    let o = odin_sim()
        .args(args)
        .args(extra)
        .arg("--out")
        .arg(out)
        .arg("--fmu")
        .arg(controller_fmu())
        .output()
        .unwrap();
    assert!(o.status.success(), "odin-sim {extra:?}: {}", String::from_utf8_lossy(&o.stderr));
}

/// summary.json without what may differ between two processes or is meant to: the wall time and
/// the `record_every` that says what the CSV holds.
fn summary_without_timing(dir: &Path) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let mut runs: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    for r in &mut runs {
        let o = r.as_object_mut().unwrap();
        assert!(o.remove("wall_time_s").is_some());
        o.remove("record_every");
    }
    runs
}

#[test]
fn record_every_writes_every_nth_line_and_the_last_and_keeps_the_metrics() {
    let dir = tempfile::tempdir().unwrap();
    let (all, tenth, hundredth) =
        (dir.path().join("all"), dir.path().join("tenth"), dir.path().join("hundredth"));
    short_run(&all, &[]);
    short_run(&tenth, &["--record-every", "10"]);
    // The scenario file's key, the other way to ask.
    let scenario = dir.path().join("s.toml");
    std::fs::write(&scenario, "record_every = 100\n").unwrap();
    short_run(&hundredth, &["--scenario", scenario.to_str().unwrap()]);

    for name in [
        "no_fault_region.csv",
        "no_fault_conventional.csv",
        "fault_region.csv",
        "fault_conventional.csv",
    ] {
        let full = std::fs::read_to_string(all.join(name)).unwrap();
        let lines: Vec<&str> = full.lines().collect();
        assert_eq!(lines.len(), 1 + 3006, "{name}: header and 3006 samples");
        for (dir, n) in [(&tenth, 10), (&hundredth, 100)] {
            // Header, data lines 0, n, 2n, … (line k + 1 of the file is sample k), and the last.
            let mut expected = vec![lines[0]];
            expected.extend(lines[1..].iter().step_by(n));
            expected.push(lines[lines.len() - 1]);
            let thin = std::fs::read_to_string(dir.join(name)).unwrap();
            assert_eq!(thin.lines().collect::<Vec<_>>(), expected, "{name} every {n}");
            assert_eq!(expected.len(), 1 + 3005 / n + 1 + 1);
        }
    }
    // The metrics are computed from every step, not from what the CSV holds.
    let reference = summary_without_timing(&all);
    assert_eq!(reference.len(), 4);
    for (dir, n) in [(&tenth, 10), (&hundredth, 100)] {
        assert_eq!(summary_without_timing(dir), reference, "summary.json with every {n}");
        let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
        assert!(text.contains(&format!("\"record_every\": {n}")), "{text}");
    }
    assert!(
        !std::fs::read_to_string(all.join("summary.json")).unwrap().contains("record_every"),
        "the default summary.json is as it was"
    );
}

#[test]
fn a_bad_record_every_is_refused_naming_the_flag_or_the_key_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    for bad in ["0", "-1", "2.5", "ten"] {
        let o = odin_sim()
            .args(["run", "--quiet", "--record-every", bad, "--fmu"])
            .arg(controller_fmu())
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains("--record-every"), "{bad}: {err}");
    }
    for bad in ["0", "-1", "2.5"] {
        let scenario = dir.path().join("s.toml");
        std::fs::write(&scenario, format!("record_every = {bad}\n")).unwrap();
        let o = odin_sim()
            .args(["run", "--quiet", "--scenario"])
            .arg(&scenario)
            .arg("--fmu")
            .arg(controller_fmu())
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{bad}: {err}");
        assert!(err.contains("record_every"), "{bad}: {err}");
    }
    assert!(!out.exists(), "a refused run writes nothing");
}

/// `odin-sim run` into `out` with `args`: its exit code, stdout and stderr.
fn run_with(out: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let o = odin_sim()
        .args(["run", "--no-images", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(out)
        .arg("--fmu")
        .arg(controller_fmu())
        .output()
        .unwrap();
    (o.status.code(), String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
}

/// The four short runs of [`short_run`] with `extra` arguments: their stdout and stderr.
fn short_run_output(out: &Path, extra: &[&str]) -> (String, String) {
    let args = [&["--duration", "30.05", "--fault", "1@10", "--fault", "5@10"][..], extra].concat();
    let (code, stdout, stderr) = run_with(out, &args);
    assert_eq!(code, Some(0), "odin-sim {extra:?}: {stderr}");
    (stdout, stderr)
}

/// summary.json's value of `key` for the run of `case` and `controller`.
fn summary_value(dir: &Path, case: &str, controller: &str, key: &str) -> f64 {
    let runs: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let run = runs
        .iter()
        .find(|r| r["case"] == case && r["controller"] == controller)
        .unwrap_or_else(|| panic!("no run {case}_{controller}"));
    // NaN and the infinities are written as null.
    run[key].as_f64().unwrap_or(f64::NAN)
}

/// Where each blank-separated word of `line` ends (the char index one past its last char).
fn word_ends(line: &str) -> Vec<usize> {
    let chars: Vec<char> = line.chars().collect();
    (0..chars.len())
        .filter(|&i| chars[i] != ' ' && chars.get(i + 1).is_none_or(|c| *c == ' '))
        .map(|i| i + 1)
        .collect()
}

const ROWS: [&str; 3] = ["Horizontal thrusters", "Vertical thrusters", "Total input"];

/// Every case of a printed Table 1 keeps the columns of its unit line (`N*s  sum N  N*s  sum N`):
/// each of the four numbers of a row is one word ending where its unit ends, and every row ends
/// where the column heads end. Returns the four cells of each row, case by case.
fn table1_cells(table: &str) -> Vec<[[String; 4]; 3]> {
    let lines: Vec<&str> = table.lines().collect();
    let mut cases = Vec::new();
    for (k, title) in lines.iter().enumerate().filter(|(_, l)| l.starts_with("Table 1, case ")) {
        let (heads, units) = (lines[k + 1], lines[k + 2]);
        // "sum N" is one unit: its column ends at the N.
        let unit_ends: Vec<usize> = word_ends(units)
            .into_iter()
            .filter(|&e| !units.chars().take(e).collect::<String>().ends_with("sum"))
            .collect();
        assert_eq!(unit_ends.len(), 4, "{units}");
        let end = heads.chars().count();
        let mut case: [[String; 4]; 3] = Default::default();
        for (r, label) in ROWS.iter().enumerate() {
            let row = lines[k + 3 + r];
            assert!(row.starts_with(label), "{title}: {row}");
            assert_eq!(
                row.chars().count(),
                end,
                "{title}: the row ends where the heads end:\n{heads}\n{row}"
            );
            let first = unit_ends[0] - 13;
            let ends: Vec<usize> =
                word_ends(row).into_iter().filter(|&e| e > first && e <= unit_ends[3]).collect();
            assert_eq!(ends, unit_ends, "{title}: the columns of\n{units}\n{row}");
            let chars: Vec<char> = row.chars().collect();
            for (c, e) in unit_ends.iter().enumerate() {
                let cell: String = chars[e - 13..*e].iter().collect();
                assert!(cell.starts_with(' '), "{title}: a blank before {cell:?} in\n{row}");
                case[r][c] = cell.trim().to_string();
            }
        }
        cases.push(case);
    }
    cases
}

/// A cell of Table 1 shows `value`: "diverged" for a non-finite one or one beyond `bound`, else
/// the number to the places printed (`decimals` for plain numbers, four digits in scientific).
fn assert_cell_shows(cell: &str, value: f64, bound: f64, decimals: i32) {
    if !value.is_finite() || value.abs() > bound {
        assert_eq!(cell, "diverged", "{value}");
        return;
    }
    let read: f64 = cell.parse().unwrap_or_else(|_| panic!("{cell:?} is no number"));
    let tolerance =
        if cell.contains('e') { 5e-4 * value.abs() } else { 0.5 * 10f64.powi(-decimals) };
    assert!((read - value).abs() <= tolerance * (1.0 + 1e-12), "{cell} for {value}");
}

/// A summary.json line of `case` and `controller` with every metric 1 but those of `metrics`.
fn summary(case: &str, controller: &str, metrics: &[(&str, f64)]) -> sim::experiment::RunSummary {
    let ones: serde_json::Map<String, serde_json::Value> =
        run_record::Metrics::NAMES.iter().map(|n| (n.to_string(), 1.0.into())).collect();
    let mut metrics_read: run_record::Metrics =
        serde_json::from_value(serde_json::Value::Object(ones)).unwrap();
    // Set after reading: JSON has no NaN or infinity.
    for (name, value) in metrics {
        set_metric(&mut metrics_read, name, *value);
    }
    sim::experiment::RunSummary {
        case: serde_json::from_value(case.into()).unwrap(),
        controller: serde_json::from_value(controller.into()).unwrap(),
        kappa_r: 0.1,
        law: scenario::Law::Paper,
        faults: vec![],
        metrics: metrics_read,
        sample_interval_s: 0.01,
        samples: 30001,
        record_every: 1,
        wall_time_s: 0.0,
        csv: None,
        parquet: None,
    }
}

fn set_metric(m: &mut run_record::Metrics, name: &str, value: f64) {
    let slot = match name {
        "total_input_horizontal_Ns" => &mut m.total_input_horizontal_ns,
        "total_input_horizontal_sum_N" => &mut m.total_input_horizontal_sum_n,
        "total_input_vertical_Ns" => &mut m.total_input_vertical_ns,
        "total_input_vertical_sum_N" => &mut m.total_input_vertical_sum_n,
        "total_input_Ns" => &mut m.total_input_ns,
        "total_input_sum_N" => &mut m.total_input_sum_n,
        _ => panic!("{name}"),
    };
    *slot = value;
}

/// The metrics of Table 1's cells, row by row: N·s and sum N.
const CELL_METRICS: [[&str; 2]; 3] = [
    ["total_input_horizontal_Ns", "total_input_horizontal_sum_N"],
    ["total_input_vertical_Ns", "total_input_vertical_sum_N"],
    ["total_input_Ns", "total_input_sum_N"],
];

#[test]
fn table1_cells_fit_their_column_whatever_the_value() {
    use sim::experiment::{table1_cell, TABLE1_DIVERGED_NS};
    // Plain numbers as `{:>13.2}` printed them, scientific past the width, "diverged" past the
    // bound or for no number.
    for x in [0.0, 789.06, 1001.456, 98190.3, 123456789.125, -3.5] {
        assert_eq!(table1_cell(x, 13, 2, 1e12), format!("{x:>13.2}"));
        assert_eq!(table1_cell(x, 13, 1, 1e12), format!("{x:>13.1}"));
    }
    assert_eq!(table1_cell(5e10, 13, 2, 1e12), "     5.000e10");
    assert_eq!(table1_cell(1_234_567_890.0, 13, 2, 1e12), "      1.235e9");
    assert_eq!(table1_cell(999_999_999.99, 13, 2, 1e12), " 999999999.99");
    for x in [1e17, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.000001e12] {
        assert_eq!(table1_cell(x, 13, 2, 1e12), "     diverged", "{x}");
    }
    assert_eq!(TABLE1_DIVERGED_NS, 1e12);

    // A table with such values keeps its columns, and each cell shows its value.
    let wild = [
        ("total_input_horizontal_Ns", 1e17),
        ("total_input_horizontal_sum_N", 1e19),
        ("total_input_vertical_Ns", f64::NAN),
        ("total_input_vertical_sum_N", f64::NAN),
        ("total_input_Ns", f64::INFINITY),
        ("total_input_sum_N", f64::INFINITY),
    ];
    let large = [
        ("total_input_horizontal_Ns", 5e10),
        ("total_input_horizontal_sum_N", 5e12),
        ("total_input_vertical_Ns", 2.5e9),
        ("total_input_vertical_sum_N", 2.5e11),
        ("total_input_Ns", 5.25e10),
        ("total_input_sum_N", 5.25e12),
    ];
    let plain = [
        ("total_input_horizontal_Ns", 473.75),
        ("total_input_Ns", 789.06),
        ("total_input_sum_N", 78906.1),
    ];
    let runs = [
        [summary("no_fault", "conventional", &wild), summary("no_fault", "region", &large)],
        [summary("fault", "conventional", &plain), summary("fault", "region", &large[..1])],
    ];
    let table = sim::experiment::table1(&runs.concat());
    let cases = table1_cells(&table);
    assert_eq!(cases.len(), 2, "{table}");
    for (case, [conv, region]) in cases.iter().zip(&runs) {
        for (r, names) in CELL_METRICS.iter().enumerate() {
            for (c, (run, name)) in
                [(conv, names[0]), (conv, names[1]), (region, names[0]), (region, names[1])]
                    .into_iter()
                    .enumerate()
            {
                let (bound, decimals) = if c % 2 == 0 { (1e12, 2) } else { (1e14, 1) };
                assert_cell_shows(&case[r][c], run.metrics.get(name).unwrap(), bound, decimals);
            }
        }
    }
    assert!(
        table.contains("region vs conventional total input: n/a (diverged) (paper: -2.1 %)"),
        "{table}"
    );
}

/// The paper's law under noisy sensors runs away (10^14 N·s in 30 s): Table 1 keeps its columns
/// and shows it as diverged, every other number as summary.json has it.
#[test]
fn a_diverged_table1_keeps_its_columns() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("noisy.toml");
    std::fs::write(&scenario, "sensors = \"noisy\"\n").unwrap();
    let out = dir.path().join("out");
    let (stdout, _) = short_run_output(&out, &["--scenario", scenario.to_str().unwrap()]);
    let cases = table1_cells(&stdout);
    assert_eq!(cases.len(), 2, "{stdout}");
    let mut diverged = 0;
    for (case, name) in cases.iter().zip(["no_fault", "fault"]) {
        for (r, names) in CELL_METRICS.iter().enumerate() {
            for (c, (controller, metric)) in [
                ("conventional", names[0]),
                ("conventional", names[1]),
                ("region", names[0]),
                ("region", names[1]),
            ]
            .into_iter()
            .enumerate()
            {
                let value = summary_value(&out, name, controller, metric);
                let (bound, decimals) = if c % 2 == 0 { (1e12, 2) } else { (1e14, 1) };
                assert_cell_shows(&case[r][c], value, bound, decimals);
                diverged += usize::from(case[r][c] == "diverged");
            }
        }
    }
    assert!(
        diverged > 0,
        "the paper's law under noisy sensors no longer diverges in 30 s:\n{stdout}"
    );
}

/// The line under each case of Table 1, starting with `start`.
fn line_of<'a>(stdout: &'a str, case: &str, start: &str) -> &'a str {
    let block = stdout
        .split("\nTable 1, case ")
        .find(|b| b.starts_with(&format!("{case}:")))
        .unwrap_or_else(|| panic!("no case {case}:\n{stdout}"));
    block
        .lines()
        .find(|l| l.starts_with(start))
        .unwrap_or_else(|| panic!("no line {start:?} in case {case}:\n{block}"))
}

/// The figure between `before` and `after` in `line`.
fn figure(line: &str, before: &str, after: &str) -> f64 {
    let rest =
        &line[line.find(before).unwrap_or_else(|| panic!("{before:?} in {line}")) + before.len()..];
    rest[..rest.find(after).unwrap_or_else(|| panic!("{after:?} in {rest}"))]
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("{rest}"))
}

/// With law 1 each percentage names its baseline: law 1's own tracking, and the paper's tracking
/// of the same case, whose figure is what the same runs with law 0 write to summary.json.
#[test]
fn law_1s_headline_names_its_baselines() {
    let dir = tempfile::tempdir().unwrap();
    let (law0, law1) = (dir.path().join("law0"), dir.path().join("law1"));
    let (paper, _) = short_run_output(&law0, &[]);
    let (stdout, _) = short_run_output(&law1, &["--law", "1"]);
    for case in ["no_fault", "fault"] {
        let ns = |dir: &Path, controller| summary_value(dir, case, controller, "total_input_Ns");
        let percent = |from: f64, to: f64| 100.0 * (to - from) / from;
        // Law 0: the line as the paper's comparison always read, and no other.
        let line = line_of(&paper, case, "region vs conventional total input: ");
        assert!(
            (figure(line, "total input: ", " %")
                - percent(ns(&law0, "conventional"), ns(&law0, "region")))
            .abs()
                <= 0.05 + 1e-9,
            "{line}"
        );
        assert!(line.contains(" % (paper: -2.1 %); rms error after 60 s: "), "{line}");
        // The runs end at 30 s, before any sample the rms error after 60 s is taken over.
        assert!(line.ends_with("rms error after 60 s: n/a vs n/a"), "{line}");
        assert!(!paper.contains("NaN") && !stdout.contains("NaN"), "{paper}\n{stdout}");
        assert!(!paper.contains("paper's tracking"), "{paper}");
        // Law 1 against its own tracking, the paper's figure named as law 0's.
        let line = line_of(&stdout, case, "region (law 1) vs conventional (law 1) total input: ");
        assert!(
            (figure(line, "total input: ", " %")
                - percent(ns(&law1, "conventional"), ns(&law1, "region")))
            .abs()
                <= 0.05 + 1e-9,
            "{line}"
        );
        assert!(line.contains("(paper, both law 0: -2.1 %)"), "{line}");
        // ... and against the paper's tracking: the law-0 run's conventional total input.
        let line = line_of(&stdout, case, "region (law 1) vs the paper's tracking (law 0, kappa_r = 0.001, same scenario) total input: ");
        let (region, tracking) = (ns(&law1, "region"), ns(&law0, "conventional"));
        assert!((figure(line, "% (", " vs") - region).abs() <= 0.005 + 1e-9, "{line}");
        assert!(
            (figure(&line[line.find("% (").unwrap()..], " vs ", " N*s") - tracking).abs()
                <= 0.005 + 1e-9,
            "{line} vs {tracking}"
        );
        assert!(
            (figure(line, "total input: ", " %") - percent(tracking, region)).abs() <= 0.05 + 1e-9,
            "{line}"
        );
    }
    // The paper's tracking runs alongside and is written nowhere.
    let mut files: Vec<String> = std::fs::read_dir(&law1)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "fault_conventional.csv",
            "fault_region.csv",
            "manifest.json",
            "no_fault_conventional.csv",
            "no_fault_region.csv",
            "summary.json"
        ]
    );
}

/// A harbour run's saturated allocator reports each time it saturates again: each message is
/// printed three times at most, then counted, the counts those of the runs' own logs.
#[test]
fn repeated_fmu_messages_are_counted_not_repeated() {
    let harbour = root().join("scenarios/harbour.toml");
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--scenario",
        harbour.to_str().unwrap(),
        "--law",
        "1",
        "--duration",
        "30",
        "--fault",
        "1@10",
        "--fault",
        "5@10",
    ];
    let (code, _, stderr) = run_with(dir.path(), &args);
    assert_eq!(code, Some(0), "{stderr}");

    // The same four runs through the library, their logs counted here.
    let mut scenario = sim::experiment::ScenarioFile::load(&harbour).unwrap();
    (scenario.duration, scenario.law, scenario.faults) =
        (30.0, scenario::Law::Robust, vec!["1@10".into(), "5@10".into()]);
    let results = sim::experiment::run_all(
        &controller_fmu(),
        &scenario.runs().unwrap(),
        sim::experiment::quiet,
    )
    .unwrap();
    let mut most = 0;
    for r in &results {
        let mut counts: std::collections::BTreeMap<String, usize> = Default::default();
        for m in r.log.iter().filter(|m| m.status >= 1) {
            *counts
                .entry(format!("{}: FMU {}: {}", r.spec.label, m.category, m.message))
                .or_default() += 1;
        }
        for (line, n) in counts {
            most = most.max(n);
            assert_eq!(
                stderr.lines().filter(|l| *l == line).count(),
                n.min(3),
                "{line}:\n{stderr}"
            );
            let (head, message) = line.split_once(": FMU ").unwrap();
            let (category, message) = message.split_once(": ").unwrap();
            let more = format!(
                "{head}: FMU {category}: … {} more like this: {message}",
                n.saturating_sub(3)
            );
            assert_eq!(
                stderr.lines().filter(|l| *l == more).count(),
                usize::from(n > 3),
                "{more}:\n{stderr}"
            );
        }
    }
    assert!(most > 3, "no message came more than three times, nothing was counted:\n{stderr}");
    // Every line printed, the paper's tracking runs' included, at most three times.
    for line in stderr.lines() {
        assert!(stderr.lines().filter(|l| *l == line).count() <= 3, "{line}:\n{stderr}");
    }
}

/// A fault after the end of the run is refused naming the faults, where they came from and both
/// ways out, and nothing is written.
#[test]
fn a_fault_after_the_end_of_the_run_names_the_flags_that_fix_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let scenario = dir.path().join("late.toml");
    std::fs::write(&scenario, "faults = [\"3@200\"]\nduration = 150\n").unwrap();
    let ways_out = |end: &str, latest: &str| {
        format!("give --fault THRUSTER@TIME with TIME within the run (at most {end} s; repeat the flag for several faults), or a --duration of at least {latest} s")
    };
    for (args, first, named, source, end, latest) in [
        (
            &["--duration", "60"][..],
            "120",
            "faults 1@120, 5@120",
            "(the defaults, as no --fault is given) are",
            "60",
            "120",
        ),
        (
            &["--duration", "60", "--fault", "1@30", "--fault", "5@70"],
            "70",
            "fault 5@70",
            "(given with --fault) is",
            "60",
            "70",
        ),
        (
            &["--scenario", scenario.to_str().unwrap()],
            "200",
            "fault 3@200",
            &format!("(key `faults` of {}) is", scenario.display()),
            "150",
            "200",
        ),
    ] {
        let (code, _, stderr) = run_with(&out, args);
        assert_eq!(code, Some(1), "{args:?}: {stderr}");
        // The library's words (those of a scenario or campaign file) come first.
        let library = format!("key `faults`: {first} s is after the end of the run ({end} s)");
        let expected = format!("odin-sim: error: {library}: case 2's {named} {source} after the end of the run at {end} s: {}\n", ways_out(end, latest));
        assert_eq!(stderr, expected, "{args:?}");
    }
    assert!(!out.exists(), "a refused run writes nothing");
    // Both ways out run.
    for args in
        [&["--duration", "60", "--fault", "1@30", "--fault", "5@60"][..], &["--duration", "120"]]
    {
        let (code, _, stderr) = run_with(&out, args);
        assert_eq!(code, Some(0), "{args:?}: {stderr}");
    }
}

#[test]
fn a_diverging_paper_tracking_baseline_is_reported_and_the_four_runs_stand() {
    // Law 1 in the harbour on the `kf` observer's estimate (the wave motion kept): the paper's
    // law, run beside the four as Table 1's second baseline, diverges within 9 s. That is a
    // finding about the baseline, not a failure of the four runs.
    let dir = tempfile::tempdir().unwrap();
    let scenario = root().join("scenarios/harbour.toml");
    let (code, stdout, stderr) = run_with(
        dir.path(),
        &[
            "--scenario",
            scenario.to_str().unwrap(),
            "--law",
            "1",
            "--observer",
            "kf",
            "--duration",
            "12",
            "--fault",
            "1@6",
        ],
    );
    assert_eq!(code, Some(0), "{stderr}");
    let said = stdout.matches("no comparison with the paper's tracking (law 0, same scenario)");
    assert_eq!(said.count(), 2, "one line per case: {stdout}");
    assert!(stdout.contains("not finite"), "the reason is given: {stdout}");
    let runs: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(runs.len(), 4);
    assert!(runs.iter().all(|r| r["total_input_Ns"].as_f64().is_some_and(f64::is_finite)));
}

#[test]
fn without_a_controller_fmu_the_error_says_where_it_looked_and_how_to_give_one() {
    let dir = tempfile::tempdir().unwrap();
    let o = odin_sim()
        .args(["run", "--no-images", "--quiet", "--duration", "1", "--out"])
        .arg(dir.path().join("out"))
        .env_remove("ODIN_CONTROLLER_FMU")
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("target/fmu/OdinRegionController.fmu")
            && stderr.contains("--fmu")
            && stderr.contains("ODIN_CONTROLLER_FMU"),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists(), "nothing is written");
}
