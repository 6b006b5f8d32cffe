//! A validated conductor-and-load case: a preset with overrides, resolved and checked.
