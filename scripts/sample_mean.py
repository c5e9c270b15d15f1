"""Mean and standard error of the mean of a sample (per component for vectors), shared by the
ensemble scripts (compare_ensembles.py, antithetic_pairs.py)."""
import math

import numpy as np


def mean_and_error(values):
    """values: n numbers or n vectors. Returns the mean and its standard error s / sqrt(n), s the
    sample standard deviation (n - 1); the error is NaN for n = 1."""
    values = np.asarray(values, dtype=float)
    n = len(values)
    error = values.std(axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.full(values.shape[1:], math.nan)
    return values.mean(axis=0), error
