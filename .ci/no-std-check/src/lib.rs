//! Compiles only if `cableride_shaping` (no default features) and its dependencies are `no_std`.
#![no_std]

use cableride_shaping::{Mode, Shaper};

/// The ZV shaper's duration for a 1 Hz undamped mode, s (0.5 s): forces the crate to be linked.
#[must_use]
pub fn zv_duration_s() -> Option<f64> {
    let mode = Mode::new(1.0, 0.0).ok()?;
    Some(Shaper::zv(mode).duration())
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
