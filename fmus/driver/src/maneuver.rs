//! The maneuver string: CarMaker's mini-maneuvers in one line.
//!
//! ```text
//! maneuver  = step { ";" step } [ ";" ]
//! step      = action { [","] action } [ end ]
//! action    = "v"  "="  number            speed control (PI) to a target speed, m/s (>= 0)
//!           | "v"  "+=" number            target speed ramp, m/s2 (from the speed at step start)
//!           | "throttle" "=" number       gas pedal held at 0..1 (open loop, brake 0)
//!           | "brake" "=" number          brake pedal held at 0..1 (open loop, throttle 0)
//!           | "steer" "=" number          road-wheel angle held, rad (positive = left)
//!           | "steer_sine" "=" number "@" number
//!                                         amplitude rad @ frequency Hz, a sine from step start
//!           | "follow"                    follow the route (the default lateral action)
//! end       = "until" cond | "for" number ( "s" | "m" )
//! cond      = ( "t" | "s" | "v" ) ( ">=" | "<=" ) number
//! number    = [ "+" | "-" ] digits [ "." digits ] [ ( "e" | "E" ) [ "+" | "-" ] digits ]
//! ```
//!
//! Blanks (spaces, tabs, newlines) may stand between any two tokens. `t` is the simulation
//! time (s), `s` the distance along the route from its start (m, counting laps), `v` the
//! car's speed (m/s). `for X s` lasts X seconds from the step's start, `for X m` X metres
//! along the route. A step has at most one longitudinal action (`v=`, `v+=`, `throttle=`,
//! `brake=`) and at most one lateral action (`steer=`, `steer_sine=`, `follow`); without a
//! longitudinal action it holds the previous step's target speed (or, after a pedal step,
//! the speed at its start); without a lateral action it follows the route. Only the last
//! step may lack an end condition (it then lasts until the simulation stops).
//!
//! Example: `v=25 until s>=650; brake=1 until v<=0.01; brake=1 for 2 s`.

use serde::{Deserialize, Serialize};

/// What the pedals do during a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Longitudinal {
    /// PI speed control to this target (m/s).
    Speed(f64),
    /// PI speed control to a target ramping at this rate (m/s2) from the speed at step start.
    SpeedRamp(f64),
    /// Throttle pedal held (0..1).
    Throttle(f64),
    /// Brake pedal held (0..1).
    Brake(f64),
    /// No longitudinal action given: keep the previous target speed.
    Hold,
}

/// What the steering does during a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Lateral {
    /// Pure pursuit of the route.
    Follow,
    /// Road-wheel angle held (rad).
    Fixed(f64),
    /// amplitude (rad) * sin(2 pi frequency (t - t_step_start)).
    Sine { amplitude: f64, frequency: f64 },
}

/// A quantity an end condition compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Quantity {
    /// Simulation time, s.
    Time,
    /// Distance along the route (from its start, counting laps), m.
    Distance,
    /// Car speed, m/s.
    Speed,
}

/// When a step ends.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum End {
    /// `until q >= x` (`at_least`) or `until q <= x`.
    Until {
        quantity: Quantity,
        at_least: bool,
        value: f64,
    },
    /// `for x s`.
    Duration(f64),
    /// `for x m`.
    Distance(f64),
    /// Never (only the last step).
    Never,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Step {
    pub longitudinal: Longitudinal,
    pub lateral: Lateral,
    pub end: End,
}

/// A parse error: where (1-based character position) and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub struct ParseError {
    pub position: usize,
    pub message: String,
}

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at character {}: {}", self.position, self.message)
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Word(String),
    Num(f64),
    Sym(&'static str),
    End,
}

struct Lexer<'a> {
    chars: Vec<char>,
    pos: usize,
    _src: &'a str,
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Word(w) => format!("\"{w}\""),
        Tok::Num(x) => format!("the number {x}"),
        Tok::Sym(s) => format!("\"{s}\""),
        Tok::End => "the end of the maneuver".into(),
    }
}

impl<'a> Lexer<'a> {
    fn new(src: &'a str) -> Self {
        Lexer {
            chars: src.chars().collect(),
            pos: 0,
            _src: src,
        }
    }

    fn skip_blanks(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    /// The next token and its 1-based position, without consuming it.
    fn peek(&mut self) -> Result<(Tok, usize, usize), ParseError> {
        self.skip_blanks();
        let start = self.pos;
        let c = &self.chars;
        let n = c.len();
        if start >= n {
            return Ok((Tok::End, start + 1, start));
        }
        let ch = c[start];
        let at = start + 1;
        if ch.is_ascii_alphabetic() || ch == '_' {
            let mut i = start;
            while i < n && (c[i].is_ascii_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            let w: String = c[start..i].iter().collect();
            return Ok((Tok::Word(w), at, i));
        }
        if ch.is_ascii_digit() || ch == '.' || ch == '-' || ch == '+' {
            // "+=" is a symbol, not a signed number
            if ch == '+' && start + 1 < n && c[start + 1] == '=' {
                return Ok((Tok::Sym("+="), at, start + 2));
            }
            let mut i = start;
            if c[i] == '+' || c[i] == '-' {
                i += 1;
            }
            let digits_start = i;
            while i < n && c[i].is_ascii_digit() {
                i += 1;
            }
            let mut mantissa = i - digits_start;
            if i < n && c[i] == '.' {
                i += 1;
                let f = i;
                while i < n && c[i].is_ascii_digit() {
                    i += 1;
                }
                mantissa += i - f;
            }
            if mantissa == 0 {
                return Err(ParseError {
                    position: at,
                    message: format!("expected a number, found \"{ch}\""),
                });
            }
            if i < n && (c[i] == 'e' || c[i] == 'E') {
                let mut j = i + 1;
                if j < n && (c[j] == '+' || c[j] == '-') {
                    j += 1;
                }
                let e = j;
                while j < n && c[j].is_ascii_digit() {
                    j += 1;
                }
                if j > e {
                    i = j;
                }
            }
            let text: String = c[start..i].iter().collect();
            let x: f64 = text.parse().map_err(|_| ParseError {
                position: at,
                message: format!("\"{text}\" is not a number"),
            })?;
            return Ok((Tok::Num(x), at, i));
        }
        let two: String = c[start..(start + 2).min(n)].iter().collect();
        for s in [">=", "<="] {
            if two == s {
                return Ok((Tok::Sym(s), at, start + 2));
            }
        }
        for s in ["=", ";", ",", "@", ">", "<"] {
            if ch.to_string() == s {
                return Ok((Tok::Sym(s), at, start + 1));
            }
        }
        Err(ParseError {
            position: at,
            message: format!("unexpected character \"{ch}\""),
        })
    }

    fn next(&mut self) -> Result<(Tok, usize), ParseError> {
        let (t, at, end) = self.peek()?;
        self.pos = end;
        Ok((t, at))
    }

    fn expect_sym(&mut self, sym: &'static str, after: &str) -> Result<(), ParseError> {
        let (t, at) = self.next()?;
        if t == Tok::Sym(sym) {
            Ok(())
        } else {
            Err(ParseError {
                position: at,
                message: format!("expected \"{sym}\" after {after}, found {}", describe(&t)),
            })
        }
    }

    fn number(&mut self, after: &str) -> Result<(f64, usize), ParseError> {
        let (t, at) = self.next()?;
        match t {
            Tok::Num(x) if x.is_finite() => Ok((x, at)),
            _ => Err(ParseError {
                position: at,
                message: format!("expected a number after {after}, found {}", describe(&t)),
            }),
        }
    }
}

fn err<T>(position: usize, message: String) -> Result<T, ParseError> {
    Err(ParseError { position, message })
}

fn pedal(x: f64, at: usize, name: &str) -> Result<f64, ParseError> {
    if (0.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        err(at, format!("{name}={x} is out of range: a pedal is 0..1"))
    }
}

/// Parse a maneuver string into its steps (at least one).
pub fn parse(src: &str) -> Result<Vec<Step>, ParseError> {
    let mut lx = Lexer::new(src);
    let mut steps = Vec::new();
    // (position of the step start) of each step, for "only the last step may run forever"
    let mut open_ended: Option<(usize, usize)> = None;
    loop {
        let (t, at, _) = lx.peek()?;
        if t == Tok::End {
            if steps.is_empty() {
                return err(
                    at,
                    "expected a maneuver step (e.g. \"v=20 for 10 s\"), found nothing".into(),
                );
            }
            break;
        }
        if let Some((n, pos)) = open_ended {
            return err(
                pos,
                format!(
                    "step {n} has no end condition (\"until ...\" or \"for ...\"), so it must be the last"
                ),
            );
        }
        let step_at = at;
        let step = parse_step(&mut lx, steps.len() + 1)?;
        if step.end == End::Never {
            open_ended = Some((steps.len() + 1, step_at));
        }
        steps.push(step);
        let (t, at) = lx.next()?;
        match t {
            Tok::End => break,
            Tok::Sym(";") => continue,
            _ => {
                return err(
                    at,
                    format!(
                        "expected \";\" (next step), \"until\", \"for\" or the end, found {}",
                        describe(&t)
                    ),
                )
            }
        }
    }
    Ok(steps)
}

const ACTIONS: &str = "v=, v+=, throttle=, brake=, steer=, steer_sine= or follow";

fn parse_step(lx: &mut Lexer, n: usize) -> Result<Step, ParseError> {
    let mut long: Option<(Longitudinal, usize)> = None;
    let mut lat: Option<(Lateral, usize)> = None;
    let mut end = End::Never;
    let mut first = true;
    loop {
        let (t, at, _) = lx.peek()?;
        let word = match &t {
            Tok::Word(w) => w.clone(),
            Tok::Sym(",") if !first => {
                lx.next()?;
                continue;
            }
            _ if first => {
                return err(
                    at,
                    format!("expected an action ({ACTIONS}), found {}", describe(&t)),
                )
            }
            _ => break,
        };
        first = false;
        lx.next()?;
        match word.as_str() {
            "until" => {
                end = parse_condition(lx)?;
                break;
            }
            "for" => {
                let (x, xat) = lx.number("\"for\"")?;
                if x <= 0.0 {
                    return err(xat, format!("for {x}: the duration must be > 0"));
                }
                let (u, uat) = lx.next()?;
                end = match u {
                    Tok::Word(w) if w == "s" => End::Duration(x),
                    Tok::Word(w) if w == "m" => End::Distance(x),
                    _ => {
                        return err(
                            uat,
                            format!(
                                "expected the unit \"s\" or \"m\" after \"for {x}\", found {}",
                                describe(&u)
                            ),
                        )
                    }
                };
                break;
            }
            "v" => {
                let (op, oat) = lx.next()?;
                let action = match op {
                    Tok::Sym("=") => {
                        let (x, xat) = lx.number("\"v=\"")?;
                        if x < 0.0 {
                            return err(xat, format!("v={x}: the target speed must be >= 0"));
                        }
                        Longitudinal::Speed(x)
                    }
                    Tok::Sym("+=") => Longitudinal::SpeedRamp(lx.number("\"v+=\"")?.0),
                    _ => {
                        return err(
                            oat,
                            format!(
                                "expected \"=\" or \"+=\" after \"v\", found {}",
                                describe(&op)
                            ),
                        )
                    }
                };
                set(&mut long, action, at, n, "longitudinal")?;
            }
            "throttle" | "brake" => {
                lx.expect_sym("=", &format!("\"{word}\""))?;
                let (x, xat) = lx.number(&format!("\"{word}=\""))?;
                let x = pedal(x, xat, &word)?;
                let action = if word == "throttle" {
                    Longitudinal::Throttle(x)
                } else {
                    Longitudinal::Brake(x)
                };
                set(&mut long, action, at, n, "longitudinal")?;
            }
            "steer" => {
                lx.expect_sym("=", "\"steer\"")?;
                let (x, _) = lx.number("\"steer=\"")?;
                set(&mut lat, Lateral::Fixed(x), at, n, "lateral")?;
            }
            "steer_sine" => {
                lx.expect_sym("=", "\"steer_sine\"")?;
                let (a, _) = lx.number("\"steer_sine=\"")?;
                lx.expect_sym("@", "the amplitude of \"steer_sine=A@F\"")?;
                let (f, fat) = lx.number("\"@\" (the frequency in Hz)")?;
                if f <= 0.0 {
                    return err(fat, format!("steer_sine frequency {f} Hz must be > 0"));
                }
                set(
                    &mut lat,
                    Lateral::Sine {
                        amplitude: a,
                        frequency: f,
                    },
                    at,
                    n,
                    "lateral",
                )?;
            }
            "follow" => set(&mut lat, Lateral::Follow, at, n, "lateral")?,
            _ => {
                return err(
                    at,
                    format!(
                        "expected an action ({ACTIONS}), \"until\" or \"for\", found \"{word}\""
                    ),
                )
            }
        }
    }
    Ok(Step {
        longitudinal: long.map(|l| l.0).unwrap_or(Longitudinal::Hold),
        lateral: lat.map(|l| l.0).unwrap_or(Lateral::Follow),
        end,
    })
}

fn set<T>(
    slot: &mut Option<(T, usize)>,
    value: T,
    at: usize,
    n: usize,
    kind: &str,
) -> Result<(), ParseError> {
    if let Some((_, first)) = slot {
        return err(
            at,
            format!(
                "step {n} has a second {kind} action (the first is at character {first}); give one per step"
            ),
        );
    }
    *slot = Some((value, at));
    Ok(())
}

fn parse_condition(lx: &mut Lexer) -> Result<End, ParseError> {
    let (t, at) = lx.next()?;
    let quantity = match &t {
        Tok::Word(w) if w == "t" => Quantity::Time,
        Tok::Word(w) if w == "s" => Quantity::Distance,
        Tok::Word(w) if w == "v" => Quantity::Speed,
        _ => {
            return err(
                at,
                format!(
                    "expected \"t\", \"s\" or \"v\" after \"until\", found {}",
                    describe(&t)
                ),
            )
        }
    };
    let (op, oat) = lx.next()?;
    let at_least = match op {
        Tok::Sym(">=") => true,
        Tok::Sym("<=") => false,
        _ => {
            return err(
                oat,
                format!(
                    "expected \">=\" or \"<=\" in the condition, found {}",
                    describe(&op)
                ),
            )
        }
    };
    let (value, _) = lx.number("the comparison")?;
    Ok(End::Until {
        quantity,
        at_least,
        value,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn until(quantity: Quantity, at_least: bool, value: f64) -> End {
        End::Until {
            quantity,
            at_least,
            value,
        }
    }

    #[test]
    fn the_briefs_example() {
        let s = parse("v=20 until t>=15; brake=1 until v<=0.01").unwrap();
        assert_eq!(
            s,
            vec![
                Step {
                    longitudinal: Longitudinal::Speed(20.0),
                    lateral: Lateral::Follow,
                    end: until(Quantity::Time, true, 15.0)
                },
                Step {
                    longitudinal: Longitudinal::Brake(1.0),
                    lateral: Lateral::Follow,
                    end: until(Quantity::Speed, false, 0.01)
                },
            ]
        );
    }

    #[test]
    fn every_action_and_end() {
        let s = parse(
            " v+=0.25 , follow until s>=1e3 ;\n throttle=0.5 steer=-0.02 for 2.5 s;\
             steer_sine=0.03@0.5 for 40 m; v=+3.5E1; ",
        )
        .unwrap();
        assert_eq!(s.len(), 4);
        assert_eq!(s[0].longitudinal, Longitudinal::SpeedRamp(0.25));
        assert_eq!(s[0].end, until(Quantity::Distance, true, 1000.0));
        assert_eq!(s[1].longitudinal, Longitudinal::Throttle(0.5));
        assert_eq!(s[1].lateral, Lateral::Fixed(-0.02));
        assert_eq!(s[1].end, End::Duration(2.5));
        assert_eq!(s[2].longitudinal, Longitudinal::Hold);
        assert_eq!(
            s[2].lateral,
            Lateral::Sine {
                amplitude: 0.03,
                frequency: 0.5
            }
        );
        assert_eq!(s[2].end, End::Distance(40.0));
        assert_eq!(s[3].longitudinal, Longitudinal::Speed(35.0));
        assert_eq!(s[3].end, End::Never);
        // negative ramp rates are fine
        assert_eq!(
            parse("v+=-1.5 until v<=5").unwrap()[0].longitudinal,
            Longitudinal::SpeedRamp(-1.5)
        );
    }

    fn error(src: &str) -> ParseError {
        parse(src).expect_err(src)
    }

    #[test]
    fn errors_name_the_position_and_what_was_expected() {
        let e = error("v=abc until t>=1");
        assert_eq!(e.position, 3);
        assert!(e.message.contains("expected a number after \"v=\""), "{e}");
        assert!(e.message.contains("\"abc\""), "{e}");

        let e = error("v=20 until x>=3");
        assert_eq!(e.position, 12);
        assert!(e.message.contains("\"t\", \"s\" or \"v\""), "{e}");

        let e = error("v=20 until t>3");
        assert_eq!(e.position, 13);
        assert!(e.message.contains("\">=\" or \"<=\""), "{e}");

        let e = error("v=20 for 3");
        assert_eq!(e.position, 11);
        assert!(e.message.contains("unit \"s\" or \"m\""), "{e}");

        let e = error("v=20 for 1 s; brake=1.5 for 2 s");
        assert_eq!(e.position, 21);
        assert!(e.message.contains("0..1"), "{e}");

        let e = error("v=20 brake=1 for 1 s");
        assert_eq!(e.position, 6);
        assert!(e.message.contains("second longitudinal"), "{e}");

        let e = error("v=20; brake=1 until v<=0");
        assert_eq!(e.position, 1);
        assert!(e.message.contains("step 1 has no end condition"), "{e}");

        let e = error("");
        assert_eq!(e.position, 1);
        assert!(e.message.contains("found nothing"), "{e}");

        let e = error("jump=3");
        assert_eq!(e.position, 1);
        assert!(e.message.contains("expected an action"), "{e}");

        let e = error("v=20 for 2 s v=3");
        assert_eq!(e.position, 14);
        assert!(e.message.contains("expected \";\""), "{e}");

        let e = error("v=20 for 2 s; steer_sine=0.1 for 1 s");
        assert_eq!(e.position, 30);
        assert!(e.message.contains("\"@\""), "{e}");

        let e = error("v=20 for -2 s");
        assert!(e.message.contains("> 0"), "{e}");

        let e = error("v=20 for 2 s & v=3");
        assert_eq!(e.position, 14);
        assert!(e.message.contains("unexpected character \"&\""), "{e}");

        assert_eq!(
            error("v=20 until t>=1;;").message,
            "expected an action (v=, v+=, throttle=, brake=, steer=, steer_sine= or follow), found \";\""
        );
    }

    #[test]
    fn display_has_the_position() {
        assert!(error("v=x")
            .to_string()
            .starts_with("at character 3: expected a number"));
    }
}
