"""Studies: parameter sweeps and Monte Carlo of a case on Dask (``needlegen study``, ``ng.study``).

The pipeline: :mod:`.spec` (the study file), :mod:`.sampling` (the samples, seeded),
:mod:`.worker` (a chunk of runs on a worker, with the model shipped to it), :mod:`.execute` (the
Dask run, its Parquet parts, resuming), :mod:`.analysis` (statistics, Sobol indices) and
:mod:`.report` (the PNG and the summary JSON). Dask, pyarrow and SALib are the optional extra
``study`` (``pip install 'needlegen[study]'``).
"""

from __future__ import annotations

from .execute import StudyResult, read_results, run_study
from .spec import Study, Varied, load_study, parse_study

__all__ = ["Study", "StudyResult", "Varied", "load_study", "parse_study", "read_results", "run_study"]
