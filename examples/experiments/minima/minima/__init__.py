"""minima: the modules of run.py (see README.md beside it): data, scenes,
cost, library, scipy_runner, ceres_runner, study, report."""
