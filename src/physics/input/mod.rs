//! The input: the ISO 8608 road and its realisations, the tyre contact, and the road input at
//! a speed.

pub(crate) mod contact;
pub(crate) mod excitation;
pub(crate) mod fft;
pub(crate) mod road;
