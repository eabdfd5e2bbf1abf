//! `demcontact report`: tables and SVG plots in one folder.

pub mod plot;
