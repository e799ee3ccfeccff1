//! The braces' parameters: two spring-dampers between the beam and the body each names.

use serde::{Deserialize, Serialize};

/// One brace: a spring-damper between a point of the beam and a point of the vehicle body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Brace {
    /// The body it stands on, by name; empty: the first body.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub body: String,
    /// Where the brace holds the beam, measured from the beam's left end (`l1`, `l2`), m.
    pub beam_position: f64,
    /// Brace stiffness `k`, N/m.
    pub stiffness: f64,
    /// Brace damping `c`, N·s/m (paper: 0).
    pub damping: f64,
    /// Distance from its body's centre of mass as a fraction of `L0` (`b1` ahead, `b2` behind;
    /// negative on the other side).
    pub body_ratio: f64,
}

/// The two braces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BraceParams {
    /// Brace 1, the front one (ahead of the body's centre of mass).
    pub front: Brace,
    /// Brace 2, the rear one.
    pub rear: Brace,
    /// Reference length `L0` on the vehicle body, m (brace 1 sits `b1·L0` ahead of the centre of
    /// mass, brace 2 `b2·L0` behind it).
    pub body_length: f64,
}

impl Default for BraceParams {
    fn default() -> Self {
        Self {
            front: Brace {
                body: String::new(),
                beam_position: 7.05,
                stiffness: 1.0e8,
                damping: 0.0,
                body_ratio: 0.519,
            },
            rear: Brace {
                body: String::new(),
                beam_position: 3.577,
                stiffness: 1.0e8,
                damping: 0.0,
                body_ratio: 0.481,
            },
            body_length: 4.0,
        }
    }
}
