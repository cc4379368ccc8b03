//! Puts `memory.x` where cortex-m-rt's `link.x` finds it, and links the `vectors` binary
//! with `link.x` on bare-metal ARM (the `size` binary links without a runtime).

use std::{env, fs, path::PathBuf};

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::copy("memory.x", out.join("memory.x")).expect("memory.x is next to build.rs");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    let target = env::var("TARGET").unwrap_or_default();
    if target.starts_with("thumb") {
        println!("cargo:rustc-link-arg-bin=vectors=-Tlink.x");
    }
}
