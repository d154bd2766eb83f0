//! Fuzz target: see `ridelab_cli::fuzz_checks::merge_manifest` for what it checks.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| ridelab_cli::fuzz_checks::merge_manifest(data));
