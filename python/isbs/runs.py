"""runs.csv of a finished campaign as a numpy structured array (or a pandas DataFrame).
numpy is imported on the first call, so that `import isbs` needs only the extension.

A runs.csv is what `isbs run` writes: UTF-8 text, a header whose first column is
'run', then a line per run with as many cells, every line ending in a newline. A
UTF-8 byte-order mark before the header (a spreadsheet's or an editor's, saving the
file again) is dropped. Anything else such a file cannot hold raises ValueError
"FILE:LINE: what is wrong": no header, a UTF-16 or UTF-32 byte-order mark, a NUL
byte, bytes that are not UTF-8, a line with another number of cells, a last line
without its newline (a truncated file), a column named twice or not at all, a run
number that is not a whole number.
"""

import codecs
import csv
import io
import os

from ._arguments import wrong_type


def _error(path, line, message):
    """ValueError 'PATH:LINE: MESSAGE', the form of every isbs message about a file."""
    return ValueError(f"{path}:{line}: {message}")


def _text(path):
    """The text of the runs.csv at `path`, without its UTF-8 byte-order mark; ValueError
    naming the line where it is not a text file ending in a newline."""
    with open(path, "rb") as file:
        data = file.read()
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8):]
    for encoding, marks in (("UTF-32", (codecs.BOM_UTF32_LE, codecs.BOM_UTF32_BE)),
                            ("UTF-16", (codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE))):
        if data.startswith(marks):
            raise _error(path, 1, f"a {encoding} byte-order mark: runs.csv is UTF-8 text (save it as UTF-8)")
    if not data:
        raise _error(path, 1, "empty: no header line (not a runs.csv of isbs run)")
    nul = data.find(b"\0")
    if nul >= 0:
        raise _error(path, data.count(b"\n", 0, nul) + 1, "a NUL byte: not a text file (not a runs.csv of isbs run)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        raise _error(path, line, f"byte 0x{data[error.start]:02x} is not UTF-8 text (not a runs.csv of isbs run)") from None
    if not text.endswith("\n"):
        raise _error(path, text.count("\n") + 1, "the last line has no newline: a truncated file")
    return text


def _rows(path):
    """The header and the rows of the runs.csv at `path`, each row's line number first."""
    reader = csv.reader(io.StringIO(_text(path), newline=""), strict=True)
    try:
        header = next(reader)
        rows = [(reader.line_num, row) for row in reader]
    except csv.Error as error:
        raise _error(path, reader.line_num, f"not CSV: {error}") from None
    if not header or header[0] != "run":
        first = repr(header[0]) if header else "empty"
        raise _error(path, 1, f"the first column is {first}, not 'run' (not a runs.csv of isbs run)")
    for i, name in enumerate(header):
        if not name or name in header[:i]:
            raise _error(path, 1, f"column {i + 1} is {'named twice' if name else 'not named'}: {name!r}")
    for line, row in rows:
        if len(row) != len(header):
            raise _error(path, line, f"{len(row)} cells where the header has {len(header)} (a damaged file)")
    return header, rows


def _column(path, name, cells, lines):
    """One column of runs.csv as an array: 'run' as int64; a column whose filled cells
    are all numbers as float64, an empty cell (a null result, an absent fault's draw)
    NaN; any other column as str, its empty cells ''."""
    import numpy as np

    if name == "run":
        for cell, line in zip(cells, lines):
            if not (cell.isascii() and cell.isdigit()):
                raise _error(path, line, f"run: {cell!r} is not a whole number")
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

    folder is a str or an os.PathLike (pathlib.Path), frame True or False (TypeError
    otherwise). A file that is not a runs.csv as isbs writes it raises ValueError naming
    the file and the line; a UTF-8 byte-order mark is dropped. A missing file raises
    FileNotFoundError (an OSError), as open() does.
    """
    import numpy as np

    if not isinstance(folder, (str, os.PathLike)) or not isinstance(os.fspath(folder), str):
        raise wrong_type("folder", "a str or an os.PathLike (pathlib.Path)", folder)
    if "\0" in os.fspath(folder):
        raise ValueError(f"folder: a NUL character in {os.fspath(folder)!r}")
    if not isinstance(frame, (bool, np.bool_)):
        raise wrong_type("frame", "True or False", frame)
    path = os.path.join(os.fspath(folder), "runs.csv")
    header, rows = _rows(path)
    lines = [line for line, _ in rows]
    columns = [_column(path, name, [row[i] for _, row in rows], lines) for i, name in enumerate(header)]
    if frame:
        import pandas

        return pandas.DataFrame(dict(zip(header, columns)), columns=header)
    table = np.empty(len(rows), dtype=[(name, column.dtype) for name, column in zip(header, columns)])
    for name, column in zip(header, columns):
        table[name] = column
    return table
