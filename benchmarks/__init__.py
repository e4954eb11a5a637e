"""Benchmarks (``make bench``, ``python -m benchmarks``): figures only, never pass/fail.

Modules
-------
__main__                        ``python -m benchmarks``: every table below in one report
table                           the plain-text table every benchmark prints
derive_bench                    derivation times of the single arms
c_bench                         ns per call of the generated C functions
py_bench                        Python overhead of the generated package's calls
urdf_bench                      the URDF robots' derivation and C figures
system_bench                    cooperating systems: load, derive, ``make gen`` times
campaign_bench                  the Dask campaign engine's throughput and overhead
cooperative_c_bench             the cooperative controller's C step (a C harness)
cooperative_controller_bench    the cooperative controller: generated C against the oracle
cooperative_noise               the cooperative controller's long runs under noise
robustness                      the concurrent controller's sweep and long noisy runs
"""
