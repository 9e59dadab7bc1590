"""Type stubs of the ahc module (the extension ahc._ahc). The docstrings of the functions
themselves (``help(ahc.simulate)``) give units, defaults and examples."""

import sys
from os import PathLike
from typing import Any, Callable, Literal, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

if sys.version_info >= (3, 11):
    from typing import NotRequired, TypedDict
else:
    from typing_extensions import NotRequired, TypedDict

__version__: str

Path = Union[str, "PathLike[str]"]
Progress = Union[bool, Callable[[float, float], Any], None]
"""``None``: a bar in a notebook; ``True`` also elsewhere; ``False`` never; or ``f(done, total)``."""

# config-keys:begin (generated from ahc::params::SCHEMA by crates/ahc-io/tests/python_stub.rs)
class RigConfig(TypedDict, total=False):
    """Keys of `[rig]`."""

    # total sheave count n (crown + travelling block); falls = n - 1; odd integer 3..=41
    sheaves: int
    # hydraulic drive of simulations: sized (cheapest catalogue drive for the sheave count, as `ahc size`) or config (the [gearbox], [motor], [valve], [hpu] keys as written); one of sized, config
    drive: Literal["sized", "config"]

class PayloadConfig(TypedDict, total=False):
    """Keys of `[payload]`."""

    # payload mass m_pl [kg]; 1 <= value <= 1000000
    mass_kg: float
    # displaced volume V_pl [m³]; 0 <= value <= 1000
    volume_m3: float
    # cross-section A_pl for drag [m²]; 0 <= value <= 1000
    area_m2: float
    # drag coefficient C_d [-]; 0 <= value <= 10
    drag_coefficient: float
    # height H_p, for the submerged share in the splash zone (with a lift line) [m]; 0.01 <= value <= 100
    height_m: float
    # added mass A33 = C_A ρ V_pl of the submerged payload, with a lift line (the paper's rigid payload has none) [-]; 0 <= value <= 10
    added_mass_coefficient: float
    # slamming coefficient C_s of the payload's bottom entering the water, F = ½ ρ C_s A_pl v² [-]; 0 <= value <= 20
    slamming_coefficient: float
    # depth of the bottom below the surface over which slamming acts: the impulse is ½ ρ C_s A_pl v d_s [m]; 0 <= value <= 10
    slamming_depth_m: float

class TravellingBlockConfig(TypedDict, total=False):
    """Keys of `[travelling_block]`."""

    # travelling block body mass m_tb, sheaves excluded [kg]; 0 <= value <= 1000000
    mass_kg: float

class SheaveConfig(TypedDict, total=False):
    """Keys of `[sheave]`."""

    # mass of one sheave m_sh [kg]; 0.1 <= value <= 10000
    mass_kg: float
    # sheave tread diameter D_sh [m]; 0.05 <= value <= 5
    outer_diameter_m: float
    # bearing bore diameter D_sh_i; bearing radius R_b = D_sh_i/2 [m]; 0.005 <= value <= 2
    bore_diameter_m: float
    # bearing-pin friction coefficient μ [-]; 0 <= value <= 1
    bearing_friction: float
    # tanh smoothing width v_ε of the Coulomb friction [m/s]; 0.00001 <= value <= 0.1
    friction_velocity_m_s: float
    # sheaves braked (no rotation): for verification against locked-sheave formulas; true or false
    locked: bool

class WireConfig(TypedDict, total=False):
    """Keys of `[wire]`."""

    # rope diameter D_w [m]; 0.002 <= value <= 0.2
    diameter_m: float
    # rope mass per metre μ_w [kg/m]; 0.01 <= value <= 100
    mass_per_length_kg_m: float
    # length of one fall L_i (crown to travelling block) [m]; 1 <= value <= 10000
    fall_length_m: float
    # length of the lead line and of the dead line L_o [m]; 0.5 <= value <= 10000
    lead_length_m: float
    # metallic cross-section A_m [m²]; 0.000001 <= value <= 0.05
    metallic_area_m2: float
    # rope modulus E [Pa]; 1000000000 <= value <= 300000000000
    modulus_pa: float
    # damping time τ_c, c = τ_c·k [s]; 0 <= value <= 1
    damping_time_s: float
    # minimum breaking load MBL [N]; 1000 <= value <= 100000000
    min_breaking_load_n: float
    # required safety factor against MBL [-]; 1 <= value <= 100
    design_safety_factor: float
    # falls are in water (buoyant wire); lead and dead line are in air; true or false
    falls_submerged: bool

class CompensatorConfig(TypedDict, total=False):
    """Keys of `[compensator]`."""

    # compensation family: active (the paper's drum drive alone), passive (gas-spring cylinders under the crown, the drum only lowers and holds) or semi-active (both: the drum corrects what the cylinders leave); one of active, passive, semi-active
    kind: Literal["active", "passive", "semi-active"]
    # compensator cylinders n_c carrying the crown, each with its own gas volume; integer 1..=16
    cylinders: int
    # piston bore of one cylinder; 0 = the smallest whose gas pressure at full stroke stays within compensator.pressure_rating_bar (a sized design takes the catalogue's next bore) [m]; 0 <= value <= 2
    bore_m: float
    # cylinder stroke S, at least the design heave 2 × heave.amplitude_m; the static load sits at mid-stroke [m]; 0.1 <= value <= 30
    stroke_m: float
    # rated pressure of cylinders and gas bottles [bar]; 10 <= value <= 700
    pressure_rating_bar: float
    # undamped natural period of the load on the gas spring, T = 2π sqrt(M_eff / k), which sets the gas volume V_0 [s]; 1 <= value <= 1000
    spring_period_s: float
    # polytropic exponent n of the gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]; 1 <= value <= 1.4
    gas_exponent: float
    # pressure drop of the orifice between cylinder and gas volume at a stroke speed of 1 m/s, Δp = K_or |q| q [bar]; 0 <= value <= 200
    orifice_drop_bar: float
    # Coulomb seal friction F_c of one cylinder as a share of its static load [-]; 0 <= value <= 0.5
    seal_friction_share: float
    # viscous seal friction c_f of one cylinder [N s/m]; 0 <= value <= 100000000
    viscous_friction_n_s_m: float
    # tanh smoothing width v_ε of the seal friction [m/s]; 0.00001 <= value <= 0.1
    friction_velocity_m_s: float
    # stiffness of the end stops past either end of the stroke [N/m]; 1000 <= value <= 10000000000
    end_stop_stiffness_n_m: float
    # mass of the moving crown frame on the cylinders, its sheaves excluded [kg]; 0 <= value <= 1000000
    crown_mass_kg: float
    # semi-active: share of the rig's heave (from the MRU) the drum is sized for and compensates, the gas springs left the rest; 1 = the drum compensates the crown's whole motion (MRU and stroke sensor) [-]; 0.05 <= value <= 1
    drum_share: float
    # semi-active: close the cylinders' lock valve when load case 2's lowering starts, so that the drum alone lowers and sets the payload down on a crown fixed to the rig; true or false
    lock_for_landing: bool

class CostConfig(TypedDict, total=False):
    """Keys of `[cost]`."""

    # hours a year the compensator works [h]; 0 <= value <= 8760
    operating_hours_per_year: float
    # price of one kWh drawn by the HPU, in the cost model's units (the paper's Table 4 units) [1/kWh]; 0 <= value <= 1
    energy_price_per_kwh: float
    # service life over which the energy is counted [years]; 0 <= value <= 100
    years: float
    # yearly rate that discounts later years' energy to today [-]; 0 <= value <= 1
    discount_rate: float

class DrumConfig(TypedDict, total=False):
    """Keys of `[drum]`."""

    # drum barrel diameter d_D [m]; 0.1 <= value <= 10
    diameter_m: float
    # drum barrel width B_d [m]; 0.05 <= value <= 10
    width_m: float
    # barrel wall thickness h_D [m]; 0.002 <= value <= 1
    wall_thickness_m: float
    # end disk diameter d_DE [m]; 0.1 <= value <= 20
    end_disk_diameter_m: float
    # end disk thickness [m]; 0.002 <= value <= 1
    end_disk_thickness_m: float
    # drum material density [kg/m³]; 1000 <= value <= 20000
    density_kg_m3: float

class SeabedConfig(TypedDict, total=False):
    """Keys of `[seabed]`."""

    # seabed level x_sb below the initial payload position [m]; -1000 <= value <= 0
    position_m: float
    # seabed spring k_sb [N/m]; 0 <= value <= 10000000000
    stiffness_n_m: float
    # seabed damper c_sb [N s/m]; 0 <= value <= 100000000
    damping_n_s_m: float

class EnvironmentConfig(TypedDict, total=False):
    """Keys of `[environment]`."""

    # sea water density ρ [kg/m³]; 0 <= value <= 1500
    water_density_kg_m3: float
    # gravity g [m/s²]; 1 <= value <= 30
    gravity_m_s2: float
    # water depth d: the seabed of a lift at depth lies at −d below the mean water level (with a lift line; the paper's rig uses seabed.position_m) [m]; 1 <= value <= 10000
    water_depth_m: float
    # height of the hook (travelling block) above the mean water level at rest, with a lift line [m]; -10000 <= value <= 1000
    hook_height_m: float

class LineConfig(TypedDict, total=False):
    """Keys of `[line]`."""

    # unstretched length L of the lift line between hook and payload; 0 = the payload hangs from the block as in the paper [m]; 0 <= value <= 10000
    length_m: float
    # rope diameter d_w: its displaced area π d²/4 and its skin friction [m]; 0.001 <= value <= 1
    diameter_m: float
    # rope mass per metre μ [kg/m]; 0.01 <= value <= 1000
    mass_per_length_kg_m: float
    # axial stiffness EA [N]; 10000 <= value <= 100000000000
    axial_stiffness_n: float
    # axial damping time τ_a, c = τ_a EA/ℓ [s]; 0 <= value <= 1
    damping_time_s: float
    # tangential (skin-friction) drag coefficient C_t, ½ ρ C_t π d ℓ |v| v per element [-]; 0 <= value <= 1
    tangential_drag_coefficient: float
    # largest element length when line.elements = 0 [m]; 0.1 <= value <= 10000
    max_element_length_m: float
    # element count K; 0 = the fewest of at most line.max_element_length_m; integer 0..=1000
    elements: int
    # minimum breaking load of the lift line MBL [N]; 1000 <= value <= 1000000000
    min_breaking_load_n: float
    # required safety factor of the lift line against its MBL [-]; 1 <= value <= 100
    design_safety_factor: float

class LiftConfig(TypedDict, total=False):
    """Keys of `[lift]`."""

    # in air, the payload's bottom this far above the mean water level; after the splash zone, its top this far below it [m]; 0.1 <= value <= 100
    clearance_m: float
    # lowering speed through the splash zone [m/s]; 0.01 <= value <= 5
    splash_speed_m_s: float
    # largest acceleration of the lowering through the splash zone [m/s²]; 0.01 <= value <= 5
    splash_accel_m_s2: float
    # height of the payload's bottom above the seabed when the landing at depth starts [m]; 0.5 <= value <= 100
    landing_height_m: float
    # depth of the payload's bottom below the mean water level in `simulate --scenario station`, above the seabed [m]; 1 <= value <= 10000
    station_depth_m: float

class HeaveConfig(TypedDict, total=False):
    """Keys of `[heave]`."""

    # rig heave amplitude A [m]; 0 <= value <= 20
    amplitude_m: float
    # rig heave frequency f [Hz]; up to 2 Hz, past the resonances of 9 sheaves and more; 0.01 <= value <= 2
    frequency_hz: float

class SeaConfig(TypedDict, total=False):
    """Keys of `[sea]`."""

    # what moves the rig: the [heave] sinusoid, a JONSWAP or Pierson–Moskowitz sea, or a measured time series (sea.file); one of sinusoid, jonswap, pierson-moskowitz, time-series
    kind: Literal["sinusoid", "jonswap", "pierson-moskowitz", "time-series"]
    # significant wave height Hs [m]; 0.05 <= value <= 20
    significant_wave_height_m: float
    # spectral peak period Tp [s]; 2 <= value <= 30
    peak_period_s: float
    # JONSWAP peak enhancement γ: 0 = DNV-RP-C205's rule from Hs and Tp, else 1 ≤ γ ≤ 10 (0 < γ < 1 is refused); 0 <= value <= 10
    gamma: float
    # harmonic components of the irregular sea; integer 10..=5000
    components: int
    # seed of the random frequencies, phases and amplitudes, each from its own stream (same seed, same sea); integer 0..=9223372036854775807
    seed: int
    # fixed (a_k = sqrt(2 E_k): every record has the spectrum's m0) or random (Rayleigh a_k: a real sea's seed-to-seed spread, for statistics over seeds); one of fixed, random
    amplitudes: Literal["fixed", "random"]
    # measured rig motion for kind = "time-series": CSV t_s,heave_m[,heave_velocity_m_s[,heave_accel_m_s2]], relative to the config file; a string
    file: str

class VesselConfig(TypedDict, total=False):
    """Keys of `[vessel]`."""

    # vessel response: "unit" (the rig follows the wave), "example-supply" (shipped, illustrative) or a CSV RAO table; a string
    rao: str
    # crane tip's longitudinal offset from the motion reference point x_t [m]; -500 <= value <= 500
    crane_tip_x_m: float
    # crane tip's transverse offset y_t [m]; -200 <= value <= 200
    crane_tip_y_m: float
    # wave heading β: 180 head seas, 90 beam seas [deg]; 0 <= value <= 360
    heading_deg: float

class SlipConfig(TypedDict, total=False):
    """Keys of `[slip]`."""

    # wire-sheave friction μ_wsh [-]; 0.01 <= value <= 1
    wire_sheave_friction: float
    # wrap angle β [rad]; 0.1 <= value <= 20
    wrap_angle_rad: float
    # required sheave-to-wire diameter ratio D_sh/D_w [-]; 0 <= value <= 200
    min_d_over_d: float

class HpuConfig(TypedDict, total=False):
    """Keys of `[hpu]`."""

    # number of hydraulic power units in parallel; integer 1..=20
    count: int
    # supply pressure setting p_s [bar]; 10 <= value <= 700
    supply_pressure_bar: float
    # tank (return) pressure p_T, absolute [bar]; 0.5 <= value <= 20
    tank_pressure_bar: float
    # largest flow of one unit [l/min]; 0 = unlimited; 0 <= value <= 100000
    max_flow_l_min: float
    # pressure-compensator droop at full flow [bar]; 0.1 <= value <= 100
    compensator_droop_bar: float
    # supply line oil volume [l]; 0.1 <= value <= 10000
    line_volume_l: float
    # gas volume V_0 of the supply line's accumulators at their pre-charge; 0 = none (a drive sized with sizing.hpu_accumulator sets it) [l]; 0 <= value <= 10000
    accumulator_volume_l: float
    # gas pre-charge p_0 of the accumulators, below the lowest working pressure [bar]; 1 <= value <= 700
    accumulator_precharge_bar: float
    # polytropic exponent of the accumulators' gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]; 1 <= value <= 1.4
    accumulator_gas_exponent: float
    # oil in the tank and circuit that the drive's heat warms [kg]; 1 <= value <= 1000000
    oil_mass_kg: float
    # specific heat of the oil [J/(kg K)]; 500 <= value <= 5000
    oil_specific_heat_j_kg_k: float
    # heat the oil cooler removes [kW]; 0 = no cooler; 0 <= value <= 100000
    cooler_power_kw: float

class ValveConfig(TypedDict, total=False):
    """Keys of `[valve]`."""

    # servo valves in parallel, all driven by the same command n_sv; integer 1..=20
    count: int
    # catalogue flow of one valve at the nominal drop, full stroke [l/min]; 1 <= value <= 10000
    nominal_flow_l_min: float
    # catalogue total valve drop of the nominal flow (both edges) [bar]; 1 <= value <= 350
    nominal_pressure_drop_bar: float
    # spool natural frequency ω_v/2π [Hz]; 1 <= value <= 1000
    natural_frequency_hz: float
    # spool damping ratio ζ_v [-]; 0.05 <= value <= 5
    damping_ratio: float
    # width of the regularized square root near Δp = 0 [bar]; 0.01 <= value <= 20
    regularization_bar: float

class MotorConfig(TypedDict, total=False):
    """Keys of `[motor]`."""

    # identical motors on the gearbox input, sharing torque and flow; integer 1..=16
    count: int
    # displacement D_m of one motor [cm³/rev]; 1 <= value <= 10000
    displacement_cm3: float
    # hydromechanical efficiency η_hm [-]; 0.3 <= value <= 1
    hydromechanical_efficiency: float
    # volumetric efficiency η_vm at the sizing pressure drop and max speed [-]; 0.3 <= value <= 1
    volumetric_efficiency: float
    # largest permitted speed [rpm]; also where η_vm is rated; 10 <= value <= 20000
    max_speed_rpm: float
    # share of the leakage that goes to the case drain (external) [-]; 0 <= value <= 1
    external_leakage_share: float
    # viscous loss b_m beyond η_hm [N m s/rad]; 0 <= value <= 100000
    viscous_friction_nm_s_rad: float
    # rotor inertia J_motor [kg m²]; 0 <= value <= 100
    inertia_kg_m2: float
    # oil volume of each side V_0 (motor half + hose) [l]; 0.01 <= value <= 1000
    chamber_volume_l: float
    # effective bulk modulus β [bar]; 1000 <= value <= 25000
    bulk_modulus_bar: float
    # cross-port relief cracking pressure difference [bar]; 10 <= value <= 700
    relief_pressure_bar: float
    # relief flow per bar above cracking [l/min/bar]; 0.1 <= value <= 10000
    relief_gain_l_min_bar: float
    # absolute pressure where the oil cavitates [bar]; 0.001 <= value <= 1
    vapour_pressure_bar: float
    # pressure band above the vapour pressure where the bulk modulus fades [bar]; 0.01 <= value <= 20
    cavitation_zone_bar: float
    # speed over which the hydromechanical losses of motor and gearbox switch smoothly between motoring (τ = η D Δp) and pumping (τ = D Δp / η) [rpm]; 0.01 <= value <= 100
    loss_direction_speed_rpm: float

class GearboxConfig(TypedDict, total=False):
    """Keys of `[gearbox]`."""

    # reduction ratio i_g (motor speed / drum speed) [-]; 1 <= value <= 500
    ratio: float
    # gearbox efficiency η_g [-]; 0.3 <= value <= 1
    efficiency: float
    # gearbox inertia at its input shaft J_gear_in [kg m²]; 0 <= value <= 100
    input_inertia_kg_m2: float

class LoweringConfig(TypedDict, total=False):
    """Keys of `[lowering]`."""

    # time load case 2 starts lowering [s]; 0 <= value <= 1000
    start_s: float
    # largest payload lowering speed in load case 2 [m/s]; 0.01 <= value <= 5
    max_speed_m_s: float
    # largest payload lowering acceleration (raised-cosine ramps bound the jerk too) [m/s²]; 0.01 <= value <= 5
    max_accel_m_s2: float
    # creep speed through seabed contact [m/s]; 0.001 <= value <= 1
    landing_speed_m_s: float
    # height above the seabed where the creep starts [m]; 0 <= value <= 10
    approach_gap_m: float
    # final reference below the seabed level: the seabed takes part of the weight, the wire keeps tension [m]; 0 <= value <= 1
    set_down_m: float
    # pay-out speed from the seabed level down to the set-down depth: faster than the contact speed so the payload cannot rebound (docs/model.md, LC2); 0.001 <= value <= 1
    set_down_speed_m_s: float

class SizingConfig(TypedDict, total=False):
    """Keys of `[sizing]`."""

    # working pressure drop across the motor Δp_m [bar]; 10 <= value <= 500
    motor_pressure_drop_bar: float
    # pressure drop across the servo valves at full flow [bar]; 1 <= value <= 350
    valve_pressure_drop_bar: float
    # reserve on top of motor and valve drops [bar]; 0 <= value <= 1000
    pressure_margin_bar: float
    # gearbox life duration h_r [h]; 1 <= value <= 1000000
    life_h: float
    # a catalogue motor may fall this share below D_min (its pressure then rises within the margin) [-]; 0 <= value <= 0.2
    displacement_tolerance: float
    # most servo valves in parallel the sizing may choose; integer 1..=20
    max_valves: int
    # most motors on one gearbox the sizing may choose; integer 1..=16
    max_motors: int
    # size for heave + LC2 lowering speed (false: heave only, as the paper); true or false
    include_lowering: bool
    # size the HPUs for the heave's mean flow and accumulators for its peaks (false: HPUs for the peak flow, as the paper); true or false
    hpu_accumulator: bool
    # add payload and drum acceleration torque (false: static torque, as the paper's eq 38); true or false
    include_acceleration: bool
    # size for this sea state's expected largest heave speed and acceleration, Hs [m]; 0 = for the [heave] sinusoid; 0 <= value <= 20
    design_hs_m: float
    # design sea state's peak period Tp [s]; 2 <= value <= 30
    design_tp_s: float
    # duration over which the design sea state's maxima are expected [s]; 60 <= value <= 1000000
    design_duration_s: float

class ControllerConfig(TypedDict, total=False):
    """Keys of `[controller]`."""

    # sampled (zero-order hold, as a PLC) or continuous (the same law without sampling, for sweeps); one of sampled, continuous
    mode: Literal["sampled", "continuous"]
    # controller period [s]; 0.0001 <= value <= 0.1
    sample_period_s: float
    # derived (from the plant, docs/model.md §7) or manual (the keys below); one of derived, manual
    gains: Literal["derived", "manual"]
    # outer P gain K_θ on motor angle, manual gains only [1/s]; 0 <= value <= 10000
    position_gain_1_s: float
    # inner PI loop gain K_ω on motor speed, manual gains only [-]; 0.001 <= value <= 100
    speed_loop_gain: float
    # inner PI integral time T_i, manual gains only [s]; 0.0001 <= value <= 10000
    speed_integral_time_s: float
    # valve command feed-forward from the reference speed and the measured load pressure (false: the paper's plain cascade); true or false
    flow_feedforward: bool
    # back-calculation time constant of the PI anti-windup [s]; 0.0001 <= value <= 1000
    anti_windup_time_s: float
    # time constant of the payload feedback's drift correction, at least 4 times its acoustic delay (controller.feedback = payload) [s]; 1 <= value <= 10000
    payload_feedback_time_s: float
    # hook: hold the hook (the block) still from the MRU and the drum encoder, as real AHC does; payload: also correct the payload's slow drift from an acoustic position reading (sampled controller; docs/model.md §13.4); one of hook, payload
    feedback: Literal["hook", "payload"]

class SensorsConfig(TypedDict, total=False):
    """Keys of `[sensors]`."""

    # delay of every measurement [s]; 0 <= value <= 2
    delay_s: float
    # white noise (standard deviation) on the MRU heave position [m]; 0 <= value <= 10
    mru_noise_m: float
    # white noise on the MRU heave velocity [m/s]; 0 <= value <= 10
    mru_velocity_noise_m_s: float
    # constant MRU position bias [m]; -10 <= value <= 10
    mru_bias_m: float
    # white noise on the motor angle [rad]; 0 <= value <= 100
    encoder_noise_rad: float
    # white noise on the chamber pressures [bar]; 0 <= value <= 100
    pressure_noise_bar: float
    # seed of the noise generator (runs are reproducible); integer 0..=9223372036854775807
    seed: int
    # corner of the MRU's second-order high-pass heave filter (sampled controller) [Hz]; 0 = off; 0 <= value <= 0.5
    mru_highpass_hz: float
    # the MRU's own latency on the heave readings, on top of sensors.delay_s [s]; 0 <= value <= 1
    mru_delay_s: float
    # extrapolate the MRU heave over sensors.mru_delay_s (position, velocity and the acceleration over the latency) to recover its loss; true or false
    mru_prediction: bool
    # update period of the acoustic payload position (controller.feedback = payload); 0 = no such sensor [s]; 0 <= value <= 60
    acoustic_update_s: float
    # white noise on the acoustic payload position [m]; 0 <= value <= 10
    acoustic_noise_m: float
    # speed of sound in sea water: an acoustic reading from depth d is 2 d / c old [s]; 1000 <= value <= 2000
    sound_speed_m_s: float

class LoadCasesConfig(TypedDict, total=False):
    """Keys of `[load_cases]`."""

    # load case 1 length: ≥ 6 heave periods [s]; 1 <= value <= 20000
    heave_duration_s: float
    # load case 2 length [s]; 1 <= value <= 20000
    landing_duration_s: float
    # LC1 requirement η ≥ [-]; 0 <= value <= 1
    min_compensation_efficiency: float
    # LC2 requirement: from lowering start to first contact < [s]; 0 < value <= 10000
    max_lowering_time_s: float
    # LC2 requirement: contact speed ≤ [m/s]; 0 < value <= 10
    max_landing_speed_m_s: float
    # load case 3 (irregular sea): evaluated record after settling [s]; 10 <= value <= 20000
    sea_duration_s: float
    # load case 3: run-in before the evaluated record [s]; 0 <= value <= 2000
    sea_settling_s: float
    # LC3 requirement η_rms ≥ [-]; 0 <= value <= 1
    min_rms_efficiency: float
    # reference period T over which a lift plan takes each seed's maxima in a stationary phase (station, load case 3), after the run-in [s]; 60 <= value <= 20000
    reference_period_s: float

class CriteriaConfig(TypedDict, total=False):
    """Keys of `[criteria]`."""

    # uncertainty of the static weight: F_static,min = (1 − tol) F_static for slack, F_static,max = (1 + tol) F_static for capacity [-]; 0 <= value <= 0.5
    weight_tolerance: float
    # slack criterion: the largest fall of tension below static at most this share of the minimum static weight [-]; 0.1 <= value <= 1
    max_hydrodynamic_share: float
    # dynamic amplification factor the rigging is designed for: max tension / static at most this [-]; 1 <= value <= 10
    design_daf: float

class PlanConfig(TypedDict, total=False):
    """Keys of `[plan]`."""

    # seeds per sea state: each a record with random amplitudes, its maxima fitted by a Gumbel distribution (at least 5); integer 5..=10000
    seeds: int
    # quantile of the maximum stated beside the most probable one [-]; 0.5 <= value <= 0.999
    quantile: float
    # confidence level of the bootstrap intervals [-]; 0.5 <= value <= 0.999
    confidence: float
    # bootstrap resamples of the maxima; integer 100..=100000
    resamples: int
    # run a sea state's seeds in batches of 5 and stop once every criterion's bootstrap interval of its most probable maximum (at the confidence level shared among the batches) lies on one side of its limit; plan.seeds is then the most; true or false
    early_stop: bool
    # largest Hs the bisection for the allowable sea state tries [m]; 0.2 <= value <= 20
    hs_max_m: float
    # Hs step of the allowable sea state's bisection [m]; 0.01 <= value <= 1
    resolution_m: float
    # start each stationary phase's search from the frequency-domain screen's estimate (measured once per phase); the time domain decides every verdict; true or false
    screen: bool
    # α table for the forecast limit OPWF = α·OPLIM: CSV planned_duration_h,hs_m,alpha, relative to the config file; empty = no OPWF; a string
    alpha_file: str
    # planned operation period T_POP the α table is read at [h]; 0.1 <= value <= 1000
    planned_duration_h: float

class SolverConfig(TypedDict, total=False):
    """Keys of `[solver]`."""

    # integrator: auto (bdf at a tenth of rel_tol and abs_tol under the continuous controller: controller.mode = continuous, and the sweeps of optimize, operability, tune and study; sdirk3 otherwise), sdirk3 (adaptive implicit), esdirk4 (adaptive implicit, fourth order), bdf (adaptive implicit, variable order 1-5, one stage a step: continuous controller; its tolerances as given), dopri5 (adaptive explicit, non-stiff only), rosenbrock-fixed (fixed step, linearly implicit: real time), sdirk3-fixed (fixed step, implicit); one of auto, sdirk3, esdirk4, bdf, dopri5, sdirk3-fixed, rosenbrock-fixed
    method: Literal["auto", "sdirk3", "esdirk4", "bdf", "dopri5", "sdirk3-fixed", "rosenbrock-fixed"]
    # relative tolerance of the adaptive methods [-]; `auto` runs the bdf at a tenth of it; 0.000000000001 <= value <= 0.01
    rel_tol: float
    # absolute tolerance (m, m/s) [-]; `auto` runs the bdf at a tenth of it; 0.00000000000001 <= value <= 0.01
    abs_tol: float
    # largest step the adaptive methods may take [s]; 0.00001 <= value <= 10
    max_step_s: float
    # step of sdirk3-fixed and rosenbrock-fixed [s]; 0.000001 <= value <= 0.01
    fixed_step_s: float
    # time between recorded samples [s]; 0.0001 <= value <= 10
    output_interval_s: float
    # step budget per simulated second, at least 10,000 steps a run: a run that needs more stops with the time and what to change (bounds the wall time of a too stiff system under an explicit method) [1/s]; 100 <= value <= 10000000
    max_steps_per_s: float

class HilConfig(TypedDict, total=False):
    """Keys of `[hil]`."""

    # ahc serve: no valve command (holding register) within this time sets the valve to 0 and latches the watchdog fault until the reset coil [ms]; integer 1..=60000
    watchdog_ms: int
    # ahc serve: a connection that completes no request within this wall-clock time (idle, or stalled in a partial frame) is closed, so that stalled clients cannot hold the 32 connection slots [s]; 0.1 <= value <= 3600
    idle_timeout_s: float

class ConfigDict(TypedDict, total=False):
    """A config as a dict of sections; keys left out keep the defaults."""

    rig: RigConfig
    payload: PayloadConfig
    travelling_block: TravellingBlockConfig
    sheave: SheaveConfig
    wire: WireConfig
    compensator: CompensatorConfig
    cost: CostConfig
    drum: DrumConfig
    seabed: SeabedConfig
    environment: EnvironmentConfig
    line: LineConfig
    lift: LiftConfig
    heave: HeaveConfig
    sea: SeaConfig
    vessel: VesselConfig
    slip: SlipConfig
    hpu: HpuConfig
    valve: ValveConfig
    motor: MotorConfig
    gearbox: GearboxConfig
    lowering: LoweringConfig
    sizing: SizingConfig
    controller: ControllerConfig
    sensors: SensorsConfig
    load_cases: LoadCasesConfig
    criteria: CriteriaConfig
    plan: PlanConfig
    solver: SolverConfig
    hil: HilConfig

ConfigKey = Literal[
    # total sheave count n (crown + travelling block); falls = n - 1; odd integer 3..=41
    "rig.sheaves",
    # hydraulic drive of simulations: sized (cheapest catalogue drive for the sheave count, as `ahc size`) or config (the [gearbox], [motor], [valve], [hpu] keys as written); one of sized, config
    "rig.drive",
    # payload mass m_pl [kg]; 1 <= value <= 1000000
    "payload.mass_kg",
    # displaced volume V_pl [m³]; 0 <= value <= 1000
    "payload.volume_m3",
    # cross-section A_pl for drag [m²]; 0 <= value <= 1000
    "payload.area_m2",
    # drag coefficient C_d [-]; 0 <= value <= 10
    "payload.drag_coefficient",
    # height H_p, for the submerged share in the splash zone (with a lift line) [m]; 0.01 <= value <= 100
    "payload.height_m",
    # added mass A33 = C_A ρ V_pl of the submerged payload, with a lift line (the paper's rigid payload has none) [-]; 0 <= value <= 10
    "payload.added_mass_coefficient",
    # slamming coefficient C_s of the payload's bottom entering the water, F = ½ ρ C_s A_pl v² [-]; 0 <= value <= 20
    "payload.slamming_coefficient",
    # depth of the bottom below the surface over which slamming acts: the impulse is ½ ρ C_s A_pl v d_s [m]; 0 <= value <= 10
    "payload.slamming_depth_m",
    # travelling block body mass m_tb, sheaves excluded [kg]; 0 <= value <= 1000000
    "travelling_block.mass_kg",
    # mass of one sheave m_sh [kg]; 0.1 <= value <= 10000
    "sheave.mass_kg",
    # sheave tread diameter D_sh [m]; 0.05 <= value <= 5
    "sheave.outer_diameter_m",
    # bearing bore diameter D_sh_i; bearing radius R_b = D_sh_i/2 [m]; 0.005 <= value <= 2
    "sheave.bore_diameter_m",
    # bearing-pin friction coefficient μ [-]; 0 <= value <= 1
    "sheave.bearing_friction",
    # tanh smoothing width v_ε of the Coulomb friction [m/s]; 0.00001 <= value <= 0.1
    "sheave.friction_velocity_m_s",
    # sheaves braked (no rotation): for verification against locked-sheave formulas; true or false
    "sheave.locked",
    # rope diameter D_w [m]; 0.002 <= value <= 0.2
    "wire.diameter_m",
    # rope mass per metre μ_w [kg/m]; 0.01 <= value <= 100
    "wire.mass_per_length_kg_m",
    # length of one fall L_i (crown to travelling block) [m]; 1 <= value <= 10000
    "wire.fall_length_m",
    # length of the lead line and of the dead line L_o [m]; 0.5 <= value <= 10000
    "wire.lead_length_m",
    # metallic cross-section A_m [m²]; 0.000001 <= value <= 0.05
    "wire.metallic_area_m2",
    # rope modulus E [Pa]; 1000000000 <= value <= 300000000000
    "wire.modulus_pa",
    # damping time τ_c, c = τ_c·k [s]; 0 <= value <= 1
    "wire.damping_time_s",
    # minimum breaking load MBL [N]; 1000 <= value <= 100000000
    "wire.min_breaking_load_n",
    # required safety factor against MBL [-]; 1 <= value <= 100
    "wire.design_safety_factor",
    # falls are in water (buoyant wire); lead and dead line are in air; true or false
    "wire.falls_submerged",
    # compensation family: active (the paper's drum drive alone), passive (gas-spring cylinders under the crown, the drum only lowers and holds) or semi-active (both: the drum corrects what the cylinders leave); one of active, passive, semi-active
    "compensator.kind",
    # compensator cylinders n_c carrying the crown, each with its own gas volume; integer 1..=16
    "compensator.cylinders",
    # piston bore of one cylinder; 0 = the smallest whose gas pressure at full stroke stays within compensator.pressure_rating_bar (a sized design takes the catalogue's next bore) [m]; 0 <= value <= 2
    "compensator.bore_m",
    # cylinder stroke S, at least the design heave 2 × heave.amplitude_m; the static load sits at mid-stroke [m]; 0.1 <= value <= 30
    "compensator.stroke_m",
    # rated pressure of cylinders and gas bottles [bar]; 10 <= value <= 700
    "compensator.pressure_rating_bar",
    # undamped natural period of the load on the gas spring, T = 2π sqrt(M_eff / k), which sets the gas volume V_0 [s]; 1 <= value <= 1000
    "compensator.spring_period_s",
    # polytropic exponent n of the gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]; 1 <= value <= 1.4
    "compensator.gas_exponent",
    # pressure drop of the orifice between cylinder and gas volume at a stroke speed of 1 m/s, Δp = K_or |q| q [bar]; 0 <= value <= 200
    "compensator.orifice_drop_bar",
    # Coulomb seal friction F_c of one cylinder as a share of its static load [-]; 0 <= value <= 0.5
    "compensator.seal_friction_share",
    # viscous seal friction c_f of one cylinder [N s/m]; 0 <= value <= 100000000
    "compensator.viscous_friction_n_s_m",
    # tanh smoothing width v_ε of the seal friction [m/s]; 0.00001 <= value <= 0.1
    "compensator.friction_velocity_m_s",
    # stiffness of the end stops past either end of the stroke [N/m]; 1000 <= value <= 10000000000
    "compensator.end_stop_stiffness_n_m",
    # mass of the moving crown frame on the cylinders, its sheaves excluded [kg]; 0 <= value <= 1000000
    "compensator.crown_mass_kg",
    # semi-active: share of the rig's heave (from the MRU) the drum is sized for and compensates, the gas springs left the rest; 1 = the drum compensates the crown's whole motion (MRU and stroke sensor) [-]; 0.05 <= value <= 1
    "compensator.drum_share",
    # semi-active: close the cylinders' lock valve when load case 2's lowering starts, so that the drum alone lowers and sets the payload down on a crown fixed to the rig; true or false
    "compensator.lock_for_landing",
    # hours a year the compensator works [h]; 0 <= value <= 8760
    "cost.operating_hours_per_year",
    # price of one kWh drawn by the HPU, in the cost model's units (the paper's Table 4 units) [1/kWh]; 0 <= value <= 1
    "cost.energy_price_per_kwh",
    # service life over which the energy is counted [years]; 0 <= value <= 100
    "cost.years",
    # yearly rate that discounts later years' energy to today [-]; 0 <= value <= 1
    "cost.discount_rate",
    # drum barrel diameter d_D [m]; 0.1 <= value <= 10
    "drum.diameter_m",
    # drum barrel width B_d [m]; 0.05 <= value <= 10
    "drum.width_m",
    # barrel wall thickness h_D [m]; 0.002 <= value <= 1
    "drum.wall_thickness_m",
    # end disk diameter d_DE [m]; 0.1 <= value <= 20
    "drum.end_disk_diameter_m",
    # end disk thickness [m]; 0.002 <= value <= 1
    "drum.end_disk_thickness_m",
    # drum material density [kg/m³]; 1000 <= value <= 20000
    "drum.density_kg_m3",
    # seabed level x_sb below the initial payload position [m]; -1000 <= value <= 0
    "seabed.position_m",
    # seabed spring k_sb [N/m]; 0 <= value <= 10000000000
    "seabed.stiffness_n_m",
    # seabed damper c_sb [N s/m]; 0 <= value <= 100000000
    "seabed.damping_n_s_m",
    # sea water density ρ [kg/m³]; 0 <= value <= 1500
    "environment.water_density_kg_m3",
    # gravity g [m/s²]; 1 <= value <= 30
    "environment.gravity_m_s2",
    # water depth d: the seabed of a lift at depth lies at −d below the mean water level (with a lift line; the paper's rig uses seabed.position_m) [m]; 1 <= value <= 10000
    "environment.water_depth_m",
    # height of the hook (travelling block) above the mean water level at rest, with a lift line [m]; -10000 <= value <= 1000
    "environment.hook_height_m",
    # unstretched length L of the lift line between hook and payload; 0 = the payload hangs from the block as in the paper [m]; 0 <= value <= 10000
    "line.length_m",
    # rope diameter d_w: its displaced area π d²/4 and its skin friction [m]; 0.001 <= value <= 1
    "line.diameter_m",
    # rope mass per metre μ [kg/m]; 0.01 <= value <= 1000
    "line.mass_per_length_kg_m",
    # axial stiffness EA [N]; 10000 <= value <= 100000000000
    "line.axial_stiffness_n",
    # axial damping time τ_a, c = τ_a EA/ℓ [s]; 0 <= value <= 1
    "line.damping_time_s",
    # tangential (skin-friction) drag coefficient C_t, ½ ρ C_t π d ℓ |v| v per element [-]; 0 <= value <= 1
    "line.tangential_drag_coefficient",
    # largest element length when line.elements = 0 [m]; 0.1 <= value <= 10000
    "line.max_element_length_m",
    # element count K; 0 = the fewest of at most line.max_element_length_m; integer 0..=1000
    "line.elements",
    # minimum breaking load of the lift line MBL [N]; 1000 <= value <= 1000000000
    "line.min_breaking_load_n",
    # required safety factor of the lift line against its MBL [-]; 1 <= value <= 100
    "line.design_safety_factor",
    # in air, the payload's bottom this far above the mean water level; after the splash zone, its top this far below it [m]; 0.1 <= value <= 100
    "lift.clearance_m",
    # lowering speed through the splash zone [m/s]; 0.01 <= value <= 5
    "lift.splash_speed_m_s",
    # largest acceleration of the lowering through the splash zone [m/s²]; 0.01 <= value <= 5
    "lift.splash_accel_m_s2",
    # height of the payload's bottom above the seabed when the landing at depth starts [m]; 0.5 <= value <= 100
    "lift.landing_height_m",
    # depth of the payload's bottom below the mean water level in `simulate --scenario station`, above the seabed [m]; 1 <= value <= 10000
    "lift.station_depth_m",
    # rig heave amplitude A [m]; 0 <= value <= 20
    "heave.amplitude_m",
    # rig heave frequency f [Hz]; up to 2 Hz, past the resonances of 9 sheaves and more; 0.01 <= value <= 2
    "heave.frequency_hz",
    # what moves the rig: the [heave] sinusoid, a JONSWAP or Pierson–Moskowitz sea, or a measured time series (sea.file); one of sinusoid, jonswap, pierson-moskowitz, time-series
    "sea.kind",
    # significant wave height Hs [m]; 0.05 <= value <= 20
    "sea.significant_wave_height_m",
    # spectral peak period Tp [s]; 2 <= value <= 30
    "sea.peak_period_s",
    # JONSWAP peak enhancement γ: 0 = DNV-RP-C205's rule from Hs and Tp, else 1 ≤ γ ≤ 10 (0 < γ < 1 is refused); 0 <= value <= 10
    "sea.gamma",
    # harmonic components of the irregular sea; integer 10..=5000
    "sea.components",
    # seed of the random frequencies, phases and amplitudes, each from its own stream (same seed, same sea); integer 0..=9223372036854775807
    "sea.seed",
    # fixed (a_k = sqrt(2 E_k): every record has the spectrum's m0) or random (Rayleigh a_k: a real sea's seed-to-seed spread, for statistics over seeds); one of fixed, random
    "sea.amplitudes",
    # measured rig motion for kind = "time-series": CSV t_s,heave_m[,heave_velocity_m_s[,heave_accel_m_s2]], relative to the config file; a string
    "sea.file",
    # vessel response: "unit" (the rig follows the wave), "example-supply" (shipped, illustrative) or a CSV RAO table; a string
    "vessel.rao",
    # crane tip's longitudinal offset from the motion reference point x_t [m]; -500 <= value <= 500
    "vessel.crane_tip_x_m",
    # crane tip's transverse offset y_t [m]; -200 <= value <= 200
    "vessel.crane_tip_y_m",
    # wave heading β: 180 head seas, 90 beam seas [deg]; 0 <= value <= 360
    "vessel.heading_deg",
    # wire-sheave friction μ_wsh [-]; 0.01 <= value <= 1
    "slip.wire_sheave_friction",
    # wrap angle β [rad]; 0.1 <= value <= 20
    "slip.wrap_angle_rad",
    # required sheave-to-wire diameter ratio D_sh/D_w [-]; 0 <= value <= 200
    "slip.min_d_over_d",
    # number of hydraulic power units in parallel; integer 1..=20
    "hpu.count",
    # supply pressure setting p_s [bar]; 10 <= value <= 700
    "hpu.supply_pressure_bar",
    # tank (return) pressure p_T, absolute [bar]; 0.5 <= value <= 20
    "hpu.tank_pressure_bar",
    # largest flow of one unit [l/min]; 0 = unlimited; 0 <= value <= 100000
    "hpu.max_flow_l_min",
    # pressure-compensator droop at full flow [bar]; 0.1 <= value <= 100
    "hpu.compensator_droop_bar",
    # supply line oil volume [l]; 0.1 <= value <= 10000
    "hpu.line_volume_l",
    # gas volume V_0 of the supply line's accumulators at their pre-charge; 0 = none (a drive sized with sizing.hpu_accumulator sets it) [l]; 0 <= value <= 10000
    "hpu.accumulator_volume_l",
    # gas pre-charge p_0 of the accumulators, below the lowest working pressure [bar]; 1 <= value <= 700
    "hpu.accumulator_precharge_bar",
    # polytropic exponent of the accumulators' gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]; 1 <= value <= 1.4
    "hpu.accumulator_gas_exponent",
    # oil in the tank and circuit that the drive's heat warms [kg]; 1 <= value <= 1000000
    "hpu.oil_mass_kg",
    # specific heat of the oil [J/(kg K)]; 500 <= value <= 5000
    "hpu.oil_specific_heat_j_kg_k",
    # heat the oil cooler removes [kW]; 0 = no cooler; 0 <= value <= 100000
    "hpu.cooler_power_kw",
    # servo valves in parallel, all driven by the same command n_sv; integer 1..=20
    "valve.count",
    # catalogue flow of one valve at the nominal drop, full stroke [l/min]; 1 <= value <= 10000
    "valve.nominal_flow_l_min",
    # catalogue total valve drop of the nominal flow (both edges) [bar]; 1 <= value <= 350
    "valve.nominal_pressure_drop_bar",
    # spool natural frequency ω_v/2π [Hz]; 1 <= value <= 1000
    "valve.natural_frequency_hz",
    # spool damping ratio ζ_v [-]; 0.05 <= value <= 5
    "valve.damping_ratio",
    # width of the regularized square root near Δp = 0 [bar]; 0.01 <= value <= 20
    "valve.regularization_bar",
    # identical motors on the gearbox input, sharing torque and flow; integer 1..=16
    "motor.count",
    # displacement D_m of one motor [cm³/rev]; 1 <= value <= 10000
    "motor.displacement_cm3",
    # hydromechanical efficiency η_hm [-]; 0.3 <= value <= 1
    "motor.hydromechanical_efficiency",
    # volumetric efficiency η_vm at the sizing pressure drop and max speed [-]; 0.3 <= value <= 1
    "motor.volumetric_efficiency",
    # largest permitted speed [rpm]; also where η_vm is rated; 10 <= value <= 20000
    "motor.max_speed_rpm",
    # share of the leakage that goes to the case drain (external) [-]; 0 <= value <= 1
    "motor.external_leakage_share",
    # viscous loss b_m beyond η_hm [N m s/rad]; 0 <= value <= 100000
    "motor.viscous_friction_nm_s_rad",
    # rotor inertia J_motor [kg m²]; 0 <= value <= 100
    "motor.inertia_kg_m2",
    # oil volume of each side V_0 (motor half + hose) [l]; 0.01 <= value <= 1000
    "motor.chamber_volume_l",
    # effective bulk modulus β [bar]; 1000 <= value <= 25000
    "motor.bulk_modulus_bar",
    # cross-port relief cracking pressure difference [bar]; 10 <= value <= 700
    "motor.relief_pressure_bar",
    # relief flow per bar above cracking [l/min/bar]; 0.1 <= value <= 10000
    "motor.relief_gain_l_min_bar",
    # absolute pressure where the oil cavitates [bar]; 0.001 <= value <= 1
    "motor.vapour_pressure_bar",
    # pressure band above the vapour pressure where the bulk modulus fades [bar]; 0.01 <= value <= 20
    "motor.cavitation_zone_bar",
    # speed over which the hydromechanical losses of motor and gearbox switch smoothly between motoring (τ = η D Δp) and pumping (τ = D Δp / η) [rpm]; 0.01 <= value <= 100
    "motor.loss_direction_speed_rpm",
    # reduction ratio i_g (motor speed / drum speed) [-]; 1 <= value <= 500
    "gearbox.ratio",
    # gearbox efficiency η_g [-]; 0.3 <= value <= 1
    "gearbox.efficiency",
    # gearbox inertia at its input shaft J_gear_in [kg m²]; 0 <= value <= 100
    "gearbox.input_inertia_kg_m2",
    # time load case 2 starts lowering [s]; 0 <= value <= 1000
    "lowering.start_s",
    # largest payload lowering speed in load case 2 [m/s]; 0.01 <= value <= 5
    "lowering.max_speed_m_s",
    # largest payload lowering acceleration (raised-cosine ramps bound the jerk too) [m/s²]; 0.01 <= value <= 5
    "lowering.max_accel_m_s2",
    # creep speed through seabed contact [m/s]; 0.001 <= value <= 1
    "lowering.landing_speed_m_s",
    # height above the seabed where the creep starts [m]; 0 <= value <= 10
    "lowering.approach_gap_m",
    # final reference below the seabed level: the seabed takes part of the weight, the wire keeps tension [m]; 0 <= value <= 1
    "lowering.set_down_m",
    # pay-out speed from the seabed level down to the set-down depth: faster than the contact speed so the payload cannot rebound (docs/model.md, LC2); 0.001 <= value <= 1
    "lowering.set_down_speed_m_s",
    # working pressure drop across the motor Δp_m [bar]; 10 <= value <= 500
    "sizing.motor_pressure_drop_bar",
    # pressure drop across the servo valves at full flow [bar]; 1 <= value <= 350
    "sizing.valve_pressure_drop_bar",
    # reserve on top of motor and valve drops [bar]; 0 <= value <= 1000
    "sizing.pressure_margin_bar",
    # gearbox life duration h_r [h]; 1 <= value <= 1000000
    "sizing.life_h",
    # a catalogue motor may fall this share below D_min (its pressure then rises within the margin) [-]; 0 <= value <= 0.2
    "sizing.displacement_tolerance",
    # most servo valves in parallel the sizing may choose; integer 1..=20
    "sizing.max_valves",
    # most motors on one gearbox the sizing may choose; integer 1..=16
    "sizing.max_motors",
    # size for heave + LC2 lowering speed (false: heave only, as the paper); true or false
    "sizing.include_lowering",
    # size the HPUs for the heave's mean flow and accumulators for its peaks (false: HPUs for the peak flow, as the paper); true or false
    "sizing.hpu_accumulator",
    # add payload and drum acceleration torque (false: static torque, as the paper's eq 38); true or false
    "sizing.include_acceleration",
    # size for this sea state's expected largest heave speed and acceleration, Hs [m]; 0 = for the [heave] sinusoid; 0 <= value <= 20
    "sizing.design_hs_m",
    # design sea state's peak period Tp [s]; 2 <= value <= 30
    "sizing.design_tp_s",
    # duration over which the design sea state's maxima are expected [s]; 60 <= value <= 1000000
    "sizing.design_duration_s",
    # sampled (zero-order hold, as a PLC) or continuous (the same law without sampling, for sweeps); one of sampled, continuous
    "controller.mode",
    # controller period [s]; 0.0001 <= value <= 0.1
    "controller.sample_period_s",
    # derived (from the plant, docs/model.md §7) or manual (the keys below); one of derived, manual
    "controller.gains",
    # outer P gain K_θ on motor angle, manual gains only [1/s]; 0 <= value <= 10000
    "controller.position_gain_1_s",
    # inner PI loop gain K_ω on motor speed, manual gains only [-]; 0.001 <= value <= 100
    "controller.speed_loop_gain",
    # inner PI integral time T_i, manual gains only [s]; 0.0001 <= value <= 10000
    "controller.speed_integral_time_s",
    # valve command feed-forward from the reference speed and the measured load pressure (false: the paper's plain cascade); true or false
    "controller.flow_feedforward",
    # back-calculation time constant of the PI anti-windup [s]; 0.0001 <= value <= 1000
    "controller.anti_windup_time_s",
    # time constant of the payload feedback's drift correction, at least 4 times its acoustic delay (controller.feedback = payload) [s]; 1 <= value <= 10000
    "controller.payload_feedback_time_s",
    # hook: hold the hook (the block) still from the MRU and the drum encoder, as real AHC does; payload: also correct the payload's slow drift from an acoustic position reading (sampled controller; docs/model.md §13.4); one of hook, payload
    "controller.feedback",
    # delay of every measurement [s]; 0 <= value <= 2
    "sensors.delay_s",
    # white noise (standard deviation) on the MRU heave position [m]; 0 <= value <= 10
    "sensors.mru_noise_m",
    # white noise on the MRU heave velocity [m/s]; 0 <= value <= 10
    "sensors.mru_velocity_noise_m_s",
    # constant MRU position bias [m]; -10 <= value <= 10
    "sensors.mru_bias_m",
    # white noise on the motor angle [rad]; 0 <= value <= 100
    "sensors.encoder_noise_rad",
    # white noise on the chamber pressures [bar]; 0 <= value <= 100
    "sensors.pressure_noise_bar",
    # seed of the noise generator (runs are reproducible); integer 0..=9223372036854775807
    "sensors.seed",
    # corner of the MRU's second-order high-pass heave filter (sampled controller) [Hz]; 0 = off; 0 <= value <= 0.5
    "sensors.mru_highpass_hz",
    # the MRU's own latency on the heave readings, on top of sensors.delay_s [s]; 0 <= value <= 1
    "sensors.mru_delay_s",
    # extrapolate the MRU heave over sensors.mru_delay_s (position, velocity and the acceleration over the latency) to recover its loss; true or false
    "sensors.mru_prediction",
    # update period of the acoustic payload position (controller.feedback = payload); 0 = no such sensor [s]; 0 <= value <= 60
    "sensors.acoustic_update_s",
    # white noise on the acoustic payload position [m]; 0 <= value <= 10
    "sensors.acoustic_noise_m",
    # speed of sound in sea water: an acoustic reading from depth d is 2 d / c old [s]; 1000 <= value <= 2000
    "sensors.sound_speed_m_s",
    # load case 1 length: ≥ 6 heave periods [s]; 1 <= value <= 20000
    "load_cases.heave_duration_s",
    # load case 2 length [s]; 1 <= value <= 20000
    "load_cases.landing_duration_s",
    # LC1 requirement η ≥ [-]; 0 <= value <= 1
    "load_cases.min_compensation_efficiency",
    # LC2 requirement: from lowering start to first contact < [s]; 0 < value <= 10000
    "load_cases.max_lowering_time_s",
    # LC2 requirement: contact speed ≤ [m/s]; 0 < value <= 10
    "load_cases.max_landing_speed_m_s",
    # load case 3 (irregular sea): evaluated record after settling [s]; 10 <= value <= 20000
    "load_cases.sea_duration_s",
    # load case 3: run-in before the evaluated record [s]; 0 <= value <= 2000
    "load_cases.sea_settling_s",
    # LC3 requirement η_rms ≥ [-]; 0 <= value <= 1
    "load_cases.min_rms_efficiency",
    # reference period T over which a lift plan takes each seed's maxima in a stationary phase (station, load case 3), after the run-in [s]; 60 <= value <= 20000
    "load_cases.reference_period_s",
    # uncertainty of the static weight: F_static,min = (1 − tol) F_static for slack, F_static,max = (1 + tol) F_static for capacity [-]; 0 <= value <= 0.5
    "criteria.weight_tolerance",
    # slack criterion: the largest fall of tension below static at most this share of the minimum static weight [-]; 0.1 <= value <= 1
    "criteria.max_hydrodynamic_share",
    # dynamic amplification factor the rigging is designed for: max tension / static at most this [-]; 1 <= value <= 10
    "criteria.design_daf",
    # seeds per sea state: each a record with random amplitudes, its maxima fitted by a Gumbel distribution (at least 5); integer 5..=10000
    "plan.seeds",
    # quantile of the maximum stated beside the most probable one [-]; 0.5 <= value <= 0.999
    "plan.quantile",
    # confidence level of the bootstrap intervals [-]; 0.5 <= value <= 0.999
    "plan.confidence",
    # bootstrap resamples of the maxima; integer 100..=100000
    "plan.resamples",
    # run a sea state's seeds in batches of 5 and stop once every criterion's bootstrap interval of its most probable maximum (at the confidence level shared among the batches) lies on one side of its limit; plan.seeds is then the most; true or false
    "plan.early_stop",
    # largest Hs the bisection for the allowable sea state tries [m]; 0.2 <= value <= 20
    "plan.hs_max_m",
    # Hs step of the allowable sea state's bisection [m]; 0.01 <= value <= 1
    "plan.resolution_m",
    # start each stationary phase's search from the frequency-domain screen's estimate (measured once per phase); the time domain decides every verdict; true or false
    "plan.screen",
    # α table for the forecast limit OPWF = α·OPLIM: CSV planned_duration_h,hs_m,alpha, relative to the config file; empty = no OPWF; a string
    "plan.alpha_file",
    # planned operation period T_POP the α table is read at [h]; 0.1 <= value <= 1000
    "plan.planned_duration_h",
    # integrator: auto (bdf at a tenth of rel_tol and abs_tol under the continuous controller: controller.mode = continuous, and the sweeps of optimize, operability, tune and study; sdirk3 otherwise), sdirk3 (adaptive implicit), esdirk4 (adaptive implicit, fourth order), bdf (adaptive implicit, variable order 1-5, one stage a step: continuous controller; its tolerances as given), dopri5 (adaptive explicit, non-stiff only), rosenbrock-fixed (fixed step, linearly implicit: real time), sdirk3-fixed (fixed step, implicit); one of auto, sdirk3, esdirk4, bdf, dopri5, sdirk3-fixed, rosenbrock-fixed
    "solver.method",
    # relative tolerance of the adaptive methods [-]; `auto` runs the bdf at a tenth of it; 0.000000000001 <= value <= 0.01
    "solver.rel_tol",
    # absolute tolerance (m, m/s) [-]; `auto` runs the bdf at a tenth of it; 0.00000000000001 <= value <= 0.01
    "solver.abs_tol",
    # largest step the adaptive methods may take [s]; 0.00001 <= value <= 10
    "solver.max_step_s",
    # step of sdirk3-fixed and rosenbrock-fixed [s]; 0.000001 <= value <= 0.01
    "solver.fixed_step_s",
    # time between recorded samples [s]; 0.0001 <= value <= 10
    "solver.output_interval_s",
    # step budget per simulated second, at least 10,000 steps a run: a run that needs more stops with the time and what to change (bounds the wall time of a too stiff system under an explicit method) [1/s]; 100 <= value <= 10000000
    "solver.max_steps_per_s",
    # ahc serve: no valve command (holding register) within this time sets the valve to 0 and latches the watchdog fault until the reset coil [ms]; integer 1..=60000
    "hil.watchdog_ms",
    # ahc serve: a connection that completes no request within this wall-clock time (idle, or stalled in a partial frame) is closed, so that stalled clients cannot hold the 32 connection slots [s]; 0.1 <= value <= 3600
    "hil.idle_timeout_s",
]
"""Every dotted config key, as `set=` and `--set` take them."""
# config-keys:end

Config = Union[Path, ConfigDict, Mapping[str, Any], None]
"""A config: a path to a TOML file, TOML text, or a dict of sections (``{"heave": {"amplitude_m": 2}}``)."""
Set = Union[Mapping[ConfigKey, Any], Mapping[str, Any], Sequence[str], None]
"""Overrides after the config: ``{"heave.amplitude_m": 2}`` or ``["heave.amplitude_m=2"]``."""
Sheaves = Union[int, Sequence[int], None]

# --- Documents the functions return (the CLI's JSON files) ---------------------------------

Requirement = TypedDict(
    "Requirement",
    {"limit": float, "value": Optional[float], "pass": bool, "value_reason": NotRequired[str], "reason": NotRequired[str]},
)
"""One requirement: the measured ``value``, its ``limit`` and whether it passes."""

class Gains(TypedDict):
    """Cascade gains."""

    position_gain_1_s: float
    speed_loop_gain: float
    speed_integral_time_s: float
    anti_windup_time_s: float

class SolverStats(TypedDict, total=False):
    """The integrator of a run and its work."""

    method: str
    rel_tol: float
    abs_tol: float
    steps: int
    rejected_steps: int
    rhs_evaluations: int
    jacobian_evaluations: int
    lu_decompositions: int
    newton_iterations: int
    simulated_time_s: float
    wall_time_s: float
    real_time_factor: float

class Range(TypedDict):
    min: float
    mean: float
    max: float

class DriveParts(TypedDict, total=False):
    """Valves, motors or HPUs of a drive: ``name`` only when sized from the catalogue."""

    name: str
    count: int
    nominal_flow_l_min: float
    displacement_cm3: float
    supply_pressure_bar: float

class SizedFor(TypedDict, total=False):
    """The duty a catalogue drive was sized for (docs/model.md §8.2)."""

    heave: str
    heave_speed_m_s: float
    heave_accel_m_s2: float
    lowering_speed_m_s: float
    this_runs_heave: bool
    default_heave_drive: str

class Drive(TypedDict, total=False):
    """The drive a run simulated (docs/outputs.md §5)."""

    source: str
    sheaves: int
    gear_ratio: float
    gearbox: str
    valves: DriveParts
    motors: DriveParts
    hpus: DriveParts
    sized_for: SizedFor

class SummaryDict(TypedDict, total=False):
    """A run's ``summary.json`` (docs/outputs.md §5); which keys appear depends on the scenario."""

    scenario: str
    sheaves: int
    duration_s: float
    controller: str
    gains: Gains
    # LC1, LC2 and static-hold: the evaluation window
    window_start_s: float
    heave_peak_to_peak_m: float
    payload_peak_to_peak_m: float
    compensation_efficiency: Optional[float]
    start_deviation_m: float
    settling_time_s: float
    uncompensated: dict[str, Optional[float]]
    # LC2
    touchdown_time_s: float
    lowering_time_s: float
    landing_speed_m_s: float
    lift_offs: int
    # LC3
    sea_kind: str
    record_start_s: float
    rms_efficiency: float
    heave_significant_m: float
    significant_residual_m: float
    max_residual_m: float
    saturation_time_s: float
    record_cavitation_time_s: float
    lead_tension_range_n: float
    hpu_mean_power_w: float
    hpu_peak_power_w: float
    energy_per_hour_j: float
    # every scenario with wires and a drive
    peak_seabed_force_n: float
    max_seabed_force_n: float
    wire_tension_n: list[Range]
    max_wire_force_n: float
    min_wire_force_n: float
    min_tension_ratio: float
    min_slip_margin: float
    max_drum_torque_nm: float
    max_pressure_pa: float
    max_pressure_difference_pa: float
    cavitation_time_s: float
    max_valve_stroke: float
    max_motor_speed_rad_s: float
    speed_tracking_rms_rad_s: float
    requirements: dict[str, Requirement]
    solver: SolverStats
    # every scenario with a drive
    drive: Drive

class Summary(dict[str, Any]):
    """A run's summary (the keys of :class:`SummaryDict`), shown as a table in a notebook."""

    def _repr_html_(self) -> str: ...

class StaticDesign(TypedDict):
    """Static dimensioning of one sheave count (paper §3.1, Table 3)."""

    sheaves: int
    falls: int
    suspended_mass_kg: float
    submerged_weight_n: float
    fall_tension_n: float
    fall_upper_tension_n: float
    lead_tension_n: float
    lead_upper_tension_n: float
    dead_line_tension_n: float
    drum_torque_nm: float
    slip_limit_n: float
    slip_margin: float
    sheave_slip: list[Any]
    d_over_d: float
    d_over_d_advised: float
    d_over_d_advice_met: bool
    wire_safety_factor: float
    wire_safety_factor_required: float
    wire_safety_ok: bool
    paper: Optional[dict[str, float]]

class Sizing(TypedDict, total=False):
    """The hydraulic sizing of one sheave count (paper §4.1), or ``{"sheaves", "error"}``."""

    sheaves: int
    error: str
    falls: int
    duty: dict[str, float]
    drum_speed_rpm: float
    drum_torque_nm: float
    drum_torque_static_nm: float
    gearbox: dict[str, Any]
    motor: dict[str, Any]
    valves: dict[str, Any]
    hpu: dict[str, Any]
    installed_power_kw: float
    hydraulic_cost: float

class Candidate(TypedDict, total=False):
    """One candidate of the optimization."""

    sheaves: int
    drum_diameter_m: float
    static_fall_force_n: float
    static_drum_torque_nm: float
    sizing: Sizing
    cost: dict[str, Any]
    lc1: SummaryDict
    lc2: SummaryDict
    requirements: dict[str, Requirement]
    feasible: bool
    verdict: str

class Optimization(TypedDict, total=False):
    """``optimize.json``."""

    candidates: list[Candidate]
    best: Optional[Candidate]
    pareto: list[Any]
    wall_time_s: float

class LifeCycle(TypedDict):
    """Components and the HPU's energy over the service life, in the cost model's units."""

    components: float
    energy_per_year: float
    energy: float
    total: float

class FamilyCandidate(Candidate, total=False):
    """One family on one sheave count."""

    family: Literal["active", "passive", "semi-active"]
    life_cycle: LifeCycle

class FamilyPoint(TypedDict, total=False):
    """LC1 of one family under one sinusoidal heave."""

    family: Literal["active", "passive", "semi-active"]
    amplitude_m: float
    period_s: float
    compensation_efficiency: Optional[float]
    compensation_efficiency_reason: str
    hpu_mean_power_w: float

class EfficiencySweep(TypedDict):
    sheaves: int
    points: list[FamilyPoint]

class FamiliesDoc(TypedDict, total=False):
    """``families.json``."""

    candidates: list[FamilyCandidate]
    best: Optional[int]
    best_reason: str
    efficiency_by_amplitude: EfficiencySweep
    efficiency_by_period: EfficiencySweep
    wall_time_s: float

class Cell(TypedDict, total=False):
    """One sea state of an operability grid."""

    index: int
    hs_m: float
    tp_s: float
    steepness: float
    simulated: bool
    measured: dict[str, Optional[float]]
    failing: str
    probability: float
    steps: int
    # "pass" is a Python keyword: the key is there all the same, read it as cell["pass"].

class OperabilityDoc(TypedDict, total=False):
    """``operability.json``."""

    sheaves: int
    grid: dict[str, list[float]]
    duration_s: float
    settling_s: float
    seed: int
    controller: str
    spectrum: str
    cells: list[Cell]
    operability_percent: float

class PhaseRun(TypedDict, total=False):
    """One phase of ``lift.json``."""

    phase: str
    depth_m: float
    label: str
    feedback: Literal["hook", "payload"]
    line_length_m: float
    elements: int
    natural_period_s: float
    lumped_period_s: float
    summary: dict[str, Any]

class PeriodPoint(TypedDict):
    line_length_m: float
    natural_period_s: float

class LiftDoc(TypedDict, total=False):
    """``lift.json``."""

    sheaves: int
    depths_m: list[float]
    sizing: dict[str, Any]
    phases: list[PhaseRun]
    period_curve: list[PeriodPoint]
    wave_band_s: list[float]
    peak_period_s: float

class PlanCell(TypedDict, total=False):
    index: int
    phase: str
    depth_m: float
    label: str
    tp_s: float
    oplim_hs_m: float
    at_ceiling: bool
    ceiling_hs_m: float
    governing: list[str]
    opwf_hs_m: float
    alpha: float
    screen_hs_m: float
    evaluations: list[dict[str, Any]]

class PlanDoc(TypedDict, total=False):
    """``plan.json``."""

    sheaves: int
    phases: list[dict[str, Any]]
    tp_s: list[float]
    hs_m: list[float]
    settings: dict[str, Any]
    resolution_m: float
    hs_max_m: float
    planned_duration_h: float
    cells: list[PlanCell]
    scatter: dict[str, Any]
    workable_percent: float
    lift_sizing: dict[str, Any]
    sea_sizing: dict[str, Any]

class Tuned(TypedDict):
    """What :func:`tune` found."""

    sheaves: int
    derived: Gains
    derived_efficiency: float
    tuned: Gains
    tuned_efficiency: float
    doubled_gain_efficiency: float
    evaluations: int

class ExportedFmu(TypedDict):
    """What :func:`export_fmu` wrote."""

    fmu: str
    guid: str
    sheaves: int
    variables: int
    continuous_states: int
    binary: str
    size_bytes: int

class Chosen(TypedDict):
    sheaves: int
    lc1: SummaryDict
    lc2: SummaryDict
    reference: SummaryDict

class StudyDoc(TypedDict, total=False):
    """What :func:`study` returns."""

    static: list[StaticDesign]
    sizing: list[Sizing]
    optimization: Optimization
    failures: list[str]
    chosen: Chosen
    chosen_reason: str
    out: str

# --- Exceptions and results ------------------------------------------------------------------

class BadInput(ValueError):
    """Bad input: which key, the value given, and what is allowed."""

    key: str
    value: Any
    allowed: Any

class SolverFailed(RuntimeError):
    """The solver failed at simulated time ``t`` [s] for ``reason``."""

    t: float
    reason: str

class Result:
    """One simulated run."""

    @property
    def summary(self) -> Summary:
        """The run's summary: the keys of ``summary.json`` (:class:`SummaryDict`)."""
    @property
    def timeseries(self) -> dict[str, npt.NDArray[np.float64]]:
        """The columns of ``timeseries.csv`` as float arrays, SI units in the names."""
    @property
    def manifest(self) -> dict[str, Any]:
        """The CLI's manifest.json without output hashes: version, the call, config, overrides, catalogue entries, seeds."""
    @property
    def scenario(self) -> str:
        """The scenario that ran."""
    @property
    def columns(self) -> list[str]:
        """The names of ``timeseries``, in the CSV's order."""
    def to_pandas(self) -> Any:
        """The time series as a pandas DataFrame indexed by ``t_s`` [s] (``pip install 'ahc[pandas]'``)."""
    def plot(self, figsize: Optional[tuple[float, float]] = None) -> Any:
        """The scenario's key figures, a matplotlib Figure (``pip install 'ahc[plot]'``)."""
    def _repr_html_(self) -> str: ...

# --- Functions ---------------------------------------------------------------------------------

def simulate(
    scenario: Literal["static-hold", "drive-step", "heave", "landing", "sea"],
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    duration: Optional[float] = None,
    command: Optional[float] = None,
    catalog: Optional[Path] = None,
    progress: Progress = None,
) -> Result:
    """Simulate one scenario: ``"static-hold"``, ``"drive-step"``, ``"heave"`` (LC1), ``"landing"`` (LC2) or ``"sea"`` (LC3)."""

def static(sheaves: Sheaves = None, config: Config = None, set: Set = None) -> list[StaticDesign]:
    """Static dimensioning per sheave count (paper §3.1, Table 3)."""

def size(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
) -> list[Sizing]:
    """Hydraulic sizing per sheave count (paper §4.1); ``{"sheaves", "error"}`` where none fits."""

def optimize(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    space: bool = False,
    sampled: bool = False,
    progress: Progress = None,
) -> Optimization:
    """Design optimization (paper §6.2): the document of ``optimize.json``."""

def optimize_families(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    families: Union[str, Sequence[Literal["active", "passive", "semi-active"]], None] = None,
    sampled: bool = False,
    out: Optional[Path] = None,
    progress: Progress = None,
) -> FamiliesDoc:
    """The compensation families side by side (docs/model.md §15.5–15.6): the document of
    ``families.json``; with ``out`` also the files of ``ahc optimize --families --out``."""

def operability(
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    hs: Optional[Sequence[float]] = None,
    tp: Optional[Sequence[float]] = None,
    duration: Optional[float] = None,
    scatter: Optional[Path] = None,
    sampled: bool = False,
    progress: Progress = None,
) -> OperabilityDoc:
    """Operability (docs/seas.md §9): each (Hs, Tp) cell a load-case-3 run; the document of ``operability.json``."""

def lift(
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    depths: Optional[Sequence[float]] = None,
    duration: Optional[float] = None,
    progress: Progress = None,
) -> LiftDoc:
    """A subsea lift (docs/model.md §13.3): in air, splash zone, stations with both feedbacks, landing; the document of ``lift.json``."""

def plan(
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    phases: Optional[Sequence[str]] = None,
    tp: Optional[Sequence[float]] = None,
    hs: Optional[Sequence[float]] = None,
    seeds: Optional[int] = None,
    duration: Optional[float] = None,
    alpha: Optional[Path] = None,
    planned_hours: Optional[float] = None,
    scatter: Optional[Path] = None,
    sampled: bool = False,
    screen: Optional[bool] = None,
    early_stop: Optional[bool] = None,
    progress: Progress = None,
) -> PlanDoc:
    """A lift plan (docs/plan.md): per phase and Tp the largest Hs every criterion allows on its most probable maximum over seeds; the document of ``plan.json``."""

def tune(
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    iterations: int = 40,
    progress: Progress = None,
) -> Tuned:
    """The cascade gains tuned for LC1 by Nelder–Mead, with a 6 dB gain margin."""

def export_fmu(
    out: Path,
    sheaves: Optional[int] = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    binary: Optional[Path] = None,
) -> ExportedFmu:
    """The plant of one design as an FMI 2.0 FMU at ``out``."""

def study(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: Optional[Path] = None,
    out: Optional[Path] = None,
    progress: Progress = None,
) -> StudyDoc:
    """The whole study: static, sizing, optimization, the chosen design's LC1/LC2 summaries;
    with ``out`` also the files of ``ahc study --out`` (figures, report.html, manifest.json)."""

def default_config() -> ConfigDict:
    """The embedded default config (the paper's rig), every key."""
