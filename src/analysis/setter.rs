//! Sets any MODEL.md parameter of [`Params`] by its contract name from text (`--set NAME=VALUE`)
//! or from a number (a sweep).

use crate::model::{BallLayout, Params, SolverKind, START_NAMES};
use thiserror::Error;

/// Why a parameter could not be set.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SetError {
    /// No MODEL.md parameter has this name.
    #[error("unknown parameter `{0}` (see MODEL.md for the names)")]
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
        expected: &'static str,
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

/// Names of the real parameters, in MODEL.md order (the `*_start` values follow separately).
pub const REAL_NAMES: [&str; 29] = [
    "d_m",
    "lead",
    "D_ball",
    "alpha_0",
    "L_nut",
    "N_c",
    "m",
    "I_x",
    "I_y",
    "F_preload",
    "f_s",
    "f_n",
    "E",
    "nu",
    "stiffness_factor",
    "p_limit",
    "zeta_r",
    "f_r",
    "zeta_a",
    "f_a",
    "g",
    "deflection_angle",
    "exc_F0",
    "exc_omega",
    "exc_arm",
    "step_size",
    "max_step",
    "rel_tol",
    "abs_tol",
];

/// The kind of parameter `name`, or `None` if there is none by that name.
pub fn kind(name: &str) -> Option<Kind> {
    match name {
        "N_balls" | "ball_layout" | "solver" => Some(Kind::Integer),
        "start_at_equilibrium" => Some(Kind::Boolean),
        _ if REAL_NAMES.contains(&name) || START_NAMES.contains(&name) => Some(Kind::Real),
        _ => None,
    }
}

fn real_field<'a>(p: &'a mut Params, name: &str) -> Option<&'a mut f64> {
    if let Some(i) = START_NAMES.iter().position(|n| *n == name) {
        return Some(&mut p.start[i]);
    }
    Some(match name {
        "d_m" => &mut p.d_m,
        "lead" => &mut p.lead,
        "D_ball" => &mut p.D_ball,
        "alpha_0" => &mut p.alpha_0,
        "L_nut" => &mut p.L_nut,
        "N_c" => &mut p.N_c,
        "m" => &mut p.m,
        "I_x" => &mut p.I_x,
        "I_y" => &mut p.I_y,
        "F_preload" => &mut p.F_preload,
        "f_s" => &mut p.f_s,
        "f_n" => &mut p.f_n,
        "E" => &mut p.E,
        "nu" => &mut p.nu,
        "stiffness_factor" => &mut p.stiffness_factor,
        "p_limit" => &mut p.p_limit,
        "zeta_r" => &mut p.zeta_r,
        "f_r" => &mut p.f_r,
        "zeta_a" => &mut p.zeta_a,
        "f_a" => &mut p.f_a,
        "g" => &mut p.g,
        "deflection_angle" => &mut p.deflection_angle,
        "exc_F0" => &mut p.exc_F0,
        "exc_omega" => &mut p.exc_omega,
        "exc_arm" => &mut p.exc_arm,
        "step_size" => &mut p.step_size,
        "max_step" => &mut p.max_step,
        "rel_tol" => &mut p.rel_tol,
        "abs_tol" => &mut p.abs_tol,
        _ => return None,
    })
}

/// Sets parameter `name` to the number `value`. Integer parameters need an integral value,
/// the boolean takes 0 or 1. Range checks are left to [`Params::validate`].
pub fn set_value(p: &mut Params, name: &str, value: f64) -> Result<(), SetError> {
    let not = |expected| SetError::NotAllowed {
        name: name.to_string(),
        value,
        expected,
    };
    match kind(name) {
        None => Err(SetError::Unknown(name.to_string())),
        Some(Kind::Real) => {
            *real_field(p, name).expect("kind() and real_field() list the same names") = value;
            Ok(())
        }
        Some(Kind::Integer) => {
            if value.fract() != 0.0 || !value.is_finite() || value.abs() > i32::MAX as f64 {
                return Err(not("an integer"));
            }
            let code = value as i32;
            let param_err = |e: crate::model::ParamError| SetError::NotAllowed {
                name: name.to_string(),
                value,
                expected: e.allowed,
            };
            match name {
                "N_balls" => p.N_balls = code,
                "ball_layout" => p.ball_layout = BallLayout::from_code(code).map_err(param_err)?,
                _ => p.solver = SolverKind::from_code(code).map_err(param_err)?,
            }
            Ok(())
        }
        Some(Kind::Boolean) => {
            if value == 0.0 || value == 1.0 {
                p.start_at_equilibrium = value == 1.0;
                Ok(())
            } else {
                Err(not("0 or 1 (a boolean)"))
            }
        }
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
    match kind(name)? {
        Kind::Real => {
            let mut copy = p.clone();
            real_field(&mut copy, name).map(|v| *v)
        }
        Kind::Integer => Some(match name {
            "N_balls" => p.N_balls as f64,
            "ball_layout" => p.ball_layout as i32 as f64,
            _ => p.solver as i32 as f64,
        }),
        Kind::Boolean => Some(if p.start_at_equilibrium { 1.0 } else { 0.0 }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_every_kind_and_rejects_bad_input() {
        let mut p = Params::default();
        set_text(&mut p, "exc_F0", "6000").unwrap();
        set_text(&mut p, "N_balls", "20").unwrap();
        set_text(&mut p, "start_at_equilibrium", "false").unwrap();
        set_text(&mut p, "w_y_start", "1e-3").unwrap();
        set_text(&mut p, "ball_layout", "2").unwrap();
        assert_eq!(
            (p.exc_F0, p.N_balls, p.start_at_equilibrium, p.start[9]),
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
