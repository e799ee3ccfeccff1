//! The unilateral contacts of a structure and the one order they are numbered in: the tyres
//! (axle order), then the braces (front first), then the straps (the scenario's order).
//!
//! Everything that keeps a value per contact (the unilateral solver's laws and events, a
//! functional's contact terms, the integrator's forces, the app's gaps and flashes) indexes it
//! through [`ContactLayout`], so the order is written here once.

use std::fmt;
use std::ops::Range;

/// One contact of the structure, by what it is and its index among its kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Contact {
    /// The tyre of axle `i` on the road (0 is the front axle).
    Tyre(usize),
    /// Brace `i` under the beam (0 front, 1 rear).
    Brace(usize),
    /// Tie-down strap `i` over the beam.
    Strap(usize),
}

/// Where the `i`-th of `count` tyres or braces (front first) sits, for people: `front`,
/// `rear`, or `axle 2` between them.
pub fn place_name(i: usize, count: usize) -> String {
    if i == 0 {
        "front".to_owned()
    } else if i + 1 == count {
        "rear".to_owned()
    } else {
        format!("axle {}", i + 1)
    }
}

impl Contact {
    /// Its name for people, numbered from 1: `tyre 1`, `brace 2`, `strap 1`.
    pub fn name(self) -> String {
        self.to_string()
    }
}

impl fmt::Display for Contact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Tyre(i) => write!(f, "tyre {}", i + 1),
            Self::Brace(i) => write!(f, "brace {}", i + 1),
            Self::Strap(i) => write!(f, "strap {}", i + 1),
        }
    }
}

/// How many contacts of each kind a structure has, and where each sits in the one list of them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ContactLayout {
    /// Number of tyres (one per axle).
    pub tyres: usize,
    /// Number of braces.
    pub braces: usize,
    /// Number of straps.
    pub straps: usize,
}

impl ContactLayout {
    /// The layout of `tyres` tyres, `braces` braces and `straps` straps.
    pub fn new(tyres: usize, braces: usize, straps: usize) -> Self {
        Self {
            tyres,
            braces,
            straps,
        }
    }

    /// Number of contacts in all.
    pub fn len(&self) -> usize {
        self.tyres + self.braces + self.straps
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Where `contact` sits in the list of every contact.
    #[inline]
    pub fn index(&self, contact: Contact) -> usize {
        match contact {
            Contact::Tyre(i) => {
                debug_assert!(i < self.tyres, "tyre {i} of {}", self.tyres);
                i
            }
            Contact::Brace(i) => {
                debug_assert!(i < self.braces, "brace {i} of {}", self.braces);
                self.tyres + i
            }
            Contact::Strap(i) => {
                debug_assert!(i < self.straps, "strap {i} of {}", self.straps);
                self.tyres + self.braces + i
            }
        }
    }

    /// The contact at `index` in the list of every contact; `None` past its end.
    pub fn contact(&self, index: usize) -> Option<Contact> {
        if index < self.tyres {
            Some(Contact::Tyre(index))
        } else if index < self.tyres + self.braces {
            Some(Contact::Brace(index - self.tyres))
        } else if index < self.len() {
            Some(Contact::Strap(index - self.tyres - self.braces))
        } else {
            None
        }
    }

    /// Every contact, in the list's order.
    pub fn iter(&self) -> impl Iterator<Item = Contact> + '_ {
        (0..self.len()).filter_map(|i| self.contact(i))
    }

    /// The list's indices of the tyres.
    pub fn tyre_range(&self) -> Range<usize> {
        0..self.tyres
    }

    /// The list's indices of the braces.
    pub fn brace_range(&self) -> Range<usize> {
        self.tyres..self.tyres + self.braces
    }

    /// The list's indices of the straps.
    pub fn strap_range(&self) -> Range<usize> {
        self.tyres + self.braces..self.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_index_names_one_contact_and_back() {
        let layout = ContactLayout::new(3, 2, 2);
        let all: Vec<Contact> = layout.iter().collect();
        assert_eq!(all.len(), 7);
        for (i, c) in all.iter().enumerate() {
            assert_eq!(layout.index(*c), i);
            assert_eq!(layout.contact(i), Some(*c));
        }
        assert_eq!(all[2], Contact::Tyre(2));
        assert_eq!(all[3], Contact::Brace(0));
        assert_eq!(all[6], Contact::Strap(1));
        assert_eq!(layout.contact(7), None);
        assert_eq!(layout.brace_range(), 3..5);
        assert_eq!(layout.strap_range(), 5..7);
        assert_eq!(Contact::Brace(1).name(), "brace 2");
    }
}
