//! What FMI 3.0 adds on top of the instance, in safe code: the messages under FMI 3.0 names,
//! the rule that scalars have one value each, the structural parameters (`UInt64`, set in
//! Configuration Mode only), the Float64 getter that flattens array outputs, and the adjoint
//! derivative built from directional derivatives. The shims of `export3.rs` only convert the
//! C arguments and call these.
//!
//! Each piece works on a small trait ([`Reals`], [`Integers`]) or a closure rather than on a
//! whole [`Component`], so that its rules are unit-tested here without a model.

use super::{Component, FmiError, Phase, Status};
use crate::variables::Kind;
use crate::xml3::{type_name, ArrayOutput, TIME_VR};

/// The FMI 3.0 functions that may be called in Configuration Mode; any other is an illegal
/// call there.
pub const IN_CONFIGURATION: &[&str] = &[
    "fmi3SetUInt64",
    "fmi3GetUInt64",
    "fmi3ExitConfigurationMode",
    "fmi3SetDebugLogging",
    "fmi3Reset",
];

/// Whether FMI 3.0 function `name` may be called in `phase` as far as Configuration Mode goes
/// (the other phases are the instance's to check).
pub fn allowed_in(phase: Phase, name: &str) -> bool {
    phase != Phase::ConfigurationMode || IN_CONFIGURATION.contains(&name)
}

/// The FMI 3.0 type of a variable: a structural parameter is `UInt64` (FMI 3.0 §2.4.7.2:
/// a structural parameter a `<Dimension>` references is a UInt64).
pub fn type3(structural: &[u32], vr: u32, kind: Kind) -> &'static str {
    if structural.contains(&vr) {
        "UInt64"
    } else {
        type_name(kind)
    }
}

/// The message of a refused FMI 3.0 call `name`: the FMI 2.0 instance's error in FMI 3.0
/// terms (types, function names).
pub fn message(name: &str, structural: &[u32], error: &FmiError) -> String {
    match error {
        FmiError::WrongType {
            name: variable,
            vr,
            actual,
            ..
        } => {
            // The type of the function called, from its name (fmi3GetUInt64 → UInt64).
            let wanted = name
                .strip_prefix("fmi3Get")
                .or_else(|| name.strip_prefix("fmi3Set"))
                .unwrap_or(name);
            format!(
                "{name}: variable `{variable}` (value reference {vr}) is of type {}, not {wanted}",
                type3(structural, *vr, *actual)
            )
        }
        FmiError::IllegalCall { phase, .. } => {
            format!("Illegal call sequence: {name} called in state {phase}")
        }
        FmiError::WrongInterface { model_exchange, .. } => format!(
            "{name} is not available: this instance was instantiated for {}",
            if *model_exchange {
                "Model Exchange"
            } else {
                "co-simulation"
            }
        ),
        _ => format!("{name}: {error}"),
    }
}

/// Scalars have one value each: `nValues` must equal `nvr`.
pub fn equal_counts(nvr: usize, n_values: usize) -> Result<(), FmiError> {
    if nvr == n_values {
        Ok(())
    } else {
        Err(FmiError::Invalid(format!(
            "nValues = {n_values}, but the {nvr} variables are scalars (nValues must equal nvr)"
        )))
    }
}

// ---------------------------------------------------------------------------------------------
// Configuration Mode and the structural parameters.

/// fmi3EnterConfigurationMode / fmi3ExitConfigurationMode (`on`): for a model with structural
/// parameters only, then the instance's phase rule.
pub fn configuration(
    inst: &mut dyn Component,
    identifier: &str,
    structural: &[u32],
    on: bool,
) -> Result<Status, FmiError> {
    if structural.is_empty() {
        return Err(FmiError::Invalid(format!(
            "{identifier} has no structural parameters to set in Configuration Mode"
        )));
    }
    if on {
        inst.enter_configuration_mode()
    } else {
        inst.exit_configuration_mode()
    }
}

/// The integer values an instance gives the structural-parameter functions.
pub trait Integers {
    /// Integer parameter `vr` as set so far, in any phase.
    fn parameter(&self, vr: u32) -> Result<i32, FmiError>;
    /// fmi2GetInteger.
    fn get(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError>;
    /// fmi2SetInteger.
    fn set(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError>;
}

impl Integers for dyn Component + '_ {
    fn parameter(&self, vr: u32) -> Result<i32, FmiError> {
        self.integer_parameter(vr)
    }
    fn get(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
        self.get_integer(vrs, out)
    }
    fn set(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        self.set_integer(vrs, values)
    }
}

/// Refuses a structural parameter (a UInt64) in an Int32 call (`instead`: the function to use).
pub fn not_structural(structural: &[u32], vrs: &[u32], instead: &str) -> Result<(), FmiError> {
    match vrs.iter().find(|vr| structural.contains(vr)) {
        None => Ok(()),
        Some(vr) => Err(FmiError::Invalid(format!(
            "value reference {vr} is a structural parameter of type UInt64, not Int32: use \
             {instead}"
        ))),
    }
}

/// Refuses any variable but a structural parameter in a UInt64 call (only structural
/// parameters are UInt64), and outside Configuration Mode a set of one.
fn only_structural<I: Integers + ?Sized>(
    inst: &I,
    structural: &[u32],
    vrs: &[u32],
    set: bool,
    in_configuration: bool,
) -> Result<(), FmiError> {
    for &vr in vrs {
        if !structural.contains(&vr) {
            // Let the table name the variable's own type (or report an unknown reference),
            // in any phase.
            let of_type = |kind: Kind| {
                FmiError::Invalid(format!(
                    "value reference {vr} is of type {}, not UInt64",
                    type_name(kind)
                ))
            };
            return Err(match inst.parameter(vr) {
                Err(FmiError::WrongType {
                    name, vr, actual, ..
                }) => FmiError::Invalid(format!(
                    "variable `{name}` (value reference {vr}) is of type {}, not UInt64",
                    type_name(actual)
                )),
                Err(FmiError::Invalid(_)) | Ok(_) => of_type(Kind::Integer),
                Err(e) => e,
            });
        }
        if set && !in_configuration {
            return Err(FmiError::Invalid(format!(
                "value reference {vr} is a structural parameter: set it in Configuration Mode \
                 (fmi3EnterConfigurationMode)"
            )));
        }
    }
    Ok(())
}

/// fmi3GetUInt64: the structural parameters, in Configuration Mode (as set so far) and
/// wherever fmi2GetInteger may be called.
pub fn get_uint64<I: Integers + ?Sized>(
    inst: &mut I,
    structural: &[u32],
    in_configuration: bool,
    vrs: &[u32],
    values: &mut [u64],
) -> Result<Status, FmiError> {
    only_structural(inst, structural, vrs, false, in_configuration)?;
    let mut ints = vec![0i32; vrs.len()];
    if in_configuration {
        for (n, &vr) in ints.iter_mut().zip(vrs) {
            *n = inst.parameter(vr)?;
        }
    } else {
        inst.get(vrs, &mut ints)?;
    }
    for (v, n) in values.iter_mut().zip(ints) {
        // Structural parameters are declared with min >= 0.
        *v = u64::try_from(n).unwrap_or(0);
    }
    Ok(Status::Ok)
}

/// fmi3SetUInt64: the structural parameters, in Configuration Mode only; a value beyond i32 is
/// beyond every declared max and refused, not clipped.
pub fn set_uint64<I: Integers + ?Sized>(
    inst: &mut I,
    structural: &[u32],
    in_configuration: bool,
    vrs: &[u32],
    values: &[u64],
) -> Result<Status, FmiError> {
    only_structural(inst, structural, vrs, true, in_configuration)?;
    let mut ints = Vec::with_capacity(values.len());
    for (&vr, &v) in vrs.iter().zip(values) {
        ints.push(i32::try_from(v).map_err(|_| {
            FmiError::Invalid(format!(
                "value reference {vr} = {v} is beyond its declared max; nothing was changed"
            ))
        })?);
    }
    inst.set(vrs, &ints)
}

// ---------------------------------------------------------------------------------------------
// Float64 values with arrays.

/// The Real values an instance gives fmi3GetFloat64.
pub trait Reals {
    /// fmi2GetReal.
    fn scalars(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError>;
    /// The elements of array output `name`, row-major.
    fn array(&mut self, name: &str) -> Result<Vec<f64>, FmiError>;
    /// The independent variable `time` (s).
    fn time(&mut self) -> Result<f64, FmiError>;
}

impl Reals for dyn Component + '_ {
    fn scalars(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError> {
        self.get_real(vrs, out)
    }
    fn array(&mut self, name: &str) -> Result<Vec<f64>, FmiError> {
        self.array_values(name)
    }
    fn time(&mut self) -> Result<f64, FmiError> {
        self.independent_time(super::Api::GetReal)
    }
}

/// fmi3GetFloat64: scalars as fmi2GetReal gives them; with arrays or `time` among the
/// references, element by element in row-major order, the output written only once every
/// value is known and their number equals `values.len()`.
pub fn get_float64<R: Reals + ?Sized>(
    inst: &mut R,
    arrays: &[ArrayOutput],
    vrs: &[u32],
    values: &mut [f64],
) -> Result<Status, FmiError> {
    let array = |vr: u32| arrays.iter().find(|a| a.vr == vr);
    if !vrs.iter().any(|&vr| vr == TIME_VR || array(vr).is_some()) {
        equal_counts(vrs.len(), values.len())?;
        return inst.scalars(vrs, values);
    }
    let mut all = Vec::with_capacity(values.len().min(1 << 16));
    for &vr in vrs {
        match array(vr) {
            Some(a) => all.extend(inst.array(a.name)?),
            None if vr == TIME_VR => all.push(inst.time()?),
            None => {
                let mut one = [0.0];
                inst.scalars(&[vr], &mut one)?;
                all.push(one[0]);
            }
        }
    }
    if all.len() != values.len() {
        return Err(FmiError::Invalid(format!(
            "nValues = {}, but the variables have {} values (arrays follow the structural \
             parameters)",
            values.len(),
            all.len()
        )));
    }
    values.copy_from_slice(&all);
    Ok(Status::Ok)
}

/// fmi3SetFloat64: the independent variable is never set by fmi3Set* (FMI 3.0 §2.4.7.4).
pub fn not_time(vrs: &[u32]) -> Result<(), FmiError> {
    if vrs.contains(&TIME_VR) {
        Err(FmiError::Invalid(format!(
            "`time` (value reference {TIME_VR}) is the independent variable: it is set by \
             fmi3EnterInitializationMode, fmi3DoStep and fmi3SetTime, not by fmi3SetFloat64"
        )))
    } else {
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Partial derivatives.

/// fmi3GetAdjointDerivative: `sensitivity = seedᵀ·J` with `J = ∂unknowns/∂knowns`, one column
/// of J per known from `directional` (fmi2GetDirectionalDerivative: unknowns, knowns, seed,
/// result). A non-finite seed is refused; so is a non-finite result, before anything is
/// written.
pub fn adjoint(
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    sensitivity: &mut [f64],
    mut directional: impl FnMut(&[u32], &[u32], &[f64], &mut [f64]) -> Result<Status, FmiError>,
) -> Result<Status, FmiError> {
    equal_counts(unknowns.len(), seed.len())?;
    equal_counts(knowns.len(), sensitivity.len())?;
    if let Some(k) = seed.iter().position(|v| !v.is_finite()) {
        return Err(FmiError::Invalid(format!(
            "seed[{k}] = {} is not finite",
            seed[k]
        )));
    }
    let mut column = vec![0.0; unknowns.len()];
    let mut result = vec![0.0; knowns.len()];
    for (j, &known) in knowns.iter().enumerate() {
        directional(unknowns, &[known], &[1.0], &mut column)?;
        result[j] = column.iter().zip(seed).map(|(a, s)| a * s).sum();
    }
    if let Some(k) = result.iter().position(|v| !v.is_finite()) {
        return Err(FmiError::Invalid(format!(
            "sensitivity[{k}] = {} is not finite: the seed is too large for the partial \
             derivatives here",
            result[k]
        )));
    }
    sensitivity.copy_from_slice(&result);
    Ok(Status::Ok)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::Api;

    /// Two Real scalars (vr 1 = 10, vr 2 = 20), an array `a` (vr 50) of three elements, time
    /// 0.5; Integer parameters: vr 7 (structural, 16) and vr 8 (not structural, 3).
    #[derive(Default)]
    struct Fake {
        ints: Vec<(u32, i32)>,
        set_calls: usize,
    }

    const ARRAYS: &[ArrayOutput] = &[ArrayOutput {
        name: "a",
        vr: 50,
        unit: None,
        description: "",
        dims: &[],
        depends_like: "",
    }];

    impl Reals for Fake {
        fn scalars(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError> {
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = match vr {
                    1 => 10.0,
                    2 => 20.0,
                    _ => return Err(FmiError::BadValueReference(vr)),
                };
            }
            Ok(Status::Ok)
        }
        fn array(&mut self, name: &str) -> Result<Vec<f64>, FmiError> {
            assert_eq!(name, "a");
            Ok(vec![1.0, 2.0, 3.0])
        }
        fn time(&mut self) -> Result<f64, FmiError> {
            Ok(0.5)
        }
    }

    impl Integers for Fake {
        fn parameter(&self, vr: u32) -> Result<i32, FmiError> {
            match vr {
                7 => Ok(self.value(7).unwrap_or(16)),
                8 => Ok(3),
                1 => Err(FmiError::WrongType {
                    name: "x",
                    vr,
                    actual: Kind::Real,
                    expected: Kind::Integer,
                }),
                _ => Err(FmiError::BadValueReference(vr)),
            }
        }
        fn get(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = self.parameter(vr)? + 100;
            }
            Ok(Status::Ok)
        }
        fn set(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
            self.set_calls += 1;
            self.ints
                .extend(vrs.iter().copied().zip(values.iter().copied()));
            Ok(Status::Ok)
        }
    }

    impl Fake {
        fn value(&self, vr: u32) -> Option<i32> {
            self.ints.iter().rev().find(|(v, _)| *v == vr).map(|p| p.1)
        }
    }

    #[test]
    fn configuration_mode_admits_only_its_functions() {
        for name in IN_CONFIGURATION {
            assert!(allowed_in(Phase::ConfigurationMode, name));
        }
        for name in ["fmi3SetInt32", "fmi3EnterConfigurationMode", "fmi3DoStep"] {
            assert!(!allowed_in(Phase::ConfigurationMode, name), "{name}");
            assert!(allowed_in(Phase::Instantiated, name), "{name}");
        }
        // The machine: entered from Instantiated only, left to Instantiated only.
        assert_eq!(
            Api::EnterConfigurationMode.allowed(),
            &[Phase::Instantiated]
        );
        assert_eq!(
            Api::ExitConfigurationMode.allowed(),
            &[Phase::ConfigurationMode]
        );
        assert!(Api::Reset.allowed().contains(&Phase::ConfigurationMode));
        assert!(!Api::GetReal.allowed().contains(&Phase::ConfigurationMode));
        assert!(!Api::DoStep.allowed().contains(&Phase::ConfigurationMode));
        // Never saved: an FMU state cannot be taken in Configuration Mode.
        assert!(!Api::GetFMUstate
            .allowed()
            .contains(&Phase::ConfigurationMode));
        assert_eq!(Phase::from_code(Phase::ConfigurationMode.code()), None);
        assert_eq!(Phase::ConfigurationMode.to_string(), "ConfigurationMode");
    }

    #[test]
    fn messages_speak_fmi3() {
        let e = FmiError::WrongType {
            name: "n_elements",
            vr: 7,
            actual: Kind::Integer,
            expected: Kind::Real,
        };
        assert_eq!(
            message("fmi3GetFloat64", &[7], &e),
            "fmi3GetFloat64: variable `n_elements` (value reference 7) is of type UInt64, not Float64"
        );
        assert_eq!(
            message("fmi3GetFloat64", &[], &e),
            "fmi3GetFloat64: variable `n_elements` (value reference 7) is of type Int32, not Float64"
        );
        let e = FmiError::IllegalCall {
            api: Api::SetInteger,
            phase: Phase::ConfigurationMode,
        };
        assert_eq!(
            message("fmi3SetInt32", &[], &e),
            "Illegal call sequence: fmi3SetInt32 called in state ConfigurationMode"
        );
        assert_eq!(
            message("fmi3SetInt32", &[], &FmiError::Null("values")),
            "fmi3SetInt32: argument `values` must not be NULL"
        );
    }

    #[test]
    fn float64_flattens_arrays_and_time_in_order() {
        let mut fake = Fake::default();
        let mut values = [0.0; 6];
        get_float64(&mut fake, ARRAYS, &[2, 50, TIME_VR, 1], &mut values).unwrap();
        assert_eq!(values, [20.0, 1.0, 2.0, 3.0, 0.5, 10.0]);
        // Scalars only: one value per reference.
        let mut two = [0.0; 2];
        get_float64(&mut fake, ARRAYS, &[1, 2], &mut two).unwrap();
        assert_eq!(two, [10.0, 20.0]);
        let e = get_float64(&mut fake, ARRAYS, &[1, 2], &mut values).unwrap_err();
        assert!(
            e.to_string().contains("nValues = 6, but the 2 variables"),
            "{e}"
        );
        // A wrong count with an array: nothing written.
        let mut four = [-1.0; 4];
        let e = get_float64(&mut fake, ARRAYS, &[50, 2, 1], &mut four).unwrap_err();
        assert!(
            e.to_string()
                .contains("nValues = 4, but the variables have 5 values"),
            "{e}"
        );
        assert_eq!(four, [-1.0; 4]);
        // An unknown reference beside an array: refused, nothing written.
        let e = get_float64(&mut fake, ARRAYS, &[50, 9], &mut four).unwrap_err();
        assert_eq!(e, FmiError::BadValueReference(9));
        assert_eq!(four, [-1.0; 4]);
        assert!(not_time(&[1, TIME_VR]).is_err());
        assert!(not_time(&[1, 2]).is_ok());
    }

    #[test]
    fn structural_parameters_are_uint64_and_set_in_configuration_mode_only() {
        let mut fake = Fake::default();
        let s = [7];
        // Outside Configuration Mode: refused, nothing set.
        let e = set_uint64(&mut fake, &s, false, &[7], &[24]).unwrap_err();
        assert!(
            e.to_string().contains("set it in Configuration Mode"),
            "{e}"
        );
        assert_eq!(fake.set_calls, 0);
        // In it: set, and read back as set so far.
        set_uint64(&mut fake, &s, true, &[7], &[24]).unwrap();
        let mut v = [0u64];
        get_uint64(&mut fake, &s, true, &[7], &mut v).unwrap();
        assert_eq!(v, [24]);
        // Outside it, read as fmi2GetInteger reads.
        get_uint64(&mut fake, &s, false, &[7], &mut v).unwrap();
        assert_eq!(v, [124]);
        // Beyond i32: refused, not clipped.
        let e = set_uint64(&mut fake, &s, true, &[7], &[1 << 40]).unwrap_err();
        assert!(e.to_string().contains("beyond its declared max"), "{e}");
        assert_eq!(fake.set_calls, 1);
        // Only structural parameters are UInt64; the table names the others' types.
        let e = get_uint64(&mut fake, &s, true, &[8], &mut v).unwrap_err();
        assert_eq!(
            e.to_string(),
            "value reference 8 is of type Int32, not UInt64"
        );
        let e = set_uint64(&mut fake, &s, true, &[1], &[1]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "variable `x` (value reference 1) is of type Float64, not UInt64"
        );
        let e = get_uint64(&mut fake, &s, true, &[9], &mut v).unwrap_err();
        assert_eq!(e, FmiError::BadValueReference(9));
        // And an Int32 call refuses them.
        assert!(not_structural(&s, &[8, 7], "fmi3GetUInt64")
            .unwrap_err()
            .to_string()
            .contains("use fmi3GetUInt64"));
        assert!(not_structural(&s, &[8], "fmi3GetUInt64").is_ok());
    }

    #[test]
    fn adjoint_is_the_transposed_product_of_directional_derivatives() {
        // J = [[1, 2, 3], [4, 5, 6]]: unknowns 10, 11; knowns 0, 1, 2.
        let j = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]];
        let directional = |u: &[u32], k: &[u32], s: &[f64], out: &mut [f64]| {
            for (o, &ui) in out.iter_mut().zip(u) {
                *o = k
                    .iter()
                    .zip(s)
                    .map(|(&kj, sj)| j[(ui - 10) as usize][kj as usize] * sj)
                    .sum();
            }
            Ok(Status::Ok)
        };
        let mut out = [0.0; 3];
        adjoint(&[10, 11], &[0, 1, 2], &[1.0, -2.0], &mut out, directional).unwrap();
        assert_eq!(out, [1.0 - 8.0, 2.0 - 10.0, 3.0 - 12.0]);
        // Counts: nSeed = nUnknowns, nSensitivity = nKnowns.
        assert!(adjoint(&[10, 11], &[0], &[1.0], &mut out[..1], directional).is_err());
        assert!(adjoint(&[10], &[0, 1], &[1.0], &mut out, directional).is_err());
        // A non-finite seed, and a product that overflows: refused, nothing written.
        let mut out = [7.0; 2];
        let e = adjoint(&[10], &[0, 1], &[f64::NAN], &mut out, directional).unwrap_err();
        assert!(e.to_string().contains("seed[0] = NaN is not finite"), "{e}");
        let e = adjoint(
            &[10, 11],
            &[0, 1],
            &[f64::MAX, f64::MAX],
            &mut out,
            directional,
        )
        .unwrap_err();
        assert!(e.to_string().contains("sensitivity[0] = inf"), "{e}");
        assert_eq!(out, [7.0; 2]);
    }
}
