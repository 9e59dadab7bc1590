//! With the `embed-fmu` feature `ahc` carries the FMU's shared library, so `ahc export-fmu` works
//! with the binary alone (after `cargo install --features embed-fmu`, which copies only the
//! executable). Cargo has no stable way to
//! hand a dependency's `cdylib` to a build script, so this builds `ahc-fmu`'s one with a cargo of
//! its own, in its own target directory under `OUT_DIR`, and the binary embeds it
//! (`cfg(ahc_fmu_embedded)`, `include_bytes!`). Builds without the feature (`cargo run --release`,
//! `cargo test`, `cargo clippy`) skip it and find `libahc_fmu.so` beside the executable, where
//! cargo builds it with the binary; `AHC_EMBED_FMU=1` or `=0` forces the choice. docs/development.md §4 says why.

use std::env;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn main() {
    println!("cargo::rustc-check-cfg=cfg(ahc_fmu_embedded)");
    println!("cargo::rerun-if-env-changed=AHC_EMBED_FMU");
    let manifest_dir = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let root = manifest_dir.join("../..");
    // The library's inputs: the sources of ahc-fmu and ahc, the data ahc embeds, the lock.
    for input in [
        "crates/ahc-fmu",
        "crates/ahc/src",
        "crates/ahc/Cargo.toml",
        "data",
        "Cargo.toml",
        "Cargo.lock",
    ] {
        println!("cargo::rerun-if-changed={}", root.join(input).display());
    }
    let embed = match env::var("AHC_EMBED_FMU").as_deref() {
        Ok("0") => false,
        Ok("1") => true,
        _ => env::var_os("CARGO_FEATURE_EMBED_FMU").is_some(),
    };
    if !embed {
        return;
    }
    let out_dir = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets it"));
    let target_dir = out_dir.join("fmu-target");
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = env::var("TARGET").expect("cargo sets it");
    let host = env::var("HOST").expect("cargo sets it");
    let mut build = Command::new(cargo);
    build
        .args([
            "build",
            "--release",
            "--lib",
            "-p",
            "ahc-fmu",
            "--manifest-path",
        ])
        .arg(root.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&target_dir)
        .stdout(Stdio::null());
    let mut built = target_dir.clone();
    if target != host {
        build.args(["--target", &target]);
        built.push(&target);
    }
    let built = built.join("release").join("libahc_fmu.so");
    let status = build
        .status()
        .unwrap_or_else(|e| panic!("cannot run cargo to build the FMU's library: {e}"));
    assert!(
        status.success(),
        "building the FMU's library (cargo build --release -p ahc-fmu) failed: {status}; \
         AHC_EMBED_FMU=0 builds ahc without it"
    );
    copy_if_changed(&built, &out_dir.join("libahc_fmu.so"));
    println!("cargo::rustc-cfg=ahc_fmu_embedded");
}

/// Copy `from` to `to` unless `to` holds the same bytes already, so an unchanged library does
/// not make cargo recompile the binary that embeds it.
fn copy_if_changed(from: &Path, to: &Path) {
    let bytes = std::fs::read(from)
        .unwrap_or_else(|e| panic!("the FMU's library {} is missing: {e}", from.display()));
    if std::fs::read(to).ok().as_deref() != Some(bytes.as_slice()) {
        std::fs::write(to, &bytes).unwrap_or_else(|e| panic!("cannot write {}: {e}", to.display()));
    }
}
