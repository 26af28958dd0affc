//! The FMI 2.0 co-simulation layer (model identifier `BallScrew`).
//!
//! - [`variables`]: the one variable table, source of the XML, the get/set dispatch, the
//!   serialized state's parameter block and the GUID.
//! - [`instance`]: the safe instance with its state machine; no `unsafe`, no C types.
//! - [`state`]: the portable serialized FMU state.
//! - [`xml`]: the modelDescription.xml.
//! - [`types`] and [`export`]: the C types and the `extern "C"` shims; the only `unsafe` code.

pub mod export;
pub mod instance;
pub mod state;
pub mod types;
pub mod variables;
pub mod xml;

use std::fmt::Write as _;
use std::sync::OnceLock;
use variables::VARIABLES;

/// The GUID: a 128-bit FNV-1a hash of the canonical text of the variable table, formatted
/// `{8-4-4-4-12}`. Any change to a name, reference, type, causality, variability, unit,
/// start value or description changes it.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let hash = fnv1a_128(canonical_table().as_bytes());
        let h = format!("{hash:032x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &h[0..8],
            &h[8..12],
            &h[12..16],
            &h[16..20],
            &h[20..32]
        )
    })
}

/// The text the GUID is computed from: one line per variable.
pub fn canonical_table() -> String {
    let mut s = String::from("BallScrew FMI 2.0 CoSimulation\n");
    for v in VARIABLES.iter() {
        let start = v.start().map(|x| format!("{x:?}")).unwrap_or_default();
        let _ = writeln!(
            s,
            "{}|{}|{}|{:?}|{:?}|{:?}|{}|{}|{}|{}",
            v.name,
            v.vr,
            xml::kind_name(v.kind()),
            v.causality,
            v.variability,
            v.initial,
            start,
            v.unit.unwrap_or(""),
            v.display_unit.unwrap_or(""),
            v.description
        );
    }
    s
}

/// 128-bit FNV-1a.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

/// The modelDescription.xml of the FMU, generated from the variable table.
pub fn model_description_xml() -> String {
    xml::model_description()
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// documentation/index.html: the equations, the variables (from the table), limits and the
/// deviations from the paper.
pub fn documentation_html() -> String {
    let mut rows = String::new();
    for v in VARIABLES.iter() {
        let start = v.start().map(|x| match x {
            variables::Value::Real(r) => xml::format_real(r),
            variables::Value::Integer(n) => n.to_string(),
            variables::Value::Boolean(b) => b.to_string(),
        });
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape_html(v.name),
            v.vr,
            xml::kind_name(v.kind()),
            xml::causality_name(v.causality),
            xml::variability_name(v.variability),
            escape_html(v.unit.unwrap_or("1")),
            start.unwrap_or_else(|| "&ndash;".into()),
            escape_html(v.description)
        );
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>BallScrew FMU</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:auto}} table{{border-collapse:collapse}} td,th{{border:1px solid #ccc;padding:2px 6px}} pre{{background:#f6f6f6;padding:6px}}</style>
</head>
<body>
<h1>BallScrew &mdash; FMI 2.0 co-simulation FMU</h1>
<p>{description}. Version {version}, GUID <code>{guid}</code>.</p>

<h2>Model</h2>
<p>The screw shaft moves relative to the nut: translations <code>x</code>, <code>y</code> (radial), <code>z</code> (axial)
and small rotations <code>phi_x</code>, <code>phi_y</code>; gravity acts along +x. Each of the two nut sections holds
<code>N_balls</code> balls. For ball k of a section (u = &minus;1, v = +1 for the left section, u = +1, v = &minus;1 for the right):</p>
<pre>r = A cos&alpha;0 + (x + u a phi_y) cos&theta; + (y &minus; u a phi_x) sin&theta;
s = v (A sin&alpha;0 + z_p) + z + (d_m/2)(phi_x sin&theta; &minus; phi_y cos&theta;)
&rho; = &radic;(r&sup2; + s&sup2;),  &delta; = max(&rho; &minus; A, 0),  Q = K &delta;^1.5,  cos&alpha; = r/&rho;,  sin&alpha; = s/&rho;</pre>
<p>The restoring loads are the gradient of the contact potential V = &Sigma; (2/5) K &delta;^2.5:</p>
<pre>F_Nx = &Sigma; Q cos&alpha; cos&theta;    F_Ny = &Sigma; Q cos&alpha; sin&theta;    F_Nz = &Sigma; Q sin&alpha;
M_Nx = &Sigma; Q (&minus;u a cos&alpha; + (d_m/2) sin&alpha;) sin&theta;
M_Ny = &Sigma; Q ( u a cos&alpha; &minus; (d_m/2) sin&alpha;) cos&theta;</pre>
<p>Equations of motion (F_x &hellip; M_y are the inputs, F0 = <code>exc_F0</code>, l = <code>exc_arm</code>, d&thetasym;/dt = <code>exc_omega</code>):</p>
<pre>m x''   + c_r x'   + F_Nx = m g + F_x + F0 sin&thetasym;
m y''   + c_r y'   + F_Ny =       F_y + F0 sin&thetasym;
m z''   + c_a z'   + F_Nz =       F_z + F0 sin&thetasym;
I_x phi_x'' + c_phi_x phi_x' + M_Nx = M_x + l F0 sin&thetasym;
I_y phi_y'' + c_phi_y phi_y' + M_Ny = M_y + l F0 sin&thetasym; + M_hold</pre>
<p><code>K</code> is the exact Hertz point-contact constant of the ball&ndash;screw and ball&ndash;nut contacts in series
(times <code>stiffness_factor</code>), <code>z_p</code> the axial offset giving <code>F_preload</code> per section,
c_r = 4&pi; zeta_r f_r m, c_a = 4&pi; zeta_a f_a m, c_phi = c_r I/m. <code>M_hold</code> holds the shaft at the tilt
<code>deflection_angle</code> from its free equilibrium; the run starts from that equilibrium at rest when
<code>start_at_equilibrium</code> is true. <code>f_nat_1</code>&hellip;<code>f_nat_5</code> are the undamped natural
frequencies linearised there.</p>

<h2>Co-simulation behaviour</h2>
<ul>
<li>Each fmi2DoStep integrates from the current communication point and lands on the next one exactly,
with RK4 (<code>solver</code> = 1, the largest step &le; <code>step_size</code> dividing the communication step) or the adaptive
Dormand&ndash;Prince 5(4) (<code>solver</code> = 2, tolerances <code>rel_tol</code>, <code>abs_tol</code>, step &le; <code>max_step</code>).
While all communication steps are equal, time is t_start + n&middot;h exactly.</li>
<li>Inputs set with fmi2SetRealInputDerivatives are extrapolated linearly inside a step.
Output derivatives (order 1): states from the equations of motion, loads as &part;F_N/&part;q &middot; dq/dt, Q_max and
p_max by a central difference along the velocity.</li>
<li>Tunable during the run: <code>exc_F0</code>, <code>exc_omega</code> (the excitation phase stays continuous),
<code>zeta_r</code>, <code>zeta_a</code>. All other parameters are fixed and refused after initialisation.</li>
<li>A failed integration returns fmi2Discard; fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the time kept.</li>
<li>The FMU state can be saved, restored and serialized (a versioned little-endian format with a CRC-32).</li>
<li>Directional derivatives are not provided: no output depends directly on an input.</li>
</ul>

<h2>Limits</h2>
<ul>
<li>Small rotations: |<code>deflection_angle</code>| &lt; 0.1 rad; the kinematics are linear in phi_x, phi_y.</li>
<li>A warning is logged once per run when <code>p_max</code> first exceeds <code>p_limit</code> (the static-rating criterion);
the Hertz solution itself has no limit but the material does.</li>
<li>Balls lose contact individually (&delta; = 0), so large loads or tilts unload part of a section; there is no
ball&ndash;ball contact, friction, or shaft elasticity.</li>
</ul>

<h2>Where this differs from the paper</h2>
<ol>
<li>The radial term carries A cos&alpha;0 (the paper omits it, which would make every &delta; negative at rest).</li>
<li>The contact angle is signed (s/&rho;) in every sum, so the loads are the gradient of one potential.</li>
<li>Rotational damping has its own, dimensionally correct coefficient c_phi = c_r I/m.</li>
<li>I_x, I_y are not in the paper; the default is a solid steel cylinder of the root diameter and the shaft mass.</li>
<li>K is not in the paper; here it is Hertz theory from the geometry. The linearised axial natural frequency is then
near 1.6 kHz, far above the paper's measured 102 Hz, a test-rig frequency that includes shaft and supports.
<code>stiffness_factor</code> scales K to match a measured frequency: this calibrates the contact stiffness to the
whole rig, it does not make the rig's other compliances part of the model.</li>
</ol>

<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        description = escape_html(xml_description()),
        version = env!("CARGO_PKG_VERSION"),
        guid = guid(),
        rows = rows
    )
}

fn xml_description() -> &'static str {
    "Nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw"
}
