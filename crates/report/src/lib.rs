//! The HTML page of a verify document: one self-contained file (inline CSS and SVG, no
//! script, no network) showing the frame to scale with its spins and numbering, survival
//! by number of failures, which single failures are fatal and why, the failure lattice
//! with every pattern's least thrust-to-weight on hover, which failures still hover
//! with yaw given up, what PX4's failure policies recover, and links to the JSON it
//! was drawn from.
//!
//! The page is a list of [`SECTIONS`], each rendered from the [`Page`] by its own
//! function; a new part of the verify document gets its own section. The output is
//! deterministic (fixed digits, the document's order) and every document text is
//! escaped. This crate only renders: it reads and writes no files and prints nothing.

mod frame;
mod html;
mod lattice;
mod policies;
mod single;
mod summary;
mod survival;
mod verdict;
mod view;
mod yaw;

pub use html::esc;
pub use verdict::{Class, why_not};
pub use view::{
    AirframeView, ExactView, ExpectationsView, FailuresView, Frame, Page, PatternView,
    PolicyCaseView, PolicyVerdictView, PolicyView, RotorMark, Spin, SurvivalRowView, SurvivalView,
    ThrustRangeView, VerifyView, YawFreeView, YawPatternView, YawView,
};

/// One part of the page: its anchor, its heading and its body.
pub struct Section {
    pub id: &'static str,
    pub title: &'static str,
    pub body: fn(&Page) -> String,
}

/// The page's sections, in order.
pub const SECTIONS: &[Section] = &[
    Section {
        id: "summary",
        title: "Summary",
        body: summary::body,
    },
    Section {
        id: "frame",
        title: "The frame, top view",
        body: frame::body,
    },
    Section {
        id: "survival",
        title: "Survival by number of failures",
        body: survival::body,
    },
    Section {
        id: "single",
        title: "Single failures",
        body: single::body,
    },
    Section {
        id: "yaw",
        title: "Yaw given up",
        body: yaw::body,
    },
    Section {
        id: "policies",
        title: "Flight-stack failure policies",
        body: policies::body,
    },
    Section {
        id: "lattice",
        title: "The failure lattice",
        body: lattice::body,
    },
    Section {
        id: "files",
        title: "Data",
        body: summary::files,
    },
];

const STYLE: &str = include_str!("style.css");

/// The whole page.
pub fn render(page: &Page) -> String {
    let name = esc(&page.doc.airframe.name);
    let mut s = String::new();
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    s.push_str(&format!("<title>rotorproof: {name}</title>\n"));
    s.push_str(&format!("<style>\n{STYLE}</style>\n</head>\n<body>\n"));
    s.push_str(&format!(
        "<header>\n<h1>{name}</h1>\n<p class=\"sub\">rotorproof report, {} rotors, spins {} from rotor 1 · <a href=\"{}\">verify JSON</a></p>\n</header>\n",
        page.doc.airframe.rotors,
        esc(&page.doc.airframe.arrangement),
        esc(page.json_href)
    ));
    s.push_str("<nav>\n");
    for sec in SECTIONS {
        s.push_str(&format!("<a href=\"#{}\">{}</a>\n", sec.id, sec.title));
    }
    s.push_str("</nav>\n<main>\n");
    for sec in SECTIONS {
        s.push_str(&format!(
            "<section id=\"{}\">\n<h2>{}</h2>\n{}</section>\n",
            sec.id,
            sec.title,
            (sec.body)(page)
        ));
    }
    s.push_str("</main>\n</body>\n</html>\n");
    s
}
