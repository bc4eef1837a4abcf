pub mod reference_dop853;
