//! Build script: only the test opt-outs. `SPHYSICS_SKIP_GOLDEN=1` compiles the tests that need the
//! Fortran's reference files (`../shared/golden`, `../shared/sphysics-matlab`) as ignored, and
//! `SPHYSICS_SKIP_OCTAVE=1` the tests that need `octave`, so that `cargo test` reports each of
//! them as `ignored, SPHYSICS_SKIP_...` and counts them. Without these variables a missing
//! folder or a missing `octave` fails those tests. The library and the binary use neither cfg.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    for (var, cfg) in [
        ("SPHYSICS_SKIP_GOLDEN", "skip_golden"),
        ("SPHYSICS_SKIP_OCTAVE", "skip_octave"),
    ] {
        println!("cargo::rustc-check-cfg=cfg({cfg})");
        println!("cargo::rerun-if-env-changed={var}");
        if std::env::var_os(var).is_some_and(|v| v == "1") {
            println!("cargo::rustc-cfg={cfg}");
        }
    }
}
