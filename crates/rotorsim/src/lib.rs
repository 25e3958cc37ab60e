//! rotorsim library.
