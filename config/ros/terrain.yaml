# Parameters of regolith's terrain_node (loaded into its private namespace by launch/terrain.launch,
# launch/wheel.launch and launch/rover.launch). Every key is optional; the value shown is the
# default used when the key is absent. Units are SI. An unknown key under the node's namespace is
# an error naming it, and the node does not start.

# ---------------------------------------------------------------- frames and time
frame_id: bed              # the bed frame: floor z = 0, x along the bin from 0 to its length,
                           # y across it centred on 0, z up (terrain/bed.hpp)
map_frame: map             # the fixed frame (REP 105); map -> bed is a static transform
map_to_bed: [0, 0, 0, 0]   # x, y, z (m) and yaw (rad) of the bed frame in map_frame
publish_tf: true           # broadcast map_frame -> frame_id
publish_clock: false       # publish /clock from the bed world's time (after every coupling step and
                           # display update); true only when no other node owns simulated time
                           # (terrain.launch alone; the wheel node owns it in wheel/rover.launch)

# ---------------------------------------------------------------- the bed at start-up
startup: create            # create: prepare bed/description | load: restore bed/file | none
bed:
  description: ""          # bed description YAML (config/beds/*.yaml); required for startup: create
                           # and the default of ~create_bed's description_file
  file: ""                 # a bed written by ~save_bed (YAML; its .ckpt beside it); startup: load
  material: ""             # calibrated material YAML; "" = the description's material
  seed: 0                  # pluviation seed; 0 = the description's
  gravity: ""              # earth | moon | mars (9.81, 1.62, 3.71 m/s^2 along -z); "" = the description's
  force: false             # build even outside the description's particle-scale tolerance

# ---------------------------------------------------------------- services
output_root: ""            # "" = $ROS_HOME/regolith; ~save_bed with no path writes beds/<bed_id>.yaml
queue_timeout: 5.0         # s a request waits for running work (a preparation, a coupling step)
                           # before it is answered "busy: ..."
progress_period: 0.2       # s of wall time between two ~progress messages of one phase

# ---------------------------------------------------------------- display
display:
  period: 0.5              # s of wall time between two publications of grains, maps and stats
                           # (only when the bed changed; never waits for running work)
  max_points: 20000        # grains in ~grains: every k-th grain of the store, k = ceil(N / max_points)
  height_map_resolution: 0 # m, cell of ~height_map, ~surface and ~rut; 0 = the bed's (its
                           # description's height_map_resolution, else d50)
  wall_resolution: 0.005   # m, tessellation of curved walls in ~walls
  near_body_margin: 0.02   # m added around each driven body's box for ~grains_near_bodies

# ---------------------------------------------------------------- coupling
coupling: true             # serve ~attach_bodies and answer body_states with body_loads
