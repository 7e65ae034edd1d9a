"""How many threads an episode worker's libraries start (imports nothing heavy, so a
process can set these before numpy, torch or Ray start their thread pools).

One episode per core: a BLAS thread pool in each worker only contends for the cores
(OpenBLAS's threads made a 4x4 inverse take milliseconds under a full campaign).
"""

SINGLE_THREADED = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
