"""Four Python threads get the same answers as one, on shared cones whose lazy cache they fill
at the same time, and on analyses; and long computations let other threads run (the GIL is
released)."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

import polycone
from polycone import Cone

from conftest import SCENES


def cross_polytope(d):
    gens = []
    for i in range(d):
        for s in (1, -1):
            g = [1] + [0] * d
            g[1 + i] = s
            gens.append(g)
    return gens


def run_in_threads(fn, count=4):
    barrier = threading.Barrier(count)

    def start(k):
        barrier.wait()  # all threads begin together, so that they race for the cache
        return fn(k)

    with ThreadPoolExecutor(max_workers=count) as pool:
        return list(pool.map(start, range(count)))


def test_shared_cone_cache_four_threads():
    d = 10  # 1024 facets: long enough that the threads overlap in the conversion
    want_faces = Cone.from_span(cross_polytope(d)).faces
    probe = [3] + [1] * d  # outside: sum x_i = 10 > 3
    for trial in range(5):
        shared = Cone.from_span(cross_polytope(d))
        poles = shared.polar()

        def ask(k):
            # each thread asks in its own order; the first to need the face form computes it
            if k % 2 == 0:
                return (shared.faces, shared.rays, shared.is_nonzero().nonzero, probe in shared, poles.rays)
            return (shared.is_nonzero().nonzero, probe in shared, shared.rays, shared.faces, poles.rays)

        answers = run_in_threads(ask)
        for k, a in enumerate(answers):
            faces, rays = (a[0], a[1]) if k % 2 == 0 else (a[3], a[2])
            assert faces == want_faces and len(rays) == 2 * d
            assert True in a and False in a  # nonzero, and the probe is not in the cone


def test_binary_operations_on_shared_cones():
    a = Cone.from_span(cross_polytope(8))
    b = Cone.from_face([[-1] + [0] * 8])  # t >= 0 holds the whole cone
    want = (a & b).rays

    def ask(k):
        x = a & b if k % 2 else a.intersection(b)
        return x.rays, a.is_subset(b).subset, b.is_subset(a).subset, a == a

    for rays, sub, sup, same in run_in_threads(ask):
        assert rays == want and sub and not sup and same


def test_analyses_in_four_threads():
    want = {p: polycone.analyze(p) for p in SCENES}
    results = run_in_threads(lambda k: {p: polycone.analyze(p) for p in (SCENES[k:] + SCENES[:k])})
    for r in results:
        assert r == want


def test_batch_threads_agree():
    import random

    rng = random.Random(4)
    sets = [[[rng.randint(-3, 3) for _ in range(3)] for _ in range(4)] for _ in range(2000)]
    one = polycone.form_closed_batch(sets, threads=1)
    assert polycone.form_closed_batch(sets, threads=4) == one
    assert polycone.form_closed_batch(sets) == one
    assert one == [polycone.is_form_closed(s) for s in sets]
    assert True in one and False in one


def test_batch_from_numpy_stacks():
    # a (k, m, n) integer array is read by the threads themselves: the same answers in every
    # dtype, layout and thread count as the list of lists
    import random

    import numpy as np

    rng = random.Random(9)
    sets = [[[rng.randint(-3, 3) for _ in range(3)] for _ in range(5)] for _ in range(1500)]
    want = polycone.form_closed_batch(sets, threads=1)
    for dtype in (np.int8, np.int16, np.int32, np.int64, np.uint8):
        stack = np.array(sets).astype(dtype) if dtype != np.uint8 else None
        if stack is None:  # unsigned: shift to nonnegative entries and compare with the shifted lists
            shifted = [[[x + 3 for x in r] for r in s] for s in sets]
            stack = np.array(shifted, dtype=dtype)
            assert (polycone.form_closed_batch(stack, threads=4) == polycone.form_closed_batch(shifted, threads=1)).all()
            continue
        for threads in (1, 2, 4):
            assert polycone.form_closed_batch(stack, threads=threads).tolist() == want
    big = np.zeros((3000, 5, 3), dtype=np.int64)
    big[::2] = np.array(sets)
    assert polycone.form_closed_batch(big[::2], threads=4).tolist() == want  # a strided view
    assert polycone.form_closed_batch(np.array(sets, dtype=np.float64)).tolist() == want  # floats: the element path
    empty = polycone.form_closed_batch(np.zeros((0, 4, 3), dtype=np.int64))
    assert isinstance(empty, np.ndarray) and empty.dtype == bool and empty.shape == (0,)
    with pytest.raises(polycone.InputError, match="rows of 4 numbers"):
        polycone.form_closed_batch(np.array(sets), 4)


def test_gil_is_released_during_a_conversion():
    # while another thread converts a large cone, this one keeps running Python code: it could
    # not if the conversion held the GIL (the main thread would stall until it returned)
    cone = Cone.from_span(cross_polytope(16))  # 65536 facets, about half a second
    done = threading.Event()

    def convert():
        cone.faces
        done.set()

    t = threading.Thread(target=convert)
    ticks = 0
    start = time.perf_counter()
    t.start()
    time.sleep(0.02)  # let the conversion begin
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - start
    if elapsed < 0.1:
        pytest.skip(f"the conversion took {elapsed:.3f} s, too short to tell")
    # with the GIL held, the loop could not tick between the first sleep and the end
    assert ticks >= 20, (ticks, elapsed)


def test_request_stop_from_another_thread_raises_keyboard_interrupt():
    # the cyclic polytope C(60, 8): its 393,525 facets take about 3 s (C(40, 8)'s took 0.2 s
    # until the subsets search's hash index made it 0.1 s); another thread stops it at 0.2 s
    points = [[1] + [t**k for k in range(1, 9)] for t in range(1, 61)]
    cone = Cone.from_span(points)
    stopper = threading.Timer(0.2, polycone.request_stop)
    stopper.start()
    try:
        with pytest.raises(KeyboardInterrupt, match="interrupted"):
            cone.faces
    finally:
        stopper.join()
        polycone.clear_stop_request()
    # afterwards computations run again
    assert len(Cone.from_span(cross_polytope(3)).faces) == 8
