//! Table 1 of the paper, from the runs' summaries, beside the paper's numbers.

use super::summary::{summarize, RunSummary};
use crate::master::RunResult;
use crate::record::RecordFormat;
use scenario::cases::{Case, ControllerKind, Law};

/// The paper's Table 1 (conventional vs proposed): horizontal, vertical, total.
pub const PAPER_TABLE1: [(f64, f64); 3] = [(487.42, 483.29), (229.53, 218.43), (716.95, 701.72)];

/// A total input beyond this (N·s) is shown as "diverged", not as a figure: what the plant's
/// thrusters can give is bounded (eight at the default 100 N limit, √8 · 100 N ≈ 283 N, about
/// 85 kN·s over the paper's 300 s), so only commands that have run away reach it, as the paper's
/// law does under noisy sensors (10^16 N·s).
pub const TABLE1_DIVERGED_NS: f64 = 1e12;

/// The width of each number column of Table 1 (characters).
const TABLE1_COLUMN: usize = 13;

/// One number of Table 1, right-aligned in a column `width` wide with at least one blank before
/// it, so that columns never run together: `decimals` places as the table always printed them
/// while that fits, scientific notation where it would not, and "diverged" for a value that is
/// not finite or beyond `bound` in magnitude.
pub fn table1_cell(x: f64, width: usize, decimals: usize, bound: f64) -> String {
    let text = if diverged(x, bound) {
        "diverged".to_string()
    } else {
        let plain = format!("{x:.decimals$}");
        if plain.len() < width {
            plain
        } else {
            format!("{x:.3e}")
        }
    };
    format!("{text:>width$}")
}

/// Whether Table 1 shows `x` as "diverged": no number, or beyond `bound` in magnitude.
fn diverged(x: f64, bound: f64) -> bool {
    !x.is_finite() || x.abs() > bound
}

/// Table 1 as the paper lays it out, per case, with the paper's numbers beside.
pub fn table1(summaries: &[RunSummary]) -> String {
    table1_against(summaries, &[])
}

/// [`table1`] for runs of a law other than the paper's, with `paper_tracking` the paper's
/// conventional tracking (law 0) of each case under the same scenario: each case's headline then
/// also compares region control against it, since that law's own tracking is another baseline.
/// Without them (`odin-sim` gives none for the paper's law) the table is [`table1`]'s.
pub fn table1_against(summaries: &[RunSummary], paper_tracking: &[RunResult]) -> String {
    let mut s = String::new();
    for case in Case::ALL {
        let pick =
            |c: ControllerKind| summaries.iter().find(|r| r.case == case && r.controller == c);
        let (Some(conv), Some(region)) =
            (pick(ControllerKind::Conventional), pick(ControllerKind::Region))
        else {
            continue;
        };
        s += &table1_rows(conv, region);
        s += &table1_headline(conv, region);
        if let Some(paper) = paper_tracking.iter().find(|r| {
            r.spec.case == case
                && r.spec.law == Law::Paper
                && r.spec.controller == ControllerKind::Conventional
        }) {
            s += &paper_tracking_line(region, paper);
        }
    }
    s
}

/// A case's title, column heads and the three rows of Table 1.
fn table1_rows(conv: &RunSummary, region: &RunSummary) -> String {
    let (conv_m, region_m) = (&conv.metrics, &region.metrics);
    let mut s = format!(
        "\nTable 1, case {}: total input = sum over the {} samples of ||F||_2, times dt = {} s\n",
        conv.case, conv.samples, conv.sample_interval_s
    );
    s += &format!(
        "{:<24}{:>26}{:>26}{:>20}\n",
        "", "Conventional tracking", "Proposed (region)", "paper (conv / reg)"
    );
    s += &format!("{:<24}{:>13}{:>13}{:>13}{:>13}\n", "", "N*s", "sum N", "N*s", "sum N");
    let rows = [
        (
            "Horizontal thrusters",
            conv_m.total_input_horizontal_ns,
            conv_m.total_input_horizontal_sum_n,
            region_m.total_input_horizontal_ns,
            region_m.total_input_horizontal_sum_n,
        ),
        (
            "Vertical thrusters",
            conv_m.total_input_vertical_ns,
            conv_m.total_input_vertical_sum_n,
            region_m.total_input_vertical_ns,
            region_m.total_input_vertical_sum_n,
        ),
        (
            "Total input",
            conv_m.total_input_ns,
            conv_m.total_input_sum_n,
            region_m.total_input_ns,
            region_m.total_input_sum_n,
        ),
    ];
    // "sum N" is N·s / dt: the same runs diverge in both columns.
    let ns = |x: f64| table1_cell(x, TABLE1_COLUMN, 2, TABLE1_DIVERGED_NS);
    let sum_n =
        |x: f64| table1_cell(x, TABLE1_COLUMN, 1, TABLE1_DIVERGED_NS / conv.sample_interval_s);
    for ((label, a, b, c, d), (pc, pr)) in rows.iter().zip(PAPER_TABLE1) {
        s += &format!(
            "{label:<24}{}{}{}{}{:>20}\n",
            ns(*a),
            sum_n(*b),
            ns(*c),
            sum_n(*d),
            format!("{pc:.2} / {pr:.2}")
        );
    }
    s
}

/// `to` against `from` in per cent (`+2.5 %`), or "n/a (diverged)" where either total input is
/// one Table 1 shows as diverged.
fn percent_change(from: f64, to: f64) -> String {
    if diverged(from, TABLE1_DIVERGED_NS) || diverged(to, TABLE1_DIVERGED_NS) {
        "n/a (diverged)".into()
    } else {
        format!("{:+.1} %", 100.0 * (to - from) / from)
    }
}

/// The line under a case's rows: region against conventional control, beside the paper's figure,
/// and the rms errors. For another law than the paper's it names the law both runs use, since
/// the paper's figure compares two runs of law 0.
fn table1_headline(conv: &RunSummary, region: &RunSummary) -> String {
    let change = percent_change(conv.metrics.total_input_ns, region.metrics.total_input_ns);
    let paper = 100.0 * (PAPER_TABLE1[2].1 - PAPER_TABLE1[2].0) / PAPER_TABLE1[2].0;
    let (rms_region, rms_conv) =
        (rms_text(region.metrics.rms_error_after_60s), rms_text(conv.metrics.rms_error_after_60s));
    if conv.law == Law::Paper && region.law == Law::Paper {
        format!("region vs conventional total input: {change} (paper: {paper:+.1} %); rms error after 60 s: {rms_region} vs {rms_conv}\n")
    } else {
        format!(
            "region (law {}) vs conventional (law {}) total input: {change} (paper, both law 0: {paper:+.1} %); rms error after 60 s: {rms_region} vs {rms_conv}\n",
            region.law.index(),
            conv.law.index()
        )
    }
}

/// An rms error of the headline (m, 4 decimals), or "n/a" where it is not a number: a run that
/// ends before 60 s has no sample to take it over (`Metrics::rms_error_after_60s` is NaN), and
/// "NaN" would read as a failed run.
fn rms_text(rms: f64) -> String {
    if rms.is_finite() {
        format!("{rms:.4}")
    } else {
        "n/a".into()
    }
}

/// The line comparing region control with the paper's tracking of the same case (`paper`, a run
/// of law 0 under the same scenario), its total input computed as summary.json's.
fn paper_tracking_line(region: &RunSummary, paper: &RunResult) -> String {
    let paper_ns = summarize(paper, "", RecordFormat::Csv, 1).metrics.total_input_ns;
    let change = percent_change(paper_ns, region.metrics.total_input_ns);
    let ns = |x: f64| table1_cell(x, TABLE1_COLUMN, 2, TABLE1_DIVERGED_NS).trim_start().to_string();
    format!(
        "region (law {}) vs the paper's tracking (law 0, kappa_r = {}, same scenario) total input: {change} ({} vs {} N*s)\n",
        region.law.index(),
        paper.spec.kappa_r,
        ns(region.metrics.total_input_ns),
        ns(paper_ns)
    )
}
