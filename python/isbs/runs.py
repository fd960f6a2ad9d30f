"""runs.csv of a finished campaign as a numpy structured array (or a pandas DataFrame).
numpy is imported on the first call, so that `import isbs` needs only the extension."""

import csv
import os


def _column(name, cells):
    """One column of runs.csv as an array: 'run' as int64; a column whose filled cells
    are all numbers as float64, an empty cell (a null result, an absent fault's draw)
    NaN; any other column as str, its empty cells ''."""
    import numpy as np

    if name == "run":
        return np.array([int(cell) for cell in cells], dtype=np.int64)
    try:
        return np.array([float(cell) if cell else np.nan for cell in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=str)


def read_runs(folder, frame=False):
    """The rows of FOLDER/runs.csv (`isbs run`, isbs.run_campaign), in its order.

    Returns a numpy structured array with one field per column, named as in the file
    (run, stratum, configuration, weight, the inputs, the faults' draws, the results,
    twin, twin_status, twin_stop_distance_m, attributable): 'run' int64, number columns
    float64 with NaN for an empty cell (null), text columns str. Numbers are read back
    exactly (the file writes their shortest exact form). With frame=True a pandas
    DataFrame of the same columns (pandas must be installed).
    """
    import numpy as np

    with open(os.path.join(folder, "runs.csv"), newline="") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], rows[1:]
    columns = [_column(name, [row[i] for row in body]) for i, name in enumerate(header)]
    if frame:
        import pandas

        return pandas.DataFrame(dict(zip(header, columns)), columns=header)
    table = np.empty(len(body), dtype=[(name, column.dtype) for name, column in zip(header, columns)])
    for name, column in zip(header, columns):
        table[name] = column
    return table
