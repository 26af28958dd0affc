"""The feed drive's system (systems/feed_drive.ssd: FeedAxisController -> ServoMotor ->
BallScrewDrive, the drive train's motion fed back) in the three co-simulation masters: the
fmpy master of system_master.py, libcosim, and, from the package target/system/feed_drive.ssp
(`cargo xtask system`), Ecos. Prints the move's end, its settling and peaks and how far the
masters differ; with --out writes feed_drive.csv and feed_drive.svg.

    python tools/feed_drive_master.py systems/feed_drive.ssd --ssp target/system/feed_drive.ssp --out target/system
    python tools/feed_drive_master.py systems/feed_drive.ssd --master libcosim      (one run, for timing)
"""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import system_master as sm  # noqa: E402

#: The name of the .ssd's parameter set (Ecos applies it only when named).
PARAMETER_SET = "axis"

#: Signals recorded by every master (all Real, none with direct feedthrough).
SIGNALS = [
    "BallScrewDrive.z_t",
    "BallScrewDrive.v_t",
    "BallScrewDrive.w_m",
    "BallScrewDrive.w_s",
    "BallScrewDrive.F_a",
    "FeedAxisController.z_ref",
    "FeedAxisController.v_ref",
    "FeedAxisController.e_pos",
    "FeedAxisController.i_cmd",
    "ServoMotor.T_m",
    "ServoMotor.i",
    "ServoMotor.u",
]

MASTERS = ("fmpy", "libcosim", "ecos")


def run_master(master: str, path: str, signals: list[str] = SIGNALS, parameter_set: str | None = PARAMETER_SET):
    """The system of `path` (.ssd, or .ssp; Ecos needs the .ssp) in one master, with the .ssd's
    step and stop time; rows at t_1 … t_N (fmpy's row 0 dropped, as the others have none)."""
    if master == "fmpy":
        return {k: v[1:] for k, v in sm.run(path, record=signals).items()}
    if master == "libcosim":
        return sm.run_libcosim(path, signals)
    if master == "ecos":
        return sm.run_ecos(path, signals, parameter_set=parameter_set)
    raise ValueError(f"unknown master {master!r} (one of {', '.join(MASTERS)})")


def summary(res: dict, sysd) -> dict[str, float]:
    """The move's end and its settling, from one master's rows."""
    ctrl = sysd.components["FeedAxisController"].parameters
    target = ctrl["z_0"][1] + ctrl["distance"][1]
    t, z = res["time"], res["BallScrewDrive.z_t"]
    off = np.abs(z - target) > 1e-6
    settled = float(t[np.nonzero(off)[0][-1] + 1]) if off.any() and off.nonzero()[0][-1] + 1 < len(t) else float("nan")
    if not off.any():
        settled = float(t[0])
    return dict(
        target=target,
        end_error=float(z[-1] - target),
        settled_1um=settled,
        following_error_peak=float(np.max(np.abs(res["FeedAxisController.e_pos"]))),
        current_peak=float(np.max(np.abs(res["ServoMotor.i"]))),
        speed_peak=float(np.max(res["BallScrewDrive.v_t"])),
    )


def main(argv: list[str]) -> int:
    import argparse

    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description="Run the feed drive's .ssd in fmpy, libcosim and Ecos.")
    ap.add_argument("ssd", nargs="?", default=os.path.join(here, "..", "systems", "feed_drive.ssd"))
    ap.add_argument("--ssp", default=None, help="the .ssp package: also run it in libcosim and Ecos")
    ap.add_argument("--master", choices=MASTERS, default=None, help="run only this master once (on --ssp if given; Ecos needs it)")
    ap.add_argument("--out", default=None, help="folder for feed_drive.csv and feed_drive.svg")
    args = ap.parse_args(argv)
    sysd = sm.read_ssd(args.ssd)
    if args.master:
        path = args.ssp or args.ssd
        if args.master == "ecos" and args.ssp is None:
            ap.error("Ecos runs the .ssp: give --ssp")
        s = summary(run_master(args.master, path), sysd)
        print(f"{args.master}: z_t ends {1e6 * s['end_error']:+.4f} um from {1e3 * s['target']:g} mm")
        return 0
    res = run_master("fmpy", args.ssd)
    s = summary(res, sysd)
    print(f"fmpy master: {len(res['time'])} steps of {sysd.step} s to {sysd.stop_time} s")
    print(f"move to {1e3 * s['target']:g} mm: ends {1e6 * s['end_error']:+.4f} um off, within 1 um from {s['settled_1um']:.4f} s")
    print(f"peaks: following error {1e6 * s['following_error_peak']:.1f} um, current {s['current_peak']:.2f} A, table speed {s['speed_peak']:.4f} m/s")
    others = {"libcosim .ssd": run_master("libcosim", args.ssd)}
    if args.ssp:
        others["libcosim .ssp"] = run_master("libcosim", args.ssp)
        try:
            others["Ecos .ssp"] = run_master("ecos", args.ssp)
        except (ImportError, OSError) as e:  # ecospy missing, or its libtbb.so.12
            print(f"Ecos not run: {e}")
    for name, other in others.items():
        d = max(float(np.max(np.abs(other[k] - res[k])) / np.ptp(res[k])) for k in SIGNALS)
        print(f"{name} vs fmpy: largest difference {d:.3e} of a signal's span")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        csv = os.path.join(args.out, "feed_drive.csv")
        cols = ["time"] + SIGNALS
        np.savetxt(csv, np.column_stack([res[k] for k in cols]), delimiter=",", header=",".join(cols), comments="", fmt="%.10g")
        svg = os.path.join(args.out, "feed_drive.svg")
        t = res["time"]
        sm.write_svg(
            svg,
            [
                dict(x=t, series=[(1e3 * res["BallScrewDrive.z_t"], "#2c3e50", "table z_t (mm)"),
                                  (1e3 * res["FeedAxisController.z_ref"], "#999999", "reference z_ref (mm)")],
                     ylabel="position (mm)"),
                dict(x=t, series=[(1e6 * res["FeedAxisController.e_pos"], "#c0392b", "following error (um)")], ylabel="following error (um)"),
                dict(x=t, series=[(res["ServoMotor.i"], "#27ae60", "motor current i (A)")], ylabel="current (A)"),
            ],
            f"Feed drive ({os.path.basename(args.ssd)}): a {1e3 * s['target']:g} mm move",
        )
        print(f"wrote {csv} and {svg}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
