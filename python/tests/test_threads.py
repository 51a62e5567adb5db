"""The GIL is released during a run: two Python threads run cases at the same
time, each with the result it has alone."""
import threading

import railcar
from conftest import CAR


def test_two_threads_run_in_parallel_with_the_serial_results():
    car = railcar.load(CAR)
    speeds = [7.0, 11.0]
    # Long enough (2 s simulated, ~60 callbacks each) that both runs are in progress together.
    serial = [car.run(speed=v, duration=2.0, every=1000)["ymax"]["ymax"] for v in speeds]
    log, lock = [], threading.Lock()
    results = [None, None]
    started = threading.Barrier(2)

    def work(k):
        first = [True]

        def progress(fraction):
            if first[0]:
                first[0] = False
                started.wait(timeout=30)  # both runs have begun before either goes on
            with lock:
                log.append((k, fraction))
        results[k] = car.run(speed=speeds[k], duration=2.0, every=1000, progress=progress)["ymax"]["ymax"]

    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in (0, 1):
        assert (results[k] == serial[k]).all()
    # With the GIL held through a run, the first thread past the barrier would finish its
    # run before the other made a step: its callbacks would come in one block. Released,
    # the two runs' callbacks interleave.
    switches = sum(1 for a, b in zip(log, log[1:]) if a[0] != b[0])
    assert switches >= 6, log


FIRST_RUNS_ON_THREADS = r"""
import sys
from concurrent.futures import ThreadPoolExecutor
import railcar
car = railcar.load(sys.argv[1])
with ThreadPoolExecutor(2) as pool:
    print([r["status"] for r in pool.map(lambda v: car.run(speed=v, duration=0.3), [6.0, 9.0])])
"""


def test_first_runs_of_a_fresh_process_on_two_threads_do_not_deadlock():
    # Before railcar imported NumPy on import, the two threads' first results deadlocked
    # (one holding the GIL in pybind11's NumPy table's static guard, the other in numpy's
    # import waiting for the GIL): six fresh processes out of six, with these runs.
    import subprocess
    import sys
    for _ in range(2):
        p = subprocess.run([sys.executable, "-c", FIRST_RUNS_ON_THREADS, CAR], capture_output=True, text=True, timeout=30)
        assert p.returncode == 0 and p.stdout.strip() == "['completed', 'completed']", p.stderr
