//! Every legacy SPHysics 2D byte lives here: the deck grammar, gfortran's edit descriptors and
//! list-directed output, and the readers and writers of INDAT, IPART, PART, DT, ENERGY, RESTART
//! and the generator's side files.

pub mod atomic;
pub mod deck;
pub mod error;
pub mod fortran;
pub mod indat;
pub mod listread;
pub mod part;
pub mod runfiles;
pub mod sidefiles;

pub use error::{FormatError, Result};
pub use fortran::{FortranReal, Item};

/// Reads a text file whole, as `std::fs::read_to_string` does. A file that is not UTF-8 text (a
/// binary file, a particle file of another program) gives an `InvalidData` error that says
/// where the text stops and what it found there: `line 2: expected text (UTF-8), found byte
/// 0x8f (a binary file?)`, which the caller puts behind the file's name.
pub fn read_text(path: &std::path::Path) -> std::io::Result<String> {
    let bytes = std::fs::read(path)?;
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "line {line}: expected text (UTF-8), found byte {:#04x} (a binary file?)",
                bytes[at]
            ),
        )
    })
}
