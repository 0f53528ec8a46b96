"""Sweeps: any executor, bit-identical for any worker count, cached, regime map."""

from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

from store.cache import Cache
from verification.decide.regimes import regime_summary
from verification.runs.sweep import sweep

PS, VIS, N = (1.5, 2.0), (0.1,), 300


def strip(results):
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in results]


def test_worker_count_changes_no_number(tmp_path):
    with ProcessPoolExecutor(1) as one, ProcessPoolExecutor(2) as two:
        a, b = sweep(PS, VIS, N, executor=one), sweep(PS, VIS, N, executor=two)
    assert strip(a) == strip(b)
    assert [r["scene"]["p"] for r in a] == list(PS)


def test_cache_is_reused(tmp_path):
    cache = Cache(tmp_path)
    first = sweep(PS, VIS, N, executor=ThreadPoolExecutor(2), cache=cache)

    class Refuses(ThreadPoolExecutor):
        def submit(self, *args, **kwargs):
            raise AssertionError("a cached grid point was recomputed")

    again = sweep(PS, VIS, N, executor=Refuses(1), cache=cache)
    assert strip(first) == strip(again)
    summary = regime_summary(again)
    assert set(summary) == {"A_max", "v_max", "T_max", "N_lead"}


def test_dask_distributed_executor_works_unchanged():
    import distributed  # in the test extra: CI has it, and a missing one fails here
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        results = sweep(PS[:1], VIS, N, executor=client.get_executor())
    local = sweep(PS[:1], VIS, N, executor=ThreadPoolExecutor(1))
    assert strip(results) == strip(local)
