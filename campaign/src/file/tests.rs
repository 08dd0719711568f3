use super::*;
use crate::point::expand_sets;
use scenario::Allocator;

/// The values the run axis `key` gives, read back from its levels.
fn values<T>(c: &Campaign, key: &str, get: fn(&Point) -> T) -> Vec<T> {
    let i = crate::axes::AXES.iter().position(|a| a.key == key).unwrap();
    c.axes[i]
        .iter()
        .map(|l| {
            let mut p = Point::new(c.duration, c.step);
            l.apply(&mut p);
            get(&p)
        })
        .collect()
}

const GOOD: &str = "duration = 30\n[faults]\nsets = [\"none\", \"singles\", \"doubles\", \"1+2+5\"]\ntimes = [10]\n";

#[test]
fn counts_of_the_named_sets() {
    let c = parse(GOOD, "t.toml").unwrap();
    // 1 + 8 + C(8,2) = 28 + 1 explicit triple.
    let sets = values(&c, "faults", |p| (p.fault_set.clone(), p.fault_time));
    assert_eq!(sets.len(), 1 + 8 + 28 + 1);
    assert_eq!(expand_sets("triples").unwrap().len(), 56);
    assert_eq!(sets[0], (vec![], None));
    assert_eq!(sets.last().unwrap(), &(vec![1, 2, 5], Some(10.0)));
    assert_eq!(c.step, 0.01);
}

/// `n` values 0.1, 0.2, ... for a list key.
fn list(n: usize) -> String {
    (1..=n).map(|i| format!("{}.0", i)).collect::<Vec<_>>().join(", ")
}

#[test]
fn a_huge_cross_product_is_refused_before_it_is_built() {
    // 37 fault sets x 5 lists of 10 (direction: 12) x 4 allocators: 1.8e7 runs, refused at once.
    let text = format!(
        "duration = 30\n[faults]\nsets = [\"none\", \"singles\", \"doubles\"]\ntimes = [1]\n[parameters]\ntheta_hat_fraction = [{l}]\nkappa_r = [{l}]\ncurrent_speed = [{l}]\ncurrent_direction_deg = [{d}]\nf_max = [{l}]\nallocator = [0, 1, 2, 3]\n",
        l = list(10),
        d = list(12)
    );
    let t0 = std::time::Instant::now();
    let e = parse(&text, "t.toml").unwrap_err();
    assert!(t0.elapsed().as_secs_f64() < 1.0);
    assert_eq!((e.line, e.key.as_str()), (Some(3), "faults.sets x faults.times"), "{e}");
    assert!(e.message.contains("17760000 runs"), "{e}");
    assert!(
        e.message.contains("parameters.kappa_r 10")
            && e.message.contains("parameters.current_direction_deg 12"),
        "{e}"
    );
    assert!(e.message.contains(&MAX_RUNS.to_string()), "{e}");
    // Lists long enough to overflow u64 are refused the same way.
    let long = format!("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkappa_r = [{l}]\ntheta_hat_fraction = [{l}]\nf_max = [{l}]\ncurrent_speed = [{l}]\ncurrent_direction_deg = [{l}]\n", l = list(9000));
    let e = parse(&long, "t.toml").unwrap_err();
    assert!(e.message.contains("more than 2^64 runs"), "{e}");
    assert!(e.key.starts_with("parameters."), "{e}");
}

#[test]
fn a_cross_product_at_the_limit_is_accepted() {
    // 1 x 1000 x 1000 = MAX_RUNS exactly.
    let text = format!("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkappa_r = [{l}]\nf_max = [{l}]\n", l = list(1000));
    assert!(parse(&text, "t.toml").is_ok());
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let e = parse(
        "duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkapa_r = [0.1]\n",
        "t.toml",
    )
    .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(5), "kapa_r"), "{e}");
}

#[test]
fn thruster_nine_is_named_with_its_line() {
    let e =
        parse("duration = 30\n[faults]\nsets = [\"none\",\n  \"1+9\"]\ntimes = [1]\n", "t.toml")
            .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(4), "faults.sets"), "{e}");
    assert!(e.message.contains("thruster 9"), "{e}");
}

#[test]
fn negative_time_is_named_with_its_line() {
    let e = parse("duration = 30\n\n[faults]\nsets = [\"1\"]\ntimes = [5, -2]\n", "t.toml")
        .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(5), "faults.times"), "{e}");
    assert!(e.to_string().starts_with("t.toml:5: key `faults.times`"), "{e}");
}

#[test]
fn allocator_outside_zero_to_three_is_named_with_its_line() {
    let e = parse(
        "duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [0,\n 4]\n",
        "t",
    )
    .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(6), "parameters.allocator"), "{e}");
    assert!(e.message.contains("got 4: it is not an allocator"), "{e}");
    let e = parse(
        "duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [\"boxed\"]\n",
        "t",
    )
    .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(5), "parameters.allocator"), "{e}");
    assert!(e.message.contains("\"boxed\"") && e.message.contains("3 (box)"), "{e}");
    // By number or by name, the same allocators.
    let c = parse("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [3, 1, \"minimax\"]\n", "t").unwrap();
    assert_eq!(
        values(&c, "allocator", |p| p.allocator),
        vec![Allocator::Box, Allocator::SaturationWeighted, Allocator::Minimax]
    );
    assert_eq!(
        values(&parse(GOOD, "t").unwrap(), "allocator", |p| p.allocator),
        vec![Allocator::Pseudoinverse]
    );
}

#[test]
fn unknown_metric_and_missing_times_are_refused() {
    let e = parse("duration = 30\nmetrics = [\"fun\"]\n[faults]\nsets = [\"none\"]\n", "t")
        .unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(2), "metrics"));
    let e = parse("duration = 30\n[faults]\nsets = [\"2\"]\n", "t").unwrap_err();
    assert_eq!(e.key, "faults.times");
}

const AXES: &str = "duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\n";

#[test]
fn law_and_start_offset_are_read_and_default_to_the_old_runs() {
    let c = parse(GOOD, "t").unwrap();
    assert_eq!(values(&c, "law", |p| p.law.index()), vec![0]);
    assert_eq!(
        values(&c, "start_offset", |p| p.start_offset),
        vec![StartOffset { radial_m: 0.0, yaw_deg: 0.0 }]
    );
    let c = parse(&format!("{AXES}law = [0, 1]\nstart_offset = [\"0\", \"3m\", \"10 m\", \"yaw90\", \"3m + yaw-45\"]\n"), "t").unwrap();
    assert_eq!(values(&c, "law", |p| p.law.index()), vec![0, 1]);
    let offsets = values(&c, "start_offset", |p| p.start_offset);
    let texts: Vec<String> = offsets.iter().map(|o| o.canonical()).collect();
    assert_eq!(texts, ["0", "3m", "10m", "yaw90", "3m+yaw-45"]);
    assert_eq!(offsets[2], StartOffset { radial_m: 10.0, yaw_deg: 0.0 });
    assert_eq!(offsets[4], StartOffset { radial_m: 3.0, yaw_deg: -45.0 });
}

#[test]
fn bad_law_and_start_offset_are_named_with_line_and_key() {
    let e = parse(&format!("{AXES}law = [0,\n  2]\n"), "t.toml").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(6), "parameters.law"), "{e}");
    assert!(
        e.to_string().starts_with("t.toml:6: key `parameters.law`: 2 is not a control law"),
        "{e}"
    );
    let e = parse(&format!("{AXES}law = []\n"), "t").unwrap_err();
    assert_eq!(e.key, "parameters.law", "{e}");
    for (bad, why) in [
        ("3", "no unit"),
        ("3km", "not a number"),
        ("yawx", "not a number"),
        ("3m+4m", "repeats"),
        ("", "no unit"),
        ("infm", "not finite"),
    ] {
        let e = parse(&format!("{AXES}start_offset = [\"0\",\n\n  \"{bad}\"]\n"), "t.toml")
            .unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(7), "parameters.start_offset"), "{bad}: {e}");
        assert!(e.message.contains(why) && e.message.contains(&format!("'{bad}'")), "{bad}: {e}");
    }
    let e = parse(&format!("{AXES}start_offset = []\n"), "t").unwrap_err();
    assert_eq!(e.key, "parameters.start_offset", "{e}");
    // A misspelt key is refused by serde with its line.
    let e = parse(&format!("{AXES}\nstart_ofset = [\"3m\"]\n"), "t").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(6), "start_ofset"), "{e}");
}
