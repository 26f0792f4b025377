"""Test set-up: headless, no user settings, no solution files in the working directory."""

import os
import tempfile

# one BLAS thread: the small dense problems here run 5-20x slower with threads on a busy 2-core machine
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
os.environ.setdefault("EXUDYN_NO_USER_SETTINGS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")
os.environ.setdefault("EXUDYN_OUTPUTDIRECTORY", tempfile.mkdtemp(prefix="exurotor-test-out-"))
# hypothesis keeps its example database and caches here, not in the checkout
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", tempfile.mkdtemp(prefix="exurotor-hypothesis-"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
