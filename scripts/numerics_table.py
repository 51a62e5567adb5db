#!/usr/bin/env python3
"""YMAX under `listing` and `exact` numerics for the reference runs (a) and (b).

Runs `railcar run ASSEMBLY --numerics listing|exact --out DIR` for
  (a) assemblies/listing_car.toml                   (7 m/s, class-4 random track, 5 s)
  (b) assemblies/table4_car_no_stucki_harmonic.toml (6.7056 m/s, harmonic input, 17 s)
each at the assembly's step H and at H/2, plus two `listing` runs from an
initial state moved by +1 um and -1 um (carbody.vertical), and prints, per
position DOF, a Markdown table:

  listing YMAX | exact YMAX | exact - listing | |exact| - |listing| |
  |exact| - |listing| at H/2 | floor

floor = the larger |YMAX(variant) - YMAX(listing)| of the two listing variants
Y0 + 1 um and Y0 - 1 um: how far YMAX moves under a change that no numerics
question is about. (Not H/2: the listing's random track is discretised with
the step, so run (a) at H/2 is on another track realisation.) Where exact - listing is of that size, the
DOF's maximum is set by stick/slip and contact decisions, not by the numerics.
Comparing the two difference columns separates an O(h) numerical effect
(halves with H) from a model difference (stays). Used for docs/validation.md.

usage: scripts/numerics_table.py [--railcar build/railcar] [--out DIR] [--rates]
(from the repository root; DIR keeps every run's ymax.csv, default a temporary folder)
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNS = [
    ("a", "listing_car.toml", "listing car, class-4 random track, 7 m/s, 5 s"),
    ("b", "table4_car_no_stucki_harmonic.toml", "Table 4 car without Stucki dampers, harmonic input, 6.7056 m/s, 17 s"),
]
Y0_ZC = -0.061  # the listing's Y0(1), carbody.vertical in every shipped TERM car
PERTURB = 1e-6  # [m]


def run(railcar, assembly, numerics, out, dt=None):
    cmd = [railcar, "run", assembly, "--numerics", numerics, "--out", out]
    if dt:
        cmd += ["--dt", repr(dt)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "ymax.csv")) as f:
        return {r["name"]: float(r["ymax"]) for r in csv.DictReader(f)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--railcar", default=os.path.join(ROOT, "build", "railcar"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--rates", action="store_true", help="also list the velocity states")
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="railcar_numerics_")
    os.makedirs(out, exist_ok=True)
    # The perturbed overlays sit in a copy of assemblies/: the loader resolves a
    # [[truck]] file that an intermediate overlay redeclares (table4_car.toml)
    # against the top file's folder, so an overlay must live beside its bases.
    tree = os.path.join(out, "assemblies")
    shutil.rmtree(tree, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "assemblies"), tree)
    for tag, file, what in RUNS:
        assembly = os.path.join(ROOT, "assemblies", file)
        step = 1e-4  # both runs' [solver] step
        P = []
        for sign, name in ((1, "plus"), (-1, "minus")):
            ov = os.path.join(tree, f"_{tag}_perturbed_{name}.toml")
            with open(ov, "w") as f:
                f.write(f'extends = "{file}"\n\n[initial_state]\n"carbody.vertical" = {Y0_ZC + sign * PERTURB!r}\n')
            P.append(run(a.railcar, ov, "listing", os.path.join(out, f"{tag}-listing-perturbed-{name}")))
        L = run(a.railcar, assembly, "listing", os.path.join(out, f"{tag}-listing"))
        E = run(a.railcar, assembly, "exact", os.path.join(out, f"{tag}-exact"))
        L2 = run(a.railcar, assembly, "listing", os.path.join(out, f"{tag}-listing-h2"), step / 2)
        E2 = run(a.railcar, assembly, "exact", os.path.join(out, f"{tag}-exact-h2"), step / 2)
        print(f"\nRun ({tag}): {what} (`{file}`)\n")
        print("| DOF | listing YMAX | exact YMAX | exact - listing | \\|exact\\| - \\|listing\\| | \\|exact\\| - \\|listing\\| at H/2 | floor |")
        print("|---|---:|---:|---:|---:|---:|---:|")
        for name in L:
            if name.endswith(".rate") and not a.rates:
                continue
            flip = " (sign)" if L[name] * E[name] < 0 else ""
            floor = max(abs(p[name] - L[name]) for p in P)
            print(f"| `{name}` | {L[name]:.6g} | {E[name]:.6g} | {E[name] - L[name]:+.3g}{flip} | "
                  f"{abs(E[name]) - abs(L[name]):+.3g} | {abs(E2[name]) - abs(L2[name]):+.3g} | {floor:.2g} |")
    print(f"\n(runs kept in {out})", file=sys.stderr)


if __name__ == "__main__":
    main()
