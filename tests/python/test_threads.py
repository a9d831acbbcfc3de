"""The GIL is released while the library computes: runs in two Python
threads overlap in time.

Each run reports when its library call started and ended (Result.interval,
on one monotonic clock). With the GIL held for the call, two calls could
only follow each other (disjoint intervals); released, the second starts
before the first ends. A scheduler may still start thread B only after A's
run ends, so up to three attempts are made: one overlap is proof enough, and
a module that holds the GIL can never produce one.
"""
import threading

import sixdof
from conftest import assert_bitwise_equal


def two_runs(case):
    barrier = threading.Barrier(2)
    results = [None, None]

    def work(i):
        barrier.wait()
        results[i] = sixdof.run(case)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def test_two_runs_in_threads_overlap():
    for _ in range(3):
        a, b = two_runs("atmos-11")  # the F-16: trim and 20 s of flight
        (a0, a1), (b0, b1) = a.interval, b.interval
        if a0 < b1 and b0 < a1:
            break
    assert a0 < b1 and b0 < a1, f"the runs did not overlap: {a.interval} {b.interval}"
    # And they did not disturb each other.
    for name in a:
        assert_bitwise_equal(a[name], b[name], name)
