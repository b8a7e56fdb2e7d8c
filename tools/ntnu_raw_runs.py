"""Trim the NTNU 2-D section's raw flume records to what the time-domain validation reads.

Reads the unfiltered CSVs of the source repository (Sundsdal et al., NTNU 2025, CC0;
github.com/KRSundsdal1/2D-ship-cross-section-in-regular-waves, ``data/3PPH`` and ``data/6PPH``) and writes, per
run, ``tests/data/ntnu-2d-section/runs/<run>.csv.gz``: the DAQ time and the channels used (wave probes 2-4, the
camera roll, the two vertical accelerometers), from 2 s before the wavemaker starts to 6 s after the end of the
reflection-free window of ``roll_rao.csv``, decimated from 200 Hz to 50 Hz by a zero-phase FIR low-pass
(``scipy.signal.decimate``; the waves and the roll lie below 2 Hz).

Usage::

    python tools/ntnu_raw_runs.py SOURCE_REPOSITORY_CHECKOUT
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
from scipy.signal import decimate

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "ntnu-2d-section"
RUNS = ("3031_2", "3041_2", "3061_1", "3061_2", "6041_1", "6041_2", "6061_1")
COLUMNS = ("Time [s]", "WP_2 [m]", "WP_3 [m]", "WP_4 [m]", "Roll [rad]", "ACC_Heave_SB [m/s2]",
           "ACC_HEAVE_PS [m/s2]")
BEFORE, AFTER, FACTOR = 2.0, 6.0, 4


def main(source) -> int:
    table = {r["file"][:-4]: r for r in csv.DictReader(open(DATA / "roll_rao.csv", newline=""))}
    for run in RUNS:
        path = Path(source) / "data" / f"{run[0]}PPH" / f"{run}.csv"
        with open(path, newline="") as f:
            reader = csv.reader(f)
            head = next(reader)
            raw = np.array([[float(v) for v in row] for row in reader])
        cols = [head.index(c) for c in COLUMNS]
        t = raw[:, cols[0]]
        row = table[run]
        keep = (t >= float(row["t_wavemaker_start_s"]) - BEFORE) & (t <= float(row["window_end_s"]) + AFTER)
        lo, hi = np.nonzero(keep)[0][[0, -1]]
        pad = 200   # samples each side for the filter, cut afterwards
        seg = raw[max(lo - pad, 0):hi + pad + 1, cols]
        out = np.column_stack([seg[::FACTOR, 0]] + [decimate(seg[:, j], FACTOR, ftype="fir", zero_phase=True)
                                                     for j in range(1, len(cols))])
        t0, t1 = t[lo], t[hi]
        out = out[(out[:, 0] >= t0) & (out[:, 0] <= t1)]
        dest = DATA / "runs" / f"{run}.csv.gz"
        import gzip

        with gzip.open(dest, "wt", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(COLUMNS)
            for r in out:
                w.writerow([f"{r[0]:.4f}"] + [f"{v:.5g}" for v in r[1:]])
        print(dest.name, out.shape, dest.stat().st_size)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1]))
