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
    let bytes = read_bytes(path)?;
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

/// The most bytes read from a pipe or a device, whose size is not known before reading
/// (`/dev/zero` never ends): 256 MiB, far more than any deck, plan or table.
pub const MAX_STREAM_BYTES: u64 = 256 << 20;

/// Reads a file whole, as `std::fs::read` does; a pipe or a device only up to
/// [`MAX_STREAM_BYTES`] ([`read_stream`]).
pub fn read_bytes(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() && !m.is_dir() => read_stream(std::fs::File::open(path)?),
        _ => std::fs::read(path),
    }
}

/// Reads `r` to its end, but more than [`MAX_STREAM_BYTES`] is an `InvalidData` error rather
/// than a buffer that grows until the memory runs out.
pub fn read_stream(r: impl std::io::Read) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let mut bytes = Vec::new();
    r.take(MAX_STREAM_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_STREAM_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "expected at most {} MiB from a pipe or a device, found more (an endless stream?)",
                MAX_STREAM_BYTES >> 20
            ),
        ));
    }
    Ok(bytes)
}
