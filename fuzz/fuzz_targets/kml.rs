//! KML files (any bytes, read as the command line reads them): never a panic, an error is one
//! line starting with the file name, and a scenario that imports is valid and writes back.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match dffp::scenario::from_file("fuzz.kml", text) {
        Err(e) => {
            let m = e.message();
            assert!(m.starts_with("fuzz.kml: ") && !m.contains('\n'), "{m}");
        }
        Ok(s) => {
            s.validate().expect("an imported scenario is valid");
            common::writes_back(&s);
        }
    }
});
