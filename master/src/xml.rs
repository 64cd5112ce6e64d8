//! The XML layer: a small element tree read with quick-xml, with the 1-based line and column
//! of every element, for the FMI and SSP readers.

use std::borrow::Cow;
use std::str::FromStr;

use quick_xml::events::attributes::AttrError;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::error::{Error, Result};

/// An element: its local name (prefix dropped), attributes (raw name, unescaped value),
/// child elements, the text directly inside it (unescaped, the pieces between its children
/// joined; whitespace-only pieces dropped, so indentation costs nothing) and the 1-based
/// line/column of its `<`.
#[derive(Debug, Clone)]
pub struct Element {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// e.g. the `1e-4` of `<BaseStepSize>1e-4</BaseStepSize>` (OSP puts values in text)
    pub text: String,
    pub line: usize,
    pub column: usize,
}

impl Element {
    /// The attribute `key` (exact, unprefixed name).
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The first child with local name `name`.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    /// The children with local name `name`.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> {
        self.children.iter().filter(move |c| c.name == name)
    }
}

/// Error helpers bound to a file name.
pub struct Ctx<'a> {
    pub file: &'a str,
}

impl Ctx<'_> {
    /// An [`Error::Parse`] at `el`.
    pub fn error(&self, el: &Element, message: impl Into<String>) -> Error {
        Error::Parse {
            file: self.file.to_string(),
            line: el.line,
            column: el.column,
            message: message.into(),
        }
    }

    /// The attribute `key`, which must be present; `what` describes `el` in the message.
    pub fn required<'e>(&self, el: &'e Element, key: &str, what: &str) -> Result<&'e str> {
        el.attr(key).ok_or_else(|| {
            self.error(
                el,
                format!("{what} is missing the required attribute \"{key}\""),
            )
        })
    }

    /// The attribute `key` parsed as a `T` (`kind` says what it should be, e.g. "an integer").
    pub fn number<T: FromStr>(
        &self,
        el: &Element,
        key: &str,
        what: &str,
        kind: &str,
    ) -> Result<Option<T>> {
        match el.attr(key) {
            None => Ok(None),
            Some(v) => v
                .trim()
                .parse::<T>()
                .map(Some)
                .map_err(|_| self.error(el, format!("{what}: {key}=\"{v}\" is not {kind}"))),
        }
    }

    pub fn required_number<T: FromStr>(
        &self,
        el: &Element,
        key: &str,
        what: &str,
        kind: &str,
    ) -> Result<T> {
        self.required(el, key, what)?;
        Ok(self.number(el, key, what, kind)?.expect("checked present"))
    }

    /// An xs:double attribute (also INF, -INF, NaN).
    pub fn real(&self, el: &Element, key: &str, what: &str) -> Result<Option<f64>> {
        self.number::<f64>(el, key, what, "a number")
    }

    /// An xs:boolean attribute: true/false/1/0.
    pub fn boolean(&self, el: &Element, key: &str, what: &str) -> Result<Option<bool>> {
        match el.attr(key) {
            None => Ok(None),
            Some(v) => match v.trim() {
                "true" | "1" => Ok(Some(true)),
                "false" | "0" => Ok(Some(false)),
                _ => Err(self.error(
                    el,
                    format!("{what}: {key}=\"{v}\" is not a boolean (true, false, 1 or 0)"),
                )),
            },
        }
    }
}

/// Byte offset -> 1-based (line, column); columns count characters.
///
/// Linear over a document: the reader asks for positions in increasing order, so the column
/// is counted on from the previous answer instead of from the start of the line (a system of
/// thousands of components written on one line would otherwise cost quadratic time).
struct Positions<'a> {
    text: &'a [u8],
    line_starts: Vec<usize>,
    /// the last answer: (byte offset, line, column)
    last: std::cell::Cell<(usize, usize, usize)>,
}

impl<'a> Positions<'a> {
    fn new(text: &'a str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        Positions {
            text: text.as_bytes(),
            line_starts,
            last: std::cell::Cell::new((0, 1, 1)),
        }
    }

    fn characters(&self, from: usize, to: usize) -> usize {
        self.text[from..to]
            .iter()
            .filter(|&&b| b & 0xC0 != 0x80)
            .count()
    }

    fn line_col(&self, pos: usize) -> (usize, usize) {
        let pos = pos.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= pos);
        let start = self.line_starts[line - 1];
        let (last_pos, last_line, last_column) = self.last.get();
        let column = if last_line == line && last_pos <= pos {
            last_column + self.characters(last_pos, pos)
        } else {
            self.characters(start, pos) + 1
        };
        self.last.set((pos, line, column));
        (line, column)
    }
}

fn attr_error_message(err: &AttrError) -> &'static str {
    match err {
        AttrError::ExpectedEq(_) => "an attribute name must be followed by `=` and a quoted value",
        AttrError::ExpectedValue(_) => "an attribute value is missing after `=`",
        AttrError::UnquotedValue(_) => "an attribute value must be enclosed in `\"` or `'`",
        AttrError::ExpectedQuote(_, _) => "an attribute value is not closed by its quote",
        AttrError::Duplicated(_, _) => "duplicate attribute",
    }
}

fn attr_error_pos(err: &AttrError) -> usize {
    match *err {
        AttrError::ExpectedEq(p)
        | AttrError::ExpectedValue(p)
        | AttrError::UnquotedValue(p)
        | AttrError::ExpectedQuote(p, _)
        | AttrError::Duplicated(p, _) => p,
    }
}

/// How deep elements may nest. Real documents nest a dozen levels; the tree is freed
/// recursively, so an unbounded depth (`<a><a><a>...`) would overflow the stack.
pub const MAX_DEPTH: usize = 1000;

/// Parses `text` into its root element. `file` names the source in errors.
pub fn parse(text: &str, file: &str) -> Result<Element> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let positions = Positions::new(text);
    let error_at = |pos: usize, message: String| {
        let (line, column) = positions.line_col(pos);
        Error::Parse {
            file: file.to_string(),
            line,
            column,
            message,
        }
    };

    let element = |e: &BytesStart, start: usize| -> Result<Element> {
        let (line, column) = positions.line_col(start);
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        if name.is_empty() || name.starts_with(|c: char| c.is_whitespace()) {
            return Err(error_at(
                start,
                "a `<` must be followed by an element name".into(),
            ));
        }
        let mut attrs = Vec::new();
        for attr in e.attributes() {
            let attr = attr.map_err(|err| {
                let pos = start + 1 + attr_error_pos(&err);
                error_at(pos, format!("<{name}>: {}", attr_error_message(&err)))
            })?;
            let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
            if key == "xmlns" || key.starts_with("xmlns:") {
                continue;
            }
            let value = attr.unescape_value().map_err(|err| {
                error_at(
                    start,
                    format!("<{name}> attribute {key}: {err} (XML knows &lt; &gt; &amp; &apos; &quot; and &#...;)"),
                )
            })?;
            attrs.push((key, value.into_owned()));
        }
        Ok(Element {
            name,
            attrs,
            children: Vec::new(),
            text: String::new(),
            line,
            column,
        })
    };

    let mut reader = Reader::from_str(text);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let before = reader.buffer_position() as usize;
        // where the markup of the next event starts (events other than text start at `<`)
        let markup_start = |before: usize| {
            text[before..]
                .find('<')
                .map_or(before, |offset| before + offset)
        };
        let event = reader
            .read_event()
            .map_err(|err| error_at(reader.error_position() as usize, err.to_string()))?;
        let closed = match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let start = markup_start(before);
                if stack.is_empty() && root.is_some() {
                    return Err(error_at(
                        start,
                        "a second root element (an XML document has exactly one)".into(),
                    ));
                }
                let el = element(e, start)?;
                if matches!(event, Event::Start(_)) {
                    if stack.len() >= MAX_DEPTH {
                        return Err(error_at(
                            start,
                            format!(
                                "<{}>: elements nested deeper than {MAX_DEPTH} levels",
                                el.name
                            ),
                        ));
                    }
                    stack.push(el);
                    None
                } else {
                    Some(el)
                }
            }
            // quick-xml checks that end tags match their start tags
            Event::End(_) => stack.pop(),
            Event::Text(t) => {
                if stack.is_empty() {
                    if !t.iter().all(|b| b.is_ascii_whitespace()) {
                        return Err(error_at(before, "text outside the root element".into()));
                    }
                } else {
                    let text: Cow<str> = t.unescape().map_err(|err| {
                        error_at(
                            before,
                            format!("{err} (XML knows &lt; &gt; &amp; &apos; &quot; and &#...;)"),
                        )
                    })?;
                    if !text.trim().is_empty() {
                        let open = stack.last_mut().expect("inside an element");
                        open.text.push_str(&text);
                    }
                }
                None
            }
            Event::Eof => {
                if let Some(open) = stack.last() {
                    return Err(error_at(
                        text.len(),
                        format!(
                            "unexpected end of document: <{}> (line {}, column {}) is not closed",
                            open.name, open.line, open.column
                        ),
                    ));
                }
                break;
            }
            _ => None, // comments, CDATA, declarations, processing instructions, DOCTYPE
        };
        if let Some(el) = closed {
            match stack.last_mut() {
                Some(parent) => parent.children.push(el),
                None => root = Some(el),
            }
        }
    }
    root.ok_or_else(|| error_at(text.len(), "no root element (empty document)".into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1-based (line, column) of byte `pos` in `text`, counted naively from the start of
    /// the line (the reference the incremental count must equal).
    fn naive(text: &str, pos: usize) -> (usize, usize) {
        let before = &text[..pos];
        let line = before.matches('\n').count() + 1;
        let start = before.rfind('\n').map_or(0, |i| i + 1);
        (line, before[start..].chars().count() + 1)
    }

    /// Every `<a ` element of `text` with the position the reader gave it, in document order.
    fn positions(text: &str) -> Vec<((usize, usize), (usize, usize))> {
        let root = parse(text, "t.xml").unwrap();
        let mut got = Vec::new();
        fn walk(e: &Element, out: &mut Vec<(usize, usize)>) {
            if e.name == "a" {
                out.push((e.line, e.column));
            }
            for c in &e.children {
                walk(c, out);
            }
        }
        walk(&root, &mut got);
        let want: Vec<(usize, usize)> = text
            .match_indices("<a ")
            .map(|(i, _)| naive(text, i))
            .collect();
        assert_eq!(got.len(), want.len());
        got.into_iter().zip(want).collect()
    }

    /// A document of `n` nested and sibling elements with multi-byte text, its elements joined
    /// by `sep` (`""`: all on one line).
    fn document(n: usize, sep: &str) -> String {
        let mut parts = vec!["<?xml version=\"1.0\"?>".to_string(), "<r>".into()];
        for i in 0..n {
            parts.push(format!(
                "<a i=\"{i}\" t=\"\u{e9}\u{2202}\u{1f697}\"><b/>\u{e9}<!-- \u{3bb} --></a>"
            ));
            if i % 7 == 0 {
                parts.push("<g>".into());
                parts.push(format!("<a i=\"in{i}\"/>"));
                parts.push("</g>".into());
            }
        }
        parts.push("</r>".into());
        parts.join(sep)
    }

    #[test]
    fn element_positions_are_exact_on_one_line_and_on_many() {
        for sep in ["", "\n", "\r\n", "\n \t "] {
            let text = document(300, sep);
            for (got, want) in positions(&text) {
                assert_eq!(got, want, "separator {sep:?}");
            }
        }
    }

    /// The `line:column` of an error message.
    fn error_position(text: &str) -> (usize, usize) {
        let e = parse(text, "t.xml").unwrap_err().to_string();
        let rest = e.strip_prefix("t.xml:").unwrap_or_else(|| panic!("{e}"));
        let mut it = rest.splitn(3, ':');
        let line = it.next().unwrap().parse().unwrap();
        let column = it.next().unwrap().parse().unwrap();
        (line, column)
    }

    #[test]
    fn error_positions_are_exact_on_one_line_and_on_many() {
        for sep in ["", "\n", "\r\n  "] {
            let good = document(200, sep);
            // a second root element after many: the error is at its `<`
            let text = format!("{good}{sep}<second/>");
            let at = text.rfind("<second").unwrap();
            assert_eq!(
                error_position(&text),
                naive(&text, at),
                "second root, {sep:?}"
            );
            // a duplicated attribute deep in the document: at the second one
            let bad = good.replacen("<a i=\"150\"", "<a i=\"150\" i=\"x\"", 1);
            let at = bad.find("i=\"x\"").unwrap();
            assert_eq!(error_position(&bad), naive(&bad, at), "duplicate, {sep:?}");
            // an unclosed element: the message names where it opened
            let text = good.strip_suffix("</r>").unwrap().to_string();
            let e = parse(&text, "t.xml").unwrap_err().to_string();
            let (l, c) = naive(&text, text.find("<r>").unwrap());
            assert!(
                e.contains(&format!("<r> (line {l}, column {c}) is not closed")),
                "{e}"
            );
        }
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        // found by fuzzing (fuzz/, target model_description): a million nested elements
        // crashed the reader with a stack overflow when the tree was freed
        let n = 1_000_000;
        let text = format!("<r>{}{}</r>", "<a>".repeat(n), "</a>".repeat(n));
        let e = parse(&text, "deep.xml").unwrap_err().to_string();
        assert!(e.contains("elements nested deeper than 1000 levels"), "{e}");
        assert!(e.contains("deep.xml:1:"), "{e}");
        // as deep as allowed is fine
        let ok = format!(
            "<r>{}{}</r>",
            "<a>".repeat(MAX_DEPTH - 1),
            "</a>".repeat(MAX_DEPTH - 1)
        );
        assert!(parse(&ok, "ok.xml").is_ok());
    }
}
