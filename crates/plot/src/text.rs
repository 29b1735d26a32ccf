//! Text that must fit the room it has: measuring, word wrap, and the rule that a title or a
//! panel's notes shrink and are then cut rather than make rendering fail (the crate page,
//! "Text that does not fit", states the rule; [`TextFit`] reports what it did).

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use plotters::style::TextStyle;

use crate::error::{PlotError, TextFit};
use crate::render::drawing_error;

/// Largest share of a panel cell's height that the panel title and notes may take together
/// (less when the plot would otherwise be lower than [`MIN_PLOT_PX`](crate::MIN_PLOT_PX)). The
/// title takes at most half of it; the notes take the rest.
pub const MAX_HEADER_FRACTION: f64 = 0.45;
/// Largest share of the figure height that the figure title may take (less when the grid cells
/// below it would otherwise be lower than [`MIN_CELL_PX`](crate::MIN_CELL_PX)).
pub const MAX_TITLE_FRACTION: f64 = 0.2;
/// Smallest size, in percent of the normal font size, that a title or the notes shrink to before
/// lines are cut. Sizes are tried from 100 % down in steps of [`TEXT_PERCENT_STEP`].
pub const MIN_TEXT_PERCENT: u32 = 65;
/// Step between the font sizes tried when text does not fit, in percent of the normal size.
pub const TEXT_PERCENT_STEP: u32 = 5;

/// The font sizes tried, in percent: 100, 95, …, down to [`MIN_TEXT_PERCENT`] (always last).
fn text_percents() -> impl Iterator<Item = u32> {
    (MIN_TEXT_PERCENT + 1..=100)
        .rev()
        .step_by(TEXT_PERCENT_STEP as usize)
        .chain(std::iter::once(MIN_TEXT_PERCENT))
}

/// The factor for a size in percent (exactly 1 at 100 %, so text that fits is drawn unchanged).
pub(crate) fn factor(percent: u32) -> f64 {
    f64::from(percent) / 100.0
}

pub(crate) fn text_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
) -> Result<(f64, f64), PlotError> {
    if text.is_empty() {
        return Ok((0.0, 0.0));
    }
    let (w, h) = area
        .estimate_text_size(text, style)
        .map_err(drawing_error)?;
    Ok((f64::from(w), f64::from(h)))
}

/// Greedy word wrap of `text` to `max_w` pixels. A word wider than `max_w` on its own is broken
/// between characters, so that no line is wider than `max_w` (unless one character is).
pub(crate) fn wrap<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
    max_w: f64,
) -> Result<Vec<String>, PlotError> {
    let width = |s: &str| text_size(area, s, style).map(|(w, _)| w);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if line.is_empty() {
            line = word.to_string();
        } else {
            let candidate = format!("{line} {word}");
            if width(&candidate)? > max_w {
                lines.push(std::mem::replace(&mut line, word.to_string()));
            } else {
                line = candidate;
                continue;
            }
        }
        // `line` is now the word alone: break it if it is too wide by itself.
        if width(&line)? > max_w {
            let mut piece = String::new();
            for ch in word.chars() {
                let mut candidate = piece.clone();
                candidate.push(ch);
                if !piece.is_empty() && width(&candidate)? > max_w {
                    lines.push(std::mem::replace(&mut piece, ch.to_string()));
                } else {
                    piece = candidate;
                }
            }
            line = piece;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    Ok(lines)
}

/// One line of a text block and its measured height in pixels.
#[derive(Debug, Clone)]
pub(crate) struct Line {
    pub(crate) text: String,
    pub(crate) h: f64,
}

/// A block of lines at one font size, as it will be drawn.
#[derive(Clone)]
pub(crate) struct Block {
    /// The font, at the size chosen.
    pub(crate) style: TextStyle<'static>,
    /// Where the first line starts.
    pub(crate) start: f64,
    /// Spacing, in pixels, added below each line but the last.
    pub(crate) gap: f64,
    /// Spacing below the last line.
    pub(crate) tail: f64,
    pub(crate) lines: Vec<Line>,
    pub(crate) fit: TextFit,
}

impl Block {
    /// Each line's top, and where the block ends (see [`stack`]).
    pub(crate) fn stack(&self) -> (Vec<f64>, f64) {
        stack(self.start, &self.lines, self.gap, self.tail)
    }
}

/// How lines are stacked: each line's top, then the position after the block. Line `k + 1`
/// starts `h_k + gap` below line `k`; the block ends `h_last + tail` below its last line (and at
/// `y` when it has no line). The fitting and the drawing both stack with this one function, so
/// what was measured is what is drawn.
pub(crate) fn stack(mut y: f64, lines: &[Line], gap: f64, tail: f64) -> (Vec<f64>, f64) {
    let mut tops = Vec::with_capacity(lines.len());
    for (i, line) in lines.iter().enumerate() {
        tops.push(y);
        y += line.h + if i + 1 == lines.len() { tail } else { gap };
    }
    (tops, y)
}

/// What a text block needs from its caller: the base font, how wide a line may be, how lines
/// are spaced at the normal size, and whether a block ending at a position fits.
pub(crate) struct Room<'a> {
    /// The font at the normal size (its size is scaled; colour and family are kept).
    pub(crate) style: &'a dyn Fn(f64) -> TextStyle<'static>,
    /// The normal font size in pixels.
    pub(crate) size: f64,
    /// Widest line, in pixels, when text is wrapped.
    pub(crate) max_w: f64,
    /// Widest title, in pixels, that is drawn on one line as given, unwrapped (≥ `max_w`: the
    /// full width, so that a title that already fits across its figure or cell is left as is).
    pub(crate) max_w_as_given: f64,
    /// Where the first line starts.
    pub(crate) start: f64,
    /// The line gap at the normal size (scaled with the font).
    pub(crate) gap: f64,
    /// Space after the last line (not scaled).
    pub(crate) tail: f64,
    /// Whether a block ending at this position fits.
    pub(crate) fits: &'a dyn Fn(f64) -> bool,
}

impl Room<'_> {
    fn lines<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        texts: impl IntoIterator<Item = String>,
        percent: u32,
    ) -> Result<Vec<Line>, PlotError> {
        let style = (self.style)(self.size * factor(percent));
        texts
            .into_iter()
            .map(|text| {
                let (_, h) = text_size(area, &text, &style)?;
                Ok(Line { text, h })
            })
            .collect()
    }

    fn ends_within(&self, lines: &[Line], percent: u32) -> bool {
        let (_, end) = stack(self.start, lines, self.gap * factor(percent), self.tail);
        (self.fits)(end)
    }

    fn block(&self, lines: Vec<Line>, percent: u32, omitted: usize) -> Block {
        Block {
            style: (self.style)(self.size * factor(percent)),
            start: self.start,
            gap: self.gap * factor(percent),
            tail: self.tail,
            fit: TextFit {
                size_percent: percent,
                lines_drawn: lines.len(),
                omitted,
            },
            lines,
        }
    }
}

/// Fits a title: wrapped to `room.max_w` at the largest tried size whose block fits; at
/// [`MIN_TEXT_PERCENT`], the first lines that fit, the last of them ending in "…" (none when
/// not even one line fits). [`TextFit::omitted`] counts the wrapped lines cut.
pub(crate) fn fit_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    room: &Room,
) -> Result<Block, PlotError> {
    if title.trim().is_empty() {
        return Ok(room.block(Vec::new(), 100, 0));
    }
    let mut wrapped = Vec::new();
    for percent in text_percents() {
        let style = (room.style)(room.size * factor(percent));
        // A title that fits on one line is drawn as given (spacing and all); others are wrapped.
        let one_line =
            !title.contains('\n') && text_size(area, title, &style)?.0 <= room.max_w_as_given;
        wrapped = if one_line {
            vec![title.to_string()]
        } else {
            wrap(area, title, &style, room.max_w)?
        };
        let lines = room.lines(area, wrapped.clone(), percent)?;
        if room.ends_within(&lines, percent) {
            return Ok(room.block(lines, percent, 0));
        }
    }
    let style = (room.style)(room.size * factor(MIN_TEXT_PERCENT));
    for keep in (1..wrapped.len()).rev() {
        let mut texts = wrapped[..keep].to_vec();
        if let Some(last) = texts.last_mut() {
            *last = ellipsize(area, last, &style, room.max_w)?;
        }
        let lines = room.lines(area, texts, MIN_TEXT_PERCENT)?;
        if room.ends_within(&lines, MIN_TEXT_PERCENT) {
            return Ok(room.block(lines, MIN_TEXT_PERCENT, wrapped.len() - keep));
        }
    }
    Ok(room.block(Vec::new(), MIN_TEXT_PERCENT, wrapped.len()))
}

/// `line` followed by " …", dropping its last words (or characters) until it fits `max_w`.
fn ellipsize<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    line: &str,
    style: &TextStyle,
    max_w: f64,
) -> Result<String, PlotError> {
    let mut kept = line.to_string();
    loop {
        let candidate = if kept.is_empty() {
            "…".to_string()
        } else {
            format!("{kept} …")
        };
        if kept.is_empty() || text_size(area, &candidate, style)?.0 <= max_w {
            return Ok(candidate);
        }
        match kept.rfind(' ') {
            Some(at) => kept.truncate(at),
            None => {
                kept.pop();
            }
        }
    }
}

/// The line that stands for the notes left out.
pub(crate) fn more_notes_line(omitted: usize) -> String {
    if omitted == 1 {
        "… 1 more note (see the data)".to_string()
    } else {
        format!("… {omitted} more notes (see the data)")
    }
}

/// Fits a panel's notes: each wrapped to `room.max_w`, at the largest tried size at which all of
/// them fit; at [`MIN_TEXT_PERCENT`], the first whole notes that fit together with one closing
/// line "… N more notes (see the data)" standing for the rest (only that line when no note
/// fits with it, nothing when not even it fits). [`TextFit::omitted`] counts the notes left out.
pub(crate) fn fit_notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    notes: &[String],
    room: &Room,
) -> Result<Block, PlotError> {
    if notes.is_empty() {
        return Ok(room.block(Vec::new(), 100, 0));
    }
    let mut per_note: Vec<Vec<Line>> = Vec::new();
    for percent in text_percents() {
        let style = (room.style)(room.size * factor(percent));
        per_note.clear();
        for note in notes {
            let wrapped = wrap(area, note, &style, room.max_w)?;
            per_note.push(room.lines(area, wrapped, percent)?);
        }
        let lines: Vec<Line> = per_note.iter().flatten().cloned().collect();
        if room.ends_within(&lines, percent) {
            return Ok(room.block(lines, percent, 0));
        }
    }
    // At the smallest size: keep notes in order while they fit with the closing line below them.
    let percent = MIN_TEXT_PERCENT;
    let closing = |omitted: usize| room.lines(area, [more_notes_line(omitted)], percent);
    let mut kept: Vec<Line> = Vec::new();
    let mut kept_notes = 0;
    for (i, lines) in per_note.iter().enumerate() {
        let mut candidate = kept.clone();
        candidate.extend(lines.iter().cloned());
        let rest = notes.len() - (i + 1);
        if rest > 0 {
            candidate.extend(closing(rest)?);
        }
        if !room.ends_within(&candidate, percent) {
            break;
        }
        kept.extend(lines.iter().cloned());
        kept_notes = i + 1;
    }
    let omitted = notes.len() - kept_notes;
    // The loop above only stops early when not all notes fit, so `omitted > 0` here.
    let mut lines = kept;
    lines.extend(closing(omitted)?);
    if room.ends_within(&lines, percent) {
        Ok(room.block(lines, percent, omitted))
    } else {
        Ok(room.block(Vec::new(), percent, notes.len()))
    }
}
