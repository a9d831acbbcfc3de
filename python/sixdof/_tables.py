"""Tables as a pandas DataFrame when pandas is installed, else a dict of
NumPy arrays (one per column, all of one length)."""
import csv
import io

import numpy as np

try:
    import pandas as _pandas
except ImportError:  # optional: the dict of arrays serves without it
    _pandas = None


def have_pandas():
    return _pandas is not None


def table(columns, frame=None):
    """columns: dict name -> sequence. frame: True (DataFrame, needs pandas),
    False (dict of arrays) or None (DataFrame when pandas is installed)."""
    if frame and _pandas is None:
        raise ImportError("frame=True needs pandas (Debian: python3-pandas)")
    arrays = {k: np.asarray(v) for k, v in columns.items()}
    if frame or (frame is None and _pandas is not None):
        return _pandas.DataFrame(arrays)
    return arrays


def _column(values):
    """Numbers as float64 (empty cells: NaN), anything else as str."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def from_csv(text, frame=None):
    """A CSV text with a header line (what sixdof writes) as a table."""
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return table({}, frame)
    header, body = rows[0], rows[1:]
    return table({name: _column([r[i] for r in body]) for i, name in enumerate(header)}, frame)
