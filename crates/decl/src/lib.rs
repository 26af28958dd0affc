//! Parameter declarations: each parameter of a model is declared once, with its name (the
//! field), type, default, unit, display unit, description, valid range, whether it may change
//! during a run, and its stable numeric id (the FMI value reference). [`declare_params!`]
//! turns one list of declarations into the parameter struct, its `Default`, the range checks
//! with their messages and a table of [`ParamDecl`]s, from which the FMU's variable rows, the
//! command's `--set NAME=VALUE` and the documentation are all generated.
//!
//! This module knows nothing of FMI: the FMI layer maps a [`ParamDecl`] to a table row.

#![deny(missing_docs)]
#![deny(unsafe_code)]

use std::borrow::Cow;
use std::fmt;
use thiserror::Error;

/// An invalid parameter: names it, gives its value and the allowed range.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("parameter `{name}` = {} is invalid: must be {allowed}", Num(*value))]
pub struct ParamError {
    /// The contract name of the parameter.
    pub name: &'static str,
    /// The value that was given.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: Cow<'static, str>,
}

impl ParamError {
    /// The error for parameter `name` = `value`, which must be `allowed`.
    pub fn new(name: &'static str, value: f64, allowed: impl Into<Cow<'static, str>>) -> Self {
        ParamError {
            name,
            value,
            allowed: allowed.into(),
        }
    }
}

/// One end of a valid range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No limit on this side.
    Open,
    /// The value itself is allowed.
    Inclusive(f64),
    /// Only values strictly beyond it are allowed.
    Exclusive(f64),
}

/// The physical range of a parameter; the value must also be finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: Bound,
    /// Upper end.
    pub max: Bound,
}

impl Range {
    /// Any finite value.
    pub const ANY: Range = Range {
        min: Bound::Open,
        max: Bound::Open,
    };

    /// `> a`.
    pub const fn gt(a: f64) -> Range {
        Range {
            min: Bound::Exclusive(a),
            max: Bound::Open,
        }
    }

    /// `>= a`.
    pub const fn ge(a: f64) -> Range {
        Range {
            min: Bound::Inclusive(a),
            max: Bound::Open,
        }
    }

    /// `[a, b]`.
    pub const fn closed(a: f64, b: f64) -> Range {
        Range {
            min: Bound::Inclusive(a),
            max: Bound::Inclusive(b),
        }
    }

    /// `(a, b)`.
    pub const fn open(a: f64, b: f64) -> Range {
        Range {
            min: Bound::Exclusive(a),
            max: Bound::Exclusive(b),
        }
    }

    /// `(a, b]`.
    pub const fn left_open(a: f64, b: f64) -> Range {
        Range {
            min: Bound::Exclusive(a),
            max: Bound::Inclusive(b),
        }
    }

    /// `[a, b)`.
    pub const fn right_open(a: f64, b: f64) -> Range {
        Range {
            min: Bound::Inclusive(a),
            max: Bound::Exclusive(b),
        }
    }

    /// Whether `v` is finite and inside.
    pub fn contains(&self, v: f64) -> bool {
        let lo = match self.min {
            Bound::Open => true,
            Bound::Inclusive(a) => v >= a,
            Bound::Exclusive(a) => v > a,
        };
        let hi = match self.max {
            Bound::Open => true,
            Bound::Inclusive(b) => v <= b,
            Bound::Exclusive(b) => v < b,
        };
        v.is_finite() && lo && hi
    }

    /// The lower limit as a number (for a modelDescription's `min`), if there is one.
    pub fn min_value(&self) -> Option<f64> {
        match self.min {
            Bound::Open => None,
            Bound::Inclusive(a) | Bound::Exclusive(a) => Some(a),
        }
    }

    /// The upper limit as a number (for a modelDescription's `max`), if there is one.
    pub fn max_value(&self) -> Option<f64> {
        match self.max {
            Bound::Open => None,
            Bound::Inclusive(b) | Bound::Exclusive(b) => Some(b),
        }
    }
}

/// A number for a message: plain for ordinary magnitudes, in exponent form for very large
/// or very small ones (1e308, not 309 digits).
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let a = v.abs();
        let whole = v.fract() == 0.0 && a <= i32::MAX as f64;
        if v == 0.0 || !v.is_finite() || whole || (1e-4..1e7).contains(&a) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.min, self.max) {
            (Bound::Open, Bound::Open) => write!(f, "finite"),
            (Bound::Inclusive(a), Bound::Open) => write!(f, "finite and >= {}", Num(a)),
            (Bound::Exclusive(a), Bound::Open) => write!(f, "finite and > {}", Num(a)),
            (Bound::Open, Bound::Inclusive(b)) => write!(f, "finite and <= {}", Num(b)),
            (Bound::Open, Bound::Exclusive(b)) => write!(f, "finite and < {}", Num(b)),
            (lo, hi) => {
                let (l, a) = match lo {
                    Bound::Inclusive(a) => ('[', a),
                    Bound::Exclusive(a) => ('(', a),
                    Bound::Open => unreachable!(),
                };
                let (r, b) = match hi {
                    Bound::Inclusive(b) => (']', b),
                    Bound::Exclusive(b) => (')', b),
                    Bound::Open => unreachable!(),
                };
                write!(f, "in {l}{}, {}{r}", Num(a), Num(b))
            }
        }
    }
}

/// Whether a parameter may change while a run goes on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Change {
    /// Fixed once the run is built.
    Fixed,
    /// May be changed during the run.
    Tunable,
}

/// How a parameter's value is read and written.
pub enum ParamAccess<P: 'static> {
    /// A real number.
    Real(fn(&P) -> f64, fn(&mut P, f64)),
    /// An integer, or an enumeration by its code; the setter refuses unknown codes.
    Integer(fn(&P) -> i32, fn(&mut P, i32) -> Result<(), ParamError>),
    /// A boolean.
    Boolean(fn(&P) -> bool, fn(&mut P, bool)),
}

impl<P> Clone for ParamAccess<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for ParamAccess<P> {}

/// One declared parameter of a parameter struct `P`.
pub struct ParamDecl<P: 'static> {
    /// The contract name (also the struct field and the FMI variable name).
    pub name: &'static str,
    /// Stable numeric id: the FMI value reference.
    pub vr: u32,
    /// SI unit name, `None` for dimensionless, integer and boolean parameters.
    pub unit: Option<&'static str>,
    /// Default display unit, if other than the unit.
    pub display_unit: Option<&'static str>,
    /// One-line description.
    pub description: &'static str,
    /// Fixed or tunable during a run.
    pub change: Change,
    /// The physical range (checked for every value).
    pub range: Range,
    /// Read and write.
    pub access: ParamAccess<P>,
}

impl<P> Clone for ParamDecl<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for ParamDecl<P> {}

impl<P> ParamDecl<P> {
    /// The value in `p` as f64 (integers and codes as whole numbers, booleans as 0/1).
    pub fn get_f64(&self, p: &P) -> f64 {
        match self.access {
            ParamAccess::Real(get, _) => get(p),
            ParamAccess::Integer(get, _) => get(p) as f64,
            ParamAccess::Boolean(get, _) => get(p) as i32 as f64,
        }
    }

    /// Sets the value from an f64: refuses non-finite values, non-whole numbers for integers,
    /// unknown codes, and values outside the range. On error `p` is unchanged.
    pub fn set_f64(&self, p: &mut P, value: f64) -> Result<(), ParamError> {
        self.check(value)?;
        match self.access {
            ParamAccess::Real(_, set) => set(p, value),
            ParamAccess::Integer(_, set) => {
                if value.fract() != 0.0 || value.abs() > i32::MAX as f64 {
                    return Err(self.error(value, "a whole number".into()));
                }
                set(p, value as i32)?
            }
            ParamAccess::Boolean(_, set) => set(p, value != 0.0),
        }
        Ok(())
    }

    /// Checks `value` against the range (booleans: any).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if matches!(self.access, ParamAccess::Boolean(..)) && value.is_finite() {
            return Ok(());
        }
        if self.range.contains(value) {
            Ok(())
        } else {
            Err(self.error(value, self.range.to_string().into()))
        }
    }

    fn error(&self, value: f64, allowed: Cow<'static, str>) -> ParamError {
        ParamError {
            name: self.name,
            value,
            allowed,
        }
    }
}

/// Why a parameter could not be set by name.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SetError {
    /// No parameter has that name.
    #[error("unknown parameter `{0}` (see docs/model.md for the names)")]
    Unknown(String),
    /// The parameter may not be changed now.
    #[error("parameter `{0}` cannot be changed during a run")]
    NotTunable(&'static str),
    /// The value is not allowed.
    #[error(transparent)]
    Invalid(#[from] ParamError),
}

/// Checks every declared parameter of `p` against its range; the first failure is returned.
pub fn check_ranges<P>(decls: &[ParamDecl<P>], p: &P) -> Result<(), ParamError> {
    decls.iter().try_for_each(|d| d.check(d.get_f64(p)))
}

/// The declaration named `name`.
pub fn find<'a, P>(decls: &'a [ParamDecl<P>], name: &str) -> Option<&'a ParamDecl<P>> {
    decls.iter().find(|d| d.name == name)
}

/// An enumeration stored as an integer code.
pub trait Code: Sized + Copy {
    /// Its code.
    fn code(self) -> i32;
    /// The value for a code, or the error naming the allowed codes.
    fn from_code(code: i32) -> Result<Self, ParamError>;
}

/// `Some(s)` unless `s` is empty.
pub const fn unit(s: &'static str) -> Option<&'static str> {
    if s.is_empty() {
        None
    } else {
        Some(s)
    }
}

/// Declares a parameter struct, its `Default`, and its table of declarations `DECLS`.
///
/// Each entry: `KIND field: Type = default, vr N, "unit", "display unit", change, range,
/// "description";` with KIND one of `real` (f64), `int` (i32), `code` (an enum implementing
/// [`Code`]) or `bool`; units are `""` for none.
#[macro_export]
macro_rules! declare_params {
    (
        $(#[$meta:meta])*
        pub struct $S:ident;
        $(
            $kind:ident $field:ident : $ty:ty = $default:expr,
            vr $vr:literal, $unit:literal, $disp:literal, $change:ident, $range:expr,
            $desc:literal;
        )*
    ) => {
        $(#[$meta])*
        #[allow(non_snake_case)]
        #[derive(Clone, Debug, PartialEq)]
        pub struct $S {
            $(
                #[doc = concat!($desc, " (", $unit, "), default `", stringify!($default), "`.")]
                pub $field: $ty,
            )*
        }

        impl Default for $S {
            fn default() -> Self {
                $S { $( $field: $default, )* }
            }
        }

        impl $S {
            /// The parameter named `name` as f64 (integers and codes as whole numbers,
            /// booleans as 0/1), if there is one.
            pub fn get(&self, name: &str) -> Option<f64> {
                $crate::find(Self::DECLS, name).map(|d| d.get_f64(self))
            }

            /// Sets the parameter named `name` from an f64, checked against its declaration
            /// (range, whole numbers, codes); on error nothing changes.
            pub fn set(&mut self, name: &str, value: f64) -> Result<(), $crate::SetError> {
                let d = $crate::find(Self::DECLS, name)
                    .ok_or_else(|| $crate::SetError::Unknown(name.to_string()))?;
                d.set_f64(self, value)?;
                Ok(())
            }

            /// One declaration per parameter, in value-reference order.
            pub const DECLS: &'static [$crate::ParamDecl<$S>] = &[
                $(
                    $crate::ParamDecl {
                        name: stringify!($field),
                        vr: $vr,
                        unit: $crate::unit($unit),
                        display_unit: $crate::unit($disp),
                        description: $desc,
                        change: $crate::Change::$change,
                        range: $range,
                        access: $crate::declare_params!(@access $kind, $S, $field, $ty),
                    },
                )*
            ];
        }
    };
    (@access real, $S:ident, $field:ident, $ty:ty) => {
        $crate::ParamAccess::Real(|p: &$S| p.$field, |p: &mut $S, v| p.$field = v)
    };
    (@access int, $S:ident, $field:ident, $ty:ty) => {
        $crate::ParamAccess::Integer(|p: &$S| p.$field, |p: &mut $S, v| {
            p.$field = v;
            Ok(())
        })
    };
    (@access code, $S:ident, $field:ident, $ty:ty) => {
        $crate::ParamAccess::Integer(
            |p: &$S| $crate::Code::code(p.$field),
            |p: &mut $S, v| {
                p.$field = <$ty as $crate::Code>::from_code(v)?;
                Ok(())
            },
        )
    };
    (@access bool, $S:ident, $field:ident, $ty:ty) => {
        $crate::ParamAccess::Boolean(|p: &$S| p.$field, |p: &mut $S, v| p.$field = v)
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_messages_and_membership() {
        assert_eq!(Range::gt(0.0).to_string(), "finite and > 0");
        assert_eq!(Range::right_open(0.0, 0.5).to_string(), "in [0, 0.5)");
        assert!(Range::right_open(0.0, 0.5).contains(0.0));
        assert!(!Range::right_open(0.0, 0.5).contains(0.5));
        assert!(!Range::ANY.contains(f64::NAN));
        assert!(!Range::ge(1.0).contains(f64::INFINITY));
    }
}
