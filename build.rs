//! Reads ArduSim's mission files (src/scenario/ardusim/*.kml) at compile time with the core's own
//! KML reader, so that the built-in scenarios need no XML reader at run time (the WebAssembly
//! build carries none). The placemarks are then projected at run time by `kml::from_placemarks`,
//! the same code that imports any KML file.

// A build script that cannot read the fixtures must stop the build, loudly.
#![allow(clippy::expect_used, clippy::panic)]

#[path = "src/scenario/kml_reader.rs"]
#[allow(dead_code)]
mod kml_reader;

use std::fmt::Write as _;

fn main() {
    let dir = std::path::Path::new("src/scenario/ardusim");
    println!("cargo::rerun-if-changed={}", dir.display());
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("src/scenario/ardusim is readable")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "kml"))
        .collect();
    files.sort();
    let mut code = String::from(
        "/// The placemarks of one of ArduSim's files, read at compile time by build.rs.\n\
         pub(crate) fn ardusim_placemarks(file: &str) -> Option<Vec<super::kml::Placemark>> {\n    \
         let p = |name: Option<&str>, coordinates: Option<&str>| super::kml::Placemark {\n        \
         name: name.map(str::to_string),\n        coordinates: coordinates.map(str::to_string),\n    };\n    \
         match file {\n",
    );
    for path in files {
        println!("cargo::rerun-if-changed={}", path.display());
        let text = std::fs::read_to_string(&path).expect("a readable KML file");
        let placemarks = kml_reader::read_placemarks(&text)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let file = path
            .file_name()
            .and_then(|f| f.to_str())
            .expect("a UTF-8 file name");
        let _ = writeln!(code, "        {file:?} => Some(vec![");
        for pm in placemarks {
            let _ = writeln!(
                code,
                "            p({:?}, {:?}),",
                pm.name.as_deref(),
                pm.coordinates.as_deref()
            );
        }
        code.push_str("        ]),\n");
    }
    code.push_str("        _ => None,\n    }\n}\n");
    let out = std::path::Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("ardusim.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
