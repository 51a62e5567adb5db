#!/usr/bin/env python3
# How far each quasi-static curving state of a `railcar curving --out DIR`
# run sits against the profile law's contact table (issue 28, docs/curving.md
# "The contact table past the flange"): per speed, the largest |y| of the
# car's wheelsets [mm] (y against the track centre line under each; each
# wheel reads its table there on uniform track), the table's half width
# [mm], whether some wheelset is past it, and the run's wheel_climb column
# where the run has one.
# Usage: table_reach.py HALF_WIDTH_MM LABEL DIR [LABEL DIR ...]
import csv, os, sys


def reach(half, label, d):
    path = os.path.join(d, 'curving.csv')
    if not os.path.exists(path):
        return [f"| {label} | - | no curving.csv | | |"]
    rows = list(csv.DictReader(open(path)))
    out = []
    speeds = []
    for r in rows:
        if r['speed [m/s]'] not in speeds:
            speeds.append(r['speed [m/s]'])
    for v in speeds:
        w = [r for r in rows if r['speed [m/s]'] == v]
        if w[0]['status'] != 'found':
            out.append(f"| {label} | {v} | {w[0]['status']} | {half:g} | |")
            continue
        y = [abs(float(r['lateral [m]'])) * 1e3 for r in w]
        past = sum(1 for x in y if x > half)
        climb = ', '.join(r['wheel_climb'] for r in w) if 'wheel_climb' in w[0] else '(no column)'
        out.append(f"| {label} | {v} | {max(y):.3f} | {half:g} | {past} of {len(y)} past; wheel_climb: {climb} |")
    return out


if __name__ == '__main__':
    half = float(sys.argv[1])
    args = sys.argv[2:]
    print("| case | V [m/s] | max abs y [mm] | table half width [mm] | wheelsets past the table |")
    print("|---|---|---|---|---|")
    for label, d in zip(args[0::2], args[1::2]):
        for line in reach(half, label, d):
            print(line)
