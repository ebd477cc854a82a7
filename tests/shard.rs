//! A sweep split into N shards and merged gives exactly the unsharded sweep, for N = 1, 3, 7;
//! a merge of shards that do not belong together is refused with a one-line error.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use std::process::Command;

fn dffp(args: &[&str]) -> (bool, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_dffp"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.success(),
        String::from_utf8(o.stdout).unwrap(),
        String::from_utf8(o.stderr).unwrap(),
    )
}

fn dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dffp-shard-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The JSON text with its wall time (the one figure a merge cannot reproduce) set to 0.
fn without_wall_time(json: &str) -> String {
    let k = json.find("\"wall_time_s\":").unwrap() + "\"wall_time_s\":".len();
    let end = k + json[k..].find(',').unwrap();
    format!("{}0{}", &json[..k], &json[end..])
}

/// 3 x 2 x 2 x 2 = 24 settings: not a multiple of 7, so shards differ in size.
const GRID: &str = r#"{"fr_dist": [50, 60, 70], "alpha": [20, 30], "dir_factor": [4, 6], "dir_ratio": [0.2, 0.3]}"#;

fn shard_files(n: usize, grid: &str, extra: &[&str]) -> Vec<String> {
    (1..=n)
        .map(|k| {
            let shard = format!("{k}/{n}");
            let mut args = vec!["sweep", "--grid", grid, "--shard", &shard, "--json"];
            args.extend_from_slice(extra);
            let (ok, out, err) = dffp(&args);
            assert!(ok, "{err}");
            let f = dir().join(format!("shard-{k}-of-{n}{}.json", extra.join("")));
            std::fs::write(&f, out).unwrap();
            f.to_string_lossy().into_owned()
        })
        .collect()
}

#[test]
fn merged_shards_are_the_unsharded_sweep() {
    let grid = dir().join("grid.json");
    std::fs::write(&grid, GRID).unwrap();
    let grid = grid.to_string_lossy().into_owned();
    let (ok, whole, err) = dffp(&["sweep", "--grid", &grid, "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&whole).unwrap();
    assert_eq!(v["ranked"].as_array().unwrap().len(), 24);
    for n in [1, 3, 7] {
        let mut files = shard_files(n, &grid, &[]);
        // Any order: the merge sorts the shards out.
        files.reverse();
        let mut args = vec!["merge"];
        args.extend(files.iter().map(String::as_str));
        let (ok, merged, err) = dffp(&args);
        assert!(ok, "{n} shards: {err}");
        assert_eq!(
            without_wall_time(&merged),
            without_wall_time(&whole),
            "{n} shards"
        );
    }
}

#[test]
fn shards_that_do_not_belong_together_are_refused() {
    let grid = dir().join("grid2.json");
    std::fs::write(&grid, GRID).unwrap();
    let grid = grid.to_string_lossy().into_owned();
    let three = shard_files(3, &grid, &[]);
    let other_seed = shard_files(3, &grid, &["--seed", "6"]);
    let fails = |files: &[&str], want: &str| {
        let mut args = vec!["merge"];
        args.extend_from_slice(files);
        let (ok, _, err) = dffp(&args);
        assert!(!ok, "{files:?} merged");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.starts_with("error: ") && err.contains(want),
            "{err}\nwant: {want}"
        );
    };
    fails(&[&three[0], &three[1]], "missing shard(s) 3/3");
    fails(
        &[&three[0], &three[1], &three[1], &three[2]],
        "shard 2/3 again",
    );
    fails(&[&three[0], &three[1], &other_seed[2]], "the seed differs");
    let one = shard_files(1, &grid, &[]);
    fails(&[&three[0], &one[0]], "the number of shards differs");
    // A shard that was edited to hold a setting of another.
    let text = std::fs::read_to_string(&three[0]).unwrap();
    let bad = dir().join("bad.json");
    std::fs::write(&bad, text.replacen("\"index\":0,", "\"index\":1,", 1)).unwrap();
    fails(
        &[bad.to_str().unwrap(), &three[1], &three[2]],
        "setting 1 is not in shard 1/3",
    );
    let (ok, _, err) = dffp(&["sweep", "--grid", &grid, "--shard", "0/3"]);
    assert!(!ok && err.contains("--shard: must be K/N"), "{err}");
}
