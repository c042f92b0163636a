"""Reading mbshell's outputs and finishing figures: the one place where the
contrib scripts read a run's tables (doc/dynamics-outputs.md, doc/sweeps.md)
and set up matplotlib.

    sys.path.insert(0, CONTRIB)   # the folder of this file
    import mbshell_results as results
    ts = results.timeseries(run)        # ts["t_us"], len(ts), ts.dtype.names
    for r in results.sweep(directory):  # dicts of strings, as csv gives them
    results.write_rows(path, ["a", "b"], [{"a": 1, "b": "x, y"}])
    results.parameter(prm, "Shell/Number of elements")  # a value's text
    plt = results.pyplot()
    ...
    results.finish(fig, path)
"""
import csv
import os


def rows(path):
    """The rows of a CSV table as dicts of strings (quoted fields, such as
    sweep.csv's diagnosis, read whole)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def parameters(path):
    """The entries of a deal.II parameter file (a run's parameters.prm) as
    a dict from "Subsection/.../Name" to the value's text, comments cut."""
    entries, stack = {}, []
    with open(path) as f:
        for line in f:
            s = line.split("#")[0].strip()
            if s.startswith("subsection "):
                stack.append(s[len("subsection "):].strip())
            elif s == "end" and stack:
                stack.pop()
            elif s.startswith("set ") and "=" in s:
                name, value = s[4:].split("=", 1)
                entries.setdefault("/".join(stack + [name.strip()]), value.strip())
    return entries


def parameter(path, entry):
    """One entry ("Subsection/.../Name") of a parameter file; exits naming
    the file and the entry where it has none."""
    value = parameters(path).get(entry)
    if value is None:
        raise SystemExit(f"{path}: no entry {entry}")
    return value


def write_rows(path, columns, table):
    """Writes the dicts of table as a CSV table of the given columns (a
    missing or None value as an empty field; a field with a comma or a
    quote, such as a diagnosis, quoted as csv reads it back) and prints
    the path."""
    with open(path, "w", newline="") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(columns)
        for r in table:
            out.writerow(["" if r.get(c) is None else r.get(c) for c in columns])
    print(path)


def columns(path):
    """A CSV table as a numpy structured array with one field per column
    (float where every value is a number, else str), at least 1-d, so that
    t["name"], len(t) and t.dtype.names work as with numpy.genfromtxt."""
    import numpy as np  # here: ParaView's pvbatch reads rows() without it
    table = rows(path)
    with open(path, newline="") as f:
        names = next(csv.reader(f))

    def as_float(values):
        try:
            return [float(v) if v != "" else float("nan") for v in values]
        except ValueError:
            return None

    arrays, dtype = [], []
    for name in names:
        values = [r[name] for r in table]
        numbers = as_float(values)
        if numbers is None:
            arrays.append(np.array(values, dtype=object))
            dtype.append((name, object))
        else:
            arrays.append(np.array(numbers, dtype=float))
            dtype.append((name, float))
    out = np.empty(len(table), dtype=dtype)
    for name, a in zip(names, arrays):
        out[name] = a
    return out


def timeseries(run):
    """RUN/timeseries.csv (one row per accepted step)."""
    return columns(os.path.join(run, "timeseries.csv"))


def periods(run):
    """RUN/periods.csv (one row per completed forcing period)."""
    return columns(os.path.join(run, "periods.csv"))


def sweep(directory):
    """DIRECTORY/sweep.csv as rows (dicts of strings)."""
    return rows(os.path.join(directory, "sweep.csv"))


def run_folder(directory, row):
    """The folder of the run of a sweep.csv row in the sweep's DIRECTORY
    (f<f_MHz>MHz-eps<eps>, the values as the row writes them)."""
    return os.path.join(directory, f"f{row['f_MHz']}MHz-eps{row['eps']}")


def fastest(rows):
    """The row of the largest settled speed (magnitude, u_settled_m_per_s)."""
    return max(rows, key=lambda r: abs(float(r["u_settled_m_per_s"])))


def pyplot():
    """matplotlib.pyplot without a display (the Agg backend)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def finish(fig, path, dpi=120, tight=True):
    """Lays the figure out (unless the caller placed its axes: tight=False),
    writes it to path, closes it and prints path."""
    if tight:
        fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    print(path)
