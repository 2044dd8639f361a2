#!/usr/bin/python3
"""Reads a `boomrt sim --candump` capture with python-can's candump log reader (a
third-party reader, Debian python3-can), decodes every frame with canmatrix against
the DBC (Debian python3-canmatrix) and checks the decoded joint positions and joint
commands against the run's run.csv: what the capture says went over the bus is what
the simulation logged. Every TipStatus state, refusal and path in the capture is
run.csv's tip_state, tip_refusal, tip_path in that period. With --tip (a run of tip set
points) the operator's frames are TipSetPoint instead of SetPoint.
usage: candump_check.py DBC CAPTURE RUN_CSV [--tip]     exit 0 ok, 1 mismatch or missing library
"""
import csv
import json
import os
import sys

JOINTS = {"Turntable": "turntable", "LowerBoom": "lower_boom", "UpperBoom": "upper_boom",
          "Extension": "extension", "Bucket": "bucket"}
# The lockstep capture's clock starts at 1 s (the simulated bus clock's t0).
T0_S = 1.0
SSI2_PGN = 0xF029


def main():
    tip = sys.argv[4:] == ["--tip"]
    if len(sys.argv) != 4 and not tip:
        print(__doc__)
        return 2
    try:
        import can
        import canmatrix
        import canmatrix.formats
    except ImportError as e:
        print("candump_check: FAILED: a required reference library is missing: %s" % e)
        return 1
    db = canmatrix.formats.loadp_flat(sys.argv[1])
    # The encoders' steps (summary.json, beside run.csv): a position on the bus is the
    # true one quantised, to within a step and the signal's 1e-6 resolution.
    summary = json.load(open(os.path.join(os.path.dirname(sys.argv[3]), "summary.json")))
    step = dict(zip(JOINTS.values(), summary["position_sensors"]["quantum"]))
    rows = {}
    with open(sys.argv[3]) as f:
        for row in csv.DictReader(f):
            rows[round(float(row["t_s"]) * 1e6)] = row
    failures = []
    counts = {}
    checked = 0
    for msg in can.CanutilsLogReader(sys.argv[2]):
        frame = db.frame_by_id(canmatrix.ArbitrationId(msg.arbitration_id, extended=msg.is_extended_id))
        if frame is None and msg.is_extended_id and (msg.arbitration_id >> 8) & 0x3FFFF == SSI2_PGN:
            counts["SSI2"] = counts.get("SSI2", 0) + 1  # standard J1939, not in boomrt's DBC (docs/can.md)
            continue
        if frame is None:
            failures.append("id 0x%X at %.6f: not in the DBC" % (msg.arbitration_id, msg.timestamp))
            continue
        counts[frame.name] = counts.get(frame.name, 0) + 1
        signals = {name: float(v.raw_value if hasattr(v, "raw_value") else v) for name, v in
                   ((n, s.phys_value) for n, s in frame.decode(bytes(msg.data)).items())}
        t_us = round((msg.timestamp - T0_S) * 1e6)
        row = rows.get(t_us)
        if row is None:
            continue
        if frame.name == "TipStatus0":
            # The operator has the sample with its last frame, in the same period (lockstep).
            for name, column in (("TipState", "tip_state"), ("TipRefusal", "tip_refusal"), ("TipPath", "tip_path")):
                checked += 1
                if row[column] == "" or signals[name] != float(row[column]):
                    failures.append("%s.%s at t = %.6f s: capture %r, run.csv %s %r" %
                                    (frame.name, name, t_us * 1e-6, signals[name], column, row[column]))
            continue
        if frame.name.startswith("JointPositions"):
            kind, column, unit_tol = "Position", "q_%s_", None
        elif frame.name.startswith("JointCommands"):
            kind, column, unit_tol = "Effort", "effort_cmd_%s_", 0.06  # 0.1 N m resolution
        else:
            continue
        for name, value in signals.items():
            if not name.endswith(kind):
                continue
            joint = JOINTS[name[: -len(kind)]]
            tol = unit_tol if unit_tol is not None else step[joint] + 1e-6
            key = next(k for k in row if k.startswith(column % joint))
            expected = float(row[key]) if row[key] != "" else None
            checked += 1
            if expected is None or abs(value - expected) > tol:
                failures.append("%s.%s at t = %.6f s: capture %r, run.csv %s %r" %
                                (frame.name, name, t_us * 1e-6, value, key, row[key]))
    for needed in ("JointPositions0", "JointCommands0", "JointEfforts0", "ControllerStatus", "WheelLoads",
                   "TipSetPoint0" if tip else "SetPoint0", "TipStatus0", "PayloadEstimate", "SSI2"):
        if counts.get(needed, 0) == 0:
            failures.append("no %s frame in the capture" % needed)
    if checked == 0:
        failures.append("no position or command checked against run.csv")
    for line in failures[:20]:
        print("candump_check: " + line)
    print("candump_check: %d frames (%s), %d values checked against run.csv, %d failures" %
          (sum(counts.values()), ", ".join("%s %d" % kv for kv in sorted(counts.items())), checked, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
