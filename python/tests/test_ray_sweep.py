"""Ray on a local cluster of 2 workers: the sweep example at small scale
equals the serial sweep exactly, and a Problem (and a Checker) travel
through the object store and to an actor. Marked `ray` (Ray's start-up,
about 10-30 s, shared by the tests of this file); deselect with
`-m "not ray"`."""

import importlib.util
import pathlib

import numpy as np
import pytest

import steadfast as sf

ray = pytest.importorskip("ray")

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "ray_sweep.py"


def load_example():
    spec = importlib.util.spec_from_file_location("ray_sweep", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False)
    try:
        yield ray
    finally:
        ray.shutdown()


@pytest.mark.ray
def test_ray_sweep_equals_the_serial_sweep(local_ray):
    ex = load_example()
    grid = ex.Grid.make(4, 12, 9)
    want = ex.serial(grid, force_chunk=4)
    assert want.any() and not want.all()
    # Friction and the push both matter on this grid.
    assert want[0].mean() < want[-1].mean()
    got = ex.on_ray(grid, force_chunk=4)
    assert got.dtype == np.bool_ and got.shape == grid.shape
    np.testing.assert_array_equal(got, want)


@pytest.mark.ray
def test_problem_and_checker_through_the_object_store_and_an_actor(local_ray):
    """ray.put of a Problem, a task and an actor holding one: the worker's
    answers equal the driver's on loads that are partly stable."""
    p = sf.Problem([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], mu=0.4,
                   reference_point=[0.03, 0.03, 0])
    rng = np.random.default_rng(11)
    w = np.tile([0.0, 0.0, 2.0, 0.0, 0.0, 0.0], (500, 1))
    w[:, :2] = rng.uniform(-1.0, 1.0, (500, 2))
    w[:, 3:5] = rng.uniform(-0.08, 0.08, (500, 2))
    want = sf.query_many(p, w)
    assert want.any() and not want.all()

    @ray.remote
    def in_task(problem, loads):
        return problem == problem.with_friction(problem.friction), sf.query_many(problem, loads)

    @ray.remote
    class Holder:
        def __init__(self, problem):
            self.checker = sf.Checker(problem)

        def answers(self, loads):
            return self.checker.many(loads)

        def problem(self):
            return self.checker.problem

    ref = ray.put(p)
    same, got = ray.get(in_task.remote(ref, w))
    assert same
    np.testing.assert_array_equal(got, want)
    holder = Holder.remote(ref)
    np.testing.assert_array_equal(ray.get(holder.answers.remote(w)), want)
    assert ray.get(holder.problem.remote()) == p
    # A checker travels too.
    checker = sf.Checker(p)
    got = ray.get(ray.remote(lambda c, loads: c.many(loads)).remote(checker, w))
    np.testing.assert_array_equal(got, want)
