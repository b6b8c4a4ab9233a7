"""bagnold_results — a bagnold results directory as pandas frames.

    import bagnold_results as br
    points = br.points("sweep")            # a row per point, as summary.csv
    runs = br.runs("sweep")                # a row per finished run, as runs.csv
    points = br.points("sweep", fresh=True)  # from the run files now (bagnold table)

A thin reader, not a second implementation: the tables are bagnold's own
(`bagnold table`, the one rule that selects a point's runs, as the
account, `bagnold plot` and summary.csv apply it), read with the types a
physicist expects: an untagged point's tag "" (pandas reads the empty
cell as NaN), a frictionless point's friction_mu 0, whole-number columns
as integers, nan and inf as floats. `fresh` runs the `bagnold` command
(`BAGNOLD`, or the one on PATH) instead of reading the files a sweep left,
which copying runs in by hand makes stale. Debian: python3-pandas."""
import io
import os
import subprocess

import pandas

__all__ = ["points", "runs"]

_TEXT = ["tag", "dissipation", "dynamics", "dt_rule", "mixture", "kind", "name"]


def _frame(text_or_path):
    frame = pandas.read_csv(text_or_path, keep_default_na=False)  # "" stays "" in text
    for column in frame.columns:
        if column in _TEXT:
            frame[column] = frame[column].astype(str)
        else:
            frame[column] = pandas.to_numeric(frame[column].replace({"": "nan"}),
                                              errors="coerce")
    if "friction_mu" in frame.columns:
        frame["friction_mu"] = frame["friction_mu"].fillna(0.0)
    return frame


def _table(directory, which, fresh, bagnold):
    if not fresh:
        path = os.path.join(directory, which + ".csv")
        if not os.path.exists(path):
            raise FileNotFoundError("%s: no %s.csv (not a results directory, or one a sweep "
                                    "did not write: points(..., fresh=True) builds it)"
                                    % (directory, which))
        return _frame(path)
    command = [bagnold or os.environ.get("BAGNOLD", "bagnold"), "table", directory]
    if which == "runs":
        command.append("--runs")
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(command), done.stderr.strip()))
    return _frame(io.StringIO(done.stdout))


def points(directory, fresh=False, bagnold=None):
    """The points of a results directory: summary.csv (fresh: from the run
    files, through `bagnold table DIR`)."""
    return _table(directory, "summary", fresh, bagnold)


def runs(directory, fresh=False, bagnold=None):
    """Its finished runs: runs.csv (fresh: `bagnold table DIR --runs`)."""
    return _table(directory, "runs", fresh, bagnold)
