# How long planning the Chapter XI regimen takes (docs/chapter11.md, "on MPI
# ranks": why every rank plans the whole regimen): the shipped cars' whole
# regimen, both loads (20 sweeps, 80 cases), against one regime and load, each
# twice (the first may compile or find the kernels). Plans only, runs nothing.
# Usage, from the source tree with a build in build/:
#   RAILCAR_SOURCE_DIR=$PWD /usr/bin/python3 scripts/chapter11_plan_time.py
import os, sys, time, resource
sys.path.insert(0, "build/python")
from railcar import _railcar
A = os.path.abspath("assemblies")
def plan(regimes, loads):
    t = time.perf_counter(); c0 = time.process_time()
    s = _railcar.Chapter11Study(car=A + "/hopper_3d.toml", empty=A + "/hopper_3d_empty.toml", loaded="", loads=loads,
                               regimes=regimes, regimen="", out="/tmp/cm-plan-unused", force=False, output=False)
    return time.perf_counter() - t, time.process_time() - c0, len(s)
for i in range(2):
    print("whole regimen, both loads: wall %.3f s, cpu %.3f s, %d cases" % plan("", "loaded,empty"))
    print("one regime (hunting), one load: wall %.3f s, cpu %.3f s, %d cases" % plan("hunting", "loaded"))
    print("one curving regime, one load: wall %.3f s, cpu %.3f s, %d cases" % plan("constant_curving", "loaded"))
