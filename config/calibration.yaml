# Parameters of regolith's calibration_node (loaded into its private namespace by launch/aor.launch
# and launch/triaxial.launch).
# Every key is optional; the value shown is the default used when the key is absent unless it says
# otherwise. Units are SI.

# ---------------------------------------------------------------- node
frame_id: world            # frame of /aor/particles, /aor/apparatus and the result headers
publish_static_tf: true    # broadcast frame_id -> aor_apparatus (identity) so rviz knows frame_id
run_at_start: true         # run startup_task once when the node starts, then keep serving
startup_task: run_aor      # run_aor (one AoR test with the aor/ defaults) | run_triaxial (the
                           # triaxial/ defaults at triaxial/confining_stresses; triaxial.launch sets
                           # it) | calibrate (the calibration/ defaults, end to end) | none
publish_particles: true    # stream the running test's VTK frames as PointCloud2 + wall markers
vtk_interval: 0.05         # s of simulated time between frames written while publish_particles
publish_period: 0.25       # s of wall time between checks for a new frame
progress_period: 0.2       # s of wall time between two progress messages of the same phase
output_root: ""            # every run's files go below it; "" = $ROS_HOME/regolith (~/.ros/regolith):
                           #   aor/<id>/, calibration/<id>/{runs.csv, material.yaml, runs/run_NNN/},
                           #   materials/<name>_<id>.yaml (the default output_material of /calibrate)
max_processes: 2           # parallel simulations of one calibration batch or of one /run_triaxial
                           # request (child processes: regolith_aor / regolith_triaxial)
in_process: false          # true: simulate inside the node's process, one run after another
                           # (/run_aor, /run_triaxial and AoR calibrations)
queue_timeout: 600         # s a long request waits for a running one before it is answered "busy"
campaign:                  # where calibration batches and /run_triaxial tests run (doc/campaigns.md)
  backend: local           # local (max_processes child processes) | slurm (one job array per batch)
  dir: ""                  # campaign folder ("" = a temporary one, local only); with a dir a repeated
                           # request goes on with the runs a lost one finished
  max_attempts: 3          # per run: a killed, timed-out or preempted attempt is re-run
  slurm_partition: ""      # sbatch --partition ("" = the cluster's default)
  slurm_account: ""        # sbatch --account
  slurm_time: ""           # sbatch --time per run, e.g. "01:00:00" ("" = the partition's)
  slurm_cpus: 1            # sbatch --cpus-per-task (match the runs' threads)
  slurm_max_concurrent: 0  # array throttle (0 = none)
  slurm_shared_dir: ""     # a folder every node sees, for campaign folders when dir is ""

# ---------------------------------------------------------------- simulations
# The defaults of /run_aor and the base configuration of every /calibrate run: the protocol file
# config_yaml (AorConfig::from_yaml), then any of the keys below, each overriding it. Keys left out
# keep that file's values (or, without a file, the AorConfig defaults of
# src/core/protocols/angle_of_repose.hpp, which are config/protocols/aor.yaml's values).
# aor.launch sets config_yaml to config/protocols/aor_fjs1.yaml (the calibrated FJS-1 heap, about
# two minutes) or, with quick:=true, loads config/aor_quick.yaml here (a 1000-sphere test of
# seconds, which the rostests use).
aor:
  config_yaml: ""          # protocol YAML, e.g. $(find regolith)/config/protocols/aor_fjs1.yaml
  # method: funnel         # funnel (ISO 4324, seed 001) | funnel_lifted (seed 000) | cylinder_lift (fast)
  # particles: 3000
  # d50: 0.0015            # m, sphere diameter
  # gravity: 9.81          # m/s^2 (Moon 1.62)
  # seed: 1                # packing seed; every design run uses the same one (common random numbers)
  # threads: 1             # OpenMP threads per simulation
  # max_time: 10           # s of simulated time before a run stops with a warning
  # time_step: 0           # s, 0 = from the critical time step
  # settle_ke_per_particle: 1.0e-9   # J
  # stop_ke_per_particle: 1.0e-9     # J
  # min_settle_time: 0.05  # s
  # progress_interval: 0.01  # s of simulated time between progress reports
  # size_distribution_yaml: ""       # a size distribution (world/size_distribution) as YAML text
  # shape: sphere          # sphere | a clump template (config/clumps/*.yaml)
  # fill_method: lattice   # lattice | random
  # geometry:              # funnel_outlet_diameter, funnel_top_diameter, funnel_cone_height,
  #   cylinder_diameter: 0.03  # funnel_cylinder_height, funnel_height, lift_gap_diameters,
  #                        # plate_diameter, cylinder_diameter, cylinder_height, lift_speed (m, m/s)
  # measure:               # AorMeasureOptions (protocols/aor_measure.hpp): crop_top_d50,
  #   crop_top_d50: 10     # crop_bottom_d50, bin_width_d50, section_half_thickness_d50,
  #                        # min_points_per_side, num_sections
  # contact:               # sub-model per slot (src/core/contact/registry.cpp): normal, damping,
  #   rolling: linear_spring_limit   # tangential, rolling, adhesion
  # parameters:            # any AorConfig::set_parameter name: value (friction, rolling_friction,
  #   friction: 0.7        # restitution, youngs_modulus, wall_friction, ...)

# ---------------------------------------------------------------- calibration
# Defaults of /calibrate for the fields a request leaves at 0 / "" (the request must always name its
# parameters and ranges), and the whole campaign when startup_task is calibrate.
calibration:
  design: factorial        # factorial (seed 000) | morris (seed 001) | lhs
  parameter_names: [friction, rolling_friction]   # seed 000: static and rolling friction
  lower: [0.2, 0.01]
  upper: [0.5, 0.15]
  levels: 0                # factorial levels per parameter / Morris grid levels (0 = 3 / 6)
  runs: 0                  # LHS points / Morris trajectories (0 = 9 / 7)
  seed: 1                  # Morris / LHS design seed
  model: auto              # auto (linear for factorial = seed 000 eq. 2, stepwise otherwise =
                           # seed 001 eq. 25) | linear | quadratic | stepwise
  stepwise:
    p_enter: 0.05          # partial-F entry p-value
    p_remove: 0.10         # t-test removal p-value
  inverse:
    samples: 20000         # Latin-hypercube points for the starts and the 1-std uncertainty box
  target_angle_deg: 40.9   # seed 000's FJS-1 funnel experiment
  target_std_deg: 1.17
  recording_set: ""        # folder or manifest.yaml; its angle_of_repose recording replaces the target
  recording_id: ""         # which recording of the set ("" = the first angle_of_repose one)
  confirm: true            # re-run the simulation at the answer
  confirmation_runs: 1     # seeds aor/seed + i; their mean is the confirmed angle
  material_name: ""        # name written into the material YAML ("" = the base material's name)

# ---------------------------------------------------------------- triaxial
# The defaults of /run_triaxial (a request's empty / zero fields take them) and the base of every
# triaxial /calibrate run. The base is config_yaml when given, else the node's built-in small test;
# each key below that is given overrides it. The commented values are the built-in ones.
triaxial:
  config_yaml: ""          # protocol YAML read with TriaxialConfig::load, e.g.
                           # $(find regolith)/config/protocols/triaxial.yaml for seed 002's full
                           # 140 x 70 mm sample (about 2,500 spheres, about 20 s per test on one core).
                           # "" = the built-in small base: that file's test (seed 002's QH-E: friction
                           # 0.25, soft Hertz grains of 5-7.5 mm) on a 35 x 70 mm cell (about 300
                           # spheres, a few seconds per test), target porosity 0.40 (a cell this narrow
                           # jams looser than 0.38), sheared to 8 % axial strain, curve points every
                           # 0.2 %, residual over the last 2 %
  confining_stresses: [6250, 12500, 25000]   # Pa, one test each (seed 002's QH-E stresses); the
                           # default of a request with an empty confining_stresses_pa
  # lateral: servo_cylinder  # servo_cylinder (rigid frictionless cylinder, servo radius) |
  #                          # pressure_membrane (flexible membrane, seed 002)
  # contact:               # sub-model per slot (contact/registry.cpp)
  #   bond: none           # none | parallel_bond: seed 002's parallel bonds between touching grains,
  #                        # made at the end of consolidation (stiffness and strengths: parameters
  #                        # bond_normal_stiffness, bond_normal_strength, ...)
  #   normal: hertz
  #   damping: restitution
  #   tangential: linear_coulomb
  #   rolling: none        # epsd2 reads rolling_friction (seed 002's friction angle needs it)
  #   adhesion: none
  # axial_measurement: mean  # mean of both plates | top (where a laboratory rig's load cell sits)
  # seed: 1                # packing seed
  # threads: 1             # OpenMP threads per test (the tests run as max_processes processes)
  # particles: 0           # 0 = from porosity, cell volume and size distribution
  # output_strain_interval: 0.002  # axial strain between curve points (< max_axial_strain)
  # residual_strain_window: 0.02   # residual q: mean over the last this much axial strain
  #                                # (<= max_axial_strain)
  # progress_interval: 0.01  # s of simulated time between progress reports of one test
  # parameters:            # any TriaxialConfig::set_parameter name: value (SI), e.g.
  #   height: 0.07         # m
  #   diameter: 0.035      # m
  #   porosity: 0.40       # target porosity of the cell
  #   max_axial_strain: 0.08
  #   friction: 0.25       # particle-particle friction (seed 002 Table 1)
  #   rolling_friction: 0.0
  #   youngs_modulus: 1.0e8    # Pa
  #   inertial_number: 1.0e-3  # sets the axial strain rate (quasi-static below about 1e-3)
  #   gravity: 0.0         # m/s^2, on from consolidation (seed 002's tests: 9.81)
  calibration:             # /calibrate with triaxial recordings (calibration/triaxial_calibration.hpp)
    sample_scale: 1.0      # a recording's sample_height_m / sample_diameter_m x this is the cell of its
                           # runs (qhe-triaxial: 140 x 70 mm, minutes per run); 0 = keep the base's cell
