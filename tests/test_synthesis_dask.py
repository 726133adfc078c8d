"""Damper synthesis on Dask distributed (SYNTHESIS.md 4): a local cluster of worker processes.

Results must be identical, bit for bit, to an in-process run of the same designs: whether the
work goes to the default LocalCluster, to an existing scheduler by its address, or survives a
worker killed in the middle of the run (its tasks are run again by Dask).
"""
from __future__ import annotations

import os
import signal

import pandas as pd
import pytest

from rollplane.synthesis import synthesize
from rollplane.synthesis.cases import CaseSet, lateral_case, pulse_case
from rollplane.synthesis.evaluate import open_executor

CASES = CaseSet((pulse_case("bump", 3.0, duration=1.0), pulse_case("pothole", 9.0, duration=1.0),
                 lateral_case(duration=1.2)))
OPTIONS = dict(variables="zeta_c=0.05:0.6:4,rho=1:8:4",
               objectives="ride_peak,roll_peak,camber_peak", cases=CASES, progress=False,
               figures=False)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("inprocess")
    synthesize(out, scheduler="inprocess", **OPTIONS)
    return (out / "all.csv").read_text(), (out / "summary.json")


@pytest.fixture(scope="module")
def executor():
    """The default executor: a new LocalCluster (single-threaded worker processes)."""
    with open_executor(None, n_workers=2) as ex:
        yield ex


def test_cluster_by_address_gives_identical_results(tmp_path, executor, reference):
    info = executor.describe()
    assert info["workers"] == 2 and info["threads_per_worker"] == [1]
    address = executor.client.scheduler.address
    synthesize(tmp_path, scheduler=address, chunk_size=3, **OPTIONS)
    assert (tmp_path / "all.csv").read_text() == reference[0]


def test_killed_worker_gives_identical_results(tmp_path, executor, reference):
    client = executor.client
    pids = client.run(os.getpid)
    killed = []

    def kill_one_worker(done, total):
        if not killed and done >= 2:       # part-way: tasks are queued and running elsewhere
            address, pid = sorted(pids.items())[0]
            os.kill(pid, signal.SIGKILL)   # a worker process this test's cluster started
            killed.append(address)

    result = synthesize(tmp_path, scheduler=client, chunk_size=1, callback=kill_one_worker,
                        **OPTIONS)
    assert killed, "no worker was killed"
    assert (tmp_path / "all.csv").read_text() == reference[0]
    assert result.summary["n_new_evaluations"] == 16 + 3
    # the nanny restarted the killed worker: a new process
    client.wait_for_workers(2, timeout=600)   # a hang guard: a nanny restart takes seconds
    assert set(client.run(os.getpid).values()) != set(pids.values())
    assert pd.read_csv(tmp_path / "all.csv")["status"].eq("ok").all()
