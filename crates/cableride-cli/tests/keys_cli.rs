//! CLI tests of `cableride keys` and of the generated docs/scenario.md (issue 14, item 7).

mod common;
use common::{cableride, stderr};

#[test]
fn docs_scenario_md_is_what_keys_markdown_prints() {
    // The doc is generated from the library's key table; this keeps it in sync.
    let o = cableride(&["keys", "--markdown"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let generated = String::from_utf8(o.stdout).unwrap();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/scenario.md");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        generated == on_disk,
        "docs/scenario.md is out of date with the key table; regenerate it with\n  \
         cargo run -p cableride-cli -- keys --markdown > docs/scenario.md"
    );
}

#[test]
fn keys_lists_every_key_with_unit_default_range_and_meaning() {
    let v = common::json(&["keys", "--json"]);
    let keys = v.as_array().unwrap();
    assert!(keys.len() >= 45, "{}", keys.len());
    let speed = keys
        .iter()
        .find(|k| k["key"] == "command.max_velocity")
        .unwrap();
    assert_eq!(speed["unit"], "m/s");
    assert_eq!(speed["default"], "0.3");
    assert_eq!(speed["allowed"], "(0, ∞)");
    for k in keys {
        for field in ["key", "unit", "default", "allowed", "meaning"] {
            assert!(k[field].is_string(), "{k}");
        }
    }
    let o = cableride(&["keys"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("shaper.band_hz") && text.contains("Partial cable"));
}

#[test]
fn a_partial_cable_shows_which_values_were_derived() {
    // --set cable.span=200: span given, sag Table 7's 9.7 m, length derived (the library
    // test checks the length against the closed-form catenary).
    let v = common::json(&[
        "simulate",
        "--set",
        "cable.span=200",
        "--set",
        "solver.method=linear",
        "--json",
    ]);
    let c = &v["cable"];
    assert_eq!(c["span_m"], 200.0);
    assert_eq!(c["sag_m"], 9.7);
    assert_eq!(c["sources"]["span"], "given");
    assert_eq!(c["sources"]["sag"], "table7");
    assert_eq!(c["sources"]["length"], "derived");
    let o = cableride(&[
        "simulate",
        "--set",
        "cable.span=200",
        "--set",
        "solver.method=linear",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains(
            "cable: span 200 m (given), length 201.25 m (derived), sag 9.7 m (Table 7 default)"
        ),
        "{text}"
    );
}
