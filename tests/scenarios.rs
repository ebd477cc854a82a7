//! The built-in scenarios against ArduSim's own files and the geometry the thesis and SPEC.md give.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    // Measuring the fixtures natively: std's maths is fine here.
    clippy::disallowed_methods,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::scenario::{builtin, builtin::ARDUSIM_FILES, from_file, Scenario};
use std::path::{Path, PathBuf};

/// ArduSim's mission files as the project received them (../shared beside the checkout, as CI
/// has it). Missing is a failure, not a skip: a silent pass would check nothing.
fn shared(file: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/ardusim-missions");
    assert!(
        dir.is_dir(),
        "{} is missing: the fixtures are checked against ArduSim's files in ../shared (CI clones beside it)",
        dir.display()
    );
    dir.join(file)
}

#[test]
fn fixtures_are_ardusims_files_unchanged() {
    for (_, file, _) in ARDUSIM_FILES {
        let ours = std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("src/scenario/ardusim")
                .join(file),
        )
        .unwrap();
        let theirs = std::fs::read(shared(file)).unwrap();
        assert_eq!(ours, theirs, "{file}");
    }
}

#[test]
fn builtins_equal_the_import_of_ardusims_files() {
    // The built-ins are read at compile time (build.rs); this imports ArduSim's originals at run
    // time through the command line's path and compares.
    for (name, file, _) in ARDUSIM_FILES {
        let path = shared(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let mut imported = from_file(&path.to_string_lossy(), &text).unwrap();
        let b = builtin(name).unwrap();
        assert_eq!(imported.name, name);
        imported.description = b.description.clone();
        assert_eq!(b, imported, "{name}");
    }
}

fn start_end(s: &Scenario, i: usize) -> ([f64; 3], [f64; 3]) {
    let r = &s.drones[i].route;
    (r[0], r[r.len() - 1])
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The angle between the two drones' tracks, degrees (0: same direction, 180: head-on).
fn track_angle(s: &Scenario) -> f64 {
    let (a0, a1) = start_end(s, 0);
    let (b0, b1) = start_end(s, 1);
    let (ax, ay) = (a1[0] - a0[0], a1[1] - a0[1]);
    let (bx, by) = (b1[0] - b0[0], b1[1] - b0[1]);
    ((ax * bx + ay * by) / (ax.hypot(ay) * bx.hypot(by)))
        .acos()
        .to_degrees()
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
            // Flown at ArduSim's 40 m, every point.
            assert!(d.route.iter().all(|p| p[2] == 40.0), "{name} {}", d.id);
        }
        assert_eq!(s.drones[0].id, "uav1");
    }
}

#[test]
fn crossing_angles_and_distances_are_the_thesis_s() {
    // The names say the angles: an 88-degree crossing, 47 degrees the same way, 133 degrees
    // apart, head-on, and the takeover on one track.
    for (name, angle, tol) in [
        ("CR90", 88.0, 1.0),
        ("SD45", 47.0, 1.0),
        ("OD45", 133.0, 1.0),
        ("HO", 180.0, 0.5),
        ("TO", 0.0, 1.0),
    ] {
        let a = track_angle(&builtin(name).unwrap());
        assert!(
            (a - angle).abs() <= tol,
            "{name}: {a:.2} degrees, want {angle}"
        );
    }
    // HO: the drones start at each other's end, 401 m apart.
    let ho = builtin("HO").unwrap();
    let (a0, a1) = start_end(&ho, 0);
    let (b0, b1) = start_end(&ho, 1);
    assert!((dist2(a0, b0) - 401.2).abs() < 0.2, "{}", dist2(a0, b0));
    assert_eq!((a0, a1), (b1, b0));
    // CR90: the tracks cross about 200 m from both starts.
    let cr = builtin("CR90").unwrap();
    let (c0, _) = start_end(&cr, 0);
    let (d0, _) = start_end(&cr, 1);
    assert!((c0[1] - 200.0).abs() < 8.0 && (d0[0] - 200.0).abs() < 9.0);
    // TO: uav2 starts about 179 m behind uav1 and stops about 16 m short of where uav1 lands.
    let to = builtin("TO").unwrap();
    let (u1s, u1e) = start_end(&to, 0);
    let (u2s, u2e) = start_end(&to, 1);
    assert!((dist2(u1s, u2s) - 179.0).abs() < 1.5, "{}", dist2(u1s, u2s));
    assert!((dist2(u1e, u2e) - 16.0).abs() < 1.5, "{}", dist2(u1e, u2e));
}

#[test]
fn three_d_test_is_the_thesis_set_up() {
    // One D-FFP drone at 30 m; three non-avoiding drones on its track, first and last climbing
    // by 40 m, the middle one descending by 40 m.
    let s = builtin("3D").unwrap();
    assert_eq!(s.drones.len(), 4);
    assert!(s.drones[0].avoids && s.drones[0].route.iter().all(|p| p[2] == 30.0));
    let climbs: Vec<f64> = s.drones[1..]
        .iter()
        .map(|d| {
            assert!(!d.avoids);
            assert_eq!(d.route[0][0], 0.0, "on the track");
            d.route[1][2] - d.route[0][2]
        })
        .collect();
    assert_eq!(climbs, [40.0, -40.0, 40.0]);
}
