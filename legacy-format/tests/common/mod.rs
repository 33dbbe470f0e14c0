//! What the legacy-format tests share: where the golden files are.

use std::path::PathBuf;

/// The golden folder: `SPHYSICS_GOLDEN` (which must then be a folder), else `../shared/golden`
/// beside the project; None (the test is skipped) when neither is there.
pub fn golden() -> Option<PathBuf> {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => {
            let p = PathBuf::from(p);
            assert!(
                p.is_dir(),
                "SPHYSICS_GOLDEN={} is not a folder",
                p.display()
            );
            Some(p)
        }
        None => {
            let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/golden");
            if p.is_dir() {
                Some(p)
            } else {
                eprintln!("golden files not found at {}, skipped", p.display());
                None
            }
        }
    }
}
