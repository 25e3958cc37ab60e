//! The embedded font: DejaVu Sans (license in assets/DejaVuSans-LICENSE.txt), registered once
//! as plotters' "sans-serif", so that rendering needs nothing from the system.

use std::sync::Once;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// Registers the embedded font (idempotent).
pub(crate) fn ensure_registered() {
    REGISTER.call_once(|| {
        // The bytes are a valid TrueType font shipped with the crate; a failure here would be
        // caught by the rendering test, and text would then simply not be drawn.
        let _ =
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, FONT);
    });
}
