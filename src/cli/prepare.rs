//! The deck checks `gen` and `case` make before anything is written: the deck's grammar, the
//! shared validation (`sphysics::validate`, warnings on stderr) and the particle estimate
//! against the memory (`sphysics::estimate`).

use legacy_format::deck::Case;

/// Parses and validates a deck; `bytes_per_particle` is what the command will hold per
/// particle, `max_particles` the `--max-particles` override.
pub fn checked_deck(
    name: &str,
    text: &str,
    bytes_per_particle: f64,
    max_particles: Option<u64>,
) -> anyhow::Result<Case> {
    let (case, lines) = legacy_format::deck::parse_deck_lines(name, text)?;
    for w in sphysics::validate::deck(&case, &lines)? {
        eprintln!("sphysics: warning: {w}");
    }
    if let Some(n) = sphysics::estimate::particles(&case) {
        let line = lines
            .line("Spacing dx,dz")
            .map(|l| format!("{name}:{l}: \"Spacing dx,dz\""))
            .unwrap_or_else(|| name.to_string());
        sphysics::estimate::check_fits(&line, n, bytes_per_particle, max_particles)
            .map_err(anyhow::Error::msg)?;
    }
    Ok(case)
}
