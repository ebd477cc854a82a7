//! The built-in scenarios equal what the KML import makes of ArduSim's files.
#![cfg(not(target_arch = "wasm32"))]

use dffp::scenario::{builtin, builtin::ARDUSIM_FILES, kml};
use std::path::Path;

#[test]
fn builtins_equal_the_import_of_the_fixtures() {
    for (name, file, ..) in ARDUSIM_FILES {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("src/scenario/ardusim")
            .join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let mut imported = kml::import(&text, name).unwrap();
        let b = builtin(name).unwrap();
        imported.description = b.description.clone();
        assert_eq!(b, imported, "{name}");
    }
}

#[test]
fn fixtures_are_ardusims_files_unchanged() {
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/ardusim-missions");
    if !shared.exists() {
        eprintln!("../shared/ardusim-missions not beside the checkout; skipped");
        return;
    }
    for (_, file, ..) in ARDUSIM_FILES {
        let ours = std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("src/scenario/ardusim")
                .join(file),
        )
        .unwrap();
        let theirs = std::fs::read(shared.join(file)).unwrap();
        assert_eq!(ours, theirs, "{file}");
    }
}

#[test]
fn geometry_matches_spec_table() {
    // SPEC.md's table, to its 0.1 m.
    let table: [(&str, [f64; 4], [f64; 4]); 5] = [
        (
            "CR90",
            [9.6, 200.6, 8.6, -200.6],
            [208.2, 7.7, -208.2, -5.6],
        ),
        (
            "SD45",
            [-0.5, 200.6, -1.5, -200.6],
            [-144.9, 138.5, 144.9, -134.5],
        ),
        (
            "OD45",
            [-2.2, -193.2, -0.4, 193.2],
            [-144.9, 132.9, 144.9, -140.1],
        ),
        ("HO", [0.5, 200.6, -0.5, -200.6], [-0.5, -200.6, 0.5, 200.6]),
        (
            "TO",
            [95.5, 561.6, -111.9, -739.9],
            [118.6, 739.9, -118.6, -724.8],
        ),
    ];
    for (name, a, b) in table {
        let s = builtin(name).unwrap();
        assert_eq!(s.drones.len(), 2);
        for (d, want) in s.drones.iter().zip([a, b]) {
            let got = [d.route[0][0], d.route[0][1], d.route[1][0], d.route[1][1]];
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 0.051,
                    "{name} {}: {got:?} vs {want:?}",
                    d.id
                );
            }
            assert!(d.route.iter().all(|p| p[2] == 40.0));
        }
        assert_eq!(s.drones[0].id, "uav1");
    }
}
