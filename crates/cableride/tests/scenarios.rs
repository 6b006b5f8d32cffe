//! Every single-ride scenario in `scenarios/` (a file whose top-level keys are all rocking
//! sections; sweep files with a `[sweep]` section are run by the sweep tests) parses,
//! resolves and simulates, and its shaped run leaves far less residual than the unshaped one.

use cableride::scenario::{Scenario, simulate};

const SECTIONS: [&str; 6] = [
    "cable",
    "robot",
    "command",
    "counterweight",
    "shaper",
    "solver",
];

#[test]
fn every_ride_scenario_runs() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        if !table.keys().all(|k| SECTIONS.contains(&k.as_str())) {
            continue;
        }
        let scenario = Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let result = simulate(&scenario).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(result.runs.len(), 2, "{name}");
        let (unshaped, shaped) = (&result.runs[0].metrics, &result.runs[1].metrics);
        assert!(
            shaped.residual_amplitude < 0.1 * unshaped.residual_amplitude,
            "{name}: {shaped:?} vs {unshaped:?}"
        );
        count += 1;
    }
    assert!(
        count >= 3,
        "found {count} ride scenarios in {}",
        dir.display()
    );
}
