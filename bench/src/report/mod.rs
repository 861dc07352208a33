//! `agaa-bench report`: speed against error for every mode, its tables and plots.

pub mod plot;
