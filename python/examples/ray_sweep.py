"""A large stability sweep on Ray: a 6 cm I-Cube-like body on the 4 corners
of its bottom face, over a grid of friction coefficient μ × centre of mass
(x, y) × horizontal external force F_x pushing at the top face centre.

Every grid point is one potential-stability check (thesis §4.1) of the ground
reaction of eq. (4.1). The default grid is 10 μ × 100 × 100 CoM × 100 forces
= 10⁷ checks, cut into chunks (one μ and a slab of forces each) so that every
Ray task makes one `steadfast.check_many` call (rayon inside the task).

    python ray_sweep.py                         # local Ray (ray.init())
    python ray_sweep.py --address ray://head:10001   # a cluster (or $RAY_ADDRESS)
    python ray_sweep.py --serial --mu 3 --com 10 --force 5   # no Ray

On a cluster every node needs the steadfast package in its Python
(`pip install ./python`, or a runtime_env that installs the wheel).
The result is a bool array of shape (n_mu, n_com, n_com, n_force).
"""

from __future__ import annotations

import argparse
import os
import time
from dataclasses import dataclass

import numpy as np

import steadfast as sf

SIDE = 0.06  # m, the cube's edge
MASS = 0.3  # kg
G = 9.80665  # m/s², along −z


@dataclass(frozen=True)
class Grid:
    """The sweep's axes."""

    mu: np.ndarray  # (n_mu,)
    com: np.ndarray  # (n_com,) CoM x and y, m (z = SIDE/2)
    force: np.ndarray  # (n_force,) F_x, N, applied at (SIDE/2, SIDE/2, SIDE)

    @classmethod
    def make(cls, n_mu: int, n_com: int, n_force: int) -> "Grid":
        return cls(
            mu=np.linspace(0.05, 0.8, n_mu),
            com=np.linspace(-0.01, SIDE + 0.01, n_com),
            force=np.linspace(0.0, 1.5, n_force),
        )

    @property
    def shape(self) -> tuple:
        return (len(self.mu), len(self.com), len(self.com), len(self.force))


CORNERS = np.array([[0, 0, 0], [SIDE, 0, 0], [SIDE, SIDE, 0], [0, SIDE, 0]], dtype=float)


def loads(grid: Grid, forces: np.ndarray) -> np.ndarray:
    """(F_R, M_O) about O = the first corner, eq. (4.1), for every CoM (x, y)
    of the grid and every F_x in `forces`: shape (n_com·n_com·len(forces), 6),
    in C order of (x, y, force)."""
    x, y, fx = np.meshgrid(grid.com, grid.com, forces, indexing="ij")
    n = x.size
    c = np.stack([x.ravel(), y.ravel(), np.full(n, SIDE / 2)], axis=1)
    weight = np.array([0.0, 0.0, -MASS * G])
    fex = np.zeros((n, 3))
    fex[:, 0] = fx.ravel()
    p = np.array([SIDE / 2, SIDE / 2, SIDE])
    w = np.empty((n, 6))
    w[:, :3] = -(weight + fex)
    w[:, 3:] = -(np.cross(c, weight) + np.cross(p, fex))
    return w


def chunks(grid: Grid, force_chunk: int):
    """(μ index, force slice) pairs: one check_many call each."""
    for i in range(len(grid.mu)):
        for s in range(0, len(grid.force), force_chunk):
            yield i, slice(s, min(s + force_chunk, len(grid.force)))


def problems(grid: Grid) -> list:
    """One Problem per μ of the grid (they pickle: Ray ships them to the tasks)."""
    return [sf.Problem(CORNERS, mu=float(mu), friction="pyramid:4") for mu in grid.mu]


def run_chunk(grid: Grid, problem, fs: slice) -> np.ndarray:
    """One chunk: (n_com, n_com, len(fs)) stability flags."""
    forces = grid.force[fs]
    stable = sf.check_many(problem, loads(grid, forces))
    return stable.reshape(len(grid.com), len(grid.com), len(forces))


def serial(grid: Grid, force_chunk: int) -> np.ndarray:
    out = np.zeros(grid.shape, dtype=bool)
    ps = problems(grid)
    for i, fs in chunks(grid, force_chunk):
        out[i, :, :, fs] = run_chunk(grid, ps[i], fs)
    return out


def on_ray(grid: Grid, force_chunk: int) -> np.ndarray:
    """The same sweep, one Ray task per chunk; needs ray.init() first."""
    import ray

    task = ray.remote(run_chunk)
    grid_ref = ray.put(grid)
    # Each Problem goes to the object store once, not once per task.
    refs = [ray.put(p) for p in problems(grid)]
    pending = {task.remote(grid_ref, refs[i], fs): (i, fs) for i, fs in chunks(grid, force_chunk)}
    out = np.zeros(grid.shape, dtype=bool)
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            i, fs = pending.pop(ref)
            out[i, :, :, fs] = ray.get(ref)
    return out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mu", type=int, default=10, help="number of μ values")
    ap.add_argument("--com", type=int, default=100, help="CoM grid points per axis")
    ap.add_argument("--force", type=int, default=100, help="number of F_x values")
    ap.add_argument("--chunk", type=int, default=10, help="forces per task")
    ap.add_argument("--address", default=os.environ.get("RAY_ADDRESS"),
                    help="Ray cluster address (default: $RAY_ADDRESS, else a local Ray)")
    ap.add_argument("--num-cpus", type=int, default=None, help="CPUs of a local Ray")
    ap.add_argument("--serial", action="store_true", help="run without Ray")
    a = ap.parse_args(argv)
    grid = Grid.make(a.mu, a.com, a.force)
    n = int(np.prod(grid.shape))
    t0 = time.perf_counter()
    if a.serial:
        out = serial(grid, a.chunk)
    else:
        import ray

        if a.address:
            ray.init(address=a.address)
        else:
            ray.init(num_cpus=a.num_cpus)
        out = on_ray(grid, a.chunk)
        ray.shutdown()
    dt = time.perf_counter() - t0
    print(f"{n} checks in {dt:.2f} s ({n / dt:,.0f} checks/s), {out.mean() * 100:.2f} % stable")
    for i, mu in enumerate(grid.mu):
        print(f"  μ = {mu:.3f}: {out[i].mean() * 100:6.2f} % of (CoM, F_x) stable")


if __name__ == "__main__":
    main()
