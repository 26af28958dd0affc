//! Sets any MODEL.md parameter of [`Params`] by its contract name from text (`--set NAME=VALUE`)
//! or from a number (a sweep), through the parameter declarations ([`Params::DECLS`]), the
//! same list the FMU's parameter rows are generated from, so the command and the FMU accept
//! exactly the same names.

use crate::model::decl::{self, ParamAccess};
use crate::model::Params;
use thiserror::Error;

/// Why a parameter could not be set.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SetError {
    /// No MODEL.md parameter has this name.
    #[error("unknown parameter `{0}` (see docs/model.md for the names)")]
    Unknown(String),
    /// The text is not a value of the parameter's type.
    #[error("parameter `{name}`: cannot parse `{value}` as {expected}")]
    Parse {
        /// Parameter name.
        name: String,
        /// The text given.
        value: String,
        /// What was expected, in words.
        expected: &'static str,
    },
    /// A numeric value not allowed for an integer or boolean parameter.
    #[error("parameter `{name}`: {value} is not {expected}")]
    NotAllowed {
        /// Parameter name.
        name: String,
        /// The value given.
        value: f64,
        /// What was expected, in words.
        expected: String,
    },
}

/// The type of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A real number (SI).
    Real,
    /// An integer (`N_balls`, `ball_layout`, `solver`).
    Integer,
    /// A boolean (`start_at_equilibrium`).
    Boolean,
}

/// The declarations are the one list of parameter names.
fn parameter(name: &str) -> Option<&'static ParamAccess<Params>> {
    decl::find(Params::DECLS, name).map(|d| &d.access)
}

/// The kind of parameter `name`, or `None` if there is none by that name.
pub fn kind(name: &str) -> Option<Kind> {
    Some(match parameter(name)? {
        ParamAccess::Real(..) => Kind::Real,
        ParamAccess::Integer(..) => Kind::Integer,
        ParamAccess::Boolean(..) => Kind::Boolean,
    })
}

/// Sets parameter `name` to the number `value`. Integer parameters need an integral value,
/// the boolean takes 0 or 1. Range checks are left to [`Params::validate`].
pub fn set_value(p: &mut Params, name: &str, value: f64) -> Result<(), SetError> {
    let not = |expected: &str| SetError::NotAllowed {
        name: name.to_string(),
        value,
        expected: expected.to_string(),
    };
    match parameter(name) {
        Some(ParamAccess::Real(_, set)) => {
            set(p, value);
            Ok(())
        }
        Some(ParamAccess::Integer(_, set)) => {
            if value.fract() != 0.0 || !value.is_finite() || value.abs() > i32::MAX as f64 {
                return Err(not("an integer"));
            }
            set(p, value as i32).map_err(|e| SetError::NotAllowed {
                name: name.to_string(),
                value,
                expected: e.allowed.into_owned(),
            })
        }
        Some(ParamAccess::Boolean(_, set)) => {
            if value == 0.0 || value == 1.0 {
                set(p, value == 1.0);
                Ok(())
            } else {
                Err(not("0 or 1 (a boolean)"))
            }
        }
        _ => Err(SetError::Unknown(name.to_string())),
    }
}

/// Sets parameter `name` from text: a real (`1e-3`), an integer, or `true`/`false`/`1`/`0`.
pub fn set_text(p: &mut Params, name: &str, text: &str) -> Result<(), SetError> {
    let parse = |expected| SetError::Parse {
        name: name.to_string(),
        value: text.to_string(),
        expected,
    };
    let value = match kind(name) {
        None => return Err(SetError::Unknown(name.to_string())),
        Some(Kind::Real) => text
            .trim()
            .parse::<f64>()
            .map_err(|_| parse("a real number"))?,
        Some(Kind::Integer) => text
            .trim()
            .parse::<i64>()
            .map_err(|_| parse("an integer"))? as f64,
        Some(Kind::Boolean) => match text.trim() {
            "true" | "1" => 1.0,
            "false" | "0" => 0.0,
            _ => return Err(parse("true or false")),
        },
    };
    if !value.is_finite() {
        return Err(parse("a finite number"));
    }
    set_value(p, name, value)
}

/// Applies one `NAME=VALUE` assignment.
pub fn apply_assignment(p: &mut Params, assignment: &str) -> Result<(), SetError> {
    match assignment.split_once('=') {
        Some((name, value)) => set_text(p, name.trim(), value),
        None => Err(SetError::Parse {
            name: assignment.to_string(),
            value: String::new(),
            expected: "NAME=VALUE",
        }),
    }
}

/// The current value of parameter `name` as a number (integers and booleans as 0/1…).
pub fn get_value(p: &Params, name: &str) -> Option<f64> {
    p.get(name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::BallLayout;

    #[test]
    fn sets_every_kind_and_rejects_bad_input() {
        let mut p = Params::default();
        set_text(&mut p, "exc_F0", "6000").unwrap();
        set_text(&mut p, "N_balls", "20").unwrap();
        set_text(&mut p, "start_at_equilibrium", "false").unwrap();
        set_text(&mut p, "w_y_start", "1e-3").unwrap();
        set_text(&mut p, "ball_layout", "2").unwrap();
        assert_eq!(
            (p.exc_F0, p.N_balls, p.start_at_equilibrium, p.w_y_start),
            (6000.0, 20, false, 1e-3)
        );
        assert_eq!(p.ball_layout, BallLayout::Helical);
        assert_eq!(get_value(&p, "N_balls"), Some(20.0));
        assert!(matches!(
            set_text(&mut p, "bogus", "1"),
            Err(SetError::Unknown(_))
        ));
        let e = set_text(&mut p, "exc_F0", "abc").unwrap_err().to_string();
        assert!(e.contains("exc_F0") && !e.contains('\n'), "{e}");
        assert!(set_text(&mut p, "N_balls", "2.5").is_err());
        assert!(set_text(&mut p, "solver", "7")
            .unwrap_err()
            .to_string()
            .contains("solver"));
        assert!(set_value(&mut p, "N_balls", 2.5).is_err());
    }
}
