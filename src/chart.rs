//! What every chart of `sphysics` shares: the plotting crate (plotters) with a font built into
//! the binary, so that PNG and SVG files get their text on a headless machine with no fonts
//! installed (CI, a cluster node).
//!
//! The font is DejaVu Sans (`assets/fonts/`, Bitstream Vera licence, see
//! `assets/fonts/LICENSE-DejaVu.txt`). [`init`] registers it under the family name
//! [`FONT`]; every chart calls it before drawing text.

pub mod ticks;

use plotters::style::{register_font, FontStyle};
use std::sync::Once;

/// The family name the embedded font is registered under; use it in every text style.
pub const FONT: &str = "sans-serif";

static FONT_BYTES: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font (once per process; later calls do nothing).
pub fn init() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType file shipped with the source; a failure here is a
        // build defect, reported once on stderr rather than aborting the chart.
        for style in [FontStyle::Normal, FontStyle::Bold] {
            if register_font(FONT, style, FONT_BYTES).is_err() {
                eprintln!("sphysics: warning: the embedded chart font could not be loaded");
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;

    /// A chart with text renders to an RGB buffer and its text leaves dark pixels: the font
    /// is found without any system font.
    #[test]
    fn text_renders_with_the_embedded_font() {
        init();
        let (w, h) = (200u32, 60u32);
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            root.draw(&Text::new("Pressure (Pa)", (5, 20), (FONT, 20).into_font()))
                .unwrap();
            root.present().unwrap();
        }
        let dark = buf.chunks(3).filter(|p| p[0] < 128).count();
        assert!(dark > 50, "only {dark} dark pixels: the text was not drawn");
    }
}
