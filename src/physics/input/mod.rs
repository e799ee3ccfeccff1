//! The input: the ISO 8608 road and its realisations, measured profiles and what describes a
//! road (Welch's PSD, the ISO 8608 fit, the IRI), the tyre contact, and the road input at a
//! speed.

pub(crate) mod contact;
pub(crate) mod excitation;
pub(crate) mod fft;
pub(crate) mod iri;
pub(crate) mod road;
pub(crate) mod roughness_fit;
pub(crate) mod route_road;
pub(crate) mod welch;
