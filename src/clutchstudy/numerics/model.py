"""Assemble a vehicle's parameters into the numbers the drive-off integrator uses.

Everything is computed by the relation functions of the physical modules;
this module only wires them together (no new physics), for one vehicle or
many at once: a :class:`DriveOffModel` has one member per vehicle.
"""
from __future__ import annotations

import dataclasses
import functools
import types
from dataclasses import dataclass

import numpy as np

from ..base.parameters import VehicleSpec, stack_parameters
from ..physics import automated, clutch, driveline, engine, resistance, thermal
from ..physics.statespace import repeated_step, zero_order_hold
from ..vehicles.vehicle import drag_terms, dynamic_radius_of
from . import launch
from .integrator import KernelInputs

#: Integration step of the drive-off, s.  The driveline is discretised
#: exactly (zero-order hold), so the step only limits the engine, pedal and
#: lock-up timing.  The error falls with the square of the step; at 2 ms slip
#: time and energy are within 2e-5 of the tight solve_ivp baseline
#: (``clutchstudy bench``; tests/test_driveoff.py checks the convergence).
DEFAULT_STEP = 2.0e-3

#: Give up on a drive-off that has not synchronised after this long, s
#: (the longest zone the driver's search considers, 30 s, and its lock-up check).
MAX_DRIVEOFF_TIME = 45.0


@dataclass(frozen=True)
class ReducedDriveline:
    """The driveline reduced to the input shaft (erratum 3 resolved)."""

    input_inertia: float  #: I_T, kg m²
    final_drive_inertia: float  #: I_D,R = I_D / i_t², kg m²
    vehicle_inertia: float  #: I_V,R = I_V / (i_t i_f)², kg m²
    propeller_stiffness: float  #: K_P,R, N m/rad
    propeller_damping: float  #: C_P,R, N m s/rad
    drive_stiffness: float  #: K_D,R, N m/rad
    drive_damping: float  #: C_D,R, N m s/rad
    total_ratio: float  #: i_t i_f
    dynamic_radius: float  #: r_dyn, m

    @property
    def rigid_inertia(self):
        """J_eq of the rigid driveline at the input shaft, kg m²."""
        return self.input_inertia + self.final_drive_inertia + self.vehicle_inertia


def tyre_dynamic_radius(vehicle: VehicleSpec) -> float:
    """Dynamic radius of the vehicle's tyres, m: the file's, or by Eq. 15 from the tyre."""
    return dynamic_radius_of(vehicle.body)


@dataclass(frozen=True)
class DrivelineElements:
    """The driveline's shafts and vehicle inertia as they are, before reduction to the input shaft."""

    propeller_stiffness: float  #: K_P, N m/rad (Eq. 5)
    drive_stiffness: float  #: K_D, every driven axle's pair of drive shafts in parallel, N m/rad (Eqs. 8, 9)
    drive_damping: float  #: C_D, the same shafts' damping, N m s/rad
    vehicle_inertia: float  #: I_V at the wheels, kg m² (Eq. 12)


def driveline_elements(vehicle: VehicleSpec) -> DrivelineElements:
    """K_P, K_D, C_D and I_V of a vehicle (Eqs. 5, 8, 9, 12): what :func:`reduce_driveline` reduces."""
    d = vehicle.driveline
    prop = d.propeller_shaft
    shafts = (d.drive_shaft_left, d.drive_shaft_right)
    # Each driven axle has its own pair of drive shafts; all pairs act in parallel.
    drive_stiffness = d.driven_axles * driveline.parallel_stiffness(
        *(driveline.shaft_stiffness(s.outer_diameter, s.inner_diameter, s.length, s.shear_modulus) for s in shafts))
    return DrivelineElements(
        propeller_stiffness=driveline.shaft_stiffness(prop.outer_diameter, prop.inner_diameter, prop.length,
                                                      prop.shear_modulus),
        drive_stiffness=drive_stiffness,
        drive_damping=d.driven_axles * driveline.parallel_stiffness(*(s.damping for s in shafts)),
        vehicle_inertia=driveline.vehicle_inertia(vehicle.body.mass, tyre_dynamic_radius(vehicle), d.wheel_inertia,
                                                  d.driven_wheels),
    )


def reduce_driveline(vehicle: VehicleSpec) -> ReducedDriveline:
    """Reduce inertias, stiffnesses and damping to the input shaft (Eqs. 5-12)."""
    d = vehicle.driveline
    i_t, i_tf = d.gear_ratio, d.gear_ratio * d.final_drive_ratio
    r_dyn = tyre_dynamic_radius(vehicle)
    elements = driveline_elements(vehicle)
    k_p, k_d, c_d, i_v = (elements.propeller_stiffness, elements.drive_stiffness, elements.drive_damping,
                          elements.vehicle_inertia)
    prop = d.propeller_shaft
    return ReducedDriveline(
        input_inertia=d.input_inertia,
        final_drive_inertia=driveline.reduce_to_input_shaft(d.final_drive_inertia, i_t),
        vehicle_inertia=driveline.reduce_to_input_shaft(i_v, i_tf),
        propeller_stiffness=driveline.reduce_to_input_shaft(k_p, i_t),
        propeller_damping=driveline.reduce_to_input_shaft(prop.damping, i_t),
        drive_stiffness=driveline.reduce_to_input_shaft(k_d, i_tf),
        drive_damping=driveline.reduce_to_input_shaft(c_d, i_tf),
        total_ratio=i_tf,
        dynamic_radius=r_dyn,
    )


def reduced_resistance(vehicle: VehicleSpec, reduced_wheel_speed):
    """Road load reduced to the input shaft at a reduced wheel speed, N m (Eqs. 13-20)."""
    red = reduce_driveline(vehicle)
    return _reduced_resistance(vehicle, red, reduced_wheel_speed)


def _reduced_resistance(vehicle, red, reduced_wheel_speed):
    road, body = vehicle.road, vehicle.body
    speed = np.asarray(reduced_wheel_speed) / red.total_ratio * red.dynamic_radius
    rho = resistance.air_density(road.ambient_pressure, road.ambient_temperature)
    force = resistance.total_resistance_force(speed, body.mass, road.grade, road.surface_coefficient,
                                              *drag_terms(body), rho)
    return resistance.reduced_resistance_torque(resistance.resistance_torque(force, red.dynamic_radius),
                                                vehicle.driveline.gear_ratio, vehicle.driveline.final_drive_ratio)


def resistance_polynomial(vehicle: VehicleSpec, red: ReducedDriveline):
    """Coefficients (c0, c1, c2) with T_R,R = c0 + c1 ω_W + c2 ω_W², exact.

    Floats for one vehicle, arrays for a stacked one
    (:func:`clutchstudy.base.parameters.stack_parameters`).

    Eqs. 13-20 are a quadratic in speed (rolling linear, aerodynamic
    quadratic), so three evaluations of the resistance functions determine it.
    """
    # Speeds along a leading axis, so that a stacked vehicle gives one polynomial per member.
    speeds = np.array([0.0, 1.0, 2.0]).reshape((3,) + (1,) * np.ndim(red.total_ratio))
    t0, t1, t2 = _reduced_resistance(vehicle, red, speeds)
    c2 = (t2 - 2.0 * t1 + t0) / 2.0
    c1 = t1 - t0 - c2
    if np.ndim(t0) == 0:
        return float(t0), float(c1), float(c2)
    return t0, c1, c2


def driveline_modes(red: ReducedDriveline, engine_inertia, step: float):
    """Discrete driveline for the four clutch/vehicle modes.

    Locked, the engine turns with the input shaft, so its inertia joins I_T
    and the input torque is the engine's; held, the vehicle does not move.
    ``red`` may hold arrays (one driveline per element, see
    :func:`build_model_stack`); the modes are then stacked along axis -3.

    Returns
    -------
    phi : ndarray, shape red.shape + (4, 5, 5)
    gamma : ndarray, shape red.shape + (4, 5, 2)
    """
    systems = [driveline.reduced_state_matrices(first_inertia, red.final_drive_inertia, red.vehicle_inertia,
                                                red.propeller_stiffness, red.propeller_damping,
                                                red.drive_stiffness, red.drive_damping, held=held)
               for first_inertia in (red.input_inertia, red.input_inertia + engine_inertia)
               for held in (False, True)]
    A = np.stack([a for a, _ in systems], axis=-3)
    B = np.stack([b for _, b in systems], axis=-3)
    return zero_order_hold(A, B, step)


#: Shortest hold that counts as a lasting lock-up when the locked driveline has no oscillatory mode, s.
MINIMUM_HOLD_TIME = 0.2


def lockup_hold_time(red: ReducedDriveline, engine_inertia):
    """How long a lock-up must hold to count as the synchronisation, s.

    One period of the slowest torsional mode of the locked driveline (engine
    and input shaft against the vehicle through the drive shafts): by then the
    wind-up that a fast engagement stores has swung back once, so a lock that
    survives it is not the brief first touch of a light input shaft.  About
    1.5 s for the reference truck in first gear.  Broadcasts over a ``red``
    holding arrays.
    """
    A, _ = driveline.reduced_state_matrices(red.input_inertia + engine_inertia, red.final_drive_inertia,
                                            red.vehicle_inertia, red.propeller_stiffness, red.propeller_damping,
                                            red.drive_stiffness, red.drive_damping)
    frequencies = np.abs(np.linalg.eigvals(A).imag)
    slowest = np.where(frequencies > 1e-9, frequencies, np.inf).min(axis=-1)
    return np.maximum(MINIMUM_HOLD_TIME, 2.0 * np.pi / slowest)


def thermal_network(vehicle: VehicleSpec, cooling: bool):
    """Continuous thermal network (A, B) with the slipping or the cooling conductances."""
    th = vehicle.thermal
    capacities = thermal.heat_capacities(th)
    if cooling:
        conductances = (th.plate_conductance_cooling, th.flywheel_conductance_cooling, th.housing_conductance_cooling)
    else:
        conductances = (th.plate_conductance, th.flywheel_conductance, th.housing_conductance)
    return thermal.network_matrices(*capacities, *conductances, th.plate_heat_fraction)


@dataclass(frozen=True)
class DriveOffModel:
    """The numbers the compiled integrator needs for the drive-offs of n members on one step.

    Every field but ``step`` has a first axis of members: a single
    drive-off's model is one of one member (:func:`build_model`), a
    batch's one of many (:func:`build_model_stack`,
    :mod:`clutchstudy.simulation.batch`).  :attr:`single` reads the numbers
    of a model of one; :meth:`take` picks members.
    """

    vehicles: list  #: one VehicleSpec per member
    step: float  #: s, shared by every member
    reduced: ReducedDriveline  #: each field an array of shape (n,)
    torque_per_unit_force: np.ndarray  #: (n,), N R_mean, m, so that T_C = μ F × this
    friction_area: np.ndarray  #: (n,), total friction area of all faces (Eq. 35), m²
    resistance: np.ndarray  #: (n, 3), coefficients c0, c1, c2 of the reduced resistance polynomial
    driveline_phi: np.ndarray  #: (n, 4, 5, 5), modes slipping/moving, slipping/held, locked/moving, locked/held
    driveline_gamma: np.ndarray  #: (n, 4, 5, 2)
    thermal_phi: np.ndarray  #: (n, 3, 3), while slipping
    thermal_gamma: np.ndarray  #: (n, 3, 2), inputs friction power and ambient temperature
    thermal_a_slipping: np.ndarray  #: (n, 3, 3), continuous network while slipping
    thermal_b_slipping: np.ndarray  #: (n, 3, 2)
    thermal_a_cooling: np.ndarray  #: (n, 3, 3), continuous network between drive-offs
    thermal_b_cooling: np.ndarray  #: (n, 3, 2)
    lockup_hold_time: np.ndarray  #: (n,), s, see :func:`lockup_hold_time`

    def __len__(self):
        return len(self.vehicles)

    @functools.cached_property
    def parameters(self):
        """The members' vehicles as one (:func:`clutchstudy.base.parameters.stack_parameters`), or None;
        stacked once."""
        return stack_parameters(self.vehicles)

    @functools.cached_property
    def launch(self) -> launch.LaunchTorques:
        """Every member's launch torques (:func:`clutchstudy.numerics.launch.launch_torques`), arrays of shape (n,)."""
        n = len(self)
        if self.parameters is not None:
            torques = launch.launch_torques(self.parameters, self.reduced, self.resistance[:, 0])
            return launch.LaunchTorques(*(np.array(np.broadcast_to(t, (n,)), dtype=float) for t in torques))
        # Members that differ in a table or a name: one at a time (a member alone always stacks).
        each = [self.take([i]).launch for i in range(n)]
        return launch.LaunchTorques(*(np.concatenate(t) for t in zip(*each)))

    @functools.cached_property
    def kernel(self) -> KernelInputs:
        """The compiled drive-off's input bundle of every member, every step of the hold checked (the single
        drive-off's numerics, :func:`kernel_inputs`)."""
        return kernel_inputs(self)

    @functools.cached_property
    def single(self) -> types.SimpleNamespace:
        """The numbers of a model of one member, without the member axis: what code about one drive-off reads.

        ``vehicle`` (its VehicleSpec), ``step``, ``launch`` (a
        :class:`clutchstudy.numerics.launch.LaunchTorques` of floats) and every
        other field of the model at the member (:func:`member_values`: numbers
        as floats, the reduced driveline of floats, matrices without the axis).

        Raises
        ------
        ValueError
            The model has more members than one (:meth:`take` one first).
        """
        if len(self) != 1:
            raise ValueError(f"a model of {len(self)} members has no single member's numbers: take one first")
        return types.SimpleNamespace(vehicle=self.vehicles[0], step=self.step, launch=member_values(self.launch, 0),
                                     reduced=member_values(self.reduced, 0),
                                     **{name: member_values(getattr(self, name), 0) for name in _STACKED_ARRAYS})

    def take(self, indices) -> "DriveOffModel":
        """The members at ``indices`` (repeats allowed), as a new model."""
        indices = np.asarray(indices, dtype=np.int64)
        arrays = {name: getattr(self, name)[indices] for name in _STACKED_ARRAYS}
        return DriveOffModel(vehicles=[self.vehicles[i] for i in indices], step=self.step,
                             reduced=_reduced_from(lambda name: getattr(self.reduced, name)[indices]), **arrays)

    @classmethod
    def concatenate(cls, models):
        """The members of ``models`` in order, as one model (models built or changed apart); they must share
        one step."""
        models = list(models)
        steps = {m.step for m in models}
        if len(steps) != 1:
            raise ValueError(f"models of one batch must share one step, got {sorted(steps)}")
        arrays = {name: np.concatenate([getattr(m, name) for m in models]) for name in _STACKED_ARRAYS}
        return cls(vehicles=[v for m in models for v in m.vehicles], step=steps.pop(),
                   reduced=_reduced_from(lambda name: np.concatenate([getattr(m.reduced, name) for m in models])),
                   **arrays)


#: The DriveOffModel fields that are plain arrays with a first axis of members.
_STACKED_ARRAYS = tuple(f.name for f in dataclasses.fields(DriveOffModel)
                        if f.name not in ("vehicles", "step", "reduced"))


def member_values(values, i: int):
    """Member ``i`` of ``values``, whose numbers have a first axis of members.

    An array of one number per member gives a float, an array of more
    (a matrix per member) the member's; a dataclass or named tuple of
    such arrays (a :class:`ReducedDriveline`, launch torques) gives one
    of the same type, field by field.
    """
    if dataclasses.is_dataclass(values):
        return type(values)(**{f.name: member_values(getattr(values, f.name), i) for f in dataclasses.fields(values)})
    if isinstance(values, tuple):
        return type(values)(*(member_values(v, i) for v in values))
    return float(values[i]) if np.ndim(values) == 1 else values[i]


def _reduced_from(value_of):
    """A ReducedDriveline whose every field is ``value_of(field name)``."""
    return ReducedDriveline(**{f.name: value_of(f.name) for f in dataclasses.fields(ReducedDriveline)})


def _per_member(value, n, core=0):
    """``value`` with a first axis of n members: repeated if it is one member's (``core`` dimensions).

    Dataclasses of numbers (a ReducedDriveline) go field by field; a tuple
    of numbers (the resistance polynomial) becomes a last axis.
    """
    if dataclasses.is_dataclass(value):
        return type(value)(**{f.name: _per_member(getattr(value, f.name), n) for f in dataclasses.fields(value)})
    if isinstance(value, tuple):
        return np.stack([_per_member(v, n) for v in value], axis=-1)
    value = np.asarray(value, dtype=float)
    if value.ndim == core:
        # Repeated, not a broadcast view: a model of one member would pass a read-only view to the
        # compiled integrator, which compiles a read-only array as a type of its own.
        return np.tile(value, (n,) + (1,) * core)
    return np.ascontiguousarray(value)


def build_model_stack(vehicles, step: float = DEFAULT_STEP) -> DriveOffModel:
    """The model of many vehicles at once, one member per vehicle: :func:`build_model` of them all.

    The vehicles are stacked (:func:`clutchstudy.base.parameters.stack_parameters`)
    and every relation evaluated once for all of them; the four driveline
    modes, the two thermal networks and the lock-up hold times of all members
    are then discretised in one compiled call.  Members whose non-numeric
    fields differ (another tyre, say) are reduced one by one, then stacked.
    """
    vehicles = list(vehicles)
    n = len(vehicles)
    stacked = stack_parameters(vehicles)
    if stacked is None:
        return DriveOffModel.concatenate([build_model_stack([v], step) for v in vehicles])
    c = stacked.clutch
    red = _per_member(reduce_driveline(stacked), n)
    engine_inertia = _per_member(stacked.engine.inertia, n)
    # Contiguous copies of the discrete matrices (views into one exponential each): the compiled
    # integrator runs about 1 % faster on them.
    phis, gammas = map(np.ascontiguousarray, driveline_modes(red, engine_inertia, step))
    a_slip, b_slip = (_per_member(m, n, core=2) for m in thermal_network(stacked, cooling=False))
    th_phi, th_gamma = map(np.ascontiguousarray, thermal.discrete_network(a_slip, b_slip, step))
    a_cool, b_cool = (_per_member(m, n, core=2) for m in thermal_network(stacked, cooling=True))
    model = DriveOffModel(
        vehicles=vehicles,
        step=step,
        reduced=red,
        torque_per_unit_force=_per_member(
            c.faces * clutch.mean_radius(c.outer_radius, c.inner_radius, c.mean_radius_model), n),
        friction_area=_per_member(clutch.friction_area(c.outer_radius, c.inner_radius, c.faces), n),
        resistance=_per_member(tuple(resistance_polynomial(stacked, red)), n),
        driveline_phi=phis,
        driveline_gamma=gammas,
        thermal_phi=th_phi,
        thermal_gamma=th_gamma,
        thermal_a_slipping=a_slip,
        thermal_b_slipping=b_slip,
        thermal_a_cooling=a_cool,
        thermal_b_cooling=b_cool,
        lockup_hold_time=lockup_hold_time(red, engine_inertia),
    )
    model.__dict__["parameters"] = stacked  # the cached property, already computed
    return model


def build_model(vehicle: VehicleSpec, step: float = DEFAULT_STEP) -> DriveOffModel:
    """Everything the integrator needs for ``vehicle`` at integration step ``step``: a model of one member
    (its numbers :attr:`DriveOffModel.single`)."""
    return build_model_stack([vehicle], step)


def launch_vehicles(vehicles, profiles) -> list:
    """Each vehicle as a launch with its profile sees it: for the automated launch, the engine's governed
    speed (``driver.launch_speed``) is the TCU's engagement speed; a pedal profile's vehicle is itself.

    The TCU engages at VECTO's clutch closing speed
    (:func:`clutchstudy.physics.automated.engagement_speed`) and raises it,
    up to rated speed, until the engine sustains the torque the launch needs
    to start (the least of the torque of ``driver.start_acceleration`` and
    the adhesion's, :mod:`clutchstudy.numerics.launch`) with
    ``driver.start_torque_reserve`` of its torque to spare
    (:func:`clutchstudy.numerics.launch.reserved_engagement_speed`): VECTO's
    rule for the start gear of a truck, read for the engine speed of a given gear.
    Members that share their tables are computed at once.
    """
    vehicles = list(vehicles)
    return _at_engagement_speed(vehicles, [i for i, p in enumerate(profiles) if automated.is_automated(p)])


def idle_launch_vehicles(vehicles) -> list:
    """Each vehicle with the launch speed of a pedal driver who starts at idle: ``driver.launch_speed`` the
    lowest engine speed, from the clutch closing speed just above idle up, at which the engine sustains the
    start with its torque reserve (the TCU's rule of :func:`launch_vehicles`).

    Truck makers' operator's manuals tell the driver to engage the clutch
    with the engine at or near idle in a starting gear low enough for it,
    and to add throttle as the clutch engages on an incline: a governor
    held just above idle on the flat and a little downhill, higher as the
    grade and the load rise.
    """
    vehicles = list(vehicles)
    return _at_engagement_speed(vehicles, list(range(len(vehicles))))


def _at_engagement_speed(vehicles, indices):
    """``vehicles`` with the members at ``indices`` launching at their engagement speed."""
    if not indices:
        return vehicles
    stacked = stack_parameters([vehicles[i] for i in indices])
    groups = [(indices, stacked)] if stacked is not None else [([i], vehicles[i]) for i in indices]
    out = list(vehicles)
    for members, v in groups:
        speeds = np.broadcast_to(_engagement_speed(v, len(members)), (len(members),))
        for i, speed in zip(members, speeds):
            d = vehicles[i].driver
            out[i] = dataclasses.replace(vehicles[i], driver=dataclasses.replace(d, launch_speed=float(speed)))
    return out


def launch_vehicle(vehicle: VehicleSpec, profile) -> VehicleSpec:
    """:func:`launch_vehicles` of one vehicle."""
    return launch_vehicles([vehicle], [profile])[0]


def _engagement_speed(vehicle, n):
    """The automated launch's engagement speed of a vehicle (or a stacked one of ``n`` members), rad/s."""
    e, d = vehicle.engine, vehicle.driver
    red = _per_member(reduce_driveline(vehicle), n)
    needed = launch.start_torque(vehicle, red, resistance_polynomial(vehicle, red)[0])
    return launch.reserved_engagement_speed(needed, d.start_torque_reserve, automated.closing_speed(e, d),
                                            automated.rated_speed(e.full_load_speed, e.full_load_torque),
                                            e.idle_speed, e.governor_droop, e.full_load_speed, e.full_load_torque)


def padded_tables(tables):
    """Per-member 1-D tables as one zero-padded (n, length) array and their lengths.

    The usual sweep shares one table (the same engine map, the same cushion
    curve) among all members; it is tiled without a loop.
    """
    if all(t is tables[0] for t in tables):
        return np.tile(tables[0], (len(tables), 1)), np.full(len(tables), len(tables[0]), dtype=np.int64)
    lengths = np.array([len(t) for t in tables], dtype=np.int64)
    out = np.zeros((len(tables), lengths.max()))
    for i, t in enumerate(tables):
        out[i, :lengths[i]] = t
    return out, lengths


def kernel_inputs(stack: DriveOffModel, hold_stride: int = 1, max_time: float = MAX_DRIVEOFF_TIME) -> KernelInputs:
    """The compiled drive-off's inputs for every member of ``stack``.

    ``hold_stride`` steps make one long step of the lock-up check once the
    clutch is locked and the pedal fully up (1: every step checked, as the
    single drive-off does).
    """
    vs = stack.vehicles
    n = len(vs)
    # A sweep's members share their tables: stacked, every number is read (and the governor gain computed)
    # for all members at once.
    stacked = stack.parameters

    def each(get):
        if stacked is not None:
            return np.array(np.broadcast_to(get(stacked), (n,)), dtype=float)
        return np.array([get(v) for v in vs], dtype=float)

    wot_speed, wot_points = padded_tables([v.engine.full_load_speed for v in vs])
    wot_torque, _ = padded_tables([v.engine.full_load_torque for v in vs])
    cushion_travel, cushion_points = padded_tables([v.clutch.cushion_travel for v in vs])
    cushion_force, _ = padded_tables([v.clutch.cushion_force for v in vs])
    launch_speed = each(lambda v: v.driver.launch_speed)
    gain = each(lambda v: engine.governor_gain(v.driver.launch_speed, v.engine.governor_droop,
                                               v.engine.full_load_speed, v.engine.full_load_torque))
    red = stack.reduced
    return KernelInputs(
        torque_per_force=np.asarray(stack.torque_per_unit_force, dtype=float),
        mu_nominal=each(lambda v: v.clutch.friction_coefficient),
        fade_temperature=each(lambda v: v.clutch.fade_temperature),
        fade_rate=each(lambda v: v.clutch.fade_rate),
        mu_minimum=each(lambda v: v.clutch.minimum_friction_coefficient),
        cushion_travel=cushion_travel, cushion_force=cushion_force, cushion_points=cushion_points,
        modulation_end_travel=each(lambda v: v.driver.modulation_end_travel),
        clamp_load=each(lambda v: v.clutch.clamp_load),
        final_release_time=each(lambda v: v.driver.final_release_time),
        torque_hold=stack.launch.hold,
        pedal_holds=np.array([launch.pedal_holds(v) for v in vs], dtype=np.bool_),
        torque_rate=np.asarray(launch.jerk_torque_rate(red.rigid_inertia, each(lambda v: v.driver.launch_jerk),
                                                       red.total_ratio, red.dynamic_radius), dtype=float),
        torque_ramp_time=each(lambda v: v.driver.torque_ramp_time),
        engine_inertia=each(lambda v: v.engine.inertia),
        wot_speed=wot_speed, wot_torque=wot_torque, wot_points=wot_points,
        stall_speed=wot_speed[:, 0].copy(),
        launch_speed=launch_speed, governor_gain=gain,
        input_inertia=np.asarray(red.input_inertia, dtype=float),
        vehicle_inertia=np.asarray(red.vehicle_inertia, dtype=float),
        k_p=np.asarray(red.propeller_stiffness, dtype=float), c_p=np.asarray(red.propeller_damping, dtype=float),
        k_d=np.asarray(red.drive_stiffness, dtype=float), c_d=np.asarray(red.drive_damping, dtype=float),
        resistance=np.ascontiguousarray(stack.resistance, dtype=float),
        ambient=each(lambda v: v.road.ambient_temperature),
        **step_inputs(stack, hold_stride, max_time),
    )


def step_inputs(stack: DriveOffModel, hold_stride: int = 1, max_time: float = MAX_DRIVEOFF_TIME) -> dict:
    """The fields of :func:`kernel_inputs` that depend on the step (``stack.step``): step counts and matrices.

    ``kernel_inputs(stack)._replace(**step_inputs(other))`` is the bundle on
    ``other``'s step, for a ``other`` that differs from ``stack`` only in its
    step and discrete matrices (the batch's coarse presolve).
    """
    n = len(stack)
    hold_phi, hold_gamma = repeated_step(stack.driveline_phi[:, 2:], stack.driveline_gamma[:, 2:], hold_stride)
    hold_th_phi, hold_th_gamma = repeated_step(stack.thermal_phi, stack.thermal_gamma, hold_stride)
    return dict(
        step=np.full(n, stack.step),
        max_steps=np.full(n, int(max_time / stack.step), dtype=np.int64),
        phi=stack.driveline_phi, gamma=stack.driveline_gamma,
        th_phi=stack.thermal_phi, th_gamma=stack.thermal_gamma,
        hold_steps=np.round(np.asarray(stack.lockup_hold_time) / stack.step).astype(np.int64),
        hold_stride=np.full(n, hold_stride, dtype=np.int64),
        hold_phi=hold_phi, hold_gamma=hold_gamma, hold_th_phi=hold_th_phi, hold_th_gamma=hold_th_gamma,
    )
