#!/usr/bin/env python3
"""Writes tests/tables/{puma560,ur5,so100}_calibrated.toml: robots/{robot}.toml with every
theta and alpha moved by up to ~1e-3 rad (0.06 deg) and every a and d by up to 0.5 mm,
fixed offsets (a calibrated robot's table; checked by tests/ik_calibrated.rs)."""
import pathlib, random, re

root = pathlib.Path(__file__).resolve().parents[2]
for robot in ["puma560", "ur5", "so100"]:
    rng = random.Random(robot)
    text = (root / "robots" / f"{robot}.toml").read_text()
    # 0.06 deg in the file's own angle unit.
    angle = 0.06 if 'angle = "deg"' in text else 0.06 * 3.141592653589793 / 180
    lines = [f"# robots/{robot}.toml calibrated: every theta, alpha moved by up to 0.06 deg and every a, d",
             "# by up to 0.5 mm; written by tests/tables/calibrate.py, checked by tests/ik_calibrated.rs.", ""]
    for line in text.splitlines():
        m = re.match(r"^(theta|alpha|a|d) = (-?[0-9.e-]+)$", line)
        if m:
            key, x = m.group(1), float(m.group(2))
            if key in ("theta", "alpha"):
                x += rng.uniform(-angle, angle)
            else:
                x += rng.uniform(-0.0005, 0.0005)
            line = f"{key} = {x!r}"
        elif line.startswith("name = ") and "name" not in "".join(lines[3:]):
            line = line[:-1] + ' calibrated"'
        if line.startswith("#"):
            continue
        lines.append(line)
    (root / "tests" / "tables" / f"{robot}_calibrated.toml").write_text("\n".join(lines).lstrip("\n") + "\n")
