"""Simulation: steps every UAV of B episode copies through physics, control and sensors.

One decision period (``timing.decision_dt``) is split into sensor periods
(``timing.sensor_dt``), each split into physics steps (``timing.physics_dt``):

- every sensor period: the disturbances (``toolkit.sim.disturb``) give the wind and rotor
  gains of each physics step and the downwash held over the period (calm when off);
- every physics step: the shared flight controller turns each UAV's command into motor
  inputs and the rigid body advances (``toolkit.sim.control.control_and_step``);
- every sensor period: targets move, the camera marks coverage and detections, and
  collisions (obstacles, teammates), arena bounds, threat exposure and separations are
  checked; a UAV that leaves the arena is lost (it stops and stays put), and so is one
  that collides unless the scenario's ``env.lose_on_collision`` is false (then the
  collision is counted once per contact and the UAV flies on); a UAV whose failure time
  (``disturbances.faults``) has come is lost the same way;
- end of the decision period: the range sensors are read.

Collision and distance checks in this hot loop use the exact analytic kernels of
``toolkit.sim.world`` for the scenario's boxes and cylinders (cross-checked against
python-fcl in the tests): python-fcl has no batched query, so one call per UAV per
sensor period would cost more than the physics itself.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from toolkit.rules import EpisodeRules
from toolkit.scenario import Scenario
from toolkit.sim.control import (
    CTRL_MEM,
    Commands,
    ControllerGains,
    control_and_step,
    control_and_step_arrays,
)
from toolkit.sim.disturb import Disturbances
from toolkit.sim.exogenous import calm_rows
from toolkit.sim.jitcache import announce_compilation
from toolkit.sim.log import EpisodeLog
from toolkit.sim.quadrotor import QuadrotorParams, QuadState, for_preset, quat_to_euler
from toolkit.sim.safety import HIT_OBSTACLE, LEFT_ARENA, safety_check, yaw_ring_dirs
from toolkit.sim.sensing import Sensed, Sensing
from toolkit.sim.sensors import GridSpec, range_beam_dirs, teammate_ranges, update_camera
from toolkit.sim.targets import TargetSet
from toolkit.sim.world import World, obstacle_distance, ray_cast


def _ratio(a: float, b: float) -> int:
    """Return ``a / b`` as an integer count (the scenario guarantees it is whole)."""
    return max(1, int(round(a / b)))


def _note_sightings(out: dict[str, np.ndarray], target_pos: np.ndarray,
                    times: np.ndarray) -> None:
    """Where and when each target was last in a camera's view, and where it was first
    (``out``'s ``seen_pos``, ``seen_time``, ``detect_pos``; ``target_pos`` (b,M,3) and the
    copies' clocks ``times`` (b,) of the same copies)."""
    seen = out["in_view"].any(axis=1)
    if not seen.any():
        return
    out["seen_pos"][seen] = target_pos[seen]
    out["seen_time"][seen] = np.broadcast_to(times[:, None], seen.shape)[seen]
    first = seen & np.isnan(out["detect_pos"][..., 0])
    out["detect_pos"][first] = target_pos[first]


class BatchSimulation:
    """B independent copies of one scenario, stepped together (arrays lead with B).

    Each copy keeps its own clock (``times``, ``step_counts``): :meth:`reset_copies`
    restarts some copies while the others fly on, and targets move by each copy's clock.
    """

    def __init__(
        self,
        scenario: Scenario,
        seeds: Sequence[int],
        *,
        log: bool = False,
        gains: ControllerGains | None = None,
    ) -> None:
        announce_compilation(control_and_step_arrays)  # one line before a first compile
        self.scenario = scenario
        self.params: QuadrotorParams = for_preset(scenario.uavs.airframe)
        self.gains = gains if gains is not None else ControllerGains()
        self._params_arr = self.params.as_array()
        self._gains_arr = self.gains.as_array()
        self.world = World(scenario)
        self.targets = TargetSet.from_scenario(scenario)
        self.grid = GridSpec.from_arena(scenario.arena)
        timing = scenario.timing
        self.physics_dt = float(timing.physics_dt)
        self.sensor_dt = float(timing.sensor_dt)
        self.decision_dt = float(timing.decision_dt)
        self._steps_per_sensor = _ratio(timing.sensor_dt, timing.physics_dt)
        self._sensors_per_decision = _ratio(timing.decision_dt, timing.sensor_dt)
        self._log_every = _ratio(timing.log_dt, timing.sensor_dt)
        self.n_uavs = len(scenario.uavs.starts)
        self.n_targets = len(scenario.targets)
        self.beam_dirs = range_beam_dirs(scenario.uavs.range_sensors.count)
        self.max_range = float(scenario.uavs.range_sensors.max_range)
        self.range_noise = float(scenario.uavs.range_sensors.noise_std)
        self.ranges_see_uavs = bool(scenario.uavs.range_sensors.sees_uavs)
        camera = scenario.uavs.camera
        self._tan_half = float(np.tan(np.radians(camera.view_angle_deg) / 2.0))
        self._gimbal = camera.mount == "gimbal"
        self._view_angle_deg = float(camera.view_angle_deg)
        self.radius = float(self.params.collision_radius)
        self.bounds = np.asarray(self.world.bounds, dtype=np.float64)
        self.target_value = self.targets.value
        self.target_high = self.targets.high
        self.threat_radius = self.targets.threat_radius
        self.report_sigma = self.targets.report_sigma
        self.rules = EpisodeRules.of(scenario)
        self._targets_static = all(t.motion.type == "static" for t in scenario.targets)
        self.disturbances = Disturbances(scenario, self.params, self.physics_dt,
                                         self._steps_per_sensor)
        self.sensing = Sensing(scenario, self.sensor_dt)
        self._log_enabled = log
        self.reset(seeds)

    # ------------------------------------------------------------------ reset
    def reset(self, seeds: Sequence[int] | None = None) -> None:
        """Start every copy anew; ``seeds`` (one per copy) fixes jitter, reports and noise."""
        if seeds is not None:
            self.seeds = [int(s) for s in seeds]
        B, N, M = len(self.seeds), self.n_uavs, self.n_targets
        self.n_copies = B
        self.rngs = [np.random.default_rng(s) for s in self.seeds]
        P = B * N
        self._quad = QuadState.zeros(P)
        self._level = np.zeros(P, dtype=np.int64)
        self._cmd = np.zeros((P, 4))
        self._ctrl_mem = np.zeros((P, CTRL_MEM))
        self._alive_flat = np.ones(P, dtype=np.bool_)
        self._power_flat = np.zeros(P)
        self._energy_flat = np.zeros(P)
        self._path_flat = np.zeros(P)
        shape = (B, N)
        q = self._quad
        # Views of the flat kernel arrays with the copy axis split off (no copies).
        self._views = {
            "pos": q.pos.reshape(*shape, 3), "vel": q.vel.reshape(*shape, 3),
            "quat": q.quat.reshape(*shape, 4), "omega": q.omega.reshape(*shape, 3),
            "motor": q.motor.reshape(*shape, 4), "alive": self._alive_flat.reshape(shape),
            "power": self._power_flat.reshape(shape), "energy": self._energy_flat.reshape(shape),
            "path_length": self._path_flat.reshape(shape),
        }
        self.sensor_counts = np.zeros(B, dtype=np.int64)
        self.times = np.zeros(B)
        self.step_counts = np.zeros(B, dtype=np.int64)
        self.reports = np.zeros((B, M, 3))
        self.target_pos = np.zeros((B, M, 3))
        self.detected = np.zeros((B, M), dtype=np.bool_)
        self.detect_time = np.full((B, M), np.nan)
        self.detected_by = np.zeros((B, N, M), dtype=np.bool_)
        self.detect_pos = np.full((B, M, 3), np.nan)
        self.seen_time = np.full((B, M), np.nan)
        self.seen_pos = np.full((B, M, 3), np.nan)
        self.in_view = np.zeros((B, N, M), dtype=np.bool_)
        gx, gy = self.grid.shape
        self.coverage_bits = np.zeros((B, gx, gy), dtype=np.int64)
        self.first_seen = np.full((B, gx, gy), np.inf)
        self.collided = np.zeros((B, N), dtype=np.bool_)
        self.out_of_bounds = np.zeros((B, N), dtype=np.bool_)
        self.lost_time = np.full((B, N), np.nan)
        self._in_contact = np.zeros((B, N), dtype=np.bool_)
        self._new_event = np.zeros((B, N), dtype=np.int64)
        self.threat_exposure = np.zeros((B, N))
        self.min_separation = np.full(B, np.inf)
        self.min_obstacle_distance = np.full((B, N), np.inf)
        self.ranges = np.full((B, N, len(self.beam_dirs)), self.max_range)
        self.failed = np.zeros((B, N), dtype=np.bool_)
        self.events: list[list[dict[str, object]]] = [[] for _ in range(B)]
        self.disturbances.reset(self.seeds)
        self.sensing.reset(self.seeds, N, M)
        self._calm = calm_rows(P)
        self._samples: list[tuple[np.ndarray, ...]] = []
        self._start(np.arange(B))

    def reset_copies(self, copies: Sequence[int] | np.ndarray, seeds: Sequence[int]) -> None:
        """Start the copies ``copies`` anew with ``seeds`` (one each); the others fly on.

        Each restarted copy's clock and step counter go back to 0, so it replays exactly
        the episode of a simulation reset with that seed alone.
        """
        rows = np.asarray(copies, dtype=np.int64).reshape(-1)
        if len(rows) != len(seeds):
            raise ValueError(f"{len(rows)} copies but {len(seeds)} seeds")
        if len(rows) == 0:
            return
        if rows.min() < 0 or rows.max() >= self.n_copies or len(set(rows.tolist())) < len(rows):
            raise ValueError(f"copies must be distinct indices below {self.n_copies}")
        for b, seed in zip(rows.tolist(), seeds, strict=True):
            self.seeds[b] = int(seed)
            self.rngs[b] = np.random.default_rng(int(seed))
        own = [self.seeds[b] for b in rows.tolist()]
        self.disturbances.restart(rows, own)
        self.sensing.restart(rows, own)
        self._start(rows)

    def _start(self, rows: np.ndarray) -> None:
        """Put copies ``rows`` (seeds and generators set) at the start of their episode."""
        N = self.n_uavs
        starts = np.array([s.position for s in self.scenario.uavs.starts], dtype=np.float64)
        yaws = np.radians([s.yaw_deg for s in self.scenario.uavs.starts])
        jitter = float(self.scenario.uavs.start_jitter)
        positions = np.repeat(starts[None], len(rows), axis=0)
        for k, b in enumerate(rows.tolist()):
            rng = self.rngs[b]
            if jitter > 0.0:
                positions[k, :, :2] += rng.uniform(-jitter, jitter, size=(N, 2))
            self.reports[b] = self.targets.draw_reports(rng)
        flat = (rows[:, None] * N + np.arange(N)[None, :]).reshape(-1)
        hover = QuadState.hover(positions.reshape(-1, 3), np.tile(yaws, len(rows)), self.params)
        q = self._quad
        for name in ("pos", "vel", "quat", "omega", "motor"):
            getattr(q, name)[flat] = getattr(hover, name)
        for arr in (self._level, self._cmd, self._ctrl_mem, self._power_flat,
                    self._energy_flat, self._path_flat):
            arr[flat] = 0
        self._alive_flat[flat] = True
        self.failed[rows] = False
        self.sensor_counts[rows] = 0
        # the largest sensor-period count of any copy, a Python int read every period
        self._latest_count = int(self.sensor_counts.max())
        self.times[rows] = 0.0
        self.step_counts[rows] = 0
        self.target_pos[rows] = self.targets.positions_at(0.0)
        for arr, value in ((self.detected, False), (self.detect_time, np.nan),
                           (self.detect_pos, np.nan), (self.seen_time, np.nan),
                           (self.seen_pos, np.nan),
                           (self.detected_by, False), (self.in_view, False),
                           (self.coverage_bits, 0), (self.first_seen, np.inf),
                           (self.collided, False), (self.out_of_bounds, False),
                           (self.lost_time, np.nan), (self._in_contact, False),
                           (self._new_event, 0), (self.threat_exposure, 0.0),
                           (self.min_separation, np.inf), (self.min_obstacle_distance, np.inf)):
            arr[rows] = value
        for b in rows.tolist():
            self.events[b] = []
        logs_copy0 = self._log_enabled and bool((rows == 0).any())
        if logs_copy0:
            self._samples = []
        everyone = len(rows) == self.n_copies
        self._sense(None if everyone else rows)
        self._read_ranges(None if everyone else rows)
        if logs_copy0:
            self._record()

    # ------------------------------------------------------------------ views
    @property
    def pos(self) -> np.ndarray:
        """UAV positions (B,N,3), m, ENU."""
        return self._views["pos"]

    @property
    def vel(self) -> np.ndarray:
        """UAV velocities (B,N,3), m/s, world frame."""
        return self._views["vel"]

    @property
    def quat(self) -> np.ndarray:
        """UAV attitudes (B,N,4), quaternion [w,x,y,z] body → world."""
        return self._views["quat"]

    @property
    def omega(self) -> np.ndarray:
        """Body rates (B,N,3), rad/s."""
        return self._views["omega"]

    @property
    def motor(self) -> np.ndarray:
        """Rotor inputs after the motor lag (B,N,4), in [0, 1]."""
        return self._views["motor"]

    @property
    def euler(self) -> np.ndarray:
        """ZYX Euler angles [roll, pitch, yaw] (B,N,3), rad."""
        return quat_to_euler(self.quat)

    @property
    def alive(self) -> np.ndarray:
        """Whether each UAV still flies (B,N)."""
        return self._views["alive"]

    @property
    def power(self) -> np.ndarray:
        """Mechanical rotor power at the last physics step (B,N), W."""
        return self._views["power"]

    @property
    def energy(self) -> np.ndarray:
        """Rotor energy spent so far (B,N), J."""
        return self._views["energy"]

    @property
    def path_length(self) -> np.ndarray:
        """Distance flown so far (B,N), m."""
        return self._views["path_length"]

    @property
    def sensed(self) -> Sensed:
        """What the team senses (estimates, believed detections): the Percept's source."""
        return self.sensing.sensed(self)

    # ------------------------------------------------------------------ clocks
    @property
    def time(self) -> float:
        """The clock (s) of copies that run in step: every copy's ``times`` entry.

        Raises ValueError once the copies' clocks differ (after :meth:`reset_copies`);
        read ``times`` (B,) then.
        """
        return float(self._shared(self.times, "times"))

    @property
    def step_count(self) -> int:
        """Decision steps flown by copies that run in step (see :attr:`time`)."""
        return int(self._shared(self.step_counts, "step_counts"))

    def _shared(self, values: np.ndarray, name: str) -> object:
        """The one value of ``values`` (B,) shared by every copy; ValueError if they differ."""
        first = values[0]
        if len(values) > 1 and not (values == first).all():
            raise ValueError(f"the copies' clocks differ: read {name} per copy")
        return first

    # ------------------------------------------------------------------ stepping
    def step(self, commands: Commands) -> None:
        """Advance every copy by one decision period under ``commands`` (…,N)."""
        B, N = self.n_copies, self.n_uavs
        level = np.broadcast_to(np.asarray(commands.level, dtype=np.int64), (B, N))
        values = np.broadcast_to(np.asarray(commands.values, dtype=np.float64), (B, N, 4))
        self._level[:] = level.reshape(-1)
        self._cmd[:] = values.reshape(-1, 4)
        dist = self.disturbances
        for _ in range(self._sensors_per_decision):
            air, held = dist.period(self.times, self.pos, self.alive) if dist.active else self._calm
            control_and_step(
                self._quad,
                self._level,
                self._cmd,
                self._ctrl_mem,
                self._params_arr,
                self._gains_arr,
                self.physics_dt,
                self._steps_per_sensor,
                self._alive_flat,
                self._power_flat,
                self._energy_flat,
                self._path_flat,
                air,
                held,
            )
            self.sensor_counts += 1
            self._latest_count += 1
            np.multiply(self.sensor_counts, self.sensor_dt, out=self.times)
            self._sense()
            if self._log_enabled and self.sensor_counts[0] % self._log_every == 0:
                self._record()
        self._read_ranges()
        self.step_counts += 1

    #: Arrays a sensor period updates in place (gathered and scattered for a subset).
    _SENSED = ("coverage_bits", "first_seen", "in_view", "detected", "detect_time",
               "detect_pos", "seen_time", "seen_pos",
               "detected_by", "min_obstacle_distance", "min_separation", "threat_exposure",
               "_in_contact", "_new_event")

    def _sense(self, rows: np.ndarray | None = None) -> None:
        """Sensor period of every copy (or of copies ``rows``, each at its own clock):
        targets, camera, collisions, bounds, threats, separations."""
        N = self.n_uavs
        sel: slice | np.ndarray = slice(None) if rows is None else rows
        dist = self.disturbances
        # the latest clock bounds every copy's: most periods no failure can be due
        if dist.faults_on and dist.next_failure <= self._latest_count * self.sensor_dt + 1e-9:
            self._fail(rows)
        if rows is None and not self._targets_static:
            self.targets.positions_at_times(self.times, out=self.target_pos)
        # basic slicing gives views that the kernels update in place; a row subset is
        # gathered into copies and scattered back afterwards
        out = {name: getattr(self, name)[sel] for name in self._SENSED}
        pos, alive, target_pos = self.pos[sel], self.alive[sel], self.target_pos[sel]
        update_camera(
            pos,
            self.quat[sel],
            alive,
            self._gimbal,
            self._tan_half,
            self.grid.origin,
            self.grid.cell,
            out["coverage_bits"],
            out["first_seen"],
            self.times[sel],
            target_pos,
            out["in_view"],
            out["detected"],
            out["detect_time"],
            out["detected_by"],
            self.sensing.draw_reports(rows),
        )
        times = self.times[sel]
        _note_sightings(out, target_pos, times)
        self.sensing.after_camera(times, pos, alive, out, rows)
        dist = obstacle_distance(pos.reshape(-1, 3), self.world.boxes, self.world.cylinders)
        new = safety_check(
            pos, alive, dist.reshape(-1, N), self.radius, self.bounds, target_pos,
            self.threat_radius, self.sensor_dt, out["min_obstacle_distance"],
            out["min_separation"], out["threat_exposure"], out["_in_contact"],
            out["_new_event"],
        )
        if rows is not None:
            for name, arr in out.items():
                getattr(self, name)[rows] = arr
        if new:
            self._record_events(rows)

    def _fail(self, rows: np.ndarray | None) -> None:
        """Take out the UAVs (of copies ``rows``, else all) whose failure time has come by
        their copy's clock (``disturbances.faults``)."""
        failing = self.disturbances.failing(self.times, self.alive, rows)
        if failing is None:
            return
        for b, i in zip(*np.nonzero(failing), strict=True):
            t = float(self.times[b])
            self.events[b].append({"t": t, "kind": "failure", "uav": int(i), "detail": ""})
            self.failed[b, i] = True
            if self.rules.loses_uav("failure"):
                self._lose(b, i, t)

    def _lose(self, b: int, i: int, t: float) -> None:
        """UAV ``i`` of copy ``b`` is lost at ``t``: it stops for good."""
        self.lost_time[b, i] = t
        self.alive[b, i] = False
        self.vel[b, i] = 0.0
        self.omega[b, i] = 0.0

    def _record_events(self, rows: np.ndarray | None) -> None:
        """Log new contacts and exits (of copies ``rows``, else all); remove the UAVs
        that they cost."""
        events = self._new_event if rows is None else self._new_event[rows]
        for k, i in zip(*np.nonzero(events), strict=True):
            b = int(k) if rows is None else int(rows[k])
            t = float(self.times[b])
            code = self._new_event[b, i]
            if code == LEFT_ARENA:
                self.events[b].append({"t": t, "kind": "out_of_bounds", "uav": int(i),
                                       "detail": ""})
                self.out_of_bounds[b, i] = True
                lost = self.rules.loses_uav("out_of_bounds")
            else:
                detail = "obstacle" if code == HIT_OBSTACLE else "teammate"
                self.events[b].append({"t": t, "kind": "collision", "uav": int(i),
                                       "detail": detail})
                self.collided[b, i] = True
                lost = self.rules.loses_uav("collision")
            if lost:
                self._lose(b, i, t)

    def _read_ranges(self, rows: np.ndarray | None = None) -> None:
        """Read the ring of range beams, rotated by each UAV's yaw, against the obstacles
        (and the other UAVs' enclosing spheres when ``range_sensors.sees_uavs``), for every
        copy or for copies ``rows``."""
        N = self.n_uavs
        if rows is None:
            copies, sel = list(range(self.n_copies)), slice(None)
            pos, quat = self._quad.pos, self._quad.quat
        else:
            copies, sel = rows.tolist(), rows
            flat = (rows[:, None] * N + np.arange(N)[None, :]).reshape(-1)
            pos, quat = self._quad.pos[flat], self._quad.quat[flat]
        dirs = yaw_ring_dirs(quat, self.beam_dirs)
        r = ray_cast(pos, dirs, self.max_range, self.world.boxes, self.world.cylinders)
        r = r.reshape(len(copies), N, -1)
        if self.ranges_see_uavs:
            teammate_ranges(self.pos[sel], self.alive[sel], dirs, self.radius, r)
        if self.range_noise > 0.0:
            for k, b in enumerate(copies):
                r[k] += self.rngs[b].normal(0.0, self.range_noise, size=r[k].shape)
            np.clip(r, 0.0, self.max_range, out=r)
        if rows is None:
            self.sensing.read(r, self.max_range, self.pos, self.vel, self.quat)
            self.ranges = r
        else:
            self.sensing.read(r, self.max_range, self.pos[rows], self.vel[rows],
                              self.quat[rows], rows)
            self.ranges = self.ranges.copy()
            self.ranges[rows] = r

    # ------------------------------------------------------------------ test & log helpers
    def place_uav(self, copy: int, uav: int, position: Sequence[float],
                  velocity: Sequence[float] = (0.0, 0.0, 0.0), yaw: float = 0.0) -> None:
        """Put one UAV at a pose (level attitude, hover motors); for tests and tools."""
        k = copy * self.n_uavs + uav
        self._quad.pos[k] = position
        self._quad.vel[k] = velocity
        self._quad.quat[k] = (np.cos(yaw / 2.0), 0.0, 0.0, np.sin(yaw / 2.0))
        self._quad.omega[k] = 0.0
        self._quad.motor[k] = self.params.hover_input
        self._ctrl_mem[k] = 0.0

    def _record(self) -> None:
        """Append one log sample of copy 0."""
        self._samples.append(
            (
                float(self.times[0]),
                self.pos[0].copy(),
                self.vel[0].copy(),
                self.euler[0].copy(),
                self.omega[0].copy(),
                self.motor[0].copy(),
                self.power[0].copy(),
                self.energy[0].copy(),
                self.alive[0].copy(),
                self.target_pos[0].copy(),
                self.detected[0].copy(),
            )
        )

    def episode_log(self, copy: int = 0) -> EpisodeLog:
        """The episode so far as an :class:`EpisodeLog` (series only for a logging copy 0)."""
        if not self._samples or copy != 0:
            raise ValueError("this simulation keeps no log for that copy (log=False)")
        cols = list(zip(*self._samples, strict=True))
        t = np.array(cols[0])
        stacked = [np.stack(c) for c in cols[1:]]
        return EpisodeLog(
            t=t,
            pos=stacked[0],
            vel=stacked[1],
            euler=stacked[2],
            omega=stacked[3],
            motor=stacked[4],
            power=stacked[5],
            energy=stacked[6],
            alive=stacked[7],
            target_pos=stacked[8],
            detected=stacked[9],
            coverage_bits=self.coverage_bits[copy].copy(),
            first_seen=self.first_seen[copy].copy(),
            detect_time=self.detect_time[copy].copy(),
            detected_by=self.detected_by[copy].copy(),
            path_length=self.path_length[copy].copy(),
            energy_final=self.energy[copy].copy(),
            collided=self.collided[copy].copy(),
            out_of_bounds=self.out_of_bounds[copy].copy(),
            lost_time=self.lost_time[copy].copy(),
            min_separation=float(self.min_separation[copy]),
            threat_exposure=self.threat_exposure[copy].copy(),
            min_obstacle_distance=self.min_obstacle_distance[copy].copy(),
            reports=self.reports[copy].copy(),
            steps=int(self.step_counts[copy]),
            grid_origin=np.asarray(self.grid.origin, dtype=np.float64),
            grid_cell=float(self.grid.cell),
            grid_shape=np.asarray(self.grid.shape, dtype=np.int64),
            bounds=self.bounds.copy(),
            boxes=np.asarray(self.world.boxes).copy(),
            cylinders=np.asarray(self.world.cylinders).copy(),
            target_value=np.asarray(self.target_value, dtype=np.float64),
            target_high=np.asarray(self.target_high, dtype=np.bool_),
            threat_radius=np.asarray(self.threat_radius, dtype=np.float64),
            report_sigma=np.asarray(self.report_sigma, dtype=np.float64),
            target_ids=[t.id for t in self.scenario.targets],
            scenario_name=self.scenario.name,
            seed=self.seeds[copy],
            decision_dt=self.decision_dt,
            physics_dt=self.physics_dt,
            events=list(self.events[copy]),
            view_angle_deg=self._view_angle_deg,
            camera_gimbal=self._gimbal,
        )


class Simulation:
    """One episode of a scenario: a :class:`BatchSimulation` with B = 1 and a log.

    Array attributes are those of the batch without the leading copy axis (views, so
    writing into them changes the simulation).
    """

    _BATCHED = (
        "pos", "vel", "quat", "omega", "motor", "euler", "alive", "power", "energy",
        "path_length", "collided", "out_of_bounds", "failed", "lost_time", "ranges",
        "target_pos", "reports", "detected", "detect_time", "detected_by", "in_view",
        "coverage_bits", "first_seen", "threat_exposure", "min_obstacle_distance",
        "detect_pos", "seen_time", "seen_pos",
    )

    def __init__(self, scenario: Scenario, seed: int = 0, *, log: bool = True,
                 gains: ControllerGains | None = None) -> None:
        self.batch = BatchSimulation(scenario, [seed], log=log, gains=gains)

    def __getattr__(self, name: str) -> object:
        batch = self.__dict__.get("batch")
        if batch is None:
            raise AttributeError(name)
        if name in Simulation._BATCHED:
            return getattr(batch, name)[0]
        return getattr(batch, name)

    @property
    def seed(self) -> int:
        """The episode seed."""
        return self.batch.seeds[0]

    @property
    def min_separation(self) -> float:
        """Closest approach of two alive UAVs so far, m (inf with one UAV)."""
        return float(self.batch.min_separation[0])

    @property
    def events(self) -> list[dict[str, object]]:
        """Collisions and losses so far: dicts ``{t, kind, uav, detail}``."""
        return self.batch.events[0]

    @property
    def log(self) -> EpisodeLog:
        """The episode log so far."""
        return self.batch.episode_log(0)

    def reset(self, seed: int | None = None) -> None:
        """Start the episode anew (with a new seed if given)."""
        self.batch.reset(None if seed is None else [seed])

    def step(self, commands: Commands) -> None:
        """Advance one decision period under one command per UAV."""
        self.batch.step(commands)

    def place_uav(self, uav: int, position: Sequence[float],
                  velocity: Sequence[float] = (0.0, 0.0, 0.0), yaw: float = 0.0) -> None:
        """Put UAV ``uav`` at a pose (level, hovering motors); for tests and tools."""
        self.batch.place_uav(0, uav, position, velocity, yaw)
