"""Monte Carlo on a local Dask cluster: the same bits as serial, and a killed worker survived.

Kept few and small (the machine has 2 cores shared with others): one cluster of 2 workers for the module.
"""

import dataclasses
import os
import signal
from importlib.resources import files

import numpy as np
import pytest

pytest.importorskip("distributed")

from rocket_sym.numeric import montecarlo as mc  # noqa: E402
from rocket_sym.numeric.cluster import local_client  # noqa: E402
from rocket_sym.numeric.rocket import load_rocket  # noqa: E402
from rocket_sym.numeric.sampling import build_model  # noqa: E402

DATA = files("rocket_sym.data")


@pytest.fixture(scope="module")
def client():
    c = local_client(2)
    yield c
    cluster = c.cluster
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def plan():
    model = build_model(load_rocket(DATA / "generic.toml"))
    return dataclasses.replace(mc.make_plan(model, 8 * 1024, seed=4, sobol_samples=512), chunk=1024)


@pytest.fixture(scope="module")
def serial(plan):
    return mc.run(plan)


def _same(a, b):
    assert np.array_equal(a.mean, b.mean) and np.array_equal(a.covariance, b.covariance)
    assert np.array_equal(a.histogram, b.histogram) and a.cep() == b.cep() and a.sobol == b.sobol


def test_a_local_cluster_gives_the_serial_bits(client, plan, serial):
    workers = client.scheduler_info(n_workers=-1)["workers"]
    assert len(workers) == 2 and all(w["nthreads"] == 1 for w in workers.values())
    assert set(client.run(lambda: os.environ.get("ROCKET_SYM_THREADS")).values()) == {"1"}
    _same(serial, mc.run(plan, backend="dask", client=client))


@pytest.mark.parametrize("kind, samples, chunk", [("rolling", 48, 16), ("full", 12, 4)])
def test_the_rolling_and_fuller_models_give_the_serial_bits_on_two_workers(client, plan, kind, samples, chunk):
    model = build_model(load_rocket(DATA / "generic.toml"), kind=kind)
    small = dataclasses.replace(mc.make_plan(model, samples, seed=6, sobol_samples=chunk, budget=plan.budget),
                                chunk=chunk)
    _same(mc.run(small, budget=plan.budget), mc.run(small, backend="dask", client=client, budget=plan.budget))


def test_a_worker_killed_mid_run_has_its_chunks_recomputed(client, plan, serial):
    killed = []

    def kill_one(index):
        if not killed:
            pids = client.run(os.getpid)
            pid = sorted(pids.values())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    result = mc.run(plan, backend="dask", client=client, on_result=kill_one)
    assert killed
    _same(serial, result)
    client.wait_for_workers(2, timeout=60)  # the nanny restarts it
    assert killed[0] not in client.run(os.getpid).values()


def test_scheduler_address_runs_on_an_existing_cluster(client, capsys):
    import json

    from rocket_sym.cli import main

    args = ["montecarlo", str(DATA / "generic.toml"), "--samples", "3000", "--sobol-samples", "200",
            "--format", "json"]
    assert main(args) == 0
    serial = json.loads(capsys.readouterr().out)
    assert main([*args, "--scheduler", client.scheduler.address]) == 0
    remote = json.loads(capsys.readouterr().out)
    assert remote["backend"] == "dask" and remote["workers"] == 2
    for key in ("mean_deviation_mils", "dispersion_mils", "cep_mils", "shares"):
        assert remote[key] == serial[key], key
    assert client.status == "running"  # the command closed its own client, not the cluster
