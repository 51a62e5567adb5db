#!/usr/bin/env python3
# One markdown row per speed of a `railcar curving --out DIR` run (the table
# of docs/curving.md): car label, R, V, the angle of attack [mrad] and lateral
# position [mm] of axles 1-4, axle 1's right (outer) wheel L/V with its flange
# contact, the trucks' warps [mrad], and how many friction elements slide
# (from the console text, "(halved)" when continuation steps were halved),
# and, where curving.csv has it, each axle's wheel_climb (a wheel past the
# contact table on its flange's side: none, left, right, both).
# Usage: curving_table.py LABEL R DIR CONSOLE.txt
import csv, sys, os
def rows(label, R, d, stdout):
    out = []
    cur = list(csv.DictReader(open(os.path.join(d, 'curving.csv')))) if os.path.exists(os.path.join(d, 'curving.csv')) else []
    warp = list(csv.DictReader(open(os.path.join(d, 'warp.csv')))) if os.path.exists(os.path.join(d, 'warp.csv')) else []
    speeds = []
    for r in cur:
        if r['speed [m/s]'] not in speeds: speeds.append(r['speed [m/s]'])
    txt = open(stdout).read().splitlines()
    status = {}
    for line in txt:
        if line.startswith('speed '):
            v = line.split()[1]
            status[v] = line.split(': ', 2)[-1]
    for v in speeds:
        w = [r for r in cur if r['speed [m/s]'] == v]
        st = w[0]['status']
        if st != 'found':
            out.append(f"| {label} | {R} | {v} | {status.get(v, st)} | | | | |" + (" |" if 'wheel_climb' in w[0] else ""))
            continue
        aoa = ', '.join(f"{float(r['angle_of_attack [rad]'])*1e3:+.3f}" for r in w)
        y = ', '.join(f"{float(r['lateral [m]'])*1e3:+.3f}" for r in w)
        lv = f"{float(w[0]['L/V_right [1]']):+.3f} ({w[0]['flange_contact']})"
        ws = [r for r in warp if r['speed [m/s]'] == v]
        wp = ', '.join(f"{float(r['warp [rad]'])*1e3:+.4f}" for r in ws)
        s = status.get(v, '')
        sl = s.split('friction holding: ')[-1].split(' of ')[0] if 'holding' in s else '-'
        halv = ' (halved)' if 'halved' in s else ''
        climb = f" {', '.join(r['wheel_climb'] for r in w)} |" if 'wheel_climb' in w[0] else ""
        out.append(f"| {label} | {R} | {v} | {aoa} | {y} | {lv} | {wp} | {sl}{halv} |{climb}")
    return out
if __name__ == '__main__':
    for line in rows(*sys.argv[1:]): print(line)
