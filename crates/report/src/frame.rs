//! The frame to scale, seen from above: nose (x_B) up, y_B to the left, so the page's
//! turning sense is the body's (P counter-clockwise). Each rotor is numbered, carries
//! its spin arrow and is filled by the verdict of its single failure. Rotors sharing a
//! hub (coaxial) are drawn side by side across the arm, the upper one first.

use crate::html::{esc, px};
use crate::verdict::{Class, tooltip};
use crate::view::{Page, PatternView, RotorMark, Spin};

const SIZE: f64 = 520.0;
/// Room for the labels around the frame, in px.
const MARGIN: f64 = 56.0;

/// Hubs closer than this (m) are one hub.
const SAME_HUB: f64 = 1e-9;

pub fn body(page: &Page) -> String {
    let rotors = &page.frame.rotors;
    if rotors.is_empty() {
        return "<p>No rotor geometry was given.</p>\n".into();
    }
    let g = Geometry::of(rotors);
    let c = SIZE / 2.0;
    let mut s = format!(
        "<svg class=\"frame\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{SIZE}\" height=\"{SIZE}\" viewBox=\"0 0 {SIZE} {SIZE}\" role=\"img\" aria-label=\"top view of the frame\">\n"
    );
    s.push_str(&nose(c, g.scale * g.extent));
    for r in rotors {
        let (x, y) = g.screen(r.x, r.y);
        s.push_str(&format!(
            "<line class=\"arm\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n",
            px(c),
            px(c),
            px(x),
            px(y)
        ));
    }
    s.push_str(&format!(
        "<circle class=\"body\" cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n",
        px(c),
        px(c),
        px((0.12 * g.extent * g.scale).max(6.0))
    ));
    let singles: Vec<&PatternView> = page.doc.patterns_of(1).collect();
    for (i, r) in rotors.iter().enumerate() {
        let single = singles.iter().find(|p| p.failed == [i + 1]).copied();
        s.push_str(&rotor(page, &g, i, r, single));
    }
    s.push_str(&scale_bar(&g));
    s.push_str("</svg>\n");
    s.push_str(
        "<p class=\"legend\"><span class=\"key ok\"></span>its failure is compensable with the \
         model's motors <span class=\"key needs\"></span>only with stronger motors <span \
         class=\"key never\"></span>at no motor size · arrows: spin seen from above, <b \
         class=\"spinP\">P</b> counter-clockwise, <b class=\"spinN\">N</b> clockwise · hover \
         a rotor for its position and threshold</p>\n",
    );
    s
}

/// Scale and placement of the drawing.
struct Geometry {
    /// Pixels per metre.
    scale: f64,
    /// The frame's half-width in m, discs included.
    extent: f64,
    /// Disc radius in m of a rotor alone on its hub.
    disc: f64,
    /// For each rotor: (its place among the rotors on its hub, how many share it).
    slot: Vec<(usize, usize)>,
}

impl Geometry {
    fn of(rotors: &[RotorMark]) -> Geometry {
        let same = |a: &RotorMark, b: &RotorMark| {
            (a.x - b.x).abs() < SAME_HUB && (a.y - b.y).abs() < SAME_HUB
        };
        let mut nearest = f64::INFINITY;
        for (i, a) in rotors.iter().enumerate() {
            for b in &rotors[i + 1..] {
                if !same(a, b) {
                    nearest = nearest.min((a.x - b.x).hypot(a.y - b.y));
                }
            }
        }
        let reach = rotors.iter().map(|r| r.x.hypot(r.y)).fold(0.0, f64::max);
        let disc = match (nearest.is_finite(), reach > 0.0) {
            (true, true) => (0.45 * nearest).min(0.6 * reach),
            (true, false) => 0.45 * nearest,
            (false, true) => 0.6 * reach,
            (false, false) => 0.1,
        };
        let extent = reach + disc;
        let slot = rotors
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut hub: Vec<(usize, &RotorMark)> = rotors
                    .iter()
                    .enumerate()
                    .filter(|(_, o)| same(r, o))
                    .collect();
                // Upper first; equal heights by number.
                hub.sort_by(|(i, a), (j, b)| b.z.total_cmp(&a.z).then(i.cmp(j)));
                let place = hub.iter().position(|(j, _)| *j == i).unwrap_or(0);
                (place, hub.len())
            })
            .collect();
        Geometry {
            scale: (SIZE / 2.0 - MARGIN) / extent,
            extent,
            disc,
            slot,
        }
    }

    /// Body (x forward, y left) to page pixels (nose up).
    fn screen(&self, x: f64, y: f64) -> (f64, f64) {
        let c = SIZE / 2.0;
        (c - y * self.scale, c - x * self.scale)
    }
}

/// The nose arrow and the body axes' names.
fn nose(c: f64, reach: f64) -> String {
    let tip = c - reach - 30.0;
    format!(
        "<g class=\"nose\"><line x1=\"{c0}\" y1=\"{}\" x2=\"{c0}\" y2=\"{}\"/><path d=\"M {} {} L {c0} {} L {} {} Z\"/><text x=\"{}\" y=\"{}\">nose (x_B)</text></g>\n",
        px(c - reach - 4.0),
        px(tip + 8.0),
        px(c - 7.0),
        px(tip + 12.0),
        px(tip),
        px(c + 7.0),
        px(tip + 12.0),
        px(c + 12.0),
        px(tip + 12.0),
        c0 = px(c),
    )
}

fn rotor(
    page: &Page,
    g: &Geometry,
    i: usize,
    r: &RotorMark,
    single: Option<&PatternView>,
) -> String {
    let (hx, hy) = g.screen(r.x, r.y);
    let (place, share) = g.slot[i];
    let radius = g.disc * g.scale / share as f64;
    // Across the arm (perpendicular to the hub's direction from the centre).
    let (ux, uy) = {
        let (dx, dy) = (hx - SIZE / 2.0, hy - SIZE / 2.0);
        let d = dx.hypot(dy);
        if d > 1e-9 {
            (dx / d, dy / d)
        } else {
            (0.0, -1.0)
        }
    };
    let shift = (2.0 * place as f64 - (share as f64 - 1.0)) * radius;
    let (cx, cy) = (hx - uy * shift, hy + ux * shift);
    let class = single.map_or("unknown", |p| Class::of(p).css());
    let mut title = format!(
        "rotor {}, spin {} ({}), at x = {:.4} m, y = {:.4} m, z = {:.4} m{}",
        i + 1,
        r.spin.letter(),
        r.spin.words(),
        r.x,
        r.y,
        r.z,
        if r.tilted { ", tilted axis" } else { "" }
    );
    if share > 1 {
        title.push_str(if place == 0 {
            ", upper of its hub"
        } else {
            ", below another rotor of its hub"
        });
    }
    if let Some(p) = single {
        title.push_str(&format!("; its failure {}", tooltip(page.doc, p)));
    }
    let font = (radius * 0.55).clamp(9.0, 22.0);
    format!(
        "<g class=\"rotor {class}\"><title>{}</title><circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>{}<text class=\"num\" x=\"{}\" y=\"{}\" font-size=\"{}\">{}</text><text class=\"spin spin{}\" x=\"{}\" y=\"{}\" font-size=\"{}\">{}</text></g>\n",
        esc(&title),
        px(cx),
        px(cy),
        px(radius),
        spin_arrow(cx, cy, radius * 0.74, r.spin),
        px(cx),
        px(cy + font * 0.2),
        px(font),
        i + 1,
        r.spin.letter(),
        px(cx),
        px(cy + font * 0.2 + font * 0.85),
        px(font * 0.6),
        r.spin.letter(),
    )
}

/// A 270° arc with an arrowhead in the spin's sense (P counter-clockwise on the page).
fn spin_arrow(cx: f64, cy: f64, rho: f64, spin: Spin) -> String {
    let start = 100f64.to_radians();
    let sweep = 270f64.to_radians();
    let sense = match spin {
        Spin::P => 1.0,
        Spin::N => -1.0,
    };
    let end = start + sense * sweep;
    // Mathematical angles on the page: y grows downwards.
    let at = |a: f64| (cx + rho * a.cos(), cy - rho * a.sin());
    let (x0, y0) = at(start);
    let (x1, y1) = at(end);
    let sweep_flag = if sense > 0.0 { 0 } else { 1 };
    // The direction of travel at the end, and the head's two back corners.
    let (tx, ty) = (-sense * end.sin(), -sense * end.cos());
    let head = (rho * 0.35).max(3.0);
    let (bx, by) = (x1 - tx * head, y1 - ty * head);
    let (nx, ny) = (-ty * head * 0.6, tx * head * 0.6);
    format!(
        "<path class=\"arc arc{l}\" d=\"M {} {} A {} {} 0 1 {sweep_flag} {} {}\"/><path class=\"head head{l}\" d=\"M {} {} L {} {} L {} {} Z\"/>",
        px(x0),
        px(y0),
        px(rho),
        px(rho),
        px(x1),
        px(y1),
        px(x1 + tx * head * 0.4),
        px(y1 + ty * head * 0.4),
        px(bx + nx),
        px(by + ny),
        px(bx - nx),
        px(by - ny),
        l = spin.letter(),
    )
}

/// A bar of a round length (1, 2 or 5 times a power of ten metres) about half the frame's half-width.
fn scale_bar(g: &Geometry) -> String {
    let target = g.extent / 2.0;
    let power = 10f64.powf(target.log10().floor());
    let length = [5.0, 2.0, 1.0]
        .iter()
        .map(|m| m * power)
        .find(|l| *l <= target)
        .unwrap_or(power);
    let w = length * g.scale;
    let (x0, y) = (16.0, SIZE - 18.0);
    let label = if length >= 1.0 {
        format!("{length} m")
    } else {
        format!("{} cm", (length * 100.0 * 1000.0).round() / 1000.0)
    };
    format!(
        "<g class=\"scale\"><path d=\"M {} {} V {} H {} V {}\"/><text x=\"{}\" y=\"{}\">{}</text></g>\n",
        px(x0),
        px(y - 6.0),
        px(y),
        px(x0 + w),
        px(y - 6.0),
        px(x0),
        px(y - 10.0),
        esc(&label)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mark(x: f64, y: f64, z: f64) -> RotorMark {
        RotorMark {
            x,
            y,
            z,
            spin: Spin::P,
            tilted: false,
        }
    }

    #[test]
    fn nose_is_up_and_left_is_y() {
        let g = Geometry::of(&[
            mark(1.0, 0.0, 0.0),
            mark(0.0, 1.0, 0.0),
            mark(-1.0, 0.0, 0.0),
        ]);
        let (x, y) = g.screen(1.0, 0.0);
        assert!((x - SIZE / 2.0).abs() < 1e-9 && y < SIZE / 2.0);
        let (x, _) = g.screen(0.0, 1.0);
        assert!(x < SIZE / 2.0);
    }

    #[test]
    fn coaxial_rotors_share_a_hub_upper_first() {
        let g = Geometry::of(&[
            mark(1.0, 0.0, -0.1),
            mark(1.0, 0.0, 0.1),
            mark(-1.0, 0.0, 0.0),
        ]);
        assert_eq!(g.slot, vec![(1, 2), (0, 2), (0, 1)]);
        // Discs of neighbouring hubs do not overlap: 2 m apart, radius at most 0.9 m.
        assert!(g.disc <= 0.9 + 1e-12);
    }
}
