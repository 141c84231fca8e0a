"""swarmsim from Python: scenes, plans, flights, validation and your own controller.

Everything calls the C++ library the ``swarmsim`` command calls, so the same scene, algorithm
and seeds give the same numbers and the same files (paths.json, flight.csv, summary.json).
Bad input raises ValueError with the one-line message the command prints. Units are SI
throughout: metres, seconds, m/s, radians (degrees only where a name says ``_deg``), newtons.
docs/python.md has the whole API.

    import swarmsim
    scene = swarmsim.Scene("scenes/paper.toml")
    plan = swarmsim.plan(scene, algo="recommended", seed=1)
    flight = swarmsim.fly(scene, plan)
    print(flight.summary["verdict"], flight.position.shape)   # pass (T, 5, 3)
"""

import json
import math
import os

import numpy as np

from . import _core
from .flight_log import read_flight_log

__version__ = _core.__version__
#: Columns of Flight.log (its last axis), flight.csv's columns without ``drone``.
LOG_FIELDS = tuple(_core.LOG_FIELDS)

__all__ = ["Scene", "Plan", "Flight", "Validation", "Sim", "plan", "fly", "validate", "record",
           "algorithm_names", "scene_families", "trial_seed", "LOG_FIELDS", "read_flight_log"]


def algorithm_names():
    """Every planner name ``plan(algo=...)`` accepts, in the registry's order."""
    return list(_core.algorithm_names())


def scene_families():
    """The families of ``Scene.generate``: lanes, crossing, converging, dense, urban, hub."""
    return list(_core.scene_family_names())


def trial_seed(base, trial):
    """The disturbance seed of validation trial ``trial`` (0-based) with base seed ``base``."""
    return _core.trial_seed(int(base), int(trial))


def _seed(value, what):
    """A seed as an int in [0, 2**64): an int, or a string "0x..." or decimal (as the CLI)."""
    if value is None:
        return None
    if isinstance(value, str):
        text = value.strip()
        try:
            v = int(text, 16) if text.lower().startswith("0x") else int(text, 10)
        except ValueError:
            raise ValueError("command line: field '%s': must be a seed, 0x and hex digits or "
                             "decimal, got '%s'" % (what, value)) from None
    elif isinstance(value, (bool, float)) or not isinstance(value, (int, np.integer)):
        raise ValueError("command line: field '%s': must be an integer seed" % what)
    else:
        v = int(value)
    if not 0 <= v < 2 ** 64:
        raise ValueError("command line: field '%s': must be in [0, 2^64)" % what)
    return v


# ---------------------------------------------------------------------------------------------
# Scene

def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise ValueError("python: a scene value must be a number, a bool, a string or a list, got %r"
                     % (v,))


def _scene_toml(name, lower, upper, starts, goals, obstacles, tables):
    lines = ["name = %s" % _toml_value(name), "", "[space]",
             "lower = %s" % _toml_value(list(np.asarray(lower, float).ravel())),
             "upper = %s" % _toml_value(list(np.asarray(upper, float).ravel()))]
    for center, radius in obstacles:
        lines += ["[[obstacle]]", "center = %s" % _toml_value(np.asarray(center, float).ravel()),
                  "radius = %s" % _toml_value(float(radius))]
    if len(starts) != len(goals):
        raise ValueError("python: field 'goals': %d goals for %d starts" % (len(goals), len(starts)))
    for s, g in zip(starts, goals):
        lines += ["[[drone]]", "start = %s" % _toml_value(np.asarray(s, float).ravel()),
                  "goal = %s" % _toml_value(np.asarray(g, float).ravel())]
    for table, values in tables.items():
        if values:
            lines += ["[%s]" % table] + ["%s = %s" % (k, _toml_value(v)) for k, v in values.items()]
    return "\n".join(lines) + "\n"


class Scene:
    """A scene: the flying space, obstacles, drones' starts and goals, and the settings.

    ``Scene(path)`` reads a scene file (``scenes/paper.toml``); ``Scene(toml=TEXT)`` parses scene
    text; ``Scene(lower=, upper=, starts=, goals=, obstacles=[(center, radius), ...], name=,
    planner={...}, flight={...}, disturbance={...})`` builds one from keywords (the keys of the
    scene file's tables, docs/formats.md). ``Scene.generate(family, drones, ...)`` is
    ``swarmsim scene generate``. Every form is checked by the scene loader: bad input raises
    ValueError with the CLI's message.

    Fields (numpy, metres): ``lower``, ``upper`` (3,), ``starts``, ``goals`` (n, 3),
    ``obstacle_centers`` (m, 3), ``obstacle_radii`` (m,). Settings as attributes:
    ``scene.planner.population``, ``scene.flight.cruise_speed``, ``scene.disturbance.seed``, ...
    (writable; ``plan``, ``fly`` check them again).
    """

    def __init__(self, path=None, *, toml=None, source=None, **fields):
        self.toml = None
        self.generate_command = None
        if path is not None and (toml is not None or fields):
            raise ValueError("python: Scene takes a file, toml= or keywords, not several")
        if path is not None:
            self._data = _core.load_scene(os.fspath(path))
        elif toml is not None:
            self.toml = toml
            self._data = _core.parse_scene(toml, source or "<string>")
        elif fields:
            known = {"name", "lower", "upper", "starts", "goals", "obstacles", "obstacle_centers",
                     "obstacle_radii", "planner", "flight", "disturbance"}
            unknown = sorted(set(fields) - known)
            if unknown:
                raise ValueError("python: field '%s': unknown (Scene takes %s)"
                                 % (unknown[0], ", ".join(sorted(known))))
            obstacles = list(fields.get("obstacles", []))
            if "obstacle_centers" in fields:
                obstacles += list(zip(fields["obstacle_centers"], fields.get("obstacle_radii", [])))
            text = _scene_toml(fields.get("name", "python"), fields.get("lower", (0, 0, 0)),
                               fields.get("upper", (1000, 1000, 1000)), fields.get("starts", []),
                               fields.get("goals", []), obstacles,
                               {t: fields.get(t) for t in ("planner", "flight", "disturbance")})
            self.toml = text
            self._data = _core.parse_scene(text, source or "<keywords>")
        else:
            raise ValueError("python: Scene needs a file, toml= or keywords")

    @classmethod
    def from_file(cls, path):
        return cls(path)

    @classmethod
    def from_toml(cls, text, source="<string>"):
        return cls(toml=text, source=source)

    @classmethod
    def generate(cls, family, drones=10, obstacles=10, seed=1, space=None, levels=2):
        """``swarmsim scene generate --family F --drones N --obstacles M --seed S [--space X,Y,Z]
        [--levels L]``: the same text (``scene.toml``) and the same scene. ``space``: sizes (m)
        from the origin; ``levels``: 1 puts the crossing family's flows at one height."""
        if isinstance(drones, bool) or not isinstance(drones, (int, np.integer)) or \
                not 1 <= drones <= 1000:
            raise ValueError("command line: field '--drones': must be an integer in [1, 1000], "
                             "got '%s'" % (drones,))
        if levels not in (1, 2) or isinstance(levels, bool):
            raise ValueError("command line: field '--levels': must be 1 or 2, got '%s'" % (levels,))
        if isinstance(obstacles, bool) or not isinstance(obstacles, (int, np.integer)) or \
                not 0 <= obstacles <= 400:
            raise ValueError("command line: field '--obstacles': must be an integer in [0, 400], "
                             "got '%s'" % (obstacles,))
        text, command = _core.generate_scene_toml(
            family, int(drones), int(obstacles), _seed(seed, "--seed"),
            None if space is None else np.asarray(space, float), int(levels))
        scene = cls(toml=text, source="<generated>")
        scene.generate_command = command
        return scene

    def copy(self):
        s = Scene.__new__(Scene)
        s.toml, s.generate_command, s._data = self.toml, self.generate_command, self._data.copy()
        return s

    def shifted(self, shift):
        """The scene translated by ``shift`` (m): bounds, obstacles, starts, goals (``--shift``)."""
        s = self.copy()
        s._data = self._data.translated(np.asarray(shift, float))
        s.toml = None
        return s

    name = property(lambda self: self._data.name)
    source = property(lambda self: self._data.source)
    lower = property(lambda self: self._data.lower)
    upper = property(lambda self: self._data.upper)
    starts = property(lambda self: self._data.starts)
    goals = property(lambda self: self._data.goals)
    obstacle_centers = property(lambda self: self._data.obstacle_centers)
    obstacle_radii = property(lambda self: self._data.obstacle_radii)
    planner = property(lambda self: self._data.planner)
    flight = property(lambda self: self._data.flight)
    disturbance = property(lambda self: self._data.disturbance)

    @property
    def drone_count(self):
        return int(self._data.drone_count)

    def certificate_rules(self):
        """The certificate's margins (m): obstacle_margin, ground_margin, separation."""
        return self._data.certificate_rules()

    def headwind_headroom(self):
        """The strongest steady headwind (m/s) a drone holds flight.cruise_speed against before its
        tilt limit or full thrust (inf without drag); a gust beyond it holds a drone back off its
        schedule (docs/schedule.md)."""
        return float(self._data.headwind_headroom())

    def validate(self):
        """Checks the scene's rules again (after attributes were changed); ValueError if broken."""
        self._data.validate()

    def __repr__(self):
        return "Scene(%r: %d drones, %d obstacles)" % (self.name, self.drone_count,
                                                        len(self.obstacle_radii))


def _scene(scene):
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        return Scene(scene)
    raise ValueError("python: a scene must be a Scene or a scene file's path")


# ---------------------------------------------------------------------------------------------
# Plan

class Plan:
    """The plan of every drone: what paths.json holds (docs/formats.md).

    ``waypoints``: one (k, 3) array a drone (m, start and goal included); ``certified`` (n,)
    bools and ``reasons`` (n,) the certificate's first broken rule ('' when certified);
    ``costs`` (n, 4): F_pl, F_oc, F_mc and FV (eqs 6-11); ``evaluations`` (n,); ``feasibility``
    the per-drone dicts of paths.json; ``curves`` the FV after each iteration (a plan made
    here; None from a file); ``departures`` (n,) each drone's departure (s) and
    ``schedule_speed`` the cruise speed its schedule was made for (m/s, lowered in turbulence
    by planner.schedule_headroom; 0 without a schedule): a flight at another speed is refused. ``to_json()`` is paths.json's text, byte for byte what
    ``swarmsim plan`` writes for the same scene, algorithm and seed.
    """

    def __init__(self, text, waypoints, curves=None, seconds=None, convergence_csv=None,
                 source=None, departures=None):
        self._json = text
        d = json.loads(text)
        self.source = source
        self.scene_name = d.get("scene")
        self.algorithm = d.get("algorithm")
        seed = d.get("seed")
        self.seed = _seed(seed, "seed") if isinstance(seed, str) else seed
        self.cost_model = d.get("cost_model")
        drones = d.get("drones", [])
        self.waypoints = [np.array(w, dtype=float) for w in waypoints]
        # The schedule: each drone's departure (s), paths.json's "departure" (0 when absent).
        if departures is None:  # a plan made here: its schedule, if it has one
            departures = [dr.get("departure", 0.0) for dr in drones]
            if len(departures) != len(self.waypoints):
                departures = np.zeros(len(self.waypoints))
        self.departures = np.array(departures, dtype=float)
        # The speed the schedule was made for (m/s; 0: no schedule said one): a flight must run it.
        schedule = d.get("schedule")
        speed = schedule.get("cruise_speed", 0.0) if isinstance(schedule, dict) else 0.0
        self.schedule_speed = float(speed) if isinstance(speed, (int, float)) else 0.0
        feas = [dr.get("feasibility", {}) for dr in drones]
        self.feasibility = feas
        self.certified = np.array([bool(dr.get("certified", f.get("certified", False)))
                                   for dr, f in zip(drones, feas)], dtype=bool)
        self.reasons = [f.get("why") or "" for f in feas]
        self.costs = np.array([[dr.get("cost", {}).get(k, math.nan)
                                for k in ("pl", "oc", "mc", "total")] for dr in drones],
                              dtype=float).reshape(len(drones), 4)
        self.evaluations = np.array([dr.get("evaluations", 0) for dr in drones], dtype=np.int64)
        self.total_evaluations = int(d.get("evaluations", int(self.evaluations.sum())))
        self.curves = curves
        self.seconds = seconds
        self._convergence_csv = convergence_csv

    @property
    def fv(self):
        """Each drone's FV (the costs' last column)."""
        return self.costs[:, 3]

    def to_json(self):
        """paths.json's text."""
        return self._json

    def convergence_csv(self):
        """convergence.csv's text (a plan made here only)."""
        if self._convergence_csv is None:
            raise ValueError("python: a plan read from paths.json has no convergence curves")
        return self._convergence_csv

    def save(self, path):
        """Writes paths.json to ``path``."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self._json)

    @classmethod
    def from_json(cls, text_or_path, scene, turbulence=None):
        """A plan from paths.json's text or file, checked against ``scene`` as ``swarmsim fly
        --paths`` checks it (one path a drone, inside the bounds, from start to goal; a schedule
        at the speed ``scene`` flies it, in ``turbulence`` when given, as fly's)."""
        scene = _scene(scene)
        source = "<string>"
        text = text_or_path
        if isinstance(text_or_path, os.PathLike) or (
                isinstance(text_or_path, str) and not text_or_path.lstrip().startswith("{")):
            source = os.fspath(text_or_path)
            try:
                with open(source, encoding="utf-8") as f:
                    text = f.read()
            except OSError as e:
                raise ValueError("%s: cannot read: %s" % (source, e.strerror)) from None
        waypoints, _, _, departures, _ = _core.parse_paths(text, source, scene._data,
                                                           turbulence or "")
        return cls(text, waypoints, source=source, departures=departures)

    def __len__(self):
        return len(self.waypoints)

    def __repr__(self):
        return "Plan(%s, seed %s: %d of %d certified)" % (
            self.algorithm, _core.seed_text(self.seed) if isinstance(self.seed, int) else None,
            int(self.certified.sum()), len(self.waypoints))


def plan(scene, algo="isca", seed=None, population=None, iterations=None):
    """``swarmsim plan SCENE --algo ALGO --seed S [--population N] [--iterations T]``: plans
    every drone one after another and returns a Plan. ``seed`` defaults to the scene's
    planner.seed. Releases the GIL; Ctrl-C stops it after the drone being planned."""
    scene = _scene(scene)
    for v, what in ((population, "--population"), (iterations, "--iterations")):
        if v is not None and (isinstance(v, bool) or not isinstance(v, (int, np.integer))):
            raise ValueError("command line: field '%s': must be an integer, got '%s'" % (what, v))
    swarm, text = _core.plan(scene._data, algo, _seed(seed, "--seed"),
                             None if population is None else int(population),
                             None if iterations is None else int(iterations))
    return Plan(text, swarm.waypoints(), curves=swarm.curves(), seconds=swarm.seconds,
                convergence_csv=swarm.convergence_csv())


def _waypoints(scene, plan_or_paths, turbulence=None):
    if isinstance(plan_or_paths, Plan):
        return plan_or_paths, [np.asarray(w, float) for w in plan_or_paths.waypoints]
    if isinstance(plan_or_paths, (str, os.PathLike)):
        p = Plan.from_json(plan_or_paths, scene, turbulence)
        return p, p.waypoints
    return None, [np.asarray(w, float) for w in plan_or_paths]


def _schedule(p):
    """The schedule a Plan carries: its drones' departures (s) and the cruise speed it was made
    for (m/s, 0 when not said); none for bare waypoints."""
    if p is None:
        return [], 0.0
    return [float(t) for t in p.departures], float(p.schedule_speed)


def _plan_source(p):
    """What summary.json's "plan" records of a Plan: its algorithm, seed and file."""
    if p is None:
        return "", None, ""
    return (p.algorithm or "", p.seed if isinstance(p.seed, int) else None,
            (p.source or "") if p.source not in (None, "<string>") else "")


# ---------------------------------------------------------------------------------------------
# Flight

class Flight:
    """A flight's log and summary.

    ``log``: (T, n, F) float64, T logged instants (10 Hz, and the final state), n drones, F =
    len(LOG_FIELDS) columns named by ``LOG_FIELDS`` (flight.csv's, docs/formats.md):
    time (s); x, y, z (m, centre of mass); vx, vy, vz (m/s); ref_x, ref_y, ref_z (m, tracker
    reference); tracking_error, cross_track (m); clearance (m to the nearest obstacle surface
    less the drone radius, inf without obstacles); separation (m to the nearest drone, inf
    alone); nearest_drone (its number from 1, NaN alone); ground_clearance (m); tilt_deg
    (degrees); wind_x, wind_y, wind_z (m/s); estimate_error (m); waiting (1 while the drone
    waits at its start for its departure, else 0); schedule_slip (m from its scheduled position
    under deconfliction "time", NaN otherwise). Views by name:
    ``flight["clearance"]`` (T, n), ``flight.time`` (T,), ``flight.position``,
    ``flight.velocity``, ``flight.reference`` (T, n, 3).

    ``summary``: summary.json as a dict (``summary["verdict"]`` is "pass" or "fail",
    ``summary["reasons"]`` why); ``passed``; ``csv()``, ``summary_json()`` and ``mjcf`` are
    flight.csv, summary.json and scene.xml's text as ``swarmsim fly`` writes them; ``save(dir)``
    writes the three.
    """

    def __init__(self, result):
        self._result = result
        self.log = result.log
        self.summary = json.loads(result.summary_json())
        self.sim_time = result.sim_time
        self.steps = result.steps
        self.wall_seconds = result.wall_seconds
        self.parts = result.parts              # MuJoCo models the swarm flew in (docs/flight.md)
        self.merged_time = result.merged_time  # when they merged into one (s), -1 never
        self.error = result.error
        self._index = {f: k for k, f in enumerate(LOG_FIELDS)}

    def __getitem__(self, field):
        return self.log[:, :, self._index[field]]

    @property
    def time(self):
        return self.log[:, 0, 0] if self.log.shape[1] else np.zeros(0)

    position = property(lambda self: self.log[:, :, 1:4])
    velocity = property(lambda self: self.log[:, :, 4:7])
    reference = property(lambda self: self.log[:, :, 7:10])
    wind = property(lambda self: self.log[:, :, 17:20])

    @property
    def passed(self):
        return self.summary["verdict"] == "pass"

    @property
    def verdict(self):
        return self.summary["verdict"]

    @property
    def mjcf(self):
        return self._result.mjcf

    def csv(self):
        """flight.csv's text."""
        return self._result.csv()

    def summary_json(self):
        """summary.json's text."""
        return self._result.summary_json()

    def summary_text(self):
        """The lines ``swarmsim fly`` prints after a flight."""
        return self._result.summary_text()

    def save(self, directory):
        """Writes scene.xml, flight.csv (flight.incomplete.csv after a stop) and summary.json."""
        os.makedirs(directory, exist_ok=True)
        name = "flight.csv" if not self.error else "flight.incomplete.csv"
        for file, text in (("scene.xml", self.mjcf), (name, self.csv()),
                           ("summary.json", self.summary_json())):
            with open(os.path.join(directory, file), "w", encoding="utf-8") as f:
                f.write(text)

    def __repr__(self):
        return "Flight(%s, %.1f s simulated, %d drones)" % (self.verdict, self.sim_time,
                                                             self.log.shape[1])


def _flight_args(scene, disturbance_seed, max_time, no_drag, turbulence):
    if max_time is None:
        max_time = 0.0
    if isinstance(max_time, bool) or not isinstance(max_time, (int, float, np.number)):
        raise ValueError("command line: field '--max-time': must be a number in [0, 1e7]")
    return (_seed(disturbance_seed, "--disturbance-seed"), float(max_time), bool(no_drag),
            turbulence or "")


def fly(scene, plan, disturbance_seed=None, max_time=None, no_drag=False, turbulence=None,
        video=None, poster=None, camera="overview", timelapse=30.0, width=1280, height=720,
        fps=30):
    """``swarmsim fly SCENE --paths P [--disturbance-seed S] [--max-time S] [--no-drag]
    [--turbulence LEVEL] [--video F.mp4] [--poster F.png] ...``: flies the plan (a Plan, a
    paths.json path, or a list of (k, 3) waypoint arrays) and returns a Flight.

    ``disturbance_seed`` defaults to the scene's disturbance.seed; ``max_time`` (s) 0 or None is
    the flight's own limit. ``video``/``poster`` record it (as ``record``). Releases the GIL;
    Ctrl-C stops the flight and raises KeyboardInterrupt."""
    scene = _scene(scene)
    p, waypoints = _waypoints(scene, plan, turbulence)
    seed, max_time, no_drag, turbulence = _flight_args(scene, disturbance_seed, max_time, no_drag,
                                                        turbulence)
    algorithm, plan_seed, paths_file = _plan_source(p)
    result = _core.fly(scene._data, waypoints, seed, max_time, no_drag, turbulence, algorithm,
                       plan_seed, paths_file, *_schedule(p), os.fspath(video) if video else "",
                       os.fspath(poster) if poster else "", camera, float(timelapse), int(width),
                       int(height), int(fps))
    return Flight(result)


def record(scene, plan, video=None, poster=None, camera="overview", timelapse=30.0, width=1280,
           height=720, fps=30, **flight_options):
    """Flies the plan and records it: ``video`` (H.264 MP4) and/or ``poster`` (PNG), as
    ``swarmsim fly --video --poster`` (docs/video.md). Returns the Flight."""
    if not video and not poster:
        raise ValueError("command line: field '--video': record needs a video or a poster")
    return fly(scene, plan, video=video, poster=poster, camera=camera, timelapse=timelapse,
               width=width, height=height, fps=fps, **flight_options)


# ---------------------------------------------------------------------------------------------
# Validation

class Validation:
    """``swarmsim validate``'s trials and odds.

    Trial arrays (K trials x n drones unless said): ``seed`` (K,) disturbance seeds (uint64;
    ``fly(..., disturbance_seed=seed[k])`` replays trial k + 1), ``formation_pass`` (K,),
    ``reached``, ``drone_pass`` (0/1), ``arrival_time`` (s, NaN if never), ``min_clearance``,
    ``min_ground_clearance``, ``min_separation``, ``max_cross_track`` (m), ``max_tilt_deg``
    (degrees), ``contacts`` (episodes), ``reasons`` (K lists). ``odds``: validation.json as a
    dict (``odds["formation"]["p_pass"]["value"]`` and its Wilson interval ``ci95``).
    ``trials_csv()`` and ``validation_json()`` are the CLI's files.
    """

    _arrays = ("seed", "formation_pass", "reached", "arrival_time", "min_clearance",
               "min_ground_clearance", "min_separation", "max_cross_track", "max_tilt_deg",
               "contacts", "drone_pass")

    def __init__(self, d):
        for k in self._arrays:
            setattr(self, k, np.asarray(d[k]))
        self.reasons = list(d["reasons"])
        self._json = d["validation_json"]
        self._csv = d["trials_csv"]
        self.text = d["text"]
        self.odds = json.loads(self._json)

    def validation_json(self):
        return self._json

    def trials_csv(self):
        return self._csv

    @property
    def p_pass(self):
        return self.odds["formation"]["p_pass"]["value"]


def validate(scene, plan, trials=100, seed=None, threads=0, turbulence=None, no_drag=False):
    """``swarmsim validate SCENE --paths P --trials K --seed S --threads N [--turbulence L]``:
    flies the plan K times, trial k with disturbance seed trial_seed(seed, k); ``seed``
    defaults to the scene's disturbance.seed, ``threads`` 0 to every core. Releases the GIL;
    Ctrl-C stops the trials."""
    scene = _scene(scene)
    if seed is None:
        seed = scene.disturbance.seed
    p, waypoints = _waypoints(scene, plan, turbulence)
    for v, what in ((trials, "--trials"), (threads, "--threads")):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise ValueError("command line: field '%s': must be an integer, got '%s'" % (what, v))
    paths_file = (p.source or "") if p is not None and p.source not in (None, "<string>") else ""
    d = _core.validate(scene._data, waypoints, int(trials), _seed(seed, "--seed"), int(threads),
                       turbulence or "", bool(no_drag), paths_file, *_schedule(p))
    return Validation(d)


from .sim import Sim  # noqa: E402  (uses the names above)
