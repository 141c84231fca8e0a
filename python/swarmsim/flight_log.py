"""Reading a flight's log, flight.csv or flight.bin (docs/formats.md), with numpy alone.

    from swarmsim.flight_log import read_flight_log
    log, fields = read_flight_log("renders/fly-crossing/flight.bin")
    x = log[:, :, fields.index("x")]          # (T, n): every drone's x at every logged instant

The array is (T, n, F) float64, T logged instants, n drones, F fields in flight.csv's order
without ``drone`` (time first), the layout of ``swarmsim.Flight.log``: nearest_drone is the
other drone's number from 1 (NaN when alone), separation and clearance are inf when there is
none, waiting is 1 while a drone waits for its departure, schedule_slip is NaN but under
deconfliction "time". flight.bin holds every field but time as float32, so its values are flight.csv's to
float32 precision (about 7 digits: 1 mm at 10 km); flight.csv's are rounded to 4 decimals.
This file imports nothing from the compiled module: scripts/flight_log.py runs it on a machine
without it.
"""

import numpy as np

MAGIC = b"SWSMLOG1"


def _fail(path, field, rule):
    raise ValueError("%s: field '%s': %s" % (path, field, rule))


def read_flight_bin(path):
    """flight.bin as ((T, n, F) float64 array, list of the F field names)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != MAGIC:
        _fail(path, "magic", "must be SWSMLOG1 (not a swarmsim flight.bin)")
    if len(data) < 24:
        _fail(path, "header", "is cut short")
    version, drones, fields, names_length = np.frombuffer(data, "<u4", 4, 8)
    if version != 1:
        _fail(path, "version", "is %d, this reader reads 1" % version)
    names = data[24:24 + names_length].decode("ascii").split(",")
    if len(names) != fields:
        _fail(path, "names", "lists %d names for %d fields" % (len(names), fields))
    frame = np.dtype([("time", "<f8"), ("values", "<f4", (int(drones), int(fields)))])
    body = len(data) - 24 - int(names_length)
    if body % frame.itemsize:
        _fail(path, "rows", "%d bytes after the header are not whole instants of %d bytes "
              "(a cut file?)" % (body, frame.itemsize))
    rows = np.frombuffer(data, frame, body // frame.itemsize, 24 + int(names_length))
    log = np.empty((len(rows), int(drones), int(fields) + 1))
    log[:, :, 0] = rows["time"][:, None]
    log[:, :, 1:] = rows["values"]
    return log, ["time"] + names


def read_flight_csv(path):
    """flight.csv as ((T, n, F) float64 array, list of the F field names)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    if header[:2] != ["time", "drone"]:
        _fail(path, "header", "must start with time,drone (not a swarmsim flight.csv)")
    table = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    drone = table[:, 1].astype(int)
    n = int(drone.max()) if len(drone) else 0
    if n == 0 or len(table) % n:
        _fail(path, "drone", "rows are not whole instants of every drone")
    keep = [k for k in range(len(header)) if k != 1]
    log = table[:, keep].reshape(len(table) // n, n, len(keep))
    return log, [header[k] for k in keep]


def read_flight_log(path):
    """flight.bin or flight.csv (by its first bytes) as ((T, n, F) array, field names)."""
    with open(path, "rb") as f:
        start = f.read(8)
    return read_flight_bin(path) if start == MAGIC else read_flight_csv(path)
