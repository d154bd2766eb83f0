//! The fuzz targets' saved corpora (`fuzz/corpus/NAME/`), replayed on the stable toolchain: every
//! input the fuzzer kept for its coverage runs through the same checks as under `cargo fuzz`.

use ridelab_cli::fuzz_checks::TARGETS;
use std::path::Path;

#[test]
fn every_saved_fuzz_input_passes_its_checks() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus");
    for (name, check) in TARGETS {
        let dir = root.join(name);
        let mut n = 0;
        for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.unwrap().path();
            let data = std::fs::read(&path).unwrap();
            let r = std::panic::catch_unwind(|| check(&data));
            assert!(r.is_ok(), "{name}: {} fails its check", path.display());
            n += 1;
        }
        assert!(n > 0, "{name}: an empty corpus");
    }
}
