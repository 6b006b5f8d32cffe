//! Comparison studies between the moving-load models.
