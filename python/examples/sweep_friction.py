#!/usr/bin/python3
"""Carbody roll against the wedge friction of the listing car's trucks.

Sweeps the breakaway force FRICTV of both trucks' friction wedges (one
--load-case per value) at a few
speeds (railcar.sweep: the cases on threads, or on a Dask cluster with
--scheduler ADDRESS) and draws the carbody's roll peak-to-peak and the lowest
wheel load over its static load against it (docs/python.md).

    /usr/bin/python3 python/examples/sweep_friction.py --out friction
    -> friction/sweep.csv, friction/roll_vs_friction.png
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import railcar  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CAR = os.path.join(HERE, "..", "..", "assemblies", "listing_car.toml")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="folder for sweep.csv and the figure")
    p.add_argument("--car", default=CAR)
    p.add_argument("--speeds", default="6,9", help="m/s, as railcar sweep --speeds")
    p.add_argument("--friction", default="20e3:80e3:20e3", help="FRICTV [N], FIRST:LAST:STEP or A,B,C")
    p.add_argument("--duration", type=float, default=5.0, help="simulated time [s]")
    p.add_argument("--scheduler", help="a Dask scheduler address (default: threads here)")
    a = p.parse_args()

    client = None
    if a.scheduler:
        from distributed import Client
        client = Client(a.scheduler)
    # Both trucks' wedges together: one load case per friction value, each setting
    # FRICTV of the lead and the trailing truck (a --vary axis varies one key).
    values = railcar.sweep_values(a.friction)
    cases = {"%gkN" % (f / 1e3): {"truck.lead.parameters.FRICTV": f, "truck.trailing.parameters.FRICTV": f}
             for f in values}
    s = railcar.sweep(a.car, a.speeds, duration=a.duration, load_case=cases, client=client)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "sweep.csv"), "w") as f:
        f.write(s.to_csv())

    fig, (roll, wheel) = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
    speeds = sorted(set(s["speed_m_s"]))
    frictv = [float(name[:-2]) * 1e3 for name in s["load_case"]]  # "20kN": the case's name
    for v in speeds:
        rows = [i for i, x in enumerate(s["speed_m_s"]) if x == v]
        x = [frictv[i] / 1e3 for i in rows]
        roll.plot(x, s["metrics.roll_p2p_deg"][rows], "o-", label="%g m/s" % v)
        wheel.plot(x, s["metrics.wheel_load_ratio_min"][rows], "o-", label="%g m/s" % v)
    roll.set_ylabel("carbody roll peak-to-peak [deg]")
    wheel.set_ylabel("min wheel load / static [-]")
    wheel.set_xlabel("wedge breakaway force FRICTV, both trucks [kN]")
    roll.legend()
    roll.set_title("listing car, %g s on its track" % a.duration)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "roll_vs_friction.png"), dpi=100)
    print("wrote %s/sweep.csv and %s/roll_vs_friction.png (%d cases)" % (a.out, a.out, len(s)))


if __name__ == "__main__":
    main()
