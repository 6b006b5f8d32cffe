//! One moving-load response API for every model.
