#!/usr/bin/python3
"""Read a flight's log (flight.bin or flight.csv) and print what it holds, or write flight.bin
as flight.csv; numpy alone (python/swarmsim/flight_log.py, without the compiled module).

    scripts/flight_log.py renders/fly-X/flight.bin                 # instants, drones, fields, ranges
    scripts/flight_log.py renders/fly-X/flight.bin --csv out.csv   # as flight.csv's columns
"""
import argparse
import importlib.util
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location(
    "flight_log", os.path.join(HERE, "..", "python", "swarmsim", "flight_log.py"))
flight_log = importlib.util.module_from_spec(spec)
spec.loader.exec_module(flight_log)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log")
    p.add_argument("--csv", help="write the log as CSV (flight.csv's columns, drone numbered from 1)")
    a = p.parse_args()
    try:
        log, fields = flight_log.read_flight_log(a.log)
    except (OSError, ValueError) as e:
        print("flight_log: error: %s" % e, file=sys.stderr)
        return 2
    T, n, F = log.shape
    print("%s: %d instants (t = %.3f to %.3f s), %d drones, %d fields" %
          (a.log, T, log[0, 0, 0] if T else 0, log[-1, 0, 0] if T else 0, n, F))
    for k, name in enumerate(fields[1:], 1):
        v = log[:, :, k]
        finite = v[np.isfinite(v)]
        if finite.size:
            print("  %-16s %14.4f .. %.4f" % (name, finite.min(), finite.max()))
    if a.csv:
        with open(a.csv, "w") as out:
            out.write(",".join(["time", "drone"] + fields[1:]) + "\n")
            for t in range(T):
                for i in range(n):
                    row = log[t, i]
                    cells = ["%.3f" % row[0], str(i + 1)]
                    for k in range(1, F):
                        v = row[k]
                        cells.append("" if fields[k] == "nearest_drone" and np.isnan(v)
                                     else ("%d" % v if fields[k] == "nearest_drone" else "%.4f" % v))
                    out.write(",".join(cells) + "\n")
        print("  wrote %s" % a.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
