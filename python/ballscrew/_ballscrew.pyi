"""Type stubs of the extension module ``ballscrew._ballscrew`` (re-exported by ``ballscrew``).

SI units throughout; names as in docs/model.md. Every result is a plain ``dict``; arrays are numpy
``float64`` unless said otherwise.
"""

from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Number = Union[int, float]
#: ``progress(done, total)``, called from the calling thread about every 50 ms; ``total`` is
#: 0 where the amount of work is not known in advance (continuation). Raising ends the call.
Progress = Callable[[int, int], Any]
#: An input: a constant, an array with one value per output time, or a callable of time.
InputValue = Union[Number, npt.ArrayLike, Callable[[float], Number]]

STATE_NAMES: list[str]
"""The ten states in order: x, y, z, phi_x, phi_y, v_x, v_y, v_z, w_x, w_y."""
INPUT_NAMES: list[str]
"""The five inputs: F_x, F_y, F_z (N), M_x, M_y (N·m)."""
OUTPUT_NAMES: list[str]
"""The outputs besides the states: F_Nx … M_Ny, n_contact, Q_max, p_max."""
DRIVE_STATE_NAMES: list[str]
"""The feed drive's 16 states in order: x, y, z, phi_x, phi_y, phi_s, phi_m, z_t, then their
rates v_x, v_y, v_z, w_x, w_y, w_s, w_m, v_t."""
DRIVE_INPUT_NAMES: list[str]
"""The feed drive's seven inputs: F_x, F_y, F_z (N), M_x, M_y (N·m) on the shaft, T_m (N·m,
motor torque on the rotor), F_t (N, force on the table)."""
DRIVE_OUTPUT_NAMES: list[str]
"""The feed drive's outputs besides the states: F_Nx … M_Ny, n_contact, Q_max, p_max, T_c
(coupling torque on the screw), F_a (axial contact force on the table), a_t, alpha_m (the
table's and the rotor's accelerations), u (the shaft's axial displacement relative to the nut
along the helix)."""
MAX_SAMPLES: int
"""Most rows (samples) one call returns."""
GIT_COMMIT: str
"""The commit the library was built from."""

def parameters() -> list[dict[str, Any]]:
    """Every parameter: name, kind ("real", "integer", "boolean"), default, unit, range,
    tunable, description."""

def drive_parameters() -> list[dict[str, Any]]:
    """Every parameter of the feed drive (the ball screw's and the drive's own), as
    ``parameters()`` lists them."""

def float_text(values: Sequence[float], exponent: bool = True) -> list[str]:
    """Each value as the command writes it: shortest round-trip digits, ``1.5e-7`` style
    with ``exponent`` (its ``{:e}`` columns), else plain decimals (``9000``, ``0.25``: its
    swept values). For files identical to the command's."""

class Model:
    """The rig model of docs/model.md.

    ``Model(**params)`` takes every parameter by its contract name (SI), e.g.
    ``Model(exc_F0=6000.0, exc_omega=9800.0)``. An unknown name, a value outside the
    parameter's range (the range the FMU declares), a non-whole integer or a value that is not
    a number raises ``ValueError`` naming the parameter, its value and its range; so do
    parameters that admit no model (no stable static equilibrium, the ball does not fit).
    """

    def __init__(self, **params: Union[Number, bool]) -> None: ...
    def replace(self, **params: Union[Number, bool]) -> "Model":
        """A copy with some parameters changed (checked as in the constructor)."""
    @property
    def params(self) -> dict[str, Union[float, int, bool]]:
        """Every parameter by name, as set."""
    def calculated(self) -> dict[str, float]:
        """The calculated parameters: A, K, z_p, c_r, c_a, c_phi_x, c_phi_y, M_hold and
        f_nat_1 … f_nat_5 (Hz)."""
    def equilibrium(self) -> FloatArray:
        """The static equilibrium as a state of ten numbers (velocities zero)."""
    def modes(self) -> dict[str, FloatArray]:
        """``frequencies``: the five undamped natural frequencies (Hz, ascending);
        ``shapes``: 5 × 5, row i the mass-normalised mode of frequency i (columns x, y, z,
        phi_x, phi_y); ``equilibrium``: the five coordinates there."""
    def simulate(
        self,
        t_end: float,
        dt_out: float,
        inputs: Optional[Mapping[str, InputValue]] = None,
        progress: Optional[Progress] = None,
    ) -> dict[str, npt.NDArray[Any]]:
        """A time simulation from t = 0, as an FMU host stepping by ``dt_out`` runs it
        (bit for bit the FMU's outputs for the same parameters and inputs).

        The output times are t_k = k·dt_out, k = 0 … n with n = t_end/dt_out (a whole
        number, to 1e-9). ``inputs`` maps an input name (``F_x`` … ``M_y``, others are 0) to
        a constant, an array of n + 1 values (value k at t_k) or a callable ``f(t)`` (called
        once at each t_k, before the run). Input value k is held over [t_k, t_{k+1}), as a
        host sets an input before each step. Returns ``time`` and every state and output by
        name (n + 1 values each; ``n_contact`` as int32).
        """
    def response(
        self,
        transient_periods: int = 300,
        transient_time: float = 0.0,
        periods: int = 100,
        samples_per_period: int = 64,
    ) -> dict[str, Any]:
        """The run of ``ballscrew simulate`` (needs exc_omega > 0): a transient of
        max(transient_periods, ⌈transient_time·ω/2π⌉) whole forcing periods, then
        ``periods`` periods sampled ``samples_per_period`` times each. Returns the columns of
        its CSV (``time``, the states, the outputs), ``poincare`` (periods × 10, the state
        at each period end), ``transient_periods`` and ``omega``."""
    def orbit(
        self,
        period: int = 1,
        transient_periods: Optional[int] = None,
        tol: Optional[float] = None,
        max_iter: int = 20,
        restarts: int = 3,
        samples_per_period: int = 64,
        start: Optional[npt.ArrayLike] = None,
        check: bool = True,
    ) -> dict[str, Any]:
        """A periodic orbit of ``period`` forcing periods by Newton shooting from ``start``
        (default: the equilibrium) after ``transient_periods`` periods (default: the command's
        rule, 5 slowest decay times of the linearised model). When the orbit is unstable and
        ``check`` is true, a brute-force run looks for the attracting motion, as ``ballscrew
        orbit`` does: ``attracting``, ``found_by``, ``motion``, ``verdict``,
        ``transient_periods``, ``decay_time``. Otherwise with the options of
        ``ballscrew orbit`` (``tol`` default 100·rel_tol). The fields of ``orbit --json``:
        ``converged``, ``period``, ``iterations``, ``residual``, ``state`` (10),
        ``floquet_multipliers`` (complex128, largest modulus first), ``max_abs_multiplier``,
        ``stable``, ``amplitude`` and ``rms`` (dicts x … phi_y), and ``work``. An orbit
        that did not converge is returned with ``converged`` False."""
    def all_orbits(
        self,
        *,
        period: int = 1,
        transient_periods: Optional[int] = None,
        transient_time: Optional[float] = None,
        tol: Optional[float] = None,
        max_iter: int = 20,
        samples_per_period: int = 64,
        sweep_steps: int = 10,
        sweep_span: float = 0.1,
        random: int = 8,
        box_size: float = 2.0,
        rng_seed: int = 1,
    ) -> dict[str, Any]:
        """Every periodic orbit of ``period`` forcing periods that a set of start states
        reaches at this operating point, as ``ballscrew orbit --all`` finds them (needs
        exc_omega > 0). Newton (one attempt per seed, in parallel) from: rest after the
        transient (``transient_periods``, else ``transient_time`` seconds, else the command's
        rule of 5 slowest decay times) and after 20 periods; the end states of an up sweep
        from (1 − ``sweep_span``)·ω and a down sweep from (1 + ``sweep_span``)·ω, ``sweep_steps``
        steps each (0: none), by brute force and with the orbit tracked by Newton; ``random``
        states in the box q_eq ± ``box_size``·A (splitmix64 seeded by ``rng_seed``); and the
        mirror images of every orbit found. ``tol`` defaults to 100·rel_tol. Returns the keys
        of ``orbit --all --json``: ``orbits`` (a list by increasing amplitude, each with the
        fields of :meth:`orbit`'s orbit and ``found_from``, the seeds that reached it),
        ``seeds``, ``not_converged`` and ``rhs_evaluations``. Options outside the command's
        ranges raise ``ValueError`` with the library's message (sweep steps <= 1000, span in
        (0, 1), random starts <= 10000, box size in (0, 100])."""

class DriveModel:
    """The feed drive BallScrewDrive of docs/model.md ("The feed drive"): a motor turns the
    screw through a torsional coupling, a fixed bearing holds the shaft axially, the nut
    carries a table on guideways; the contact is the ball screw's.

    ``DriveModel(**params)`` takes every parameter of BallScrewDrive.fmu by its contract name
    (SI), e.g. ``DriveModel(m_t=160.0, k_c=2.2e4, F_preload=2200.0)``, and refuses
    (``ValueError`` naming the parameter, its value and its range) exactly what the FMU refuses
    to instantiate: a name it does not have, a value outside the declared range, parameters
    that admit no drive, an RK4 ``step_size`` beyond the stability limit of the fastest mode.
    """

    def __init__(self, **params: Union[Number, bool]) -> None: ...
    def replace(self, **params: Union[Number, bool]) -> "DriveModel":
        """A copy with some parameters changed (checked as in the constructor)."""
    @property
    def params(self) -> dict[str, Union[float, int, bool]]:
        """Every parameter by name, as set."""
    def calculated(self) -> dict[str, float]:
        """The FMU's calculated parameters: A, K, z_p, c_r, c_a, c_phi_x, c_phi_y, M_hold,
        f_nat_1 … f_nat_7 (Hz, phi_m held), k_axial (N/m), p (m/rad); and the contact's axial
        stiffness statically condensed (``k_contact``) and plain dF_Nz/du
        (``k_contact_plain``), N/m."""
    def equilibrium(
        self, F_t: Optional[float] = None, shaft: Optional[npt.ArrayLike] = None
    ) -> FloatArray:
        """The static equilibrium with phi_m held at phi_m_start as a state of 16 numbers
        (rates zero): without arguments the FMU's start state (start_at_equilibrium); under a
        constant table force ``F_t`` (N) and shaft loads ``shaft`` (F_x, F_y, F_z, M_x, M_y),
        solved anew (the motor then holds T_m = -p·F_t; needs k_b > 0 and k_c > 0)."""
    def modes(self) -> dict[str, Any]:
        """With phi_m held: ``frequencies`` (7, Hz ascending, f_nat_1 … f_nat_7), ``shapes``
        (7 × 7, row i the mass-normalised mode of frequency i over ``coordinates`` x, y, z,
        phi_x, phi_y, phi_s, z_t), ``energy_shares`` (7 × 7, each coordinate's share of the
        mode's kinetic energy), ``table_mode`` (index of the mode most in z_t) and
        ``table_share``, ``k_axial`` (N/m), ``equilibrium`` (8 coordinates)."""
    def simulate(
        self,
        t_end: float,
        dt_out: float,
        inputs: Optional[Mapping[str, InputValue]] = None,
        progress: Optional[Progress] = None,
    ) -> dict[str, npt.NDArray[Any]]:
        """A time simulation from t = 0, as a host stepping BallScrewDrive.fmu by ``dt_out``
        runs it (bit for bit the FMU's outputs). Output times t_k = k·dt_out; ``inputs`` maps
        an input name (``T_m``, ``F_t``, ``F_x`` … ``M_y``; others 0) to a constant, an array
        of n + 1 values or a callable ``f(t)``; value k is held over [t_k, t_{k+1}). Inputs
        beyond the FMU's range (|F| <= 1e9 N, |M|, |T_m| <= 1e8 N·m) raise ValueError.
        Returns ``time`` and every state and output by name; ``a_t`` and ``alpha_m`` at t_k
        are those after the step ending at t_k (at t_0: with the inputs of t_0), as the host
        reads them. A step the FMU's doStep would refuse (its work bound, a non-finite state)
        raises RuntimeError."""
    def stiffness(
        self,
        forces: Optional[npt.ArrayLike] = None,
        *,
        f_max: float = 8000.0,
        points: int = 161,
    ) -> dict[str, npt.NDArray[Any]]:
        """Static stiffness of the table with phi_m held at each table force (default
        ``points`` forces from 0 to ``f_max``), as ``ballscrew drive stiffness``: ``F_t``,
        ``deflection`` (m), ``k_tangent`` (N/m), ``n_contact`` (int64), ``Q_max`` (N)."""
    def frf(
        self,
        f: Optional[npt.ArrayLike] = None,
        *,
        f_min: float = 20.0,
        f_max: float = 1500.0,
        points: int = 2000,
    ) -> dict[str, Any]:
        """The compliance FRFs of ``ballscrew drive frf`` at ``f_Hz`` (``f``, or ``points``
        log-spaced from ``f_min`` to ``f_max``): ``held`` z_t/F_t (m/N, phi_m held) and
        ``torque_to_table`` z_t/T_m (m/(N·m), motor free), complex128, their moduli as the
        command writes them (``held_abs``, ``torque_to_table_abs``), ``peak_Hz`` and
        ``peak_m_per_N`` of the held one, ``table_mode_Hz``."""
    def closed_loop_compliance(
        self,
        f: npt.ArrayLike,
        *,
        motor: Optional[Mapping[str, Union[Number, bool]]] = None,
        feedback: str = "full-closed",
        force: float = 200.0,
        settle: float = 0.15,
        periods: Optional[int] = None,
        progress: Optional[Progress] = None,
    ) -> dict[str, FloatArray]:
        """The table's compliance z_t/F_t in closed loop (m/N) at each frequency ``f`` (Hz),
        by simulation as ``ballscrew drive frf --closed-loop-points`` computes it: the servo
        motor (``motor`` parameters by name) and the axis controller holding the target
        ("full-closed": the table's scale, or "semi-closed": the motor's encoder), a table
        force ``force``·sin(2π f t), the amplitude of z_t over ``periods`` periods (default
        max(4, ⌈0.05·f⌉)) after ``settle`` s by a sine fit. ``f_Hz``, ``compliance``."""
    def move(
        self,
        time: float = 0.5,
        *,
        F_t: float = 0.0,
        motor: Optional[Mapping[str, Union[Number, bool]]] = None,
        axis: Optional[Mapping[str, Union[Number, bool]]] = None,
        progress: Optional[Progress] = None,
    ) -> dict[str, npt.NDArray[Any]]:
        """A point-to-point move in closed loop with ServoMotor and FeedAxisController (their
        parameters by name in ``motor`` and ``axis``; the axis's ``lead`` defaults to the
        drive's), from the equilibrium under a constant table force ``F_t``, as ``ballscrew
        drive move``: the columns of its move.csv, ``t``, ``z_ref``, ``z_t``, ``e_pos``,
        ``v_t``, ``w_m``, ``i_cmd``, ``i``, ``T_m``, ``F_a``, ``n_contact``."""

def spectrum3d(
    model: Optional[Model] = None,
    from_: float = ...,
    to: float = ...,
    points: int = 100,
    *,
    param: str = "exc_omega",
    mode: str = "fresh",
    coord: str = "z",
    samples_per_period: int = 32,
    fmax_hz: float = 0.0,
    window: str = "rect",
    transient_periods: int = 300,
    transient_time: float = 0.0,
    periods: int = 100,
    shard: Optional[Tuple[int, int]] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """The amplitude spectrum of state ``coord`` at each point of a sweep (``ballscrew
    spectrum3d``), window "rect" or "hann", bins up to ``fmax_hz`` (0: Nyquist): the columns
    of its CSV (``param``, ``freq_hz``, ``amplitude``), and ``spectra``, one record per point
    (``value``, ``freq_hz``, ``amplitude``)."""

def bifurcation(
    model: Optional[Model] = None,
    from_: float = ...,
    to: float = ...,
    points: int = 100,
    *,
    param: str = "exc_omega",
    mode: str = "fresh",
    transient_periods: int = 300,
    transient_time: float = 0.0,
    periods: int = 100,
    shard: Optional[Tuple[int, int]] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """Poincaré samples of the states over a sweep of ``param`` (``ballscrew bifurcation``):
    ``points`` values from ``from_`` to ``to``; mode "fresh" (every point from the
    equilibrium, in parallel), "up" or "down" (each point from its neighbour's last state).
    ``shard=(k, n)`` runs block k of n (``--shard K/N``). Returns the columns of its CSV
    (``param``, ``sample``, x … w_y: one row per sample), ``values`` (the swept values),
    ``poincare`` (points × periods × 10) and ``name``."""

def frf(
    model: Optional[Model] = None,
    from_: float = ...,
    to: float = ...,
    points: int = 100,
    *,
    method: str = "brute",
    seeds: Optional[int] = None,
    sweep_points: int = 0,
    transient_periods: int = 300,
    transient_time: float = 0.0,
    periods: int = 100,
    samples_per_period: int = 32,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """The RMS amplitude-frequency curve over ω (``ballscrew frf``). "brute": sweeps up and
    down (``direction`` "up"/"down"); "continuation": the period-1 branch from ``from_``
    (``direction`` "stable"/"unstable"), with ``seeds=N`` the stable branches over the range
    (``sweep_points=K``: seeded from brute-force sweeps up and down of K points too).
    Columns ``direction`` (list of str), ``exc_omega``, ``rms_x`` … ``rms_phi_y``."""

def classify(
    model: Optional[Model] = None,
    from_: float = ...,
    to: float = ...,
    points: int = 100,
    *,
    param: str = "exc_omega",
    mode: str = "fresh",
    transient_periods: int = 300,
    transient_time: float = 0.0,
    periods: int = 100,
    tol: float = 1e-4,
    max_period: int = 16,
    lyapunov_periods: int = 200,
    lyapunov_threshold: float = 0.01,
    shard: Optional[Tuple[int, int]] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """The motion type at each point of a sweep (``ballscrew classify``): columns ``param``,
    ``motion`` (list of "period-n", "quasi-periodic", "chaotic", "aperiodic"), ``period``
    (int64, 0 where not periodic), ``lyapunov_per_s`` (NaN where not computed),
    ``amplitude_m``, ``drift``."""

def lyapunov(
    model: Optional[Model] = None,
    *,
    periods: int = 200,
    transient_periods: int = 300,
    transient_time: float = 0.0,
    sampled_periods: int = 100,
    progress: Optional[Progress] = None,
) -> dict[str, float]:
    """The largest Lyapunov exponent at one operating point as ``classify`` computes it:
    ``lyapunov_per_s`` (1/s), ``nepers_per_period`` and ``amplitude_m`` (the Poincaré
    amplitude that scales the separation)."""

def map(
    model: Optional[Model] = None,
    x: Tuple[str, float, float, int] = ...,
    y: Tuple[str, float, float, int] = ...,
    *,
    transient_periods: int = 300,
    transient_time: float = 0.0,
    periods: int = 100,
    tol: float = 1e-4,
    max_period: int = 16,
    lyapunov_periods: int = 200,
    lyapunov_threshold: float = 0.01,
    shard: Optional[Tuple[int, int]] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """Motion type and amplitude on a grid of two parameters (``ballscrew map``), each axis
    ``(name, from, to, points)``. Columns ``point``, ``ix``, ``iy``, the two parameter names,
    ``motion``, ``period``, ``lyapunov_per_s``, ``amplitude_m``, ``drift``; ``x_name``,
    ``y_name``."""

def continue_branch(
    model: Optional[Model] = None,
    from_: float = ...,
    to: float = ...,
    *,
    param: str = "exc_omega",
    step: float = 0.01,
    max_step: float = 0.05,
    min_step: float = 1e-6,
    max_points: int = 5000,
    locate_tol: float = 1e-6,
    stop_unstable: Optional[float] = None,
    seeds: Optional[int] = None,
    seed_transient: Optional[float] = None,
    sweep_points: int = 0,
    locate: str = "all",
    detect: bool = True,
    window_check: bool = True,
    switch: bool = False,
    period: int = 1,
    transient_periods: int = 20,
    tol: Optional[float] = None,
    max_iter: int = 20,
    restarts: int = 3,
    samples_per_period: int = 64,
    start: Optional[npt.ArrayLike] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]:
    """A branch of periodic orbits by pseudo-arclength continuation (``ballscrew continue``),
    or with ``seeds=N`` the stable branches over [from_, to] by the multi-start search
    (``--seeds N``; ``sweep_points=K``, ``--sweep-points K``, also from the end states of
    brute-force sweeps up and down of K points). The points as the columns of ``continue --out``: ``param``,
    ``arclength``, ``stable`` (bool), ``max_abs_multiplier``, ``amp_x`` … ``amp_phi_y``,
    ``rms_x`` … ``rms_phi_y``, x … w_y, and ``state`` (points × 10) and ``branch`` (the run
    of each point). ``branches``: one record per run (period, points, stop, joined, rhs);
    ``bifurcations``: the records of ``--bifurcations`` (type, param, period, located, state,
    multipliers) with their ``branch`` and ``orbit``; ``seeds``: (parameter, outcome) pairs
    with ``seeds=N``. ``switch=True`` (``--switch``) adds the period-2n branch started next to
    the first period doubling of the branch and continued within [from_, to]; ``switch`` says
    "continued", or why there is no such branch (None without ``switch``)."""
