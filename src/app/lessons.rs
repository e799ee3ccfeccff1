//! Lessons: named links that set the app up to show one effect, each with a short paragraph
//! for a teacher saying what to watch and why. The top bar's "Lessons" menu opens them.

/// One lesson: a link and what it shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lesson {
    /// Its name in the menu.
    pub title: &'static str,
    /// What to watch and why, in plain words (a few sentences).
    pub text: &'static str,
    /// The state it opens, as a URL fragment without `#` (see [`super::fragment`]).
    pub link: &'static str,
}

/// Every lesson, in the order of the menu.
pub const LESSONS: [Lesson; 9] = [
    Lesson {
        title: "Pitch and bounce against the road's wavelength",
        text: "The speed chart sweeps the truck's speed and plots the beam's RMS motion. The \
               truck body pitches at about 1.6 Hz and bounces at about 2.2 Hz; at speed v a road \
               wavelength of v/f drives each, so the peaks move as the speed changes which \
               wavelengths the wheels meet. The rear wheel meets each bump a wheelbase after the \
               front one, so at some speeds the two wheels push in step (bounce) and at others \
               against each other (pitch).",
        link: "tab=speed",
    },
    Lesson {
        title: "RMS doubles with each ISO road grade",
        text: "This is a grade C road. Note the RMS values in the readouts, then step the road \
               grade down to B and up to D. Each ISO 8608 class has four times the roughness \
               spectrum of the one before, so twice the height amplitude, and the response is \
               proportional to the road amplitude: every RMS halves or doubles exactly.",
        link: "grade=C&tab=psd",
    },
    Lesson {
        title: "Point or patch contact: the footprint barely matters",
        text: "The tyres touch the road at a point here; switch the contact to patch and watch \
               the RMS readouts change by only a few per cent. A footprint 0.16 m long averages \
               out wavelengths near its length, which at 10 m/s are felt at about 60 Hz, far \
               above the body's 1.5–2 Hz and the wheels' 10–15 Hz. The road that moves this truck \
               has wavelengths of metres, which the footprint does not filter.",
        link: "contact=point&tab=psd",
    },
    Lesson {
        title: "Soft braces: the beam bounces on its braces",
        text: "The braces are a hundred times softer than the paper's (1e6 N/m). The mode shapes \
               now show the whole beam bouncing (about 3.4 Hz) and rocking (about 5.9 Hz) on its \
               braces, not far above the truck body's own 1.5–2 Hz, instead of bending. Soft braces isolate the beam from the \
               road's fast shaking but let it swing more slowly and further.",
        link: "k=1e6&tab=modes",
    },
    Lesson {
        title: "A bump's transient",
        text: "A 5 cm bump, half a metre long, lies 60 m down a nearly smooth road (grade A \
               with only its wavelengths under 2 m, a fraction of a millimetre high). Watch the \
               time plot as the front and then the rear wheel hit it: a sharp kick, then the \
               body's pitch and bounce ringing down over a few seconds as the dampers take the \
               energy out. Use slow motion to follow the beam bending on its braces.",
        link: "grade=A&road.band_min=0.5&road.obstacle.height=0.05&road.obstacle.length=0.5&\
               road.obstacle.position=60&tab=time",
    },
    Lesson {
        title: "Brace slack on a rough road",
        text: "Grade D at 20 m/s on softer braces with point contact. Watch for a brace drawn in \
               red: the linear model says it pulls on the beam, but a real brace can only push, \
               so the beam lifts off it. The trip readout counts these slack events per hour; a \
               count above zero means the load needs a tie-down, not only braces.",
        link: "speed=20&grade=D&k=3e7&contact=point",
    },
    Lesson {
        title: "The beam lifts off and lands",
        text: "The same rough road, with tyres and braces that push but never pull. Now the beam \
               really leaves its braces and the wheels leave the road: watch the gaps open, and \
               the Separations readout count each lift-off and the impact of each landing. The \
               landings shake the beam far harder than the linear model's smooth motion.",
        link: "speed=20&grade=D&k=3e7&contact=point&run.nonlinear=true",
    },
    Lesson {
        title: "Braces where the beam bends least",
        text: "The braces are moved to about 0.78 and 0.22 of the beam's length (6.75 m and \
               1.9 m of 8.66 m). Seen riding with the truck, the beam now hardly bends: the \
               bending relative to the truck bed and the bending moments drop several times \
               against the paper's brace positions, and the two braces carry the weight about \
               equally. The bending is drawn at the paper's scale (×200) so the two compare.",
        link: "braces.front.beam_position=6.75&braces.rear.beam_position=1.9&view=truck&bend=200",
    },
    Lesson {
        title: "A girder on a tractor and a dolly",
        text: "A 30 m precast girder rests on a bolster over the tractor's fifth wheel and on a \
               dolly 24 m behind it: the girder is the only link between the two. Its weight makes \
               it sag between its supports (the readouts give 4.5 MPa of tension at the bottom of \
               mid-span), where the paper's beam on a deck hogs over a brace. The road moves the \
               two supports separately, the dolly meeting each bump 2.4 s after the tractor, so \
               the girder rocks as a bar on them far more than it bends: its dynamic stress is \
               some 7 % of the static one, against 30 % for the paper's beam.",
        link: "vehicle=tractor-dolly",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lesson_link_parses_and_differs_from_the_defaults() {
        let defaults = super::super::state::State::default();
        for lesson in LESSONS {
            let state = match super::super::fragment::from_fragment(lesson.link) {
                Ok(s) => s,
                Err(e) => panic!("{}: {e}", lesson.title),
            };
            assert_ne!(state, defaults, "{} changes nothing", lesson.title);
            let sentences = lesson.text.matches(". ").count() + 1;
            assert!((2..=4).contains(&sentences), "{}", lesson.title);
        }
    }
}
