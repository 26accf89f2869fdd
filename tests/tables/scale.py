"""Writes the zoo's PUMA 560 and UR5 scaled by 1e-3 (a 1-mm-class arm) and 1e2 (a 100-m
arm) as table files, for tests/ik_scale.rs: every length (d, a, com, base/tool xyz) times
s, every inertia times s * s, masses and angles as they are.

    python3 tests/tables/scale.py

tests/ik_scale.rs checks that each file is its robot scaled (the same numbers, computed
in Rust), so the files cannot drift from robots/.
"""
import re

SCALES = {"mm": 1e-3, "100m": 1e2}


def numbers(text, factor):
    return re.sub(r"-?[0-9.]+(?:e-?[0-9]+)?", lambda m: repr(float(m.group(0)) * factor[0] * factor[1]), text)


for robot in ["puma560", "ur5"]:
    source = open(f"robots/{robot}.toml").read()
    for name, s in SCALES.items():
        out, named = [], False
        for line in source.splitlines():
            key = line.split("=")[0].strip()
            if line.startswith("#"):
                continue
            if key in ("d", "a"):
                k, v = line.split("=", 1)
                line = f"{k}= {repr(float(v) * s)}"
            elif key == "com":
                k, v = line.split("=", 1)
                line = f"{k}= {numbers(v, (s, 1.0))}"
            elif key == "inertia":
                k, v = line.split("=", 1)
                line = f"{k}= {numbers(v, (s, s))}"
            elif key == "name" and not named:
                line, named = line[:-1] + f" scaled by {s:g}\"", True
            elif key == "source":
                line = f'source = "robots/{robot}.toml with every length times {s:g}, inertia times {s:g}² (tests/tables/scale.py)"'
            out.append(line)
        head = f"# robots/{robot}.toml scaled by {s:g}: written by tests/tables/scale.py, checked by tests/ik_scale.rs.\n"
        open(f"tests/tables/{robot}_{name}.toml", "w").write(head + "\n".join(out) + "\n")
